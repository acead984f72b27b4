"""The layout's import rules, read from the source (every import statement, also
those inside functions): each paper's package stands alone, what they share
depends on neither, and inside each paper a floor imports only its own floor and
those below it."""

import ast
from pathlib import Path

import pytest

import repro

PACKAGE = Path(repro.__file__).resolve().parent
FORBIDDEN = {"common": ("repro.takuma", "repro.ozawa"), "takuma": ("repro.ozawa",), "ozawa": ("repro.takuma",)}


def imported_modules(path: Path) -> set[str]:
    modules = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            modules.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            modules.add(node.module)
            # ``from repro import takuma`` imports the subpackage itself.
            modules.update(f"{node.module}.{alias.name}" for alias in node.names)
    return modules


@pytest.mark.parametrize("subpackage", sorted(FORBIDDEN))
def test_subpackages_import_only_what_the_layout_allows(subpackage):
    files = sorted((PACKAGE / subpackage).rglob("*.py"))
    assert files
    offending = {
        f"{path.relative_to(PACKAGE)} imports {module}"
        for path in files
        for module in imported_modules(path)
        if any(module == banned or module.startswith(banned + ".") for banned in FORBIDDEN[subpackage])
    }
    assert not offending


def test_the_rule_reader_sees_every_kind_of_import(tmp_path):
    source = tmp_path / "sample.py"
    source.write_text(
        "import repro.ozawa.tdm.mechanism\nfrom repro import takuma\ndef f():\n    from repro.ozawa.data import load\n"
    )
    assert {"repro.ozawa.tdm.mechanism", "repro.takuma", "repro.ozawa.data"} <= imported_modules(source)


def test_only_the_composing_modules_sit_at_the_top():
    top = sorted(path.name for path in PACKAGE.glob("*.py"))
    assert top == ["__init__.py", "__main__.py", "bridge.py", "figures.py", "status.py"]
    assert sorted(path.name for path in PACKAGE.iterdir() if path.is_dir() and path.name != "__pycache__") == [
        "cli", "common", "ozawa", "takuma"
    ]  # fmt: skip


#: The command line's modules: each paper's commands use only that paper, and what
#: they share uses neither paper nor either paper's commands.
CLI_RULES = {
    "cli/takuma.py": ("repro.ozawa", "repro.cli.ozawa"),
    "cli/ozawa.py": ("repro.takuma", "repro.cli.takuma"),
    "cli/shared.py": ("repro.takuma", "repro.ozawa", "repro.cli.takuma", "repro.cli.ozawa"),
}


@pytest.mark.parametrize("module", sorted(CLI_RULES))
def test_each_paper_s_commands_use_only_that_paper(module):
    imported = imported_modules(PACKAGE / module)
    offending = sorted(m for m in imported for banned in CLI_RULES[module] if m == banned or m.startswith(banned + "."))
    assert not offending, f"{module} imports {offending}"


#: Modules that must not import others of the same paper: each simulation engine
#: builds on the engine-neutral scene, never on the other engine.
ENGINE_RULES = {
    "takuma/sim/scene.py": ("repro.takuma.sim.bullet", "repro.takuma.sim.mujoco", "pybullet", "mujoco", "repro.common.bullet"),
    "takuma/sim/mujoco.py": ("repro.takuma.sim.bullet", "pybullet", "repro.common.bullet"),
    "takuma/sim/bullet.py": ("repro.takuma.sim.mujoco", "mujoco"),
    "takuma/sim/worlds.py": ("repro.takuma.sim.mujoco", "mujoco"),
    "takuma/sim/contacts.py": ("repro.takuma.sim.mujoco", "mujoco"),
    # The comparison of the two engines imports both; the figures of it neither.
    "takuma/report/engines.py": (
        "repro.takuma.sim.bullet",
        "repro.takuma.sim.mujoco",
        "pybullet",
        "mujoco",
        "repro.common.bullet",
    ),
    "ozawa/fingers/scene.py": (
        "repro.ozawa.fingers.bullet",
        "repro.ozawa.fingers.mujoco",
        "pybullet",
        "mujoco",
        "repro.common.bullet",
    ),
    "ozawa/fingers/mujoco.py": ("repro.ozawa.fingers.bullet", "pybullet", "repro.common.bullet"),
    "ozawa/fingers/bullet.py": ("repro.ozawa.fingers.mujoco", "mujoco"),
}


@pytest.mark.parametrize("module", sorted(ENGINE_RULES))
def test_neither_engine_builds_on_the_other(module):
    imported = imported_modules(PACKAGE / module)
    offending = sorted(m for m in imported for banned in ENGINE_RULES[module] if m == banned or m.startswith(banned + "."))
    assert not offending, f"{module} imports {offending}"


#: Each paper's floors, lowest first: a module imports modules of its paper only
#: from its own floor or a lower one.  Takuma: the leg (kinematics, statics, the
#: construction, the body, robot files) knows nothing of the paper; the paper's
#: numbers are read into the leg's records; the paper's tables recompute them; the
#: simulations build the printed routings; the studies run them; the report draws
#: and judges.  Ozawa: the printed numbers, then the theory of tendon-driven
#: mechanisms, the fingers built with it, the paper's tables, the report.
#: A floor may hold several parts (a tuple): Takuma's studies, the comparison of its two
#: engines and the design for the jump (the construction refined with simulated jumps)
#: stand on one floor.
FLOORS = {
    "takuma": ("leg", "data", "paper", "sim", ("studies", "engines", "jump_design"), "report"),
    "ozawa": ("data", "tdm", "fingers", "paper", "report"),
}


def floor_of(paper: str, module: str) -> int:
    """The floor of ``repro.<paper>.<part>[...]`` (``module`` dotted, or a path below the paper)."""
    part = module.replace("/", ".").removesuffix(".py").split(".")[0]
    for floor, parts in enumerate(FLOORS[paper]):
        if part == parts or isinstance(parts, tuple) and part in parts:
            return floor
    raise ValueError(f"{part} stands on no floor of {paper}")


def parts_of(paper: str) -> set[str]:
    """Every part of ``paper``'s floors."""
    return {part for parts in FLOORS[paper] for part in ((parts,) if isinstance(parts, str) else parts)}


def test_every_module_of_a_paper_stands_on_a_floor():
    for paper in FLOORS:
        parts = {path.relative_to(PACKAGE / paper).parts[0].removesuffix(".py") for path in (PACKAGE / paper).rglob("*.py")}
        assert parts - {"__init__"} == parts_of(paper), paper


@pytest.mark.parametrize("paper", sorted(FLOORS))
def test_no_floor_imports_one_above_it(paper):
    offending = []
    for path in sorted((PACKAGE / paper).rglob("*.py")):
        if path.name == "__init__.py" and path.parent == PACKAGE / paper:
            continue
        own = floor_of(paper, str(path.relative_to(PACKAGE / paper)))
        for module in imported_modules(path):
            prefix = f"repro.{paper}."
            if module.startswith(prefix) and floor_of(paper, module[len(prefix) :]) > own:
                offending.append(f"{path.relative_to(PACKAGE)} imports {module}")
    assert not offending


def test_the_floor_rule_sees_an_import_from_above(tmp_path):
    source = tmp_path / "sample.py"
    source.write_text("def f():\n    from repro.takuma.sim.bullet import Monopod\n")
    modules = imported_modules(source)
    assert any(floor_of("takuma", m.removeprefix("repro.takuma.")) > floor_of("takuma", "leg/model.py") for m in modules)


def test_parts_of_one_floor_share_it_and_an_unknown_part_has_none():
    assert floor_of("takuma", "engines.py") == floor_of("takuma", "studies.py") == floor_of("takuma", "sim/mujoco.py") + 1
    assert floor_of("takuma", "report.figures") == floor_of("takuma", "engines") + 1
    with pytest.raises(ValueError):
        floor_of("takuma", "nowhere.py")
