#!/usr/bin/python3
"""Oracle for bcisim's EDF+ writer: MNE (an independent EDF+ reader) reads what we wrote.

Usage: test_edf_oracle.py PATH/TO/edf_oracle_write

The program writes edf_200.edf / edf_512.edf (19 channels of the 10-20 system, 10 s, sinusoids,
a ramp over the physical range, a sawtooth, a constant, and eight annotations) and a JSON sidecar
with the exact samples in microvolts and the annotations. mne.io.read_raw_edf(preload=True)
must give back: the channel names, the sampling rate, the number of samples, the start date
(01-JAN-2000 00:00:00 UTC, fixed for determinism), every annotation (onset, duration,
description), and every sample within half a 16-bit step (physical range / 65535 / 2; MNE
returns volts, the sidecar holds microvolts).
Exit status 1 on any mismatch, on a missing import (never a skip), or a failing writer.
"""
import datetime
import json
import pathlib
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import mne
except ImportError as exc:  # the oracle must FAIL, never skip
    print(f"FAIL: oracle needs numpy and mne (python3-mne) for /usr/bin/python3: {exc}",
          file=sys.stderr)
    sys.exit(1)

failures = []


def check(name, ok, detail=""):
    print(f"{'ok  ' if ok else 'FAIL'} {name} {detail}")
    if not ok:
        failures.append(name)


def check_case(edf, sidecar):
    ref = json.loads(sidecar.read_text())
    fs = ref["fs_hz"]
    tag = f"[{int(fs)} Hz]"
    raw = mne.io.read_raw_edf(str(edf), preload=True, verbose="error")
    check(f"{tag} channel names", raw.ch_names == ref["labels"], f"{raw.ch_names}")
    check(f"{tag} sampling rate", raw.info["sfreq"] == fs, f"{raw.info['sfreq']} vs {fs}")
    expected = np.asarray(ref["samples_uv"], dtype=float)
    check(f"{tag} n_samples", raw.n_times == expected.shape[1],
          f"{raw.n_times} vs {expected.shape[1]}")
    check(f"{tag} channel types are EEG", set(raw.get_channel_types()) == {"eeg"})
    want_date = datetime.datetime(2000, 1, 1, 0, 0, 0, tzinfo=datetime.timezone.utc)
    check(f"{tag} start date", raw.info["meas_date"] == want_date, f"{raw.info['meas_date']}")

    data_v = raw.get_data()
    if data_v.shape == expected.shape:
        step_v = (ref["physical_max_uv"] - ref["physical_min_uv"]) / 65535.0 * 1e-6
        check(f"{tag} writer's step", abs(ref["step_uv"] * 1e-6 - step_v) < 1e-18)
        err = np.abs(data_v - expected * 1e-6)
        worst = float(err.max())
        # Half a step, plus a few ulps for the two scalings (ours and MNE's) in float64.
        check(f"{tag} samples within half a 16-bit step", worst <= 0.5 * step_v * (1 + 1e-6),
              f"max |err| = {worst:.3e} V, half step = {0.5 * step_v:.3e} V")
        # The quantisation is really happening (not an accidental float copy): errors reach a
        # good part of the half step somewhere.
        check(f"{tag} quantisation visible", worst > 0.1 * step_v, f"{worst:.3e} V")
        check(f"{tag} no clipping", ref["samples_clipped"] == 0)
        ramp = data_v[ref["labels"].index("Fz")]
        check(f"{tag} ramp spans the range", ramp.min() < -3100e-6 and ramp.max() > 3100e-6)
    else:
        check(f"{tag} data shape", False, f"{data_v.shape} vs {expected.shape}")

    ann = raw.annotations
    want = sorted(ref["annotations"], key=lambda a: a["onset_s"])  # stable: ties keep order
    check(f"{tag} annotation count", len(ann) == len(want), f"{len(ann)} vs {len(want)}")
    if len(ann) == len(want):
        onset_ok = np.allclose(ann.onset, [a["onset_s"] for a in want], rtol=0, atol=1e-9)
        dur_ok = np.allclose(ann.duration, [a["duration_s"] for a in want], rtol=0, atol=1e-9)
        text_ok = list(ann.description) == [a["text"] for a in want]
        check(f"{tag} annotation onsets", onset_ok, f"{list(ann.onset)}")
        check(f"{tag} annotation durations", dur_ok, f"{list(ann.duration)}")
        check(f"{tag} annotation descriptions", text_ok, f"{list(ann.description)}")


def main():
    if len(sys.argv) != 2:
        print("usage: test_edf_oracle.py PATH/TO/edf_oracle_write", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory(prefix="bcisim_edf_oracle_") as tmp:
        out = pathlib.Path(tmp)
        proc = subprocess.run([sys.argv[1], str(out)], capture_output=True, text=True)
        if proc.returncode != 0:
            print(f"FAIL: writer exited {proc.returncode}: {proc.stderr}", file=sys.stderr)
            return 1
        for fs in (200, 512):
            edf = out / f"edf_{fs}.edf"
            sidecar = out / f"edf_{fs}.json"
            if not edf.exists() or not sidecar.exists():
                check(f"[{fs} Hz] files written", False)
                continue
            check_case(edf, sidecar)
    if failures:
        print(f"FAIL: {len(failures)} check(s): {', '.join(failures)}", file=sys.stderr)
        return 1
    print("all EDF+ oracle checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
