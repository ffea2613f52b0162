"""slung.experiments() and slung.config() against `slung list` and `slung config`."""
import tomllib

import pytest

import slung
from conftest import cli


def test_experiments_match_slung_list():
    listed = {}
    for line in cli("list").stdout.splitlines():
        name, _, description = line.partition("  ")
        listed[name] = description
    assert slung.experiments() == listed
    assert "sec5" in listed and "hover-perturbed" in listed


@pytest.mark.parametrize("experiment, sets, cli_sets", [
    ("sec5", {}, []),
    ("sec5", {"plant": "kane", "payload.mass_kg": 1.45, "controller.k_v_per_s": [0.3, 0.3, 0.25]},
     ["plant=kane", "payload.mass_kg=1.45", "controller.k_v_per_s=[0.3, 0.3, 0.25]"]),
    ("sec6-position", {"t_final_s": 3, "seed": 7}, ["t_final_s=3", "seed=7"]),
    ("hover-perturbed", {"plant": "kane"}, ["plant=kane"]),
])
def test_config_matches_slung_config(experiment, sets, cli_sets):
    args = ["config", experiment] + [a for s in cli_sets for a in ("--set", s)]
    expected = tomllib.loads(cli(*args).stdout)
    assert slung.config(experiment, set=sets) == expected


def test_t_final_and_seed_are_the_cli_options():
    expected = tomllib.loads(cli("config", "sec5", "--t-final", "5", "--seed", "3").stdout)
    got = slung.config("sec5", t_final=5, seed=3)
    assert got == expected and got["t_final_s"] == 5.0 and got["seed"] == 3


def test_bad_config_lists_every_problem_as_exit_65():
    sets = {"payload.mass_kg": -1.0, "plant": "nonsense", "no_such_key": 1}
    cli_args = ["config", "sec5", "--set", "payload.mass_kg=-1.0", "--set", "plant=nonsense",
                "--set", "no_such_key=1"]
    result = cli(*cli_args, check=False)
    assert result.returncode == 65
    cli_problems = [line.removeprefix("slung: config error: ")
                    for line in result.stderr.splitlines() if line.startswith("slung: config error: ")]
    with pytest.raises(slung.ConfigError) as e:
        slung.config("sec5", set=sets)
    assert e.value.problems == cli_problems and len(cli_problems) >= 1
    assert "no_such_key" in str(e.value)
    assert isinstance(e.value, ValueError)


def test_unknown_experiment_and_missing_config_file(tmp_path):
    with pytest.raises(ValueError, match="unknown experiment 'nope'; available: .*sec5"):
        slung.config("nope")
    with pytest.raises(FileNotFoundError, match="missing.toml"):
        slung.config("sec5", config_file=tmp_path / "missing.toml")


def test_config_file_layer(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text('plant = "kane"\n[payload]\nmass_kg = 1.25\n')
    got = slung.config("sec5", config_file=path, set={"payload.mass_kg": 1.5})
    assert got["plant"] == "kane" and got["payload"]["mass_kg"] == 1.5


def test_set_value_types_are_checked():
    with pytest.raises(TypeError, match="set\\['plant'\\]"):
        slung.config("sec5", set={"plant": object()})
