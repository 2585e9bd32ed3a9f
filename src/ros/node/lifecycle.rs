//! The ROS 2 managed-node state machine (design.ros2.org "Managed nodes", as rcl_lifecycle's
//! default state machine has it), without DDS.
//!
//! Four primary states (Unconfigured, Inactive, Active, Finalized); a transition requested
//! from one of them passes through its transition state (Configuring, ...) and ends in the
//! next primary state, each step announced as a transition event. The node's callbacks
//! cannot fail (configure has nothing to load: the parameters were read at start-up), so
//! every transition that may start succeeds. Ids and labels are lifecycle_msgs' and
//! rcl_lifecycle's.

/// lifecycle_msgs/msg/State ids.
pub mod state {
    pub const UNKNOWN: u8 = 0;
    pub const UNCONFIGURED: u8 = 1;
    pub const INACTIVE: u8 = 2;
    pub const ACTIVE: u8 = 3;
    pub const FINALIZED: u8 = 4;
    pub const CONFIGURING: u8 = 10;
    pub const CLEANINGUP: u8 = 11;
    pub const SHUTTINGDOWN: u8 = 12;
    pub const ACTIVATING: u8 = 13;
    pub const DEACTIVATING: u8 = 14;
    pub const ERRORPROCESSING: u8 = 15;
}

/// lifecycle_msgs/msg/Transition ids (the public ones and the success results used here).
pub mod transition {
    pub const CONFIGURE: u8 = 1;
    pub const CLEANUP: u8 = 2;
    pub const ACTIVATE: u8 = 3;
    pub const DEACTIVATE: u8 = 4;
    pub const UNCONFIGURED_SHUTDOWN: u8 = 5;
    pub const INACTIVE_SHUTDOWN: u8 = 6;
    pub const ACTIVE_SHUTDOWN: u8 = 7;
    pub const ON_CONFIGURE_SUCCESS: u8 = 10;
    pub const ON_CLEANUP_SUCCESS: u8 = 20;
    pub const ON_ACTIVATE_SUCCESS: u8 = 30;
    pub const ON_DEACTIVATE_SUCCESS: u8 = 40;
    pub const ON_SHUTDOWN_SUCCESS: u8 = 50;
}

/// rcl_lifecycle's label of the transition out of a transition state on success.
pub const SUCCESS_LABEL: &str = "transition_success";

/// A primary state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Primary {
    Unconfigured,
    Inactive,
    Active,
    Finalized,
}

/// A state as lifecycle_msgs carries it: (id, label).
pub type StateId = (u8, &'static str);

impl Primary {
    pub fn id(self) -> StateId {
        match self {
            Primary::Unconfigured => (state::UNCONFIGURED, "unconfigured"),
            Primary::Inactive => (state::INACTIVE, "inactive"),
            Primary::Active => (state::ACTIVE, "active"),
            Primary::Finalized => (state::FINALIZED, "finalized"),
        }
    }
}

/// Every state rcl_lifecycle registers, in its order (`~/get_available_states`).
pub const ALL_STATES: [StateId; 11] = [
    (state::UNKNOWN, "unknown"),
    (state::UNCONFIGURED, "unconfigured"),
    (state::INACTIVE, "inactive"),
    (state::ACTIVE, "active"),
    (state::FINALIZED, "finalized"),
    (state::CONFIGURING, "configuring"),
    (state::CLEANINGUP, "cleaningup"),
    (state::SHUTTINGDOWN, "shuttingdown"),
    (state::ACTIVATING, "activating"),
    (state::DEACTIVATING, "deactivating"),
    (state::ERRORPROCESSING, "errorprocessing"),
];

/// One public transition: where it starts, its transition state, where it ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Edge {
    pub id: u8,
    pub label: &'static str,
    pub from: Primary,
    /// The transition state passed through.
    pub via: StateId,
    /// The result transition out of `via` (`ON_*_SUCCESS`).
    pub success_id: u8,
    pub to: Primary,
}

const fn edge(
    id: u8,
    label: &'static str,
    from: Primary,
    via: StateId,
    ok: u8,
    to: Primary,
) -> Edge {
    Edge {
        id,
        label,
        from,
        via,
        success_id: ok,
        to,
    }
}

use Primary::{Active, Finalized, Inactive, Unconfigured};
use transition as t;

/// The public transitions, in rcl_lifecycle's registration order.
pub const EDGES: [Edge; 7] = [
    edge(
        t::CONFIGURE,
        "configure",
        Unconfigured,
        (state::CONFIGURING, "configuring"),
        t::ON_CONFIGURE_SUCCESS,
        Inactive,
    ),
    edge(
        t::CLEANUP,
        "cleanup",
        Inactive,
        (state::CLEANINGUP, "cleaningup"),
        t::ON_CLEANUP_SUCCESS,
        Unconfigured,
    ),
    edge(
        t::ACTIVATE,
        "activate",
        Inactive,
        (state::ACTIVATING, "activating"),
        t::ON_ACTIVATE_SUCCESS,
        Active,
    ),
    edge(
        t::DEACTIVATE,
        "deactivate",
        Active,
        (state::DEACTIVATING, "deactivating"),
        t::ON_DEACTIVATE_SUCCESS,
        Inactive,
    ),
    edge(
        t::UNCONFIGURED_SHUTDOWN,
        "shutdown",
        Unconfigured,
        (state::SHUTTINGDOWN, "shuttingdown"),
        t::ON_SHUTDOWN_SUCCESS,
        Finalized,
    ),
    edge(
        t::INACTIVE_SHUTDOWN,
        "shutdown",
        Inactive,
        (state::SHUTTINGDOWN, "shuttingdown"),
        t::ON_SHUTDOWN_SUCCESS,
        Finalized,
    ),
    edge(
        t::ACTIVE_SHUTDOWN,
        "shutdown",
        Active,
        (state::SHUTTINGDOWN, "shuttingdown"),
        t::ON_SHUTDOWN_SUCCESS,
        Finalized,
    ),
];

/// One announced step (a lifecycle_msgs/msg/TransitionEvent without its time).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Step {
    pub transition: (u8, &'static str),
    pub start: StateId,
    pub goal: StateId,
}

/// Why a transition was refused; the state is unchanged.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Refused {
    #[error("unable to start transition {id} from current state {state}: no such transition")]
    UnknownId { id: u8, state: &'static str },
    #[error(
        "unable to start transition {id} ({label}) from current state {state}: it starts from {from}"
    )]
    WrongState {
        id: u8,
        label: &'static str,
        state: &'static str,
        from: &'static str,
    },
    #[error(
        "unable to start transition `{label}` from current state {state}: no transition of that label there"
    )]
    UnknownLabel { label: String, state: &'static str },
}

/// The state machine: the current primary state.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Lifecycle {
    state: Primary,
}

impl Default for Lifecycle {
    /// A node comes up Unconfigured.
    fn default() -> Self {
        Lifecycle {
            state: Unconfigured,
        }
    }
}

impl Lifecycle {
    pub fn state(&self) -> Primary {
        self.state
    }

    /// The transitions that may start now (`~/get_available_transitions`).
    pub fn available(&self) -> Vec<Edge> {
        EDGES
            .iter()
            .filter(|e| e.from == self.state)
            .copied()
            .collect()
    }

    /// Which transition a ChangeState request means: a non-empty label takes precedence
    /// over the id (as rclcpp: `ros2 service call` leaves the id 0), looked up among the
    /// transitions of the current state.
    fn find(&self, id: u8, label: &str) -> Result<Edge, Refused> {
        let here = self.state.id().1;
        if !label.is_empty() {
            return self
                .available()
                .into_iter()
                .find(|e| e.label == label)
                .ok_or_else(|| Refused::UnknownLabel {
                    label: label.to_string(),
                    state: here,
                });
        }
        let e = EDGES
            .iter()
            .find(|e| e.id == id)
            .ok_or(Refused::UnknownId { id, state: here })?;
        if e.from != self.state {
            return Err(Refused::WrongState {
                id,
                label: e.label,
                state: here,
                from: e.from.id().1,
            });
        }
        Ok(*e)
    }

    /// Takes the transition `id` (or `label`): the edge taken and its two steps (into the
    /// transition state, out of it on success), or why not, the state unchanged.
    pub fn change(&mut self, id: u8, label: &str) -> Result<(Edge, [Step; 2]), Refused> {
        let e = self.find(id, label)?;
        let steps = [
            Step {
                transition: (e.id, e.label),
                start: e.from.id(),
                goal: e.via,
            },
            Step {
                transition: (e.success_id, SUCCESS_LABEL),
                start: e.via,
                goal: e.to.id(),
            },
        ];
        self.state = e.to;
        Ok((e, steps))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(p: Primary) -> Lifecycle {
        Lifecycle { state: p }
    }

    #[test]
    fn starts_unconfigured() {
        assert_eq!(Lifecycle::default().state(), Unconfigured);
    }

    #[test]
    fn every_valid_transition_ends_where_the_standard_says() {
        let cases = [
            (Unconfigured, t::CONFIGURE, Inactive),
            (Inactive, t::CLEANUP, Unconfigured),
            (Inactive, t::ACTIVATE, Active),
            (Active, t::DEACTIVATE, Inactive),
            (Unconfigured, t::UNCONFIGURED_SHUTDOWN, Finalized),
            (Inactive, t::INACTIVE_SHUTDOWN, Finalized),
            (Active, t::ACTIVE_SHUTDOWN, Finalized),
        ];
        for (from, id, to) in cases {
            let mut m = at(from);
            let (e, steps) = m.change(id, "").unwrap();
            assert_eq!((e.id, m.state()), (id, to), "{from:?} --{id}-->");
            assert_eq!(steps[0].start, from.id());
            assert_eq!(steps[0].goal, steps[1].start);
            assert_eq!(steps[1].goal, to.id());
            assert_eq!(steps[1].transition.1, SUCCESS_LABEL);
        }
    }

    #[test]
    fn every_invalid_transition_is_refused_and_the_state_kept() {
        let all_ids: Vec<u8> = (0..=255).collect();
        for from in [Unconfigured, Inactive, Active, Finalized] {
            let valid: Vec<u8> = EDGES
                .iter()
                .filter(|e| e.from == from)
                .map(|e| e.id)
                .collect();
            for &id in all_ids.iter().filter(|i| !valid.contains(i)) {
                let mut m = at(from);
                let r = m.change(id, "");
                assert!(r.is_err(), "{from:?} accepted {id}");
                assert_eq!(m.state(), from);
                let known = EDGES.iter().any(|e| e.id == id);
                assert_eq!(matches!(r, Err(Refused::WrongState { .. })), known, "{id}");
            }
        }
    }

    #[test]
    fn nav2_order_up_and_down() {
        let mut m = Lifecycle::default();
        for (id, want) in [
            (t::CONFIGURE, Inactive),
            (t::ACTIVATE, Active),
            (t::DEACTIVATE, Inactive),
            (t::CLEANUP, Unconfigured),
            (t::UNCONFIGURED_SHUTDOWN, Finalized),
        ] {
            m.change(id, "").unwrap();
            assert_eq!(m.state(), want);
        }
        assert!(m.available().is_empty());
        assert!(m.change(t::CONFIGURE, "").is_err());
    }

    #[test]
    fn a_label_takes_precedence_and_shutdown_means_the_one_of_the_state() {
        let mut m = at(Active);
        let (e, _) = m.change(0, "shutdown").unwrap();
        assert_eq!((e.id, m.state()), (t::ACTIVE_SHUTDOWN, Finalized));
        let mut m = at(Inactive);
        assert_eq!(
            m.change(t::CONFIGURE, "activate").unwrap().0.id,
            t::ACTIVATE
        );
        let mut m = at(Unconfigured);
        let r = m.change(t::CONFIGURE, "activate");
        assert!(matches!(r, Err(Refused::UnknownLabel { .. })), "{r:?}");
        assert_eq!(m.state(), Unconfigured);
    }

    #[test]
    fn available_transitions_per_state_in_rcl_order() {
        let ids = |p| at(p).available().iter().map(|e| e.id).collect::<Vec<_>>();
        assert_eq!(ids(Unconfigured), [t::CONFIGURE, t::UNCONFIGURED_SHUTDOWN]);
        assert_eq!(
            ids(Inactive),
            [t::CLEANUP, t::ACTIVATE, t::INACTIVE_SHUTDOWN]
        );
        assert_eq!(ids(Active), [t::DEACTIVATE, t::ACTIVE_SHUTDOWN]);
        assert_eq!(ids(Finalized), Vec::<u8>::new());
    }

    #[test]
    fn refusals_say_why() {
        let mut m = at(Unconfigured);
        let e = m.change(t::ACTIVATE, "").unwrap_err().to_string();
        assert!(e.contains("unconfigured") && e.contains("inactive"), "{e}");
        let e = m.change(42, "").unwrap_err().to_string();
        assert!(e.contains("42") && e.contains("no such transition"), "{e}");
    }
}
