"""Input validation at the boundary of the library.

Every public function turns its arguments into finite float arrays of the
right shape here, or raises :class:`repro.common.errors.InvalidInputError`
naming the argument and what is wrong, instead of letting a NaN, an overflow
or a numpy error surface deep inside.  One checker, :func:`as_array`, does the
work; the others fix its shape and bound for one kind of argument.

Two kinds of bound appear: *numerical* ones (:data:`MAX_COORDINATE`,
:data:`MAX_SCALAR`, :data:`MAX_ANGLE`, :data:`MAX_VALUE`, :data:`MAX_ENTRY`),
which only keep products of accepted numbers from overflowing, and *physical*
ones (:data:`MAX_JOINT_ANGLE`, :data:`MAX_STIFFNESS`, and the monopod's in
:mod:`repro.takuma.leg.model`), each with the reason for its value.
"""

from __future__ import annotations

import math
import numbers
import os
from pathlib import Path

import numpy as np

from repro.common.errors import InvalidInputError

#: Largest coordinate (m) or force component (N) accepted: far beyond any robot,
#: small enough that products of such numbers cannot overflow.
MAX_COORDINATE = 1e6

#: Largest magnitude of any other scalar input.
MAX_SCALAR = 1e12

#: Largest rotation angle accepted (rad): beyond it sin and cos lose all precision.
MAX_ANGLE = 1e4

#: Largest joint angle accepted (rad).  A revolute joint of either robot turns
#: through less than a full turn (the monopod's joint limits lie within ±2.9 rad,
#: the fingers bend 0–90°), so an angle beyond ±2π is not a posture of them; it
#: is most often an angle given in degrees.
MAX_JOINT_ANGLE = 2 * math.pi

#: Largest magnitude accepted for a joint angle (rad), command (m), torque (N·m) or
#: tension (N) of the fingers: beyond it products overflow long before they mean anything.
MAX_VALUE = 1e6

#: Largest Jacobian entry accepted (a moment arm in m, or a pulley ratio).
MAX_ENTRY = 1e6

#: Largest stiffness accepted, of a tendon (N/m) or a torsion spring (N·m/rad).
#: The stiffest tendon a hand-sized finger could carry, a 1 mm steel cable
#: 20 mm long, has EA/l = 200 GPa × 0.785 mm² / 20 mm ≈ 7.9·10⁶ N/m (the book's
#: servos have 2000 N/m, its passive tendons 500 N/m); 10⁷ admits it.
MAX_STIFFNESS = 1e7

_LARGEST = float(np.finfo(float).max)

#: Largest number of entries an array argument may have: every array of either
#: paper is a posture, a handful of points or a Jacobian of a few tendons.
MAX_ENTRIES = 10**6


def describe(value, limit: int = 80) -> str:
    """A short ``repr`` of ``value`` for an error message: cut to ``limit``
    characters, and safe for values whose ``repr`` itself fails, whatever it raises
    (an integer of more than 4300 digits, a nesting too deep, a class's own ``__repr__``)."""
    try:
        text = repr(value.tolist() if isinstance(value, np.ndarray) and value.size <= 20 else value)
    except Exception:  # a repr may raise anything, and the error message must still be made
        return f"<{type(value).__name__}>"
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _float_array(value, name: str, what) -> np.ndarray:
    """``value`` converted to a float array, or :class:`InvalidInputError` naming ``name``.

    Text, bytes and complex numbers are refused (numpy would read ``"1.5"`` as a
    number and drop an imaginary part with only a warning), as are ragged or
    absurdly nested sequences and integers too large for a float.
    """
    if isinstance(value, (str, bytes)):
        raise InvalidInputError(f"{name} must be {_what(what)}, got the text {describe(value)}")
    try:
        array = np.asarray(value)
        if array.dtype.kind == "c" or isinstance(value, complex):
            raise TypeError("complex numbers are not accepted")
        if array.dtype.kind not in "biuf":
            if array.dtype.kind in "USV" or any(isinstance(v, (str, bytes, complex)) for v in array.ravel()[:MAX_ENTRIES]):
                raise TypeError("text or complex entries")
        array = np.asarray(array, dtype=float)
    except OverflowError as exc:
        raise InvalidInputError(f"{name} must be {_what(what)}, got {describe(value)} (too large for a float)") from exc
    except (TypeError, ValueError, RecursionError, MemoryError) as exc:
        raise InvalidInputError(f"{name} must be {_what(what)}, got {describe(value)}") from exc
    return array


def _what(what) -> str:
    """What an argument must be: a text, or (for :func:`as_array`) its shape or None."""
    if isinstance(what, str):
        return what
    return "numbers" if what is None else f"numbers of shape {_shape_text(what)}"


def as_array(
    value,
    shape: tuple[int | None, ...] | None,
    name: str,
    bound: float,
    unit: str = "",
    *,
    low: float | None = None,
    low_open: bool = False,
) -> np.ndarray:
    """``value`` as a float array of ``shape`` (``None``: any shape; a ``None``
    entry: any size along that axis) whose entries are finite and within
    ±``bound`` — or within [``low``, ``bound``] when ``low`` is given, (``low``,
    ``bound``] with ``low_open`` — (``unit`` is named in the message), or raise
    naming ``name``.

    >>> as_array([1, 2], (2,), "knee", 10.0)
    array([1., 2.])
    >>> as_array([0.0], (1,), "stiffness", 10.0, low=0.0, low_open=True)
    Traceback (most recent call last):
    ...
    repro.common.errors.InvalidInputError: stiffness must lie in (0, 10], got [0.0]
    """
    if type(value) is np.ndarray and value.dtype == np.float64:
        array = value  # already a float array: only its shape and values need checking
    else:
        array = _float_array(value, name, shape)
    if shape is not None and array.shape != shape and (
        array.ndim != len(shape) or any(want is not None and have != want for have, want in zip(array.shape, shape))
    ):
        raise InvalidInputError(f"{name} must have shape {_shape_text(shape)}, got shape {array.shape}")
    if array.size > MAX_ENTRIES:
        raise InvalidInputError(f"{name} has {array.size} entries, more than the {MAX_ENTRIES} any argument needs")
    # One comparison finds a NaN, an infinity and a value out of range alike (NaN compares
    # false, and the limit is finite even for an unbounded argument).
    limit = min(bound, _LARGEST)
    if array.size <= _FEW_ENTRIES:
        # A point or a posture: Python's comparisons of its few entries cost a tenth of
        # numpy's reductions, and this check runs in the construction's inner loops.
        entries = array.ravel().tolist()
        if low is None:
            inside = all(-limit <= v <= limit for v in entries)
        elif low_open:
            inside = all(low < v <= limit for v in entries)
        else:
            inside = all(low <= v <= limit for v in entries)
    elif low is None:
        inside = (np.abs(array) <= limit).all()
    else:
        inside = (((array > low) if low_open else (array >= low)) & (array <= limit)).all()
    if not inside:
        if not np.isfinite(array).all():
            raise InvalidInputError(f"{name} must be finite, got {describe(array)}")
        if low is None:
            raise InvalidInputError(f"{name} must lie within ±{bound:g}{unit}, got {describe(array)}")
        interval = f"{'(' if low_open else '['}{low:g}, {bound:g}]"
        raise InvalidInputError(f"{name} must lie in {interval}{unit}, got {describe(array)}")
    return array


#: Arrays of at most this many entries are bounds-checked entry by entry (:func:`as_array`).
_FEW_ENTRIES = 16


def _shape_text(shape) -> str:
    return "(" + ", ".join("any" if n is None else str(n) for n in shape) + ("," if len(shape) == 1 else "") + ")"


def as_bounded(value, name: str, low: float, high: float, unit: str = "", *, low_open: bool = False) -> float:
    """One number (not a sequence) in [``low``, ``high``] (or (``low``, ``high``] with
    ``low_open``), or raise naming ``name``.

    >>> as_bounded(10, "tension", 0.0, 20.0, " N", low_open=True)
    10.0
    """
    array = as_array(value, None, name, high, unit, low=low, low_open=low_open)
    if array.ndim:
        raise InvalidInputError(f"{name} must be one number, got {describe(value)}")
    return float(array)


def as_count(value, name: str, low: int, high: int) -> int:
    """An integer in [``low``, ``high``] (a number of joints, tendons, a link index), or
    raise naming ``name``; booleans and floats are refused.

    >>> as_count(3, "joints", 1, 3)
    3
    """
    if type(value) is not int and (isinstance(value, bool) or not isinstance(value, numbers.Integral)):
        raise InvalidInputError(f"{name} must be an integer, got {describe(value)}")
    number = int(value)
    if not low <= number <= high:
        raise InvalidInputError(f"{name} must be an integer from {low} to {high}, got {describe(number)}")
    return number


def as_finite(value, name: str) -> float:
    """``value`` as a finite float within ±:data:`MAX_SCALAR`, or raise naming ``name``."""
    try:
        number = float(value)
    except (TypeError, ValueError, OverflowError) as exc:
        raise InvalidInputError(f"{name} must be a number, got {describe(value)}") from exc
    return float(as_array(number, (), name, MAX_SCALAR))


def as_path(value, name: str) -> Path:
    """``value`` (a text or a path-like object) as a :class:`~pathlib.Path`, or raise naming
    ``name``: an empty text would silently mean the current folder, and a NUL byte names no
    file on any system (the OS call would fail with a bare ``ValueError``).

    >>> as_path("", "path")
    Traceback (most recent call last):
    ...
    repro.common.errors.InvalidInputError: path must name a path, got ''
    """
    text = os.fspath(value) if isinstance(value, os.PathLike) else value
    if not isinstance(text, str) or not text or "\0" in text:
        raise InvalidInputError(f"{name} must name a path, got {describe(value)}")
    return Path(text)


def as_point(value, name: str) -> np.ndarray:
    """A point or vector (x, y) in m (or a force in N), within ±:data:`MAX_COORDINATE`."""
    return as_array(value, (2,), name, MAX_COORDINATE)


def as_points(points, count: int = 4, name: str = "wire points", labels=None) -> np.ndarray:
    """``count`` points as a ``count``×2 array (default P0…P3), each checked by
    :func:`as_point` under the name ``labels[i]`` (default ``P0``, ``P1``, …)."""
    array = _float_array(points, name, f"{count} (x, y) pairs")
    if array.shape != (count, 2):
        raise InvalidInputError(f"{name} must have shape ({count}, 2), got {array.shape}")
    for index, point in enumerate(array):
        as_point(point, f"P{index}" if labels is None else labels[index])
    return array


def as_posture(theta, name: str = "theta") -> np.ndarray:
    """The monopod's three joint angles (rad), within ±:data:`MAX_JOINT_ANGLE`."""
    return as_array(theta, (3,), name, MAX_JOINT_ANGLE, " rad")


def as_vector(value, size: int, name: str) -> np.ndarray:
    """A vector of ``size`` entries within ±:data:`MAX_VALUE` (a finger's joint angles,
    commands, torques or tensions)."""
    return as_array(value, (size,), name, MAX_VALUE)


def as_scalar(value, name: str) -> float:
    """One number within ±:data:`MAX_VALUE`, given bare or as a one-entry sequence."""
    array = as_array(value, None, name, MAX_VALUE)
    if array.size != 1 or array.ndim > 1:
        raise InvalidInputError(f"{name} must be one number, got {describe(value)}")
    return float(array.reshape(()))


def as_angles(value, size: int | None, name: str) -> np.ndarray:
    """``size`` joint angles (rad; ``None``: any shape) within ±:data:`MAX_JOINT_ANGLE`."""
    return as_array(value, None if size is None else (size,), name, MAX_JOINT_ANGLE, " rad")


def as_stiffness(value, size: int | None, name: str, *, positive: bool = False) -> np.ndarray:
    """``size`` stiffnesses (``None``: a scalar or any shape), each in [0, :data:`MAX_STIFFNESS`]
    (in (0, …] with ``positive``): a spring cannot push back with a negative stiffness."""
    return as_array(value, None if size is None else (size,), name, MAX_STIFFNESS, low=0.0, low_open=positive)


def as_jacobian(value, name: str, columns: int | None = None) -> np.ndarray:
    """A tendon Jacobian (rows = tendons, columns = joints) from nested lists or an
    array, its entries finite and within ±:data:`MAX_ENTRY`; ``None`` is no tendon.
    ``columns`` is the joint count the other Jacobian of the mechanism has."""
    if value is None:
        return np.zeros((0, 0 if columns is None else columns))
    if isinstance(value, np.ndarray):
        array = value
    elif not isinstance(value, (list, tuple)):
        raise InvalidInputError(f"{name} must be a list of rows, got {describe(value)}")
    else:
        rows = list(value)
        if rows and not all(isinstance(row, (list, tuple)) or (isinstance(row, np.ndarray) and row.ndim) for row in rows):
            raise InvalidInputError(f"{name} must be a list of rows, got {describe(value)}")
        lengths = {len(row) for row in rows}
        if len(lengths) > 1:
            raise InvalidInputError(f"{name} has ragged rows (lengths {sorted(lengths)})")
        if any(isinstance(entry, (list, tuple, np.ndarray)) for row in rows for entry in row):
            raise InvalidInputError(f"{name} must be a matrix (rows = tendons) of numbers, got nested rows")
        array = rows
    try:
        array = _float_array(array, name, "a matrix of numbers")
    except InvalidInputError as exc:
        raise InvalidInputError(f"{name} has an entry that is not a number (or is too large for a float)") from exc
    if array.size > MAX_ENTRIES:
        raise InvalidInputError(f"{name} has {array.size} entries, more than the {MAX_ENTRIES} any argument needs")
    if array.ndim == 1 and array.size == 0:
        array = array.reshape(0, 0 if columns is None else columns)
    if array.ndim != 2:
        raise InvalidInputError(f"{name} must be a matrix (rows = tendons), got {array.ndim} dimension(s)")
    if not np.all(np.isfinite(array)):
        raise InvalidInputError(f"{name} has a non-finite entry")
    if array.size and np.abs(array).max() > MAX_ENTRY:
        raise InvalidInputError(f"{name} has an entry beyond ±{MAX_ENTRY:g} (a moment arm in m, or a pulley ratio)")
    if columns is not None and array.shape[0] and array.shape[1] != columns:
        raise InvalidInputError(f"{name} has {array.shape[1]} columns where the other Jacobian has {columns}")
    return array
