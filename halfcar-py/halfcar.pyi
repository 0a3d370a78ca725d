"""halfcar: ride dynamics of multi-axle vehicles (a longitudinal half-car with N axles).

SI units everywhere (m, rad, s, kg, N, N/m, N·s/m) except speeds, which are km/h and named
``*_kmh``, as in the CLI. Bad input raises ``ValueError`` with the CLI's message (flags spelt as
these keywords); a run that fails raises ``RuntimeError``. The GIL is released while Rust runs.
A ``vehicle`` argument is a ``Vehicle``, a preset name or a .toml path; None is the 8x8.
"""

from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

FloatArray = npt.NDArray[np.float64]
PerAxle = Union[float, Sequence[float]]
VehicleLike = Union["Vehicle", str]

class Vehicle:
    """A vehicle: axles (m from the hull's centre of gravity, front positive, front to rear)
    and the parameters of the N-axle half-car, in SI units. Immutable and picklable.

    ``Vehicle()`` is the 8x8 of Table 1 (the CLI's default); ``Vehicle(axles=[...], ...)``
    takes every parameter not given from Table 1 (as ``--axles`` does) and is a runtime model.
    Per-axle values (kb, cb, kw, mw) are one number for every axle or one per axle.
    """

    def __init__(
        self,
        axles: Optional[Sequence[float]] = None,
        *,
        mb: Optional[float] = None,
        iy: Optional[float] = None,
        kb: Optional[PerAxle] = None,
        cb: Optional[PerAxle] = None,
        kw: Optional[PerAxle] = None,
        mw: Optional[PerAxle] = None,
        cb_rebound: Optional[PerAxle] = None,
        bump_gap: Optional[PerAxle] = None,
        bump_k: Optional[PerAxle] = None,
        rebound_gap: Optional[PerAxle] = None,
        rebound_k: Optional[PerAxle] = None,
        tyre_radius: Optional[PerAxle] = None,
        name: Optional[str] = None,
    ) -> None:
        """axles in m; mb hull mass, kg; iy hull pitch inertia, kg·m²; kb suspension stiffness,
        N/m; cb suspension damping, N·s/m; kw tyre stiffness, N/m; mw wheel mass, kg. The
        nonlinear elements (absent: the paper's linear ones): cb_rebound rebound damping, N·s/m
        (cb then acts in compression); bump_gap, rebound_gap travel from static before a stop
        touches, m; bump_k, rebound_k stop stiffness, N/m; tyre_radius a rolling-disc tyre, m."""
    @classmethod
    def preset(cls, name: str, model: str = "generated") -> "Vehicle":
        """The Table 1 preset ``"4x4"``, ``"6x6"`` or ``"8x8"``; ``model="runtime"`` gives the
        loop model of the same layout (the CLI's ``--model``)."""
    @classmethod
    def from_toml(cls, path: Union[str, "PathLike[str]"]) -> "Vehicle":
        """A TOML vehicle file (as ``--vehicle FILE.toml``); errors name file, line, field."""
    def replace(
        self,
        *,
        axles: Optional[Sequence[float]] = None,
        mb: Optional[float] = None,
        iy: Optional[float] = None,
        kb: Optional[PerAxle] = None,
        cb: Optional[PerAxle] = None,
        kw: Optional[PerAxle] = None,
        mw: Optional[PerAxle] = None,
        cb_rebound: Optional[PerAxle] = None,
        bump_gap: Optional[PerAxle] = None,
        bump_k: Optional[PerAxle] = None,
        rebound_gap: Optional[PerAxle] = None,
        rebound_k: Optional[PerAxle] = None,
        tyre_radius: Optional[PerAxle] = None,
        name: Optional[str] = None,
    ) -> "Vehicle":
        """A copy with some values changed; a preset stays generated when its axles are kept."""
    @property
    def name(self) -> str: ...
    @property
    def model(self) -> str:
        """``"generated"`` (unrolled equations, presets only) or ``"runtime"`` (loops)."""
    @property
    def axles(self) -> List[float]:
        """Axle positions, m from the centre of gravity, front positive, front to rear."""
    @property
    def n_axles(self) -> int: ...
    @property
    def mb(self) -> float:
        """Hull mass, kg."""
    @property
    def iy(self) -> float:
        """Hull pitch inertia about the centre of gravity, kg·m²."""
    @property
    def kb(self) -> List[float]:
        """Suspension stiffness per axle, N/m."""
    @property
    def cb(self) -> List[float]:
        """Suspension damping per axle, N·s/m."""
    @property
    def kw(self) -> List[float]:
        """Tyre stiffness per axle, N/m."""
    @property
    def mw(self) -> List[float]:
        """Wheel (unsprung) mass per axle, kg."""
    @property
    def cb_rebound(self) -> Optional[List[float]]:
        """Rebound damping per axle, N·s/m (None: cb both ways)."""
    @property
    def bump_gap(self) -> Optional[List[float]]:
        """Compression before the bump stop, m per axle (None: no stop)."""
    @property
    def bump_k(self) -> Optional[List[float]]:
        """Bump-stop stiffness, N/m per axle."""
    @property
    def rebound_gap(self) -> Optional[List[float]]:
        """Extension before the rebound stop, m per axle (None: no stop)."""
    @property
    def rebound_k(self) -> Optional[List[float]]:
        """Rebound-stop stiffness, N/m per axle."""
    @property
    def tyre_radius(self) -> Optional[List[float]]:
        """Tyre radius, m per axle (None: point contact)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_toml(self) -> str:
        """The text of a vehicle file that reads back to the same numbers."""
    def equations(self) -> str:
        """The equations of motion, as text."""

class Run:
    """One simulated run: one float64 numpy array per column, moved out of Rust.

    Columns: t (s), bounce (m, up +), pitch (rad, nose up +), zw1..zwN (m), defl1..deflN (m,
    extension +), ftyre1..ftyreN (N, tyre force change, more load +), zr1..zrN (m, road under
    each wheel), bounce_accel (m/s²), pitch_accel (rad/s²).
    """

    def __getitem__(self, column: str) -> FloatArray: ...
    def __contains__(self, column: str) -> bool: ...
    def __len__(self) -> int:
        """Number of samples."""
    @property
    def columns(self) -> List[str]: ...
    @property
    def metrics(self) -> Dict[str, Dict[str, Any]]:
        """Per channel: max, t_max (s), min, t_min (s), rms, last, unit, name."""
    @property
    def warnings(self) -> List[str]: ...
    def to_dict(self) -> Dict[str, Any]:
        """The CLI's ``simulate --format json`` document of this run."""
    def to_pandas(self) -> Any:
        """A pandas DataFrame indexed by t (needs pandas)."""

class Sweep:
    """Peaks of every run of a sweep, one entry per run, vehicle-major."""

    @property
    def vehicles(self) -> List[str]: ...
    @property
    def vehicle(self) -> npt.NDArray[np.int64]:
        """Index into ``vehicles`` of each run."""
    @property
    def speed_kmh(self) -> FloatArray:
        """Speed of each run, km/h."""
    @property
    def max_bounce(self) -> FloatArray:
        """Largest bounce, m."""
    @property
    def max_abs_pitch(self) -> FloatArray:
        """Largest |pitch|, rad."""
    @property
    def t_max_abs_pitch(self) -> FloatArray:
        """Time of the first largest |pitch|, s."""
    def __len__(self) -> int: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

class Report:
    """A report of the CLI (modes, frf, ride, ride-limit, shock-limit, speed-table, optimise):
    ``to_dict()`` is its ``--format json`` output; every key is an attribute, lists of numbers
    as numpy arrays."""

    @property
    def kind(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_json(self) -> str: ...
    def keys(self) -> List[str]: ...
    def __getitem__(self, key: str) -> Any: ...
    def __getattr__(self, name: str) -> Any:
        """For modes: natural_frequencies_hz (undamped, ascending, Hz), shapes (one row per
        undamped mode: bounce m, pitch rad, wheels m), damped_natural_frequencies_hz,
        damped_frequencies_hz, damping_ratios. For shock-limit: heights_m, limit_speeds_kmh
        (NaN where the limit is not reached). And every JSON key."""

def simulate(
    vehicle: Optional[VehicleLike] = None,
    road: str = "step",
    speed_kmh: float = 40.0,
    t_end: float = 10.0,
    dt: float = 1e-3,
    method: str = "rk4",
    *,
    contact: str = "unilateral",
    rtol: float = 1e-9,
    atol: float = 1e-12,
    initial: str = "equilibrium",
) -> Run:
    """``halfcar simulate``: the vehicle over ``road`` (the CLI's spec: step, ramp, bump,
    cosine, pothole, iso8608:..., csv:PATH) at ``speed_kmh`` km/h for ``t_end`` s, output
    every ``dt`` s, by ``method`` rk4, dopri5 (rtol, atol) or exact; tyre ``contact``
    unilateral (a wheel may leave the ground) or linear; from ``initial`` equilibrium or zero.
    ``vehicle`` None is the 8x8 of Table 1."""

def sweep(
    vehicle: Union[None, VehicleLike, Sequence[VehicleLike]] = None,
    speeds_kmh: Optional[Sequence[float]] = None,
    road: str = "step",
    t_end: float = 10.0,
    dt: float = 1e-3,
    *,
    contact: str = "unilateral",
    initial: str = "equilibrium",
) -> Sweep:
    """Peak bounce and |pitch| of each vehicle at each speed (km/h), by RK4 in SIMD lanes on
    every core (core's ``batch::par_sweep``)."""

def modes(vehicle: Optional[VehicleLike] = None) -> Report:
    """``halfcar modes``: undamped and damped modes, shapes, notes."""

def frf(
    vehicle: Optional[VehicleLike] = None,
    *,
    speed_kmh: Optional[float] = None,
    f_min: Optional[float] = None,
    f_max: Optional[float] = None,
    points: Optional[int] = None,
) -> Report:
    """``halfcar frf``: frequency responses (f_hz in Hz; magnitude per m of road; phase_deg).
    CLI defaults: 40 km/h, 0.1..50 Hz, 400 points."""

def ride(
    vehicle: Optional[VehicleLike] = None,
    *,
    road: Optional[str] = None,
    speed_kmh: Optional[float] = None,
    length: Optional[float] = None,
    seed: Optional[int] = None,
    seat: Optional[float] = None,
    dt: Optional[float] = None,
    method: Optional[str] = None,
    initial: Optional[str] = None,
) -> Report:
    """``halfcar ride``: ISO 2631-1, absorbed power, road holding (length m, seat m ahead of
    the CG, dt s). CLI defaults: iso8608:C at 60 km/h."""

def ride_limit(
    vehicle: Optional[VehicleLike] = None,
    *,
    roughness: Optional[Sequence[float]] = None,
    measure: Optional[str] = None,
    baseline: Optional[float] = None,
    seat: Optional[float] = None,
    limit: Optional[float] = None,
    w: Optional[float] = None,
    nmin: Optional[float] = None,
    nmax: Optional[float] = None,
    vmin_kmh: Optional[float] = None,
    vmax_kmh: Optional[float] = None,
    step_kmh: Optional[float] = None,
) -> Report:
    """``halfcar ride-limit``: speed at the absorbed-power limit (W, default 6) per RMS
    roughness (m; the report's ``roughness_cm`` is the CLI's cm)."""

def shock_limit(
    vehicle: Optional[VehicleLike] = None,
    *,
    heights: Optional[Sequence[float]] = None,
    seat: Optional[float] = None,
    limit_g: Optional[float] = None,
    cutoff_hz: Optional[float] = None,
    vmin_kmh: Optional[float] = None,
    vmax_kmh: Optional[float] = None,
    step_kmh: Optional[float] = None,
    method: Optional[str] = None,
    dt: Optional[float] = None,
    rtol: Optional[float] = None,
    atol: Optional[float] = None,
    contact: Optional[str] = None,
) -> Report:
    """``halfcar shock-limit``: per half-round height (m), the first speed (km/h) at which the
    seat's vertical acceleration, low-passed at cutoff_hz (30), peaks at limit_g (2.5 g);
    seat m ahead of the CG. CLI defaults: heights 2..30 in, grid 5..100 km/h every 5, rk4 at
    1e-3 s, unilateral contact."""

def speed_table(
    vehicle: Optional[VehicleLike] = None,
    *,
    roughness: Optional[Sequence[float]] = None,
    limit_w: Optional[float] = None,
    heights: Optional[Sequence[float]] = None,
    seat: Optional[float] = None,
    limit_g: Optional[float] = None,
    cutoff_hz: Optional[float] = None,
    vmin_kmh: Optional[float] = None,
    vmax_kmh: Optional[float] = None,
    step_kmh: Optional[float] = None,
    method: Optional[str] = None,
    dt: Optional[float] = None,
    rtol: Optional[float] = None,
    atol: Optional[float] = None,
    contact: Optional[str] = None,
) -> Report:
    """``halfcar speed-table``: NRMM's two curves for one vehicle, ``ride`` (ride-limited speed
    per RMS roughness, m) and ``shock`` (shock-limited speed per obstacle height, m), with one
    seat and speed range."""

def optimise(
    vehicle: Optional[VehicleLike] = None,
    *,
    speed_kmh: Optional[float] = None,
    speeds_kmh: Optional[Sequence[float]] = None,
    road: Optional[str] = None,
    objective: Optional[str] = None,
    over: Optional[str] = None,
    seat: Optional[float] = None,
    c_min: Optional[float] = None,
    c_max: Optional[float] = None,
    groups: Optional[Sequence[int]] = None,
    symmetric: bool = False,
    max_travel: Optional[float] = None,
    max_tyre_force: Optional[float] = None,
    max_accel: Optional[float] = None,
    max_travel_rms: Optional[float] = None,
    max_tyre_load_rms: Optional[float] = None,
    max_tyre_load_ratio: Optional[float] = None,
    front: Optional[str] = None,
    points: Optional[int] = None,
    starts: Optional[int] = None,
    seed: Optional[int] = None,
    max_iterations: Optional[int] = None,
    t_end: Optional[float] = None,
    dt: Optional[float] = None,
) -> Report:
    """``halfcar optimise``: damping (N·s/m) that minimises an objective, with limits, groups
    and Pareto fronts."""

def fmu(
    vehicle: VehicleLike,
    path: Union[str, "PathLike[str]"],
    *,
    dt: Optional[float] = None,
) -> "PathLike[str]":
    """``halfcar fmu -o PATH``: an FMI 2.0 FMU of the vehicle (the FMI library from
    $HALFCAR_FMI_LIB)."""

def cli(args: Sequence[str]) -> Tuple[int, str, str]:
    """Runs ``halfcar ARGS...`` in this process: (exit code, stdout, stderr)."""
