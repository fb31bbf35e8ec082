//! What a subcommand prints: plain text for people, one JSON object for scripts.

use std::io::{self, Write};

/// The result of a subcommand, in both forms; the `--json` flag picks one.
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    /// Plain text, ending in a newline.
    pub text: String,
    /// One JSON object: `command`, the inputs, the results and `units`.
    pub json: serde_json::Value,
}

impl Output {
    /// An output from its two forms.
    pub fn new(text: String, json: serde_json::Value) -> Self {
        Output { text, json }
    }

    /// Writes the JSON (pretty, one object) or the text to stdout.
    pub fn print(&self, json: bool) -> io::Result<()> {
        let mut out = io::stdout().lock();
        if json {
            serde_json::to_writer_pretty(&mut out, &self.json)?;
            writeln!(out)?;
        } else {
            out.write_all(self.text.as_bytes())?;
        }
        out.flush()
    }
}

/// Significant digits of numbers in text output (JSON carries the full `f64`).
pub const DIGITS: usize = 12;

/// A number for text output: [`DIGITS`] significant digits, trailing zeros dropped, fixed
/// notation for magnitudes in $[10^{-5}, 10^{12})$, else scientific; `∞`, `-∞`, `NaN`.
///
/// ```
/// use elastocap::output::num;
/// assert_eq!(num(-0.95 - 6.0 * 0.1), "-1.55"); // not -1.5500000000000003
/// assert_eq!(num(2.0), "2");
/// assert_eq!(num(1.5e-9), "1.5e-9");
/// assert_eq!(num(f64::INFINITY), "∞");
/// ```
pub fn num(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "∞" } else { "-∞" }.into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let sci = format!("{:.*e}", DIGITS - 1, x);
    let Some((mantissa, exp)) = sci.split_once('e') else {
        return x.to_string();
    };
    let Ok(exp) = exp.parse::<i32>() else {
        return x.to_string();
    };
    if (-5..DIGITS as i32).contains(&exp) {
        let decimals = usize::try_from(DIGITS as i32 - 1 - exp).unwrap_or(0);
        trim_zeros(format!("{x:.decimals$}"))
    } else {
        format!("{}e{exp}", trim_zeros(mantissa.to_owned()))
    }
}

/// Drops trailing zeros after a decimal point, and the point itself if nothing follows.
fn trim_zeros(mut s: String) -> String {
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    s
}

/// `s` padded with spaces to `width` columns, not counting combining marks (the tilde of
/// `γ̃` is U+0303), so that columns of the paper's notation line up.
///
/// ```
/// assert_eq!(elastocap::output::pad("F̃(λ)", 6), "F̃(λ)  "); // 4 columns shown, 2 spaces
/// ```
pub fn pad(s: &str, width: usize) -> String {
    let shown = s
        .chars()
        .filter(|c| !('\u{0300}'..='\u{036f}').contains(c))
        .count();
    format!("{s}{}", " ".repeat(width.saturating_sub(shown)))
}

/// A JSON number, or `null` for a non-finite value (JSON has no infinity).
pub fn json_num(x: f64) -> serde_json::Value {
    serde_json::Number::from_f64(x).map_or(serde_json::Value::Null, serde_json::Value::Number)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        assert_eq!(num(0.1), "0.1");
        assert_eq!(num(-3.2), "-3.2");
        assert_eq!(num(1017.0), "1017");
        assert_eq!(num(0.759_395_585_480_273_9), "0.75939558548");
        assert_eq!(num(1e-5), "0.00001");
        assert_eq!(num(-2.5e20), "-2.5e20");
        assert_eq!(num(123_456_789_012_345.0), "1.23456789012e14");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(-f64::INFINITY), "-∞");
        assert_eq!(json_num(f64::INFINITY), serde_json::Value::Null);
        assert_eq!(json_num(0.5), serde_json::json!(0.5));
    }
}
