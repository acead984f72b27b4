"""What a simulated finger is, engine apart: the phalanges' bodies (:class:`Body`), the
obstacle (:class:`Cylinder`), a run's numerical settings (:class:`Settings`), the
commanded bend (:func:`ramp`) and the bounds of all of them.

Both engines build on this module and neither on the other: PyBullet
(:mod:`repro.ozawa.fingers.bullet`, the book's) and MuJoCo
(:mod:`repro.ozawa.fingers.mujoco`).
"""

from __future__ import annotations

from dataclasses import dataclass

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_VALUE, as_array, as_bounded, as_count
from repro.ozawa.fingers.model import PHALANGES

# Physical bounds of the simulated finger's inputs.

#: Smallest and largest size (m) of a phalanx (length, width, thickness) or of the
#: obstacle's radius: the book's phalanges are 10–45 mm; under a millimetre no
#: printed phalanx carries a pulley, and a metre or more is a size given in mm.
MIN_SIZE, MAX_SIZE = 1e-3, 1.0

#: Largest density (kg/m³) of a phalanx: osmium, the densest solid, is 2.26·10⁴.
MAX_DENSITY = 2.3e4

#: Largest mass (kg) of one phalanx, as the monopod's
#: :data:`repro.takuma.leg.linkage.MAX_LINK_MASS`: the book's are 2–8 g, and 10 kg is no
#: finger that millimetre tendons move.
MAX_PHALANX_MASS = 10.0

#: Friction coefficient of the obstacle (cylinder) body.  Bullet multiplies the two
#: bodies' coefficients, so with 1.0 the pair's coefficient is the phalanges'
#: (``FingerBody.friction``).
OBSTACLE_FRICTION = 1.0

#: Largest contact friction coefficient: real pairs of materials stay below about 2
#: (as the monopod's :data:`repro.takuma.leg.linkage.MAX_FRICTION`).
MAX_FRICTION = 10.0

#: Largest joint damping (N·m·s/rad): 2000 times the book's 5·10⁻⁴; under the book's
#: stiffest joint (a 2000 N/m servo on a 5 mm pulley, 0.05 N·m/rad) it is a time
#: constant of 20 s per bend, a finger that no longer moves within any run here.
MAX_DAMPING = 1.0

#: Time steps accepted (s).  The book's 0.2 ms keeps the stiffest joint (about
#: 650 rad/s) well inside the stable range of the integrator (ω·dt < 2); at 1 ms
#: ω·dt is 0.65 and beyond that a stiffer finger would not be resolved; a step
#: finer than 1 µs only multiplies the steps (see :data:`MAX_STEPS`).
MIN_TIMESTEP, MAX_TIMESTEP = 1e-6, 1e-3

#: Longest simulated run (s): the book's longest is 8.5 s (the Fig. 9 study).
MAX_DURATION = 100.0

#: Most steps of one run: a step costs about 0.1 ms here, so 10⁶ steps are
#: about two minutes; the book's longest run has 42 500.
MAX_STEPS = 10**6

#: Largest solver iteration count and record interval (steps) accepted.
MAX_SOLVER_ITERATIONS, MAX_RECORD_EVERY = 1000, MAX_STEPS

#: Largest magnitude of the time (s) at which a run may start, far beyond any
#: series of runs of at most :data:`MAX_DURATION` each that one run record collects.
MAX_START_TIME = 1e6


@dataclass(frozen=True)
class Body:
    """Phalanges as uniform boxes (not in the paper; a 3D-printed finger of human size):
    lengths (m), width along the joint axes and thickness (m), density (kg/m³),
    contact friction and the joint damping (N·m·s/rad)."""

    lengths: tuple = PHALANGES
    width: float = 0.015
    thickness: float = 0.010
    density: float = 1200.0
    friction: float = 0.5
    damping: float = 5e-4

    def __post_init__(self):
        lengths = as_array(self.lengths, (None,), "phalanx lengths", MAX_SIZE, " m", low=MIN_SIZE)
        if lengths.size != 3:
            raise InvalidInputError(f"a finger body has 3 phalanges, got {lengths.size} lengths")
        object.__setattr__(self, "lengths", tuple(lengths.tolist()))
        for name in ("width", "thickness"):
            object.__setattr__(self, name, as_bounded(getattr(self, name), name, MIN_SIZE, MAX_SIZE, " m"))
        object.__setattr__(self, "density", as_bounded(self.density, "density", 0.0, MAX_DENSITY, " kg/m³", low_open=True))
        object.__setattr__(self, "friction", as_bounded(self.friction, "friction", 0.0, MAX_FRICTION))
        object.__setattr__(self, "damping", as_bounded(self.damping, "damping", 0.0, MAX_DAMPING, " N·m·s/rad", low_open=True))
        heaviest = max(self.masses())
        if heaviest > MAX_PHALANX_MASS:
            raise InvalidInputError(f"a phalanx of {heaviest:g} kg is heavier than {MAX_PHALANX_MASS:g} kg (sizes in mm?)")

    def masses(self) -> list[float]:
        return [self.density * length * self.width * self.thickness for length in self.lengths]


@dataclass(frozen=True)
class Cylinder:
    """A fixed cylinder (axis along z, parallel to the flexion axes) to close on (m)."""

    x: float
    y: float
    radius: float

    def __post_init__(self):
        for name in ("x", "y"):
            object.__setattr__(self, name, as_bounded(getattr(self, name), f"cylinder {name}", -MAX_SIZE, MAX_SIZE, " m"))
        object.__setattr__(self, "radius", as_bounded(self.radius, "cylinder radius", MIN_SIZE, MAX_SIZE, " m"))


#: The cylinder of the book's grasp: 20 mm radius, its surface 5 mm above the
#: proximal phalanx (whose palm side is at y = 5 mm), centred over its middle.
GRASP_CYLINDER = Cylinder(x=0.035, y=0.023, radius=0.015)


@dataclass(frozen=True)
class Settings:
    """Time step (s): 0.2 ms keeps the stiffest joint (servo on the light distal
    phalanx, about 650 rad/s) and its damping well inside the stable range."""

    timestep: float = 2e-4
    solver_iterations: int = 50
    record_every: int = 10

    def __post_init__(self):
        object.__setattr__(self, "timestep", as_bounded(self.timestep, "timestep", MIN_TIMESTEP, MAX_TIMESTEP, " s"))
        as_count(self.solver_iterations, "solver_iterations", 1, MAX_SOLVER_ITERATIONS)
        as_count(self.record_every, "record_every", 1, MAX_RECORD_EVERY)


def ramp(start, end, duration: float):
    """A command moving linearly from ``start`` to ``end`` (the same shape, within
    ±:data:`~repro.common.validate.MAX_VALUE`) over ``duration`` s (in (0,
    :data:`MAX_DURATION`]), then held."""
    start, end = as_array(start, None, "start", MAX_VALUE), as_array(end, None, "end", MAX_VALUE)
    if start.shape != end.shape:
        raise InvalidInputError(f"start and end must have the same shape, got {start.shape} and {end.shape}")
    duration = as_bounded(duration, "duration", 0.0, MAX_DURATION, " s", low_open=True)
    return lambda t: start + (end - start) * min(max(t / duration, 0.0), 1.0)


#: Timing of a bend: the command moves from the straight finger's to the target's
#: over RAMP_TIME, then holds for HOLD_TIME so that the finger comes to rest.
RAMP_TIME = 0.5
HOLD_TIME = 0.5


def first_touch(contacts) -> int:
    """The phalanx (1 proximal, 2 middle, 3 distal) that touched first in a run's
    ``contacts`` (one list of touching phalanges 0, 1, 2 a record, as both engines'
    runs keep them); the lowest-numbered if several touched at once."""
    if not isinstance(contacts, (list, tuple)):
        raise InvalidInputError(f"contacts must be a list of lists of phalanges, got {type(contacts).__name__}")
    for touching in contacts:
        if touching:
            return as_count(touching[0], "phalanx", 0, len(PHALANGES) - 1) + 1
    raise InvalidInputError("no phalanx touched in the run")
