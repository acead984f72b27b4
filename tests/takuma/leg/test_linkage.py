"""The simulated leg of N joints (repro.takuma.leg.linkage): the monopod's linkage is the
monopod's body, its URDF the one of before N was general; the defaults, the ground's
clearance, and every bad input refused naming it."""

import hashlib
import math

import numpy as np
import pytest

from repro.common.errors import InvalidInputError
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.body import BodyParameters, link_coms, monopod_linkage, pulley_locals, trunk_com_distance, urdf
from repro.takuma.leg.linkage import DEFAULT_LIMIT_MARGIN, JOINT_LIMITS, Linkage, build, linkage_urdf
from repro.takuma.paper.tables import routing_points
from repro.takuma.sim.scene import leg_of

PARAMS = takuma_parameters()

#: A leg of two joints whose base states its centre of mass, so that only the argument under test fails.
SHORT = ((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 0.05, (0.1, 0.1, 0.1))
STATED = {"coms": [(0.0, -0.05), None, None]}

#: SHA-1 of the monopod's URDF (default body, planar base) as repro.takuma.leg.body.urdf wrote
#: it before the linkage existed: the simulated robot is the same to the printed digit.
MONOPOD_URDF_SHA1 = "4bae7885544706fac171845cdaa264497d4a0f53"


def test_the_monopods_linkage_is_its_body_to_the_last_bit():
    body = BodyParameters()
    leg = monopod_linkage(PARAMS, body)
    coms = link_coms(PARAMS, trunk_com_distance(PARAMS, body))
    assert leg.coms == tuple(tuple(c) for c in coms.tolist())
    assert leg.masses == tuple(body.masses.tolist()) and leg.limits == JOINT_LIMITS
    points = routing_points(PARAMS, (0.01, 0.09), (-0.02, 0.2))
    assert np.array_equal(leg.points_on_links(points), pulley_locals(PARAMS, points, PARAMS.jump_posture))
    assert leg_of(PARAMS) == leg and leg_of(leg) is leg
    assert urdf(PARAMS, body) == linkage_urdf(leg)


def test_the_monopods_urdf_is_the_one_of_before():
    text = urdf(PARAMS, BodyParameters())
    assert hashlib.sha1(text.encode()).hexdigest() == MONOPOD_URDF_SHA1


def test_defaults_of_a_leg_of_two_joints():
    leg = build((0.12, 0.16, 0.04), (0.8, 1.6), 10.0, 0.06, (0.07, 0.02, 0.008), link_width=0.012)
    assert leg.coms[1] == (0.0, -0.08) and leg.coms[2] == (0.0, -0.04 + 0.03)
    assert leg.inertias[1] == 0.02 * (0.16**2 + 0.012**2) / 12.0 and leg.inertias[2] == 0.008 * (0.06**2 + 0.012**2) / 12.0
    assert leg.limits == tuple((a - DEFAULT_LIMIT_MARGIN, a + DEFAULT_LIMIT_MARGIN) for a in (0.8, 1.6))
    # The base's centre of mass puts the whole body's over the toe: x_k of the centre of mass is 0.
    phi = np.concatenate(([0.0], np.cumsum(leg.posture)))
    origins = [np.zeros(2), np.array([0.0, -0.12])]
    origins.append(origins[1] + 0.16 * np.array([math.sin(phi[1]), -math.cos(phi[1])]))
    toe = origins[2] + 0.04 * np.array([math.sin(phi[2]), -math.cos(phi[2])])
    rot = [np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]]) for a in phi]
    com = sum(m * (o + r @ c) for m, o, r, c in zip(leg.masses, origins, rot, map(np.array, leg.coms))) / sum(leg.masses)
    foot_x = np.array([math.sin(phi[2]), -math.cos(phi[2])])
    assert abs((com - toe) @ foot_x) < 1e-12
    assert np.allclose(leg.toe(), toe, atol=1e-15)


def test_a_bar_below_the_ground_is_measured():
    """The four-joint example: its foot's bar, tilted 0.5 rad from the flat toe link, clears the
    ground by 1.0 mm at 12 mm width and dips 0.4 mm into it at 20 mm."""
    four = ((0.15, 0.13, 0.12, 0.05, 0.03), (1.0, -1.0, 1.8, 0.5), 12.0, 0.02, (0.09, 0.018, 0.014, 0.008, 0.004))
    narrow, wide = (build(*four, link_width=width).ground_clearance() for width in (0.012, 0.02))
    assert narrow[0] > 0.0009 and -0.0005 < wide[0] < -0.0003 and narrow[1] == wide[1] == 3


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: build((0.1, 0.1), (0.5,), 10.0, 0.05, (0.1, 0.1)), "posture must hold 2 to 12 joint angles"),
        (lambda: build((0.1, 0.1, "a"), (0.5, 1.0), 10.0, 0.05, (0.1, 0.1, 0.1)), "lengths"),
        (lambda: build((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 0.05, (0.1, 0.1)), "masses"),
        (lambda: build((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 0.05, (0.1, -0.1, 0.1)), "masses"),
        (lambda: build((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 2.0, (0.1, 0.1, 0.1)), "heel"),
        (lambda: build((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 0.05, (0.1, 0.1, 0.1), coms=[None]), "coms and inertias"),
        (lambda: build((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 0.05, (0.1,) * 3, coms=[None, (0, math.nan), None]), "coms[1]"),
        (lambda: build((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 0.05, (0.1,) * 3, inertias=[None, None, 0.0]), "inertias[2]"),
        (lambda: build((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 0.05, (0.1,) * 3, limits=[(0, 1)]), "limits"),
        (lambda: build(*SHORT, limits=[(0, 1), (2, 3)], **STATED), "the jumping posture's θ2 = 1 rad lies outside joint 2's"),
        (lambda: build(*SHORT, limits=[(1, 0), (0, 3)], **STATED), "low < high"),
        (lambda: build(*SHORT[:2], 60.0, *SHORT[3:], **STATED), "tension"),
        (lambda: build(*SHORT, friction=-1.0, **STATED), "friction"),
        (lambda: build(*SHORT, sole_thickness=0.0, **STATED), "sole_thickness"),
        (lambda: build((0.1, 0.1, 0.1), (0.5, 1.0), 10.0, 0.05, (1e-6, 0.1, 0.1)), "no centre of mass on the base's axis"),
        (lambda: Linkage((0.1,), (), 10.0, 0.05, (), (), (), ()), "lengths must be a tuple of 3 to 13"),
        (lambda: linkage_urdf(PARAMS), "leg must be a Linkage"),
        (lambda: linkage_urdf(monopod_linkage(PARAMS, BodyParameters()), planar_base=1), "planar_base"),
        (lambda: monopod_linkage(PARAMS, None), "body must be BodyParameters"),
        (lambda: monopod_linkage(None, BodyParameters()), "params must be MonopodParameters"),
        (lambda: leg_of("monopod"), "params must be a MonopodParameters"),
        (lambda: leg_of(monopod_linkage(PARAMS, BodyParameters()), BodyParameters()), "carries its own mass properties"),
    ],
)
def test_bad_input_is_refused_naming_it(call, message):
    with pytest.raises(InvalidInputError, match=message.replace("(", r"\(").replace("[", r"\[")):
        call()
