"""Config contract (DESIGN §5): validation errors name the dotted key; bad input exits 2, writes nothing."""

from __future__ import annotations

from pathlib import Path

import pytest

from ars_dist import config as config_mod
from tests.helpers import CONFIGS, run_cli


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "c.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("ars: {top_directons: 3}\n", "unknown config key 'ars.top_directons'"),
        ("scenario: {platoon: {hdvz: 2}}\n", "unknown config key 'scenario.platoon.hdvz'"),
        ("ars: {directions: 4, top_directions: 5}\n", "ars: top_directions must be ≤ ars.directions"),
        ("scenario: {lane_length: -5}\n", "scenario.lane_length: Input should be greater than 50"),
        ("scenario: {turning: {straight: 1.5}}\n",
         "scenario.turning.straight: Input should be less than or equal to 1"),
        ("scenario: {turning: {straight: 0.5}}\n", "scenario.turning: straight + left + right must equal 1"),
        ("scenario: {platoon: {hdvs: 8}}\n", "scenario.platoon.hdvs: Input should be less than or equal to 7"),
        ("scenario: {platoon: {depart_speed: fast}}\n",
         "scenario.platoon.depart_speed: must be 'max' or a speed in m/s with 0 ≤ speed < 1000, got 'fast'"),
        ("scenario: {platoon: {depart_speed: -1}}\n",
         "scenario.platoon.depart_speed: must be 'max' or a speed in m/s with 0 ≤ speed < 1000, got -1"),
        ("mdp: {reward: dense}\n",
         "mdp.reward: Input should be 'episodic', 'distributed' or 'distributed_distance'"),
    ],
)
def test_bad_values_name_the_key(tmp_path: Path, text: str, message: str) -> None:
    with pytest.raises(config_mod.ConfigError) as err:
        config_mod.load(_write(tmp_path, text))
    assert str(err.value) == message


def test_overrides_and_resolved_hash(tmp_path: Path) -> None:
    cfg = config_mod.load(CONFIGS / "quickstart.yaml", ["ars.iterations=3", "mdp.weights.energy=2.5"])
    assert cfg.ars.iterations == 3
    assert cfg.mdp.weights.energy == 2.5
    again = config_mod.from_dict(config_mod.Config.model_validate(cfg.to_dict()).to_dict())
    assert again.sha256() == cfg.sha256()
    assert cfg.sha256() != config_mod.load(CONFIGS / "quickstart.yaml").sha256()


def test_override_of_unknown_key_names_it() -> None:
    with pytest.raises(config_mod.ConfigError, match="unknown config key 'ars.nope'"):
        config_mod.load(CONFIGS / "quickstart.yaml", ["ars.nope=1"])


def test_shipped_configs_load() -> None:
    quick = config_mod.load(CONFIGS / "quickstart.yaml")
    paper = config_mod.load(CONFIGS / "paper_1p3_er.yaml")
    assert (paper.ars.directions, paper.ars.noise) == (32, 0.2)
    assert (paper.mdp.weights.energy, paper.mdp.weights.delay) == (6.0, 1.0)
    assert quick.mdp.reward == "episodic"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("ars: {directions: 4, top_directions: 5}\n", "ars: top_directions must be ≤ ars.directions"),
        ("ars: [1, 2\n", "invalid YAML in"),
        ("workers: {colour: red}\n", "unknown config key 'workers.colour'"),
    ],
)
def test_cli_bad_config_exits_2_and_writes_nothing(tmp_path: Path, text: str, expected: str) -> None:
    out = tmp_path / "run"
    proc = run_cli("train", str(_write(tmp_path, text)), "--out", str(out), timeout=60)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0]
    assert not out.exists()


def test_cli_missing_config_file(tmp_path: Path) -> None:
    proc = run_cli("train", str(tmp_path / "absent.yaml"), "--out", str(tmp_path / "run"), timeout=60)
    assert proc.returncode == 2
    missing = tmp_path / "absent.yaml"
    assert proc.stderr.strip() == f"error: cannot read config file {missing}: No such file or directory"
    assert not (tmp_path / "run").exists()


def test_cli_env_factory_that_cannot_be_imported(tmp_path: Path) -> None:
    proc = run_cli(
        "train", str(CONFIGS / "quickstart.yaml"), "--set", "workers.env=no_such_module:make",
        "--out", str(tmp_path / "run"), timeout=60,
    )
    assert proc.returncode == 2
    assert "workers.env: cannot import module 'no_such_module'" in proc.stderr
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        (["seeds.test=[150000, 250000]"], "seeds: the validation and test seed ranges overlap"),
        (["seeds.train=[0, 2000000]"], "seeds: the train and validation seed ranges overlap"),
        (["eval.seeds_from=200000"], "eval.seeds_from: the training-time evaluation seeds 200000–200007 must lie "
                                     "in the validation range seeds.validation 100000–199999"),
    ],
)
def test_seed_ranges_are_disjoint_and_training_evaluation_is_validation(overrides: list[str], message: str) -> None:
    with pytest.raises(config_mod.ConfigError) as err:
        config_mod.load(CONFIGS / "quickstart.yaml", overrides)
    assert str(err.value) == message


def test_cli_refuses_eval_seeds_in_the_training_range(tmp_path: Path) -> None:
    out = tmp_path / "eval.json"
    proc = run_cli("eval", str(CONFIGS / "quickstart.yaml"), "--seeds", "999990:1000001", "--json", str(out),
                   timeout=60)
    assert proc.returncode == 2 and not out.exists()
    assert proc.stderr.strip() == (
        "error: --seeds 999990:1000001 overlaps the training range 1000000–2147483647 (validation "
        "100000–199999, test 200000–299999); pass --allow-train-seeds to evaluate on training seeds anyway")


def test_unquoted_numbers_and_max_for_depart_speed(tmp_path: Path) -> None:
    for text, expected in (("0", 0.0), ("0.0", 0.0), ("13", 13.0), ("max", "max"), ("'max'", "max")):
        path = tmp_path / "c.yaml"
        path.write_text(f"scenario: {{platoon: {{depart_speed: {text}}}}}\n")
        assert config_mod.load(path).scenario.platoon.depart_speed == expected


def test_hash_names_scenario_files_by_content_not_path(tmp_path: Path) -> None:
    """The same network config in another checkout has the same hash (a sweep resumed from another clone
    keeps its cells); a byte changed in the network, or in one member of a network set, changes it."""
    import shutil

    for name in ("network_example", "intersections"):
        shutil.copytree(CONFIGS / name, tmp_path / name)
    shutil.copy(CONFIGS / "intersections.yaml", tmp_path / "intersections.yaml")
    here = config_mod.load(CONFIGS / "network_example" / "grid.yaml")
    there = config_mod.load(tmp_path / "network_example" / "grid.yaml")
    assert here.scenario.network != there.scenario.network and here.sha256() == there.sha256()
    set_here, set_there = (config_mod.load(c / "intersections.yaml") for c in (CONFIGS, tmp_path))
    assert set_here.sha256() == set_there.sha256()
    net = tmp_path / "network_example" / "grid.net.xml"
    net.write_bytes(net.read_bytes().replace(b"<net ", b"<net  ", 1))
    member = next((tmp_path / "intersections").glob("*.net.xml"))
    member.write_bytes(member.read_bytes() + b"\n")
    assert config_mod.load(net.with_name("grid.yaml")).sha256() != here.sha256()
    assert config_mod.load(tmp_path / "intersections.yaml").sha256() != set_here.sha256()
