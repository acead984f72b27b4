"""The knee's travel in the jump of Fig. 7 of Takuma 2020, for the chapter *Two
experimental contradictions, tested*: what it depends on among the robot's unstated
properties (the masses and the centre of mass, the friction, the cylinder's speed and
pressure rise, and the boards' release), on the rig of :mod:`repro.takuma.sim.rig`,
one at a time (:func:`knee_variations`) and jointly (:func:`knee_sweep`), judged
against the printed travel and the words of the text (:func:`knee_matches`).

Every sweep is a list of plain-dict tasks (:func:`knee_task`) run by
:func:`repro.common.sweep.run`; each task carries every value it varies, so a cached
result is keyed on all of them.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np
import pandas as pd

from repro.common import sweep
from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_SCALAR, as_array, as_bounded, as_points, describe
from repro.takuma.data import parameters_or_default, printed_jump
from repro.takuma.leg.body import MAX_FRICTION, MAX_LINK_MASS, BodyParameters
from repro.takuma.leg.model import MAX_LENGTH, MonopodParameters
from repro.takuma.paper.tables import printed_jump_points
from repro.takuma.sim.rig import MAX_COM_OFFSET, MAX_RELEASE_DELAY, Rig, _check_instance, _check_task, _task_params
from repro.takuma.sim.scene import Actuator, Settings, Trajectory, metrics

#: The unstated properties varied for the knee's travel, with the book's values
#: (:class:`repro.takuma.leg.body.BodyParameters`, :class:`repro.takuma.sim.scene.Actuator`,
#: :class:`repro.takuma.sim.scene.Settings`) as the baseline.  ``leg_mass_scale``
#: multiplies thigh, shank and foot; ``com_offset_mm`` moves the whole-body centre of
#: mass ahead of the toe (+) or behind it (−); ``*_delay_ms`` hold one board on after
#: firing.
KNEE_BASELINE = {
    "trunk_mass_g": 80.0,
    "leg_mass_scale": 1.0,
    "com_offset_mm": 0.0,
    "friction": 1.0,
    "free_speed_m_s": math.inf,
    "rise_time_ms": 0.0,
    "settle_time_s": 0.2,
    "hip_delay_ms": 0.0,
    "knee_delay_ms": 0.0,
    "ankle_delay_ms": 0.0,
}


#: The range of each input of :data:`KNEE_BASELINE`: (lowest, highest, lowest excluded).
#: Masses follow :data:`repro.takuma.leg.linkage.MAX_LINK_MASS` (the legs' scale keeps the
#: heaviest default leg link, the 15 g thigh, within it), the offset
#: :data:`repro.takuma.sim.rig.MAX_COM_OFFSET`, the friction :data:`repro.takuma.leg.linkage.MAX_FRICTION`, the
#: delays :data:`repro.takuma.sim.rig.MAX_RELEASE_DELAY`; a pressure rise or a settling of more than 10 s
#: is ten times the book's longest run.  ``free_speed_m_s`` may also be ``inf``.
KNEE_RANGES = {
    "trunk_mass_g": (0.0, MAX_LINK_MASS * 1e3, True),
    "leg_mass_scale": (0.0, MAX_LINK_MASS / 0.015, True),
    "com_offset_mm": (-MAX_COM_OFFSET * 1e3, MAX_COM_OFFSET * 1e3, False),
    "friction": (0.0, MAX_FRICTION, False),
    "free_speed_m_s": (0.0, MAX_SCALAR, True),
    "rise_time_ms": (0.0, 1e4, False),
    "settle_time_s": (0.0, 10.0, False),
    **{f"{joint}_delay_ms": (0.0, MAX_RELEASE_DELAY * 1e3, False) for joint in ("hip", "knee", "ankle")},
}

#: Most jumps one knee sweep runs (both routings): a jump costs about a tenth of a
#: second here, so 10⁴ are a quarter of an hour; the book's grid runs 486.
MAX_KNEE_RUNS = 10**4


def _knee_inputs(values: dict) -> dict:
    unknown = set(values) - set(KNEE_BASELINE)
    if unknown:
        raise InvalidInputError(f"unknown knee-travel inputs {sorted(map(str, unknown))}; known: {sorted(KNEE_BASELINE)}")
    merged = {**KNEE_BASELINE, **values}
    checked = {}
    for key, value in merged.items():
        low, high, low_open = KNEE_RANGES[key]
        if key == "free_speed_m_s" and isinstance(value, (int, float)) and value == math.inf:
            checked[key] = math.inf
        else:
            checked[key] = as_bounded(value, key, low, high, low_open=low_open)
    return checked


def knee_reach(trajectory: Trajectory, distance_mm: float) -> dict:
    """When and in which direction the knee first lies ``distance_mm`` from where it was at
    firing: ``reach_time_s`` and ``reach_angle_deg`` (from vertical, + towards the toe),
    both ``None`` if it never gets that far in the run.  This is the knee's direction
    for any video frame in which it had travelled the printed distance.  ``distance_mm``
    lies in (0, 1000] (:data:`repro.takuma.leg.model.MAX_LENGTH`)."""
    if not (hasattr(trajectory, "time") and hasattr(trajectory, "knee")):
        raise InvalidInputError(f"trajectory must have the time and knee of a Trajectory, got {describe(trajectory)}")
    distance = _check_reach(distance_mm, "distance_mm") * 1e-3
    knee = as_array(trajectory.knee, (None, 2), "trajectory.knee", MAX_SCALAR, " m")
    as_array(trajectory.time, (len(knee),), "trajectory.time", MAX_SCALAR, " s")
    if not len(knee):
        raise InvalidInputError(f"trajectory has {len(knee)} knee positions for {len(trajectory.time)} times")
    move = knee - knee[0]
    reached = np.flatnonzero(np.hypot(move[:, 0], move[:, 1]) >= distance)
    if reached.size == 0:
        return {"reach_time_s": None, "reach_angle_deg": None}
    k = int(reached[0])
    return {"reach_time_s": float(trajectory.time[k]), "reach_angle_deg": float(np.degrees(np.arctan2(*move[k])))}


def _check_reach(value, name: str) -> float:
    return as_bounded(value, name, 0.0, MAX_LENGTH * 1e3, " mm", low_open=True)


def knee_jump(params: MonopodParameters, routing_points, *, reach_mm: float | None = None, **values) -> tuple[dict, Trajectory]:
    """One jump with the unstated properties ``values`` (keys of :data:`KNEE_BASELINE`,
    the rest at the baseline): the jump metrics
    (:class:`repro.takuma.sim.scene.JumpMetrics`), with :func:`knee_reach` for
    ``reach_mm`` if given, and the trajectory."""
    _check_instance(params, MonopodParameters, "params")
    values = _knee_inputs(values)
    if reach_mm is not None:
        reach_mm = _check_reach(reach_mm, "reach_mm")
    default = BodyParameters()
    legs = values["leg_mass_scale"]
    body = replace(
        default,
        trunk_mass=values["trunk_mass_g"] * 1e-3,
        thigh_mass=default.thigh_mass * legs,
        shank_mass=default.shank_mass * legs,
        foot_mass=default.foot_mass * legs,
        friction=values["friction"],
    )
    actuator = Actuator(tension=params.tension, free_speed=values["free_speed_m_s"], rise_time=values["rise_time_ms"] * 1e-3)
    settings = Settings(settle_time=values["settle_time_s"])
    offset = values["com_offset_mm"] * 1e-3
    # The book's body is used unchanged when the centre of mass is over the toe.
    com_offset = None if offset == 0.0 else offset
    delays = tuple(values[f"{j}_delay_ms"] * 1e-3 for j in ("hip", "knee", "ankle"))
    with Rig(params, routing_points, com_offset=com_offset, release_delays=delays, body=body, actuator=actuator,
             settings=settings) as rig:  # fmt: skip
        trajectory = rig.run()
        result = metrics(trajectory, rig.total_mass).as_dict()
    if reach_mm is not None:
        result.update(knee_reach(trajectory, reach_mm))
    return result, trajectory


def knee_task(task: dict) -> dict:
    """One jump for :func:`repro.common.sweep.run`: ``task`` holds ``points`` (P0…P3 in
    Σ0, 4×2), optionally ``params`` (as :meth:`repro.takuma.leg.model.MonopodParameters.as_dict`
    writes them), ``reach_mm`` (see :func:`knee_reach`) and any keys of
    :data:`KNEE_BASELINE`.  Returns the jump metrics."""
    _check_task(task, {"points"}, {"params", "reach_mm", *KNEE_BASELINE})
    params = _task_params(task)
    values = {k: v for k, v in task.items() if k not in ("points", "params", "reach_mm")}
    return knee_jump(params, as_points(task["points"]), reach_mm=task.get("reach_mm"), **values)[0]


def knee_routings(params=None) -> dict[str, tuple[np.ndarray, float]]:
    """The two routings of Fig. 7 (§3.4, as printed) as P0…P3 in Σ0, each with the
    printed knee travel (mm): ``{"designed": (points, mm), "not designed": (points, mm)}``."""
    params = parameters_or_default(params)
    return {
        name: (printed_jump_points(params, trial), printed_jump(trial).knee_path_mm)
        for name, trial in (("designed", "successful"), ("not designed", "failed"))
    }


def _run_knee_tasks(params, combos: list[dict], sweep_options: dict) -> pd.DataFrame:
    tasks, labels = [], []
    for name, (points, printed) in knee_routings(params).items():
        for combo in combos:
            tasks.append({"points": np.round(points, 12).tolist(), "params": params.as_dict(), "reach_mm": printed, **combo})
            labels.append({"routing": name, "printed_knee_path_mm": printed, **{**KNEE_BASELINE, **combo}})
    results = sweep.run("repro.takuma.sim.knee_travel.knee_task", tasks, **sweep_options)
    return pd.DataFrame([{**label, **result} for label, result in zip(labels, results)])


def _checked_values(name: str, mapping) -> dict:
    if not isinstance(mapping, dict) or not mapping:
        raise InvalidInputError(f"{name} must map inputs of KNEE_BASELINE to sequences of values")
    checked = {}
    for key, values in mapping.items():
        values = list(values) if isinstance(values, (list, tuple)) else None
        if not values or len(values) > MAX_KNEE_RUNS:
            raise InvalidInputError(f"{name}[{key!r}] must be a non-empty list of at most {MAX_KNEE_RUNS} values")
        for value in values:
            _knee_inputs({key: value})
        checked[key] = [float(v) for v in values]
    return checked


def _check_runs(combinations: int, routings: int) -> None:
    if combinations * routings > MAX_KNEE_RUNS:
        raise InvalidInputError(f"{combinations} combinations × {routings} routings are more than {MAX_KNEE_RUNS} jumps")


def knee_variations(params=None, variations: dict | None = None, **sweep_options) -> pd.DataFrame:
    """Both routings of Fig. 7 under one-at-a-time changes ``variations`` (input of
    :data:`KNEE_BASELINE` → values): one row per routing, input (``parameter``) and
    value, with the jump metrics and :func:`knee_reach` for the printed travel."""
    params = parameters_or_default(params)
    variations = _checked_values("variations", variations)
    _check_runs(sum(map(len, variations.values())), 2)
    combos = [{parameter: value} for parameter, values in variations.items() for value in values]
    frame = _run_knee_tasks(params, combos, sweep_options)
    routings = len(knee_routings(params))
    frame.insert(1, "parameter", [next(iter(c)) for c in combos] * routings)
    frame.insert(2, "value", [next(iter(c.values())) for c in combos] * routings)
    return frame


def knee_sweep(params=None, grid: dict | None = None, **sweep_options) -> pd.DataFrame:
    """Both routings of Fig. 7 over every combination of ``grid`` (input of
    :data:`KNEE_BASELINE` → values): one row per routing and combination (numbered in
    ``combination``, the same robot for both routings)."""
    params = parameters_or_default(params)
    grid = _checked_values("grid", grid)
    _check_runs(math.prod(map(len, grid.values())), 2)
    keys = list(grid)
    combos = [dict(zip(keys, values)) for values in itertools.product(*(grid[k] for k in keys))]
    frame = _run_knee_tasks(params, combos, sweep_options)
    frame.insert(1, "combination", list(range(len(combos))) * len(knee_routings(params)))
    return frame


#: Fig. 7, read in words: the designed routing's knee "lifted up to the vertical
#: direction", the other's "moved toward the horizontal direction".  A simulated
#: knee matches when its travel from firing to lift-off is within
#: ``KNEE_PATH_TOLERANCE`` (relative) of the printed one and its direction within
#: ``VERTICAL_DEG`` of upward vertical (designed) or within ``90 − HORIZONTAL_DEG``
#: of horizontal, forwards or backwards (not designed).
KNEE_PATH_TOLERANCE, VERTICAL_DEG, HORIZONTAL_DEG = 0.15, 30.0, 60.0


def _direction_ok(routing, angle):
    angle = np.abs(np.asarray(angle, dtype=float))
    with np.errstate(invalid="ignore"):
        horizontal = (angle >= HORIZONTAL_DEG) & (angle <= 180.0 - HORIZONTAL_DEG)
        return np.where(np.asarray(routing) == "designed", angle <= VERTICAL_DEG, horizontal)


def knee_matches(frame: pd.DataFrame) -> pd.DataFrame:
    """``frame`` (from :func:`knee_variations` or :func:`knee_sweep`) with, per row,
    ``path_ok``, ``direction_ok`` and ``matches`` (both) for the travel to lift-off,
    and ``reach_direction_ok``: the direction criterion when the knee first lies the
    printed distance from its start, whatever the time (:func:`knee_reach`); criteria
    :data:`KNEE_PATH_TOLERANCE`, :data:`VERTICAL_DEG`, :data:`HORIZONTAL_DEG`."""
    if not isinstance(frame, pd.DataFrame):
        raise InvalidInputError(f"frame must be a DataFrame of knee_variations or knee_sweep, got {describe(frame)}")
    required = {"routing", "knee_path_mm", "knee_path_angle_deg", "printed_knee_path_mm", "reach_angle_deg"}
    missing = required - set(frame.columns)
    if missing:
        raise InvalidInputError(f"frame lacks the columns {sorted(missing)}")
    if not frame.routing.isin(("designed", "not designed")).all():
        raise InvalidInputError("frame column routing must hold 'designed' or 'not designed' in every row")
    # A run that never lifts off or never reaches the distance has NaN there; nothing else may be.
    for column, unset in (("knee_path_mm", True), ("knee_path_angle_deg", True), ("reach_angle_deg", True),
                          ("printed_knee_path_mm", False)):  # fmt: skip
        try:
            values = frame[column].to_numpy(dtype=float)
        except (TypeError, ValueError, OverflowError) as exc:
            raise InvalidInputError(f"frame column {column} must hold numbers") from exc
        given = values[~np.isnan(values)] if unset else values
        as_array(given, (None,), f"frame column {column}", MAX_SCALAR)
    out = frame.copy()
    path = out.knee_path_mm.astype(float)
    with np.errstate(invalid="ignore"):
        out["path_ok"] = (path - out.printed_knee_path_mm).abs() <= KNEE_PATH_TOLERANCE * out.printed_knee_path_mm
    out["direction_ok"] = _direction_ok(out.routing, out.knee_path_angle_deg.astype(float))
    out["matches"] = out.path_ok & out.direction_ok
    out["reach_direction_ok"] = _direction_ok(out.routing, out.reach_angle_deg.astype(float))
    return out
