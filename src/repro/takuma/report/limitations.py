"""The figure of Takuma §5's two limitations tested: how far the measured toe forces of
Tables 2–3 stay from the wire over pulleys of radius r with friction μ
(:func:`repro.takuma.studies.limitations_fit`)."""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from repro.common.errors import InvalidInputError
from repro.common.plotting import TEXT_WIDTH_IN
from repro.common.validate import describe

#: What a fit of :func:`repro.takuma.studies.limitations_fit` must hold to be drawn.
FIT_KEYS = {"statics", "sliding", "grid", "radius_m", "friction", "rms_n", "rows"}

#: How each sliding direction is named in the figure.
SLIDING_NAMES = {"pull": "sliding towards the actuator", "release": "sliding towards the foot"}


def _check_fits(fits) -> list[dict]:
    if isinstance(fits, dict) or not isinstance(fits, (list, tuple)) or not 1 <= len(fits) <= 3:
        raise InvalidInputError(f"fits must be a list of one to three results of limitations_fit, got {describe(fits)}")
    for fit in fits:
        if not isinstance(fit, dict) or not FIT_KEYS <= set(fit):
            raise InvalidInputError(f"fits must hold results of limitations_fit (dicts with {sorted(FIT_KEYS)}), "
                                    f"got {describe(fit)}")  # fmt: skip
    return list(fits)


def figure_limitations(fits) -> Figure:
    """Top: the RMS gap (N) between predicted and measured toe forces over the pulley
    radius r and the friction μ, one panel per fit (its best marked with a star, the
    paper's pins, r = μ = 0, with a circle).  Bottom: predicted against measured force of
    every printed routing, Fy and Table 3's Fx, on pins and at each fit's best."""
    fits = _check_fits(fits)
    fig = Figure(figsize=(TEXT_WIDTH_IN, 7.6), layout="constrained")
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(2, len(fits), height_ratios=(1.0, 1.1))
    top = [fig.add_subplot(grid[0, 0])]
    top += [fig.add_subplot(grid[0, k], sharey=top[0]) for k in range(1, len(fits))]
    bottom = fig.add_subplot(grid[1, :])
    highest = max(float(fit["grid"].rms_n.max()) for fit in fits)
    for index, (ax, fit) in enumerate(zip(top, fits)):
        frame = fit["grid"]
        radii, frictions = np.unique(frame.radius_m), np.unique(frame.friction)
        values = frame.pivot(index="friction", columns="radius_m", values="rms_n").reindex(index=frictions, columns=radii)
        mesh = ax.pcolormesh(radii * 1e3, frictions, values.to_numpy(), shading="nearest", cmap="viridis", vmin=0.0,
                             vmax=highest)  # fmt: skip
        ax.plot(0.0, 0.0, "o", mfc="none", mec="w", ms=9, mew=1.5)
        ax.plot(fit["radius_m"] * 1e3, fit["friction"], "*", color="#e74c3c", ms=14, mec="w")
        ax.set_xlabel("pulley radius r [mm]")
        ax.set_title(f"({'abc'[index]}) {fit['statics']} statics,\n{SLIDING_NAMES[fit['sliding']]}", fontsize=10)
    top[0].set_ylabel("friction coefficient μ [–]")
    fig.colorbar(mesh, ax=top, label="RMS predicted − measured [N]", shrink=0.9)
    measured_fy = fits[0]["rows"].measured_fy_n.to_numpy()
    measured_fx = fits[0]["rows"].measured_fx_n.to_numpy()
    printed_fx = ~np.isnan(measured_fx)
    series = [("pins, r = μ = 0", fits[0]["rows"], "pins", "k")]
    colours = ("#e74c3c", "#2980b9", "#27ae60")
    for fit, colour in zip(fits, colours):
        label = f"r = {fit['radius_m'] * 1e3:.1f} mm, μ = {fit['friction']:.2f}, {SLIDING_NAMES[fit['sliding']]}"
        series.append((label, fit["rows"], "fitted", colour))
    handles = []
    for label, rows, kind, colour in series:
        fy, fx = rows[f"{kind}_fy_n"].to_numpy(), rows[f"{kind}_fx_n"].to_numpy()
        # Fy as the toe's push, Fx in Table 3's reading (−1 × the toe's push), both as measured.
        bottom.plot(measured_fy, fy, "o", color=colour, mfc="none", ms=7)
        bottom.plot(measured_fx[printed_fx], -fx[printed_fx], "^", color=colour, ms=6)
        handles.append(Line2D([], [], color=colour, marker="s", ls="none", label=label))
    handles += [Line2D([], [], color="0.4", marker="o", mfc="none", ls="none", label="Fy (Tables 2–3)"),
                Line2D([], [], color="0.4", marker="^", ls="none", label="Fx (Table 3's reading)")]  # fmt: skip
    span = np.array([min(measured_fy.min(), -9.0), 1.0])
    bottom.plot(span, span, "-", color="0.6", lw=1.0, zorder=0)
    bottom.set_xlabel("measured force (Tables 2–3) [N]")
    bottom.set_ylabel("predicted force [N]")
    bottom.set_title(f"({'abc'[len(fits)]}) predicted against measured, every printed routing", fontsize=10)
    bottom.grid(alpha=0.3)
    bottom.legend(handles=handles, fontsize=9, loc="upper left", frameon=False)
    return fig
