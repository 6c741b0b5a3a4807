//! Flash the model takes in an image.

use std::fs;
use std::path::Path;

use crate::firmware::{build_firmware, image};

/// Flash the model may take in the image, bytes: the measured 14 988 B (validation as one
/// check per registry row, which folds away for parameters known at build time) plus 3 %.
const FLASH_BUDGET: usize = 15_438;

/// The flash target for the model, bytes.
const FLASH_TARGET: usize = 16 * 1024;

/// Flash an image occupies: the sizes of its sections that are stored in flash, i.e. allocated
/// and with contents (`.vector_table`, `.text`, `.rodata`, and `.data`'s load image; not
/// `.bss`/`.uninit`, nor the debug sections). Same figure as the sum of those rows of
/// `llvm-size -A`.
pub(crate) fn flash_bytes(elf: &Path) -> usize {
    let bytes = fs::read(elf).unwrap_or_else(|e| panic!("read {}: {e}", elf.display()));
    assert_eq!(
        &bytes[..4],
        b"\x7fELF",
        "{} is not an ELF file",
        elf.display()
    );
    assert_eq!(bytes[4], 1, "expected a 32-bit ELF");
    assert_eq!(bytes[5], 1, "expected a little-endian ELF");
    let u16_at = |o: usize| u16::from_le_bytes([bytes[o], bytes[o + 1]]) as usize;
    let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().unwrap()) as usize;
    let (shoff, shentsize, shnum) = (u32_at(0x20), u16_at(0x2e), u16_at(0x30));
    const SHF_ALLOC: usize = 0x2;
    const SHT_NOBITS: usize = 8;
    (0..shnum)
        .map(|i| shoff + i * shentsize)
        .filter(|&h| u32_at(h + 8) & SHF_ALLOC != 0 && u32_at(h + 4) != SHT_NOBITS)
        .map(|h| u32_at(h + 20))
        .sum()
}

/// The core's flash is measured by difference, since with LTO the model is inlined into the
/// firmware's `main` and no symbol sizes can be attributed to deg-core:
/// - `paper`: the paper's case (drive, model, hash, output);
/// - `drive`: the same program with the model taken out (drive, hash and output kept);
/// - `baseline`: the same output with no deg-core at all.
///
/// flash(model) = flash(paper) − flash(drive) is what the model (Generator::new and step,
/// cycle detector, energy windows, and the libm and compiler-builtins routines they pull in)
/// adds to a firmware; flash(drive) − flash(baseline) is the paper's excitation `PaperDrive`
/// (its cosf works in soft-float f64) and the output hash, which a board's firmware does not
/// need. The budget applies to the model. For comparison the `control` image (the docs'
/// control loop, which prints less than `baseline`) is printed too: how much the model takes
/// depends a little on how LTO inlines it into its caller.
#[test]
#[ignore = "needs QEMU and the thumbv7em target: run scripts/mcu-check"]
fn core_flash_within_budget() {
    build_firmware();
    let paper = flash_bytes(&image("paper"));
    let drive = flash_bytes(&image("drive"));
    let baseline = flash_bytes(&image("baseline"));
    let control = flash_bytes(&image("control"));
    let model = paper - drive;
    println!(
        "MCU flash: paper image {paper} B, drive image {drive} B, baseline image {baseline} B; \
         model {model} B (budget {FLASH_BUDGET} B), drive and hash {} B, all of deg-core {} B; \
         control-loop image {control} B ({} B over baseline)",
        drive - baseline,
        paper - baseline,
        control.saturating_sub(baseline)
    );
    let met = if model <= FLASH_TARGET {
        "met"
    } else {
        "NOT met"
    };
    println!("MCU target: model flash <= {FLASH_TARGET} B: {met} ({model} B)");
    assert!(
        model <= FLASH_BUDGET,
        "the model takes {model} B of flash, over {FLASH_BUDGET} B"
    );
}
