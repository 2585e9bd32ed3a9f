"""Cyclone DDS peer for `reflex-nav node` on TF and a laser (issue 10): a robot that the
node knows only through /tf_static, /tf and a LaserScan, and that it drives by cmd_vel.

1. Publishes /tf_static (transient local) map -> odom and base_link -> laser, then prints
   `static-sent` on stdout: the test starts the node only after that line (a late joiner).
2. Simulates a holonomic robot at 20 Hz from the start, integrating cmd_vel (in
   base_link); publishes /tf odom -> base_link (stamped now) at 20 Hz and a 720-beam
   LaserScan of the paper's obstacles and walls in `laser` at 10 Hz; never a pose or an
   obstacle topic. The goal goes out in `odom`, not `map`.
3. With --pause S: stops /tf for 1.5 s once S seconds have passed; the node must stop the
   robot (zero twists, a stopped step naming TF) and go on when /tf comes back.

Prints one JSON object at the end: reached, collision, path, min clearance, what the node
said during the pause and on /rosout. The Rust test decides what is right.
"""

import argparse
import json
import math
import os
import sys
import time

from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

from ros_msgs import (
    CircleObstacleArray, Header, Log, Point, Pose, PoseStamped, Quaternion, StepCommand, Time, Transform,
    TransformStamped, TFMessage, LaserScan, Twist, Vector3,
    BEST_EFFORT, RELIABLE, TF, TF_STATIC, SENSOR_DATA,
)

OBSTACLES = [(3.0, 6.0, 0.75), (6.0, 6.0, 0.75), (6.0, 3.0, 0.75)]
ROOM = (0.0, 0.0, 10.0, 10.0)
GOAL = (8.0, 8.0)
# odom in map (a localiser's correction), the laser on the base: 0.15 ahead, backwards.
ODOM_IN_MAP = (-1.0, 0.5, 0.2)
LASER_ON_BASE = (0.15, 0.0, math.pi)
BEAMS = 720
RANGE_MAX = 12.0
TIMEOUT = 60.0


def stamp(t=None):
    t = time.time() if t is None else t
    return Time(sec=int(t), nanosec=int((t - int(t)) * 1e9))


def quat(yaw):
    return Quaternion(z=math.sin(yaw / 2), w=math.cos(yaw / 2))


def edge(parent, child, x, y, yaw, t=None):
    return TransformStamped(header=Header(stamp=stamp(t), frame_id=parent), child_frame_id=child,
                            transform=Transform(translation=Vector3(x=x, y=y), rotation=quat(yaw)))


def compose(a, b):
    """Pose b given in frame a, in a's parent."""
    (ax, ay, at), (bx, by, bt) = a, b
    c, s = math.cos(at), math.sin(at)
    return (ax + c * bx - s * by, ay + s * bx + c * by, at + bt)


def inverse(a):
    x, y, t = a
    c, s = math.cos(t), math.sin(t)
    return (-(c * x + s * y), -(-s * x + c * y), -t)


def ray(ox, oy, a):
    dx, dy = math.cos(a), math.sin(a)
    best = math.inf
    for (cx, cy, r) in OBSTACLES:
        fx, fy = ox - cx, oy - cy
        b = fx * dx + fy * dy
        disc = b * b - (fx * fx + fy * fy - r * r)
        if disc >= 0:
            for t in (-b - math.sqrt(disc), -b + math.sqrt(disc)):
                if t > 0:
                    best = min(best, t)
                    break
    x0, y0, x1, y1 = ROOM
    for (d, o, lo, hi) in ((dx, ox, x0, x1), (dy, oy, y0, y1)):
        if d != 0:
            for w in (lo, hi):
                t = (w - o) / d
                if t > 0:
                    best = min(best, t)
    return best if best < RANGE_MAX else math.inf


def scan_msg(robot):
    lx, ly, lt = compose(robot, LASER_ON_BASE)
    inc = 2 * math.pi / BEAMS
    ranges = [ray(lx, ly, lt - math.pi + i * inc) for i in range(BEAMS)]
    return LaserScan(header=Header(stamp=stamp(), frame_id="laser"), angle_min=-math.pi,
                     angle_max=-math.pi + (BEAMS - 1) * inc, angle_increment=inc,
                     range_min=0.05, range_max=RANGE_MAX, ranges=ranges, intensities=[])


def clearance(x, y):
    x0, y0, x1, y1 = ROOM
    walls = min(x - x0, x1 - x, y - y0, y1 - y)
    return min([walls] + [math.hypot(x - cx, y - cy) - r for (cx, cy, r) in OBSTACLES])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--start", default="3,3")
    ap.add_argument("--pause", type=float, default=-1.0)
    args = ap.parse_args()
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))

    def topic(name, cls):
        return Topic(dp, name, cls)

    static_w = DataWriter(dp, topic("rt/tf_static", TFMessage), qos=TF_STATIC)
    static_w.write(TFMessage(transforms=[edge("map", "odom", *ODOM_IN_MAP),
                                         edge("base_link", "laser", *LASER_ON_BASE)]))
    print("static-sent", flush=True)

    tf_w = DataWriter(dp, topic("rt/tf", TFMessage), qos=TF)
    scan_w = DataWriter(dp, topic("rt/scan", LaserScan), qos=SENSOR_DATA)
    goal_w = DataWriter(dp, topic("rt/goal_pose", PoseStamped), qos=RELIABLE)
    cmd_r = DataReader(dp, topic("rt/cmd_vel", Twist), qos=RELIABLE)
    step_r = DataReader(dp, topic("rt/step", StepCommand), qos=RELIABLE)
    log_r = DataReader(dp, topic("rt/rosout", Log), qos=RELIABLE)
    circles_r = DataReader(dp, topic("rt/reflex_nav/scan_obstacles", CircleObstacleArray), qos=BEST_EFFORT)
    circles = {"messages": 0, "frames": [], "far": []}
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end and not (tf_w.get_matched_subscriptions() and goal_w.get_matched_subscriptions()
                                           and cmd_r.get_matched_publications()):
        time.sleep(0.05)

    sx, sy = (float(v) for v in args.start.split(","))
    robot = (sx, sy, math.atan2(GOAL[1] - sy, GOAL[0] - sx))
    odom_in_map = ODOM_IN_MAP
    gx, gy, _ = compose(inverse(odom_in_map), (GOAL[0], GOAL[1], 0.0))
    goal_odom = PoseStamped(header=Header(stamp=Time(), frame_id="odom"),
                            pose=Pose(position=Point(x=gx, y=gy), orientation=quat(0.0)))
    dt = 0.05
    twist, twist_at = (0.0, 0.0, 0.0), -1.0
    path, min_clear, collision = [[robot[0], robot[1]]], math.inf, None
    reached, confirmed, tick = False, False, 0
    t0 = time.monotonic()
    pause = None
    paused = {"steps": [], "twists": [], "moved": 0.0}
    logs = []
    while time.monotonic() < end and not reached:
        now = time.monotonic()
        tick += 1
        in_pause = args.pause >= 0 and t0 + args.pause <= now < t0 + args.pause + 1.5
        if in_pause and pause is None:
            pause = now
        if not confirmed and tick % 10 == 1:
            goal_w.write(goal_odom)
        # Integrate the last twist (in base_link) unless older than 0.5 s.
        for t in cmd_r.take(N=50):
            twist, twist_at = (t.linear.x, t.linear.y, t.angular.z), now
            if in_pause and now - pause > 0.6:
                paused["twists"].append([t.linear.x, t.linear.y, t.angular.z])
        if now - twist_at < 0.5 and collision is None:
            x, y, th = robot
            c, s = math.cos(th), math.sin(th)
            nx, ny = x + dt * (c * twist[0] - s * twist[1]), y + dt * (s * twist[0] + c * twist[1])
            if in_pause and now - pause > 0.6:
                paused["moved"] += math.hypot(nx - x, ny - y)
            robot = (nx, ny, th + dt * twist[2])
            path.append([robot[0], robot[1]])
            cl = clearance(robot[0], robot[1])
            min_clear = min(min_clear, cl)
            if cl < 0 and collision is None:
                collision = [robot[0], robot[1]]
        if not in_pause:
            o = compose(inverse(odom_in_map), robot)
            tf_w.write(TFMessage(transforms=[edge("odom", "base_link", *o)]))
        if tick % 2 == 0:
            scan_w.write(scan_msg(robot))
        for s in step_r.take(N=50):
            if abs(s.subgoal.x - GOAL[0]) < 1e-6 and abs(s.subgoal.y - GOAL[1]) < 1e-6:
                confirmed = True
            if in_pause and s.mode == 2:
                paused["steps"].append(s.reason)
            if s.mode == 3:
                reached = True
        for a in circles_r.take(N=10):
            circles["messages"] += 1
            circles["frames"] = sorted(set(circles["frames"]) | {a.header.frame_id})
            for c in a.obstacles:
                # Every circle belongs to a paper obstacle: its centre within 1 m of one.
                d = min(math.hypot(c.center.x - x, c.center.y - y) for (x, y, _) in OBSTACLES)
                if d > 1.0:
                    circles["far"].append([c.center.x, c.center.y, c.radius])
        for m in log_r.take(N=50):
            logs.append(m.msg)
        time.sleep(max(0.0, dt - (time.monotonic() - now)))
    out = {"reached": reached, "confirmed": confirmed, "collision": collision, "min_clearance": min_clear,
           "end": [robot[0], robot[1]], "steps_of_path": len(path), "seconds": time.monotonic() - t0,
           "paused": paused, "rosout": logs[-50:], "scan_obstacles": circles}
    print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
