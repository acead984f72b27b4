"""The reproduction status of Ozawa et al. 2014's tables, examples and §VI, each
computed from the comparison it reports on.
"""

from __future__ import annotations

import pandas as pd

from repro.common.status import AS_EXTRACTED, BEYOND, INCONSISTENT, NOT_REPRODUCIBLE, REPRODUCED, Entry
from repro.ozawa.data import ozawa_printed_tables
from repro.ozawa.fingers.experiments import (
    free_bend_table,
    grasp_table,
    index_fingertip,
    index_fingertip_contact,
    index_free_motion,
    robustness_table,
)
from repro.ozawa.fingers.studies import printed_comparison
from repro.ozawa.paper.statements import statement_checks, statements_with_reconstructions
from repro.ozawa.paper.tables import audit, label_class
from repro.ozawa.tdm.atlas import brute_force, count
from repro.ozawa.tdm.mechanism import classify_ranks

PAPER = "Ozawa et al. 2014"


def atlas_entry() -> Entry:
    """The atlas: checked against a brute force on the smallest sizes and against the total count."""
    agrees = all(count(joints, tendons) == brute_force(joints, tendons) for joints, tendons in ((1, 2), (2, 3)))
    return Entry(
        PAPER,
        "Atlas of {−1, 0, 1} mechanisms by class (beyond the paper)",
        BEYOND if agrees else INCONSISTENT,
        "exact counts for N ≤ 3, L ≤ 2N over all active/passive splits; "
        + (
            "equal to a brute force over labelled matrices for (N, L) = (1, 2), (2, 3)"
            if agrees
            else "DISAGREES with the brute force"
        ),
        "tdm_atlas",
        "ozawa-atlas",
    )


def _equations(numbers) -> str:
    """Equation numbers named with the paper: 'Ozawa Eq. (52)', 'Ozawa Eqs. (52), (55)'."""
    numbers = list(numbers)
    return ("Ozawa Eq. " if len(numbers) == 1 else "Ozawa Eqs. ") + ", ".join(f"({n})" for n in numbers)


def finger_entry() -> Entry:
    """§VI's Jacobians designed by the procedure against the printed ones; Ozawa Eq. (46), which
    the text contradicts, has its own row among the statements."""
    rows = [r for r in printed_comparison() if r["equation"] != "46"]
    equal = [r["equation"] for r in rows if r["equal"]]
    differing = [r["equation"] for r in rows if not r["equal"]]
    return Entry(
        PAPER,
        "§VI, the designed Jacobians of the grippers and the index finger",
        REPRODUCED if not differing else INCONSISTENT,
        "; ".join(
            part
            for part in (
                f"{_equations(equal)} equal the design procedure's P̄W̄T̄" if equal else "",
                f"{_equations(differing)} differ from it" if differing else "",
            )
            if part
        ),
        "fingers",
        "",
    )


def finger_behaviour_entry() -> Entry:
    """The behaviours §VI states, looked for in PyBullet: design (a) keeps q1 = q2 = q3
    only with equal springs (§VI-A), the grippers close on an object phalanx by phalanx,
    and the index finger's PIP and DIP move together in free motion but conversely when
    the fingertip meets an object (§VI-B).  Each is a qualitative claim; the numbers are
    in :func:`finger_simulation_entry`."""
    robust = robustness_table()
    grasp, _ = grasp_table()
    motion = index_free_motion()
    blocked, _ = index_fingertip_contact()
    torsion = next(r for r in robust if r["case"].startswith("torsion"))
    broken = torsion["constraint_error_sim_deg"] > 1.0
    adaptive = all(None not in r["first_contact_s"] for r in grasp)
    together = abs(motion["pip_minus_dip_deg"]) < 0.1
    pip, dip = (blocked[-1][k] - blocked[0][k] for k in ("pip_deg", "dip_deg"))
    conversely = pip * dip < 0
    holds = broken and adaptive and together and conversely
    return Entry(
        PAPER,
        "§VI, the behaviours the text states for the grippers and the index finger",
        REPRODUCED if holds else INCONSISTENT,
        f"in PyBullet: unequal torsion springs break (a)'s q1 = q2 = q3 by {torsion['constraint_error_sim_deg']:.1f}°; "
        f"{'all three' if adaptive else 'not all'} grippers close on a cylinder phalanx by phalanx; the index finger's "
        f"PIP and DIP differ by {abs(motion['pip_minus_dip_deg']):.3f}° in free motion, and with the fingertip blocked by an "
        f"object the PIP turns {pip:+.1f}° while the DIP turns {dip:+.1f}°",
        "fingers",
        "ozawa-gripper-sim",
    )


def finger_simulation_entry() -> Entry:
    """Beyond the paper: how closely the simulated fingers rest where the quasi-static
    model says (its postures and tensions have no printed counterpart)."""
    free = free_bend_table()
    robust = robustness_table()
    grasp, _ = grasp_table()
    motion = index_free_motion()
    tip, _ = index_fingertip()
    blocked, _ = index_fingertip_contact()
    worst = max(
        max(r["quasi_static_error_deg"] for r in blocked),
        max(r["posture_error_deg"] for r in free),
        max(r["difference_deg"] for r in robust),
        max(r["quasi_static_error_deg"] for r in grasp),
        motion["error_deg"],
        max(r["difference_deg"] for r in tip),
    )
    return Entry(
        PAPER,
        "The fingers in PyBullet against their statics (beyond the paper)",
        BEYOND,
        f"every simulated rest posture (free bends, unequal springs, the grasp, the index finger free, under a fingertip "
        f"force and blocked) lies within {worst:.2f}° of the quasi-static equilibrium",
        "fingers",
        "ozawa-gripper-sim",
    )


def audit_entry(table: pd.DataFrame | None = None) -> Entry:
    """Tables I–III: how many printed rows agree with their own listed N, f_b, ranks and
    class (``table`` is :func:`repro.ozawa.paper.tables.audit`, computed when not given).  The
    matrices are where the extraction flattens and loses signs, so a row that does not
    is 'inconsistent as extracted', and its reconstruction is shown."""
    table = audit() if table is None else table
    damaged = table[~table.printed_consistent]
    high = int((damaged.confidence == "high").sum())
    return Entry(
        PAPER,
        "Tables I–III, the example mechanisms",
        AS_EXTRACTED if len(damaged) else REPRODUCED,
        f"{int(table.printed_consistent.sum())} of {len(table)} rows as extracted agree with their own listed N, f_b, ranks "
        f"and class; each of the other {len(damaged)} agrees after {int(damaged.edits.min())}–{int(damaged.edits.max())} "
        f"edits of its matrix or f_b ({high} of them with a single reconstruction that also meets the text)",
        "tdm_classification",
        "ozawa-audit",
    )


def classification_entry(table: pd.DataFrame | None = None) -> Entry:
    """Table IV's decision rule applied to each row's printed properties (a bias force
    listed or not, rank J_j, rank J_a, N) against the class its label names; no matrix is
    used, so the check does not depend on the audit.  Rows where they disagree are
    counted as extraction damage when the audit finds the row damaged."""
    table = audit() if table is None else table
    damaged = set(table[~table.printed_consistent].mechanism)
    printed = ozawa_printed_tables()
    wrong = [
        row.mechanism
        for row in printed.itertuples(index=False)
        if classify_ranks(row.bias_force is not None, row.rank_j, row.rank_a, row.joints) != label_class(row.mechanism)
    ]
    status = REPRODUCED if not wrong else (AS_EXTRACTED if set(wrong) <= damaged else INCONSISTENT)
    return Entry(
        PAPER,
        "Table IV and Fig. 5, the six classes",
        status,
        f"Table IV's rule on each row's printed f_b, ranks and N gives the class of its label for "
        f"{len(printed) - len(wrong)} of {len(printed)} rows"
        + (f"; not for {', '.join(wrong)}" if wrong else "")
        + "; the classifier's invariance under Theorem 3.1 is property-tested",
        "tdm_classification",
        "ozawa-tables",
    )


def table5_entry() -> Entry:
    """Table V: a survey of robotic index fingers, with nothing to recompute."""
    return Entry(
        PAPER,
        "Table V, robotic index fingers",
        NOT_REPRODUCIBLE,
        "a survey of other robots' designs: digitised and shown; nothing in it follows from the paper's equations",
        "tdm_classification",
        "",
    )


#: Which part of the paper each group of statements belongs to (by their 'where').
STATEMENT_GROUPS = {
    "Examples 4.1, 5.1 and 5.2": ("Ex. 4.1", "Ex. 5.1", "Ex. 5.2", "Ozawa Eq. (37)"),
    "§III-B and §VI": ("§III-B", "§VI-A", "§VI-B", "Ozawa Eq. (46)", "Ozawa Eq. (57)", "Ozawa Eq. (61)"),
}


def statement_entries(checks: pd.DataFrame | None = None) -> list[Entry]:
    """The text's computable statements (:func:`repro.ozawa.paper.statements.statement_checks`): one
    row for the statements of each group that hold, one row for each that fails.  A
    failing statement that compares with a damaged printed row and holds with its
    reconstruction (:func:`repro.ozawa.paper.statements.statements_with_reconstructions`) is
    'inconsistent as extracted'; another failing one is the paper's own inconsistency."""
    checks = statement_checks() if checks is None else checks
    rechecked = statements_with_reconstructions()
    entries = []
    for group, places in STATEMENT_GROUPS.items():
        part = checks[checks["where"].isin(places)]
        held = part[part.holds]
        entries.append(
            Entry(
                PAPER,
                f"{group}: the statements that hold",
                REPRODUCED,
                f"{len(held)} statements: " + "; ".join(f"{r.where} {r.statement}" for r in held.itertuples()),
                "tdm_design" if group.startswith("Examples") else "fingers",
                "",
            )
        )
        for r in part[~part.holds].itertuples():
            extraction = rechecked.get(r.statement, False)
            entries.append(
                Entry(
                    PAPER,
                    f"{r.where}: {r.statement}",
                    AS_EXTRACTED if extraction else INCONSISTENT,
                    ("holds with the reconstruction of the damaged printed row" if extraction else "fails")
                    + (f"; {r.detail}" if r.detail else ""),
                    "tdm_design" if group.startswith("Examples") else "fingers",
                    "",
                )
            )
    covered = {w for places in STATEMENT_GROUPS.values() for w in places}
    missing = set(checks["where"]) - covered
    if missing:
        raise ValueError(f"statements from {sorted(missing)} belong to no group of STATEMENT_GROUPS")
    return entries


def ozawa_entries() -> list[Entry]:
    """Status of Ozawa et al. 2014's items (Tables I–V, Examples, §VI); the audit is
    computed once for the entries that share it."""
    table = audit()
    return [
        audit_entry(table),
        classification_entry(table),
        table5_entry(),
        *statement_entries(),
        finger_entry(),
        finger_behaviour_entry(),
        finger_simulation_entry(),
        atlas_entry(),
    ]
