"""The construction on N joints (repro.takuma.leg.chain): agreement with the monopod's
construction, the forward model returning every feasible request, and the
feasibility errors a builder needs."""

import math
import tomllib
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from repro.common.errors import InvalidInputError, PulleyOffLinkError, SingularConfigurationError
from repro.common.plotting import small_texts
from repro.takuma.leg import statics as monopod_statics
from repro.takuma.leg.chain import (
    Chain,
    NoRoutingError,
    SlackWireError,
    WireThroughLinkError,
    force_from_polar,
    forward_force,
    moment_arms,
    required_arms,
    wire_length_rate,
)
from repro.takuma.leg.construction import check_feasible, design
from repro.takuma.leg.design import construct
from repro.takuma.leg.drawing import plot_designs
from repro.takuma.leg.model import joint_positions, toe_jacobian
from repro.takuma.leg.robotfile import robot_from_dict
from repro.takuma.paper.monopod import monopod_toml

REQUESTS = [(0.0, -6.5), (0.0, -6.8), (0.0, -8.4), (0.25, -5.8), (0.3, -5.5), (0.4, -7.1), (0.5, -7.0), (0.8, -4.4)]


@pytest.fixture(scope="module")
def monopod():
    return robot_from_dict(tomllib.loads(monopod_toml()), "monopod").chain


def test_kinematics_are_the_monopods(monopod, params):
    theta = np.array(params.jump_posture)
    assert np.allclose(monopod.joint_positions(), joint_positions(theta, params.lengths)[:3], atol=1e-15)
    assert np.allclose(monopod.toe_jacobian(), toe_jacobian(theta, params.lengths), atol=1e-15)


@pytest.mark.parametrize("statics", ["paper", "wire"])
@pytest.mark.parametrize("force", REQUESTS)
def test_n3_agrees_with_the_monopods_construction(monopod, params, statics, force):
    old = construct(params, force, statics=statics, margin=math.inf)
    s = float((old.points[1] - old.points[0]) @ old.t1.direction)
    same_choice = design(monopod, force, statics=statics, free=[s], check=False)
    assert np.allclose(same_choice.points, old.points, rtol=0, atol=1e-12)
    assert np.allclose(same_choice.arms, old.arms, rtol=0, atol=1e-15)
    default = design(monopod, force, statics=statics, check=False)
    # The same criterion (the larger pulley gap) and the same refinement (Brent's, to 0.1 µm):
    # the two defaults agree to rounding (1.9e-11 m at most over the monopod's requests).
    assert np.allclose(default.points, old.points, rtol=0, atol=1e-9)


def test_polar_request_is_eq4(monopod, params):
    """(F, ξ) enters as Takuma Eq. (4): the wire arms equal K Jᵀ R (cos ξ, sin ξ)."""
    arms = required_arms(monopod, force_from_polar(6.8, 1.2), "wire")
    assert np.allclose(arms, monopod_statics.eq4_rhs(params.jump_posture, params.lengths, 6.8, 1.2, 10.0), atol=1e-15)
    a = design(monopod, polar=(6.8, math.pi / 2), statics="paper", check=False)
    b = design(monopod, (0.0, -6.8), statics="paper", check=False)
    assert np.allclose(a.points, b.points, atol=1e-12)


def _chain(n, lengths, posture, p0, pn):
    return Chain(tuple(lengths[: n + 1]), tuple(posture[:n]), tuple(p0), tuple(pn), (1.0,) * (n - 1), 10.0,
                 wire_in_link_plane=False)  # fmt: skip


@settings(max_examples=30, deadline=None)
@given(
    n=st.integers(2, 5),
    lengths=st.lists(st.floats(0.03, 0.15), min_size=6, max_size=6),
    posture=st.lists(st.floats(-1.5, 1.5), min_size=5, max_size=5),
    p0=st.tuples(st.floats(-0.1, 0.3), st.floats(-0.1, 0.3)),
    pn=st.tuples(st.floats(-0.08, 0.02), st.floats(-0.05, 0.05)),
    force=st.tuples(st.floats(-6, 6), st.floats(-6, 6)),
    statics=st.sampled_from(["paper", "wire"]),
)
def test_every_feasible_request_is_returned_by_the_forward_model(n, lengths, posture, p0, pn, force, statics):
    chain = _chain(n, lengths, posture, p0, pn)
    try:
        result = design(chain, force, statics=statics, check=False)
    except (NoRoutingError, SingularConfigurationError):
        return  # no routing meets it, or no toe force is determined there: refused, never returned
    wrench = forward_force(chain, result.points, statics)
    assert abs(wrench.fx - force[0]) <= 1e-9 and abs(wrench.fy - force[1]) <= 1e-9
    assert abs(wrench.moment) <= 1e-9 and wrench.unbalanced <= 1e-9
    assert np.allclose(moment_arms(result.points, result.joints), result.arms, rtol=0, atol=1e-9)


@settings(max_examples=40, deadline=None)
@given(fx=st.floats(-4, 4), fy=st.floats(-12, 4), tension=st.floats(2, 50), statics=st.sampled_from(["paper", "wire"]))
def test_every_feasible_monopod_request_is_returned(monopod, fx, fy, tension, statics):
    try:
        result = design(monopod, (fx, fy), statics=statics, tension=tension, check=False)
    except NoRoutingError:
        return
    wrench = forward_force(monopod, result.points, statics, tension)
    assert abs(wrench.fx - fx) <= 1e-9 and abs(wrench.fy - fy) <= 1e-9 and abs(wrench.moment) <= 1e-9


def test_the_property_test_sees_feasible_requests_of_every_size():
    """Guard against a property test that only ever meets refusals."""
    rng = np.random.default_rng(0)
    met = set()
    for _ in range(400):
        n = int(rng.integers(2, 6))
        chain = _chain(n, rng.uniform(0.03, 0.15, 6), rng.uniform(-1.5, 1.5, 5), rng.uniform(-0.1, 0.3, 2),
                       (rng.uniform(-0.08, 0.02), rng.uniform(-0.05, 0.05)))  # fmt: skip
        try:
            design(chain, tuple(rng.uniform(-6, 6, 2)), statics="paper", check=False)
        except NoRoutingError:
            continue
        met.add(n)
        if met == {2, 3, 4, 5}:
            break  # each size met once is all the guard asks
    assert met == {2, 3, 4, 5}


def test_free_parameters_count_and_choice(monopod):
    four = Chain((0.13, 0.1, 0.1, 0.05, 0.03), (1.0, -1.0, 0.5, 1.6), (-0.04, 0.3), (-0.05, 0.0), (1.0, 1.0, 1.0), 10.0,
                 wire_in_link_plane=False)  # fmt: skip
    with pytest.raises(InvalidInputError, match="2 free distance"):
        design(four, (0.0, -3.0), free=[0.05, 0.05, 0.05], check=False)
    default = design(four, (0.0, -3.0), statics="wire", check=False)
    assert default.free.shape == (2,)
    chosen = design(four, (0.0, -3.0), statics="wire", free=list(default.free), check=False)
    assert np.allclose(chosen.points, default.points, atol=1e-12)
    with pytest.raises(InvalidInputError, match="not both"):
        design(monopod, (0.0, -3.0), polar=(3.0, 1.0))


# ---------------------------------------------------------------- feasibility errors


def test_pulley_beyond_its_bracket(monopod):
    # Every pulley that fails is named, with the reaches that would do.
    pattern = r"P1 53\.7 mm from the axis of the thigh \(reach 50\.0 mm\), P2 53\.7 mm .* reaches P1 53\.7 mm, P2 53\.7 mm"
    with pytest.raises(NoRoutingError, match=pattern):
        design(monopod, (0.0, -1.0), statics="paper")
    result = design(monopod, (0.0, -1.0), statics="paper", check=False)
    with pytest.raises(PulleyOffLinkError, match=r"P1 would sit 53\.7 mm from the axis of the thigh.*reach of 50\.0 mm"):
        check_feasible(result)


def test_wire_through_a_link(monopod):
    in_plane = replace(monopod, wire_in_link_plane=True)
    result = design(monopod, (0.25, -5.8), statics="paper")  # beside the links: buildable
    with pytest.raises(WireThroughLinkError, match="crosses another link's axis"):
        check_feasible(replace(result, chain=in_plane))


def test_wire_through_a_joint(monopod):
    result = design(monopod, (0.0, -6.8), statics="paper")
    closest = min(abs(result.arms))
    assert closest < 0.004  # ρ2 = 3.0 mm: the segment P1P2 passes the knee that close
    with pytest.raises(NoRoutingError, match="passes a joint closer than its radius 4.0 mm"):
        design(replace(monopod, joint_radius=0.004), (0.0, -6.8), statics="paper")


def test_slack_wire():
    # A chain found by a seeded search: the moment arms of Takuma Eq. (2) make a wire that lengthens as the leg extends.
    chain = Chain((0.0646, 0.0417, 0.1189, 0.1081), (0.3195, -1.3979, -0.2116), (0.1741, -0.0375), (-0.0414, -0.0780),
                  (1.0, 1.0), 10.0, wire_in_link_plane=False)  # fmt: skip
    force = (-4.18, -2.84)
    result = design(chain, force, statics="paper", check=False)
    assert wire_length_rate(chain, result.points, result.force) > 0
    with pytest.raises(SlackWireError, match="would lengthen"):
        design(chain, force, statics="paper")
    # The first-principles statics cannot make one: the wire does the work the toe does.
    wire = design(chain, force, statics="wire", check=False)
    assert wire_length_rate(chain, wire.points, wire.force) < 0


def test_request_no_routing_can_meet(monopod):
    with pytest.raises(NoRoutingError, match=r"no routing of the construction .* meets the request.*no tangent construction"):
        design(monopod, (-5.0, -8.66), statics="paper")
    with pytest.raises(NoRoutingError, match="beyond 1000 mm"):
        design(monopod, (0.0, -300.0), tension=1.0, statics="paper")
    with pytest.raises(NoRoutingError, match=r"no routing at the given free distances.*free distances that do: "):
        design(monopod, (0.0, -2.0), free=[0.25], statics="paper")


def test_chain_input_is_checked():
    with pytest.raises(InvalidInputError, match="number of joints"):
        Chain((0.1, 0.1), (0.0,), (0, 0), (0, 0), (), 10.0)
    with pytest.raises(InvalidInputError, match="posture"):
        Chain((0.1, 0.1, 0.1), (0.0,), (0, 0), (0, 0), (0.05,), 10.0)
    with pytest.raises(InvalidInputError, match="tension"):
        Chain((0.1, 0.1, 0.1), (0.0, 0.0), (0, 0), (0, 0), (0.05,), 0.0)


def test_drawings(monopod):
    fig = plot_designs(
        {"paper": design(monopod, (0.0, -6.8), statics="paper"), "wire": design(monopod, (0.0, -6.8), statics="wire")}
    )
    assert len([ax for ax in fig.axes if ax.get_visible()]) == 2
    assert not small_texts(fig)
