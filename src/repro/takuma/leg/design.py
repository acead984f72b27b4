"""The geometric design method of Takuma §2.3 (steps 1–6).

Given the posture, the wire ends P0 (trunk) and P3 (foot), a desired toe force
and the tension, the construction places the pin pulleys P1 (thigh) and P2
(shank) so that every moment arm ρi (the paper's Ri) has the value the chosen statics requires
(:func:`repro.takuma.leg.statics.required_moment_arms`):

1. posture θ (the jumping posture by default);
2. the force and tension fix the moment arms ρi (Takuma Eq. (4) in the ``paper`` model);
3. circle Ci about joint Ji with radius ``|ρi|``;
4. t1: the tangent to C1 through P0;
5. t3: the tangent to C3 through P3;
6. the pulleys, in either of the paper's two variants:

   * 6-1: P1 on t1; t2 through P1 tangent to C2; P2 = t2 ∩ t3  (:func:`construct`);
   * 6-2: P2 on t3; t2 through P2 tangent to C2; P1 = t1 ∩ t2  (:func:`construct_from_p2`).

Each step through an external point has two tangent lines.  The sign of ρi,
not only its size, is what the statics needs: it says on which side of Ji the
wire must pass.  Lines t1 and t3 are therefore taken oriented from their fixed
point towards the tangent point, with the tangent whose moment arm about Ji has
the sign of ρi; for t2 both tangents are tried and the one whose intersection
gives every segment the required sign is kept.  A construction with no such
choice is reported as infeasible, never returned.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import minimize_scalar

from repro.common.errors import InfeasibleDesignError, InvalidInputError, NoTangentError, ParallelLinesError, PulleyOffLinkError
from repro.common.geometry import Line, distance_to_segment, intersect, tangent_directions
from repro.common.validate import MAX_COORDINATE, as_array, as_bounded, as_finite, as_points, as_posture, describe
from repro.takuma.leg.model import (
    FOOT,
    MAX_LENGTH,
    MAX_TOE_FORCE,
    TRUNK,
    MonopodParameters,
    carry_k,
    joint_positions,
    sigma_k_to_sigma0,
)
from repro.takuma.leg.statics import check_statics, moment_arms, required_moment_arms

#: How far (m) a pulley may sit from the centre line of the link that carries it.
#: The paper's own routings (Tables 2–3) sit up to 0.023 m from their links;
#: twice that is taken as the most a printed bracket can reach.
DEFAULT_LINK_MARGIN = 0.05

#: Tolerance (m) on the moment arms of a finished construction.
ARM_TOLERANCE = 1e-9


@dataclass(frozen=True, eq=False)
class Design:
    """A constructed routing at the design posture, all points in Σ0 (m).

    ``points`` holds P0, P1, P2, P3; ``joints`` J1, J2, J3; ``arms`` the signed
    moment arms the statics required; ``t1``, ``t2``, ``t3`` the tangent lines
    (oriented along the wire towards P0→P1, P1→P2 and P3→P2).
    """

    theta: np.ndarray
    statics: str
    force: np.ndarray
    tension: float
    arms: np.ndarray
    points: np.ndarray
    joints: np.ndarray
    t1: Line
    t2: Line
    t3: Line

    @property
    def radii(self) -> np.ndarray:
        """Radii ``|ρi|`` of the circles Ci (m)."""
        return np.abs(self.arms)


def wire_ends(params: MonopodParameters, theta) -> tuple[np.ndarray, np.ndarray]:
    """P0 and P3 in Σ0 at posture ``theta``, carried on the trunk and foot from the
    posture at which the paper states them."""
    if not isinstance(params, MonopodParameters):
        raise InvalidInputError(f"params must be MonopodParameters, got {describe(params)}")
    p0, p3 = _wire_ends(params, tuple(as_posture(theta).tolist()))
    return p0.copy(), p3.copy()


@lru_cache(maxsize=64)
def _wire_ends(params: MonopodParameters, theta: tuple) -> tuple[np.ndarray, np.ndarray]:
    # Kept: every jump of a sweep over the pulleys asks for the same two ends (0.6 ms each time).
    ref = params.reference_posture
    p0 = sigma_k_to_sigma0(carry_k(params.p0_k, TRUNK, ref, theta, params.lengths), theta, params.lengths)
    p3 = sigma_k_to_sigma0(carry_k(params.p3_k, FOOT, ref, theta, params.lengths), theta, params.lengths)
    return p0, p3


def oriented_tangent(point, centre, arm: float, name: str) -> Line:
    """The tangent through ``point`` to the circle ``|arm|`` about ``centre``, oriented from
    ``point`` towards the tangent point, whose moment arm about ``centre`` is ``arm``.
    """
    arm = as_finite(arm, "moment arm")
    plus, minus = tangent_directions(point, centre, abs(arm), name)
    return Line(np.asarray(point, dtype=float), plus if arm >= 0 else minus)


def _link_gaps(points, joints) -> float:
    hip, knee, ankle = joints
    return max(distance_to_segment(points[1], hip, knee), distance_to_segment(points[2], knee, ankle))


def check_on_links(points, joints, margin: float = DEFAULT_LINK_MARGIN) -> None:
    """Raise :class:`~repro.common.errors.PulleyOffLinkError` when P1 or P2 sits farther than ``margin`` (m)
    from the thigh or the shank."""
    points = as_points(points, 4, "routing points")
    joints = as_points(joints, 3, "joints", ("J1", "J2", "J3"))
    margin = check_margin(margin)
    p1, p2 = points[1], points[2]
    hip, knee, ankle = joints
    for name, pulley, start, end in (("P1", p1, hip, knee), ("P2", p2, knee, ankle)):
        gap = distance_to_segment(pulley, start, end)
        if gap > margin:
            link = "thigh" if name == "P1" else "shank"
            raise PulleyOffLinkError(
                f"{name} would sit {gap * 1e3:.1f} mm from the {link}, more than the margin of {margin * 1e3:.1f} mm"
            )


def check_margin(margin) -> float:
    """A pulley margin (m): in [0, :data:`~repro.takuma.leg.model.MAX_LENGTH`], or ``inf`` for none."""
    if isinstance(margin, (int, float, np.floating)) and not isinstance(margin, bool) and margin == math.inf:
        return math.inf
    return as_bounded(margin, "margin", 0.0, MAX_LENGTH, " m (or inf)")


@dataclass(frozen=True, eq=False)
class _Setup:
    """Steps 1–5: everything that does not depend on where P1 or P2 goes."""

    theta: np.ndarray
    statics: str
    tension: float
    force: np.ndarray
    arms: np.ndarray
    joints: np.ndarray
    p0: np.ndarray
    p3: np.ndarray
    t1: Line
    t3: Line


def _setup(params, force, tension, statics, theta) -> _Setup:
    theta = as_posture(params.jump_posture if theta is None else theta)
    tension = params.tension_or_own(tension)
    force = as_array(force, (2,), "force (Fx, Fy)", MAX_TOE_FORCE, " N")
    arms = required_moment_arms(force, theta, params.lengths, tension, check_statics(statics))
    joints = joint_positions(theta, params.lengths)[:3]
    p0, p3 = wire_ends(params, theta)
    t1 = oriented_tangent(p0, joints[0], -arms[0], "P0")  # e1 points back along t1, hence the sign
    t3 = oriented_tangent(p3, joints[2], arms[2], "P3")
    return _Setup(theta, statics, tension, force, arms, joints, p0, p3, t1, t3)


def _close(setup: _Setup, pivot_name: str, distance: float, margin: float) -> Design:
    """Step 6: the chosen pulley (P1 on t1, or P2 on t3) at ``distance`` from its wire
    end; t2 through it tangent to C2; the other pulley where t2 meets the other line."""
    s = as_finite(distance, "p1_along_t1" if pivot_name == "P1" else "p2_along_t3")
    if s <= 0:
        raise InvalidInputError(f"the distance of {pivot_name} along its line must be positive, got {s} m")
    if s > MAX_LENGTH:
        raise InvalidInputError(
            f"the distance of {pivot_name} along its line must be at most {MAX_LENGTH:g} m (the robot's size), got {s:g} m"
        )
    margin = check_margin(margin)
    own, other = (setup.t1, setup.t3) if pivot_name == "P1" else (setup.t3, setup.t1)
    pivot = own.at(s)
    parallel: Exception | None = None
    candidates = []
    for direction in tangent_directions(pivot, setup.joints[1], abs(setup.arms[1]), pivot_name):
        t2 = Line(pivot, direction)
        try:
            u, v = intersect(t2, other, ("t2", "t3" if pivot_name == "P1" else "t1"))
        except ParallelLinesError as exc:  # the other tangent may still meet it
            parallel = exc
            continue
        if v <= 0 or abs(u) < 1e-12 or abs(u) > MAX_COORDINATE / 2:
            continue  # the wire would have to leave its end the wrong way, or the lines meet beyond any robot
        partner = t2.at(u)
        p1, p2 = (pivot, partner) if pivot_name == "P1" else (partner, pivot)
        points = np.array([setup.p0, p1, p2, setup.p3])
        if np.allclose(moment_arms(points, setup.joints), setup.arms, rtol=0, atol=ARM_TOLERANCE):
            candidates.append(points)
    if not candidates:
        if parallel is not None:
            raise parallel
        raise InfeasibleDesignError(
            f"with {pivot_name} {s * 1e3:.1f} mm along its line, neither tangent t2 to C2 meets the other line "
            "where the wire passes each joint on the side its moment arm requires"
        )
    # Both tangents can pass every sign test (the pulley then sits on the far side of
    # the other line); the one nearer the links is the one a designer would build.
    points = min(candidates, key=lambda candidate: _link_gaps(candidate, setup.joints))
    check_on_links(points, setup.joints, margin)
    p1, p2 = points[1], points[2]
    wire_t2 = Line(p1, (p2 - p1) / np.hypot(*(p2 - p1)))
    return Design(
        setup.theta, setup.statics, setup.force, setup.tension, setup.arms, points, setup.joints, setup.t1, wire_t2, setup.t3
    )


#: Stand-in gap (m) for a position of P1 with no admissible construction: finite,
#: so that the bounded minimiser never subtracts infinities.
INFEASIBLE_GAP = 1e6

#: Range (m from P0 along t1) and grid step searched for the default position of P1.
P1_SEARCH = (0.005, 0.40, 0.002)


def default_p1_distance(setup: _Setup) -> float:
    """Where P1 goes on t1 when the caller does not say, as a distance from P0 (m).

    The paper leaves the choice to "the design of the robot, such as the link
    size"; the book takes the position that keeps both pulleys closest to their
    links (the smallest of the larger of the two pulley-to-link distances),
    searched on the grid :data:`P1_SEARCH` and refined.  The N-joint search of
    :mod:`repro.takuma.leg.construction` refines its best grid point for N = 3 the same way and
    lands on the same P1 to rounding (1.9e-11 m at most over the 64 monopod requests of
    ``tests/takuma/leg/test_chain.py`` and the book); it also tries the other orientation of t1
    and t3 (away from their circles), which this construction does not.
    """

    def worst_gap(s: float) -> float:
        try:
            design = _close(setup, "P1", s, np.inf)
        except (InfeasibleDesignError, NoTangentError, ParallelLinesError):
            return INFEASIBLE_GAP  # no admissible t2 from this P1: not a candidate
        return _link_gaps(design.points, design.joints)

    grid = np.arange(*P1_SEARCH)
    gaps = np.array([worst_gap(s) for s in grid])
    if not np.any(gaps < INFEASIBLE_GAP):
        raise InfeasibleDesignError(
            f"no position of P1 within {P1_SEARCH[1] * 1e3:.0f} mm of P0 along t1 gives a construction "
            "whose wire passes each joint on the side its moment arm requires"
        )
    best = int(np.argmin(gaps))
    low, high = grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)]
    refined = minimize_scalar(worst_gap, bounds=(low, high), method="bounded", options={"xatol": 1e-7})
    return float(refined.x) if refined.fun <= gaps[best] else float(grid[best])


def construct(
    params: MonopodParameters,
    force,
    *,
    tension: float | None = None,
    statics: str = "paper",
    theta=None,
    p1_along_t1: float | None = None,
    margin: float = DEFAULT_LINK_MARGIN,
) -> Design:
    """Steps 1–6-1 of Takuma §2.3: choose P1 on t1, then P2 = t2 ∩ t3.

    ``force`` is (Fx, Fy) in N in Σk (the force the toe exerts; Fy < 0 pushes
    down); ``p1_along_t1`` the distance of P1 from P0 along t1 in m (default:
    :func:`default_p1_distance`); ``margin`` the largest distance (m) a pulley may
    sit from its link, beyond which :class:`~repro.common.errors.PulleyOffLinkError` is raised.
    """
    setup = _setup(params, force, tension, statics, theta)
    distance = default_p1_distance(setup) if p1_along_t1 is None else p1_along_t1
    return _close(setup, "P1", distance, margin)


def construct_from_p2(
    params: MonopodParameters,
    force,
    *,
    tension: float | None = None,
    statics: str = "paper",
    theta=None,
    p2_along_t3: float,
    margin: float = DEFAULT_LINK_MARGIN,
) -> Design:
    """Variant 6-2 of Takuma §2.3: choose P2 on t3 (distance from P3 in m), then P1 = t1 ∩ t2."""
    return _close(_setup(params, force, tension, statics, theta), "P2", p2_along_t3, margin)
