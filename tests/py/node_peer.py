"""Cyclone DDS peer for `reflex-nav node` tests: a stand-in for rclpy tools.

Speaks ROS 2 wire names (rt/, rq/, rr/, pkg::msg::dds_::Type_) with plain Cyclone DDS types
and, for services, the rmw_cyclonedds request header (client id, sequence number). Each
scenario prints one JSON object on stdout; the Rust test decides what is right.

usage: node_peer.py SCENARIO [--ns /ns] [--node name] [--cmd-vel topic] [--model PATH] ...
"""

import argparse
import json
import math
import os
import random
import sys
import time

from cyclonedds.core import Qos, Policy
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

from ros_msgs import (
    Time,
    Header,
    Point,
    Quaternion,
    Pose,
    PoseStamped,
    Twist,
    TwistStamped,
    PoseWithCovariance,
    Odometry,
    Path,
    CircleObstacle,
    CircleObstacleArray,
    StepCommand,
    LearningEvent,
    Log,
    ParticipantEntitiesInfo,
    TruncatedPose,
    SetBoolRequest,
    SetBoolResponse,
    TriggerRequest,
    TriggerResponse,
    ParameterValue,
    Parameter,
    ParameterEvent,
    GetParametersRequest,
    GetParametersResponse,
    SetParametersRequest,
    SetParametersResponse,
    ListParametersRequest,
    ListParametersResponse,
    DescribeParametersRequest,
    DescribeParametersResponse,
    RELIABLE,
    LATCHED,
)

TIMEOUT = 30.0




def join(ns, name):
    if name.startswith("/"):
        return name
    return (ns.rstrip("/") + "/" + name) if ns != "/" else "/" + name


def wait_until(pred, what, timeout=TIMEOUT):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if pred():
            return
        time.sleep(0.02)
    raise SystemExit(json.dumps({"error": f"timeout waiting for {what}"}))


class Peer:
    def __init__(self, args):
        self.args = args
        self.dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
        self.ns = args.ns
        self.node_fq = join(args.ns, args.node)
        self.client_id = random.getrandbits(63) | 1
        self.seq = 0
        self._topics = {}

    def topic(self, dds_name, cls):
        key = (dds_name, cls.__name__)
        if key not in self._topics:
            self._topics[key] = Topic(self.dp, dds_name, cls)
        return self._topics[key]

    def writer(self, ros_name, cls, qos):
        w = DataWriter(self.dp, self.topic("rt" + join(self.ns, ros_name), cls), qos=qos)
        wait_until(lambda: len(w.get_matched_subscriptions()) > 0, f"a reader of {ros_name}")
        return w

    def reader(self, ros_name, cls, qos=RELIABLE):
        r = DataReader(self.dp, self.topic("rt" + join(self.ns, ros_name), cls), qos=qos)
        wait_until(lambda: len(r.get_matched_publications()) > 0, f"a writer of {ros_name}")
        return r

    def service(self, name, req_cls, resp_cls):
        full = self.node_fq + "/" + name
        w = DataWriter(self.dp, self.topic("rq" + full + "Request", req_cls), qos=RELIABLE)
        r = DataReader(self.dp, self.topic("rr" + full + "Reply", resp_cls), qos=RELIABLE)
        wait_until(lambda: len(w.get_matched_subscriptions()) > 0 and len(r.get_matched_publications()) > 0,
                   f"service {full}")
        return (w, r)

    def call(self, svc, req):
        w, r = svc
        self.seq += 1
        req.client = self.client_id
        req.seq = self.seq
        w.write(req)
        end = time.monotonic() + TIMEOUT
        resend = time.monotonic() + 2.0
        while time.monotonic() < end:
            for resp in r.take(N=10):
                if resp.client == self.client_id and resp.seq == self.seq:
                    return resp
            if time.monotonic() > resend:
                # The node's side of discovery may not have matched our request writer
                # when we first wrote (volatile: lost). Write the same request again.
                w.write(req)
                resend = time.monotonic() + 2.0
            time.sleep(0.01)
        raise SystemExit(json.dumps({"error": f"no reply to {type(req).__name__}"}))


def stamp():
    t = time.time()
    return Time(sec=int(t), nanosec=int((t - int(t)) * 1e9))


def pose_msg(x, y, yaw=0.0, frame="map"):
    return PoseStamped(header=Header(stamp=stamp(), frame_id=frame),
                       pose=Pose(position=Point(x=x, y=y), orientation=Quaternion(z=math.sin(yaw / 2), w=math.cos(yaw / 2))))


PAPER_OBSTACLES = [(3.0, 6.0, 0.75), (6.0, 6.0, 0.75), (6.0, 3.0, 0.75)]


def obstacles_msg(obstacles, frame="map"):
    return CircleObstacleArray(header=Header(stamp=stamp(), frame_id=frame),
                               obstacles=[CircleObstacle(center=Point(x=x, y=y), radius=r) for (x, y, r) in obstacles])


def step_json(s):
    return {"mode": int(s.mode), "reason": s.reason, "target": [s.target.x, s.target.y],
            "displacement": [s.displacement.x, s.displacement.y], "signals": list(s.signals),
            "output": list(s.output), "subgoal": [s.subgoal.x, s.subgoal.y],
            "subgoal_index": int(s.subgoal_index), "subgoal_count": int(s.subgoal_count),
            "reinforcement": s.reinforcement, "frame": s.header.frame_id}


def twist_json(t):
    if isinstance(t, TwistStamped):
        t = t.twist
    return [t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z]


def prime(goal_w, obst_w, pose_w, steps, obstacles, goal=(8.0, 8.0), blocked_ok=False):
    """Sends goal and obstacles until the node answers a pose with a real step (with
    blocked_ok, also a step the safety shield blocked: the node had all its inputs).

    Volatile topics lose what is written before both sides have matched, and the writer's
    side may match first; so the first goal or obstacles can be lost (ROS2-WIRE.md)."""
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end:
        obst_w.write(obstacles_msg(obstacles))
        goal_w.write(pose_msg(*goal))
        time.sleep(0.1)
        pose_w.write(pose_msg(3.0, 3.0))
        until = time.monotonic() + 0.5
        while time.monotonic() < until:
            got = [s for s in steps.take(N=50) if isinstance(s, StepCommand)]
            if any(s.mode != 2 or (blocked_ok and "blocked:" in s.reason) for s in got):
                time.sleep(0.1)
                steps.take(N=100)
                return
            time.sleep(0.01)
    raise SystemExit(json.dumps({"error": "the node never stepped for goal, obstacles and pose"}))


class Robot:
    """Publishes poses; follows the node's steps (a perfect robot: next pose = step target)."""

    def __init__(self, peer, cmd_vel="cmd_vel"):
        self.peer = peer
        self.stamped = getattr(peer.args, "stamped", False)
        self.odom = getattr(peer.args, "odom", False)
        self.steps = peer.reader("step", StepCommand)
        self.twists = peer.reader(cmd_vel, TwistStamped if self.stamped else Twist)
        self.goal_w = peer.writer("goal_pose", PoseStamped, RELIABLE)
        if self.odom:
            self.odom_w = peer.writer("odom", Odometry, RELIABLE)
        else:
            self.pose_w = peer.writer("pose", PoseStamped, RELIABLE)
        self.obst_w = peer.writer("obstacles", CircleObstacleArray, RELIABLE)
        self.twist_frames = []

    def prime(self, obstacles=PAPER_OBSTACLES, goal=(8.0, 8.0)):
        class OdomAsPose:
            def __init__(self, robot):
                self.robot = robot

            def write(self, pose):
                self.robot.odom_w.write(Odometry(header=pose.header, pose=PoseWithCovariance(pose=pose.pose)))

        prime(self.goal_w, self.obst_w, OdomAsPose(self) if self.odom else self.pose_w, self.steps, obstacles, goal)
        self.twists.take(N=100)

    def exchange(self, pose, want=lambda s: True):
        """Sends a pose (or the same as Odometry); returns the first step (and its twist)
        that answers it."""
        if self.odom:
            self.odom_w.write(Odometry(header=pose.header, child_frame_id="base_link",
                                       pose=PoseWithCovariance(pose=pose.pose)))
        else:
            self.pose_w.write(pose)
        end = time.monotonic() + TIMEOUT
        while time.monotonic() < end:
            for s in self.steps.take(N=20):
                if want(s):
                    # The twist of this step: the last one published with it (cmd_vel
                    # and step are separate writers, so it may arrive just after).
                    moving = s.mode in (0, 1, 4)
                    tw = None
                    end2 = time.monotonic() + TIMEOUT
                    while time.monotonic() < end2:
                        got = self.twists.take(N=50)
                        if got:
                            tw = got[-1]
                        if tw is not None and (not moving or any(twist_json(tw))):
                            if isinstance(tw, TwistStamped):
                                self.twist_frames.append(tw.header.frame_id)
                            break
                        time.sleep(0.002)
                    return s, tw
            time.sleep(0.002)
        raise SystemExit(json.dumps({"error": "no step for a pose"}))

    def drive(self, start, n, mode=None, period=0.06):
        out = []
        x, y = start
        for _ in range(n):
            sent = [x, y]
            s, tw = self.exchange(pose_msg(x, y), lambda s, sent=sent: s.mode != 2 or "pose" not in s.reason)
            rec = step_json(s)
            rec["sent"] = sent
            rec["twist"] = twist_json(tw) if tw else None
            out.append(rec)
            if s.mode in (0, 1, 4):
                x, y = s.target.x, s.target.y
            time.sleep(period)
        return out


def scenario_drive(peer):
    robot = Robot(peer, peer.args.cmd_vel)
    robot.prime()
    steps = robot.drive((3.0, 3.0), peer.args.steps)
    # A plan: its first waypoint becomes the subgoal.
    plan_w = peer.writer("plan", Path, RELIABLE)
    end = time.monotonic() + TIMEOUT
    while True:
        plan_w.write(Path(header=Header(stamp=stamp(), frame_id="map"),
                          poses=[pose_msg(2.0, 8.0), pose_msg(8.0, 8.0)]))
        time.sleep(0.2)
        s, _ = robot.exchange(pose_msg(3.0, 3.0))
        if s.subgoal_count == 2 or time.monotonic() > end:
            break
    time.sleep(0.1)
    robot.steps.take(N=100)
    plan_steps = robot.drive((3.0, 3.0), 2)
    return {"steps": steps, "plan_steps": plan_steps, "twist_frames": robot.twist_frames}


def scenario_to_goal(peer):
    """Drives the robot from (3, 3) until the node says the goal (8, 8) is reached (at most
    --steps steps); the stamps of the poses sent are returned with each step."""
    robot = Robot(peer, peer.args.cmd_vel)
    robot.prime()
    out = []
    x, y = 3.0, 3.0
    for _ in range(peer.args.steps):
        pose = pose_msg(x, y)
        s, _ = robot.exchange(pose, lambda s: s.mode != 2 or "pose" not in s.reason)
        rec = step_json(s)
        rec["stamp"] = [pose.header.stamp.sec, pose.header.stamp.nanosec]
        out.append(rec)
        if s.mode == 3:
            break
        if s.mode in (0, 1, 4):
            x, y = s.target.x, s.target.y
        time.sleep(0.06)
    return {"steps": out, "reached": bool(out) and out[-1]["mode"] == 3}


def scenario_intrude(peer):
    """An outsider on the node's domain: without waiting for any match, publishes goal
    (8, 8), obstacles and pose (3, 3) every 0.1 s for --duration s while listening for
    steps and for every endpoint discovery tells it about. Reports what it saw."""
    from cyclonedds.builtin import BuiltinDataReader, BuiltinTopicDcpsParticipant, BuiltinTopicDcpsPublication, BuiltinTopicDcpsSubscription

    dp = peer.dp
    pubs = BuiltinDataReader(dp, BuiltinTopicDcpsPublication)
    subs = BuiltinDataReader(dp, BuiltinTopicDcpsSubscription)
    parts = BuiltinDataReader(dp, BuiltinTopicDcpsParticipant)
    goal_w = DataWriter(dp, peer.topic("rt" + join(peer.ns, "goal_pose"), PoseStamped), qos=RELIABLE)
    pose_w = DataWriter(dp, peer.topic("rt" + join(peer.ns, "pose"), PoseStamped), qos=RELIABLE)
    obst_w = DataWriter(dp, peer.topic("rt" + join(peer.ns, "obstacles"), CircleObstacleArray), qos=RELIABLE)
    steps = DataReader(dp, peer.topic("rt" + join(peer.ns, "step"), StepCommand), qos=RELIABLE)
    own = {str(dp.guid)}
    topics, participants, got = set(), set(), []
    end = time.monotonic() + peer.args.duration
    while time.monotonic() < end:
        obst_w.write(obstacles_msg(PAPER_OBSTACLES))
        goal_w.write(pose_msg(8.0, 8.0))
        pose_w.write(pose_msg(3.0, 3.0))
        for r in (pubs, subs):
            for e in r.take(N=100):
                if str(e.participant_key) not in own:
                    topics.add(e.topic_name)
        for p in parts.take(N=100):
            participants.add(str(p.key))
        got += [step_json(x) for x in steps.take(N=100) if isinstance(x, StepCommand)]
        time.sleep(0.1)
    return {"steps": got, "moving_steps": sum(1 for s in got if s["mode"] in (0, 1, 4)),
            "topics_seen": sorted(topics), "participants_seen": len(participants - own),
            "goal_readers_matched": len(goal_w.get_matched_subscriptions()),
            "step_writers_matched": len(steps.get_matched_publications())}


def scenario_services(peer):
    robot = Robot(peer, peer.args.cmd_vel)
    events = DataReader(peer.dp, peer.topic("rt" + peer.node_fq + "/learning_events", LearningEvent), qos=RELIABLE)
    wait_until(lambda: len(events.get_matched_publications()) > 0, "a writer of learning_events")
    set_learning = peer.service("set_learning", SetBoolRequest, SetBoolResponse)
    save_model = peer.service("save_model", TriggerRequest, TriggerResponse)
    robot.prime()
    before = robot.drive((3.0, 3.0), 2)
    on = peer.call(set_learning, SetBoolRequest(data=True))
    learning = robot.drive((3.0, 3.0), 5)
    saved = peer.call(save_model, TriggerRequest())
    off = peer.call(set_learning, SetBoolRequest(data=False))
    after = robot.drive((3.0, 3.0), 2)
    time.sleep(0.2)
    evs = [{"step_index": int(e.step_index), "start": [e.start.x, e.start.y], "end": [e.end.x, e.end.y],
            "reinforcement": e.reinforcement, "sigma": e.sigma, "collision": e.collision}
           for e in events.take(N=100) if isinstance(e, LearningEvent)]
    return {
        "events": evs,
        "before": before, "learning": learning, "after": after,
        "on": {"success": on.success, "message": on.message},
        "saved": {"success": saved.success, "message": saved.message},
        "off": {"success": off.success, "message": off.message},
    }


def pv(v):
    if isinstance(v, bool):
        return ParameterValue(type=1, bool_value=v)
    if isinstance(v, int):
        return ParameterValue(type=2, integer_value=v)
    if isinstance(v, float):
        return ParameterValue(type=3, double_value=v)
    if isinstance(v, str):
        return ParameterValue(type=4, string_value=v)
    if isinstance(v, list):
        return ParameterValue(type=8, double_array_value=v)
    raise ValueError(v)


def pv_json(v):
    return {1: v.bool_value, 2: v.integer_value, 3: v.double_value, 4: v.string_value,
            8: list(v.double_array_value)}.get(v.type, None), int(v.type)


def scenario_params(peer):
    lst = peer.service("list_parameters", ListParametersRequest, ListParametersResponse)
    get = peer.service("get_parameters", GetParametersRequest, GetParametersResponse)
    sets = peer.service("set_parameters", SetParametersRequest, SetParametersResponse)
    desc = peer.service("describe_parameters", DescribeParametersRequest, DescribeParametersResponse)
    events = DataReader(peer.dp, peer.topic("rt/parameter_events", ParameterEvent),
                        qos=Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)),
                                Policy.Durability.Volatile, Policy.History.KeepLast(100)))
    wait_until(lambda: len(events.get_matched_publications()) > 0, "a writer of parameter_events")
    time.sleep(0.3)
    names = list(peer.call(lst, ListParametersRequest()).result.names)
    wanted = ["max_speed", "frame_id", "drive", "learning", "seed", "room", "nope"]
    got = [pv_json(v) for v in peer.call(get, GetParametersRequest(names=wanted)).values]
    results = peer.call(sets, SetParametersRequest(parameters=[
        Parameter(name="max_speed", value=pv(0.25)),
        Parameter(name="max_speed", value=pv(-1.0)),
        Parameter(name="seed", value=pv(5)),
        Parameter(name="drive", value=pv("tank")),
        Parameter(name="drive", value=pv("differential")),
        Parameter(name="frame_id", value=pv(3)),
    ])).results
    after = [pv_json(v) for v in peer.call(get, GetParametersRequest(names=["max_speed", "drive", "seed"])).values]
    d = peer.call(desc, DescribeParametersRequest(
        names=["seed", "max_speed", "control_rate_hz", "scan_min_group_points"])).values
    time.sleep(0.3)
    changed = [(e.node, [(p.name, pv_json(p.value)) for p in e.changed_parameters])
               for e in events.take(N=100) if isinstance(e, ParameterEvent) and e.changed_parameters]
    return {
        "names": names,
        "got": got,
        "set": [{"successful": r.successful, "reason": r.reason} for r in results],
        "after": after,
        "events": changed,
        "describe": [{"name": x.name, "type": int(x.type), "read_only": x.read_only,
                      "description": x.description,
                      "constraints": x.additional_constraints,
                      "floating_point_range": [[r.from_value, r.to_value, r.step]
                                               for r in x.floating_point_range],
                      "integer_range": [[r.from_value, r.to_value, r.step]
                                        for r in x.integer_range]} for x in d],
    }


def scenario_bad(peer):
    robot = Robot(peer, peer.args.cmd_vel)
    rosout_qos = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)),
                     Policy.Durability.TransientLocal, Policy.History.KeepLast(1000))
    from cyclonedds.core import Listener
    logs = []

    def on_log(reader):
        for m in reader.take(N=100):
            if isinstance(m, Log):
                logs.append({"level": int(m.level), "name": m.name, "msg": m.msg})

    # Taken as they come (a listener), so that no history depth limits what we see.
    rosout = DataReader(peer.dp, peer.topic("rt/rosout", Log), qos=rosout_qos, listener=Listener(on_data_available=on_log))
    wait_until(lambda: len(rosout.get_matched_publications()) > 0, "the node's rosout writer")
    robot.prime()
    time.sleep(0.5)  # both sides of every match settled before the first bad message
    good = robot.drive((3.0, 3.0), 1)
    bad = [
        ("pose", lambda: robot.pose_w.write(pose_msg(float("nan"), 3.0))),
        ("pose", lambda: robot.pose_w.write(pose_msg(3.0, float("inf")))),
        ("pose", lambda: robot.pose_w.write(pose_msg(3.0, 3.0, frame="odom"))),
        ("goal_pose", lambda: robot.goal_w.write(pose_msg(1.0, 1.0, frame=""))),
        ("obstacles", lambda: robot.obst_w.write(obstacles_msg([(5.0, 5.0, -1.0)]))),
        ("obstacles", lambda: robot.obst_w.write(obstacles_msg([(5.0, 5.0, 0.0)]))),
        ("obstacles", lambda: robot.obst_w.write(obstacles_msg([(float("nan"), 5.0, 1.0)]))),
        ("obstacles", lambda: robot.obst_w.write(obstacles_msg(PAPER_OBSTACLES, frame="base_link"))),
    ]
    for _, send in bad:
        send()
        time.sleep(1.05)  # past the node's report throttle, so each is reported
    # A second participant, since one cannot hold two types under one topic name.
    dp2 = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    trunc = DataWriter(dp2, Topic(dp2, "rt" + join(peer.ns, "pose"), TruncatedPose), qos=RELIABLE)
    wait_until(lambda: len(trunc.get_matched_subscriptions()) > 0, "a reader of pose for the truncated message")
    # Several times: the node's side may match this new writer a little later (volatile).
    for _ in range(6):
        trunc.write(TruncatedPose(sec=1))
        time.sleep(0.2)
    time.sleep(0.5)
    after = robot.drive((3.0, 3.0), 1)
    time.sleep(1.0)
    return {"good": good, "after": after, "logs": list(logs)}


def scenario_graph(peer):
    info = DataReader(peer.dp, peer.topic("ros_discovery_info", ParticipantEntitiesInfo), qos=LATCHED)
    nodes = []
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end and not nodes:
        for p in info.take(N=50):
            for n in p.node_entities_info_seq:
                nodes.append({"namespace": n.node_namespace, "name": n.node_name,
                              "readers": len(n.reader_gid_seq), "writers": len(n.writer_gid_seq)})
        time.sleep(0.05)
    return {"nodes": nodes}


def scenario_watch(peer):
    """Prints {"ready": true} once matched, then collects cmd_vel and step until the node's
    writers go away (the node exited) or TIMEOUT."""
    twists = peer.reader(peer.args.cmd_vel, Twist)
    steps = peer.reader("step", StepCommand)
    print(json.dumps({"ready": True}), flush=True)
    got_t, got_s = [], []
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end:
        got_t += [twist_json(t) for t in twists.take(N=50) if isinstance(t, Twist)]
        got_s += [step_json(s) for s in steps.take(N=50) if isinstance(s, StepCommand)]
        if not twists.get_matched_publications() and not steps.get_matched_publications():
            break
        time.sleep(0.01)
    return {"twists": got_t, "steps": got_s}


def scenario_latency(peer):
    """Pose -> step latency: poses at --rate Hz with --obstacles obstacles; the receive time
    is taken in a DDS listener callback, the send time just before the write."""
    import threading
    from cyclonedds.core import Listener

    n_obs = peer.args.obstacles
    obs = list(PAPER_OBSTACLES)
    i = 0
    while len(obs) < n_obs:
        x, y = 0.25 + 0.3 * (i % 32), 0.25 + 0.3 * (i // 32)
        i += 1
        if math.hypot(x - 3.0, y - 3.0) > 1.0:
            obs.append((x, y, 0.05))
    obs = obs[:n_obs]
    received = {}
    signals = []
    lock = threading.Lock()

    def on_data(reader):
        t = time.perf_counter_ns()
        for s in reader.take(N=100):
            if isinstance(s, StepCommand):
                with lock:
                    received.setdefault((s.header.stamp.sec, s.header.stamp.nanosec), t)
                    if not signals and s.header.stamp.sec == 7:
                        signals.extend(s.signals)

    steps = DataReader(peer.dp, peer.topic("rt/step", StepCommand), qos=RELIABLE, listener=Listener(on_data_available=on_data))
    wait_until(lambda: len(steps.get_matched_publications()) > 0, "a writer of step")
    goal_w = peer.writer("goal_pose", PoseStamped, RELIABLE)
    pose_w = peer.writer("pose", PoseStamped, RELIABLE)
    obst_w = peer.writer("obstacles", CircleObstacleArray, RELIABLE)
    probe = DataReader(peer.dp, peer.topic("rt/step", StepCommand), qos=RELIABLE)
    wait_until(lambda: len(probe.get_matched_publications()) > 0, "a writer of step")
    prime(goal_w, obst_w, pose_w, probe, obs)
    time.sleep(0.5)
    with lock:
        received.clear()
        signals.clear()
    print(json.dumps({"ready": True}), flush=True)
    sent = {}
    period = 1.0 / peer.args.rate
    start = time.perf_counter()
    for k in range(peer.args.poses):
        target = start + k * period
        while time.perf_counter() < target:
            time.sleep(min(0.001, max(0.0, target - time.perf_counter())))
        msg = pose_msg(3.0, 3.0)
        msg.header.stamp = Time(sec=7, nanosec=k)
        sent[(7, k)] = time.perf_counter_ns()
        pose_w.write(msg)
    time.sleep(0.5)
    with lock:
        lat = sorted((received[key] - t) / 1e6 for key, t in sent.items() if key in received)
    return {"obstacles": n_obs, "sent": len(sent), "received": len(lat), "latencies_ms": lat, "signals": signals}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario")
    ap.add_argument("--ns", default="/")
    ap.add_argument("--node", default="reflex_nav")
    ap.add_argument("--cmd-vel", default="cmd_vel")
    ap.add_argument("--steps", type=int, default=5)
    ap.add_argument("--obstacles", type=int, default=3)
    ap.add_argument("--stamped", action="store_true", help="cmd_vel is TwistStamped")
    ap.add_argument("--odom", action="store_true", help="send poses as nav_msgs/Odometry on odom")
    ap.add_argument("--poses", type=int, default=1000)
    ap.add_argument("--rate", type=float, default=100.0)
    ap.add_argument("--duration", type=float, default=8.0)
    args = ap.parse_args()
    peer = Peer(args)
    result = globals()["scenario_" + args.scenario](peer)
    json.dump(result, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
