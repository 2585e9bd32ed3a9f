//! Every crash the fuzz targets (fuzz/, docs/fuzzing.md) found, with the input they found
//! committed under tests/fuzz-corpus/<target>/ and run here on stable, through the same
//! calls as the target. Each test is named after its bug.

use reflex_nav::bag::BagReader;
use reflex_nav::bag::qos_profile::parse_rosbag2_string;
use reflex_nav::ros::wire::messages as m;
use std::path::{Path, PathBuf};

fn corpus(target: &str, name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz-corpus")
        .join(target)
        .join(name)
}

/// bag_mcap: a channel whose `offered_qos_profiles` is a plain word. A YAML plain scalar
/// is a string equal to itself, and the parser read a string as YAML again and again
/// until the stack overflowed (SIGSEGV): any bag with such a channel killed the reader.
#[test]
fn qos_string_that_is_yaml_for_itself_overflowed_the_stack() {
    let path = corpus("bag_mcap", "qos_string_that_is_yaml_for_itself.mcap");
    let read = BagReader::open(&path).unwrap().read_all();
    let t = read.topics.first().expect("the channel is read");
    assert_eq!(t.topic, "/chatter");
    assert!(t.offered_qos.is_empty());
    assert!(
        t.qos_error
            .as_deref()
            .is_some_and(|e| e.contains("offered_qos_profiles")),
        "{:?}",
        t.qos_error
    );
    // The same, minimal: a word, and a string holding a string.
    assert!(parse_rosbag2_string("reli").is_err());
    assert!(parse_rosbag2_string("\"reli\"").is_err());
}

/// bag_mcap: a 100-byte chunk that claims 900 MiB uncompressed. The chunk reader allocates
/// (and zeroes) the whole uncompressed size before it decompresses a byte, so the claim alone
/// took 900 MiB: libFuzzer stopped on RSS over 256 MiB. (With `-s none` libFuzzer samples RSS
/// once a second, and the unit it blamed was an innocent one; this input is the finding, made
/// by hand.) Now refused as implausible for its size, without the allocation.
#[test]
fn chunk_claiming_a_huge_uncompressed_size_allocated_it() {
    let (read, largest) = read_mcap_counting("chunk_claims_900_mib_uncompressed.mcap");
    assert!(read.messages.is_empty());
    assert!(
        read.damage
            .iter()
            .any(|d| d.what.contains("uncompressed size") && d.what.contains("implausible")),
        "{:?}",
        read.damage
    );
    assert!(largest < 8 << 20, "largest allocation {largest} bytes");
}

/// bag_mcap (allocation over 256 MiB, caught by the fuzz crate's allocation limit): a
/// chunk whose compression name claims a length of 4 GiB. mcap 0.26 reads the chunk header
/// with binrw, which reserved the claimed length before reading it; where memory is not
/// overcommitted that aborts the reader. (The fuzzer's input was 13 KiB; this one is the
/// same case made small by hand from the seed `tiny_none.mcap`.) Now every length-prefixed field of a chunk, schema or channel record must fit in
/// the record before mcap parses it.
#[test]
fn chunk_compression_name_claiming_4_gib_reserved_it() {
    let (read, largest) = read_mcap_counting("chunk_compression_name_claims_4_gib.mcap");
    assert_overrun_reported(&read);
    assert!(largest < 8 << 20, "largest allocation {largest} bytes");
}

/// bag_mcap (finding 8, `allocation over 256 MiB` after 9.9 M executions): a header
/// record inside a chunk whose string length claims over 256 MiB; fix 6 checked only the
/// chunk, schema and channel records' prefixed fields before mcap's binrw reserved them.
/// The input is the fuzzer's (5,424 bytes, not minimised: no time left in that session).
#[test]
fn header_record_string_claiming_huge_length_reserved_it() {
    let (read, largest) = read_mcap_counting("header_in_chunk_claims_huge_string.mcap");
    assert_overrun_reported(&read);
    assert!(largest < 8 << 20, "largest allocation {largest} bytes");
}

/// bag_mcap (finding 9, `allocation over 256 MiB` after 1.77 M executions of the run after
/// fix 8): a zstd chunk of 4 KiB whose decompressed content (17,734 bytes, a plausible size)
/// holds a record claiming a length near 1 GiB; mcap's linear reader reserved that length
/// before decompressing the record. Now no record in a chunk may claim more than the
/// chunk's content. The input is the fuzzer's (5,523 bytes).
#[test]
fn record_in_a_chunk_claiming_more_than_the_chunk_reserved_it() {
    let (read, largest) = read_mcap_counting("record_in_chunk_claims_more_than_the_chunk.mcap");
    assert!(!read.damage.is_empty(), "the bad chunk is reported");
    assert!(largest < 8 << 20, "largest allocation {largest} bytes");
}

/// bag_mcap (finding 10, found by hand from finding 8's note): an attachment record inside
/// a chunk whose name claims 1 GiB. mcap parses whatever record a chunk holds, and its binrw
/// reserved the claimed length before reading; fixes 6 and 8 checked the prefixed fields of
/// other records only. The input is the seed `tiny_none.mcap`'s header and chunk with the
/// record appended to the chunk (its sizes and CRC made right), then data end and footer.
#[test]
fn attachment_in_a_chunk_claiming_a_huge_name_reserved_it() {
    let (read, largest) = read_mcap_counting("attachment_in_chunk_claims_1_gib_name.mcap");
    assert!(largest < 8 << 20, "largest allocation {largest} bytes");
    assert_overrun_reported(&read);
}

/// bag_mcap (finding 10): the same with an attachment index record (its name, after five
/// u64s).
#[test]
fn attachment_index_in_a_chunk_claiming_a_huge_name_reserved_it() {
    let (read, largest) = read_mcap_counting("attachment_index_in_chunk_claims_1_gib_name.mcap");
    assert!(largest < 8 << 20, "largest allocation {largest} bytes");
    assert_overrun_reported(&read);
}

/// bag_mcap (finding 10): the same with a chunk index record (its compression name, after
/// the message index offsets map); and one whose map claims 5 bytes, where mcap reads a
/// whole 10-byte entry, so that its compression sits 5 bytes later than the claim says (a
/// check taking the claim literally finds a length of 0 there and lets mcap reserve 1 GiB).
#[test]
fn chunk_index_in_a_chunk_claiming_a_huge_compression_reserved_it() {
    let (read, largest) = read_mcap_counting("chunk_index_in_chunk_claims_1_gib_compression.mcap");
    assert!(largest < 8 << 20, "largest allocation {largest} bytes");
    assert_overrun_reported(&read);
    let (read, largest) = read_mcap_counting(
        "chunk_index_in_chunk_map_not_whole_entries_hides_1_gib_compression.mcap",
    );
    assert!(largest < 8 << 20, "largest allocation {largest} bytes");
    assert!(
        read.damage
            .iter()
            .any(|d| d.what.contains("not a whole number of entries") && !d.skipped_rest),
        "{:?}",
        read.damage
    );
}

/// bag_mcap (finding 11, found by hand with finding 10): an attachment record inside a
/// chunk that ends right after its data length, with no room for its CRC. mcap 0.26 slices
/// the data as `body[header_len..body.len() - 4]`, whose start is then past its end: a
/// panic (`slice index starts at 34 but ends at 30`) that killed the reader. Now the record
/// must hold its data length and CRC before mcap parses it.
#[test]
fn attachment_without_room_for_its_crc_panicked_in_mcap() {
    let (read, _) = read_mcap_counting("attachment_without_room_for_its_crc.mcap");
    assert!(
        read.damage
            .iter()
            .any(|d| d.what.contains("ends inside its fixed fields") && !d.skipped_rest),
        "{:?}",
        read.damage
    );
}

/// Not a bug (finding 10's evidence): a message index inside a chunk whose entries claim
/// 4 GiB, and a statistics record (inside the chunk, and as the summary that
/// `message_count_hint` reads) whose channel counts claim 4 GiB. mcap reads such maps entry
/// by entry, with no reservation by the claim, so they allocate only what is there. Kept
/// as a guard: a newer mcap that reserved by the claim would fail here.
#[test]
fn message_index_and_statistics_maps_allocate_only_what_is_there() {
    for name in [
        "message_index_in_chunk_claims_4_gib_of_entries.mcap",
        "statistics_claims_4_gib_of_channel_counts.mcap",
    ] {
        let path = corpus("bag_mcap", name);
        peak::reset();
        let reader = BagReader::open(&path).unwrap();
        let hint = reader.message_count_hint();
        let read = reader.read_all();
        let largest = peak::largest();
        assert!(!read.damage.is_empty(), "{name}: the bad chunk is reported");
        assert_eq!(hint, None, "{name}: a bad summary gives no count");
        assert!(
            largest < 8 << 20,
            "{name}: largest allocation {largest} bytes"
        );
    }
}

fn assert_overrun_reported(read: &reflex_nav::bag::ReadOutcome) {
    assert!(
        read.damage
            .iter()
            .any(|d| d.what.contains("overruns") && !d.skipped_rest),
        "{:?}",
        read.damage
    );
}

/// Reads the bag_mcap corpus file `name` whole; what was read and the largest single
/// allocation while reading it.
fn read_mcap_counting(name: &str) -> (reflex_nav::bag::ReadOutcome, usize) {
    let path = corpus("bag_mcap", name);
    peak::reset();
    let read = BagReader::open(&path).unwrap().read_all();
    (read, peak::largest())
}

/// The largest single allocation of this test binary, to show that an input does not make
/// the reader allocate what it claims.
mod peak {
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::sync::atomic::{AtomicUsize, Ordering};

    struct Tracking;

    static LARGEST: AtomicUsize = AtomicUsize::new(0);

    // SAFETY: forwards to the system allocator, only recording sizes.
    unsafe impl GlobalAlloc for Tracking {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            LARGEST.fetch_max(layout.size(), Ordering::Relaxed);
            unsafe { System.alloc(layout) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            unsafe { System.dealloc(ptr, layout) }
        }
        unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
            LARGEST.fetch_max(layout.size(), Ordering::Relaxed);
            unsafe { System.alloc_zeroed(layout) }
        }
        unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            LARGEST.fetch_max(new_size, Ordering::Relaxed);
            unsafe { System.realloc(ptr, layout, new_size) }
        }
    }

    #[global_allocator]
    static GLOBAL: Tracking = Tracking;

    /// Starts a measurement. (Other tests of this binary may run meanwhile; none of them
    /// allocates more than a few KiB at once.)
    pub fn reset() {
        LARGEST.store(0, Ordering::Relaxed);
    }

    /// The largest single allocation since [`reset`].
    pub fn largest() -> usize {
        LARGEST.load(Ordering::Relaxed)
    }
}

/// bag_mcap: an uncompressed chunk whose record claims more bytes than the chunk has left.
/// mcap 0.26's linear reader subtracts the record's length from the chunk's remaining size
/// unchecked: `attempt to subtract with overflow` with overflow checks (the fuzz build),
/// a wrapped size without. Now the chunk is checked first and skipped with the reason.
#[test]
fn record_overrunning_an_uncompressed_chunk_overflowed_in_mcap() {
    let path = corpus("bag_mcap", "record_overruns_uncompressed_chunk.mcap");
    let read = BagReader::open(&path).unwrap().read_all();
    assert!(
        read.damage
            .iter()
            .any(|d| d.what.contains("overruns the chunk") && !d.skipped_rest),
        "{:?}",
        read.damage
    );
}

/// bag_sqlite: a 2.5 KiB database whose corrupt `messages` table, asked for `id > last ORDER
/// BY id`, hands back rows already read. The reader read them again and again: over six
/// minutes and 256 MiB for this file (libFuzzer's 1 s timeout). Row ids must now grow.
#[test]
fn sqlite_rows_whose_ids_do_not_grow_were_read_forever() {
    let path = corpus("bag_sqlite", "row_ids_that_do_not_grow_0.db3");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let read = BagReader::open(&path).map(|r| r.read_all());
        let _ = tx.send(read.map(|r| (r.messages.len(), r.damage)));
    });
    let got = rx
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("the bag reads within 60 s (milliseconds, but not on a loaded machine)");
    if let Ok((messages, damage)) = got {
        assert!(messages < 10_000, "{messages} messages from 2.5 KiB");
        assert!(!damage.is_empty(), "a corrupt database is reported");
    }
}

mod node {
    //! The CDR targets' path: decode as the node does, give it to the node's logic primed
    //! with a goal, obstacles and a pose, tick; nothing non-finite may come out.
    use reflex_nav::ros::node::bag_log::from_cdr_bytes;
    use reflex_nav::ros::node::logic::NodeLogic;
    use reflex_nav::ros::node::params::NodeParams;
    use reflex_nav::ros::wire::messages::{self as m, PoseStamped};
    use reflex_nav::training::model::Model;

    fn pose(x: f64, y: f64) -> PoseStamped {
        PoseStamped {
            header: m::Header {
                stamp: m::Time::default(),
                frame_id: "map".into(),
            },
            pose: m::Pose {
                position: m::Point { x, y, z: 0.0 },
                orientation: m::Quaternion::from_yaw(0.0),
            },
        }
    }

    pub fn primed() -> NodeLogic {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let model = Model::load(&root.join(reflex_nav::training::model::PAPER_MODEL)).unwrap();
        let mut logic = NodeLogic::new(NodeParams::default(), model);
        logic.on_goal(&pose(8.0, 8.0), 0.0).unwrap();
        let obstacles = m::CircleObstacleArray {
            header: pose(0.0, 0.0).header,
            obstacles: vec![m::CircleObstacle {
                center: m::Point {
                    x: 6.0,
                    y: 6.0,
                    z: 0.0,
                },
                radius: 0.75,
                velocity: m::Vector3::default(),
            }],
        };
        logic.on_obstacles(&obstacles, 0.0).unwrap();
        logic.on_pose(&pose(3.0, 3.0), 0.0).unwrap();
        let _ = logic.tick(0.0);
        logic
    }

    /// The twist and step after `msg` on pose (or odom): finite, or no output.
    pub fn check(out: Option<reflex_nav::ros::node::logic::Output>) {
        if let Some(o) = out {
            let t = o.twist;
            let v = [
                t.linear.x,
                t.linear.y,
                t.angular.z,
                o.step.target.x,
                o.step.target.y,
            ];
            assert!(v.iter().all(|x| x.is_finite()), "non-finite output {o:?}");
        }
    }

    pub fn decode<M: reflex_nav::ros::wire::messages::RosMessage>(path: &std::path::Path) -> M {
        from_cdr_bytes::<M>(&std::fs::read(path).unwrap()).expect("it decodes")
    }
}

/// cdr_pose: a pose at (0, 0) whose orientation is finite but huge (components up to
/// 1e307). The yaw formula overflowed to NaN, and the node published a NaN `cmd_vel`. Now
/// a pose whose yaw is not finite is rejected.
#[test]
fn orientation_whose_yaw_overflows_gave_a_nan_cmd_vel() {
    let msg: m::PoseStamped =
        node::decode(&corpus("cdr_pose", "orientation_whose_yaw_overflows.cdr"));
    let mut logic = node::primed();
    let r = logic.on_pose(&msg, 0.05);
    assert!(
        r.as_ref()
            .is_err_and(|r| r.to_string().contains("yaw is not finite")),
        "{r:?}"
    );
    node::check(logic.tick(0.05));
}

/// cdr_odom: the same through `odom` (nav_msgs/Odometry, the same pose check).
#[test]
fn odometry_whose_yaw_overflows_gave_a_nan_cmd_vel() {
    let msg: m::Odometry = node::decode(&corpus("cdr_odom", "orientation_whose_yaw_overflows.cdr"));
    let mut logic = node::primed();
    let _ = logic.on_odom(&msg, 0.05);
    node::check(logic.tick(0.05));
}

/// ros_args: `-r __ns:=//`, a namespace of slashes only. Trimming its trailing slashes left
/// an empty string, which `Names::new` then sliced from byte 1: a panic of `reflex-nav node`
/// on its own command line. Now it is the root namespace, as `/a/` is `/a`.
#[test]
fn namespace_of_only_slashes_panicked_on_slicing() {
    use reflex_nav::ros::wire::ros_args::{self, Names};
    let data = std::fs::read(corpus("ros_args", "namespace_of_only_slashes")).unwrap();
    let args: Vec<String> = String::from_utf8_lossy(&data)
        .split('\0')
        .map(str::to_string)
        .collect();
    let ra = ros_args::parse(&args).unwrap();
    assert_eq!(ra.namespace.as_deref(), Some("//"));
    let names = Names::new(&ra, "reflex_nav").unwrap();
    assert_eq!(names.namespace, "/");
    assert_eq!(names.fully_qualified_node(), "/reflex_nav");
    assert_eq!(names.resolve("goal_pose").unwrap(), "/goal_pose");
}

/// Fuzz finding 12 (encode_line, on 6cff3bd): a robot at x = 3.4e218 is finite, but the
/// squared distance to the goal overflows and eq. 30 divides infinities: a NaN signal came
/// back as an answer. Now the line is refused, naming the field.
#[test]
fn a_robot_at_3e218_gave_a_nan_signal() {
    let path = corpus("encode_line", "robot_at_3e218_gave_a_nan_signal.json");
    let line = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let k = reflex_nav::pathfinder::constants::Constants::paper();
    let e = reflex_nav::pathfinder::encode_line::answer(line.trim(), &k).expect_err("refused");
    assert!(e.starts_with("robot: "), "{e}");
    // A large room still encodes, every signal in [0, 1].
    let ok = r#"{"robot":[1e12,-1e12],"goal":[8,8],"obstacles":[[3,7,0.755]]}"#;
    let v = reflex_nav::pathfinder::encode_line::answer(ok, &k).unwrap_or_else(|e| panic!("{e}"));
    for s in v["signals"].as_array().unwrap_or_else(|| panic!("{v}")) {
        let s = s.as_f64().unwrap_or(f64::NAN);
        assert!((0.0..=1.0).contains(&s), "{v}");
    }
}
