//! Sample statistics of Appendix B: means, standard deviations and the significance degree of
//! a difference of means by eq. 41 and the normal distribution.

/// Reads back a statistic that serde_json wrote: it writes NaN (the statistic of no samples)
/// as null, which is read as NaN again.
pub fn nan_if_null<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(<Option<f64> as serde::Deserialize>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// The sample mean (NaN for no samples).
pub fn mean(xs: &[f64]) -> f64 {
    if xs.is_empty() {
        return f64::NAN;
    }
    xs.iter().sum::<f64>() / xs.len() as f64
}

/// The sample standard deviation σ with divisor n, as eq. 41 uses it: eq. 41 divides σ² by
/// n − 1 itself, which makes σ²/(n − 1) the unbiased variance of the mean.
pub fn std_dev(xs: &[f64]) -> f64 {
    if xs.is_empty() {
        return f64::NAN;
    }
    let m = mean(xs);
    (xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / xs.len() as f64).sqrt()
}

/// The sample median (NaN for no samples).
pub fn median(xs: &[f64]) -> f64 {
    if xs.is_empty() {
        return f64::NAN;
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The `q`-quantile (0 ≤ q ≤ 1) by linear interpolation between order statistics
/// (type 7: position q·(n − 1)); NaN for no samples. quantile(xs, 0.5) = median(xs).
pub fn quantile(xs: &[f64], q: f64) -> f64 {
    if xs.is_empty() {
        return f64::NAN;
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let pos = q.clamp(0.0, 1.0) * (v.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    v[lo] + (pos - lo as f64) * (v[hi] - v[lo])
}

/// Φ(x), the standard normal distribution function.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

/// eq. 41: u = (μ₁ − μ₂)·(σ₁²/(n₁−1) + σ₂²/(n₂−1))^(−1/2).
pub fn discriminant(m1: f64, s1: f64, n1: usize, m2: f64, s2: f64, n2: usize) -> f64 {
    let v = s1 * s1 / (n1 as f64 - 1.0) + s2 * s2 / (n2 as f64 - 1.0);
    if v == 0.0 {
        return if m1 == m2 {
            0.0
        } else {
            f64::INFINITY.copysign(m1 - m2)
        };
    }
    (m1 - m2) / v.sqrt()
}

/// Table 7's entry: the significance degree 1 − e of "μ₁ < μ₂", i.e. Φ(−u) with u of eq. 41
/// (below 0.5 when sample 1's mean is in fact the larger).
pub fn significance(m1: f64, s1: f64, n1: usize, m2: f64, s2: f64, n2: usize) -> f64 {
    normal_cdf(-discriminant(m1, s1, n1, m2, s2, n2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_cdf_known_values() {
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-15);
        assert!((normal_cdf(1.959963984540054) - 0.975).abs() < 1e-12);
        assert!((normal_cdf(-1.0) - 0.15865525393145707).abs() < 1e-12);
    }

    #[test]
    fn std_divides_by_n() {
        assert_eq!(std_dev(&[1.0, 3.0]), 1.0);
        assert_eq!(mean(&[1.0, 3.0]), 2.0);
        assert_eq!(median(&[5.0, 1.0, 3.0]), 3.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 10.0]), 3.5);
    }

    /// Eq. 41 applied to the paper's own Tables 3 and 6 (n = 20) gives its Table 7 within
    /// 0.2 points for these pairs (the paper read Φ from a printed table).
    #[test]
    fn paper_table7_follows_from_tables_3_and_6() {
        // (mean, std) of v45, v15, v55 from Tables 3 and 6; Table 7's entries.
        let v45 = (8473.0, 8655.0);
        let v15 = (10457.0, 5249.0);
        let v55 = (17907.0, 10948.0);
        for (a, b, paper) in [(v45, v15, 0.8023), (v45, v55, 0.9984), (v15, v55, 0.9962)] {
            let exact = significance(a.0, a.1, 20, b.0, b.1, 20);
            assert!((exact - paper).abs() < 0.002, "{exact} vs {paper}");
        }
        // A wrong reading (σ²/n instead of σ²/(n − 1)) misses by more.
        let a = (v45, v15);
        let wrong =
            normal_cdf((a.1.0 - a.0.0) / ((a.0.1 * a.0.1 + a.1.1 * a.1.1) / 20.0f64).sqrt());
        assert!((wrong - 0.8023).abs() > 0.002, "{wrong}");
    }
}
