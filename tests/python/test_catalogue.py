"""etalon.laws(), etalon.law(), gains: the catalogue the command lists, with its checks."""
import re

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
