"""Speed of the atlas against the plain one-LP-per-labelled-matrix baseline, in the same run.

Run with ``make bench``; prints JSON.  The baseline (:func:`repro.ozawa.tdm.atlas.brute_force`)
classifies every labelled matrix with a linear programme and every split with a
rank; it is timed on N = 2, L = 4, where it finishes, and the atlas is timed on
the same size and on the whole range N ≤ 3, L ≤ 2N.
"""

from __future__ import annotations

import json
import time

from repro.ozawa.tdm.atlas import atlas, brute_force, count


def timed(function, *args):
    start = time.perf_counter()
    result = function(*args)
    return result, time.perf_counter() - start


def main() -> dict:
    size = (2, 4)
    baseline, baseline_seconds = timed(brute_force, *size)
    fast, fast_seconds = timed(count, *size)
    assert fast == baseline
    pairs = sum(baseline["all"].values())
    rows, atlas_seconds = timed(atlas, 3)
    total_pairs = sum(sum(r["counts"].values()) for r in rows if r["universe"] == "all")
    return {
        "baseline_size": {"joints": size[0], "tendons": size[1]},
        "baseline_seconds": baseline_seconds,
        "baseline_pairs_per_second": pairs / baseline_seconds,
        "atlas_same_size_seconds": fast_seconds,
        "atlas_same_size_pairs_per_second": pairs / fast_seconds,
        "speed_up_same_size": baseline_seconds / fast_seconds,
        "whole_atlas_seconds": atlas_seconds,
        "whole_atlas_pairs": total_pairs,
        "whole_atlas_pairs_per_second": total_pairs / atlas_seconds,
        "goal_whole_atlas_seconds_at_most": 30,
    }


if __name__ == "__main__":
    from report import write

    result = main()
    print(json.dumps(result, indent=2))
    write(
        "atlas_speed",
        result,
        {
            "baseline, N=2 L=4 [s]": result["baseline_seconds"],
            "atlas, N=2 L=4 [s]": result["atlas_same_size_seconds"],
            "whole atlas, N≤3 L≤2N [s]": result["whole_atlas_seconds"],
        },
        "wall time [s]",
        "Atlas against one LP per labelled matrix (goal: whole atlas < 30 s)",
        goal=30,
    )
