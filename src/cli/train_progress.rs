//! What every `reflex-nav train` mode shares: the progress spinner on stderr and the command
//! line recorded in the model file.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use reflex_nav::training::trainer::Progress;

/// The trainer's progress drawn on an indicatif bar.
pub struct Bar(pub ProgressBar);

impl Progress for Bar {
    fn message(&mut self, msg: &str) {
        self.0.set_message(msg.to_string());
    }
    fn steps(&mut self, total: u64) {
        self.0.set_position(total);
    }
}

impl Bar {
    /// A spinner with the elapsed time and the step count, drawn only on a terminal.
    pub fn spinner() -> Bar {
        let bar = ProgressBar::new_spinner();
        bar.set_style(
            ProgressStyle::with_template("{spinner} {elapsed} {pos} steps  {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        if !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
            bar.set_draw_target(ProgressDrawTarget::hidden());
        }
        Bar(bar)
    }

    /// A bar that draws nothing (one of many trainings at a time).
    pub fn hidden() -> Bar {
        Bar(ProgressBar::hidden())
    }

    pub fn finish(&self) {
        self.0.finish_and_clear();
    }
}

/// The command line as recorded in the model file (`--threads` and `--shard` left out: they
/// change nothing in a model).
pub fn recorded_command() -> String {
    let mut out = vec!["reflex-nav".to_string()];
    let mut args = std::env::args().skip(1);
    while let Some(x) = args.next() {
        if x == "--threads" || x == "--shard" {
            args.next();
        } else if !(x.starts_with("--threads=") || x.starts_with("--shard=")) {
            out.push(x);
        }
    }
    out.join(" ")
}
