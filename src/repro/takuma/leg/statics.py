"""Tendon statics of the monopod: Takuma Eq. (2) and the wire's virtual work.

Two models of the joint torques that one wire of tension T exerts when it runs
P0 (trunk) → P1 (thigh) → P2 (shank) → P3 (foot) over frictionless pins:

``paper``
    Takuma Eq. (2), ``τ = ∓T (ρ1 − ρ2, ρ2 − ρ3, ρ3)`` with the moment arms
    ``ρi = (pi − ji) ⊗ ei`` of Takuma Eq. (3) (the paper's Ri).  :func:`eq2_torques_as_printed` keeps the
    printed sign; the model named ``paper`` flips it (see :data:`PAPER_SIGN`).
``wire``
    First principles: ``Q = −T ∂L/∂θ`` for the wire length L, which is
    ``T (ρ1, ρ2, ρ3)`` (:func:`wire_torques`).

The two differ by the matrix ``D`` of :func:`difference_matrix`: Takuma Eq. (2) gives the
generalised forces conjugate to the *absolute* link angles φ = (θ1, θ1+θ2,
θ1+θ2+θ3), while Takuma Eq. (1) uses the *relative* joint angles θ.  Both are derived in
the chapter *The monopod model*.

Sign conventions: torques and moments are counter-clockwise positive; the toe
force (Fx, Fy) is the force the toe exerts on the ground, in Σk (Fy < 0 pushes
down), so that ``τ = Jᵀ R F`` (Takuma Eq. (1), R its rotation) balances it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from repro.common.errors import InvalidInputError, SingularConfigurationError
from repro.common.geometry import cross, unit
from repro.common.validate import MAX_JOINT_ANGLE, MAX_SCALAR, as_array, as_bounded, as_finite, as_points, as_posture
from repro.takuma.leg.model import (
    FOOT,
    MAX_LENGTH,
    MAX_TOE_FORCE,
    SHANK,
    THIGH,
    TRUNK,
    check_lengths,
    check_tension,
    foot_rotation,
    from_link,
    joint_positions,
    to_link,
    toe_jacobian,
)

STATICS = ("paper", "wire")

#: Sign that turns Takuma Eq. (2) as printed into the model called ``paper``.  As
#: printed, Takuma Eq. (2) makes a wire pulling the heel upwards lift the toe, the
#: opposite of what the wire does (the sign of its row 3 differs from the
#: virtual work of the wire, whose row 3 holds no other term).  The paper uses
#: only the circle radii ``|ρi|``, so the sign changes none of its numbers; the
#: chapter shows both.
PAPER_SIGN = -1.0

#: Smallest ``|det|`` of the 3×3 toe-wrench system accepted as non-singular.
SINGULAR_TOLERANCE = 1e-12


def check_statics(statics: str) -> str:
    if not isinstance(statics, str) or statics not in STATICS:
        raise InvalidInputError(f"statics must be one of {STATICS}, got {statics!r}")
    return statics


def difference_matrix() -> np.ndarray:
    """``D`` with ``D @ (ρ1, ρ2, ρ3) = (ρ1 − ρ2, ρ2 − ρ3, ρ3)``, the structure of Takuma Eq. (2)."""
    return np.array([[1.0, -1.0, 0.0], [0.0, 1.0, -1.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True, eq=False)
class Routing:
    """A wire path fixed to the links: P0 on the trunk, P1 thigh, P2 shank, P3 foot.

    ``local`` holds the four points in the body frames of their links (see
    :mod:`repro.takuma.leg.model`), so that the routing can be evaluated at any posture.
    """

    local: np.ndarray
    lengths: tuple[float, float, float, float]
    links: tuple[int, int, int, int] = field(default=(TRUNK, THIGH, SHANK, FOOT))

    @classmethod
    def from_sigma0(cls, points_0, theta, lengths) -> "Routing":
        """The routing whose points are ``points_0`` (4×2, Σ0) at posture ``theta``."""
        points = as_points(points_0, 4, "routing points")
        theta, lengths = as_posture(theta), tuple(map(float, check_lengths(lengths)))
        local = np.array([to_link(p, link, theta, lengths) for p, link in zip(points, (TRUNK, THIGH, SHANK, FOOT))])
        return cls(local=local, lengths=tuple(lengths))

    def points(self, theta) -> np.ndarray:
        """P0…P3 in Σ0 at posture ``theta`` (4×2)."""
        return np.array([from_link(p, link, theta, self.lengths) for p, link in zip(self.local, self.links)])

    def length(self, theta) -> float:
        """Length of the wire from P0 to P3 over the pins at posture ``theta``."""
        return wire_length(self.points(theta))


def wire_length(points) -> float:
    """Sum of the straight segments P0P1 + P1P2 + P2P3."""
    p = as_points(points, 4, "wire points")
    return float(np.sum(np.hypot(*np.diff(p, axis=0).T)))


def moment_arms(points, joints) -> np.ndarray:
    """``ρi = (pi − ji) ⊗ ei`` for i = 1, 2, 3 (Takuma Eq. (3), the paper's Ri), ``ei`` the unit vector from Pi to Pi−1.

    ``points`` are P0…P3 and ``joints`` J1…J3 (hip, knee, ankle), all in Σ0.
    ``|ρi|`` is the distance from Ji to the line Pi−1Pi; the sign says on which side
    of Ji the wire passes (positive: the wire's pull on Pi turns the distal links
    counter-clockwise about Ji).
    """
    p = as_points(points, 4, "wire points")
    j = as_points(joints, 3, "joints", ("J1", "J2", "J3"))
    names = ("P1 and P0", "P2 and P1", "P3 and P2")
    return np.array([cross(p[i] - j[i - 1], unit(p[i - 1] - p[i], f"segment between {names[i - 1]}")) for i in (1, 2, 3)])


def eq2_torques_as_printed(points, joints, tension) -> np.ndarray:
    """Takuma Eq. (2) exactly as printed: ``τ = −T D ρ``, ρ from Takuma Eq. (3)."""
    return -check_tension(tension) * difference_matrix() @ moment_arms(points, joints)


def paper_torques(points, joints, tension) -> np.ndarray:
    """The ``paper`` model: Takuma Eq. (2) with the sign :data:`PAPER_SIGN` applied, ``τ = T D ρ``."""
    return PAPER_SIGN * eq2_torques_as_printed(points, joints, tension)


def wire_torques(points, joints, tension) -> np.ndarray:
    """First-principles generalised forces ``Q = −T ∂L/∂θ = T (ρ1, ρ2, ρ3)``.

    Turning joint i moves only the pulleys distal to it; of the wire only the
    segment Pi−1Pi changes length (the segments beyond move rigidly), at the rate
    ``∂L/∂θi = −(pi − ji) ⊗ ei = −ρi``.
    """
    return check_tension(tension) * moment_arms(points, joints)


def wire_torques_finite_difference(routing: Routing, theta, tension, step: float = 1e-6) -> np.ndarray:
    """``−T ∂L/∂θ`` by central differences of the wire length (a check of :func:`wire_torques`)."""
    tension = check_tension(tension)
    theta = as_posture(theta)
    step = as_bounded(step, "step", 0.0, 0.01, " rad", low_open=True)
    gradient = np.empty(3)
    for i in range(3):
        offset = np.zeros(3)
        offset[i] = step
        gradient[i] = (routing.length(theta + offset) - routing.length(theta - offset)) / (2 * step)
    return -tension * gradient


def torques(statics: str, points, joints, tension) -> np.ndarray:
    """Joint torques of ``statics`` (``paper`` or ``wire``)."""
    model = {"paper": paper_torques, "wire": wire_torques}[check_statics(statics)]
    return model(points, joints, tension)


def required_moment_arms(force_k, theta, lengths, tension, statics: str) -> np.ndarray:
    """Signed moment arms (ρ1, ρ2, ρ3) that make the toe push with ``force_k`` (Takuma Eq. (4), inverted).

    With ``g = Jᵀ R F / T`` (Takuma Eq. (1) divided by T, R its rotation): ``paper`` needs
    ``D ρ = g``, i.e. ``ρ3 = g3, ρ2 = g2 + g3, ρ1 = g1 + g2 + g3``; ``wire`` needs ``ρ = g``.
    """
    force = as_array(force_k, (2,), "force (Fx, Fy)", MAX_TOE_FORCE, " N")
    theta = as_posture(theta)
    tension = check_tension(tension)
    with np.errstate(over="ignore", invalid="ignore"):
        g = toe_jacobian(theta, lengths).T @ foot_rotation(theta) @ force / tension
    _check_arms(g, force, tension)
    if check_statics(statics) == "wire":
        return g
    return np.linalg.solve(difference_matrix(), g)


def eq4_rhs(theta, lengths, magnitude: float, direction: float, tension: float) -> np.ndarray:
    """Right-hand side of Takuma Eq. (4): ``K Jᵀ R (cos ξ, sin ξ)`` with ``K = −F/T``."""
    magnitude = as_bounded(magnitude, "F", -MAX_TOE_FORCE, MAX_TOE_FORCE, " N")
    tension = check_tension(tension)
    xi = as_bounded(direction, "xi", -MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, " rad")
    with np.errstate(over="ignore", invalid="ignore"):
        rhs = -magnitude / tension * toe_jacobian(theta, lengths).T @ foot_rotation(theta) @ np.array([np.cos(xi), np.sin(xi)])
    _check_arms(rhs, magnitude, tension)
    return rhs


def _check_arms(arms, force, tension: float) -> None:
    """Raise when the moment arms a force needs at a tension are not finite or larger than
    the robot (:data:`~repro.takuma.leg.model.MAX_LENGTH`): the force is too large for the tension."""
    if not np.all(np.isfinite(arms)) or np.abs(arms).max() > MAX_LENGTH:
        raise InvalidInputError(
            f"force {np.round(force, 6).tolist()} N at tension {tension:g} N needs moment arms beyond "
            f"{MAX_LENGTH:g} m, larger than the robot: the force is too large for the tension"
        )


def eq5_rhs(theta, lengths, k: float) -> np.ndarray:
    """Right-hand side of Takuma Eq. (5), the closed form of Takuma Eq. (4) at ξ = π/2."""
    _, t2, t3 = as_posture(theta)
    _, l2, l3, l4 = check_lengths(lengths)
    return as_finite(k, "K") * np.array([l2 * np.cos(t2 + t3) + l3 * np.cos(t3) + l4, l3 * np.cos(t3) + l4, l4])


@dataclass(frozen=True)
class ToeWrench:
    """The wrench the foot exerts on the ground, reduced to the toe, in Σk.

    ``fx``, ``fy`` in N; ``moment`` in N·m (counter-clockwise positive), the part
    of the joint torques that no toe force can explain.  ``cop`` is where along
    Xk the ground must push for that moment (m from the toe; the foot spans
    negative values): a routing that meets the geometric condition has
    ``moment = 0`` and its centre of pressure at the toe.
    """

    fx: float
    fy: float
    moment: float

    @property
    def cop(self) -> float:
        if self.fy == 0:
            return float("inf") if self.moment else 0.0
        return self.moment / self.fy


def toe_wrench(tau, theta, lengths) -> ToeWrench:
    """Solve ``τ = Jᵀ R F + (1, 1, 1) M`` for the toe force F (Σk) and contact moment M.

    Takuma Eq. (1) has three torques for two force components; a foot standing on the
    ground can also transmit a moment, which enters every joint between the trunk
    and the foot with weight one.  The 3×3 system is square, so every torque
    vector has exactly one wrench.
    """
    tau = as_array(tau, (3,), "torques", MAX_SCALAR, " N·m")
    theta = as_posture(theta)
    system = np.column_stack((toe_jacobian(theta, lengths).T @ foot_rotation(theta), np.ones(3)))
    if abs(np.linalg.det(system)) < SINGULAR_TOLERANCE:
        raise SingularConfigurationError(f"posture {np.asarray(theta).tolist()} is singular for the toe wrench")
    fx, fy, moment = np.linalg.solve(system, tau)
    return ToeWrench(float(fx), float(fy), float(moment))


def forward_force(points, theta, lengths, tension, statics: str) -> ToeWrench:
    """The toe wrench that a wire through ``points`` (P0…P3 in Σ0 at ``theta``) produces."""
    theta = as_posture(theta)
    points = as_points(points)
    joints = joint_positions(theta, lengths)[:3]
    return toe_wrench(torques(statics, points, joints, tension), theta, lengths)
