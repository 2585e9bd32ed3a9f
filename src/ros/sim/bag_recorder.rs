//! The simulator's [`Recorder`] onto the MCAP bag layer: each topic becomes a rosbag2
//! topic (its `ros2msg` schema from `ros::wire::schema`, its writer's offered QoS) on first sight,
//! each message is queued to the non-blocking [`BagWriter`] as it was on the wire.

use super::dds_task::Recorder;
use crate::bag::{
    BagCreateError, BagSummary, BagWriteError, BagWriter, BagWriterOptions, QosProfile,
    TopicHandle, TopicSpec,
};
use crate::ros::wire::schema::ros2msg_schema;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// A bag being recorded.
pub struct BagRecorder {
    writer: BagWriter,
    /// None: the topic cannot be recorded (no schema); the reason is in `skipped`.
    topics: BTreeMap<String, Option<TopicHandle>>,
    skipped: Vec<String>,
}

impl BagRecorder {
    /// Starts a bag directory at `dir` (which must not exist, or be empty, as rosbag2 asks).
    pub fn create(dir: &Path) -> Result<BagRecorder, BagCreateError> {
        Ok(BagRecorder {
            writer: BagWriter::create(dir, BagWriterOptions::default())?,
            topics: BTreeMap::new(),
            skipped: Vec::new(),
        })
    }

    /// Topics left out, with the reason.
    pub fn skipped(&self) -> &[String] {
        &self.skipped
    }

    /// Finishes the bag (`metadata.yaml` and the last chunk).
    pub fn close(self) -> Result<BagSummary, BagWriteError> {
        self.writer.close()
    }
}

impl Recorder for BagRecorder {
    fn record(&mut self, topic: &str, type_name: &str, qos_depth: u32, time_ns: u64, cdr: &[u8]) {
        if !self.topics.contains_key(topic) {
            let handle = match ros2msg_schema(type_name) {
                Ok(schema_text) => match self.writer.add_topic(TopicSpec {
                    topic: topic.into(),
                    type_name: type_name.into(),
                    schema_text,
                    offered_qos: vec![QosProfile::reliable(qos_depth)],
                }) {
                    Ok(h) => Some(h),
                    Err(e) => {
                        self.skipped.push(format!("{topic}: {e}"));
                        None
                    }
                },
                Err(e) => {
                    self.skipped.push(format!("{topic}: {e}"));
                    None
                }
            };
            self.topics.insert(topic.to_string(), handle);
        }
        if let Some(Some(h)) = self.topics.get(topic) {
            self.writer.write(h, time_ns, time_ns, cdr.to_vec());
        }
    }
}

/// A [`BagRecorder`] the caller keeps a hold of while the simulator records into it.
#[derive(Clone)]
pub struct SharedBag(pub Arc<Mutex<Option<BagRecorder>>>);

impl SharedBag {
    pub fn new(r: BagRecorder) -> SharedBag {
        SharedBag(Arc::new(Mutex::new(Some(r))))
    }

    /// Takes the recorder back (to close it); None if taken already.
    pub fn take(&self) -> Option<BagRecorder> {
        self.0.lock().ok().and_then(|mut g| g.take())
    }
}

impl Recorder for SharedBag {
    fn record(&mut self, topic: &str, type_name: &str, qos_depth: u32, time_ns: u64, cdr: &[u8]) {
        if let Ok(mut g) = self.0.lock()
            && let Some(r) = g.as_mut()
        {
            r.record(topic, type_name, qos_depth, time_ns, cdr);
        }
    }
}
