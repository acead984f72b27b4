"""Legs of N = 2…5 joints in both engines (repro.takuma.sim.bullet and repro.takuma.sim.mujoco
on a repro.takuma.leg.linkage.Linkage): the example robots' designed routings lift off, and the
welded force plate reads the force the wire statics predicts; the monopod's path is the one of
before N was general, to the last bit."""

import math

import pytest

from repro.common.datafiles import REPOSITORY
from repro.common.errors import InvalidInputError
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.body import BodyParameters
from repro.takuma.leg.chain import forward_force
from repro.takuma.leg.construction import design
from repro.takuma.leg.robotfile import load_robot
from repro.takuma.paper.tables import routing_points
from repro.takuma.sim import bullet, mujoco
from repro.takuma.sim.scene import BRACED_PLATE_ITERATIONS, Actuator, Settings

ROBOTS = REPOSITORY / "examples" / "robots"

#: Each example robot with the vertical push (F N, ξ = π/2) its routing is designed for.
LEGS = {2: ("two_joint_leg.toml", 5.0), 3: ("long_leg.toml", 4.0), 4: ("four_joint_leg.toml", 4.0),
        5: ("five_joint_leg.toml", 4.0)}  # fmt: skip

#: The welded plate's tolerance, relative to the design's force: MuJoCo's soft weld and
#: contact (time constant two steps) let the clamped leg give way by about 1e-5 rad, and
#: PyBullet's iterative solver stops short of the exact constraint forces; the readings of
#: the examples lie within 0.15 % of the statics (the worst, MuJoCo's pinned two-joint toe),
#: where a routing off by one pulley's millimetre moves the force by several per cent.
PLATE_TOLERANCE = 0.01

#: Short runs keep the suite fast: a jump's apex comes within 0.2 s of firing, and the welded
#: plate's reading is steady after a few tens of milliseconds.
JUMP = {"pybullet": Settings(duration=0.3), "mujoco": Settings(duration=0.3, timestep=2.5e-4, frame_every=40)}
PLATE = {"pybullet": Settings(duration=0.15), "mujoco": Settings(duration=0.15)}
ENGINES = {"pybullet": bullet, "mujoco": mujoco}


@pytest.fixture(scope="module")
def legs():
    """For each N: the robot's leg, its designed routing's points P0…PN (Σ0) and the statics' toe force."""
    built = {}
    for n, (name, force) in LEGS.items():
        robot = load_robot(ROBOTS / name)
        routing = design(robot.chain, polar=(force, math.pi / 2), statics="wire")
        static = forward_force(robot.chain, routing.points, "wire")
        assert robot.chain.joints == n
        built[n] = (robot.linkage(), routing.points, (static.fx, static.fy))
    return built


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("n", LEGS)
def test_the_designed_routing_of_every_example_leg_lifts_off(legs, n, engine):
    leg, points, _ = legs[n]
    metrics, trajectory = ENGINES[engine].simulate_jump(leg, points, actuator=Actuator(tension=leg.tension),
                                                        settings=JUMP[engine])  # fmt: skip
    assert metrics.lifted_off and metrics.apex_rise_m > 0.01
    # A push, not a whip of the foot's light links: lift-off after 20 ms, a spin of a hop.
    assert metrics.liftoff_time_s > 0.02 and abs(metrics.spin_deg_s) < 1000
    assert len(trajectory.frames[0]) == n + 2  # the joint chain and the toe


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("n", LEGS)
def test_the_welded_plate_reads_the_static_design_of_every_example_leg(legs, n, engine):
    leg, points, static = legs[n]
    settings = PLATE[engine]
    if engine == "pybullet" and n >= 4:
        settings = Settings(duration=settings.duration, solver_iterations=BRACED_PLATE_ITERATIONS)
    fx, fy = ENGINES[engine].force_plate(leg, points, actuator=Actuator(tension=leg.tension), settings=settings,
                                         average_over=0.05)  # fmt: skip
    assert math.hypot(fx - static[0], fy - static[1]) < PLATE_TOLERANCE * math.hypot(*static)


@pytest.mark.parametrize("engine", ENGINES)
def test_the_resting_plate_stands_a_leg_of_four_joints(legs, engine):
    """The resting mount runs for N ≠ 3 too; held by contact alone the foot reads the design's
    push within 10 % here (9 % and 7 %: the foot's corners share the load, see the chapter on
    your own leg), not to the welded plate's tolerance."""
    leg, points, static = legs[4]
    settings = Settings(duration=0.3) if engine == "pybullet" else Settings(duration=0.3, timestep=2.5e-4)
    fx, fy = ENGINES[engine].force_plate(leg, points, mount="resting", actuator=Actuator(tension=leg.tension),
                                         settings=settings, average_over=0.1)  # fmt: skip
    assert math.hypot(fx - static[0], fy - static[1]) < 0.1 * math.hypot(*static)


def test_a_leg_is_its_own_body_and_takes_its_number_of_points(legs):
    leg, points, _ = legs[4]
    with pytest.raises(InvalidInputError, match="a Linkage carries its own mass properties"):
        bullet.simulate_jump(leg, points, body=BodyParameters())
    with pytest.raises(InvalidInputError, match=r"routing points must have shape \(5, 2\)"):
        mujoco.simulate_jump(leg, points[:4])


#: The paper's monopod on one routing, as the code before N was general simulated it (1 ms and
#: 0.3 s PyBullet; 0.25 ms and 0.15 s MuJoCo): the metrics and the welded plate, bit for bit.
MONOPOD_ROUTING = ((0.01, 0.09), (-0.02, 0.2))
MONOPOD_BEFORE = {
    "points": (0.018000000000000002, 0.02385062436002719, 12.038389720169242, 232.72799396339363),
    "torques": (0.018000000000000002, 0.023850624360028105, 12.038389720168798, 232.72799396338385),
    "plate": (1.4746151242279886, -1.7684483232243906),
    "mujoco": (0.0185, 0.022237335981143164, 9.246458817415993, 219.93887136817088),
    "mujoco plate": (1.4746280760224832, -1.76837687794339),
}


def _key_metrics(metrics):
    return (metrics.liftoff_time_s, metrics.apex_rise_m, metrics.push_angle_deg, metrics.spin_deg_s)


def test_the_monopod_jumps_and_reads_the_plate_as_before_legs_were_general():
    params = takuma_parameters()
    points = routing_points(params, *MONOPOD_ROUTING)
    for wire in ("points", "torques"):
        metrics, _ = bullet.simulate_jump(params, points, settings=Settings(wire=wire, duration=0.3))
        assert _key_metrics(metrics) == MONOPOD_BEFORE[wire]
    assert bullet.force_plate(params, points, settings=Settings(duration=0.3)) == MONOPOD_BEFORE["plate"]
    metrics, _ = mujoco.simulate_jump(params, points, settings=Settings(timestep=2.5e-4, duration=0.15, frame_every=40))
    assert _key_metrics(metrics) == MONOPOD_BEFORE["mujoco"]
    assert mujoco.force_plate(params, points, settings=Settings(duration=0.3)) == MONOPOD_BEFORE["mujoco plate"]
