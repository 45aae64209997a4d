#!/usr/bin/env python3
"""Random search of the human preset's keys against the walks that fall (docs/human_gait.md).

Each set draws every --range key uniformly (the wide ranges below when none is given), adds the
--set keys, and walks configs/human.yaml with them on the chosen walks. With control.task_kp drawn
and control.task_kd not given, task_kd = 2·sqrt(task_kp) (critical damping). One JSON line per set
goes to --out, which appears when the search is done (a config error leaves none). A progress
line per set and, at the end, each walk's count of finished sets go to standard output.

  python3 scripts/human_key_search.py --sets 400 --seed 2 --out runs/search_wide.jsonl
  python3 scripts/human_key_search.py --sets 1 --walks all --set gait.toe_off=55   # one set
"""
import argparse
import json
import math
import random
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FEMALE = ["body.sex=female", "body.height=1.55", "body.mass=50"]
LARGE = ["body.height=1.95", "body.mass=100"]
ZERO = ["control.foot_moment=zero"]


def speed(v, *extra):
    return [f"gait.speed={v}", *extra]


# The walks a set is tried on, by group: name -> --set overrides of configs/human.yaml.
WALKS = {
    "targets": {"male_1.7_free": speed(1.7), "male_1.7_zero": speed(1.7, *ZERO),
                "female_1.5": speed(1.5, *FEMALE)},
    "keep": {**{f"free_{v}": speed(v) for v in (0.8, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5)},
             **{f"zero_{v}": speed(v, *ZERO) for v in (1.0, 1.1, 1.3)},
             "female_1.0": speed(1.0, *FEMALE), "female_1.2": speed(1.2, *FEMALE),
             "large_1.0": speed(1.0, *LARGE), "large_1.5": speed(1.5, *LARGE)},
    "near": {**{f"female_{v}": speed(v, *FEMALE) for v in (1.4, 1.45, 1.55)},
             **{f"male_{v}_free": speed(v) for v in (1.6, 1.65, 1.75)},
             **{f"male_{v}_zero": speed(v, *ZERO) for v in (1.6, 1.65, 1.75)}},
}
WALKS["all"] = {**WALKS["targets"], **WALKS["keep"], **WALKS["near"]}

# The wide ranges of the search in docs/human_gait.md (key -> (low, high), the key's own units).
WIDE = {"gait.heel_strike": (8, 20), "gait.toe_off": (35, 55), "gait.double_support_ratio": (0.14, 0.3),
        "gait.swing_height": (0.03, 0.07), "gait.knee_flex": (5, 15), "gait.step_width": (0.07, 0.14),
        "control.task_kp": (250, 900), "control.posture_kp": (10, 100), "control.edge_friction": (0.5, 0.9)}


def fail(message):
    """Print `message` and exit with status 2 (a usage error)."""
    print(f"human_key_search: {message}", file=sys.stderr)
    sys.exit(2)


def parse_pairs(items, what, parse_value):
    """KEY=VALUE strings -> dict; exits with status 2 naming the argument when one is malformed."""
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        try:
            if not sep or not key:
                raise ValueError
            out[key] = parse_value(value)
        except ValueError:
            fail(f"{what} '{item}' is not " + ("KEY=LOW:HIGH with LOW <= HIGH" if what == "--range" else "KEY=VALUE"))
    return out


def parse_range(text):
    low, high = (float(x) for x in text.split(":"))
    if not low <= high:
        raise ValueError
    return low, high


def walk(binary, sets):
    """One walk of configs/human.yaml with `sets`: status, steps completed, simulated time and the
    stance knee at mid single support (deg, steady state) from its summary.json."""
    out = Path(tempfile.mkdtemp(prefix="armswing_search_"))
    try:
        cmd = [str(binary), "walk", "--config", str(ROOT / "configs/human.yaml"), "--out", str(out / "walk")]
        for s in sets:
            cmd += ["--set", s]
        run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        summary = out / "walk" / "summary.json"
        if not summary.exists():  # a config error or a crash: no walk to record
            raise RuntimeError(run.stderr.strip()[-300:] or f"{binary} exited {run.returncode} without a summary")
        j = json.loads(summary.read_text())
        knee = ((j.get("steady_state") or {}).get("gait_cycle") or {}).get("stance_knee_mid_single_support_deg") or {}
        return {"status": j["status"], "steps": j.get("steps_completed", 0), "sim_time_s": j.get("sim_time"),
                "knee_mid_single_support_deg": [knee.get("min"), knee.get("max")] if knee.get("min") is not None else None,
                "reason": j.get("reason", "")[:120]}
    finally:
        shutil.rmtree(out, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", type=int, default=10, help="parameter sets to draw (default 10)")
    ap.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    ap.add_argument("--range", action="append", default=[], metavar="KEY=LOW:HIGH", help="a key to draw (repeatable)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a key held fixed (repeatable)")
    ap.add_argument("--walks", choices=sorted(WALKS), default="targets", help="the walks to try (default targets)")
    ap.add_argument("--out", type=Path, help="JSON lines, one per set")
    ap.add_argument("--jobs", type=int, default=2, help="walks run at once (default 2)")
    ap.add_argument("--binary", type=Path, default=ROOT / "build/armswing")
    a = ap.parse_args()
    if a.sets < 1 or a.jobs < 1:
        fail(f"--sets {a.sets} and --jobs {a.jobs} must be at least 1")
    if not a.binary.exists():
        fail(f"no binary {a.binary} (build first: bash scripts/setup.sh)")
    ranges = parse_pairs(a.range, "--range", parse_range) if a.range else ({} if a.set else WIDE)
    fixed = parse_pairs(a.set, "--set", str)
    rng = random.Random(a.seed)
    walks = WALKS[a.walks]
    finished = {name: 0 for name in walks}
    most = {name: 0 for name in walks}
    # Sets go to a .partial file, renamed to --out when the search is done and removed on an error.
    partial = a.out.with_name(a.out.name + ".partial") if a.out else None
    if partial:
        partial.parent.mkdir(parents=True, exist_ok=True)
    out = partial.open("w") if partial else None
    with ThreadPoolExecutor(a.jobs) as pool:
        for i in range(a.sets):
            keys = {k: round(rng.uniform(lo, hi), 4) for k, (lo, hi) in ranges.items()}
            if "control.task_kp" in keys and "control.task_kd" not in fixed:
                keys["control.task_kd"] = round(2.0 * math.sqrt(keys["control.task_kp"]), 2)
            keys.update(fixed)
            sets = [f"{k}={v}" for k, v in keys.items()]
            try:
                results = dict(zip(walks, pool.map(lambda w: walk(a.binary, w + sets), walks.values())))
            except RuntimeError as e:
                if out:
                    out.close()
                    partial.unlink()
                fail(f"set {i} ({' '.join(sets)}): {e}")
            for name, r in results.items():
                finished[name] += r["status"] == "finished"
                most[name] = max(most[name], r["steps"])
            if out:
                out.write(json.dumps({"set": i, "keys": keys, "walks": results}) + "\n")
                out.flush()
            print(f"set {i}: " + " ".join(f"{n}={'ok' if r['status'] == 'finished' else r['status'] + ':' + str(r['steps'])}"
                                          for n, r in results.items()), flush=True)
    if out:
        out.close()
        partial.replace(a.out)
    print(f"{a.sets} sets; finished (most steps):")
    for name in walks:
        print(f"  {name:16s} {finished[name]:4d} ({most[name]})")


if __name__ == "__main__":
    main()
