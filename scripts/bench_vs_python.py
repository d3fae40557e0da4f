#!/usr/bin/python3
"""The Python half of bcisim's side-by-side benchmark (issue 16, "Side by side with what a user
would use instead"): the same four pieces of work as tests/bench/bench_vs_python.cpp, written the
way a BCI researcher would write them with numpy, scipy, scikit-learn and MNE-Python. Run it with
Debian's /usr/bin/python3 (which has those packages); scripts/bench_vs_python runs both halves
and prints the ratios.

What is timed (wall clock, time.perf_counter; every piece is repeated --repeats times and the
BEST repeat is reported, as the driver reports the best of the C++ repetitions):

 1. EEG generation, channel-samples per second: 60 s of the nine electrodes of
    scenarios/rakshit2020_proposed.yaml (Fz C3 C4 Cz P3 P4 Pz O1 O2, MNE's standard_1020
    positions) at 200 Hz from 36 current dipoles - bcisim's 36 source time courses: 12 1/f
    background, 2 alpha, 8 mu, 8 beta (the eight motor foci), SSVEP, P300, ErrP, blink and 2
    chewing EMG - in a discrete source space (mne.setup_volume_source_space(pos=...)), fixed
    orientation, inside mne.make_sphere_model's sphere fitted to the montage; the time courses
    made with numpy / scipy.signal (the same source kinds and schedule as bcisim's: gaze at 7 Hz,
    chewing, right-hand imagery with ERD, a P300 or ErrP every second, a triple blink every 3 s,
    spontaneous blinks), projected by mne.simulation.simulate_raw, sensor noise by
    mne.simulation.add_noise (coloured by an IIR filter), 50 Hz line interference per electrode
    and the 0.3 s first-order amplifier high-pass. The forward model (make_forward_solution) is
    computed once outside the timing, as bcisim builds its gain matrix outside the timing. Three
    ways: one simulate_raw call for the 60 s (Python's best case; bcisim generates in 0.1 s
    blocks), the same in 0.1 s chunks (the loop's hop), and - what a researcher optimising the
    loop would write instead of calling MNE per chunk - the same sources through the same lead
    field by one numpy product per 0.1 s chunk, the sensor noise coloured by scipy's lfilter.
 2. The DC motor of eq. (18), Table I, over 10 s of eq. (11)'s voltage law held per 10 ms tick
    (V = s v0 exp(-lambda t), v0 = 4 V, lambda = 0.5 /s, V = 0 once the envelope is below
    epsilon = 0.1 V, s reversed at 2, 4 and 6 s), integrated piecewise per tick by
    scipy.integrate.solve_ivp (LSODA, BDF) with the scenario's plant tolerances (rtol 1e-8, atol
    1e-10 on i, omega, theta; 1e-12 on the energy ledger) and the analytic Jacobian, on the same
    7 states as plant::DcMotor (i, omega, theta and its four energy integrals), in simulated
    seconds per second. The final rotor angle is also computed exactly (matrix exponential per
    tick) to check both integrators.
 3. One decoder decision on one 1 s, nine-channel window at 200 Hz, preprocessing included (CAR,
    the decoder's channels, its 6th-order elliptic band-pass by scipy.signal.sosfilt from rest):
    the MI reference CSP + LDA (8-24 Hz, C3 C4 Cz P3 P4 Pz; stage 1 "MI present" on the features
    of two mne.decoding.CSP (2 pairs each), StandardScaler, LDA; stage 2 left/right, as bcisim's
    two-stage MiDecoder) and the P300 reference (0.1-10 Hz, Fz Cz Pz, 50 ms block means,
    StandardScaler, LDA with Ledoit-Wolf shrinkage), in decisions per second. Calibrated once on
    synthetic epochs of the same recipe as the C++ half.
 4. One closed-loop movement of Rakshit 2020's proposed scheme, written once with the pieces
    above: the EEG of each 0.1 s hop made by simulate_raw + add_noise on that hop's source time
    courses (filter states carried over), each decoder family's streaming CAR + elliptic chain,
    one decision per hop by the decoder the BCI listens to (SSVEP by CCA (numpy QR/SVD, 3
    harmonics) + shrinkage LDA while selecting, MI by CSP + LDA for the direction, the P300 by the
    waveform + shrinkage LDA while moving), eq. (11) per 10 ms control tick and the motor by
    solve_ivp (LSODA) per tick. The arm is the motor alone (link angle = rotor angle / 160, no
    load), as bcisim's `arm.kind=none`. In simulated seconds per wall-clock second. Once more
    with the numpy EEG of piece 1's third way. The decoders are calibrated first, untimed, on a
    calibration session of the same simulated brain.

Everything here is single-threaded when OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=MKL_NUM_THREADS=1
(the driver sets them). Units: uV for EEG, SI elsewhere.

Usage: bench_vs_python.py [--repeats N] [--json FILE] [--pieces 1,2,3,4]
       bench_vs_python.py --merge CPP_JSON PY_JSON   (the driver's combined table)
"""
import argparse
import json
import math
import os
import platform
import sys
import time
import warnings

FS = 200  # Hz, scenarios/rakshit2020_calibration.yaml
CHANNELS = ["Fz", "C3", "C4", "Cz", "P3", "P4", "Pz", "O1", "O2"]
EEG_SECONDS = 60.0
MOTOR_SECONDS = 10.0
TICK_S = 0.01          # control period, s
HOP = 20               # samples per 0.1 s hop
WINDOW = 200           # samples per 1 s window

# Table I (models/plant/dc_motor_params.hpp) and the scenario's plant.solver and controller.
KT, KE, RA, LA, JM, BM = 0.06, 0.06, 1.2, 0.020, 6.2e-4, 1e-4
RTOL, ATOL, ATOL_ENERGY = 1e-8, 1e-10, 1e-12
V0, LAMBDA, EPSILON = 4.0, 0.5, 0.1
GEAR = 160.0


def import_stack():
    global np, ss, solve_ivp, expm, mne, CSP, LDA, StandardScaler
    import numpy as np
    import scipy.signal as ss
    from scipy.integrate import solve_ivp
    from scipy.linalg import expm
    import mne
    from mne.decoding import CSP
    from sklearn.discriminant_analysis import LinearDiscriminantAnalysis as LDA
    from sklearn.preprocessing import StandardScaler
    mne.set_log_level("ERROR")
    warnings.filterwarnings("ignore", category=RuntimeWarning)


def best_of(repeats, fn):
    """Runs fn() `repeats` times; returns (best wall-clock seconds, the last result)."""
    best, out = math.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


# ---- 1. The simulated head and brain -------------------------------------------------------------

class Head:
    """Set-up, untimed: the montage, the sphere, 36 dipoles and their fixed-orientation lead field."""

    def __init__(self, seed=2020):
        montage = mne.channels.make_standard_montage("standard_1020")
        self.info = mne.create_info(CHANNELS, float(FS), "eeg")
        self.info.set_montage(montage)
        full = mne.create_info(montage.ch_names, float(FS), "eeg")
        full.set_montage(montage)
        where = {c["ch_name"]: c["loc"][:3].copy() for c in full["chs"]}  # head coordinates, m
        radius, r0, _ = mne.bem.fit_sphere_to_headshape(full, dig_kinds=("eeg",), units="m")
        self.sphere = mne.make_sphere_model(r0=r0, head_radius=radius, info=self.info)
        inner = radius * 0.90  # the brain layer of the default four-layer sphere
        rng = np.random.default_rng(seed)

        def under(name, ecc):  # a radial dipole under an electrode, ecc in head radii
            u = where[name] - r0
            u /= np.linalg.norm(u)
            return r0 + ecc * radius * u, u

        rr, nn, kinds = [], [], []

        def add(kind, pos, ori):
            rr.append(pos)
            nn.append(ori)
            kinds.append(kind)

        for _ in range(12):  # 1/f background: random places and eccentricities 0.55-0.8
            u = rng.normal(size=3)
            u[2] = abs(u[2]) + 0.2
            u /= np.linalg.norm(u)
            add("bg", r0 + rng.uniform(0.55, 0.8) * radius * u, u)
        for e in ("O1", "O2"):
            add("alpha", *under(e, 0.7))
        foci = ("C3", "FC3", "CP3", "C5", "C4", "FC4", "CP4", "C6")  # hemisphere x (hand, ...)
        for e in foci:
            add("mu", *under(e, 0.72))
        for e in foci:
            add("beta", *under(e, 0.66))
        add("ssvep", *under("Oz", 0.7))
        add("p300", *under("Pz", 0.6))
        add("errp", *under("FCz", 0.6))
        add("blink", *under("Fpz", 0.85))
        for e in ("T7", "T8"):
            add("emg", *under(e, 0.85))
        rr, nn = np.array(rr), np.array(nn)
        assert np.all(np.linalg.norm(rr - r0, axis=1) < inner)
        self.kinds = kinds
        t0 = time.perf_counter()
        src = mne.setup_volume_source_space(pos=dict(rr=rr, nn=nn))
        fwd = mne.make_forward_solution(self.info, trans=None, src=src, bem=self.sphere, meg=False, eeg=True)
        self.fwd = mne.convert_forward_solution(fwd, force_fixed=True, surf_ori=True, use_cps=False)
        self.forward_s = time.perf_counter() - t0
        gain = self.fwd["sol"]["data"]  # V per A m, channels x sources
        assert gain.shape == (len(CHANNELS), 36), gain.shape
        self.vertno = [self.fwd["src"][0]["vertno"]]
        # A source's time course is in uV at its strongest electrode (bcisim's convention).
        self.am_per_uv = 1e-6 / np.abs(gain).max(axis=0)
        self.gain_uv = gain * self.am_per_uv[None, :] * 1e6  # uV at the electrodes per uV of source
        self.rows = {k: [i for i, x in enumerate(kinds) if x == k] for k in dict.fromkeys(kinds)}
        self.noise_cov = mne.make_ad_hoc_cov(self.info, std=dict(eeg=1e-6))  # 1 uV sensor noise


def unit_sd_gain(b, a, n=40000, seed=7):
    y = ss.lfilter(b, a, np.random.default_rng(seed).normal(size=n))
    return 1.0 / np.std(y[n // 4:])


class Brain:
    """The simulated person's EEG, generated in chunks; all filter states are carried over."""

    # Amplitudes, uV at the source's strongest electrode.
    AMP = dict(bg=8.0, alpha=10.0, mu=6.0, beta=3.0, ssvep=(6.0, 3.0, 1.5), p300=10.0, errp=6.0,
               blink=100.0, emg=10.0, line=2.0)

    NOISE_IIR = [0.2, -0.2, 0.04]  # add_noise's IIR (denominator) colouring the sensor noise

    def __init__(self, head, seed=1, lean=False):
        """lean: project the sources with the same lead field by one numpy product and colour the
        sensor noise by scipy.signal.lfilter (state carried over), instead of calling
        simulate_raw and add_noise per chunk - what a researcher optimising the loop would write."""
        self.h = head
        self.lean = lean
        self.noise_zi = np.zeros((len(CHANNELS), len(Brain.NOISE_IIR) - 1))
        self.rng = np.random.default_rng(seed)
        self.n = 0  # next sample
        self.fs = float(FS)
        # 1/f: Kellet's three-pole pink-noise filter; rhythms: second-order resonators.
        self.pink = ([0.049922035, -0.095993537, 0.050612699, -0.004408786], [1.0, -2.494956002, 2.017265875, -0.522189400])
        self.pink_g = unit_sd_gain(*self.pink)
        self.res = {}
        for kind, f0, q in (("alpha", 10.0, 4.0), ("mu", 11.0, 4.0), ("beta", 21.0, 3.0)):
            b, a = ss.iirpeak(f0, q, fs=self.fs)
            self.res[kind] = (b, a, unit_sd_gain(b, a))
        self.emg_ba = ss.butter(2, [20.0, 90.0], btype="bandpass", fs=self.fs)
        self.emg_g = unit_sd_gain(*self.emg_ba)
        self.zi = {k: np.zeros((len(head.rows[k]), 3 if k == "bg" else (4 if k == "emg" else 2)))
                   for k in ("bg", "alpha", "mu", "beta", "emg")}
        self.env = {"mu": np.ones(8), "beta": np.ones(8), "ssvep": 0.0}
        self.mi = None          # "left" / "right"
        self.gaze_hz = None
        self.chewing = False
        self.blinks_on = True
        self.ssvep_phase = self.rng.uniform(0, 2 * np.pi, 3)
        self.transients = []    # (start sample, kind, amplitude uV, latency s)
        self.line_amp = Brain.AMP["line"] * self.rng.uniform(0.5, 1.5, len(CHANNELS))
        self.line_phase = self.rng.uniform(0, 2 * np.pi, len(CHANNELS))
        tau = 0.3  # amplifier input coupling, s: bilinear first-order high-pass
        c = 2 * tau * self.fs
        self.hp = ([c / (c + 1), -c / (c + 1)], [1.0, (1 - c) / (c + 1)])
        self.hp_zi = np.zeros((len(CHANNELS), 1))
        self.tc = 0.5  # ERD / ERS and SSVEP build-up time constant, s

    # --- the person's state (takes effect at the next chunk)
    def emit_erp(self, kind, at_s=None, amplitude=None, latency=None):
        start = self.n if at_s is None else int(round(at_s * self.fs))
        amp = Brain.AMP[kind] if amplitude is None else amplitude
        lat = (0.3 if kind == "p300" else 0.25) + 0.03 * self.rng.normal() if latency is None else latency
        self.transients.append((start, kind, amp, lat))

    def blink(self, at_s, amplitude=None):
        self.transients.append((int(round(at_s * self.fs)), "blink", Brain.AMP["blink"] if amplitude is None else amplitude, 0.1))

    def triple_blink(self, at_s, spacing_s):
        for k in range(3):
            self.blink(at_s + k * spacing_s)

    def _transient(self, kind, amp, lat, t):  # t: s since onset (array)
        if kind == "p300":
            return amp * np.exp(-0.5 * ((t - lat) / 0.06) ** 2)
        if kind == "errp":
            return amp * (np.exp(-0.5 * ((t - lat - 0.1) / 0.06) ** 2) - 0.6 * np.exp(-0.5 * ((t - lat) / 0.04) ** 2))
        rise, fall = lat, 0.25  # blink
        up = 0.5 * (1 - np.cos(np.pi * np.clip(t / rise, 0, 1)))
        return amp * np.where(t < rise, up, np.exp(-(t - rise) / fall * 3.0))

    def generate(self, n):
        """The next n samples, channels x n, uV."""
        h, fs, rows = self.h, self.fs, self.h.rows
        t = (self.n + np.arange(n)) / fs
        s = np.zeros((36, n))
        w = self.rng.normal(size=(36, n))
        k = np.exp(-np.arange(1, n + 1) / (self.tc * fs))  # first-order approach per sample
        r = rows["bg"]
        s[r], self.zi["bg"] = ss.lfilter(*self.pink, w[r], axis=1, zi=self.zi["bg"])
        s[r] *= self.pink_g * Brain.AMP["bg"]
        for kind in ("alpha", "mu", "beta"):
            b, a, g = self.res[kind]
            r = rows[kind]
            s[r], self.zi[kind] = ss.lfilter(b, a, w[r], axis=1, zi=self.zi[kind])
            s[r] *= g * Brain.AMP[kind]
            if kind != "alpha":  # ERD contralateral to the imagined hand, ERS-free recovery
                target = np.ones(8)
                if self.mi == "right":
                    target[:4] = 0.4 if kind == "mu" else 0.6
                elif self.mi == "left":
                    target[4:] = 0.4 if kind == "mu" else 0.6
                env = target[:, None] + (self.env[kind] - target)[:, None] * k[None, :]
                s[r] *= env
                self.env[kind] = env[:, -1]
        target = 1.0 if self.gaze_hz else 0.0
        env = target + (self.env["ssvep"] - target) * k
        self.env["ssvep"] = env[-1]
        if self.gaze_hz or env[0] > 1e-6:
            f = self.gaze_hz or 10.0
            acc = np.zeros(n)
            for hk, a in enumerate(Brain.AMP["ssvep"]):
                if (hk + 1) * f < fs / 2:
                    acc += a * np.sin(2 * np.pi * (hk + 1) * f * t + self.ssvep_phase[hk])
            s[rows["ssvep"][0]] = env * acc
        if self.chewing:
            r = rows["emg"]
            s[r], self.zi["emg"] = ss.lfilter(*self.emg_ba, w[r], axis=1, zi=self.zi["emg"])
            s[r] *= self.emg_g * Brain.AMP["emg"] * np.maximum(0.0, np.sin(2 * np.pi * 1.5 * t)) ** 2
        if self.blinks_on:  # spontaneous blinks, Poisson at 15 per minute
            for _ in range(self.rng.poisson(0.25 * n / fs)):
                self.blink((self.n + self.rng.integers(n)) / fs)
        keep = []
        for (start, kind, amp, lat) in self.transients:
            length = int(1.0 * fs)
            if start >= self.n + n:
                keep.append((start, kind, amp, lat))
                continue
            if start + length <= self.n:
                continue
            a, b = max(start, self.n), min(start + length, self.n + n)
            s[rows[kind][0], a - self.n:b - self.n] += self._transient(kind, amp, lat, (np.arange(a, b) - start) / fs)
            if start + length > self.n + n:
                keep.append((start, kind, amp, lat))
        self.transients = keep
        if self.lean:
            noise, self.noise_zi = ss.lfilter([1.0], Brain.NOISE_IIR, self.rng.normal(size=(len(CHANNELS), n)), axis=1, zi=self.noise_zi)
            x = h.gain_uv @ s + noise
        else:
            stc = mne.VolSourceEstimate(s * h.am_per_uv[:, None], h.vertno, tmin=self.n / fs, tstep=1.0 / fs)
            raw = mne.simulation.simulate_raw(h.info, stc, forward=h.fwd, verbose=False)
            mne.simulation.add_noise(raw, h.noise_cov, iir_filter=Brain.NOISE_IIR, random_state=self.rng, verbose=False)
            x = raw.get_data() * 1e6
        x += self.line_amp[:, None] * np.sin(2 * np.pi * 50.0 * t[None, :] + self.line_phase[:, None])
        x, self.hp_zi = ss.lfilter(*self.hp, x, axis=1, zi=self.hp_zi)
        self.n += n
        return x


def all_sources(brain, seconds):
    """bench_vs_python.cpp's all_sources(): every source on over `seconds`."""
    brain.gaze_hz = 7.0
    brain.chewing = True
    brain.mi = "right"
    for i in range(int(seconds)):
        brain.emit_erp("p300" if i % 2 == 0 else "errp", at_s=i + 0.1)
        if i % 3 == 0:
            brain.triple_blink(i + 0.4, 0.4)


def piece_eeg(head, repeats, chunk=None, lean=False):
    """chunk None: the 60 s in one generate() call; else in chunks of that many samples."""
    total = int(EEG_SECONDS * FS)

    def once():
        b = Brain(head, seed=1, lean=lean)
        all_sources(b, EEG_SECONDS)
        t0 = time.perf_counter()
        if chunk is None:
            x = b.generate(total)
        else:
            x = np.concatenate([b.generate(chunk) for _ in range(total // chunk)], axis=1)
        return time.perf_counter() - t0, x

    best = math.inf
    for _ in range(repeats):
        dt, x = once()
        best = min(best, dt)
    assert x.shape == (len(CHANNELS), total) and np.all(np.isfinite(x))
    cs = len(CHANNELS) * total
    return dict(rate=cs / best, unit="channel_samples_per_s", seconds=best, channel_samples=cs,
                workload="%d ch x %.0f s at %d Hz, 36 dipoles" % (len(CHANNELS), EEG_SECONDS, FS), chunk=chunk,
                forward_setup_s=head.forward_s, rms_uv=float(np.sqrt(np.mean(x ** 2))))


# ---- 2. The DC motor -----------------------------------------------------------------------------

def motor_rhs(t, y, v):
    i, w = y[0], y[1]
    return np.array([(v - RA * i - KE * w) / LA, (KT * i - BM * w) / JM, w, v * i, RA * i * i, BM * w * w, 0.0])


def motor_jac(t, y, v):
    j = np.zeros((7, 7))
    j[0, 0], j[0, 1] = -RA / LA, -KE / LA
    j[1, 0], j[1, 1] = KT / JM, -BM / JM
    j[2, 1] = 1.0
    j[3, 0] = v
    j[4, 0] = 2 * RA * y[0]
    j[5, 1] = 2 * BM * y[1]
    return j


MOTOR_ATOL = None  # set in main (needs numpy)


def profile_voltage(k):
    """bench_vs_python.cpp's profile_voltage(): eq. (11) held over tick k."""
    t = k * TICK_S
    env = V0 * math.exp(-LAMBDA * t)
    if env < EPSILON:
        return 0.0
    flips = sum(t >= at for at in (2.0, 4.0, 6.0))
    return (1.0 if flips % 2 == 0 else -1.0) * env


def motor_tick(y, t, v, method):
    sol = solve_ivp(motor_rhs, (t, t + TICK_S), y, method=method, rtol=RTOL, atol=MOTOR_ATOL, jac=motor_jac, args=(v,))
    if not sol.success:
        raise RuntimeError("solve_ivp: " + sol.message)
    return sol.y[:, -1], sol.t.size - 1


def piece_motor(repeats):
    ticks = int(round(MOTOR_SECONDS / TICK_S))
    volts = [profile_voltage(k) for k in range(ticks)]
    # Exact: the linear motor (i, omega, theta) with the input held per tick.
    a = np.array([[-RA / LA, -KE / LA, 0.0], [KT / JM, -BM / JM, 0.0], [0.0, 1.0, 0.0]])
    m = np.zeros((4, 4))
    x = np.zeros(3)
    for v in volts:
        m[:3, :3] = a * TICK_S
        m[:3, 3] = np.array([1.0 / LA, 0.0, 0.0]) * v * TICK_S
        e = expm(m)
        x = e[:3, :3] @ x + e[:3, 3]
    out = dict(exact_final_angle_rad=float(x[2]), ticks=ticks)
    for method in ("LSODA", "BDF"):
        def once():
            y, steps = np.zeros(7), 0
            for k in range(ticks):
                y, n = motor_tick(y, k * TICK_S, volts[k], method)
                steps += n
            return y, steps
        dt, (y, steps) = best_of(repeats, once)
        out[method] = dict(rate=MOTOR_SECONDS / dt, unit="sim_s_per_s", seconds=dt, final_angle_rad=float(y[2]),
                           steps_per_tick=steps / ticks)
    out["workload"] = "%.0f s, V per %.0f ms tick, rtol %g atol %g" % (MOTOR_SECONDS, TICK_S * 1e3, RTOL, ATOL)
    return out


# ---- 3. Decoders ---------------------------------------------------------------------------------

def band_sos(lo, hi):
    return ss.ellip(3, 1.0, 60.0, [lo, hi], btype="bandpass", fs=FS, output="sos")  # 6th order


MI_CH = ["C3", "C4", "Cz", "P3", "P4", "Pz"]
P300_CH = ["Fz", "Cz", "Pz"]
SSVEP_CH = ["O1", "O2"]


class WindowPre:
    """CAR over the nine channels, the decoder's channels, its band-pass causally from rest."""

    def __init__(self, channels, lo, hi):
        self.rows = [CHANNELS.index(c) for c in channels]
        self.sos = band_sos(lo, hi)

    def __call__(self, x):
        x = x - x.mean(axis=0, keepdims=True)
        return ss.sosfilt(self.sos, x[self.rows], axis=1)


class StreamPre(WindowPre):
    """The same chain online: the filter state carried over the blocks, the last window kept."""

    def __init__(self, channels, lo, hi):
        super().__init__(channels, lo, hi)
        self.zi = np.zeros((self.sos.shape[0], len(self.rows), 2))
        self.buf = np.zeros((len(self.rows), WINDOW))
        self.samples = 0

    def push(self, x):
        x = x - x.mean(axis=0, keepdims=True)
        y, self.zi = ss.sosfilt(self.sos, x[self.rows], axis=1, zi=self.zi)
        n = y.shape[1]
        if n >= WINDOW:
            self.buf = y[:, -WINDOW:].copy()
        else:
            self.buf[:, :-n] = self.buf[:, n:]
            self.buf[:, -n:] = y
        self.samples += n
        return y


class MiCspLda:
    """bcisim's CSP + LDA reference: stage 1 MI present vs absent on the features of both CSPs,
    stage 2 left (1) vs right (2); each stage StandardScaler + LDA. Labels 0 rest, 1 left, 2 right."""

    def fit(self, x, y):  # x: epochs x 6 x samples (preprocessed)
        present = (y != 0).astype(int)
        mi = y != 0
        self.csp_dir = CSP(n_components=4, reg=None, log=True, cov_est="concat").fit(x[mi], y[mi])
        self.csp_pre = CSP(n_components=4, reg=None, log=True, cov_est="concat").fit(x, present)
        f0 = np.hstack([self.csp_pre.transform(x), self.csp_dir.transform(x)])
        self.sc0 = StandardScaler().fit(f0)
        self.lda0 = LDA().fit(self.sc0.transform(f0), present)
        f1 = self.csp_dir.transform(x[mi])
        self.sc1 = StandardScaler().fit(f1)
        self.lda1 = LDA().fit(self.sc1.transform(f1), y[mi])
        return self

    def decide(self, w):  # w: 6 x samples -> (label, score)
        x = w[None]
        d = self.csp_dir.transform(x)
        z = self.sc0.transform(np.hstack([self.csp_pre.transform(x), d]))
        label = int(self.lda0.predict(z)[0])
        score = float(self.lda0.decision_function(z)[0])
        if label == 0:
            return 0, -score
        z = self.sc1.transform(d)
        label = int(self.lda1.predict(z)[0])
        score = float(self.lda1.decision_function(z)[0])
        return label, (score if label == self.lda1.classes_[1] else -score)


class P300WaveformLda:
    """ERP waveform (50 ms block means) + StandardScaler + Ledoit-Wolf shrinkage LDA."""

    threshold = 0.0

    @staticmethod
    def features(x):  # channels x samples -> channels * blocks
        c, n = x.shape[-2:]
        return x.reshape(x.shape[:-1] + (n // 10, 10)).mean(axis=-1).reshape(x.shape[:-2] + (c * (n // 10),))

    def fit(self, x, y):
        f = self.features(x)
        self.sc = StandardScaler().fit(f)
        self.lda = LDA(solver="lsqr", shrinkage="auto").fit(self.sc.transform(f), y)
        return self

    def score(self, w):
        return float(self.lda.decision_function(self.sc.transform(self.features(w)[None]))[0])

    def decide(self, w):
        s = self.score(w)
        return (1 if s > self.threshold else 0), s


class CcaLda:
    """Standard CCA (3 harmonics, centred rows, QR + SVD) at 7, 10, 12 Hz, then a shrinkage LDA
    on the three correlations that also learns the rest class (0)."""

    def __init__(self, freqs=(7.0, 10.0, 12.0), harmonics=3):
        t = np.arange(WINDOW) / FS
        self.bases = []
        for f in freqs:
            y = np.array([g(2 * np.pi * h * f * t) for h in range(1, harmonics + 1) if h * f < FS / 2 for g in (np.sin, np.cos)])
            y = y - y.mean(axis=1, keepdims=True)
            self.bases.append(np.linalg.qr(y.T)[0])

    def corr(self, w):
        x = w - w.mean(axis=1, keepdims=True)
        qx = np.linalg.qr(x.T)[0]
        return np.array([np.linalg.svd(qx.T @ qy, compute_uv=False)[0] for qy in self.bases])

    def fit(self, x, y):
        self.lda = LDA(solver="lsqr", shrinkage="auto").fit(np.array([self.corr(w) for w in x]), y)
        return self

    def decide(self, w):
        d = self.lda.decision_function(self.corr(w)[None])[0]
        k = int(np.argmax(d))
        return int(self.lda.classes_[k]), float(d[k] - np.max(np.delete(d, k)))


def synthetic_window(rng, kind, label):
    """bench_vs_python.cpp's raw_window(): nine channels x 1 s, uV."""
    x = 5.0 * rng.normal(size=(len(CHANNELS), WINDOW))
    t = np.arange(WINDOW) / FS
    if kind == "mi":
        s = 10.0 * np.sin(2 * np.pi * 12.0 * t + rng.uniform(0, 2 * np.pi))
        x[CHANNELS.index("C3")] += (0.4 if label == 2 else 1.0) * s
        x[CHANNELS.index("C4")] += (0.4 if label == 1 else 1.0) * s
    elif label == 1:
        for c in P300_CH:
            x[CHANNELS.index(c)] += 8.0 * np.exp(-0.5 * ((t - 0.3) / 0.05) ** 2)
    return x


def piece_decoders(repeats, n_train=180, n_test=200):
    out = {}
    for kind, pre, model in (("mi", WindowPre(MI_CH, 8.0, 24.0), MiCspLda()), ("p300", WindowPre(P300_CH, 0.1, 10.0), P300WaveformLda())):
        rng = np.random.default_rng(16)
        classes = 3 if kind == "mi" else 2
        y = np.arange(n_train) % classes
        x = np.array([pre(synthetic_window(rng, kind, int(label))) for label in y])
        model.fit(x, y)
        windows = [synthetic_window(rng, kind, 1 + i % 2 if kind == "mi" else i % 2) for i in range(n_test)]

        def once():
            return sum(model.decide(pre(w))[0] != 0 for w in windows)

        dt, nonzero = best_of(repeats, once)
        out[kind] = dict(rate=n_test / dt, unit="decisions_per_s", seconds=dt, nonzero_fraction=nonzero / n_test,
                         workload="1 s window, %d of 9 ch at %d Hz" % (len(pre.rows), FS))
    return out


# ---- 4. The closed loop --------------------------------------------------------------------------

class Loop:
    """One trial of the proposed scheme on the motor alone, link 2, mirroring bcisim's closed loop
    (engine/run/rakshit2020/closed_loop_trial.cpp, bci_sequencer.hpp) in its stages and timings."""

    LEAD_IN = 5.0            # s of EEG before the person starts
    GAZE_SHIFT, GAZE_TIMEOUT, SELECTION_REACTION, MI_TIMEOUT, MOTION_REACTION = 0.5, 10.0, 0.4, 10.0, 0.3
    SETTLE_HOLD, DONE_DEG, THRESHOLD_DEG, REFRACTORY = 2.0, 1.0, 0.5, 1.0
    DELAY = dict(ssvep=0.091, mi=0.422, p300=0.108)  # modelled processing times, Table V
    LED_HZ = 10.0            # link 2's LED

    def __init__(self, head, decoders, seed, lean=False):
        self.h, self.dec, self.lean = head, decoders, lean
        self.rng = np.random.default_rng(seed)
        self.seed = seed

    def run(self):
        brain = Brain(self.h, seed=self.seed, lean=self.lean)
        chains = dict(ssvep=StreamPre(SSVEP_CH, 0.1, 30.0), mi=StreamPre(MI_CH, 8.0, 24.0), p300=StreamPre(P300_CH, 0.1, 10.0))
        target = self.rng.uniform(10.0, 30.0) * (1 if self.rng.random() < 0.5 else -1) * math.pi / 180
        y = np.zeros(7)            # motor state (rotor), integrated only while the brake is off
        angle = 0.0                # link angle, rad
        stage, deadline, votes, last = "idle", math.inf, 0, 0
        pending = []               # (delivery time, family, label)
        attempts, movements, decisions, reversals, motor_s, driven_s, steps = 0, 0, 0, 0, 0.0, 0.0, 0
        events = [(self.LEAD_IN, "decide")]
        released = False
        s, t0, v, side, refractory_until = 1.0, 0.0, 0.0, 0.0, -math.inf
        t = 0.0
        hop = HOP / FS
        while True:
            # person's scheduled actions due now
            for ev in [e for e in events if e[0] <= t + 1e-9]:
                events.remove(ev)
                what = ev[1]
                if what == "decide":
                    # bcisim's person tries each link once (link_choice.hpp: one movement per link)
                    if attempts >= 1 or abs(target - angle) < self.DONE_DEG * math.pi / 180:
                        return dict(sim_s=t, attempts=attempts, movements=movements, decisions=decisions, reversals=reversals,
                                    motor_s=motor_s, driven_s=driven_s, final_error_deg=(angle - target) * 180 / math.pi, steps=steps)
                    attempts += 1
                    events.append((t + self.GAZE_SHIFT, "gaze"))
                elif what == "gaze":
                    brain.gaze_hz = self.LED_HZ
                    stage, deadline, votes, last = "selecting", t + self.GAZE_TIMEOUT, 0, 0
                elif what == "imagine" and stage == "direction":
                    brain.mi = "right" if target > angle else "left"
                elif what == "stop_mi":
                    brain.mi = None
                elif what == "end":
                    released = False
                    stage = "idle"
                    events.append((t + 0.001, "decide"))
            # EEG of this hop, through every chain
            x = brain.generate(HOP)
            for c in chains.values():
                c.push(x)
            t += hop
            # decisions delivered now
            for p in [p for p in pending if p[0] <= t + 1e-9]:
                pending.remove(p)
                _, fam, label = p
                if fam == "ssvep" and stage == "selecting" and label != 0:
                    votes = votes + 1 if label == last else 1
                    last = label
                    if votes >= 2:  # link selected (the person drives link 2 whatever the label)
                        brain.gaze_hz = None
                        stage, deadline, votes, last = "direction", t + self.SELECTION_REACTION + self.MI_TIMEOUT, 0, 0
                        events.append((t + self.SELECTION_REACTION, "imagine"))
                elif fam == "mi" and stage == "direction":
                    if label == 0:
                        votes, last = 0, 0
                        continue
                    votes = votes + 1 if label == last else 1
                    last = label
                    if votes >= 2:  # motion starts: right hand clockwise (+), left (-)
                        stage, released, t0 = "moving", True, t
                        movements += 1
                        s = 1.0 if label == 2 else -1.0
                        side = math.copysign(1.0, angle - target)
                        events.append((t + self.MOTION_REACTION, "stop_mi"))
                elif fam == "p300" and stage == "moving" and label == 1 and t >= refractory_until:
                    s, reversals, refractory_until = -s, reversals + 1, t + self.REFRACTORY
            if stage in ("selecting", "direction") and t >= deadline:  # the person gives up
                brain.gaze_hz, brain.mi = None, None
                stage = "idle"
                pending.clear()
                events.append((t + 0.001, "decide"))
            # the decision of the listened decoder on the window ending now
            fam = dict(selecting="ssvep", direction="mi", moving="p300").get(stage)
            if fam is not None and chains[fam].samples >= WINDOW:
                label, _ = self.dec[fam].decide(chains[fam].buf)
                decisions += 1
                pending.append((t + self.DELAY[fam], fam, label))
            # controller and motor over the hop's ten ticks
            if released:
                for k in range(int(round(hop / TICK_S))):
                    tk = t - hop + k * TICK_S
                    if stage == "moving":
                        env = V0 * math.exp(-LAMBDA * (tk - t0))
                        if env < EPSILON:
                            stage, v = "holding", 0.0
                            driven_s += tk - t0
                            pending.clear()
                            events.append((tk + self.SETTLE_HOLD, "end"))
                        else:
                            v = s * env
                    y, n = motor_tick(y, tk, v, "LSODA")
                    steps += n
                    motor_s += TICK_S
                    angle = y[2] / GEAR
                    now_side = math.copysign(1.0, angle - target)
                    if stage == "moving" and now_side != side and abs(angle - target) > self.THRESHOLD_DEG * math.pi / 180:
                        side = now_side  # the person sees the crossing: a P300
                        brain.emit_erp("p300")
            else:
                y = np.array([0.0, 0.0, y[2], *y[3:]])  # braked: at rest, nothing integrated


def calibrate_loop_decoders(head, seed=3):
    """Calibration session of the Python brain (untimed): SSVEP at 7, 10, 12 Hz and rest, MI left,
    right and rest, P300s 2 s apart; 1 s epochs from each family's causal chain."""
    brain = Brain(head, seed=seed)
    brain.blinks_on = False
    chains = dict(ssvep=StreamPre(SSVEP_CH, 0.1, 30.0), mi=StreamPre(MI_CH, 8.0, 24.0), p300=StreamPre(P300_CH, 0.1, 10.0))
    rec = {k: [] for k in chains}
    marks = []  # (start sample, end sample, family, label)

    def seg(seconds, family=None, label=None, skip=2.0):
        n0 = brain.n
        x = brain.generate(int(seconds * FS))
        for k, c in chains.items():
            rec[k].append(c.push(x))
        if family:
            marks.append((n0 + int(skip * FS), brain.n, family, label))

    seg(5.0)
    for lab, f in ((1, 7.0), (2, 10.0), (3, 12.0)):
        brain.gaze_hz = f
        seg(16.0, "ssvep", lab)
        brain.gaze_hz = None
        seg(8.0, "ssvep", 0)
    for lab, side in ((1, "left"), (2, "right")):
        brain.mi = side
        seg(16.0, "mi", lab)
        brain.mi = None
        seg(8.0, "mi", 0)
    p300_on = []
    for i in range(60):
        brain.emit_erp("p300", latency=0.3)
        p300_on.append(brain.n)
        seg(2.0)
    data = {k: np.concatenate(v, axis=1) for k, v in rec.items()}
    epochs = {k: ([], []) for k in chains}
    for a, b, fam, label in marks:
        for start in range(a, b - WINDOW + 1, HOP * 5):
            epochs[fam][0].append(data[fam][:, start:start + WINDOW])
            epochs[fam][1].append(label)
    for on in p300_on:
        for start, label in ((on, 1), (on + WINDOW, 0)):
            epochs["p300"][0].append(data["p300"][:, start:start + WINDOW])
            epochs["p300"][1].append(label)
    models = dict(ssvep=CcaLda(), mi=MiCspLda(), p300=P300WaveformLda())
    for k, m in models.items():
        m.fit(np.array(epochs[k][0]), np.array(epochs[k][1]))
    # The P300's online operating point: 2 % false detections on windows without a P300
    # (bcisim's online.erp_false_positive_rate), on the sliding windows of the P300 block.
    scores = []
    for on in p300_on:
        for start in range(on + 160, on + 2 * WINDOW - WINDOW + 1, HOP):  # windows past the ERP
            scores.append(models["p300"].score(data["p300"][:, start:start + WINDOW]))
    models["p300"].threshold = float(np.quantile(scores, 0.98))
    return models


def piece_loop(head, repeats, models, calib_s, lean=False):
    best = None
    for r in range(repeats):
        t0 = time.perf_counter()
        out = Loop(head, models, seed=11, lean=lean).run()
        dt = time.perf_counter() - t0
        if best is None or out["sim_s"] / dt > best["rate"]:
            best = dict(out, rate=out["sim_s"] / dt, seconds=dt)
    best.update(unit="sim_s_per_s", calibration_s=calib_s,
                workload="1 trial, link 2, motor only: %.1f s simulated, %d movement(s)" % (best["sim_s"], best["movements"]))
    return best


# ---- report --------------------------------------------------------------------------------------

def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return dict(nproc=len(os.sched_getaffinity(0)), cpu=model, python=platform.python_version(),
                threads={k: os.environ.get(k, "unset") for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")})


def versions():
    import scipy
    import sklearn
    return dict(numpy=np.__version__, scipy=scipy.__version__, sklearn=sklearn.__version__, mne=mne.__version__)


def print_python_table(res):
    print("Python half (best of %d repeats)" % res["repeats"])
    p = res["pieces"]
    if "eeg" in p:
        print("  1 EEG generation        %12.4g channel-samples/s  (%s, one call; forward set-up %.2f s untimed)" % (p["eeg"]["rate"], p["eeg"]["workload"], p["eeg"]["forward_setup_s"]))
    if "eeg_hops" in p:
        print("  1 EEG in 0.1 s chunks   %12.4g channel-samples/s" % p["eeg_hops"]["rate"])
    if "eeg_hops_lean" in p:
        print("  1 EEG, numpy lead field %12.4g channel-samples/s  (0.1 s chunks)" % p["eeg_hops_lean"]["rate"])
    if "motor" in p:
        for m in ("LSODA", "BDF"):
            q = p["motor"][m]
            print("  2 DC motor, %-5s       %12.4g sim s/s  (final angle %.12f rad, exact %.12f)" % (m, q["rate"], q["final_angle_rad"], p["motor"]["exact_final_angle_rad"]))
    if "decoders" in p:
        for k, name in (("mi", "MI CSP + LDA"), ("p300", "P300 waveform + sLDA")):
            q = p["decoders"][k]
            print("  3 %-20s %12.4g decisions/s" % (name, q["rate"]))
    if "loop" in p:
        q = p["loop"]
        print("  4 closed loop           %12.4g sim s/s  (%s, %d decisions, %d reversals)" % (q["rate"], q["workload"], q["decisions"], q["reversals"]))
    if "loop_lean" in p:
        q = p["loop_lean"]
        print("  4 the same, lean EEG    %12.4g sim s/s  (%s, %d decisions, %d reversals)" % (q["rate"], q["workload"], q["decisions"], q["reversals"]))


def merge(cpp_path, py_path):
    """The driver's one table: piece, workload, bcisim rate, Python rate, ratio."""
    with open(cpp_path) as f:
        cpp = json.load(f)
    with open(py_path) as f:
        py = json.load(f)
    best = {}  # benchmark name -> the repetition with the best primary counter
    counters = {}
    for b in cpp["benchmarks"]:
        if b.get("run_type") == "aggregate" or "error_occurred" in b and b["error_occurred"]:
            continue
        name = b.get("run_name", b["name"]).split("/")[0]
        for key in ("channel_samples_per_s", "sim_s_per_s", "decisions_per_s", "rtf"):
            if key in b and (name not in best or b[key] > best[name][key]):
                best[name] = b
                counters[name] = key
    p = py["pieces"]

    def c(name):
        b = best.get(name)
        return (b[counters[name]], b) if b else (None, None)

    rows = []
    notes = []
    if "eeg" in p:
        r, b = c("BM_VsPy_EegGeneration")
        rows.append(("1 EEG generation", p["eeg"]["workload"] + "; C++ 0.1 s blocks, Py one call", r, p["eeg"]["rate"], "ch-samples/s"))
        if "eeg_hops" in p:
            rows.append(("1' EEG generation, 0.1 s chunks", "the same in 0.1 s blocks on both sides", r, p["eeg_hops"]["rate"], "ch-samples/s"))
        if "eeg_hops_lean" in p:
            rows.append(("1'' EEG, Py lead field by numpy", "the same, 0.1 s blocks, no simulate_raw/add_noise per block", r, p["eeg_hops_lean"]["rate"], "ch-samples/s"))
        notes.append("1: MNE's forward (make_forward_solution + fixed orientation) took %.2f s once, outside the timing (bcisim's gain matrix also is)." % p["eeg"]["forward_setup_s"])
    if "motor" in p:
        r, b = c("BM_VsPy_DcMotorProfile")
        for m in ("LSODA", "BDF"):
            rows.append(("2 DC motor vs solve_ivp %s" % m, p["motor"]["workload"], r, p["motor"][m]["rate"], "sim s/s"))
        if b:
            label = dict(kv.split("=", 1) for kv in b.get("label", "").split() if "=" in kv)
            theta = float(label.get("final_angle_rad", "nan"))
            exact = p["motor"]["exact_final_angle_rad"]
            notes.append("2: final rotor angle: CVODE %.12f rad, LSODA %.12f, BDF %.12f, exact (expm per tick) %.12f; |CVODE - LSODA| = %.2e, |CVODE - BDF| = %.2e, |CVODE - exact| = %.2e rad (tolerance: 1e-6 rad, i.e. 100 x rtol x |theta|)."
                         % (theta, p["motor"]["LSODA"]["final_angle_rad"], p["motor"]["BDF"]["final_angle_rad"], exact,
                            abs(theta - p["motor"]["LSODA"]["final_angle_rad"]), abs(theta - p["motor"]["BDF"]["final_angle_rad"]), abs(theta - exact)))
            ok = all(abs(theta - q) <= 1e-6 for q in (p["motor"]["LSODA"]["final_angle_rad"], p["motor"]["BDF"]["final_angle_rad"], exact))
            notes.append("2: agreement within 1e-6 rad: %s; CVODE took %.1f internal steps per 10 ms tick, LSODA %.1f, BDF %.1f; C++ solver %s."
                         % ("yes" if ok else "NO", b.get("cvode_steps_per_tick", float("nan")), p["motor"]["LSODA"]["steps_per_tick"], p["motor"]["BDF"]["steps_per_tick"],
                            " ".join(kv for kv in b.get("label", "").split() if kv.startswith(("rtol", "atol")))))
    if "decoders" in p:
        for k, name, bench in (("mi", "3 MI CSP + LDA decision", "BM_VsPy_MiCspLdaDecision"), ("p300", "3 P300 waveform + sLDA decision", "BM_VsPy_P300WaveformLdaDecision")):
            r, b = c(bench)
            rows.append((name, p["decoders"][k]["workload"] + ", preprocessing included", r, p["decoders"][k]["rate"], "decisions/s"))
            if b:
                what = "decisions that ran both stages (MI present)" if k == "mi" else "windows detected as P300"
                notes.append("3: %s: %s: C++ %.2f, Python %.2f." % (k, what, b.get("nonzero_fraction", float("nan")), p["decoders"][k]["nonzero_fraction"]))
    if "loop" in p:
        q = p["loop"]
        r, b = c("BM_VsPy_ClosedLoopMotorOnly")
        sim = b.get("sim_s_per_trial", float("nan")) if b else float("nan")
        rows.append(("4 closed loop, motor only", "1 trial, link 2: C++ %.1f s / Py %.1f s simulated" % (sim, q["sim_s"]), r, q["rate"], "sim s/s (RTF)"))
        r2, b2 = c("BM_VsPy_ClosedLoopOdeArm")
        if b2:
            rows.append(("4' C++ on the ODE Jaco vs Py motor", "C++ %.1f s simulated (more work in C++)" % b2.get("sim_s_per_trial", float("nan")), r2, q["rate"], "sim s/s (RTF)"))
        if "loop_lean" in p:
            ql = p["loop_lean"]
            rows.append(("4'' closed loop, Py EEG by numpy", "as 4; Py %.1f s simulated, lead field applied by numpy" % ql["sim_s"], r, ql["rate"], "sim s/s (RTF)"))
        nan = float("nan")
        g = (lambda k: b.get(k, nan)) if b else (lambda k: nan)
        notes.append("4: bcisim: run::run_closed_loop on rakshit2020_proposed.yaml, 1 subject, 1 trial, link 2, online.source=reference "
                     "(CCA + LDA, CSP + LDA, waveform + shrinkage LDA), arm.kind=none (row 4; the ODE Jaco in row 4'), controller.voltage_output=sampled; motor at 1 ms steps, V per 10 ms as in Python.")
        notes.append("4: what each trial did: bcisim %.0f movement(s), motor driven %.2f s, %.0f reversal(s); Python %d movement(s), driven %.2f s, "
                     "%d reversal(s), %d decisions, motor integrated %.1f s (solve_ivp LSODA per 10 ms tick, %.1f steps per tick); "
                     "Python's decoder calibration took %.1f s, untimed."
                     % (g("movements"), g("driven_s"), g("reversals"), q["movements"], q["driven_s"], q["reversals"], q["decisions"],
                        q["motor_s"], q["steps"] / max(q["motor_s"] / TICK_S, 1), q["calibration_s"]))
        if "loop_lean" in p:
            ql = p["loop_lean"]
            notes.append("4'': the Python loop with the EEG of row 1'' (same lead field and sources, a numpy product + lfilter noise per hop): "
                         "%d movement(s), driven %.2f s, %d reversal(s), %d decisions." % (ql["movements"], ql["driven_s"], ql["reversals"], ql["decisions"]))
    m = py["machine"]
    print("bcisim vs the Python stack, side by side (rates: higher is faster; ratio = bcisim / Python)")
    print("machine: %s, nproc %s; both sides single-threaded (bcisim is; Python with OMP/OPENBLAS/MKL_NUM_THREADS=%s/%s/%s); best of %d runs each side"
          % (m["cpu"], m["nproc"], m["threads"]["OMP_NUM_THREADS"], m["threads"]["OPENBLAS_NUM_THREADS"], m["threads"]["MKL_NUM_THREADS"], py["repeats"]))
    print("Python %s: numpy %s, scipy %s, scikit-learn %s, mne %s" % (m["python"], py["versions"]["numpy"], py["versions"]["scipy"], py["versions"]["sklearn"], py["versions"]["mne"]))
    head = ("piece", "workload", "bcisim", "Python", "unit", "ratio")
    table = [head]
    for name, work, r, q, unit in rows:
        table.append((name, work, "%.4g" % r if r else "n/a", "%.4g" % q, unit, ("%.1fx" % (r / q)) if r else "n/a"))
    widths = [max(len(row[i]) for row in table) for i in range(len(head))]
    for i, row in enumerate(table):
        print("  ".join(cell.ljust(widths[j]) if j < 2 or j == 4 else cell.rjust(widths[j]) for j, cell in enumerate(row)))
        if i == 0:
            print("  ".join("-" * w for w in widths))
    for n in notes:
        print("note " + n)
    aim = [r / q for (name, _, r, q, _) in rows if name.startswith("4 ") and r]
    if aim:
        print("aim (>= 50x end to end): %s (%.1fx)" % ("met" if aim[0] >= 50 else "NOT met", aim[0]))
    return 0


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=5, help="repeats per piece, the best is reported (default 5)")
    ap.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    ap.add_argument("--pieces", default="1,2,3,4", help="comma-separated subset of 1,2,3,4")
    ap.add_argument("--merge", nargs=2, metavar=("CPP_JSON", "PY_JSON"), help="print the driver's combined table and exit")
    a = ap.parse_args(argv)
    if a.merge:
        return merge(*a.merge)
    pieces = set(a.pieces.split(","))
    if a.repeats < 1 or not pieces <= {"1", "2", "3", "4"}:
        ap.error("--repeats must be >= 1 and --pieces a subset of 1,2,3,4")
    import_stack()
    global MOTOR_ATOL
    MOTOR_ATOL = np.array([ATOL] * 3 + [ATOL_ENERGY] * 4)
    res = dict(repeats=a.repeats, machine=machine(), versions=versions(), pieces={})
    head = Head() if pieces & {"1", "4"} else None
    if "1" in pieces:
        res["pieces"]["eeg"] = piece_eeg(head, a.repeats)
        res["pieces"]["eeg_hops"] = piece_eeg(head, a.repeats, chunk=HOP)
        res["pieces"]["eeg_hops_lean"] = piece_eeg(head, a.repeats, chunk=HOP, lean=True)
    if "2" in pieces:
        res["pieces"]["motor"] = piece_motor(a.repeats)
    if "3" in pieces:
        res["pieces"]["decoders"] = piece_decoders(a.repeats)
    if "4" in pieces:
        t0 = time.perf_counter()
        models = calibrate_loop_decoders(head)
        calib_s = time.perf_counter() - t0
        res["pieces"]["loop"] = piece_loop(head, a.repeats, models, calib_s)
        res["pieces"]["loop_lean"] = piece_loop(head, a.repeats, models, calib_s, lean=True)
    print_python_table(res)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
