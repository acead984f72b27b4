"""Loading and validating the papers' numbers from ``data/``.

Every file is a CSV whose first lines are ``# key: value`` provenance comments
(``paper``, ``source``, ``page``), followed by a header whose column names end in
their unit (``_m``, ``_mm``, ``_n``, ``_rad``, ``_pct``) unless the column is a
label or a count.  Each file has a schema here; a file that breaks it raises
:class:`repro.errors.DataFileError` naming the file, the line and the column.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from repro.errors import DataFileError
from repro.monopod import MonopodParameters

#: The repository's ``data/`` folder (the package is installed in editable mode).
DATA_DIR = Path(__file__).resolve().parents[2] / "data"

PROVENANCE_KEYS = ("paper", "source", "page")


@dataclass(frozen=True)
class Column:
    """One column of a schema: its type (``float``, ``int``, ``str``), its range, and
    whether a cell may be left empty (read as NaN)."""

    kind: type = float
    low: float = -math.inf
    high: float = math.inf
    optional: bool = False


SCHEMAS: dict[str, dict[str, Column]] = {
    "takuma2020_parameters.csv": {"name": Column(str), "value": Column(float), "unit": Column(str)},
    "takuma2020_table1.csv": {
        "fy_n": Column(float, -100, 0),
        "c1_mm": Column(float, 0, 1000),
        "c2_mm": Column(float, 0, 1000),
        "c3_mm": Column(float, 0, 1000),
    },
    "takuma2020_table2.csv": {
        "desired_fy_n": Column(float, -100, 0),
        "xk_m": Column(float, -1, 1),
        "yk_m": Column(float, -1, 1),
        "xh_m": Column(float, -1, 1),
        "yh_m": Column(float, -1, 1),
        "measured_fy_n": Column(float, -100, 0),
        "fy_rel_error_pct": Column(float, 0, 100),
    },
    "takuma2020_table3.csv": {
        "number": Column(int, 1, 100),
        "desired_fx_n": Column(float, -100, 100),
        "desired_fy_n": Column(float, -100, 0),
        "xi_rad": Column(float, -math.pi, math.pi),
        "xk_m": Column(float, -1, 1),
        "yk_m": Column(float, -1, 1),
        "xh_m": Column(float, -1, 1),
        "yh_m": Column(float, -1, 1),
        "measured_fx_n": Column(float, -100, 100),
        "fx_rel_error_pct": Column(float, 0, 100),
        "measured_fy_n": Column(float, -100, 0),
        "fy_rel_error_pct": Column(float, 0, 100),
    },
    "takuma2020_fig6.csv": {"panel": Column(str), "fy_n": Column(float, -100, 0)},
    "ozawa2014_tables_printed.csv": {
        "table": Column(str),
        "mechanism": Column(str),
        "block": Column(str),
        "matrix": Column(str),
        "bias_force": Column(str),
        "joints": Column(int, 1, 10),
        "rank_j": Column(int, 0, 10),
        "rank_a": Column(int, 0, 10),
    },
    "ozawa2014_tables_reconstructed.csv": {
        "mechanism": Column(str),
        "matrix": Column(str),
        "active_rows": Column(str),
        "bias_force": Column(str),
        "edits": Column(int, 1, 10),
        "alternatives": Column(int, 1, 1000),
        "confidence": Column(str),
    },
    "ozawa2014_finger_parameters.csv": {"name": Column(str), "value": Column(float, 0, 1), "unit": Column(str)},
    "ozawa2014_fingers_printed.csv": {
        "equation": Column(str),
        "design": Column(str),
        "part": Column(str),
        "matrix": Column(str),
    },
    "ozawa2014_table5.csv": {
        "actuation": Column(str),
        "class": Column(str),
        "drive": Column(str),
        "finger": Column(str),
        "reference": Column(int, 1, 100),
    },
    "takuma2020_jumps.csv": {
        "trial": Column(str),
        "designed": Column(int, 0, 1),
        "desired_fy_n": Column(float, -100, 0, optional=True),
        "xk_m": Column(float, -1, 1),
        "yk_m": Column(float, -1, 1),
        "xh_m": Column(float, -1, 1),
        "yh_m": Column(float, -1, 1),
        "knee_path_mm": Column(float, 0, 1000),
    },
}

#: Units of the named parameters in ``takuma2020_parameters.csv``.
PARAMETER_UNITS = {
    **{f"l{i}": "m" for i in range(1, 5)},
    "tension": "N",
    **{f"jump_theta{i}": "rad" for i in range(1, 4)},
    **{f"reference_theta{i}": "rad" for i in range(1, 4)},
    "p0_x": "m",
    "p0_y": "m",
    "p3_x": "m",
    "p3_y": "m",
}


def _parse(text: str, column: Column, where: str) -> object:
    if text.strip() == "":
        if column.optional:
            return math.nan
        raise DataFileError(f"{where}: empty cell")
    if column.kind is str:
        return text.strip()
    try:
        value = column.kind(text)
    except ValueError as exc:
        raise DataFileError(f"{where}: {text!r} is not a valid {column.kind.__name__}") from exc
    if not math.isfinite(value):
        raise DataFileError(f"{where}: {text!r} is not finite")
    if not column.low <= value <= column.high:
        raise DataFileError(f"{where}: {value} is outside the range [{column.low}, {column.high}]")
    return value


def read_table(path: Path | str, schema: dict[str, Column] | None = None) -> pd.DataFrame:
    """Read one data file, check it against its schema and return it as a DataFrame.

    The provenance comments are kept in ``frame.attrs["provenance"]``.
    """
    path = Path(path)
    schema = SCHEMAS.get(path.name) if schema is None else schema
    if schema is None:
        raise DataFileError(f"{path}: no schema is known for this file")
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise DataFileError(f"{path}: cannot be read ({exc.strerror})") from exc
    provenance: dict[str, str] = {}
    body_start = 0
    for number, line in enumerate(lines, start=1):
        if not line.startswith("#"):
            body_start = number - 1
            break
        key, sep, value = line[1:].partition(":")
        if not sep:
            raise DataFileError(f"{path}, line {number}: a comment line must read '# key: value'")
        provenance[key.strip()] = value.strip()
    else:
        raise DataFileError(f"{path}: no header line after the comments")
    missing = [key for key in PROVENANCE_KEYS if key not in provenance]
    if missing:
        raise DataFileError(f"{path}: provenance comment(s) missing: {', '.join(missing)}")
    rows = list(csv.reader(lines[body_start:]))
    header = rows[0]
    if header != list(schema):
        raise DataFileError(f"{path}, line {body_start + 1}: header {header} differs from the expected {list(schema)}")
    if len(rows) < 2:
        raise DataFileError(f"{path}: no data rows")
    records = []
    for offset, row in enumerate(rows[1:], start=body_start + 2):
        if len(row) != len(header):
            raise DataFileError(f"{path}, line {offset}: {len(row)} cells where the header has {len(header)}")
        records.append(
            [_parse(cell, column, f"{path}, line {offset}, column '{name}'") for cell, (name, column) in zip(row, schema.items())]
        )
    frame = pd.DataFrame(records, columns=header)
    frame.attrs["provenance"] = provenance
    frame.attrs["file"] = path.name
    return frame


def load(name: str) -> pd.DataFrame:
    """Read ``data/<name>`` (e.g. ``"takuma2020_table1.csv"``) with its schema."""
    return read_table(DATA_DIR / name)


def takuma_parameters(path: Path | str | None = None) -> MonopodParameters:
    """The monopod's parameters from ``data/takuma2020_parameters.csv``."""
    path = DATA_DIR / "takuma2020_parameters.csv" if path is None else Path(path)
    frame = read_table(path, SCHEMAS["takuma2020_parameters.csv"])
    names = list(frame["name"])
    for name in PARAMETER_UNITS:
        if names.count(name) != 1:
            raise DataFileError(f"{path}: parameter '{name}' must appear exactly once, found {names.count(name)}")
    unknown = sorted(set(names) - set(PARAMETER_UNITS))
    if unknown:
        raise DataFileError(f"{path}: unknown parameter(s) {unknown}")
    values = {}
    for line, (name, value, unit) in enumerate(frame.itertuples(index=False), start=len(frame.attrs["provenance"]) + 2):
        if unit != PARAMETER_UNITS[name]:
            raise DataFileError(f"{path}, line {line}, column 'unit': '{name}' must be in {PARAMETER_UNITS[name]}, got {unit!r}")
        values[name] = value
    return MonopodParameters(
        lengths=tuple(values[f"l{i}"] for i in range(1, 5)),
        tension=values["tension"],
        jump_posture=tuple(values[f"jump_theta{i}"] for i in range(1, 4)),
        reference_posture=tuple(values[f"reference_theta{i}"] for i in range(1, 4)),
        p0_k=(values["p0_x"], values["p0_y"]),
        p3_k=(values["p3_x"], values["p3_y"]),
    )


def _json_cell(text: str, where: str):
    import json

    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise DataFileError(f"{where}: {text!r} is not valid JSON ({exc.msg})") from exc


def ozawa_printed_tables() -> pd.DataFrame:
    """Tables I–III as printed, with ``matrix`` parsed to a list of rows and
    ``bias_force`` to a list (None for 'none'); checks the shapes are rectangular."""
    frame = load("ozawa2014_tables_printed.csv")
    path = DATA_DIR / "ozawa2014_tables_printed.csv"
    first = len(frame.attrs["provenance"]) + 2
    matrices, biases = [], []
    for line, row in enumerate(frame.itertuples(index=False), start=first):
        matrix = _json_cell(row.matrix, f"{path}, line {line}, column 'matrix'")
        if (
            not (isinstance(matrix, list) and matrix and all(isinstance(r, list) for r in matrix))
            or len({len(r) for r in matrix}) != 1
        ):
            raise DataFileError(f"{path}, line {line}, column 'matrix': not a rectangular list of rows")
        bias = None if row.bias_force == "none" else _json_cell(row.bias_force, f"{path}, line {line}, column 'bias_force'")
        if row.block not in ("J_a", "J_e", "J_a;J_e"):
            raise DataFileError(f"{path}, line {line}, column 'block': {row.block!r} is not J_a, J_e or J_a;J_e")
        matrices.append(matrix)
        biases.append(bias)
    frame["matrix"] = matrices
    frame["bias_force"] = biases
    return frame


def ozawa_finger_radii() -> dict[str, float]:
    """The index finger's pulley radii r and R (m) from data/ozawa2014_finger_parameters.csv."""
    frame = load("ozawa2014_finger_parameters.csv")
    values = dict(zip(frame["name"], frame["value"]))
    if set(values) != {"r", "R"} or set(frame["unit"]) != {"m"}:
        raise DataFileError("ozawa2014_finger_parameters.csv must give r and R in m")
    return values


def _symbolic_entry(text: str, radii: dict[str, float], where: str) -> float:
    import re

    match = re.fullmatch(r"\s*(-?)(\d*\.?\d*)\s*([rR]?)\s*", text)
    if not match or (not match.group(2) and not match.group(3)):
        raise DataFileError(f"{where}: {text!r} is neither a number nor a multiple of r or R")
    sign, number, symbol = match.groups()
    value = float(number) if number else 1.0
    if symbol:
        value *= radii[symbol]
    return -value if sign else value


def ozawa_printed_fingers() -> pd.DataFrame:
    """The printed finger matrices of §VI with r and R replaced by their values (m)."""
    radii = ozawa_finger_radii()
    frame = load("ozawa2014_fingers_printed.csv")
    path = DATA_DIR / "ozawa2014_fingers_printed.csv"
    first = len(frame.attrs["provenance"]) + 2
    matrices = []
    for line, row in enumerate(frame.itertuples(index=False), start=first):
        where = f"{path}, line {line}, column 'matrix'"
        cells = _json_cell(row.matrix, where)
        matrices.append(np.array([[_symbolic_entry(str(c), radii, where) for c in r] for r in cells]))
    frame["matrix"] = matrices
    return frame
