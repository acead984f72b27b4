"""The commands of Takuma 2020 (``table1``, ``monopod-file``, ``design``, ``force``,
``jump``, ``plate``) and their options, with the bounds of the library stated in ``--help``."""

from __future__ import annotations

import json
import math
import sys

import numpy as np

from repro.cli.shared import _count, _output_file, _print_json, _quantity, _writing
from repro.common.datafiles import strict_json
from repro.common.errors import ReproError
from repro.common.geometry import distance_to_segment
from repro.common.validate import MAX_JOINT_ANGLE, as_path
from repro.takuma.data import takuma_parameters
from repro.takuma.jump_design import MAX_COM_RANGE, MAX_SIMULATIONS, TOLERANCE_DEG, design_for_jump
from repro.takuma.leg.chain import FRAMES, MAX_CHAIN_JOINTS, force_from_polar, request_in_link_frame
from repro.takuma.leg.chain import forward_force as chain_forward_force
from repro.takuma.leg.construction import MIN_BUILDABLE_SEGMENT, MIN_SEGMENT
from repro.takuma.leg.construction import design as chain_design
from repro.takuma.leg.design import check_on_links
from repro.takuma.leg.model import MAX_LENGTH, MAX_TENSION, MAX_TOE_FORCE, check_tension, joint_positions
from repro.takuma.leg.model import MIN_TENSION as MIN_WIRE_TENSION
from repro.takuma.leg.statics import STATICS, forward_force
from repro.takuma.paper.tables import routing_points, table1, table_coordinates
from repro.takuma.sim.scene import MOUNTS

#: The option types of the monopod's physical inputs, with the bounds of the library
#: (:mod:`repro.takuma.leg.model`): the same numbers refuse them here and there.
#: The engines of ``jump --engine``: PyBullet (:mod:`repro.takuma.sim.bullet`, the
#: book's) and MuJoCo (:mod:`repro.takuma.sim.mujoco`).
ENGINES = ("pybullet", "mujoco")
#: Exit status of ``design --for-jump`` when the refined routing's push misses the
#: request by more than the tolerance (the output says so: ``met`` false).
EXIT_NOT_MET = 1
TENSION = _quantity(MIN_WIRE_TENSION, MAX_TENSION, "N")
TENSION_HELP = (
    f"wire tension [N], in (0, {MAX_TENSION:g}] and at least {MIN_WIRE_TENSION:g}, the force plate's tare "
    "(default: the paper's 10 N)"
)
FORCE = _quantity(-MAX_TOE_FORCE, MAX_TOE_FORCE, "N")
FORCE_RANGE = f"within ±{MAX_TOE_FORCE:g}"
POSITION = _quantity(-MAX_LENGTH, MAX_LENGTH, "m")
POSITION_HELP = f"pulley position [m] in the convention of Tables 2–3, each coordinate within ±{MAX_LENGTH:g}"
DISTANCE = _quantity(0.0, MAX_LENGTH, "m", low_open=True)
ANGLE = _quantity(-MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, "rad")
ANGLE_RANGE = f"within ±{MAX_JOINT_ANGLE:.4g}"
ROBOT_HELP = "a robot description file (TOML, see the README); default: the paper's monopod"
STATICS_HELP = (
    "wire (default): the first-principles statics of the wire, -T dL/dtheta; paper: Takuma Eq. (2) "
    "with its printed sign reversed, which the book shows wrong (chapter The monopod model)"
)
PULLEYS_HELP = (
    "with --robot: P1…P(N-1) as a JSON list of [x, y] pairs [m] in Σk at the file's reference posture, "
    "or the JSON printed by design --robot (its tension and statics then serve as defaults)"
)


def _jump(args) -> None:
    gif = None if args.gif is None else _output_file(args.gif, "--gif", ".gif")
    params, body, points, tension = _jump_inputs(args)
    if gif is not None and len(points) != 4:
        raise ReproError(f"--gif draws a leg of 3 joints (the monopod's animation); {args.robot} has {len(points) - 1}: "
                         "leave --gif out")  # fmt: skip
    result, trajectory = _simulate(params, body, points, tension, args.engine)
    if gif is not None:
        from repro.takuma.report.jump_figures import jump_gif  # matplotlib: see repro.cli._figures

        # A robot file's leg is drawn as its file states it (links, heel) and its reaction with its own mass.
        drawn = {}
        if args.robot is not None:
            robot = _load_robot(args.robot)
            drawn = {"params": robot.monopod_parameters(), "total_mass": float(sum(robot.masses))}
        with _writing(gif, "--gif"):
            jump_gif(trajectory, gif, "jump", routing=points, **drawn)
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
            raise ReproError(f"{args.command} needs --knee and --hip (or --robot FILE with --pulleys)")
        params = takuma_parameters()
        points = routing_points(params, args.knee, args.hip)
        check_on_links(points, joint_positions(params.jump_posture, params.lengths)[:3])
        return params, None, points, params.tension_or_own(args.tension)
    robot, pulleys, tension, _ = _robot_routing(args, args.command)
    leg = robot.linkage()  # refuses a file the simulation cannot build, naming file and key
    points = robot.chain.points_from_k(pulleys)
    _check_reaches(robot, points)
    return leg, None, points, tension


def _plate(args) -> None:
    """The virtual force plate (trunk clamped, the foot on the plate: ``--mount``) in ``--engine``,
    beside the toe force the wire statics predicts for the routing."""
    params, body, points, tension = _jump_inputs(args)
    if args.robot is not None:
        static = chain_forward_force(_load_robot(args.robot).chain, points, "wire", tension)
    else:
        static = forward_force(points, params.jump_posture, params.lengths, tension, "wire")
    if args.engine == "mujoco":  # imported here, as in _simulate
        from repro.takuma.sim.mujoco import force_plate
    else:
        from repro.takuma.sim.bullet import force_plate
    from repro.takuma.sim.scene import Actuator

    extra = {} if body is None else {"body": body}
    fx, fy = force_plate(params, points, mount=args.mount, actuator=Actuator(tension=tension), **extra)
    result = {"engine": args.engine, "mount": args.mount, "tension": tension, "fx": fx, "fy": fy,
              "static_fx": static.fx, "static_fy": static.fy}  # fmt: skip
    if args.json:
        _print_json(result)
    else:
        for key, value in result.items():
            print(f"{key:22s} {value if isinstance(value, str) else f'{value:.4g}'}")


def _simulate(params, body, points, tension: float, engine: str = "pybullet"):
    """One jump of the routing ``points`` in ``engine`` (PyBullet, the book's, or MuJoCo)."""
    # Imported here, as in repro.cli._figures: neither engine is loaded until a jump asks for it.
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


def _design(args) -> int | None:
    _refuse_jump_options(args)
    force = _requested_force(args)
    if args.robot is not None:
        return _design_robot(args, force)
    if args.for_jump:
        raise ReproError("--for-jump needs --robot FILE (the paper's monopod: python -m repro monopod-file --out FILE)")
    if args.free is not None:
        raise ReproError("--free needs --robot FILE (the paper's monopod takes --p1-along-t1)")
    # The paper's monopod is its robot file: one construction, one search (design --robot on
    # the file monopod-file writes prints the same routing, to the last digit).
    params = takuma_parameters()
    free = None if args.p1_along_t1 is None else [args.p1_along_t1]
    design = _chain_design(_monopod_chain(), force, args, free)
    knee, hip = table_coordinates(params, design.points)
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
            "p1_along_t1": float(design.free[0]),
            "gaps_mm": (design.gaps() * 1e3).tolist(),
            "force_world": (design.chain.foot_rotation() @ design.force).tolist(),
        }
    )


def _monopod_chain():
    import tomllib

    from repro.takuma.leg.robotfile import robot_from_dict
    from repro.takuma.paper.monopod import monopod_toml

    return robot_from_dict(tomllib.loads(monopod_toml()), "the paper's monopod").chain


def _chain_design(chain, force, args, free):
    polar = args.magnitude is not None
    return chain_design(
        chain,
        None if polar else force,
        polar=(args.magnitude, args.xi) if polar else None,
        statics=args.statics,
        tension=args.tension,
        free=free,
        frame=args.frame,
        min_segment=args.min_segment,
    )


def _design_robot(args, force) -> int | None:
    if args.p1_along_t1 is not None:
        raise ReproError("with --robot the free distances are given as --free S1 … (N − 2 of them)")
    robot = _load_robot(args.robot)
    if args.for_jump:
        return _design_for_jump(args, robot, force)
    _print_json({"robot": robot.name, **_design_dict(_chain_design(robot.chain, force, args, args.free))})


def _refuse_jump_options(args) -> None:
    """Refuse the options of ``design --for-jump`` without it."""
    given = [name for name, value in (("--engine", args.engine), ("--json", args.json or None),
                                      ("--max-simulations", args.max_simulations), ("--tolerance", args.tolerance),
                                      ("--com-range", args.com_range))
             if value is not None]  # fmt: skip
    if given and not args.for_jump:
        raise ReproError(f"{', '.join(given)} {'needs' if len(given) == 1 else 'need'} --for-jump "
                         "(design --robot FILE ... --for-jump)")  # fmt: skip


def _design_for_jump(args, robot, force) -> int | None:
    """``design --robot FILE --for-jump``: the static design, the routing refined with the
    simulation (:func:`repro.takuma.jump_design.design_for_jump`) and both simulated pushes."""
    if args.magnitude is not None:
        polar = (args.magnitude, args.xi)
    else:  # (Fx, Fy) in Σk = −F (cos ξ, sin ξ)
        fx, fy = request_in_link_frame(robot.chain, force, args.frame)
        polar = (math.hypot(fx, fy), math.atan2(-fy, -fx))
    result = design_for_jump(
        robot, polar, statics=args.statics, tension=args.tension, free=args.free, min_segment=args.min_segment,
        engine=args.engine or "pybullet", tolerance_deg=TOLERANCE_DEG if args.tolerance is None else args.tolerance,
        max_simulations=MAX_SIMULATIONS if args.max_simulations is None else args.max_simulations,
        com_range=args.com_range,
    )  # fmt: skip
    printed = {
        "robot": robot.name,
        "engine": result.engine,
        "requested_push_deg": result.requested_push_deg,
        "tolerance_deg": result.tolerance_deg,
        "met": result.met,
        "simulations": result.simulations,
        "static": {"magnitude": result.request[0], "xi": result.request[1], "push_deg": result.static_push_deg,
                   **_design_dict(result.static)},
        "refined": {"magnitude": result.designed_for[0], "xi": result.designed_for[1], "push_deg": result.refined_push_deg,
                    "com_shift": result.com_shift, "base_com": None if result.base_com is None else list(result.base_com),
                    **_design_dict(result.refined)},
    }  # fmt: skip
    if args.json:
        _print_json(printed)
        return None if result.met else EXIT_NOT_MET
    print(f"robot {robot.name}, {result.engine}: requested push {result.requested_push_deg:.2f} deg from vertical "
          f"(+ towards the toe), tolerance {result.tolerance_deg:g} deg")  # fmt: skip
    for name in ("static", "refined"):
        part = printed[name]
        push = "no lift-off" if part["push_deg"] is None else f"{part['push_deg']:.2f} deg"
        print(f"{name:8s} designed for F = {part['magnitude']:.4g} N, xi = {part['xi']:.6g} rad "
              f"({math.degrees(part['xi']):.2f} deg): simulated push {push}")  # fmt: skip
        print(f"{'':8s} pulleys {json.dumps(part['pulleys'])}")
    if result.base_com is not None:
        print(f"{'':8s} with the trunk's centre of mass moved {result.com_shift * 1e3:+.2f} mm along its x: "
              f"links[0].com = {json.dumps(list(result.base_com))} m (state it in the file to rerun this jump)")  # fmt: skip
    verdict = "met" if result.met else "NOT met: the refined routing is the nearest tried"
    print(f"{verdict} after {result.simulations} simulated jumps (bound {args.max_simulations or MAX_SIMULATIONS})")
    return None if result.met else EXIT_NOT_MET


def _design_dict(design) -> dict:
    """What ``design --robot`` prints of a routing (``jump --pulleys`` reads it back)."""
    return {
        "statics": design.statics,
        "fx": float(design.force[0]),
        "fy": float(design.force[1]),
        "tension": design.tension,
        "pulleys": design.pulleys_k.tolist(),
        "radii_mm": (design.radii * 1e3).tolist(),
        "moment_arms_mm": (design.arms * 1e3).tolist(),
        "free": design.free.tolist(),
        "gaps_mm": (design.gaps() * 1e3).tolist(),
        "orientations": list(design.orientations),
        "force_world": (design.chain.foot_rotation() @ design.force).tolist(),
    }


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
        statics = args.statics or "wire"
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
        or not all(isinstance(p, list) and len(p) == 2 and all(type(v) in (int, float) for v in p) for p in value)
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
    statics = getattr(args, "statics", None) or defaults.get("statics", "wire")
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


def add_commands(commands) -> None:
    """Add ``table1``, ``monopod-file``, ``design`` and ``force`` to the sub-parsers
    ``commands`` of :func:`repro.cli.build_parser` (``jump`` is :func:`add_jump_command`)."""
    commands.add_parser("table1", help="Table 1 recomputed, as CSV").set_defaults(run=_table1)

    monopod = commands.add_parser("monopod-file", help="write the paper's monopod as a robot description file (TOML)")
    monopod.add_argument("--out", required=True, metavar="PATH", help="the .toml file to write, in an existing folder")
    monopod.set_defaults(run=_monopod_file)

    _add_design_command(commands)

    force = commands.add_parser("force", help="toe force of a routing (JSON)")
    force.add_argument("--knee", type=POSITION, nargs=2, default=None, metavar=("XK", "YK"), help=POSITION_HELP)
    force.add_argument("--hip", type=POSITION, nargs=2, default=None, metavar=("XH", "YH"), help=POSITION_HELP)
    force.add_argument("--robot", default=None, metavar="FILE", help=ROBOT_HELP)
    force.add_argument("--pulleys", default=None, metavar="JSON", help=PULLEYS_HELP)
    force.add_argument("--tension", type=TENSION, default=None, help=TENSION_HELP)
    force.add_argument("--statics", choices=STATICS, default=None,
                       help=STATICS_HELP + " (default: the design's, when --pulleys is design's output; else wire)")  # fmt: skip
    force.set_defaults(run=_force)


def _add_design_command(commands) -> None:
    design = commands.add_parser("design", help="pulley positions for a desired toe force (JSON)")
    design.add_argument("--fx", type=FORCE, default=None, help=f"toe force along X of --frame [N], {FORCE_RANGE}")
    design.add_argument("--fy", type=FORCE, default=None,
                        help=f"toe force along Y of --frame [N], {FORCE_RANGE}; negative pushes along -Y (down in the "
                        "world frame; in the link frame only when the last link lies flat)")  # fmt: skip
    design.add_argument("--frame", choices=FRAMES, default="link",
                        help="the frame of --fx/--fy: link (default), the last link's frame Sigma_k (Xk along it); "
                        "world, the base's frame Sigma_0 (Y0 up); --magnitude/--xi are always in the link frame")  # fmt: skip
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
        help=f"with --robot: the N - 2 free distances [m], each in (0, {MAX_LENGTH:g}]; every tangent orientation is "
        "still searched (default: the search over them too, for the pulleys nearest their links)",
    )
    design.add_argument("--min-segment", type=_quantity(MIN_SEGMENT, MAX_LENGTH, "m"), default=MIN_BUILDABLE_SEGMENT,
                        metavar="M", help=f"shortest wire segment admitted [m], in [{MIN_SEGMENT:g}, {MAX_LENGTH:g}] "
                        f"(default {MIN_BUILDABLE_SEGMENT:g}: two pin pulleys closer than that touch)")  # fmt: skip
    design.add_argument("--tension", type=TENSION, default=None, help=TENSION_HELP)
    design.add_argument("--statics", choices=STATICS, default="wire", help=STATICS_HELP)
    p1_help = f"distance of P1 from P0 along t1 [m], in (0, {MAX_LENGTH:g}] (default: the pulleys nearest their links)"
    design.add_argument("--p1-along-t1", type=DISTANCE, default=None, help=p1_help)
    _add_jump_design_options(design)
    design.set_defaults(run=_design)


def _add_jump_design_options(design) -> None:
    design.add_argument("--for-jump", action="store_true",
                        help="with --robot: refine the routing with simulated jumps until the jump's push angle (the "
                        "ground's impulse from firing to lift-off, deg from vertical, + towards the toe) is within "
                        "--tolerance of the request's, 90 deg - xi: the static request is pre-compensated (its direction, "
                        "then its size, varied; free distances, posture and masses kept). Prints the static design, the "
                        "refined one and both simulated pushes; 'jump --robot FILE --pulleys' with the refined pulleys "
                        f"reruns its jump. Exit status {EXIT_NOT_MET} when the bound on simulations is reached first "
                        "(the nearest routing tried is printed)")  # fmt: skip
    design.add_argument("--engine", choices=ENGINES, default=None,
                        help="with --for-jump: the simulation, pybullet (default, the book's) or mujoco")  # fmt: skip
    design.add_argument("--tolerance", type=_quantity(0.0, 90.0, "deg", low_open=True), default=None, metavar="DEG",
                        help="with --for-jump: largest miss of the push angle [deg], in (0, 90] "
                        f"(default {TOLERANCE_DEG:g})")  # fmt: skip
    design.add_argument("--max-simulations", type=_count(1, 1000), default=None, metavar="N",
                        help=f"with --for-jump: most jumps simulated, in [1, 1000] (default {MAX_SIMULATIONS})")  # fmt: skip
    design.add_argument("--com-range", type=_quantity(0.0, MAX_COM_RANGE, "m", low_open=True), default=None, metavar="M",
                        help="with --for-jump: where direction and size cannot meet the request, also move the trunk's "
                        f"centre of mass (the first link's) along its x within +-M m, M in (0, {MAX_COM_RANGE:g}] "
                        "(default: never moved); the one used is printed, as links[0].com for the robot file")  # fmt: skip
    design.add_argument("--json", action="store_true", help="with --for-jump: print the result as JSON (default: text)")


def _add_routing_options(parser) -> None:
    """The routing that ``jump`` and ``plate`` simulate: the paper's monopod's knee and hip, or a
    robot file with its pulleys, and the tension."""
    parser.add_argument("--knee", type=POSITION, nargs=2, default=None, metavar=("XK", "YK"),
                        help=f"{POSITION_HELP}; each pulley within 50 mm of its link")  # fmt: skip
    parser.add_argument("--hip", type=POSITION, nargs=2, default=None, metavar=("XH", "YH"), help=POSITION_HELP)
    parser.add_argument("--robot", default=None, metavar="FILE", help=f"{ROBOT_HELP}; N = 2 to {MAX_CHAIN_JOINTS} joints")
    parser.add_argument("--pulleys", default=None, metavar="JSON", help=PULLEYS_HELP)
    parser.add_argument("--tension", type=TENSION, default=None, help=TENSION_HELP)


def add_jump_command(commands) -> None:
    """Add ``jump`` and ``plate`` (the simulations) to the sub-parsers ``commands`` of :func:`repro.cli.build_parser`."""
    jump = commands.add_parser("jump", help="simulate a jump of a routing in PyBullet or MuJoCo")
    _add_routing_options(jump)
    jump.add_argument("--engine", choices=ENGINES, default="pybullet",
                      help="pybullet (the book's engine, 1 ms step) or mujoco (its own tendon, 0.25 ms step)")  # fmt: skip
    jump.add_argument("--json", action="store_true", help="print the metrics as JSON")
    jump.add_argument("--gif", default=None, metavar="PATH", help="also write an animation (a .gif in an existing folder)")
    jump.set_defaults(run=_jump)

    plate = commands.add_parser("plate", help="the virtual force plate under a routing, in PyBullet or MuJoCo (JSON)")
    _add_routing_options(plate)
    plate.add_argument("--engine", choices=ENGINES, default="pybullet", help="pybullet (the book's engine) or mujoco")
    plate.add_argument("--mount", choices=MOUNTS, default="welded",
                       help="welded (default): the foot bolted to the plate; resting: standing on it")  # fmt: skip
    plate.add_argument("--json", action="store_true", help="print the reading as JSON")
    plate.set_defaults(run=_plate)
