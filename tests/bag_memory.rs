//! The bag writer's memory over a long log (issue 11 §2, docs/soak.md): the MCAP writer
//! keeps an index entry per chunk in memory until its file is finished, so a log that
//! rotates only by size (512 MiB, hours of a node's log) grows by every chunk. With
//! `max_file_chunks` the live heap stays flat. Its own test binary: it counts every live
//! byte with a global allocator.

mod common;

use common::test_msgs::{self, STRING};
use reflex_nav::bag::{BagDirWriter, BagWriterOptions, QosProfile, TopicSpec};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};

/// Bytes allocated and not yet freed, by this whole test binary.
static LIVE: AtomicIsize = AtomicIsize::new(0);

struct Counting;

// SAFETY: forwards to the system allocator, only counting sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE.fetch_add(layout.size() as isize, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size() as isize, Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        LIVE.fetch_add(layout.size() as isize, Ordering::Relaxed);
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        LIVE.fetch_add(
            new_size as isize - layout.size() as isize,
            Ordering::Relaxed,
        );
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Live heap growth (bytes) from chunk 1,000 to chunk 4,000 of a log of one small message
/// per chunk on 5 topics, with `max_file_chunks`.
fn growth(max_file_chunks: Option<u64>) -> isize {
    let tmp = tempfile::tempdir().unwrap();
    let options = BagWriterOptions {
        chunk_bytes: 1,
        max_file_bytes: None,
        max_file_chunks,
        ..BagWriterOptions::default()
    };
    let mut bag = BagDirWriter::create(&tmp.path().join("long"), options).unwrap();
    let topics: Vec<usize> = (0..5)
        .map(|i| {
            bag.add_topic(TopicSpec {
                topic: format!("/t{i}"),
                type_name: STRING.to_string(),
                schema_text: test_msgs::string_def(),
                offered_qos: vec![QosProfile::reliable(10)],
            })
            .unwrap()
        })
        .collect();
    let msg = test_msgs::encode_string("x");
    let mut at_1000 = 0;
    for i in 0..4000u64 {
        if i == 1000 {
            at_1000 = LIVE.load(Ordering::Relaxed);
        }
        let t = topics[i as usize % topics.len()];
        bag.write(t, i, i, &msg).unwrap();
    }
    assert!(
        bag.chunks_flushed() >= 3999,
        "{} chunks",
        bag.chunks_flushed()
    );
    let grown = LIVE.load(Ordering::Relaxed) - at_1000;
    bag.close().unwrap();
    grown
}

#[test]
fn the_writer_heap_is_flat_over_many_chunks_with_max_file_chunks() {
    // Without chunk rotation the chunk index grows: well over 100 bytes a chunk.
    let unbounded = growth(None);
    assert!(
        unbounded > 3000 * 100,
        "grew {unbounded} B over 3,000 chunks"
    );
    // With rotation every 500 chunks, 3,000 chunks later the heap is where it was, give or
    // take one file's index and the metadata of six more files.
    let bounded = growth(Some(500));
    assert!(
        bounded < unbounded / 3,
        "grew {bounded} B with rotation, {unbounded} B without"
    );
    eprintln!(
        "live heap growth over 3,000 chunks: {unbounded} B without rotation, {bounded} B with max_file_chunks 500"
    );
}
