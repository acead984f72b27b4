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

:func:`draw_routing` draws a routing; it is the one drawer of every routing
schematic of the book (:func:`plot_routing` and the figures of
:mod:`repro.ozawa.report.figures`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from repro.common.errors import InvalidInputError
from repro.common.plotting import LINK_COLOUR, TEXT_WIDTH_IN, WIRE_COLOUR, subplots
from repro.common.validate import as_bounded, as_count, as_jacobian, as_stiffness, describe
from repro.ozawa.tdm.design import is_stm, series_property
from repro.ozawa.tdm.mechanism import MAX_JOINTS, RANK_TOLERANCE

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


#: Colour of an active tendon in the routing schematics.
ACTIVE_COLOUR = WIRE_COLOUR
#: Colour of a passive tendon in the routing schematics.
PASSIVE_COLOUR = "#2980b9"
#: Colour of a torsion spring in the routing schematics.
SPRING_COLOUR = "#8e44ad"
#: Colour of a sheath in the routing schematics.
SHEATH_COLOUR = "0.55"


def draw_routing(ax, routing: Routing, *, active: int | None = None, springs=None, labels: bool = True) -> None:
    """Draw ``routing`` on ``ax``: the one drawer of every routing schematic (:func:`plot_routing`,
    :func:`repro.ozawa.report.figures.figure_routing`, :func:`repro.ozawa.report.figures.figure_example_mechanisms`).

    Joints are pulleys on a line with the links pointing right, the base hatched on
    the left.  Each tendon is a track from the base to the dot where it is anchored,
    on the link after its last joint.  At a joint it acts on it passes above the
    pulley for side '+' (``J_ij < 0``: ``τ_j = −J_ij f > 0`` turns the joint
    counter-clockwise, Ozawa Eq. (3)) and below for '-', its distance from the axis
    growing with the radius (plus a small offset per tendon that keeps the tracks
    apart).  Over a joint it skips it runs in a sheath (grey band): over the joints
    before its first one, the actuator or element being at the base (Ozawa's case
    (c), §V-A), on the side of that first joint; on the joint's axis between two
    joints it acts on.  Where it changes side between two pulleys it crosses the link
    (×).  The first ``active`` tendons (all when None) are active, solid and named
    a1, a2, …; the others passive, dashed and named p…, numbered as the rows of the
    Jacobian.  ``springs`` (one stiffness per joint, N·m/rad) marks each joint with
    a positive one with a coil; ``labels`` names joints and tendons (off in small
    panels).  :func:`routing_legend_handles` explains every symbol.
    """
    tendons = routing.tendons
    joints = routing.jacobian.shape[1]
    active = len(tendons) if active is None else as_count(active, "active", 0, len(tendons))
    springs = np.zeros(joints) if springs is None else as_stiffness(springs, joints, "springs")
    largest = max(max(t.radii) for t in tendons)
    ax.plot([0.2, joints + 0.6], [0, 0], color="0.85", lw=6, zorder=0, solid_capstyle="butt")
    ax.add_patch(Rectangle((0.0, -0.3), 0.2, 0.6, fc="0.8", ec="0.5", hatch="///", zorder=0))
    # Markers, not patches: a pulley stays round in a cell of any aspect.
    ax.plot(np.arange(1, joints + 1), np.zeros(joints), "o", mfc="white", mec=LINK_COLOUR, mew=1.5, ms=18 if labels else 10,
            ls="none", zorder=3)  # fmt: skip
    for j in range(1, joints + 1):
        if labels:
            ax.annotate(f"q{j}", (j, 0), ha="center", va="center", fontsize=9, zorder=4)
        if springs[j - 1] > 0:
            turns = np.linspace(0, 6 * np.pi, 60)
            ax.plot(j + 0.05 * np.sin(turns), -0.14 - 0.08 * turns / turns[-1], color=SPRING_COLOUR, lw=1)
            ax.annotate("$k_s$", (j + 0.08, -0.2), fontsize=9, color=SPRING_COLOUR, va="center")
    band = 5 if labels else 3.5
    # Named tracks 0.07 apart keep their 9-pt labels apart in the figure of plot_routing.
    spacing = 0.07 if labels else 0.05
    for index, tendon in enumerate(tendons):
        is_active = index < active
        colour = ACTIVE_COLOUR if is_active else PASSIVE_COLOUR
        offset = 0.16 + spacing * index
        acting = [j for j, side in enumerate(tendon.sides, start=1) if side is not None]
        first = 1.0 if tendon.sides[acting[0] - 1] == "+" else -1.0
        xs, ys = [0.3], [first * offset]
        if tendon.sheath:  # one sheath, from the base over every joint before the first one
            xs += list(tendon.sheath)
            ys += [first * offset] * len(tendon.sheath)
            ax.plot([0.35, tendon.sheath[-1] + 0.4], [first * offset] * 2, color=SHEATH_COLOUR, lw=band, alpha=0.5,
                    solid_capstyle="butt", zorder=1)  # fmt: skip
        for j in range(acting[0], acting[-1] + 1):
            side, radius = tendon.sides[j - 1], tendon.radii[j - 1]
            xs.append(j)
            ys.append(0.0 if side is None else (1.0 if side == "+" else -1.0) * (offset + 0.15 * radius / largest))
        for j in tendon.inner_sheaths:
            ax.plot([j - 0.4, j + 0.4], [0.0, 0.0], color=SHEATH_COLOUR, lw=band, alpha=0.5, solid_capstyle="butt", zorder=1)
        xs.append(tendon.anchor_link + 0.45)
        ys.append(ys[-1])
        ax.plot(xs, ys, "-" if is_active else "--", color=colour, lw=1.4, zorder=2)
        ax.plot(xs[-1], ys[-1], "o", color=colour, ms=3.5, zorder=2)
        for (x0, y0), (x1, y1) in zip(zip(xs[1:-1], ys[1:-1]), zip(xs[2:-1], ys[2:-1])):
            if y0 * y1 < 0:  # the tendon changes side between two pulleys: it crosses the link
                ax.plot(x0 + (x1 - x0) * y0 / (y0 - y1), 0.0, "x", color=colour, ms=7, mew=1.6, zorder=5)
        if labels:
            name = f"{'a' if is_active else 'p'}{tendon.tendon}"
            ax.annotate(name, (-0.04, ys[0]), fontsize=9, va="center", ha="right", color=colour)
    reach = 0.16 + spacing * (len(tendons) - 1) + 0.15
    ax.set_xlim(-0.35 if labels else -0.05, joints + 0.8)
    ax.set_ylim(-max(0.62, reach + 0.06), max(0.62, reach + 0.06))
    ax.set_aspect("auto")
    ax.axis("off")


def routing_legend_handles(springs: bool = False) -> list:
    """Legend entries that explain every symbol of :func:`draw_routing` (the torsion
    spring's only with ``springs``)."""
    blank = {"ls": "none", "marker": "none"}
    handles = [
        Line2D([], [], color=ACTIVE_COLOUR, lw=1.4, label="active tendon (row of $J_a$)"),
        Line2D([], [], color=PASSIVE_COLOUR, lw=1.4, ls="--", label="passive tendon (row of $J_e$)"),
        Line2D([], [], ls="none", marker="o", mfc="white", mec=LINK_COLOUR, mew=1.5, ms=9, label="joint pulley"),
        Line2D([], [], ls="none", marker="o", color="0.3", ms=3.5, label="tendon end (anchored on the link)"),
        Line2D([], [], ls="none", marker="x", color="0.3", ms=7, mew=1.6, label="tendon crosses the link"),
        Line2D([], [], color=SHEATH_COLOUR, lw=5, alpha=0.5, label="sheath over a joint the tendon skips"),
    ]
    if springs:
        handles.append(Line2D([], [], ls="none", marker="$\\wr$", color=SPRING_COLOUR, ms=9, label="torsion spring ($k_s$)"))
    return handles + [
        Line2D([], [], **blank, label="above the pulley: entry < 0; below: entry > 0"),
        Line2D([], [], **blank, label="(τ = −Jᵀf: pulling turns the joint to its side)"),
        Line2D([], [], **blank, label="distance from the axis grows with |entry| (radius)"),
        Line2D([], [], **blank, label="entry 0: in a sheath (from the base, or on the axis)"),
    ]


#: The most columns a legend of the text column holds.
MAX_LEGEND_COLUMNS = 8


def legend_height(handles: list, columns: int = 2) -> float:
    """Height (in) of a legend of ``handles`` in ``columns`` columns at 9 pt."""
    if not isinstance(handles, list):
        raise InvalidInputError(f"handles must be a list of legend handles, got {describe(handles)}")
    columns = as_count(columns, "columns", 1, MAX_LEGEND_COLUMNS)
    return 0.2 * -(-len(handles) // columns)


def plot_routing(routing: Routing, title: str | None = None, *, active: int | None = None, springs=None) -> Figure:
    """Schematic of ``routing`` (:func:`draw_routing`, whose ``active`` and ``springs``
    it passes on) above a legend of every symbol; ``title`` defaults to the series
    property and the largest pulley radius."""
    tendons = routing.tendons
    joints = routing.jacobian.shape[1]
    springs = None if springs is None else as_stiffness(springs, joints, "springs")
    handles = routing_legend_handles(springs=springs is not None and bool(springs.any()))
    key = legend_height(handles)
    # 0.45 in per tendon keeps the tendons' labels (0.07 apart in y) about 10 pt apart.
    drawing = 0.9 + 0.45 * len(tendons)
    fig, axes = subplots(2, 1, figsize=(max(TEXT_WIDTH_IN, 1.6 + 1.3 * joints), drawing + key),
                         gridspec_kw={"height_ratios": (drawing, key)})  # fmt: skip
    draw_routing(axes[0], routing, active=active, springs=springs)
    if title is None:
        largest = max(max(t.radii) for t in tendons)
        title = f"{routing.series}; largest pulley radius {largest * 1e3:.1f} mm"
    axes[0].set_title(title, fontsize=10)
    axes[1].axis("off")
    axes[1].legend(handles=handles, loc="center", ncol=2, fontsize=9, frameon=False)
    fig.tight_layout()
    return fig


def routing_frame(routing: Routing, active: int) -> pd.DataFrame:
    """``routing`` (:func:`route`) as a table for the reader: per tendon (``a…`` the first
    ``active`` ones, ``p…`` the passive ones) the side and pulley radius (mm) at every
    joint it crosses, the joints its sheath covers from the base, and the link it is
    anchored on."""
    if not isinstance(routing, Routing):
        raise InvalidInputError(f"routing must be a Routing of route(), got {describe(routing)}")
    active = as_count(active, "active", 0, len(routing.tendons))
    rows = []
    for t in routing.tendons:
        row = {"tendon": f"{'a' if t.tendon <= active else 'p'}{t.tendon}"}
        for k, (side, radius) in enumerate(zip(t.sides, t.radii), start=1):
            row[f"joint {k}: side, radius [mm]"] = "–" if side is None else f"{side} {radius * 1e3:.1f}"
        row["sheath from the base over joints"] = ", ".join(map(str, t.sheath)) or "none"
        row["anchored on link"] = t.anchor_link
        rows.append(row)
    return pd.DataFrame(rows)
