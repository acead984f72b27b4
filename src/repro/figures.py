"""Every figure of the book, for ``python -m repro figures``: the static ones by file
name (:data:`FIGURES`) and those that need a simulation or a sweep
(:func:`computed_figures`).
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import ProcessPoolExecutor

from repro.common.plotting import save
from repro.ozawa.fingers.experiments import grasp_table, index_fingertip
from repro.ozawa.fingers.scene import GRASP_CYLINDER, Body
from repro.ozawa.report.figures import (
    figure_atlas,
    figure_decision_tree,
    figure_example_mechanisms,
    figure_finger_grasp,
    figure_index_fingertip,
    grasp_gif,
)
from repro.ozawa.tdm.atlas import atlas
from repro.takuma.data import printed_jump, takuma_parameters
from repro.takuma.engines import jump_frame
from repro.takuma.leg.pulleys import SLIDINGS
from repro.takuma.report.engines import figure_engine_jumps
from repro.takuma.report.figures import (
    figure_construction,
    figure_force_panels,
    figure_monopod,
    figure_outcome_map,
    figure_p1_family,
    figure_predicted_measured,
    figure_robustness,
    figure_table1,
)
from repro.takuma.report.jump_figures import figure_jump_frames, jump_gif, trajectories_with_contacts
from repro.takuma.report.limitations import figure_limitations
from repro.takuma.studies import design_knees, jump_designs, limitations_fit, outcome_map, robustness

#: Every figure of ``python -m repro figures``: file name → function.
FIGURES = {
    "fig3_construction.png": figure_construction,
    "fig6_force_panels.png": figure_force_panels,
    "fig6_force_panels_wire.png": lambda: figure_force_panels(statics="wire"),
    "p1_family.png": figure_p1_family,
    "p1_family_wire.png": lambda: figure_p1_family(statics="wire"),
    "table1_radii.png": figure_table1,
    "ozawa_fig5_decision_tree.png": lambda: figure_decision_tree(),
    "monopod.png": figure_monopod,
    "tables23_predicted_measured.png": figure_predicted_measured,
    "ozawa_figs2_4_mechanisms.png": figure_example_mechanisms,
    "tables23_limitations.png": lambda: figure_limitations([limitations_fit(sliding=sliding) for sliding in SLIDINGS]),
}


#: Positions per side of the outcome maps' grids (41 × 41 over ±35 mm: a 1.75 mm step).
MAP_COUNT = 41


def static_figures(out) -> list:
    """Write the figures of :data:`FIGURES` into ``out``; returns the paths."""
    written = []
    for name, make in FIGURES.items():
        save(make(), out / name)
        written.append(out / name)
    return written


def _jump_figures(out) -> list:
    """The jumps' frames, their animations and the jumps in both engines."""
    written = []
    runs, routings = trajectories_with_contacts(), jump_designs()
    save(figure_jump_frames(runs, routings), out / "jump_frames.png")
    written.append(out / "jump_frames.png")
    for name, trajectory in runs.items():
        path = out / f"jump_{name.replace(', ', '_').replace(' ', '_')}.gif"
        jump_gif(trajectory, path, name, routing=routings[name])
        written.append(path)
    params = takuma_parameters()
    save(figure_engine_jumps(jump_frame(params, jump_designs(params))), out / "engines_jumps.png")
    return written + [out / "engines_jumps.png"]


def _sweep_figures(out) -> list:
    """The outcome maps and the robustness study: the sweeps, each on a pool of its own."""
    printed = printed_jump("successful")
    knee_map = outcome_map(count=MAP_COUNT, progress=False)
    save(figure_outcome_map(knee_map, design_knees(), printed.knee), out / "jump_outcome_map.png")
    hip_map = outcome_map(pulley="hip", count=MAP_COUNT, progress=False)
    save(figure_outcome_map(hip_map, printed_knee=printed.hip, pulley="hip"), out / "jump_outcome_map_hip.png")
    save(figure_robustness(robustness(progress=False)), out / "jump_robustness.png")
    return [out / name for name in ("jump_outcome_map.png", "jump_outcome_map_hip.png", "jump_robustness.png")]


def _ozawa_figures(out) -> list:
    """The atlas and the fingers' simulated grasp and fingertip press."""
    save(figure_atlas(atlas(3)), out / "tdm_atlas.png")
    _, grasps = grasp_table()
    save(figure_finger_grasp(grasps, GRASP_CYLINDER, thickness=Body().thickness), out / "finger_grasp.png")
    grasp_gif(grasps, GRASP_CYLINDER, out / "finger_grasp.gif", thickness=Body().thickness)
    save(figure_index_fingertip(index_fingertip()[0]), out / "index_fingertip.png")
    return [out / name for name in ("tdm_atlas.png", "finger_grasp.png", "finger_grasp.gif", "index_fingertip.png")]


def computed_figures(out) -> list:
    """Write the figures that need a simulation or a sweep (the jumps, their
    animations, the jumps in both engines, the map, the robustness study, the atlas) into ``out``; returns the paths."""
    return _jump_figures(out) + _sweep_figures(out) + _ozawa_figures(out)


def _beside_the_sweeps(out) -> tuple[list, list, list]:
    return static_figures(out), _jump_figures(out), _ozawa_figures(out)


def write_figures(out) -> list:
    """Every figure of the book into ``out`` (what ``python -m repro figures`` writes), in the
    order of :data:`FIGURES` then :func:`computed_figures`; returns the paths.

    The sweeps run here, each on its pool of one worker per core; every other figure, each
    drawn in one process as most of them are, is drawn meanwhile in one forked process beside
    them, so that a core is not idle while the other draws.  Each figure depends only on its own
    inputs and the caches, so the files are the bytes a single process writes."""
    with ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("fork")) as side:
        beside = side.submit(_beside_the_sweeps, out)
        swept = _sweep_figures(out)
        static, jumps, ozawa = beside.result()
    return static + jumps + swept + ozawa
