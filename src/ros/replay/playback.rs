//! `reflex-nav replay BAG --publish`: plays a bag over DDS like `ros2 bag play`. Each topic
//! gets a raw RustDDS writer (the recorded CDR bodies go out unchanged) with the QoS of its
//! first `offered_qos_profiles` entry, on the ROS 2 topic mapping (`rt/<name>`,
//! `pkg::msg::dds_::Type_`). Messages keep their recorded spacing divided by `rate`;
//! `/clock` (rosgraph_msgs/Clock) carries the bag time when asked for.

use crate::bag::qos_profile::{Durability, History, Reliability};
use crate::bag::{BagMessage, BagReader, QosProfile};
use crate::ros::wire::dual_service::{RawAdapter, RawBody};
use ros2_client::dds::rustdds::{
    self, QosPolicies, QosPolicyBuilder, RepresentationIdentifier, TopicKind, no_key, policy,
};
use std::collections::HashMap;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How to play.
#[derive(Debug, Clone)]
pub struct PlayOptions {
    pub rate: f64,
    pub looping: bool,
    /// Only these topics (empty: all).
    pub topics: Vec<String>,
    /// Skip this much of the bag's start (s).
    pub start_offset_s: f64,
    /// Publish `/clock` at this rate (Hz).
    pub clock_hz: Option<f64>,
    pub domain_id: u16,
    /// Wait this long after creating the writers, for discovery (s).
    pub delay_s: f64,
}

/// What was played.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlayReport {
    pub published: u64,
    pub clock_messages: u64,
    pub loops: u64,
    /// Messages not sent: big-endian CDR or a failed write.
    pub failed: u64,
    pub partial: bool,
    pub damage: Vec<String>,
}

/// Where playback is, for a progress display.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    pub sent: u64,
    pub total: u64,
    /// Bag time since the first played message (s), and the span played (s).
    pub at_s: f64,
    pub span_s: f64,
}

#[derive(Debug, thiserror::Error)]
pub enum PlayError {
    #[error(transparent)]
    Open(#[from] crate::bag::OpenError),
    #[error("rate must be finite and > 0, got {0}")]
    BadRate(f64),
    #[error("--clock rate must be finite and > 0, got {0}")]
    BadClock(f64),
    #[error("no message to play (topics {topics:?}, start offset {offset} s)")]
    Nothing { topics: Vec<String>, offset: f64 },
    #[error("DDS: {0}")]
    Dds(String),
}

/// The DDS type name of `pkg/msg/Type`: `pkg::msg::dds_::Type_`.
pub fn dds_type_name(type_name: &str) -> String {
    let mut parts: Vec<&str> = type_name.split('/').collect();
    if parts.len() == 2 {
        parts.insert(1, "msg");
    }
    match parts.as_slice() {
        [pkg, kind, name] => format!("{pkg}::{kind}::dds_::{name}_"),
        _ => type_name.replace('/', "::"),
    }
}

/// RustDDS QoS for a recorded profile (system default and unknown: reliable, volatile,
/// keep last 10, as rclcpp's default).
pub fn dds_qos(p: Option<&QosProfile>) -> QosPolicies {
    let mut b = QosPolicyBuilder::new();
    let depth = p.map_or(10, |p| p.depth.max(1) as i32);
    b = match p.map(|p| p.history) {
        Some(History::KeepAll) => b.history(policy::History::KeepAll),
        _ => b.history(policy::History::KeepLast { depth }),
    };
    b = match p.map(|p| p.reliability) {
        Some(Reliability::BestEffort) => b.best_effort(),
        _ => b.reliable(rustdds::Duration::from_millis(100)),
    };
    b = match p.map(|p| p.durability) {
        Some(Durability::TransientLocal) => b.durability(policy::Durability::TransientLocal),
        _ => b.durability(policy::Durability::Volatile),
    };
    b.build()
}

fn selected(m: &BagMessage, topics: &[String]) -> bool {
    topics.is_empty() || topics.iter().any(|t| *t == m.topic.topic)
}

/// Plays `bag`. `stop` ends playback early (SIGINT); `progress` is called at most a few
/// times a second.
pub fn play(
    bag: &Path,
    opts: &PlayOptions,
    stop: &AtomicBool,
    mut progress: impl FnMut(Progress),
) -> Result<PlayReport, PlayError> {
    if !(opts.rate.is_finite() && opts.rate > 0.0) {
        return Err(PlayError::BadRate(opts.rate));
    }
    if let Some(hz) = opts.clock_hz
        && !(hz.is_finite() && hz > 0.0)
    {
        return Err(PlayError::BadClock(hz));
    }
    let reader = BagReader::open(bag)?;
    let mut read = reader.read_all();
    read.sort_by_log_time();
    let mut report = PlayReport {
        partial: read.is_partial(),
        damage: read.damage.iter().map(|d| d.to_string()).collect(),
        ..Default::default()
    };
    let first = read.messages.first().map_or(0, |m| m.log_time);
    let offset_ns = (opts.start_offset_s.max(0.0) * 1e9) as u64;
    let messages: Vec<&BagMessage> = read
        .messages
        .iter()
        .filter(|m| selected(m, &opts.topics) && m.log_time >= first + offset_ns)
        .collect();
    let (Some(t0), Some(t1)) = (messages.first(), messages.last()) else {
        return Err(PlayError::Nothing {
            topics: opts.topics.clone(),
            offset: opts.start_offset_s,
        });
    };
    let (t0, t1) = (t0.log_time, t1.log_time);

    let dds = |e: &dyn std::fmt::Display| PlayError::Dds(e.to_string());
    let participant = rustdds::DomainParticipant::new(opts.domain_id).map_err(|e| dds(&e))?;
    let publisher = participant
        .create_publisher(&QosPolicies::qos_none())
        .map_err(|e| dds(&e))?;
    let mut writers: HashMap<(String, String), no_key::DataWriter<RawBody, RawAdapter>> =
        HashMap::new();
    for m in &messages {
        let key = (m.topic.topic.clone(), m.topic.type_name.clone());
        if writers.contains_key(&key) {
            continue;
        }
        let qos = dds_qos(m.topic.offered_qos.first());
        let topic = participant
            .create_topic(
                format!("rt{}", m.topic.topic),
                dds_type_name(&m.topic.type_name),
                &qos,
                TopicKind::NoKey,
            )
            .map_err(|e| dds(&e))?;
        let w = publisher
            .create_datawriter_no_key::<RawBody, RawAdapter>(&topic, Some(qos))
            .map_err(|e| dds(&e))?;
        writers.insert(key, w);
    }
    let clock = match opts.clock_hz {
        None => None,
        Some(_) => {
            let qos = dds_qos(Some(&QosProfile::reliable(1)));
            let topic = participant
                .create_topic(
                    "rt/clock".into(),
                    "rosgraph_msgs::msg::dds_::Clock_".into(),
                    &qos,
                    TopicKind::NoKey,
                )
                .map_err(|e| dds(&e))?;
            Some(
                publisher
                    .create_datawriter_no_key::<RawBody, RawAdapter>(&topic, Some(qos))
                    .map_err(|e| dds(&e))?,
            )
        }
    };
    std::thread::sleep(Duration::from_secs_f64(opts.delay_s.max(0.0)));

    let total = messages.len() as u64;
    let span_s = (t1 - t0) as f64 * 1e-9;
    let clock_period = opts.clock_hz.map(|hz| Duration::from_secs_f64(1.0 / hz));
    loop {
        let start = Instant::now();
        let mut next_clock = start;
        let mut last_progress: Option<Instant> = None;
        for (i, m) in messages.iter().enumerate() {
            let due = start + Duration::from_secs_f64((m.log_time - t0) as f64 * 1e-9 / opts.rate);
            // Sleep until the message is due, publishing /clock on the way.
            loop {
                if stop.load(Ordering::Relaxed) {
                    return Ok(report);
                }
                let now = Instant::now();
                if let (Some(w), Some(p)) = (&clock, clock_period)
                    && now >= next_clock
                {
                    let bag_ns =
                        t0 + (now.duration_since(start).as_secs_f64() * opts.rate * 1e9) as u64;
                    let mut bytes = ((bag_ns / 1_000_000_000) as i32).to_le_bytes().to_vec();
                    bytes.extend_from_slice(&((bag_ns % 1_000_000_000) as u32).to_le_bytes());
                    if w.write(
                        RawBody {
                            bytes,
                            encoding: RepresentationIdentifier::CDR_LE,
                        },
                        None,
                    )
                    .is_ok()
                    {
                        report.clock_messages += 1;
                    }
                    next_clock += p;
                }
                if now >= due {
                    break;
                }
                let mut wake = due.min(now + Duration::from_millis(50));
                if clock.is_some() {
                    wake = wake.min(next_clock);
                }
                std::thread::sleep(wake.saturating_duration_since(now));
            }
            let key = (m.topic.topic.clone(), m.topic.type_name.clone());
            let ok = match (writers.get(&key), m.data.get(..2)) {
                (Some(w), Some([0, 1])) => w
                    .write(
                        RawBody {
                            bytes: m.data[4.min(m.data.len())..].to_vec(),
                            encoding: RepresentationIdentifier::CDR_LE,
                        },
                        None,
                    )
                    .is_ok(),
                _ => false,
            };
            if ok {
                report.published += 1;
            } else {
                report.failed += 1;
            }
            let now = Instant::now();
            if last_progress.is_none_or(|t| now.duration_since(t) >= Duration::from_millis(250))
                || i + 1 == messages.len()
            {
                last_progress = Some(now);
                progress(Progress {
                    sent: i as u64 + 1,
                    total,
                    at_s: (m.log_time - t0) as f64 * 1e-9,
                    span_s,
                });
            }
        }
        report.loops += 1;
        if !opts.looping || stop.load(Ordering::Relaxed) {
            break;
        }
    }
    // Give reliable writers time to deliver the last messages.
    std::thread::sleep(Duration::from_millis(300));
    Ok(report)
}
