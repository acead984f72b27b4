"""Tables, matrices and the numbers of the prose, as the book shows them.

A chapter's table is a pandas frame rendered as plain HTML without its integer
index (:func:`table`), through a pandas ``Styler`` with a fixed ``uuid`` so that
re-executing the chapter writes the same HTML (nbval compares it).  A matrix is
typeset as a LaTeX ``bmatrix`` (:func:`matrix`, :func:`matrices`) instead of a
nested Python list: integral entries as integers, the others with a fixed number
of decimals, and a negative zero written as 0.

Both return small objects that Jupyter displays through their ``_repr_html_`` /
``_repr_latex_``; their plain ``repr`` is the text a terminal shows.  A number that
a sentence states is glued (:func:`glue`) and written there by myst-nb;
:func:`listing` and :func:`power_of_ten` word what a sentence glues.  This module
formats only; it computes nothing.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from typing import Mapping

import numpy as np
from myst_nb import glue as myst_glue
from pandas.api.types import is_float_dtype

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_SCALAR, as_array, as_count, as_finite, describe

#: A Styler uuid becomes part of HTML ids: letters, digits, ``-`` and ``_`` only.
_UUID = re.compile(r"[A-Za-z][A-Za-z0-9_-]*")

#: Most decimals a matrix entry is printed with.
MAX_DECIMALS = 12

#: The unit suffixes of the library's column names (``desired_fy_n``) and the
#: unit a header writes for each.
UNIT_SUFFIXES = {
    "n": "N", "nm": "N·m", "m": "m", "mm": "mm", "pct": "%", "rad": "rad", "deg": "°",
    "s": "s", "ms": "ms", "g": "g", "kg": "kg", "mps": "m/s",
}  # fmt: skip
#: Unit suffixes of several words (``spin_deg_s``), tried longest first, before :data:`UNIT_SUFFIXES`.
COMPOUND_SUFFIXES = {
    "n_per_m": "N/m", "n_per_mm": "N/mm", "nm_per_rad": "N·m/rad",
    "deg_s": "°/s", "rad_s": "rad/s", "m_s": "m/s", "n_m": "N/m", "n_mm": "N/mm",
}  # fmt: skip

#: Words of column names written as the papers write them.
_SYMBOLS = {
    "fx": "Fx", "fy": "Fy", "xi": "ξ", "cop": "c", "rms": "RMS",
    "mp": "MP", "pip": "PIP", "dip": "DIP", "sim": "simulated", "qs": "quasi-static",
}  # fmt: skip


@dataclass(frozen=True)
class Table:
    """An HTML table (``html``) with its plain-text form (``text``)."""

    html: str
    text: str

    def _repr_html_(self) -> str:
        return self.html

    def __repr__(self) -> str:
        return self.text


@dataclass(frozen=True)
class Matrix:
    """A display equation (``latex``, without delimiters) showing one or more matrices."""

    latex: str

    def _repr_latex_(self) -> str:
        return f"$$\n{self.latex}\n$$"

    def __repr__(self) -> str:
        return self.latex


def table(frame, uuid: str, formats: Mapping[str, str] | str | None = None) -> Table:
    """``frame`` (a pandas DataFrame) as an HTML table without its index.

    ``uuid`` fixes the ids of the HTML (two tables of one page need two uuids);
    ``formats`` maps a column to a format string (``"{:.1f}"``) or gives one format
    for every float column; other cells (integers, text) are shown with ``str``.  Missing values
    show as an en dash.

    >>> import pandas as pd
    >>> t = table(pd.DataFrame({"force [N]": [1.234]}), "demo", {"force [N]": "{:.1f}"})
    >>> "1.2" in t.html and "<th" in t.html and "demo" in t.html
    True
    """
    if not isinstance(uuid, str) or not _UUID.fullmatch(uuid):
        raise InvalidInputError(f"uuid must be letters, digits, '-' or '_' starting with a letter, got {uuid!r}")
    _check_frame(frame)
    if isinstance(formats, Mapping):
        missing = [name for name in formats if name not in frame.columns]
        if missing:
            raise InvalidInputError(f"formats names columns the frame does not have: {missing}")
    elif formats is not None and not isinstance(formats, str):
        raise InvalidInputError(f"formats must be a mapping, a format string or None, got {type(formats).__name__}")
    if isinstance(formats, str):
        formatters = {c: _unsigned_zero(formats) for c in frame.columns if is_float_dtype(frame[c])}
    else:
        formatters = {c: _unsigned_zero(f) for c, f in (formats or {}).items()}
    styler = frame.style.hide(axis="index").set_uuid(uuid)
    if formatters:
        styler = styler.format(formatters, na_rep="–")
    # The plain text shows the same digits as the HTML, not the full precision of the frame.
    text = frame.copy()
    for column, formatter in formatters.items():
        text[column] = [_missing(v) or formatter(v) for v in frame[column]]
    return Table(styler.to_html(), text.to_string(index=False))


def _check_frame(frame) -> None:
    if not hasattr(frame, "style") or not hasattr(frame, "columns"):
        raise InvalidInputError(f"frame must be a pandas DataFrame, got {type(frame).__name__}")


def _missing(value) -> str:
    """An en dash for a missing scalar, else the empty string."""
    return "–" if value is None or (isinstance(value, float) and value != value) else ""


def split_table(frame, uuid: str, key, formats=None, max_columns: int = 8) -> Table:
    """``frame`` as consecutive tables of at most ``max_columns`` columns each, every
    one repeating the ``key`` columns (a name or a list of names) that identify a
    row: a wide frame read in parts instead of scrolled sideways.  The parts get the
    uuids ``uuid-1``, ``uuid-2``, …; ``formats`` as for :func:`table`.
    """
    _check_frame(frame)
    if isinstance(key, str):
        key = [key]
    elif not isinstance(key, (list, tuple)) or not all(isinstance(name, str) for name in key):
        raise InvalidInputError(f"key must be a column name or a list of them, got {describe(key)}")
    key = list(key)
    missing = [name for name in key if name not in frame.columns]
    if missing:
        raise InvalidInputError(f"key names columns the frame does not have: {missing}")
    max_columns = as_count(max_columns, "max_columns", len(key) + 1, 1000)
    rest = [c for c in frame.columns if c not in key]
    step = max_columns - len(key)
    parts = [frame[key + rest[i : i + step]] for i in range(0, len(rest), step)] or [frame[key]]
    shown = []
    for number, part in enumerate(parts, start=1):
        own = {c: f for c, f in formats.items() if c in part.columns} if isinstance(formats, Mapping) else formats
        shown.append(table(part, f"{uuid}-{number}", own))
    return Table("\n".join(t.html for t in shown), "\n\n".join(t.text for t in shown))


def header(name: str) -> str:
    """A snake_case column name with a unit suffix in words: ``"desired_fy_n"`` →
    ``"desired Fy [N]"``; a name that is not snake_case is returned as it is.

    >>> header("rms_fy_vs_desired_n"), header("hip_gap_mm"), header("force [N]")
    ('RMS Fy vs desired [N]', 'hip gap [mm]', 'force [N]')
    """
    if not isinstance(name, str) or not re.fullmatch(r"[a-z][a-z0-9]*(_[a-z0-9]+)*", name):
        return name
    words = name.split("_")
    unit = None
    for size in (3, 2):
        if len(words) > size and "_".join(words[-size:]) in COMPOUND_SUFFIXES:
            unit, words = COMPOUND_SUFFIXES["_".join(words[-size:])], words[:-size]
            break
    else:
        unit = UNIT_SUFFIXES.get(words[-1]) if len(words) > 1 else None
        words = words[:-1] if unit else words
    text = " ".join(_SYMBOLS.get(w, w) for w in words)
    return f"{text} [{unit}]" if unit else text


def worded(frame, names: Mapping[str, str] | None = None):
    """``frame`` with its columns renamed: ``names`` first, then :func:`header`."""
    _check_frame(frame)
    if names is not None and not isinstance(names, Mapping):
        raise InvalidInputError(f"names must be a mapping of column names to names, got {describe(names)}")
    names = dict(names or {})
    return frame.rename(columns=lambda c: names.get(c, header(c)))


def _unsigned_zero(format_):
    """A cell formatter (a format string or a callable) that never writes a negative zero."""
    if isinstance(format_, str):

        def apply(value):
            return format_.format(value)

    elif callable(format_):
        apply = format_
    else:
        raise InvalidInputError(f"a format must be a format string or a callable, got {type(format_).__name__}")

    def formatted(value):
        text = apply(value)
        return text[1:] if text.startswith("-") and re.fullmatch(r"-0(\.0*)?(e[+-]?\d+)?", text) else text

    return formatted


def _entry(value: float, decimals: int | None) -> str:
    if decimals is None:
        text = repr(int(value)) if float(value).is_integer() else f"{value:g}"
    else:
        text = f"{value:.{decimals}f}"
    # A negative zero (or a negative entry that rounds to zero) is zero.
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]
    return text


def matrix_latex(values, decimals: int | None = None) -> str:
    r"""The LaTeX ``bmatrix`` of a vector (shown as a column) or a 2-D array.

    ``decimals`` None prints integral entries as integers and others in ``%g``;
    otherwise every entry gets that many decimals.

    >>> matrix_latex([[1, -0.0], [0.5, 2]])
    '\\begin{bmatrix} 1 & 0 \\\\ 0.5 & 2 \\end{bmatrix}'
    """
    array = as_array(values, None, "values", MAX_SCALAR)
    if array.ndim == 1:
        array = array[:, None]
    if array.ndim != 2 or array.size == 0:
        raise InvalidInputError(f"values must be a non-empty vector or matrix, got shape {array.shape}")
    if decimals is not None:
        decimals = as_count(decimals, "decimals", 0, MAX_DECIMALS)
    rows = (" & ".join(_entry(v, decimals) for v in row) for row in array)
    return r"\begin{bmatrix} " + r" \\ ".join(rows) + r" \end{bmatrix}"


def matrix_html(values, decimals: int | None = None) -> str:
    """A matrix for a table cell: the inline TeX of :func:`matrix_latex` in a span of
    class ``mathjax_process``, which makes the book's MathJax typeset it inside a
    cell output (it skips outputs otherwise)."""
    return rf'<span class="mathjax_process">\({matrix_latex(values, decimals)}\)</span>'


#: A nested list literal in a text: ``[[1, -1], [0, 2]]`` (also with the minus sign −).
_NESTED_LIST = re.compile(r"\[\s*\[[-−+0-9.,\s\[\]e]*\]\s*\]")

#: A matrix as the library's messages write it, rows separated by semicolons and entries
#: by spaces: ``[1 −1; 0 2]`` (two rows at least; - or −).
_ROWS_MATRIX = re.compile(r"\[\s*[-−+0-9.e]+(?:\s+[-−+0-9.e]+)*(?:\s*;\s*[-−+0-9.e]+(?:\s+[-−+0-9.e]+)*)+\s*\]")


def typeset_matrices(text: str, decimals: int | None = None) -> str:
    """``text`` with every matrix written in it replaced by :func:`matrix_html`: a nested
    list literal such as ``[[1, -1], [0, 2]]`` or the rows-and-semicolons form the
    library's messages use, ``[1 −1; 0 2]`` (with ``-`` or ``−``); a literal that is no
    matrix (ragged rows) stays as written."""
    if not isinstance(text, str):
        raise InvalidInputError(f"text must be a string, got {type(text).__name__}")

    def replace(match: re.Match) -> str:
        try:
            values = ast.literal_eval(match.group(0).replace("−", "-"))
            return matrix_html(values, decimals)
        except (ValueError, SyntaxError, InvalidInputError):
            return match.group(0)  # not a matrix after all (ragged rows): left as written

    def replace_rows(match: re.Match) -> str:
        rows = [row.split() for row in match.group(0).strip("[] ").split(";")]
        try:
            return matrix_html([[float(v.replace("−", "-")) for v in row] for row in rows], decimals)
        except (ValueError, InvalidInputError):
            return match.group(0)  # ragged rows: left as written

    return _ROWS_MATRIX.sub(replace_rows, _NESTED_LIST.sub(replace, text))


def matrix(values, name: str = "", decimals: int | None = None, unit: str = "") -> Matrix:
    r"""A display equation ``name = [values]`` (``unit`` in roman after it).

    >>> matrix([[1, 0], [0, 1]], "I").latex
    'I = \\begin{bmatrix} 1 & 0 \\\\ 0 & 1 \\end{bmatrix}'
    """
    if not isinstance(name, str):
        raise InvalidInputError(f"name must be a string, got {describe(name)}")
    return matrices({name: values}, decimals, unit)


def matrices(named: Mapping[str, object], decimals: int | None = None, unit: str = "") -> Matrix:
    r"""Several matrices side by side in one display equation, each ``name = [values]``.

    A name may be LaTeX (``"J_j"``); an empty name shows the matrix alone.
    """
    if not isinstance(named, Mapping) or not named:
        raise InvalidInputError("named must be a non-empty mapping of names to matrices")
    if not all(isinstance(name, str) for name in named):
        raise InvalidInputError(f"named must map names (strings) to matrices, got the names {describe(list(named))}")
    if not isinstance(unit, str):
        raise InvalidInputError(f"unit must be a string, got {describe(unit)}")
    suffix = rf"\ \mathrm{{{unit}}}" if unit else ""
    parts = [(f"{name} = " if name else "") + matrix_latex(values, decimals) + suffix for name, values in named.items()]
    return Matrix(r", \qquad ".join(parts))


def glue(name: str, value) -> None:
    """Glue ``value`` for the prose (myst-nb's ``{glue:text}``), not displayed in the cell.
    A numpy scalar is glued as the plain Python number it holds: the text of
    ``np.float64(…)`` is not a number that ``{glue:text}`` can format."""
    myst_glue(name, value.item() if isinstance(value, np.generic) else value, display=False)


def listing(items, last: str = " and ") -> str:
    """Items as a sentence lists them: ``a``, ``a and b``, ``a, b and c``."""
    try:
        items = list(items)
    except TypeError:
        items = None
    if not items or not all(isinstance(item, str) for item in items):
        raise InvalidInputError("listing needs at least one item, each a text")
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + last + items[-1]


#: The counts the text writes in words (zero to twelve); larger ones stay digits.
NUMBER_WORDS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve")


def count_of(count, total, noun: str = "") -> str:
    """How many of ``total`` things, as a sentence says it: ``3 of 5 rows``; all of
    them as ``all five rows`` (``both rows`` of two), none as ``none of the five rows``
    (``noun`` plural, or empty: ``all five``, ``none of the five``).

    >>> count_of(3, 5, "rows"), count_of(3, 3, "rows"), count_of(0, 3), count_of(2, 2, "rows")
    ('3 of 5 rows', 'all three rows', 'none of the three', 'both rows')
    """
    total = as_count(total, "total", 1, 10**12)
    count = as_count(count, "count", 0, total)
    if not isinstance(noun, str):
        raise InvalidInputError(f"noun must be a text, got {describe(noun)}")
    total_text = NUMBER_WORDS[total] if total < len(NUMBER_WORDS) else f"{total:,}"
    if count == total and total > 1:
        words = "both" if total == 2 else f"all {total_text}"
    elif count == 0:
        words = "neither of the two" if total == 2 else f"none of the {total_text}"
    else:
        words = f"{count} of {total}"
    return f"{words} {noun}".strip()


_SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def power_of_ten(value: float) -> str:
    """A small number the way the text writes it, to one significant digit: 4e-04 as
    ``4·10⁻⁴``, 1e-09 as ``10⁻⁹``, 0 as ``0``."""
    value = as_finite(value, "value")
    if value == 0:
        return "0"
    mantissa, exponent = f"{value:.0e}".split("e")
    power = str(int(exponent)).translate(_SUPERSCRIPTS)
    return f"10{power}" if mantissa == "1" else f"{mantissa}·10{power}"


def cell_text(value, decimals: int = 3) -> str:
    """A table cell as text: ``True`` as *yes*, a list as ``(a, b, c)``, nested lists as
    ``(a, b); (c, d)``, a float rounded to ``decimals`` places and written short
    (``:g``, never a negative zero), a missing value (``None``, NaN, an empty list) as an
    en dash, anything else by ``str``.

    >>> cell_text([0.12345, -0.0001]), cell_text([[1, 2], [3]]), cell_text(True), cell_text(None)
    ('(0.123, 0)', '(1, 2); (3)', 'yes', '–')
    """
    decimals = as_count(decimals, "decimals", 0, MAX_DECIMALS)
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if value is None or (not isinstance(value, (list, tuple, np.ndarray)) and value != value):  # None, or NaN
        return "–"
    if isinstance(value, (list, tuple, np.ndarray)):
        items = list(value)
        if not items:
            return "–"
        if any(isinstance(v, (list, tuple, np.ndarray)) for v in items):
            return "; ".join(cell_text(v, decimals) for v in items)
        return "(" + ", ".join(cell_text(v, decimals) for v in items) + ")"
    if isinstance(value, (float, np.floating)):
        text = f"{round(float(value), decimals):g}"
        return "0" if text == "-0" else text
    return str(value)


def reader_table(frame, uuid: str, names: Mapping[str, str] | None = None, *, key=None, decimals=3, max_columns: int = 8,
                 text_cells: bool = False) -> Table:  # fmt: skip
    """``frame`` (a DataFrame, or what makes one) as a table for the reader: a named
    index (or a MultiIndex) as columns, headers in words with units (``names`` first,
    then :func:`header`), no index; every cell as text by :func:`cell_text` when
    ``text_cells``, otherwise every float column to ``decimals`` places (a count, or a
    function of the worded header giving one).  With ``key`` (a column name or a list
    of them, before renaming) the table is split as :func:`split_table` splits it, at
    most ``max_columns`` columns a part; without, it is one :func:`table`.

    >>> import pandas as pd
    >>> t = reader_table(pd.DataFrame({"force_n": [1.23456], "name": ["a"]}), "demo", decimals=2)
    >>> "1.23" in t.html and "force [N]" in t.html
    True
    """
    import pandas as pd

    frame = pd.DataFrame(frame)
    if names is not None and not isinstance(names, Mapping):
        raise InvalidInputError(f"names must be a mapping of column names to names, got {describe(names)}")
    if frame.index.name or frame.index.nlevels > 1:
        frame = frame.reset_index()
    if not callable(decimals):
        digits = as_count(decimals, "decimals", 0, MAX_DECIMALS)
        decimals = lambda header: digits  # noqa: E731
    rename = {c: dict(names or {}).get(c, header(c)) for c in frame.columns}
    if isinstance(key, str):
        key = [key]
    missing = [k for k in key or () if k not in rename]
    if missing:
        raise InvalidInputError(f"key names columns the frame does not have: {missing}")
    if text_cells:
        digits = decimals(None)
        frame, formats = frame.apply(lambda column: column.map(lambda v: cell_text(v, digits))), None
    frame = frame.rename(columns=rename)
    if not text_cells:
        places = {c: as_count(decimals(c), "decimals", 0, MAX_DECIMALS) for c in frame.columns if frame[c].dtype.kind == "f"}
        formats = {c: f"{{:.{n}f}}" for c, n in places.items()}
    if key is None:
        return table(frame, uuid, formats)
    return split_table(frame, uuid, [rename[k] for k in key], formats, max_columns=max_columns)


def values_text(values) -> str:
    """Numbers as a list in the text: ``0.5, 1, ∞`` (``:g``, infinity as ∞).

    >>> values_text([0.5, 1, float("inf")])
    '0.5, 1, ∞'
    """
    try:
        numbers = [float(v) for v in values]
    except (TypeError, ValueError):
        raise InvalidInputError(f"values must be numbers, got {describe(values)}") from None
    if not numbers or any(v != v for v in numbers):
        raise InvalidInputError(f"values must be at least one number, none NaN, got {describe(values)}")
    return ", ".join("∞" if v == np.inf else f"{v:g}" for v in numbers)


def span(values, fmt: str = "{:.1f}") -> str:
    """The range of ``values`` (missing ones left out) as ``low to high`` in ``fmt``, an en
    dash when none is left.

    >>> span([2.0, float("nan"), 1.25]), span([float("nan")])
    ('1.2 to 2.0', '–')
    """
    values = np.asarray(values, dtype=float)
    values = values[~np.isnan(values)]
    if not isinstance(fmt, str):
        raise InvalidInputError(f"fmt must be a format string, got {describe(fmt)}")
    return "–" if not values.size else f"{fmt.format(values.min())} to {fmt.format(values.max())}"


def vector_text(value) -> str:
    """A vector as the tables print it, ``(1, 1, 2)``; a word or a single number as it is."""
    try:
        if isinstance(value, str) or np.ndim(value) == 0:
            return str(value)
        return "(" + ", ".join(f"{v:g}" for v in value) + ")"
    except (TypeError, ValueError):
        raise InvalidInputError(f"value must be a text, a number or a vector of numbers, got {describe(value)}") from None


def computed_printed(computed, printed) -> str:
    """A recomputed value beside the printed one, ``computed / printed`` (each by
    :func:`vector_text`), or one text when they read the same.

    >>> computed_printed((1, 2), [1.0, 2.0]), computed_printed(3, 4)
    ('(1, 2)', '3 / 4')
    """
    computed, printed = vector_text(computed), vector_text(printed)
    return computed if computed == printed else f"{computed} / {printed}"


def components(values, decimals: int = 2) -> str:
    """Components as the text gives a force, ``-0.15, 2.50``: to ``decimals`` places,
    never a negative zero."""
    decimals = as_count(decimals, "decimals", 0, MAX_DECIMALS)
    return ", ".join(f"{round(float(c), decimals) + 0.0:.{decimals}f}" for c in as_array(values, (None,), "values", MAX_SCALAR))
