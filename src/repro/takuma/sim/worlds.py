"""The pool of PyBullet worlds of the monopod's simulations (:mod:`repro.takuma.sim.bullet`
and the rig of :mod:`repro.takuma.sim.rig` built on it): a world is taken, holding only
the ground (:func:`take_world`), and handed back when its robot is closed
(:func:`return_world`), so that a sweep of short jumps does not pay for a connection
each.
"""

from __future__ import annotations

from repro.common.bullet import pybullet

#: Idle PyBullet clients of this process, reused by the next :class:`~repro.takuma.sim.bullet.Monopod`:
#: connecting costs about 30 ms here, more than a jump of a sweep, and
#: ``resetSimulation`` under 1 ms.  A world taken from here is reset first, which
#: removes every body, constraint and saved state and restores every engine
#: parameter (such as ``contactERP``, which :func:`repro.common.bullet.configure`
#: does not set and a user may have changed): the tests check that a run in a reused
#: world is bit for bit the run in a fresh one, whatever was done to it before.
_IDLE_WORLDS: list[int] = []
_MAX_IDLE_WORLDS = 2


def take_world() -> tuple[int, int]:
    """A world holding nothing but the ground: an idle one, reset, or a new one; the
    client and the ground's body."""
    client = None
    while _IDLE_WORLDS and client is None:
        client = _IDLE_WORLDS.pop()
        try:
            pybullet.resetSimulation(physicsClientId=client)
        except pybullet.error:
            client = None  # its connection is gone: try the next, or connect
    if client is None:
        client = pybullet.connect(pybullet.DIRECT)
    plane = pybullet.createCollisionShape(pybullet.GEOM_PLANE, physicsClientId=client)
    return client, pybullet.createMultiBody(0, plane, physicsClientId=client)


def return_world(client: int) -> None:
    """Hand the world ``client`` (from :func:`take_world`, its bodies no longer used) back
    for the next :class:`~repro.takuma.sim.bullet.Monopod`, or disconnect it when enough are idle."""
    if len(_IDLE_WORLDS) < _MAX_IDLE_WORLDS:
        _IDLE_WORLDS.append(client)
    else:
        pybullet.disconnect(client)
