"""The monopod in both engines, side by side: PyBullet (:mod:`repro.takuma.sim.bullet`,
the book's point-force wire) and MuJoCo (:mod:`repro.takuma.sim.mujoco`, MuJoCo's own
tendon), run on the same routings and compared by criteria stated before the runs.

This module is the only one that knows both engines (neither engine's module
imports the other, ``tests/test_architecture.py``).  It runs a routing in either
engine (:data:`RUNS`), tabulates the jumps (:func:`jump_frame`), words the
comparison of two runs (:func:`verdicts`, :data:`TOLERANCES`), splits their
differences into those of the time step, the friction cone and the engine
(:func:`largest_gaps`), and probes why a foot resting on the force plate is held
after its fall in PyBullet and not in MuJoCo (:func:`caught_leg`,
:func:`resting_mujoco`, :func:`reruns`, :func:`flat_landing`).  Everything here is
beyond the paper: it compares the book's two simulations, not the paper's
measurements.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro.common.bullet import pybullet
from repro.common.errors import InvalidInputError
from repro.common.validate import as_bounded, as_count, as_points, describe
from repro.takuma.leg.body import JOINT_LIMITS, BodyParameters
from repro.takuma.leg.model import MonopodParameters
from repro.takuma.sim import bullet, scene
from repro.takuma.sim import mujoco as mj
from repro.takuma.sim.scene import JumpMetrics, Settings, Trajectory
from repro.takuma.studies import VERTICAL_TOLERANCE_DEG

#: The two engines by the names the tables use.
ENGINES = ("PyBullet", "MuJoCo")


@dataclass(frozen=True)
class Tolerances:
    """What counts as agreement of two runs of one routing (:func:`verdicts`): push
    directions within ``push_deg``; lift-off times within ``liftoff_s`` s (three steps of
    the PyBullet run), apex rises within ``apex`` (relative) and drifts within
    ``drift_m`` m; a push is vertical within ``vertical_deg`` of vertical (the book's
    band, :data:`repro.takuma.studies.VERTICAL_TOLERANCE_DEG`)."""

    push_deg: float = 5.0
    liftoff_s: float = 0.003
    apex: float = 0.15
    drift_m: float = 0.010
    vertical_deg: float = VERTICAL_TOLERANCE_DEG

    def __post_init__(self):
        for name in ("push_deg", "liftoff_s", "apex", "drift_m", "vertical_deg"):
            as_bounded(getattr(self, name), name, 0.0, 90.0 if name.endswith("deg") else 1.0, low_open=True)


#: The tolerances the engines chapter states before its runs.
TOLERANCES = Tolerances()

#: The jump metrics a table shows: field of :class:`~repro.takuma.sim.scene.JumpMetrics` → (column, scale from SI).
METRICS = {
    "liftoff_time_s": ("lift-off [ms]", 1e3),
    "apex_rise_m": ("apex rise [mm]", 1e3),
    "drift_m": ("drift [mm]", 1e3),
    "push_angle_deg": ("push [deg]", 1.0),
    "spin_deg_s": ("spin [deg/s]", 1.0),
}

#: The columns' formats in the chapter's tables.
FORMATS = {
    "lift-off [ms]": "{:.2f}",
    "apex rise [mm]": "{:.1f}",
    "drift [mm]": "{:.1f}",
    "push [deg]": "{:.1f}",
    "spin [deg/s]": "{:.0f}",
}


def _params(params) -> MonopodParameters:
    if not isinstance(params, MonopodParameters):
        raise InvalidInputError(f"params must be MonopodParameters, got {describe(params)}")
    return params


def _trajectory(trajectory, name: str = "trajectory") -> Trajectory:
    if not isinstance(trajectory, Trajectory):
        raise InvalidInputError(f"{name} must be a Trajectory, got {describe(trajectory)}")
    return trajectory


def _settings(timestep) -> Settings:
    """Settings at ``timestep`` s with a stick-figure frame every 10 ms."""
    timestep = as_bounded(timestep, "timestep", scene.MIN_TIMESTEP, scene.MAX_TIMESTEP, " s")
    return Settings(timestep=timestep, frame_every=max(1, round(0.01 / timestep)))


def sliding_ratio(trajectory: Trajectory, total_mass: float) -> float:
    """The largest ``|Fx| / Fz`` of the ground's force on the sole between firing and lift-off,
    over the steps where it presses (Fz above 1 mN): the friction coefficient the
    contact reaches when the toe slides.  ``trajectory.ground_force`` must hold the
    ground's force every step (a run with ``probe=robot.ground_force``)."""
    _trajectory(trajectory)
    result = scene.metrics(trajectory, total_mass)
    if not result.lifted_off:
        raise InvalidInputError("the run did not lift off: it has no push to take a ratio over")
    time = np.asarray(trajectory.time)
    force = np.asarray(trajectory.ground_force, dtype=float).reshape(-1, 2)
    if len(force) != len(time):
        raise InvalidInputError(f"trajectory.ground_force needs one reading a step ({len(time)}), got {len(force)}")
    force = force[(time > 0) & (time <= result.liftoff_time_s)]
    pressing = force[:, 1] > 1e-3
    if not pressing.any():
        raise InvalidInputError("the ground never presses on the sole between firing and lift-off")
    return float(np.max(np.abs(force[pressing, 0]) / force[pressing, 1]))


def deepest_sinking(result: JumpMetrics, trajectory: Trajectory) -> float:
    """How deep (m) the sole sinks into the ground at most from the start of the record
    to lift-off (the negative of the lowest ``sole_height`` of the trajectory)."""
    if not isinstance(result, JumpMetrics) or not result.lifted_off:
        raise InvalidInputError(f"result must be the JumpMetrics of a run that lifted off, got {describe(result)}")
    _trajectory(trajectory)
    pushing = np.asarray(trajectory.time) <= result.liftoff_time_s
    return float(-np.min(np.asarray(trajectory.sole_height)[pushing]))


def bullet_frictions(params: MonopodParameters, points, *, body: BodyParameters | None = None) -> dict:
    """What PyBullet uses in the jump of ``points``: the ground's and the foot's friction
    coefficients as PyBullet reports them, their product (Bullet multiplies the two
    bodies' coefficients), and the toe's :func:`sliding_ratio`."""
    with bullet.Monopod(_params(params), points, body=body) as robot:
        ground = pybullet.getDynamicsInfo(robot.ground, -1, physicsClientId=robot.client)[1]
        foot = pybullet.getDynamicsInfo(robot.robot, bullet.FOOT_LINK, physicsClientId=robot.client)[1]
        ratio = sliding_ratio(robot.run(probe=robot.ground_force), robot.total_mass)
    return {"ground": ground, "foot": foot, "pair": ground * foot, "sliding_ratio": ratio}


def mujoco_frictions(params: MonopodParameters, points) -> dict:
    """What MuJoCo uses in the jump of ``points``: the friction it combined for every
    contact of the run (``pairs``, a set) and the toe's :func:`sliding_ratio`."""
    robot = mj.MujocoMonopod(_params(params), points)
    used = set()

    def probe():
        used.update(robot.contact_frictions())
        return robot.ground_force()

    ratio = sliding_ratio(robot.run(probe=probe), robot.total_mass)
    return {"pairs": used, "sliding_ratio": ratio}


def bullet_jump(params: MonopodParameters, points, *, timestep: float | None = None, friction: float | None = None):
    """The jump of ``points`` in PyBullet, (metrics, trajectory): at the book's settings,
    or at ``timestep`` s, or with the sole–ground pair at ``friction``."""
    settings = None if timestep is None else _settings(timestep)
    body = None if friction is None else BodyParameters(friction=friction)
    return bullet.simulate_jump(_params(params), points, settings=settings, body=body)


def mujoco_jump(params: MonopodParameters, points, *, timestep: float | None = None, cone: str = "pyramidal"):
    """The jump of ``points`` in MuJoCo, (metrics, trajectory): at ``timestep`` s
    (default :data:`repro.takuma.sim.mujoco.DEFAULT_SETTINGS`), with MuJoCo's friction
    ``cone`` (``"pyramidal"``, its default, or ``"elliptic"``)."""
    settings = mj.DEFAULT_SETTINGS if timestep is None else _settings(timestep)
    robot = mj.MujocoMonopod(_params(params), points, settings=settings)
    robot.set_options(cone=cone)
    trajectory = robot.run()
    return scene.metrics(trajectory, robot.total_mass), trajectory


#: The runs the chapter compares, by name: each a function of (params, points) → (metrics, trajectory).
RUNS = {
    "PyBullet": lambda params, points: bullet_jump(params, points),
    "MuJoCo": lambda params, points: mujoco_jump(params, points),
    "PyBullet, book's step": lambda params, points: bullet_jump(params, points),
    "PyBullet, MuJoCo's step": lambda params, points: bullet_jump(params, points, timestep=mj.DEFAULT_SETTINGS.timestep),
    "MuJoCo, elliptic cone": lambda params, points: mujoco_jump(params, points, cone="elliptic"),
}


def jump_frame(params: MonopodParameters, designs: dict, runs=("PyBullet", "MuJoCo")) -> pd.DataFrame:
    """One row per routing of ``designs`` (name → P0…P3) and run of ``runs`` (names of
    :data:`RUNS`): the :data:`METRICS` in the tables' units, the run's metrics in
    ``_result`` and its trajectory in ``_trajectory``."""
    _params(params)
    if not isinstance(designs, dict) or not designs:
        raise InvalidInputError(f"designs must be a non-empty dict (name → P0…P3), got {describe(designs)}")
    unknown = [name for name in runs if name not in RUNS] if isinstance(runs, (list, tuple)) else runs
    if not isinstance(runs, (list, tuple)) or not runs or unknown:
        raise InvalidInputError(f"runs must be a non-empty list of names of RUNS, got {describe(runs)}")
    rows = []
    for name, points in designs.items():
        points = as_points(points, 4, f"designs[{name!r}]")
        for run in runs:
            result, trajectory = RUNS[run](params, points)
            if not result.lifted_off:
                raise InvalidInputError(f"the {run} run of {name!r} did not lift off: it has no metrics to compare")
            shown = {label: getattr(result, key) * scale for key, (label, scale) in METRICS.items()}
            rows.append({"routing": name, "engine": run, **shown, "_result": result, "_trajectory": trajectory})
    return pd.DataFrame(rows)


def _frame(frame, runs) -> pd.DataFrame:
    if not isinstance(frame, pd.DataFrame) or not {"routing", "engine", "_result"} <= set(frame.columns):
        raise InvalidInputError(f"frame must be a table of jump_frame, got {describe(frame)}")
    missing = [run for run in runs if run not in set(frame.engine)]
    if missing:
        raise InvalidInputError(f"frame holds no run {missing}")
    return frame


def result_of(frame: pd.DataFrame, routing: str, engine: str) -> JumpMetrics:
    """The metrics of ``routing``'s run ``engine`` in a :func:`jump_frame` table."""
    _frame(frame, (engine,))
    rows = frame[(frame.routing == routing) & (frame.engine == engine)]
    if len(rows) != 1:
        raise InvalidInputError(f"frame holds {len(rows)} runs {engine!r} of routing {routing!r}, not one")
    return rows.iloc[0]["_result"]


def verdicts(frame: pd.DataFrame, first: str, second: str, tolerances: Tolerances = TOLERANCES) -> pd.DataFrame:
    """One row per routing of ``frame`` (:func:`jump_frame`): each criterion of
    ``tolerances`` worded for runs ``first`` and ``second``, with ``_push`` (their push
    directions' difference, deg), ``_conclusions`` (both lift off, same verdict vertical
    or not, spins of one sign) and ``_details`` (lift-off, apex and drift agree)."""
    _frame(frame, (first, second))
    if not isinstance(tolerances, Tolerances):
        raise InvalidInputError(f"tolerances must be Tolerances, got {describe(tolerances)}")
    t, rows = tolerances, []
    for name in dict.fromkeys(frame.routing):
        a, b = result_of(frame, name, first), result_of(frame, name, second)
        vertical_a = abs(a.push_angle_deg) <= t.vertical_deg
        same_vertical = vertical_a == (abs(b.push_angle_deg) <= t.vertical_deg)
        push = abs(a.push_angle_deg - b.push_angle_deg)
        same_spin = np.sign(a.spin_deg_s) == np.sign(b.spin_deg_s)
        agree = {
            "lift-off": abs(a.liftoff_time_s - b.liftoff_time_s) <= t.liftoff_s,
            "apex": abs(a.apex_rise_m / b.apex_rise_m - 1) <= t.apex,
            "drift": abs(a.drift_m - b.drift_m) <= t.drift_m,
        }
        rows.append({
            "routing": name,
            "both lift off": "yes",  # jump_frame keeps only runs that lifted off
            "vertical or not": ("both vertical" if vertical_a else "both not vertical") if same_vertical else "differ",
            "push directions": f"{'within' if push <= t.push_deg else 'apart by more than'} {t.push_deg:g}° ({push:.1f}°)",
            "spin": "same sign" if same_spin else "opposite signs",
            "lift-off, apex, drift": ", ".join(f"{key} {'agrees' if ok else 'differs'}" for key, ok in agree.items()),
            "_push": push, "_conclusions": bool(same_vertical and same_spin), "_details": all(agree.values()),
        })  # fmt: skip
    return pd.DataFrame(rows)


#: The differences :func:`largest_gaps` reports: column → (column of :func:`jump_frame`, relative).
GAPS = {
    "push [deg]": ("push [deg]", False),
    "lift-off [ms]": ("lift-off [ms]", False),
    "apex rise [%]": ("apex rise [mm]", True),
    "drift [mm]": ("drift [mm]", False),
    "spin [%]": ("spin [deg/s]", True),
}


def _columns(frame, first, second, column):
    _frame(frame, (first, second))
    a = frame[frame.engine == first].set_index("routing")[column]
    b = frame[frame.engine == second].set_index("routing")[column]
    return a, b


def largest_gaps(frame: pd.DataFrame, what: str, first: str, second: str) -> dict:
    """The largest difference over the routings of ``frame`` (:func:`jump_frame`) between
    runs ``first`` and ``second``, metric by metric (:data:`GAPS`; apex and spin relative,
    in %), with ``what`` (the thing the two runs differ in) and the runs compared."""
    gaps = {"what differs": str(what), "runs compared": f"{first} / {second}"}
    for label, (column, relative) in GAPS.items():
        a, b = _columns(frame, first, second, column)
        gaps[label] = float(((b / a - 1).abs() * 100).max() if relative else (b - a).abs().max())
    return gaps


def largest_apex_gap(frame: pd.DataFrame, first: str, second: str) -> str:
    """The routing whose apex rise differs most, relatively, between runs ``first`` and ``second``."""
    a, b = _columns(frame, first, second, "apex rise [mm]")
    return (b / a - 1).abs().idxmax()


def sole_range(trajectory: Trajectory) -> tuple[float, float]:
    """The highest height (m) of the sole above the ground during a run, and its height at the end."""
    heights = _trajectory(trajectory).sole_height
    if not len(heights):
        raise InvalidInputError("trajectory records no sole height")
    return max(heights), heights[-1]


#: The knee's upper limit (rad): the straight leg, in both engines' models.
KNEE_STRAIGHT = JOINT_LIMITS[1][1]

#: The resting plate's run (:func:`repro.takuma.sim.bullet.plate_runs`), which :func:`caught_leg` repeats.
PLATE_RUN = Settings(duration=1.0)


def _change(robot, change, settings) -> None:
    """Set one PyBullet change of :func:`caught_leg` on ``robot``'s world."""
    if change is None:
        pybullet.changeDynamics(robot.robot, bullet.LEG_JOINTS[1], jointUpperLimit=math.pi, physicsClientId=robot.client)
    else:
        pybullet.setPhysicsEngineParameter(physicsClientId=robot.client, **change)


def caught_leg(params: MonopodParameters, points, *, iterations=(50, 100, 200), after_steps: int = 20) -> dict:
    """The resting plate's loaded run in PyBullet (trunk clamped, foot on the ground), its
    end state, and the force on the foot ``after_steps`` steps later with one thing
    changed: the solver's ``iterations`` (each count in turn), half the time step, or
    the knee's upper limit removed so that a straight leg can fold forwards.

    Returns ``end`` (the ground's force (x, z) at the end, N), ``tension`` (the wire's
    at the end), ``depth_mm`` (the sole's deepest penetration), ``knee_past_deg`` (the
    knee beyond its straight limit), ``line_deg`` (the hip–ankle line from vertical, +
    towards the toe), ``force_deg`` (the force's direction from vertical),
    ``loop_residual_n`` (the clamp's x and z motor forces against the plate's force
    less the robot's weight) and ``after`` (change → the magnitude of the force on the foot, N)."""
    _params(params)
    iterations = [as_count(n, "iterations", 1, scene.MAX_SOLVER_ITERATIONS) for n in iterations]
    after_steps = as_count(after_steps, "after_steps", 1, 10_000)
    settings = PLATE_RUN
    with bullet.Monopod(params, points, clamped=True, settings=settings) as robot:
        c, body = robot.client, robot.robot
        run = robot.run(probe=robot.ground_force)
        q = [pybullet.getJointState(body, j, physicsClientId=c)[0] for j in range(6)]
        clamp = [pybullet.getJointState(body, j, physicsClientId=c)[3] for j in bullet.BASE_JOINTS[:2]]  # x, z motors
        depth = -min(contact[8] for contact in pybullet.getContactPoints(body, robot.ground, physicsClientId=c))
        state = pybullet.saveState(physicsClientId=c)
        changes = {**{f"{n} iterations": {"numSolverIterations": n} for n in iterations},
                   "half step": {"fixedTimeStep": settings.timestep / 2}, "knee unlimited": None}  # fmt: skip
        after = {}
        for name, change in changes.items():
            pybullet.restoreState(stateId=state, physicsClientId=c)
            _change(robot, change, settings)
            for _ in range(after_steps):
                pybullet.stepSimulation(physicsClientId=c)
            after[name] = float(np.hypot(*robot.ground_force()))
            # Back to the run's settings: the world goes back to the pool for the next robot.
            pybullet.setPhysicsEngineParameter(fixedTimeStep=settings.timestep, numSolverIterations=settings.solver_iterations,
                                               physicsClientId=c)  # fmt: skip
        pybullet.removeState(state, physicsClientId=c)
        weight = robot.total_mass * settings.gravity
    fx, fz = run.ground_force[-1]
    # The line from hip to ankle: thigh and shank hang along -y of their frames, turned by pitch + hip and + knee.
    thigh, shank = q[2] + q[3], q[2] + q[3] + q[4]
    l2, l3 = params.lengths[1:3]
    line = (l2 * math.sin(thigh) + l3 * math.sin(shank), -l2 * math.cos(thigh) - l3 * math.cos(shank))
    return {"end": (fx, fz), "tension": run.tension[-1], "depth_mm": depth * 1e3,
            "knee_past_deg": math.degrees(q[4] - KNEE_STRAIGHT),
            "line_deg": math.degrees(math.atan2(line[0], -line[1])), "force_deg": math.degrees(math.atan2(-fx, fz)),
            "loop_residual_n": float(np.hypot(fx + clamp[0], fz + clamp[1] - weight)), "after": after}  # fmt: skip


def resting_mujoco(params: MonopodParameters, points, **options):
    """The resting plate's loaded run in MuJoCo (:func:`repro.takuma.sim.mujoco.plate_runs`'
    first run) with MuJoCo's ``options`` (:meth:`~repro.takuma.sim.mujoco.MujocoMonopod.set_options`)
    and each step's contacts logged: (robot at its end state, trajectory, log), the log one
    (contact count, foot x m, ground force (x, z) N) a step."""
    robot = mj.MujocoMonopod(_params(params), points, clamped=True, settings=mj.RESTING_PLATE_SETTINGS)
    robot.set_options(**options)
    log = []

    def probe():
        force = robot.ground_force()
        log.append((robot.contact_count(), robot.foot_x(), force))
        return force

    return robot, robot.run(probe=probe), log


def reruns(robot: mj.MujocoMonopod, *, iterations=(50, 100, 200), duration: float = 0.02) -> list[float]:
    """The magnitude (N) of the force on the foot ``duration`` s after ``robot``'s present state, rerun with each
    solver iteration count (and no early stop), then with half the step."""
    if not isinstance(robot, mj.MujocoMonopod):
        raise InvalidInputError(f"robot must be a MujocoMonopod, got {describe(robot)}")
    forces = [robot.rerun_ground_force(duration, iterations=n, tolerance=0.0) for n in iterations]
    return forces + [robot.rerun_ground_force(duration, timestep=robot.options()["timestep"] / 2)]


def flat_landing(log) -> tuple[float, float]:
    """From the step where the sole last came down on its box's four corners (a
    :func:`resting_mujoco` log): the largest friction force (N) since, and how far (m)
    the foot slid since."""
    if not isinstance(log, list) or not log:
        raise InvalidInputError(f"log must be a non-empty list of resting_mujoco, got {describe(log)}")
    counts = np.array([count for count, _, _ in log])
    others = np.flatnonzero(counts != 4)
    if not len(others) or others[-1] + 1 >= len(log):
        raise InvalidInputError("the log has no flat landing: the sole never ends on four corners after another count")
    first = int(others[-1]) + 1
    return max(abs(force[0]) for _, _, force in log[first:]), abs(log[-1][1] - log[first][1])
