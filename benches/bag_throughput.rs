//! Bag speed: sustained logging rate through the threaded writer (to a finished bag on
//! disk), the cost of one `write` call as the control loop pays it, and reading speed.
//! Run: `cargo bench --bench bag_throughput`.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use reflex_nav::bag::cdr::CdrWriter;
use reflex_nav::bag::{BagReader, BagWriter, BagWriterOptions, QosProfile, TopicSpec};

const MESSAGES: u64 = 100_000;

/// A message of about a StepCommand's size (~180 bytes of CDR).
fn payload(i: u64) -> Vec<u8> {
    let mut w = CdrWriter::new();
    w.i32(i as i32).u32(0).string("map");
    for k in 0..18 {
        w.f64(i as f64 * 0.001 + f64::from(k));
    }
    w.string("deterministic").finish()
}

fn spec(topic: &str) -> TopicSpec {
    TopicSpec {
        topic: topic.to_string(),
        type_name: "reflex_nav_msgs/msg/StepCommand".to_string(),
        schema_text: "std_msgs/Header header\nfloat64[18] values\nstring mode\n".to_string(),
        offered_qos: vec![QosProfile::reliable(10)],
    }
}

/// Logs `MESSAGES` messages over 4 topics and closes the bag; returns the elapsed time.
/// A refused message is retried (so this measures what the writer sustains).
fn log_bag(dir: &std::path::Path) -> Duration {
    let payloads: Vec<Vec<u8>> = (0..MESSAGES).map(payload).collect();
    let start = Instant::now();
    let bag = BagWriter::create(dir, BagWriterOptions::default()).unwrap();
    let topics: Vec<_> = ["/step", "/pose", "/obstacles", "/learning"]
        .iter()
        .map(|t| bag.add_topic(spec(t)).unwrap())
        .collect();
    for (i, p) in payloads.into_iter().enumerate() {
        let t = 1_700_000_000_000_000_000 + i as u64 * 1000;
        let topic = &topics[i % topics.len()];
        while !bag.write(topic, t, t, p.clone()) {
            std::thread::yield_now();
        }
    }
    let summary = bag.close().unwrap();
    assert_eq!(summary.message_count, MESSAGES);
    start.elapsed()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("bag");
    g.sample_size(10);
    g.throughput(Throughput::Elements(MESSAGES));
    g.bench_function("log_100k_messages_to_finished_bag", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                let tmp = tempfile::tempdir().unwrap();
                total += log_bag(&tmp.path().join("bench"));
            }
            total
        })
    });

    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("read_bench");
    log_bag(&dir);
    g.bench_function("read_100k_messages", |b| {
        b.iter(|| {
            let reader = BagReader::open(&dir).unwrap();
            let mut bytes = 0usize;
            for m in reader.messages() {
                bytes += m.unwrap().data.len();
            }
            black_box(bytes)
        })
    });

    // The control loop's cost: one non-blocking write (the writer drains concurrently).
    g.throughput(Throughput::Elements(1));
    let tmp2 = tempfile::tempdir().unwrap();
    let bag = BagWriter::create(&tmp2.path().join("enqueue"), BagWriterOptions::default()).unwrap();
    let topic = bag.add_topic(spec("/step")).unwrap();
    let p = payload(7);
    let mut t = 0u64;
    g.bench_function("write_call", |b| {
        b.iter(|| {
            t += 1;
            black_box(bag.write(&topic, t, t, p.clone()))
        })
    });
    let stats = bag.stats();
    eprintln!(
        "write_call: {} enqueued, {} dropped (queue full) during the measurement",
        stats.enqueued, stats.dropped_queue_full
    );
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
