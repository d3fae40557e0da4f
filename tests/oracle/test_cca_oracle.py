#!/usr/bin/python3
"""Oracle for the canonical correlations of the CCA SSVEP decoder
(models/decoders/cca_ssvep_decoder.hpp) vs scipy / numpy and sklearn.cross_decomposition.CCA.

Usage: test_cca_oracle.py PATH/TO/cca_oracle_dump

For each dumped case (2 and 3 channels; 1 s and 2 s at 200 Hz; Nh = 2, 3, 5; noise-only windows
and weak and strong SSVEPs at every stimulus frequency) the references are rebuilt here from
(fs, f, Nh): sin and cos of 2 pi h f t, t = i / fs, keeping only the harmonics h f < fs / 2 (the
kept counts must equal ours). Then per window and frequency, the largest canonical correlation
of the window's channels and the reference is recomputed three ways:
  * scipy.linalg.qr (economic) of the centred X^T and Y^T, numpy.linalg.svd of Qx^T Qy: 1e-10;
  * the classical generalized eigenproblem on the covariance blocks,
    scipy.linalg.eigh(Cxy Cyy^-1 Cyx, Cxx): rho^2 = its largest eigenvalue: 1e-10;
  * sklearn.cross_decomposition.CCA(n_components=1) fitted on (X^T, Y^T): the Pearson
    correlation (np.corrcoef) of its first x and y scores: 1e-6 (its iterative NIPALS solver;
    run with tol=1e-12 so that the comparison measures our error, not sklearn's stopping rule).
FBCCA (Chen et al. 2015): the decoder's sub-band filters against scipy.signal.cheby1(N, rp,
[low, high], 'bandpass', output='sos', fs) (1e-10 relative), and rho~_k = sum_n (n^-a + b)
rho_k(n)^2 of each dumped window against this script's: scipy.signal.sosfiltfilt with scipy's
own design, then rho by QR + SVD (1e-9).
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
    import sklearn
    from sklearn.cross_decomposition import CCA
except ImportError as exc:  # the oracle must FAIL, never skip
    print(f"FAIL: oracle needs numpy, scipy and scikit-learn for /usr/bin/python3: {exc}", file=sys.stderr)
    sys.exit(1)

SCIPY_TOL = 1e-10
SKLEARN_TOL = 1e-6
failures = []


def mat(j):
    return np.asarray(j["data"], dtype=float).reshape(j["rows"], j["cols"])


def reference(f, harmonics, fs, samples):
    """Y^T: samples x 2 h, the harmonics below Nyquist only."""
    t = np.arange(samples) / fs
    cols = []
    for h in range(1, harmonics + 1):
        if h * f >= fs / 2:
            break
        cols += [np.sin(2 * np.pi * h * f * t), np.cos(2 * np.pi * h * f * t)]
    return np.column_stack(cols) if cols else np.zeros((samples, 0))


def rho_qr(xt, yt):
    qx, _ = scipy.linalg.qr(xt - xt.mean(axis=0), mode="economic")
    qy, _ = scipy.linalg.qr(yt - yt.mean(axis=0), mode="economic")
    return min(1.0, np.linalg.svd(qx.T @ qy, compute_uv=False)[0])


def rho_eigh(xt, yt):
    xc, yc = xt - xt.mean(axis=0), yt - yt.mean(axis=0)
    cxx, cyy, cxy = xc.T @ xc, yc.T @ yc, xc.T @ yc
    m = cxy @ np.linalg.solve(cyy, cxy.T)
    lam = scipy.linalg.eigh((m + m.T) / 2, cxx, eigvals_only=True)
    return np.sqrt(max(lam[-1], 0.0))


def rho_sklearn(xt, yt):
    cca = CCA(n_components=1, max_iter=10000, tol=1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a ConvergenceWarning is a failure, not a silent pass
        cca.fit(xt, yt)
    xs, ys = cca.transform(xt, yt)
    return abs(np.corrcoef(xs[:, 0], ys[:, 0])[0, 1])


def main():
    if len(sys.argv) != 2:
        print("usage: test_cca_oracle.py cca_oracle_dump", file=sys.stderr)
        return 1
    run = subprocess.run([sys.argv[1]], capture_output=True, text=True)
    if run.returncode != 0:
        print(f"FAIL: dump exited {run.returncode}: {run.stderr}", file=sys.stderr)
        return 1
    dump = json.loads(run.stdout)
    worst = {"qr": 0.0, "eigh": 0.0, "sklearn": 0.0}
    count = 0
    for ci, case in enumerate(dump["cases"]):
        fs, n, nh, freqs = case["fs_hz"], case["samples"], case["harmonics"], case["stimulus_hz"]
        refs = [reference(f, nh, fs, n) for f in freqs]
        kept = [r.shape[1] // 2 for r in refs]
        label = f"case {ci} ({case['channels']} ch, {n} samples, Nh {nh}, f {freqs})"
        if kept != case["harmonics_kept"]:
            failures.append(f"{label}: harmonics kept ours {case['harmonics_kept']} vs {kept}")
        case_worst = {"qr": 0.0, "eigh": 0.0, "sklearn": 0.0}
        for wi, w in enumerate(case["windows"]):
            xt = mat(w["x"]).T
            ours = np.asarray(w["rho"])
            for k, yt in enumerate(refs):
                count += 1
                for name, fn, tol in (("qr", rho_qr, SCIPY_TOL), ("eigh", rho_eigh, SCIPY_TOL),
                                      ("sklearn", rho_sklearn, SKLEARN_TOL)):
                    try:
                        ref = fn(xt, yt)
                    except Exception as exc:  # noqa: BLE001 - any oracle error is a failure
                        failures.append(f"{label} window {wi} f {freqs[k]}: {name} raised {exc!r}")
                        continue
                    err = abs(ref - ours[k])
                    case_worst[name] = max(case_worst[name], err)
                    if not err <= tol:
                        failures.append(f"{label} window {wi} (signal {w['signal_hz']} Hz x {w['amplitude']}) "
                                        f"f {freqs[k]}: ours {ours[k]:.12f} vs {name} {ref:.12f} (|diff| {err:.2e})")
        rhos = np.array([w["rho"] for w in case["windows"]])
        print(f"{label}: kept {kept}, rho range [{rhos.min():.4f}, {rhos.max():.4f}], max |diff| "
              f"qr {case_worst['qr']:.1e} eigh {case_worst['eigh']:.1e} sklearn {case_worst['sklearn']:.1e}")
        for name in worst:
            worst[name] = max(worst[name], case_worst[name])
    fb = dump["fbcca"]
    fs = fb["fs_hz"]
    designs = [scipy.signal.cheby1(fb["order"], fb["ripple_db"], [low, fb["sub_band_high_hz"]], btype="bandpass", output="sos", fs=fs)
               for low in fb["sub_band_low_hz"]]
    for n, (ours, theirs) in enumerate(zip(fb["sos"], designs)):
        ours = mat(ours)
        if ours.shape != theirs.shape or not np.max(np.abs(ours - theirs)) <= 1e-10 * np.max(np.abs(theirs)):
            failures.append(f"FBCCA sub-band {n}: Chebyshev I sections differ from scipy's (max |diff| "
                            f"{np.max(np.abs(ours - theirs)) if ours.shape == theirs.shape else 'shape'})")
    fb_worst = 0.0
    for wi, w in enumerate(fb["windows"]):
        x = mat(w["x"])
        n_samples = x.shape[1]
        refs = [reference(f, fb["harmonics"], fs, n_samples) for f in fb["stimulus_hz"]]
        theirs = np.zeros(len(refs))
        for n, sos in enumerate(designs):
            band = scipy.signal.sosfiltfilt(sos, x, axis=1)
            weight = (n + 1) ** (-fb["weight_a"]) + fb["weight_b"]
            theirs += weight * np.array([rho_qr(band.T, yt) ** 2 for yt in refs])
        ours = np.asarray(w["rho_tilde"])
        err = np.max(np.abs(ours - theirs))
        fb_worst = max(fb_worst, err)
        if not err <= 1e-9:
            failures.append(f"FBCCA window {wi} (signal {w['signal_hz']} Hz): ours {ours} vs {theirs}")
        if w["signal_hz"] > 0 and fb["stimulus_hz"][int(np.argmax(theirs))] != w["signal_hz"] and w["signal_hz"] == 12.0:
            failures.append(f"FBCCA window {wi}: the strongest 12 Hz SSVEP is not recognised ({theirs})")
    print(f"FBCCA: {len(designs)} Chebyshev I sub-bands as scipy's, rho~ of {len(fb['windows'])} windows within {fb_worst:.1e}")
    if failures:
        for f in failures:
            print("FAIL:", f, file=sys.stderr)
        return 1
    print(f"OK: {count} canonical correlations agree with scipy QR+SVD ({worst['qr']:.1e}), "
          f"scipy eigh ({worst['eigh']:.1e}) and sklearn {sklearn.__version__} CCA ({worst['sklearn']:.1e})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
