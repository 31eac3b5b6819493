"""Build the paper's signalized intersection (network, fixed-time program, demand, EV types) from a config.

Files are generated once per scenario config (hash-keyed cache) with the wheel's netconvert, and the
cache entry appears atomically, so concurrent workers on one machine can build the same scenario.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ars_dist.config import Scenario, canonical_json
from ars_workers.platoon.sumo_home import binary

BUILDER_VERSION = 4  # bump when the generated files change for the same config
SUMO_VERSION = "1.28.0"

# Approaches in signal order (split phasing: W, E, N, S), their node position and turning targets.
APPROACHES = ("W", "E", "N", "S")
_DIRECTION_XY = {"W": (-1, 0), "E": (1, 0), "N": (0, 1), "S": (0, -1)}
# For traffic coming from X: the arm reached going straight, turning left, turning right (right-hand traffic).
TURNS = {
    "W": {"straight": "E", "left": "N", "right": "S"},
    "E": {"straight": "W", "left": "S", "right": "N"},
    "N": {"straight": "S", "left": "E", "right": "W"},
    "S": {"straight": "N", "left": "W", "right": "E"},
}
EGO_APPROACH = "W"
EGO_EXIT = "E"
TLS_ID = "C"
PROGRAM_ID = "ars-fixed"

# Energy-model presets: SUMO's Energy/unknown model. "paper": the example EV of SUMO's Electric-model
# documentation of the paper's time; "sumo-1.28": today's defaults (Kia Soul EV 2020). Written out in
# full so results do not move with SUMO's defaults.
ENERGY_PRESETS: dict[str, dict[str, float]] = {
    "paper": {
        "mass": 1000.0,
        "frontSurfaceArea": 5.0,
        "airDragCoefficient": 0.6,
        "rotatingMass": 40.0,
        "radialDragCoefficient": 0.5,
        "rollDragCoefficient": 0.01,
        "constantPowerIntake": 100.0,
        "propulsionEfficiency": 0.9,
        "recuperationEfficiency": 0.9,
        "recuperationEfficiencyByDecel": 0.0,
    },
    "sumo-1.28": {
        "mass": 1830.0,
        "frontSurfaceArea": 2.6,
        "airDragCoefficient": 0.35,
        "rotatingMass": 40.0,
        "radialDragCoefficient": 0.1,
        "rollDragCoefficient": 0.01,
        "constantPowerIntake": 100.0,
        "propulsionEfficiency": 0.98,
        "recuperationEfficiency": 0.96,
        "recuperationEfficiencyByDecel": 0.0,
    },
}


class ScenarioError(RuntimeError):
    """Generating or loading the scenario failed; the message names the file and what SUMO said."""


@dataclass(frozen=True)
class ScenarioFiles:
    """Paths of one generated scenario and the facts the environment needs about it."""

    directory: Path
    net: Path
    routes: Path
    tls: Path
    approach_edge: str
    exit_edge: str
    approach_length: float
    ego_link_indices: tuple[int, ...]
    phase_count: int

    def sumo_args(self) -> list[str]:
        return ["-n", str(self.net), "-r", str(self.routes), "-a", str(self.tls)]

    @property
    def replays_exactly(self) -> bool:
        return True  # every car is added by the env (its routes file holds only types and routes)


def approach_edge(arm: str) -> str:
    return f"{arm}2C"


def exit_edge(arm: str) -> str:
    return f"C2{arm}"


def scenario_hash(scenario: Scenario) -> str:
    # scenario.begin is when a run starts on these files, not part of them
    payload = {"builder": BUILDER_VERSION, "sumo": SUMO_VERSION,
               "scenario": scenario.model_dump(mode="json", exclude={"begin"})}
    return hashlib.sha256(canonical_json(payload).encode()).hexdigest()[:16]


def default_cache_dir() -> Path:
    env = os.environ.get("ARS_DIST_CACHE")
    if env:
        return Path(env)
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "ars-dist" / "scenarios"


def build(scenario: Scenario, cache_dir: Path | None = None) -> ScenarioFiles:
    """Generated files for `scenario`, building them on first use."""
    cache_dir = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    final = cache_dir / scenario_hash(scenario)
    cached_build(final, lambda out: _generate(scenario, out))
    return _load_meta(final)


def cached_build(final: Path, generate: Callable[[Path], None]) -> None:
    """Run `generate` into a fresh folder and rename it to `final` unless `final` is already built; the
    rename is atomic, so concurrent builders on one machine leave one complete folder (meta.json last)."""
    if (final / "meta.json").exists():
        return
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".build-", dir=final.parent))
    try:
        generate(tmp)
        try:
            os.rename(tmp, final)  # a concurrent builder that won leaves `final` in place
        except OSError:
            if not (final / "meta.json").exists():
                raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _load_meta(directory: Path) -> ScenarioFiles:
    meta = json.loads((directory / "meta.json").read_text())
    return ScenarioFiles(
        directory=directory,
        net=directory / "net.net.xml",
        routes=directory / "routes.rou.xml",
        tls=directory / "tls.add.xml",
        approach_edge=meta["approach_edge"],
        exit_edge=meta["exit_edge"],
        approach_length=meta["approach_length"],
        ego_link_indices=tuple(meta["ego_link_indices"]),
        phase_count=meta["phase_count"],
    )


def _write_xml(root: ET.Element, path: Path) -> None:
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)


def _fmt(x: float) -> str:
    return repr(float(x))


def _generate(scenario: Scenario, out: Path) -> None:
    length = scenario.lane_length
    nodes = ET.Element("nodes")
    ET.SubElement(nodes, "node", id=TLS_ID, x="0", y="0", type="traffic_light")
    for arm in APPROACHES:
        dx, dy = _DIRECTION_XY[arm]
        ET.SubElement(nodes, "node", id=arm, x=_fmt(dx * length), y=_fmt(dy * length), type="priority")
    edges = ET.Element("edges")
    speed = _fmt(scenario.speed_limit)
    for arm in APPROACHES:
        # `length` fixes the approach lane at exactly L regardless of the junction's footprint.
        ET.SubElement(
            edges, "edge", id=approach_edge(arm), attrib={"from": arm, "to": TLS_ID},
            numLanes="1", speed=speed, length=_fmt(length),
        )
        ET.SubElement(
            edges, "edge", id=exit_edge(arm), attrib={"from": TLS_ID, "to": arm}, numLanes="1", speed=speed
        )
    _write_xml(nodes, out / "nodes.nod.xml")
    _write_xml(edges, out / "edges.edg.xml")
    net = out / "net.net.xml"
    cmd = [
        str(binary("netconvert")),
        "--node-files", str(out / "nodes.nod.xml"),
        "--edge-files", str(out / "edges.edg.xml"),
        "--no-turnarounds", "true",
        "--tls.default-type", "static",
        "--output-file", str(net),
        "--no-warnings", "true",
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        said = (proc.stderr or proc.stdout).strip().splitlines()
        raise ScenarioError(f"netconvert failed on {out / 'edges.edg.xml'}: {said[-1] if said else 'no output'}")

    links = _read_links(net)
    ego_links = tuple(sorted(i for i, (src, _dst) in links.items() if src == approach_edge(EGO_APPROACH)))
    _write_tls(scenario, links, out / "tls.add.xml")
    _write_routes(scenario, out / "routes.rou.xml")
    meta = {
        "approach_edge": approach_edge(EGO_APPROACH),
        "exit_edge": exit_edge(EGO_EXIT),
        "approach_length": length,
        "ego_link_indices": list(ego_links),
        "phase_count": 2 * len(APPROACHES),
        "scenario": scenario.model_dump(mode="json", exclude={"begin"}),
    }
    (out / "meta.json").write_text(json.dumps(meta, indent=2))


def _read_links(net: Path) -> dict[int, tuple[str, str]]:
    """Signal link index → (from edge, to edge), as netconvert numbered them."""
    links: dict[int, tuple[str, str]] = {}
    for conn in ET.parse(net).getroot().iter("connection"):
        if conn.get("tl") == TLS_ID:
            links[int(conn.get("linkIndex", "-1"))] = (conn.get("from", ""), conn.get("to", ""))
    if len(links) != 3 * len(APPROACHES):
        raise ScenarioError(f"{net}: expected 12 signalled movements, netconvert made {len(links)}")
    return links


def _write_tls(scenario: Scenario, links: dict[int, tuple[str, str]], path: Path) -> None:
    """Split phasing: each approach in turn gets all its movements, then a yellow (DESIGN §2)."""
    n = len(links)
    root = ET.Element("additional")
    logic = ET.SubElement(root, "tlLogic", id=TLS_ID, type="static", programID=PROGRAM_ID, offset="0")
    for arm in APPROACHES:
        own = {i for i, (src, _dst) in links.items() if src == approach_edge(arm)}
        for char, duration, label in (("G", scenario.signal.green, "green"), ("y", scenario.signal.yellow, "yellow")):
            state = "".join(char if i in own else "r" for i in range(n))
            ET.SubElement(logic, "phase", duration=_fmt(duration), state=state, name=f"{arm} {label}")
    _write_xml(root, path)


# The fleet class (scenario.vehicles.powertrain) of each vehicle type.
VTYPE_CLASS = {"bg": "background", "hdv": "hdv", "cav": "cav", "cav_idm": "cav"}


def powertrain(scenario: Scenario, vtype_id: str) -> str:
    """electric or combustion: the powertrain of vehicle type `vtype_id`."""
    return str(getattr(scenario.vehicles.fleet(), VTYPE_CLASS[vtype_id]))


_IDLE_EMISSION: dict[bytes, tuple[float, float]] = {}


def idle_emission(scenario: Scenario, vtype_id: str) -> tuple[float, float]:
    """Fuel and CO2 (g/s) of a combustion car of type `vtype_id` standing with its engine on, from SUMO's
    own emission model (its `emissionsMap` tool at v = 0, a = 0, level road), cached per vehicle type.
    What a car burns idling upstream while it waits to be inserted (SUMO does not simulate that queue)."""
    vtype = _vtype(scenario, vtype_id, "0,0,0", controlled=vtype_id == "cav")
    key = ET.tostring(vtype)
    if key not in _IDLE_EMISSION:
        with tempfile.TemporaryDirectory() as tmp:
            types = Path(tmp) / "vtype.add.xml"
            root = ET.Element("additional")
            root.append(vtype)
            _write_xml(root, types)
            out = Path(tmp) / "idle.txt"  # the map of one point: speed, acceleration and slope all 0
            at_rest = [f"--{q}-{bound}" for q in ("v", "a", "s") for bound in ("min=0", "max=0", "step=1")]
            cmd = [str(binary("emissionsMap")), "--additional-files", str(types), "--vtype", vtype_id,
                   "--emission-class", vtype.get("emissionClass", ""), *at_rest,
                   "--precision", "10", "-o", str(out)]
            env = dict(os.environ, SUMO_HOME=str(binary("sumo").parents[1]))
            proc = subprocess.run(cmd, capture_output=True, text=True, check=False, env=env, timeout=120)
            if proc.returncode != 0 or not out.exists():
                said = first_error(proc.stderr + proc.stdout) or f"exit code {proc.returncode}"
                raise ScenarioError(f"emissionsMap failed for vehicle type {vtype_id!r}: {said}")
            # one line per pollutant: v;a;slope;name;mg/s
            rows = [line.split(";") for line in out.read_text().splitlines()]
            values = {row[3]: float(row[4]) for row in rows if len(row) == 5}
        _IDLE_EMISSION[key] = (values["fuel"] / 1000.0, values["CO2"] / 1000.0)
    return _IDLE_EMISSION[key]


def _vtype(scenario: Scenario, vtype_id: str, color: str, controlled: bool) -> ET.Element:
    idm = scenario.idm
    energy = ENERGY_PRESETS[scenario.vehicles.energy_preset]
    electric = powertrain(scenario, vtype_id) == "electric"
    attrs = {
        "id": vtype_id,
        "vClass": "passenger",
        "length": _fmt(scenario.vehicles.length),
        "minGap": _fmt(idm.min_gap),
        "maxSpeed": _fmt(scenario.speed_limit),
        "speedFactor": "1",
        "speedDev": _fmt(0.0 if controlled else idm.speed_dev),
        "emissionClass": "Energy/unknown" if electric else scenario.vehicles.emission_class,
        "color": color,
    }
    if electric:  # a combustion car keeps its emission class's own mass
        attrs["mass"] = _fmt(energy["mass"])
    if controlled:
        # The ego is driven by setSpeed; Krauss' safe speed (sigma 0) is only the last guard, and its
        # decel bounds what the policy may command (a_min).
        attrs.update(
            carFollowModel="Krauss", accel=_fmt(scenario.idm.accel), decel=_fmt(idm.emergency_decel),
            emergencyDecel=_fmt(idm.emergency_decel), sigma="0", tau=_fmt(idm.tau),
        )
    else:
        attrs.update(
            carFollowModel="IDM", accel=_fmt(idm.accel), decel=_fmt(idm.decel),
            emergencyDecel=_fmt(idm.emergency_decel), tau=_fmt(idm.tau), delta=_fmt(idm.delta),
        )
    vt = ET.Element("vType", attrs)
    if not electric:  # SUMO's emission model gives fuel and CO2 per step; no battery
        return vt
    params = {k: v for k, v in energy.items() if k != "mass"}
    battery = scenario.vehicles
    params["device.battery.capacity"] = battery.battery_capacity_wh
    params["device.battery.chargeLevel"] = battery.battery_capacity_wh * battery.battery_initial_charge
    for key, value in params.items():
        ET.SubElement(vt, "param", key=key, value=_fmt(value))
    ET.SubElement(vt, "param", key="has.battery.device", value="true")
    return vt


def _write_routes(scenario: Scenario, path: Path) -> None:
    root = ET.Element("routes")
    root.append(_vtype(scenario, "bg", "0.6,0.6,0.6", controlled=False))
    root.append(_vtype(scenario, "hdv", "0,0.4,1", controlled=False))
    root.append(_vtype(scenario, "cav", "1,0,0", controlled=True))
    root.append(_vtype(scenario, "cav_idm", "1,0.5,0", controlled=False))
    for arm in APPROACHES:
        for target in TURNS[arm].values():
            ET.SubElement(root, "route", id=f"r_{arm}_{target}", edges=f"{approach_edge(arm)} {exit_edge(target)}")
    # Background vehicles are not in this file: workers/platoon/demand.py draws them per episode seed.
    _write_xml(root, path)


def first_error(text: str) -> str:
    """The first line SUMO marked as an error, the most specific one (its logs also carry warnings)."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("Error"):
            detail = [line.strip()]
            for more in lines[i + 1 :]:  # SUMO continues an error with " In file …", " At line …"
                if not more.startswith(" "):
                    break
                detail.append(more.strip())
            return " ".join(detail)
    return ""


def preflight(files: ScenarioFiles, sumo_args: list[str]) -> None:
    """Load the scenario once with the `sumo` binary; raise ScenarioError with what SUMO said."""
    args = list(sumo_args)
    if "--error-log" in args:
        i = args.index("--error-log")
        del args[i : i + 2]
    begin = float(args[args.index("--begin") + 1]) if "--begin" in args else 0.0  # scenario.begin
    cmd = [str(binary("sumo")), *args, "--end", repr(begin + 1) if begin else "1"]
    env = dict(os.environ, SUMO_HOME=str(binary("sumo").parents[1]))
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False, env=env, timeout=120)
    if proc.returncode == 0:
        return
    said = first_error(proc.stderr + proc.stdout)
    if not said and proc.returncode < 0:
        said = f"sumo crashed (signal {-proc.returncode}) while loading"
    raise ScenarioError(f"SUMO failed to start on {files.directory}: {said or 'exit code ' + str(proc.returncode)}")


def check_emission_class(scenario: Scenario) -> None:
    """Load a vehicle type of `scenario.vehicles.emission_class` in SUMO's binary (on the paper's cached
    network), so an unknown class is one ScenarioError naming it before any worker starts."""
    name = scenario.vehicles.emission_class
    files = build(Scenario())
    with tempfile.TemporaryDirectory() as tmp:
        routes = ET.Element("routes")
        ET.SubElement(routes, "vType", id="check", emissionClass=name)
        path = Path(tmp) / "vtype.rou.xml"
        _write_xml(routes, path)
        cmd = [str(binary("sumo")), "-n", str(files.net), "-r", str(path), "--end", "1", "--no-step-log", "true"]
        env = dict(os.environ, SUMO_HOME=str(binary("sumo").parents[1]))
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False, env=env, timeout=120)
    if proc.returncode != 0:
        said = first_error(proc.stderr + proc.stdout) or f"exit code {proc.returncode}"
        raise ScenarioError(f"scenario.vehicles.emission_class {name!r} is not one SUMO {SUMO_VERSION} knows: {said}")
