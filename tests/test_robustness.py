"""Bad and extreme inputs: every public entry point gives a valid answer or the
project's own error (a ReproError), never another exception, a NaN or a hang.

The number of generated inputs per function is printed at the end of the run
(see ``pytest_terminal_summary`` in conftest.py).
"""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from matplotlib.figure import Figure
from PIL import Image

from repro import cli
from repro.common import geometry, plotting, validate
from repro.common.datafiles import REPOSITORY
from repro.common.errors import InvalidInputError, ReproError
from repro.ozawa import atlas as ozawa_atlas
from repro.ozawa import design as ozawa_design
from repro.ozawa import fingers, mechanism, pins
from repro.takuma import chain, design, model, robot, statics, tables
from repro.takuma import data as takuma_data
from repro.takuma.data import takuma_parameters
from repro.takuma.robotfile import load_robot
from repro.takuma.scene import Actuator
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
    "simulation.Actuator": (lambda t: Actuator(tension=t).tension, [st.one_of(st.floats(-10, 1e7), bad_scalar)]),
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
    "ozawa.design.series_property": (ozawa_design.series_property, [near([[1.0, 1.0, 0.0]], 2)]),
    "ozawa.design.canonical_w": (lambda dof, tendons, a: ozawa_design.canonical_w(dof, tendons, a=a),
                                 [integer(-1, 12), integer(-1, 12),
                                  near([1.0, 1.0], 2)]),
    "ozawa.design.design_product": (ozawa_design.design_product, [near(np.eye(2), 1), near([[1.0], [-1.0]]), near([[0.5, 0.5]])]),
    "ozawa.design.design_subtdm": (lambda t, tendons, seed: ozawa_design.design_subtdm(t, tendons, seed=seed),
                                   [near([[1.0, 1.0]], 1), integer(-1, 12),
                                    integer(-1, 10)]),
    "ozawa.design.design_tdm": (lambda t: ozawa_design.design_tdm([{"T": t, "tendons": 2}]), [near([[1.0]], 1)]),
    "atlas.surjections": (ozawa_atlas.surjections, [integer(-2, 70), integer(-2, 70)]),
    "atlas.pair_weight": (ozawa_atlas.pair_weight, [integer(-2, 70), st.integers(-1, 8), st.integers(-1, 8)]),
    "atlas.row_vectors": (ozawa_atlas.row_vectors, [integer(-1, 6)]),
    "atlas.has_positive_bias": (ozawa_atlas.has_positive_bias, [near([[1.0, 1.0], [-1.0, -1.0]], 1)]),
    "atlas.count": (ozawa_atlas.count, [integer(-1, 5), integer(-1, 12)]),
    "atlas.atlas": (ozawa_atlas.atlas, [integer(-1, 6)]),
    "atlas.brute_force": (ozawa_atlas.brute_force, [integer(-1, 5), integer(-1, 12)]),
}  # fmt: skip

#: Functions whose valid inputs are expensive: only sizes this small are let through here.
CHEAP = {
    "atlas.count": lambda joints, tendons: not (isinstance(joints, int) and isinstance(tendons, int) and joints * tendons > 4
                                                 and 1 <= joints <= 3 and 1 <= tendons <= 2 * joints),
    "atlas.atlas": lambda n: not (isinstance(n, int) and 2 <= n <= 3),
    "atlas.brute_force": lambda joints, tendons: not (isinstance(joints, int) and isinstance(tendons, int)
                                                       and 3 < joints * tendons <= 8),
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_every_public_function_checks_its_inputs(name):
    function, strategies = PUBLIC[name]

    @LIBRARY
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


def test_the_mechanism_size_limits_are_enforced():
    with pytest.raises(InvalidInputError, match="at most 100 joints"):
        mechanism.Mechanism.from_lists([[1.0] * 101, [-1.0] * 101])
    with pytest.raises(InvalidInputError, match="at most 10 tendons"):
        mechanism.extreme_rays(np.ones((11, 2)))
    with pytest.raises(InvalidInputError, match="at most 10 tendons"):
        mechanism.subtdm_partitions(np.ones((11, 2)), rays=[])
