"""Designing a routing for the jump, not only for the static force: Takuma's construction
(:func:`repro.takuma.leg.construction.design`) refined with the simulation until the
simulated jump pushes in the requested direction.

**Why.** The construction makes the toe's *static* force, with the trunk held, the request.
A free jump is not static: released, the leg's links accelerate and the posture changes
before lift-off, and the ground's impulse leans away from the design (the chapter
*Designing a routing for your own leg* traces it to the links' inertia at firing).

**Conventions.** A request is Takuma Eq. (4)'s (F, ξ) in Σk: the toe pushes with
``(Fx, Fy) = −F (cos ξ, sin ξ)``.  The simulated robot stands with its foot flat, so Σk
is the world frame, the ground's reaction is ``(−Fx, −Fy)`` and the request's **push
angle** is its direction from vertical, + towards the toe: ``atan2(−Fx, −Fy)``, i.e.
90° − ξ (:func:`requested_push_deg`).  The simulated push angle is the one the book
uses everywhere: :attr:`repro.takuma.sim.scene.JumpMetrics.push_angle_deg`, the direction
of the ground-reaction impulse from firing to lift-off, from vertical, + towards the toe
(:func:`repro.takuma.sim.scene.push_side` says it in words).

**Objective.** The refined routing is the construction's routing for a *pre-compensated*
static request (F', ξ') whose simulated push angle is within ``tolerance_deg`` of the
request's.  What is varied, in this order:

1. the designed direction ξ' at the requested size F: a safeguarded secant on the error
   ``push(ξ') − requested push`` (first step with the slope −1 of a push that follows the
   design, then the secant of the last two runs, clipped to :data:`MAX_STEP_DEG`;
   regula falsi inside the narrowest bracket once the error changes sign; a direction the
   construction refuses, or whose jump does not lift off, sends the next try halfway back
   to the last one that jumped, and no later step goes past it: halfway to it instead);
2. only if that fails, the designed size: the same search at F' = m·F for each factor m
   of ``magnitudes`` in turn (default :data:`MAGNITUDE_FACTORS`), each started at the
   requested direction and, if the construction refuses it there, at the best ξ' so far.

3. only if that fails too, and unless the caller fixed them (``free``), the construction's
   free distances (N ≥ 3), one at a time, the best (F', ξ') so far held: a secant on each
   from the best routing's (first probe :data:`FREE_PROBE` longer, regula falsi inside a
   bracket, halfway back after a refusal), within :data:`FREE_RANGE`, with the jumps the
   sizes left (less the centre of mass's share when ``com_range`` is given);
4. only if that fails too, and only where the caller allows it (``com_range``, m), the
   trunk's centre of mass: the base link's moved along its body-frame x by δ within
   ±``com_range``, the best routing so far held, on a secant in δ (first probe
   ``com_range``/4 forwards, then the secant of the last two runs, regula falsi inside a
   bracket; each δ its own robot, made by :meth:`~repro.takuma.leg.robotfile.Robot.linkage`
   from the file with ``links[0].com`` stated, so it is checked as a file's is).

The free distances are the construction's (its default search for the pulleys nearest
their links at every ξ', or the caller's ``free``, held) until step 3; the posture is the robot file's,
and so is the trunk's centre of mass unless ``com_range`` lets step 4 move it
(:attr:`JumpDesign.base_com` reports the one used).  Each evaluation is one design and
one simulated jump; :data:`MAX_SIMULATIONS` bounds the jumps (each size gets an equal
share, the static design's jump included), and a request not met within the bound is returned with ``met`` false and the
best routing tried (the smallest error), never as met.  Everything is deterministic: the
same robot and request give the same tries in the same order.  PyBullet jumps restore the
settled world that :func:`repro.takuma.sim.bullet.simulate_jump` keeps between jumps of
one robot (its cache of settled states), so each try costs only the jump (about 20 ms on
the long leg; MuJoCo about 0.2 s); a direction tried twice is simulated once.

Each routing is simulated as the robot file states it (P1…P_{N−1} in Σk at the reference
posture, carried to the design posture), so ``repro jump --robot FILE --pulleys`` with the
printed pulleys reruns the reported jump.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from repro.common.errors import InfeasibleDesignError, InvalidInputError, ReproError
from repro.common.validate import MAX_JOINT_ANGLE, as_array, as_bounded, as_count, describe
from repro.takuma.leg.chain import ChainDesign, force_from_polar
from repro.takuma.leg.construction import FREE_SEARCH, MIN_BUILDABLE_SEGMENT, design
from repro.takuma.leg.model import MAX_TOE_FORCE
from repro.takuma.leg.robotfile import Robot
from repro.takuma.sim.scene import JumpMetrics

#: The engines a jump design may simulate in (those of ``repro jump --engine``).
ENGINES = ("pybullet", "mujoco")

#: Default largest gap (deg) between the simulated and the requested push angle.
TOLERANCE_DEG = 2.0

#: Default bound on the simulated jumps of one refinement.
MAX_SIMULATIONS = 32

#: Factors of the requested size F tried in turn when the direction alone does not do.
MAGNITUDE_FACTORS = (1.0, 1.25, 0.8, 1.5)

#: Largest change of ξ' (deg) in one step of the direction search.
MAX_STEP_DEG = 10.0

#: Steps of ξ' smaller than this (deg) end a direction search: it is stuck at a jump of
#: the push (the construction's best routing changing with ξ').
MIN_STEP_DEG = 0.05

#: Designs (refused ones included) a direction search may try per simulation it may run.
TRIES_PER_SIMULATION = 3

#: Largest ``com_range`` (m): the trunk's centre of mass moved by more than 10 cm is another robot.
MAX_COM_RANGE = 0.1

#: Steps of δ smaller than this fraction of ``com_range`` end the centre-of-mass search.
MIN_COM_STEP = 1e-3

#: The free-distance search's first probe: this fraction longer than the construction's choice.
FREE_PROBE = 0.2

#: The range (m) of a free distance in the free-distance search (the construction's own grid's,
#: :data:`repro.takuma.leg.construction.FREE_SEARCH`), and the step (m) below which it stops.
FREE_RANGE = (FREE_SEARCH[0], FREE_SEARCH[1])
MIN_FREE_STEP = 1e-5

#: Designed directions are kept within [XI_MARGIN_DEG, 180° − XI_MARGIN_DEG], so that
#: every designed force presses the ground.
XI_MARGIN_DEG = 1.0


def requested_push_deg(force_k) -> float:
    """The push angle (deg from vertical, + towards the toe) of a toe force (Fx, Fy) in Σk:
    the direction of the ground's reaction ``(−Fx, −Fy)`` on the simulated robot, whose foot
    stands flat (Σk is the world frame); 90° − ξ for Takuma Eq. (4)'s (F, ξ)."""
    fx, fy = as_array(force_k, (2,), "force (Fx, Fy)", MAX_TOE_FORCE, " N")
    if fx == 0 and fy == 0:
        raise InvalidInputError("a zero force has no push angle")
    return math.degrees(math.atan2(-fx, -fy))


@dataclass(frozen=True)
class Trial:
    """One evaluation of the refinement: the static request (F' [N], ξ' [rad]) designed
    for, and the simulated push angle (deg), or why there is none (``refusal``)."""

    magnitude: float
    xi: float
    push_deg: float | None
    refusal: str | None = None
    com_shift: float = 0.0
    free: tuple | None = None


@dataclass(frozen=True, eq=False)
class JumpDesign:
    """A routing designed for the jump (:func:`design_for_jump`).

    ``request`` (F [N], ξ [rad]) and its ``requested_push_deg``; ``static`` the construction's
    routing for the request and ``static_metrics`` its simulated jump; ``refined`` the routing
    for the pre-compensated request ``designed_for`` (F', ξ') and ``refined_metrics`` its jump
    (the static ones when the static design already jumps within the tolerance); ``met``:
    the refined push is within ``tolerance_deg`` of the request; ``simulations`` the jumps run,
    ``trials`` every evaluation in order; ``com_shift`` (m) how far the refined jump's trunk
    centre of mass was moved along the base's x, and ``base_com`` ((x, y) m, the base's body
    frame) that centre of mass, or None when it is the file's (``com_shift`` 0).
    """

    engine: str
    request: tuple[float, float]
    requested_push_deg: float
    tolerance_deg: float
    static: ChainDesign
    static_metrics: JumpMetrics
    refined: ChainDesign
    refined_metrics: JumpMetrics
    designed_for: tuple[float, float]
    met: bool
    simulations: int
    trials: tuple[Trial, ...]
    com_shift: float = 0.0
    base_com: tuple[float, float] | None = None

    @property
    def static_push_deg(self) -> float | None:
        return self.static_metrics.push_angle_deg

    @property
    def refined_push_deg(self) -> float | None:
        return self.refined_metrics.push_angle_deg


def jump_simulator(robot: Robot, *, engine: str = "pybullet", tension: float | None = None) -> Callable:
    """The jump of a routing of ``robot`` in ``engine``: a function of P0…P_N (Σ0, m) that
    returns the :class:`~repro.takuma.sim.scene.JumpMetrics` of
    :func:`repro.takuma.sim.bullet.simulate_jump` (or MuJoCo's), with the robot file's body and
    an actuator of ``tension`` (default the file's), as ``repro jump --robot`` runs it.  Called
    with ``com_shift`` (m), it simulates the robot of :func:`with_base_com_shift` instead."""
    if not isinstance(robot, Robot):
        raise InvalidInputError(f"robot must be a Robot (repro.takuma.leg.robotfile.load_robot), got {describe(robot)}")
    if engine not in ENGINES:
        raise InvalidInputError(f"engine must be one of {', '.join(ENGINES)}, got {describe(engine)}")
    from repro.takuma.sim.scene import Actuator

    if engine == "mujoco":  # imported here: neither engine is loaded until a jump asks for it
        from repro.takuma.sim.mujoco import simulate_jump
    else:
        from repro.takuma.sim.bullet import simulate_jump
    legs = {0.0: robot.linkage()}  # any N; refuses a file the simulation cannot build, naming file and key
    actuator = Actuator(tension=robot.chain.tension if tension is None else tension)

    def simulate(points, com_shift: float = 0.0) -> JumpMetrics:
        if com_shift not in legs:
            legs[com_shift] = with_base_com_shift(robot, com_shift).linkage()
        return simulate_jump(legs[com_shift], points, actuator=actuator)[0]

    return simulate


def with_base_com_shift(robot: Robot, shift: float) -> Robot:
    """``robot`` with its base link's centre of mass (the file's ``links[0].com``, or the
    default :meth:`~repro.takuma.leg.robotfile.Robot.linkage` places) moved by ``shift`` (m)
    along the base's body-frame x; the others as the file states them."""
    if not isinstance(robot, Robot):
        raise InvalidInputError(f"robot must be a Robot (repro.takuma.leg.robotfile.load_robot), got {describe(robot)}")
    shift = as_bounded(shift, "shift", -MAX_COM_RANGE, MAX_COM_RANGE, " m")
    x, y = robot.linkage().coms[0]
    coms = list(robot.coms) if robot.coms is not None else [None] * (robot.chain.joints + 1)
    return replace(robot, coms=((x + shift, y), *coms[1:]))


class _Runs:
    """The evaluations of one refinement: design, then simulate, each (F', ξ') once."""

    def __init__(self, robot, options, simulate, target, tolerance):
        self.robot, self.options, self.simulate = robot, options, simulate
        self.target, self.tolerance = target, tolerance
        self.done: dict[tuple, tuple] = {}
        self.trials: list[Trial] = []
        self.simulations = 0

    def error(self, metrics) -> float | None:
        if metrics is None or not metrics.lifted_off:
            return None
        return (metrics.push_angle_deg - self.target + 180.0) % 360.0 - 180.0

    def __call__(self, magnitude: float, xi_deg: float, built: ChainDesign | None = None, shift: float = 0.0,
                 free: tuple | None = None):  # fmt: skip
        """(design, metrics, error) at (F', ξ' in deg), the free distances ``free`` (m; None: the
        construction's own) and the trunk's centre of mass moved by ``shift`` (m; ``built``: its
        design, made already); design, metrics and error None when the construction refuses it,
        error None when the jump does not lift off."""
        key = (magnitude, xi_deg, shift) if free is None else (magnitude, xi_deg, shift, free)
        if key in self.done:
            return self.done[key]
        options = self.options if free is None else {**self.options, "free": list(free)}
        try:
            if built is None:
                # A trial's refusal needs no alternatives: computing them is most of its cost.
                built = design(self.robot.chain, polar=(magnitude, math.radians(xi_deg)), alternatives=False, **options)
        except ReproError as exc:
            result = (None, None, None)
            self.trials.append(Trial(magnitude, math.radians(xi_deg), None, f"{type(exc).__name__}: {exc}", shift, free))
        else:
            points = self.robot.chain.points_from_k(built.pulleys_k)  # as the robot file states the routing
            try:
                metrics = self.simulate(points, com_shift=shift) if shift else self.simulate(points)
            except ReproError as exc:  # a moved centre of mass the file's checks refuse: no jump
                self.trials.append(Trial(magnitude, math.radians(xi_deg), None, f"{type(exc).__name__}: {exc}", shift, free))
                self.done[key] = (None, None, None)
                return self.done[key]
            self.simulations += 1
            if not isinstance(metrics, JumpMetrics):
                raise InvalidInputError(f"simulate must return JumpMetrics, got {describe(metrics)}")
            result = (built, metrics, self.error(metrics))
            refusal = None if metrics.lifted_off else "did not lift off"
            self.trials.append(Trial(magnitude, math.radians(xi_deg), metrics.push_angle_deg, refusal, shift, free))
        self.done[key] = result
        return result

    def best(self):
        """The (F', ξ' deg, δ[, free]) tried whose push is nearest the request (the first of equals)."""
        scored = [(abs(r[2]), key) for key, r in self.done.items() if r[2] is not None]
        return min(scored, key=lambda item: item[0])[1] if scored else None

    def met(self, key) -> bool:
        return key is not None and abs(self.done[key][2]) <= self.tolerance


def _next_direction(tried: list, refused: list, x: float, error: float | None) -> float | None:
    """The next ξ' (deg) of the direction search, from the runs ``tried`` [(ξ', error)] that
    jumped and the directions ``refused`` (no routing, or no lift-off); ``x`` the last ξ' and
    ``error`` its error (None: refused).  None: nowhere left to go."""
    if not tried:
        return None
    last_good = tried[-1][0]
    if error is None:
        return (x + last_good) / 2
    bracketed = _regula_falsi(tried)
    if bracketed is not None:
        return bracketed
    slope = -1.0  # a push that follows the design: one degree of ξ' less leans it one degree more
    if len(tried) >= 2:
        (x1, e1), (x2, e2) = tried[-2], tried[-1]
        if x1 != x2 and -20.0 <= (e2 - e1) / (x2 - x1) <= -0.1:
            slope = (e2 - e1) / (x2 - x1)
    step = float(np.clip(-error / slope, -MAX_STEP_DEG, MAX_STEP_DEG))
    target = float(np.clip(x + step, XI_MARGIN_DEG, 180.0 - XI_MARGIN_DEG))
    # Never past a refused direction: halfway to the nearest one on the way instead.
    blocking = [r for r in refused if min(x, target) < r <= max(x, target) or (r - x) * step > 0 and abs(r - x) <= abs(step)]
    if blocking:
        nearest = min(blocking, key=lambda r: abs(r - x))
        return (x + nearest) / 2
    return target


def _regula_falsi(tried: list) -> float | None:
    """Regula falsi inside the narrowest bracket of a sign change among ``tried`` [(value, error)],
    kept a tenth of the bracket from its ends; None when no error changes sign."""
    brackets = [(a, b) for a in tried for b in tried if a[0] < b[0] and a[1] * b[1] < 0]
    if not brackets:
        return None
    (xa, ea), (xb, eb) = min(brackets, key=lambda pair: pair[1][0] - pair[0][0])
    guess = xa - ea * (xb - xa) / (eb - ea)
    return float(np.clip(guess, xa + 0.1 * (xb - xa), xb - 0.1 * (xb - xa)))


def _direction_search(runs: _Runs, magnitude: float, start: float, stop: int) -> None:
    """Search ξ' at the size ``magnitude`` from ``start`` (deg), until met, stuck, or
    ``stop`` simulations are spent in all (and at most :data:`TRIES_PER_SIMULATION` designs a
    simulation allowed)."""
    tried, refused, x = [], [], start
    for _ in range(TRIES_PER_SIMULATION * max(1, stop - runs.simulations + 1)):
        if (magnitude, x, 0.0) not in runs.done and runs.simulations >= stop:
            return
        error = runs(magnitude, x)[2]
        if error is None:
            refused.append(x)
        elif abs(error) <= runs.tolerance:
            return
        else:
            tried.append((x, error))
        following = _next_direction(tried, refused, x, error)
        if following is None or abs(following - x) < MIN_STEP_DEG or (magnitude, following, 0.0) in runs.done:
            return
        x = following


def _next_shift(tried: list, last_good: float, x: float, error: float | None, bound: float) -> float | None:
    """The next δ (m) of the centre-of-mass search from the runs ``tried`` [(δ, error)] (δ = 0,
    the best routing's jump, first); ``x`` the last δ, ``error`` its error (None: refused, then
    halfway back to ``last_good``).  None: nowhere left to go."""
    return _secant_step(tried, last_good, x, error, -bound, bound)


def _secant_step(tried: list, last_good: float, x: float, error: float | None, low: float, high: float) -> float | None:
    """The next value of a one-variable search (δ, or a free distance) within [``low``, ``high``]:
    halfway back to ``last_good`` after a refusal (``error`` None), regula falsi inside the
    narrowest bracket of a sign change among ``tried`` [(value, error)], else the secant of the
    last two.  None: nowhere left to go."""
    if error is None:
        return (x + last_good) / 2
    bracketed = _regula_falsi(tried)
    if bracketed is not None:
        return bracketed
    (x1, e1), (x2, e2) = tried[-2], tried[-1]
    if e2 == e1:
        return None
    return float(np.clip(x2 - e2 * (x2 - x1) / (e2 - e1), low, high))


def _size_search(runs: _Runs, sizes: list, xi_deg: float, limit: int, share: int) -> None:
    """The direction search at each of ``sizes`` (N) in turn, each within ``share`` jumps, until
    met or ``limit`` jumps are spent (the first share includes the static design's jump)."""
    spent = 0
    for size in sizes:
        if runs.met(runs.best()) or runs.simulations >= limit:
            return
        stop = min(limit, spent + share)
        for start in dict.fromkeys((xi_deg, runs.best()[1])):  # the request's direction, else the best so far
            if runs(size, start)[0] is not None:  # a routing to start from (simulated: at most one a size)
                _direction_search(runs, size, start, stop)
                break
        spent = runs.simulations


def _free_search(runs: _Runs, stop: int) -> None:
    """Vary the construction's free distances of the best routing so far, one at a time (a secant
    on each, from the best so far; first probe :data:`FREE_PROBE` longer), its (F', ξ') held,
    until met, stuck, or ``stop`` simulations are spent in all."""
    for index in range(len(runs.done[runs.best()][0].free)):
        best = runs.best()
        magnitude, xi_deg = best[:2]
        built, _, error = runs.done[best]
        start = tuple(float(v) for v in built.free)
        low, high = FREE_RANGE
        tried, last_good, x = [(start[index], error)], start[index], start[index] * (1 + FREE_PROBE)
        for _ in range(TRIES_PER_SIMULATION * max(1, stop - runs.simulations + 1)):
            free = start[:index] + (x,) + start[index + 1 :]
            if runs.met(runs.best()) or runs.simulations >= stop or (magnitude, xi_deg, 0.0, free) in runs.done:
                break
            error = runs(magnitude, xi_deg, free=free)[2]
            if error is not None:
                tried.append((x, error))
                last_good = x
            following = _secant_step(tried, last_good, x, error, low, high)
            if following is None or abs(following - x) < MIN_FREE_STEP:
                break
            x = following
        if runs.met(runs.best()) or runs.simulations >= stop:
            return


def _com_search(runs: _Runs, bound: float, stop: int) -> None:
    """Move the trunk's centre of mass by δ within ±``bound`` (m), the best routing so far held,
    until met, stuck, or ``stop`` simulations are spent in all."""
    best = runs.best()
    magnitude, xi_deg = best[:2]
    built, _, error = runs.done[best]
    tried, last_good, x = [(0.0, error)], 0.0, bound / 4  # a first probe, forwards: no slope is known
    for _ in range(TRIES_PER_SIMULATION * max(1, stop - runs.simulations + 1)):
        if (magnitude, xi_deg, x) in runs.done or runs.simulations >= stop:
            return
        error = runs(magnitude, xi_deg, built, shift=x)[2]
        if error is not None:
            if abs(error) <= runs.tolerance:
                return
            tried.append((x, error))
            last_good = x
        following = _next_shift(tried, last_good, x, error, bound)
        if following is None or abs(following - x) < MIN_COM_STEP * bound:
            return
        x = following


def _check_options(polar, engine, tolerance_deg, max_simulations, magnitudes, simulate, com_range) -> tuple:
    magnitude, xi = as_array(polar, (2,), "polar (F, xi)", MAX_TOE_FORCE)
    as_bounded(magnitude, "F", 0.0, MAX_TOE_FORCE, " N", low_open=True)
    as_bounded(xi, "xi", -MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, " rad")
    if engine not in ENGINES:
        raise InvalidInputError(f"engine must be one of {', '.join(ENGINES)}, got {describe(engine)}")
    tolerance = as_bounded(tolerance_deg, "tolerance_deg", 0.0, 90.0, " deg", low_open=True)
    limit = as_count(max_simulations, "max_simulations", 1, 1000)
    factors = as_array(magnitudes, (None,), "magnitudes", 10.0, low=0.0, low_open=True)
    if factors.size == 0 or factors[0] != 1.0:
        raise InvalidInputError(f"magnitudes must start with 1.0 (the requested size), got {describe(magnitudes)}")
    if simulate is not None and not callable(simulate):
        raise InvalidInputError(f"simulate must be a function of the routing points or None, got {describe(simulate)}")
    if com_range is not None:
        com_range = as_bounded(com_range, "com_range", 0.0, MAX_COM_RANGE, " m", low_open=True)
    return float(magnitude), float(xi), tolerance, limit, tuple(map(float, factors)), com_range


def design_for_jump(
    robot: Robot,
    polar,
    *,
    statics: str = "wire",
    tension: float | None = None,
    free=None,
    min_segment: float = MIN_BUILDABLE_SEGMENT,
    engine: str = "pybullet",
    tolerance_deg: float = TOLERANCE_DEG,
    max_simulations: int = MAX_SIMULATIONS,
    magnitudes=MAGNITUDE_FACTORS,
    simulate: Callable | None = None,
    com_range: float | None = None,
) -> JumpDesign:
    """The routing of ``robot`` whose simulated jump pushes in the direction of ``polar`` =
    (F [N], ξ [rad]) of Takuma Eq. (4), within ``tolerance_deg`` (see the module's docstring
    for the objective, the conventions and the search).

    ``statics``, ``tension``, ``free`` and ``min_segment`` are the construction's
    (:func:`repro.takuma.leg.construction.design`); ``engine`` one of :data:`ENGINES`;
    ``max_simulations`` bounds the simulated jumps; ``magnitudes`` the factors of F tried
    (the first 1.0).  ``com_range`` (m, at most :data:`MAX_COM_RANGE`; None, the default: never)
    lets the trunk's centre of mass move along the base's x within ± it when direction and size
    do not meet the request (then each stage gets an equal share of the jumps).  ``simulate``
    replaces the engine: a function of P0…P_N (Σ0) returning
    :class:`~repro.takuma.sim.scene.JumpMetrics` (default :func:`jump_simulator`), called with
    the keyword ``com_shift`` (m) for a moved centre of mass.  The
    request's own design is refused as :func:`~repro.takuma.leg.construction.design` refuses
    it; a static design that does not lift off raises
    :class:`~repro.common.errors.InfeasibleDesignError`.
    """
    magnitude, xi, tolerance, limit, factors, com_range = _check_options(
        polar, engine, tolerance_deg, max_simulations, magnitudes, simulate, com_range)  # fmt: skip
    if simulate is None:
        simulate = jump_simulator(robot, engine=engine, tension=tension)
    elif not isinstance(robot, Robot):
        raise InvalidInputError(f"robot must be a Robot (repro.takuma.leg.robotfile.load_robot), got {describe(robot)}")
    options = {"statics": statics, "tension": tension, "free": free, "min_segment": min_segment}
    static = design(robot.chain, polar=(magnitude, xi), **options)  # the request's own refusal, if any
    target = requested_push_deg(force_from_polar(magnitude, xi))
    runs = _Runs(robot, options, simulate, target, tolerance)
    xi_deg = math.degrees(xi)
    first = runs(magnitude, xi_deg, static)
    if first[2] is None:
        raise InfeasibleDesignError(f"the static design for F = {magnitude:g} N, xi = {xi:g} rad does not lift off "
                                    f"in {engine}: there is no jump to refine")  # fmt: skip
    stages = len(factors) + (com_range is not None)  # each stage's share of the jumps, the static one included
    _size_search(runs, [factor * magnitude for factor in factors], xi_deg, limit, share := max(1, limit // stages))
    if free is None and not runs.met(runs.best()) and robot.chain.joints > 2:  # the com stage keeps its share
        _free_search(runs, limit - (share if com_range is not None else 0))
    if com_range is not None and not runs.met(runs.best()) and runs.simulations < limit:
        _com_search(runs, com_range, limit)
    best = runs.best()
    refined, refined_metrics, _ = runs.done[best]
    base_com = tuple(with_base_com_shift(robot, best[2]).linkage().coms[0]) if best[2] else None
    return JumpDesign(
        engine, (magnitude, xi), target, tolerance, static, first[1], refined, refined_metrics,
        (best[0], math.radians(best[1])), runs.met(best), runs.simulations, tuple(runs.trials), best[2], base_com,
    )  # fmt: skip
