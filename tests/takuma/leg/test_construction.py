"""The construction's search over its whole space (repro.takuma.leg.construction): the
request shapes the former default refused although a routing existed, the buildable
minimum segment, requests in the world frame, and every returned design yielding its
request."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from repro.common.errors import InvalidInputError, SingularConfigurationError
from repro.takuma.leg.chain import Chain, NoRoutingError, ShortSegmentError, forward_force
from repro.takuma.leg.construction import AWAY, MIN_BUILDABLE_SEGMENT, check_feasible, design


def _segments(result):
    return np.hypot(*np.diff(result.points, axis=0).T)


def _assert_meets(chain, result, force_k, statics="wire"):
    wrench = forward_force(chain, result.points, statics)
    assert abs(wrench.fx - force_k[0]) <= 1e-9 and abs(wrench.fy - force_k[1]) <= 1e-9
    assert abs(wrench.moment) <= 1e-9 and wrench.unbalanced <= 1e-9
    assert np.all(result.gaps() <= np.array(chain.reaches) + 1e-12)
    assert _segments(result).min() >= MIN_BUILDABLE_SEGMENT - 1e-12


#: A three-joint leg whose only buildable routings leave P3 away from circle C3: the
#: construction that takes every line towards its tangent point refused it (at 3e30149,
#: chain.design: "P1 would sit 72.2 mm from the axis of the link1"), and no free distance
#: could select the other orientation.
AWAY_CHAIN = Chain((0.06, 0.102, 0.064, 0.077), (0.94, 0.27, -1.28), (0.009, 0.099), (-0.034, 0.0), (0.05, 0.05), 10.0,
                   wire_in_link_plane=False)  # fmt: skip
AWAY_FORCE = (-4.08, -3.98)


def test_a_routing_that_needs_the_other_tangent_orientation_is_found():
    result = design(AWAY_CHAIN, AWAY_FORCE)
    assert AWAY in result.orientations
    _assert_meets(AWAY_CHAIN, result, AWAY_FORCE)


#: A three-joint leg whose shortest-gap routing has a 2.4 mm segment (pulleys that touch).
SHORT_CHAIN = Chain((0.068, 0.048, 0.074, 0.102), (-1.2, -0.55, -0.63), (-0.02, 0.146), (-0.002, 0.0), (0.05, 0.05), 10.0,
                    wire_in_link_plane=False)  # fmt: skip
SHORT_FORCE = (4.16, -0.59)


def test_segments_shorter_than_the_buildable_minimum_need_an_explicit_minimum():
    default = design(SHORT_CHAIN, SHORT_FORCE)
    assert _segments(default).min() >= MIN_BUILDABLE_SEGMENT - 1e-12
    allowed = design(SHORT_CHAIN, SHORT_FORCE, min_segment=1e-3)
    assert _segments(allowed).min() < MIN_BUILDABLE_SEGMENT
    assert allowed.gaps().max() < default.gaps().max()  # the shorter segment buys nearer pulleys
    with pytest.raises(ShortSegmentError, match="under the buildable minimum of 5.00 mm"):
        check_feasible(allowed)
    check_feasible(allowed, min_segment=1e-3)


def test_a_request_in_the_world_frame_is_the_same_request_in_the_link_frame():
    world = (0.5, -3.0)
    link = AWAY_CHAIN.foot_rotation().T @ np.array(world)
    a = design(AWAY_CHAIN, world, frame="world", check=False)
    b = design(AWAY_CHAIN, tuple(link), check=False)
    assert np.array_equal(a.points, b.points)
    assert np.allclose(AWAY_CHAIN.foot_rotation() @ a.force, world, rtol=0, atol=1e-15)


def test_a_refusal_says_no_routing_meets_it_and_offers_a_smaller_force():
    refused = r"no routing of the construction \(every tangent orientation.*of the force, "
    with pytest.raises(NoRoutingError, match=refused) as full:
        design(AWAY_CHAIN, (-40.8, -39.8))
    # Without the alternatives, the same refusal up to them.
    with pytest.raises(NoRoutingError) as short:
        design(AWAY_CHAIN, (-40.8, -39.8), alternatives=False)
    assert "of the force" not in str(short.value) and str(full.value).startswith(str(short.value) + "; ")
    with pytest.raises(InvalidInputError, match="alternatives must be True or False"):
        design(AWAY_CHAIN, (-4.0, -3.0), alternatives="no")


def _chain(n, lengths, posture, p0, pn):
    return Chain(tuple(lengths[: n + 1]), tuple(posture[:n]), tuple(p0), tuple(pn), (0.05,) * (n - 1), 10.0,
                 wire_in_link_plane=False)  # fmt: skip


@settings(max_examples=20, deadline=None)
@given(
    n=st.integers(2, 4),
    lengths=st.lists(st.floats(0.04, 0.15), min_size=5, max_size=5),
    posture=st.lists(st.floats(-1.3, 1.3), min_size=4, max_size=4),
    p0=st.tuples(st.floats(-0.06, 0.2), st.floats(-0.06, 0.2)),
    pn=st.tuples(st.floats(-0.05, 0.0), st.floats(-0.02, 0.02)),
    force=st.tuples(st.floats(-5, 5), st.floats(-5, 5)),
    frame=st.sampled_from(["link", "world"]),
)
def test_every_returned_design_yields_the_requested_force(n, lengths, posture, p0, pn, force, frame):
    chain = _chain(n, lengths, posture, p0, pn)
    try:
        result = design(chain, force, frame=frame)
    except (NoRoutingError, SingularConfigurationError):
        return
    force_k = force if frame == "link" else chain.foot_rotation().T @ np.array(force)
    _assert_meets(chain, result, force_k)
    assert math.isclose(result.objective, result.gaps().max(), rel_tol=0, abs_tol=1e-15)


#: Legs of four and five joints that the former default refused (at 3e30149, chain.design:
#: "P1 would sit 139.4 mm from the axis of the link1" for the four; "P2 would sit 51.8 mm from
#: the axis of the link2" for the five, whose P1 the greedy rule placed) although routings within
#: reach exist.
FORMER_REFUSALS = {
    4: (
        Chain((0.12, 0.053, 0.111, 0.072, 0.065), (-0.04, -0.17, -0.14, -0.99), (0.087, 0.175), (-0.05, -0.017),
              (0.05, 0.05, 0.05), 10.0, wire_in_link_plane=False),
        (0.86, -1.81),
    ),
    5: (
        Chain((0.13458769766748999, 0.0892879313244348, 0.071680723012427, 0.07360402227754148, 0.048471899332014054,
               0.06414561376014763), (-0.5951238038080382, -0.8502803070281608, -1.1360291420396473, -0.08894817627246598,
               -0.7425700591456419), (0.13208033288196586, 0.17985721832875998), (-0.03635076501382048, 0.0028899316310614237),
              (0.05, 0.05, 0.05, 0.05), 10.0, wire_in_link_plane=False),
        (0.06725664844764534, -4.248914612629655),
    ),
}  # fmt: skip


@pytest.mark.parametrize("joints", [4, 5])
def test_requests_the_former_default_refused_are_met(joints):
    chain, force = FORMER_REFUSALS[joints]
    result = design(chain, force)
    _assert_meets(chain, result, force)
