//! The node's own log (`log_path`): a rosbag2 MCAP bag of what the node received and sent,
//! written by `reflex_nav::bag`'s non-blocking writer. Inputs are logged as they passed the
//! checks (rejected ones are not), outputs as published. The control loop never waits on
//! the disk: a full queue drops messages and counts them (in `metadata.yaml`).

use super::messages::RosMessage;
use super::schema::ros2msg_schema;
use crate::bag::{BagWriter, BagWriterOptions, QosProfile, TopicHandle, TopicSpec};
use ros2_client::dds::rustdds::serialization;
use std::collections::BTreeMap;
use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

/// Why the log could not be started.
#[derive(Debug, thiserror::Error)]
pub enum NodeLogError {
    #[error("log_path {path}: {message}")]
    Create { path: String, message: String },
}

/// An open node log.
pub struct NodeLog {
    bag: BagWriter,
    topics: BTreeMap<String, TopicHandle>,
}

/// The CDR bytes of a message as ROS 2 sends them: encapsulation header `00 01 00 00`
/// (CDR, little endian), then the body.
pub fn cdr_bytes<M: RosMessage>(msg: &M) -> Result<Vec<u8>, String> {
    let body =
        serialization::to_vec::<M, byteorder::LittleEndian>(msg).map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(body.len() + 4);
    out.extend_from_slice(&[0, 1, 0, 0]);
    out.extend_from_slice(&body);
    Ok(out)
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64)
}

impl NodeLog {
    /// Creates the bag directory `path` (which must not exist or be empty), with the
    /// node's parameters in `custom_data`.
    pub fn create(
        path: &Path,
        custom_data: BTreeMap<String, String>,
    ) -> Result<NodeLog, NodeLogError> {
        let options = BagWriterOptions {
            custom_data,
            ..Default::default()
        };
        let bag = BagWriter::create(path, options).map_err(|e| NodeLogError::Create {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(NodeLog {
            bag,
            topics: BTreeMap::new(),
        })
    }

    /// Declares topic `topic` (fully qualified) of type `M` with the QoS it has on the wire.
    pub fn add<M: RosMessage>(&mut self, topic: &str, qos: QosProfile) -> Result<(), NodeLogError> {
        let err = |message: String| NodeLogError::Create {
            path: self.bag.dir().display().to_string(),
            message,
        };
        let type_name = M::type_name();
        let schema_text = ros2msg_schema(&type_name).map_err(|e| err(e.to_string()))?;
        let spec = TopicSpec {
            topic: topic.to_string(),
            type_name,
            schema_text,
            offered_qos: vec![qos],
        };
        let handle = self.bag.add_topic(spec).map_err(|e| err(e.to_string()))?;
        self.topics.insert(topic.to_string(), handle);
        Ok(())
    }

    /// Logs one message on a declared topic; false if it was not logged (unknown topic,
    /// full queue).
    pub fn log<M: RosMessage>(&self, topic: &str, msg: &M) -> bool {
        let (Some(handle), Ok(bytes)) = (self.topics.get(topic), cdr_bytes(msg)) else {
            return false;
        };
        let t = now_ns();
        self.bag.write(handle, t, t, bytes)
    }

    /// Finishes the bag; returns a one-line summary.
    pub fn close(self) -> Result<String, String> {
        let dir = self.bag.dir().display().to_string();
        let stats = self.bag.stats();
        self.bag
            .close()
            .map(|s| {
                format!(
                    "log {dir}: {} messages, {} dropped",
                    s.message_count,
                    stats.dropped()
                )
            })
            .map_err(|e| format!("log {dir}: {e}"))
    }
}
