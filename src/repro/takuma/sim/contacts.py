"""Step-by-step records of a PyBullet run of the monopod, beyond its trajectory: where
the sole touches the ground and how hard, and the six coordinates, every step
(:func:`stepwise_run`), and the share of the normal load the heel carries
(:func:`heel_share`).  The chapter *Designing a routing for your own leg* separates
contact, slip and posture with them.
"""

from __future__ import annotations

from repro.common.bullet import pybullet
from repro.common.errors import InvalidInputError
from repro.common.validate import describe
from repro.takuma.leg.body import BodyParameters, heel_length
from repro.takuma.leg.model import MonopodParameters
from repro.takuma.sim.bullet import Monopod
from repro.takuma.sim.scene import Actuator, Settings, Trajectory


def stepwise_run(params: MonopodParameters, routing_points, *, body: BodyParameters | None = None,
                 actuator: Actuator | None = None, clamped: bool = False,
                 settings: Settings | None = None) -> tuple[Trajectory, list, float]:  # fmt: skip
    """The run of :meth:`repro.takuma.sim.bullet.Monopod.run` (arguments as
    :class:`~repro.takuma.sim.bullet.Monopod`) with the ground's force on the robot in
    its ``ground_force``, and every step's record: (contacts, coordinates), the contacts
    of the robot with the ground as (world x m, normal force N) and the six coordinates
    (x, z, pitch, hip, knee, ankle).  Reading changes nothing: the run is the one
    without the records.  Returns (trajectory, records, the robot's total mass in kg)."""
    with Monopod(params, routing_points, body=body, actuator=actuator, clamped=clamped, settings=settings) as rig:
        records = []

        def probe():
            contacts = pybullet.getContactPoints(rig.robot, rig.ground, physicsClientId=rig.client)
            joints = pybullet.getJointStates(rig.robot, range(6), physicsClientId=rig.client)
            records.append(([(c[5][0], c[9]) for c in contacts], [j[0] for j in joints]))
            return rig.ground_force()

        return rig.run(probe=probe), records, rig.total_mass


def heel_share(records, params: MonopodParameters) -> float:
    """The share (%) of the normal load that the heel carries over ``records`` (of
    :func:`stepwise_run`): the contacts behind the middle of the sole, which runs from
    the toe at x = 0 back :func:`~repro.takuma.leg.body.heel_length`."""
    heel_line = -heel_length(params) / 2.0
    if not isinstance(records, list) or not records:
        raise InvalidInputError(f"records must be a non-empty list of stepwise_run, got {describe(records)}")
    try:
        forces = [(float(x), float(f)) for contacts, _ in records for x, f in contacts]
    except (TypeError, ValueError):
        raise InvalidInputError("records must hold (contacts, coordinates) pairs, the contacts (x, force) pairs") from None
    total = sum(f for _, f in forces)
    if not total > 0:
        raise InvalidInputError("the records hold no normal load: no contact pressed on the ground")
    return 100.0 * sum(f for x, f in forces if x < heel_line) / total
