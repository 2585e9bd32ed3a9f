//! What reading a bag yields, whatever its storage (MCAP or SQLite): topics, messages,
//! damage reports and open errors. Both storage readers build these; neither imports the
//! other.

use std::path::PathBuf;
use std::sync::Arc;

use super::metadata_yaml::MetadataError;
use super::qos_profile::QosProfile;

/// A topic (an MCAP channel with its schema) as found in a file.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadTopic {
    pub topic: String,
    /// Schema name: `pkg/msg/Type` in ros2 bags.
    pub type_name: String,
    /// `ros2msg`, `ros2idl`, ... (empty when the channel has no schema).
    pub schema_encoding: String,
    pub schema_text: String,
    /// `cdr` in ros2 bags.
    pub message_encoding: String,
    pub offered_qos: Vec<QosProfile>,
    /// Why `offered_qos_profiles` could not be read, if it could not.
    pub qos_error: Option<String>,
}

/// One message, in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct BagMessage {
    pub topic: Arc<ReadTopic>,
    /// Receive time, ns since the epoch.
    pub log_time: u64,
    pub publish_time: u64,
    pub sequence: u32,
    /// The serialised message (CDR with its 4-byte encapsulation header).
    pub data: Vec<u8>,
}

/// Where and how a file is damaged. What precedes it was read; the rest of that file was
/// skipped (unless `skipped_rest` is false: a single bad record inside an intact file).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Damage {
    pub file: PathBuf,
    /// MCAP: offset of the damaged top-level record (or of the end of the file).
    /// SQLite (`.db3`): 0, the database has no byte positions of its own.
    pub offset: u64,
    /// MCAP: index of that top-level record in the file (the magic is not counted).
    /// SQLite: the last message row id read before the damage.
    pub record: u64,
    pub what: String,
    /// Messages read from this file before the damage.
    pub messages_before: u64,
    pub skipped_rest: bool,
}

impl Damage {
    /// Damage at the very start of `file`: nothing of it could be read.
    pub(super) fn whole_file(file: &std::path::Path, what: String) -> Damage {
        Damage {
            file: file.to_path_buf(),
            offset: 0,
            record: 0,
            what,
            messages_before: 0,
            skipped_rest: true,
        }
    }

    fn is_sqlite(&self) -> bool {
        self.file.extension().is_some_and(|e| e == "db3")
    }
}

impl std::fmt::Display for Damage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.is_sqlite() {
            write!(
                f,
                "{}: after message row {}",
                self.file.display(),
                self.record
            )?;
        } else {
            write!(
                f,
                "{}: byte {} (record {})",
                self.file.display(),
                self.offset,
                self.record
            )?;
        }
        write!(
            f,
            ": {}; {} messages before it were read{}",
            self.what,
            self.messages_before,
            if self.skipped_rest {
                ", the rest of this file is skipped"
            } else {
                ""
            }
        )
    }
}

impl std::error::Error for Damage {}

/// The same topic seen again (in the next split file) is the same `Arc`.
pub(super) fn intern(topics: &mut Vec<Arc<ReadTopic>>, topic: ReadTopic) -> Arc<ReadTopic> {
    match topics.iter().find(|t| ***t == topic) {
        Some(t) => t.clone(),
        None => {
            let t = Arc::new(topic);
            topics.push(t.clone());
            t
        }
    }
}

/// Why a bag could not be opened at all.
#[derive(Debug, thiserror::Error)]
pub enum OpenError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Metadata(#[from] MetadataError),
    #[error("{path}: not an MCAP file (bad magic at byte 0)")]
    NotMcap { path: PathBuf },
    #[error("{path}: bag directory has neither metadata.yaml nor .mcap/.db3 files")]
    Empty { path: PathBuf },
    #[error("{path}: not a SQLite 3 database (bad header at byte 0)")]
    NotSqlite { path: PathBuf },
}
