"""Beyond both papers: Takuma's one-wire monopod in the taxonomy of Ozawa et al.
(chapter *A bridge*).  It composes both papers, so it lives at the top of the
package, beside the command line and the status table.

Ozawa writes a tendon's effect on the joints as ``τ = −Jᵀ f`` with ``J = ∂L/∂θ``
(Ozawa Eq. (3)); for Takuma's wire ``∂L/∂θ = −(ρ1, ρ2, ρ3)``, the moment arms of
Takuma Eq. (3) (the first-principles statics of :func:`repro.takuma.leg.statics.wire_torques`).
"""

from __future__ import annotations

import numpy as np

from repro.ozawa.tdm.design import canonical_w, design_product
from repro.ozawa.tdm.mechanism import Mechanism
from repro.takuma.data import parameters_or_default
from repro.takuma.leg.model import MonopodParameters, joint_positions, toe_jacobian
from repro.takuma.leg.statics import moment_arms
from repro.takuma.paper.tables import printed_jump_points


def jump_routing(params: MonopodParameters | None = None) -> np.ndarray:
    """P0…P3 (Σ0, jumping posture) of the routing of the paper's successful jump."""
    return printed_jump_points(parameters_or_default(params), "successful")


def wire_mechanism(params: MonopodParameters | None = None, points=None) -> Mechanism:
    """Takuma's wire as one active tendon of Ozawa's, ``J = ∂L/∂θ = −(ρ1, ρ2, ρ3)`` at
    the jumping posture (``points`` default: :func:`jump_routing`)."""
    params = parameters_or_default(params)
    points = jump_routing(params) if points is None else points
    joints = joint_positions(params.jump_posture, params.lengths)[:3]
    return Mechanism.from_lists([(-moment_arms(points, joints)).tolist()])


def standing_mechanism(params: MonopodParameters | None = None, points=None) -> tuple[Mechanism, np.ndarray]:
    """The leg with its toe on the ground: the one motion ``n`` of the joints that keeps
    the toe in place (the null space of the toe Jacobian of Takuma Eq. (1), oriented so that
    the wire lengthens along it) and the wire as a one-joint tendon along it, ``J n``."""
    params = parameters_or_default(params)
    wire = wire_mechanism(params, points)
    motion = np.linalg.svd(toe_jacobian(params.jump_posture, params.lengths))[2][-1]
    motion = motion if motion @ wire.active[0] > 0 else -motion
    return Mechanism.from_lists([[float(wire.active[0] @ motion)]]), motion


def full_design(params: MonopodParameters | None = None, points=None) -> Mechanism:
    """What Ozawa's design method (§V, Ozawa Eq. (27)) gives for the same three joints when each
    must be controllable: four tendons, ``P̄ W̄ T̄`` with the canonical W̄ of three
    degrees of freedom and four tendons, ``T̄ = I`` and pulleys ``P̄ = r I``, the radius r
    the wire's largest moment arm."""
    radius = float(np.abs(wire_mechanism(params, points).active).max())
    return Mechanism.from_lists(design_product(radius * np.eye(4), canonical_w(3, 4, a=[1.0, 1.0, 1.0]), np.eye(3)).tolist())
