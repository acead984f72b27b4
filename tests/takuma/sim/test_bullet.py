import math

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from repro.common.bullet import pybullet
from repro.common.errors import InvalidInputError
from repro.common.geometry import cross
from repro.takuma.leg.body import BodyParameters, trunk_com_distance, urdf
from repro.takuma.leg.design import construct
from repro.takuma.leg.model import joint_positions
from repro.takuma.leg.statics import Routing, wire_torques
from repro.takuma.paper.tables import routing_points
from repro.takuma.sim.bullet import Monopod, simulate_jump
from repro.takuma.sim.scene import Actuator, Settings, metrics, pulley_forces, wire_tension

LENGTHS = (0.135, 0.11, 0.1, 0.03)
angle = st.floats(-2.5, 2.5, allow_nan=False)
offset = st.floats(-0.08, 0.08, allow_nan=False)
local_point = st.tuples(offset, offset)


@given(st.tuples(local_point, local_point, local_point, local_point), st.tuples(angle, angle, angle), st.floats(0.5, 20))
def test_pulley_forces_are_the_wire_torques_and_balance(local, theta, tension):
    routing = Routing(np.array(local), LENGTHS)
    points = routing.points(np.array(theta))
    assume(np.all(np.hypot(*np.diff(points, axis=0).T) > 1e-3))
    forces, length = pulley_forces([tuple(p) for p in points], tension)
    forces = np.array(forces)
    assert np.allclose(forces.sum(axis=0), 0.0, atol=1e-9 * tension)
    assert abs(sum(cross(p, f) for p, f in zip(points, forces))) < 1e-9 * tension
    joints = joint_positions(np.array(theta), LENGTHS)[:3]
    # Joint i moves the points on the links beyond it: P_i … P_3.
    generalised = [sum(cross(points[n] - joints[i], forces[n]) for n in range(i + 1, 4)) for i in range(3)]
    assert np.allclose(generalised, wire_torques(points, joints, tension), atol=1e-9 * tension)
    assert math.isclose(length, routing.length(np.array(theta)), rel_tol=1e-12)


def test_wire_tension_stroke_slack_and_stop():
    act = Actuator(tension=10.0, stroke=0.02, end_taper=0.0005, stop_stiffness=5000.0)
    assert wire_tension(0.3, 0.3, 0.0, 0.0, act) == 10.0
    assert wire_tension(0.29, 0.3, 0.0, 0.0, act) == 10.0
    assert wire_tension(0.2799, 0.3, 0.0, 0.0, act) == 0.0  # beyond the stroke: slack
    assert math.isclose(wire_tension(0.3 - 0.02 + 0.00025, 0.3, 0.0, 0.0, act), 5.0)  # the taper
    assert math.isclose(wire_tension(0.301, 0.3, 0.0, 0.0, act), 15.0)  # pulled against the start stop
    slow = Actuator(rise_time=0.01, free_speed=1.0)
    assert math.isclose(wire_tension(0.3, 0.3, 0.5, 0.01, slow), 10.0 * (1 - math.exp(-1)) * 0.5)


@pytest.mark.parametrize("bad", [{"tension": 0.0}, {"stroke": -1.0}, {"rise_time": -0.1}, {"end_taper": 0.03}])
def test_bad_actuator(bad):
    with pytest.raises(InvalidInputError):
        Actuator(**bad)


def test_centre_of_mass_over_the_toe(params):
    body = BodyParameters()
    distance = trunk_com_distance(params, body)
    assert 0.0 < distance < params.lengths[0]
    with Monopod(params, construct(params, (0.0, -6.8)).points, settings=Settings(settle_time=0.0, duration=0.001)) as robot:
        trajectory = robot.run()
    assert abs(trajectory.com[0][0]) < 1e-6  # the toe is at x = 0


def test_urdf_is_deterministic(params):
    assert urdf(params, BodyParameters()) == urdf(params, BodyParameters())


def test_simulated_tendon_produces_the_static_torques(params):
    """In the air, trunk clamped, no gravity: one step from rest gives M q̈ = (0, T R).

    The clamp (a stiff position motor) lets the trunk give a little; its measured
    acceleration enters through the coupling block of the mass matrix.
    """
    design = construct(params, (0.0, -6.8), statics="wire")
    settings = Settings(settle_time=0.0, duration=0.001, gravity=0.0, start_height=0.2)
    with Monopod(params, design.points, settings=settings, clamped=True) as robot:
        robot.run(record=False)
        velocity = np.array([pybullet.getJointState(robot.robot, j, physicsClientId=robot.client)[1] for j in range(6)])
        mass = np.array(pybullet.calculateMassMatrix(robot.robot, list(robot.initial), physicsClientId=robot.client))
    acceleration = velocity / settings.timestep
    joints = joint_positions(params.jump_posture, params.lengths)[:3]
    torques = wire_torques(design.points, joints, params.tension)
    expected = np.linalg.solve(mass[3:, 3:], torques - mass[3:, :3] @ acceleration[:3])
    assert np.allclose(acceleration[3:], expected, rtol=1e-5)
    assert np.abs(velocity[:3]).max() < 0.01  # the clamp holds


def test_runs_are_bit_identical(params):
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    first = simulate_jump(params, points)[1]
    second = simulate_jump(params, points)[1]
    assert first.com == second.com and first.knee == second.knee and first.tension == second.tension


def test_the_wire_goes_slack_after_the_stroke(params):
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    result, trajectory = simulate_jump(params, points)
    tension = np.array(trajectory.tension)
    assert tension[0] == params.tension and tension[-1] == 0.0
    assert result.lifted_off


def test_no_tension_no_jump(params):
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    with Monopod(params, points, actuator=Actuator(tension=1e-6)) as robot:
        result = metrics(robot.run(), robot.total_mass)
    assert not result.lifted_off


def _fresh_jump(params, points, **kwargs):
    """A jump in a newly connected world, settled from scratch (no saved state)."""
    import repro.takuma.sim.worlds as worlds

    while worlds._IDLE_WORLDS:
        pybullet.disconnect(worlds._IDLE_WORLDS.pop())
    with Monopod(params, points, **kwargs) as robot:
        trajectory = robot.run()
        return metrics(trajectory, robot.total_mass), trajectory


def _recorded(trajectory) -> tuple:
    return (trajectory.com, trajectory.com_velocity, trajectory.knee, trajectory.sole_height, trajectory.tension,
            trajectory.angular_momentum, trajectory.frames)  # fmt: skip


def test_a_jump_from_a_saved_settled_state_is_the_fresh_worlds_jump(params, monkeypatch):
    """Jumps reuse worlds within a process (the idle worlds, and ``simulate_jump``'s
    settled states); a jump must not depend on what ran before, nor on engine
    parameters changed in a world before it went back to the pool (a contactERP of 0
    moves the plate's reading by tens of newtons)."""
    import repro.takuma.sim.bullet as jump
    import repro.takuma.sim.worlds as worlds
    from repro.takuma.sim.bullet import force_plate, jump_metrics

    for robot, state in list(jump._SETTLED.values()):
        jump._discard(robot, state)
    jump._SETTLED.clear()
    settles = []
    settle = jump.Monopod.settle
    monkeypatch.setattr(jump.Monopod, "settle", lambda robot: (settles.append(robot), settle(robot))[1])
    designed = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    other = routing_points(params, (-0.01, 0.06), (-0.03, 0.23))
    slow = Actuator(tension=8.0, rise_time=0.01, free_speed=0.5)
    cases = [  # the first three share a settled state, the next two have their own and push out the first
        (designed, {}),
        (other, {"actuator": slow}),
        (other, {"settings": Settings(wire="torques", duration=0.3, frame_every=7)}),
        (designed, {"settings": Settings(timestep=5e-4)}),
        (designed, {"body": BodyParameters(friction=0.6)}),
        (other, {}),
    ]
    expected_settles = [1, 0, 0, 1, 1, 1]
    with Monopod(params, designed) as robot:
        total_mass = robot.total_mass
    for (points, kwargs), settled in zip(cases, expected_settles):
        fresh_metrics, fresh = _fresh_jump(params, points, **kwargs)
        force_plate(params, other, settings=Settings(duration=0.05), average_over=0.05)  # other worlds in between
        for client in worlds._IDLE_WORLDS:  # and what a user may do to a world before closing it
            pybullet.setPhysicsEngineParameter(contactERP=0.0, globalCFM=0.01, physicsClientId=client)
        settles.clear()
        result, trajectory = simulate_jump(params, points, **kwargs)
        assert len(settles) == settled
        assert result == fresh_metrics and _recorded(trajectory) == _recorded(fresh)
        assert jump_metrics(params, points, **kwargs) == fresh_metrics
        assert metrics(trajectory, total_mass) == fresh_metrics
    # The settled worlds have moved on since they were saved (their robots jumped): a jump
    # that did not restore the saved state would start from elsewhere.
    for robot, _ in jump._SETTLED.values():
        pitch = pybullet.getJointState(robot.robot, 2, robot.client)[0]
        assert abs(pitch - robot.initial[2]) > 1e-3


def _joint_trajectory(params, points, **kwargs):
    """The metrics and, every step, the six joint coordinates and velocities (PyBullet's
    double-precision state; the link poses it reports are rounded to single precision)."""
    with Monopod(params, points, **kwargs) as robot:

        def coordinates():
            return [v for joint in range(6) for v in pybullet.getJointState(robot.robot, joint, robot.client)[:2]]

        trajectory = robot.run(probe=coordinates)
        return metrics(trajectory, robot.total_mass), np.array(trajectory.ground_force)


@pytest.mark.parametrize("routing", ["paper, designed", "paper, not designed", "wire statics design"])
def test_joint_torques_are_the_point_forces_over_whole_jumps(params, routing):
    """The wire as joint torques against the reference, the wire as point forces.

    Through lift-off and the first 0.1 s of flight the joint coordinates agree to
    1e-9.  Later, joint-limit impacts and landings amplify round-off: there the
    comparison is with the reference's own sensitivity, the reference run again
    with the tension changed in its last bits.
    """
    from repro.takuma.studies import jump_designs

    points = jump_designs(params)[routing]
    reference, state = _joint_trajectory(params, points)
    torques, state_torques = _joint_trajectory(params, points, settings=Settings(wire="torques"))
    _, state_nudged = _joint_trajectory(params, points, actuator=Actuator(tension=params.tension * (1 + 4e-16)))
    assert reference.lifted_off and torques.lifted_off
    for name, value in reference.as_dict().items():
        if name != "lifted_off":
            assert getattr(torques, name) == pytest.approx(value, rel=1e-9, abs=1e-9)
    early = int(round((reference.liftoff_time_s + 0.1) / Settings().timestep))
    assert np.abs(state_torques[:early] - state[:early]).max() < 1e-9
    whole = np.abs(state_torques - state).max()
    assert whole <= max(1e-8, 10 * np.abs(state_nudged - state).max())
    # The tolerance discriminates: a tension 0.1 % off moves the state by more than
    # 1e-6 within 20 ms.
    short_run = Settings(wire="torques", duration=0.02)
    _, short = _joint_trajectory(params, points, settings=short_run, actuator=Actuator(tension=params.tension * 1.001))
    assert np.abs(short - state[: len(short)]).max() > 1e-6


@pytest.mark.parametrize("mount", ["welded", "resting"])
def test_force_plate_reads_the_same_under_both_wire_models(params, mount):
    from repro.takuma.sim.bullet import force_plate

    """Welded, the readings agree to 1e-9.  A resting foot may slip or tip over the
    second the plate runs, which amplifies round-off: the torque model must read no
    further from the reference than the reference does with its tension changed in
    the last bits."""
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    reference = np.array(force_plate(params, points, mount=mount))
    torques = np.array(force_plate(params, points, mount=mount, settings=Settings(duration=1.0, wire="torques")))
    nudged = np.array(force_plate(params, points, mount=mount, actuator=Actuator(tension=params.tension * (1 + 4e-16))))
    tolerance = 1e-9 * np.abs(reference).max() if mount == "welded" else max(1e-9, 10 * np.abs(nudged - reference).max())
    assert np.abs(torques - reference).max() <= tolerance


def test_joint_torques_give_the_static_torques(params):
    """As :func:`test_simulated_tendon_produces_the_static_torques`, for the torque model."""
    design = construct(params, (0.0, -6.8), statics="wire")
    settings = Settings(settle_time=0.0, duration=0.001, gravity=0.0, start_height=0.2, wire="torques")
    with Monopod(params, design.points, settings=settings, clamped=True) as robot:
        robot.run(record=False)
        velocity = np.array([pybullet.getJointState(robot.robot, j, physicsClientId=robot.client)[1] for j in range(6)])
        mass = np.array(pybullet.calculateMassMatrix(robot.robot, list(robot.initial), physicsClientId=robot.client))
    acceleration = velocity / settings.timestep
    joints = joint_positions(params.jump_posture, params.lengths)[:3]
    torques = wire_torques(design.points, joints, params.tension)
    expected = np.linalg.solve(mass[3:, 3:], torques - mass[3:, :3] @ acceleration[:3])
    assert np.allclose(acceleration[3:], expected, rtol=1e-5)


def test_recording_does_not_change_the_physics(params):
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    for wire in ("points", "torques"):
        states = []
        for record in (True, False):
            with Monopod(params, points, settings=Settings(wire=wire, duration=0.1)) as robot:
                robot.run(record=record)
                states.append([pybullet.getJointState(robot.robot, j, robot.client)[:2] for j in range(6)])
        assert states[0] == states[1]


# ------------------------------------------------------------ bad input at the boundary

import repro.takuma.sim.scene as scene  # noqa: E402

anything = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**20), 10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=5),
    st.lists(st.floats(-1, 1), max_size=3),
)

# Each Settings field with its accepted interval, each Actuator field with its upper bound.
SETTINGS_BOUNDS = {
    "timestep": (scene.MIN_TIMESTEP, scene.MAX_TIMESTEP),
    "duration": (scene.MIN_TIMESTEP, scene.MAX_DURATION),
    "settle_time": (0.0, scene.MAX_DURATION),
    "gravity": (0.0, scene.MAX_GRAVITY),
    "start_height": (0.0, scene.MAX_START_HEIGHT),
}
ACTUATOR_BOUNDS = {"stroke": scene.MAX_STROKE, "stop_stiffness": 1e7, "rise_time": scene.MAX_DURATION}


@pytest.mark.parametrize("field", sorted(SETTINGS_BOUNDS))
@given(value=anything)
def test_settings_fields_are_bounded(field, value):
    low, high = SETTINGS_BOUNDS[field]
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    # The duration must also hold one default time step (1 ms).
    if number and low <= value <= high and (field != "duration" or value >= 1e-3):
        assert getattr(Settings(**{field: value}), field) == value
    else:
        with pytest.raises(InvalidInputError, match=field):
            Settings(**{field: value})


@pytest.mark.parametrize("field", ["solver_iterations", "frame_every"])
@given(value=anything)
def test_settings_counts_are_integers_in_range(field, value):
    high = scene.MAX_SOLVER_ITERATIONS if field == "solver_iterations" else scene.MAX_STEPS
    if type(value) is int and 1 <= value <= high:
        Settings(**{field: value})
    else:
        with pytest.raises(InvalidInputError, match=field):
            Settings(**{field: value})


def test_settings_wire_and_duration_against_the_step():
    with pytest.raises(InvalidInputError, match="wire"):
        Settings(wire="tendon")
    with pytest.raises(InvalidInputError, match="duration"):
        Settings(timestep=1e-3, duration=5e-4)
    assert Settings(wire="torques").wire == "torques"


@pytest.mark.parametrize("field", sorted(ACTUATOR_BOUNDS))
@given(value=anything)
def test_actuator_fields_are_bounded(field, value):
    high = ACTUATOR_BOUNDS[field]
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    positive = field != "rise_time"
    # The stroke must also be longer than the default end taper (0.5 mm).
    above = number and (value > 0 if positive else value >= 0)
    if above and value <= high and (field != "stroke" or value > 5e-4):
        Actuator(**{field: value})
    else:
        with pytest.raises(InvalidInputError, match=field):
            Actuator(**{field: value})


@given(value=anything)
def test_actuator_free_speed(value):
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if number and (value == math.inf or 0 < value <= 1e12):
        Actuator(free_speed=value)
    else:
        with pytest.raises(InvalidInputError, match="free_speed"):
            Actuator(free_speed=value)


@given(length=anything, rest=anything, speed=anything, time=anything)
def test_wire_tension_refuses_what_is_not_a_state(length, rest, speed, time):
    try:
        tension = wire_tension(length, rest, speed, time, Actuator())
    except InvalidInputError:
        return
    assert math.isfinite(tension) and tension >= 0


@given(points=st.one_of(anything, st.lists(st.tuples(st.floats(), st.floats()), min_size=0, max_size=5)), tension=anything)
def test_pulley_forces_refuse_bad_points_and_tension(points, tension):
    try:
        forces, length = pulley_forces(points, tension)
    except InvalidInputError:
        return
    assert np.all(np.isfinite(forces)) and math.isfinite(length)


@pytest.mark.parametrize(
    "keywords",
    [{"body": "heavy"}, {"actuator": 10.0}, {"settings": {"timestep": 1e-3}}, {"clamped": "yes"}],
)
def test_monopod_names_a_wrong_argument(params, keywords):
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    with pytest.raises(InvalidInputError, match=next(iter(keywords))):
        Monopod(params, points, **keywords)
    with pytest.raises(InvalidInputError, match="params"):
        Monopod(None, points)
    with pytest.raises(InvalidInputError, match="routing points"):
        Monopod(params, points[:3])


def test_run_and_plate_arguments(params):
    from repro.takuma.sim.bullet import force_plate, force_trace

    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    with Monopod(params, points, settings=Settings(duration=0.01)) as robot:
        with pytest.raises(InvalidInputError, match="probe"):
            robot.run(probe=3)
        with pytest.raises(InvalidInputError, match="record"):
            robot.run(record="no")
    with pytest.raises(InvalidInputError, match="closed"):
        robot.run()
    with pytest.raises(InvalidInputError, match="average_over"):
        force_plate(params, points, average_over=2.0)
    with pytest.raises(InvalidInputError, match="sample_every"):
        force_trace(params, points, sample_every=0.0)
    with pytest.raises(InvalidInputError, match="settings"):
        force_plate(params, points, settings="fast")


@pytest.mark.parametrize("wire", ["points", "torques"])
def test_the_recorded_kinematics_are_pybullets(params, wire):
    """The series computed from the joint states after a run (centre of mass, its
    velocity, angular momentum, knee) against PyBullet's own link states at the last
    step (single-precision link frames: 1e-6)."""
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    with Monopod(params, points, settings=Settings(wire=wire, duration=0.05)) as robot:
        trajectory = robot.run()
        states = pybullet.getLinkStates(
            robot.robot, [2, 3, 4, 5], computeLinkVelocity=1, computeForwardKinematics=1, physicsClientId=robot.client
        )
        masses, inertias = np.array(robot.masses), np.array(robot.inertias)
    centres = np.array([(s[0][0], s[0][2]) for s in states])
    velocities = np.array([(s[6][0], s[6][2]) for s in states])
    com = masses @ centres / masses.sum()
    velocity = masses @ velocities / masses.sum()
    r, v = centres - com, velocities - velocity
    momentum = inertias @ [-s[7][1] for s in states] + masses @ (r[:, 0] * v[:, 1] - r[:, 1] * v[:, 0])
    assert np.allclose(trajectory.com[-1], com, atol=1e-9)
    assert np.allclose(trajectory.com_velocity[-1], velocity, atol=1e-6)
    assert trajectory.angular_momentum[-1] == pytest.approx(momentum, abs=1e-8)
    assert np.allclose(trajectory.knee[-1], (states[2][4][0], states[2][4][2]), atol=1e-6)
    assert np.abs(velocity).max() > 0.1  # the leg is moving: the comparison is not of zeros
