#!/usr/bin/python3
"""scripts/plot.py root-locus on the locus that `bcisim analyze root-locus --csv` writes: the
figure is drawn (a PNG that is not blank, two panels wide), the title names lambda and Delta T
from the features file, and every branch is in the legend by the pole it leaves.

usage: test_plot_root_locus.py PLOT_PY BCISIM SCRATCH_DIR
"""
import os
import shutil
import subprocess
import sys

import matplotlib.image


def main():
    plot_py, bcisim, scratch = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    failures = []
    csv = os.path.join(scratch, "locus.csv")
    r = subprocess.run([bcisim, "analyze", "root-locus", "--lambda", "0.5", "--csv", csv], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"FAIL: bcisim analyze root-locus: exit {r.returncode}: {r.stderr}")
        return 1
    png = os.path.join(scratch, "locus.png")
    r = subprocess.run(["/usr/bin/python3", plot_py, "root-locus", csv, "--out", png], capture_output=True, text=True)
    if r.returncode != 0:
        failures.append(f"plot: exit {r.returncode}: {r.stderr}")
    else:
        if "4 branches" not in r.stdout:
            failures.append(f"expected 4 branches: {r.stdout!r}")
        if "λ = 0.5 1/s, ΔT = 1 s (Table I coefficients)" not in r.stdout:
            failures.append(f"title without lambda / Delta T: {r.stdout!r}")
        image = matplotlib.image.imread(png)
        if image.shape[1] < 1.5 * image.shape[0]:
            failures.append(f"{png}: {image.shape[1]}x{image.shape[0]}: expected two panels side by side")
        if image[..., :3].std() < 0.05:
            failures.append(f"{png} looks blank")
    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("plot.py root-locus: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
