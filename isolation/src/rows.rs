//! The messages of a run: the names of its units, the recorded columns and every row, sent by
//! the child through the ring ([`RingObserver`]) and handed by the parent to its own observer
//! ([`RowReader`]). Tags below [`FIRST_USER_TAG`] are this module's and the worker pool's
//! ([`super::pool`]); callers may send their own from it on.

use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_master::column_names::ColumnNames;
use quadfmi_master::observer::Observer;

use super::channel::Channel;
use super::ring::Producer;

/// The units' instance names, in the order the breadcrumb numbers them.
pub const UNITS: u32 = 1;
/// The recorded columns' names.
pub const COLUMNS: u32 = 2;
/// One row: the time, then one value per column, as little-endian f64.
pub const ROW: u32 = 3;
/// The first tag free for a caller's own messages.
pub const FIRST_USER_TAG: u32 = 16;

/// Encodes names as their number, where each ends (both u64) and their text, as
/// [`ColumnNames`] holds them: decoding 10^6 names takes one check of the text, where a
/// length before each name took 10^6 checks and pushes (0.05 s).
pub fn encode_names(names: &ColumnNames) -> Vec<u8> {
    let (text, ends) = names.as_parts();
    let mut out = Vec::with_capacity(8 * (ends.len() + 1) + text.len());
    out.extend_from_slice(&(ends.len() as u64).to_le_bytes());
    ends.iter().for_each(|&end| out.extend_from_slice(&(end as u64).to_le_bytes()));
    out.extend_from_slice(text.as_bytes());
    out
}

/// Decodes [`encode_names`]; an error for anything malformed.
pub fn decode_names(bytes: &[u8]) -> Result<ColumnNames> {
    let malformed = || Error::new(ErrorKind::Usage, "a malformed list of names came from the child process");
    let (count, rest) = bytes.split_first_chunk::<8>().ok_or_else(malformed)?;
    let ends_len = usize::try_from(u64::from_le_bytes(*count)).ok().and_then(|n| n.checked_mul(8));
    let (ends, text) = ends_len.and_then(|len| rest.split_at_checked(len)).ok_or_else(malformed)?;
    let ends = ends
        .chunks_exact(8)
        .map(|end| usize::try_from(u64::from_le_bytes(end.try_into().expect("chunks of 8"))))
        .collect::<std::result::Result<Vec<usize>, _>>()
        .map_err(|_| malformed())?;
    let text = String::from_utf8(text.to_vec()).map_err(|_| malformed())?;
    ColumnNames::from_parts(text, ends).ok_or_else(malformed)
}

/// Announces the units' instance names through `channel`, in the order the breadcrumb
/// numbers them (see [`super::Watched`]).
pub fn announce_units(channel: &Channel, names: &[String]) -> Result<()> {
    Producer::new(channel).push(UNITS, &[&encode_names(&names.iter().collect())])
}

fn f64_bytes(values: &[f64]) -> &[u8] {
    // SAFETY: f64 has no padding and every byte pattern is a valid u8; the slice covers
    // exactly the values' memory and borrows it for as long as `values`.
    unsafe { std::slice::from_raw_parts(values.as_ptr().cast(), std::mem::size_of_val(values)) }
}

/// The child's observer: every row goes into the shared ring before the run goes on, so a
/// crash in the next FMU call cannot lose it.
pub struct RingObserver<'a> {
    producer: Producer<'a>,
}

impl<'a> RingObserver<'a> {
    /// An observer sending through `channel`.
    pub fn new(channel: &'a Channel) -> Self {
        RingObserver { producer: Producer::new(channel) }
    }

    /// Announces the units' instance names (breadcrumb numbering).
    pub fn announce_units(&mut self, names: &[String]) -> Result<()> {
        announce_units(self.producer.channel(), names)
    }

    /// Sends a caller's own message (`tag` ≥ [`FIRST_USER_TAG`]).
    pub fn send(&mut self, tag: u32, payload: &[u8]) -> Result<()> {
        debug_assert!(tag >= FIRST_USER_TAG);
        self.producer.push(tag, &[payload])
    }
}

impl Observer for RingObserver<'_> {
    fn start(&mut self, columns: &ColumnNames) -> Result<()> {
        self.producer.push(COLUMNS, &[&encode_names(columns)])
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.producer.push(ROW, &[&time.to_le_bytes(), f64_bytes(values)])
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// The parent's side: hands columns and rows to an observer, remembering what it needs to
/// describe a run that ended badly.
pub struct RowReader<O: Observer> {
    observer: O,
    values: Vec<f64>,
    columns: Option<usize>,
    /// The units' names, once announced.
    pub units: Vec<String>,
    /// Rows handed on.
    pub rows: u64,
    /// Time of the last row.
    pub last_time: Option<f64>,
}

impl<O: Observer> RowReader<O> {
    /// A reader handing rows to `observer`.
    pub fn new(observer: O) -> Self {
        RowReader { observer, values: Vec::new(), columns: None, units: Vec::new(), rows: 0, last_time: None }
    }

    /// The observer.
    pub fn observer(&mut self) -> &mut O {
        &mut self.observer
    }

    /// The observer, when the run is over.
    pub fn into_observer(self) -> O {
        self.observer
    }

    /// Takes one message; `false` if the tag is not one of this module's.
    pub fn take(&mut self, tag: u32, payload: &[u8]) -> Result<bool> {
        match tag {
            UNITS => self.units = decode_names(payload)?.to_vec(),
            COLUMNS => {
                let names = decode_names(payload)?;
                self.columns = Some(names.len());
                self.observer.start(&names)?;
            }
            ROW => {
                let width = self.columns.ok_or_else(|| {
                    Error::new(ErrorKind::Usage, "a row came from the child process before its columns")
                })?;
                if payload.len() != 8 * (width + 1) {
                    return Err(Error::new(
                        ErrorKind::Usage,
                        format!("a row of {} bytes came from the child process for {width} columns", payload.len()),
                    ));
                }
                let mut numbers =
                    payload.chunks_exact(8).map(|b| f64::from_le_bytes(b.try_into().expect("chunks of 8")));
                let time = numbers.next().expect("width + 1 numbers");
                self.values.clear();
                self.values.extend(numbers);
                self.observer.record(time, &self.values)?;
                self.rows += 1;
                self.last_time = Some(time);
            }
            _ => return Ok(false),
        }
        Ok(true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ring::Consumer;
    use quadfmi_fmi_import::temp_dir::TempDir;
    use quadfmi_master::observer::MemoryObserver;

    #[test]
    fn rows_cross_the_ring_bit_for_bit() {
        let dir = TempDir::new("rows-test").unwrap();
        let channel = Channel::create(&dir.path().join("ch"), 1 << 16).unwrap();
        let columns = vec!["a.x".to_string(), "b,\"y\"".to_string(), "ü".to_string()];
        let rows = [(0.0, [1.0 / 3.0, -0.0, f64::MIN_POSITIVE]), (0.001, [f64::MAX, 1e-310, 2.5])];
        let mut sent = RingObserver::new(&channel);
        sent.announce_units(&["plant".into(), "ctrl".into()]).unwrap();
        sent.start(&columns.iter().collect()).unwrap();
        for (t, v) in &rows {
            sent.record(*t, v).unwrap();
        }
        let mut reader = RowReader::new(MemoryObserver::default());
        let mut consumer = Consumer::new(&channel);
        let mut buf = Vec::new();
        while let Some(tag) = consumer.pop(&mut buf).unwrap() {
            assert!(reader.take(tag, &buf).unwrap());
        }
        assert_eq!(
            (reader.rows, reader.last_time, reader.units.clone()),
            (2, Some(0.001), vec!["plant".into(), "ctrl".into()])
        );
        let memory = reader.into_observer();
        assert_eq!(memory.columns, columns);
        for (k, (t, v)) in rows.iter().enumerate() {
            assert_eq!(memory.times[k].to_bits(), t.to_bits());
            let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&memory.rows[k]), bits(v));
        }
    }

    #[test]
    fn malformed_messages_are_errors() {
        let names: ColumnNames = ["a", "ü"].into_iter().collect();
        let bytes = encode_names(&names);
        assert_eq!(decode_names(&bytes).unwrap(), names);
        let with = |at: usize, byte: u8| {
            let mut changed = bytes.clone();
            changed[at] = byte;
            changed
        };
        assert!(decode_names(&bytes[..7]).is_err(), "no count");
        assert!(decode_names(&bytes[..20]).is_err(), "fewer ends than counted");
        assert!(decode_names(&with(7, 0x80)).is_err(), "a count past memory");
        assert!(decode_names(&with(8, 4)).is_err(), "falling ends");
        assert!(decode_names(&with(8, 2)).is_err(), "an end inside a character");
        assert!(decode_names(&with(16, 9)).is_err(), "an end past the text");
        assert!(decode_names(&with(24, 0xff)).is_err(), "not UTF-8");
        assert!(decode_names(&[bytes.as_slice(), b"x"].concat()).is_err(), "text past the last end");
        let mut reader = RowReader::new(MemoryObserver::default());
        assert!(reader.take(ROW, &[0; 8]).is_err(), "a row before the columns");
        reader.take(COLUMNS, &encode_names(&["a"].into_iter().collect())).unwrap();
        assert!(reader.take(ROW, &[0; 8]).is_err(), "a row of the wrong width");
        assert!(!reader.take(FIRST_USER_TAG, &[]).unwrap());
    }
}
