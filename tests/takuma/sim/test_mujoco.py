import math

import mujoco
import numpy as np
import pytest

from repro.common.errors import InvalidInputError
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.body import BodyParameters, link_coms, trunk_com_distance
from repro.takuma.leg.model import MIN_TENSION, joint_positions
from repro.takuma.leg.statics import Routing, moment_arms, wire_length
from repro.takuma.paper.tables import printed_routings, routing_points, statics_columns
from repro.takuma.sim import bullet as simulation
from repro.takuma.sim.mujoco import (
    BASE_JOINTS,
    DEFAULT_SETTINGS,
    LEG_JOINTS,
    MujocoMonopod,
    force_plate,
    mjcf,
    plate_runs,
    simulate_jump,
)
from repro.takuma.sim.scene import Actuator, Settings, Trajectory, metrics
from repro.takuma.studies import VERTICAL_TOLERANCE_DEG, jump_designs

PARAMS = takuma_parameters()
DESIGNS = jump_designs(PARAMS)


def dense_tendon_jacobian(model, data) -> np.ndarray:
    # MuJoCo 4 stores ten_J sparse: the columns it lists are the only ones that can be non-zero.
    row = np.zeros(model.nv)
    count, start = model.ten_J_rownnz[0], model.ten_J_rowadr[0]
    row[model.ten_J_colind[start : start + count]] = data.ten_J[start : start + count]
    return row


@pytest.mark.parametrize("name", list(DESIGNS))
def test_tendon_length_and_jacobian_are_the_wire_statics_at_random_postures(name):
    points = DESIGNS[name]
    robot = MujocoMonopod(PARAMS, points)
    model, data = robot.model, robot.data
    routing = Routing.from_sigma0(points, PARAMS.jump_posture, PARAMS.lengths)
    rng = np.random.default_rng(14)
    tension = 7.5
    for _ in range(100):
        theta = np.asarray(PARAMS.jump_posture) + rng.uniform(-1.0, 1.0, 3)
        base = (rng.uniform(-1, 1), rng.uniform(0, 1), rng.uniform(-math.pi, math.pi))
        data.qpos[:] = (*base, *theta)
        data.qvel[:] = 0.0
        data.ctrl[0] = tension
        mujoco.mj_forward(model, data)
        wire = routing.points(theta)
        arms = moment_arms(wire, joint_positions(theta, PARAMS.lengths)[:3])
        # The length is that of the straight segments, wherever the base stands.
        assert abs(data.ten_length[0] - wire_length(wire)) < 1e-12
        # dL/dθ = −ρ (Takuma Eq. (3)); the base moves the wire rigidly.
        jacobian = dense_tendon_jacobian(model, data)
        assert np.max(np.abs(jacobian[3:] + arms)) < 1e-12
        assert np.max(np.abs(jacobian[:3])) < 1e-12
        # The cylinder's motor with gear -1: a control T is the generalised force T R.
        assert np.max(np.abs(data.qfrc_actuator[3:] - tension * arms)) < 1e-11
        assert np.max(np.abs(data.qfrc_actuator[:3])) < 1e-11


def test_the_model_has_the_urdf_mass_properties():
    body = BodyParameters()
    robot = MujocoMonopod(PARAMS, DESIGNS["paper, designed"], body=body)
    coms = link_coms(PARAMS, trunk_com_distance(PARAMS, body))
    lengths = (*PARAMS.lengths[:3], -PARAMS.p3_k[0])
    for index, body_id in enumerate(robot.body_ids):
        mass = body.masses[index]
        assert robot.model.body_mass[body_id] == pytest.approx(mass, rel=1e-15)
        inertia = mass * (lengths[index] ** 2 + body.link_width**2) / 12
        assert robot.model.body_inertia[body_id][1] == pytest.approx(inertia, rel=1e-12)
        assert robot.model.body_ipos[body_id][[0, 2]] == pytest.approx(coms[index], abs=1e-15)
    assert robot.total_mass == pytest.approx(float(body.masses.sum()), rel=1e-15)
    assert robot.model.nv == len(BASE_JOINTS) + len(LEG_JOINTS)


@pytest.mark.parametrize("friction", [0.3, 1.0])
def test_the_foot_touches_the_ground_with_the_stated_friction(friction):
    # MuJoCo combines the two geoms' coefficients itself (by their maximum at equal
    # priority); what it uses is in each contact it lists.
    robot = MujocoMonopod(PARAMS, DESIGNS["paper, designed"], body=BodyParameters(friction=friction))
    data, seen = robot.data, set()

    def probe():
        seen.update(float(data.contact[i].friction[0]) for i in range(data.ncon))
        return 0.0, 0.0

    robot.run(probe=probe)
    assert seen == {friction}
    assert set(robot.model.geom_condim) == {3}  # sliding friction only


def test_the_start_pose_stands_flat_on_the_toe_and_the_boards_hold_it():
    robot = MujocoMonopod(PARAMS, DESIGNS["paper, designed"])
    trajectory = robot.run()
    # At firing (after settling with the boards) the sole is on the ground, within
    # the contact's give, and the joints are still at the jumping posture.
    assert abs(trajectory.sole_height[0]) < 2e-4
    toe = trajectory.frames[0][4]
    assert abs(toe[0]) < 1e-3
    assert trajectory.tension[0] == PARAMS.tension


def test_the_recorded_spin_is_counter_clockwise_positive():
    robot = MujocoMonopod(PARAMS, DESIGNS["paper, designed"])
    data = robot.data
    data.qvel[:] = 0.0
    data.qvel[2] = 1.5  # the pitch hinge turns about -y: counter-clockwise in the x–z plane
    mujoco.mj_forward(robot.model, data)
    trajectory = Trajectory()
    robot._record(trajectory, 0, 0.0, 0.0, None)
    # A rigid turn: the angular momentum about the centre of mass is the inertia times 1.5.
    assert trajectory.angular_momentum[0] == pytest.approx(1.5 * trajectory.inertia[0], rel=1e-12)
    assert trajectory.inertia[0] > 0


def _flight(trajectory, result):
    """Steps of the rise to the apex with the wire slack and the sole clear of the ground
    (nothing can touch the ground before the apex)."""
    time = np.asarray(trajectory.time)
    apex = np.argmax(np.asarray(trajectory.com)[:, 1])
    airborne = (time > result.liftoff_time_s) & (time < time[apex]) & (np.asarray(trajectory.sole_height) > 0.002)
    steps = np.flatnonzero(airborne & (np.asarray(trajectory.tension) == 0.0))
    gaps = np.flatnonzero(np.diff(steps) > 1)
    return steps[: gaps[0] + 1] if gaps.size else steps


def test_in_flight_only_the_integrator_bends_free_fall_and_the_spin():
    # Nothing but gravity acts in the air: the centre of mass falls at g and the angular
    # momentum about it is constant, up to the semi-implicit Euler step (its error shrinks
    # with the step).
    fall_error, spin_drift = {}, {}
    for dt in (2.5e-4, 1e-4):
        result, trajectory = simulate_jump(PARAMS, DESIGNS["wire statics design"], settings=Settings(timestep=dt))
        flight = _flight(trajectory, result)
        assert flight.size * dt > 0.05
        time = np.asarray(trajectory.time)[flight]
        vz = np.asarray(trajectory.com_velocity)[flight, 1]
        fall_error[dt] = abs(np.polyfit(time, vz, 1)[0] / -DEFAULT_SETTINGS.gravity - 1)
        momentum = np.asarray(trajectory.angular_momentum)[flight]
        spin_drift[dt] = np.ptp(momentum) / abs(momentum.mean())
    assert fall_error[2.5e-4] < 0.01 and spin_drift[2.5e-4] < 0.01
    assert fall_error[1e-4] < fall_error[2.5e-4] / 2
    assert spin_drift[1e-4] < spin_drift[2.5e-4] / 2


def test_metrics_are_those_of_the_simulation_module_on_the_mujoco_trajectory():
    result, trajectory = simulate_jump(PARAMS, DESIGNS["paper, designed"])
    again = metrics(trajectory, float(BodyParameters().masses.sum()))
    assert again == result
    lengths = {len(getattr(trajectory, name)) for name in ("time", "com", "com_velocity", "knee", "sole_height", "tension")}
    assert len(lengths) == 1


def test_the_verdicts_of_the_book_hold_in_mujoco():
    designed, _ = simulate_jump(PARAMS, DESIGNS["paper, designed"])
    wire, _ = simulate_jump(PARAMS, DESIGNS["wire statics design"])
    assert designed.lifted_off and wire.lifted_off
    assert designed.push_angle_deg > VERTICAL_TOLERANCE_DEG
    assert abs(wire.push_angle_deg) <= VERTICAL_TOLERANCE_DEG
    assert designed.spin_deg_s > 0 > wire.spin_deg_s


def test_the_welded_plate_reads_the_wire_statics_for_every_printed_routing():
    for _, row in printed_routings().iterrows():
        points = routing_points(PARAMS, row.knee, row.hip)
        fx, fy = force_plate(PARAMS, points)
        statics = statics_columns(PARAMS, points, ("fx", "fy"))
        assert fx == pytest.approx(statics["wire_fx_n"], abs=1e-3)
        assert fy == pytest.approx(statics["wire_fy_n"], abs=1e-3)


def test_a_resting_foot_leaves_the_plate_under_the_wire():
    # The clamped trunk and a foot held only by contact: the wire swings the foot up off
    # the plate and runs slack, so the reading is not the statics' (PyBullet's does the same).
    row = printed_routings().iloc[1]
    points = routing_points(PARAMS, row.knee, row.hip)
    loaded, zero = plate_runs(PARAMS, points, mount="resting")
    assert max(loaded.sole_height) > 0.05 and loaded.tension[-1] == 0.0
    assert max(zero.sole_height) < 1e-3 and set(zero.tension) == {MIN_TENSION}
    fx, fy = force_plate(PARAMS, points, mount="resting")
    assert abs(fy - statics_columns(PARAMS, points, ("fy",))["wire_fy_n"]) > 1.0
    with pytest.raises(InvalidInputError, match="mount"):
        plate_runs(PARAMS, points, mount="glued")


def test_the_weld_and_the_clamp_hold_the_robot_still_under_the_wire():
    robot = MujocoMonopod(PARAMS, DESIGNS["paper, designed"], clamped=True, settings=Settings(duration=0.3))
    robot.weld_foot()
    start = robot.data.xpos.copy()
    trajectory = robot.run(probe=robot.plate_force)
    assert np.max(np.abs(robot.data.xpos - start)) < 1e-5
    assert np.max(np.abs(robot.data.qpos - robot.initial)) < 1e-4
    # The wire pulls throughout (the rod never leaves its start) and the reading is steady.
    assert set(trajectory.tension) == {PARAMS.tension}
    assert np.ptp(np.asarray(trajectory.ground_force[-100:]), axis=0).max() < 1e-6


def test_either_engine_gives_the_same_keys():
    points = DESIGNS["wire statics design"]
    bullet, _ = simulation.simulate_jump(PARAMS, points)
    own, _ = simulate_jump(PARAMS, points)
    assert bullet.as_dict().keys() == own.as_dict().keys()


def test_bad_routing_points_are_refused():
    with pytest.raises(InvalidInputError):
        MujocoMonopod(PARAMS, np.zeros((3, 2)))
    with pytest.raises(InvalidInputError):
        MujocoMonopod(PARAMS, np.full((4, 2), np.nan))


#: A wrong object for each object argument, as a caller may pass one: the parameters as a
#: dict, one dataclass for another, a tension for the actuator.
WRONG = {"params": PARAMS.as_dict(), "body": Settings(), "actuator": 10.0, "settings": BodyParameters(), "clamped": "yes"}

#: The entries of both engines that take the monopod's objects, with the ones each takes.
ENTRIES = {
    "MujocoMonopod": (MujocoMonopod, ("params", "body", "actuator", "settings", "clamped")),
    "mjcf": (mjcf, ("params", "body", "settings")),
    "mujoco simulate_jump": (simulate_jump, ("params", "body", "actuator", "settings", "clamped")),
    "mujoco plate_runs": (plate_runs, ("params", "body", "actuator", "settings")),
    "mujoco force_plate": (force_plate, ("params", "body", "actuator", "settings")),
    "Monopod": (simulation.Monopod, ("params", "body", "actuator", "settings", "clamped")),
    "simulate_jump": (simulation.simulate_jump, ("params", "body", "actuator", "settings", "clamped")),
    "plate_runs": (simulation.plate_runs, ("params", "body", "actuator", "settings")),
    "force_plate": (simulation.force_plate, ("params", "body", "actuator", "settings")),
}
CASES = [(entry, argument) for entry, (_, arguments) in ENTRIES.items() for argument in arguments]


@pytest.mark.parametrize("entry, argument", CASES, ids=[f"{entry}-{argument}" for entry, argument in CASES])
def test_an_object_argument_of_the_wrong_type_is_refused_naming_it_in_either_engine(entry, argument):
    function, _ = ENTRIES[entry]
    params = WRONG["params"] if argument == "params" else PARAMS
    options = {} if argument == "params" else {argument: WRONG[argument]}
    with pytest.raises(InvalidInputError, match=f"^{argument} must be"):
        function(params, DESIGNS["paper, designed"], **options)


def test_the_wire_read_through_the_robot_is_mujocos_tendon():
    robot = MujocoMonopod(PARAMS, DESIGNS["paper, designed"])
    q = np.array([0.1, 0.3, 0.2, *(np.asarray(PARAMS.jump_posture) + 0.1)])
    robot.set_coordinates(q)
    assert np.array_equal(robot.coordinates(), q)
    length, jacobian = robot.wire()
    assert length == robot.data.ten_length[0]
    assert np.array_equal(jacobian, dense_tendon_jacobian(robot.model, robot.data))
    assert robot.wire_columns() == [3, 4, 5]  # MuJoCo lists only the leg joints: the wire rides rigidly on the base
    with pytest.raises(InvalidInputError, match="coordinates"):
        robot.set_coordinates(q[:5])


def test_contacts_are_read_with_the_friction_mujoco_combined():
    weak = Actuator(tension=1e-3)  # the foot stays down
    robot = MujocoMonopod(PARAMS, DESIGNS["paper, designed"], clamped=True, actuator=weak, settings=Settings(duration=0.05))
    robot.run()
    assert robot.contact_count() == 4  # the sole flat on its box's corners
    assert robot.contact_frictions() == [BodyParameters().friction] * 4
    assert robot.pyramid_forces().shape == (4 * 4,)  # condim 3: four pyramid edges a contact
    assert robot.foot_x() == robot.data.xpos[robot.body_ids[3]][0]


def test_options_are_set_by_name_and_a_rerun_leaves_them_and_the_state_as_found():
    robot = MujocoMonopod(PARAMS, DESIGNS["paper, designed"], clamped=True, settings=Settings(duration=0.05))
    robot.run()
    options, q = robot.options(), robot.coordinates()
    assert options["cone"] == "pyramidal" and options["timestep"] == 1e-3
    first = robot.rerun_ground_force(0.01, iterations=20, cone="elliptic", timestep=5e-4)
    assert robot.options() == options and np.array_equal(robot.coordinates(), q)
    assert robot.rerun_ground_force(0.01, iterations=20, cone="elliptic", timestep=5e-4) == first
    robot.set_options(cone="elliptic", noslip_iterations=5)
    assert robot.model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC and robot.model.opt.noslip_iterations == 5
    for bad, match in (({"gravity": 0.0}, "option"), ({"cone": "round"}, "cone"), ({"iterations": 1.5}, "iterations"),
                       ({"timestep": 1.0}, "timestep"), ({"tolerance": -1.0}, "tolerance")):  # fmt: skip
        with pytest.raises(InvalidInputError, match=match):
            robot.set_options(**bad)
    with pytest.raises(InvalidInputError, match="duration"):
        robot.rerun_ground_force(0.0)
