"""Ozawa et al. 2014's numbers from ``data/``: the schemas of its files, Tables I–III
as printed, the matrices of Examples 4.1, 5.1 and 5.2, the index finger's pulley
radii, the printed §VI matrices and the inventory of the paper's items (:func:`inventory`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from repro.common.datafiles import (
    DATA_DIR,
    INVENTORY_SCHEMA,
    SYMBOLIC_TEXT,
    Column,
    Numbers,
    json_cell,
    read_inventory,
    read_known,
)
from repro.common.errors import DataFileError, InvalidInputError
from repro.common.validate import describe

#: Range of a printed matrix entry: the paper's Jacobians and examples print small
#: integers and halves (``|entry|`` ≤ 2, moment arms in units of a pulley radius, or
#: the factor of r or R); ±10 admits any such entry and refuses a misplaced digit.
ENTRY_RANGE = (-10.0, 10.0)

#: Range of a printed bias-force entry: a bias force is positive (Ozawa Prop. 2.1),
#: and the paper's are scaled to small integers (1 and 2).
BIAS_RANGE = (0.0, 100.0)

#: Pulley radii the finger file may give (m): finger pulleys of 0.1 mm to 50 mm
#: (the paper's are 4.5 and 7 mm), so a radius written in mm is refused.
FINGER_RADIUS_RANGE = (1e-4, 0.05)

MATRIX = Column(Numbers(rank=2), *ENTRY_RANGE)
BIAS = Column(Numbers(rank=1, none=True), *BIAS_RANGE)

#: The schema of every file of this paper in ``data/``, by file name.
SCHEMAS: dict[str, dict[str, Column]] = {
    "ozawa2014_tables_printed.csv": {
        "table": Column(str),
        "mechanism": Column(str),
        "block": Column(str),
        "matrix": MATRIX,
        "bias_force": BIAS,
        "joints": Column(int, 1, 10),
        "rank_j": Column(int, 0, 10),
        "rank_a": Column(int, 0, 10),
    },
    "ozawa2014_tables_reconstructed.csv": {
        "mechanism": Column(str),
        "matrix": MATRIX,
        "active_rows": Column(Numbers(rank=1, integer=True), 1, 10),
        "bias_force": BIAS,
        "edits": Column(int, 1, 10),
        "alternatives": Column(int, 1, 1000),
        "confidence": Column(str),
    },
    "ozawa2014_examples_printed.csv": {
        "example": Column(str),
        "equation": Column(str),
        "name": Column(str),
        "matrix": Column(Numbers(rank=None), *ENTRY_RANGE),
    },
    "ozawa2014_finger_parameters.csv": {"name": Column(str), "value": Column(float, *FINGER_RADIUS_RANGE), "unit": Column(str)},
    "ozawa2014_fingers_printed.csv": {
        "equation": Column(str),
        "design": Column(str),
        "part": Column(str),
        "matrix": Column(Numbers(rank=2, symbols="rR"), *ENTRY_RANGE),
    },
    "ozawa2014_table5.csv": {
        "actuation": Column(str),
        "class": Column(str),
        "drive": Column(str),
        "finger": Column(str),
        "reference": Column(int, 1, 100),
    },
    "ozawa2014_inventory.csv": INVENTORY_SCHEMA,
}


def read(path: Path | str) -> pd.DataFrame:
    """Read one of this paper's data files (found by its name in :data:`SCHEMAS`) from ``path``."""
    return read_known(path, SCHEMAS)


def load(name: str) -> pd.DataFrame:
    """Read ``data/<name>`` (e.g. ``"ozawa2014_table5.csv"``) with its schema."""
    if not isinstance(name, str):
        raise InvalidInputError(f"name must be the name of a data file, got {describe(name)}")
    return read(DATA_DIR / name)


def inventory(path: Path | str | None = None) -> pd.DataFrame:
    """Every item of Ozawa et al. 2014 (figures, tables, equations, definitions, propositions,
    examples, claims) with the status entry that covers it or the reason it has none:
    ``data/ozawa2014_inventory.csv`` (or ``path``), checked by
    :func:`repro.common.datafiles.read_inventory` (ids ``O-…``)."""
    return read_inventory(DATA_DIR / "ozawa2014_inventory.csv" if path is None else path, "O-")


def ozawa_printed_tables() -> pd.DataFrame:
    """Tables I–III as printed, with ``matrix`` parsed to a list of rows and
    ``bias_force`` to a list (None for 'none'); checks the shapes are rectangular."""
    frame = load("ozawa2014_tables_printed.csv")
    path = DATA_DIR / "ozawa2014_tables_printed.csv"
    matrices, biases = [], []
    for line, row in zip(frame.attrs["lines"], frame.itertuples(index=False)):
        matrix = json_cell(row.matrix, f"{path}, line {line}, column 'matrix'")
        if (
            not (isinstance(matrix, list) and matrix and all(isinstance(r, list) for r in matrix))
            or len({len(r) for r in matrix}) != 1
        ):
            raise DataFileError(f"{path}, line {line}, column 'matrix': not a rectangular list of rows")
        bias = None if row.bias_force == "none" else json_cell(row.bias_force, f"{path}, line {line}, column 'bias_force'")
        if row.block not in ("J_a", "J_e", "J_a;J_e"):
            raise DataFileError(f"{path}, line {line}, column 'block': {row.block!r} is not J_a, J_e or J_a;J_e")
        matrices.append(matrix)
        biases.append(bias)
    frame["matrix"] = matrices
    frame["bias_force"] = biases
    return frame


def ozawa_printed_examples() -> dict[tuple[str, str], np.ndarray]:
    """The printed matrices and vectors of Examples 4.1, 5.1 and 5.2 (Ozawa Eqs. (23), (30), (37) and
    the unnumbered W̄_k and J_jk of Ex. 5.2), keyed by (example, name), e.g. ``("5.1", "J1")``."""
    frame = load("ozawa2014_examples_printed.csv")
    path = DATA_DIR / "ozawa2014_examples_printed.csv"
    out = {}
    for line, row in zip(frame.attrs["lines"], frame.itertuples(index=False)):
        where = f"{path}, line {line}, column 'matrix'"
        cells = json_cell(row.matrix, where)
        if not (_numbers(cells) or (isinstance(cells, list) and all(map(_numbers, cells)) and len({len(r) for r in cells}) == 1)):
            raise DataFileError(f"{where}: neither a list of numbers nor a rectangular list of rows of numbers")
        key = (row.example, row.name)
        if key in out:
            raise DataFileError(f"{path}, line {line}: example {row.example} has two entries {row.name!r}")
        out[key] = np.array(cells, dtype=float)
    return out


def _numbers(values) -> bool:
    """Whether a parsed JSON cell is a non-empty list of numbers."""
    return (
        isinstance(values, list) and bool(values) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
    )


def ozawa_finger_radii() -> dict[str, float]:
    """The index finger's pulley radii r and R (m) from data/ozawa2014_finger_parameters.csv."""
    frame = load("ozawa2014_finger_parameters.csv")
    path = DATA_DIR / "ozawa2014_finger_parameters.csv"
    values: dict[str, float] = {}
    for line, (name, value, unit) in zip(frame.attrs["lines"], frame.itertuples(index=False)):
        if name not in ("r", "R"):
            raise DataFileError(f"{path}, line {line}, column 'name': {name!r} is not r or R")
        if name in values:
            raise DataFileError(f"{path}, line {line}, column 'name': {name!r} is given twice")
        if unit != "m":
            raise DataFileError(f"{path}, line {line}, column 'unit': {name!r} must be in m, got {unit!r}")
        values[name] = value
    if set(values) != {"r", "R"}:
        raise DataFileError(f"{path}: must give both r and R (in m), got {sorted(values)}")
    return values


def _symbolic_entry(text: str, radii: dict[str, float], where: str) -> float:
    match = SYMBOLIC_TEXT.fullmatch(text)
    if not match or (not match.group(2) and not match.group(3)) or match.group(3) not in ("", "r", "R"):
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
    matrices = []
    for line, row in zip(frame.attrs["lines"], frame.itertuples(index=False)):
        where = f"{path}, line {line}, column 'matrix'"
        cells = json_cell(row.matrix, where)
        matrices.append(np.array([[_symbolic_entry(str(c), radii, where) for c in r] for r in cells]))
    frame["matrix"] = matrices
    return frame
