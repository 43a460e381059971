//! `rsph hbp`: converts a Herschel-Bulkley-Papanastasiou material in SI units (τ_y in Pa,
//! μ in Pa·s, ρ in kg/m³) to the `<phase>` block of DualSPHysics 5.0-NNewtonian, whose
//! `visco` is kinematic (μ/ρ) and `tau_yield` specific (τ_y/ρ). Two blocks are printed: the
//! parameters as given, and the ones that make DualSPHysics' SPH-gradient form reproduce the
//! published law (see `solver::rheology` and spec §2.4).

use std::fmt::Write as _;

use anyhow::{bail, Result};

use crate::solver::rheology::{published_equivalent, HbpParams};

#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// Yield stress τ_y, Pa.
    #[arg(long = "tau-y", value_name = "PA")]
    pub tau_y: f64,
    /// Consistency index μ (the dynamic viscosity when n = 1), Pa·s^n.
    #[arg(long, value_name = "PA_S")]
    pub mu: f64,
    /// Density, kg/m³.
    #[arg(long, value_name = "KG_M3")]
    pub rho: f64,
    /// Papanastasiou exponent m, s.
    #[arg(long, value_name = "S")]
    pub m: f64,
    /// Flow index n (1 Newtonian/Bingham, < 1 shear-thinning, > 1 shear-thickening).
    #[arg(long, value_name = "N")]
    pub n: f64,
    /// The phase's fluid mk.
    #[arg(long, default_value_t = 0)]
    pub mkfluid: u16,
    /// Phase sound speed, m/s (omitted from the block when not given).
    #[arg(long)]
    pub csound: Option<f64>,
}

fn phase_block(s: &mut String, a: &Args, p: &HbpParams) {
    let _ = writeln!(s, "<phase mkfluid=\"{}\">", a.mkfluid);
    let _ = writeln!(s, "    <rhop value=\"{}\" />", a.rho);
    if let Some(c) = a.csound {
        let _ = writeln!(s, "    <csound value=\"{c}\" />");
    }
    let _ = writeln!(s, "    <visco value=\"{}\" />", p.k);
    let _ = writeln!(s, "    <tau_yield value=\"{}\" />", p.tau_y);
    let _ = writeln!(s, "    <HBP_m value=\"{}\" />", p.m);
    let _ = writeln!(s, "    <HBP_n value=\"{}\" />", p.n);
    let _ = writeln!(s, "    <phasetype value=\"0\" />");
    let _ = writeln!(s, "</phase>");
}

/// The text `rsph hbp` prints.
pub fn render(a: &Args) -> Result<String> {
    if !(a.rho > 0.0 && a.rho.is_finite()) {
        bail!("--rho must be positive (got {})", a.rho);
    }
    for (name, v) in [("--tau-y", a.tau_y), ("--mu", a.mu), ("--m", a.m)] {
        if !(v >= 0.0 && v.is_finite()) {
            bail!("{name} must be finite and non-negative (got {v})");
        }
    }
    if !(a.n > 0.0 && a.n.is_finite()) {
        bail!("--n must be positive (got {})", a.n);
    }
    if let Some(c) = a.csound {
        if !(c > 0.0 && c.is_finite()) {
            bail!("--csound must be positive (got {c})");
        }
    }
    let p = HbpParams { k: a.mu / a.rho, tau_y: a.tau_y / a.rho, m: a.m, n: a.n, tau_max: 0.0, bi_multi: 0.0 };
    let q = published_equivalent(&p);
    let mut s = String::new();
    let _ = writeln!(s, "<!-- As DualSPHysics: visco = mu/rho (m2/s), tau_yield = tau_y/rho (m2/s2), HBP_m and HBP_n as given.");
    let _ = writeln!(s, "     DualSPHysics then computes eta = tau_yield/(2|D|) (1 - exp(-HBP_m |D|)) + visco |D|^(HBP_n - 1). -->");
    phase_block(&mut s, a, &p);
    let _ = writeln!(s);
    let _ = writeln!(s, "<!-- Published-law equivalent, SPH velocity gradient (VelocityGradientType 2) only: there |D| = gammadot/2,");
    let _ = writeln!(s, "     so tau_yield' = tau_y/rho (unchanged), HBP_m' = 2 m, visco' = (mu/rho) 2^(n - 1) give exactly");
    let _ = writeln!(s, "     mu_eff/rho = tau_y/(rho gammadot) (1 - exp(-m gammadot)) + (mu/rho) gammadot^(n - 1) (Papanastasiou 1987).");
    let _ = writeln!(s, "     With the FDA gradient (VelocityGradientType 1, the default) |D| has units of s^-2 and no mapping exists.");
    let _ = writeln!(s, "     rsph can also evaluate the published law itself from the first block, with either gradient:");
    let _ = writeln!(s, "     the execution parameter HbpLaw = 2, or rsph run ... -hbplaw:published. -->");
    phase_block(&mut s, a, &q);
    Ok(s)
}

pub fn run(a: Args) -> Result<i32> {
    print!("{}", render(&a)?);
    Ok(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::rheology::{eta_dualsphysics, eta_published};

    /// Each `<phase>` block's (element, value) pairs, in order.
    fn parse(s: &str) -> Vec<Vec<(String, f64)>> {
        let mut out = Vec::new();
        for line in s.lines().map(str::trim) {
            if line.starts_with("<phase ") {
                let mk = line.split('"').nth(1).unwrap().parse().unwrap();
                out.push(vec![("mkfluid".to_string(), mk)]);
            } else if line.starts_with('<') && !line.starts_with("<!--") && !line.starts_with("</") {
                let name = line[1..].split_whitespace().next().unwrap().to_string();
                let v: f64 = line.split('"').nth(1).unwrap().parse().unwrap();
                out.last_mut().unwrap().push((name, v));
            }
        }
        out
    }
    fn get(b: &[(String, f64)], k: &str) -> f64 {
        b.iter().find(|e| e.0 == k).unwrap_or_else(|| panic!("{k} missing")).1
    }

    #[test]
    fn blocks_parse_back() {
        let a = Args { tau_y: 12.0, mu: 3.0, rho: 1500.0, m: 40.0, n: 0.6, mkfluid: 2, csound: Some(30.0) };
        let s = render(&a).unwrap();
        let b = parse(&s);
        assert_eq!(b.len(), 2, "{s}");
        let names: Vec<&str> = b[0].iter().map(|e| e.0.as_str()).collect();
        assert_eq!(names, ["mkfluid", "rhop", "csound", "visco", "tau_yield", "HBP_m", "HBP_n", "phasetype"]);
        let d = &b[0];
        assert_eq!(get(d, "mkfluid"), 2.0);
        assert_eq!(get(d, "rhop"), 1500.0);
        assert_eq!(get(d, "csound"), 30.0);
        assert_eq!(get(d, "visco"), 3.0 / 1500.0);
        assert_eq!(get(d, "tau_yield"), 12.0 / 1500.0);
        assert_eq!(get(d, "HBP_m"), 40.0);
        assert_eq!(get(d, "HBP_n"), 0.6);
        assert_eq!(get(d, "phasetype"), 0.0);
        let e = &b[1];
        assert_eq!(get(e, "visco"), 3.0 / 1500.0 * 2f64.powf(-0.4));
        assert_eq!(get(e, "tau_yield"), 12.0 / 1500.0);
        assert_eq!(get(e, "HBP_m"), 80.0);
        assert_eq!(get(e, "HBP_n"), 0.6);
        // The equivalent block on the SPH path (|D| = γ̇/2) gives the published law.
        let hp = |b: &[(String, f64)]| HbpParams { k: get(b, "visco"), tau_y: get(b, "tau_yield"), m: get(b, "HBP_m"), n: get(b, "HBP_n"), tau_max: 0.0, bi_multi: 0.0 };
        for g in [1e-3, 0.1, 1.0, 50.0] {
            let want = eta_published(g, &hp(d));
            assert!((eta_dualsphysics(g / 2.0, &hp(e)) - want).abs() < 1e-9 * want, "gd={g}");
        }
    }

    #[test]
    fn csound_optional_and_bad_input_refused() {
        let mut a = Args { tau_y: 0.0, mu: 1e-3, rho: 1000.0, m: 0.0, n: 1.0, mkfluid: 0, csound: None };
        let b = parse(&render(&a).unwrap());
        assert!(b[0].iter().all(|e| e.0 != "csound"));
        // n = 1: the equivalent block equals the first one apart from m.
        assert_eq!(get(&b[1], "visco"), get(&b[0], "visco"));
        a.rho = 0.0;
        assert!(render(&a).is_err());
    }

    #[test]
    fn subcommand_is_registered() {
        use clap::Parser;
        let v = ["rsph", "hbp", "--tau-y", "5", "--mu", "0.5", "--rho", "1000", "--m", "10", "--n", "1", "--mkfluid", "1"];
        let cli = crate::cli::Cli::parse_from(v);
        match cli.cmd {
            crate::cli::Command::Hbp(a) => assert_eq!((a.tau_y, a.mkfluid, a.csound), (5.0, 1, None)),
            other => panic!("{other:?}"),
        }
    }
}
