//! Numbers as text: every formatter of the crate's output, in one place.
//!
//! Each function is one house style, used where its doc says; they differ
//! on purpose (a CSV cell keeps ten significant digits, a plot label three),
//! and each is pinned by the committed outputs, so none may change its
//! bytes. Non-finite values print as Rust prints them (`NaN`, `inf`,
//! `-inf`) unless a function says otherwise.

/// Text from a file or the command line as the terminal and messages show
/// it: unchanged unless it holds a control character (newline, tab, escape,
/// DEL, C1 controls) or a replacement character (bytes that were not
/// UTF-8); then escaped like a Rust string (`a\nb`, `\u{1b}[31m`), so
/// that it cannot break a table or a one-line error, nor drive the
/// terminal. Every place where text from a file reaches the terminal uses
/// it (through [`crate::error::quote`] and [`crate::error::quote_path`] for
/// messages).
#[must_use]
pub fn printable(s: &str) -> std::borrow::Cow<'_, str> {
    if s.chars().any(|c| c.is_control() || c == '\u{fffd}') {
        std::borrow::Cow::Owned(s.escape_debug().to_string())
    } else {
        std::borrow::Cow::Borrowed(s)
    }
}

/// Text from a file in Markdown (motors.md): [`printable`], then the
/// characters that Markdown or HTML would read as markup (`<`, `>`, `&`,
/// `|` of a table, `*`, `_`, `` ` ``, `[`, `]`, `\`, `#`) escaped, so a
/// motor name reads as the text it is.
#[must_use]
pub fn markdown_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in printable(s).chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '|' | '*' | '_' | '`' | '[' | ']' | '\\' | '#' => {
                out.push('\\');
                out.push(c);
            }
            _ => out.push(c),
        }
    }
    out
}

/// A data value (the CSV files of `isocaster reproduce`, numbers inside its
/// prose that stand for exact inputs such as `b 0.02`): rounded to 10
/// significant digits, then printed in Rust's shortest round-trip form, so
/// `0.1 + 0.2` prints `0.3`. Zero and non-finite values print as they are.
#[must_use]
pub fn ten_digits(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let r: f64 = format!("{v:.9e}").parse().unwrap_or(v);
    format!("{r}")
}

/// A cell of a CSV file for people and spreadsheets (sweep.csv,
/// motors.csv, history.csv, simulation.csv, compare's CSV): rounded to 10
/// significant digits as [`ten_digits`], so `119.99999999999999` prints
/// `120` and `180.00000000257` prints `180`; magnitudes below 1e-4 or from
/// 1e15 up in scientific notation (`3.375077995e-12`). JSON files keep full
/// precision. Zero and non-finite values print as they are.
#[must_use]
pub fn csv_cell(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let r: f64 = format!("{v:.9e}").parse().unwrap_or(v);
    if r.abs() < 1e-4 || r.abs() >= 1e15 {
        format!("{r:e}")
    } else {
        format!("{r}")
    }
}

/// A computed value in prose (the README of `isocaster reproduce`):
/// `digits` significant digits with trailing zeros kept (`1.0390`), in
/// scientific notation below 1e-3 (`2.500e-4`). Zero and non-finite values
/// print as they are.
#[must_use]
pub fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if v.abs() < 1e-3 {
        let d = digits.saturating_sub(1);
        return format!("{v:.d$e}");
    }
    let mag = v.abs().log10().floor() as i32;
    let dec = (digits as i32 - 1 - mag).max(0) as usize;
    format!("{v:.dec$}")
}

/// A small deviation or residual in prose: `0` when exact, else two
/// significant digits in scientific notation (`3.2e-15`).
#[must_use]
pub fn deviation(v: f64) -> String {
    if v == 0.0 {
        "0".to_string()
    } else {
        format!("{v:.1e}")
    }
}

/// An angle given in radians, printed in degrees: `0°` below 0.005°, whole
/// degrees without decimals (`90°`), else two decimals (`93.53°`).
#[must_use]
pub fn degrees(rad: f64) -> String {
    let d = rad.to_degrees();
    if d.abs() < 0.005 {
        return "0°".to_string();
    }
    if (d - d.round()).abs() < 1e-9 {
        format!("{}°", d.round())
    } else {
        format!("{d:.2}°")
    }
}

/// A short label in a figure (tick labels of log axes, legend notes): three
/// significant digits, plain from 1e-4 to below 1e6 with trailing zeros
/// dropped (`0.02`, `1230`), else scientific (`2.5e-7`).
#[must_use]
pub fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let mag = v.abs().log10().floor();
    let r = {
        let q = 10f64.powf(mag - 2.0);
        (v / q).round() * q
    };
    if (-4.0..6.0).contains(&mag) {
        let decimals = (2.0 - mag).max(0.0) as usize;
        trim_zeros(format!("{r:.decimals$}"))
    } else {
        trim_exponent(&format!("{r:.2e}"))
    }
}

/// A number in a table for people (summaries, compare): `sig` significant
/// digits with trailing zeros dropped (`0.0625`, `12`); scientific with
/// `sig` digits outside 1e-4 to below 1e6 (`1.50e-6`). Zero prints `0`.
#[must_use]
pub fn table(x: f64, sig: usize) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-4..6).contains(&mag) {
        return format!("{:.*e}", sig.saturating_sub(1), x);
    }
    let decimals = (sig as i32 - 1 - mag).max(0) as usize;
    trim_zeros(format!("{x:.decimals$}"))
}

/// A number on the motor specification sheet: five significant digits,
/// at most nine decimals, never scientific, trailing zeros dropped
/// (`0.81667`, `2200.2`). Zero prints `0`.
#[must_use]
pub fn sheet(x: f64) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    if x == 0.0 {
        return "0".into();
    }
    let mag = x.abs().log10().floor() as i32;
    let decimals = (4 - mag).clamp(0, 9) as usize;
    trim_zeros(format!("{x:.decimals$}"))
}

/// A value with at most `decimals` decimals, trailing zeros and a trailing
/// point dropped: sweep labels use 6 (`0.0125`, `10`), the simulation's
/// legend 4 (`90`, `33.3333`).
#[must_use]
pub fn fixed_trimmed(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        trim_zeros(format!("{v:.decimals$}"))
    } else {
        v.to_string()
    }
}

/// Drops trailing zeros after a decimal point, and the point if nothing
/// follows it: `2.500` -> `2.5`, `3.000` -> `3`; no point, no change.
fn trim_zeros(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Trailing zeros of a mantissa dropped: `1.50e-6` -> `1.5e-6`,
/// `2.00e3` -> `2e3`.
#[must_use]
pub fn trim_exponent(s: &str) -> String {
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => {
            format!("{}e{}", m.trim_end_matches('0').trim_end_matches('.'), e)
        }
        _ => s.to_string(),
    }
}

/// A formatted value with its unit (`"0.4 m"`), or alone when the unit is
/// empty (a dimensionless value).
#[must_use]
pub fn with_unit(value: String, unit: &str) -> String {
    if unit.is_empty() {
        value
    } else {
        format!("{value} {unit}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_style() {
        assert_eq!(ten_digits(0.1 + 0.2), "0.3");
        assert_eq!(ten_digits(0.0), "0");
        assert_eq!(significant(1.038_881_823, 4), "1.039");
        assert_eq!(significant(2.5e-4, 4), "2.500e-4");
        assert_eq!(significant(f64::INFINITY, 4), "inf");
        assert_eq!(deviation(0.0), "0");
        assert_eq!(deviation(3.21e-15), "3.2e-15");
        assert_eq!(degrees(std::f64::consts::FRAC_PI_2), "90°");
        assert_eq!(degrees(1e-6), "0°");
        assert_eq!(degrees(1.0), "57.30°");
        assert_eq!(short(0.02), "0.02");
        assert_eq!(short(10.0), "10");
        assert_eq!(short(1234.0), "1230");
        assert_eq!(short(2.5e-7), "2.5e-7");
        assert_eq!(table(0.0625, 4), "0.0625");
        assert_eq!(table(12.0, 4), "12");
        assert_eq!(table(1.5e-6, 3), "1.50e-6");
        assert_eq!(sheet(0.816_666_7), "0.81667");
        assert_eq!(sheet(2200.2), "2200.2");
        assert_eq!(sheet(0.0), "0");
        assert_eq!(fixed_trimmed(0.0125, 6), "0.0125");
        assert_eq!(fixed_trimmed(10.0, 6), "10");
        assert_eq!(fixed_trimmed(100.0 / 3.0, 4), "33.3333");
        assert_eq!(trim_exponent("2.00e3"), "2e3");
        assert_eq!(csv_cell(119.999_999_999_999_99), "120");
        assert_eq!(csv_cell(180.000_000_002_57), "180");
        assert_eq!(
            csv_cell(0.000_000_000_003_375_077_994_860_476),
            "3.375077995e-12"
        );
        assert_eq!(csv_cell(-0.816_666_666_666_7), "-0.8166666667");
        assert_eq!(csv_cell(1.013_876_971_234), "1.013876971");
        assert_eq!(csv_cell(0.0), "0");
        assert_eq!(csv_cell(2e15), "2e15");
    }
}
