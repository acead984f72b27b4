"""The figure of the engines chapter: each routing's jump in PyBullet and in MuJoCo,
drawn on one panel (:func:`figure_engine_jumps`)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from repro.common.errors import InvalidInputError
from repro.common.plotting import TEXT_WIDTH_IN, subplots
from repro.common.validate import as_bounded, describe
from repro.takuma.engines import ENGINES, TOLERANCES

#: Colour and line of each engine.
STYLES = {"PyBullet": {"color": "#2c3e50", "ls": "-"}, "MuJoCo": {"color": "#c0392b", "ls": "--"}}

#: Length (mm) of the arrow drawn along each run's push direction.
PUSH_ARROW_MM = 40.0


def _until_apex(trajectory) -> np.ndarray:
    """The centre of mass (mm) from firing to its highest point, relative to where it was at firing."""
    com = np.asarray(trajectory.com, dtype=float) * 1e3
    if com.ndim != 2 or len(com) < 2 or not np.isfinite(com).all():
        raise InvalidInputError("a run's trajectory needs a finite centre of mass at two steps or more")
    apex = int(np.argmax(com[:, 1]))
    return com[: apex + 1] - com[0]


def figure_engine_jumps(frame: pd.DataFrame, engines=ENGINES, vertical_deg: float = TOLERANCES.vertical_deg) -> Figure:
    """One panel per routing of ``frame`` (a table of :func:`repro.takuma.engines.jump_frame`
    holding runs ``engines``): the path of the whole-body centre of mass from firing to
    its apex in each engine (mm, from where it stood at firing), a dot at lift-off and
    an arrow along the push direction (the ground-reaction impulse up to lift-off), so
    that the engines' verdicts (vertical or not, which way) are read side by side; the
    grey wedge is the band of vertical pushes, ``vertical_deg`` either side."""
    vertical_deg = as_bounded(vertical_deg, "vertical_deg", 0.0, 45.0, " deg", low_open=True)
    if not isinstance(frame, pd.DataFrame) or not {"routing", "engine", "_result", "_trajectory"} <= set(frame.columns):
        raise InvalidInputError(f"frame must be a table of repro.takuma.engines.jump_frame, got {describe(frame)}")
    listed = isinstance(engines, (list, tuple))
    unknown = [e for e in engines if e not in STYLES or e not in set(frame.engine)] if listed else engines
    if not listed or not engines or unknown:
        raise InvalidInputError(f"engines must name runs of the frame among {', '.join(STYLES)}, got {describe(engines)}")
    routings = list(dict.fromkeys(frame.routing))
    fig, axes = subplots(1, len(routings), figsize=(TEXT_WIDTH_IN, 4.4), sharex=True, sharey=True, squeeze=False)
    paths = [_until_apex(t) for t in frame["_trajectory"]]
    top = 1.1 * max(max(path[:, 1].max() for path in paths), PUSH_ARROW_MM)
    half = max(max(np.abs(path[:, 0]).max() for path in paths) * 1.15, top / 3)
    for ax, routing in zip(axes[0], routings):
        titles = []
        band = math.tan(math.radians(vertical_deg)) * top
        ax.fill([0.0, -band, band], [0.0, top, top], color="0.9", zorder=0, lw=0)
        for engine in engines:
            rows = frame[(frame.routing == routing) & (frame.engine == engine)]
            if len(rows) != 1:
                raise InvalidInputError(f"frame holds {len(rows)} runs {engine!r} of routing {routing!r}, not one")
            result, trajectory = rows.iloc[0]["_result"], rows.iloc[0]["_trajectory"]
            path, style = _until_apex(trajectory), STYLES[engine]
            ax.plot(path[:, 0], path[:, 1], lw=1.6, label=engine, **style)
            time = np.asarray(trajectory.time)
            liftoff = min(int(np.searchsorted(time, result.liftoff_time_s)), len(path) - 1)
            ax.plot(*path[liftoff], "o", color=style["color"], ms=4)
            angle = math.radians(result.push_angle_deg)
            ax.annotate("", (PUSH_ARROW_MM * math.sin(angle), PUSH_ARROW_MM * math.cos(angle)), (0.0, 0.0),
                        arrowprops={"arrowstyle": "-|>", "color": style["color"], "lw": 1.2, "ls": style["ls"]})  # fmt: skip
            titles.append(f"{engine} {result.push_angle_deg:+.1f}°")
        ax.set_title(f"{routing}\npush: " + "\n".join(titles), fontsize=9)
        ax.set_xlabel("centre of mass x [mm]")
        ax.set_xlim(-half, half)
        ax.set_ylim(-5.0, top)
        ax.set_aspect("equal")
    axes[0][0].set_ylabel("rise of the centre of mass [mm]")
    axes[0][0].legend(loc="upper left", fontsize=9, frameon=False)
    caption = (
        "From firing to the apex, from where the centre of mass stood at firing; dot: lift-off;\n"
        f"arrow: the push direction ({PUSH_ARROW_MM:g} mm long, + towards the toe); grey: within {vertical_deg:g}° of vertical."
    )
    fig.text(0.5, 0.01, caption, ha="center", va="bottom", fontsize=9)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    return fig
