#!/usr/bin/python3
"""scripts/plot.py movement on a fabricated run directory: two movements of two links in
trace.csv, crossings and P300 detections (true, false, and one of another movement) in
events.jsonl in the kernel's record layout. Checks the PNG and the counts the script reports.

usage: test_plot_movement.py PLOT_PY SCRATCH_DIR
"""
import json
import math
import os
import shutil
import subprocess
import sys

import matplotlib.image


def fabricate(run_dir, extra_columns=False):
    """extra_columns: a trace.csv with further columns (subject, trial) between the contract's."""
    os.makedirs(run_dir)

    def row(t, movement, link, angle, target, voltage):
        extra = "0,3," if extra_columns else ""
        return f"{t:.2f},{movement},{extra}{link},{angle:.6f},{target:g},{voltage:.6f}\n"

    with open(os.path.join(run_dir, "trace.csv"), "w") as f:
        f.write("t_s,movement,subject,trial,link,angle_deg,target_deg,voltage_v\n" if extra_columns
                else "t_s,movement,link,angle_deg,target_deg,voltage_v\n")
        # Movement 1: link 1 overshoots its 30 deg target and settles (crossings at 1.62 and
        # 2.88 s); link 2 holds still. Movement 2: link 2 moves, 5 s later.
        for k in range(501):
            t = 1.0 + 0.01 * k
            angle = 30.0 * (1.0 - math.exp(-(t - 1.0)) * math.cos(2.5 * (t - 1.0)))
            f.write(row(t, 1, 1, angle, 30, 2.0 * math.exp(-0.5 * (t - 1.0))))
            f.write(row(t, 1, 2, 10, 10, 0))
        for k in range(201):
            t = 7.0 + 0.01 * k
            f.write(row(t, 2, 2, 10.0 + 2.0 * (t - 7.0), 14, 1.5))
    # The kernel's record layout (engine/kernel/event_log.hpp): t_ns, source, kind, then fields.
    events = [
        {"t_ns": 0, "source": "run", "kind": "start", "experiment": "closed_loop"},
        {"t_ns": 1_620_000_000, "source": "arm", "kind": "crossing", "movement": 1, "link": 1},
        {"t_ns": 1_980_000_000, "source": "p300", "kind": "p300_detection", "movement": 1, "true": True},
        {"t_ns": 2_400_000_000, "source": "p300", "kind": "p300_detection", "movement": 1, "true": False},
        {"t_ns": 2_880_000_000, "source": "arm", "kind": "crossing", "movement": 1, "link": 1},
        {"t_ns": 3_250_000_000, "source": "p300", "kind": "p300_detection", "movement": 1, "true": True},
        {"t_ns": 8_000_000_000, "source": "arm", "kind": "crossing", "movement": 2, "link": 2},
        {"t_ns": 8_300_000_000, "source": "p300", "kind": "p300_detection", "movement": 2, "true": True},
    ]
    with open(os.path.join(run_dir, "events.jsonl"), "w") as f:
        for e in events:
            f.write(json.dumps(e, separators=(",", ":")) + "\n")


def plot(plot_py, *args):
    return subprocess.run([sys.executable, plot_py, "movement", *args], capture_output=True, text=True)


def main():
    plot_py, scratch = sys.argv[1], sys.argv[2]
    shutil.rmtree(scratch, ignore_errors=True)
    run_dir = os.path.join(scratch, "run")
    fabricate(run_dir)
    failures = []

    png = os.path.join(scratch, "movement1.png")
    r = plot(plot_py, run_dir, "--movement", "1", "--out", png)
    if r.returncode != 0:
        failures.append(f"movement 1: exit {r.returncode}: {r.stderr}")
    elif "2 crossings; P300 detections: 2 true, 1 false" not in r.stdout:
        failures.append(f"movement 1: expected 2 crossings, 2 true and 1 false detections, got: {r.stdout!r}")
    if not os.path.exists(png):
        failures.append(f"{png} not written")
    else:
        with open(png, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                failures.append(f"{png} is not a PNG")
        image = matplotlib.image.imread(png)
        if image.shape[0] < 400 or image.shape[1] < 600:
            failures.append(f"{png}: {image.shape[1]}x{image.shape[0]} pixels, expected at least 600x400")
        elif image[..., :3].std() < 0.05:
            failures.append(f"{png} looks blank")

    # Default movement (the first in trace.csv), other events ignored.
    r = plot(plot_py, run_dir, "--out", os.path.join(scratch, "default.png"))
    if r.returncode != 0 or "movement 1:" not in r.stdout:
        failures.append(f"default movement: exit {r.returncode}: {r.stdout!r} {r.stderr!r}")
    r = plot(plot_py, run_dir, "--movement", "2", "--out", os.path.join(scratch, "movement2.png"))
    if r.returncode != 0 or "1 crossings; P300 detections: 1 true, 0 false" not in r.stdout:
        failures.append(f"movement 2: exit {r.returncode}: {r.stdout!r} {r.stderr!r}")

    # A trace with further columns (subject, trial) reads the same.
    extra_dir = os.path.join(scratch, "run_extra_columns")
    fabricate(extra_dir, extra_columns=True)
    r = plot(plot_py, extra_dir, "--movement", "1", "--out", os.path.join(scratch, "extra.png"))
    if r.returncode != 0 or "2 crossings; P300 detections: 2 true, 1 false" not in r.stdout:
        failures.append(f"extra columns: exit {r.returncode}: {r.stdout!r} {r.stderr!r}")

    # A movement that is not in the trace: exit 2, the movements listed, no file.
    missing = os.path.join(scratch, "missing.png")
    r = plot(plot_py, run_dir, "--movement", "9", "--out", missing)
    if r.returncode != 2 or "movements: 1, 2" not in r.stderr or os.path.exists(missing):
        failures.append(f"missing movement: exit {r.returncode}, stderr {r.stderr!r}")

    # A run without trace.csv (trace.enabled is off by default): exit 2 saying how to get one,
    # no Python traceback.
    no_trace = os.path.join(scratch, "run_without_trace")
    os.makedirs(no_trace)
    with open(os.path.join(no_trace, "events.jsonl"), "w") as f:
        f.write("")
    r = plot(plot_py, no_trace, "--out", os.path.join(scratch, "none.png"))
    if r.returncode != 2 or "--set trace.enabled=true" not in r.stderr or "Traceback" in r.stderr:
        failures.append(f"run without trace.csv: exit {r.returncode}, stderr {r.stderr!r}")

    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("plot.py movement: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
