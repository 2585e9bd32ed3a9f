"""Cyclone DDS peer: a holonomic robot that the node knows only through /tf_static, /tf and a
LaserScan (never a pose or an obstacle topic) and drives by cmd_vel, plus a Nav2-like
FollowPath client in the rmw_cyclonedds mapping (`follow_path/_action/send_goal`, ...).
/tf_static is written before the node starts: the peer prints `static-sent`, then the test
starts the node. Every message is stamped with the peer's clock: the wall clock, or with
`sim_time` a simulated clock that it publishes on /clock.

Scenarios (one JSON object on stdout; the Rust test decides what is right):
- `drive_to_goal`, `follow_path_on_tf` (issue 10, "How it will be checked"): a goal_pose
  (8, 8) in map from (3, 3) until the node says goal reached; a FollowPath goal to its end
  (feedback, result), a second one canceled, and an empty path.
- `both`: a circle only on `obstacles` besides the scan (obstacle_source both).
- `sim_time`: /clock runs at 0.4 x wall time from 1000 s, and only after the node said it
  waits for it; a FollowPath goal to its end; a second one during which /tf stops
  (TF_ERROR); a third with the robot's wheels blocked (FAILED_TO_MAKE_PROGRESS). The times
  of the node's reactions are reported in wall and in simulated seconds.
"""

import json
import math
import os
import random
import sys
import time

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

from ros_msgs import (
    CircleObstacle, CircleObstacleArray, Clock, Header, Log, Path, Point, Pose, PoseStamped, StepCommand, Time, TFMessage, Twist,
    LaserScan, GoalInfo, FollowPathGoal, FollowPathFeedbackMessage, FollowPathSendGoalRequest,
    FollowPathSendGoalResponse, FollowPathGetResultRequest, FollowPathGetResultResponse,
    CancelGoalRequest, CancelGoalResponse, RELIABLE, TF, TF_STATIC, SENSOR_DATA,
)
from tf_scan_peer import (
    BEAMS, GOAL, LASER_ON_BASE, ODOM_IN_MAP, RANGE_MAX, clearance, compose, edge, inverse, quat, ray,
)

TIMEOUT = 60.0
DT = 0.05
MODE_STOPPED, MODE_GOAL_REACHED = 2, 3
# rclcpp's ClockQoS: best effort, volatile, keep last 1.
CLOCK_QOS = Qos(Policy.Reliability.BestEffort, Policy.Durability.Volatile, Policy.History.KeepLast(1))


def fail(what):
    raise SystemExit(json.dumps({"error": what}))


class PeerClock:
    """Wall time, or simulated time: `t0` until start(), then t0 + factor x wall seconds."""

    def __init__(self, factor=None, t0=1000.0):
        self.factor, self.t0, self.m0 = factor, t0, None

    def start(self):
        self.m0 = time.monotonic()

    def now(self):
        if self.factor is None:
            return time.time()
        if self.m0 is None:
            return self.t0
        return self.t0 + self.factor * (time.monotonic() - self.m0)

    def stamp(self, t=None):
        t = self.now() if t is None else t
        return Time(sec=int(t), nanosec=int((t - int(t)) * 1e9))


class Robot:
    def __init__(self, dp, clock, start=(3.0, 3.0)):
        self.dp, self.clock = dp, clock
        t = lambda n, c: Topic(dp, n, c)
        self.static_w = DataWriter(dp, t("rt/tf_static", TFMessage), qos=TF_STATIC)
        self.static_w.write(TFMessage(transforms=[edge("map", "odom", *ODOM_IN_MAP, t=clock.now()),
                                                  edge("base_link", "laser", *LASER_ON_BASE, t=clock.now())]))
        print("static-sent", flush=True)
        self.tf_w = DataWriter(dp, t("rt/tf", TFMessage), qos=TF)
        self.scan_w = DataWriter(dp, t("rt/scan", LaserScan), qos=SENSOR_DATA)
        self.clock_w = DataWriter(dp, t("rt/clock", Clock), qos=CLOCK_QOS) if clock.factor else None
        # /pose as well when a scenario sets it (the node's pose_source topic).
        self.pose_w = None
        self.cmd_r = DataReader(dp, t("rt/cmd_vel", Twist), qos=RELIABLE)
        self.step_r = DataReader(dp, t("rt/step", StepCommand), qos=RELIABLE)
        self.log_r = DataReader(dp, t("rt/rosout", Log), qos=RELIABLE)
        sx, sy = start
        self.pose = (sx, sy, math.atan2(GOAL[1] - sy, GOAL[0] - sx))
        self.twist, self.twist_at, self.last = (0.0, 0.0, 0.0), -1e18, clock.now()
        self.publish_tf, self.clock_running, self.wheels_blocked = True, False, False
        self.steps, self.rosout, self.twists = [], [], []
        self.collision, self.min_clear, self.ticks = None, math.inf, 0

    def tick(self):
        """One wall period: /clock, cmd_vel integrated over the elapsed clock time, /tf, the
        scan every second period, and what the node said."""
        self.ticks += 1
        now = self.clock.now()
        if self.clock_w is not None and self.clock_running:
            self.clock_w.write(Clock(clock=self.clock.stamp(now)))
        for tw in self.cmd_r.take(N=50):
            if isinstance(tw, Twist):
                self.twist, self.twist_at = (tw.linear.x, tw.linear.y, tw.angular.z), now
                self.twists.append((time.monotonic(), tw.linear.x, tw.linear.y))
        dt, self.last = max(0.0, now - self.last), now  # a clock that went back moves nothing
        if now - self.twist_at < 0.5 and not self.wheels_blocked and self.collision is None:
            x, y, th = self.pose
            c, s = math.cos(th), math.sin(th)
            vx, vy, w = self.twist
            self.pose = (x + dt * (c * vx - s * vy), y + dt * (s * vx + c * vy), th + dt * w)
            cl = clearance(self.pose[0], self.pose[1])
            self.min_clear = min(self.min_clear, cl)
            if cl < 0:
                self.collision = [self.pose[0], self.pose[1]]
        if self.publish_tf:
            o = compose(inverse(ODOM_IN_MAP), self.pose)
            self.tf_w.write(TFMessage(transforms=[edge("odom", "base_link", *o, t=now)]))
        if self.pose_w is not None:
            x, y, th = self.pose
            self.pose_w.write(PoseStamped(header=Header(stamp=self.clock.stamp(now), frame_id="map"),
                                          pose=Pose(position=Point(x=x, y=y), orientation=quat(th))))
        if self.ticks % 2 == 0:
            self.scan_w.write(self.scan(now))
        for st in self.step_r.take(N=50):
            if isinstance(st, StepCommand):
                self.steps.append({"wall": time.monotonic(), "clock": now, "mode": int(st.mode), "reason": st.reason,
                                   "stamp": st.header.stamp.sec + st.header.stamp.nanosec * 1e-9,
                                   "subgoal": [st.subgoal.x, st.subgoal.y]})
        for m in self.log_r.take(N=50):
            if isinstance(m, Log):
                self.rosout.append(m.msg)

    def scan(self, now):
        lx, ly, lt = compose(self.pose, LASER_ON_BASE)
        inc = 2 * math.pi / BEAMS
        ranges = [ray(lx, ly, lt - math.pi + i * inc) for i in range(BEAMS)]
        return LaserScan(header=Header(stamp=self.clock.stamp(now), frame_id="laser"), angle_min=-math.pi,
                         angle_max=-math.pi + (BEAMS - 1) * inc, angle_increment=inc,
                         range_min=0.05, range_max=RANGE_MAX, ranges=ranges, intensities=[])

    def run_for(self, seconds, until=lambda: False):
        end = time.monotonic() + seconds
        while time.monotonic() < end and not until():
            t = time.monotonic()
            self.tick()
            time.sleep(max(0.0, DT - (time.monotonic() - t)))

    def at(self):
        return [self.pose[0], self.pose[1]]


class FollowPathClient:
    """nav2_msgs/action/FollowPath in the rmw_cyclonedds mapping (client id and sequence
    number in front of every request); drives the robot while it waits."""

    def __init__(self, robot, action="/follow_path"):
        self.robot, dp = robot, robot.dp
        self.client_id, self.seq = random.getrandbits(63) | 1, 0
        base = action + "/_action/"
        self.services = {}
        for name, req, resp in [("send_goal", FollowPathSendGoalRequest, FollowPathSendGoalResponse),
                                ("get_result", FollowPathGetResultRequest, FollowPathGetResultResponse),
                                ("cancel_goal", CancelGoalRequest, CancelGoalResponse)]:
            w = DataWriter(dp, Topic(dp, "rq" + base + name + "Request", req), qos=RELIABLE)
            r = DataReader(dp, Topic(dp, "rr" + base + name + "Reply", resp), qos=RELIABLE)
            self.services[name] = (w, r)
        self.feedback_r = DataReader(dp, Topic(dp, "rt" + base + "feedback", FollowPathFeedbackMessage), qos=RELIABLE)
        self.feedback = {}
        inner = robot.tick

        def tick():  # feedback is taken on every period of the robot, not only in calls
            inner()
            for f in self.feedback_r.take(N=50):
                if isinstance(f, FollowPathFeedbackMessage):
                    self.feedback.setdefault(bytes(f.goal_id), []).append(
                        [f.feedback.distance_to_goal, f.feedback.speed])

        robot.tick = tick

    def matched(self):
        return all(w.get_matched_subscriptions() and r.get_matched_publications() for (w, r) in self.services.values())

    def call(self, name, req, timeout=TIMEOUT):
        w, r = self.services[name]
        self.seq += 1
        req.client, req.seq = self.client_id, self.seq
        w.write(req)
        end, resend = time.monotonic() + timeout, time.monotonic() + 2.0
        while time.monotonic() < end:
            for resp in r.take(N=10):
                if resp.client == self.client_id and resp.seq == req.seq:
                    return resp
            if name != "get_result" and time.monotonic() > resend:
                w.write(req)  # the node may have matched our writer late (volatile)
                resend = time.monotonic() + 2.0
            self.robot.run_for(DT)
        fail(f"no reply to {name}")

    def send_goal(self, points):
        gid = [random.getrandbits(8) for _ in range(16)]
        st = self.robot.clock.stamp()
        poses = [PoseStamped(header=Header(stamp=st, frame_id="map"),
                             pose=Pose(position=Point(x=x, y=y), orientation=quat(0.0))) for (x, y) in points]
        goal = FollowPathGoal(path=Path(header=Header(stamp=st, frame_id="map"), poses=poses))
        resp = self.call("send_goal", FollowPathSendGoalRequest(goal_id=gid, goal=goal))
        return gid, bool(resp.accepted)

    def result(self, gid, timeout=TIMEOUT):
        resp = self.call("get_result", FollowPathGetResultRequest(goal_id=gid), timeout)
        return {"status": int(resp.status), "error_code": int(resp.result.error_code),
                "error_msg": resp.result.error_msg, "wall": time.monotonic(), "clock": self.robot.clock.now()}

    def cancel(self, gid):
        resp = self.call("cancel_goal", CancelGoalRequest(goal_info=GoalInfo(goal_id=gid)))
        return {"return_code": int(resp.return_code), "canceling": [bytes(g.goal_id).hex() for g in resp.goals_canceling]}


def wait_for(what, pred):
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end and not pred():
        time.sleep(0.05)
    if not pred():
        fail(f"discovery: {what}")


def follow_path_checks(robot, client, reach_path, far_path):
    """A path to its end, a second goal canceled after 1 s, an empty path."""
    out = {}
    g1, acc = client.send_goal(reach_path)
    out["reach"] = {"accepted": acc, **client.result(g1), "feedback": client.feedback.get(bytes(g1), []),
                    "at": robot.at(), "end": list(reach_path[-1])}
    g2, acc = client.send_goal(far_path)
    robot.run_for(1.0)
    c = client.cancel(g2)
    t_cancel = time.monotonic()
    r2 = client.result(g2)
    robot.run_for(1.0)
    after = [[vx, vy] for (t, vx, vy) in robot.twists if t > t_cancel + 0.3]
    out["cancel"] = {"accepted": acc, **c, **r2, "id": bytes(g2).hex(), "twists_after": after,
                     "feedback": len(client.feedback.get(bytes(g2), []))}
    g3, acc = client.send_goal([])
    out["empty"] = {"accepted": acc, **client.result(g3, 10.0)}
    return out


def on_a_robot(with_goal_pose):
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    robot = Robot(dp, PeerClock())
    client = FollowPathClient(robot)
    goal_w = DataWriter(dp, Topic(dp, "rt/goal_pose", PoseStamped), qos=RELIABLE)
    wait_for("the node's topics and action", lambda: robot.tf_w.get_matched_subscriptions()
             and robot.cmd_r.get_matched_publications() and goal_w.get_matched_subscriptions() and client.matched())
    if not with_goal_pose:
        robot.run_for(0.5)
        return follow_path_checks(robot, client, [(3.5, 2.6), (4.2, 2.2)], [(4.0, 5.0), (8.0, 8.0)])
    goal = PoseStamped(header=Header(stamp=Time(), frame_id="map"),
                       pose=Pose(position=Point(x=GOAL[0], y=GOAL[1]), orientation=quat(0.0)))
    t0 = time.monotonic()
    confirmed = lambda: any(abs(s["subgoal"][0] - GOAL[0]) < 1e-9 and abs(s["subgoal"][1] - GOAL[1]) < 1e-9
                            for s in robot.steps)
    while time.monotonic() < t0 + 10.0 and not confirmed():
        goal_w.write(goal)
        robot.run_for(0.5, confirmed)
    reached = lambda: any(s["mode"] == MODE_GOAL_REACHED for s in robot.steps)
    robot.run_for(TIMEOUT, lambda: reached() or robot.collision is not None)
    return {"confirmed": confirmed(), "reached": reached(), "collision": robot.collision,
            "min_clearance": robot.min_clear, "end": robot.at(), "seconds": time.monotonic() - t0,
            "last_reason": robot.steps[-1]["reason"] if robot.steps else None}


def scenario_drive_to_goal():
    """goal_pose (8, 8) in map from (3, 3), until the node says goal reached (or 60 s)."""
    return on_a_robot(True)


def scenario_follow_path_on_tf():
    """From (3, 3): a short path to its end, a long one canceled, an empty one."""
    return on_a_robot(False)


def scenario_both():
    """obstacle_source both: besides the laser's view of the paper's obstacles, a circle
    only on `obstacles` (0.3 m at (3.75, 3.0)). A path straight through it, then one
    across the paper's obstacle at (6, 3), which is only in the scan. Reports the
    robot's clearance from the topic's circle and collisions with the real obstacles."""
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    robot = Robot(dp, PeerClock())
    client = FollowPathClient(robot)
    tx, ty, tr = 3.75, 3.0, 0.3
    obst_w = DataWriter(dp, Topic(dp, "rt/obstacles", CircleObstacleArray), qos=RELIABLE)
    msg = lambda: CircleObstacleArray(header=Header(stamp=robot.clock.stamp(), frame_id="map"),
                                      obstacles=[CircleObstacle(center=Point(x=tx, y=ty), radius=tr)])
    topic_clear = [math.inf]
    inner = robot.tick

    def tick():
        inner()
        if robot.ticks % 2 == 1:
            obst_w.write(msg())
        topic_clear[0] = min(topic_clear[0], math.hypot(robot.pose[0] - tx, robot.pose[1] - ty) - tr)

    robot.tick = tick
    wait_for("the node's topics and action", lambda: robot.tf_w.get_matched_subscriptions()
             and robot.cmd_r.get_matched_publications() and obst_w.get_matched_subscriptions() and client.matched())
    robot.run_for(0.5)
    g1, _ = client.send_goal([(4.5, 3.0)])
    r1 = client.result(g1)
    out = {"through_topic_circle": {**r1, "at": robot.at(), "topic_clearance": topic_clear[0],
                                    "collision": robot.collision}}
    # Away from the topic's circle, then across (6, 3): the segment (4, 2) -> (7.5, 3)
    # passes 0.43 m from its centre, inside it.
    g2, _ = client.send_goal([(4.0, 2.0), (7.5, 3.0)])
    r2 = client.result(g2)
    out["through_scan_obstacle"] = {**r2, "at": robot.at(), "collision": robot.collision,
                                    "min_clearance": robot.min_clear}
    return out


def first_after(steps, wall, pred):
    for s in steps:
        if s["wall"] > wall and pred(s):
            return s
    return None


def scenario_sim_time():
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    clock = PeerClock(factor=0.4, t0=1000.0)
    robot = Robot(dp, clock)
    client = FollowPathClient(robot)
    wait_for("the node's topics and action", lambda: robot.tf_w.get_matched_subscriptions()
             and robot.clock_w.get_matched_subscriptions() and robot.cmd_r.get_matched_publications()
             and client.matched())
    out = {}
    # 1. /tf and the scan but no /clock: the node must not step, and say why.
    said = lambda: any("waiting for the first /clock" in m for m in robot.rosout)
    t = time.monotonic()
    robot.run_for(1.5)
    robot.run_for(10.0, said)
    out["before_clock"] = {"steps": len(robot.steps), "said": said(), "seconds": time.monotonic() - t}
    clock.start()
    robot.clock_running = True
    # 2. A short path to its end, on simulated time.
    g1, _ = client.send_goal([(3.5, 2.6), (4.2, 2.2)])
    r1 = client.result(g1)
    out["reach"] = {**r1, "feedback": len(client.feedback.get(bytes(g1), [])), "at": robot.at(),
                    "stamps": [s["stamp"] for s in robot.steps], "clock_at_end": clock.now()}
    # 3. A long path; after 1 s /tf stops (the clock and the scan go on).
    g2, _ = client.send_goal([(4.0, 5.0), (8.0, 8.0)])
    robot.run_for(1.0)
    robot.publish_tf = False
    w_stop, c_stop = time.monotonic(), clock.now()
    r2 = client.result(g2)
    s = first_after(robot.steps, w_stop, lambda s: s["mode"] == MODE_STOPPED and "TF" in s["reason"])
    out["tf_stops"] = {**r2, "wall_after": r2["wall"] - w_stop, "clock_after": r2["clock"] - c_stop,
                       "first_stop": None if s is None else {"reason": s["reason"], "wall_after": s["wall"] - w_stop,
                                                             "clock_after": s["clock"] - c_stop}}
    # 4. /tf back, the wheels blocked: no progress for movement_time_allowance of simulated time.
    robot.publish_tf, robot.wheels_blocked = True, True
    g3, _ = client.send_goal([(3.0, 8.0)])
    w_start, c_start = time.monotonic(), clock.now()
    r3 = client.result(g3)
    out["stuck"] = {**r3, "wall_after": r3["wall"] - w_start, "clock_after": r3["clock"] - c_start}
    return out


def scenario_sim_time_drive():
    """goal_pose (4.2, 2.2) from (3, 3) on a /clock at 0.4 x wall time that starts 1.5 s
    after the node's topics matched, until the node says goal reached (or 40 s)."""
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    clock = PeerClock(factor=0.4, t0=1000.0)
    robot = Robot(dp, clock)
    goal_w = DataWriter(dp, Topic(dp, "rt/goal_pose", PoseStamped), qos=RELIABLE)
    wait_for("the node's topics", lambda: robot.tf_w.get_matched_subscriptions()
             and robot.clock_w.get_matched_subscriptions() and goal_w.get_matched_subscriptions())
    goal = PoseStamped(header=Header(stamp=Time(), frame_id="map"),
                       pose=Pose(position=Point(x=4.2, y=2.2), orientation=quat(0.0)))
    for _ in range(3):
        goal_w.write(goal)
        robot.run_for(0.5)
    before = len(robot.steps)
    clock.start()
    robot.clock_running = True
    reached = lambda: any(s["mode"] == MODE_GOAL_REACHED for s in robot.steps)
    robot.run_for(40.0, reached)
    robot.run_for(0.5)
    return {"steps_before_clock": before, "reached": reached(), "steps": len(robot.steps),
            "collision": robot.collision}


def scenario_sim_time_clock_back():
    """/pose and the scan on a /clock at 0.4 x wall time from 1000 s, a goal far away; after
    2 s of wall time /clock goes back to 5 s (a simulation reset) while /pose goes on. The
    node must say so and send no step while its time stands still."""
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    clock = PeerClock(factor=0.4, t0=1000.0)
    robot = Robot(dp, clock)
    robot.pose_w = DataWriter(dp, Topic(dp, "rt/pose", PoseStamped), qos=RELIABLE)
    goal_w = DataWriter(dp, Topic(dp, "rt/goal_pose", PoseStamped), qos=RELIABLE)
    wait_for("the node's topics", lambda: robot.pose_w.get_matched_subscriptions()
             and robot.clock_w.get_matched_subscriptions() and goal_w.get_matched_subscriptions())
    clock.start()
    robot.clock_running = True
    robot.run_for(0.5)
    goal_w.write(PoseStamped(header=Header(stamp=clock.stamp(), frame_id="map"),
                             pose=Pose(position=Point(x=9.0, y=9.0), orientation=quat(0.0))))
    robot.run_for(2.0)
    before = len(robot.steps)
    clock.t0, clock.m0 = 5.0, time.monotonic()
    went_back = lambda: any("/clock went back" in m for m in robot.rosout)
    robot.run_for(10.0, went_back)
    # A step the node sent before it heard the jump may still be on its way.
    w_said = time.monotonic() + 0.2
    robot.run_for(1.7)
    return {"steps_before": before, "said": went_back(),
            "steps_after": sum(1 for s in robot.steps if s["wall"] > w_said), "collision": robot.collision}


if __name__ == "__main__":
    print(json.dumps(globals()["scenario_" + sys.argv[1]]()), flush=True)
