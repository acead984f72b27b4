"""Vertical jumps and the virtual force plate in PyBullet, with the wire as a real tendon.

The monopod (trunk, thigh, shank, foot), or any leg of N ≥ 2 joints
(:class:`~repro.takuma.leg.linkage.Linkage`).  Every step, the positions of the wire
points P0…PN follow from the simulated posture, the tension from the wire's length and
the cylinder's state (:func:`~repro.takuma.sim.scene.wire_tension`), and the tension
acts on the robot in one of two ways (``Settings.wire``).  The reference, ``"points"``:
forces at P0 (trunk), P1 (thigh), P2 (shank), P3 (foot) … along the wire's straight
segments (:func:`~repro.takuma.sim.scene.pulley_forces`).  Those forces are equal and opposite along each
segment, so they put no net force or moment on the robot; their generalised forces are
the first-principles torques ``T ρ`` of the static model (tests check both).
``"torques"`` applies those generalised forces directly, as joint torques, in one call
per step; the tests show that whole jumps of the two agree to round-off.  The
chapters' single jumps use the reference, the sweeps of :mod:`repro.takuma.studies`
the torques.

Sequence (§2.4): the boards hold the joints at the jumping posture while
the robot settles on the ground under gravity (``settle_time``); at t = 0 the
air is supplied and the boards are released together; the run then lasts
``duration``.
"""

from __future__ import annotations

import math

import numpy as np

from repro.common.bullet import World, configure, free_link, load_urdf, pybullet
from repro.common.errors import InvalidInputError
from repro.common.geometry import rotation
from repro.common.validate import MAX_SCALAR, as_array, as_bounded, as_points, describe
from repro.takuma.leg.body import BodyParameters
from repro.takuma.leg.linkage import Linkage, linkage_urdf
from repro.takuma.leg.model import MonopodParameters
from repro.takuma.sim.scene import (
    Actuator,
    JumpMetrics,
    Settings,
    Trajectory,
    check_monopod_objects,
    cylinder_tension,
    leg_of,
    metrics_of_series,
    plate_reading,
    plate_settings,
    run_plate,
    segment_forces,
)
from repro.takuma.sim.worlds import return_world, take_world

# Link indices in the URDF with the planar base: slider_x 0, slider_z 1, then the leg's
# links (the monopod's trunk, thigh, shank and foot; a leg of N joints has 2 … N + 2):
TRUNK_LINK, THIGH_LINK, SHANK_LINK, FOOT_LINK = 2, 3, 4, 5
LEG_LINKS = (TRUNK_LINK, THIGH_LINK, SHANK_LINK, FOOT_LINK)
BASE_JOINTS = (0, 1, 2)
LEG_JOINTS = (3, 4, 5)

def _arguments(params, routing_points, body, actuator, settings, clamped) -> dict:
    """:class:`Monopod`'s arguments, checked, with their defaults, the simulated leg
    (``leg``, :func:`~repro.takuma.sim.scene.leg_of`) and the pulleys in their links'
    frames (``locals``)."""
    check_monopod_objects(params, body=body, actuator=actuator, settings=settings, clamped=clamped)
    leg = leg_of(params, body)
    points = as_points(routing_points, leg.joints + 1, "routing points")
    return {
        "params": params,
        "body": BodyParameters() if body is None and not isinstance(params, Linkage) else body,
        "leg": leg,
        "actuator": Actuator(tension=params.tension) if actuator is None else actuator,
        "settings": Settings() if settings is None else settings,
        "clamped": bool(clamped),
        "locals": [tuple(map(float, p)) for p in leg.points_on_links(points)],
    }


class Monopod(World):
    """A PyBullet world with the monopod standing at the jumping posture.

    ``params`` is the monopod's :class:`~repro.takuma.leg.model.MonopodParameters` (with
    ``body``), or any leg of N ≥ 2 joints as a :class:`~repro.takuma.leg.linkage.Linkage`
    (``body`` then None).  ``routing_points`` are P0…PN in Σ0 at the jumping posture (for
    the monopod, for instance, from :func:`repro.takuma.paper.tables.routing_points`).
    ``clamped`` holds the trunk still, as the force measurement of the paper's Fig. 5 does.
    """

    def __init__(
        self,
        params: MonopodParameters | Linkage,
        routing_points,
        *,
        body: BodyParameters | None = None,
        actuator: Actuator | None = None,
        settings: Settings | None = None,
        clamped: bool = False,
    ):
        for name, value in _arguments(params, routing_points, body, actuator, settings, clamped).items():
            setattr(self, name, value)
        n = self.leg.joints
        self.leg_links, self.leg_joints, self.foot_link = tuple(range(2, n + 3)), tuple(range(3, n + 3)), n + 2
        self.braced: tuple[int, ...] = ()  # leg joints the boards keep holding after firing (brace_for_plate)
        theta = np.asarray(self.leg.posture, dtype=float)
        self.client, self.ground = take_world()
        self.robot = None
        self.weld = None
        try:
            self._build(theta)
        except Exception:
            self.close()
            raise

    def close(self) -> None:
        """Give the world back to this process's pool of idle worlds, which resets it
        (bodies, constraints, saved states and engine parameters) before it serves again."""
        if self.client is not None:
            return_world(self.client)
            self.client = None

    # ------------------------------------------------------------ set-up

    def _build(self, theta) -> None:
        c = self.client
        configure(c, self.settings.timestep, self.settings.solver_iterations, -self.settings.gravity)
        pybullet.changeDynamics(self.ground, -1, lateralFriction=self.leg.friction, restitution=0.0, physicsClientId=c)
        self.robot = load_urdf(self._urdf(), c)
        for link in range(pybullet.getNumJoints(self.robot, physicsClientId=c)):
            free_link(self.robot, link, c, 1.0)  # 1.0: the ground's coefficient is the pair's
        self.masses = [pybullet.getDynamicsInfo(self.robot, link, physicsClientId=c)[0] for link in self.leg_links]
        self.total_mass = float(sum(self.masses))
        self.inertias = [pybullet.getDynamicsInfo(self.robot, link, physicsClientId=c)[2][1] for link in self.leg_links]
        # Initial pose: foot flat, sole on the ground, toe at x = 0.
        phi_foot = float(np.sum(theta))
        pitch = math.pi / 2 - phi_foot
        toe_0 = self.leg.toe()
        top = np.array([0.0, self.leg.sole_thickness + self.settings.start_height]) - rotation(pitch) @ toe_0
        self.initial = (float(top[0]), float(top[1]), pitch, *map(float, theta))
        for joint, value in enumerate(self.initial):
            pybullet.resetJointState(self.robot, joint, value, 0.0, physicsClientId=c)
            pybullet.setJointMotorControl2(self.robot, joint, pybullet.VELOCITY_CONTROL, force=0.0, physicsClientId=c)

    def _urdf(self) -> str:
        """The robot's URDF (a subclass may load a variant)."""
        return linkage_urdf(self.leg)

    def _hold(self, joints, on: bool) -> None:
        for joint in joints:
            if on:
                pybullet.setJointMotorControl2(
                    self.robot, joint, pybullet.POSITION_CONTROL, targetPosition=self.initial[joint],
                    targetVelocity=0.0, force=1e4, positionGain=1.0, velocityGain=1.0, physicsClientId=self.client,
                )  # fmt: skip
            else:
                pybullet.setJointMotorControl2(
                    self.robot, joint, pybullet.VELOCITY_CONTROL, force=0.0, physicsClientId=self.client
                )

    # ------------------------------------------------------------ the run

    def ground_force(self) -> tuple[float, float]:
        """Force (world x, z) that the ground exerts on the robot, from the contacts of
        the last step."""
        fx = fz = 0.0
        for contact in pybullet.getContactPoints(self.robot, self.ground, physicsClientId=self.client):
            normal, magnitude = contact[7], contact[9]
            fx += magnitude * normal[0] + contact[10] * contact[11][0] + contact[12] * contact[13][0]
            fz += magnitude * normal[2] + contact[10] * contact[11][2] + contact[12] * contact[13][2]
        return fx, fz

    def weld_foot(self) -> int:
        """Fix the foot to the world where it stands (a foot bolted to a load cell);
        returns the constraint, whose force :meth:`weld_force` reads."""
        state = pybullet.getLinkState(self.robot, self.foot_link, computeForwardKinematics=1, physicsClientId=self.client)
        # The parent pivot (0, 0, 0) is in the foot's centre-of-mass frame, so the world
        # point it is held at is that frame's (state[0], state[1]), not the link frame's
        # (state[4], state[5]): these coincide on Takuma's foot only.
        if self.leg.joints == 2:
            # Two joints and a weld's three constraints would leave the plate's force
            # undetermined: the toe is pinned instead (free to turn), as the statics has it.
            toe = (0.0, 0.0, -self.leg.lengths[-1])
            com = pybullet.getDynamicsInfo(self.robot, self.foot_link, physicsClientId=self.client)[3]
            local = [toe[i] - com[i] for i in range(3)]
            world = pybullet.multiplyTransforms(state[0], state[1], local, (0, 0, 0, 1))[0]
            self.weld = pybullet.createConstraint(
                self.robot, self.foot_link, -1, -1, pybullet.JOINT_POINT2POINT, [0, 0, 0], local, world,
                physicsClientId=self.client,
            )  # fmt: skip
            return self.weld
        self.weld = pybullet.createConstraint(
            self.robot, self.foot_link, -1, -1, pybullet.JOINT_FIXED, [0, 0, 0], [0, 0, 0], state[0],
            childFrameOrientation=state[1], physicsClientId=self.client,
        )  # fmt: skip
        return self.weld

    def brace_for_plate(self) -> None:
        """Keep the boards on joints 4…N after firing, for the force plate of a leg of N ≥ 4
        joints: with the trunk clamped and the foot held, such a leg would otherwise be a
        mechanism of N − 3 degrees of freedom that its own weight folds (three joints, and
        the pinned two of :meth:`weld_foot`, leave none); nothing for N ≤ 3."""
        self.braced = self.leg_joints[3:]

    def plate_probe(self, mount: str):
        """What reads the force plate on a foot mounted so (:data:`~repro.takuma.sim.scene.MOUNTS`): the weld's
        force, or the ground contacts'."""
        return self.weld_force if mount == "welded" else self.ground_force

    def weld_force(self) -> tuple[float, float]:
        """World (x, z) components of the force the weld carries."""
        force = pybullet.getConstraintState(self.weld, physicsClientId=self.client)
        if self.leg.joints == 2:
            # PyBullet reports a point constraint's force with the sign opposite to a fixed
            # one's (the tests read both against the statics).
            return -float(force[0]), -float(force[2])
        return float(force[0]), float(force[2])

    def run(self, *, record: bool = True, probe=None) -> Trajectory:
        """Settle with the boards (:meth:`settle`), fire, and simulate ``duration``
        (:meth:`fire`); returns the trajectory."""
        self.settle()
        return self.fire(record=record, probe=probe)

    def settle(self) -> None:
        """The boards hold the joints at the jumping posture (and the clamp the trunk,
        if ``clamped``) while the robot settles for ``settle_time``; the wire does not
        pull yet.  Nothing of it depends on the routing or the actuator."""
        if self.client is None:
            raise InvalidInputError("this Monopod is closed: its world went back to the pool")
        if self.clamped:
            self._hold(BASE_JOINTS, True)
        self._hold(self.leg_joints, True)
        for _ in range(int(round(self.settings.settle_time / self.settings.timestep))):
            pybullet.stepSimulation(physicsClientId=self.client)

    def fire(self, *, record: bool = True, probe=None) -> Trajectory:
        """Release the boards, supply the air and simulate ``duration``; returns the
        trajectory (after :meth:`settle`).

        ``probe`` (e.g. :meth:`ground_force` or :meth:`weld_force`) is called every
        step and its (x, z) result kept in ``ground_force``.  ``record=False`` keeps
        nothing but runs the same physics (a benchmark's run).

        While it runs, the trajectory keeps only the six joint coordinates and
        velocities of every step (PyBullet's double-precision state) with the tension;
        the centre of mass, momenta, knee, sole and frames follow from them at the
        end, in one pass over all steps (``_series``).
        """
        if not isinstance(record, (bool, np.bool_)):
            raise InvalidInputError(f"record must be true or false, got {describe(record)}")
        if probe is not None and not callable(probe):
            raise InvalidInputError(f"probe must be a function of no arguments or None, got {describe(probe)}")
        if self.client is None:
            raise InvalidInputError("this Monopod is closed: its world went back to the pool")
        trajectory = Trajectory()
        log = self._record(trajectory, record, probe)
        if record:
            self._fill(trajectory, self._series(log), log)
        return trajectory

    def _record(self, trajectory: Trajectory, record: bool, probe) -> list | None:
        """Release the boards and run ``duration``; the log of joint states and tensions
        (None if not ``record``), the probe's readings in ``trajectory.ground_force``."""
        self._hold([joint for joint in self.leg_joints if joint not in self.braced], False)
        log: list | None = [] if record else None
        self._steps(trajectory, int(round(self.settings.duration / self.settings.timestep)), log, probe)
        return log

    def _steps(self, trajectory: Trajectory, steps: int, log: list | None, probe) -> None:
        """The run after firing: every step, the wire's length and direction from the
        joint coordinates, its tension (:func:`~repro.takuma.sim.scene.wire_tension`), and the tension applied
        as ``Settings.wire`` says.

        ``"points"``, the reference: P0…PN on the simulated links and the tension as
        N + 1 point forces (:func:`~repro.takuma.sim.scene.pulley_forces`).  The points follow from the joint
        coordinates (base x, z, pitch and the leg's joints), which PyBullet keeps in
        double precision; the link poses that ``getLinkStates`` reports are rounded to
        single precision (errors of about 1e-8 m and 1e-7 rad here), which would put
        that error into every lever arm.  ``getLinkStates`` is still called before the
        forces are applied: it refreshes the link poses from which
        ``applyExternalForce`` takes the lever arms.

        ``"torques"``: the same wire as its generalised force, the torques on the leg's
        joints from their angles, in one call.  The wire's forces are internal, so their
        generalised force on the base coordinates (x, z, pitch) is zero.  On leg joint i
        (the monopod's hip 1, knee 2, ankle 3) it is the moment of segment i's pull
        T e_i on P_i alone (e_i the unit vector from P_i to P_(i−1); each later segment
        pulls both its ends, beyond the joint, along one line): T (P_i − J_i) × e_i, the
        torques ``T ρ`` of :func:`repro.takuma.leg.statics.wire_torques`.  In link i's
        frame, with its origin at J_i, P_i is fixed and P_(i−1) is the point
        u_i = P_(i−1) − J_i of link i−1's frame turned by −q_i.  The tests compare whole
        jumps of the two.

        One loop serves both models and every N, with the operations of the monopod's
        loop in their order (its jumps are bit for bit those of before N was general).
        The tension of an actuator without pressure rise or speed
        limit, the book's, is :func:`~repro.takuma.sim.scene.wire_tension`'s arithmetic written out in the loop
        (the same operations in the same order: the tests compare whole jumps with an
        actuator that takes the general path).
        """
        c, robot, actuator, dt = self.client, self.robot, self.actuator, self.settings.timestep
        step, joint_states, link_states = pybullet.stepSimulation, pybullet.getJointStates, pybullet.getLinkStates
        apply_force, world = pybullet.applyExternalForce, pybullet.WORLD_FRAME
        set_torques, torque_control = pybullet.setJointMotorControlArray, pybullet.TORQUE_CONTROL
        cos, sin, hypot = math.cos, math.sin, math.hypot
        point_forces = self.settings.wire == "points"
        n, links = self.leg.joints, self.leg_links
        lengths = self.leg.lengths[:n]
        p = self.locals
        # u_i: P_(i−1) from joint i, in link i−1's frame (joint i lies a link length down its −y axis).
        u = [(p[i][0], p[i][1] + lengths[i]) for i in range(n)]
        arms = list(zip(u, p[1:]))
        joints = list(self.leg_joints)
        # The point forces need the base's coordinates, and so does a recorded run.
        read = list(BASE_JOINTS + self.leg_joints) if point_forces or log is not None else joints
        first = len(read) - n  # where the leg's joints start in ``read``
        plain = actuator.rise_time == 0.0 and actuator.free_speed == math.inf
        full, stroke, taper, stiffness = actuator.tension, actuator.stroke, actuator.end_taper, actuator.stop_stiffness
        rest_length = previous_length = None
        for k in range(steps + 1):
            states = joint_states(robot, read, c)
            if point_forces:
                # World poses of the link frames: the trunk's at (x, z), each next one a link
                # length down the previous one's axis (−y of the body frame).
                ox, oz, angle = states[0][0], states[1][0], states[2][0]
                ca, sa = cos(angle), sin(angle)
                px, pz = p[0]
                points = [(ox + ca * px - sa * pz, oz + sa * px + ca * pz)]
                for i in range(n):
                    ox, oz = ox + sa * lengths[i], oz - ca * lengths[i]
                    angle = angle + states[3 + i][0]
                    ca, sa = cos(angle), sin(angle)
                    px, pz = p[i + 1]
                    points.append((ox + ca * px - sa * pz, oz + sa * px + ca * pz))
                forces, length = segment_forces(points, 1.0)
                link_states(robot, links, computeForwardKinematics=1, physicsClientId=c)
            else:
                # d_i = P_(i−1) − P_i in link i's frame; its cross product with P_i and its norm.
                length, crosses = 0.0, []
                for i, ((ux, uz), (px, pz)) in enumerate(arms):
                    q = states[first + i][0]
                    cq, sq = cos(q), sin(q)
                    dx, dz = cq * ux + sq * uz - px, cq * uz - sq * ux - pz
                    norm = hypot(dx, dz)
                    if norm < 1e-9:
                        raise InvalidInputError("two consecutive wire points coincide: the wire has no direction there")
                    length += norm
                    crosses.append((px * dz - pz * dx, norm))
            if rest_length is None:
                rest_length = previous_length = length
            if plain:
                travel = rest_length - length
                if travel < 0.0:
                    tension = full + stiffness * -travel
                else:
                    remaining = stroke - travel
                    tension = 0.0 if remaining <= 0.0 else full * remaining / taper if remaining < taper else full
            else:
                rod_speed = (previous_length - length) / dt
                previous_length = length
                tension = cylinder_tension(length, rest_length, rod_speed, k * dt, actuator)
            if log is not None:
                log.append((states, tension))
                if probe is not None:
                    trajectory.ground_force.append(probe())
            if k == steps:
                break
            if tension > 0.0:
                if point_forces:
                    for link, point, (fx, fz) in zip(links, points, forces):
                        apply_force(
                            robot, link, (tension * fx, 0.0, tension * fz), (point[0], 0.0, point[1]), world,
                            physicsClientId=c,
                        )  # fmt: skip
                else:
                    torques = [tension * cross / norm for cross, norm in crosses]
                    set_torques(robot, joints, torque_control, forces=torques, physicsClientId=c)
            step(physicsClientId=c)

    def _series(self, log: list) -> dict[str, np.ndarray]:
        """The run's series, every step, from the logged joint states: time, the
        whole-body centre of mass, its velocity, the angular momentum about it and the
        inertia, the knee, the lowest point of the sole, and the joint chain with the
        toe (world x, z), as arrays.

        Forward kinematics of the planar chain: the trunk frame at the base's (x, z)
        turned by its pitch, each next frame a link length down the previous one's
        axis (−y of the body frame), turned by its joint angle; link i's centre of mass
        at its body-frame point c_i as PyBullet loaded it, moving with the frame's origin
        and ω_i × (C_i − O_i).
        """
        # Each step's joint states: (position, velocity, reactions, motor torque).
        q = np.array([[joint[0] for joint in states] for states, _ in log])
        qd = np.array([[joint[1] for joint in states] for states, _ in log])
        n = self.leg.joints
        phi = q[:, 2:3] + np.concatenate((np.zeros((len(q), 1)), np.cumsum(q[:, 3:], axis=1)), axis=1)
        omega = qd[:, 2:3] + np.concatenate((np.zeros((len(q), 1)), np.cumsum(qd[:, 3:], axis=1)), axis=1)
        cos, sin = np.cos(phi), np.sin(phi)
        origin = np.zeros((len(q), n + 1, 2))
        origin_velocity = np.zeros((len(q), n + 1, 2))
        origin[:, 0] = q[:, :2]
        origin_velocity[:, 0] = qd[:, :2]
        for link, length in enumerate(self.leg.lengths[:n]):
            step = np.stack((sin[:, link] * length, -cos[:, link] * length), axis=1)
            origin[:, link + 1] = origin[:, link] + step
            turning = omega[:, link : link + 1] * np.stack((-step[:, 1], step[:, 0]), axis=1)
            origin_velocity[:, link + 1] = origin_velocity[:, link] + turning
        # The links' centres of mass as loaded (body frame, URDF x, z = model x, y).
        info = [pybullet.getDynamicsInfo(self.robot, link, physicsClientId=self.client)[3] for link in self.leg_links]
        coms = np.array([(position[0], position[2]) for position in info])
        arm = np.stack((cos * coms[:, 0] - sin * coms[:, 1], sin * coms[:, 0] + cos * coms[:, 1]), axis=2)
        centre = origin + arm
        velocity = origin_velocity + omega[:, :, None] * np.stack((-arm[:, :, 1], arm[:, :, 0]), axis=2)
        masses, inertias = np.array(self.masses), np.array(self.inertias)
        com = np.einsum("l,slk->sk", masses, centre) / self.total_mass
        com_velocity = np.einsum("l,slk->sk", masses, velocity) / self.total_mass
        r = centre - com[:, None, :]
        v = velocity - com_velocity[:, None, :]
        momentum = omega @ inertias + np.einsum("l,sl->s", masses, r[:, :, 0] * v[:, :, 1] - r[:, :, 1] * v[:, :, 0])
        inertia = inertias.sum() + np.einsum("l,sl->s", masses, (r**2).sum(axis=2))
        # Lowest point of the sole: its toe or heel corner, ``thickness`` below Yk = 0
        # (the foot frame's -x side).
        l4, heel = self.leg.lengths[n], self.leg.heel
        ankle, foot_cos, foot_sin = origin[:, n], cos[:, n], sin[:, n]
        toe = ankle + np.stack((foot_sin * l4, -foot_cos * l4), axis=1)
        heel_z = ankle[:, 1] + foot_cos * (heel - l4)
        sole = np.minimum(toe[:, 1], heel_z) - foot_sin * self.leg.sole_thickness
        chain = np.concatenate((origin, toe[:, None, :]), axis=1)
        return {
            "time": np.arange(len(q)) * self.settings.timestep, "com": com, "com_velocity": com_velocity,
            "knee": origin[:, 2], "sole_height": sole, "angular_momentum": momentum, "inertia": inertia, "chain": chain,
        }  # fmt: skip

    def _fill(self, trajectory: Trajectory, series: dict[str, np.ndarray], log: list) -> None:
        """The trajectory's lists from :meth:`_series` and the logged tensions; a
        stick-figure frame every ``frame_every`` steps."""
        trajectory.time = series["time"].tolist()
        for name in ("com", "com_velocity", "knee"):
            setattr(trajectory, name, list(map(tuple, series[name].tolist())))
        for name in ("sole_height", "angular_momentum", "inertia"):
            setattr(trajectory, name, series[name].tolist())
        trajectory.tension = [tension for _, tension in log]
        every = self.settings.frame_every
        trajectory.frames = [tuple(map(tuple, frame)) for frame in series["chain"][::every].tolist()]
        trajectory.frame_times = series["time"][::every].tolist()


def simulate_jump(
    params: MonopodParameters,
    routing_points,
    *,
    body: BodyParameters | None = None,
    actuator: Actuator | None = None,
    settings: Settings | None = None,
    clamped: bool = False,
) -> tuple[JumpMetrics, Trajectory]:
    """Run one jump and return its metrics and trajectory (arguments as :class:`Monopod`).

    Building the world and the settle do not depend on the routing nor on the
    actuator (:meth:`Monopod.settle`), so a jump whose robot, body, clamp and settle
    settings are those of an earlier one in this process starts from that jump's
    settled state, saved and restored with PyBullet's ``saveState``/``restoreState``
    (this saves the build and the settle, over a third of a lone jump's cost:
    ``benchmarks/jump_speed.py``).  The tests check that such a jump is bit for bit
    the jump in a freshly built world, whatever ran in between.
    """
    return _jump(params, routing_points, body, actuator, settings, clamped, keep=True)


def jump_metrics(
    params: MonopodParameters,
    routing_points,
    *,
    body: BodyParameters | None = None,
    actuator: Actuator | None = None,
    settings: Settings | None = None,
    clamped: bool = False,
) -> JumpMetrics:
    """The metrics of :func:`simulate_jump`'s jump, without its trajectory's lists
    (what a sweep keeps)."""
    return _jump(params, routing_points, body, actuator, settings, clamped, keep=False)[0]


def _jump(params, routing_points, body, actuator, settings, clamped, *, keep: bool) -> tuple[JumpMetrics, Trajectory | None]:
    """A jump from a settled world of ``_SETTLED`` or a new one; the trajectory's lists
    are filled if ``keep``."""
    arguments = _arguments(params, routing_points, body, actuator, settings, clamped)
    key = _settle_key(arguments)
    robot, state = _SETTLED.pop(key, (None, None))
    if robot is not None:
        for name in ("actuator", "settings", "locals"):
            setattr(robot, name, arguments[name])
        pybullet.restoreState(stateId=state, physicsClientId=robot.client)
    else:
        robot = Monopod(params, routing_points, body=body, actuator=actuator, settings=settings, clamped=clamped)
        try:
            robot.settle()
            state = pybullet.saveState(physicsClientId=robot.client)
        except BaseException:
            robot.close()
            raise
    try:
        trajectory = Trajectory()
        log = robot._record(trajectory, True, None)
        series = robot._series(log)
        for name, values in series.items():
            # A diverged simulation shows here, before any metric is computed from it.
            as_array(values, values.shape, f"the simulated {name.replace('_', ' ')}", MAX_SCALAR)
        result = metrics_of_series(series, robot.total_mass)
        if keep:
            robot._fill(trajectory, series, log)
    except BaseException:
        _discard(robot, state)
        raise
    _SETTLED[key] = (robot, state)
    while len(_SETTLED) > _MAX_SETTLED:
        _discard(*_SETTLED.pop(next(iter(_SETTLED))))
    return result, trajectory if keep else None


#: Settled robots of this process that :func:`simulate_jump` built, each with its saved
#: settled state, by :func:`_settle_key`; only :func:`simulate_jump` ever holds them,
#: so nothing else can have changed their worlds.  The oldest beyond
#: ``_MAX_SETTLED`` is closed (a sweep uses one key; two leave room for a sweep that
#: alternates two time steps).
_SETTLED: dict[tuple, tuple[Monopod, int]] = {}
_MAX_SETTLED = 2


#: The fields of :class:`~repro.takuma.sim.scene.Settings` that only the run after firing uses; every other
#: one (a field added later too) is part of a settled world's key.
RUN_SETTINGS = ("duration", "frame_every", "wire")


def _settle_key(arguments: dict) -> tuple:
    """What the world and its settled state depend on: the robot, its body, the clamp,
    and the settings other than :data:`RUN_SETTINGS`."""
    settings = arguments["settings"]
    kept = tuple((name, getattr(settings, name)) for name in settings.__dataclass_fields__ if name not in RUN_SETTINGS)
    return (arguments["params"], arguments["body"], arguments["clamped"], kept)


def _discard(robot: Monopod, state: int) -> None:
    if robot.client is not None:
        try:
            pybullet.removeState(state, physicsClientId=robot.client)
        except pybullet.error:
            pass  # the world is gone already, and its saved states with it
    robot.close()


def plate_runs(params: MonopodParameters, routing_points, *, mount: str = "welded", **kwargs) -> tuple[Trajectory, Trajectory]:
    """The two runs of the virtual force plate (the paper's Fig. 5, trunk clamped at the
    jumping posture): under the tension, and the same run with (almost) none, which is
    the plate's zero reading (the paper's scale is tared with the robot on it).  Each
    trajectory's ``ground_force`` holds the force (world x, z) on the foot every step.

    ``mount="welded"``: the foot is bolted to a load cell, so the posture cannot
    change; ``"resting"``: the foot stands on the plate, held only by contact and
    friction, and may tip.
    """
    settings = plate_settings(kwargs, params)
    kwargs.pop("settings", None)
    return run_plate(Monopod, params, routing_points, mount, settings, **kwargs)


def force_plate(
    params: MonopodParameters, routing_points, *, mount: str = "welded", average_over: float = 0.2, **kwargs
) -> tuple[float, float]:
    """The virtual force plate's reading (:func:`plate_runs`, :func:`~repro.takuma.sim.scene.plate_reading`), over
    the last ``average_over`` s of the runs."""
    settings = plate_settings(kwargs, params)
    as_bounded(average_over, "average_over", 0.0, settings.duration, " s (the run's duration)", low_open=True)
    return plate_reading(*plate_runs(params, routing_points, mount=mount, **kwargs), average_over, settings)


def force_trace(
    params: MonopodParameters, routing_points, *, mount: str = "welded", sample_every: float = 0.1, **kwargs
) -> tuple[np.ndarray, np.ndarray]:
    """The force plate's reading over time, as the paper's Fig. 8 plots it: times (s from
    the moment the air is supplied) every ``sample_every`` s, and the force (Fx, Fy)
    the toe exerts at each (N, the paper's convention, the zero reading subtracted
    step by step)."""
    settings = plate_settings(kwargs, params)
    sample_every = as_bounded(sample_every, "sample_every", 0.0, settings.duration, " s (the run's duration)", low_open=True)
    loaded, zero = plate_runs(params, routing_points, mount=mount, **kwargs)
    time = np.asarray(loaded.time)
    every = max(1, int(round(sample_every / (time[1] - time[0]))))
    push = -(np.asarray(loaded.ground_force) - np.asarray(zero.ground_force))
    return time[::every], push[::every]
