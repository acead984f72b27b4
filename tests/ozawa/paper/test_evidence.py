"""The checks of Ozawa's text that must not lean on the reconstruction they judge
(repro.ozawa.paper.evidence): each can fail when its input is altered."""

import numpy as np
import pytest

from repro.common.errors import InvalidInputError
from repro.common.status import EXTRACTION_DAMAGE, MISLABEL, NOT_IDENTIFIED, SCALING, TYPO
from repro.ozawa.data import ozawa_printed_tables
from repro.ozawa.paper import evidence as statements
from repro.ozawa.paper.tables import text_constraints


def altered(label, matrix):
    frame = ozawa_printed_tables().copy()
    index = frame.index[frame.mechanism == label][0]
    frame.at[index, "matrix"] = np.array(matrix, dtype=float)
    return frame


def test_the_printed_matrices_are_classified_from_the_matrices_not_the_printed_columns():
    classes = statements.printed_matrix_classes().set_index("mechanism")
    assert classes.loc["CF-2", "agrees"] and classes.loc["UP-1", "agrees"]
    assert not classes.loc["CS-2", "agrees"]  # the damaged (CS-2): a tendon lost in the extraction
    # The same check on a (CF-2) altered to two opposed tendons on joint 1 only: its printed
    # columns are untouched, yet its class now differs from its label.
    changed = statements.printed_matrix_classes(altered("CF-2", [[1, 0], [-1, 0], [0, 0]])).set_index("mechanism")
    assert not changed.loc["CF-2", "agrees"]
    assert changed.agrees.sum() == classes.agrees.sum() - 1


def test_a_statement_left_out_of_its_reconstruction_is_tested_not_assumed():
    # (CS-3) without "decoupled": one matrix fits, and it is decoupled.
    result = statements.leave_one_out("CS-3", "Ex. 4.2: decoupled")
    assert result["outcome"] == statements.HOLDS_WITHOUT_IT and result["fitting"] == 1
    # The same check with the statement reversed ("coupled") must now fail: the statement
    # did not shape the matrix it is tested on.
    reversed_ = [("Ex. 4.2: decoupled", lambda c: not c.mechanism.decoupled)]
    assert statements.leave_one_out("CS-3", "Ex. 4.2: decoupled", statements=reversed_)["outcome"] == \
        statements.FAILS_WITHOUT_IT  # fmt: skip
    # Ex. 5.2's J_j1 and (CS-2): left out, the others still give J_j1's rows ...
    j_j1 = "Ex. 5.2: equals J_j1 up to row order"
    assert statements.leave_one_out("CS-2", j_j1)["outcome"] == statements.HOLDS_WITHOUT_IT
    # ... and a J_j1 with other rows would fail on that reconstruction.
    pairs = [(s, p) for s, p in text_constraints("CS-2", ozawa_printed_tables()) if s != j_j1]
    other = pairs + [(j_j1, lambda c: len(c.matrix) == 3)]
    assert statements.leave_one_out("CS-2", j_j1, statements=other)["outcome"] == statements.FAILS_WITHOUT_IT


def test_a_statement_whose_reconstructions_disagree_is_not_checkable():
    result = statements.leave_one_out("CS-4", "Ex. 4.2: not decoupled")
    assert result["outcome"] == statements.NOT_CHECKABLE and result["fitting"] == 2 and result["satisfying"] == 1
    table = statements.leave_one_out_table()
    assert len(table) == len(statements.constraint_statements())
    assert set(table.outcome) <= {statements.HOLDS_AS_PRINTED, statements.HOLDS_WITHOUT_IT, statements.FAILS_WITHOUT_IT,
                                  statements.NOT_CHECKABLE, statements.NO_RECONSTRUCTION}  # fmt: skip


def test_the_causes_of_the_failing_statements_are_found_by_their_evidence():
    causes = {k: v[0] for k, v in statements.failed_statement_causes().items()}
    assert causes["the printed bias-force basis satisfies J_jᵀ f_b = 0"] == TYPO
    assert causes["J_j1 = P̄₁W̄₁T̄₁ = [1 1 1; −1 −1 −1] with P̄₁ = I"] == SCALING
    assert causes["Fig. 7(b) combines (CF-1) and (UF-4)"] == MISLABEL
    assert causes["J_j1 corresponds to (CS-2) up to row order (as printed)"] == EXTRACTION_DAMAGE
    assert NOT_IDENTIFIED not in causes.values()
    # The mislabel needs another label to match: (UP-4)'s rows in another order match it,
    # one entry changed matches none.
    assert statements.matching_labels([[1, -1, 0], [0, -1, 1], [-1, 1, 0], [0, 1, -1]]) == ["UP-4"]
    assert statements.matching_labels([[1, -1, 1], [0, -1, 1], [-1, 1, 0], [0, 1, -1]]) == []


def test_the_checks_refuse_bad_input():
    for call in (
        lambda: statements.printed_matrix_classes("frame"),
        lambda: statements.constraint_statements(3),
        lambda: statements.leave_one_out_table([]),
        lambda: statements.leave_one_out("XX-9", "Ex. 4.2: decoupled"),
        lambda: statements.leave_one_out("CS-3", "it is blue"),
        lambda: statements.leave_one_out("CS-3", None),
        lambda: statements.leave_one_out(3, "Ex. 4.2: decoupled"),
        lambda: statements.matching_labels("matrix"),
        lambda: statements.matching_labels([[np.nan]]),
    ):
        with pytest.raises(InvalidInputError):
            call()
