import numpy as np
import pytest

from repro.ozawa.fingers import model as fingers
from repro.ozawa.fingers import pins
from repro.ozawa.fingers import studies as finger_studies


def test_designed_matrices_against_the_printed_ones():
    rows = {r["equation"]: r for r in finger_studies.printed_comparison()}
    assert all(rows[e]["equal"] for e in ("52", "55", "59", "60", "62"))
    assert not rows["46"]["equal"] and rows["46"]["printed_over_computed"] == pytest.approx(2.0)


def test_classes_of_the_grippers():
    designs = fingers.gripper_designs()
    assert designs["a"].mechanism.classification == "UF"
    for name in "bc":
        mech = designs[name].mechanism
        assert mech.classification == "CS" and mech.decoupled


@pytest.mark.parametrize("name", ["a", "b", "c"])
def test_command_for_a_bend_gives_that_bend(name):
    finger = fingers.gripper_designs()[name]
    q = np.full(3, np.radians(40))
    assert np.allclose(finger.equilibrium(finger.command_for(q)), q, atol=1e-12)
    tensions = finger.hold(q)
    assert tensions.min() >= fingers.MIN_TENSION - 1e-12


def test_eq49_and_eq53():
    designs = fingers.gripper_designs()
    alpha = np.radians(60)
    held = designs["a"].hold(np.full(3, alpha))
    bias = held.mean()
    assert np.allclose(held, fingers.eq49_tensions(alpha, fingers.TORSION_STIFFNESS, fingers.PULLEY_RADIUS, bias))
    for name in "bc":
        rows = finger_studies.tensions_over_bend(designs[name], [0, 30, 90])
        assert np.allclose([r["active_n"] for r in rows], rows[0]["active_n"])


def test_robustness_outcomes():
    rows = {(r["design"], r["case"].split(" ")[0]): r["constraint_error_deg"] for r in finger_studies.robustness(45, 0.2)}
    assert rows[("a", "torsion")] > 1.0
    assert rows[("b", "passive")] < 1e-9 and rows[("c", "passive")] < 1e-9
    assert rows[("b", "pretension")] > 1.0 and rows[("c", "pretension")] > 1.0


def test_index_finger_bias_basis_and_contact():
    rays, printed = finger_studies.index_bias_basis()
    index = fingers.index_matrices()
    jacobian = np.vstack((index["J59"], index["J60"]))
    assert max(np.abs(jacobian.T @ r).max() for r in rays) < 1e-9
    assert np.abs(jacobian.T @ printed).max() > 1e-6  # the printed basis does not satisfy its definition
    contact = finger_studies.index_contact([0.0, 1.0])
    free, loaded = contact
    assert free["pip_deg"] == pytest.approx(free["dip_deg"])
    assert (loaded["pip_deg"] - free["pip_deg"]) * (loaded["dip_deg"] - free["dip_deg"]) < 0  # opposite directions


def test_unilateral_equilibrium_slackens_only_tendons_that_would_push():
    finger = fingers.gripper_designs()["b"]
    command = finger.command_for(np.full(3, np.radians(30)))
    assert np.allclose(finger.equilibrium(command, unilateral=True), finger.equilibrium(command))
    external = np.array([-0.2, -0.2, -0.2])  # pushes the finger open: the flexor side carries it
    q = finger.equilibrium(command, external, unilateral=True)
    stretch = finger.active_tensions(q, command)
    assert (stretch < 0).sum() == 1  # one tendon slack: its tension is max(0, stretch) = 0
    active = np.maximum(stretch, 0.0)
    passive = np.maximum(finger.passive_tensions(q), 0.0)
    balance = -finger.active.T @ active - finger.passive.T @ passive - finger.torsion * q + external
    assert np.abs(balance).max() < 1e-12
    linear = finger.equilibrium(command, external)
    assert finger.active_tensions(linear, command).min() < 0.0  # the linear model would push


def test_slack_force_is_where_the_first_tendon_goes_slack():
    force = finger_studies.slack_force(1.0)
    assert 0.3 < force < 0.5
    below = finger_studies.index_contact([0.9 * force], min_tension=1.0)[0]
    assert below["min_active_n"] > 0.0
    assert finger_studies.slack_force(10.0) > 2.0


def test_pin_crossing_length_arm_and_curvature_are_consistent():
    radius, distance = 0.005, 0.008
    angles = np.radians(np.linspace(-60, 80, 15))
    h = 1e-6
    length, arm, bend = pins.pin_crossing(angles, radius, distance)
    plus, minus = pins.pin_crossing(angles + h, radius, distance), pins.pin_crossing(angles - h, radius, distance)
    assert arm == pytest.approx((plus[0] - minus[0]) / (2 * h), abs=1e-9)
    assert bend == pytest.approx((plus[1] - minus[1]) / (2 * h), abs=1e-8)
    straight = pins.pin_crossing(0.0, radius, distance)
    assert straight[1] == pytest.approx(radius) and straight[2] == pytest.approx(-distance / 2)


def test_pin_stiffness_is_minus_the_torque_derivative():
    finger = fingers.gripper_designs()["c"]
    command = finger.command_for(np.full(3, np.radians(30)))
    q = np.radians([20.0, 30.0, 40.0])
    stiffness, _ = pins.pin_stiffness(finger, q, command, 0.005)
    h = 1e-6

    def torque(posture):
        return pins.pin_stiffness(finger, posture, command, 0.005)[1]

    numeric = np.column_stack([-(torque(q + h * e) - torque(q - h * e)) / (2 * h) for e in np.eye(3)])
    assert stiffness == pytest.approx(numeric, abs=1e-9)


def test_bare_pins_destabilise_the_passive_tendon_grippers():
    rows = {(r["design"], r["alpha_deg"], r["pin_distance_mm"]): r for r in finger_studies.pin_table()}
    assert rows[("a", 0.0, 5.0)]["smallest_stiffness_pins"] > 0
    assert rows[("b", 0.0, 5.0)]["smallest_stiffness_pins"] < 0 < rows[("b", 0.0, 5.0)]["smallest_stiffness_pulleys"]
    assert rows[("c", 45.0, 5.0)]["smallest_stiffness_pins"] < 0
    assert all(r["unbalanced_torque_nm"] < 1e-12 for r in rows.values() if r["alpha_deg"] == 0.0)


def test_tip_jacobian_against_finite_differences():
    q, h = np.radians([10.0, 20.0, 30.0]), 1e-7

    def tip(angles):
        cumulative = np.cumsum(angles)
        lengths = np.array(fingers.PHALANGES)
        return np.array([np.sum(lengths * np.cos(cumulative)), np.sum(lengths * np.sin(cumulative))])

    numeric = np.column_stack([(tip(q + h * e) - tip(q - h * e)) / (2 * h) for e in np.eye(3)])
    assert fingers.tip_jacobian(q) == pytest.approx(numeric, abs=1e-9)


def test_only_the_uf_tdm_alone_has_no_fingertip_stiffness():
    rows = {r["finger"]: r for r in finger_studies.fingertip_table(30.0)}
    alone = rows["UF-4 alone"]
    assert alone["tendon class"] == "UF" and alone["joint_stiffness_rank"] == 1
    assert alone["smallest_tip_stiffness_n_per_m"] == 0.0
    for name in "bc":
        assert rows[name]["tendon class"] == "CS" and rows[name]["joint_stiffness_rank"] == 3
        assert rows[name]["smallest_tip_stiffness_n_per_m"] > 1.0
