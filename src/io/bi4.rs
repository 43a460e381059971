//! JBinaryData (`.bi4`, `.ibi4`, `.obi4`) reader and writer: the generic tree of items, values and arrays
//! (spec §5.1–§5.3). The particle-level view of these files lives in [`super::partdata`].
//!
//! The reader treats every byte as untrusted: each length is checked against the bytes that remain before
//! anything is allocated, nesting depth is bounded, and every failure is a [`Bi4Error`] naming the file, the
//! byte offset and what was wrong. It never panics.
//!
//! The writer emits exactly the layout DualSPHysics v5.4 writes (little-endian, 32-bit counts), so a file read
//! and written back is byte-identical to the original (checked against GenCase and solver files in the tests).

use std::path::Path;

use thiserror::Error;

/// Validation strings that open an item definition, a values block and an array definition (spec §5.3).
const ITEM_MARK: &str = "\nITEM\n";
const VALUES_MARK: &str = "\nVALUES";
const ARRAY_MARK: &str = "\nARRAY";
/// Fixed header size and the part of the title every reader checks (spec §5.2).
const HEADER_SIZE: usize = 64;
const TITLE_MAGIC: &[u8] = b"#FileJBD ";
/// Bytes 0..58 hold the space-padded title; byte 58 is `\n`, byte 59 is 0.
const TITLE_LEN: usize = 58;
/// Real files nest at most 3 levels (Part_Head: root / MkBlocks / MkBlock_NNN). The bound only exists so that
/// a corrupt file cannot recurse until the stack overflows.
const MAX_DEPTH: usize = 64;

/// Type codes (`TpData`, spec §5.1).
mod tp {
    pub const TEXT: i32 = 1;
    pub const BOOL: i32 = 2;
    pub const CHAR: i32 = 3;
    pub const UCHAR: i32 = 4;
    pub const SHORT: i32 = 5;
    pub const USHORT: i32 = 6;
    pub const INT: i32 = 7;
    pub const UINT: i32 = 8;
    pub const LLONG: i32 = 9;
    pub const ULLONG: i32 = 10;
    pub const FLOAT: i32 = 11;
    pub const DOUBLE: i32 = 12;
    pub const INT3: i32 = 20;
    pub const UINT3: i32 = 21;
    pub const FLOAT3: i32 = 22;
    pub const DOUBLE3: i32 = 23;
}

/// Everything that can go wrong reading or writing a JBinaryData file. `file` is the path (or `<memory>`).
#[derive(Debug, Error)]
pub enum Bi4Error {
    // The io error is in the message and not a #[source]: `{:#}` would print it twice.
    #[error("{file}: {err}")]
    Io { file: String, err: std::io::Error },
    #[error("{file}: not a JBinaryData file: it starts with {found:?} instead of \"#FileJBD \"")]
    BadMagic { file: String, found: String },
    #[error("{file}: file code is {found:?}, expected {expected:?}")]
    WrongCode {
        file: String,
        found: String,
        expected: String,
    },
    #[error("{file}: byte-order byte {byte} at offset 60 marks a big-endian file, which is not supported")]
    BigEndian { file: String, byte: u8 },
    #[error(
        "{file}: truncated at offset {offset}: {what} needs {need} bytes but only {avail} remain"
    )]
    Truncated {
        file: String,
        offset: usize,
        what: String,
        need: u64,
        avail: usize,
    },
    #[error("{file}: at offset {offset}: {what} declares {declared} bytes but its content is {actual} bytes")]
    SizeMismatch {
        file: String,
        offset: usize,
        what: String,
        declared: u64,
        actual: u64,
    },
    #[error("{file}: at offset {offset}: unknown data type code {code} for {what}")]
    BadType {
        file: String,
        offset: usize,
        code: i32,
        what: String,
    },
    #[error("{file}: at offset {offset}: {msg}")]
    Format {
        file: String,
        offset: usize,
        msg: String,
    },
    /// The tree is well formed but does not hold what a particle-level reader needs.
    #[error("{file}: {msg}")]
    Content { file: String, msg: String },
    #[error("{file}: cannot write: {msg}")]
    Encode { file: String, msg: String },
}

pub type Result<T> = std::result::Result<T, Bi4Error>;

/// A named scalar of an item (spec §5.3 Values block).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Text(String),
    Bool(bool),
    Char(i8),
    Uchar(u8),
    Short(i16),
    Ushort(u16),
    Int(i32),
    Uint(u32),
    Llong(i64),
    Ullong(u64),
    Float(f32),
    Double(f64),
    Int3([i32; 3]),
    Uint3([u32; 3]),
    Float3([f32; 3]),
    Double3([f64; 3]),
}

impl Value {
    pub fn type_code(&self) -> i32 {
        match self {
            Value::Text(_) => tp::TEXT,
            Value::Bool(_) => tp::BOOL,
            Value::Char(_) => tp::CHAR,
            Value::Uchar(_) => tp::UCHAR,
            Value::Short(_) => tp::SHORT,
            Value::Ushort(_) => tp::USHORT,
            Value::Int(_) => tp::INT,
            Value::Uint(_) => tp::UINT,
            Value::Llong(_) => tp::LLONG,
            Value::Ullong(_) => tp::ULLONG,
            Value::Float(_) => tp::FLOAT,
            Value::Double(_) => tp::DOUBLE,
            Value::Int3(_) => tp::INT3,
            Value::Uint3(_) => tp::UINT3,
            Value::Float3(_) => tp::FLOAT3,
            Value::Double3(_) => tp::DOUBLE3,
        }
    }

    /// Short type name for messages ("Uint", "Double3", ...).
    pub fn type_name(&self) -> &'static str {
        type_name(self.type_code())
    }

    /// Any integer type, if the value fits in i64.
    pub fn as_i64(&self) -> Option<i64> {
        Some(match *self {
            Value::Char(v) => v.into(),
            Value::Uchar(v) => v.into(),
            Value::Short(v) => v.into(),
            Value::Ushort(v) => v.into(),
            Value::Int(v) => v.into(),
            Value::Uint(v) => v.into(),
            Value::Llong(v) => v,
            Value::Ullong(v) => i64::try_from(v).ok()?,
            _ => return None,
        })
    }

    /// Any integer type, if the value is non-negative (e.g. a `Uint` count read where `Ullong` is expected).
    pub fn as_u64(&self) -> Option<u64> {
        match *self {
            Value::Ullong(v) => Some(v),
            _ => u64::try_from(self.as_i64()?).ok(),
        }
    }

    pub fn as_u32(&self) -> Option<u32> {
        u32::try_from(self.as_u64()?).ok()
    }

    pub fn as_i32(&self) -> Option<i32> {
        i32::try_from(self.as_i64()?).ok()
    }

    /// Float, Double, or an integer of at most 32 bits (all exactly representable in f64).
    pub fn as_f64(&self) -> Option<f64> {
        Some(match *self {
            Value::Float(v) => v.into(),
            Value::Double(v) => v,
            Value::Char(v) => v.into(),
            Value::Uchar(v) => v.into(),
            Value::Short(v) => v.into(),
            Value::Ushort(v) => v.into(),
            Value::Int(v) => v.into(),
            Value::Uint(v) => v.into(),
            _ => return None,
        })
    }

    /// Bool, or an integer read C-style (older DualSPHysics files kept some flags, e.g. `PeriActive`, as int).
    pub fn as_bool(&self) -> Option<bool> {
        match *self {
            Value::Bool(b) => Some(b),
            _ => self.as_i64().map(|v| v != 0),
        }
    }

    pub fn as_text(&self) -> Option<&str> {
        match self {
            Value::Text(s) => Some(s),
            _ => None,
        }
    }

    /// Double3, or a Float3/Int3/Uint3 widened to f64.
    pub fn as_f64x3(&self) -> Option<[f64; 3]> {
        match *self {
            Value::Double3(v) => Some(v),
            Value::Float3(v) => Some(v.map(f64::from)),
            Value::Int3(v) => Some(v.map(f64::from)),
            Value::Uint3(v) => Some(v.map(f64::from)),
            _ => None,
        }
    }

    /// Float3 only: a Double3 is not narrowed silently.
    pub fn as_f32x3(&self) -> Option<[f32; 3]> {
        match *self {
            Value::Float3(v) => Some(v),
            _ => None,
        }
    }
}

/// The elements of an array (spec §5.3 Arrays). Bool elements are stored as i32 0/1; Text as one string each.
#[derive(Debug, Clone, PartialEq)]
pub enum ArrayData {
    Text(Vec<String>),
    Bool(Vec<bool>),
    Char(Vec<i8>),
    Uchar(Vec<u8>),
    Short(Vec<i16>),
    Ushort(Vec<u16>),
    Int(Vec<i32>),
    Uint(Vec<u32>),
    Llong(Vec<i64>),
    Ullong(Vec<u64>),
    Float(Vec<f32>),
    Double(Vec<f64>),
    Int3(Vec<[i32; 3]>),
    Uint3(Vec<[u32; 3]>),
    Float3(Vec<[f32; 3]>),
    Double3(Vec<[f64; 3]>),
}

impl ArrayData {
    pub fn len(&self) -> usize {
        match self {
            ArrayData::Text(v) => v.len(),
            ArrayData::Bool(v) => v.len(),
            ArrayData::Char(v) => v.len(),
            ArrayData::Uchar(v) => v.len(),
            ArrayData::Short(v) => v.len(),
            ArrayData::Ushort(v) => v.len(),
            ArrayData::Int(v) => v.len(),
            ArrayData::Uint(v) => v.len(),
            ArrayData::Llong(v) => v.len(),
            ArrayData::Ullong(v) => v.len(),
            ArrayData::Float(v) => v.len(),
            ArrayData::Double(v) => v.len(),
            ArrayData::Int3(v) => v.len(),
            ArrayData::Uint3(v) => v.len(),
            ArrayData::Float3(v) => v.len(),
            ArrayData::Double3(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn type_code(&self) -> i32 {
        match self {
            ArrayData::Text(_) => tp::TEXT,
            ArrayData::Bool(_) => tp::BOOL,
            ArrayData::Char(_) => tp::CHAR,
            ArrayData::Uchar(_) => tp::UCHAR,
            ArrayData::Short(_) => tp::SHORT,
            ArrayData::Ushort(_) => tp::USHORT,
            ArrayData::Int(_) => tp::INT,
            ArrayData::Uint(_) => tp::UINT,
            ArrayData::Llong(_) => tp::LLONG,
            ArrayData::Ullong(_) => tp::ULLONG,
            ArrayData::Float(_) => tp::FLOAT,
            ArrayData::Double(_) => tp::DOUBLE,
            ArrayData::Int3(_) => tp::INT3,
            ArrayData::Uint3(_) => tp::UINT3,
            ArrayData::Float3(_) => tp::FLOAT3,
            ArrayData::Double3(_) => tp::DOUBLE3,
        }
    }

    /// Short type name for messages ("Uint", "Float3", ...).
    pub fn type_name(&self) -> &'static str {
        type_name(self.type_code())
    }
}

fn type_name(code: i32) -> &'static str {
    match code {
        tp::TEXT => "Text",
        tp::BOOL => "Bool",
        tp::CHAR => "Char",
        tp::UCHAR => "Uchar",
        tp::SHORT => "Short",
        tp::USHORT => "Ushort",
        tp::INT => "Int",
        tp::UINT => "Uint",
        tp::LLONG => "Llong",
        tp::ULLONG => "Ullong",
        tp::FLOAT => "Float",
        tp::DOUBLE => "Double",
        tp::INT3 => "Int3",
        tp::UINT3 => "Uint3",
        tp::FLOAT3 => "Float3",
        tp::DOUBLE3 => "Double3",
        _ => "unknown",
    }
}

/// Element size in the file (spec §5.1); `None` for Text (variable) and unknown codes.
fn elem_size(code: i32) -> Option<usize> {
    Some(match code {
        tp::CHAR | tp::UCHAR => 1,
        tp::SHORT | tp::USHORT => 2,
        tp::BOOL | tp::INT | tp::UINT | tp::FLOAT => 4,
        tp::LLONG | tp::ULLONG | tp::DOUBLE => 8,
        tp::INT3 | tp::UINT3 | tp::FLOAT3 => 12,
        tp::DOUBLE3 => 24,
        _ => return None,
    })
}

/// A named array of an item.
#[derive(Debug, Clone, PartialEq)]
pub struct Array {
    pub name: String,
    pub hide: bool,
    pub data: ArrayData,
}

impl Array {
    pub fn new(name: impl Into<String>, data: ArrayData) -> Self {
        Array {
            name: name.into(),
            hide: false,
            data,
        }
    }
}

/// One node of the tree (spec §5.3). Values, arrays and children keep file order; look them up by name.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    pub name: String,
    pub hide: bool,
    pub hidevalues: bool,
    /// printf formats used by DualSPHysics only for XML dumps; kept so a rewrite is byte-identical.
    pub fmtfloat: String,
    pub fmtdouble: String,
    pub values: Vec<(String, Value)>,
    pub arrays: Vec<Array>,
    pub items: Vec<Item>,
}

impl Item {
    /// An empty visible item with the DualSPHysics default formats `%.7E` / `%.15E`.
    pub fn new(name: impl Into<String>) -> Self {
        Item {
            name: name.into(),
            hide: false,
            hidevalues: false,
            fmtfloat: "%.7E".into(),
            fmtdouble: "%.15E".into(),
            values: Vec::new(),
            arrays: Vec::new(),
            items: Vec::new(),
        }
    }

    pub fn value(&self, name: &str) -> Option<&Value> {
        self.values.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }

    /// Replaces the value called `name`, or appends it (file order = insertion order).
    pub fn set_value(&mut self, name: impl Into<String>, value: Value) {
        let name = name.into();
        match self.values.iter_mut().find(|(n, _)| *n == name) {
            Some(slot) => slot.1 = value,
            None => self.values.push((name, value)),
        }
    }

    /// Builder form of [`Item::set_value`].
    pub fn with_value(mut self, name: impl Into<String>, value: Value) -> Self {
        self.set_value(name, value);
        self
    }

    pub fn array(&self, name: &str) -> Option<&Array> {
        self.arrays.iter().find(|a| a.name == name)
    }

    pub fn child(&self, name: &str) -> Option<&Item> {
        self.items.iter().find(|i| i.name == name)
    }

    pub fn get_text(&self, name: &str) -> Option<&str> {
        self.value(name)?.as_text()
    }
    pub fn get_bool(&self, name: &str) -> Option<bool> {
        self.value(name)?.as_bool()
    }
    pub fn get_i32(&self, name: &str) -> Option<i32> {
        self.value(name)?.as_i32()
    }
    pub fn get_u32(&self, name: &str) -> Option<u32> {
        self.value(name)?.as_u32()
    }
    pub fn get_u64(&self, name: &str) -> Option<u64> {
        self.value(name)?.as_u64()
    }
    pub fn get_i64(&self, name: &str) -> Option<i64> {
        self.value(name)?.as_i64()
    }
    pub fn get_f64(&self, name: &str) -> Option<f64> {
        self.value(name)?.as_f64()
    }
    pub fn get_f64x3(&self, name: &str) -> Option<[f64; 3]> {
        self.value(name)?.as_f64x3()
    }
    pub fn get_f32x3(&self, name: &str) -> Option<[f32; 3]> {
        self.value(name)?.as_f32x3()
    }
}

/// A whole file: its code and the root item followed by any appended items (PartInfo/PartOut, spec §5.5).
#[derive(Debug, Clone, PartialEq)]
pub struct Bi4File {
    pub code: String,
    /// Always true for a file that was read: big-endian files are refused (spec §5.1).
    pub little_endian: bool,
    pub items: Vec<Item>,
}

impl Bi4File {
    /// The first item (every valid file has one).
    pub fn root(&self) -> Option<&Item> {
        self.items.first()
    }
}

/// Reads a file; `expected_code` (e.g. `"JPartDataBi4"`) is checked against the header when given.
pub fn read_file(path: impl AsRef<Path>, expected_code: Option<&str>) -> Result<Bi4File> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|err| Bi4Error::Io { file: file.clone(), err })?;
    parse(&bytes, &file, expected_code)
}

/// Parses an in-memory file; errors name the file `<memory>`.
pub fn read_bytes(bytes: &[u8], expected_code: Option<&str>) -> Result<Bi4File> {
    parse(bytes, "<memory>", expected_code)
}

/// Encodes header + items (little-endian, 32-bit counts), the layout of every real v5.4 file.
pub fn to_bytes(code: &str, items: &[Item]) -> Result<Vec<u8>> {
    encode(code, items, "<memory>")
}

/// Writes header + items atomically (`<path>.tmp`, then rename; see [`super::write_atomic`]).
/// The file is encoded as it is written, piece by piece (the metadata, then each array), so a
/// Part never sits in memory a second time as bytes.
pub fn write_file(path: impl AsRef<Path>, code: &str, items: &[Item]) -> Result<()> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let mut msg = None;
    let written = super::write_atomic(path, |w| {
        let mut sink = |b: &mut Vec<u8>| -> std::io::Result<()> {
            w.write_all(b)?;
            b.clear();
            Ok(())
        };
        match encode_with(code, items, &mut sink) {
            Ok(()) => Ok(()),
            Err(EncFail::Io(e)) => Err(e),
            Err(EncFail::Msg(m)) => {
                msg = Some(m);
                Err(std::io::Error::other("encoding failed"))
            }
        }
    });
    match (written, msg) {
        (_, Some(msg)) => Err(Bi4Error::Encode { file, msg }),
        (Err(err), None) => Err(Bi4Error::Io { file, err }),
        (Ok(()), None) => Ok(()),
    }
}

// ------------------------------------------------------------------------------------------------------------
// Little-endian scalars

/// Fixed-size little-endian element: decoding from exactly `N` bytes and appending its bytes.
trait Le: Sized + Copy {
    const N: usize;
    /// `b` holds at least `N` bytes (callers slice with checked lengths).
    fn from_le(b: &[u8]) -> Self;
    fn put(self, out: &mut Vec<u8>);
}

macro_rules! le_scalar {
    ($($t:ty),*) => {$(
        impl Le for $t {
            const N: usize = std::mem::size_of::<$t>();
            fn from_le(b: &[u8]) -> Self {
                let mut a = [0u8; std::mem::size_of::<$t>()];
                a.copy_from_slice(&b[..Self::N]);
                <$t>::from_le_bytes(a)
            }
            fn put(self, out: &mut Vec<u8>) {
                out.extend_from_slice(&self.to_le_bytes());
            }
        }
    )*};
}
le_scalar!(i8, u8, i16, u16, i32, u32, i64, u64, f32, f64);

impl<T: Le> Le for [T; 3] {
    const N: usize = 3 * T::N;
    fn from_le(b: &[u8]) -> Self {
        [
            T::from_le(b),
            T::from_le(&b[T::N..]),
            T::from_le(&b[2 * T::N..]),
        ]
    }
    fn put(self, out: &mut Vec<u8>) {
        self.into_iter().for_each(|v| v.put(out));
    }
}

/// Decodes a block whose length the caller has checked to be a multiple of `T::N`.
fn decode<T: Le>(data: &[u8]) -> Vec<T> {
    data.chunks_exact(T::N).map(T::from_le).collect()
}

// ------------------------------------------------------------------------------------------------------------
// Reader

fn parse(bytes: &[u8], file: &str, expected_code: Option<&str>) -> Result<Bi4File> {
    let mut r = Reader {
        buf: bytes,
        pos: 0,
        si64: false,
        file,
    };
    let head = r.take(HEADER_SIZE as u64, "the 64-byte file header")?;
    if &head[..TITLE_MAGIC.len()] != TITLE_MAGIC {
        return Err(Bi4Error::BadMagic {
            file: file.into(),
            found: String::from_utf8_lossy(&head[..TITLE_MAGIC.len()]).into_owned(),
        });
    }
    let title = &head[TITLE_MAGIC.len()..TITLE_LEN];
    if !title.iter().all(|&c| is_code_char(c)) {
        return Err(r.format_err(
            TITLE_MAGIC.len(),
            "the file code in the title is not printable ASCII".into(),
        ));
    }
    let code = String::from_utf8_lossy(title)
        .trim_end_matches(' ')
        .to_string();
    if let Some(exp) = expected_code {
        if code != exp {
            return Err(Bi4Error::WrongCode {
                file: file.into(),
                found: code,
                expected: exp.into(),
            });
        }
    }
    // Byte 60: 0 little / 1 big endian, +10 when counts are 64-bit; byte 61 repeats the si64 flag (spec §5.2).
    let (order, size_flag) = (head[60], head[61]);
    if order % 10 == 1 {
        return Err(Bi4Error::BigEndian {
            file: file.into(),
            byte: order,
        });
    }
    if order % 10 != 0 || order > 10 || size_flag > 1 {
        return Err(r.format_err(
            60,
            format!("invalid byte-order/si64 bytes {order}, {size_flag}"),
        ));
    }
    r.si64 = order >= 10 || size_flag == 1;

    let mut items = Vec::new();
    while r.pos < bytes.len() {
        items.push(r.item(0)?);
    }
    if items.is_empty() {
        return Err(r.format_err(HEADER_SIZE, "the file holds no root item".into()));
    }
    Ok(Bi4File {
        code,
        little_endian: true,
        items,
    })
}

struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
    si64: bool,
    file: &'a str,
}

impl<'a> Reader<'a> {
    fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }

    fn format_err(&self, offset: usize, msg: String) -> Bi4Error {
        Bi4Error::Format {
            file: self.file.into(),
            offset,
            msg,
        }
    }

    /// `Truncated` unless at least `n` bytes remain (checked before anything of that size is allocated).
    fn ensure(&self, n: u64, what: &str) -> Result<usize> {
        match usize::try_from(n) {
            Ok(n) if n <= self.remaining() => Ok(n),
            _ => Err(Bi4Error::Truncated {
                file: self.file.into(),
                offset: self.pos,
                what: what.into(),
                need: n,
                avail: self.remaining(),
            }),
        }
    }

    /// The next `n` bytes. All reads go through here.
    fn take(&mut self, n: u64, what: &str) -> Result<&'a [u8]> {
        let n = self.ensure(n, what)?;
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    fn bad_type(&self, offset: usize, code: i32, what: String) -> Bi4Error {
        Bi4Error::BadType {
            file: self.file.into(),
            offset,
            code,
            what,
        }
    }

    fn read<T: Le>(&mut self, what: &str) -> Result<T> {
        Ok(T::from_le(self.take(T::N as u64, what)?))
    }

    /// An array count or data size: u64 in si64 files, u32 otherwise.
    fn count(&mut self, what: &str) -> Result<u64> {
        if self.si64 {
            self.read::<u64>(what)
        } else {
            Ok(self.read::<u32>(what)?.into())
        }
    }

    fn bool(&mut self, what: &str) -> Result<bool> {
        Ok(self.read::<i32>(what)? != 0)
    }

    fn string(&mut self, what: &str) -> Result<String> {
        let n = self.read::<u32>(what)?;
        Ok(latin1_or_utf8(self.take(n.into(), what)?))
    }

    fn marker(&mut self, mark: &str) -> Result<()> {
        let at = self.pos;
        let s = self.string("a validation marker")?;
        if s != mark {
            return Err(self.format_err(at, format!("expected marker {mark:?}, found {s:?}")));
        }
        Ok(())
    }

    /// Fails unless exactly `declared` bytes were consumed since `start` (the size fields of spec §5.3).
    fn check_size(&self, start: usize, declared: u64, what: &str) -> Result<()> {
        let actual = (self.pos - start) as u64;
        if actual != declared {
            return Err(Bi4Error::SizeMismatch {
                file: self.file.into(),
                offset: start,
                what: what.into(),
                declared,
                actual,
            });
        }
        Ok(())
    }

    fn item(&mut self, depth: usize) -> Result<Item> {
        if depth > MAX_DEPTH {
            return Err(self.format_err(
                self.pos,
                format!("items nested deeper than {MAX_DEPTH} levels"),
            ));
        }
        let def_size = self.read::<u32>("itemdef_size")?;
        let def_start = self.pos;
        self.ensure(def_size.into(), "the ItemDef block")?;
        self.marker(ITEM_MARK)?;
        let mut item = Item::new(self.string("item name")?);
        item.hide = self.bool("item hide")?;
        item.hidevalues = self.bool("item hidevalues")?;
        item.fmtfloat = self.string("item fmtfloat")?;
        item.fmtdouble = self.string("item fmtdouble")?;
        let narrays = self.read::<u32>("item narrays")?;
        let nitems = self.read::<u32>("item nitems")?;
        let values_size = self.read::<u32>("item values_size")?;
        self.check_size(
            def_start,
            def_size.into(),
            &format!("ItemDef of item {:?}", item.name),
        )?;

        if values_size > 0 {
            let start = self.pos;
            self.ensure(values_size.into(), "the Values block")?;
            self.marker(VALUES_MARK)?;
            let nvalues = self.read::<u32>("nvalues")?;
            for _ in 0..nvalues {
                let name = self.string("value name")?;
                let value = self.value(&name)?;
                item.values.push((name, value));
            }
            self.check_size(
                start,
                values_size.into(),
                &format!("Values block of item {:?}", item.name),
            )?;
        }
        // Loops push one element per successful read, so a corrupt count ends at the first truncation.
        for _ in 0..narrays {
            item.arrays.push(self.array()?);
        }
        for _ in 0..nitems {
            item.items.push(self.item(depth + 1)?);
        }
        Ok(item)
    }

    fn value(&mut self, name: &str) -> Result<Value> {
        let at = self.pos;
        let code = self.read::<i32>("value type")?;
        let what = "value payload";
        Ok(match code {
            tp::TEXT => Value::Text(self.string(what)?),
            tp::BOOL => Value::Bool(self.bool(what)?),
            tp::CHAR => Value::Char(self.read(what)?),
            tp::UCHAR => Value::Uchar(self.read(what)?),
            tp::SHORT => Value::Short(self.read(what)?),
            tp::USHORT => Value::Ushort(self.read(what)?),
            tp::INT => Value::Int(self.read(what)?),
            tp::UINT => Value::Uint(self.read(what)?),
            tp::LLONG => Value::Llong(self.read(what)?),
            tp::ULLONG => Value::Ullong(self.read(what)?),
            tp::FLOAT => Value::Float(self.read(what)?),
            tp::DOUBLE => Value::Double(self.read(what)?),
            tp::INT3 => Value::Int3(self.read(what)?),
            tp::UINT3 => Value::Uint3(self.read(what)?),
            tp::FLOAT3 => Value::Float3(self.read(what)?),
            tp::DOUBLE3 => Value::Double3(self.read(what)?),
            _ => return Err(self.bad_type(at, code, format!("value {name:?}"))),
        })
    }

    fn array(&mut self) -> Result<Array> {
        let def_size = self.read::<u32>("arraydef_size")?;
        let def_start = self.pos;
        self.marker(ARRAY_MARK)?;
        let name = self.string("array name")?;
        let hide = self.bool("array hide")?;
        let type_at = self.pos;
        let code = self.read::<i32>("array type")?;
        let count = self.count("array count")?;
        let size_at = self.pos;
        let datasize = self.count("array datasize")?;
        self.check_size(
            def_start,
            def_size.into(),
            &format!("ArrayDef of array {name:?}"),
        )?;

        let data_at = self.pos;
        if code == tp::TEXT {
            let block = self.take(datasize, "Text array data")?;
            let data = self.text_array(block, data_at, count, &name)?;
            return Ok(Array { name, hide, data });
        }
        let Some(esize) = elem_size(code) else {
            return Err(self.bad_type(type_at, code, format!("array {name:?}")));
        };
        let expected = count.saturating_mul(esize as u64);
        if expected != datasize {
            return Err(Bi4Error::SizeMismatch {
                file: self.file.into(),
                offset: size_at,
                what: format!("datasize of array {name:?} ({count} x {})", type_name(code)),
                declared: datasize,
                actual: expected,
            });
        }
        let d = self.take(datasize, "array data")?;
        let data = match code {
            tp::BOOL => ArrayData::Bool(decode::<i32>(d).into_iter().map(|v| v != 0).collect()),
            tp::CHAR => ArrayData::Char(decode(d)),
            tp::UCHAR => ArrayData::Uchar(d.to_vec()),
            tp::SHORT => ArrayData::Short(decode(d)),
            tp::USHORT => ArrayData::Ushort(decode(d)),
            tp::INT => ArrayData::Int(decode(d)),
            tp::UINT => ArrayData::Uint(decode(d)),
            tp::LLONG => ArrayData::Llong(decode(d)),
            tp::ULLONG => ArrayData::Ullong(decode(d)),
            tp::FLOAT => ArrayData::Float(decode(d)),
            tp::DOUBLE => ArrayData::Double(decode(d)),
            tp::INT3 => ArrayData::Int3(decode(d)),
            tp::UINT3 => ArrayData::Uint3(decode(d)),
            tp::FLOAT3 => ArrayData::Float3(decode(d)),
            tp::DOUBLE3 => ArrayData::Double3(decode(d)),
            _ => return Err(self.bad_type(type_at, code, format!("array {name:?}"))),
        };
        Ok(Array { name, hide, data })
    }

    /// `count` strings filling exactly the `datasize` bytes of `block`.
    fn text_array(
        &self,
        block: &'a [u8],
        offset: usize,
        count: u64,
        name: &str,
    ) -> Result<ArrayData> {
        // Each string needs at least its 4-byte length, which bounds a believable count.
        if count > (block.len() / 4) as u64 {
            return Err(self.format_err(
                offset,
                format!(
                    "Text array {name:?} claims {count} strings in {} bytes",
                    block.len()
                ),
            ));
        }
        let mut sub = Reader {
            buf: block,
            pos: 0,
            si64: self.si64,
            file: self.file,
        };
        let mut v = Vec::new();
        for _ in 0..count {
            v.push(sub.string("Text array element").map_err(|_| {
                self.format_err(
                    offset + sub.pos,
                    format!("Text array {name:?} overruns its datasize {}", block.len()),
                )
            })?);
        }
        if sub.pos != block.len() {
            return Err(Bi4Error::SizeMismatch {
                file: self.file.into(),
                offset,
                what: format!("datasize of Text array {name:?}"),
                declared: block.len() as u64,
                actual: sub.pos as u64,
            });
        }
        Ok(ArrayData::Text(v))
    }
}

/// File codes are identifiers: printable ASCII (the title is padded with spaces).
fn is_code_char(c: u8) -> bool {
    c.is_ascii_graphic() || c == b' '
}

/// Strings are raw bytes in the file (spec §5.1). DualSPHysics writes ASCII; anything that is not UTF-8 is
/// taken as Latin-1 (e.g. a Windows path) rather than rejected.
fn latin1_or_utf8(b: &[u8]) -> String {
    match std::str::from_utf8(b) {
        Ok(s) => s.to_owned(),
        Err(_) => b.iter().map(|&c| char::from(c)).collect(),
    }
}

// ------------------------------------------------------------------------------------------------------------
// Writer

fn encode(code: &str, items: &[Item], file: &str) -> Result<Vec<u8>> {
    let mut all = Vec::with_capacity(HEADER_SIZE + items.iter().map(estimate).sum::<usize>());
    let mut sink = |b: &mut Vec<u8>| -> std::io::Result<()> {
        all.append(b);
        Ok(())
    };
    match encode_with(code, items, &mut sink) {
        Ok(()) => Ok(all),
        Err(EncFail::Msg(msg)) => Err(Bi4Error::Encode { file: file.into(), msg }),
        Err(EncFail::Io(err)) => Err(Bi4Error::Io { file: file.into(), err }),
    }
}

/// Why an encoding stopped: the items do not fit the format, or the sink failed.
enum EncFail {
    Msg(String),
    Io(std::io::Error),
}

impl From<String> for EncFail {
    fn from(m: String) -> EncFail {
        EncFail::Msg(m)
    }
}

/// A sink takes the bytes encoded so far and empties the buffer.
type Sink<'a> = dyn FnMut(&mut Vec<u8>) -> std::io::Result<()> + 'a;

/// Encodes header + items into `sink`: called after the header and after every array.
fn encode_with(code: &str, items: &[Item], sink: &mut Sink) -> std::result::Result<(), EncFail> {
    let title = format!("#FileJBD {code}");
    if title.len() > TITLE_LEN || !code.bytes().all(is_code_char) {
        return Err(EncFail::Msg(format!("file code {code:?} does not fit the 58-byte header title")));
    }
    let mut out = Vec::with_capacity(HEADER_SIZE);
    out.extend_from_slice(title.as_bytes());
    out.resize(TITLE_LEN, b' ');
    // '\n', 0, byte order 0 (little-endian, no si64), si64 0, two unused bytes.
    out.extend_from_slice(&[b'\n', 0, 0, 0, 0, 0]);
    for it in items {
        put_item(&mut out, it, sink)?;
    }
    sink(&mut out).map_err(EncFail::Io)
}

/// Rough byte size of an item, to size the output buffer once.
fn estimate(it: &Item) -> usize {
    let arrays: usize = it
        .arrays
        .iter()
        .map(|a| 64 + a.data.len() * elem_size(a.data.type_code()).unwrap_or(16))
        .sum();
    128 + 48 * it.values.len() + arrays + it.items.iter().map(estimate).sum::<usize>()
}

type EncResult = std::result::Result<(), String>;

fn len32(n: usize, what: &str) -> std::result::Result<u32, String> {
    u32::try_from(n).map_err(|_| format!("{what} ({n}) exceeds the 32-bit limit of the format"))
}

fn put_str(out: &mut Vec<u8>, s: &str) -> EncResult {
    len32(s.len(), "string length")?.put(out);
    out.extend_from_slice(s.as_bytes());
    Ok(())
}

fn put_bool(out: &mut Vec<u8>, b: bool) {
    i32::from(b).put(out);
}

/// Item layout of spec §5.3: ItemDef (with its own size first), Values, arrays, children.
fn put_item(out: &mut Vec<u8>, it: &Item, sink: &mut Sink) -> std::result::Result<(), EncFail> {
    let mut vals = Vec::new();
    if !it.values.is_empty() {
        put_str(&mut vals, VALUES_MARK)?;
        len32(it.values.len(), "value count")?.put(&mut vals);
        for (name, v) in &it.values {
            put_str(&mut vals, name)?;
            v.type_code().put(&mut vals);
            put_value(&mut vals, v)?;
        }
    }
    let mut def = Vec::with_capacity(64);
    put_str(&mut def, ITEM_MARK)?;
    put_str(&mut def, &it.name)?;
    put_bool(&mut def, it.hide);
    put_bool(&mut def, it.hidevalues);
    put_str(&mut def, &it.fmtfloat)?;
    put_str(&mut def, &it.fmtdouble)?;
    len32(it.arrays.len(), "array count")?.put(&mut def);
    len32(it.items.len(), "child item count")?.put(&mut def);
    len32(vals.len(), "Values block size")?.put(&mut def);

    len32(def.len(), "ItemDef size")?.put(out);
    out.extend_from_slice(&def);
    out.extend_from_slice(&vals);
    for a in &it.arrays {
        put_array(out, a, sink)?;
        sink(out).map_err(EncFail::Io)?;
    }
    for c in &it.items {
        put_item(out, c, sink)?;
    }
    Ok(())
}

fn put_value(out: &mut Vec<u8>, v: &Value) -> EncResult {
    match *v {
        Value::Text(ref s) => put_str(out, s)?,
        Value::Bool(b) => put_bool(out, b),
        Value::Char(x) => x.put(out),
        Value::Uchar(x) => x.put(out),
        Value::Short(x) => x.put(out),
        Value::Ushort(x) => x.put(out),
        Value::Int(x) => x.put(out),
        Value::Uint(x) => x.put(out),
        Value::Llong(x) => x.put(out),
        Value::Ullong(x) => x.put(out),
        Value::Float(x) => x.put(out),
        Value::Double(x) => x.put(out),
        Value::Int3(x) => x.put(out),
        Value::Uint3(x) => x.put(out),
        Value::Float3(x) => x.put(out),
        Value::Double3(x) => x.put(out),
    }
    Ok(())
}

/// Bytes an array's data is encoded in before they go to the sink: a file of any size is
/// written through a buffer of this size, not one as large as its largest array.
const CHUNK: usize = 1 << 20;

/// Appends `v`'s elements to `out`, handing `out` to the sink whenever it holds a chunk.
fn put_all<T: Le>(out: &mut Vec<u8>, v: &[T], sink: &mut Sink) -> std::result::Result<(), EncFail> {
    for part in v.chunks((CHUNK / T::N).max(1)) {
        part.iter().for_each(|x| x.put(out));
        if out.len() >= CHUNK {
            sink(out).map_err(EncFail::Io)?;
        }
    }
    Ok(())
}

fn put_array(out: &mut Vec<u8>, a: &Array, sink: &mut Sink) -> std::result::Result<(), EncFail> {
    let datasize = match (&a.data, elem_size(a.data.type_code())) {
        (ArrayData::Text(v), _) => v.iter().map(|s| 4 + s.len()).sum(),
        (d, Some(esize)) => d.len() * esize,
        (_, None) => unreachable!("every non-Text array type has an element size"),
    };
    let mut def = Vec::with_capacity(48);
    put_str(&mut def, ARRAY_MARK)?;
    put_str(&mut def, &a.name)?;
    put_bool(&mut def, a.hide);
    a.data.type_code().put(&mut def);
    len32(a.data.len(), "array count")?.put(&mut def);
    len32(datasize, "array datasize")?.put(&mut def);

    len32(def.len(), "ArrayDef size")?.put(out);
    out.extend_from_slice(&def);
    out.reserve(datasize.min(CHUNK));
    match &a.data {
        ArrayData::Text(v) => {
            for s in v {
                put_str(out, s)?;
            }
        }
        ArrayData::Bool(v) => v.iter().for_each(|&b| put_bool(out, b)),
        ArrayData::Char(v) => put_all(out, v, sink)?,
        ArrayData::Uchar(v) => put_all(out, v, sink)?,
        ArrayData::Short(v) => put_all(out, v, sink)?,
        ArrayData::Ushort(v) => put_all(out, v, sink)?,
        ArrayData::Int(v) => put_all(out, v, sink)?,
        ArrayData::Uint(v) => put_all(out, v, sink)?,
        ArrayData::Llong(v) => put_all(out, v, sink)?,
        ArrayData::Ullong(v) => put_all(out, v, sink)?,
        ArrayData::Float(v) => put_all(out, v, sink)?,
        ArrayData::Double(v) => put_all(out, v, sink)?,
        ArrayData::Int3(v) => put_all(out, v, sink)?,
        ArrayData::Uint3(v) => put_all(out, v, sink)?,
        ArrayData::Float3(v) => put_all(out, v, sink)?,
        ArrayData::Double3(v) => put_all(out, v, sink)?,
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::testutil::{files_in, runs_dir, scratch_dir, shared_dir};
    use proptest::prelude::*;
    use std::path::PathBuf;

    /// An item using every value and array type, hide flags, custom formats and two nesting levels.
    fn synthetic() -> Vec<Item> {
        let mut root = Item::new("Root")
            .with_value("Text", Value::Text("héllo, wörld".into()))
            .with_value("Empty", Value::Text(String::new()))
            .with_value("Bool", Value::Bool(true))
            .with_value("Char", Value::Char(-7))
            .with_value("Uchar", Value::Uchar(250))
            .with_value("Short", Value::Short(-30000))
            .with_value("Ushort", Value::Ushort(65000))
            .with_value("Int", Value::Int(i32::MIN))
            .with_value("Uint", Value::Uint(u32::MAX))
            .with_value("Llong", Value::Llong(i64::MIN))
            .with_value("Ullong", Value::Ullong(u64::MAX))
            .with_value("Float", Value::Float(-1.5e-7))
            .with_value("Double", Value::Double(std::f64::consts::PI))
            .with_value("Int3", Value::Int3([-1, 0, 1]))
            .with_value("Uint3", Value::Uint3([1, 2, u32::MAX]))
            .with_value("Float3", Value::Float3([0.1, -0.2, 0.3]))
            .with_value("Double3", Value::Double3([1e300, -1e-300, 0.0]));
        root.hidevalues = true;
        root.fmtfloat = "%g".into();
        root.arrays = vec![
            Array::new(
                "Text",
                ArrayData::Text(vec!["a".into(), String::new(), "ünïcode".into()]),
            ),
            Array::new("Bool", ArrayData::Bool(vec![true, false, true])),
            Array::new("Char", ArrayData::Char(vec![-128, 0, 127])),
            Array::new("Uchar", ArrayData::Uchar(vec![0, 1, 255])),
            Array::new("Short", ArrayData::Short(vec![-1, 2])),
            Array::new("Ushort", ArrayData::Ushort(vec![65535])),
            Array::new("Int", ArrayData::Int(vec![-5, 5])),
            Array::new("Uint", ArrayData::Uint(vec![7; 5])),
            Array::new("Llong", ArrayData::Llong(vec![i64::MAX])),
            Array::new("Ullong", ArrayData::Ullong(vec![u64::MAX, 0])),
            Array::new("Float", ArrayData::Float(vec![1.0, f32::MIN_POSITIVE])),
            Array::new("Double", ArrayData::Double(vec![-0.0, 2.5])),
            Array::new("Int3", ArrayData::Int3(vec![[1, -2, 3]])),
            Array::new("Uint3", ArrayData::Uint3(vec![[4, 5, 6], [7, 8, 9]])),
            Array::new("Float3", ArrayData::Float3(vec![[0.5, 1.5, 2.5]])),
            Array::new("Double3", ArrayData::Double3(vec![[1.0, 2.0, 3.0]])),
            Array::new("EmptyFloat", ArrayData::Float(vec![])),
        ];
        root.arrays[3].hide = true;
        let mut grandchild = Item::new("GrandChild").with_value("Deep", Value::Int(3));
        grandchild.hide = true;
        let mut child = Item::new("Child");
        child.items.push(grandchild);
        child.items.push(Item::new("NoValues"));
        root.items.push(child);
        let appended = Item::new("PART_0001").with_value("Cpart", Value::Uint(1));
        vec![root, appended]
    }

    /// Every real JBinaryData file of the reference data, with its expected code.
    fn real_files() -> Vec<PathBuf> {
        let Some(runs) = runs_dir() else {
            return vec![];
        };
        let mut v = Vec::new();
        for run in files_in(&runs, |_| true) {
            v.extend(files_in(&run.join("gencase"), |n| n.ends_with(".bi4")));
            v.extend(files_in(&run.join("run/data"), |n| n.ends_with("bi4")));
        }
        if let Some(shared) = shared_dir() {
            for case in files_in(&shared.join("refdata/gencase-corpus"), |_| true) {
                v.extend(files_in(&case, |n| n.ends_with(".bi4")));
            }
        }
        v
    }

    fn case_bi4() -> Option<Vec<u8>> {
        let p = runs_dir()?.join("dambreak2d_val_dp001/gencase/CaseDambreakVal2D.bi4");
        std::fs::read(p).ok()
    }

    #[test]
    fn synthetic_round_trip_in_memory_and_on_disk() {
        let items = synthetic();
        let bytes = to_bytes("TestCode", &items).unwrap();
        let back = read_bytes(&bytes, Some("TestCode")).unwrap();
        assert_eq!(back.code, "TestCode");
        assert!(back.little_endian);
        assert_eq!(back.items, items);

        let dir = scratch_dir("bi4rt");
        let path = dir.join("t.bi4");
        write_file(&path, "TestCode", &items).unwrap();
        assert!(
            !dir.join("t.bi4.tmp").exists(),
            "temporary file left behind"
        );
        assert_eq!(std::fs::read(&path).unwrap(), bytes);
        assert_eq!(read_file(&path, None).unwrap().items, items);
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn lookup_helpers_widen_naturally() {
        let root = &synthetic()[0];
        assert_eq!(root.get_u64("Uint"), Some(u32::MAX as u64));
        assert_eq!(root.get_u32("Uchar"), Some(250));
        assert_eq!(root.get_u32("Ullong"), None, "u64::MAX does not fit u32");
        assert_eq!(root.get_u32("Int"), None, "negative");
        assert_eq!(root.get_f64("Float"), Some(-1.5e-7f32 as f64));
        assert_eq!(
            root.get_f64("Ullong"),
            None,
            "64-bit ints are not silently rounded"
        );
        assert_eq!(
            root.get_f64x3("Float3"),
            Some([0.1f32 as f64, -0.2f32 as f64, 0.3f32 as f64])
        );
        assert_eq!(root.get_f64x3("Int3"), Some([-1.0, 0.0, 1.0]));
        assert_eq!(root.get_bool("Bool"), Some(true));
        assert_eq!(root.get_text("Text"), Some("héllo, wörld"));
        assert_eq!(root.get_text("Int"), None);
        assert_eq!(root.value("Nope"), None);
        assert_eq!(root.array("Uint").map(|a| a.data.len()), Some(5));
        assert_eq!(
            root.child("Child")
                .and_then(|c| c.child("GrandChild"))
                .and_then(|g| g.get_i32("Deep")),
            Some(3)
        );
    }

    #[test]
    fn header_is_title_padded_to_58_then_newline_and_zeros() {
        let b = to_bytes("JPartDataBi4", &[Item::new("X")]).unwrap();
        let mut title = b"#FileJBD JPartDataBi4".to_vec();
        title.resize(58, b' ');
        assert_eq!(&b[..58], &title[..]);
        assert_eq!(&b[58..64], &[b'\n', 0, 0, 0, 0, 0]);
        let too_long = "x".repeat(50);
        assert!(matches!(
            to_bytes(&too_long, &[Item::new("X")]),
            Err(Bi4Error::Encode { .. })
        ));
        assert!(
            matches!(
                to_bytes("Cöde", &[Item::new("X")]),
                Err(Bi4Error::Encode { .. })
            ),
            "non-ASCII code"
        );
    }

    #[test]
    fn real_files_rewrite_byte_identical() {
        let files = real_files();
        if files.is_empty() {
            return;
        }
        for p in &files {
            let orig = std::fs::read(p).unwrap();
            let f = read_file(p, None).unwrap_or_else(|e| panic!("{e}"));
            assert!(
                [
                    "JPartDataBi4",
                    "JPartDataBi4_Info",
                    "JPartDataHead",
                    "JPartOutBi4"
                ]
                .contains(&f.code.as_str()),
                "{}",
                f.code
            );
            let again = to_bytes(&f.code, &f.items).unwrap();
            assert!(
                again == orig,
                "{}: rewrite differs (len {} vs {})",
                p.display(),
                again.len(),
                orig.len()
            );
        }
        // The reference runs contain 28 files and the corpus 16: make sure the walk found them.
        assert!(files.len() >= 30, "only {} files found", files.len());
    }

    #[test]
    fn real_case_file_structure() {
        let Some(bytes) = case_bi4() else { return };
        let f = read_bytes(&bytes, Some("JPartDataBi4")).unwrap();
        assert_eq!(f.items.len(), 1);
        let root = &f.items[0];
        assert_eq!(root.name, "JPartDataBi4");
        assert_eq!(root.get_u64("CaseNp"), Some(21001));
        let part = root.child("PART_0000").unwrap();
        let names: Vec<&str> = part.arrays.iter().map(|a| a.name.as_str()).collect();
        assert_eq!(names, ["Idp", "Posd", "Vel", "Rhop"]);
        assert!(
            matches!(&part.array("Posd").unwrap().data, ArrayData::Double3(v) if v.len() == 21001)
        );
    }

    #[test]
    fn errors_name_the_problem() {
        let Some(good) = case_bi4() else { return };
        let err = |b: &[u8], code: Option<&str>| read_bytes(b, code).unwrap_err();

        let mut b = good.clone();
        b[0] = b'X';
        assert!(matches!(err(&b, None), Bi4Error::BadMagic { .. }));
        assert!(
            matches!(err(&good, Some("JPartDataHead")), Bi4Error::WrongCode { found, .. } if found == "JPartDataBi4")
        );
        let mut b = good.clone();
        b[40] = 0xB9; // a Latin-1 byte in the space padding of the title (found by the fuzz test below)
        assert!(matches!(err(&b, None), Bi4Error::Format { offset: 9, .. }));
        let mut b = good.clone();
        b[60] = 1;
        assert!(matches!(err(&b, None), Bi4Error::BigEndian { byte: 1, .. }));
        assert!(matches!(
            err(&good[..40], None),
            Bi4Error::Truncated { offset: 0, .. }
        ));
        // Cut inside the Posd data of PART_0000.
        let e = err(&good[..300_000], None);
        assert!(matches!(e, Bi4Error::Truncated { .. }), "{e}");
        assert!(
            e.to_string().contains("<memory>") && e.to_string().contains("truncated at offset"),
            "{e}"
        );

        // The first array def (Idp) starts after the root def (4+63), root values (865) and PART def (4+60)
        // and PART values (209): arraydef_size(4) marker(10) name(7) hide(4) type(4) count(4) datasize(4).
        let arr = 64 + 4 + 63 + 865 + 4 + 60 + 209;
        assert_eq!(&good[arr + 8..arr + 14], b"\nARRAY");
        let count_at = arr + 4 + 10 + 7 + 4 + 4;
        let mut b = good.clone();
        b[count_at..count_at + 4].copy_from_slice(&21000u32.to_le_bytes());
        assert!(matches!(
            err(&b, None),
            Bi4Error::SizeMismatch {
                declared: 84004,
                actual: 84000,
                ..
            }
        ));
        // A huge count with a matching datasize must fail on the remaining length, not allocate 16 GiB.
        let mut b = good.clone();
        b[count_at..count_at + 4].copy_from_slice(&0x3FFF_FFFFu32.to_le_bytes());
        b[count_at + 4..count_at + 8].copy_from_slice(&0xFFFF_FFFCu32.to_le_bytes());
        assert!(matches!(
            err(&b, None),
            Bi4Error::Truncated {
                need: 0xFFFF_FFFC,
                ..
            }
        ));
        let mut b = good.clone();
        b[count_at - 4..count_at].copy_from_slice(&13i32.to_le_bytes());
        assert!(matches!(err(&b, None), Bi4Error::BadType { code: 13, .. }));
        // Root itemdef_size one too large.
        let mut b = good.clone();
        b[64..68].copy_from_slice(&64u32.to_le_bytes());
        assert!(matches!(
            err(&b, None),
            Bi4Error::SizeMismatch {
                declared: 64,
                actual: 63,
                ..
            }
        ));
        // Header only.
        assert!(matches!(err(&good[..64], None), Bi4Error::Format { .. }));
    }

    #[test]
    fn nesting_depth_is_bounded() {
        let mut it = Item::new("leaf");
        for i in 0..100 {
            let mut p = Item::new(format!("n{i}"));
            p.items.push(it);
            it = p;
        }
        let b = to_bytes("Deep", &[it]).unwrap();
        assert!(
            matches!(read_bytes(&b, None), Err(Bi4Error::Format { msg, .. }) if msg.contains("nested"))
        );
    }

    /// si64 files (64-bit array count and datasize, byte 60 = 10, byte 61 = 1) are never written by us, so the
    /// bytes are assembled by hand here.
    #[test]
    fn reads_si64_files() {
        let mut def = Vec::new();
        put_str(&mut def, ITEM_MARK).unwrap();
        put_str(&mut def, "Big").unwrap();
        def.extend_from_slice(&[0; 8]); // hide, hidevalues
        put_str(&mut def, "%.7E").unwrap();
        put_str(&mut def, "%.15E").unwrap();
        1u32.put(&mut def); // narrays
        0u32.put(&mut def); // nitems
        0u32.put(&mut def); // values_size
        let mut adef = Vec::new();
        put_str(&mut adef, ARRAY_MARK).unwrap();
        put_str(&mut adef, "D").unwrap();
        0i32.put(&mut adef);
        tp::DOUBLE.put(&mut adef);
        2u64.put(&mut adef);
        16u64.put(&mut adef);
        let mut b = b"#FileJBD Si".to_vec();
        b.resize(58, b' ');
        b.extend_from_slice(&[b'\n', 0, 10, 1, 0, 0]);
        (def.len() as u32).put(&mut b);
        b.extend_from_slice(&def);
        (adef.len() as u32).put(&mut b);
        b.extend_from_slice(&adef);
        1.5f64.put(&mut b);
        (-2.0f64).put(&mut b);
        let f = read_bytes(&b, Some("Si")).unwrap();
        assert_eq!(
            f.items[0].array("D").unwrap().data,
            ArrayData::Double(vec![1.5, -2.0])
        );
    }

    #[test]
    fn truncation_at_every_97th_byte_never_panics() {
        let Some(good) = case_bi4() else { return };
        for len in (0..good.len()).step_by(97) {
            // One root item spans the whole file, so any cut must be an error (and must not panic).
            assert!(
                read_bytes(&good[..len], None).is_err(),
                "cut at {len} accepted"
            );
        }
        // Files made of appended items: a cut between items is valid, so only check for no panic.
        if let Some(runs) = runs_dir() {
            let b =
                std::fs::read(runs.join("dambreak2d_val_dp001/run/data/PartOut_000.obi4")).unwrap();
            for len in 0..b.len() {
                let _ = read_bytes(&b[..len], None);
            }
        }
    }

    fn small_real_files() -> &'static [Vec<u8>] {
        static FILES: std::sync::OnceLock<Vec<Vec<u8>>> = std::sync::OnceLock::new();
        FILES.get_or_init(|| {
            let mut v = vec![to_bytes("Synthetic", &synthetic()).unwrap()];
            if let Some(runs) = runs_dir() {
                for f in [
                    "dambreak2d_val_dp001/run/data/Part_Head.ibi4",
                    "dambreak3d_dp002/run/data/PartOut_000.obi4",
                ] {
                    v.extend(std::fs::read(runs.join(f)).ok());
                }
            }
            v
        })
    }

    /// Accepted input must re-encode stably: encode(parse(encode(parse(x)))) == encode(parse(x)). (Compared
    /// as bytes, so NaNs produced by the flips compare equal.)
    fn check_stable(b: &[u8]) {
        if let Ok(f) = read_bytes(b, None) {
            let once = to_bytes(&f.code, &f.items).unwrap();
            let f2 = read_bytes(&once, None).unwrap();
            assert_eq!(to_bytes(&f2.code, &f2.items).unwrap(), once);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(512))]

        #[test]
        fn random_byte_flips_never_panic(which in 0usize..3, flips in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..8)) {
            let files = small_real_files();
            let mut b = files[which % files.len()].clone();
            for (i, v) in flips {
                let i = i.index(b.len());
                b[i] = v;
            }
            check_stable(&b);
        }

        #[test]
        fn random_bodies_after_a_valid_header_never_panic(body in prop::collection::vec(any::<u8>(), 0..512)) {
            let mut b = to_bytes("X", &[]).unwrap();
            b.extend_from_slice(&body);
            check_stable(&b);
        }

        #[test]
        fn random_value_lists_round_trip(vals in prop::collection::vec((".{0,12}", any::<i64>(), any::<f64>()), 0..20)) {
            let mut it = Item::new("P");
            for (k, (name, i, d)) in vals.iter().enumerate() {
                it.values.push((format!("{k}{name}"), Value::Llong(*i)));
                it.arrays.push(Array::new(name.clone(), ArrayData::Double(vec![*d; k])));
            }
            let b = to_bytes("R", std::slice::from_ref(&it)).unwrap();
            let back = read_bytes(&b, Some("R")).unwrap();
            prop_assert_eq!(to_bytes("R", &back.items).unwrap(), b);
        }
    }
}
