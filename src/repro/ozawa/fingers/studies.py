"""The quasi-static studies of Ozawa §VI on the designed fingers: tensions over a
bend, the computed Jacobians against the printed ones, routing notes,
robustness to unequal springs, fingertip grasps (§III-B), the index finger
under a fingertip force, and the pin routings.
"""

from __future__ import annotations

import math

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_JOINT_ANGLE, as_array, as_bounded, describe
from repro.ozawa.data import ozawa_printed_fingers
from repro.ozawa.fingers.model import (
    INDEX_MIN_TENSION,
    MAX_PULLEY_RADIUS,
    PASSIVE_STIFFNESS,
    PULLEY_RADIUS,
    Finger,
    check_radius,
    constraint_error,
    contact_posture,
    fingertip_stiffness,
    gripper_designs,
    index_finger,
    index_matrices,
    uf_alone,
)
from repro.ozawa.fingers.pins import pin_crossing, pin_stiffness
from repro.ozawa.tdm.design import is_cstm, is_tstm, series_property
from repro.ozawa.tdm.mechanism import extreme_rays

# Bounds of the finger studies' inputs (the fingers' own are in repro.ozawa.fingers.model).

#: Largest joint angle (deg) a study accepts: :data:`repro.common.validate.MAX_JOINT_ANGLE`
#: (a full turn) in degrees, since the studies take their angles in degrees.
MAX_ANGLE_DEG = math.degrees(MAX_JOINT_ANGLE)

#: Largest tendon tension (N) a study may ask the tendons to keep (``min_tension``):
#: a 1 mm steel cable, the strongest a hand-sized finger carries, breaks near 1 kN,
#: and :func:`slack_force` gives up its search at a 1 kN fingertip force.
MAX_TENDON_TENSION = 1e3

#: Largest fingertip force (N, either sign): the bound at which :func:`slack_force`
#: gives up (a human fingertip presses with tens of newtons).
MAX_TIP_FORCE = 1e3

#: Largest relative change ``spread`` of the robustness study: spring tolerances are
#: about ±10 %, and below 1 every perturbed spring keeps a tenth of its stiffness.
MAX_SPREAD = 0.9

#: Most rows (angles, forces, pin distances) one table function computes: each row
#: is a quasi-static solve of milliseconds; the book's tables have at most seven.
MAX_ROWS = 1000


def check_finger(finger, name: str = "finger") -> Finger:
    """``finger`` itself if it is a :class:`repro.ozawa.fingers.model.Finger`, or raise naming ``name``."""
    if not isinstance(finger, Finger):
        raise InvalidInputError(f"{name} must be a Finger, got {describe(finger)}")
    return finger


def check_angle_deg(value, name: str) -> float:
    """One joint angle (deg) within ±:data:`MAX_ANGLE_DEG`, or raise naming ``name``."""
    return as_bounded(value, name, -MAX_ANGLE_DEG, MAX_ANGLE_DEG, " deg")


def check_series(values, name: str, bound: float, unit: str, *, low: float | None = None, most: int = MAX_ROWS) -> np.ndarray:
    """A non-empty sequence of at most ``most`` numbers, each within ±``bound`` (or in
    [``low``, ``bound``]), or raise naming ``name``."""
    array = as_array(values, (None,), name, bound, unit, low=low)
    if not 1 <= array.size <= most:
        raise InvalidInputError(f"{name} must hold 1 to {most} values, got {array.size}")
    return array


def check_angles_deg(values, name: str, most: int = MAX_ROWS) -> np.ndarray:
    """A sequence of joint angles (deg) for :func:`check_series`, within ±:data:`MAX_ANGLE_DEG`."""
    return check_series(values, name, MAX_ANGLE_DEG, " deg", most=most)


def check_min_tension(value) -> float:
    """The smallest tendon tension (N) a command keeps: in [0, :data:`MAX_TENDON_TENSION`]."""
    return as_bounded(value, "min_tension", 0.0, MAX_TENDON_TENSION, " N")


def check_forces(values, most: int = MAX_ROWS) -> np.ndarray:
    """Fingertip forces (N) for :func:`check_series`, within ±:data:`MAX_TIP_FORCE`."""
    return check_series(values, "forces", MAX_TIP_FORCE, " N", most=most)


def check_pin_distances(values, most: int = MAX_ROWS) -> np.ndarray:
    """Pin distances (m) for :func:`check_series`, in (0, :data:`repro.ozawa.fingers.model.MAX_PULLEY_RADIUS`]
    (the bound of :func:`repro.ozawa.fingers.pins.pin_crossing`)."""
    array = check_series(values, "pin_distances", MAX_PULLEY_RADIUS, " m", low=0.0, most=most)
    if not np.all(array > 0):
        raise InvalidInputError(f"pin_distances must be positive, got {describe(array)}")
    return array


def tensions_over_bend(finger: Finger, angles_deg) -> list[dict]:
    """Active and passive tensions holding the common bend q1 = q2 = q3 = α (Ozawa
    Eqs. (47)–(49) for design (a), Ozawa Eq. (53) for (b) and (c))."""
    check_finger(finger)
    angles = check_angles_deg(angles_deg, "angles_deg").tolist()
    rows = []
    for alpha in angles:
        q = np.full(finger.joints, np.radians(alpha))
        rows.append(
            {
                "alpha_deg": float(alpha),
                "active_n": finger.hold(q).tolist(),
                "passive_n": finger.passive_tensions(q).tolist(),
            }
        )
    return rows


def printed_comparison() -> list[dict]:
    """Each computed §VI matrix (Ozawa Eqs. (46), (52), (55), (59), (60), (62)) beside the printed one."""
    printed = ozawa_printed_fingers().set_index("equation")
    grippers = gripper_designs(radius=1.0)
    index = index_matrices()
    computed = {
        "46": (grippers["a"].active / 2.0, "P̄₁W̄₁T̄₁ with P̄₁ = I (as the text says)"),
        "52": (grippers["b"].passive, "P̄₂W̄₂T̄₂, W̄₂ = [I; −I]"),
        "55": (grippers["c"].passive, "P̄₂W̄₂T̄₂, W̄₂ of Ozawa Eq. (54)"),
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
    """The sub-bias forces (Ozawa Def. 4.1) of the index finger [J59; J60] (computed) and the
    basis of f_b printed after Ozawa Eq. (60)."""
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
    (b, c) one passive pretension ``spread`` too high; each design's nominal case first.
    ``spread`` lies in [0, :data:`MAX_SPREAD`]."""
    spread = as_bounded(spread, "spread", 0.0, MAX_SPREAD)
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
    nominal parameters: §VI-A says design (a) needs equal joint springs, and by
    Ozawa Eq. (53) the tensions of (b) and (c) do not depend on the posture.  Returns the
    resulting joint angles and the constraint error max q − min q (deg)."""
    q = np.full(3, np.radians(check_angle_deg(alpha_deg, "alpha_deg")))
    rows = []
    for name, label, nominal, variant in robustness_cases(spread):
        result = variant.equilibrium(nominal.command_for(q))
        rows.append({"design": name, "case": label, "q_deg": np.degrees(result).round(3).tolist(),
                     "constraint_error_deg": float(np.degrees(constraint_error(result)))})  # fmt: skip
    return rows


def fingertip_table(alpha_deg: float = 30.0) -> list[dict]:
    """§III-B, "UF-TDMs cannot grasp an object with a fingertip, while CS-TDMs can",
    at the common bend α: class, joint-stiffness rank and fingertip stiffness of the
    UF-TDM alone and of the three grippers."""
    q = np.full(3, np.radians(check_angle_deg(alpha_deg, "alpha_deg")))
    rows = []
    for finger in (uf_alone(), *gripper_designs().values()):
        rows.append({"finger": finger.name, "tendon class": finger.mechanism.classification,
                     "torsion springs": bool(np.any(finger.torsion > 0)), **fingertip_stiffness(finger, q)})  # fmt: skip
    return rows


def index_contact(forces, bend_deg: float = 30.0, passive_stiffness: float = PASSIVE_STIFFNESS,
                  min_tension: float = INDEX_MIN_TENSION) -> list[dict]:  # fmt: skip
    """PIP (q3) and DIP (q4) against a fingertip force, the actuators holding the command that
    bends the free finger to q = (0, bend, bend, bend) with every tendon at least
    ``min_tension`` (Fig. 9 b → c).  Tendons are unilateral."""
    forces = check_forces(forces).tolist()
    bend_deg, min_tension = check_angle_deg(bend_deg, "bend_deg"), check_min_tension(min_tension)
    finger = index_finger(passive_stiffness)
    q0 = np.array([0.0, *np.radians([bend_deg] * 3)])
    command = finger.command_for(q0, min_tension)
    rows = []
    for force in forces:
        q = contact_posture(finger, command, q0, float(force))
        rows.append({"force_n": float(force), "mp_deg": float(np.degrees(q[1])), "pip_deg": float(np.degrees(q[2])),
                     "dip_deg": float(np.degrees(q[3])),
                     "min_active_n": float(finger.active_tensions(q, command).min())})  # fmt: skip
    return rows


def slack_force(min_tension: float, bend_deg: float = 30.0, passive_stiffness: float = PASSIVE_STIFFNESS) -> float:
    """The fingertip force (N) at which the first active tendon of the index finger goes
    slack, for the bend command with every tendon at ``min_tension``; by bisection."""
    min_tension, bend_deg = check_min_tension(min_tension), check_angle_deg(bend_deg, "bend_deg")
    finger = index_finger(passive_stiffness)
    q0 = np.array([0.0, *np.radians([bend_deg] * 3)])
    command = finger.command_for(q0, min_tension)

    def slack(force):
        try:
            q = contact_posture(finger, command, q0, force)
        except InvalidInputError:
            return True
        return bool(finger.active_tensions(q, command).min() <= 0)

    low, high = 0.0, 1.0
    while not slack(high):
        low, high = high, 2 * high
        if high > MAX_TIP_FORCE:
            raise InvalidInputError(f"no tendon goes slack below {MAX_TIP_FORCE:g} N")
    for _ in range(40):
        middle = 0.5 * (low + high)
        low, high = (low, middle) if slack(middle) else (middle, high)
    return 0.5 * (low + high)


def pin_table(angles_deg=(0.0, 45.0), pin_distances=(0.0025, 0.005, 0.010)) -> list[dict]:
    """Bare pins instead of pulleys, for each gripper: the smallest eigenvalue of the
    joint stiffness at the common bend α under the command that holds α with
    pulleys, beside the pulley finger's; and the torque that the pins leave
    unbalanced there (zero with pulleys).  A negative eigenvalue: the posture is
    unstable, the finger falls away from q1 = q2 = q3."""
    # Plain floats, as the defaults are: the rows hold them as given.
    angles_deg, pin_distances = check_angles_deg(angles_deg, "angles_deg").tolist(), check_pin_distances(pin_distances).tolist()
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
    # Plain floats, as the defaults are: the rows hold them as given.
    angles_deg, pin_distances = check_angles_deg(angles_deg, "angles_deg").tolist(), check_pin_distances(pin_distances).tolist()
    radius = check_radius(radius)
    rows = []
    for distance in pin_distances:
        arms = pin_crossing(np.radians(angles_deg), radius, distance)[1] / radius
        rows.append({"pin_distance_mm": distance * 1e3, **{f"{a:+.0f}°": float(v) for a, v in zip(angles_deg, arms)}})
    return rows


def case_value(rows, design: str, case: str, column: str = "constraint_error_deg") -> float:
    """The ``column`` of the one row of ``rows`` (a DataFrame of :func:`robustness`'s rows)
    for ``design`` whose case begins with ``case``."""
    if not hasattr(rows, "columns") or not {"design", "case", column} <= set(rows.columns):
        raise InvalidInputError(f"rows must be a DataFrame with design, case and {column!r} columns, got {describe(rows)}")
    if not isinstance(case, str):
        raise InvalidInputError(f"case must be a text, got {describe(case)}")
    found = rows[(rows.design == design) & rows.case.str.startswith(case)]
    if len(found) != 1:
        raise InvalidInputError(f"{len(found)} rows of design {design!r} begin with case {case!r}, not one")
    return float(found[column].iloc[0])
