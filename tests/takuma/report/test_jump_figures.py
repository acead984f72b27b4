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
