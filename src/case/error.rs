//! Errors and diagnostics of the case reader. Every one names the file, the line and column
//! and the element path, so a user can find the offending XML at once.

use std::fmt;

use super::xml::{Element, Pos};

/// A place in a case file.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Loc {
    pub file: String,
    pub pos: Pos,
    pub path: String,
}

impl Loc {
    pub fn of(file: &str, el: &Element) -> Loc {
        Loc { file: file.to_string(), pos: el.pos, path: el.path.clone() }
    }
}

impl fmt::Display for Loc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{} ({})", self.file, self.pos.line, self.pos.col, self.path)
    }
}

#[derive(Debug, Clone, thiserror::Error)]
pub enum CaseError {
    // Transparent: with "{0}" and #[from] (a source) the message printed twice in a chain.
    #[error(transparent)]
    Xml(#[from] super::xml::XmlError),
    #[error("{at}: {msg}")]
    Bad { at: Loc, msg: String },
    #[error("{at}: unsupported: {feature} at {}", at.path)]
    Unsupported { at: Loc, feature: String },
    #[error("{0}")]
    Io(String),
}

impl CaseError {
    pub fn bad(at: Loc, msg: impl Into<String>) -> Self {
        CaseError::Bad { at, msg: msg.into() }
    }
    /// The location, when the error has one (every error from a case file does).
    pub fn loc(&self) -> Option<(String, u32, u32)> {
        match self {
            CaseError::Xml(e) => Some((e.file.clone(), e.line, e.col)),
            CaseError::Bad { at, .. } | CaseError::Unsupported { at, .. } => {
                Some((at.file.clone(), at.pos.line, at.pos.col))
            }
            CaseError::Io(_) => None,
        }
    }
}

/// Which stage cannot do a feature: generating particles, or simulating them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    Gencase,
    Solver,
}

/// A feature a case uses that rsph does not implement. Collected rather than thrown, so
/// `rsph info` can list all of them; the stage that needs it refuses to run.
#[derive(Debug, Clone)]
pub struct Unsupported {
    pub feature: String,
    pub at: Loc,
    pub stage: Stage,
}

impl fmt::Display for Unsupported {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let st = match self.stage {
            Stage::Gencase => "gencase",
            Stage::Solver => "solver",
        };
        write!(f, "unsupported: {} at {} ({}:{}:{}, needed by the {st})", self.feature, self.at.path, self.at.file, self.at.pos.line, self.at.pos.col)
    }
}

impl Unsupported {
    pub fn to_error(&self) -> CaseError {
        CaseError::Unsupported { at: self.at.clone(), feature: self.feature.clone() }
    }
}

/// A warning: the case is usable but something was odd (unknown key, obsolete option).
#[derive(Debug, Clone)]
pub struct Warning {
    pub at: Loc,
    pub msg: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "warning: {}: {}", self.at, self.msg)
    }
}
