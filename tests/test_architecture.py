"""The layout's import rules, read from the source (every import statement, also
those inside functions): each paper's package stands alone, and what they share
depends on neither."""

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
    source.write_text("import repro.ozawa.mechanism\nfrom repro import takuma\ndef f():\n    from repro.ozawa.data import load\n")
    assert {"repro.ozawa.mechanism", "repro.takuma", "repro.ozawa.data"} <= imported_modules(source)


def test_only_the_composing_modules_sit_at_the_top():
    top = sorted(path.name for path in PACKAGE.glob("*.py"))
    assert top == ["__init__.py", "__main__.py", "bridge.py", "cli.py", "figures.py", "status.py"]
    assert sorted(path.name for path in PACKAGE.iterdir() if path.is_dir() and path.name != "__pycache__") == [
        "common", "ozawa", "takuma"
    ]  # fmt: skip


#: Modules that must not import others of the same paper: each simulation engine
#: builds on the engine-neutral scene, never on the other engine.
ENGINE_RULES = {
    "takuma/scene.py": ("repro.takuma.simulation", "repro.takuma.mujoco_monopod", "pybullet", "mujoco", "repro.common.bullet"),
    "takuma/mujoco_monopod.py": ("repro.takuma.simulation", "pybullet", "repro.common.bullet"),
    "takuma/simulation.py": ("repro.takuma.mujoco_monopod", "mujoco"),
    "ozawa/finger_scene.py": ("repro.ozawa.finger_simulation", "repro.ozawa.finger_mujoco", "pybullet", "mujoco",
                              "repro.common.bullet"),
    "ozawa/finger_mujoco.py": ("repro.ozawa.finger_simulation", "pybullet", "repro.common.bullet"),
    "ozawa/finger_simulation.py": ("repro.ozawa.finger_mujoco", "mujoco"),
}


@pytest.mark.parametrize("module", sorted(ENGINE_RULES))
def test_neither_engine_builds_on_the_other(module):
    imported = imported_modules(PACKAGE / module)
    offending = sorted(m for m in imported for banned in ENGINE_RULES[module] if m == banned or m.startswith(banned + "."))
    assert not offending, f"{module} imports {offending}"
