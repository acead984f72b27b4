"""Speed of the jump simulation and of sweeps of jumps, as ratios measured in one run.

Run with ``make bench`` (or ``.venv/bin/python benchmarks/jump_speed.py``); prints JSON
and writes ``benchmarks/results/jump_speed.json`` and its charts.  Timings are noisy
on a shared machine: every per-step and per-jump figure is the best of several
repeats, the wire's cost is a ratio to the bare step measured in the same run, and
the sweep's speed-up is a ratio to the serial sweep of the same tasks measured just
before it.  The machine's load average is recorded beside them.

What is measured:

Per-jump figures are in this process's CPU time (``time.process_time``) as well as
in wall time: on a machine that other work shares, the wall clock also counts the
time the process waited for a core.

* the wire's cost per step, for both wire models of
  :class:`repro.takuma.simulation.Settings`: a whole run without recording, split into
  the time spent inside ``stepSimulation`` (the bare step: same motion, same
  contacts) and the rest of the loop;
* complete jumps per second on one core (building the world, 0.2 s settle, 0.6 s
  run, recording, metrics), for both wire models;
* sweeps of 20…800 jumps (:func:`repro.common.sweep.run`, no cache): serially, on the
  local cluster forced (``serial=False``) and as the default chooses, with the
  results compared; wall clock, and the CPU seconds of the calling process and of
  the workers, whose sum over two cores bounds the cluster's wall time on two
  otherwise idle cores;
* what a local two-worker cluster costs to start, to run its first task and to close,
  with forked workers (the default here) and with spawned ones (Dask's default).
"""

from __future__ import annotations

import json
import os
import platform
import time
from importlib.metadata import version

from repro.common import sweep
from repro.common.bullet import pybullet
from repro.takuma.data import takuma_parameters
from repro.takuma.simulation import WIRE_MODELS, Monopod, Settings, simulate_jump
from repro.takuma.tables import routing_points

REPEATS = 5
#: Runs of the per-step split (each a fraction of a second).
SPLIT_REPEATS = 20
STEPS = 600
SWEEP_SIZES = (20, 40, 80, 160, 400, 800)
JUMP = "repro.takuma.experiments.jump_task"
NAMES = {"points": "point forces", "torques": "joint torques"}


#: The clock of the per-jump figures: this process's CPU time.
CLOCK = time.process_time


def best(function, repeats=REPEATS, clock=CLOCK):
    times = []
    for _ in range(repeats):
        start = clock()
        function()
        times.append(clock() - start)
    return min(times)


def children_cpu() -> float:
    """CPU seconds of this process's finished children (the local cluster's workers,
    forked from it and joined when the cluster closes)."""
    times = os.times()
    return times.children_user + times.children_system


def wire_cost(params, points, wire: str) -> dict:
    """Bare step and the wire's work per step (µs) in runs without recording.

    The split times every ``stepSimulation`` call with ``time.perf_counter`` (the
    finest and cheapest clock); what the timing itself costs, inside the timed
    interval and outside it, is measured on an empty call and taken off each part.
    Each part is the least of :data:`SPLIT_REPEATS` runs.
    """
    settings = Settings(settle_time=0.0, duration=STEPS * 1e-3, wire=wire)
    clock = time.perf_counter
    step_time = [0.0]
    original = pybullet.stepSimulation

    def timed(function):
        def wrapper(*args, **kwargs):
            start = clock()
            function(*args, **kwargs)
            step_time[0] += clock() - start

        return wrapper

    def instrumentation() -> tuple[float, float]:
        """Per call: the time the wrapper adds inside the timed interval and outside it."""
        empty = timed(lambda *args, **kwargs: None)
        best_inside = best_outside = float("inf")
        for _ in range(REPEATS):
            step_time[0] = 0.0
            start = clock()
            for _ in range(STEPS):
                empty(physicsClientId=0)
            total = clock() - start
            best_inside = min(best_inside, step_time[0] / STEPS)
            best_outside = min(best_outside, (total - step_time[0]) / STEPS)
        return best_inside, best_outside

    splits = []
    for _ in range(SPLIT_REPEATS):
        with Monopod(params, points, settings=settings) as model:
            step_time[0] = 0.0
            pybullet.stepSimulation = timed(original)
            try:
                start = clock()
                model.run(record=False)
                total = clock() - start
            finally:
                pybullet.stepSimulation = original
        splits.append((total, step_time[0]))
    # Each part's least over the repeats: the other work on the machine only ever adds.
    stepping = min(step for _, step in splits)
    rest = min(total - step for total, step in splits)
    inside, outside = instrumentation()
    bare = stepping / STEPS - inside
    tendon = rest / STEPS - outside
    return {"bare_step_us": bare * 1e6, "wire_per_step_us": tendon * 1e6, "wire_overhead_ratio": tendon / bare}


def sweep_tasks(count: int) -> list[dict]:
    """``count`` distinct jumps: the knee pulley along a line through the designed one."""
    return [{"knee": [-0.01, round(0.06 + 0.06 * i / count, 9)], "hip": [-0.03, 0.23]} for i in range(count)]


def sweep_scaling() -> list[dict]:
    rows = []
    for count in SWEEP_SIZES:
        tasks = sweep_tasks(count)
        walls, cpu, workers, results = {}, {}, {}, {}
        for mode, serial in (("serial", True), ("cluster", False), ("default", None)):
            start, start_cpu, start_children = time.perf_counter(), time.process_time(), children_cpu()
            results[mode] = sweep.run(JUMP, tasks, cache_dir=None, serial=serial, workers=2, progress=False)
            walls[mode] = time.perf_counter() - start
            cpu[mode] = time.process_time() - start_cpu
            workers[mode] = children_cpu() - start_children
        rows.append(
            {
                "jumps": count,
                "serial_s": walls["serial"],
                "cluster_s": walls["cluster"],
                "default_s": walls["default"],
                "serial_jumps_per_s": count / walls["serial"],
                "cluster_jumps_per_s": count / walls["cluster"],
                "cluster_speed_up": walls["serial"] / walls["cluster"],
                "default_speed_up": walls["serial"] / walls["default"],
                "serial_cpu_s": cpu["serial"],
                "cluster_main_cpu_s": cpu["cluster"],
                "cluster_workers_cpu_s": workers["cluster"],
                # With the two cores to themselves, the cluster's processes could not finish
                # sooner than their CPU seconds shared over two cores.
                "cluster_cpu_bound_speed_up": cpu["serial"] / ((cpu["cluster"] + workers["cluster"]) / 2),
                "identical": results["cluster"] == results["serial"] == results["default"],
                "load_average_1min": os.getloadavg()[0],
            }
        )
        print(json.dumps(rows[-1]), flush=True)
    return rows


def cluster_overhead(method: str) -> dict:
    """Seconds to start a two-worker local cluster with ``method`` workers, to run one
    jump on each worker (imports and world creation included) and to close it."""
    import dask
    from dask.distributed import Client, LocalCluster

    task = sweep_tasks(1)
    settings = {"distributed.worker.multiprocessing-method": method, "distributed.worker.profile.enabled": False}
    with dask.config.set(settings):
        start = time.perf_counter()
        cluster = LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
            worker_dashboard_address=None, silence_logs=40,
        )  # fmt: skip
        client = Client(cluster)
        started = time.perf_counter()
        workers = list(client.scheduler_info()["workers"])
        futures = [client.submit(sweep._evaluate_batch, JUMP, task, workers=[w], pure=False) for w in workers]
        client.gather(futures)
        first = time.perf_counter()
        client.close()
        cluster.close()
        closed = time.perf_counter()
    return {"start_s": started - start, "first_task_s": first - started, "close_s": closed - first, "total_s": closed - start}


def main() -> dict:
    params = takuma_parameters()
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    load_before = os.getloadavg()[0]
    wire = {model: wire_cost(params, points, model) for model in WIRE_MODELS}
    jumps = {model: 1.0 / best(lambda: simulate_jump(params, points, settings=Settings(wire=model))) for model in WIRE_MODELS}
    jumps_wall = {
        model: 1.0 / best(lambda: simulate_jump(params, points, settings=Settings(wire=model)), clock=time.perf_counter)
        for model in WIRE_MODELS
    }
    overhead = {method: cluster_overhead(method) for method in ("fork", "spawn")}
    scaling = sweep_scaling()
    return {
        "machine": {
            "cores": os.cpu_count(),
            "platform": platform.platform(),
            "python": platform.python_version(),
            "pybullet": version("pybullet"),
            "dask": version("distributed"),
            "load_average_1min_before": load_before,
            "load_average_1min_after": os.getloadavg()[0],
        },
        "wire": wire,
        "torques_over_points_wire_cost": wire["torques"]["wire_per_step_us"] / wire["points"]["wire_per_step_us"],
        "jumps_per_second_one_core": jumps,
        "jumps_per_wall_second_one_core": jumps_wall,
        "sweep_wire": "torques",
        "cluster_overhead_s": overhead,
        "sweep": scaling,
        "min_cluster_seconds": sweep.MIN_CLUSTER_SECONDS,
        "goals": {
            "jumps_per_second_per_core": 50,
            "wire_overhead_ratio_at_most": 0.25,
            "cluster_speed_up_at_least_400_jumps": 1.7,
        },
    }


if __name__ == "__main__":
    from report import bar_chart, markdown_table, speed_up_chart, write

    result = main()
    print(json.dumps(result, indent=2))
    write(
        "jump_speed",
        result,
        {
            f"wire as {NAMES[model]}": result["wire"][model]["wire_overhead_ratio"] for model in WIRE_MODELS
        },
        "ratio to a bare PyBullet step",
        "The wire's cost per step (goal: at most 0.25 of a bare step)",
        goal=0.25,
    )
    bar_chart(
        "jump_rate",
        {f"wire as {NAMES[model]}": rate for model, rate in result["jumps_per_second_one_core"].items()},
        "complete jumps per CPU second, one core",
        "Complete jumps per CPU second (goal: 50 per core)",
        goal=50,
    )
    speed_up_chart("sweep_speed", result["sweep"], goal=1.7)
    machine = result["machine"]
    markdown_table(
        "machine",
        ["cores", "platform", "Python", "PyBullet", "Dask", "load average (1 min) before / after"],
        [[machine["cores"], machine["platform"], machine["python"], machine["pybullet"], machine["dask"],
          f"{machine['load_average_1min_before']:.1f} / {machine['load_average_1min_after']:.1f}"]],
    )  # fmt: skip
    markdown_table(
        "jump_speed",
        ["wire model", "bare step [µs]", "wire per step [µs]", "wire / bare step", "complete jumps per CPU second",
         "complete jumps per wall second"],
        [
            [NAMES[model], f"{cost['bare_step_us']:.1f}", f"{cost['wire_per_step_us']:.1f}",
             f"{cost['wire_overhead_ratio']:.2f}", f"{result['jumps_per_second_one_core'][model]:.1f}",
             f"{result['jumps_per_wall_second_one_core'][model]:.1f}"]
            for model, cost in result["wire"].items()
        ],
    )  # fmt: skip
    # Two tables of at most five columns: one of nine is wider than the book's text column.
    markdown_table(
        "sweep_speed",
        ["jumps", "serial [s]", "local cluster [s]", "default [s]", "same results"],
        [
            [row["jumps"], f"{row['serial_s']:.1f}", f"{row['cluster_s']:.1f}", f"{row['default_s']:.1f}",
             "yes" if row["identical"] else "NO"]
            for row in result["sweep"]
        ],
    )  # fmt: skip
    markdown_table(
        "sweep_speed_up",
        ["jumps", "cluster speed-up", "default speed-up", "cluster speed-up, CPU-time bound", "load average (1 min)"],
        [
            [row["jumps"], f"{row['cluster_speed_up']:.2f}", f"{row['default_speed_up']:.2f}",
             f"{row['cluster_cpu_bound_speed_up']:.2f}", f"{row['load_average_1min']:.1f}"]
            for row in result["sweep"]
        ],
    )  # fmt: skip
    goals = result["goals"]
    large = [row["cluster_speed_up"] for row in result["sweep"] if row["jumps"] >= 400]
    large_cpu = [row["cluster_cpu_bound_speed_up"] for row in result["sweep"] if row["jumps"] >= 400]
    checks = [
        ("wire as joint torques, per step / bare step", f"at most {goals['wire_overhead_ratio_at_most']:g}",
         result["wire"]["torques"]["wire_overhead_ratio"], lambda v: v <= goals["wire_overhead_ratio_at_most"]),
        ("complete jumps per CPU second, joint torques", f"at least {goals['jumps_per_second_per_core']:g}",
         result["jumps_per_second_one_core"]["torques"], lambda v: v >= goals["jumps_per_second_per_core"]),
        ("smallest cluster speed-up from 400 jumps, wall clock", f"at least {goals['cluster_speed_up_at_least_400_jumps']:g}",
         min(large), lambda v: v >= goals["cluster_speed_up_at_least_400_jumps"]),
        ("smallest cluster speed-up from 400 jumps, CPU-time bound",
         f"at least {goals['cluster_speed_up_at_least_400_jumps']:g}", min(large_cpu),
         lambda v: v >= goals["cluster_speed_up_at_least_400_jumps"]),
    ]  # fmt: skip
    markdown_table(
        "goals",
        ["quantity", "goal", "measured", "met"],
        [[name, goal, f"{value:.2f}", "yes" if met(value) else "no"] for name, goal, value, met in checks],
    )
    markdown_table(
        "cluster_overhead",
        ["workers", "start [s]", "first jump on each worker [s]", "close [s]", "total [s]"],
        [
            [f"{method}ed" if method == "fork" else "spawned", f"{o['start_s']:.2f}", f"{o['first_task_s']:.2f}",
             f"{o['close_s']:.2f}", f"{o['total_s']:.2f}"]
            for method, o in result["cluster_overhead_s"].items()
        ],
    )  # fmt: skip
