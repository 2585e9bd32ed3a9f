//! The simulated robot and world: pure logic ([`logic`]), its DDS task ([`dds_task`]), and
//! bag recordings ([`bag_recorder`]: a live run's topics; [`recording`]: offline runs
//! recorded as the node would log them).

pub mod bag_recorder;
pub mod dds_task;
pub mod logic;
pub mod recording;
