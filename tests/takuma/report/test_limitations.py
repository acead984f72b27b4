import pytest

from repro.common.errors import InvalidInputError
from repro.takuma.report.limitations import figure_limitations
from repro.takuma.studies import limitations_fit


@pytest.mark.parametrize("fits", [None, {}, [], ["fit"], [{"statics": "wire"}], [{}] * 4, "fits"])
def test_bad_fits_are_refused_naming_them(fits):
    with pytest.raises(InvalidInputError, match="fits"):
        figure_limitations(fits)


def test_one_panel_a_fit_and_the_comparison_below(params):
    fit = limitations_fit(params, radius_count=2, friction_count=2)
    fig = figure_limitations([fit])
    titles = [ax.get_title() for ax in fig.axes]
    assert any(title.startswith("(a) wire statics") for title in titles)
    assert any(title.startswith("(b) predicted against measured") for title in titles)
