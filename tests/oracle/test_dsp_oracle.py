#!/usr/bin/python3
"""Oracle for bcisim_dsp: recompute the dump of dsp_oracle_dump with numpy/scipy.

Usage: test_dsp_oracle.py PATH/TO/dsp_oracle_dump

Checks (independent implementations on the Python side):
  * elliptic/Butterworth designs against scipy.signal.ellip/butter(..., output='sos', fs=fs):
    the complex frequency response (sosfreqz) within 1e-6 ABSOLUTE (|H| <= 1 in the passband),
    the sections themselves (same pairing and order as zpk2sos; reported, max abs difference),
    sosfilt and sosfiltfilt outputs of the dumped test signal within 1e-9 absolute (the signal is
    O(1)), and the online block filter equal to sosfilt;
  * Yule-Walker AR (eq. 2-3 sign convention) against a numpy Yule-Walker (biased autocorrelation,
    scipy.linalg.solve_toeplitz) within 1e-10, and the AR PSD of eq. (4) against
    sigma^2 / fs |H|^2 from scipy.signal.freqz(1, [1, a]) (relative 1e-10);
  * AAR by RLS against a numpy re-implementation of the same recursion (1e-9);
  * the analytic signal against scipy.signal.hilbert within 1e-10;
  * Welch PSD against scipy.signal.welch defaults (relative 1e-10 of the peak).
Exit status 1 on any mismatch, on a missing import (never a skip), or a failing dump.
"""
import json
import subprocess
import sys
import warnings

try:
    import numpy as np
    import scipy.linalg
    import scipy.signal
except ImportError as exc:  # the oracle must FAIL, never skip
    print(f"FAIL: oracle needs numpy and scipy for /usr/bin/python3: {exc}", file=sys.stderr)
    sys.exit(1)

failures = []


def check(name, ok, detail=""):
    status = "ok  " if ok else "FAIL"
    print(f"{status} {name} {detail}")
    if not ok:
        failures.append(name)


def maxabs(a, b):
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))))


def check_filters(filters):
    exact_sos = 0
    for f in filters:
        name = (f"{f['kind']}({f['order']}, {f['btype']}, {f['f1']:g}"
                f"{'-' + format(f['f2'], 'g') if f['btype'] in ('bandpass', 'bandstop') else ''}"
                f" Hz, fs {f['fs']:g})")
        btype = f["btype"]
        wn = [f["f1"], f["f2"]] if btype in ("bandpass", "bandstop") else f["f1"]
        if f["kind"] == "ellip":
            ref = scipy.signal.ellip(f["order"], f["rp"], f["rs"], wn, btype=btype, output="sos",
                                     fs=f["fs"])
        else:
            ref = scipy.signal.butter(f["order"], wn, btype=btype, output="sos", fs=f["fs"])
        mine = np.array(f["sos"])
        freqs = np.array(f["freqs"])
        h = np.array(f["h_re"]) + 1j * np.array(f["h_im"])
        _, h_ref = scipy.signal.sosfreqz(ref, worN=freqs, fs=f["fs"])
        err_h = maxabs(h, h_ref)
        check(f"{name} response", err_h <= 1e-6, f"max |dH| = {err_h:.2e} (abs, tol 1e-6)")
        if mine.shape == ref.shape:
            err_sos = maxabs(mine, ref)
            same = err_sos <= 1e-12 * max(1.0, float(np.max(np.abs(ref))))
            exact_sos += same
            check(f"{name} sos == scipy", same, f"max |dsos| = {err_sos:.2e} (tol 1e-12)")
        else:
            check(f"{name} sos shape", False, f"{mine.shape} vs {ref.shape}")
        x = np.array(f["x"])
        err_y = maxabs(f["sosfilt"], scipy.signal.sosfilt(ref, x))
        check(f"{name} sosfilt", err_y <= 1e-9, f"max |dy| = {err_y:.2e} (abs, tol 1e-9)")
        err_yy = maxabs(f["sosfiltfilt"], scipy.signal.sosfiltfilt(ref, x))
        check(f"{name} sosfiltfilt", err_yy <= 1e-9, f"max |dy| = {err_yy:.2e} (abs, tol 1e-9)")
        # Channel 0 (the signal itself) fed in uneven chunks must equal the one-shot sosfilt to
        # the bit; channel 2 (3 x signal) is compared with scipy.
        err_on0 = maxabs(f["online_ch0"], f["sosfilt"])
        check(f"{name} online block filter == sosfilt", err_on0 == 0.0, f"max |dy| = {err_on0:.2e}")
        err_on2 = maxabs(f["online_ch2"], scipy.signal.sosfilt(ref, 3.0 * x))
        check(f"{name} online block filter (3x)", err_on2 <= 3e-9,
              f"max |dy| = {err_on2:.2e} (abs, tol 3e-9)")
    print(f"     sos equal to scipy's (pairing, order, values to 1e-12) for {exact_sos} of "
          f"{len(filters)} designs")


def yule_walker_numpy(x, order, demean):
    x = np.asarray(x, dtype=float)
    if demean:
        x = x - x.mean()
    n = len(x)
    r = np.array([np.dot(x[: n - k], x[k:]) / n for k in range(order + 1)])
    rho = scipy.linalg.solve_toeplitz(r[:order], r[1 : order + 1])
    return -rho, r[0] - np.dot(rho, r[1:])


def check_ar(models):
    for m in models:
        name = f"yule-walker order {m['order']} n {len(m['x'])} demean {m['demean']}"
        a_ref, var_ref = yule_walker_numpy(m["x"], m["order"], m["demean"])
        err_a = maxabs(m["a"], a_ref)
        err_v = abs(m["noise_variance"] - var_ref) / var_ref
        check(f"{name} a(k)", err_a <= 1e-10, f"max |da| = {err_a:.2e} (tol 1e-10)")
        check(f"{name} noise variance", err_v <= 1e-10, f"rel err = {err_v:.2e} (tol 1e-10)")
        fs = m["fs"]
        freqs = np.array(m["freqs"])
        _, h = scipy.signal.freqz([1.0], np.concatenate(([1.0], a_ref)), worN=freqs, fs=fs)
        psd_ref = var_ref / fs * np.abs(h) ** 2  # eq. (4), two-sided, T = 1/fs
        err_p = float(np.max(np.abs(np.array(m["psd"]) - psd_ref) / psd_ref))
        check(f"{name} PSD eq. (4)", err_p <= 1e-10, f"max rel err = {err_p:.2e} (tol 1e-10)")
        one = np.where((freqs > 0) & (freqs < fs / 2), 2.0, 1.0) * psd_ref
        err_1 = float(np.max(np.abs(np.array(m["psd_onesided"]) - one) / one))
        check(f"{name} one-sided PSD", err_1 <= 1e-10, f"max rel err = {err_1:.2e}")


def check_aar(d):
    p, lam = d["order"], 1.0 - d["uc"]
    x = np.array(d["x"])
    theta = np.zeros(p)
    P = d["p0"] * np.eye(p)
    out = np.zeros((p, len(x)))
    for t in range(len(x)):
        phi = np.array([x[t - k] if t - k >= 0 else 0.0 for k in range(1, p + 1)])
        e = x[t] - theta @ phi
        k = P @ phi / (lam + phi @ P @ phi)
        theta = theta + k * e
        P = (P - np.outer(k, phi @ P)) / lam
        out[:, t] = -theta
    err = maxabs(d["a"], out)
    check("AAR RLS trajectory (p 6, UC 0.008)", err <= 1e-9, f"max |da| = {err:.2e} (tol 1e-9)")


def check_hilbert(cases):
    for c in cases:
        x = np.array(c["x"])
        z = np.array(c["re"]) + 1j * np.array(c["im"])
        err = maxabs(z, scipy.signal.hilbert(x))
        check(f"hilbert n {len(x)}", err <= 1e-10, f"max |dz| = {err:.2e} (tol 1e-10)")


def check_welch(cases):
    for c in cases:
        x = np.array(c["x"])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # nperseg > len(x) is capped, as on our side
            f_ref, p_ref = scipy.signal.welch(x, fs=c["fs"], nperseg=c["nperseg"])
        ok_f = len(f_ref) == len(c["freqs"]) and maxabs(c["freqs"], f_ref) <= 1e-12
        err = maxabs(c["psd"], p_ref) / float(np.max(p_ref)) if ok_f else np.inf
        check(f"welch n {len(x)} fs {c['fs']:g} nperseg {c['nperseg']}", ok_f and err <= 1e-10,
              f"max err / peak = {err:.2e} (tol 1e-10)")


def main():
    if len(sys.argv) != 2:
        print("usage: test_dsp_oracle.py PATH/TO/dsp_oracle_dump", file=sys.stderr)
        return 1
    run = subprocess.run([sys.argv[1]], capture_output=True, text=True)
    if run.returncode != 0:
        print(f"FAIL: dump exited {run.returncode}: {run.stderr}", file=sys.stderr)
        return 1
    data = json.loads(run.stdout)
    check_filters(data["filters"])
    check_ar(data["ar"])
    check_aar(data["aar"])
    check_hilbert(data["hilbert"])
    check_welch(data["welch"])
    if failures:
        print(f"FAIL: {len(failures)} check(s): {', '.join(failures)}", file=sys.stderr)
        return 1
    print("all dsp oracle checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
