"""The simulated experiments on Ozawa's fingers (§VI) in PyBullet, each beside the
quasi-static model: free bends, unequal springs, the grippers closing on a
cylinder, the index finger in free motion, under a fingertip force and blocked
by an object, and the grippers with bare pins.
"""

from __future__ import annotations

import numpy as np

from repro.common.bullet import pybullet
from repro.common.errors import InvalidInputError
from repro.common.memo import disk_cached
from repro.common.validate import as_bounded, as_count, describe
from repro.ozawa.fingers.bullet import FingerWorld, Run, bend
from repro.ozawa.fingers.model import INDEX_MIN_TENSION, constraint_error, gripper_designs, index_finger
from repro.ozawa.fingers.scene import GRASP_CYLINDER, HOLD_TIME, MAX_SIZE, MIN_SIZE, RAMP_TIME, Body, Cylinder, ramp
from repro.ozawa.fingers.studies import (
    check_angle_deg,
    check_angles_deg,
    check_forces,
    check_min_tension,
    check_pin_distances,
    index_contact,
    robustness,
    robustness_cases,
)

#: Most simulated runs (or, in one run, force levels and targets) one table function
#: starts: each costs about half a second to a second here, and the book's largest
#: table has twelve.
MAX_RUNS = 100


@disk_cached
def free_bend_table(angles_deg=(30.0, 60.0, 90.0)) -> list[dict]:
    """Each gripper bent in free space: the simulated rest posture and active tensions
    beside the quasi-static ones (:meth:`Finger.hold <repro.ozawa.fingers.model.Finger.hold>`), and where the two part: the
    largest lag of the moving finger behind the equilibrium of the command of the
    moment (``lag_deg``) and the largest max q − min q while it moves
    (``moving_constraint_error_deg``), dynamics that the statics leaves out.
    At most :data:`MAX_RUNS` angles (three runs each)."""
    angles_deg = check_angles_deg(angles_deg, "angles_deg", MAX_RUNS // 3).tolist()
    rows = []
    for name, finger in gripper_designs().items():
        for alpha in angles_deg:
            run = bend(finger, alpha).arrays()
            q, active = run["q"][-1], run["active"][-1]
            held = finger.hold(np.full(3, np.radians(alpha)))
            lag = max(np.abs(qk - finger.equilibrium(u)).max() for qk, u in zip(run["q"], run["command"]))
            rows.append({"design": name, "alpha_deg": float(alpha), "q_sim_deg": np.degrees(q).round(3).tolist(),
                         "posture_error_deg": float(np.degrees(np.abs(q - np.radians(alpha)).max())),
                         "active_sim_n": active.round(3).tolist(), "active_quasi_static_n": held.round(3).tolist(),
                         "tension_error_n": float(np.abs(active - held).max()), "lag_deg": float(np.degrees(lag)),
                         "moving_constraint_error_deg": float(np.degrees(np.ptp(run["q"], axis=1).max()))})  # fmt: skip
    return rows


@disk_cached
def robustness_table(alpha_deg: float = 45.0, spread: float = 0.2) -> list[dict]:
    """The cases of :func:`repro.ozawa.fingers.studies.robustness` simulated: the perturbed finger under
    the nominal finger's command, its rest posture beside the quasi-static one."""
    quasi_static = {(r["design"], r["case"]): r for r in robustness(alpha_deg, spread)}
    rows = []
    for name, case, nominal, variant in robustness_cases(spread):
        row = quasi_static[(name, case)]
        q = bend(variant, alpha_deg, model=nominal).arrays()["q"][-1]
        rows.append({"design": name, "case": case, "q_sim_deg": np.degrees(q).round(3).tolist(),
                     "q_quasi_static_deg": row["q_deg"],
                     "constraint_error_sim_deg": float(np.degrees(constraint_error(q))),
                     "constraint_error_quasi_static_deg": row["constraint_error_deg"],
                     "difference_deg": float(np.abs(np.degrees(q) - np.array(row["q_deg"])).max())})  # fmt: skip
    return rows


def first_contacts(run: Run, joints: int) -> list[float | None]:
    """Time (s) at which each phalanx first touches the obstacle (None: never)."""
    if not isinstance(run, Run):
        raise InvalidInputError(f"run must be a Run, got {describe(run)}")
    joints = as_count(joints, "joints", 1, 4)
    links = {link for touching in run.contacts for link in touching}
    if links and not (links <= set(range(joints)) and len(run.time) == len(run.contacts)):
        raise InvalidInputError(f"run has contacts of links {sorted(links)}, not of a finger of {joints} joints")
    times: list[float | None] = [None] * joints
    for time, touching in zip(run.time, run.contacts):
        for link in touching:
            if times[link] is None:
                times[link] = float(time)
    return times


@disk_cached
def grasp_table(target_deg: float = 90.0, cylinder: Cylinder = GRASP_CYLINDER) -> tuple[list[dict], dict]:
    """Each gripper closing on the cylinder under the command of a free ``target_deg``
    bend.  Rows: rest posture, which phalanx touched when, final tensions, and the
    check that the rest posture is the unilateral quasi-static equilibrium under the
    contact torques measured in the simulation.  Also returns the runs."""
    target_deg = check_angle_deg(target_deg, "target_deg")
    if not isinstance(cylinder, Cylinder):
        raise InvalidInputError(f"cylinder must be a Cylinder, got {describe(cylinder)}")
    rows, runs = [], {}
    for name, finger in gripper_designs().items():
        run = bend(finger, target_deg, cylinder=cylinder)
        data = run.arrays()
        q, torque = data["q"][-1], data["contact_torque"][-1]
        command = finger.command_for(np.full(3, np.radians(target_deg)))
        predicted = finger.equilibrium(command, torque, unilateral=True)
        rows.append({"design": name, "q_deg": np.degrees(q).round(2).tolist(),
                     "first_contact_s": [None if t is None else round(t, 3) for t in first_contacts(run, 3)],
                     "active_n": data["active"][-1].round(2).tolist(), "passive_n": data["passive"][-1].round(2).tolist(),
                     "contact_torque_nm": (torque.round(4) + 0.0).tolist(),
                     "quasi_static_error_deg": float(np.degrees(np.abs(predicted - q).max()))})  # fmt: skip
        runs[name] = run
    return rows, runs


@disk_cached
def index_free_motion(commanded_deg=(10.0, 20.0, 35.0, 35.0)) -> dict:
    """The index finger bent in free space: simulated rest posture against the command
    (four joint angles, deg)."""
    commanded = check_angles_deg(commanded_deg, "commanded_deg")
    if commanded.size != 4:
        raise InvalidInputError(f"commanded_deg must be the index finger's 4 joint angles, got {commanded.size}")
    finger = index_finger()
    q = bend(finger, commanded_deg).arrays()["q"][-1]
    return {"commanded_deg": list(commanded_deg), "q_sim_deg": np.degrees(q).round(4).tolist(),
            "pip_minus_dip_deg": float(np.degrees(q[2] - q[3])),
            "error_deg": float(np.degrees(np.abs(q - np.radians(commanded_deg)).max()))}  # fmt: skip


#: Each fingertip force level of the Fig. 9 study is held this long (s).
LEVEL_TIME = 1.5


@disk_cached
def index_fingertip(forces=(0.0, 0.5, 1.0, 1.5, 2.0), bend_deg: float = 30.0,
                    min_tension: float = INDEX_MIN_TENSION) -> tuple[list[dict], Run]:  # fmt: skip
    """Fig. 9 (b → c) in PyBullet: the finger bent to (0, bend, bend, bend), then a
    fingertip force against flexion raised in steps; the rest posture at each level
    beside the quasi-static :func:`repro.ozawa.fingers.studies.index_contact`.
    At most :data:`MAX_RUNS` force levels (one run of 1.5 s each)."""
    forces = check_forces(forces, MAX_RUNS).tolist()
    bend_deg, min_tension = check_angle_deg(bend_deg, "bend_deg"), check_min_tension(min_tension)
    finger = index_finger()
    q0 = np.array([0.0, *np.radians([bend_deg] * 3)])
    start = finger.command_for(np.zeros(4), min_tension)
    end = finger.command_for(q0, min_tension)
    settle = RAMP_TIME + HOLD_TIME

    def load(t):
        return 0.0 if t < settle else forces[min(int((t - settle) / LEVEL_TIME), len(forces) - 1)]

    with FingerWorld(finger) as world:
        world.reset(np.zeros(4))
        run = world.run(ramp(start, end, RAMP_TIME), settle + LEVEL_TIME * len(forces), tip_force=load)
    data = run.arrays()
    quasi_static = index_contact(forces, bend_deg, min_tension=min_tension)
    rows = []
    for level, (force, expected) in enumerate(zip(forces, quasi_static)):
        index = int(np.searchsorted(data["time"], settle + LEVEL_TIME * (level + 1) - 1e-9)) - 1
        q = np.degrees(data["q"][index])
        rows.append({"force_n": force, "mp_sim_deg": float(q[1]), "pip_sim_deg": float(q[2]), "dip_sim_deg": float(q[3]),
                     "mp_qs_deg": expected["mp_deg"], "pip_qs_deg": expected["pip_deg"], "dip_qs_deg": expected["dip_deg"],
                     "abduction_sim_deg": float(q[0]),
                     "difference_deg": float(max(abs(q[1] - expected["mp_deg"]), abs(q[2] - expected["pip_deg"]),
                                                 abs(q[3] - expected["dip_deg"])))})  # fmt: skip
    return rows, run


def fingertip_obstacle(bend_deg: float = 30.0, radius: float = 0.010, gap: float = 5e-4, body: Body | None = None) -> Cylinder:
    """A cylinder just in front of the index fingertip's pad (``gap`` m away, 4 mm back
    from the tip) at the posture (0, bend, bend, bend): what the fingertip of Fig. 9(c)
    meets when the finger flexes further.  ``radius`` in [:data:`~repro.ozawa.fingers.scene.MIN_SIZE`,
    :data:`~repro.ozawa.fingers.scene.MAX_SIZE`] m, ``gap`` in [0, :data:`~repro.ozawa.fingers.scene.MAX_SIZE`] m."""
    bend_deg = check_angle_deg(bend_deg, "bend_deg")
    radius = as_bounded(radius, "radius", MIN_SIZE, MAX_SIZE, " m")
    gap = as_bounded(gap, "gap", 0.0, MAX_SIZE, " m")
    body = Body() if body is None else body
    if not isinstance(body, Body):
        raise InvalidInputError(f"body must be a Body, got {describe(body)}")
    angles = np.cumsum(np.radians([bend_deg] * 3))
    tip = np.sum(np.array(body.lengths)[:, None] * np.column_stack((np.cos(angles), np.sin(angles))), axis=0)
    along = np.array([np.cos(angles[-1]), np.sin(angles[-1])])
    palm = np.array([-along[1], along[0]])
    centre = tip - 0.004 * along + palm * (radius + body.thickness / 2 + gap)
    return Cylinder(float(centre[0]), float(centre[1]), radius)


@disk_cached
def index_fingertip_contact(targets_deg=(30.0, 35.0, 40.0, 50.0, 60.0), bend_deg: float = 30.0,
                            min_tension: float = INDEX_MIN_TENSION) -> tuple[list[dict], Run]:  # fmt: skip
    """Fig. 9(c) with a real contact: the index finger bent freely to (0, bend, bend, bend)
    next to an obstacle that its fingertip then meets, while the command keeps asking
    for a common bend of each target in turn (ramped over 0.5 s, held 1 s).  Rows:
    the rest posture at each target and the check that it is the unilateral
    quasi-static equilibrium under the contact torques measured in the simulation.
    At most :data:`MAX_RUNS` targets (1.5 s of the run each)."""
    targets_deg = check_angles_deg(targets_deg, "targets_deg", MAX_RUNS).tolist()
    bend_deg, min_tension = check_angle_deg(bend_deg, "bend_deg"), check_min_tension(min_tension)
    finger = index_finger()
    commands = [finger.command_for(np.array([0.0, *np.radians([t] * 3)]), min_tension) for t in targets_deg]
    start = finger.command_for(np.zeros(4), min_tension)
    first = RAMP_TIME + HOLD_TIME
    level = RAMP_TIME + 1.0

    def command(t):
        if t < first:
            return ramp(start, commands[0], RAMP_TIME)(t)
        k = min(int((t - first) / level), len(commands) - 2)
        return ramp(commands[k], commands[k + 1], RAMP_TIME)(t - first - k * level)

    with FingerWorld(finger, cylinder=fingertip_obstacle(bend_deg)) as world:
        world.reset(np.zeros(4))
        run = world.run(command, first + level * (len(commands) - 1))
    data = run.arrays()
    rows = []
    for k, target in enumerate(targets_deg):
        # The end of the free bend (k = 0) or of target k's hold.
        index = int(np.searchsorted(data["time"], first + level * k - 1e-9)) - 1
        q, torque = data["q"][index], data["contact_torque"][index]
        predicted = finger.equilibrium(commands[k], torque, unilateral=True)
        rows.append({"commanded_deg": float(target), "mp_deg": float(np.degrees(q[1])), "pip_deg": float(np.degrees(q[2])),
                     "dip_deg": float(np.degrees(q[3])), "touching": bool(run.contacts[index]),
                     "contact_torque_nm": (torque.round(4) + 0.0).tolist(), "min_active_n": float(data["active"][index].min()),
                     "quasi_static_error_deg": float(np.degrees(np.abs(predicted - q).max()))})  # fmt: skip
    return rows, run


#: A run counts as at rest when no joint moves faster than this at its end (rad/s).
REST_SPEED = 1e-3


@disk_cached
def pin_bend_table(pin_distances=(0.0025, 0.005), angles_deg=(30.0, 45.0)) -> list[dict]:
    """The grippers with bare pins instead of pulleys, in PyBullet, under the command that
    holds a common bend α with pulleys (ramped 0.5 s, held 1 s).  Rows: where the
    finger ends, how far from q1 = q2 = q3, whether it is at rest, and — from the pin
    statics (:func:`repro.ozawa.fingers.pins.pin_stiffness`) at that posture — the unbalanced
    torque and the smallest joint stiffness: a finger at rest must sit where both
    say it is a stable equilibrium; and the smallest and largest angle between the
    pins of a crossing (:func:`repro.ozawa.fingers.pins.pin_spreads`; 0°: the pins meet, 180°:
    the tendon runs through the joint's axis), where a finger that ran away stops.
    At most :data:`MAX_RUNS` runs (three per distance and angle)."""
    from repro.ozawa.fingers.pins import pin_spreads, pin_stiffness

    pin_distances = check_pin_distances(pin_distances, MAX_RUNS).tolist()
    angles_deg = check_angles_deg(angles_deg, "angles_deg", MAX_RUNS).tolist()
    reach = min(Body().lengths) / 2  # FingerWorld's bound: both pins of a joint on their links
    if max(pin_distances) > reach:
        raise InvalidInputError(f"pin_distances must be at most half the shortest phalanx, {reach:g} m, "
                                f"got {max(pin_distances):g} m")  # fmt: skip
    if 3 * len(pin_distances) * len(angles_deg) > MAX_RUNS:
        raise InvalidInputError(f"{len(pin_distances)} pin distances × {len(angles_deg)} angles × 3 designs "
                                f"are more than {MAX_RUNS} runs")  # fmt: skip
    rows = []
    for name, finger in gripper_designs().items():
        for distance in pin_distances:
            for alpha in angles_deg:
                start = finger.command_for(np.zeros(3))
                end = finger.command_for(np.full(3, np.radians(alpha)))
                with FingerWorld(finger, pins=distance) as world:
                    world.reset(np.zeros(3))
                    run = world.run(ramp(start, end, RAMP_TIME), RAMP_TIME + 1.0)
                data = run.arrays()
                q = data["q"][-1]
                speed = float(np.abs(data["q"][-1] - data["q"][-2]).max() / (data["time"][-1] - data["time"][-2]))
                stiffness, torque = pin_stiffness(finger, q, end, distance)
                tendons = np.vstack((finger.active, finger.passive))
                spreads = np.degrees(pin_spreads(tendons, q, distance))
                rows.append({"design": name, "pin_distance_mm": distance * 1e3, "alpha_deg": float(alpha),
                             "q_sim_deg": np.degrees(q).round(2).tolist(),
                             "constraint_error_deg": float(np.degrees(constraint_error(q))),
                             "at_rest": speed < REST_SPEED, "unbalanced_torque_nm": float(np.abs(torque).max()),
                             "smallest_stiffness": float(np.linalg.eigvalsh(stiffness).min()),
                             "pin_spread_min_deg": float(spreads.min()), "pin_spread_max_deg": float(spreads.max())})  # fmt: skip
    return rows


@disk_cached
def fingertip_press_table(bend_deg: float = 30.0, targets_deg=(45.0, 60.0)) -> list[dict]:
    """§III-B in PyBullet: each finger (the UF-TDM alone, and the grippers) starts at rest
    at the common bend ``bend_deg`` with a cylinder just in front of its fingertip pad
    (:func:`fingertip_obstacle`), and the command then asks for each target bend
    (ramped 0.5 s, held 1 s; a fresh run per target).  A fingertip grasp holds if the
    finger comes to rest pressing the object with its distal phalanx alone.
    At most :data:`MAX_RUNS` runs (four per target)."""
    from repro.ozawa.fingers.model import uf_alone

    bend_deg = check_angle_deg(bend_deg, "bend_deg")
    targets_deg = check_angles_deg(targets_deg, "targets_deg", MAX_RUNS // 4).tolist()
    rows = []
    for target in targets_deg:
        for finger in (uf_alone(), *gripper_designs().values()):
            q0 = np.full(3, np.radians(bend_deg))
            start, end = finger.command_for(q0), finger.command_for(np.full(3, np.radians(target)))
            with FingerWorld(finger, cylinder=fingertip_obstacle(bend_deg)) as world:
                world.reset(q0)
                run = world.run(ramp(start, end, RAMP_TIME), RAMP_TIME + 1.0)
                contacts = pybullet.getContactPoints(world.robot, world.obstacle, physicsClientId=world.client)
                normal = float(sum(c[9] for c in contacts))
            data = run.arrays()
            speed = float(np.abs(data["q"][-1] - data["q"][-2]).max() / (data["time"][-1] - data["time"][-2]))
            touched = sorted({link for step in run.contacts for link in step})
            rows.append({"target_deg": float(target), "finger": finger.name, "q_deg": np.degrees(data["q"][-1]).round(2).tolist(),
                         "touching_at_end": run.touching, "ever_touched": touched, "at_rest": speed < REST_SPEED,
                         "tip_force_n": normal,
                         "fingertip_grasp": bool(run.touching == [2] and speed < REST_SPEED and normal > 0)})  # fmt: skip
    return rows
