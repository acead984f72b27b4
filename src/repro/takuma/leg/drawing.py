"""Drawings of a routing of :mod:`repro.takuma.leg.construction` on an N-joint chain."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from repro.common.errors import InvalidInputError
from repro.common.plotting import FORCE_COLOUR, LINK_COLOUR, WIRE_COLOUR, subplots
from repro.common.validate import as_count, describe
from repro.takuma.leg.chain import ChainDesign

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
