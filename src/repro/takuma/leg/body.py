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
from repro.takuma.leg.linkage import (  # noqa: F401 (JOINT_LIMITS: the monopod's, re-exported)
    JOINT_LIMITS,
    MAX_FRICTION,
    MAX_LINK_MASS,
    Linkage,
    build,
    linkage_urdf,
)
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


def pulley_locals(params: MonopodParameters, points_0, theta) -> np.ndarray:
    """Body-frame coordinates of P0…P3 (4×2, model x, y) for points given in Σ0 at ``theta``."""
    points_0, theta = as_points(points_0, 4, "routing points"), as_posture(theta)
    return np.array([to_link(p, link, theta, params.lengths) for p, link in zip(points_0, (TRUNK, THIGH, SHANK, FOOT))])


def monopod_linkage(params: MonopodParameters, body: BodyParameters) -> Linkage:
    """Takuma's monopod (``params``) with ``body`` as the :class:`~repro.takuma.leg.linkage.Linkage`
    that :func:`urdf` and the engines build: its links' lengths, masses, the centres of mass of
    :func:`link_coms` at :func:`trunk_com_distance`, bars of ``link_width`` and
    :data:`repro.takuma.leg.linkage.JOINT_LIMITS`."""
    _check_objects(params, body, body_given=True)
    return build(params.lengths, params.jump_posture, params.tension, heel_length(params), body.masses,
                 link_width=body.link_width, sole_thickness=body.sole_thickness, friction=body.friction)  # fmt: skip


def urdf(params: MonopodParameters, body: BodyParameters, *, planar_base: bool = True) -> str:
    """The URDF of the monopod (:func:`~repro.takuma.leg.linkage.linkage_urdf` of :func:`monopod_linkage`).

    With ``planar_base`` the trunk hangs from the world through prismatic x, prismatic
    z and a pitch joint (PyBullet has no planar joint); without it the trunk is the
    fixed base (the clamped set-up of the paper's Fig. 5).
    """
    _check_objects(params, body, body_given=True)
    if not isinstance(planar_base, (bool, np.bool_)):
        raise InvalidInputError(f"planar_base must be true or false, got {describe(planar_base)}")
    return linkage_urdf(monopod_linkage(params, body), planar_base=planar_base)
