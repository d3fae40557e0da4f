#!/usr/bin/python3
"""bcisim plots (matplotlib, /usr/bin/python3). One argparse subcommand per figure.

  plot.py root-locus LOCUS.csv --out locus.png [--features LOCUS.features.json]
  plot.py calibration RUN_DIR --subject 0 --out figs7-9.png   (from `bcisim synth` output)
  plot.py movement RUN_DIR [--movement N] --out fig3.png      (closed-loop run: trace.csv, events.jsonl)
  plot.py ha2021-offline RUN_DIR [--out fig6.png]             (`bcisim evaluate scenarios/ha2021_offline.yaml`)
  plot.py bhattacharyya-run RUN_DIR [--subject S --run R] [--out fig5.png]   (`bcisim run scenarios/bhattacharyya_online*.yaml`)
  plot.py bhattacharyya-planner RUN_DIR [--out table4.png]    (`bcisim run scenarios/bhattacharyya_planner.yaml`)

Subcommands register themselves in SUBCOMMANDS below: add `step`, `fig3`, ... by writing an
`add_<name>_parser(subparsers)` function that sets `func=` and appending it to the list.
"""
import argparse
import csv
import json
import os
import re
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


def _branch_label(b, pts):
    """A branch by the open-loop pole it leaves at K = 0 (legend: which curve is which)."""
    _, re0, im0 = pts[0]
    start = f"{re0:.3g}" if abs(im0) < 1e-9 else f"{re0:.3g}{im0:+.3g}j"
    return f"branch {b}, from the pole at {start}"


def _draw_locus(ax, branches, features, colors, with_labels):
    for i, b in enumerate(sorted(branches)):
        pts = branches[b]
        ax.plot([p[1] for p in pts], [p[2] for p in pts], lw=1.4, color=colors[i % len(colors)],
                label=_branch_label(b, pts) if with_labels else None)
    if features:
        poles = features.get("open_loop_poles", [])
        zeros = features.get("open_loop_zeros", [])
        if poles:
            # Hollow markers, drawn under the branches' ends: a branch near a pole stays visible.
            ax.plot([p[0] for p in poles], [p[1] for p in poles], "x", color="k", ms=8, mew=1.2,
                    label="open-loop poles" if with_labels else None, zorder=1)
        if zeros:
            ax.plot([z[0] for z in zeros], [z[1] for z in zeros], "o", mfc="none", mec="k",
                    ms=8, mew=1.2, label="open-loop zeros" if with_labels else None, zorder=1)
        margin = features.get("margin", {})
        if margin.get("ok"):
            pm = margin.get("poles_at_margin", [])
            if pm:
                closest = min(abs(p[0]) for p in pm)
                cross = [p for p in pm if abs(p[0]) <= closest + 1e-9 * (1 + closest)]
                w = margin.get("crossing_frequency_rad_s", 0.0)
                ax.plot([0.0 for _ in cross], [p[1] for p in cross], "r*", ms=13,
                        label=f"K* = {margin['gain']:.4g}, ω = ±{w:.3g} rad/s" if with_labels else None)
    ax.axhline(0.0, color="0.6", lw=0.7)
    ax.axvline(0.0, color="0.6", lw=0.7)
    ax.grid(True, lw=0.4, alpha=0.6)


def plot_root_locus(args):
    branches = read_locus_csv(args.csv)
    features_path = args.features or default_features_path(args.csv)
    features = None
    if os.path.exists(features_path):
        with open(features_path) as f:
            features = json.load(f)
    elif args.features:
        raise FileNotFoundError(features_path)

    # Two panels: the whole locus, and a zoom on the poles and zero near the origin (where
    # the slow branches would otherwise hide under the markers).
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(12.0, 5.6), gridspec_kw={"width_ratios": [3, 2]})
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    _draw_locus(ax, branches, features, colors, with_labels=True)
    _draw_locus(zoom, branches, features, colors, with_labels=False)
    if args.xlim:
        ax.set_xlim(*args.xlim)
    if args.ylim:
        ax.set_ylim(*args.ylim)
    zoom.set_xlim(*args.zoom_xlim)
    zoom.set_ylim(*args.zoom_ylim)
    for a in (ax, zoom):
        a.set_xlabel("Real axis (1/s)")
        a.set_ylabel("Imaginary axis (rad/s)")
    zoom.set_title(f"near the origin: Re in [{args.zoom_xlim[0]:g}, {args.zoom_xlim[1]:g}]", fontsize=10)
    title = args.title
    loop = (features or {}).get("loop")
    if loop:
        coefficients = "Table I coefficients" if loop.get("coefficients") == "exact" else "eq. (20) coefficients as printed"
        title += f", λ = {loop['lambda_per_s']:g} 1/s, ΔT = {loop['delta_t_s']:g} s ({coefficients})"
    fig.suptitle(title)
    # The legend below the axes, so that it never covers the locus or the K* label.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {args.out}: {len(branches)} branches; title: {title}")
    return 0


def add_root_locus_parser(subparsers):
    p = subparsers.add_parser("root-locus", help="root locus like Fig. 4 of Rakshit et al. 2020")
    p.add_argument("csv", help="locus CSV (gain,branch,real,imag)")
    p.add_argument("--out", required=True, help="output image (PNG)")
    p.add_argument("--features", help="features JSON (default: CSV stem + .features.json)")
    p.add_argument("--title", default="Root locus of G1(s) G2(s)")
    p.add_argument("--xlim", type=float, nargs=2, metavar=("MIN", "MAX"))
    p.add_argument("--ylim", type=float, nargs=2, metavar=("MIN", "MAX"))
    p.add_argument("--zoom-xlim", type=float, nargs=2, metavar=("MIN", "MAX"), default=(-6.0, 1.0),
                   help="real-axis range of the zoomed panel (default -6 1)")
    p.add_argument("--zoom-ylim", type=float, nargs=2, metavar=("MIN", "MAX"), default=(-4.0, 4.0),
                   help="imaginary-axis range of the zoomed panel (default -4 4)")
    p.add_argument("--dpi", type=int, default=150)
    p.set_defaults(func=plot_root_locus)


# ---- calibration: Figs. 7-9 of Rakshit et al. 2020 from a synthetic recording -------------------
# Reads RUN_DIR/sNN/eeg.edf (EDF+ written by `bcisim synth`) with MNE; epochs come from the
# EDF+ annotations ("p300 ...", "ssvep f=7", "mi side=right").

def _annotation_onsets(raw, prefix):
    return [float(a["onset"]) for a in raw.annotations if a["description"].startswith(prefix)]


def _epochs(data, fs, onsets, t0, t1):
    import numpy as np
    i0, i1 = int(round(t0 * fs)), int(round(t1 * fs))
    out = []
    for onset in onsets:
        k = int(round(onset * fs))
        if k + i0 >= 0 and k + i1 <= data.shape[-1]:
            out.append(data[..., k + i0:k + i1])
    return np.array(out), (np.arange(i0, i1) / fs)


def plot_calibration(args):
    import mne
    import numpy as np
    from scipy import signal

    path = os.path.join(args.run_dir, f"s{args.subject:02d}", "eeg.edf")
    raw = mne.io.read_raw_edf(path, preload=True, verbose="error")
    fs = raw.info["sfreq"]
    x = raw.get_data() * 1e6  # V -> uV
    names = raw.ch_names
    x = x - x.mean(axis=0, keepdims=True)  # CAR, Section III.A

    def band(lo, hi):
        sos = signal.ellip(3, 1, 60, [lo, hi], btype="bandpass", output="sos", fs=fs)
        return signal.sosfiltfilt(sos, x, axis=-1)

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    # Fig. 7: P300 at Cz, 0.1-10 Hz (Section III.D), single trials dotted, average solid.
    ax = axes[0]
    cz = band(0.1, 10)[names.index(args.p300_channel)]
    ep, t = _epochs(cz, fs, _annotation_onsets(raw, "p300"), -0.2, 0.8)
    ep = ep - ep[:, t < 0].mean(axis=1, keepdims=True)
    for trial in ep[:5]:
        ax.plot(t * 1e3, trial, ":", lw=1)
    ax.plot(t * 1e3, ep.mean(axis=0), "r-", lw=2, label=f"average of {len(ep)}")
    ax.axvline(0, color="k", lw=0.5)
    ax.set(xlabel="time after the crossing (ms)", ylabel="amplitude (uV)", title=f"Fig. 7: P300 at {args.p300_channel}")
    ax.legend(fontsize=8)
    # Fig. 8: PSD at O1 during gaze at the 7 Hz LED, 0.1-30 Hz.
    ax = axes[1]
    o1 = band(0.1, 30)[names.index(args.ssvep_channel)]
    ep, _ = _epochs(o1, fs, _annotation_onsets(raw, f"ssvep f={args.ssvep_frequency:g}"), 0.5, 4.0)
    psds = []
    for trial in ep:
        f, p = signal.welch(trial, fs=fs, nperseg=min(len(trial), int(2 * fs)))
        psds.append(10 * np.log10(p))
    psds = np.array(psds)
    for row in psds[:5]:
        ax.plot(f, row, ":", lw=1)
    ax.plot(f, psds.mean(axis=0), "k-", lw=2, label=f"average of {len(psds)}")
    shown = psds[:5, (f >= 1) & (f <= 30)]
    ax.set_ylim(shown.min() - 3, shown.max() + 3)
    ax.set(xlim=(0, 30), xlabel="frequency (Hz)", ylabel="PSD (dB re 1 uV^2/Hz)",
           title=f"Fig. 8: SSVEP {args.ssvep_frequency:g} Hz at {args.ssvep_channel}")
    ax.legend(fontsize=8)
    # Fig. 9: ERD % at C3 for right-hand MI, 8-11 Hz (Pfurtscheller and Lopes da Silva 1999).
    ax = axes[2]
    c3 = band(8, 11)[names.index(args.erd_channel)]
    ep, t = _epochs(c3, fs, _annotation_onsets(raw, "mi side=right"), -1.5, 5.0)
    power = ep ** 2
    kernel = np.ones(int(0.25 * fs)) / int(0.25 * fs)
    smooth = np.array([np.convolve(p, kernel, mode="same") for p in power])
    ref = smooth[:, (t >= -1.25) & (t < -0.25)].mean()
    for trial in smooth[:5]:
        ax.plot(t, 100 * (trial - ref) / ref, ":", lw=1)
    ax.plot(t, 100 * (smooth.mean(axis=0) - ref) / ref, "k-", lw=2, label=f"average of {len(smooth)}")
    ax.axvline(0, color="k", lw=0.5)
    ax.axhline(0, color="k", lw=0.5)
    ax.set(xlabel="time after the MI cue (s)", ylabel="ERD/ERS (%)", title=f"Fig. 9: ERD % at {args.erd_channel}, right-hand MI")
    ax.legend(fontsize=8)
    fig.suptitle(f"bcisim synthetic calibration session, subject {args.subject}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print(f"wrote {args.out}")
    return 0


def add_calibration_parser(subparsers):
    p = subparsers.add_parser("calibration", help="Figs. 7-9 of Rakshit et al. 2020 from a `bcisim synth` run")
    p.add_argument("run_dir", help="output directory of bcisim synth")
    p.add_argument("--subject", type=int, default=0)
    p.add_argument("--out", required=True, help="output image (PNG)")
    p.add_argument("--p300-channel", default="Cz")
    p.add_argument("--ssvep-channel", default="O1")
    p.add_argument("--ssvep-frequency", type=float, default=7.0)
    p.add_argument("--erd-channel", default="C3")
    p.add_argument("--dpi", type=int, default=120)
    p.set_defaults(func=plot_calibration)


# ---- movement: Fig. 3 of Rakshit et al. 2020, one movement of the closed loop -------------------
# Input contract (the closed-loop experiment writes these):
#   RUN_DIR/trace.csv, header "t_s,movement,link,angle_deg,target_deg,voltage_v" (further columns,
#     such as subject and trial, are ignored), one row per trace sample of one link, several
#     movements in one file.
#   RUN_DIR/events.jsonl, the kernel's event log (engine/kernel/event_log.hpp): one object per line,
#     {"t_ns":<int64 ns>,"source":...,"kind":...,<fields>}. Used here: kind "crossing" (a link passing
#     its target) and kind "p300_detection" (the P300 decoder fired), each with a "movement" field;
#     a detection says whether a P300 was really there in a boolean field "true".
# Assumed where the contract leaves it open (adapt here if the experiment differs): the time is
# "t_ns" (an event with "t", in seconds, is read too); the truth of a detection may also be named
# "is_true", "correct" or "genuine"; a detection without any of these is drawn as "truth unknown".

TRACE_HEADER = ["t_s", "movement", "link", "angle_deg", "target_deg", "voltage_v"]
DETECTION_TRUTH_KEYS = ("true", "is_true", "correct", "genuine")


def read_trace_csv(path):
    """{movement: {link: {"t": [...], "angle": [...], "target": [...], "voltage": [...]}}}"""
    movements = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in TRACE_HEADER if c not in (reader.fieldnames or [])]
        if missing:  # further columns (e.g. subject, trial) are allowed and ignored
            raise ValueError(f"{path}: header {reader.fieldnames} lacks {missing}, expected {TRACE_HEADER}")
        for row in reader:
            link = movements.setdefault(int(row["movement"]), {}).setdefault(
                int(row["link"]), {"t": [], "angle": [], "target": [], "voltage": []})
            link["t"].append(float(row["t_s"]))
            link["angle"].append(float(row["angle_deg"]))
            link["target"].append(float(row["target_deg"]))
            link["voltage"].append(float(row["voltage_v"]))
    return movements


def event_time_s(record):
    if "t_ns" in record:
        return record["t_ns"] * 1e-9
    return float(record["t"])


def read_movement_events(path, movement):
    """Crossings and P300 detections of one movement: (crossing times, [(time, truth or None)])."""
    crossings, detections = [], []
    if not os.path.exists(path):
        return crossings, detections
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
            except json.JSONDecodeError as e:
                raise ValueError(f"{path}:{number}: not a JSON object: {e}") from None
            if record.get("movement") != movement:
                continue
            if record.get("kind") == "crossing":
                crossings.append(event_time_s(record))
            elif record.get("kind") == "p300_detection":
                truth = next((bool(record[k]) for k in DETECTION_TRUTH_KEYS if k in record), None)
                detections.append((event_time_s(record), truth))
    return sorted(crossings), sorted(detections, key=lambda d: d[0])


def plot_movement(args):
    trace_path = os.path.join(args.run_dir, "trace.csv")
    if not os.path.isfile(trace_path):
        print(f"plot.py movement: {args.run_dir} has no trace.csv: the run recorded no trace; run the "
              f"scenario again with --set trace.enabled=true", file=sys.stderr)
        return 2
    movements = read_trace_csv(trace_path)
    if not movements:
        print(f"plot.py movement: {trace_path} has no samples", file=sys.stderr)
        return 2
    movement = min(movements) if args.movement is None else args.movement
    if movement not in movements:
        print(f"plot.py movement: no movement {movement} in {trace_path} (movements: "
              f"{', '.join(str(m) for m in sorted(movements))})", file=sys.stderr)
        return 2
    links = movements[movement]
    crossings, detections = read_movement_events(os.path.join(args.run_dir, "events.jsonl"), movement)
    t0 = min(min(link["t"]) for link in links.values())

    fig, (ax_angle, ax_volt) = plt.subplots(2, 1, sharex=True, figsize=(8.5, 6.0),
                                            gridspec_kw={"height_ratios": [3, 2]})
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, link_id in enumerate(sorted(links)):
        link = links[link_id]
        t = [x - t0 for x in link["t"]]
        color = colors[i % len(colors)]
        ax_angle.plot(t, link["angle"], color=color, lw=1.6, label=f"link {link_id} angle")
        ax_angle.plot(t, link["target"], color=color, lw=1.0, ls="--", label=f"link {link_id} target")
        ax_volt.plot(t, link["voltage"], color=color, lw=1.3, label=f"link {link_id}")

    # Vertical markers in both panels; one legend entry per kind.
    styles = {
        "crossing": dict(color="0.35", ls="-", lw=0.9, label="target crossing"),
        True: dict(color="tab:green", ls="--", lw=1.2, label="P300 detection (true)"),
        False: dict(color="tab:red", ls=":", lw=1.6, label="P300 detection (false)"),
        None: dict(color="tab:purple", ls="-.", lw=1.0, label="P300 detection (truth unknown)"),
    }
    marks = [(t, "crossing") for t in crossings] + [(t, truth) for t, truth in detections]
    labelled = set()
    for t, kind in marks:
        style = dict(styles[kind])
        label = style.pop("label")
        for ax in (ax_angle, ax_volt):
            ax.axvline(t - t0, label=None if (kind in labelled or ax is ax_volt) else label, **style)
        labelled.add(kind)

    ax_angle.set_ylabel("link angle (deg)")
    ax_angle.set_title(args.title or f"Movement {movement} (t0 = {t0:g} s)")
    ax_angle.grid(True, lw=0.4, alpha=0.6)
    ax_angle.legend(loc="best", fontsize=8)
    ax_volt.set_ylabel("armature voltage (V)")
    ax_volt.set_xlabel("time since the movement's first sample (s)")
    ax_volt.grid(True, lw=0.4, alpha=0.6)
    ax_volt.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    plt.close(fig)
    n_true = sum(1 for _, truth in detections if truth is True)
    n_false = sum(1 for _, truth in detections if truth is False)
    n_unknown = len(detections) - n_true - n_false
    print(f"movement {movement}: links {', '.join(str(k) for k in sorted(links))}; {len(crossings)} crossings; "
          f"P300 detections: {n_true} true, {n_false} false" + (f", {n_unknown} unknown" if n_unknown else ""))
    print(f"wrote {args.out}")
    return 0


def add_movement_parser(subparsers):
    p = subparsers.add_parser("movement", help="one movement like Fig. 3 of Rakshit et al. 2020 (angle, target, voltage)")
    p.add_argument("run_dir", help="run directory with trace.csv and events.jsonl")
    p.add_argument("--movement", type=int, help="movement number (default: the first in trace.csv)")
    p.add_argument("--out", required=True, help="output image (PNG)")
    p.add_argument("--title")
    p.add_argument("--dpi", type=int, default=120)
    p.set_defaults(func=plot_movement)


# ---- ha2021-offline: Fig. 6 of Ha et al. 2021 from a `bcisim evaluate` run ----------------------
# Input contract: RUN_DIR/metrics.json of the ha2021/offline experiment
# (engine/run/ha2021/offline_experiment.cpp):
#   eb, emg: {accuracy_pct, per_subject_accuracy_pct[], fpr_per_min, per_subject_fpr_per_min[],
#             paper{accuracy_pct, fpr_per_min}}
#   ssvep:   {headline_condition, conditions{NAME: {channels[], epoch_s, accuracy_pct,
#             itr_bits_per_min, per_subject_accuracy_pct[], per_subject_itr_bits_per_min[],
#             paper{accuracy_pct, itr_bits_per_min} (only Table 1's four conditions)}},
#             reference{msi, cca}}
# Panel A is Fig. 6A (per-subject EB, SSVEP and EMG accuracy; SSVEP in the headline condition,
# the paper's 3 channels, 4 s), with the means and the paper's means (Section 3.1; the paper prints
# no per-subject EB/EMG accuracy). Panel B is Table 1's ITR per condition (Fig. 6B shows it for the
# headline condition): bcisim's mean, its subjects as dots, the paper's mean. Conditions that are not
# in Table 1 (e.g. other epoch lengths) are drawn without a paper marker. --ssvep-condition picks
# panel A's SSVEP condition (the headline is the longest epoch: 6 s in ha2021_ssvep_window_sweep).

class InputError(Exception):
    """A run directory that cannot be drawn: one line on stderr, exit 2."""


def _metric(metrics, path, kind=None):
    node = metrics
    for key in path.split("."):
        if not isinstance(node, dict) or key not in node:
            raise InputError(f"no '{path}'")
        node = node[key]
    if kind == "number" and (isinstance(node, bool) or not isinstance(node, (int, float))):
        raise InputError(f"'{path}' is not a number")
    if kind == "list" and (not isinstance(node, list) or
                           any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in node)):
        raise InputError(f"'{path}' is not a list of numbers")
    return node


def read_ha2021_offline_metrics(run_dir):
    path = os.path.join(run_dir, "metrics.json")
    if not os.path.isfile(path):
        raise InputError(f"{run_dir} has no metrics.json: run `bcisim evaluate scenarios/ha2021_offline.yaml "
                         f"--out {run_dir}` first")
    try:
        with open(path) as f:
            metrics = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise InputError(f"{path}: not readable as JSON: {e}") from None
    if not isinstance(metrics, dict):
        raise InputError(f"{path}: not a JSON object")
    experiment = metrics.get("experiment")
    if experiment != "ha2021/offline":
        raise InputError(f"{path} is from experiment {experiment!r}, expected 'ha2021/offline' "
                         f"(bcisim evaluate scenarios/ha2021_offline.yaml)")
    try:
        _check_ha2021_offline_metrics(metrics)
    except InputError as e:
        raise InputError(f"{path}: {e}") from None
    return metrics


def _check_ha2021_offline_metrics(metrics):
    for family in ("eb", "emg"):
        _metric(metrics, f"{family}.accuracy_pct", "number")
        _metric(metrics, f"{family}.per_subject_accuracy_pct", "list")
    conditions = _metric(metrics, "ssvep.conditions")
    if not isinstance(conditions, dict) or not conditions:
        raise InputError("'ssvep.conditions' is empty")
    headline = _metric(metrics, "ssvep.headline_condition")
    if headline not in conditions:
        raise InputError(f"headline condition {headline!r} is not in ssvep.conditions "
                         f"({', '.join(conditions)})")
    for name in conditions:
        for key in ("accuracy_pct", "itr_bits_per_min"):
            _metric(metrics, f"ssvep.conditions.{name}.{key}", "number")
        for key in ("per_subject_accuracy_pct", "per_subject_itr_bits_per_min"):
            _metric(metrics, f"ssvep.conditions.{name}.{key}", "list")


def _condition_label(name, condition):
    channels = condition.get("channels")
    epoch = condition.get("epoch_s")
    if isinstance(channels, list) and channels and isinstance(epoch, (int, float)):
        return f"{'/'.join(str(c) for c in channels)}, {epoch:g} s"
    return name


def _paper(node, key):
    value = (node.get("paper") or {}).get(key) if isinstance(node, dict) else None
    return value if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def _led_count(run_dir):
    """The number of LEDs (protocol.led_frequencies in RUN_DIR/scenario.resolved.yaml), for the
    chance level; None when the file does not say (metrics.json does not)."""
    try:
        with open(os.path.join(run_dir, "scenario.resolved.yaml")) as f:
            for line in f:
                match = re.match(r"\s*led_frequencies:\s*\[([^\]]*)\]", line)
                if match:
                    return len([v for v in match.group(1).split(",") if v.strip()]) or None
    except OSError:
        pass
    return None


def plot_ha2021_offline(args):
    try:
        m = read_ha2021_offline_metrics(args.run_dir)
    except InputError as e:
        print(f"plot.py ha2021-offline: {e}", file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.run_dir, "ha2021_fig6.png")
    if not os.path.isdir(os.path.dirname(os.path.abspath(out))):
        print(f"plot.py ha2021-offline: {out}: no such directory", file=sys.stderr)
        return 2
    ssvep = m["ssvep"]
    conditions = ssvep["conditions"]
    headline = args.ssvep_condition or ssvep["headline_condition"]
    if headline not in conditions:
        print(f"plot.py ha2021-offline: no SSVEP condition {headline!r} in {args.run_dir}/metrics.json "
              f"(conditions: {', '.join(conditions)})", file=sys.stderr)
        return 2
    head = conditions[headline]
    # (label, the metrics.json object, whether its FPR goes in the legend, colour)
    series = [("EB", m["eb"], True, "tab:blue"),
              (f"SSVEP ({_condition_label(headline, head)})", head, False, "tab:orange"),
              ("EMG", m["emg"], True, "tab:green")]
    n_subjects = max(len(node["per_subject_accuracy_pct"]) for _, node, _, _ in series)

    names = list(conditions)
    itr_width = max(2.0, 0.5 * len(names))  # room for each condition's three-line label
    fig, (ax_acc, ax_itr) = plt.subplots(1, 2, figsize=(11.0 + 1.5 * itr_width, 5.6),
                                         gridspec_kw={"width_ratios": [3, itr_width]})

    # A: per subject, then the means (with the paper's means as black diamonds above them).
    width = 0.26
    groups = [f"S{i + 1}" for i in range(n_subjects)] + ["mean"]
    for k, (label, node, with_fpr, color) in enumerate(series):
        values, mean, paper = node["per_subject_accuracy_pct"], node["accuracy_pct"], _paper(node, "accuracy_pct")
        dx = (k - 1) * width
        fpr = ""
        if with_fpr and isinstance(node.get("fpr_per_min"), (int, float)):
            paper_fpr = _paper(node, "fpr_per_min")
            fpr = f"; FPR {node['fpr_per_min']:.2f}/min" + (f" (paper {paper_fpr:.2f})" if paper_fpr is not None else "")
        ax_acc.bar([i + dx for i in range(len(values))], values, width, color=color, alpha=0.85,
                   label=f"{label}{fpr}")
        ax_acc.bar([n_subjects + dx], [mean], width, color=color, edgecolor="k", lw=1.0)
        ax_acc.text(n_subjects + dx, mean / 2, f"{mean:.1f}", ha="center", va="center", rotation=90, fontsize=8)
        if paper is not None:
            ax_acc.plot([n_subjects + dx - width / 2, n_subjects + dx + width / 2], [paper, paper], color="k", lw=1.6)
            ax_acc.plot([n_subjects + dx], [paper], "D", color="k", ms=6,
                        label="paper's mean (Section 3.1)" if k == 0 else None)
            ax_acc.text(n_subjects + dx, max(paper, mean) + 2.5, f"{paper:.1f}", ha="center", va="bottom", fontsize=7)
    ax_acc.axvline(n_subjects - 0.5, color="0.5", lw=0.8, ls=":")
    n_leds = _led_count(args.run_dir)
    if n_leds:
        ax_acc.axhline(100.0 / n_leds, color="0.5", lw=0.8, ls="--",
                       label=f"SSVEP chance level ({100.0 / n_leds:.3g} %: {n_leds} LEDs)")
    ax_acc.set_xticks(range(len(groups)))
    ax_acc.set_xticklabels(groups)
    ax_acc.set_ylim(0, 118)
    ax_acc.set_yticks(range(0, 101, 20))
    ax_acc.set_ylabel("accuracy (%)")
    ax_acc.set_title("A: accuracy of triple eye-blink (EB), SSVEP and chewing EMG", fontsize=10)
    ax_acc.grid(True, axis="y", lw=0.4, alpha=0.6)
    handles, legend_labels = ax_acc.get_legend_handles_labels()
    order = sorted(range(len(handles)), key=lambda i: (legend_labels[i].startswith("paper"),
                                                        legend_labels[i].startswith("SSVEP chance")))
    ax_acc.legend([handles[i] for i in order], [legend_labels[i] for i in order], loc="upper center",
                  bbox_to_anchor=(0.5, -0.08), ncol=2, fontsize=8, frameon=False)

    # B: ITR per condition; bcisim's mean (bar), its subjects (dots), the paper's mean (diamond).
    itr_color = "tab:orange"
    paper_labelled = False
    for i, name in enumerate(names):
        c = conditions[name]
        is_head = name == headline
        ax_itr.bar([i], [c["itr_bits_per_min"]], 0.6, color=itr_color, alpha=0.85 if is_head else 0.45,
                   edgecolor="k" if is_head else "none", lw=1.0, label="bcisim mean" if i == 0 else None)
        subjects = c["per_subject_itr_bits_per_min"]
        offsets = [(j - (len(subjects) - 1) / 2) * min(0.08, 0.4 / max(len(subjects), 1)) for j in range(len(subjects))]
        ax_itr.plot([i + o for o in offsets], subjects, "o", color="0.25", ms=3.5, mfc="white",
                    label="bcisim subjects" if i == 0 else None)
        paper = _paper(c, "itr_bits_per_min")
        if paper is not None:
            ax_itr.plot([i], [paper], "D", color="k", ms=7, label=None if paper_labelled else "paper's mean (Table 1)")
            paper_labelled = True
    labels = []
    for name in names:
        c = conditions[name]
        paper_acc, paper_itr = _paper(c, "accuracy_pct"), _paper(c, "itr_bits_per_min")
        labels.append(f"{_condition_label(name, c)}\n{c['accuracy_pct']:.1f} %" +
                      (f" (paper {paper_acc:.1f})" if paper_acc is not None else "") +
                      f"\n{c['itr_bits_per_min']:.1f} bit/min" + (f" ({paper_itr:.1f})" if paper_itr is not None else ""))
    ax_itr.set_xticks(range(len(names)))
    ax_itr.set_xticklabels(labels, fontsize=7)
    ax_itr.set_ylabel("ITR (bit/min)")
    ax_itr.set_title("B: SSVEP ITR per condition (framed: the one in panel A)", fontsize=10)
    ax_itr.grid(True, axis="y", lw=0.4, alpha=0.6)
    ax_itr.set_ylim(0, max([1.0] + [max(conditions[n]["per_subject_itr_bits_per_min"] or [0]) for n in names] +
                           [_paper(conditions[n], "itr_bits_per_min") or 0 for n in names]) * 1.12)
    ax_itr.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3, fontsize=8, frameon=False)

    scenario = m.get("scenario", "?")
    fig.suptitle(args.title or f"{scenario}: {n_subjects} simulated subject{'s' if n_subjects != 1 else ''}, "
                 f"seed {m.get('seed', '?')} (Ha et al. 2021, Fig. 6 and Table 1)")
    fig.tight_layout()
    fig.savefig(out, dpi=args.dpi, bbox_inches="tight")
    plt.close(fig)
    parts = [f"{label} {node['accuracy_pct']:.2f} %" +
             (f" (paper {_paper(node, 'accuracy_pct'):.2f})" if _paper(node, "accuracy_pct") is not None else "")
             for label, node, _, _ in series]
    print(f"ha2021-offline: {n_subjects} subjects; " + "; ".join(parts) + f"; {len(names)} SSVEP conditions")
    print(f"wrote {out}")
    return 0


def add_ha2021_offline_parser(subparsers):
    p = subparsers.add_parser("ha2021-offline",
                              help="Fig. 6 of Ha et al. 2021 (EB, SSVEP, EMG accuracy; SSVEP ITR) from a `bcisim evaluate` run")
    p.add_argument("run_dir", help="output directory of bcisim evaluate scenarios/ha2021_offline.yaml")
    p.add_argument("--out", help="output image (PNG; default RUN_DIR/ha2021_fig6.png)")
    p.add_argument("--ssvep-condition", metavar="NAME",
                   help="the SSVEP condition of panel A, e.g. 3ch_4s (default: metrics.json's ssvep.headline_condition)")
    p.add_argument("--title")
    p.add_argument("--dpi", type=int, default=120)
    p.set_defaults(func=plot_ha2021_offline)


# ---- bhattacharyya-run: Fig. 5 of Bhattacharyya et al. from one run of `bhattacharyya/online` -----
# Input contract (engine/run/bhattacharyya/online_experiment.cpp): RUN_DIR/metrics.json with
# experiment "bhattacharyya/online", arm {upper_length_m, fore_length_m}, start_deg [theta, phi],
# segment_duration_s; RUN_DIR/trials.csv (subject, run, target_theta_deg, target_phi_deg, success,
# time_s, ...); RUN_DIR/events.jsonl with one "decision" record per 500 ms (subject, run, t_ns,
# decoded, intended, command, theta_deg, phi_deg: the set-point after the command). Panel A: the
# arm's poses in the workspace by eq. (1) (x = L2 cos phi, y = L1 sin theta + L2 sin phi,
# z = L1 cos theta; link 2 kept level), from the start (light) to the last decision (dark), with
# the target's pose; panel B: theta and phi against time, the target's angles dashed, a decision
# that was not the intended one marked.

def _bhattacharyya_metrics(run_dir, experiment):
    path = os.path.join(run_dir, "metrics.json")
    if not os.path.isfile(path):
        raise InputError(f"{run_dir} has no metrics.json (run `bcisim run` on a bhattacharyya scenario first)")
    with open(path) as f:
        try:
            metrics = json.load(f)
        except json.JSONDecodeError as e:
            raise InputError(f"{path}: not JSON: {e}") from None
    if metrics.get("experiment") != experiment:
        raise InputError(f"{path}: experiment {metrics.get('experiment')!r}, expected {experiment!r}")
    return metrics


def read_bhattacharyya_run(run_dir, subject, run):
    """(metrics, trial row, [decision records]) of one run; InputError when something is missing."""
    metrics = _bhattacharyya_metrics(run_dir, "bhattacharyya/online")
    _metric(metrics, "arm.upper_length_m", "number")
    _metric(metrics, "arm.fore_length_m", "number")
    _metric(metrics, "start_deg", "list")
    _metric(metrics, "segment_duration_s", "number")
    trials_path = os.path.join(run_dir, "trials.csv")
    if not os.path.isfile(trials_path):
        raise InputError(f"{run_dir} has no trials.csv")
    rows = []
    with open(trials_path, newline="") as f:
        reader = csv.DictReader(f)
        for row in reader:
            rows.append(row)
    if not rows:
        raise InputError(f"{trials_path} has no runs")
    if subject is None:
        subject = int(rows[0]["subject"])
    if run is None:
        run = min(int(r["run"]) for r in rows if int(r["subject"]) == subject) if any(
            int(r["subject"]) == subject for r in rows) else 0
    trial = next((r for r in rows if int(r["subject"]) == subject and int(r["run"]) == run), None)
    if trial is None:
        raise InputError(f"{trials_path}: no run {run} of subject {subject}")
    events_path = os.path.join(run_dir, "events.jsonl")
    if not os.path.isfile(events_path):
        raise InputError(f"{run_dir} has no events.jsonl")
    decisions = []
    with open(events_path) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
            except json.JSONDecodeError as e:
                raise InputError(f"{events_path}:{number}: not a JSON object: {e}") from None
            if record.get("kind") == "decision" and record.get("subject") == subject and record.get("run") == run:
                decisions.append(record)
    if not decisions:
        raise InputError(f"{events_path}: no decisions of subject {subject}, run {run}")
    decisions.sort(key=event_time_s)
    return metrics, trial, decisions


def _arm_points(l1, l2, theta_deg, phi_deg):
    """Shoulder, elbow (link 1's tip) and gripper of eq. (1), alpha = 90 deg."""
    import math
    t, p = math.radians(theta_deg), math.radians(phi_deg)
    elbow = (0.0, l1 * math.sin(t), l1 * math.cos(t))
    gripper = (l2 * math.cos(p), elbow[1] + l2 * math.sin(p), elbow[2])
    return [(0.0, 0.0, 0.0), elbow, gripper]


def plot_bhattacharyya_run(args):
    try:
        metrics, trial, decisions = read_bhattacharyya_run(args.run_dir, args.subject, args.run)
    except InputError as e:
        print(f"plot.py bhattacharyya-run: {e}", file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.run_dir, "bhattacharyya_fig5.png")
    l1, l2 = metrics["arm"]["upper_length_m"], metrics["arm"]["fore_length_m"]
    subject, run = int(trial["subject"]), int(trial["run"])
    target = (float(trial["target_theta_deg"]), float(trial["target_phi_deg"]))
    t0 = event_time_s(decisions[0])
    # A decision records the set-point after its command, reached one segment later; the start
    # comes first, at the first decision.
    start = [float(a) for a in metrics["start_deg"]]
    segment = float(metrics["segment_duration_s"])
    times = [0.0] + [event_time_s(d) - t0 + segment for d in decisions]
    theta = [start[0]] + [float(d["theta_deg"]) for d in decisions]
    phi = [start[1]] + [float(d["phi_deg"]) for d in decisions]
    missed = [i + 1 for i, d in enumerate(decisions) if d.get("decoded") != d.get("intended")]

    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the 3d projection)
    fig = plt.figure(figsize=(12.0, 5.2))
    ax_arm = fig.add_subplot(1, 2, 1, projection="3d")
    ax_t = fig.add_subplot(1, 2, 2)
    # Poses: every distinct set-point in order, light to dark.
    poses = []
    for th, ph in zip(theta, phi):
        if not poses or poses[-1] != (th, ph):
            poses.append((th, ph))
    cmap = plt.get_cmap("Blues")
    for k, (th, ph) in enumerate(poses):
        pts = _arm_points(l1, l2, th, ph)
        shade = 0.3 + 0.7 * (k + 1) / len(poses)
        ax_arm.plot([p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts], "-o", color=cmap(shade), lw=1.6, ms=3,
                    label="arm poses (start light, end dark)" if k == len(poses) - 1 else None)
    tp = _arm_points(l1, l2, *target)
    ax_arm.plot([p[0] for p in tp], [p[1] for p in tp], [p[2] for p in tp], "--", color="tab:red", lw=1.6,
                label=f"target ({target[0]:g}, {target[1]:g}) deg")
    ax_arm.scatter([tp[2][0]], [tp[2][1]], [tp[2][2]], color="tab:red", s=30)
    ax_arm.set_xlabel("x (m)")
    ax_arm.set_ylabel("y (m)")
    ax_arm.set_zlabel("z (m)")
    ax_arm.set_title("arm poses towards the target (eq. 1)")
    ax_arm.legend(loc="upper left", fontsize=8)

    ax_t.step(times, theta, where="post", color="tab:blue", lw=1.5, label="theta set-point")
    ax_t.step(times, phi, where="post", color="tab:orange", lw=1.5, label="phi set-point")
    ax_t.axhline(target[0], color="tab:blue", ls="--", lw=1.0, label="target theta")
    ax_t.axhline(target[1], color="tab:orange", ls="--", lw=1.0, label="target phi")
    if missed:
        ax_t.plot([times[i] for i in missed], [theta[i] for i in missed], "x", color="tab:red", ms=5,
                  label="decision not the intended one")
    ax_t.set_xlabel("time from the first decision (s)")
    ax_t.set_ylabel("joint angle (deg)")
    success = trial["success"] == "1"
    ax_t.set_title(f"subject {subject}, run {run}: " + (f"hit in {float(trial['time_s']):g} s" if success else "no hit"))
    ax_t.grid(True, lw=0.4, alpha=0.6)
    ax_t.legend(loc="best", fontsize=8)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(out, dpi=args.dpi)
    plt.close(fig)
    print(f"bhattacharyya-run: subject {subject}, run {run}, target ({target[0]:g}, {target[1]:g}) deg: {len(decisions)} decisions, "
          f"{len(missed)} not the intended one, {len(poses)} poses, " + ("hit" if success else "no hit") +
          f"; decoder {metrics.get('decoder')}")
    print(f"wrote {out}")
    return 0


def add_bhattacharyya_run_parser(subparsers):
    p = subparsers.add_parser("bhattacharyya-run",
                              help="one online run like Fig. 5 of Bhattacharyya et al. (arm poses towards the target)")
    p.add_argument("run_dir", help="output directory of bcisim run scenarios/bhattacharyya_online*.yaml")
    p.add_argument("--subject", type=int, help="subject index (default: the first in trials.csv)")
    p.add_argument("--run", type=int, help="run of that subject (default: its first)")
    p.add_argument("--out", help="output image (PNG; default RUN_DIR/bhattacharyya_fig5.png)")
    p.add_argument("--title")
    p.add_argument("--dpi", type=int, default=120)
    p.set_defaults(func=plot_bhattacharyya_run)


# ---- bhattacharyya-planner: Table 4 of Bhattacharyya et al. as a figure ----------------------
# Input contract (engine/run/bhattacharyya/planner_experiment.cpp): RUN_DIR/metrics.json with
# experiment "bhattacharyya/planner", optimizers {NAME: {energy_j_s{mean}, evaluations_per_segment,
# paper{energy, evaluations} (de_conventional carries DE's)}}, segments; RUN_DIR/trials.csv
# (optimizer, run, energy_j_s, evaluations, ...). Panel A: each run's energy (dots) and the mean
# (bar) per optimiser, the paper's figure written beside (its "units of energy" are not ours: the
# paper gives no arm, so the scale differs); panel B: objective evaluations per segment, ours
# against the paper's.

def plot_bhattacharyya_planner(args):
    try:
        metrics = _bhattacharyya_metrics(args.run_dir, "bhattacharyya/planner")
        optimizers = _metric(metrics, "optimizers")
        if not isinstance(optimizers, dict) or not optimizers:
            raise InputError("metrics.json: 'optimizers' is empty")
        names = list(optimizers)
        for name in names:
            _metric(metrics, f"optimizers.{name}.evaluations_per_segment", "number")
        trials_path = os.path.join(args.run_dir, "trials.csv")
        if not os.path.isfile(trials_path):
            raise InputError(f"{args.run_dir} has no trials.csv")
        energies = {name: [] for name in names}
        with open(trials_path, newline="") as f:
            for row in csv.DictReader(f):
                if row.get("optimizer") in energies and row.get("energy_j_s"):
                    energies[row["optimizer"]].append(float(row["energy_j_s"]))
    except InputError as e:
        print(f"plot.py bhattacharyya-planner: {e}", file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.run_dir, "bhattacharyya_table4.png")
    fig, (ax_e, ax_n) = plt.subplots(1, 2, figsize=(11.0, 4.6))
    xs = list(range(len(names)))
    means = [sum(v) / len(v) if v else float("nan") for v in energies.values()]
    ax_e.bar(xs, means, color="0.8", width=0.6, label="mean of the runs")
    for x, name in zip(xs, names):
        v = energies[name]
        ax_e.plot([x + 0.18 * ((i % 5) - 2) / 2 for i in range(len(v))], v, "o", color="tab:blue", ms=3,
                  label="one run" if x == 0 else None)
        paper = optimizers[name].get("paper", {})
        if "energy" in paper:
            ax_e.annotate(f"paper {paper['energy']:.4g}", (x, means[x]), textcoords="offset points", xytext=(0, 6),
                          ha="center", fontsize=8)
    finite = [m for m in means if m == m]
    if finite:
        spread = max(max(v) for v in energies.values() if v) - min(min(v) for v in energies.values() if v)
        low = min(min(v) for v in energies.values() if v)
        ax_e.set_ylim(low - max(spread, 1e-3 * abs(low)) * 1.5, low + max(spread, 1e-3 * abs(low)) * 3.0)
    ax_e.set_xticks(xs)
    ax_e.set_xticklabels(names)
    ax_e.set_ylabel("sum of F_K over the segments (J s)")
    ax_e.set_title(f"energy found ({metrics.get('segments')} segments)")
    ax_e.legend(loc="upper right", fontsize=8)
    ours = [optimizers[n]["evaluations_per_segment"] for n in names]
    ax_n.bar([x - 0.2 for x in xs], ours, width=0.4, color="tab:blue", label="bcisim")
    paper_n = [optimizers[n].get("paper", {}).get("evaluations", float("nan")) for n in names]
    ax_n.bar([x + 0.2 for x in xs], paper_n, width=0.4, color="tab:orange", label="paper (Table 4)")
    ax_n.set_xticks(xs)
    ax_n.set_xticklabels(names)
    ax_n.set_ylabel("objective evaluations per segment")
    ax_n.set_title("evaluations (Table 4)")
    ax_n.legend(loc="upper left", fontsize=8)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(out, dpi=args.dpi)
    plt.close(fig)
    print("bhattacharyya-planner: " + "; ".join(
        f"{n} {m:.4f} J s, {e:.0f} evaluations per segment" for n, m, e in zip(names, means, ours)))
    print(f"wrote {out}")
    return 0


def add_bhattacharyya_planner_parser(subparsers):
    p = subparsers.add_parser("bhattacharyya-planner",
                              help="Table 4 of Bhattacharyya et al. (energy and evaluations per optimiser) from a planner run")
    p.add_argument("run_dir", help="output directory of bcisim run scenarios/bhattacharyya_planner.yaml")
    p.add_argument("--out", help="output image (PNG; default RUN_DIR/bhattacharyya_table4.png)")
    p.add_argument("--title")
    p.add_argument("--dpi", type=int, default=120)
    p.set_defaults(func=plot_bhattacharyya_planner)


SUBCOMMANDS = [add_root_locus_parser, add_calibration_parser, add_movement_parser, add_ha2021_offline_parser,
               add_bhattacharyya_run_parser, add_bhattacharyya_planner_parser]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    subparsers = parser.add_subparsers(dest="command", required=True)
    for add in SUBCOMMANDS:
        add(subparsers)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
