import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from repro.common.errors import InvalidInputError
from repro.common.geometry import cross
from repro.takuma.leg.model import absolute_angles, joint_positions
from repro.takuma.leg.statics import (
    Routing,
    difference_matrix,
    eq2_torques_as_printed,
    eq4_rhs,
    eq5_rhs,
    forward_force,
    moment_arms,
    paper_torques,
    required_moment_arms,
    toe_wrench,
    wire_torques,
    wire_torques_finite_difference,
)

LENGTHS = (0.135, 0.11, 0.1, 0.03)
angle = st.floats(-2.5, 2.5, allow_nan=False)
posture = st.tuples(angle, angle, angle).map(np.array)
offset = st.floats(-0.08, 0.08, allow_nan=False)
local_point = st.tuples(offset, offset).map(np.array)
routing_locals = st.tuples(local_point, local_point, local_point, local_point).map(np.array)


def _segments_ok(points, minimum=1e-3):
    return np.all(np.hypot(*np.diff(points, axis=0).T) > minimum)


@given(routing_locals, posture, st.floats(0.5, 50.0))
def test_wire_torques_are_minus_t_times_the_length_gradient(local, theta, tension):
    routing = Routing(local, LENGTHS)
    points = routing.points(theta)
    assume(_segments_ok(points))
    joints = joint_positions(theta, LENGTHS)[:3]
    analytic = wire_torques(points, joints, tension)
    numeric = wire_torques_finite_difference(routing, theta, tension)
    assert np.allclose(analytic, numeric, atol=1e-6 * tension)


@given(routing_locals, posture, st.floats(0.5, 50.0))
def test_eq2_structure_is_the_gradient_in_absolute_link_angles(local, theta, tension):
    """Why Takuma Eq. (2) differs from the wire: its rows are −T ∂L/∂φ for the absolute angles φ."""
    routing = Routing(local, LENGTHS)
    points = routing.points(theta)
    assume(_segments_ok(points))
    joints = joint_positions(theta, LENGTHS)[:3]
    phi = absolute_angles(theta)[1:]
    h = 1e-6

    def length_at(phi_value):
        return routing.length(np.diff(np.concatenate(([0.0], phi_value))))

    gradient = np.array([(length_at(phi + h * e) - length_at(phi - h * e)) / (2 * h) for e in np.eye(3)])
    assert np.allclose(paper_torques(points, joints, tension), -tension * gradient, atol=1e-6 * tension)


def test_eq2_as_printed():
    points = np.array([[0.0, 0.0], [0.02, -0.1], [-0.01, -0.2], [-0.03, -0.3]])
    joints = np.array([[0.0, -0.12], [0.0, -0.22], [0.0, -0.3]])
    t = 10.0
    e = [(points[i - 1] - points[i]) / np.linalg.norm(points[i - 1] - points[i]) for i in (1, 2, 3)]
    term = [cross(points[i] - joints[i - 1], e[i - 1]) for i in (1, 2, 3)]
    printed = -t * np.array([term[0] - term[1], term[1] - term[2], term[2]])
    assert np.allclose(eq2_torques_as_printed(points, joints, t), printed)
    assert np.allclose(moment_arms(points, joints), term)
    assert np.allclose(paper_torques(points, joints, t), -printed)


def test_eq5_is_eq4_at_vertical(params, jump):
    k = -6.8 / params.tension
    assert np.allclose(eq4_rhs(jump, params.lengths, 6.8, np.pi / 2, params.tension), eq5_rhs(jump, params.lengths, k))


@given(posture, st.floats(-20, 20), st.floats(-20, 20), st.floats(-1, 1))
def test_toe_wrench_inverts_the_statics(theta, fx, fy, moment):
    from repro.takuma.leg.model import foot_rotation, toe_jacobian

    system = np.column_stack((toe_jacobian(theta, LENGTHS).T @ foot_rotation(theta), np.ones(3)))
    assume(abs(np.linalg.det(system)) > 1e-6)
    wrench = toe_wrench(system @ np.array([fx, fy, moment]), theta, LENGTHS)
    assert np.allclose([wrench.fx, wrench.fy, wrench.moment], [fx, fy, moment], atol=1e-6)


@pytest.mark.parametrize("statics", ["paper", "wire"])
def test_required_arms_give_zero_contact_moment(statics, params, jump):
    arms = required_moment_arms((0.3, -6.0), jump, params.lengths, params.tension, statics)
    tau = params.tension * (arms if statics == "wire" else difference_matrix() @ arms)
    wrench = toe_wrench(tau, jump, params.lengths)
    assert np.allclose([wrench.fx, wrench.fy, wrench.moment], [0.3, -6.0, 0.0], atol=1e-12)


@pytest.mark.parametrize("tension", [0.0, -1.0, np.nan, np.inf])
def test_bad_tension(tension):
    points = np.array([[0.0, 0.0], [0.02, -0.1], [-0.01, -0.2], [-0.03, -0.3]])
    joints = np.array([[0.0, -0.12], [0.0, -0.22], [0.0, -0.3]])
    with pytest.raises(InvalidInputError, match="tension"):
        wire_torques(points, joints, tension)


def test_coincident_pulleys_are_named(params, jump):
    points = np.array([[0.0, 0.0], [0.0, 0.0], [-0.01, -0.2], [-0.03, -0.3]])
    with pytest.raises(InvalidInputError, match="P1 and P0"):
        forward_force(points, jump, params.lengths, 10.0, "wire")


def test_unknown_statics(params, jump):
    points = np.array([[0.0, 0.0], [0.02, -0.1], [-0.01, -0.2], [-0.03, -0.3]])
    with pytest.raises(InvalidInputError, match="statics"):
        forward_force(points, jump, params.lengths, 10.0, "magic")
