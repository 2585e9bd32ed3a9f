//! reflex-nav: the Millán & Torras (1992) reinforcement connectionist path-finder.

pub mod ros;
