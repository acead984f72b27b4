"""Figures of the simulated jumps: the stick-figure frames of each routing up to the
apex (:func:`figure_jump_frames`), their animation (:func:`jump_gif`) and the ground's
reaction drawn on them (:func:`ground_reaction`, from the runs of
:func:`trajectories_with_contacts`).  Like :mod:`repro.takuma.report.figures`, each
figure function returns a matplotlib ``Figure`` (or writes the GIF it is given) and
draws in Σk.
"""

from __future__ import annotations

import matplotlib
import numpy as np
from matplotlib.figure import Figure

from repro.common.errors import InvalidInputError
from repro.common.plotting import FORCE_COLOUR, LINK_COLOUR, TEXT_WIDTH_IN, WIRE_COLOUR, gif_frame, save_gif, subplots
from repro.common.validate import as_array, as_bounded, as_path, describe
from repro.takuma.data import parameters_or_default
from repro.takuma.leg.body import MAX_LINK_MASS, BodyParameters, heel_length, pulley_locals
from repro.takuma.leg.linkage import Linkage
from repro.takuma.leg.model import MonopodParameters
from repro.takuma.sim.bullet import Monopod
from repro.takuma.sim.scene import GRAVITY, Trajectory

#: Drawing scale of the ground reaction (mm of arrow per newton).
FORCE_SCALE_MM_PER_N = 10.0


def _until_apex(trajectory):
    """Index of the last stick-figure frame up to (and a little after) the apex."""
    com_z = np.asarray(trajectory.com)[:, 1]
    apex_time = trajectory.time[int(np.argmax(com_z))]
    times = np.asarray(trajectory.frame_times)
    return int(np.searchsorted(times, apex_time)) + 1


def trajectories_with_contacts(params: MonopodParameters | None = None) -> dict:
    """The jumps of :func:`repro.takuma.studies.trajectories` with the ground's contact
    force recorded at every step (``ground_force``, the probe
    :meth:`repro.takuma.sim.bullet.Monopod.ground_force`), for the reaction arrows of
    :func:`figure_jump_frames` and :func:`jump_gif`.  The probe only reads the
    contacts: the runs are bit for bit those of ``trajectories`` (tested)."""
    from repro.takuma.studies import jump_designs

    params = parameters_or_default(params)
    runs = {}
    for name, points in jump_designs(params).items():
        with Monopod(params, points) as robot:
            runs[name] = robot.run(probe=robot.ground_force)
    return runs


def _check_trajectory(trajectory, name: str = "trajectory") -> None:
    if not isinstance(trajectory, Trajectory):
        raise InvalidInputError(f"{name} must be a Trajectory, got {describe(trajectory)}")


def _total_mass(total_mass) -> float:
    """``total_mass`` (kg), or the mass of :class:`~repro.takuma.leg.body.BodyParameters` when None."""
    if total_mass is None:
        return float(BodyParameters().masses.sum())
    # four links of at most MAX_LINK_MASS each
    return as_bounded(total_mass, "total_mass", 0.0, 4 * MAX_LINK_MASS, " kg", low_open=True)


def ground_reaction(trajectory, total_mass: float | None = None) -> np.ndarray:
    """The ground's reaction on the robot (N, world x and z) averaged over each
    stick-figure frame's interval (from the frame to the next; the last frame: the
    step before it), one row per frame.

    When the run recorded the contact forces (``ground_force`` at every step, as
    :func:`trajectories_with_contacts` does) they are averaged; the reading at step k
    is the contact force of the step from k − 1 to k.  Otherwise the reaction is
    rebuilt from Newton's second law for the centre of mass, F = M (Δv / Δt) + M g ẑ,
    the wire's forces being internal (they sum to zero,
    :func:`repro.takuma.sim.scene.pulley_forces`), with g the simulation's
    ``GRAVITY`` (the default of :class:`repro.takuma.sim.scene.Settings`) and ``total_mass`` (default: the mass of
    :class:`repro.takuma.leg.body.BodyParameters`).  On the paper's routings that rebuild
    differs from the contacts by up to 0.58 N before the apex (more at a landing); the
    recorded ``com_velocity`` is not quite the derivative of the recorded ``com``
    either (up to 0.035 m/s), and the book has not traced why, so the contacts are
    preferred.
    """
    _check_trajectory(trajectory)
    mass = _total_mass(total_mass)
    time = np.asarray(trajectory.time, dtype=float)
    velocity = np.asarray(trajectory.com_velocity, dtype=float)
    if len(time) < 2 or velocity.shape != (len(time), 2):
        raise InvalidInputError("the trajectory needs at least two recorded steps with a velocity (x, z) each")
    start = np.searchsorted(time, np.asarray(trajectory.frame_times, dtype=float))
    stop = np.append(start[1:], len(time) - 1)
    last = stop <= start  # the last frame: the step before it
    start, stop = np.where(last, stop - 1, start), np.where(last, stop, stop)
    contacts = np.asarray(trajectory.ground_force, dtype=float)
    if contacts.shape == (len(time), 2):
        return np.array([contacts[a + 1 : b + 1].mean(axis=0) for a, b in zip(start, stop)])
    span = (time[stop] - time[start])[:, None]
    gravity = np.array([0.0, GRAVITY])
    return mass * ((velocity[stop] - velocity[start]) / span + gravity)


def _pulleys_world(frame, locals_, lengths) -> np.ndarray:
    """P0…P3 (world x, z) of one stick-figure frame: each link's angle is recovered from
    its two recorded ends (a link of length l reaches (l sin φ, −l cos φ) from its
    proximal joint), then the pulley's body-frame coordinates are turned by it."""
    chain = np.asarray(frame, dtype=float)
    points = []
    for link, local in enumerate(locals_):
        step = chain[link + 1] - chain[link]
        phi = np.arctan2(step[0], -step[1])
        c, s = np.cos(phi), np.sin(phi)
        points.append(chain[link] + np.array([c * local[0] - s * local[1], s * local[0] + c * local[1]]))
    return np.array(points)


def _draw_robot(ax, frame, heel: float, *, pulleys=None, force=None, colour=LINK_COLOUR, lw: float = 3.0, alpha=1.0) -> None:
    """One recorded frame in mm: links, the sole back to the heel, and optionally the wire
    through its pulleys and the ground reaction (an arrow at the toe)."""
    chain = np.asarray(frame, dtype=float) * 1e3  # the base's top, J1…JN, the toe
    foot = (chain[-1] - chain[-2]) / np.linalg.norm(chain[-1] - chain[-2])
    heel_point = chain[-1] - heel * 1e3 * foot
    ax.plot(chain[:-1, 0], chain[:-1, 1], "-", color=colour, lw=lw, solid_capstyle="round", alpha=alpha, zorder=3)
    ax.plot([heel_point[0], chain[-1, 0]], [heel_point[1], chain[-1, 1]], "-", color=colour, lw=lw, alpha=alpha, zorder=3)
    ax.plot(chain[1:-1, 0], chain[1:-1, 1], "o", color="white", mec=colour, mew=1.2, ms=4, alpha=alpha, zorder=4)
    if pulleys is not None:
        wire = np.asarray(pulleys) * 1e3
        ax.plot(wire[:, 0], wire[:, 1], "-", color=WIRE_COLOUR, lw=1.2, alpha=alpha, zorder=5)
        ax.plot(wire[1:-1, 0], wire[1:-1, 1], "o", color=WIRE_COLOUR, mfc="white", mew=1.3, ms=5, alpha=alpha, zorder=6)
        ax.plot(wire[[0, -1], 0], wire[[0, -1], 1], "s", color=WIRE_COLOUR, ms=3.5, alpha=alpha, zorder=6)
    if force is not None:
        vector = np.asarray(force) * FORCE_SCALE_MM_PER_N
        if np.hypot(*vector) > 1.0:  # shorter than a millimetre: nothing to draw
            ax.annotate("", chain[-1] + vector, chain[-1], zorder=7,
                        arrowprops={"arrowstyle": "-|>", "color": FORCE_COLOUR, "lw": 1.6, "alpha": alpha})  # fmt: skip


def _routing_locals(trajectories: dict, routings, params):
    """Body-frame coordinates of P0…P3 for each named trajectory (None: no wire drawn)."""
    if routings is None:
        from repro.takuma.studies import jump_designs  # the jumps' routings, when the caller passes none

        designs = jump_designs(params)
        routings = {name: designs[name] for name in trajectories if name in designs}
    posture = params.jump_posture
    return {name: pulley_locals(params, routings[name], posture) if name in routings else None for name in trajectories}


def _jump_limits(trajectory, last: int, heel: float, locals_, lengths) -> tuple[tuple[float, float], tuple[float, float]]:
    """x and z limits (mm) that hold every frame up to ``last``: its links, its heel and,
    when ``locals_`` is given, its wire, with a margin of 15 mm."""
    points = []
    for frame in trajectory.frames[:last]:
        chain = np.asarray(frame, dtype=float)
        foot = (chain[-1] - chain[-2]) / np.linalg.norm(chain[-1] - chain[-2])
        points += [chain, (chain[-1] - heel * foot)[None, :]]
        if locals_ is not None:
            points.append(_pulleys_world(frame, locals_, lengths))
    points = np.vstack(points) * 1e3
    low, high = points.min(axis=0) - 15.0, points.max(axis=0) + 15.0
    return (float(low[0]), float(high[0])), (-15.0, float(high[1]))


def _jump_panels(trajectories: dict, locals_: dict, heel: float, lengths, total_mass) -> Figure:
    """The panels of :func:`figure_jump_frames` and :func:`figure_leg_jump_frames`: one a
    trajectory, ``locals_`` its pulleys' body-frame coordinates (None: no wire)."""
    fig, axes = subplots(1, len(trajectories), figsize=(TEXT_WIDTH_IN, 5.6), sharex=True, sharey=True, squeeze=False)
    colormap = matplotlib.colormaps["viridis"]
    limits = [_jump_limits(t, _until_apex(t), heel, locals_[name], lengths) for name, t in trajectories.items()]
    # One x and one z range for every panel (the union of theirs), so that the jumps are compared at one place and scale.
    left, right = min(x[0] for x, _ in limits), max(x[1] for x, _ in limits)
    top = max(z[1] for _, z in limits)
    for ax, (name, trajectory) in zip(axes[0], trajectories.items()):
        last = _until_apex(trajectory)
        forces = ground_reaction(trajectory, total_mass)
        times = np.asarray(trajectory.frame_times)[:last]
        shades = colormap(times / max(times[-1], 1e-12))
        for index in range(last):
            _draw_robot(ax, trajectory.frames[index], heel, colour=shades[index], lw=0.9, alpha=0.7)
            vector = forces[index] * FORCE_SCALE_MM_PER_N
            toe = np.asarray(trajectory.frames[index][-1]) * 1e3
            if np.hypot(*vector) > 1.0:
                ax.annotate("", toe + vector, toe, arrowprops={"arrowstyle": "-|>", "color": FORCE_COLOUR, "lw": 1.2})
        for index in (0, last - 1):
            pulleys = None if locals_[name] is None else _pulleys_world(trajectory.frames[index], locals_[name], lengths)
            _draw_robot(ax, trajectory.frames[index], heel, pulleys=pulleys, force=forces[index], lw=2.4)
        com = np.asarray(trajectory.com) * 1e3
        apex = int(np.argmax(com[:, 1]))
        ax.plot(com[: apex + 1, 0], com[: apex + 1, 1], "--", color="k", lw=1.3)
        ax.axhline(0.0, color="0.5", lw=1, zorder=0)
        ax.axhspan(-40, 0, color="0.93", zorder=0)
        ax.set_aspect("equal")
        ax.set_xlim(left, right)
        ax.set_ylim(-15.0, top)
        ax.set_title(f"{name}\napex at {times[-1] * 1e3:.0f} ms", fontsize=10)
        ax.set_xlabel("x [mm]")
    axes[0][0].set_ylabel("z [mm]")
    fig.text(
        0.5, 0.01,
        "Thin: every 10 ms from firing (dark) to the apex (light).  Bold: the robot at firing and at the apex\n"
        f"with the wire (red) through its pulleys.  Green: the ground's reaction at the toe, {FORCE_SCALE_MM_PER_N:g} mm per N.\n"
        "Dashed: the centre of mass.",
        ha="center", va="bottom", fontsize=9,
    )  # fmt: skip
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    return fig


def figure_jump_frames(trajectories: dict, routings: dict | None = None, params: MonopodParameters | None = None,
                       total_mass: float | None = None) -> Figure:  # fmt: skip
    """Each jump from firing to the apex, drawn from the recorded frames (mm, world x
    and z, the toe at x = 0 at firing), every panel on the same x and z range.

    Every 10 ms frame is a thin stick figure, coloured by time; the robot at firing
    and at the apex is drawn whole, with the wire through its pulleys (P0…P3 of
    ``routings``, name → P0…P3 in Σ0 at the jumping posture; default
    :func:`repro.takuma.studies.jump_designs` for the names it knows), and the
    ground's reaction (:func:`ground_reaction`) is an arrow at the toe in every frame
    in which it is not negligible, at :data:`FORCE_SCALE_MM_PER_N`.  The dashed line
    is the path of the centre of mass.
    """
    params = parameters_or_default(params)
    if not isinstance(trajectories, dict) or not trajectories:
        raise InvalidInputError(f"trajectories must be a non-empty dict of Trajectory, got {describe(trajectories)}")
    for name, trajectory in trajectories.items():
        _check_trajectory(trajectory, f"trajectories[{name!r}]")
    if routings is not None and not isinstance(routings, dict):
        raise InvalidInputError(f"routings must be a dict (name → P0…P3) or None, got {describe(routings)}")
    _total_mass(total_mass)
    return _jump_panels(trajectories, _routing_locals(trajectories, routings, params), heel_length(params), params.lengths,
                        total_mass)  # fmt: skip


def figure_leg_jump_frames(trajectories: dict, routings: dict, leg: Linkage) -> Figure:
    """:func:`figure_jump_frames` for a simulated leg of any N joints (``leg``, a
    :class:`~repro.takuma.leg.linkage.Linkage`, e.g. ``Robot.linkage()``): each jump of
    ``trajectories`` (name → :class:`~repro.takuma.sim.scene.Trajectory` of that leg's run)
    from firing to the apex, with the wire through P0…P_N of ``routings`` (name → points in
    Σ0 at the jumping posture; a name without one is drawn without its wire) and the
    ground's reaction computed with the leg's total mass."""
    if not isinstance(leg, Linkage):
        raise InvalidInputError(f"leg must be a Linkage (Robot.linkage()), got {describe(leg)}")
    if not isinstance(trajectories, dict) or not trajectories:
        raise InvalidInputError(f"trajectories must be a non-empty dict of Trajectory, got {describe(trajectories)}")
    if not isinstance(routings, dict):
        raise InvalidInputError(f"routings must be a dict (name → P0…P{leg.joints}), got {describe(routings)}")
    for name, trajectory in trajectories.items():
        _check_trajectory(trajectory, f"trajectories[{name!r}]")
        if trajectory.frames and len(trajectory.frames[0]) != leg.joints + 2:
            raise InvalidInputError(f"trajectories[{name!r}] records {len(trajectory.frames[0]) - 2} joints, the leg "
                                    f"has {leg.joints}")  # fmt: skip
    locals_ = {name: leg.points_on_links(routings[name]) if name in routings else None for name in trajectories}
    return _jump_panels(trajectories, locals_, leg.heel, leg.lengths, float(sum(leg.masses)))


def jump_gif(trajectory, path, title: str = "", routing=None, params: MonopodParameters | None = None,
             total_mass: float | None = None) -> None:  # fmt: skip
    """Write an animation of one jump (firing to apex and a little after) as a GIF,
    500 px wide: the robot with the wire through its pulleys (``routing``: P0…P3 in
    Σ0 at the jumping posture; without it the wire is not drawn), the ground's
    reaction at the toe (:func:`ground_reaction`, :data:`FORCE_SCALE_MM_PER_N`), the
    path of the centre of mass so far, and the time and wire tension."""
    params = parameters_or_default(params)
    _check_trajectory(trajectory)
    path = as_path(path, "path")
    if not isinstance(title, str):
        raise InvalidInputError(f"title must be a string, got {describe(title)}")
    _total_mass(total_mass)
    locals_ = None if routing is None else pulley_locals(params, routing, params.jump_posture)
    heel = heel_length(params)
    images = []
    com = np.asarray(trajectory.com) * 1e3
    last = min(len(trajectory.frames), _until_apex(trajectory) + 8)
    (x0, x1), (z0, z1) = _jump_limits(trajectory, last, heel, locals_, params.lengths)
    forces = ground_reaction(trajectory, total_mass)
    for index in range(last):
        fig, ax = subplots(figsize=(5.0, 5.4), dpi=100)
        pulleys = None if locals_ is None else _pulleys_world(trajectory.frames[index], locals_, params.lengths)
        _draw_robot(ax, trajectory.frames[index], heel, pulleys=pulleys, force=forces[index], lw=3.0)
        upto = int(np.searchsorted(trajectory.time, trajectory.frame_times[index])) + 1
        ax.plot(com[:upto, 0], com[:upto, 1], "--", color="0.3", lw=1, label="centre of mass")
        ax.axhline(0.0, color="0.5", lw=1, zorder=0)
        ax.axhspan(-40, 0, color="0.93", zorder=0)
        ax.set_xlim(x0, x1)
        ax.set_ylim(z0, z1)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("z [mm]")
        tension = trajectory.tension[min(upto - 1, len(trajectory.tension) - 1)]
        force = forces[index]
        ax.set_title(
            f"{title}   t = {trajectory.frame_times[index] * 1e3:.0f} ms, T = {tension:.1f} N\n"
            f"ground reaction ({force[0]:+.1f}, {force[1]:+.1f}) N, arrow {FORCE_SCALE_MM_PER_N:g} mm per N",
            fontsize=9,
        )
        fig.tight_layout()
        images.append(gif_frame(fig))
    save_gif(images, path, 80)


#: The columns of :func:`figure_push_lean`'s ``turned_deg``: the trunk's pitch, then each joint.
TURNED = ("trunk pitch", "hip", "knee", "ankle")


def figure_push_lean(time_s, lean, turned_deg, design_lean: float, friction: float) -> Figure:
    """The first milliseconds of a jump, step by step: top, the lean of the ground's force
    ``lean`` (``|Fx| / Fy``, the tangent of its angle from vertical) against the design's lean
    ``design_lean`` and the toe's friction coefficient ``friction``; bottom, how far the trunk
    and each joint have turned since firing (``turned_deg``, one row a step, columns
    :data:`TURNED`, deg).  ``time_s``: the steps' times from firing (s)."""
    time = as_array(time_s, (None,), "time_s", 10.0, " s")
    if time.size < 2 or np.any(np.diff(time) <= 0):
        raise InvalidInputError(f"time_s must hold two or more increasing times, got {describe(time_s)}")
    lean = as_array(lean, time.shape, "lean", 1e6)
    turned = as_array(turned_deg, (time.size, len(TURNED)), "turned_deg", 360.0, " deg")
    design_lean = as_bounded(design_lean, "design_lean", 0.0, 1e6)
    friction = as_bounded(friction, "friction", 0.0, 1e3)
    fig, (lean_ax, turn_ax) = subplots(2, 1, figsize=(TEXT_WIDTH_IN, 5.0), sharex=True, layout="constrained")
    ms = time * 1e3
    lean_ax.plot(ms, lean, color="black", label="the ground's force, simulated")
    lean_ax.axhline(design_lean, color="tab:blue", ls="--", label="the design's lean")
    lean_ax.axhline(friction, color="tab:red", ls=":", label=f"friction coefficient {friction:.1f}")
    lean_ax.set_ylabel("lean of the push, |Fx| / Fy")
    lean_ax.legend(loc="upper left", fontsize=9)
    for column, name in enumerate(TURNED):
        turn_ax.plot(ms, turned[:, column], label=name)
    turn_ax.set_xlabel("time from firing [ms]")
    turn_ax.set_ylabel("turned since firing [°]")
    turn_ax.legend(loc="upper left", fontsize=9)
    return fig
