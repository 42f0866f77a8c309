//! How the CLI writes a number: the text of Rust's `{:?}` for an f64 (the shortest decimal that
//! reads back to the same bits; plain decimals for 1e-4 ≤ |x| < 1e16, `d.ddde±n` outside),
//! produced by Żmij's digit generation (the zmij crate) into a reused buffer instead of
//! `format!`.
//!
//! Why not `format!("{x:?}")`: a batch row writes 11 numbers, and perf put the core formatter
//! (Grisu with its allocation per value) at a quarter of a cheap model's batch time. Why zmij and
//! not ryu (used before): 13.3 ns against 24.6 ns a value over 10⁶ random batch-like numbers
//! (1e-25 … 1e5), measured in one run; ryu's digit generation was then a sixth of an `auto`
//! batch's time. The text is the same byte for byte (tested over random bit patterns and every
//! decade's edges), so no output changes.

use std::fmt::Write;

/// Appends the `{:?}` text of `x` to `out`.
pub fn push_f64(out: &mut String, x: f64) {
    if !x.is_finite() || tie_possible(x) {
        let _ = write!(out, "{x:?}");
        return;
    }
    let mut buffer = zmij::Buffer::new();
    let text = buffer.format_finite(x);
    let (sign, body) = match text.strip_prefix('-') {
        Some(body) => ("-", body),
        None => ("", text),
    };
    // zmij writes 1e-5 ≤ |x| < 1e-4 as 0.0000ddd; `{:?}` turns exponential below 1e-4. The
    // prefix "0.0000" occurs for that decade only (the digits start with a non-zero one).
    // (zmij's `e+n` for |x| ≥ 1e16 never comes here: those take the core formatter below.)
    match body.strip_prefix("0.0000") {
        Some(digits) => {
            out.push_str(sign);
            out.push_str(&digits[..1]);
            if digits.len() > 1 {
                out.push('.');
                out.push_str(&digits[1..]);
            }
            out.push_str("e-5");
        }
        None => out.push_str(text),
    }
}

/// Whether the shortest digits of `x` may end in a tie, which `{:?}` rounds half up and ryu
/// half to even (1692942725546902.25: `…902.3` against `…902.2`, found by the proptest below;
/// kept for zmij, whose tie rule is not documented).
///
/// A tie at the 17th digit needs the exact value to have at most 18 significant digits. For
/// x = m·2^e with m odd and e < 0 those digits are m·5^(−e), which is below 1e18 only for
/// −e ≤ 25; e ≥ 0 is an integer. So a tie is only possible where x·2^25 is an integer, and
/// every |x| ≥ 2^28 is one (its last bit is worth at least 2^−24). Physical values in SI are
/// rarely either; those few take the core formatter. NaN and the infinities (never written by
/// the commands) also go there.
fn tie_possible(x: f64) -> bool {
    x.abs() >= 268_435_456.0 || (x * 33_554_432.0).fract() == 0.0
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
    use super::*;
    use proptest::prelude::*;

    fn pushed(x: f64) -> String {
        let mut s = String::new();
        push_f64(&mut s, x);
        s
    }

    #[test]
    fn every_decade_edge_reads_as_debug_does() {
        let mut values = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.072,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            f64::EPSILON,
            5e-324,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for e in -320..=308 {
            let p = 10f64.powi(e);
            for x in [
                p,
                p.next_up(),
                p.next_down(),
                1.5 * p,
                9.999_999_999_999_999 * p,
            ] {
                values.push(x);
                values.push(-x);
            }
        }
        for x in values {
            assert_eq!(pushed(x), format!("{x:?}"), "{:016x}", x.to_bits());
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(50_000))]
        #[test]
        fn random_bit_patterns_read_as_debug_does(bits in any::<u64>()) {
            let x = f64::from_bits(bits);
            prop_assert_eq!(pushed(x), format!("{:?}", x));
        }

        #[test]
        fn numbers_with_few_fraction_bits_read_as_debug_does(m in 0u64..(1 << 53), shift in 0i32..40) {
            let x = m as f64 / 2f64.powi(shift);
            prop_assert_eq!(pushed(x), format!("{:?}", x));
        }

        #[test]
        fn numbers_of_a_batch_read_as_debug_does(m in 1.0f64..10.0, e in -20i32..4) {
            let x = m * 10f64.powi(e);
            prop_assert_eq!(pushed(x), format!("{:?}", x));
        }
    }
}
