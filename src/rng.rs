//! Randomness (SPEC.md D14): one seeded, portable generator per run, never the OS's.

use rand::SeedableRng;

/// ChaCha with 8 rounds: portable and reproducible across platforms, bit for bit.
pub type Rng = rand_chacha::ChaCha8Rng;

/// The run's generator for `seed`.
pub fn seeded(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

/// A seed for sub-run `index` of a run seeded with `seed` (SplitMix64 of both), so that
/// parallel runs get independent streams whatever the number of threads.
pub fn derive_seed(seed: u64, index: u64) -> u64 {
    let mut z = seed
        ^ index
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add(0x632B_E59B_D9B4_E019);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
