import mujoco
import numpy as np
import pytest

from repro.common.errors import InvalidInputError
from repro.ozawa.fingers.model import Finger, gripper_designs, index_finger
from repro.ozawa.fingers.mujoco import WRAP_RANGE_DEG, MujocoFinger, bend, grasp_frictions, mjcf
from repro.ozawa.fingers.scene import GRASP_CYLINDER, Body, first_touch

DESIGNS = gripper_designs()


@pytest.mark.parametrize("name", list(DESIGNS))
def test_wrapped_tendons_have_the_constant_jacobian_at_random_postures(name):
    finger = DESIGNS[name]
    world = MujocoFinger(finger)
    jacobian = np.vstack((finger.active, finger.passive))
    rng = np.random.default_rng(7)
    for _ in range(300):
        q = np.radians(rng.uniform(*WRAP_RANGE_DEG, 3))
        world.data.qpos[:] = q
        mujoco.mj_forward(world.model, world.data)
        # Wrapped over pulleys the moment arms are the radii at every posture, and the
        # lengths change linearly: L(q) = L(0) + J q.
        assert np.abs(world.tendon_jacobian() - jacobian).max() < 1e-15
        assert np.abs(world.data.ten_length - world.straight - jacobian @ q).max() < 1e-15


def test_outside_the_wrap_range_a_tendon_leaves_its_pulley():
    # The range is a property of MuJoCo's wrapping, not a formality: beyond it the arm changes.
    finger = DESIGNS["a"]
    world = MujocoFinger(finger)
    world.data.qpos[:] = np.radians([WRAP_RANGE_DEG[1] + 10.0, 0.0, 0.0])
    mujoco.mj_forward(world.model, world.data)
    assert np.abs(world.tendon_jacobian() - finger.active).max() > 1e-4


def test_servo_and_springs_give_the_tensions_of_the_finger_model():
    finger = DESIGNS["b"]
    world = MujocoFinger(finger)
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = np.radians(rng.uniform(0.0, 90.0, 3))
        u = finger.command_for(np.full(3, q.mean())) + rng.uniform(-1e-3, 1e-3, 2)
        world.data.qpos[:] = q
        world.data.ctrl[:2] = world.straight[:2] - u
        mujoco.mj_forward(world.model, world.data)
        active, passive = world.tensions()
        assert active == pytest.approx(np.maximum(0.0, finger.active_tensions(q, u)), abs=1e-9)
        assert passive == pytest.approx(np.maximum(0.0, finger.passive_tensions(q)), abs=1e-9)
        # MuJoCo's own generalised forces of the tendons: −Jᵀ f (and the torsion springs, none here).
        expected = -finger.active.T @ active - finger.passive.T @ passive
        assert world.data.qfrc_actuator + world.data.qfrc_spring == pytest.approx(expected, abs=1e-9)


@pytest.mark.parametrize("name", list(DESIGNS))
def test_free_bends_reach_the_target_with_the_quasi_static_tensions(name):
    finger = DESIGNS[name]
    run = bend(finger, 60.0).arrays()
    assert np.degrees(run["q"][-1]) == pytest.approx([60.0] * 3, abs=0.05)
    assert run["active"][-1] == pytest.approx(finger.hold(np.full(3, np.radians(60.0))), abs=1e-3)


def test_the_grasp_closes_on_the_cylinder():
    run = bend(DESIGNS["a"], 90.0, cylinder=GRASP_CYLINDER)
    q = np.degrees(run.q[-1])
    # The cylinder stops the finger short of the free bend, the proximal phalanx first.
    assert np.all(q < 89.0)
    assert 0 in run.contacts[-1]
    first = next(i for i, touching in enumerate(run.contacts) if touching)
    assert run.contacts[first] == [0]


@pytest.mark.parametrize("friction", [0.3, 0.5])
def test_the_phalanges_touch_the_cylinder_with_the_stated_friction(friction):
    assert grasp_frictions(DESIGNS["a"], GRASP_CYLINDER, body=Body(friction=friction)) == {friction}
    # Without enough steps to reach the cylinder, no contact: no coefficient.
    assert grasp_frictions(DESIGNS["a"], GRASP_CYLINDER, body=Body(friction=friction), steps=1) == set()


def test_a_posture_set_is_the_one_the_tendons_see():
    world = MujocoFinger(DESIGNS["a"])
    q = np.radians([20.0, 30.0, 40.0])
    world.set_posture(q)
    assert world.data.qpos == pytest.approx(q, abs=0)
    straight = MujocoFinger(DESIGNS["a"]).data.ten_length
    assert not np.allclose(world.data.ten_length, straight)  # mj_forward ran: the lengths follow the posture
    assert world.contact_frictions() == []  # no cylinder, no contact


def test_the_touching_first_phalanx_is_read_from_either_engines_record():
    assert first_touch([[], [], [0, 2], [0]]) == 1
    assert first_touch([[], [2]]) == 3
    with pytest.raises(InvalidInputError, match="no phalanx"):
        first_touch([[], []])
    with pytest.raises(InvalidInputError, match="contacts"):
        first_touch("0")
    with pytest.raises(InvalidInputError, match="phalanx"):
        first_touch([[5]])


def test_bad_input_is_refused():
    with pytest.raises(InvalidInputError, match="3 flexion joints"):
        MujocoFinger(index_finger())
    with pytest.raises(InvalidInputError, match="body"):
        mjcf(DESIGNS["a"], body="soft")
    active = np.array([[0.005, 0.0, 0.0], [0.0, 0.0, 0.0]])
    zero_row = Finger("z", active, np.zeros((0, 3)), np.full(3, 0.02), np.zeros(0), np.zeros(0))
    with pytest.raises(InvalidInputError, match="at least one joint"):
        MujocoFinger(zero_row)
    with pytest.raises(InvalidInputError, match="duration"):
        MujocoFinger(DESIGNS["a"], body=Body()).run(lambda t: np.zeros(2), 0.0)
    with pytest.raises(InvalidInputError, match="q"):
        MujocoFinger(DESIGNS["a"]).set_posture([0.0, 0.1])
    with pytest.raises(InvalidInputError, match="cylinder"):
        grasp_frictions(DESIGNS["a"], None)
    with pytest.raises(InvalidInputError, match="bend_deg"):
        grasp_frictions(DESIGNS["a"], GRASP_CYLINDER, bend_deg=float("nan"))
    with pytest.raises(InvalidInputError, match="steps"):
        grasp_frictions(DESIGNS["a"], GRASP_CYLINDER, steps=0)
