//! Variable time step (spec §3.7, DualSPHysics `DtVariable`), from J.J. Monaghan, A. Kos,
//! "Solitary waves on a Cretan beach", J. Waterw. Port Coast. Ocean Eng. 125 (1999) 145–155:
//! dt1 = sqrt(h/AceMax) (force condition), dt2 = h/(max(cs0, 10·VelMax) + h·ViscDtMax)
//! (CFL + viscous condition), dt = CFL·min(dt1, dt2), then DtFixed / DtFixedFile, then
//! raised to DtMin.
//! The multiphase solver adds dt3 = h²/(η_max·λ) (spec §2.5; λ = RelaxationDt divides).

#[derive(Debug, Clone, Copy)]
pub struct DtParams {
    pub h: f64,
    pub cs0: f64,
    pub cfl: f64,
    pub dt_min: f64,
    /// RelaxationDt λ of the viscous limit dt3; 0 without phases (no dt3).
    pub relax: f64,
}

/// The result of one dt evaluation: the step, whether DtMin replaced it, and the limits it
/// came from (each already times CFL; f64::MAX·CFL where a limit does not apply, as
/// DualSPHysics' SaveDt has them).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dt {
    pub dt: f64,
    pub raised_to_min: bool,
    pub dt1: f64,
    pub dt2: f64,
    pub dt3: f64,
    /// A fixed dt's excess over the variable one (JDsFixedDt's DtError); 0 without one.
    pub fixed_excess: f64,
}

/// `fixed`: the DtFixed / DtFixedFile value for this step, which replaces CFL·min(...).
pub fn dt_variable(p: &DtParams, fixed: Option<f64>, ace_max: f64, vel_max: f64, visc_dt_max: f64, eta_max: f64) -> Result<Dt, String> {
    if !(ace_max.is_finite() && vel_max.is_finite() && visc_dt_max.is_finite() && eta_max.is_finite()) {
        return Err(format!("non-finite dt inputs: AceMax={ace_max}, VelMax={vel_max}, ViscDtMax={visc_dt_max}, ViscEtaDtMax={eta_max}"));
    }
    let dt1 = if ace_max > 0.0 { (p.h / ace_max).sqrt() } else { f64::MAX };
    let dt2 = p.h / (p.cs0.max(vel_max * 10.0) + p.h * visc_dt_max);
    let dt3 = if p.relax > 0.0 && eta_max > 0.0 { p.h * p.h / (eta_max * p.relax) } else { f64::MAX };
    let var = p.cfl * dt1.min(dt2).min(dt3);
    let dt = fixed.unwrap_or(var);
    if !dt.is_finite() {
        return Err(format!("the time step is not finite (dt1={dt1}, dt2={dt2}, AceMax={ace_max}, VelMax={vel_max}, ViscDtMax={visc_dt_max})"));
    }
    let (dt, raised_to_min) = if dt < p.dt_min { (p.dt_min, true) } else { (dt, false) };
    let fixed_excess = fixed.map_or(0.0, |f| f - var);
    Ok(Dt { dt, raised_to_min, dt1: p.cfl * dt1, dt2: p.cfl * dt2, dt3: p.cfl * dt3, fixed_excess })
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn dt_rules() {
        let p = DtParams { h: 0.0141421, cs0: 88.367, cfl: 0.2, dt_min: 8.0e-6, relax: 0.0 };
        let d = dt_variable(&p, None, 0.0, 0.0, 0.0, 0.0).unwrap();
        println!("still fluid: dt {:.6e} (CFL·h/cs0 = {:.6e})", d.dt, 0.2 * 0.0141421 / 88.367);
        assert!((d.dt - 0.2 * 0.0141421 / 88.367).abs() < 1e-12);
        assert_eq!((d.dt1, d.dt2, d.dt3), (0.2 * f64::MAX, d.dt, 0.2 * f64::MAX));
        let d = dt_variable(&p, None, 1e9, 0.0, 0.0, 0.0).unwrap();
        assert!(d.raised_to_min && d.dt == 8.0e-6);
        let d = dt_variable(&p, Some(1e-5), 1.0, 1.0, 1.0, 0.0).unwrap();
        assert_eq!(d.dt, 1e-5);
        // CFL·h/(cs0 + h) is the variable dt here; the fixed one exceeds it by the rest.
        let var = 0.2 * 0.0141421 / (88.367 + 0.0141421);
        println!("fixed 1e-5 against the variable {var:e}: excess {:e}", d.fixed_excess);
        assert!((d.fixed_excess - (1e-5 - var)).abs() < 1e-18);
        assert!(dt_variable(&p, None, f64::NAN, 0.0, 0.0, 0.0).is_err() && dt_variable(&p, None, 0.0, f64::INFINITY, 0.0, 0.0).is_err());
        // Without phases η_max is ignored; with λ it limits: CFL·h²/(η·λ).
        assert_eq!(dt_variable(&p, None, 0.0, 0.0, 0.0, 41.0).unwrap().dt, d_still(&p));
        let q = DtParams { relax: 0.2, dt_min: 0.0, ..p };
        let d = dt_variable(&q, None, 0.0, 0.0, 0.0, 41.0).unwrap();
        println!("viscous limit: dt {:.6e} (CFL·h²/(41·0.2) = {:.6e})", d.dt, 0.2 * 0.0141421f64.powi(2) / (41.0 * 0.2));
        assert!(!d.raised_to_min && (d.dt - 0.2 * 0.0141421f64.powi(2) / (41.0 * 0.2)).abs() < 1e-15);
    }

    fn d_still(p: &DtParams) -> f64 {
        p.cfl * p.h / p.cs0
    }
}

/// What the viscous limit dt3 of a multiphase scene will be, predicted from its phases before
/// running (`rsph info`): the largest effective viscosity a phase reaches (its plug value, as
/// |D| → 0), the dt it implies against the sound-speed limit, and the phase term behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct ViscousPrediction {
    pub eta_max: f64,
    /// mkfluid of the phase with the largest η.
    pub mkfluid: u16,
    /// The term of that phase's η that dominates, named by its parameters.
    pub dominant: String,
    /// CFL·h²/(η_max·λ).
    pub dt_visc: f64,
    /// CFL·h/cs0, the still-fluid limit of dt2.
    pub dt_sound: f64,
    /// TimeMax over the smaller of the two.
    pub steps: f64,
}

/// The shear rate at which a shear-thinning power law (n < 1, unbounded at zero rate) is
/// evaluated for the prediction, 1/s.
pub const PREDICT_RATE_THINNING: f64 = 1e-3;

pub fn predict_viscous(scene: &crate::scene::Scene) -> Option<ViscousPrediction> {
    use super::rheology::{eta_dualsphysics, eta_published};
    let m = scene.multiphase.as_ref()?;
    let published = m.law == crate::scene::HbpLaw::Published;
    let mut best: Option<(f64, &crate::scene::PhaseConst)> = None;
    for ph in &m.phases {
        let p = &ph.hbp;
        // The limit from above: a plug's |D| is small but not zero (at exactly zero
        // DualSPHysics' form jumps to m·τ_y + K, from m·τ_y/2 + K just above).
        let rate = if p.n < 1.0 { PREDICT_RATE_THINNING } else { 1e-9 };
        let eta = if published { eta_published(rate, p) } else { eta_dualsphysics(rate, p) };
        if best.is_none_or(|b| eta > b.0) {
            best = Some((eta, ph));
        }
    }
    let (eta_max, ph) = best?;
    let p = &ph.hbp;
    let rate = if p.n < 1.0 { PREDICT_RATE_THINNING } else { 1.0 };
    let power_part = if p.tau_max != 0.0 { p.k } else { p.k * rate.powf(p.n - 1.0) };
    let yield_part = eta_max - power_part;
    let dominant = if yield_part < power_part && p.n < 1.0 {
        format!("visco·|D|^(HBP_n−1) = {power_part:.4} m²/s at |D| = {PREDICT_RATE_THINNING} 1/s (shear thinning, HBP_n = {})", p.n)
    } else if yield_part < power_part {
        format!("visco = {} m²/s", p.k)
    } else if p.tau_max != 0.0 {
        format!("Bi_multi·visco = {yield_part:.4} m²/s (the bi-viscosity plateau)")
    } else {
        let half = if published { "" } else { "/2, as DualSPHysics' form has it" };
        format!("HBP_m·tau_yield{half} = {yield_part:.4} m²/s with HBP_m = {} s, tau_yield = {} m²/s² (the regularised plug); visco = {}", p.m, p.tau_y, p.k)
    };
    let dt_visc = if eta_max > 0.0 { scene.cfl * scene.h * scene.h / (eta_max * m.relaxation_dt) } else { f64::INFINITY };
    let dt_sound = scene.cfl * scene.h / scene.cs0;
    Some(ViscousPrediction { eta_max, mkfluid: ph.mkfluid, dominant, dt_visc, dt_sound, steps: scene.time_max / dt_visc.min(dt_sound) })
}
