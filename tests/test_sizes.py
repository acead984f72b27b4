"""Modules and functions a reader can hold: at most :data:`MAX_MODULE_LINES` lines a
module and :data:`MAX_FUNCTION_LINES` a function of ``src/repro``.  The ones over
today are listed with their size now (argument checks at every public boundary
included), as a ceiling: each may shrink, none may grow,
and an entry no longer needed must be struck (the test says so), so the list only
gets shorter."""

import ast
from pathlib import Path

import pytest

import repro

PACKAGE = Path(repro.__file__).resolve().parent
MAX_MODULE_LINES = 600
MAX_FUNCTION_LINES = 60

#: Modules over the limit: path → (lines now, what would split it).
LONG_MODULES = {
    "ozawa/paper/tables.py": (643, "the printed tables' audit apart from the text's statements"),
    "takuma/report/figures.py": (709, "figures of the design, of the experiments and of the jumps"),
    "takuma/sim/rig.py": (798, "the rig apart from the knee-reach and set-up studies"),
    "takuma/paper/tables.py": (
        611,
        "Table 1 and its hypotheses apart from Tables 2–3, their rounding and the construction search",
    ),
    "takuma/sim/bullet.py": (622, "the pool of PyBullet worlds and the force plate apart from the monopod world"),
}

#: Functions over the limit: "path:name" → (lines now, why it is long or what would split it).
LONG_FUNCTIONS = {
    "common/datafiles.py:read_table": (63, "one schema check a column kind"),
    "ozawa/fingers/mujoco.py:mjcf": (75, "the model as one MJCF text, body by body"),
    "ozawa/fingers/bullet.py:run": (74, "the step loop, kept in one piece for speed"),
    "ozawa/tdm/routing.py:draw_routing": (73, "links, pulleys, tendons and sheaths drawn in turn"),
    "ozawa/paper/tables.py:statement_checks": (88, "one check a statement of the text; a table of checks would split it"),
    "takuma/report/figures.py:figure_monopod": (84, "the robot, its frames and its labels drawn in turn"),
    "takuma/report/figures.py:figure_jump_frames": (64, "one panel a routing, its argument checks first"),
    "takuma/sim/mujoco.py:mjcf": (66, "the model as one MJCF text, body by body"),
    "takuma/leg/robotfile.py:robot_from_dict": (70, "one check a section of the file"),
    "takuma/sim/bullet.py:_steps": (115, "the step loop of both wire models, kept in one piece for speed"),
    "takuma/paper/tables.py:table1_hypotheses": (67, "one hypothesis a block"),
    "takuma/paper/tables.py:construction_gap_search": (88, "the search and its table in one function"),
}


def modules():
    return sorted(PACKAGE.rglob("*.py"))


def functions(path: Path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node.name, node.end_lineno - node.lineno + 1


def test_no_module_grows_past_its_ceiling():
    sizes = {p.relative_to(PACKAGE).as_posix(): len(p.read_text().splitlines()) for p in modules()}
    too_long = {name: n for name, n in sizes.items() if n > LONG_MODULES.get(name, (MAX_MODULE_LINES,))[0]}
    assert not too_long, f"modules over {MAX_MODULE_LINES} lines or their listed ceiling: {too_long}"
    struck = sorted(name for name in LONG_MODULES if sizes.get(name, 0) <= MAX_MODULE_LINES)
    assert not struck, f"within the limit now, strike from LONG_MODULES: {struck}"


def test_no_function_grows_past_its_ceiling():
    sizes = {}
    for path in modules():
        for name, lines in functions(path):
            key = f"{path.relative_to(PACKAGE).as_posix()}:{name}"
            sizes[key] = max(lines, sizes.get(key, 0))
    too_long = {key: n for key, n in sizes.items() if n > LONG_FUNCTIONS.get(key, (MAX_FUNCTION_LINES,))[0]}
    assert not too_long, f"functions over {MAX_FUNCTION_LINES} lines or their listed ceiling: {too_long}"
    struck = sorted(key for key in LONG_FUNCTIONS if sizes.get(key, 0) <= MAX_FUNCTION_LINES)
    assert not struck, f"within the limit now, strike from LONG_FUNCTIONS: {struck}"


@pytest.mark.parametrize("ceilings", [LONG_MODULES, LONG_FUNCTIONS])
def test_every_exception_gives_a_reason(ceilings):
    assert all(isinstance(lines, int) and reason for lines, reason in ceilings.values())
