#!/usr/bin/env python3
"""§5.2 judged from outside (docs/RESULTS.md, Fig. 9): for each seed, `reflex-nav train
--workspace config/workspaces/paper.yaml --version 4,5 --seed S`, then every training start's
`reflex-nav run --json` path judged on its own: last point within 0.05 of the goal, polyline
length < 1.15·d, distance of every segment to every obstacle's edge > 0.2.

Usage (from the repository, after `cargo build --release`):
    python3 docs/scripts/judge_5_2.py TAG 26-40 [-- --constants FILE]
    python3 docs/scripts/judge_5_2.py --models MODEL... (judges model files, e.g. a model
    saved by on-line learning, without training)
Models go to target/judge_5_2/TAG-S.yaml. Needs PyYAML."""
import json, math, subprocess, sys, yaml, re, os
BIN = os.environ.get("BIN", "target/release/reflex-nav")
WS = "config/workspaces/paper.yaml"
OUT = "target/judge_5_2"
ws = yaml.safe_load(open(WS)); goal = ws["goal"]; obs = ws["obstacles"]
def segdist(p, q, c):
    px, py = p; qx, qy = q; cx, cy = c
    dx, dy = qx-px, qy-py; L = dx*dx+dy*dy
    t = 0 if L == 0 else max(0, min(1, ((cx-px)*dx+(cy-py)*dy)/L))
    return math.hypot(px+t*dx-cx, py+t*dy-cy)
def judge(model, s):
    out = subprocess.run([BIN, "run", "--model", model, "--workspace", WS, "--start", f"{s[0]},{s[1]}", "--json"], capture_output=True, text=True, check=True).stdout
    pts = json.loads(out)["path"]
    d = math.dist(s, goal)
    length = sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
    clear = min(segdist(a, b, o["center"]) - o["radius"] for a, b in zip(pts, pts[1:]) for o in obs)
    g = math.dist(pts[-1], goal) <= 0.05
    why = []
    if not g: why.append("nogoal")
    if length >= 1.15*d: why.append(f"len{length/d:.3f}")
    if clear <= 0.2: why.append(f"clr{clear:.3f}")
    return not why, why
def judge_starts(model):
    """How many training starts pass, and the failing ones with why."""
    res = [judge(model, s) for s in ws["training_starts"]]
    n = sum(ok for ok, _ in res)
    fails = " ".join(f"({s[0]:g},{s[1]:g}):{'/'.join(w)}" for s, (ok, w) in zip(ws["training_starts"], res) if not ok)
    return n, fails
def judge_models(models):
    for m in models:
        n, fails = judge_starts(m)
        print(f"{m}: judged {n:2d}/14  {fails}", flush=True)
def main():
    extra = []
    args = sys.argv[1:]
    if args and args[0] == "--models":
        return judge_models(args[1:])
    if "--" in args:
        i = args.index("--"); extra = args[i+1:]; args = args[:i]
    tag = args[0]; seeds = [int(x) for x in args[1].split(",")] if "," in args[1] else list(range(int(args[1].split("-")[0]), int(args[1].split("-")[1])+1))
    rows = []
    for S in seeds:
        os.makedirs(OUT, exist_ok=True)
        m = f"{OUT}/{tag}-{S}.yaml"
        r = subprocess.run(["nice","-n","10",BIN,"train","--workspace",os.environ.get("TRAINWS",WS),"--version","4,5","--seed",str(S),"--out",m]+extra, capture_output=True, text=True)
        txt = r.stdout + r.stderr
        steps = int(re.search(r"incremental training: (\d+) steps", txt).group(1))
        n, fails = judge_starts(m)
        rows.append((S, steps, n))
        print(f"seed {S:3d} steps {steps:7d} judged {n:2d}/14  {fails}", flush=True)
    st = sorted(r[1] for r in rows); ns = sorted(r[2] for r in rows)
    med = lambda v: (v[len(v)//2] if len(v)%2 else (v[len(v)//2-1]+v[len(v)//2])/2)
    print(f"{tag}: median steps {med(st)}  median judged {med(ns)}  >=12: {sum(n>=12 for n in ns)}/{len(ns)}  mean judged {sum(ns)/len(ns):.2f}")
if __name__ == "__main__":
    main()
