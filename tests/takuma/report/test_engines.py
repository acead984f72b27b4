"""The engines chapter's figure (repro.takuma.report.engines)."""

import pandas as pd
import pytest

from repro.common.errors import InvalidInputError
from repro.takuma.data import takuma_parameters
from repro.takuma.engines import jump_frame
from repro.takuma.report.engines import figure_engine_jumps
from repro.takuma.studies import jump_designs
from tests.test_figures import check_readable

PARAMS = takuma_parameters()


@pytest.fixture(scope="module")
def jumps():
    designs = jump_designs(PARAMS)
    return jump_frame(PARAMS, {name: designs[name] for name in ("paper, designed", "wire statics design")})


def test_one_panel_a_routing_with_both_engines_on_it(jumps):
    fig = figure_engine_jumps(jumps)
    check_readable(fig)
    assert len(fig.axes) == 2
    for ax, routing in zip(fig.axes, ("paper, designed", "wire statics design")):
        assert ax.get_title().startswith(routing)
        assert [line.get_label() for line in ax.get_lines() if not line.get_label().startswith("_")] == ["PyBullet", "MuJoCo"]
        assert "[mm]" in ax.get_xlabel()
    assert "[mm]" in fig.axes[0].get_ylabel()
    # The push each title gives is the run's.
    designed = jumps[(jumps.routing == "paper, designed") & (jumps.engine == "MuJoCo")].iloc[0]["_result"]
    assert f"MuJoCo {designed.push_angle_deg:+.1f}°" in fig.axes[0].get_title()


def test_bad_input_is_refused(jumps):
    with pytest.raises(InvalidInputError, match="frame"):
        figure_engine_jumps(pd.DataFrame({"routing": ["a"]}))
    with pytest.raises(InvalidInputError, match="engines"):
        figure_engine_jumps(jumps, engines=("ODE",))
    with pytest.raises(InvalidInputError, match="vertical_deg"):
        figure_engine_jumps(jumps, vertical_deg=-5.0)
    with pytest.raises(InvalidInputError, match="not one"):
        figure_engine_jumps(pd.concat([jumps, jumps]))
