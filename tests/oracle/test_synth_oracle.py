#!/usr/bin/python3
"""Oracle: a `bcisim synth` run's EDF+ files read back with mne.io.read_raw_edf.

Checks, per subject: channel names and sampling rate as in the scenario; one annotation per
cue, ERP and blink of events.jsonl, at the same onset (to the EDF+ TAL resolution) and with the
kind in its text; the number of samples equals the protocol length; the signal is finite and in
the tens of microvolts. Fails (exit 1), never skips, when mne or numpy is missing.
"""
import json
import os
import shutil
import subprocess
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


try:
    import mne
    import numpy as np
except Exception as e:  # noqa: BLE001
    fail(f"oracle needs /usr/bin/python3 with python3-mne and python3-numpy: {e}")

bcisim, scenario, out = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(out, ignore_errors=True)
cmd = [bcisim, "synth", scenario, "--out", out, "--set", "subjects.count=2",
       "--set", "calibration.repetitions=3", "--set", "eeg.sampling_rate=250",
       "--set", "eeg.channels=[FPz, Fz, C3, Cz, C4, T7, T8, Pz, O1, Oz, O2]"]
r = subprocess.run(cmd, capture_output=True, text=True)
if r.returncode != 0:
    fail(f"bcisim synth exited {r.returncode}: {r.stderr}")

events = [json.loads(line) for line in open(os.path.join(out, "events.jsonl"))]
metrics = json.load(open(os.path.join(out, "metrics.json")))
channels = ["FPz", "Fz", "C3", "Cz", "C4", "T7", "T8", "Pz", "O1", "Oz", "O2"]
checked = 0
for subject in metrics["subjects"]:
    index = subject["subject"]
    raw = mne.io.read_raw_edf(os.path.join(out, subject["recording"]), preload=True, verbose="error")
    if raw.ch_names != channels:
        fail(f"s{index}: channels {raw.ch_names}")
    if raw.info["sfreq"] != 250:
        fail(f"s{index}: sfreq {raw.info['sfreq']}")
    # EDF+C pads the last 1 s record: the recording is at least the protocol's length.
    if not (subject["samples"] <= raw.n_times < subject["samples"] + 250):
        fail(f"s{index}: {raw.n_times} samples, expected {subject['samples']} (+ padding)")
    x = raw.get_data()[:, :subject["samples"]] * 1e6
    if not np.all(np.isfinite(x)):
        fail(f"s{index}: non-finite samples")
    rms = np.sqrt(np.mean((x - x.mean(axis=1, keepdims=True)) ** 2, axis=1))
    if not (np.all(rms > 3) and np.all(rms < 300)):
        fail(f"s{index}: channel RMS {rms} uV outside scalp EEG levels")
    for ch, value in zip(channels, rms):
        if abs(value - subject["channel_rms_uv"][ch]) > 0.01 * value + 0.05:  # 16-bit quantisation
            fail(f"s{index} {ch}: RMS {value} read back, {subject['channel_rms_uv'][ch]} in metrics")
    mine = [e for e in events if e.get("subject") == index and e["kind"] in ("cue", "erp", "blink")]
    ann = list(raw.annotations)
    if len(ann) != len(mine):
        fail(f"s{index}: {len(ann)} annotations, {len(mine)} cue/erp/blink events")
    onsets_log = sorted(e["t_ns"] * 1e-9 for e in mine)
    onsets_edf = sorted(float(a["onset"]) for a in ann)
    worst = max(abs(a - b) for a, b in zip(onsets_log, onsets_edf))
    if worst > 1e-6:
        fail(f"s{index}: annotation onsets differ from the log by up to {worst} s")
    kinds = {"ssvep": 0, "mi side=": 0, "p300": 0, "blink": 0, "fixation": 0}
    for a in ann:
        for k in kinds:
            kinds[k] += a["description"].startswith(k)
    if kinds["ssvep"] != 9 or kinds["mi side="] != 6 or kinds["p300"] != 3 or kinds["fixation"] != 3:
        fail(f"s{index}: annotation kinds {kinds}")
    checked += 1
print(f"ok: {checked} recordings read by MNE {mne.__version__}: channels, rate, samples, RMS, "
      f"annotations match the event log")
