import numpy as np
import pandas as pd
import pytest
from matplotlib.figure import Figure

from repro.common.errors import InvalidInputError
from repro.takuma.report.rig_figures import KNEE_ROUTINGS, REFERENCES, figure_knee_travel, figure_rig_traces

TIMES = np.array([0.0, 0.01, 0.1, 1.0])
TRACES = {"clamped trunk, welded foot": (TIMES, np.array([[0, 0], [0, -5.0], [0, -4.9], [0, -4.9]])),
          "clamped trunk, resting foot": (TIMES, np.array([[0, 0], [0, -2.0], [0, -30.0], [0, -12.0]]))}
SCORES = pd.DataFrame({"setup": list(TRACES), "rms_vs_eq2_n": [1.5, 4.0], "rms_vs_measured_n": [1.2, 3.0]})
LEVELS = {"Takuma Eq. (2)": -6.8, "wire statics": -4.9, "measured": -6.5}
PRINTED = {"designed": 33.5, "not designed": 40.4}
BASELINE = {"designed": (30.0, 70.0), "not designed": (20.0, 60.0)}
RUNS = pd.DataFrame({"routing": ["designed", "not designed"] * 2, "knee_path_mm": [30.0, 20.0, 28.0, 22.0],
                     "knee_path_angle_deg": [70.0, 60.0, 65.0, 68.0], "reach_angle_deg": [50.0, 55.0, 52.0, 58.0]})


def test_the_traces_and_the_scores_side_by_side_with_units():
    fig = figure_rig_traces(TRACES, SCORES, LEVELS, 1.0)
    assert isinstance(fig, Figure)
    trace, bars = fig.axes[:2]
    assert trace.get_xlabel().endswith("[s] (log scale)") and trace.get_ylabel().endswith("[N]")
    assert bars.get_xlabel().endswith("[N]")
    assert {t.get_text() for t in trace.texts} >= set(REFERENCES)
    # The caught leg's reading below the axes is named in words, the other's is not.
    assert any(t.get_text().startswith("clamped trunk, resting foot: down to -30 N") for t in trace.texts)
    assert not any(t.get_text().startswith("clamped trunk, welded foot:") for t in trace.texts)


@pytest.mark.parametrize(("arguments", "name"), [
    ((None, SCORES, LEVELS, 1.0), "traces"),
    (({"a": (TIMES, np.zeros(4))}, SCORES, LEVELS, 1.0), "traces"),
    (({"a": "trace"}, SCORES, LEVELS, 1.0), "traces"),
    ((TRACES, SCORES.drop(columns="rms_vs_eq2_n"), LEVELS, 1.0), "scores"),
    ((TRACES, pd.DataFrame(), LEVELS, 1.0), "scores"),
    ((TRACES, SCORES, {"measured": -6.5}, 1.0), "references"),
    ((TRACES, SCORES, {**LEVELS, "measured": float("nan")}, 1.0), "references"),
    ((TRACES, SCORES, LEVELS, 0.0), "near_n"),
    ((TRACES, SCORES, LEVELS, "near"), "near_n"),
])  # fmt: skip
def test_bad_rig_traces_input_is_refused_naming_it(arguments, name):
    with pytest.raises(InvalidInputError, match=name):
        figure_rig_traces(*arguments)


def test_one_panel_per_routing_of_fig7_with_units():
    fig = figure_knee_travel(PRINTED, BASELINE, RUNS, RUNS.drop(columns="reach_angle_deg"))
    assert isinstance(fig, Figure)
    assert [ax.get_title() for ax in fig.axes] == [f"{n} routing (Fig. 7: {PRINTED[n]:.1f} mm)" for n in KNEE_ROUTINGS]
    assert all(ax.get_xlabel().endswith("[mm]") and "[deg]" in ax.get_ylabel() for ax in fig.axes)


@pytest.mark.parametrize(("arguments", "name"), [
    (({"designed": 33.5}, BASELINE, RUNS, RUNS), "printed_mm"),
    (({**PRINTED, "designed": -1.0}, BASELINE, RUNS, RUNS), "printed_mm"),
    ((PRINTED, None, RUNS, RUNS), "baseline"),
    ((PRINTED, {**BASELINE, "designed": (30.0,)}, RUNS, RUNS), "baseline"),
    ((PRINTED, {**BASELINE, "designed": (30.0, "up")}, RUNS, RUNS), "baseline"),
    ((PRINTED, BASELINE, RUNS.drop(columns="reach_angle_deg"), RUNS), "grid"),
    ((PRINTED, BASELINE, RUNS, "runs"), "one_at_a_time"),
])  # fmt: skip
def test_bad_knee_travel_input_is_refused_naming_it(arguments, name):
    with pytest.raises(InvalidInputError, match=name):
        figure_knee_travel(*arguments)
