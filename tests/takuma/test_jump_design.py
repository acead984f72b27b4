"""The jump design (repro.takuma.jump_design): the refinement meets its tolerance, reports a
request it cannot meet as not met within its bound, never steps past a refused direction,
and simulates the routing as the robot file states it."""

import math
from collections import Counter

import pytest

from repro.common.datafiles import REPOSITORY
from repro.common.errors import InfeasibleDesignError, InvalidInputError
from repro.takuma import jump_design as jd
from repro.takuma.leg.chain import forward_force
from repro.takuma.leg.robotfile import load_robot
from repro.takuma.sim.scene import NO_LIFTOFF, JumpMetrics

ROBOT = load_robot(REPOSITORY / "examples" / "robots" / "long_leg.toml")
#: A request the construction builds on the long leg over a range of directions (58°–73° at 4 N).
REQUEST = (4.0, math.radians(66.0))


def metrics(push_deg: float) -> JumpMetrics:
    return JumpMetrics(True, 0.02, 0.05, 0.0, float(push_deg), 0.0, 10.0, 0.0)


def leaning(lean_deg: float, gain: float = 1.0):
    """A stand-in engine whose jump pushes ``gain`` times the push of the routing's static force
    (wire statics), leaned by ``lean_deg``."""
    calls = []

    def simulate(points):
        wrench = forward_force(ROBOT.chain, points, "wire")
        calls.append(points)
        return metrics(gain * jd.requested_push_deg((wrench.fx, wrench.fy)) + lean_deg)

    return simulate, calls


def test_the_request_s_push_is_ninety_degrees_less_xi_towards_the_toe():
    assert jd.requested_push_deg((0.0, -4.0)) == 0.0
    assert math.isclose(jd.requested_push_deg((-2.0 * math.cos(math.pi / 3), -2.0 * math.sin(math.pi / 3))), 30.0)
    assert jd.requested_push_deg((1.0, -1.0)) < 0  # the toe pushing forwards: the ground pushes back, towards the heel


def test_a_leaning_jump_is_pre_compensated_to_within_the_tolerance():
    simulate, calls = leaning(-2.6, 0.9)  # 24° asked for: 19° from the static design
    result = jd.design_for_jump(ROBOT, REQUEST, simulate=simulate)
    assert math.isclose(result.requested_push_deg, 24.0)
    assert math.isclose(result.static_push_deg, 19.0)
    assert result.met and abs(result.refined_push_deg - 24.0) <= jd.TOLERANCE_DEG
    # The designed direction leans the other way: 5° less ξ (the first step's), the size kept.
    assert result.designed_for[0] == 4.0 and math.degrees(REQUEST[1] - result.designed_for[1]) == pytest.approx(5.0)
    # That step lands within the tolerance (23.5°), and the search stops there.
    assert result.simulations == len(calls) == 2
    assert [t.push_deg for t in result.trials if t.push_deg is not None][-1] == result.refined_push_deg
    again = jd.design_for_jump(ROBOT, REQUEST, simulate=leaning(-2.6, 0.9)[0])
    assert again.trials == result.trials  # deterministic


def test_a_static_design_that_already_jumps_right_is_returned_after_one_jump():
    result = jd.design_for_jump(ROBOT, REQUEST, simulate=leaning(-1.0)[0])
    assert result.met and result.simulations == 1 and result.refined is result.static


def test_a_request_it_cannot_meet_is_reported_as_not_met_within_the_bound():
    bound = 2 * len(jd.MAGNITUDE_FACTORS)
    result = jd.design_for_jump(ROBOT, REQUEST, simulate=lambda points: metrics(60.0), max_simulations=bound)
    assert not result.met
    assert 1 < result.simulations <= bound
    assert result.refined_push_deg == 60.0 and abs(result.refined_push_deg - result.requested_push_deg) > jd.TOLERANCE_DEG
    # Every size of MAGNITUDE_FACTORS was tried (the construction refuses some of them), none with
    # more than its share of the jumps.
    assert sorted({t.magnitude for t in result.trials}) == sorted(4.0 * f for f in jd.MAGNITUDE_FACTORS)
    sized = Counter(t.magnitude for t in result.trials if t.push_deg is not None and t.free is None)
    assert max(sized.values()) <= 2


def test_where_direction_and_size_cannot_meet_it_the_free_distance_is_searched():
    """A stand-in engine whose push follows where P1 sits on t1 (the free distance s1 =
    |P1 − P0|, 0.6° per mm), which the construction's own choices, at every direction and size
    the refinement tries, move too little: the free-distance stage meets it, and the reported
    routing is the one it found."""
    start = float(jd.design(ROBOT.chain, polar=REQUEST).free[0])

    def simulate(points):
        return metrics(60.0 - 600.0 * (math.dist(points[1], points[0]) - start))

    result = jd.design_for_jump(ROBOT, REQUEST, simulate=simulate)
    assert result.met and abs(result.refined_push_deg - result.requested_push_deg) <= jd.TOLERANCE_DEG
    assert result.trials[-1].free == tuple(result.refined.free) and result.refined.free[0] != start
    assert result.simulations <= jd.MAX_SIMULATIONS
    # Free distances the caller fixes are held.
    held = jd.design_for_jump(ROBOT, REQUEST, simulate=simulate, free=[start])
    assert not held.met and all(t.free is None for t in held.trials)


def test_a_static_design_that_does_not_lift_off_is_refused():
    with pytest.raises(InfeasibleDesignError, match="does not lift off"):
        jd.design_for_jump(ROBOT, REQUEST, simulate=lambda points: NO_LIFTOFF)


def test_the_direction_search_never_steps_past_a_refused_direction():
    # From 90° with the push 9° towards the heel the secant asks for 81°; 83° was refused on the way.
    assert jd._next_direction([(90.0, -9.0)], [83.0], 90.0, -9.0) == pytest.approx(86.5)
    assert jd._next_direction([(90.0, -9.0)], [], 90.0, -9.0) == pytest.approx(81.0)
    # A refused try goes halfway back to the last one that jumped; a sign change is bracketed.
    assert jd._next_direction([(90.0, -9.0)], [81.0], 81.0, None) == pytest.approx(85.5)
    assert 84.0 < jd._next_direction([(84.0, 4.0), (86.0, -4.0)], [], 86.0, -4.0) < 86.0


def shifting(offset_deg: float, deg_per_m: float):
    """A stand-in engine whose push is the request's 24° plus ``offset_deg``, whatever the routing,
    and ``deg_per_m`` more per metre the trunk's centre of mass moves forwards."""
    shifts = []

    def simulate(points, com_shift: float = 0.0):
        shifts.append(com_shift)
        return metrics(24.0 + offset_deg + deg_per_m * com_shift)

    return simulate, shifts


def test_the_trunk_s_centre_of_mass_is_moved_only_when_allowed_and_reported():
    simulate, shifts = shifting(5.0, 500.0)  # met with the centre of mass 10 mm back (towards the heel)
    held = jd.design_for_jump(ROBOT, REQUEST, simulate=simulate)
    assert not held.met and held.com_shift == 0.0 and held.base_com is None and set(shifts) == {0.0}
    moved = jd.design_for_jump(ROBOT, REQUEST, simulate=simulate, com_range=0.02)
    assert moved.met and abs(moved.refined_push_deg - 24.0) <= jd.TOLERANCE_DEG
    assert abs(moved.com_shift) <= 0.02 and moved.com_shift == pytest.approx(-0.01, abs=jd.TOLERANCE_DEG / 500.0)
    x, y = ROBOT.linkage().coms[0]
    assert moved.base_com == pytest.approx((x + moved.com_shift, y))
    assert moved.trials[-1].com_shift == moved.com_shift and moved.simulations <= jd.MAX_SIMULATIONS
    # The routing is the best one of direction and size: only the centre of mass moved.
    assert moved.designed_for == held.designed_for


def test_the_centre_of_mass_stays_within_its_range_and_a_miss_is_reported():
    simulate, shifts = shifting(5.0, 100.0)  # would need 50 mm
    result = jd.design_for_jump(ROBOT, REQUEST, simulate=simulate, com_range=0.02, max_simulations=12)
    assert not result.met and max(map(abs, shifts)) <= 0.02 and result.simulations <= 12
    assert result.com_shift == pytest.approx(-0.02) and result.refined_push_deg == pytest.approx(27.0)


def test_a_moved_centre_of_mass_is_the_file_s_with_links_0_com_stated():
    moved = jd.with_base_com_shift(ROBOT, -0.01)
    before, after = ROBOT.linkage(), moved.linkage()
    assert after.coms[0] == pytest.approx((before.coms[0][0] - 0.01, before.coms[0][1]))
    assert after.coms[1:] == before.coms[1:] and after.masses == before.masses


def test_the_two_joint_leg_s_vertical_jump_is_met_with_the_trunk_s_centre_of_mass_moved():
    robot = load_robot(REPOSITORY / "examples" / "robots" / "two_joint_leg.toml")
    held = jd.design_for_jump(robot, (5.0, math.pi / 2))
    assert not held.met  # direction and size alone do not do (the construction refuses other sizes)
    result = jd.design_for_jump(robot, (5.0, math.pi / 2), com_range=0.02)
    assert result.met and result.com_shift != 0.0 and abs(result.com_shift) <= 0.02
    rerun = jd.jump_simulator(jd.with_base_com_shift(robot, result.com_shift))(
        robot.chain.points_from_k(result.refined.pulleys_k))
    assert rerun.push_angle_deg == result.refined_push_deg


def test_the_long_leg_s_vertical_jump_is_refined_in_pybullet_and_reruns_as_reported():
    result = jd.design_for_jump(ROBOT, (4.0, math.pi / 2))
    assert abs(result.static_push_deg) > jd.TOLERANCE_DEG  # the static design leans towards the heel
    assert result.met and abs(result.refined_push_deg) <= jd.TOLERANCE_DEG
    assert result.simulations <= jd.MAX_SIMULATIONS
    rerun = jd.jump_simulator(ROBOT)(ROBOT.chain.points_from_k(result.refined.pulleys_k.tolist()))
    assert rerun.push_angle_deg == result.refined_push_deg


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: jd.design_for_jump("robot", REQUEST), "robot must be a Robot"),
        (lambda: jd.design_for_jump(ROBOT, REQUEST, simulate=len, engine="ode"), "engine must be one of"),
        (lambda: jd.design_for_jump(ROBOT, (0.0, 1.0), simulate=len), "F must lie"),
        (lambda: jd.design_for_jump(ROBOT, (1.0,), simulate=len), "polar"),
        (lambda: jd.design_for_jump(ROBOT, REQUEST, simulate=len, tolerance_deg=0.0), "tolerance_deg"),
        (lambda: jd.design_for_jump(ROBOT, REQUEST, simulate=len, max_simulations=0), "max_simulations"),
        (lambda: jd.design_for_jump(ROBOT, REQUEST, simulate=len, magnitudes=(1.25, 1.0)), "magnitudes must start"),
        (lambda: jd.design_for_jump(ROBOT, REQUEST, simulate=3), "simulate must be"),
        (lambda: jd.design_for_jump(ROBOT, REQUEST, simulate=len), "simulate must return JumpMetrics"),
        (lambda: jd.requested_push_deg((0.0, 0.0)), "no push angle"),
        (lambda: jd.requested_push_deg("x"), "force"),
        (lambda: jd.jump_simulator(None), "robot must be a Robot"),
        (lambda: jd.jump_simulator(ROBOT, engine="ode"), "engine must be one of"),
        *[(lambda bad=bad: jd.design_for_jump(ROBOT, REQUEST, simulate=len, com_range=bad), "com_range")
          for bad in (0.0, -0.01, jd.MAX_COM_RANGE * 2, float("nan"), "x")],
        (lambda: jd.with_base_com_shift("robot", 0.01), "robot must be a Robot"),
        *[(lambda bad=bad: jd.with_base_com_shift(ROBOT, bad), "shift") for bad in (jd.MAX_COM_RANGE * 2, float("inf"), None)],
    ],
)
def test_bad_input_is_refused_naming_it(call, message):
    with pytest.raises(InvalidInputError, match=message):
        call()
