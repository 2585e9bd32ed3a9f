"""Seeded 10 x 10 m worlds for the IR-SIM bridge (tests/py/irsim_bridge.py), written as
IR-SIM world files.

Scenarios:
- `clutter`: random circles (radius 0.2-0.6 m) and boxes (sides 0.3-1.2 m, any angle).
- `walls`: thin interior walls (0.1 m thick, 1.5-4 m long, any angle) and a few boxes.
- `single_box`: one 1 x 1 m box between start (2, 5) and goal (8, 5), open around it.

Every world: start and goal at least 6 m apart, the straight line between them blocked by
at least one obstacle, start and goal neither inside nor within 0.4 m of an obstacle or of
the 10 x 10 boundary (itself an obstacle the laser sees), and a path for the robot's
body from start to goal (a grid search in the configuration space), so that a failure is
the controller's, not the world's. The same seed gives the same world.
"""

import math
import random

import numpy as np
import shapely
from scipy import ndimage
from shapely.geometry import LineString, Point, Polygon, box

SIZE = 10.0
CLEARANCE = 0.4  # start and goal from any obstacle (m)
MIN_DISTANCE = 6.0  # start to goal (m)
WALL_THICKNESS = 0.1
GRID = 0.05  # the reachability check's cell (m)


class World:
    """Obstacles (shapely geometries and their IR-SIM descriptions), start, goal."""

    def __init__(self, scenario, seed, obstacles, start, goal):
        self.scenario, self.seed = scenario, seed
        self.obstacles, self.start, self.goal = obstacles, start, goal

    def geometries(self):
        return [g for (g, _) in self.obstacles]

    def straight_line(self):
        return math.dist(self.start, self.goal)


def boundary():
    return LineString([(0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE), (0, 0)])


def rect(cx, cy, length, width, angle):
    """A box centred at (cx, cy), `length` along its x axis turned by `angle`."""
    c, s = math.cos(angle), math.sin(angle)
    pts = [(cx + c * x - s * y, cy + s * x + c * y)
           for (x, y) in [(-length / 2, -width / 2), (length / 2, -width / 2),
                          (length / 2, width / 2), (-length / 2, width / 2)]]
    spec = {"shape": {"name": "rectangle", "length": length, "width": width}, "state": [cx, cy, angle]}
    return Polygon(pts), spec


def circle(cx, cy, r):
    spec = {"shape": {"name": "circle", "radius": r}, "state": [cx, cy, 0.0]}
    return Point(cx, cy).buffer(r, 64), spec


def random_box(rng, lo=0.3, hi=1.2):
    return rect(rng.uniform(0.5, SIZE - 0.5), rng.uniform(0.5, SIZE - 0.5), rng.uniform(lo, hi),
                rng.uniform(lo, hi), rng.uniform(0, math.pi))


def random_circle(rng):
    return circle(rng.uniform(0.5, SIZE - 0.5), rng.uniform(0.5, SIZE - 0.5), rng.uniform(0.2, 0.6))


def random_wall(rng):
    return rect(rng.uniform(1.0, SIZE - 1.0), rng.uniform(1.0, SIZE - 1.0), rng.uniform(1.5, 4.0),
                WALL_THICKNESS, rng.uniform(0, math.pi))


def clutter_obstacles(rng):
    return [random_circle(rng) for _ in range(rng.randint(5, 9))] + \
           [random_box(rng) for _ in range(rng.randint(4, 7))]


def walls_obstacles(rng):
    return [random_wall(rng) for _ in range(rng.randint(3, 5))] + \
           [random_box(rng) for _ in range(rng.randint(1, 3))]


def free_point(rng, geoms):
    """A point at least CLEARANCE from every obstacle and the boundary, or None."""
    for _ in range(200):
        p = Point(rng.uniform(CLEARANCE, SIZE - CLEARANCE), rng.uniform(CLEARANCE, SIZE - CLEARANCE))
        if all(g.distance(p) >= CLEARANCE for g in geoms):
            return (p.x, p.y)
    return None


def reachable(geoms, start, goal, body):
    """Whether a disc of radius `body` can go from start to goal (4-connected cells whose
    centres are farther than `body` from every obstacle)."""
    n = int(SIZE / GRID)
    xs = (np.arange(n) + 0.5) * GRID
    gx, gy = np.meshgrid(xs, xs, indexing="ij")
    cells = shapely.points(gx.ravel(), gy.ravel())
    d = shapely.distance(cells, shapely.union_all(geoms + [boundary()]))
    labels, _ = ndimage.label((d > body).reshape(n, n))
    cell = lambda p: (min(n - 1, int(p[0] / GRID)), min(n - 1, int(p[1] / GRID)))
    a, b = labels[cell(start)], labels[cell(goal)]
    return a != 0 and a == b


def start_goal(rng, geoms, body):
    """Start and goal for these obstacles (the rules above), or None."""
    for _ in range(50):
        s, g = free_point(rng, geoms), free_point(rng, geoms)
        if s is None or g is None or math.dist(s, g) < MIN_DISTANCE:
            continue
        if any(o.intersects(LineString([s, g])) for o in geoms) and reachable(geoms, s, g, body):
            return s, g
    return None


def generate(scenario, seed, body):
    """The world of `scenario` for `seed`, for a robot of radius `body`."""
    if scenario == "single_box":
        return World(scenario, seed, [rect(5.0, 5.0, 1.0, 1.0, 0.0)], (2.0, 5.0), (8.0, 5.0))
    make = {"clutter": clutter_obstacles, "walls": walls_obstacles}[scenario]
    rng = random.Random(f"{scenario}-{seed}")
    while True:
        obstacles = make(rng)
        found = start_goal(rng, [g for (g, _) in obstacles], body)
        if found is not None:
            return World(scenario, seed, obstacles, *found)


def kind(spec):
    """`wall`, `box` or `circle`, from an obstacle's IR-SIM description."""
    shape = spec["shape"]
    if shape["name"] == "circle":
        return "circle"
    return "wall" if min(shape["length"], shape["width"]) <= WALL_THICKNESS else "box"


def boundary_spec():
    return {"shape": {"name": "linestring", "vertices": [list(p) for p in boundary().coords]},
            "state": [0.0, 0.0, 0.0]}
