"""Jump metrics that cannot contradict themselves: a run lifts off when the body left
the ground *and* its centre of mass rose; one that does not says so, with every other
metric empty.  Checked on generated trajectories (no PyBullet: :func:`metrics` only
reads what a run recorded) against an independent statement of the rule, and once on
the simulated run that used to report a lift-off 0.1 m below its start.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from repro.common.errors import InvalidInputError, ReproError
from repro.takuma.sim.scene import LIFT_CLEARANCE, NO_LIFTOFF, JumpMetrics, Trajectory, metrics
from tests.conftest import ROBUSTNESS_COUNTS

FAST = settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck))
MASS = 0.113


def trajectory(sole, com_z, vz, *, com_x=None, knee=None, dt=1e-3, inertia=None, momentum=None) -> Trajectory:
    steps = len(sole)
    com_x = np.zeros(steps) if com_x is None else com_x
    knee = np.zeros((steps, 2)) if knee is None else knee
    return Trajectory(
        time=[k * dt for k in range(steps)],
        com=list(zip(com_x, com_z)),
        com_velocity=[(0.0, v) for v in vz],
        knee=[tuple(k) for k in knee],
        sole_height=list(sole),
        tension=[10.0] * steps,
        angular_momentum=list(np.zeros(steps) if momentum is None else momentum),
        inertia=list(np.full(steps, 1e-3) if inertia is None else inertia),
    )


def first_liftoff(sole, com_z, vz):
    """The rule, stated independently: the first step that leaves the ground moving up
    and from which, before the sole is back on the ground, the centre of mass gets
    higher than at firing; returns (that step, the end of its flight) or None."""
    for start in range(len(sole)):
        if sole[start] > LIFT_CLEARANCE and vz[start] > 0:
            stop = start
            while stop < len(sole) and sole[stop] > LIFT_CLEARANCE:
                stop += 1
            if max(com_z[start:stop]) > com_z[0]:
                return start, stop
    return None


height = st.floats(-0.002, 0.02, allow_nan=False)
runs = st.integers(2, 40).flatmap(
    lambda n: st.tuples(
        st.lists(st.one_of(height, st.sampled_from([0.0, LIFT_CLEARANCE, 2 * LIFT_CLEARANCE])), min_size=n, max_size=n),
        st.lists(st.floats(0.05, 0.4, allow_nan=False), min_size=n, max_size=n),
        st.lists(st.floats(-2.0, 2.0, allow_nan=False), min_size=n, max_size=n),
    )
)


@FAST
@given(runs)
def test_lift_off_means_the_body_left_the_ground_and_rose(run):
    ROBUSTNESS_COUNTS["simulation.metrics"] += 1
    sole, com_z, vz = run
    result = metrics(trajectory(sole, com_z, vz), MASS)
    expected = first_liftoff(sole, com_z, vz)
    assert result.lifted_off == (expected is not None)
    values = [v for k, v in result.as_dict().items() if k != "lifted_off"]
    if not result.lifted_off:
        assert result == NO_LIFTOFF and all(v is None for v in values)
        return
    assert all(isinstance(v, float) and math.isfinite(v) for v in values)
    lift, stop = expected
    assert result.liftoff_time_s == pytest.approx(lift * 1e-3)
    assert sole[lift] > LIFT_CLEARANCE and vz[lift] > 0  # left the ground, moving up
    assert result.apex_rise_m > 0 and result.apex_rise_m == pytest.approx(max(com_z[lift:stop]) - com_z[0])


@FAST
@given(runs, st.floats(-1.0, 1.0, allow_nan=False))
def test_the_outcome_does_not_depend_on_where_the_ground_frame_puts_the_body(run, shift):
    ROBUSTNESS_COUNTS["simulation.metrics"] += 1
    sole, com_z, vz = run
    base = metrics(trajectory(sole, com_z, vz), MASS)
    moved = metrics(trajectory(sole, [z + shift for z in com_z], vz, com_x=np.full(len(sole), shift)), MASS)
    assert base.lifted_off == moved.lifted_off
    if base.lifted_off:
        assert base.liftoff_time_s == moved.liftoff_time_s
        assert math.isclose(base.apex_rise_m, moved.apex_rise_m, rel_tol=1e-9, abs_tol=1e-9)


def test_a_toppling_robot_does_not_lift_off():
    # The sole swings up while the body falls; lying on the ground, the centre of mass
    # bounces up a little: the run that reported a lift-off with an apex rise of −0.1 m.
    steps = 300
    sole = np.concatenate((np.linspace(0.0, 0.07, 80), np.linspace(0.07, 0.0037, 80), np.full(140, 0.0037)))
    com_z = np.concatenate((np.linspace(0.188, 0.1, 160), np.linspace(0.092, 0.093, 140)))
    vz = np.gradient(com_z, 1e-3)
    assert vz[170] > 0 and sole[170] > LIFT_CLEARANCE  # the old rule's "lift-off"
    assert metrics(trajectory(sole, com_z, vz), MASS) == NO_LIFTOFF
    assert len(sole) == steps


def test_a_jump_lifts_off_at_the_first_step_off_the_ground():
    time = np.arange(0, 0.2, 1e-3)
    com_z = np.where(time < 0.02, 0.19 + 2 * time**2, 0.19 + 8e-4 + 0.08 * (time - 0.02) - 4.905 * (time - 0.02) ** 2)
    vz = np.gradient(com_z, 1e-3)
    sole = np.where(time < 0.021, 0.0, com_z - 0.19)
    result = metrics(trajectory(sole, com_z, vz), MASS)
    assert result.lifted_off and result.liftoff_time_s == pytest.approx(0.021)
    assert result.apex_rise_m == pytest.approx(com_z.max() - com_z[0])


@pytest.mark.parametrize(
    "fields",
    [
        dict(lifted_off=True, liftoff_time_s=0.1, apex_rise_m=-0.1, drift_m=0.0, push_angle_deg=0.0, spin_deg_s=0.0,
             knee_path_mm=1.0, knee_path_angle_deg=0.0),
        dict(lifted_off=True, liftoff_time_s=0.1, apex_rise_m=0.1, drift_m=None, push_angle_deg=0.0, spin_deg_s=0.0,
             knee_path_mm=1.0, knee_path_angle_deg=0.0),
        dict(lifted_off=True, liftoff_time_s=0.1, apex_rise_m=float("nan"), drift_m=0.0, push_angle_deg=0.0,
             spin_deg_s=0.0, knee_path_mm=1.0, knee_path_angle_deg=0.0),
        dict(lifted_off=True, liftoff_time_s=-0.1, apex_rise_m=0.1, drift_m=0.0, push_angle_deg=0.0, spin_deg_s=0.0,
             knee_path_mm=1.0, knee_path_angle_deg=0.0),
        dict(lifted_off=False, liftoff_time_s=None, apex_rise_m=0.1, drift_m=None, push_angle_deg=None, spin_deg_s=None,
             knee_path_mm=None, knee_path_angle_deg=None),
        dict(lifted_off="yes", liftoff_time_s=None, apex_rise_m=None, drift_m=None, push_angle_deg=None, spin_deg_s=None,
             knee_path_mm=None, knee_path_angle_deg=None),
        dict(lifted_off=True, liftoff_time_s=10**400, apex_rise_m=0.1, drift_m=0.0, push_angle_deg=0.0, spin_deg_s=0.0,
             knee_path_mm=1.0, knee_path_angle_deg=0.0),
        dict(lifted_off=True, liftoff_time_s=0.1, apex_rise_m=0.1, drift_m=0.0, push_angle_deg=0.0, spin_deg_s=0.0,
             knee_path_mm=-(10**5000), knee_path_angle_deg=0.0),
    ],
    ids=["no rise", "missing", "nan", "negative time", "metric without lift-off", "not a bool", "10**400", "5001 digits"],
)  # fmt: skip
def test_contradictory_metrics_are_refused(fields):
    with pytest.raises(InvalidInputError, match="lifted_off|lift off|liftoff_time_s|knee_path_mm|drift_m|apex_rise_m"):
        JumpMetrics(**fields)


metric = st.one_of(st.none(), st.floats(allow_nan=True, allow_infinity=True), st.booleans(), st.text(max_size=2),
                   st.integers(-(10**400), 10**400), st.sampled_from([10**400, -(10**400), 10**5000]))  # fmt: skip


@FAST
@given(st.one_of(st.booleans(), st.none(), st.integers(0, 1)), st.lists(metric, min_size=7, max_size=7))
def test_metrics_are_either_consistent_or_refused(lifted, values):
    ROBUSTNESS_COUNTS["simulation.JumpMetrics"] += 1
    try:
        result = JumpMetrics(lifted, *values)
    except ReproError:
        return
    fields = list(result.as_dict().values())[1:]
    if result.lifted_off:
        assert all(isinstance(v, (int, float)) and math.isfinite(v) for v in fields) and result.apex_rise_m > 0
    else:
        assert all(v is None for v in fields)


@pytest.mark.parametrize(
    "change",
    [
        {"sole_height": [0.0, float("nan")]},
        {"com": [(0.0, 0.1)]},
        {"time": [0.0, 0.0]},
        {"time": [-1.0, 0.0]},
        {"inertia": [0.0, 0.0]},
        {"com_velocity": [(0.0, 1.0), (0.0, "x")]},
    ],
)
def test_a_malformed_trajectory_is_refused(change):
    run = trajectory([0.0, 0.01], [0.1, 0.2], [0.0, 1.0])
    for key, value in change.items():
        setattr(run, key, value)
    with pytest.raises(InvalidInputError):
        metrics(run, MASS)


@pytest.mark.parametrize("mass", [0.0, -1.0, float("nan"), float("inf")])
def test_a_bad_mass_is_refused(mass):
    with pytest.raises(InvalidInputError, match="total_mass"):
        metrics(trajectory([0.0, 0.01], [0.1, 0.2], [0.0, 1.0]), mass)


def test_the_toppling_run_of_the_robustness_study_reports_no_liftoff():
    # In PyBullet: the paper's non-designed routing with a cylinder whose force is gone
    # at 1 m/s tips backwards; the sole rises and the body falls 0.1 m.
    from repro.takuma.data import takuma_parameters
    from repro.takuma.sim.bullet import simulate_jump
    from repro.takuma.sim.scene import Actuator
    from repro.takuma.studies import jump_designs

    params = takuma_parameters()
    points = jump_designs(params)["paper, not designed"]
    result, run = simulate_jump(params, points, actuator=Actuator(tension=params.tension, free_speed=1.0))
    com = np.asarray(run.com)
    assert np.asarray(run.sole_height).max() > 10 * LIFT_CLEARANCE and com[:, 1].max() <= com[0, 1] + 1e-3
    assert result == NO_LIFTOFF
