"""Speed of the closed-form design against a numerical optimiser, on the same requests.

Run with ``make bench`` (or ``cd benchmarks && ../.venv/bin/python design_speed.py``);
prints JSON and writes ``results/design_speed.json``.

The requests are the desired forces of the paper's Tables 2 and 3 (read from
``data/``), under both statics, on the monopod's robot file
(:func:`repro.takuma.paper.monopod.monopod_toml`).  For each one:

* ``design``: :func:`repro.takuma.leg.construction.design` with its default free distance
  (the choice of P1 included), without the feasibility checks, which the
  optimiser does not make either; its time is the median of :data:`REPEATS` runs;
* ``SLSQP``: :func:`scipy.optimize.minimize` over the four pulley coordinates
  (Σ0), minimising ``(fx − Fx)² + (fy − Fy)² + (M / l_foot)²`` of the forward
  model of the same statics (the contact moment M counted as the force that makes
  it at the foot's length, so that a routing pressing off the toe is no answer),
  from the designed pulleys each moved 2 cm in a seeded random direction, with
  ``ftol`` :data:`SLSQP_FTOL` (small enough to let it reach 1e-9 N) and at most
  :data:`SLSQP_MAXITER` iterations.

Reported: the ratio of times, and each method's force error ``|(fx, fy) − (Fx, Fy)|``.
"""

from __future__ import annotations

import json
import math
import statistics
import time

import numpy as np
from scipy.optimize import minimize

from repro.takuma.data import load
from repro.takuma.leg.chain import forward_force
from repro.takuma.leg.construction import design
from repro.takuma.leg.robotfile import robot_from_dict
from repro.takuma.paper.monopod import monopod_toml

#: Runs of ``design`` per request (its time is their median).
REPEATS = 30
#: SLSQP's tolerance on the objective (N²).
SLSQP_FTOL = 1e-20
#: SLSQP's iteration limit.
SLSQP_MAXITER = 300
#: Distance (m) of the optimiser's start from the designed pulleys.
START_OFFSET = 0.02
#: The force error (N) both methods are held to.
GOAL_ERROR = 1e-9


def requests() -> list[tuple[float, float]]:
    table2, table3 = load("takuma2020_table2.csv"), load("takuma2020_table3.csv")
    forces = [(0.0, float(fy)) for fy in table2["desired_fy_n"]]
    forces += [(float(fx), float(fy)) for fx, fy in zip(table3["desired_fx_n"], table3["desired_fy_n"])]
    return forces


def main() -> dict:
    import tomllib

    chain = robot_from_dict(tomllib.loads(monopod_toml()), "monopod").chain
    foot = chain.lengths[-1]
    rng = np.random.default_rng(2020)
    rows = []
    for statics in ("paper", "wire"):
        for force in requests():
            times = []
            for _ in range(REPEATS):
                start = time.perf_counter()
                result = design(chain, force, statics=statics, check=False)
                times.append(time.perf_counter() - start)
            wrench = forward_force(chain, result.points, statics)
            design_error = math.hypot(wrench.fx - force[0], wrench.fy - force[1])
            ends = result.points[[0, -1]]

            def objective(x):
                points = np.vstack((ends[0], x.reshape(2, 2), ends[1]))
                w = forward_force(chain, points, statics)
                return (w.fx - force[0]) ** 2 + (w.fy - force[1]) ** 2 + (w.moment / foot) ** 2

            angles = rng.uniform(0, 2 * math.pi, size=2)
            x0 = result.points[1:3].ravel() + START_OFFSET * np.column_stack((np.cos(angles), np.sin(angles))).ravel()
            start = time.perf_counter()
            solution = minimize(objective, x0, method="SLSQP", options={"ftol": SLSQP_FTOL, "maxiter": SLSQP_MAXITER})
            slsqp_seconds = time.perf_counter() - start
            points = np.vstack((ends[0], solution.x.reshape(2, 2), ends[1]))
            w = forward_force(chain, points, statics)
            rows.append(
                {
                    "statics": statics,
                    "fx_n": force[0],
                    "fy_n": force[1],
                    "design_seconds": statistics.median(times),
                    "design_error_n": design_error,
                    "slsqp_seconds": slsqp_seconds,
                    "slsqp_error_n": math.hypot(w.fx - force[0], w.fy - force[1]),
                    "slsqp_moment_nm": w.moment,
                    "slsqp_iterations": int(solution.nit),
                    "speed_up": slsqp_seconds / statistics.median(times),
                }
            )
    design_seconds = statistics.median(row["design_seconds"] for row in rows)
    slsqp_seconds = statistics.median(row["slsqp_seconds"] for row in rows)
    return {
        "requests": len(rows),
        "median_design_seconds": design_seconds,
        "median_slsqp_seconds": slsqp_seconds,
        "median_speed_up": statistics.median(row["speed_up"] for row in rows),
        "smallest_speed_up": min(row["speed_up"] for row in rows),
        "design_worst_error_n": max(row["design_error_n"] for row in rows),
        "slsqp_worst_error_n": max(row["slsqp_error_n"] for row in rows),
        "slsqp_misses_1e-9_n": sum(row["slsqp_error_n"] > GOAL_ERROR for row in rows),
        "slsqp_misses_1e-6_n": sum(row["slsqp_error_n"] > 1e-6 for row in rows),
        "goal_speed_up_at_least": 1000,
        "rows": rows,
    }


if __name__ == "__main__":
    from report import write

    result = main()
    print(json.dumps({key: value for key, value in result.items() if key != "rows"}, indent=2))
    write(
        "design_speed",
        result,
        {f"{row['statics']}, Fx {row['fx_n']:g} N, Fy {row['fy_n']:g} N": row["speed_up"] for row in result["rows"]},
        "SLSQP time / design time",
        f"Design vs SLSQP from 2 cm off: median {result['median_speed_up']:.0f}×",
        goal=1000,
    )
