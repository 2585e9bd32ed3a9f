//! Logging of the ROS 2 processes (node, simulator): a line on the terminal in rclcpp's
//! console format and the same message on `/rosout`, filtered by level.

use ros2_client::log::LogLevel;
use ros2_client::rosout;
use std::io::Write;
use std::time::{SystemTime, UNIX_EPOCH};

/// Wall-clock seconds since the epoch.
pub fn now_s() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

/// Terminal and /rosout logging, filtered by level.
pub struct Logger {
    handle: ros2_client::NodeLoggingHandle,
    name: String,
    min: LogLevel,
}

impl Logger {
    /// Logs as the node `name` (fully qualified), from `min` up.
    pub fn new(handle: ros2_client::NodeLoggingHandle, name: String, min: LogLevel) -> Logger {
        Logger { handle, name, min }
    }

    pub fn log(&self, level: LogLevel, msg: &str) {
        if (level as u8) < (self.min as u8) {
            return;
        }
        let tag = match level {
            LogLevel::Fatal => "FATAL",
            LogLevel::Error => "ERROR",
            LogLevel::Warn => "WARN",
            LogLevel::Info => "INFO",
            LogLevel::Debug => "DEBUG",
        };
        // Not eprintln!, which panics when stderr cannot be written (a full disk under a
        // redirected log): the line is lost, the node goes on (issue 11 §3).
        let _ = writeln!(
            std::io::stderr(),
            "[{tag}] [{:.6}] [{}]: {msg}",
            now_s(),
            self.name
        );
        rosout!(self.handle, level, "{}", msg);
    }

    pub fn info(&self, msg: &str) {
        self.log(LogLevel::Info, msg);
    }

    pub fn warn(&self, msg: &str) {
        self.log(LogLevel::Warn, msg);
    }

    pub fn error(&self, msg: &str) {
        self.log(LogLevel::Error, msg);
    }
}
