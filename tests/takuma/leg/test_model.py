import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from repro.common.errors import InvalidInputError
from repro.common.validate import as_posture
from repro.takuma.leg.model import (
    FOOT,
    SHANK,
    THIGH,
    TRUNK,
    carry_k,
    foot_rotation,
    from_link,
    joint_positions,
    sigma0_to_sigma_k,
    sigma_k_to_sigma0,
    to_link,
    toe_jacobian,
    toe_position,
)

angle = st.floats(-np.pi, np.pi, allow_nan=False)
posture = st.tuples(angle, angle, angle).map(np.array)


def test_straight_posture_puts_the_foot_forward(params):
    joints = joint_positions((0.0, 0.0, np.pi / 2), params.lengths)
    l1, l2, l3, l4 = params.lengths
    assert np.allclose(joints, [[0, -l1], [0, -l1 - l2], [0, -l1 - l2 - l3], [l4, -l1 - l2 - l3]])


@given(posture)
def test_toe_matches_the_papers_expression(theta):
    l1, l2, l3, l4 = 0.135, 0.11, 0.1, 0.03
    t1, t12, t123 = np.cumsum(theta)
    expected = (
        l2 * np.sin(t1) + l3 * np.sin(t12) + l4 * np.sin(t123),
        -l1 - l2 * np.cos(t1) - l3 * np.cos(t12) - l4 * np.cos(t123),
    )
    assert np.allclose(toe_position(theta, (l1, l2, l3, l4)), expected)


@given(posture)
def test_jacobian_is_the_derivative_of_the_toe(theta):
    lengths = (0.135, 0.11, 0.1, 0.03)
    h = 1e-6
    numeric = np.column_stack(
        [(toe_position(theta + h * e, lengths) - toe_position(theta - h * e, lengths)) / (2 * h) for e in np.eye(3)]
    )
    assert np.allclose(toe_jacobian(theta, lengths), numeric, atol=1e-8)


@given(posture)
def test_foot_rotation_is_a_rotation_with_xk_along_the_foot(theta):
    lengths = (0.135, 0.11, 0.1, 0.03)
    r = foot_rotation(theta)
    assert np.allclose(r.T @ r, np.eye(2)) and np.isclose(np.linalg.det(r), 1.0)
    ankle, toe = joint_positions(theta, lengths)[2:]
    assert np.allclose(r[:, 0], (toe - ankle) / lengths[3])


@given(posture, st.tuples(st.floats(-1, 1), st.floats(-1, 1)).map(np.array))
def test_frames_round_trip(theta, point):
    lengths = (0.135, 0.11, 0.1, 0.03)
    assert np.allclose(sigma0_to_sigma_k(sigma_k_to_sigma0(point, theta, lengths), theta, lengths), point)
    for link in (TRUNK, THIGH, SHANK, FOOT):
        assert np.allclose(from_link(to_link(point, link, theta, lengths), link, theta, lengths), point)


@given(posture, posture)
def test_points_on_the_foot_keep_their_sigma_k_coordinates(theta_a, theta_b):
    lengths = (0.135, 0.11, 0.1, 0.03)
    point = np.array([-0.06, 0.0])
    assert np.allclose(carry_k(point, FOOT, theta_a, theta_b, lengths), point)


def test_carrying_the_trunk_point_keeps_its_distance_to_the_hip(params, jump):
    p0 = carry_k(params.p0_k, TRUNK, params.reference_posture, jump, params.lengths)
    hip_ref = sigma0_to_sigma_k(
        joint_positions(params.reference_posture, params.lengths)[0], params.reference_posture, params.lengths
    )
    hip_jump = sigma0_to_sigma_k(joint_positions(jump, params.lengths)[0], jump, params.lengths)
    assert np.isclose(np.hypot(*(p0 - hip_jump)), np.hypot(*(np.asarray(params.p0_k) - hip_ref)))


@pytest.mark.parametrize("bad", [(1.0, 2.0), (np.nan, 0, 0), "abc"])
def test_bad_posture(bad):
    with pytest.raises(InvalidInputError, match="theta"):
        as_posture(bad)
