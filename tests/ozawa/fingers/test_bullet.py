import numpy as np
import pytest

from repro.common.bullet import pybullet
from repro.common.errors import InvalidInputError
from repro.ozawa.fingers import bullet as finger_simulation
from repro.ozawa.fingers import experiments as finger_experiments
from repro.ozawa.fingers import model as fingers
from repro.ozawa.fingers import pins
from repro.ozawa.fingers import scene as finger_scene


def one_step_acceleration(finger, q, tensions):
    """q̈ after one step from rest at q under the tendon forces alone, and the mass matrix."""
    with finger_simulation.FingerWorld(finger) as world:
        world.reset(q)
        world.apply_tendons(world.frames(), tensions)
        pybullet.setJointMotorControlArray(world.robot, world.joints, pybullet.TORQUE_CONTROL, forces=[0.0] * len(q),
                                           physicsClientId=world.client)  # fmt: skip
        mass = np.array(pybullet.calculateMassMatrix(world.robot, list(map(float, q)), physicsClientId=world.client))
        pybullet.stepSimulation(physicsClientId=world.client)
        _, qdot = world.joint_state()
    return qdot / world.settings.timestep, mass


@pytest.mark.parametrize("name", ["a", "b", "c", "index"])
def test_tendon_forces_give_the_generalised_forces_of_the_jacobian(name):
    finger = fingers.index_finger() if name == "index" else fingers.gripper_designs()[name]
    rng = np.random.default_rng(7)
    q = rng.uniform(-0.8, 1.2, finger.joints)
    tensions = rng.uniform(0.5, 5.0, len(finger.active) + len(finger.passive))
    acceleration, mass = one_step_acceleration(finger, q, tensions)
    expected = -np.vstack((finger.active, finger.passive)).T @ tensions
    # The step integrates velocity first, so q̇/dt after one step from rest is q̈.  The same
    # check with the torques given as joint torques agrees to 1e-15; PyBullet's
    # external-force path agrees to 2.5e-6 relative (about 1 nm of lever arm).
    assert mass @ acceleration == pytest.approx(expected, rel=1e-5, abs=1e-9)


def test_each_tendon_acts_only_on_the_joints_it_passes():
    finger = fingers.gripper_designs()["b"]
    q = np.radians([20.0, 35.0, 50.0])
    for tendon in range(len(finger.active) + len(finger.passive)):
        tensions = np.zeros(len(finger.active) + len(finger.passive))
        tensions[tendon] = 3.0
        acceleration, mass = one_step_acceleration(finger, q, tensions)
        row = np.vstack((finger.active, finger.passive))[tendon]
        assert mass @ acceleration == pytest.approx(-3.0 * row, rel=1e-5, abs=1e-9)


def test_free_bend_rests_where_the_quasi_static_model_says():
    finger = fingers.gripper_designs()["a"]
    data = finger_simulation.bend(finger, 60.0).arrays()
    assert np.degrees(np.abs(data["q"][-1] - np.radians(60.0))).max() < 0.02
    assert data["active"][-1] == pytest.approx(finger.hold(np.full(3, np.radians(60.0))), abs=1e-3)


def test_unequal_torsion_springs_break_the_constraint_in_simulation_as_computed():
    rows = {(r["design"], r["case"].split(" ")[0]): r for r in finger_experiments.robustness_table()}
    torsion = rows[("a", "torsion")]
    assert torsion["constraint_error_sim_deg"] > 15.0
    assert all(r["difference_deg"] < 0.05 for r in rows.values())
    assert rows[("b", "passive")]["constraint_error_sim_deg"] < 0.05


def test_the_grippers_close_on_the_cylinder_phalanx_by_phalanx():
    rows, runs = finger_experiments.grasp_table()
    for row in rows:
        times = row["first_contact_s"]
        assert None not in times and times == sorted(times)
        assert row["quasi_static_error_deg"] < 0.01
        assert min(row["active_n"]) >= 0.0
    assert runs["a"].touching == [0, 1, 2]


def test_index_finger_in_free_motion_and_under_a_fingertip_force():
    free = finger_experiments.index_free_motion()
    assert abs(free["pip_minus_dip_deg"]) < 0.01 and free["error_deg"] < 0.01
    rows, _ = finger_experiments.index_fingertip(forces=(0.0, 1.0))
    unloaded, loaded = rows
    assert (loaded["pip_sim_deg"] - unloaded["pip_sim_deg"]) * (loaded["dip_sim_deg"] - unloaded["dip_sim_deg"]) < 0
    assert max(r["difference_deg"] for r in rows) < 0.05


def test_runs_repeat_bit_for_bit():
    finger = fingers.gripper_designs()["c"]
    first = finger_simulation.bend(finger, 45.0, cylinder=finger_scene.GRASP_CYLINDER).arrays()
    second = finger_simulation.bend(finger, 45.0, cylinder=finger_scene.GRASP_CYLINDER).arrays()
    for name in first:
        assert np.array_equal(first[name], second[name])


def test_bad_input_is_refused():
    with pytest.raises(InvalidInputError, match="radius"):
        finger_scene.Cylinder(0.0, 0.0, -0.01)
    with pytest.raises(InvalidInputError, match="phalanx lengths"):
        finger_scene.Body(lengths=(0.04, 0.0, 0.02))
    with pytest.raises(InvalidInputError, match="timestep"):
        finger_scene.Settings(timestep=0.0)
    with finger_simulation.FingerWorld(fingers.gripper_designs()["a"]) as world:
        with pytest.raises(InvalidInputError, match="joint angles q must be finite"):
            world.reset([0.0, np.nan, 0.0])


def test_a_blocked_fingertip_makes_pip_and_dip_move_conversely():
    rows, _ = finger_experiments.index_fingertip_contact((30.0, 40.0, 50.0))
    free, *blocked = rows
    assert not free["touching"] and all(r["touching"] for r in blocked)
    pip = [r["pip_deg"] for r in rows]
    dip = [r["dip_deg"] for r in rows]
    assert pip == sorted(pip, reverse=True) and dip == sorted(dip)  # PIP extends while DIP flexes
    assert all(r["quasi_static_error_deg"] < 0.05 for r in rows)
    assert min(r["min_active_n"] for r in rows) > 0.0


@pytest.mark.parametrize("name", ["a", "b", "c"])
def test_pin_routing_in_pybullet_is_the_pin_statics(name):
    finger = fingers.gripper_designs()[name]
    q, distance = np.radians([20.0, -15.0, 35.0]), 0.005
    tensions = np.array([2.0, 3.0] + [1.5] * len(finger.passive))
    with finger_simulation.FingerWorld(finger, pins=distance) as world:
        world.reset(q)
        _, _, points = world.pin_tensions(world.frames(), np.zeros(2))
        stretch = np.array([np.linalg.norm(np.diff(np.array(p), axis=0), axis=1).sum() for p in points]) - world._rest
        world.apply_pin_tendons(points, tensions)
        pybullet.setJointMotorControlArray(world.robot, world.joints, pybullet.TORQUE_CONTROL, forces=[0.0] * 3,
                                           physicsClientId=world.client)  # fmt: skip
        mass = np.array(pybullet.calculateMassMatrix(world.robot, list(map(float, q)), physicsClientId=world.client))
        pybullet.stepSimulation(physicsClientId=world.client)
        _, qdot = world.joint_state()
    tendons = np.vstack((finger.active, finger.passive))
    change, jacobian, _ = pins.pin_tendons(tendons, q, distance)
    assert stretch == pytest.approx(change, abs=1e-8)
    assert mass @ (qdot / world.settings.timestep) == pytest.approx(-jacobian.T @ tensions, rel=1e-5, abs=1e-9)


def test_with_pins_the_grippers_rest_off_the_command_or_run_into_their_pins():
    table = finger_experiments.pin_bend_table((0.0025,), (30.0, 45.0))
    rows = {(r["design"], r["pin_distance_mm"], r["alpha_deg"]): r for r in table}
    a = rows[("a", 2.5, 30.0)]
    assert a["at_rest"] and a["constraint_error_deg"] < 0.01 and a["smallest_stiffness"] > 0
    assert a["unbalanced_torque_nm"] < 1e-6 and abs(a["q_sim_deg"][0] - 30.0) > 0.3  # a pin equilibrium, not the command's
    b = rows[("b", 2.5, 30.0)]
    assert b["at_rest"] and b["constraint_error_deg"] > 5.0 and b["unbalanced_torque_nm"] < 1e-6
    for row in rows.values():
        if not row["at_rest"]:
            assert row["pin_spread_min_deg"] < 1.0  # it ran until a pin pair closed


def test_fingertip_grasp_fails_for_the_uf_tdm_alone_and_holds_for_the_cs_grippers():
    rows = {r["finger"]: r for r in finger_experiments.fingertip_press_table(30.0, (45.0,))}
    alone = rows["UF-4 alone"]
    assert 2 in alone["ever_touched"] and not alone["fingertip_grasp"]  # it touched the object, then slid off
    assert rows["b"]["fingertip_grasp"] and rows["c"]["fingertip_grasp"]
    assert rows["b"]["tip_force_n"] > 0.1


def test_the_pair_friction_is_the_product_bullet_forms():
    finger = fingers.gripper_designs()["a"]
    with finger_simulation.FingerWorld(finger, cylinder=finger_scene.GRASP_CYLINDER) as world:
        assert world.pair_frictions() == {finger_scene.Body().friction}
    with finger_simulation.FingerWorld(finger) as world, pytest.raises(InvalidInputError, match="cylinder"):
        world.pair_frictions()
