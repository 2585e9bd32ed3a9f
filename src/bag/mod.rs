//! MCAP / rosbag2 adapter: writes and reads bags the way rosbag2's MCAP storage does
//! (SPEC §6). It moves opaque CDR bytes with their topic, type name, schema text and QoS;
//! it knows nothing of the path-finder's types, and the core never imports it.
//!
//! - [`BagWriter`]: non-blocking logging (bounded queue, writer thread, drop counting).
//! - [`BagDirWriter`]: the same bag layout written synchronously (offline tools).
//! - [`BagReader`]: bare `.mcap` files and bag directories, with damage reports.
//! - [`recover`]: rewrites the readable part of a damaged bag into a clean one.

pub mod bag_dir_writer;
pub mod bag_reader;
pub mod bag_recover;
pub mod bag_writer;
pub mod cdr;
pub mod metadata_yaml;
pub mod qos_profile;

pub use bag_dir_writer::{
    AddTopicError, BagCreateError, BagDirWriter, BagSummary, BagWriteError, BagWriterOptions,
    TopicSpec,
};
pub use bag_reader::{BagMessage, BagReader, Damage, OpenError, ReadOutcome, ReadTopic};
pub use bag_recover::{RecoverError, RecoverReport, recover};
pub use bag_writer::{BagSender, BagWriter, TopicHandle, TopicStats, WriterStats};
pub use qos_profile::QosProfile;
