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

/// Paces 200,000 writes at 100,000 messages/s (a spin between calls) and prints the
/// distribution of the `write` call's duration and the drops: the control loop's view.
fn latency_at_100k_per_second() {
    let tmp = tempfile::tempdir().unwrap();
    let bag = BagWriter::create(&tmp.path().join("paced"), BagWriterOptions::default()).unwrap();
    let topic = bag.add_topic(spec("/step")).unwrap();
    let payloads: Vec<Vec<u8>> = (0..1000).map(payload).collect();
    let n = 200_000usize;
    let mut calls = Vec::with_capacity(n);
    let start = Instant::now();
    for i in 0..n {
        let due = start + Duration::from_micros(10 * i as u64);
        while Instant::now() < due {
            std::hint::spin_loop();
        }
        let p = payloads[i % payloads.len()].clone();
        let t0 = Instant::now();
        black_box(bag.write(&topic, i as u64, i as u64, p));
        calls.push(t0.elapsed());
    }
    let elapsed = start.elapsed();
    let stats = bag.stats();
    let summary = bag.close().unwrap();
    calls.sort();
    let q = |f: f64| calls[((calls.len() - 1) as f64 * f) as usize];
    eprintln!(
        "paced logging: {n} messages in {elapsed:.2?} ({:.0}/s), dropped {}, written {}; \
         write call p50 {:?} p99 {:?} p99.9 {:?} max {:?}",
        n as f64 / elapsed.as_secs_f64(),
        stats.dropped(),
        summary.message_count,
        q(0.5),
        q(0.99),
        q(0.999),
        calls[calls.len() - 1]
    );
}

fn bench(c: &mut Criterion) {
    latency_at_100k_per_second();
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
