"""The commands of Ozawa et al. 2014 (``route``, ``classify``, ``finger``, ``atlas``) and
their options."""

from __future__ import annotations

import json
import re

import numpy as np

from repro.cli.shared import _count, _print_json, _quantity
from repro.common.datafiles import strict_json
from repro.common.errors import ReproError
from repro.common.validate import MAX_ENTRY
from repro.ozawa.fingers.model import INDEX_MIN_TENSION, MIN_TENSION, gripper_designs, index_finger
from repro.ozawa.fingers.studies import index_bias_basis, tensions_over_bend
from repro.ozawa.tdm.atlas import MAX_ATLAS_JOINTS, atlas
from repro.ozawa.tdm.mechanism import CLASSES, MAX_DECOMPOSITION_TENDONS, MAX_JOINTS, Mechanism
from repro.ozawa.tdm.routing import DEFAULT_BASE_RADIUS, MAX_BASE_RADIUS


def _route(args) -> None:
    from repro.ozawa.tdm.routing import route  # matplotlib: see repro.cli._figures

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
    from repro.ozawa.fingers.bullet import bend  # PyBullet: see repro.cli._figures

    rows = []
    for alpha in (30.0, 60.0, 90.0):
        target = [0.0, alpha, alpha, alpha] if index else alpha
        run = bend(finger, target, min_tension=INDEX_MIN_TENSION if index else MIN_TENSION).arrays()
        rows.append({"alpha_deg": alpha, "q_deg": np.degrees(run["q"][-1]).tolist(), "active_n": run["active"][-1].tolist(),
                     "passive_n": run["passive"][-1].tolist()})  # fmt: skip
    return rows


def add_commands(commands) -> None:
    """Add ``route``, ``classify``, ``finger`` and ``atlas`` to the sub-parsers ``commands``
    of :func:`repro.cli.build_parser`."""
    route_parser = commands.add_parser("route", help="a designed tendon Jacobian as a physical routing (Ozawa 2014 §V-A)")
    route_parser.add_argument("--jacobian", required=True,
                              help='tendon Jacobian as JSON rows (or one row), e.g. "[[-1.976,1.255,0.721]]"')  # fmt: skip
    base_radius = _quantity(0.0, MAX_BASE_RADIUS, "m", low_open=True)
    radius_help = f"pulley radius [m] of a unit entry, in (0, {MAX_BASE_RADIUS:g}] (default {DEFAULT_BASE_RADIUS:g} m)"
    route_parser.add_argument("--base-radius", type=base_radius, default=DEFAULT_BASE_RADIUS, metavar="R", help=radius_help)
    route_parser.add_argument("--json", action="store_true", help="print the routing as JSON (default: a text table)")
    route_parser.set_defaults(run=_route)

    classify = commands.add_parser("classify", help="classify a tendon-driven mechanism (Ozawa 2014)")
    limits = f"at most {MAX_DECOMPOSITION_TENDONS} tendons in all and {MAX_JOINTS} joints, entries finite within ±{MAX_ENTRY:g}"
    classify.add_argument("--active", default=None, help=f'active tendon Jacobian as JSON rows, e.g. "[[1,1],[1,-1]]"; {limits}')
    classify.add_argument("--passive", default=None, help="passive tendon Jacobian as JSON rows, on the same joints")
    classify.add_argument("--json", action="store_true", help="print the classification as JSON (default: text)")
    classify.set_defaults(run=_classify)

    finger = commands.add_parser("finger", help="a finger design of Ozawa 2014 §VI")
    finger.add_argument("--design", choices=("a", "b", "c", "index"), required=True,
                        help="the designed finger: a, b or c of Ozawa 2014 Fig. 9, or index (the index finger)")  # fmt: skip
    finger.add_argument("--json", action="store_true", help="print the finger's statics as JSON (default: text)")
    finger.add_argument("--simulate", action="store_true", help="also bend the finger in PyBullet (30, 60, 90 deg)")
    finger.set_defaults(run=_finger)

    atlas_parser = commands.add_parser("atlas", help="count every {-1,0,1} mechanism by class")
    atlas_parser.add_argument("--max-joints", type=_count(1, MAX_ATLAS_JOINTS), default=MAX_ATLAS_JOINTS, metavar="N",
                              help=f"largest joint count, 1 to {MAX_ATLAS_JOINTS} (default {MAX_ATLAS_JOINTS})")  # fmt: skip
    atlas_parser.add_argument("--json", action="store_true", help="print the counts as JSON (default: a text table)")
    atlas_parser.set_defaults(run=_atlas)
