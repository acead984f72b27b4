"""The wire over pulleys of finite radius, with friction: the two limitations that the
conclusion of Takuma 2020 names.

Takuma §2.2 takes "extremely thin pin-shaped pulleys", of radius "infinitely small or
approximately zero", and §2.4 assumes "that no friction existed" between the nylon
wire and the wooden pulleys; §5 names both as limitations of the model.  This module
drops both assumptions and keeps everything else of :mod:`repro.takuma.leg.statics`.

The wire runs from its end P0 (the actuator's rod, on the trunk) over pulleys centred
at P1, P2, … to its other end (P3 on the foot, for the monopod).  The ends are points;
each intermediate point is a pulley of radius r:

**Wrapping side.**  Each pulley has a side ``+1`` (the wire passes it
counter-clockwise: travelling from P0 towards the foot, the pulley's centre is on the
wire's left) or ``-1`` (clockwise).  A pin can only push a wire outwards, so a wire
draped over a pulley bends round it with the centre inside the bend: the default side
(:func:`default_sides`) is the sign of the turn that the pin path
P(i−1) → Pi → P(i+1) makes at Pi (``+1`` for a left turn, and for a straight path).

**Tangent lines.**  Each free segment of the wire is the line tangent to the two
circles (or point and circle) it joins, on their sides (:func:`wire_path`): with
``s = side · r`` the signed radii of its two ends A and B (0 for a wire end), the
segment leaves A at ``a − s_A n`` and reaches B at ``b − s_B n``, ``n`` its left normal,
its direction turned from AB by ``asin((s_A − s_B) / |AB|)``.  The wrap angle at a
pulley is the turn from its incoming to its outgoing segment measured in its side's
sense, in [0, 2π).

**Capstan friction.**  Over a pulley of wrap angle θ the tension changes by the factor
``e^{±μθ}`` (the capstan equation, Euler–Eytelwein), μ the coefficient of friction
between wire and pulley.  The sign follows the direction the wire slides: when the
actuator pulls (``sliding="pull"``), the wire slides towards P0 over every pulley,
friction on the wire points towards the foot, and the tension falls from the actuator
to the foot, ``T(k+1) = T(k) e^{−μθk}``; when the wire slides the other way
(``sliding="release"``, the leg pulling wire out of the actuator, or the upper end of
what static friction can hold) it rises, ``T(k+1) = T(k) e^{+μθk}``.

**Joint torques.**  Cut the leg at joint i: the links distal to Ji, with the wire lying
on them, feel the wire only through the segment that crosses the cut, the one ending
on link i (every other segment has both ends on distal links, and its pull cancels
between them).  So ``τi = Ti ρi``, with ``Ti`` that segment's tension and ``ρi`` the
signed distance of Ji from its tangent line, ``(ti − ji) ⊗ ei``, ``ti`` a point of the
line and ``ei`` its direction towards the actuator — the wire statics of
:func:`repro.takuma.leg.statics.wire_torques` (the virtual work of Takuma Eq. (1),
``−T ∂L/∂θ``) with a tension per segment and tangent lines instead of pin-to-pin lines.
The ``paper`` statics applies Takuma Eq. (2)'s difference structure to the same
products, ``τ = D (T1ρ1, T2ρ2, T3ρ3)``.  With r = 0 and μ = 0 both are exactly the
models of :mod:`repro.takuma.leg.statics`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.geometry import cross
from repro.common.validate import MAX_COORDINATE, as_array, as_bounded, as_points, as_posture, describe
from repro.takuma.leg.design import DEFAULT_LINK_MARGIN
from repro.takuma.leg.model import check_tension, joint_positions
from repro.takuma.leg.statics import ToeWrench, check_statics, difference_matrix, toe_wrench

#: Largest pulley radius accepted (m): the book's margin of a pulley from its link
#: (:data:`repro.takuma.leg.design.DEFAULT_LINK_MARGIN`, 50 mm); a pulley larger than
#: that would not fit on the monopod's 30 mm foot or between its joints.
MAX_RADIUS = DEFAULT_LINK_MARGIN

#: Largest coefficient of friction accepted.  Dry friction of polymers, wood and metals
#: lies well below 1; 2 leaves room for a sticky or knotted wire (the capstan factor
#: e^{2π·2} ≈ 3·10⁵ of one full turn is already far beyond any tension transmission).
MAX_FRICTION = 2.0

#: The directions the wire can slide over the pulleys (see the module's text).
SLIDINGS = ("pull", "release")

#: Fewest and most points of a wire path: two ends and at least one pulley.
MIN_PATH_POINTS, MAX_PATH_POINTS = 3, 100


def check_sliding(sliding) -> str:
    """``sliding`` as one of :data:`SLIDINGS`, or raise naming it."""
    if not isinstance(sliding, str) or sliding not in SLIDINGS:
        raise InvalidInputError(f"sliding must be one of {SLIDINGS}, got {describe(sliding)}")
    return sliding


def check_friction(friction) -> float:
    """The coefficient of friction μ in [0, :data:`MAX_FRICTION`], or raise naming it."""
    return as_bounded(friction, "friction", 0.0, MAX_FRICTION)


def _path_points(points) -> np.ndarray:
    array = as_array(points, (None, 2), "wire points", MAX_COORDINATE)
    if not MIN_PATH_POINTS <= len(array) <= MAX_PATH_POINTS:
        raise InvalidInputError(
            f"wire points must be {MIN_PATH_POINTS} to {MAX_PATH_POINTS} (x, y) pairs (two ends and the pulleys "
            f"between them), got {describe(points)}"
        )
    return as_points(array, len(array), "wire points")


def _radii(radius, pulleys: int) -> np.ndarray:
    radii = as_array(radius, None, "radius", MAX_RADIUS, " m", low=0.0)
    if radii.ndim == 0:
        return np.full(pulleys, float(radii))
    if radii.shape != (pulleys,):
        raise InvalidInputError(f"radius must be one number or one per pulley ({pulleys}), got shape {radii.shape}")
    return radii


def _turn(d_in, d_out) -> float:
    """Signed angle (rad, counter-clockwise positive, in (−π, π]) from ``d_in`` to ``d_out``."""
    return float(np.arctan2(cross(d_in, d_out), float(np.dot(d_in, d_out))))


def default_sides(points) -> np.ndarray:
    """The side (+1 counter-clockwise, −1 clockwise) on which the wire passes each pulley
    P1 … P(n−2) of ``points``: the sign of the pin path's turn there (+1 when straight).
    A pin pushes the wire outwards only, so the wire bends round it with the centre inside
    the bend; a finite radius keeps that side."""
    p = _path_points(points)
    segments = np.diff(p, axis=0)
    if np.any(np.hypot(*segments.T) == 0.0):
        raise InvalidInputError("wire points must not repeat: two consecutive points coincide")
    return np.array([1.0 if _turn(segments[k - 1], segments[k]) >= 0 else -1.0 for k in range(1, len(p) - 1)])


@dataclass(frozen=True, eq=False)
class WirePath:
    """A wire tangent to its pulleys, from the actuator's end P0 to the far end.

    ``centres`` are the n points (ends and pulley centres, m), ``radii`` and ``sides``
    those of the n − 2 pulleys; segment k (k = 0 … n − 2) runs from ``starts[k]`` to
    ``ends[k]`` in the unit ``directions[k]`` (towards the far end); ``wraps`` are the
    n − 2 wrap angles (rad).
    """

    centres: np.ndarray
    radii: np.ndarray
    sides: np.ndarray
    starts: np.ndarray
    ends: np.ndarray
    directions: np.ndarray
    wraps: np.ndarray

    @property
    def length(self) -> float:
        """The wire's length from P0 to the far end (m): the free segments and the arcs."""
        return float(np.sum(np.hypot(*(self.ends - self.starts).T)) + np.sum(self.radii * self.wraps))


def wire_path(points, radius=0.0, sides=None) -> WirePath:
    """The wire through ``points`` (P0, the pulley centres, the far end; Σ0, m) tangent to
    pulleys of ``radius`` (m, one for all or one per pulley) on ``sides`` (default
    :func:`default_sides`).  Raises when two neighbouring circles overlap so far that no
    tangent of the given sides exists."""
    p = _path_points(points)
    pulleys = len(p) - 2
    radii = _radii(radius, pulleys)
    sides = default_sides(p) if sides is None else as_array(sides, (pulleys,), "sides", 1.0, low=-1.0)
    if not np.all(np.isin(sides, (-1.0, 1.0))):
        raise InvalidInputError(f"sides must be +1 or -1 for each pulley, got {describe(sides)}")
    signed = np.r_[0.0, sides * radii, 0.0]
    starts, ends, directions = [], [], []
    for k in range(len(p) - 1):
        offset = p[k + 1] - p[k]
        distance = float(np.hypot(*offset))
        sine = (signed[k] - signed[k + 1]) / distance if distance > 0 else np.inf
        if not abs(sine) < 1.0:
            raise InvalidInputError(
                f"no wire tangent joins P{k} and P{k + 1} on the sides given: they are {distance * 1e3:.3f} mm apart, "
                f"closer than their signed radii allow ({abs(signed[k] - signed[k + 1]) * 1e3:.3f} mm)"
            )
        along = offset / distance
        across = np.array([-along[1], along[0]])
        direction = np.sqrt(1.0 - sine**2) * along + sine * across
        normal = np.array([-direction[1], direction[0]])
        starts.append(p[k] - signed[k] * normal)
        ends.append(p[k + 1] - signed[k + 1] * normal)
        directions.append(direction)
    wraps = []
    for k in range(pulleys):
        wrap = sides[k] * _turn(directions[k], directions[k + 1])
        wraps.append(wrap + 2 * np.pi if wrap < -1e-12 else max(wrap, 0.0))
    return WirePath(p, radii, np.asarray(sides, float), np.array(starts), np.array(ends), np.array(directions), np.array(wraps))


def capstan_tensions(wraps, tension, friction=0.0, sliding: str = "pull") -> np.ndarray:
    """The tension of every segment of a wire pulled at P0 with ``tension`` (N) over pulleys
    of wrap angles ``wraps`` (rad): the capstan equation ``T(k+1) = T(k) e^{∓μθk}`` at each
    pulley, ``−`` when the wire slides towards the actuator (``pull``), ``+`` when it
    slides away from it (``release``).  Takuma §2.4 and §5: its model has μ = 0."""
    tension = check_tension(tension)
    mu = check_friction(friction)
    sign = -1.0 if check_sliding(sliding) == "pull" else 1.0
    wraps = as_array(wraps, (None,), "wraps", 2 * np.pi, " rad", low=0.0)
    return tension * np.exp(sign * mu * np.r_[0.0, np.cumsum(wraps)])


def path_moment_arms(path: WirePath, joints) -> np.ndarray:
    """``ρk = (tk − jk) ⊗ ek`` of every segment k of ``path`` about joint J(k+1) (``joints``,
    one per segment, Σ0): Takuma Eq. (3) with the tangent line in place of P(k)P(k+1),
    ``ek`` the segment's direction towards the actuator."""
    if not isinstance(path, WirePath):
        raise InvalidInputError(f"path must be a WirePath, got {describe(path)}")
    segments = len(path.directions)
    j = as_points(joints, segments, "joints", tuple(f"J{k + 1}" for k in range(segments)))
    return np.array([cross(path.ends[k] - j[k], -path.directions[k]) for k in range(segments)])


def _check_sides(sides):
    return None if sides is None else as_array(sides, (2,), "sides", 1.0, low=-1.0)


def pulley_torques(statics: str, points, joints, tension, radius=0.0, friction=0.0, sides=None,
                   sliding: str = "pull") -> np.ndarray:  # fmt: skip
    """Joint torques (N·m) of the monopod's wire P0 → P1 → P2 → P3 (Σ0) over pulleys of
    ``radius`` at P1 and P2 with capstan ``friction`` (see the module's text): ``wire``
    gives ``τi = Ti ρi`` (the wire statics of Takuma Eq. (1)'s virtual work), ``paper``
    ``τ = D (Ti ρi)`` (Takuma Eq. (2)'s structure).  With r = 0 and μ = 0 they are
    :func:`repro.takuma.leg.statics.wire_torques` and
    :func:`~repro.takuma.leg.statics.paper_torques`."""
    statics = check_statics(statics)
    path = wire_path(as_points(points, 4, "wire points"), radius, _check_sides(sides))
    products = capstan_tensions(path.wraps, tension, friction, sliding) * path_moment_arms(path, joints)
    return products if statics == "wire" else difference_matrix() @ products


def pulley_force(points, theta, lengths, tension, radius=0.0, friction=0.0, statics: str = "wire", sides=None,
                 sliding: str = "pull") -> ToeWrench:  # fmt: skip
    """The toe wrench (Σk, Takuma Eq. (1)) of the wire through ``points`` (P0…P3 in Σ0 at
    ``theta``) over pulleys of ``radius`` with ``friction``: the generalisation of
    :func:`repro.takuma.leg.statics.forward_force` by :func:`pulley_torques`."""
    theta = as_posture(theta)
    joints = joint_positions(theta, lengths)[:3]
    return toe_wrench(pulley_torques(statics, points, joints, tension, radius, friction, sides, sliding), theta, lengths)

