//! The reader on arbitrary damage: any cut and any flipped bytes give no panic, and every
//! message it returns is one that was written, unaltered, in the order written.

mod common;

use std::sync::OnceLock;

use common::test_msgs::{self, STRING};
use proptest::prelude::*;
use reflex_nav::bag::{BagDirWriter, BagReader, BagWriterOptions, QosProfile, TopicSpec};

const N: u64 = 400;

/// A finished single-file bag with small chunks, and each message's CDR bytes.
fn sample() -> &'static (Vec<u8>, Vec<Vec<u8>>) {
    static SAMPLE: OnceLock<(Vec<u8>, Vec<Vec<u8>>)> = OnceLock::new();
    SAMPLE.get_or_init(|| {
        let tmp = tempfile::tempdir().unwrap();
        let options = BagWriterOptions {
            chunk_bytes: 600,
            ..BagWriterOptions::default()
        };
        let mut bag = BagDirWriter::create(&tmp.path().join("robust"), options).unwrap();
        let spec = TopicSpec {
            topic: "/t".to_string(),
            type_name: STRING.to_string(),
            schema_text: test_msgs::string_def(),
            offered_qos: vec![QosProfile::best_effort(1)],
        };
        let t = bag.add_topic(spec).unwrap();
        let data: Vec<Vec<u8>> = (0..N)
            .map(|i| test_msgs::encode_string(&format!("{i} {}", "z".repeat((i % 17) as usize))))
            .collect();
        for (i, d) in data.iter().enumerate() {
            bag.write(t, i as u64, i as u64, d).unwrap();
        }
        let summary = bag.close().unwrap();
        (std::fs::read(&summary.files[0]).unwrap(), data)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn damaged_files_never_yield_altered_messages(
        cut in 0.0f64..=1.0,
        flips in proptest::collection::vec((0.0f64..1.0, 1u8..=255), 0..4),
    ) {
        let (bytes, data) = sample();
        let mut damaged = bytes[..(bytes.len() as f64 * cut) as usize].to_vec();
        for (at, x) in &flips {
            if !damaged.is_empty() {
                let len = damaged.len();
                let i = ((len as f64) * at) as usize;
                damaged[i.min(len - 1)] ^= x;
            }
        }
        let tmp = tempfile::tempdir().unwrap();
        let file = tmp.path().join("damaged.mcap");
        std::fs::write(&file, &damaged).unwrap();
        let Ok(reader) = BagReader::open(&file) else {
            // Only a broken magic is refused at open.
            prop_assert!(damaged.len() < 8 || damaged[..8] != bytes[..8]);
            return Ok(());
        };
        let got = reader.read_all();
        let mut last = None;
        for m in &got.messages {
            let i = m.log_time as usize;
            prop_assert!(i < data.len());
            prop_assert_eq!(&m.data, &data[i]);
            prop_assert!(last.is_none_or(|l| l < i), "out of order");
            last = Some(i);
        }
        if flips.is_empty() && damaged.len() == bytes.len() {
            prop_assert!(!got.is_partial());
            prop_assert_eq!(got.messages.len() as u64, N);
        }
        if got.messages.len() < data.len() {
            prop_assert!(got.is_partial() || !flips.is_empty(), "loss must be reported");
        }
    }
}
