"""Cyclone DDS peer for `reflex-nav sim` tests: an independent client in the node's place.

Written apart from the Rust code, from the ROS 2 wire conventions only (rt/ topics,
pkg::msg::dds_::Type_ names, final CDR types). It reads the simulator's goal, obstacles,
pose and /clock, drives the robot straight at the goal by StepCommand messages (0.5 units
a step), re-sends one step late to see that it is ignored, and prints one JSON object.

usage: sim_peer.py   (ROS_DOMAIN_ID from the environment)
"""

import json
import math
import os
import sys
import time
from dataclasses import dataclass, field

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
import cyclonedds.idl.annotations as annotate
from cyclonedds.idl.types import array, float64, int32, sequence, uint8, uint32
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

TIMEOUT = 30.0
STEP = 0.5


@dataclass
@annotate.final
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32 = 0
    nanosec: uint32 = 0


@dataclass
@annotate.final
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time = field(default_factory=Time)
    frame_id: str = ""


@dataclass
@annotate.final
class Point(IdlStruct, typename="geometry_msgs::msg::dds_::Point_"):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0


@dataclass
@annotate.final
class Vector3(IdlStruct, typename="geometry_msgs::msg::dds_::Vector3_"):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0


@dataclass
@annotate.final
class Quaternion(IdlStruct, typename="geometry_msgs::msg::dds_::Quaternion_"):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0
    w: float64 = 1.0


@dataclass
@annotate.final
class Pose(IdlStruct, typename="geometry_msgs::msg::dds_::Pose_"):
    position: Point = field(default_factory=Point)
    orientation: Quaternion = field(default_factory=Quaternion)


@dataclass
@annotate.final
class PoseStamped(IdlStruct, typename="geometry_msgs::msg::dds_::PoseStamped_"):
    header: Header = field(default_factory=Header)
    pose: Pose = field(default_factory=Pose)


@dataclass
@annotate.final
class CircleObstacle(IdlStruct, typename="reflex_nav_msgs::msg::dds_::CircleObstacle_"):
    center: Point = field(default_factory=Point)
    radius: float64 = 0.0
    velocity: Vector3 = field(default_factory=Vector3)


@dataclass
@annotate.final
class CircleObstacleArray(IdlStruct, typename="reflex_nav_msgs::msg::dds_::CircleObstacleArray_"):
    header: Header = field(default_factory=Header)
    obstacles: sequence[CircleObstacle] = field(default_factory=list)


@dataclass
@annotate.final
class StepCommand(IdlStruct, typename="reflex_nav_msgs::msg::dds_::StepCommand_"):
    header: Header = field(default_factory=Header)
    target: Point = field(default_factory=Point)
    displacement: Vector3 = field(default_factory=Vector3)
    signals: array[float64, 5] = field(default_factory=lambda: [0.0] * 5)
    output: array[float64, 2] = field(default_factory=lambda: [0.0] * 2)
    subgoal: Point = field(default_factory=Point)
    subgoal_index: uint32 = 0
    subgoal_count: uint32 = 0
    reinforcement: float64 = 0.0
    mode: uint8 = 0
    reason: str = ""


@dataclass
@annotate.final
class Clock(IdlStruct, typename="rosgraph_msgs::msg::dds_::Clock_"):
    clock: Time = field(default_factory=Time)


RELIABLE = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(seconds=1)),
               Policy.Durability.Volatile, Policy.History.KeepLast(10))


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


def stamp_key(t):
    return (int(t.sec), int(t.nanosec))


def main():
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))

    def reader(name, cls):
        r = DataReader(dp, Topic(dp, "rt/" + name, cls), qos=RELIABLE)
        wait_until(lambda: len(r.get_matched_publications()) > 0, f"a writer of {name}")
        return r

    poses = reader("pose", PoseStamped)
    obstacles = reader("obstacles", CircleObstacleArray)
    goals = reader("goal_pose", PoseStamped)
    clocks = reader("clock", Clock)
    step_w = DataWriter(dp, Topic(dp, "rt/step", StepCommand), qos=RELIABLE)
    wait_until(lambda: len(step_w.get_matched_subscriptions()) > 0, "a reader of step")

    goal = []
    wait_until(lambda: goal.extend(goals.take(N=10)) or goal, "goal_pose")
    g = goal[-1].pose.position
    obst = []
    wait_until(lambda: obst.extend(obstacles.take(N=10)) or obst, "obstacles")
    seen_clock = []

    def next_pose(after):
        """The first pose whose stamp differs from `after` (the simulator's next state)."""
        box = []

        def got():
            seen_clock.extend(stamp_key(c.clock) for c in clocks.take(N=50))
            for p in poses.take(N=50):
                if after is None or stamp_key(p.header.stamp) != after:
                    box.append(p)
            return box
        wait_until(got, "a new pose")
        return box[-1]

    pose = next_pose(None)
    start = [pose.pose.position.x, pose.pose.position.y]
    targets, observed, stamps = [], [], []
    late = None
    while len(targets) < 60:
        p = pose.pose.position
        dx, dy = g.x - p.x, g.y - p.y
        d = math.hypot(dx, dy)
        if d < 0.05:
            break
        k = min(STEP, d) / d
        t = (p.x + k * dx, p.y + k * dy)
        step = StepCommand(header=pose.header, target=Point(x=t[0], y=t[1]),
                           displacement=Vector3(x=t[0] - p.x, y=t[1] - p.y),
                           subgoal=Point(x=g.x, y=g.y), subgoal_index=0, subgoal_count=1, mode=0)
        step_w.write(step)
        targets.append(list(t))
        stamps.append(stamp_key(pose.header.stamp))
        pose = next_pose(stamp_key(pose.header.stamp))
        observed.append([pose.pose.position.x, pose.pose.position.y])
        if len(targets) == 2 and late is None:
            # The first step again, late: computed from a state that is gone.
            old = StepCommand(header=Header(stamp=Time(sec=stamps[0][0], nanosec=stamps[0][1]),
                                            frame_id="map"),
                              target=Point(x=9.9, y=0.1), subgoal=Point(x=g.x, y=g.y),
                              subgoal_index=0, subgoal_count=1, mode=0)
            step_w.write(old)
            late = True
    time.sleep(0.3)
    after = [[p.pose.position.x, p.pose.position.y] for p in poses.take(N=100)]
    seen_clock.extend(stamp_key(c.clock) for c in clocks.take(N=100))
    print(json.dumps({
        "goal": [g.x, g.y],
        "frame": goal[-1].header.frame_id,
        "obstacles": [[o.center.x, o.center.y, o.radius, o.velocity.x, o.velocity.y]
                      for o in obst[-1].obstacles],
        "start": start,
        "targets": targets,
        "observed": observed,
        "stamps": stamps,
        "clock": seen_clock,
        "after": after,
    }))


if __name__ == "__main__":
    main()
