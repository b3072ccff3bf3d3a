//! A minimal Parquet writer for the results table: one row group, one uncompressed data page
//! (v1, PLAIN encoding) per column, flat schema; metadata in Thrift's compact protocol. This
//! is the subset every reader (pyarrow, pandas, polars, Spark) reads, at a few hundred lines
//! instead of the `parquet` crate's build.
//!
//! Columns: `case` INT64; factors DOUBLE, INT64, BOOLEAN or UTF-8 BYTE_ARRAY; metrics
//! optional DOUBLE (null when the case failed, NaN when a metric is undefined); `status`,
//! `message` UTF-8; `wall_time` optional DOUBLE. Format: apache/parquet-format,
//! `parquet.thrift` (field ids below are from there).

use quadfmi_fmi_import::variables::Value;

use crate::table::{Kind, Table};

const MAGIC: &[u8] = b"PAR1";

/// Physical types.
const BOOLEAN: i32 = 0;
const INT64: i32 = 2;
const DOUBLE: i32 = 5;
const BYTE_ARRAY: i32 = 6;
/// Repetition.
const REQUIRED: i32 = 0;
const OPTIONAL: i32 = 1;
/// Encodings.
const PLAIN: i32 = 0;
const RLE: i32 = 3;
/// ConvertedType UTF8.
const UTF8: i32 = 0;

/// Thrift compact protocol: field headers carry the id's delta from the previous field of
/// the same struct.
#[derive(Default)]
struct Compact {
    out: Vec<u8>,
    last: Vec<i16>,
}

const T_I32: u8 = 5;
const T_I64: u8 = 6;
const T_BINARY: u8 = 8;
const T_LIST: u8 = 9;
const T_STRUCT: u8 = 12;

impl Compact {
    fn varint(&mut self, mut v: u64) {
        while v >= 0x80 {
            self.out.push((v as u8) | 0x80);
            v >>= 7;
        }
        self.out.push(v as u8);
    }
    fn zigzag(&mut self, v: i64) {
        self.varint(((v << 1) ^ (v >> 63)) as u64);
    }
    fn field(&mut self, id: i16, ty: u8) {
        let last = self.last.last_mut().expect("inside a struct");
        let delta = id - *last;
        *last = id;
        if (1..=15).contains(&delta) {
            self.out.push(((delta as u8) << 4) | ty);
        } else {
            self.out.push(ty);
            self.zigzag(id as i64);
        }
    }
    fn begin(&mut self) {
        self.last.push(0);
    }
    fn end(&mut self) {
        self.out.push(0);
        self.last.pop();
    }
    fn i32(&mut self, id: i16, v: i32) {
        self.field(id, T_I32);
        self.zigzag(v as i64);
    }
    fn i64(&mut self, id: i16, v: i64) {
        self.field(id, T_I64);
        self.zigzag(v);
    }
    fn binary(&mut self, id: i16, v: &[u8]) {
        self.field(id, T_BINARY);
        self.varint(v.len() as u64);
        self.out.extend_from_slice(v);
    }
    fn list(&mut self, id: i16, element: u8, len: usize) {
        self.field(id, T_LIST);
        if len < 15 {
            self.out.push(((len as u8) << 4) | element);
        } else {
            self.out.push(0xf0 | element);
            self.varint(len as u64);
        }
    }
    fn struct_field(&mut self, id: i16) {
        self.field(id, T_STRUCT);
        self.begin();
    }
}

/// One column's values, nulls as `None`.
enum Values {
    Double(Vec<Option<f64>>),
    Int64(Vec<Option<i64>>),
    Boolean(Vec<Option<bool>>),
    Text(Vec<Option<String>>),
}

struct Column {
    name: String,
    optional: bool,
    values: Values,
}

impl Column {
    fn physical(&self) -> i32 {
        match self.values {
            Values::Double(_) => DOUBLE,
            Values::Int64(_) => INT64,
            Values::Boolean(_) => BOOLEAN,
            Values::Text(_) => BYTE_ARRAY,
        }
    }

    fn present(&self) -> Vec<bool> {
        match &self.values {
            Values::Double(v) => v.iter().map(Option::is_some).collect(),
            Values::Int64(v) => v.iter().map(Option::is_some).collect(),
            Values::Boolean(v) => v.iter().map(Option::is_some).collect(),
            Values::Text(v) => v.iter().map(Option::is_some).collect(),
        }
    }

    /// The page body: definition levels (optional columns), then the present values, PLAIN.
    fn page(&self) -> Vec<u8> {
        let mut body = Vec::new();
        if self.optional {
            let levels = definition_levels(&self.present());
            body.extend_from_slice(&(levels.len() as u32).to_le_bytes());
            body.extend_from_slice(&levels);
        }
        match &self.values {
            Values::Double(v) => v.iter().flatten().for_each(|x| body.extend_from_slice(&x.to_le_bytes())),
            Values::Int64(v) => v.iter().flatten().for_each(|x| body.extend_from_slice(&x.to_le_bytes())),
            Values::Boolean(v) => {
                // Bit-packed, least significant bit first.
                let bits: Vec<bool> = v.iter().flatten().copied().collect();
                for chunk in bits.chunks(8) {
                    body.push(chunk.iter().enumerate().fold(0u8, |b, (k, on)| b | ((*on as u8) << k)));
                }
            }
            Values::Text(v) => v.iter().flatten().for_each(|s| {
                body.extend_from_slice(&(s.len() as u32).to_le_bytes());
                body.extend_from_slice(s.as_bytes());
            }),
        }
        body
    }
}

/// Definition levels of bit width 1 in the RLE hybrid encoding, as runs only: a run header
/// (count << 1) then the level in one byte.
fn definition_levels(present: &[bool]) -> Vec<u8> {
    let mut out = Compact::default();
    let mut k = 0;
    while k < present.len() {
        let run = present[k..].iter().take_while(|p| **p == present[k]).count();
        out.varint((run as u64) << 1);
        out.out.push(present[k] as u8);
        k += run;
    }
    out.out
}

fn columns_of(table: &Table) -> Vec<Column> {
    let rows = &table.rows;
    let mut columns = vec![Column {
        name: "case".into(),
        optional: false,
        values: Values::Int64(rows.iter().map(|r| Some(r.case as i64)).collect()),
    }];
    for (k, (name, kind)) in table.columns.factors.iter().enumerate() {
        let at = |r: &crate::table::Row| r.parameters.get(k).cloned();
        let values = match kind {
            Kind::Float => Values::Double(rows.iter().map(|r| at(r).and_then(|v| v.as_f64())).collect()),
            Kind::Int => Values::Int64(
                rows.iter()
                    .map(|r| {
                        at(r).and_then(|v| match v {
                            Value::Int(i) => Some(i),
                            _ => None,
                        })
                    })
                    .collect(),
            ),
            Kind::Bool => Values::Boolean(
                rows.iter()
                    .map(|r| {
                        at(r).and_then(|v| match v {
                            Value::Bool(b) => Some(b),
                            _ => None,
                        })
                    })
                    .collect(),
            ),
            Kind::Str => Values::Text(
                rows.iter()
                    .map(|r| {
                        at(r).map(|v| match v {
                            Value::Str(s) => s,
                            other => other.brief(),
                        })
                    })
                    .collect(),
            ),
        };
        // Parameters are known for every case but one whose worker could not even say them.
        columns.push(Column { name: name.clone(), optional: true, values });
    }
    for (k, name) in table.columns.metrics.iter().enumerate() {
        let values = Values::Double(rows.iter().map(|r| r.metrics.get(k).copied()).collect());
        columns.push(Column { name: name.clone(), optional: true, values });
    }
    columns.push(Column {
        name: "status".into(),
        optional: false,
        values: Values::Text(rows.iter().map(|r| Some(r.status.as_str().to_string())).collect()),
    });
    columns.push(Column {
        name: "message".into(),
        optional: false,
        values: Values::Text(rows.iter().map(|r| Some(r.message.clone())).collect()),
    });
    columns.push(Column {
        name: "wall_time".into(),
        optional: true,
        values: Values::Double(rows.iter().map(|r| r.wall_time).collect()),
    });
    columns
}

impl Table {
    /// Writes the table as Parquet (see [`table`]).
    pub fn write_parquet(&self, path: &std::path::Path) -> quadfmi_fmi_import::Result<()> {
        std::fs::write(path, table(self)).map_err(|e| quadfmi_fmi_import::Error::io(path, "cannot write", e))
    }
}

/// The Parquet file of `table`.
pub fn table(table: &Table) -> Vec<u8> {
    let rows = table.rows.len();
    let columns = columns_of(table);
    let mut file = MAGIC.to_vec();
    // (offset of the page header, bytes of header and page) per column.
    let mut chunks = Vec::new();
    for c in &columns {
        let page = c.page();
        let mut header = Compact::default();
        header.begin();
        header.i32(1, 0); // type: DATA_PAGE
        header.i32(2, page.len() as i32); // uncompressed_page_size
        header.i32(3, page.len() as i32); // compressed_page_size
        header.struct_field(5); // data_page_header
        header.i32(1, rows as i32); // num_values
        header.i32(2, PLAIN); // encoding
        header.i32(3, RLE); // definition_level_encoding
        header.i32(4, RLE); // repetition_level_encoding
        header.end();
        header.end();
        chunks.push((file.len() as i64, (header.out.len() + page.len()) as i64));
        file.extend_from_slice(&header.out);
        file.extend_from_slice(&page);
    }
    let mut m = Compact::default();
    m.begin();
    m.i32(1, 1); // version
    m.list(2, T_STRUCT, columns.len() + 1); // schema: the root, then a leaf per column
    m.begin();
    m.binary(4, b"schema");
    m.i32(5, columns.len() as i32);
    m.end();
    for c in &columns {
        m.begin();
        m.i32(1, c.physical());
        m.i32(3, if c.optional { OPTIONAL } else { REQUIRED });
        m.binary(4, c.name.as_bytes());
        if c.physical() == BYTE_ARRAY {
            m.i32(6, UTF8);
        }
        m.end();
    }
    m.i64(3, rows as i64); // num_rows
    m.list(4, T_STRUCT, 1); // row_groups
    m.begin();
    m.list(1, T_STRUCT, columns.len()); // columns
    for (c, (offset, size)) in columns.iter().zip(&chunks) {
        m.begin();
        m.i64(2, *offset); // file_offset
        m.struct_field(3); // meta_data
        m.i32(1, c.physical());
        m.list(2, T_I32, 2);
        m.zigzag(PLAIN as i64);
        m.zigzag(RLE as i64);
        m.list(3, T_BINARY, 1);
        m.varint(c.name.len() as u64);
        m.out.extend_from_slice(c.name.as_bytes());
        m.i32(4, 0); // codec: UNCOMPRESSED
        m.i64(5, rows as i64); // num_values
        m.i64(6, *size); // total_uncompressed_size
        m.i64(7, *size); // total_compressed_size
        m.i64(9, *offset); // data_page_offset
        m.end();
        m.end();
    }
    m.i64(2, chunks.iter().map(|(_, s)| s).sum()); // total_byte_size
    m.i64(3, rows as i64); // num_rows
    m.end();
    m.binary(6, concat!("quadfmi ", env!("CARGO_PKG_VERSION")).as_bytes()); // created_by
    m.end();
    file.extend_from_slice(&m.out);
    file.extend_from_slice(&(m.out.len() as u32).to_le_bytes());
    file.extend_from_slice(MAGIC);
    file
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compact_protocol_bytes_match_the_specification() {
        // thrift-compact: field 1 i32 = 1 is 0x15 0x02 (delta 1, type 5; zigzag(1) = 2); a
        // jump to field 20 writes the type alone then the zigzag id (40 = 0x28).
        let mut c = Compact::default();
        c.begin();
        c.i32(1, 1);
        c.i64(20, -1);
        c.end();
        assert_eq!(c.out, [0x15, 0x02, 0x06, 0x28, 0x01, 0x00]);
        // Runs of levels 1,1,1,0: header 3<<1 = 6, level 1; header 2, level 0.
        assert_eq!(definition_levels(&[true, true, true, false]), [6, 1, 2, 0]);
    }
}
