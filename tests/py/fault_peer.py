"""Cyclone DDS peer for the fault and DDS-fuzz tests of `reflex-nav node` (issue 11).

Builds on node_peer.py's types and helpers. Each scenario prints one JSON object on stdout;
the Rust test (tests/faults.rs, tests/dds_fuzz.rs) decides what is right.

usage: fault_peer.py SCENARIO [--seconds S] [--save PATH ...] [--seed N] ...
"""

import argparse
import json
import math
import os
import random
import struct
import sys
import threading
import time
from dataclasses import dataclass

from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
import cyclonedds.idl.annotations as annotate
from cyclonedds.idl.types import sequence, uint8
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

import ros_msgs as np_
from ros_msgs import (
    RELIABLE, CircleObstacleArray, Header, Odometry, Path, PoseStamped, PoseWithCovariance,
    StepCommand, Twist, TriggerRequest, TriggerResponse, Parameter, SetParametersRequest,
    SetParametersResponse, LaserScan, TFMessage, TransformStamped, Transform, Vector3, Quaternion,
    TF_STATIC, SENSOR_DATA,
)
from node_peer import (
    TIMEOUT, Peer, join, obstacles_msg, pose_msg, prime, pv, stamp, step_json, twist_json,
    wait_until, PAPER_OBSTACLES,
)

DOMAIN = int(os.environ.get("ROS_DOMAIN_ID", "0"))


def finite_step(s):
    vals = [s.target.x, s.target.y, s.displacement.x, s.displacement.y, s.displacement.z,
            s.subgoal.x, s.subgoal.y, s.reinforcement, *s.signals, *s.output]
    return all(math.isfinite(v) for v in vals)


class PoseSource:
    """A pose publisher in a participant of its own, so that it can vanish and return."""

    def __init__(self, ns):
        self.dp = DomainParticipant(DOMAIN)
        self.w = DataWriter(self.dp, Topic(self.dp, "rt" + join(ns, "pose"), PoseStamped), qos=RELIABLE)
        wait_until(lambda: len(self.w.get_matched_subscriptions()) > 0, "the node's pose reader")

    def write(self, msg):
        self.w.write(msg)
        self.last_write = time.monotonic()

    def vanish(self):
        """Deletes the participant (and its writer): the node's side sees it go."""
        w, dp = self.w, self.dp
        self.w = self.dp = None
        del w
        dp.__del__()


class GoodRobot:
    """The good peer: goal and obstacles, poses that follow the node's steps."""

    def __init__(self, peer, pose_source=None):
        self.peer = peer
        self.steps = peer.reader("step", StepCommand)
        self.twists = peer.reader("cmd_vel", Twist)
        self.goal_w = peer.writer("goal_pose", PoseStamped, RELIABLE)
        self.obst_w = peer.writer("obstacles", CircleObstacleArray, RELIABLE)
        self.pose = pose_source or PoseSource(peer.ns)
        self.seen_steps = []
        self.seen_twists = []
        self.k = 0

    def prime(self, obstacles=PAPER_OBSTACLES, blocked_ok=False):
        prime(self.goal_w, self.obst_w, self.pose, self.steps, obstacles, blocked_ok=blocked_ok)
        self.take_twists()

    def take_twists(self):
        for t in self.twists.take(N=200):
            if isinstance(t, Twist):
                self.seen_twists.append(twist_json(t))

    def exchange(self, x, y, timeout=TIMEOUT):
        """Sends a pose with a stamp of its own; returns the step that answers it (or None)."""
        self.k += 1
        msg = pose_msg(x, y)
        msg.header.stamp = np_.Time(sec=1000 + self.k // 1000000, nanosec=self.k % 1000000)
        key = (msg.header.stamp.sec, msg.header.stamp.nanosec)
        self.pose.write(msg)
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            for s in self.steps.take(N=50):
                if not isinstance(s, StepCommand):
                    continue
                self.seen_steps.append(s)
                if (s.header.stamp.sec, s.header.stamp.nanosec) == key:
                    self.take_twists()
                    return s
            time.sleep(0.001)
        return None

    def drive(self, start, n, period=0.05, timeout=TIMEOUT):
        """n exchanges following the steps; returns (records, last position)."""
        out = []
        x, y = start
        for _ in range(n):
            s = self.exchange(x, y, timeout)
            if s is None:
                out.append(None)
            else:
                rec = step_json(s)
                rec["sent"] = [x, y]
                out.append(rec)
                if s.mode in (0, 1, 4):
                    x, y = s.target.x, s.target.y
            time.sleep(period)
        return out, (x, y)


def scenario_vanish(peer):
    """Drive; the pose publisher's participant is deleted; watch the node stop and say why;
    a new pose publisher appears; the node drives again."""
    robot = GoodRobot(peer)
    robot.prime()
    before, pos = robot.drive((3.0, 3.0), 4)
    robot.seen_steps.clear()
    robot.take_twists()
    robot.seen_twists.clear()
    last_pose_at = robot.pose.last_write
    robot.pose.vanish()
    stopped_at, stopped = None, None
    gone = []
    end = time.monotonic() + 2.0
    while time.monotonic() < end:
        for s in robot.steps.take(N=50):
            if isinstance(s, StepCommand):
                gone.append(step_json(s))
                if stopped is None and s.mode == 2 and "pose is" in s.reason:
                    stopped_at, stopped = time.monotonic() - last_pose_at, step_json(s)
        time.sleep(0.002)
    robot.take_twists()
    twists_while_gone = list(robot.seen_twists)
    robot.pose = PoseSource(peer.ns)
    # The new writer may be matched on our side before the node's reader matched it
    # (volatile: what is written before is lost): send until the node answers.
    back = time.monotonic()
    first = None
    while first is None and time.monotonic() - back < TIMEOUT:
        first = robot.exchange(*pos, timeout=0.5)
    resumed_after = time.monotonic() - back
    after, _ = robot.drive(pos, 4)
    return {"before": before, "stopped": stopped, "stopped_after_s": stopped_at,
            "while_gone": gone, "twists_while_gone": twists_while_gone,
            "first_after": step_json(first) if first else None, "resumed_after_s": resumed_after,
            "after": after}


def scenario_save(peer):
    """For each --save PATH: set save_model_path to it and call ~/save_model; then drive."""
    sets = peer.service("set_parameters", SetParametersRequest, SetParametersResponse)
    save = peer.service("save_model", TriggerRequest, TriggerResponse)
    replies = []
    for path in peer.args.save:
        r = peer.call(sets, SetParametersRequest(parameters=[Parameter(name="save_model_path", value=pv(path))]))
        s = peer.call(save, TriggerRequest())
        replies.append({"path": path, "set": bool(r.results[0].successful), "success": bool(s.success),
                        "message": s.message})
    robot = GoodRobot(peer)
    robot.prime()
    steps, _ = robot.drive((3.0, 3.0), 2)
    return {"replies": replies, "steps": steps}


def scenario_save_loop(peer):
    """~/save_model once (its reply printed at once), then again and again until killed."""
    save = peer.service("save_model", TriggerRequest, TriggerResponse)
    first = peer.call(save, TriggerRequest())
    print(json.dumps({"first": {"success": bool(first.success), "message": first.message}}), flush=True)
    w, _ = save
    end = time.monotonic() + peer.args.seconds
    n = 0
    while time.monotonic() < end:
        peer.seq += 1
        req = TriggerRequest()
        req.client, req.seq = peer.client_id, peer.seq
        w.write(req)
        n += 1
        time.sleep(0.002)
    return {"sent": n}


def log_has(path, text):
    """Whether the file at `path` (the node's log) contains `text` yet."""
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            return text in f.read()
    except OSError:
        return False


def scenario_stream(peer):
    """The good robot for --seconds: poses as fast as the node answers, obstacles
    (--obstacles of them) at 10 Hz. Counts poses answered and non-finite commands.
    With --until-log FILE --until-text TEXT: stops --after seconds after FILE (the node's
    log) says TEXT, --seconds being then only the most it waits (a slow machine)."""
    robot = GoodRobot(peer)
    obs = list(PAPER_OBSTACLES)
    i = 0
    while len(obs) < peer.args.obstacles:
        x, y = 0.25 + 0.3 * (i % 32), 0.25 + 0.3 * (i // 32)
        i += 1
        if math.hypot(x - 3.0, y - 3.0) > 1.0 and math.hypot(x - 8.0, y - 8.0) > 1.0:
            obs.append((x, y, 0.05))
    obs = obs[:peer.args.obstacles]
    robot.prime(obs)
    sent = answered = 0
    last_obst = 0.0
    end = time.monotonic() + peer.args.seconds
    seen_at = None
    while time.monotonic() < end:
        if time.monotonic() - last_obst > 0.1:
            robot.obst_w.write(obstacles_msg(obs))
            last_obst = time.monotonic()
            if peer.args.until_log and seen_at is None and log_has(peer.args.until_log, peer.args.until_text):
                seen_at = time.monotonic()
                end = min(end, seen_at + peer.args.after)
        s = robot.exchange(3.0, 3.0, timeout=2.0)
        sent += 1
        answered += s is not None
        time.sleep(0.005)
    robot.take_twists()
    bad = [step_json(s) for s in robot.seen_steps if not finite_step(s)]
    bad_twists = [t for t in robot.seen_twists if not all(math.isfinite(v) for v in t)]
    return {"sent": sent, "answered": answered, "non_finite_steps": bad, "non_finite_twists": bad_twists,
            "until_text_seen": seen_at is not None}


def scenario_soak(peer):
    """The soak (benches/soak.rs): poses at --rate Hz with unique stamps for --seconds,
    --obstacles obstacles republished at 10 Hz. Prints {"ready": true} once primed; returns
    each pose's send time (s from the start) and its step's latency (ms; null if none)."""
    from cyclonedds.core import Listener

    obs = soak_obstacles(peer.args.obstacles)
    received = {}
    lock = threading.Lock()

    def on_data(reader):
        t = time.perf_counter()
        for s in reader.take(N=200):
            if isinstance(s, StepCommand) and s.header.stamp.sec == 7:
                with lock:
                    received.setdefault(s.header.stamp.nanosec, t)

    listener = DataReader(peer.dp, peer.topic("rt/step", StepCommand), qos=RELIABLE,
                          listener=Listener(on_data_available=on_data))
    wait_until(lambda: len(listener.get_matched_publications()) > 0, "a writer of step")
    robot = GoodRobot(peer)
    # The scan (obstacle_source both) goes at 10 Hz from before priming to the end.
    stop = threading.Event()
    scans = threading.Thread(target=soak_scans, args=(peer, peer.args.scan_beams, stop), daemon=True)
    scans.start()
    # With the scan, the shield may hold the robot at (3, 3): still a full step to answer.
    robot.prime(obs, blocked_ok=peer.args.scan_beams > 0)
    print(json.dumps({"ready": True}), flush=True)
    period = 1.0 / peer.args.rate
    n = int(peer.args.seconds * peer.args.rate)
    sent = [0.0] * n
    start = time.perf_counter()
    next_obst = start
    for k in range(n):
        target = start + k * period
        while time.perf_counter() < target:
            time.sleep(min(0.001, max(0.0, target - time.perf_counter())))
        now = time.perf_counter()
        if now >= next_obst:
            robot.obst_w.write(obstacles_msg(obs))
            next_obst += 0.1
        msg = pose_msg(3.0, 3.0)
        msg.header.stamp = np_.Time(sec=7, nanosec=k)
        sent[k] = time.perf_counter()
        robot.pose.write(msg)
    time.sleep(1.0)
    stop.set()
    scans.join()
    with lock:
        lat = [round(1000 * (received[k] - sent[k]), 4) if k in received else None for k in range(n)]
    return {"rate": peer.args.rate, "obstacles": len(obs), "send_s": [round(t - start, 4) for t in sent],
            "latency_ms": lat}


def soak_scans(peer, beams, stop):
    """The soak's scan (obstacle_source both), until `stop`: /tf_static map -> laser with
    the laser at the robot's (3, 3), and at 10 Hz a `beams`-beam LaserScan of the paper's
    obstacles and the 10 x 10 room seen from there (the ranges computed once; stamped at
    each send). Nothing when beams is 0."""
    if beams <= 0:
        return
    static_w = DataWriter(peer.dp, Topic(peer.dp, "rt/tf_static", TFMessage), qos=TF_STATIC)
    static_w.write(TFMessage(transforms=[TransformStamped(
        header=Header(stamp=stamp(), frame_id="map"), child_frame_id="laser",
        transform=Transform(translation=Vector3(x=3.0, y=3.0), rotation=Quaternion(w=1.0)))]))
    scan_w = DataWriter(peer.dp, Topic(peer.dp, "rt" + join(peer.ns, "scan"), LaserScan), qos=SENSOR_DATA)
    wait_until(lambda: len(scan_w.get_matched_subscriptions()) > 0, "the node's scan reader")
    inc = 2 * math.pi / beams
    ranges = [soak_ray(3.0, 3.0, -math.pi + i * inc) for i in range(beams)]
    scan = LaserScan(header=Header(stamp=stamp(), frame_id="laser"), angle_min=-math.pi,
                     angle_max=-math.pi + (beams - 1) * inc, angle_increment=inc,
                     range_min=0.05, range_max=12.0, ranges=ranges, intensities=[])
    next_scan = time.perf_counter()
    while not stop.is_set():
        scan.header.stamp = stamp()
        scan_w.write(scan)
        next_scan += 0.1
        stop.wait(max(0.0, next_scan - time.perf_counter()))
    del static_w


def soak_ray(ox, oy, a):
    """Range from (ox, oy) along angle a to the first paper obstacle or room wall."""
    dx, dy = math.cos(a), math.sin(a)
    best = math.inf
    for (cx, cy, r) in PAPER_OBSTACLES:
        fx, fy = ox - cx, oy - cy
        b = fx * dx + fy * dy
        disc = b * b - (fx * fx + fy * fy - r * r)
        if disc >= 0 and -b - math.sqrt(disc) > 0:
            best = min(best, -b - math.sqrt(disc))
    for (d, o) in ((dx, ox), (dy, oy)):
        for w in (0.0, 10.0):
            if d != 0 and (w - o) / d > 0:
                best = min(best, (w - o) / d)
    return best


def soak_obstacles(n):
    obs = list(PAPER_OBSTACLES)
    i = 0
    while len(obs) < n:
        x, y = 0.25 + 0.3 * (i % 32), 0.25 + 0.3 * (i // 32)
        i += 1
        if math.hypot(x - 3.0, y - 3.0) > 1.0:
            obs.append((x, y, 0.05))
    return obs[:n]


# ---- DDS-level fuzz --------------------------------------------------------------------

def raw_type(typename):
    """A type under `typename` whose only field is a byte sequence: on the wire, a u32
    length then the bytes. The node decodes it as its own type: the length is the first
    field (header.stamp.sec for every subscribed type), the bytes the rest."""

    @dataclass
    @annotate.final
    class Raw(IdlStruct, typename=typename):
        data: sequence[uint8]

    return Raw


RAW = {
    "goal_pose": raw_type("geometry_msgs::msg::dds_::PoseStamped_"),
    "pose": None,  # same type name as goal_pose
    "odom": raw_type("nav_msgs::msg::dds_::Odometry_"),
    "obstacles": raw_type("reflex_nav_msgs::msg::dds_::CircleObstacleArray_"),
    "plan": raw_type("nav_msgs::msg::dds_::Path_"),
}
RAW["pose"] = RAW["goal_pose"]

SPECIALS = [float("nan"), float("inf"), float("-inf"), 1e308, -1e308, 5e-324, 0.0, -0.0, 1e9]


def valid_body(topic, rng):
    """A valid message of the topic's type, serialised (CDR, without the 4-byte header). On
    pose and odom in frame `fuzz`, so that no mutation of it is a pose the node must take."""
    x, y = rng.uniform(0, 10), rng.uniform(0, 10)
    if topic == "goal_pose":
        m = pose_msg(x, y)
    elif topic == "pose":
        m = pose_msg(x, y, frame="fuzz")
    elif topic == "odom":
        p = pose_msg(x, y, frame="fuzz")
        m = Odometry(header=p.header, child_frame_id="base_link", pose=PoseWithCovariance(pose=p.pose))
    elif topic == "obstacles":
        m = obstacles_msg([(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0.1, 1.0))
                           for _ in range(rng.randint(0, 12))])
    else:
        m = Path(header=Header(stamp=stamp(), frame_id="map"),
                 poses=[pose_msg(rng.uniform(0, 10), rng.uniform(0, 10)) for _ in range(rng.randint(0, 6))])
    return bytearray(m.serialize()[4:])


def mutate(body, rng):
    """One of: random bytes; bit flips; truncation; a non-finite or huge f64 spliced in;
    a huge sequence/string length; garbage appended."""
    kind = rng.randrange(6)
    b = bytearray(body)
    if kind == 0:
        b = bytearray(rng.getrandbits(8) for _ in range(rng.randint(0, 300)))
    elif kind == 1:
        for _ in range(rng.randint(1, 8)):
            if b:
                b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
    elif kind == 2:
        b = b[:rng.randint(0, max(0, len(b) - 1))]
    elif kind == 3:
        if len(b) >= 8:
            at = rng.randrange(0, len(b) - 7) & ~7
            b[at:at + 8] = struct.pack("<d", rng.choice(SPECIALS))
    elif kind == 4:
        if len(b) >= 4:
            at = rng.randrange(0, len(b) - 3) & ~3
            b[at:at + 4] = struct.pack("<I", rng.choice([0xFFFFFFFF, 0x7FFFFFFF, 1 << 20, 1 << 28]))
    else:
        b += bytearray(rng.getrandbits(8) for _ in range(rng.randint(1, 64)))
    return kind, b


def must_be_rejected(topic, body):
    """On pose/odom the fuzz sends only what the node must reject (else the node would, rightly,
    take it as the robot's pose instead of the good peer's): a message is kept if it does not
    decode into a finite pose in frame `map`. (Python's decoder is stricter than the node's,
    hence also the frame `fuzz` of valid_body.)"""
    cls = PoseStamped if topic == "pose" else Odometry
    try:
        m = cls.deserialize(b"\x00\x01\x00\x00" + struct.pack("<I", len(body)) + bytes(body), has_header=True)
    except Exception:
        return True
    p = m.pose.position if topic == "pose" else m.pose.pose.position
    return m.header.frame_id != "map" or not (math.isfinite(p.x) and math.isfinite(p.y))


def fuzz_thread(ns, seconds, rate, seed, counts, stop, count=0):
    """Random and mutated CDR on every topic at most at `rate` Hz for `seconds`; with
    `count`, until `count` messages are sent (`seconds` then only the most it takes)."""
    rng = random.Random(seed)
    dp = DomainParticipant(DOMAIN)
    writers = {t: DataWriter(dp, Topic(dp, "rt" + join(ns, t), RAW[t]), qos=RELIABLE) for t in RAW}
    wait_until(lambda: all(len(w.get_matched_subscriptions()) > 0 for w in writers.values()),
               "the node's readers for the fuzz writers")
    period = 1.0 / rate
    t0 = time.perf_counter()
    k = 0
    topics = list(RAW)
    sent = 0
    while not stop.is_set() and time.perf_counter() - t0 < seconds and (not count or sent < count):
        target = t0 + k * period
        while time.perf_counter() < target:
            time.sleep(max(0.0, min(0.0005, target - time.perf_counter())))
        k += 1
        topic = topics[k % len(topics)]
        body = valid_body(topic, rng)
        # The first 4 bytes (stamp.sec) are the sequence length on the wire.
        kind, b = mutate(body[4:], rng)
        if topic in ("pose", "odom") and not must_be_rejected(topic, b):
            continue
        try:
            writers[topic].write(RAW[topic](data=list(b)))
        except Exception as e:  # noqa: BLE001 - a write error is a finding of its own
            counts.setdefault("write_errors", []).append(str(e))
            continue
        counts[topic] = counts.get(topic, 0) + 1
        sent += 1
        counts["kinds"][kind] += 1
    counts["elapsed_s"] = time.perf_counter() - t0


def scenario_fuzz(peer):
    """The good robot drives while a second participant publishes random and mutated CDR
    on every subscribed topic at --rate Hz for --seconds (with --count: until that many are
    sent, however long a loaded machine takes, --seconds at most)."""
    robot = GoodRobot(peer)
    robot.prime()
    counts = {"kinds": [0] * 6}
    stop = threading.Event()
    th = threading.Thread(target=fuzz_thread,
                          args=(peer.ns, peer.args.seconds, peer.args.rate, peer.args.seed, counts, stop,
                                peer.args.count))
    th.start()
    exchanges = answered = 0
    waits = []
    misses = []
    x, y = 3.0, 3.0
    while th.is_alive():
        t = time.monotonic()
        s = robot.exchange(x, y, timeout=2.0)
        exchanges += 1
        if s is None:
            misses.append({"at": [x, y], "recent": [
                {"mode": int(r.mode), "reason": r.reason, "stamp": [r.header.stamp.sec, r.header.stamp.nanosec]}
                for r in robot.seen_steps[-3:]]})
        if s is not None:
            answered += 1
            waits.append(time.monotonic() - t)
            # Stay near the start: the goal and obstacles may be changed by the fuzz.
            if s.mode in (0, 1, 4) and finite_step(s) and 0.5 < s.target.x < 9.5 and 0.5 < s.target.y < 9.5:
                x, y = s.target.x, s.target.y
            if math.hypot(x - 3.0, y - 3.0) > 3.0:
                x, y = 3.0, 3.0
        time.sleep(0.01)
    th.join()
    # The goal and obstacles may be fuzzed values: restore them, then one more exchange.
    robot.goal_w.write(pose_msg(8.0, 8.0))
    robot.obst_w.write(obstacles_msg(PAPER_OBSTACLES))
    time.sleep(0.3)
    final = robot.exchange(3.0, 3.0, timeout=5.0)
    robot.take_twists()
    waits.sort()
    return {
        "sent": {t: counts.get(t, 0) for t in RAW},
        "kinds": counts["kinds"],
        "write_errors": counts.get("write_errors", []),
        "fuzz_seconds": counts.get("elapsed_s", 0.0),
        "exchanges": exchanges,
        "answered": answered,
        "misses": misses,
        "wait_p50_ms": 1000 * waits[len(waits) // 2] if waits else None,
        "wait_max_ms": 1000 * waits[-1] if waits else None,
        "final": step_json(final) if final is not None else None,
        "steps_seen": len(robot.seen_steps),
        "non_finite_steps": [step_json(s) for s in robot.seen_steps if not finite_step(s)],
        "twists_seen": len(robot.seen_twists),
        "non_finite_twists": [t for t in robot.seen_twists if not all(math.isfinite(v) for v in t)],
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario")
    ap.add_argument("--ns", default="/")
    ap.add_argument("--node", default="reflex_nav")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--rate", type=float, default=1000.0)
    ap.add_argument("--count", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--obstacles", type=int, default=3)
    ap.add_argument("--scan-beams", type=int, default=0)
    ap.add_argument("--save", action="append", default=[])
    ap.add_argument("--until-log", default=None)
    ap.add_argument("--until-text", default="")
    ap.add_argument("--after", type=float, default=0.0)
    args = ap.parse_args()
    peer = Peer(args)
    result = globals()["scenario_" + args.scenario](peer)
    json.dump(result, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
