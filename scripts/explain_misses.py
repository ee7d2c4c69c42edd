#!/usr/bin/env python3
"""Why were criminals left standing? Replays every run of a `robocop eval --json`
report that missed a criminal with `robocop sim --trace --record`, maps the
mission's tracks (odometry frame) onto the arena's targets (world frame, via the
start pose in ticks.jsonl) and sorts each standing criminal into one cause:

  refused hostage   the interlock refused it for a hostage near the line of fire
  never chosen      no station engaged it (unseen, out of reach, or not confirmed)
  lost only         engaged, but the aimed target was not found again in the frame
  range / other     refused as out of range or too close, or gave up aiming

Usage: scripts/explain_misses.py REPORT.json [--robocop build/apps/robocop] [--jobs 2]
Prints one line per standing criminal, then the counts, and how many replays
reproduced the report's count (they should all: runs are deterministic).
"""
import argparse
import collections
import json
import math
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path


def replay(robocop, run, folder):
    cmd = [robocop, "sim", "--seed", str(run["arena_seed"]), "--ambient", repr(run["ambient"]),
           "--noise-seed", str(run["noise_seed"]), "--record", str(folder), "--frame-every", "0", "--no-video", "--trace"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"explain_misses: {' '.join(cmd)} failed: {proc.stderr[-500:]}")
    result = json.loads((folder / "result.json").read_text())
    with open(folder / "ticks.jsonl") as ticks:
        start = json.loads(ticks.readline())
    return result, start, proc.stderr


def causes(result, start, trace):
    x0, y0, th = start["x"], start["y"], start["theta"]
    targets = result["targets"]

    def nearest_target(x, y):
        wx = x0 + math.cos(th) * x - math.sin(th) * y
        wy = y0 + math.sin(th) * x + math.cos(th) * y
        return min(range(len(targets)), key=lambda i: (targets[i]["x"] - wx) ** 2 + (targets[i]["y"] - wy) ** 2)

    events = collections.defaultdict(list)
    target_of_track = {}
    for line in trace.splitlines():
        m = re.match(r"\S+ choose track (\d+) at \((\S+), (\S+)\)", line)
        if m:
            target_of_track[m[1]] = nearest_target(float(m[2]), float(m[3]))
            events[target_of_track[m[1]]].append("choose")
            continue
        m = re.match(r"\S+ interlock refused track (\d+): (.*)", line)
        if m and m[1] in target_of_track:
            events[target_of_track[m[1]]].append("refused: " + m[2])
            continue
        m = re.match(r"\S+ (lost|gave up aiming at|abandoned) track (\d+)", line)
        if m and m[2] in target_of_track:
            events[target_of_track[m[2]]].append(m[1])
    out = []
    for i, t in enumerate(targets):
        if t["kind"] != "criminal" or t["state"] != "standing":
            continue
        ev = events[i]
        if not ev:
            cause = "never chosen"
        elif any("hostage" in e for e in ev):
            cause = "refused hostage"
        elif any("range" in e or "too close" in e for e in ev):
            cause = "range"
        elif "lost" in ev:
            cause = "lost only"
        else:
            cause = "other"
        out.append((i, t, cause, collections.Counter(ev)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("report")
    ap.add_argument("--robocop", default="build/apps/robocop")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    report = json.loads(Path(a.report).read_text())
    runs = [r for r in report["runs"] if r["criminals_neutralised"] < r["criminals_total"]]
    with tempfile.TemporaryDirectory() as tmp:
        def one(run):
            return run, replay(a.robocop, run, Path(tmp) / str(run["index"]))
        with ThreadPoolExecutor(a.jobs) as pool:
            replays = list(pool.map(one, runs))
    counts = collections.Counter()
    reproduced = 0
    for run, (result, start, trace) in replays:
        reproduced += result["criminals_neutralised"] == run["criminals_neutralised"]
        for i, t, cause, ev in causes(result, start, trace):
            counts[cause] += 1
            near = t.get("nearest_hostage_m")
            print(f"run {run['index']} target {i} room {t['room']} nearest hostage "
                  f"{'%.2f m' % near if near is not None else '-'}: {cause} {dict(ev)}")
    print("causes:", dict(counts.most_common()))
    print(f"replays reproducing the report: {reproduced}/{len(replays)}")


if __name__ == "__main__":
    main()
