//! An arbitrary `metadata.yaml`: parsed alone (with every topic's QoS string), then as the
//! metadata of a bag directory beside a small valid MCAP file, opened and read.
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::bag::metadata_yaml::BagMetadata;
use std::sync::OnceLock;

/// A small valid MCAP file (two messages on one topic), written once per process.
fn mcap() -> &'static [u8] {
    static BYTES: OnceLock<Vec<u8>> = OnceLock::new();
    BYTES.get_or_init(|| {
        use reflex_nav::bag::{BagDirWriter, BagWriterOptions, QosProfile, TopicSpec};
        let dir = reflex_nav_fuzz::scratch_dir("seed-bag");
        let _ = std::fs::remove_dir_all(&dir);
        let mut w = BagDirWriter::create(&dir, BagWriterOptions::default()).expect("bag");
        let t = w
            .add_topic(TopicSpec {
                topic: "/chatter".into(),
                type_name: "std_msgs/msg/String".into(),
                schema_text: "string data\n".into(),
                offered_qos: vec![QosProfile::reliable(10)],
            })
            .expect("topic");
        let msg = reflex_nav::bag::cdr::CdrWriter::new().string("hi").finish();
        w.write(t, 10, 10, &msg).expect("write");
        w.write(t, 20, 20, &msg).expect("write");
        w.close().expect("close");
        let file = std::fs::read_dir(&dir)
            .expect("dir")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .find(|p| p.extension().is_some_and(|e| e == "mcap"))
            .expect("mcap file");
        std::fs::read(file).expect("read")
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(meta) = BagMetadata::parse(text, std::path::Path::new("metadata.yaml")) {
        for t in &meta.topics_with_message_count {
            let _ = t.topic_metadata.offered_qos();
        }
        let _ = meta.to_yaml();
    }
    // Only metadata.yaml changes per input: the directory and its MCAP file are made once
    // per process (the reader writes nothing there).
    let dir = bag_dir();
    if std::fs::write(dir.join("metadata.yaml"), data).is_ok() {
        reflex_nav_fuzz::read_bag(dir);
    }
});

/// The scratch bag directory holding `bag_0.mcap` (written once).
fn bag_dir() -> &'static std::path::Path {
    static DIR: OnceLock<std::path::PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = reflex_nav_fuzz::scratch_dir("bag");
        std::fs::write(dir.join("bag_0.mcap"), mcap()).expect("write the MCAP file");
        dir
    })
}
