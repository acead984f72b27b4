"""Ozawa et al. 2014: the checks of the text that must not lean on the reconstruction
they judge.

* :func:`printed_matrix_classes`: Ex. 3.1's class statements (each example's class is
  the one its label names) tested on the printed *matrices* of Tables I–III, with
  ranks and bias force computed from them, never read from the printed columns;
* :func:`leave_one_out`: every statement of the text that
  :func:`repro.ozawa.paper.tables.text_constraints` makes a constraint of the
  reconstruction, tested on a reconstruction made *without* it, so that the
  statement cannot hold by construction.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro.common.errors import InvalidInputError
from repro.common.status import EXTRACTION_DAMAGE, MISLABEL, NOT_IDENTIFIED, SCALING, TYPO
from repro.common.validate import describe
from repro.ozawa.data import ozawa_finger_radii, ozawa_printed_fingers, ozawa_printed_tables
from repro.ozawa.fingers.model import gripper_designs, index_matrices
from repro.ozawa.paper.tables import _splits, label_class, reconstruct, reconstructed_matrices, rows_as_set, text_constraints
from repro.ozawa.tdm.mechanism import Mechanism

#: The outcomes of a leave-one-out check.
HOLDS_AS_PRINTED = "holds on the printed matrix"
HOLDS_WITHOUT_IT = "holds on every reconstruction made without it"
FAILS_WITHOUT_IT = "fails on every reconstruction made without it"
NOT_CHECKABLE = "not checkable: the reconstructions made without it disagree"
NO_RECONSTRUCTION = "not checkable: no reconstruction without it"


def _frame(frame):
    if frame is None:
        return ozawa_printed_tables()
    if not isinstance(frame, pd.DataFrame) or not {"mechanism", "matrix", "block"} <= set(frame.columns):
        raise InvalidInputError(f"frame must be ozawa_printed_tables() or a copy of it, got {describe(frame)}")
    return frame


def printed_matrix_classes(frame: pd.DataFrame | None = None) -> pd.DataFrame:
    """The class (Ozawa Table IV) of every printed matrix of Tables I–III, from its own
    ranks and linear-programme bias force (Prop. 2.1), beside the class its label names.

    The extraction hides which rows of a stacked block are active, so each split the
    block allows is tried and ``classes`` lists what they give; ``agrees`` is true when
    one of them is the label's class (the most a split-free text can support).  No
    printed rank, bias force or N is read: ``frame`` (default
    :func:`repro.ozawa.data.ozawa_printed_tables`) supplies only matrices and labels."""
    frame = _frame(frame)
    rows = []
    for row in frame.itertuples(index=False):
        matrix = np.array(row.matrix, dtype=float)
        classes = []
        for split in _splits(row.block, len(matrix)):
            klass = Mechanism(matrix[:split], matrix[split:]).classification
            if klass not in classes:
                classes.append(klass)
        label = label_class(row.mechanism)
        rows.append({"mechanism": row.mechanism, "label_class": label, "classes": classes, "agrees": label in classes})
    return pd.DataFrame(rows)


def constraint_statements(frame: pd.DataFrame | None = None) -> list[tuple[str, str]]:
    """Every (label, statement) that :func:`repro.ozawa.paper.tables.text_constraints`
    makes a constraint of a reconstruction, in the order of the tables."""
    frame = _frame(frame)
    return [(label, statement) for label in frame.mechanism for statement, _ in text_constraints(label, frame)]


def leave_one_out(label: str, statement: str, frame: pd.DataFrame | None = None, statements=None) -> dict:
    """Test ``statement`` about the mechanism ``label`` without letting it shape the
    matrix it is tested on: reconstruct the printed row with every other statement of
    the text but this one (:func:`repro.ozawa.paper.tables.reconstruct` with ``omit``),
    then evaluate the statement's predicate on each distinct matrix that fits.

    ``statements`` replaces the text's (statement, predicate) pairs about ``label``
    (default :func:`repro.ozawa.paper.tables.text_constraints`; a test passes an altered
    one).  Returns the ``outcome`` (one of the module's outcomes), ``edits`` (0: the
    printed row needs none), how many distinct matrices fit and how many of them satisfy
    the statement, and those matrices' rows."""
    frame = _frame(frame)
    if not isinstance(label, str) or label not in set(frame.mechanism):
        raise InvalidInputError(f"label must be a label of Tables I–III, got {describe(label)}")
    pairs = text_constraints(label, frame) if statements is None else list(statements)
    predicate = dict(pairs).get(statement) if isinstance(statement, str) else None
    if predicate is None:
        raise InvalidInputError(f"statement must be one of the text's statements about {label} {[s for s, _ in pairs]}, "
                                f"got {describe(statement)}")  # fmt: skip
    row = next(r for r in frame.itertuples(index=False) if r.mechanism == label)
    rec = reconstruct(row, frame, omit=statement, statements=pairs)
    candidates = [c for c, _ in rec.candidates]
    distinct = rec.distinct
    # A matrix satisfies the statement when some split of it that fits does (the split is not printed).
    holding = [d for d in distinct if any(predicate(c) for c in candidates if rows_as_set(c.matrix) == rows_as_set(d.matrix))]
    if not distinct:
        outcome = NO_RECONSTRUCTION
    elif len(holding) == len(distinct):
        outcome = HOLDS_AS_PRINTED if rec.edits == 0 else HOLDS_WITHOUT_IT
    elif not holding:
        outcome = FAILS_WITHOUT_IT
    else:
        outcome = NOT_CHECKABLE
    return {
        "mechanism": label,
        "statement": statement,
        "outcome": outcome,
        "edits": rec.edits,
        "fitting": len(distinct),
        "satisfying": len(holding),
        "matrices": [[[float(v) for v in r] for r in d.matrix] for d in distinct],
    }


def leave_one_out_table(frame: pd.DataFrame | None = None) -> pd.DataFrame:
    """:func:`leave_one_out` for every statement of :func:`constraint_statements`."""
    frame = _frame(frame)
    return pd.DataFrame([leave_one_out(label, statement, frame) for label, statement in constraint_statements(frame)])


def matching_labels(matrix, frame: pd.DataFrame | None = None, fixed: dict | None = None) -> list[str]:
    """The labels of Tables I–III whose printed matrix (or, where ``fixed`` has one, its
    reconstruction) has the rows of ``matrix`` in some order."""
    frame = _frame(frame)
    fixed = {} if fixed is None else fixed
    wanted = rows_as_set(matrix)
    out = []
    for row in frame.itertuples(index=False):
        if rows_as_set(row.matrix) == wanted or (row.mechanism in fixed and rows_as_set(fixed[row.mechanism]) == wanted):
            out.append(row.mechanism)
    return out



def failed_statement_causes() -> dict[str, tuple[str, str]]:
    """For each statement of :func:`repro.ozawa.paper.statements.statement_checks` that fails,
    the cause its evidence supports and that evidence in words, each tested, not assumed:

    * §VI-B's bias-force basis: a typo when exchanging R and r makes J_jᵀ f_b = 0;
    * Ozawa Eq. (46): a scaling when the printed matrix is c × P̄₁W̄₁T̄₁ with P̄₁ = I;
    * Fig. 7(b) "combines (CF-1) and (UF-4)": a mislabel when its passive part (Ozawa
      Eq. (52)) has the rows of another label of Tables I–III (printed or reconstructed)
      and not those of (CF-1);
    * Ex. 5.2's J_j1 and the printed (CS-2): extraction damage when the reconstruction of
      (CS-2) made without Ex. 5.2 (:func:`leave_one_out`) has J_j1's rows.

    A statement whose test does not find its cause gets :data:`repro.common.status.NOT_IDENTIFIED`."""
    printed = ozawa_printed_fingers().set_index("equation")
    index = index_matrices()
    jj = np.vstack((index["J59"], index["J60"]))
    basis, radii = printed.loc["bias", "matrix"], ozawa_finger_radii()
    exchanged = np.select([basis == radii["R"], basis == radii["r"]], [radii["r"], radii["R"]], basis)
    typo = np.abs(jj.T @ exchanged).max() < 1e-12
    grippers = gripper_designs(radius=1.0)
    j46, printed46 = grippers["a"].active / 2.0, printed.loc["46", "matrix"]
    scale = float(printed46.flat[0] / j46.flat[0])
    scaled = np.allclose(printed46, scale * j46) and not np.isclose(scale, 1.0)
    labels = matching_labels(grippers["b"].passive, fixed=reconstructed_matrices())
    cs2 = leave_one_out("CS-2", "Ex. 5.2: equals J_j1 up to row order")
    return {
        "the printed bias-force basis satisfies J_jᵀ f_b = 0": (
            (TYPO, "R and r exchanged, J_jᵀ f_b = 0") if typo else (NOT_IDENTIFIED, "exchanging R and r does not help")
        ),
        "J_j1 = P̄₁W̄₁T̄₁ = [1 1 1; −1 −1 −1] with P̄₁ = I": (
            (SCALING, f"the printed matrix is {scale:g} × P̄₁W̄₁T̄₁") if scaled else (NOT_IDENTIFIED, "no scale factor")
        ),
        "Fig. 7(b) combines (CF-1) and (UF-4)": (
            (MISLABEL, f"its passive part has the rows of ({', '.join(labels)}), not of (CF-1)")
            if labels and "CF-1" not in labels
            else (NOT_IDENTIFIED, "no other label of Tables I–III has its passive part's rows")
        ),
        "J_j1 corresponds to (CS-2) up to row order (as printed)": (
            (EXTRACTION_DAMAGE, "reconstructed without Ex. 5.2, (CS-2) has J_j1's rows")
            if cs2["outcome"] == HOLDS_WITHOUT_IT
            else (NOT_IDENTIFIED, f"reconstructed without Ex. 5.2, (CS-2): {cs2['outcome']}")
        ),
    }
