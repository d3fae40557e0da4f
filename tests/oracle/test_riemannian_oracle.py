#!/usr/bin/python3
"""Oracle for the Riemannian geometry of covariance matrices (models/ml/spd_geometry.hpp) and the
Riemannian MI decoders (models/decoders/riemannian_decoder.hpp: MDM, tangent space + logistic
regression), recomputed independently here with scipy.linalg, numpy and sklearn.

Usage: test_riemannian_oracle.py PATH/TO/riemannian_oracle_dump

Checks, on the dumped epochs (6 channels x 200 samples, three classes):
  * covariances: 'cov' = numpy.cov, 'scm' = sklearn empirical_covariance, 'lwf' = sklearn
    ledoit_wolf of the samples (1e-12 relative);
  * sqrtm, invsqrtm, logm against scipy.linalg.sqrtm / inv / logm, and exp(log C) = C (1e-9
    relative);
  * the affine-invariant distance against sqrt(sum log^2 eigvalsh(B, A)) (1e-9 relative);
  * the Riemannian mean against the same fixed-point iteration written here with scipy's logm,
    sqrtm and expm (1e-9 relative), and that it is a stationary point: the mean of
    logm(M^-1/2 C_i M^-1/2) is below 1e-7 in norm;
  * the tangent vectors against the upper triangle of logm(M^-1/2 C M^-1/2), off-diagonals x
    sqrt(2) (1e-9 absolute), and |t| = delta(M, C) (1e-9);
  * MDM: the class means against this script's means, the labels of every test epoch identical;
  * logistic regression: sklearn LogisticRegression(solver='liblinear', C=1, tol=1e-10) on the
    same features; decision values within 1e-4 (the two solvers' tolerances), labels identical;
  * tangent space + LR: the test epochs' features and labels against sklearn's on this script's
    tangent space (labels identical).
Exit status 1 on any mismatch, on a missing import (never a skip), or a failing dump.
"""
import json
import subprocess
import sys

try:
    import numpy as np
    import scipy.linalg
    from sklearn.covariance import empirical_covariance, ledoit_wolf
    from sklearn.linear_model import LogisticRegression
except ImportError as exc:  # the oracle must FAIL, never skip
    print(f"FAIL: oracle needs numpy, scipy and sklearn for /usr/bin/python3: {exc}", file=sys.stderr)
    sys.exit(1)

failures = []


def mat(j):
    return np.asarray(j["data"], dtype=float).reshape(j["rows"], j["cols"])


def vec(j):
    return np.asarray(j["data"] if isinstance(j, dict) else j, dtype=float)


def close(what, ours, theirs, rel=None, abs_tol=None):
    ours, theirs = np.asarray(ours, dtype=float), np.asarray(theirs, dtype=float)
    if ours.shape != theirs.shape:
        failures.append(f"{what}: shape {ours.shape} vs {theirs.shape}")
        return
    err = np.max(np.abs(ours - theirs)) if ours.size else 0.0
    scale = np.max(np.abs(theirs)) if theirs.size else 0.0
    bound = (abs_tol if abs_tol is not None else 0.0) + (rel * scale if rel is not None else 0.0)
    if not err <= bound:
        failures.append(f"{what}: max |difference| {err:.3g} > {bound:.3g}")
    return err


def real_logm(c):
    m = scipy.linalg.logm(c)
    return np.real(m)


def real_sqrtm(c):
    return np.real(scipy.linalg.sqrtm(c))


def riemann_mean(covs, tol=1e-8, maxiter=50):
    """The fixed-point iteration with pyRiemann's step rule, with scipy's matrix functions."""
    m = np.mean(covs, axis=0)
    nu, tau = 1.0, np.finfo(np.float64).max
    for _ in range(maxiter):
        half = real_sqrtm(m)
        inv_half = np.linalg.inv(half)
        j = np.mean([real_logm(inv_half @ c @ inv_half) for c in covs], axis=0)
        m = half @ scipy.linalg.expm(nu * j) @ half
        m = 0.5 * (m + m.T)
        crit = np.linalg.norm(j, "fro")
        h = nu * crit
        if h < tau:
            nu, tau = 0.95 * nu, h
        else:
            nu *= 0.5
        if crit <= tol or nu <= tol:
            break
    return m


def tangent(c, ref):
    inv_half = np.linalg.inv(real_sqrtm(ref))
    s = real_logm(inv_half @ c @ inv_half)
    d = s.shape[0]
    coef = np.sqrt(2) * np.triu(np.ones((d, d)), 1) + np.eye(d)
    iu = np.triu_indices(d)
    return (s * coef)[iu]


def distance(a, b):
    return np.sqrt(np.sum(np.log(scipy.linalg.eigvalsh(b, a)) ** 2))


def main():
    if len(sys.argv) != 2:
        print("usage: test_riemannian_oracle.py riemannian_oracle_dump", file=sys.stderr)
        return 1
    run = subprocess.run([sys.argv[1]], capture_output=True, text=True)
    if run.returncode != 0:
        print(f"FAIL: dump exited {run.returncode}: {run.stderr}", file=sys.stderr)
        return 1
    d = json.loads(run.stdout)

    x = mat(d["epoch"])
    expected_cov = {"cov": np.cov(x), "scm": empirical_covariance(x.T), "lwf": ledoit_wolf(x.T)[0]}
    for f in d["functions"]:
        c = mat(f["covariance"])
        name = f["estimator"]
        close(f"covariance {name}", c, expected_cov[name], rel=1e-12)
        close(f"sqrtm {name}", mat(f["sqrtm"]), real_sqrtm(c), rel=1e-9)
        close(f"invsqrtm {name}", mat(f["invsqrtm"]), np.linalg.inv(real_sqrtm(c)), rel=1e-9)
        close(f"logm {name}", mat(f["logm"]), real_logm(c), rel=1e-9)
        close(f"expm(logm) {name}", mat(f["expm_of_logm"]), c, rel=1e-9)

    covs = np.stack([mat(c) for c in d["covariances"]])
    for i, dist in enumerate(d["distances_i_i_plus_10"]):
        close(f"distance {i}", dist, distance(covs[i], covs[i + 10]), rel=1e-9)
    ours_mean = mat(d["mean"]["matrix"])
    theirs_mean = riemann_mean(covs)
    close("Riemannian mean", ours_mean, theirs_mean, rel=1e-9)
    if not d["mean"]["converged"]:
        failures.append(f"mean did not converge in {d['mean']['iterations']} iterations")
    inv_half = np.linalg.inv(real_sqrtm(ours_mean))
    grad = np.mean([real_logm(inv_half @ c @ inv_half) for c in covs], axis=0)
    if not np.linalg.norm(grad) < 1e-7:
        failures.append(f"mean is not stationary: |mean log| = {np.linalg.norm(grad):.3g}")
    ts_ours = mat(d["tangent_space"])
    ts_theirs = np.stack([tangent(c, theirs_mean) for c in covs])
    close("tangent vectors", ts_ours, ts_theirs, abs_tol=1e-9)
    norms = np.linalg.norm(ts_ours, axis=1)
    close("|tangent vector| = distance to the mean", norms, [distance(ours_mean, c) for c in covs], abs_tol=1e-9)

    x_train = np.stack([mat(e) for e in d["x_train"]])
    y_train = np.asarray(d["y_train"])
    x_test = np.stack([mat(e) for e in d["x_test"]])
    classes = np.unique(y_train)
    train_covs = np.stack([empirical_covariance(e.T) for e in x_train])
    test_covs = np.stack([empirical_covariance(e.T) for e in x_test])
    means = [riemann_mean(train_covs[y_train == k]) for k in classes]
    for k, m in enumerate(d["mdm"]["class_means"]):
        close(f"MDM class mean {k}", mat(m), means[k], rel=1e-9)
    mdm_theirs = [int(classes[np.argmin([distance(m, c) for m in means])]) for c in test_covs]
    if mdm_theirs != d["mdm"]["labels"]:
        failures.append(f"MDM labels differ: {d['mdm']['labels']} vs {mdm_theirs}")

    for case in d["logistic_regression"]:
        xx, yy = mat(case["x"]), np.asarray(case["y"])
        model = LogisticRegression(solver="liblinear", C=1.0, tol=1e-10, max_iter=10000).fit(xx, yy)
        theirs = model.decision_function(xx)
        theirs = theirs.reshape(len(yy), -1)
        close(f"logistic regression decision values ({case['classes']} classes)", mat(case["decision"]), theirs, abs_tol=1e-4)
        ours_labels = np.asarray(mat(case["decision"]))
        ours_pred = (ours_labels[:, 0] > 0).astype(int) if ours_labels.shape[1] == 1 else np.argmax(ours_labels, axis=1)
        if not np.array_equal(classes[: case["classes"]][ours_pred], model.predict(xx)):
            failures.append(f"logistic regression labels differ ({case['classes']} classes)")

    reference = riemann_mean(train_covs)
    close("TS + LR reference", mat(d["tangent_space_lr"]["reference"]), reference, rel=1e-9)
    f_train = np.stack([tangent(c, reference) for c in train_covs])
    f_test = np.stack([tangent(c, reference) for c in test_covs])
    close("TS + LR test features", np.stack([vec(f) for f in d["tangent_space_lr"]["test_features"]]), f_test, abs_tol=1e-9)
    model = LogisticRegression(solver="liblinear", C=1.0, tol=1e-10, max_iter=10000).fit(f_train, y_train)
    ts_theirs = [int(v) for v in model.predict(f_test)]
    if ts_theirs != d["tangent_space_lr"]["labels"]:
        failures.append(f"TS + LR labels differ: {d['tangent_space_lr']['labels']} vs {ts_theirs}")
    y_test = np.asarray(d["y_test"])
    accuracy = {"MDM": np.mean(np.asarray(d["mdm"]["labels"]) == y_test), "TS + LR": np.mean(np.asarray(d["tangent_space_lr"]["labels"]) == y_test)}

    for f in failures:
        print("FAIL:", f)
    if failures:
        return 1
    print(f"riemannian oracle: ok (mean in {d['mean']['iterations']} iterations; test accuracy of 3 classes: "
          + ", ".join(f"{k} {100 * v:.1f} %" for k, v in accuracy.items()) + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main())
