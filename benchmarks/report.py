"""Write a benchmark's figures to ``benchmarks/results/``: its JSON and its charts,
each chart one quantity on one axis."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"


def write(name: str, payload: dict, bars: dict[str, float], unit: str, title: str, goal: float | None = None) -> None:
    """``payload`` as ``name.json`` and ``bars`` as the bar chart ``name.png``."""
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / f"{name}.json").write_text(json.dumps(payload, indent=2) + "\n")
    bar_chart(name, bars, unit, title, goal)


def _save(fig, name: str) -> None:
    fig.tight_layout()
    fig.savefig(RESULTS / f"{name}.png", dpi=110, metadata={"Software": None})
    plt.close(fig)


def bar_chart(name: str, bars: dict[str, float], unit: str, title: str, goal: float | None = None) -> None:
    """Horizontal bars of one quantity (``unit``), with the goal as a dashed line."""
    fig, ax = plt.subplots(figsize=(6.5, 0.9 + 0.45 * len(bars)))
    labels = list(bars)
    ax.barh(labels, [bars[k] for k in labels], color="#2980b9")
    for index, key in enumerate(labels):
        ax.text(bars[key], index, f" {bars[key]:.3g}", va="center", fontsize=8)
    if goal is not None:
        ax.axvline(goal, color="#c0392b", ls="--", lw=1, label=f"goal {goal:g}")
        ax.legend(fontsize=8)
    ax.set_xlabel(unit)
    ax.set_title(title, fontsize=10)
    ax.invert_yaxis()
    _save(fig, name)


def speed_up_chart(name: str, rows: list[dict], goal: float | None = None) -> None:
    """Speed-up over the serial sweep (one axis) against the sweep's size: wall clock
    for the forced local pool, the default choice and a local Dask cluster, and the
    pool's CPU-time bound."""
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    jumps = [row["jumps"] for row in rows]
    ax.plot(jumps, [row["pool_speed_up"] for row in rows], "o-", color="#2980b9", label="local pool, 2 processes")
    ax.plot(jumps, [row["default_speed_up"] for row in rows], "s--", color="#27ae60", label="default (serial when small)")
    ax.plot(jumps, [row["dask_speed_up"] for row in rows], "D-.", color="#d35400", label="local Dask cluster, 2 workers")
    ax.plot(
        jumps, [row["pool_cpu_bound_speed_up"] for row in rows], "^:", color="#8e44ad",
        label="local pool, CPU-time bound on two idle cores",
    )  # fmt: skip
    ax.axhline(1.0, color="grey", lw=0.8)
    if goal is not None:
        ax.axhline(goal, color="#c0392b", ls="--", lw=1, label=f"goal {goal:g} from 400 jumps")
    ax.set_xscale("log")
    ax.set_xticks(jumps, [str(j) for j in jumps])
    ax.minorticks_off()
    ax.set_xlabel("jumps in the sweep")
    ax.set_ylabel("speed-up over the serial sweep")
    ax.legend(fontsize=8)
    ax.set_title("Sweep speed-up on this 2-core machine against the sweep's size", fontsize=10)
    _save(fig, name)


def markdown_table(name: str, headers: list[str], rows: list[list]) -> None:
    """``rows`` under ``headers`` as the Markdown table ``name.md``, which the book's
    benchmarks page includes (numbers formatted here, never typed there)."""
    RESULTS.mkdir(exist_ok=True)
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join(" --- " for _ in headers) + "|"]
    lines += ["| " + " | ".join(str(cell) for cell in row) + " |" for row in rows]
    (RESULTS / f"{name}.md").write_text("\n".join(lines) + "\n")
