"""The reproduction status of Takuma 2020's equations, tables and figures, each
computed from the comparison it reports on.
"""

from __future__ import annotations

import numpy as np

from repro.common.status import BEYOND, INCONSISTENT, NOT_REPRODUCIBLE, REGENERATED, REPRODUCED, Entry
from repro.takuma.data import load, parameters_or_default
from repro.takuma.leg.design import construct
from repro.takuma.leg.model import joint_positions
from repro.takuma.leg.statics import eq2_torques_as_printed, forward_force, paper_torques, toe_wrench, wire_torques
from repro.takuma.paper.routings import construction_gap_search, rounding_table
from repro.takuma.paper.symbolic import eq4_at_vertical_minus_eq5
from repro.takuma.paper.tables import (
    POSITION_ROUNDING,
    c3_tension_interval,
    force_table,
    printed_routings,
    routing_points,
    table1,
    table1_hypotheses,
    xi_hypotheses,
)
from repro.takuma.sim.bullet import force_trace
from repro.takuma.studies import VERTICAL_TOLERANCE_DEG, force_plate_table, jump_table

PAPER = "Takuma 2020"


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
    )


def eq2_entry(params=None) -> Entry:
    """Takuma Eq. (2) against Takuma Eq. (1) (:func:`eq2_comparison`): the paper is
    inconsistent with itself when the torques of Takuma Eq. (2) differ from the virtual work
    of the wire in the relative joint angles of Takuma Eq. (1) by more than 1e-9 N·m on a
    printed routing; the cause tested is that Takuma Eq. (2) is written for absolute link angles."""
    eq2 = eq2_comparison(params)
    explained = eq2["absolute_angle_residual_nm"] < 1e-9
    return Entry(
        PAPER,
        "Takuma Eq. (2), joint torques of the wire",
        INCONSISTENT if eq2["max_difference_nm"] > 1e-9 else REPRODUCED,
        f"Takuma Eq. (2) and −T ∂L/∂θ in the joint angles of Takuma Eq. (1) differ by up to {eq2['max_difference_nm']:.3f} N·m "
        "on the paper's "
        + (
            "routings; summed from each joint outwards Takuma Eq. (2) equals them to "
            f"{eq2['absolute_angle_residual_nm']:.1e} N·m, "
            "so Takuma Eq. (2) holds for absolute link angles"
            if explained
            else "routings, and the absolute-angle reading does not explain it"
        )
        + f"; as printed its sign makes the jump routing pull the toe up (Fy = {eq2['printed_sign_fy_n']:+.2f} N)",
        "monopod_model",
        "takuma-eq2-vs-wire",
    )


def table1_entry(params=None) -> Entry:
    """Table 1 against its own Takuma Eq. (5) with the stated parameters: reproduced when every
    cell rounds to the printed 0.1 mm; otherwise the hypotheses that reproduce every cell
    (:func:`repro.takuma.paper.tables.table1_hypotheses`)."""
    params = parameters_or_default(params)
    frame = table1(params)
    printed = frame[["c1_paper_mm", "c2_paper_mm", "c3_paper_mm"]].to_numpy()
    computed = frame[["c1_mm", "c2_mm", "c3_mm"]].to_numpy()
    matched = int(np.sum(np.abs(computed - printed) <= 0.05 + 1e-9))
    holding = [h for h in table1_hypotheses(params) if h.cells_matched == printed.size and h.within_printed_rounding]
    low, high = c3_tension_interval(params)
    if matched == printed.size:
        status, finding = REPRODUCED, "all cells match to 0.1 mm"
    else:
        names = ", ".join(h.changes for h in holding) or "none of the hypotheses tried"
        status = INCONSISTENT
        finding = (
            f"{matched} of {printed.size} cells follow from Takuma Eq. (5) with the stated T = {params.tension:g} N; "
            f"all {printed.size} with: {names}; the C3 column alone needs {low:.3f} N ≤ T ≤ {high:.3f} N"
        )
    return Entry(PAPER, "Table 1, radii of C1–C3", status, finding, "geometric_design", "takuma-table1")


def construction_entry(params=None) -> Entry:
    """Figs. 3 and 6 regenerated; the check is that the construction's forward force is
    within 1e-9 N of the request.  The drawings themselves are missing from the text."""
    worst = construction_residual(params)
    return Entry(
        PAPER,
        "Fig. 3 and Fig. 6 a–c, circles and tangents",
        REGENERATED if worst < 1e-9 else INCONSISTENT,
        f"drawn from the construction, whose forward force differs from the requested one by at most {worst:.1e} N; "
        "the paper's drawings are missing from the extraction",
        "geometric_design",
        "takuma-fig6",
    )


def pulley_positions_entry(params=None) -> Entry:
    """Tables 2–3's pulleys against the construction for their desired forces, with P1 and
    Table 3's Fy searched over their rounding (:func:`repro.takuma.paper.routings.construction_gap_search`):
    a pulley is off when no construction within that rounding puts it inside the ±5 mm box
    its printed position stands for."""
    search = construction_gap_search(parameters_or_default(params))
    half = POSITION_ROUNDING * 1e3
    hips_on = int(np.sum(search.smallest_hip_gap_mm <= half + 1e-9))
    off = search[~search.within_rounding]
    return Entry(
        PAPER,
        "Tables 2–3, pulley positions",
        INCONSISTENT if len(off) else REPRODUCED,
        f"with Table 3's Fx read towards the heel, t1 passes through the rounding box of {hips_on} of {len(search)} printed "
        f"hip pulleys; searched over those boxes and Table 3's 0.1 N rounding of Fy, {len(off)} of {len(search)} printed "
        f"knee pulleys stay outside their box ({off.smallest_knee_gap_mm.min():.1f}–{off.smallest_knee_gap_mm.max():.1f} mm "
        "from the nearest construction, box norm); the paper does not say how they were obtained",
        "experiments",
        "takuma-construction-gaps",
    )


def design_forces_entry(params=None) -> Entry:
    """Do Tables 2–3's printed routings give their desired force under the paper's own
    statics?  Reproduced when every desired Fy lies within the range the 1 cm rounding of
    the printed positions allows."""
    params = parameters_or_default(params)
    spread = rounding_table(params)
    paper = spread[spread.statics == "paper"]
    inside = int(paper.desired_in_range.sum())
    return Entry(
        PAPER,
        "Tables 2–3, desired forces of the printed routings (Takuma Eq. (2))",
        REPRODUCED if inside == len(paper) else INCONSISTENT,
        f"under Takuma Eq. (2) the printed routings give Fy within {rms(paper.fy_n, paper.desired_fy_n):.2f} N RMS of the "
        f"desired force; the desired Fy lies within the range of the 1 cm rounding in {inside} of {len(paper)} rows",
        "experiments",
        "takuma-rounding",
    )


def measured_forces_entry(params=None) -> Entry:
    """The measured forces of Tables 2–3 against a real wire: the first-principles statics
    and the welded virtual force plate (PyBullet)."""
    params = parameters_or_default(params)
    forces = force_table(params)
    plate = force_plate_table(params)
    return Entry(
        PAPER,
        "Tables 2–3, measured forces",
        NOT_REPRODUCIBLE,
        f"the measured Fy lie {rms(forces.paper_fy_n, forces.measured_fy_n):.2f} N RMS from Takuma Eq. (2) but "
        f"{rms(forces.wire_fy_n, forces.measured_fy_n):.2f} N from the wire's statics and "
        f"{rms(plate.plate_welded_fy_n, plate.measured_fy_n):.2f} N from the welded virtual force plate, which reads the "
        f"wire's statics to {rms(plate.plate_welded_fy_n, plate.wire_fy_n):.2f} N; the set-ups the paper's description "
        "allows are simulated in the chapter on the two experimental contradictions",
        "experiments",
        "takuma-forces",
    )


def xi_entry(params=None) -> Entry:
    """Table 3's ξ column against its printed formula; the cause tested is which formula
    gives the column (rows within 0.005 rad)."""
    xi = xi_hypotheses().set_index("formula")
    xi_matched = int(xi.loc["atan2(-Fy, Fx)", "rows_matched"])
    as_printed = int(xi.loc["atan(Fx/Fy) (as printed)", "rows_matched"])
    return Entry(
        PAPER,
        "Table 3, ξ column",
        INCONSISTENT if as_printed < xi_matched else REPRODUCED,
        f"the printed formula ξ = tan⁻¹(Fx/Fy) gives {as_printed} of the rows; ξ = atan2(−Fy, Fx) gives {xi_matched}",
        "experiments",
        "takuma-xi",
    )


def jump_entry(params=None) -> Entry:
    """Fig. 7: the paper reports that the designed routing jumped vertically and the other
    did not.  In PyBullet the designed routing counts as vertical when its push is within
    :data:`repro.takuma.studies.VERTICAL_TOLERANCE_DEG` of vertical."""
    jumps = jump_table(parameters_or_default(params))
    designed, failed = jumps.iloc[0], jumps.iloc[1]
    vertical = abs(designed.push_angle_deg) <= VERTICAL_TOLERANCE_DEG
    return Entry(
        PAPER,
        "Fig. 7, the designed routing jumps vertically",
        REPRODUCED if vertical else NOT_REPRODUCIBLE,
        f"in simulation with a real wire the designed routing pushes {designed.push_angle_deg:.0f}° from vertical "
        f"(tolerance {VERTICAL_TOLERANCE_DEG:g}°) and the non-designed one {failed.push_angle_deg:.0f}°; the knee travels "
        f"{designed.knee_path_mm:.0f} and {failed.knee_path_mm:.0f} mm against the {designed.paper_knee_path_mm:g} and "
        f"{failed.paper_knee_path_mm:g} mm read off Fig. 7; the robot's masses, friction and the boards' release are not stated",
        "simulation",
        "jump-experiment",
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
        f"from vertical in PyBullet (tolerance {VERTICAL_TOLERANCE_DEG:g}°)",
        "simulation",
        "jump-experiment",
    )


def force_traces_entry(params=None) -> Entry:
    """Fig. 8: the force traces are missing from the extraction; regenerated on the
    virtual force plate for the two routings the figure shows (desired Fx 0.25 and
    0.8 N), read as Table 3 is (the ground's reaction on the toe along +Xk, minus the
    toe's push; chapter *Experiments*)."""
    params = parameters_or_default(params)
    routings = printed_routings()
    chosen = routings[(routings.table == "Table 3") & routings.desired_fx_n.isin([0.25, 0.8])]
    parts = []
    for _, row in chosen.iterrows():
        points = routing_points(params, row.knee, row.hip)
        welded = -float(force_trace(params, points, mount="welded")[1][-1, 0])
        parts.append(f"desired {row.desired_fx_n:g} N (measured {row.measured_fx_n:g} N): welded plate {welded:+.2f} N")
    return Entry(
        PAPER,
        "Fig. 8, horizontal force over time",
        REGENERATED,
        "the traces are missing from the extraction; simulated, the reaction's horizontal component settles at: "
        + "; ".join(parts)
        + "; a foot resting on the plate runs the rod to its stop within about 20 ms, and what it reads after that is "
        "set by the contact solver (it changes by more than three times with the time step and solver iterations), "
        "not by the wire",
        "simulation",
        "takuma-fig8",
    )


#: Every entry of Takuma 2020, in the order of the status table.
ENTRIES = (
    eq5_entry,
    eq2_entry,
    table1_entry,
    construction_entry,
    pulley_positions_entry,
    design_forces_entry,
    measured_forces_entry,
    xi_entry,
    jump_entry,
    wire_design_jump_entry,
    force_traces_entry,
)


def takuma_entries(params=None) -> list[Entry]:
    """Status of Takuma 2020's items (Takuma Eqs. (1)–(5), Tables 1–3, Figs. 3, 6, 7, 8)."""
    params = parameters_or_default(params)
    return [entry(params) for entry in ENTRIES]
