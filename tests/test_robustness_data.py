"""Every malformed data file is refused on load, before anything is computed from it,
with the file, the line and the column named: encodings, byte-order marks, control
characters, repeated comments, numbers not in plain decimal notation, values out of
range, lengths in the wrong unit, malformed matrix cells.  Generated corruptions of
every file of both papers, and the loaders built on them, check the same.
"""

import json
import math
import re
import shutil
from pathlib import Path
from unittest import mock

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from repro.common.datafiles import DATA_DIR, Numbers
from repro.common.errors import DataFileError
from repro.ozawa import data as ozawa_data
from repro.takuma import data as takuma_data
from tests.conftest import ROBUSTNESS_COUNTS

PAPERS = {**{name: takuma_data for name in takuma_data.SCHEMAS}, **{name: ozawa_data for name in ozawa_data.SCHEMAS}}
FILES = sorted(PAPERS)
FUZZ = settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck))

#: The loaders built on each file, each called with the paper's DATA_DIR pointing at the copy.
LOADERS = {
    "takuma2020_parameters.csv": lambda folder: takuma_data.takuma_parameters(folder / "takuma2020_parameters.csv"),
    "ozawa2014_tables_printed.csv": lambda folder: ozawa_data.ozawa_printed_tables(),
    "ozawa2014_examples_printed.csv": lambda folder: ozawa_data.ozawa_printed_examples(),
    "ozawa2014_finger_parameters.csv": lambda folder: ozawa_data.ozawa_finger_radii(),
    "ozawa2014_fingers_printed.csv": lambda folder: ozawa_data.ozawa_printed_fingers(),
}


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    """A copy of data/ whose files the tests corrupt one at a time (and restore)."""
    target = tmp_path_factory.mktemp("data")
    for name in FILES:
        shutil.copy(DATA_DIR / name, target / name)
    with mock.patch.object(ozawa_data, "DATA_DIR", target), mock.patch.object(takuma_data, "DATA_DIR", target):
        yield target


def load_everything(folder: Path, name: str):
    """Read ``name`` with its schema and through every loader built on it."""
    frame = PAPERS[name].read(folder / name)
    if name in LOADERS:
        LOADERS[name](folder)
    return frame


def refused(folder: Path, name: str, data: bytes) -> str:
    """Write ``data`` as ``name``, load it, and return the error's message (the test fails if it loads)."""
    (folder / name).write_bytes(data)
    try:
        with pytest.raises(DataFileError) as info:
            load_everything(folder, name)
    finally:
        shutil.copy(DATA_DIR / name, folder / name)
    message = str(info.value)
    assert message.startswith(str(folder / name)), message
    return message


def original(name: str) -> bytes:
    return (DATA_DIR / name).read_bytes()


def data_line(name: str) -> int:
    """The number of the first data row of ``name`` (after the comments and the header)."""
    lines = original(name).decode().split("\n")
    return next(i for i, line in enumerate(lines, start=1) if not line.startswith("#")) + 1


# ------------------------------------------------------------------ the reported failures


@pytest.mark.parametrize("name", FILES)
def test_an_invalid_utf8_byte_is_refused_with_its_line_and_column(folder, name):
    lines = original(name).split(b"\n")
    row = data_line(name)
    lines[row - 1] = lines[row - 1][:3] + b"\xff" + lines[row - 1][3:]
    message = refused(folder, name, b"\n".join(lines))
    assert f"line {row}, column 4" in message and "UTF-8" in message


@pytest.mark.parametrize("name", FILES)
def test_a_byte_order_mark_is_named_as_such(folder, name):
    message = refused(folder, name, b"\xef\xbb\xbf" + original(name))
    assert "line 1, column 1" in message and "byte-order mark" in message and "provenance" not in message


@pytest.mark.parametrize("name", FILES)
def test_a_repeated_comment_is_refused_and_lines_stay_right(folder, name):
    lines = original(name).split(b"\n")
    message = refused(folder, name, b"\n".join([lines[0], *lines]))
    assert "line 2, column 1" in message and "repeats that of line 1" in message
    frame = load_everything(folder, name)
    text = original(name).decode().split("\n")
    assert [text[n - 1].startswith("#") for n in frame.attrs["lines"]] == [False] * len(frame)
    assert frame.attrs["lines"] == list(range(data_line(name), data_line(name) + len(frame)))


@pytest.mark.parametrize(
    "name, old, new, where",
    [
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"[[1,0],[-1]]"', "column 'matrix'"),
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"[[1,0],[-1,""x""]]"', "column 'matrix'"),
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"[[1,0],[-1,NaN]]"', "column 'matrix'"),
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"[[1,0],[-1,1e400]]"', "column 'matrix'"),
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"[[1,0],[-1,' + "9" * 5000 + ']]"', "column 'matrix'"),
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"' + "[" * 5000 + "]" * 5000 + '"', "column 'matrix'"),
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"[[1,0],[-1,90]]"', "column 'matrix', entry 4"),
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"[]"', "column 'matrix'"),
        ("ozawa2014_tables_printed.csv", '"[[1,0],[-1,0]]"', '"[[true,0],[-1,0]]"', "column 'matrix'"),
        ("ozawa2014_tables_printed.csv", "CF-1,J_a,\"[[1,1],[-1,-1]]\",\"[1,1]\"", "CF-1,J_a,\"[[1,1],[-1,-1]]\",\"[1,-1]\"",
         "column 'bias_force', entry 2"),
        ("ozawa2014_tables_reconstructed.csv", "[2],none", "[2.5],none", "column 'active_rows'"),
        ("ozawa2014_examples_printed.csv", '"[1,1,2,0]"', '"[1,1,[2],0]"', "column 'matrix'"),
        ("ozawa2014_fingers_printed.csv", '""-1"",""-1"",""-1""', '""-1"",""."",""-1""', "column 'matrix', entry 5"),
        ("ozawa2014_fingers_printed.csv", '""-1"",""-1"",""-1""', '""-1"",""2q"",""-1""', "column 'matrix', entry 5"),
        ("ozawa2014_fingers_printed.csv", '""-1"",""-1"",""-1""', '""-1"",-1,""-1""', "column 'matrix', entry 5"),
    ],
)  # fmt: skip
def test_malformed_matrix_cells_are_refused_on_load(folder, name, old, new, where):
    text = original(name).decode()
    assert old in text
    line = text[: text.index(old)].count("\n") + 1
    message = refused(folder, name, text.replace(old, new, 1).encode())
    assert f"line {line}, {where}" in message, message


@pytest.mark.parametrize(
    "name, old, new, where",
    [
        ("takuma2020_table1.csv", "-9.0,27.6", "-9_0.0,27.6", "column 'fy_n'"),  # Python reads it as -90
        ("takuma2020_table1.csv", "-9.0,27.6", "-9.0,2_7.6", "column 'c1_mm'"),
        ("takuma2020_table1.csv", "-9.0,27.6", "-9.0, 27.6", "column 'c1_mm'"),
        ("takuma2020_table1.csv", "-9.0,27.6", "-9.0,٢٧.6", "column 'c1_mm'"),
        ("takuma2020_table1.csv", "-9.0,27.6", "-9.0,0.0276", "column 'c1_mm'"),  # metres in a column of mm
        ("takuma2020_table3.csv", "1,0.25", "+0x1,0.25", "column 'number'"),
        ("takuma2020_parameters.csv", "l4,0.03,m", "l4,30,m", "column 'value'"),  # mm in a file of metres
        ("takuma2020_parameters.csv", "l1,0.135,m", "l1,-0.135,m", "column 'value'"),
        ("takuma2020_parameters.csv", "tension,10.0,N", "tension,1e6,N", "column 'value'"),
        ("takuma2020_parameters.csv", "jump_theta1,1.07,rad", "jump_theta1,61.3,rad", "column 'value'"),  # degrees
        ("takuma2020_parameters.csv", "p0_x,-0.04,m", "p0_x,-40,m", "column 'value'"),
        ("takuma2020_parameters.csv", "l4,0.03,m", "l4,0.03,m\nl4,0.03,m", "column 'name'"),
        ("takuma2020_parameters.csv", "l4,0.03,m", "l5,0.03,m", "column 'name'"),
        ("ozawa2014_finger_parameters.csv", "r,0.0045,m", "r,4.5,m", "column 'value'"),
        ("ozawa2014_finger_parameters.csv", "r,0.0045,m", "r,0.0045,mm", "column 'unit'"),
        ("ozawa2014_finger_parameters.csv", "R,0.007,m", "r,0.007,m", "column 'name'"),  # r twice: named at the repeat
        ("ozawa2014_table5.csv", "full,CF,TDM,Salisbury (Stanford/JPL hand),13", "full,CF,TDM,Salisbury\x00,13", "column"),
    ],
)
def test_numbers_units_and_ranges_are_refused_with_file_line_and_column(folder, name, old, new, where):
    text = original(name).decode()
    assert old in text
    line = text[: text.index(old)].count("\n") + 1 + new.count("\n")  # a repeated row is named at its repeat
    message = refused(folder, name, text.replace(old, new, 1).encode())
    assert f"line {line}, {where}" in message, message


# ------------------------------------------------------------------ generated corruptions


junk_text = st.text(st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=12)
corruption = st.one_of(
    st.tuples(st.just("insert text"), junk_text),
    st.tuples(st.just("insert bytes"), st.binary(min_size=1, max_size=4)),
    st.tuples(st.just("replace line"), junk_text),
    st.tuples(st.just("duplicate line"), st.just("")),
    st.tuples(st.just("delete line"), st.just("")),
    st.tuples(st.just("insert text"), st.sampled_from(["\x00", "\ufeff", "\u2028", "\r", '"', ",", "#", "# paper: x",
                                                       "1_0", "nan", "1e400", "[[", "]]", "\\"])),
)  # fmt: skip


@FUZZ
@given(st.sampled_from(FILES), st.integers(0, 40), st.integers(0, 200), corruption)
def test_a_corrupted_file_loads_correctly_or_is_refused_naming_it(folder, name, line, column, change):
    ROBUSTNESS_COUNTS["data files: every loader, corrupted"] += 1
    kind, payload = change
    lines = original(name).split(b"\n")
    index = min(line, len(lines) - 1)
    target = lines[index]
    position = min(column, len(target))
    if kind == "insert text":
        lines[index] = target[:position] + payload.encode() + target[position:]
    elif kind == "insert bytes":
        lines[index] = target[:position] + payload + target[position:]
    elif kind == "replace line":
        lines[index] = payload.encode()
    elif kind == "duplicate line":
        lines.insert(index, target)
    else:
        del lines[index]
    (folder / name).write_bytes(b"\n".join(lines))
    try:
        frame = load_everything(folder, name)
    except DataFileError as exc:
        message = str(exc)
        assert message.startswith(str(folder / name)), message
        assert "Traceback" not in message
        return
    finally:
        shutil.copy(DATA_DIR / name, folder / name)
    # Loaded: every number finite and inside its column's range.
    for column_name, column in PAPERS[name].SCHEMAS[name].items():
        if column.kind in (float, int):
            values = frame[column_name].to_numpy(dtype=float)
            values = values[~np.isnan(values)] if column.optional else values
            assert np.all(np.isfinite(values)) and np.all((column.low <= values) & (values <= column.high))


PLAIN_NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
cell_text = st.one_of(
    junk_text,
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(-200, 200).map(lambda x: f"{x:.3g}"),
    st.integers(-10**6, 10**6).map(str),
    st.sampled_from(["-9_0.0", "1_000", " 1.0", "1.0 ", "+1", "1.", ".5", "1e3", "1E-3", "0x10", "١", "Infinity", "-0"]),
)


@FUZZ
@given(st.sampled_from(["takuma2020_table1.csv", "takuma2020_table3.csv", "takuma2020_jumps.csv"]), st.integers(0, 30),
       st.integers(0, 11), cell_text)  # fmt: skip
def test_a_numeric_cell_is_read_exactly_when_it_is_a_plain_number_in_range(folder, name, row, col, text):
    schema = PAPERS[name].SCHEMAS[name]
    column_name = list(schema)[min(col, len(schema) - 1)]
    column = schema[column_name]
    if column.kind not in (float, int) or any(c in text for c in ',"\n\r'):
        return
    ROBUSTNESS_COUNTS["data files: numeric cells"] += 1
    lines = original(name).decode().split("\n")
    first = data_line(name)
    line = first + min(row, len([x for x in lines[first - 1 :] if x]) - 1)
    cells = lines[line - 1].split(",")
    cells[list(schema).index(column_name)] = text
    lines[line - 1] = ",".join(cells)
    plain = (re.fullmatch(r"[+-]?[0-9]{1,18}", text) if column.kind is int else PLAIN_NUMBER.fullmatch(text)) is not None
    acceptable = (
        (plain and math.isfinite(float(text)) and column.low <= float(text) <= column.high)
        or (text.strip() == "" and column.optional)
    )
    (folder / name).write_text("\n".join(lines), encoding="utf-8")
    try:
        if acceptable:
            frame = PAPERS[name].read(folder / name)
            read = frame[column_name].iloc[line - first]
            assert (math.isnan(read) and column.optional) if text.strip() == "" else read == column.kind(text)
        else:
            # Named by its column, or (a control character, found before the cells are split) by its position.
            with pytest.raises(DataFileError, match=rf"line {line}, column ('{column_name}'|\d+)"):
                PAPERS[name].read(folder / name)
    finally:
        shutil.copy(DATA_DIR / name, folder / name)


json_value = st.recursive(
    st.one_of(st.integers(-12, 12), st.floats(allow_nan=False, allow_infinity=False), st.booleans(), st.text(max_size=2),
              st.none(), st.just(10**30)),
    lambda children: st.lists(children, max_size=4),
    max_leaves=12,
)  # fmt: skip


def is_matrix(value, low, high) -> bool:
    """The independent check of a matrix cell: a non-empty rectangular list of non-empty
    rows of numbers (not booleans) inside [low, high]."""
    if not isinstance(value, list) or not value or not all(isinstance(r, list) and r for r in value):
        return False
    if len({len(r) for r in value}) != 1:
        return False
    entries = [v for r in value for v in r]
    return all(type(v) in (int, float) and low <= v <= high for v in entries)


@FUZZ
@given(json_value, st.integers(0, 20))
def test_a_matrix_cell_is_read_exactly_when_it_is_a_matrix_in_range(folder, value, row):
    ROBUSTNESS_COUNTS["data files: matrix cells"] += 1
    name = "ozawa2014_tables_printed.csv"
    column = ozawa_data.SCHEMAS[name]["matrix"]
    assert isinstance(column.kind, Numbers)
    text = json.dumps(value)
    lines = original(name).decode().split("\n")
    first = data_line(name)
    line = first + row
    head, _, rest = lines[line - 1].partition(',"')
    _, _, tail = rest.partition('",')
    lines[line - 1] = f'{head},"{text.replace(chr(34), chr(34) * 2)}",{tail}'
    (folder / name).write_text("\n".join(lines), encoding="utf-8")
    try:
        if is_matrix(value, column.low, column.high):
            frame = ozawa_data.read(folder / name)
            assert json.loads(frame["matrix"].iloc[row]) == value
            ozawa_data.ozawa_printed_tables()
        else:
            with pytest.raises(DataFileError, match=rf"line {line}, column ('matrix'|\d+)"):
                ozawa_data.read(folder / name)
    finally:
        shutil.copy(DATA_DIR / name, folder / name)


#: A TOML value of any type and magnitude where a robot file holds a number, as TOML text.
toml_scalar = st.one_of(
    st.integers().map(str),
    st.integers(10**300, 10**600).map(lambda n: str(n * (-1) ** n)),
    st.floats().map(repr),
    st.booleans().map(lambda b: "true" if b else "false"),
    st.text(max_size=4).map(json.dumps),
    st.sampled_from(["1" + "0" * 5000, "-" + "9" * 4301, "1" + "_0" * 4400, "0x" + "f" * 400, "0o7", "1_000", "1e400",
                     "-1e-400", "+inf", "-nan", "[" * 100_000 + "]" * 100_000, "{}", "{a = 1}", "1979-05-27"]),
)  # fmt: skip
toml_value = st.recursive(toml_scalar, lambda children: st.lists(children, max_size=3).map(lambda v: f"[{', '.join(v)}]"),
                          max_leaves=5)  # fmt: skip
ROBOT_NUMBER = re.compile(r"^(tension|length|mass|reach|p0|pn|design|reference|joint_radius|link_width|sole_thickness"
                          r"|friction) = ", re.MULTILINE)  # fmt: skip


@FUZZ
@given(st.integers(0, 100), toml_value)
def test_a_robot_file_with_any_value_for_a_number_loads_or_is_refused_naming_it(tmp_path_factory, which, value):
    from repro.common.validate import MAX_JOINT_ANGLE
    from repro.takuma.leg.model import MAX_LENGTH, MAX_TENSION
    from repro.takuma.leg.robotfile import load_robot
    from repro.takuma.paper.monopod import monopod_toml

    ROBUSTNESS_COUNTS["robot files: any value for a number"] += 1
    text = monopod_toml()
    numbers = list(ROBOT_NUMBER.finditer(text))
    match = numbers[which % len(numbers)]
    end = text.index("\n", match.end())
    path = tmp_path_factory.mktemp("robot") / "robot.toml"
    path.write_text(text[: match.end()] + value + text[end:])
    try:
        robot = load_robot(path)
    except DataFileError as exc:
        message = str(exc)
        assert message.startswith(f"{path}: ") and "\n" not in message and len(message) < 400, message
        return
    chain = robot.chain
    assert 0 < chain.tension <= MAX_TENSION
    assert all(0 < v <= MAX_LENGTH for v in chain.lengths)
    assert all(abs(v) <= MAX_LENGTH for v in (*chain.p0_k, *chain.pn_k, *chain.reaches))
    assert all(abs(v) <= MAX_JOINT_ANGLE for v in (*chain.posture, *chain.reference))
