"""The comparison of the two engines (repro.takuma.engines): the runs, the verdicts and
the probes of the resting plate that the engines chapter reports."""

import math

import numpy as np
import pandas as pd
import pytest

from repro.common.errors import InvalidInputError
from repro.takuma import engines
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.body import BodyParameters
from repro.takuma.paper.tables import printed_routings, routing_points
from repro.takuma.sim import bullet, scene
from repro.takuma.sim import mujoco as mj
from repro.takuma.sim.scene import JumpMetrics, Trajectory
from repro.takuma.studies import jump_designs

PARAMS = takuma_parameters()
DESIGNS = jump_designs(PARAMS)


def printed_points(index: int):
    routing = printed_routings().iloc[index]
    return routing_points(PARAMS, routing.knee, routing.hip)


def metrics(push_deg=0.0, spin=100.0, liftoff=0.05, apex=0.1, drift=0.0) -> JumpMetrics:
    return JumpMetrics(True, liftoff, apex, drift, push_deg, spin, 1.0, 0.0)


def frame(runs: dict) -> pd.DataFrame:
    """A table as jump_frame makes it, from (routing, run) → metrics."""
    rows = []
    for (routing, run), result in runs.items():
        rows.append({"routing": routing, "engine": run,
                     **{label: getattr(result, key) * scale for key, (label, scale) in engines.METRICS.items()},
                     "_result": result, "_trajectory": Trajectory()})  # fmt: skip
    return pd.DataFrame(rows)


def test_the_sliding_toe_reaches_the_pair_friction_in_both_engines():
    points = DESIGNS["paper, designed"]
    used = engines.bullet_frictions(PARAMS, points)
    assert used["ground"] * used["foot"] == used["pair"] == BodyParameters().friction
    assert used["sliding_ratio"] == pytest.approx(BodyParameters().friction, abs=0.01)
    mujoco_used = engines.mujoco_frictions(PARAMS, points)
    assert mujoco_used["pairs"] == {BodyParameters().friction}
    assert mujoco_used["sliding_ratio"] == pytest.approx(BodyParameters().friction, abs=0.01)
    # The wire-statics routing's toe holds at half the friction: its ratio stays below the limit.
    held = engines.bullet_frictions(PARAMS, DESIGNS["wire statics design"], body=BodyParameters(friction=0.5))
    assert held["pair"] == 0.5 and held["sliding_ratio"] < 0.45


def test_sinking_is_the_lowest_sole_before_liftoff_only():
    result, trajectory = engines.mujoco_jump(PARAMS, DESIGNS["paper, designed"], timestep=1e-3)
    depth = engines.deepest_sinking(result, trajectory)
    heights = np.asarray(trajectory.sole_height)
    assert depth == -heights[np.asarray(trajectory.time) <= result.liftoff_time_s].min() > 0.002  # the coarse step sinks
    assert depth <= -heights.min()  # a landing later may sink deeper; it is not counted


def test_the_runs_are_the_engines_own_jumps():
    points = DESIGNS["wire statics design"]
    table = engines.jump_frame(PARAMS, {"wire": points}, ("PyBullet", "MuJoCo", "MuJoCo, elliptic cone"))
    assert list(table.engine) == ["PyBullet", "MuJoCo", "MuJoCo, elliptic cone"]
    assert engines.result_of(table, "wire", "PyBullet") == bullet.simulate_jump(PARAMS, points)[0]
    assert engines.result_of(table, "wire", "MuJoCo") == mj.simulate_jump(PARAMS, points)[0]
    # The cone is MuJoCo's: an elliptic one moves the jump, a little.
    elliptic = engines.result_of(table, "wire", "MuJoCo, elliptic cone")
    assert elliptic != engines.result_of(table, "wire", "MuJoCo")
    assert elliptic.push_angle_deg == pytest.approx(engines.result_of(table, "wire", "MuJoCo").push_angle_deg, abs=1.0)
    assert table.loc[0, "push [deg]"] == engines.result_of(table, "wire", "PyBullet").push_angle_deg
    assert table.loc[0, "apex rise [mm]"] == engines.result_of(table, "wire", "PyBullet").apex_rise_m * 1e3


def test_verdicts_word_each_criterion_at_its_edge():
    t = engines.TOLERANCES
    runs = {
        ("vertical", "a"): metrics(push_deg=t.vertical_deg), ("vertical", "b"): metrics(push_deg=-1.0),
        ("apart", "a"): metrics(push_deg=2.0), ("apart", "b"): metrics(push_deg=8.0, spin=-1.0),
        ("details", "a"): metrics(push_deg=20.0, liftoff=0.05, apex=0.1, drift=0.0),
        ("details", "b"): metrics(push_deg=20.0, liftoff=0.05 + 2 * t.liftoff_s, apex=0.1 * (1 + t.apex / 2), drift=t.drift_m),
    }  # fmt: skip
    table = engines.verdicts(frame(runs), "a", "b").set_index("routing")
    assert table.loc["vertical", "vertical or not"] == "both vertical"  # the band's edge is inside it
    assert table.loc["vertical", "push directions"] == f"apart by more than {t.push_deg:g}° (6.0°)"
    assert table.loc["details", "push directions"] == f"within {t.push_deg:g}° (0.0°)"
    assert table.loc["apart", "vertical or not"] == "differ" and table.loc["apart", "spin"] == "opposite signs"
    assert not table.loc["apart", "_conclusions"] and table.loc["vertical", "_conclusions"]
    assert table.loc["details", "vertical or not"] == "both not vertical"
    assert table.loc["details", "lift-off, apex, drift"] == "lift-off differs, apex agrees, drift agrees"
    assert not table.loc["details", "_details"] and table.loc["vertical", "_details"]
    assert table.loc["apart", "_push"] == 6.0


def test_largest_gaps_are_metric_by_metric_over_the_routings():
    runs = {
        ("r1", "a"): metrics(push_deg=1.0, apex=0.1, spin=100.0),
        ("r1", "b"): metrics(push_deg=4.0, apex=0.11, spin=90.0),
        ("r2", "a"): metrics(push_deg=1.0, apex=0.2, spin=100.0),
        ("r2", "b"): metrics(push_deg=2.0, apex=0.25, spin=100.0),
    }
    gaps = engines.largest_gaps(frame(runs), "step", "a", "b")
    assert gaps["what differs"] == "step" and gaps["runs compared"] == "a / b"
    assert gaps["push [deg]"] == pytest.approx(3.0)
    assert gaps["apex rise [%]"] == pytest.approx(25.0)  # relative: 0.2 → 0.25, not the 10 % of r1
    assert gaps["spin [%]"] == pytest.approx(10.0)
    assert gaps["lift-off [ms]"] == 0.0 and gaps["drift [mm]"] == 0.0
    assert engines.largest_apex_gap(frame(runs), "a", "b") == "r2"


def test_the_caught_leg_is_the_plate_run_and_each_change_starts_from_its_end():
    points = printed_points(0)
    leg = engines.caught_leg(PARAMS, points, iterations=(50, 200))
    loaded, _ = bullet.plate_runs(PARAMS, points, mount="resting")
    assert leg["end"] == tuple(loaded.ground_force[-1])
    assert set(leg["after"]) == {"50 iterations", "200 iterations", "half step", "knee unlimited"}
    # Each change starts from the saved end state with the run's settings: the order of the others does not matter.
    again = engines.caught_leg(PARAMS, points, iterations=(200, 50))
    assert again["after"] == leg["after"]
    assert leg["depth_mm"] >= 0 and abs(leg["line_deg"]) < 90


def test_a_mujoco_rerun_leaves_the_end_state_and_its_options_as_found():
    robot, run, log = engines.resting_mujoco(PARAMS, printed_points(0))
    assert len(log) == len(run.time) and log[-1][0] == robot.contact_count()  # one reading a step, the last the end state's
    q, options = robot.coordinates(), robot.options()
    forces = engines.reruns(robot, iterations=(50, 100), duration=0.005)
    assert len(forces) == 3 and all(f >= 0 for f in forces)
    assert np.array_equal(robot.coordinates(), q) and robot.options() == options
    assert forces[0] == engines.reruns(robot, iterations=(50,), duration=0.005)[0]  # the same end state each time


def test_the_flat_landing_is_the_last_arrival_on_four_corners():
    log = [(4, 0.0, (0.9, 1.0)), (2, 0.001, (0.4, 1.0)), (4, 0.002, (-0.3, 1.0)), (4, 0.0025, (0.1, 1.0))]
    assert engines.flat_landing(log) == (0.3, pytest.approx(0.0005))
    with pytest.raises(InvalidInputError, match="no flat landing"):
        engines.flat_landing([(4, 0.0, (0.0, 1.0))] * 3)
    with pytest.raises(InvalidInputError, match="no flat landing"):
        engines.flat_landing([(4, 0.0, (0.0, 1.0)), (2, 0.0, (0.0, 1.0))])


def test_sole_range_is_the_highest_and_the_last_height():
    trajectory = Trajectory(sole_height=[0.0, 0.003, 0.001])
    assert engines.sole_range(trajectory) == (0.003, 0.001)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: engines.Tolerances(push_deg=-1.0), "push_deg"),
        (lambda: engines.Tolerances(apex=float("nan")), "apex"),
        (lambda: engines.sliding_ratio("run", 1.0), "trajectory"),
        (lambda: engines.sliding_ratio(Trajectory(), -1.0), "total_mass"),
        (lambda: engines.deepest_sinking(scene.NO_LIFTOFF, Trajectory()), "result"),
        (lambda: engines.deepest_sinking(metrics(), []), "trajectory"),
        (lambda: engines.bullet_frictions("params", DESIGNS["paper, designed"]), "params"),
        (lambda: engines.mujoco_frictions(PARAMS, [[0, 0]]), "routing points"),
        (lambda: engines.bullet_jump(PARAMS, DESIGNS["paper, designed"], timestep=1.0), "timestep"),
        (lambda: engines.mujoco_jump(PARAMS, DESIGNS["paper, designed"], cone="round"), "cone"),
        (lambda: engines.jump_frame(PARAMS, {}), "designs"),
        (lambda: engines.jump_frame(PARAMS, DESIGNS, ("Bullet",)), "runs"),
        (lambda: engines.jump_frame(PARAMS, {"x": [[0.0, 0.0]]}), "designs"),
        (lambda: engines.result_of(pd.DataFrame(), "a", "b"), "frame"),
        (lambda: engines.result_of(frame({("r", "a"): metrics()}), "s", "a"), "not one"),
        (lambda: engines.verdicts(frame({("r", "a"): metrics()}), "a", "b"), "no run"),
        (lambda: engines.verdicts(frame({("r", "a"): metrics(), ("r", "b"): metrics()}), "a", "b", 5.0), "tolerances"),
        (lambda: engines.largest_gaps("frame", "x", "a", "b"), "frame"),
        (lambda: engines.largest_apex_gap(frame({("r", "a"): metrics()}), "a", "c"), "no run"),
        (lambda: engines.sole_range(Trajectory()), "no sole height"),
        (lambda: engines.caught_leg(PARAMS, printed_points(0), iterations=(0,)), "iterations"),
        (lambda: engines.caught_leg(PARAMS, printed_points(0), after_steps=0.5), "after_steps"),
        (lambda: engines.resting_mujoco(PARAMS, printed_points(0), cone="round"), "cone"),
        (lambda: engines.resting_mujoco(PARAMS, printed_points(0), gravity=0.0), "option"),
        (lambda: engines.reruns("robot"), "robot"),
        (lambda: engines.flat_landing([]), "log"),
    ],
)
def test_public_functions_name_a_bad_argument(call, match):
    with pytest.raises(InvalidInputError, match=match):
        call()


def test_a_run_that_does_not_lift_off_has_no_ratio():
    weak = scene.Actuator(tension=1e-3)  # far too weak to lift the robot
    robot = mj.MujocoMonopod(PARAMS, DESIGNS["paper, designed"], actuator=weak, settings=scene.Settings(duration=0.05))
    with pytest.raises(InvalidInputError, match="did not lift off"):
        engines.sliding_ratio(robot.run(probe=robot.ground_force), robot.total_mass)
    assert math.isfinite(robot.total_mass)
