//! Bags against independent peers: what we write, rosbags and mcap-ros2-support read and
//! decode to equal values (and metadata.yaml agrees with the files); what they write, we read.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

use common::test_msgs::{self, Header, PATH, POSE_STAMPED, STRING};
use common::{bag_peer, peer_messages};
use reflex_nav::bag::metadata_yaml::BagMetadata;
use reflex_nav::bag::qos_profile::{Durability, Reliability};
use reflex_nav::bag::{BagReader, BagWriter, BagWriterOptions, QosProfile, TopicSpec, recover};

type Msg = (String, String, u64, serde_json::Value);

const T0: u64 = 1_700_000_000_000_000_000;

/// Writes a bag with three topics (one of each test type) plus a topic without messages,
/// small chunks and small files so that it rotates. Returns what was written, in order.
fn write_sample_bag(dir: &Path, n: u32) -> Vec<Msg> {
    let options = BagWriterOptions {
        chunk_bytes: 8 * 1024,
        max_file_bytes: Some(48 * 1024),
        ..BagWriterOptions::default()
    };
    let bag = BagWriter::create(dir, options).unwrap();
    let spec = |topic: &str, type_name: &str, schema: String, qos| TopicSpec {
        topic: topic.to_string(),
        type_name: type_name.to_string(),
        schema_text: schema,
        offered_qos: vec![qos],
    };
    let chatter = bag
        .add_topic(spec(
            "/chatter",
            STRING,
            test_msgs::string_def(),
            QosProfile::reliable(10),
        ))
        .unwrap();
    let pose = bag
        .add_topic(spec(
            "/pose",
            POSE_STAMPED,
            test_msgs::pose_stamped_def(),
            QosProfile::best_effort(5),
        ))
        .unwrap();
    let plan = bag
        .add_topic(spec(
            "/plan",
            PATH,
            test_msgs::path_def(),
            QosProfile::reliable(1).transient_local(),
        ))
        .unwrap();
    bag.add_topic(spec(
        "/silent",
        STRING,
        test_msgs::string_def(),
        QosProfile::reliable(1),
    ))
    .unwrap();
    let mut written = Vec::new();
    for i in 0..n {
        let t = T0 + u64::from(i) * 1_000_000;
        let s = test_msgs::sample_string(i);
        assert!(bag.write(&chatter, t, t - 1000, test_msgs::encode_string(&s)));
        written.push((
            "/chatter".into(),
            STRING.into(),
            t,
            serde_json::json!({ "data": s }),
        ));
        let p = test_msgs::sample_pose(i);
        assert!(bag.write(&pose, t + 1, t - 500, p.encode()));
        written.push(("/pose".into(), POSE_STAMPED.into(), t + 1, p.plain()));
        if i % 50 == 0 {
            let header = Header {
                sec: i as i32,
                nanosec: 5,
                frame_id: "odom".to_string(),
            };
            let poses: Vec<_> = (0..(i / 50) % 5)
                .map(|k| test_msgs::sample_pose(i + k))
                .collect();
            assert!(bag.write(&plan, t + 2, t, test_msgs::encode_path(&header, &poses)));
            written.push((
                "/plan".into(),
                PATH.into(),
                t + 2,
                test_msgs::plain_path(&header, &poses),
            ));
        }
    }
    let stats = bag.stats();
    let summary = bag.close().unwrap();
    assert_eq!(stats.dropped(), 0);
    assert_eq!(summary.message_count, written.len() as u64);
    assert!(summary.files.len() >= 2, "rotation: {:?}", summary.files);
    written
}

fn count_by_topic(msgs: &[Msg]) -> BTreeMap<String, u64> {
    let mut counts = BTreeMap::new();
    for m in msgs {
        *counts.entry(m.0.clone()).or_insert(0) += 1;
    }
    counts
}

fn sorted(mut msgs: Vec<Msg>) -> Vec<Msg> {
    msgs.sort_by(|a, b| (a.2, &a.0).cmp(&(b.2, &b.0)));
    msgs
}

#[test]
fn our_bags_decode_in_rosbags_and_mcap_ros2_with_agreeing_metadata() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run_bag");
    let written = write_sample_bag(&dir, 1500);
    let counts = count_by_topic(&written);

    // Our own reader, in file order.
    let ours = BagReader::open(&dir).unwrap().read_all();
    assert!(!ours.is_partial(), "{:?}", ours.damage);
    let ours_plain: Vec<Msg> = ours
        .messages
        .iter()
        .map(|m| {
            let v = test_msgs::decode_plain(&m.topic.type_name, &m.data).unwrap();
            (
                m.topic.topic.clone(),
                m.topic.type_name.clone(),
                m.log_time,
                v,
            )
        })
        .collect();
    assert_eq!(ours_plain, written);
    assert_eq!(ours.topics.len(), 4);

    // rosbags (its AnyReader on the bag directory, decoding from the embedded schemas).
    let rb = bag_peer(&["read-rosbags", dir.to_str().unwrap()]);
    assert_eq!(sorted(peer_messages(&rb)), sorted(written.clone()));
    for (topic, n) in counts.iter().chain([(&"/silent".to_string(), &0)]) {
        assert_eq!(rb["topics"][topic]["count"], *n, "rosbags count of {topic}");
    }
    let qos = &rb["topics"]["/pose"]["qos"][0];
    assert_eq!(qos["depth"], 5);
    assert_eq!(qos["reliability"], Reliability::BestEffort as u8);
    assert_eq!(
        rb["topics"]["/plan"]["qos"][0]["durability"],
        Durability::TransientLocal as u8
    );

    // mcap-ros2-support, file by file (each is a finished, indexed MCAP).
    let metadata = BagMetadata::load(&dir).unwrap();
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".mcap"))
        .collect();
    on_disk.sort_by_key(|n| (n.len(), n.clone()));
    assert_eq!(metadata.relative_file_paths, on_disk);
    let mut via_mcap = Vec::new();
    for (name, info) in metadata.relative_file_paths.iter().zip(&metadata.files) {
        let got = peer_messages(&bag_peer(&["read-mcap", dir.join(name).to_str().unwrap()]));
        assert_eq!(info.path, *name);
        assert_eq!(info.message_count, got.len() as u64, "{name}");
        let first = got.iter().map(|m| m.2).min().unwrap();
        let last = got.iter().map(|m| m.2).max().unwrap();
        assert_eq!(info.starting_time.nanoseconds_since_epoch, first, "{name}");
        assert_eq!(info.duration.nanoseconds, last - first, "{name}");
        // rosbags reads each bare file too, from its own summary.
        let rb_file = peer_messages(&bag_peer(&[
            "read-rosbags",
            dir.join(name).to_str().unwrap(),
        ]));
        assert_eq!(sorted(rb_file), sorted(got.clone()), "{name}");
        via_mcap.extend(got);
    }
    assert_eq!(sorted(via_mcap), sorted(written.clone()));

    // metadata.yaml against the whole bag.
    assert_eq!(ours.disagreements_with(&metadata), Vec::<String>::new());
    let first = written.iter().map(|m| m.2).min().unwrap();
    let last = written.iter().map(|m| m.2).max().unwrap();
    assert_eq!(metadata.message_count, written.len() as u64);
    assert_eq!(metadata.starting_time.nanoseconds_since_epoch, first);
    assert_eq!(metadata.duration.nanoseconds, last - first);
    assert_eq!(rb["start_time"], first);
    assert_eq!(
        rb["end_time"],
        last + 1,
        "rosbags reports end as last + 1 ns"
    );
    let listed: BTreeMap<String, u64> = metadata
        .topics_with_message_count
        .iter()
        .map(|t| (t.topic_metadata.name.clone(), t.message_count))
        .collect();
    let mut expected = counts.clone();
    expected.insert("/silent".to_string(), 0);
    assert_eq!(listed, expected);
    for t in &metadata.topics_with_message_count {
        let ch = ours
            .topics
            .iter()
            .find(|c| c.topic == t.topic_metadata.name)
            .unwrap();
        assert_eq!(t.topic_metadata.type_name, ch.type_name);
        assert_eq!(t.topic_metadata.offered_qos().unwrap(), ch.offered_qos);
    }
}

fn check_we_read(path: &Path, expected: &[Msg]) -> Vec<std::sync::Arc<reflex_nav::bag::ReadTopic>> {
    let got = BagReader::open(path).unwrap().read_all();
    assert!(!got.is_partial(), "{:?}", got.damage);
    let plain: Vec<Msg> = got
        .messages
        .iter()
        .map(|m| {
            assert_eq!(m.topic.message_encoding, "cdr");
            assert_eq!(m.topic.schema_encoding, "ros2msg");
            let v = test_msgs::decode_plain(&m.topic.type_name, &m.data).unwrap();
            (
                m.topic.topic.clone(),
                m.topic.type_name.clone(),
                m.log_time,
                v,
            )
        })
        .collect();
    assert_eq!(plain, expected);
    got.topics
}

#[test]
fn we_read_bags_written_by_rosbags_v8_v9_mcap_and_sqlite3() {
    for (version, storage) in [
        ("8", "mcap"),
        ("9", "mcap"),
        ("8", "sqlite3"),
        ("9", "sqlite3"),
    ] {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join(format!("rosbags_v{version}_{storage}"));
        let expected = peer_messages(&bag_peer(&[
            "write-rosbags",
            dir.to_str().unwrap(),
            version,
            "300",
            storage,
        ]));
        assert_eq!(expected.len(), 600);
        let topics = check_we_read(&dir, &expected);
        let pose = topics.iter().find(|t| t.topic == "/pose").unwrap();
        assert_eq!(
            pose.offered_qos,
            vec![QosProfile::best_effort(5)],
            "v{version}"
        );
        let chatter = topics.iter().find(|t| t.topic == "/chatter").unwrap();
        assert_eq!(
            chatter.offered_qos,
            vec![QosProfile::reliable(10)],
            "v{version}"
        );
        // metadata.yaml (v9 keeps QoS as a YAML list, v8 as a string) reads the same.
        let m = BagReader::open(&dir).unwrap().metadata().cloned().unwrap();
        assert_eq!(m.version.to_string(), version);
        assert_eq!(m.message_count, 600);
        let t = m
            .topics_with_message_count
            .iter()
            .find(|t| t.topic_metadata.name == "/pose")
            .unwrap();
        assert_eq!(
            t.topic_metadata.offered_qos().unwrap(),
            vec![QosProfile::best_effort(5)]
        );
        assert_eq!(m.storage_identifier, storage);
        // The bare storage file inside reads the same.
        let file = dir.join(&m.relative_file_paths[0]);
        check_we_read(&file, &expected);
        if storage == "sqlite3" {
            // Converted to MCAP by recover(), it decodes in mcap-ros2-support.
            let converted = tmp.path().join("converted");
            let report = recover(&dir, &converted, BagWriterOptions::default()).unwrap();
            assert!(report.damage.is_empty());
            let file = &report.summary.files[0];
            let got = peer_messages(&bag_peer(&["read-mcap", file.to_str().unwrap()]));
            assert_eq!(sorted(got), sorted(expected.clone()));
        }
    }
}

#[test]
fn we_read_mcap_files_written_by_mcap_ros2_support_zstd_lz4_and_plain() {
    for compression in ["zstd", "lz4", "none"] {
        let tmp = tempfile::tempdir().unwrap();
        let file = tmp
            .path()
            .join(format!("from_mcap_ros2_{compression}.mcap"));
        let args = ["write-mcap", file.to_str().unwrap(), "400", compression];
        let expected = peer_messages(&bag_peer(&args));
        assert_eq!(expected.len(), 800);
        let topics = check_we_read(&file, &expected);
        let hint = BagReader::open(&file).unwrap().message_count_hint();
        assert_eq!(hint, Some(800), "from the file's summary statistics");
        // mcap_ros2's writer records no QoS: none is reported, and none made up.
        assert!(
            topics
                .iter()
                .all(|t| t.offered_qos.is_empty() && t.qos_error.is_none())
        );
    }
}
