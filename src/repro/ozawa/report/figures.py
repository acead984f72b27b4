"""Figures of Ozawa et al. 2014: the classification as a decision tree, the atlas,
routing schematics drawn from a Jacobian (by :func:`repro.ozawa.tdm.routing.draw_routing`),
and the fingers in PyBullet.  Each function returns a matplotlib ``Figure``.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Polygon

from repro.common.errors import InvalidInputError
from repro.common.plotting import LINK_COLOUR, TEXT_WIDTH_IN, gif_frame, save_gif, subplots, thousands
from repro.common.validate import as_array, as_bounded, as_count, as_jacobian, as_path, describe
from repro.ozawa.tdm.routing import Routing, draw_routing, legend_height, plot_routing, route, routing_legend_handles


def figure_decision_tree() -> Figure:
    """Ozawa Fig. 5 / Table IV as a decision tree: bias force, rank J_j, rank J_a."""
    fig, ax = subplots(figsize=(TEXT_WIDTH_IN, 4.6))
    ax.axis("off")
    boxes = {
        "start": (0.5, 0.93, "tendon transmission\n($J_a$, $J_e$)"),
        "bias": (0.5, 0.72, "positive bias force?\n$J_j^T f = 0$, $f > 0$"),
        "none": (0.13, 0.52, "nontendon-\ndrivable"),
        "rank": (0.62, 0.52, "rank $J_j$ = N ?"),
        "C": (0.27, 0.31, "controllable (C-TDM)\nrank $J_a$ = ?"),
        "U": (0.77, 0.31, "uncontrollable (U-TDM)\nrank $J_a$ = ?"),
        "CF": (0.08, 0.07, "CF\nrank $J_a$ = N"),
        "CS": (0.27, 0.07, "CS\notherwise"),
        "CP": (0.44, 0.07, "CP\nrank $J_a$ = 0"),
        "UF": (0.61, 0.07, "UF\nrank $J_a$\n= rank $J_j$"),
        "US": (0.78, 0.07, "US\notherwise"),
        "UP": (0.94, 0.07, "UP\nrank $J_a$ = 0"),
    }
    for key, (x, y, text) in boxes.items():
        colour = "#fdebd0" if key in ("CF", "CS", "CP", "UF", "US", "UP", "none") else "#eaf2f8"
        ax.text(x, y, text, ha="center", va="center", fontsize=9.5, bbox={"boxstyle": "round", "fc": colour, "ec": "0.4"})
    edges = [
        ("start", "bias", ""), ("bias", "none", "no"), ("bias", "rank", "yes"), ("rank", "C", "yes"), ("rank", "U", "no"),
        ("C", "CF", ""), ("C", "CS", ""), ("C", "CP", ""), ("U", "UF", ""), ("U", "US", ""), ("U", "UP", ""),
    ]  # fmt: skip
    for a, b, label in edges:
        (x0, y0, _), (x1, y1, _) = boxes[a], boxes[b]
        ax.annotate("", (x1, y1 + 0.08), (x0, y0 - 0.07), arrowprops={"arrowstyle": "->", "color": "0.3"})
        if label:
            ax.text((x0 + x1) / 2 + 0.01, (y0 + y1) / 2 + 0.03, label, fontsize=9.5, color="0.2")
    ax.set_xlim(0, 1.02)
    ax.set_ylim(-0.04, 1.0)
    fig.tight_layout()
    return fig


def figure_atlas(rows) -> Figure:
    """How many labelled (Jacobian, active set) pairs of each size fall in each class,
    on a logarithmic axis so that the rare classes (UF, US, UP) stay visible beside
    the billions of nontendon-drivable ones; a class with no pair is marked 0 on the axis.
    One panel per universe of :func:`repro.ozawa.tdm.atlas.atlas`."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    from repro.ozawa.tdm.mechanism import CLASSES

    colours = dict(zip(CLASSES, ("#bdc3c7", "#2980b9", "#27ae60", "#8e44ad", "#e67e22", "#c0392b", "#f1c40f")))
    universes = list(dict.fromkeys(r["universe"] for r in rows))
    fig, axes = subplots(len(universes), 1, figsize=(TEXT_WIDTH_IN, 2.9 * len(universes) + 0.9), sharex=True, squeeze=False)
    width = 0.8 / len(CLASSES)
    top = max(max(r["counts"].values()) for r in rows)
    for ax, universe in zip(axes[:, 0], universes):
        part = [r for r in rows if r["universe"] == universe]
        groups = np.arange(len(part))
        for k, klass in enumerate(CLASSES):
            counts = np.array([r["counts"][klass] for r in part], dtype=float)
            x = groups - 0.4 + (k + 0.5) * width
            ax.bar(x[counts > 0], counts[counts > 0], width=width * 0.92, color=colours[klass], label=klass, bottom=0)
            for position in x[counts == 0]:
                ax.annotate("0", (position, 1.0), ha="center", va="bottom", fontsize=9, color="0.35")
        ax.set_yscale("log")
        ax.set_ylim(0.8, top * 4)
        ax.yaxis.set_major_locator(LogLocator(base=100.0))
        ax.yaxis.set_major_formatter(FuncFormatter(lambda value, _: thousands(value)))
        ax.yaxis.set_minor_locator(LogLocator(base=10.0, subs=(1.0,), numticks=30))
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.grid(axis="y", alpha=0.3)
        ax.set_ylabel("(J, active set) pairs")
        ax.set_title(f"universe: {universe}", fontsize=10)
        ax.set_xticks(groups, [f"N = {r['joints']}\nL = {r['tendons']}" for r in part])
    axes[-1, 0].set_xlabel("joints N, tendons L")
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="upper center", ncol=len(CLASSES), fontsize=9, frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.45 / fig.get_figheight()))
    return fig


def _routed(active, passive) -> tuple[Routing, int]:
    """The routing (:func:`repro.ozawa.tdm.routing.route`, entries as ratios of a unit
    radius) of the stacked rows of ``active`` and ``passive``, and how many of them
    are active.  A row of zeros is left out: it acts on no joint, so there is no
    tendon to draw (the reconstruction of UF-3 has one)."""
    active = as_jacobian(active, "active")
    passive = as_jacobian(passive, "passive", active.shape[1] if len(active) else None)
    joints = max(active.shape[1], passive.shape[1])
    if joints == 0 or any(len(block) and block.shape[1] == 0 for block in (active, passive)):
        raise InvalidInputError("active and passive must have at least one joint (column)")
    kept = [block[np.abs(block).max(axis=1) > 0] if len(block) else np.zeros((0, joints)) for block in (active, passive)]
    return route(np.vstack(kept), base_radius=1.0), len(kept[0])


def figure_routing(active, passive, title: str = "", springs=None) -> Figure:
    """The routing of the active rows ``active`` (J_a) and passive rows ``passive`` (J_e)
    drawn by :func:`repro.ozawa.tdm.routing.plot_routing` (solid and dashed, named a… and
    p…; ``springs``, one stiffness per joint, as coils), with a legend of every
    symbol."""
    routing, count = _routed(active, passive)
    return plot_routing(routing, title, active=count, springs=springs)


def _example_mechanisms() -> list[tuple[str, np.ndarray, np.ndarray, bool]]:
    """Every mechanism of Tables I–III as (label, J_a, J_e, reconstructed): the printed
    matrix, or its reconstruction where the row needed one, split into active and
    passive rows as :func:`repro.ozawa.paper.tables.regenerated_tables` reads it."""
    from repro.ozawa.data import ozawa_printed_tables
    from repro.ozawa.paper.tables import reconstructed_matrices, regenerated_tables

    fixed = reconstructed_matrices()
    splits = regenerated_tables("reconstructed").set_index("mechanism")["active_rows"]
    out = []
    for row in ozawa_printed_tables().itertuples(index=False):
        matrix = np.array(fixed.get(row.mechanism, row.matrix), dtype=float)
        split = int(splits[row.mechanism])
        out.append((row.mechanism, matrix[:split], matrix[split:], row.mechanism in fixed))
    return out


def _rows_by_class(labels: list[str], columns: int) -> list[list[int]]:
    """The indices of ``labels`` in rows of at most ``columns``, a new row wherever the
    class prefix (N, CF, CS, ...) changes, so that each row holds one class."""
    rows: list[list[int]] = []
    for index, label in enumerate(labels):
        prefix = label.split("-")[0]
        if not rows or len(rows[-1]) == columns or labels[rows[-1][0]].split("-")[0] != prefix:
            rows.append([])
        rows[-1].append(index)
    return rows


#: Height (in) of one row of thumbnails in :func:`figure_example_mechanisms`.
THUMBNAIL_HEIGHT_IN = 1.55


def figure_example_mechanisms(columns: int = 4) -> Figure:
    """Ozawa Figs. 2–4: the 23 example mechanisms of Tables I–III drawn from their
    Jacobians (the reconstruction where a printed row needed one, marked with an asterisk), in the
    order of the tables, one class to a row of at most ``columns``, with one legend
    (:func:`repro.ozawa.tdm.routing.draw_routing` explains the drawing)."""
    from repro.ozawa.paper.tables import label_class

    columns = as_count(columns, "columns", 1, 23)  # 23 mechanisms: one row at most
    mechanisms = _example_mechanisms()
    rows = _rows_by_class([label for label, *_ in mechanisms], columns)
    note = Line2D([], [], ls="none", marker="none", label="* reconstructed row (damaged in the extraction)")
    handles = routing_legend_handles() + [note]
    key = legend_height(handles) + 0.3
    height = THUMBNAIL_HEIGHT_IN * len(rows) + key + 0.3
    fig, axes = subplots(len(rows), columns, figsize=(TEXT_WIDTH_IN, height), squeeze=False)
    for row, members in enumerate(rows):
        for ax in axes[row, len(members) :]:
            ax.axis("off")
        for ax, index in zip(axes[row], members):
            label, active, passive, rebuilt = mechanisms[index]
            routing, count = _routed(active, passive)
            draw_routing(ax, routing, active=count, labels=False)
            klass = label_class(label)
            ax.set_title(f"{label}{'*' if rebuilt else ''}" + ("" if klass == "nontendon-drivable" else f"  ({klass})"),
                         fontsize=10)  # fmt: skip
    fig.legend(handles=handles, loc="lower center", ncol=2, fontsize=9, frameon=False)
    fig.suptitle("Tables I–III (Figs. 2–4) drawn from their Jacobians, one class to a row (N: nontendon-drivable)",
                 fontsize=10)  # fmt: skip
    fig.tight_layout(rect=(0, key / height, 1, 1 - 0.15 / height))  # the suptitle clear of the first row's titles
    return fig


def coincident_groups(series: list[tuple[str, np.ndarray]]) -> list[tuple[list[str], np.ndarray]]:
    """Group curves that are the same (equal within 1e-9 at every point), in order of
    first appearance: a figure draws each group once and names every member in its
    legend entry, so that no listed curve hides behind another."""
    groups: list[tuple[list[str], np.ndarray]] = []
    for label, values in series:
        values = np.asarray(values, dtype=float)
        for names, shared in groups:
            if shared.shape == values.shape and np.allclose(shared, values, rtol=0.0, atol=1e-9):
                names.append(label)
                break
        else:
            groups.append(([label], values))
    return groups


def figure_gripper_tensions(rows_by_design: dict) -> Figure:
    """Active tendon tensions holding a common bend α, for the three gripper designs.
    Curves that coincide are drawn once, their legend entry naming each of them."""
    fig, ax = subplots(figsize=(6.4, 4.0))
    styles = {"a": ("#c0392b", "-"), "b": ("#2980b9", "--"), "c": ("#27ae60", ":")}
    series, alpha = [], None
    for name, rows in rows_by_design.items():
        alpha = [r["alpha_deg"] for r in rows]
        tensions = np.array([r["active_n"] for r in rows])
        series += [((name, k), tensions[:, k]) for k in range(tensions.shape[1])]
    markers = ("o", "s", "^", "D", "v", "x")
    for number, (members, values) in enumerate(coincident_groups(series)):
        colour, style = styles.get(members[0][0], ("k", "-")) if len(members) == 1 else ("0.3", "-")
        label = ", ".join(f"({name}) tendon {k + 1}" for name, k in members)
        ax.plot(alpha, values, style, color=colour, lw=1.6, marker=markers[number % len(markers)], ms=4,
                label=label if len(members) == 1 else f"{label} (the same)")  # fmt: skip
    ax.set_xlabel("common bend α [deg]")
    ax.set_ylabel("active tendon tension [N]")
    ax.grid(alpha=0.3)
    handles = ax.get_legend_handles_labels()
    fig.legend(*handles, fontsize=9, loc="lower center", frameon=False)
    fig.tight_layout(rect=(0, 0.2 * len(handles[0]) / fig.get_figheight(), 1, 1))
    return fig


FINGER_STYLES = {"a": "#c0392b", "b": "#2980b9", "c": "#27ae60"}


#: Colour and line style of each tendon in :func:`figure_finger_grasp`, the same in every
#: panel: no two tendons share either, so that a curve is told by its legend entry alone.
TENDON_STYLES = {
    "active 1": ("#000000", "-"),
    "active 2": ("#e67e22", "-."),
    "passive 1": ("#1f77b4", "--"),
    "passive 2": ("#9467bd", ":"),
    "passive 3": ("#8c564b", (0, (6, 2, 1, 2, 1, 2))),
    "passive 4": ("#17becf", (0, (1, 1))),
}


def _tendon_style(label: str) -> tuple:
    """The (colour, line style) of a tendon named as :func:`figure_finger_grasp` names it
    (``"active 1"``, ``"passive 3"``, ...): :data:`TENDON_STYLES`, grey and solid for one beyond them."""
    return TENDON_STYLES.get(label, ("0.5", "-"))


def _draw_phalanges(ax, chain, thickness: float, colour) -> None:
    """Phalanges as outlined boxes between consecutive joints (chain in mm)."""
    for start, end in zip(chain[:-1], chain[1:]):
        if np.allclose(start, end):
            continue
        normal = np.array([-(end - start)[1], (end - start)[0]]) / np.linalg.norm(end - start) * thickness * 5e2
        ax.add_patch(Polygon([start + normal, end + normal, end - normal, start - normal], closed=True, fc="none",
                             ec=colour, lw=1.0))  # fmt: skip


def _grasp_limits(runs: dict, cylinder, thickness: float) -> tuple[tuple[float, float], tuple[float, float]]:
    """x and y limits (mm) that hold every recorded phalanx of every run and the cylinder."""
    points = np.vstack([np.asarray(run.chain, dtype=float).reshape(-1, 2) for run in runs.values()]) * 1e3
    centre, radius = np.array([cylinder.x, cylinder.y]) * 1e3, cylinder.radius * 1e3
    low = np.minimum(points.min(axis=0), centre - radius) - thickness * 1e3 - 3.0
    high = np.maximum(points.max(axis=0), centre + radius) + thickness * 1e3 + 3.0
    return (float(low[0]), float(high[0])), (float(low[1]), float(high[1]))


#: The most frames of an animation (at 100 ms a frame, two minutes).
MAX_FRAMES = 1200


def _check_grasp(runs, cylinder, thickness) -> float:
    """Refuse runs that are not a non-empty dict of recorded runs (with their ``time``,
    ``chain``, ``active`` and ``passive``), a cylinder without ``x``, ``y`` and ``radius``,
    or a thickness outside a Body's [1 mm, 1 m] (:data:`repro.ozawa.fingers.scene.MIN_SIZE`,
    ``MAX_SIZE``); return the thickness."""
    fields = ("time", "chain", "active", "passive")
    if not isinstance(runs, dict) or not runs or not all(all(hasattr(r, f) for f in fields) for r in runs.values()):
        raise InvalidInputError(f"runs must be a non-empty dict of recorded runs (name → Run), got {describe(runs)}")
    if not all(hasattr(cylinder, f) for f in ("x", "y", "radius")):
        raise InvalidInputError(f"cylinder must be a Cylinder, got {describe(cylinder)}")
    return as_bounded(thickness, "thickness", 1e-3, 1.0, " m")


def grasp_gif(runs: dict, cylinder, path, thickness: float = 0.010, until: float = 0.45, every: float = 0.01) -> None:
    """Write an animation of the grippers closing on the cylinder (side by side) as a GIF,
    730 px wide, each panel holding every phalanx of the whole run and the cylinder."""
    thickness = _check_grasp(runs, cylinder, thickness)
    path = as_path(path, "path")
    until = as_bounded(until, "until", 0.0, 60.0, " s")
    every = as_bounded(every, "every", 0.0, 60.0, " s", low_open=True)
    if until / every > MAX_FRAMES:
        raise InvalidInputError(f"until / every gives {until / every:.0f} frames, more than {MAX_FRAMES}")
    images = []
    first = next(iter(runs.values()))
    (x0, x1), (y0, y1) = _grasp_limits(runs, cylinder, thickness)
    for moment in np.arange(0.0, until + 1e-9, every):
        fig, axes = subplots(1, len(runs), figsize=(TEXT_WIDTH_IN, 2.7), dpi=100, squeeze=False)
        for ax, (name, run) in zip(axes[0], runs.items()):
            index = int(np.argmin(np.abs(np.asarray(run.time) - moment)))
            ax.add_patch(Circle((cylinder.x * 1e3, cylinder.y * 1e3), cylinder.radius * 1e3, fc="0.85", ec="0.4"))
            _draw_phalanges(ax, np.asarray(run.chain[index]) * 1e3, thickness, LINK_COLOUR)
            ax.set_xlim(x0, x1)
            ax.set_ylim(y0, y1)
            ax.set_aspect("equal")
            ax.set_title(f"({name}) flexor {run.active[index][-1]:.1f} N", fontsize=9)
            ax.set_xlabel("x [mm]", fontsize=9)
            ax.tick_params(labelsize=9)
        axes[0, 0].set_ylabel("y [mm]", fontsize=9)
        fig.suptitle(f"t = {first.time[index] * 1e3:.0f} ms", fontsize=10)
        fig.tight_layout()
        images.append(gif_frame(fig))
    save_gif(images, path, 100)


def figure_finger_grasp(runs: dict, cylinder, snapshots=(0.0, 0.1, 0.2, 0.3, 1.0), thickness: float = 0.010) -> Figure:
    """The grippers closing on a cylinder in PyBullet: the phalanges (``thickness`` m
    thick) at a few times (top row, x–y plane in mm, lighter = earlier) and the
    tendon tensions over time (bottom row, each tendon in its own colour and line style,
    :data:`TENDON_STYLES`; tensions that stay the same are drawn once, their legend
    entry naming each, :func:`coincident_groups`)."""
    thickness = _check_grasp(runs, cylinder, thickness)
    as_array(snapshots, (None,), "snapshots", 60.0, " s", low=0.0)
    fig, axes = subplots(2, len(runs), figsize=(TEXT_WIDTH_IN, 6.0), squeeze=False, sharey="row")
    (x0, x1), (y0, y1) = _grasp_limits(runs, cylinder, thickness)
    for column, (name, run) in enumerate(runs.items()):
        ax = axes[0, column]
        ax.add_patch(Circle((cylinder.x * 1e3, cylinder.y * 1e3), cylinder.radius * 1e3, fc="0.85", ec="0.4"))
        times = np.asarray(run.time)
        for shade, moment in zip(np.linspace(0.8, 0.0, len(snapshots)), snapshots):
            chain = np.asarray(run.chain[int(np.argmin(np.abs(times - moment)))]) * 1e3
            _draw_phalanges(ax, chain, thickness, str(shade))
            ax.plot(chain[:, 0], chain[:, 1], "o", color=str(shade), ms=3, label=f"{moment:.1f} s")
        ax.set_aspect("equal")
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_title(f"design ({name})", fontsize=10)
        ax.set_xlabel("x [mm]", fontsize=9)
        ax.tick_params(labelsize=9)
        ax = axes[1, column]
        active, passive = np.asarray(run.active), np.asarray(run.passive)
        series = [(f"active {k + 1}", active[:, k]) for k in range(active.shape[1])]
        series += [(f"passive {k + 1}", passive[:, k]) for k in range(passive.shape[1] if passive.ndim == 2 else 0)]
        for members, values in coincident_groups(series):
            colour, style = _tendon_style(members[0])
            ax.plot(times, values, color=colour, ls=style, lw=1.6, label=", ".join(members))
        ax.set_xlabel("time [s]", fontsize=9)
        ax.tick_params(labelsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=9, loc="best")
    axes[0, 0].set_ylabel("y [mm]", fontsize=9)
    fig.legend(*axes[0, 0].get_legend_handles_labels(), fontsize=9, loc="upper center", ncol=len(snapshots), frameon=False,
               title="phalanges at", title_fontsize=9)  # fmt: skip
    axes[1, 0].set_ylabel("tension [N]", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.55 / fig.get_figheight()))
    return fig


def figure_index_fingertip(rows) -> Figure:
    """Fig. 9 (b → c): MP, PIP and DIP against a fingertip force, quasi-static (lines)
    and PyBullet (markers)."""
    fig, ax = subplots(figsize=(6.4, 4.0))
    force = [r["force_n"] for r in rows]
    for joint, colour in (("mp", "#7f8c8d"), ("pip", "#c0392b"), ("dip", "#2980b9")):
        ax.plot(force, [r[f"{joint}_qs_deg"] for r in rows], "-", color=colour, label=f"{joint.upper()}, quasi-static")
        simulated = [r[f"{joint}_sim_deg"] for r in rows]
        ax.plot(force, simulated, "o", color=colour, ms=5, mfc="none", label=f"{joint.upper()}, PyBullet")
    ax.set_xlabel("fingertip force against flexion [N]")
    ax.set_ylabel("joint angle [deg]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9, ncol=2)
    fig.tight_layout()
    return fig
