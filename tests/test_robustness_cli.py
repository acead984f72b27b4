"""The command line keeps its promise for every form of input: exit status 0, or 2 with
exactly one ``error: …`` line on stderr and nothing on stdout; never a traceback, a
warning or a NaN in the output; numbers in every notation the program prints are read
back; bad input is refused before any simulation or figure is made.

PyBullet, the figures and the full atlas are replaced by stand-ins here (they are
tested elsewhere); what is fuzzed is everything in front of them.  The number of
generated inputs is printed at the end of the run (``pytest_terminal_summary``).
"""

import argparse
import json
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from repro import cli
from repro.cli import ozawa as ozawa_cli
from repro.cli.shared import NUMBER
from repro.common.datafiles import REPOSITORY
from repro.ozawa.tdm.atlas import atlas
from repro.takuma.leg.model import MAX_LENGTH, MAX_TENSION, MIN_TENSION
from repro.takuma.paper.monopod import monopod_toml
from tests.conftest import ROBUSTNESS_COUNTS

FUZZ = settings(max_examples=1200, deadline=None, suppress_health_check=list(HealthCheck))
LONG_LEG = str(REPOSITORY / "examples" / "robots" / "long_leg.toml")

#: Robot files (in the fuzz's folder) whose tension is beyond a float, beyond Python's
#: int-string limit, or nested too deeply to parse; and a FIFO, ``fifo.toml``.
BROKEN_ROBOTS = {"huge.toml": "1" + "0" * 400, "digits.toml": "1" + "0" * 5000, "deep.toml": "[" * 100_000 + "]" * 100_000}
SMALL_ATLAS = atlas(1)


@pytest.fixture(scope="module")
def stand_ins(tmp_path_factory):
    """Cheap stand-ins for PyBullet, the figures and the atlas; every output path the
    fuzz makes up lands in a temporary folder."""
    import os

    import repro.figures
    import repro.takuma.report.figures
    import repro.takuma.sim.bullet as simulation
    import repro.takuma.sim.mujoco as mujoco_monopod
    from repro.takuma.sim.scene import NO_LIFTOFF

    calls = {"jump": [], "figures": 0}

    def fake_jump(params, points, *, actuator, **options):  # options: the body, when the command line sets one
        assert MIN_TENSION <= actuator.tension <= MAX_TENSION
        calls["jump"].append(points)
        return NO_LIFTOFF, None

    def fake_gif(trajectory, path, title, **drawing):
        with open(path, "wb") as file:
            file.write(b"GIF89a")

    def fake_figures(out):
        calls["figures"] += 1
        return []

    patch = pytest.MonkeyPatch()
    patch.setattr(simulation, "simulate_jump", fake_jump)
    patch.setattr(mujoco_monopod, "simulate_jump", fake_jump)
    patch.setattr(repro.takuma.report.jump_figures, "jump_gif", fake_gif)
    patch.setattr(repro.figures, "write_figures", fake_figures)
    patch.setattr(ozawa_cli, "atlas", lambda n: SMALL_ATLAS)
    patch.setattr(ozawa_cli, "_simulated_bends", lambda finger, index: [])
    folder = tmp_path_factory.mktemp("cli_fuzz")
    previous = os.getcwd()
    os.chdir(folder)
    os.mkfifo("fifo.toml")
    text = monopod_toml()
    for name, value in BROKEN_ROBOTS.items():
        (folder / name).write_text(text.replace("tension = 10.0", f"tension = {value}"))
    yield calls
    os.chdir(previous)
    patch.undo()


def check(capsys, argv):
    """Run ``argv``; check the promise; return (status, stdout)."""
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    assert code in (0, 2), (argv, code)
    assert "Traceback" not in err and "Warning" not in err, (argv, err)
    if code == 2:
        assert out == "", (argv, out)
        assert err.startswith("error: ") and len(err.strip().splitlines()) == 1, (argv, err)
    else:
        assert err == "", (argv, err)
        if "--json" in argv or argv[0] in ("design", "force"):
            json.loads(out, parse_constant=lambda name: pytest.fail(f"{name} in the output of {argv}"))
    return code, out


def float_texts(low: float, high: float):
    """A number in [low, high] written in any notation the program prints (repr, JSON,
    %g, %e), and some it does not."""
    number = st.floats(low, high, allow_nan=False)
    return st.one_of(
        number.map(repr),
        number.map(json.dumps),
        number.map(lambda x: f"{x:.4g}"),
        number.map(lambda x: f"{x:.6g}"),
        number.map(lambda x: f"{x:e}"),
        number.map(lambda x: f"{x:E}"),
    )


junk = st.one_of(
    st.text(max_size=6),
    st.sampled_from(["--", "-", "", " ", "nan", "-inf", "1e999", "-1e-999", "1_0", "٣", "0x10", "1e", ".", "+", "--x",
                     "[[1,1],[1,-1]]", "[[1e400]]", "[" * 50, "[[NaN]]", "[[" + "9" * 400 + "]]", "none", "paper", "wire"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
)  # fmt: skip
value = st.one_of(float_texts(-1.0, 1.0), float_texts(-1e3, 1e3), junk)
matrix_text = st.lists(st.lists(st.integers(-2, 2), min_size=1, max_size=3), min_size=1, max_size=5).map(json.dumps)

#: Every option of every command, with the number of values it takes.
OPTIONS = {
    "design": {"--fx": 1, "--fy": 1, "--magnitude": 1, "--xi": 1, "--tension": 1, "--statics": 1, "--p1-along-t1": 1,
               "--robot": 1, "--free": 1, "--for-jump": 0, "--engine": 1, "--json": 0, "--tolerance": 1,
               "--max-simulations": 1},
    "force": {"--knee": 2, "--hip": 2, "--tension": 1, "--statics": 1, "--robot": 1, "--pulleys": 1},
    "jump": {"--knee": 2, "--hip": 2, "--tension": 1, "--json": 0, "--gif": 1, "--robot": 1, "--pulleys": 1, "--engine": 1},
    "classify": {"--active": 1, "--passive": 1, "--json": 0},
    "finger": {"--design": 1, "--json": 0, "--simulate": 0},
    "atlas": {"--max-joints": 1, "--json": 0},
    "figures": {"--out": 1},
    "table1": {},
}


@st.composite
def command_lines(draw):
    command = draw(st.sampled_from(sorted(OPTIONS)))
    argv = [command]
    for _ in range(draw(st.integers(0, 6))):
        if not OPTIONS[command]:
            break
        option = draw(st.sampled_from(sorted(OPTIONS[command])))
        count = OPTIONS[command][option]
        pool = {
            "--active": st.one_of(matrix_text, junk),
            "--passive": st.one_of(matrix_text, junk),
            "--statics": st.sampled_from(["paper", "wire", "magic", "--"]),
            "--design": st.sampled_from(["a", "b", "c", "index", "d", "--"]),
            "--max-joints": st.sampled_from(["1", "2", "3", "4", "0", "-1", "1.0", "--", "+1", "٣"]),
            "--out": st.sampled_from(["out", "out/sub", "", "a\0b", "/proc/self/x/y", "--"]),
            "--gif": st.sampled_from(["j.gif", "j.png", "missing/j.gif", "", "."]),
            "--robot": st.sampled_from([LONG_LEG, "fifo.toml", *BROKEN_ROBOTS, "missing.toml", ".", "", "--"]),
            "--pulleys": st.one_of(st.sampled_from(["[[0, 0.2], [0, 0.1]]", "[[-0.03, 0.23], [-0.01, 0.09]]"]), junk),
            "--engine": st.sampled_from(["pybullet", "mujoco", "bullet", "--"]),
        }.get(option, value)
        form = draw(st.sampled_from(["separate", "equals", "equals-dashdash", "abbreviated", "bare"]))
        values = [draw(pool) for _ in range(count)]
        if form == "bare" or count == 0:
            argv.append(option)
        elif form == "equals":
            argv += [f"{option}={values[0]}", *values[1:]]
        elif form == "equals-dashdash":
            argv.append(f"{option}=--")
        elif form == "abbreviated":
            argv += [option[:-1] if len(option) > 5 else option, *values]
        else:
            argv += [option, *values]
    if command == "design" and not any(a.startswith("--p") for a in argv):
        argv += ["--p1-along-t1", "0.06"]  # the default position searches 200 constructions: slow, tested elsewhere
    if command == "finger" and draw(st.booleans()):
        argv += ["--design", "b"]
    return argv


@FUZZ
@given(command_lines())
def test_every_command_line_keeps_the_promise(stand_ins, capsys, argv):
    ROBUSTNESS_COUNTS["cli.main (every option, every form)"] += 1
    check(capsys, argv)


@settings(max_examples=300, deadline=None, suppress_health_check=list(HealthCheck))
@given(
    st.floats(-1.0, 1.0),
    st.floats(-9.0, -1.0),
    st.floats(0.02, 0.2),
    st.sampled_from(["paper", "wire"]),
    st.sampled_from([repr, json.dumps, lambda x: f"{x:.17g}", lambda x: f"{x:.17e}"]),
    st.booleans(),
)
def test_a_design_fed_back_to_force_as_printed_returns_its_force(stand_ins, capsys, fx, fy, p1, statics, write, equals):
    ROBUSTNESS_COUNTS["cli.main design → force"] += 1
    fx_args = [f"--fx={write(fx)}"] if equals else ["--fx", write(fx)]
    code, out = check(capsys, ["design", *fx_args, "--fy", write(fy), "--p1-along-t1", write(p1), "--statics", statics])
    if code:
        return  # no admissible routing for this force: refused with its reason
    design = json.loads(out)
    knee, hip = [write(v) for v in design["knee"]], [write(v) for v in design["hip"]]
    statics_args = [f"--statics={statics}"] if equals else ["--statics", statics]
    code, out = check(capsys, ["force", "--knee", *knee, "--hip", *hip, *statics_args])
    assert code == 0, (design, out)
    force = json.loads(out)
    assert math.isclose(force["fx"], design["fx"], abs_tol=1e-9) and math.isclose(force["fy"], design["fy"], abs_tol=1e-9)
    assert abs(force["residual"]) < 1e-9


@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck))
@given(float_texts(-MAX_LENGTH, MAX_LENGTH), float_texts(-MAX_LENGTH, MAX_LENGTH), st.sampled_from(["force", "jump"]))
def test_positions_in_every_printed_notation_are_read(stand_ins, capsys, xk, yh, command):
    ROBUSTNESS_COUNTS["cli.main positions as printed"] += 1
    code, _ = check(capsys, [command, "--knee", xk, "0.09", "--hip", "-0.03", yh])
    if code:
        # Only a physical reason may refuse them (a pulley off its link, a coincident wire point).
        assert command == "jump" or float(xk) or float(yh)


@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.one_of(float_texts(-1e3, 1e3), junk))
def test_the_jump_never_simulates_bad_input(stand_ins, capsys, tension):
    ROBUSTNESS_COUNTS["cli.main jump tension"] += 1
    before = len(stand_ins["jump"])
    code, _ = check(capsys, ["jump", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--tension", tension, "--json"])
    simulated = len(stand_ins["jump"]) > before
    valid = NUMBER.fullmatch(tension) is not None and MIN_TENSION <= float(tension) <= MAX_TENSION
    assert simulated == valid == (code == 0), (tension, code)


def _options_that_check_their_values():
    """(command, option) for every option whose values argparse checks (a type, choices, or
    several values), read from the parser so that a new option is covered too."""
    parser = cli.build_parser()
    commands = next(action for action in parser._actions if isinstance(action, argparse._SubParsersAction))
    return [
        (command, action.option_strings[0])
        for command, subparser in commands.choices.items()
        for action in subparser._actions
        if action.option_strings and action.nargs != 0
        and (action.type is not None or action.choices is not None or action.nargs is not None)
    ]  # fmt: skip


@pytest.mark.parametrize("command, option", _options_that_check_their_values())
def test_every_checked_option_refuses_equals_dashdash(capsys, command, option):
    ROBUSTNESS_COUNTS["cli.main --option=--"] += 1
    assert cli.main([command, f"{option}=--"]) == 2
    out, err = capsys.readouterr()
    assert not out and err.count("\n") == 1, err
    assert err.startswith(f"error: python -m repro {command}: argument {option}: "), err
