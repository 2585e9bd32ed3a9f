"""Cyclone DDS peer for `reflex-nav sim` tests: an independent client in the node's place.

Written apart from the Rust code, from the ROS 2 wire conventions only (rt/ topics,
pkg::msg::dds_::Type_ names, final CDR types). It reads the simulator's goal, obstacles,
pose and /clock, and prints one JSON object. Scenarios:

  drive    drives the robot straight at the goal by StepCommand messages (0.5 units a
           step) and re-sends one step late, to see that it is ignored;
  collide  steps into the obstacle at (6, 3) and reads the report on /rosout.

usage: sim_peer.py drive|collide   (ROS_DOMAIN_ID from the environment)
"""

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
    Time,
    Header,
    Point,
    Vector3,
    PoseStamped,
    CircleObstacleArray,
    StepCommand,
    Log,
    Clock,
    RELIABLE,
)

TIMEOUT = 30.0
STEP = 0.5


def fail(what):
    print(json.dumps({"error": what}))
    sys.exit(1)


def wait_until(pred, what):
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end:
        if pred():
            return
        time.sleep(0.01)
    fail(f"timeout waiting for {what}")


def samples(reader, cls, n=50):
    """Data samples only (a writer that goes away leaves an InvalidSample behind)."""
    return [x for x in reader.take(N=n) if isinstance(x, cls)]


def stamp_key(t):
    return (int(t.sec), int(t.nanosec))


class Sim:
    """The simulator's topics, seen from the node's place."""

    def __init__(self):
        dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))

        def reader(name, cls, wait=True):
            r = DataReader(dp, Topic(dp, "rt/" + name, cls), qos=RELIABLE)
            if wait:
                wait_until(lambda: len(r.get_matched_publications()) > 0, f"a writer of {name}")
            return r

        self.rosout = reader("rosout", Log)
        self.poses = reader("pose", PoseStamped)
        self.obstacles = reader("obstacles", CircleObstacleArray)
        self.goals = reader("goal_pose", PoseStamped)
        # /clock only with `reflex-nav sim --clock`.
        self.clocks = reader("clock", Clock, wait=False)
        self.step_w = DataWriter(dp, Topic(dp, "rt/step", StepCommand), qos=RELIABLE)
        wait_until(lambda: len(self.step_w.get_matched_subscriptions()) > 0, "a reader of step")
        goal = []
        wait_until(lambda: goal.extend(samples(self.goals, PoseStamped)) or goal, "goal_pose")
        self.goal_msg = goal[-1]
        obst = []
        wait_until(lambda: obst.extend(samples(self.obstacles, CircleObstacleArray)) or obst, "obstacles")
        self.obstacles_msg = obst[-1]
        self.seen_clock = []

    def next_pose(self, after):
        """The first pose whose stamp differs from `after` (the simulator's next state)."""
        box = []

        def got():
            self.seen_clock.extend(stamp_key(c.clock) for c in samples(self.clocks, Clock))
            for p in samples(self.poses, PoseStamped):
                if after is None or stamp_key(p.header.stamp) != after:
                    box.append(p)
            return box
        wait_until(got, "a new pose")
        return box[-1]

    def step(self, pose, t):
        """A step from `pose` to `t`, for the simulator's goal."""
        g = self.goal_msg.pose.position
        p = pose.pose.position
        self.step_w.write(StepCommand(header=pose.header, target=Point(x=t[0], y=t[1]),
                                      displacement=Vector3(x=t[0] - p.x, y=t[1] - p.y),
                                      subgoal=Point(x=g.x, y=g.y), subgoal_index=0,
                                      subgoal_count=1, mode=0))


def drive(sim):
    g = sim.goal_msg.pose.position
    pose = sim.next_pose(None)
    start = [pose.pose.position.x, pose.pose.position.y]
    targets, observed, stamps = [], [], []
    while len(targets) < 60:
        p = pose.pose.position
        dx, dy = g.x - p.x, g.y - p.y
        d = math.hypot(dx, dy)
        if d < 0.05:
            break
        k = min(STEP, d) / d
        t = (p.x + k * dx, p.y + k * dy)
        sim.step(pose, t)
        targets.append(list(t))
        stamps.append(stamp_key(pose.header.stamp))
        pose = sim.next_pose(stamp_key(pose.header.stamp))
        observed.append([pose.pose.position.x, pose.pose.position.y])
        if len(targets) == 2:
            # The first step again, late: computed from a state that is gone.
            old = PoseStamped(header=Header(stamp=Time(sec=stamps[0][0], nanosec=stamps[0][1]),
                                            frame_id="map"))
            sim.step(old, (9.9, 0.1))
    time.sleep(0.3)
    sim.seen_clock.extend(stamp_key(c.clock) for c in samples(sim.clocks, Clock, 100))
    return {
        "goal": [g.x, g.y],
        "frame": sim.goal_msg.header.frame_id,
        "obstacles": [[o.center.x, o.center.y, o.radius, o.velocity.x, o.velocity.y]
                      for o in sim.obstacles_msg.obstacles],
        "start": start,
        "targets": targets,
        "observed": observed,
        "stamps": stamps,
        "clock": sim.seen_clock,
    }


def collide(sim):
    pose = sim.next_pose(None)
    start = [pose.pose.position.x, pose.pose.position.y]
    sim.step(pose, (6.0, 3.0))
    hit = sim.next_pose(stamp_key(pose.header.stamp))
    logs = []

    def reported():
        logs.extend(l for l in samples(sim.rosout, Log) if "COLLISION" in l.msg)
        return logs
    wait_until(reported, "a collision report on /rosout")
    # Steps after the collision do not move the robot (and this one ends the episode).
    sim.step(hit, (3.0, 3.0))
    time.sleep(0.3)
    after = [[p.pose.position.x, p.pose.position.y] for p in samples(sim.poses, PoseStamped, 100)]
    return {
        "start": start,
        "hit": [hit.pose.position.x, hit.pose.position.y],
        "log": {"name": logs[0].name, "level": int(logs[0].level), "msg": logs[0].msg},
        "after": after,
    }


def main():
    scenario = sys.argv[1] if len(sys.argv) > 1 else "drive"
    sim = Sim()
    out = {"drive": drive, "collide": collide}[scenario](sim)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
