"""Bad and extreme inputs to the simulated studies: the fingers of Ozawa §VI
(:mod:`repro.ozawa.fingers.studies`, :mod:`repro.ozawa.fingers.bullet`,
:mod:`repro.ozawa.fingers.experiments`) and the monopod's measurement set-ups
(:mod:`repro.takuma.sim.rig`), with the checks of finger_studies, the monopod's outcome
map and jump metrics (added by the walk of tests/test_robustness_coverage.py), and the
wire tension's lower bound.

Every public function gets a valid answer or the project's own error (a ReproError),
never another exception or a NaN; and a bad input is refused *before* any simulation
starts: here PyBullet's ``connect``, the monopod rig and the sweep runner are replaced
by stand-ins that raise :class:`Started`, so an input that reaches them counts as
accepted (it passed every check) and no simulation runs at all.  The number of
generated inputs is printed at the end of the run (``pytest_terminal_summary``).
"""

import contextlib
import math
import subprocess
import sys
from unittest import mock

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from repro.common.errors import InvalidInputError, ReproError
from repro.ozawa.fingers import bullet as simulation
from repro.ozawa.fingers import experiments, studies
from repro.ozawa.fingers import model as fingers
from repro.ozawa.fingers import scene as finger_scene
from repro.takuma import studies as takuma_experiments
from repro.takuma.data import takuma_parameters
from repro.takuma.leg import model, statics
from repro.takuma.leg.body import BodyParameters
from repro.takuma.paper import tables
from repro.takuma.sim import bullet as takuma_simulation
from repro.takuma.sim import knee_travel
from repro.takuma.sim import rig as setups
from tests.conftest import ROBUSTNESS_COUNTS
from tests.test_robustness import bad_scalar, finite_result, integer, near

PARAMS = takuma_parameters()
GRIPPER = fingers.gripper_designs()["b"]
INDEX = fingers.index_finger()
POINTS = tables.routing_points(PARAMS, (-0.01, 0.09), (-0.03, 0.23))
EXAMPLES = 120
FAST = settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))
#: For the checks and studies added with the walk of every public name (tests/test_robustness_coverage.py).
WALK = settings(max_examples=30, deadline=None, suppress_health_check=list(HealthCheck))
#: For the quasi-static studies that solve a few hundred equilibria per call.
SLOW = settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck))


class Started(Exception):
    """Raised by the stand-ins: the input passed every check and a simulation would start."""


def _start(*args, **kwargs):
    raise Started


@contextlib.contextmanager
def no_simulation():
    """PyBullet's connect, the monopod's construction and the rig's runs, and the sweep runner, all raising
    :class:`Started`."""
    with contextlib.ExitStack() as stack:
        stack.enter_context(mock.patch.object(simulation.pybullet, "connect", _start))
        stack.enter_context(mock.patch("repro.takuma.sim.bullet.Monopod.__init__", _start))
        stack.enter_context(mock.patch.object(setups, "_run_in", _start))
        stack.enter_context(mock.patch.object(setups.sweep, "run", _start))
        yield


def fingers_and_junk(*valid):
    return st.one_of(st.sampled_from(valid), bad_scalar, st.just(GRIPPER.active))


def task_values(task: dict):
    """A sweep task with one entry perturbed, dropped, or an unknown one added."""
    keys = sorted(task)
    return st.one_of(
        st.just(task),
        st.tuples(st.sampled_from(keys), st.one_of(bad_scalar, near(1.0, 1e3))).map(lambda kv: {**task, kv[0]: kv[1]}),
        st.sampled_from(keys).map(lambda k: {key: v for key, v in task.items() if key != k}),
        st.just({**task, "unknown": 1.0}),
        bad_scalar,
    )


PLATE_TASK = {"knee": [-0.01, 0.09], "hip": [-0.03, 0.23], "trunk": "clamped", "foot": "welded", "params": PARAMS.as_dict()}
KNEE_TASK = {"points": POINTS.tolist(), "params": PARAMS.as_dict(), "reach_mm": 33.5, "friction": 1.0}
KNEE_VALUES = st.sampled_from(sorted(knee_travel.KNEE_BASELINE))
KNEE_MAPPING = st.one_of(
    st.dictionaries(KNEE_VALUES, st.lists(st.one_of(st.floats(-1e5, 1e5), st.just(math.inf), bad_scalar), max_size=3),
                    max_size=3),
    st.dictionaries(st.text(max_size=3), st.just([1.0]), max_size=2),
    bad_scalar,
)  # fmt: skip


class FakeTrajectory:
    def __init__(self, time, knee):
        self.time, self.knee = time, knee


def score_table(fy, paper):
    return pd.DataFrame({"setup": ["a", "a"], "fy": fy, "paper_fy_n": paper, "wire_fy_n": [-1.0, -2.0],
                         "measured_fy_n": [-1.0, -2.0], "slack": [False, True]})  # fmt: skip


def match_frame(path):
    return pd.DataFrame({"routing": ["designed", "not designed"], "printed_knee_path_mm": [33.5, 40.4],
                         "knee_path_mm": path, "knee_path_angle_deg": [10.0, 80.0], "reach_angle_deg": [0.0, 90.0]})  # fmt: skip


REAL_CONNECT = simulation.pybullet.connect


def pinned_world_run(command, duration, tip_force, run, start_time):
    """FingerWorld.run in a real world whose first read is replaced: only the checks ahead of
    the loop run."""
    with mock.patch.object(simulation.pybullet, "connect", REAL_CONNECT):
        world = simulation.FingerWorld(GRIPPER)
    with world, mock.patch.object(world, "joint_state", _start):
        return world.run(command, duration, tip_force=tip_force, run=run, start_time=start_time)


def safe_frame(build):
    """A DataFrame from generated columns, or the generated junk itself when pandas refuses it."""

    def make(args):
        try:
            return build(*args)
        except (ValueError, TypeError):
            return args[0]

    return make


#: Every public function of the four modules (and those of other modules that start a simulation or a
#: sweep): name → (function, argument strategies, settings).
PUBLIC = {
    # ---------------------------------------------------------- finger_studies (quasi-static, run for real)
    "finger_studies.tensions_over_bend": (studies.tensions_over_bend,
                                          [fingers_and_junk(GRIPPER, INDEX), near([0.0, 30.0, 60.0], 500)], FAST),
    "finger_studies.robustness_cases": (lambda s: [c[:2] for c in studies.robustness_cases(s)], [near(0.2, 2.0)], FAST),
    "finger_studies.robustness": (studies.robustness, [near(45.0, 500), near(0.2, 2.0)], FAST),
    "finger_studies.fingertip_table": (studies.fingertip_table, [near(30.0, 500)], FAST),
    "finger_studies.index_contact": (studies.index_contact, [near([0.0, 1.0], 3e3), near(30.0, 500), near(500.0, 1e8),
                                                             near(10.0, 3e3)], SLOW),
    "finger_studies.slack_force": (studies.slack_force, [near(10.0, 3e3), near(30.0, 500), near(500.0, 1e8)], SLOW),
    "finger_studies.pin_table": (studies.pin_table, [near([0.0, 45.0], 500), near([0.005], 2.0)], SLOW),
    "finger_studies.pin_arm_table": (studies.pin_arm_table, [near([0.0, 30.0], 500), near([0.005], 2.0), near(0.005, 2.0)],
                                     FAST),
    # ---------------------------------------------------------- finger_simulation (no PyBullet)
    "finger_scene.Body": (finger_scene.Body, [near(fingers.PHALANGES, 2.0), near(0.015, 2.0), near(0.01, 2.0),
                                                 near(1200.0, 1e5), near(0.5, 20.0), near(5e-4, 2.0)], FAST),
    "finger_scene.Cylinder": (finger_scene.Cylinder, [near(0.035, 3.0), near(0.023, 3.0), near(0.015, 3.0)], FAST),
    "finger_scene.Settings": (finger_scene.Settings, [near(2e-4, 3e-3), integer(-1, 2000), integer(-1, 20)], FAST),
    "finger_simulation.urdf": (simulation.urdf, [st.one_of(st.just(finger_scene.Body()), bad_scalar),
                                                 st.one_of(st.booleans(), bad_scalar)], FAST),
    "finger_simulation.FingerWorld": (
        lambda f, b, c, s, p: simulation.FingerWorld(f, body=b, cylinder=c, settings=s, pins=p),
        [fingers_and_junk(GRIPPER, INDEX), st.one_of(st.none(), st.just(finger_scene.Body()), bad_scalar),
         st.one_of(st.none(), st.just(finger_scene.GRASP_CYLINDER), bad_scalar),
         st.one_of(st.none(), st.just(finger_scene.Settings()), bad_scalar), st.one_of(st.none(), near(0.005, 0.05))], FAST),
    "finger_scene.ramp": (lambda a, b, d: finger_scene.ramp(a, b, d)(0.3), [near([0.0, 0.001], 1.0),
                                                                              near([0.001, 0.0], 1.0), near(0.5, 1e3)], FAST),
    "finger_simulation.bend": (
        lambda f, t, m, mod: simulation.bend(f, t, min_tension=m, model=mod),
        [fingers_and_junk(GRIPPER, INDEX), near([30.0, 30.0, 30.0], 500), near(1.0, 3e3),
         st.one_of(st.none(), fingers_and_junk(GRIPPER, INDEX))], FAST),
    "finger_simulation.FingerWorld.run": (
        pinned_world_run,
        [st.one_of(st.just(lambda t: np.zeros(2)), bad_scalar), near(0.01, 1e3),
         st.one_of(st.none(), st.just(lambda t: 1.0), bad_scalar), st.one_of(st.none(), st.just(simulation.Run()), bad_scalar),
         near(0.0, 1e7)], settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))),
    # ---------------------------------------------------------- finger_experiments (no PyBullet)
    "finger_experiments.free_bend_table": (experiments.free_bend_table, [near([30.0, 60.0], 500)], FAST),
    "finger_experiments.robustness_table": (experiments.robustness_table, [near(45.0, 500), near(0.2, 2.0)], FAST),
    "finger_experiments.first_contacts": (
        lambda contacts, joints: experiments.first_contacts(simulation.Run(time=[0.0, 0.1], contacts=contacts), joints),
        [st.one_of(st.just([[], [1, 2]]), st.lists(st.lists(st.integers(-2, 6), max_size=2), max_size=3)),
         integer(-1, 6)], FAST),
    "finger_experiments.grasp_table": (experiments.grasp_table, [near(90.0, 500),
                                                                 st.one_of(st.just(finger_scene.GRASP_CYLINDER), bad_scalar)],
                                       FAST),
    "finger_experiments.index_free_motion": (experiments.index_free_motion, [near([10.0, 20.0, 35.0, 35.0], 500)], FAST),
    "finger_experiments.index_fingertip": (experiments.index_fingertip, [near([0.0, 1.0, 2.0], 3e3), near(30.0, 500),
                                                                         near(10.0, 3e3)], FAST),
    "finger_experiments.fingertip_obstacle": (
        lambda b, r, g, body: experiments.fingertip_obstacle(b, r, g, body),
        [near(30.0, 500), near(0.01, 2.0), near(5e-4, 2.0), st.one_of(st.none(), st.just(finger_scene.Body()), bad_scalar)],
        FAST),
    "finger_experiments.index_fingertip_contact": (experiments.index_fingertip_contact,
                                                   [near([30.0, 40.0], 500), near(30.0, 500), near(10.0, 3e3)], FAST),
    "finger_experiments.pin_bend_table": (experiments.pin_bend_table, [near([0.0025, 0.005], 0.05), near([30.0], 500)],
                                          FAST),
    "finger_experiments.fingertip_press_table": (experiments.fingertip_press_table, [near(30.0, 500), near([45.0], 500)],
                                                 FAST),
    # ---------------------------------------------------------- takuma.sim.rig (no PyBullet, no sweep)
    "setups.Setup": (setups.Setup, [st.one_of(st.sampled_from(setups.TRUNK_HOLDS), bad_scalar, st.just(np.array(["a"]))),
                                    st.one_of(st.sampled_from(setups.FOOT_MOUNTS), bad_scalar)], FAST),
    "setups.trunk_com_for_offset": (setups.trunk_com_for_offset, [st.one_of(st.just(PARAMS), bad_scalar),
                                                                  st.one_of(st.just(BodyParameters()), bad_scalar),
                                                                  near(0.01, 0.3)], FAST),
    "setups.body_urdf": (lambda o: setups.body_urdf(PARAMS, BodyParameters(), o), [near(0.01, 0.3)], FAST),
    "setups.Rig": (
        lambda p, s, o, d: setups.Rig(PARAMS, p, setup=s, com_offset=o, release_delays=d),
        [near(POINTS, 0.1), st.one_of(st.none(), st.sampled_from(setups.SETUPS), bad_scalar),
         st.one_of(st.none(), near(0.01, 0.3)), near([0.0, 0.01, 0.02], 20.0)], FAST),
    "setups.rig_reading": (
        lambda p, s, a, b, st_: setups.rig_reading(PARAMS, p, s, average_over=a, body=b, settings=st_),
        [near(POINTS, 0.1), st.one_of(st.sampled_from(setups.SETUPS), bad_scalar), near(0.2, 3.0),
         st.one_of(st.none(), st.just(BodyParameters()), bad_scalar), st.one_of(st.none(), bad_scalar)], FAST),
    "setups.rig_trace": (lambda p, s: setups.rig_trace(PARAMS, p, s), [near(POINTS, 0.1),
                                                                       st.one_of(st.sampled_from(setups.SETUPS), bad_scalar)],
                         FAST),
    "setups.plate_task": (setups.plate_task, [task_values(PLATE_TASK)], FAST),
    "setups.setup_table": (lambda s: setups.setup_table(PARAMS, s),
                           [st.one_of(st.lists(st.sampled_from(setups.SETUPS), max_size=3), bad_scalar)], FAST),
    "setups.setup_scores": (setups.setup_scores, [st.tuples(near([-1.0, -3.0], 1e3), near([-2.0, -2.0], 1e3)).map(
        safe_frame(score_table))], FAST),
    "knee_travel.knee_reach": (
        lambda time, knee, d: knee_travel.knee_reach(FakeTrajectory(time, knee), d),
        [near([0.0, 0.1, 0.2]), near([[0.0, 0.0], [0.0, 0.01], [0.02, 0.02]], 0.1), near(15.0, 2e3)], FAST),
    "knee_travel.knee_jump": (lambda r, v: knee_travel.knee_jump(PARAMS, POINTS, reach_mm=r, **v),
                         [st.one_of(st.none(), near(33.5, 2e3)),
                          st.dictionaries(KNEE_VALUES, st.one_of(st.floats(-1e5, 1e5), st.just(math.inf), bad_scalar),
                                          max_size=3)], FAST),
    "knee_travel.knee_task": (knee_travel.knee_task, [task_values(KNEE_TASK)], FAST),
    "knee_travel.knee_variations": (lambda v: knee_travel.knee_variations(PARAMS, v), [KNEE_MAPPING], FAST),
    "knee_travel.knee_sweep": (lambda g: knee_travel.knee_sweep(PARAMS, g), [KNEE_MAPPING], FAST),
    # ---------------------------------------------------------- finger_studies' checks, which every study's arguments go through
    "finger_studies.check_finger": (studies.check_finger, [fingers_and_junk(GRIPPER, INDEX)], WALK),
    "finger_studies.check_angle_deg": (lambda v: studies.check_angle_deg(v, "alpha_deg"), [near(30.0, 1e4)], WALK),
    "finger_studies.check_series": (lambda v, low: studies.check_series(v, "forces", 10.0, " N", low=low, most=5),
                                    [st.one_of(near([1.0, 2.0], 20), st.lists(st.floats(0, 10), max_size=7)),
                                     st.one_of(st.none(), st.just(0.0))], WALK),
    "finger_studies.check_angles_deg": (lambda v: studies.check_angles_deg(v, "angles_deg", most=5),
                                        [st.one_of(near([0.0, 30.0], 1e4), st.lists(st.floats(0, 90), max_size=7))], WALK),
    "finger_studies.check_min_tension": (studies.check_min_tension, [near(1.0, 1e4)], WALK),
    "finger_studies.check_forces": (lambda v: studies.check_forces(v, most=5), [near([0.0, 1.0], 1e4)], WALK),
    "finger_studies.check_pin_distances": (lambda v: studies.check_pin_distances(v, most=5), [near([0.005], 2.0)], WALK),
    # ---------------------------------------------------------- the monopod's studies (no PyBullet, no sweep)
    "experiments.outcome_map": (
        lambda pulley, step, w, n: takuma_experiments.outcome_map(None, pulley=pulley, step=step, half_width=w, count=n),
        [st.one_of(st.sampled_from(["knee", "hip"]), bad_scalar), near(0.005, 0.1), near(0.035, 0.5),
         st.one_of(st.none(), integer(-1, 12))], WALK),
    "simulation.jump_metrics": (
        lambda p, points, b, s: takuma_simulation.jump_metrics(p, points, body=b, settings=s),
        [st.one_of(st.just(PARAMS), bad_scalar, st.just(PARAMS.as_dict())), near(POINTS, 0.1),
         st.one_of(st.none(), st.just(BodyParameters()), bad_scalar), st.one_of(st.none(), bad_scalar)], WALK),
    "knee_travel.knee_matches": (knee_travel.knee_matches,
                                 [st.one_of(st.tuples(near([30.0, 40.0], 1e3)).map(safe_frame(match_frame)), bad_scalar)], FAST),
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_every_public_function_refuses_bad_input_before_simulating(name):
    function, strategies, budget = PUBLIC[name]

    @budget
    @given(st.tuples(*strategies))
    def run(arguments):
        ROBUSTNESS_COUNTS[f"simulated studies: {name}"] += 1
        with no_simulation():
            try:
                result = function(*arguments)
            except (ReproError, Started):
                return
        assert finite_result(result), f"{name} returned a non-finite result for {arguments!r}"

    run()


# ---------------------------------------------------------------- named failures, each before any simulation


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: studies.tensions_over_bend("a", [30.0]), "finger must be a Finger"),
        (lambda: studies.tensions_over_bend(GRIPPER, [30.0, np.nan]), "angles_deg must be finite"),
        (lambda: studies.tensions_over_bend(GRIPPER, np.zeros(studies.MAX_ROWS + 1)), "angles_deg must hold 1 to"),
        (lambda: studies.robustness(45.0, 1.0), "spread"),
        (lambda: studies.fingertip_table(1e400), "alpha_deg"),
        (lambda: studies.index_contact([0.0, 5e3]), "forces"),
        (lambda: studies.slack_force(-1.0), "min_tension"),
        (lambda: studies.pin_table((0.0,), (0.0,)), "pin_distances must be positive"),
        (lambda: studies.pin_arm_table(radius=0.0), "radius"),
        (lambda: finger_scene.Body(lengths=(0.045, 45.0, 0.02)), "phalanx lengths"),
        (lambda: finger_scene.Body(lengths=(0.045, 0.025)), "3 phalanges"),
        (lambda: finger_scene.Body(density=np.nan), "density"),
        (lambda: finger_scene.Body(lengths=(1.0, 1.0, 1.0), width=1.0, thickness=1.0), "heavier than"),
        (lambda: finger_scene.Body(damping=0.0), "damping"),
        (lambda: finger_scene.Body(friction=11.0), "friction"),
        (lambda: finger_scene.Cylinder(0.0, 1e300, 0.01), "cylinder y"),
        (lambda: finger_scene.Settings(timestep=0.01), "timestep"),
        (lambda: finger_scene.Settings(record_every=0), "record_every"),
        (lambda: finger_scene.Settings(solver_iterations=True), "solver_iterations"),
        (lambda: simulation.urdf(finger_scene.Body(), 1), "flexion_only"),
        (lambda: simulation.FingerWorld(GRIPPER, pins=0.02), "pins"),
        (lambda: simulation.FingerWorld(INDEX, pins=0.005), "gripper"),
        (lambda: simulation.FingerWorld(GRIPPER, cylinder=(0.0, 0.0, 0.01)), "cylinder must be a Cylinder"),
        (lambda: finger_scene.ramp([0.0], [0.0, 1.0], 0.5), "same shape"),
        (lambda: finger_scene.ramp([0.0], [1.0], 0.0), "duration"),
        (lambda: simulation.bend(GRIPPER, 720.0), "target_deg"),
        (lambda: simulation.bend(GRIPPER, [30.0, 30.0]), "target_deg"),
        (lambda: simulation.bend(GRIPPER, 30.0, model=INDEX), "model"),
        (lambda: simulation.bend(GRIPPER, 30.0, min_tension=np.inf), "min_tension"),
        (lambda: pinned_world_run(lambda t: np.zeros(2), finger_scene.MAX_DURATION * 2, None, None, 0.0), "duration"),
        (lambda: pinned_world_run(lambda t: np.zeros(2), 1e-5, None, None, 0.0), "duration"),
        (lambda: pinned_world_run("u", 0.1, None, None, 0.0), "command"),
        (lambda: pinned_world_run(lambda t: np.zeros(2), 0.1, None, [], 0.0), "run must be a Run"),
        (lambda: pinned_world_run(lambda t: np.zeros(2), 0.1, None, None, np.nan), "start_time"),
        (lambda: experiments.free_bend_table([30.0] * 34), "angles_deg must hold 1 to 33"),
        (lambda: experiments.first_contacts(simulation.Run(time=[0.0], contacts=[[3]]), 3), "links"),
        (lambda: experiments.grasp_table(90.0, None), "cylinder"),
        (lambda: experiments.index_free_motion((10.0, 20.0, 35.0)), "4 joint angles"),
        (lambda: experiments.index_fingertip([]), "forces must hold 1 to"),
        (lambda: experiments.index_fingertip([1.0] * (experiments.MAX_RUNS + 1)), "forces"),
        (lambda: experiments.fingertip_obstacle(gap=-1e-3), "gap"),
        (lambda: experiments.fingertip_obstacle(radius=10.0), "radius"),
        (lambda: experiments.index_fingertip_contact((30.0, np.inf)), "targets_deg"),
        (lambda: experiments.pin_bend_table((0.005, 0.011)), "half the shortest phalanx"),
        (lambda: experiments.pin_bend_table(np.full(6, 0.005), np.full(6, 30.0)), "more than"),
        (lambda: experiments.fingertip_press_table(targets_deg=[45.0] * 26), "targets_deg"),
        (lambda: setups.Setup(np.array(["clamped"]), "welded"), "trunk hold"),
        (lambda: setups.trunk_com_for_offset(PARAMS, None, 0.0), "body must be a BodyParameters"),
        (lambda: setups.trunk_com_for_offset(PARAMS, BodyParameters(), 0.2), "offset"),
        (lambda: setups.Rig(PARAMS, POINTS, release_delays=(0.0, -1.0, 0.0)), "release delays"),
        (lambda: setups.Rig(PARAMS, POINTS, settings="fast"), "settings must be a Settings"),
        (lambda: setups.rig_reading(PARAMS, POINTS, setups.SETUPS[0], body="light"), "body"),
        (lambda: setups.rig_trace(PARAMS, POINTS, "clamped"), "setup must be a Setup"),
        (lambda: setups.plate_task({**PLATE_TASK, "tension": 5e-324}), "tension must lie in \\[1e-12, 50\\]"),
        (lambda: setups.plate_task({"knee": [0.0, 0.0]}), "task lacks the keys"),
        (lambda: setups.plate_task({**PLATE_TASK, "params": {"lengths": [0.1] * 4}}), "task params"),
        (lambda: setups.setup_table(PARAMS, [setups.SETUPS[0]] * 2), "distinct"),
        (lambda: setups.setup_scores(score_table([-1.0, -2.0], [0.0, -2.0])), "paper_fy_n has a zero"),
        (lambda: setups.setup_scores(score_table([-1.0, np.nan], [-2.0, -2.0])), "column fy"),
        (lambda: knee_travel.knee_reach(FakeTrajectory([], []), 15.0), "knee"),
        (lambda: knee_travel.knee_reach(FakeTrajectory([0.0], [(0.0, 0.0), (0.0, 1.0)]), 15.0), "trajectory.time"),
        (lambda: knee_travel.knee_reach(FakeTrajectory([0.0], [(0.0, 0.0)]), 1e4), "distance_mm"),
        (lambda: knee_travel.knee_jump(PARAMS, POINTS, trunk_mass_g=-80.0), "trunk_mass_g"),
        (lambda: knee_travel.knee_jump(PARAMS, POINTS, friction=100.0), "friction"),
        (lambda: knee_travel.knee_jump(PARAMS, POINTS, free_speed_m_s=-math.inf), "free_speed_m_s"),
        (lambda: knee_travel.knee_jump(PARAMS, POINTS, hip_delay_ms=1e6), "hip_delay_ms"),
        (lambda: knee_travel.knee_jump(PARAMS, POINTS, reach_mm=0.0), "reach_mm"),
        (lambda: knee_travel.knee_task({"points": [[0.0, 0.0]] * 3}), "wire points"),
        (lambda: knee_travel.knee_variations(PARAMS, {"friction": ["high"]}), "friction"),
        (lambda: knee_travel.knee_sweep(PARAMS, {k: [1.0] * 10 for k in ("friction", "leg_mass_scale", "trunk_mass_g",
                                                                   "settle_time_s")}), "more than"),  # fmt: skip
        (lambda: knee_travel.knee_matches("frame"), "DataFrame"),
    ],
)
def test_named_failures_raise_invalid_input_before_any_simulation(call, message):
    with no_simulation(), pytest.raises(InvalidInputError, match=message):
        call()


def test_valid_inputs_reach_the_simulation():
    """The checks refuse no valid call of the book: each of these gets to the stand-in."""
    calls = [
        lambda: simulation.bend(GRIPPER, 60.0),
        lambda: simulation.bend(INDEX, (10.0, 20.0, 35.0, 35.0), min_tension=fingers.INDEX_MIN_TENSION),
        lambda: simulation.FingerWorld(GRIPPER, pins=0.01),
        lambda: experiments.free_bend_table(),
        lambda: experiments.robustness_table(45.0, 0.2),
        lambda: experiments.grasp_table(90.0),
        lambda: experiments.index_free_motion(),
        lambda: experiments.index_fingertip((0.0, 0.5, 1.0, 1.5, 2.0)),
        lambda: experiments.index_fingertip_contact((30.0, 35.0, 40.0, 50.0, 60.0)),
        lambda: experiments.pin_bend_table((0.0025, 0.005), (30.0, 45.0)),
        lambda: experiments.fingertip_press_table(30.0, (45.0, 60.0)),
        lambda: setups.Rig(PARAMS, POINTS, setup=setups.SETUPS[3], com_offset=0.01, release_delays=(0.0, 0.02, 0.0)),
        lambda: setups.rig_reading(PARAMS, POINTS, setups.SETUPS[0]),
        lambda: setups.plate_task({**PLATE_TASK, "tension": model.MIN_TENSION}),
        lambda: setups.setup_table(PARAMS),
        lambda: knee_travel.knee_jump(PARAMS, POINTS, reach_mm=33.5, free_speed_m_s=math.inf, rise_time_ms=20.0),
        lambda: knee_travel.knee_task(KNEE_TASK),
        lambda: knee_travel.knee_sweep(PARAMS, {"friction": (0.5, 1.0, 1.5), "free_speed_m_s": (math.inf, 2.0, 1.0),
                                           "rise_time_ms": (0.0, 10.0, 20.0), "knee_delay_ms": (0.0, 20.0, 40.0),
                                           "leg_mass_scale": (0.5, 1.0, 2.0)}),  # fmt: skip
    ]
    for call in calls:
        with no_simulation(), pytest.raises(Started):
            call()


def test_a_command_or_fingertip_force_gone_bad_during_a_run_is_refused():
    with simulation.FingerWorld(GRIPPER) as world:
        world.reset(np.zeros(3))
        with pytest.raises(InvalidInputError, match=r"command\(t\)"):
            world.run(lambda t: np.array([0.0, np.nan]), 0.001)
        with pytest.raises(InvalidInputError, match=r"command\(t\)"):
            world.run(lambda t: np.zeros(3), 0.001)
        with pytest.raises(InvalidInputError, match=r"tip_force\(t\)"):
            world.run(lambda t: np.zeros(2), 0.001, tip_force=lambda t: 1e4)


@FAST
@given(st.one_of(near([0.0, 0.001], 1.0), st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=3),
                 st.sampled_from([[np.nan, 0.0], [0.0, np.inf], [10**400, 0.0], "ab", None])),
       st.one_of(st.just(0.001), bad_scalar))  # fmt: skip
def test_the_mujoco_finger_runs_every_command_it_accepts_to_a_finite_state(command, duration):
    from repro.ozawa.fingers.mujoco import MujocoFinger

    ROBUSTNESS_COUNTS["finger_mujoco.MujocoFinger.run"] += 1
    try:
        run = MujocoFinger(GRIPPER).run(lambda t: command, duration).arrays()
    except ReproError:
        return
    assert all(np.isfinite(values).all() for values in run.values())
    assert np.array_equal(run["command"][0], np.asarray(command, dtype=float))


def test_the_mujoco_finger_refuses_a_bad_command_before_stepping():
    from repro.ozawa.fingers.mujoco import MujocoFinger, bend

    world = MujocoFinger(GRIPPER)
    for command, message in (([np.nan, 0.0], r"command\(t\) must be finite"), ([0.0, np.inf], r"command\(t\) must be finite"),
                             ([0.0], r"command\(t\) must have shape"), ("ab", r"command\(t\)")):  # fmt: skip
        with pytest.raises(InvalidInputError, match=message):
            world.run(lambda t: command, 0.001)
        assert world.data.time == 0.0
    with pytest.raises(InvalidInputError, match="command must be a function"):
        world.run([0.0, 0.0], 0.001)
    with pytest.raises(InvalidInputError, match="duration"):
        world.run(lambda t: np.zeros(2), float("nan"))
    for target in (float("nan"), "60", [60.0, 60.0]):
        with pytest.raises(InvalidInputError, match="target_deg"):
            bend(GRIPPER, target)


# ---------------------------------------------------------------- the tension's lower bound


@FAST
@given(st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.floats(0.0, 1e-9), st.floats(1e-13, 1e-11),
                 st.sampled_from([5e-324, 1e-300, model.MIN_TENSION, np.nextafter(model.MIN_TENSION, 0.0),
                                  model.MAX_TENSION, np.nextafter(model.MAX_TENSION, 100.0)])))  # fmt: skip
def test_check_tension_accepts_exactly_its_interval(tension):
    ROBUSTNESS_COUNTS["model.check_tension"] += 1
    if model.MIN_TENSION <= tension <= model.MAX_TENSION:
        assert model.check_tension(tension) == tension
    else:
        message = r"\[1e-12, 50\] N" if math.isfinite(tension) else r"tension must (be finite|lie in \[1e-12, 50\] N)"
        with pytest.raises(InvalidInputError, match=message):
            model.check_tension(tension)


@FAST
@given(st.floats(model.MIN_TENSION, model.MAX_TENSION), st.sampled_from(["paper", "wire"]))
def test_every_accepted_tension_gives_a_resolved_force(tension, statics_model):
    """No accepted tension underflows: the force is the 10 N force scaled, to round-off."""
    ROBUSTNESS_COUNTS["statics.forward_force (tension bound)"] += 1
    wrench = statics.forward_force(POINTS, PARAMS.jump_posture, PARAMS.lengths, tension, statics_model)
    reference = statics.forward_force(POINTS, PARAMS.jump_posture, PARAMS.lengths, 10.0, statics_model)
    assert wrench.fy != 0.0
    assert wrench.fy == pytest.approx(reference.fy * tension / 10.0, rel=1e-12)


def test_the_command_line_refuses_a_tension_below_the_tare_without_a_warning():
    result = subprocess.run([sys.executable, "-W", "default", "-m", "repro", "force", "--tension", "5e-324",
                             "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23"],
                            capture_output=True, text=True, timeout=120)  # fmt: skip
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.count("\n") == 1 and "--tension: 5e-324 N is outside [1e-12, 50] N" in result.stderr
    from repro import cli

    helps = [action.help for action in cli.build_parser()._subparsers._group_actions[0].choices["force"]._actions]
    assert any(f"at least {model.MIN_TENSION:g}" in (text or "") for text in helps)


def test_the_world_methods_check_their_inputs():
    tendons = len(GRIPPER.active) + len(GRIPPER.passive)
    with simulation.FingerWorld(GRIPPER) as world:
        frames = world.frames()
        for call, message in [
            (lambda: world.reset([0.0, 0.0]), "joint angles q"),
            (lambda: world.reset([0.0, 0.0, 7.0]), "joint angles q"),
            (lambda: world.apply_tendons(frames, [1.0]), "tensions"),
            (lambda: world.apply_tendons(frames, np.full(tendons, np.nan)), "tensions"),
            (lambda: world.apply_tendons(frames[:2], np.ones(tendons)), "frames"),
            (lambda: world.contact_torques(frames, [1.0, 2.0]), "tip_force"),
            (lambda: world.tip(None), "frames"),
            (lambda: world.tip_normal("frames"), "frames"),
            (lambda: world.tensions([0.0, 0.0, 0.0], [np.inf, 0.0]), "command"),
        ]:
            with pytest.raises(InvalidInputError, match=message):
                call()
    with pytest.raises(InvalidInputError, match="closed"):
        world.run(lambda t: np.zeros(2), 0.01)
    with simulation.FingerWorld(GRIPPER, pins=0.005) as world:
        with pytest.raises(InvalidInputError, match="command"):
            world.pin_tensions(world.frames(), [0.0])
        with pytest.raises(InvalidInputError, match="points"):
            world.apply_pin_tendons([], np.zeros(tendons))
