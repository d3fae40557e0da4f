#!/usr/bin/python3
"""Oracle for the xDAWN ERP decoder (models/decoders/xdawn_erp_decoder.hpp), recomputed here.

Usage: test_xdawn_oracle.py PATH/TO/xdawn_oracle_dump

On the dumped epochs (9 channels x 200 samples, one target epoch in four with a jittered
P300-like bump):
  * the spatial filters: P = the mean target epoch, C_P = sklearn empirical_covariance(P.T),
    C_X = empirical_covariance of all training epochs concatenated in time, the generalized
    eigenvectors of scipy.linalg.eigh(C_P, C_X) with the largest eigenvalues, unit norm: ours equal
    them up to each filter's sign (1e-8);
  * the features of the test epochs: the filtered signals' means over blocks of 10 samples
    (ours with our filters against numpy's with scipy's, the sign of each filter matched): 1e-8;
  * the decision values: sklearn StandardScaler then LinearDiscriminantAnalysis(solver='lsqr',
    shrinkage='auto') fitted on this script's training features give the same scores (1e-6) and
    the same decisions (score > 0);
  * the decoder finds the bump: its test AUC is above 0.8.
Exit status 1 on any mismatch, on a missing import (never a skip), or a failing dump.
"""
import json
import subprocess
import sys

try:
    import numpy as np
    import scipy.linalg
    from sklearn.covariance import empirical_covariance
    from sklearn.discriminant_analysis import LinearDiscriminantAnalysis
    from sklearn.metrics import roc_auc_score
    from sklearn.preprocessing import StandardScaler
except ImportError as exc:  # the oracle must FAIL, never skip
    print(f"FAIL: oracle needs numpy, scipy and sklearn for /usr/bin/python3: {exc}", file=sys.stderr)
    sys.exit(1)

failures = []


def mat(j):
    return np.asarray(j["data"], dtype=float).reshape(j["rows"], j["cols"])


def vec(j):
    return np.asarray(j["data"] if isinstance(j, dict) else j, dtype=float)


def block_features(filters, epoch, block):
    f = filters @ epoch
    blocks = f.shape[1] // block
    return f[:, : blocks * block].reshape(f.shape[0], blocks, block).mean(axis=2).ravel()


def main():
    if len(sys.argv) != 2:
        print("usage: test_xdawn_oracle.py xdawn_oracle_dump", file=sys.stderr)
        return 1
    run = subprocess.run([sys.argv[1]], capture_output=True, text=True)
    if run.returncode != 0:
        print(f"FAIL: dump exited {run.returncode}: {run.stderr}", file=sys.stderr)
        return 1
    d = json.loads(run.stdout)
    x_train = np.stack([mat(e) for e in d["x_train"]])
    y_train = np.asarray(d["y_train"])
    x_test = np.stack([mat(e) for e in d["x_test"]])
    y_test = np.asarray(d["y_test"])
    k, block = d["filters"], d["block_samples"]

    evoked = x_train[y_train == 1].mean(axis=0)
    c_p = empirical_covariance(evoked.T)
    c_x = empirical_covariance(np.concatenate(list(x_train), axis=1).T)
    evals, evecs = scipy.linalg.eigh(c_p, c_x)
    order = np.argsort(evals)[::-1]
    theirs = (evecs[:, order] / np.linalg.norm(evecs[:, order], axis=0)).T[:k]
    ours = mat(d["spatial_filters"])
    signs = np.sign(np.sum(ours * theirs, axis=1))
    theirs = theirs * signs[:, None]
    err = np.max(np.abs(ours - theirs))
    if not err <= 1e-8:
        failures.append(f"spatial filters differ by {err:.3g}")

    f_train = np.stack([block_features(theirs, e, block) for e in x_train])
    f_test = np.stack([block_features(theirs, e, block) for e in x_test])
    ours_f = np.stack([vec(f) for f in d["features_test"]])
    err_f = np.max(np.abs(ours_f - f_test))
    if not err_f <= 1e-8:
        failures.append(f"test features differ by {err_f:.3g}")

    scaler = StandardScaler().fit(f_train)
    lda = LinearDiscriminantAnalysis(solver="lsqr", shrinkage="auto").fit(scaler.transform(f_train), y_train)
    scores = lda.decision_function(scaler.transform(f_test))
    ours_s = np.asarray(d["scores_test"])
    err_s = np.max(np.abs(ours_s - scores))
    if not err_s <= 1e-6:
        failures.append(f"decision values differ by {err_s:.3g}")
    if not np.array_equal(ours_s > 0, scores > 0):
        failures.append("decisions differ")
    auc = roc_auc_score(y_test, ours_s)
    if not auc > 0.8:
        failures.append(f"test AUC {auc:.3f} <= 0.8: the decoder does not find the bump")

    for f in failures:
        print("FAIL:", f)
    if failures:
        return 1
    print(f"xdawn oracle: ok (filters {err:.1e}, features {err_f:.1e}, scores {err_s:.1e}; test AUC {auc:.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
