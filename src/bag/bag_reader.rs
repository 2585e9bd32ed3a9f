//! Reads bags: a bare `.mcap` file, or a rosbag2 bag directory (`metadata.yaml` and the
//! files it lists; without `metadata.yaml`, every `.mcap` in it in split order).
//!
//! The data section is walked record by record (no index needed), so files that were never
//! finished (a killed recorder) read up to their last complete chunk. Messages of a chunk are
//! released only after the whole chunk decoded and its CRC matched. Damage (truncation, bad
//! CRC, garbage) is reported as a [`Damage`] that names the file, the byte offset and the
//! record; reading goes on with the next file, and the caller knows the result is partial.

use std::collections::{BTreeMap, VecDeque};
use std::fs::File;
use std::io::{BufReader, Read};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use mcap::records::{Record, op};
use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};

use super::metadata_yaml::{self, BagMetadata};
use super::qos_profile;
use super::sqlite3_storage::{self, Sqlite3Scan};

use super::bag_message::intern;
pub use super::bag_message::{BagMessage, Damage, OpenError, ReadTopic};

/// An opened bag: which files to read, and the metadata if it had some.
#[derive(Debug, Clone)]
pub struct BagReader {
    path: PathBuf,
    files: Vec<PathBuf>,
    metadata: Option<BagMetadata>,
}

/// Everything read from a bag.
#[derive(Debug, Clone)]
pub struct ReadOutcome {
    pub messages: Vec<BagMessage>,
    /// Every topic seen, in order of appearance (topics with no message included).
    pub topics: Vec<Arc<ReadTopic>>,
    pub damage: Vec<Damage>,
}

impl ReadOutcome {
    /// True if something could not be read: the messages are only what came before it.
    pub fn is_partial(&self) -> bool {
        !self.damage.is_empty()
    }

    /// Puts the messages in log-time order, as `ros2 bag play` plays them (stable: messages
    /// with equal times keep their file order). File order, the default, is the order the
    /// recorder handled them in.
    pub fn sort_by_log_time(&mut self) {
        self.messages.sort_by_key(|m| m.log_time);
    }

    /// Where `metadata.yaml` disagrees with what was read (total and per-topic counts,
    /// start time, duration); empty when they agree.
    pub fn disagreements_with(&self, metadata: &BagMetadata) -> Vec<String> {
        let mut out = Vec::new();
        let read = self.messages.len() as u64;
        if metadata.message_count != read {
            out.push(format!(
                "message_count: metadata.yaml says {}, the files hold {read}",
                metadata.message_count
            ));
        }
        let mut counts: BTreeMap<&str, u64> = BTreeMap::new();
        for m in &self.messages {
            *counts.entry(m.topic.topic.as_str()).or_insert(0) += 1;
        }
        for t in &metadata.topics_with_message_count {
            let name = t.topic_metadata.name.as_str();
            let n = counts.remove(name).unwrap_or(0);
            if n != t.message_count {
                out.push(format!(
                    "topic {name}: metadata.yaml says {} messages, the files hold {n}",
                    t.message_count
                ));
            }
        }
        for (name, n) in counts {
            out.push(format!("topic {name}: {n} messages, not in metadata.yaml"));
        }
        let first = self.messages.iter().map(|m| m.log_time).min();
        let last = self.messages.iter().map(|m| m.log_time).max();
        if let (Some(first), Some(last)) = (first, last) {
            if metadata.starting_time.nanoseconds_since_epoch != first {
                out.push(format!(
                    "starting_time: metadata.yaml says {}, the first message is at {first}",
                    metadata.starting_time.nanoseconds_since_epoch
                ));
            }
            if metadata.duration.nanoseconds != last - first {
                out.push(format!(
                    "duration: metadata.yaml says {} ns, the messages span {} ns",
                    metadata.duration.nanoseconds,
                    last - first
                ));
            }
        }
        out
    }
}

impl BagReader {
    /// Opens a bare `.mcap` file or a bag directory (or its `metadata.yaml`).
    pub fn open(path: &Path) -> Result<BagReader, OpenError> {
        if path
            .file_name()
            .is_some_and(|n| n == metadata_yaml::FILE_NAME)
            && let Some(dir) = path.parent()
        {
            let dir = if dir.as_os_str().is_empty() {
                Path::new(".")
            } else {
                dir
            };
            return Self::open(dir);
        }
        let io = |source| OpenError::Io {
            path: path.to_path_buf(),
            source,
        };
        let meta = std::fs::metadata(path).map_err(io)?;
        if !meta.is_dir() {
            if is_db3(path) {
                sqlite3_storage::check_header(path)?;
            } else {
                check_magic(path)?;
            }
            return Ok(BagReader {
                path: path.to_path_buf(),
                files: vec![path.to_path_buf()],
                metadata: None,
            });
        }
        if path.join(metadata_yaml::FILE_NAME).exists() {
            let metadata = BagMetadata::load(path)?;
            // rosbag2 lists paths relative to the bag directory (older versions prefixed
            // the directory name); like rosbag2 and rosbags, take the file name.
            let files = metadata
                .relative_file_paths
                .iter()
                .map(|p| {
                    let name = Path::new(p)
                        .file_name()
                        .map_or_else(|| p.into(), PathBuf::from);
                    path.join(name)
                })
                .collect();
            return Ok(BagReader {
                path: path.to_path_buf(),
                files,
                metadata: Some(metadata),
            });
        }
        let mut files: Vec<PathBuf> = std::fs::read_dir(path)
            .map_err(io)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "mcap" || e == "db3"))
            .collect();
        if files.is_empty() {
            return Err(OpenError::Empty {
                path: path.to_path_buf(),
            });
        }
        files.sort_by_key(|p| split_order(p));
        Ok(BagReader {
            path: path.to_path_buf(),
            files,
            metadata: None,
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The storage files, in reading order.
    pub fn files(&self) -> &[PathBuf] {
        &self.files
    }

    /// `metadata.yaml`, if the bag is a directory that has one.
    pub fn metadata(&self) -> Option<&BagMetadata> {
        self.metadata.as_ref()
    }

    /// How many messages the bag says it holds, without reading it: from `metadata.yaml`,
    /// else from each file's summary statistics. `None` if a file has no summary (it was
    /// never finished). For progress displays; the reading itself is what counts.
    pub fn message_count_hint(&self) -> Option<u64> {
        if let Some(m) = &self.metadata {
            return Some(m.message_count);
        }
        self.files.iter().map(|f| summary_message_count(f)).sum()
    }

    /// Streams the messages in file order; a damaged file yields one `Err(Damage)` and the
    /// stream goes on with the next file.
    pub fn messages(&self) -> Messages {
        Messages {
            files: self.files.clone().into(),
            scan: None,
            queue: VecDeque::new(),
            topics: Vec::new(),
        }
    }

    /// Reads the whole bag into memory.
    pub fn read_all(&self) -> ReadOutcome {
        let mut it = self.messages();
        let mut messages = Vec::new();
        let mut damage = Vec::new();
        for item in it.by_ref() {
            match item {
                Ok(m) => messages.push(m),
                Err(d) => damage.push(d),
            }
        }
        ReadOutcome {
            messages,
            topics: it.topics,
            damage,
        }
    }
}

/// The message count of a finished file's Statistics record (footer, then summary section).
fn summary_message_count(path: &Path) -> Option<u64> {
    use std::io::{Seek, SeekFrom};
    let mut f = File::open(path).ok()?;
    let len = f.metadata().ok()?.len();
    // Footer record (9 + 20 bytes) then the end magic (8).
    let mut tail = [0u8; 37];
    f.seek(SeekFrom::Start(len.checked_sub(37)?)).ok()?;
    f.read_exact(&mut tail).ok()?;
    if tail[29..] != *mcap::MAGIC || tail[0] != op::FOOTER {
        return None;
    }
    let Ok(Record::Footer(footer)) = mcap::parse_record(op::FOOTER, &tail[9..29]) else {
        return None;
    };
    let end = len - 37;
    if footer.summary_start == 0 || footer.summary_start >= end {
        return None;
    }
    let mut summary = vec![0u8; usize::try_from(end - footer.summary_start).ok()?];
    f.seek(SeekFrom::Start(footer.summary_start)).ok()?;
    f.read_exact(&mut summary).ok()?;
    let mut at = 0usize;
    while at + 9 <= summary.len() {
        let opcode = summary[at];
        let body_len =
            usize::try_from(u64::from_le_bytes(summary[at + 1..at + 9].try_into().ok()?)).ok()?;
        let body = summary.get(at + 9..at.checked_add(9)?.checked_add(body_len)?)?;
        if opcode == op::STATISTICS {
            return match mcap::parse_record(opcode, body) {
                Ok(Record::Statistics(s)) => Some(s.message_count),
                _ => None,
            };
        }
        at += 9 + body_len;
    }
    None
}

/// `name_12.mcap` sorts after `name_2.mcap`.
fn split_order(p: &Path) -> (String, u64, String) {
    let stem = p
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    match stem.rsplit_once('_') {
        Some((head, n)) if n.parse::<u64>().is_ok() => {
            (head.to_string(), n.parse().unwrap_or(0), stem.clone())
        }
        _ => (stem.clone(), 0, stem),
    }
}

fn check_magic(path: &Path) -> Result<(), OpenError> {
    let mut f = File::open(path).map_err(|source| OpenError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut magic = [0u8; 8];
    let ok = f.read_exact(&mut magic).is_ok() && magic == mcap::MAGIC;
    if ok {
        Ok(())
    } else {
        Err(OpenError::NotMcap {
            path: path.to_path_buf(),
        })
    }
}

/// Iterator over the messages of a bag (see [`BagReader::messages`]).
pub struct Messages {
    files: VecDeque<PathBuf>,
    scan: Option<Scan>,
    queue: VecDeque<Result<BagMessage, Damage>>,
    topics: Vec<Arc<ReadTopic>>,
}

impl Messages {
    /// Topics seen so far (all of them once the iterator is exhausted).
    pub fn topics(&self) -> &[Arc<ReadTopic>] {
        &self.topics
    }
}

impl Iterator for Messages {
    type Item = Result<BagMessage, Damage>;

    fn next(&mut self) -> Option<Self::Item> {
        loop {
            if let Some(item) = self.queue.pop_front() {
                return Some(item);
            }
            match &mut self.scan {
                Some(scan) => {
                    let more = match scan {
                        Scan::Mcap(s) => s.step(&mut self.queue, &mut self.topics),
                        Scan::Sqlite(s) => s.step(&mut self.queue),
                    };
                    if !more {
                        self.scan = None;
                    }
                }
                None => {
                    let file = self.files.pop_front()?;
                    let opened = if is_db3(&file) {
                        Sqlite3Scan::open(&file, &mut self.topics).map(Scan::Sqlite)
                    } else {
                        FileScan::open(&file).map(Scan::Mcap)
                    };
                    match opened {
                        Ok(scan) => self.scan = Some(scan),
                        Err(d) => self.queue.push_back(Err(d)),
                    }
                }
            }
        }
    }
}

/// The reading state of one storage file.
enum Scan {
    Mcap(FileScan),
    Sqlite(Sqlite3Scan),
}

fn is_db3(path: &Path) -> bool {
    path.extension().is_some_and(|e| e == "db3")
}

/// Largest record we accept (a chunk of a sane writer is a few MiB; rosbag2's default is
/// under 1 MiB). Guards against allocating garbage lengths.
const MAX_RECORD: u64 = 1 << 30;

/// Largest chunk we decompress. The reader allocates the whole uncompressed size before
/// decompressing (to check its CRC first), so a 1 KiB chunk that claims a gigabyte would
/// take a gigabyte (found by the `bag_mcap` fuzz target). rosbag2 writes 768 KiB chunks; a
/// message larger than that gets a chunk of its own, so this bounds one message too.
pub const MAX_CHUNK_UNCOMPRESSED: u64 = 64 << 20;

/// Refuses an uncompressed size that the compressed bytes cannot hold: above
/// [`MAX_CHUNK_UNCOMPRESSED`], or beyond what the compression can expand to (none: the
/// same size; LZ4: under 256 times; zstd: under 32,768 times, a 128 KiB RLE block from 4
/// bytes), with 64 KiB of slack for frame headers.
fn check_uncompressed_size(
    compression: &str,
    claimed: u64,
    chunk_len: usize,
) -> Result<(), String> {
    let n = chunk_len as u64;
    let ratio_bound = match compression {
        "" => n,
        "lz4" => n.saturating_mul(256).saturating_add(64 << 10),
        "zstd" => n.saturating_mul(32_768).saturating_add(64 << 10),
        // The decompressor refuses it.
        _ => return Ok(()),
    };
    let bound = ratio_bound.min(MAX_CHUNK_UNCOMPRESSED);
    if claimed > bound {
        return Err(format!(
            "uncompressed size {claimed} is implausible for a {n}-byte chunk ({}; at most {bound})",
            if compression.is_empty() {
                "uncompressed"
            } else {
                compression
            }
        ));
    }
    Ok(())
}

/// Checks that the records of an uncompressed chunk stay inside it. (mcap 0.26's linear
/// reader subtracts a record's length from what is left of the chunk unchecked: a record
/// that overruns its chunk overflowed, a panic with overflow checks and a wrap without,
/// found by the `bag_mcap` fuzz target.)
fn check_record_lengths(records: &[u8]) -> Result<(), String> {
    let mut at = 0usize;
    while at < records.len() {
        let end = records
            .get(at + 1..at + 9)
            .and_then(|b| <[u8; 8]>::try_from(b).ok())
            .map(u64::from_le_bytes)
            .and_then(|len| usize::try_from(len).ok())
            .and_then(|len| (at + 9).checked_add(len))
            .filter(|&end| end <= records.len())
            .ok_or_else(|| {
                format!("record at byte {at} of the chunk's records overruns the chunk")
            })?;
        at = end;
    }
    Ok(())
}

/// One part of a record's layout, for [`parse_record`]'s check.
#[derive(Clone, Copy)]
enum Field {
    /// Bytes of fixed size.
    Fixed(usize),
    /// A u32-length-prefixed string or byte array.
    Str,
    /// A u32-byte-length-prefixed map of strings to strings.
    StrMap,
    /// A u32-byte-length-prefixed map of fixed-size entries (u16 → u64: 10 bytes).
    IntMap(usize),
}

/// `mcap::parse_record`, after checking that every length-prefixed string, byte array and
/// map of a record fits in the record. (mcap 0.26 reads them with binrw, which reserves the
/// claimed length, up to 4 GiB, before reading: a 13 KiB file asked for over 256 MiB, found
/// by the `bag_mcap` fuzz target; where memory is not overcommitted that aborts the reader.)
/// Chunk, schema and channel records since fuzz finding 6; header, metadata and metadata
/// index since finding 8 (a header record inside a chunk claimed a profile string over
/// 256 MiB); attachment, attachment index and chunk index since finding 10, found by hand
/// (records inside a chunk are parsed whatever their opcode). An attachment must also
/// have room for its data length and CRC: mcap 0.26 slices `body[header..len - 4]`, a
/// panic when fewer than 4 bytes follow its data length (finding 11). Message index and
/// statistics need no check: their only prefixed fields are maps of fixed-size entries
/// that mcap reads entry by entry into a growing `Vec` / `BTreeMap`, with no reservation
/// by the claimed length (docs/fuzzing.md, finding 10).
fn parse_record(opcode: u8, body: &[u8]) -> Result<Record<'_>, String> {
    use Field::{Fixed, IntMap, Str, StrMap};
    let fields: &[Field] = match opcode {
        op::HEADER => &[Str, Str],
        op::CHUNK => &[Fixed(28), Str],
        op::SCHEMA => &[Fixed(2), Str, Str, Str],
        op::METADATA => &[Str, StrMap],
        op::METADATA_INDEX => &[Fixed(16), Str],
        op::CHANNEL => &[Fixed(4), Str, Str, StrMap],
        // Log and create time, name, media type, then the data's u64 length (mcap checks
        // it against what follows) and, after the data, a u32 CRC.
        op::ATTACHMENT => &[Fixed(16), Str, Str, Fixed(8 + 4)],
        // Offset, length, log and create time, data size; name, media type.
        op::ATTACHMENT_INDEX => &[Fixed(40), Str, Str],
        // Start and end time, chunk offset and length; the message index offsets (u16 →
        // u64), the message index length; compression; two sizes after it.
        op::CHUNK_INDEX => &[Fixed(32), IntMap(10), Fixed(8), Str],
        _ => &[],
    };
    let mut at = 0usize;
    for field in fields {
        let end = match *field {
            Fixed(n) => at
                .checked_add(n)
                .filter(|&end| end <= body.len())
                .ok_or_else(|| format!("the record ends inside its fixed fields at byte {at}"))?,
            Str => prefixed_end(body, at, body.len())?,
            StrMap => {
                let end = prefixed_end(body, at, body.len())?;
                let mut entry = at + 4;
                while entry < end {
                    entry = prefixed_end(body, entry, end)?;
                    entry = prefixed_end(body, entry, end)?;
                }
                end
            }
            IntMap(entry) => {
                let end = prefixed_end(body, at, body.len())?;
                // mcap reads whole entries until it has read the claimed bytes: a length
                // that is not whole entries would put what follows elsewhere.
                if !(end - at - 4).is_multiple_of(entry) {
                    return Err(format!(
                        "a map at byte {at} of the record is not a whole number of entries"
                    ));
                }
                end
            }
        };
        at = end;
    }
    mcap::parse_record(opcode, body).map_err(|e| e.to_string())
}

/// The end of the u32-length-prefixed field at `at`, if it ends by `limit`.
fn prefixed_end(body: &[u8], at: usize, limit: usize) -> Result<usize, String> {
    body.get(at..at + 4)
        .and_then(|b| <[u8; 4]>::try_from(b).ok())
        .map(|b| u32::from_le_bytes(b) as usize)
        .and_then(|len| (at + 4).checked_add(len))
        .filter(|&end| end <= limit)
        .ok_or_else(|| format!("a length at byte {at} of the record overruns it"))
}

/// Reading state of one file.
struct FileScan {
    path: PathBuf,
    input: BufReader<File>,
    len: u64,
    offset: u64,
    record: u64,
    messages: u64,
    schemas: BTreeMap<u16, (String, String, String)>,
    channels: BTreeMap<u16, Arc<ReadTopic>>,
}

impl FileScan {
    fn open(path: &Path) -> Result<FileScan, Damage> {
        let damage = |what: String| Damage::whole_file(path, what);
        let f = File::open(path).map_err(|e| damage(format!("cannot open: {e}")))?;
        let len = f
            .metadata()
            .map_err(|e| damage(format!("cannot stat: {e}")))?
            .len();
        let mut input = BufReader::with_capacity(1 << 20, f);
        let mut magic = [0u8; 8];
        if input.read_exact(&mut magic).is_err() || magic != mcap::MAGIC {
            return Err(damage("not an MCAP file (bad magic)".to_string()));
        }
        Ok(FileScan {
            path: path.to_path_buf(),
            input,
            len,
            offset: 8,
            record: 0,
            messages: 0,
            schemas: BTreeMap::new(),
            channels: BTreeMap::new(),
        })
    }

    fn damage(&self, what: String, skipped_rest: bool) -> Damage {
        Damage {
            file: self.path.clone(),
            offset: self.offset,
            record: self.record,
            what,
            messages_before: self.messages,
            skipped_rest,
        }
    }

    /// Reads one top-level record, queueing its messages (or a damage). False at the end.
    fn step(
        &mut self,
        queue: &mut VecDeque<Result<BagMessage, Damage>>,
        topics: &mut Vec<Arc<ReadTopic>>,
    ) -> bool {
        let remaining = self.len - self.offset;
        if remaining == 0 {
            let d = self.damage(
                format!(
                    "file ends after {} complete records without a data-end record: \
                     the writer did not finish it (killed, or still writing)",
                    self.record
                ),
                true,
            );
            queue.push_back(Err(d));
            return false;
        }
        let mut head = [0u8; 9];
        if remaining < 9 || self.input.read_exact(&mut head).is_err() {
            let d = self.damage(
                format!("truncated record header ({remaining} bytes left, 9 needed)"),
                true,
            );
            queue.push_back(Err(d));
            return false;
        }
        let opcode = head[0];
        let mut len_bytes = [0u8; 8];
        len_bytes.copy_from_slice(&head[1..]);
        let body_len = u64::from_le_bytes(len_bytes);
        if body_len > remaining - 9 {
            let d = self.damage(
                format!(
                    "truncated {} record: it claims {body_len} bytes, the file has {} left",
                    opcode_name(opcode),
                    remaining - 9
                ),
                true,
            );
            queue.push_back(Err(d));
            return false;
        }
        if opcode == 0 {
            // Reserved in MCAP; what a zero-filled tail (a crash of the machine) looks like.
            let d = self.damage(
                "invalid record opcode 0x00 (zeroed or garbage data)".to_string(),
                true,
            );
            queue.push_back(Err(d));
            return false;
        }
        if body_len > MAX_RECORD {
            let d = self.damage(
                format!(
                    "{} record of {body_len} bytes is implausibly large",
                    opcode_name(opcode)
                ),
                true,
            );
            queue.push_back(Err(d));
            return false;
        }
        let mut body = vec![0u8; body_len as usize];
        if let Err(e) = self.input.read_exact(&mut body) {
            let d = self.damage(format!("read error: {e}"), true);
            queue.push_back(Err(d));
            return false;
        }
        let go_on = match opcode {
            op::DATA_END | op::FOOTER => false,
            op::SCHEMA | op::CHANNEL | op::MESSAGE => {
                let mut out = Vec::new();
                match parse_record(opcode, &body).and_then(|r| self.absorb(r, &mut out, topics)) {
                    Ok(()) => {
                        self.messages += out.len() as u64;
                        queue.extend(out.into_iter().map(Ok));
                    }
                    Err(what) => {
                        queue.push_back(Err(self
                            .damage(format!("bad {} record: {what}", opcode_name(opcode)), false)));
                    }
                }
                true
            }
            op::CHUNK => match self.read_chunk(&body, topics) {
                Ok(out) => {
                    self.messages += out.len() as u64;
                    queue.extend(out.into_iter().map(Ok));
                    true
                }
                Err(what) => {
                    // A chunk whose length was intact but whose content is not: skip just it.
                    queue.push_back(Err(self.damage(format!("bad chunk: {what}"), false)));
                    true
                }
            },
            // Indexes, attachments, metadata, statistics, private records: not needed.
            _ => true,
        };
        self.offset += 9 + body_len;
        self.record += 1;
        go_on
    }

    /// Decodes a whole chunk; its messages are returned only if all of it is sound.
    fn read_chunk(
        &mut self,
        body: &[u8],
        topics: &mut Vec<Arc<ReadTopic>>,
    ) -> Result<Vec<BagMessage>, String> {
        let Record::Chunk { header, data } = parse_record(op::CHUNK, body)? else {
            return Err("not a chunk".to_string());
        };
        check_uncompressed_size(&header.compression, header.uncompressed_size, body.len())?;
        if header.compression.is_empty() {
            check_record_lengths(&data)?;
        }
        // Decompress and check the CRC of the whole chunk before parsing any record in it,
        // so that garbage never reaches the record parser. No record inside the chunk can be
        // longer than the chunk's content: mcap reserves a record's claimed length before it
        // decompresses it, so without this bound a record claiming 1 GiB in a 17 KiB chunk
        // allocated it (fuzz finding 9).
        let limit = (body.len() as u64)
            .max(header.uncompressed_size)
            .min(MAX_RECORD);
        let options = LinearReaderOptions::default()
            .with_skip_start_magic(true)
            .with_skip_end_magic(true)
            .with_prevalidate_chunk_crcs(true)
            .with_record_length_limit(limit as usize);
        let mut reader = LinearReader::new_with_options(options);
        let buf = reader.insert(9 + body.len());
        buf[0] = op::CHUNK;
        buf[1..9].copy_from_slice(&(body.len() as u64).to_le_bytes());
        buf[9..].copy_from_slice(body);
        reader.notify_read(9 + body.len());
        let mut out = Vec::new();
        loop {
            let record = match reader.next_event() {
                None => break,
                Some(Err(e)) => return Err(e.to_string()),
                Some(Ok(LinearReadEvent::ReadRequest(_))) => None,
                Some(Ok(LinearReadEvent::Record { opcode, data })) => {
                    Some(parse_record(opcode, data).map(Record::into_owned)?)
                }
            };
            match record {
                // The whole chunk was given: a request for more is the end of it.
                None => reader.notify_read(0),
                Some(record) => self.absorb(record, &mut out, topics)?,
            }
        }
        Ok(out)
    }

    /// Takes in one schema, channel or message record.
    fn absorb(
        &mut self,
        record: Record<'_>,
        out: &mut Vec<BagMessage>,
        topics: &mut Vec<Arc<ReadTopic>>,
    ) -> Result<(), String> {
        match record {
            Record::Schema { header, data } => {
                let text = String::from_utf8_lossy(&data).into_owned();
                self.schemas
                    .insert(header.id, (header.name, header.encoding, text));
            }
            Record::Channel(ch) => {
                if self.channels.contains_key(&ch.id) {
                    return Ok(());
                }
                let (type_name, schema_encoding, schema_text) =
                    match ch.schema_id {
                        0 => Default::default(),
                        id => self.schemas.get(&id).cloned().ok_or_else(|| {
                            format!("channel {} uses unknown schema {id}", ch.topic)
                        })?,
                    };
                let (offered_qos, qos_error) = match ch.metadata.get("offered_qos_profiles") {
                    None => (Vec::new(), None),
                    Some(text) => match qos_profile::parse_rosbag2_string(text) {
                        Ok(q) => (q, None),
                        Err(e) => (Vec::new(), Some(e.to_string())),
                    },
                };
                let topic = ReadTopic {
                    topic: ch.topic,
                    type_name,
                    schema_encoding,
                    schema_text,
                    message_encoding: ch.message_encoding,
                    offered_qos,
                    qos_error,
                };
                self.channels.insert(ch.id, intern(topics, topic));
            }
            Record::Message { header, data } => {
                let topic = self
                    .channels
                    .get(&header.channel_id)
                    .ok_or_else(|| format!("message on unknown channel {}", header.channel_id))?;
                out.push(BagMessage {
                    topic: topic.clone(),
                    log_time: header.log_time,
                    publish_time: header.publish_time,
                    sequence: header.sequence,
                    data: data.into_owned(),
                });
            }
            _ => {}
        }
        Ok(())
    }
}

fn opcode_name(opcode: u8) -> String {
    match opcode {
        op::HEADER => "header".into(),
        op::FOOTER => "footer".into(),
        op::SCHEMA => "schema".into(),
        op::CHANNEL => "channel".into(),
        op::MESSAGE => "message".into(),
        op::CHUNK => "chunk".into(),
        op::MESSAGE_INDEX => "message index".into(),
        op::CHUNK_INDEX => "chunk index".into(),
        op::ATTACHMENT => "attachment".into(),
        op::ATTACHMENT_INDEX => "attachment index".into(),
        op::STATISTICS => "statistics".into(),
        op::METADATA => "metadata".into(),
        op::METADATA_INDEX => "metadata index".into(),
        op::SUMMARY_OFFSET => "summary offset".into(),
        op::DATA_END => "data end".into(),
        other => format!("opcode 0x{other:02x}"),
    }
}
