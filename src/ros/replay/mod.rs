//! Bags read back: the node's logic re-run over a recorded bag ([`node_replay`]), or the
//! bag's messages published on DDS at their recorded pace ([`playback`]).

pub mod node_replay;
pub mod playback;
