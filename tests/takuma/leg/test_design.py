import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from repro.common.errors import InfeasibleDesignError, InvalidInputError, NoTangentError, PulleyOffLinkError, ReproError
from repro.common.geometry import signed_distance
from repro.takuma.leg.design import construct, construct_from_p2, wire_ends
from repro.takuma.leg.statics import forward_force, moment_arms

forces = st.tuples(st.floats(-1.5, 1.5), st.floats(-9.5, -1.0))  # the range of the paper's Tables 1–3


@pytest.mark.parametrize("statics", ["paper", "wire"])
@given(force=forces, s=st.floats(0.02, 0.2))
def test_construction_returns_the_requested_force(params, statics, force, s):
    try:
        design = construct(params, force, statics=statics, p1_along_t1=s, margin=np.inf)
    except (InfeasibleDesignError, NoTangentError):
        return  # no admissible construction for this P1: reported, never returned
    wrench = forward_force(design.points, design.theta, params.lengths, design.tension, statics)
    assert abs(wrench.fx - force[0]) < 1e-9 and abs(wrench.fy - force[1]) < 1e-9
    assert abs(wrench.moment) < 1e-9


def _assert_tangent_lines_touch_their_circles(params, design):
    for line, joint, arm in zip((design.t1, design.t2, design.t3), design.joints, design.arms):
        assert np.isclose(abs(signed_distance(joint, line.point, line.direction)), abs(arm), atol=1e-12)
    assert np.allclose(moment_arms(design.points, design.joints), design.arms, atol=1e-9)
    p0, p3 = wire_ends(params, design.theta)
    assert np.allclose(design.points[0], p0) and np.allclose(design.points[3], p3)


# The tangents are the same construction wherever P1 sits along t1: the free distance is
# drawn here (200 examples); the default choice of P1 (a search over that distance, 70
# times as long per design) is exercised by the second test on fewer examples.
@pytest.mark.parametrize("statics", ["paper", "wire"])
@given(force=forces, s=st.floats(0.02, 0.2))
def test_tangent_lines_touch_their_circles(params, statics, force, s):
    try:
        design = construct(params, force, statics=statics, p1_along_t1=s, margin=np.inf)
    except (InfeasibleDesignError, NoTangentError):
        return  # reported, never returned
    _assert_tangent_lines_touch_their_circles(params, design)


@pytest.mark.parametrize("statics", ["paper", "wire"])
@settings(max_examples=20)
@given(force=forces)
def test_tangent_lines_touch_their_circles_at_the_default_p1(params, statics, force):
    try:
        design = construct(params, force, statics=statics, margin=np.inf)
    except (InfeasibleDesignError, NoTangentError):
        return  # reported, never returned
    _assert_tangent_lines_touch_their_circles(params, design)


def test_default_design_of_the_jump_stays_on_the_links(params):
    design = construct(params, (0.0, -6.8))
    assert np.allclose(moment_arms(design.points, design.joints), design.arms)


def test_variant_6_2_agrees_with_6_1(params):
    first = construct(params, (0.0, -6.8))
    s = float((first.points[2] - first.points[3]) @ first.t3.direction)
    second = construct_from_p2(params, (0.0, -6.8), p2_along_t3=s)
    assert np.allclose(first.points, second.points, atol=1e-9)


def test_p0_inside_its_circle(params):
    with pytest.raises(NoTangentError, match="P0 lies inside the circle"):
        construct(params, (0.0, -60.0))


def test_pulley_off_its_link(params):
    with pytest.raises(PulleyOffLinkError, match="from the thigh"):
        construct(params, (0.0, -6.8), p1_along_t1=0.3)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"force": (np.nan, -6.8)}, "force"),
        ({"force": (0.0, np.inf)}, "force"),
        ({"force": (0.0,)}, "force"),
        ({"force": (0.0, -6.8), "tension": 0.0}, "tension"),
        ({"force": (0.0, -6.8), "tension": -10.0}, "tension"),
        ({"force": (0.0, -6.8), "statics": "magic"}, "statics"),
        ({"force": (0.0, -6.8), "p1_along_t1": -0.1}, "P1 along its line must be positive"),
        ({"force": (0.0, -6.8), "p1_along_t1": np.nan}, "p1_along_t1"),
        ({"force": (0.0, -6.8), "theta": (1.0, np.nan, 2.0)}, "theta"),
    ],
)
def test_bad_input_is_named(params, kwargs, message):
    force = kwargs.pop("force")
    with pytest.raises(InvalidInputError, match=message):
        construct(params, force, **kwargs)


def test_upward_force_is_infeasible_not_nan(params):
    with pytest.raises(ReproError):
        construct(params, (0.0, 3.0))
