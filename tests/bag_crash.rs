//! Damage: a recorder killed with SIGKILL, truncated and corrupted files, a full queue.
//! What was on disk before the damage must read back (with our reader and with the Python
//! peers), and the damage must be reported with its file and byte offset.

mod common;

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use common::test_msgs::{self, STRING};
use common::{bag_peer, peer_messages};
use reflex_nav::bag::metadata_yaml::BagMetadata;
use reflex_nav::bag::{
    BagDirWriter, BagReader, BagWriter, BagWriterOptions, QosProfile, TopicSpec, recover,
};

const CHILD_ENV: &str = "REFLEX_NAV_BAG_TEST_CHILD_DIR";
const T0: u64 = 1_700_000_000_000_000_000;

fn chatter() -> TopicSpec {
    TopicSpec {
        topic: "/chatter".to_string(),
        type_name: STRING.to_string(),
        schema_text: test_msgs::string_def(),
        offered_qos: vec![QosProfile::reliable(10)],
    }
}

/// Message i of the crash and truncation bags.
fn text(i: u64) -> String {
    format!("message {i:08} {}", "x".repeat((i % 40) as usize))
}

/// In the child: log until killed, printing how many messages are in flushed chunks.
fn child_writer(dir: &Path) -> ! {
    let options = BagWriterOptions {
        chunk_bytes: 4096,
        chunk_interval: std::time::Duration::from_millis(20),
        ..BagWriterOptions::default()
    };
    let bag = BagWriter::create(dir, options).expect("child: create bag");
    let topic = bag.add_topic(chatter()).expect("child: add topic");
    let mut reported = 0;
    let mut stdout = std::io::stdout();
    // Bounded: the parent kills us long before this ends.
    for i in 0..50_000_000u64 {
        // A refused message is offered again, so the log has no gaps to confuse the check.
        let t = T0 + i * 1000;
        while !bag.write(&topic, t, t, test_msgs::encode_string(&text(i))) {
            std::thread::yield_now();
        }
        if i % 64 == 0 {
            std::thread::sleep(std::time::Duration::from_micros(200));
            let written = bag.stats().written;
            if written != reported {
                reported = written;
                let _ = writeln!(stdout, "written {written}");
                let _ = stdout.flush();
            }
        }
    }
    std::process::exit(3)
}

fn assert_prefix(texts: &[String]) {
    assert!(!texts.is_empty());
    for (i, t) in texts.iter().enumerate() {
        assert_eq!(*t, text(i as u64), "message {i}");
    }
}

fn decode_texts(messages: &[reflex_nav::bag::BagMessage]) -> Vec<String> {
    messages
        .iter()
        .map(|m| {
            let v = test_msgs::decode_plain(&m.topic.type_name, &m.data).unwrap();
            v["data"].as_str().unwrap().to_string()
        })
        .collect()
}

#[test]
fn sigkill_leaves_every_flushed_chunk_readable() {
    if let Ok(dir) = std::env::var(CHILD_ENV) {
        child_writer(Path::new(&dir));
    }
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("killed");
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "sigkill_leaves_every_flushed_chunk_readable",
            "--nocapture",
        ])
        .env(CHILD_ENV, &dir)
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    let mut written = 0u64;
    while written < 20_000 {
        let line = lines.next().expect("child stopped early").unwrap();
        if let Some(n) = line.strip_prefix("written ") {
            written = n.parse().unwrap();
        }
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();

    // Ours: every message reported as flushed, as an unbroken prefix; damage reported.
    let file = dir.join("killed_0.mcap");
    assert_eq!(
        BagReader::open(&file).unwrap().message_count_hint(),
        None,
        "no summary"
    );
    let got = BagReader::open(&dir).unwrap().read_all();
    assert!(got.is_partial(), "a killed file has no data-end record");
    let damage = &got.damage[0];
    assert_eq!(damage.file, dir.join("killed_0.mcap"));
    assert!(damage.skipped_rest);
    let texts = decode_texts(&got.messages);
    assert!(texts.len() as u64 >= written, "{} < {written}", texts.len());
    assert_prefix(&texts);
    assert_eq!(damage.messages_before, texts.len() as u64);

    // metadata.yaml survived whole, and claims no more than the file holds.
    let m = BagMetadata::load(&dir).unwrap();
    assert!(m.message_count <= texts.len() as u64);
    let said = got.disagreements_with(&m);
    assert!(
        said.is_empty() == (m.message_count == texts.len() as u64),
        "{said:?}"
    );
    assert_eq!(m.relative_file_paths, vec!["killed_0.mcap".to_string()]);
    let custom = m.custom_data.clone().unwrap_or_default();
    // The drop count is there even though the bag was never closed (refused offers count).
    let dropped = custom
        .get(reflex_nav::bag::DROPPED_KEY)
        .expect("drop count");
    assert!(dropped.parse::<u64>().is_ok(), "{dropped}");

    // mcap (linear reading, as an unfinished file needs) sees the same messages.
    let py = bag_peer(&["read-mcap", file.to_str().unwrap(), "--linear"]);
    let py_texts: Vec<String> = peer_messages(&py)
        .iter()
        .map(|m| m.3["data"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(py_texts.len(), texts.len());
    assert!(py_texts == texts, "mcap read other messages than ours");

    // rosbags needs a finished file: recover, then rosbags reads all of it.
    let fixed = tmp.path().join("recovered");
    let report = recover(&dir, &fixed, BagWriterOptions::default()).unwrap();
    assert_eq!(report.summary.message_count, texts.len() as u64);
    assert_eq!(report.damage.len(), 1);
    let rb = bag_peer(&["read-rosbags", fixed.to_str().unwrap()]);
    let rb_msgs = peer_messages(&rb);
    assert_eq!(rb_msgs.len(), texts.len());
    for (i, (topic, _, log_time, v)) in rb_msgs.iter().enumerate() {
        assert_eq!(topic, "/chatter");
        assert_eq!(*log_time, T0 + i as u64 * 1000);
        assert_eq!(v["data"].as_str().unwrap(), texts[i]);
    }
}

/// A finished single-file bag with small chunks; returns its file.
fn write_chunky_bag(dir: &Path, n: u64) -> PathBuf {
    let options = BagWriterOptions {
        chunk_bytes: 2048,
        ..BagWriterOptions::default()
    };
    let mut bag = BagDirWriter::create(dir, options).unwrap();
    let topic = bag.add_topic(chatter()).unwrap();
    for i in 0..n {
        bag.write(topic, T0 + i, T0 + i, &test_msgs::encode_string(&text(i)))
            .unwrap();
    }
    let summary = bag.close().unwrap();
    summary.files[0].clone()
}

/// Top-level chunk records of an MCAP file, found independently of the reader:
/// (offset, message_start_time, message_end_time).
fn chunks(bytes: &[u8]) -> Vec<(usize, u64, u64)> {
    let mut out = Vec::new();
    let mut at = 8;
    let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().unwrap());
    while at + 9 <= bytes.len() {
        let (opcode, len) = (bytes[at], u64_at(at + 1) as usize);
        if opcode == 0x06 {
            out.push((at, u64_at(at + 9), u64_at(at + 17)));
        }
        if opcode == 0x0f {
            break;
        }
        at += 9 + len;
    }
    out
}

#[test]
fn truncated_and_corrupt_files_say_where_and_keep_the_rest() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write_chunky_bag(&tmp.path().join("clean"), 3000);
    let bytes = std::fs::read(&file).unwrap();
    let chunks = chunks(&bytes);
    assert!(chunks.len() > 10, "{} chunks", chunks.len());

    // Cut in the middle of chunk 5: chunks 0..5 read, the damage is at chunk 5's offset.
    let cut = tmp.path().join("cut.mcap");
    let (c5, _, _) = chunks[5];
    std::fs::write(&cut, &bytes[..c5 + 100]).unwrap();
    let got = BagReader::open(&cut).unwrap().read_all();
    let texts = decode_texts(&got.messages);
    assert_eq!(texts.len() as u64, chunks[4].2 - T0 + 1);
    assert_prefix(&texts);
    assert_eq!(got.damage.len(), 1);
    let d = &got.damage[0];
    assert_eq!((d.file.as_path(), d.offset), (cut.as_path(), c5 as u64));
    let shown = d.to_string();
    assert!(
        shown.contains("cut.mcap") && shown.contains(&format!("byte {c5}")),
        "{shown}"
    );
    assert!(shown.contains("truncated chunk record"), "{shown}");
    let py = peer_messages(&bag_peer(&["read-mcap", cut.to_str().unwrap(), "--linear"]));
    assert_eq!(py.len(), texts.len());

    // A zero-filled tail after chunk 5 (what a machine crash can leave): reported there.
    let zeroed = tmp.path().join("zeroed.mcap");
    let mut tail = bytes[..c5].to_vec();
    tail.extend(std::iter::repeat_n(0u8, 4096));
    std::fs::write(&zeroed, &tail).unwrap();
    let got = BagReader::open(&zeroed).unwrap().read_all();
    assert_eq!(got.messages.len() as u64, chunks[4].2 - T0 + 1);
    assert_eq!(got.damage.len(), 1);
    assert_eq!(got.damage[0].offset, c5 as u64);
    assert!(
        got.damage[0].to_string().contains("opcode 0x00"),
        "{}",
        got.damage[0]
    );

    // Flip a byte inside chunk 3's compressed data: only chunk 3 is lost.
    let flipped = tmp.path().join("flipped.mcap");
    let mut bad = bytes.clone();
    let (c3, _, _) = chunks[3];
    let c3_len = u64::from_le_bytes(bytes[c3 + 1..c3 + 9].try_into().unwrap()) as usize;
    // Past the chunk header's 44 bytes of fields, into the compressed records.
    bad[c3 + 9 + 44 + (c3_len - 44) / 2] ^= 0x5a;
    std::fs::write(&flipped, &bad).unwrap();
    let got = BagReader::open(&flipped).unwrap().read_all();
    assert_eq!(got.damage.len(), 1, "{:?}", got.damage);
    assert_eq!(got.damage[0].offset, c3 as u64);
    assert!(!got.damage[0].skipped_rest);
    assert!(
        got.damage[0].to_string().contains("bad chunk"),
        "{}",
        got.damage[0]
    );
    let lost = chunks[3].1 - T0..=chunks[3].2 - T0;
    let expected: Vec<String> = (0..3000).filter(|i| !lost.contains(i)).map(text).collect();
    let texts = decode_texts(&got.messages);
    assert_eq!(texts.len(), expected.len());
    assert!(texts == expected, "other messages than all but chunk 3's");

    // A length field turned to garbage in chunk 7: chunks 0..7 read, the rest reported.
    let garbled = tmp.path().join("garbled.mcap");
    let mut bad = bytes.clone();
    let (c7, _, _) = chunks[7];
    bad[c7 + 1..c7 + 9].copy_from_slice(&u64::MAX.to_le_bytes());
    std::fs::write(&garbled, &bad).unwrap();
    let got = BagReader::open(&garbled).unwrap().read_all();
    assert_eq!(got.messages.len() as u64, chunks[6].2 - T0 + 1);
    assert_eq!(got.damage[0].offset, c7 as u64);
    assert!(
        got.damage[0].to_string().contains("claims"),
        "{}",
        got.damage[0]
    );

    // Not an MCAP at all: refused at open, naming the file.
    let junk = tmp.path().join("junk.mcap");
    std::fs::write(&junk, b"this is not a bag").unwrap();
    let err = BagReader::open(&junk).unwrap_err();
    assert!(err.to_string().contains("junk.mcap"), "{err}");
}

#[test]
fn full_queue_drops_are_counted_and_reported() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("tiny_queue");
    let options = BagWriterOptions {
        queue_capacity: 4,
        ..BagWriterOptions::default()
    };
    let bag = BagWriter::create(&dir, options).unwrap();
    let topic = bag.add_topic(chatter()).unwrap();
    let payload = test_msgs::encode_string(&"y".repeat(2000));
    let sent = 200_000u64;
    let mut refused = 0;
    for i in 0..sent {
        if !bag.write(&topic, T0 + i, T0 + i, payload.clone()) {
            refused += 1;
        }
    }
    let stats = bag.stats();
    assert_eq!(stats.dropped_queue_full, refused);
    assert_eq!(stats.topics[0].dropped, refused);
    assert_eq!(stats.enqueued, sent - refused);
    assert!(refused > 0, "a 4-slot queue must overflow at this rate");
    let summary = bag.close().unwrap();
    assert_eq!(summary.message_count, sent - refused);
    let m = BagMetadata::load(&dir).unwrap();
    let custom = m.custom_data.unwrap();
    assert_eq!(custom["reflex_nav.dropped_messages"], refused.to_string());
    let got = BagReader::open(&dir).unwrap().read_all();
    assert!(!got.is_partial());
    assert_eq!(got.messages.len() as u64, sent - refused);
}
