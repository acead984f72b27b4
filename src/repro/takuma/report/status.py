"""The reproduction status of Takuma 2020's equations, tables and figures, each
computed from the comparison it reports on.

Tables 2–3's printed positions are read as §2.4 states P0 and P3: every point in Σk at
θ = (0, 0, π/2), moving with its link (:data:`repro.takuma.paper.tables.TABLE_READING`);
the text fixes that reading, no fit chooses it.  The sign of Table 3's Fx is not fixed by
the text, so every check that depends on it is made under both readings and reported
under both.  "Takuma Eq. (2)" in a finding is the paper's model, Eq. (2) with the sign that
makes the wire push the toe down (:data:`repro.takuma.leg.statics.PAPER_SIGN`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from repro.common.display import count_of
from repro.common.errors import InvalidInputError
from repro.common.status import (
    BEYOND,
    CONTRADICTED,
    INCONSISTENT,
    MODELLING_ERROR,
    NOT_IDENTIFIED,
    NOT_RECOMPUTABLE,
    REGENERATED,
    REPRODUCED,
    TYPO,
    UNSTATED_PARAMETER,
    Entry,
)
from repro.common.validate import describe
from repro.takuma.data import load, parameters_or_default
from repro.takuma.leg.body import BodyParameters
from repro.takuma.leg.design import construct
from repro.takuma.leg.model import joint_positions
from repro.takuma.leg.statics import eq2_torques_as_printed, forward_force, paper_torques, toe_wrench, wire_torques
from repro.takuma.paper.routings import construction_gap_search, rounding_table
from repro.takuma.paper.symbolic import eq4_at_vertical_minus_eq5
from repro.takuma.paper.tables import (
    POSITION_ROUNDING,
    READINGS,
    TABLE_READING,
    c3_tension_interval,
    force_table,
    printed_force,
    printed_routings,
    rounding_spread,
    routing_points,
    table1,
    table1_hypotheses,
    xi_hypotheses,
)
from repro.takuma.sim.bullet import force_trace
from repro.takuma.studies import (
    LIMIT_FRICTION,
    LIMIT_RADIUS,
    THIN_PIN_RADIUS,
    VERTICAL_TOLERANCE_DEG,
    best_thin_pin,
    force_plate_table,
    jump_table,
    limitations_fit,
)

PAPER = "Takuma 2020"


def simulation_assumptions(body: BodyParameters | None = None) -> str:
    """What every simulated verdict rests on that the paper does not state: the link
    masses, where the centre of mass is, the ground friction (:class:`repro.takuma.leg.body.BodyParameters`)."""
    body = BodyParameters() if body is None else body
    if not isinstance(body, BodyParameters):
        raise InvalidInputError(f"body must be BodyParameters, got {describe(body)}")
    grams = ", ".join(f"{m * 1e3:g}" for m in body.masses)
    return (
        f"masses {grams} g (trunk, thigh, shank, foot), the thigh's, shank's and foot's centres of mass at their "
        "middles and the trunk's where it puts the whole body's over the toe at the jumping posture (§3.1's "
        f"condition, made true by construction), ground friction {body.friction:g}; none is stated in the paper"
    )


def eq2_comparison(params=None) -> dict:
    """Takuma Eq. (2) against the wire's virtual work on every printed routing of Tables 2–3."""
    params = parameters_or_default(params)
    joints = joint_positions(params.jump_posture, params.lengths)[:3]
    outward_sum = np.triu(np.ones((3, 3)))
    differences, residuals = [], []
    for _, row in printed_routings().iterrows():
        points = routing_points(params, row["knee"], row["hip"])
        paper = paper_torques(points, joints, params.tension)
        wire = wire_torques(points, joints, params.tension)
        differences.append(np.abs(paper - wire).max())
        residuals.append(np.abs(outward_sum @ paper - wire).max())
    jump = printed_routings().iloc[1]  # Table 2, row 2: the routing of the successful jump
    points = routing_points(params, jump["knee"], jump["hip"])
    printed_sign = toe_wrench(eq2_torques_as_printed(points, joints, params.tension), params.jump_posture, params.lengths)
    return {
        "max_difference_nm": float(max(differences)),
        "absolute_angle_residual_nm": float(max(residuals)),
        "printed_sign_fy_n": printed_sign.fy,
    }


def construction_residual(params=None) -> float:
    """Largest ``|forward force − requested force|`` (N) over the constructions of Fig. 6."""
    params = parameters_or_default(params)
    worst = 0.0
    for statics in ("paper", "wire"):
        for fy in load("takuma2020_fig6.csv")["fy_n"]:
            design = construct(params, (0.0, fy), statics=statics, margin=np.inf)
            wrench = forward_force(design.points, design.theta, params.lengths, params.tension, statics)
            worst = max(worst, abs(wrench.fx), abs(wrench.fy - fy), abs(wrench.moment))
    return worst


def rms(a, b) -> float:
    """Root mean square of ``a − b``."""
    return float(np.sqrt(np.mean((np.asarray(a, dtype=float) - np.asarray(b, dtype=float)) ** 2)))


def eq5_entry(params=None) -> Entry:
    """Takuma Eq. (5) follows from Takuma Eq. (4) at ξ = π/2: reproduced when sympy simplifies their
    difference to zero (``params``, checked like every entry's, enters no step of it)."""
    parameters_or_default(params)
    symbolic_ok = all(value == 0 for value in eq4_at_vertical_minus_eq5())
    return Entry(
        PAPER,
        "Takuma Eq. (5) from Takuma Eq. (4) at ξ = π/2",
        REPRODUCED if symbolic_ok else INCONSISTENT,
        "sympy: Takuma Eq. (4) − Takuma Eq. (5) simplifies to zero" if symbolic_ok else "sympy finds a non-zero difference",
        "monopod_model",
        "takuma-eq5",
        "" if symbolic_ok else NOT_IDENTIFIED,
    )


def eq2_entry(params=None) -> Entry:
    """Takuma Eq. (2) against Takuma Eq. (1) (:func:`eq2_comparison`): the paper is
    inconsistent with itself when the torques of Takuma Eq. (2), with the sign that makes
    the wire push the toe down, differ from the virtual work of the wire in the relative
    joint angles of Takuma Eq. (1) by more than 1e-9 N·m on a printed routing; the cause
    tested is that Takuma Eq. (2) is written for absolute link angles (a modelling error)."""
    eq2 = eq2_comparison(params)
    explained = eq2["absolute_angle_residual_nm"] < 1e-9
    differs = eq2["max_difference_nm"] > 1e-9
    return Entry(
        PAPER,
        "Takuma Eq. (2), joint torques of the wire",
        INCONSISTENT if differs else REPRODUCED,
        f"Takuma Eq. (2) with its sign reversed and −T ∂L/∂θ in the joint angles of Takuma Eq. (1) differ by up to "
        f"{eq2['max_difference_nm']:.3f} N·m on the paper's "
        + (
            "routings; summed from each joint outwards it equals them to "
            f"{eq2['absolute_angle_residual_nm']:.1e} N·m, so Takuma Eq. (2) holds for absolute link angles "
            "(Higashimori's), not for the relative angles of Takuma Eq. (1)"
            if explained
            else "routings, and the absolute-angle reading does not explain it"
        )
        + f"; the printed sign is a second error: as printed, the jump routing pulls the toe up "
        f"(Fy = {eq2['printed_sign_fy_n']:+.2f} N)",
        "monopod_model",
        "takuma-eq2-vs-wire",
        "" if not differs else (MODELLING_ERROR if explained else NOT_IDENTIFIED),
    )


#: The columns of Takuma Eq. (5) are each proportional to the magnitude of Fy, so Table 1's 27 cells fix
#: three slopes: a hypothesis with this many unbounded free parameters fits any table.
TABLE1_SLOPES = 3


def table1_entry(params=None) -> Entry:
    """Table 1 against its own Takuma Eq. (5) with the stated parameters: reproduced when every
    cell rounds to the printed 0.1 mm; otherwise the hypotheses that reproduce every cell
    (:func:`repro.takuma.paper.tables.table1_hypotheses`), those with :data:`TABLE1_SLOPES` or
    more unbounded free parameters flagged as non-discriminating (a posture is bounded
    by its printed rounding).  The cause is an unstated parameter when a discriminating
    hypothesis holds."""
    params = parameters_or_default(params)
    frame = table1(params)
    printed = frame[["c1_paper_mm", "c2_paper_mm", "c3_paper_mm"]].to_numpy()
    computed = frame[["c1_mm", "c2_mm", "c3_mm"]].to_numpy()
    matched = int(np.sum(np.abs(computed - printed) <= 0.05 + 1e-9))
    holding = [h for h in table1_hypotheses(params) if h.cells_matched == printed.size and h.within_printed_rounding]
    free = {h.name: sum(not key.startswith("theta") for key in h.fitted) for h in holding}
    telling = [h.changes for h in holding if free[h.name] < TABLE1_SLOPES]
    idle = [h.changes for h in holding if free[h.name] >= TABLE1_SLOPES]
    low, high = c3_tension_interval(params)
    if matched == printed.size:
        return Entry(PAPER, "Table 1, radii of C1–C3", REPRODUCED, "all cells match to 0.1 mm", "geometric_design",
                     "takuma-table1")  # fmt: skip
    finding = (
        f"{count_of(matched, printed.size, 'cells')} follow from Takuma Eq. (5) with the stated T = {params.tension:g} N; "
        f"all {printed.size} with {', or '.join(telling) or 'none of the hypotheses tried'}"
        + (f" (also with {', '.join(idle)}, which fits any table: {TABLE1_SLOPES} free lengths for {TABLE1_SLOPES} "
           "slopes)" if idle else "")
        + f"; the C3 column alone, which contains no angle, needs {low:.3f} N ≤ T ≤ {high:.3f} N"
    )  # fmt: skip
    return Entry(PAPER, "Table 1, radii of C1–C3", INCONSISTENT, finding, "geometric_design", "takuma-table1",
                 UNSTATED_PARAMETER if telling else NOT_IDENTIFIED)  # fmt: skip


def construction_entry(params=None) -> Entry:
    """Figs. 3 and 6 regenerated; the implementation check is that the construction's
    forward force is within 1e-9 N of the request (the same statics on both sides, so it
    tests the software, not the paper).  The drawings themselves are missing from the text."""
    params = parameters_or_default(params)
    worst = construction_residual(params)
    return Entry(
        PAPER,
        "Fig. 3 and Fig. 6 a–c, circles and tangents",
        REGENERATED if worst < 1e-9 else INCONSISTENT,
        f"drawn from the construction (implementation check: its forward force differs from the requested one by at "
        f"most {worst:.1e} N); the circles are Takuma Eq. (5)'s at the stated T = {params.tension:g} N, which Table 1 "
        "does not follow, and where P1 sits on t1 is the book's choice (§2.3 leaves it open); the paper's drawings are "
        "missing from the extraction",
        "geometric_design",
        "takuma-fig6",
        "" if worst < 1e-9 else NOT_IDENTIFIED,
    )


def _rows(table: str):
    routings = printed_routings()
    return routings[routings.table == table]


def _knee_verdict(search) -> tuple[int, int, str]:
    """(knees outside their box, hips t1 passes through, the gap range of the outside ones
    and how many of them have no construction whose t1 reaches their hip box at all)."""
    half = POSITION_ROUNDING * 1e3
    off = search[~search.within_rounding]
    finite = off.smallest_knee_gap_mm[np.isfinite(off.smallest_knee_gap_mm)]
    low, high = (f"{finite.min():.1f}", f"{finite.max():.1f}") if len(finite) else ("", "")
    parts = [f"{low if low == high else f'{low}–{high}'} mm from the nearest construction"] if len(finite) else []
    if len(finite) < len(off):
        parts.append(f"{len(off) - len(finite)} with no construction whose t1 reaches the hip box")
    return len(off), int(np.sum(search.smallest_hip_gap_mm <= half + 1e-9)), ", ".join(parts)


def table2_pulleys_entry(params=None) -> Entry:
    """Table 2's pulleys against the construction for their desired force (Fx = 0, so no sign
    reading enters), P1 searched over the rounding box of the printed hip pulley
    (:func:`repro.takuma.paper.routings.construction_gap_search`): a knee pulley is off when no
    construction within that rounding puts it inside its ±5 mm box.  The cause tested is
    Table 1's tension (the middle of :func:`repro.takuma.paper.tables.c3_tension_interval`)."""
    params = parameters_or_default(params)
    rows = _rows("Table 2")
    off, hips, span = _knee_verdict(construction_gap_search(params, routings=rows))
    table1_t = float(np.mean(c3_tension_interval(params)))
    off_t, _, span_t = _knee_verdict(construction_gap_search(replace(params, tension=table1_t), routings=rows))
    return Entry(
        PAPER,
        "Table 2, pulley positions",
        INCONSISTENT if off else REPRODUCED,
        f"t1 passes through the rounding box of {count_of(hips, len(rows), 'printed hip pulleys')}; searched over where "
        f"P1 sits in that box, {count_of(off, len(rows), 'printed knee pulleys')} stay outside their box "
        f"({span}, box norm), although "
        "§3.3 says the positions were calculated by the construction for these forces; "
        f"with Table 1's T = {table1_t:.2f} N, {count_of(off_t, len(rows))} stay outside ({span_t})",
        "experiments",
        "takuma-construction-gaps",
        "" if not off else (UNSTATED_PARAMETER if not off_t else NOT_IDENTIFIED),
    )


def table3_pulleys_entry(params=None) -> Entry:
    """Table 3's pulleys against the construction for their desired force, searched over
    the rounding of P1 and of Table 3's printed Fy, under both readings of the sign of
    its Fx (the toe's push along +Xk, the book's convention, or the ground's reaction,
    towards the heel): the knees are the paper's own inconsistency when they are off
    under both, and cannot be recomputed without the sign when only one reading puts them off."""
    params = parameters_or_default(params)
    rows = _rows("Table 3")
    verdicts = {sign: _knee_verdict(construction_gap_search(params, fx_sign=sign, routings=rows)) for sign in (1, -1)}
    off = [verdicts[sign][0] for sign in (1, -1)]
    status = REPRODUCED if not any(off) else (INCONSISTENT if all(off) else NOT_RECOMPUTABLE)
    words = {1: "read as the toe's push along +Xk", -1: "read as the ground's reaction (towards the heel)"}
    return Entry(
        PAPER,
        "Table 3, pulley positions",
        status,
        "; ".join(
            f"with Fx {words[sign]}, t1 passes through the box of {count_of(verdicts[sign][1], len(rows), 'hip pulleys')} "
            f"and {count_of(verdicts[sign][0], len(rows), 'knee pulleys')} stay outside theirs ({verdicts[sign][2]})"
            for sign in (1, -1)
        )
        + ("; missing: which sign Table 3's Fx has" if status == NOT_RECOMPUTABLE else ""),
        "experiments",
        "takuma-construction-gaps",
        NOT_IDENTIFIED if status == INCONSISTENT else "",
    )


def design_forces_entry(params=None) -> Entry:
    """Do Tables 2–3's printed routings give their desired Fy under the paper's own
    statics?  Reproduced when every desired Fy lies within the range the 1 cm rounding of
    the printed positions allows (a weak test: that range is several newtons wide).  The
    causes tested for a row outside: Table 1's tension, and the other two readings of the
    printed positions."""
    params = parameters_or_default(params)
    spread = rounding_table(params)
    paper = spread[spread.statics == "paper"]
    outside = paper[~paper.desired_in_range]
    table1_t = float(np.mean(c3_tension_interval(params)))
    rescued = []
    for r in outside.itertuples():
        row = printed_routings().set_index(["table", "row"]).loc[(r.table, r.row)]
        low, high = rounding_spread(replace(params, tension=table1_t), row.knee, row.hip, "paper")
        other = [printed_force(params, row.knee, row.hip, "paper", reading=x).fy for x in READINGS if x != TABLE_READING]
        if low[1] <= r.desired_fy_n <= high[1] or any(abs(f - r.desired_fy_n) < abs(r.fy_n - r.desired_fy_n) for f in other):
            rescued.append(f"{r.table} row {r.row}")
    width = paper.fy_high_n - paper.fy_low_n
    where = "; ".join(
        f"not {r.table} row {r.row}: {r.fy_n:.1f} N, range {r.fy_low_n:.1f} to {r.fy_high_n:.1f} N, desired "
        f"{r.desired_fy_n:g} N" for r in outside.itertuples()
    )  # fmt: skip
    return Entry(
        PAPER,
        "Tables 2–3, desired forces of the printed routings (Takuma Eq. (2))",
        REPRODUCED if outside.empty else INCONSISTENT,
        f"read as §2.4 states, the printed routings give under Takuma Eq. (2) an Fy within "
        f"{rms(paper.fy_n, paper.desired_fy_n):.2f} N RMS of the desired one, and the desired Fy lies within the range "
        f"of the 1 cm rounding in {count_of(len(paper) - len(outside), len(paper), 'rows')} (a weak test: that range is "
        f"{width.min():.1f}–{width.max():.1f} N wide)"
        + (f"; {where}; neither Table 1's T = {table1_t:.2f} N nor another reading of the positions brings "
           f"{'it' if len(outside) == 1 else 'them'} in" if not outside.empty and not rescued else "")
        + (f"; {where}" if rescued else ""),
        "experiments",
        "takuma-rounding",
        "" if outside.empty else (UNSTATED_PARAMETER if len(rescued) == len(outside) else NOT_IDENTIFIED),
    )


def direction_table(params=None):
    """Per printed routing of Tables 2–3: the range of Fx (toe's push along +Xk, N) over the
    ±5 mm box of the printed positions under the paper's statics, and whether the desired
    Fx lies in it read as the toe's push (``plus``) or as the ground's reaction (``minus``)."""
    params = parameters_or_default(params)
    rows = []
    for _, row in printed_routings().iterrows():
        low, high = rounding_spread(params, row.knee, row.hip, "paper")
        fx = printed_force(params, row.knee, row.hip, "paper").fx
        desired = row.desired_fx_n
        rows.append({"table": row.table, "row": row.row, "desired_fx_n": desired, "fx_n": fx, "fx_low_n": low[0],
                     "fx_high_n": high[0], "plus": bool(low[0] <= desired <= high[0]),
                     "minus": bool(low[0] <= -desired <= high[0])})  # fmt: skip
    return pd.DataFrame(rows)


def direction_entry(params=None) -> Entry:
    """§4's claim that the printed routings give the desired direction of force (Fx, ξ),
    and §3.3's that Table 2's gave no Fx, under the paper's statics and the 1 cm rounding
    (:func:`direction_table`).  Reproduced when every desired Fx lies in its range under the
    book's convention (the toe's push along +Xk); when only the other sign puts them all in,
    the sign is what is missing; otherwise the paper's own inconsistency."""
    frame = direction_table(params)
    three = frame[frame.table == "Table 3"]
    two = frame[frame.table == "Table 2"]
    plus, minus = int(three.plus.sum()), int(three.minus.sum())
    opposite = int(np.sum(np.sign(three.fx_n) != np.sign(three.desired_fx_n)))
    width = frame.fx_high_n - frame.fx_low_n
    if plus == len(three):
        status, cause = REPRODUCED, ""
    elif minus == len(three):
        status, cause = NOT_RECOMPUTABLE, ""
    else:
        status, cause = INCONSISTENT, NOT_IDENTIFIED
    return Entry(
        PAPER,
        "Tables 2–3, direction of the force (Fx, ξ)",
        status,
        f"under Takuma Eq. (2), Table 3's desired Fx lies within the range of the 1 cm rounding in "
        f"{count_of(plus, len(three), 'rows')} "
        f"read as the toe's push along +Xk (at the printed positions {count_of(opposite, len(three))} have the "
        f"opposite sign) and in {count_of(minus, len(three))} read as the ground's reaction; Table 2's Fx = 0 lies in it in "
        f"{count_of(int(two.plus.sum()), len(two))}; the range is {width.min():.1f}–{width.max():.1f} N wide, more than "
        f"any desired Fx ({frame.desired_fx_n.abs().max():g} N)"
        + ("; missing: which sign Table 3's Fx has, and positions finer than 1 cm" if status == NOT_RECOMPUTABLE else ""),
        "experiments",
        "takuma-rounding",
        cause,
    )


def relative_errors_entry(params=None) -> Entry:
    """Tables 2–3's printed relative errors against the magnitude of (measured − desired) over that of desired, for the
    printed forces, each to the printed 0.1 % (``params`` enters no step of it)."""
    parameters_or_default(params)
    pairs = []
    for name, columns in (("takuma2020_table2.csv", ("fy",)), ("takuma2020_table3.csv", ("fx", "fy"))):
        frame = load(name)
        for c in columns:
            recomputed = 100 * np.abs(frame[f"measured_{c}_n"] - frame[f"desired_{c}_n"]) / np.abs(frame[f"desired_{c}_n"])
            pairs += list(zip(recomputed, frame[f"{c}_rel_error_pct"]))
    agree = sum(abs(a - b) <= 0.05 + 1e-9 for a, b in pairs)
    return Entry(
        PAPER,
        "Tables 2–3, relative-error columns",
        REPRODUCED if agree == len(pairs) else INCONSISTENT,
        f"{count_of(agree, len(pairs), 'printed relative errors')} follow from the printed desired and measured forces to 0.1 %",
        "experiments",
        "takuma-forces",
        "" if agree == len(pairs) else NOT_IDENTIFIED,
    )


def measured_forces_entry(params=None) -> Entry:
    """The measured forces of Tables 2–3 against a real wire: the first-principles statics
    and the welded virtual force plate (PyBullet).  Contradicted when both lie farther
    from the measurements, RMS, than the measurements lie from Takuma Eq. (2) (the bound of
    the chapter on the two contradictions); the cause is not identified: the measurement
    set-ups the paper's description allows are simulated there, and none reads near."""
    params = parameters_or_default(params)
    forces = force_table(params)
    plate = force_plate_table(params)
    near = rms(forces.paper_fy_n, forces.measured_fy_n)
    wire, welded = rms(forces.wire_fy_n, forces.measured_fy_n), rms(plate.plate_welded_fy_n, plate.measured_fy_n)
    contradicted = min(wire, welded) > near
    return Entry(
        PAPER,
        "Tables 2–3, measured forces",
        CONTRADICTED if contradicted else REPRODUCED,
        f"the measured Fy lie {near:.2f} N RMS from Takuma Eq. (2) but {wire:.2f} N from the wire's statics (on average "
        f"{np.mean(forces.wire_fy_n / forces.measured_fy_n):.2f} of the measured force) and {welded:.2f} N from the "
        f"welded virtual force plate, which reads the wire's statics to {rms(plate.plate_welded_fy_n, plate.wire_fy_n):.2f} "
        "N; hypotheses tested, none holds: every measurement set-up the paper's description allows (chapter on the two "
        "experimental contradictions)",
        "contradictions",
        "contradictions-setups",
        NOT_IDENTIFIED if contradicted else "",
        simulation_assumptions(),
    )


def xi_entry(params=None) -> Entry:
    """Table 3's ξ column against its printed formula; the cause tested is which formula
    gives the column (rows within 0.005 rad): a typo when another formula gives every row."""
    parameters_or_default(params)
    xi = xi_hypotheses().set_index("formula")
    xi_matched = int(xi.loc["atan2(-Fy, Fx)", "rows_matched"])
    as_printed = int(xi.loc["atan(Fx/Fy) (as printed)", "rows_matched"])
    rows = len(load("takuma2020_table3.csv"))
    inconsistent = as_printed < xi_matched
    return Entry(
        PAPER,
        "Table 3, ξ column",
        INCONSISTENT if inconsistent else REPRODUCED,
        f"the printed formula ξ = tan⁻¹(Fx/Fy) gives {count_of(as_printed, rows, 'rows')}; ξ = atan2(−Fy, Fx) gives "
        f"{count_of(xi_matched, rows)}: "
        "the printed ratio is inverted and its sign dropped, which also contradicts §2.3's Fy = F sin ξ with F ≥ 0 "
        "(every Fy is negative)",
        "experiments",
        "takuma-xi",
        (TYPO if xi_matched >= rows else NOT_IDENTIFIED) if inconsistent else "",
    )


def jump_entry(params=None) -> Entry:
    """Fig. 7: the paper reports that the designed routing jumped vertically, its knee
    lifted up to the vertical direction, and that the other did not jump.  In PyBullet the
    designed routing counts as vertical when its push is within
    :data:`repro.takuma.studies.VERTICAL_TOLERANCE_DEG` of vertical; otherwise the claim is
    contradicted, and the cause is a modelling error (the routing was designed with Takuma
    Eq. (2)) when the routing designed with the wire's statics does push within it."""
    jumps = jump_table(parameters_or_default(params))
    designed, failed, wire = jumps.iloc[0], jumps.iloc[1], jumps.loc["wire statics design"]
    vertical = abs(designed.push_angle_deg) <= VERTICAL_TOLERANCE_DEG
    wire_vertical = abs(wire.push_angle_deg) <= VERTICAL_TOLERANCE_DEG
    return Entry(
        PAPER,
        "Fig. 7, the designed routing jumps vertically",
        REPRODUCED if vertical else CONTRADICTED,
        f"in simulation with a real wire the designed routing pushes {designed.push_angle_deg:.0f}° from vertical "
        f"(tolerance {VERTICAL_TOLERANCE_DEG:g}°) and its knee travels {designed.knee_path_mm:.0f} mm at "
        f"{designed.knee_path_angle_deg:.0f}° from vertical, against the {designed.paper_knee_path_mm:g} mm 'lifted up "
        f"to the vertical direction' read off Fig. 7; the routing designed with the wire's statics pushes "
        f"{wire.push_angle_deg:.1f}°; the non-designed routing's knee travels {failed.knee_path_mm:.0f} mm against "
        f"{failed.paper_knee_path_mm:g} mm and its centre of mass rises {failed.apex_rise_m * 1e3:.1f} mm; the chapter on "
        "the two contradictions varies the unstated masses, friction and boards' release, and no robot in its ranges "
        "matches Fig. 7 at lift-off",
        "simulation",
        "jump-experiment",
        "" if vertical else (MODELLING_ERROR if wire_vertical else NOT_IDENTIFIED),
        simulation_assumptions(),
    )


def wire_design_jump_entry(params=None) -> Entry:
    """Beyond the paper: the routing designed with the wire's own statics, jumped in PyBullet."""
    jumps = jump_table(parameters_or_default(params))
    wire = jumps.loc["wire statics design"]
    return Entry(
        PAPER,
        "A routing designed with the wire's statics (beyond the paper)",
        BEYOND,
        f"designed for the paper's jump force with −T ∂L/∂θ instead of Takuma Eq. (2), it pushes {wire.push_angle_deg:.1f}° "
        f"from vertical in PyBullet (tolerance {VERTICAL_TOLERANCE_DEG:g}°); a check inside the book's model (the design "
        "and the simulated wire share its statics), at one set of the unstated parameters",
        "simulation",
        "jump-experiment",
        assumes=simulation_assumptions(),
    )


def force_traces_entry(params=None) -> Entry:
    """Fig. 8: the force traces are missing from the extraction; regenerated on the
    welded virtual force plate for the two routings the figure shows (desired Fx 0.25 and
    0.8 N).  Which sign Table 3's Fx has is not stated, so the steady Fx is given as the
    toe's push along +Xk; the plate's Fy beside the desired one."""
    params = parameters_or_default(params)
    routings = printed_routings()
    chosen = routings[(routings.table == "Table 3") & routings.desired_fx_n.isin([0.25, 0.8])]
    parts, settled, first = [], 0.0, None
    for _, row in chosen.iterrows():
        points = routing_points(params, row.knee, row.hip)
        times, push = force_trace(params, points, mount="welded")
        fx, fy = push[-1, :2]
        settled, first = max(settled, float(np.abs(push[1:, 0] - fx).max())), float(times[1])
        parts.append(f"desired {row.desired_fx_n:g} N (measured {row.measured_fx_n:g} N): Fx {fx:+.2f} N, with Fy "
                     f"{fy:.1f} N against the desired {row.desired_fy_n:g} N")  # fmt: skip
    return Entry(
        PAPER,
        "Fig. 8, horizontal force over time",
        REGENERATED,
        f"the traces are missing from the extraction; simulated on the welded plate, the toe's push along +Xk stays "
        f"within {settled:.3f} N of its final value from the first sample after the air is supplied (t = {first:g} s), "
        "so there is no transient to converge (which sign Table 3's Fx has is not stated): "
        + "; ".join(parts)
        + "; a foot resting on the plate runs the rod to its stop within about 20 ms, and what it reads after that is "
        "set by the contact solver (it changes by more than three times with the time step and solver iterations), "
        "not by the wire",
        "simulation",
        "takuma-fig8",
        assumes=simulation_assumptions(),
    )


#: Every entry of Takuma 2020, in the order of the status table.
def limitations_entry(params=None) -> Entry:
    """Beyond the paper: Takuma §5's two named limitations, the pulley radius and the
    wire–pulley friction, tested as the cause of the gap between the wire's statics and
    the measured forces of Tables 2–3 (:func:`repro.takuma.studies.limitations_fit`, the
    friction acting as it does while the actuator pulls)."""
    params = parameters_or_default(params)
    pull = limitations_fit(params, "wire", "pull")
    thin = float(best_thin_pin(pull).rms_n)
    return Entry(
        PAPER,
        "§5, pulley radius and wire–pulley friction as the cause of the force error (beyond the paper)",
        BEYOND,
        f"over pulleys of radius 0–{LIMIT_RADIUS[1] * 1e3:g} mm with capstan friction μ = {LIMIT_FRICTION[0]:g}–"
        f"{LIMIT_FRICTION[1]:g}, the wire's statics comes nearest the measured forces at r = {pull['radius_m'] * 1e3:.1f} mm "
        f"and μ = {pull['friction']:.2f}, {pull['rms_n']:.2f} N RMS (on pins {pull['rms_n_pins']:.2f} N); with pins of "
        f"at most {THIN_PIN_RADIUS * 1e3:g} mm radius (thin pins, as §2.2 describes them) it stays at {thin:.2f} N",
        "experiments",
        "experiments-limitations",
    )


ENTRIES = (
    eq5_entry,
    eq2_entry,
    table1_entry,
    construction_entry,
    table2_pulleys_entry,
    table3_pulleys_entry,
    design_forces_entry,
    direction_entry,
    relative_errors_entry,
    measured_forces_entry,
    xi_entry,
    jump_entry,
    wire_design_jump_entry,
    force_traces_entry,
    limitations_entry,
)


def takuma_entries(params=None) -> list[Entry]:
    """Status of Takuma 2020's items (Takuma Eqs. (1)–(5), Tables 1–3, Figs. 3, 6, 7, 8)."""
    params = parameters_or_default(params)
    return [entry(params) for entry in ENTRIES]
