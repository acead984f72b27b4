"""A designed tendon Jacobian as the routing a builder makes (Ozawa et al. 2014, §V-A).

Convention (Ozawa Eqs. (2)–(3)): ``l̇ = J q̇`` and ``τ = −Jᵀ f``, rows = tendons,
columns = joints 1…N from the base.  Entry ``J_ij`` is the signed radius of
tendon i's pulley on joint j:

* its **side**: ``J_ij < 0`` means pulling the tendon turns joint j in the
  positive direction (``τ_j = −J_ij f_i > 0``), so the tendon passes the joint on
  its positive side, ``+``; ``J_ij > 0`` the negative side, ``-``; zero: the
  tendon does not act on joint j;
* its **radius**: ``|J_ij|`` times the base radius ``R`` (the entries are read as
  ratios in units of R; give R = 1 for a Jacobian already in metres);
* a **sheath** wherever the tendon skips a joint: with the actuators (or passive
  elements) at the base, Ozawa's case (a)/(c), a tendon whose first nonzero entry
  is at joint k > 1 runs in a sheath from the base over joints 1…k−1; a zero
  between two nonzero entries (a row that is not an STM, Def. 5.1) needs a
  second sheath inside the chain, which §V-A advises against (sheaths bring
  friction, so "generally only one sheath starting from the basement");
* where it **ends**: anchored on the link after its last nonzero joint.

Validity as a series transmission (Def. 5.1 and the rule after Example 5.1): a
TSTM can be driven from the base with pulleys alone (an actuated SubTDM); a CSTM
needs sheaths from the base or its elements on intermediate links (passive or
sheathed SubTDMs); any other matrix is not a series transmission.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from repro.common.errors import InvalidInputError
from repro.common.plotting import WIRE_COLOUR, subplots
from repro.common.validate import as_bounded, as_jacobian
from repro.ozawa.design import is_stm, series_property
from repro.ozawa.mechanism import MAX_JOINTS, RANK_TOLERANCE

#: The base radius (m) used when none is given: 5 mm, the size of a finger's pulley
#: (the index finger of §VI is about 20 mm across its joints).
DEFAULT_BASE_RADIUS = 0.005

#: Largest base radius accepted (m): a pulley of a metre is no finger or leg.
MAX_BASE_RADIUS = 1.0


@dataclass(frozen=True)
class TendonRouting:
    """The routing of one tendon: per joint its ``sides`` ('+', '-' or None), ``radii``
    (m, 0 where it does not act), the joints a sheath carries it over (``sheath``, from
    the base; ``inner_sheaths``, inside the chain), whether its row is a series row
    (Def. 5.1, 1) and the link it is anchored on (``anchor_link``, 1…N)."""

    tendon: int
    sides: tuple
    radii: tuple
    sheath: tuple
    inner_sheaths: tuple
    series_row: bool
    anchor_link: int

    def as_dict(self) -> dict:
        return {
            "tendon": self.tendon,
            "sides": list(self.sides),
            "radii_m": list(self.radii),
            "sheath_from_base_over_joints": list(self.sheath),
            "inner_sheath_over_joints": list(self.inner_sheaths),
            "series_row": self.series_row,
            "anchor_link": self.anchor_link,
        }


@dataclass(frozen=True)
class Routing:
    """The routing of a whole Jacobian: its tendons, the base radius (m), its series
    property (Def. 5.1: 'TSTM', 'CSTM', 'STM' or 'none') and what that allows."""

    jacobian: np.ndarray
    base_radius: float
    tendons: tuple
    series: str

    @property
    def drivable_from_base(self) -> bool:
        """A TSTM: every tendon reaches joint 1, so pulleys alone route it from the base."""
        return self.series == "TSTM"

    @property
    def series_transmission(self) -> bool:
        """A CSTM (or TSTM): a valid series transmission, with sheaths from the base
        or elements on intermediate links where a tendon starts past joint 1."""
        return self.series in ("TSTM", "CSTM")

    def as_dict(self) -> dict:
        return {
            "jacobian": self.jacobian.tolist(),
            "base_radius_m": self.base_radius,
            "series_property": self.series,
            "drivable_from_base": self.drivable_from_base,
            "series_transmission": self.series_transmission,
            "tendons": [t.as_dict() for t in self.tendons],
        }


def route(jacobian, base_radius: float = DEFAULT_BASE_RADIUS) -> Routing:
    """The routing of ``jacobian`` (a row or a matrix; rows = tendons) with pulley radii
    ``base_radius`` × ``|J_ij|`` (see the module's docstring for every convention)."""
    matrix = as_jacobian([list(jacobian)] if _is_row(jacobian) else jacobian, "jacobian")
    if matrix.size == 0:
        raise InvalidInputError("jacobian must have at least one tendon (row) and one joint (column)")
    if matrix.shape[1] > MAX_JOINTS:
        raise InvalidInputError(f"jacobian has {matrix.shape[1]} joints, more than {MAX_JOINTS}")
    base_radius = as_bounded(base_radius, "base radius", 0.0, MAX_BASE_RADIUS, " m", low_open=True)
    scale = max(float(np.abs(matrix).max()), 1.0)
    tendons = []
    for index, row in enumerate(matrix, start=1):
        acts = np.abs(row) > RANK_TOLERANCE * scale
        if not acts.any():
            raise InvalidInputError(f"tendon {index} acts on no joint (its row is zero): it cannot be routed")
        used = np.flatnonzero(acts)
        first, last = int(used[0]), int(used[-1])
        sides = tuple(None if not a else ("+" if v < 0 else "-") for v, a in zip(row, acts))
        radii = tuple(float(base_radius * abs(v)) if a else 0.0 for v, a in zip(row, acts))
        inner = tuple(int(j) + 1 for j in range(first, last + 1) if not acts[j])
        tendons.append(
            TendonRouting(index, sides, radii, tuple(range(1, first + 1)), inner, bool(is_stm(row[None, :])), last + 1)
        )
    return Routing(matrix, base_radius, tuple(tendons), series_property(matrix))


def _is_row(value) -> bool:
    """A bare row of numbers (one tendon) rather than a list of rows."""
    if isinstance(value, np.ndarray):
        return value.ndim == 1
    return isinstance(value, (list, tuple)) and bool(value) and not isinstance(value[0], (list, tuple, np.ndarray))


def plot_routing(routing: Routing, title: str | None = None):
    """Schematic of ``routing``: joints as columns, tendons as rows; each pulley a circle
    of its radius (to scale within the figure) with the tendon passing above it (side
    '+') or below it ('-'); sheaths as thick grey bands; the anchor as a dot."""
    tendons = routing.tendons
    n = routing.jacobian.shape[1]
    fig, ax = subplots(figsize=(min(max(1.2 + 1.1 * n, 4.8), 7.3), 0.9 + 0.8 * len(tendons) + 1.2))
    largest = max(max(t.radii) for t in tendons)
    for row, tendon in enumerate(tendons):
        y = -row
        points = [(0.0, y)]
        for j, (side, radius) in enumerate(zip(tendon.sides, tendon.radii), start=1):
            if side is None:
                continue
            r = 0.3 * radius / largest
            ax.add_patch(_circle((j, y), r))
            points.append((j, y + (r if side == "+" else -r)))
        xs, ys = zip(*points)
        ax.plot([*xs], [*ys], color=WIRE_COLOUR, lw=1.5)
        for j in (*tendon.sheath, *tendon.inner_sheaths):
            ax.plot([j - 0.45, j + 0.45], [y, y], color="0.6", lw=7, alpha=0.6, solid_capstyle="butt")
        ax.plot([tendon.anchor_link + 0.5], [ys[-1]], "o", color=WIRE_COLOUR)
        ax.plot([xs[-1], tendon.anchor_link + 0.5], [ys[-1], ys[-1]], color=WIRE_COLOUR, lw=1.5)
    ax.set_xticks(range(0, n + 1), ["base", *(f"joint {j}" for j in range(1, n + 1))])
    ax.set_yticks([-row for row in range(len(tendons))], [f"tendon {t.tendon}" for t in tendons])
    ax.set_xlim(-0.4, n + 0.9)
    ax.set_ylim(-len(tendons) + 0.4, 0.6)
    ax.set_aspect("equal")
    ax.set_title(title or f"{routing.series}: pulleys to scale (largest {largest * 1e3:.1f} mm)", fontsize=9)
    legend = [
        Line2D([], [], color=WIRE_COLOUR, lw=1.5, label="tendon (above a pulley: side +, below: side −)"),
        Line2D([], [], ls="", marker="o", mfc="none", mec="0.3", ms=9, label="joint pulley, radius to scale"),
        Line2D([], [], color="0.6", lw=7, alpha=0.6, label="sheath over a joint the tendon skips"),
        Line2D([], [], ls="", marker="o", color=WIRE_COLOUR, label="anchor on the link"),
    ]
    fig.legend(handles=legend, loc="lower center", ncol=1, fontsize=9, frameon=False)
    fig.tight_layout(rect=(0, 0.9 / (0.9 + 0.8 * len(tendons) + 1.2), 1, 1))
    return fig


def _circle(centre, radius):
    return Circle(centre, radius, fill=False, color="0.3", lw=1.0)
