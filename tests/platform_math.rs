//! What bit-identity rests on beyond the code (issue 25; docs/scale-out.md, "Same bits on
//! another machine"): the platform's `exp`, `sin`/`cos` and `atan2` (the libm: glibc's on
//! linux-gnu), which Rust's `f64` methods call. `sqrt` is IEEE 754's correctly rounded
//! square root (one instruction on x86_64 and aarch64), the same everywhere; `powi` is the
//! compiler's repeated multiplication, fixed by the build.
//!
//! Each function is evaluated on inputs that cover what the shipped models compute with
//! (exp: eq. 2's −k_att·d, eq. 39's −(k_ra·r_a + k_rb·r_b) and −k_rc·r_c, eq. 40's −k_rep·x,
//! the logistic and bipolar units' −β·μ; sin/cos/atan2: headings and the demo's robot), in
//! blocks, and the bits of each block's results are hashed and compared with those of the
//! platform that trained config/models/*.yaml (x86_64, glibc 2.36). A platform whose
//! functions round differently anywhere in those ranges fails here, naming the function and
//! the block, before the experiments' byte-for-byte checks fail with no reason.

use rand::RngExt;
use reflex_nav::rng::seeded;

/// Values per block.
const BLOCK: usize = 20_000;

/// FNV-1a over the bits of `values`.
fn fnv(values: impl Iterator<Item = f64>) -> u64 {
    values.fold(0xcbf2_9ce4_8422_2325, |h, v| {
        (h ^ v.to_bits()).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The block hashes of `f` over `blocks` blocks of inputs drawn by `input` (seeded).
fn hashes(
    seed: u64,
    blocks: usize,
    input: impl Fn(&mut reflex_nav::rng::Rng) -> (f64, f64),
    f: impl Fn(f64, f64) -> f64,
) -> Vec<u64> {
    let mut rng = seeded(seed);
    (0..blocks)
        .map(|_| {
            let xs: Vec<(f64, f64)> = (0..BLOCK).map(|_| input(&mut rng)).collect();
            fnv(xs.iter().map(|&(x, y)| f(x, y)))
        })
        .collect()
}

/// Fails naming the function and the first block whose bits differ.
fn check(name: &str, range: &str, got: &[u64], trained: &[u64]) {
    if let Some(i) = got.iter().zip(trained).position(|(a, b)| a != b) {
        panic!(
            "{name} on this platform gives other bits than on the one that trained the \
             shipped models (x86_64, glibc 2.36), in block {i} of {} ({BLOCK} inputs each, \
             {range}): the experiments and models will not reproduce byte for byte here \
             (docs/scale-out.md, \"Same bits on another machine\"). Hashes: {got:#x?}",
            got.len()
        );
    }
}

#[test]
fn exp_gives_the_bits_the_shipped_models_were_trained_with() {
    // Uniform on [−60, 1] (every exp argument of the encoding and the units is −(a ≥ 0)
    // times a constant, within rounding), then small arguments near 0 where the logistic's
    // terms live.
    let wide = hashes(25, 4, |r| (r.random_range(-60.0..1.0), 0.0), |x, _| x.exp());
    let small = hashes(
        26,
        2,
        |r| (r.random_range(-1e-3..1e-3), 0.0),
        |x, _| x.exp(),
    );
    check(
        "f64::exp",
        "x in [-60, 1) and [-1e-3, 1e-3)",
        &[wide, small].concat(),
        &EXP,
    );
}

#[test]
fn sin_cos_and_atan2_give_the_bits_the_shipped_models_were_trained_with() {
    let tau = std::f64::consts::TAU;
    let sc = hashes(
        27,
        2,
        |r| (r.random_range(-2.0 * tau..2.0 * tau), 0.0),
        |x, _| {
            let (s, c) = x.sin_cos();
            s + 2.0 * c
        },
    );
    check("f64::sin_cos", "x in [-4π, 4π)", &sc, &SIN_COS);
    let at = hashes(
        28,
        2,
        |r| (r.random_range(-12.0..12.0), r.random_range(-12.0..12.0)),
        |y, x| y.atan2(x),
    );
    check("f64::atan2", "y, x in [-12, 12)", &at, &ATAN2);
}

#[test]
fn sqrt_gives_the_bits_the_shipped_models_were_trained_with() {
    // IEEE 754 requires it correctly rounded, so no platform should fail this one.
    let sq = hashes(
        29,
        2,
        |r| (r.random_range(0.0..200.0), 0.0),
        |x, _| x.sqrt(),
    );
    check("f64::sqrt", "x in [0, 200)", &sq, &SQRT);
}

/// Recorded on the platform that trained the shipped models.
const EXP: [u64; 6] = [
    0x1e85d8733a08a3a9,
    0xcdca8b787fa37c80,
    0x4cbf79d59dcfc2ac,
    0xdeb49fc7f1eadf99,
    0x467b806f8e1f7a42,
    0x07ea06d13f34c7cd,
];
const SIN_COS: [u64; 2] = [0xc799fbefe7f8fa56, 0x87ed05f7510ae04f];
const ATAN2: [u64; 2] = [0xc88354ffa1ec46e7, 0xab2d2271b81a8691];
const SQRT: [u64; 2] = [0x79946638adc7a7ee, 0xb3653e3987563b31];
