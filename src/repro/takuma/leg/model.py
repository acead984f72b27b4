"""Kinematics of Takuma's planar monopod (trunk, thigh, shank, foot).

Frames, as the book settles them (chapter *The monopod model*):

* Σ0 is fixed to the trunk: origin at the top of the trunk, Y0 along the trunk
  pointing up, X0 perpendicular to it, pointing forward (towards the toe).  The
  toe position under Takuma Eq. (1) fixes the rest: hip J1 = (0, -l1), and each
  relative joint angle θi is counter-clockwise positive, zero when the distal
  link hangs straight down along -Y0.
* Σk is fixed to the foot: origin at the toe, Xk along the foot from the ankle
  to the toe, Yk = Xk turned by +90°.  The matrix R of Takuma Eq. (1) has Xk and Yk as
  columns, so ``p0 = toe + R @ pk`` maps Σk to Σ0; Takuma Eq. (1) therefore states the
  toe force (Fx, Fy) in Σk.  At θ = (0, 0, π/2) the axes of Σk and Σ0 are
  parallel, which is why the paper can state P0 and P3 there.
* Each link i carries a body frame with origin at its proximal joint (the
  trunk: at the origin of Σ0) rotated by the absolute angle φi = θ1 + … + θi.
  A point fixed on a link keeps its body-frame coordinates at every posture.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.geometry import rotation
from repro.common.validate import MAX_COORDINATE, as_array, as_bounded, as_count, as_point, as_posture

#: Indices of the links, proximal to distal.
TRUNK, THIGH, SHANK, FOOT = 0, 1, 2, 3

# Physical bounds of the monopod's inputs, shared by the library and the command line.

#: Largest wire tension accepted (N).  The robot's SMC CDUJB6-20DM cylinder
#: (§2.4: 10 N at 0.7 MPa) can give at most π (3 mm)² × 0.7 MPa = 19.8 N on its
#: 6 mm bore; the bound leaves room for a stronger cylinder up to where the
#: simulated jump is still resolved: at 50 N the jump metrics at the default 1 ms
#: step agree with a 0.25 ms step as closely as at the paper's 10 N (apex within
#: 4 %), at 100 N they differ by up to 35 %, and beyond that the push is over in a
#: few steps and the apex is meaningless.
MAX_TENSION = 50.0

#: Smallest wire tension accepted (N).  The virtual force plate tares with a run at
#: this tension, "almost none" (:func:`repro.takuma.sim.bullet.force_plate`,
#: :func:`repro.takuma.sim.rig.rig_reading`): a smaller tension would lie below the
#: plate's own zero, so a plate reading of it could not be told from the tare; and
#: every product the statics and the simulation form with it (tension × moment arm,
#: × a squared length, over a toe force's 310 N) stays a normal float, where a
#: tension of 5·10⁻³²⁴ N underflows to zero.  Real cylinders do not pull below a
#: few tenths of a newton (the seal's friction), so the bound excludes none.
MIN_TENSION = 1e-12

#: Largest length or position (m) of the robot: a link length, a pulley or a wire
#: end from the origin of its frame, or a distance along a tangent line.  The links
#: are 0.135, 0.11, 0.1 and 0.03 m and every printed pulley lies within 0.3 m of
#: the toe, so a metre is beyond any part of the monopod; a value of a metre or
#: more is a length given in mm or cm.
MAX_LENGTH = 1.0

#: Largest toe force accepted (N, either component).  The wire makes the toe force
#: through the leg's levers: a moment arm at most a link plus the 50 mm pulley
#: margin (0.185 m) over the 30 mm foot is a ratio of about 6.2, which at
#: :data:`MAX_TENSION` is 308 N; beyond that no routing of this robot pushes.
MAX_TOE_FORCE = 310.0


def check_tension(tension) -> float:
    """The wire tension (N) as a float in [:data:`MIN_TENSION`, :data:`MAX_TENSION`], or raise naming it."""
    # Any finite float first, so that a huge tension gets the interval in its message too.
    value = as_bounded(tension, "tension", -math.inf, math.inf, " N")
    if not MIN_TENSION <= value <= MAX_TENSION:
        raise InvalidInputError(
            f"tension must lie in [{MIN_TENSION:g}, {MAX_TENSION:g}] N (the wire only pulls, below {MIN_TENSION:g} N "
            f"it is under the force plate's tare, and above {MAX_TENSION:g} N the simulated jump is no longer "
            f"resolved), got {value:g} N"
        )
    return value


def check_lengths(lengths) -> np.ndarray:
    """The four link lengths l1…l4 (m), each in (0, :data:`MAX_LENGTH`], or raise."""
    return as_array(lengths, (4,), "link lengths (l1, l2, l3, l4)", MAX_LENGTH, " m", low=0.0, low_open=True)


def check_link(link) -> int:
    """A link index: :data:`TRUNK`, :data:`THIGH`, :data:`SHANK` or :data:`FOOT`."""
    return as_count(link, "link (0 trunk, 1 thigh, 2 shank, 3 foot)", TRUNK, FOOT)


def _points(points, name: str) -> np.ndarray:
    """One point (2,) or several (…, 2), finite and within ±:data:`~repro.common.validate.MAX_COORDINATE`."""
    array = as_array(points, None, name, MAX_COORDINATE, " m")
    if array.ndim == 0 or array.shape[-1] != 2:
        raise InvalidInputError(f"{name} must be (x, y) points, shape (2,) or (n, 2), got shape {array.shape}")
    return array


@dataclass(frozen=True)
class MonopodParameters:
    """The geometric parameters of the monopod (SI units).

    ``p0_k`` and ``p3_k`` are the wire ends stated in Σk at the posture
    ``reference_posture``; the paper states them at θ = (0, 0, π/2) (§2.4).
    Instances are built from ``data/takuma2020_parameters.csv`` by
    :func:`repro.takuma.data.takuma_parameters`, the single source of these numbers.
    """

    lengths: tuple[float, float, float, float]
    tension: float
    jump_posture: tuple[float, float, float]
    reference_posture: tuple[float, float, float]
    p0_k: tuple[float, float]
    p3_k: tuple[float, float]

    def __post_init__(self):
        check_lengths(self.lengths)
        check_tension(self.tension)
        as_posture(self.jump_posture, "jump_posture")
        as_posture(self.reference_posture, "reference_posture")
        as_array(self.p0_k, (2,), "p0_k", MAX_LENGTH, " m")
        as_array(self.p3_k, (2,), "p3_k", MAX_LENGTH, " m")

    def tension_or_own(self, tension=None) -> float:
        """``tension`` (N), checked, or these parameters' own when it is ``None``: the
        default of every function that takes a tension beside the parameters."""
        return self.tension if tension is None else check_tension(tension)

    def as_dict(self) -> dict:
        """The parameters as plain lists of floats (JSON-serialisable), so that they can
        travel inside a sweep task; :meth:`from_dict` reads them back."""
        return {name: list(map(float, value)) if isinstance(value, tuple) else float(value) for name, value in vars(self).items()}

    @classmethod
    def from_dict(cls, values: dict) -> "MonopodParameters":
        """The parameters written by :meth:`as_dict`."""
        return cls(**{name: tuple(value) if isinstance(value, list) else value for name, value in values.items()})


def absolute_angles(theta) -> np.ndarray:
    """Orientations φ of trunk, thigh, shank and foot in Σ0: (0, θ1, θ1+θ2, θ1+θ2+θ3)."""
    return np.concatenate(([0.0], np.cumsum(as_posture(theta))))


def joint_positions(theta, lengths) -> np.ndarray:
    """Hip, knee, ankle and toe in Σ0 (rows), from the toe expression under Takuma Eq. (1).

    >>> joint_positions((0, 0, np.pi / 2), (0.135, 0.11, 0.1, 0.03)).round(3).tolist()
    [[0.0, -0.135], [0.0, -0.245], [0.0, -0.345], [0.03, -0.345]]
    """
    l1, l2, l3, l4 = check_lengths(lengths)
    phi = absolute_angles(theta)[1:]
    steps = np.array([l2, l3, l4])[:, None] * np.column_stack((np.sin(phi), -np.cos(phi)))
    hip = np.array([0.0, -l1])
    return np.vstack((hip, hip + np.cumsum(steps, axis=0)))


def toe_position(theta, lengths) -> np.ndarray:
    """The toe (x, y) in Σ0: the expression under Takuma Eq. (1)."""
    return joint_positions(theta, lengths)[3]


def toe_jacobian(theta, lengths) -> np.ndarray:
    """The 2×3 Jacobian J = ∂(x, y)/∂θ of Takuma Eq. (1)."""
    _, l2, l3, l4 = check_lengths(lengths)
    phi = absolute_angles(theta)[1:]
    columns = np.array([l2, l3, l4])[:, None] * np.column_stack((np.cos(phi), np.sin(phi)))
    # Joint i moves every link distal to it, so its column sums the links from i on.
    return np.cumsum(columns[::-1], axis=0)[::-1].T


def foot_rotation(theta) -> np.ndarray:
    """The matrix R of Takuma Eq. (1): columns are the axes Xk, Yk of Σk in Σ0."""
    phi = float(np.sum(as_posture(theta)))
    return np.array([[np.sin(phi), np.cos(phi)], [-np.cos(phi), np.sin(phi)]])


def sigma_k_to_sigma0(points_k, theta, lengths) -> np.ndarray:
    """Map points (…, 2) from Σk to Σ0 at posture ``theta``."""
    return toe_position(theta, lengths) + _points(points_k, "points_k") @ foot_rotation(theta).T


def sigma0_to_sigma_k(points_0, theta, lengths) -> np.ndarray:
    """Map points (…, 2) from Σ0 to Σk at posture ``theta`` (inverse of :func:`sigma_k_to_sigma0`)."""
    return (_points(points_0, "points_0") - toe_position(theta, lengths)) @ foot_rotation(theta)


def link_origin(link: int, theta, lengths) -> np.ndarray:
    """Σ0 position of the proximal joint of ``link`` (the Σ0 origin for the trunk)."""
    if check_link(link) == TRUNK:
        check_lengths(lengths)
        as_posture(theta)
        return np.zeros(2)
    return joint_positions(theta, lengths)[link - 1]


def to_link(point_0, link: int, theta, lengths) -> np.ndarray:
    """Body-frame coordinates on ``link`` of a point given in Σ0 at posture ``theta``."""
    phi = absolute_angles(theta)[check_link(link)]
    return rotation(-phi) @ (as_point(point_0, "point_0") - link_origin(link, theta, lengths))


def from_link(point_link, link: int, theta, lengths) -> np.ndarray:
    """Σ0 position at posture ``theta`` of a point fixed on ``link`` (inverse of :func:`to_link`)."""
    phi = absolute_angles(theta)[check_link(link)]
    return link_origin(link, theta, lengths) + rotation(phi) @ as_point(point_link, "point_link")


def carry_k(point_k, link: int, theta_from, theta_to, lengths) -> np.ndarray:
    """Σk coordinates at ``theta_to`` of a point on ``link`` stated in Σk at ``theta_from``."""
    local = to_link(sigma_k_to_sigma0(as_point(point_k, "point_k"), theta_from, lengths), link, theta_from, lengths)
    return sigma0_to_sigma_k(from_link(local, link, theta_to, lengths), theta_to, lengths)
