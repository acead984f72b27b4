"""The command line on robot description files: design → force → jump round trips
through the printed text, the paper's monopod unchanged without --robot, and the
refusals."""

import contextlib
import io
import json
import math

import numpy as np
import pytest

from repro.cli import main
from repro.common.datafiles import REPOSITORY
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.design import construct
from repro.takuma.paper.tables import table_coordinates

LONG_LEG = str(REPOSITORY / "examples" / "robots" / "long_leg.toml")
TOE_LEG = str(REPOSITORY / "examples" / "robots" / "toe_leg.toml")


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="module")
def monopod_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("robots") / "monopod.toml"
    assert main(["monopod-file", "--out", str(path)]) == 0
    return str(path)


@pytest.mark.parametrize("statics", ["paper", "wire"])
def test_design_without_robot_is_todays(capsys, statics):
    """The monopod's routing of the one N-joint search, which design.py's construct finds to
    rounding (1.9e-11 m at most over the monopod's requests: the same grid, Brent's refinement)."""
    code, out, _ = run(capsys, "design", "--fx", "0.25", "--fy", "-5.8", "--statics", statics)
    assert code == 0
    params = takuma_parameters()
    design = construct(params, (0.25, -5.8), statics=statics)
    knee, hip = table_coordinates(params, design.points)
    printed = json.loads(out)
    assert set(printed) == {
        "statics",
        "fx",
        "fy",
        "tension",
        "knee",
        "hip",
        "radii_mm",
        "moment_arms_mm",
        "p1_along_t1",
        "gaps_mm",
        "force_world",
    }
    assert (printed["statics"], printed["fx"], printed["fy"], printed["tension"]) == (statics, 0.25, -5.8, 10.0)
    assert np.allclose(printed["knee"] + printed["hip"], knee.tolist() + hip.tolist(), rtol=0, atol=1e-9)
    assert np.allclose(printed["radii_mm"], design.radii * 1e3, rtol=1e-12, atol=0)
    assert abs(printed["p1_along_t1"] - float((design.points[1] - design.points[0]) @ design.t1.direction)) < 1e-9


def test_design_defaults_to_the_wire_statics(capsys):
    _, default, _ = run(capsys, "design", "--fx", "0.25", "--fy", "-5.8")
    _, wire, _ = run(capsys, "design", "--fx", "0.25", "--fy", "-5.8", "--statics", "wire")
    assert json.loads(default)["statics"] == "wire" and default == wire


#: ``repro design --fx 0.25 --fy -5.8`` as printed before robot files existed (commit 44e7be9).
BEFORE_ROBOT_FILES = {
    "paper": {"knee": [-0.014152623483474474, 0.09075975048985213], "hip": [-0.026685103323454792, 0.2254967857675788],
              "radii_mm": [12.373042977288483, 0.49099086551775833, 17.400000000000002], "p1_along_t1": 0.054688453180984926},
    "wire": {"knee": [-0.007564880616893865, 0.10811070461178754], "hip": [-0.016973137253896733, 0.2299854509528969],
             "radii_mm": [11.882052111770726, 16.909009134482243, 17.400000000000002], "p1_along_t1": 0.04399585917216961},
}  # fmt: skip


@pytest.mark.parametrize("statics", ["paper", "wire"])
def test_design_without_robot_prints_what_it_printed_before(capsys, statics):
    code, out, _ = run(capsys, "design", "--fx", "0.25", "--fy", "-5.8", "--statics", statics)
    assert code == 0
    printed = json.loads(out)
    for key, value in BEFORE_ROBOT_FILES[statics].items():
        assert np.allclose(printed[key], value, rtol=0, atol=1e-9 if key != "radii_mm" else 1e-12), key


@pytest.mark.parametrize("statics", ["paper", "wire"])
def test_monopod_file_designs_what_the_paper_monopod_designs(capsys, monopod_file, statics):
    _, plain, _ = run(capsys, "design", "--fx", "0", "--fy", "-6.8", "--statics", statics)
    code, out, _ = run(capsys, "design", "--robot", monopod_file, "--fx", "0", "--fy", "-6.8", "--statics", statics)
    assert code == 0
    plain, robot = json.loads(plain), json.loads(out)
    # One search for both: the same routing to the last digit.
    assert robot["free"] == [plain["p1_along_t1"]] and robot["gaps_mm"] == plain["gaps_mm"]
    assert robot["radii_mm"] == plain["radii_mm"] and robot["moment_arms_mm"] == plain["moment_arms_mm"]
    assert np.allclose(robot["pulleys"], [plain["hip"], plain["knee"]], rtol=0, atol=1e-15)


@pytest.mark.parametrize("robot", ["monopod", LONG_LEG, TOE_LEG])
@pytest.mark.parametrize("statics", ["paper", "wire"])
def test_design_output_is_force_input_verbatim(capsys, monopod_file, robot, statics):
    path = monopod_file if robot == "monopod" else robot
    request = ("--fx", "0", "--fy", "-6.8") if robot == "monopod" else ("--magnitude", "3", "--xi", repr(math.pi / 2))
    code, out, err = run(capsys, "design", "--robot", path, *request, "--statics", statics)
    if code:
        pytest.fail(err)
    designed = json.loads(out)
    # The whole printed design, and its pulleys alone, are both accepted by force.
    for pulleys in (out, json.dumps(designed["pulleys"])):
        code, forced, err = run(capsys, "force", "--robot", path, "--pulleys", pulleys, "--statics", statics)
        assert code == 0, err
        force = json.loads(forced)
        assert abs(force["fx"] - designed["fx"]) < 1e-9 and abs(force["fy"] - designed["fy"]) < 1e-9
        assert abs(force["residual"]) < 1e-9 and force["unbalanced"] < 1e-9


def test_design_to_jump_round_trip(capsys):
    code, out, _ = run(capsys, "design", "--robot", LONG_LEG, "--magnitude", "4", "--xi", repr(math.pi / 2), "--statics", "wire")
    assert code == 0
    code, jumped, err = run(capsys, "jump", "--robot", LONG_LEG, "--pulleys", out, "--json")
    assert code == 0, err
    metrics = json.loads(jumped)
    assert set(metrics) == {"lifted_off", "liftoff_time_s", "apex_rise_m", "drift_m", "push_angle_deg", "spin_deg_s",
                            "knee_path_mm", "knee_path_angle_deg"}  # fmt: skip
    assert metrics["lifted_off"]


def test_design_for_jump_round_trips_through_jump(capsys):
    """The refined routing of ``design --for-jump``, fed to ``jump --pulleys`` as printed,
    jumps with the push it reported; the static one too."""
    request = ("--robot", LONG_LEG, "--magnitude", "4", "--xi", repr(math.pi / 2), "--for-jump")
    code, out, err = run(capsys, "design", *request, "--json")
    assert code == 0, err
    printed = json.loads(out)
    assert printed["met"] and abs(printed["refined"]["push_deg"] - printed["requested_push_deg"]) <= printed["tolerance_deg"]
    assert abs(printed["static"]["push_deg"]) > printed["tolerance_deg"]
    for name in ("static", "refined"):
        code, jumped, err = run(capsys, "jump", "--robot", LONG_LEG, "--pulleys", json.dumps(printed[name]), "--json")
        assert code == 0, err
        assert json.loads(jumped)["push_angle_deg"] == printed[name]["push_deg"]
    code, text, _ = run(capsys, "design", *request)
    assert code == 0 and json.dumps(printed["refined"]["pulleys"]) in text and text.rstrip().splitlines()[-1].startswith("met")


def test_design_for_jump_not_met_within_its_bound_says_so(capsys):
    argv = ("design", "--robot", LONG_LEG, "--magnitude", "4", "--xi", repr(math.pi / 2), "--for-jump", "--max-simulations", "1")
    code, out, err = run(capsys, *argv, "--json")
    assert code == 1 and err == "" and json.loads(out)["met"] is False and json.loads(out)["simulations"] == 1
    code, out, _ = run(capsys, *argv)
    assert code == 1 and "NOT met" in out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (("--robot", LONG_LEG, "--engine", "mujoco"), "--engine needs --for-jump"),
        (("--robot", LONG_LEG, "--json", "--tolerance", "1"), "--json, --tolerance need --for-jump"),
        (("--for-jump",), "--for-jump needs --robot"),
        (("--robot", LONG_LEG, "--com-range", "0.01"), "--com-range needs --for-jump"),
        (("--robot", LONG_LEG, "--for-jump", "--com-range", "0.5"), "--com-range"),
        (("--robot", LONG_LEG, "--for-jump", "--com-range", "0"), "--com-range"),
    ],
)
def test_design_for_jump_options_are_refused_out_of_place(capsys, argv, message):
    code, out, err = run(capsys, "design", "--magnitude", "4", "--xi", "1.5", *argv)
    assert code == 2 and out == "" and message in err


def test_a_moved_trunk_centre_of_mass_is_printed_for_the_file_and_reruns_as_reported(capsys, tmp_path):
    """``--com-range`` meets the two-joint leg's vertical request that direction and size miss; the
    centre of mass it prints, stated as the file's ``links[0].com``, reruns the reported jump."""
    two = REPOSITORY / "examples" / "robots" / "two_joint_leg.toml"
    request = ("design", "--robot", str(two), "--magnitude", "5", "--xi", repr(math.pi / 2), "--for-jump")
    code, out, _ = run(capsys, *request, "--json")
    assert code == 1 and json.loads(out)["refined"]["base_com"] is None
    code, out, err = run(capsys, *request, "--com-range", "0.02", "--json")
    assert code == 0, err
    refined = json.loads(out)["refined"]
    assert 0 < abs(refined["com_shift"]) <= 0.02 and refined["base_com"][0] == refined["com_shift"]
    text = two.read_text()
    moved = tmp_path / "moved.toml"
    moved.write_text(text.replace('name = "trunk"\n', f'name = "trunk"\ncom = {json.dumps(refined["base_com"])}\n', 1))
    code, jumped, err = run(capsys, "jump", "--robot", str(moved), "--pulleys", json.dumps(refined), "--json")
    assert code == 0, err
    assert json.loads(jumped)["push_angle_deg"] == refined["push_deg"]
    code, text, _ = run(capsys, *request, "--com-range", "0.02")
    assert code == 0 and f"links[0].com = {json.dumps(refined['base_com'])} m" in text


def test_jump_on_the_monopod_file_is_the_paper_monopods_jump(capsys, monopod_file):
    knee, hip = ["-0.01", "0.09"], ["-0.03", "0.23"]
    _, plain, _ = run(capsys, "jump", "--knee", *knee, "--hip", *hip, "--json")
    pulleys = json.dumps([[-0.03, 0.23], [-0.01, 0.09]])
    code, robot, err = run(capsys, "jump", "--robot", monopod_file, "--pulleys", pulleys, "--json")
    assert code == 0, err
    plain, robot = json.loads(plain), json.loads(robot)
    assert plain.keys() == robot.keys()
    for key in plain:
        if isinstance(plain[key], float):
            assert robot[key] == pytest.approx(plain[key], rel=1e-6, abs=1e-9)
        else:
            assert robot[key] == plain[key]


@pytest.mark.parametrize(
    "argv, message",
    [
        (["jump", "--robot", TOE_LEG, "--pulleys", "[[0,0.2],[0,0.1],[0,0.02]]"],
         "key 'links[i].mass': the simulation needs a mass for every link"),  # fmt: skip
        (["plate", "--robot", TOE_LEG, "--pulleys", "[[0,0.2],[0,0.1],[0,0.02]]"],
         "key 'links[i].mass': the simulation needs a mass for every link"),  # fmt: skip
        (["plate", "--robot", LONG_LEG, "--pulleys", "[[-0.2, 0.2], [0, 0.1]]"], "more than its bracket's reach"),
        (["plate", "--knee", "0", "0.1", "--hip", "0", "0.2", "--mount", "glued"], "invalid choice"),
        (["plate"], "plate needs --knee and --hip"),
        (["jump", "--robot", str(REPOSITORY / "examples" / "robots" / "two_joint_leg.toml"), "--pulleys", "[[-0.06, 0.16]]",
          "--gif", "/tmp/two.gif"], "--gif draws a leg of 3 joints"),  # fmt: skip
        (["force", "--robot", LONG_LEG, "--pulleys", "[[0, 0.2]]"], "--pulleys must hold 2 [x, y] pairs"),
        (["force", "--robot", LONG_LEG, "--pulleys", "[[0, 0.2], [0, 5]]"], "beyond ±1 m"),
        (["force", "--robot", LONG_LEG, "--pulleys", '{"tension": 3}'], "the output of design"),
        (["force", "--robot", LONG_LEG, "--pulleys", "[[0, 0.2], [0, NaN]]"], "--pulleys must be JSON"),
        (["force", "--robot", LONG_LEG, "--knee", "0", "0.1", "--hip", "0", "0.2"], "with --robot the pulleys are given as"),
        (["force", "--pulleys", "[[0, 0.2], [0, 0.1]]"], "--pulleys needs --robot"),
        (["force", "--robot", LONG_LEG], "force --robot needs --pulleys"),
        (["design", "--robot", LONG_LEG, "--fx", "0"], "design needs the toe force"),
        (["design", "--robot", LONG_LEG, "--fx", "0", "--fy", "-3", "--magnitude", "3", "--xi", "1"], "one pair, not both"),
        (["design", "--robot", "/nonexistent.toml", "--fx", "0", "--fy", "-3"], "cannot read the robot file"),
        (["design", "--fx", "0", "--fy", "-3", "--free", "0.1"], "--free needs --robot"),
        (["design", "--robot", LONG_LEG, "--fx", "0", "--fy", "-3", "--free", "0.1", "0.2"], "has 1 free distance"),
        (["design", "--robot", LONG_LEG, "--fx", "0", "--fy", "-1", "--statics", "paper"], "no routing of the construction"),
        (["jump", "--robot", LONG_LEG, "--pulleys", "[[-0.2, 0.2], [0, 0.1]]"], "more than its bracket's reach"),
        (["monopod-file", "--out", "/tmp/monopod.txt"], "must end in .toml"),
    ],
)
def test_refusals(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2 and not out
    assert message in err and err.count("\n") == 1


ROBOT_COMMANDS = [
    ["design", "--fx", "0", "--fy", "-3"],
    ["force", "--pulleys", "[[0, 0.2], [0, 0.1]]"],
    ["jump", "--pulleys", "[[0, 0.2], [0, 0.1]]"],
]


@pytest.mark.parametrize("command", ROBOT_COMMANDS, ids=lambda argv: argv[0])
def test_a_fifo_as_robot_file_is_refused_at_once(capsys, tmp_path, command):
    import os
    import signal

    fifo = tmp_path / "robot.toml"
    os.mkfifo(fifo)

    def hung(signum, frame):
        pytest.fail(f"{command[0]} --robot waited for a writer on the FIFO")

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(5)
    try:
        code, out, err = run(capsys, command[0], "--robot", str(fifo), *command[1:])
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert code == 2 and not out
    assert err.startswith(f"error: {fifo}: not a regular file (files are read only from a file") and err.count("\n") == 1


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("tension = 10.0", "tension = 1" + "0" * 400, "key 'tension': 1000"),
        ("length = 0.11", "length = " + "3" * 400, "key 'links[1].length': 3333"),
        ("p0 = [-0.04, 0.275]", "p0 = [" + "4" * 400 + ", 0.275]", "key 'wire.p0[0]': 4444"),
        ("tension = 10.0", "tension = 1" + "0" * 5000, "line 6: an integer of more than 4300 digits"),
        ("tension = 10.0", "tension = " + "[" * 100_000 + "]" * 100_000, "nested too deeply"),
    ],
    ids=["tension", "length", "p0", "5001 digits", "nested"],
)
@pytest.mark.parametrize("command", ROBOT_COMMANDS, ids=lambda argv: argv[0])
def test_a_robot_file_value_beyond_a_float_is_one_line_naming_file_and_key(capsys, tmp_path, command, old, new, message):
    from repro.takuma.paper.monopod import monopod_toml

    text = monopod_toml()
    assert old in text
    path = tmp_path / "robot.toml"
    path.write_text(text.replace(old, new, 1))
    code, out, err = run(capsys, command[0], "--robot", str(path), *command[1:])
    assert code == 2 and not out
    assert err.startswith(f"error: {path}: ") and message in err and err.count("\n") == 1 and len(err) < 300, err


def test_readme_and_help_state_the_jump_design_s_defaults(capsys):
    from repro.takuma.jump_design import MAGNITUDE_FACTORS, MAX_SIMULATIONS, TOLERANCE_DEG

    readme = " ".join((REPOSITORY / "README.md").read_text().split())
    sizes = ", ".join(f"{f:g}" for f in MAGNITUDE_FACTORS[1:-1]) + f" and {MAGNITUDE_FACTORS[-1]:g} × F"
    assert sizes in readme and f"(default {TOLERANCE_DEG:g}°)" in readme and f"(default {MAX_SIMULATIONS};" in readme
    with pytest.raises(SystemExit):
        main(["design", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert f"(default {TOLERANCE_DEG:g})" in text and f"(default {MAX_SIMULATIONS})" in text and "--for-jump" in text
    assert "--com-range" in text and "--com-range" in readme


#: The example legs of two and five joints with the vertical push their routings are designed for.
N_JOINT_LEGS = {2: ("two_joint_leg.toml", "5"), 5: ("five_joint_leg.toml", "4")}


@pytest.fixture(scope="module")
def n_joint_designs():
    """The text design --robot prints for each leg of N_JOINT_LEGS (one search each)."""
    printed = {}
    for n, (name, force) in N_JOINT_LEGS.items():
        path = str(REPOSITORY / "examples" / "robots" / name)
        with contextlib.redirect_stdout(io.StringIO()) as out:
            assert main(["design", "--robot", path, "--magnitude", force, "--xi", repr(math.pi / 2)]) == 0
        printed[n] = (path, out.getvalue())
    return printed


@pytest.mark.parametrize("engine", ["pybullet", "mujoco"])
@pytest.mark.parametrize("n", N_JOINT_LEGS)
def test_design_to_jump_round_trip_of_legs_of_two_and_five_joints(capsys, n_joint_designs, n, engine):
    path, out = n_joint_designs[n]
    code, jumped, err = run(capsys, "jump", "--robot", path, "--pulleys", out, "--engine", engine, "--json")
    assert code == 0, err
    assert json.loads(jumped)["lifted_off"]


@pytest.mark.parametrize("engine", ["pybullet", "mujoco"])
def test_plate_reads_the_design_of_a_leg_of_two_joints(capsys, n_joint_designs, engine):
    """The plate command: the welded plate's reading beside the statics' force (within the
    1 % of tests/takuma/sim/test_legs.py), for the routing design --robot printed."""
    path, out = n_joint_designs[2]
    code, read, err = run(capsys, "plate", "--robot", path, "--pulleys", out, "--engine", engine, "--json")
    assert code == 0, err
    reading = json.loads(read)
    assert set(reading) == {"engine", "mount", "tension", "fx", "fy", "static_fx", "static_fy"}
    assert reading["mount"] == "welded" and reading["engine"] == engine and abs(reading["static_fy"] + 5.0) < 1e-9
    assert math.hypot(reading["fx"] - reading["static_fx"], reading["fy"] - reading["static_fy"]) < 0.05


def test_a_robot_file_s_jump_is_animated_with_its_own_leg_and_mass(capsys, monkeypatch, tmp_path):
    """jump --robot --gif draws the file's links and heel and uses its mass, not the paper's monopod's."""
    import repro.takuma.report.jump_figures as jump_figures
    from repro.takuma.leg.robotfile import load_robot

    drawn = {}
    monkeypatch.setattr(jump_figures, "jump_gif", lambda trajectory, path, title, **kwargs: drawn.update(kwargs))
    path = REPOSITORY / "examples" / "robots" / "long_leg.toml"
    code, printed, err = run(capsys, "design", "--robot", str(path), "--magnitude", "4", "--xi", repr(math.pi / 2))
    assert code == 0, err
    code, _, err = run(capsys, "jump", "--robot", str(path), "--pulleys", printed, "--gif", str(tmp_path / "j.gif"))
    assert code == 0, err
    robot = load_robot(path)
    assert drawn["params"] == robot.monopod_parameters() and drawn["total_mass"] == sum(robot.masses)
    assert drawn["params"] != takuma_parameters()
