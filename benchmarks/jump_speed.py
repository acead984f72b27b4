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
  :class:`repro.takuma.sim.scene.Settings`: a whole run without recording, split into
  the time spent inside ``stepSimulation`` (the bare step: same motion, same
  contacts) and the rest of the loop;
* complete jumps per second on one core, for both wire models: a lone jump (building
  the world, 0.2 s settle, 0.6 s run, recording, metrics) and a jump of a sweep
  (:func:`repro.takuma.sim.bullet.jump_metrics`: the settled state of the sweep's
  first jump restored instead of the build and the settle);
* sweeps of 20…800 jumps (:func:`repro.common.sweep.run`, no cache): serially, on the
  local pool forced (``serial=False``), as the default chooses, and on a local Dask
  cluster of two forked workers (through ``address``, its start and close
  included), with the results compared; wall clock, and the CPU seconds of the
  calling process and of the workers, whose sum over two cores bounds the pool's
  wall time on two otherwise idle cores;
* what the local pool and a local Dask cluster (forked workers, and spawned ones,
  Dask's default) cost to start, to run a first jump on each worker and to close.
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
from repro.takuma.paper.tables import routing_points
from repro.takuma.sim.bullet import Monopod, jump_metrics
from repro.takuma.sim.scene import WIRE_MODELS, Settings, metrics

REPEATS = 5
#: Runs of the per-step split (each a fraction of a second).
SPLIT_REPEATS = 20
STEPS = 600
SWEEP_SIZES = (20, 40, 80, 160, 400, 800)
JUMP = "repro.takuma.studies.jump_task"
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


def lone_jump(params, points, settings: Settings) -> None:
    """A jump in a world built and settled for it alone."""
    with Monopod(params, points, settings=settings) as robot:
        metrics(robot.run(), robot.total_mass)


def local_dask_cluster(method: str = "fork"):
    """A local Dask cluster of two one-thread workers started with ``method``, its
    profiler off, and a client of it."""
    import dask
    from dask.distributed import Client, LocalCluster

    settings = {"distributed.worker.multiprocessing-method": method, "distributed.worker.profile.enabled": False}
    with dask.config.set(settings):
        cluster = LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address="127.0.0.1:0",
            worker_dashboard_address=None, silence_logs=40,
        )  # fmt: skip
    return cluster, Client(cluster)


def sweep_on_local_dask(tasks: list[dict]) -> list[dict]:
    """The sweep on a local Dask cluster started for it and closed after."""
    cluster, client = local_dask_cluster()
    try:
        return sweep.run(JUMP, tasks, cache_dir=None, address=cluster.scheduler_address, progress=False)
    finally:
        client.close()
        cluster.close()


#: How a sweep is run: serially, on the local pool forced, as the default chooses,
#: and on a local Dask cluster.
MODES = {
    "serial": lambda tasks: sweep.run(JUMP, tasks, cache_dir=None, serial=True, progress=False),
    "pool": lambda tasks: sweep.run(JUMP, tasks, cache_dir=None, serial=False, workers=2, progress=False),
    "default": lambda tasks: sweep.run(JUMP, tasks, cache_dir=None, workers=2, progress=False),
    "dask": sweep_on_local_dask,
}


def sweep_scaling() -> list[dict]:
    rows = []
    for count in SWEEP_SIZES:
        tasks = sweep_tasks(count)
        walls, cpu, workers, results = {}, {}, {}, {}
        for mode, evaluate in MODES.items():
            start, start_cpu, start_children = time.perf_counter(), time.process_time(), children_cpu()
            results[mode] = evaluate(tasks)
            walls[mode] = time.perf_counter() - start
            cpu[mode] = time.process_time() - start_cpu
            workers[mode] = children_cpu() - start_children
        row = {"jumps": count}
        row.update({f"{mode}_s": walls[mode] for mode in MODES})
        row.update({f"{mode}_speed_up": walls["serial"] / walls[mode] for mode in MODES if mode != "serial"})
        row.update(
            {
                "serial_jumps_per_s": count / walls["serial"],
                "serial_jumps_per_cpu_s": count / cpu["serial"],
                "serial_cpu_s": cpu["serial"],
                "pool_main_cpu_s": cpu["pool"],
                "pool_workers_cpu_s": workers["pool"],
                # With the two cores to themselves, the pool's processes could not finish
                # sooner than their CPU seconds shared over two cores.
                "pool_cpu_bound_speed_up": cpu["serial"] / ((cpu["pool"] + workers["pool"]) / 2),
                "identical": all(results[mode] == results["serial"] for mode in MODES),
                "load_average_1min": os.getloadavg()[0],
            }
        )
        rows.append(row)
        print(json.dumps(row), flush=True)
    return rows


def pool_overhead() -> dict:
    """Seconds to start the local pool of two forked processes, to run one jump on each
    and to close it."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    task = sweep_tasks(1)
    sweep._resolve(JUMP)  # imported before the workers fork, as sweep.run does
    start = time.perf_counter()
    pool = ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("fork"))
    started = time.perf_counter()
    for future in [pool.submit(sweep._evaluate_batch, JUMP, task) for _ in range(2)]:
        future.result()
    first = time.perf_counter()
    pool.shutdown(wait=True)
    closed = time.perf_counter()
    return {"start_s": started - start, "first_task_s": first - started, "close_s": closed - first, "total_s": closed - start}


def cluster_overhead(method: str) -> dict:
    """Seconds to start a two-worker local Dask cluster with ``method`` workers, to run
    one jump on each worker (imports and world creation included) and to close it."""
    task = sweep_tasks(1)
    start = time.perf_counter()
    cluster, client = local_dask_cluster(method)
    started = time.perf_counter()
    workers = list(client.scheduler_info()["workers"])
    futures = [client.submit(sweep._evaluate_batch, JUMP, task, workers=[w], pure=False) for w in workers]
    client.gather(futures)
    first = time.perf_counter()
    client.close()
    cluster.close()
    closed = time.perf_counter()
    return {"start_s": started - start, "first_task_s": first - started, "close_s": closed - first, "total_s": closed - start}


def jump_rates(params, points, clock) -> dict:
    """Jumps per second of ``clock`` on one core, per wire model: a lone jump, and a jump
    of a sweep (its world settled by the sweep's first jump)."""
    rates = {}
    for model in WIRE_MODELS:
        settings = Settings(wire=model)
        jump_metrics(params, points, settings=settings)
        rates[model] = {
            "lone": 1.0 / best(lambda: lone_jump(params, points, settings), clock=clock),
            "sweep": 1.0 / best(lambda: jump_metrics(params, points, settings=settings), clock=clock),
        }
    return rates


def main() -> dict:
    params = takuma_parameters()
    points = routing_points(params, (-0.01, 0.09), (-0.03, 0.23))
    load_before = os.getloadavg()[0]
    wire = {model: wire_cost(params, points, model) for model in WIRE_MODELS}
    rates, rates_wall = jump_rates(params, points, CLOCK), jump_rates(params, points, time.perf_counter)
    overhead = {"pool": pool_overhead(), **{f"dask_{method}": cluster_overhead(method) for method in ("fork", "spawn")}}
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
        "jumps_per_second_one_core": rates,
        "jumps_per_wall_second_one_core": rates_wall,
        "sweep_wire": "torques",
        "overhead_s": overhead,
        "sweep": scaling,
        "min_pool_seconds": sweep.MIN_POOL_SECONDS,
        "goals": {
            "jumps_per_second_per_core": 50,
            "wire_overhead_ratio_at_most": 0.25,
            "speed_up_at_least_400_jumps": 1.7,
        },
    }


#: Names of the ways a sweep runs, and of the start-up measurements, for the tables.
MODE_NAMES = {"pool": "local pool", "default": "default", "dask": "local Dask cluster"}
OVERHEAD_NAMES = {"pool": "local pool, forked", "dask_fork": "Dask, forked workers", "dask_spawn": "Dask, spawned workers"}


if __name__ == "__main__":
    from report import bar_chart, markdown_table, speed_up_chart, write

    result = main()
    print(json.dumps(result, indent=2))
    write(
        "jump_speed",
        result,
        {f"wire as {NAMES[model]}": result["wire"][model]["wire_overhead_ratio"] for model in WIRE_MODELS},
        "ratio to a bare PyBullet step",
        "The wire's cost per step (goal: at most 0.25 of a bare step)",
        goal=0.25,
    )
    rates = result["jumps_per_second_one_core"]
    bar_chart(
        "jump_rate",
        {
            f"{kind}, wire as {NAMES[model]}": rates[model][key]
            for model in WIRE_MODELS
            for key, kind in (("lone", "lone jump"), ("sweep", "jump of a sweep"))
        },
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
        ["wire model", "bare step [µs]", "wire per step [µs]", "wire / bare step"],
        [
            [NAMES[model], f"{cost['bare_step_us']:.1f}", f"{cost['wire_per_step_us']:.1f}",
             f"{cost['wire_overhead_ratio']:.2f}"]
            for model, cost in result["wire"].items()
        ],
    )  # fmt: skip
    wall = result["jumps_per_wall_second_one_core"]
    markdown_table(
        "jump_rate",
        ["wire model", "jump", "jumps per CPU second", "jumps per wall second"],
        [
            [NAMES[model], kind, f"{rates[model][key]:.1f}", f"{wall[model][key]:.1f}"]
            for model in WIRE_MODELS
            for key, kind in (("lone", "lone (built and settled)"), ("sweep", "of a sweep (settled state restored)"))
        ],
    )  # fmt: skip
    # Tables of at most six columns: one of nine is wider than the book's text column.
    markdown_table(
        "sweep_speed",
        ["jumps", "serial [s]", *(f"{name} [s]" for name in MODE_NAMES.values()), "same results"],
        [
            [row["jumps"], f"{row['serial_s']:.1f}", *(f"{row[f'{mode}_s']:.1f}" for mode in MODE_NAMES),
             "yes" if row["identical"] else "NO"]
            for row in result["sweep"]
        ],
    )  # fmt: skip
    markdown_table(
        "sweep_speed_up",
        ["jumps", *(f"{name} speed-up" for name in MODE_NAMES.values()), "local pool, CPU-time bound",
         "load average (1 min)"],
        [
            [row["jumps"], *(f"{row[f'{mode}_speed_up']:.2f}" for mode in MODE_NAMES),
             f"{row['pool_cpu_bound_speed_up']:.2f}", f"{row['load_average_1min']:.1f}"]
            for row in result["sweep"]
        ],
    )  # fmt: skip
    goals = result["goals"]
    large = [row for row in result["sweep"] if row["jumps"] >= 400]
    least = goals["speed_up_at_least_400_jumps"]
    checks = [
        ("wire as joint torques, per step / bare step", f"at most {goals['wire_overhead_ratio_at_most']:g}",
         result["wire"]["torques"]["wire_overhead_ratio"], lambda v: v <= goals["wire_overhead_ratio_at_most"]),
        ("jumps of a sweep per CPU second, joint torques, best of 5", f"at least {goals['jumps_per_second_per_core']:g}",
         rates["torques"]["sweep"], lambda v: v >= goals["jumps_per_second_per_core"]),
        ("jumps per CPU second over the serial sweep of 800 jumps", f"at least {goals['jumps_per_second_per_core']:g}",
         result["sweep"][-1]["serial_jumps_per_cpu_s"], lambda v: v >= goals["jumps_per_second_per_core"]),
        ("smallest local pool speed-up from 400 jumps, wall clock", f"at least {least:g}",
         min(row["pool_speed_up"] for row in large), lambda v: v >= least),
        ("smallest default speed-up from 400 jumps, wall clock", f"at least {least:g}",
         min(row["default_speed_up"] for row in large), lambda v: v >= least),
        ("smallest local pool speed-up from 400 jumps, CPU-time bound", f"at least {least:g}",
         min(row["pool_cpu_bound_speed_up"] for row in large), lambda v: v >= least),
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
            [OVERHEAD_NAMES[name], f"{o['start_s']:.2f}", f"{o['first_task_s']:.2f}", f"{o['close_s']:.2f}",
             f"{o['total_s']:.2f}"]
            for name, o in result["overhead_s"].items()
        ],
    )  # fmt: skip
