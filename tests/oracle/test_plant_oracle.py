#!/usr/bin/python3
"""Oracle for bcisim_plant: recompute the dump of plant_oracle_dump with numpy/scipy.

Usage: test_plant_oracle.py PATH/TO/plant_oracle_dump

Checks (independent implementations on the Python side):
  * G2(s) of eq. (18) and the open loop G1 G2 (eq. 17, lambda 0.5, dT 1 s) from Table I;
  * closed-loop poles of 1 + K G1 G2 at several K against numpy.roots;
  * the stability margin K* (lambda 0.1, 0.5, 1) against an exact s = j*omega crossing computed
    with numpy.polynomial, and against bisection on numpy.roots;
  * the linear closed-loop unit-step response at K = 1 against scipy.signal.step;
  * the CVODE motor (voltage/load profile with jumps) against scipy.integrate.solve_ivp (Radau).
Exit status 1 on any mismatch, on a missing import (never a skip), or a failing dump.
"""
import json
import subprocess
import sys

try:
    import numpy as np
    import scipy.integrate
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


def rel_err(a, b, floor):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return np.max(np.abs(a - b) / np.maximum(np.abs(b), floor))


def match_roots(mine, ref):
    """Greedy nearest matching of two root sets; returns the worst relative distance."""
    mine = [complex(r[0], r[1]) for r in mine]
    ref = list(ref)
    if len(mine) != len(ref):
        return np.inf
    worst = 0.0
    remaining = list(range(len(ref)))
    for z in mine:
        j = min(remaining, key=lambda k: abs(z - ref[k]))
        remaining.remove(j)
        worst = max(worst, abs(z - ref[j]) / max(abs(ref[j]), 1e-3))
    return worst


def exact_margin(num, den):
    """Smallest K > 0 with a closed-loop root on the imaginary axis (descending coefficients)."""
    P = np.polynomial.Polynomial
    n = P(num[::-1])
    d = P(den[::-1])

    def split(p):
        re = np.zeros(len(p.coef))
        im = np.zeros(len(p.coef))
        for k, c in enumerate(p.coef):
            (re if k % 2 == 0 else im)[k] = c * (1 if k % 4 in (0, 1) else -1)
        return P(re), P(im)

    dr, di = split(d)
    nr, ni = split(n)
    best = np.inf
    for w in (dr * ni - di * nr).roots():
        if abs(w.imag) > 1e-9 * max(1.0, abs(w.real)) or w.real <= 0:
            continue
        k = -dr(w.real) / nr(w.real)
        if 0 < k < best:
            best = k
    return best


def bisection_margin(num, den, k_max=100.0, tol=1e-11):
    def stable(k):
        return np.max(np.roots(np.polyadd(den, k * np.asarray(num))).real) < 0

    lo, hi = 1e-6, k_max
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return 0.5 * (lo + hi)


def motor_rhs(p, voltage, load):
    def f(_t, y):
        i, w, _th = y
        return [(voltage - p["armature_resistance"] * i - p["back_emf_constant"] * w)
                / p["armature_inductance"],
                (p["torque_constant"] * i - p["viscous_friction"] * w - load) / p["rotor_inertia"],
                w]

    def jac(_t, _y):
        return [[-p["armature_resistance"] / p["armature_inductance"],
                 -p["back_emf_constant"] / p["armature_inductance"], 0.0],
                [p["torque_constant"] / p["rotor_inertia"],
                 -p["viscous_friction"] / p["rotor_inertia"], 0.0],
                [0.0, 1.0, 0.0]]

    return f, jac


def main():
    if len(sys.argv) != 2:
        print("usage: test_plant_oracle.py PLANT_ORACLE_DUMP", file=sys.stderr)
        return 1
    proc = subprocess.run([sys.argv[1]], capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        print(f"FAIL: dump exited {proc.returncode}: {proc.stderr}", file=sys.stderr)
        return 1
    d = json.loads(proc.stdout)
    p = d["params"]

    # --- G2 (eq. 18) and G1 G2 ------------------------------------------------------------
    KT, KE, R, L, J, B = (p[k] for k in ("torque_constant", "back_emf_constant",
                                          "armature_resistance", "armature_inductance",
                                          "rotor_inertia", "viscous_friction"))
    g2_den = [L * J, L * B + R * J, KT * KE + R * B, 0.0]
    check("g2 numerator", rel_err(d["g2"]["num"], [KT], 1e-300) < 1e-14)
    check("g2 denominator", rel_err(d["g2"]["den"][:3], g2_den[:3], 1e-300) < 1e-14
          and d["g2"]["den"][3] == 0.0, str(d["g2"]["den"]))
    lam, dT = d["open_loop"]["lambda"], d["open_loop"]["delta_t"]
    ol_num = np.polymul([dT, dT * lam], [KT])
    ol_den = np.polymul([1.0, lam + 1.0 / (2.0 * dT)], g2_den)
    check("open loop numerator", rel_err(d["open_loop"]["num"], ol_num, 1e-300) < 1e-14)
    nz = np.asarray(ol_den) != 0
    check("open loop denominator",
          len(d["open_loop"]["den"]) == len(ol_den)
          and rel_err(np.asarray(d["open_loop"]["den"])[nz], ol_den[nz], 1e-300) < 1e-14)

    # --- closed-loop poles: roots are well conditioned here (distinct), 1e-9 relative ------
    for entry in d["closed_loop_poles"]:
        ref = np.roots(np.polyadd(ol_den, entry["gain"] * ol_num))
        err = match_roots(entry["poles"], ref)
        check(f"closed-loop poles K={entry['gain']}", err < 1e-9, f"(worst rel {err:.2e})")

    # --- margins -----------------------------------------------------------------------------
    for m in d["margins"]:
        num = np.polymul([dT, dT * m["lambda"]], [KT])
        den = np.polymul([1.0, m["lambda"] + 1.0 / (2.0 * dT)], g2_den)
        exact = exact_margin(num, den)
        bis = bisection_margin(num, den)
        # bcisim bisects to 1e-10 absolute in K, so 1e-8 relative is a safe bound (tighter than
        # the 1e-6 the design asks for, to catch a drifted bisection tolerance).
        check(f"margin lambda={m['lambda']}",
              m["ok"] and abs(m["gain"] - exact) <= 1e-8 * exact
              and abs(m["gain"] - bis) <= 1e-8 * exact,
              f"(bcisim {m['gain']:.9f}, exact {exact:.9f}, numpy bisection {bis:.9f})")

    # --- linear closed-loop step response at K = 1 -------------------------------------------
    # scipy.signal.step realises the transfer function itself (tf2ss) and propagates with its
    # own matrix exponential over the 0.5 s sample grid; bcisim uses 1 ms steps. Both are exact
    # up to rounding, so 1e-6 of the response scale (the unit step) is a loose bound; relative
    # to the sample itself would be meaningless at t = 0 where y = 0.
    st = d["step"]
    k = st["gain"]
    cl_num = k * np.asarray(ol_num)
    cl_den = np.polyadd(ol_den, cl_num)
    t = np.asarray(st["times"])
    _, y_ref = scipy.signal.step(scipy.signal.lti(cl_num, cl_den), T=t)
    err = np.max(np.abs(np.asarray(st["output"]) - y_ref)) / max(1.0, np.max(np.abs(y_ref)))
    check("step response K=1 lambda=0.5 vs scipy.signal.step", st["ok"] and err < 1e-6,
          f"(worst {err:.2e} of the step)")

    # --- CVODE motor vs solve_ivp (Radau) -----------------------------------------------------
    mo = d["motor"]
    times = np.asarray(mo["times"])
    y0 = [0.0, 0.0, 0.0]
    ref = {"current": [], "speed": [], "angle": []}
    for t0, t1, volt, load in mo["profile"]:
        f, jac = motor_rhs(p, volt, load)
        sel = times[(times > t0 + 1e-12) & (times <= t1 + 1e-12)]
        # Always integrate to the segment end t1 (the next segment starts there).
        ends_on_sample = sel.size > 0 and abs(sel[-1] - t1) <= 1e-12
        pts = sel if ends_on_sample else np.append(sel, t1)
        sol = scipy.integrate.solve_ivp(f, (t0, pts[-1]), y0, method="Radau", jac=jac,
                                        t_eval=pts, rtol=1e-12, atol=1e-14)
        if not sol.success:
            check("solve_ivp", False, sol.message)
            break
        for idx, name in enumerate(("current", "speed", "angle")):
            ref[name].extend(sol.y[idx][:sel.size])
        y0 = list(sol.y[:, -1])
    for name in ("current", "speed", "angle"):
        mine = np.asarray(mo[name])
        r = np.asarray(ref[name])
        if mine.shape != r.shape:
            check(f"motor {name}", False, "shape mismatch")
            continue
        # 1e-6 relative; floor 1e-6 of the signal's range for samples that pass near zero
        # (speed and current change sign after the -2 V jump), where relative error is undefined.
        scale = np.max(np.abs(r))
        err = np.max(np.abs(mine - r) / np.maximum(np.abs(r), 1e-3 * scale))
        check(f"motor {name} vs solve_ivp Radau", mo["ok"] and err < 1e-6, f"(worst rel {err:.2e})")

    if failures:
        print(f"{len(failures)} oracle check(s) failed: {failures}", file=sys.stderr)
        return 1
    print("all plant oracle checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
