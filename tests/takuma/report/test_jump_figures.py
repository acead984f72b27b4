"""The lean figure of the own-robot chapter (repro.takuma.report.jump_figures.figure_push_lean)."""

import numpy as np
import pytest

from repro.common.errors import InvalidInputError
from repro.takuma.report.jump_figures import TURNED, figure_push_lean

TIME = np.arange(1, 11) * 1e-3
LEAN = np.linspace(0.2, 0.9, 10)
TURNED_DEG = np.outer(np.arange(10), [1.0, 2.0, 3.0, 4.0])


def test_the_lean_is_drawn_against_the_design_and_friction_and_the_turns_below_it():
    fig = figure_push_lean(TIME, LEAN, TURNED_DEG, 0.58, 1.0)
    lean_ax, turn_ax = fig.axes
    simulated, design, friction = lean_ax.lines
    assert np.allclose(simulated.get_xdata(), TIME * 1e3) and np.allclose(simulated.get_ydata(), LEAN)
    assert design.get_ydata()[0] == 0.58 and friction.get_ydata()[0] == 1.0
    assert [line.get_label() for line in turn_ax.lines] == list(TURNED)
    assert np.allclose(turn_ax.lines[2].get_ydata(), TURNED_DEG[:, 2])


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        ((TIME[::-1], LEAN, TURNED_DEG, 0.5, 1.0), "time_s"),
        ((TIME[:1], LEAN[:1], TURNED_DEG[:1], 0.5, 1.0), "time_s"),
        ((TIME, LEAN[:-1], TURNED_DEG, 0.5, 1.0), "lean"),
        ((TIME, LEAN, TURNED_DEG[:, :3], 0.5, 1.0), "turned_deg"),
        ((TIME, LEAN, TURNED_DEG, -0.5, 1.0), "design_lean"),
        ((TIME, LEAN, TURNED_DEG, 0.5, float("nan")), "friction"),
    ],
)
def test_bad_input_is_refused_naming_it(arguments, message):
    with pytest.raises(InvalidInputError, match=message):
        figure_push_lean(*arguments)


@pytest.fixture(scope="module")
def five_joint_jump():
    """One PyBullet jump of the five-joint example leg, its routing designed for 4 N down."""
    import math

    from repro.common.datafiles import REPOSITORY
    from repro.takuma.leg.construction import design
    from repro.takuma.leg.robotfile import load_robot
    from repro.takuma.sim.bullet import simulate_jump
    from repro.takuma.sim.scene import Actuator

    robot = load_robot(REPOSITORY / "examples" / "robots" / "five_joint_leg.toml")
    points = robot.chain.points_from_k(design(robot.chain, polar=(4.0, math.pi / 2)).pulleys_k)
    leg = robot.linkage()
    return leg, points, simulate_jump(leg, points, actuator=Actuator(tension=robot.chain.tension))[1]


def test_a_five_joint_jump_is_drawn_with_every_link_and_pulley(five_joint_jump):
    from repro.takuma.report.jump_figures import figure_leg_jump_frames

    leg, points, trajectory = five_joint_jump
    fig = figure_leg_jump_frames({"five joints": trajectory}, {"five joints": points}, leg)
    ax = fig.axes[0]
    n = leg.joints
    links = [
        line
        for line in ax.lines
        if line.get_linestyle() == "-" and len(line.get_xdata()) == n + 1 and line.get_linewidth() == 2.4
    ]
    assert len(links) == 2  # the base and every link to the last joint, at firing and at the apex
    wires = [line for line in ax.lines if line.get_linewidth() == 1.2 and len(line.get_xdata()) == n + 1]
    assert len(wires) == 2  # P0…PN, through every pulley
    drawn = np.column_stack((wires[0].get_xdata(), wires[0].get_ydata())) / 1e3
    # At firing the posture is (nearly) the design's: the wire's segments keep their lengths.
    assert np.linalg.norm(np.diff(drawn, axis=0), axis=1) == pytest.approx(
        np.linalg.norm(np.diff(points, axis=0), axis=1), abs=2e-3
    )
    joints = [line for line in ax.lines if line.get_marker() == "o" and line.get_markersize() == 4 and line.get_alpha() == 1.0]
    assert len(joints) == 2 and all(len(line.get_xdata()) == n for line in joints)  # J1…JN


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"leg": "leg"}, "leg"),
        ({"trajectories": {}}, "trajectories"),
        ({"trajectories": {"a": None}}, "trajectories"),
        ({"routings": [1.0]}, "routings"),
        ({"routings": {"a": [[0.0, 0.0]]}}, "routing points"),
    ],
)
def test_the_leg_figure_refuses_bad_input_naming_it(five_joint_jump, change, message):
    from repro.takuma.report.jump_figures import figure_leg_jump_frames

    leg, points, trajectory = five_joint_jump
    arguments = {"trajectories": {"a": trajectory}, "routings": {"a": points}, "leg": leg, **change}
    with pytest.raises(InvalidInputError, match=message):
        figure_leg_jump_frames(**arguments)


def test_the_leg_figure_refuses_a_trajectory_of_another_leg(five_joint_jump):
    from repro.common.datafiles import REPOSITORY
    from repro.takuma.leg.robotfile import load_robot
    from repro.takuma.report.jump_figures import figure_leg_jump_frames

    _, points, trajectory = five_joint_jump
    other = load_robot(REPOSITORY / "examples" / "robots" / "four_joint_leg.toml").linkage()
    with pytest.raises(InvalidInputError, match="records 5 joints, the leg has 4"):
        figure_leg_jump_frames({"a": trajectory}, {}, other)
