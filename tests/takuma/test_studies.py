from dataclasses import replace

import pytest

from repro.takuma import studies as experiments
from repro.takuma.data import load
from repro.takuma.leg.model import MonopodParameters
from repro.takuma.paper.tables import routing_points
from repro.takuma.sim.bullet import simulate_jump
from repro.takuma.sim.scene import Actuator


def test_parameters_survive_the_trip_through_a_task(params):
    assert MonopodParameters.from_dict(params.as_dict()) == params


@pytest.mark.parametrize("study", ["outcome_map", "robustness"])
def test_a_sweep_simulates_the_parameters_it_is_given(params, study):
    other = replace(params, tension=12.0, jump_posture=tuple(v + 0.02 for v in params.jump_posture))
    if study == "outcome_map":
        frame = experiments.outcome_map(other, step=0.005, half_width=0.0, cache_dir=None, serial=True, progress=False)
        row = frame.iloc[0]
        hip = load("takuma2020_jumps.csv").set_index("trial").loc["successful", ["xh_m", "yh_m"]].to_numpy(float)
        points = {p: routing_points(p, (row.xk_m, row.yk_m), hip) for p in (params, other)}
    else:
        frame = experiments.robustness(other, {"tension": (12.0,)}, cache_dir=None, serial=True, progress=False)
        row = frame.iloc[0]
        points = {p: experiments.jump_designs(p)["paper, designed"] for p in (params, other)}
    expected = {p: simulate_jump(p, points[p], actuator=Actuator(tension=12.0))[0].apex_rise_m for p in (params, other)}
    # The task rounds the routing to 1e-12 m; the parameters move the apex by millimetres.
    assert abs(expected[other] - expected[params]) > 1e-3
    assert row.apex_rise_m == pytest.approx(expected[other], rel=1e-8)


# ------------------------------------------------------------ bad input at the boundary

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from repro.common.errors import InvalidInputError  # noqa: E402

anything = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=4),
    st.lists(st.floats(allow_nan=True), max_size=5),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
)

GOOD = {"knee": [-0.01, 0.09], "hip": [-0.03, 0.23]}


@settings(max_examples=40, deadline=None)
@given(key=st.sampled_from(["knee", "hip", "points", "params", "wire", "timestep", "tension", "friction"]), value=anything)
def test_jump_task_runs_or_refuses_any_entry(key, value):
    """Whatever one entry holds, the task runs or is refused with InvalidInputError
    (never a TypeError, a PyBullet error or a NaN deep inside)."""
    task = {"points": value} if key == "points" else dict(GOOD, **{key: value})
    try:
        result = experiments.jump_task(task)
    except InvalidInputError:
        return
    assert set(result) >= {"lifted_off", "push_angle_deg"}


@pytest.mark.parametrize(
    "task, message",
    [
        ("knee", "task must be a dict"),
        ({"knee": [0.0, 0.1]}, "lacks"),
        (dict(GOOD, colour="red"), "unknown keys"),
        (dict(GOOD, params={"tension": 10}), "params"),
        (dict(GOOD, wire="rope"), "wire"),
        (dict(GOOD, timestep=1.0), "timestep"),
        (dict(GOOD, knee=[float("nan"), 0.1]), "task knee"),
        ({"points": [[0, 0]] * 3}, "task points"),
    ],
)
def test_jump_task_names_what_is_wrong(task, message):
    with pytest.raises(InvalidInputError, match=message):
        experiments.jump_task(task)


@pytest.mark.parametrize(
    "keywords, message",
    [
        ({"pulley": "ankle"}, "pulley"),
        ({"half_width": -0.01}, "half_width"),
        ({"half_width": 1.0}, "half_width"),
        ({"step": 0.0}, "step"),
        ({"step": 1e-6}, "step"),
        ({"count": 1}, "count"),
        ({"count": 10**4}, "count"),
        ({"count": 2.5}, "count"),
    ],
)
def test_pulley_grid_bounds(keywords, message):
    with pytest.raises(InvalidInputError, match=message):
        experiments.pulley_grid(None, **keywords)


def test_pulley_grid_counts_and_centres(params):
    xs, ys = experiments.pulley_grid(params, "hip", half_width=0.02, count=41)
    assert len(xs) == len(ys) == 41
    hip = load("takuma2020_jumps.csv").set_index("trial").loc["successful", ["xh_m", "yh_m"]].to_numpy(float)
    assert xs[20] == pytest.approx(hip[0]) and ys[20] == pytest.approx(hip[1])
    assert np.diff(xs) == pytest.approx(np.full(40, 0.001))
    # The step form gives the book's 15 × 15 knee grid.
    assert len(experiments.knee_grid(params)[0]) == 15


def test_outcome_map_over_the_hip_moves_the_hip(params):
    frame = experiments.outcome_map(params, pulley="hip", half_width=0.01, count=2, cache_dir=None, serial=True, progress=False)
    assert list(frame.columns[:2]) == ["xh_m", "yh_m"] and len(frame) == 4
    assert frame.apex_rise_m.nunique() == 4  # each hip position is its own jump


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: experiments.jump_designs("paper"), "params"),
        (lambda: experiments.timestep_convergence(None, steps=()), "steps"),
        (lambda: experiments.timestep_convergence(None, steps=(1.0,)), "steps"),
        (lambda: experiments.robustness(None, {"colour": (1,)}), "colour"),
        (lambda: experiments.robustness(None, {"tension": ()}), "tension"),
        (lambda: experiments.robustness(None, {"tension": "high"}), "tension"),
        (lambda: experiments.robustness(None, {"tension": (float("nan"),)}), "tension"),
        (lambda: experiments.robustness_summary([1, 2]), "DataFrame"),
        (lambda: experiments.vertical_counts(pd.DataFrame({"routing": ["a"]})), "vertical"),
    ],
)
def test_public_functions_name_a_bad_argument(call, message):
    with pytest.raises(InvalidInputError, match=message):
        call()


def test_the_robustness_study_is_bounded_in_jumps_before_any_runs(monkeypatch):
    class Started(Exception):
        pass

    def started(*args, **kwargs):
        raise Started

    monkeypatch.setattr(experiments.sweep, "run", started)
    routings = len(experiments.jump_designs())
    most = experiments.MAX_ROBUSTNESS_JUMPS // routings
    with pytest.raises(Started):
        experiments.robustness(None, {"tension": [10.0] * (most // 2), "friction": [1.0] * (most - most // 2)})
    with pytest.raises(InvalidInputError, match=f"{routings * (most + 1)} jumps.*MAX_ROBUSTNESS_JUMPS"):
        experiments.robustness(None, {"tension": [10.0] * (most // 2), "friction": [1.0] * (most - most // 2 + 1)})
    with pytest.raises(InvalidInputError, match="jumps"):
        experiments.robustness(None, {"tension": [10.0] * 10**7})
    assert experiments.MAX_ROBUSTNESS_JUMPS >= routings * sum(len(values) for values in experiments.ROBUSTNESS.values())


# ------------------------------------------------------------ the conclusion's limitations

from repro.takuma.paper.tables import force_table  # noqa: E402


def test_the_limitations_fit_starts_from_the_existing_statics_and_improves_on_its_grid(params):
    fit = experiments.limitations_fit(params, "wire", "pull", radius_count=3, friction_count=3)
    forces = force_table(params)
    assert fit["rows"].pins_fy_n.to_numpy() == pytest.approx(forces.wire_fy_n.to_numpy(), abs=1e-12)
    assert fit["rms_fy_n_pins"] == pytest.approx(float(np.sqrt(np.mean((forces.wire_fy_n - forces.measured_fy_n) ** 2))))
    # Fx in Table 3's reading: the printed Fx is the ground's reaction, −1 × the toe's push.
    table3 = forces[forces.measured_fx_n.notna()]
    residuals = np.r_[forces.wire_fy_n - forces.measured_fy_n, table3.wire_fx_n + table3.measured_fx_n]
    assert fit["rms_n_pins"] == pytest.approx(float(np.sqrt(np.mean(residuals**2))))
    pins = fit["grid"].set_index(["radius_m", "friction"]).loc[(0.0, 0.0)]
    assert pins.rms_n == pytest.approx(fit["rms_n_pins"])
    assert fit["rms_n"] <= fit["grid"].rms_n.min() + 1e-12
    assert experiments.LIMIT_RADIUS[0] <= fit["radius_m"] <= experiments.LIMIT_RADIUS[1]
    assert experiments.LIMIT_FRICTION[0] <= fit["friction"] <= experiments.LIMIT_FRICTION[1]
    # Deterministic: the same call gives the same numbers.
    again = experiments.limitations_fit(params, "wire", "pull", radius_count=3, friction_count=3)
    assert (again["radius_m"], again["friction"], again["rms_n"]) == (fit["radius_m"], fit["friction"], fit["rms_n"])


def test_friction_while_pulling_only_widens_the_gap_of_the_wire_statics(params):
    # The wire statics predicts less than was measured; friction when pulling lowers the
    # tension towards the foot further, so the fit leaves it at zero.
    fit = experiments.limitations_fit(params, "wire", "pull", radius_count=4, friction_count=3)
    assert fit["friction"] == 0.0 and fit["at_edge"]["friction"]


@pytest.mark.parametrize(
    ("keywords", "message"),
    [
        ({"statics": "pins"}, "statics"),
        ({"sliding": "slip"}, "sliding"),
        ({"radius_count": 1}, "radius_count"),
        ({"friction_count": 10**6}, "friction_count"),
        ({"radius_count": 2.5}, "radius_count"),
        ({"params": "paper"}, "params"),
    ],
)
def test_the_limitations_fit_names_a_bad_argument(keywords, message):
    with pytest.raises(InvalidInputError, match=message):
        experiments.limitations_fit(**keywords)
def test_every_variation_of_the_robustness_study_has_words():
    from repro.common.errors import InvalidInputError

    assert set(experiments.VARIATION_TEXTS) == set(experiments.ROBUSTNESS)
    assert experiments.variation_text("tension", 8.0) == "tension 8 N"
    assert experiments.variation_text("rise_time", 0.005) == "a rise time of 5 ms"  # the value in SI, the text in ms
    assert experiments.variation_text("free_speed", float("inf")) == "the cylinder's force vanishing at inf m/s"
    bad = (("speed", 1.0, "parameter"), ("friction", "high", "value"), ("friction", float("nan"), "value"),
           ("mass_scale", True, "value"))
    for parameter, value, match in bad:
        with pytest.raises(InvalidInputError, match=match):
            experiments.variation_text(parameter, value)


def test_the_best_thin_pin_is_the_grid_s_best_within_the_thin_radius():
    grid = pd.DataFrame({"radius_m": [0.0, 0.002, 0.004], "friction": [0.0, 0.1, 0.2], "rms_n": [2.0, 1.5, 0.5],
                         "rms_fy_n": [1.0, 1.0, 1.0]})  # fmt: skip
    # 0.004 m has the smallest RMS but is no thin pin (above THIN_PIN_RADIUS = 3 mm).
    assert experiments.best_thin_pin({"grid": grid}).radius_m == 0.002
    with pytest.raises(InvalidInputError, match="fit must be"):
        experiments.best_thin_pin(grid)
    with pytest.raises(InvalidInputError, match="no grid point"):
        experiments.best_thin_pin({"grid": grid[grid.radius_m > 0.003]})
