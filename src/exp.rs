//! e^x for the networks and the encoding (eqs. 2, 10, 15, 39, 40): the C library's own
//! exponential, called without glibc's errno wrapper where that is possible.
//!
//! On glibc, the `exp` that `f64::exp` calls is `math/w_exp_template.c`:
//! `ret = __ieee754_exp (x); if ((!isfinite (ret) || ret == 0) && isfinite (x)) errno =
//! ERANGE; return ret;`. The routine it wraps is also exported as `__exp_finite`
//! (`libm_alias_finite (__ieee754_exp, __exp)`, version GLIBC_2.15, kept for binaries linked
//! against it), and resolves through the same ifunc to the same implementation. So
//! [`exp`] returns the same double as `f64::exp` for every input, bit for bit (NaN and
//! infinities included); only errno is left alone, which nothing here reads. The wrapper
//! cost about 16 instructions and a second indirect call per exponential, about 13 of them
//! per learning step: 8 % of a step's instructions (README, Performance). Where the symbol
//! is not there (another C library, or a glibc without it) [`exp`] is `f64::exp`.

use std::sync::OnceLock;

/// `double __exp_finite (double)` (glibc's math-finite.h).
type ExpFn = unsafe extern "C" fn(f64) -> f64;

static CORE: OnceLock<Option<ExpFn>> = OnceLock::new();

/// e^x, the same double as `x.exp()` (see the module documentation).
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    let core = match CORE.get() {
        Some(c) => *c,
        None => first_lookup(),
    };
    match core {
        // SAFETY: `f` is glibc's `__exp_finite`, found by name and version in the loaded
        // libm (see `lookup`), whose C signature is `double (double)` — exactly `ExpFn` under
        // the C ABI. It has no preconditions (every double, NaN and infinities included, is
        // a valid argument), reads and writes no memory and keeps no state, so calling it
        // from any thread at any time is sound.
        Some(f) => unsafe { f(x) },
        None => x.exp(),
    }
}

/// The first call's look-up, out of the callers' way.
#[cold]
#[inline(never)]
fn first_lookup() -> Option<ExpFn> {
    *CORE.get_or_init(lookup)
}

/// True when [`exp`] calls glibc's core routine directly (for tests and reports).
pub fn uses_core_routine() -> bool {
    CORE.get_or_init(lookup).is_some()
}

#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn lookup() -> Option<ExpFn> {
    // SAFETY: `dlvsym` with RTLD_DEFAULT and two NUL-terminated C strings only searches the
    // symbol tables of the objects already loaded (libm is: `f64::exp` links it); it
    // returns null when the symbol or that version is absent, which is handled. An IFUNC
    // symbol is returned resolved, as the dynamic linker would bind it.
    let p = unsafe {
        libc::dlvsym(
            libc::RTLD_DEFAULT,
            c"__exp_finite".as_ptr(),
            c"GLIBC_2.15".as_ptr(),
        )
    };
    if p.is_null() {
        return None;
    }
    // SAFETY: `p` is the non-null address of the function `double __exp_finite (double)`;
    // a data pointer to a function in a loaded shared object converts to a function
    // pointer of its type on every platform glibc runs on (POSIX requires it for dlsym).
    Some(unsafe { std::mem::transmute::<*mut libc::c_void, ExpFn>(p) })
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn lookup() -> Option<ExpFn> {
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_bits_as_f64_exp_everywhere() {
        #[cfg(all(target_os = "linux", target_env = "gnu"))]
        assert!(uses_core_routine(), "glibc's __exp_finite was not found");
        let special = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            709.78,
            709.79,
            -708.4,
            -745.1,
            -745.2,
            1e-300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MAX,
            f64::MIN,
        ];
        for x in special {
            assert_eq!(exp(x).to_bits(), x.exp().to_bits(), "{x:e}");
        }
        // A sweep of the ranges the encoding and the networks use, and a bit-pattern walk
        // over all exponents.
        let mut x = -60.0;
        while x < 60.0 {
            assert_eq!(exp(x).to_bits(), x.exp().to_bits(), "{x:e}");
            x += 0.000_37;
        }
        let mut bits: u64 = 0x0123_4567_89ab_cdef;
        for _ in 0..200_000 {
            bits = bits.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            let x = f64::from_bits(bits);
            assert_eq!(exp(x).to_bits(), x.exp().to_bits(), "{x:e}");
        }
    }
}
