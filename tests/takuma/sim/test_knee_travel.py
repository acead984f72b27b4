import math

import numpy as np
import pandas as pd
import pytest

from repro.common.errors import InvalidInputError
from repro.takuma.sim import knee_travel
from repro.takuma.sim.bullet import simulate_jump


@pytest.fixture(scope="module")
def designed(params):
    return knee_travel.knee_routings(params)["designed"][0]


def test_runs_repeat_bit_for_bit(params, designed):
    first = knee_travel.knee_jump(params, designed, knee_delay_ms=20.0, com_offset_mm=5.0, friction=0.5)[0]
    again = knee_travel.knee_jump(params, designed, knee_delay_ms=20.0, com_offset_mm=5.0, friction=0.5)[0]
    assert first == again


def test_the_baseline_is_the_books_jump(params, designed):
    result, _ = knee_travel.knee_jump(params, designed)
    reference, _ = simulate_jump(params, designed)
    assert result == reference.as_dict()


def test_a_task_simulates_every_input_it_carries(params, designed):
    values = {"trunk_mass_g": 60.0, "friction": 0.7, "free_speed_m_s": 2.0, "rise_time_ms": 5.0, "ankle_delay_ms": 10.0}
    task = {"points": designed.tolist(), "params": params.as_dict(), "reach_mm": 20.0, **values}
    expected = knee_travel.knee_jump(params, designed, reach_mm=20.0, **values)[0]
    assert knee_travel.knee_task(task) == expected
    assert expected != knee_travel.knee_jump(params, designed, reach_mm=20.0)[0]
    with pytest.raises(InvalidInputError):
        knee_travel.knee_task({**task, "stiffness": 1.0})


def test_sweeps_check_their_inputs(params):
    for bad in (None, {}, {"friction": []}, {"colour": [1.0]}, {"friction": [math.nan]}):
        with pytest.raises(InvalidInputError):
            knee_travel.knee_variations(params, bad, serial=True, cache_dir=None, progress=False)
        with pytest.raises(InvalidInputError):
            knee_travel.knee_sweep(params, bad, serial=True, cache_dir=None, progress=False)


def test_a_sweep_pairs_both_routings_on_one_robot(params):
    frame = knee_travel.knee_sweep(params, {"friction": [0.8], "knee_delay_ms": [0.0, 10.0]}, serial=True, cache_dir=None,
                              progress=False)  # fmt: skip
    assert len(frame) == 4
    assert list(frame.routing) == ["designed", "designed", "not designed", "not designed"]
    assert list(frame.combination) == [0, 1, 0, 1]
    assert list(frame.knee_delay_ms) == [0.0, 10.0, 0.0, 10.0] and set(frame.friction) == {0.8}
    assert set(frame.printed_knee_path_mm) == {33.5, 40.4}


def test_knee_reach_finds_the_first_crossing():
    class Fake:
        time = [0.0, 0.1, 0.2, 0.3]
        knee = [(0.0, 0.0), (0.0, 0.01), (0.02, 0.02), (0.05, 0.02)]

    assert knee_travel.knee_reach(Fake, 15.0) == {"reach_time_s": 0.2, "reach_angle_deg": pytest.approx(45.0)}
    assert knee_travel.knee_reach(Fake, 100.0) == {"reach_time_s": None, "reach_angle_deg": None}
    for bad in (0.0, -1.0, math.nan, "far"):
        with pytest.raises(InvalidInputError):
            knee_travel.knee_reach(Fake, bad)


def test_the_match_criteria():
    frame = pd.DataFrame(
        {
            "routing": ["designed", "designed", "not designed", "not designed", "not designed"],
            "printed_knee_path_mm": [33.5, 33.5, 40.4, 40.4, 40.4],
            "knee_path_mm": [30.0, 25.0, 40.0, 40.0, np.nan],
            "knee_path_angle_deg": [-20.0, 10.0, -80.0, 150.0, np.nan],
            "reach_angle_deg": [40.0, 0.0, 100.0, 170.0, 90.0],
        }
    )
    out = knee_travel.knee_matches(frame)
    assert list(out.matches) == [True, False, True, False, False]
    assert list(out.path_ok) == [True, False, True, True, False]
    assert list(out.reach_direction_ok) == [False, True, True, False, True]
    with pytest.raises(InvalidInputError):
        knee_travel.knee_matches(frame.drop(columns="reach_angle_deg"))
