import math

import numpy as np
import pandas as pd
import pytest

from repro.common.bullet import pybullet
from repro.common.errors import InvalidInputError
from repro.takuma.leg.body import BodyParameters, trunk_com_distance
from repro.takuma.paper.tables import printed_routings, routing_points
from repro.takuma.sim import knee_travel
from repro.takuma.sim import rig as setups
from repro.takuma.sim.bullet import LEG_JOINTS, Monopod, force_plate, simulate_jump
from repro.takuma.sim.scene import GRAVITY, Settings


@pytest.fixture(scope="module")
def designed(params):
    return knee_travel.knee_routings(params)["designed"][0]


@pytest.fixture(scope="module")
def table2_row2(params):
    row = printed_routings().iloc[1]
    return routing_points(params, row.knee, row.hip)


def test_bad_setups_are_refused():
    with pytest.raises(InvalidInputError):
        setups.Setup("bolted", "welded")
    with pytest.raises(InvalidInputError):
        setups.Setup("clamped", "glued")
    assert setups.Setup("pivoted", "gauge").name == "pivoted trunk, gauge foot"
    assert len(set(setups.SETUPS)) == len(setups.SETUPS)


def test_bad_rig_inputs_are_refused(params, designed):
    for bad in ({"release_delays": (0.0, -0.01, 0.0)}, {"release_delays": (0.0, 0.0)}, {"com_offset": math.nan},
                {"com_offset": 0.5}, {"setup": "clamped"}):  # fmt: skip
        with pytest.raises(InvalidInputError):
            setups.Rig(params, designed, **bad)


def test_a_bare_rig_is_the_monopod_bit_for_bit(params, designed):
    _, reference = simulate_jump(params, designed)
    with setups.Rig(params, designed) as rig:
        trajectory = rig.run()
    assert trajectory.com == reference.com and trajectory.knee == reference.knee


def test_the_rebuilt_body_is_the_monopod_bit_for_bit(params, designed):
    """A zero offset through the reload path: the copy of Monopod's set-up matches it."""
    body = BodyParameters()
    assert setups.trunk_com_for_offset(params, body, 0.0) == pytest.approx(trunk_com_distance(params, body))
    _, reference = simulate_jump(params, designed)
    with setups.Rig(params, designed, com_offset=0.0) as rig:
        trajectory = rig.run()
    assert trajectory.com == reference.com and trajectory.knee == reference.knee


def test_the_centre_of_mass_moves_where_asked(params, designed):
    with setups.Rig(params, designed, com_offset=0.007, settings=Settings(settle_time=0.0, duration=0.001)) as rig:
        trajectory = rig.run()
    assert trajectory.com[0][0] == pytest.approx(0.007, abs=1e-9)  # the foot is flat: Xk is world x, toe at 0


def test_the_book_mounts_are_reproduced(params, table2_row2):
    welded = setups.rig_reading(params, table2_row2, setups.Setup("clamped", "welded"))
    assert (welded.fx, welded.fy) == pytest.approx(force_plate(params, table2_row2, mount="welded"), abs=1e-6)
    assert not welded.slack and welded.final_tension == params.tension
    resting = setups.rig_reading(params, table2_row2, setups.Setup("clamped", "resting"))
    assert (resting.fx, resting.fy) == force_plate(params, table2_row2, mount="resting")


def test_a_world_a_rig_used_is_clean_when_reused(params, designed):
    for setup in setups.SETUPS:
        with setups.Rig(params, designed, setup=setup, settings=Settings(settle_time=0.01, duration=0.01)) as rig:
            rig.run(probe=rig.rig_force)
            client = rig.client
        with Monopod(params, designed) as robot:
            assert robot.client == client  # the pool hands back the world closed last
            assert pybullet.getNumBodies(physicsClientId=client) == 2  # the ground and this robot
            assert pybullet.getNumConstraints(physicsClientId=client) == 0
    _, reference = simulate_jump(params, designed)
    with Monopod(params, designed) as robot:
        assert robot.run().com == reference.com


@pytest.mark.parametrize("foot", ["welded", "toe-pinned", "gauge", "resting"])
@pytest.mark.parametrize("height", [0.0, 0.05])
def test_a_free_robot_on_the_rig_weighs_its_weight(params, designed, foot, height):
    """Boards on, no tension, trunk free, standing on the rig or hanging from it: the
    rig carries the whole weight, whichever sign PyBullet gives the constraint's force
    (with the centre of mass over the toe the standing robot tips, slowly: hence the
    short settling where the weld does not hold it)."""
    if height and foot in ("gauge", "resting"):
        return  # nothing to hang from
    settle = 0.05 if foot != "welded" and not height else 0.3
    settings = Settings(settle_time=settle, duration=0.001, start_height=height)
    with setups.Rig(params, designed, setup=setups.Setup("free", foot), settings=settings) as rig:
        trajectory = rig.run(probe=rig.rig_force)
        weight = rig.total_mass * GRAVITY
    fx, fz = trajectory.ground_force[0]
    # The boards are stiff motors, not rigid: the robot still sways by a few mN.
    assert fz == pytest.approx(weight, rel=5e-3)
    assert abs(fx) < 2e-2 * weight


def test_the_gauge_only_pushes_the_toe_back(params, table2_row2):
    settings = Settings(duration=0.01)
    with setups.Rig(params, table2_row2, setup=setups.Setup("clamped", "gauge"), settings=settings) as rig:
        rig.run(probe=rig.rig_force)
        wall = rig.bodies[0]
        contacts = pybullet.getContactPoints(rig.robot, wall, physicsClientId=rig.client)
        normals = [c[7] for c in contacts]
        frictions = [c[10] for c in contacts] + [c[12] for c in contacts]
    # Contact normals point from the wall onto the robot: towards the heel (−x).
    assert all(n[0] < -0.99 for n in normals)
    assert all(abs(f) < 1e-12 for f in frictions)


def test_a_board_held_on_holds_its_joint(params, designed):
    with setups.Rig(params, designed, release_delays=(0.0, 0.02, 0.0)) as rig:
        angles = []
        rig.run(probe=lambda: (angles.append([pybullet.getJointState(rig.robot, j, physicsClientId=rig.client)[0]
                                              for j in LEG_JOINTS]), (0.0, 0.0))[1])  # fmt: skip
        initial = rig.initial[3:]
    angles = np.array(angles)
    assert np.abs(angles[:19, 1] - initial[1]).max() < 1e-3  # the knee's board on for 20 ms
    assert np.abs(angles[25:40, 1] - initial[1]).max() > 1e-2  # then the knee moves
    assert np.abs(angles[10:19, 2] - initial[2]).max() > 1e-3  # the ankle moved meanwhile
    with pytest.raises(InvalidInputError):
        with setups.Rig(params, designed, release_delays=(0.0, 0.02, 0.0)) as rig:
            rig.run(record=False)


def test_scores_are_rms_over_routings():
    table = pd.DataFrame(
        {
            "setup": ["a", "a", "b", "b"],
            "fy": [-1.0, -3.0, -2.0, -2.0],
            "paper_fy_n": [-2.0, -2.0, -2.0, -2.0],
            "wire_fy_n": [-1.0, -3.0, -1.0, -1.0],
            "measured_fy_n": [-1.0, -1.0, -2.0, -2.0],
            "slack": [False, True, False, False],
        }
    )
    scores = setups.setup_scores(table).set_index("setup")
    assert scores.loc["a", "rms_vs_eq2_n"] == pytest.approx(1.0)
    assert scores.loc["a", "rms_vs_wire_n"] == 0.0
    assert scores.loc["a", "rms_vs_measured_n"] == pytest.approx(math.sqrt(2.0))
    assert scores.loc["b", "rms_vs_eq2_n"] == 0.0
    assert list(scores.never_slack) == [1, 2]
    with pytest.raises(InvalidInputError):
        setups.setup_scores(table.drop(columns="slack"))


def test_setup_table_tares_each_setup_once(params, table2_row2):
    setup = setups.Setup("clamped", "welded")
    table = setups.setup_table(params, [setup], serial=True, cache_dir=None, progress=False)
    assert len(table) == len(printed_routings())
    direct = setups.rig_reading(params, table2_row2, setup)
    # The zero run of the first routing tares them all: its 1e-12 N of tension pulls
    # along other directions, which the solver turns into differences of ~1e-5 N.
    assert table.iloc[1].fy == pytest.approx(direct.fy, abs=1e-4)
    assert np.abs(table.fy - table.wire_fy_n).max() < 1e-3
    with pytest.raises(InvalidInputError):
        setups.setup_table(params, [], serial=True, cache_dir=None, progress=False)
    with pytest.raises(InvalidInputError):
        setups.rig_reading(params, table2_row2, setup, average_over=5.0)


def test_the_trace_ends_at_the_reading(params, table2_row2):
    setup = setups.Setup("pivoted", "welded")
    times, push = setups.rig_trace(params, table2_row2, setup)
    reading = setups.rig_reading(params, table2_row2, setup)
    assert times[-1] == pytest.approx(1.0)
    assert push[-200:, 1].mean() == pytest.approx(reading.fy, abs=1e-12)
