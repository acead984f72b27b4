"""The book's tables and matrices: no index, fixed ids, no negative zero, bad input refused."""

import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from repro.common import display
from repro.common.errors import InvalidInputError


def test_table_has_no_index_and_fixed_ids():
    frame = pd.DataFrame({"routing": ["a", "b"], "force [N]": [1.25, -3.0]})
    first = display.table(frame, "forces", {"force [N]": "{:.1f}"})
    again = display.table(frame, "forces", {"force [N]": "{:.1f}"})
    assert first.html == again.html  # re-executing a chapter writes the same HTML
    assert "T_forces" in first.html
    assert "-3.0" in first.html and "1.2" in first.html and "1.25" not in first.html
    # The index is hidden: no row-heading cell holds the integers 0 and 1.
    assert 'class="row_heading' not in first.html
    assert first._repr_html_() == first.html
    assert repr(first).splitlines()[0].split() == ["routing", "force", "[N]"]
    assert repr(first).splitlines()[1].split() == ["a", "1.2"]  # the text shows the digits the HTML shows


def test_table_one_format_for_float_columns_only():
    frame = pd.DataFrame({"name": ["x"], "value": [2.0], "missing": [np.nan], "count": [4]})
    html = display.table(frame, "t1", "{:.3f}").html
    assert "2.000" in html and ">x<" in html and "–" in html
    assert ">4<" in html and "4.000" not in html  # a count stays an integer


@pytest.mark.parametrize("uuid", ["", "1abc", "a b", None])
def test_table_refuses_bad_uuid(uuid):
    with pytest.raises(InvalidInputError, match="uuid"):
        display.table(pd.DataFrame({"a": [1]}), uuid)


def test_table_refuses_unknown_format_column_and_non_frame():
    with pytest.raises(InvalidInputError, match="columns"):
        display.table(pd.DataFrame({"a": [1]}), "t", {"b": "{:.1f}"})
    with pytest.raises(InvalidInputError, match="DataFrame"):
        display.table([[1]], "t")


def test_matrix_latex_entries():
    assert display.matrix_latex([[1.0, -0.0], [0.5, -2.0]]) == r"\begin{bmatrix} 1 & 0 \\ 0.5 & -2 \end{bmatrix}"
    assert display.matrix_latex([1.0, 2.0]) == r"\begin{bmatrix} 1 \\ 2 \end{bmatrix}"  # a vector is a column
    assert display.matrix_latex([[-0.00004, 0.13694]], decimals=4) == r"\begin{bmatrix} 0.0000 & 0.1369 \end{bmatrix}"


@given(st.lists(st.floats(-1e3, 1e3), min_size=1, max_size=6), st.integers(0, 6))
def test_matrix_latex_never_prints_a_negative_zero(values, decimals):
    text = display.matrix_latex(values, decimals)
    entries = text.removeprefix(r"\begin{bmatrix} ").removesuffix(r" \end{bmatrix}").split(r" \\ ")
    assert len(entries) == len(values)
    for entry, value in zip(entries, values):
        assert not (entry.startswith("-") and float(entry) == 0.0)
        assert abs(float(entry) - value) <= 0.5 * 10.0**-decimals + 1e-9 * abs(value)


def test_matrices_side_by_side_with_unit():
    shown = display.matrices({"J": [[1, 2]], "R": np.eye(2)}, unit="m")
    assert shown.latex.startswith(r"J = \begin{bmatrix} 1 & 2 \end{bmatrix}\ \mathrm{m}, \qquad R = ")
    assert shown._repr_latex_().startswith("$$") and shown._repr_latex_().endswith("$$")
    assert display.matrix(np.eye(2), "I").latex == r"I = \begin{bmatrix} 1 & 0 \\ 0 & 1 \end{bmatrix}"


@pytest.mark.parametrize("values", [[], [[[1.0]]], [[np.nan]], "ab"])
def test_matrix_refuses_bad_values(values):
    with pytest.raises(InvalidInputError):
        display.matrix_latex(values)


def test_matrix_refuses_bad_decimals_and_names():
    with pytest.raises(InvalidInputError, match="decimals"):
        display.matrix_latex([1.0], decimals=-1)
    with pytest.raises(InvalidInputError, match="named"):
        display.matrices({})


def test_header_words_and_units():
    assert display.header("desired_fy_n") == "desired Fy [N]"
    assert display.header("fy_rel_error_pct") == "Fy rel error [%]"
    assert display.header("xi_rad") == "ξ [rad]"
    assert display.header("rows") == "rows"
    assert display.header("spin_deg_s") == "spin [°/s]"  # a two-word unit
    assert display.header("free_speed_m_s") == "free speed [m/s]"
    assert display.header("smallest_tip_stiffness_n_per_m") == "smallest tip stiffness [N/m]"
    assert display.header("Fy vs desired [N]") == "Fy vs desired [N]"  # already worded


def test_worded_renames_with_names_first():
    frame = display.worded(pd.DataFrame({"xk_m": [0.1], "row": [1]}), {"row": "routing"})
    assert list(frame.columns) == ["xk [m]", "routing"]


def test_split_table_repeats_the_key_and_keeps_every_column():
    frame = pd.DataFrame({"routing": ["a"], **{f"v{i}": [float(i)] for i in range(10)}})
    shown = display.split_table(frame, "wide", "routing", "{:.1f}", max_columns=4)
    assert shown.html.count("<table") == 4  # 10 values, 3 per part
    assert shown.html.count(">routing<") == 4
    assert all(f">{i}.0<" in shown.html for i in range(10))
    assert "T_wide-1" in shown.html and "T_wide-4" in shown.html
    with pytest.raises(InvalidInputError, match="key"):
        display.split_table(frame, "wide", "name")
    with pytest.raises(InvalidInputError, match="max_columns"):
        display.split_table(frame, "wide", "routing", max_columns=1)


def test_typeset_matrices_in_text():
    text = display.typeset_matrices("P = [[0.5, 0.5], [−0.5, -0.5]]: needs 2I; f = [1, 1]")
    assert r"\begin{bmatrix} 0.5 & 0.5 \\ -0.5 & -0.5 \end{bmatrix}" in text
    assert "[[" not in text and text.endswith("f = [1, 1]")  # a plain list is no matrix
    assert display.typeset_matrices("ragged [[1], [1, 2]]") == "ragged [[1], [1, 2]]"
    assert display.matrix_html([[1]]).startswith('<span class="mathjax_process">')
    with pytest.raises(InvalidInputError, match="text"):
        display.typeset_matrices(None)


def test_table_writes_no_negative_zero():
    frame = pd.DataFrame({"x [N]": [-0.001, -1.0], "y": [-0.0, 2.0]})
    html = display.table(frame, "zeros", "{:.2f}").html
    assert "-0.00" not in html and ">0.00<" in html and "-1.00" in html
    html = display.table(frame, "zeros", {"x [N]": "{:.1f}", "y": lambda v: f"{v:.0f}"}).html
    assert "-0" not in html.replace("-1.0", "")


def test_prose_helpers_word_what_a_sentence_glues():
    from repro.common.display import listing, power_of_ten

    assert listing(["a"]) == "a" and listing("ab") == "a and b" and listing("abc", last=" or ") == "a, b or c"
    assert listing(f"{n}" for n in (1, 2)) == "1 and 2"  # the chapters pass generators
    assert power_of_ten(4e-4) == "4·10⁻⁴" and power_of_ten(1e-9) == "10⁻⁹" and power_of_ten(0) == "0"
    with pytest.raises(InvalidInputError, match="at least one"):
        listing([])


def test_a_count_equal_to_its_total_reads_all_and_zero_reads_none():
    from repro.common.display import count_of

    assert count_of(3, 5, "rows") == "3 of 5 rows"
    assert count_of(3, 3, "printed hip pulleys") == "all three printed hip pulleys"
    assert count_of(23, 23, "rows") == "all 23 rows" and count_of(2, 2, "rows") == "both rows"
    assert count_of(0, 5, "rows") == "none of the five rows" and count_of(0, 2) == "neither of the two"
    assert count_of(1, 1, "rows") == "1 of 1 rows"  # no "all" of a single thing
    for args, name in (((4, 3), "count"), ((1, 0), "total"), ((1.0, 3), "count"), ((1, 3, 5), "noun")):
        with pytest.raises(InvalidInputError, match=name):
            count_of(*args)


def test_cell_text_writes_lists_as_tuples_and_never_a_negative_zero():
    assert display.cell_text([0.12345, -0.0001]) == "(0.123, 0)"
    assert display.cell_text([[1, 2], [3.25]], 1) == "(1, 2); (3.2)"
    assert display.cell_text(np.array([1.0, 2.0])) == "(1, 2)"
    assert [display.cell_text(v) for v in (True, np.False_, None, float("nan"), [], "text", 7)] == [
        "yes", "no", "–", "–", "–", "text", "7"
    ]  # fmt: skip
    assert display.cell_text(-0.0004, 3) == "0"
    with pytest.raises(InvalidInputError, match="decimals"):
        display.cell_text(1.0, -1)


def test_reader_table_words_the_headers_and_splits_on_the_key():
    frame = pd.DataFrame({"routing": ["a", "b"], "force_n": [1.23456, -0.0001], "count": [1, 2]}).set_index("routing")
    numbers = display.reader_table(frame, "demo", {"count": "how many"}, key="routing", decimals=2, max_columns=2)
    assert "routing" in numbers.html and "force [N]" in numbers.html and "how many" in numbers.html
    assert "1.23" in numbers.html and "-0.00" not in numbers.html and "demo-2" in numbers.html  # split, the index a column
    one = display.reader_table(frame, "demo", decimals=lambda header: 1 if "[N]" in header else 0)
    assert "1.2<" in one.html and "demo-1" not in one.html
    text = display.reader_table([{"design": "a", "q": [0.5, 0.25], "ok": True}], "t", key=("design",), text_cells=True)
    assert "(0.5, 0.25)" in text.html and "yes" in text.html
    with pytest.raises(InvalidInputError, match="key"):
        display.reader_table(frame, "demo", key="design")
    with pytest.raises(InvalidInputError, match="names"):
        display.reader_table(frame, "demo", ["count"])
    with pytest.raises(InvalidInputError, match="decimals"):
        display.reader_table(frame, "demo", decimals=1.5)


def test_the_texts_of_values_spans_vectors_and_components():
    assert display.values_text([0.5, 1, math.inf]) == "0.5, 1, ∞"
    assert display.span(pd.Series([2.0, np.nan, 1.25])) == "1.2 to 2.0"
    assert display.span([np.nan]) == "–" and display.span([3.0], "{:.0f}") == "3 to 3"
    assert display.vector_text([1.0, 1.0, 2.0]) == "(1, 1, 2)" and display.vector_text("none") == "none"
    assert display.computed_printed((1, 2), [1.0, 2.0]) == "(1, 2)" and display.computed_printed(3, 4) == "3 / 4"
    assert display.components((-0.001, 2.5)) == "0.00, 2.50"
    for call, match in ((lambda: display.values_text([]), "values"), (lambda: display.values_text(["a"]), "values"),
                        (lambda: display.values_text([math.nan]), "NaN"), (lambda: display.span([1.0], 3), "fmt"),
                        (lambda: display.components([math.inf]), "values"), (lambda: display.components([1.0], -1), "decimals"),
                        (lambda: display.vector_text([[1, 2], [3]]), "vector"),
                        (lambda: display.computed_printed(["a"], 1), "vector")):  # fmt: skip
        with pytest.raises(InvalidInputError, match=match):
            call()
