//! MCAP / rosbag2 adapter: writes and reads bags the way rosbag2's MCAP storage does
//! (SPEC §6). It moves opaque CDR bytes with their topic, type name, schema text and QoS;
//! it knows nothing of the path-finder's types, and the core never imports it.
//!
//! - [`BagWriter`]: non-blocking logging (bounded queue, writer thread, drop counting).
//! - [`BagDirWriter`]: the same bag layout written synchronously (offline tools).
//! - [`BagReader`]: bare `.mcap` files and bag directories (MCAP, or rosbag2's older
//!   SQLite `.db3` storage), with damage reports.
//! - [`recover`]: rewrites the readable part of a damaged bag into a clean one.

//!
//! ```
//! use reflex_nav::bag::{cdr::CdrWriter, BagReader, BagWriter, BagWriterOptions, QosProfile, TopicSpec};
//!
//! let dir = std::env::temp_dir().join(format!("reflex_nav_doc_{}", std::process::id()));
//! let bag = BagWriter::create(&dir, BagWriterOptions::default())?;
//! let chatter = bag.add_topic(TopicSpec {
//!     topic: "/chatter".into(),
//!     type_name: "std_msgs/msg/String".into(),
//!     schema_text: "string data\n".into(),
//!     offered_qos: vec![QosProfile::reliable(10)],
//! })?;
//! let t = 1_700_000_000_000_000_000;
//! assert!(bag.write(&chatter, t, t, CdrWriter::new().string("hello").finish()));
//! assert_eq!(bag.close()?.message_count, 1);
//!
//! let read = BagReader::open(&dir)?.read_all();
//! assert!(!read.is_partial());
//! assert_eq!(read.messages[0].topic.type_name, "std_msgs/msg/String");
//! assert_eq!(read.messages[0].data, [0, 1, 0, 0, 6, 0, 0, 0, b'h', b'e', b'l', b'l', b'o', 0]);
//! # std::fs::remove_dir_all(&dir)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod bag_dir_writer;
pub mod bag_message;
pub mod bag_reader;
pub mod bag_recover;
pub mod bag_writer;
pub mod cdr;
pub mod metadata_yaml;
pub mod qos_profile;
mod sqlite3_storage;

pub use bag_dir_writer::{
    AddTopicError, BagCreateError, BagDirWriter, BagSummary, BagWriteError, BagWriterOptions,
    TopicSpec,
};
pub use bag_reader::{BagMessage, BagReader, Damage, OpenError, ReadOutcome, ReadTopic};
pub use bag_recover::{RecoverError, RecoverReport, recover};
pub use bag_writer::{BagSender, BagWriter, DROPPED_KEY, TopicHandle, TopicStats, WriterStats};
pub use qos_profile::QosProfile;
