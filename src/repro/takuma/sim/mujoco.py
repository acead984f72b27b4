"""The monopod in MuJoCo: a second engine, whose own spatial tendon is the wire.

The same robot as :mod:`repro.takuma.sim.bullet` (PyBullet), built from the same
parameter objects (:class:`~repro.takuma.leg.model.MonopodParameters`,
:class:`~repro.takuma.leg.body.BodyParameters`, :class:`~repro.takuma.sim.scene.Actuator`,
:class:`~repro.takuma.sim.scene.Settings`) as an MJCF model:

* a trunk carrying slide x, slide z and a pitch hinge (MuJoCo needs no dummy
  links: the three joints sit in one body), then the hip, knee and ankle hinges,
  all about −y, so that a positive angle is counter-clockwise in the x–z plane as
  θ is (:mod:`repro.takuma.leg.body`);
* the masses, centres of mass, inertias (``iyy``; the other two diagonal entries
  set equal, as in the URDF), collision boxes and joint limits of
  :func:`repro.takuma.leg.body.urdf`; the robot's geoms collide only with the
  ground, as PyBullet's URDF without self-collision does;
* the wire as a MuJoCo ``<spatial>`` tendon through four sites at P0…P3 on
  trunk, thigh, shank and foot.  MuJoCo computes its length, its Jacobian and the
  forces along its segments; the cylinder is a ``<motor>`` on the tendon with
  gear −1, so that a control ``T`` is a pull of T newtons.

What this module computes itself is only the cylinder's force law: every step
the control is :func:`repro.takuma.sim.scene.wire_tension` of MuJoCo's tendon
length (``ten_length``) and speed (``ten_velocity``): T while the rod is within
its stroke, fading over the end taper, zero (the wire slack) beyond the end stop,
and the start stop's spring when the wire is pulled out.  The control is set
between ``mj_step1`` (positions and velocities) and ``mj_step2`` (forces and
integration), so it depends on the same state as the PyBullet loop's force.  No
tendon force or direction is computed here.

Choices not shared with PyBullet (stated because the comparison depends on them):

* the integrator is MuJoCo's semi-implicit ``Euler``, PyBullet's kind, at the
  same step;
* contacts, joint limits and the boards' holds are MuJoCo's soft constraints;
  their time constant (``solref``) is set to :data:`SOLREF_STEPS` time steps, the
  stiffest MuJoCo recommends (its default, 0.02 s, would let the sole sink and the
  joints sag visibly within a 1 ms step run);
* friction: MuJoCo combines two geoms' friction by their maximum (at equal
  ``priority``), PyBullet by their product; ground and robot geoms both get
  ``body.friction``, so the pair has ``body.friction``, the coefficient of the
  PyBullet model's pair (ground ``body.friction`` × robot links 1.0).  Only the
  sliding coefficient acts: the contacts have ``condim`` 3, so the torsional and
  rolling entries of ``friction`` are not used;
* the boards (:meth:`MujocoMonopod.run`) are joint equality constraints, PyBullet's
  are position motors; the clamp of the force plate likewise; the foot on the
  welded plate is a ``weld`` equality, PyBullet's a fixed constraint; the foot on the
  resting plate (:func:`plate_runs`) stands on the soft contact.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.geometry import rotation
from repro.common.validate import as_bounded, as_count, as_points, as_vector
from repro.takuma.leg.body import BodyParameters
from repro.takuma.leg.linkage import Linkage
from repro.takuma.leg.model import MonopodParameters
from repro.takuma.sim import scene
from repro.takuma.sim.scene import MOUNTS, Actuator, JumpMetrics, Settings, Trajectory, metrics, wire_tension

#: Time constant of every soft constraint (contact, joint limit, hold, weld), in
#: time steps: MuJoCo's documentation advises no less than two.
SOLREF_STEPS = 2.0

#: The settings of a MuJoCo run unless told otherwise: the PyBullet model's
#: (:class:`~repro.takuma.sim.scene.Settings`) at a quarter of its 1 ms step, with a
#: frame every 10 ms as there.  At 1 ms MuJoCo's soft contact (its time constant tied
#: to the step, :data:`SOLREF_STEPS`) lets the toe sink 2 to 4 mm into the ground
#: during the push, up to nearly the 4 mm sole and several times the lift-off clearance; at
#: 0.25 ms it sinks about 0.2 mm, and the jump metrics move by less than 1° and
#: 1 mm of apex when the step is refined to 0.1 ms (the chapter *A second engine*
#: shows both).
DEFAULT_SETTINGS = Settings(timestep=2.5e-4, frame_every=40)

#: The plate's settings: those of :func:`repro.takuma.sim.bullet.plate_runs`, its
#: 1 ms step included.  The foot is welded and the reading static, so the contact's
#: sinking at that step (:data:`DEFAULT_SETTINGS`) does not enter it: the plate
#: reads the weld and the contact together (:meth:`MujocoMonopod.plate_force`).
PLATE_SETTINGS = Settings(duration=1.0)

#: The settings of the resting plate (``mount="resting"``): a 1 s run, as the welded
#: plate's, at the jumps' step (:data:`DEFAULT_SETTINGS`), since the resting foot moves
#: on the soft contact as a jumping foot does.
RESTING_PLATE_SETTINGS = Settings(duration=1.0, timestep=DEFAULT_SETTINGS.timestep, frame_every=DEFAULT_SETTINGS.frame_every)

#: Impedance of the equality constraints (the boards, the clamp and the weld):
#: MuJoCo's stiffest.  With its default (0.9 to 0.95) the clamped, welded leg
#: gives way by 0.01 rad under the 10 N wire and the plate reads 0.03 N off the
#: statics; with this one by 1e-5 rad.
EQUALITY_SOLIMP = 'solimp="0.9999 0.9999 0.001"'

#: Body names of the monopod's MJCF model, proximal to distal (a leg of N ≠ 3 joints:
#: :attr:`~repro.takuma.leg.linkage.Linkage.link_names`).
BODIES = ("trunk", "thigh", "shank", "foot")

#: Joint names: the planar base, then hip, knee and ankle.
#: MuJoCo's friction cones by name (``mjModel.opt.cone``).
CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}

#: The solver options :meth:`MujocoMonopod.set_options` sets.
OPTIONS = ("cone", "iterations", "tolerance", "noslip_iterations", "timestep")

BASE_JOINTS = ("x", "z", "pitch")
LEG_JOINTS = ("hip", "knee", "ankle")


def _f(value: float) -> str:
    """A float written so that MuJoCo reads back the same double."""
    return repr(float(value))


def _xyz(point) -> str:
    """Model (x, y) in a body frame → MJCF 'x 0 z' (y becomes z), as in the URDF."""
    return f"{_f(point[0])} 0 {_f(point[1])}"


def mjcf(
    params: MonopodParameters | Linkage,
    routing_points,
    *,
    body: BodyParameters | None = None,
    settings: Settings | None = None,
) -> str:
    """The MJCF text of the monopod, or of any leg of N ≥ 2 joints given as a
    :class:`~repro.takuma.leg.linkage.Linkage`, with the wire through ``routing_points``
    (P0…PN in Σ0 at the jumping posture, e.g. :func:`repro.takuma.paper.tables.routing_points`).

    Every joint is at zero in the model's reference configuration; the jumping pose
    is set by :class:`MujocoMonopod`.  The model holds disabled equality constraints:
    ``hold_<joint>`` for each joint (the boards, and the clamp of the force plate) and
    ``plate`` (the foot welded to the world; for two joints the toe pinned to it).
    """
    scene.check_monopod_objects(params, body=body, settings=settings)
    leg = scene.leg_of(params, body)
    settings = DEFAULT_SETTINGS if settings is None else settings
    n = leg.joints
    sites = leg.points_on_links(as_points(routing_points, n + 1, "routing points"))
    names, joints = leg.link_names, leg.joint_names
    solref = f'solref="{_f(SOLREF_STEPS * settings.timestep)} 1"'
    mu = _f(leg.friction)

    site = [f'<site name="p{i}" pos="{_xyz(point)}"/>' for i, point in enumerate(sites)]
    holds = "".join(f'<joint name="hold_{name}" joint1="{name}" active="false"/>' for name in (*BASE_JOINTS, *joints))
    chain = "".join(
        f'<body name="{names[i]}" pos="{_xyz((0.0, -leg.lengths[i - 1]))}"><joint name="{joints[i - 1]}" type="hinge" '
        f'axis="0 -1 0" range="{_f(leg.limits[i - 1][0])} {_f(leg.limits[i - 1][1])}"/>{_link(leg, i)}{site[i]}'
        for i in range(1, n + 1)
    )
    # Two joints: the toe pinned (a weld would over-constrain the clamped leg, weld_foot).
    plate = (f'<connect name="plate" body1="{names[n]}" anchor="{_xyz((0.0, -leg.lengths[n]))}" active="false"/>'
             if n == 2 else f'<weld name="plate" body1="{names[n]}" active="false"/>')  # fmt: skip
    return (
        '<mujoco model="monopod">'
        '<compiler angle="radian" autolimits="true"/>'
        f'<option timestep="{_f(settings.timestep)}" gravity="0 0 {_f(-settings.gravity)}" integrator="Euler"/>'
        f'<default><geom contype="2" conaffinity="1" friction="{mu} 0.005 0.0001" {solref}/>'
        f'<joint damping="0" armature="0" solreflimit="{solref[8:-1]}"/><equality {solref} {EQUALITY_SOLIMP}/></default>'
        "<worldbody>"
        f'<geom name="ground" type="plane" size="0 0 1" contype="1" conaffinity="2"/>'
        f'<body name="{names[0]}">'
        '<joint name="x" type="slide" axis="1 0 0"/><joint name="z" type="slide" axis="0 0 1"/>'
        '<joint name="pitch" type="hinge" axis="0 -1 0"/>'
        f"{_link(leg, 0)}{site[0]}{chain}"
        + "</body>" * (n + 1)
        + "</worldbody>"
        '<tendon><spatial name="wire">' + "".join(f'<site site="p{i}"/>' for i in range(n + 1)) + "</spatial></tendon>"
        '<actuator><motor name="cylinder" tendon="wire" gear="-1"/></actuator>'
        f"<equality>{holds}{plate}</equality>"
        "</mujoco>"
    )


def _link(leg: Linkage, i: int) -> str:
    """Link ``i``'s inertial and collision geom in the MJCF: a bar along its axis, the last
    link's sole (the URDF's boxes, :func:`repro.takuma.leg.linkage.linkage_urdf`)."""
    w, mass, inertia = leg.link_width, _f(leg.masses[i]), _f(leg.inertias[i])
    inertial = f'<inertial pos="{_xyz(leg.coms[i])}" mass="{mass}" diaginertia="{inertia} {inertia} {inertia}"/>'
    if i < leg.joints:
        # URDF box size "w/2 w length" (full extents) → MJCF half-sizes.
        length = leg.lengths[i]
        return inertial + f'<geom type="box" pos="{_xyz((0.0, -length / 2.0))}" size="{_f(w / 4)} {_f(w / 2)} {_f(length / 2)}"/>'
    heel, thickness = leg.heel, leg.sole_thickness
    return inertial + (
        f'<geom type="box" pos="{_xyz((-thickness / 2.0, -leg.lengths[i] + heel / 2.0))}" '
        f'size="{_f(thickness / 2)} {_f(w / 2)} {_f(heel / 2)}"/>'
    )


class MujocoMonopod:
    """The monopod standing at the jumping posture in MuJoCo (as
    :class:`repro.takuma.sim.bullet.Monopod`, with the same keywords).

    ``clamped`` holds the trunk still (the force measurement of the paper's Fig. 5).
    """

    def __init__(
        self,
        params: MonopodParameters | Linkage,
        routing_points,
        *,
        body: BodyParameters | None = None,
        actuator: Actuator | None = None,
        settings: Settings | None = None,
        clamped: bool = False,
    ):
        scene.check_monopod_objects(params, body=body, actuator=actuator, settings=settings, clamped=clamped)
        self.leg = scene.leg_of(params, body)
        n = self.leg.joints
        points = as_points(routing_points, n + 1, "routing points")
        self.params = params
        self.body = BodyParameters() if body is None and not isinstance(params, Linkage) else body
        self.leg_joints = self.leg.joint_names
        self.braced: tuple[str, ...] = ()  # joints the boards keep holding after firing (brace_for_plate)
        self.actuator = Actuator(tension=params.tension) if actuator is None else actuator
        self.settings = DEFAULT_SETTINGS if settings is None else settings
        self.clamped = clamped
        self.model = mujoco.MjModel.from_xml_string(mjcf(self.leg, points, settings=self.settings))
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.body_ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name) for name in self.leg.link_names]
        self.masses = [float(m.body_mass[i]) for i in self.body_ids]
        self.total_mass = float(sum(self.masses))
        self.inertias = [float(m.body_inertia[i][1]) for i in self.body_ids]
        self.holds = {
            name: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, f"hold_{name}") for name in (*BASE_JOINTS, *self.leg_joints)
        }
        self.plate = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, "plate")
        # Initial pose: foot flat, sole on the ground, toe at x = 0 (as the PyBullet model).
        theta = np.asarray(self.leg.posture, dtype=float)
        pitch = math.pi / 2 - float(np.sum(theta))
        top = np.array([0.0, self.leg.sole_thickness + self.settings.start_height]) - rotation(pitch) @ self.leg.toe()
        self.initial = np.array([top[0], top[1], pitch, *theta])
        self.data.qpos[:] = self.initial
        self.data.qvel[:] = 0.0
        for name, value in zip((*BASE_JOINTS, *self.leg_joints), self.initial):
            # A joint equality without joint2 holds joint1 at polycoef[0].
            m.eq_data[self.holds[name], 0] = value
        mujoco.mj_forward(m, self.data)

    def _hold(self, names, on: bool) -> None:
        for name in names:
            self.data.eq_active[self.holds[name]] = on

    def brace_for_plate(self) -> None:
        """Keep the boards on joints 4…N after firing, for the force plate of a leg of N ≥ 4
        joints (as :meth:`repro.takuma.sim.bullet.Monopod.brace_for_plate`); nothing for N ≤ 3."""
        self.braced = self.leg_joints[3:]

    def weld_foot(self) -> None:
        """Weld the foot to the world where it stands (a foot bolted to a load cell); for a
        leg of two joints, pin its toe there instead (free to turn)."""
        m, d = self.model, self.data
        foot = self.body_ids[-1]
        if self.leg.joints == 2:
            # The connect's anchors: the toe in the foot's frame (from the MJCF) and in the world.
            toe = np.array([0.0, 0.0, -self.leg.lengths[-1]])
            m.eq_data[self.plate, 3:6] = d.xpos[foot] + d.xmat[foot].reshape(3, 3) @ toe
            d.eq_active[self.plate] = 1
            mujoco.mj_forward(m, d)
            return
        # The weld's relative pose: the world frame seen from the foot's frame, so that the
        # constraint is satisfied at the present pose.
        rotation_t = d.xmat[foot].reshape(3, 3).T
        quat = np.empty(4)
        mujoco.mju_negQuat(quat, d.xquat[foot])
        m.eq_data[self.plate, 0:3] = 0.0
        m.eq_data[self.plate, 3:6] = -rotation_t @ d.xpos[foot]
        m.eq_data[self.plate, 6:10] = quat
        m.eq_data[self.plate, 10] = 1.0
        d.eq_active[self.plate] = 1
        mujoco.mj_forward(m, d)

    def weld_force(self) -> tuple[float, float]:
        """World (x, z) components of the force the weld exerts on the foot, from the
        constraint forces of the last step."""
        d = self.data
        rows = np.flatnonzero((d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY) & (d.efc_id == self.plate))
        force = d.efc_force[rows[:3]]
        return float(force[0]), float(force[2])

    def plate_probe(self, mount: str):
        """What reads the force plate on a foot mounted so (:data:`~repro.takuma.sim.scene.MOUNTS`):
        :meth:`plate_force` when welded, :meth:`ground_force` when resting."""
        return self.plate_force if mount == "welded" else self.ground_force

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        """Nothing to release: the model and its data are freed with the object."""

    def plate_force(self) -> tuple[float, float]:
        """World (x, z) force of the plate on a welded foot: the weld's and, where the soft
        weld lets the sole press on the ground, the contact's."""
        (wx, wz), (gx, gz) = self.weld_force(), self.ground_force()
        return wx + gx, wz + gz

    def ground_force(self) -> tuple[float, float]:
        """Force (world x, z) that the ground exerts on the robot, from the contacts of
        the last step."""
        m, d = self.model, self.data
        total = np.zeros(3)
        local = np.zeros(6)
        for i in range(d.ncon):
            contact = d.contact[i]
            mujoco.mj_contactForce(m, d, i, local)
            # mj_contactForce gives the force in the contact frame (rows: normal, two
            # tangents), exerted on geom2 by geom1; the ground is geom 0.
            world = contact.frame.reshape(3, 3).T @ local[:3]
            total += world if contact.geom1 == 0 else -world
        return float(total[0]), float(total[2])

    def set_coordinates(self, coordinates) -> None:
        """Put the robot at ``coordinates`` (x m, z m, pitch, then the N joint angles rad: the
        monopod's hip, knee, ankle), at rest, and compute what depends on the posture (MuJoCo's
        ``mj_forward``)."""
        self.data.qpos[:] = as_vector(coordinates, 3 + self.leg.joints, "coordinates")
        self.data.qvel[:] = 0.0
        mujoco.mj_forward(self.model, self.data)

    def wire(self) -> tuple[float, np.ndarray]:
        """MuJoCo's tendon at the present posture: its length (m) and its Jacobian ∂L/∂q over
        the six coordinates (MuJoCo stores it sparse; the columns it does not list are zero)."""
        m, d = self.model, self.data
        jacobian = np.zeros(m.nv)
        start, count = m.ten_J_rowadr[0], m.ten_J_rownnz[0]
        jacobian[m.ten_J_colind[start : start + count]] = d.ten_J[start : start + count]
        return float(d.ten_length[0]), jacobian

    def wire_columns(self) -> list[int]:
        """The coordinates (indices) whose column of the tendon Jacobian MuJoCo lists."""
        m = self.model
        start, count = m.ten_J_rowadr[0], m.ten_J_rownnz[0]
        return [int(c) for c in m.ten_J_colind[start : start + count]]

    def contact_frictions(self) -> list[float]:
        """The sliding friction MuJoCo combined for each contact of the last step (the
        pair's coefficient it uses, one entry a contact)."""
        d = self.data
        return [float(d.contact[i].friction[0]) for i in range(d.ncon)]

    def contact_count(self) -> int:
        """How many contacts MuJoCo lists at the last step (a flat sole: its box's four corners)."""
        return int(self.data.ncon)

    def pyramid_forces(self) -> np.ndarray:
        """The forces (N) on the edges of the contacts' friction pyramids at the last step,
        every edge of every contact: all alike when no friction force is left."""
        d = self.data
        return np.array(d.efc_force[d.efc_type == mujoco.mjtConstraint.mjCNSTR_CONTACT_PYRAMIDAL])

    def coordinates(self) -> np.ndarray:
        """The six coordinates (x m, z m, pitch, hip, knee, ankle rad) at the present state."""
        return np.array(self.data.qpos)

    def foot_x(self) -> float:
        """World x (m) of the foot's frame at the present state."""
        return float(self.data.xpos[self.body_ids[-1]][0])

    def set_options(self, **options) -> None:
        """Set MuJoCo's solver options (:data:`OPTIONS`: ``cone`` ``"pyramidal"`` or
        ``"elliptic"``, ``iterations``, ``tolerance``, ``noslip_iterations``, ``timestep``)
        for the steps to come."""
        for name, value in options.items():
            if name not in OPTIONS:
                raise InvalidInputError(f"option must be one of {', '.join(OPTIONS)}, got {name!r}")
            if name == "cone":
                if value not in CONES:
                    raise InvalidInputError(f"cone must be one of {', '.join(CONES)}, got {value!r}")
                value = CONES[value]
            elif name in ("iterations", "noslip_iterations"):
                value = as_count(value, name, 0, scene.MAX_SOLVER_ITERATIONS)
            elif name == "timestep":
                value = as_bounded(value, name, scene.MIN_TIMESTEP, scene.MAX_TIMESTEP, " s")
            else:
                value = as_bounded(value, name, 0.0, 1.0)
            setattr(self.model.opt, name, value)

    def options(self) -> dict:
        """The present value of every option of :meth:`set_options` (``cone`` by its name)."""
        values = {name: getattr(self.model.opt, name) for name in OPTIONS}
        values["cone"] = next(name for name, code in CONES.items() if code == values["cone"])
        return values

    def rerun_ground_force(self, duration: float, **options) -> float:
        """The magnitude (N) of the ground's force on the robot after ``duration`` s more
        steps from the present state with ``options`` (as :meth:`set_options`) changed;
        state and options are left as they were found, so that one end state can be
        rerun under several settings."""
        duration = as_bounded(duration, "duration", 0.0, scene.MAX_DURATION, " s", low_open=True)
        model, data = self.model, self.data
        saved, before = mujoco.MjData(model), self.options()
        mujoco.mj_copyData(saved, model, data)
        try:
            self.set_options(**options)
            for _ in range(int(round(duration / model.opt.timestep))):
                mujoco.mj_step(model, data)
            force = float(np.hypot(*self.ground_force()))
        finally:
            self.set_options(**before)
            mujoco.mj_copyData(data, model, saved)
        return force

    def run(self, *, record: bool = True, probe=None) -> Trajectory:
        """Settle with the boards, fire, and simulate ``duration``; returns the trajectory
        (the fields of :class:`repro.takuma.sim.scene.Trajectory`, measured as there).

        ``probe`` (e.g. :meth:`weld_force`) is called every step and its (x, z) result
        kept in ``ground_force``.
        """
        m, d = self.model, self.data
        settings, actuator = self.settings, self.actuator
        dt = settings.timestep
        if self.clamped:
            self._hold(BASE_JOINTS, True)
        self._hold(self.leg_joints, True)
        d.ctrl[0] = 0.0
        for _ in range(int(round(settings.settle_time / dt))):
            mujoco.mj_step(m, d)
        self._hold([name for name in self.leg_joints if name not in self.braced], False)
        # A probe reads constraint forces, which only mj_step2 computes: step k records the
        # reading of the step from k - 1 to k (as PyBullet's contacts read before step k).
        reading = probe() if probe is not None else None
        trajectory = Trajectory()
        rest_length = None
        steps = int(round(settings.duration / dt))
        for k in range(steps + 1):
            mujoco.mj_step1(m, d)
            length = float(d.ten_length[0])
            if rest_length is None:
                rest_length = length
            time = k * dt
            tension = wire_tension(length, rest_length, -float(d.ten_velocity[0]), time, actuator)
            if record:
                self._record(trajectory, k, time, tension, reading)
            if k == steps:
                break
            d.ctrl[0] = tension
            mujoco.mj_step2(m, d)
            if probe is not None:
                reading = probe()
        return trajectory

    def _record(self, trajectory: Trajectory, k: int, time: float, tension: float, reading) -> None:
        """Append step ``k``: as the PyBullet model records it, from
        MuJoCo's body poses, its subtree centre of mass, velocity and angular momentum."""
        m, d = self.model, self.data
        mujoco.mj_subtreeVel(m, d)
        trunk = self.body_ids[0]
        com = d.subtree_com[trunk]
        velocity = d.subtree_linvel[trunk]
        # MuJoCo's angular momentum about the subtree's centre of mass is about +y; the
        # book's planar angle turns about −y.
        momentum = -float(d.subtree_angmom[trunk][1])
        inertia = 0.0
        for mass, link_inertia, index in zip(self.masses, self.inertias, self.body_ids):
            rx, rz = d.xipos[index][0] - com[0], d.xipos[index][2] - com[2]
            inertia += link_inertia + mass * (rx * rx + rz * rz)
        frames = []
        for index in self.body_ids:
            rot = d.xmat[index]
            # xmat is row-major: column 0 (entries 0, 3, 6) is the body's x axis in the world.
            frames.append((float(d.xpos[index][0]), float(d.xpos[index][2]), float(rot[0]), float(rot[6])))
        ax, az, ac, as_ = frames[-1]
        trajectory.angular_momentum.append(momentum)
        trajectory.inertia.append(inertia)
        trajectory.time.append(time)
        trajectory.com.append((float(com[0]), float(com[2])))
        trajectory.com_velocity.append((float(velocity[0]), float(velocity[2])))
        trajectory.knee.append(frames[2][:2])
        l4, heel = self.leg.lengths[-1], self.leg.heel
        toe_x, toe_z = ax + as_ * l4, az - ac * l4
        heel_z = az + ac * (heel - l4)
        trajectory.sole_height.append(min(toe_z, heel_z) - as_ * self.leg.sole_thickness)
        trajectory.tension.append(tension)
        if reading is not None:
            trajectory.ground_force.append(reading)
        if k % self.settings.frame_every == 0:
            trajectory.frames.append((*(frame[:2] for frame in frames), (toe_x, toe_z)))
            trajectory.frame_times.append(time)


def simulate_jump(params: MonopodParameters, routing_points, **kwargs) -> tuple[JumpMetrics, Trajectory]:
    """Run one jump in MuJoCo and return its metrics and trajectory (keywords as
    :class:`MujocoMonopod`; the metrics by :func:`repro.takuma.sim.scene.metrics`)."""
    robot = MujocoMonopod(params, routing_points, **kwargs)
    trajectory = robot.run()
    return metrics(trajectory, robot.total_mass), trajectory


def plate_runs(params: MonopodParameters, routing_points, *, mount: str = "welded", **kwargs) -> tuple[Trajectory, Trajectory]:
    """The two runs of the force plate in MuJoCo (as :func:`repro.takuma.sim.bullet.plate_runs`):
    trunk clamped, under the tension and under (almost) none, :data:`~repro.takuma.leg.model.MIN_TENSION`.

    ``mount="welded"``: the foot welded where it stands; each trajectory's ``ground_force``
    holds the force of the weld and the ground on the foot (world x, z) every step
    (:meth:`MujocoMonopod.plate_force`), at :data:`PLATE_SETTINGS` unless told otherwise.
    ``"resting"``: the foot standing on the ground, held by contact and friction alone;
    ``ground_force`` holds the contacts' force (:meth:`MujocoMonopod.ground_force`), at
    :data:`RESTING_PLATE_SETTINGS` unless told otherwise.
    """
    if not isinstance(mount, str) or mount not in MOUNTS:
        raise InvalidInputError(f"mount must be one of {', '.join(MOUNTS)}, got {mount!r}")
    settings = kwargs.pop("settings", None) or (PLATE_SETTINGS if mount == "welded" else RESTING_PLATE_SETTINGS)
    return scene.run_plate(MujocoMonopod, params, routing_points, mount, settings, **kwargs)


def force_plate(
    params: MonopodParameters, routing_points, *, mount: str = "welded", average_over: float = 0.2, **kwargs
) -> tuple[float, float]:
    """The force plate's reading in MuJoCo (:func:`plate_runs`): the force (Fx, Fy) the toe
    exerts on the plate (Σk, Fy < 0 pushes down), averaged over the last ``average_over``
    s, the zero reading subtracted (as :func:`repro.takuma.sim.bullet.force_plate`)."""
    settings = kwargs.get("settings") or (PLATE_SETTINGS if mount == "welded" else RESTING_PLATE_SETTINGS)
    scene.check_monopod_objects(params, settings=settings)  # before settings.duration
    as_bounded(average_over, "average_over", 0.0, settings.duration, " s (the run's duration)", low_open=True)
    return scene.plate_reading(*plate_runs(params, routing_points, mount=mount, **kwargs), average_over, settings)
