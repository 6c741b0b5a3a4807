//! Energy counters (docs/model.md §6), in J (SI). Divide by V0 and 1e3 for the paper's kJ/m³.

use crate::compensated::Compensated;
use crate::real::Real;

/// Energies over a window, each in J.
///
/// Signs: all are ≥ 0 in normal operation except `e_c` and `w_mech`, which are net flows.
/// Balance (exact for the continuous model, to rounding for the discrete one):
/// `delta_e() == e_c − d_diode − d_rs − d_ri`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energies<T> {
    /// Energy from the battery, E_in = ∫ i_D φo dt.
    pub e_in: T,
    /// Energy into the load, E_out = ∫ v_N²/Rext dt.
    pub e_out: T,
    /// Energy the membrane delivers to the circuit, E_C = −∫ φC dQ/dt dt.
    pub e_c: T,
    /// Diode dissipation, D_D = ∫ i_D φD dt.
    pub d_diode: T,
    /// Electrode resistance dissipation, D_Rs = ∫ i_Rs² Rs dt.
    pub d_rs: T,
    /// Leakage dissipation, D_Ri = ∫ φC²/Ri dt.
    pub d_ri: T,
    /// Viscous dissipation, D_v = V0 ∫ Σ −∂W/∂λv λ̇v dt.
    pub d_viscous: T,
    /// Mechanical work done on the membrane, W_mech = m V0 ∫ S1 λ̇ dt (m = 2 equibiaxial, 1 uniaxial).
    pub w_mech: T,
}

impl<T: Real> Energies<T> {
    /// Net electrical energy harvested, ΔE = E_out − E_in, in J.
    #[inline]
    pub fn delta_e(&self) -> T {
        self.e_out - self.e_in
    }

    /// Efficiency η = ΔE / (E_in + W_mech) (paper eq. efficiency), a fraction; 0 when the
    /// denominator is 0.
    #[inline]
    pub fn eta(&self) -> T {
        let invested = self.e_in + self.w_mech;
        if invested != T::ZERO {
            self.delta_e() / invested
        } else {
            T::ZERO
        }
    }

    /// The residual of the circuit balance, ΔE − (E_C − D_D − D_Rs − D_Ri), in J.
    #[inline]
    pub fn circuit_imbalance(&self) -> T {
        self.delta_e() - (self.e_c - self.d_diode - self.d_rs - self.d_ri)
    }

    /// Adds `d` field by field (plain sums; the cycle sums are compensated).
    #[inline]
    pub fn accumulate(&mut self, d: &Energies<T>) {
        self.e_in += d.e_in;
        self.e_out += d.e_out;
        self.e_c += d.e_c;
        self.d_diode += d.d_diode;
        self.d_rs += d.d_rs;
        self.d_ri += d.d_ri;
        self.d_viscous += d.d_viscous;
        self.w_mech += d.w_mech;
    }

    /// Every field widened to f64 (exact).
    pub fn to_f64(&self) -> Energies<f64> {
        Energies {
            e_in: self.e_in.to_f64(),
            e_out: self.e_out.to_f64(),
            e_c: self.e_c.to_f64(),
            d_diode: self.d_diode.to_f64(),
            d_rs: self.d_rs.to_f64(),
            d_ri: self.d_ri.to_f64(),
            d_viscous: self.d_viscous.to_f64(),
            w_mech: self.w_mech.to_f64(),
        }
    }

    /// Every field scaled by `factor` (e.g. 1e-3/V0 for kJ/m³).
    pub fn scaled(&self, factor: T) -> Self {
        Energies {
            e_in: self.e_in * factor,
            e_out: self.e_out * factor,
            e_c: self.e_c * factor,
            d_diode: self.d_diode * factor,
            d_rs: self.d_rs * factor,
            d_ri: self.d_ri * factor,
            d_viscous: self.d_viscous * factor,
            w_mech: self.w_mech * factor,
        }
    }
}

/// The factors that turn sums of unscaled step increments into energies in J.
///
/// A step's increments are kept unscaled (the trapezoidal rule's node sums): p0 + p1 in W for
/// each circuit power (p_C for E_C), Σ(F0 + F1)(λv1 − λv0) in J/m³ for D_v and (S0 + S1)(λ1 − λ0)
/// in Pa for W_mech. Their sums over a block of steps of one length h are scaled once per block
/// (docs/model.md §6): ½h for E_in, E_out, D_D, D_Rs, D_Ri, −½h for E_C, ½V0 for D_v and ½mV0 for
/// W_mech. The circuit balance closes to rounding as before, since every circuit term gets
/// the same factor.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyScales<T> {
    /// ½h, s.
    pub half_step_s: T,
    /// ½V0, m³.
    pub half_volume_m3: T,
    /// ½mV0, m³ (m = 2 equibiaxial, 1 uniaxial).
    pub half_mech_m3: T,
}

impl<T: Real> EnergyScales<T> {
    /// The energies in J of the unscaled sums `raw`.
    #[inline]
    pub fn apply(&self, raw: &Energies<T>) -> Energies<T> {
        let h = self.half_step_s;
        Energies {
            e_in: h * raw.e_in,
            e_out: h * raw.e_out,
            e_c: -h * raw.e_c,
            d_diode: h * raw.d_diode,
            d_rs: h * raw.d_rs,
            d_ri: h * raw.d_ri,
            d_viscous: self.half_volume_m3 * raw.d_viscous,
            w_mech: self.half_mech_m3 * raw.w_mech,
        }
    }
}

/// Compensated accumulators for each field of [`Energies`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyAccumulator<T> {
    e_in: Compensated<T>,
    e_out: Compensated<T>,
    e_c: Compensated<T>,
    d_diode: Compensated<T>,
    d_rs: Compensated<T>,
    d_ri: Compensated<T>,
    d_viscous: Compensated<T>,
    w_mech: Compensated<T>,
}

impl<T: Real> EnergyAccumulator<T> {
    /// All zero.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds one step's increments.
    #[inline]
    pub fn add(&mut self, d: &Energies<T>) {
        self.e_in.add(d.e_in);
        self.e_out.add(d.e_out);
        self.e_c.add(d.e_c);
        self.d_diode.add(d.d_diode);
        self.d_rs.add(d.d_rs);
        self.d_ri.add(d.d_ri);
        self.d_viscous.add(d.d_viscous);
        self.w_mech.add(d.w_mech);
    }

    /// Adds another accumulator.
    #[inline]
    pub fn merge(&mut self, o: &Self) {
        self.merge_signed(o, T::ONE);
    }

    /// Subtracts another accumulator.
    #[inline]
    pub fn merge_negated(&mut self, o: &Self) {
        self.merge_signed(o, -T::ONE);
    }

    /// Adds `sign` (±1) times another accumulator: the same operations as merging it or its
    /// negated copy (a product with ±1 is exact). Out of line: only boundaries and windows
    /// merge, and one copy of these 16 compensated adds is enough flash.
    #[inline(never)]
    fn merge_signed(&mut self, o: &Self, sign: T) {
        self.e_in.merge_signed(&o.e_in, sign);
        self.e_out.merge_signed(&o.e_out, sign);
        self.e_c.merge_signed(&o.e_c, sign);
        self.d_diode.merge_signed(&o.d_diode, sign);
        self.d_rs.merge_signed(&o.d_rs, sign);
        self.d_ri.merge_signed(&o.d_ri, sign);
        self.d_viscous.merge_signed(&o.d_viscous, sign);
        self.w_mech.merge_signed(&o.w_mech, sign);
    }

    /// The totals.
    pub fn value(&self) -> Energies<T> {
        Energies {
            e_in: self.e_in.value(),
            e_out: self.e_out.value(),
            e_c: self.e_c.value(),
            d_diode: self.d_diode.value(),
            d_rs: self.d_rs.value(),
            d_ri: self.d_ri.value(),
            d_viscous: self.d_viscous.value(),
            w_mech: self.w_mech.value(),
        }
    }
}
