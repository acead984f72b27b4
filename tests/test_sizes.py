"""Modules and functions a reader can hold: at most :data:`MAX_MODULE_LINES` lines a
module and :data:`MAX_FUNCTION_LINES` a function of ``src/repro``, and chapters that
are thin: at most :data:`MAX_NOTEBOOK_FUNCTIONS` function definitions in all the
book's code cells, since a chapter's logic belongs in the tested library, and at most
:data:`MAX_VISIBLE_INPUTS` code inputs shown to the reader.  The modules and functions over
today are listed with their size now (argument checks at every public boundary
included), as a ceiling: each may shrink, none may grow,
and an entry no longer needed must be struck (the test says so), so the list only
gets shorter."""

import ast
import json
from pathlib import Path

import pytest

import repro

PACKAGE = Path(repro.__file__).resolve().parent
BOOK = PACKAGE.parents[1] / "book"
MAX_MODULE_LINES = 600
MAX_FUNCTION_LINES = 60
#: Function definitions (``def``, ``async def``, at any depth) in the code cells of all
#: the chapters together: a notebook sets up, calls and formats; what it computes is a
#: documented, tested function of ``repro``.
MAX_NOTEBOOK_FUNCTIONS = 10
#: Code inputs a reader sees without a toggle, in all the chapters together: only the
#: calls that show the method (a cell that builds and formats a table is tagged
#: ``hide-input``; a ``verbatim`` cell shows a file, not code).
MAX_VISIBLE_INPUTS = 30
#: Tags that keep a code cell's input out of the reader's way.
HIDDEN_INPUT_TAGS = {"hide-input", "remove-input", "remove-cell", "verbatim"}

#: Modules over the limit: path → (lines now, what would split it).
LONG_MODULES = {
}

#: Functions over the limit: "path:name" → (lines now, why it is long or what would split it).
LONG_FUNCTIONS = {
    "common/datafiles.py:read_table": (63, "one schema check a column kind"),
    "ozawa/fingers/mujoco.py:mjcf": (75, "the model as one MJCF text, body by body"),
    "ozawa/fingers/bullet.py:run": (74, "the step loop, kept in one piece for speed"),
    "ozawa/tdm/routing.py:draw_routing": (73, "links, pulleys, tendons and sheaths drawn in turn"),
    "ozawa/paper/statements.py:statement_checks": (88, "one check a statement of the text; a table of checks would split it"),
    "takuma/report/figures.py:figure_monopod": (84, "the robot, its frames and its labels drawn in turn"),
    "takuma/leg/robotfile.py:robot_from_dict": (70, "one check a section of the file"),
    "takuma/sim/bullet.py:_steps": (115, "the step loop of both wire models, kept in one piece for speed"),
    "takuma/paper/tables.py:table1_hypotheses": (67, "one hypothesis a block"),
    "takuma/paper/routings.py:construction_gap_search": (88, "the search and its table in one function"),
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


def notebook_functions(path: Path) -> list[str]:
    """The names of the functions defined in the code cells of the notebook at ``path``
    (nested ones and methods too), in order; IPython's ``%`` and ``!`` lines are left out."""
    names = []
    for cell in json.loads(path.read_text())["cells"]:
        if cell["cell_type"] != "code":
            continue
        source = "".join(cell["source"])
        code = "\n".join("" if line.lstrip().startswith(("%", "!")) else line for line in source.splitlines())
        tree = ast.parse(code)
        names += [node.name for node in ast.walk(tree) if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]
    return names


def test_the_chapters_define_few_functions():
    chapters = sorted(BOOK.glob("*.ipynb"))
    assert chapters
    defined = {path.name: names for path in chapters if (names := notebook_functions(path))}
    count = sum(map(len, defined.values()))
    assert count <= MAX_NOTEBOOK_FUNCTIONS, f"{count} functions in the chapters, at most {MAX_NOTEBOOK_FUNCTIONS}: {defined}"


def visible_inputs(path: Path) -> list[int]:
    """The indexes of the code cells of a chapter whose input the reader sees."""
    cells = json.loads(path.read_text())["cells"]
    return [index for index, cell in enumerate(cells) if cell["cell_type"] == "code"
            and not HIDDEN_INPUT_TAGS & set(cell.get("metadata", {}).get("tags", []))]  # fmt: skip


def test_the_chapters_show_only_the_code_of_their_method():
    shown = {path.name: cells for path in sorted(BOOK.glob("*.ipynb")) if (cells := visible_inputs(path))}
    count = sum(map(len, shown.values()))
    assert count <= MAX_VISIBLE_INPUTS, f"{count} visible code inputs, at most {MAX_VISIBLE_INPUTS}: {shown}"


def test_the_count_sees_every_definition_of_a_code_cell_and_nothing_else(tmp_path):
    cells = [
        {"cell_type": "markdown", "metadata": {}, "source": ["def not_code():\n", "    pass"]},
        {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
         "source": ["%matplotlib inline\n", "!echo def shell\n", "def one():\n", "    def inner():\n", "        pass\n",
                    "    return inner\n", "square = lambda x: x * x\n"]},
        {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
         "source": ["class Box:\n", "    def method(self):\n", "        pass\n", "async def later():\n", "    pass"]},
        {"cell_type": "raw", "metadata": {}, "source": ["def raw(): pass"]},
    ]  # fmt: skip
    path = tmp_path / "chapter.ipynb"
    path.write_text(json.dumps({"cells": cells, "metadata": {}, "nbformat": 4, "nbformat_minor": 5}))
    assert sorted(notebook_functions(path)) == ["inner", "later", "method", "one"]
