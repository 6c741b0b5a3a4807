//! The load resistance as a setting between steps: a switched converter's effective load.

use super::Generator;
use crate::error::{check, ParamError};
use crate::real::Real;
use crate::registry::ParamField;

impl<T: Real, const N: usize> Generator<T, N> {
    /// Sets the load resistance Rext (Ω) for the following steps: the node equation's
    /// load conductance 1/Rext (docs/model.md §4) is the only constant that depends on it, so
    /// the step's cost is unchanged. A switched converter that draws the membrane's charge at
    /// a different rate sets its effective resistance here; the energy into the load and the
    /// cycle accounting follow from the step as before.
    ///
    /// # Errors
    /// A [`ParamError`] naming `circuit.rext_ohm` when `rext_ohm` is outside the registry's
    /// range (as [`Generator::new`] checks it); the model is then unchanged.
    ///
    /// ```
    /// use deg_core::{Generator, InitialState, ParamField, Params};
    /// let mut g = Generator::new(Params::<f64, 1>::paper_ve(), InitialState::relaxed(2.5))?;
    /// g.set_load(20e6)?;
    /// assert_eq!(g.params().circuit.rext_ohm, 20e6);
    /// assert_eq!(g.set_load(-1.0).unwrap_err().field, ParamField::CircuitRext);
    /// # Ok::<(), deg_core::ParamError>(())
    /// ```
    pub fn set_load(&mut self, rext_ohm: T) -> Result<(), ParamError> {
        if let Some(range) = ParamField::CircuitRext.range() {
            check(ParamField::CircuitRext, None, rext_ohm, &range)?;
        }
        self.params.circuit.rext_ohm = rext_ohm;
        self.derived.inv_rext = T::ONE / rext_ohm;
        Ok(())
    }
}
