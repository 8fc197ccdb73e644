"""etalon.laws(), etalon.law(), gains: the catalogue the command lists, with its checks."""
import json
import re

import numpy as np

import pytest

import etalon


ENTRY = re.compile(r'\{"(law_[0-9_]+)", "([^"]+)",\s*"([^"]*)",\s*"([^"]+)", ErrorVariable::(\w+), GainStructure::(\w+), '
                   r'\d+, (\d+), (\d+),')


def test_laws_are_the_generated_catalogue(source):
    # generated/catalogue.hpp, the file symbolic/ writes, read as text: the same laws in the same
    # order with the same facts (one source: the module reads the compiled catalogue).
    text = (source / "generated" / "catalogue.hpp").read_text()
    entries = ENTRY.findall(text)
    assert len(entries) >= 12
    laws = etalon.laws()
    assert [l["id"] for l in laws] == [e[0] for e in entries]
    for l, (id_, equations, title, form, variable, gains, states, dimension) in zip(laws, entries):
        assert (l["equations"], l["title"], l["reference_form"], l["error_variable"], l["gains"]) == \
            (equations, title, form, variable, gains)
        assert (l["states"], l["error_dimension"]) == (int(states), int(dimension))
        ops = re.search(id_ + r"_operations = (\d+)", (source / "generated" / f"{id_}.hpp").read_text())
        assert ops and l["operations"] == int(ops.group(1))
        assert l["singular_at_180"] == (variable in ("nu_v", "theta_xi", "nu_star_v", "theta_x"))
        assert l["inertial_error"] == (variable in ("nu_v", "theta_xi", "N"))
        assert etalon.law(l["id"]).record() == l
        assert etalon.law(l["equations"]).id == l["id"]


def test_unknown_law_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match="law_99_1"):
        etalon.law("law_99_1")


@pytest.mark.parametrize("p0,q0,bad", [(-1.0, 1.0, "-1"), (1.0, 0.0, "0"), (float("nan"), 1.0, "nan")])
def test_bad_scalar_gains_are_value_errors_naming_the_value(p0, q0, bad):
    with pytest.raises(ValueError) as e:
        etalon.scalar_gains(p0, q0)
    assert bad in str(e.value)


def test_unstable_quaternion_gains_are_refused():
    with pytest.raises(ValueError):
        etalon.quaternion_gains([1, 0, 0, 0], [-1, 0, 0, 0])


def test_gains_describe_themselves():
    g = etalon.scalar_gains(1.0, 0.25)
    assert g.structure == "scalar"
    assert g.packed == [1.0, 0.25]


def test_matrix_gains_are_the_scenarios_gains(source):
    # examples/orbital_pointing_e01.json gives (2.4)+(2.6) matrix gains as P0, p_v, Q0, q_v; the
    # same four vectors through etalon.matrix_gains pack the same.
    spec = etalon.load_scenario(source / "examples" / "orbital_pointing_e01.json")
    g = etalon.matrix_gains([1.0, 1.2, 0.9], [0.05, -0.03, 0.04], [0.5, 0.3, 0.4], [0.02, 0.03, -0.02])
    assert g.structure == spec.gains.structure == "matrix"
    assert g.packed == spec.gains.packed
    with pytest.raises(ValueError, match="-1"):
        etalon.matrix_gains([1.0, -1.0, 0.9], [0, 0, 0], [0.5, 0.3, 0.4], [0, 0, 0])
    with pytest.raises(ValueError, match=r"p_v has shape \(2,\), not \(3,\)"):
        etalon.matrix_gains([1.0, 1.0, 0.9], [0, 0], [0.5, 0.3, 0.4], [0, 0, 0])


def test_inertia_is_validated_and_its_moments_are_the_eigenvalues(source):
    J = [[12, -1.5, 0.8], [-1.5, 9, -0.6], [0.8, -0.6, 7]]
    inertia = etalon.Inertia(J)
    assert inertia.matrix.tolist() == J
    assert np.allclose(np.sort(inertia.principal_moments), np.linalg.eigvalsh(np.array(J, float)), rtol=1e-14)
    # The scenario's packed form [Jxx, Jyy, Jzz, Jxy, Jxz, Jyz] is the same tensor.
    spec = etalon.load_scenario(source / "examples" / "slew_170.json")
    assert spec.inertia.tolist() == J
    with pytest.raises(ValueError):
        etalon.Inertia([[1, 0, 0], [0, 1, 0], [0, 0, -1]])   # not positive definite
    with pytest.raises(ValueError):
        etalon.Inertia([[1, 0.5, 0], [0, 1, 0], [0, 0, 1]])  # not symmetric
    with pytest.raises(ValueError, match="3 x 3"):
        etalon.Inertia([1, 2, 3])


def test_version_is_the_one_shards_record(run_command, source, tmp_path):
    h5py = pytest.importorskip("h5py")
    run_command("montecarlo", source / "examples" / "montecarlo-regular.json", "--runs", 4, "--shard", "0/1",
                "--out", tmp_path, check=0)
    with h5py.File(tmp_path / "shard-0-of-1.h5", "r") as f:
        record = json.loads(f.attrs["etalon_shard"])
    assert record["identity"]["version"] == etalon.version()
