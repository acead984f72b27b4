import shutil
from pathlib import Path

import pytest

from repro.common.datafiles import DATA_DIR, MAX_FILE_BYTES, read_regular_file
from repro.common.errors import DataFileError, InvalidInputError
from repro.ozawa import data as ozawa_data
from repro.takuma import data as takuma_data

PAPERS = {**{name: takuma_data for name in takuma_data.SCHEMAS}, **{name: ozawa_data for name in ozawa_data.SCHEMAS}}


@pytest.mark.parametrize("name", sorted(PAPERS))
def test_every_data_file_loads_with_provenance(name):
    frame = PAPERS[name].load(name)
    assert len(frame) > 0
    assert {"paper", "source", "page"} <= set(frame.attrs["provenance"])


def test_every_file_in_data_has_a_schema():
    assert sorted(p.name for p in DATA_DIR.glob("*.csv")) == sorted(PAPERS)


def corrupt(tmp_path, name, old, new):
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
    path = corrupt(tmp_path, "takuma2020_table1.csv", old, new)
    with pytest.raises(DataFileError, match=message) as info:
        takuma_data.read(path)
    assert "takuma2020_table1.csv" in str(info.value)


def test_missing_file(tmp_path):
    with pytest.raises(DataFileError, match="cannot be read"):
        takuma_data.read(tmp_path / "takuma2020_table1.csv")


def test_only_a_regular_file_of_bounded_size_is_read(tmp_path):
    import os
    import signal

    fifo = tmp_path / "takuma2020_parameters.csv"
    os.mkfifo(fifo)

    def hung(signum, frame):
        pytest.fail("the data file reader waited for a writer on the FIFO")

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(5)
    try:
        with pytest.raises(DataFileError, match="not a regular file"):
            takuma_data.takuma_parameters(fifo)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    for path in ("/dev/null", tmp_path):
        with pytest.raises(DataFileError, match="not a regular file"):
            read_regular_file(Path(path))
    large = tmp_path / "takuma2020_table1.csv"
    large.write_bytes((DATA_DIR / "takuma2020_table1.csv").read_bytes() + b"#" * MAX_FILE_BYTES)
    with pytest.raises(DataFileError, match=f"more than {MAX_FILE_BYTES} bytes"):
        takuma_data.read(large)
    fits = tmp_path / "fits.csv"
    fits.write_bytes(b"x" * MAX_FILE_BYTES)
    assert read_regular_file(fits) == b"x" * MAX_FILE_BYTES


@pytest.mark.parametrize("path", ["", "a\0b", 3, None, b"data.csv"])
def test_a_path_that_names_no_file_is_refused_naming_the_argument(path):
    if path is not None:  # None is the default of takuma_parameters: the repository's file
        with pytest.raises(InvalidInputError, match="path must name a path"):
            takuma_data.takuma_parameters(path)
    for read in (takuma_data.read, ozawa_data.read):
        with pytest.raises(InvalidInputError, match="path must name a path"):
            read(path)
