"""Measurement set-ups and unstated robot properties, for the chapter *Two experimental
contradictions, tested*.

Two things the paper does not pin down are modelled on top of the simulated
monopod (:class:`repro.takuma.sim.bullet.Monopod`, whose behaviour is unchanged):

* **how the force was measured** (§2.4 and Fig. 5 of Takuma 2020), here: how the
  trunk is held (:data:`TRUNK_HOLDS`) and how the foot meets the scale and the strain
  gauge (:data:`FOOT_MOUNTS`), each built from PyBullet constraints or contacts
  (:class:`Rig`, read by :func:`rig_reading`, swept by :func:`setup_table`);
* **what the jump of Fig. 7 depends on**, in :mod:`repro.takuma.sim.knee_travel`, on the
  same :class:`Rig`.

Every sweep is a list of plain-dict tasks run by :func:`repro.common.sweep.run`
(:func:`plate_task` here); each task carries every value it varies, so a cached
result is keyed on all of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from repro.common import sweep
from repro.common.bullet import pybullet
from repro.common.errors import InvalidInputError
from repro.common.geometry import rotation
from repro.common.validate import as_array, as_finite, as_points, describe
from repro.takuma.data import parameters_or_default
from repro.takuma.leg.body import BodyParameters, link_coms, urdf
from repro.takuma.leg.model import (
    MAX_TOE_FORCE,
    MIN_TENSION,
    MonopodParameters,
    check_tension,
    joint_positions,
    sigma0_to_sigma_k,
)
from repro.takuma.paper.tables import printed_routings, routing_points, statics_columns
from repro.takuma.sim.bullet import FOOT_LINK, LEG_JOINTS, TRUNK_LINK, Monopod
from repro.takuma.sim.scene import Actuator, Settings, Trajectory

#: How the trunk is held during the force measurement.  ``clamped``: fixed in
#: position and pitch (the book's virtual force plate, :func:`repro.takuma.sim.bullet.plate_runs`);
#: ``pivoted``: a pin at the top of the trunk, free to pitch; ``free``: not held at
#: all (§2.4 says only that "the robot was constrained using the gauge").
TRUNK_HOLDS = ("clamped", "pivoted", "free")

#: How the foot meets the scale.  ``welded``: bolted to it; ``resting``: standing on it
#: with friction (``BodyParameters.friction``); ``sliding``: standing on it without
#: friction, free to slide and tip; ``gauge``: resting, with a frictionless wall
#: touching the front of the toe that can only push (the gauge of Fig. 5, a
#: horizontal, one-sided stop); ``toe-pinned``: resting, with the toe tied to the
#: scale by a point constraint (horizontal and vertical, free to turn).
FOOT_MOUNTS = ("welded", "resting", "sliding", "gauge", "toe-pinned")

#: Size of the gauge's wall (m): height above the scale and half its depth.
WALL_HEIGHT, WALL_HALF_DEPTH = 0.03, 0.01

#: Largest shift (m) of the whole-body centre of mass ahead of or behind the toe: the
#: foot is 30 mm long and the book's study goes to ±10 mm; beyond 0.1 m the trunk's
#: centre of mass would lie far outside the trunk.
MAX_COM_OFFSET = 0.1

#: Longest delay (s) of a board's release: ten times the book's longest run (1 s).
MAX_RELEASE_DELAY = 10.0


def _check_instance(value, kind, name: str, optional: bool = False):
    """``value`` itself if it is a ``kind`` (or ``None`` when ``optional``), or raise naming ``name``."""
    if (value is None and optional) or isinstance(value, kind):
        return value
    raise InvalidInputError(f"{name} must be a {kind.__name__}{' or None' if optional else ''}, got {describe(value)}")


@dataclass(frozen=True)
class Setup:
    """One measurement set-up: a trunk hold from :data:`TRUNK_HOLDS` and a foot mount
    from :data:`FOOT_MOUNTS`."""

    trunk: str = "clamped"
    foot: str = "welded"

    def __post_init__(self):
        # A string first: ``in`` on an array would compare it entry by entry.
        if not isinstance(self.trunk, str) or self.trunk not in TRUNK_HOLDS:
            raise InvalidInputError(f"trunk hold must be one of {TRUNK_HOLDS}, got {self.trunk!r}")
        if not isinstance(self.foot, str) or self.foot not in FOOT_MOUNTS:
            raise InvalidInputError(f"foot mount must be one of {FOOT_MOUNTS}, got {self.foot!r}")

    @property
    def name(self) -> str:
        """``"<trunk> trunk, <foot> foot"``, as the chapter's tables print it."""
        return f"{self.trunk} trunk, {self.foot} foot"


#: The set-ups the chapter tests: every foot mount under the clamped trunk, and under
#: the pivoted and the free trunk the three mounts that add a stop to the scale's
#: contact (a foot merely standing on the scale under a loose trunk is a jump).
SETUPS = (
    *(Setup("clamped", foot) for foot in FOOT_MOUNTS),
    *(Setup("pivoted", foot) for foot in ("welded", "gauge", "toe-pinned")),
    *(Setup("free", foot) for foot in ("welded", "gauge", "toe-pinned")),
)


# ---------------------------------------------------------------- the body


def trunk_com_for_offset(params: MonopodParameters, body: BodyParameters, offset: float) -> float:
    """Distance (m) from the hip up the trunk axis of the trunk's centre of mass that puts
    the whole-body centre of mass ``offset`` m ahead of the toe along Xk at the jumping
    posture (``offset = 0`` is :func:`repro.takuma.leg.body.trunk_com_distance`, the
    condition of §3.1); the distance may lie beyond the trunk's ends.  ``offset`` lies
    within ±:data:`MAX_COM_OFFSET`."""
    _check_instance(params, MonopodParameters, "params")
    _check_instance(body, BodyParameters, "body")
    offset = as_finite(offset, "centre-of-mass offset")
    if abs(offset) > MAX_COM_OFFSET:
        raise InvalidInputError(f"centre-of-mass offset must be within ±{MAX_COM_OFFSET:g} m of the toe, got {offset} m")
    theta = np.asarray(params.jump_posture)
    joints = joint_positions(theta, params.lengths)
    phi = np.concatenate(([0.0], np.cumsum(theta)))
    origins = np.vstack(([0.0, 0.0], joints[:3]))

    def com_x_k(distance: float) -> float:
        coms = link_coms(params, distance)
        world = [origins[i] + rotation(phi[i]) @ coms[i] for i in range(4)]
        return float(sigma0_to_sigma_k(np.average(world, axis=0, weights=body.masses), theta, params.lengths)[0])

    a, b = com_x_k(0.0), com_x_k(1.0)
    if not abs(b - a) > 1e-9:  # BodyParameters keeps the trunk's mass positive, so this is a guard only
        raise InvalidInputError("the trunk's centre of mass does not move the body's: no distance gives the offset")
    return float((offset - a) / (b - a))


def body_urdf(params: MonopodParameters, body: BodyParameters, com_offset: float) -> str:
    """The monopod's URDF (:func:`repro.takuma.leg.body.urdf`) with the trunk's centre of
    mass moved along its axis so that the whole body's lies ``com_offset`` m ahead of
    the toe (:func:`trunk_com_for_offset`)."""
    text = urdf(params, body)
    l1 = params.lengths[0]
    distance = trunk_com_for_offset(params, body, com_offset)
    old = link_coms(params, trunk_com_for_offset(params, body, 0.0))[0]
    prefix = '<link name="trunk"><inertial><origin xyz="'
    start = text.find(prefix)
    end = text.find('"', start + len(prefix))
    if start < 0 or text.count(prefix) != 1 or abs(float(text[start + len(prefix) : end].split()[2]) - old[1]) > 1e-9:
        raise RuntimeError("the monopod's URDF no longer has the trunk inertial origin this module rewrites")
    return f"{text[: start + len(prefix)]}0 0 {-l1 + distance:.12g}{text[end:]}"


# ---------------------------------------------------------------- the rig


class Rig(Monopod):
    """The monopod (:class:`repro.takuma.sim.bullet.Monopod`) in a measurement
    :class:`Setup`, with optionally a shifted centre of mass and boards released one
    by one.

    * ``setup``: how the trunk is held and the foot mounted (``None``: neither, the
      robot standing free on the ground, as in a jump);
    * ``com_offset``: the whole-body centre of mass this far (m) ahead of the toe at
      the jumping posture, by moving the trunk's centre of mass along its axis
      (``None``: over the toe, the body of :func:`repro.takuma.leg.body.urdf`);
    * ``release_delays``: time (s) after the air is supplied at which the boards of
      the hip, knee and ankle come off (all 0: together, at firing, as
      :meth:`repro.takuma.sim.bullet.Monopod.run` does).

    The remaining arguments are those of :class:`repro.takuma.sim.bullet.Monopod`.
    Its constraints and bodies go with the world: the next robot to take that world
    finds it reset (:meth:`repro.takuma.sim.bullet.Monopod.close`).
    """

    def __init__(
        self,
        params: MonopodParameters,
        routing_points,
        *,
        setup: Setup | None = None,
        com_offset: float | None = None,
        release_delays=(0.0, 0.0, 0.0),
        body: BodyParameters | None = None,
        actuator: Actuator | None = None,
        settings: Settings | None = None,
    ):
        _check_instance(params, MonopodParameters, "params")
        _check_instance(setup, Setup, "setup", optional=True)
        _check_instance(body, BodyParameters, "body", optional=True)
        _check_instance(actuator, Actuator, "actuator", optional=True)
        _check_instance(settings, Settings, "settings", optional=True)
        delays = as_array(release_delays, (3,), "release delays", MAX_RELEASE_DELAY, " s", low=0.0)
        self.setup = setup
        self.release_delays = tuple(map(float, delays))
        self.com_offset = None if com_offset is None else as_finite(com_offset, "centre-of-mass offset")
        if setup is not None and setup.foot == "sliding":
            body = replace(BodyParameters() if body is None else body, friction=0.0)
        if self.com_offset is not None:
            self._urdf_text = body_urdf(params, BodyParameters() if body is None else body, self.com_offset)
        self.constraints: list[int] = []
        self.bodies: list[int] = []
        self.foot_constraints: list[int] = []
        # getConstraintState reports a fixed constraint's force on the robot and a point
        # constraint's on the world (the tests hang the robot from each to check).
        self._foot_signs: list[float] = []
        super().__init__(
            params, routing_points, body=body, actuator=actuator, settings=settings,
            clamped=setup is not None and setup.trunk == "clamped",
        )  # fmt: skip
        try:
            if setup is not None:
                self._mount(setup)
        except Exception:
            self.close()
            raise

    # ------------------------------------------------------------ set-up

    def _urdf(self) -> str:
        """The monopod's URDF, with the trunk's centre of mass moved if ``com_offset``
        is given (:func:`body_urdf`)."""
        return super()._urdf() if self.com_offset is None else self._urdf_text

    def _link_point(self, link: int, local_xz) -> tuple[list, tuple]:
        """A point given in a link's URDF frame (x, z): its offset from the link's centre
        of mass (what ``createConstraint`` expects) and its world position."""
        state = pybullet.getLinkState(self.robot, link, computeForwardKinematics=1, physicsClientId=self.client)
        inertial = state[2]
        offset = [local_xz[0] - inertial[0], 0.0, local_xz[1] - inertial[2]]
        # A planar link's pitch only: rotate the URDF-frame point into the world.
        orientation = state[5]
        angle = 2.0 * math.atan2(-orientation[1], orientation[3])
        c, s = math.cos(angle), math.sin(angle)
        frame = state[4]
        world = (frame[0] + c * local_xz[0] - s * local_xz[1], 0.0, frame[2] + s * local_xz[0] + c * local_xz[1])
        return offset, world

    def _point_constraint(self, link: int, local_xz) -> int:
        offset, world = self._link_point(link, local_xz)
        constraint = pybullet.createConstraint(
            self.robot, link, -1, -1, pybullet.JOINT_POINT2POINT, [0, 0, 0], offset, world, physicsClientId=self.client
        )
        self.constraints.append(constraint)
        return constraint

    def _mount(self, setup: Setup) -> None:
        c = self.client
        if setup.trunk == "pivoted":
            self._point_constraint(TRUNK_LINK, (0.0, 0.0))  # the top of the trunk, the origin of Σ0
        toe = (0.0, -self.params.lengths[3])  # the toe in the foot's URDF frame (model x, y → URDF x, z)
        if setup.foot == "welded":
            offset, _ = self._link_point(FOOT_LINK, (0.0, 0.0))
            state = pybullet.getLinkState(self.robot, FOOT_LINK, computeForwardKinematics=1, physicsClientId=c)
            weld = pybullet.createConstraint(
                self.robot, FOOT_LINK, -1, -1, pybullet.JOINT_FIXED, [0, 0, 0], offset, state[4],
                childFrameOrientation=state[5], physicsClientId=c,
            )  # fmt: skip
            self.constraints.append(weld)
            self.foot_constraints.append(weld)
            self._foot_signs.append(1.0)
        elif setup.foot == "toe-pinned":
            self.foot_constraints.append(self._point_constraint(FOOT_LINK, toe))
            self._foot_signs.append(-1.0)
        elif setup.foot == "gauge":
            _, world = self._link_point(FOOT_LINK, toe)
            shape = pybullet.createCollisionShape(
                pybullet.GEOM_BOX, halfExtents=[WALL_HALF_DEPTH, 0.05, WALL_HEIGHT / 2], physicsClientId=c
            )
            wall = pybullet.createMultiBody(
                0, shape, basePosition=[world[0] + WALL_HALF_DEPTH, 0.0, WALL_HEIGHT / 2 + 1e-4], physicsClientId=c
            )
            pybullet.changeDynamics(wall, -1, lateralFriction=0.0, restitution=0.0, physicsClientId=c)
            self.bodies.append(wall)

    # ------------------------------------------------------------ readings

    def rig_force(self) -> tuple[float, float]:
        """Force (world x, z) that the rig exerts on the robot's foot side: the scale's
        contacts, the gauge's wall and the foot's constraints (not the trunk's hold),
        from the last step."""
        fx, fz = self.ground_force()
        for wall in self.bodies:
            for contact in pybullet.getContactPoints(self.robot, wall, physicsClientId=self.client):
                normal, magnitude = contact[7], contact[9]
                fx += magnitude * normal[0] + contact[10] * contact[11][0] + contact[12] * contact[13][0]
                fz += magnitude * normal[2] + contact[10] * contact[11][2] + contact[12] * contact[13][2]
        for constraint, sign in zip(self.foot_constraints, self._foot_signs):
            force = pybullet.getConstraintState(constraint, physicsClientId=self.client)
            fx += sign * float(force[0])
            fz += sign * float(force[2])
        return fx, fz

    def run(self, *, record: bool = True, probe=None) -> Trajectory:
        """As :meth:`repro.takuma.sim.bullet.Monopod.run`, with the boards released at
        ``release_delays`` after firing.  A staggered release needs ``record``."""
        if not isinstance(record, bool) or not (probe is None or callable(probe)):
            raise InvalidInputError(f"record must be True or False and probe a function or None, got {describe(record)} "
                                    f"and {describe(probe)}")  # fmt: skip
        if not any(self.release_delays):
            return super().run(record=record, probe=probe)
        if not record:
            raise InvalidInputError("a staggered release needs record=True (it acts through the per-step probe)")
        dt = self.settings.timestep
        release_steps = [int(round(delay / dt)) for delay in self.release_delays]
        step = {"k": 0}

        def hook():
            k = step["k"]
            for joint, release in zip(LEG_JOINTS, release_steps):
                if k == 0 and release > 0:
                    self._hold((joint,), True)  # the board still on
                elif release > 0 and k == release:
                    self._hold((joint,), False)
            step["k"] = k + 1
            return probe() if probe is not None else (0.0, 0.0)

        return super().run(record=True, probe=hook)


# ---------------------------------------------------------------- (a) the force plate


def _run_in(params: MonopodParameters, points, setup: Setup, tension: float, settings: Settings, body) -> Trajectory:
    actuator = Actuator(tension=tension)
    with Rig(params, points, setup=setup, settings=settings, actuator=actuator, body=body) as rig:
        return rig.run(probe=rig.rig_force)


def _summary(trajectory: Trajectory, count: int) -> dict:
    """The raw mean rig force (on the robot, world x, z) over the last ``count`` steps,
    with how long the wire stayed taut and where the foot ended."""
    force = np.asarray(trajectory.ground_force[-count:]).mean(axis=0)
    tension = np.asarray(trajectory.tension)
    slack = np.flatnonzero(tension <= 0.0)
    taut = trajectory.time[slack[0]] if slack.size else trajectory.time[-1]
    (_, _, _, ankle, toe), (_, _, _, ankle_0, toe_0) = trajectory.frames[-1], trajectory.frames[0]
    turn = math.atan2(toe[1] - ankle[1], toe[0] - ankle[0]) - math.atan2(toe_0[1] - ankle_0[1], toe_0[0] - ankle_0[0])
    turn = (turn + math.pi) % (2 * math.pi) - math.pi
    return {
        "raw_fx": float(force[0]),
        "raw_fz": float(force[1]),
        "slack": bool(slack.size),
        "taut_s": float(taut),
        "final_tension": float(tension[-1]),
        "foot_turn_deg": float(math.degrees(turn)),
        "toe_shift_mm": float(math.hypot(toe[0] - toe_0[0], toe[1] - toe_0[1]) * 1e3),
    }


def _checked_average(average_over, settings: Settings) -> int:
    average_over = as_finite(average_over, "average_over")
    if not 0 < average_over <= settings.duration:
        raise InvalidInputError(f"average_over must be positive and at most the run's duration, got {average_over} s")
    return max(1, int(round(average_over / settings.timestep)))


@dataclass(frozen=True)
class Reading:
    """What a set-up reads for one routing, in the paper's convention (the force the toe
    exerts on the scale, in Σk = world with the foot flat; ``fy < 0`` pushes down), its
    zero reading (the same run without tension) subtracted:

    * ``fx``, ``fy``: mean over the last ``average_over`` s of the run (N; the paper
      averaged its last 2 s);
    * ``slack``: whether the wire went slack (the rod at the end of its stroke) at any
      time; ``taut_s``: how long it stayed taut after firing (s; the run's duration if
      it never went slack); ``final_tension``: its tension at the end (N);
    * ``foot_turn_deg``: how far the foot turned from flat by the end (deg, + counter-
      clockwise with the toe to the right, i.e. the heel dropping); ``toe_shift_mm``:
      how far the toe moved (mm).
    """

    fx: float
    fy: float
    slack: bool
    taut_s: float
    final_tension: float
    foot_turn_deg: float
    toe_shift_mm: float


def rig_reading(
    params: MonopodParameters, routing_points, setup: Setup, *, average_over: float = 0.2, body=None, settings=None
) -> Reading:
    """The reading of ``setup`` for the wire through ``routing_points`` (P0…P3 in Σ0 at
    the jumping posture, tension ``params.tension``): a run of :class:`Rig` under the
    tension and one at (almost) none, as :func:`repro.takuma.sim.bullet.force_plate`
    does for its two mounts.  ``body`` and ``settings`` are those of :class:`Rig`
    (default: the book's body and a 1 s run)."""
    _check_instance(params, MonopodParameters, "params")
    _check_instance(setup, Setup, "setup")
    _check_instance(body, BodyParameters, "body", optional=True)
    settings = Settings(duration=1.0) if settings is None else _check_instance(settings, Settings, "settings")
    count = _checked_average(average_over, settings)
    points = as_points(routing_points)
    loaded = _summary(_run_in(params, points, setup, params.tension, settings, body), count)
    zero = _summary(_run_in(params, points, setup, MIN_TENSION, settings, body), count)
    return _reading(loaded, zero)


def rig_trace(params: MonopodParameters, routing_points, setup: Setup, *, settings=None) -> tuple[np.ndarray, np.ndarray]:
    """The reading of ``setup`` over time (as :func:`repro.takuma.sim.bullet.force_trace`
    gives it for the book's plate): times (s from firing) and the force (Fx, Fy) the toe
    exerts on the rig at each step (N, the paper's convention), the zero run's reading
    at the same step subtracted."""
    _check_instance(params, MonopodParameters, "params")
    _check_instance(setup, Setup, "setup")
    settings = Settings(duration=1.0) if settings is None else _check_instance(settings, Settings, "settings")
    points = as_points(routing_points)
    loaded = _run_in(params, points, setup, params.tension, settings, None)
    zero = _run_in(params, points, setup, MIN_TENSION, settings, None)
    push = -(np.asarray(loaded.ground_force) - np.asarray(zero.ground_force))
    return np.asarray(loaded.time), push


def _check_task(task, required: set, optional: set) -> None:
    """A sweep task: a dict with every key of ``required`` and no key beyond ``optional``."""
    if not isinstance(task, dict):
        raise InvalidInputError(f"task must be a dict, got {describe(task)}")
    missing, unknown = required - set(task), set(task) - required - optional
    if missing or unknown:
        raise InvalidInputError(f"task lacks the keys {sorted(missing)} or has unknown ones {sorted(map(str, unknown))}")


def _task_params(task: dict) -> MonopodParameters:
    """The parameters a task carries (as :meth:`repro.takuma.leg.model.MonopodParameters.as_dict`
    writes them), or the paper's."""
    if "params" not in task:
        return parameters_or_default(None)
    values = task["params"]
    fields = set(MonopodParameters.__dataclass_fields__)
    if not isinstance(values, dict) or set(values) != fields:
        raise InvalidInputError(f"task params must be a dict of the keys {sorted(fields)}, got {describe(values)}")
    return MonopodParameters.from_dict(values)


def _reading(loaded: dict, zero: dict) -> Reading:
    # The rig's force on the robot is minus the toe's push on the rig.
    return Reading(
        fx=-(loaded["raw_fx"] - zero["raw_fx"]),
        fy=-(loaded["raw_fz"] - zero["raw_fz"]),
        **{key: loaded[key] for key in ("slack", "taut_s", "final_tension", "foot_turn_deg", "toe_shift_mm")},
    )


def plate_task(task: dict) -> dict:
    """One run of a set-up, for :func:`repro.common.sweep.run`: ``task`` holds ``knee``
    and ``hip`` (printed frame, m), ``trunk`` and ``foot`` (a :class:`Setup`), and
    optionally ``tension`` (N, default the parameters') and ``params`` (as
    :meth:`repro.takuma.leg.model.MonopodParameters.as_dict` writes them).  Returns the raw
    mean force of the rig on the robot over the last 0.2 s of a 1 s run (``raw_fx``,
    ``raw_fz``, world) and the other fields of :class:`Reading`."""
    _check_task(task, {"knee", "hip", "trunk", "foot"}, {"tension", "params"})
    params = _task_params(task)
    points = routing_points(params, task["knee"], task["hip"])
    settings = Settings(duration=1.0)
    setup = Setup(task["trunk"], task["foot"])
    tension = check_tension(task.get("tension", params.tension))
    trajectory = _run_in(params, points, setup, tension, settings, None)
    return _summary(trajectory, _checked_average(0.2, settings))


def setup_table(params=None, setups=SETUPS, **sweep_options) -> pd.DataFrame:
    """Every routing of Tables 2–3 in every set-up of ``setups``: the reading
    (the fields of :class:`Reading`) beside the measured force and both statics'
    predictions (``paper_fy_n`` is that of Takuma Eq. (2)).  The zero reading of a set-up does not
    depend on the routing (no tension, the same bodies), so it is run once per set-up,
    with the first routing.  ``sweep_options`` go to :func:`repro.common.sweep.run`."""
    params = parameters_or_default(params)
    if not isinstance(setups, (list, tuple)):
        raise InvalidInputError(f"setups must be a list or tuple of Setup, got {describe(setups)}")
    setups = tuple(setups)
    if not setups or not all(isinstance(s, Setup) for s in setups):
        raise InvalidInputError("setups must be a non-empty sequence of Setup")
    # Each set-up is one run per routing and a zero run: at most every distinct set-up once.
    if len(set(setups)) != len(setups):
        raise InvalidInputError(f"setups must be distinct, got {[s.name for s in setups]}")
    routings = printed_routings()
    carried = params.as_dict()
    tasks, labels = [], []
    for setup in setups:
        for index, row in routings.iterrows():
            task = {"knee": row.knee.tolist(), "hip": row.hip.tolist(), "trunk": setup.trunk, "foot": setup.foot}
            tasks.append({**task, "params": carried})
            if index == 0:
                tasks.append({**task, "params": carried, "tension": MIN_TENSION})
            points = routing_points(params, row.knee, row.hip)
            labels.append(
                {
                    "setup": setup.name,
                    "trunk": setup.trunk,
                    "foot": setup.foot,
                    "table": row.table,
                    "row": row.row,
                    "desired_fy_n": row.desired_fy_n,
                    "measured_fx_n": row.measured_fx_n,
                    "measured_fy_n": row.measured_fy_n,
                    **statics_columns(params, points, ("fx", "fy")),
                }
            )
    results = iter(sweep.run("repro.takuma.sim.rig.plate_task", tasks, **sweep_options))
    rows = []
    per_setup = len(routings)
    for start in range(0, len(labels), per_setup):
        loaded = [next(results)]
        zero = next(results)
        loaded += [next(results) for _ in range(per_setup - 1)]
        for label, raw in zip(labels[start : start + per_setup], loaded):
            rows.append({**label, **_reading(raw, zero).__dict__})
    return pd.DataFrame(rows)


def _rms(a, b) -> float:
    return float(np.sqrt(np.mean((np.asarray(a, dtype=float) - np.asarray(b, dtype=float)) ** 2)))


def setup_scores(table: pd.DataFrame) -> pd.DataFrame:
    """Per set-up of :func:`setup_table`: RMS (N, over the routings) of the steady ``fy``
    against the prediction of Takuma Eq. (2), the wire statics' and the measured force, the
    mean ratio of ``fy`` to that of Takuma Eq. (2), and for how many routings the wire never went slack."""
    if not isinstance(table, pd.DataFrame) or table.empty:
        raise InvalidInputError(f"table must be a non-empty DataFrame of setup_table, got {describe(table)}")
    required = {"setup", "fy", "paper_fy_n", "wire_fy_n", "measured_fy_n", "slack"}
    missing = required - set(table.columns)
    if missing:
        raise InvalidInputError(f"table lacks the columns {sorted(missing)}")
    for column in ("fy", "paper_fy_n", "wire_fy_n", "measured_fy_n"):
        as_array(table[column].to_numpy(), (None,), f"table column {column}", MAX_TOE_FORCE, " N")
    if not all(isinstance(name, str) for name in table.setup):
        raise InvalidInputError("table column setup must hold the set-ups' names")
    if not np.all(table.paper_fy_n.to_numpy(dtype=float) != 0.0):
        raise InvalidInputError("table column paper_fy_n has a zero: the ratio to Takuma Eq. (2) is undefined there")
    rows = []
    for name, group in table.groupby("setup", sort=False):
        rows.append(
            {
                "setup": name,
                "rms_vs_eq2_n": _rms(group.fy, group.paper_fy_n),
                "rms_vs_wire_n": _rms(group.fy, group.wire_fy_n),
                "rms_vs_measured_n": _rms(group.fy, group.measured_fy_n),
                "mean_ratio_to_eq2": float(np.mean(group.fy / group.paper_fy_n)),
                "never_slack": int(np.sum(~group.slack.astype(bool))),
                "routings": len(group),
            }
        )
    return pd.DataFrame(rows)
