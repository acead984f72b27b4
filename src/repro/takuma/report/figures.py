"""Figures of the book.  Each function returns a matplotlib ``Figure``; the CLI
(``python -m repro figures``) and the notebooks decide where it goes.

Drawings are in Σk (the toe at the origin, the foot along +Xk): with the foot
flat on the ground that is the world as the robot stands in it.
"""

from __future__ import annotations

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure

from repro.common.errors import InvalidInputError
from repro.common.plotting import FORCE_COLOUR, LINK_COLOUR, TEXT_WIDTH_IN, WIRE_COLOUR, subplots
from repro.common.validate import as_array, as_count, as_finite, describe
from repro.takuma.data import load, parameters_or_default
from repro.takuma.leg.body import heel_length
from repro.takuma.leg.design import Design, construct
from repro.takuma.leg.model import MAX_LENGTH, MonopodParameters, foot_rotation, joint_positions, sigma0_to_sigma_k
from repro.takuma.paper.tables import force_table, printed_routings, rounding_spread, table1

CIRCLE_COLOURS = ("#2980b9", "#27ae60", "#8e44ad")


def _draw_leg(ax, params: MonopodParameters, theta) -> None:
    top = sigma0_to_sigma_k(np.zeros(2), theta, params.lengths) * 1e3
    joints = sigma0_to_sigma_k(joint_positions(theta, params.lengths), theta, params.lengths) * 1e3
    chain = np.vstack((top, joints))
    ax.plot(chain[:, 0], chain[:, 1], "-", color=LINK_COLOUR, lw=4, solid_capstyle="round", zorder=2)
    ax.plot(joints[:3, 0], joints[:3, 1], "o", color="white", mec=LINK_COLOUR, mew=2, ms=7, zorder=3)
    ax.axhline(0.0, color="0.6", lw=1, zorder=0)
    return [(name, point, LINK_COLOUR) for name, point in zip(("J1", "J2", "J3"), joints[:3])]


def _line_through(ax, point, direction, span, **style) -> None:
    ends = np.array([point - span * direction, point + span * direction])
    ax.plot(ends[:, 0], ends[:, 1], **style)


#: Distances (points) from its anchor at which ``_place_labels`` tries a label, nearest first.
LABEL_DISTANCES_PT = (8.0, 12.0, 17.0, 23.0, 30.0)


def _obstacles(ax) -> np.ndarray:
    """Every line of ``ax`` as display points, its segments sampled every 2 px and each
    marker as the ring of its outline."""
    points = []
    ring = np.column_stack((np.cos(np.linspace(0, 2 * np.pi, 12)), np.sin(np.linspace(0, 2 * np.pi, 12))))
    for line in ax.lines:
        xy = line.get_transform().transform(np.asarray(line.get_xydata(), dtype=float))
        xy = xy[np.isfinite(xy).all(axis=1)]
        if line.get_linestyle() not in ("None", ""):
            for start, end in zip(xy[:-1], xy[1:]):
                count = int(min(np.hypot(*(end - start)) / 2.0, 2000)) + 2
                points.append(np.linspace(start, end, count))
        if line.get_marker() not in ("None", "", None):
            radius = (line.get_markersize() / 2.0 + line.get_markeredgewidth()) * ax.figure.dpi / 72.0
            points += [point + radius * ring for point in xy]
        points.append(xy)
    return np.vstack(points) if points else np.zeros((0, 2))


def _place_labels(ax, labels) -> None:
    """Annotate ``ax`` with each (text, anchor (x, y) in data, colour) of ``labels``, 9 pt,
    at the nearest offset (:data:`LABEL_DISTANCES_PT`, 16 directions) whose box touches no
    line of ``ax`` nor a label placed before it and stays inside the axes; failing that, where
    it covers the fewest points of lines.  Call it once the axes' limits and layout are final."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    ax.apply_aspect()
    obstacles, inside, placed = _obstacles(ax), ax.get_window_extent(renderer), []
    scale, pad = fig.dpi / 72.0, 2.0 * fig.dpi / 72.0
    angles = np.deg2rad(np.arange(16) * 22.5 + 45.0)
    for text, anchor, colour in labels:
        probe = ax.text(0.0, 0.0, text, fontsize=9)
        box = probe.get_window_extent(renderer)
        probe.remove()
        half = np.array([box.width, box.height]) / 2.0 + pad
        centre0 = ax.transData.transform(np.asarray(anchor, dtype=float))
        best = None
        for distance in LABEL_DISTANCES_PT:
            for angle in angles:
                offset = distance * np.array([np.cos(angle), np.sin(angle)])
                centre = centre0 + offset * scale
                low, high = centre - half, centre + half
                covered = int(np.sum(np.all((obstacles > low) & (obstacles < high), axis=1)))
                clash = any(np.all(low < b_high) and np.all(b_low < high) for b_low, b_high in placed)
                outside = bool(low[0] < inside.x0 or low[1] < inside.y0 or high[0] > inside.x1 or high[1] > inside.y1)
                cost = covered + 1000 * (clash or outside)
                if best is None or cost < best[0]:
                    best = (cost, offset, low, high)
            if best[0] == 0:
                break
        _, offset, low, high = best
        placed.append((low, high))
        ax.annotate(text, anchor, xytext=tuple(offset), textcoords="offset points", ha="center", va="center",
                    fontsize=9, color=colour, zorder=6)  # fmt: skip


def draw_design(ax, design: Design, params: MonopodParameters, *, labels: bool = True) -> list:
    """Draw a construction on ``ax`` in Σk (mm): leg, circles Ci, tangents t1–t3, wire and
    pulleys; returns the labels J1–J3, C1–C3 and P0–P3 as (text, anchor, colour), placed by
    ``_place_labels`` when ``labels`` (after the limits; a caller that changes the
    layout afterwards passes ``labels=False`` and places them itself)."""
    theta, lengths = design.theta, params.lengths
    names = _draw_leg(ax, params, theta)
    to_k = lambda p: sigma0_to_sigma_k(p, theta, lengths) * 1e3  # noqa: E731
    to_k_direction = foot_rotation(theta)  # a direction d in Σ0 is d @ R in Σk
    angles = np.linspace(0, 2 * np.pi, 200)
    for i, (joint, radius) in enumerate(zip(to_k(design.joints), design.radii * 1e3)):
        ax.plot(joint[0] + radius * np.cos(angles), joint[1] + radius * np.sin(angles), color=CIRCLE_COLOURS[i], lw=1.2)
        names.append((f"C{i + 1}", joint + radius * np.array([np.sqrt(0.5), np.sqrt(0.5)]), CIRCLE_COLOURS[i]))
    for name, line in (("t1", design.t1), ("t2", design.t2), ("t3", design.t3)):
        point, direction = to_k(line.point), line.direction @ to_k_direction
        _line_through(ax, point, direction, 250.0, color="0.45", lw=0.8, ls="--", zorder=1)
    wire = to_k(design.points)
    ax.plot(wire[:, 0], wire[:, 1], "-", color=WIRE_COLOUR, lw=1.6, zorder=4)
    ax.plot(wire[:, 0], wire[:, 1], "s", color=WIRE_COLOUR, ms=5, zorder=5)
    names += [(f"P{i}", point, WIRE_COLOUR) for i, point in enumerate(wire)]
    ax.set_aspect("equal")
    ax.set_xlim(-100.0, 75.0)
    ax.set_ylim(-15.0, 310.0)
    ax.set_xlabel("$X_k$ [mm]")
    ax.set_ylabel("$Y_k$ [mm]")
    if labels:
        _place_labels(ax, names)
    return names


def figure_construction(params: MonopodParameters | None = None, fy: float = -7.0, statics: str = "paper") -> Figure:
    """Fig. 3: the circles Ci and the tangent lines ti of one construction."""
    params = parameters_or_default(params)
    design = construct(params, (0.0, fy), statics=statics)
    fig, ax = subplots(figsize=(5.6, 7.4))
    names = draw_design(ax, design, params, labels=False)
    ax.set_title(f"Construction, $F_y$ = {fy:g} N, {statics} statics", fontsize=10)
    fig.tight_layout()
    _place_labels(ax, names)
    return fig


def figure_force_panels(params: MonopodParameters | None = None, statics: str = "paper") -> Figure:
    """Fig. 6 a–c: the construction for the vertical forces of the paper's Fig. 6."""
    params = parameters_or_default(params)
    panels = load("takuma2020_fig6.csv")
    fig, axes = subplots(1, len(panels), figsize=(TEXT_WIDTH_IN, 5.9), sharey=True, squeeze=False)
    names = []
    for ax, (_, panel) in zip(axes[0], panels.iterrows()):
        # Fig. 6 shows every force, so the link margin is lifted here; the chapter reports the gaps.
        names.append(draw_design(ax, construct(params, (0.0, panel["fy_n"]), statics=statics, margin=np.inf), params,
                                 labels=False))  # fmt: skip
        # The drawing needs no more width than the circles and the wire take.
        ax.set_xlim(-85.0, 50.0)
        ax.set_title(f"({panel['panel']}) $F_y$ = {panel['fy_n']:g} N", fontsize=10)
    for ax in axes[0][1:]:
        ax.set_ylabel("")
    fig.suptitle(f"Circles $C_i$ and tangents $t_i$ ({statics} statics, T = {params.tension:g} N)", fontsize=10)
    fig.tight_layout()
    for ax, labels in zip(axes[0], names):
        _place_labels(ax, labels)
    return fig


def figure_p1_family(params: MonopodParameters | None = None, fy: float = -6.8, statics: str = "paper", count: int = 7) -> Figure:
    """The family of designs for one force as P1 slides along t1 (step 6-1)."""
    params = parameters_or_default(params)
    reference = construct(params, (0.0, fy), statics=statics)
    s0 = float((reference.points[1] - reference.points[0]) @ reference.t1.direction)
    fig, ax = subplots(figsize=(5.6, 7.4))
    names = draw_design(ax, reference, params, labels=False)
    theta, lengths = reference.theta, params.lengths
    for s in np.linspace(0.5 * s0, 1.5 * s0, count):
        try:
            design = construct(params, (0.0, fy), statics=statics, p1_along_t1=s, margin=np.inf)
        except ValueError:
            continue  # a position with no admissible t2 leaves a gap in the family
        wire = sigma0_to_sigma_k(design.points, theta, lengths) * 1e3
        ax.plot(wire[:, 0], wire[:, 1], "-", color=WIRE_COLOUR, lw=0.7, alpha=0.5)
        ax.plot(wire[1:3, 0], wire[1:3, 1], "o", color=WIRE_COLOUR, ms=3, alpha=0.7)
    ax.set_title(f"P1 along $t_1$, $F_y$ = {fy:g} N ({statics})", fontsize=10)
    fig.tight_layout()
    _place_labels(ax, names)
    return fig


def figure_table1(params: MonopodParameters | None = None) -> Figure:
    """Table 1: radii recomputed from Takuma Eq. (5) with the stated parameters against the printed ones."""
    frame = table1(params)
    fig, ax = subplots(figsize=(6.4, 4.2))
    for i, colour in enumerate(CIRCLE_COLOURS, start=1):
        ax.plot(frame["fy_n"], frame[f"c{i}_mm"], "-", color=colour, label=f"$C_{i}$ recomputed")
        ax.plot(frame["fy_n"], frame[f"c{i}_paper_mm"], "o", color=colour, mfc="none", label=f"$C_{i}$ printed")
    ax.set_xlabel("$F_y$ [N]")
    ax.set_ylabel("radius [mm]")
    ax.legend(fontsize=9, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------- the robot drawn

#: Colour of the frames Σ0 and Σk in the drawings.
FRAME_COLOUR = "#7f8c8d"
#: Colour of the joint angles θ1–θ3 in the drawings.
ANGLE_COLOUR = "#d35400"


def _mm(points_0, theta, lengths) -> np.ndarray:
    """Points given in Σ0 as Σk coordinates in mm."""
    return sigma0_to_sigma_k(np.asarray(points_0, dtype=float), theta, lengths) * 1e3


def _arrow(ax, start, vector, colour, label: str = "", *, lw: float = 1.6, offset=(4, 4), fontsize: float = 10) -> None:
    start, vector = np.asarray(start, dtype=float), np.asarray(vector, dtype=float)
    ax.annotate("", start + vector, start, arrowprops={"arrowstyle": "-|>", "color": colour, "lw": lw, "mutation_scale": 12})
    if label:
        ax.annotate(label, start + vector, xytext=offset, textcoords="offset points", color=colour, fontsize=fontsize)


def _draw_frame(ax, origin, x_axis, name: str, length: float = 28.0, label_offset=(-22, -14)) -> None:
    """The axes of a frame Σ (unit vectors ``x_axis`` and its +90° turn) at ``origin`` (mm)."""
    x_axis = np.asarray(x_axis, dtype=float)
    y_axis = np.array([-x_axis[1], x_axis[0]])
    _arrow(ax, origin, length * x_axis, FRAME_COLOUR, f"$X_{name}$", lw=1.3, offset=(2, -12))
    _arrow(ax, origin, length * y_axis, FRAME_COLOUR, f"$Y_{name}$", lw=1.3, offset=(-16, 2))
    ax.annotate(f"$\\Sigma_{name}$", origin, xytext=label_offset, textcoords="offset points", color=FRAME_COLOUR, fontsize=11)


def _draw_links(ax, params: MonopodParameters, theta, colour: str = LINK_COLOUR) -> np.ndarray:
    """Trunk, thigh, shank and foot (the sole back to the heel anchor) at ``theta`` in Σk
    (mm), with the joints; returns the chain top, J1, J2, J3, toe."""
    lengths = params.lengths
    chain = np.vstack((_mm(np.zeros((1, 2)), theta, lengths), _mm(joint_positions(theta, lengths), theta, lengths)))
    ax.plot(chain[:4, 0], chain[:4, 1], "-", color=colour, lw=5, solid_capstyle="round", zorder=2)
    heel = np.array([-heel_length(params) * 1e3, 0.0])
    ax.plot([heel[0], 0.0], [0.0, 0.0], "-", color=colour, lw=5, solid_capstyle="round", zorder=2)
    ax.plot(chain[1:4, 0], chain[1:4, 1], "o", color="white", mec=colour, mew=2, ms=8, zorder=6)
    ax.axhline(0.0, color="0.55", lw=1, zorder=0)
    ax.axhspan(-40, 0, color="0.93", zorder=0)
    return chain


def figure_monopod(params: MonopodParameters | None = None, fy: float = -6.8, statics: str = "paper") -> Figure:
    """The monopod as the model describes it, the counterpart of Takuma Figs. 1–2.

    (a) Links l1–l4 (trunk, thigh, shank, foot; the sole drawn back to the wire's heel
    anchor P3), joints J1–J3, the frames Σ0 (top of the trunk, Y0 along it) and Σk
    (toe, Xk along the foot), the relative angles θ1–θ3 (counter-clockwise positive,
    each from the proximal link's extension to the distal link) at the jumping
    posture, and the toe force F the construction is asked for (``fy`` N, drawn at
    5 mm per N: the force the toe exerts on the ground).  (b) The wire P0–P3 of that
    construction (``statics``, §2.3) and the moment-arm circles Ci of radius
    ``|ρi|`` about Ji, each touching its wire segment where the arm ρi meets it
    (Takuma Eq. (3), whose Ri they are, Fig. 2b).  Everything is computed from
    :mod:`repro.takuma.leg.model` and :func:`repro.takuma.leg.design.construct`; axes in
    mm in Σk.
    """
    params = parameters_or_default(params)
    design = construct(params, (0.0, fy), statics=statics)
    theta, lengths = design.theta, params.lengths
    fig, axes = subplots(1, 2, figsize=(TEXT_WIDTH_IN, 7.4), sharey=True)
    ax = axes[0]
    chain = _draw_links(ax, params, theta)
    names = ("$l_1$ trunk", "$l_2$ thigh", "$l_3$ shank")
    for name, start, end in zip(names, chain[:3], chain[1:4]):
        middle, along = (start + end) / 2, (end - start) / np.linalg.norm(end - start)
        side = np.array([along[1], -along[0]])
        ax.annotate(name, middle + 7 * side, fontsize=10, color=LINK_COLOUR, ha="left" if side[0] > 0 else "right", va="center")
    ax.annotate("$l_4$ foot", (-0.5 * lengths[3] * 1e3, 0.0), xytext=(-12, -14), textcoords="offset points", fontsize=10,
                color=LINK_COLOUR)  # fmt: skip
    for index, (name, joint, offset) in enumerate(zip(("hip", "knee", "ankle"), chain[1:4], ((-58, -4), (8, -4), (-62, 8))), 1):
        ax.annotate(f"$J_{index}$ {name}", joint, xytext=offset, textcoords="offset points", fontsize=10, color=LINK_COLOUR)
    # θi turns the proximal link's extension beyond Ji into the distal link.
    for index in range(1, 4):
        proximal, joint = chain[index - 1], chain[index]
        start = np.arctan2(*(joint - proximal)[::-1])
        radius = 22.0
        extension = joint + 1.5 * radius * (joint - proximal) / np.linalg.norm(joint - proximal)
        ax.plot([joint[0], extension[0]], [joint[1], extension[1]], ":", color=ANGLE_COLOUR, lw=1.2)
        sweep = np.linspace(start, start + theta[index - 1], 40)
        arc = joint + radius * np.column_stack((np.cos(sweep), np.sin(sweep)))
        ax.plot(arc[:, 0], arc[:, 1], "-", color=ANGLE_COLOUR, lw=1.4)
        _arrow(ax, arc[-2], arc[-1] - arc[-2], ANGLE_COLOUR, lw=1.4)
        middle = joint + (radius + 9) * np.array([np.cos(sweep[20]), np.sin(sweep[20])])
        ax.annotate(f"$\\theta_{index}$", middle, ha="center", va="center", fontsize=11, color=ANGLE_COLOUR)
    trunk_up = (chain[0] - chain[1]) / np.linalg.norm(chain[0] - chain[1])
    _draw_frame(ax, chain[0], np.array([trunk_up[1], -trunk_up[0]]), "0")
    _draw_frame(ax, np.zeros(2), np.array([1.0, 0.0]), "k", label_offset=(8, 8))
    force = design.force * 5.0
    _arrow(ax, np.zeros(2), force, FORCE_COLOUR, f"F ({design.force[1]:g} N)", offset=(5, -4))
    ax.set_title("(a) links, joints, frames, angles", fontsize=10)
    ax = axes[1]
    chain = _draw_links(ax, params, theta, colour="0.7")
    wire = _mm(design.points, theta, lengths)
    ax.plot(wire[:, 0], wire[:, 1], "-", color=WIRE_COLOUR, lw=1.8, zorder=4, label="wire")
    ax.plot(wire[1:3, 0], wire[1:3, 1], "o", color=WIRE_COLOUR, mfc="white", mew=2, ms=7, zorder=7,
            label="pin pulleys $P_1$, $P_2$")  # fmt: skip
    ax.plot(wire[[0, 3], 0], wire[[0, 3], 1], "s", color=WIRE_COLOUR, ms=6, zorder=7, label="wire ends $P_0$, $P_3$")
    labels = ("$P_0$ actuator rod", "$P_1$ (thigh)", "$P_2$ (shank)", "$P_3$ heel anchor")
    offsets = ((-118, 0), (-62, 6), (8, 4), (-30, -16))
    for label, point, offset in zip(labels, wire, offsets):
        ax.annotate(label, point, xytext=offset, textcoords="offset points", fontsize=10, color=WIRE_COLOUR)
    _arrow(ax, wire[0], 14 * (wire[0] - wire[1]) / np.linalg.norm(wire[0] - wire[1]), WIRE_COLOUR, "T", offset=(3, -3))
    angles = np.linspace(0, 2 * np.pi, 200)
    for index, (joint, arm, colour) in enumerate(zip(chain[1:4], design.arms * 1e3, CIRCLE_COLOURS), start=1):
        radius = abs(arm)
        ax.plot(joint[0] + radius * np.cos(angles), joint[1] + radius * np.sin(angles), color=colour, lw=1.3,
                label=f"$C_{index}$: |$\\rho_{index}$| = {radius:.1f} mm")  # fmt: skip
        a, b = wire[index - 1], wire[index]
        along = (b - a) / np.linalg.norm(b - a)
        foot = a + ((joint - a) @ along) * along
        ax.plot([joint[0], foot[0]], [joint[1], foot[1]], "-", color=colour, lw=1.3)
        ax.annotate(f"$\\rho_{index}$", foot, xytext=(-16 if index == 1 else 6, -12), textcoords="offset points", fontsize=10,
                    color=colour)  # fmt: skip
    fig.legend(*ax.get_legend_handles_labels(), fontsize=9, loc="lower center", ncol=3, frameon=False)
    ax.set_title(f"(b) wire and moment arms ({statics} statics)", fontsize=10)
    for ax in axes:
        ax.set_aspect("equal")
        ax.set_xlim(-110, 90)
        ax.set_ylim(-38, 330)
        ax.set_xlabel("$X_k$ [mm]")
    axes[0].set_ylabel("$Y_k$ [mm]")
    fig.suptitle(f"The monopod at the jumping posture, construction for $F_y$ = {fy:g} N, T = {design.tension:g} N",
                 fontsize=10)  # fmt: skip
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return fig


# ---------------------------------------------------------------- jumps

#: Colour of each routing in :func:`figure_robustness`.
ROUTING_COLOURS = {"paper, designed": "#c0392b", "paper, not designed": "#7f8c8d", "wire statics design": "#2980b9"}


#: Bounds of the push map's colour steps (deg): 5° steps near vertical, coarser beyond.
PUSH_BOUNDS_DEG = (-40, -20, -10, -5, 5, 10, 20, 40)
#: The push from vertical (deg) within which the chapters call a jump vertical.
VERTICAL_DEG = 5.0
#: Colour of the vertical band ``|push|`` ≤ :data:`VERTICAL_DEG` and of its edge in the push map.
VERTICAL_FILL, VERTICAL_EDGE = "#a8e6a1", "#1e7b34"


def _push_colours():
    """The push map's colour map and norm: a discrete diverging scale on
    :data:`PUSH_BOUNDS_DEG`, blue for a backward and red for a forward push, the band
    within ±:data:`VERTICAL_DEG` its own colour (:data:`VERTICAL_FILL`), beyond ±40° the ends' colours."""
    side = (len(PUSH_BOUNDS_DEG) - 2) // 2
    blues = matplotlib.colormaps["Blues_r"](np.linspace(0.2, 0.75, side))
    reds = matplotlib.colormaps["Reds"](np.linspace(0.25, 0.8, side))
    cmap = ListedColormap([*blues, VERTICAL_FILL, *reds]).with_extremes(
        under=matplotlib.colormaps["Blues_r"](0.0), over=matplotlib.colormaps["Reds"](1.0)
    )
    return cmap, BoundaryNorm(PUSH_BOUNDS_DEG, cmap.N)


def figure_outcome_map(frame, knees: dict | None = None, printed_knee=None, *, pulley: str = "knee") -> Figure:
    """Push direction and apex height over the position of one pulley (``pulley``, the
    knee's or the hip's, as :func:`repro.takuma.studies.outcome_map` made the
    frame), with the lines on which each statics says the geometric condition holds;
    the push is coloured in steps (:data:`PUSH_BOUNDS_DEG`), the vertical band
    ``|push|`` ≤ :data:`VERTICAL_DEG` in a colour of its own and outlined;
    ``knees`` marks the constructed knee pulleys (knee map only), ``printed_knee`` the
    printed position of the pulley that moves."""
    if not isinstance(pulley, str) or pulley not in ("knee", "hip"):
        raise InvalidInputError(f"pulley must be 'knee' or 'hip', got {describe(pulley)}")
    k = "k" if pulley == "knee" else "h"
    x_name, y_name = f"x{k}_m", f"y{k}_m"
    _check_frame(frame, {x_name, y_name, "push_angle_deg", "apex_rise_m"})
    if knees is not None and not isinstance(knees, dict):
        raise InvalidInputError(f"knees must be a dict of knee pulleys (x, y) or None, got {describe(knees)}")
    if printed_knee is not None:
        as_array(printed_knee, (2,), "printed_knee", MAX_LENGTH, " m")
    xs = np.unique(frame[x_name])
    ys = np.unique(frame[y_name])

    def grid(column):
        return frame.pivot(index=y_name, columns=x_name, values=column).reindex(index=ys, columns=xs).to_numpy()

    fig, axes = subplots(1, 2, figsize=(TEXT_WIDTH_IN, 4.9), sharey=True)
    push_cmap, push_norm = _push_colours()
    panels = (
        ("push_angle_deg", "push from vertical [deg]\n(green: within ±5°, a vertical jump)", push_cmap, push_norm, 1.0),
        ("apex_rise_m", "apex rise [mm]", "viridis", None, 1e3),
    )
    for ax, (column, label, cmap, norm, unit) in zip(axes, panels):
        values = grid(column).astype(float) * unit
        mesh = ax.pcolormesh(xs * 1e3, ys * 1e3, values, cmap=cmap, norm=norm, shading="nearest")
        bar = fig.colorbar(mesh, ax=ax, label=label, shrink=0.72, extend="neither" if norm is None else "both")
        if norm is not None:
            bar.set_ticks(PUSH_BOUNDS_DEG)
        # The vertical band's edge, on the apex map too: which of the high jumps are vertical.
        push = grid("push_angle_deg").astype(float)
        ax.contour(xs * 1e3, ys * 1e3, push, levels=[-VERTICAL_DEG, VERTICAL_DEG], colors=VERTICAL_EDGE, linewidths=1.4)
        for model, style in (("paper", "-"), ("wire", "--")):
            ax.contour(xs * 1e3, ys * 1e3, grid(f"{model}_moment_nm"), levels=[0.0], colors="k", linestyles=style, linewidths=1.2)
            ax.contour(xs * 1e3, ys * 1e3, grid(f"{model}_fx_n"), levels=[0.0], colors="w", linestyles=style, linewidths=1.2)
        if knees and pulley == "knee":
            for model, marker in (("paper", "o"), ("wire", "s")):
                ax.plot(*(knees[model] * 1e3), marker, mfc="none", mec="k", ms=9, mew=1.5, label=f"construction, {model}")
        if printed_knee is not None:
            ax.plot(*(np.asarray(printed_knee) * 1e3), "x", color="k", ms=9, mew=2, label="printed, designed")
        ax.set_xlabel(f"{pulley} pulley $x_{k}$ [mm]")
        ax.set_aspect("equal")
    axes[0].set_ylabel(f"{pulley} pulley $y_{k}$ [mm]")
    fig.legend(*axes[0].get_legend_handles_labels(), fontsize=9, loc="lower center", ncol=3, frameon=False)
    fig.suptitle(
        f"{'Hip' if pulley == 'knee' else 'Knee'} pulley as designed.  Black: contact moment M = 0; white: $F_x$ = 0\n"
        f"(solid: paper statics, dashed: wire statics).  Green outline: push ±{VERTICAL_DEG:g}° from vertical",
        fontsize=9,
    )
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return fig


#: Axis titles of the robustness study's parameters (:data:`repro.takuma.studies.ROBUSTNESS`).
PARAMETER_TITLES = {
    "mass_scale": "link masses × factor",
    "friction": "ground friction coefficient",
    "tension": "wire tension [N]",
    "rise_time": "pressure rise time [s]",
    "free_speed": "rod free speed [m/s]",
}


#: The most panels side by side in a figure of the text column.
MAX_COLUMNS = 8


def _check_frame(frame, columns: set) -> None:
    """Refuse a ``frame`` that is not a DataFrame holding ``columns``."""
    if not isinstance(frame, pd.DataFrame) or not columns <= set(frame.columns):
        raise InvalidInputError(f"frame must be a DataFrame with the columns {sorted(columns)}, got {describe(frame)}")


def figure_robustness(frame, columns: int = 3) -> Figure:
    """Push direction of each routing under one-at-a-time parameter changes, one panel
    per parameter; the grey band is ±5° of vertical."""
    _check_frame(frame, {"parameter", "routing", "value", "push_angle_deg"})
    columns = as_count(columns, "columns", 1, MAX_COLUMNS)
    parameters = list(dict.fromkeys(frame["parameter"]))
    grid_rows = -(-(len(parameters) + 1) // columns)  # one cell more for the legend
    fig, axes = subplots(grid_rows, columns, figsize=(TEXT_WIDTH_IN, 2.7 * grid_rows), sharey=True, squeeze=False)
    flat = axes.ravel()
    for ax, parameter in zip(flat, parameters):
        part = frame[frame["parameter"] == parameter]
        for name, group in part.groupby("routing", sort=False):
            labels = [("∞" if np.isinf(v) else f"{v:g}") for v in group["value"]]
            ax.plot(labels, group["push_angle_deg"], "-o", color=ROUTING_COLOURS.get(name, "k"), label=name, ms=5)
        ax.axhspan(-5, 5, color="0.9", zorder=0)
        ax.set_xlabel(PARAMETER_TITLES.get(parameter, parameter), fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    for ax in axes[:, 0]:
        ax.set_ylabel("push from vertical [deg]")
    for ax in flat[len(parameters) :]:
        ax.axis("off")
    flat[len(parameters)].legend(*flat[0].get_legend_handles_labels(), loc="center", fontsize=9, frameon=False,
                                 title="routing", title_fontsize=9)  # fmt: skip
    fig.tight_layout()
    return fig


MOUNT_COLOURS = {"welded": "#2c3e50", "resting": "#e67e22"}


#: The y range of :func:`figure_force_trace` spans this many times the largest desired ``|Fx|``.
TRACE_RANGE_FACTOR = 2.5


def _trace_range(desired) -> tuple[float, float]:
    """The y range (N) of the force traces: ±:data:`TRACE_RANGE_FACTOR` × the largest
    desired ``|Fx|``, at least ±1 N: the scale on which a reading is compared with its design."""
    half = max(TRACE_RANGE_FACTOR * max(abs(float(value)) for value in desired), 1.0)
    return -half, half


def _mark_off_scale(ax, times, reading, limits, colour) -> None:
    """Draw the samples of ``reading`` beyond ``limits`` at the axis edge (open triangles)
    and write where they are: from when, and the last value."""
    low, high = limits
    off = (reading < low) | (reading > high)
    if not off.any():
        return
    edge = np.where(reading[off] < low, low, high)
    ax.plot(np.asarray(times)[off], edge, "v" if edge[-1] == low else "^", ms=5, mfc="none", mec=colour, ls="none",
            clip_on=False, label="off-scale (value written)")  # fmt: skip
    first = int(np.argmax(off))
    ax.annotate(f"off-scale from {times[first]:.1f} s:\n{reading[-1]:.1f} N at {times[-1]:.0f} s", (times[-1], edge[-1]),
                xytext=(-4, 10 if edge[-1] == low else -10), textcoords="offset points", ha="right",
                va="bottom" if edge[-1] == low else "top", fontsize=9, color=colour)  # fmt: skip


def figure_force_trace(traces: dict, desired: dict, *, reading_sign: float = -1.0) -> Figure:
    """Fig. 8 simulated: the horizontal force on the virtual force plate over time.

    ``traces`` maps a panel title to ``{mount: (times, forces)}``, each pair as
    :func:`repro.takuma.sim.bullet.force_trace` returns it (the force the toe exerts,
    Fx and Fy in Σk); ``desired`` maps the same titles to the desired Fx as Table 3
    prints it (N).  Each panel plots ``reading_sign`` × Fx at the sampled times
    beside the desired value (dashed).  The default −1 is Table 3's reading of the
    book (chapter *Experiments*): the printed Fx is the ground's reaction on the
    toe along +Xk, minus the toe's push.  The y range is the desired forces' scale
    (``_trace_range``); a reading beyond it is drawn at the edge and its value written.
    """
    if not isinstance(traces, dict) or not traces or not isinstance(desired, dict) or not set(traces) <= set(desired):
        raise InvalidInputError(f"traces and desired must be dicts, desired holding every title of traces, got "
                                f"{describe(traces)} and {describe(desired)}")  # fmt: skip
    reading_sign = as_finite(reading_sign, "reading_sign")
    limits = _trace_range([desired[title] for title in traces])
    fig, axes = subplots(1, len(traces), figsize=(TEXT_WIDTH_IN, 4.0), sharey=True, squeeze=False)
    for ax, (title, mounts) in zip(axes[0], traces.items()):
        for mount, (times, forces) in mounts.items():
            colour = MOUNT_COLOURS.get(mount, "k")
            reading = reading_sign * np.asarray(forces, dtype=float)[:, 0]
            shown = np.where((reading < limits[0]) | (reading > limits[1]), np.nan, reading)
            ax.plot(times, shown, "-o", ms=3, lw=1, color=colour, label=f"simulated, {mount}")
            _mark_off_scale(ax, np.asarray(times, dtype=float), reading, limits, colour)
        ax.axhline(desired[title], color=WIRE_COLOUR, ls="--", lw=1.2, label="desired (Table 3)")
        ax.axhline(0.0, color="0.7", lw=0.8, zorder=0)
        ax.set_ylim(*limits)
        ax.set_title(title.replace(": ", ":\n", 1), fontsize=9)
        ax.set_xlabel("time from supplying the air [s]")
    axes[0][0].set_ylabel("$F_x$, Table 3's reading [N]" if reading_sign < 0 else "$F_x$ the toe exerts [N]")
    handles = {}
    for ax in axes[0]:
        handles.update(zip(*reversed(ax.get_legend_handles_labels())))
    fig.legend(list(handles.values()), list(handles), fontsize=9, loc="lower center", ncol=len(handles), frameon=False)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    return fig


#: Colour, marker and name of each statics in :func:`figure_predicted_measured`.
STATICS_STYLES = {
    "paper": ("#c0392b", "o", "Takuma Eq. (2) as the paper uses it"),
    "wire": ("#2980b9", "s", "the wire's statics"),
}


def figure_predicted_measured(params: MonopodParameters | None = None, *, reading_sign: float = -1.0) -> Figure:
    """Tables 2–3 as a picture: for every printed routing, the toe force that its printed
    pulley positions produce under each statics (:func:`repro.takuma.paper.tables.force_table`)
    beside the force the paper measured and the one it designed for.

    The error bars span the smallest to the largest force over the 16 corners of the
    ±:data:`repro.takuma.paper.tables.POSITION_ROUNDING` box that the printed whole
    centimetres stand for (:func:`repro.takuma.paper.tables.rounding_spread`); the marker
    is the force at the printed position.  Fy is the toe's push (negative: down).
    Fx is shown as ``reading_sign`` × the toe's push along +Xk: the default −1 is
    Table 3's reading found in the chapter *Experiments* (the printed Fx is the
    ground's reaction on the toe).  Table 2 prints no measured Fx (its desired Fx is
    zero, and §3.3 reports that the foot did not slide).
    """
    params = parameters_or_default(params)
    reading_sign = as_finite(reading_sign, "reading_sign")
    table = force_table(params)
    routings = printed_routings()
    labels = [f"{t.replace('Table ', 'T')}-{r}" for t, r in zip(table["table"], table["row"])]
    positions = np.arange(len(table))
    fig, axes = subplots(2, 1, figsize=(TEXT_WIDTH_IN, 7.0), sharex=True)
    for statics, shift in (("paper", -0.12), ("wire", 0.12)):
        colour, marker, name = STATICS_STYLES[statics]
        spreads = [rounding_spread(params, row["knee"], row["hip"], statics) for _, row in routings.iterrows()]
        low, high = np.array([s[0] for s in spreads]), np.array([s[1] for s in spreads])
        for ax, component, sign in ((axes[0], 1, 1.0), (axes[1], 0, reading_sign)):
            value = sign * table[f"{statics}_{'fy' if component else 'fx'}_n"].to_numpy()
            ends = np.sort(sign * np.column_stack((low[:, component], high[:, component])), axis=1)
            ax.errorbar(positions + shift, value, yerr=[value - ends[:, 0], ends[:, 1] - value], fmt=marker, color=colour,
                        ms=6, capsize=3, lw=1.2, label=f"predicted, {name}")  # fmt: skip
    # The printed Fx is already in Table 3's reading, −1 × the toe's push.
    for ax, column, printed_sign in ((axes[0], "fy", 1.0), (axes[1], "fx", -reading_sign)):
        measured, desired = (printed_sign * table[f"{kind}_{column}_n"] for kind in ("measured", "desired"))
        ax.plot(positions, measured, "x", color="k", ms=9, mew=2, label="measured (printed)")
        ax.plot(positions, desired, "_", color="k", ms=18, mew=1.5, label="desired (printed)")
        ax.axhline(0.0, color="0.75", lw=0.8, zorder=0)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("$F_y$, the toe's push [N]")
    axes[1].set_ylabel("$F_x$, Table 3's reading [N]" if reading_sign < 0 else "$F_x$, the toe's push [N]")
    axes[1].set_xticks(positions, labels)
    axes[1].set_xlabel("routing (T2-1: Table 2, row 1; T3-1: Table 3, row 1; …)")
    fig.legend(*axes[0].get_legend_handles_labels(), fontsize=9, loc="lower center", ncol=2, frameon=False)
    axes[0].set_title("Printed routings: predicted (bars: the ±5 mm rounding of the positions) and measured force", fontsize=10)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    return fig
