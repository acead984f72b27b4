"""Takuma's §2.3 construction on any planar serial chain of N ≥ 2 revolute joints.

The chain has N + 1 links, numbered from the base (link 0, which carries the
actuator and the wire end P0) to the last link (link N, which carries the toe and
the other wire end P_N); joint k (k = 1…N) joins link k−1 to link k.  The wire
runs P0 → P1 → … → P_N over pin pulleys, pulley P_i (i = 1…N−1) on link i, so that
segment i (from P_{i−1} to P_i) is the one segment that crosses joint J_i.

Frames generalise those of :mod:`repro.takuma.leg.model` (for N = 3 they are the same):

* Σ0 is fixed to the base: origin at the top of the base link, Y0 along it
  pointing up; J1 = (0, −l0).  Each θk is counter-clockwise positive, zero when
  link k hangs straight down along −Y0; link k's body frame has its origin at J_k
  and is turned by φk = θ1 + … + θk (the base's: Σ0 itself).
* Σk is fixed to the last link: origin at the toe, Xk along the last link
  (from J_N towards its tip), Yk = Xk turned by +90°; the toe force (Fx, Fy) is
  stated in Σk (the force the toe exerts on the ground; Fy < 0 pushes down), and
  the anchors and pulleys are stated in Σk at a reference posture and carried
  with their links, as the paper states P0 and P3 (§2.4).

Statics (the two models of :mod:`repro.takuma.leg.statics`, with N joints):
``wire`` is ``Q = −T ∂L/∂θ = T ρ`` and ``paper`` is Takuma Eq. (2) generalised,
``τ_k = T (ρ_k − ρ_{k+1})``, ``τ_N = T ρ_N`` (the printed sign reversed, as
:data:`repro.takuma.leg.statics.PAPER_SIGN`), with the moment arms
``ρ_i = (p_i − j_i) ⊗ e_i`` of Takuma Eq. (3).  Takuma Eq. (1) with the toe Jacobian of the chain
gives the arms a requested force needs (:func:`required_arms`).

The construction (:func:`design`):

1. the circles C_i about J_i with radii ``|ρ_i|``;
2. t_1 through P0 tangent to C_1 and t_N through P_N tangent to C_N;
3. for i = 1…N−2 the pulley P_i at a chosen distance ``s_i`` along t_i, and
   t_{i+1} through it tangent to C_{i+1};
4. P_{N−1} where t_{N−1} meets t_N.

**Free parameters**: the N − 2 distances ``s_1 … s_{N−2}`` (for N = 3 the single
distance of P1 from P0 along t1, the paper's step 6-1; for N = 2 none: P1 is
t_1 ∩ t_2).  The caller gives them as ``free``; by default :func:`default_free`
chooses them (a cheap rule, stated there).

**Sign rule**: the sign of ρ_i says on which side of J_i the wire passes.  The
segment from P_{i−1} to P_i, traversed in that direction, must have the moment
arm −ρ_i about J_i (so that e_i, pointing back to P_{i−1}, has +ρ_i); the segment
from P_N to P_{N−1} must have +ρ_N about J_N.  Lines t_1…t_{N−2} and t_N are taken
oriented from their fixed point *towards* their tangent point (the choice of
:mod:`repro.takuma.leg.design`); the closing line t_{N−1} may be either tangent,
whichever meets t_N where every segment keeps its sign; when both do, the one
whose pulleys sit nearer their links is kept.  A construction with no such choice
is refused, never returned.

Feasibility (:func:`check_feasible`): every pulley within its bracket's reach of
its link's axis, no wire segment crossing another link's axis (when the wire runs
in the links' plane) or passing a joint closer than the joint radius, and the wire
shortening as the leg extends.  Drawings: :func:`draw_design`, :func:`plot_designs`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from matplotlib.figure import Figure

from repro.common.errors import InfeasibleDesignError, InvalidInputError, PulleyOffLinkError, SingularConfigurationError
from repro.common.plotting import FORCE_COLOUR, LINK_COLOUR, WIRE_COLOUR, subplots
from repro.common.validate import MAX_COORDINATE, MAX_JOINT_ANGLE, MAX_SCALAR, as_array, as_bounded, as_count, as_point, describe
from repro.takuma.leg.model import MAX_LENGTH, MAX_TOE_FORCE, check_tension
from repro.takuma.leg.statics import check_statics

#: Most joints a chain may have: a leg or a finger has a handful; the bound keeps a
#: typing error (a list of 10⁶ lengths) from building a huge system.
MAX_CHAIN_JOINTS = 12

#: Tolerance (m) on the moment arm of the closing segment, which tells the admissible tangent
#: from the one on the wrong side.  Rounding leaves about 1e-16 m; design.py's 1e-9 m
#: (:data:`repro.takuma.leg.design.ARM_TOLERANCE`) would accept, for an arm under 5e-10 m, the
#: tangent with the opposite sign, a force error of up to 2e-9 m × T / lever (3e-6 N at 50 N
#: over the 30 mm foot), more than the 1e-9 N a design is held to.
ARM_TOLERANCE = 1e-12

#: Range (m, along the line from the previous pulley) and grid step searched for the
#: last free distance: the grid of :data:`repro.takuma.leg.design.P1_SEARCH`.
FREE_SEARCH = (0.005, 0.40, 0.002)

#: Grid refinements of the default free distance: each spans two steps of the
#: previous grid with :data:`REFINE_POINTS` points.  One takes the 2 mm step of the
#: coarse grid to 10 µm, a thousandth of the smallest pin pulley and finer than any
#: bracket is made; :func:`repro.takuma.leg.design.default_p1_distance` refines its own
#: search to 0.1 µm, so the two defaults may differ by up to 5 µm along t1.  Each
#: grid costs about as much as any other (numpy's per-call overhead dominates), so a
#: second round would cost a third more time for a precision no builder can use.
REFINE_ROUNDS = 1
#: Points of each refinement grid.
REFINE_POINTS = 401

#: Shortest wire segment (m) of a routing: two pin pulleys (or a pulley and a wire end)
#: closer than a millimetre touch, and a shorter segment's direction, hence its
#: moment arm, is lost to rounding.
MIN_SEGMENT = 1e-3

#: Stand-in gap (m) of a free distance with no admissible construction.
INFEASIBLE_GAP = 1e6


class WireThroughLinkError(InfeasibleDesignError):
    """A wire segment crosses the axis of a link, or passes a joint closer than its radius."""


class SlackWireError(InfeasibleDesignError):
    """The wire would lengthen (go slack under a pulling actuator) as the leg extends."""


class NoRoutingError(InfeasibleDesignError):
    """No routing meets the request: a circle has no tangent through its point, or the
    closing tangent meets t_N nowhere the sign rule allows."""


def _at_design(method):
    """Memoise ``method`` at the design posture (``theta`` None) on the instance: a design
    evaluates the same kinematics many times, and a chain is immutable."""

    def wrapper(self, theta=None):
        if theta is not None:
            return method(self, theta)
        memo = self._memo
        if method.__name__ not in memo:
            value = method(self, None)
            for array in value if isinstance(value, tuple) else (value,):
                if isinstance(array, np.ndarray):
                    array.flags.writeable = False
            memo[method.__name__] = value
        return memo[method.__name__]

    wrapper.__name__, wrapper.__doc__, wrapper.__wrapped__ = method.__name__, method.__doc__, method
    return wrapper


def _rot(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


def _cross(a, b) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


@dataclass(frozen=True)
class Chain:
    """A planar serial chain with one wire (SI units).

    * ``lengths``: the N + 1 link lengths, base first (the base's from the Σ0
      origin to J1, the last link's from J_N to its tip);
    * ``posture``: θ1…θN (rad), the posture at which the routing is designed;
    * ``reference``: the posture at which ``p0_k``, ``pn_k`` (and pulleys handed to
      :meth:`points_from_k`) are stated in Σk (default: ``posture``);
    * ``reaches``: for pulley P1…P_{N−1}, the farthest (m) its bracket may hold it
      from the axis of its link;
    * ``tension``: the actuator's pull (N);
    * ``toe``: the toe in the last link's body frame (default its tip, (0, −l_N));
    * ``joint_radius``: the radius (m) of each joint's axle boss, which no wire
      segment may pass closer than;
    * ``wire_in_link_plane``: the wire runs in the plane of the links, so that no
      segment may cross the axis of a link other than the two that hold its ends
      (False: it runs in a plane beside them, and only the joints' axles, which
      pass through every plane, are in its way);
    * ``names``: the link names (default ``link0``…).
    """

    lengths: tuple[float, ...]
    posture: tuple[float, ...]
    p0_k: tuple[float, float]
    pn_k: tuple[float, float]
    reaches: tuple[float, ...]
    tension: float
    reference: tuple[float, ...] | None = None
    toe: tuple[float, float] | None = None
    joint_radius: float = 0.0
    wire_in_link_plane: bool = True
    names: tuple[str, ...] = field(default=())

    def __post_init__(self):
        lengths = as_array(self.lengths, (None,), "lengths", MAX_LENGTH, " m", low=0.0, low_open=True)
        n = lengths.size - 1
        as_count(n, "number of joints (links − 1)", 2, MAX_CHAIN_JOINTS)
        set_ = object.__setattr__
        set_(self, "lengths", tuple(map(float, lengths)))
        set_(self, "posture", tuple(map(float, as_array(self.posture, (n,), "posture", MAX_JOINT_ANGLE, " rad"))))
        reference = self.posture if self.reference is None else self.reference
        set_(self, "reference", tuple(map(float, as_array(reference, (n,), "reference posture", MAX_JOINT_ANGLE, " rad"))))
        set_(self, "p0_k", tuple(map(float, as_array(self.p0_k, (2,), "p0", MAX_LENGTH, " m"))))
        set_(self, "pn_k", tuple(map(float, as_array(self.pn_k, (2,), "pn", MAX_LENGTH, " m"))))
        reaches = as_array(self.reaches, (n - 1,), "pulley reaches", MAX_LENGTH, " m", low=0.0)
        set_(self, "reaches", tuple(map(float, reaches)))
        set_(self, "tension", check_tension(self.tension))
        toe = (0.0, -self.lengths[-1]) if self.toe is None else self.toe
        set_(self, "toe", tuple(map(float, as_array(toe, (2,), "toe", MAX_LENGTH, " m"))))
        set_(self, "joint_radius", as_bounded(self.joint_radius, "joint_radius", 0.0, MAX_LENGTH, " m"))
        if not isinstance(self.wire_in_link_plane, bool):
            raise InvalidInputError(f"wire_in_link_plane must be true or false, got {self.wire_in_link_plane!r}")
        names = tuple(self.names) or tuple(f"link{i}" for i in range(n + 1))
        if len(names) != n + 1 or not all(isinstance(name, str) and name for name in names):
            raise InvalidInputError(f"names must be {n + 1} non-empty texts, one per link, got {names!r}")
        set_(self, "names", names)
        set_(self, "_memo", {})
        set_(self, "_design_frames", self._compute_frames(np.array(self.posture)))
        set_(self, "_reference_frames", self._compute_frames(np.array(self.reference)))

    @property
    def joints(self) -> int:
        """N, the number of joints."""
        return len(self.lengths) - 1

    # ------------------------------------------------------------ kinematics

    def posture_or_design(self, theta) -> np.ndarray:
        if theta is None:
            return np.array(self.posture)
        return as_array(theta, (self.joints,), "theta", MAX_JOINT_ANGLE, " rad")

    def frames(self, theta=None) -> tuple[np.ndarray, np.ndarray]:
        """Origins (N+1 × 2, Σ0) and angles φ (N+1) of the links' body frames at ``theta``
        (read-only arrays; those of the design and reference postures are computed once)."""
        if theta is None:
            return self._design_frames
        if theta is self.reference:
            return self._reference_frames
        return self._compute_frames(self.posture_or_design(theta))

    def _compute_frames(self, theta) -> tuple[np.ndarray, np.ndarray]:
        phi = np.concatenate(([0.0], np.cumsum(theta)))
        origins = np.empty((self.joints + 1, 2))
        origins[0] = 0.0
        origins[1] = (0.0, -self.lengths[0])
        for k in range(1, self.joints):
            origins[k + 1] = origins[k] + self.lengths[k] * np.array([math.sin(phi[k]), -math.cos(phi[k])])
        origins.flags.writeable = phi.flags.writeable = False
        return origins, phi

    def joint_positions(self, theta=None) -> np.ndarray:
        """J1…J_N in Σ0 (N × 2)."""
        return self.frames(theta)[0][1:]

    @_at_design
    def tips(self, theta=None) -> np.ndarray:
        """The distal end of every link (N+1 × 2): J1…J_N and the last link's tip."""
        origins, phi = self.frames(theta)
        tip = origins[-1] + self.lengths[-1] * np.array([math.sin(phi[-1]), -math.cos(phi[-1])])
        return np.vstack((origins[1:], tip))

    @_at_design
    def toe_position(self, theta=None) -> np.ndarray:
        origins, phi = self.frames(theta)
        return origins[-1] + _rot(phi[-1]) @ np.array(self.toe)

    @_at_design
    def foot_rotation(self, theta=None) -> np.ndarray:
        """The matrix R of Takuma Eq. (1): columns Xk, Yk of Σk in Σ0 (Xk along the last link)."""
        phi = float(self.frames(theta)[1][-1])
        return np.array([[math.sin(phi), math.cos(phi)], [-math.cos(phi), math.sin(phi)]])

    @_at_design
    def toe_jacobian(self, theta=None) -> np.ndarray:
        """The 2×N Jacobian ∂toe/∂θ (Takuma Eq. (1)): column k is ẑ × (toe − J_k)."""
        toe = self.toe_position(theta)
        offsets = toe - self.joint_positions(theta)
        return np.vstack((-offsets[:, 1], offsets[:, 0]))

    @_at_design
    def wrench_system(self, theta=None) -> np.ndarray:
        """The matrix of ``τ = Jᵀ R F + (1, …, 1) M`` (N × 3; N × 2 for N = 2, whose point toe
        carries no moment): the toe wrench (Fx, Fy, M) to the joint torques."""
        system = self.toe_jacobian(theta).T @ self.foot_rotation(theta)
        return np.column_stack((system, np.ones(self.joints))) if self.joints >= 3 else system

    @_at_design
    def wrench_regularity(self, theta=None) -> float:
        """Smallest over largest singular value of :meth:`wrench_system` (0: singular)."""
        return _singular_ratio(self.wrench_system(theta))

    @_at_design
    def link_ends(self, theta=None) -> np.ndarray:
        """Both ends of every link's axis (N+2 × 2): the Σ0 origin, J1…J_N and the last tip;
        link i runs from row i to row i + 1."""
        return np.vstack((np.zeros(2), self.tips(theta)))

    def k_to_sigma0(self, points_k, theta=None) -> np.ndarray:
        """Map points (…, 2) from Σk at ``theta`` to Σ0."""
        points = as_array(points_k, None, "points_k", MAX_COORDINATE, " m")
        if points.ndim == 0 or points.shape[-1] != 2:
            raise InvalidInputError(f"points_k must be [x, y] pairs (shape (…, 2)), got shape {points.shape}")
        return self.toe_position(theta) + points @ self.foot_rotation(theta).T

    def _link(self, link) -> int:
        return as_count(link, "link", 0, self.joints)

    def carry(self, point_k, link: int, theta=None) -> np.ndarray:
        """Σ0 position at ``theta`` of the point on ``link`` stated in Σk at the reference posture."""
        point_k, link = as_point(point_k, "point_k"), self._link(link)
        ref_origins, ref_phi = self.frames(self.reference)
        local = _rot(-ref_phi[link]) @ (self.k_to_sigma0(point_k, self.reference) - ref_origins[link])
        origins, phi = self.frames(theta)
        return origins[link] + _rot(phi[link]) @ local

    def to_k_reference(self, point_0, link: int, theta=None) -> np.ndarray:
        """Inverse of :meth:`carry`: Σk coordinates at the reference posture of a point on
        ``link`` given in Σ0 at ``theta``."""
        point_0, link = as_point(point_0, "point_0"), self._link(link)
        origins, phi = self.frames(theta)
        local = _rot(-phi[link]) @ (point_0 - origins[link])
        ref_origins, ref_phi = self.frames(self.reference)
        return (ref_origins[link] + _rot(ref_phi[link]) @ local - self.toe_position(self.reference)) @ self.foot_rotation(
            self.reference
        )

    @_at_design
    def wire_ends(self, theta=None) -> tuple[np.ndarray, np.ndarray]:
        """P0 (base) and P_N (last link) in Σ0 at ``theta``."""
        return self.carry(self.p0_k, 0, theta), self.carry(self.pn_k, self.joints, theta)

    def points_from_k(self, pulleys_k, theta=None) -> np.ndarray:
        """P0…P_N in Σ0 at ``theta`` for pulleys P1…P_{N−1} stated in Σk at the reference posture."""
        n = self.joints
        pulleys = as_array(pulleys_k, (n - 1, 2), f"pulleys ({n - 1} [x, y] pairs)", MAX_LENGTH, " m")
        p0, pn = self.wire_ends(theta)
        return np.vstack((p0, [self.carry(p, i + 1, theta) for i, p in enumerate(pulleys)], pn))

    def points_to_k(self, points_0, theta=None) -> np.ndarray:
        """P1…P_{N−1} (given in Σ0 at ``theta`` among P0…P_N) in Σk at the reference posture."""
        points = as_array(points_0, (self.joints + 1, 2), "points_0 (P0…P_N)", MAX_COORDINATE, " m")
        return np.array([self.to_k_reference(points[i], i, theta) for i in range(1, self.joints)])


# ---------------------------------------------------------------- statics


def force_from_polar(magnitude, xi) -> np.ndarray:
    """The toe force (Fx, Fy) in Σk of Takuma Eq. (4)'s magnitude F and direction ξ:
    ``−F (cos ξ, sin ξ)`` (K = −F/T: ξ = π/2 with F > 0 pushes straight down)."""
    magnitude = as_bounded(magnitude, "F", -MAX_TOE_FORCE, MAX_TOE_FORCE, " N")
    xi = as_bounded(xi, "xi", -MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, " rad")
    return -magnitude * np.array([math.cos(xi), math.sin(xi)])


def required_arms(chain: Chain, force_k, statics: str, tension: float | None = None, theta=None) -> np.ndarray:
    """Signed moment arms ρ1…ρ_N that make the toe push with ``force_k`` (Takuma Eq. (4) inverted).

    With ``g = Jᵀ R F / T`` (R the rotation of Takuma Eq. (1)): ``wire`` needs ρ = g; ``paper``
    needs ``ρ_k − ρ_{k+1} = g_k``, ``ρ_N = g_N``, i.e. ρ_k = g_k + … + g_N.
    """
    force = as_array(force_k, (2,), "force (Fx, Fy)", MAX_TOE_FORCE, " N")
    tension = _check_chain(chain).tension if tension is None else check_tension(tension)
    g = chain.toe_jacobian(theta).T @ chain.foot_rotation(theta) @ force / tension
    arms = g if check_statics(statics) == "wire" else np.cumsum(g[::-1])[::-1]
    if np.abs(arms).max() > MAX_LENGTH:
        raise NoRoutingError(
            f"force {np.round(force, 6).tolist()} N at tension {tension:g} N needs moment arms up to "
            f"{np.abs(arms).max():.3g} m, beyond {MAX_LENGTH:g} m: the force is too large for the tension"
        )
    return arms


def moment_arms(points, joints) -> np.ndarray:
    """``ρ_i = (p_i − j_i) ⊗ e_i`` (Takuma Eq. (3), the paper's R_i) for i = 1…N, ``e_i`` the unit vector from P_i to P_{i−1}."""
    points = as_array(points, (None, 2), "wire points", MAX_COORDINATE, " m")
    as_count(len(points) - 1, "number of joints (wire points − 1)", 2, MAX_CHAIN_JOINTS)
    joints = as_array(joints, (len(points) - 1, 2), "joints", MAX_COORDINATE, " m")
    back = points[:-1] - points[1:]
    norms = np.hypot(back[:, 0], back[:, 1])
    if np.any(norms < 1e-15):
        raise InvalidInputError(f"two consecutive wire points coincide (segment {int(np.argmin(norms)) + 1})")
    e = back / norms[:, None]
    arm = points[1:] - joints
    return arm[:, 0] * e[:, 1] - arm[:, 1] * e[:, 0]


def torques(statics: str, points, joints, tension: float) -> np.ndarray:
    """Joint torques of ``statics``: ``wire`` T ρ, ``paper`` T D ρ (Takuma Eq. (2) generalised, sign of ``paper``)."""
    statics, tension = check_statics(statics), check_tension(tension)
    arms = moment_arms(points, joints)
    if statics == "wire":
        return tension * arms
    return tension * (arms - np.append(arms[1:], 0.0))


@dataclass(frozen=True)
class ChainWrench:
    """The toe wrench a routing produces: ``fx``, ``fy`` (N, Σk), ``moment`` (N·m, the
    contact moment, zero for N = 2 where a point toe carries none) and ``unbalanced``
    (N·m, the norm of the joint torques no toe wrench explains, non-zero only for
    N ≥ 4, whose leg would move in its null space)."""

    fx: float
    fy: float
    moment: float
    unbalanced: float


def toe_wrench(chain: Chain, tau, theta=None) -> ChainWrench:
    """Solve ``τ = Jᵀ R F + (1, …, 1) M`` for the toe force F (Σk) and contact moment M
    (least squares for N ≥ 4; M = 0 for N = 2), as :func:`repro.takuma.leg.statics.toe_wrench` for N = 3."""
    tau = as_array(tau, (_check_chain(chain).joints,), "torques", MAX_SCALAR, " N·m")
    system = chain.wrench_system(theta)
    _check_regular(chain.wrench_regularity(theta))
    solution, *_ = np.linalg.lstsq(system, tau, rcond=None)
    moment = float(solution[2]) if chain.joints >= 3 else 0.0
    unbalanced = float(np.linalg.norm(system @ solution - tau))
    return ChainWrench(float(solution[0]), float(solution[1]), moment, unbalanced)


def _check_chain(chain) -> Chain:
    if not isinstance(chain, Chain):
        raise InvalidInputError(f"chain must be a Chain, got {describe(chain)}")
    return chain


def _singular_ratio(system) -> float:
    values = np.linalg.svd(system, compute_uv=False)
    return float(values[-1] / values[0]) if values[0] > 0 else 0.0


#: Smallest ratio of the smallest to the largest singular value of the toe-wrench system
#: accepted: below it the toe force of a routing is not determined to 1e-9 N.
SINGULAR_RATIO = 1e-6


def _check_regular(ratio: float) -> None:
    if ratio < SINGULAR_RATIO:
        raise SingularConfigurationError(
            "the posture is singular for the toe wrench (the toe Jacobian, with the contact moment, loses rank): "
            "no routing's toe force is determined there"
        )


def forward_force(chain: Chain, points, statics: str, tension: float | None = None, theta=None) -> ChainWrench:
    """The toe wrench of the wire through ``points`` (P0…P_N in Σ0 at ``theta``) under ``statics``."""
    tension = _check_chain(chain).tension if tension is None else check_tension(tension)
    points = as_array(points, (chain.joints + 1, 2), "wire points", MAX_COORDINATE, " m")
    return toe_wrench(chain, torques(statics, points, chain.joint_positions(theta), tension), theta)


# ---------------------------------------------------------------- construction


@dataclass(frozen=True, eq=False)
class ChainDesign:
    """A constructed routing at the design posture, points in Σ0 (m).

    ``points`` P0…P_N; ``joints`` J1…J_N; ``arms`` the signed moment arms required;
    ``free`` the free distances s_1…s_{N−2} used (m); ``directions`` the unit
    direction of each segment from P_{i−1} to P_i (the oriented tangent lines t_i).
    """

    chain: Chain
    statics: str
    force: np.ndarray
    tension: float
    arms: np.ndarray
    points: np.ndarray
    joints: np.ndarray
    free: np.ndarray
    directions: np.ndarray

    @property
    def radii(self) -> np.ndarray:
        return np.abs(self.arms)

    @property
    def pulleys_k(self) -> np.ndarray:
        """P1…P_{N−1} in Σk at the chain's reference posture (the file's convention)."""
        return self.chain.points_to_k(self.points)

    def gaps(self) -> np.ndarray:
        """Distance (m) of each pulley P1…P_{N−1} from the axis of its link."""
        tips = self.chain.link_ends()
        return np.array([_segment_distance(self.points[i], tips[i], tips[i + 1]) for i in range(1, self.chain.joints)])


def _segment_distance(p, a, b) -> float:
    ab = b - a
    t = min(max(float(np.dot(p - a, ab) / np.dot(ab, ab)), 0.0), 1.0)
    d = p - (a + t * ab)
    return math.hypot(d[0], d[1])


def _tangents(point, centre, radius: float, name: str) -> tuple[np.ndarray, np.ndarray]:
    """Directions from ``point`` towards the tangent points of the circle: the first with
    moment arm +radius about ``centre``, the second −radius (:func:`repro.common.geometry.tangent_directions`)."""
    offset = centre - point
    distance = math.hypot(offset[0], offset[1])
    if distance < radius * (1 - 1e-12) or distance == 0.0:
        raise NoRoutingError(
            f"{name}: the point lies inside the circle of radius {radius * 1e3:.3f} mm about "
            f"{np.round(centre, 6).tolist()} (distance {distance * 1e3:.3f} mm): no tangent exists"
        )
    towards = offset / distance
    half = math.asin(min(radius / distance, 1.0))
    return _rot(-half) @ towards, _rot(half) @ towards


def _oriented(point, centre, arm: float, what: str) -> np.ndarray:
    plus, minus = _tangents(point, centre, abs(arm), what)
    return plus if arm >= 0 else minus


@dataclass(frozen=True, eq=False)
class _Setup:
    """Steps 1–2 of a design: what does not depend on the free distances (the arms, the
    joints, the links' ends ``tips``, the wire ends and the directions of t_1 and t_N)."""

    chain: Chain
    statics: str
    tension: float
    force: np.ndarray
    arms: np.ndarray
    joints: np.ndarray
    tips: np.ndarray
    p0: np.ndarray
    pn: np.ndarray
    d1: np.ndarray
    dn: np.ndarray


def _setup(chain: Chain, force_k, statics: str, tension) -> _Setup:
    tension = _check_chain(chain).tension if tension is None else check_tension(tension)
    force = as_array(force_k, (2,), "force (Fx, Fy)", MAX_TOE_FORCE, " N")
    arms = required_arms(chain, force, statics, tension)
    _check_regular(chain.wrench_regularity())
    joints = chain.joint_positions()
    tips = chain.link_ends()
    p0, pn = chain.wire_ends()
    n = chain.joints
    d1 = _oriented(p0, joints[0], -arms[0], "P0 (tangent t1 to circle C1)") if n > 2 else None
    dn = _oriented(pn, joints[-1], arms[-1], f"P{n} (tangent t{n} to circle C{n})")
    return _Setup(chain, statics, tension, force, arms, joints, tips, p0, pn, d1, dn)


def _close(setup: _Setup, start: np.ndarray, direction: np.ndarray, s: np.ndarray, earlier=0.0, invalid=None):
    """Vectorised closing step for pulleys P_{N−2} at ``start + s d`` (``s`` an array,
    ``start`` and ``d`` one point and direction or one per s; for N = 2 the pivot is
    P0 and ``s`` only sets the count): both tangents to C_{N−1}, their meeting with
    t_N, the sign rule and the largest of the pulley gaps (with ``earlier``, the
    gaps of pulleys placed before).  Returns (P_{N−1}, gap) per s, the gap
    :data:`INFEASIBLE_GAP` where no tangent is admissible (or ``invalid`` is set)."""
    n = setup.chain.joints
    joints, arms, tips = setup.joints, setup.arms, setup.tips
    px = np.full(s.shape, setup.p0[0]) if n == 2 else start[..., 0] + s * direction[..., 0]
    py = np.full(s.shape, setup.p0[1]) if n == 2 else start[..., 1] + s * direction[..., 1]
    (cx, cy), radius, arm_prev = joints[n - 2], abs(arms[n - 2]), arms[n - 2]
    ox, oy = cx - px, cy - py
    distance = np.hypot(ox, oy)
    inside = (distance < radius * (1 - 1e-12)) | (distance == 0.0)
    safe = np.where(inside, 1.0, distance)
    tx, ty = ox / safe, oy / safe
    sin_half = np.minimum(radius / safe, 1.0)
    cos_half = np.sqrt(1.0 - sin_half * sin_half)
    (dnx, dny), (qx, qy) = setup.dn, setup.pn
    gx, gy = qx - px, qy - py
    own = np.maximum(_gaps_xy(px, py, tips[n - 2], tips[n - 1]), earlier) if n > 2 else 0.0
    # Both tangents at once: row 0 turns the direction to the centre clockwise, row 1 anticlockwise.
    sign = np.array([[-1.0], [1.0]])
    ux = cos_half * tx - sign * sin_half * ty
    uy = sign * sin_half * tx + cos_half * ty
    denominator = ux * dny - uy * dnx
    ok = ~inside & (np.abs(denominator) >= 1e-9)
    if invalid is not None:
        ok &= ~invalid
    denominator = np.where(ok, denominator, 1.0)
    u = (gx * dny - gy * dnx) / denominator
    v = (gx * uy - gy * ux) / denominator
    ok &= (v > MIN_SEGMENT) & (np.abs(u) > MIN_SEGMENT) & (np.abs(u) < MAX_COORDINATE / 2)
    # The wire runs along sign(u) (ux, uy): the sign rule asks its arm about J_{N−1} to be
    # −ρ_{N−1}; v > 0 puts P_{N−1} ahead of P_N on t_N, whose arm is +ρ_N by construction.
    x, y = px + u * ux, py + u * uy
    r_prev = -np.sign(u) * ((px - cx) * uy - (py - cy) * ux)
    ok &= np.abs(r_prev - arm_prev) <= ARM_TOLERANCE
    gaps = np.where(ok, np.maximum(_gaps_xy(x, y, tips[n - 1], tips[n]), own), INFEASIBLE_GAP)
    # The nearer of the two where both are admissible; the first on a tie, as the loop of design.py.
    pick = (gaps[1] < gaps[0]).astype(int)
    columns = np.arange(gaps.shape[1])
    best_gap = gaps[pick, columns]
    points = np.column_stack((x[pick, columns], y[pick, columns]))
    return points, best_gap


def _gaps_xy(x, y, a, b) -> np.ndarray:
    """Distances of the points (x, y) from the segment a–b."""
    abx, aby = b[0] - a[0], b[1] - a[1]
    dx, dy = x - a[0], y - a[1]
    # np.minimum/np.maximum rather than np.clip: the same values, a third of the overhead.
    t = np.minimum(np.maximum((dx * abx + dy * aby) * (1.0 / (abx * abx + aby * aby)), 0.0), 1.0)
    return np.hypot(dx - t * abx, dy - t * aby)


def _nearest_on_line(start, direction, a, b) -> float:
    """The distance s > 0 along the line from ``start`` at which it comes nearest the
    segment a–b (where it crosses it, or opposite the nearer end)."""
    denominator = _cross(direction, b - a)
    if abs(denominator) > 1e-12:
        s = _cross(a - start, b - a) / denominator
        t = _cross(a - start, direction) / denominator
        if 0.0 <= t <= 1.0 and s > 0:
            return s
    ends = [(abs(_cross(end - start, direction)), float((end - start) @ direction)) for end in (a, b)]
    s = min(ends)[1]
    return max(s, FREE_SEARCH[0])


def _leading(setup: _Setup, given, count: int) -> tuple[list, np.ndarray, np.ndarray]:
    """P1…P_count from the given distances or, beyond them, each where its tangent line
    comes nearest its link; returns the distances, P_count (P0 for none) and the
    direction of t_{count+1}."""
    free, start, direction = [], setup.p0, setup.d1
    for i in range(1, count + 1):
        if i - 1 < len(given):
            s = float(given[i - 1])
        else:
            s = _nearest_on_line(start, direction, setup.tips[i], setup.tips[i + 1])
        free.append(s)
        start = start + s * direction
        direction = _oriented(start, setup.joints[i], -setup.arms[i], f"P{i} (tangent t{i + 1} to circle C{i + 1})")
    return free, start, direction


def _no_closing(n: int):
    return NoRoutingError(
        f"no position of P{n - 2} within {FREE_SEARCH[1] * 1e3:.0f} mm along t{n - 2} gives a closing tangent "
        f"t{n - 1} to circle C{n - 1} that meets t{n} where the wire passes each joint on the side its moment arm requires"
    )


def default_free(setup: _Setup, leading=()) -> tuple[np.ndarray, np.ndarray, float]:
    """The default free distances s_1…s_{N−2} (m), with the P_{N−1} and the gap they give.

    Criterion: the largest distance of a pulley from the axis of its link, made as
    small as possible over the last free distances — s_{N−2} alone for N = 3 (the
    criterion of :func:`repro.takuma.leg.design.default_p1_distance`), s_{N−3} and
    s_{N−2} together for N ≥ 4 (:data:`PAIR_STEP` by the grid step of
    :data:`FREE_SEARCH`, refined :data:`PAIR_ROUNDS` times on 41 × 41 grids) — each
    grid evaluated at once.  The pulleys before them (N ≥ 5) sit where their tangent
    lines come nearest their links (greedy, one closed form each).  ``leading`` fixes
    the first distances instead (the caller's choice); the search is then over
    what it leaves.
    """
    n = setup.chain.joints
    if n >= 4 and len(leading) <= n - 4:
        return _pair_search(setup, leading)
    free, start, direction = _leading(setup, leading, n - 3)
    grid = np.arange(*FREE_SEARCH)
    partners, gaps = _close(setup, start, direction, grid)
    if not np.any(gaps < INFEASIBLE_GAP):
        raise _no_closing(n)
    best = int(np.argmin(gaps))
    value, chosen, partner = float(gaps[best]), float(grid[best]), partners[best]
    step = FREE_SEARCH[2]
    for _ in range(REFINE_ROUNDS):
        fine = np.linspace(max(chosen - step, FREE_SEARCH[0]), chosen + step, REFINE_POINTS)
        fine_partners, fine_gaps = _close(setup, start, direction, fine)
        index = int(np.argmin(fine_gaps))
        if fine_gaps[index] <= value:
            value, chosen, partner = float(fine_gaps[index]), float(fine[index]), fine_partners[index]
        step = fine[1] - fine[0]
    return np.array([*free, chosen]), partner, value


#: Step (m) of the outer free distance s_{N−3} in the joint search of N ≥ 4.
PAIR_STEP = 0.005
#: Refinements of the joint search.
PAIR_ROUNDS = 3


def _pair_search(setup: _Setup, leading) -> tuple[np.ndarray, np.ndarray, float]:
    n = setup.chain.joints
    free, a, d = _leading(setup, leading, n - 4)
    (cx, cy), arm = setup.joints[n - 3], setup.arms[n - 3]
    tips = setup.tips

    def evaluate(outer, inner):
        qx, qy = a[0] + outer * d[0], a[1] + outer * d[1]  # P_{N−3} on t_{N−3}
        ox, oy = cx - qx, cy - qy
        distance = np.hypot(ox, oy)
        inside = (distance < abs(arm) * (1 - 1e-12)) | (distance == 0.0)
        safe = np.where(inside, 1.0, distance)
        tx, ty = ox / safe, oy / safe
        sin_half = np.minimum(abs(arm) / safe, 1.0)
        cos_half = np.sqrt(1.0 - sin_half * sin_half)
        sign = 1.0 if arm > 0 else -1.0  # t_{N−2} needs the arm −ρ_{N−2}: the tangent turned towards it
        direction = np.column_stack((cos_half * tx - sign * sin_half * ty, sign * sin_half * tx + cos_half * ty))
        earlier = _gaps_xy(qx, qy, tips[n - 3], tips[n - 2])
        return _close(setup, np.column_stack((qx, qy)), direction, inner, earlier, inside)

    outer, inner = np.meshgrid(np.arange(FREE_SEARCH[0], FREE_SEARCH[1], PAIR_STEP), np.arange(*FREE_SEARCH))
    outer, inner = outer.ravel(), inner.ravel()
    partners, gaps = evaluate(outer, inner)
    if not np.any(gaps < INFEASIBLE_GAP):
        raise _no_closing(n)
    best = int(np.argmin(gaps))
    value, chosen, partner = float(gaps[best]), (float(outer[best]), float(inner[best])), partners[best]
    steps = (PAIR_STEP, FREE_SEARCH[2])
    for _ in range(PAIR_ROUNDS):
        axes = [np.linspace(max(c - h, FREE_SEARCH[0]), c + h, 41) for c, h in zip(chosen, steps)]
        fine_outer, fine_inner = (grid.ravel() for grid in np.meshgrid(*axes))
        fine_partners, fine_gaps = evaluate(fine_outer, fine_inner)
        index = int(np.argmin(fine_gaps))
        if fine_gaps[index] <= value:
            value, partner = float(fine_gaps[index]), fine_partners[index]
            chosen = (float(fine_outer[index]), float(fine_inner[index]))
        steps = tuple(axis[1] - axis[0] for axis in axes)
    return np.array([*free, *chosen]), partner, value


def design(
    chain: Chain,
    force_k=None,
    *,
    polar=None,
    statics: str = "paper",
    tension: float | None = None,
    free=None,
    check: bool = True,
) -> ChainDesign:
    """The routing of ``chain`` whose toe pushes with ``force_k`` (Fx, Fy in Σk, N) —
    or with ``polar`` = (F, ξ) of Takuma Eq. (4) — under ``statics`` (Takuma §2.3, steps 1–6,
    generalised: see the module's docstring).

    ``free``: the N − 2 free distances (m, each > 0) or None for :func:`default_free`
    (a shorter list fixes the first ones).  With ``check`` the result passes
    :func:`check_feasible` or its error is raised.
    """
    if (force_k is None) == (polar is None):
        raise InvalidInputError("give the toe force either as force_k = (Fx, Fy) or as polar = (F, xi), not both")
    if polar is not None:
        polar = as_array(polar, (2,), "polar (F, xi)", MAX_COORDINATE)
        force_k = force_from_polar(*polar)
    setup = _setup(chain, force_k, check_statics(statics), tension)
    n = chain.joints
    given = [] if free is None else list(as_array(free, (None,), "free distances", MAX_LENGTH, " m", low=0.0, low_open=True))
    if len(given) > max(n - 2, 0):
        raise InvalidInputError(f"a chain of {n} joints has {n - 2} free distance(s), got {len(given)}")
    if n == 2:
        chosen = np.zeros(0)
        partner, gap = (x[0] for x in _close(setup, setup.p0, setup.p0, np.zeros(1)))
        where = ""
    elif len(given) < n - 2:
        chosen, partner, gap = default_free(setup, given)
        where = ""
    else:
        chosen = np.array(given)
        leading, start, direction = _leading(setup, given, n - 3)
        partner, gap = (x[0] for x in _close(setup, start, direction, chosen[-1:]))
        where = f" ({chosen[-1] * 1e3:.1f} mm along t{n - 2})"
    if gap >= INFEASIBLE_GAP:
        raise NoRoutingError(
            f"neither tangent t{n - 1} to circle C{n - 1} through P{n - 2}{where} meets t{n} where the wire passes "
            "each joint on the side its moment arm requires"
        )
    points = [setup.p0]
    direction = setup.d1
    for i in range(1, n - 1):
        points.append(points[-1] + chosen[i - 1] * direction)
        if i < n - 2:
            direction = _oriented(points[-1], setup.joints[i], -setup.arms[i], f"P{i} (tangent t{i + 1} to circle C{i + 1})")
    points = np.array([*points, partner, setup.pn])
    back = np.diff(points, axis=0)
    directions = back / np.hypot(back[:, 0], back[:, 1])[:, None]
    result = ChainDesign(chain, setup.statics, setup.force, setup.tension, setup.arms, points, setup.joints, chosen, directions)
    if check:
        check_feasible(result)
    return result


# ---------------------------------------------------------------- feasibility


def _segments_cross(p, q, a, b, end_tolerance: float = 1e-9) -> bool:
    """Whether segment p–q crosses segment a–b away from p and q."""
    d, e = q - p, b - a
    denominator = _cross(d, e)
    if abs(denominator) < 1e-15:
        return False
    t = _cross(a - p, e) / denominator
    u = _cross(a - p, d) / denominator
    length = math.hypot(d[0], d[1])
    margin = end_tolerance / length
    return margin < t < 1 - margin and 0.0 <= u <= 1.0


def wire_length_rate(chain: Chain, points, force_k) -> float:
    """dL/ds (m per m of toe travel, see :func:`check_feasible`) of the wire through
    ``points`` (Σ0, design posture) as the toe moves along the unit push ``force_k``."""
    _check_chain(chain)
    force = as_array(force_k, (2,), "force_k", MAX_TOE_FORCE, " N")
    norm = math.hypot(force[0], force[1])
    if norm == 0.0:
        return 0.0
    push = chain.foot_rotation() @ (force / norm)
    motion = np.linalg.pinv(chain.toe_jacobian()) @ push
    return float(-moment_arms(points, chain.joint_positions()) @ motion)


def check_feasible(result: ChainDesign) -> None:
    """Refuse a routing a builder cannot make, with an error that names the fault:

    * :class:`~repro.common.errors.PulleyOffLinkError`: a pulley farther from its
      link's axis than the reach of its bracket;
    * :class:`WireThroughLinkError`: a wire segment crossing the axis of a link
      other than the two whose brackets hold its ends (those hold it beside
      their own plane; checked when the chain's ``wire_in_link_plane``), or passing
      any joint closer than ``joint_radius``;
    * :class:`SlackWireError`: the wire lengthening as the leg extends — the toe
      moving, relative to the base, along its push, by the joint motion of least
      norm — so that the actuator could not pull (:func:`wire_length_rate`).
    """
    chain, points = result.chain, result.points
    names = chain.names
    for i, (gap, reach) in enumerate(zip(result.gaps(), chain.reaches), start=1):
        if gap > reach + 1e-12:
            raise PulleyOffLinkError(
                f"P{i} would sit {gap * 1e3:.1f} mm from the axis of the {names[i]}, more than its bracket's reach "
                f"of {reach * 1e3:.1f} mm"
            )
    tips = chain.link_ends()
    joints = chain.joint_positions()
    for i in range(1, chain.joints + 1):
        p, q = points[i - 1], points[i]
        for link in range(chain.joints + 1):
            if chain.wire_in_link_plane and link not in (i - 1, i) and _segments_cross(p, q, tips[link], tips[link + 1]):
                raise WireThroughLinkError(f"wire segment P{i - 1}P{i} passes through the {names[link]} (it crosses its axis)")
        for k, joint in enumerate(joints, start=1):
            distance = _segment_distance(joint, p, q)
            if distance <= max(chain.joint_radius, 1e-9):
                raise WireThroughLinkError(
                    f"wire segment P{i - 1}P{i} passes {distance * 1e3:.2f} mm from joint J{k}, inside its radius of "
                    f"{chain.joint_radius * 1e3:.2f} mm"
                )
    rate = wire_length_rate(chain, points, result.force)
    if rate >= 0:
        raise SlackWireError(
            f"the wire would lengthen by {rate * 1e3:.3g} mm per metre of toe travel as the leg extends along its push "
            "(first-principles statics): the actuator cannot pull it"
        )


# ---------------------------------------------------------------- drawings

#: Length (mm) per newton of the arrow of the ground's push in :func:`draw_design`.
FORCE_SCALE = 10.0

#: Colours of the circles C_i, in turn.
CIRCLE_COLOURS = ("#2980b9", "#27ae60", "#8e44ad", "#d35400", "#16a085")


def draw_design(ax, result: ChainDesign, *, labels: bool = True, title: str | None = None) -> None:
    """Draw a construction on ``ax`` in Σk at the design posture (mm): the links, the
    circles C_i, the tangent lines (dashed), the wire with its pulleys, and the ground's
    push on the toe (−F, :data:`FORCE_SCALE` mm per newton)."""
    chain = result.chain
    rotation = chain.foot_rotation()
    toe = chain.toe_position()

    def to_k(points):
        return (np.asarray(points) - toe) @ rotation * 1e3

    links = to_k(np.vstack((np.zeros(2), chain.tips())))
    ax.plot(links[:, 0], links[:, 1], "-", color=LINK_COLOUR, lw=4, solid_capstyle="round", zorder=2)
    joints = to_k(result.joints)
    ax.plot(joints[:, 0], joints[:, 1], "o", color="white", mec=LINK_COLOUR, mew=2, ms=6, zorder=3)
    angles = np.linspace(0, 2 * np.pi, 200)
    for i, (joint, radius) in enumerate(zip(joints, result.radii * 1e3)):
        colour = CIRCLE_COLOURS[i % len(CIRCLE_COLOURS)]
        ax.plot(joint[0] + radius * np.cos(angles), joint[1] + radius * np.sin(angles), color=colour, lw=1.1)
        if labels:
            ax.annotate(f"C{i + 1}", joint + radius * np.array([0.72, 0.72]), fontsize=9, color=colour)
    wire = to_k(result.points)
    for start, direction in zip(wire[:-1], result.directions @ rotation):
        ends = np.array([start - 400 * direction, start + 400 * direction])
        ax.plot(ends[:, 0], ends[:, 1], color="0.6", lw=0.7, ls="--", zorder=1)
    ax.plot(wire[:, 0], wire[:, 1], "-", color=WIRE_COLOUR, lw=1.6, zorder=4)
    ax.plot(wire[:, 0], wire[:, 1], "s", color=WIRE_COLOUR, ms=5, zorder=5)
    if labels:
        for i, point in enumerate(wire):
            ax.annotate(f"P{i}", point, xytext=(-17, 4), textcoords="offset points", fontsize=9, color=WIRE_COLOUR)
    # The ground's push on the toe, −F, at FORCE_SCALE.
    push = -result.force * FORCE_SCALE
    ax.annotate("", xy=push, xytext=(0.0, 0.0), arrowprops={"arrowstyle": "-|>", "color": FORCE_COLOUR, "lw": 1.6})
    ax.axhline(0.0, color="0.7", lw=1, zorder=0)
    span = np.vstack((links, wire, push))
    low, high = span.min(axis=0) - 25, span.max(axis=0) + 25
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(min(low[1], -15), high[1])
    ax.set_aspect("equal")
    ax.set_xlabel("$X_k$ [mm]")
    ax.set_ylabel("$Y_k$ [mm]")
    if title:
        ax.set_title(title, fontsize=9)


#: The most panels side by side that a figure of the text column can show.
MAX_FIGURE_COLUMNS = 8


def plot_designs(results: dict, columns: int = 2) -> Figure:
    """A figure with one :func:`draw_design` panel per entry of ``results`` (title → design)."""
    if not isinstance(results, dict) or not results or not all(isinstance(r, ChainDesign) for r in results.values()):
        raise InvalidInputError(f"results must be a non-empty dict of ChainDesign (title → design), got {describe(results)}")
    columns = as_count(columns, "columns", 1, MAX_FIGURE_COLUMNS)
    rows = -(-len(results) // columns)
    fig, axes = subplots(rows, columns, figsize=(7.3, 4.6 * rows), squeeze=False)
    for ax, (title, result) in zip(axes.ravel(), results.items()):
        draw_design(ax, result, title=title)
    for ax in axes.ravel()[len(results) :]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig
