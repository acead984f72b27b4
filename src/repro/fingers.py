"""Ozawa §VI: the three-joint adaptive grippers (Fig. 7 a–c) and the index finger (Figs. 8–9),
designed with the procedure of §V and analysed quasi-statically.

Every Jacobian here is computed as P̄ W̄ T̄ (Eq. 27), never typed in; the printed
matrices are read from ``data/ozawa2014_fingers_printed.csv`` and only compared.

Quasi-static model (Ozawa Eqs. 5–6 with joint springs): active tendons are
servo-controlled, ``f_a = K_a (J_a q + u)`` with ``u`` the actuator command
(R_a θ); passive tendons are springs with tension ``f_e = f_e0 + K_e J_e q`` (f_e0
the pretension at q = 0); torsion springs add ``−K_s q``.  Joint torques balance:
``−J_aᵀ f_a − J_eᵀ f_e − K_s q + τ_ext = 0``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from repro.data import ozawa_finger_radii, ozawa_printed_fingers
from repro.errors import InvalidInputError
from repro.tdm import Mechanism, canonical_w, design_product, extreme_rays, is_cstm, is_tstm, series_property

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

#: Largest magnitude accepted for a joint angle (rad), command (m), torque (N·m) or
#: tension (N): beyond it products overflow long before they mean anything.
MAX_VALUE = 1e6


def _vector(value, size: int, name: str) -> np.ndarray:
    """``value`` as a finite float vector of ``size`` entries, or a clear error."""
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInputError(f"{name} must be {size} numbers, got {value!r}") from None
    if array.shape != (size,):
        raise InvalidInputError(f"{name} must be {size} numbers, got shape {array.shape}")
    if not np.all(np.isfinite(array)) or np.abs(array).max(initial=0.0) > MAX_VALUE:
        raise InvalidInputError(f"{name} must be finite and at most {MAX_VALUE:g} in magnitude, got {array.tolist()}")
    return array


def _scalar(value, name: str) -> float:
    return float(_vector([value] if np.ndim(value) == 0 else value, 1, name)[0])


#: Transmission matrices of §VI-A (Eqs. 43, 50).
T_COMMON = np.array([[0.5, 0.5, 0.5]])
T_CONSTRAINT = np.array([[0.0, 1.0, -1.0], [1.0, -1.0, 0.0]])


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
    notes: dict = field(default_factory=dict)

    @property
    def joints(self) -> int:
        return self.active.shape[1]

    @property
    def mechanism(self) -> Mechanism:
        return Mechanism(self.active, self.passive)

    def stiffness(self) -> np.ndarray:
        """Joint stiffness of the passive elements, ``J_eᵀ K_e J_e + K_s`` (N·m/rad)."""
        return self.passive.T @ np.diag(self.passive_stiffness) @ self.passive + np.diag(self.torsion)

    def active_tensions(self, q, command) -> np.ndarray:
        """Servo tensions ``K_a (J_a q + u)`` (N) at posture q under command u; negative
        where the linear model would make a tendon push (callers clip or test that)."""
        return self.servo * (self.active @ _vector(q, self.joints, "q") + _vector(command, len(self.active), "command"))

    def passive_tensions(self, q) -> np.ndarray:
        return self.pretension + self.passive_stiffness * (self.passive @ _vector(q, self.joints, "q"))

    def hold(self, q, min_tension: float = MIN_TENSION) -> np.ndarray:
        """Active tensions (N) that hold posture ``q`` with no external load, the smallest
        with every tension ≥ ``min_tension``; raises if no tensions hold it."""
        q = _vector(q, self.joints, "q")
        min_tension = _scalar(min_tension, "min_tension")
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
        """The actuator command u that makes the servos pull with :meth:`hold` at ``q``."""
        q = _vector(q, self.joints, "q")
        return self.hold(q, min_tension) / self.servo - self.active @ q

    def equilibrium(self, command, external=None, *, unilateral: bool = False) -> np.ndarray:
        """Joint angles at which the torques balance for an actuator command (and external torques).

        With ``unilateral`` a tendon whose tension would be negative goes slack
        (contributes nothing), as a real tendon and the simulation do; the set of
        slack tendons is found by iterating until it repeats.  Without it, every
        tendon is a linear spring (the paper's linear model).
        """
        command = _vector(command, len(self.active), "command")
        external = np.zeros(self.joints) if external is None else _vector(external, self.joints, "external torques")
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
    """Designs (a), (b), (c) of Fig. 7, computed with the procedure of §V (Eqs. 43–55).

    The active part is the UF-TDM P̄₁W̄₁T̄₁ with W̄₁ = [1; −1] (Eq. 44).  Eq. (46) prints
    it as ±(1, 1, 1), which is P̄₁ = 2I, not the I the text states; the book takes
    P̄₁ = 2ρI so that every joint pulley has the radius ρ, and P̄₂ = ρI.
    """
    w1 = canonical_w(1, 2)
    active = design_product(2 * radius * np.eye(2), w1, T_COMMON)
    w_b = canonical_w(2, 4)
    w_c = canonical_w(2, 3, a=[0.5, 1.0])
    passive_b = design_product(radius * np.eye(4), w_b, T_CONSTRAINT)
    passive_c = design_product(radius * np.eye(3), w_c, T_CONSTRAINT)
    zeros3 = np.zeros(3)

    def balanced(j):
        rays = extreme_rays(j)
        bias = np.sum(rays, axis=0)
        return PASSIVE_PRETENSION * bias / bias.max()

    return {
        "a": Finger("a", active, np.zeros((0, 3)), np.full(3, TORSION_STIFFNESS), np.zeros(0), np.zeros(0),
                    notes={"W1": w1, "T": np.vstack((T_COMMON, np.eye(3)))}),
        "b": Finger("b", active, passive_b, zeros3, np.full(4, PASSIVE_STIFFNESS), balanced(passive_b),
                    notes={"W2": w_b, "T2": T_CONSTRAINT}),
        "c": Finger("c", active, passive_c, zeros3, np.full(3, PASSIVE_STIFFNESS), balanced(passive_c),
                    notes={"W2": w_c, "T2": T_CONSTRAINT}),
    }  # fmt: skip


def tensions_over_bend(finger: Finger, angles_deg) -> list[dict]:
    """Active and passive tensions holding the common bend q1 = q2 = q3 = α."""
    rows = []
    for alpha in angles_deg:
        q = np.full(finger.joints, np.radians(alpha))
        rows.append(
            {
                "alpha_deg": float(alpha),
                "active_n": finger.hold(q).tolist(),
                "passive_n": finger.passive_tensions(q).tolist(),
            }
        )
    return rows


def eq49_tensions(alpha_rad, torsion: float, radius: float, bias: float) -> np.ndarray:
    """Ozawa Eq. (49) with the radius made explicit: f = −(kα/2ρ)(1, −1) + f_b (1, 1)."""
    return -torsion * alpha_rad / (2 * radius) * np.array([1.0, -1.0]) + bias


def constraint_error(finger: Finger, q) -> float:
    """How far a posture is from q1 = q2 = … (rad): the largest minus the smallest angle."""
    q = np.asarray(q, dtype=float)
    return float(q.max() - q.min())


# ---------------------------------------------------------------- the index finger (§VI-B)


def index_matrices() -> dict[str, np.ndarray]:
    """T̄, W̄, P̄ of Eqs. 56–58 and 61, and the Jacobians (59), (60), (62) they give."""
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


def printed_comparison() -> list[dict]:
    """Each computed §VI matrix beside the printed one."""
    printed = ozawa_printed_fingers().set_index("equation")
    grippers = gripper_designs(radius=1.0)
    index = index_matrices()
    computed = {
        "46": (grippers["a"].active / 2.0, "P̄₁W̄₁T̄₁ with P̄₁ = I (as the text says)"),
        "52": (grippers["b"].passive, "P̄₂W̄₂T̄₂, W̄₂ = [I; −I]"),
        "55": (grippers["c"].passive, "P̄₂W̄₂T̄₂, W̄₂ of Eq. 54"),
        "59": (index["J59"], "P̄₁W̄₁T̄₁"),
        "60": (index["J60"], "P̄₂W̄₂T̄₂"),
        "62": (index["J62"], "P̄₁W̄₁T̄₁^de"),
    }
    rows = []
    for equation, (matrix, how) in computed.items():
        target = printed.loc[equation, "matrix"]
        same = matrix.shape == target.shape and np.allclose(matrix, target, atol=1e-12)
        ratio = None
        if not same and matrix.shape == target.shape:
            nonzero = np.abs(matrix) > 1e-12
            ratios = target[nonzero] / matrix[nonzero]
            if np.allclose(ratios, ratios[0]) and np.allclose(target[~nonzero], 0):
                ratio = float(ratios[0])
        rows.append({"equation": equation, "computed_as": how, "equal": bool(same), "printed_over_computed": ratio})
    return rows


def index_bias_basis() -> tuple[list[np.ndarray], np.ndarray]:
    """The sub-bias forces of the index finger [J59; J60] (computed) and the printed basis."""
    index = index_matrices()
    jacobian = np.vstack((index["J59"], index["J60"]))
    printed = ozawa_printed_fingers().set_index("equation").loc["bias", "matrix"]
    return extreme_rays(jacobian), printed


SHEATH = "a sheath to the first joint each skipped tendon reaches, if the actuators are in the base"


def routing_notes() -> list[dict]:
    """Series properties of the index finger's Jacobians and what they mean for routing."""
    index = index_matrices()
    rows = []
    for name in ("J59", "J60", "J62"):
        matrix = index[name]
        property_ = series_property(matrix)
        skip = [i + 1 for i, row in enumerate(matrix) if abs(row[0]) < 1e-12]
        rows.append(
            {
                "jacobian": name,
                "series property": property_,
                "TSTM": is_tstm(matrix),
                "CSTM": is_cstm(matrix),
                "tendons skipping joint 1": skip,
                "routing": "pulleys from the base" if property_ == "TSTM" else
                (SHEATH if skip else "pulleys"),
            }
        )  # fmt: skip
    return rows


def robustness_cases(spread: float = 0.2) -> list[tuple[str, str, Finger, Finger]]:
    """(design, case, nominal finger, perturbed finger) of the robustness study: torsion
    springs (a) or passive-tendon stiffnesses (b, c) made unequal by ±``spread``, or
    (b, c) one passive pretension ``spread`` too high; each design's nominal case first."""
    factors = np.array([1.0 - spread, 1.0, 1.0 + spread])
    cases = []
    for name, finger in gripper_designs().items():
        cases.append((name, "nominal", finger, finger))
        if name == "a":
            label = f"torsion springs ×{factors.round(2).tolist()}"
            cases.append((name, label, finger, finger.perturbed(torsion=finger.torsion * factors)))
        else:
            scale = np.resize(factors, finger.passive_stiffness.shape)
            label = f"passive stiffness ×{scale.round(2).tolist()}"
            cases.append((name, label, finger, finger.perturbed(passive_stiffness=finger.passive_stiffness * scale)))
            wrong = finger.pretension.copy()
            wrong[0] *= 1.0 + spread
            cases.append((name, f"pretension of tendon 1 ×{1 + spread:g}", finger, finger.perturbed(pretension=wrong)))
    return cases


def robustness(alpha_deg: float = 45.0, spread: float = 0.2) -> list[dict]:
    """What each gripper does to q1 = q2 = q3 when its parameters are off
    (:func:`robustness_cases`), under the actuator command that holds α with the
    nominal parameters.  Returns the resulting joint angles and the constraint
    error max q − min q (deg)."""
    q = np.full(3, np.radians(alpha_deg))
    rows = []
    for name, label, nominal, variant in robustness_cases(spread):
        result = variant.equilibrium(nominal.command_for(q))
        rows.append({"design": name, "case": label, "q_deg": np.degrees(result).round(3).tolist(),
                     "constraint_error_deg": float(np.degrees(constraint_error(variant, result)))})  # fmt: skip
    return rows


#: Index finger link lengths (m) for the fingertip load (not in the paper; a
#: human-sized finger): proximal, middle and distal phalanges.
PHALANGES = (0.045, 0.025, 0.020)


def index_finger(passive_stiffness: float = PASSIVE_STIFFNESS) -> Finger:
    """The index finger of §VI-B (Eqs. 59, 60) with elastic passive tendons."""
    index = index_matrices()
    passive = index["J60"]
    bias = np.sum(extreme_rays(passive), axis=0)
    return Finger("index", index["J59"], passive, np.zeros(4), np.full(2, passive_stiffness),
                  PASSIVE_PRETENSION * bias / bias.max())  # fmt: skip


def fingertip_torques(q, force: float) -> np.ndarray:
    """Joint torques of a fingertip force of ``force`` N pushing the tip back, perpendicular
    to the distal phalanx, in the flexion plane of joints 2–4 (joint 1 is abduction)."""
    angles = np.cumsum(np.asarray(q, dtype=float)[1:])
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
    angles = np.cumsum(_vector(q, 3, "q"))
    lengths = np.array(PHALANGES)
    jacobian = np.zeros((2, 3))
    for joint in range(3):
        jacobian[0, joint] = -np.sum(lengths[joint:] * np.sin(angles[joint:]))
        jacobian[1, joint] = np.sum(lengths[joint:] * np.cos(angles[joint:]))
    return jacobian


def fingertip_stiffness(finger: Finger, q) -> dict:
    """How a gripper resists a force on its fingertip alone, at posture q (small motions).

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
        smallest = float(np.linalg.eigvalsh(np.linalg.inv(tip @ np.linalg.solve(stiffness, tip.T))).min())
    return {"joint_stiffness_rank": rank, "smallest_tip_stiffness_n_per_m": smallest}


def uf_alone() -> Finger:
    """Design (a)'s tendons without its torsion springs: the UF-TDM (UF-4) alone."""
    return gripper_designs()["a"].perturbed(name="UF-4 alone", torsion=np.zeros(3))


def fingertip_table(alpha_deg: float = 30.0) -> list[dict]:
    """§III-B, "UF-TDMs cannot grasp an object with a fingertip, while CS-TDMs can",
    at the common bend α: class, joint-stiffness rank and fingertip stiffness of the
    UF-TDM alone and of the three grippers."""
    q = np.full(3, np.radians(alpha_deg))
    rows = []
    for finger in (uf_alone(), *gripper_designs().values()):
        rows.append({"finger": finger.name, "tendon class": finger.mechanism.classification,
                     "torsion springs": bool(np.any(finger.torsion > 0)), **fingertip_stiffness(finger, q)})  # fmt: skip
    return rows


#: Smallest active tension (N) of the index finger's Fig. 9 study: with the 1 N of
#: the grippers, a fingertip force above about 0.4 N slackens a tendon and soon
#: nothing holds the finger (:func:`slack_force`); 10 N keeps every tendon taut up to 2 N.
INDEX_MIN_TENSION = 10.0


def _contact_posture(finger: Finger, command, q0, force: float) -> np.ndarray:
    """Fixed point of the unilateral equilibrium under a fingertip force (the torques
    depend on the posture through the lever arms); damped so that it converges."""
    q = q0.copy()
    for _ in range(1000):
        updated = finger.equilibrium(command, fingertip_torques(q, force), unilateral=True)
        if np.abs(updated - q).max() < 1e-12:
            return updated
        q = 0.5 * (q + updated)
    raise InvalidInputError(f"no equilibrium found under a fingertip force of {force} N")


def index_contact(forces, bend_deg: float = 30.0, passive_stiffness: float = PASSIVE_STIFFNESS,
                  min_tension: float = INDEX_MIN_TENSION) -> list[dict]:  # fmt: skip
    """PIP (q3) and DIP (q4) against a fingertip force, the actuators holding the command that
    bends the free finger to q = (0, bend, bend, bend) with every tendon at least
    ``min_tension`` (Fig. 9 b → c).  Tendons are unilateral."""
    finger = index_finger(passive_stiffness)
    q0 = np.array([0.0, *np.radians([bend_deg] * 3)])
    command = finger.command_for(q0, min_tension)
    rows = []
    for force in forces:
        q = _contact_posture(finger, command, q0, float(force))
        rows.append({"force_n": float(force), "mp_deg": float(np.degrees(q[1])), "pip_deg": float(np.degrees(q[2])),
                     "dip_deg": float(np.degrees(q[3])),
                     "min_active_n": float(finger.active_tensions(q, command).min())})  # fmt: skip
    return rows


def slack_force(min_tension: float, bend_deg: float = 30.0, passive_stiffness: float = PASSIVE_STIFFNESS) -> float:
    """The fingertip force (N) at which the first active tendon of the index finger goes
    slack, for the bend command with every tendon at ``min_tension``; by bisection."""
    finger = index_finger(passive_stiffness)
    q0 = np.array([0.0, *np.radians([bend_deg] * 3)])
    command = finger.command_for(q0, min_tension)

    def slack(force):
        try:
            q = _contact_posture(finger, command, q0, force)
        except InvalidInputError:
            return True
        return bool(finger.active_tensions(q, command).min() <= 0)

    low, high = 0.0, 1.0
    while not slack(high):
        low, high = high, 2 * high
        if high > 1e3:
            raise InvalidInputError("no tendon goes slack below 1 kN")
    for _ in range(40):
        middle = 0.5 * (low + high)
        low, high = (low, middle) if slack(middle) else (middle, high)
    return 0.5 * (low + high)


# ---------------------------------------------------------------- pins instead of pulleys


def pin_crossing(angle, radius: float, pin_distance: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Length (m), moment arm (m) and the arm's derivative (m/rad) of a tendon crossing
    a joint between two bare pins, one on each link, ``pin_distance`` from the joint
    along the link and ``radius`` off its axis on the tendon's side; ``angle`` (rad)
    > 0 bends the joint so that the tendon's side becomes convex.

    The pins lie on a circle of radius R = √(d² + r²) about the joint, β₀ = π − 2
    atan(r/d) apart when straight, so the length is 2R sin((β₀ + angle)/2), the arm
    (its derivative) R cos((β₀ + angle)/2) and the arm's derivative
    −(R/2) sin((β₀ + angle)/2), which is −d/2 when straight.  A pulley of radius r
    has the arm r at every angle and a zero derivative.
    """
    radius, pin_distance = _scalar(radius, "pin radius"), _scalar(pin_distance, "pin distance")
    if radius < 0 or pin_distance <= 0:
        raise InvalidInputError(f"pin radius must be ≥ 0 and pin distance > 0, got {radius}, {pin_distance}")
    try:
        angle = np.asarray(angle, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInputError(f"angle must be a number or an array of numbers, got {angle!r}") from None
    if not np.all(np.isfinite(angle)) or np.abs(angle).max(initial=0.0) > MAX_VALUE:
        raise InvalidInputError(f"angles must be finite and at most {MAX_VALUE:g} rad in magnitude")
    reach = np.hypot(radius, pin_distance)
    half = (np.pi - 2.0 * np.arctan2(radius, pin_distance) + angle) / 2.0
    return 2.0 * reach * np.sin(half), reach * np.cos(half), -0.5 * reach * np.sin(half)


def pin_tendons(jacobian, q, pin_distance: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tendons routed over bare pins instead of the pulleys that the constant
    ``jacobian`` (rows = tendons) describes: each entry's magnitude is its pins'
    offset, its sign the side.  Returns the length changes from q = 0 (m), the
    posture-dependent Jacobian ∂L/∂q (m) and its diagonal derivative ∂²L/∂q_k²
    (m/rad), one row per tendon.  A tendon crosses every joint from its first to its
    last nonzero entry (a zero in between runs through the joint's axis)."""
    jacobian = np.atleast_2d(np.asarray(jacobian, dtype=float))
    q = np.asarray(q, dtype=float)
    change = np.zeros(len(jacobian))
    local = np.zeros_like(jacobian)
    curvature = np.zeros_like(jacobian)
    for i, row in enumerate(jacobian):
        crossed = np.flatnonzero(np.abs(row) > 0)
        if crossed.size == 0:
            continue
        for k in range(crossed[0], crossed[-1] + 1):
            side = 1.0 if row[k] >= 0 else -1.0
            length, arm, bend = pin_crossing(side * q[k], abs(row[k]), pin_distance)
            change[i] += length - pin_crossing(0.0, abs(row[k]), pin_distance)[0]
            local[i, k] = side * arm
            curvature[i, k] = bend
    return change, local, curvature


def pin_spreads(jacobian, q, pin_distance: float) -> np.ndarray:
    """Angle (rad) between the two pins of every crossing, seen from its joint (β₀ + the
    convex bend): 0 when the pins meet, π when the tendon runs through the joint's
    axis (its arm changes sign there)."""
    jacobian = np.atleast_2d(np.asarray(jacobian, dtype=float))
    q = np.asarray(q, dtype=float)
    spreads = []
    for row in jacobian:
        crossed = np.flatnonzero(np.abs(row) > 0)
        for k in range(crossed[0], crossed[-1] + 1) if crossed.size else ():
            side = 1.0 if row[k] >= 0 else -1.0
            spreads.append(np.pi - 2.0 * np.arctan2(abs(row[k]), pin_distance) + side * q[k])
    return np.array(spreads)


def pin_stiffness(finger: Finger, q, command, pin_distance: float) -> tuple[np.ndarray, np.ndarray]:
    """Joint stiffness (N·m/rad) and unbalanced torque (N·m) of ``finger`` at posture q
    under an actuator command, its tendons over bare pins, unilateral.

    K = Σ k_i J_iᵀJ_i + Σ f_i diag(∂²L_i/∂q²) + K_s: the second sum is the
    geometric stiffness of a tensioned tendon whose arm changes with the angle
    (−f d/2 per crossing when straight); pulleys do not have it.
    """
    command = np.asarray(command, dtype=float)
    q = np.asarray(q, dtype=float)
    stiffness = np.diag(finger.torsion).astype(float)
    torque = -finger.torsion * q
    parts = [(finger.active, np.full(len(finger.active), finger.servo), finger.servo * command)]
    if len(finger.passive):
        parts.append((finger.passive, finger.passive_stiffness, finger.pretension))
    for matrix, gains, offsets in parts:
        change, local, curvature = pin_tendons(matrix, q, pin_distance)
        tensions = offsets + gains * change
        taut = tensions > 0
        stiffness += local[taut].T @ (gains[taut, None] * local[taut]) + np.diag(tensions[taut] @ curvature[taut])
        torque -= local[taut].T @ tensions[taut]
    return stiffness, torque


def pin_table(angles_deg=(0.0, 45.0), pin_distances=(0.0025, 0.005, 0.010)) -> list[dict]:
    """Bare pins instead of pulleys, for each gripper: the smallest eigenvalue of the
    joint stiffness at the common bend α under the command that holds α with
    pulleys, beside the pulley finger's; and the torque that the pins leave
    unbalanced there (zero with pulleys).  A negative eigenvalue: the posture is
    unstable, the finger falls away from q1 = q2 = q3."""
    rows = []
    for name, finger in gripper_designs().items():
        pulley = np.linalg.eigvalsh(finger.servo * finger.active.T @ finger.active + finger.stiffness()).min()
        for alpha in angles_deg:
            q = np.full(3, np.radians(alpha))
            command = finger.command_for(q)
            for distance in pin_distances:
                stiffness, torque = pin_stiffness(finger, q, command, distance)
                rows.append({"design": name, "alpha_deg": float(alpha), "pin_distance_mm": distance * 1e3,
                             "smallest_stiffness_pulleys": float(pulley),
                             "smallest_stiffness_pins": float(np.linalg.eigvalsh(stiffness).min()),
                             "unbalanced_torque_nm": float(np.abs(torque).max())})  # fmt: skip
    return rows


def pin_arm_table(angles_deg=(-60.0, -30.0, 0.0, 30.0, 60.0, 90.0), pin_distances=(0.0025, 0.005, 0.010),
                  radius: float = PULLEY_RADIUS) -> list[dict]:  # fmt: skip
    """Moment arm of a bare-pin crossing over the pulley radius, against the joint angle
    (> 0: the tendon's side convex), for a few pin distances."""
    rows = []
    for distance in pin_distances:
        arms = pin_crossing(np.radians(angles_deg), radius, distance)[1] / radius
        rows.append({"pin_distance_mm": distance * 1e3, **{f"{a:+.0f}°": float(v) for a, v in zip(angles_deg, arms)}})
    return rows
