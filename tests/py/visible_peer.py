"""Cyclone DDS peer for what the node shows (issue 23, "visible"): an RViz / Foxglove /
rqt_robot_monitor stand-in. It drives the node as node_peer's perfect robot does, reads
`local_plan`, `received_global_plan`, `~/step_markers` and `/diagnostics` with the IDL types
of the ROS 2 definitions, then stops sending poses and keeps reading `/diagnostics`. It
prints one JSON object; the Rust test decides what is right.

usage: visible_peer.py drive [--steps N]
"""

import argparse
import json
import sys
import time

from cyclonedds.core import Policy, Qos
from cyclonedds.util import duration

from node_peer import Peer, Robot, pose_msg, TIMEOUT
from ros_msgs import Header, Path, RELIABLE
from ros_visible_msgs import DiagnosticArray, MarkerArray

# Deep enough to keep every message of a scenario (RViz's readers are reliable too).
KEEP_ALL = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)),
               Policy.Durability.Volatile, Policy.History.KeepLast(1000))


def xy(p):
    return [p.x, p.y]


def stamp_key(h):
    return (h.stamp.sec, h.stamp.nanosec)


def drive(robot, start, n):
    """n steps of the perfect robot; the StepCommands that answered the poses sent."""
    out = []
    x, y = start
    for _ in range(n):
        s, _ = robot.exchange(pose_msg(x, y), lambda s: s.mode != 2 or "pose" not in s.reason)
        out.append(((x, y), s))
        if s.mode in (0, 1, 4):
            x, y = s.target.x, s.target.y
        time.sleep(0.06)
    return out


def diag_json(d):
    return [{"level": int(s.level), "name": s.name, "message": s.message,
             "hardware_id": s.hardware_id, "values": {kv.key: kv.value for kv in s.values}}
            for s in d.status]


def take(reader, cls):
    return [m for m in reader.take(N=1000) if isinstance(m, cls)]


def plan_with(peer, robot, global_plans, poses):
    """Sends a plan until `received_global_plan` shows one of `len(poses)` poses."""
    plan_w = peer.writer("plan", Path, RELIABLE)
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end:
        plan_w.write(Path(header=Header(frame_id="map"), poses=[pose_msg(*p) for p in poses]))
        time.sleep(0.3)
        got = [g for g in take(global_plans, Path) if len(g.poses) == len(poses)]
        if got:
            return got[-1]
    raise SystemExit(json.dumps({"error": "no received_global_plan for the plan"}))


def scenario_drive(peer):
    local_plans = peer.reader("local_plan", Path, KEEP_ALL)
    global_plans = peer.reader("received_global_plan", Path, KEEP_ALL)
    markers = peer.reader(peer.node_fq + "/step_markers", MarkerArray, KEEP_ALL)
    diagnostics = peer.reader("/diagnostics", DiagnosticArray, KEEP_ALL)
    robot = Robot(peer)
    robot.prime()
    first_global = take(global_plans, Path)
    steps = drive(robot, (3.0, 3.0), peer.args.steps)
    time.sleep(0.3)
    plans = {stamp_key(p.header): p for p in take(local_plans, Path)}
    rows = []
    for sent, s in steps:
        p = plans.get(stamp_key(s.header))
        rows.append({"sent": list(sent), "mode": int(s.mode), "target": xy(s.target),
                     "plan": None if p is None else [xy(q.pose.position) for q in p.poses],
                     "plan_frame": None if p is None else p.header.frame_id})
    last_markers = take(markers, MarkerArray)[-1].markers
    driving = [diag_json(d) for d in take(diagnostics, DiagnosticArray)]
    plan = plan_with(peer, robot, global_plans, [(2.0, 8.0), (8.0, 8.0)])
    # The poses stop: the node holds the robot and says so on /diagnostics.
    time.sleep(2.5)
    stopped = [diag_json(d) for d in take(diagnostics, DiagnosticArray)]
    return {
        "steps": rows,
        "global_goal": [[xy(q.pose.position) for q in g.poses] for g in first_global],
        "global_plan": [xy(q.pose.position) for q in plan.poses],
        "global_frame": plan.header.frame_id,
        "markers": [{"ns": m.ns, "id": int(m.id), "type": int(m.type), "action": int(m.action),
                     "points": [xy(q) for q in m.points], "text": m.text, "frame": m.header.frame_id,
                     "color": [m.color.r, m.color.g, m.color.b, m.color.a]} for m in last_markers],
        "last_target": xy(steps[-1][1].target),
        "diagnostics_driving": driving,
        "diagnostics_stopped": stopped,
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario")
    ap.add_argument("--ns", default="/")
    ap.add_argument("--node", default="reflex_nav")
    ap.add_argument("--cmd-vel", default="cmd_vel")
    ap.add_argument("--steps", type=int, default=25)
    args = ap.parse_args()
    peer = Peer(args)
    result = globals()["scenario_" + args.scenario](peer)
    json.dump(result, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
