//! The managed node's side of a bondcpp bond with nav2_lifecycle_manager, without DDS.
//!
//! While Active the node sends heartbeats (bond/msg/Status, `active: true`, its name as the
//! bond id, its own instance id) every `bond_heartbeat_period`, as nav2_util's LifecycleNode
//! does with bondcpp, and listens for the other side's (same id, another instance id).
//! Once the manager's side has been heard, its silence for longer than the heartbeat
//! timeout, or its `active: false`, breaks the bond: the node stops the robot. A manager
//! never heard (bonds off, `bond_timeout: 0`) breaks nothing; that is reported once after
//! bondcpp's connect timeout. Breaking our side (deactivate) sends `active: false`.
//!
//! nav2's own nodes set `bond_disable_heartbeat_timeout` (they never time the manager
//! out); this node does, because a controller whose manager is gone should not drive.

/// bondcpp's DEFAULT_HEARTBEAT_TIMEOUT (s), also what nav2's LifecycleNode sets.
pub const HEARTBEAT_TIMEOUT_S: f64 = 4.0;
/// bondcpp's DEFAULT_CONNECT_TIMEOUT (s).
pub const CONNECT_TIMEOUT_S: f64 = 10.0;

/// A heartbeat or farewell to publish.
#[derive(Debug, Clone, PartialEq)]
pub struct Beat {
    pub id: String,
    pub instance_id: String,
    pub active: bool,
    pub heartbeat_timeout: f32,
    pub heartbeat_period: f32,
}

/// What the bond tells the node.
#[derive(Debug, Clone, PartialEq)]
pub enum Notice {
    /// The manager's side broke the bond: stop the robot.
    Broken(String),
    /// The manager's side was never heard in the connect timeout (reported once).
    NeverHeard(String),
}

#[derive(Debug, Clone, PartialEq)]
enum Phase {
    WaitingForSister,
    Alive,
    Dead,
}

/// One bond, from activation to its end.
#[derive(Debug, Clone, PartialEq)]
pub struct Bond {
    id: String,
    instance_id: String,
    period: f64,
    started: f64,
    last_sent: Option<f64>,
    sister: Option<(String, f64)>,
    phase: Phase,
    told_never_heard: bool,
}

impl Bond {
    /// A bond `id` (the node's name) started at `now` (s), beating every `period` s.
    pub fn start(id: &str, instance_id: String, period: f64, now: f64) -> Bond {
        Bond {
            id: id.to_string(),
            instance_id,
            period,
            started: now,
            last_sent: None,
            sister: None,
            phase: Phase::WaitingForSister,
            told_never_heard: false,
        }
    }

    pub fn instance_id(&self) -> &str {
        &self.instance_id
    }

    /// Broken (by either side)?
    pub fn is_dead(&self) -> bool {
        self.phase == Phase::Dead
    }

    fn beat(&self, active: bool) -> Beat {
        Beat {
            id: self.id.clone(),
            instance_id: self.instance_id.clone(),
            active,
            heartbeat_timeout: HEARTBEAT_TIMEOUT_S as f32,
            heartbeat_period: self.period as f32,
        }
    }

    /// A Status heard on `bond` at `now`; ours and other bonds' are ignored.
    pub fn on_status(
        &mut self,
        id: &str,
        instance_id: &str,
        active: bool,
        now: f64,
    ) -> Option<Notice> {
        if id != self.id || instance_id == self.instance_id || self.is_dead() {
            return None;
        }
        self.sister = Some((instance_id.to_string(), now));
        if active {
            self.phase = Phase::Alive;
            return None;
        }
        self.phase = Phase::Dead;
        Some(Notice::Broken(
            "the lifecycle manager broke the bond (active: false)".into(),
        ))
    }

    /// The timer at `now`: the heartbeat due, and what happened.
    pub fn tick(&mut self, now: f64) -> (Option<Beat>, Option<Notice>) {
        if self.is_dead() {
            return (None, None);
        }
        let notice = self.check_silence(now);
        if self.is_dead() {
            return (None, notice);
        }
        let due = self.last_sent.is_none_or(|t| now - t >= self.period);
        if due {
            self.last_sent = Some(now);
        }
        (due.then(|| self.beat(true)), notice)
    }

    fn check_silence(&mut self, now: f64) -> Option<Notice> {
        match &self.sister {
            Some((_, heard)) if now - heard > HEARTBEAT_TIMEOUT_S => {
                self.phase = Phase::Dead;
                Some(Notice::Broken(format!(
                    "no heartbeat from the lifecycle manager for {:.1} s (timeout {HEARTBEAT_TIMEOUT_S} s)",
                    now - heard
                )))
            }
            None if !self.told_never_heard && now - self.started > CONNECT_TIMEOUT_S => {
                self.told_never_heard = true;
                Some(Notice::NeverHeard(format!(
                    "no heartbeat from a lifecycle manager on the bond in {CONNECT_TIMEOUT_S} s \
                     (bonds off in the manager?); the robot is driven all the same"
                )))
            }
            _ => None,
        }
    }

    /// Ends the bond from this side (deactivate, shutdown): the farewell to send.
    pub fn break_bond(&mut self) -> Option<Beat> {
        if self.is_dead() {
            return None;
        }
        self.phase = Phase::Dead;
        Some(self.beat(false))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bond() -> Bond {
        Bond::start("reflex_nav", "me".into(), 0.1, 0.0)
    }

    #[test]
    fn beats_every_period_with_its_name_and_instance() {
        let mut b = bond();
        let (beat, n) = b.tick(0.0);
        let beat = beat.unwrap();
        assert_eq!(
            (beat.id.as_str(), beat.instance_id.as_str(), beat.active),
            ("reflex_nav", "me", true)
        );
        assert_eq!(n, None);
        assert_eq!(b.tick(0.05).0, None);
        assert!(b.tick(0.1).0.is_some());
    }

    #[test]
    fn the_managers_silence_breaks_the_bond_once_heard() {
        let mut b = bond();
        assert_eq!(b.on_status("reflex_nav", "mgr", true, 1.0), None);
        b.tick(1.0 + HEARTBEAT_TIMEOUT_S - 0.01);
        assert!(!b.is_dead());
        let (beat, n) = b.tick(1.0 + HEARTBEAT_TIMEOUT_S + 0.01);
        assert!(matches!(n, Some(Notice::Broken(_))), "{n:?}");
        assert_eq!(beat, None);
        assert!(b.is_dead());
        assert_eq!(b.tick(100.0), (None, None));
    }

    #[test]
    fn the_managers_farewell_breaks_the_bond() {
        let mut b = bond();
        b.on_status("reflex_nav", "mgr", true, 1.0);
        let n = b.on_status("reflex_nav", "mgr", false, 1.5);
        assert!(matches!(n, Some(Notice::Broken(m)) if m.contains("active: false")));
        assert!(b.is_dead());
    }

    #[test]
    fn our_own_and_other_bonds_statuses_are_ignored() {
        let mut b = bond();
        assert_eq!(b.on_status("reflex_nav", "me", false, 1.0), None);
        assert_eq!(b.on_status("planner_server", "x", false, 1.0), None);
        assert!(!b.is_dead());
    }

    #[test]
    fn a_manager_never_heard_is_reported_once_and_breaks_nothing() {
        let mut b = bond();
        assert_eq!(b.tick(CONNECT_TIMEOUT_S - 1.0).1, None);
        assert!(matches!(
            b.tick(CONNECT_TIMEOUT_S + 0.1).1,
            Some(Notice::NeverHeard(_))
        ));
        let (beat, n) = b.tick(CONNECT_TIMEOUT_S + 0.3);
        assert!(beat.is_some() && n.is_none() && !b.is_dead());
    }

    #[test]
    fn breaking_our_side_says_goodbye_once() {
        let mut b = bond();
        let f = b.break_bond().unwrap();
        assert!(!f.active);
        assert_eq!(b.break_bond(), None);
        assert_eq!(b.tick(1.0).0, None);
    }
}
