"""An independent reading of SPEC.md §2 (eq. 2, Appendix A with D1-D4, eqs. 5-6 with D6),
written apart from the Rust code, in plain Python with atan2-based quadrants.

Reads JSON Lines scenes on stdin (the `reflex-nav encode` input format), prints the expected
answer per line. Used by tests/encode_reference.rs to compare to 1e-12."""
import json
import math
import sys

K = dict(goal_epsilon=0.05, k_att=0.1, k_pa=100.0, perception_range=2.0, k_ra=0.2,
         k_rb=0.1, k_rc=5.0, k_rep=1.0, k_ar=0.75, rep_epsilon=0.1)


def limit(x):
    return K["k_pa"] * x if x > K["perception_range"] else x


def signals(robot, goal, obstacles):
    xa, ya = robot
    xg, yg = goal
    ia = math.exp(-K["k_att"] * math.hypot(xg - xa, yg - ya))
    sums = [0.0] * 4
    inside = [False] * 4
    heading = math.atan2(yg - ya, xg - xa)
    for xo, yo, ra in obstacles:
        den = (xa - xg) ** 2 + (ya - yg) ** 2
        p = -((xo - xa) * (xa - xg) + (yo - ya) * (ya - yg)) / den if den > 0 else 0.0
        p = min(1.0, max(0.0, p))
        xc, yc = (1 - p) * xa + p * xg, (1 - p) * ya + p * yg
        doc = math.hypot(xo - xc, yo - yc)
        dac = math.hypot(xa - xc, ya - yc)
        r_a = 0.0 if doc < ra else limit(doc - ra)
        r_b = limit(dac) if doc > ra else limit(dac - math.sqrt(ra * ra - doc * doc))
        r_c = 0.0 if doc > ra else ra - doc
        ir = math.exp(-(K["k_ra"] * r_a + K["k_rb"] * r_b)) + 1 / (1 + math.exp(-K["k_rc"] * r_c)) - 0.5
        phi = (math.atan2(yo - ya, xo - xa) - heading) % (2 * math.pi)
        q = min(3, int(phi // (math.pi / 2)))
        sums[q] += ir
        if math.hypot(xo - xa, yo - ya) < ra:
            inside[q] = True
    r = [1.0 if inside[i] else 2 / (1 + math.exp(-K["k_rep"] * sums[i])) - 1 for i in range(4)]
    return [ia] + r


def seg_dist(a, b, p):
    dx, dy = b[0] - a[0], b[1] - a[1]
    l2 = dx * dx + dy * dy
    t = 0.0 if l2 == 0 else min(1.0, max(0.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2))
    return math.hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1])


def reinforcement(prev, robot, goal, obstacles, room):
    x0, y0, x1, y1 = room
    for x, y in (prev, robot):
        if not (x0 <= x <= x1 and y0 <= y <= y1):
            return -1.0
    clear = min(min(prev[0], robot[0]) - x0, x1 - max(prev[0], robot[0]),
                min(prev[1], robot[1]) - y0, y1 - max(prev[1], robot[1]))
    for xo, yo, ra in obstacles:
        d = seg_dist(prev, robot, (xo, yo)) - ra
        if d < 0:
            return -1.0
        clear = min(clear, d)
    if math.hypot(goal[0] - robot[0], goal[1] - robot[1]) < K["goal_epsilon"]:
        return 1.0
    s = signals(robot, goal, obstacles)
    r = max(s[1], s[4], 1 - clear)
    return -r if r > 1 - K["rep_epsilon"] else s[0] - K["k_ar"] * r


for line in sys.stdin:
    scene = json.loads(line)
    out = {"signals": signals(scene["robot"], scene["goal"], scene["obstacles"])}
    if "prev" in scene:
        out["z"] = reinforcement(scene["prev"], scene["robot"], scene["goal"], scene["obstacles"],
                                 scene.get("room", [0.0, 0.0, 10.0, 10.0]))
    print(json.dumps(out))
