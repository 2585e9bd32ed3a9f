"""Cyclone DDS peer standing in for nav2_lifecycle_manager against a managed reflex-nav node
(`managed:=true`), in the rmw_cyclonedds mapping, with the robot of action_peer.py (it
integrates the node's cmd_vel and publishes its pose and obstacles).

Scenario `manager`: get_state and the available states and transitions; goal_pose while
Unconfigured; a transition that may not start and one that does not exist; configure; a
FollowPath goal and goal_pose while Inactive; activate and bond (heartbeats every 0.1 s with
its own instance id, as nav2_lifecycle_manager's bondcpp side); goal_pose while Active; a
FollowPath goal, deactivated while it runs; activate again, a goal, then the manager's side
of the bond goes silent; deactivate, cleanup, shutdown. Records what the node sent (twists,
steps, transition events, bond statuses) and prints one JSON object; the Rust test
(tests/lifecycle.rs) decides what is right.
"""

import json
import math
import sys
import time
import uuid

from cyclonedds.core import Policy, Qos
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

from action_peer import Peer, fail, pose, stamp
from ros_msgs import Header, PoseStamped, StepCommand, RELIABLE
from ros_lifecycle_msgs import (
    BondStatus, ChangeStateRequest, ChangeStateResponse, GetAvailableStatesRequest,
    GetAvailableStatesResponse, GetAvailableTransitionsRequest, GetAvailableTransitionsResponse,
    GetStateRequest, GetStateResponse, Transition, TransitionEvent,
)

TIMEOUT = 30.0
HEARTBEAT_PERIOD = 0.1
# bondcpp: publisher keep-last 5, subscription depth 100, reliable, volatile.
BOND_PUB = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)), Policy.Durability.Volatile, Policy.History.KeepLast(5))
BOND_SUB = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)), Policy.Durability.Volatile, Policy.History.KeepLast(100))
SERVICES = [
    ("change_state", ChangeStateRequest, ChangeStateResponse),
    ("get_state", GetStateRequest, GetStateResponse),
    ("get_available_states", GetAvailableStatesRequest, GetAvailableStatesResponse),
    ("get_available_transitions", GetAvailableTransitionsRequest, GetAvailableTransitionsResponse),
]


class Manager(Peer):
    def __init__(self, node="reflex_nav"):
        super().__init__()
        base = "/" + node + "/"
        self.lc = {}
        for name, req, resp in SERVICES:
            w = DataWriter(self.dp, Topic(self.dp, "rq" + base + name + "Request", req), qos=RELIABLE)
            r = DataReader(self.dp, Topic(self.dp, "rr" + base + name + "Reply", resp), qos=RELIABLE)
            self.lc[name] = (w, r)
        self.events_r = DataReader(self.dp, Topic(self.dp, "rt" + base + "transition_event", TransitionEvent), qos=RELIABLE)
        bond = Topic(self.dp, "rt/bond", BondStatus)
        self.bond_w = DataWriter(self.dp, bond, qos=BOND_PUB)
        self.bond_r = DataReader(self.dp, bond, qos=BOND_SUB)
        self.step_r = DataReader(self.dp, Topic(self.dp, "rt/step", StepCommand), qos=RELIABLE)
        self.goal_w = DataWriter(self.dp, Topic(self.dp, "rt/goal_pose", PoseStamped), qos=RELIABLE)
        self.node = node
        self.instance = str(uuid.uuid4())
        self.beating = False
        self.last_beat = 0.0
        self.heard, self.events, self.steps = [], [], []
        self.wait_for_endpoints()

    def wait_for_endpoints(self):
        end = time.monotonic() + TIMEOUT
        while time.monotonic() < end:
            ok = all(len(w.get_matched_subscriptions()) > 0 and len(r.get_matched_publications()) > 0
                     for (w, r) in self.lc.values())
            ok = ok and len(self.events_r.get_matched_publications()) > 0
            ok = ok and len(self.bond_w.get_matched_subscriptions()) > 0
            ok = ok and len(self.bond_r.get_matched_publications()) > 0
            ok = ok and len(self.step_r.get_matched_publications()) > 0
            ok = ok and len(self.goal_w.get_matched_subscriptions()) > 0
            if ok:
                return
            time.sleep(0.05)
        fail("discovery of the node's lifecycle services, transition_event, bond, step, goal_pose")

    def tick(self):
        super().tick()
        now = time.monotonic()
        for s in self.step_r.take(N=50):
            if isinstance(s, StepCommand):
                self.steps.append((now, int(s.mode), s.reason))
        for e in self.events_r.take(N=50):
            if isinstance(e, TransitionEvent):
                self.events.append([int(e.transition.id), e.transition.label, int(e.start_state.id),
                                    int(e.goal_state.id), int(e.timestamp) > 0])
        for b in self.bond_r.take(N=100):
            if isinstance(b, BondStatus) and b.instance_id != self.instance:
                self.heard.append((now, b.id, b.instance_id, bool(b.active),
                                   float(b.heartbeat_timeout), float(b.heartbeat_period)))
        if self.beating and now - self.last_beat >= HEARTBEAT_PERIOD:
            self.last_beat = now
            self.bond_w.write(BondStatus(header=Header(stamp=stamp()), id=self.node, instance_id=self.instance,
                                         active=True, heartbeat_timeout=4.0, heartbeat_period=HEARTBEAT_PERIOD))

    def lc_call(self, name, req):
        """One request with the rmw_cyclonedds header, never re-sent (a transition must
        not be asked twice); the robot runs meanwhile."""
        w, r = self.lc[name]
        self.seq += 1
        req.client, req.seq = self.client_id, self.seq
        w.write(req)
        end = time.monotonic() + TIMEOUT
        while time.monotonic() < end:
            for resp in r.take(N=10):
                if resp.client == self.client_id and resp.seq == req.seq:
                    return resp
            self.tick()
        fail(f"no reply to {name}")

    def change(self, tid, label=""):
        return bool(self.lc_call("change_state", ChangeStateRequest(transition=Transition(id=tid, label=label))).success)

    def state(self):
        s = self.lc_call("get_state", GetStateRequest()).current_state
        return [int(s.id), s.label]

    def transitions(self):
        resp = self.lc_call("get_available_transitions", GetAvailableTransitionsRequest())
        return [[int(t.transition.id), t.transition.label, int(t.start_state.id), int(t.goal_state.id)]
                for t in resp.available_transitions]

    def available_states(self):
        resp = self.lc_call("get_available_states", GetAvailableStatesRequest())
        return [[int(s.id), s.label] for s in resp.available_states]

    def motion_since(self, t0):
        """What went out since t0: twists that move, all twists, steps."""
        twists = [(t, vx, vy) for (t, vx, vy) in self.twists if t >= t0]
        moving = [tw for tw in twists if math.hypot(tw[1], tw[2]) > 1e-9]
        steps = [s for s in self.steps if s[0] >= t0]
        return {"moving_twists": len(moving), "twists": len(twists), "steps": len(steps),
                "step_reasons": sorted({s[2] for s in steps})}

    def stop_since(self, t0):
        """The first zero twist taken since t0 and what moved after it (twists sent before
        the stop may still be taken after t0)."""
        twists = [(t, vx, vy) for (t, vx, vy) in self.twists if t >= t0]
        zero = next((i for i, tw in enumerate(twists) if tw[1] == 0.0 and tw[2] == 0.0), None)
        after = twists[zero + 1:] if zero is not None else []
        return {"zero_twist": zero is not None,
                "moving_after_zero": len([tw for tw in after if math.hypot(tw[1], tw[2]) > 1e-9]),
                "step_reasons": sorted({s[2] for s in self.steps if s[0] >= t0})}

    def heard_since(self, t0):
        h = [x for x in self.heard if x[0] >= t0]
        gaps = [b[0] - a[0] for (a, b) in zip(h, h[1:]) if a[3] and b[3]]
        return {"count": len(h), "ids": sorted({x[1] for x in h}), "instances": sorted({x[2] for x in h}),
                "active": sorted({x[3] for x in h}), "timeouts": sorted({x[4] for x in h}),
                "periods": sorted({round(x[5], 3) for x in h}),
                "mean_gap": (sum(gaps) / len(gaps)) if gaps else None}


def scenario_manager():
    m = Manager()
    out = {}
    m.run_for(0.5)
    out["initial"] = m.state()
    out["available_states"] = m.available_states()
    out["unconfigured_transitions"] = m.transitions()
    t0 = time.monotonic()
    m.goal_w.write(pose(7.0, 7.0))
    m.run_for(1.5)
    out["unconfigured_goal_pose"] = m.motion_since(t0)
    out["activate_from_unconfigured"] = m.change(3)
    out["after_refused"] = m.state()
    out["nonexistent_42"] = m.change(42)
    out["after_42"] = m.state()
    out["configure"] = m.change(1)
    out["after_configure"] = m.state()
    out["inactive_transitions"] = m.transitions()
    t0 = time.monotonic()
    _, out["goal_while_inactive_accepted"] = m.send_goal([(3.5, 3.5), (5.5, 5.0)])
    m.goal_w.write(pose(7.0, 7.0))
    m.run_for(1.5)
    out["inactive_motion"] = m.motion_since(t0)
    out["activate"] = m.change(3)
    out["after_activate"] = m.state()
    t_active = time.monotonic()
    m.beating = True
    m.goal_w.write(pose(7.0, 7.0))
    m.run_for(2.0)
    out["active_goal_pose"] = m.motion_since(t_active)
    out["bond_while_active"] = m.heard_since(t_active)
    t0 = time.monotonic()
    gid, out["goal_accepted"] = m.send_goal([(3.5, 3.5), (5.5, 5.0)])
    m.run_for(1.5)
    out["follow_path_motion"] = m.motion_since(t0)
    t_deact = time.monotonic()
    out["deactivate"] = m.change(4)
    out["after_deactivate"] = m.state()
    out["deactivated_goal"] = m.result(gid)
    m.beating = False
    m.run_for(0.3)
    out["on_deactivate"] = m.stop_since(t_deact)
    out["farewell"] = [x[3] for x in m.heard if x[0] >= t_deact]
    t0 = time.monotonic()
    m.run_for(1.5)
    out["after_deactivate_motion"] = m.motion_since(t0)
    out["reactivate"] = m.change(3)
    t_re = time.monotonic()
    m.beating = True
    m.run_for(1.0)
    out["bond_after_reactivate"] = m.heard_since(t_re)
    t0 = time.monotonic()
    gid2, out["second_goal_accepted"] = m.send_goal([(3.5, 3.5), (5.5, 5.0)])
    m.run_for(1.0)
    out["second_goal_motion"] = m.motion_since(t0)
    m.beating = False
    t_silent = m.last_beat
    out["silence_goal"] = m.result(gid2, timeout=20)
    out["silence_to_end_s"] = time.monotonic() - t_silent
    t_broken = time.monotonic()
    m.run_for(0.3)
    out["on_bond_broken"] = m.stop_since(t_silent + 3.0)
    t0 = time.monotonic()
    m.run_for(1.0)
    out["after_bond_broken_motion"] = m.motion_since(t0)
    _, out["goal_after_bond_broken_accepted"] = m.send_goal([(3.5, 3.5)])
    out["state_after_bond_broken"] = m.state()
    out["heartbeats_after_broken"] = len([x for x in m.heard if x[0] >= t_broken + 0.2 and x[3]])
    out["down"] = [m.change(4), m.state(), m.change(2), m.state(), m.change(5), m.state()]
    out["finalized_transitions"] = m.transitions()
    m.run_for(0.3)
    out["events"] = m.events
    return out



def scenario_farewell():
    """Node run with goal_topics_when_managed:=true: goal_pose drives it while Active; then
    the manager's side says `active: false` and the robot must stop."""
    m = Manager()
    out = {"configure": m.change(1), "activate": m.change(3)}
    m.beating = True
    m.run_for(0.5)
    t0 = time.monotonic()
    m.goal_w.write(pose(5.5, 5.0))
    m.run_for(1.5)
    out["goal_pose_motion"] = m.motion_since(t0)
    m.beating = False
    t_bye = time.monotonic()
    m.bond_w.write(BondStatus(header=Header(stamp=stamp()), id=m.node, instance_id=m.instance,
                              active=False, heartbeat_timeout=4.0, heartbeat_period=HEARTBEAT_PERIOD))
    m.run_for(0.5)
    out["on_farewell"] = m.stop_since(t_bye)
    t0 = time.monotonic()
    m.goal_w.write(pose(7.0, 7.0))
    m.run_for(1.0)
    out["after_farewell_motion"] = m.motion_since(t0)
    out["state"] = m.state()
    return out

if __name__ == "__main__":
    print(json.dumps(globals()["scenario_" + sys.argv[1]]()))
