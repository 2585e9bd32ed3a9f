//! The logging front end: a [`BagDirWriter`] on its own thread behind a bounded queue.
//!
//! [`BagWriter::write`] (and [`BagSender::write`] from other threads) never blocks: it
//! hands the bytes to the queue with `try_send`, and when the queue is full (a slow disk)
//! the message is dropped and counted, per topic. A failed disk stops the writer thread's
//! writing; from then on messages are counted as dropped and the error is in
//! [`WriterStats::error`] and the result of [`BagWriter::close`].

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, RecvTimeoutError, Sender, TryRecvError, TrySendError};

use super::bag_dir_writer::{
    AddTopicError, BagCreateError, BagDirWriter, BagSummary, BagWriteError, BagWriterOptions,
    TopicSpec, validate_topic,
};

/// A topic added to a [`BagWriter`]; pass it to `write`. Cheap to clone.
#[derive(Debug, Clone)]
pub struct TopicHandle {
    index: usize,
    entry: Arc<TopicEntry>,
}

impl TopicHandle {
    pub fn topic(&self) -> &str {
        &self.entry.spec.topic
    }
}

#[derive(Debug)]
struct TopicEntry {
    spec: TopicSpec,
    enqueued: AtomicU64,
    dropped: AtomicU64,
    written: AtomicU64,
}

#[derive(Debug, Default)]
struct Shared {
    topics: Mutex<Vec<Arc<TopicEntry>>>,
    topic_count: AtomicUsize,
    dropped_full: AtomicU64,
    dropped_stopped: AtomicU64,
    files: AtomicU64,
    error: Mutex<Option<String>>,
}

enum Command {
    Message {
        topic: usize,
        log_time: u64,
        publish_time: u64,
        data: Vec<u8>,
    },
    Flush(Sender<()>),
    Close,
}

/// Counts of one topic.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicStats {
    pub topic: String,
    /// Accepted into the queue.
    pub enqueued: u64,
    /// Dropped: queue full, or the writer stopped.
    pub dropped: u64,
    /// In chunks already handed to the OS.
    pub written: u64,
}

/// A snapshot of the writer's counters.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WriterStats {
    pub enqueued: u64,
    pub written: u64,
    /// Dropped because the queue was full.
    pub dropped_queue_full: u64,
    /// Dropped because the writer had stopped (closed, or failed on the disk).
    pub dropped_writer_stopped: u64,
    /// Files started so far.
    pub files: u64,
    pub topics: Vec<TopicStats>,
    /// The disk error that stopped the writer, if any.
    pub error: Option<String>,
}

impl WriterStats {
    pub fn dropped(&self) -> u64 {
        self.dropped_queue_full + self.dropped_writer_stopped
    }
}

/// A cloneable, `Send` handle to log from other threads.
#[derive(Debug, Clone)]
pub struct BagSender {
    tx: Sender<Command>,
    shared: Arc<Shared>,
}

impl std::fmt::Debug for Command {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Command")
    }
}

impl BagSender {
    /// Queues one message; never blocks. Returns false if it was dropped (and counted).
    pub fn write(
        &self,
        topic: &TopicHandle,
        log_time: u64,
        publish_time: u64,
        cdr: Vec<u8>,
    ) -> bool {
        let cmd = Command::Message {
            topic: topic.index,
            log_time,
            publish_time,
            data: cdr,
        };
        match self.tx.try_send(cmd) {
            Ok(()) => {
                topic.entry.enqueued.fetch_add(1, Ordering::Relaxed);
                true
            }
            Err(e) => {
                topic.entry.dropped.fetch_add(1, Ordering::Relaxed);
                let counter = match e {
                    TrySendError::Full(_) => &self.shared.dropped_full,
                    TrySendError::Disconnected(_) => &self.shared.dropped_stopped,
                };
                counter.fetch_add(1, Ordering::Relaxed);
                false
            }
        }
    }

    /// Adds a topic (may be called at any time; the writer picks it up on its next turn).
    pub fn add_topic(&self, spec: TopicSpec) -> Result<TopicHandle, AddTopicError> {
        validate_topic(&spec)?;
        let mut topics = self
            .shared
            .topics
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        if topics.iter().any(|t| t.spec.topic == spec.topic) {
            return Err(AddTopicError::Duplicate(spec.topic));
        }
        let entry = Arc::new(TopicEntry {
            spec,
            enqueued: AtomicU64::new(0),
            dropped: AtomicU64::new(0),
            written: AtomicU64::new(0),
        });
        topics.push(entry.clone());
        self.shared
            .topic_count
            .store(topics.len(), Ordering::Release);
        Ok(TopicHandle {
            index: topics.len() - 1,
            entry,
        })
    }

    pub fn stats(&self) -> WriterStats {
        let topics = self
            .shared
            .topics
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        let topics: Vec<TopicStats> = topics
            .iter()
            .map(|t| TopicStats {
                topic: t.spec.topic.clone(),
                enqueued: t.enqueued.load(Ordering::Relaxed),
                dropped: t.dropped.load(Ordering::Relaxed),
                written: t.written.load(Ordering::Relaxed),
            })
            .collect();
        WriterStats {
            enqueued: topics.iter().map(|t| t.enqueued).sum(),
            written: topics.iter().map(|t| t.written).sum(),
            dropped_queue_full: self.shared.dropped_full.load(Ordering::Relaxed),
            dropped_writer_stopped: self.shared.dropped_stopped.load(Ordering::Relaxed),
            files: self.shared.files.load(Ordering::Relaxed),
            topics,
            error: self
                .shared
                .error
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .clone(),
        }
    }
}

/// A rosbag2 bag being written by a background thread. Dropping it finalises the bag
/// (flush, summaries, `metadata.yaml`); [`BagWriter::close`] does the same and says how it went.
#[derive(Debug)]
pub struct BagWriter {
    sender: BagSender,
    dir: PathBuf,
    thread: Option<JoinHandle<Result<BagSummary, BagWriteError>>>,
}

impl BagWriter {
    /// Creates the bag directory and its first file, then starts the writer thread.
    pub fn create(dir: &Path, options: BagWriterOptions) -> Result<BagWriter, BagCreateError> {
        let capacity = options.queue_capacity.max(1);
        let inner = BagDirWriter::create(dir, options)?;
        let (tx, rx) = crossbeam_channel::bounded(capacity);
        let shared = Arc::new(Shared::default());
        shared.files.store(1, Ordering::Relaxed);
        let thread_shared = shared.clone();
        let thread = std::thread::Builder::new()
            .name("bag-writer".to_string())
            .spawn(move || run(inner, rx, thread_shared))
            .map_err(BagCreateError::Spawn)?;
        Ok(BagWriter {
            sender: BagSender { tx, shared },
            dir: dir.to_path_buf(),
            thread: Some(thread),
        })
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// A handle for logging from another thread.
    pub fn sender(&self) -> BagSender {
        self.sender.clone()
    }

    pub fn add_topic(&self, spec: TopicSpec) -> Result<TopicHandle, AddTopicError> {
        self.sender.add_topic(spec)
    }

    /// Queues one message; never blocks. Returns false if it was dropped (and counted).
    pub fn write(
        &self,
        topic: &TopicHandle,
        log_time: u64,
        publish_time: u64,
        cdr: Vec<u8>,
    ) -> bool {
        self.sender.write(topic, log_time, publish_time, cdr)
    }

    pub fn stats(&self) -> WriterStats {
        self.sender.stats()
    }

    /// Waits until everything queued so far is in a finished chunk handed to the OS.
    /// Blocks: for tests and tools, not for the control loop.
    pub fn flush(&self) {
        let (tx, rx) = crossbeam_channel::bounded(1);
        if self.sender.tx.send(Command::Flush(tx)).is_ok() {
            let _ = rx.recv();
        }
    }

    /// Finalises the bag and returns what it holds.
    pub fn close(mut self) -> Result<BagSummary, BagWriteError> {
        self.finish()
    }

    fn finish(&mut self) -> Result<BagSummary, BagWriteError> {
        let Some(thread) = self.thread.take() else {
            return Err(BagWriteError::Panicked);
        };
        // Blocking send: the queue drains, then the thread finalises.
        let _ = self.sender.tx.send(Command::Close);
        thread.join().map_err(|_| BagWriteError::Panicked)?
    }
}

impl Drop for BagWriter {
    fn drop(&mut self) {
        if self.thread.is_some() {
            let _ = self.finish();
        }
    }
}

/// `custom_data` key of `metadata.yaml` with the number of messages dropped.
pub const DROPPED_KEY: &str = "reflex_nav.dropped_messages";

fn total_dropped(shared: &Shared) -> u64 {
    shared.dropped_full.load(Ordering::Relaxed) + shared.dropped_stopped.load(Ordering::Relaxed)
}

/// How long the writer thread sleeps when the queue is empty (bounds the delay of a
/// `close`/`flush`, and how much the queue holds at 100 kHz: 200 messages).
const POLL: Duration = Duration::from_millis(2);

/// The writer thread: drain the queue into the bag, finish chunks on time.
fn run(
    mut bag: BagDirWriter,
    rx: Receiver<Command>,
    shared: Arc<Shared>,
) -> Result<BagSummary, BagWriteError> {
    let mut topics: Vec<Arc<TopicEntry>> = Vec::new();
    let mut failed: Option<BagWriteError> = None;
    let mut published_chunks = 0;
    let mut published_dropped = 0;
    bag.set_custom_data(DROPPED_KEY, "0");
    loop {
        // Poll rather than block: a writer blocked in `recv` must be woken by the sender,
        // a system call on the caller's thread; a push into a polled queue is not.
        let cmd = match rx.try_recv() {
            Ok(cmd) => Ok(cmd),
            Err(TryRecvError::Disconnected) => Err(RecvTimeoutError::Disconnected),
            Err(TryRecvError::Empty) => {
                let until_flush = bag
                    .flush_deadline()
                    .map_or(POLL, |d| d.saturating_duration_since(Instant::now()));
                std::thread::sleep(until_flush.min(POLL));
                Err(RecvTimeoutError::Timeout)
            }
        };
        sync_topics(&mut bag, &mut topics, &shared, &mut failed);
        let mut flush_reply = None;
        let mut close = false;
        match cmd {
            Ok(Command::Message {
                topic,
                log_time,
                publish_time,
                data,
            }) => {
                if failed.is_none() {
                    if let Err(e) = bag.write(topic, log_time, publish_time, &data) {
                        failed = Some(e);
                    }
                } else if let Some(t) = topics.get(topic) {
                    t.dropped.fetch_add(1, Ordering::Relaxed);
                    shared.dropped_stopped.fetch_add(1, Ordering::Relaxed);
                }
            }
            Ok(Command::Flush(reply)) => flush_reply = Some(reply),
            Ok(Command::Close) | Err(RecvTimeoutError::Disconnected) => close = true,
            Err(RecvTimeoutError::Timeout) => {}
        }
        if failed.is_none() {
            let step = if flush_reply.is_some() {
                bag.flush_chunk()
            } else {
                bag.tick(Instant::now())
            };
            if let Err(e) = step {
                failed = Some(e);
            }
            if bag.chunks_flushed() != published_chunks {
                published_chunks = bag.chunks_flushed();
                publish_counts(&bag, &topics, &shared);
                // Keep metadata.yaml's drop count current, for a bag that is never closed.
                let dropped = total_dropped(&shared);
                if dropped != published_dropped {
                    published_dropped = dropped;
                    bag.set_custom_data(DROPPED_KEY, &dropped.to_string());
                }
            }
        }
        if let Some(e) = &failed {
            let mut slot = shared.error.lock().unwrap_or_else(PoisonError::into_inner);
            if slot.is_none() {
                *slot = Some(e.to_string());
            }
        }
        if let Some(reply) = flush_reply {
            let _ = reply.send(());
        }
        if close {
            break;
        }
    }
    // Other senders may still have raced messages in behind the close: count them, then
    // close the queue (later writes see it closed and count themselves).
    for cmd in rx.try_iter() {
        if let Command::Message { topic, .. } = cmd
            && let Some(t) = topics.get(topic)
        {
            t.dropped.fetch_add(1, Ordering::Relaxed);
            shared.dropped_stopped.fetch_add(1, Ordering::Relaxed);
        }
    }
    drop(rx);
    match failed {
        Some(e) => Err(e),
        None => {
            bag.set_custom_data(DROPPED_KEY, &total_dropped(&shared).to_string());
            let summary = bag.close()?;
            for (t, (_, n)) in topics.iter().zip(&summary.topics) {
                t.written.store(*n, Ordering::Relaxed);
            }
            Ok(summary)
        }
    }
}

/// Takes in topics registered since the last turn (so topics without messages are recorded
/// too). After a failure they are only tracked, to count their messages as dropped.
fn sync_topics(
    bag: &mut BagDirWriter,
    topics: &mut Vec<Arc<TopicEntry>>,
    shared: &Shared,
    failed: &mut Option<BagWriteError>,
) {
    if shared.topic_count.load(Ordering::Acquire) == topics.len() {
        return;
    }
    let all = shared.topics.lock().unwrap_or_else(PoisonError::into_inner);
    for entry in &all[topics.len()..] {
        if failed.is_none()
            && let Err(e) = bag.add_topic(entry.spec.clone())
        {
            *failed = Some(e.into());
        }
        topics.push(entry.clone());
    }
}

fn publish_counts(bag: &BagDirWriter, topics: &[Arc<TopicEntry>], shared: &Shared) {
    let (files, per_topic) = bag.flushed_counts();
    shared.files.store(files, Ordering::Relaxed);
    for (t, n) in topics.iter().zip(per_topic) {
        t.written.store(n, Ordering::Relaxed);
    }
}
