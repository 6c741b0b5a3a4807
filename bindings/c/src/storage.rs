//! The model in storage the caller provides: what `deg_init` writes there, and the checks
//! every call makes on the pointer before it touches it (NULL, alignment, a tag saying that
//! `deg_init` wrote this storage and for which precision).

use crate::params;
use crate::types::{DegError, DegParams};
use core::ffi::c_void;
use core::mem::{align_of, size_of};
use deg_core::{Generator, ParamError, Real};

/// Bytes of a bad field's name kept, NUL included (longer names are cut).
const FIELD_CAPACITY: usize = 48;

/// Why `deg_init` built no model: the first bad field, NUL-terminated, and its value.
#[derive(Clone, Copy)]
pub(crate) struct Failure {
    pub(crate) field: [u8; FIELD_CAPACITY],
    pub(crate) value: f64,
}

impl Failure {
    fn named(name: &str, value: f64) -> Self {
        let mut field = [0u8; FIELD_CAPACITY];
        for (dst, src) in field[..FIELD_CAPACITY - 1].iter_mut().zip(name.bytes()) {
            *dst = src;
        }
        Failure { field, value }
    }
}

impl From<ParamError> for Failure {
    fn from(e: ParamError) -> Self {
        Failure::named(e.name(), e.value)
    }
}

/// What a storage holds after `deg_init`.
pub(crate) enum Model<T: Real> {
    /// The parameters were rejected.
    Failed(Failure),
    /// No Maxwell branch (HYP).
    Elastic(Generator<T, 0>),
    /// One Maxwell branch (VC, VE).
    Viscous(Generator<T, 1>),
}

/// The storage's layout: the tag first, at offset 0, so that it can be checked before the
/// model is read.
#[repr(C)]
pub(crate) struct Stored<T: Real> {
    tag: u32,
    pub(crate) model: Model<T>,
}

/// Precisions a storage can hold, with the tag that marks each.
pub(crate) trait Precision: Real {
    /// Written by `deg_init` at the storage's start ("deg" and the byte width).
    const TAG: u32;
}

impl Precision for f32 {
    const TAG: u32 = 0x6465_6704;
}

impl Precision for f64 {
    const TAG: u32 = 0x6465_6708;
}

/// 64-bit words of `deg_generator_t` (f32 models): 1.25 KiB, enough on every target the crate
/// is built for (checked below at compile time).
pub const DEG_GENERATOR_WORDS: usize = 160;
/// 64-bit words of `deg_generator_f64_t` (f64 models): 2.5 KiB.
pub const DEG_GENERATOR_F64_WORDS: usize = 320;

const _: () = assert!(size_of::<Stored<f32>>() <= DEG_GENERATOR_WORDS * 8);
const _: () = assert!(size_of::<Stored<f64>>() <= DEG_GENERATOR_F64_WORDS * 8);
const _: () = assert!(align_of::<Stored<f32>>() <= align_of::<u64>());
const _: () = assert!(align_of::<Stored<f64>>() <= align_of::<u64>());

/// Storage for an f32 model, for a static or a stack variable: `deg_init(&g, sizeof g, &p)`.
/// Opaque: read it only through the functions.
#[repr(C)]
pub struct DegGenerator {
    opaque: [u64; DEG_GENERATOR_WORDS],
}

/// Storage for an f64 model (hosts): `deg_init_f64(&g, sizeof g, &p)`.
#[repr(C)]
pub struct DegGeneratorF64 {
    opaque: [u64; DEG_GENERATOR_F64_WORDS],
}

/// `true` when `p` is not NULL and aligned for `U`.
fn usable<U>(p: *const U) -> Result<(), DegError> {
    if p.is_null() {
        Err(DegError::DEG_ERROR_NULL_POINTER)
    } else if !(p as usize).is_multiple_of(align_of::<U>()) {
        Err(DegError::DEG_ERROR_MISALIGNED)
    } else {
        Ok(())
    }
}

/// Checks a pointer the caller passes in (NULL, alignment) and borrows it.
///
/// # Safety
/// When not NULL and aligned, `p` must point to a valid `U` for the returned lifetime.
pub(crate) unsafe fn input<'a, U>(p: *const U) -> Result<&'a U, DegError> {
    usable(p)?;
    // SAFETY: not NULL, aligned; validity is the caller's contract.
    Ok(unsafe { &*p })
}

/// Checks an output pointer (NULL, alignment) and borrows it mutably.
///
/// # Safety
/// When not NULL and aligned, `p` must point to writable memory for a `U`.
pub(crate) unsafe fn output<'a, U>(p: *mut U) -> Result<&'a mut U, DegError> {
    usable(p)?;
    // SAFETY: as for `input`; every `U` here is plain data, any bits valid.
    Ok(unsafe { &mut *p })
}

/// Builds the model `p` describes in `storage` (checked for NULL, alignment and size).
///
/// # Safety
/// `storage` must point to `size` writable bytes, `p` to a `deg_params_t`.
pub(crate) unsafe fn init<T: Precision>(
    storage: *mut c_void,
    size: usize,
    p: *const DegParams,
) -> DegError {
    let slot = storage as *mut Stored<T>;
    if let Err(e) = usable(slot) {
        return e;
    }
    if size < size_of::<Stored<T>>() {
        return DegError::DEG_ERROR_STORAGE_TOO_SMALL;
    }
    // SAFETY: checked above; `p`'s validity is the caller's contract.
    let p = match unsafe { input(p) } {
        Ok(p) => p,
        Err(e) => return e,
    };
    let (model, status) = match build::<T>(p) {
        Ok(model) => (model, DegError::DEG_OK),
        Err(failure) => (
            Model::Failed(failure),
            DegError::DEG_ERROR_INVALID_PARAMETER,
        ),
    };
    // SAFETY: `slot` is aligned and has room for a `Stored<T>` (checked above).
    unsafe { slot.write(Stored { tag: T::TAG, model }) };
    status
}

fn build<T: Precision>(p: &DegParams) -> Result<Model<T>, Failure> {
    match p.branch_count {
        0 => {
            let (params, initial) = params::to_core::<T, 0>(p)?;
            Ok(Model::Elastic(Generator::new(params, initial)?))
        }
        1 => {
            let (params, initial) = params::to_core::<T, 1>(p)?;
            Ok(Model::Viscous(Generator::new(params, initial)?))
        }
        // Not a field of the core's parameters: the count is part of the model's type.
        n => Err(Failure::named("material.branch_count", n as f64)),
    }
}

/// The storage's contents, whatever `deg_init` left there (a model or its failure).
///
/// # Safety
/// `g`, when not NULL and aligned, must point to storage of at least `deg_generator_size()`
/// bytes (of the precision `T`).
pub(crate) unsafe fn stored<'a, T: Precision>(g: *const c_void) -> Result<&'a Model<T>, DegError> {
    let slot = g as *const Stored<T>;
    usable(slot)?;
    // SAFETY: aligned and large enough by the caller's contract; the tag is read first and
    // volatile, so storage that `deg_init` never wrote is reported, not interpreted.
    let tag = unsafe { core::ptr::read_volatile(slot as *const u32) };
    if tag != T::TAG {
        return Err(DegError::DEG_ERROR_NOT_INITIALISED);
    }
    // SAFETY: the tag says `deg_init` wrote a `Stored<T>` here.
    Ok(unsafe { &(*slot).model })
}

/// Like [`stored`], mutably.
///
/// # Safety
/// As for [`stored`], and the storage must not be used concurrently.
pub(crate) unsafe fn stored_mut<'a, T: Precision>(
    g: *mut c_void,
) -> Result<&'a mut Model<T>, DegError> {
    // SAFETY: the same checks as `stored`.
    unsafe { stored::<T>(g)? };
    // SAFETY: checked by `stored`; exclusive by the caller's contract.
    Ok(unsafe { &mut (*(g as *mut Stored<T>)).model })
}

/// Bytes a model of precision `T` needs.
pub(crate) fn size<T: Precision>() -> usize {
    size_of::<Stored<T>>()
}

/// Alignment a model of precision `T` needs.
pub(crate) fn align<T: Precision>() -> usize {
    align_of::<Stored<T>>()
}
