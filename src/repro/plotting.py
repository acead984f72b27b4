"""Figures of the book.  Each function returns a matplotlib ``Figure``; the CLI
(``python -m repro figures``) and the notebooks decide where it goes.

Drawings are in Σk (the toe at the origin, the foot along +Xk): with the foot
flat on the ground that is the world as the robot stands in it.
"""

from __future__ import annotations

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon

from repro.data import load, takuma_parameters
from repro.design import Design, construct
from repro.monopod import MonopodParameters, joint_positions, sigma0_to_sigma_k
from repro.takuma import table1


def _subplots(*args, **kwargs):
    """A new Figure and its axes, outside pyplot: no global figure state, and a
    notebook shows a figure only when a cell returns it."""
    subplot_kw = {k: kwargs.pop(k) for k in ("sharey", "sharex", "squeeze") if k in kwargs}
    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig, fig.subplots(*args, **subplot_kw)


WIRE_COLOUR = "#c0392b"
LINK_COLOUR = "#2c3e50"
CIRCLE_COLOURS = ("#2980b9", "#27ae60", "#8e44ad")


def _draw_leg(ax, params: MonopodParameters, theta) -> None:
    top = sigma0_to_sigma_k(np.zeros(2), theta, params.lengths)
    joints = sigma0_to_sigma_k(joint_positions(theta, params.lengths), theta, params.lengths)
    chain = np.vstack((top, joints))
    ax.plot(chain[:, 0], chain[:, 1], "-", color=LINK_COLOUR, lw=4, solid_capstyle="round", zorder=2)
    ax.plot(joints[:3, 0], joints[:3, 1], "o", color="white", mec=LINK_COLOUR, mew=2, ms=7, zorder=3)
    for name, point in zip(("J1", "J2", "J3"), joints[:3]):
        ax.annotate(name, point, xytext=(6, -12), textcoords="offset points", fontsize=9, color=LINK_COLOUR)
    ax.axhline(0.0, color="0.6", lw=1, zorder=0)


def _line_through(ax, point, direction, span, **style) -> None:
    ends = np.array([point - span * direction, point + span * direction])
    ax.plot(ends[:, 0], ends[:, 1], **style)


def draw_design(ax, design: Design, params: MonopodParameters, *, labels: bool = True) -> None:
    """Draw a construction on ``ax``: leg, circles Ci, tangents t1–t3, wire and pulleys."""
    theta, lengths = design.theta, params.lengths
    _draw_leg(ax, params, theta)
    to_k = lambda p: sigma0_to_sigma_k(p, theta, lengths)  # noqa: E731
    rotation = lambda d: d @ np.array([[np.sin(theta.sum()), np.cos(theta.sum())], [-np.cos(theta.sum()), np.sin(theta.sum())]])  # noqa: E731
    angles = np.linspace(0, 2 * np.pi, 200)
    for i, (joint, radius) in enumerate(zip(to_k(design.joints), design.radii)):
        ax.plot(joint[0] + radius * np.cos(angles), joint[1] + radius * np.sin(angles), color=CIRCLE_COLOURS[i], lw=1.2)
        if labels:
            ax.annotate(f"C{i + 1}", joint + radius * np.array([0.75, 0.75]), fontsize=9, color=CIRCLE_COLOURS[i])
    for name, line in (("t1", design.t1), ("t2", design.t2), ("t3", design.t3)):
        point, direction = to_k(line.point), rotation(line.direction)
        _line_through(ax, point, direction, 0.25, color="0.45", lw=0.8, ls="--", zorder=1)
    wire = to_k(design.points)
    ax.plot(wire[:, 0], wire[:, 1], "-", color=WIRE_COLOUR, lw=1.6, zorder=4)
    ax.plot(wire[:, 0], wire[:, 1], "s", color=WIRE_COLOUR, ms=5, zorder=5)
    if labels:
        for i, point in enumerate(wire):
            ax.annotate(f"P{i}", point, xytext=(-16, 4), textcoords="offset points", fontsize=9, color=WIRE_COLOUR)
    ax.set_aspect("equal")
    ax.set_xlim(-0.12, 0.10)
    ax.set_ylim(-0.02, 0.32)
    ax.set_xlabel("$X_k$ [m]")
    ax.set_ylabel("$Y_k$ [m]")


def figure_construction(params: MonopodParameters | None = None, fy: float = -7.0, statics: str = "paper") -> Figure:
    """Fig. 3: the circles Ci and the tangent lines ti of one construction."""
    params = takuma_parameters() if params is None else params
    design = construct(params, (0.0, fy), statics=statics)
    fig, ax = _subplots(figsize=(4.5, 5.5))
    draw_design(ax, design, params)
    ax.set_title(f"Construction, $F_y$ = {fy:g} N, {statics} statics", fontsize=10)
    fig.tight_layout()
    return fig


def figure_force_panels(params: MonopodParameters | None = None, statics: str = "paper") -> Figure:
    """Fig. 6 a–c: the construction for the vertical forces of the paper's Fig. 6."""
    params = takuma_parameters() if params is None else params
    panels = load("takuma2020_fig6.csv")
    fig, axes = _subplots(1, len(panels), figsize=(11, 5), sharey=True)
    for ax, (_, panel) in zip(axes, panels.iterrows()):
        # Fig. 6 shows every force, so the link margin is lifted here; the chapter reports the gaps.
        draw_design(ax, construct(params, (0.0, panel["fy_n"]), statics=statics, margin=np.inf), params)
        ax.set_title(f"({panel['panel']}) $F_y$ = {panel['fy_n']:g} N", fontsize=10)
    fig.suptitle(f"Circles $C_i$ and tangents $t_i$ ({statics} statics, T = {params.tension:g} N)", fontsize=11)
    fig.tight_layout()
    return fig


def figure_p1_family(params: MonopodParameters | None = None, fy: float = -6.8, statics: str = "paper", count: int = 7) -> Figure:
    """The family of designs for one force as P1 slides along t1 (step 6-1)."""
    params = takuma_parameters() if params is None else params
    reference = construct(params, (0.0, fy), statics=statics)
    s0 = float((reference.points[1] - reference.points[0]) @ reference.t1.direction)
    fig, ax = _subplots(figsize=(4.5, 5.5))
    draw_design(ax, reference, params)
    theta, lengths = reference.theta, params.lengths
    for s in np.linspace(0.5 * s0, 1.5 * s0, count):
        try:
            design = construct(params, (0.0, fy), statics=statics, p1_along_t1=s, margin=np.inf)
        except ValueError:
            continue  # a position with no admissible t2 leaves a gap in the family
        wire = sigma0_to_sigma_k(design.points, theta, lengths)
        ax.plot(wire[:, 0], wire[:, 1], "-", color=WIRE_COLOUR, lw=0.7, alpha=0.5)
        ax.plot(wire[1:3, 0], wire[1:3, 1], "o", color=WIRE_COLOUR, ms=3, alpha=0.7)
    ax.set_title(f"P1 along $t_1$, $F_y$ = {fy:g} N ({statics})", fontsize=10)
    fig.tight_layout()
    return fig


def figure_table1(params: MonopodParameters | None = None) -> Figure:
    """Table 1: radii recomputed from Eq. (5) with the stated parameters against the printed ones."""
    frame = table1(params)
    fig, ax = _subplots(figsize=(6, 4))
    for i, colour in enumerate(CIRCLE_COLOURS, start=1):
        ax.plot(frame["fy_n"], frame[f"c{i}_mm"], "-", color=colour, label=f"$C_{i}$ recomputed")
        ax.plot(frame["fy_n"], frame[f"c{i}_paper_mm"], "o", color=colour, mfc="none", label=f"$C_{i}$ printed")
    ax.set_xlabel("$F_y$ [N]")
    ax.set_ylabel("radius [mm]")
    ax.legend(fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


#: Every figure of ``python -m repro figures``: file name → function.
FIGURES = {
    "fig3_construction.png": figure_construction,
    "fig6_force_panels.png": figure_force_panels,
    "fig6_force_panels_wire.png": lambda: figure_force_panels(statics="wire"),
    "p1_family.png": figure_p1_family,
    "p1_family_wire.png": lambda: figure_p1_family(statics="wire"),
    "table1_radii.png": figure_table1,
    "ozawa_fig5_decision_tree.png": lambda: figure_decision_tree(),
}


def save(fig: Figure, path) -> None:
    """Write ``fig`` as a PNG without the metadata that would change between runs."""
    fig.savefig(path, dpi=120, metadata={"Software": None})


# ---------------------------------------------------------------- jumps

ROUTING_COLOURS = {"paper, designed": "#c0392b", "paper, not designed": "#7f8c8d", "wire statics design": "#2980b9"}


def _until_apex(trajectory):
    """Index of the last stick-figure frame up to (and a little after) the apex."""
    com_z = np.asarray(trajectory.com)[:, 1]
    apex_time = trajectory.time[int(np.argmax(com_z))]
    times = np.asarray(trajectory.frame_times)
    return int(np.searchsorted(times, apex_time)) + 1


def figure_jump_frames(trajectories: dict) -> Figure:
    """Stick figures of each jump from firing to the apex, with the centre-of-mass path."""
    fig, axes = _subplots(1, len(trajectories), figsize=(4 * len(trajectories), 4.8), sharey=True)
    for ax, (name, trajectory) in zip(np.atleast_1d(axes), trajectories.items()):
        last = _until_apex(trajectory)
        frames = trajectory.frames[:last]
        colours = matplotlib.colormaps["viridis"](np.linspace(0, 1, max(len(frames), 2)))
        for frame, colour in zip(frames, colours):
            chain = np.array(frame)
            ax.plot(chain[:, 0], chain[:, 1], "-o", color=colour, lw=1.2, ms=2.5)
        com = np.asarray(trajectory.com)
        apex = int(np.argmax(com[:, 1]))
        ax.plot(
            com[: apex + 1, 0], com[: apex + 1, 1], "--", color=ROUTING_COLOURS.get(name, "k"), lw=1.5, label="centre of mass"
        )
        ax.axhline(0.0, color="0.5", lw=1)
        ax.set_aspect("equal")
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("x [m] (toe →)")
        ax.set_xlim(-0.12, 0.22)
        ax.legend(fontsize=8, loc="upper left")
    np.atleast_1d(axes)[0].set_ylabel("z [m]")
    fig.suptitle("Firing to apex, every 10 ms (dark → light)", fontsize=11)
    fig.tight_layout()
    return fig


def jump_gif(trajectory, path, title: str = "") -> None:
    """Write an animation of one jump (firing to apex and a little after) as a GIF."""
    images = []
    com = np.asarray(trajectory.com)
    last = min(len(trajectory.frames), _until_apex(trajectory) + 8)
    for index in range(last):
        fig, ax = _subplots(figsize=(3.2, 3.6), dpi=80)
        chain = np.array(trajectory.frames[index])
        ax.plot(chain[:, 0], chain[:, 1], "-o", color=LINK_COLOUR, lw=2, ms=3)
        upto = int(np.searchsorted(trajectory.time, trajectory.frame_times[index])) + 1
        ax.plot(com[:upto, 0], com[:upto, 1], "--", color=WIRE_COLOUR, lw=1)
        ax.axhline(0.0, color="0.5", lw=1)
        ax.set_xlim(-0.12, 0.22)
        ax.set_ylim(-0.01, 0.42)
        ax.set_aspect("equal")
        ax.set_title(f"{title}  t = {trajectory.frame_times[index] * 1e3:.0f} ms", fontsize=8)
        ax.tick_params(labelsize=6)
        fig.tight_layout()
        fig.canvas.draw()
        images.append(_gif_frame(fig))
    _save_gif(images, path, 80)


def _gif_frame(fig):
    from PIL import Image

    fig.canvas.draw()
    return Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[:, :, :3]).quantize(
        colors=32, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE
    )


def _save_gif(images, path, duration_ms: int) -> None:
    images[0].save(path, save_all=True, append_images=images[1:], duration=duration_ms, loop=0, optimize=False)


def figure_outcome_map(frame, knees: dict | None = None, printed_knee=None) -> Figure:
    """Push direction and apex height over the knee pulley position, with the lines on
    which each statics says the geometric condition holds."""
    xs = np.unique(frame["xk_m"])
    ys = np.unique(frame["yk_m"])

    def grid(column):
        return frame.pivot(index="yk_m", columns="xk_m", values=column).reindex(index=ys, columns=xs).to_numpy()

    fig, axes = _subplots(1, 2, figsize=(10.5, 4.6), sharey=True)
    panels = (
        ("push_angle_deg", "push direction from vertical [deg]", "coolwarm", (-40, 40)),
        ("apex_rise_m", "apex rise [m]", "viridis", None),
    )
    for ax, (column, label, cmap, limits) in zip(axes, panels):
        values = grid(column).astype(float)
        mesh = ax.pcolormesh(
            xs * 1e3,
            ys * 1e3,
            values,
            cmap=cmap,
            shading="nearest",
            vmin=None if limits is None else limits[0],
            vmax=None if limits is None else limits[1],
        )
        fig.colorbar(mesh, ax=ax, label=label)
        for model, style in (("paper", "-"), ("wire", "--")):
            ax.contour(xs * 1e3, ys * 1e3, grid(f"{model}_moment_nm"), levels=[0.0], colors="k", linestyles=style, linewidths=1.2)
            ax.contour(xs * 1e3, ys * 1e3, grid(f"{model}_fx_n"), levels=[0.0], colors="w", linestyles=style, linewidths=1.2)
        if knees:
            for model, marker in (("paper", "o"), ("wire", "s")):
                ax.plot(*(knees[model] * 1e3), marker, mfc="none", mec="k", ms=9, mew=1.5, label=f"construction, {model}")
        if printed_knee is not None:
            ax.plot(*(np.asarray(printed_knee) * 1e3), "x", color="k", ms=9, mew=2, label="printed, designed")
        ax.set_xlabel("knee pulley $x_k$ [mm]")
        ax.set_aspect("equal")
    axes[0].set_ylabel("knee pulley $y_k$ [mm]")
    axes[0].legend(fontsize=7, loc="lower left")
    fig.suptitle(
        "Hip pulley as designed; black: contact moment M = 0, white: Fx = 0 (solid paper, dashed wire statics)", fontsize=9
    )
    fig.tight_layout()
    return fig


def figure_robustness(frame) -> Figure:
    """Push direction of each routing under one-at-a-time parameter changes."""
    parameters = list(dict.fromkeys(frame["parameter"]))
    fig, axes = _subplots(1, len(parameters), figsize=(3.0 * len(parameters), 3.4), sharey=True)
    for ax, parameter in zip(np.atleast_1d(axes), parameters):
        part = frame[frame["parameter"] == parameter]
        for name, group in part.groupby("routing", sort=False):
            labels = [("∞" if np.isinf(v) else f"{v:g}") for v in group["value"]]
            ax.plot(labels, group["push_angle_deg"], "-o", color=ROUTING_COLOURS.get(name, "k"), label=name, ms=4)
        ax.axhspan(-5, 5, color="0.9", zorder=0)
        ax.set_title(parameter, fontsize=9)
        ax.tick_params(labelsize=7)
    np.atleast_1d(axes)[0].set_ylabel("push direction from vertical [deg]")
    np.atleast_1d(axes)[0].legend(fontsize=7)
    fig.tight_layout()
    return fig


def computed_figures(out) -> list:
    """Write the figures that need a simulation or a sweep (the jumps, their
    animations, the map, the robustness study, the atlas) into ``out``; returns the paths."""
    from repro.atlas import atlas
    from repro.finger_sim import GRASP_CYLINDER, Body, grasp_table, index_fingertip
    from repro.jump_study import design_knees, outcome_map, robustness, trajectories

    written = []
    runs = trajectories()
    save(figure_jump_frames(runs), out / "jump_frames.png")
    written.append(out / "jump_frames.png")
    for name, trajectory in runs.items():
        path = out / f"jump_{name.replace(', ', '_').replace(' ', '_')}.gif"
        jump_gif(trajectory, path, name)
        written.append(path)
    jumps = load("takuma2020_jumps.csv").set_index("trial")
    printed = (jumps.loc["successful", "xk_m"], jumps.loc["successful", "yk_m"])
    save(figure_outcome_map(outcome_map(progress=False), design_knees(), printed), out / "jump_outcome_map.png")
    save(figure_robustness(robustness(progress=False)), out / "jump_robustness.png")
    save(figure_atlas(atlas(3)), out / "tdm_atlas.png")
    _, grasps = grasp_table()
    save(figure_finger_grasp(grasps, GRASP_CYLINDER, thickness=Body().thickness), out / "finger_grasp.png")
    grasp_gif(grasps, GRASP_CYLINDER, out / "finger_grasp.gif", thickness=Body().thickness)
    save(figure_index_fingertip(index_fingertip()[0]), out / "index_fingertip.png")
    written += [out / name for name in ("jump_outcome_map.png", "jump_robustness.png", "tdm_atlas.png", "finger_grasp.png",
                                        "finger_grasp.gif", "index_fingertip.png")]
    return written


# ---------------------------------------------------------------- Ozawa 2014


def figure_decision_tree() -> Figure:
    """Ozawa Fig. 5 / Table IV as a decision tree: bias force, rank J_j, rank J_a."""
    fig, ax = _subplots(figsize=(9, 4.2))
    ax.axis("off")
    boxes = {
        "start": (0.5, 0.92, "tendon transmission\n(J_a, J_e)"),
        "bias": (0.5, 0.72, "positive bias force\nJ_jᵀ f = 0, f > 0 ?"),
        "none": (0.12, 0.52, "non-tendon-drivable"),
        "rank": (0.6, 0.52, "rank J_j = N ?"),
        "C": (0.35, 0.32, "controllable (C-TDM)\nrank J_a = ?"),
        "U": (0.82, 0.32, "uncontrollable (U-TDM)\nrank J_a = ?"),
        "CF": (0.16, 0.08, "CF\nrank J_a = N"),
        "CS": (0.34, 0.08, "CS\notherwise"),
        "CP": (0.5, 0.08, "CP\nrank J_a = 0"),
        "UF": (0.66, 0.08, "UF\nrank J_a = rank J_j"),
        "US": (0.82, 0.08, "US\notherwise"),
        "UP": (0.97, 0.08, "UP\nrank J_a = 0"),
    }
    for key, (x, y, text) in boxes.items():
        colour = "#fdebd0" if key in ("CF", "CS", "CP", "UF", "US", "UP", "none") else "#eaf2f8"
        ax.text(x, y, text, ha="center", va="center", fontsize=8.5, bbox={"boxstyle": "round", "fc": colour, "ec": "0.4"})
    edges = [
        ("start", "bias", ""), ("bias", "none", "no"), ("bias", "rank", "yes"), ("rank", "C", "yes"), ("rank", "U", "no"),
        ("C", "CF", ""), ("C", "CS", ""), ("C", "CP", ""), ("U", "UF", ""), ("U", "US", ""), ("U", "UP", ""),
    ]  # fmt: skip
    for a, b, label in edges:
        (x0, y0, _), (x1, y1, _) = boxes[a], boxes[b]
        ax.annotate("", (x1, y1 + 0.06), (x0, y0 - 0.06), arrowprops={"arrowstyle": "->", "color": "0.3"})
        if label:
            ax.text((x0 + x1) / 2, (y0 + y1) / 2, label, fontsize=8, color="0.2")
    ax.set_xlim(0, 1.05)
    ax.set_ylim(0, 1)
    fig.tight_layout()
    return fig


def figure_atlas(rows) -> Figure:
    """Share of each class among the labelled (Jacobian, active set) pairs, per size."""
    from repro.tdm import CLASSES

    colours = dict(zip(CLASSES, ("#bdc3c7", "#2980b9", "#27ae60", "#8e44ad", "#e67e22", "#c0392b", "#f1c40f")))
    fig, axes = _subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for ax, universe in zip(axes, ("all", "admissible")):
        part = [r for r in rows if r["universe"] == universe]
        labels = [f"N={r['joints']}\nL={r['tendons']}" for r in part]
        bottom = np.zeros(len(part))
        for klass in CLASSES:
            share = np.array([r["counts"][klass] / sum(r["counts"].values()) for r in part])
            ax.bar(labels, share, bottom=bottom, color=colours[klass], label=klass)
            bottom += share
        ax.set_title(f"universe: {universe}", fontsize=10)
        ax.tick_params(labelsize=8)
    axes[0].set_ylabel("share of (J, active set) pairs")
    axes[1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    return fig


def figure_routing(active, passive, title: str = "", springs=None) -> Figure:
    """A schematic of a tendon routing drawn from its Jacobian.

    Joints are pulleys on a line, base on the left.  Each tendon is a horizontal
    track: where its entry for a joint is nonzero it passes that pulley above
    (positive) or below (negative), the size of the entry setting how far from the
    joint's centre; it starts at the base and ends at its last joint.  Active
    tendons are solid, passive ones dashed.  ``springs`` (one stiffness per joint)
    marks the joints that carry a torsion spring with a coil.
    """
    active = np.atleast_2d(np.asarray(active, dtype=float)) if np.size(active) else np.zeros((0, 0))
    passive = np.atleast_2d(np.asarray(passive, dtype=float)) if np.size(passive) else np.zeros((0, 0))
    joints = max(active.shape[1] if active.size else 0, passive.shape[1] if passive.size else 0)
    rows = [(r, True) for r in active] + [(r, False) for r in passive]
    scale = max(1e-12, max(np.abs(r).max() for r, _ in rows))
    fig, ax = _subplots(figsize=(1.6 + 1.3 * joints, 0.9 + 0.35 * len(rows)))
    for j in range(joints):
        ax.add_patch(Circle((j + 1, 0), 0.12, fc="white", ec=LINK_COLOUR, lw=1.5, zorder=3))
        ax.annotate(f"q{j + 1}", (j + 1, -0.02), ha="center", va="center", fontsize=7, zorder=4)
    ax.plot([0.2, joints + 0.6], [0, 0], color="0.85", lw=6, zorder=0)
    for j, stiffness in enumerate(springs if springs is not None else []):
        if stiffness > 0:
            turns = np.linspace(0, 6 * np.pi, 60)
            ax.plot(j + 1 + 0.05 * np.sin(turns), -0.14 - 0.08 * turns / turns[-1], color="#8e44ad", lw=1)
            ax.annotate("k_s", (j + 1.08, -0.18), fontsize=6, color="#8e44ad", va="center")
    for index, (row, is_active) in enumerate(rows):
        nonzero = np.flatnonzero(np.abs(row) > 1e-12)
        if nonzero.size == 0:
            continue
        offset = 0.16 + 0.05 * index
        xs, ys = [0.3], [np.sign(row[nonzero[0]]) * offset]
        for j in range(nonzero[-1] + 1):
            if abs(row[j]) > 1e-12:
                xs.append(j + 1)
                ys.append(np.sign(row[j]) * (offset + 0.15 * abs(row[j]) / scale))
        colour = WIRE_COLOUR if is_active else "#2980b9"
        ax.plot(xs, ys, "-" if is_active else "--", color=colour, lw=1.4)
        ax.plot(xs[-1], ys[-1], "o", color=colour, ms=3)
        ax.annotate(f"{'a' if is_active else 'p'}{index + 1}", (0.12, ys[0]), fontsize=7, va="center", color=colour)
    ax.set_xlim(0, joints + 0.8)
    ax.set_ylim(-0.6, 0.6)
    ax.axis("off")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return fig


def figure_gripper_tensions(rows_by_design: dict) -> Figure:
    """Active tendon tensions holding a common bend α, for the three gripper designs."""
    fig, ax = _subplots(figsize=(6, 3.8))
    styles = {"a": ("#c0392b", "-"), "b": ("#2980b9", "--"), "c": ("#27ae60", ":")}
    for name, rows in rows_by_design.items():
        alpha = [r["alpha_deg"] for r in rows]
        tensions = np.array([r["active_n"] for r in rows])
        colour, style = styles.get(name, ("k", "-"))
        for k in range(tensions.shape[1]):
            ax.plot(alpha, tensions[:, k], style, color=colour, lw=1.6, label=f"design ({name}), tendon {k + 1}")
    ax.set_xlabel("common bend α [deg]")
    ax.set_ylabel("active tendon tension [N]")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


FINGER_STYLES = {"a": "#c0392b", "b": "#2980b9", "c": "#27ae60"}


def _draw_phalanges(ax, chain, thickness: float, colour) -> None:
    """Phalanges as outlined boxes between consecutive joints (chain in mm)."""
    for start, end in zip(chain[:-1], chain[1:]):
        if np.allclose(start, end):
            continue
        normal = np.array([-(end - start)[1], (end - start)[0]]) / np.linalg.norm(end - start) * thickness * 5e2
        ax.add_patch(Polygon([start + normal, end + normal, end - normal, start - normal], closed=True, fc="none",
                             ec=colour, lw=1.0))  # fmt: skip


def grasp_gif(runs: dict, cylinder, path, thickness: float = 0.010, until: float = 0.45, every: float = 0.01) -> None:
    """Write an animation of the grippers closing on the cylinder (side by side) as a GIF."""
    images = []
    first = next(iter(runs.values()))
    for moment in np.arange(0.0, until + 1e-9, every):
        fig, axes = _subplots(1, len(runs), figsize=(2.4 * len(runs), 2.6), dpi=80, squeeze=False)
        for ax, (name, run) in zip(axes[0], runs.items()):
            index = int(np.argmin(np.abs(np.asarray(run.time) - moment)))
            ax.add_patch(Circle((cylinder.x * 1e3, cylinder.y * 1e3), cylinder.radius * 1e3, fc="0.85", ec="0.4"))
            _draw_phalanges(ax, np.asarray(run.chain[index]) * 1e3, thickness, LINK_COLOUR)
            ax.set_xlim(-10, 75)
            ax.set_ylim(-20, 60)
            ax.set_aspect("equal")
            ax.set_title(f"({name}) flexor {run.active[index][-1]:.1f} N", fontsize=8)
            ax.tick_params(labelsize=6)
        fig.suptitle(f"t = {first.time[index] * 1e3:.0f} ms", fontsize=8)
        fig.tight_layout()
        images.append(_gif_frame(fig))
    _save_gif(images, path, 100)


def figure_finger_grasp(runs: dict, cylinder, snapshots=(0.0, 0.1, 0.2, 0.3, 1.0), thickness: float = 0.010) -> Figure:
    """The grippers closing on a cylinder in PyBullet: the phalanges (``thickness`` m
    thick) at a few times (top row, x–y plane in mm, lighter = earlier) and the
    tendon tensions over time."""
    fig, axes = _subplots(2, len(runs), figsize=(3.2 * len(runs), 6.0), squeeze=False)
    for column, (name, run) in enumerate(runs.items()):
        ax = axes[0, column]
        ax.add_patch(Circle((cylinder.x * 1e3, cylinder.y * 1e3), cylinder.radius * 1e3, fc="0.85", ec="0.4"))
        times = np.asarray(run.time)
        for shade, moment in zip(np.linspace(0.8, 0.0, len(snapshots)), snapshots):
            chain = np.asarray(run.chain[int(np.argmin(np.abs(times - moment)))]) * 1e3
            _draw_phalanges(ax, chain, thickness, str(shade))
            ax.plot(chain[:, 0], chain[:, 1], "o", color=str(shade), ms=2.5, label=f"{moment:.1f} s")
        ax.set_aspect("equal")
        ax.set_xlim(-10, 75)
        ax.set_ylim(-25, 60)
        ax.set_title(f"design ({name})", fontsize=9)
        ax.set_xlabel("x [mm]", fontsize=8)
        ax.tick_params(labelsize=7)
        ax = axes[1, column]
        active, passive = np.asarray(run.active), np.asarray(run.passive)
        for k in range(active.shape[1]):
            ax.plot(times, active[:, k], "-", color=FINGER_STYLES.get(name, "k"), lw=1.4 - 0.5 * k, label=f"active {k + 1}")
        for k in range(passive.shape[1] if passive.ndim == 2 else 0):
            ax.plot(times, passive[:, k], "--", lw=1.0, label=f"passive {k + 1}")
        ax.set_xlabel("time [s]", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    axes[0, 0].set_ylabel("y [mm]", fontsize=8)
    axes[0, 0].legend(fontsize=6, loc="lower left")
    axes[1, 0].set_ylabel("tension [N]", fontsize=8)
    fig.tight_layout()
    return fig


def figure_index_fingertip(rows) -> Figure:
    """Fig. 9 (b → c): MP, PIP and DIP against a fingertip force, quasi-static (lines)
    and PyBullet (markers)."""
    fig, ax = _subplots(figsize=(5.5, 3.6))
    force = [r["force_n"] for r in rows]
    for joint, colour in (("mp", "#7f8c8d"), ("pip", "#c0392b"), ("dip", "#2980b9")):
        ax.plot(force, [r[f"{joint}_qs_deg"] for r in rows], "-", color=colour, label=f"{joint.upper()}, quasi-static")
        simulated = [r[f"{joint}_sim_deg"] for r in rows]
        ax.plot(force, simulated, "o", color=colour, ms=5, mfc="none", label=f"{joint.upper()}, PyBullet")
    ax.set_xlabel("fingertip force against flexion [N]")
    ax.set_ylabel("joint angle [deg]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig
