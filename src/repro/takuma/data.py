"""Takuma 2020's numbers from ``data/``: the schemas of its files, the monopod's
parameters (:func:`takuma_parameters`, the single source of every length, angle,
anchor and the tension) and the inventory of the paper's items (:func:`inventory`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import pandas as pd

from repro.common.datafiles import DATA_DIR, INVENTORY_SCHEMA, Column, read_inventory, read_known, read_table
from repro.common.errors import DataFileError, InvalidInputError
from repro.common.validate import MAX_JOINT_ANGLE, as_path, describe
from repro.takuma.leg.model import MAX_LENGTH, MAX_TENSION, MIN_TENSION, MonopodParameters

#: The schema of every file of this paper in ``data/``, by file name.
SCHEMAS: dict[str, dict[str, Column]] = {
    "takuma2020_parameters.csv": {"name": Column(str), "value": Column(float), "unit": Column(str)},
    "takuma2020_table1.csv": {
        # The radii are printed to 0.1 mm, so none is smaller (a radius in m would be).
        "fy_n": Column(float, -100, 0),
        "c1_mm": Column(float, 0.1, 1000),
        "c2_mm": Column(float, 0.1, 1000),
        "c3_mm": Column(float, 0.1, 1000),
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
    "takuma2020_jumps.csv": {
        "trial": Column(str),
        "designed": Column(int, 0, 1),
        "desired_fy_n": Column(float, -100, 0, optional=True),
        "xk_m": Column(float, -1, 1),
        "yk_m": Column(float, -1, 1),
        "xh_m": Column(float, -1, 1),
        "yh_m": Column(float, -1, 1),
        "knee_path_mm": Column(float, 0.1, 1000),  # read off Fig. 7 to 0.1 mm: a value in m is refused
    },
    "takuma2020_inventory.csv": INVENTORY_SCHEMA,
}


def read(path: Path | str) -> pd.DataFrame:
    """Read one of this paper's data files (found by its name in :data:`SCHEMAS`) from ``path``."""
    return read_known(path, SCHEMAS)


def load(name: str) -> pd.DataFrame:
    """Read ``data/<name>`` (e.g. ``"takuma2020_table1.csv"``) with its schema."""
    if not isinstance(name, str):
        raise InvalidInputError(f"name must be the name of a data file, got {describe(name)}")
    return read(DATA_DIR / name)


def inventory(path: Path | str | None = None) -> pd.DataFrame:
    """Every item of Takuma 2020 (figures, tables, equations, definitions, claims) with the
    status entry that covers it or the reason it has none: ``data/takuma2020_inventory.csv``
    (or ``path``), checked by :func:`repro.common.datafiles.read_inventory` (ids ``T-…``)."""
    return read_inventory(DATA_DIR / "takuma2020_inventory.csv" if path is None else path, "T-")


#: Range of each kind of parameter in ``takuma2020_parameters.csv`` by unit, with the
#: bounds of the library (:mod:`repro.takuma.leg.model`): a length of the robot in
#: (0, 1] m (so a length written in mm, 135 for 0.135, is refused), the tension in
#: [1e-12, 50] N, a joint angle within ±2π rad (an angle in degrees is refused).
PARAMETER_RANGES = {
    "length": (0.0, MAX_LENGTH, True),
    "position": (-MAX_LENGTH, MAX_LENGTH, False),
    "tension": (MIN_TENSION, MAX_TENSION, False),
    "angle": (-MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, False),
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


def takuma_parameters(path: Path | str | None = None) -> MonopodParameters:
    """The monopod's parameters from ``data/takuma2020_parameters.csv`` (read again
    whenever the file changes)."""
    path = DATA_DIR / "takuma2020_parameters.csv" if path is None else as_path(path, "path")
    try:
        stat = path.stat()
    except OSError:
        return _read_parameters(path)  # raises naming the file
    return _cached_parameters(str(path), stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=8)
def _cached_parameters(path: str, modified_ns: int, size: int) -> MonopodParameters:
    return _read_parameters(Path(path))


def _read_parameters(path: Path) -> MonopodParameters:
    frame = read_table(path, SCHEMAS["takuma2020_parameters.csv"])
    names = list(frame["name"])
    lines = dict(zip(names, frame.attrs["lines"]))
    for name, line in zip(names, frame.attrs["lines"]):
        if name not in PARAMETER_UNITS:
            raise DataFileError(f"{path}, line {line}, column 'name': unknown parameter {name!r}")
        if names.count(name) > 1:
            raise DataFileError(f"{path}, line {lines[name]}, column 'name': parameter '{name}' must appear exactly once, "
                                f"found {names.count(name)}")  # fmt: skip
    for name in PARAMETER_UNITS:
        if name not in lines:
            raise DataFileError(f"{path}: parameter '{name}' must appear exactly once, found 0")
    values = {}
    for line, (name, value, unit) in zip(frame.attrs["lines"], frame.itertuples(index=False)):
        if unit != PARAMETER_UNITS[name]:
            raise DataFileError(f"{path}, line {line}, column 'unit': '{name}' must be in {PARAMETER_UNITS[name]}, got {unit!r}")
        low, high, low_open = PARAMETER_RANGES[_parameter_kind(name)]
        if value > high or (value <= low if low_open else value < low):
            interval = f"{'(' if low_open else '['}{low:g}, {high:g}]"
            raise DataFileError(f"{path}, line {line}, column 'value': '{name}' = {value:g} {unit} is outside {interval} {unit}")
        values[name] = value
    try:
        return _parameters(values)
    except InvalidInputError as exc:
        raise DataFileError(f"{path}: {exc}") from exc


def _parameter_kind(name: str) -> str:
    if name == "tension":
        return "tension"
    if PARAMETER_UNITS[name] == "rad":
        return "angle"
    return "length" if name.startswith("l") else "position"


def _parameters(values: dict) -> MonopodParameters:
    return MonopodParameters(
        lengths=tuple(values[f"l{i}"] for i in range(1, 5)),
        tension=values["tension"],
        jump_posture=tuple(values[f"jump_theta{i}"] for i in range(1, 4)),
        reference_posture=tuple(values[f"reference_theta{i}"] for i in range(1, 4)),
        p0_k=(values["p0_x"], values["p0_y"]),
        p3_k=(values["p3_x"], values["p3_y"]),
    )


def parameters_or_default(params: MonopodParameters | None) -> MonopodParameters:
    """``params``, or the paper's parameters (:func:`takuma_parameters`) when it is None:
    the default of every function that takes the monopod's parameters; anything else is
    refused, naming ``params``."""
    if params is None:
        return takuma_parameters()
    if not isinstance(params, MonopodParameters):
        raise InvalidInputError(f"params must be MonopodParameters or None, got {describe(params)}")
    return params



#: The trials of §3.4 (``data/takuma2020_jumps.csv``): the designed routing's
#: successful jump and the non-designed routing's failed one.
JUMP_TRIALS = ("successful", "failed")


@dataclass(frozen=True)
class PrintedJump:
    """A jump of §3.4 as printed: its pulleys ``knee`` (P2) and ``hip`` (P1) in m, in the
    convention of Tables 2–3 (Σk at θ = (0, 0, π/2), each point carried with its link;
    :func:`repro.takuma.paper.tables.routing_points` turns them into P0…P3), the desired
    Fy (N; ``None`` where none is printed) and the knee's travel read off Fig. 7 (mm)."""

    trial: str
    designed: bool
    knee: tuple[float, float]
    hip: tuple[float, float]
    desired_fy_n: float | None
    knee_path_mm: float


def printed_jump(trial: str = "successful") -> PrintedJump:
    """The jump ``trial`` (one of :data:`JUMP_TRIALS`) as ``data/takuma2020_jumps.csv`` prints it."""
    if trial not in JUMP_TRIALS:
        raise InvalidInputError(f"trial must be one of {', '.join(JUMP_TRIALS)}, got {trial!r}")
    row = load("takuma2020_jumps.csv").set_index("trial").loc[trial]
    return PrintedJump(
        trial=trial,
        designed=bool(row.designed),
        knee=(float(row.xk_m), float(row.yk_m)),
        hip=(float(row.xh_m), float(row.yh_m)),
        desired_fy_n=None if pd.isna(row.desired_fy_n) else float(row.desired_fy_n),
        knee_path_mm=float(row.knee_path_mm),
    )


#: What the paper prints with two decimals (headers holding one of these): positions
#: in metres, angles in radians, ξ and Fx; the rest it prints with one.
TWO_DECIMALS = ("[m]", "[rad]", "Fx", "ratio", "per mm")


def printed_decimals(header: str) -> int:
    """The decimals the paper prints a column with, from its header in words
    (:func:`repro.common.display.header`): 2 for :data:`TWO_DECIMALS`, else 1."""
    if not isinstance(header, str):
        raise InvalidInputError(f"header must be a text, got {describe(header)}")
    return 2 if any(key in header for key in TWO_DECIMALS) else 1
