"""The simulated experiments of Takuma §3.4 and beyond: jumps of the paper's routings,
the virtual force plate for Tables 2–3, a map over the knee pulley, and robustness.

Sweeps go through :func:`repro.common.sweep.run` (cached, Dask); each task is a plain
dict so that it can be hashed and shipped to a worker.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy.optimize import minimize

from repro.common import sweep
from repro.common.errors import InvalidInputError
from repro.common.memo import disk_cached
from repro.common.validate import MAX_SCALAR, as_array, as_bounded, as_count, as_point, as_points, describe
from repro.takuma.data import parameters_or_default, printed_jump, takuma_parameters
from repro.takuma.leg.body import BodyParameters
from repro.takuma.leg.design import construct
from repro.takuma.leg.model import MonopodParameters
from repro.takuma.leg.pulleys import check_sliding, pulley_force
from repro.takuma.leg.statics import check_statics
from repro.takuma.paper.tables import (
    design_near_printed,
    printed_jump_points,
    printed_routings,
    routing_points,
    statics_columns,
    table_coordinates,
)
from repro.takuma.sim.bullet import force_plate, jump_metrics, simulate_jump
from repro.takuma.sim.scene import MAX_TIMESTEP, MIN_TIMESTEP, Actuator, Settings

#: A push counts as vertical when the ground-reaction impulse is within this
#: angle (deg) of vertical.
VERTICAL_TOLERANCE_DEG = 5.0


def _parameters(params) -> MonopodParameters:
    """``params`` (a :class:`~repro.takuma.leg.model.MonopodParameters`), or the paper's when None."""
    if params is not None and not isinstance(params, MonopodParameters):
        raise InvalidInputError(f"params must be MonopodParameters or None, got {describe(params)}")
    return parameters_or_default(params)


def _frame(frame, columns: set) -> pd.DataFrame:
    """``frame``, a DataFrame holding ``columns``, or raise naming what is missing."""
    if not isinstance(frame, pd.DataFrame):
        raise InvalidInputError(f"frame must be a pandas DataFrame, got {describe(frame)}")
    missing = columns - set(frame.columns)
    if missing:
        raise InvalidInputError(f"frame lacks the columns {sorted(missing)}")
    return frame


def jump_designs(params=None) -> dict[str, np.ndarray]:
    """The three routings of the jump experiment, as P0…P3 in Σ0 at the jumping posture:
    the paper's designed and non-designed routings (§3.4, as printed) and the routing the
    wire's statics gives for the paper's desired force."""
    params = _parameters(params)
    return {
        "paper, designed": printed_jump_points(params, "successful"),
        "paper, not designed": printed_jump_points(params, "failed"),
        "wire statics design": construct(params, (0.0, printed_jump("successful").desired_fy_n), statics="wire").points,
    }


#: Keys a jump task may hold beside its routing (``points``, or ``knee`` and ``hip``).
JUMP_TASK_OPTIONS = ("params", "mass_scale", "friction", "tension", "rise_time", "free_speed", "timestep", "wire")

#: How a sweep's jumps apply the wire unless a task says otherwise: as joint torques,
#: which the tests show to give the reference point-force model's jumps to round-off
#: (``repro.takuma.sim.bullet.Monopod._steps``) at a fraction of its
#: cost per step.  The book's single jumps keep the reference.
SWEEP_WIRE = "torques"


def _task_parameters(task: dict) -> MonopodParameters:
    """The monopod's parameters a task carries (``params``, as written by
    :meth:`MonopodParameters.as_dict <repro.takuma.leg.model.MonopodParameters.as_dict>`), or the paper's when it carries none."""
    if "params" not in task:
        return takuma_parameters()
    values = task["params"]
    fields = set(MonopodParameters.__dataclass_fields__)
    if not isinstance(values, dict) or set(values) != fields:
        raise InvalidInputError(f"task params must be a dict of the keys {sorted(fields)}, got {describe(values)}")
    return MonopodParameters.from_dict(values)


def _task_settings(task: dict, params: MonopodParameters) -> dict:
    body = BodyParameters(friction=task.get("friction", 1.0)).scaled(task.get("mass_scale", 1.0))
    actuator = Actuator(
        tension=task.get("tension", params.tension),
        rise_time=task.get("rise_time", 0.0),
        free_speed=task.get("free_speed", math.inf),
    )
    settings = Settings(timestep=task.get("timestep", 1e-3), wire=task.get("wire", SWEEP_WIRE))
    return {"body": body, "actuator": actuator, "settings": settings}


def jump_task(task: dict) -> dict:
    """One jump.  ``task`` holds ``points`` (P0…P3 in Σ0, 4×2) or ``knee`` and ``hip``
    (printed frame), and optionally ``params`` (the monopod's parameters as
    :meth:`MonopodParameters.as_dict <repro.takuma.leg.model.MonopodParameters.as_dict>` writes them; default the paper's),
    ``mass_scale``, ``friction``, ``tension``, ``rise_time``, ``free_speed``,
    ``timestep`` and ``wire`` (:data:`SWEEP_WIRE` unless given).  Returns the jump metrics."""
    if not isinstance(task, dict):
        raise InvalidInputError(f"task must be a dict, got {describe(task)}")
    routing = {"points"} if "points" in task else {"knee", "hip"}
    missing, unknown = routing - set(task), set(task) - routing - set(JUMP_TASK_OPTIONS)
    if missing or unknown:
        raise InvalidInputError(
            f"a jump task holds points, or knee and hip, and options from {list(JUMP_TASK_OPTIONS)}: "
            f"it lacks {sorted(missing)} or has unknown keys {sorted(map(str, unknown))}"
        )
    params = _task_parameters(task)
    if "points" in task:
        points = as_points(task["points"], 4, "task points")
    else:
        points = routing_points(params, as_point(task["knee"], "task knee"), as_point(task["hip"], "task hip"))
    return jump_metrics(params, points, **_task_settings(task, params)).as_dict()


def jump_table(params=None) -> pd.DataFrame:
    """Metrics of the three jump routings, with the paper's knee displacement beside them."""
    params = _parameters(params)
    printed_path = {name: printed_jump(trial).knee_path_mm for name, trial in (("paper, designed", "successful"),
                                                                              ("paper, not designed", "failed"))}
    rows = []
    for name, points in jump_designs(params).items():
        result, _ = simulate_jump(params, points)
        rows.append({"routing": name, **result.as_dict(), "paper_knee_path_mm": printed_path.get(name, np.nan)})
    return pd.DataFrame(rows).set_index("routing")


def trajectories(params=None) -> dict:
    """The recorded trajectories of the three jump routings (for figures and animations)."""
    params = _parameters(params)
    return {name: simulate_jump(params, points)[1] for name, points in jump_designs(params).items()}


def timestep_convergence(params=None, steps=(1e-3, 5e-4, 2.5e-4, 1e-4)) -> pd.DataFrame:
    """The jump metrics of the three routings at several time steps (s)."""
    params = _parameters(params)
    steps = as_array(steps, (None,), "steps", MAX_TIMESTEP, " s", low=MIN_TIMESTEP)
    if not steps.size:
        raise InvalidInputError("steps must hold at least one time step")
    rows = []
    for name, points in jump_designs(params).items():
        for dt in map(float, steps):
            result, _ = simulate_jump(params, points, settings=Settings(timestep=dt, frame_every=max(1, round(0.01 / dt))))
            rows.append({"routing": name, "timestep_s": dt, **result.as_dict()})
    return pd.DataFrame(rows)


@disk_cached
def force_plate_table(params=None) -> pd.DataFrame:
    """Every routing of Tables 2–3 on the virtual force plate, beside both statics and the measurement."""
    params = _parameters(params)
    rows = []
    for _, row in printed_routings().iterrows():
        points = routing_points(params, row.knee, row.hip)
        welded = force_plate(params, points, mount="welded")
        resting = force_plate(params, points, mount="resting")
        rows.append(
            {
                "table": row.table,
                "row": row.row,
                "desired_fy_n": row.desired_fy_n,
                "measured_fx_n": row.measured_fx_n,
                "measured_fy_n": row.measured_fy_n,
                **statics_columns(params, points, ("fx", "fy")),
                "plate_welded_fx_n": welded[0],
                "plate_welded_fy_n": welded[1],
                "plate_resting_fx_n": resting[0],
                "plate_resting_fy_n": resting[1],
            }
        )
    return pd.DataFrame(rows)


# ---------------------------------------------------------------- sweeps


#: The pulleys an outcome map can move (:func:`outcome_map`).
PULLEYS = ("knee", "hip")

#: Largest half-width (m) of an outcome map's square: the monopod's links are
#: 0.03–0.135 m long, so a pulley 0.1 m from its designed place is off the robot.
MAX_HALF_WIDTH = 0.1

#: Most grid positions per axis of an outcome map: 201 × 201 = 40401 jumps, about
#: ten minutes on two cores here; beyond, a map is a job for a cluster, and the
#: bound can be lifted deliberately.
MAX_GRID_COUNT = 201


def pulley_grid(
    params=None, pulley: str = "knee", *, step: float = 0.005, half_width: float = 0.035, count: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Positions (printed frame, m) of ``pulley`` (``"knee"`` or ``"hip"``) on a square
    around the paper's designed one: along each axis every ``step`` m within
    ±``half_width``, or ``count`` evenly spaced positions when ``count`` is given."""
    params = _parameters(params)
    if pulley not in PULLEYS:
        raise InvalidInputError(f"pulley must be one of {', '.join(PULLEYS)}, got {describe(pulley)}")
    half_width = as_bounded(half_width, "half_width", 0.0, MAX_HALF_WIDTH, " m")
    designed = printed_jump("successful")
    centre = np.array(designed.knee if pulley == "knee" else designed.hip)
    if count is None:
        step = as_bounded(step, "step", 2 * half_width / (MAX_GRID_COUNT - 1), MAX_HALF_WIDTH, " m", low_open=half_width == 0)
        offsets = np.arange(-half_width, half_width + step / 2, step)
    else:
        count = as_count(count, "count", 1 if half_width == 0 else 2, MAX_GRID_COUNT)
        offsets = np.linspace(-half_width, half_width, count)
    return centre[0] + offsets, centre[1] + offsets


def knee_grid(params=None, step: float = 0.005, half_width: float = 0.035) -> tuple[np.ndarray, np.ndarray]:
    """Knee pulley positions (printed frame, m) around the paper's designed knee
    (:func:`pulley_grid`)."""
    return pulley_grid(params, "knee", step=step, half_width=half_width)


def outcome_map_tasks(
    params=None, *, pulley: str = "knee", step: float = 0.005, half_width: float = 0.035, count: int | None = None
) -> list[dict]:
    """The jump tasks of :func:`outcome_map`, row by row of the grid: each carries both
    pulleys (the moved one at its grid position, rounded to 1e-9 m, the other as the
    paper designed it) and the parameters, so the sweep's cache keys cover the grid."""
    params = _parameters(params)
    xs, ys = pulley_grid(params, pulley, step=step, half_width=half_width, count=count)
    jump = printed_jump("successful")
    designed = {"knee": list(jump.knee), "hip": list(jump.hip)}
    carried = params.as_dict()
    return [{**designed, pulley: [round(float(x), 9), round(float(y), 9)], "params": carried} for y in ys for x in xs]


def outcome_map(
    params=None,
    *,
    pulley: str = "knee",
    step: float = 0.005,
    half_width: float = 0.035,
    count: int | None = None,
    **sweep_options,
) -> pd.DataFrame:
    """Jump outcome over a grid of positions of one pulley (:func:`pulley_grid`), the other
    as designed by the paper, with the static predictions (both models) at each grid
    point.  The grid's columns are ``xk_m``, ``yk_m`` for the knee, ``xh_m``, ``yh_m``
    for the hip.  ``sweep_options`` go to :func:`repro.common.sweep.run`."""
    params = _parameters(params)
    tasks = outcome_map_tasks(params, pulley=pulley, step=step, half_width=half_width, count=count)
    results = sweep.run("repro.takuma.studies.jump_task", tasks, **sweep_options)
    prefix = "k" if pulley == "knee" else "h"
    rows = []
    for task, result in zip(tasks, results):
        points = routing_points(params, task["knee"], task["hip"])
        position = task[pulley]
        rows.append({f"x{prefix}_m": position[0], f"y{prefix}_m": position[1], **result, **statics_columns(params, points)})
    return pd.DataFrame(rows)


#: One-at-a-time variations of the robustness study: parameter → values.
ROBUSTNESS = {
    "mass_scale": (0.7, 1.0, 1.3),
    "friction": (0.2, 0.5, 1.0, 2.0),
    "tension": (8.0, 10.0, 12.0),
    "rise_time": (0.0, 0.005, 0.01, 0.02),
    "free_speed": (math.inf, 2.0, 1.0, 0.5),
}

#: Most jumps of one robustness study (routings × values of every variation): as many
#: as the largest outcome map (:data:`MAX_GRID_COUNT` squared, about ten minutes on two
#: cores here); the book's study has 3 × 18 = 54.
MAX_ROBUSTNESS_JUMPS = MAX_GRID_COUNT**2


def robustness(params=None, variations: dict | None = None, **sweep_options) -> pd.DataFrame:
    """Each jump routing under one-at-a-time changes of mass, friction, tension, the
    pressure rise time and a force that falls with rod speed: at most
    :data:`MAX_ROBUSTNESS_JUMPS` jumps."""
    params = _parameters(params)
    variations = ROBUSTNESS if variations is None else variations
    if not isinstance(variations, dict) or not variations:
        raise InvalidInputError(f"variations must be a non-empty dict of parameter → values, got {describe(variations)}")
    for parameter, values in variations.items():
        if parameter not in ROBUSTNESS:
            raise InvalidInputError(f"variations: unknown parameter {parameter!r}, expected one of {sorted(ROBUSTNESS)}")
        if isinstance(values, (str, bytes)) or not isinstance(values, (list, tuple)) or not values:
            raise InvalidInputError(f"variations[{parameter!r}] must be a non-empty list of numbers, got {describe(values)}")
    designs = jump_designs(params)
    jumps = len(designs) * sum(len(values) for values in variations.values())
    if jumps > MAX_ROBUSTNESS_JUMPS:
        raise InvalidInputError(f"variations give {jumps} jumps ({len(designs)} routings × their values), more than "
                                f"MAX_ROBUSTNESS_JUMPS = {MAX_ROBUSTNESS_JUMPS}")  # fmt: skip
    for parameter, values in variations.items():
        as_array([v for v in values if v != math.inf], (None,), f"variations[{parameter!r}]", MAX_SCALAR)
    tasks, labels = [], []
    for name, points in designs.items():
        for parameter, values in variations.items():
            for value in values:
                task = {"points": np.round(points, 12).tolist(), "params": params.as_dict(), parameter: value}
                tasks.append(task)
                labels.append({"routing": name, "parameter": parameter, "value": value})
    results = sweep.run("repro.takuma.studies.jump_task", tasks, **sweep_options)
    frame = pd.DataFrame([{**label, **result} for label, result in zip(labels, results)])
    frame["vertical"] = frame["push_angle_deg"].abs() <= VERTICAL_TOLERANCE_DEG
    return frame


def design_knees(params=None) -> dict[str, np.ndarray]:
    """The knee pulley (printed frame) that the construction gives, with the paper's
    designed hip pulley fixed, for the desired jump force under each statics."""
    params = _parameters(params)
    jump = printed_jump("successful")
    force = (0.0, jump.desired_fy_n)
    return {
        model: table_coordinates(params, design_near_printed(params, force, jump.knee, jump.hip, model).points)[0]
        for model in ("paper", "wire")
    }


def robustness_summary(frame: pd.DataFrame) -> pd.DataFrame:
    """Push direction (deg) per variation and routing, in the order of :data:`ROBUSTNESS`."""
    frame = _frame(frame, {"parameter", "value", "routing", "push_angle_deg"})
    table = frame.pivot(index=["parameter", "value"], columns="routing", values="push_angle_deg")
    order = [(parameter, value) for parameter, values in ROBUSTNESS.items() for value in values]
    routings = list(dict.fromkeys(frame["routing"]))
    return table.reindex(index=pd.MultiIndex.from_tuples(order, names=["parameter", "value"]), columns=routings)


def vertical_counts(frame: pd.DataFrame) -> pd.DataFrame:
    """Per routing: variations run, those that lifted off, and those that pushed vertically."""
    frame = _frame(frame, {"routing", "vertical", "lifted_off"})
    return frame.groupby("routing", sort=False).agg(
        variations=("vertical", "size"), lifted_off=("lifted_off", "sum"), vertical=("vertical", "sum")
    )


# ---------------------------------------------------------------- the conclusion's limitations


#: The plausible range of the pulley radius r (m) for :func:`limitations_fit`: from the
#: paper's pins (r = 0, §2.2) to 15 mm, a 30 mm wide pulley, as wide as the 30 mm foot
#: (l4, §2.4) and a third of the shank; a larger pulley would not fit between the joints.
LIMIT_RADIUS = (0.0, 0.015)

#: The plausible range of the wire–pulley coefficient of friction μ: from the paper's
#: frictionless wire (§2.4) to 0.5, beyond the few tenths that dry polymer-on-wood
#: contacts such as §2.4's nylon wire on wooden pulleys typically show.
LIMIT_FRICTION = (0.0, 0.5)

#: The largest radius (m) the book still counts as one of Takuma §2.2's "extremely thin
#: pin-shaped pulleys": a pin 6 mm across, a fifth of the 30 mm foot.
THIN_PIN_RADIUS = 0.003

#: Most grid values per axis of :func:`limitations_fit` (200 × 200 × 8 forces take
#: about 4 min here).
MAX_LIMIT_COUNT = 200


def _limitation_forces(params, routings, radius: float, friction: float, statics: str, sliding: str) -> np.ndarray:
    """(Fx, Fy) of every printed routing (rows) over pulleys of ``radius`` with ``friction``."""
    forces = []
    for points in routings:
        wrench = pulley_force(points, params.jump_posture, params.lengths, params.tension, radius, friction, statics,
                              sliding=sliding)  # fmt: skip
        forces.append((wrench.fx, wrench.fy))
    return np.array(forces)


def _limitation_residuals(forces: np.ndarray, measured: pd.DataFrame) -> np.ndarray:
    """Predicted minus measured Fy of every row, then Fx of the rows that print one, in
    Table 3's reading (the printed Fx is the ground's reaction, −1 × the toe's push)."""
    printed_fx = measured["measured_fx_n"].notna().to_numpy()
    fy = forces[:, 1] - measured["measured_fy_n"].to_numpy()
    fx = forces[printed_fx, 0] + measured["measured_fx_n"].to_numpy()[printed_fx]
    return np.r_[fy, fx]


@disk_cached
def limitations_fit(params=None, statics: str = "wire", sliding: str = "pull", radius_count: int = 31,
                    friction_count: int = 26) -> dict:  # fmt: skip
    """The pulley radius r and friction μ that bring the toe forces of Takuma Tables 2–3's
    routings nearest to the measured ones: Takuma §5's two limitations tested as the gap's cause.

    The forces are those of :func:`repro.takuma.leg.pulleys.pulley_force` (``statics``,
    ``sliding``: the direction of the wire over the pulleys, ``pull`` when the actuator
    pulls).  The objective is the RMS of predicted minus measured over the eight Fy and
    the five Fx Table 3 prints (Table 3's reading of Fx).  It is evaluated on a
    ``radius_count`` × ``friction_count`` grid over :data:`LIMIT_RADIUS` ×
    :data:`LIMIT_FRICTION`, and its best grid point refined within the ranges
    (L-BFGS-B).  Returns ``grid`` (a DataFrame: ``radius_m``, ``friction``, ``rms_n``,
    ``rms_fy_n``), ``radius_m``, ``friction``, ``rms_n``, ``rms_fy_n`` at the best,
    ``rms_n_pins`` and ``rms_fy_n_pins`` at r = μ = 0, ``at_edge`` (the best lies on
    the boundary of a range: the measurements ask for more than the range allows), and
    ``rows`` (a DataFrame: each routing's measured force and predicted ones at r = μ = 0
    and at the best).
    """
    params = _parameters(params)
    statics, sliding = check_statics(statics), check_sliding(sliding)
    radius_count = as_count(radius_count, "radius_count", 2, MAX_LIMIT_COUNT)
    friction_count = as_count(friction_count, "friction_count", 2, MAX_LIMIT_COUNT)
    measured = printed_routings()
    routings = [routing_points(params, row.knee, row.hip) for _, row in measured.iterrows()]

    def scores(x) -> tuple[float, float]:
        residuals = _limitation_residuals(_limitation_forces(params, routings, x[0], x[1], statics, sliding), measured)
        return float(np.sqrt(np.mean(residuals**2))), float(np.sqrt(np.mean(residuals[: len(measured)] ** 2)))

    grid = pd.DataFrame(
        [{"radius_m": r, "friction": mu, **dict(zip(("rms_n", "rms_fy_n"), scores((r, mu))))}
         for r in np.linspace(*LIMIT_RADIUS, radius_count) for mu in np.linspace(*LIMIT_FRICTION, friction_count)]
    )  # fmt: skip
    start = grid.loc[grid.rms_n.idxmin(), ["radius_m", "friction"]].to_numpy(dtype=float)
    # Radius in mm inside the search, so that both variables are of order one.
    refined = minimize(lambda x: scores((x[0] * 1e-3, x[1]))[0], start * (1e3, 1.0), method="L-BFGS-B",
                       bounds=[(LIMIT_RADIUS[0] * 1e3, LIMIT_RADIUS[1] * 1e3), LIMIT_FRICTION])  # fmt: skip
    best = (float(refined.x[0]) * 1e-3, float(refined.x[1]))
    if scores(best)[0] > grid.rms_n.min():
        best = tuple(map(float, start))
    rms_n, rms_fy_n = scores(best)
    pins, fitted = (_limitation_forces(params, routings, *x, statics, sliding) for x in ((0.0, 0.0), best))
    rows = measured[["table", "row", "measured_fx_n", "measured_fy_n"]].assign(
        pins_fx_n=pins[:, 0], pins_fy_n=pins[:, 1], fitted_fx_n=fitted[:, 0], fitted_fy_n=fitted[:, 1]
    )
    at_edge = {name: bool(min(abs(value - end) for end in ends) <= tolerance)
               for name, value, ends, tolerance in (("radius", best[0], LIMIT_RADIUS, 1e-9),
                                                    ("friction", best[1], LIMIT_FRICTION, 1e-6))}  # fmt: skip
    return {
        "statics": statics,
        "sliding": sliding,
        "grid": grid,
        "radius_m": best[0],
        "friction": best[1],
        "rms_n": rms_n,
        "rms_fy_n": rms_fy_n,
        **dict(zip(("rms_n_pins", "rms_fy_n_pins"), scores((0.0, 0.0)))),
        "at_edge": at_edge,
        "rows": rows,
    }


def best_thin_pin(fit: dict) -> pd.Series:
    """The grid point of a :func:`limitations_fit` result with the smallest RMS among the
    radii of at most :data:`THIN_PIN_RADIUS` (§2.2's thin pins): ``radius_m``, ``friction``,
    ``rms_n``, ``rms_fy_n``."""
    if not isinstance(fit, dict) or not isinstance(fit.get("grid"), pd.DataFrame):
        raise InvalidInputError(f"fit must be a result of limitations_fit, got {describe(fit)}")
    grid = fit["grid"]
    thin = grid[grid.radius_m <= THIN_PIN_RADIUS + 1e-12]
    if thin.empty:
        raise InvalidInputError(f"fit has no grid point with a radius of at most {THIN_PIN_RADIUS * 1e3:g} mm")
    return thin.loc[thin.rms_n.idxmin()]


#: How the text names a value of each variation of :data:`ROBUSTNESS` (the value in SI).
VARIATION_TEXTS = {
    "mass_scale": lambda value: f"all masses ×{value:g}",
    "friction": lambda value: f"friction {value:g}",
    "tension": lambda value: f"tension {value:g} N",
    "rise_time": lambda value: f"a rise time of {value * 1e3:g} ms",
    "free_speed": lambda value: f"the cylinder's force vanishing at {value:g} m/s",
}


def variation_text(parameter: str, value: float) -> str:
    """A variation of the robustness study in words: ``variation_text("tension", 8.0)``
    is ``"tension 8 N"`` (``parameter`` a key of :data:`ROBUSTNESS`)."""
    if not isinstance(parameter, str) or parameter not in VARIATION_TEXTS:
        raise InvalidInputError(f"parameter must be one of {', '.join(VARIATION_TEXTS)}, got {describe(parameter)}")
    if not isinstance(value, (int, float, np.floating, np.integer)) or isinstance(value, bool) or value != value:
        raise InvalidInputError(f"value must be a number, got {describe(value)}")
    return VARIATION_TEXTS[parameter](value)
