//! `use_sim_time` (issue 10 §6): the node's time is the last `/clock` message
//! (rosgraph_msgs/Clock, best effort, volatile, keep-last 1, as rclcpp's `ClockQoS`), and
//! its watchdog ticks every control period of that time, not of the wall clock. So the
//! stamps of what it publishes, the stale-input checks (`pose_timeout_s`,
//! `obstacles_timeout_s`, `transform_tolerance`), `stuck_timeout_s` and
//! `failure_tolerance` all run in simulated time: they are measured on the one
//! [`NodeClock`] that the logic and the log already share, so replay stays exact. Before
//! the first `/clock` the node takes inputs but does not step, and says why on /rosout;
//! those inputs count as received at the first `/clock` (`NodeLogic::tick`, issue 22). A
//! `/clock` behind the latest one (a simulation reset, a looping bag) is not followed: the
//! node holds, says so every 2 s, and steps again once `/clock` passes its time.

use super::bag_log::NodeClock;
use crate::ros::wire::endpoints::{EndpointError, best_effort, subscribe};
use crate::ros::wire::logging::{Logger, now_s};
use crate::ros::wire::ros_args::Names;
use crate::ros::wire::sim_messages::Clock;
use ros2_client::{Node, Subscription};

/// How often (wall s) the node repeats that it waits for `/clock`.
const WAIT_REPORT_PERIOD_S: f64 = 2.0;

/// The `/clock` side of the node: nothing without `use_sim_time`.
pub struct SimTime {
    /// Control period (ns of simulated time).
    period_ns: u64,
    /// The next simulated instant the watchdog ticks at (None before the first /clock).
    next_tick: Option<u64>,
    /// Wall time of the last "waiting for /clock" report.
    last_wait_report: Option<f64>,
    /// The latest `/clock` so far (ns).
    latest: Option<u64>,
    /// While `/clock` is behind `latest`: wall time of the last report of it.
    last_behind_report: Option<f64>,
}

/// What a `/clock` message says about the clock going back.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Behind {
    /// At or past the latest `/clock`, as before.
    No,
    /// Behind the latest `/clock` (ns): to be reported (the first such message, then every
    /// WAIT_REPORT_PERIOD_S of wall time while it stays behind).
    Report(u64),
    /// Still behind, reported recently.
    Reported,
    /// Back at the latest `/clock` after being behind it.
    CaughtUp,
}

impl SimTime {
    /// The `/clock` subscription when `use_sim_time` (else None), and the watchdog state.
    pub fn new(
        node: &mut Node,
        names: &Names,
        use_sim_time: bool,
        rate_hz: f64,
    ) -> Result<(SimTime, Option<Subscription<Clock>>), EndpointError> {
        let sub = if use_sim_time {
            Some(subscribe(node, names, "/clock", best_effort(1))?)
        } else {
            None
        };
        Ok((SimTime::at_rate(rate_hz), sub))
    }

    /// The watchdog state for a control rate of `rate_hz`, before any `/clock`.
    fn at_rate(rate_hz: f64) -> SimTime {
        SimTime {
            period_ns: (1e9 / rate_hz).round().max(1.0) as u64,
            next_tick: None,
            last_wait_report: None,
            latest: None,
            last_behind_report: None,
        }
    }

    /// A `/clock` message: the node's time moves to it; true when the watchdog is due
    /// (the first message, then once per control period of simulated time).
    pub fn on_clock(&mut self, msg: &Clock, clock: &NodeClock, log: &Logger) -> bool {
        let t = time_ns(msg);
        if clock.waiting_for_sim_time() {
            log.info(&format!(
                "use_sim_time: first /clock {:.3} s; stepping on simulated time",
                t as f64 * 1e-9
            ));
        }
        clock.set_sim_time(t);
        let s = |ns: u64| ns as f64 * 1e-9;
        match self.behind(t, now_s()) {
            Behind::Report(latest) => log.warn(&format!(
                "use_sim_time: /clock went back to {:.3} s from {:.3} s (a simulation reset?): \
                 the node's time stays at {:.3} s and it sends no step until /clock passes it; \
                 restart the node to follow the new time",
                s(t),
                s(latest),
                s(latest)
            )),
            Behind::CaughtUp => log.info(&format!(
                "use_sim_time: /clock is at {:.3} s again; stepping",
                s(t)
            )),
            Behind::No | Behind::Reported => {}
        }
        self.due(t)
    }

    /// `/clock` is behind the latest one it gave: the node holds (no step), since on a time
    /// that stands still `pose_timeout_s` and `obstacles_timeout_s` could never run out.
    pub fn is_behind(&self) -> bool {
        self.last_behind_report.is_some()
    }

    /// Whether `/clock` time `t` (ns) is behind the latest one, and whether to say so now
    /// (wall time `wall`, s).
    fn behind(&mut self, t: u64, wall: f64) -> Behind {
        let latest = self.latest.map_or(t, |l| l.max(t));
        self.latest = Some(latest);
        if t >= latest {
            return match self.last_behind_report.take() {
                Some(_) => Behind::CaughtUp,
                None => Behind::No,
            };
        }
        match self.last_behind_report {
            Some(r) if wall - r < WAIT_REPORT_PERIOD_S => Behind::Reported,
            _ => {
                self.last_behind_report = Some(wall);
                Behind::Report(latest)
            }
        }
    }

    /// Whether the watchdog ticks at simulated time `t` (ns): at the first, then when a
    /// period has passed since the last tick (once, however far the clock jumped).
    fn due(&mut self, t: u64) -> bool {
        match self.next_tick {
            Some(next) if t < next => false,
            _ => {
                self.next_tick = Some(t + self.period_ns);
                true
            }
        }
    }

    /// The wall-clock timer: true when the logic should tick on it (not in simulated
    /// time, where `/clock` drives the watchdog); reports a missing `/clock`.
    pub fn on_wall_timer(&mut self, clock: &NodeClock, log: &Logger) -> bool {
        if !clock.is_sim() {
            return true;
        }
        let now = now_s();
        if clock.waiting_for_sim_time()
            && self
                .last_wait_report
                .is_none_or(|t| now - t >= WAIT_REPORT_PERIOD_S)
        {
            self.last_wait_report = Some(now);
            log.warn("use_sim_time: waiting for the first /clock message; no step until then");
        }
        false
    }
}

/// ns of a `/clock` message (negative times count as 0).
fn time_ns(msg: &Clock) -> u64 {
    let s = u64::try_from(msg.clock.sec).unwrap_or(0);
    s * 1_000_000_000 + u64::from(msg.clock.nanosec.min(999_999_999))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::wire::messages::Time;

    #[test]
    fn clock_times_become_the_nodes_and_never_go_back() {
        let c = NodeClock::sim();
        assert!(c.waiting_for_sim_time());
        let before = c.next();
        assert!(
            before < 1_000,
            "before the first /clock the time is 0: {before}"
        );
        c.set_sim_time(time_ns(&Clock {
            clock: Time {
                sec: 1000,
                nanosec: 5,
            },
        }));
        assert!(!c.waiting_for_sim_time());
        assert_eq!(c.next(), 1_000_000_000_005);
        // Two events in one /clock period: strictly increasing by a nanosecond.
        assert_eq!(c.next(), 1_000_000_000_006);
        // A clock that jumps back does not take the node's time back.
        c.set_sim_time(5);
        assert_eq!(c.next(), 1_000_000_000_007);
        let neg = Clock {
            clock: Time {
                sec: -1,
                nanosec: 0,
            },
        };
        assert_eq!(time_ns(&neg), 0);
    }

    #[test]
    fn the_watchdog_ticks_once_per_period_of_simulated_time() {
        let mut st = SimTime::at_rate(20.0);
        let ms = 1_000_000;
        let ticks: Vec<u64> = (0..40)
            .map(|k| 1000 * ms + k * 10 * ms)
            .filter(|&t| st.due(t))
            .collect();
        // /clock every 10 ms of simulated time, 20 Hz: every fifth.
        assert_eq!(ticks.len(), 8, "{ticks:?}");
        assert!(ticks.windows(2).all(|w| w[1] - w[0] == 50 * ms));
        // A jump of 1 s ticks once.
        assert!(st.due(3000 * ms));
        assert!(!st.due(3000 * ms + 49 * ms));
    }

    /// A `/clock` that went back (a simulation reset) left the node on a time that stood
    /// still, without a word: it is reported at once, again every 2 s of wall time while
    /// behind, and when it catches up; meanwhile the node holds.
    #[test]
    fn a_clock_that_jumps_back_was_not_reported() {
        let mut st = SimTime::at_rate(20.0);
        let s = 1_000_000_000;
        assert_eq!(st.behind(1000 * s, 0.0), Behind::No);
        assert_eq!(st.behind(1001 * s, 0.1), Behind::No);
        assert!(!st.is_behind());
        assert_eq!(st.behind(5 * s, 0.2), Behind::Report(1001 * s));
        assert!(st.is_behind());
        assert_eq!(st.behind(6 * s, 1.0), Behind::Reported);
        assert_eq!(st.behind(7 * s, 2.3), Behind::Report(1001 * s));
        assert_eq!(st.behind(1001 * s, 3.0), Behind::CaughtUp);
        assert!(!st.is_behind());
        assert_eq!(st.behind(1002 * s, 3.1), Behind::No);
        // While behind, the watchdog does not tick (the node holds; it does not step on a
        // time that stands still).
        assert!(st.due(1002 * s));
        assert!(!st.due(5 * s));
    }
}
