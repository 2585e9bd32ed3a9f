"""Cyclone DDS peer for the node's `follow_path` action (nav2_msgs/action/FollowPath) in the
rmw_cyclonedds mapping: a Nav2-like action client plus a holonomic robot that integrates the
node's cmd_vel at 20 Hz and publishes its pose and the paper's obstacles.

Scenario `follow_path`: a short path to its end (feedback, result), a second goal canceled,
a goal preempted by a new one, an empty path; then a late reader of the status topic.
`--rolling`: the same in Rolling's layout (node run with follow_path_layout:=rolling): goals
with `path_handler_id`, feedback a TrackingFeedback, recorded as
[distance_to_goal, speed, remaining_path_length, current_path_index,
position_tracking_error, heading_tracking_error, robot x, robot y, frame_id].
Scenario `checkers` (Nav2's checkers and speed limits; the robot turns with the node's
angular speed): a goal with an unknown controller id; a bt_navigator stand-in re-sending a
path every second (each goal preempting the last) to a last pose whose heading differs from
the approach; speed limits of NaN, -1 and 40 % while a goal runs; then a robot that cannot
move (its pose never changes) with the path re-sent all the while.
Prints one JSON object; the Rust test (tests/follow_path.rs) decides what is right.
"""

import math

import json
import os
import random
import sys
import time

from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

from ros_msgs import (
    Time, Header, Point, Quaternion, Pose, PoseStamped, Twist, Path,
    CircleObstacle, CircleObstacleArray,
    GoalInfo, GoalStatusArray, FollowPathGoal, FollowPathFeedbackMessage,
    FollowPathSendGoalRequest, FollowPathSendGoalResponse,
    FollowPathGetResultRequest, FollowPathGetResultResponse,
    FollowPathGoalRolling, FollowPathSendGoalRequestRolling, FollowPathFeedbackMessageRolling,
    CancelGoalRequest, CancelGoalResponse, SpeedLimit,
    ParticipantEntitiesInfo,
    RELIABLE, LATCHED,
)

TIMEOUT = 40.0
ROLLING = "--rolling" in sys.argv
DT = 0.05
OBSTACLES = [(3.0, 6.0, 0.75), (6.0, 6.0, 0.75), (6.0, 3.0, 0.75)]


def fail(what):
    raise SystemExit(json.dumps({"error": what}))


def stamp():
    t = time.time()
    return Time(sec=int(t), nanosec=int((t - int(t)) * 1e9))


def pose(x, y, yaw=0.0):
    q = Quaternion(z=math.sin(yaw / 2), w=math.cos(yaw / 2))
    return PoseStamped(header=Header(stamp=stamp(), frame_id="map"),
                       pose=Pose(position=Point(x=x, y=y), orientation=q))


class Peer:
    def __init__(self, action="/follow_path"):
        self.dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
        self.client_id = random.getrandbits(63) | 1
        self.seq = 0
        self.x, self.y, self.yaw = 3.0, 3.0, 0.0
        self.frozen = False  # a robot that cannot move: its pose never changes
        self.max_wz = 0.0  # the highest angular speed commanded
        self.results = {}  # get_result replies by seq, taken while ticking
        self.twist = Twist()
        self.twists = []
        self.pose_w = DataWriter(self.dp, Topic(self.dp, "rt/pose", PoseStamped), qos=RELIABLE)
        self.obst_w = DataWriter(self.dp, Topic(self.dp, "rt/obstacles", CircleObstacleArray), qos=RELIABLE)
        self.cmd_r = DataReader(self.dp, Topic(self.dp, "rt/cmd_vel", Twist), qos=RELIABLE)
        self.speed_w = DataWriter(self.dp, Topic(self.dp, "rt/speed_limit", SpeedLimit), qos=RELIABLE)
        base = action + "/_action/"
        self.services = {}
        send_goal = FollowPathSendGoalRequestRolling if ROLLING else FollowPathSendGoalRequest
        self.feedback_type = FollowPathFeedbackMessageRolling if ROLLING else FollowPathFeedbackMessage
        for name, req, resp in [("send_goal", send_goal, FollowPathSendGoalResponse),
                                ("get_result", FollowPathGetResultRequest, FollowPathGetResultResponse),
                                ("cancel_goal", CancelGoalRequest, CancelGoalResponse)]:
            w = DataWriter(self.dp, Topic(self.dp, "rq" + base + name + "Request", req), qos=RELIABLE)
            r = DataReader(self.dp, Topic(self.dp, "rr" + base + name + "Reply", resp), qos=RELIABLE)
            self.services[name] = (w, r)
        self.feedback_r = DataReader(self.dp, Topic(self.dp, "rt" + base + "feedback", self.feedback_type), qos=RELIABLE)
        self.status_topic = Topic(self.dp, "rt" + base + "status", GoalStatusArray)
        self.feedback = {}
        self.pending = {}  # (service, seq) -> reply
        end = time.monotonic() + TIMEOUT
        while time.monotonic() < end:
            ok = all(len(w.get_matched_subscriptions()) > 0 and len(r.get_matched_publications()) > 0
                     for (w, r) in self.services.values())
            if ok and len(self.pose_w.get_matched_subscriptions()) > 0 and len(self.cmd_r.get_matched_publications()) > 0:
                break
            time.sleep(0.05)
        else:
            fail("discovery of the node's action and topics")

    def tick(self):
        """One period of the robot: integrate the last twist, publish pose and obstacles,
        collect feedback."""
        for t in self.cmd_r.take(N=50):
            if isinstance(t, Twist):
                self.twist = t
                self.twists.append((time.monotonic(), t.linear.x, t.linear.y))
                self.max_wz = max(self.max_wz, t.angular.z)
        if not self.frozen:
            # The twist is in the robot's frame.
            c, s = math.cos(self.yaw), math.sin(self.yaw)
            self.x += (c * self.twist.linear.x - s * self.twist.linear.y) * DT
            self.y += (s * self.twist.linear.x + c * self.twist.linear.y) * DT
            self.yaw += self.twist.angular.z * DT
        self.pose_w.write(pose(self.x, self.y, self.yaw))
        self.obst_w.write(CircleObstacleArray(header=Header(stamp=stamp(), frame_id="map"),
                                              obstacles=[CircleObstacle(center=Point(x=a, y=b), radius=r) for (a, b, r) in OBSTACLES]))
        for resp in self.services["get_result"][1].take(N=10):
            if resp.client == self.client_id:
                self.results[resp.seq] = resp
        for f in self.feedback_r.take(N=50):
            if isinstance(f, FollowPathFeedbackMessageRolling):
                t = f.tracking_feedback
                self.feedback.setdefault(bytes(f.goal_id), []).append(
                    [t.distance_to_goal, t.speed, t.remaining_path_length, t.current_path_index,
                     t.position_tracking_error, t.heading_tracking_error,
                     t.robot_pose.pose.position.x, t.robot_pose.pose.position.y, t.header.frame_id])
            elif isinstance(f, FollowPathFeedbackMessage):
                self.feedback.setdefault(bytes(f.goal_id), []).append([f.feedback.distance_to_goal, f.feedback.speed])
        time.sleep(DT)

    def call(self, name, req, timeout=TIMEOUT):
        """Sends a request with the rmw_cyclonedds header; drives the robot until its reply."""
        w, r = self.services[name]
        self.seq += 1
        req.client, req.seq = self.client_id, self.seq
        w.write(req)
        end = time.monotonic() + timeout
        resend = time.monotonic() + 2.0
        while time.monotonic() < end:
            for resp in r.take(N=10):
                if resp.client == self.client_id and resp.seq == req.seq:
                    return resp
                if name == "get_result" and resp.client == self.client_id:
                    self.results[resp.seq] = resp
            if req.seq in self.results:
                return self.results.pop(req.seq)
            if name != "get_result" and time.monotonic() > resend:
                w.write(req)  # the node's side may have matched our writer late (volatile)
                resend = time.monotonic() + 2.0
            self.tick()
        fail(f"no reply to {name}")

    def send_goal(self, points, final_yaw=0.0, controller_id=""):
        gid = [random.getrandbits(8) for _ in range(16)]
        poses = [pose(x, y, final_yaw if k == len(points) - 1 else 0.0) for k, (x, y) in enumerate(points)]
        path = Path(header=Header(stamp=stamp(), frame_id="map"), poses=poses)
        if ROLLING:
            req = FollowPathSendGoalRequestRolling(goal_id=gid, goal=FollowPathGoalRolling(path=path, path_handler_id="PathHandler"))
        else:
            req = FollowPathSendGoalRequest(goal_id=gid, goal=FollowPathGoal(path=path, controller_id=controller_id))
        resp = self.call("send_goal", req)
        return gid, bool(resp.accepted)

    def result(self, gid, timeout=TIMEOUT):
        resp = self.call("get_result", FollowPathGetResultRequest(goal_id=gid), timeout)
        return {"status": int(resp.status), "error_code": int(resp.result.error_code), "error_msg": resp.result.error_msg}

    def cancel(self, gid):
        resp = self.call("cancel_goal", CancelGoalRequest(goal_info=GoalInfo(goal_id=gid)))
        return {"return_code": int(resp.return_code), "canceling": [bytes(g.goal_id).hex() for g in resp.goals_canceling]}

    def ask_result(self, gid):
        """A get_result request whose reply `tick` keeps in `results`; returns its seq."""
        w, _ = self.services["get_result"]
        self.seq += 1
        w.write(FollowPathGetResultRequest(client=self.client_id, seq=self.seq, goal_id=gid))
        return self.seq

    def bt_navigator(self, points, final_yaw=0.0, timeout=TIMEOUT):
        """bt_navigator's FollowPath node: the path sent again every second as a new goal
        (preempting the running one), controller_id FollowPath, until a goal ends other than
        preempted. Returns the goals' ends in order and the seconds from the first goal to
        the last end."""
        asked, ends = [], []
        t0 = time.monotonic()
        next_send = t0
        while time.monotonic() < t0 + timeout:
            if time.monotonic() >= next_send:
                gid, _ = self.send_goal(points, final_yaw, "FollowPath")
                asked.append(self.ask_result(gid))
                next_send += 1.0
            self.tick()
            for seq in [q for q in asked if q in self.results]:
                asked.remove(seq)
                r = self.results.pop(seq)
                ends.append({"status": int(r.status), "error_code": int(r.result.error_code),
                             "error_msg": r.result.error_msg, "t": time.monotonic() - t0})
                if "preempted" not in r.result.error_msg:
                    return {"ends": ends, "elapsed": ends[-1]["t"], "goals": len(ends) + len(asked)}
        fail("bt_navigator: no goal ended")

    def speed_limit(self, percentage, value):
        self.speed_w.write(SpeedLimit(header=Header(stamp=stamp(), frame_id="map"),
                                      percentage=percentage, speed_limit=value))

    def top_speed(self, seconds, skip=0.3):
        """Runs `seconds`; the highest commanded linear speed after the first `skip` s."""
        start = time.monotonic()
        self.run_for(seconds)
        return max((math.hypot(vx, vy) for (t, vx, vy) in self.twists if t > start + skip), default=0.0)

    def run_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.tick()


def scenario_follow_path():
    p = Peer()
    for _ in range(10):
        p.tick()
    out = {}
    # 1. A short path around nothing: to its end.
    g1, acc = p.send_goal([(3.5, 2.6), (4.2, 2.2)])
    r1 = p.result(g1)
    out["reach"] = {"accepted": acc, **r1, "feedback": p.feedback.get(bytes(g1), []), "at": [p.x, p.y]}
    # 2. A long path, canceled after 1 s: the robot stops.
    g2, acc = p.send_goal([(4.0, 5.0), (8.0, 8.0)])
    p.run_for(1.0)
    c = p.cancel(g2)
    t_cancel = time.monotonic()
    r2 = p.result(g2)
    p.run_for(1.0)
    after = [[vx, vy] for (t, vx, vy) in p.twists if t > t_cancel + 0.3]
    out["cancel"] = {"accepted": acc, **c, **r2, "id": bytes(g2).hex(), "twists_after": after,
                     "feedback": len(p.feedback.get(bytes(g2), []))}
    # 3. Preemption: a goal, then another one at once.
    g3, _ = p.send_goal([(8.0, 8.0)])
    p.run_for(0.5)
    g4, _ = p.send_goal([(4.0, 5.0)])
    r3 = p.result(g3, 5.0)
    p.run_for(0.5)
    c4 = p.cancel(g4)
    r4 = p.result(g4)
    out["preempt"] = {"first": r3, "second_cancel": c4, "second": r4}
    # 4. An empty path.
    g5, acc = p.send_goal([])
    out["empty"] = {"accepted": acc, **p.result(g5, 10.0)}
    # 5. A late reader of the (transient local) status topic gets the goals' states.
    sr = DataReader(p.dp, p.status_topic, qos=LATCHED)
    statuses = {}
    end = time.monotonic() + 10.0
    while time.monotonic() < end and bytes(g5).hex() not in statuses:
        for a in sr.take(N=10):
            if isinstance(a, GoalStatusArray):
                statuses = {bytes(s.goal_info.goal_id).hex(): int(s.status) for s in a.status_list}
        time.sleep(0.05)
    out["status"] = {k: statuses.get(bytes(g).hex()) for k, g in
                     [("reach", g1), ("cancel", g2), ("preempted", g3), ("second", g4), ("empty", g5)]}
    return out


def scenario_checkers():
    p = Peer()
    end = time.monotonic() + TIMEOUT
    while len(p.speed_w.get_matched_subscriptions()) == 0 and time.monotonic() < end:
        p.tick()
    for _ in range(10):
        p.tick()
    out = {}
    # 1. An unknown controller id, no goal running.
    g, acc = p.send_goal([(3.5, 3.0)], 0.0, "DWB")
    out["unknown_controller"] = {"accepted": acc, **p.result(g, 10.0)}
    # 2. To (4.2, 2.2), approached heading about -0.6 rad; its last pose faces +y.
    out["heading"] = p.bt_navigator([(4.2, 2.2)], math.pi / 2)
    out["heading"].update(at=[p.x, p.y, p.yaw],
                          turned=p.max_wz)
    # 3. Speed limits while a goal runs: NaN and -1 refused (the speed unchanged), 40 % obeyed.
    g, _ = p.send_goal([(4.2, 5.2)])
    speeds = {"none": p.top_speed(1.5, 0.5)}
    p.speed_limit(False, float("nan"))
    p.run_for(1.1)  # the node reports rejections at most once a second per topic
    p.speed_limit(False, -1.0)
    speeds["bad"] = p.top_speed(1.5)
    p.speed_limit(True, 40.0)
    speeds["percent_40"] = p.top_speed(1.5)
    p.cancel(g)
    p.result(g, 10.0)
    out["speed"] = speeds
    # 4. A robot that cannot move, the path re-sent every second.
    p.frozen = True
    out["stuck"] = p.bt_navigator([(8.0, 1.0)])
    return out


def scenario_graph():
    """The node's entry in ros_discovery_info, its reader and writer GIDs resolved to topic
    names through Cyclone's own DDS discovery (the builtin publication/subscription
    topics): what `ros2 node info` does."""
    from cyclonedds.builtin import BuiltinDataReader, BuiltinTopicDcpsPublication, BuiltinTopicDcpsSubscription
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    info = DataReader(dp, Topic(dp, "ros_discovery_info", ParticipantEntitiesInfo), qos=LATCHED)
    pubs = BuiltinDataReader(dp, BuiltinTopicDcpsPublication)
    subs = BuiltinDataReader(dp, BuiltinTopicDcpsSubscription)
    topics = {}
    node = None
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end:
        for e in pubs.take(N=200) + subs.take(N=200):
            topics[e.key.bytes] = e.topic_name
        for p in info.take(N=20):
            for n in p.node_entities_info_seq:
                if n.node_name == "reflex_nav":
                    node = n
        if node is not None:
            readers = [topics.get(bytes(g.data[:16])) for g in node.reader_gid_seq]
            writers = [topics.get(bytes(g.data[:16])) for g in node.writer_gid_seq]
            if "rq/follow_path/_action/send_goalRequest" in readers and None not in readers + writers:
                break
        time.sleep(0.1)
    if node is None:
        fail("no reflex_nav entry in ros_discovery_info")
    return {"readers": readers, "writers": writers}


if __name__ == "__main__":
    print(json.dumps(globals()["scenario_" + sys.argv[1]]()))
