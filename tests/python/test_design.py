"""Design from Python (sec. 3): gains from roots, roots and stability against `etalon roots`, the
exact transients against closed forms and against the runtime loop's ref columns."""
import numpy as np
import pytest

import etalon
from conftest import load_json


def qmul(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.concatenate([[a[0] * b[0] - a[1:] @ b[1:]], a[0] * b[1:] + b[0] * a[1:] + np.cross(a[1:], b[1:])])


def residual(z, p, q):
    return np.linalg.norm(qmul(z, z) + qmul(p, z) + q)


def test_gains_from_roots_have_exactly_those_roots():
    z1, z2 = np.array([-0.5, 0.3, -0.2, 0.1]), np.array([-1.2, -0.1, 0.4, 0.2])
    p, q = etalon.gains_from_roots(z1, z2)
    # (3.9) z^2 + p z + q = 0 at both roots, by an independent quaternion product.
    assert residual(z1, p, q) < 1e-12 and residual(z2, p, q) < 1e-12
    r = etalon.quaternion_roots(p, q)
    found = sorted([r["z1"], r["z2"]], key=lambda z: z[0])
    assert np.allclose(found, sorted([z1, z2], key=lambda z: z[0]), atol=1e-10)
    assert r["structure"] == "distinct"
    assert etalon.stability_tests(p, q)["roots"]


def test_similar_roots_are_refused_naming_them():
    with pytest.raises(ValueError, match="z1"):
        etalon.gains_from_roots([-1, 0.3, 0, 0], [-1, 0, 0.3, 0])


@pytest.mark.parametrize("p,q", [([2.0, 0.1, -0.2, 0.05], [1.5, -0.1, 0.2, 0.3]),
                                 ([0.1, 1.0, 0.0, 0.0], [1.0, 0.0, 2.0, 0.0]),
                                 ([1.0, 0.0, 0.0, 0.0], [0.25, 0.0, 0.0, 0.0])])
def test_roots_and_stability_equal_the_command(run_command, tmp_path, p, q):
    out = tmp_path / "roots.json"
    run_command("roots", "--p", ",".join(map(repr, p)), "--q", ",".join(map(repr, q)), "--json", out, check=0)
    cli = load_json(out)
    v = etalon.stability_tests(p, q)
    assert {k: v[k] for k in ("roots", "routh_hurwitz", "sufficient_3_15")} == cli["tests"]
    r = etalon.quaternion_roots(p, q)
    assert np.array_equal(np.array([r["z1"], r["z2"]]), np.array(cli["roots"]))


def test_scalar_transient_is_the_closed_form():
    # Underdamped: mu = e^(-p t/2) (mu0 cos(wt) + (mu_dot0 + p mu0/2) sin(wt)/w), w = sqrt(q - p^2/4).
    p0, q0 = 0.6, 1.3
    mu0, mu_dot0 = np.array([0.3, -0.2, 0.1, 0.05]), np.array([0.0, 0.1, -0.3, 0.2])
    t = np.linspace(0, 20, 201)
    mu, rate = etalon.scalar_transient(p0, q0, mu0, mu_dot0, t)
    w = np.sqrt(q0 - p0 ** 2 / 4)
    e = np.exp(-p0 * t / 2)[:, None]
    expected = e * (mu0 * np.cos(w * t)[:, None] + (mu_dot0 + p0 * mu0 / 2) * (np.sin(w * t) / w)[:, None])
    assert np.allclose(mu, expected, rtol=1e-12, atol=1e-14)
    assert np.allclose(rate[1:-1], np.gradient(mu, t, axis=0)[1:-1], atol=2e-3)
    assert np.array_equal(mu[0], mu0) or np.allclose(mu[0], mu0, atol=1e-16)


def test_quaternion_transient_satisfies_its_equation():
    p, q = etalon.gains_from_roots([-0.5, 0.3, -0.2, 0.1], [-1.2, -0.1, 0.4, 0.2])
    t = np.linspace(0, 10, 1001)
    mu, rate = etalon.quaternion_transient(p, q, [0.2, 0.1, -0.1, 0.3], [0, 0.05, 0, -0.1], t)
    # mu'' + p mu' + q mu = 0, mu'' by differences of the exact rate.
    acc = np.gradient(rate, t, axis=0)
    lhs = np.array([acc[k] + qmul(p, rate[k]) + qmul(q, mu[k]) for k in range(len(t))])
    assert np.max(np.abs(lhs[2:-2])) < 1e-4


def test_law_transient_is_the_loops_exact_column(source):
    spec = etalon.load_scenario(source / "examples" / "slew_170.json")
    run = etalon.fly(spec)
    s = run["samples"]
    start = spec.initial
    p = spec.program(0.0)
    mu, _ = etalon.law_transient(spec.law, spec.gains, start["attitude"], start["rate"], p["lambda"], s["t"],
                                 p["omega"], p["eps"])
    ref = np.column_stack([s["ref0"], s["ref1"], s["ref2"], s["ref3"]])
    assert np.array_equal(mu, ref)


def test_gains_from_damping_and_settling():
    p0, q0 = etalon.gains_from_damping(0.5, 2.0)
    assert (p0, q0) == (2.0, 4.0)
    assert etalon.settling_time(1.0, 0.25, 0.02) > 0
    with pytest.raises(ValueError):
        etalon.gains_from_damping(float("nan"), 1.0)


def test_settling_time_is_the_last_crossing_of_the_band():
    # Critical damping p0 = 1, q0 = 0.25: mu(t)/mu(0) = e^(-t/2) (1 + t/2) decreases monotonically;
    # T_s(band) solves it = band (bisection here, independent of the library).
    band = 0.02
    a = lambda t: np.exp(-t / 2) * (1 + t / 2)
    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if a(mid) > band else (lo, mid)
    assert abs(etalon.settling_time(1.0, 0.25, band) - lo) < 1e-9
    # Underdamped: the last time |mu| leaves the band, on the exact transient sampled densely.
    p0, q0 = 0.4, 1.0
    t = np.linspace(0, 60, 600001)
    mu, _ = etalon.scalar_transient(p0, q0, [1, 0, 0, 0], [0, 0, 0, 0], t)
    outside = np.nonzero(np.abs(mu[:, 0]) > band)[0]
    assert abs(etalon.settling_time(p0, q0, band) - t[outside[-1]]) < 2e-4
    with pytest.raises(ValueError):
        etalon.settling_time(1.0, 0.25, 1.5)
