"""Type stubs of the native part of deg (SI units; energies in kJ/m³ per reference volume V0)."""

from typing import Any, Sequence, TypedDict

import numpy as np
import numpy.typing as npt
from typing_extensions import Unpack

__version__: str
#: The core's status bits by name: CONDUCTING 1, FIELD_HIGH 2, WRINKLING 4, INPUT_SATURATED 8,
#: INPUT_INVALID 16, DIODE_NOT_CONVERGED 32, VISCOUS_SATURATED 64, CYCLE_CLOSED 128.
FLAGS: list[tuple[str, int]]
#: The keys of a cycle's metrics, in the command line's order.
METRICS: list[str]

_Array = npt.ArrayLike

# parameters:begin (generated from deg.parameters() by tests/test_parameters.py)
class ModelParameters(TypedDict, total=False):
    """The model's keyword arguments (``Generator`` takes these), SI units."""

    side_m: float
    """Membrane side L0 (paper section 5: 100 mm). [m] (finite and > 0; default 0.1)"""
    thickness_m: float
    """Membrane thickness H0 (paper section 5: 1 mm). [m] (finite and > 0; default 0.001)"""
    mu_pa: float
    """Neo-Hookean shear modulus μ (paper Table 1). [Pa] (finite and > 0; default 27460.0)"""
    beta: list[float]
    """Stiffness of each Maxwell branch relative to μ (paper Table 1). [–] (finite and >= 0; default 1.46846)"""
    gamma_dot_per_pa_s: list[float]
    """Viscosity parameter of each branch, eq. (27) (paper Table 1). [1/(s·Pa)] (finite and > 0; default 1.10174e-06)"""
    eps_r: float
    """Constant relative permittivity (paper section 5: 6.4). [–] (finite and > 0; default 6.4)"""
    eps_a: float
    """A of the electrostrictive ε_r(I1) = A/(α0 + α1 atan(α2 + α3 (I1 − 3))), eq. (32). [–] (finite and > 0; default 4.67636)"""
    eps_alpha: list[float]
    """α0, α1, α2, α3 of the electrostrictive ε_r(I1), eq. (32); α0 > |α1|·π/2. [–] (finite; default [0.85362, -0.18891, 0.62074, -0.07079])"""
    rs_ohm: float
    """Electrode and wiring resistance (paper: 70 kΩ). [Ω] (finite and > 0; default 70000.0)"""
    ri_ohm: float
    """Leakage resistance of the film (paper: 100 GΩ). [Ω] (finite and > 0; default 100000000000.0)"""
    rext_ohm: float
    """Load resistance (paper: 0.1 GΩ in the tables). [Ω] (finite and > 0; default 100000000.0)"""
    diode_is_a: float
    """Diode saturation current (paper's NTE517 estimate: 0.1 µA). At most 1 A: silicon junction rectifiers have Is of 1e-15 … 1e-8 A, and Schottky ones, by thermionic emission Is = A A** T² exp(−φB/vT) (Sze & Ng, Physics of Semiconductor Devices, 3rd ed., §3.4; A** ≈ 110 A/(cm² K²) on n-Si), about 0.04 A for 1 cm² at a low 0.5 eV barrier and 300 K. Beyond, the node solve cannot resolve the circuit's current beside Is: Is + i rounds to Is once i < ε·Is (2.2e-16·Is in f64, 1.2e-7·Is in f32), and the diode's current and E_in come out 0. [A] (in (0, 1] A; default 1e-07)"""
    diode_n: float
    """Diode ideality factor (paper: 1). [–] (finite and > 0; default 1.0)"""
    diode_vt_v: float
    """Diode thermal voltage (paper: 25 mV). [V] (finite and > 0; default 0.025)"""
    field_threshold_v_per_m: float
    """True field above which FIELD_HIGH is set and the field-activated leakage starts (E_t: where ohmic leakage stops holding). [V/m] (finite and > 0; default 20000000.0)"""
    cycle_hysteresis: float
    """Hysteresis of the cycle detector (minima of λ), in stretch. [–] (finite and > 0; default 0.01)"""
    stretch_min: float
    """Smallest accepted stretch (smaller inputs are saturated and flagged). [–] (in [0.001, 1]; default 0.2)"""
    stretch_max: float
    """Largest accepted stretch (larger inputs are saturated and flagged). [–] (in [1, 1000]; default 20.0)"""
    battery_max_v: float
    """Largest accepted |battery voltage| (larger inputs are saturated and flagged). [V] (in [1 mV, 10 MV]; default 100000.0)"""
    dt_max_s: float
    """Largest accepted time step (longer steps are saturated and flagged). [s] (in [1 ns, 1000 s]; default 1.0)"""
    wrinkle_stress_pa: float
    """In-plane nominal stress below which WRINKLING is set (0: a membrane wrinkles once a principal stress is compressive, docs/model.md §7.4). [Pa] (finite; default 0.0)"""
    breakdown_strength_v_per_m: float
    """Breakdown strength at h = 1 mm and λ = 1 (the constant law's E_B); Huang et al., APL 101 (2012) 122905: 51 MV/m (docs/model.md §13). [V/m] (finite and > 0; default 51000000.0)"""
    breakdown_m: float
    """Exponent of h/(1 mm) in the thickness-stretch breakdown law (Huang et al.: −0.25). [–] (in [-2, 2]; default -0.25)"""
    breakdown_n: float
    """Exponent of λ in the thickness-stretch breakdown law (Huang et al.: 0.63). [–] (in [-2, 2]; default 0.63)"""
    rupture_stretch: float
    """In-plane stretch at which the film ruptures (RUPTURE); 6 is an assumption, not from the paper (docs/model.md §13). [–] (in (1, 1000]; default 6.0)"""
    leakage_scale_v_per_m: float
    """Field that divides the field-activated Ri by e; Foo et al., JAP 111 (2012) 094107: 40 MV/m (docs/model.md §13). [V/m] (finite and > 0; default 40000000.0)"""
    loading: str
    """Loading mode: λ1 = λ2 = λ, or λ1 = λ with λ2 = λ3 = λ^(−1/2) (docs/model.md §2). (`equibiaxial`, `uniaxial`; default 'equibiaxial')"""
    permittivity: str
    """Named permittivity law: constant ε_r, or the electrostrictive fit at 1e-3 Hz or 200 kHz (docs/model.md §3). (`constant`, `quasi-static`, `200khz`; default 'constant')"""
    stress_form: str
    """Electrical stress when ε depends on λ: the paper's substituted form, or the energy-consistent one (docs/model.md §5). (`substituted`, `consistent`; default 'substituted')"""
    breakdown: str
    """Breakdown law: thickness-stretch E_B = E_B0 (h/1 mm)^m λ^n (Huang et al. 2012), or constant E_B0 (docs/model.md §13). (`thickness-stretch`, `constant`; default 'thickness-stretch')"""
    leakage: str
    """Leakage law: ohmic Ri, or field-activated Ri exp(−max(0, |E| − E_high)/E_L) (Foo et al. 2012; docs/model.md §13). (`ohmic`, `field-activated`; default 'ohmic')"""
    diode: str
    """Diode law: shockley i = Is(e^(φD/nvT) − 1), or no-reverse without the −1 (docs/model.md §4). (`shockley`, `no-reverse`; default 'shockley')"""

class Parameters(ModelParameters, total=False):
    """Every keyword argument: the model's, the base model, the drive and the run."""

    model: str
    """The paper's base model: material branches and permittivity (section 5). (`hyp`, `vc`, `ve`; default 'vc')"""
    lambda_o: float
    """Mean stretch of λ(t) = λo − Λ cos(2π f t). [–] (a mean stretch > 0; default 3.0)"""
    amplitude: float
    """Stretch amplitude Λ. [–] (an amplitude >= 0; default 0.5)"""
    frequency_hz: float
    """Excitation frequency. [Hz] (a frequency > 0 Hz; default 1.0)"""
    battery_v: float
    """Battery voltage, reached by a linear ramp; |φo| <= options.battery_max_v. [V] (finite; default 1000.0)"""
    ramp_s: float
    """Duration of the battery ramp 0 → φo (default T/2 = 1/(2f)). [s] (a ramp duration >= 0 s)"""
    dt_s: float
    """Core time step (default 1/(f·steps_per_cycle) for the cosine drive, 1 ms for a trace). [s] (a time step > 0 s)"""
    steps_per_cycle: int
    """Core steps per excitation period, dt = 1/(f·N) (cosine drive only). [–] (a whole number in [2, 4294967295]; default 1000)"""
    window_start_s: float
    """Start of the energy window [start, start + 1/f] (default 200 s, the paper's; a trace 0). [s] (a window start >= 0 s; default 200.0)"""
    duration_s: float
    """Simulated time from t = 0 (default: the end of the window; a trace its span). [s] (a duration > 0 s)"""
    engine: str
    """Solver: the fixed-step core or the adaptive reference. (`core`, `reference`; default 'core')"""
    precision: str
    """Core arithmetic. (`f32`, `f64`; default 'f64')"""
    rtol: float
    """Relative tolerance of the reference solver. [–] (a relative tolerance in (0, 0.1); default 1e-08)"""
# parameters:end

class StepOutput:
    """The state at the end of a step; the unit is in each name."""

    time_s: float
    stretch: float
    battery_v: float
    phi_c_v: float
    node_v: float
    phi_d_v: float
    charge_c: float
    capacitance_f: float
    i_diode_a: float
    i_rs_a: float
    i_load_a: float
    i_ri_a: float
    stress_1_pa: float
    stress_2_pa: float
    viscous_stretch: list[float]
    field_v_per_m: float
    flags: int
    diode_iterations: int
    diode_residual: float

class Generator:
    """The fixed-step core, relaxed at ``initial_stretch`` [–] with the battery at
    ``initial_battery_v`` [V] at t = 0; ``params`` are model settings (``parameters()``)."""

    def __init__(
        self,
        model: str = "vc",
        precision: str = "f64",
        initial_stretch: float = 2.5,
        initial_battery_v: float = 0.0,
        **params: Unpack[ModelParameters],
    ) -> None: ...
    def step(self, stretch: float, battery_v: float, dt_s: float) -> StepOutput:
        """One step of ``dt_s`` [s] to stretch λ [–] and battery voltage φo [V]."""
    def run(
        self, stretch: _Array, dt_s: float, battery_v: float | _Array | None = None
    ) -> dict[str, np.ndarray]:
        """One step per sample (λ at each step's end); the columns of ``deg run``'s CSV.
        ``battery_v`` defaults to 1000 V."""
    @property
    def output(self) -> StepOutput: ...
    @property
    def cycles(self) -> list[dict[str, float]]:
        """The closed cycles, as ``deg replay --format json`` (kJ/m³, η a fraction)."""
    def window(self) -> dict[str, float]:
        """Energies since the start or ``reset_window()``, as ``deg cycle --format json``."""
    def reset_window(self) -> None: ...
    @property
    def time_s(self) -> float: ...
    @property
    def volume_m3(self) -> float: ...
    @property
    def branches(self) -> int: ...

def cycle(preset: str | None = None, **params: Unpack[Parameters]) -> dict[str, float]:
    """One cycle's energies, exactly ``deg cycle --format json`` (kJ/m³ per V0, η a fraction)."""

def replay(
    stretch: _Array,
    dt_s: float | None = None,
    times_s: _Array | None = None,
    battery_v: _Array | None = None,
    **params: Unpack[Parameters],
) -> dict[str, Any]:
    """``deg replay`` of a stretch sampled every ``dt_s`` [s] or at ``times_s`` [s]:
    {"series": columns from t = 0, "cycles": rows as ``deg replay --format json``}."""

def sweep_points(
    points: Sequence[dict[str, Any]],
    threads: int | None = None,
    preset: str | None = None,
    **params: Unpack[Parameters],
) -> list[dict[str, float]]:
    """One ``cycle`` per point (its dict on top of ``params``), in parallel; plus min_stress_pa."""

def check_points(
    points: Sequence[dict[str, Any]], preset: str | None = None, **params: Unpack[Parameters]
) -> None:
    """Resolves every point without running it (ValueError naming the first bad one)."""

def parameters() -> list[dict[str, Any]]:
    """Every keyword argument, from the parameter registry: name, group (model, drive, run),
    unit, doc, type (float, list[float], int, str), default (None where derived), accepted
    (the valid values in words), range ((lo, hi, lo_inclusive, hi_inclusive), reals only; None
    for no bound), key (the scenario file's) and flag (the command line's)."""
