"""The figures of the chapter *Where the paper contradicts itself*: the force-plate
set-ups of :mod:`repro.takuma.sim.rig` read over time and scored over the printed
routings, and the knee's travel of Fig. 7 under the unstated properties
(:mod:`repro.takuma.sim.knee_travel`)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from repro.common.errors import InvalidInputError
from repro.common.plotting import subplots
from repro.common.validate import as_bounded, describe
from repro.takuma.sim.knee_travel import HORIZONTAL_DEG, KNEE_PATH_TOLERANCE, VERTICAL_DEG

#: The references drawn across the traces, each with its colour.
REFERENCES = {"Takuma Eq. (2)": "k", "wire statics": "grey", "measured": "tab:red"}
#: The routings of Fig. 7, in the order of the panels.
KNEE_ROUTINGS = ("designed", "not designed")
#: The lowest tared Fy (N) the traces' axes show; a reading below it is named in words.
TRACE_FLOOR_N = -10.0
_TRACE_STYLES = ["-", "--", "-.", ":", (0, (5, 1, 1, 1))]


def _frame(value, name: str, columns) -> pd.DataFrame:
    if not isinstance(value, pd.DataFrame) or value.empty or not set(columns) <= set(value.columns):
        raise InvalidInputError(f"{name} must be a non-empty DataFrame with the columns {sorted(columns)}, "
                                f"got {describe(value)}")  # fmt: skip
    return value


def _traces(traces) -> dict:
    if not isinstance(traces, dict) or not 1 <= len(traces) <= len(_TRACE_STYLES):
        raise InvalidInputError(f"traces must be a dict of one to {len(_TRACE_STYLES)} set-ups' (times, push), "
                                f"got {describe(traces)}")  # fmt: skip
    checked = {}
    for name, pair in traces.items():
        try:
            times, push = (np.asarray(a, dtype=float) for a in pair)
        except (TypeError, ValueError):
            raise InvalidInputError(f"traces[{name!r}] must be a pair (times, push), got {describe(pair)}") from None
        if times.ndim != 1 or push.shape != (len(times), 2) or not (times > 0).any():
            raise InvalidInputError(f"traces[{name!r}] must be times (n,) with some after zero and push (n, 2), got "
                                    f"shapes {times.shape} and {push.shape}")  # fmt: skip
        checked[str(name)] = (times, push)
    return checked


def figure_rig_traces(traces, scores, references, near_n) -> Figure:
    """Left: the tared Fy (N) each force-plate set-up reads over time (s, log scale)
    for one routing, against ``references`` (a mapping of the names of
    :data:`REFERENCES` to forces, N).  Right: each set-up's RMS (N) of the steady Fy
    over the printed routings against Takuma Eq. (2) and against the measurements,
    with ``near_n`` (N), the closeness the text calls near, marked.

    ``traces`` maps a set-up's name to the ``(times, push)`` of
    :func:`repro.takuma.sim.rig.rig_trace`; ``scores`` is
    :func:`repro.takuma.sim.rig.setup_scores`."""
    traces = _traces(traces)
    scores = _frame(scores, "scores", ("setup", "rms_vs_eq2_n", "rms_vs_measured_n"))
    if not isinstance(references, dict) or set(references) != set(REFERENCES):
        raise InvalidInputError(f"references must map {sorted(REFERENCES)} to forces, got {describe(references)}")
    levels = {name: as_bounded(references[name], f"references[{name!r}]", -1e3, 1e3, " N") for name in REFERENCES}
    near_n = as_bounded(near_n, "near_n", 0.0, 1e3, " N", low_open=True)
    fig, (ax_trace, ax_bar) = subplots(1, 2, figsize=(12, 4.4))
    for (name, (times, push)), style in zip(traces.items(), _TRACE_STYLES):
        keep = times > 0
        ax_trace.plot(times[keep], push[keep, 1], linestyle=style, label=name)
    for label, colour in REFERENCES.items():
        value = levels[label]
        ax_trace.axhline(value, color=colour, linewidth=0.8, linestyle=(0, (2, 2)))
        ax_trace.annotate(label, (1.0, value), ha="right", va="top" if label == "measured" else "bottom", fontsize=8,
                          color=colour)  # fmt: skip
    ax_trace.set_xscale("log")
    ax_trace.set_ylim(TRACE_FLOOR_N, 3)
    # A caught leg's reading leaves these axes; say where it goes rather than squash the others.
    lowest = {name: float(push[times > 0, 1].min()) for name, (times, push) in traces.items()}
    off_axes = [(name, low) for name, low in lowest.items() if low < TRACE_FLOOR_N]
    for k, (name, low) in enumerate(off_axes):
        ax_trace.annotate(f"{name}: down to {low:.0f} N, below the axes", (0.02, 0.94 - 0.05 * k),
                          xycoords="axes fraction", fontsize=7)  # fmt: skip
    ax_trace.set_xlabel("time after the air is supplied [s] (log scale)")
    ax_trace.set_ylabel("Fy the toe exerts on the scale, tared [N]")
    ax_trace.set_title("Table 2, row 2 (the successful jump's routing)")
    ax_trace.legend(fontsize=7, loc="lower left")
    order = np.arange(len(scores))
    ax_bar.barh(order - 0.2, scores.rms_vs_eq2_n, height=0.4, label="against Takuma Eq. (2)")
    ax_bar.barh(order + 0.2, scores.rms_vs_measured_n, height=0.4, label="against the measured Fy")
    ax_bar.axvline(near_n, color="k", linewidth=1)
    ax_bar.annotate("'near'", (near_n, -0.9), fontsize=8)
    ax_bar.set_yticks(order, scores.setup, fontsize=8)
    ax_bar.invert_yaxis()
    ax_bar.set_xlabel("RMS of the steady Fy over the eight routings [N]")
    ax_bar.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    return fig


def figure_knee_travel(printed_mm, baseline, grid, one_at_a_time) -> Figure:
    """The knee's travel from firing to lift-off (mm) and its direction from vertical
    (deg, + towards the toe), one panel per routing of Fig. 7: the book's robot, the
    one-at-a-time variations, the grid of robots, and Fig. 7 as read (the printed
    travel within ``KNEE_PATH_TOLERANCE``, upward within ``VERTICAL_DEG`` for the
    designed routing, sideways beyond ``HORIZONTAL_DEG`` for the other, the bounds of
    :mod:`repro.takuma.sim.knee_travel`).

    ``printed_mm`` maps each of :data:`KNEE_ROUTINGS` to its printed travel (mm);
    ``baseline`` maps each to the book's robot's ``(travel_mm, direction_deg)``;
    ``grid`` and ``one_at_a_time`` are
    :func:`repro.takuma.sim.knee_travel.knee_matches` of the sweep and of the
    variations."""
    if not isinstance(printed_mm, dict) or set(printed_mm) != set(KNEE_ROUTINGS):
        raise InvalidInputError(f"printed_mm must map {list(KNEE_ROUTINGS)} to travels in mm, got {describe(printed_mm)}")
    printed = {n: as_bounded(printed_mm[n], f"printed_mm[{n!r}]", 0.0, 500.0, " mm", low_open=True) for n in KNEE_ROUTINGS}
    if not isinstance(baseline, dict) or set(baseline) != set(KNEE_ROUTINGS):
        raise InvalidInputError(f"baseline must map {list(KNEE_ROUTINGS)} to (travel_mm, direction_deg), "
                                f"got {describe(baseline)}")  # fmt: skip
    points = {}
    for name in KNEE_ROUTINGS:
        pair = baseline[name]
        if not isinstance(pair, (tuple, list)) or len(pair) != 2:
            raise InvalidInputError(f"baseline[{name!r}] must be a pair (travel_mm, direction_deg), got {describe(pair)}")
        points[name] = (as_bounded(pair[0], f"baseline[{name!r}] travel", 0.0, 500.0, " mm"),
                        as_bounded(pair[1], f"baseline[{name!r}] direction", -180.0, 180.0, " deg"))  # fmt: skip
    columns = ("routing", "knee_path_mm", "knee_path_angle_deg")
    grid = _frame(grid, "grid", (*columns, "reach_angle_deg"))
    one_at_a_time = _frame(one_at_a_time, "one_at_a_time", columns)
    fig, axes = subplots(1, 2, figsize=(12, 4.6))
    targets = {"designed": (-VERTICAL_DEG, VERTICAL_DEG), "not designed": (HORIZONTAL_DEG, 180.0 - HORIZONTAL_DEG)}
    for ax, name in zip(axes, KNEE_ROUTINGS):
        low, high = targets[name]
        ax.add_patch(Rectangle((printed[name] * (1 - KNEE_PATH_TOLERANCE), low), 2 * KNEE_PATH_TOLERANCE * printed[name],
                               high - low, color="tab:green", alpha=0.2, label="Fig. 7 as read (travel and direction)"))
        g = grid[grid.routing == name]
        ax.scatter(g.knee_path_mm, g.knee_path_angle_deg, s=8, color="0.6", label="grid of robots, to lift-off")
        ax.scatter(g.knee_path_mm * 0 + printed[name], g.reach_angle_deg, s=8, marker="_", color="tab:blue",
                   label="grid, direction when the knee has moved the printed distance")  # fmt: skip
        o = one_at_a_time[one_at_a_time.routing == name]
        ax.scatter(o.knee_path_mm, o.knee_path_angle_deg, s=18, facecolor="none", edgecolor="tab:orange",
                   label="one at a time, to lift-off")  # fmt: skip
        travel, direction = points[name]
        ax.scatter([travel], [direction], marker="*", s=160, color="k", label="book's robot")
        ax.set_xlim(0, 50)
        ax.set_ylim(-45, 180)
        ax.set_xlabel("knee travel from firing to lift-off [mm]")
        ax.set_ylabel("direction of the travel from vertical [deg] (+ towards the toe)")
        ax.set_title(f"{name} routing (Fig. 7: {printed[name]:.1f} mm)")
    axes[0].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return fig
