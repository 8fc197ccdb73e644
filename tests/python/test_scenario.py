"""etalon.load_scenario and etalon.fly against `etalon simulate` on the same files: the figures
(the --json record) and the samples (the --csv columns), to the last bit."""
import json
import math

import numpy as np
import pytest

import etalon
from conftest import as_float, command_message, load_json, read_csv_columns

SCENARIOS = ["slew_170.json", "coning-sampled.json", "saturated-slew.json", "baselines-chatter-179.5.json",
             "gyro-bias-with-fixes.json", "orbital_pointing_e01.json"]


@pytest.mark.parametrize("name", SCENARIOS)
def test_fly_equals_simulate(source, run_command, tmp_path, name):
    path = source / "examples" / name
    csv, record = tmp_path / "run.csv", tmp_path / "run.json"
    status, _, _ = run_command("simulate", path, "--csv", csv, "--json", record)
    run = etalon.fly(etalon.load_scenario(str(path)))
    assert run["figures"] == load_json(record)
    assert status == (0 if run["figures"]["status"] == "ok" else 1)
    if run["figures"]["status"] == "diverged":
        assert not csv.exists()
        return
    columns = read_csv_columns(csv)
    assert list(run["samples"]) == list(columns)
    for name, cells in columns.items():
        assert np.array_equal(run["samples"][name], as_float(cells)), name


def test_a_dict_flies_as_its_file(source):
    path = source / "examples" / "slew_170.json"
    from_file = etalon.fly(etalon.load_scenario(path))
    spec = etalon.load_scenario(json.loads(path.read_text()), name=str(path))
    assert spec.path == str(path)
    from_dict = etalon.fly(spec)
    assert from_dict["figures"] == from_file["figures"]
    for k, v in from_file["samples"].items():
        assert np.array_equal(from_dict["samples"][k], v)


def test_duration_overrides_as_the_option_does(source, run_command, tmp_path):
    path = source / "examples" / "slew_170.json"
    record = tmp_path / "short.json"
    run_command("simulate", path, "--duration", "7.5", "--json", record, check=0)
    run = etalon.fly(etalon.load_scenario(path, duration=7.5))
    assert run["figures"] == load_json(record)
    assert run["samples"]["t"][-1] <= 7.5


BAD = [
    ({"gains": {"p0": -1.0, "q0": 0.25}}, "p0"),
    ({"law": "(9.9)-(9.9)"}, "(9.9)-(9.9)"),
    ({"initial": {"attitude": [2, 0, 0, 0], "rate": [0, 0, 0]}}, "attitude"),
    ({"duration": -5}, "duration"),
    ({"unknown_key": 1}, "unknown_key"),
]


@pytest.mark.parametrize("change,named", BAD)
def test_bad_scenarios_are_value_errors_with_the_commands_message(source, run_command, tmp_path, change, named):
    scenario = json.loads((source / "examples" / "slew_170.json").read_text())
    scenario.update(change)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(scenario))
    status, _, err = run_command("simulate", bad)
    assert status == 2
    with pytest.raises(ValueError) as e:
        etalon.load_scenario(str(bad))
    assert str(e.value) == command_message(err)
    assert named in str(e.value)
    with pytest.raises(ValueError) as from_dict:
        etalon.load_scenario(scenario, name=str(bad))
    assert str(from_dict.value) == str(e.value)


def test_values_no_json_holds_are_refused():
    with pytest.raises(ValueError, match="nan"):
        etalon.load_scenario({"law": "(5.7)-(5.12)", "duration": math.nan})
    with pytest.raises(ValueError, match="not a JSON value"):
        etalon.load_scenario({"law": object()})
    with pytest.raises(ValueError, match="takes a path"):
        etalon.load_scenario(42)
    with pytest.raises(ValueError, match="bytes"):
        etalon.load_scenario(b"examples/slew_170.json")
    deep = []
    for _ in range(100000):   # far deeper than any JSON file may be: refused, not a stack overflow
        deep = [deep]
    with pytest.raises(ValueError, match="nested deeper than 64 levels"):
        etalon.load_scenario({"law": "(5.7)-(5.12)", "program": deep})
    with pytest.raises(ValueError, match="duration"):
        etalon.load_scenario({"law": "(5.7)-(5.12)"}, duration=-1)


def test_missing_file_is_a_value_error_naming_it(tmp_path):
    with pytest.raises(ValueError, match="nowhere.json"):
        etalon.load_scenario(tmp_path / "nowhere.json")
