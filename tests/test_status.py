import inspect
import json
import re
from html import escape
from pathlib import Path

import pytest

from repro import status
from repro.common import status as common_status
from repro.common.errors import InvalidInputError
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


def test_an_entry_refuses_a_status_or_cause_outside_the_vocabulary():
    Entry = common_status.Entry
    for old in ("differs", "not reproducible", None, 3):
        with pytest.raises(InvalidInputError, match="status must be one of"):
            Entry("p", "item", old, "finding", "intro", "findings")
    for disagreement in common_status.NEEDS_CAUSE:  # a disagreement needs a cause of the vocabulary
        for cause in ("", "a bad day", None):
            with pytest.raises(InvalidInputError, match="cause of a"):
                Entry("p", "item", disagreement, "finding", "intro", "findings", cause)
        assert Entry("p", "item", disagreement, "finding", "intro", "findings", common_status.TYPO).cause == "typo"
    with pytest.raises(InvalidInputError, match="cause must be empty"):
        Entry("p", "item", common_status.REPRODUCED, "finding", "intro", "findings", common_status.TYPO)
    for field in range(6):  # every text but the cause is required, the anchor too: a verdict links to a section
        values = ["p", "item", common_status.REPRODUCED, "finding", "intro", "findings"]
        values[field] = values[field] if field == 2 else ""
        if field != 2:
            with pytest.raises(InvalidInputError, match="must be a non-empty text"):
                Entry(*values)
    with pytest.raises(InvalidInputError, match="assumes must be a text"):
        Entry("p", "item", common_status.REPRODUCED, "finding", "intro", "findings", "", None)


def test_the_vocabulary_has_the_eight_statuses_and_every_one_a_meaning():
    assert list(common_status.STATUSES) == [
        "reproduced", "contradicted by the recomputation", "paper inconsistent with itself", "inconsistent as extracted",
        "cannot be recomputed", "regenerated, nothing to compare", "nothing to reproduce", "beyond the paper",
    ]  # fmt: skip
    assert set(common_status.STATUS_MEANINGS) == set(common_status.STATUSES)
    assert set(common_status.CAUSE_MEANINGS) == set(common_status.CAUSES)
    assert "not identified" in common_status.CAUSES


def test_the_table_has_a_cause_exactly_for_each_disagreement(table):
    needs = table.status.isin(common_status.NEEDS_CAUSE)
    assert table[needs].cause.isin(list(common_status.CAUSES)).all()
    assert (table[~needs].cause == "").all()


def test_the_first_screen_counts_statuses_and_causes_and_says_the_bottom_line(table):
    findings = status.findings_html(table)
    causes = status.cause_counts(table)
    assert causes.to_numpy().sum() == (table.cause != "").sum()
    for paper in table.paper.unique():
        line = status.bottom_line(table, paper)
        assert line.startswith(f"<b>{escape(paper)}</b>") and line.endswith(".") and line in findings
    for cause in set(table.cause) - {""}:
        assert status.cause_badge(cause) in findings
    with pytest.raises(InvalidInputError, match="cause must be one of"):
        status.cause_badge("bad luck")
    with pytest.raises(InvalidInputError, match="paper must be one of"):
        status.bottom_line(table, "Nobody 1999")
    with pytest.raises(InvalidInputError, match="frame must be a status_table"):
        status.status_counts("table")
    legend = status.legend_html()
    assert all(status.badge(s) in legend for s in common_status.STATUSES)


def test_the_simulated_verdicts_say_what_the_simulation_assumed(table):
    simulated = table[table.link.str.startswith(("simulation.html", "contradictions.html"))]
    assert len(simulated) and (simulated.assumes.str.contains("masses") & simulated.assumes.str.contains("friction")).all()
    findings = status.findings_html(table)
    for row in simulated.itertuples():
        if row.status != common_status.REPRODUCED:
            assert escape(row.assumes) in findings


def test_the_findings_and_the_table_list_every_item_once(table):
    findings, html = status.findings_html(table), status.status_html(table)
    for row in table.itertuples():
        assert html.count(f">{escape(row.item)}</a>") == 1
    counts = status.status_counts(table)
    assert counts.to_numpy().sum() == len(table)
    for paper in counts.index:
        assert f"<b>{escape(paper)}</b>" in findings


def test_every_equation_is_named_with_its_paper_and_no_matrix_is_a_python_list(table):
    """The book's notation: "Takuma Eq. (2)", "Ozawa Eq. (46)", never a bare "Eq. 2"
    (the book's own equations are (B1), (B2), …); matrices as text, not nested lists."""
    for row in table.itertuples():
        for text in (row.item, row.finding):
            bare = re.sub(r"(Takuma|Ozawa) Eqs?\. \(\d+\)((–|, | and )\(\d+\))*", "", text)
            assert "Eq." not in bare and "Eqs." not in bare, text
            assert "[[" not in text, text


def test_every_link_points_to_a_chapter_and_a_section_label_that_exist(table):
    for link in table.link:
        page, _, anchor = link.partition(".html")
        notebook = BOOK / f"{page}.ipynb"
        assert notebook.exists(), link
        assert anchor.startswith("#") and len(anchor) > 1, f"{link} lands on the top of a page, not on a section"
        markdown = [c for c in json.loads(notebook.read_text())["cells"] if c["cell_type"] == "markdown"]
        # a label `(name)=` on its own line, followed by a heading: the section it names
        assert any(re.search(rf"^\({re.escape(anchor[1:])}\)=\n#+ ", "".join(c["source"]), re.MULTILINE) for c in markdown), link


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
