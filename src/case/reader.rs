//! Reading values out of elements: numbers that may be `#expressions`, vectors, booleans,
//! with the location attached to every error.

use glam::DVec3;

use super::error::{CaseError, Loc, Stage, Unsupported, Warning};
use super::expr::{self, Vars};
use super::xml::Element;

/// Reader state while walking a case: the file name for messages, the variables defined so
/// far (GenCase evaluates commands in order, so a variable is visible from its definition
/// on), and the diagnostics collected.
pub struct Ctx {
    pub file: String,
    pub vars: Vars,
    pub warnings: Vec<Warning>,
    pub unsupported: Vec<Unsupported>,
}

impl Ctx {
    pub fn new(file: &str) -> Ctx {
        Ctx { file: file.to_string(), vars: Vars::default(), warnings: Vec::new(), unsupported: Vec::new() }
    }

    pub fn loc(&self, el: &Element) -> Loc {
        Loc::of(&self.file, el)
    }

    pub fn err(&self, el: &Element, msg: impl Into<String>) -> CaseError {
        CaseError::bad(self.loc(el), msg)
    }

    pub fn warn(&mut self, el: &Element, msg: impl Into<String>) {
        let at = self.loc(el);
        self.warnings.push(Warning { at, msg: msg.into() });
    }

    pub fn unsupported(&mut self, el: &Element, feature: impl Into<String>, stage: Stage) {
        let at = self.loc(el);
        self.unsupported.push(Unsupported { feature: feature.into(), at, stage });
    }

    /// Parses a number that may be a `#expression`. Empty text counts as absent, as GenCase
    /// treats `vdp=""`.
    pub fn parse_num(&self, el: &Element, what: &str, raw: &str) -> Result<f64, CaseError> {
        expr::eval_attr_num(raw, &self.vars)
            .map_err(|e| self.err(el, format!("bad number in {what}=\"{raw}\": {e}")))
    }

    pub fn num(&self, el: &Element, name: &str) -> Result<Option<f64>, CaseError> {
        match el.attr(name) {
            Some(v) if !v.trim().is_empty() => self.parse_num(el, name, v).map(Some),
            _ => Ok(None),
        }
    }

    pub fn num_or(&self, el: &Element, name: &str, default: f64) -> Result<f64, CaseError> {
        Ok(self.num(el, name)?.unwrap_or(default))
    }

    pub fn req_num(&self, el: &Element, name: &str) -> Result<f64, CaseError> {
        self.num(el, name)?.ok_or_else(|| self.err(el, format!("<{}> needs attribute {name}", el.name)))
    }

    /// `value` attribute of a child element, e.g. `<rhop0 value="1000"/>`.
    pub fn child_value(&self, el: &Element, child: &str) -> Result<Option<f64>, CaseError> {
        match el.child(child) {
            Some(c) => self.num(c, "value"),
            None => Ok(None),
        }
    }

    /// `x y z` attributes, each defaulting to 0 as in GenCase.
    pub fn vec3(&self, el: &Element) -> Result<DVec3, CaseError> {
        Ok(DVec3::new(self.num_or(el, "x", 0.0)?, self.num_or(el, "y", 0.0)?, self.num_or(el, "z", 0.0)?))
    }

    pub fn child_vec3(&self, el: &Element, child: &str) -> Result<Option<DVec3>, CaseError> {
        el.child(child).map(|c| self.vec3(c)).transpose()
    }

    pub fn req_child_vec3(&self, el: &Element, child: &str) -> Result<DVec3, CaseError> {
        self.child_vec3(el, child)?.ok_or_else(|| self.err(el, format!("<{}> needs a <{child}> child", el.name)))
    }

    /// `<onlypos><posmin/><posmax/></onlypos>`: a box limiting an initial condition; a
    /// missing side is unbounded.
    pub fn onlypos(&self, el: &Element) -> Result<Option<(DVec3, DVec3)>, CaseError> {
        let Some(o) = el.child("onlypos") else { return Ok(None) };
        // A limit left out is open (±DBL_MAX, as DualSPHysics' ReadXmlOnlyPos has it).
        let side = |n: &str, d: f64| -> Result<DVec3, CaseError> {
            let Some(e) = o.child(n) else { return Ok(DVec3::splat(d)) };
            Ok(DVec3::new(self.num_or(e, "x", d)?, self.num_or(e, "y", d)?, self.num_or(e, "z", d)?))
        };
        Ok(Some((side("posmin", f64::NEG_INFINITY)?, side("posmax", f64::INFINITY)?)))
    }

    /// Boolean attribute: true/false/1/0 (any case) or a `#expression`; other text is an
    /// error.
    pub fn bool_attr(&self, el: &Element, name: &str) -> Result<Option<bool>, CaseError> {
        match el.attr(name).map(str::trim) {
            None | Some("") => Ok(None),
            Some(v) if v.starts_with('#') => expr::eval_attr_bool(v, &self.vars)
                .map(Some)
                .map_err(|e| self.err(el, format!("{name}=\"{v}\": {e}"))),
            Some(v) => parse_bool(v).map(Some).ok_or_else(|| self.err(el, format!("{name}=\"{v}\" is not a boolean"))),
        }
    }

    /// The common `active` switch, default true.
    pub fn active(&self, el: &Element) -> Result<bool, CaseError> {
        Ok(self.bool_attr(el, "active")?.unwrap_or(true))
    }

    /// Text attribute with `[expr]` substitutions applied.
    pub fn text_attr(&self, el: &Element, name: &str) -> Result<Option<String>, CaseError> {
        match el.attr(name) {
            None => Ok(None),
            Some(v) => expr::substitute_text(v, &self.vars)
                .map(Some)
                .map_err(|e| self.err(el, format!("bad text in {name}=\"{v}\": {e}"))),
        }
    }
}

pub fn parse_bool(v: &str) -> Option<bool> {
    match v.trim().to_ascii_lowercase().as_str() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}
