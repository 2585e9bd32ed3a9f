//! Rewrites what is readable of a damaged bag (a recorder killed mid-file, a truncated copy)
//! into a clean bag directory, like `ros2 bag reindex` / `mcap recover`: tools that need
//! a finished file (an index, a footer) can then open it.

use std::path::Path;
use std::sync::Arc;

use super::bag_dir_writer::{
    AddTopicError, BagCreateError, BagDirWriter, BagSummary, BagWriteError, BagWriterOptions,
    TopicSpec,
};
use super::bag_reader::{BagReader, Damage, OpenError, ReadTopic};

/// What a recovery kept and what it found damaged.
#[derive(Debug, Clone)]
pub struct RecoverReport {
    pub summary: BagSummary,
    pub damage: Vec<Damage>,
}

/// Why a recovery could not be done.
#[derive(Debug, thiserror::Error)]
pub enum RecoverError {
    #[error(transparent)]
    Open(#[from] OpenError),
    #[error(transparent)]
    Create(#[from] BagCreateError),
    #[error(transparent)]
    Write(#[from] BagWriteError),
    #[error(transparent)]
    Topic(#[from] AddTopicError),
    #[error(
        "topic {topic}: schema encoding `{schema}` / message encoding `{message}` is not ros2msg/cdr"
    )]
    NotRos2 {
        topic: String,
        schema: String,
        message: String,
    },
}

/// Copies every readable message of `src` (file or directory) into a new bag at `dst`.
pub fn recover(
    src: &Path,
    dst: &Path,
    options: BagWriterOptions,
) -> Result<RecoverReport, RecoverError> {
    let reader = BagReader::open(src)?;
    let mut out = BagDirWriter::create(dst, options)?;
    let mut known: Vec<Arc<ReadTopic>> = Vec::new();
    let mut damage = Vec::new();
    let mut messages = reader.messages();
    let add = |out: &mut BagDirWriter, t: &ReadTopic| -> Result<usize, RecoverError> {
        if t.schema_encoding != "ros2msg" || t.message_encoding != "cdr" {
            return Err(RecoverError::NotRos2 {
                topic: t.topic.clone(),
                schema: t.schema_encoding.clone(),
                message: t.message_encoding.clone(),
            });
        }
        Ok(out.add_topic(TopicSpec {
            topic: t.topic.clone(),
            type_name: t.type_name.clone(),
            schema_text: t.schema_text.clone(),
            offered_qos: t.offered_qos.clone(),
        })?)
    };
    for item in messages.by_ref() {
        match item {
            Ok(m) => {
                let index = match known.iter().position(|t| Arc::ptr_eq(t, &m.topic)) {
                    Some(i) => i,
                    None => {
                        let i = add(&mut out, &m.topic)?;
                        known.push(m.topic.clone());
                        i
                    }
                };
                out.write(index, m.log_time, m.publish_time, &m.data)?;
            }
            Err(d) => damage.push(d),
        }
    }
    for t in messages.topics() {
        if !known.iter().any(|k| Arc::ptr_eq(k, t)) {
            add(&mut out, t)?;
            known.push(t.clone());
        }
    }
    Ok(RecoverReport {
        summary: out.close()?,
        damage,
    })
}
