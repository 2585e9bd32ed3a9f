#!/usr/bin/env python3
"""A model on random workspaces judged from outside (issue 9, Part 2, "How it will be
checked"): workspaces from this script's own generator (Python's `random`, not reflex-nav's),
each written to a workspace file and driven by `reflex-nav run --model M --workspace W --start
X,Y --json`; every path judged here (a collision is a segment that comes within an
obstacle's radius of its centre or leaves the room; success is the last point within 0.05 of
the goal), beside a potential field written here (Khatib's kind: unit attraction plus
repulsion from obstacles within 1 and from the walls, steps of 0.05).

Usage (from the repository, after `cargo build --release`):
    python3 docs/scripts/judge_general.py [--model M] [--n 200] [--seed 1] [--kind KIND]
KIND: `separate` (the default: obstacles at least 0.3 apart and inside the room, the
non-maze-like workspaces of §6), `touching` (obstacles may overlap and touch the walls) or
`dense` (12-20 smaller obstacles). Starts and goals at least 0.5 from obstacles and 0.3 from
the walls, at least 3 apart, with a free way between them on a 0.1 grid. Stdlib only."""
import argparse, json, math, os, random, subprocess, sys, tempfile
from collections import deque
from concurrent.futures import ThreadPoolExecutor

BIN = os.environ.get("BIN", "target/release/reflex-nav")
ROOM = 10.0


def seg_dist(p, q, c):
    (px, py), (qx, qy), (cx, cy) = p, q, c
    dx, dy = qx - px, qy - py
    n = dx * dx + dy * dy
    t = 0.0 if n == 0 else max(0.0, min(1.0, ((cx - px) * dx + (cy - py) * dy) / n))
    return math.hypot(px + t * dx - cx, py + t * dy - cy)


def clear_at(p, obs):
    return min((math.dist(p, c) - r for c, r in obs), default=math.inf)


def free_way(s, g, obs, step=0.1, margin=0.05):
    """Breadth-first search on a grid: is there a way from s to g clear of obstacles?"""
    n = int(ROOM / step)
    cell = lambda p: (min(n - 1, int(p[0] / step)), min(n - 1, int(p[1] / step)))
    free = lambda i, j: clear_at(((i + 0.5) * step, (j + 0.5) * step), obs) > margin
    a, b = cell(s), cell(g)
    seen, todo = {a}, deque([a])
    while todo:
        i, j = todo.popleft()
        if (i, j) == b:
            return True
        for u, v in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
            if 0 <= u < n and 0 <= v < n and (u, v) not in seen and free(u, v):
                seen.add((u, v))
                todo.append((u, v))
    return False


def workspace(rng, kind):
    while True:
        count = rng.randint(12, 20) if kind == "dense" else rng.randint(2, 10)
        lo, hi = (0.2, 0.6) if kind == "dense" else (0.25, 1.2)
        obs = []
        for _ in range(1000):
            if len(obs) == count:
                break
            r = rng.uniform(lo, hi)
            if kind == "touching":
                c = (rng.uniform(0, ROOM), rng.uniform(0, ROOM))
            else:
                c = (rng.uniform(r, ROOM - r), rng.uniform(r, ROOM - r))
                if any(math.dist(c, d) - r - q < 0.3 for d, q in obs):
                    continue
            obs.append((c, r))
        pick = lambda: (rng.uniform(0.3, ROOM - 0.3), rng.uniform(0.3, ROOM - 0.3))
        for _ in range(200):
            s, g = pick(), pick()
            if math.dist(s, g) >= 3 and clear_at(s, obs) >= 0.5 and clear_at(g, obs) >= 0.5:
                break
        else:
            continue
        if free_way(s, g, obs):
            return obs, s, g


def judge(path, g, obs):
    for a, b in zip(path, path[1:]):
        if any(seg_dist(a, b, c) < r for c, r in obs):
            return "collision"
        if not all(0 <= v <= ROOM for v in b):
            return "collision"
    return "goal" if math.dist(path[-1], g) <= 0.05 else "timeout"


def potential_field(s, g, obs, steps=4000, h=0.05, rho0=1.0, eta=0.5):
    p, path = s, [s]
    for _ in range(steps):
        d = math.dist(p, g)
        if d <= 0.05:
            break
        fx, fy = (g[0] - p[0]) / d, (g[1] - p[1]) / d
        for c, r in obs:
            u = math.dist(p, c)
            rho = max(1e-6, u - r)
            if rho < rho0:
                k = eta * (1 / rho - 1 / rho0) / rho**2
                fx += k * (p[0] - c[0]) / u
                fy += k * (p[1] - c[1]) / u
        for rho, (ux, uy) in ((p[0], (1, 0)), (ROOM - p[0], (-1, 0)), (p[1], (0, 1)), (ROOM - p[1], (0, -1))):
            rho = max(1e-6, rho)
            if rho < rho0:
                k = eta * (1 / rho - 1 / rho0) / rho**2
                fx += k * ux
                fy += k * uy
        f = math.hypot(fx, fy)
        if f == 0:
            break
        step = min(h, d)
        p = (p[0] + fx / f * step, p[1] + fy / f * step)
        path.append(p)
    return path


def episode(args, i, tmp):
    rng = random.Random(f"judge_general/{args.kind}/{args.seed}/{i}")
    obs, s, g = workspace(rng, args.kind)
    w = os.path.join(tmp, f"w{i}.yaml")
    with open(w, "w") as f:
        f.write(f"name: judged{i}\nroom: [0.0, 0.0, {ROOM}, {ROOM}]\ngoal: [{g[0]!r}, {g[1]!r}]\nobstacles:\n")
        for c, r in obs:
            f.write(f"  - {{center: [{c[0]!r}, {c[1]!r}], radius: {r!r}}}\n")
        f.write(f"training_starts:\n  - [{s[0]!r}, {s[1]!r}]\n")
    out = subprocess.run([BIN, "run", "--model", args.model, "--workspace", w, "--start", f"{s[0]!r},{s[1]!r}", "--json"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return "error: " + out.stderr.strip()[:200], "-", 0.0, 0.0
    path = json.loads(out.stdout)["path"]
    length = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
    ours = judge(path, g, obs)
    pf = judge(potential_field(s, g, obs), g, obs)
    return ours, pf, length, math.dist(s, g)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", default="config/models/general.yaml")
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--kind", default="separate", choices=["separate", "touching", "dense"])
    ap.add_argument("-v", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(2) as ex:
        res = list(ex.map(lambda i: episode(args, i, tmp), range(args.n)))
    errors = [r[0] for r in res if r[0].startswith("error")]
    if errors:
        sys.exit(f"{len(errors)} runs failed: {errors[0]}")
    count = lambda k, col: sum(r[col] == k for r in res)
    ratio = [r[2] / r[3] for r in res if r[0] == "goal"]
    ratio.sort()
    print(f"{args.model} on {args.n} `{args.kind}` workspaces (judge seed {args.seed}):")
    for name, col in (("model", 0), ("potential field", 1)):
        print(f"  {name:16s} goal {count('goal', col) / args.n:6.1%}  collision {count('collision', col) / args.n:6.1%}  "
              f"timeout {count('timeout', col) / args.n:6.1%}")
    if ratio:
        print(f"  model's length / d over its goals: median {ratio[len(ratio) // 2]:.3f}")
    if args.v:
        for i, r in enumerate(res):
            if r[0] != "goal":
                print(f"  episode {i}: model {r[0]}, potential field {r[1]}")


if __name__ == "__main__":
    main()
