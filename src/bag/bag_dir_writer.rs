//! Synchronous rosbag2 bag-directory writer: MCAP files with zstd chunks, `metadata.yaml`
//! beside them, size-based rotation. [`super::BagWriter`] runs one of these on its own
//! thread; offline tools (replay output, recovery) use it directly.
//!
//! Crash safety: we decide chunk boundaries ourselves (the mcap crate's automatic chunking
//! is off) and flush every finished chunk to the OS at once, so after a SIGKILL every chunk
//! finished before it is on disk and readable. A chunk is finished when it holds
//! `chunk_bytes` of uncompressed records or its oldest message is `chunk_interval` old.
//! `chunk_interval` applies when [`BagDirWriter::tick`] is called (the writer thread does).
//! `metadata.yaml` is rewritten atomically (when a topic is added, at every new file, at
//! close, otherwise at most once per `metadata_interval` if something changed) with the
//! counts of what is already flushed, so it never claims more than the files hold.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use super::metadata_yaml::{
    self, BagMetadata, FileInformation, MetadataError, Nanoseconds, SinceEpoch, TopicMetadata,
    TopicWithMessageCount,
};
use super::qos_profile::{self, QosProfile};

/// What the caller knows about a topic: everything rosbag2 records, nothing of our types.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicSpec {
    /// Fully qualified ROS name, e.g. `/reflex_nav/step`.
    pub topic: String,
    /// `pkg/msg/Type`.
    pub type_name: String,
    /// The `ros2msg` schema: the type's .msg text, then each dependency after a line of 80
    /// `=` and `MSG: pkg/msg/Type` (rosbag2's layout).
    pub schema_text: String,
    /// The publisher's offered QoS (one profile per publisher; usually one).
    pub offered_qos: Vec<QosProfile>,
}

/// Tuning of the writer. Defaults suit a 10..1000 Hz node: data reaches the disk within
/// a quarter of a second, chunks compress well, files rotate at 512 MiB.
#[derive(Debug, Clone)]
pub struct BagWriterOptions {
    /// Capacity of the queue between the caller and the writer thread (messages).
    pub queue_capacity: usize,
    /// Finish a chunk when it holds this many uncompressed bytes.
    pub chunk_bytes: u64,
    /// Finish a chunk when its oldest message waited this long.
    pub chunk_interval: Duration,
    /// Start a new file when the current one reaches this size (`None`: never).
    pub max_file_bytes: Option<u64>,
    /// Start a new file after this many chunks (`None`: never). The MCAP writer keeps an
    /// index entry per chunk (about 330 bytes) in memory until its file is finished, for
    /// the file's summary; at a chunk every `chunk_interval` a long log would grow by that
    /// without bound (the soak, docs/soak.md: 0.08 MiB a minute) if only size rotated it.
    pub max_file_chunks: Option<u64>,
    /// zstd level (1 fastest .. 19); 0 means zstd's default (3).
    pub compression_level: u32,
    /// At most this often, rewrite `metadata.yaml` with what is flushed so far.
    pub metadata_interval: Duration,
    /// `custom_data` of `metadata.yaml` (the node's parameters at start, for instance).
    pub custom_data: BTreeMap<String, String>,
    /// `ros_distro` of `metadata.yaml`.
    pub ros_distro: String,
}

impl Default for BagWriterOptions {
    fn default() -> Self {
        BagWriterOptions {
            queue_capacity: 65_536,
            chunk_bytes: 512 * 1024,
            chunk_interval: Duration::from_millis(250),
            max_file_bytes: Some(512 * 1024 * 1024),
            // ~0.33 MiB of chunk index; a file every ~4.3 minutes at 4 chunks a second.
            max_file_chunks: Some(1024),
            compression_level: 0,
            metadata_interval: Duration::from_secs(1),
            custom_data: BTreeMap::new(),
            ros_distro: "reflex-nav".to_string(),
        }
    }
}

/// Why a bag could not be created.
#[derive(Debug, thiserror::Error)]
pub enum BagCreateError {
    #[error("{path}: already exists and is not an empty directory (rosbag2 refuses too)")]
    Exists { path: PathBuf },
    #[error("{path}: cannot create the bag directory: {source}")]
    CreateDir {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: bag directory name must be valid UTF-8")]
    BadName { path: PathBuf },
    #[error(transparent)]
    Write(#[from] BagWriteError),
    #[error("cannot start the bag writer thread: {0}")]
    Spawn(std::io::Error),
}

/// Why a topic could not be added.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum AddTopicError {
    #[error("topic `{0}`: must be a fully qualified ROS name (starts with `/`)")]
    BadTopic(String),
    #[error("topic `{topic}`: type `{type_name}` is not of the form pkg/msg/Type")]
    BadType { topic: String, type_name: String },
    #[error("topic `{0}` was already added")]
    Duplicate(String),
    #[error("topic `{topic}`: cannot be written: {error}")]
    Write { topic: String, error: String },
}

/// Why writing failed (the bag up to the last flushed chunk stays readable).
#[derive(Debug, thiserror::Error)]
pub enum BagWriteError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: MCAP writer: {}", with_causes(error))]
    Mcap {
        path: PathBuf,
        /// In the message with its causes (the I/O error: "File too large", "No space
        /// left on device"), not a `source()`, so that chains print it once.
        error: mcap::McapError,
    },
    #[error(transparent)]
    Metadata(#[from] MetadataError),
    #[error("message for topic index {0}, which was never added")]
    UnknownTopic(usize),
    #[error(transparent)]
    Topic(#[from] AddTopicError),
    #[error("the bag writer thread panicked")]
    Panicked,
}

/// An error and its causes, `outer: inner: ...` (the MCAP writer's I/O error says only
/// "I/O error from writing" and keeps the reason in its source).
fn with_causes(e: &dyn std::error::Error) -> String {
    let mut out = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        out.push_str(": ");
        out.push_str(&c.to_string());
        cause = c.source();
    }
    out
}

/// Checks a spec the way rosbag2 would have produced it.
pub fn validate_topic(spec: &TopicSpec) -> Result<(), AddTopicError> {
    if !spec.topic.starts_with('/') || spec.topic.len() < 2 {
        return Err(AddTopicError::BadTopic(spec.topic.clone()));
    }
    let parts: Vec<&str> = spec.type_name.split('/').collect();
    let ok = parts.len() == 3
        && parts[1] == "msg"
        && parts
            .iter()
            .all(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'));
    if !ok {
        return Err(AddTopicError::BadType {
            topic: spec.topic.clone(),
            type_name: spec.type_name.clone(),
        });
    }
    Ok(())
}

/// Per-topic counts of one file (or of the whole bag).
#[derive(Debug, Clone, Default)]
struct Counts {
    per_topic: Vec<u64>,
    first: Option<u64>,
    last: Option<u64>,
}

impl Counts {
    fn add(&mut self, topic: usize, log_time: u64) {
        if self.per_topic.len() <= topic {
            self.per_topic.resize(topic + 1, 0);
        }
        self.per_topic[topic] += 1;
        self.first = Some(self.first.map_or(log_time, |f| f.min(log_time)));
        self.last = Some(self.last.map_or(log_time, |l| l.max(log_time)));
    }
    fn merge(&mut self, other: &Counts) {
        if self.per_topic.len() < other.per_topic.len() {
            self.per_topic.resize(other.per_topic.len(), 0);
        }
        for (a, b) in self.per_topic.iter_mut().zip(&other.per_topic) {
            *a += b;
        }
        for t in [other.first, other.last].into_iter().flatten() {
            self.first = Some(self.first.map_or(t, |f| f.min(t)));
            self.last = Some(self.last.map_or(t, |l| l.max(t)));
        }
    }
    fn total(&self) -> u64 {
        self.per_topic.iter().sum()
    }
    fn start(&self) -> u64 {
        self.first.unwrap_or(0)
    }
    fn duration(&self) -> u64 {
        match (self.first, self.last) {
            (Some(f), Some(l)) => l - f,
            _ => 0,
        }
    }
}

/// One open MCAP file.
struct OpenFile {
    path: PathBuf,
    writer: mcap::Writer<BufWriter<File>>,
    /// MCAP channel id of each topic index, once added to this file.
    channels: Vec<Option<u16>>,
    /// Counts in flushed chunks, and in the chunk being built.
    flushed: Counts,
    pending: Counts,
    pending_bytes: u64,
    pending_since: Option<Instant>,
    /// Chunks finished in this file.
    chunks: u64,
}

/// Counts of what a bag holds, as written into `metadata.yaml`.
#[derive(Debug, Clone, PartialEq)]
pub struct BagSummary {
    pub dir: PathBuf,
    pub files: Vec<PathBuf>,
    pub message_count: u64,
    /// (topic, messages) in the order the topics were added.
    pub topics: Vec<(String, u64)>,
    pub metadata: BagMetadata,
}

/// Writes a bag directory on the calling thread. Not for a control loop (see
/// [`super::BagWriter`]); for tools that may block on the disk.
pub struct BagDirWriter {
    dir: PathBuf,
    name: String,
    options: BagWriterOptions,
    topics: Vec<TopicSpec>,
    sequences: Vec<u32>,
    file: Option<OpenFile>,
    /// Finished files: (name, counts).
    done: Vec<(String, Counts)>,
    metadata_written: Option<Instant>,
    custom_data: BTreeMap<String, String>,
    chunks_flushed: u64,
    /// Something `metadata.yaml` shows changed since it was last written.
    metadata_dirty: bool,
}

impl BagDirWriter {
    /// Creates `dir` (which must not exist, or be empty) and its first file `<name>_0.mcap`.
    pub fn create(dir: &Path, options: BagWriterOptions) -> Result<BagDirWriter, BagCreateError> {
        if dir.exists() {
            let empty = std::fs::read_dir(dir)
                .map(|mut d| d.next().is_none())
                .unwrap_or(false);
            if !empty {
                return Err(BagCreateError::Exists {
                    path: dir.to_path_buf(),
                });
            }
        }
        std::fs::create_dir_all(dir).map_err(|source| BagCreateError::CreateDir {
            path: dir.to_path_buf(),
            source,
        })?;
        let name = dir
            .file_name()
            .and_then(|n| n.to_str())
            .ok_or_else(|| BagCreateError::BadName {
                path: dir.to_path_buf(),
            })?
            .to_string();
        let custom_data = options.custom_data.clone();
        let mut w = BagDirWriter {
            dir: dir.to_path_buf(),
            name,
            options,
            topics: Vec::new(),
            sequences: Vec::new(),
            file: None,
            done: Vec::new(),
            metadata_written: None,
            custom_data,
            chunks_flushed: 0,
            metadata_dirty: true,
        };
        w.open_next_file()?;
        Ok(w)
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Sets one `custom_data` entry of `metadata.yaml` (written at the next rewrite).
    pub fn set_custom_data(&mut self, key: &str, value: &str) {
        self.custom_data.insert(key.to_string(), value.to_string());
        self.metadata_dirty = true;
    }

    /// Adds a topic; returns its index for [`Self::write`].
    pub fn add_topic(&mut self, spec: TopicSpec) -> Result<usize, AddTopicError> {
        validate_topic(&spec)?;
        if self.topics.iter().any(|t| t.topic == spec.topic) {
            return Err(AddTopicError::Duplicate(spec.topic));
        }
        self.topics.push(spec);
        self.sequences.push(0);
        let index = self.topics.len() - 1;
        // The channel goes into the file now, so that a topic without messages is still
        // listed by readers of the bare .mcap (as rosbag2 does), and into metadata.yaml now,
        // so that a crash soon after still lists it.
        let topic = self.topics[index].topic.clone();
        let failed = |e: BagWriteError| AddTopicError::Write {
            topic: topic.clone(),
            error: e.to_string(),
        };
        self.channel(index).map_err(failed)?;
        self.store_metadata().map_err(failed)?;
        Ok(index)
    }

    pub fn topic_count(&self) -> usize {
        self.topics.len()
    }

    fn mcap_err(path: &Path) -> impl Fn(mcap::McapError) -> BagWriteError + '_ {
        move |error| BagWriteError::Mcap {
            path: path.to_path_buf(),
            error,
        }
    }

    fn open_next_file(&mut self) -> Result<(), BagWriteError> {
        let index = self.done.len() + usize::from(self.file.is_some());
        let path = self.dir.join(format!("{}_{index}.mcap", self.name));
        let f = File::create(&path).map_err(|source| BagWriteError::Io {
            path: path.clone(),
            source,
        })?;
        let writer = mcap::WriteOptions::new()
            .profile("ros2")
            .library(format!("reflex-nav {}", env!("CARGO_PKG_VERSION")))
            .compression(Some(mcap::Compression::Zstd))
            .compression_level(self.options.compression_level)
            .compression_threads(0)
            .chunk_size(None)
            .create(BufWriter::with_capacity(256 * 1024, f))
            .map_err(Self::mcap_err(&path))?;
        self.file = Some(OpenFile {
            path,
            writer,
            channels: Vec::new(),
            flushed: Counts::default(),
            pending: Counts::default(),
            pending_bytes: 0,
            pending_since: None,
            chunks: 0,
        });
        for topic in 0..self.topics.len() {
            self.channel(topic)?;
        }
        self.store_metadata()?;
        Ok(())
    }

    /// Adds a topic's schema and channel to the open file if not yet there.
    fn channel(&mut self, topic: usize) -> Result<u16, BagWriteError> {
        let spec = self
            .topics
            .get(topic)
            .ok_or(BagWriteError::UnknownTopic(topic))?;
        let file = self
            .file
            .as_mut()
            .ok_or(BagWriteError::UnknownTopic(topic))?;
        if let Some(Some(id)) = file.channels.get(topic) {
            return Ok(*id);
        }
        let err = Self::mcap_err(&file.path);
        let schema = file
            .writer
            .add_schema(&spec.type_name, "ros2msg", spec.schema_text.as_bytes())
            .map_err(&err)?;
        let metadata = BTreeMap::from([(
            "offered_qos_profiles".to_string(),
            qos_profile::to_rosbag2_string(&spec.offered_qos),
        )]);
        let id = file
            .writer
            .add_channel(schema, &spec.topic, "cdr", &metadata)
            .map_err(&err)?;
        if file.channels.len() <= topic {
            file.channels.resize(topic + 1, None);
        }
        file.channels[topic] = Some(id);
        Ok(id)
    }

    /// Appends one message. `log_time` is when it was received (ns since the epoch, as
    /// rosbag2 records it), `publish_time` when it was sent (the header stamp if unknown).
    pub fn write(
        &mut self,
        topic: usize,
        log_time: u64,
        publish_time: u64,
        cdr: &[u8],
    ) -> Result<(), BagWriteError> {
        let channel_id = self.channel(topic)?;
        let sequence = self.sequences[topic];
        self.sequences[topic] = sequence.wrapping_add(1);
        let Some(file) = self.file.as_mut() else {
            return Err(BagWriteError::UnknownTopic(topic));
        };
        let header = mcap::records::MessageHeader {
            channel_id,
            sequence,
            log_time,
            publish_time,
        };
        file.writer
            .write_to_known_channel(&header, cdr)
            .map_err(Self::mcap_err(&file.path))?;
        file.pending.add(topic, log_time);
        // Opcode, length, header fields, data: the record's uncompressed size.
        file.pending_bytes += 9 + 22 + cdr.len() as u64;
        file.pending_since.get_or_insert_with(Instant::now);
        if file.pending_bytes >= self.options.chunk_bytes {
            self.flush_chunk()?;
        }
        Ok(())
    }

    /// When the current chunk must be finished even if no message comes (for a timer).
    pub fn flush_deadline(&self) -> Option<Instant> {
        let file = self.file.as_ref()?;
        file.pending_since.map(|t| t + self.options.chunk_interval)
    }

    /// Finishes the current chunk if it is due; call from time to time.
    pub fn tick(&mut self, now: Instant) -> Result<(), BagWriteError> {
        if self.flush_deadline().is_some_and(|d| now >= d) {
            self.flush_chunk()?;
        }
        let due = self
            .metadata_written
            .is_none_or(|t| now.duration_since(t) >= self.options.metadata_interval);
        if due && self.metadata_dirty {
            self.store_metadata()?;
        }
        Ok(())
    }

    /// Finishes the current chunk, hands it to the OS, and rotates the file if it is full.
    pub fn flush_chunk(&mut self) -> Result<(), BagWriteError> {
        let Some(file) = self.file.as_mut() else {
            return Ok(());
        };
        if file.pending_since.is_none() {
            return Ok(());
        }
        file.writer.flush().map_err(Self::mcap_err(&file.path))?;
        let pending = std::mem::take(&mut file.pending);
        file.flushed.merge(&pending);
        file.pending_bytes = 0;
        file.pending_since = None;
        file.chunks += 1;
        let chunks = file.chunks;
        self.chunks_flushed += 1;
        self.metadata_dirty = true;
        let size = std::fs::metadata(&file.path)
            .map_err(|source| BagWriteError::Io {
                path: file.path.clone(),
                source,
            })?
            .len();
        let full = self.options.max_file_bytes.is_some_and(|max| size >= max)
            || self
                .options
                .max_file_chunks
                .is_some_and(|max| chunks >= max);
        if full {
            self.finish_file()?;
            self.open_next_file()?;
            release_freed_memory();
        } else if self
            .metadata_written
            .is_none_or(|t| t.elapsed() >= self.options.metadata_interval)
        {
            self.store_metadata()?;
        }
        Ok(())
    }

    /// Finishes the open file: last chunk, rosbag2 metadata record, summary, fsync.
    fn finish_file(&mut self) -> Result<(), BagWriteError> {
        self.flush_chunk_no_rotate()?;
        let inner = self.metadata().to_inner_yaml();
        let Some(mut file) = self.file.take() else {
            return Ok(());
        };
        let err = Self::mcap_err(&file.path);
        file.writer
            .write_metadata(&mcap::records::Metadata {
                name: "rosbag2".to_string(),
                metadata: BTreeMap::from([("serialized_metadata".to_string(), inner)]),
            })
            .map_err(&err)?;
        file.writer.finish().map_err(&err)?;
        let buf = file.writer.into_inner();
        let f = buf.into_inner().map_err(|e| BagWriteError::Io {
            path: file.path.clone(),
            source: e.into_error(),
        })?;
        f.sync_all().map_err(|source| BagWriteError::Io {
            path: file.path.clone(),
            source,
        })?;
        let name = file_name(&file.path);
        self.done.push((name, file.flushed));
        Ok(())
    }

    fn flush_chunk_no_rotate(&mut self) -> Result<(), BagWriteError> {
        let max = self.options.max_file_bytes.take();
        let max_chunks = self.options.max_file_chunks.take();
        let r = self.flush_chunk();
        self.options.max_file_bytes = max;
        self.options.max_file_chunks = max_chunks;
        r
    }

    /// Chunks finished so far (changes whenever [`Self::flushed_counts`] may have).
    pub fn chunks_flushed(&self) -> u64 {
        self.chunks_flushed
    }

    /// Files started so far, and per topic the messages in flushed chunks.
    pub fn flushed_counts(&self) -> (u64, Vec<u64>) {
        let mut all = Counts::default();
        for (_, c) in &self.done {
            all.merge(c);
        }
        if let Some(f) = &self.file {
            all.merge(&f.flushed);
        }
        let mut per_topic = all.per_topic;
        per_topic.resize(self.topics.len(), 0);
        let files = self.done.len() as u64 + u64::from(self.file.is_some());
        (files, per_topic)
    }

    /// The metadata of what is flushed so far (the open file included).
    pub fn metadata(&self) -> BagMetadata {
        let mut files: Vec<(String, &Counts)> =
            self.done.iter().map(|(n, c)| (n.clone(), c)).collect();
        if let Some(f) = &self.file {
            files.push((file_name(&f.path), &f.flushed));
        }
        let mut all = Counts::default();
        for (_, c) in &files {
            all.merge(c);
        }
        let topics = self
            .topics
            .iter()
            .enumerate()
            .map(|(i, t)| TopicWithMessageCount {
                topic_metadata: TopicMetadata {
                    name: t.topic.clone(),
                    type_name: t.type_name.clone(),
                    serialization_format: "cdr".to_string(),
                    offered_qos_profiles: serde_yaml::Value::String(
                        qos_profile::to_rosbag2_string(&t.offered_qos),
                    ),
                    type_description_hash: String::new(),
                },
                message_count: all.per_topic.get(i).copied().unwrap_or(0),
            })
            .collect();
        BagMetadata {
            version: metadata_yaml::WRITTEN_VERSION,
            storage_identifier: "mcap".to_string(),
            duration: Nanoseconds {
                nanoseconds: all.duration(),
            },
            starting_time: SinceEpoch {
                nanoseconds_since_epoch: all.start(),
            },
            message_count: all.total(),
            topics_with_message_count: topics,
            compression_format: String::new(),
            compression_mode: String::new(),
            relative_file_paths: files.iter().map(|(n, _)| n.clone()).collect(),
            files: files
                .iter()
                .map(|(n, c)| FileInformation {
                    path: n.clone(),
                    starting_time: SinceEpoch {
                        nanoseconds_since_epoch: c.start(),
                    },
                    duration: Nanoseconds {
                        nanoseconds: c.duration(),
                    },
                    message_count: c.total(),
                })
                .collect(),
            // An empty map rather than null: a YAML map is what every reader decodes.
            custom_data: Some(self.custom_data.clone()),
            ros_distro: self.options.ros_distro.clone(),
        }
    }

    fn store_metadata(&mut self) -> Result<(), BagWriteError> {
        self.metadata().store(&self.dir)?;
        self.metadata_written = Some(Instant::now());
        self.metadata_dirty = false;
        Ok(())
    }

    /// Flushes, writes each file's summary and the final `metadata.yaml`.
    pub fn close(mut self) -> Result<BagSummary, BagWriteError> {
        self.finish_file()?;
        self.store_metadata()?;
        let metadata = self.metadata();
        Ok(BagSummary {
            dir: self.dir.clone(),
            files: self.done.iter().map(|(n, _)| self.dir.join(n)).collect(),
            message_count: metadata.message_count,
            topics: metadata
                .topics_with_message_count
                .iter()
                .map(|t| (t.topic_metadata.name.clone(), t.message_count))
                .collect(),
            metadata,
        })
    }
}

impl Drop for BagDirWriter {
    /// A writer dropped without [`BagDirWriter::close`] still finalises its file.
    fn drop(&mut self) {
        if self.file.is_some() {
            let _ = self.finish_file();
            let _ = self.store_metadata();
        }
    }
}

/// Hands the memory freed by the finished file back to the OS. Its writer's chunk index
/// (an entry and a small map per chunk, ~0.3 MiB for 1,024 chunks) is many small blocks
/// freed together; glibc keeps such freed memory in the arena of the thread that freed
/// it, so without this the writer's resident memory only ever rises to its high-water
/// mark (docs/soak.md). `malloc_trim` gives back the whole free pages of every arena;
/// it runs once a file (minutes apart), on the writer's thread, not the control loop's.
fn release_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only walks glibc's own free lists (under their locks).
    unsafe {
        libc::malloc_trim(0);
    }
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}
