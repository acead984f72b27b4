"""The robot description file: a TOML file (read with the standard library's ``tomllib``) describing a
planar serial chain with one wire, for :mod:`repro.takuma.leg.chain` and the simulation.

Every key, its unit and its bounds are documented in the README (section *Robot
description files*); in short::

    format = 1                      # this file format
    name = "my-leg"                 # a label
    tension = 10.0                  # N, the actuator's pull, in (0, 50]

    [posture]
    design = [1.0, -1.2, 2.0]       # rad, θ1…θN: the posture the routing is designed at
    reference = [0.0, 0.0, 1.57]    # rad, optional: the posture at which points are stated
    limits = [[-0.6, 2.4], [-2.6, 0.0], [0.4, 2.9]]  # rad, optional: the simulated joints' limits

    [[links]]                       # N + 1 tables, from the base (which carries P0) to the last link
    name = "trunk"
    length = 0.135                  # m: base: Σ0 origin to J1; others: joint to joint (last: to its tip)
    mass = 0.08                     # kg, optional (needed by `jump`)
    com = [0.0, -0.05]              # m, optional (needs mass): the centre of mass in the link's body frame
    inertia = 4.6e-5                # kg·m², optional (needs mass): the moment about the centre of mass

    [[pulleys]]                     # N − 1 tables, P1…P_{N−1}
    link = "thigh"                  # the link that carries it: P_i on link i
    reach = 0.05                    # m: the farthest its bracket may hold it from the link's axis

    [wire]
    p0 = [-0.04, 0.275]             # m, Σk at the reference posture, fixed on the base link
    pn = [-0.06, 0.0]               # m, Σk, fixed on the last link
    joint_radius = 0.0              # m, optional: no segment may pass a joint closer
    in_link_plane = true            # optional: the wire may not cross other links' axes

    [toe]                           # optional
    point = [0.0, -0.03]            # m, in the last link's body frame (default its tip)

    [contact]                       # optional, simulation only
    link_width = 0.02               # m
    sole_thickness = 0.004          # m
    friction = 1.0

The simulation's defaults for what a file leaves out (:func:`repro.takuma.leg.linkage.build`):
a link's ``com`` at the middle of its axis, the last link's at the middle of its sole (from
the toe back to ``pn``), the base's on its axis where it puts the whole-body centre of mass
over the toe at the design posture; a link's ``inertia`` that of a uniform bar of its length
(the last link: of its sole) and of ``link_width``, m (l² + w²) / 12; the joint ``limits``
those of the monopod (:data:`repro.takuma.leg.linkage.JOINT_LIMITS`) for three joints, else
the design posture ± :data:`repro.takuma.leg.linkage.DEFAULT_LIMIT_MARGIN`.  A file without
these keys is simulated exactly as before they existed.

A file that breaks these rules raises :class:`~repro.common.errors.DataFileError`
naming the file, the key and what is wrong.  Only a regular file of at most
:data:`repro.common.datafiles.MAX_FILE_BYTES` is read, and every value's type and
magnitude are checked before it becomes a float.  Takuma's monopod is not written by
hand: :func:`repro.takuma.paper.monopod.monopod_toml` generates its file from ``data/takuma2020_parameters.csv``
(and the simulation's :class:`~repro.takuma.leg.body.BodyParameters`; the brackets' reach is
:data:`repro.takuma.leg.design.DEFAULT_LINK_MARGIN`).
"""

from __future__ import annotations

import re
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

from repro.common.datafiles import read_regular_file
from repro.common.errors import DataFileError, ReproError
from repro.common.validate import MAX_JOINT_ANGLE, as_path, describe
from repro.takuma.leg.body import MAX_FRICTION, MAX_LINK_MASS, BodyParameters
from repro.takuma.leg.chain import MAX_CHAIN_JOINTS, Chain
from repro.takuma.leg.linkage import JOINT_LIMITS, MAX_LINK_INERTIA, Linkage, build
from repro.takuma.leg.model import MAX_LENGTH, MAX_TENSION, MonopodParameters

#: The file format this module reads and writes.
FORMAT = 1

#: Keys of each table of the file, with whether each is required.
KEYS = {
    "": {
        "format": True,
        "name": True,
        "tension": True,
        "posture": True,
        "links": True,
        "pulleys": False,
        "wire": True,
        "toe": False,
        "contact": False,
    },  # fmt: skip
    "posture": {"design": True, "reference": False, "limits": False},
    "links": {"name": True, "length": True, "mass": False, "com": False, "inertia": False},
    "pulleys": {"link": True, "reach": True},
    "wire": {"p0": True, "pn": True, "joint_radius": False, "in_link_plane": False},
    "toe": {"point": True},
    "contact": {"link_width": False, "sole_thickness": False, "friction": False},
}


@dataclass(frozen=True)
class Robot:
    """A robot read from a description file: the chain, the link masses (kg, or None
    when the file gives none), the contact geometry (defaults of
    :class:`~repro.takuma.leg.body.BodyParameters` for keys left out), and what the file
    states of the links' centres of mass (m, body frame), inertias (kg·m²) and the joints'
    limits (rad): None where it states nothing."""

    path: str
    name: str
    chain: Chain
    masses: tuple[float, ...] | None
    link_width: float
    sole_thickness: float
    friction: float
    coms: tuple[tuple[float, float] | None, ...] | None = None
    inertias: tuple[float | None, ...] | None = None
    limits: tuple[tuple[float, float], ...] | None = None

    def monopod_parameters(self) -> MonopodParameters:
        """The chain as :class:`~repro.takuma.leg.model.MonopodParameters` (three joints only)."""
        chain = self.chain
        if chain.joints != 3:
            raise ReproError(f"{self.path}: a robot of {chain.joints} joints is not a monopod (trunk, thigh, shank, foot)")
        return MonopodParameters(chain.lengths, chain.tension, chain.posture, chain.reference, chain.p0_k, chain.pn_k)

    def body_parameters(self) -> BodyParameters:
        """Masses and contact for :class:`repro.takuma.sim.bullet.Monopod` (three joints, masses given)."""
        if self.masses is None:
            raise ReproError(f"{self.path}: the simulation needs a mass for every link (key links[i].mass)")
        trunk, thigh, shank, foot = self.masses
        return BodyParameters(trunk, thigh, shank, foot, self.link_width, self.sole_thickness, self.friction)

    def linkage(self) -> Linkage:
        """The simulated leg (:func:`repro.takuma.leg.linkage.build`), any N; raises
        :class:`~repro.common.errors.ReproError` naming the file and the key when the file
        does not describe a leg the simulation can build (README, *Robot description files*)."""
        chain, path = self.chain, self.path
        if self.masses is None:
            _fail(path, "links[i].mass", "the simulation needs a mass for every link")
        if chain.toe != (0.0, -chain.lengths[-1]):
            _fail(path, "toe.point", f"the simulated toe is the last link's tip [0, {-chain.lengths[-1]:g}] m (leave "
                  f"[toe] out), got {list(chain.toe)} m")  # fmt: skip
        if chain.pn_k[0] >= 0:
            _fail(path, "wire.pn", f"the simulated sole runs from the toe back to pn: pn[0] must be < 0 m, got "
                  f"{chain.pn_k[0]:g} m")  # fmt: skip
        limits = self.limits
        if limits is None and chain.joints == 3:
            limits = JOINT_LIMITS  # the default of three joints; other legs' contain their posture
            for k, (angle, (low, high)) in enumerate(zip(chain.posture, JOINT_LIMITS), start=1):
                if not low <= angle <= high:
                    _fail(path, "posture.design", f"θ{k} = {angle:g} rad lies outside the simulated joint's limits "
                          f"[{low:g}, {high:g}] rad (the monopod's, repro.takuma.leg.linkage.JOINT_LIMITS, the "
                          "default of three joints): state [posture] limits")  # fmt: skip
        try:
            leg = build(chain.lengths, chain.posture, chain.tension, -chain.pn_k[0], self.masses, coms=self.coms,
                        inertias=self.inertias, limits=limits, link_width=self.link_width,
                        sole_thickness=self.sole_thickness, friction=self.friction)  # fmt: skip
        except ReproError as exc:
            _fail(path, "links[0].com" if "base" in str(exc) else "links", str(exc))
        clearance, link = leg.ground_clearance()
        if clearance <= 0.0:
            _fail(path, "contact.link_width", f"at the design posture the bar of link {link} ({chain.names[link]!r}, "
                  f"{self.link_width / 2:g} m across) reaches {-clearance:.4g} m below the ground, which would hold the "
                  "robot up: give a narrower link_width or a thicker sole_thickness")  # fmt: skip
        return leg


def _fail(path, key: str, message: str):
    raise DataFileError(f"{path}: key '{key}': {message}")


def _check_keys(path, table, kind: str, where: str) -> None:
    if not isinstance(table, dict):
        _fail(path, where or kind, f"must be a table, got {type(table).__name__}")
    allowed = KEYS[kind]
    prefix = f"{where}." if where else ""
    for key in table:
        if key not in allowed:
            # A dict given to robot_from_dict may have keys that are not texts.
            _fail(path, prefix + (key if isinstance(key, str) else describe(key)), f"unknown key (allowed here: "
                  f"{', '.join(allowed)})")  # fmt: skip
    for key, required in allowed.items():
        if required and key not in table:
            _fail(path, prefix + key, "missing")


def _number(path, value, key: str, low: float, high: float, unit: str, *, low_open: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(path, key, f"must be a number in {unit}, got {describe(value)}")
    # Bounds first: Python compares an integer with a float exactly, where float() of an
    # integer beyond 1.8e308 raises OverflowError; NaN fails the comparison.
    if not (value <= high and (value > low if low_open else value >= low)):
        interval = f"{'(' if low_open else '['}{low:g}, {high:g}]"
        _fail(path, key, f"{describe(value)} {unit} is outside {interval} {unit}")
    return float(value)


def _numbers(path, value, key: str, count: int, low: float, high: float, unit: str) -> tuple[float, ...]:
    if not isinstance(value, list) or len(value) != count:
        _fail(path, key, f"must be a list of {count} numbers in {unit}, got {describe(value)}")
    return tuple(_number(path, v, f"{key}[{i}]", low, high, unit) for i, v in enumerate(value))


def _text(path, value, key: str) -> str:
    if not isinstance(value, str) or not value.strip():
        _fail(path, key, f"must be a non-empty text, got {describe(value)}")
    return value


def load_robot(path) -> Robot:
    """Read and validate the robot description file ``path``, a regular file of at most
    :data:`~repro.common.datafiles.MAX_FILE_BYTES` (a FIFO, a device or a folder is refused at once)."""
    path = as_path(path, "path")
    text = _read(path)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise DataFileError(f"{path}: not valid TOML ({exc})") from exc
    except RecursionError as exc:
        raise DataFileError(f"{path}: arrays or tables nested too deeply to read (a robot file's values are numbers, "
                            "texts and lists of numbers)") from exc  # fmt: skip
    except ValueError as exc:
        # tomllib wraps its other errors in TOMLDecodeError; only int() refuses an integer of
        # more digits than Python converts (sys.get_int_max_str_digits).
        limit = sys.get_int_max_str_digits()
        digits = re.compile(rf"[0-9](?:_?[0-9]){{{limit},}}")
        lines = [number for number, line in enumerate(text.splitlines(), start=1) if digits.search(line)]
        where = f"line {lines[0]}: " if lines else ""
        raise DataFileError(f"{path}: {where}an integer of more than {limit} digits (no bound of the file "
                            "allows so large a number)") from exc  # fmt: skip
    return robot_from_dict(data, path)


def _read(path: Path) -> str:
    """The text of the robot file ``path`` (:func:`~repro.common.datafiles.read_regular_file`), UTF-8."""
    try:
        data = read_regular_file(path)
    except OSError as exc:
        raise DataFileError(f"{path}: cannot read the robot file ({exc.strerror or exc})") from exc
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise DataFileError(f"{path}: the robot file is not UTF-8 text") from exc


def robot_from_dict(data: dict, path="<robot>") -> Robot:
    """Validate the parsed contents of a robot file (``path`` names it in errors)."""
    _check_keys(path, data, "", "")
    if isinstance(data["format"], bool) or data["format"] != FORMAT:
        _fail(path, "format", f"must be {FORMAT} (the format this version reads), got {describe(data['format'])}")
    name = _text(path, data["name"], "name")
    tension = _number(path, data["tension"], "tension", 0.0, MAX_TENSION, "N", low_open=True)
    links = data["links"]
    if not isinstance(links, list) or not 3 <= len(links) <= MAX_CHAIN_JOINTS + 1:
        _fail(path, "links", f"must be 3 to {MAX_CHAIN_JOINTS + 1} [[links]] tables (N ≥ 2 joints), got "
              f"{len(links) if isinstance(links, list) else type(links).__name__}")  # fmt: skip
    names, lengths, masses, coms, inertias = _links(path, links)
    n = len(links) - 1
    _check_keys(path, data["posture"], "posture", "posture")
    design = _numbers(path, data["posture"]["design"], "posture.design", n, -MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, "rad")
    reference = data["posture"].get("reference")
    if reference is not None:
        reference = _numbers(path, reference, "posture.reference", n, -MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, "rad")
    limits = _limits(path, data["posture"]["limits"], design) if "limits" in data["posture"] else None
    pulleys = data.get("pulleys", [])
    if not isinstance(pulleys, list) or len(pulleys) != n - 1:
        _fail(path, "pulleys", f"a chain of {n} joints needs {n - 1} [[pulleys]] tables (P1…P{n - 1}), got "
              f"{len(pulleys) if isinstance(pulleys, list) else type(pulleys).__name__}")  # fmt: skip
    reaches = []
    for i, pulley in enumerate(pulleys, start=1):
        where = f"pulleys[{i - 1}]"
        _check_keys(path, pulley, "pulleys", where)
        link = _text(path, pulley["link"], f"{where}.link")
        if link not in names:
            _fail(path, f"{where}.link", f"names no link ({', '.join(names)}), got {link!r}")
        if link != names[i]:
            _fail(path, f"{where}.link", f"P{i} must sit on link {i} ({names[i]!r}), got {link!r}: the construction needs "
                  "one pulley per intermediate link, in order, so that each wire segment crosses exactly one joint")  # fmt: skip
        reaches.append(_number(path, pulley["reach"], f"{where}.reach", 0.0, MAX_LENGTH, "m"))
    wire = data["wire"]
    _check_keys(path, wire, "wire", "wire")
    p0 = _numbers(path, wire["p0"], "wire.p0", 2, -MAX_LENGTH, MAX_LENGTH, "m")
    pn = _numbers(path, wire["pn"], "wire.pn", 2, -MAX_LENGTH, MAX_LENGTH, "m")
    joint_radius = _number(path, wire.get("joint_radius", 0.0), "wire.joint_radius", 0.0, MAX_LENGTH, "m")
    in_plane = wire.get("in_link_plane", True)
    if not isinstance(in_plane, bool):
        _fail(path, "wire.in_link_plane", f"must be true or false, got {describe(in_plane)}")
    toe = None
    if "toe" in data:
        _check_keys(path, data["toe"], "toe", "toe")
        toe = _numbers(path, data["toe"]["point"], "toe.point", 2, -MAX_LENGTH, MAX_LENGTH, "m")
    defaults = BodyParameters()
    contact = data.get("contact", {})
    _check_keys(path, contact, "contact", "contact")
    width = _number(path, contact.get("link_width", defaults.link_width), "contact.link_width", 0.0, MAX_LENGTH, "m",
                    low_open=True)  # fmt: skip
    sole = _number(path, contact.get("sole_thickness", defaults.sole_thickness), "contact.sole_thickness", 0.0, MAX_LENGTH,
                   "m", low_open=True)  # fmt: skip
    friction = _number(path, contact.get("friction", defaults.friction), "contact.friction", 0.0, MAX_FRICTION, "")
    try:
        chain = Chain(tuple(lengths), design, p0, pn, tuple(reaches), tension, reference=reference, toe=toe,
                      joint_radius=joint_radius, wire_in_link_plane=in_plane, names=tuple(names))  # fmt: skip
    except ReproError as exc:
        raise DataFileError(f"{path}: {exc}") from exc
    stated = masses and (any(c is not None for c in coms) or any(i is not None for i in inertias))
    return Robot(str(path), name, chain, tuple(masses) if masses else None, width, sole, friction,
                 tuple(coms) if stated else None, tuple(inertias) if stated else None, limits)  # fmt: skip


def _links(path, links) -> tuple[list, list, list, list, list]:
    """The ``[[links]]`` tables' names, lengths, masses (none or all), centres of mass and
    inertias (None where a link states none; either needs the link's mass)."""
    names, lengths, masses, coms, inertias = [], [], [], [], []
    for i, link in enumerate(links):
        where = f"links[{i}]"
        _check_keys(path, link, "links", where)
        names.append(_text(path, link["name"], f"{where}.name"))
        lengths.append(_number(path, link["length"], f"{where}.length", 0.0, MAX_LENGTH, "m", low_open=True))
        if "mass" in link:
            masses.append(_number(path, link["mass"], f"{where}.mass", 0.0, MAX_LINK_MASS, "kg", low_open=True))
        for key in ("com", "inertia"):
            if key in link and "mass" not in link:
                _fail(path, f"{where}.{key}", f"needs the link's mass ({where}.mass)")
        com = link.get("com")
        coms.append(None if com is None else _numbers(path, com, f"{where}.com", 2, -MAX_LENGTH, MAX_LENGTH, "m"))
        inertia = link.get("inertia")
        inertias.append(None if inertia is None else _number(path, inertia, f"{where}.inertia", 0.0, MAX_LINK_INERTIA,
                                                             "kg·m²", low_open=True))  # fmt: skip
    if len(set(names)) != len(names):
        _fail(path, "links", f"link names must differ, got {names}")
    if masses and len(masses) != len(links):
        _fail(path, "links", "give a mass for every link or for none")
    return names, lengths, masses, coms, inertias


def _limits(path, value, design) -> tuple[tuple[float, float], ...]:
    """``[posture] limits``: one [low, high] pair (rad) per joint, low < high, the design
    posture within them."""
    n = len(design)
    if not isinstance(value, list) or len(value) != n:
        _fail(path, "posture.limits", f"must be a list of {n} [low, high] pairs in rad, got {describe(value)}")
    limits = []
    for k, (pair, angle) in enumerate(zip(value, design)):
        where = f"posture.limits[{k}]"
        low, high = _numbers(path, pair, where, 2, -MAX_JOINT_ANGLE, MAX_JOINT_ANGLE, "rad")
        if not low < high:
            _fail(path, where, f"low must be below high, got [{low:g}, {high:g}] rad")
        if not low <= angle <= high:
            _fail(path, where, f"the design posture's θ{k + 1} = {angle:g} rad lies outside [{low:g}, {high:g}] rad")
        limits.append((low, high))
    return tuple(limits)


def toml_value(value) -> str:
    """``value`` (a flag, a number, a text or a list of them, as the generators of robot files
    hold them) written as TOML; a float exactly, so that the file reads back the same number."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return repr(float(value))  # repr round-trips every float exactly
