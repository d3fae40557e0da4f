#!/usr/bin/python3
"""scripts/plot.py bhattacharyya-run and bhattacharyya-planner on the run directories that
`bcisim run` writes for paper 3 (small, to be quick): each PNG is drawn (two panels, not blank),
stdout reports what was drawn and agrees with the run's files (decisions counted from
events.jsonl, energies from trials.csv), the default output lands in the run directory; a run
directory without metrics.json, one of another experiment and an unknown run are each exit 2 with
one line on stderr, no traceback and no file.

usage: test_plot_bhattacharyya.py PLOT_PY BCISIM SCENARIOS_DIR SCRATCH_DIR
"""
import csv
import json
import os
import shutil
import subprocess
import sys

from plot_checks import check_png, check_refused  # tests/oracle/plot_checks.py, beside this file


def plot(plot_py, command, *args):
    return subprocess.run(["/usr/bin/python3", plot_py, command, *args], capture_output=True, text=True)


def bcisim_run(bcisim, scenario, out, *sets):
    args = [bcisim, "run", scenario, "--out", out]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"FAIL: bcisim run {scenario}: exit {r.returncode}: {r.stderr}")


def main():
    plot_py, bcisim, scenarios, scratch = sys.argv[1:5]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    failures = []

    # Fig. 5 from one online run with the oracle twin.
    online = os.path.join(scratch, "online")
    bcisim_run(bcisim, os.path.join(scenarios, "bhattacharyya_online_oracle.yaml"), online, "subjects.count=1",
               "online.runs_per_subject=2")
    decisions = {}
    with open(os.path.join(online, "events.jsonl")) as f:
        for line in f:
            record = json.loads(line)
            if record["kind"] == "decision":
                key = (record["subject"], record["run"])
                decisions[key] = decisions.get(key, 0) + 1
    with open(os.path.join(online, "trials.csv"), newline="") as f:
        trials = list(csv.DictReader(f))
    second = trials[1]
    png = os.path.join(scratch, "fig5.png")
    r = plot(plot_py, "bhattacharyya-run", online, "--run", second["run"], "--out", png)
    if r.returncode != 0:
        failures.append(f"bhattacharyya-run: exit {r.returncode}: {r.stderr}")
    else:
        n = decisions[(int(second["subject"]), int(second["run"]))]
        expected = (f"subject {second['subject']}, run {second['run']}, target ({second['target_theta_deg']}, "
                    f"{second['target_phi_deg']}) deg: {n} decisions")
        for e in (expected, "hit" if second["success"] == "1" else "no hit", "decoder oracle", f"wrote {png}"):
            if e not in r.stdout:
                failures.append(f"bhattacharyya-run: {e!r} not in stdout {r.stdout!r}")
        check_png(png, failures)
    r = plot(plot_py, "bhattacharyya-run", online)
    if r.returncode != 0:
        failures.append(f"bhattacharyya-run default --out: exit {r.returncode}: {r.stderr}")
    check_png(os.path.join(online, "bhattacharyya_fig5.png"), failures)

    # Table 4 from a short planner run.
    planner = os.path.join(scratch, "planner")
    bcisim_run(bcisim, os.path.join(scenarios, "bhattacharyya_planner.yaml"), planner, "planner.via_theta=[20,20,30]",
               "planner.via_phi=[25,35,35]", "planner.runs=2", "planner.ode_arm=false")
    energies = {}
    with open(os.path.join(planner, "trials.csv"), newline="") as f:
        for row in csv.DictReader(f):
            energies.setdefault(row["optimizer"], []).append(float(row["energy_j_s"]))
    png = os.path.join(scratch, "table4.png")
    r = plot(plot_py, "bhattacharyya-planner", planner, "--out", png)
    if r.returncode != 0:
        failures.append(f"bhattacharyya-planner: exit {r.returncode}: {r.stderr}")
    else:
        for name, v in energies.items():
            e = f"{name} {sum(v) / len(v):.4f} J s"
            if e not in r.stdout:
                failures.append(f"bhattacharyya-planner: {e!r} not in stdout {r.stdout!r}")
        check_png(png, failures)

    # Refused inputs.
    out = os.path.join(scratch, "refused.png")
    empty = os.path.join(scratch, "run_without_metrics")
    os.makedirs(empty)
    check_refused(plot(plot_py, "bhattacharyya-run", empty, "--out", out), "run without metrics.json",
                  f"{empty} has no metrics.json", out, failures)
    check_refused(plot(plot_py, "bhattacharyya-run", planner, "--out", out), "a planner run drawn as an online run",
                  "experiment 'bhattacharyya/planner', expected 'bhattacharyya/online'", out, failures)
    check_refused(plot(plot_py, "bhattacharyya-planner", online, "--out", out), "an online run drawn as Table 4",
                  "experiment 'bhattacharyya/online', expected 'bhattacharyya/planner'", out, failures)
    check_refused(plot(plot_py, "bhattacharyya-run", online, "--run", "7", "--out", out), "an unknown run",
                  "no run 7 of subject 0", out, failures)

    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("plot.py bhattacharyya-run, bhattacharyya-planner: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
