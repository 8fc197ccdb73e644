"""etalon.montecarlo against `etalon montecarlo` on the same campaign: the summary (the --json
record but its timing), every run (the --csv rows), the draws (the --h5 table's), progress, errors."""
import glob
import json
import os

import numpy as np
import pytest

import etalon
from conftest import as_float, command_message, load_json, read_csv_columns, without_timing

RUNS = 400


@pytest.fixture(scope="module")
def regular(source):
    return source / "examples" / "montecarlo-regular.json"


@pytest.fixture(scope="module")
def flown(regular):
    return etalon.montecarlo(str(regular), runs=RUNS, threads=2)


def test_summary_and_runs_equal_the_command(regular, flown, run_command, tmp_path):
    record, csv = tmp_path / "summary.json", tmp_path / "runs.csv"
    run_command("montecarlo", regular, "--runs", RUNS, "--threads", 1, "--json", record, "--csv", csv)
    assert without_timing(flown["summary"]) == without_timing(load_json(record))
    assert set(flown["summary"]["timing"]) == set(load_json(record)["timing"])
    cells = read_csv_columns(csv)
    runs = flown["runs"]
    assert list(runs) == list(cells)
    n = len(cells["run"])
    assert n == RUNS * len(flown["summary"]["laws"])
    for name in ("law", "outcome", "message"):
        assert list(runs[name]) == cells[name], name
    for name in ("baseline", "run", "samples", "sign_switches"):
        assert runs[name].dtype.kind in "ub" and np.array_equal(runs[name].astype(np.uint64),
                                                                np.array(cells[name], dtype=np.uint64)), name
    for name in cells:
        if name in ("law", "outcome", "message", "baseline", "run", "samples", "sign_switches"):
            continue
        assert runs[name].dtype == np.float64
        assert np.array_equal(runs[name], as_float(cells[name]), equal_nan=True), name


def test_draws_equal_the_hdf5_table(regular, flown, run_command, tmp_path):
    h5py = pytest.importorskip("h5py")
    table = tmp_path / "runs.h5"
    run_command("montecarlo", regular, "--runs", RUNS, "--h5", table)
    with h5py.File(table, "r") as f:
        for law, draws in flown["draws"].items():
            assert draws, law
            for column, values in draws.items():
                assert np.array_equal(values, f[law]["draw." + column][:], equal_nan=True), (law, column)


def test_seed_and_threads(regular, flown):
    again = etalon.montecarlo(regular, runs=RUNS, threads=1, table=False)
    assert "runs" not in again
    assert without_timing(again["summary"]) == without_timing(flown["summary"])
    other = etalon.montecarlo(regular, runs=RUNS, seed=12345, threads=2, table=False)
    assert other["summary"]["seed"] == 12345
    assert without_timing(other["summary"]) != without_timing(flown["summary"])


def test_progress_is_reported_and_an_exception_in_it_stops_the_campaign(regular, tmp_path, monkeypatch):
    calls = []
    etalon.montecarlo(regular, runs=RUNS, threads=2, table=False, progress=lambda k, n: calls.append((k, n)))
    assert calls and calls[-1] == (RUNS, RUNS)
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))

    class Stop(Exception):
        pass

    def stop(k, n):
        raise Stop(f"stopped at {k} of {n}")

    monkeypatch.setenv("TMPDIR", str(tmp_path))
    with pytest.raises(Stop, match="stopped at"):
        etalon.montecarlo(regular, runs=RUNS, progress=stop)
    assert not glob.glob(os.path.join(tmp_path, "etalon-python-*")), "the scratch shard was left behind"


def test_bad_campaigns_are_value_errors_with_the_commands_message(regular, run_command, tmp_path):
    campaign = json.loads(regular.read_text())
    campaign["runs"] = -3
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(campaign))
    status, _, err = run_command("montecarlo", bad)
    assert status == 2
    with pytest.raises(ValueError) as e:
        etalon.montecarlo(bad)
    assert str(e.value) == command_message(err)
    with pytest.raises(ValueError, match="threads 0"):
        etalon.montecarlo(regular, runs=10, threads=0)
    with pytest.raises(ValueError, match="runs 0"):
        etalon.montecarlo(regular, runs=0)
    with pytest.raises(ValueError, match="budget"):
        etalon.montecarlo(regular, runs=10 ** 11)
    with pytest.raises(ValueError, match="bytes"):
        etalon.montecarlo(str(regular).encode(), runs=10)
    with pytest.raises(ValueError, match="progress"):
        etalon.montecarlo(regular, runs=10, progress=3)
