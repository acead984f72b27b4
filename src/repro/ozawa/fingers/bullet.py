"""PyBullet models of Ozawa's fingers (§VI): the three-joint grippers and the index finger.

The finger is a fixed-base chain of box phalanges.  Tendons are not turned into
joint torques: every step, each tendon's tension follows from its length (an
active tendon is the actuator's servo in series with the tendon, a passive one a
unilateral spring), and is applied as forces at the joint pulleys it passes.

Joint pulleys (Ozawa's ``P̄``): a tendon whose Jacobian entry at joint k is
``J_ik`` runs in the groove of a pulley of radius ``|J_ik|`` on the joint axis
and leaves it along the distal phalanx, on the side that the entry's sign says
(a positive entry: the side that lengthens when the joint bends positively).
Its tension pulls the distal phalanx at that groove point back along the
phalanx, and the proximal phalanx with the opposite force at the same point
(the pulley's reaction through its axle).  The moment about the joint is then
``−J_ik f`` at every posture, the constant Jacobian of the paper: that is what a
grooved pulley (or a tendon kept in a curved channel on the concave side) does;
a bare pin would make the arm change with the angle.  The forces cancel on every
joint but k, so the generalised forces are ``−Jᵀ f`` (tests check both).

Torsion springs are joint springs ``−K_s q`` and a small viscous damping
``−c q̇`` (not in the paper; it only lets the finger come to rest) acts at every
joint; both are applied as joint torques.  Gravity is off: the quasi-static model
and the paper's figures have none.

Conventions: the finger lies along +x at q = 0; flexion joints turn about +z
(positive = bending towards +y, the palm side); the index finger's joint 1
(MP abduction) turns about +y, before the MP flexion joint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from repro.common.bullet import World, configure, free_link, load_urdf, pybullet
from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_VALUE, as_angles, as_array, as_bounded, as_vector, describe
from repro.ozawa.fingers.model import MIN_TENSION, Finger
from repro.ozawa.fingers.scene import (
    HOLD_TIME,
    MAX_DURATION,
    MAX_START_TIME,
    MAX_STEPS,
    OBSTACLE_FRICTION,
    RAMP_TIME,
    Body,
    Cylinder,
    Settings,
    ramp,
)
from repro.ozawa.fingers.studies import MAX_ANGLE_DEG, MAX_TIP_FORCE, check_finger, check_min_tension


def urdf(body: Body, flexion_only: bool = True) -> str:
    """URDF of the finger: ``flexion_only`` gives the gripper (three flexion joints);
    otherwise a massless-looking abduction link comes first (the index finger)."""
    if not isinstance(body, Body):
        raise InvalidInputError(f"body must be a Body, got {describe(body)}")
    if not isinstance(flexion_only, bool):
        raise InvalidInputError(f"flexion_only must be True or False, got {describe(flexion_only)}")

    def box_link(name, length, mass):
        ixx = mass * (body.width**2 + body.thickness**2) / 12
        iyy = mass * (length**2 + body.width**2) / 12
        izz = mass * (length**2 + body.thickness**2) / 12
        geometry = f'<geometry><box size="{length} {body.thickness} {body.width}"/></geometry>'
        origin = f'<origin xyz="{length / 2} 0 0"/>'
        return (
            f'<link name="{name}"><inertial>{origin}<mass value="{mass}"/>'
            f'<inertia ixx="{ixx}" iyy="{iyy}" izz="{izz}" ixy="0" ixz="0" iyz="0"/></inertial>'
            f"<collision>{origin}{geometry}</collision></link>"
        )

    def joint(name, parent, child, offset, axis):
        return (
            f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{offset} 0 0"/><axis xyz="{axis}"/>'
            f'<limit lower="-3" upper="3" effort="1000" velocity="1000"/></joint>'
        )

    # The base carries no mass (it is fixed); an explicit zero inertial keeps
    # PyBullet from substituting 1 kg with a warning.
    parts = [
        '<robot name="finger"><link name="base"><inertial><mass value="0"/>'
        '<inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>'
    ]
    parent, offset = "base", 0.0
    if not flexion_only:
        mass = 1e-3
        inertia = mass * 0.005**2 / 6
        parts.append(
            f'<link name="abduction"><inertial><mass value="{mass}"/>'
            f'<inertia ixx="{inertia}" iyy="{inertia}" izz="{inertia}" ixy="0" ixz="0" iyz="0"/></inertial></link>'
        )
        parts.append(joint("mp_abduction", "base", "abduction", 0.0, "0 1 0"))
        parent = "abduction"
    for k, (length, mass) in enumerate(zip(body.lengths, body.masses())):
        name = f"phalanx{k + 1}"
        parts.append(box_link(name, length, mass))
        parts.append(joint(f"flexion{k + 1}", parent, name, offset, "0 0 1"))
        parent, offset = name, length
    parts.append("</robot>")
    return "".join(parts)


def _rotate(quaternion, vector):
    x, y, z, w = quaternion
    vx, vy, vz = vector
    # v + 2w (u × v) + 2 u × (u × v), u the quaternion's vector part
    cx, cy, cz = y * vz - z * vy, z * vx - x * vz, x * vy - y * vx
    ddx, ddy, ddz = y * cz - z * cy, z * cx - x * cz, x * cy - y * cx
    return (vx + 2 * (w * cx + ddx), vy + 2 * (w * cy + ddy), vz + 2 * (w * cz + ddz))


@dataclass
class Run:
    """What a run records (SI units): times; joint angles; active and passive tensions;
    the actuator command; joint torques of the contacts (obstacle and fingertip load); joint positions in
    the x–y plane for drawings; the phalanges touching the obstacle at each record."""

    time: list = field(default_factory=list)
    q: list = field(default_factory=list)
    active: list = field(default_factory=list)
    passive: list = field(default_factory=list)
    command: list = field(default_factory=list)
    contact_torque: list = field(default_factory=list)
    chain: list = field(default_factory=list)
    contacts: list = field(default_factory=list)

    @property
    def touching(self) -> list[int]:
        return self.contacts[-1] if self.contacts else []

    def arrays(self) -> dict:
        names = ("time", "q", "active", "passive", "command", "contact_torque")
        return {name: np.asarray(getattr(self, name)) for name in names}


class FingerWorld(World):
    """A PyBullet world holding one finger (and optionally a fixed cylinder).

    ``finger`` gives the Jacobians, stiffnesses and pretensions
    (:class:`repro.ozawa.fingers.model.Finger`); its joints are the three flexion joints of the
    gripper (3 joints) or abduction + three flexion joints (4 joints).

    ``pins`` (m, grippers only) replaces every pulley by a bare pin pair, one pin on
    each link ``pins`` from the joint and ``|J_ik|`` off the link's axis on the side of
    the entry's sign (:func:`repro.ozawa.fingers.pins.pin_tendons` is its statics).  The tendon
    is then a straight path through its pins, its tension following from the path's
    length; each segment pulls its two pins towards each other, as the monopod's wire.
    """

    def __init__(self, finger: Finger, *, body: Body | None = None, cylinder: Cylinder | None = None,
                 settings: Settings | None = None, pins: float | None = None):  # fmt: skip
        self.client = None  # nothing to close until the checks below pass
        self.finger = check_finger(finger)
        self.body = Body() if body is None else body
        self.settings = Settings() if settings is None else settings
        for name, value, kind in (("body", self.body, Body), ("settings", self.settings, Settings),
                                  ("cylinder", cylinder, (Cylinder, type(None)))):  # fmt: skip
            if not isinstance(value, kind):
                raise InvalidInputError(f"{name} must be a {name.capitalize()}, got {describe(value)}")
        if finger.joints not in (3, 4) or len(self.body.lengths) != 3:
            raise InvalidInputError(f"a finger model has 3 or 4 joints and 3 phalanges, got {finger.joints} joints")
        self.flexion_only = finger.joints == 3
        if pins is not None:
            # A pin on each side of a joint, both within the link: at most half the shortest phalanx.
            pins = as_bounded(pins, "pins (pin distance)", 0.0, min(self.body.lengths) / 2, " m", low_open=True)
            if not self.flexion_only:
                raise InvalidInputError(f"pins need a gripper (3 flexion joints), got {finger.joints} joints")
        self.client = pybullet.connect(pybullet.DIRECT)
        try:
            self._build(cylinder)
        except Exception:
            self.close()
            raise
        rows = np.vstack((finger.active, finger.passive))
        self._tendons = [self._grooves(row) for row in rows]
        self.pins = pins
        if pins is not None:
            self._paths = [self._pin_path(row, pins) for row in rows]
            self._rest = [self._straight_length(path) for path in self._paths]

    def pair_frictions(self) -> set[float]:
        """The friction coefficients of the phalanx–cylinder pairs as Bullet combines them:
        each link's coefficient times the cylinder's."""
        if self.obstacle is None:
            raise InvalidInputError("the world has no cylinder: there is no pair to read")
        c = self.client
        cylinder = pybullet.getDynamicsInfo(self.obstacle, -1, physicsClientId=c)[1]
        links = {pybullet.getDynamicsInfo(self.robot, j, physicsClientId=c)[1] for j in self.joints}
        return {mu * cylinder for mu in links}

    def _pin_path(self, row, distance: float) -> list[tuple[int, float, float]]:
        """(link, x, y) in the link's frame of every pin a tendon passes, base (−1) to tip."""
        crossed = np.flatnonzero(np.abs(row) > 0)
        path = []
        for k in range(crossed[0], crossed[-1] + 1):
            offset = -math.copysign(abs(float(row[k])), row[k]) if row[k] else 0.0
            proximal_length = self.body.lengths[k - 1] if k > 0 else 0.0
            path += [(k - 1, proximal_length - distance, offset), (k, distance, offset)]
        return path

    def _straight_length(self, path) -> float:
        starts = np.concatenate(([0.0], np.cumsum(self.body.lengths)))
        points = np.array([(starts[max(link, 0)] + x, y) for link, x, y in path])
        return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())

    def _pin_points(self, frames, path) -> list:
        points = []
        for link, x, y in path:
            if link < 0:
                points.append((x, y, 0.0))
                continue
            (ox, oy, oz), (ax, ay, az), (ex, ey, ez) = frames[link]
            nx, ny, nz = ay * ez - az * ey, az * ex - ax * ez, ax * ey - ay * ex
            points.append((ox + x * ex + y * nx, oy + x * ey + y * ny, oz + x * ez + y * nz))
        return points

    def _check_frames(self, frames) -> None:
        # Called every step: only the count (the entries are PyBullet's, from frames()).
        if not isinstance(frames, list) or len(frames) != len(self.joints):
            raise InvalidInputError(f"frames must be the list of {len(self.joints)} joint frames of frames(), "
                                    f"got {describe(frames)}")  # fmt: skip

    def _check_tensions(self, tensions) -> np.ndarray:
        return as_array(tensions, (len(self._tendons),), "tensions", MAX_VALUE, " N")

    def pin_tensions(self, frames, command) -> tuple[np.ndarray, np.ndarray, list]:
        """Tensions from the pin paths' lengths (active servos, passive springs, both
        unilateral), and the paths' world points; ``frames`` as :meth:`frames` gives them."""
        finger = self.finger
        self._check_frames(frames)
        command = as_vector(command, len(finger.active), "command")
        points = [self._pin_points(frames, path) for path in self._paths]
        lengths = []
        for world in points:
            length = 0.0
            for (x0, y0, z0), (x1, y1, z1) in zip(world[:-1], world[1:]):
                length += math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2)
            lengths.append(length)
        stretch = np.array(lengths) - self._rest
        count = len(finger.active)
        active = np.maximum(0.0, finger.servo * (stretch[:count] + command))
        passive = np.maximum(0.0, finger.pretension + finger.passive_stiffness * stretch[count:])
        return active, passive, points

    def apply_pin_tendons(self, points, tensions) -> None:
        """Each straight segment pulls its two pins towards each other with the tension
        (``points`` as :meth:`pin_tensions` gives them)."""
        tensions = self._check_tensions(tensions)
        if not isinstance(points, list) or len(points) != len(self._paths):
            raise InvalidInputError(f"points must be the {len(self._paths)} pin paths of pin_tensions(), got {describe(points)}")
        self._apply_pin_tendons(points, tensions)

    def _apply_pin_tendons(self, points, tensions) -> None:
        apply = pybullet.applyExternalForce
        for path, world, tension in zip(self._paths, points, tensions):
            if tension <= 0.0:
                continue
            for i in range(len(world) - 1):
                (x0, y0, z0), (x1, y1, z1) = world[i], world[i + 1]
                scale = tension / math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2)
                force = ((x1 - x0) * scale, (y1 - y0) * scale, (z1 - z0) * scale)
                if path[i][0] >= 0:
                    apply(self.robot, path[i][0], force, world[i], pybullet.WORLD_FRAME, physicsClientId=self.client)
                if path[i + 1][0] >= 0:
                    apply(self.robot, path[i + 1][0], (-force[0], -force[1], -force[2]), world[i + 1], pybullet.WORLD_FRAME,
                          physicsClientId=self.client)  # fmt: skip

    def _build(self, cylinder) -> None:
        c = self.client
        configure(c, self.settings.timestep, self.settings.solver_iterations, 0.0)  # the statics has no gravity
        self.robot = load_urdf(urdf(self.body, self.flexion_only), c)
        self.joints = list(range(pybullet.getNumJoints(self.robot, physicsClientId=c)))
        for j in self.joints:
            free_link(self.robot, j, c, self.body.friction)
            pybullet.setJointMotorControl2(self.robot, j, pybullet.VELOCITY_CONTROL, force=0.0, physicsClientId=c)
        self.axes_local = [pybullet.getJointInfo(self.robot, j, physicsClientId=c)[13] for j in self.joints]
        self.obstacle = None
        self.cylinder = cylinder
        if cylinder is not None:
            shape = pybullet.createCollisionShape(pybullet.GEOM_CYLINDER, radius=cylinder.radius, height=0.05, physicsClientId=c)
            self.obstacle = pybullet.createMultiBody(0, shape, basePosition=(cylinder.x, cylinder.y, 0.0), physicsClientId=c)
            pybullet.changeDynamics(self.obstacle, -1, lateralFriction=OBSTACLE_FRICTION, restitution=0.0, physicsClientId=c)

    def _grooves(self, row) -> list[tuple[int, float, float]]:
        """(joint, radius, side) of each pulley a tendon passes; side −1 is the −(a × e) side."""
        return [(j, abs(float(v)), -math.copysign(1.0, v)) for j, v in enumerate(row) if abs(v) > 0]

    def close(self) -> None:
        if self.client is not None:
            pybullet.disconnect(self.client)
            self.client = None

    # ------------------------------------------------------------------ state

    def reset(self, q) -> None:
        """Put the joints at ``q`` (rad, one angle per joint, within ±2π), at rest."""
        q = as_angles(q, len(self.joints), "joint angles q")
        for j, value in zip(self.joints, q):
            pybullet.resetJointState(self.robot, j, float(value), 0.0, physicsClientId=self.client)

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        states = pybullet.getJointStates(self.robot, self.joints, physicsClientId=self.client)
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    def frames(self):
        """World origin, joint axis and phalanx direction of each joint's child link."""
        states = pybullet.getLinkStates(self.robot, self.joints, computeForwardKinematics=1, physicsClientId=self.client)
        return [(s[4], _rotate(s[5], axis), _rotate(s[5], (1.0, 0.0, 0.0))) for s, axis in zip(states, self.axes_local)]

    def tensions(self, q, command) -> tuple[np.ndarray, np.ndarray]:
        """Active tensions ``max(0, K_a (J_a q + u))`` and passive ``max(0, f_e0 + K_e J_e q)``."""
        return np.maximum(0.0, self.finger.active_tensions(q, command)), np.maximum(0.0, self.finger.passive_tensions(q))

    def apply_tendons(self, frames, tensions) -> None:
        """Each tendon's tension (N, one per tendon) as force pairs at its pulley grooves (see
        the module docstring); ``frames`` as :meth:`frames` gives them."""
        self._check_frames(frames)
        self._apply_tendons(frames, self._check_tensions(tensions))

    def _apply_tendons(self, frames, tensions) -> None:
        apply = pybullet.applyExternalForce
        for grooves, tension in zip(self._tendons, tensions):
            if tension <= 0.0:
                continue
            for joint, radius, side in grooves:
                (ox, oy, oz), (ax, ay, az), (ex, ey, ez) = frames[joint]
                nx, ny, nz = ay * ez - az * ey, az * ex - ax * ez, ax * ey - ay * ex
                point = (ox + side * radius * nx, oy + side * radius * ny, oz + side * radius * nz)
                force = (-tension * ex, -tension * ey, -tension * ez)
                apply(self.robot, joint, force, point, pybullet.WORLD_FRAME, physicsClientId=self.client)
                if joint > 0:
                    apply(self.robot, joint - 1, (-force[0], -force[1], -force[2]), point, pybullet.WORLD_FRAME,
                          physicsClientId=self.client)  # fmt: skip

    def contact_torques(self, frames, tip_force=None) -> tuple[np.ndarray, list[int]]:
        """Joint torques of the obstacle's contact forces (from the last step) and of a
        fingertip force (a world vector (N) applied at the tip); and the links touching."""
        self._check_frames(frames)
        if tip_force is not None:
            tip_force = as_array(tip_force, (3,), "tip_force", MAX_TIP_FORCE, " N")
        torque = np.zeros(len(self.joints))
        touching = set()
        loads = []
        if self.obstacle is not None:
            for contact in pybullet.getContactPoints(self.robot, self.obstacle, physicsClientId=self.client):
                force = (
                    np.array(contact[7]) * contact[9] + np.array(contact[11]) * contact[10] + np.array(contact[13]) * contact[12]
                )
                loads.append((contact[3], np.array(contact[5]), force))
                if contact[9] > 0:
                    touching.add(contact[3])
        if tip_force is not None:
            loads.append((self.joints[-1], self.tip(frames), np.asarray(tip_force, dtype=float)))
        for link, point, force in loads:
            for j in range(link + 1):
                origin, axis, _ = frames[j]
                torque[j] += float(np.dot(np.cross(point - np.array(origin), force), axis))
        return torque, sorted(touching)

    def tip(self, frames) -> np.ndarray:
        """The fingertip (world, m); ``frames`` as :meth:`frames` gives them."""
        self._check_frames(frames)
        origin, _, direction = frames[-1]
        return np.array(origin) + self.body.lengths[-1] * np.array(direction)

    def tip_normal(self, frames) -> np.ndarray:
        """Unit vector at the fingertip against flexion: −(a × e) of the distal joint."""
        self._check_frames(frames)
        _, axis, direction = frames[-1]
        return -np.cross(axis, direction)

    # ------------------------------------------------------------------ the run

    def run(self, command, duration: float, *, tip_force=None, run: Run | None = None, start_time: float = 0.0) -> Run:
        """Simulate ``duration`` s.  ``command(t)`` gives the actuator command u (m);
        ``tip_force(t)`` (optional) the magnitude (N) of a fingertip force against
        flexion, perpendicular to the distal phalanx.  Appends to ``run`` if given.

        ``duration`` lies in (0, :data:`~repro.ozawa.fingers.scene.MAX_DURATION`] and takes from one to
        :data:`~repro.ozawa.fingers.scene.MAX_STEPS` steps; every command is checked (one entry per active
        tendon, within ±:data:`~repro.common.validate.MAX_VALUE` m) and every fingertip
        force (within ±:data:`~repro.ozawa.fingers.studies.MAX_TIP_FORCE` N) as it comes."""
        if self.client is None:
            raise InvalidInputError("the finger's world is closed")
        if not callable(command) or not (tip_force is None or callable(tip_force)):
            raise InvalidInputError(f"command and tip_force must be functions of the time, got {describe(command)} "
                                    f"and {describe(tip_force)}")  # fmt: skip
        if run is not None and not isinstance(run, Run):
            raise InvalidInputError(f"run must be a Run or None, got {describe(run)}")
        duration = as_bounded(duration, "duration", 0.0, MAX_DURATION, " s", low_open=True)
        start_time = as_bounded(start_time, "start_time", -MAX_START_TIME, MAX_START_TIME, " s")
        run = Run() if run is None else run
        settings = self.settings
        dt = settings.timestep
        finger = self.finger
        torsion, damping = finger.torsion, self.body.damping
        steps = int(round(duration / dt))
        if steps < 1:
            raise InvalidInputError(f"duration {duration:g} s is shorter than one time step ({dt:g} s)")
        if steps > MAX_STEPS:
            raise InvalidInputError(f"duration {duration:g} s at the time step {dt:g} s takes {steps} steps, "
                                    f"more than {MAX_STEPS}")  # fmt: skip
        tendons = len(finger.active)

        def force_at(time):
            return as_bounded(tip_force(time), "tip_force(t)", -MAX_TIP_FORCE, MAX_TIP_FORCE, " N")

        for k in range(steps + 1):
            time = start_time + k * dt
            q, qdot = self.joint_state()
            frames = self.frames()
            u = as_vector(command(time), tendons, "command(t)")
            if self.pins is None:
                active, passive = self.tensions(q, u)
            else:
                active, passive, points = self.pin_tensions(frames, u)
            if k % settings.record_every == 0 or k == steps:
                magnitude = None if tip_force is None else force_at(time)
                load = None if magnitude is None else magnitude * self.tip_normal(frames)
                torque, touching = self.contact_torques(frames, load)
                run.time.append(time)
                run.q.append(q)
                run.active.append(active)
                run.passive.append(passive)
                run.command.append(u)
                run.contact_torque.append(torque)
                run.contacts.append(touching)
                run.chain.append([(o[0], o[1]) for o, _, _ in frames] + [tuple(self.tip(frames)[:2])])
            if k == steps:
                break
            # The unchecked forms: frames, points and tensions are this loop's own.
            if self.pins is None:
                self._apply_tendons(frames, np.concatenate((active, passive)))
            else:
                self._apply_pin_tendons(points, np.concatenate((active, passive)))
            if tip_force is not None:
                magnitude = force_at(time)
                if magnitude:
                    force, point = tuple(magnitude * self.tip_normal(frames)), tuple(self.tip(frames))
                    pybullet.applyExternalForce(
                        self.robot, self.joints[-1], force, point, pybullet.WORLD_FRAME, physicsClientId=self.client
                    )
            joint_torque = -torsion * q - damping * qdot
            pybullet.setJointMotorControlArray(self.robot, self.joints, pybullet.TORQUE_CONTROL, forces=joint_torque.tolist(),
                                               physicsClientId=self.client)  # fmt: skip
            pybullet.stepSimulation(physicsClientId=self.client)
        return run


def bend(finger: Finger, target_deg, *, cylinder: Cylinder | None = None, body: Body | None = None,
         settings: Settings | None = None, min_tension: float = MIN_TENSION, model: Finger | None = None) -> Run:  # fmt: skip
    """Start straight and at rest under the command that holds q = 0, ramp the command to
    the one that holds ``target_deg`` (a common bend, or one angle per joint) in free
    space, and hold it.  Commands come from ``model`` (default ``finger``): the
    robustness study commands a perturbed finger as if it were the nominal one.
    ``target_deg`` lies within ±:data:`~repro.ozawa.fingers.studies.MAX_ANGLE_DEG`,
    ``min_tension`` in [0, :data:`~repro.ozawa.fingers.studies.MAX_TENDON_TENSION`] N."""
    check_finger(finger)
    model = finger if model is None else check_finger(model, "model")
    if model.active.shape != finger.active.shape:
        raise InvalidInputError(f"model must have the finger's joints and active tendons {finger.active.shape}, "
                                f"got {model.active.shape}")  # fmt: skip
    target = as_array(target_deg, None, "target_deg", MAX_ANGLE_DEG, " deg")
    if target.shape not in ((), (1,), (finger.joints,)):
        raise InvalidInputError(f"target_deg must be one angle or {finger.joints}, got shape {target.shape}")
    min_tension = check_min_tension(min_tension)
    target = np.radians(np.broadcast_to(target, (finger.joints,)))
    start = model.command_for(np.zeros(finger.joints), min_tension)
    end = model.command_for(target, min_tension)
    with FingerWorld(finger, body=body, cylinder=cylinder, settings=settings) as world:
        world.reset(np.zeros(finger.joints))
        return world.run(ramp(start, end, RAMP_TIME), RAMP_TIME + HOLD_TIME)
