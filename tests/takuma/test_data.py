import numpy as np
import pytest

from repro.common.errors import DataFileError, InvalidInputError
from repro.takuma.data import load, takuma_parameters
from tests.common.test_datafiles import corrupt


def test_parameters(params):
    assert params.lengths == (0.135, 0.11, 0.1, 0.03)
    assert params.tension == 10.0


def test_the_papers_relative_errors_follow_from_its_own_columns():
    table2 = load("takuma2020_table2.csv")
    recomputed = 100 * np.abs(table2["measured_fy_n"] - table2["desired_fy_n"]) / np.abs(table2["desired_fy_n"])
    assert np.all(np.abs(recomputed - table2["fy_rel_error_pct"]) <= 0.05 + 1e-9)
    table3 = load("takuma2020_table3.csv")
    for axis in ("fx", "fy"):
        desired, measured = table3[f"desired_{axis}_n"], table3[f"measured_{axis}_n"]
        recomputed = 100 * np.abs(measured - desired) / np.abs(desired)
        assert np.all(np.abs(recomputed - table3[f"{axis}_rel_error_pct"]) <= 0.05 + 1e-9)


def test_parameter_with_wrong_unit(tmp_path):
    path = corrupt(tmp_path, "takuma2020_parameters.csv", "l4,0.03,m", "l4,30,mm")
    with pytest.raises(DataFileError, match=r"line 8, column 'unit': 'l4' must be in m"):
        takuma_parameters(path)


def test_missing_parameter(tmp_path):
    path = corrupt(tmp_path, "takuma2020_parameters.csv", "tension,10.0,N\n", "")
    with pytest.raises(DataFileError, match="'tension' must appear exactly once"):
        takuma_parameters(path)


def test_the_printed_jumps_are_read_once_for_every_caller():
    from repro.takuma.data import JUMP_TRIALS, load, printed_jump
    from repro.takuma.paper.tables import printed_jump_points, routing_points

    rows = load("takuma2020_jumps.csv").set_index("trial")
    for trial in JUMP_TRIALS:
        jump, row = printed_jump(trial), rows.loc[trial]
        assert jump.knee == (row.xk_m, row.yk_m) and jump.hip == (row.xh_m, row.yh_m)
        assert jump.designed == (trial == "successful") and jump.knee_path_mm == row.knee_path_mm
        points = printed_jump_points(takuma_parameters(), trial)
        assert np.array_equal(points, routing_points(takuma_parameters(), (row.xk_m, row.yk_m), (row.xh_m, row.yh_m)))
    assert printed_jump("successful").desired_fy_n == rows.loc["successful", "desired_fy_n"]
    with pytest.raises(InvalidInputError, match="trial"):
        printed_jump("lucky")


def test_the_printed_precision_of_a_column_follows_its_header():
    from repro.common.display import header
    from repro.takuma.data import printed_decimals

    assert printed_decimals(header("knee_x_m")) == 2 and printed_decimals("ξ [rad]") == 2
    assert printed_decimals("measured Fx [N]") == 2
    assert printed_decimals("measured Fy [N]") == 1 and printed_decimals("No.") == 1
    with pytest.raises(InvalidInputError, match="header"):
        printed_decimals(None)
