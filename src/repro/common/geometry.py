"""Planar geometry: the cross product of Takuma Eq. (2), rotations, lines and tangents.

Conventions: points and vectors are length-2 numpy arrays in metres, angles are
in radians and counter-clockwise positive.  Lines are given by a point and a
unit direction, and a direction is *oriented*: the sign of a moment arm depends
on which way along the line the wire runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro.common.errors import InvalidInputError, NoTangentError, ParallelLinesError
from repro.common.validate import MAX_ANGLE, MAX_SCALAR, as_bounded, as_finite, as_point

#: Relative tolerance under which two directions count as parallel.
PARALLEL_TOLERANCE = 1e-9


def cross(a, b) -> float:
    """The operator ⊗ of Takuma Eq. (2): ``(x1, y1) ⊗ (x2, y2) = x1*y2 - y1*x2``.

    It is the z-component of the 3-D cross product, i.e. the counter-clockwise
    moment about the origin of a force ``b`` applied at ``a``.

    >>> cross((1.0, 0.0), (0.0, 2.0))
    2.0
    """
    (x1, y1), (x2, y2) = as_point(a, "a").tolist(), as_point(b, "b").tolist()
    return x1 * y2 - y1 * x2


def rotation(angle: float) -> np.ndarray:
    """The 2×2 matrix rotating vectors counter-clockwise by ``angle``."""
    angle = as_bounded(angle, "angle", -MAX_ANGLE, MAX_ANGLE, " rad")
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


def unit(vector, name: str = "vector") -> np.ndarray:
    """``vector`` scaled to length one; raises when it has (nearly) zero length."""
    v = as_point(vector, name)
    length = float(np.hypot(v[0], v[1]))
    if not np.isfinite(length) or length < 1e-15:
        raise InvalidInputError(f"{name} has zero length: the two points coincide")
    return v / length


def signed_distance(point, line_point, direction) -> float:
    """Moment arm of the oriented line (``line_point``, ``direction``) about ``point``.

    Equals ``(line_point - point) ⊗ direction`` for a unit ``direction``: the
    counter-clockwise moment about ``point`` of a unit force along the line.
    Its absolute value is the distance from ``point`` to the line.

    A wire running in +x one metre above the origin turns clockwise about it:

    >>> signed_distance((0.0, 0.0), (0.0, 1.0), (1.0, 0.0))
    -1.0
    """
    return cross(as_point(line_point, "line_point") - as_point(point, "point"), as_point(direction, "direction"))


@dataclass(frozen=True)
class Line:
    """An oriented line ``point + s * direction`` (``direction`` of unit length)."""

    point: np.ndarray
    direction: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "point", as_point(self.point, "line point"))
        direction = as_point(self.direction, "line direction")
        if abs(float(np.hypot(*direction)) - 1.0) > 1e-9:
            raise InvalidInputError(f"line direction must have unit length, got {direction.tolist()}")
        object.__setattr__(self, "direction", direction)

    def at(self, s: float) -> np.ndarray:
        return self.point + as_bounded(s, "s", -MAX_SCALAR, MAX_SCALAR, " m") * self.direction


def tangent_directions(point, centre, radius: float, name: str = "point") -> tuple[np.ndarray, np.ndarray]:
    """Unit directions from ``point`` towards the two tangent points of a circle.

    The two lines through ``point`` tangent to the circle (``centre``, ``radius``)
    are returned oriented from ``point`` towards their tangent points.  With
    ``d`` such a direction, ``signed_distance(centre, point, d)`` is ``+radius``
    for the first and ``-radius`` for the second, so the caller picks a tangent by
    the sign of the moment arm it needs.  A zero radius gives the line through the
    centre twice; a point on the circle gives the single tangent twice.

    Raises :class:`~repro.common.errors.NoTangentError` when the point lies strictly inside the circle.

    From (2, 0) to the unit circle about the origin, the first tangent passes it
    counter-clockwise, the second clockwise:

    >>> first, second = tangent_directions((2.0, 0.0), (0.0, 0.0), 1.0)
    >>> [round(signed_distance((0.0, 0.0), (2.0, 0.0), d), 12) for d in (first, second)]
    [1.0, -1.0]
    """
    p = as_point(point, name)
    c = as_point(centre, "circle centre")
    r = as_finite(radius, "circle radius")
    if r < 0:
        raise InvalidInputError(f"circle radius must be non-negative, got {r}")
    offset = c - p
    distance = float(np.hypot(*offset))
    if distance < r * (1 - 1e-12) or distance == 0.0:
        raise NoTangentError(
            f"{name} lies inside the circle of radius {r * 1e3:.3f} mm about "
            f"{np.round(c, 6).tolist()} (distance {distance * 1e3:.3f} mm): no tangent line exists"
        )
    towards = offset / distance
    half_angle = float(np.arcsin(min(r / distance, 1.0)))
    # Rotating the direction towards the centre clockwise puts the centre on the
    # left of the line, so the moment arm of the line about the centre is positive.
    return rotation(-half_angle) @ towards, rotation(half_angle) @ towards


def intersect(first: Line, second: Line, names: tuple[str, str] = ("line 1", "line 2")) -> tuple[float, float]:
    """Parameters ``(s, u)`` with ``first.at(s) == second.at(u)``.

    Raises :class:`~repro.common.errors.ParallelLinesError` when the lines are parallel to within
    :data:`PARALLEL_TOLERANCE`.
    """
    if not (isinstance(first, Line) and isinstance(second, Line)):
        raise InvalidInputError(f"intersect needs two Line objects, got {type(first).__name__} and {type(second).__name__}")
    denominator = cross(first.direction, second.direction)
    if abs(denominator) < PARALLEL_TOLERANCE:
        raise ParallelLinesError(f"{names[0]} and {names[1]} are parallel: they have no intersection")
    gap = second.point - first.point
    s = cross(gap, second.direction) / denominator
    u = cross(gap, first.direction) / denominator
    return s, u


def distance_to_segment(point, start, end) -> float:
    """Euclidean distance from ``point`` to the segment ``start``–``end``.

    Beyond an end of the segment it is the distance to that end:

    >>> distance_to_segment((3.0, 4.0), (-1.0, 0.0), (0.0, 0.0))
    5.0
    """
    (px, py), (ax, ay) = as_point(point, "point").tolist(), as_point(start, "segment start").tolist()
    bx, by = as_point(end, "segment end").tolist()
    # Plain floats: this runs in the construction's inner loops, where numpy's scalar calls dominated.
    abx, aby = bx - ax, by - ay
    if math.hypot(abx, aby) < 1e-15:
        raise InvalidInputError(f"the segment from {[ax, ay]} to {[bx, by]} has zero length: its ends coincide")
    t = min(max(((px - ax) * abx + (py - ay) * aby) / (abx * abx + aby * aby), 0.0), 1.0)
    return float(np.hypot(px - (ax + t * abx), py - (ay + t * aby)))  # np.hypot, not math's: the same bits as before
