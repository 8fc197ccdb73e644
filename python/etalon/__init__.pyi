# Type stubs of the etalon package (its compiled module _etalon); docs/python.md documents each.
import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Vector = Union[Sequence[float], npt.NDArray[np.float64]]

class ControllerDivergence(RuntimeError):
    """The onboard controller's own divergence; .state ('s', 'omega0', 'lambda') and .value."""
    state: str
    value: float

class Law:
    """A law of the generated catalogue."""
    @property
    def id(self) -> str: ...
    @property
    def equations(self) -> str: ...
    @property
    def title(self) -> str: ...
    @property
    def reference_form(self) -> str: ...
    @property
    def error_variable(self) -> str: ...
    @property
    def gains(self) -> str: ...
    @property
    def states(self) -> int: ...
    @property
    def singular_at_180(self) -> bool: ...
    def record(self) -> Dict[str, Any]:
        """The law's catalogue entry as a dict (as etalon.laws() lists it)."""

class Gains:
    """A law's gains of one structure (scalar, matrix or quaternion)."""
    @property
    def structure(self) -> str: ...
    @property
    def packed(self) -> List[float]: ...

class Inertia:
    """A validated inertia tensor J (kg m^2)."""
    def __init__(self, J: ArrayLike) -> None: ...
    @property
    def matrix(self) -> npt.NDArray[np.float64]: ...
    @property
    def principal_moments(self) -> npt.NDArray[np.float64]: ...

class OnboardController:
    """The sec. 5 controller at a finite rate."""
    def __init__(self, law: Union[str, Law], gains: Gains, inertia: Union[Inertia, ArrayLike], lambda0: Vector) -> None: ...
    def update(self, dt: float, omega_measured: Vector, program_lambda: Vector, program_omega: Vector = ...,
               program_eps: Vector = ..., external_torque: Vector = ...) -> npt.NDArray[np.float64]:
        """One sample dt after the previous one: returns U_X (N m) to hold over [t, t + dt)."""
    def reset(self, attitude: Vector, rate: Vector) -> None:
        """Restart from an attitude fix and the measured rate."""
    @property
    def attitude(self) -> npt.NDArray[np.float64]: ...
    @property
    def states(self) -> npt.NDArray[np.float64]: ...

class RunSpec:
    """One run as a value (etalon.load_scenario), flown by etalon.fly."""
    @property
    def path(self) -> str: ...
    @property
    def law(self) -> str: ...
    @property
    def equations(self) -> str: ...
    @property
    def baseline(self) -> bool: ...
    @property
    def duration(self) -> float: ...
    @property
    def output_interval(self) -> float: ...
    @property
    def rate_hz(self) -> float: ...
    @property
    def mu_tolerance(self) -> float: ...
    @property
    def plant_differs(self) -> bool: ...
    @property
    def law_spec(self) -> Law: ...
    @property
    def gains(self) -> Gains: ...
    @property
    def inertia(self) -> npt.NDArray[np.float64]: ...
    @property
    def initial(self) -> Dict[str, npt.NDArray[np.float64]]: ...
    def program(self, t: float) -> Dict[str, npt.NDArray[np.float64]]:
        """The program at t: {'lambda', 'omega', 'eps'}."""
    def external_torque(self, t: float, lambda_: Vector, omega_x: Vector) -> npt.NDArray[np.float64]:
        """M_X(t, lambda, omega_X) the law is told of (N m)."""
    def describe(self) -> str: ...

def laws() -> List[Dict[str, Any]]:
    """The generated catalogue, ordered by equation numbers, one dict per law."""
def law(key: str) -> Law:
    """The catalogue's law by id or equation numbers."""
def scalar_gains(p0: float, q0: float) -> Gains:
    """Scalar gains p0, q0 > 0."""
def matrix_gains(p0: Vector, p_v: Vector, q0: Vector, q_v: Vector) -> Gains:
    """Matrix gains of (1.1), (1.2)."""
def quaternion_gains(p: Vector, q: Vector) -> Gains:
    """Quaternion gains of (1.3), (1.4), asymptotically stable."""
def evaluate(law: Union[str, Law], gains: Gains, inertia: Union[Inertia, ArrayLike], lambda_: ArrayLike,
             omega_x: ArrayLike, program_lambda: ArrayLike, program_omega: Optional[ArrayLike] = None,
             program_eps: Optional[ArrayLike] = None, states: Optional[ArrayLike] = None,
             external_torque: Optional[ArrayLike] = None) -> Dict[str, npt.NDArray[np.float64]]:
    """The law's kernel over n rows: {'torque': n x 3, 'eps_x': n x 3, 'state_rate': n x 2}."""
def gains_from_roots(z1: Vector, z2: Vector) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Quaternion gains (p, q) whose (3.9) has exactly the roots z1, z2."""
def quaternion_roots(p: Vector, q: Vector) -> Dict[str, Any]:
    """The roots z1, z2 of (3.9) and their structure."""
def stability_tests(p: Vector, q: Vector) -> Dict[str, Any]:
    """The three stability verdicts of sec. 3.2, the quartic and its Hurwitz determinants."""
def gains_from_damping(zeta: float, omega_n: float) -> Tuple[float, float]:
    """Scalar gains (p0, q0) = (2 zeta omega_n, omega_n^2)."""
def settling_time(p0: float, q0: float, band: float) -> float:
    """Canonical settling time (s) of the scalar reference form to the band."""
def scalar_transient(p0: float, q0: float, mu0: Vector, mu_dot0: Vector,
                     t: ArrayLike) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Exact (mu, mu_dot) of the scalar reference form, each len(t) x 4."""
def quaternion_transient(p: Vector, q: Vector, mu0: Vector, mu_dot0: Vector,
                         t: ArrayLike) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Exact (mu, mu_dot) of (1.7) with quaternion gains, each len(t) x 4."""
def law_transient(law: str, gains: Gains, lambda0: Vector, omega_x0: Vector, program_lambda0: Vector, t: ArrayLike,
                  program_omega0: Vector = ..., program_eps0: Vector = ...
                  ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Exact solution of the law's reference form from its start (the ref columns of fly)."""
def load_scenario(source: Union[str, "os.PathLike[str]", Dict[str, Any]], duration: Optional[float] = None,
                  name: Optional[str] = None) -> RunSpec:
    """A scenario file (or a dict of its keys) as its RunSpec, checked before anything runs."""
def fly(spec: RunSpec) -> Dict[str, Any]:
    """Flies the run: {'samples': {column: array}, 'figures': the simulate --json record}."""
def montecarlo(campaign: Union[str, "os.PathLike[str]"], runs: Optional[int] = None, seed: Optional[int] = None,
               threads: Optional[int] = None, lanes: Optional[int] = None,
               progress: Optional[Callable[[int, int], Any]] = None, table: bool = True) -> Dict[str, Any]:
    """Flies a campaign file: {'summary': the --json record, 'runs': the --csv columns, 'draws': per law}."""
def version() -> str:
    """The version of etalon, as shards record it."""
