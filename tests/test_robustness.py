"""Bad and extreme inputs: every public entry point gives a valid answer or the
project's own error (a ReproError), never another exception, a NaN or a hang.

The number of generated inputs per function is printed at the end of the run
(see ``pytest_terminal_summary`` in conftest.py).
"""

import contextlib
import dataclasses
import math
from pathlib import Path
from unittest import mock

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from matplotlib.figure import Figure
from PIL import Image

from repro import bridge, cli
from repro import status as repro_status
from repro.common import display, geometry, plotting, sweep, validate
from repro.common.datafiles import REPOSITORY
from repro.common.errors import InvalidInputError, ReproError
from repro.common.status import STATUSES
from repro.ozawa import data as ozawa_data
from repro.ozawa.fingers import bullet as finger_simulation
from repro.ozawa.fingers import model as fingers
from repro.ozawa.fingers import pins
from repro.ozawa.fingers import scene as finger_scene
from repro.ozawa.paper import tables as ozawa_tables
from repro.ozawa.report import figures as ozawa_figures
from repro.ozawa.tdm import atlas as ozawa_atlas
from repro.ozawa.tdm import design as ozawa_design
from repro.ozawa.tdm import mechanism, routing
from repro.takuma import data as takuma_data
from repro.takuma import studies as experiments
from repro.takuma.data import takuma_parameters
from repro.takuma.leg import body as robot
from repro.takuma.leg import chain, construction, design, drawing, model, statics
from repro.takuma.leg.body import BodyParameters
from repro.takuma.leg.robotfile import load_robot
from repro.takuma.paper import monopod, tables
from repro.takuma.paper import routings as takuma_routings
from repro.takuma.report import figures as takuma_figures
from repro.takuma.report import jump_figures
from repro.takuma.report import status as takuma_status
from repro.takuma.sim import knee_travel, scene
from repro.takuma.sim.scene import Actuator
from tests.conftest import ROBUSTNESS_COUNTS

PARAMS = takuma_parameters()
GRIPPER = fingers.gripper_designs()["b"]
EXAMPLES = 1300
ROBUST = settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))

extreme = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-1.0, 1.0),
    st.sampled_from([0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, 5e-324, float("nan"), float("inf")]),
)
pair = st.tuples(extreme, extreme)
anything = st.one_of(extreme, st.none(), st.text(max_size=3), st.lists(extreme, max_size=3), pair)


def finite(value) -> bool:
    array = np.asarray(value, dtype=float)
    return bool(np.all(np.isfinite(array)))


def call(name, function, *args, check=finite, **kwargs):
    ROBUSTNESS_COUNTS[name] += 1
    try:
        result = function(*args, **kwargs)
    except ReproError:
        return None
    assert check(result), f"{name} returned a non-finite result {result!r} for {args!r} {kwargs!r}"
    return result


@ROBUST
@given(anything, anything, extreme)
def test_tangent_directions(point, centre, radius):
    call("geometry.tangent_directions", geometry.tangent_directions, point, centre, radius)


@ROBUST
@given(st.tuples(pair, pair, pair, pair), st.tuples(extreme, extreme, extreme), extreme, st.sampled_from(["paper", "wire", "x"]))
def test_forward_force(points, theta, tension, model):
    call(
        "statics.forward_force",
        statics.forward_force,
        points,
        theta,
        PARAMS.lengths,
        tension,
        model,
        check=lambda w: finite([w.fx, w.fy, w.moment]),
    )


@ROBUST
@given(anything, st.one_of(st.tuples(extreme, extreme, extreme), anything), extreme)
def test_required_moment_arms(force, theta, tension):
    call("statics.required_moment_arms", statics.required_moment_arms, force, theta, PARAMS.lengths, tension, "paper")


@ROBUST
@given(anything, st.one_of(st.none(), extreme), st.one_of(st.none(), extreme), st.sampled_from(["paper", "wire"]))
def test_construct(force, tension, p1, model):
    call(
        "design.construct",
        design.construct,
        PARAMS,
        force,
        tension=tension,
        statics=model,
        p1_along_t1=0.06 if p1 is None else p1,
        check=lambda d: finite(d.points) and finite(d.arms),
    )


@ROBUST
@given(anything, anything, st.sampled_from(["paper", "wire"]))
def test_printed_force(knee, hip, model):
    call(
        "tables.printed_force",
        tables.printed_force,
        PARAMS,
        knee,
        hip,
        model,
        check=lambda w: finite([w.fx, w.fy, w.moment]),
    )


entry = st.one_of(st.integers(-2, 2), extreme, st.text(max_size=1), st.none())
matrix = st.one_of(
    st.none(),
    st.lists(st.lists(entry, max_size=4), max_size=7),
    st.lists(st.lists(st.integers(-1, 1), min_size=2, max_size=2), max_size=12),
    anything,
)


@ROBUST
@given(matrix, matrix)
def test_mechanism(active, passive):
    def analyse(a, e):
        summary = mechanism.Mechanism.from_lists(a, e).summary()
        assert summary["class"] in mechanism.CLASSES
        return summary["bias_force"] if summary["bias_force"] is not None else [0.0]

    call("mechanism.Mechanism.summary", analyse, active, passive)


token = st.one_of(
    st.sampled_from(["design", "force", "table1", "classify", "atlas", "--fx", "--fy", "--knee", "--hip", "--tension",
                     "--statics", "paper", "wire", "--json", "--active", "--passive", "--max-joints", "[[1,-1]]", "nan",
                     "inf", "-1e999", "0", "1", "-0.01", "0.09", "--p1-along-t1"]),
    st.text(max_size=6),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
)  # fmt: skip


@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.lists(token, max_size=8))
def test_cli(argv):
    ROBUSTNESS_COUNTS["cli.main"] += 1
    if "atlas" in argv and "--max-joints" not in argv:
        argv = [*argv, "--max-joints", "1"]  # the full atlas takes seconds; its size limit is tested elsewhere
    code = cli.main(argv)
    assert code in (0, 2)


@ROBUST
@given(st.text(max_size=200), st.integers(0, 6))
def test_corrupted_data_file(text, line):
    import tempfile
    from pathlib import Path

    ROBUSTNESS_COUNTS["data.read_table"] += 1
    original = (Path(__file__).resolve().parents[1] / "data" / "takuma2020_table1.csv").read_text().splitlines()
    original[min(line, len(original) - 1)] = text
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "takuma2020_table1.csv"
        path.write_text("\n".join(original))
        try:
            frame = takuma_data.read(path)
        except ReproError:
            return
        assert all(math.isfinite(v) for v in frame.select_dtypes("number").to_numpy().ravel())


@ROBUST
@given(anything, st.one_of(st.none(), anything), st.booleans())
def test_finger_equilibrium(command, external, unilateral):
    call("fingers.Finger.equilibrium", GRIPPER.equilibrium, command, external, unilateral=unilateral)


@ROBUST
@given(st.one_of(anything, st.lists(extreme, max_size=4)), extreme, extreme)
def test_pin_crossing(angle, radius, distance):
    call("pins.pin_crossing", pins.pin_crossing, angle, radius, distance)


# ---------------------------------------------------------------- every public function of both papers

THETA = np.asarray(PARAMS.jump_posture)
POINTS = tables.routing_points(PARAMS, (-0.01, 0.09), (-0.03, 0.23))
JOINTS = model.joint_positions(THETA, PARAMS.lengths)[:3]
MECH = mechanism.Mechanism.from_lists([[1, 1], [1, -1]], [[-1, 0]])
INDEX = fingers.index_finger()
CHAIN = load_robot(REPOSITORY / "examples" / "robots" / "long_leg.toml").chain
CHAIN_POINTS = CHAIN.points_from_k([[-0.03, 0.2], [-0.01, 0.1]])
CHAIN_JOINTS = CHAIN.joint_positions()
LIBRARY_EXAMPLES = 160
LIBRARY = settings(max_examples=LIBRARY_EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))

huge = st.sampled_from([10**400, -(10**400), 1e300, -1e300, 1e40, 5e-324, 0.0, -0.0])
bad_scalar = st.one_of(extreme, huge, st.none(), st.text(max_size=2), st.just(1j), st.lists(extreme, max_size=3),
                       st.just([[1.0, 2.0], [3.0]]))  # fmt: skip


def integer(low: int, high: int):
    return st.one_of(st.integers(low, high), bad_scalar)


def near(value, scale: float = 0.05):
    """The valid ``value`` and small perturbations of it, or anything bad."""
    array = np.asarray(value, dtype=float)
    jitter = st.lists(st.floats(-scale, scale), min_size=array.size, max_size=array.size).map(
        lambda d: (array + np.reshape(d, array.shape)) if array.ndim else float(array + d[0])
    )
    wrong_shape = st.sampled_from([array.ravel()[:-1], np.append(array.ravel(), 0.0), array.T.ravel()[None]])
    degenerate = st.sampled_from([np.zeros_like(array), np.full_like(array, np.nan), np.full_like(array, 1e300)])
    return st.one_of(st.just(value), jitter, jitter, wrong_shape, degenerate, bad_scalar)


def finite_result(value) -> bool:
    """No NaN or infinity anywhere in a result (arrays, numbers, containers, dataclasses)."""
    if value is None or isinstance(value, (bool, str, np.bool_)):
        return True
    if isinstance(value, dict):
        return all(finite_result(v) for v in value.values())
    if isinstance(value, (list, tuple)):
        return all(finite_result(v) for v in value)
    if dataclasses.is_dataclass(value):
        return all(finite_result(getattr(value, f.name)) for f in dataclasses.fields(value))
    if isinstance(value, geometry.Line):
        return finite_result([value.point, value.direction])
    try:
        return bool(np.all(np.isfinite(np.asarray(value, dtype=float))))
    except (TypeError, ValueError):
        return True


def segment(a, b):
    return geometry.Line(a, geometry.unit(b))


#: Every public function of both papers that takes numbers or arrays: name → (function, argument strategies).
PUBLIC = {
    "geometry.cross": (geometry.cross, [near((1.0, 0.0)), near((0.0, 2.0))]),
    "geometry.rotation": (geometry.rotation, [near(0.3)]),
    "geometry.unit": (geometry.unit, [near((1.0, 2.0))]),
    "geometry.signed_distance": (geometry.signed_distance, [near((0.0, 0.0)), near((0.0, 1.0)), near((1.0, 0.0))]),
    "geometry.Line": (geometry.Line, [near((0.0, 0.0)), st.one_of(st.just((1.0, 0.0)), near((0.6, 0.8)))]),
    "geometry.intersect": (lambda a, b, c, d: geometry.intersect(segment(a, b), segment(c, d)),
                           [near((0.0, 0.0)), near((1.0, 0.0)), near((0.0, 1.0)), near((0.0, 1.0))]),
    "geometry.distance_to_segment": (geometry.distance_to_segment, [near((3.0, 4.0)), near((-1.0, 0.0)), near((0.0, 0.0))]),
    "model.absolute_angles": (model.absolute_angles, [near(THETA, 1.0)]),
    "model.joint_positions": (model.joint_positions, [near(THETA, 1.0), near(PARAMS.lengths)]),
    "model.toe_jacobian": (model.toe_jacobian, [near(THETA, 1.0), near(PARAMS.lengths)]),
    "model.foot_rotation": (model.foot_rotation, [near(THETA, 1.0)]),
    "model.sigma_k_to_sigma0": (model.sigma_k_to_sigma0, [near((0.01, 0.02)), near(THETA), near(PARAMS.lengths)]),
    "model.sigma0_to_sigma_k": (model.sigma0_to_sigma_k, [near(POINTS[1:3]), near(THETA), near(PARAMS.lengths)]),
    "model.link_origin": (model.link_origin, [integer(-2, 5), near(THETA), near(PARAMS.lengths)]),
    "model.to_link": (model.to_link, [near((0.01, -0.2)), integer(-1, 4), near(THETA),
                                      near(PARAMS.lengths)]),
    "model.carry_k": (model.carry_k, [near((0.01, 0.1)), st.integers(0, 3), near(THETA), near(THETA), near(PARAMS.lengths)]),
    "chain.toe_wrench": (lambda tau, t: chain.toe_wrench(CHAIN, tau, t), [near([0.1, 0.0, 1.0], 1e13),
                                                                          st.one_of(st.none(), near(CHAIN.posture))]),
    "chain.torques": (chain.torques, [st.sampled_from(["paper", "wire", "x"]), near(CHAIN_POINTS), near(CHAIN_JOINTS),
                                      st.one_of(st.floats(-100, 100), bad_scalar)]),
    "chain.moment_arms": (chain.moment_arms, [near(CHAIN_POINTS), near(CHAIN_JOINTS)]),
    "chain.forward_force": (lambda p, s, t: chain.forward_force(CHAIN, p, s, t),
                            [near(CHAIN_POINTS), st.sampled_from(["paper", "wire", "x"]), st.one_of(st.none(), near(10.0, 60))]),
    "chain.wire_length_rate": (lambda p, f: chain.wire_length_rate(CHAIN, p, f), [near(CHAIN_POINTS), near((0.0, -3.0), 400)]),
    "chain.carry": (CHAIN.carry, [near((0.0, 0.1)), integer(-1, 4), st.one_of(st.none(), near(CHAIN.posture))]),
    "chain.to_k_reference": (CHAIN.to_k_reference, [near((0.0, -0.2)), integer(-1, 4),
                                                    st.one_of(st.none(), near(CHAIN.posture))]),
    "chain.k_to_sigma0": (CHAIN.k_to_sigma0, [near([[0.0, 0.1], [0.01, 0.2]]), st.one_of(st.none(), near(CHAIN.posture))]),
    "chain.points_to_k": (CHAIN.points_to_k, [near(CHAIN_POINTS), st.one_of(st.none(), near(CHAIN.posture))]),
    "model.MonopodParameters": (
        lambda lengths, tension, p0: model.MonopodParameters(lengths, tension, PARAMS.jump_posture,
                                                             PARAMS.reference_posture, p0, PARAMS.p3_k),
        [near(PARAMS.lengths), st.one_of(st.floats(0, 100), bad_scalar), near(PARAMS.p0_k)]),
    "statics.wire_length": (statics.wire_length, [near(POINTS)]),
    "statics.moment_arms": (statics.moment_arms, [near(POINTS), near(JOINTS)]),
    "statics.torques": (statics.torques, [st.sampled_from(["paper", "wire", "x"]), near(POINTS), near(JOINTS),
                                          st.one_of(st.floats(-100, 100), bad_scalar)]),
    "statics.eq4_rhs": (statics.eq4_rhs, [near(THETA), near(PARAMS.lengths), near(6.8, 500), near(1.5, 10), near(10.0, 60)]),
    "statics.eq5_rhs": (statics.eq5_rhs, [near(THETA), near(PARAMS.lengths), near(-0.68, 1e13)]),
    "statics.toe_wrench": (statics.toe_wrench, [near((0.1, 0.2, 0.3), 1e13), near(THETA, 3.0), near(PARAMS.lengths)]),
    "statics.Routing": (lambda p, t: statics.Routing.from_sigma0(p, t, PARAMS.lengths).points(t), [near(POINTS), near(THETA)]),
    "statics.wire_torques_finite_difference": (
        lambda t, tension, step: statics.wire_torques_finite_difference(statics.Routing.from_sigma0(POINTS, THETA,
                                                                        PARAMS.lengths), t, tension, step),
        [near(THETA), near(10.0, 60), near(1e-6, 1.0)]),
    "design.wire_ends": (lambda t: design.wire_ends(PARAMS, t), [near(THETA, 1.0)]),
    "design.oriented_tangent": (lambda p, c, a: design.oriented_tangent(p, c, a, "P"), [near((2.0, 0.0)), near((0.0, 0.0)),
                                                                                     near(0.5, 3.0)]),
    "design.check_on_links": (design.check_on_links, [near(POINTS), near(JOINTS), st.one_of(st.floats(-1, 2), bad_scalar)]),
    "design.construct_from_p2": (lambda f, s: design.construct_from_p2(PARAMS, f, p2_along_t3=s),
                                 [near((0.0, -6.8), 400), near(0.05, 2.0)]),
    "tables.routing_points": (lambda k, h, t: tables.routing_points(PARAMS, k, h, t),
                              [near((-0.01, 0.09), 2), near((-0.03, 0.23)), near(THETA)]),
    "tables.table_coordinates": (lambda p, t: tables.table_coordinates(PARAMS, p, t), [near(POINTS), near(THETA)]),
    "tables.statics_columns": (lambda p, t: tables.statics_columns(PARAMS, p, tension=t), [near(POINTS), near(10.0, 60)]),
    "tables.circle_radii": (lambda fy, t, th, ln, xi: tables.circle_radii(fy, PARAMS, tension=t, theta=th, lengths=ln, xi=xi),
                            [near(-6.0, 500), near(10.0, 60), near(THETA), near(PARAMS.lengths), near(1.5, 10)]),
    "tables.cells_matching": (tables.cells_matching, [near([1.0, 2.0]), near([1.0, 2.0]), near(0.05)]),
    "tables.rounding_spread": (lambda k, h: tables.rounding_spread(PARAMS, k, h, "wire"),
                               [near((-0.01, 0.09)), near((-0.03, 0.23))]),
    "robot.BodyParameters": (lambda m, f: robot.BodyParameters(trunk_mass=m, friction=f).scaled(1.3).masses,
                             [st.one_of(st.floats(-1, 20), bad_scalar), st.one_of(st.floats(-1, 20), bad_scalar)]),
    "robot.link_coms": (lambda d: robot.link_coms(PARAMS, d), [near(0.05, 3.0)]),
    "robot.pulley_locals": (lambda p, t: robot.pulley_locals(PARAMS, p, t), [near(POINTS), near(THETA)]),
    "scene.Actuator": (lambda t: Actuator(tension=t).tension, [st.one_of(st.floats(-10, 1e7), bad_scalar)]),
    "mechanism.rank": (mechanism.rank, [near([[1.0, 2.0], [3.0, 4.0]], 1e3)]),
    "mechanism.classify_ranks": (mechanism.classify_ranks, [st.one_of(st.booleans(), bad_scalar), st.integers(-1, 4),
                                                            st.integers(-1, 4), integer(-1, 4)]),
    "mechanism.positive_bias_force": (mechanism.positive_bias_force, [near([[1.0, 1.0], [-1.0, -1.0]], 2)]),
    "mechanism.null_vector": (mechanism.null_vector, [near([[1.0, 1.0]], 2)]),
    "mechanism.extreme_rays": (mechanism.extreme_rays, [near([[1.0, 1.0], [-1.0, -1.0], [0.0, 1.0]], 2)]),
    "mechanism.subtdm_partitions": (mechanism.subtdm_partitions, [near([[1.0, 1.0], [-1.0, -1.0], [1.0, 0.0], [-1.0, 0.0]], 1)]),
    "mechanism.Mechanism": (lambda a, e: mechanism.Mechanism(a, e).summary(), [near(MECH.active, 2), near(MECH.passive, 2)]),
    "mechanism.equilibrium_shift": (lambda d, ka, ke, r: mechanism.equilibrium_shift(MECH, d, ka, ke, r),
                                    [near([0.1, 0.2]), near(1.0, 1e8), near([2.0], 1e8), st.one_of(st.none(), near(0.01))]),
    "mechanism.controllable_subspace": (lambda ka, ke: mechanism.controllable_subspace(MECH, ka, ke),
                                        [near([1.0, 2.0], 1e8), near(1.0, 1e8)]),
    "fingers.Finger": (lambda t, k, s: dataclasses.replace(GRIPPER, torsion=t, passive_stiffness=k, servo=s).equilibrium([0, 0]),
                       [near(np.zeros(3), 1e8), near(GRIPPER.passive_stiffness, 1e8), near(2000.0, 1e8)]),
    "fingers.active_tensions": (GRIPPER.active_tensions, [near([0.3, 0.3, 0.3], 10), near([0.0, 0.0])]),
    "fingers.hold": (GRIPPER.hold, [near([0.3, 0.3, 0.3], 10), near(1.0, 10)]),
    "fingers.command_for": (INDEX.command_for, [near([0.0, 0.5, 0.5, 0.5], 10), near(10.0, 10)]),
    "fingers.gripper_designs": (lambda r: fingers.gripper_designs(r)["c"].passive, [near(0.005, 2.0)]),
    "fingers.eq49_tensions": (fingers.eq49_tensions, [near(0.5, 10), near(0.02, 1e8), near(0.005, 2.0), near(1.0, 1e7)]),
    "fingers.constraint_error": (fingers.constraint_error, [near([0.1, 0.2, 0.3], 10)]),
    "fingers.index_finger": (lambda k: fingers.index_finger(k).pretension, [near(500.0, 1e8)]),
    "fingers.fingertip_torques": (fingers.fingertip_torques, [near([0.0, 0.5, 0.5, 0.5], 10), near(1.0, 1e7)]),
    "fingers.tip_jacobian": (fingers.tip_jacobian, [near([0.5, 0.5, 0.5], 10)]),
    "fingers.fingertip_stiffness": (lambda q: fingers.fingertip_stiffness(GRIPPER, q), [near([0.5, 0.5, 0.5], 10)]),
    "pins.pin_tendons": (pins.pin_tendons, [near(GRIPPER.active, 1), near([0.3, 0.3, 0.3], 10), near(0.005, 2.0)]),
    "pins.pin_spreads": (pins.pin_spreads, [near(GRIPPER.active, 1), near([0.3, 0.3, 0.3], 10), near(0.005, 2.0)]),
    "pins.pin_stiffness": (lambda q, c, d: pins.pin_stiffness(GRIPPER, q, c, d), [near([0.3, 0.3, 0.3], 10), near([0.0, 0.0]),
                                                                                near(0.005, 2.0)]),
    "ozawa.tdm.design.series_property": (ozawa_design.series_property, [near([[1.0, 1.0, 0.0]], 2)]),
    "ozawa.tdm.design.canonical_w": (lambda dof, tendons, a: ozawa_design.canonical_w(dof, tendons, a=a),
                                 [integer(-1, 12), integer(-1, 12),
                                  near([1.0, 1.0], 2)]),
    "ozawa.tdm.design.design_product": (
        ozawa_design.design_product, [near(np.eye(2), 1), near([[1.0], [-1.0]]), near([[0.5, 0.5]])]
    ),
    "ozawa.tdm.design.design_subtdm": (lambda t, tendons, seed: ozawa_design.design_subtdm(t, tendons, seed=seed),
                                   [near([[1.0, 1.0]], 1), integer(-1, 12),
                                    integer(-1, 10)]),
    "ozawa.tdm.design.design_tdm": (lambda t: ozawa_design.design_tdm([{"T": t, "tendons": 2}]), [near([[1.0]], 1)]),
    "atlas.surjections": (ozawa_atlas.surjections, [integer(-2, 70), integer(-2, 70)]),
    "atlas.pair_weight": (ozawa_atlas.pair_weight, [integer(-2, 70), st.integers(-1, 8), st.integers(-1, 8)]),
    "atlas.row_vectors": (ozawa_atlas.row_vectors, [integer(-1, 6)]),
    "atlas.has_positive_bias": (ozawa_atlas.has_positive_bias, [near([[1.0, 1.0], [-1.0, -1.0]], 1)]),
    "atlas.count": (ozawa_atlas.count, [integer(-1, 5), integer(-1, 12)]),
    "atlas.atlas": (ozawa_atlas.atlas, [integer(-1, 6)]),
    "atlas.brute_force": (ozawa_atlas.brute_force, [integer(-1, 5), integer(-1, 12)]),
}  # fmt: skip

#: The registry before the walk of every public name added to it (below).
_BEFORE_THE_WALK = set(PUBLIC)

# ---------------------------------------------------------------- added with the walk of every public name
# (tests/test_robustness_coverage.py): the helpers every check goes through, the display and table
# helpers of the book, the studies' and figures' own arguments.


class Drawing(Exception):
    """Raised by the stand-in for ``subplots``: the arguments passed every check and drawing would start."""


def _drawing(*args, **kwargs):
    raise Drawing


def before_drawing(function):
    """``function`` with every figure module's ``subplots`` replaced by a stand-in raising
    :class:`Drawing`: an input that reaches it passed every check (the call returns None)
    and no figure is drawn (the figures themselves are tested in tests/test_figures.py)."""

    def call(*args):
        with contextlib.ExitStack() as stack:
            for module in (takuma_figures, jump_figures, ozawa_figures, routing, drawing):
                stack.enter_context(mock.patch.object(module, "subplots", _drawing))
            try:
                return function(*args)
            except Drawing:
                return None

    return call


#: What a caller may pass for the monopod's parameters instead of a MonopodParameters.
wrong_params = st.one_of(st.sampled_from([PARAMS.as_dict(), "paper", 0.1, GRIPPER]), bad_scalar.filter(lambda v: v is not None))
params_or_wrong = st.one_of(st.none(), st.just(PARAMS), wrong_params)
statics_names = st.one_of(st.sampled_from(["paper", "wire", "x", "Paper"]), bad_scalar)
FRAME = pd.DataFrame({"a": [1.5, -0.0, float("nan")], "b": ["x", "y", "z"]})
frames = st.one_of(st.just(FRAME), bad_scalar, st.just(FRAME.to_dict()))
formats = st.one_of(st.none(), st.sampled_from(["{:.1f}", "{:d}", "{:.1f", "{0[1]}", "{x}"]),
                    st.dictionaries(st.sampled_from(["a", "b", "c"]), st.sampled_from(["{:.2f}", "{:d}", 3, None]), max_size=2),
                    bad_scalar)  # fmt: skip
uuids = st.one_of(st.sampled_from(["t", "t-1", "1t", "t t"]), st.text(max_size=3), bad_scalar)
decimals = st.one_of(st.none(), integer(-1, 20))
texts = st.one_of(st.text(max_size=6), bad_scalar)
matrix_texts = st.one_of(st.text(alphabet="[]-−+,.;0123456789e ", max_size=24), st.text(max_size=6), bad_scalar,
                         st.sampled_from(["[[1, -1], [0, 2]]", "[1 −1; 0 2]", "[[1e999]]", "[[" * 30 + "1" + "]]" * 30,
                                          "[[1], [1, 2]]", "[[+-1]]"]))  # fmt: skip
jacobians = st.one_of(matrix, near([[1.0, -1.0, 0.0], [0.0, 1.0, 1.0]], 2))
TRACE_FRAME = pd.DataFrame({"parameter": ["tension", "tension"], "routing": ["a", "a"], "value": [5.0, np.inf],
                            "push_angle_deg": [1.0, 2.0]})  # fmt: skip
STATUS_NAMES = st.one_of(st.sampled_from(sorted(STATUSES)), texts)
MAP_FRAME = pd.DataFrame({"xk_m": [0.0, 0.005], "yk_m": [0.1, 0.1], "push_angle_deg": [1.0, 2.0], "apex_rise_m": [0.01, 0.02],
                          "lifted_off": [True, True]})  # fmt: skip


def wrong_params_only(params, *rest) -> bool:
    """Let through only a call with a wrong ``params``: with the right one the study runs for seconds
    (it is run by its own test and the book)."""
    return params is not None and not isinstance(params, model.MonopodParameters)


def refused_or_default(*defaults):
    """Let through only a call with some argument not its default: the default call draws or runs the
    whole figure or study (tests/test_figures.py and the book make it)."""
    return lambda *args: any(a is not d for a, d in zip(args, defaults))


ROUTED = routing.route([[1, 1], [1, -1]])
PRINTED_ROW = next(ozawa_data.ozawa_printed_tables().itertuples(index=False))


PUBLIC.update({
    # ------------------------------------------------ the checks every boundary goes through
    "validate.as_array": (lambda v, low: validate.as_array(v, (2,), "value", 10.0, low=low),
                          [near((1.0, 2.0), 20), st.one_of(st.none(), st.just(0.0))]),
    "validate.as_bounded": (lambda v, o: validate.as_bounded(v, "value", 0.0, 1.0, low_open=o), [near(0.5, 2), st.booleans()]),
    "validate.as_count": (lambda v: validate.as_count(v, "count", 0, 5), [st.one_of(integer(-2, 8), st.just(np.int64(3)),
                                                                                   st.just(True), st.just(10**400))]),
    "validate.as_finite": (lambda v: validate.as_finite(v, "value"), [near(0.5, 1e13)]),
    "validate.as_path": (lambda v: validate.as_path(v, "path"), [st.one_of(st.text(max_size=4), bad_scalar, st.binary(max_size=2),
                                                                          st.sampled_from([Path("a"), Path(""), "a\0b"]))]),
    "validate.as_point": (lambda v: validate.as_point(v, "point"), [near((0.1, 0.2), 1e7)]),
    "validate.as_points": (lambda v, c: validate.as_points(v, c), [near(POINTS), st.sampled_from([4, 3])]),
    "validate.as_posture": (validate.as_posture, [near(THETA, 10)]),
    "validate.as_vector": (lambda v: validate.as_vector(v, 3, "v"), [near([1.0, 2.0, 3.0], 1e7)]),
    "validate.as_scalar": (lambda v: validate.as_scalar(v, "v"), [st.one_of(near(1.0, 1e7), near([1.0], 1e7))]),
    "validate.as_angles": (lambda v, n: validate.as_angles(v, n, "q"), [near([0.1, 0.2], 10), st.sampled_from([2, None])]),
    "validate.as_stiffness": (lambda v, p: validate.as_stiffness(v, 2, "k", positive=p), [near([1.0, 2.0], 1e8), st.booleans()]),
    "validate.as_jacobian": (lambda v, c: validate.as_jacobian(v, "J", c), [jacobians, st.sampled_from([None, 3, 2])]),
    # ------------------------------------------------ the book's display helpers
    "display.table": (display.table, [frames, uuids, formats]),
    "display.split_table": (display.split_table, [frames, uuids, st.one_of(st.sampled_from(["b", ["b"], ["b", "a"], "c", ""]),
                                                                           bad_scalar), formats, integer(-1, 5)]),
    # A name that is not a text is returned as it is.
    "display.header": (lambda n: display.header(n) if isinstance(n, str) else display.header(n) is n,
                       [st.one_of(st.sampled_from(["desired_fy_n", "spin_deg_s", "xi_rad", "a_"]), texts)]),
    "display.worded": (display.worded, [frames, st.one_of(st.none(), st.just({"a": "A"}),
                                                         st.dictionaries(st.text(max_size=2), texts, max_size=2), bad_scalar)]),
    "display.matrix_latex": (display.matrix_latex, [st.one_of(jacobians, near([1.0, -0.0], 2)), decimals]),
    "display.matrix_html": (display.matrix_html, [st.one_of(jacobians, near([1.0, -0.0], 2)), decimals]),
    "display.typeset_matrices": (display.typeset_matrices, [matrix_texts, decimals]),
    "display.matrix": (display.matrix, [jacobians, texts, decimals, texts]),
    "display.matrices": (display.matrices, [st.one_of(st.dictionaries(st.one_of(st.text(max_size=3), st.integers(), st.none()),
                                                                      jacobians, max_size=2), bad_scalar), decimals, texts]),
    "display.listing": (display.listing, [st.one_of(st.lists(texts, max_size=3), st.lists(st.integers(), max_size=2), texts,
                                                    bad_scalar)]),
    "display.count_of": (display.count_of, [integer(-1, 6), integer(-1, 6), st.one_of(st.text(max_size=3), st.none())]),
    "display.power_of_ten": (display.power_of_ten, [st.one_of(near(4e-4, 1e6), st.just(0.0), bad_scalar)]),
    "takuma.data.printed_jump": (takuma_data.printed_jump, [st.one_of(st.sampled_from(["successful", "failed"]), texts,
                                                                       bad_scalar)]),
    "tables.printed_jump_points": (lambda t: tables.printed_jump_points(PARAMS, t), [st.one_of(
        st.sampled_from(["successful", "failed"]), texts, bad_scalar)]),
    "plotting.thousands": (plotting.thousands, [st.one_of(st.integers(-(10**20), 10**20), near(12345.6, 1e9))]),
    "status.badge": (repro_status.badge, [STATUS_NAMES, st.one_of(st.none(), texts)]),
    "sweep.task_key": (sweep.task_key, [st.one_of(st.just("repro.takuma.studies.jump_task"), texts),
                                        st.one_of(st.dictionaries(st.text(max_size=3), anything, max_size=3), anything)]),
    "ozawa.data.load": (ozawa_data.load, [st.one_of(st.sampled_from(["ozawa2014_table5.csv", "takuma2020_table1.csv", "../x"]),
                                                    texts)]),
    "takuma.data.load": (takuma_data.load, [st.one_of(st.sampled_from(["takuma2020_table1.csv", "ozawa2014_table5.csv"]),
                                                      texts)]),
    "takuma.data.parameters_or_default": (takuma_data.parameters_or_default, [params_or_wrong]),
    # ------------------------------------------------ the monopod's model, statics and chain
    "model.check_lengths": (model.check_lengths, [near(PARAMS.lengths)]),
    "model.check_link": (model.check_link, [integer(-1, 5)]),
    "model.toe_position": (model.toe_position, [near(THETA, 1.0), near(PARAMS.lengths)]),
    "model.from_link": (model.from_link, [near((0.01, -0.2)), integer(-1, 4), near(THETA), near(PARAMS.lengths)]),
    "statics.check_statics": (statics.check_statics, [statics_names]),
    "statics.eq2_torques_as_printed": (statics.eq2_torques_as_printed, [near(POINTS), near(JOINTS),
                                                                        st.one_of(st.floats(-100, 100), bad_scalar)]),
    "statics.paper_torques": (statics.paper_torques, [near(POINTS), near(JOINTS), st.one_of(st.floats(-100, 100), bad_scalar)]),
    "statics.wire_torques": (statics.wire_torques, [near(POINTS), near(JOINTS), st.one_of(st.floats(-100, 100), bad_scalar)]),
    "tables.check_reading": (tables.check_reading, [st.one_of(st.sampled_from(sorted(tables.READINGS)), texts)]),
    # inf is the margin "none" (checked here as 1.0 m, any finite stand-in).
    "design.check_margin": (lambda m: min(design.check_margin(m), 1.0),
                            [st.one_of(near(0.01, 2.0), st.just(math.inf), st.just(-math.inf))]),
    "chain.force_from_polar": (chain.force_from_polar, [near(6.8, 1e4), near(1.5, 20)]),
    "chain.required_arms": (lambda f, s, t, th: chain.required_arms(CHAIN, f, s, t, th),
                            [near((0.0, -6.8), 400), statics_names, st.one_of(st.none(), near(10.0, 60)),
                             st.one_of(st.none(), near(CHAIN.posture))]),
    "construction.design": (lambda f, s, t: construction.design(CHAIN, f, statics=s, tension=t, free=[0.05]),
                     [near((0.0, -6.8), 400), statics_names, st.one_of(st.none(), near(10.0, 60))]),
    "drawing.plot_designs": (before_drawing(drawing.plot_designs), [st.one_of(st.just({"a": None}), bad_scalar), integer(-1, 4)]),
    "robot.heel_length": (robot.heel_length, [st.one_of(st.just(PARAMS), wrong_params)]),
    "robot.trunk_com_distance": (robot.trunk_com_distance, [st.one_of(st.just(PARAMS), wrong_params),
                                                            st.one_of(st.just(BodyParameters()), bad_scalar)]),
    "robot.urdf": (lambda p, b, base: robot.urdf(p, b, planar_base=base),
                   [st.one_of(st.just(PARAMS), wrong_params), st.one_of(st.just(BodyParameters()), bad_scalar),
                    st.one_of(st.booleans(), bad_scalar)]),
    "bridge.jump_routing": (bridge.jump_routing, [params_or_wrong]),
    "bridge.wire_mechanism": (bridge.wire_mechanism, [params_or_wrong, st.one_of(st.none(), near(POINTS))]),
    "bridge.standing_mechanism": (bridge.standing_mechanism, [params_or_wrong, st.one_of(st.none(), near(POINTS))]),
    "bridge.full_design": (bridge.full_design, [params_or_wrong, st.one_of(st.none(), near(POINTS))]),
    # ------------------------------------------------ the monopod's tables, studies and figures
    "tables.table1": (tables.table1, [params_or_wrong, statics_names]),
    "tables.c3_tension_interval": (tables.c3_tension_interval, [params_or_wrong]),
    "tables.force_table": (tables.force_table, [params_or_wrong, st.one_of(st.sampled_from(sorted(tables.READINGS)), texts)]),
    "tables.reading_scores": (tables.reading_scores, [params_or_wrong]),
    "tables.table1_hypotheses": (tables.table1_hypotheses, [params_or_wrong]),
    "takuma.paper.routings.rounding_table": (takuma_routings.rounding_table, [params_or_wrong]),
    "tables.design_near_printed": (lambda f, k, h, s: tables.design_near_printed(PARAMS, f, k, h, s),
                                   [near((0.0, -6.8), 400), near((-0.01, 0.09)), near((-0.03, 0.23)), statics_names]),
    "tables.xi_hypotheses": (tables.xi_hypotheses, [st.one_of(st.none(), st.just(takuma_data.load("takuma2020_table3.csv")),
                                                              frames)]),
    "tables.eq2_vs_wire_sample": (tables.eq2_vs_wire_sample, [params_or_wrong, integer(-1, 5), integer(-1, 5)]),
    "takuma.paper.routings.construction_gaps": (takuma_routings.construction_gaps,
                                                [params_or_wrong, statics_names, integer(-2, 2)]),
    "takuma.paper.routings.construction_gap_search": (takuma_routings.construction_gap_search,
                                                      [params_or_wrong, statics_names, integer(-2, 2), integer(-1, 70),
                                                       st.one_of(st.none(), frames)]),
    "takuma.report.figures.figure_construction": (before_drawing(takuma_figures.figure_construction),
                                           [params_or_wrong, near(-7.0, 1e3), statics_names]),
    "takuma.report.figures.figure_force_panels": (
        before_drawing(takuma_figures.figure_force_panels), [params_or_wrong, statics_names]
    ),
    "takuma.report.figures.figure_p1_family": (before_drawing(takuma_figures.figure_p1_family),
                                        [params_or_wrong, near(-6.8, 1e3), statics_names, integer(-1, 9)]),
    "takuma.report.figures.figure_table1": (before_drawing(takuma_figures.figure_table1), [params_or_wrong]),
    "takuma.report.figures.figure_monopod": (before_drawing(takuma_figures.figure_monopod), [params_or_wrong, near(-6.8, 1e3),
                                                                                      statics_names]),
    "takuma.report.figures.figure_predicted_measured": (before_drawing(lambda p, s: takuma_figures.figure_predicted_measured(
        p, reading_sign=s)), [params_or_wrong, near(-1.0, 1e3)]),
    "takuma.report.figures.figure_robustness": (before_drawing(takuma_figures.figure_robustness),
                                         [st.one_of(st.just(TRACE_FRAME), frames), integer(-1, 5)]),
    "takuma.report.figures.figure_outcome_map": (before_drawing(lambda f, k, p, pulley: takuma_figures.figure_outcome_map(
        f, k, p, pulley=pulley)), [st.one_of(st.just(MAP_FRAME), frames), st.one_of(st.none(), st.just({"a": (0.0, 0.1)}),
                                                                                     bad_scalar),
                                   st.one_of(st.none(), near((0.0, 0.1))), st.one_of(st.sampled_from(["knee", "hip"]), texts)]),
    "takuma.report.figures.figure_force_trace": (
        before_drawing(lambda t, d, s: takuma_figures.figure_force_trace(t, d, reading_sign=s)),
                                          [st.one_of(st.just({"a": {"welded": ([0.0, 0.1], [[1.0, 2.0], [1.0, 2.0]])}}),
                                                     bad_scalar),
                                           st.one_of(st.just({"a": 1.0}), bad_scalar), near(-1.0, 1e3)]),
    "takuma.report.status.eq2_comparison": (takuma_status.eq2_comparison, [params_or_wrong]),
    "takuma.report.status.construction_residual": (takuma_status.construction_residual, [params_or_wrong]),
    **{f"takuma.report.status.{name}": (getattr(takuma_status, name), [params_or_wrong])
       for name in ("eq5_entry", "eq2_entry", "table1_entry", "construction_entry", "table2_pulleys_entry",
                    "table3_pulleys_entry", "design_forces_entry", "direction_table", "direction_entry",
                    "relative_errors_entry", "measured_forces_entry", "xi_entry", "jump_entry", "wire_design_jump_entry",
                    "force_traces_entry", "limitations_entry", "takuma_entries")},
    "takuma.report.status.simulation_assumptions": (takuma_status.simulation_assumptions, [st.one_of(st.none(), texts)]),
    # ------------------------------------------------ Ozawa's design, atlas, routing, tables and figures
    "ozawa.tdm.design.has_series_rows": (ozawa_design.has_series_rows, [jacobians]),
    "ozawa.tdm.design.is_stm": (ozawa_design.is_stm, [jacobians]),
    "ozawa.tdm.design.is_cstm": (ozawa_design.is_cstm, [jacobians]),
    "ozawa.tdm.design.is_tstm": (ozawa_design.is_tstm, [jacobians]),
    "atlas.joint_symmetries": (ozawa_atlas.joint_symmetries, [integer(-1, 4), st.one_of(near([[1, 0], [0, 1]], 1), matrix)]),
    "atlas.candidate_directions": (ozawa_atlas.candidate_directions, [integer(-1, 5)]),
    "routing.route": (routing.route, [jacobians, near(0.005, 2.0)]),
    "routing.draw_routing": (before_drawing(lambda a, s, labels: routing.draw_routing(Figure().add_subplot(), ROUTED, active=a,
                                                                                      springs=s, labels=labels)),
                             [st.one_of(st.none(), integer(-1, 4)), st.one_of(st.none(), near([1.0, 1.0], 1e8)),
                              st.one_of(st.booleans(), bad_scalar)]),
    "routing.legend_height": (routing.legend_height, [st.one_of(st.just(routing.routing_legend_handles()), bad_scalar),
                                                      integer(-1, 4)]),
    "ozawa.paper.tables.label_class": (
        ozawa_tables.label_class, [st.one_of(st.sampled_from(["CS-2", "UF-1", "N-1", "X-1"]), texts)]
    ),
    "ozawa.paper.tables.rows_as_set": (ozawa_tables.rows_as_set, [jacobians]),
    "ozawa.paper.tables.audit": (ozawa_tables.audit, [integer(-1, 3)]),
    "ozawa.paper.tables.reconstruct": (lambda row, m: ozawa_tables.reconstruct(row, None, m),
                                 [st.one_of(st.just(PRINTED_ROW), bad_scalar), integer(-1, 3)]),
    "ozawa.paper.tables.regenerated_tables": (
        ozawa_tables.regenerated_tables, [st.one_of(st.sampled_from(["printed", "reconstructed"]),
                                                                                    texts)]),
    "ozawa.report.figures.figure_routing": (before_drawing(ozawa_figures.figure_routing),
                                     [jacobians, st.one_of(st.none(), jacobians), texts,
                                      st.one_of(st.none(), near([1.0, 1.0, 1.0], 1e8))]),
    "ozawa.report.figures.figure_example_mechanisms": (
        before_drawing(ozawa_figures.figure_example_mechanisms), [integer(-1, 25)]
    ),
})  # fmt: skip


#: A run and a jump as the figures take them (their drawing is tested in tests/test_figures.py).
FINGER_RUN = finger_simulation.Run()
GRASP_RUNS = {"b": FINGER_RUN}
JUMP_RUN = scene.Trajectory(time=[0.0, 0.001], com_velocity=[(0.0, 0.0), (0.0, 0.1)], frame_times=[0.0])
#: Values that each argument of a figure refuses, beside its one valid value (refused_or_default).
refused_runs = st.sampled_from([None, {}, "runs", {"b": 1.0}, [FINGER_RUN]])
refused_trajectory = st.sampled_from([None, "run", {"time": [0.0]}, 1.0])
refused_path = st.sampled_from(["", "a\0b", None, 3, b"x.gif"])
refused_text = st.sampled_from([None, 3, ["t"]])
refused_mass = st.sampled_from([0.0, -1.0, float("nan"), float("inf"), "1", 1e9, [0.1]])
refused_length = st.sampled_from([0.0, -0.01, 2.0, float("nan"), "0.01", None, [0.01]])
refused_time = st.sampled_from([-1.0, float("nan"), float("inf"), 1e9, "0.1", None, [0.1, 0.2]])
refused_points = st.sampled_from(["x", [[0.0]], np.full((4, 2), np.nan), 1.0])
refused_cylinder = st.sampled_from([None, (0.0, 0.0, 0.01), "cylinder"])

PUBLIC.update({
    "fingers.check_radius": (fingers.check_radius, [near(0.005, 2.0)]),
    "fingers.contact_posture": (lambda c, q0, f: fingers.contact_posture(INDEX, c, q0, f),
                                [near(INDEX.command_for([0.0, 0.5, 0.5, 0.5]), 10), near([0.0, 0.5, 0.5, 0.5], 10),
                                 near(0.2, 1e3)]),
    "knee_travel.knee_routings": (knee_travel.knee_routings, [params_or_wrong]),
    "monopod.monopod_toml": (monopod.monopod_toml, [params_or_wrong, st.one_of(st.none(), st.just(BodyParameters()),
                                                                                   bad_scalar)]),
    "scene.check_monopod_objects": (
        lambda p, b, a, s, c: scene.check_monopod_objects(p, body=b, actuator=a, settings=s, clamped=c),
        [st.one_of(st.just(PARAMS), wrong_params), st.one_of(st.none(), st.just(BodyParameters()), bad_scalar),
         st.one_of(st.none(), st.just(Actuator()), bad_scalar), st.one_of(st.none(), st.just(scene.Settings()),
                                                                          bad_scalar),
         st.one_of(st.booleans(), bad_scalar)]),
    "experiments.pulley_grid": (lambda p, pulley, step, w, n: experiments.pulley_grid(p, pulley, step=step, half_width=w,
                                                                                      count=n),
                                [params_or_wrong, st.one_of(st.sampled_from(["knee", "hip"]), texts), near(0.005, 0.1),
                                 near(0.035, 0.5), st.one_of(st.none(), integer(-1, 12))]),
    "experiments.knee_grid": (experiments.knee_grid, [params_or_wrong, near(0.005, 0.1), near(0.035, 0.5)]),
    "experiments.outcome_map_tasks": (lambda p, pulley, step, w, n: experiments.outcome_map_tasks(p, pulley=pulley, step=step,
                                                                                              half_width=w, count=n),
                                      [params_or_wrong, st.one_of(st.sampled_from(["knee", "hip"]), texts), near(0.005, 0.1),
                                       near(0.035, 0.5), st.one_of(st.none(), integer(-1, 12))]),
    **{f"experiments.{name}": (getattr(experiments, name), [params_or_wrong])
       for name in ("jump_designs", "design_knees", "jump_table", "trajectories", "force_plate_table")},
    "takuma.report.jump_figures.trajectories_with_contacts": (jump_figures.trajectories_with_contacts, [params_or_wrong]),
    "takuma.report.jump_figures.ground_reaction": (jump_figures.ground_reaction,
                                                   [st.one_of(st.just(JUMP_RUN), refused_trajectory),
                                                    st.one_of(st.none(), near(0.2, 10.0))]),
    "takuma.report.jump_figures.jump_gif": (before_drawing(jump_figures.jump_gif),
                                [st.one_of(st.just(JUMP_RUN), refused_trajectory), st.one_of(st.just("j.gif"), refused_path),
                                 st.one_of(st.just(""), refused_text), st.one_of(st.none(), refused_points),
                                 st.one_of(st.none(), wrong_params), st.one_of(st.none(), refused_mass)]),
    "takuma.report.jump_figures.figure_jump_frames": (before_drawing(jump_figures.figure_jump_frames),
                                          [st.one_of(st.just({"a": JUMP_RUN}), refused_runs, st.just({"a": None})),
                                           st.one_of(st.none(), st.sampled_from(["x", [1.0]])),
                                           st.one_of(st.none(), wrong_params), st.one_of(st.none(), refused_mass)]),
    "ozawa.report.figures.grasp_gif": (before_drawing(ozawa_figures.grasp_gif),
                                [st.one_of(st.just(GRASP_RUNS), refused_runs),
                                 st.one_of(st.just(finger_scene.GRASP_CYLINDER), refused_cylinder),
                                 st.one_of(st.just("g.gif"), refused_path), st.one_of(st.just(0.01), refused_length),
                                 st.one_of(st.just(0.45), refused_time), st.one_of(st.just(0.01), refused_time, st.just(1e-9))]),
    "ozawa.report.figures.figure_finger_grasp": (before_drawing(ozawa_figures.figure_finger_grasp),
                                          [st.one_of(st.just(GRASP_RUNS), refused_runs),
                                           st.one_of(st.just(finger_scene.GRASP_CYLINDER), refused_cylinder),
                                           st.one_of(st.just((0.0, 0.1)), refused_time),
                                           st.one_of(st.just(0.01), refused_length)]),
})  # fmt: skip

#: The entries the walk added take fewer examples each (there are as many of them as before, and
#: most are thin checks): the suite stays fast.
WALK_EXAMPLES = 30
WALKED = set(PUBLIC) - _BEFORE_THE_WALK
#: Fewer still for the functions whose every call takes milliseconds (a drawing, a construction).
BUDGET = {**{name: WALK_EXAMPLES for name in WALKED}, "routing.draw_routing": 20, "tables.design_near_printed": 20,
          **{f"takuma.report.figures.{name}": 10 for name in ("figure_p1_family", "figure_monopod", "figure_construction",
                                                        "figure_predicted_measured")}}  # fmt: skip

#: Functions whose valid inputs are expensive: only sizes this small are let through here.
CHEAP = {
    "atlas.count": lambda joints, tendons: not (isinstance(joints, int) and isinstance(tendons, int) and joints * tendons > 4
                                                 and 1 <= joints <= 3 and 1 <= tendons <= 2 * joints),
    "atlas.atlas": lambda n: not (isinstance(n, int) and 2 <= n <= 3),
    "atlas.brute_force": lambda joints, tendons: not (isinstance(joints, int) and isinstance(tendons, int)
                                                       and 3 < joints * tendons <= 8),
    **{name: wrong_params_only for name in ("tables.reading_scores", "tables.table1_hypotheses",
                                            "takuma.paper.routings.rounding_table", "takuma.paper.routings.construction_gaps",
                                            "takuma.paper.routings.construction_gap_search",
                                            "takuma.report.status.construction_residual")},
    **{name: wrong_params_only for name in PUBLIC if name.startswith("takuma.report.status.") and name.endswith("entries")},
    **{name: wrong_params_only for name in PUBLIC if name.startswith("takuma.report.status.") and name.endswith("_entry")},
    "takuma.report.status.direction_table": wrong_params_only,
    "ozawa.paper.tables.audit": lambda m: m not in (1, 2, 3) or type(m) is not int,
    "ozawa.paper.tables.reconstruct": lambda row, m: m not in (2, 3) or type(m) is not int,
    "ozawa.paper.tables.regenerated_tables": lambda use: use not in ("printed", "reconstructed"),
    **{f"experiments.{name}": wrong_params_only
       for name in ("jump_designs", "design_knees", "jump_table", "trajectories", "force_plate_table")},
    "takuma.report.jump_figures.trajectories_with_contacts": wrong_params_only,
    # A figure's all-valid call draws (tests/test_figures.py does): only calls with a refused argument.
    "takuma.report.jump_figures.jump_gif": refused_or_default(JUMP_RUN, "j.gif", "", None, None, None),
    "takuma.report.jump_figures.figure_jump_frames": lambda runs, routings, params, mass: not (
        runs is not None and isinstance(runs, dict) and runs.get("a") is JUMP_RUN and routings is None and params is None
        and mass is None),
    "ozawa.report.figures.grasp_gif": refused_or_default(GRASP_RUNS, finger_scene.GRASP_CYLINDER, "g.gif", 0.01, 0.45, 0.01),
    "ozawa.report.figures.figure_finger_grasp": refused_or_default(GRASP_RUNS, finger_scene.GRASP_CYLINDER, (0.0, 0.1), 0.01),
    # The mechanisms are computed before any drawing (a second): only refused column counts.
    "ozawa.report.figures.figure_example_mechanisms": lambda columns: not (type(columns) is int and 1 <= columns <= 23),
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_every_public_function_checks_its_inputs(name):
    function, strategies = PUBLIC[name]

    @settings(LIBRARY, max_examples=BUDGET.get(name, LIBRARY_EXAMPLES))
    @given(st.tuples(*strategies))
    def run(arguments):
        if name in CHEAP and not CHEAP[name](*arguments):
            return  # a valid but expensive size; the size limits themselves are tested below
        ROBUSTNESS_COUNTS[f"library: {name}"] += 1
        try:
            result = function(*arguments)
        except ReproError:
            return
        assert finite_result(result), f"{name} returned a non-finite result for {arguments!r}"

    run()


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: geometry.distance_to_segment((1.0, 1.0), (0.0, 0.0), (0.0, 0.0)), "zero length"),
        (lambda: geometry.cross((1.0,), (1.0, 2.0)), "a must have shape"),
        (lambda: geometry.rotation(float("nan")), "angle"),
        (lambda: model.joint_positions(THETA, (0.135, 0.11, 0.1)), "link lengths"),
        (lambda: model.joint_positions(THETA, (0.135, 0.11, 0.1, 30.0)), "link lengths"),
        (lambda: model.link_origin(7, THETA, PARAMS.lengths), "link"),
        (lambda: statics.forward_force(POINTS, THETA, PARAMS.lengths, 10**400, "wire"), "tension"),
        (lambda: statics.forward_force(POINTS, THETA, PARAMS.lengths, 1e6, "wire"), "tension"),
        (lambda: statics.required_moment_arms((0.0, -6.0), THETA, PARAMS.lengths, 1e-12, "paper"), "too large for the tension"),
        (lambda: statics.required_moment_arms((0.0, -6.0), THETA, PARAMS.lengths, 5e-324, "paper"), r"\[1e-12, 50\] N"),
        (lambda: statics.toe_wrench((1.0, 2.0), THETA, PARAMS.lengths), "torques"),
        (lambda: tables.routing_points(PARAMS, (-10.0, 90.0), (-0.03, 0.23)), "knee pulley"),
        (lambda: tables.circle_radii([1.0, 2.0], PARAMS), "fy"),
        (lambda: design.construct(PARAMS, (0.0, -6.8), p1_along_t1=5.0), "at most 1 m"),
        (lambda: design.construct(PARAMS, (0.0, -6.8), margin=-1.0), "margin"),
        (lambda: mechanism.rank(float("nan")), "matrix"),
        (lambda: mechanism.null_vector([[float("nan"), 1.0]]), "finite"),
        (lambda: mechanism.equilibrium_shift(MECH, [0.1, 0.2], float("nan"), 1.0), "k_active"),
        (lambda: mechanism.equilibrium_shift(MECH, [0.1, 0.2], 1.0, [1.0, 2.0, 3.0]), "k_passive"),
        (lambda: mechanism.controllable_subspace(MECH, -1.0, 1.0), "k_active"),
        (lambda: dataclasses.replace(GRIPPER, passive_stiffness=np.full(4, np.nan)), "passive_stiffness"),
        (lambda: fingers.eq49_tensions(0.5, 0.02, 5e-324, 1.0), "radius"),
        (lambda: fingers.fingertip_torques(float("nan"), 1.0), "q"),
        (lambda: fingers.contact_posture(INDEX, INDEX.command_for([0, 0.5, 0.5, 0.5]), 0.5, 0.2), "q0"),
        (lambda: pins.pin_tendons(GRIPPER.active, float("nan"), 0.005), "q"),
        (lambda: pins.pin_spreads(GRIPPER.active, [0.1, 0.1, 0.1], float("nan")), "pin distance"),
        (lambda: ozawa_design.canonical_w(float("nan"), 3), "dof"),
        (lambda: ozawa_design.canonical_w(1, 10**30), "tendons"),
        (lambda: ozawa_design.series_property([]), "matrix"),
        (lambda: ozawa_atlas.atlas(4), "max_joints"),
        (lambda: ozawa_atlas.count(4, 8), "joints"),
        (lambda: ozawa_atlas.brute_force(3, 3), "N·L"),
        (lambda: ozawa_atlas.surjections(10**29, 3), "n"),
        (lambda: ozawa_atlas.has_positive_bias([[0.5, 1.0]]), "integer"),
        (lambda: ozawa_atlas.has_positive_bias([[float("nan"), 1.0]]), "vectors"),
        (lambda: chain.toe_wrench(CHAIN, [float("nan"), 0.0, 1.0]), "torques must be finite"),
        (lambda: chain.toe_wrench("leg", [0.0, 0.0, 1.0]), "chain must be a Chain"),
        (lambda: chain.torques("wire", CHAIN_POINTS, CHAIN_JOINTS, float("inf")), "tension must be finite"),
        (lambda: chain.torques("paper", CHAIN_POINTS, CHAIN_JOINTS[:2], 10.0), r"joints must have shape \(3, 2\)"),
        (lambda: CHAIN.carry((0.0, 0.1), "2"), "link must be an integer"),
        (lambda: CHAIN.to_k_reference((0.0, 0.1), 4), "link must be an integer from 0 to 3"),
        (lambda: CHAIN.k_to_sigma0(0.1), r"points_k must be \[x, y\] pairs"),
        (lambda: plotting.save(Figure(), ""), "path must name a path"),
        (lambda: plotting.save_gif([Image.new("P", (2, 2))], "a\0b.gif", 80), "path must name a path"),
        (lambda: validate.as_bounded(10**400, "tension", 0.0, 50.0), r"tension must be numbers, got 1000.*\(too large for a f"),
        (lambda: validate.as_bounded([-(10**400)], "tension", 0.0, 50.0), r"tension .* \(too large for a float\)"),
    ],
)
def test_the_reported_library_failures_raise_invalid_input_naming_the_argument(call, message):
    with pytest.raises(InvalidInputError, match=message):
        call()


class _Unprintable:
    """An argument whose repr raises ``error``, as a user's class may."""

    def __init__(self, error):
        self.error = error

    def __repr__(self):
        raise self.error


def _nested(depth: int):
    value = []
    for _ in range(depth):
        value = [value]
    return value


@pytest.mark.parametrize(
    "value, shown",
    [
        (_Unprintable(RuntimeError("no repr")), "<_Unprintable>"),
        (_Unprintable(KeyError("field")), "<_Unprintable>"),
        (_Unprintable(ArithmeticError()), "<_Unprintable>"),
        (_Unprintable(AttributeError("x")), "<_Unprintable>"),
        (10**5000, "<int>"),
        (_nested(100_000), "<list>"),
        ("x" * 200, "'" + "x" * 78 + "…"),
    ],
    ids=["RuntimeError", "KeyError", "ArithmeticError", "AttributeError", "5001 digits", "nested", "long text"],
)
def test_describe_is_safe_whatever_the_repr_raises(value, shown):
    ROBUSTNESS_COUNTS["validate.describe"] += 1
    assert validate.describe(value) == shown
    with pytest.raises(InvalidInputError, match="tension must be"):
        validate.as_bounded(value, "tension", 0.0, 50.0)
    with pytest.raises(InvalidInputError, match="tension must be"):
        validate.as_finite(value, "tension")


def test_the_mechanism_size_limits_are_enforced():
    with pytest.raises(InvalidInputError, match="at most 100 joints"):
        mechanism.Mechanism.from_lists([[1.0] * 101, [-1.0] * 101])
    with pytest.raises(InvalidInputError, match="at most 10 tendons"):
        mechanism.extreme_rays(np.ones((11, 2)))
    with pytest.raises(InvalidInputError, match="at most 10 tendons"):
        mechanism.subtdm_partitions(np.ones((11, 2)), rays=[])
