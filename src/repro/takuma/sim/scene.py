"""What a simulated monopod is, engine apart: the leg (the monopod's, or any of N ≥ 2
joints as a :class:`~repro.takuma.leg.linkage.Linkage`, :func:`leg_of`), the wire's
forces on it (:func:`pulley_forces`), the cylinder (:class:`Actuator`), a
run's numerical settings (:class:`Settings`), what a run records
(:class:`Trajectory`) and its outcome (:class:`JumpMetrics`, :func:`metrics`), and
the virtual force plate's two runs and reading (:func:`run_plate`,
:func:`plate_reading`), which take the engine's model class.

Both engines build on this module and neither on the other: PyBullet
(:mod:`repro.takuma.sim.bullet`, the book's) and MuJoCo
(:mod:`repro.takuma.sim.mujoco`).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field, replace

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_COORDINATE, MAX_SCALAR, MAX_STIFFNESS, as_array, as_bounded, as_count, as_points, describe
from repro.takuma.leg.body import BodyParameters, monopod_linkage
from repro.takuma.leg.linkage import Linkage
from repro.takuma.leg.model import MIN_TENSION, MonopodParameters
from repro.takuma.leg.statics import check_tension

GRAVITY = 9.81


#: Longest run, settle or pressure rise time accepted (s).  A jump is over within
#: 0.6 s and the force plate reads after 1 s; 10 s leaves room for long landings
#: while keeping a run at the smallest time step to 10⁶ steps.
MAX_DURATION = 10.0

#: Smallest time step accepted (s): the convergence study goes down to 1e-4 s;
#: 1e-5 s is ten times finer, and a 10 s run at it is 10⁶ steps (minutes).
MIN_TIMESTEP = 1e-5

#: Largest time step accepted (s).  The push of a jump lasts 13–30 ms; beyond
#: 10 ms it would span one or two steps and the contact would not be resolved.
MAX_TIMESTEP = 1e-2

#: Largest number of steps of anything counted in steps (``frame_every``).
MAX_STEPS = 10**6

#: Most contact-solver iterations accepted per step: the book uses 50; beyond
#: 1000 a step costs milliseconds and the solver has long converged.
MAX_SOLVER_ITERATIONS = 1000

#: Largest gravity accepted (m/s²): ten times the Earth's; 0 (no gravity) is allowed
#: for the tests that isolate the wire's torques.
MAX_GRAVITY = 100.0

#: Highest start of the sole above the ground (m): the base's prismatic joints stop
#: at ±10 m, and a drop from 1 m already lands at 4.4 m/s.
MAX_START_HEIGHT = 1.0

#: Longest cylinder stroke accepted (m).  The robot's is 20 mm; the whole wire
#: path is about 0.3 m long, so no leg motion can use a stroke beyond 1 m.
MAX_STROKE = 1.0


@dataclass(frozen=True)
class Actuator:
    """The pneumatic cylinder (SMC CDUJB6-20DM: T = 10 N at 0.7 MPa, 20 mm stroke).

    * ``tension``: the force of the cylinder at full pressure (N);
    * ``stroke``: rod travel (m); the rod starts retracted by the wire's pull at
      its start stop and can travel ``stroke`` before it reaches its end stop;
    * ``rise_time``: time constant of the pressure rise (s); 0 is instant;
    * ``free_speed``: rod speed at which the force would fall to zero (m/s),
      force falling linearly with speed; ``inf`` is an ideal force source;
    * ``end_taper``: the force fades linearly over this last part of the stroke
      (m), instead of jumping to zero, so that the end stop is not a discontinuity;
    * ``stop_stiffness``: a wire pulled out further than at the start drags the
      rod against its start stop, modelled as a stiff spring (N/m) on top of T.

    At the end of the stroke the rod rests on its end stop: the wire goes slack if
    the leg shortens its path further and pulls again, with T, if the leg lengthens it.
    """

    tension: float = 10.0
    stroke: float = 0.020
    rise_time: float = 0.0
    free_speed: float = math.inf
    end_taper: float = 0.0005
    stop_stiffness: float = 5000.0

    def __post_init__(self):
        check_tension(self.tension)
        _number(self.stroke, "actuator stroke", 0.0, MAX_STROKE, " m", low_open=True)
        _number(self.end_taper, "actuator end_taper", 0.0, MAX_STROKE, " m", low_open=True)
        _number(self.stop_stiffness, "actuator stop_stiffness", 0.0, MAX_STIFFNESS, " N/m", low_open=True)
        _number(self.rise_time, "actuator rise_time", 0.0, MAX_DURATION, " s")
        if self.free_speed != math.inf:
            _number(self.free_speed, "actuator free_speed", 0.0, MAX_SCALAR, " m/s (or inf)", low_open=True)
        if self.end_taper >= self.stroke:
            raise InvalidInputError(f"end_taper ({self.end_taper} m) must be shorter than the stroke ({self.stroke} m)")


def _number(value, name: str, low: float, high: float, unit: str, *, low_open: bool = False) -> float:
    """A number (not a boolean) in [``low``, ``high``] (``low_open``: (``low``, ``high``])."""
    if isinstance(value, (bool, np.bool_)):
        raise InvalidInputError(f"{name} must be a number, got {value!r}")
    return as_bounded(value, name, low, high, unit, low_open=low_open)


#: How the wire acts on the simulated robot (``Settings.wire``).
WIRE_MODELS = ("points", "torques")


@dataclass(frozen=True)
class Settings:
    """Numerical settings of a run: times in s, ``gravity`` in m/s², and
    ``start_height`` (m) of the sole above the ground at the start (0: standing).

    ``wire`` is how the tension acts: ``"points"`` (the reference) as forces at
    P0…P3 along the wire's segments, ``"torques"`` as the same forces' generalised
    force on the joints, one call per step (faster; the tests show that whole jumps
    agree to round-off, see ``Monopod._steps``).
    """

    timestep: float = 1e-3
    settle_time: float = 0.2
    duration: float = 0.6
    solver_iterations: int = 50
    frame_every: int = 10
    gravity: float = GRAVITY
    start_height: float = 0.0
    wire: str = "points"

    def __post_init__(self):
        _number(self.timestep, "timestep", MIN_TIMESTEP, MAX_TIMESTEP, " s")
        _number(self.duration, "duration", 0.0, MAX_DURATION, " s", low_open=True)
        _number(self.settle_time, "settle_time", 0.0, MAX_DURATION, " s")
        as_count(self.solver_iterations, "solver_iterations", 1, MAX_SOLVER_ITERATIONS)
        as_count(self.frame_every, "frame_every", 1, MAX_STEPS)
        _number(self.gravity, "gravity", 0.0, MAX_GRAVITY, " m/s²")
        _number(self.start_height, "start_height", 0.0, MAX_START_HEIGHT, " m")
        if self.wire not in WIRE_MODELS:
            raise InvalidInputError(f"wire must be one of {', '.join(WIRE_MODELS)}, got {self.wire!r}")
        if self.duration < self.timestep:
            raise InvalidInputError(f"duration ({self.duration} s) must be at least one timestep ({self.timestep} s)")


def wire_tension(length: float, rest_length: float, rod_speed: float, time: float, actuator: Actuator) -> float:
    """Tension (N) of the wire whose path is ``length`` long, ``time`` s after firing.

    ``rest_length`` is the path length at firing (the rod at its start stop);
    ``rod_speed`` the speed at which the rod is being pulled in (m/s, positive
    while the wire shortens).
    """
    length = as_bounded(length, "length", 0.0, MAX_COORDINATE, " m")
    rest_length = as_bounded(rest_length, "rest_length", 0.0, MAX_COORDINATE, " m")
    rod_speed = as_bounded(rod_speed, "rod_speed", -MAX_SCALAR, MAX_SCALAR, " m/s")
    time = as_bounded(time, "time", 0.0, MAX_SCALAR, " s")
    if not isinstance(actuator, Actuator):
        raise InvalidInputError(f"actuator must be an Actuator, got {describe(actuator)}")
    return cylinder_tension(length, rest_length, rod_speed, time, actuator)


def cylinder_tension(length: float, rest_length: float, rod_speed: float, time: float, actuator: Actuator) -> float:
    """:func:`wire_tension` without the checks, for the engines' step loops, whose numbers
    come from the engine's state."""
    travel = rest_length - length
    force = actuator.tension
    if actuator.rise_time > 0:
        force *= 1.0 - math.exp(-time / actuator.rise_time)
    if actuator.free_speed != math.inf:
        force *= min(max(1.0 - rod_speed / actuator.free_speed, 0.0), 1.0)
    if travel < 0.0:
        return force + actuator.stop_stiffness * -travel
    remaining = actuator.stroke - travel
    if remaining <= 0.0:
        return 0.0
    if remaining < actuator.end_taper:
        return force * remaining / actuator.end_taper
    return force


def pulley_forces(points, tension: float) -> tuple[list, float]:
    """Forces (world x, z) of the wire on P0…PN and the wire's length (the engines' wire as
    point forces, :mod:`repro.takuma.sim.bullet`).

    ``points`` is a sequence of N + 1 ≥ 3 (x, z) pairs (four for the monopod).  Each
    straight segment pulls its two ends towards each other with ``tension``; the result on
    P0 is −T e1, on Pi T (ei − ei+1), on PN T eN (ei the unit vector from Pi to Pi−1).
    """
    count = len(points) if isinstance(points, (list, tuple, np.ndarray)) else 4
    points = [tuple(map(float, p)) for p in as_points(points, max(3, count), "points")]
    tension = as_bounded(tension, "tension", 0.0, MAX_SCALAR, " N")
    return segment_forces(points, tension)


def segment_forces(points, tension: float) -> tuple[list, float]:
    """:func:`pulley_forces` without the checks, for the simulation loop."""
    units, length, shortest = [], 0.0, math.inf
    for (xa, za), (xb, zb) in zip(points, points[1:]):
        dx, dz = xa - xb, za - zb
        norm = math.hypot(dx, dz)
        shortest = min(shortest, norm)
        length += norm
        units.append((dx / norm if norm else 0.0, dz / norm if norm else 0.0))
    if shortest < 1e-9:
        raise InvalidInputError("two consecutive wire points coincide: the wire has no direction there")
    forces = [(-tension * units[0][0], -tension * units[0][1])]
    for (ax, az), (bx, bz) in zip(units, units[1:]):
        forces.append((tension * (ax - bx), tension * (az - bz)))
    forces.append((tension * units[-1][0], tension * units[-1][1]))
    return forces, length


@dataclass
class Trajectory:
    """What a run records: times (s), whole-body centre of mass (x, z) and velocity,
    stick-figure frames (joint chain in world x, z), and the wire's tension."""

    time: list = field(default_factory=list)
    com: list = field(default_factory=list)
    com_velocity: list = field(default_factory=list)
    knee: list = field(default_factory=list)
    sole_height: list = field(default_factory=list)
    tension: list = field(default_factory=list)
    angular_momentum: list = field(default_factory=list)
    inertia: list = field(default_factory=list)
    ground_force: list = field(default_factory=list)
    frames: list = field(default_factory=list)
    frame_times: list = field(default_factory=list)


def check_monopod_objects(params, *, body=None, actuator=None, settings=None, clamped=False) -> None:
    """Refuse an object argument of a monopod world of the wrong type, naming it: those of
    :class:`~repro.takuma.sim.bullet.Monopod`, which :class:`repro.takuma.sim.mujoco.MujocoMonopod` shares
    (``None`` is the default of all but ``params``; ``params`` a
    :class:`~repro.takuma.leg.model.MonopodParameters` or a
    :class:`~repro.takuma.leg.linkage.Linkage`, which carries its body: ``body`` None)."""
    linkage = isinstance(params, Linkage)
    if linkage and body is not None:
        raise InvalidInputError(f"a Linkage carries its own mass properties: body must be None, got {describe(body)}")
    for name, value, kind in (
        ("params", params, MonopodParameters),
        ("body", body, BodyParameters),
        ("actuator", actuator, Actuator),
        ("settings", settings, Settings),
    ):
        if name == "params" and linkage:
            continue
        if value is not None and not isinstance(value, kind) or (value is None and name == "params"):
            raise InvalidInputError(f"{name} must be a {kind.__name__}, got {describe(value)}")
    if not isinstance(clamped, (bool, np.bool_)):
        raise InvalidInputError(f"clamped must be true or false, got {describe(clamped)}")


def leg_of(params, body=None) -> Linkage:
    """The simulated leg of a world's ``params`` and ``body`` (checked as
    :func:`check_monopod_objects`): a :class:`~repro.takuma.leg.linkage.Linkage` itself, or the
    monopod's (:func:`repro.takuma.leg.body.monopod_linkage`, ``body`` by default
    :class:`~repro.takuma.leg.body.BodyParameters`)."""
    check_monopod_objects(params, body=body)
    if isinstance(params, Linkage):
        return params
    return monopod_linkage(params, BodyParameters() if body is None else body)


#: Height (m) the sole must clear for the robot to count as airborne.
LIFT_CLEARANCE = 5e-4


@dataclass(frozen=True)
class JumpMetrics:
    """The outcome of a jump (SI units unless the name says otherwise).

    * ``lifted_off``: the robot left the ground *and* its centre of mass rose: the
      sole cleared :data:`LIFT_CLEARANCE` with the centre of mass moving up, and
      before the sole came down again the centre of mass rose above its height at
      firing.  A run that does not (the robot stays on the ground, or topples so
      that the sole swings up while the body falls) has ``lifted_off`` false and
      every other metric ``None``;
    * ``liftoff_time_s``: when the sole left the ground, from firing;
    * ``apex_rise_m``: rise of the whole-body centre of mass from firing to its
      highest point in that flight (positive whenever the robot lifted off);
    * ``drift_m``: horizontal travel of the centre of mass at the apex, + towards the toe;
    * ``push_angle_deg``: direction of the ground-reaction impulse from firing to
      lift-off, from vertical, + towards the toe;
    * ``spin_deg_s``: whole-body angular velocity about the centre of mass at
      lift-off (angular momentum / inertia), + counter-clockwise seen with the toe to
      the right (the trunk pitching backwards);
    * ``knee_path_mm``, ``knee_path_angle_deg``: the knee's displacement from firing
      to lift-off and its direction from vertical, + towards the toe.

    The metrics cannot contradict themselves: a lift-off with a metric missing,
    non-finite, a negative time or an apex no higher than the start, or a run
    without lift-off that reports a metric, is refused with
    :class:`~repro.common.errors.InvalidInputError`.
    """

    lifted_off: bool
    liftoff_time_s: float | None
    apex_rise_m: float | None
    drift_m: float | None
    push_angle_deg: float | None
    spin_deg_s: float | None
    knee_path_mm: float | None
    knee_path_angle_deg: float | None

    def __post_init__(self):
        values = {name: value for name, value in self.__dict__.items() if name != "lifted_off"}
        if not isinstance(self.lifted_off, (bool, np.bool_)):
            raise InvalidInputError(f"lifted_off must be true or false, got {self.lifted_off!r}")
        if not self.lifted_off:
            reported = sorted(name for name, value in values.items() if value is not None)
            if reported:
                raise InvalidInputError(f"a run that did not lift off has no {', '.join(reported)}")
            return
        for name, value in values.items():
            # A comparison, not math.isfinite: that converts an int to a float, and raises
            # OverflowError beyond 1.8e308 (NaN fails the comparison too).
            number = isinstance(value, (int, float)) and not isinstance(value, bool)
            if not number or not abs(value) <= sys.float_info.max:
                raise InvalidInputError(f"a run that lifted off needs a finite {name}, got {describe(value)}")
        if self.liftoff_time_s < 0:
            raise InvalidInputError(f"liftoff_time_s must not be negative, got {self.liftoff_time_s}")
        if self.apex_rise_m <= 0:
            raise InvalidInputError(f"a run whose centre of mass did not rise (apex_rise_m {self.apex_rise_m}) did not lift off")
        if self.knee_path_mm < 0:
            raise InvalidInputError(f"knee_path_mm is a distance, got {self.knee_path_mm}")

    def as_dict(self) -> dict:
        return dict(self.__dict__)


#: Every metric of a run that did not lift off: none.
NO_LIFTOFF = JumpMetrics(False, None, None, None, None, None, None, None)


def _series(trajectory: Trajectory, name: str, width: int, steps: int | None) -> np.ndarray:
    """One recorded series of ``trajectory`` as a finite float array of ``steps`` rows."""
    shape = (steps,) if width == 1 else (steps, width)
    return as_array(getattr(trajectory, name), shape, f"trajectory.{name}", MAX_SCALAR)


def metrics(trajectory: Trajectory, total_mass: float) -> JumpMetrics:
    """Jump metrics of a recorded run (see :class:`JumpMetrics`).

    Lift-off is the first step at which the sole clears :data:`LIFT_CLEARANCE` with
    the centre of mass moving up and from which, before the sole touches down
    again, the centre of mass rises above its height at firing; a run with no such
    step did not lift off (:data:`NO_LIFTOFF`).
    """
    total_mass = as_bounded(total_mass, "total_mass", 0.0, MAX_SCALAR, " kg", low_open=True)
    time = _series(trajectory, "time", 1, None)
    steps = len(time)
    if steps == 0:
        raise InvalidInputError("the trajectory has no recorded step")
    if time[0] < 0 or np.any(np.diff(time) <= 0):
        raise InvalidInputError("trajectory.time must start at or after firing and increase step by step")
    series = {"time": time}
    for name, width in (
        ("sole_height", 1),
        ("com", 2),
        ("com_velocity", 2),
        ("knee", 2),
        ("angular_momentum", 1),
        ("inertia", 1),
    ):
        series[name] = _series(trajectory, name, width, steps)
    return metrics_of_series(series, total_mass)


def metrics_of_series(series: dict[str, np.ndarray], total_mass: float) -> JumpMetrics:
    """:func:`metrics` of series already checked (arrays, as an engine's step loop
    records them: ``repro.takuma.sim.bullet.Monopod._series``)."""
    time, sole, com, velocity = series["time"], series["sole_height"], series["com"], series["com_velocity"]
    knee, momentum, inertia = series["knee"], series["angular_momentum"], series["inertia"]
    steps = len(time)
    candidates = np.flatnonzero((sole > LIFT_CLEARANCE) & (velocity[:, 1] > 0))
    index = 0
    while index < candidates.size:
        lift = int(candidates[index])
        # The flight ends when the sole touches down again.
        landed = np.flatnonzero(sole[lift:] <= LIFT_CLEARANCE)
        end = lift + int(landed[0]) if landed.size else steps
        apex = lift + int(np.argmax(com[lift:end, 1]))
        if com[apex, 1] > com[0, 1]:
            break
        index = int(np.searchsorted(candidates, end))  # no rise in this flight: the next one, if any
    else:
        return NO_LIFTOFF
    if inertia[lift] <= 0:
        raise InvalidInputError(f"trajectory.inertia must be positive, got {inertia[lift]} at lift-off")
    impulse = total_mass * (velocity[lift] - velocity[0]) + np.array([0.0, total_mass * GRAVITY * time[lift]])
    knee_move = knee[lift] - knee[0]
    spin = momentum[lift] / inertia[lift]
    return JumpMetrics(
        lifted_off=True,
        liftoff_time_s=float(time[lift]),
        apex_rise_m=float(com[apex, 1] - com[0, 1]),
        drift_m=float(com[apex, 0] - com[0, 0]),
        push_angle_deg=float(np.degrees(np.arctan2(impulse[0], impulse[1]))),
        spin_deg_s=float(np.degrees(spin)),
        knee_path_mm=float(np.hypot(*knee_move) * 1e3),
        knee_path_angle_deg=float(np.degrees(np.arctan2(knee_move[0], knee_move[1]))),
    )


#: How the virtual force plate holds the foot (:func:`~repro.takuma.sim.bullet.plate_runs`).
MOUNTS = ("welded", "resting")


#: Contact-solver iterations of a PyBullet force plate of a leg of N ≥ 4 joints (by
#: default): its boards on joints 4…N (``brace_for_plate``) and the weld converge slowly
#: under PyBullet's iterative solver, which at 50 iterations a step reads a designed
#: 4-joint leg's 4 N as 2.5 N, at 500 as 3.99 N and at 1000 within 0.03 % (MuJoCo's, at
#: its default, within 0.02 %).
BRACED_PLATE_ITERATIONS = 1000


def plate_settings(kwargs: dict, params=None) -> Settings:
    """The settings of a PyBullet force-plate run: ``kwargs["settings"]``, or a 1 s run (with
    :data:`BRACED_PLATE_ITERATIONS` for a :class:`~repro.takuma.leg.linkage.Linkage` of N ≥ 4
    joints, ``params``)."""
    braced = isinstance(params, Linkage) and params.joints >= 4
    default = Settings(duration=1.0, solver_iterations=BRACED_PLATE_ITERATIONS) if braced else Settings(duration=1.0)
    settings = kwargs.get("settings") or default
    if not isinstance(settings, Settings):
        raise InvalidInputError(f"settings must be a Settings, got {describe(settings)}")
    return settings


def run_plate(
    world,
    params: MonopodParameters,
    routing_points,
    mount: str,
    settings: Settings,
    *,
    actuator: Actuator | None = None,
    **kwargs,
) -> tuple[Trajectory, Trajectory]:
    """The force plate's two runs (:func:`~repro.takuma.sim.bullet.plate_runs`) in ``world``, a model class that
    takes :class:`~repro.takuma.sim.bullet.Monopod`'s arguments and has its ``weld_foot``, ``plate_probe`` and
    ``run`` (:class:`repro.takuma.sim.bullet.Monopod`, or
    :class:`repro.takuma.sim.mujoco.MujocoMonopod`)."""
    if mount not in MOUNTS:
        raise InvalidInputError(f"mount must be one of {', '.join(MOUNTS)}, got {mount!r}")
    # Before params.tension and replace(actuator) below, which would fail on a wrong object.
    check_monopod_objects(params, body=kwargs.get("body"), actuator=actuator, settings=settings)
    actuator = Actuator(tension=params.tension) if actuator is None else actuator
    runs = []
    for used in (actuator, replace(actuator, tension=MIN_TENSION)):
        with world(params, routing_points, clamped=True, settings=settings, actuator=used, **kwargs) as robot:
            robot.brace_for_plate()
            if mount == "welded":
                robot.weld_foot()
            runs.append(robot.run(probe=robot.plate_probe(mount)))
    return runs[0], runs[1]


def plate_reading(loaded: Trajectory, zero: Trajectory, average_over: float, settings: Settings) -> tuple[float, float]:
    """The plate's reading from its two runs (:func:`run_plate`): the force (Fx, Fy) the
    toe exerts on the plate in the paper's convention (Σk, which is the world frame with
    the foot flat; Fy < 0 pushes down), averaged over the last ``average_over`` s of the
    runs, the zero reading subtracted."""
    average_over = as_bounded(average_over, "average_over", 0.0, settings.duration, " s (the run's duration)", low_open=True)
    count = max(1, int(round(average_over / settings.timestep)))
    readings = [np.mean(np.asarray(run.ground_force[-count:]), axis=0) for run in (loaded, zero)]
    reaction = readings[0] - readings[1]
    # The plate's reaction on the foot is minus the toe's push.
    return float(-reaction[0]), float(-reaction[1])


def push_side(push_angle_deg: float) -> str:
    """Which way a push leans in words (``push_angle_deg`` of :class:`JumpMetrics`, + towards the toe)."""
    return "towards the toe" if as_bounded(push_angle_deg, "push_angle_deg", -180.0, 180.0, " deg") > 0 else "towards the heel"


def spin_sense(spin_deg_s: float) -> str:
    """Which way the robot spins in words (``spin_deg_s`` of :class:`JumpMetrics`, + the trunk pitching backwards)."""
    spin = as_bounded(spin_deg_s, "spin_deg_s", -MAX_SCALAR, MAX_SCALAR, " deg/s")
    return "the trunk pitching backwards" if spin > 0 else "the trunk pitching forwards"


def sole_turn_deg(trajectory: Trajectory) -> np.ndarray:
    """The heel-up rotation of the sole (deg, + heel up) in every stick-figure frame of a run,
    from its first frame: the angle of the line from the ankle to the toe."""
    if not isinstance(trajectory, Trajectory):
        raise InvalidInputError(f"trajectory must be a Trajectory, got {describe(trajectory)}")
    if not len(trajectory.frames):
        raise InvalidInputError("trajectory records no stick-figure frame")
    frames = as_array(trajectory.frames, (None, 5, 2), "trajectory.frames", MAX_SCALAR)
    ankle, toe = frames[:, 3], frames[:, 4]
    angle = np.degrees(np.arctan2(ankle[:, 1] - toe[:, 1], toe[:, 0] - ankle[:, 0]))
    return angle - angle[0]
