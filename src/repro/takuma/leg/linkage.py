"""The simulated leg of N ≥ 2 joints: a list of links with their mass properties, the
joint limits and the sole, engine apart, and its URDF.

A :class:`Linkage` is what both engines (:mod:`repro.takuma.sim.bullet`,
:mod:`repro.takuma.sim.mujoco`) build: N + 1 links from the base (the trunk, which
carries the actuator and P0) to the last link (the foot, whose sole runs from the toe
at its tip back ``heel`` along it), N revolute joints.  Frames as in
:mod:`repro.takuma.leg.model`, for any N: the base's body frame at the top of the base
with its axis along −y, each other link's at its proximal joint, hanging along −y when
its joint angle is zero; link i's joint lies ``lengths[i - 1]`` down the previous
link's axis.

Takuma's monopod is one linkage (:func:`repro.takuma.leg.body.monopod_linkage`, from
:class:`~repro.takuma.leg.model.MonopodParameters` and
:class:`~repro.takuma.leg.body.BodyParameters`), a robot description file another
(:meth:`repro.takuma.leg.robotfile.Robot.linkage`); both go through :func:`build`,
which fills in the defaults of what is not stated:

* centres of mass: the intermediate links' at their middles, the last link's at the
  middle of its sole, the base's on its axis where it puts the whole-body centre of
  mass over the toe at the jumping posture (§3.1);
* inertias about the centre of mass: each link a uniform bar of its length (the last
  link: of its sole) and of ``link_width``, m (l² + w²) / 12;
* joint limits: the monopod's :data:`JOINT_LIMITS` for three
  joints, otherwise the jumping posture ± :data:`DEFAULT_LIMIT_MARGIN`.

The kinematics here repeat those of :mod:`repro.takuma.leg.model` for N joints with
the same floating-point operations in the same order, so that the monopod built here
is, to the last bit, the monopod :func:`repro.takuma.leg.body.urdf` always built.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.geometry import rotation
from repro.common.validate import MAX_JOINT_ANGLE, as_array, as_bounded, as_points, describe
from repro.takuma.leg.chain import MAX_CHAIN_JOINTS as MAX_JOINTS
from repro.takuma.leg.model import MAX_LENGTH, check_tension

#: Fewest joints of a simulated leg (most: :data:`repro.takuma.leg.chain.MAX_CHAIN_JOINTS`).
MIN_JOINTS = 2

#: Joint limits (rad) of the monopod's hip, knee and ankle.  The knee cannot over-extend past
#: straight (0); the others leave the push-off free and stop the leg folding
#: through itself on landing.
JOINT_LIMITS = ((-0.6, 2.4), (-2.6, 0.0), (0.4, 2.9))

#: Largest mass of one link (kg).  The robot weighs 113 g and its cylinder pulls
#: at most 20 N, which holds up 2 kg against gravity: a link of more than 10 kg is
#: no robot that actuator drives.
MAX_LINK_MASS = 10.0

#: Largest moment of inertia of one link about its centre of mass (kg·m²): a link of
#: :data:`MAX_LINK_MASS` all of it :data:`~repro.takuma.leg.model.MAX_LENGTH` from its
#: centre of mass; the monopod's links have 10⁻⁶ to 10⁻⁴ kg·m².
MAX_LINK_INERTIA = MAX_LINK_MASS * MAX_LENGTH**2

#: Largest ground friction coefficient: real pairs of materials stay below about 2
#: (rubber on a clean, dry bench reaches 1–2; the robustness study goes to 2).
MAX_FRICTION = 10.0

#: The joint limits of a leg of N ≠ 3 joints that states none (rad): its jumping
#: posture ± this margin.  The monopod's limits lie 0.74 to 1.76 rad from its
#: jumping posture; a push extends each joint by a few tenths of a radian before
#: lift-off, which a margin of one radian leaves free, while the limits still stop
#: the leg folding through itself on landing.
DEFAULT_LIMIT_MARGIN = 1.0

#: The monopod's link and joint names, in the URDF and the MJCF.
MONOPOD_LINKS = ("trunk", "thigh", "shank", "foot")
MONOPOD_JOINTS = ("hip", "knee", "ankle")


@dataclass(frozen=True)
class Linkage:
    """A simulated leg (SI units): ``lengths`` l0…lN (the base's from its top to J1, each
    other from its joint to the next, the last to its tip, the toe), the jumping
    ``posture`` θ1…θN, the actuator's ``tension``, the sole's length ``heel`` from the toe
    back along the last link, and per link its ``masses``, ``coms`` ((x, y) in its body
    frame), ``inertias`` (about the centre of mass, about the joints' axis), with the
    N joints' ``limits`` ((low, high), rad) and the contact (``link_width``,
    ``sole_thickness``, ``friction``).  Use :func:`build` to fill in the defaults."""

    lengths: tuple[float, ...]
    posture: tuple[float, ...]
    tension: float
    heel: float
    masses: tuple[float, ...]
    coms: tuple[tuple[float, float], ...]
    inertias: tuple[float, ...]
    limits: tuple[tuple[float, float], ...]
    link_width: float = 0.02
    sole_thickness: float = 0.004
    friction: float = 1.0

    def __post_init__(self):
        links = len(self.lengths) if isinstance(self.lengths, tuple) else 0
        if not MIN_JOINTS + 1 <= links <= MAX_JOINTS + 1:
            raise InvalidInputError(f"lengths must be a tuple of {MIN_JOINTS + 1} to {MAX_JOINTS + 1} link lengths, "
                                    f"got {describe(self.lengths)}")  # fmt: skip
        n = links - 1
        as_array(self.lengths, (n + 1,), "lengths", MAX_LENGTH, " m", low=0.0, low_open=True)
        as_array(self.posture, (n,), "posture", MAX_JOINT_ANGLE, " rad")
        check_tension(self.tension)
        as_bounded(self.heel, "heel", 0.0, MAX_LENGTH, " m", low_open=True)
        as_array(self.masses, (n + 1,), "masses", MAX_LINK_MASS, " kg", low=0.0, low_open=True)
        as_array(self.coms, (n + 1, 2), "coms", MAX_LENGTH, " m")
        as_array(self.inertias, (n + 1,), "inertias", MAX_LINK_INERTIA, " kg·m²", low=0.0, low_open=True)
        limits = as_array(self.limits, (n, 2), "limits", MAX_JOINT_ANGLE, " rad")
        for k, ((low, high), angle) in enumerate(zip(limits, self.posture), start=1):
            if not low < high:
                raise InvalidInputError(f"joint {k}'s limits must have low < high, got [{low:g}, {high:g}] rad")
            if not low <= angle <= high:
                raise InvalidInputError(f"the jumping posture's θ{k} = {angle:g} rad lies outside joint {k}'s limits "
                                        f"[{low:g}, {high:g}] rad")  # fmt: skip
        for name in ("link_width", "sole_thickness"):
            as_bounded(getattr(self, name), name, 0.0, MAX_LENGTH, " m", low_open=True)
        as_bounded(self.friction, "friction", 0.0, MAX_FRICTION)

    @property
    def joints(self) -> int:
        """N, the number of joints."""
        return len(self.posture)

    @property
    def link_names(self) -> tuple[str, ...]:
        """The links' names in the models: the monopod's for three joints, else ``link0``…``linkN``."""
        return MONOPOD_LINKS if self.joints == 3 else tuple(f"link{i}" for i in range(self.joints + 1))

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The joints' names in the MJCF: the monopod's for three joints, else ``j1``…``jN``."""
        return MONOPOD_JOINTS if self.joints == 3 else tuple(f"j{i}" for i in range(1, self.joints + 1))

    def points_on_links(self, points_0) -> np.ndarray:
        """Body-frame coordinates of P0…PN ((N+1)×2; P_i on link i) for points given in Σ0 at
        the jumping posture (:func:`repro.takuma.leg.body.pulley_locals` for any N)."""
        n = self.joints
        points_0 = as_points(points_0, n + 1, "routing points")
        phi = np.concatenate(([0.0], np.cumsum(self.posture)))
        origins = np.vstack((np.zeros(2), _joint_positions(self.posture, self.lengths)[:n]))
        return np.array([rotation(-phi[i]) @ (points_0[i] - origins[i]) for i in range(n + 1)])

    def ground_clearance(self) -> tuple[float, int]:
        """How far (m) the lowest corner of the links' bars (every link but the last, each a
        box of ``link_width`` / 2 across its axis) stands above the ground at the jumping
        posture, the sole flat on the ground, and the link it belongs to.  A bar at or below
        the ground would hold the robot up and read on the force plate."""
        n = self.joints
        ends = np.vstack((np.zeros(2), _joint_positions(self.posture, self.lengths)[:n]))
        ends_k = np.array([_to_k(point, self.posture, self.lengths) for point in ends])
        lowest, link = np.inf, 0
        for i in range(n):
            a, b = ends_k[i], ends_k[i + 1]
            d = (b - a) / np.hypot(*(b - a))
            offset = np.array([-d[1], d[0]]) * (self.link_width / 4.0)
            low = min(a[1] - abs(offset[1]), b[1] - abs(offset[1]))
            if low < lowest:
                lowest, link = low, i
        return float(lowest + self.sole_thickness), link

    def toe(self) -> np.ndarray:
        """The toe (the last link's tip) in Σ0 at the jumping posture."""
        return _joint_positions(self.posture, self.lengths)[-1]


def _joint_positions(theta, lengths) -> np.ndarray:
    """J1…JN and the tip of the last link in Σ0 at ``theta`` (rows), for ``lengths`` l0…lN
    (:func:`repro.takuma.leg.model.joint_positions` for any N, with its operations)."""
    theta = np.asarray(theta, dtype=float)
    lengths = np.asarray(lengths, dtype=float)
    phi = np.concatenate(([0.0], np.cumsum(theta)))[1:]
    steps = lengths[1:][:, None] * np.column_stack((np.sin(phi), -np.cos(phi)))
    base = np.array([0.0, -lengths[0]])
    return np.vstack((base, base + np.cumsum(steps, axis=0)))


def _to_k(point, theta, lengths) -> np.ndarray:
    """A Σ0 point in Σk (:func:`repro.takuma.leg.model.sigma0_to_sigma_k` for any N)."""
    phi = float(np.sum(theta))
    rot = np.array([[np.sin(phi), np.cos(phi)], [-np.cos(phi), np.sin(phi)]])
    return (point - _joint_positions(theta, lengths)[-1]) @ rot


def _default_coms(lengths, heel: float, base_distance: float) -> list[list[float]]:
    """The default centres of mass (body frames): the base's ``base_distance`` up its axis
    from J1, the intermediate links' at their middles, the last link's at the middle of
    its sole (:func:`repro.takuma.leg.body.link_coms` for any N)."""
    lengths = list(lengths)
    middle = [[0.0, -length / 2] for length in lengths[1:-1]]
    return [[0.0, -lengths[0] + base_distance], *middle, [0.0, -lengths[-1] + (heel / 2.0)]]


def _base_com_distance(lengths, posture, masses, coms) -> float:
    """Distance from J1 up the base's axis of the base's centre of mass that puts the
    whole-body centre of mass over the toe at ``posture`` (§3.1), the other links' centres
    of mass at ``coms`` (the base's entry is ignored).  Raises when none on the base does
    (:func:`repro.takuma.leg.body.trunk_com_distance` for any N)."""
    theta = np.asarray(posture, dtype=float)
    n = len(theta)
    joints = _joint_positions(theta, lengths)
    phi = np.concatenate(([0.0], np.cumsum(theta)))
    origins = np.vstack(([0.0, 0.0], joints[:n]))

    def com_x_k(distance: float) -> float:
        placed = [np.array([0.0, -lengths[0] + distance]), *(np.asarray(c, dtype=float) for c in coms[1:])]
        world = [origins[i] + rotation(phi[i]) @ placed[i] for i in range(n + 1)]
        com = np.average(world, axis=0, weights=np.asarray(masses, dtype=float))
        return float(_to_k(com, theta, lengths)[0])

    # x_k of the centre of mass is affine in the distance: two evaluations solve it.
    a, b = com_x_k(0.0), com_x_k(1.0)
    if abs(b - a) < 1e-12:
        raise InvalidInputError("at the jumping posture the base's centre of mass cannot move the body's over the toe")
    distance = -a / (b - a)
    if not 0.0 <= distance <= lengths[0]:
        raise InvalidInputError(
            f"no centre of mass on the base's axis puts the body's centre of mass over the toe (it would sit "
            f"{distance:.4g} m above J1 along a {lengths[0]:g} m base): state the base's com"
        )
    return float(distance)


def build(lengths, posture, tension: float, heel: float, masses, *, coms=None, inertias=None, limits=None,
          link_width: float = 0.02, sole_thickness: float = 0.004, friction: float = 1.0) -> Linkage:  # fmt: skip
    """A :class:`Linkage` with the defaults of the module's docstring for every centre of
    mass, inertia or limits left ``None`` (``coms`` and ``inertias`` may also hold
    ``None`` entries: those links take the default)."""
    posture = as_array(posture, None, "posture", MAX_JOINT_ANGLE, " rad")
    n = posture.size
    if posture.ndim != 1 or not MIN_JOINTS <= n <= MAX_JOINTS:
        raise InvalidInputError(f"posture must hold {MIN_JOINTS} to {MAX_JOINTS} joint angles, got shape {posture.shape}")
    lengths = as_array(lengths, (n + 1,), "lengths", MAX_LENGTH, " m", low=0.0, low_open=True)
    masses = as_array(masses, (n + 1,), "masses", MAX_LINK_MASS, " kg", low=0.0, low_open=True)
    as_bounded(heel, "heel", 0.0, MAX_LENGTH, " m", low_open=True)
    as_bounded(link_width, "link_width", 0.0, MAX_LENGTH, " m", low_open=True)
    lengths, posture = tuple(map(float, lengths)), tuple(map(float, posture))
    coms = [None] * (n + 1) if coms is None else list(coms)
    inertias = [None] * (n + 1) if inertias is None else list(inertias)
    if len(coms) != n + 1 or len(inertias) != n + 1:
        raise InvalidInputError(f"coms and inertias must have {n + 1} entries (None: the default), got "
                                f"{len(coms)} and {len(inertias)}")  # fmt: skip
    coms = [None if c is None else as_array(c, (2,), f"coms[{i}]", MAX_LENGTH, " m") for i, c in enumerate(coms)]
    inertias = [None if v is None else as_bounded(v, f"inertias[{i}]", 0.0, MAX_LINK_INERTIA, " kg·m²", low_open=True)
                for i, v in enumerate(inertias)]  # fmt: skip
    if limits is not None:
        limits = as_array(limits, (n, 2), "limits", MAX_JOINT_ANGLE, " rad").tolist()
    # The defaults of the links other than the base do not depend on the base's.
    placed = _default_coms(lengths, heel, 0.0)
    placed = [placed[i] if coms[i] is None else list(map(float, coms[i])) for i in range(n + 1)]
    if coms[0] is None:
        placed[0] = _default_coms(lengths, heel, _base_com_distance(lengths, posture, masses, placed))[0]
    bars = (*lengths[:-1], heel)  # each link a bar of its length, the last one of its sole
    inertias = [m * (length**2 + link_width**2) / 12.0 if i is None else float(i) for m, length, i in
                zip(masses, bars, inertias)]  # fmt: skip
    if limits is None:
        limits = JOINT_LIMITS if n == 3 else [(a - DEFAULT_LIMIT_MARGIN, a + DEFAULT_LIMIT_MARGIN) for a in posture]
    return Linkage(
        lengths, posture, float(tension), float(heel), tuple(map(float, masses)), tuple(tuple(c) for c in placed),
        tuple(inertias), tuple((float(lo), float(hi)) for lo, hi in limits), float(link_width), float(sole_thickness),
        float(friction),
    )  # fmt: skip


def _xyz(point) -> str:
    """Model (x, y) in a body frame → URDF 'x y z' (y becomes z)."""
    return f"{point[0]:.12g} 0 {point[1]:.12g}"


def _box(centre, size) -> str:
    return f'<collision><origin xyz="{_xyz(centre)}"/><geometry><box size="{size}"/></geometry></collision>'


def linkage_urdf(leg: Linkage, *, planar_base: bool = True) -> str:
    """The URDF of ``leg``: its links in order, each a bar along its axis (so that a fall
    hits the ground) and the last one its sole, then its joints.

    With ``planar_base`` the base hangs from the world through prismatic x, prismatic
    z and a pitch joint (PyBullet has no planar joint); without it the base is the
    fixed base (the clamped set-up of the paper's Fig. 5).
    """
    if not isinstance(leg, Linkage):
        raise InvalidInputError(f"leg must be a Linkage, got {describe(leg)}")
    if not isinstance(planar_base, (bool, np.bool_)):
        raise InvalidInputError(f"planar_base must be true or false, got {describe(planar_base)}")
    w, n, names = leg.link_width, leg.joints, leg.link_names
    links = []
    for i, (name, mass, com, inertia) in enumerate(zip(names, leg.masses, leg.coms, leg.inertias)):
        if i < n:
            length = leg.lengths[i]
            collision = _box((0.0, -length / 2.0), f"{w / 2:.12g} {w:.12g} {length:.12g}")
        else:
            # The sole: from the toe (y = -l_N) to the heel, its top face on the Yk = 0 line
            # (Yk is the last link frame's +x), so the box lies on the -x side.
            centre = (-leg.sole_thickness / 2.0, -leg.lengths[n] + leg.heel / 2.0)
            collision = _box(centre, f"{leg.sole_thickness:.12g} {w:.12g} {leg.heel:.12g}")
        links.append(
            f'<link name="{name}"><inertial><origin xyz="{_xyz(com)}"/><mass value="{mass:.12g}"/>'
            f'<inertia ixx="{inertia:.12g}" iyy="{inertia:.12g}" izz="{inertia:.12g}" ixy="0" ixz="0" iyz="0"/>'
            f"</inertial>{collision}</link>"
        )
    joints = []
    for i, (low, high) in enumerate(leg.limits):
        parent, child = names[i], names[i + 1]
        joints.append(
            f'<joint name="{child}_joint" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{_xyz((0, -leg.lengths[i]))}"/><axis xyz="0 -1 0"/>'
            f'<limit lower="{low}" upper="{high}" effort="0" velocity="1000"/></joint>'
        )
    base = ""
    if planar_base:
        tiny = '<inertial><mass value="1e-6"/><inertia ixx="1e-10" iyy="1e-10" izz="1e-10" ixy="0" ixz="0" iyz="0"/></inertial>'
        base = (
            f'<link name="world"/><link name="slider_x">{tiny}</link><link name="slider_z">{tiny}</link>'
            '<joint name="x" type="prismatic"><parent link="world"/><child link="slider_x"/><axis xyz="1 0 0"/>'
            '<limit lower="-10" upper="10" effort="0" velocity="1000"/></joint>'
            '<joint name="z" type="prismatic"><parent link="slider_x"/><child link="slider_z"/><axis xyz="0 0 1"/>'
            '<limit lower="-10" upper="10" effort="0" velocity="1000"/></joint>'
            f'<joint name="pitch" type="continuous"><parent link="slider_z"/><child link="{names[0]}"/>'
            '<axis xyz="0 -1 0"/><limit effort="0" velocity="1000"/></joint>'
        )
    return f'<?xml version="1.0"?><robot name="monopod">{base}{"".join(links)}{"".join(joints)}</robot>'

