import numpy as np
import pytest

from repro.common.datafiles import DATA_DIR
from repro.common.errors import DataFileError
from repro.ozawa import data
from repro.ozawa.data import load, ozawa_printed_examples, ozawa_printed_tables
from repro.ozawa.paper.tables import (
    RECONSTRUCTIONS,
    Candidate,
    _example_52,
    _vector_text,
    audit,
    check_row,
    problems,
    reconstruction_csv,
    regenerated_tables,
    rows_as_set,
)


def printed_row(label):
    return ozawa_printed_tables().set_index("mechanism").loc[[label]].reset_index().iloc[0]


def test_consistent_rows_pass_their_own_check():
    frame = ozawa_printed_tables().set_index("mechanism")
    for label in ("CF-2", "CF-4", "CP-1", "CP-2", "UF-1", "UF-2", "UF-4", "UP-1", "UP-2", "UP-3", "UP-4"):
        assert not check_row(frame.loc[[label]].reset_index().iloc[0]).problems, label


def test_audit_reconstructions():
    table = audit().set_index("mechanism")
    assert table.loc["CF-2", "edits"] == 0
    cs2 = table.loc["CS-2"]
    assert cs2.edits == 1 and cs2.confidence == "high"
    assert rows_as_set(cs2.reconstruction) == rows_as_set([[1, 1], [-1, -1], [1, 0], [-1, 0]])
    assert rows_as_set(table.loc["N-2", "reconstruction"]) == rows_as_set([[1, 0], [-1, 0], [-1, -1]])
    assert (table.edits >= 0).all()  # every row has a reconstruction within two edits


def test_vector_text():
    assert _vector_text(np.array([-2.0, 0.0, 1e-20])) == "(−2, 0, 1e−20)"


def test_reconstruction_file_is_the_search_output():
    assert (DATA_DIR / RECONSTRUCTIONS).read_text() == reconstruction_csv()
    assert len(load(RECONSTRUCTIONS)) > 0


def test_problems_come_cheap_first_and_stop_at_a_wrong_shape():
    row = printed_row("CF-2")  # [[1,1],[1,-1],[-1,0]], f_b (1,1,2), N = 2, ranks 2, 2
    matrix = tuple(tuple(float(v) for v in r) for r in row.matrix)
    assert list(problems(Candidate(matrix, 3, (1.0, 1.0, 2.0)), row)) == []
    assert list(problems(Candidate(tuple(r[:1] for r in matrix), 3, None), row)) == ["1 columns but N = 2"]
    found = list(problems(Candidate(matrix, 1, (1.0, 1.0, 1.0)), row))
    assert found[0].startswith("J_jᵀ f_b = ") and found[1:] == ["rank J_a = 1, listed 2", "class CS, the label says CF"]
    assert list(problems(Candidate(matrix, 3, (0.0, 0.0, 0.0)), row)) == ["f_b = (0, 0, 0) is not positive"]
    # A row listing no bias force for a drivable label: the library finds one.
    assert list(problems(Candidate(matrix, 3, None), row)) == ["f_b listed as none, but (1, 1, 2) is one"]
    # Without a split, only the tests that no split changes.
    assert list(problems(Candidate(matrix, None, (1.0, 1.0, 1.0)), row))[0].startswith("J_jᵀ f_b")
    assert list(problems(Candidate(matrix, None, (1.0, 1.0, 2.0)), row)) == []


def test_regenerated_tables_agree_where_the_audit_finds_the_row_consistent():
    assert regenerated_tables("reconstructed").agrees.all()
    printed = regenerated_tables("printed").set_index("mechanism")
    consistent = audit().set_index("mechanism").printed_consistent
    assert (printed.agrees == consistent.loc[printed.index]).all()


def test_example_52_designs_the_printed_jacobians():
    examples = ozawa_printed_examples()
    for k, computed in enumerate(_example_52(), start=1):
        assert np.array_equal(computed, examples["5.2", f"J_j{k}"]), k


def test_printed_examples_are_validated(tmp_path, monkeypatch):
    name = "ozawa2014_examples_printed.csv"
    text = (DATA_DIR / name).read_text()
    monkeypatch.setattr(data, "DATA_DIR", tmp_path)
    (tmp_path / name).write_text(text.replace('"[[-1,0],[1,1]]"', '"[[-1,0],[1]]"', 1))
    with pytest.raises(DataFileError, match=r"line 11, column 'matrix': neither a list of numbers"):
        ozawa_printed_examples()
    (tmp_path / name).write_text(text + '5.2,37,T,"[[1]]"\n')
    with pytest.raises(DataFileError, match="example 5.2 has two entries 'T'"):
        ozawa_printed_examples()
