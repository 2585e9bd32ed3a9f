//! Figures as SVG text (no I/O).

pub mod svg;
