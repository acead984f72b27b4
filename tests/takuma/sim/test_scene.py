"""What a simulated monopod is, engine apart (repro.takuma.sim.scene): the words for a
jump's lean and spin, and the sole's turn from the recorded frames."""

import math

import numpy as np
import pytest

from repro.common.errors import InvalidInputError
from repro.takuma.sim.scene import Trajectory, push_side, sole_turn_deg, spin_sense


def test_the_signs_of_push_and_spin_in_words():
    assert push_side(3.0) == "towards the toe" and push_side(-0.1) == "towards the heel" and push_side(0.0) == "towards the heel"
    assert spin_sense(10.0) == "the trunk pitching backwards" and spin_sense(-10.0) == "the trunk pitching forwards"
    with pytest.raises(InvalidInputError, match="push_angle_deg"):
        push_side(float("nan"))
    with pytest.raises(InvalidInputError, match="spin_deg_s"):
        spin_sense("fast")


def frame(heel_up_deg: float):
    """A stick figure whose ankle is 0.05 m behind the toe, the sole turned heel-up by ``heel_up_deg``."""
    turn = math.radians(heel_up_deg)
    toe = (0.0, 0.0)
    ankle = (-0.05 * math.cos(turn), 0.05 * math.sin(turn))
    return ((0.0, 0.3), (0.0, 0.2), (0.0, 0.1), ankle, toe)


def test_the_sole_turn_is_heel_up_from_the_first_frame():
    trajectory = Trajectory(frames=[frame(0.0), frame(10.0), frame(-5.0)])
    # The ankle rising above the toe (the heel lifting) turns the sole +.
    assert sole_turn_deg(trajectory) == pytest.approx([0.0, 10.0, -5.0])
    assert sole_turn_deg(Trajectory(frames=[frame(20.0), frame(20.0)])) == pytest.approx([0.0, 0.0])
    with pytest.raises(InvalidInputError, match="no stick-figure frame"):
        sole_turn_deg(Trajectory())
    with pytest.raises(InvalidInputError, match="trajectory"):
        sole_turn_deg(np.zeros((2, 5, 2)))
