"""Property test of the config and command-line surface (issue 17): random values for every config key
and random argument lists end in exit 0 or 2 — never a traceback or exit 1 — with exactly one
`error:` line on exit 2 and nothing written. `--dry-run` stops each command after all its checks, so
thousands of cases run in-process in seconds, without Ray or SUMO."""

from __future__ import annotations

import contextlib
import io
import json
import os
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from ars_dist import cli
from ars_dist.config import Config
from tests.helpers import CONFIGS

QUICKSTART = str(CONFIGS / "quickstart.yaml")
SWEEP = str(CONFIGS / "sweeps" / "seeds.yaml")


def _leaves(data: dict, prefix: str = "") -> list[str]:
    out = []
    for key, value in data.items():
        path = f"{prefix}{key}"
        out += _leaves(value, path + ".") if isinstance(value, dict) else [path]
    return out


KEYS = _leaves(Config().to_dict())
# Values as a user could type them after `--set KEY=`: numbers of every size, non-finite tokens, YAML
# specials, strings, lists. workers.env only from a fixed set: a random module name would be imported.
VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-(2**70), max_value=2**70).map(str),
    st.sampled_from([".inf", "-.inf", ".nan", "nan", "inf", "1e308", "-1e-300", "true", "false", "null", "~", "",
                     "[]", "{}", "[1]", "[nan, nan]", "[0, 1e9]", "[5, 2]", "max", "'max'", "0", "-0", "1e-9",
                     "[[[[1]]]]", "{a: 1}", "!!python/object:os.system", "&a [*a]", "\x00", "é", "../x"]),
    st.text(max_size=12),
    st.lists(st.floats(allow_nan=True), max_size=3).map(json.dumps),
)
ENVS = st.sampled_from(["default", "ars_workers.examples.toy_env:make", "no_such_module_xyz:make", "nocolon",
                        "ars_workers.examples.toy_env:NOPE", ""])


def _run(argv: list[str]) -> tuple[int, str, list[str]]:
    """main(argv) in a fresh temporary working directory: (exit code, stderr, files left there)."""
    cwd = os.getcwd()
    with tempfile.TemporaryDirectory() as tmp:
        os.chdir(tmp)
        err, out = io.StringIO(), io.StringIO()
        try:
            with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
                code = cli.main(argv)
        finally:
            os.chdir(cwd)
        left = sorted(str(p.relative_to(tmp)) for p in Path(tmp).rglob("*"))
    return code, err.getvalue(), left


def _check(argv: list[str]) -> None:
    code, err, left = _run(argv)
    assert code in (0, 2), (argv, code, err)
    assert "Traceback" not in err, (argv, err)
    if code == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), (argv, err)
    assert left == [], (argv, left)  # a dry run or a refusal writes nothing


@settings(max_examples=1500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(key=st.sampled_from(KEYS), value=VALUES, env=ENVS)
@example(key="scenario.additional_files", value="\x00", env="default")  # was exit 1: 'embedded null byte'
@example(key="scenario.network", value="\x00", env="default")
def test_any_value_for_any_config_key_is_exit_0_or_2(key: str, value: str, env: str) -> None:
    _check(["train", QUICKSTART, "--set", f"{key}={value}", "--set", f"workers.env={env}", "--dry-run",
            "--out", "out"])


TOKENS = st.sampled_from([
    "--set", "ars.iterations=3", "seed=1", "name=x", "=", "a=b", "--out", "o", "--workers", "0", "-1", "2", "x",
    "--episodes", "--seeds", "1:2", "5:1", "0:99999999999", "a:b", "250000:250010", "--split", "test", "train",
    "--controllers", ",", "ars", "idm,glosa", "nope", "--policy", "p=missing.npz", "--allow-train-seeds",
    "--grid", "seed=[0]", "seed=[]", "seed=1", "--resume", "missing_run", "--force", "--trust", "--json",
    "/proc/x/y.json", "--config", QUICKSTART, "missing.yaml", "--address", "127.0.0.1:1", "--help-me", "",
])


@settings(max_examples=600, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(command=st.sampled_from([["train", QUICKSTART], ["train"], ["eval", QUICKSTART], ["sweep", SWEEP],
                                ["eval", "missing_run"], ["sweep", "missing.yaml"]]),
       extra=st.lists(TOKENS, max_size=6))
def test_any_argument_list_is_exit_0_or_2(command: list[str], extra: list[str]) -> None:
    _check([*command, *extra, "--dry-run"])


def test_a_nul_character_in_a_path_is_a_one_line_error() -> None:
    """The OS refuses such a name with a ValueError (not an OSError): found by the property test above."""
    for argv, said in (
        (["train", QUICKSTART, "--out", "o\x00ut"], "error: out: 'o\\x00ut' cannot contain a NUL character"),
        (["sweep", "s\x00.yaml", "--dry-run"], "error: sweep_file: 's\\x00.yaml' cannot contain a NUL character"),
        (["train", QUICKSTART, "--set", "scenario.additional_files=[\x00]", "--dry-run", "--out", "out"],
         "error: scenario.additional_files: a file path cannot contain a NUL character"),
    ):
        code, err, left = _run(argv)
        assert (code, err.strip(), left) == (2, said, []), argv


# --- the user's files (issue 37): random route, additional and sweep files through the same pre-flight -----
GRID = CONFIGS / "network_example" / "grid.yaml"
EDGES = st.sampled_from(["left1A1", "A1B1", "B1C1", "C1D1", "nosuch", "", "A1B1 B1C1", "B1C1 A1B1"])
TIMES = st.sampled_from(["0", "10", "-5", "25200", "nan", "inf", "x", "1e308", "triggered", ""])
ROUTE_ELEMENT = st.one_of(
    st.builds(lambda e: f'<route id="r" edges="{e}"/>', EDGES),
    st.builds(lambda t, r: f'<vehicle id="v{t}" depart="{t}" route="{r}"/>', TIMES, st.sampled_from(["r", "x"])),
    st.builds(lambda t, e: f'<flow id="f{t}" begin="{t}" end="3600" vehsPerHour="100" from="{e}" to="C1D1"/>',
              TIMES, EDGES),
    st.builds(lambda e: f'<trip id="t" depart="5" from="{e}" to="D1E1"/>', EDGES),
    st.sampled_from(["<vType id='x' accel='-1'/>", "<garbage>", "&amp;", "<vehicle/>"]),
)
ROUTE_FILE = st.one_of(st.lists(ROUTE_ELEMENT, max_size=4).map(lambda els: f"<routes>{''.join(els)}</routes>"),
                       st.text(max_size=40))
PHASE = st.builds(lambda d, s: f'<phase duration="{d}" state="{s}"/>',
                  st.sampled_from(["42", "0", "-3", "0.01", "x", "3"]),
                  st.sampled_from(["GGgrrrGGgrrr", "rrrGGgrrrGGg", "yyyrrryyyrrr", "GG", "GGgrrrGGgrrrG", "Q" * 12]))
ADDITIONAL_FILE = st.one_of(
    st.lists(PHASE, min_size=1, max_size=4).map(
        lambda ps: f'<additional><tlLogic id="B1" type="static" programID="f" offset="0">{"".join(ps)}'
                   "</tlLogic></additional>"),
    st.text(max_size=40))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(routes=ROUTE_FILE, additional=ADDITIONAL_FILE, which=st.sampled_from(["routes", "additional", "both"]))
def test_any_route_or_additional_file_is_exit_0_or_2(routes: str, additional: str, which: str) -> None:
    import yaml

    with tempfile.TemporaryDirectory() as files:
        folder = Path(files)
        (folder / "grid.net.xml").write_bytes((GRID.parent / "grid.net.xml").read_bytes())
        (folder / "fuzz.rou.xml").write_text(routes)
        (folder / "fuzz.add.xml").write_text(additional)
        config = yaml.safe_load(GRID.read_text())
        config["scenario"]["network"] = str(folder / "grid.net.xml")
        if which in ("routes", "both"):
            config["scenario"]["route_files"] = [str(folder / "fuzz.rou.xml")]
        if which in ("additional", "both"):
            config["scenario"]["additional_files"] = [str(folder / "fuzz.add.xml")]
        (folder / "fuzz.yaml").write_text(yaml.safe_dump(config))
        _check(["train", str(folder / "fuzz.yaml"), "--dry-run", "--out", "out"])


GRID_AXES = st.dictionaries(
    st.sampled_from(["seed", "ars.step_size", "x.step_size", "mdp.weights", "nosuch.key", "scenario.platoon.hdvs",
                     "workers.env"]),
    st.lists(st.sampled_from([0, 1, 0.05, "0", {"energy": 1.0, "delay": 6.0}, "gymnasium:Pendulum-v1", None, []]),
             max_size=3), max_size=3)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(grid=GRID_AXES, controllers=st.lists(st.sampled_from(["ars", "idm", "glosa", "nope"]), max_size=3),
       parallel=st.sampled_from([1, 2, 0, "x"]))
def test_any_sweep_file_is_exit_0_or_2_before_its_first_cell(grid: dict, controllers: list, parallel) -> None:
    import yaml

    with tempfile.TemporaryDirectory() as files:
        sweep = Path(files) / "fuzz.yaml"
        body = {"base": QUICKSTART, "grid": grid, "parallel": parallel, **({"controllers": controllers}
                                                                         if controllers else {})}
        sweep.write_text(yaml.safe_dump(body))
        _check(["sweep", str(sweep), "--dry-run", "--out", "out"])
