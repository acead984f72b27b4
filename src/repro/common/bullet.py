"""What the PyBullet models of both papers share: PyBullet itself, imported
without the build banner it writes to stderr on import (the banner would break
the command line's one-line errors and add a line of stderr to every notebook
cell that imports it; every module imports PyBullet from here), the loading of a
URDF given as text, and the base of a world that a model builds and closes.
"""

import os
import sys
import tempfile


def _import_quietly():
    sys.stderr.flush()
    saved = os.dup(2)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        import pybullet as module
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)
    return module


pybullet = _import_quietly()


def load_urdf(text: str, client: int) -> int:
    """Load a URDF given as text into ``client`` as a fixed-base body and return its id.

    ``URDF_USE_INERTIA_FROM_FILE``: without it PyBullet recomputes the inertias
    from the collision shapes and ignores the file's.
    """

    with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as handle:
        handle.write(text)
        path = handle.name
    try:
        return pybullet.loadURDF(path, useFixedBase=True, flags=pybullet.URDF_USE_INERTIA_FROM_FILE, physicsClientId=client)
    finally:
        os.unlink(path)


def configure(client: int, timestep: float, solver_iterations: int, gravity_z: float) -> None:
    """Fixed time step (s), solver iterations and gravity (m/s², along world z) of a
    world; overlapping pairs are sorted so that a run repeats bit for bit."""
    pybullet.setPhysicsEngineParameter(
        fixedTimeStep=timestep,
        numSolverIterations=solver_iterations,
        deterministicOverlappingPairs=1,
        physicsClientId=client,
    )
    pybullet.setGravity(0, 0, gravity_z, physicsClientId=client)


def free_link(body: int, link: int, client: int, friction: float) -> None:
    """Give a link of ``body`` no velocity damping, no joint-speed clamp, no
    restitution and the contact friction coefficient ``friction``.

    Two calls, because PyBullet 3.2.7 silently drops ``lateralFriction`` when it is
    given in one ``changeDynamics`` call with ``linearDamping``, ``angularDamping`` or
    ``maxJointVelocity`` (bullet3 issue #3314; the link then keeps its default 0.5).
    Bullet multiplies the coefficients of the two bodies in contact, so a caller
    that wants the pair to have ``friction`` gives the other body 1.0.
    """
    pybullet.changeDynamics(body, link, linearDamping=0.0, angularDamping=0.0, maxJointVelocity=1000.0,
                            physicsClientId=client)  # fmt: skip
    pybullet.changeDynamics(body, link, lateralFriction=friction, restitution=0.0, physicsClientId=client)
    if pybullet.getDynamicsInfo(body, link, physicsClientId=client)[1] != friction:
        raise RuntimeError(f"PyBullet did not set the friction of link {link} to {friction}")


class World:
    """Base of a simulated model: a context manager that :meth:`close` s its PyBullet
    client on exit, however the ``with`` block ends."""

    client: int | None = None

    def close(self) -> None:
        """Release the client (subclasses say how: disconnect, or return it to a pool)."""
        raise NotImplementedError

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()
