"""Ozawa's three-joint grippers (§VI-A) in MuJoCo, with tendons MuJoCo implements itself.

The same fingers as :mod:`repro.ozawa.fingers.bullet` (PyBullet), from the same
objects (:class:`repro.ozawa.fingers.model.Finger`, :class:`repro.ozawa.fingers.scene.Body`,
:class:`~repro.ozawa.fingers.scene.Settings`, :class:`~repro.ozawa.fingers.scene.Cylinder`):
a fixed-base chain of box phalanges along +x, flexion hinges about +z.

Each tendon is a MuJoCo ``<spatial>`` tendon.  At every joint k where its Jacobian
entry ``J_ik`` is not zero it wraps a cylinder of radius ``|J_ik|`` on the joint
axis, on the side that the entry's sign says (as
:mod:`repro.ozawa.fingers.bullet`: a positive entry on the −y side, the side that
lengthens when the joint bends positively); a ``sidesite`` keeps it there.  Its
two sites at that joint (:data:`SITE_DISTANCE`, :data:`SITE_TURN`) keep it wrapped
over :data:`WRAP_RANGE_DEG` of bend, and while it is wrapped its length changes by
exactly ``J_ik`` per radian, the constant Jacobian of the paper (the tests check
it).  A zero entry between crossed joints passes through a site on the joint
axis, which no bend moves.

* an **active** tendon is pulled by a MuJoCo ``<position>`` actuator on the tendon
  with gain ``finger.servo`` and ``forcerange`` (−∞, 0]: the tension is
  ``max(0, K_a (L − c))`` for a control c.  The servo in series with the tendon of
  :meth:`Finger.active_tensions <repro.ozawa.fingers.model.Finger.active_tensions>`,
  ``max(0, K_a (J_a q + u))``, is that with ``c = L(0) − u``; the run sets c
  from the command u every step, and MuJoCo computes the tension and its forces;
* a **passive** tendon is a MuJoCo tendon spring of stiffness ``K_e`` with the
  dead band ``springlength = (0, L(0) − f_e0/K_e)``: no force while shorter than
  that, and ``f_e0 + K_e J_e q`` when longer, as
  :meth:`Finger.passive_tensions <repro.ozawa.fingers.model.Finger.passive_tensions>` clipped at zero;
* torsion springs and the joint damping are MuJoCo joint ``stiffness`` and
  ``damping``; gravity is off, as in the PyBullet model.

Choices not shared with PyBullet: MuJoCo's semi-implicit Euler integrates the joint
damping implicitly; the grasp cylinder's contact is a soft constraint (time
constant :data:`SOLREF_STEPS` steps); phalanges and cylinder both get
``body.friction``, so the pair has ``body.friction`` (MuJoCo takes the larger of
two geoms' coefficients at equal ``priority``), the pair's coefficient of the
PyBullet model (phalanx ``body.friction`` × cylinder 1.0, which PyBullet
multiplies); the phalanges collide only with the cylinder, as PyBullet's URDF
without self-collision; the wrapping cylinders collide with nothing.  Only the grippers (three flexion joints)
are built: the index finger's abduction joint turns about another axis, and its
tendons would need wrapping in three dimensions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.validate import as_angles, as_array, as_bounded, as_count, as_vector, describe
from repro.ozawa.fingers.model import MIN_TENSION, Finger
from repro.ozawa.fingers.scene import HOLD_TIME, MAX_DURATION, MAX_STEPS, RAMP_TIME, Body, Cylinder, Settings, ramp
from repro.ozawa.fingers.studies import MAX_ANGLE_DEG, check_finger, check_min_tension

#: Where a tendon's two sites sit at a joint it wraps, in radii of its pulley
#: from the joint axis: on the proximal link's axis, and on the distal link
#: :data:`SITE_TURN` off its axis (towards −y).  A MuJoCo tendon wraps a cylinder
#: only while the straight line between its sites would cut it; with these sites
#: that holds, and the length changes by exactly ``J_ik`` per radian, over the
#: bends :data:`WRAP_RANGE_DEG` of every joint for a tendon on either side (found by
#: scanning the bend in steps of 1°; the tests check random postures inside it).
#: The window is turned towards flexion, where the fingers work.
SITE_DISTANCE = 1.2

#: Angle (rad) of a tendon's distal site from the distal link's axis, about the joint.
SITE_TURN = -math.pi / 4

#: Bends (deg) of each joint between which every tendon stays wrapped.
WRAP_RANGE_DEG = (-44.0, 134.0)

#: Time constant of the grasp contact, in time steps (MuJoCo advises at least two).
SOLREF_STEPS = 2.0


def _f(value) -> str:
    return repr(float(value))


def _tendon_path(row, lengths) -> list[tuple[int, str, object]]:
    """The path of one tendon, base to tip: (body, kind, data) with bodies numbered 0
    (base) to 3 (distal phalanx); kind ``site`` (data: its position), ``side`` (the
    sidesite of the next wrap, on the body before the joint, on the wrap's side) or
    ``wrap`` (data: the radius of the cylinder on the body's joint)."""
    crossed = np.flatnonzero(np.abs(row) > 0)
    if crossed.size == 0:
        raise InvalidInputError("a tendon must cross at least one joint (its Jacobian row is zero)")
    path = []
    for k in range(int(crossed[0]), int(crossed[-1]) + 1):
        joint_x = lengths[k - 1] if k > 0 else 0.0  # joint k in the frame of the body before it
        value = float(row[k])
        if value == 0.0:
            # Through a site on the joint axis: no bend of joint k changes the length.
            path.append((k + 1, "site", (0.0, 0.0)))
            continue
        radius, side = abs(value), -math.copysign(1.0, value)
        distance = SITE_DISTANCE * radius
        path.append((k, "site", (joint_x - distance, 0.0)))
        path.append((k, "side", (joint_x, side * 2 * radius)))
        path.append((k + 1, "wrap", radius))
        path.append((k + 1, "site", (distance * math.cos(SITE_TURN), distance * math.sin(SITE_TURN))))
    return path


def mjcf(finger: Finger, *, body: Body | None = None, cylinder: Cylinder | None = None, settings: Settings | None = None) -> str:
    """The MJCF text of a gripper (three flexion joints) with its tendons, actuators and
    springs (see the module docstring), and optionally the grasp cylinder."""
    finger = check_finger(finger)
    body = Body() if body is None else body
    settings = Settings() if settings is None else settings
    checks = (("body", body, Body), ("settings", settings, Settings), ("cylinder", cylinder, (Cylinder, type(None))))
    for name, value, kind in checks:
        if not isinstance(value, kind):
            raise InvalidInputError(f"{name} must be a {name.capitalize()}, got {describe(value)}")
    if finger.joints != 3:
        raise InvalidInputError(f"the MuJoCo model holds the grippers (3 flexion joints), got {finger.joints} joints")
    lengths = body.lengths
    rows = np.vstack((finger.active, finger.passive))
    elements_of = {b: [] for b in range(4)}
    tendon_paths = []
    for i, row in enumerate(rows):
        elements, side_name = [], None
        for n, (index, kind, data) in enumerate(_tendon_path(row, lengths)):
            name = f"t{i}_{kind}{n}"
            if kind == "site":
                elements_of[index].append(f'<site name="{name}" pos="{_f(data[0])} {_f(data[1])} 0"/>')
                elements.append(f'<site site="{name}"/>')
            elif kind == "side":
                elements_of[index].append(f'<site name="{name}" pos="{_f(data[0])} {_f(data[1])} 0"/>')
                side_name = name
            else:
                elements_of[index].append(
                    f'<geom name="{name}" type="cylinder" size="{_f(data)} {_f(body.width / 2)}" contype="0" '
                    'conaffinity="0" group="3" mass="0"/>'
                )
                elements.append(f'<geom geom="{name}" sidesite="{side_name}"/>')
        tendon_paths.append(elements)
    masses = body.masses()
    nested = ""
    for k in range(3, 0, -1):
        length, mass = lengths[k - 1], masses[k - 1]
        ixx = mass * (body.width**2 + body.thickness**2) / 12
        iyy = mass * (length**2 + body.width**2) / 12
        izz = mass * (length**2 + body.thickness**2) / 12
        offset = lengths[k - 2] if k > 1 else 0.0
        nested = (
            f'<body name="phalanx{k}" pos="{_f(offset)} 0 0">'
            f'<joint name="flexion{k}" type="hinge" axis="0 0 1" stiffness="{_f(finger.torsion[k - 1])}" '
            f'damping="{_f(body.damping)}" range="-3 3"/>'
            f'<inertial pos="{_f(length / 2)} 0 0" mass="{_f(mass)}" diaginertia="{_f(ixx)} {_f(iyy)} {_f(izz)}"/>'
            f'<geom type="box" pos="{_f(length / 2)} 0 0" size="{_f(length / 2)} {_f(body.thickness / 2)} {_f(body.width / 2)}" '
            f'friction="{_f(body.friction)} 0.005 0.0001" contype="2" conaffinity="1"/>'
            f"{''.join(elements_of[k])}{nested}</body>"
        )
    obstacle = ""
    if cylinder is not None:
        obstacle = (
            f'<geom name="obstacle" type="cylinder" pos="{_f(cylinder.x)} {_f(cylinder.y)} 0" '
            f'size="{_f(cylinder.radius)} 0.025" friction="{_f(body.friction)} 0.005 0.0001" contype="1" conaffinity="2"/>'
        )
    count = len(finger.active)
    tendons = []
    for i, elements in enumerate(tendon_paths):
        # A passive tendon's spring; its free length, which needs the tendon's length on
        # the straight finger, is set by MujocoFinger once MuJoCo has computed that length.
        spring = f' stiffness="{_f(finger.passive_stiffness[i - count])}" springlength="0 0"' if i >= count else ""
        tendons.append(f'<spatial name="tendon{i}"{spring}>{"".join(elements)}</spatial>')
    actuators = "".join(
        f'<position name="servo{i}" tendon="tendon{i}" kp="{_f(finger.servo)}" forcelimited="true" '
        f'forcerange="-1e6 0" ctrllimited="false"/>'
        for i in range(count)
    )
    return (
        '<mujoco model="finger"><compiler angle="radian" autolimits="true"/>'
        f'<option timestep="{_f(settings.timestep)}" gravity="0 0 0" integrator="Euler"/>'
        f'<default><geom solref="{_f(SOLREF_STEPS * settings.timestep)} 1"/></default>'
        f"<worldbody>{''.join(elements_of[0])}{obstacle}{nested}</worldbody>"
        f"<tendon>{''.join(tendons)}</tendon><actuator>{actuators}</actuator></mujoco>"
    )


@dataclass
class Run:
    """What a MuJoCo finger run records (SI units), as
    :class:`repro.ozawa.fingers.bullet.Run` names them: times, joint angles, active
    and passive tensions, the command, and the phalanges touching the obstacle."""

    time: list = field(default_factory=list)
    q: list = field(default_factory=list)
    active: list = field(default_factory=list)
    passive: list = field(default_factory=list)
    command: list = field(default_factory=list)
    contacts: list = field(default_factory=list)

    def arrays(self) -> dict:
        return {name: np.asarray(getattr(self, name)) for name in ("time", "q", "active", "passive", "command")}


class MujocoFinger:
    """A gripper in MuJoCo (see the module docstring), straight and at rest."""

    def __init__(self, finger: Finger, *, body: Body | None = None, cylinder: Cylinder | None = None,
                 settings: Settings | None = None):  # fmt: skip
        self.finger = check_finger(finger)
        self.body = Body() if body is None else body
        self.settings = Settings() if settings is None else settings
        self.model = mujoco.MjModel.from_xml_string(mjcf(finger, body=self.body, cylinder=cylinder, settings=self.settings))
        self.data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, self.data)
        #: Every tendon's length on the straight finger (m), MuJoCo's.
        self.straight = np.array(self.data.ten_length)
        count = len(finger.active)
        for j in range(len(finger.passive)):
            # Tension f_e0 + K_e (L − L(0)) when taut: free length L(0) − f_e0 / K_e.
            free = self.straight[count + j] - finger.pretension[j] / finger.passive_stiffness[j]
            self.model.tendon_lengthspring[count + j] = (0.0, free)
        self.obstacle = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, "obstacle") if cylinder is not None else -1
        self.phalanges = [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, f"phalanx{k}") for k in (1, 2, 3)]

    def tendon_jacobian(self) -> np.ndarray:
        """MuJoCo's tendon Jacobian ∂L/∂q at the present posture (tendons × joints; MuJoCo
        stores it sparse)."""
        m, d = self.model, self.data
        jacobian = np.zeros((m.ntendon, m.nv))
        for i in range(m.ntendon):
            start, count = m.ten_J_rowadr[i], m.ten_J_rownnz[i]
            jacobian[i, m.ten_J_colind[start : start + count]] = d.ten_J[start : start + count]
        return jacobian

    def tensions(self) -> tuple[np.ndarray, np.ndarray]:
        """Active tensions (minus MuJoCo's actuator forces) and passive tensions (minus the
        tendon springs' forces along the tendon), N, at the last computed state."""
        m, d = self.model, self.data
        count = len(self.finger.active)
        active = -np.array(d.actuator_force[:count])
        lengths = np.array(d.ten_length[count:])
        free = m.tendon_lengthspring[count:, 1]
        passive = np.maximum(0.0, m.tendon_stiffness[count:] * (lengths - free))
        return active, passive

    def run(self, command, duration: float) -> Run:
        """Simulate ``duration`` s under ``command(t)`` (the actuator command u, m, one per
        active tendon): every step the servo's control is ``L(0) − u``.

        As in :meth:`repro.ozawa.fingers.bullet.FingerWorld.run`, ``duration`` lies in
        (0, :data:`~repro.ozawa.fingers.scene.MAX_DURATION`] and takes from one to
        :data:`~repro.ozawa.fingers.scene.MAX_STEPS` steps, and every command is
        checked as it comes (one entry per active tendon, within
        ±:data:`~repro.common.validate.MAX_VALUE` m): MuJoCo would take a NaN, warn that the
        simulation is unstable, reset the state and carry on."""
        if not callable(command):
            raise InvalidInputError(f"command must be a function of the time, got {describe(command)}")
        duration = as_bounded(duration, "duration", 0.0, MAX_DURATION, " s", low_open=True)
        m, d = self.model, self.data
        dt = self.settings.timestep
        count = len(self.finger.active)
        steps = int(round(duration / dt))
        if not 1 <= steps <= MAX_STEPS:
            raise InvalidInputError(f"duration {duration!r} s must take from one to {MAX_STEPS} steps of {dt:g} s")
        run = Run()
        for k in range(steps + 1):
            time = k * dt
            u = as_vector(command(time), count, "command(t)")
            d.ctrl[:count] = self.straight[:count] - u
            mujoco.mj_step1(m, d)
            mujoco.mj_fwdActuation(m, d)
            if k % self.settings.record_every == 0 or k == steps:
                active, passive = self.tensions()
                run.time.append(time)
                run.q.append(np.array(d.qpos))
                run.active.append(active)
                run.passive.append(passive)
                run.command.append(u)
                run.contacts.append(self.touching())
            if k == steps:
                break
            mujoco.mj_step2(m, d)
        return run

    def set_posture(self, q) -> None:
        """Put the finger at joint angles ``q`` (rad), at rest, and compute what depends on
        the posture (MuJoCo's ``mj_forward``): its tendons' lengths and Jacobian."""
        self.data.qpos[:] = as_angles(q, self.model.nq, "q")
        self.data.qvel[:] = 0.0
        mujoco.mj_forward(self.model, self.data)

    def contact_frictions(self) -> list[float]:
        """The sliding friction MuJoCo combined for each contact at the present state (the
        pair's coefficient it uses, one entry a contact)."""
        d = self.data
        return [float(d.contact[i].friction[0]) for i in range(d.ncon)]

    def touching(self) -> list[int]:
        """Phalanges (0, 1, 2) in contact with the obstacle at the present state."""
        d = self.data
        if self.obstacle < 0:
            return []
        links = set()
        for i in range(d.ncon):
            contact = d.contact[i]
            if self.obstacle in (contact.geom1, contact.geom2):
                other = contact.geom2 if contact.geom1 == self.obstacle else contact.geom1
                body_id = self.model.geom_bodyid[other]
                if body_id in self.phalanges:
                    links.add(self.phalanges.index(body_id))
        return sorted(links)


def bend(finger: Finger, target_deg, *, cylinder: Cylinder | None = None, body: Body | None = None,
         settings: Settings | None = None, min_tension: float = MIN_TENSION) -> Run:  # fmt: skip
    """The bend of :func:`repro.ozawa.fingers.bullet.bend` in MuJoCo: straight and at rest
    under the command that holds q = 0, the command ramped over
    :data:`~repro.ozawa.fingers.scene.RAMP_TIME` to the one that holds ``target_deg``
    (one angle for all joints), then held for ``HOLD_TIME`` (of that module)."""
    finger = check_finger(finger)
    target = as_array(target_deg, None, "target_deg", MAX_ANGLE_DEG, " deg")
    if target.shape not in ((), (1,), (finger.joints,)):
        raise InvalidInputError(f"target_deg must be one angle or {finger.joints}, got shape {target.shape}")
    min_tension = check_min_tension(min_tension)
    target = np.radians(np.broadcast_to(target, (finger.joints,)))
    start = finger.command_for(np.zeros(finger.joints), min_tension)
    end = finger.command_for(target, min_tension)
    world = MujocoFinger(finger, body=body, cylinder=cylinder, settings=settings)
    return world.run(ramp(start, end, RAMP_TIME), RAMP_TIME + HOLD_TIME)


def grasp_frictions(finger: Finger, cylinder: Cylinder, *, body: Body | None = None, bend_deg: float = 90.0,
                    steps: int = 400) -> set[float]:  # fmt: skip
    """The friction coefficients MuJoCo uses between ``finger``'s phalanges (``body``) and
    ``cylinder``: the servos pulled towards a bend of ``bend_deg`` (every joint) for
    ``steps`` steps, until the phalanges touch, and the coefficient of every contact
    met on the way."""
    finger = check_finger(finger)
    if not isinstance(cylinder, Cylinder):
        raise InvalidInputError(f"cylinder must be a Cylinder, got {describe(cylinder)}")
    target = np.full(finger.joints, np.radians(as_bounded(bend_deg, "bend_deg", -MAX_ANGLE_DEG, MAX_ANGLE_DEG, " deg")))
    steps = as_count(steps, "steps", 1, MAX_STEPS)
    world = MujocoFinger(finger, body=body, cylinder=cylinder)
    count = len(finger.active)
    used = set()
    for _ in range(steps):
        world.data.ctrl[:count] = world.straight[:count] - finger.command_for(target)
        mujoco.mj_step(world.model, world.data)
        used.update(world.contact_frictions())
    return used
