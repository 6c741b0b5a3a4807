//! Everything that defines a model, validated when a [`crate::Generator`] is built.

use crate::breakdown::Breakdown;
use crate::circuit::{Circuit, DiodeLaw};
use crate::error::ParamError;
use crate::leakage::Leakage;
use crate::loading::Loading;
use crate::material::Material;
use crate::permittivity::Permittivity;
use crate::real::Real;

/// The membrane's reference dimensions: L0 × L0 × H0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry<T> {
    /// Side L0 in m (> 0; paper 100 mm).
    pub side_m: T,
    /// Thickness H0 in m (> 0; paper 1 mm).
    pub thickness_m: T,
}

impl<T: Real> Geometry<T> {
    /// L0 = 100 mm, H0 = 1 mm (paper section 5).
    pub fn paper() -> Self {
        Geometry {
            side_m: T::from_f64(0.1),
            thickness_m: T::from_f64(1.0e-3),
        }
    }
    /// Reference volume V0 = L0² H0 in m³.
    pub fn volume_m3(&self) -> T {
        self.side_m * self.side_m * self.thickness_m
    }
    /// The same dimensions in another precision (nearest values).
    pub fn cast<U: Real>(&self) -> Geometry<U> {
        Geometry {
            side_m: U::from_f64(self.side_m.to_f64()),
            thickness_m: U::from_f64(self.thickness_m.to_f64()),
        }
    }
}

crate::choice! {
    /// Which electrical stress enters S1 when the permittivity depends on the deformation.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum StressForm {
        /// ε(λ) substituted into the constant-ε formula: the paper's reading (default), which
        /// reproduces its VE rows but is not energy-consistent (docs/model.md §5).
        Substituted = "substituted",
        /// The derivative of the free energy, with the extra −½ I5 ∂ε/∂F term.
        Consistent = "consistent",
    }
}

crate::choice! {
    /// The paper's three constitutive models (paper section 5): which constructor builds the
    /// parameters ([`Params::paper_hyp`], [`Params::paper_vc`], [`Params::paper_ve`]).
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
    pub enum PaperModel {
        /// Hyperelastic (no Maxwell branch), ε_r = 6.4.
        Hyp = "hyp",
        /// Viscoelastic (one Maxwell branch), ε_r = 6.4.
        Vc = "vc",
        /// Viscoelastic with the electrostrictive ε_r(I1) (1e-3 Hz fit).
        Ve = "ve",
    }
}

/// Limits and thresholds for stepping. Inputs outside the limits are saturated and flagged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options<T> {
    /// Electrical stress form (see [`StressForm`]).
    pub stress_form: StressForm,
    /// True field above which [`crate::Flags::FIELD_HIGH`] is set, V/m (default 20 MV/m, where
    /// the paper's ohmic leakage stops holding).
    pub field_threshold_v_per_m: T,
    /// Hysteresis of the cycle detector, in stretch (default 0.01).
    pub cycle_hysteresis: T,
    /// Smallest accepted stretch (default 0.2).
    pub stretch_min: T,
    /// Largest accepted stretch (default 20).
    pub stretch_max: T,
    /// Largest accepted |battery voltage| in V (default 100 kV).
    pub battery_max_v: T,
    /// Largest accepted time step in s (default 1 s).
    pub dt_max_s: T,
    /// In-plane nominal stress below which [`crate::Flags::WRINKLING`] is set, Pa (default
    /// 0: a membrane without bending stiffness wrinkles as soon as a principal stress turns
    /// compressive, the criterion min(S1, S2) ≥ 0 of docs/model.md §7.4; a positive value asks for
    /// that much pre-tension margin).
    pub wrinkle_stress_pa: T,
    /// The film's breakdown strength E_B(λ, h) (default Huang et al.'s fit, docs/model.md §13).
    pub breakdown: Breakdown<T>,
    /// λ_R, the in-plane stretch at which the film ruptures (dimensionless, in (1, 1000];
    /// default 6, an assumed equibiaxial limit of VHB 4910, not from the paper: set it from the
    /// material's own test; docs/model.md §13).
    pub rupture_stretch: T,
    /// How the leakage Ri depends on the true field (default ohmic, the paper's; its threshold
    /// E_t is `field_threshold_v_per_m`; docs/model.md §13).
    pub leakage: Leakage<T>,
}

impl<T: Real> Options<T> {
    /// The same options in another precision (nearest values).
    pub fn cast<U: Real>(&self) -> Options<U> {
        let c = |x: T| U::from_f64(x.to_f64());
        Options {
            stress_form: self.stress_form,
            field_threshold_v_per_m: c(self.field_threshold_v_per_m),
            cycle_hysteresis: c(self.cycle_hysteresis),
            stretch_min: c(self.stretch_min),
            stretch_max: c(self.stretch_max),
            battery_max_v: c(self.battery_max_v),
            dt_max_s: c(self.dt_max_s),
            wrinkle_stress_pa: c(self.wrinkle_stress_pa),
            breakdown: self.breakdown.cast(),
            rupture_stretch: c(self.rupture_stretch),
            leakage: self.leakage.cast(),
        }
    }
}

impl<T: Real> Default for Options<T> {
    fn default() -> Self {
        Options {
            stress_form: StressForm::Substituted,
            field_threshold_v_per_m: T::from_f64(20.0e6),
            cycle_hysteresis: T::from_f64(0.01),
            stretch_min: T::from_f64(0.2),
            stretch_max: T::from_f64(20.0),
            battery_max_v: T::from_f64(100.0e3),
            dt_max_s: T::ONE,
            wrinkle_stress_pa: T::ZERO,
            breakdown: Breakdown::huang_vhb(),
            rupture_stretch: T::from_f64(6.0),
            leakage: Leakage::default(),
        }
    }
}

/// A complete model: geometry, material with `N` Maxwell branches, permittivity, loading,
/// circuit and stepping options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<T, const N: usize> {
    /// Reference dimensions.
    pub geometry: Geometry<T>,
    /// μ and the Maxwell branches.
    pub material: Material<T, N>,
    /// ε_r, constant or electrostrictive.
    pub permittivity: Permittivity<T>,
    /// Equibiaxial or uniaxial.
    pub loading: Loading,
    /// Rs, Ri, Rext and the diode.
    pub circuit: Circuit<T>,
    /// Limits, thresholds, stress form.
    pub options: Options<T>,
}

impl<T: Real> Params<T, 0> {
    /// Model HYP of the paper: hyperelastic, ε_r = 6.4, equibiaxial, Rext = 0.1 GΩ, Shockley diode.
    ///
    /// # Examples
    /// ```
    /// use deg_core::Params;
    ///
    /// let p = Params::<f64, 0>::paper_hyp();
    /// assert_eq!(p.material.shear_modulus_pa, 27_460.0);
    /// assert!(p.validate().is_ok());
    /// ```
    pub fn paper_hyp() -> Self {
        Self::paper_with(
            Material::paper_hyperelastic(),
            Permittivity::paper_constant(),
        )
    }
}

impl<T: Real> Params<T, 1> {
    /// Model VC of the paper: one Maxwell branch, ε_r = 6.4, equibiaxial, Rext = 0.1 GΩ.
    ///
    /// # Examples
    /// ```
    /// use deg_core::Params;
    ///
    /// let p = Params::<f32, 1>::paper_vc();
    /// let tau = p.material.branches[0].relaxation_time_s(p.material.shear_modulus_pa);
    /// assert!((tau - 45.0).abs() < 1.0); // τ = 2/(βμΓ̇) ≈ 45 s
    /// ```
    pub fn paper_vc() -> Self {
        Self::paper_with(
            Material::paper_viscoelastic(),
            Permittivity::paper_constant(),
        )
    }
    /// Model VE of the paper: one Maxwell branch, electrostrictive ε_r(I1) (1e-3 Hz fit).
    ///
    /// # Examples
    /// ```
    /// use deg_core::Params;
    ///
    /// let p = Params::<f64, 1>::paper_ve();
    /// assert!(p.permittivity.is_electrostrictive());
    /// // ε_r(I1) = A/(α0 + α1 atan(α2 + α3 (I1 − 3))), at the reference state I1 = 3:
    /// let expected = 4.67636 / (0.85362 - 0.18891 * 0.62074f64.atan());
    /// assert!((p.permittivity.relative(3.0) - expected).abs() < 1e-12);
    /// ```
    pub fn paper_ve() -> Self {
        Self::paper_with(
            Material::paper_viscoelastic(),
            Permittivity::paper_quasi_static(),
        )
    }
}

impl<T: Real, const N: usize> Params<T, N> {
    /// The paper's geometry and circuit with the given material and permittivity.
    pub fn paper_with(material: Material<T, N>, permittivity: Permittivity<T>) -> Self {
        Params {
            geometry: Geometry::paper(),
            material,
            permittivity,
            loading: Loading::Equibiaxial,
            circuit: Circuit::paper(DiodeLaw::Shockley),
            options: Options::default(),
        }
    }

    /// The same model with another loading mode.
    pub fn with_loading(mut self, loading: Loading) -> Self {
        self.loading = loading;
        self
    }
    /// The same model with another load resistance, Ω.
    pub fn with_rext(mut self, rext_ohm: T) -> Self {
        self.circuit.rext_ohm = rext_ohm;
        self
    }
    /// The same model with another diode law.
    pub fn with_diode_law(mut self, law: DiodeLaw) -> Self {
        self.circuit.diode.law = law;
        self
    }

    /// The same model in another precision `U` (each value rounded to the nearest).
    ///
    /// # Examples
    /// ```
    /// use deg_core::Params;
    ///
    /// let p32: Params<f32, 1> = Params::<f64, 1>::paper_ve().cast();
    /// assert_eq!(p32, Params::<f32, 1>::paper_ve());
    /// ```
    pub fn cast<U: Real>(&self) -> Params<U, N> {
        Params {
            geometry: self.geometry.cast(),
            material: self.material.cast(),
            permittivity: self.permittivity.cast(),
            loading: self.loading,
            circuit: self.circuit.cast(),
            options: self.options.cast(),
        }
    }

    /// Checks every field against its range in the registry ([`crate::ParamField::range`]), then the
    /// constraints between fields (the permittivity's denominator); the error names the first
    /// invalid one (fields in registry order, elements in index order).
    ///
    /// # Errors
    /// A [`ParamError`] naming the field, its element, the value and the range expected.
    ///
    /// # Examples
    /// ```
    /// use deg_core::{ParamField, Params};
    ///
    /// let mut p = Params::<f64, 1>::paper_vc();
    /// p.material.branches[0].beta = -1.0;
    /// let e = p.validate().unwrap_err();
    /// assert_eq!((e.field, e.index), (ParamField::BranchBeta, Some(0)));
    /// assert_eq!(e.name(), "material.branches[].beta");
    /// ```
    pub fn validate(&self) -> Result<(), ParamError> {
        self.check_reals()?;
        self.permittivity.check_denominator()
    }
}
