"""Loading and validating the papers' numbers from ``data/``.

Every file is a CSV whose first lines are ``# key: value`` provenance comments
(``paper``, ``source``, ``page``), followed by a header whose column names end in
their unit (``_m``, ``_mm``, ``_n``, ``_rad``, ``_pct``) unless the column is a
label or a count.  Each paper's ``data`` module holds the schemas of its files
(:data:`repro.takuma.data.SCHEMAS`, :data:`repro.ozawa.data.SCHEMAS`); a file that
breaks its schema raises :class:`repro.common.errors.DataFileError` naming the
file, the line and the column.
"""

from __future__ import annotations

import csv
import json
import math
import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from repro.common.errors import DataFileError, InvalidInputError
from repro.common.validate import as_path, describe

#: The repository's top folder: the package is installed in editable mode from
#: ``src/repro``, and ``data/``, ``figures/`` and ``.cache/`` sit beside ``src/``.
REPOSITORY = Path(__file__).resolve().parents[3]

#: The repository's ``data/`` folder.
DATA_DIR = REPOSITORY / "data"

PROVENANCE_KEYS = ("paper", "source", "page")

#: Largest file read, a data file or a robot description file (bytes): each of them is a
#: few kilobytes; the bound keeps a wrong path (a log, a disk image) from being read whole.
MAX_FILE_BYTES = 2**20

#: A number as a data file may write it: decimal digits with an optional sign, point
#: and exponent (``-9.0``, ``0.5``, ``2.7e-3``).  Python's ``float`` would also take
#: ``-9_0.0`` (as −90), ``1_000``, spaces, other scripts' digits and ``nan``.
FLOAT_TEXT = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")

#: A whole number as a data file may write it.
INT_TEXT = re.compile(r"[+-]?[0-9]{1,18}")

#: A symbolic entry of a printed matrix: an optional sign and factor and an optional
#: symbol letter (``-2r``, ``R``, ``0.5``); see :class:`Numbers`.
SYMBOLIC_TEXT = re.compile(r"(-?)((?:[0-9]+(?:\.[0-9]+)?|\.[0-9]+)?)([A-Za-z]?)")

#: Characters a data file may not contain: control characters other than the tab,
#: and the separators that Python's ``splitlines`` would take for line ends.
FORBIDDEN = re.compile("[\x00-\x08\x0b-\x1f\x7f\x85\u2028\u2029]")


@dataclass(frozen=True)
class Numbers:
    """The cell kind of numbers written as JSON (``Column(Numbers(...))``): a vector
    ``[1, 2]`` (``rank=1``), a matrix, a non-empty rectangular list of non-empty rows
    (``rank=2``), or either (``rank=None``).  ``none``: the cell may read ``none``
    instead; ``integer``: every entry is a whole number; ``symbols``: the entries are
    JSON strings, a number optionally times one of these letters (``"-2r"``, ``"R"``).
    The column's range applies to every entry (for a symbolic one, to its factor).
    The cell is checked and kept as its text."""

    rank: int | None = 2
    none: bool = False
    integer: bool = False
    symbols: str = ""


@dataclass(frozen=True)
class Column:
    """One column of a schema: its type (``float``, ``int``, ``str``, or a
    :class:`Numbers` cell), its range, and whether a cell may be left empty (read as NaN)."""

    kind: type | Numbers = float
    low: float = -math.inf
    high: float = math.inf
    optional: bool = False


def _short(text: str, limit: int = 40) -> str:
    return repr(text if len(text) <= limit else text[: limit - 1] + "…")


def _parse(text: str, column: Column, where: str) -> object:
    if text.strip() == "":
        if column.optional:
            return math.nan
        raise DataFileError(f"{where}: empty cell")
    if column.kind is str:
        return text.strip()
    if isinstance(column.kind, Numbers):
        _check_numbers(text, column, where)
        return text
    pattern = FLOAT_TEXT if column.kind is float else INT_TEXT
    if re.fullmatch(r"[+-]?(?:nan|inf|infinity)", text, re.IGNORECASE):
        raise DataFileError(f"{where}: {_short(text)} is not finite")
    if not pattern.fullmatch(text):
        raise DataFileError(
            f"{where}: {_short(text)} is not a valid {column.kind.__name__} "
            "(write decimal digits with an optional sign, point and exponent, e.g. -9.0)"
        )
    value = column.kind(text)
    if not math.isfinite(value):
        raise DataFileError(f"{where}: {_short(text)} is not finite")
    if not column.low <= value <= column.high:
        raise DataFileError(f"{where}: {value} is outside the range [{column.low}, {column.high}]")
    return value


def _strict_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{text} is too large for a float")
    return value


def _strict_int(text: str) -> int:
    if len(text.lstrip("-")) > 18:
        raise ValueError(f"the integer {text[:20]}… has {len(text.lstrip('-'))} digits")
    return int(text)


def _refuse_constant(name: str):
    raise ValueError(f"{name} is not a number")


def strict_json(text: str):
    """``text`` parsed as JSON, stricter than ``json.loads``: ``NaN``, ``Infinity``, numbers
    too large for a float and integers of more than 18 digits raise ``ValueError``; malformed
    JSON raises ``json.JSONDecodeError`` (a ``ValueError`` too) and nesting deeper than Python
    can parse ``RecursionError``.  The one JSON parser of the data files (:func:`json_cell`) and
    of the command line's matrices; each turns these errors into its own messages."""
    return json.loads(text, parse_float=_strict_float, parse_int=_strict_int, parse_constant=_refuse_constant)


def json_cell(text: str, where: str):
    """The JSON of one cell (:func:`strict_json`), or :class:`~repro.common.errors.DataFileError`
    at ``where``."""
    try:
        return strict_json(text)
    except json.JSONDecodeError as exc:
        raise DataFileError(f"{where}: {_short(text)} is not valid JSON ({exc.msg}, at character {exc.pos + 1})") from exc
    except RecursionError as exc:
        raise DataFileError(f"{where}: {_short(text)} is nested too deeply") from exc
    except ValueError as exc:
        raise DataFileError(f"{where}: {_short(text)} holds an invalid number ({exc})") from exc


def _check_numbers(text: str, column: Column, where: str) -> None:
    """Check one :class:`Numbers` cell (its JSON, shape and entries) or raise at ``where``."""
    kind: Numbers = column.kind
    if kind.none and text == "none":
        return
    value = json_cell(text, where)
    shapes = {
        1: "not a list of numbers",
        2: "not a rectangular list of rows of numbers",
        None: "neither a list of numbers nor a rectangular list of rows of numbers",
    }
    wanted = shapes[kind.rank] + (" (nor 'none')" if kind.none else "")
    is_vector = isinstance(value, list) and bool(value) and not any(isinstance(v, list) for v in value)
    is_matrix = (
        isinstance(value, list)
        and bool(value)
        and all(isinstance(row, list) and row and not any(isinstance(v, list) for v in row) for row in value)
        and len({len(row) for row in value}) == 1
    )
    if not ((kind.rank in (1, None) and is_vector) or (kind.rank in (2, None) and is_matrix)):
        raise DataFileError(f"{where}: {wanted}, got {_short(text)}")
    entries = value if is_vector else [v for row in value for v in row]
    for position, entry in enumerate(entries, start=1):
        factor = _entry_factor(entry, kind, f"{where}, entry {position}")
        if kind.integer and factor != round(factor):
            raise DataFileError(f"{where}, entry {position}: {entry!r} is not a whole number")
        if not column.low <= factor <= column.high:
            raise DataFileError(f"{where}, entry {position}: {entry!r} is outside the range [{column.low}, {column.high}]")


def _entry_factor(entry, kind: Numbers, where: str) -> float:
    """The number of one entry (for a symbolic one, its factor)."""
    if kind.symbols:
        match = SYMBOLIC_TEXT.fullmatch(entry) if isinstance(entry, str) else None
        if not match or not (match.group(2) or match.group(3)) or (match.group(3) and match.group(3) not in kind.symbols):
            raise DataFileError(
                f"{where}: {entry!r} is neither a number nor a multiple of {' or '.join(kind.symbols)} (a JSON string)"
            )
        sign, number, _ = match.groups()
        return -float(number or 1.0) if sign else float(number or 1.0)
    if isinstance(entry, bool) or not isinstance(entry, (int, float)):
        raise DataFileError(f"{where}: {entry!r} is not a number")
    return float(entry)


def read_regular_file(path: Path) -> bytes:
    """The bytes of ``path`` if it is a regular file of at most :data:`MAX_FILE_BYTES`, or
    :class:`~repro.common.errors.DataFileError`; a FIFO, a device or a folder is refused at
    once.  An OS error (no such file, no permission) is left to the caller to word."""
    # Not blocking: opening a FIFO for reading would wait for a writer, maybe forever.
    # (Systems without O_NONBLOCK have no FIFOs.)
    descriptor = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    if not stat.S_ISREG(os.fstat(descriptor).st_mode):
        os.close(descriptor)
        raise DataFileError(f"{path}: not a regular file (files are read only from a file, not from a folder, FIFO "
                            "or device)")  # fmt: skip
    with os.fdopen(descriptor, "rb") as file:
        # One byte past the bound rather than trust the size: a file of /proc says 0.
        data = file.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        raise DataFileError(f"{path}: more than {MAX_FILE_BYTES} bytes, larger than any data or robot file "
                            "(repro.common.datafiles.MAX_FILE_BYTES)")  # fmt: skip
    return data


def _text(path: Path) -> str:
    """The file as text: UTF-8 without a byte-order mark and without control characters,
    or :class:`~repro.common.errors.DataFileError` naming the line and column of the fault."""
    try:
        raw = read_regular_file(path)
    except OSError as exc:
        raise DataFileError(f"{path}: cannot be read ({exc.strerror or exc})") from exc
    for mark, encoding in ((b"\xef\xbb\xbf", "UTF-8"), (b"\xff\xfe", "UTF-16"), (b"\xfe\xff", "UTF-16")):
        if raw.startswith(mark):
            raise DataFileError(
                f"{path}, line 1, column 1: the file starts with a {encoding} byte-order mark; save it as UTF-8 without one"
            )
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        line_start = raw.rfind(b"\n", 0, exc.start) + 1
        column = len(raw[line_start : exc.start].decode("utf-8")) + 1
        raise DataFileError(
            f"{path}, line {line}, column {column}: byte 0x{raw[exc.start]:02x} is not valid UTF-8 (the file must be UTF-8)"
        ) from exc
    bad = FORBIDDEN.search(text.replace("\r\n", "\n"))
    if bad:
        before = text.replace("\r\n", "\n")[: bad.start()]
        line, column = before.count("\n") + 1, bad.start() - (before.rfind("\n") + 1) + 1
        raise DataFileError(f"{path}, line {line}, column {column}: control character U+{ord(bad.group()):04X} is not allowed")
    return text.replace("\r\n", "\n")


def read_table(path: Path | str, schema: dict[str, Column]) -> pd.DataFrame:
    """Read one data file, check it against ``schema`` (column name → :class:`Column`)
    and return it as a DataFrame.

    Every fault is refused before anything is computed from the file, with the file,
    the line and the column: an encoding other than UTF-8 or a byte-order mark, a
    control character, a malformed or repeated provenance comment, a wrong header, a
    row with too few or too many cells, a number that is not written in plain decimal
    notation (``-9_0.0``, ``nan``), a value out of its column's range, a malformed
    JSON cell.  The provenance comments are kept in ``frame.attrs["provenance"]`` and
    the line of every row in ``frame.attrs["lines"]``.
    """
    path = as_path(path, "path")
    lines = _text(path).split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    provenance: dict[str, str] = {}
    seen: dict[str, int] = {}
    body_start = None
    for number, line in enumerate(lines, start=1):
        if not line.startswith("#"):
            body_start = number - 1
            break
        key, sep, value = line[1:].partition(":")
        key = key.strip()
        if not sep or not key:
            raise DataFileError(f"{path}, line {number}, column 1: a comment line must read '# key: value'")
        if key in seen:
            raise DataFileError(f"{path}, line {number}, column 1: the comment '# {key}:' repeats that of line {seen[key]}")
        seen[key] = number
        provenance[key] = value.strip()
    if body_start is None:
        raise DataFileError(f"{path}: no header line after the comments")
    missing = [key for key in PROVENANCE_KEYS if key not in provenance]
    if missing:
        raise DataFileError(f"{path}, line {body_start + 1}: provenance comment(s) missing: {', '.join(missing)}")
    reader = csv.reader(lines[body_start:], strict=True)
    rows, starts, read = [], [], 0
    try:
        for row in reader:
            rows.append(row)
            starts.append(body_start + read + 1)  # a quoted cell may span lines: the row starts after the last one read
            read = reader.line_num
    except csv.Error as exc:
        raise DataFileError(f"{path}, line {body_start + reader.line_num}: not valid CSV ({exc})") from exc
    header = rows[0]
    if header != list(schema):
        raise DataFileError(f"{path}, line {starts[0]}: header {header} differs from the expected {list(schema)}")
    if len(rows) < 2:
        raise DataFileError(f"{path}: no data rows")
    records, numbers = [], []
    for offset, row in zip(starts[1:], rows[1:]):
        if len(row) != len(header):
            raise DataFileError(f"{path}, line {offset}: {len(row)} cells where the header has {len(header)}")
        records.append(
            [_parse(cell, column, f"{path}, line {offset}, column '{name}'") for cell, (name, column) in zip(row, schema.items())]
        )
        numbers.append(offset)
    frame = pd.DataFrame(records, columns=header)
    frame.attrs["provenance"] = provenance
    frame.attrs["file"] = path.name
    frame.attrs["lines"] = numbers
    return frame


def read_known(path: Path | str, schemas: dict[str, dict[str, Column]]) -> pd.DataFrame:
    """Read a data file with the schema ``schemas`` holds for its file name."""
    path = as_path(path, "path")
    if path.name not in schemas:
        raise DataFileError(f"{path}: no schema is known for this file")
    return read_table(path, schemas[path.name])


#: The kinds of item a row of an inventory (``data/*_inventory.csv``) may be.
INVENTORY_KINDS = ("figure", "table", "equation", "definition", "proposition", "example", "claim")

#: The columns of an inventory: the item (a stable ``id``, its ``kind``, its ``place`` in the
#: paper, a short ``statement`` quoting it) and either the ``entry``, the exact item of the
#: status entry that covers it (:mod:`repro.takuma.report.status`, :mod:`repro.ozawa.report.status`,
#: :mod:`repro.status`), or the ``reason`` it has none.  The schema of both papers' files.
INVENTORY_SCHEMA = {
    "id": Column(str),
    "kind": Column(str),
    "place": Column(str),
    "statement": Column(str),
    "entry": Column(str, optional=True),
    "reason": Column(str, optional=True),
}

#: An inventory id: a letter, then letters, digits, dots and hyphens (``T-eq2``, ``O-prop2.1``).
INVENTORY_ID = re.compile(r"[A-Za-z][A-Za-z0-9.-]*")


def read_inventory(path: Path | str, prefix: str) -> pd.DataFrame:
    """Read the inventory of one paper (:data:`INVENTORY_SCHEMA`) and check its rows: each id
    is unique, written as :data:`INVENTORY_ID` and starts with ``prefix`` (``"T-"``, ``"O-"``),
    each kind is one of :data:`INVENTORY_KINDS`, and each row gives an ``entry`` or a
    ``reason`` (or both).  A row that breaks one raises
    :class:`~repro.common.errors.DataFileError` naming the file, the line and the column.
    An empty ``entry`` or ``reason`` is returned as ``""``."""
    if not isinstance(prefix, str) or not prefix:
        raise InvalidInputError(f"prefix must be a non-empty text, got {describe(prefix)}")
    frame = read_table(path, INVENTORY_SCHEMA)
    path = as_path(path, "path")
    for column in ("entry", "reason"):
        frame[column] = ["" if isinstance(value, float) else value for value in frame[column]]
    first: dict[str, int] = {}
    for line, row in zip(frame.attrs["lines"], frame.itertuples(index=False)):
        where = f"{path}, line {line}"
        if not INVENTORY_ID.fullmatch(row.id) or not row.id.startswith(prefix):
            raise DataFileError(f"{where}, column 'id': {_short(row.id)} is not an id starting with {prefix!r} "
                                "(letters, digits, dots and hyphens)")  # fmt: skip
        if row.id in first:
            raise DataFileError(f"{where}, column 'id': {row.id!r} repeats the id of line {first[row.id]}")
        first[row.id] = line
        if row.kind not in INVENTORY_KINDS:
            raise DataFileError(f"{where}, column 'kind': {_short(row.kind)} is not one of {', '.join(INVENTORY_KINDS)}")
        if not row.entry and not row.reason:
            raise DataFileError(f"{where}: {row.id} has neither an 'entry' nor a 'reason': name the status entry that "
                                "covers the item, or say why none does")  # fmt: skip
    return frame
