"""Write a benchmark's figures to ``benchmarks/results/`` (JSON and a bar chart)."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"


def write(name: str, payload: dict, bars: dict[str, float], unit: str, title: str, goal: float | None = None) -> None:
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / f"{name}.json").write_text(json.dumps(payload, indent=2) + "\n")
    fig, ax = plt.subplots(figsize=(6.5, 0.6 + 0.45 * len(bars)))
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
    fig.tight_layout()
    fig.savefig(RESULTS / f"{name}.png", dpi=110, metadata={"Software": None})
    plt.close(fig)
