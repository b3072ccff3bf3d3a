//! The text Rust's `{}` gives a double: the shortest digits that read back to it, in plain
//! decimal notation (`0.000001`, `100000000000000000000`, `-0`). Written from zmij's text, laid
//! out as `{}` lays it out: in half the time of `{}` for a double of 17 digits (38 ns against
//! 79 ns here), a little less for short decimals (33 ns, 35 ns) and for the largest and
//! smallest (99 ns, 127 ns); `{}` took a sixth of a run recording 10^6 outputs.
//!
//! Both find the shortest digits and, of those, the ones nearest the double. They differ only
//! when two are equally near, a tie, which zmij breaks to even and `{}` upwards: then the double
//! is written by `{}`. A tie needs an exact decimal value one digit longer than the shortest
//! digits and ending in 5, so it is recognized from the double's bits.

use std::fmt::Write;

/// Appends to `out` the text `format!("{v}")` gives.
pub(crate) fn push(out: &mut String, v: f64) {
    if !v.is_finite() {
        let _ = write!(out, "{v}");
        return;
    }
    let mut buffer = zmij::Buffer::new();
    // zmij writes `-`, then digits with a `.` (`1.0` for one), and `e` and a signed exponent
    // for large and small values (`1e+16`, `1e-7`).
    let text = buffer.format_finite(v);
    if exact_digits_ending_in_five(v).is_some_and(|exact| exact > significant_digits(text)) {
        let _ = write!(out, "{v}");
    } else if !text.as_bytes().contains(&b'e') {
        out.push_str(text.strip_suffix(".0").unwrap_or(text));
    } else {
        push_plain(out, text);
    }
}

/// The significant digits of zmij's text `text`, without leading or trailing zeros.
fn significant_digits(text: &str) -> usize {
    let mantissa = text.split('e').next().unwrap_or_default();
    let digits = mantissa.trim_start_matches(['-', '0', '.']).trim_end_matches(['0', '.']);
    digits.bytes().filter(u8::is_ascii_digit).count()
}

/// Appends to `out` zmij's text `text` of a large or small double (`1.2345e-7`, `1e+16`) in
/// plain decimal notation.
fn push_plain(out: &mut String, text: &str) {
    let (negative, text) = match text.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    let (mantissa, exponent) = text.split_once('e').unwrap_or((text, "0"));
    let exponent = exponent.parse::<i32>().unwrap_or(0);
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    // The digits without trailing zeros (zmij writes no leading ones in this form, and at most
    // 17), and where the decimal point falls among them; joined on the stack (a `format!`
    // took a third of the time these values take).
    let mut joined = [0u8; 32];
    let on_heap;
    let digits = match joined.get_mut(..whole.len() + fraction.len()) {
        Some(room) => {
            room[..whole.len()].copy_from_slice(whole.as_bytes());
            room[whole.len()..].copy_from_slice(fraction.as_bytes());
            std::str::from_utf8(room).unwrap_or_default()
        }
        None => {
            on_heap = format!("{whole}{fraction}");
            &on_heap
        }
    };
    let digits = digits.trim_end_matches('0');
    let point = whole.len() as i32 + exponent;
    if negative {
        out.push('-');
    }
    if point <= 0 {
        out.push_str("0.");
        push_zeros(out, point.unsigned_abs() as usize);
        out.push_str(digits);
    } else if point as usize >= digits.len() {
        out.push_str(digits);
        push_zeros(out, point as usize - digits.len());
    } else {
        out.push_str(&digits[..point as usize]);
        out.push('.');
        out.push_str(&digits[point as usize..]);
    }
}

/// Appends `n` zeros, up to 323 for the smallest doubles (one at a time took three times as
/// long as `{}` for them).
fn push_zeros(out: &mut String, mut n: usize) {
    const ZEROS: &str = "0000000000000000000000000000000000000000000000000000000000000000";
    while n > 0 {
        let run = n.min(ZEROS.len());
        out.push_str(&ZEROS[..run]);
        n -= run;
    }
}

/// The number of significant digits of the exact decimal value of `v` if the last is 5 and
/// there are at most 18 (more than the 17 a shortest text has); `None` otherwise.
fn exact_digits_ending_in_five(v: f64) -> Option<usize> {
    let bits = v.to_bits() & !(1 << 63);
    // v = m * 2^e, m odd.
    let (mut m, mut e) = match bits >> 52 {
        0 => (bits, -1074),
        biased => ((bits & ((1 << 52) - 1)) | (1 << 52), biased as i32 - 1075),
    };
    if m == 0 {
        return None;
    }
    e += m.trailing_zeros() as i32;
    m >>= m.trailing_zeros();
    let mut exact = match e {
        // An integer whose last significant digit is odd has no factor 2 past its factors 5,
        // at most 22 in a 53-bit m.
        0..=22 => u128::from(m) << e,
        // m * 5^k / 10^k: more than 18 digits for k > 25.
        -25..=-1 => u128::from(m) * 5u128.pow(e.unsigned_abs()),
        _ => return None,
    };
    while exact % 10 == 0 {
        exact /= 10;
    }
    let digits = exact.checked_ilog10().unwrap_or(0) as usize + 1;
    (exact % 10 == 5 && digits <= 18).then_some(digits)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(v: f64) -> String {
        let mut out = String::new();
        push(&mut out, v);
        out
    }

    /// A small deterministic generator (xorshift64*), so that a failure names a value that
    /// comes again.
    fn bits(state: &mut u64) -> u64 {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        state.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    #[test]
    fn special_and_boundary_values_read_as_with_display() {
        let mut values = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            0.30000000000000004,
            1.0 / 3.0,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            f64::EPSILON,
            5e-324,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            9007199254740992.0,
            9007199254740993.0,
            123456789012345680000.0,
        ];
        for e in -325..=308 {
            values.push(format!("1e{e}").parse().expect("power of ten"));
            values.push(format!("9.999999999999999e{e}").parse().expect("below a power of ten"));
        }
        for e in -1074..=1023 {
            values.push(2f64.powi(e));
        }
        for v in values {
            assert_eq!(text(v), format!("{v}"), "bits {:#x}", v.to_bits());
        }
    }

    #[test]
    fn ties_are_recognized_from_the_bits() {
        // 2^-25 = 0.0000000298023223876953125: 18 digits, zmij's even 17 end in 2, `{}`'s in 3.
        assert_eq!(exact_digits_ending_in_five(2f64.powi(-25)), Some(18));
        assert_eq!(exact_digits_ending_in_five(-0.5), Some(1));
        assert_eq!(exact_digits_ending_in_five(0.1), None);
        assert_eq!(exact_digits_ending_in_five(3.0), None);
        assert_eq!(exact_digits_ending_in_five(5.0 * 2f64.powi(40)), None);
        assert_eq!(exact_digits_ending_in_five(0.0), None);
    }

    #[test]
    fn random_doubles_read_as_with_display() {
        let mut state = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..200_000 {
            // Any bit pattern: every exponent, subnormals, NaNs.
            let v = f64::from_bits(bits(&mut state));
            assert_eq!(text(v), format!("{v}"), "bits {:#x}", v.to_bits());
            // A decimal of a few digits at any scale, as results mostly are.
            let digits = bits(&mut state) % 100_000;
            let scale = (bits(&mut state) % 40) as i32 - 20;
            let v = digits as f64 * 10f64.powi(scale);
            assert_eq!(text(v), format!("{v}"), "bits {:#x}", v.to_bits());
            // A double of a short exact decimal value, where ties come from.
            let odd = (bits(&mut state) >> 11) | 1;
            let v = odd as f64 * 2f64.powi((bits(&mut state) % 48) as i32 - 25);
            assert_eq!(text(v), format!("{v}"), "bits {:#x}", v.to_bits());
        }
    }
}
