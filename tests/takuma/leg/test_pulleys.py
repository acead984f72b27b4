import math

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from repro.common.errors import InvalidInputError
from repro.takuma.leg.model import joint_positions
from repro.takuma.leg.pulleys import (
    MAX_FRICTION,
    MAX_RADIUS,
    WirePath,
    capstan_tensions,
    check_friction,
    check_sliding,
    default_sides,
    path_moment_arms,
    pulley_force,
    pulley_torques,
    wire_path,
)
from repro.takuma.leg.statics import Routing, forward_force, paper_torques, wire_torques
from repro.takuma.paper.tables import printed_routings, routing_points
from tests.takuma.leg.test_statics import LENGTHS, _segments_ok, posture, routing_locals

# ---------------------------------------------------------------- r = 0, μ = 0 is the existing statics


@given(routing_locals, posture, st.floats(0.5, 50.0))
def test_pins_without_friction_are_the_existing_statics(local, theta, tension):
    points = Routing(local, LENGTHS).points(theta)
    assume(_segments_ok(points))
    joints = joint_positions(theta, LENGTHS)[:3]
    wire = pulley_torques("wire", points, joints, tension)
    paper = pulley_torques("paper", points, joints, tension)
    assert np.abs(wire - wire_torques(points, joints, tension)).max() <= 1e-12
    assert np.abs(paper - paper_torques(points, joints, tension)).max() <= 1e-12


@pytest.mark.parametrize("statics", ["paper", "wire"])
def test_the_printed_routings_keep_their_forces_on_pins_without_friction(params, statics):
    for _, row in printed_routings().iterrows():
        points = routing_points(params, row.knee, row.hip)
        old = forward_force(points, params.jump_posture, params.lengths, params.tension, statics)
        new = pulley_force(points, params.jump_posture, params.lengths, params.tension, 0.0, 0.0, statics)
        assert abs(new.fx - old.fx) <= 1e-12 and abs(new.fy - old.fy) <= 1e-12 and abs(new.moment - old.moment) <= 1e-12


# ---------------------------------------------------------------- the radius: a single pulley, a quarter turn


def test_a_quarter_turn_round_one_pulley_by_hand():
    r = 0.01
    # Down the line x = -r, round the pulley at the origin counter-clockwise, out along y = -r.
    path = wire_path([(-r, 1.0), (0.0, 0.0), (1.0, -r)], r)
    assert path.sides.tolist() == [1.0]
    assert np.allclose(path.starts, [(-r, 1.0), (0.0, -r)], atol=1e-15)
    assert np.allclose(path.ends, [(-r, 0.0), (1.0, -r)], atol=1e-15)
    assert np.allclose(path.directions, [(0.0, -1.0), (1.0, 0.0)], atol=1e-15)
    assert path.wraps[0] == pytest.approx(math.pi / 2, abs=1e-14)
    assert path.length == pytest.approx(2.0 + r * math.pi / 2, abs=1e-14)
    # The first segment pulls up along x = -r: about (0, 2) its arm is -r.  The second pulls
    # along -x (towards the actuator) r below (2, 0): (t - j) ⊗ e = (-1, -r) ⊗ (-1, 0) = -r.
    arms = path_moment_arms(path, [(0.0, 2.0), (2.0, 0.0)])
    assert arms == pytest.approx([-r, -r], abs=1e-15)


def test_the_other_side_of_the_pulley_mirrors_the_tangent():
    r = 0.01
    path = wire_path([(r, 1.0), (0.0, 0.0), (-1.0, -r)], r, sides=[-1.0])
    assert np.allclose(path.ends[0], (r, 0.0), atol=1e-15)
    assert np.allclose(path.starts[1], (0.0, -r), atol=1e-15)
    assert path.wraps[0] == pytest.approx(math.pi / 2, abs=1e-14)


def test_a_crossed_tangent_between_two_pulleys_by_hand():
    # Pulleys of radius r at (0, 0) counter-clockwise and (d, 0) clockwise: the wire
    # between them crosses the axis at d/2 at the angle asin(2r/d).
    r, d = 0.01, 0.1
    path = wire_path([(0.0, 1.0), (0.0, 0.0), (d, 0.0), (d, 1.0)], r, sides=[1.0, -1.0])
    sine = 2 * r / d
    assert path.directions[1] == pytest.approx([math.sqrt(1 - sine**2), sine], abs=1e-15)
    middle = (path.starts[1] + path.ends[1]) / 2
    assert middle == pytest.approx([d / 2, 0.0], abs=1e-15)


@given(routing_locals, posture, st.floats(0.5, 50.0), st.floats(0.0, 0.01))
def test_without_friction_the_torques_are_minus_t_times_the_length_gradient(local, theta, tension, radius):
    routing = Routing(local, LENGTHS)
    points = routing.points(theta)
    assume(_segments_ok(points, 0.03))
    sides = default_sides(points)
    path = wire_path(points, radius, sides)
    assume(np.all(path.wraps < 0.9 * math.pi) and np.all(path.wraps > 0.05))
    joints = joint_positions(theta, LENGTHS)[:3]
    step = 1e-7
    gradient = []
    for i in range(3):
        delta = np.zeros(3)
        delta[i] = step
        gradient.append((wire_path(routing.points(theta + delta), radius, sides).length
                         - wire_path(routing.points(theta - delta), radius, sides).length) / (2 * step))  # fmt: skip
    torques = pulley_torques("wire", points, joints, tension, radius, 0.0, sides)
    assert np.abs(torques + tension * np.array(gradient)).max() <= 1e-6 * tension


def test_a_radius_moves_the_moment_arm_by_the_radius_when_the_wire_is_parallel():
    # Two pulleys on the same side carry a segment parallel to their centres' line,
    # offset by r: its arm about a joint on that line is ±r.
    r = 0.005
    path = wire_path([(0.0, 1.0), (0.0, 0.0), (1.0, 0.0), (1.0, 1.0)], r, sides=[1.0, 1.0])
    arms = path_moment_arms(path, [(0.0, 2.0), (0.5, 0.0), (1.0, 2.0)])
    assert arms[1] == pytest.approx(-r, abs=1e-15)


# ---------------------------------------------------------------- capstan friction


def test_the_capstan_equation_over_a_quarter_turn_by_hand():
    tension, mu = 10.0, 0.3
    pull = capstan_tensions([math.pi / 2], tension, mu, "pull")
    release = capstan_tensions([math.pi / 2], tension, mu, "release")
    assert pull == pytest.approx([10.0, 10.0 * math.exp(-0.3 * math.pi / 2)], abs=1e-14)
    assert release == pytest.approx([10.0, 10.0 * math.exp(0.3 * math.pi / 2)], abs=1e-14)
    assert capstan_tensions([1.0, 2.0], tension, mu)[-1] == pytest.approx(10.0 * math.exp(-0.9), abs=1e-14)


def test_friction_on_pins_scales_each_segment_by_the_wrap_before_it(params):
    row = printed_routings().iloc[1]
    points = routing_points(params, row.knee, row.hip)
    joints = joint_positions(params.jump_posture, params.lengths)[:3]
    segments = np.diff(points, axis=0)
    turns = [math.acos(np.dot(a, b) / np.hypot(*a) / np.hypot(*b)) for a, b in zip(segments[:-1], segments[1:])]
    mu = 0.25
    factors = np.exp(-mu * np.r_[0.0, np.cumsum(turns)])
    frictionless = wire_torques(points, joints, params.tension)
    assert pulley_torques("wire", points, joints, params.tension, 0.0, mu) == pytest.approx(factors * frictionless, abs=1e-14)
    # Pulling loses tension towards the foot, so the toe pushes less hard.
    weak = pulley_force(points, params.jump_posture, params.lengths, params.tension, 0.0, mu)
    full = pulley_force(points, params.jump_posture, params.lengths, params.tension)
    assert abs(weak.fy) < abs(full.fy)


# ---------------------------------------------------------------- the boundary


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: wire_path([(0, 1), (0, 0), (1, 0)], -0.001), "radius"),
        (lambda: wire_path([(0, 1), (0, 0), (1, 0)], MAX_RADIUS * 2), "radius"),
        (lambda: wire_path([(0, 1), (0, 0), (1, 0)], [0.01, 0.01]), "radius"),
        (lambda: wire_path([(0, 1), (0, 0), (1, 0)], float("nan")), "radius"),
        (lambda: wire_path([(0, 1), (0, 0), (1, 0)], 0.01, sides=[0.5]), "sides"),
        (lambda: wire_path([(0, 1), (0, 0), (1, 0)], 0.01, sides=[1, 1]), "sides"),
        (lambda: wire_path([(0, 1), (1, 0)], 0.0), "wire points"),
        (lambda: wire_path("P0 P1 P2", 0.0), "wire points"),
        (lambda: wire_path([(0, 0.01), (0, 0), (0.015, 0)], 0.01, sides=[1]), "no wire tangent"),
        (lambda: default_sides([(0, 1), (0, 1), (1, 0)]), "wire points"),
        (lambda: capstan_tensions([1.0], 10.0, -0.1), "friction"),
        (lambda: capstan_tensions([1.0], 10.0, MAX_FRICTION + 1), "friction"),
        (lambda: capstan_tensions([1.0], 10.0, 0.1, "slide"), "sliding"),
        (lambda: capstan_tensions([-1.0], 10.0, 0.1), "wraps"),
        (lambda: capstan_tensions([1.0], 0.0, 0.1), "tension"),
        (lambda: check_friction("0.1"), "friction"),
        (lambda: check_sliding(None), "sliding"),
        (lambda: path_moment_arms("path", [(0, 0)]), "path"),
        (lambda: path_moment_arms(wire_path([(0, 1), (0, 0), (1, 0)]), [(0, 0)]), "joints"),
        (lambda: pulley_torques("pins", np.zeros((4, 2)), np.zeros((3, 2)), 10.0), "statics"),
        (lambda: pulley_torques("wire", np.zeros((3, 2)), np.zeros((3, 2)), 10.0), "wire points"),
        (lambda: pulley_torques("wire", [(0, 0), (0, -.1), (.1, -.2), (0, -.3)], np.zeros((3, 2)), 10.0, sides=[1]),
         "sides"),
        (lambda: pulley_force([(0, 0), (0, -.1), (.1, -.2), (0, -.3)], (0, 0, 9), LENGTHS, 10.0), "theta"),
    ],
)
def test_bad_input_is_refused_naming_it(call, name):
    with pytest.raises(InvalidInputError, match=name):
        call()


def test_a_path_is_a_record_of_its_segments():
    path = wire_path([(0, 1), (0, 0), (1, 0)])
    assert isinstance(path, WirePath) and path.length == pytest.approx(2.0)
