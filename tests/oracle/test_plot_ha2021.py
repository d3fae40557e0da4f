#!/usr/bin/python3
"""scripts/plot.py ha2021-offline on the run directory that `bcisim evaluate
scenarios/ha2021_offline.yaml` writes (one subject, to be quick): the PNG is drawn (two panels,
not blank), stdout reports the means and the paper's, the default output lands in the run
directory, --ssvep-condition picks panel A's condition; a run directory without metrics.json, one
of another experiment and an unknown condition are each exit 2 with one line on stderr, no
traceback and no file.

usage: test_plot_ha2021.py PLOT_PY BCISIM SCENARIO SCRATCH_DIR
"""
import json
import os
import shutil
import subprocess
import sys

from plot_checks import check_png, check_refused  # tests/oracle/plot_checks.py, beside this file


def plot(plot_py, *args):
    return subprocess.run(["/usr/bin/python3", plot_py, "ha2021-offline", *args], capture_output=True, text=True)


def main():
    plot_py, bcisim, scenario, scratch = sys.argv[1:5]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    failures = []
    run_dir = os.path.join(scratch, "run")
    r = subprocess.run([bcisim, "evaluate", scenario, "--set", "subjects.count=1", "--out", run_dir],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(f"FAIL: bcisim evaluate {scenario}: exit {r.returncode}: {r.stderr}")
        return 1
    with open(os.path.join(run_dir, "metrics.json")) as f:
        metrics = json.load(f)
    headline = metrics["ssvep"]["headline_condition"]

    png = os.path.join(scratch, "fig6.png")
    r = plot(plot_py, run_dir, "--out", png)
    if r.returncode != 0:
        failures.append(f"plot: exit {r.returncode}: {r.stderr}")
    else:
        eb = metrics["eb"]["accuracy_pct"]
        ssvep = metrics["ssvep"]["conditions"][headline]["accuracy_pct"]
        for expected in ("ha2021-offline: 1 subjects;", f"EB {eb:.2f} % (paper 94.67)",
                         f"SSVEP (O1/Oz/O2, 4 s) {ssvep:.2f} % (paper 83.33)", "(paper 97.33)",
                         "; 4 SSVEP conditions", f"wrote {png}"):
            if expected not in r.stdout:
                failures.append(f"plot: {expected!r} not in stdout {r.stdout!r}")
        check_png(png, failures)

    # Without --out: RUN_DIR/ha2021_fig6.png. Another condition in panel A.
    r = plot(plot_py, run_dir)
    if r.returncode != 0:
        failures.append(f"default --out: exit {r.returncode}: {r.stderr}")
    check_png(os.path.join(run_dir, "ha2021_fig6.png"), failures)
    r = plot(plot_py, run_dir, "--ssvep-condition", "1ch_3s", "--out", os.path.join(scratch, "oz3.png"))
    if r.returncode != 0 or "SSVEP (Oz, 3 s)" not in r.stdout or "(paper 71.33)" not in r.stdout:
        failures.append(f"--ssvep-condition 1ch_3s: exit {r.returncode}: {r.stdout!r} {r.stderr!r}")

    # Refused inputs.
    out = os.path.join(scratch, "refused.png")
    empty = os.path.join(scratch, "run_without_metrics")
    os.makedirs(empty)
    check_refused(plot(plot_py, empty, "--out", out), "run without metrics.json",
                  f"{empty} has no metrics.json: run `bcisim evaluate scenarios/ha2021_offline.yaml", out, failures)
    other = os.path.join(scratch, "run_of_another_experiment")
    os.makedirs(other)
    with open(os.path.join(other, "metrics.json"), "w") as f:
        json.dump({"experiment": "rakshit2020/decoders", "ssvep": {"ca": 52.5}}, f)
    check_refused(plot(plot_py, other, "--out", out), "metrics.json of rakshit2020/decoders",
                  "is from experiment 'rakshit2020/decoders', expected 'ha2021/offline'", out, failures)
    check_refused(plot(plot_py, run_dir, "--ssvep-condition", "3ch_9s", "--out", out), "unknown condition",
                  "no SSVEP condition '3ch_9s'", out, failures)

    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("plot.py ha2021-offline: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
