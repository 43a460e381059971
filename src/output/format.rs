//! Number and date formats of DualSPHysics' text output: C's `%g`, `%E` and `%f`, `KINT` integers
//! with thousands separators, and `DD-MM-YYYY HH:MM:SS` dates.

/// C `printf("%.{prec}g", x)`.
pub fn g(x: f64, prec: usize) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let prec = prec.max(1);
    let e = x.abs().log10().floor() as i32;
    // Rounding may carry into the next decade: decide on the rounded mantissa.
    let sci = format!("{:.*e}", prec - 1, x);
    let (mant, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(e);
    if exp < -4 || exp >= prec as i32 {
        let mant = trim_zeros(mant);
        format!("{mant}e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs())
    } else {
        let decimals = (prec as i32 - 1 - exp).max(0) as usize;
        trim_zeros(&format!("{:.*}", decimals, x)).to_string()
    }
}

/// C `%<w>.<p>E`: `1000.0` with (15, 7) → `  1.0000000E+03`.
pub fn fmt_e(x: f64, width: usize, p: usize) -> String {
    let s = if x.is_finite() {
        let e = format!("{x:.p$e}");
        let (mant, exp) = e.split_once('e').expect("exponent");
        let exp: i32 = exp.parse().expect("exponent digits");
        format!("{mant}E{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs())
    } else if x.is_nan() {
        "NAN".into()
    } else if x > 0.0 {
        "INF".into()
    } else {
        "-INF".into()
    };
    format!("{s:>width$}")
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// `KINT`: 21001 → "21,001".
pub fn kint(v: u64) -> String {
    let s = v.to_string();
    let mut out = String::with_capacity(s.len() + s.len() / 3);
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// `DD-MM-YYYY HH:MM:SS` (UTC) of a Unix time.
pub fn date(unix_secs: u64) -> String {
    let days = (unix_secs / 86400) as i64;
    let sod = unix_secs % 86400;
    // Civil-from-days (H. Hinnant's algorithm).
    let z = days + 719468;
    let era = z.div_euclid(146097);
    let doe = z.rem_euclid(146097);
    let yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + if m <= 2 { 1 } else { 0 };
    format!("{:02}-{:02}-{:04} {:02}:{:02}:{:02}", d, m, y, sod / 3600, (sod / 60) % 60, sod % 60)
}

pub fn now_unix() -> u64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0)
}

/// An 8-character run code (lower-case base 36), like DualSPHysics' `RunCode`.
pub fn run_code(seed: u64) -> String {
    let mut x = seed.wrapping_mul(0x9E3779B97F4A7C15) ^ 0xD1B54A32D192ED03;
    (0..8)
        .map(|_| {
            x ^= x >> 33;
            x = x.wrapping_mul(0xff51afd7ed558ccd);
            let d = (x % 36) as u8;
            (if d < 10 { b'0' + d } else { b'a' + d - 10 }) as char
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn c_formats() {
        assert_eq!(g(0.01001556962139224, 16), "0.01001556962139224");
        assert_eq!(g(3.184961309074749e-05, 16), "3.184961309074749e-05");
        assert_eq!(g(0.02, 6), "0.02");
        assert_eq!(g(1614.698544, 6), "1614.7");
        assert_eq!(g(0.332127, 6), "0.332127");
        assert_eq!(kint(21001), "21,001");
        assert_eq!(kint(3659052), "3,659,052");
        assert_eq!(kint(0), "0");
        assert_eq!(fmt_e(1000.0, 15, 7), "  1.0000000E+03");
        assert_eq!(fmt_e(-0.0123, 15, 7), " -1.2300000E-02");
        assert_eq!(fmt_e(0.0, 15, 7), "  0.0000000E+00");
        // DualSPHysics' SaveDt writes an absent limit as DBL_MAX·CFL.
        assert_eq!(fmt_e(f64::MAX * 0.2, 20, 12), " 3.595386269725E+307");
        assert_eq!(date(0), "01-01-1970 00:00:00");
        assert_eq!(date(1765737880), "14-12-2025 18:44:40");
    }
}
