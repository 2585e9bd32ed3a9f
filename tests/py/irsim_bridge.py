"""IR-SIM (the `ir-sim` package, headless) as a Cyclone DDS peer of `reflex-nav node`, in
lockstep simulated time; or, with `--controller dwa`, a plain dynamic-window controller
(tests/py/irsim_dwa.py) on the same scans and poses, without DDS. docs/irsim.md says how
to run it and what it measures.

The robot: differential drive, radius 0.2 m, 0.5 m/s and 1.5 rad/s, accelerations 1 m/s^2
and 3 rad/s^2 (IR-SIM's velocity window per step); a 360-beam lidar 0.1 m ahead of the
base, range 6 m, 1 cm Gaussian range noise (IR-SIM's generator, seeded by the world's
seed). Worlds: tests/py/irsim_worlds.py.

With `--controller node` the bridge starts the node itself, one process per world, from
`--node-bin` with the parameters docs/node.md gives for a robot ("On a robot"), made for
this one (NODE_ARGS), plus any given after `--`. Every period of `--dt` simulated seconds:
/clock, `scan` (sensor_msgs/LaserScan in `laser`), /tf odom -> base_link and `odom`
(nav_msgs/Odometry with the twist), all stamped with the simulated time; then it waits
for the node's `step` for that pose (and the `cmd_vel` sent with it) and steps IR-SIM by
`--dt` with the last command. /tf_static (map -> odom, base_link -> laser) goes out before
the node starts; the goal goes out on `goal_pose` (in map) until the node's step names it.

An episode whose `cmd_vel` had more than one publisher at some period (another node on
the domain) is reported as `interfered`. An episode ends at the goal (within --goal-tolerance of it; or when the node says goal
reached within --goal-tolerance + 0.05, its pose is a period old), on a collision
(IR-SIM's collision flag) or at --time-limit simulated seconds. One JSON line per episode,
then one summary line.
"""

import argparse
import contextlib
import json
import math
import os
import sys
import tempfile

os.environ.setdefault("MPLBACKEND", "Agg")  # headless: no display here

import numpy as np
import yaml

with contextlib.redirect_stdout(sys.stderr):  # IR-SIM prints its backend attempts on import
    import irsim

import irsim_dwa
import irsim_worlds

RADIUS = 0.2
MAX_V, MAX_W = 0.5, 1.5
ACCEL_V, ACCEL_W = 1.0, 3.0
LASER_ON_BASE = (0.1, 0.0, 0.0)
ODOM_IN_MAP = (0.5, -0.25, 0.1)
BEAMS, RANGE_MIN, RANGE_MAX, RANGE_NOISE = 360, 0.05, 6.0, 0.01
T0 = 100.0  # the simulated time of each world's first period (s)
NODE_ARGS = ["-p", "pose_source:=tf", "-p", "obstacle_source:=scan", "-p", "drive:=differential",
             "-p", "use_sim_time:=true", "-p", f"max_speed:={MAX_V}", "-p", f"max_angular_speed:={MAX_W}",
             # docs/node.md "On a robot": the body, no room but what is seen, the base's
             # limits (the scan's own enlargement stays the default 0.1).
             "-p", f"robot_radius:={RADIUS}", "-p", "room:=[]",
             "-p", f"max_accel:={ACCEL_V}", "-p", f"max_decel:={ACCEL_V}",
             "-p", f"max_angular_accel:={ACCEL_W}"]


class Sim:
    """One IR-SIM environment for a world (written as an IR-SIM world file)."""

    def __init__(self, world, dt, workdir):
        path = os.path.join(workdir, f"world-{world.scenario}-{world.seed}.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(world_file(world, dt), f)
        self.env = irsim.make(path, headless=True, seed=world.seed, log_level="ERROR")
        self.robot = self.env.robot_list[0]
        self.env.step([0.0, 0.0])  # the first scan
        self.path_length = 0.0

    def pose(self):
        s = self.robot.state.ravel()
        return (float(s[0]), float(s[1]), float(s[2]))

    def velocity(self):
        v = self.robot.velocity.ravel()
        return (float(v[0]), float(v[1]))

    def step(self, v, w):
        before = self.pose()
        self.env.step([v, w])
        self.path_length += math.dist(before[:2], self.pose()[:2])

    def collided(self):
        return bool(self.robot.collision_flag)

    def scan(self):
        """(ranges with +inf for no return, angle_min, angle_increment), in the laser's frame."""
        s = self.env.get_lidar_scan()
        r = np.asarray(s["ranges"], dtype=float).copy()
        r[~np.asarray(s["valid"]) & (r >= RANGE_MAX - 1e-9)] = np.inf
        return r, float(s["angle_min"]), float(s["angle_increment"])

    def scan_points(self):
        """The scan's returns as points in the world (N x 2)."""
        r, a0, inc = self.scan()
        x, y, th = compose(self.pose(), LASER_ON_BASE)
        a = th + a0 + inc * np.arange(len(r))
        hit = np.isfinite(r)
        return np.stack([x + r[hit] * np.cos(a[hit]), y + r[hit] * np.sin(a[hit])], axis=1)


def world_file(world, dt):
    """The IR-SIM world description of `world`: the robot, its lidar, the obstacles."""
    sx, sy = world.start
    heading = math.atan2(world.goal[1] - sy, world.goal[0] - sx)
    lidar = {"type": "lidar2d", "range_min": RANGE_MIN, "range_max": RANGE_MAX, "number": BEAMS,
             "angle_range": 2 * math.pi * (BEAMS - 1) / BEAMS, "noise": True, "std": RANGE_NOISE,
             "offset": list(LASER_ON_BASE)}
    robot = {"kinematics": {"name": "diff"}, "shape": {"name": "circle", "radius": RADIUS},
             "state": [sx, sy, heading], "goal": [world.goal[0], world.goal[1], 0.0],
             "vel_min": [-MAX_V, -MAX_W], "vel_max": [MAX_V, MAX_W], "acce": [ACCEL_V, ACCEL_W],
             "sensors": [lidar]}
    obstacles = [spec for (_, spec) in world.obstacles] + [irsim_worlds.boundary_spec()]
    return {"world": {"height": irsim_worlds.SIZE, "width": irsim_worlds.SIZE, "step_time": dt,
                      "sample_time": dt, "offset": [0, 0], "collision_mode": "stop"},
            "robot": [robot], "obstacle": obstacles}


def compose(a, b):
    """Pose b given in frame a, in a's parent."""
    (ax, ay, at), (bx, by, bt) = a, b
    c, s = math.cos(at), math.sin(at)
    return (ax + c * bx - s * by, ay + s * bx + c * by, at + bt)


def at_goal(sim, world, tol):
    return math.dist(sim.pose()[:2], world.goal) <= tol


def what_was_hit(world, sim):
    """The kind of the obstacle nearest the robot: wall, box, circle or boundary."""
    at = irsim_worlds.Point(*sim.pose()[:2])
    kinds = [irsim_worlds.kind(spec) for (_, spec) in world.obstacles] + ["boundary"]
    dists = [g.distance(at) for g in world.geometries() + [irsim_worlds.boundary()]]
    return kinds[int(np.argmin(dists))]


def episode_record(world, controller, outcome, sim, t, extra):
    return {"scenario": world.scenario, "seed": world.seed, "controller": controller, "outcome": outcome,
            "path_length": round(sim.path_length, 3), "sim_time": round(t, 2),
            "straight_line": round(world.straight_line(), 3),
            "start": [round(c, 3) for c in world.start], "goal": [round(c, 3) for c in world.goal],
            "end": [round(c, 3) for c in sim.pose()[:2]], **extra}


def run_dwa(world, args, workdir):
    """One episode with the dynamic-window controller."""
    sim = Sim(world, args.dt, workdir)
    dwa = irsim_dwa.Dwa(irsim_dwa.DwaParams(period=args.dt))
    t = 0.0
    while t < args.time_limit:
        if at_goal(sim, world, args.goal_tolerance):
            return episode_record(world, "dwa", "success", sim, t, {})
        v, w = dwa.command(sim.pose(), sim.velocity(), sim.scan_points(), world.goal)
        speed = abs(sim.velocity()[0])
        sim.step(v, w)
        t += args.dt
        if sim.collided():
            return episode_record(world, "dwa", "collision", sim, t,
                                  {"hit": what_was_hit(world, sim), "speed": round(speed, 3)})
    return episode_record(world, "dwa", "timeout", sim, t, {})


def run_node(world, args, workdir, link):
    """One episode with a node started for it."""
    import irsim_node  # DDS only where the node is the controller
    sim = Sim(world, args.dt, workdir)
    if link.others():
        raise SystemExit(json.dumps({"error": "something else publishes cmd_vel or step on this domain",
                                     "publishers": link.others_described()}))
    log = os.path.join(args.log_dir or workdir, f"node-{world.scenario}-{world.seed}.log")
    node = irsim_node.start_node(args.node_bin, NODE_ARGS + args.node_args, log)
    try:
        link.reset()
        if not link.wait_matched(30.0):
            raise SystemExit(json.dumps({"error": "the node's topics did not match", "log": log}))
        result = drive_with_node(world, args, sim, link)
    finally:
        irsim_node.stop_node(node)
        link.wait_unmatched(60.0)  # a killed node's endpoints go when their lease ends
    return {**result, "node_log": log}


def send_goal(world, args, sim, link):
    """The goal, every period until a step names it (at most 100), the robot standing
    still; returns whether it was named and the simulated time after."""
    t = T0
    for _ in range(100):
        link.publish(t, sim, world.goal)
        named = link.await_step(t, 0.3, goal=world.goal) is not None
        t += args.dt
        if named:
            return True, t
    return False, t


def drive_with_node(world, args, sim, link):
    """The episode: each period the inputs, the node's step, IR-SIM's step."""
    confirmed, t = send_goal(world, args, sim, link)
    start, (v, w), speed = t, (0.0, 0.0), 0.0
    outcome = "timeout" if confirmed else "goal_not_taken"
    while confirmed and t - start < args.time_limit:
        reached = link.goal_reached and at_goal(sim, world, args.goal_tolerance + 0.05)
        if at_goal(sim, world, args.goal_tolerance) or reached:
            outcome = "success"
            break
        link.publish(t, sim, None)
        step = link.await_step(t, args.step_timeout)
        v, w = link.twist if step is not None else (v, w)
        speed = abs(sim.velocity()[0])
        sim.step(v, w)
        t += args.dt
        if sim.collided():
            outcome = "collision"
            break
    if link.publishers_max > 1:  # another node's cmd_vel may have driven the robot
        outcome = "interfered"
    hit = {"hit": what_was_hit(world, sim), "speed": round(speed, 3)} if outcome == "collision" else {}
    return episode_record(world, "node", outcome, sim, t - start, {**link.counts(), **hit})


def world_facts(world, workdir):
    """What the world rules promise, measured on IR-SIM's own obstacles (built from the
    world file): start to goal, the start's and the goal's clearance, whether the straight
    line between them crosses an obstacle."""
    sim = Sim(world, 0.1, workdir)
    geoms = [o.geometry for o in sim.env.obstacle_list]  # the world's, then the boundary
    start = sim.pose()[:2]
    line = irsim_worlds.LineString([start, world.goal])
    clear = lambda p: min(g.distance(irsim_worlds.Point(*p)) for g in geoms)
    return {"scenario": world.scenario, "seed": world.seed, "obstacles": len(geoms),
            "start_goal": round(math.dist(start, world.goal), 3), "start_clearance": round(clear(start), 3),
            "goal_clearance": round(clear(world.goal), 3),
            "line_blocked": any(g.intersects(line) for g in geoms[:-1])}


def summary(records, args):
    n = len(records)
    rate = lambda o: round(sum(r["outcome"] == o for r in records) / n, 3) if n else None
    return {"summary": {"scenario": args.scenario, "controller": args.controller, "worlds": n,
                        "first_seed": args.seed, "success": rate("success"), "collision": rate("collision"),
                        "timeout": rate("timeout"),
                        "other": [r["outcome"] for r in records if r["outcome"] not in
                                  ("success", "collision", "timeout")]}}


def parse_args(argv):
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("--scenario", choices=["clutter", "walls", "single_box"], default="clutter")
    a.add_argument("--worlds", type=int, default=1, help="worlds of seeds seed, seed+1, ...")
    a.add_argument("--seed", type=int, default=1)
    a.add_argument("--controller", choices=["node", "dwa"], default="node")
    a.add_argument("--node-bin", help="the reflex-nav binary (controller node)")
    a.add_argument("--log-dir", help="where the node's logs go (default: a temporary directory)")
    a.add_argument("--dt", type=float, default=0.1, help="simulated seconds per period")
    a.add_argument("--time-limit", type=float, default=120.0, help="simulated seconds per episode")
    a.add_argument("--goal-tolerance", type=float, default=0.3)
    a.add_argument("--step-timeout", type=float, default=2.0,
                   help="wall seconds to wait for the node's step of a period")
    a.add_argument("--check-worlds", action="store_true",
                   help="print each world's facts (measured on IR-SIM's obstacles) instead of running it")
    a.add_argument("node_args", nargs="*", help="after --: more --ros-args for the node (-p name:=value)")
    args = a.parse_args(argv)
    if args.controller == "node" and not args.node_bin and not args.check_worlds:
        a.error("--controller node needs --node-bin")
    return args


def main(argv):
    args = parse_args(argv)
    link = None
    if args.controller == "node" and not args.check_worlds:
        import irsim_node
        link = irsim_node.Link(int(os.environ.get("ROS_DOMAIN_ID", "0")), ODOM_IN_MAP, LASER_ON_BASE)
    records = []
    with tempfile.TemporaryDirectory() as workdir:
        for seed in range(args.seed, args.seed + args.worlds):
            world = irsim_worlds.generate(args.scenario, seed, RADIUS + 0.1)
            if args.check_worlds:
                print(json.dumps(world_facts(world, workdir)), flush=True)
                continue
            r = run_dwa(world, args, workdir) if link is None else run_node(world, args, workdir, link)
            records.append(r)
            print(json.dumps(r), flush=True)
    if not args.check_worlds:
        print(json.dumps(summary(records, args)), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
