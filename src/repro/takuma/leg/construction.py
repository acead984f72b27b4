"""Takuma's §2.3 construction on an N-joint chain (:class:`~repro.takuma.leg.chain.Chain`),
searched over its whole space.

The construction (:func:`design`):

1. the circles C_i about J_i with radii ``|ρ_i|`` (the arms the request needs,
   :func:`~repro.takuma.leg.chain.required_arms`);
2. t_1 through P0 tangent to C_1 and t_N through P_N tangent to C_N;
3. for i = 1…N−2 the pulley P_i at a distance ``s_i`` along t_i, and t_{i+1}
   through it tangent to C_{i+1};
4. P_{N−1} where t_{N−1} meets t_N.

**Sign rule**: the segment from P_{i−1} to P_i, traversed in that direction, must
have the moment arm −ρ_i about J_i; the segment from P_N to P_{N−1} +ρ_N about J_N.
Through a point outside a circle pass two tangent lines, and each can be traversed
two ways; the sign rule keeps one way on each line, so every line t_i (i ≠ N−1)
has two **orientations**: :data:`TOWARDS` (leaving its point towards its tangent
point, the paper's and :mod:`repro.takuma.leg.design`'s choice) and :data:`AWAY`
(the other tangent line, leaving its point away from the circle).  The closing
line t_{N−1} takes whichever tangent, traversed either way, meets t_N where the
sign rule holds.

**Search space**: the orientations of t_1…t_{N−2} and t_N (2^{N−1} combinations) and the
N − 2 free distances, each from :data:`FREE_SEARCH`'s start to :func:`free_bounds`, beyond
which no routing is within reach: a grid (N = 3: the 2 mm step of :data:`FREE_SEARCH`; N ≥ 4:
about :data:`GRID_BUDGET` points a combination), its best points refined to :data:`XATOL`
(N = 3: Brent's bounded method, as :func:`repro.takuma.leg.design.default_p1_distance`).

**Admissible**: every segment at least ``min_segment`` long (default
:data:`MIN_BUILDABLE_SEGMENT`), none across the axis of a link other than the two holding its
ends (when the wire runs in the links' plane) or closer to a joint than its radius, every
pulley within its bracket's reach.  **Objective**: the default is the admissible routing whose
largest pulley-to-link distance (m) is smallest.  A request no searched routing meets raises
:class:`~repro.takuma.leg.chain.NoRoutingError`, whose message says so, counts what ruled the
routings out, names every constraint that fails on the nearest and the nearest alternative
(the reaches that would do, free distances that do, the largest fraction of the force that a
routing meets).  The wire's shortening as the leg extends
(:func:`~repro.takuma.leg.chain.wire_length_rate`) depends on the arms alone, so on the
request: it is checked once.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar

from repro.common.errors import InfeasibleDesignError, InvalidInputError, PulleyOffLinkError
from repro.common.validate import MAX_COORDINATE, as_array, as_bounded
from repro.takuma.leg.chain import (
    Chain,
    ChainDesign,
    NoRoutingError,
    ShortSegmentError,
    SlackWireError,
    WireThroughLinkError,
    check_chain,
    check_regular,
    force_from_polar,
    request_in_link_frame,
    required_arms,
    segment_distances_xy,
    segments_cross,
    wire_length_rate,
)
from repro.takuma.leg.model import MAX_LENGTH, MAX_TOE_FORCE, check_tension
from repro.takuma.leg.statics import check_statics

#: Tolerance (m) on the moment arm of the closing segment, which tells the admissible tangent
#: from the one on the wrong side.  Rounding leaves about 1e-16 m; a tolerance of 1e-9 m would
#: accept, for an arm under 5e-10 m, the tangent with the opposite sign, a force error of up to
#: 2e-9 m × T / lever (3e-6 N at 50 N over the 30 mm foot), more than the 1e-9 N a design is held to.
ARM_TOLERANCE = 1e-12

#: Range (m, along the line from the previous pulley) and step of the free distances'
#: grid: the grid of :data:`repro.takuma.leg.design.P1_SEARCH`.
FREE_SEARCH = (0.005, 0.40, 0.002)

#: Grid points per orientation combination for N ≥ 4 (spread evenly over the free distances).
GRID_BUDGET = 20000

#: Precision (m) to which the default free distances are refined: that of
#: :func:`repro.takuma.leg.design.default_p1_distance`.
XATOL = 1e-7

#: Grid points that are refined for N ≥ 4 (the best, over all orientations): the coarse grid's
#: best may lie in another basin than the true optimum.  For N = 3 the 2 mm grid's best alone
#: is refined, as :func:`repro.takuma.leg.design.default_p1_distance` does.
REFINE_STARTS = 3

#: Shortest wire segment (m) a numerical construction accepts: below it a segment's
#: direction, hence its moment arm, is lost to rounding.
MIN_SEGMENT = 1e-3

#: Shortest wire segment (m) a builder can make by default: two pin pulleys of the
#: paper's size (4 mm bearings, its Fig. 2) closer than 5 mm touch.  ``design(...,
#: min_segment=...)`` (``--min-segment``) sets another, down to :data:`MIN_SEGMENT`.
MIN_BUILDABLE_SEGMENT = 5e-3

#: Orientation of a line t_i: from its point towards its tangent point, or away.
TOWARDS, AWAY = 1, -1

#: Most rows of one batch of the grid (orientations × grid points).
BATCH_ROWS = 4096

#: Stand-in objective (m) of a routing that is not admissible.
INFEASIBLE = math.inf

#: Steps of the bisection on the force's fraction when a request is refused.
FRACTION_STEPS = 5


@dataclass(frozen=True, eq=False)
class Setup:
    """What a design fixes before the search (the arms, joints, links' ends ``tips``, wire
    ends, the two orientations of t_1 and t_N, and the admissibility limits)."""

    chain: Chain
    statics: str
    tension: float
    force: np.ndarray
    arms: np.ndarray
    joints: np.ndarray
    tips: np.ndarray
    p0: np.ndarray
    pn: np.ndarray
    min_segment: float
    reaches: np.ndarray


def _setup(chain, force_k, statics, tension, min_segment, reaches=None) -> Setup:
    tension = check_chain(chain).tension if tension is None else check_tension(tension)
    force = as_array(force_k, (2,), "force (Fx, Fy)", MAX_TOE_FORCE, " N")
    arms = required_arms(chain, force, statics, tension)
    check_regular(chain.wrench_regularity())
    p0, pn = chain.wire_ends()
    reaches = np.array(chain.reaches if reaches is None else reaches, dtype=float)
    return Setup(chain, statics, tension, force, arms, chain.joint_positions(), chain.link_ends(), p0, pn, min_segment, reaches)


def _tangent(px, py, centre, arm: float, orientation: int):
    """Unit directions (dx, dy) of the line through (px, py) tangent to the circle |arm|
    about ``centre`` whose moment arm about it is ``arm``, leaving the point towards
    (:data:`TOWARDS`) or away from (:data:`AWAY`) the circle; and where no tangent exists."""
    ox, oy = centre[0] - px, centre[1] - py
    distance = np.hypot(ox, oy)
    radius = abs(arm)
    inside = (distance < radius * (1 - 1e-12)) | (distance == 0.0)
    safe = np.where(inside, 1.0, distance)
    tx, ty = ox / safe, oy / safe
    sin_half = np.minimum(radius / safe, 1.0)
    cos_half = np.sqrt(1.0 - sin_half * sin_half)
    # Turning the direction to the centre by −half gives the arm +radius (by +half: −radius).
    turn = -math.copysign(1.0, arm) * orientation if arm != 0 else -orientation
    dx = orientation * (cos_half * tx - turn * sin_half * ty)
    dy = orientation * (turn * sin_half * tx + cos_half * ty)
    return dx, dy, inside


def _evaluate(setup: Setup, combo, free: np.ndarray):
    """Every routing of orientation ``combo`` (t_1…t_{N−2}, then t_N; one for all rows, or one a
    row) at the free distances ``free`` (K × (N−2)): both closing tangents, so 2K rows.  Returns the points
    (2K × (N+1) × 2), the pulley gaps (2K × (N−1)) and the failure masks (2K rows each)
    ``geometry`` (no such construction), ``short``, ``crossing``, ``clearance``, ``reach``."""
    n = setup.chain.joints
    joints, arms = setup.joints, setup.arms
    k = free.shape[0]
    combo = np.broadcast_to(np.asarray(combo, dtype=float), (k, n - 1))  # one orientation set a row
    px, py = np.full(k, setup.p0[0]), np.full(k, setup.p0[1])
    broken = np.zeros(k, dtype=bool)
    pulleys = []
    for i in range(1, n - 1):
        dx, dy, inside = _tangent(px, py, joints[i - 1], -arms[i - 1], combo[:, i - 1])
        broken |= inside
        px, py = px + free[:, i - 1] * dx, py + free[:, i - 1] * dy
        pulleys.append((px, py))
    # The closing line t_{N−1} through P_{N−2} (P0 for N = 2): both tangents, either way.
    (cx, cy), arm_prev = joints[n - 2], arms[n - 2]
    ndx, ndy, n_inside = _tangent(setup.pn[0], setup.pn[1], joints[-1], arms[-1], combo[:, -1])
    radius = abs(arm_prev)
    plus_x, plus_y, inside = _tangent(px, py, joints[n - 2], radius, TOWARDS)
    minus_x, minus_y, _ = _tangent(px, py, joints[n - 2], -radius, TOWARDS)
    ux, uy = np.stack((plus_x, minus_x)), np.stack((plus_y, minus_y))
    gx, gy = setup.pn[0] - px, setup.pn[1] - py
    denominator = ux * ndy - uy * ndx
    ok = ~inside & ~broken & (np.abs(denominator) >= 1e-9) & ~n_inside
    denominator = np.where(ok, denominator, 1.0)
    u = (gx * ndy - gy * ndx) / denominator
    v = (gx * uy - gy * ux) / denominator
    ok &= (v > MIN_SEGMENT) & (np.abs(u) > MIN_SEGMENT) & (np.abs(u) < MAX_COORDINATE / 2)
    x, y = px + u * ux, py + u * uy
    r_prev = -np.sign(u) * ((px - cx) * uy - (py - cy) * ux)
    ok &= np.abs(r_prev - arm_prev) <= ARM_TOLERANCE
    rows = 2 * k
    points = np.empty((rows, n + 1, 2))
    points[:, 0] = setup.p0
    for i, (qx, qy) in enumerate(pulleys, start=1):
        points[:, i, 0], points[:, i, 1] = np.tile(qx, 2), np.tile(qy, 2)
    points[:, n - 1, 0], points[:, n - 1, 1] = x.ravel(), y.ravel()
    points[:, n] = setup.pn
    geometry = ~ok.ravel()
    return points, _masks(setup, points, geometry)


def _masks(setup: Setup, points: np.ndarray, geometry: np.ndarray) -> dict:
    chain, n, tips = setup.chain, setup.chain.joints, setup.tips
    px, py = points[..., 0], points[..., 1]  # x and y apart: reductions over an axis of two cost more
    dx, dy = np.diff(px, axis=1), np.diff(py, axis=1)
    lengths = np.hypot(dx, dy)
    gaps = np.stack([segment_distances_xy(points[:, i, 0], points[:, i, 1], tips[i], tips[i + 1]) for i in range(1, n)], axis=1)
    crossing = np.zeros(len(points), dtype=bool)
    if chain.wire_in_link_plane:
        for i in range(1, n + 1):
            for link in range(n + 1):
                if link not in (i - 1, i):
                    crossing |= segments_cross(points[:, i - 1], points[:, i], tips[link], tips[link + 1])
    # Every joint against every segment at once (rows × segments × joints).
    wx = setup.joints[None, None, :, 0] - px[:, :-1, None]
    wy = setup.joints[None, None, :, 1] - py[:, :-1, None]
    ex, ey = dx[:, :, None], dy[:, :, None]
    t = np.minimum(np.maximum((wx * ex + wy * ey) / np.maximum(ex * ex + ey * ey, 1e-300), 0.0), 1.0)
    clearance = np.any(np.hypot(wx - t * ex, wy - t * ey) <= max(chain.joint_radius, 1e-9), axis=(1, 2))
    return {
        "gaps": gaps,
        "lengths": lengths,
        "geometry": geometry,
        "short": lengths.min(axis=1) < setup.min_segment,
        "crossing": crossing,
        "clearance": clearance,
        "reach": np.any(gaps > setup.reaches + 1e-12, axis=1),
    }


def _objective(setup: Setup, masks: dict) -> np.ndarray:
    """The objective (m) of each routing with no structural fault, ∞ for the others: its largest
    pulley-to-link distance when the brackets' reaches are equal (then the routing that minimises
    it is within reach if any is), else its largest excess of a pulley's distance over its reach."""
    bad = masks["geometry"] | masks["short"] | masks["crossing"] | masks["clearance"]
    if not masks["gaps"].shape[1]:
        return np.where(bad, INFEASIBLE, 0.0)
    equal = np.all(setup.reaches == setup.reaches[0])
    value = masks["gaps"].max(axis=1) if equal else (masks["gaps"] - setup.reaches).max(axis=1)
    return np.where(bad, INFEASIBLE, value)


def free_bounds(setup: Setup) -> np.ndarray:
    """The largest free distances (m) a routing within reach can have: P_i lies within reach r_i
    of link i, so s_1 ≤ ‖P0 − J1‖ + l_1 + r_1 and s_i ≤ l_{i−1} + r_{i−1} + l_i + r_i; beyond them
    every routing is out of reach, so a grid up to them misses none."""
    chain, unbounded = setup.chain, ~np.isfinite(setup.reaches)
    reaches, lengths = np.where(unbounded, 0.0, setup.reaches), np.array(chain.lengths)
    first = math.hypot(*(setup.p0 - setup.joints[0])) + lengths[1] + reaches[0]
    rest = [lengths[i - 1] + reaches[i - 2] + lengths[i] + reaches[i - 1] for i in range(2, chain.joints - 1)]
    bounds = np.array([first, *rest])
    # Without reaches (design's check=False) the grid's own range stands in for them.
    return np.where(unbounded[: len(bounds)] | unbounded[1 : len(bounds) + 1], np.maximum(bounds, FREE_SEARCH[1]), bounds)


def grid_points(setup: Setup) -> np.ndarray:
    """The search grid of the N − 2 ≥ 1 free distances (rows) and its step on each: for one, the
    2 mm grid of :data:`FREE_SEARCH` (on to :func:`free_bounds` if that is farther); otherwise about
    :data:`GRID_BUDGET` points evenly from :data:`FREE_SEARCH`'s start to :func:`free_bounds`."""
    low, high, step = FREE_SEARCH
    bounds = np.maximum(free_bounds(setup), low + step)
    count = len(bounds)
    if count == 1:
        return np.arange(low, max(high, float(bounds[0])), step)[:, None], np.array([step])
    per_axis = max(2, int(GRID_BUDGET ** (1.0 / count)))
    axes = [np.linspace(low, bound, per_axis) for bound in bounds]
    grid = np.array(np.meshgrid(*axes, indexing="ij")).reshape(count, -1).T
    return grid, np.array([axis[1] - axis[0] for axis in axes])


def combos(chain: Chain):
    """Every orientation combination of t_1…t_{N−2} and t_N."""
    return list(itertools.product((TOWARDS, AWAY), repeat=chain.joints - 1))


def _best(setup: Setup, combo, free: np.ndarray):
    """(objective, free, points) of the best of the routings of ``combo`` at ``free``."""
    points, masks = _evaluate(setup, combo, free)
    objective = _objective(setup, masks)
    index = int(np.argmin(objective))
    return float(objective[index]), free[index % len(free)], points[index]


def _refine(setup: Setup, combo, start: np.ndarray, step: np.ndarray):
    """Refine a grid point of ``combo`` to :data:`XATOL`: Brent's bounded method for one free
    distance (as :func:`repro.takuma.leg.design.default_p1_distance`), nested grids otherwise."""
    value, chosen, points = _best(setup, combo, start[None, :])
    low = FREE_SEARCH[0]
    if len(start) == 1:

        def objective(s):
            return min(_best(setup, combo, np.array([[s]]))[0], 1e6)

        refined = minimize_scalar(
            objective, bounds=(max(start[0] - step[0], low), start[0] + step[0]), method="bounded", options={"xatol": XATOL}
        )
        candidate = _best(setup, combo, np.array([[float(refined.x)]]))
        return candidate if candidate[0] <= value else (value, chosen, points)
    per_axis = 21 if len(start) == 2 else (9 if len(start) == 3 else 5)
    steps = np.array(step, dtype=float)
    while steps.max() > XATOL:
        axes = [np.linspace(max(c - h, low), c + h, per_axis) for c, h in zip(chosen, steps)]
        grid = np.array(np.meshgrid(*axes, indexing="ij")).reshape(len(start), -1).T
        candidate = _best(setup, combo, grid)
        if candidate[0] <= value:
            value, chosen, points = candidate
        # A quarter of the window a round (half for 5 points an axis): slow enough to follow the
        # valleys of a largest distance along the kinks where two pulleys' distances are equal.
        steps = steps * (0.25 if per_axis >= 9 else 0.5)
    return value, chosen, points


@dataclass(frozen=True)
class SearchResult:
    """What :func:`search` found: the best admissible routing (``points`` None if none) with
    its ``objective`` (m), ``free`` distances and ``orientations``; the routings searched and how
    many each constraint ruled out; the routing nearest to admissible with its failures."""

    points: np.ndarray | None
    objective: float
    free: np.ndarray
    orientations: tuple
    searched: int
    ruled_out: dict
    nearest: dict | None


def search(setup: Setup, given=None) -> SearchResult:
    """Search every orientation and (unless ``given``) the free distances for the admissible
    routing with the smallest largest pulley-to-link distance (see the module docstring)."""
    n = setup.chain.joints
    if given is not None:
        grid, step = np.array(given, dtype=float)[None, :], np.zeros(len(given))
    else:
        grid, step = grid_points(setup) if n > 2 else (np.zeros((1, 0)), np.zeros(0))
    starts, counts, searched, nearest = [], dict.fromkeys(("geometry", "short", "crossing", "clearance", "reach"), 0), 0, None
    every, per = np.array(combos(setup.chain)), len(grid)
    batch = max(1, BATCH_ROWS // per)  # orientations evaluated together: numpy's per-call cost dominates small grids
    for first in range(0, len(every), batch):
        combo_rows = np.repeat(every[first : first + batch], per, axis=0)
        free_rows = np.tile(grid, (len(combo_rows) // per, 1))
        points, masks = _evaluate(setup, combo_rows, free_rows)
        objective = _objective(setup, masks)
        searched += len(objective)
        for key in counts:
            counts[key] += int(masks[key].sum())
        nearest = _nearer(setup, nearest, combo_rows, free_rows, points, masks)
        rows = len(free_rows)
        order = np.argsort(objective, kind="stable")[:REFINE_STARTS]
        starts += [
            (float(objective[i]), tuple(int(o) for o in combo_rows[i % rows]), free_rows[i % rows])
            for i in order
            if objective[i] < INFEASIBLE
        ]
    starts.sort(key=lambda item: item[0])
    best = (INFEASIBLE, np.zeros(n - 2), None, None)
    for _, combo, start in starts[: 1 if n == 3 else REFINE_STARTS]:
        value, chosen, points = (
            _refine(setup, combo, start, step) if given is None and n > 2 else _best(setup, combo, start[None])
        )
        if value < best[0]:
            best = (value, np.array(chosen, dtype=float), points, combo)
    if best[2] is not None:
        masks = _masks(setup, best[2][None], np.zeros(1, dtype=bool))
        if masks["reach"][0]:  # the routing nearest its links is beyond reach: so is every other
            nearest = _nearer(setup, None, best[3], best[1][None], best[2][None], masks)
            best = (INFEASIBLE, best[1], None, best[3])
    return SearchResult(best[2], best[0], best[1], best[3], searched, counts, nearest)


def _nearer(setup: Setup, nearest, combo, grid, points, masks):
    """The constructible routing whose largest excess of a pulley gap over its reach is least
    (those with a structural fault counted after all others), with what fails on it."""
    structural = masks["short"] | masks["crossing"] | masks["clearance"]
    excess = (masks["gaps"] - setup.reaches).max(axis=1) if masks["gaps"].shape[1] else np.zeros(len(points))
    score = np.where(masks["geometry"], np.inf, excess + np.where(structural, 1e3, 0.0))
    index = int(np.argmin(score))
    if not np.isfinite(score[index]) or (nearest is not None and nearest["score"] <= score[index]):
        return nearest
    return {
        "score": float(score[index]),
        "points": points[index],
        "gaps": masks["gaps"][index],
        "lengths": masks["lengths"][index],
        "free": grid[index % len(grid)],
        "orientations": tuple(int(o) for o in np.atleast_2d(combo)[index % len(grid) if np.ndim(combo) == 2 else 0]),
        "faults": {key: bool(masks[key][index]) for key in ("short", "crossing", "clearance", "reach")},
    }


def _in_mm(value: float) -> str:
    return f"{value * 1e3:.1f} mm"


def _refusal(setup: Setup, result: SearchResult, given) -> str:
    """The message of a refused request: that no searched routing meets it, every constraint
    that fails on the routing nearest to meeting it, and the nearest alternatives."""
    chain = setup.chain
    where = (
        "at the given free distances"
        if given is not None
        else "of the construction (every tangent orientation; the free distances on a grid up to where no pulley can be "
        "within reach)"
    )
    parts = [f"no routing {where} meets the request ({result.searched} routings tried)"]
    nearest = result.nearest
    if nearest is None:
        parts.append(
            "no tangent construction exists: a wire end or pulley lies inside a circle C_i, "
            "or the closing tangent meets t_N nowhere the sign rule allows"
        )
        return "; ".join(parts)
    counts = result.ruled_out
    ruled = [
        f"{counts['short']} with a segment under {_in_mm(setup.min_segment)} (--min-segment lowers it)"
        if counts["short"]
        else "",
        f"{counts['crossing']} with a segment across another link's axis" if counts["crossing"] else "",
        f"{counts['clearance']} where a segment passes a joint closer than its radius {_in_mm(chain.joint_radius)}"
        if counts["clearance"]
        else "",
        f"{counts['reach']} with a pulley beyond its bracket's reach" if counts["reach"] else "",
    ]
    if any(ruled):
        parts.append("ruled out: " + ", ".join(text for text in ruled if text))
    faults = []
    for i, (gap, reach) in enumerate(zip(nearest["gaps"], setup.reaches), start=1):
        if gap > reach + 1e-12:
            faults.append(f"P{i} {_in_mm(gap)} from the axis of the {chain.names[i]} (reach {_in_mm(reach)})")
    if nearest["faults"]["short"]:
        shortest = int(np.argmin(nearest["lengths"]))
        faults.append(
            f"segment P{shortest}P{shortest + 1} {_in_mm(nearest['lengths'][shortest])} long (buildable minimum "
            f"{_in_mm(setup.min_segment)}; --min-segment lowers it)"
        )
    if nearest["faults"]["crossing"]:
        faults.append("a wire segment crosses the axis of another link")
    if nearest["faults"]["clearance"]:
        faults.append(f"a wire segment passes a joint closer than its radius {_in_mm(chain.joint_radius)}")
    if faults:
        parts.append("nearest routing: " + ", ".join(faults))
    reach_needed = [max(gap, reach) for gap, reach in zip(nearest["gaps"], setup.reaches)]
    if nearest["faults"]["reach"] and not any(nearest["faults"][key] for key in ("short", "crossing", "clearance")):
        parts.append("it would do with reaches " + ", ".join(f"P{i} {_in_mm(r)}" for i, r in enumerate(reach_needed, start=1)))
    return "; ".join(parts)


def _alternatives(setup: Setup, given, check: bool) -> str:
    """The nearest alternatives of a refused request: free distances that do (when given),
    else the largest fraction of the force that a routing meets."""
    if given is not None:
        try:
            other = search(setup)
        except InfeasibleDesignError:
            return ""
        return "" if other.points is None else "; free distances that do: --free " + " ".join(f"{s:.6g}" for s in other.free)
    if not check:
        return ""
    fraction = _fraction(setup.chain, setup.force, setup.statics, setup.tension, setup.min_segment)
    return f"; {fraction:.0%} of the force, {np.round(setup.force * fraction, 3).tolist()} N, can be met" if fraction > 0 else ""


def _fraction(chain, force, statics, tension, min_segment) -> float:
    """The largest fraction (to 1/2^:data:`FRACTION_STEPS`) of ``force`` that a routing meets (0: none)."""
    low, high = 0.0, 1.0
    for _ in range(FRACTION_STEPS):
        middle = (low + high) / 2
        try:
            found = search(_setup(chain, force * middle, statics, tension, min_segment)).points is not None
        except InfeasibleDesignError:
            found = False
        low, high = (middle, high) if found else (low, middle)
    return low


def design(
    chain: Chain,
    force_k=None,
    *,
    polar=None,
    statics: str = "wire",
    tension: float | None = None,
    free=None,
    frame: str = "link",
    min_segment: float = MIN_BUILDABLE_SEGMENT,
    check: bool = True,
    alternatives: bool = True,
) -> ChainDesign:
    """The routing of ``chain`` whose toe pushes with ``force_k`` (Fx, Fy, N, in ``frame``:
    see :func:`repro.takuma.leg.chain.request_in_link_frame`) — or with ``polar`` = (F, ξ) of Takuma Eq. (4), in Σk —
    under ``statics`` (Takuma §2.3, steps 1–6, generalised: see the module's docstring).

    ``free``: the N − 2 free distances (m, each > 0), searched over every orientation, or None
    for the search over them too.  ``min_segment``: the shortest segment (m) admitted, at least
    :data:`MIN_SEGMENT`.  With ``check`` a request no routing meets raises
    :class:`~repro.takuma.leg.chain.NoRoutingError` (see :func:`search`); without, the best constructible routing is
    returned whatever its reach and segments (None of them: :class:`~repro.takuma.leg.chain.NoRoutingError` too).
    ``alternatives=False``: a refusal's message without its nearest alternatives, whose search is most of its cost.
    """
    if not isinstance(alternatives, bool):
        raise InvalidInputError(f"alternatives must be True or False, got {alternatives!r}")
    if (force_k is None) == (polar is None):
        raise InvalidInputError("give the toe force either as force_k = (Fx, Fy) or as polar = (F, xi), not both")
    if polar is not None:
        force_k = force_from_polar(*as_array(polar, (2,), "polar (F, xi)", MAX_COORDINATE))
    else:
        force_k = request_in_link_frame(chain, force_k, frame)
    min_segment = as_bounded(min_segment, "min_segment", MIN_SEGMENT, MAX_LENGTH, " m")
    statics = check_statics(statics)
    n = check_chain(chain).joints
    given = None if free is None else list(as_array(free, (None,), "free distances", MAX_LENGTH, " m", low=0.0, low_open=True))
    if given is not None and len(given) != n - 2:
        raise InvalidInputError(f"a chain of {n} joints has {n - 2} free distance(s), got {len(given)}")
    setup = _setup(
        chain, force_k, statics, tension, min_segment if check else MIN_SEGMENT, None if check else np.full(n - 1, math.inf)
    )
    if check:
        _check_shortening(setup)
    result = search(setup, given)
    if result.points is None:
        raise NoRoutingError(_refusal(setup, result, given) + (_alternatives(setup, given, check) if alternatives else ""))
    points = result.points
    back = np.diff(points, axis=0)
    directions = back / np.hypot(back[:, 0], back[:, 1])[:, None]
    return ChainDesign(
        chain, setup.statics, setup.force, setup.tension, setup.arms, points, setup.joints, result.free, directions,
        result.orientations, result.objective,
    )  # fmt: skip


def _check_shortening(setup: Setup) -> None:
    rate = -float(setup.arms @ (np.linalg.pinv(setup.chain.toe_jacobian()) @ _push(setup)))
    if rate >= 0 and np.any(setup.force != 0):
        raise SlackWireError(
            f"the wire would lengthen by {rate:.3g} mm per mm of toe travel as the leg extends along its push, "
            "for every routing (the moment arms, which the request fixes, decide it): the actuator cannot pull it; "
            "the opposite force would shorten it"
        )


def _push(setup: Setup) -> np.ndarray:
    norm = math.hypot(*setup.force)
    return setup.chain.foot_rotation() @ (setup.force / norm) if norm else np.zeros(2)


def check_feasible(result: ChainDesign, min_segment: float = MIN_BUILDABLE_SEGMENT) -> None:
    """Refuse a routing a builder cannot make, naming every fault: a pulley beyond its
    bracket's reach (:class:`~repro.common.errors.PulleyOffLinkError`), a segment through
    another link's axis or a joint's radius (:class:`~repro.takuma.leg.chain.WireThroughLinkError`), a segment shorter
    than ``min_segment`` (:class:`~repro.takuma.leg.chain.ShortSegmentError`), a wire that lengthens as the leg
    extends (:class:`~repro.takuma.leg.chain.SlackWireError`)."""
    if not isinstance(result, ChainDesign):
        raise InvalidInputError(f"result must be a ChainDesign, got {type(result).__name__}")
    min_segment = as_bounded(min_segment, "min_segment", 0.0, MAX_LENGTH, " m")
    chain = result.chain
    setup = Setup(chain, result.statics, result.tension, result.force, result.arms, result.joints, chain.link_ends(),
                  result.points[0], result.points[-1], min_segment, np.array(chain.reaches))  # fmt: skip
    masks = _masks(setup, result.points[None], np.zeros(1, dtype=bool))
    faults = []
    for i, (gap, reach) in enumerate(zip(masks["gaps"][0], chain.reaches), start=1):
        if gap > reach + 1e-12:
            faults.append(
                (
                    PulleyOffLinkError,
                    f"P{i} would sit {_in_mm(gap)} from the axis of the {chain.names[i]}, "
                    f"more than its bracket's reach of {_in_mm(reach)}",
                )
            )
    if masks["crossing"][0] or masks["clearance"][0]:
        faults.append(
            (
                WireThroughLinkError,
                "a wire segment crosses another link's axis or passes a joint within its radius of "
                f"{chain.joint_radius * 1e3:.2f} mm",
            )
        )
    if masks["short"][0]:
        faults.append(
            (
                ShortSegmentError,
                f"the shortest segment is {masks['lengths'][0].min() * 1e3:.2f} mm, "
                f"under the buildable minimum of {min_segment * 1e3:.2f} mm",
            )
        )
    rate = wire_length_rate(chain, result.points, result.force)
    if rate >= 0 and np.any(result.force != 0):
        faults.append(
            (
                SlackWireError,
                f"the wire would lengthen by {rate:.3g} mm per mm of toe travel as the leg extends: the actuator cannot pull it",
            )
        )
    if faults:
        raise faults[0][0]("; ".join(message for _, message in faults))
