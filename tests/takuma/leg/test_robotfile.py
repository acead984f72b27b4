"""Robot description files (repro.takuma.leg.robotfile): the monopod's generated file
reproduces the paper's parameters exactly, and every broken file is refused naming
the file, the key and what is wrong."""

import re
import tomllib
from pathlib import Path

import pytest

from repro.common.datafiles import MAX_FILE_BYTES, REPOSITORY
from repro.common.errors import DataFileError, InvalidInputError, ReproError
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.body import BodyParameters
from repro.takuma.leg.robotfile import load_robot, robot_from_dict
from repro.takuma.paper.monopod import monopod_toml, write_monopod_file

LONG_LEG = REPOSITORY / "examples" / "robots" / "long_leg.toml"


def test_monopod_file_reproduces_the_parameters_exactly(tmp_path):
    robot = load_robot(write_monopod_file(tmp_path / "monopod.toml"))
    assert robot.monopod_parameters() == takuma_parameters()
    assert robot.body_parameters() == BodyParameters()
    assert robot.chain.reaches == (0.05, 0.05)
    assert robot.chain.names == ("trunk", "thigh", "shank", "foot")


def test_monopod_file_follows_the_csv(tmp_path):
    """Generated, not copied: a changed CSV changes the file."""
    csv = (REPOSITORY / "data" / "takuma2020_parameters.csv").read_text()
    changed = tmp_path / "takuma2020_parameters.csv"
    changed.write_text(csv.replace("l2,0.11,m", "l2,0.12,m"))
    text = monopod_toml(takuma_parameters(changed))
    assert tomllib.loads(text)["links"][1]["length"] == 0.12


def test_second_robot_loads():
    robot = load_robot(LONG_LEG)
    assert robot.chain.joints == 3 and robot.chain.lengths == (0.15, 0.13, 0.12, 0.04)
    assert robot.chain.joint_radius == 0.003
    assert robot.monopod_parameters().lengths == (0.15, 0.13, 0.12, 0.04)


def _broken(tmp_path, old: str, new: str) -> Path:
    text = monopod_toml()
    assert old in text
    path = tmp_path / "broken.toml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("format = 1", "format = 2", "key 'format': must be 1"),
        ("tension = 10.0", "tension = 0.0", "key 'tension': 0.0 N is outside (0, 50] N"),
        ("tension = 10.0", 'tension = "10"', "key 'tension': must be a number"),
        ("tension = 10.0\n", "", "key 'tension': missing"),
        ("length = 0.11", "length = 110.0", "key 'links[1].length': 110.0 m is outside (0, 1] m"),
        ("mass = 0.015", "masse = 0.015", "key 'links[1].masse': unknown key"),
        ("mass = 0.015\n", "", "key 'links': give a mass for every link or for none"),
        ('link = "shank"', 'link = "foot"', "key 'pulleys[1].link': P2 must sit on link 2 ('shank')"),
        ('link = "shank"', 'link = "heel"', "key 'pulleys[1].link': names no link"),
        ("reach = 0.05", "reach = -0.05", "key 'pulleys[0].reach': -0.05 m is outside [0, 1] m"),
        ("design = [1.07, -1.1, 2.16]", "design = [1.07, -1.1]", "key 'posture.design': must be a list of 3 numbers"),
        ("design = [1.07, -1.1, 2.16]", "design = [61.0, -1.1, 2.16]", "key 'posture.design[0]': 61.0 rad is outside"),
        ("p0 = [-0.04, 0.275]", "p0 = [-0.04, true]", "key 'wire.p0[1]': must be a number"),
        ("in_link_plane = false", "in_link_plane = 0", "key 'wire.in_link_plane': must be true or false"),
        ("friction = 1.0", "friction = 11.0", "key 'contact.friction'"),
        ('name = "thigh"', 'name = "trunk"', "key 'links': link names must differ"),
        ("[posture]", "[posture\n", "not valid TOML"),
    ],
)
def test_broken_files_are_refused_naming_file_and_key(tmp_path, old, new, message):
    path = _broken(tmp_path, old, new)
    with pytest.raises(DataFileError) as error:
        load_robot(path)
    assert str(error.value).startswith(str(path))
    assert message in str(error.value)


def test_pulleys_must_match_the_joints(tmp_path):
    text = monopod_toml()
    path = tmp_path / "three_pulleys.toml"
    path.write_text(text + '\n[[pulleys]]\nlink = "foot"\nreach = 0.05\n')
    with pytest.raises(DataFileError, match=re.escape("key 'pulleys': a chain of 3 joints needs 2 [[pulleys]] tables")):
        load_robot(path)


def test_missing_file_and_simulation_needs(tmp_path):
    with pytest.raises(DataFileError, match="cannot read the robot file"):
        load_robot(tmp_path / "none.toml")
    path = tmp_path / "no_masses.toml"
    path.write_text(re.sub(r"mass = [0-9.]+\n", "", monopod_toml()))
    robot = load_robot(path)
    assert robot.masses is None
    with pytest.raises(ReproError, match="needs a mass for every link"):
        robot.body_parameters()


def test_the_welded_plate_holds_a_foot_whose_centre_of_mass_is_off_its_link_frame():
    # On Takuma's foot the two frames coincide, so only another robot can show that the
    # weld is made at the right point (before the fix this leg drifted 0.048 rad).
    import numpy as np

    from repro.common.bullet import pybullet
    from repro.takuma.leg.body import link_coms, trunk_com_distance
    from repro.takuma.leg.model import MIN_TENSION
    from repro.takuma.sim.bullet import Monopod
    from repro.takuma.sim.scene import Actuator, Settings

    robot = load_robot(LONG_LEG)
    params, body = robot.monopod_parameters(), robot.body_parameters()
    foot_com = link_coms(params, trunk_com_distance(params, body))[3]
    assert np.hypot(*foot_com) > 5e-3
    theta = np.asarray(params.jump_posture)
    points = np.array([[0.0, -0.05], [-0.02, -0.2], [0.02, -0.3], [-0.02, -0.45]])
    with Monopod(params, points, body=body, actuator=Actuator(tension=MIN_TENSION), clamped=True,
                 settings=Settings(duration=0.3)) as leg:  # fmt: skip
        leg.weld_foot()
        leg.run(record=False)
        final = [pybullet.getJointState(leg.robot, j, physicsClientId=leg.client)[0] for j in (3, 4, 5)]
    assert np.abs(np.array(final) - theta).max() < 1e-4


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("tension = 10.0", "tension = 1" + "0" * 400, "key 'tension': 1000"),
        ("length = 0.11", "length = " + "7" * 400, "key 'links[1].length': 7777"),
        ("p0 = [-0.04, 0.275]", "p0 = [-" + "9" * 400 + ", 0.275]", "key 'wire.p0[0]': -9999"),
        ("tension = 10.0", "tension = 0x" + "f" * 400, "key 'tension'"),
        ("tension = 10.0", "tension = inf", "key 'tension': inf N is outside"),
        ("tension = 10.0", "tension = nan", "key 'tension': nan N is outside"),
        ("tension = 10.0", "tension = " + "[" * 300 + "]" * 300, "key 'tension': must be a number"),
        ("tension = 10.0", "tension = 1" + "0" * 5000, "line 6: an integer of more than 4300 digits"),
        ("tension = 10.0", "tension = 1" + "_0" * 5000, "line 6: an integer of more than 4300 digits"),
        ("tension = 10.0", "tension = " + "[" * 100_000 + "]" * 100_000, "nested too deeply"),
    ],
)
def test_values_beyond_a_float_are_refused_naming_file_and_key(tmp_path, old, new, message):
    path = _broken(tmp_path, old, new)
    with pytest.raises(DataFileError) as error:
        load_robot(path)
    assert str(error.value).startswith(str(path)) and message in str(error.value)
    assert "\n" not in str(error.value) and len(str(error.value)) < 300


def test_a_fifo_is_refused_at_once_not_waited_on(tmp_path):
    import os
    import signal

    fifo = tmp_path / "robot.toml"
    os.mkfifo(fifo)

    def hung(signum, frame):
        pytest.fail("load_robot waited for a writer on the FIFO")

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(5)
    try:
        with pytest.raises(DataFileError, match="not a regular file"):
            load_robot(fifo)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def test_only_regular_files_of_bounded_size_are_read(tmp_path):
    with pytest.raises(DataFileError, match="not a regular file"):
        load_robot("/dev/null")  # a device, as /dev/zero, which would never end
    with pytest.raises(DataFileError, match="not a regular file"):
        load_robot(tmp_path)
    large = tmp_path / "large.toml"
    large.write_text(monopod_toml() + "#" * MAX_FILE_BYTES)
    with pytest.raises(DataFileError, match=f"more than {MAX_FILE_BYTES} bytes"):
        load_robot(large)
    fits = tmp_path / "fits.toml"
    text = monopod_toml()
    fits.write_text(text + "#" * (MAX_FILE_BYTES - len(text.encode()) - 1) + "\n")
    assert fits.stat().st_size == MAX_FILE_BYTES
    assert load_robot(fits).name == "takuma2020-monopod"


@pytest.mark.parametrize("path", ["", "a\0b", 3, b"robot.toml", None])
def test_a_path_that_names_no_file_is_refused_naming_the_argument(path):
    with pytest.raises(InvalidInputError, match="path must name a path"):
        load_robot(path)
    with pytest.raises(InvalidInputError, match="path must name a path"):
        write_monopod_file(path)


def test_a_path_that_cannot_be_written_is_refused_naming_the_argument(tmp_path):
    for path, reason in ((tmp_path, "Is a directory"), (tmp_path / "missing" / "robot.toml", "No such file")):
        with pytest.raises(InvalidInputError, match=f"path {re.escape(str(path))}: cannot write the robot file .*{reason}"):
            write_monopod_file(path)


def _deep(depth: int):
    value = []
    for _ in range(depth):
        value = [value]
    return value


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda data: data.update(tension=10**400), "key 'tension': 1000"),
        (lambda data: data.update(tension=-(10**5000)), "key 'tension': <int> N is outside"),
        (lambda data: data.update(format=10**5000), "key 'format': must be 1 (the format this version reads), got <int>"),
        (lambda data: data["links"][2].update(length=10**400), "key 'links[2].length'"),
        (lambda data: data["wire"].update(p0=[0.0, 10**400]), "key 'wire.p0[1]'"),
        (lambda data: data["wire"].update(pn=_deep(100_000)), "key 'wire.pn': must be a list of 2 numbers in m, got <list>"),
        (lambda data: data.update({1: 2}), "key '1': unknown key"),
    ],
)
def test_a_parsed_robot_with_values_beyond_a_float_is_refused_naming_the_key(change, message):
    data = tomllib.loads(monopod_toml())
    change(data)
    with pytest.raises(DataFileError, match=re.escape(message)):
        robot_from_dict(data)


# The simulation's keys: links[i].com and links[i].inertia, [posture] limits, and what the
# simulated leg needs of the file (Robot.linkage).
@pytest.mark.parametrize(
    "old, new, message",
    [
        ("mass = 0.015\n", "mass = 0.015\ncom = [0.0]\n", "key 'links[1].com': must be a list of 2 numbers in m"),
        ("mass = 0.015\n", "mass = 0.015\ncom = [0.0, 2.0]\n", "key 'links[1].com[1]': 2.0 m is outside [-1, 1] m"),
        ("mass = 0.015\n", 'mass = 0.015\ncom = [0.0, "a"]\n', "key 'links[1].com[1]': must be a number in m"),
        ("mass = 0.015\n", "mass = 0.015\ninertia = 0.0\n", "key 'links[1].inertia': 0.0 kg·m² is outside (0, 10]"),
        ("mass = 0.015\n", "mass = 0.015\ninertia = 11.0\n", "key 'links[1].inertia': 11.0 kg·m² is outside (0, 10]"),
        ("mass = 0.015\n", "mass = 0.015\ninertia = true\n", "key 'links[1].inertia': must be a number in kg·m²"),
        ("design = [1.07, -1.1, 2.16]", "design = [1.07, -1.1, 2.16]\nlimits = [[0, 2], [-2, 0]]",
         "key 'posture.limits': must be a list of 3 [low, high] pairs in rad"),  # fmt: skip
        ("design = [1.07, -1.1, 2.16]", "design = [1.07, -1.1, 2.16]\nlimits = [[0, 2], [0, -2], [0, 3]]",
         "key 'posture.limits[1]': low must be below high"),  # fmt: skip
        ("design = [1.07, -1.1, 2.16]", "design = [1.07, -1.1, 2.16]\nlimits = [[0, 2], [-2, 0], [0, 2]]",
         "key 'posture.limits[2]': the design posture's θ3 = 2.16 rad lies outside [0, 2] rad"),  # fmt: skip
        ("design = [1.07, -1.1, 2.16]", "design = [1.07, -1.1, 2.16]\nlimits = [[0, 2], [-2, 0], [0, 70]]",
         "key 'posture.limits[2][1]': 70 rad is outside [-6.28319, 6.28319] rad"),  # fmt: skip
    ],
)
def test_the_simulation_keys_are_refused_naming_file_and_key(tmp_path, old, new, message):
    path = _broken(tmp_path, old, new)
    with pytest.raises(DataFileError) as error:
        load_robot(path)
    assert str(error.value).startswith(str(path))
    assert message in str(error.value)


def test_a_centre_of_mass_or_inertia_needs_the_links_mass(tmp_path):
    text = re.sub(r"mass = [0-9.]+\n", "", monopod_toml()).replace('length = 0.11\n', 'length = 0.11\ncom = [0.0, -0.05]\n')
    path = tmp_path / "com_without_mass.toml"
    path.write_text(text)
    with pytest.raises(DataFileError, match=re.escape("key 'links[1].com': needs the link's mass (links[1].mass)")):
        load_robot(path)


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("mass = 0.015\n", "", "key 'links'"),  # masses for some links only: refused on load
        ("pn = [-0.06, 0.0]", "pn = [0.01, 0.0]", "key 'wire.pn': the simulated sole runs from the toe back to pn"),
        ("[wire]", "[toe]\npoint = [0.0, -0.02]\n\n[wire]", "key 'toe.point': the simulated toe is the last link's tip"),
        ("design = [1.07, -1.1, 2.16]", "design = [1.07, 0.2, 2.16]",
         "key 'posture.design': θ2 = 0.2 rad lies outside the simulated joint's limits [-2.6, 0] rad"),  # fmt: skip
        ("link_width = 0.02", "link_width = 0.04", "key 'contact.link_width': at the design posture the bar of link"),
        ("mass = 0.08\n", "mass = 0.001\n", "key 'links[0].com': no centre of mass on the base's axis puts the body's "
         "centre of mass over the toe (it would sit"),  # fmt: skip
    ],
)
def test_what_the_simulation_cannot_build_is_refused_naming_file_and_key(tmp_path, old, new, message):
    path = _broken(tmp_path, old, new)
    with pytest.raises(ReproError) as error:
        load_robot(path).linkage()
    assert str(error.value).startswith(str(path)) and message in str(error.value)


def test_stated_limits_replace_the_monopods(tmp_path):
    path = _broken(tmp_path, "design = [1.07, -1.1, 2.16]", "design = [1.07, -1.1, 2.16]\nlimits = [[-1, 2], [-2, 1], [0, 3]]")
    assert load_robot(path).linkage().limits == ((-1.0, 2.0), (-2.0, 1.0), (0.0, 3.0))


def test_a_file_without_the_new_keys_is_the_monopod_it_always_was(tmp_path):
    """Format 1 files without com, inertia or limits: the linkage is the monopod's, bit for bit."""
    from repro.takuma.leg.body import monopod_linkage

    robot = load_robot(write_monopod_file(tmp_path / "monopod.toml"))
    assert robot.coms is None and robot.inertias is None and robot.limits is None
    assert robot.linkage() == monopod_linkage(takuma_parameters(), BodyParameters())


def test_stated_centres_of_mass_and_inertias_replace_the_defaults_link_by_link():
    default = load_robot(REPOSITORY / "examples" / "robots" / "four_joint_leg.toml").linkage()
    stated = load_robot(REPOSITORY / "examples" / "robots" / "five_joint_leg.toml").linkage()
    assert stated.coms[0] == (0.0, -0.068) and stated.inertias[0] == 2.0e-4 and stated.inertias[-1] == 1.0e-5
    # The thigh states nothing: a uniform bar at its middle.
    assert stated.coms[1] == (0.0, -0.13 / 2) and stated.inertias[1] == 0.018 * (0.13**2 + 0.012**2) / 12.0
    assert stated.limits[3] == (-0.2, 1.2)
    # Four joints, no limits stated: the design posture ± the default margin.
    assert default.limits == tuple((a - 1.0, a + 1.0) for a in (1.0, -1.0, 1.8, 0.5))
