"""Symbolic checks of Takuma's equations (sympy)."""

from __future__ import annotations

import sympy as sp


def eq4_at_vertical_minus_eq5() -> sp.Matrix:
    """Takuma Eq. (4) at ξ = π/2 minus Takuma Eq. (5), simplified: the zero vector if the latter follows.

    Both sides are written from scratch here: the toe expression under Takuma Eq. (1),
    its Jacobian by differentiation, its rotation R as printed, and Takuma Eq. (5) as printed.
    """
    t1, t2, t3, l1, l2, l3, l4, k = sp.symbols("theta1 theta2 theta3 l1 l2 l3 l4 K", real=True)
    theta = t1 + t2 + t3
    x = l2 * sp.sin(t1) + l3 * sp.sin(t1 + t2) + l4 * sp.sin(theta)
    y = -l1 - l2 * sp.cos(t1) - l3 * sp.cos(t1 + t2) - l4 * sp.cos(theta)
    jacobian = sp.Matrix([x, y]).jacobian([t1, t2, t3])
    rotation = sp.Matrix([[sp.sin(theta), sp.cos(theta)], [-sp.cos(theta), sp.sin(theta)]])
    xi = sp.pi / 2
    eq4 = k * jacobian.T * rotation * sp.Matrix([sp.cos(xi), sp.sin(xi)])
    eq5 = k * sp.Matrix([l2 * sp.cos(t2 + t3) + l3 * sp.cos(t3) + l4, l3 * sp.cos(t3) + l4, l4])
    return sp.simplify(eq4 - eq5)


def wire_minus_eq2_structure() -> sp.Matrix:
    """``Mᵀ D − I`` for ``φ = M θ``: zero, i.e. summing the rows of Takuma Eq. (2) from joint i
    outward gives the wire's generalised force of joint i (chapter *The monopod model*)."""
    m = sp.Matrix([[1, 0, 0], [1, 1, 0], [1, 1, 1]])
    d = sp.Matrix([[1, -1, 0], [0, 1, -1], [0, 0, 1]])
    return sp.simplify(m.T * d - sp.eye(3))
