"""A planar serial chain of N ≥ 2 revolute joints driven by one wire: its record, kinematics
and statics (the construction on it: :mod:`repro.takuma.leg.construction`; its drawings:
:mod:`repro.takuma.leg.drawing`).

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
  stated in Σk (the force the toe exerts on the ground; Fy < 0 pushes along −Yk,
  which is down only when the last link lies flat: a request may also be stated in
  Σ0, see :func:`request_in_link_frame`), and
  the anchors and pulleys are stated in Σk at a reference posture and carried
  with their links, as the paper states P0 and P3 (§2.4).

Statics (the two models of :mod:`repro.takuma.leg.statics`, with N joints):
``wire`` is ``Q = −T ∂L/∂θ = T ρ`` and ``paper`` is Takuma Eq. (2) generalised,
``τ_k = T (ρ_k − ρ_{k+1})``, ``τ_N = T ρ_N`` (the printed sign reversed, as
:data:`repro.takuma.leg.statics.PAPER_SIGN`), with the moment arms
``ρ_i = (p_i − j_i) ⊗ e_i`` of Takuma Eq. (3).  Takuma Eq. (1) with the toe Jacobian of the chain
gives the arms a requested force needs (:func:`required_arms`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from repro.common.errors import InfeasibleDesignError, InvalidInputError, SingularConfigurationError
from repro.common.validate import MAX_COORDINATE, MAX_JOINT_ANGLE, MAX_SCALAR, as_array, as_bounded, as_count, as_point, describe
from repro.takuma.leg.model import MAX_LENGTH, MAX_TOE_FORCE, check_tension
from repro.takuma.leg.statics import check_statics

#: Most joints a chain may have: a leg or a finger has a handful; the bound keeps a
#: typing error (a list of 10⁶ lengths) from building a huge system.
MAX_CHAIN_JOINTS = 12


class WireThroughLinkError(InfeasibleDesignError):
    """A wire segment crosses the axis of a link, or passes a joint closer than its radius."""


class SlackWireError(InfeasibleDesignError):
    """The wire would lengthen (go slack under a pulling actuator) as the leg extends."""


class NoRoutingError(InfeasibleDesignError):
    """No routing of the construction meets the request (:func:`repro.takuma.leg.construction.design`)."""


class ShortSegmentError(InfeasibleDesignError):
    """A wire segment of the routing is shorter than the buildable minimum."""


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
    tension = check_chain(chain).tension if tension is None else check_tension(tension)
    g = chain.toe_jacobian(theta).T @ chain.foot_rotation(theta) @ force / tension
    arms = g if check_statics(statics) == "wire" else np.cumsum(g[::-1])[::-1]
    if np.abs(arms).max() > MAX_LENGTH:
        raise NoRoutingError(
            f"force {np.round(force, 6).tolist()} N at tension {tension:g} N needs moment arms up to "
            f"{np.abs(arms).max() * 1e3:.4g} mm, beyond {MAX_LENGTH * 1e3:g} mm: the force is too large for the tension"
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
    tau = as_array(tau, (check_chain(chain).joints,), "torques", MAX_SCALAR, " N·m")
    system = chain.wrench_system(theta)
    check_regular(chain.wrench_regularity(theta))
    solution, *_ = np.linalg.lstsq(system, tau, rcond=None)
    moment = float(solution[2]) if chain.joints >= 3 else 0.0
    unbalanced = float(np.linalg.norm(system @ solution - tau))
    return ChainWrench(float(solution[0]), float(solution[1]), moment, unbalanced)


def check_chain(chain) -> Chain:
    if not isinstance(chain, Chain):
        raise InvalidInputError(f"chain must be a Chain, got {describe(chain)}")
    return chain


def _singular_ratio(system) -> float:
    values = np.linalg.svd(system, compute_uv=False)
    return float(values[-1] / values[0]) if values[0] > 0 else 0.0


#: Smallest ratio of the smallest to the largest singular value of the toe-wrench system
#: accepted: below it the toe force of a routing is not determined to 1e-9 N.
SINGULAR_RATIO = 1e-6


def check_regular(ratio: float) -> None:
    if ratio < SINGULAR_RATIO:
        raise SingularConfigurationError(
            "the posture is singular for the toe wrench (the toe Jacobian, with the contact moment, loses rank): "
            "no routing's toe force is determined there"
        )


def forward_force(chain: Chain, points, statics: str, tension: float | None = None, theta=None) -> ChainWrench:
    """The toe wrench of the wire through ``points`` (P0…P_N in Σ0 at ``theta``) under ``statics``."""
    tension = check_chain(chain).tension if tension is None else check_tension(tension)
    points = as_array(points, (chain.joints + 1, 2), "wire points", MAX_COORDINATE, " m")
    return toe_wrench(chain, torques(statics, points, chain.joint_positions(theta), tension), theta)


# ---------------------------------------------------------------- the routing record


@dataclass(frozen=True, eq=False)
class ChainDesign:
    """A constructed routing at the design posture, points in Σ0 (m).

    ``points`` P0…P_N; ``joints`` J1…J_N; ``arms`` the signed moment arms required;
    ``free`` the free distances s_1…s_{N−2} used (m); ``directions`` the unit
    direction of each segment from P_{i−1} to P_i (the oriented tangent lines t_i);
    ``orientations`` those of t_1…t_{N−2} and t_N (+1 towards their circle's tangent
    point, −1 away); ``objective`` the largest pulley-to-link distance (m).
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
    orientations: tuple = ()
    objective: float = math.nan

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
        return np.array([segment_distance(self.points[i], tips[i], tips[i + 1]) for i in range(1, self.chain.joints)])


def segment_distance(p, a, b) -> float:
    """Distance (m) of the point ``p`` from the segment a–b (unchecked: the construction's helper)."""
    ab = b - a
    t = min(max(float(np.dot(p - a, ab) / np.dot(ab, ab)), 0.0), 1.0)
    d = p - (a + t * ab)
    return math.hypot(d[0], d[1])


def wire_length_rate(chain: Chain, points, force_k) -> float:
    """dL/ds (m per m of toe travel) of the wire through ``points`` (Σ0, design posture) as
    the toe moves, relative to the base, along the unit push ``force_k`` by the joint motion
    of least norm; negative when the wire shortens, so that a pulling actuator drives it."""
    check_chain(chain)
    force = as_array(force_k, (2,), "force_k", MAX_TOE_FORCE, " N")
    norm = math.hypot(force[0], force[1])
    if norm == 0.0:
        return 0.0
    push = chain.foot_rotation() @ (force / norm)
    motion = np.linalg.pinv(chain.toe_jacobian()) @ push
    return float(-moment_arms(points, chain.joint_positions()) @ motion)


def request_in_link_frame(chain: Chain, force, frame: str) -> np.ndarray:
    """The toe force (Fx, Fy) in Σk of ``force`` given in ``frame``: ``link`` (Σk, the last
    link's frame) or ``world`` (Σ0, the base's: Y0 up, so Fy < 0 pushes down)."""
    force = as_array(force, (2,), "force (Fx, Fy)", MAX_TOE_FORCE, " N")
    if frame not in FRAMES:
        raise InvalidInputError(f"frame must be one of {FRAMES}, got {frame!r}")
    return force if frame == "link" else check_chain(chain).foot_rotation().T @ force


#: The frames a request may be stated in (:func:`request_in_link_frame`).
FRAMES = ("link", "world")


def segment_distances_xy(x, y, a, b) -> np.ndarray:
    """Distances of the points (x, y) (arrays) from the segment a–b (unchecked: the construction's vectorised helper)."""
    abx, aby = b[0] - a[0], b[1] - a[1]
    dx, dy = x - a[0], y - a[1]
    t = np.minimum(np.maximum((dx * abx + dy * aby) * (1.0 / (abx * abx + aby * aby)), 0.0), 1.0)
    return np.hypot(dx - t * abx, dy - t * aby)


def segments_cross(p, q, a, b, end_tolerance: float = 1e-9) -> np.ndarray:
    """Whether each segment p–q (rows) crosses the segment a–b away from p and q (unchecked: the
    construction's vectorised helper)."""
    d, e = q - p, b - a
    denominator = d[:, 0] * e[1] - d[:, 1] * e[0]
    safe = np.where(np.abs(denominator) < 1e-15, 1.0, denominator)
    w = a - p
    t = (w[:, 0] * e[1] - w[:, 1] * e[0]) / safe
    u = (w[:, 0] * d[:, 1] - w[:, 1] * d[:, 0]) / safe
    margin = end_tolerance / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-300)
    return (np.abs(denominator) >= 1e-15) & (margin < t) & (t < 1 - margin) & (u >= 0.0) & (u <= 1.0)
