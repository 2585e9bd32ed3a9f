//! The node's entry in `ros_discovery_info` (rmw_dds_common/ParticipantEntitiesInfo,
//! issue 10 §6), which `ros2 node info` reads. ros2-client lists there only the readers and
//! writers it made itself; the node's services and its action are raw RustDDS entities
//! (both service mappings), so their GUIDs are added here and the whole participant entry
//! is published again on the same topic (reliable, transient local, depth 1).
//!
//! ros2-client's own writer published its (shorter) entry once, before ours; a reader keeps
//! the last sample it takes. Ours is re-sent every [`REPUBLISH_PERIOD_S`] so that a late
//! joiner, which gets both writers' transient-local samples in either order, ends up with
//! ours.

use ros2_client::dds::rustdds::{
    self, GUID, TopicKind, no_key::DataWriter, serialization::CDRSerializerAdapter,
};
use ros2_client::entities_info::{NodeEntitiesInfo, ParticipantEntitiesInfo};
use ros2_client::gid::Gid;
use ros2_client::{Context, builtin_topics::ros_discovery};

/// Seconds between two publications of the node's entry.
pub const REPUBLISH_PERIOD_S: f64 = 2.0;

type Writer = DataWriter<ParticipantEntitiesInfo, CDRSerializerAdapter<ParticipantEntitiesInfo>>;

/// The participant's entry with the node's raw readers and writers added.
pub struct DiscoveryInfo {
    writer: Writer,
    info: ParticipantEntitiesInfo,
}

impl DiscoveryInfo {
    /// The entry of `ctx`'s participant, with `readers` and `writers` added to node `fq_node`.
    pub fn new(
        ctx: &Context,
        fq_node: &str,
        readers: &[GUID],
        writers: &[GUID],
    ) -> Result<DiscoveryInfo, String> {
        let dp = ctx.domain_participant();
        let base = ctx.participant_entities_info();
        let nodes: Vec<NodeEntitiesInfo> = base
            .nodes()
            .iter()
            .cloned()
            .map(|mut n| {
                if n.fully_qualified_name() == fq_node {
                    readers.iter().for_each(|g| n.add_reader(Gid::from(*g)));
                    writers.iter().for_each(|g| n.add_writer(Gid::from(*g)));
                }
                n
            })
            .collect();
        let info = ParticipantEntitiesInfo::new(base.gid(), nodes);
        let qos: &rustdds::QosPolicies = &ros_discovery::QOS_PUB;
        let topic = dp
            .create_topic(
                ros_discovery::TOPIC_NAME.into(),
                ros_discovery::TYPE_NAME.into(),
                qos,
                TopicKind::NoKey,
            )
            .map_err(|e| e.to_string())?;
        let publisher = dp.create_publisher(qos).map_err(|e| e.to_string())?;
        let writer = publisher
            .create_datawriter_no_key_cdr::<ParticipantEntitiesInfo>(&topic, Some(qos.clone()))
            .map_err(|e| e.to_string())?;
        Ok(DiscoveryInfo { writer, info })
    }

    /// The entry's own writer, to be listed too.
    pub fn writer_guid(&self) -> GUID {
        use rustdds::RTPSEntity;
        self.writer.guid()
    }

    /// Publishes the entry.
    pub fn publish(&self) -> Result<(), String> {
        self.writer
            .write(self.info.clone(), None)
            .map_err(|e| e.to_string())
    }
}
