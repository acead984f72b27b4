import inspect
import json
import re
from html import escape
from pathlib import Path

import pytest

from repro import status
from repro.common import status as common_status
from repro.common.memo import DISABLE_VARIABLE
from repro.ozawa.report import status as ozawa_status
from repro.takuma.report import status as takuma_status
from tests import test_inventory as inventory

BOOK = Path(__file__).resolve().parents[1] / "book"

# Built once per pytest-xdist worker that runs these tests (which may run other
# files' tests between them); the studies inside are computed once in all
# (repro.common.memo: a second worker waits for the first's result).
@pytest.fixture(scope="session")
def table():
    # The status table runs the studies that the chapters show, on the same code and
    # arguments: it reads and fills their store instead of simulating them again.
    with pytest.MonkeyPatch.context() as patch:
        patch.delenv(DISABLE_VARIABLE)
        return status.status_table()


def test_every_entry_function_is_in_the_table(table):
    for module, composer in ((takuma_status, "ENTRIES"), (ozawa_status, "ozawa_entries")):
        makers = [name for name, _ in inspect.getmembers(module, inspect.isfunction) if name.endswith("_entry")]
        makers += [name for name, _ in inspect.getmembers(module, inspect.isfunction) if name.endswith("_entries")]
        source = inspect.getsource(module)
        used = source[source.index(composer) :]
        assert all(name in used for name in makers), (module.__name__, makers)
    assert set(table.status) <= set(common_status.STATUSES)


def test_each_claim_has_one_row(table):
    assert not table.duplicated(["paper", "item"]).any()


def test_an_entry_refuses_a_status_that_is_not_one_of_the_six():
    with pytest.raises(ValueError, match="status must be one of"):
        common_status.Entry("p", "item", "differs", "finding", "intro", "")


def test_the_findings_and_the_table_list_every_item_once(table):
    findings, html = status.findings_html(table), status.status_html(table)
    for row in table.itertuples():
        assert html.count(f">{escape(row.item)}</a>") == 1
    counts = status.status_counts(table)
    assert counts.to_numpy().sum() == len(table)
    for paper in counts.index:
        assert f"<b>{paper}.</b>" in findings


def test_every_equation_is_named_with_its_paper_and_no_matrix_is_a_python_list(table):
    """The book's notation: "Takuma Eq. (2)", "Ozawa Eq. (46)", never a bare "Eq. 2"
    (the book's own equations are (B1), (B2), …); matrices as text, not nested lists."""
    for row in table.itertuples():
        for text in (row.item, row.finding):
            bare = re.sub(r"(Takuma|Ozawa) Eqs?\. \(\d+\)((–|, | and )\(\d+\))*", "", text)
            assert "Eq." not in bare and "Eqs." not in bare, text
            assert "[[" not in text, text


def test_every_link_points_to_a_chapter_and_label_that_exist(table):
    for link in table.link:
        page, _, anchor = link.partition(".html")
        notebook = BOOK / f"{page}.ipynb"
        assert notebook.exists(), link
        if anchor:
            text = "".join("".join(c["source"]) for c in json.loads(notebook.read_text())["cells"])
            assert f"({anchor.lstrip('#')})=" in text, link


# ------------------------------------------------------------- the papers' inventories (data/*_inventory.csv)


@pytest.mark.parametrize("paper", sorted(inventory.PAPERS))
def test_every_entry_an_inventory_row_names_is_one_the_status_modules_produce(paper, table):
    name = inventory.PAPERS[paper][3]
    items = set(table.item[table.paper.isin([name, inventory.BOTH])])
    unknown = sorted(set(inventory.load(paper).entry) - {""} - items)
    assert not unknown, f"entries named in the {paper} inventory that no status module produces: {unknown}"


def test_every_status_entry_is_named_by_an_inventory_row(table):
    named = {inventory.PAPERS[paper][3]: set(inventory.load(paper).entry) for paper in inventory.PAPERS}
    named[inventory.BOTH] = set().union(*named.values())
    unnamed = sorted(f"{r.paper}: {r.item}" for r in table.itertuples() if r.item not in named.get(r.paper, set()))
    assert not unnamed, f"status entries no inventory row names: {unnamed}"
