"""Takuma 2020's tables recomputed: the conventions of its pulley positions, Table 1
and its audit, and the forces that Tables 2–3's routings produce (how far those
routings lie from the construction is :mod:`repro.takuma.paper.routings`).

Nothing here types in a number of the paper: the printed values are read from
``data/`` and only compared against.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_JOINT_ANGLE, MAX_SCALAR, as_array, as_bounded, as_count, as_points, as_posture, describe
from repro.takuma.data import load, parameters_or_default, printed_jump
from repro.takuma.leg.design import Design, construct, wire_ends
from repro.takuma.leg.model import (
    MAX_LENGTH,
    MAX_TOE_FORCE,
    SHANK,
    THIGH,
    MonopodParameters,
    carry_k,
    joint_positions,
    sigma0_to_sigma_k,
    sigma_k_to_sigma0,
)
from repro.takuma.leg.statics import (
    STATICS,
    Routing,
    ToeWrench,
    difference_matrix,
    eq4_rhs,
    forward_force,
    paper_torques,
    required_moment_arms,
    wire_torques,
    wire_torques_finite_difference,
)

#: How the positions printed in Tables 2–3 and §2.4 can be read.  ``straight``:
#: every point is stated in Σk at θ = (0, 0, π/2) and moves with its link (the
#: reading §2.4 states for P0 and P3).  ``pulleys-at-jump``: P0 and P3 as in
#: ``straight``, P1 and P2 in Σk at the jumping posture.  ``all-at-jump``: every
#: point in Σk at the jumping posture.
READINGS = ("straight", "pulleys-at-jump", "all-at-jump")

#: The reading the book uses: the one §2.4 states for P0 and P3 (the text fixes it; chapter *Experiments* compares the others).
TABLE_READING = "straight"

#: Half a unit of the last printed digit: the printed pulley positions are in
#: whole centimetres.
POSITION_ROUNDING = 0.005


#: The most random postures :func:`eq2_vs_wire_sample` draws.
MAX_SAMPLE_POSTURES = 100_000
#: The columns of Table 3 that :func:`xi_hypotheses` reads.
XI_COLUMNS = {"number", "desired_fx_n", "desired_fy_n", "xi_rad"}


def check_reading(reading: str) -> str:
    if not isinstance(reading, str) or reading not in READINGS:
        raise InvalidInputError(f"reading must be one of {READINGS}, got {reading!r}")
    return reading


def printed_jump_points(params: MonopodParameters, trial: str = "successful") -> np.ndarray:
    """P0…P3 in Σ0 at the jumping posture of the routing of §3.4's jump ``trial``
    (:func:`repro.takuma.data.printed_jump`)."""
    jump = printed_jump(trial)
    return routing_points(params, jump.knee, jump.hip)


def routing_points(params: MonopodParameters, knee_k, hip_k, theta=None, reading: str = TABLE_READING) -> np.ndarray:
    """P0…P3 in Σ0 at ``theta`` (default: the jumping posture) for a routing printed as
    knee pulley ``knee_k`` = P2 and hip pulley ``hip_k`` = P1, under ``reading``."""
    check_reading(reading)
    theta = as_posture(params.jump_posture if theta is None else theta)
    knee_k = as_array(knee_k, (2,), "knee pulley (xk, yk)", MAX_LENGTH, " m")
    hip_k = as_array(hip_k, (2,), "hip pulley (xh, yh)", MAX_LENGTH, " m")
    lengths, ref = params.lengths, params.reference_posture
    if reading == "all-at-jump":
        fixed = np.array([params.p0_k, params.p3_k])
        p0, p3 = sigma_k_to_sigma0(fixed, theta, lengths)
    else:
        p0, p3 = wire_ends(params, theta)
    if reading == "straight":
        hip_k = carry_k(hip_k, THIGH, ref, theta, lengths)
        knee_k = carry_k(knee_k, SHANK, ref, theta, lengths)
    p1, p2 = sigma_k_to_sigma0(np.array([hip_k, knee_k]), theta, lengths)
    return np.array([p0, p1, p2, p3])


def table_coordinates(params: MonopodParameters, points, theta=None) -> tuple[np.ndarray, np.ndarray]:
    """(knee, hip) pulley positions as Tables 2–3 print them (reading ``straight``)
    for P1, P2 given in Σ0 at ``theta`` (default: the jumping posture)."""
    theta = as_posture(params.jump_posture if theta is None else theta)
    lengths, ref = params.lengths, params.reference_posture
    p_k = sigma0_to_sigma_k(as_points(points, 4, "routing points")[1:3], theta, lengths)
    hip = carry_k(p_k[0], THIGH, theta, ref, lengths)
    knee = carry_k(p_k[1], SHANK, theta, ref, lengths)
    return knee, hip


def printed_force(params, knee_k, hip_k, statics: str, tension=None, reading: str = TABLE_READING) -> ToeWrench:
    """The toe wrench of a routing printed as (knee, hip), under ``statics``."""
    points = routing_points(params, knee_k, hip_k, reading=reading)
    return forward_force(points, params.jump_posture, params.lengths, params.tension_or_own(tension), statics)


#: Table columns of a toe wrench: field → (column suffix, factor from SI).
WRENCH_COLUMNS = {"fx": ("fx_n", 1.0), "fy": ("fy_n", 1.0), "moment": ("moment_nm", 1.0), "cop": ("cop_mm", 1e3)}


def statics_columns(params: MonopodParameters, points, fields=("fx", "fy", "moment"), tension=None) -> dict:
    """The toe wrench of the wire through ``points`` (P0…P3 in Σ0 at the jumping posture)
    under each statics, as table columns ``paper_fx_n``, ``paper_fy_n``, …, ``wire_…``
    (``fields`` chosen from :data:`WRENCH_COLUMNS`; the centre of pressure in mm)."""
    tension = params.tension_or_own(tension)
    unknown = [field for field in fields if not isinstance(field, str) or field not in WRENCH_COLUMNS]
    if unknown:
        raise InvalidInputError(f"fields must be chosen from {list(WRENCH_COLUMNS)}, got {unknown}")
    columns = {}
    for statics in STATICS:
        wrench = forward_force(points, params.jump_posture, params.lengths, tension, statics)
        for field in fields:
            suffix, factor = WRENCH_COLUMNS[field]
            value = getattr(wrench, field)
            columns[f"{statics}_{suffix}"] = value * factor
    return columns


# ---------------------------------------------------------------- Table 1


def circle_radii(
    fy, params: MonopodParameters, *, tension=None, theta=None, lengths=None, xi=np.pi / 2, statics="paper"
) -> np.ndarray:
    """Radii ``|ρi|`` (m) of C1, C2, C3 for a vertical force ``fy`` (Table 1's recipe).

    ``paper`` follows Takuma Eq. (5) (Takuma Eq. (4) at ξ = π/2 with K = −F/T and F = Fy, as the
    paper's Table 1 does); ``wire`` the first-principles statics.  The keyword
    arguments replace a parameter, for the hypotheses of :func:`table1_hypotheses`.
    """
    fy = as_bounded(fy, "fy", -MAX_TOE_FORCE, MAX_TOE_FORCE, " N")
    xi = as_bounded(xi, "xi", -MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, " rad")
    tension = params.tension_or_own(tension)
    theta = params.jump_posture if theta is None else theta
    lengths = params.lengths if lengths is None else lengths
    if statics == "paper":
        return np.abs(np.linalg.solve(difference_matrix(), eq4_rhs(theta, lengths, fy, xi, tension)))
    force = np.array([np.cos(xi), np.sin(xi)]) * fy
    return np.abs(required_moment_arms(force, theta, lengths, tension, statics))


def table1(params: MonopodParameters | None = None, statics: str = "paper") -> pd.DataFrame:
    """Table 1 recomputed from the stated parameters beside the printed values.

    Columns follow the CLI: ``fy_n, c1_mm…c3_mm, c1_paper_mm…, c1_rel_err…``
    (relative error = (recomputed − printed) / printed).
    """
    params = parameters_or_default(params)
    printed = load("takuma2020_table1.csv")
    radii = np.array([circle_radii(fy, params, statics=statics) for fy in printed["fy_n"]]) * 1e3
    frame = pd.DataFrame({"fy_n": printed["fy_n"]})
    for i in range(3):
        frame[f"c{i + 1}_mm"] = radii[:, i]
    for i in range(3):
        frame[f"c{i + 1}_paper_mm"] = printed[f"c{i + 1}_mm"]
    for i in range(3):
        frame[f"c{i + 1}_rel_err"] = (radii[:, i] - printed[f"c{i + 1}_mm"]) / printed[f"c{i + 1}_mm"]
    return frame


def cells_matching(computed_mm, printed_mm, half_unit: float = 0.05) -> np.ndarray:
    """Which computed cells round to the printed value (``|difference|`` ≤ half a unit)."""
    computed = as_array(computed_mm, None, "computed_mm", MAX_SCALAR)
    printed = as_array(printed_mm, computed.shape, "printed_mm", MAX_SCALAR)
    return np.abs(computed - printed) <= as_bounded(half_unit, "half_unit", 0.0, MAX_SCALAR) + 1e-9


@dataclass(frozen=True)
class Hypothesis:
    """One explanation tried for Table 1: what it changes, the fitted values, and
    how many of the 27 printed cells it reproduces to the printed 0.1 mm."""

    name: str
    changes: str
    fitted: dict
    cells_matched: int
    max_deviation_mm: float
    within_printed_rounding: bool


def _table1_under(params, printed, **overrides) -> np.ndarray:
    return np.array([circle_radii(fy, params, **overrides) for fy in printed["fy_n"]]) * 1e3


def table1_hypotheses(params: MonopodParameters | None = None) -> list[Hypothesis]:
    """Test explanations of the gap between Table 1 and Takuma Eq. (5) with the stated parameters.

    Each hypothesis frees a few parameters and fits them by least squares to the
    27 printed cells; a hypothesis "holds" when the fit reproduces every cell to
    the printed rounding *and* its fitted posture stays within the rounding of the
    printed posture (±0.005 rad).
    """
    params = parameters_or_default(params)
    printed = load("takuma2020_table1.csv")
    target = printed[["c1_mm", "c2_mm", "c3_mm"]].to_numpy()
    theta0 = np.asarray(params.jump_posture)
    lengths0 = np.asarray(params.lengths)

    def posture(t2=None, t3=None):
        return np.array([theta0[0], theta0[1] if t2 is None else t2, theta0[2] if t3 is None else t3])

    candidates = [
        ("stated", "nothing: Takuma Eq. (5) with the stated parameters", [], lambda x: {}),
        ("wire statics", "the first-principles statics instead of Takuma Eq. (2)", [], lambda x: {"statics": "wire"}),
        ("tension", "T fitted", [params.tension], lambda x: {"tension": x[0]}),
        ("foot length", "l4 fitted", [lengths0[3]], lambda x: {"lengths": np.r_[lengths0[:3], x[0]]}),
        ("direction", "ξ fitted", [np.pi / 2], lambda x: {"xi": x[0]}),
        ("posture", "θ2, θ3 fitted", list(theta0[1:]), lambda x: {"theta": posture(*x)}),
        (
            "tension + ankle",
            "T and θ3 fitted",
            [params.tension, theta0[2]],
            lambda x: {"tension": x[0], "theta": posture(t3=x[1])},
        ),
        (
            "tension + posture",
            "T, θ2 and θ3 fitted",
            [params.tension, *theta0[1:]],
            lambda x: {"tension": x[0], "theta": posture(*x[1:])},
        ),
        ("lengths", "l2, l3, l4 fitted", list(lengths0[1:]), lambda x: {"lengths": np.r_[lengths0[0], x]}),
    ]
    results = []
    for name, changes, start, overrides in candidates:
        if start:
            fit = least_squares(lambda x: (_table1_under(params, printed, **overrides(x)) - target).ravel(), start)
            x = fit.x
        else:
            x = np.array([])
        computed = _table1_under(params, printed, **overrides(x))
        used = overrides(x)
        fitted = {}
        for key, value in used.items():
            if key == "theta":
                fitted.update({"theta2": float(value[1]), "theta3": float(value[2])})
            elif key == "lengths":
                fitted.update({f"l{i + 1}": float(v) for i, v in enumerate(value) if v != lengths0[i]})
            elif key != "statics":
                fitted[key] = float(value)
        in_rounding = all(abs(fitted[f"theta{i}"] - theta0[i - 1]) <= 0.005 + 1e-12 for i in (2, 3) if f"theta{i}" in fitted)
        results.append(
            Hypothesis(
                name,
                changes,
                fitted,
                int(cells_matching(computed, target).sum()),
                float(np.abs(computed - target).max()),
                in_rounding,
            )
        )
    return results


def c3_tension_interval(params: MonopodParameters | None = None) -> tuple[float, float]:
    """The tensions T for which every printed C3 = ``l4 |Fy| / T`` rounds to the table.

    C3 depends on no angle (row 3 of Takuma Eq. (5)), so this interval is what the C3
    column alone says about T.  Returns (low, high) in N; empty if low > high.
    """
    params = parameters_or_default(params)
    printed = load("takuma2020_table1.csv")
    l4 = params.lengths[3] * 1e3
    low, high = 0.0, np.inf
    for fy, c3 in zip(printed["fy_n"], printed["c3_mm"]):
        # l4 |Fy| / T must lie in [c3 - 0.05, c3 + 0.05].
        low = max(low, l4 * abs(fy) / (c3 + 0.05))
        high = min(high, l4 * abs(fy) / (c3 - 0.05))
    return float(low), float(high)


# ---------------------------------------------------------------- Tables 2 and 3


def force_table(params: MonopodParameters | None = None, reading: str = TABLE_READING) -> pd.DataFrame:
    """For every routing of Tables 2 and 3: desired, measured and predicted toe forces.

    Predictions use the printed (1 cm-rounded) positions under each statics model;
    ``*_moment_nm`` is the contact moment that no toe force explains and
    ``*_cop_mm`` where the ground would have to push for it (mm along Xk from the
    toe; the sole lies between the heel and the toe, i.e. at negative values).
    """
    params = parameters_or_default(params)
    rows = []
    for _, row in printed_routings().iterrows():
        entry = {key: row[key] for key in ("table", "row", "desired_fx_n", "desired_fy_n", "measured_fx_n", "measured_fy_n")}
        points = routing_points(params, row["knee"], row["hip"], reading=reading)
        rows.append({**entry, **statics_columns(params, points, ("fx", "fy", "moment", "cop"))})
    return pd.DataFrame(rows)


def reading_scores(params: MonopodParameters | None = None) -> pd.DataFrame:
    """How well each reading of the printed positions lets the paper's own model
    return the forces the paper designed them for: RMS of (predicted − desired)."""
    params = parameters_or_default(params)
    rows = []
    for reading in READINGS:
        table = force_table(params, reading)
        for statics in STATICS:
            rows.append(
                {
                    "reading": reading,
                    "statics": statics,
                    "rms_fy_vs_desired_n": float(np.sqrt(np.mean((table[f"{statics}_fy_n"] - table["desired_fy_n"]) ** 2))),
                    "rms_fx_vs_desired_n": float(np.sqrt(np.mean((table[f"{statics}_fx_n"] - table["desired_fx_n"]) ** 2))),
                    "rms_fy_vs_measured_n": float(np.sqrt(np.mean((table[f"{statics}_fy_n"] - table["measured_fy_n"]) ** 2))),
                }
            )
    return pd.DataFrame(rows)


def design_near_printed(params: MonopodParameters, force, knee_k, hip_k, statics: str) -> Design:
    """The construction for ``force`` with P1 placed on t1 where it comes nearest the
    printed hip pulley: the unrounded design the printed row most likely rounds."""
    probe = construct(params, force, statics=statics, margin=np.inf)
    hip_0 = routing_points(params, knee_k, hip_k)[1]
    s = float((hip_0 - probe.t1.point) @ probe.t1.direction)
    return construct(params, force, statics=statics, p1_along_t1=s, margin=np.inf)


def rounding_spread(params: MonopodParameters, knee_k, hip_k, statics: str) -> tuple[np.ndarray, np.ndarray]:
    """Smallest and largest (Fx, Fy) over the 16 corners of the ±5 mm box that the
    printed 1 cm positions stand for."""
    knee_k = as_array(knee_k, (2,), "knee pulley (xk, yk)", MAX_LENGTH, " m")
    hip_k = as_array(hip_k, (2,), "hip pulley (xh, yh)", MAX_LENGTH, " m")
    forces = []
    for signs in product((-1, 1), repeat=4):
        delta = POSITION_ROUNDING * np.array(signs)
        wrench = printed_force(params, np.asarray(knee_k) + delta[:2], np.asarray(hip_k) + delta[2:], statics)
        forces.append((wrench.fx, wrench.fy))
    forces = np.array(forces)
    return forces.min(axis=0), forces.max(axis=0)


def xi_hypotheses(frame: pd.DataFrame | None = None) -> pd.DataFrame:
    """Candidate formulas for Table 3's ξ column, each evaluated on the printed forces."""
    if frame is None:
        frame = load("takuma2020_table3.csv")
    elif not (isinstance(frame, pd.DataFrame) and XI_COLUMNS <= set(frame.columns)):
        raise InvalidInputError(f"frame must be a DataFrame with the columns {sorted(XI_COLUMNS)} of Table 3, "
                                f"got {describe(frame)}")
    fx, fy = frame["desired_fx_n"].to_numpy(), frame["desired_fy_n"].to_numpy()
    for name, values in (("desired_fx_n", fx), ("desired_fy_n", fy), ("xi_rad", frame["xi_rad"].to_numpy())):
        as_array(values, (None,), f"frame column {name}", MAX_SCALAR)
    if not np.all(fy != 0.0):
        raise InvalidInputError("frame column desired_fy_n has a zero: atan(Fx/Fy) is undefined there")
    formulas = {
        "atan(Fx/Fy) (as printed)": np.arctan(fx / fy),
        "atan2(Fy, Fx)": np.arctan2(fy, fx),
        "atan2(-Fy, Fx)": np.arctan2(-fy, fx),
        "atan2(-Fy, -Fx)": np.arctan2(-fy, -fx),
    }
    rows = []
    for name, values in formulas.items():
        rows.append(
            {
                "formula": name,
                **{f"row {n}": v for n, v in zip(frame["number"], values)},
                "rows_matched": int(np.sum(np.abs(values - frame["xi_rad"].to_numpy()) <= 0.005 + 1e-9)),
            }
        )
    return pd.DataFrame(rows)


def printed_routings() -> pd.DataFrame:
    """Every routing of Tables 2 and 3 in one frame: table, row, desired and measured
    force (Table 2 measures no Fx: NaN), positions."""
    rows = []
    for label, frame in (("Table 2", load("takuma2020_table2.csv")), ("Table 3", load("takuma2020_table3.csv"))):
        for index, row in frame.iterrows():
            rows.append(
                {
                    "table": label,
                    "row": int(row["number"]) if "number" in row else index + 1,
                    "desired_fx_n": float(row["desired_fx_n"]) if "desired_fx_n" in row else 0.0,
                    "desired_fy_n": float(row["desired_fy_n"]),
                    "measured_fx_n": float(row["measured_fx_n"]) if "measured_fx_n" in row else np.nan,
                    "measured_fy_n": float(row["measured_fy_n"]),
                    "knee": np.array([row["xk_m"], row["yk_m"]]),
                    "hip": np.array([row["xh_m"], row["yh_m"]]),
                }
            )
    return pd.DataFrame(rows)


def eq2_vs_wire_sample(params: MonopodParameters | None = None, count: int = 200, seed: int = 0) -> pd.DataFrame:
    """Takuma Eq. (2) against the wire's virtual work at random postures.

    The routing of the successful jump (Table 2, row 2, as printed) is carried to
    ``count`` postures drawn uniformly from ±π/2 about the jumping posture; for
    each, the torques of both models, the finite-difference check of the wire
    model, and the residual of the explanation "Takuma Eq. (2) summed from each joint
    outwards is the wire's torque".
    """

    params = parameters_or_default(params)
    count = as_count(count, "count", 1, MAX_SAMPLE_POSTURES)
    seed = as_count(seed, "seed", 0, 2**63 - 1)
    jump = printed_routings().iloc[1]
    routing = Routing.from_sigma0(routing_points(params, jump["knee"], jump["hip"]), params.jump_posture, params.lengths)
    rng = np.random.default_rng(seed)
    outward_sum = np.triu(np.ones((3, 3)))
    rows = []
    for theta in np.asarray(params.jump_posture) + rng.uniform(-np.pi / 2, np.pi / 2, size=(count, 3)):
        points = routing.points(theta)
        joints = joint_positions(theta, params.lengths)[:3]
        paper = paper_torques(points, joints, params.tension)
        wire = wire_torques(points, joints, params.tension)
        numeric = wire_torques_finite_difference(routing, theta, params.tension)
        rows.append(
            {
                "max_paper_minus_wire_nm": float(np.abs(paper - wire).max()),
                "max_wire_minus_fd_nm": float(np.abs(wire - numeric).max()),
                "max_outward_sum_residual_nm": float(np.abs(outward_sum @ paper - wire).max()),
            }
        )
    return pd.DataFrame(rows)
