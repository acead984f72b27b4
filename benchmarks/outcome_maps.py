"""Wall time of the outcome maps over the knee and over the hip pulley, 41 × 41 positions
each, computed through the cached sweep on the default local pool.

Run with ``make bench`` (or ``.venv/bin/python benchmarks/outcome_maps.py``); prints
JSON and writes ``benchmarks/results/outcome_maps.json``.  The maps go into the
sweep cache (``.cache/sweeps/``), where the book's call with the same grid finds
them; the count of positions already cached before the run is recorded, so a
warm run is not mistaken for a cold one.  Each map is then asked for a second
time, which the cache serves.
"""

from __future__ import annotations

import json
import os
import time

from repro.common import sweep
from repro.takuma import studies as experiments

COUNT = 41
HALF_WIDTH = 0.035


def cached_before(pulley: str) -> int:
    """How many of the map's jumps the cache holds already."""
    tasks = experiments.outcome_map_tasks(pulley=pulley, half_width=HALF_WIDTH, count=COUNT)
    keys = [sweep.task_key("repro.takuma.studies.jump_task", task) for task in tasks]
    return sum((sweep.CACHE_DIR / f"{key}.json").exists() for key in keys)


def main() -> dict:
    maps = {}
    for pulley in experiments.PULLEYS:
        before = cached_before(pulley)
        start = time.perf_counter()
        frame = experiments.outcome_map(pulley=pulley, half_width=HALF_WIDTH, count=COUNT, progress=False)
        cold = time.perf_counter() - start
        start = time.perf_counter()
        again = experiments.outcome_map(pulley=pulley, half_width=HALF_WIDTH, count=COUNT, progress=False)
        warm = time.perf_counter() - start
        vertical = frame.push_angle_deg.abs() <= experiments.VERTICAL_TOLERANCE_DEG
        maps[pulley] = {
            "positions": len(frame),
            "grid": f"{COUNT} x {COUNT}, ±{HALF_WIDTH * 1e3:g} mm around the designed {pulley} pulley",
            "cached_before": before,
            "wall_s": cold,
            "jumps_per_s": (len(frame) - before) / cold,
            "cached_wall_s": warm,
            "cache_reproduces": again.equals(frame),
            "lifted_off": int(frame.lifted_off.sum()),
            "vertical_push": int(vertical.sum()),
            "load_average_1min": os.getloadavg()[0],
        }
        print(json.dumps({pulley: maps[pulley]}), flush=True)
    return {"cores": os.cpu_count(), "wire": experiments.SWEEP_WIRE, "maps": maps}


if __name__ == "__main__":
    from report import markdown_table, write

    result = main()
    print(json.dumps(result, indent=2))
    write(
        "outcome_maps",
        result,
        {f"{pulley} pulley, {COUNT} × {COUNT}": result["maps"][pulley]["wall_s"] for pulley in result["maps"]},
        "wall time [s], two cores",
        "Outcome maps through the sweep (cold cache)",
    )
    markdown_table(
        "outcome_maps",
        ["pulley moved", "positions", "wall time [s]", "jumps per s", "served from the cache [s]", "lifted off",
         f"push within {experiments.VERTICAL_TOLERANCE_DEG:g}° of vertical"],
        [
            [pulley, m["positions"], f"{m['wall_s']:.0f}", f"{m['jumps_per_s']:.1f}", f"{m['cached_wall_s']:.1f}",
             m["lifted_off"], m["vertical_push"]]
            for pulley, m in result["maps"].items()
        ],
    )  # fmt: skip
