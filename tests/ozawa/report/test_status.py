"""Ozawa's status entries that were circular: each is now computed from a check that
can fail, and an altered input changes its verdict."""

import numpy as np
import pytest

from repro.common import status as vocabulary
from repro.ozawa.data import ozawa_printed_tables
from repro.ozawa.paper import evidence as statements
from repro.ozawa.paper.statements import statement_checks
from repro.ozawa.paper.tables import audit
from repro.ozawa.report import status


@pytest.fixture(scope="module")
def table():
    return audit()


def test_the_class_entry_classifies_the_printed_matrices_and_an_altered_one_changes_it(table):
    entry = status.printed_classes_entry(table)
    assert entry.status == vocabulary.AS_EXTRACTED and entry.cause == vocabulary.EXTRACTION_DAMAGE
    assert "13 of 23" in entry.finding
    # (CF-2) is consistent as printed; altered so that its matrix gives another class, the
    # disagreement is no longer explained by extraction damage.
    frame = ozawa_printed_tables().copy()
    index = frame.index[frame.mechanism == "CF-2"][0]
    frame.at[index, "matrix"] = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 0.0]])
    changed = status.printed_classes_entry(table, statements.printed_matrix_classes(frame))
    assert changed.status == vocabulary.INCONSISTENT and changed.cause == vocabulary.NOT_IDENTIFIED
    assert "12 of 23" in changed.finding
    # Every printed matrix of its label's class: reproduced.
    agreeing = statements.printed_matrix_classes().assign(agrees=True)
    assert status.printed_classes_entry(table, agreeing).status == vocabulary.REPRODUCED


def test_table_iv_and_table_v_have_nothing_to_reproduce():
    assert status.classification_entry().status == vocabulary.NOTHING_TO_REPRODUCE
    assert "all 23 rows" in status.classification_entry().finding  # the labels follow their own printed columns
    assert status.table5_entry().status == vocabulary.NOTHING_TO_REPRODUCE


def test_the_constraint_statements_are_judged_left_out_and_an_altered_outcome_changes_the_verdict():
    loo = statements.leave_one_out_table()
    entries = {e.item: e for e in status.constraint_entries(loo)}
    held = entries["Examples 3.1, 4.1 and 4.2 on damaged rows, each left out of the reconstruction it is tested on"]
    assert held.status == vocabulary.AS_EXTRACTED and "(CS-3) Ex. 4.2: decoupled" in held.finding
    cs4 = entries["Ex. 4.2: (CS-4) not decoupled (left out of its reconstruction)"]
    assert cs4.status == vocabulary.NOT_RECOMPUTABLE and "missing" in cs4.finding
    # Had (CS-3)'s reconstruction without "decoupled" been coupled, the statement would fail.
    row = (loo.mechanism == "CS-3") & (loo.statement == "Ex. 4.2: decoupled")
    failed = loo.copy()
    failed.loc[row, ["outcome", "satisfying"]] = [statements.FAILS_WITHOUT_IT, 0]
    changed = {e.item: e for e in status.constraint_entries(failed)}
    cs3 = changed["Ex. 4.2: (CS-3) decoupled (left out of its reconstruction)"]
    assert cs3.status == vocabulary.INCONSISTENT and cs3.cause == vocabulary.NOT_IDENTIFIED


def test_a_failing_statement_gets_the_cause_its_evidence_supports():
    checks = statement_checks()
    causes = statements.failed_statement_causes()
    entries = {e.item: e for e in status.statement_entries(checks, causes)}
    j_j1 = "Ex. 5.2: J_j1 corresponds to (CS-2) up to row order (as printed)"
    assert entries[j_j1].status == vocabulary.AS_EXTRACTED and entries[j_j1].cause == vocabulary.EXTRACTION_DAMAGE
    assert "reconstructed without Ex. 5.2" in entries[j_j1].finding
    fig7b = "§VI-A: Fig. 7(b) combines (CF-1) and (UF-4)"
    assert entries[fig7b].cause == vocabulary.MISLABEL
    # Had the leave-one-out not found J_j1 in (CS-2), the entry would be the paper's own, cause unknown.
    key = "J_j1 corresponds to (CS-2) up to row order (as printed)"
    altered = {**causes, key: (vocabulary.NOT_IDENTIFIED, "reconstructed without Ex. 5.2, (CS-2): fails")}
    changed = {e.item: e for e in status.statement_entries(checks, altered)}
    assert changed[j_j1].status == vocabulary.INCONSISTENT and changed[j_j1].cause == vocabulary.NOT_IDENTIFIED
