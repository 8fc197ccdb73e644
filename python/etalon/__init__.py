"""etalon: Chelnokov's reference-form attitude control laws, proved, generated and flown.

The same libraries as the ``etalon`` command (flight, design, scenario, campaign), not a second
implementation; docs/python.md documents the API.

    import etalon
    etalon.laws()                                   # the generated catalogue
    run = etalon.fly(etalon.load_scenario("examples/slew_170.json"))
    run["samples"]["t"], run["figures"]["max_mu_error"]
    c = etalon.montecarlo("examples/montecarlo-regular.json", runs=1000)
    c["summary"]["laws"][0]["converged"], c["runs"]["settling_time"]

A caller's mistake is ValueError with the command's message; the onboard controller's divergence
is etalon.ControllerDivergence.
"""
try:
    import numpy  # noqa: F401
except ImportError:  # pragma: no cover - depends on the interpreter
    # The module is built against Debian's python3-numpy. An interpreter of the same version without
    # a numpy of its own (pyenv's, a virtualenv's) finds Debian's, after its own paths.
    import os as _os
    import sys as _sys
    _debian = "/usr/lib/python3/dist-packages"
    if _os.path.isdir(_os.path.join(_debian, "numpy")) and _debian not in _sys.path:
        _sys.path.append(_debian)
    import numpy  # noqa: F401

from ._etalon import (  # noqa: F401
    ControllerDivergence,
    Gains,
    Inertia,
    Law,
    OnboardController,
    RunSpec,
    evaluate,
    fly,
    gains_from_damping,
    gains_from_roots,
    law,
    law_transient,
    laws,
    load_scenario,
    matrix_gains,
    montecarlo,
    quaternion_gains,
    quaternion_roots,
    quaternion_transient,
    scalar_gains,
    scalar_transient,
    settling_time,
    stability_tests,
    version,
)

__all__ = [
    "ControllerDivergence", "Gains", "Inertia", "Law", "OnboardController", "RunSpec", "evaluate", "fly",
    "gains_from_damping", "gains_from_roots", "law", "law_transient", "laws", "load_scenario", "matrix_gains",
    "montecarlo", "quaternion_gains", "quaternion_roots", "quaternion_transient", "scalar_gains",
    "scalar_transient", "settling_time", "stability_tests", "version",
]
