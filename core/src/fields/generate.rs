//! The macro that generates the registry from its rows: the [`ParamField`](crate::ParamField)
//! enum, the [`PARAMS`](crate::PARAMS) table and the accessors of [`Params`](crate::Params).

macro_rules! fields {
    (
        reals {$(
            $rv:ident {
                name: $rn:literal, key: $rk:literal, flag: $rf:literal, group: $rg:literal,
                symbol: $rs:literal, unit: $ru:literal, doc: $rd:literal,
                default: [$($rdef:expr),+], range: $rr:expr, shape: $rsh:expr,
                get: |$gp:pat_param, $gi:pat_param| $get:expr,
                set: |$sp:pat_param, $si:pat_param, $sval:pat_param| $set:expr $(,)?
            }
        )*}
        choices {$(
            $cv:ident: $cty:ty {
                name: $cn:literal, key: $ck:literal, flag: $cf:literal, group: $cg:literal,
                doc: $cd:literal, default: $cdef:literal,
                get: |$cgp:pat_param| $cget:expr,
                set: |$csp:pat_param, $cval:pat_param| $cset:expr $(,)?
            }
        )*}
        initial {$( $iv:ident = $in:literal: $id:literal ),* $(,)?}
    ) => {
        /// Every field the model validates: one variant per parameter of [`Params`], per choice,
        /// per part of the initial state and per controller setting. Carried in [`crate::ParamError`].
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum ParamField {
            $( #[doc = $rd] $rv, )*
            $( #[doc = $cd] $cv, )*
            $( #[doc = $id] $iv, )*
        }

        impl ParamField {
            /// Every variant, in declaration order.
            pub const ALL: &'static [ParamField] = &[
                $(ParamField::$rv,)* $(ParamField::$cv,)* $(ParamField::$iv,)*
            ];

            /// The dotted path of the field (`circuit.rext_ohm`, `material.branches[].beta`,
            /// `initial.stretch`), as error messages print it.
            pub const fn name(self) -> &'static str {
                match self {
                    $( ParamField::$rv => $rn, )*
                    $( ParamField::$cv => $cn, )*
                    $( ParamField::$iv => $in, )*
                }
            }

            /// The valid range of a real field (what [`Params::validate`] enforces); `None`
            /// for a choice or the initial state. Needs no table, so a firmware that validates
            /// does not link the docs of [`PARAMS`].
            pub const fn range(self) -> Option<Range> {
                match self {
                    $( ParamField::$rv => Some($rr), )*
                    _ => None,
                }
            }

            /// How many values a real field holds; `None` for a choice or the initial state.
            pub const fn shape(self) -> Option<Shape> {
                match self {
                    $( ParamField::$rv => Some($rsh), )*
                    _ => None,
                }
            }

            /// Its row of [`PARAMS`]; `None` for the initial state (not a setting).
            pub fn param(self) -> Option<&'static Param<ParamField>> {
                PARAMS.iter().find(|p| p.field == self)
            }
        }

        /// The registry of the model's settings, in the order of [`ParamField`].
        pub static PARAMS: &[Param<ParamField>] = &[
            $( Param {
                field: ParamField::$rv, name: $rn, key: $rk, flag: $rf, group: $rg,
                symbol: $rs, unit: $ru, doc: $rd,
                kind: Kind::Real { default: &[$($rdef),+], range: $rr, shape: $rsh },
            }, )*
            $( Param {
                field: ParamField::$cv, name: $cn, key: $ck, flag: $cf, group: $cg,
                symbol: "", unit: "", doc: $cd,
                kind: Kind::Choice {
                    default: $cdef,
                    names: <$cty as Choice>::NAMES,
                    helps: <$cty as Choice>::HELPS,
                },
            }, )*
        ];

        impl<T: Real, const N: usize> Params<T, N> {
            /// Checks every real field against its row's range, rows in registry order and
            /// elements in index order; the error names the first invalid one. One check per
            /// row, each reading its field directly: with parameters known when the firmware
            /// is built, every check folds away, where a loop over [`ParamField::ALL`]
            /// dispatching on the field kept all of them (and the names) in the image.
            #[inline]
            pub(crate) fn check_reals(&self) -> Result<(), crate::ParamError> {
                $( {
                    let get = |$gp: &Self, $gi: usize| -> Option<T> { $get };
                    crate::error::check_row(ParamField::$rv, $rsh, N, &$rr, |i| get(self, i))?;
                } )*
                Ok(())
            }

            /// The value of a real field (element `index` of a list or branch field; 0 for a
            /// scalar); `None` for a choice, a missing element, or an electrostrictive
            /// coefficient of a constant permittivity (and the reverse).
            pub fn real(&self, field: ParamField, index: usize) -> Option<T> {
                match field {
                    $( ParamField::$rv => {
                        let get = |$gp: &Self, $gi: usize| -> Option<T> { $get };
                        get(self, index)
                    } )*
                    _ => None,
                }
            }

            /// Sets a real field (element `index`, as for [`Params::real`]). Setting ε_r makes the
            /// permittivity constant; setting A or an α of a constant permittivity starts from
            /// the paper's quasi-static fit. Nothing is checked: see [`Params::validate`].
            ///
            /// # Errors
            /// [`AccessError::WrongKind`] for a choice, [`AccessError::NoIndex`] for an element
            /// the model does not have.
            pub fn set_real(&mut self, field: ParamField, index: usize, value: T) -> Result<(), AccessError> {
                match field {
                    $( ParamField::$rv => {
                        let set = |$sp: &mut Self, $si: usize, $sval: T| -> Option<()> {
                            $set;
                            Some(())
                        };
                        set(self, index, value).ok_or(AccessError::NoIndex)
                    } )*
                    _ => Err(AccessError::WrongKind),
                }
            }

            /// The name of a choice's value (`"uniaxial"`); `None` for a real field, and for a
            /// choice the parameters do not determine (the base model; the permittivity law
            /// when the coefficients are none of the paper's).
            pub fn choice(&self, field: ParamField) -> Option<&'static str> {
                match field {
                    $( ParamField::$cv => {
                        let get = |$cgp: &Self| -> Option<$cty> { $cget };
                        get(self).map(Choice::name)
                    } )*
                    _ => None,
                }
            }

            /// Sets a choice by name (a permittivity law replaces the permittivity by the
            /// paper's fit of that name).
            ///
            /// # Errors
            /// [`AccessError::UnknownChoice`] for a name that is none of the choice's,
            /// [`AccessError::WrongKind`] for a real field, [`AccessError::NotAField`] for the
            /// base model (pick it with [`Params::paper_hyp`] and friends).
            pub fn set_choice(&mut self, field: ParamField, name: &str) -> Result<(), AccessError> {
                match field {
                    $( ParamField::$cv => {
                        let value = <$cty as Choice>::from_name(name).ok_or(
                            AccessError::UnknownChoice(UnknownChoice {
                                expected: <$cty as Choice>::NAMES,
                            }),
                        )?;
                        #[allow(unreachable_code)]
                        let set = |$csp: &mut Self, $cval: $cty| -> Result<(), AccessError> {
                            $cset;
                            Ok(())
                        };
                        set(self, value)
                    } )*
                    _ => Err(AccessError::WrongKind),
                }
            }
        }
    };
}
