//! Writer behaviour without Python peers: validation, finalisation on drop, determinism,
//! topics added while logging, reading a bag directory without metadata.yaml.

mod common;

use common::test_msgs::{self, STRING};
use reflex_nav::bag::metadata_yaml::BagMetadata;
use reflex_nav::bag::{
    AddTopicError, BagCreateError, BagDirWriter, BagReader, BagWriter, BagWriterOptions,
    QosProfile, TopicSpec,
};

fn spec(topic: &str, type_name: &str) -> TopicSpec {
    TopicSpec {
        topic: topic.to_string(),
        type_name: type_name.to_string(),
        schema_text: test_msgs::string_def(),
        offered_qos: vec![QosProfile::reliable(10)],
    }
}

#[test]
fn topics_and_directories_are_validated() {
    let tmp = tempfile::tempdir().unwrap();
    let bag = BagWriter::create(&tmp.path().join("v"), BagWriterOptions::default()).unwrap();
    assert_eq!(
        bag.add_topic(spec("chatter", STRING)).unwrap_err(),
        AddTopicError::BadTopic("chatter".into())
    );
    for bad in [
        "std_msgs/String",
        "std_msgs/srv/String",
        "std_msgs//String",
        "a/msg/B-C",
    ] {
        assert!(
            matches!(
                bag.add_topic(spec("/t", bad)),
                Err(AddTopicError::BadType { .. })
            ),
            "{bad}"
        );
    }
    bag.add_topic(spec("/t", STRING)).unwrap();
    assert_eq!(
        bag.add_topic(spec("/t", STRING)).unwrap_err(),
        AddTopicError::Duplicate("/t".into())
    );
    drop(bag);
    // rosbag2 refuses to write into an existing bag; so do we, naming it.
    let err = BagWriter::create(&tmp.path().join("v"), BagWriterOptions::default()).unwrap_err();
    assert!(matches!(err, BagCreateError::Exists { .. }), "{err}");
    assert!(err.to_string().contains("/v"), "{err}");
}

#[test]
fn dropping_the_writer_finalises_the_bag() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("dropped");
    {
        let bag = BagWriter::create(&dir, BagWriterOptions::default()).unwrap();
        let a = bag.add_topic(spec("/a", STRING)).unwrap();
        for i in 0..1000u64 {
            assert!(bag.write(&a, i, i, test_msgs::encode_string(&i.to_string())));
        }
        // A topic added mid-run, from another thread's sender.
        let sender = bag.sender();
        let b = std::thread::spawn(move || {
            let b = sender.add_topic(spec("/b", STRING)).unwrap();
            assert!(sender.write(&b, 5000, 5000, test_msgs::encode_string("late")));
        });
        b.join().unwrap();
    }
    let got = BagReader::open(&dir).unwrap().read_all();
    assert!(!got.is_partial(), "{:?}", got.damage);
    assert_eq!(got.messages.len(), 1001);
    assert_eq!(got.messages[1000].topic.topic, "/b");
    let m = BagMetadata::load(&dir).unwrap();
    assert_eq!(m.message_count, 1001);
    assert_eq!(m.starting_time.nanoseconds_since_epoch, 0);
    assert_eq!(m.duration.nanoseconds, 5000);
    assert_eq!(
        m.custom_data.unwrap()["reflex_nav.dropped_messages"],
        "0".to_string()
    );
}

/// The synchronous writer's files depend only on what is written (no clock in them).
#[test]
fn same_messages_make_identical_files() {
    let tmp = tempfile::tempdir().unwrap();
    let write = |parent: &str| {
        let options = BagWriterOptions {
            chunk_bytes: 4096,
            max_file_bytes: Some(64 * 1024),
            ..BagWriterOptions::default()
        };
        let mut bag = BagDirWriter::create(&tmp.path().join(parent).join("same"), options).unwrap();
        let t = bag.add_topic(spec("/t", STRING)).unwrap();
        for i in 0..20_000u64 {
            let text = format!("{i} {}", i * 7919 % 1013);
            bag.write(t, i, i, &test_msgs::encode_string(&text))
                .unwrap();
        }
        bag.close().unwrap()
    };
    let (one, two) = (write("a"), write("b"));
    assert!(one.files.len() > 1);
    assert_eq!(one.files.len(), two.files.len());
    for (a, b) in one.files.iter().zip(&two.files) {
        assert!(
            std::fs::read(a).unwrap() == std::fs::read(b).unwrap(),
            "{a:?} != {b:?}"
        );
    }
}

#[test]
fn a_directory_without_metadata_reads_its_files_in_split_order() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("split");
    let options = BagWriterOptions {
        chunk_bytes: 1024,
        max_file_bytes: Some(4 * 1024),
        ..BagWriterOptions::default()
    };
    let mut bag = BagDirWriter::create(&dir, options).unwrap();
    let t = bag.add_topic(spec("/t", STRING)).unwrap();
    for i in 0..3000u64 {
        let text = format!("{i:05} {}", i * 2654435761 % 100_003);
        bag.write(t, i, i, &test_msgs::encode_string(&text))
            .unwrap();
    }
    let summary = bag.close().unwrap();
    assert!(summary.files.len() > 10, "{} files", summary.files.len());
    // Pointing at metadata.yaml opens its bag.
    let via_yaml = BagReader::open(&dir.join("metadata.yaml")).unwrap();
    assert_eq!(via_yaml.files(), summary.files.as_slice());
    assert_eq!(via_yaml.metadata().unwrap().message_count, 3000);
    // A split file gone: the others read, the gap is reported by name, and metadata.yaml
    // no longer agrees.
    let gone = summary.files[3].clone();
    let saved = std::fs::read(&gone).unwrap();
    std::fs::remove_file(&gone).unwrap();
    let partial = BagReader::open(&dir).unwrap().read_all();
    assert_eq!(partial.damage.len(), 1);
    assert_eq!(partial.damage[0].file, gone);
    assert!(
        partial.damage[0].to_string().contains("cannot open"),
        "{}",
        partial.damage[0]
    );
    let m = BagMetadata::load(&dir).unwrap();
    assert_eq!(
        m.files[3].message_count + partial.messages.len() as u64,
        3000
    );
    let said = partial.disagreements_with(&m);
    assert!(
        said.iter().any(|d| d.starts_with("message_count")),
        "{said:?}"
    );
    assert!(said.iter().any(|d| d.starts_with("topic /t")), "{said:?}");
    std::fs::write(&gone, saved).unwrap();
    std::fs::remove_file(dir.join("metadata.yaml")).unwrap();
    let reader = BagReader::open(&dir).unwrap();
    assert_eq!(reader.files(), summary.files.as_slice());
    // Without metadata.yaml, the count comes from each file's summary statistics.
    assert_eq!(reader.message_count_hint(), Some(3000));
    let got = reader.read_all();
    assert!(!got.is_partial());
    let times: Vec<u64> = got.messages.iter().map(|m| m.log_time).collect();
    assert_eq!(times, (0..3000).collect::<Vec<_>>());
}

/// A long log with small chunks rotates by chunk count (the MCAP writer's in-memory chunk
/// index is bounded per file, docs/soak.md), not only by size: each file has at most
/// `max_file_chunks` chunks, and the whole bag reads back in order.
#[test]
fn files_rotate_after_max_file_chunks() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("chunks");
    let options = BagWriterOptions {
        chunk_bytes: 512,
        max_file_bytes: None,
        max_file_chunks: Some(4),
        ..BagWriterOptions::default()
    };
    let mut bag = BagDirWriter::create(&dir, options).unwrap();
    let t = bag.add_topic(spec("/t", STRING)).unwrap();
    for i in 0..2000u64 {
        bag.write(t, i, i, &test_msgs::encode_string(&format!("{i:06}")))
            .unwrap();
    }
    let chunks = bag.chunks_flushed();
    let summary = bag.close().unwrap();
    // close() may finish one more chunk (the pending one).
    assert!(chunks >= 40, "{chunks} chunks");
    let files = summary.files.len() as u64;
    assert!(
        files >= chunks / 4 && files <= chunks / 4 + 2,
        "{files} files for {chunks} chunks"
    );
    for f in &summary.files {
        let data = std::fs::read(f).unwrap();
        let summary = mcap::Summary::read(&data).unwrap().unwrap();
        assert!(
            summary.chunk_indexes.len() <= 4,
            "{f:?}: {} chunks",
            summary.chunk_indexes.len()
        );
    }
    let got = BagReader::open(&dir).unwrap().read_all();
    assert!(!got.is_partial());
    let times: Vec<u64> = got.messages.iter().map(|m| m.log_time).collect();
    assert_eq!(times, (0..2000).collect::<Vec<_>>());
}

/// A full disk (the next split file is /dev/full) stops the writer, not the caller: writes
/// keep returning at once and are counted as dropped, the error is reported, and the files
/// finished before stay whole.
#[test]
fn a_failing_disk_is_reported_and_never_blocks() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("full");
    let options = BagWriterOptions {
        chunk_bytes: 1024,
        max_file_bytes: Some(8 * 1024),
        ..BagWriterOptions::default()
    };
    let bag = BagWriter::create(&dir, options).unwrap();
    std::os::unix::fs::symlink("/dev/full", dir.join("full_1.mcap")).unwrap();
    let t = bag.add_topic(spec("/t", STRING)).unwrap();
    let mut accepted = 0u64;
    for i in 0..20_000u64 {
        let text = format!("{i:06} {}", i * 2654435761 % 1_000_003);
        if bag.write(&t, i, i, test_msgs::encode_string(&text)) {
            accepted += 1;
        }
        if i % 1000 == 0 {
            bag.flush();
        }
    }
    // A topic added after the failure: its messages are counted as dropped too.
    let late = bag.add_topic(spec("/late", STRING)).unwrap();
    assert!(bag.write(&late, 1, 1, test_msgs::encode_string("late")));
    bag.flush();
    let stats = bag.stats();
    assert_eq!(stats.topics[1].topic, "/late");
    assert_eq!((stats.topics[1].dropped, stats.topics[1].written), (1, 0));
    let error = stats.error.clone().expect("the disk error is reported");
    assert!(error.contains("full_1.mcap"), "{error}");
    assert!(stats.dropped_writer_stopped > 0);
    assert_eq!(stats.enqueued, accepted + 1);
    let err = bag.close().unwrap_err();
    assert!(err.to_string().contains("full_1.mcap"), "{err}");
    // The first file was finished before the split: all of it reads, without damage.
    let first = BagReader::open(&dir.join("full_0.mcap"))
        .unwrap()
        .read_all();
    assert!(!first.is_partial(), "{:?}", first.damage);
    let times: Vec<u64> = first.messages.iter().map(|m| m.log_time).collect();
    assert!(!times.is_empty());
    assert_eq!(times, (0..times.len() as u64).collect::<Vec<_>>());
}

#[test]
fn file_order_is_kept_and_log_time_order_is_stable() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("order");
    let mut bag = BagDirWriter::create(&dir, BagWriterOptions::default()).unwrap();
    let t = bag.add_topic(spec("/t", STRING)).unwrap();
    let times = [30u64, 10, 20, 10, 5];
    for (i, time) in times.iter().enumerate() {
        bag.write(t, *time, 0, &test_msgs::encode_string(&i.to_string()))
            .unwrap();
    }
    let m = bag.close().unwrap().metadata;
    assert_eq!(m.starting_time.nanoseconds_since_epoch, 5);
    assert_eq!(m.duration.nanoseconds, 25);
    let mut got = BagReader::open(&dir).unwrap().read_all();
    let order = |got: &reflex_nav::bag::ReadOutcome| -> Vec<(u64, String)> {
        got.messages
            .iter()
            .map(|m| {
                let v = test_msgs::decode_plain(STRING, &m.data).unwrap();
                (m.log_time, v["data"].as_str().unwrap().to_string())
            })
            .collect()
    };
    let file_order: Vec<(u64, String)> = times
        .iter()
        .enumerate()
        .map(|(i, t)| (*t, i.to_string()))
        .collect();
    assert_eq!(order(&got), file_order);
    got.sort_by_log_time();
    let by_time: Vec<(u64, String)> = [(5, "4"), (10, "1"), (10, "3"), (20, "2"), (30, "0")]
        .iter()
        .map(|(t, s)| (*t, s.to_string()))
        .collect();
    assert_eq!(order(&got), by_time);
}

/// A database laid out as Humble's rosbag2 writes it (no message_definitions table), and
/// the same database damaged.
#[test]
fn humble_sqlite3_bags_read_and_damage_is_reported() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("humble_0.db3");
    let conn = rusqlite::Connection::open(&file).unwrap();
    conn.execute_batch(
        "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);
         INSERT INTO schema VALUES (3, 'humble');
         CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
           serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);
         CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL,
           timestamp INTEGER NOT NULL, data BLOB NOT NULL);",
    )
    .unwrap();
    let qos = reflex_nav::bag::qos_profile::to_rosbag2_string(&[QosProfile::best_effort(5)]);
    conn.execute(
        "INSERT INTO topics VALUES (1, '/chatter', 'std_msgs/msg/String', 'cdr', ?1)",
        [&qos],
    )
    .unwrap();
    let n = 20_000u64;
    let tx = conn.unchecked_transaction().unwrap();
    for i in 0..n {
        let data = test_msgs::encode_string(&format!("{i} {}", "w".repeat((i % 50) as usize)));
        tx.execute(
            "INSERT INTO messages(topic_id, timestamp, data) VALUES (1, ?1, ?2)",
            rusqlite::params![i as i64 * 10, data],
        )
        .unwrap();
    }
    tx.commit().unwrap();
    drop(conn);

    let got = BagReader::open(&file).unwrap().read_all();
    assert!(!got.is_partial(), "{:?}", got.damage);
    assert_eq!(got.messages.len() as u64, n);
    let t = &got.messages[0].topic;
    assert_eq!(
        (t.topic.as_str(), t.type_name.as_str()),
        ("/chatter", STRING)
    );
    assert_eq!(t.schema_text, "", "Humble databases carry no definitions");
    assert_eq!(t.offered_qos, vec![QosProfile::best_effort(5)]);
    for (i, m) in got.messages.iter().enumerate() {
        assert_eq!(m.log_time, i as u64 * 10);
        let v = test_msgs::decode_plain(STRING, &m.data).unwrap();
        assert!(v["data"].as_str().unwrap().starts_with(&format!("{i} ")));
    }

    // Cut to a third: SQLite finds the image malformed (it reads no row of a truncated
    // database); the error names the file, and anything returned is an unbroken prefix.
    let bytes = std::fs::read(&file).unwrap();
    let cut = tmp.path().join("cut_0.db3");
    std::fs::write(&cut, &bytes[..bytes.len() / 3]).unwrap();
    let got = BagReader::open(&cut).unwrap().read_all();
    assert!(got.is_partial());
    let d = got.damage.last().unwrap();
    assert_eq!(d.file, cut);
    assert!(
        d.to_string().contains("cut_0.db3") && d.to_string().contains("SQLite"),
        "{d}"
    );
    assert!((got.messages.len() as u64) < n);
    for (i, m) in got.messages.iter().enumerate() {
        assert_eq!(m.log_time, i as u64 * 10, "an unbroken prefix");
    }
}
