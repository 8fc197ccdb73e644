"""etalon.evaluate: a law's generated kernel over numpy rows, against the runtime loop that flew the
same states (the torque it applied at each sample), and its refusals."""
import numpy as np
import pytest

import etalon


def flown(source, name):
    spec = etalon.load_scenario(source / "examples" / name)
    return spec, etalon.fly(spec)


def test_kernel_over_rows_gives_the_loop_torques_to_the_bit(source):
    # The continuous loop applies U_X = the law at (lambda, omega_X, s, omega0) of each sample,
    # the program and M_X at t: the same kernel, the same inputs, so the same bits.
    spec, run = flown(source, "slew_170.json")
    s = run["samples"]
    n = len(s["t"])
    lam = np.column_stack([s["q0"], s["q1"], s["q2"], s["q3"]])
    omega = np.column_stack([s["w1"], s["w2"], s["w3"]])
    states = np.column_stack([s["s"], s["om0"]])
    program = [spec.program(t) for t in s["t"]]
    pl = np.array([p["lambda"] for p in program])
    pw = np.array([p["omega"] for p in program])
    pe = np.array([p["eps"] for p in program])
    m = np.array([spec.external_torque(t, l, w) for t, l, w in zip(s["t"], lam, omega)])
    out = etalon.evaluate(spec.law_spec, spec.gains, spec.inertia, lam, omega, pl, pw, pe, states, m)
    assert out["torque"].shape == (n, 3) and out["eps_x"].shape == (n, 3) and out["state_rate"].shape == (n, 2)
    applied = np.column_stack([s["u1"], s["u2"], s["u3"]])
    assert np.array_equal(out["torque"], applied)
    # One row given as 1-D arrays is the same row.
    one = etalon.evaluate(spec.law_spec, spec.gains, spec.inertia, lam[3], omega[3], pl[3], pw[3], pe[3], states[3], m[3])
    assert one["torque"].shape == (1, 3)
    assert np.array_equal(one["torque"][0], out["torque"][3])


def test_kernel_torque_makes_the_rigid_body_follow_the_required_acceleration():
    # U_X = J eps_X + omega_X x J omega_X - M_X (Euler's equations): an invariant of every law.
    law = etalon.law("(5.7)-(5.12)")
    J = np.array([[12, -1.5, 0.8], [-1.5, 9, -0.6], [0.8, -0.6, 7]], dtype=float)
    rng = np.random.default_rng(5)
    q = rng.normal(size=(50, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    q[q[:, 0] < 0] *= -1
    w = rng.normal(scale=0.1, size=(50, 3))
    m = rng.normal(scale=0.01, size=(50, 3))
    out = etalon.evaluate(law, etalon.scalar_gains(1.0, 0.25), J, q, w, [1, 0, 0, 0], external_torque=m)
    expected = out["eps_x"] @ J.T + np.cross(w, w @ J.T) - m
    assert np.allclose(out["torque"], expected, rtol=1e-12, atol=1e-12)


def test_bad_rows_are_value_errors_naming_the_row():
    law = etalon.law("(5.7)-(5.12)")
    J = np.diag([12.0, 9.0, 7.0])
    q = np.array([[1, 0, 0, 0], [0.5, 0, 0, 0]], dtype=float)   # row 1 is not unit
    with pytest.raises(ValueError, match="row 1"):
        etalon.evaluate(law, etalon.scalar_gains(1.0, 0.25), J, q, [0, 0, 0], [1, 0, 0, 0])
    with pytest.raises(ValueError, match=r"omega_x has shape \(2, 2\)"):
        etalon.evaluate(law, etalon.scalar_gains(1.0, 0.25), J, q[:1], np.zeros((2, 2)), [1, 0, 0, 0])
    with pytest.raises(ValueError, match="lambda row 0 has the entry nan"):
        etalon.evaluate(law, etalon.scalar_gains(1.0, 0.25), J, [[np.nan, 0, 0, 0]], [0, 0, 0], [1, 0, 0, 0])
    with pytest.raises(ValueError, match="omega_x has 2 rows, lambda has 3"):
        etalon.evaluate(law, etalon.scalar_gains(1.0, 0.25), J, np.tile([1.0, 0, 0, 0], (3, 1)),
                        np.zeros((2, 3)), [1, 0, 0, 0])


def test_singular_law_at_180_degrees_is_refused_naming_nu0():
    singular = next(l for l in etalon.laws() if l["singular_at_180"] and l["gains"] == "scalar")
    with pytest.raises(ValueError, match="nu0"):
        etalon.evaluate(singular["id"], etalon.scalar_gains(1.0, 0.25), np.eye(3), [0, 1, 0, 0], [0, 0, 0],
                        [1, 0, 0, 0])


def quaternion_product(a, b):
    a0, av, b0, bv = a[0], np.asarray(a[1:]), b[0], np.asarray(b[1:])
    return np.concatenate([[a0 * b0 - av @ bv], a0 * bv + b0 * av + np.cross(av, bv)])


def test_onboard_controller_divergence_is_its_own_exception_and_reset_recovers():
    # An underdamped regular law (p0 = q0 = 1) from phi = 180 deg with the eigenaxis rate
    # 2/b(t1) that drives the reference transient N = 1 + a mu(0) + b mu'(0) through 0 at t1
    # (b(t) = e^(-t/2) sin(beta t)/beta, beta = sqrt(3)/2): s grows without bound, and the sampled
    # controller meets a state outside its range. Its own exception, not a caller's mistake; the
    # rejected step changes nothing; reset to the body's state recovers.
    beta = np.sqrt(3) / 2
    t1 = (np.pi - np.arctan(2 * beta)) / beta
    b1 = np.exp(-t1 / 2) * np.sin(beta * t1) / beta
    J = np.array([3.0, 4.0, 5.0])
    c = etalon.OnboardController("(5.7)-(5.12)", etalon.scalar_gains(1.0, 1.0), np.diag(J), [0, 0, 0, 1])
    lam, w, dt, t = np.array([0.0, 0, 0, 1]), np.array([0, 0, 2 / b1]), 0.001, 0.0
    error = None
    for _ in range(10000):
        try:
            u = c.update(dt, w, [1, 0, 0, 0])
        except etalon.ControllerDivergence as e:
            error = e
            break
        eps = u / J   # about a principal axis the rate stays on it
        half = (w + 0.5 * dt * eps) * dt / 2
        angle = np.linalg.norm(half)
        lam = quaternion_product(lam, np.concatenate([[np.cos(angle)], np.sin(angle) * half / angle]))
        w = w + dt * eps
        t += dt
    assert error is not None, "the controller did not diverge"
    assert isinstance(error, RuntimeError) and not isinstance(error, ValueError)
    assert error.state in ("s", "omega0", "states") and error.state in str(error)
    assert "reset" in str(error)
    assert abs(t - t1) < 0.5
    before_attitude, before_states = c.attitude.copy(), c.states.copy()
    with pytest.raises(etalon.ControllerDivergence):
        c.update(dt, w, [1, 0, 0, 0])
    assert np.array_equal(c.attitude, before_attitude) and np.array_equal(c.states, before_states)
    c.reset(lam / np.linalg.norm(lam), w)
    assert np.array_equal(c.states, [1.0, 0.0])
    assert np.all(np.isfinite(c.update(dt, w, [1, 0, 0, 0])))
    with pytest.raises(ValueError, match="attitude"):
        c.reset([2, 0, 0, 0], [0, 0, 0])
