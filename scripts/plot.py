#!/usr/bin/python3
"""bcisim plots (matplotlib, /usr/bin/python3). One argparse subcommand per figure.

  plot.py root-locus LOCUS.csv --out locus.png [--features LOCUS.features.json]

Subcommands register themselves in SUBCOMMANDS below: add `step`, `fig3`, ... by writing an
`add_<name>_parser(subparsers)` function that sets `func=` and appending it to the list.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display; deterministic output
import matplotlib.pyplot as plt  # noqa: E402


# ---- root-locus ----------------------------------------------------------------------------
# Input format (models/plant/root_locus_csv.hpp): CSV with header "gain,branch,real,imag"; and a
# features JSON sidecar (default: LOCUS.csv -> LOCUS.features.json) with open_loop_poles,
# open_loop_zeros ([[re, im], ...]) and margin {ok, gain, crossing_frequency_rad_s,
# poles_at_margin}.

def read_locus_csv(path):
    branches = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        expected = ["gain", "branch", "real", "imag"]
        if reader.fieldnames != expected:
            raise ValueError(f"{path}: header {reader.fieldnames}, expected {expected}")
        for row in reader:
            b = int(row["branch"])
            branches.setdefault(b, []).append(
                (float(row["gain"]), float(row["real"]), float(row["imag"])))
    for pts in branches.values():
        pts.sort(key=lambda p: p[0])
    return branches


def default_features_path(csv_path):
    stem = csv_path[:-4] if csv_path.endswith(".csv") else csv_path
    return stem + ".features.json"


def plot_root_locus(args):
    branches = read_locus_csv(args.csv)
    features_path = args.features or default_features_path(args.csv)
    features = None
    if os.path.exists(features_path):
        with open(features_path) as f:
            features = json.load(f)
    elif args.features:
        raise FileNotFoundError(features_path)

    fig, ax = plt.subplots(figsize=(7.5, 6.0))
    for b in sorted(branches):
        pts = branches[b]
        ax.plot([p[1] for p in pts], [p[2] for p in pts], lw=1.4, label=f"branch {b}")
    if features:
        poles = features.get("open_loop_poles", [])
        zeros = features.get("open_loop_zeros", [])
        if poles:
            ax.plot([p[0] for p in poles], [p[1] for p in poles], "kx", ms=10, mew=2,
                    label="open-loop poles")
        if zeros:
            ax.plot([z[0] for z in zeros], [z[1] for z in zeros], "o", mfc="none", mec="k",
                    ms=9, mew=1.8, label="open-loop zeros")
        margin = features.get("margin", {})
        if margin.get("ok"):
            pm = margin.get("poles_at_margin", [])
            # The crossing pair: the closed-loop poles at K* nearest the imaginary axis.
            if pm:
                closest = min(abs(p[0]) for p in pm)
                cross = [p for p in pm if abs(p[0]) <= closest + 1e-9 * (1 + closest)]
                ax.plot([0.0 for _ in cross], [p[1] for p in cross], "r*", ms=14,
                        label=f"crossing K* = {margin['gain']:.4g}")
                w = margin.get("crossing_frequency_rad_s", 0.0)
                ax.annotate(f"K* = {margin['gain']:.4g}\nω = ±{w:.3g} rad/s", xy=(0.0, w),
                            xytext=(10, 10), textcoords="offset points", color="r")
    ax.axhline(0.0, color="0.6", lw=0.7)
    ax.axvline(0.0, color="0.6", lw=0.7)
    if args.xlim:
        ax.set_xlim(*args.xlim)
    if args.ylim:
        ax.set_ylim(*args.ylim)
    ax.set_xlabel("Real axis (1/s)")
    ax.set_ylabel("Imaginary axis (rad/s)")
    ax.set_title(args.title)
    ax.grid(True, lw=0.4, alpha=0.6)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    plt.close(fig)
    print(f"wrote {args.out}")
    return 0


def add_root_locus_parser(subparsers):
    p = subparsers.add_parser("root-locus", help="root locus like Fig. 4 of Rakshit et al. 2020")
    p.add_argument("csv", help="locus CSV (gain,branch,real,imag)")
    p.add_argument("--out", required=True, help="output image (PNG)")
    p.add_argument("--features", help="features JSON (default: CSV stem + .features.json)")
    p.add_argument("--title", default="Root locus of G1(s) G2(s)")
    p.add_argument("--xlim", type=float, nargs=2, metavar=("MIN", "MAX"))
    p.add_argument("--ylim", type=float, nargs=2, metavar=("MIN", "MAX"))
    p.add_argument("--dpi", type=int, default=150)
    p.set_defaults(func=plot_root_locus)


SUBCOMMANDS = [add_root_locus_parser]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    subparsers = parser.add_subparsers(dest="command", required=True)
    for add in SUBCOMMANDS:
        add(subparsers)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
