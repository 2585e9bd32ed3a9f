//! The simulated robot and world: pure logic ([`logic`]), its DDS task ([`dds_task`]), and
//! bag recordings ([`recording`]: a live run's topics, and offline runs
//! recorded as the node would log them).

pub mod dds_task;
pub mod logic;
pub mod recording;
