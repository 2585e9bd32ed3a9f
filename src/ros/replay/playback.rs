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
    check_rates(opts)?;
    let reader = BagReader::open(bag)?;
    let mut read = reader.read_all();
    read.sort_by_log_time();
    let mut report = PlayReport {
        partial: read.is_partial(),
        damage: read.damage.iter().map(|d| d.to_string()).collect(),
        ..Default::default()
    };
    let messages = played_messages(&read.messages, opts)?;
    let (t0, t1) = (messages[0].log_time, messages[messages.len() - 1].log_time);
    let mut out = Writers::create(opts.domain_id, &messages, opts.clock_hz)?;
    std::thread::sleep(Duration::from_secs_f64(opts.delay_s.max(0.0)));
    let total = messages.len() as u64;
    let span_s = (t1 - t0) as f64 * 1e-9;
    loop {
        let start = Instant::now();
        let mut clock = out.clock.take().map(|w| BagClock::new(w, start, t0, opts));
        let mut last_progress: Option<Instant> = None;
        for (i, m) in messages.iter().enumerate() {
            let due = start + Duration::from_secs_f64((m.log_time - t0) as f64 * 1e-9 / opts.rate);
            if !wait_until(due, stop, clock.as_mut(), &mut report) {
                return Ok(report);
            }
            if out.publish(m) {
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
        out.clock = clock.map(|c| c.writer);
        report.loops += 1;
        if !opts.looping || stop.load(Ordering::Relaxed) {
            break;
        }
    }
    // Give reliable writers time to deliver the last messages.
    std::thread::sleep(Duration::from_millis(300));
    Ok(report)
}

fn check_rates(opts: &PlayOptions) -> Result<(), PlayError> {
    if !(opts.rate.is_finite() && opts.rate > 0.0) {
        return Err(PlayError::BadRate(opts.rate));
    }
    if let Some(hz) = opts.clock_hz
        && !(hz.is_finite() && hz > 0.0)
    {
        return Err(PlayError::BadClock(hz));
    }
    Ok(())
}

/// The messages to play (the selected topics, from the start offset on), never empty.
fn played_messages<'a>(
    all: &'a [BagMessage],
    opts: &PlayOptions,
) -> Result<Vec<&'a BagMessage>, PlayError> {
    let first = all.first().map_or(0, |m| m.log_time);
    let offset_ns = (opts.start_offset_s.max(0.0) * 1e9) as u64;
    let messages: Vec<&BagMessage> = all
        .iter()
        .filter(|m| selected(m, &opts.topics) && m.log_time >= first + offset_ns)
        .collect();
    if messages.is_empty() {
        return Err(PlayError::Nothing {
            topics: opts.topics.clone(),
            offset: opts.start_offset_s,
        });
    }
    Ok(messages)
}

type RawWriter = no_key::DataWriter<RawBody, RawAdapter>;

/// One raw writer per played (topic, type), and `/clock`'s when asked for.
struct Writers {
    by_topic: HashMap<(String, String), RawWriter>,
    clock: Option<RawWriter>,
    /// Kept alive while the writers are.
    _participant: rustdds::DomainParticipant,
}

fn dds(e: &dyn std::fmt::Display) -> PlayError {
    PlayError::Dds(e.to_string())
}

impl Writers {
    fn create(
        domain_id: u16,
        messages: &[&BagMessage],
        clock_hz: Option<f64>,
    ) -> Result<Writers, PlayError> {
        let participant = rustdds::DomainParticipant::new(domain_id).map_err(|e| dds(&e))?;
        let publisher = participant
            .create_publisher(&QosPolicies::qos_none())
            .map_err(|e| dds(&e))?;
        let writer = |topic: String, type_name: String, qos: QosPolicies| {
            let topic = participant
                .create_topic(topic, type_name, &qos, TopicKind::NoKey)
                .map_err(|e| dds(&e))?;
            publisher
                .create_datawriter_no_key::<RawBody, RawAdapter>(&topic, Some(qos))
                .map_err(|e| dds(&e))
        };
        let mut by_topic = HashMap::new();
        for m in messages {
            let key = (m.topic.topic.clone(), m.topic.type_name.clone());
            if by_topic.contains_key(&key) {
                continue;
            }
            let w = writer(
                format!("rt{}", m.topic.topic),
                dds_type_name(&m.topic.type_name),
                dds_qos(m.topic.offered_qos.first()),
            )?;
            by_topic.insert(key, w);
        }
        let clock = match clock_hz {
            None => None,
            Some(_) => Some(writer(
                "rt/clock".into(),
                "rosgraph_msgs::msg::dds_::Clock_".into(),
                dds_qos(Some(&QosProfile::reliable(1))),
            )?),
        };
        Ok(Writers {
            by_topic,
            clock,
            _participant: participant,
        })
    }

    /// Sends `m`'s recorded CDR body; false for big-endian CDR or a failed write.
    fn publish(&self, m: &BagMessage) -> bool {
        let key = (m.topic.topic.clone(), m.topic.type_name.clone());
        match (self.by_topic.get(&key), m.data.get(..2)) {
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
        }
    }
}

/// `/clock` carrying the bag time at the playback's rate, published every period.
struct BagClock {
    writer: RawWriter,
    period: Duration,
    next: Instant,
    start: Instant,
    t0: u64,
    rate: f64,
}

impl BagClock {
    fn new(writer: RawWriter, start: Instant, t0: u64, opts: &PlayOptions) -> BagClock {
        let hz = opts.clock_hz.unwrap_or(1.0);
        BagClock {
            writer,
            period: Duration::from_secs_f64(1.0 / hz),
            next: start,
            start,
            t0,
            rate: opts.rate,
        }
    }

    /// Publishes the bag time if a period is due at `now`.
    fn publish_due(&mut self, now: Instant, report: &mut PlayReport) {
        if now < self.next {
            return;
        }
        let bag_ns =
            self.t0 + (now.duration_since(self.start).as_secs_f64() * self.rate * 1e9) as u64;
        let mut bytes = ((bag_ns / 1_000_000_000) as i32).to_le_bytes().to_vec();
        bytes.extend_from_slice(&((bag_ns % 1_000_000_000) as u32).to_le_bytes());
        let body = RawBody {
            bytes,
            encoding: RepresentationIdentifier::CDR_LE,
        };
        if self.writer.write(body, None).is_ok() {
            report.clock_messages += 1;
        }
        self.next += self.period;
    }
}

/// Sleeps until `due`, publishing `/clock` on the way; false when `stop` was raised.
fn wait_until(
    due: Instant,
    stop: &AtomicBool,
    mut clock: Option<&mut BagClock>,
    report: &mut PlayReport,
) -> bool {
    loop {
        if stop.load(Ordering::Relaxed) {
            return false;
        }
        let now = Instant::now();
        if let Some(c) = clock.as_deref_mut() {
            c.publish_due(now, report);
        }
        if now >= due {
            return true;
        }
        let mut wake = due.min(now + Duration::from_millis(50));
        if let Some(c) = &clock {
            wake = wake.min(c.next);
        }
        std::thread::sleep(wake.saturating_duration_since(now));
    }
}
