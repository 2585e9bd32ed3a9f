"""The DDS side of tests/py/irsim_bridge.py: what the bridge publishes to `reflex-nav node`
(in the ROS 2 wire types of ros_msgs.py, with the QoS of robot_peer.py) and what it reads
back, and the node's process (one per world)."""

import math
import os
import signal
import subprocess
import time

from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

from ros_msgs import (
    CircleObstacleArray, Clock, Header, LaserScan, Log, Odometry, Point, Pose, PoseStamped,
    PoseWithCovariance, StepCommand, TFMessage, Twist, TwistWithCovariance, Vector3,
    BEST_EFFORT, RELIABLE, SENSOR_DATA, TF, TF_STATIC,
)
from robot_peer import CLOCK_QOS
from tf_scan_peer import compose, edge, inverse, quat, stamp

MODE_GOAL_REACHED = 3
CLOCK_AGAIN = 0.25  # wall seconds without the period's step before /clock is sent again
REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def start_node(binary, ros_args, log_path):
    """`binary node --ros-args ros_args` from the repository's root, its output to log_path."""
    log = open(log_path, "w")
    env = {k: v for (k, v) in os.environ.items() if k != "RMW_IMPLEMENTATION"}
    return subprocess.Popen([binary, "node", "--ros-args", *ros_args], cwd=REPO, env=env,
                            stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT)


def stop_node(proc):
    """SIGTERM, then SIGKILL after 5 s."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(5.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


class Link:
    """The bridge's DDS endpoints and what the node said during the current world."""

    def __init__(self, domain, odom_in_map, laser_on_base):
        dp = self.dp = DomainParticipant(domain)
        t = lambda name, cls: Topic(dp, name, cls)
        self.odom_in_map, self.laser_on_base = odom_in_map, laser_on_base
        self.static_w = DataWriter(dp, t("rt/tf_static", TFMessage), qos=TF_STATIC)
        self.static_w.write(TFMessage(transforms=[edge("map", "odom", *odom_in_map, t=0.0),
                                                  edge("base_link", "laser", *laser_on_base, t=0.0)]))
        self.clock_w = DataWriter(dp, t("rt/clock", Clock), qos=CLOCK_QOS)
        self.tf_w = DataWriter(dp, t("rt/tf", TFMessage), qos=TF)
        self.scan_w = DataWriter(dp, t("rt/scan", LaserScan), qos=SENSOR_DATA)
        self.odom_w = DataWriter(dp, t("rt/odom", Odometry), qos=RELIABLE)
        self.goal_w = DataWriter(dp, t("rt/goal_pose", PoseStamped), qos=RELIABLE)
        self.cmd_r = DataReader(dp, t("rt/cmd_vel", Twist), qos=RELIABLE)
        self.step_r = DataReader(dp, t("rt/step", StepCommand), qos=RELIABLE)
        self.log_r = DataReader(dp, t("rt/rosout", Log), qos=RELIABLE)
        self.circles_r = DataReader(dp, t("rt/reflex_nav/scan_obstacles", CircleObstacleArray), qos=BEST_EFFORT)
        self.reset()

    def reset(self):
        """Forgets what an earlier node said."""
        for r in (self.cmd_r, self.step_r, self.log_r, self.circles_r):
            r.take(N=1000)
        self.twist, self.goal_reached = (0.0, 0.0), False
        self.modes, self.shielded, self.rejected, self.late = {}, 0, 0, 0
        self.scan_circles_max, self.last_reason, self.publishers_max = 0, "", 0

    def matched(self):
        return bool(self.tf_w.get_matched_subscriptions() and self.clock_w.get_matched_subscriptions()
                    and self.scan_w.get_matched_subscriptions() and self.goal_w.get_matched_subscriptions()
                    and self.cmd_r.get_matched_publications() and self.step_r.get_matched_publications())

    def others(self):
        """Whether something else (a node not started by the bridge) is on the domain."""
        return bool(self.cmd_r.get_matched_publications() or self.step_r.get_matched_publications())

    def others_described(self):
        return [str(m) for m in self.cmd_r.get_matched_publications() + self.step_r.get_matched_publications()]

    def wait_matched(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end and not self.matched():
            time.sleep(0.05)
        return self.matched()

    def wait_unmatched(self, seconds):
        """Until the last node's endpoints are gone, so that the next one's are new."""
        end = time.monotonic() + seconds
        while time.monotonic() < end and (self.tf_w.get_matched_subscriptions() or self.others()):
            time.sleep(0.05)

    def publish(self, t, sim, goal):
        """/clock, the scan, /tf and odom at simulated time t (and the goal, if given)."""
        self.clock_w.write(Clock(clock=stamp(t)))
        self.scan_w.write(self.scan_msg(t, sim))
        pose = compose(inverse(self.odom_in_map), sim.pose())
        self.tf_w.write(TFMessage(transforms=[edge("odom", "base_link", *pose, t=t)]))
        self.odom_w.write(self.odom_msg(t, pose, sim.velocity()))
        if goal is not None:
            self.goal_w.write(PoseStamped(header=Header(stamp=stamp(t), frame_id="map"),
                                          pose=Pose(position=Point(x=goal[0], y=goal[1]), orientation=quat(0.0))))

    def scan_msg(self, t, sim):
        r, a0, inc = sim.scan()
        return LaserScan(header=Header(stamp=stamp(t), frame_id="laser"), angle_min=a0,
                         angle_max=a0 + (len(r) - 1) * inc, angle_increment=inc, scan_time=0.0,
                         range_min=0.05, range_max=6.0, ranges=[float(x) for x in r], intensities=[])

    def odom_msg(self, t, pose, velocity):
        x, y, th = pose
        return Odometry(header=Header(stamp=stamp(t), frame_id="odom"), child_frame_id="base_link",
                        pose=PoseWithCovariance(pose=Pose(position=Point(x=x, y=y), orientation=quat(th))),
                        twist=TwistWithCovariance(twist=Twist(linear=Vector3(x=velocity[0]),
                                                              angular=Vector3(z=velocity[1]))))

    def await_step(self, t, seconds, goal=None):
        """The node's step for the pose of time t (and the cmd_vel sent just before it), or
        None after `seconds` of wall time (counted as late). With `goal`: only a step whose
        subgoal is it."""
        end, again = time.monotonic() + seconds, time.monotonic() + CLOCK_AGAIN
        while time.monotonic() < end:
            if time.monotonic() > again:  # /clock is best effort: a lost one stalls the node
                self.clock_w.write(Clock(clock=stamp(t)))
                again = time.monotonic() + CLOCK_AGAIN
            self.take_side_channels()
            for st in self.step_r.take(N=100):
                if isinstance(st, StepCommand) and self.count_step(st, t, goal):
                    self.take_twist(0.2)
                    return st
            time.sleep(0.001)
        if goal is None:
            self.late += 1
        return None

    def count_step(self, st, t, goal):
        at = st.header.stamp.sec + st.header.stamp.nanosec * 1e-9
        self.modes[int(st.mode)] = self.modes.get(int(st.mode), 0) + 1
        self.shielded += "shield:" in st.reason
        self.goal_reached |= int(st.mode) == MODE_GOAL_REACHED
        self.last_reason = st.reason
        if goal is not None:
            return math.dist((st.subgoal.x, st.subgoal.y), goal) < 1e-6
        return at >= t - 1e-6

    def take_twist(self, seconds):
        """The newest cmd_vel; waits up to `seconds` for one if none is queued."""
        end = time.monotonic() + seconds
        while True:
            got = [tw for tw in self.cmd_r.take(N=100) if isinstance(tw, Twist)]
            if got:
                self.twist = (got[-1].linear.x, got[-1].angular.z)
                return
            if time.monotonic() >= end:
                return
            time.sleep(0.001)

    def take_side_channels(self):
        self.publishers_max = max(self.publishers_max, len(self.cmd_r.get_matched_publications()))
        for m in self.log_r.take(N=100):
            if isinstance(m, Log) and "rejected a message" in m.msg:
                self.rejected += 1
        for c in self.circles_r.take(N=100):
            if isinstance(c, CircleObstacleArray):
                self.scan_circles_max = max(self.scan_circles_max, len(c.obstacles))

    def counts(self):
        names = {0: "deterministic", 1: "learning", 2: "stopped", 3: "goal_reached", 4: "stuck"}
        return {"steps": {names.get(k, str(k)): v for (k, v) in sorted(self.modes.items())},
                "shielded": self.shielded, "rejected": self.rejected, "late": self.late,
                "scan_circles_max": self.scan_circles_max, "last_reason": self.last_reason,
                "cmd_vel_publishers": self.publishers_max}
