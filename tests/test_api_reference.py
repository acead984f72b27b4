"""The book's API reference (book/api*.md) has one ``automodule`` per public module
of ``repro``, so a new module cannot be left out of it, and the pages it needs are
in the table of contents (the book builds only the files listed there)."""

import ast
import re
from pathlib import Path

import repro

PACKAGE = Path(repro.__file__).resolve().parent
BOOK = PACKAGE.parents[1] / "book"
PAGES = ("api", "api_common", "api_takuma", "api_ozawa")


def defines_code(path: Path) -> bool:
    """Whether the module at ``path`` defines a function or a class."""
    return any(isinstance(node, (ast.FunctionDef, ast.ClassDef)) for node in ast.parse(path.read_text()).body)


def public_modules() -> set[str]:
    modules = set()
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        if parts[-1] == "__init__" and defines_code(path):
            parts = parts[:-1]  # a package with code of its own is a module too (repro.cli: main)
        if not parts or any(part.startswith("_") for part in parts):
            continue
        modules.add(".".join(("repro", *parts)))
    return modules


def documented_modules() -> list[str]:
    text = "\n".join((BOOK / f"{page}.md").read_text() for page in PAGES)
    return re.findall(r"^\.\. automodule:: (\S+)$", text, flags=re.MULTILINE)


def test_every_public_module_has_one_entry():
    documented = documented_modules()
    assert len(documented) == len(set(documented)), "a module is documented twice"
    assert set(documented) == public_modules()


def test_api_pages_are_in_the_table_of_contents():
    toc = (BOOK / "_toc.yml").read_text()
    for page in PAGES:
        assert re.search(rf"^\s*- file: {page}$", toc, flags=re.MULTILINE), page
