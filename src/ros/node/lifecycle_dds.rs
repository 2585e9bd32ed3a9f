//! The managed node on DDS (`managed: true`): the four lifecycle_msgs services in both
//! service mappings (`~/change_state`, `~/get_state`, `~/get_available_states`,
//! `~/get_available_transitions`), `~/transition_event`, and the bond on `bond`.
//!
//! [`Gate`] holds what the node's state allows (motion, FollowPath goals, the goal topics);
//! it always allows everything on an unmanaged node. [`LifecycleIo`] only moves requests,
//! heartbeats and events in and out; the machine is [`super::lifecycle`], the bond
//! [`super::bond`].

use super::bond::{Beat, Bond, Notice};
use super::lifecycle::{ALL_STATES, Edge, Lifecycle, Primary, Refused, StateId, Step, transition};
use super::logic::{NodeLogic, Output};
use super::node_error::NodeError;
use super::params::NodeParams;
use crate::ros::wire::dual_service::{DualServer, Incoming, Mappings, ServiceHost};
use crate::ros::wire::endpoints::{Publisher, advertise, reliable, subscribe};
use crate::ros::wire::lifecycle_messages as lm;
use crate::ros::wire::logging::Logger;
use crate::ros::wire::messages::{Header, Time, Twist};
use crate::ros::wire::ros_args::Names;
use futures::StreamExt;
use futures::stream::{LocalBoxStream, SelectAll};
use ros2_client::dds::rustdds::{GUID, QosPolicies};
use ros2_client::{Context, Node, Subscription};
use std::cell::RefCell;
use std::collections::BTreeSet;
use std::time::{Duration, Instant, SystemTime};

/// What the managed node's state allows; `None` inside: an unmanaged node.
pub(super) struct Gate(Option<LifecycleState>);

/// The managed node's state: the machine, the bond while Active, the topics ignored so far.
pub(super) struct LifecycleState {
    machine: Lifecycle,
    name: String,
    period: f64,
    bond: Option<Bond>,
    /// Topics already reported as ignored (logged once each).
    ignored: RefCell<BTreeSet<&'static str>>,
}

/// A taken transition: its events, the farewell to send, why to stop the robot.
pub(super) struct Changed {
    pub edge: Edge,
    pub steps: [Step; 2],
    pub farewell: Option<Beat>,
    pub stop: Option<String>,
}

impl Gate {
    /// The gate for `params` (managed or not); `name`, the node's name, is the bond id.
    pub fn new(params: &NodeParams, name: &str) -> Gate {
        Gate(params.managed.then(|| LifecycleState {
            machine: Lifecycle::default(),
            name: name.to_string(),
            period: params.bond_heartbeat_period,
            bond: None,
            ignored: RefCell::new(BTreeSet::new()),
        }))
    }

    pub fn state(&mut self) -> Option<&mut LifecycleState> {
        self.0.as_mut()
    }

    /// May a step or a non-zero twist go out? Unmanaged: always; managed: while Active with
    /// its bond (if any) unbroken.
    pub fn drives(&self) -> bool {
        self.0.as_ref().is_none_or(LifecycleState::drives)
    }

    /// Is a FollowPath goal taken now? (As [`Gate::drives`].)
    pub fn accepts_goals(&self) -> bool {
        self.drives()
    }

    /// Is a message on `goal_pose` or `plan` used? Managed: only with
    /// `goal_topics_when_managed` and while driving; an ignored topic is logged once.
    pub fn goal_topic(&self, topic: &'static str, logic: &NodeLogic, log: &Logger) -> bool {
        let Some(s) = &self.0 else { return true };
        let why = if !logic.params().goal_topics_when_managed {
            "managed node: only FollowPath moves the robot (goal_topics_when_managed: false)"
        } else if !s.drives() {
            "managed node, not active: goals are not taken"
        } else {
            return true;
        };
        if s.ignored.borrow_mut().insert(topic) {
            log.info(&format!("ignoring `{topic}`: {why} (said once)"));
        }
        false
    }
}

impl LifecycleState {
    fn drives(&self) -> bool {
        self.machine.state() == Primary::Active && self.bond.as_ref().is_none_or(|b| !b.is_dead())
    }

    pub fn machine(&self) -> &Lifecycle {
        &self.machine
    }

    /// Takes a transition at `now` (s): Activate starts a bond (unless
    /// `bond_heartbeat_period` is 0), leaving Active breaks it and stops the robot.
    pub fn change(&mut self, id: u8, label: &str, now: f64) -> Result<Changed, Refused> {
        let (edge, steps) = self.machine.change(id, label)?;
        let mut farewell = None;
        let mut stop = None;
        match edge.id {
            transition::ACTIVATE if self.period > 0.0 => {
                self.bond = Some(Bond::start(&self.name, instance_id(), self.period, now));
                self.ignored.borrow_mut().clear();
            }
            transition::ACTIVATE => self.ignored.borrow_mut().clear(),
            transition::DEACTIVATE | transition::ACTIVE_SHUTDOWN => {
                farewell = self.bond.take().and_then(|mut b| b.break_bond());
                stop = Some(format!("lifecycle: {} (no longer active)", edge.label));
            }
            _ => {}
        }
        Ok(Changed {
            edge,
            steps,
            farewell,
            stop,
        })
    }

    /// The other side's Status heard at `now`.
    pub fn on_bond_status(&mut self, s: &lm::Status, now: f64) -> Option<Notice> {
        let b = self.bond.as_mut()?;
        b.on_status(&s.id, &s.instance_id, s.active, now)
    }

    /// The bond's timer at `now`: the heartbeat due and any notice.
    pub fn tick(&mut self, now: f64) -> (Option<Beat>, Option<Notice>) {
        self.bond.as_mut().map_or((None, None), |b| b.tick(now))
    }
}

/// A fresh instance id for a bond, in UUID form (bondcpp uses a random UUID).
fn instance_id() -> String {
    use std::hash::{BuildHasher, Hasher};
    let word = || {
        let mut h = std::collections::hash_map::RandomState::new().build_hasher();
        h.write_u128(
            SystemTime::now()
                .duration_since(SystemTime::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos()),
        );
        h.write_u32(std::process::id());
        h.finish()
    };
    let v = (u128::from(word()) << 64) | u128::from(word());
    let x = format!("{v:032x}");
    format!(
        "{}-{}-{}-{}-{}",
        &x[..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..]
    )
}

/// The stopped step and zero twist sent when the node stops driving (deactivated, bond
/// broken), with `reason`.
pub(super) fn stop_output(logic: &NodeLogic, reason: &str, now: f64) -> Output {
    let mut out = logic.shutdown_output(now);
    out.step.reason = reason.to_string();
    out.twist = Twist::default();
    out
}

/// A request or event of the managed node, as read.
pub(super) enum LifecycleCall {
    Change(Incoming<lm::ChangeStateRequest>),
    Get(Incoming<lm::EmptyRequest>),
    States(Incoming<lm::EmptyRequest>),
    Transitions(Incoming<lm::EmptyRequest>),
    Bond(Result<lm::Status, String>),
    Tick,
}

/// The managed node's DDS endpoints.
pub(super) struct LifecycleIo {
    change: DualServer<lm::ChangeStateRequest, lm::ChangeStateResponse>,
    get: DualServer<lm::EmptyRequest, lm::GetStateResponse>,
    states: DualServer<lm::EmptyRequest, lm::GetAvailableStatesResponse>,
    transitions: DualServer<lm::EmptyRequest, lm::GetAvailableTransitionsResponse>,
    events: Publisher<lm::TransitionEvent>,
    bond_out: Publisher<lm::Status>,
    bond_in: Subscription<lm::Status>,
    /// The bond's timer period.
    timer: Duration,
    epoch: Instant,
}

impl LifecycleIo {
    /// The endpoints when `params.managed`, else None.
    pub fn new(
        ctx: &Context,
        node: &mut Node,
        names: &Names,
        mappings: Mappings,
        params: &NodeParams,
    ) -> Result<Option<LifecycleIo>, NodeError> {
        if !params.managed {
            return Ok(None);
        }
        let qos: QosPolicies = (&reliable(10)).into();
        let host = ServiceHost::new(ctx.domain_participant(), &qos)?;
        macro_rules! server {
            ($name:literal, $ty:literal) => {
                DualServer::new(
                    &host,
                    &names.resolve($name)?,
                    "lifecycle_msgs",
                    $ty,
                    &qos,
                    mappings,
                )?
            };
        }
        let period = params.bond_heartbeat_period;
        Ok(Some(LifecycleIo {
            change: server!("~/change_state", "ChangeState"),
            get: server!("~/get_state", "GetState"),
            states: server!("~/get_available_states", "GetAvailableStates"),
            transitions: server!("~/get_available_transitions", "GetAvailableTransitions"),
            events: advertise(node, names, "~/transition_event", reliable(10))?,
            // bondcpp: publisher keep-last 5, subscription depth 100, both reliable, volatile.
            bond_out: advertise(node, names, "bond", reliable(5))?,
            bond_in: subscribe(node, names, "bond", reliable(100))?,
            timer: Duration::from_secs_f64(if period > 0.0 { period.min(1.0) } else { 1.0 }),
            epoch: Instant::now(),
        }))
    }

    /// The services' request readers' and reply writers' GUIDs (`ros_discovery_info`).
    pub fn guids(&self) -> (Vec<GUID>, Vec<GUID>) {
        [
            self.change.guids(),
            self.get.guids(),
            self.states.guids(),
            self.transitions.guids(),
        ]
        .into_iter()
        .unzip()
    }

    /// Seconds since start (the bond's clock: wall time, as bondcpp's timers).
    pub fn now(&self) -> f64 {
        self.epoch.elapsed().as_secs_f64()
    }

    /// Every request, bond status and bond timer tick as one stream.
    pub fn calls(&self) -> SelectAll<LocalBoxStream<'_, LifecycleCall>> {
        let bond = self
            .bond_in
            .async_stream()
            .map(|r| LifecycleCall::Bond(r.map(|(m, _)| m).map_err(|e| e.to_string())));
        let tick = smol::Timer::interval(self.timer).map(|_| LifecycleCall::Tick);
        futures::stream::select_all([
            self.change
                .requests()
                .map(LifecycleCall::Change)
                .boxed_local(),
            self.get.requests().map(LifecycleCall::Get).boxed_local(),
            self.states
                .requests()
                .map(LifecycleCall::States)
                .boxed_local(),
            self.transitions
                .requests()
                .map(LifecycleCall::Transitions)
                .boxed_local(),
            bond.boxed_local(),
            tick.boxed_local(),
        ])
    }

    /// Answers one call; returns why the robot must stop now, if it must.
    pub fn answer(
        &self,
        call: LifecycleCall,
        st: &mut LifecycleState,
        log: &Logger,
    ) -> Option<String> {
        use super::services::{bad_request, reply};
        match call {
            LifecycleCall::Change(r) => {
                let (req, to) = bad_request("change_state", r, log)?;
                let (success, stop) = self.change_state(&req.transition, st, log);
                reply(&self.change, &to, lm::ChangeStateResponse { success }, log);
                return stop;
            }
            LifecycleCall::Get(r) => {
                let (_, to) = bad_request("get_state", r, log)?;
                let current_state = state_msg(st.machine().state().id());
                reply(&self.get, &to, lm::GetStateResponse { current_state }, log);
            }
            LifecycleCall::States(r) => {
                let (_, to) = bad_request("get_available_states", r, log)?;
                let available_states = ALL_STATES.iter().map(|s| state_msg(*s)).collect();
                reply(
                    &self.states,
                    &to,
                    lm::GetAvailableStatesResponse { available_states },
                    log,
                );
            }
            LifecycleCall::Transitions(r) => {
                let (_, to) = bad_request("get_available_transitions", r, log)?;
                let available_transitions =
                    st.machine().available().iter().map(description).collect();
                let resp = lm::GetAvailableTransitionsResponse {
                    available_transitions,
                };
                reply(&self.transitions, &to, resp, log);
            }
            LifecycleCall::Bond(Ok(s)) => {
                return self.notice(st.on_bond_status(&s, self.now()), log);
            }
            LifecycleCall::Bond(Err(e)) => log.warn(&format!("unreadable message on `bond`: {e}")),
            LifecycleCall::Tick => {
                let (beat, notice) = st.tick(self.now());
                if let Some(b) = beat {
                    self.send(&b, 1, log);
                }
                return self.notice(notice, log);
            }
        }
        None
    }

    /// A ChangeState request: taken (events published, bond started or ended) or refused
    /// with the reason logged. Returns (success, why to stop the robot).
    fn change_state(
        &self,
        t: &lm::Transition,
        st: &mut LifecycleState,
        log: &Logger,
    ) -> (bool, Option<String>) {
        match st.change(t.id, &t.label, self.now()) {
            Ok(c) => {
                for s in &c.steps {
                    self.publish_event(s, log);
                }
                if let Some(f) = &c.farewell {
                    // Three times: the farewell must reach the manager, which may be slow.
                    self.send(f, 3, log);
                }
                log.info(&format!(
                    "lifecycle: {} ({}): {} -> {}",
                    c.edge.label,
                    c.edge.id,
                    c.edge.from.id().1,
                    c.edge.to.id().1
                ));
                (true, c.stop)
            }
            Err(e) => {
                log.warn(&format!(
                    "~/change_state refused: {e}; the state is unchanged"
                ));
                (false, None)
            }
        }
    }

    fn notice(&self, n: Option<Notice>, log: &Logger) -> Option<String> {
        match n? {
            Notice::Broken(why) => {
                let why =
                    format!("bond with the lifecycle manager broken: {why}; stopping the robot");
                log.error(&why);
                Some(why)
            }
            Notice::NeverHeard(why) => {
                log.warn(&why);
                None
            }
        }
    }

    fn send(&self, b: &Beat, times: usize, log: &Logger) {
        let msg = lm::Status {
            header: Header {
                stamp: Time::from_secs_f64(unix_secs()),
                frame_id: String::new(),
            },
            id: b.id.clone(),
            instance_id: b.instance_id.clone(),
            active: b.active,
            heartbeat_timeout: b.heartbeat_timeout,
            heartbeat_period: b.heartbeat_period,
        };
        for _ in 0..times {
            if let Err(e) = self.bond_out.publish(msg.clone()) {
                log.warn(&format!("cannot publish on `bond`: {e}"));
            }
        }
    }

    fn publish_event(&self, s: &Step, log: &Logger) {
        let ev = lm::TransitionEvent {
            timestamp: (unix_secs() * 1e9) as u64,
            transition: lm::Transition {
                id: s.transition.0,
                label: s.transition.1.into(),
            },
            start_state: state_msg(s.start),
            goal_state: state_msg(s.goal),
        };
        if let Err(e) = self.events.publish(ev) {
            log.warn(&format!("cannot publish ~/transition_event: {e}"));
        }
    }
}

fn unix_secs() -> f64 {
    SystemTime::now()
        .duration_since(SystemTime::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

fn state_msg((id, label): StateId) -> lm::State {
    lm::State {
        id,
        label: label.into(),
    }
}

fn description(e: &Edge) -> lm::TransitionDescription {
    lm::TransitionDescription {
        transition: lm::Transition {
            id: e.id,
            label: e.label.into(),
        },
        start_state: state_msg(e.from.id()),
        goal_state: state_msg(e.via),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::node::lifecycle::transition as t;

    fn managed() -> Gate {
        let p = NodeParams {
            managed: true,
            ..Default::default()
        };
        Gate::new(&p, "reflex_nav")
    }

    #[test]
    fn an_unmanaged_node_always_drives() {
        let g = Gate::new(&NodeParams::default(), "reflex_nav");
        assert!(g.drives() && g.accepts_goals());
    }

    #[test]
    fn a_managed_node_drives_only_while_active() {
        let mut g = managed();
        assert!(!g.drives());
        let s = g.state().unwrap();
        assert!(s.change(t::CONFIGURE, "", 0.0).unwrap().stop.is_none());
        assert!(!g.drives() && !g.accepts_goals());
        g.state().unwrap().change(t::ACTIVATE, "", 0.0).unwrap();
        assert!(g.drives() && g.accepts_goals());
        let c = g.state().unwrap().change(t::DEACTIVATE, "", 1.0).unwrap();
        assert!(c.stop.is_some());
        assert!(matches!(c.farewell, Some(Beat { active: false, .. })));
        assert!(!g.drives());
    }

    #[test]
    fn a_broken_bond_stops_driving_until_the_next_activation() {
        let mut g = managed();
        let s = g.state().unwrap();
        s.change(t::CONFIGURE, "", 0.0).unwrap();
        s.change(t::ACTIVATE, "", 0.0).unwrap();
        let status = |active| lm::Status {
            id: "reflex_nav".into(),
            instance_id: "manager".into(),
            active,
            ..Default::default()
        };
        assert_eq!(s.on_bond_status(&status(true), 0.5), None);
        let (_, n) = s.tick(10.0);
        assert!(matches!(n, Some(Notice::Broken(_))));
        assert!(!g.drives());
        let s = g.state().unwrap();
        s.change(t::DEACTIVATE, "", 11.0).unwrap();
        s.change(t::ACTIVATE, "", 12.0).unwrap();
        assert!(g.drives());
    }

    #[test]
    fn no_bond_with_a_zero_heartbeat_period() {
        let p = NodeParams {
            managed: true,
            bond_heartbeat_period: 0.0,
            ..Default::default()
        };
        let mut g = Gate::new(&p, "reflex_nav");
        let s = g.state().unwrap();
        s.change(t::CONFIGURE, "", 0.0).unwrap();
        s.change(t::ACTIVATE, "", 0.0).unwrap();
        assert_eq!(s.tick(100.0), (None, None));
        assert!(g.drives());
    }

    #[test]
    fn instance_ids_look_like_uuids_and_differ() {
        let (a, b) = (instance_id(), instance_id());
        assert_eq!(a.len(), 36);
        assert_eq!(a.matches('-').count(), 4);
        assert_ne!(a, b);
    }
}
