"""The reproduction status of Ozawa et al. 2014's tables, examples and §VI, each
computed from the comparison it reports on.
"""

from __future__ import annotations

import pandas as pd

from repro.common.display import count_of
from repro.common.status import (
    AS_EXTRACTED,
    BEYOND,
    EXTRACTION_DAMAGE,
    INCONSISTENT,
    NOT_IDENTIFIED,
    NOT_RECOMPUTABLE,
    NOTHING_TO_REPRODUCE,
    REPRODUCED,
    Entry,
)
from repro.ozawa.data import ozawa_printed_tables
from repro.ozawa.fingers.experiments import (
    free_bend_table,
    grasp_table,
    index_fingertip,
    index_fingertip_contact,
    index_free_motion,
    robustness_table,
)
from repro.ozawa.fingers.model import INDEX_MIN_TENSION
from repro.ozawa.fingers.studies import printed_comparison
from repro.ozawa.paper.evidence import (
    FAILS_WITHOUT_IT,
    HOLDS_AS_PRINTED,
    HOLDS_WITHOUT_IT,
    failed_statement_causes,
    leave_one_out_table,
    printed_matrix_classes,
)
from repro.ozawa.paper.statements import statement_checks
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
        "" if agrees else NOT_IDENTIFIED,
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
        "ozawa-finger-designs",
        "" if not differing else NOT_IDENTIFIED,
    )


def finger_behaviour_entry() -> Entry:
    """The behaviours §VI states, looked for in PyBullet: design (a) keeps q1 = q2 = q3
    only with equal springs (§VI-A), and the index finger's PIP and DIP move together in
    free motion but conversely when the fingertip meets an object (§VI-B), with every
    tendon held at :data:`repro.ozawa.fingers.model.INDEX_MIN_TENSION` or more (the
    actuators pulling against each other).  Each is a qualitative claim; the numbers are
    in :func:`finger_simulation_entry`, the grasp of a cylinder (which the paper does not
    describe) in :func:`finger_grasp_entry`."""
    robust = robustness_table()
    motion = index_free_motion()
    blocked, _ = index_fingertip_contact()
    torsion = next(r for r in robust if r["case"].startswith("torsion"))
    broken = torsion["constraint_error_sim_deg"] > 1.0
    together = abs(motion["pip_minus_dip_deg"]) < 0.1
    pip, dip = (blocked[-1][k] - blocked[0][k] for k in ("pip_deg", "dip_deg"))
    conversely = pip * dip < 0
    holds = broken and together and conversely
    return Entry(
        PAPER,
        "§VI, the behaviours the text states for the grippers and the index finger",
        REPRODUCED if holds else INCONSISTENT,
        f"in PyBullet: unequal torsion springs break (a)'s q1 = q2 = q3 by {torsion['constraint_error_sim_deg']:.1f}°; the "
        f"index finger's PIP and DIP differ by {abs(motion['pip_minus_dip_deg']):.3f}° in free motion (which its Jacobian "
        f"Ozawa Eq. (60) implies), and with the fingertip blocked by an object the PIP turns {pip:+.1f}° while the DIP "
        f"turns {dip:+.1f}°, provided every tendon is held at {INDEX_MIN_TENSION:g} N or more (the actuators pulling "
        "against each other; the paper states no such condition)",
        "fingers",
        "ozawa-index-sim",
        "" if holds else NOT_IDENTIFIED,
    )


def finger_grasp_entry() -> Entry:
    """Beyond the paper: the three grippers closing on a cylinder in PyBullet (the paper
    calls them adaptive grasping mechanisms, and shows no grasp)."""
    grasp, _ = grasp_table()
    touching = sum(None not in r["first_contact_s"] for r in grasp)
    return Entry(
        PAPER,
        "The grippers closing on a cylinder (beyond the paper)",
        BEYOND,
        f"{count_of(touching, len(grasp), 'grippers')} touch the cylinder with every phalanx in PyBullet; "
        "the order of the contacts "
        "is shown, not judged",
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
    is 'inconsistent as extracted'; its reconstructions are hypotheses (the search finds
    one within two edits by design), shown with their alternatives."""
    table = audit() if table is None else table
    damaged = table[~table.printed_consistent]
    unique = int((damaged.alternatives == 1).sum())
    return Entry(
        PAPER,
        "Tables I–III, the example mechanisms",
        AS_EXTRACTED if len(damaged) else REPRODUCED,
        f"{count_of(int(table.printed_consistent.sum()), len(table), 'rows')} as extracted agree with their own "
        f"listed N, f_b, ranks "
        f"and class; the other {len(damaged)} are damaged (the extraction warns that it garbled these matrices); each is "
        f"given a reconstruction, a hypothesis: the search looks for the fewest edits, up to "
        f"{int(damaged.edits.max())}, that fit the row's own properties and the text, and for "
        f"{count_of(unique, len(damaged))} a single matrix fits",
        "tdm_classification",
        "ozawa-audit",
        EXTRACTION_DAMAGE if len(damaged) else "",
    )


def printed_classes_entry(table: pd.DataFrame | None = None, classes: pd.DataFrame | None = None) -> Entry:
    """Ex. 3.1's class statements (each mechanism of Tables I–III is of the class its
    label names) on the printed matrices: ranks and bias force computed from each
    matrix (:func:`repro.ozawa.paper.evidence.printed_matrix_classes`), none read from the
    printed columns.  A row whose matrix gives another class is extraction damage when
    the audit (``table``) finds its matrix damaged; otherwise the paper's own inconsistency."""
    table = audit() if table is None else table
    classes = printed_matrix_classes() if classes is None else classes
    damaged = set(table[~table.printed_consistent].mechanism)
    wrong = classes[~classes.agrees]
    status = REPRODUCED if wrong.empty else (AS_EXTRACTED if set(wrong.mechanism) <= damaged else INCONSISTENT)
    listed = ", ".join(f"{r.mechanism} → {'/'.join(r.classes)}" for r in wrong.itertuples())
    return Entry(
        PAPER,
        "Ex. 3.1 and Tables I–III, the class of each printed matrix",
        status,
        f"classified from its own matrix (ranks and a linear-programme bias force, over the active/passive splits the "
        "extraction leaves open), "
        f"{count_of(int(classes.agrees.sum()), len(classes), 'printed mechanisms')} are of their label's class"
        + (f"; not {listed}" if listed else "")
        + (f"; {count_of(len(set(wrong.mechanism) & damaged), len(wrong))} are rows the audit finds damaged" if listed else ""),
        "tdm_classification",
        "ozawa-tables",
        {REPRODUCED: "", AS_EXTRACTED: EXTRACTION_DAMAGE}.get(status, NOT_IDENTIFIED),
    )


def classification_entry() -> Entry:
    """Table IV and Fig. 5: the definition of the six classes (Defs. 3.3–3.4) and its
    decision tree, nothing to reproduce; the finding adds whether each printed label
    follows from Table IV's rule applied to its own printed f_b, rank and N columns (a
    check of the labelling, not of the matrices: :func:`printed_classes_entry`)."""
    printed = ozawa_printed_tables()
    labelled = sum(
        classify_ranks(row.bias_force is not None, row.rank_j, row.rank_a, row.joints) == label_class(row.mechanism)
        for row in printed.itertuples(index=False)
    )
    return Entry(
        PAPER,
        "Table IV and Fig. 5, the six classes",
        NOTHING_TO_REPRODUCE,
        "Table IV defines the classes by the ranks of J_j and J_a (Defs. 3.3–3.4) and Fig. 5 draws that rule as a tree "
        f"(missing from the extraction, redrawn); the labels of {count_of(labelled, len(printed), 'rows')} "
        "of Tables I–III follow "
        "from the rule applied to their own printed f_b, rank and N columns; the classifier's invariance under "
        "Theorem 3.1 is property-tested",
        "tdm_classification",
        "ozawa-classes",
    )


def table5_entry() -> Entry:
    """Table V: a survey of robotic index fingers, with nothing to recompute."""
    return Entry(
        PAPER,
        "Table V, robotic index fingers",
        NOTHING_TO_REPRODUCE,
        "a survey of other robots' designs: digitised and shown; nothing in it follows from the paper's equations",
        "tdm_classification",
        "ozawa-table5",
    )


#: Which part of the paper each group of statements belongs to (by their 'where').
STATEMENT_GROUPS = {
    "Examples 4.1, 5.1 and 5.2": ("Ex. 4.1", "Ex. 5.1", "Ex. 5.2", "Ozawa Eq. (37)"),
    "§III-B and §VI": ("§III-B", "§VI-A", "§VI-B", "Ozawa Eq. (46)", "Ozawa Eq. (57)", "Ozawa Eq. (61)"),
}


def statement_entries(checks: pd.DataFrame | None = None, causes: dict | None = None) -> list[Entry]:
    """The text's computable statements (:func:`repro.ozawa.paper.statements.statement_checks`): one
    row for the statements of each group that hold, one row for each that fails.  A
    failing statement's cause is the one its evidence supports
    (:func:`repro.ozawa.paper.evidence.failed_statement_causes`, ``causes``): extraction
    damage makes it 'inconsistent as extracted', any other cause the paper's own
    inconsistency."""
    checks = statement_checks() if checks is None else checks
    causes = failed_statement_causes() if causes is None else causes
    entries = []
    for group, places in STATEMENT_GROUPS.items():
        part = checks[checks["where"].isin(places)]
        held = part[part.holds]
        entries.append(
            Entry(
                PAPER,
                f"{group}: the statements that hold",
                REPRODUCED,
                f"{len(held)} statements, each on the printed matrices: "
                + "; ".join(f"{r.where} {r.statement}" + (f" ({r.detail})" if r.detail else "") for r in held.itertuples()),
                "tdm_classification",
                "ozawa-statements",
            )
        )
        for r in part[~part.holds].itertuples():
            cause, evidence = causes.get(r.statement, (NOT_IDENTIFIED, "no cause tested"))
            entries.append(
                Entry(
                    PAPER,
                    f"{r.where}: {r.statement}",
                    AS_EXTRACTED if cause == EXTRACTION_DAMAGE else INCONSISTENT,
                    "fails"
                    + (f"; {r.detail}" if r.detail else "")
                    + (f"; {evidence}" if cause in (EXTRACTION_DAMAGE, NOT_IDENTIFIED) or not r.detail else ""),
                    "tdm_classification",
                    "ozawa-statements",
                    cause,
                )
            )
    covered = {w for places in STATEMENT_GROUPS.values() for w in places}
    missing = set(checks["where"]) - covered
    if missing:
        raise ValueError(f"statements from {sorted(missing)} belong to no group of STATEMENT_GROUPS")
    return entries


def _matrix_words(matrix) -> str:
    return "[" + "; ".join(" ".join(f"{v:g}".replace("-", "−") for v in row) for row in matrix) + "]"


def constraint_entries(table: pd.DataFrame | None = None) -> list[Entry]:
    """The statements of the text that the reconstruction of Tables I–III uses as
    constraints, each checked leave-one-out (:func:`repro.ozawa.paper.evidence.leave_one_out_table`,
    ``table``): reconstructed without it, is the statement true?  Those that hold on the
    printed matrix are reproduced; those that hold on every reconstruction made without
    them, while the printed row is damaged, are inconsistent as extracted (the
    statement agrees with the rest of the text, the extracted matrix does not); those
    whose reconstructions disagree cannot be recomputed (the finding names the
    alternatives); those that fail on every one are the paper's own inconsistency.
    Those that hold on the printed matrix of an undamaged row (Ex. 4.1 and 5.2 on (CF-2),
    (CF-4)) need no reconstruction and are among :func:`statement_entries`, as is Ex. 5.2's
    J_j1, whose cause is this check."""
    table = leave_one_out_table() if table is None else table
    table = table[~table.statement.str.startswith("Ex. 5.2") & (table.outcome != HOLDS_AS_PRINTED)]
    entries = []
    held = table[table.outcome == HOLDS_WITHOUT_IT]
    if not held.empty:
        unique = bool((held.fitting == 1).all())
        entries.append(
            Entry(
                PAPER,
                "Examples 3.1, 4.1 and 4.2 on damaged rows, each left out of the reconstruction it is tested on",
                AS_EXTRACTED,
                "hold: "
                + "; ".join(f"({r.mechanism}) {r.statement}" for r in held.itertuples())
                + "; the printed matrices are damaged, and "
                + ("each reconstruction made without the statement is unique" if unique else "every reconstruction "
                   "made without the statement satisfies it"),
                "tdm_classification",
                "ozawa-audit",
                EXTRACTION_DAMAGE,
            )
        )
    for r in table[~table.outcome.isin([HOLDS_AS_PRINTED, HOLDS_WITHOUT_IT])].itertuples():
        failed = r.outcome == FAILS_WITHOUT_IT
        entries.append(
            Entry(
                PAPER,
                f"{r.statement.split(':')[0]}: ({r.mechanism}) {r.statement.split(': ', 1)[1]} (left out of its reconstruction)",
                INCONSISTENT if failed else NOT_RECOMPUTABLE,
                f"{r.outcome}: {count_of(r.satisfying, r.fitting, 'matrices')} that fit the damaged row's own properties and the "
                f"rest of the text satisfy it"
                + ("" if failed else f" ({'; '.join(_matrix_words(m) for m in r.matrices)}); missing: the undamaged printed "
                   "matrix"),
                "tdm_classification",
                "ozawa-audit",
                NOT_IDENTIFIED if failed else "",
            )
        )
    return entries


def ozawa_entries() -> list[Entry]:
    """Status of Ozawa et al. 2014's items (Tables I–V, Examples, §VI); the audit is
    computed once for the entries that share it."""
    table = audit()
    return [
        audit_entry(table),
        printed_classes_entry(table),
        classification_entry(),
        table5_entry(),
        *constraint_entries(),
        *statement_entries(),
        finger_entry(),
        finger_behaviour_entry(),
        finger_grasp_entry(),
        finger_simulation_entry(),
        atlas_entry(),
    ]
