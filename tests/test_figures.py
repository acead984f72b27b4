import hashlib
import inspect

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.figure import Figure
from PIL import Image

import repro.figures
import repro.ozawa.report.figures
import repro.takuma.report.engines
import repro.takuma.report.figures
import repro.takuma.report.limitations
from repro.common.plotting import TEXT_WIDTH_IN, gif_frame, save_gif, small_texts, subplots, thousands
from repro.figures import FIGURES
from repro.ozawa.report.figures import coincident_groups, figure_atlas, figure_example_mechanisms, figure_routing
from repro.takuma.report.jump_figures import _pulleys_world, _until_apex, figure_jump_frames, ground_reaction, jump_gif
from repro.takuma.sim.scene import GRAVITY, Trajectory

#: Figure functions that only a chapter calls, with data the chapter computes (a
#: registry entry would have to repeat that computation); every other figure_* of
#: the two figure modules must be in the registry.
CHAPTER_ONLY = {
    "figure_routing": "a (J_a, J_e) pair drawn by repro.ozawa.tdm.routing.plot_routing, which the chapters call directly",
    "figure_gripper_tensions": "the fingers chapter computes the tensions over the bend",
    "figure_force_trace": "the simulation chapter runs the 5 s force traces of Fig. 8",
}


def _sharing(ax, which: str) -> list:
    group = ax.get_shared_x_axes() if which == "x" else ax.get_shared_y_axes()
    return group.get_siblings(ax)


def unlabelled_axes(fig: Figure) -> list[str]:
    """The visible axes of ``fig`` with no x or no y label (directly or on an axes that
    shares that axis with it); a colorbar's label is on its long axis only."""
    problems = []
    for ax in fig.axes:
        if not ax.axison or not ax.get_visible():
            continue
        colorbar = hasattr(ax, "_colorbar")
        for which in ("x", "y"):
            if colorbar and ((which == "x") == (ax.get_position().height > ax.get_position().width)):
                continue
            label = ax.get_xlabel if which == "x" else ax.get_ylabel
            if not label() and not any((s.get_xlabel() if which == "x" else s.get_ylabel()) for s in _sharing(ax, which)):
                problems.append(f"{ax.get_title() or ax}: no {which} label")
    return problems


def check_readable(fig: Figure) -> None:
    assert isinstance(fig, Figure)
    assert unlabelled_axes(fig) == []
    assert small_texts(fig) == [], "text below 9 pt as displayed at the text width"


# That each registered figure's bytes are deterministic and committed is checked
# where they are written, once per run: `make test` regenerates figures/ with
# `python -m repro figures` and fails when a byte differs from the commit.
@pytest.mark.parametrize("name", sorted(FIGURES))
def test_registered_figures_are_readable(name):
    """Each registered figure: labelled axes, legible at the text width."""
    check_readable(FIGURES[name]())


def test_the_registry_holds_every_figure_function():
    registry = inspect.getsource(repro.figures)
    for module in (
        repro.takuma.report.figures,
        repro.takuma.report.limitations,
        repro.takuma.report.engines,
        repro.ozawa.report.figures,
    ):
        for name, function in inspect.getmembers(module, inspect.isfunction):
            if name.startswith("figure_") and function.__module__ == module.__name__:
                assert name in registry or name in CHAPTER_ONLY, f"{module.__name__}.{name} is in no registry entry"
    for name in CHAPTER_ONLY:
        assert name not in registry, f"{name} is registered: remove it from CHAPTER_ONLY"


def test_small_texts_finds_a_small_label_and_a_figure_too_wide():
    fig, ax = subplots(figsize=(5, 3))
    ax.set_xlabel("small", fontsize=8)
    assert [text for text, _ in small_texts(fig)] == ["small"]
    fig, ax = subplots(figsize=(2 * TEXT_WIDTH_IN, 3))
    ax.set_xlabel("shrunk by half", fontsize=12)
    assert ("shrunk by half", 6.0) in small_texts(fig)


def test_thousands_separators():
    assert thousands(18235874688) == "18,235,874,688"
    assert thousands(24) == "24"


@settings(max_examples=30, deadline=None)
@given(st.lists(st.integers(0, 3), min_size=1, max_size=8))
def test_coincident_groups_keep_every_curve_once(keys):
    series = [(f"curve {i}", np.full(4, float(k))) for i, k in enumerate(keys)]
    groups = coincident_groups(series)
    assert sorted(name for names, _ in groups for name in names) == sorted(name for name, _ in series)
    assert len(groups) == len(set(keys))
    for names, values in groups:
        assert all(np.array_equal(dict(series)[name], values) for name in names)


def test_the_example_grid_draws_all_23_mechanisms_of_tables_1_to_3():
    from repro.ozawa.data import ozawa_printed_tables

    fig = figure_example_mechanisms()
    titles = [ax.get_title().split()[0].rstrip("*") for ax in fig.axes if ax.get_title()]
    assert titles == list(ozawa_printed_tables()["mechanism"])
    assert len(titles) == 23
    assert len(fig.legends) == 1


def test_a_routing_schematic_has_a_legend_and_marks_a_crossing():
    fig = figure_routing([[1.0, -1.0]], [[-1.0, 0.0]], "crossing")
    assert fig.axes[1].get_legend() is not None
    check_readable(fig)
    crossings = [line for line in fig.axes[0].lines if line.get_marker() == "x"]
    assert len(crossings) == 1
    assert crossings[0].get_xdata()[0] == pytest.approx(1.5)


def test_the_atlas_marks_empty_classes_on_a_log_axis():
    counts = {"nontendon-drivable": 18235874688, "CF": 6, "CS": 0, "CP": 2, "UF": 0, "US": 0, "UP": 4}
    rows = [{"joints": 1, "tendons": 2, "universe": universe, "counts": counts} for universe in ("all", "admissible")]
    fig = figure_atlas(rows)
    check_readable(fig)
    assert all(ax.get_yscale() == "log" for ax in fig.axes)
    assert sum(text.get_text() == "0" for text in fig.axes[0].texts) == 3
    assert "10,000,000,000" in [label.get_text() for label in fig.axes[0].get_yticklabels()]


def _trajectory(velocities, dt=1e-3, frame_every=10) -> Trajectory:
    trajectory = Trajectory()
    for k, velocity in enumerate(velocities):
        trajectory.time.append(k * dt)
        trajectory.com_velocity.append(tuple(velocity))
        if k % frame_every == 0:
            trajectory.frame_times.append(k * dt)
    return trajectory


def test_ground_reaction_is_the_weight_at_rest_and_zero_in_free_fall():
    steps = 41
    rest = ground_reaction(_trajectory(np.zeros((steps, 2))), total_mass=0.2)
    assert rest == pytest.approx(np.tile([0.0, 0.2 * GRAVITY], (5, 1)))
    falling = np.column_stack((np.full(steps, 0.3), -GRAVITY * 1e-3 * np.arange(steps)))
    assert ground_reaction(_trajectory(falling), total_mass=0.2) == pytest.approx(np.zeros((5, 2)), abs=1e-9)


@pytest.fixture(scope="module")
def designed_jump():
    from repro.takuma.data import takuma_parameters
    from repro.takuma.sim.bullet import simulate_jump
    from repro.takuma.studies import jump_designs

    params = takuma_parameters()
    points = jump_designs(params)["paper, designed"]
    return params, points, simulate_jump(params, points)[1]


def _link_coordinates(chain, pulleys) -> np.ndarray:
    """Each pulley's distances from its link's two ends and the signed area it spans with
    them: what a rigid link keeps at every posture, mirror images told apart."""
    rows = []
    for link, point in enumerate(pulleys):
        start, end = chain[link], chain[link + 1]
        along, offset = end - start, point - start
        rows.append((np.hypot(*offset), np.hypot(*(point - end)), along[0] * offset[1] - along[1] * offset[0]))
    return np.array(rows)


def test_the_drawn_pulleys_ride_rigidly_on_their_links(designed_jump):
    """The figure rebuilds P0…P3 from each recorded frame's links; on every frame each
    pulley must sit where the routing put it on its link (the settling before firing
    already moves the joints a little, so the posture itself is not the design's)."""
    from repro.takuma.leg.body import pulley_locals
    from repro.takuma.leg.model import joint_positions, sigma0_to_sigma_k

    params, points, trajectory = designed_jump
    theta, lengths = params.jump_posture, params.lengths
    model_chain = sigma0_to_sigma_k(np.vstack((np.zeros((1, 2)), joint_positions(theta, lengths))), theta, lengths)
    expected = _link_coordinates(model_chain, sigma0_to_sigma_k(points, theta, lengths))
    locals_ = pulley_locals(params, points, theta)
    for frame in trajectory.frames[::5]:
        drawn = _pulleys_world(frame, locals_, lengths)
        assert _link_coordinates(np.asarray(frame), drawn) == pytest.approx(expected, abs=1e-6)


def test_jump_frames_and_animation(tmp_path, designed_jump):
    params, points, trajectory = designed_jump
    fig = figure_jump_frames({"paper, designed": trajectory}, {"paper, designed": points}, params)
    check_readable(fig)
    ax = fig.axes[0]
    (x0, x1), (z0, z1) = ax.get_xlim(), ax.get_ylim()
    for line in ax.lines:  # the whole robot, its wire and the centre of mass stay in the frame
        x, z = np.asarray(line.get_xdata(), dtype=float), np.asarray(line.get_ydata(), dtype=float)
        if line.get_transform() == ax.transData and x.size:
            assert x.min() >= x0 and x.max() <= x1 and z.min() >= z0 and z.max() <= z1
    jump_gif(trajectory, tmp_path / "jump.gif", "paper, designed", routing=points, params=params)
    with Image.open(tmp_path / "jump.gif") as image:
        assert image.size[0] >= 480
        assert image.n_frames == min(len(trajectory.frames), _until_apex(trajectory) + 8)


def test_the_jump_panels_share_one_x_and_z_range(designed_jump):
    """Jumps that travel apart are drawn on one range, the union of theirs, so that they compare."""
    from dataclasses import replace

    params, points, trajectory = designed_jump
    shift = np.array([0.2, 0.0])  # m: the same jump 200 mm farther along x
    moved = replace(trajectory, frames=[np.asarray(f) + shift for f in trajectory.frames],
                    com=[np.asarray(c) + shift for c in trajectory.com])  # fmt: skip
    fig = figure_jump_frames({"here": trajectory, "moved": moved}, {"here": points, "moved": points}, params)
    here, there = fig.axes
    assert here.get_xlim() == there.get_xlim() and here.get_ylim() == there.get_ylim()
    x0, x1 = here.get_xlim()
    drawn = _until_apex(trajectory)  # the frames drawn: firing to the apex
    assert x0 <= min(np.asarray(f)[:, 0].min() for f in trajectory.frames[:drawn]) * 1e3
    assert x1 >= max(np.asarray(f)[:, 0].max() for f in moved.frames[:drawn]) * 1e3


def test_gifs_are_the_same_bytes_twice(tmp_path):
    digests = []
    for attempt in range(2):
        images = []
        for shift in range(3):
            fig, ax = subplots(figsize=(3, 2))
            ax.plot([0, 1], [shift, 1 - shift], color="C1")
            images.append(gif_frame(fig))
        save_gif(images, tmp_path / f"{attempt}.gif", 80)
        digests.append(hashlib.sha256((tmp_path / f"{attempt}.gif").read_bytes()).hexdigest())
    assert digests[0] == digests[1]


def test_the_runs_with_contacts_are_the_chapter_runs():
    from repro.takuma.report.jump_figures import trajectories_with_contacts
    from repro.takuma.studies import trajectories

    plain, probed = trajectories(), trajectories_with_contacts()
    assert list(plain) == list(probed)
    for name in plain:
        assert np.array_equal(np.asarray(plain[name].frames), np.asarray(probed[name].frames))
        assert np.array_equal(np.asarray(plain[name].com), np.asarray(probed[name].com))
        assert len(probed[name].ground_force) == len(probed[name].time)
        # Up to what the animations show, the contacts and Newton's law agree to within
        # what the base joints' masses explain (0.58 N measured; the landings differ more).
        shown = _until_apex(plain[name]) + 8
        assert ground_reaction(probed[name])[:shown] == pytest.approx(ground_reaction(plain[name])[:shown], abs=0.7)


def test_the_push_map_gives_the_vertical_band_a_colour_of_its_own():
    """|push| ≤ 5° (a vertical jump, as the simulation chapter calls it) is one colour, and no push outside it has it."""
    from matplotlib.colors import to_hex

    from repro.takuma.report.figures import VERTICAL_DEG, VERTICAL_FILL, _push_colours

    cmap, norm = _push_colours()
    colour = lambda degrees: to_hex(cmap(norm(degrees)))  # noqa: E731
    assert {colour(d) for d in (-VERTICAL_DEG + 0.01, 0.0, 2.0, VERTICAL_DEG - 0.01)} == {VERTICAL_FILL}
    outside = [-90.0, -30.0, -15.0, -7.0, 7.0, 15.0, 30.0, 90.0]
    assert VERTICAL_FILL not in {colour(d) for d in outside}
    assert len({colour(d) for d in outside}) == len(outside)  # each step and each off-scale end told apart


def test_no_two_tendons_of_the_grasp_share_a_colour_or_a_line_style():
    from types import SimpleNamespace

    from repro.ozawa.report.figures import figure_finger_grasp

    time = np.linspace(0.0, 1.0, 11)
    chain = [np.array([[0.0, 0.0], [0.045, 0.0], [0.07, 0.0], [0.09, 0.0]])] * len(time)
    active = np.column_stack((time, 2 * time))
    passive = np.column_stack([np.full_like(time, k + 1.0) for k in range(4)])
    run = SimpleNamespace(time=time, chain=chain, active=active, passive=passive)
    fig = figure_finger_grasp({"b": run}, SimpleNamespace(x=0.035, y=0.022, radius=0.015))
    tensions = fig.axes[1]
    assert len(tensions.lines) == 6
    assert len({line.get_color() for line in tensions.lines}) == 6
    assert len({(line.get_linestyle(), tuple(line._dash_pattern[1] or ())) for line in tensions.lines}) == 6  # dash patterns
    assert [text.get_text() for text in tensions.get_legend().get_texts()] == [line.get_label() for line in tensions.lines]


def test_the_force_trace_is_on_the_desired_forces_scale_and_writes_what_is_off_it():
    """A −26.6 N reading beside desired forces of 0.25 and 0.8 N squashed the traces compared; it is marked instead."""
    from repro.takuma.report.figures import figure_force_trace

    times = np.round(np.arange(0.0, 5.01, 0.1), 2)

    def trace(fx):
        forces = np.zeros((len(times), 2))
        forces[:, 0] = -fx  # the toe's push: minus Table 3's reading
        return times, forces

    traces = {"row 1: 0.25 N": {"welded": trace(0.23), "resting": trace(-26.6)}, "row 5: 0.8 N": {"welded": trace(0.9)}}
    fig = figure_force_trace(traces, {"row 1: 0.25 N": 0.25, "row 5: 0.8 N": 0.8})
    check_readable(fig)
    first, second = fig.axes[:2]
    assert first.get_ylim() == second.get_ylim() == (-2.0, 2.0)
    assert [text.get_text() for text in first.texts] == ["off-scale from 0.0 s:\n-26.6 N at 5 s"]
    assert len(second.texts) == 0
    assert "off-scale (value written)" in [text.get_text() for text in fig.legends[0].get_texts()]


def test_the_example_mechanisms_are_drawn_one_class_to_a_row_of_four():
    fig = figure_example_mechanisms()
    rows = {}
    for ax in fig.axes:
        if ax.get_title():
            rows.setdefault(round(ax.get_position().y0, 3), []).append(ax.get_title().split("-")[0])
    assert all(len(set(prefixes)) == 1 and len(prefixes) <= 4 for prefixes in rows.values())
    assert [prefixes[0] for _, prefixes in sorted(rows.items(), reverse=True)] == ["N", "CF", "CS", "CP", "UF", "US", "UP"]


@pytest.mark.parametrize("name", ["fig3_construction.png", "fig6_force_panels.png", "p1_family.png"])
def test_the_construction_labels_overlap_nothing_and_stay_inside(name):
    """J1–J3, C1–C3 and P0–P3: no two labels overlap, none is clipped by its axes, none lies on a joint's marker."""
    fig = FIGURES[name]()
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        boxes = [text.get_window_extent(renderer) for text in ax.texts]
        assert len(boxes) == 10
        frame = ax.get_window_extent(renderer)
        assert all(frame.x0 <= b.x0 and b.x1 <= frame.x1 and frame.y0 <= b.y0 and b.y1 <= frame.y1 for b in boxes)
        assert not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1 :])
        joints = ax.transData.transform(np.column_stack(ax.lines[1].get_data()))  # the joints' white circles
        assert not any(b.contains(x, y) for b in boxes for x, y in joints)
