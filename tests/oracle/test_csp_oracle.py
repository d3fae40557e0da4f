#!/usr/bin/python3
"""Oracle for the classical CSP of the MI decoder (models/decoders/csp.hpp) vs mne.decoding.CSP.

Usage: test_csp_oracle.py PATH/TO/csp_oracle_dump

For each dumped case (m = 1, 2, 3 pairs of 6 channels; 1 s and 0.2 s epochs at 200 Hz):
  * the generalized eigenvalues of our kept filters equal those of scipy.linalg.eigh(C0, C0 + C1)
    on numpy covariances X X^T / (n - 1) of the concatenated epochs (1e-9; mne's
    'concat' + 'empirical' estimate is exactly this, not centred);
  * mne.decoding.CSP(n_components=6, reg=None, log=True, transform_into='average_power',
    cov_est='concat') is fitted on the same training epochs (label 0 = our class a = mne's
    covs[0]). Conventions differ in ORDER (mne sorts by |lambda - 0.5|, we keep the m largest
    then the m smallest lambda) and in the SIGN and SCALE of each filter (eigh normalisation;
    a sign flip does not change log(mean(z^2)), a scale c adds log(c^2)). So each of our 2m
    components is paired with the mne component whose lambda = w C0 w / w (C0 + C1) w is closest
    to ours (one-to-one), and per component over train + test epochs we require
    Pearson correlation >= 0.999 (the issue's criterion) and, stronger, that the difference of
    the two features is a constant (SD of the difference <= 1e-6).
Exit status 1 on any mismatch, on a missing import (never a skip), or a failing dump.
"""
import json
import subprocess
import sys

try:
    import numpy as np
    import scipy.linalg
    import mne
    from mne.decoding import CSP
except ImportError as exc:  # the oracle must FAIL, never skip
    print(f"FAIL: oracle needs numpy, scipy and mne for /usr/bin/python3: {exc}", file=sys.stderr)
    sys.exit(1)

mne.set_log_level("ERROR")
failures = []


def mat(j):
    return np.asarray(j["data"], dtype=float).reshape(j["rows"], j["cols"])


def epochs(js):
    return np.stack([mat(e) for e in js])


def concat_cov(x):
    c = np.transpose(x, [1, 0, 2]).reshape(x.shape[1], -1)
    return c @ c.T / (c.shape[1] - 1)


def main():
    if len(sys.argv) != 2:
        print("usage: test_csp_oracle.py csp_oracle_dump", file=sys.stderr)
        return 1
    run = subprocess.run([sys.argv[1]], capture_output=True, text=True)
    if run.returncode != 0:
        print(f"FAIL: dump exited {run.returncode}: {run.stderr}", file=sys.stderr)
        return 1
    dump = json.loads(run.stdout)
    for case in dump["cases"]:
        m = case["pairs"]
        x_train, x_test = epochs(case["x_train"]), epochs(case["x_test"])
        y_train = np.asarray(case["y_train"])
        ours_lambda = np.asarray(case["eigenvalues"])
        ours_f = np.vstack([np.asarray(case["features_train"]), np.asarray(case["features_test"])])

        c0, c1 = concat_cov(x_train[y_train == 0]), concat_cov(x_train[y_train == 1])
        ref_lambda = scipy.linalg.eigh(c0, c0 + c1, eigvals_only=True)  # ascending
        expect = np.concatenate([ref_lambda[::-1][:m], ref_lambda[:m]])
        err = np.max(np.abs(expect - ours_lambda))
        print(f"case m={m}: eigenvalues ours {np.round(ours_lambda, 6)} max |diff| vs scipy {err:.2e}")
        if err > 1e-9:
            failures.append(f"m={m}: eigenvalues differ by {err}")

        csp = CSP(n_components=6, reg=None, log=True, transform_into="average_power", cov_est="concat")
        csp.fit(x_train, y_train)
        mne_f = np.vstack([csp.transform(x_train), csp.transform(x_test)])
        mne_lambda = np.array([(w @ c0 @ w) / (w @ (c0 + c1) @ w) for w in csp.filters_])
        used = set()
        for k in range(2 * m):
            order = np.argsort(np.abs(mne_lambda - ours_lambda[k]))
            j = next(i for i in order if i not in used)
            used.add(j)
            r = np.corrcoef(ours_f[:, k], mne_f[:, j])[0, 1]
            sd = np.std(ours_f[:, k] - mne_f[:, j])
            print(f"  ours[{k}] lambda {ours_lambda[k]:.6f} <-> mne[{j}] lambda {mne_lambda[j]:.6f}: "
                  f"corr {r:.9f}, SD(diff) {sd:.2e}")
            if abs(mne_lambda[j] - ours_lambda[k]) > 1e-6:
                failures.append(f"m={m} component {k}: no mne component with lambda {ours_lambda[k]}")
            if not r >= 0.999:
                failures.append(f"m={m} component {k}: correlation {r} < 0.999")
            if not sd <= 1e-6:
                failures.append(f"m={m} component {k}: features differ by more than a constant (SD {sd})")
    if failures:
        for f in failures:
            print("FAIL:", f, file=sys.stderr)
        return 1
    print("OK: classical CSP agrees with mne.decoding.CSP", mne.__version__)
    return 0


if __name__ == "__main__":
    sys.exit(main())
