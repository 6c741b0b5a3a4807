//! One case of the paper (model, loading, drive, load, diode, window) as deg settings, and how
//! a row names its reading and its engine.

use crate::lambda_max::EvolutionLaw;
use deg_scenario::settings::{
    DiodeLaw, Engine, Loading, Origin, PaperModel, ParamField, RunField, Settings, StressForm,
};

/// The paper's λo, Λ, f, Rext, 1 kV battery with the ramp over T/2, and deg's choices of
/// reading (diode law, window, stress form) and engine.
#[derive(Clone, Debug, PartialEq)]
pub struct PaperCase {
    /// HYP, VC or VE.
    pub model: PaperModel,
    /// Equibiaxial (the paper's main case) or uniaxial.
    pub uniaxial: bool,
    /// λo.
    pub lambda_o: f64,
    /// Λ.
    pub amplitude: f64,
    /// f, Hz.
    pub frequency_hz: f64,
    /// Rext, Ω.
    pub rext_ohm: f64,
    /// Ri, Ω (the paper's 100 GΩ; another value only for a labelled sensitivity).
    pub ri_ohm: f64,
    /// Diode law.
    pub diode: DiodeLaw,
    /// The energy window is the cycle (λ minimum to λ minimum) that starts at the first minimum
    /// of λ at or after this time, s (the paper's "one cycle after 200 s"; see
    /// [`PaperCase::window_start`]).
    pub window_start_s: f64,
    /// Consistent electrostrictive stress instead of the paper's substituted one (VE only).
    pub consistent_stress: bool,
    /// The evolution law of λv: the derived one the solvers integrate, or the printed or the
    /// linear one re-integrated on top of the run (super::printed), for the investigation.
    pub law: EvolutionLaw,
    /// Battery voltage φo, V (the paper's 1 kV; another value only for a labelled
    /// sensitivity).
    pub battery_v: f64,
    /// Which solver.
    pub engine: Engine,
    /// Steps per period (the core's dt; the reference's sample grid).
    pub steps_per_cycle: u32,
    /// Reference tolerance.
    pub rtol: f64,
}

/// The paper's leakage resistance Ri, Ω (section 2).
pub const PAPER_RI_OHM: f64 = 100e9;

/// The paper's battery voltage φo, V (section 2).
pub const PAPER_BATTERY_V: f64 = 1000.0;

/// Tolerance of the reference for the table rows (its error is then ~1e-8 relative,
/// reference/mod.rs).
pub const TABLE_RTOL: f64 = 1e-10;

/// The stabilised window's start, s: 20 τ with τ = 2/(βμΓ̇) = 45.0 s (docs/model.md §5, §6),
/// rounded to a whole number of periods of every frequency used (0.1, 1, 10 Hz).
pub const STABILISED_WINDOW_S: f64 = 900.0;

impl PaperCase {
    /// The paper's standard case: λo = 3, Λ = 0.5, f = 1 Hz, Rext = 0.1 GΩ, equibiaxial, window
    /// [200, 200 + T], no-reverse diode, on the reference at [`TABLE_RTOL`].
    pub fn table(model: PaperModel) -> Self {
        PaperCase {
            model,
            uniaxial: false,
            lambda_o: 3.0,
            amplitude: 0.5,
            frequency_hz: 1.0,
            rext_ohm: 1e8,
            ri_ohm: PAPER_RI_OHM,
            diode: DiodeLaw::NoReverse,
            window_start_s: 200.0,
            consistent_stress: false,
            law: EvolutionLaw::Derived,
            battery_v: PAPER_BATTERY_V,
            engine: Engine::Reference,
            steps_per_cycle: 1000,
            rtol: TABLE_RTOL,
        }
    }

    /// The same case on the core at `steps_per_cycle`.
    pub fn on_core(mut self, steps_per_cycle: u32) -> Self {
        self.engine = Engine::Core;
        self.steps_per_cycle = steps_per_cycle;
        self
    }

    /// The start of the energy window: the first minimum of λ at or after `window_start_s`,
    /// t = k/f (docs/model.md §7: "one cycle after 200 s"; λ(t) = λo − Λ cos 2πft has its minima
    /// at whole periods). For f = 0.1, 1, 10 Hz it is 200 s itself. Where 200 f is not an
    /// integer, a window [200, 200 + T] would start mid-cycle, and before the viscous state is
    /// periodic its W_mech depends on that phase: VC, 1 Hz, 1 GΩ, reference: η = 46.02 % over
    /// [200, 201] s, 46.45 % over [200.5, 201.5] s, 46.19 % over [900, 901] and [900.5, 901.5].
    pub fn window_start(&self) -> f64 {
        let f = self.frequency_hz;
        (self.window_start_s * f - 1e-9).ceil() / f
    }

    /// The settings of this case (as `deg cycle` flags would give them).
    pub fn settings(&self) -> Settings {
        let o = || Origin::Preset("paper".into());
        let loading = if self.uniaxial {
            Loading::Uniaxial
        } else {
            Loading::Equibiaxial
        };
        let stress_form = if self.consistent_stress {
            StressForm::Consistent
        } else {
            StressForm::Substituted
        };
        let mut s = Settings::default()
            .with(RunField::LambdaO, self.lambda_o, o())
            .with(RunField::Amplitude, self.amplitude, o())
            .with(RunField::Frequency, self.frequency_hz, o())
            .with(RunField::Battery, self.battery_v, o())
            .with(ParamField::CircuitRext, self.rext_ohm, o())
            .with(ParamField::CircuitRi, self.ri_ohm, o())
            .with(RunField::WindowStart, self.window_start(), o())
            .with(RunField::StepsPerCycle, self.steps_per_cycle, o())
            .with(RunField::Rtol, self.rtol, o());
        s.set_choice(ParamField::Model, self.model, o());
        s.set_choice(ParamField::Loading, loading, o());
        s.set_choice(ParamField::DiodeLaw, self.diode, o());
        s.set_choice(ParamField::StressForm, stress_form, o());
        s.set_choice(RunField::Engine, self.engine, o());
        s
    }

    /// "no-reverse diode, window [200, 210] s" (+ the stress form when it is not the paper's).
    pub fn reading(&self) -> String {
        let t = 1.0 / self.frequency_hz;
        let mut s = format!(
            "{} diode, window [{}, {}] s",
            diode_name(self.diode),
            fmt_time(self.window_start()),
            fmt_time(self.window_start() + t)
        );
        if self.window_start_s >= STABILISED_WINDOW_S {
            s.push_str(" (stabilised)");
        }
        if self.consistent_stress {
            s.push_str(", consistent stress");
        }
        match self.law {
            EvolutionLaw::Derived => {}
            EvolutionLaw::Printed => s.push_str(", printed evolution law"),
            EvolutionLaw::Linear => s.push_str(", linear evolution law λ̇v = (λ − λv)/τ"),
        }
        if self.battery_v != PAPER_BATTERY_V {
            s.push_str(&format!(
                ", sensitivity: φo = {} kV (the paper's is 1)",
                self.battery_v * 1e-3
            ));
        }
        if self.ri_ohm != PAPER_RI_OHM {
            s.push_str(&format!(
                ", sensitivity: Ri = {} GΩ (the paper's is 100)",
                self.ri_ohm * 1e-9
            ));
        }
        s
    }

    /// "reference, rtol 1e-10" or "core f64, 200 steps/cycle".
    pub fn engine_label(&self) -> String {
        engine_label(self.engine, self.steps_per_cycle, self.rtol)
    }

    /// The `deg sweep` command that computes this case at every Rext of `values` (Ω).
    pub fn rext_sweep_command(&self, values: &[f64]) -> String {
        let list: Vec<String> = values.iter().map(|v| format!("{v:e}")).collect();
        let cycle = self.command();
        let rext = format!(" --rext {:e}", self.rext_ohm);
        format!(
            "deg sweep --x rext={}{}",
            list.join(","),
            cycle.replacen("deg cycle", "", 1).replacen(&rext, "", 1)
        )
    }

    /// The `deg cycle` command that computes this case.
    pub fn command(&self) -> String {
        let mut c = format!(
            "deg cycle --model {} --loading {} --lambda-o {} --amplitude {} --frequency {} --rext {:e} --diode {}",
            model_name(self.model).to_lowercase(),
            if self.uniaxial { "uniaxial" } else { "equibiaxial" },
            self.lambda_o,
            self.amplitude,
            self.frequency_hz,
            self.rext_ohm,
            diode_name(self.diode),
        );
        if self.window_start() != 200.0 {
            c.push_str(&format!(" --window-start {}", self.window_start()));
        }
        if self.consistent_stress {
            c.push_str(" --stress-form consistent");
        }
        if self.ri_ohm != PAPER_RI_OHM {
            c.push_str(&format!(" --ri {:e}", self.ri_ohm));
        }
        if self.battery_v != PAPER_BATTERY_V {
            c.push_str(&format!(" --battery {}", self.battery_v));
        }
        match self.engine {
            Engine::Reference => c.push_str(&format!(" --engine reference --rtol {:e}", self.rtol)),
            Engine::Core => c.push_str(&format!(" --steps-per-cycle {}", self.steps_per_cycle)),
        }
        match self.law {
            EvolutionLaw::Derived => {}
            EvolutionLaw::Printed => c.push_str(
                "  (then λv re-integrated with the printed law: deg_host::paper::printed)",
            ),
            EvolutionLaw::Linear => c.push_str(
                "  (then λv re-integrated with the linear law: deg_host::paper::printed)",
            ),
        }
        c
    }
}

/// "reference, rtol 1e-10" or "core f64, 200 steps/cycle".
pub fn engine_label(engine: Engine, steps_per_cycle: u32, rtol: f64) -> String {
    match engine {
        Engine::Reference => format!("reference, rtol {rtol:e}"),
        Engine::Core => format!("core f64, {steps_per_cycle} steps/cycle"),
    }
}

/// "shockley" or "no-reverse".
pub fn diode_name(d: DiodeLaw) -> &'static str {
    match d {
        DiodeLaw::Shockley => "shockley",
        DiodeLaw::NoReverse => "no-reverse",
    }
}

/// "HYP", "VC", "VE".
pub fn model_name(m: PaperModel) -> &'static str {
    match m {
        PaperModel::Hyp => "HYP",
        PaperModel::Vc => "VC",
        PaperModel::Ve => "VE",
    }
}

/// 200 → "200", 200.5 → "200.5", 200.0928505 → "200.0929".
pub fn fmt_time(t: f64) -> String {
    deg_sim::number::trimmed(t, 4)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_starts_at_a_minimum_of_lambda() {
        let case = |f| PaperCase {
            frequency_hz: f,
            ..PaperCase::table(PaperModel::Vc)
        };
        for f in [0.1, 1.0, 10.0] {
            assert_eq!(case(f).window_start(), 200.0);
        }
        let c = case(2.154);
        let t = c.window_start();
        assert!((200.0..200.0 + 1.0 / 2.154).contains(&t));
        assert!(((t * 2.154).round() - t * 2.154).abs() < 1e-9);
        assert_eq!(
            c.reading(),
            "no-reverse diode, window [200.0929, 200.5571] s"
        );
    }
}
