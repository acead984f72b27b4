import shutil

import numpy as np
import pytest

from repro.data import DATA_DIR, SCHEMAS, load, read_table, takuma_parameters
from repro.errors import DataFileError


@pytest.mark.parametrize("name", sorted(SCHEMAS))
def test_every_data_file_loads_with_provenance(name):
    frame = load(name)
    assert len(frame) > 0
    assert {"paper", "source", "page"} <= set(frame.attrs["provenance"])


def test_every_file_in_data_has_a_schema():
    assert sorted(p.name for p in DATA_DIR.glob("*.csv")) == sorted(SCHEMAS)


def test_parameters(params):
    assert params.lengths == (0.135, 0.11, 0.1, 0.03)
    assert params.tension == 10.0


def test_the_papers_relative_errors_follow_from_its_own_columns():
    table2 = load("takuma2020_table2.csv")
    recomputed = 100 * np.abs(table2["measured_fy_n"] - table2["desired_fy_n"]) / np.abs(table2["desired_fy_n"])
    assert np.all(np.abs(recomputed - table2["fy_rel_error_pct"]) <= 0.05 + 1e-9)
    table3 = load("takuma2020_table3.csv")
    for axis in ("fx", "fy"):
        desired, measured = table3[f"desired_{axis}_n"], table3[f"measured_{axis}_n"]
        recomputed = 100 * np.abs(measured - desired) / np.abs(desired)
        assert np.all(np.abs(recomputed - table3[f"{axis}_rel_error_pct"]) <= 0.05 + 1e-9)


def _corrupt(tmp_path, name, old, new):
    target = tmp_path / name
    shutil.copy(DATA_DIR / name, target)
    text = target.read_text()
    assert old in text
    target.write_text(text.replace(old, new, 1))
    return target


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("-7.0,21.4,3.0,19.1", "-7.0,21.4,abc,19.1", r"line 7, column 'c2_mm': 'abc' is not a valid float"),
        ("-7.0,21.4,3.0,19.1", "-7.0,21.4,3.0", r"line 7: 3 cells where the header has 4"),
        ("-7.0,21.4,3.0,19.1", "-7.0,21.4,nan,19.1", r"line 7, column 'c2_mm': 'nan' is not finite"),
        ("-7.0,21.4,3.0,19.1", "7.0,21.4,3.0,19.1", r"line 7, column 'fy_n': 7.0 is outside the range"),
        ("fy_n,c1_mm", "fy,c1_mm", r"line 4: header"),
        ("# page:", "# pg:", r"provenance comment\(s\) missing: page"),
    ],
)
def test_corrupted_files_name_file_line_and_column(tmp_path, old, new, message):
    path = _corrupt(tmp_path, "takuma2020_table1.csv", old, new)
    with pytest.raises(DataFileError, match=message) as info:
        read_table(path)
    assert "takuma2020_table1.csv" in str(info.value)


def test_parameter_with_wrong_unit(tmp_path):
    path = _corrupt(tmp_path, "takuma2020_parameters.csv", "l4,0.03,m", "l4,30,mm")
    with pytest.raises(DataFileError, match=r"line 8, column 'unit': 'l4' must be in m"):
        takuma_parameters(path)


def test_missing_parameter(tmp_path):
    path = _corrupt(tmp_path, "takuma2020_parameters.csv", "tension,10.0,N\n", "")
    with pytest.raises(DataFileError, match="'tension' must appear exactly once"):
        takuma_parameters(path)


def test_missing_file(tmp_path):
    with pytest.raises(DataFileError, match="cannot be read"):
        read_table(tmp_path / "takuma2020_table1.csv")
