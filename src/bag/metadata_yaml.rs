//! rosbag2's `metadata.yaml` (the `rosbag2_bagfile_information` document beside the storage
//! files of a bag directory): what we write and what we accept.
//!
//! We write version 8 (rosbag2 Jazzy; read by `ros2 bag info` from Humble on, and by
//! `rosbags`). We read versions 4..=9, storage `mcap` or `sqlite3` (Humble's default); keys that later versions add are ignored, since a
//! bag written by a newer tool must still open (so no `deny_unknown_fields` here: this is a
//! foreign file format, not our configuration).

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::qos_profile::{self, QosParseError, QosProfile};

/// Version of the rosbag2 metadata format that we write.
pub const WRITTEN_VERSION: u32 = 8;
/// Newest version we know how to read.
pub const NEWEST_READ_VERSION: u32 = 9;
/// File name of the metadata inside a bag directory.
pub const FILE_NAME: &str = "metadata.yaml";

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct Nanoseconds {
    pub nanoseconds: u64,
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct SinceEpoch {
    pub nanoseconds_since_epoch: u64,
}

/// `topic_metadata` of one topic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TopicMetadata {
    pub name: String,
    #[serde(rename = "type")]
    pub type_name: String,
    pub serialization_format: String,
    /// A YAML string (v8 and older) or a list (v9): see [`qos_profile`].
    #[serde(default)]
    pub offered_qos_profiles: serde_yaml::Value,
    #[serde(default)]
    pub type_description_hash: String,
}

impl TopicMetadata {
    pub fn offered_qos(&self) -> Result<Vec<QosProfile>, QosParseError> {
        qos_profile::parse_rosbag2_value(&self.offered_qos_profiles)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TopicWithMessageCount {
    pub topic_metadata: TopicMetadata,
    pub message_count: u64,
}

/// One storage file of the bag.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FileInformation {
    pub path: String,
    pub starting_time: SinceEpoch,
    pub duration: Nanoseconds,
    pub message_count: u64,
}

/// The `rosbag2_bagfile_information` document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BagMetadata {
    pub version: u32,
    pub storage_identifier: String,
    pub duration: Nanoseconds,
    pub starting_time: SinceEpoch,
    pub message_count: u64,
    pub topics_with_message_count: Vec<TopicWithMessageCount>,
    #[serde(default)]
    pub compression_format: String,
    #[serde(default)]
    pub compression_mode: String,
    pub relative_file_paths: Vec<String>,
    #[serde(default)]
    pub files: Vec<FileInformation>,
    #[serde(default)]
    pub custom_data: Option<BTreeMap<String, String>>,
    #[serde(default)]
    pub ros_distro: String,
}

#[derive(Debug, Serialize, Deserialize)]
struct Document {
    rosbag2_bagfile_information: BagMetadata,
}

/// Why a `metadata.yaml` could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum MetadataError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not a rosbag2 metadata document: {source}")]
    Yaml {
        path: PathBuf,
        source: serde_yaml::Error,
    },
    #[error(
        "{path}: rosbag2 metadata version {version} is not supported (4..={NEWEST_READ_VERSION})"
    )]
    Version { path: PathBuf, version: u32 },
    #[error("{path}: storage `{storage}` is not supported (only mcap and sqlite3)")]
    Storage { path: PathBuf, storage: String },
    #[error(
        "{path}: compression mode `{mode}` is not supported (only none; MCAP chunks carry their own)"
    )]
    Compression { path: PathBuf, mode: String },
}

impl BagMetadata {
    /// Parses `metadata.yaml` text; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<BagMetadata, MetadataError> {
        let doc: Document = serde_yaml::from_str(text).map_err(|source| MetadataError::Yaml {
            path: path.to_path_buf(),
            source,
        })?;
        let m = doc.rosbag2_bagfile_information;
        if !(4..=NEWEST_READ_VERSION).contains(&m.version) {
            return Err(MetadataError::Version {
                path: path.to_path_buf(),
                version: m.version,
            });
        }
        if m.storage_identifier != "mcap" && m.storage_identifier != "sqlite3" {
            return Err(MetadataError::Storage {
                path: path.to_path_buf(),
                storage: m.storage_identifier,
            });
        }
        let mode = m.compression_mode.to_ascii_lowercase();
        if !(mode.is_empty() || mode == "none") {
            return Err(MetadataError::Compression {
                path: path.to_path_buf(),
                mode: m.compression_mode,
            });
        }
        Ok(m)
    }

    /// Reads `dir/metadata.yaml`.
    pub fn load(dir: &Path) -> Result<BagMetadata, MetadataError> {
        let path = dir.join(FILE_NAME);
        let text = std::fs::read_to_string(&path).map_err(|source| MetadataError::Io {
            path: path.clone(),
            source,
        })?;
        Self::parse(&text, &path)
    }

    /// The document as rosbag2 writes it (top key `rosbag2_bagfile_information`).
    pub fn to_yaml(&self) -> String {
        let doc = Document {
            rosbag2_bagfile_information: self.clone(),
        };
        // Serialising plain structs of strings and integers cannot fail.
        serde_yaml::to_string(&doc).unwrap_or_default()
    }

    /// The inner document alone, as rosbag2 stores it in the MCAP `rosbag2` metadata record.
    pub fn to_inner_yaml(&self) -> String {
        serde_yaml::to_string(self).unwrap_or_default()
    }

    /// Writes `dir/metadata.yaml` atomically (temporary file, fsync, rename), so a crash
    /// leaves either the previous or the new document, never a torn one.
    pub fn store(&self, dir: &Path) -> Result<(), MetadataError> {
        let path = dir.join(FILE_NAME);
        let tmp = dir.join(format!(".{FILE_NAME}.tmp"));
        let io = |source| MetadataError::Io {
            path: path.clone(),
            source,
        };
        let mut f = std::fs::File::create(&tmp).map_err(io)?;
        f.write_all(self.to_yaml().as_bytes()).map_err(io)?;
        f.sync_all().map_err(io)?;
        drop(f);
        std::fs::rename(&tmp, &path).map_err(io)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A metadata.yaml as `ros2 bag record` (Jazzy) writes it, trimmed to one topic.
    const JAZZY: &str = r#"
rosbag2_bagfile_information:
  version: 8
  storage_identifier: mcap
  duration:
    nanoseconds: 2004710588
  starting_time:
    nanoseconds_since_epoch: 1700000000123456789
  message_count: 3
  topics_with_message_count:
    - topic_metadata:
        name: /chatter
        type: std_msgs/msg/String
        serialization_format: cdr
        offered_qos_profiles: "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 9223372036\n    nsec: 854775807\n  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n  liveliness: 1\n  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n  avoid_ros_namespace_conventions: false"
        type_description_hash: RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18
      message_count: 3
  compression_format: ""
  compression_mode: ""
  relative_file_paths:
    - rosbag2_2023_11_14-22_13_20_0.mcap
  files:
    - path: rosbag2_2023_11_14-22_13_20_0.mcap
      starting_time:
        nanoseconds_since_epoch: 1700000000123456789
      duration:
        nanoseconds: 2004710588
      message_count: 3
  custom_data: ~
  ros_distro: jazzy
"#;

    #[test]
    fn reads_a_jazzy_document() {
        let m = BagMetadata::parse(JAZZY, Path::new("metadata.yaml")).unwrap();
        assert_eq!(m.message_count, 3);
        let t = &m.topics_with_message_count[0];
        assert_eq!(t.topic_metadata.type_name, "std_msgs/msg/String");
        let qos = t.topic_metadata.offered_qos().unwrap();
        assert_eq!(qos[0].history, qos_profile::History::Unknown);
        assert_eq!(qos[0].reliability, qos_profile::Reliability::Reliable);
        assert_eq!(qos[0].deadline, qos_profile::INFINITE);
    }

    #[test]
    fn reads_a_humble_version_5_document() {
        let humble = JAZZY
            .replace("version: 8", "version: 5")
            .replace("  custom_data: ~\n  ros_distro: jazzy\n", "")
            .replace(
                "        type_description_hash: RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18\n",
                "",
            );
        assert!(!humble.contains("ros_distro") && !humble.contains("type_description_hash"));
        let m = BagMetadata::parse(&humble, Path::new("metadata.yaml")).unwrap();
        assert_eq!(m.version, 5);
        assert_eq!(m.custom_data, None);
        assert_eq!(
            m.topics_with_message_count[0]
                .topic_metadata
                .type_description_hash,
            ""
        );
    }

    #[test]
    fn written_document_reads_back() {
        let mut m = BagMetadata::parse(JAZZY, Path::new("m")).unwrap();
        m.custom_data = Some(BTreeMap::from([("k".to_string(), "v".to_string())]));
        let again = BagMetadata::parse(&m.to_yaml(), Path::new("m")).unwrap();
        assert_eq!(again, m);
    }

    #[test]
    fn rejects_unknown_version_and_storage_saying_which_file() {
        let newer = JAZZY.replace("version: 8", "version: 10");
        let err = BagMetadata::parse(&newer, Path::new("/x/metadata.yaml")).unwrap_err();
        assert!(err.to_string().contains("/x/metadata.yaml"), "{err}");
        assert!(err.to_string().contains("version 10"), "{err}");
        let other = JAZZY.replace("storage_identifier: mcap", "storage_identifier: hdf5");
        let err = BagMetadata::parse(&other, Path::new("m")).unwrap_err();
        assert!(matches!(err, MetadataError::Storage { .. }), "{err}");
    }
}
