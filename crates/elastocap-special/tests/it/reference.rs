//! Loading `data/reference.json`.

use serde_json::Value;
use std::sync::OnceLock;

/// The parsed reference file (parsed once per test binary).
pub fn data() -> &'static Value {
    static DATA: OnceLock<Value> = OnceLock::new();
    DATA.get_or_init(|| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/reference.json");
        let text = std::fs::read_to_string(path).expect("reference.json is committed");
        serde_json::from_str(&text).expect("reference.json parses")
    })
}

/// The entries of one table.
pub fn table(name: &str) -> &'static [Value] {
    data()[name].as_array().expect("table exists").as_slice()
}

/// A reference number written as a decimal string: its f64 value (0 or ±inf outside the
/// range) and its decimal exponent (so that true underflow/overflow can be recognised).
#[derive(Debug, Clone, Copy)]
pub struct RefNum {
    /// Nearest f64 (0 when the true value underflows, ±inf when it overflows).
    pub value: f64,
    /// log10 of |value| computed from the string (−inf for exact zero).
    pub log10: f64,
}

/// Parses a decimal string such as `"-1.2345e-500"`.
pub fn num(v: &Value) -> RefNum {
    let s = v.as_str().expect("reference numbers are strings");
    let value: f64 = s.parse().expect("decimal");
    let (mant, exp) = match s.split_once('e') {
        Some((m, e)) => (m.parse::<f64>().unwrap(), e.parse::<f64>().unwrap()),
        None => (s.parse::<f64>().unwrap(), 0.0),
    };
    let log10 = if mant == 0.0 {
        f64::NEG_INFINITY
    } else {
        mant.abs().log10() + exp
    };
    RefNum { value, log10 }
}

/// An input value: written as a round-trip decimal string (parsed exactly here; serde_json's
/// default float parser may be off by an ulp, which near-ill-conditioned points would notice),
/// or a plain JSON number for derived quantities such as condition numbers.
pub fn f(v: &Value) -> f64 {
    match v {
        Value::String(s) => s.parse().expect("decimal input"),
        _ => v.as_f64().expect("number"),
    }
}

/// log10 of the smallest positive subnormal f64 (values below half of it round to 0).
pub const LOG10_MIN_SUBNORMAL: f64 = -323.306;
/// log10 of the smallest positive normal f64.
pub const LOG10_MIN_NORMAL: f64 = -307.653;
