import numpy as np
import pandas as pd
import pytest

from repro.takuma.data import load
from repro.takuma.leg.design import construct
from repro.takuma.leg.statics import forward_force
from repro.takuma.paper import tables
from repro.takuma.paper.routings import construction_gap_search, construction_gaps
from repro.takuma.paper.tables import (
    READINGS,
    c3_tension_interval,
    force_table,
    printed_force,
    reading_scores,
    routing_points,
    table1,
    table1_hypotheses,
    table_coordinates,
    xi_hypotheses,
)


def test_table1_columns_and_printed_values():
    frame = table1()
    assert list(frame.columns) == [
        "fy_n", "c1_mm", "c2_mm", "c3_mm", "c1_paper_mm", "c2_paper_mm", "c3_paper_mm",
        "c1_rel_err", "c2_rel_err", "c3_rel_err",
    ]  # fmt: skip
    printed = load("takuma2020_table1.csv")
    assert np.array_equal(frame["c1_paper_mm"], printed["c1_mm"])


def test_table1_row3_is_l4_fy_over_t(params):
    frame = table1()
    assert np.allclose(frame["c3_mm"], params.lengths[3] * np.abs(frame["fy_n"]) / params.tension * 1e3)


def test_table1_hypotheses():
    results = {h.name: h for h in table1_hypotheses()}
    assert results["stated"].cells_matched < 27
    assert results["wire statics"].cells_matched == 0
    holding = results["tension + posture"]
    assert holding.cells_matched == 27 and holding.within_printed_rounding
    low, high = c3_tension_interval()
    assert low <= holding.fitted["tension"] <= high
    assert high < 11.0  # T = 11 N exactly does not reproduce C3


def test_xi_column_formula():
    frame = xi_hypotheses().set_index("formula")
    assert frame.loc["atan2(-Fy, Fx)", "rows_matched"] == 5
    assert frame.loc["atan(Fx/Fy) (as printed)", "rows_matched"] == 0


def test_settled_reading_is_the_best(params):
    scores = reading_scores(params).set_index(["reading", "statics"])
    best = scores["rms_fy_vs_desired_n"].idxmin()
    assert best == ("straight", "paper")


@pytest.mark.parametrize("reading", READINGS)
def test_readings_put_the_wire_ends_on_their_links(params, reading):
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23), reading=reading)
    assert points.shape == (4, 2) and np.all(np.isfinite(points))


@pytest.mark.parametrize("statics", ["paper", "wire"])
def test_design_round_trips_through_table_coordinates(params, statics):
    design = construct(params, (0.2, -6.0), statics=statics)
    knee, hip = table_coordinates(params, design.points)
    wrench = printed_force(params, knee, hip, statics)
    assert abs(wrench.fx - 0.2) < 1e-9 and abs(wrench.fy + 6.0) < 1e-9
    direct = forward_force(routing_points(params, knee, hip), params.jump_posture, params.lengths, params.tension, statics)
    assert np.isclose(direct.fy, wrench.fy)


def test_force_table_has_every_printed_row():
    frame = force_table()
    assert len(frame) == len(load("takuma2020_table2.csv")) + len(load("takuma2020_table3.csv"))
    assert np.all(frame["paper_fy_n"] < 0) and np.all(frame["wire_fy_n"] < 0)


def test_printed_hips_lie_on_t1_only_with_fx_towards_the_heel():
    towards_heel = construction_gaps(fx_sign=-1)
    towards_toe = construction_gaps(fx_sign=1)
    assert np.all(towards_heel["hip_gap_mm"] <= 5 * np.sqrt(2) + 1e-9)
    table3 = towards_toe["table"] == "Table 3"
    assert np.sum(towards_toe.loc[table3, "hip_gap_mm"] > 5 * np.sqrt(2)) >= 3


def test_the_rounding_search_finds_a_construction_that_the_rounding_hides(params):
    # A construction printed the way the paper prints (whole centimetres, Fy to 0.1 N):
    # the search must find a construction inside every box, though the rounded hip
    # pulley alone no longer fixes P1.
    force = (-0.3, -5.46)
    design = construct(params, force, statics="paper", p1_along_t1=0.05, margin=np.inf)
    knee, hip = tables.table_coordinates(params, design.points)
    row = {"table": "Table 3", "row": 1, "desired_fx_n": 0.3, "desired_fy_n": -5.5,
           "knee": np.round(knee, 2), "hip": np.round(hip, 2)}  # fmt: skip
    found = construction_gap_search(params, routings=pd.DataFrame([row])).iloc[0]
    assert found.within_rounding and found.smallest_hip_gap_mm <= 5.0
    assert found.smallest_knee_gap_mm <= found.nearest_knee_gap_mm


def test_the_rounding_search_does_not_excuse_a_knee_pulley_far_off(params):
    force = (-0.3, -5.46)
    design = construct(params, force, statics="paper", p1_along_t1=0.05, margin=np.inf)
    knee, hip = tables.table_coordinates(params, design.points)
    row = {"table": "Table 3", "row": 1, "desired_fx_n": 0.3, "desired_fy_n": -5.5,
           "knee": np.round(knee, 2) + [0.02, 0.0], "hip": np.round(hip, 2)}  # fmt: skip
    found = construction_gap_search(params, routings=pd.DataFrame([row])).iloc[0]
    assert not found.within_rounding and found.smallest_knee_gap_mm > 10.0
