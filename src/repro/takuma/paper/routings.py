"""Takuma 2020's printed routings of Tables 2–3 against the construction (§2.3): how
far each lies from the construction for its desired force (:func:`construction_gaps`),
the force and the free distance within the printed rounding that bring it nearest
(:func:`construction_gap_search`), and how much the 1 cm rounding of the printed
positions can move the predicted force (:func:`rounding_table`).

Nothing here types in a number of the paper: the printed values are read from
``data/`` and only compared against.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.optimize import brentq, minimize_scalar

from repro.common.errors import InfeasibleDesignError, InvalidInputError, NoTangentError, ParallelLinesError
from repro.common.memo import disk_cached
from repro.common.validate import as_count, describe
from repro.takuma.data import parameters_or_default
from repro.takuma.leg.design import construct
from repro.takuma.leg.model import MonopodParameters
from repro.takuma.leg.statics import STATICS, check_statics
from repro.takuma.paper.tables import (
    POSITION_ROUNDING,
    design_near_printed,
    printed_force,
    printed_routings,
    rounding_spread,
    table_coordinates,
)

#: The most positions of P1 :func:`construction_gap_search` samples per routing.
MAX_GAP_SAMPLES = 10_000
#: The columns of :func:`repro.takuma.paper.tables.printed_routings` that
#: :func:`construction_gap_search` reads.
ROUTING_COLUMNS = {"table", "row", "desired_fx_n", "desired_fy_n", "knee", "hip"}


def _check_fx_sign(fx_sign) -> int:
    """The sign (1 or −1) by which the printed desired Fx is multiplied."""
    if isinstance(fx_sign, bool) or not isinstance(fx_sign, (int, np.integer)) or fx_sign not in (1, -1):
        raise InvalidInputError(f"fx_sign must be 1 or -1, got {describe(fx_sign)}")
    return int(fx_sign)



def construction_gaps(params: MonopodParameters | None = None, statics: str = "paper", fx_sign: int = 1) -> pd.DataFrame:
    """How far each printed routing lies from the construction for its desired force.

    The construction is run with P1 where t1 comes nearest the printed hip
    pulley (Fx multiplied by ``fx_sign``); ``hip_gap_mm`` is then the distance of
    the printed hip pulley from t1 and ``knee_gap_mm`` that of the printed knee
    pulley from the constructed P2, both in the printed frame.  A routing that the
    construction produced and that was then rounded to whole centimetres lies
    within √2 × 5 mm ≈ 7.1 mm of both.
    """
    params = parameters_or_default(params)
    statics, fx_sign = check_statics(statics), _check_fx_sign(fx_sign)
    rows = []
    for _, row in printed_routings().iterrows():
        force = (fx_sign * row["desired_fx_n"], row["desired_fy_n"])
        design = design_near_printed(params, force, row["knee"], row["hip"], statics)
        knee_d, hip_d = table_coordinates(params, design.points)
        rows.append(
            {
                "table": row["table"],
                "row": row["row"],
                "fx_sign": fx_sign,
                "designed_knee_mm": np.round(knee_d * 1e3, 1),
                "designed_hip_mm": np.round(hip_d * 1e3, 1),
                "hip_gap_mm": float(np.hypot(*(hip_d - row["hip"])) * 1e3),
                "knee_gap_mm": float(np.hypot(*(knee_d - row["knee"])) * 1e3),
            }
        )
    return pd.DataFrame(rows)


#: Half a unit of the last printed digit of Table 3's desired Fy (printed to 0.1 N).
#: Table 2's Fy and Table 3's Fx are the values the paper set (§3.3, §4), so exact.
FORCE_ROUNDING = 0.05


@disk_cached
def construction_gap_search(
    params: MonopodParameters | None = None,
    statics: str = "paper",
    fx_sign: int = -1,
    samples: int = 61,
    routings: pd.DataFrame | None = None,
) -> pd.DataFrame:
    """Whether each printed knee pulley can come from the construction once everything
    the printing rounded is searched.

    The construction leaves P1's position along t1 free; the printed hip pulley only
    says that P1 lies in the ±5 mm box of its rounding (in the printed frame), and
    Table 3 prints the desired Fy to 0.1 N (±:data:`FORCE_ROUNDING`).  For every
    printed routing and every Fy in the rounding interval (five values, Table 3
    only), the part of t1 inside the hip box is found (where the box-norm distance
    of P1 from the printed hip pulley is at most 5 mm), ``samples`` positions of P1
    on it are tried and the best refined, and the constructed knee pulley's
    box-norm distance from the printed one (the larger coordinate gap, mm) is
    minimised.  A knee pulley is explained by rounding when that minimum is at most
    5 mm: some construction within the rounding of every printed input lands inside
    the box that the printed knee position stands for.  ``nearest_knee_gap_mm`` is
    the same gap for the single construction of :func:`construction_gaps` (P1 where
    t1 passes nearest the printed hip pulley, the force as printed);
    ``smallest_hip_gap_mm`` how close t1 comes to the printed hip pulley (box norm).
    ``routings`` (default :func:`repro.takuma.paper.tables.printed_routings`) has its columns.
    """
    params = parameters_or_default(params)
    statics, fx_sign = check_statics(statics), _check_fx_sign(fx_sign)
    samples = as_count(samples, "samples", 2, MAX_GAP_SAMPLES)
    if routings is not None and not (isinstance(routings, pd.DataFrame) and ROUTING_COLUMNS <= set(routings.columns)):
        raise InvalidInputError(f"routings must be a DataFrame with the columns {sorted(ROUTING_COLUMNS)} of "
                                f"printed_routings(), got {describe(routings)}")
    half = POSITION_ROUNDING * 1e3
    rows = []
    for _, row in (printed_routings() if routings is None else routings).iterrows():
        fy_offsets = np.linspace(-FORCE_ROUNDING, FORCE_ROUNDING, 5) if row["table"] == "Table 3" else np.zeros(1)
        printed_force = (fx_sign * row["desired_fx_n"], row["desired_fy_n"])
        nearest = design_near_printed(params, printed_force, row["knee"], row["hip"], statics)
        best = {"knee": np.inf, "s": None, "fy": None, "hip": np.inf}
        for offset in fy_offsets:
            force = (printed_force[0], printed_force[1] + offset)

            def gaps(s: float) -> tuple[float, float]:
                try:
                    design = construct(params, force, statics=statics, p1_along_t1=s, margin=np.inf)
                except (InfeasibleDesignError, NoTangentError, ParallelLinesError):
                    return np.inf, np.inf
                knee, hip = table_coordinates(params, design.points)
                return float(np.abs(hip - row["hip"]).max() * 1e3), float(np.abs(knee - row["knee"]).max() * 1e3)

            probe = design_near_printed(params, force, row["knee"], row["hip"], statics)
            centre = float((probe.points[1] - probe.points[0]) @ probe.t1.direction)
            window = (max(centre - 0.02, 1e-3), centre + 0.02)
            closest = minimize_scalar(lambda s: gaps(s)[0], bounds=window, method="bounded")
            best["hip"] = min(best["hip"], float(closest.fun))
            if closest.fun > half:
                continue  # t1 misses the hip pulley's box for this force
            def inside(s: float) -> float:
                return gaps(s)[0] - half

            start, stop = window
            low = brentq(inside, start, closest.x) if inside(start) > 0 else start
            high = brentq(inside, closest.x, stop) if inside(stop) > 0 else stop
            grid = np.linspace(low, high, samples)
            knee_gaps = np.array([gaps(float(s))[1] for s in grid])
            k = int(np.argmin(knee_gaps))
            refined = minimize_scalar(
                lambda s: gaps(s)[1], bounds=(grid[max(k - 1, 0)], grid[min(k + 1, samples - 1)]), method="bounded"
            )
            if refined.fun < knee_gaps[k]:
                gap, at = float(refined.fun), float(refined.x)
            else:
                gap, at = float(knee_gaps[k]), float(grid[k])
            if gap < best["knee"]:
                best.update(knee=gap, s=at, fy=force[1])
        rows.append(
            {
                "table": row["table"],
                "row": row["row"],
                "smallest_hip_gap_mm": best["hip"],
                "nearest_knee_gap_mm": float(np.abs(table_coordinates(params, nearest.points)[0] - row["knee"]).max() * 1e3),
                "smallest_knee_gap_mm": best["knee"],
                "p1_along_t1_mm": None if best["s"] is None else best["s"] * 1e3,
                "fy_n": best["fy"],
                "within_rounding": bool(best["knee"] <= half + 1e-9),
            }
        )
    return pd.DataFrame(rows)


def rounding_table(params: MonopodParameters | None = None) -> pd.DataFrame:
    """How much the 1 cm rounding of the printed positions can move the predicted force.

    For every printed routing and statics: Fy at the printed position, the range of
    Fy over the ±5 mm box each printed coordinate stands for, and the largest
    ``|∂Fy/∂coordinate|`` in N per mm.
    """
    params = parameters_or_default(params)
    rows = []
    step = 1e-6
    for _, row in printed_routings().iterrows():
        for statics in STATICS:
            base = printed_force(params, row["knee"], row["hip"], statics)
            low, high = rounding_spread(params, row["knee"], row["hip"], statics)
            slopes = []
            for index in range(4):
                delta = np.zeros(4)
                delta[index] = step
                moved = printed_force(params, row["knee"] + delta[:2], row["hip"] + delta[2:], statics)
                slopes.append(abs(moved.fy - base.fy) / (step * 1e3))
            rows.append(
                {
                    "table": row["table"],
                    "row": row["row"],
                    "statics": statics,
                    "desired_fy_n": row["desired_fy_n"],
                    "fy_n": base.fy,
                    "fy_low_n": low[1],
                    "fy_high_n": high[1],
                    "max_dfy_per_mm": max(slopes),
                    "desired_in_range": bool(low[1] <= row["desired_fy_n"] <= high[1]),
                }
            )
    return pd.DataFrame(rows)
