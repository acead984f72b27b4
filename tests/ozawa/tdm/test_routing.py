"""A designed Jacobian as a routing (repro.ozawa.tdm.routing): sides, radii, sheaths and the
series property of Ozawa's Example 5.1 and Ozawa Eq. (62)."""

import json

import numpy as np
import pytest

from repro.cli import main
from repro.common.errors import InvalidInputError
from repro.common.plotting import small_texts
from repro.ozawa.tdm.design import design_tdm
from repro.ozawa.tdm.routing import SHEATH_COLOUR, plot_routing, route


def test_a_designed_row():
    routing = route([-1.976, 1.255, 0.721], base_radius=0.004)
    (tendon,) = routing.tendons
    assert tendon.sides == ("+", "-", "-")  # τ = −Jᵀ f: a negative entry turns its joint positively
    assert np.allclose(tendon.radii, [0.007904, 0.00502, 0.002884], rtol=0, atol=1e-15)
    assert tendon.sheath == () and tendon.inner_sheaths == () and tendon.anchor_link == 3
    assert routing.series == "TSTM" and routing.drivable_from_base and routing.series_transmission


@pytest.mark.parametrize(
    "matrix, series",
    [
        ([[1, 1, 0, 0, 0], [0, 0, 0, 1, -1]], "STM"),
        ([[1, 1, 0, 0], [0, -1, 1, 0], [-1, 1, 1, 0]], "CSTM"),
        ([[1, 1, 0, 0], [1, -1, 1, 0], [-1, 1, 1, 0]], "TSTM"),
        ([[1, 1, 0, 1], [-1, 1, 1, 0]], "none"),
    ],
)
def test_example_5_1(matrix, series):
    """Ozawa's Example 5.1 (Ozawa Eq. (30)): J1 STM, J2 CSTM, J3 TSTM, J4 none."""
    routing = route(matrix)
    assert routing.series == series
    assert routing.series_transmission == (series in ("TSTM", "CSTM"))


def test_sheaths_of_eq_62():
    """Ozawa Eq. (62): the second and third tendons skip the first joint, so with the actuators
    at the base they need a sheath over it (the paper's own remark)."""
    r = 0.004
    matrix = [[2 * r, 0, 0, 0], [0, 2 * r, 0, 0], [0, r, r, r], [-r, -2 * r, -r, -r]]
    routing = route(matrix, base_radius=1.0)
    assert [t.sheath for t in routing.tendons] == [(), (1,), (1,), ()]
    assert [t.anchor_link for t in routing.tendons] == [1, 2, 4, 4]
    assert routing.series == "CSTM" and not routing.drivable_from_base


def test_a_gap_inside_a_row_needs_an_inner_sheath():
    (first, second) = route([[1, 1, 0, 1], [-1, 1, 1, 0]]).tendons
    assert first.inner_sheaths == (3,) and not first.series_row
    assert second.inner_sheaths == () and second.series_row


def test_the_procedures_design_is_routed():
    jacobian = design_tdm([{"T": [[1, 0, 0], [1, 1, 0], [1, 1, 1]], "tendons": 4}], seed=3)
    routing = route(jacobian)
    assert routing.series == "TSTM"
    assert all(t.sheath == () for t in routing.tendons)


def test_bad_input():
    with pytest.raises(InvalidInputError, match="acts on no joint"):
        route([[1, 0], [0, 0]])
    with pytest.raises(InvalidInputError, match="base radius"):
        route([1, 2], base_radius=0.0)
    with pytest.raises(InvalidInputError, match="ragged"):
        route([[1, 2], [1]])


def test_schematic():
    fig = plot_routing(route([[1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 1, 1], [-1, -2, -1, -1]]))
    assert len(fig.axes) == 2 and fig.axes[1].get_legend() is not None and not small_texts(fig)
    assert fig.axes[0].get_title() == "CSTM; largest pulley radius 10.0 mm"


def _sheaths(ax) -> list[tuple[float, float, float]]:
    """The sheaths drawn on ``ax`` as (x from, x to, y)."""
    return [(*line.get_xdata(), line.get_ydata()[0]) for line in ax.lines if line.get_color() == SHEATH_COLOUR]


def test_the_schematic_draws_the_routing_it_is_given():
    """Side from the sign (τ = −Jᵀf), a sheath from the base for a tendon that starts past
    joint 1, one on the axis for a gap, the anchor after the last joint, passive rows dashed."""
    fig = plot_routing(route([[-1, 0, 0], [0, 1, 0], [1, 0, 1]]), active=2)
    ax = fig.axes[0]
    tracks = [line for line in ax.lines if line.get_linewidth() == 1.4]
    assert [line.get_linestyle() for line in tracks] == ["-", "-", "--"]
    first, second, third = ([float(v) for v in line.get_ydata()] for line in tracks)
    assert first[1] > 0 and tracks[0].get_xdata()[-1] == pytest.approx(1.45)  # above q1, anchored on link 1
    assert second[2] < 0 and list(tracks[1].get_xdata()[:3]) == pytest.approx([0.3, 1, 2])
    assert third[2] == 0.0 and third[3] < 0  # on the axis of q2, below q3
    assert _sheaths(ax) == [pytest.approx((0.35, 1.4, second[0])), pytest.approx((1.6, 2.4, 0.0))]
    names = [text.get_text() for text in ax.texts if text.get_text()[0] in "ap"]
    assert names == ["a1", "a2", "p3"]


def test_schematic_bad_input():
    routing = route([[1, 1], [1, -1]])
    with pytest.raises(InvalidInputError, match="active"):
        plot_routing(routing, active=3)
    with pytest.raises(InvalidInputError, match="springs"):
        plot_routing(routing, springs=[1.0])


def test_cli(capsys):
    assert main(["route", "--jacobian", "[-1.976, 1.255, 0.721]", "--base-radius", "0.004", "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    assert payload["series_property"] == "TSTM"
    assert payload["tendons"][0]["sides"] == ["+", "-", "-"]
    assert main(["route", "--jacobian", "[[0, 1], [1, 1]]"]) == 0
    out = capsys.readouterr().out
    assert "sheath from the base over [1]" in out
    assert main(["route", "--jacobian", "[[0, 0]]"]) == 2
    assert "acts on no joint" in capsys.readouterr().err


def test_the_routing_table_lists_every_tendon_with_its_pulleys():
    from repro.ozawa.fingers.model import gripper_designs
    from repro.ozawa.tdm.routing import route, routing_frame

    finger = gripper_designs()["a"]
    jacobian = np.vstack((finger.active, finger.passive))
    routing = route(jacobian)
    frame = routing_frame(routing, len(finger.active))
    assert list(frame.tendon) == [f"{'a' if k <= len(finger.active) else 'p'}{k}" for k in range(1, len(jacobian) + 1)]
    for row, entries, tendon in zip(frame.itertuples(index=False), jacobian, routing.tendons):
        cells = row[1 : 1 + jacobian.shape[1]]
        # A joint the tendon crosses has its side and pulley radius in mm; one it does not, a dash.
        assert [cell == "–" for cell in cells] == [entry == 0 for entry in entries]
        assert [cell for cell in cells if cell != "–"] == [f"{s} {r * 1e3:.1f}" for s, r in zip(tendon.sides, tendon.radii) if s]
        assert row[-1] == tendon.anchor_link and row[-2] == (", ".join(map(str, tendon.sheath)) or "none")
    with pytest.raises(InvalidInputError, match="routing"):
        routing_frame(jacobian, 2)
    with pytest.raises(InvalidInputError, match="active"):
        routing_frame(routing, len(jacobian) + 1)
