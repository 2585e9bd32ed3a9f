//! Every crash the fuzz targets (fuzz/, docs/fuzzing.md) found, with the input they found
//! committed under tests/fuzz-corpus/<target>/ and run here on stable, through the same
//! calls as the target. Each test is named after its bug.

use reflex_nav::bag::BagReader;
use reflex_nav::bag::qos_profile::parse_rosbag2_string;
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
    let path = corpus("bag_mcap", "chunk_claims_900_mib_uncompressed.mcap");
    peak::reset();
    let read = BagReader::open(&path).unwrap().read_all();
    let largest = peak::largest();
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
