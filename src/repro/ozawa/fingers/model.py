"""Ozawa §VI: the three-joint adaptive grippers (Fig. 7 a–c) and the index finger (Figs. 8–9),
designed with the procedure of §V and analysed quasi-statically.

Every Jacobian here is computed as P̄ W̄ T̄ (Ozawa Eq. (27)), never typed in; the printed
matrices are read from ``data/ozawa2014_fingers_printed.csv`` and only compared.

Quasi-static model (Ozawa Eqs. (5)–(6) with joint springs): active tendons are
servo-controlled, ``f_a = K_a (J_a q + u)`` with ``u`` the actuator command
(R_a θ); passive tendons are springs with tension ``f_e = f_e0 + K_e J_e q`` (f_e0
the pretension at q = 0); torsion springs add ``−K_s q``.  Joint torques balance:
``−J_aᵀ f_a − J_eᵀ f_e − K_s q + τ_ext = 0``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.validate import (
    MAX_JOINT_ANGLE,
    MAX_STIFFNESS,
    MAX_VALUE,
    as_angles,
    as_array,
    as_bounded,
    as_jacobian,
    as_scalar,
    as_stiffness,
    as_vector,
)
from repro.ozawa.data import ozawa_finger_radii
from repro.ozawa.tdm.design import canonical_w, design_product
from repro.ozawa.tdm.mechanism import Mechanism, extreme_rays

#: Gripper parameters chosen for the book (the paper gives none): joint pulley
#: radius 5 mm, torsion springs 0.02 N·m/rad (design a), passive tendons 500 N/m
#: with 5 N pretension per unit of their bias force (b, c), actuator servos
#: 2000 N/m, and no tendon below 1 N.
PULLEY_RADIUS = 0.005
TORSION_STIFFNESS = 0.02
PASSIVE_STIFFNESS = 500.0
PASSIVE_PRETENSION = 5.0
SERVO_STIFFNESS = 2000.0
MIN_TENSION = 1.0


#: Transmission matrices of §VI-A (Ozawa Eqs. (43), (50)).
T_COMMON = np.array([[0.5, 0.5, 0.5]])
T_CONSTRAINT = np.array([[0.0, 1.0, -1.0], [1.0, -1.0, 0.0]])

#: Pulley radii accepted (m).  Finger pulleys are millimetres: no tendon wraps a
#: pulley under 0.1 mm, and 1 m is the unit radius with which the printed matrices
#: of §VI are compared.
MIN_PULLEY_RADIUS = 1e-4
#: Largest pulley radius accepted (m), see :data:`MIN_PULLEY_RADIUS`.
MAX_PULLEY_RADIUS = 1.0


def check_radius(radius, name: str = "radius") -> float:
    """A pulley radius (m) in [:data:`MIN_PULLEY_RADIUS`, :data:`MAX_PULLEY_RADIUS`]."""
    return as_bounded(radius, name, MIN_PULLEY_RADIUS, MAX_PULLEY_RADIUS, " m")


@dataclass(frozen=True, eq=False)
class Finger:
    """A designed finger: Jacobians (m), stiffnesses and pretensions (see the module docstring)."""

    name: str
    active: np.ndarray
    passive: np.ndarray
    torsion: np.ndarray
    passive_stiffness: np.ndarray
    pretension: np.ndarray
    servo: float = SERVO_STIFFNESS

    def __post_init__(self):
        active = as_jacobian(self.active, f"{self.name}: active Jacobian")
        if not active.shape[0] or not active.shape[1]:
            raise InvalidInputError(f"{self.name}: a finger needs at least one active tendon and one joint")
        joints = active.shape[1]
        passive = as_jacobian(self.passive, f"{self.name}: passive Jacobian", joints)
        passive = passive if passive.shape[0] else np.zeros((0, joints))
        stiffness = as_stiffness(self.passive_stiffness, len(passive), f"{self.name}: passive_stiffness (N/m)")
        pretension = as_array(self.pretension, (len(passive),), f"{self.name}: pretension", MAX_VALUE, " N")
        object.__setattr__(self, "active", active)
        object.__setattr__(self, "passive", passive)
        object.__setattr__(self, "torsion", as_stiffness(self.torsion, joints, f"{self.name}: torsion (N·m/rad)"))
        object.__setattr__(self, "passive_stiffness", stiffness)
        object.__setattr__(self, "pretension", pretension)
        object.__setattr__(self, "servo", as_bounded(self.servo, f"{self.name}: servo (N/m)", 0.0, MAX_STIFFNESS, low_open=True))

    @property
    def joints(self) -> int:
        return self.active.shape[1]

    @property
    def mechanism(self) -> Mechanism:
        return Mechanism(self.active, self.passive)

    def stiffness(self) -> np.ndarray:
        """Joint stiffness of the passive elements, ``J_eᵀ K_e J_e + K_s`` (N·m/rad): the
        passive part of the stiffness in Ozawa Eq. (15), with the torsion springs."""
        return self.passive.T @ np.diag(self.passive_stiffness) @ self.passive + np.diag(self.torsion)

    def active_tensions(self, q, command) -> np.ndarray:
        """Servo tensions ``K_a (J_a q + u)`` (N) at posture q under command u (Ozawa
        Eqs. (5) and (7), u = R_a θ); negative where the linear model would make a tendon push
        (callers clip or test that)."""
        return self.servo * (self.active @ as_angles(q, self.joints, "q") + as_vector(command, len(self.active), "command"))

    def passive_tensions(self, q) -> np.ndarray:
        """Passive tensions ``f_e0 + K_e J_e q`` (N) at posture q (Ozawa Eqs. (5) and (7),
        the pretension f_e0 = K_e l_0)."""
        return self.pretension + self.passive_stiffness * (self.passive @ as_angles(q, self.joints, "q"))

    def hold(self, q, min_tension: float = MIN_TENSION) -> np.ndarray:
        """Active tensions (N) that hold posture ``q`` with no external load, the smallest
        with every tension ≥ ``min_tension``; raises if no tensions hold it.

        The torque balance of Ozawa Eq. (12) (with the torsion springs) solved for f_a,
        then raised along the sum of the sub-bias forces of J_a (Def. 4.1).
        """
        q = as_angles(q, self.joints, "q")
        min_tension = as_scalar(min_tension, "min_tension")
        # −J_aᵀ f_a must balance the passive tendons and the torsion springs.
        demand = self.passive.T @ self.passive_tensions(q) + self.torsion * q
        tensions, *_ = np.linalg.lstsq(-self.active.T, demand, rcond=None)
        if np.abs(-self.active.T @ tensions - demand).max() > 1e-9 * max(1.0, np.abs(demand).max()):
            raise InvalidInputError(f"{self.name}: no active tensions hold the posture {np.round(q, 4).tolist()}")
        rays = [r for r in extreme_rays(self.active) if r.sum() > 0]
        if rays:
            null = np.sum(rays, axis=0)
            shift = max(0.0, float(np.max((min_tension - tensions)[null > 0] / null[null > 0])))
            tensions = tensions + shift * null
        return tensions

    def command_for(self, q, min_tension: float = MIN_TENSION) -> np.ndarray:
        """The actuator command u that makes the servos pull with :meth:`hold` at ``q``:
        Ozawa Eq. (10), θ₀ = R_a⁻¹(K_a⁻¹ f_ba − J_a q₀), with u = R_a θ."""
        q = as_angles(q, self.joints, "q")
        return self.hold(q, min_tension) / self.servo - self.active @ q

    def equilibrium(self, command, external=None, *, unilateral: bool = False) -> np.ndarray:
        """Joint angles at which the torques balance for an actuator command (and external
        torques): Ozawa Eq. (12) with the torsion springs, solved as in Eq. (15).

        With ``unilateral`` a tendon whose tension would be negative goes slack
        (contributes nothing), as a real tendon and the simulation do; the set of
        slack tendons is found by iterating until it repeats.  Without it, every
        tendon is a linear spring (the paper's linear model).
        """
        command = as_vector(command, len(self.active), "command")
        external = np.zeros(self.joints) if external is None else as_vector(external, self.joints, "external torques")
        jacobian = np.vstack((self.active, self.passive))
        gains = np.concatenate((np.full(len(self.active), self.servo), self.passive_stiffness))
        offsets = np.concatenate((self.servo * command, self.pretension))
        taut = np.ones(len(jacobian), dtype=bool)
        seen = set()
        while True:
            j, k, b = jacobian[taut], gains[taut], offsets[taut]
            stiffness = j.T @ (k[:, None] * j) + np.diag(self.torsion)
            if np.linalg.matrix_rank(stiffness) < self.joints:
                slack = np.flatnonzero(~taut).tolist()
                raise InvalidInputError(f"{self.name}: with tendons {slack} slack nothing holds the finger")
            q = np.linalg.solve(stiffness, -j.T @ b + external)
            if not unilateral:
                return q
            seen.add(taut.tobytes())
            updated = offsets + gains * (jacobian @ q) > 0
            if np.array_equal(updated, taut):
                return q
            if updated.tobytes() in seen:
                raise InvalidInputError(f"{self.name}: the slack tendons cycle, no unilateral equilibrium found")
            taut = updated

    def perturbed(self, **changes) -> "Finger":
        return replace(self, **changes)


def gripper_designs(radius: float = PULLEY_RADIUS) -> dict[str, Finger]:
    """Designs (a), (b), (c) of Fig. 7, computed with the procedure of §V (Ozawa Eqs. (43)–(55)).

    The active part is the UF-TDM P̄₁W̄₁T̄₁ with W̄₁ = [1; −1] (Ozawa Eq. (44)).  Ozawa Eq. (46) prints
    it as ±(1, 1, 1), which is P̄₁ = 2I, not the I the text states; the book takes
    P̄₁ = 2rI so that every joint pulley has the radius r, and P̄₂ = rI.
    """
    radius = check_radius(radius)
    active = design_product(2 * radius * np.eye(2), canonical_w(1, 2), T_COMMON)
    passive_b = design_product(radius * np.eye(4), canonical_w(2, 4), T_CONSTRAINT)
    passive_c = design_product(radius * np.eye(3), canonical_w(2, 3, a=[0.5, 1.0]), T_CONSTRAINT)
    zeros3 = np.zeros(3)

    def balanced(j):
        rays = extreme_rays(j)
        bias = np.sum(rays, axis=0)
        return PASSIVE_PRETENSION * bias / bias.max()

    return {
        "a": Finger("a", active, np.zeros((0, 3)), np.full(3, TORSION_STIFFNESS), np.zeros(0), np.zeros(0)),
        "b": Finger("b", active, passive_b, zeros3, np.full(4, PASSIVE_STIFFNESS), balanced(passive_b)),
        "c": Finger("c", active, passive_c, zeros3, np.full(3, PASSIVE_STIFFNESS), balanced(passive_c)),
    }  # fmt: skip


def eq49_tensions(alpha_rad, torsion: float, radius: float, bias: float) -> np.ndarray:
    """Ozawa Eq. (49) with the radius made explicit: f = −(kα/2r)(1, −1) + f_b (1, 1), r the pulley radius."""
    alpha_rad = as_bounded(alpha_rad, "alpha_rad", -MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, " rad")
    torsion = as_bounded(torsion, "torsion", 0.0, MAX_STIFFNESS, " N·m/rad")
    radius = check_radius(radius)
    bias = as_scalar(bias, "bias")
    return -torsion * alpha_rad / (2 * radius) * np.array([1.0, -1.0]) + bias


def constraint_error(q) -> float:
    """How far a posture is from the constraint q1 = q2 = … of §VI-A (Ozawa Eqs. (48), (50))
    (rad): the largest minus the smallest angle."""
    q = as_angles(q, None, "q")
    if q.size == 0:
        raise InvalidInputError("q must hold at least one joint angle")
    return float(q.max() - q.min())


# ---------------------------------------------------------------- the index finger (§VI-B)


def index_matrices() -> dict[str, np.ndarray]:
    """T̄, W̄, P̄ of Ozawa Eqs. (56)–(58) and (61), and the Jacobians (59), (60), (62) they give."""
    radii = ozawa_finger_radii()
    r, big = radii["r"], radii["R"]
    t1 = np.array([[-1.0, 1.0, 0.0, 0.0], [-1.0, -1.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0]])
    t2 = np.array([[0.0, 0.0, 1.0, -1.0]])
    t1_de = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 1.0, 1.0, 1.0]])
    w1 = canonical_w(3, 4, a=[1.0, 1.0, 1.0])
    w2 = canonical_w(1, 2)
    p1 = np.diag([big, big, r, r])
    p2 = np.diag([r, r])
    return {
        "T1": t1, "T2": t2, "T1_de": t1_de, "W1": w1, "W2": w2, "P1": p1, "P2": p2,
        "J59": design_product(p1, w1, t1), "J60": design_product(p2, w2, t2), "J62": design_product(p1, w1, t1_de),
    }  # fmt: skip


#: Index finger link lengths (m) for the fingertip load (not in the paper; a
#: human-sized finger): proximal, middle and distal phalanges.
PHALANGES = (0.045, 0.025, 0.020)


def index_finger(passive_stiffness: float = PASSIVE_STIFFNESS) -> Finger:
    """The index finger of §VI-B (Ozawa Eqs. (59), (60)) with elastic passive tendons."""
    passive_stiffness = as_bounded(passive_stiffness, "passive_stiffness", 0.0, MAX_STIFFNESS, " N/m", low_open=True)
    index = index_matrices()
    passive = index["J60"]
    bias = np.sum(extreme_rays(passive), axis=0)
    return Finger("index", index["J59"], passive, np.zeros(4), np.full(2, passive_stiffness),
                  PASSIVE_PRETENSION * bias / bias.max())  # fmt: skip


def fingertip_torques(q, force: float) -> np.ndarray:
    """Joint torques of a fingertip force of ``force`` N pushing the tip back, perpendicular
    to the distal phalanx, in the flexion plane of joints 2–4 (joint 1 is abduction)."""
    angles = np.cumsum(as_angles(q, 4, "q")[1:])
    force = as_scalar(force, "force")
    points = np.vstack(
        ([0.0, 0.0], np.cumsum(np.array(PHALANGES)[:, None] * np.column_stack((np.cos(angles), np.sin(angles))), axis=0))
    )
    direction = -np.array([-np.sin(angles[-1]), np.cos(angles[-1])])  # against flexion at the tip
    torques = [0.0]
    for joint in range(3):
        arm = points[-1] - points[joint]
        torques.append(float(arm[0] * direction[1] - arm[1] * direction[0]) * force)
    return np.array(torques)


# ------------------------------------------------------- fingertip grasps (§III-B)


def tip_jacobian(q) -> np.ndarray:
    """2×3 Jacobian of the fingertip (x, y) of a planar three-phalanx finger (PHALANGES)
    with respect to its flexion angles."""
    angles = np.cumsum(as_angles(q, 3, "q"))
    lengths = np.array(PHALANGES)
    jacobian = np.zeros((2, 3))
    for joint in range(3):
        jacobian[0, joint] = -np.sum(lengths[joint:] * np.sin(angles[joint:]))
        jacobian[1, joint] = np.sum(lengths[joint:] * np.cos(angles[joint:]))
    return jacobian


def fingertip_stiffness(finger: Finger, q) -> dict:
    """How a gripper resists a force on its fingertip alone, at posture q (small motions):
    the §III-B statement that UF-TDMs cannot grasp with a fingertip while CS-TDMs can.

    Joint stiffness K = k_a J_aᵀJ_a + J_eᵀK_eJ_e + K_s (servos, passive tendons,
    springs); the fingertip's stiffness is (J K⁻¹ Jᵀ)⁻¹.  When K is singular and a
    joint motion it does not resist moves the tip, the fingertip has no stiffness
    in that direction: its shape is undetermined and a force there folds it.
    """
    stiffness = finger.servo * finger.active.T @ finger.active + finger.stiffness()
    values, vectors = np.linalg.eigh(stiffness)
    rank = int(np.sum(values > 1e-12 * max(1.0, values.max())))
    tip = tip_jacobian(q)
    free = vectors[:, values <= 1e-12 * max(1.0, values.max())]
    if free.size and np.abs(tip @ free).max() > 1e-12:
        smallest = 0.0
    else:
        compliance = tip @ np.linalg.solve(stiffness, tip.T)
        eigenvalues = np.linalg.eigvalsh(compliance)
        if eigenvalues.min() > 1e-12 * eigenvalues.max():
            smallest = float(np.linalg.eigvalsh(np.linalg.inv(compliance)).min())
        else:
            # A (nearly) straight finger: its tip cannot move along the finger (infinite
            # stiffness there); the smallest stiffness is the inverse of the largest compliance.
            smallest = float(1.0 / eigenvalues.max())
    return {"joint_stiffness_rank": rank, "smallest_tip_stiffness_n_per_m": smallest}


def uf_alone() -> Finger:
    """Design (a)'s tendons without its torsion springs: the UF-TDM (UF-4) alone."""
    return gripper_designs()["a"].perturbed(name="UF-4 alone", torsion=np.zeros(3))


#: Smallest active tension (N) of the index finger's Fig. 9 study: with the 1 N of
#: the grippers, a fingertip force above about 0.4 N slackens a tendon and soon
#: nothing holds the finger (:func:`~repro.ozawa.fingers.studies.slack_force`); 10 N keeps every tendon taut up to 2 N.
INDEX_MIN_TENSION = 10.0


def contact_posture(finger: Finger, command, q0, force: float) -> np.ndarray:
    """Fixed point of the unilateral equilibrium under a fingertip force (the torques
    depend on the posture through the lever arms); damped so that it converges."""
    q = as_angles(q0, finger.joints, "q0").copy()
    force = as_scalar(force, "force")
    for _ in range(1000):
        updated = finger.equilibrium(command, fingertip_torques(q, force), unilateral=True)
        if np.abs(updated - q).max() < 1e-12:
            return updated
        q = 0.5 * (q + updated)
    raise InvalidInputError(f"no equilibrium found under a fingertip force of {force} N")
