//! Property tests of the core over random valid parameters and inputs within the documented
//! ranges, and over hostile inputs, in f32 and f64.
//!
//! Valid: every output finite, λv > 0, the node voltage within the battery and membrane
//! voltages, the discrete circuit balance closing to rounding, and the charge within what the
//! battery can have put there, |Q| ≤ C_max · max|φo|: to 1 % for drives that are smooth on the
//! step's scale (a sinusoidal stretch, a ramped battery, a fixed dt); for inputs that jump at
//! every step (random battery, stretch and dt), to the bound of the scheme, 1.8 × that: BDF2's
//! history term w (Q0 − Q−1), w = ω²/(1 + 2ω) ≤ 0.8 for step ratios ω ≤ 2, can carry one
//! step's change past a discontinuity that its restart test does not see.
//! Hostile (NaN, ±∞, negative stretch, dt ≤ 0 or huge, NaN battery): no panic, the documented
//! flag set, outputs finite, and for dt ≤ 0 or NaN the state unchanged.
use deg_core::{
    Branch, Circuit, Diode, DiodeLaw, Energies, Flags, Generator, Geometry, InitialState, Loading,
    Material, Options, Params, Permittivity, Real, StepInput, StepOutput,
};
use proptest::prelude::*;

#[derive(Clone, Debug)]
struct Case {
    mu: f64,
    beta: f64,
    gamma: f64,
    eps_r: Option<f64>,
    uniaxial: bool,
    rs: f64,
    ri: f64,
    rext: f64,
    is: f64,
    n: f64,
    vt: f64,
    no_reverse: bool,
    lambda0: f64,
    steps: Vec<(f64, f64, f64)>,
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

fn case() -> impl Strategy<Value = Case> {
    (
        (log_uniform(1e3, 1e6), 0.0f64..5.0, log_uniform(1e-8, 1e-4)),
        (prop::option::of(1.0f64..20.0), any::<bool>()),
        (
            log_uniform(1e3, 1e6),
            log_uniform(1e9, 1e13),
            log_uniform(1e6, 1e13),
        ),
        (
            log_uniform(1e-12, 1e-5),
            1.0f64..2.0,
            0.02f64..0.03,
            any::<bool>(),
        ),
        1.0f64..6.0,
        prop::collection::vec(
            (-0.05f64..0.05, 0.0f64..5000.0, log_uniform(1e-5, 1e-2)),
            1..200,
        ),
    )
        .prop_map(
            |((mu, beta, gamma), (eps_r, uniaxial), (rs, ri, rext), (is, n, vt, nr), l0, steps)| {
                Case {
                    mu,
                    beta,
                    gamma,
                    eps_r,
                    uniaxial,
                    rs,
                    ri,
                    rext,
                    is,
                    n,
                    vt,
                    no_reverse: nr,
                    lambda0: l0,
                    steps,
                }
            },
        )
}

fn params<T: Real>(c: &Case) -> Params<T, 1> {
    let t = T::from_f64;
    Params {
        geometry: Geometry::paper(),
        material: Material {
            shear_modulus_pa: t(c.mu),
            branches: [Branch {
                beta: t(c.beta),
                gamma_dot_per_pa_s: t(c.gamma),
            }],
        },
        permittivity: match c.eps_r {
            Some(e) => Permittivity::Constant { relative: t(e) },
            None => Permittivity::paper_quasi_static(),
        },
        loading: if c.uniaxial {
            Loading::Uniaxial
        } else {
            Loading::Equibiaxial
        },
        circuit: Circuit {
            rs_ohm: t(c.rs),
            ri_ohm: t(c.ri),
            rext_ohm: t(c.rext),
            diode: Diode {
                saturation_current_a: t(c.is),
                ideality: t(c.n),
                thermal_voltage_v: t(c.vt),
                law: if c.no_reverse {
                    DiodeLaw::NoReverse
                } else {
                    DiodeLaw::Shockley
                },
            },
        },
        options: Options::default(),
    }
}

/// The stretch (written to `stretch`), battery voltage (V) and dt (s) of step `k`: when
/// `smooth`, a sinusoidal stretch, a ramped battery and a fixed dt taken from the first step's
/// draws; otherwise the case's random jumps, the stretch kept inside [1, 6].
fn drive(c: &Case, k: usize, smooth: bool, stretch: &mut f64) -> (f64, f64) {
    let (amplitude, final_battery, fixed_dt) = c.steps[0];
    let (d, jumpy_battery, jumpy_dt) = c.steps[k];
    let n = c.steps.len() as f64;
    if smooth {
        // At least 50 steps per period and per ramp; λ0 ± 0.5 stays inside [1, 6].
        let phase = std::f64::consts::TAU * (k + 1) as f64 / n.max(50.0);
        let mean = c.lambda0.clamp(1.6, 5.4);
        *stretch = mean + 10.0 * amplitude * phase.sin();
        let ramp = (k + 1) as f64 / (0.3 * n).max(50.0);
        (final_battery * ramp.min(1.0), fixed_dt)
    } else {
        *stretch = (*stretch + d).clamp(1.0, 6.0);
        (jumpy_battery, jumpy_dt)
    }
}

/// One step's output: finite, λv > 0, the input accepted, the charge within what the battery
/// can have put there (`c_max` in F, `v_max` in V, the largest so far) and the node voltage
/// within the battery and membrane voltages.
fn check_step<T: Real>(
    c: &Case,
    out: &StepOutput<T, 1>,
    c_max: f64,
    v_max: f64,
    smooth: bool,
) -> Result<(), TestCaseError> {
    let all = [
        out.phi_c_v,
        out.node_v,
        out.phi_d_v,
        out.charge_c,
        out.capacitance_f,
        out.i_diode_a,
        out.i_rs_a,
        out.i_load_a,
        out.i_ri_a,
        out.stress_1_pa,
        out.stress_2_pa,
        out.field_v_per_m,
        out.diode_residual,
    ];
    prop_assert!(
        all.iter().all(|v| v.is_finite()),
        "non-finite output {out:?}"
    );
    prop_assert!(out.viscous_stretch[0] > T::ZERO);
    prop_assert!(!out.flags.contains(Flags::INPUT_INVALID));
    let q = out.charge_c.to_f64().abs();
    let slack = if smooth { 1.01 } else { 1.8 };
    // The as-published law passes Is at zero bias, so it charges the film to where
    // Is e^(−v/(n vT)) = v/Rext even with no battery: v < n vT (1 + ln(1 + Is Rext/(n vT))).
    let nvt = c.n * c.vt;
    let offset = if c.no_reverse {
        nvt * (1.0 + (1.0 + c.is * c.rext / nvt).ln())
    } else {
        0.0
    };
    let bound = slack * c_max * (v_max + offset);
    prop_assert!(
        q <= bound + 1e-15,
        "Q = {q:e} > {bound:e} ({slack} C_max (V + {offset:.3} V))"
    );
    let v_bound = (v_max + offset).max(out.phi_c_v.to_f64().abs());
    prop_assert!(
        out.node_v.to_f64().abs() <= 1.01 * v_bound + 1e-6,
        "v_N = {:?}",
        out.node_v
    );
    Ok(())
}

/// The discrete circuit balance of window `e` closes to `balance_tol` of its gross flows,
/// or to the rounding floor of the node solve when the gross flows are themselves at
/// rounding level (a battery of millivolts, say).
///
/// The floor: the node voltage is resolved to ε_T·V_max (V), and near zero bias the diode's
/// small-signal conductance Is/(n vT) (S, docs/model.md §4) turns that into a current error,
/// so each step's power is uncertain by ε_T·(Is/(n vT))·V_max² (W); over the run's duration
/// `t_s` (s) the energy is uncertain by that times `t_s` (J). For f64 it is ≈ 1e-16 of the
/// f32 floor and never binds.
fn check_balance<T: Real>(
    e: Energies<T>,
    balance_tol: f64,
    c: &Case,
    v_max: f64,
    t_s: f64,
) -> Result<(), TestCaseError> {
    let gross = (e.e_in.abs()
        + e.e_out.abs()
        + e.e_c.abs()
        + e.d_diode.abs()
        + e.d_rs.abs()
        + e.d_ri.abs())
    .to_f64();
    let rounding = T::EPSILON.to_f64() * (c.is / (c.n * c.vt)) * v_max * v_max * t_s;
    prop_assert!(
        e.circuit_imbalance().to_f64().abs() <= balance_tol * gross + rounding + 1e-30,
        "imbalance {:e} of {gross:e} (rounding floor {rounding:e})",
        e.circuit_imbalance().to_f64()
    );
    Ok(())
}

fn valid_run<T: Real>(c: &Case, balance_tol: f64, smooth: bool) -> Result<(), TestCaseError> {
    let mut g: Generator<T, 1> = Generator::new(
        params::<T>(c),
        InitialState::relaxed(T::from_f64(c.lambda0)),
    )
    .unwrap();
    let mut stretch = c.lambda0;
    let (mut c_max, mut v_max): (f64, f64) = (0.0, 0.0);
    for k in 0..c.steps.len() {
        let (battery, dt) = drive(c, k, smooth, &mut stretch);
        let out = g.step(StepInput {
            stretch: T::from_f64(stretch),
            battery_v: T::from_f64(battery),
            dt_s: T::from_f64(dt),
        });
        c_max = c_max.max(out.capacitance_f.to_f64());
        v_max = v_max.max(battery);
        check_step(c, out, c_max, v_max, smooth)?;
    }
    check_balance(
        g.window(),
        balance_tol,
        c,
        v_max,
        g.output_now().time_s.to_f64(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn smooth_inputs_f64(c in case()) { valid_run::<f64>(&c, 1e-9, true)?; }

    #[test]
    fn smooth_inputs_f32(c in case()) { valid_run::<f32>(&c, 1e-4, true)?; }

    #[test]
    fn jumpy_inputs_f64(c in case()) { valid_run::<f64>(&c, 1e-9, false)?; }

    #[test]
    fn jumpy_inputs_f32(c in case()) { valid_run::<f32>(&c, 1e-4, false)?; }

    #[test]
    fn hostile_inputs(
        c in case(),
        hostile in prop::collection::vec((0u8..8, any::<bool>()), 1..60),
    ) {
        let mut g: Generator<f64, 1> =
            Generator::new(params::<f64>(&c), InitialState::relaxed(c.lambda0)).unwrap();
        let mut g32: Generator<f32, 1> =
            Generator::new(params::<f32>(&c), InitialState::relaxed(c.lambda0 as f32)).unwrap();
        for (kind, also_valid) in hostile {
            let good = StepInput { stretch: c.lambda0 * 1.01, battery_v: 500.0, dt_s: 1e-3 };
            let (input, expect) = match kind {
                0 => (StepInput { stretch: f64::NAN, ..good }, Flags::INPUT_INVALID),
                1 => (StepInput { stretch: f64::INFINITY, ..good }, Flags::INPUT_INVALID),
                2 => (StepInput { stretch: -2.0, ..good }, Flags::INPUT_SATURATED),
                3 => (StepInput { dt_s: 0.0, ..good }, Flags::INPUT_INVALID),
                4 => (StepInput { dt_s: -1e-3, ..good }, Flags::INPUT_INVALID),
                5 => (StepInput { dt_s: 1e9, ..good }, Flags::INPUT_SATURATED),
                6 => (StepInput { battery_v: f64::NAN, ..good }, Flags::INPUT_INVALID),
                _ => (StepInput { dt_s: f64::NAN, ..good }, Flags::INPUT_INVALID),
            };
            let before = g.output_now();
            let out = g.step(input);
            prop_assert!(out.flags.contains(expect), "{input:?} -> {:?}", out.flags);
            prop_assert!(out.phi_c_v.is_finite() && out.charge_c.is_finite() && out.stress_1_pa.is_finite());
            if kind == 3 || kind == 4 || kind == 7 {
                prop_assert_eq!(out.charge_c, before.charge_c);
                prop_assert_eq!(out.time_s, before.time_s);
            }
            let i32 = StepInput { stretch: input.stretch as f32, battery_v: input.battery_v as f32, dt_s: input.dt_s as f32 };
            let o32 = g32.step(i32);
            prop_assert!(o32.flags.contains(expect));
            prop_assert!(o32.phi_c_v.is_finite() && o32.charge_c.is_finite());
            if also_valid {
                prop_assert!(g.step(good).phi_c_v.is_finite());
            }
        }
    }
}
