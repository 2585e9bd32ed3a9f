"""A plain dynamic-window controller (Fox, Burgard and Thrun 1997) on a laser scan and a
pose: the reference the node is measured against in tests/py/irsim_bridge.py.

Each control period: velocity pairs (v, w) sampled within what the acceleration limits
reach in one period, each simulated forward for `horizon` seconds at constant (v, w);
arcs on which the robot could not stop (deceleration limit, one period's delay) before
it comes within `min_clearance` of a scan point beyond its body are dropped; the rest are
scored by heading at the arc's end to a carrot point, clearance beyond the body (capped
at 1 m) and speed. The carrot lies `lookahead` along the free direction nearest the goal
(and, with hysteresis, nearest the last one, so that the robot keeps to one side of a
wall instead of circling). Nothing but the scan's points is known: no map, no plan.
"""

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree


@dataclass
class DwaParams:
    """Defaults: the bridge's robot (radius 0.2 m, 0.5 m/s, 1.5 rad/s, 1 m/s^2, 3 rad/s^2)."""
    radius: float = 0.2
    max_v: float = 0.5
    max_w: float = 1.5
    accel_v: float = 1.0
    accel_w: float = 3.0
    period: float = 0.1
    horizon: float = 1.5
    v_samples: int = 6
    w_samples: int = 15
    min_clearance: float = 0.05
    heading_weight: float = 1.0
    clearance_weight: float = 0.4
    speed_weight: float = 0.3
    gap_margin: float = 0.1
    lookahead: float = 2.0
    sense: float = 2.5
    hysteresis: float = 1.0


def window(p, v, w):
    """The velocities reachable within one period (forward motion only)."""
    vs = np.linspace(max(0.0, v - p.accel_v * p.period), min(p.max_v, v + p.accel_v * p.period), p.v_samples)
    ws = np.linspace(max(-p.max_w, w - p.accel_w * p.period), min(p.max_w, w + p.accel_w * p.period), p.w_samples)
    return np.array([(a, b) for a in vs for b in ws])


def arcs(p, pose, samples):
    """Poses (samples x steps x 3) of each sample's arc from `pose`."""
    steps = int(round(p.horizon / p.period))
    x, y, th = (np.full(len(samples), c, dtype=float) for c in pose)
    out = np.empty((len(samples), steps, 3))
    for k in range(steps):
        th = th + samples[:, 1] * p.period
        x = x + samples[:, 0] * np.cos(th) * p.period
        y = y + samples[:, 0] * np.sin(th) * p.period
        out[:, k, 0], out[:, k, 1], out[:, k, 2] = x, y, th
    return out


def distances(p, paths, tree):
    """Distance beyond the body from each arc pose (samples x steps) to the nearest point."""
    if tree is None:
        return np.full(paths.shape[:2], np.inf)
    d, _ = tree.query(paths[:, :, :2].reshape(-1, 2))
    return d.reshape(paths.shape[:2]) - p.radius


def admissible(p, samples, dist):
    """Arcs that stay clear, or on which the robot can stop (within the deceleration
    limit, after one period) before it comes within min_clearance of a point."""
    blocked = dist < p.min_clearance
    hit = blocked.any(axis=1)
    first = np.where(hit, blocked.argmax(axis=1), dist.shape[1])
    v = samples[:, 0]
    return ~hit | (v * p.period + v ** 2 / (2 * p.accel_v) < v * first * p.period)


def free_run(p, pose, points, angles):
    """How far the body can go from `pose` along each world direction in `angles`."""
    if len(points) == 0:
        return np.full(len(angles), np.inf)
    rel = points - np.array(pose[:2])
    u = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    along, across = rel @ u.T, np.abs(rel @ np.stack([-u[:, 1], u[:, 0]], axis=1).T)
    reach = p.radius + p.gap_margin
    stop = np.where((along > 0) & (across < reach), along - np.sqrt(np.maximum(0.0, reach ** 2 - across ** 2)), np.inf)
    return stop.min(axis=0)


def target_heading(p, pose, points, goal, previous):
    """The world direction along which the body runs free for `lookahead` (or up to the
    goal) that is nearest the goal's direction and, by `hysteresis`, the previous target
    (so the robot keeps to one side of an obstacle); the freest direction if none is free."""
    to_goal = math.atan2(goal[1] - pose[1], goal[0] - pose[0])
    angles = to_goal + np.radians(np.arange(-180, 180, 5))
    free = free_run(p, pose, points, angles)
    ok = free >= min(p.lookahead, math.dist(pose[:2], goal))
    if not ok.any():
        return float(angles[int(np.argmax(free))])
    cost = angle_diff(angles, to_goal)
    if previous is not None:
        cost = cost + p.hysteresis * angle_diff(angles, previous)
    cost[~ok] = np.inf
    return float(angles[int(np.argmin(cost))])


def angle_diff(a, b):
    return np.abs((a - b + math.pi) % (2 * math.pi) - math.pi)


def heading_scores(paths, carrot):
    """How straight each arc's end faces the carrot point (1: straight at it, 0: away)."""
    end = paths[:, -1, :]
    want = np.arctan2(carrot[1] - end[:, 1], carrot[0] - end[:, 0])
    return 1.0 - angle_diff(want, end[:, 2]) / math.pi


class Dwa:
    """The controller with its one piece of memory: the last target direction."""

    def __init__(self, params):
        self.p, self.target = params, None

    def command(self, pose, velocity, points, goal):
        """(v, w) for the robot at `pose` (x, y, theta) moving at `velocity` (v, w), with
        scan `points` (N x 2, world frame) and `goal` (x, y)."""
        self.target = target_heading(self.p, pose, points, goal, self.target)
        reach = min(self.p.lookahead, math.dist(pose[:2], goal))
        carrot = (pose[0] + reach * math.cos(self.target), pose[1] + reach * math.sin(self.target))
        return command(self.p, pose, velocity, points, carrot)


def command(p, pose, velocity, points, carrot):
    """(v, w) towards the point `carrot` for the robot at `pose` (x, y, theta) moving at
    `velocity` (v, w), with scan `points` (N x 2, world frame)."""
    near = points[((points - np.array(pose[:2])) ** 2).sum(axis=1) < p.sense ** 2] if len(points) else points
    tree = cKDTree(near) if len(near) else None
    samples = window(p, *velocity)
    paths = arcs(p, pose, samples)
    dist = distances(p, paths, tree)
    ok = admissible(p, samples, dist)
    score = p.heading_weight * heading_scores(paths, carrot) + \
        p.clearance_weight * np.minimum(dist.min(axis=1), 1.0) + p.speed_weight * samples[:, 0] / p.max_v
    score[~ok] = -np.inf
    v, w = samples[int(np.argmax(score))]
    return float(v), float(w)
