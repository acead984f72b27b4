"""The prose of every chapter states no typed result.

A number with a unit (or a count such as "5 of 27", a ratio such as "seven times")
in a chapter's markdown must come from the chapter's own computation: a
``{glue:text}`name:format``` role over a value the notebook glues, or text its code
generates.  The only typed numbers allowed are stated *inputs*, a parameter the
book chose or a value the paper prints, and each is listed in :data:`TYPED_INPUTS`
together with the value it must equal and where that value lives (``data/`` or a
constant of ``repro``).  The list cannot rot silently: an entry whose phrase no
longer appears in its chapter, whose numbers no longer equal their source, or that
holds no number with a unit at all fails here, and so does a typed number that no
entry covers.

Every chapter of ``book/_toc.yml`` is read, so a new chapter is checked too.  The
glue roles themselves are checked against the stored outputs: each names a value
the notebook glues, and the value formats (a numpy scalar glued as such does not).
"""

from __future__ import annotations

import ast
import json
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Callable, Sequence

import pytest
from myst_nb.core.variables import format_plain_text

BOOK = Path(__file__).resolve().parents[1] / "book"

# ----------------------------------------------------------------- what counts

#: Units a stated quantity may carry, longest first where one begins another.
UNITS = (
    "N·m·s/rad", "N·m/rad", "N·m", "N/mm", "N/m", "N",
    "kg/m³", "mm", "m/s", "ms", "µs", "m", "g",
    "°/s", "deg/s", "rad/s", "rad", "deg", "°", "%", "s",
)  # fmt: skip
#: Symbol units may follow the number directly ("20°", "5 %"); letter units need a space.
_SYMBOL_UNITS = ("°/s", "°", "%")
_UNIT = "(?:" + "|".join((r"\s*" if unit in _SYMBOL_UNITS else r"\s+") + re.escape(unit) for unit in UNITS) + r")(?![\w/·³])"
_SUPERSCRIPT = "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"
_NUMBER = rf"(?<![\w.])[−\-+±]?\d+(?:\.\d+)?(?:\s*[·×]\s*10[{_SUPERSCRIPT}]+|e[−-]?\d+)?"
_SEPARATOR = r"(?:\s*,\s*(?:\.\.\.\s*,\s*)?|\s+and\s+|\s+or\s+|\s+to\s+|\s*[–→/×]\s*)"
#: A number, or a list or range of numbers ("45, 25 and 20 mm", "6–7 %", "(-10, 90) mm"), with a unit.
QUANTITY = re.compile(rf"\(?{_NUMBER}(?:{_SEPARATOR}{_NUMBER})*\)?{_UNIT}")
_WORDS = "one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|twenty"
#: A count ("5 of 27", "eleven of the 23") or a ratio ("seven times").
COUNT = re.compile(
    rf"\b(?:\d+|{_WORDS}) of (?:the |its |their )?(?:\d+|{_WORDS})\b|\b(?:\d+(?:\.\d+)?|{_WORDS}) times\b",
    re.IGNORECASE,
)


def _inline_math(match: re.Match) -> str:
    text = match.group(1)
    text = re.sub(r"\\(?:text|mathrm)\{([^}]*)\}", r" \1", text)
    text = text.replace(r"\,", " ").replace(r"\dots", "...").replace(r"^\circ", "°").replace(r"\%", "%")
    text = text.replace(r"\times", "×").replace(r"\cdot", "·")
    return text.replace("\\", " ").replace("{", " ").replace("}", " ")


def plain(markdown: str) -> str:
    """The text of a markdown cell as a reader sees its numbers: glue roles replaced by
    a placeholder; code, links, labels, directive options, other roles and display
    math dropped; inline math reduced to its characters; whitespace collapsed."""
    text = re.sub(r"\$\$.*?\$\$", " ", markdown, flags=re.S)
    # Code blocks go; a directive ({prf:proof}, {note}, ...) keeps its text, not its options.
    text = re.sub(r"^(```|:::)(?!\{).*?^\1", " ", text, flags=re.S | re.M)
    text = re.sub(r"^(```|:::)\{[^}]*\}.*$|^:[\w-]+:.*$", " ", text, flags=re.M)
    text = re.sub(r"\{glue(?::\w+)?\}`[^`]*`", "⟨glued⟩", text)
    text = re.sub(r"\{[\w:-]+\}`[^`]*`", "⟨role⟩", text)
    text = re.sub(r"`[^`]*`", "⟨code⟩", text)
    text = re.sub(r"\]\([^)]*\)", "]", text)
    text = re.sub(r"^\([\w-]+\)=\s*$", " ", text, flags=re.M)
    text = re.sub(r"\$([^$]+)\$", _inline_math, text)
    return re.sub(r"\s+", " ", text)


def stated(markdown: str) -> list[str]:
    """The numbers with units, counts and ratios that ``markdown`` states as typed text."""
    text = plain(markdown)
    return [m.group(0) for m in QUANTITY.finditer(text)] + [m.group(0) for m in COUNT.finditer(text)]


def numbers(phrase: str) -> list[tuple[float, int]]:
    """The numbers of a typed phrase, each with the count of its decimals."""
    found = []
    for match in re.finditer(_NUMBER, plain(phrase)):
        text = match.group(0).replace("−", "-").replace("±", "").replace(" ", "")
        exponent = 0
        if "·10" in text or "×10" in text:
            text, power = re.split(r"[·×]10", text)
            exponent = int(power.translate(str.maketrans(_SUPERSCRIPT, "-0123456789")))
        decimals = len(text.partition(".")[2]) if "e" not in text else 0
        found.append((float(text) * 10.0**exponent, decimals - exponent))
    return found


# ------------------------------------------------------------------ the chapters


def chapters() -> list[str]:
    """Every notebook chapter of the table of contents, in order."""
    toc = (BOOK / "_toc.yml").read_text()
    names = re.findall(r"^\s*(?:root|- file):\s*(\S+)\s*$", toc, flags=re.M)
    return [name for name in names if (BOOK / f"{name}.ipynb").exists()]


@cache
def notebook(name: str) -> dict:
    return json.loads((BOOK / f"{name}.ipynb").read_text())


def markdown_cells(name: str) -> list[tuple[int, str]]:
    return [(i, "".join(c["source"])) for i, c in enumerate(notebook(name)["cells"]) if c["cell_type"] == "markdown"]


def _collapse(text: str) -> str:
    return re.sub(r"\s+", " ", text)


# ------------------------------------------------------- the typed inputs allowed


@dataclass(frozen=True)
class Typed:
    """A stated input that a chapter may type: ``phrase`` (exactly as in the markdown,
    up to line breaks) must state the numbers ``values()`` returns, rounded to the
    decimals typed; ``checked_against`` says where those values live."""

    chapter: str
    phrase: str
    values: Callable[[], Sequence[float]]
    checked_against: str


def _takuma():
    from repro.takuma.data import takuma_parameters

    return takuma_parameters()


def _jump(trial: str, *columns: str, scale: float = 1e3) -> Callable[[], list[float]]:
    def values():
        from repro.takuma.data import load

        row = load("takuma2020_jumps.csv").set_index("trial").loc[trial]
        return [scale * float(row[c]) for c in columns]

    return values


def _plate_run_duration() -> list[float]:
    """The duration of a virtual force plate run, as :func:`force_trace` reports its last sample."""
    from repro.takuma.paper.tables import printed_routings, routing_points
    from repro.takuma.sim.bullet import force_trace

    row = printed_routings().iloc[0]
    times, _ = force_trace(_takuma(), routing_points(_takuma(), row.knee, row.hip), sample_every=0.1)
    return [float(times[-1])]



def _column_ends(name: str, column: str) -> Callable[[], list[float]]:
    def values():
        from repro.takuma.data import load

        data = load(name)[column]
        return [float(data.iloc[0]), float(data.iloc[-1])]

    return values


def _fig6_forces() -> list[float]:
    from repro.takuma.data import load

    return [float(v) for v in load("takuma2020_fig6.csv").fy_n]


def _posture_rounding() -> list[float]:
    """Half a unit of the last digit with which data/ prints the jumping posture (rad)."""
    from repro.common.datafiles import DATA_DIR

    rows = [line.split(",") for line in (DATA_DIR / "takuma2020_parameters.csv").read_text().splitlines()]
    printed = [value for name, value, *_ in (r for r in rows if len(r) >= 2) if name.startswith("jump_theta")]
    decimals = {len(value.partition(".")[2]) for value in printed}
    assert len(decimals) == 1, printed
    return [0.5 * 10.0 ** -decimals.pop()]


def _foot_axes_angle() -> list[float]:
    """The angle (deg) from the first column of Eq. (1)'s R to its second, at the jumping posture."""
    import numpy as np

    from repro.takuma.leg.model import foot_rotation

    r = foot_rotation(np.asarray(_takuma().jump_posture))
    (a, b), (c, d) = r[:, 0], r[:, 1]
    return [float(np.degrees(np.arctan2(a * d - b * c, a * c + b * d)))]


def _pulley_radius_mm() -> list[float]:
    from repro.ozawa.fingers.model import PULLEY_RADIUS

    return [PULLEY_RADIUS * 1e3]


def _index_radii_mm() -> list[float]:
    from repro.ozawa.data import ozawa_finger_radii

    radii = ozawa_finger_radii()
    return [radii["r"] * 1e3, radii["R"] * 1e3]


JUMPS = "data/takuma2020_jumps.csv"
PARAMETERS = "data/takuma2020_parameters.csv"
TENSION = Typed("", "$T = 10$ N", lambda: [_takuma().tension], f"{PARAMETERS}, tension")
JUMP_FORCE = Typed("", "$F_y = -6.8$ N", _jump("successful", "desired_fy_n", scale=1.0), f"{JUMPS}, successful trial")
RADII = "data/ozawa2014_finger_parameters.csv (repro.ozawa.data.ozawa_finger_radii)"
PULLEY = "repro.ozawa.fingers.model.PULLEY_RADIUS"


def _in(chapter: str, *entries: Typed) -> tuple[Typed, ...]:
    return tuple(Typed(chapter, e.phrase, e.values, e.checked_against) for e in entries)


#: Every typed input of the book's prose, with the value it must equal and where that value lives.
TYPED_INPUTS: tuple[Typed, ...] = (
    # The monopod model
    *_in("monopod_model", JUMP_FORCE),
    Typed("monopod_model", "turned by $+90°$", _foot_axes_angle, "repro.takuma.leg.model.foot_rotation (Eq. 1's R)"),
    Typed("monopod_model", "$c = -60$ mm", lambda: [_takuma().p3_k[0] * 1e3], f"{PARAMETERS}, p3_x"),
    # Geometric design
    *_in("geometric_design", TENSION, JUMP_FORCE),
    Typed("geometric_design", "$F_y = -7, -4, -2$ N", _fig6_forces, "data/takuma2020_fig6.csv"),
    Typed(
        "geometric_design",
        "$F_y = -9, \\dots, -1$ N",
        _column_ends("takuma2020_table1.csv", "fy_n"),
        "data/takuma2020_table1.csv",
    ),
    Typed("geometric_design", "$l_4 = 30$ mm", lambda: [_takuma().lengths[3] * 1e3], f"{PARAMETERS}, l4"),
    Typed("geometric_design", "(±0.005 rad)", _posture_rounding, f"{PARAMETERS}, the printed digits of jump_theta*"),
    Typed("geometric_design", "$-6.8$ N", _jump("successful", "desired_fy_n", scale=1.0), f"{JUMPS}, successful trial"),
    # Jumps in simulation
    *_in("simulation", TENSION, JUMP_FORCE),
    Typed("simulation", "knee $(-10, 90)$ mm", _jump("successful", "xk_m", "yk_m"), f"{JUMPS}, successful trial"),
    Typed("simulation", "hip $(-30, 230)$ mm", _jump("successful", "xh_m", "yh_m"), f"{JUMPS}, successful trial"),
    Typed("simulation", "knee $(-10, 60)$ mm", _jump("failed", "xk_m", "yk_m"), f"{JUMPS}, failed trial"),
    Typed("simulation", "of a 1 s run", _plate_run_duration, "repro.takuma.sim.bullet.force_trace, default run"),
    # Ozawa's fingers
    Typed("fingers", "$\\rho = 5$ mm", _pulley_radius_mm, PULLEY),
    Typed("fingers", "$r = 5$ mm", _pulley_radius_mm, PULLEY),
    Typed("fingers", "$r = 4.5$ mm and $R = 7.0$ mm", _index_radii_mm, RADII),
    Typed("fingers", "$r = 4.5$ mm, $R = 7$ mm", _index_radii_mm, RADII),
)


def _entry_id(entry: Typed) -> str:
    return f"{entry.chapter}:{entry.phrase}"


@pytest.mark.parametrize("entry", TYPED_INPUTS, ids=_entry_id)
def test_typed_input_equals_its_source(entry):
    assert entry.chapter in chapters(), f"{entry.chapter} is not a chapter of book/_toc.yml"
    cells = [_collapse(text) for _, text in markdown_cells(entry.chapter)]
    assert any(_collapse(entry.phrase) in text for text in cells), (
        f"{entry.phrase!r} no longer appears in {entry.chapter}.ipynb: remove its entry from TYPED_INPUTS"
    )
    assert stated(entry.phrase), f"{entry.phrase!r} states no number with a unit: it needs no entry"
    typed = numbers(entry.phrase)
    values = list(entry.values())
    assert len(typed) == len(values), f"{entry.phrase!r} states {len(typed)} numbers, {entry.checked_against} gives {values}"
    for (number, decimals), value in zip(typed, values):
        assert abs(number - value) <= 0.5 * 10.0 ** (-decimals) + 1e-12, (
            f"{entry.phrase!r} in {entry.chapter}.ipynb says {number}, {entry.checked_against} gives {value}"
        )


@pytest.mark.parametrize("chapter", chapters())
def test_prose_states_no_typed_result(chapter):
    allowed = [_collapse(e.phrase) for e in TYPED_INPUTS if e.chapter == chapter]
    typed = []
    for index, text in markdown_cells(chapter):
        text = _collapse(text)
        for phrase in sorted(allowed, key=len, reverse=True):
            text = text.replace(phrase, " ⟨input⟩ ")
        typed += [f"cell {index}: {found!r}" for found in stated(text)]
    assert not typed, (
        f"{chapter}.ipynb types these numbers in its prose; glue them from the computation "
        "(or, for a stated input, add a TYPED_INPUTS entry that checks it):\n  " + "\n  ".join(typed)
    )


# --------------------------------------------------------------- the glue roles


def glued_values(name: str) -> dict[str, str]:
    values = {}
    for cell in notebook(name)["cells"]:
        for output in cell.get("outputs", []):
            key = output.get("metadata", {}).get("scrapbook", {}).get("name")
            if key:
                values[key] = "".join(output["data"]["application/papermill.record/text/plain"])
    return values


@pytest.mark.parametrize("chapter", chapters())
def test_glue_roles_name_values_that_format(chapter):
    values = glued_values(chapter)
    problems = []
    for index, text in markdown_cells(chapter):
        for role in re.findall(r"\{glue(?::text)?\}`([^`]*)`", text):
            key, _, fmt = role.partition(":")
            if key not in values:
                problems.append(f"cell {index}: {key!r} is not glued in the stored outputs")
                continue
            try:
                ast.literal_eval(values[key])
            except (ValueError, SyntaxError):
                problems.append(f"cell {index}: {key!r} is glued as {values[key]!r}, which is not a plain value")
                continue
            try:
                format_plain_text(values[key], fmt)
            except (ValueError, TypeError) as exc:
                problems.append(f"cell {index}: {role!r} does not format: {exc}")
    assert not problems, "\n".join(problems)


# ------------------------------------------------------------ the check itself


@pytest.mark.parametrize(
    ("markdown", "expected"),
    [
        ("rises about 55 mm, seven times higher", ["55 mm", "seven times"]),
        ("$T = 10$ N and $(-10, 90)$ mm", ["10 N", "(-10, 90) mm"]),
        ("phalanges 45, 25 and 20 mm; 6–7 % and 10–11°", ["45, 25 and 20 mm", "6–7 %", "10–11°"]),
        ("5·10⁻⁴ N·m·s/rad, 1200 kg/m³, 680°/s, 0.2 N/mm", ["5·10⁻⁴ N·m·s/rad", "1200 kg/m³", "680°/s", "0.2 N/mm"]),
        ("5 of 27 cells; Eleven of the 23 rows", ["5 of 27", "Eleven of the 23"]),
        ("{glue:text}`apex_mm:.0f` mm, `Settings(duration=1.0)` s, {cite}`takuma2020`", []),
        ("$L = N+1, \\dots, 2N$ tendons, (N-1), Table 2 row 2, Fig. 7, a $3 \\times 3$ system", []),
        ("$$x = 10 \\text{ mm}$$ and [a](b_5_mm.md)\n```python\nx = 5 mm\n```", []),
        ("```{prf:proposition} Prop. 1\n:label: p-5-mm\nA force of 5 N.\n```", ["5 N"]),
    ],
)
def test_the_check_sees_what_a_reader_reads(markdown, expected):
    assert [_collapse(s) for s in stated(markdown)] == expected


def test_numbers_of_a_phrase():
    assert numbers("$(-10, 90)$ mm") == [(-10.0, 0), (90.0, 0)]
    assert numbers("4·10⁻⁴ N") == [(4e-4, 4)]
    assert numbers("±0.005 rad") == [(0.005, 3)]
