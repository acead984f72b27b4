"""Every public function and class of ``repro`` is covered by the boundary fuzzing, so
that the next new module cannot skip it.

The walk: every module of the package (``pkgutil.walk_packages``, ``repro.__main__``
left out) and in it every function and class that the module itself defines under a
name without a leading underscore.  Each must be

* fuzzed by a registry: a key of ``PUBLIC`` in tests/test_robustness.py (fuzzed by
  ``test_every_public_function_checks_its_inputs``) or in
  tests/test_robustness_fingers.py (``test_every_public_function_refuses_bad_input_before_simulating``),
  its short key resolved to the full name through :data:`REGISTRY_MODULES`;
* or fed bad input by another test, named in :data:`FUZZED_ELSEWHERE`;
* or without a boundary a user's value crosses, with the reason in :data:`NO_BOUNDARY`.

The lists are checked too: a named test must exist, and an entry must name something
that still exists and that no registry already covers.
"""

import ast
import importlib
import inspect
import pkgutil
from functools import cache
from pathlib import Path

import repro
from tests import test_robustness, test_robustness_fingers

REPOSITORY = Path(__file__).resolve().parents[1]

#: The module that each short prefix of the registries' keys names: a key is
#: ``prefix.name`` (or ``prefix.Class.method``), the prefix the part before the name.
#: No prefix is the start of another followed by a dot, so each key has one reading.
REGISTRY_MODULES = {
    "atlas": "repro.ozawa.tdm.atlas",
    "bridge": "repro.bridge",
    "chain": "repro.takuma.leg.chain",
    "construction": "repro.takuma.leg.construction",
    "datafiles": "repro.common.datafiles",
    "design": "repro.takuma.leg.design",
    "display": "repro.common.display",
    "drawing": "repro.takuma.leg.drawing",
    "experiments": "repro.takuma.studies",
    "finger_experiments": "repro.ozawa.fingers.experiments",
    "finger_scene": "repro.ozawa.fingers.scene",
    "finger_simulation": "repro.ozawa.fingers.bullet",
    "finger_studies": "repro.ozawa.fingers.studies",
    "fingers": "repro.ozawa.fingers.model",
    "geometry": "repro.common.geometry",
    "mechanism": "repro.ozawa.tdm.mechanism",
    "model": "repro.takuma.leg.model",
    "monopod": "repro.takuma.paper.monopod",
    "ozawa.data": "repro.ozawa.data",
    "ozawa.tdm.design": "repro.ozawa.tdm.design",
    "ozawa.report.figures": "repro.ozawa.report.figures",
    "ozawa.report.status": "repro.ozawa.report.status",
    "ozawa.paper.tables": "repro.ozawa.paper.tables",
    "pins": "repro.ozawa.fingers.pins",
    "plotting": "repro.common.plotting",
    "robot": "repro.takuma.leg.body",
    "robotfile": "repro.takuma.leg.robotfile",
    "scene": "repro.takuma.sim.scene",
    "routing": "repro.ozawa.tdm.routing",
    "setups": "repro.takuma.sim.rig",
    "knee_travel": "repro.takuma.sim.knee_travel",
    "simulation": "repro.takuma.sim.bullet",
    "statics": "repro.takuma.leg.statics",
    "status": "repro.status",
    "sweep": "repro.common.sweep",
    "tables": "repro.takuma.paper.tables",
    "takuma.paper.routings": "repro.takuma.paper.routings",
    "takuma.data": "repro.takuma.data",
    "takuma.report.figures": "repro.takuma.report.figures",
    "takuma.report.jump_figures": "repro.takuma.report.jump_figures",
    "takuma.report.status": "repro.takuma.report.status",
    "validate": "repro.common.validate",
}

#: Keys that name a method (fuzzed through a bound method of a fixture object):
#: the full name of the method, which the walk of module names does not list.
REGISTRY_METHODS = {
    "chain.carry": "repro.takuma.leg.chain.Chain.carry",
    "chain.k_to_sigma0": "repro.takuma.leg.chain.Chain.k_to_sigma0",
    "chain.points_to_k": "repro.takuma.leg.chain.Chain.points_to_k",
    "chain.to_k_reference": "repro.takuma.leg.chain.Chain.to_k_reference",
    "finger_simulation.FingerWorld.run": "repro.ozawa.fingers.bullet.FingerWorld.run",
    "fingers.active_tensions": "repro.ozawa.fingers.model.Finger.active_tensions",
    "fingers.command_for": "repro.ozawa.fingers.model.Finger.command_for",
    "fingers.hold": "repro.ozawa.fingers.model.Finger.hold",
}

_ROBUSTNESS = "tests/test_robustness.py::"
_DATA = "tests/test_robustness_data.py::"
_FINGERS = "tests/test_robustness_fingers.py::"
_METRICS = "tests/test_robustness_metrics.py::"
_SWEEP = "tests/common/test_sweep.py::"
_DATAFILES = "tests/common/test_datafiles.py::"
_MEMO = "tests/common/test_memo.py::"
_FINGER_MUJOCO = "tests/ozawa/fingers/test_mujoco.py::"
_ROUTING = "tests/ozawa/tdm/test_routing.py::"
_CHAIN = "tests/takuma/leg/test_chain.py::"
_PULLEYS = "tests/takuma/leg/test_pulleys.py::"
_EXPERIMENTS = "tests/takuma/test_studies.py::"
_MUJOCO_MONOPOD = "tests/takuma/sim/test_mujoco.py::"
_ENGINES = "tests/takuma/test_engines.py::test_public_functions_name_a_bad_argument"
_DISPLAY = "tests/common/test_display.py::"
_TEXTS = _DISPLAY + "test_the_texts_of_values_spans_vectors_and_components"
_SCENE = "tests/takuma/sim/test_scene.py::"
_CONTACTS = "tests/takuma/sim/test_contacts.py::test_the_heel_share_is_the_load_behind_the_middle_of_the_sole"
_ROBOTFILE = "tests/takuma/leg/test_robotfile.py::"
_INVENTORY = "tests/test_inventory.py::test_the_loader_refuses_a_bad_row_naming_file_line_and_column"
_SIMULATION = "tests/takuma/sim/test_bullet.py::"
_LINKAGE = "tests/takuma/leg/test_linkage.py::test_bad_input_is_refused_naming_it"
_STATUS = "tests/test_status.py::"
_CLI_FUZZ = "tests/test_robustness_cli.py::test_every_command_line_keeps_the_promise"
_CORRUPTED_FILES = _DATA + "test_a_corrupted_file_loads_correctly_or_is_refused_naming_it"
_WRONG_OBJECTS = _MUJOCO_MONOPOD + "test_an_object_argument_of_the_wrong_type_is_refused_naming_it_in_either_engine"

#: Fed bad input by a test of its own (not a registry): full name → "file::test".
FUZZED_ELSEWHERE = {
    # The argparse types of the options (TENSION, FORCE, ... of repro.cli.takuma: closures of
    # repro.cli.shared._quantity, so not walked as that module's own) are fuzzed through main:
    # every option gets junk, numbers in every notation and "--".
    "repro.status.cause_badge": _STATUS + "test_the_first_screen_counts_statuses_and_causes_and_says_the_bottom_line",
    "repro.status.bottom_line": _STATUS + "test_the_first_screen_counts_statuses_and_causes_and_says_the_bottom_line",
    **{f"repro.ozawa.paper.evidence.{name}": "tests/ozawa/paper/test_evidence.py::test_the_checks_refuse_bad_input"
       for name in ("printed_matrix_classes", "constraint_statements", "leave_one_out", "leave_one_out_table",
                    "matching_labels")},
    "repro.cli.main": _CLI_FUZZ,
    "repro.common.cachefile.read_entry": _SWEEP + "test_a_damaged_entry_is_reported_once_and_recomputed",
    "repro.common.datafiles.strict_json": _DATA + "test_a_matrix_cell_is_read_exactly_when_it_is_a_matrix_in_range",
    "repro.common.datafiles.json_cell": _DATA + "test_a_matrix_cell_is_read_exactly_when_it_is_a_matrix_in_range",
    "repro.common.datafiles.read_regular_file": _DATAFILES + "test_only_a_regular_file_of_bounded_size_is_read",
    "repro.common.datafiles.read_table": _CORRUPTED_FILES,
    "repro.common.datafiles.read_known": _CORRUPTED_FILES,
    "repro.common.geometry.tangent_directions": _ROBUSTNESS + "test_tangent_directions",
    "repro.common.memo.disk_cached": _MEMO + "test_a_failing_study_stores_nothing_and_a_wrong_call_gets_its_own_error",
    "repro.common.plotting.save": _ROBUSTNESS + "test_the_reported_library_failures_raise_invalid_input_naming_the_argument",
    "repro.common.plotting.save_gif": _ROBUSTNESS + "test_the_reported_library_failures_raise_invalid_input_naming_the_argument",
    "repro.common.status.Entry": _STATUS + "test_an_entry_refuses_a_status_or_cause_outside_the_vocabulary",
    "repro.common.sweep.run": _SWEEP + "test_bad_run_options_are_named",
    "repro.common.validate.describe": _ROBUSTNESS + "test_describe_is_safe_whatever_the_repr_raises",
    "repro.ozawa.data.read": _CORRUPTED_FILES,
    "repro.ozawa.data.ozawa_printed_tables": _CORRUPTED_FILES,
    "repro.ozawa.data.ozawa_printed_examples": _CORRUPTED_FILES,
    "repro.ozawa.data.ozawa_finger_radii": _CORRUPTED_FILES,
    "repro.ozawa.data.ozawa_printed_fingers": _CORRUPTED_FILES,
    "repro.ozawa.data.inventory": _INVENTORY,
    "repro.takuma.data.inventory": _INVENTORY,
    "repro.common.datafiles.read_inventory": _INVENTORY,
    "repro.ozawa.fingers.mujoco.mjcf": _FINGER_MUJOCO + "test_bad_input_is_refused",
    "repro.ozawa.fingers.mujoco.MujocoFinger": _FINGER_MUJOCO + "test_bad_input_is_refused",
    "repro.ozawa.fingers.mujoco.bend": _FINGERS + "test_the_mujoco_finger_refuses_a_bad_command_before_stepping",
    "repro.ozawa.fingers.pins.pin_crossing": _ROBUSTNESS + "test_pin_crossing",
    "repro.ozawa.tdm.routing.plot_routing": _ROUTING + "test_schematic_bad_input",
    "repro.takuma.leg.chain.Chain": _CHAIN + "test_chain_input_is_checked",
    "repro.takuma.data.read": _ROBUSTNESS + "test_corrupted_data_file",
    "repro.takuma.data.takuma_parameters": _CORRUPTED_FILES,
    "repro.takuma.leg.design.construct": _ROBUSTNESS + "test_construct",
    "repro.takuma.studies.jump_task": _EXPERIMENTS + "test_jump_task_runs_or_refuses_any_entry",
    "repro.takuma.studies.timestep_convergence": _EXPERIMENTS + "test_public_functions_name_a_bad_argument",
    "repro.takuma.studies.robustness": _EXPERIMENTS + "test_public_functions_name_a_bad_argument",
    "repro.takuma.studies.robustness_summary": _EXPERIMENTS + "test_public_functions_name_a_bad_argument",
    "repro.takuma.studies.vertical_counts": _EXPERIMENTS + "test_public_functions_name_a_bad_argument",
    "repro.takuma.leg.model.check_tension": _FINGERS + "test_check_tension_accepts_exactly_its_interval",
    "repro.takuma.sim.mujoco.mjcf": _WRONG_OBJECTS,
    "repro.takuma.sim.mujoco.MujocoMonopod": _WRONG_OBJECTS,
    "repro.takuma.sim.mujoco.simulate_jump": _WRONG_OBJECTS,
    "repro.takuma.sim.mujoco.plate_runs": _WRONG_OBJECTS,
    "repro.takuma.sim.mujoco.force_plate": _WRONG_OBJECTS,
    "repro.takuma.leg.robotfile.load_robot": _DATA
    + "test_a_robot_file_with_any_value_for_a_number_loads_or_is_refused_naming_it",
    "repro.takuma.leg.robotfile.robot_from_dict": _ROBOTFILE
    + "test_a_parsed_robot_with_values_beyond_a_float_is_refused_naming_the_key",
    "repro.takuma.paper.monopod.write_monopod_file": _ROBOTFILE
    + "test_a_path_that_cannot_be_written_is_refused_naming_the_argument",
    "repro.takuma.sim.scene.Settings": _SIMULATION + "test_settings_fields_are_bounded",
    "repro.takuma.sim.scene.wire_tension": _SIMULATION + "test_wire_tension_refuses_what_is_not_a_state",
    "repro.takuma.sim.scene.pulley_forces": _SIMULATION + "test_pulley_forces_refuse_bad_points_and_tension",
    **{name: _LINKAGE for name in ("repro.takuma.leg.linkage.Linkage", "repro.takuma.leg.linkage.build",
                                   "repro.takuma.leg.linkage.linkage_urdf", "repro.takuma.leg.body.monopod_linkage",
                                   "repro.takuma.sim.scene.leg_of")},
    "repro.takuma.sim.bullet.Monopod": _WRONG_OBJECTS,
    "repro.takuma.sim.bullet.simulate_jump": _WRONG_OBJECTS,
    "repro.takuma.sim.bullet.plate_runs": _WRONG_OBJECTS,
    "repro.takuma.sim.bullet.force_plate": _WRONG_OBJECTS,
    "repro.takuma.sim.bullet.force_trace": _SIMULATION + "test_run_and_plate_arguments",
    "repro.takuma.sim.scene.JumpMetrics": _METRICS + "test_metrics_are_either_consistent_or_refused",
    "repro.takuma.sim.scene.metrics": _METRICS + "test_a_malformed_trajectory_is_refused",
    "repro.takuma.leg.statics.forward_force": _ROBUSTNESS + "test_forward_force",
    "repro.takuma.leg.statics.required_moment_arms": _ROBUSTNESS + "test_required_moment_arms",
    "repro.takuma.paper.tables.printed_force": _ROBUSTNESS + "test_printed_force",
    **{f"repro.takuma.leg.pulleys.{name}": _PULLEYS + "test_bad_input_is_refused_naming_it"
       for name in ("check_sliding", "check_friction", "default_sides", "wire_path", "capstan_tensions",
                    "path_moment_arms", "pulley_torques", "pulley_force")},
    "repro.takuma.studies.limitations_fit": _EXPERIMENTS + "test_the_limitations_fit_names_a_bad_argument",
    "repro.takuma.studies.best_thin_pin": _EXPERIMENTS + "test_the_best_thin_pin_is_the_grid_s_best_within_the_thin_radius",
    "repro.takuma.report.limitations.figure_limitations": "tests/takuma/report/test_limitations.py::"
    "test_bad_fits_are_refused_naming_them",
    "repro.takuma.report.rig_figures.figure_rig_traces": "tests/takuma/report/test_rig_figures.py::"
    "test_bad_rig_traces_input_is_refused_naming_it",
    "repro.takuma.report.rig_figures.figure_knee_travel": "tests/takuma/report/test_rig_figures.py::"
    "test_bad_knee_travel_input_is_refused_naming_it",
    "repro.takuma.engines.Tolerances": _ENGINES,
    "repro.takuma.engines.sliding_ratio": _ENGINES,
    "repro.takuma.engines.deepest_sinking": _ENGINES,
    "repro.takuma.engines.bullet_frictions": _ENGINES,
    "repro.takuma.engines.mujoco_frictions": _ENGINES,
    "repro.takuma.engines.bullet_jump": _ENGINES,
    "repro.takuma.engines.mujoco_jump": _ENGINES,
    "repro.takuma.engines.jump_frame": _ENGINES,
    "repro.takuma.engines.result_of": _ENGINES,
    "repro.takuma.engines.verdicts": _ENGINES,
    "repro.takuma.engines.largest_gaps": _ENGINES,
    "repro.takuma.engines.largest_apex_gap": _ENGINES,
    "repro.takuma.engines.sole_range": _ENGINES,
    "repro.takuma.engines.caught_leg": _ENGINES,
    "repro.takuma.engines.resting_mujoco": _ENGINES,
    "repro.takuma.engines.reruns": _ENGINES,
    "repro.takuma.engines.flat_landing": _ENGINES,
    "repro.takuma.report.engines.figure_engine_jumps": "tests/takuma/report/test_engines.py::test_bad_input_is_refused",
    "repro.ozawa.fingers.scene.first_touch": _FINGER_MUJOCO
    + "test_the_touching_first_phalanx_is_read_from_either_engines_record",
    "repro.ozawa.fingers.mujoco.grasp_frictions": _FINGER_MUJOCO + "test_bad_input_is_refused",
    "repro.common.display.cell_text": _DISPLAY + "test_cell_text_writes_lists_as_tuples_and_never_a_negative_zero",
    "repro.common.display.reader_table": _DISPLAY + "test_reader_table_words_the_headers_and_splits_on_the_key",
    "repro.common.display.values_text": _TEXTS,
    "repro.common.display.span": _TEXTS,
    "repro.common.display.vector_text": _TEXTS,
    "repro.common.display.computed_printed": _TEXTS,
    "repro.common.display.components": _TEXTS,
    "repro.ozawa.fingers.studies.case_value": "tests/ozawa/fingers/test_studies.py::"
    + "test_one_case_of_a_design_is_read_by_the_start_of_its_name",
    "repro.ozawa.tdm.routing.routing_frame": _ROUTING + "test_the_routing_table_lists_every_tendon_with_its_pulleys",
    "repro.takuma.data.printed_decimals": "tests/takuma/test_data.py::test_the_printed_precision_of_a_column_follows_its_header",
    "repro.takuma.sim.scene.push_side": _SCENE + "test_the_signs_of_push_and_spin_in_words",
    "repro.takuma.sim.scene.spin_sense": _SCENE + "test_the_signs_of_push_and_spin_in_words",
    "repro.takuma.sim.scene.sole_turn_deg": _SCENE + "test_the_sole_turn_is_heel_up_from_the_first_frame",
    "repro.takuma.studies.variation_text": _EXPERIMENTS + "test_every_variation_of_the_robustness_study_has_words",
    **{f"repro.takuma.jump_design.{name}": "tests/takuma/test_jump_design.py::test_bad_input_is_refused_naming_it"
       for name in ("design_for_jump", "requested_push_deg", "jump_simulator", "with_base_com_shift")},
    "repro.takuma.report.jump_figures.figure_push_lean": "tests/takuma/report/test_jump_figures.py::"
    "test_bad_input_is_refused_naming_it",
    "repro.takuma.report.jump_figures.figure_leg_jump_frames": "tests/takuma/report/test_jump_figures.py::"
    "test_the_leg_figure_refuses_bad_input_naming_it",
    "repro.takuma.sim.contacts.stepwise_run": _CONTACTS,
    "repro.takuma.sim.contacts.heel_share": _CONTACTS,
}

_EXCEPTION = "an exception class: the library raises it, no user value is passed to it"
_NO_ARGUMENTS = "takes no arguments"
_SUBPARSERS = "takes the sub-parsers action that repro.cli.build_parser has just made; its options are fuzzed through main"
_RECORD = "a record of results: a dataclass without checks of its own, filled by the library with what it computed"

#: No boundary that a user's value crosses: full name → why (specific, and true of the code).
NO_BOUNDARY = {
    "repro.takuma.leg.robotfile.toml_value": "writes the values that repro.takuma.paper.monopod.monopod_toml took from "
    "checked parameters; no user value reaches it",
    # ---------------------------------------------------------------- exceptions
    "repro.common.cachefile.DamagedEntry": _EXCEPTION,
    "repro.common.errors.ReproError": _EXCEPTION,
    "repro.common.errors.InvalidInputError": _EXCEPTION,
    "repro.common.errors.NoTangentError": _EXCEPTION,
    "repro.common.errors.ParallelLinesError": _EXCEPTION,
    "repro.common.errors.SingularConfigurationError": _EXCEPTION,
    "repro.common.errors.InfeasibleDesignError": _EXCEPTION,
    "repro.common.errors.PulleyOffLinkError": _EXCEPTION,
    "repro.common.errors.DataFileError": _EXCEPTION,
    "repro.takuma.leg.chain.WireThroughLinkError": _EXCEPTION,
    "repro.takuma.leg.chain.ShortSegmentError": _EXCEPTION,
    "repro.takuma.leg.chain.SlackWireError": _EXCEPTION,
    "repro.takuma.leg.chain.NoRoutingError": _EXCEPTION,
    # ---------------------------------------------------------------- no arguments
    "repro.cli.build_parser": _NO_ARGUMENTS,
    "repro.takuma.sim.worlds.take_world": _NO_ARGUMENTS,
    "repro.cli.takuma.add_commands": _SUBPARSERS,
    "repro.cli.takuma.add_jump_command": _SUBPARSERS,
    "repro.cli.ozawa.add_commands": _SUBPARSERS,
    "repro.common.memo.disabled": _NO_ARGUMENTS + " (reads REPRO_NO_CACHE: every text is a valid answer, True unless '' or '0')",
    "repro.ozawa.report.figures.figure_decision_tree": _NO_ARGUMENTS,
    "repro.ozawa.fingers.studies.printed_comparison": _NO_ARGUMENTS,
    "repro.ozawa.fingers.studies.index_bias_basis": _NO_ARGUMENTS,
    "repro.ozawa.fingers.studies.routing_notes": _NO_ARGUMENTS,
    "repro.ozawa.fingers.model.index_matrices": _NO_ARGUMENTS,
    "repro.ozawa.fingers.model.uf_alone": _NO_ARGUMENTS,
    "repro.ozawa.report.status.atlas_entry": _NO_ARGUMENTS,
    "repro.ozawa.report.status.finger_entry": _NO_ARGUMENTS,
    "repro.ozawa.report.status.finger_behaviour_entry": _NO_ARGUMENTS,
    "repro.ozawa.report.status.finger_simulation_entry": _NO_ARGUMENTS,
    "repro.ozawa.report.status.table5_entry": _NO_ARGUMENTS,
    "repro.ozawa.report.status.finger_grasp_entry": _NO_ARGUMENTS,
    "repro.ozawa.paper.evidence.failed_statement_causes": _NO_ARGUMENTS,
    "repro.status.legend_html": _NO_ARGUMENTS,
    "repro.ozawa.report.status.ozawa_entries": _NO_ARGUMENTS,
    "repro.ozawa.paper.statements.statement_checks": _NO_ARGUMENTS,
    "repro.ozawa.paper.tables.reconstructed_matrices": _NO_ARGUMENTS,
    "repro.ozawa.paper.tables.reconstruction_rows": _NO_ARGUMENTS,
    "repro.ozawa.paper.tables.reconstruction_csv": _NO_ARGUMENTS,
    "repro.status.bridge_entry": _NO_ARGUMENTS,
    "repro.status.status_table": _NO_ARGUMENTS,
    "repro.takuma.leg.statics.difference_matrix": _NO_ARGUMENTS,
    "repro.takuma.paper.symbolic.eq4_at_vertical_minus_eq5": _NO_ARGUMENTS,
    "repro.takuma.paper.symbolic.wire_minus_eq2_structure": _NO_ARGUMENTS,
    "repro.takuma.paper.tables.printed_routings": _NO_ARGUMENTS,
    # ---------------------------------------------------------------- records of results
    "repro.common.display.Table": _RECORD + ": the HTML and text that table and split_table made",
    "repro.takuma.jump_design.Trial": _RECORD + ": one evaluation of design_for_jump, the request it designed and its push",
    "repro.takuma.jump_design.JumpDesign": _RECORD + ": the designs, jumps and counts that design_for_jump found",
    "repro.common.display.Matrix": _RECORD + ": the LaTeX that matrices made",
    "repro.ozawa.fingers.mujoco.Run": _RECORD + ": the lists MujocoFinger.run appends to",
    "repro.ozawa.fingers.bullet.Run": _RECORD + ": the lists FingerWorld.run appends to (run checks that it is given a Run)",
    "repro.ozawa.tdm.routing.TendonRouting": _RECORD + ": one tendon of what route computes",
    "repro.ozawa.tdm.routing.Routing": _RECORD + ": what route computes from its checked Jacobian",
    "repro.ozawa.paper.tables.Candidate": _RECORD + ": a reading of a printed row, built by check_row and reconstruct",
    "repro.ozawa.paper.tables.RowCheck": _RECORD + ": what check_row found",
    "repro.ozawa.paper.tables.Reconstruction": _RECORD + ": what reconstruct found",
    "repro.takuma.leg.chain.ChainWrench": _RECORD + ": what chain.forward_force computes",
    "repro.takuma.leg.chain.ChainDesign": _RECORD + ": what construction.design computes",
    "repro.takuma.leg.design.Design": _RECORD + ": what construct computes",
    "repro.takuma.leg.pulleys.WirePath": _RECORD + ": what wire_path computes (path_moment_arms refuses anything else)",
    "repro.takuma.leg.robotfile.Robot": _RECORD + ": what robot_from_dict builds from a checked file",
    "repro.takuma.sim.rig.Reading": _RECORD + ": what rig_reading reads",
    "repro.takuma.leg.statics.ToeWrench": _RECORD + ": what forward_force computes",
    "repro.takuma.paper.tables.Hypothesis": _RECORD + ": one fit of table1_hypotheses",
    "repro.takuma.sim.scene.Trajectory": _RECORD + ": the lists a run appends to (metrics checks one before reading it)",
    # ---------------------------------------------------------------- helpers called only with checked values
    "repro.common.bullet.load_urdf": "called by FingerWorld (repro.ozawa.fingers.bullet) and Monopod "
    "(repro.takuma.sim.bullet, and its subclass Rig of repro.takuma.sim.rig) with the URDF text that the library "
    "generates (urdf() of each module, setups.body_urdf); the book's engines chapter loads robot.urdf()'s text too",
    "repro.common.bullet.configure": "called only by FingerWorld and Monopod with the time step, solver iterations "
    "and gravity of their Settings, which check them on construction",
    "repro.common.bullet.free_link": "called only by FingerWorld and Monopod with a body and link they loaded and the "
    "friction of a checked Body (or 1.0)",
    "repro.common.bullet.World": "a base class without constructor arguments; FingerWorld and Monopod check theirs",
    "repro.common.cachefile.write_entry": "called only by memo.disk_cached and sweep.run, with a path in their cache "
    "folder named by the SHA-256 key they computed and the bytes of a result (sweep.run checks cache_dir first)",
    "repro.common.datafiles.Numbers": "a schema declaration, built only in the SCHEMAS of repro.takuma.data and "
    "repro.ozawa.data at import; no user value reaches it",
    "repro.common.datafiles.Column": "a schema declaration, built only in the SCHEMAS of repro.takuma.data and "
    "repro.ozawa.data at import; no user value reaches it",
    "repro.common.memo.entry_key": "called only by disk_cached's wrapper with a study's bound arguments; one without "
    "a canonical text raises _Unkeyable, which the wrapper catches (the study then runs uncached)",
    "repro.common.plotting.subplots": "forwards its arguments to matplotlib's Figure and Figure.subplots: the layouts "
    "that the figure functions and the book's cells write, not user data",
    "repro.common.plotting.displayed_scale": "takes a Figure made by the library's figure functions (the book's "
    "readability check, tests/test_figures.py)",
    "repro.common.plotting.small_texts": "takes a Figure made by the library's figure functions (the book's "
    "readability check, tests/test_figures.py)",
    "repro.common.plotting.gif_frame": "takes a Figure that jump_gif or grasp_gif has just drawn",
    "repro.common.sweep.fingerprinted_files": "its folders default to the package's and data/; source_fingerprint "
    "passes it its own folders, the defaults when code_fingerprint calls it, temporary copies in tests/common/test_sweep.py",
    "repro.common.sweep.source_fingerprint": "its folders default to the package's and data/; code_fingerprint "
    "calls it with those, tests/common/test_sweep.py with temporary copies",
    "repro.figures.computed_figures": "called only by the command line's figures command, with the folder that "
    "cli._output_folder checked and created (tests/test_cli.py::test_figures_refuses_an_unusable_out_before_any_work)",
    "repro.figures.static_figures": "called only through write_figures, with the folder that cli._output_folder "
    "checked and created",
    "repro.figures.write_figures": "called only by the command line's figures command, with the folder that "
    "cli._output_folder checked and created (tests/test_cli.py::test_figures_refuses_an_unusable_out_before_any_work)",
    "repro.ozawa.report.figures.figure_atlas": "plotting function whose only input is the rows of repro.ozawa.tdm.atlas.atlas",
    "repro.ozawa.report.figures.coincident_groups": "called only by figure_gripper_tensions and figure_finger_grasp with the "
    "tension curves of tensions_over_bend and of simulated Runs",
    "repro.ozawa.report.figures.figure_gripper_tensions": "plotting function whose only input is the rows of "
    "repro.ozawa.fingers.studies.tensions_over_bend (checked there)",
    "repro.ozawa.report.figures.figure_index_fingertip": "plotting function whose only input is the rows of "
    "repro.ozawa.fingers.experiments.index_fingertip (checked there)",
    "repro.ozawa.tdm.routing.routing_legend_handles": "legend entries; its one argument is a flag, read for its truth only",
    "repro.ozawa.report.status.audit_entry": "its frame, when given, is repro.ozawa.paper.tables.audit()'s, as "
    "ozawa_entries passes it",
    "repro.ozawa.report.status.classification_entry": _NO_ARGUMENTS,
    "repro.ozawa.report.status.printed_classes_entry": "its frames, when given, are repro.ozawa.paper.tables.audit()'s and "
    "repro.ozawa.paper.evidence.printed_matrix_classes()'s, as ozawa_entries and the tests pass them",
    "repro.ozawa.report.status.constraint_entries": "its frame, when given, is "
    "repro.ozawa.paper.evidence.leave_one_out_table()'s, as the tests pass it",
    "repro.ozawa.report.status.statement_entries": "its frame, when given, is repro.ozawa.paper.statements.statement_checks()'s, "
    "and its causes failed_statement_causes()'s, as the tests pass them",
    "repro.ozawa.paper.tables.problems": "takes a Candidate and a row of ozawa_printed_tables() (checked on load); called by "
    "check_row, reconstruct and regenerated_tables",
    "repro.ozawa.paper.tables.check_row": "takes a row of ozawa_printed_tables() (checked on load); called by audit",
    "repro.ozawa.paper.tables.text_constraints": "takes a label and the frame of ozawa_printed_tables() (checked on load); "
    "called by reconstruct",
    "repro.status.status_counts": "takes status_table()'s frame, built from the library's Entry records",
    "repro.status.cause_counts": "takes status_table()'s frame, built from the library's Entry records",
    "repro.status.findings_html": "takes status_table()'s frame (the default), built from the library's Entry records",
    "repro.status.status_html": "takes status_table()'s frame (the default), built from the library's Entry records",
    "repro.takuma.leg.construction.check_feasible": "takes a ChainDesign of construction.design (refused otherwise) and a "
    "length checked by as_bounded",
    "repro.takuma.leg.construction.search": "takes the Setup that construction.design builds from its checked arguments; "
    "called only by design",
    "repro.takuma.leg.construction.grid_points": "takes the Setup that construction.design builds; called only by search",
    "repro.takuma.leg.construction.free_bounds": "takes the Setup that construction.design builds; called by grid_points",
    "repro.takuma.leg.construction.combos": "takes a checked Chain; called only by search",
    "repro.takuma.leg.chain.request_in_link_frame": "its force and frame are checked (as_array, FRAMES) and "
    "fuzzed through construction.design's frame argument",
    "repro.takuma.leg.construction.Setup": _RECORD + ": what construction.design builds from its checked arguments",
    "repro.takuma.leg.construction.SearchResult": _RECORD + ": what construction.search returns",
    "repro.takuma.leg.chain.check_chain": "the check itself: refuses what is not a Chain, whatever it is given",
    "repro.takuma.leg.chain.check_regular": "takes the float of Chain.wrench_regularity; called by toe_wrench and design",
    "repro.takuma.leg.chain.segment_distance": "unchecked helper on the arrays of a checked routing (ChainDesign.gaps)",
    "repro.takuma.leg.chain.segment_distances_xy": "unchecked vectorised helper of construction.search on the arrays it builds",
    "repro.takuma.leg.chain.segments_cross": "unchecked vectorised helper of construction.search on the arrays it builds",
    "repro.takuma.leg.drawing.draw_design": "plotting function whose inputs are an axis and a ChainDesign of "
    "construction.design, besides a labels flag (read for its truth) and a title that matplotlib writes as text",
    "repro.takuma.leg.design.default_p1_distance": "takes the private _Setup that construct builds from its checked "
    "arguments; called only by construct",
    "repro.takuma.report.figures.draw_design": "plotting function whose inputs are an axis, a Design of construct and the "
    "MonopodParameters it was made with, besides a labels flag read for its truth",
    "repro.takuma.sim.scene.segment_forces": "called only by the PyBullet step loop, on points it computed from the "
    "engine's state; pulley_forces is the checked entry",
    "repro.takuma.sim.scene.cylinder_tension": "called only by the step loops of both engines, with the engine's own state; "
    "wire_tension is the checked entry",
    "repro.takuma.sim.scene.metrics_of_series": "called only by repro.takuma.sim.bullet._jump, on series it has just checked "
    "finite and of one length; metrics is the checked entry",
    "repro.takuma.sim.scene.plate_settings": "picks settings out of the keywords of plate_runs, force_plate and force_trace and "
    "refuses any that is not a Settings; those three are fuzzed with wrong objects (test_mujoco_monopod)",
    "repro.ozawa.tdm.mechanism.classify_ranks_unchecked": "called only by repro.ozawa.tdm.atlas.count on ranks it computed from "
    "its checked joints and tendons; classify_ranks is the checked entry",
    "repro.takuma.data.PrintedJump": _RECORD + ": built by printed_jump from the validated data file",
    "repro.common.display.glue": "hands a value that a chapter computed to myst-nb's glue; it formats nothing and reads "
    "no user value",
    "repro.takuma.sim.scene.run_plate": "called only by plate_runs of repro.takuma.sim.bullet and of "
    "repro.takuma.sim.mujoco, with their world class and arguments",
    "repro.takuma.sim.scene.plate_reading": "called only by force_plate of both engines, with the two runs of "
    "plate_runs and their Settings",
    "repro.takuma.sim.worlds.return_world": "called only by Monopod.close with the client that take_world gave it",
    "repro.takuma.report.status.rms": "called only by the entries of this module on arrays the library computed",
}


def public_names() -> dict[str, object]:
    """Full name → object of every public function and class of the package."""
    found = {}
    for info in pkgutil.walk_packages(repro.__path__, "repro."):
        if info.name == "repro.__main__":
            continue
        module = importlib.import_module(info.name)
        for name, value in vars(module).items():
            if name.startswith("_") or not (inspect.isfunction(value) or inspect.isclass(value)):
                continue
            if getattr(value, "__module__", None) == module.__name__:
                found[f"{module.__name__}.{name}"] = value
    return found


def resolve(key: str) -> str:
    """The full name of a registry key."""
    if key in REGISTRY_METHODS:
        return REGISTRY_METHODS[key]
    prefixes = [prefix for prefix in REGISTRY_MODULES if key.startswith(prefix + ".")]
    assert len(prefixes) == 1, f"registry key {key!r} has {len(prefixes)} readings in REGISTRY_MODULES: {prefixes}"
    return REGISTRY_MODULES[prefixes[0]] + key[len(prefixes[0]) :]


def registry_keys() -> list[str]:
    return [*test_robustness.PUBLIC, *test_robustness_fingers.PUBLIC]


def lookup(full: str):
    """The object a full name names (a module attribute or a class's method), or None."""
    parts = full.split(".")
    for split in range(len(parts) - 1, 0, -1):
        try:
            value = importlib.import_module(".".join(parts[:split]))
        except ImportError:
            continue
        for part in parts[split:]:
            value = getattr(value, part, None)
        return value
    return None


@cache
def collectable_tests(path: str) -> frozenset[str]:
    """The test functions pytest collects from ``path`` (module level, and in ``Test`` classes)."""
    tree = ast.parse((REPOSITORY / path).read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name.startswith("test"):
            names.add(node.name)
        elif isinstance(node, ast.ClassDef) and node.name.startswith("Test"):
            names |= {f"{node.name}::{n.name}" for n in node.body if isinstance(n, ast.FunctionDef) and n.name.startswith("test")}
    return frozenset(names)


def test_every_public_function_is_covered_by_the_boundary_fuzzing():
    covered = {resolve(key) for key in registry_keys()} | set(FUZZED_ELSEWHERE) | set(NO_BOUNDARY)
    missing = sorted(set(public_names()) - covered)
    assert not missing, (
        f"{len(missing)} public functions or classes are neither fuzzed nor exempt: add each to PUBLIC in "
        "tests/test_robustness.py (or tests/test_robustness_fingers.py), name the test that feeds it bad input in "
        "FUZZED_ELSEWHERE, or say in NO_BOUNDARY why it has no boundary:\n  " + "\n  ".join(missing)
    )


def test_every_registry_key_names_a_function_that_exists():
    assert set(REGISTRY_METHODS) <= set(registry_keys()), sorted(set(REGISTRY_METHODS) - set(registry_keys()))
    names = public_names()
    wrong = [f"{key} → {resolve(key)}" for key in registry_keys()
             if (resolve(key) not in names if key not in REGISTRY_METHODS else lookup(resolve(key)) is None)]  # fmt: skip
    assert not wrong, "registry keys that name nothing in the package:\n  " + "\n  ".join(wrong)


def test_the_lists_name_only_what_exists_and_no_registry_covers():
    names = public_names()
    registered = {resolve(key) for key in registry_keys()}
    for listing in (FUZZED_ELSEWHERE, NO_BOUNDARY):
        gone = sorted(set(listing) - set(names))
        assert not gone, "listed but no longer in the package:\n  " + "\n  ".join(gone)
        twice = sorted(set(listing) & registered)
        assert not twice, "listed but already a registry key:\n  " + "\n  ".join(twice)
    both = sorted(set(FUZZED_ELSEWHERE) & set(NO_BOUNDARY))
    assert not both, f"both fuzzed elsewhere and without a boundary: {both}"
    empty = sorted(name for name, reason in NO_BOUNDARY.items() if len(reason.strip()) < 15)
    assert not empty, f"no specific reason given: {empty}"


def test_every_test_named_in_fuzzed_elsewhere_exists():
    wrong = []
    for name, where in FUZZED_ELSEWHERE.items():
        path, _, test = where.partition("::")
        if not (REPOSITORY / path).is_file() or test not in collectable_tests(path):
            wrong.append(f"{name}: {where}")
    assert not wrong, "tests that do not exist:\n  " + "\n  ".join(wrong)
