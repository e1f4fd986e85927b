#!/usr/bin/python3
# estimate_ref.py: the independent reference of tests/estimate.sh.
#   estimate_ref.py make DIR       two runs of a frame and two responses
#                                  (seed 11): DIR/run1.csv (time_s column),
#                                  DIR/run2.csv (# sample_rate_hz line)
#   estimate_ref.py check DIR OUT PSD NPERSEG NOVERLAP WINDOW DETREND EST
#                                  compares wcfit estimate's OUT (response
#                                  seat) and PSD with scipy.signal's csd,
#                                  welch and coherence on the same segments,
#                                  pooled over the runs, and the estimators
#                                  and random errors computed here from
#                                  their definitions; prints one line per
#                                  failure, nothing when all agree
import sys

import numpy as np
from scipy import signal

FS = 250.0


def make(d):
    rng = np.random.default_rng(11)
    b, a = signal.butter(2, [2 / (FS / 2), 9 / (FS / 2)], btype="band")
    for k, n in ((1, 30000), (2, 21111)):
        x = rng.standard_normal(n) + 0.3
        y = 4 * signal.lfilter(b, a, x) + x + 0.1 * rng.standard_normal(n)
        z = 0.5 * x + 0.2 * rng.standard_normal(n) + 1e-4 * np.arange(n)
        with open("%s/run%d.csv" % (d, k), "w") as f:
            if k == 1:
                f.write("# source: tests/estimate_ref.py, seed 11\ntime_s,frame,seat,back\n")
                for i in range(n):
                    f.write("%.12g,%.17g,%.17g,%.17g\n" % (i / FS, x[i], y[i], z[i]))
            else:
                f.write("# sample_rate_hz: %g\nseat;frame;back\n" % FS)
                for i in range(n):
                    f.write("%.17g;%.17g;%.17g\n" % (y[i], x[i], z[i]))


def load(path):
    rows, cols = [], None
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        if cols is None:
            cols = line.strip().replace(";", ",").split(",")
            continue
        rows.append([float(v) for v in line.strip().replace(";", ",").split(",")])
    a = np.array(rows)
    return {c: a[:, i] for i, c in enumerate(cols)}


def check(d, out, psd, nperseg, noverlap, window, detrend, est):
    det = {"none": False, "mean": "constant", "linear": "linear"}[detrend]
    kw = dict(fs=FS, window=window, nperseg=nperseg, noverlap=noverlap, detrend=det)
    pxx = pyy = pxy = 0
    nseg = 0
    for k in (1, 2):
        r = load("%s/run%d.csv" % (d, k))
        x, y = r["frame"], r["seat"]
        m = (len(x) - noverlap) // (nperseg - noverlap)
        f, a = signal.welch(x, **kw)
        _, b = signal.welch(y, **kw)
        _, c = signal.csd(x, y, **kw)
        pxx, pyy, pxy = pxx + m * a, pyy + m * b, pxy + m * c
        nseg += m
    pxx, pyy, pxy = pxx / nseg, pyy / nseg, pxy / nseg
    # Welch's equivalent number of averages, per run, summed
    w = signal.get_window(window, nperseg)
    step = nperseg - noverlap
    nd = 0
    for k, n in ((1, 30000), (2, 21111)):
        K = (n - noverlap) // step
        s = 1.0
        for j in range(1, K):
            if j * step >= nperseg:
                break
            rho = np.dot(w[: nperseg - j * step], w[j * step:]) / np.dot(w, w)
            s += 2 * (1 - j / K) * rho ** 2
        nd += K / s
    coh = abs(pxy) ** 2 / (pxx * pyy)
    if est == "h1":
        H = pxy / pxx
    elif est == "h2":
        H = pyy / np.conj(pxy)
    else:
        H = (pyy - pxx + np.sqrt((pxx - pyy) ** 2 + 4 * abs(pxy) ** 2)) / (2 * np.conj(pxy))
    err = np.sqrt(1 - coh) / (np.sqrt(coh) * np.sqrt(2 * nd))
    got = load(out)
    bad = 0
    for i, fi in enumerate(got["freq_hz"]):
        k = int(round(fi / (FS / nperseg)))
        if abs(f[k] - fi) > 1e-9 * fi:
            print("FAIL: bin %g Hz is not scipy's %g" % (fi, f[k]))
            bad += 1
            continue
        want = {
            "transmissibility": abs(H[k]),
            "coherence": coh[k],
            "sd": err[k] * abs(H[k]),
            "phase_sd_deg": err[k] * 180 / np.pi,
        }
        for q, v in want.items():
            if abs(got[q][i] - v) > 1e-8 * abs(v) + 1e-14:
                print("FAIL: %s at %g Hz: wcfit %.12g, reference %.12g" % (q, fi, got[q][i], v))
                bad += 1
        ph = np.angle(H[k], deg=True)
        if abs((got["phase_deg"][i] - ph + 180) % 360 - 180) > 1e-7:
            print("FAIL: phase at %g Hz: wcfit %.12g, reference %.12g" % (fi, got["phase_deg"][i], ph))
            bad += 1
    p = load(psd)
    for i, fi in enumerate(p["freq_hz"]):
        k = int(round(fi / (FS / nperseg)))
        if abs(p["psd"][i] - pxx[k]) > 1e-9 * pxx[k]:
            print("FAIL: psd at %g Hz: wcfit %.12g, scipy %.12g" % (fi, p["psd"][i], pxx[k]))
            bad += 1
    if len(got["freq_hz"]) < 10:
        print("FAIL: only %d bins" % len(got["freq_hz"]))


if __name__ == "__main__":
    if sys.argv[1] == "make":
        make(sys.argv[2])
    else:
        check(sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5]), int(sys.argv[6]),
              sys.argv[7], sys.argv[8], sys.argv[9])
