"""Step-by-step records of a PyBullet run (repro.takuma.sim.contacts)."""

import pytest

from repro.common.errors import InvalidInputError
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.body import heel_length
from repro.takuma.sim.bullet import Monopod
from repro.takuma.sim.contacts import heel_share, stepwise_run
from repro.takuma.sim.scene import Settings
from repro.takuma.studies import jump_designs

PARAMS = takuma_parameters()
POINTS = jump_designs(PARAMS)["wire statics design"]


def test_the_records_read_the_run_without_changing_it():
    settings = Settings(duration=0.05)
    run, records, mass = stepwise_run(PARAMS, POINTS, settings=settings)
    with Monopod(PARAMS, POINTS, settings=settings) as robot:
        plain = robot.run(probe=robot.ground_force)
        assert mass == robot.total_mass
    assert run.com == plain.com and run.ground_force == plain.ground_force
    assert len(records) == len(plain.ground_force)  # one record a reading of the ground's force
    contacts, coordinates = records[-1]
    assert len(coordinates) == 6 and all(force >= 0 for _, force in contacts)
    # The toe stands at x = 0 on the sole at firing: the first records touch there, none ahead of it.
    assert max(x for x, _ in records[0][0]) == pytest.approx(0.0, abs=2e-3)


def test_the_heel_share_is_the_load_behind_the_middle_of_the_sole():
    behind = -0.75 * heel_length(PARAMS)
    records = [([(behind, 1.0), (0.0, 2.0)], [0.0] * 6), ([(0.0, 1.0)], [0.0] * 6), ([], [0.0] * 6)]
    assert heel_share(records, PARAMS) == pytest.approx(25.0)
    assert heel_share([([(-0.4 * heel_length(PARAMS), 1.0)], [])], PARAMS) == 0.0  # ahead of the middle: the toe's
    for records, match in (([], "records"), ("steps", "records"), ([([(0.0, 0.0)], [])], "no normal load"),
                           ([("x", [])], "records")):  # fmt: skip
        with pytest.raises(InvalidInputError, match=match):
            heel_share(records, PARAMS)
    with pytest.raises(InvalidInputError, match="params"):
        stepwise_run("monopod", POINTS)
