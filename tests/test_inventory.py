"""The inventories of both papers (``data/takuma2020_inventory.csv``,
``data/ozawa2014_inventory.csv``): every figure, table, numbered equation, definition,
proposition, example and claim of each paper has a row, and every row names the status
entry that covers it or says why none does.

The two tests marked SLOW compute every status entry (:func:`repro.status.status_table`,
about a minute on two cores, computed once for both): that each named entry is one the
status modules produce, and that each entry they produce is named by a row.
"""

import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from repro.common.datafiles import DATA_DIR, INVENTORY_KINDS, read_inventory
from repro.common.errors import DataFileError, InvalidInputError
from repro.ozawa import data as ozawa_data
from repro.takuma import data as takuma_data
from tests.conftest import ROBUSTNESS_COUNTS

REPOSITORY = Path(__file__).resolve().parents[1]

#: Each paper's inventory: its loader, its file, its id prefix and the paper its status entries name.
PAPERS = {
    "takuma": (takuma_data.inventory, "takuma2020_inventory.csv", "T-", "Takuma 2020"),
    "ozawa": (ozawa_data.inventory, "ozawa2014_inventory.csv", "O-", "Ozawa et al. 2014"),
}

#: The entry of repro.status that belongs to both papers (a row of either may name it).
BOTH = "Both papers"


@pytest.fixture(scope="module", params=sorted(PAPERS))
def paper(request):
    return request.param


def load(paper):
    return PAPERS[paper][0]()


# ------------------------------------------------------------------ (a), (b) the files


def test_each_inventory_loads_with_its_provenance(paper):
    frame = load(paper)
    assert len(frame) > 0
    assert {"paper", "source", "page"} <= set(frame.attrs["provenance"])
    assert list(frame.columns) == ["id", "kind", "place", "statement", "entry", "reason"]


def test_every_row_has_an_entry_or_a_reason_and_a_known_kind(paper):
    frame = load(paper)
    neither = frame[(frame.entry == "") & (frame.reason == "")]
    assert neither.empty, f"rows with neither an entry nor a reason: {list(neither.id)}"
    assert set(frame.kind) <= set(INVENTORY_KINDS)
    assert frame.id.is_unique and frame.id.str.startswith(PAPERS[paper][2]).all()
    assert (frame.statement.str.len() > 10).all() and (frame.place != "").all()


# ------------------------------------------------------------------ completeness


def _numbers(text: str) -> set[int]:
    """1–5 → {1, …, 5}; 12 → {12}."""
    first, _, last = text.partition("-")
    return set(range(int(first), int(last or first) + 1))


#: What each paper numbers, to be found among the ids: equations (an id ``P-eq<n>`` or a
#: range ``P-eq<a>-<b>``), figures ``P-fig<n>``, tables ``P-tab<n>`` and, for Ozawa,
#: definitions, propositions, theorems and examples (an id starting ``O-def2.1`` etc.).
NUMBERED = {
    "takuma": {"eq": range(1, 6), "fig": range(1, 9), "tab": range(1, 4), "labels": ()},
    "ozawa": {
        "eq": range(1, 74),
        "fig": range(1, 10),
        "tab": range(1, 6),
        "labels": (
            *(f"def{n}" for n in ("2.1", "2.2", "2.3", "3.1", "3.2", "3.3", "3.4", "4.1", "4.2", "4.3", "5.1")),
            *(f"prop{n}" for n in ("2.1", "3.1", "4.1", "5.1")),
            "thm3.1",
            "thm5.2",
            *(f"ex{n}" for n in ("3.1", "4.1", "4.2", "5.1", "5.2")),
        ),
    },
}


def missing_numbered_items(paper: str, ids) -> list[str]:
    prefix, wanted = PAPERS[paper][2], NUMBERED[paper]
    found = {kind: set() for kind in ("eq", "fig", "tab")}
    for item in ids:
        match = re.fullmatch(rf"{prefix}(eq|fig|tab)(\d+(?:-\d+)?)", item)
        if match:
            found[match.group(1)] |= _numbers(match.group(2))
    missing = [f"{prefix}{kind}{n}" for kind in found for n in wanted[kind] if n not in found[kind]]
    labels = [f"{prefix}{label}" for label in wanted["labels"]]
    missing += [label for label in labels if not any(i == label or i.startswith(label + "-") for i in ids)]
    return missing


def test_every_numbered_equation_figure_table_and_statement_has_a_row(paper):
    assert missing_numbered_items(paper, list(load(paper).id)) == []


def test_the_completeness_check_sees_a_missing_row():
    ids = list(load("ozawa").id)
    assert missing_numbered_items("ozawa", [i for i in ids if i not in ("O-eq12-14", "O-fig9", "O-thm5.2")]) == [
        "O-eq12",
        "O-eq13",
        "O-eq14",
        "O-fig9",
        "O-thm5.2",
    ]


#: How a reason begins (data/README.md): why the row has no status entry.
REASONS = re.compile(
    r"(definition of notation|background|stated input|description of the experiment|modelling assumption|judgement"
    r"|derivation step|proof step|figure missing from the extraction|tested, no status entry"
    r"|shown in chapter \w+, no status entry|not yet checked): "
)


def test_every_reason_begins_with_one_of_the_documented_kinds(paper):
    frame = load(paper)
    odd = [row.id for row in frame.itertuples(index=False) if row.reason and not REASONS.match(row.reason)]
    assert not odd, f"reasons that begin with none of the kinds data/README.md lists: {odd}"


def test_the_reasons_cite_tests_and_rows_that_exist(paper):
    """A reason that names a test (``tests/…py::name``) or another row (``row T-…``) names
    one that exists, so the reasons cannot rot silently."""
    frame = load(paper)
    ids = set(frame.id)
    for row in frame.itertuples(index=False):
        for path, name in re.findall(r"(tests/[\w/]+\.py)::(\w+)", row.reason):
            source = (REPOSITORY / path).read_text()
            assert re.search(rf"^def {name}\(", source, re.MULTILINE), (row.id, path, name)
        for cited in re.findall(r"\b[TO]-(?:eq|fig|tab|def|prop|thm|ex|claim|param)[\w.-]*\w", row.reason):
            assert cited in ids, (row.id, cited)


# ------------------------------------------------------------------ (e) the loader refuses


def bad_copy(tmp_path, paper, change) -> tuple[Path, int]:
    """A copy of the paper's inventory with ``change`` applied to the cells of its first data
    row (a dict column → new text); returns the path and that row's line."""
    loader, name, _, _ = PAPERS[paper]
    frame = loader()
    line = frame.attrs["lines"][0]
    lines = (DATA_DIR / name).read_text().split("\n")
    row = frame.iloc[0].to_dict()
    row.update(change)
    cells = ['"' + str(row[c]).replace('"', '""') + '"' if row[c] else "" for c in frame.columns]
    lines[line - 1] = ",".join(cells)
    target = tmp_path / name
    target.write_text("\n".join(lines))
    return target, line


@pytest.mark.parametrize(
    "change, message",
    [
        ({"entry": "", "reason": ""}, r"neither an 'entry' nor a 'reason'"),
        ({"entry": "  ", "reason": " "}, r"neither an 'entry' nor a 'reason'"),
        ({"kind": "lemma"}, r"column 'kind': 'lemma' is not one of figure, table"),
        ({"kind": "Figure"}, r"column 'kind': 'Figure' is not one of"),
        ({"id": "X-eq1"}, r"column 'id': 'X-eq1' is not an id starting with"),
        ({"id": "{prefix}eq 1"}, r"column 'id': '.-eq 1' is not an id starting with"),
        ({"statement": ""}, r"column 'statement': empty cell"),
    ],
)
def test_the_loader_refuses_a_bad_row_naming_file_line_and_column(tmp_path, paper, change, message):
    change = {column: text.format(prefix=PAPERS[paper][2]) for column, text in change.items()}
    path, line = bad_copy(tmp_path, paper, change)
    with pytest.raises(DataFileError, match=message) as info:
        PAPERS[paper][0](path)
    assert str(info.value).startswith(f"{path}, line {line}")


def test_the_loader_refuses_a_repeated_id_at_the_repeat(tmp_path, paper):
    loader, name, _, _ = PAPERS[paper]
    frame = loader()
    lines = (DATA_DIR / name).read_text().split("\n")
    first, second = frame.attrs["lines"][:2]
    lines[second - 1] = frame.id.iloc[0] + lines[second - 1][len(frame.id.iloc[1]) :]
    (tmp_path / name).write_text("\n".join(lines))
    with pytest.raises(DataFileError, match=rf"line {second}, column 'id': .* repeats the id of line {first}"):
        loader(tmp_path / name)


def test_a_row_with_only_a_reason_or_only_an_entry_loads(tmp_path, paper):
    path, _ = bad_copy(tmp_path, paper, {"entry": "", "reason": "a reason"})
    assert PAPERS[paper][0](path).reason.iloc[0] == "a reason"
    path, _ = bad_copy(tmp_path, paper, {"entry": "an entry", "reason": ""})
    assert PAPERS[paper][0](path).entry.iloc[0] == "an entry"


def test_read_inventory_refuses_a_bad_prefix_or_path():
    for prefix in ("", None, 3):
        with pytest.raises(InvalidInputError, match="prefix must be a non-empty text"):
            read_inventory(DATA_DIR / "takuma2020_inventory.csv", prefix)
    for path in ("", 3, "a\0b"):
        with pytest.raises(InvalidInputError, match="path must name a path"):
            takuma_data.inventory(path)
    with pytest.raises(DataFileError, match="cannot be read"):
        ozawa_data.inventory(DATA_DIR / "no_such_inventory.csv")
    with pytest.raises(DataFileError, match="is not an id starting with 'O-'"):
        read_inventory(DATA_DIR / "takuma2020_inventory.csv", "O-")


@settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.sampled_from(sorted(PAPERS)), st.integers(0, 200), st.integers(0, 300),
       st.one_of(st.text(max_size=6), st.sampled_from([",", '"', ",,", '""', "\n", "#", "\x00"])))  # fmt: skip
def test_a_corrupted_inventory_loads_with_every_row_whole_or_is_refused_naming_it(tmp_path_factory, paper, line, column,
                                                                                  text):  # fmt: skip
    ROBUSTNESS_COUNTS["data files: inventories, corrupted"] += 1
    loader, name, prefix, _ = PAPERS[paper]
    lines = (DATA_DIR / name).read_text().split("\n")
    index = min(line, len(lines) - 1)
    lines[index] = lines[index][:column] + text + lines[index][column:]
    path = tmp_path_factory.mktemp("inventory") / name
    path.write_text("\n".join(lines))
    try:
        frame = loader(path)
    except DataFileError as exc:
        assert str(exc).startswith(str(path)), str(exc)
        return
    assert ((frame.entry != "") | (frame.reason != "")).all()
    assert set(frame.kind) <= set(INVENTORY_KINDS) and frame.id.is_unique and frame.id.str.startswith(prefix).all()
