//! A small XML tree with source positions, built on quick-xml.
//!
//! DualSPHysics case files are read as a tree (not streamed) because GenCase semantics need
//! random access (lists run by name, `<execution>` read after `<casedef>`), and every error
//! must name `file:line:column` and the element path. Real files are not always well formed in
//! the strict sense: comments before `<?xml`, stray text between elements, `key ="v"`. Those
//! are accepted; mismatched tags and bad attribute syntax are errors.

use std::fmt;
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// Where something is in the source file (1-based line and column).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Pos {
    pub line: u32,
    pub col: u32,
}

#[derive(Debug, Clone)]
pub struct Attr {
    pub name: String,
    pub value: String,
}

/// One element. Elements and attributes whose names start with `_` are kept (GenCase copies
/// them to its output xml) but every accessor skips them: that is how users comment out.
#[derive(Debug, Clone)]
pub struct Element {
    pub name: String,
    pub attrs: Vec<Attr>,
    pub children: Vec<Element>,
    pub text: String,
    pub pos: Pos,
    /// Slash-separated path from the root with a 1-based index among same-named siblings
    /// where there is more than one, e.g. `case/casedef/geometry/commands/mainlist/drawbox[2]`.
    pub path: String,
}

/// An XML syntax or structure error with its place in the file.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{file}:{line}:{col}: {msg}")]
pub struct XmlError {
    pub file: String,
    pub line: u32,
    pub col: u32,
    pub msg: String,
}

pub fn is_hidden(name: &str) -> bool {
    name.starts_with('_')
}

impl Element {
    /// Visible children (not `_`-prefixed).
    pub fn elements(&self) -> impl Iterator<Item = &Element> {
        self.children.iter().filter(|c| !is_hidden(&c.name))
    }
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.elements().find(|c| c.name.eq_ignore_ascii_case(name))
    }
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.elements().filter(move |c| c.name.eq_ignore_ascii_case(name))
    }
    /// Attribute value by (case-insensitive) name; hidden attributes are never returned.
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|a| !is_hidden(&a.name) && a.name.eq_ignore_ascii_case(name))
            .map(|a| a.value.as_str())
    }
    pub fn has_attr(&self, name: &str) -> bool {
        self.attr(name).is_some()
    }
    /// Text content with surrounding whitespace removed.
    pub fn text_trim(&self) -> &str {
        self.text.trim()
    }
}

/// A parsed document: the root element plus the file it came from (for messages).
#[derive(Debug, Clone)]
pub struct Document {
    pub file: PathBuf,
    pub root: Element,
}

impl Document {
    pub fn load(path: &Path) -> Result<Document, XmlError> {
        let bytes = std::fs::read(path).map_err(|e| XmlError {
            file: path.display().to_string(),
            line: 0,
            col: 0,
            msg: format!("cannot read file: {e}"),
        })?;
        let text = String::from_utf8_lossy(&bytes);
        Self::parse(&text, path)
    }

    pub fn parse(text: &str, file: &Path) -> Result<Document, XmlError> {
        let root = parse_tree(text, &file.display().to_string())?;
        Ok(Document { file: file.to_path_buf(), root })
    }
}

/// Deepest element nesting accepted. Case files nest about 10 levels; the bound keeps a hostile
/// file from overflowing the stack in the recursive walks (paths, drop) and from making the
/// paths, which repeat every ancestor's name, grow with the square of the depth.
pub const MAX_DEPTH: usize = 256;

/// Byte offset → (line, column), both 1-based; columns count characters.
struct LineIndex<'a> {
    text: &'a str,
    starts: Vec<usize>,
    /// The last offset asked for and its 0-based column: elements come in file order, so
    /// counting on from there keeps a file written on one line linear, not quadratic.
    last: std::cell::Cell<(usize, usize)>,
}

impl<'a> LineIndex<'a> {
    fn new(text: &'a str) -> Self {
        let mut starts = vec![0];
        starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        LineIndex { text, starts, last: std::cell::Cell::new((0, 0)) }
    }
    fn pos(&self, offset: usize) -> Pos {
        let offset = offset.min(self.text.len());
        let line = self.starts.partition_point(|&s| s <= offset).max(1);
        let start = self.starts[line - 1];
        let (at, at_col) = self.last.get();
        let on = (start..=offset).contains(&at).then(|| self.text.get(at..offset)).flatten();
        let col = match on {
            Some(s) => at_col + s.chars().count(),
            None => self.text.get(start..offset).map(|s| s.chars().count()).unwrap_or(offset - start),
        };
        self.last.set((offset, col));
        Pos { line: line as u32, col: col as u32 + 1 }
    }
}

fn parse_tree(text: &str, file: &str) -> Result<Element, XmlError> {
    let lines = LineIndex::new(text);
    let err = |offset: usize, msg: String| {
        let p = lines.pos(offset);
        XmlError { file: file.to_string(), line: p.line, col: p.col, msg }
    };
    let mut reader = Reader::from_str(text);
    reader.config_mut().trim_text(false);
    reader.config_mut().check_end_names = true;

    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    loop {
        let start = reader.buffer_position() as usize;
        let ev = reader
            .read_event()
            .map_err(|e| err(reader.error_position() as usize, format!("XML syntax error: {e}")))?;
        // The event's own text begins after any leading whitespace the reader skipped.
        let tag_at = text
            .get(start..)
            .and_then(|s| s.find('<').map(|i| start + i))
            .unwrap_or(start);
        match ev {
            Event::Start(e) | Event::Empty(e) if root.is_some() && stack.is_empty() => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                return Err(err(tag_at, format!("second root element <{name}>")));
            }
            Event::Start(e) | Event::Empty(e) if stack.len() >= MAX_DEPTH => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                return Err(err(tag_at, format!("<{name}> is nested deeper than {MAX_DEPTH} levels")));
            }
            Event::Start(e) => {
                let el = open_element(&e, lines.pos(tag_at)).map_err(|m| err(tag_at, m))?;
                stack.push(el);
            }
            Event::Empty(e) => {
                let el = open_element(&e, lines.pos(tag_at)).map_err(|m| err(tag_at, m))?;
                close_element(el, &mut stack, &mut root);
            }
            Event::End(_) => match stack.pop() {
                Some(el) => close_element(el, &mut stack, &mut root),
                None => return Err(err(tag_at, "closing tag without an opening tag".into())),
            },
            Event::Text(t) => {
                if let Some(top) = stack.last_mut() {
                    let s = t.unescape().map_err(|e| err(start, format!("bad text: {e}")))?;
                    top.text.push_str(&s);
                }
            }
            Event::CData(t) => {
                if let Some(top) = stack.last_mut() {
                    top.text.push_str(&String::from_utf8_lossy(&t));
                }
            }
            Event::Eof => break,
            // Declarations, comments, processing instructions and doctypes carry nothing
            // a case needs; a comment before `<?xml` is accepted here on purpose.
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(err(text.len(), format!("end of file inside <{}> opened at line {}", open.name, open.pos.line)));
    }
    let mut root = root.ok_or_else(|| err(0, "no root element".into()))?;
    tidy_paths(&mut root);
    Ok(root)
}

fn open_element(e: &BytesStart, pos: Pos) -> Result<Element, String> {
    let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let mut attrs = Vec::new();
    // Duplicates are found with a set: quick-xml's own check compares each key with every
    // earlier one, quadratic in the attributes of one element.
    let mut keys = std::collections::HashSet::new();
    for a in e.attributes().with_checks(false) {
        let a = a.map_err(|x| format!("bad attribute in <{name}>: {x}"))?;
        if !keys.insert(a.key.into_inner()) {
            return Err(format!("bad attribute in <{name}>: duplicated attribute {:?}", String::from_utf8_lossy(a.key.as_ref())));
        }
        let an = String::from_utf8_lossy(a.key.as_ref()).trim().to_string();
        let v = a
            .unescape_value()
            .map_err(|x| format!("bad attribute value in <{name}>: {x}"))?
            .into_owned();
        attrs.push(Attr { name: an, value: v });
    }
    Ok(Element { name, attrs, children: Vec::new(), text: String::new(), pos, path: String::new() })
}

fn close_element(el: Element, stack: &mut Vec<Element>, root: &mut Option<Element>) {
    match stack.last_mut() {
        Some(parent) => parent.children.push(el),
        None => *root = Some(el),
    }
}

/// Fills in element paths once the tree is complete: an index is added only where siblings
/// share a name, so paths read `case/casedef/geometry`, not `case[1]/casedef[1]/geometry[1]`.
fn tidy_paths(el: &mut Element) {
    fn walk(el: &mut Element, prefix: &str) {
        // Counted once per name: a count per child would be quadratic in the number of siblings.
        let mut count: std::collections::HashMap<String, usize> = Default::default();
        for c in &el.children {
            *count.entry(c.name.clone()).or_insert(0) += 1;
        }
        let mut seen: std::collections::HashMap<String, usize> = Default::default();
        for c in el.children.iter_mut() {
            let n = count[&c.name];
            let k = seen.entry(c.name.clone()).or_insert(0);
            *k += 1;
            c.path = if n > 1 { format!("{prefix}/{}[{}]", c.name, k) } else { format!("{prefix}/{}", c.name) };
            let p = c.path.clone();
            walk(c, &p);
        }
    }
    let p = el.name.clone();
    el.path = p.clone();
    walk(el, &p);
}

impl fmt::Display for Pos {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.col)
    }
}

/// Writes a tree back as XML with 4-space indentation (GenCase's output style), keeping
/// hidden `_` elements and attributes as GenCase does.
pub fn write_element(out: &mut String, el: &Element, depth: usize) {
    let ind = "    ".repeat(depth);
    out.push_str(&ind);
    out.push('<');
    out.push_str(&el.name);
    for a in &el.attrs {
        out.push(' ');
        out.push_str(&a.name);
        out.push_str("=\"");
        out.push_str(&escape(&a.value));
        out.push('"');
    }
    let text = el.text.trim();
    if el.children.is_empty() && text.is_empty() {
        out.push_str(" />\n");
        return;
    }
    out.push('>');
    if el.children.is_empty() {
        out.push_str(&escape(text));
    } else {
        out.push('\n');
        if !text.is_empty() {
            out.push_str(&ind);
            out.push_str("    ");
            out.push_str(&escape(text));
            out.push('\n');
        }
        for c in &el.children {
            write_element(out, c, depth + 1);
        }
        out.push_str(&ind);
    }
    out.push_str("</");
    out.push_str(&el.name);
    out.push_str(">\n");
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Element, XmlError> {
        parse_tree(s, "t.xml")
    }

    #[test]
    fn accepts_real_file_oddities() {
        let s = "<!-- made by hand -->\n<?xml version=\"1.0\"?>\n<case>\n  <execution>\n    <parameters>\n   stray text\n      <parameter key =\"TimeMax\" value=\"1\"/>\n      <_parameter key=\"X\" value=\"2\"/>\n    </parameters>\n  </execution>\n</case>";
        let root = parse(s).unwrap();
        let p = root.child("execution").unwrap().child("parameters").unwrap();
        let params: Vec<_> = p.elements().collect();
        assert_eq!(params.len(), 1, "the _parameter must be hidden");
        assert_eq!(params[0].attr("key"), Some("TimeMax"));
        assert_eq!(params[0].pos, Pos { line: 7, col: 7 });
        assert_eq!(params[0].path, "case/execution/parameters/parameter");
    }

    #[test]
    fn syntax_errors_have_positions() {
        let e = parse("<case>\n  <a>\n  </b>\n</case>").unwrap_err();
        assert_eq!(e.line, 3, "{e}");
        let e = parse("<case>\n  <a x=\"1></a>\n</case>").unwrap_err();
        assert!(e.line >= 2, "{e}");
        let e = parse("<case>\n <a>").unwrap_err();
        assert!(e.msg.contains("end of file"), "{e}");
    }

    #[test]
    fn nesting_is_bounded() {
        let deep = |n: usize, leaf: &str| format!("{}{leaf}{}", "<a>".repeat(n), "</a>".repeat(n));
        assert!(parse(&deep(MAX_DEPTH, "")).is_ok());
        assert!(parse(&deep(MAX_DEPTH - 1, "<b/>")).is_ok());
        for s in [deep(MAX_DEPTH + 1, ""), deep(MAX_DEPTH, "<b/>"), deep(100_000, ""), "<a>".repeat(100_000)] {
            let e = parse(&s).unwrap_err();
            assert!(e.msg.contains("nested deeper"), "{e}");
        }
    }

    #[test]
    fn many_attributes_and_siblings_parse_in_linear_time() {
        let attrs: String = (0..100_000).map(|i| format!(" a{i}=\"1\"")).collect();
        let t = std::time::Instant::now();
        assert_eq!(parse(&format!("<case{attrs}/>")).unwrap().attrs.len(), 100_000);
        assert_eq!(parse(&format!("<case>{}</case>", "<a/>".repeat(100_000))).unwrap().children.len(), 100_000);
        assert!(t.elapsed().as_secs_f64() < 2.0, "{:?}", t.elapsed());
        let e = parse("<case a=\"1\" b=\"2\" a=\"3\"/>").unwrap_err();
        assert!(e.msg.contains("duplicated attribute \"a\""), "{e}");
    }

    #[test]
    fn sibling_paths_are_indexed() {
        let root = parse("<c><b/><b/><d/></c>").unwrap();
        let paths: Vec<_> = root.children.iter().map(|c| c.path.as_str()).collect();
        assert_eq!(paths, ["c/b[1]", "c/b[2]", "c/d"]);
    }

    #[test]
    fn write_then_parse_keeps_tree() {
        let src = "<case a=\"1 &amp; 2\"><x _h=\"3\">t</x><_y/><z/></case>";
        let root = parse(src).unwrap();
        let mut out = String::new();
        write_element(&mut out, &root, 0);
        let again = parse(&out).unwrap();
        assert_eq!(again.attr("a"), Some("1 & 2"));
        assert_eq!(again.children.len(), 3);
        assert_eq!(again.children[0].text, "t");
        assert_eq!(again.children[0].attrs[0].name, "_h");
    }

    proptest::proptest! {
        #[test]
        fn random_and_truncated_never_panic(s in ".{0,300}", cut in 0usize..2000) {
            let _ = parse(&s);
            let real = include_str!("../../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
            let mut c = cut.min(real.len());
            while !real.is_char_boundary(c) { c -= 1; }
            let _ = parse(&real[..c]);
        }
    }
}
