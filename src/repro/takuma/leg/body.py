"""The physical monopod for the simulation: masses, inertias, contact and the URDF.

Link lengths, posture and pulley positions come from the static model
(:class:`repro.takuma.leg.model.MonopodParameters`); this module only adds what the paper
does not state, all in :class:`BodyParameters`.

World frame: x forward (towards the toe), z up, the robot moving in the x–z
plane.  The book's planar model uses (x, y) with counter-clockwise angles; it
maps to the world as (x, y) → (x, z), and every revolute joint turns about −y so
that a positive joint angle is counter-clockwise in the x–z plane, as θ is.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.geometry import rotation
from repro.common.validate import MAX_SCALAR, as_bounded, as_points, as_posture, describe
from repro.takuma.leg.model import (
    FOOT,
    MAX_LENGTH,
    SHANK,
    THIGH,
    TRUNK,
    MonopodParameters,
    joint_positions,
    sigma0_to_sigma_k,
    to_link,
)

#: Joint limits (rad) of hip, knee and ankle.  The knee cannot over-extend past
#: straight (0); the others leave the push-off free and stop the leg folding
#: through itself on landing.
JOINT_LIMITS = ((-0.6, 2.4), (-2.6, 0.0), (0.4, 2.9))

#: Largest mass of one link (kg).  The robot weighs 113 g and its cylinder pulls
#: at most 20 N, which holds up 2 kg against gravity: a link of more than 10 kg is
#: no robot that actuator drives.
MAX_LINK_MASS = 10.0

#: Largest ground friction coefficient: real pairs of materials stay below about 2
#: (rubber on a clean, dry bench reaches 1–2; the robustness study goes to 2).
MAX_FRICTION = 10.0


@dataclass(frozen=True)
class BodyParameters:
    """Mass properties and contact of the simulated robot (SI units).

    Not in the paper; chosen for 3D-printed ABS/PLA links (§2.4):

    * thigh 15 g, shank 12 g: printed beams of about 110 mm and 100 mm with
      pulley brackets; foot 6 g: a 60 mm sole from heel anchor to toe;
    * trunk 80 g: the printed frame plus the SMC CDUJB6-20DM cylinder, its
      fittings and tube, which it carries;
    * each link a uniform bar of ``link_width`` (20 mm), so its inertia about its
      centre of mass is m (l² + w²) / 12;
    * the thigh, shank and foot have their centres of mass at their middles; the
      trunk's lies on its axis at the distance from the hip that puts the
      whole-body centre of mass over the toe at the jumping posture, the
      condition of §3.1 (:func:`trunk_com_distance`);
    * ground friction 1.0 (rubber-soled foot on a bench), restitution 0.
    """

    trunk_mass: float = 0.080
    thigh_mass: float = 0.015
    shank_mass: float = 0.012
    foot_mass: float = 0.006
    link_width: float = 0.02
    sole_thickness: float = 0.004
    friction: float = 1.0

    def __post_init__(self):
        for name in ("trunk_mass", "thigh_mass", "shank_mass", "foot_mass"):
            as_bounded(getattr(self, name), name, 0.0, MAX_LINK_MASS, " kg", low_open=True)
        for name in ("link_width", "sole_thickness"):
            as_bounded(getattr(self, name), name, 0.0, MAX_LENGTH, " m", low_open=True)
        as_bounded(self.friction, "friction", 0.0, MAX_FRICTION)

    @property
    def masses(self) -> np.ndarray:
        return np.array([self.trunk_mass, self.thigh_mass, self.shank_mass, self.foot_mass])

    def scaled(self, factor: float) -> "BodyParameters":
        """All four masses multiplied by ``factor`` (for the robustness study)."""
        factor = as_bounded(factor, "mass factor", 0.0, MAX_SCALAR, low_open=True)
        return replace(
            self,
            trunk_mass=self.trunk_mass * factor,
            thigh_mass=self.thigh_mass * factor,
            shank_mass=self.shank_mass * factor,
            foot_mass=self.foot_mass * factor,
        )


def heel_length(params: MonopodParameters) -> float:
    """Length of the sole from the toe back to the heel anchor P3 (m)."""
    _check_objects(params)
    return float(-params.p3_k[0])


def _check_objects(params, body=None, *, body_given: bool = False) -> None:
    """Refuse a ``params`` that is not a MonopodParameters (and, when ``body_given``, a
    ``body`` that is not a BodyParameters), naming it."""
    if not isinstance(params, MonopodParameters):
        raise InvalidInputError(f"params must be MonopodParameters, got {describe(params)}")
    if body_given and not isinstance(body, BodyParameters):
        raise InvalidInputError(f"body must be BodyParameters, got {describe(body)}")


def link_coms(params: MonopodParameters, trunk_distance: float) -> np.ndarray:
    """Centres of mass of trunk, thigh, shank and foot in their body frames (model x, y).

    Body frames as in :mod:`repro.takuma.leg.model`: the trunk's at the top of the trunk
    with its axis along −y; the others at their proximal joint, hanging along −y.
    ``trunk_distance`` is measured from the hip up the trunk axis.
    """
    trunk_distance = as_bounded(trunk_distance, "trunk_distance", -MAX_LENGTH, MAX_LENGTH, " m")
    l1, l2, l3, l4 = params.lengths
    heel = heel_length(params)
    # The foot's sole runs from the toe (y = -l4 in its frame) back to the heel.
    foot_centre = -l4 + (heel / 2.0)
    return np.array([[0.0, -l1 + trunk_distance], [0.0, -l2 / 2], [0.0, -l3 / 2], [0.0, foot_centre]])


def trunk_com_distance(params: MonopodParameters, body: BodyParameters) -> float:
    """Distance from the hip up the trunk axis of the trunk's centre of mass that puts
    the whole-body centre of mass over the toe at the jumping posture (§3.1)."""
    _check_objects(params, body, body_given=True)
    theta = np.asarray(params.jump_posture)
    lengths = params.lengths
    joints = joint_positions(theta, lengths)
    phi = np.concatenate(([0.0], np.cumsum(theta)))
    origins = np.vstack(([0.0, 0.0], joints[:3]))

    def com_x_k(distance: float) -> float:
        coms = link_coms(params, distance)
        world = [origins[i] + rotation(phi[i]) @ coms[i] for i in range(4)]
        com = np.average(world, axis=0, weights=body.masses)
        return float(sigma0_to_sigma_k(com, theta, lengths)[0])

    # x_k of the centre of mass is affine in the distance: two evaluations solve it.
    a, b = com_x_k(0.0), com_x_k(1.0)
    if abs(b - a) < 1e-12:
        raise InvalidInputError("at the jumping posture the trunk's centre of mass cannot move the body's over the toe")
    distance = -a / (b - a)
    if not 0.0 <= distance <= lengths[0]:
        raise InvalidInputError(
            f"no trunk centre of mass on the trunk puts the body's centre of mass over the toe "
            f"(it would sit {distance * 1e3:.1f} mm from the hip along a {lengths[0] * 1e3:.0f} mm trunk)"
        )
    return float(distance)


def _inertia_yy(mass: float, length: float, width: float) -> float:
    return mass * (length**2 + width**2) / 12.0


def pulley_locals(params: MonopodParameters, points_0, theta) -> np.ndarray:
    """Body-frame coordinates of P0…P3 (4×2, model x, y) for points given in Σ0 at ``theta``."""
    points_0, theta = as_points(points_0, 4, "routing points"), as_posture(theta)
    return np.array([to_link(p, link, theta, params.lengths) for p, link in zip(points_0, (TRUNK, THIGH, SHANK, FOOT))])


def _xyz(point) -> str:
    """Model (x, y) in a body frame → URDF 'x y z' (y becomes z)."""
    return f"{point[0]:.12g} 0 {point[1]:.12g}"


def urdf(params: MonopodParameters, body: BodyParameters, *, planar_base: bool = True) -> str:
    """The URDF of the monopod.

    With ``planar_base`` the trunk hangs from the world through prismatic x, prismatic
    z and a pitch joint (PyBullet has no planar joint); without it the trunk is the
    fixed base (the clamped set-up of the paper's Fig. 5).
    """
    _check_objects(params, body, body_given=True)
    if not isinstance(planar_base, (bool, np.bool_)):
        raise InvalidInputError(f"planar_base must be true or false, got {describe(planar_base)}")
    l1, l2, l3, l4 = params.lengths
    w = body.link_width
    heel = heel_length(params)
    coms = link_coms(params, trunk_com_distance(params, body))
    lengths = (l1, l2, l3, heel)
    names = ("trunk", "thigh", "shank", "foot")
    links = []
    for name, mass, com, length in zip(names, body.masses, coms, lengths):
        inertia = _inertia_yy(mass, length, w)
        # Trunk, thigh and shank: bars along their axes, so that a fall hits the ground.
        collision = (
            f'<collision><origin xyz="{_xyz((0.0, -length / 2.0))}"/>'
            f'<geometry><box size="{w / 2:.12g} {w:.12g} {length:.12g}"/></geometry></collision>'
        )
        if name == "foot":
            # The sole: from the toe (y = -l4) to the heel, its top face on the Yk = 0 line
            # (Yk is the foot frame's +x), so the box lies on the -x side.
            centre = (-body.sole_thickness / 2.0, -l4 + heel / 2.0)
            collision = (
                f'<collision><origin xyz="{_xyz(centre)}"/>'
                f'<geometry><box size="{body.sole_thickness:.12g} {w:.12g} {heel:.12g}"/></geometry></collision>'
            )
        links.append(
            f'<link name="{name}"><inertial><origin xyz="{_xyz(com)}"/><mass value="{mass:.12g}"/>'
            f'<inertia ixx="{inertia:.12g}" iyy="{inertia:.12g}" izz="{inertia:.12g}" ixy="0" ixz="0" iyz="0"/>'
            f"</inertial>{collision}</link>"
        )
    joints = []
    for (parent, child), offset, (low, high) in zip(
        (("trunk", "thigh"), ("thigh", "shank"), ("shank", "foot")), ((0, -l1), (0, -l2), (0, -l3)), JOINT_LIMITS
    ):
        joints.append(
            f'<joint name="{child}_joint" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{_xyz(offset)}"/><axis xyz="0 -1 0"/>'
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
            '<joint name="pitch" type="continuous"><parent link="slider_z"/><child link="trunk"/><axis xyz="0 -1 0"/>'
            '<limit effort="0" velocity="1000"/></joint>'
        )
    return f'<?xml version="1.0"?><robot name="monopod">{base}{"".join(links)}{"".join(joints)}</robot>'
