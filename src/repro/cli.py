"""Command line: ``python -m repro figures | table1 | monopod-file | design | force | jump | route | classify | finger | atlas``.

The JSON keys printed here are a public interface (documented in the README);
bad input ends with a one-line reason on stderr and exit status 2.  Every option
is checked whatever form it is given in (``--fx -6``, ``--fx=-6``, ``--fx=--``),
numbers are read in every notation the program prints (``-9.95e-05``), physical
inputs are held to the bounds of the library (stated in ``--help``), output paths
are checked before any work, and no warning reaches stderr.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import warnings
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from repro.common.datafiles import REPOSITORY, strict_json
from repro.common.errors import ReproError
from repro.common.geometry import distance_to_segment
from repro.common.validate import MAX_ENTRY, MAX_JOINT_ANGLE, as_path
from repro.ozawa.fingers.model import INDEX_MIN_TENSION, MIN_TENSION, gripper_designs, index_finger
from repro.ozawa.fingers.studies import index_bias_basis, tensions_over_bend
from repro.ozawa.tdm.atlas import MAX_ATLAS_JOINTS, atlas
from repro.ozawa.tdm.mechanism import CLASSES, MAX_DECOMPOSITION_TENDONS, MAX_JOINTS, Mechanism
from repro.ozawa.tdm.routing import DEFAULT_BASE_RADIUS, MAX_BASE_RADIUS
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.chain import design as chain_design
from repro.takuma.leg.chain import force_from_polar
from repro.takuma.leg.chain import forward_force as chain_forward_force
from repro.takuma.leg.design import check_on_links, construct
from repro.takuma.leg.model import MAX_LENGTH, MAX_TENSION, MAX_TOE_FORCE, check_tension, joint_positions
from repro.takuma.leg.model import MIN_TENSION as MIN_WIRE_TENSION
from repro.takuma.leg.statics import STATICS, forward_force
from repro.takuma.paper.tables import routing_points, table1, table_coordinates

#: Exit status of a command given bad input (after the one-line ``error: …`` on stderr).
EXIT_BAD_INPUT = 2

#: A number as the program writes it (``repr``, JSON, ``%g``): decimal digits with an
#: optional sign, point and exponent; ``inf`` and ``nan`` too, so that they get their own error.
NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|[+-]?(?:inf|infinity|nan)", re.IGNORECASE)

#: What argparse must take for a negative number rather than an option (its own
#: pattern misses exponents, so ``--knee -1e-7 0.09`` would read ``-1e-7`` as an option).
NEGATIVE_NUMBER = re.compile(r"^-(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?$|^-(?:inf|infinity|nan)$", re.IGNORECASE)


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line, not usage plus message, that reads
    negative numbers in any notation as values, and that checks ``--option=--`` like any
    other value, for single- and multi-value options alike (argparse would drop the ``--``
    and store ``[]`` past ``type`` and ``choices``)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def error(self, message):  # noqa: D102 - argparse's hook
        raise ReproError(f"{self.prog}: {message}")

    def _get_values(self, action, arg_strings):
        # An option's "--" comes only from "--option=--" (a separate "--" ends the options);
        # argparse would drop it, and a multi-value option (--free) would store [] unchecked.
        if action.option_strings and "--" in arg_strings:
            values = [self._get_value(action, text) for text in arg_strings]
            for value in values:
                self._check_value(action, value)
            return values[0] if action.nargs is None else values
        return super()._get_values(action, arg_strings)


def _number(text: str) -> float:
    """A finite number in the notation :data:`NUMBER` (argparse's ``type``)."""
    if not NUMBER.fullmatch(text):
        raise argparse.ArgumentTypeError(f"{text!r} is not a number (write it as, e.g., 0.09 or -9.95e-05)")
    value = float(text)
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def _quantity(low: float, high: float, unit: str, *, low_open: bool = False):
    """An argparse ``type``: a finite number in [low, high] ((low, high] with ``low_open``) of ``unit``."""

    def parse(text: str) -> float:
        value = _number(text)
        if value > high or (value <= low if low_open else value < low):
            interval = f"{'(' if low_open else '['}{low:g}, {high:g}]"
            raise argparse.ArgumentTypeError(f"{text} {unit} is outside {interval} {unit}")
        return value

    return parse


def _count(low: int, high: int):
    """An argparse ``type``: a whole number from ``low`` to ``high``, in decimal digits."""

    def parse(text: str) -> int:
        if not re.fullmatch(r"\+?[0-9]+", text):
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number from {low} to {high}")
        value = int(text.lstrip("+") or "0") if len(text) <= 12 else high + 1
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{text} is not a whole number from {low} to {high}")
        return value

    return parse


def _output_folder(text: str, option: str) -> Path:
    """The folder ``text`` for the output of a command, created if missing; refused before
    any work when it is a file, lies under one, or cannot be created or written."""
    path = as_path(text, option)
    try:
        if path.exists() and not path.is_dir():
            raise ReproError(f"{option} {text}: exists and is not a folder")
        ancestor = path
        while not ancestor.exists() and ancestor != ancestor.parent:
            ancestor = ancestor.parent
        if ancestor.exists() and not ancestor.is_dir():
            raise ReproError(f"{option} {text}: {ancestor} is a file, not a folder")
        path.mkdir(parents=True, exist_ok=True)
        if not os.access(path, os.W_OK | os.X_OK):
            raise ReproError(f"{option} {text}: the folder is not writable")
    except OSError as exc:
        raise ReproError(f"{option} {text}: cannot create or use the folder ({exc.strerror or exc})") from exc
    return path


def _output_file(text: str, option: str, suffix: str) -> Path:
    """The file ``text`` (ending in ``suffix``) a command will write, refused before any work
    when it is a folder, its folder does not exist, or it cannot be written."""
    path = as_path(text, option)
    if path.suffix.lower() != suffix:
        raise ReproError(f"{option} {text}: the file name must end in {suffix}")
    try:
        if path.is_dir():
            raise ReproError(f"{option} {text}: is a folder, not a file")
        folder = path.parent
        if not folder.is_dir():
            raise ReproError(f"{option} {text}: the folder {folder} does not exist")
        if not os.access(folder, os.W_OK | os.X_OK) or (path.exists() and not os.access(path, os.W_OK)):
            raise ReproError(f"{option} {text}: cannot be written")
    except OSError as exc:
        raise ReproError(f"{option} {text}: cannot be used ({exc.strerror or exc})") from exc
    return path


@contextmanager
def _writing(path: Path, option: str):
    """Turn an OS error while writing ``path`` (or a file under it) into the command's one-line error."""
    try:
        yield
    except OSError as exc:
        name = exc.filename
        if not isinstance(name, (str, os.PathLike)) or not Path(name).resolve().is_relative_to(path.resolve()):
            raise  # not an output file: not the user's input either
        raise ReproError(f"{option} {path}: cannot write {exc.filename or path} ({exc.strerror or exc})") from exc


def _figures(args) -> None:
    # Imported here, as in _jump and _simulated_bends: the figures need matplotlib
    # and PyBullet, whose import the other commands should not pay for.
    from repro.common.plotting import save
    from repro.figures import FIGURES, computed_figures

    out = _output_folder(args.out, "--out")
    written = []
    with _writing(out, "--out"):
        for name, make in FIGURES.items():
            save(make(), out / name)
            written.append(str(out / name))
        written += [str(path) for path in computed_figures(out)]
    print("\n".join(written))


def _jump(args) -> None:
    gif = None if args.gif is None else _output_file(args.gif, "--gif", ".gif")
    params, body, points, tension = _jump_inputs(args)
    result, trajectory = _simulate(params, body, points, tension, args.engine)
    if gif is not None:
        from repro.takuma.report.figures import jump_gif  # matplotlib: see _figures

        with _writing(gif, "--gif"):
            jump_gif(trajectory, gif, "jump", routing=points)
    if args.json:
        _print_json(result.as_dict())
    else:
        for key, value in result.as_dict().items():
            print(f"{key:22s} {value if value is None or isinstance(value, bool) else f'{value:.4g}'}")


def _jump_inputs(args):
    """The monopod's parameters, body, routing points (Σ0 at the jumping posture) and tension
    of a ``jump``: the paper's monopod with ``--knee``/``--hip``, or a robot file with ``--pulleys``."""
    if args.robot is None:
        _refuse_with_robot_only(args)
        if args.knee is None or args.hip is None:
            raise ReproError("jump needs --knee and --hip (or --robot FILE with --pulleys)")
        params = takuma_parameters()
        points = routing_points(params, args.knee, args.hip)
        check_on_links(points, joint_positions(params.jump_posture, params.lengths)[:3])
        return params, None, points, params.tension_or_own(args.tension)
    from repro.takuma.leg.body import JOINT_LIMITS

    robot, pulleys, tension, _ = _robot_routing(args, "jump")
    chain = robot.chain
    if chain.joints != 3:
        raise ReproError(
            f"jump simulates a chain of 3 joints (the monopod model of repro.takuma.sim.bullet); {robot.path} has {chain.joints}"
        )
    if chain.toe != (0.0, -chain.lengths[-1]) or chain.pn_k[0] >= 0:
        raise ReproError(f"{robot.path}: jump needs the toe at the tip of the last link ([toe] left out) and the wire's end "
                         "pn behind it on the sole (pn[0] < 0): the simulated foot is a sole from the toe to pn")  # fmt: skip
    for k, (angle, (low, high)) in enumerate(zip(chain.posture, JOINT_LIMITS), start=1):
        if not low <= angle <= high:
            raise ReproError(f"{robot.path}: posture.design θ{k} = {angle:g} rad lies outside the simulated joint's "
                             f"limits [{low:g}, {high:g}] rad (repro.takuma.leg.body.JOINT_LIMITS)")  # fmt: skip
    points = chain.points_from_k(pulleys)
    _check_reaches(robot, points)
    return robot.monopod_parameters(), robot.body_parameters(), points, tension


def _simulate(params, body, points, tension: float, engine: str = "pybullet"):
    """One jump of the routing ``points`` in ``engine`` (PyBullet, the book's, or MuJoCo)."""
    # Imported here, as in _figures: neither engine is loaded until a jump asks for it.
    if engine == "mujoco":
        from repro.takuma.sim.mujoco import simulate_jump
    else:
        from repro.takuma.sim.bullet import simulate_jump
    from repro.takuma.sim.scene import Actuator

    extra = {} if body is None else {"body": body}  # None: the paper's monopod, as before robot files
    return simulate_jump(params, points, actuator=Actuator(tension=tension), **extra)


def _monopod_file(args) -> None:
    from repro.takuma.paper.monopod import monopod_toml

    out = _output_file(args.out, "--out", ".toml")
    with _writing(out, "--out"):
        out.write_text(monopod_toml(), encoding="utf-8")
    print(out)


def _table1(args) -> None:
    frame = table1()
    sys.stdout.write(frame.to_csv(index=False, float_format="%.6g", lineterminator="\n"))


def _requested_force(args):
    """(Fx, Fy) from ``--fx``/``--fy`` or from ``--magnitude``/``--xi`` (Takuma Eq. (4))."""
    cartesian = args.fx is not None or args.fy is not None
    polar = args.magnitude is not None or args.xi is not None
    incomplete = None in ((args.fx, args.fy) if cartesian else (args.magnitude, args.xi))
    if cartesian == polar or incomplete:
        raise ReproError("design needs the toe force as --fx and --fy, or as --magnitude and --xi (one pair, not both)")
    if cartesian:
        return args.fx, args.fy
    fx, fy = force_from_polar(args.magnitude, args.xi)
    return float(fx), float(fy)


def _design(args) -> None:
    force = _requested_force(args)
    if args.robot is not None:
        _design_robot(args, force)
        return
    if args.free is not None:
        raise ReproError("--free needs --robot FILE (the paper's monopod takes --p1-along-t1)")
    params = takuma_parameters()
    design = construct(
        params,
        force,
        tension=args.tension,
        statics=args.statics,
        p1_along_t1=args.p1_along_t1,
    )
    knee, hip = table_coordinates(params, design.points)
    p1_distance = float((design.points[1] - design.points[0]) @ design.t1.direction)
    _print_json(
        {
            "statics": design.statics,
            "fx": float(design.force[0]),
            "fy": float(design.force[1]),
            "tension": design.tension,
            "knee": knee.tolist(),
            "hip": hip.tolist(),
            "radii_mm": (design.radii * 1e3).tolist(),
            "moment_arms_mm": (design.arms * 1e3).tolist(),
            "p1_along_t1": p1_distance,
        }
    )


def _design_robot(args, force) -> None:
    if args.p1_along_t1 is not None:
        raise ReproError("with --robot the free distances are given as --free S1 … (N − 2 of them)")
    robot = _load_robot(args.robot)
    design = chain_design(robot.chain, force, statics=args.statics, tension=args.tension, free=args.free)
    _print_json(
        {
            "robot": robot.name,
            "statics": design.statics,
            "fx": float(design.force[0]),
            "fy": float(design.force[1]),
            "tension": design.tension,
            "pulleys": design.pulleys_k.tolist(),
            "radii_mm": (design.radii * 1e3).tolist(),
            "moment_arms_mm": (design.arms * 1e3).tolist(),
            "free": design.free.tolist(),
            "gaps_mm": (design.gaps() * 1e3).tolist(),
        }
    )


def _force(args) -> None:
    if args.robot is not None:
        robot, pulleys, tension, statics = _robot_routing(args, "force")
        wrench = chain_forward_force(robot.chain, robot.chain.points_from_k(pulleys), statics, tension)
        moment, unbalanced = wrench.moment, wrench.unbalanced
        cop = moment / wrench.fy if wrench.fy else (math.inf if moment else 0.0)
        extra = {"unbalanced": unbalanced}
    else:
        _refuse_with_robot_only(args)
        if args.knee is None or args.hip is None:
            raise ReproError("force needs --knee and --hip (or --robot FILE with --pulleys)")
        params = takuma_parameters()
        tension = params.tension_or_own(args.tension)
        statics = args.statics or "paper"
        points = routing_points(params, args.knee, args.hip)
        wrench = forward_force(points, params.jump_posture, params.lengths, tension, statics)
        cop, extra = wrench.cop, {}
    _print_json(
        {
            "statics": statics,
            "tension": tension,
            "fx": wrench.fx,
            "fy": wrench.fy,
            "residual": wrench.moment,
            "cop_m": cop if np.isfinite(cop) else None,
            **extra,
        }
    )


def _load_robot(text: str):
    from repro.takuma.leg.robotfile import load_robot

    return load_robot(as_path(text, "--robot"))


def _refuse_with_robot_only(args) -> None:
    if getattr(args, "pulleys", None) is not None:
        raise ReproError("--pulleys needs --robot FILE (the paper's monopod takes --knee and --hip)")


def _robot_routing(args, command: str):
    """The robot of ``--robot``, its pulleys from ``--pulleys`` (a JSON list of [x, y] in m, or
    the JSON that ``design --robot`` prints, whose ``tension`` and ``statics`` then serve as
    defaults), the tension and the statics."""
    if args.knee is not None or args.hip is not None:
        raise ReproError("with --robot the pulleys are given as --pulleys (--knee and --hip are the paper's monopod)")
    if args.pulleys is None:
        raise ReproError(f"{command} --robot needs --pulleys (a JSON list of [x, y] pairs, or the output of design)")
    robot = _load_robot(args.robot)
    shown = args.pulleys if len(args.pulleys) <= 60 else args.pulleys[:59] + "…"
    try:
        value = strict_json(args.pulleys)
    except (json.JSONDecodeError, RecursionError, ValueError) as exc:
        raise ReproError(f"--pulleys must be JSON: a list of [x, y] pairs or the output of design, got {shown!r}") from exc
    defaults = {}
    if isinstance(value, dict):
        if "pulleys" not in value:
            raise ReproError("--pulleys: a JSON object must be the output of design (with a key 'pulleys')")
        defaults = {key: value[key] for key in ("tension", "statics") if key in value}
        value = value["pulleys"]
    n = robot.chain.joints
    if (
        not isinstance(value, list)
        or len(value) != n - 1
        or not all(
            isinstance(p, list) and len(p) == 2 and all(type(v) in (int, float) for v in p) for p in value
        )
    ):
        raise ReproError(f"--pulleys must hold {n - 1} [x, y] pairs of finite numbers (m) for {robot.path}, got {shown!r}")
    value = [[float(v) for v in p] for p in value]
    for i, p in enumerate(value, start=1):
        if max(abs(p[0]), abs(p[1])) > MAX_LENGTH:
            raise ReproError(f"--pulleys: P{i} {p} m has a coordinate beyond ±{MAX_LENGTH:g} m")
    tension = args.tension if args.tension is not None else defaults.get("tension", robot.chain.tension)
    if isinstance(tension, bool) or not isinstance(tension, (int, float)):
        raise ReproError(f"--pulleys: the design's 'tension' must be a number, got {tension!r}")
    tension = check_tension(tension)
    statics = getattr(args, "statics", None) or defaults.get("statics", "paper")
    if statics not in STATICS:
        raise ReproError(f"--pulleys: the design's 'statics' must be one of {STATICS}, got {statics!r}")
    return robot, value, tension, statics


def _check_reaches(robot, points) -> None:
    """Refuse pulleys farther from their links than the robot file's brackets reach."""
    tips = robot.chain.link_ends()
    for i, reach in enumerate(robot.chain.reaches, start=1):
        gap = distance_to_segment(points[i], tips[i], tips[i + 1])
        if gap > reach + 1e-12:
            raise ReproError(f"P{i} sits {gap * 1e3:.1f} mm from the axis of the {robot.chain.names[i]}, more than its "
                             f"bracket's reach of {reach * 1e3:.1f} mm ({robot.path})")  # fmt: skip


def _route(args) -> None:
    from repro.ozawa.tdm.routing import route  # matplotlib: see _figures

    text = args.jacobian
    if re.fullmatch(r"\s*\[\s*[^\[\s].*", text, re.DOTALL):
        text = f"[{text}]"  # one row, as Ozawa's §V prints a designed row
    matrix = _matrix_argument(text, "--jacobian")
    routing = route(matrix, args.base_radius)
    if args.json:
        _print_json(routing.as_dict())
        return
    print(f"series property  {routing.series} (drivable from the base: {routing.drivable_from_base}, "
          f"series transmission: {routing.series_transmission})")  # fmt: skip
    for tendon in routing.tendons:
        joints = "  ".join(
            f"J{j} {side}{radius * 1e3:.3g} mm" if side else f"J{j} none" for j, (side, radius) in
            enumerate(zip(tendon.sides, tendon.radii), start=1)
        )  # fmt: skip
        sheath = f", sheath from the base over {list(tendon.sheath)}" if tendon.sheath else ""
        inner = f", inner sheath over {list(tendon.inner_sheaths)}" if tendon.inner_sheaths else ""
        print(f"tendon {tendon.tendon}  {joints}  anchored on link {tendon.anchor_link}{sheath}{inner}")


def _matrix_argument(text: str | None, name: str):
    """The JSON rows of ``--active``/``--passive``/``--jacobian`` as lists of floats, parsed
    as the data files are (:func:`repro.common.datafiles.strict_json`: no NaN, no infinity,
    no number too large for a float, no integer of more than 18 digits)."""
    if text is None:
        return None
    shown = text if len(text) <= 60 else text[:59] + "…"
    try:
        value = strict_json(text)
    except json.JSONDecodeError as exc:
        raise ReproError(f'{name} must be a JSON matrix such as "[[1,1],[1,-1]]" ({exc.msg})') from exc
    except RecursionError as exc:
        raise ReproError(f"{name} is nested too deeply: it must be a JSON list of rows of numbers") from exc
    except ValueError as exc:
        raise ReproError(f"{name} entries must be finite numbers ({exc})") from exc
    if not isinstance(value, list) or not all(isinstance(row, list) for row in value):
        raise ReproError(f"{name} must be a JSON list of rows, got {shown!r}")
    if any(isinstance(v, bool) or not isinstance(v, (int, float)) for row in value for v in row):
        raise ReproError(f"{name} entries must be numbers, got {shown!r}")
    return [[float(v) for v in row] for row in value]


def _classify(args) -> None:
    active, passive = _matrix_argument(args.active, "--active"), _matrix_argument(args.passive, "--passive")
    tendons = len(active or []) + len(passive or [])
    if tendons > MAX_DECOMPOSITION_TENDONS:
        raise ReproError(
            f"classify takes at most {MAX_DECOMPOSITION_TENDONS} tendons (its sub-bias forces try every subset and "
            f"partition of them), got {tendons}"
        )
    joints = max((len(row) for row in (active or []) + (passive or [])), default=0)
    if joints > MAX_JOINTS:
        raise ReproError(f"classify takes at most {MAX_JOINTS} joints (columns), got {joints}")
    mechanism = Mechanism.from_lists(active, passive)
    summary = mechanism.summary()
    if args.json:
        summary.pop("subtdms")
        _print_json(summary)
        return
    print(f"class            {summary['class']}")
    print(f"joints N         {summary['joints']}")
    print(f"rank J_j, J_a    {summary['rank_j']}, {summary['rank_a']}")
    print(f"bias force       {summary['bias_force'] if summary['bias_force'] is not None else 'none'}")
    print(f"sub-bias forces  {summary['sub_bias_forces']}")
    print(f"separable        {summary['separable']}" + (f" into tendons {summary['subtdms']}" if summary["separable"] else ""))
    print(f"decoupled        {summary['decoupled']}")


def _atlas(args) -> None:
    rows = atlas(args.max_joints)  # --max-joints is checked by its type: 1 to MAX_ATLAS_JOINTS
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print(f"{'N':>2} {'L':>2} {'universe':<11}" + "".join(f"{c:>14}" for c in CLASSES))
    for row in rows:
        print(
            f"{row['joints']:>2} {row['tendons']:>2} {row['universe']:<11}" + "".join(f"{row['counts'][c]:>14}" for c in CLASSES)
        )


def _finger(args) -> None:
    if args.design == "index":
        finger = index_finger()
        basis = [ray.tolist() for ray in index_bias_basis()[0]]
    else:
        finger = gripper_designs()[args.design]
        basis = [ray.tolist() for ray in finger.mechanism.sub_bias_forces]
    summary = finger.mechanism.summary()
    angles = range(0, 91, 15)
    if args.design == "index":
        # The index finger bends its flexion joints together: q = (0, α, α, α).
        rows = []
        for alpha in angles:
            q = np.array([0.0, *np.radians([alpha] * 3)])
            rows.append(
                {"alpha_deg": float(alpha), "active_n": finger.hold(q).tolist(), "passive_n": finger.passive_tensions(q).tolist()}
            )
    else:
        rows = tensions_over_bend(finger, angles)
    payload = {
        "design": args.design,
        "active": finger.active.tolist(),
        "passive": finger.passive.tolist(),
        "class": summary["class"],
        "separable": summary["separable"],
        "decoupled": summary["decoupled"],
        "bias_force_basis": basis,
        "tensions": rows,
    }
    if args.simulate:
        payload["simulated"] = _simulated_bends(finger, args.design == "index")
    if args.json:
        _print_json(payload)
        return
    print(f"design {args.design}: class {payload['class']}, separable {payload['separable']}, decoupled {payload['decoupled']}")
    print("active Jacobian [m]:", np.round(finger.active, 6).tolist())
    print("passive Jacobian [m]:", np.round(finger.passive, 6).tolist())
    print("bias-force basis:", [np.round(b, 4).tolist() for b in basis])
    for row in rows:
        print(
            f"  alpha {row['alpha_deg']:5.1f} deg  active {np.round(row['active_n'], 3).tolist()} N"
            f"  passive {np.round(row['passive_n'], 3).tolist()} N"
        )
    for row in payload.get("simulated", []):
        print(
            f"  PyBullet, commanded {row['alpha_deg']:5.1f} deg: rests at {(np.round(row['q_deg'], 3) + 0.0).tolist()} deg,"
            f"  active {np.round(row['active_n'], 3).tolist()} N"
        )


def _simulated_bends(finger, index: bool) -> list[dict]:
    """Free bends of the finger in PyBullet (repro.ozawa.fingers.bullet.bend): the rest posture
    and the tensions at the end, for common bends of 30, 60 and 90°."""
    from repro.ozawa.fingers.bullet import bend  # PyBullet: see _figures

    rows = []
    for alpha in (30.0, 60.0, 90.0):
        target = [0.0, alpha, alpha, alpha] if index else alpha
        run = bend(finger, target, min_tension=INDEX_MIN_TENSION if index else MIN_TENSION).arrays()
        rows.append({"alpha_deg": alpha, "q_deg": np.degrees(run["q"][-1]).tolist(), "active_n": run["active"][-1].tolist(),
                     "passive_n": run["passive"][-1].tolist()})  # fmt: skip
    return rows


def _print_json(payload: dict) -> None:
    print(json.dumps(payload, indent=2, allow_nan=False))


#: The option types of the monopod's physical inputs, with the bounds of the library
#: (:mod:`repro.takuma.leg.model`): the same numbers refuse them here and there.
#: The engines of ``jump --engine``: PyBullet (:mod:`repro.takuma.sim.bullet`, the
#: book's) and MuJoCo (:mod:`repro.takuma.sim.mujoco`).
ENGINES = ("pybullet", "mujoco")
TENSION = _quantity(MIN_WIRE_TENSION, MAX_TENSION, "N")
TENSION_HELP = (f"wire tension [N], in (0, {MAX_TENSION:g}] and at least {MIN_WIRE_TENSION:g}, the force plate's tare "
                "(default: the paper's 10 N)")
FORCE = _quantity(-MAX_TOE_FORCE, MAX_TOE_FORCE, "N")
FORCE_RANGE = f"within ±{MAX_TOE_FORCE:g}"
POSITION = _quantity(-MAX_LENGTH, MAX_LENGTH, "m")
POSITION_HELP = f"pulley position [m] in the convention of Tables 2–3, each coordinate within ±{MAX_LENGTH:g}"
DISTANCE = _quantity(0.0, MAX_LENGTH, "m", low_open=True)
ANGLE = _quantity(-MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, "rad")
ANGLE_RANGE = f"within ±{MAX_JOINT_ANGLE:.4g}"
ROBOT_HELP = "a robot description file (TOML, see the README); default: the paper's monopod"
PULLEYS_HELP = (
    "with --robot: P1…P(N-1) as a JSON list of [x, y] pairs [m] in Σk at the file's reference posture, "
    "or the JSON printed by design --robot (its tension and statics then serve as defaults)"
)


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``python -m repro``: one sub-command per job, each with its ``run`` function."""
    parser = _Parser(prog="python -m repro", description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    figures = commands.add_parser("figures", help="regenerate every figure into figures/")
    figures.add_argument("--out", default=str(REPOSITORY / "figures"), metavar="DIR",
                         help="folder to write into, created if missing (default: figures/ of the repository)")  # fmt: skip
    figures.set_defaults(run=_figures)

    commands.add_parser("table1", help="Table 1 recomputed, as CSV").set_defaults(run=_table1)

    monopod = commands.add_parser("monopod-file", help="write the paper's monopod as a robot description file (TOML)")
    monopod.add_argument("--out", required=True, metavar="PATH", help="the .toml file to write, in an existing folder")
    monopod.set_defaults(run=_monopod_file)

    design = commands.add_parser("design", help="pulley positions for a desired toe force (JSON)")
    design.add_argument("--fx", type=FORCE, default=None, help=f"toe force along Xk [N], {FORCE_RANGE}")
    design.add_argument("--fy", type=FORCE, default=None, help=f"toe force along Yk [N], negative pushes down, {FORCE_RANGE}")
    design.add_argument(
        "--magnitude",
        type=FORCE,
        default=None,
        metavar="F",
        help=f"instead of --fx/--fy: F of Takuma Eq. (4) [N], {FORCE_RANGE}; (Fx, Fy) = -F (cos xi, sin xi)",
    )
    design.add_argument("--xi", type=ANGLE, default=None, help=f"with --magnitude: the direction xi [rad], {ANGLE_RANGE}")
    design.add_argument("--robot", default=None, metavar="FILE", help=ROBOT_HELP)
    design.add_argument(
        "--free",
        type=DISTANCE,
        nargs="+",
        default=None,
        metavar="S",
        help=f"with --robot: the N - 2 free distances [m], each in (0, {MAX_LENGTH:g}] (default: the rule "
        "of repro.takuma.leg.chain.default_free)",
    )
    design.add_argument("--tension", type=TENSION, default=None, help=TENSION_HELP)
    design.add_argument("--statics", choices=STATICS, default="paper")
    p1_help = f"distance of P1 from P0 along t1 [m], in (0, {MAX_LENGTH:g}] (default: the pulleys nearest their links)"
    design.add_argument("--p1-along-t1", type=DISTANCE, default=None, help=p1_help)
    design.set_defaults(run=_design)

    force = commands.add_parser("force", help="toe force of a routing (JSON)")
    force.add_argument("--knee", type=POSITION, nargs=2, default=None, metavar=("XK", "YK"), help=POSITION_HELP)
    force.add_argument("--hip", type=POSITION, nargs=2, default=None, metavar=("XH", "YH"), help=POSITION_HELP)
    force.add_argument("--robot", default=None, metavar="FILE", help=ROBOT_HELP)
    force.add_argument("--pulleys", default=None, metavar="JSON", help=PULLEYS_HELP)
    force.add_argument("--tension", type=TENSION, default=None, help=TENSION_HELP)
    force.add_argument("--statics", choices=STATICS, default=None, help="paper (default) or wire")
    force.set_defaults(run=_force)

    route_parser = commands.add_parser("route", help="a designed tendon Jacobian as a physical routing (Ozawa 2014 §V-A)")
    route_parser.add_argument("--jacobian", required=True,
                              help='tendon Jacobian as JSON rows (or one row), e.g. "[[-1.976,1.255,0.721]]"')  # fmt: skip
    base_radius = _quantity(0.0, MAX_BASE_RADIUS, "m", low_open=True)
    radius_help = f"pulley radius [m] of a unit entry, in (0, {MAX_BASE_RADIUS:g}] (default {DEFAULT_BASE_RADIUS:g} m)"
    route_parser.add_argument("--base-radius", type=base_radius, default=DEFAULT_BASE_RADIUS, metavar="R", help=radius_help)
    route_parser.add_argument("--json", action="store_true")
    route_parser.set_defaults(run=_route)

    classify = commands.add_parser("classify", help="classify a tendon-driven mechanism (Ozawa 2014)")
    limits = f"at most {MAX_DECOMPOSITION_TENDONS} tendons in all and {MAX_JOINTS} joints, entries finite within ±{MAX_ENTRY:g}"
    classify.add_argument("--active", default=None, help=f'active tendon Jacobian as JSON rows, e.g. "[[1,1],[1,-1]]"; {limits}')
    classify.add_argument("--passive", default=None, help="passive tendon Jacobian as JSON rows, on the same joints")
    classify.add_argument("--json", action="store_true")
    classify.set_defaults(run=_classify)

    finger = commands.add_parser("finger", help="a finger design of Ozawa 2014 §VI")
    finger.add_argument("--design", choices=("a", "b", "c", "index"), required=True)
    finger.add_argument("--json", action="store_true")
    finger.add_argument("--simulate", action="store_true", help="also bend the finger in PyBullet (30, 60, 90 deg)")
    finger.set_defaults(run=_finger)

    atlas = commands.add_parser("atlas", help="count every {-1,0,1} mechanism by class")
    atlas.add_argument("--max-joints", type=_count(1, MAX_ATLAS_JOINTS), default=MAX_ATLAS_JOINTS, metavar="N",
                       help=f"largest joint count, 1 to {MAX_ATLAS_JOINTS} (default {MAX_ATLAS_JOINTS})")  # fmt: skip
    atlas.add_argument("--json", action="store_true")
    atlas.set_defaults(run=_atlas)

    jump = commands.add_parser("jump", help="simulate a jump of a routing in PyBullet or MuJoCo")
    jump.add_argument("--knee", type=POSITION, nargs=2, default=None, metavar=("XK", "YK"),
                      help=f"{POSITION_HELP}; each pulley within 50 mm of its link")  # fmt: skip
    jump.add_argument("--hip", type=POSITION, nargs=2, default=None, metavar=("XH", "YH"), help=POSITION_HELP)
    jump.add_argument("--robot", default=None, metavar="FILE", help=f"{ROBOT_HELP}; 3 joints (the simulated monopod)")
    jump.add_argument("--pulleys", default=None, metavar="JSON", help=PULLEYS_HELP)
    jump.add_argument("--tension", type=TENSION, default=None, help=TENSION_HELP)
    jump.add_argument("--engine", choices=ENGINES, default="pybullet",
                      help="pybullet (the book's engine, 1 ms step) or mujoco (its own tendon, 0.25 ms step)")  # fmt: skip
    jump.add_argument("--json", action="store_true", help="print the metrics as JSON")
    jump.add_argument("--gif", default=None, metavar="PATH", help="also write an animation (a .gif in an existing folder)")
    jump.set_defaults(run=_jump)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command in ``argv`` (default ``sys.argv[1:]``); returns the exit status,
    :data:`EXIT_BAD_INPUT` when the input was bad."""
    with warnings.catch_warnings():
        # No warning reaches stderr; a numerical one (an overflow, an invalid value)
        # means the input took a computation out of its range: it ends the command.
        warnings.simplefilter("ignore")
        warnings.simplefilter("error", RuntimeWarning)
        try:
            args = build_parser().parse_args(argv)
            args.run(args)
        except ReproError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        except RuntimeWarning as exc:
            print(f"error: the input takes a computation out of its numerical range ({exc})", file=sys.stderr)
            return EXIT_BAD_INPUT
    return 0
