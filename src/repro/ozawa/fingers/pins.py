"""Bare pins instead of pulleys (Ozawa §VI, why the designs need pulleys): a tendon
crossing a joint between two pins, one on each link, has a moment arm that
changes with the joint angle, so no pin routing realises a constant Jacobian.
"""

from __future__ import annotations

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_JOINT_ANGLE, MAX_VALUE, as_angles, as_array, as_jacobian, as_scalar, as_vector
from repro.ozawa.fingers.model import MAX_PULLEY_RADIUS, Finger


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
    radius, pin_distance = as_scalar(radius, "pin radius"), _pin_distance(pin_distance)
    if radius < 0:
        raise InvalidInputError(f"pin radius must be ≥ 0, got {radius}")
    angle = as_array(angle, None, "angle", MAX_JOINT_ANGLE, " rad")
    reach = np.hypot(radius, pin_distance)
    half = (np.pi - 2.0 * np.arctan2(radius, pin_distance) + angle) / 2.0
    return 2.0 * reach * np.sin(half), reach * np.cos(half), -0.5 * reach * np.sin(half)


def _pin_distance(value) -> float:
    """The pins' distance from their joint along the link (m): in (0, :data:`~repro.ozawa.fingers.model.MAX_PULLEY_RADIUS`]."""
    distance = as_scalar(value, "pin distance")
    if not 0.0 < distance <= MAX_PULLEY_RADIUS:
        raise InvalidInputError(f"pin distance must lie in (0, {MAX_PULLEY_RADIUS:g}] m, got {distance}")
    return distance


def _routing(jacobian, q) -> tuple[np.ndarray, np.ndarray]:
    """A tendon Jacobian (a row, or rows = tendons) and one angle per joint of it."""
    jacobian = np.atleast_2d(as_jacobian(np.atleast_2d(as_array(jacobian, None, "jacobian", MAX_VALUE)), "jacobian"))
    if not jacobian.shape[0] or not jacobian.shape[1]:
        raise InvalidInputError("jacobian must have at least one tendon and one joint")
    return jacobian, as_angles(q, jacobian.shape[1], "q")


def pin_tendons(jacobian, q, pin_distance: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tendons routed over bare pins instead of the pulleys that the constant
    ``jacobian`` (rows = tendons) describes: each entry's magnitude is its pins'
    offset, its sign the side.  Returns the length changes from q = 0 (m), the
    posture-dependent Jacobian ∂L/∂q (m) and its diagonal derivative ∂²L/∂q_k²
    (m/rad), one row per tendon.  A tendon crosses every joint from its first to its
    last nonzero entry (a zero in between runs through the joint's axis)."""
    jacobian, q = _routing(jacobian, q)
    pin_distance = _pin_distance(pin_distance)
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
    jacobian, q = _routing(jacobian, q)
    pin_distance = _pin_distance(pin_distance)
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
    if not isinstance(finger, Finger):
        raise InvalidInputError(f"finger must be a Finger, got {type(finger).__name__}")
    command = as_vector(command, len(finger.active), "command")
    q = as_angles(q, finger.joints, "q")
    pin_distance = _pin_distance(pin_distance)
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
