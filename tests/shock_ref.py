#!/usr/bin/python3
# shock_ref.py: the independent reference of tests/shocks.sh: ISO 2631-5's
# spinal response by scipy.signal.lsim (a state-space integration in the
# time domain of Formula (1) times the conditioning's Butterworth filters,
# from rest, on the record less its mean and padded with as many zeros),
# then Formula (3) on its positive runs.
#   shock_ref.py make FILE      a 4 s recording at 2048 Hz of three half-sine
#                               bumps on +1 g (# sample_rate_hz, seat)
#   shock_ref.py dz FILE        prints Dz
import sys

import numpy as np
from scipy import signal

FS = 2048.0


def quad(w, z):  # 1 + 2 z s / w + (s / w)^2, highest power first
    return np.array([1 / w ** 2, 2 * z / w, 1.0])


def system():
    num, den = quad(34.0, 0.35), np.array([1.0])
    for w, z in ((31, 0.21), (230, 0.88), (260, 0.80), (320, 0.40), (380, 0.75), (420, 0.65)):
        den = np.polymul(den, quad(w, z))
    wh, wl = 2 * np.pi * 0.01, 2 * np.pi * 80
    num = np.polymul(num, [1.0, 0.0, 0.0])  # high-pass: s^2 / (s^2 + sqrt2 wh s + wh^2)
    den = np.polymul(den, [1.0, np.sqrt(2) * wh, wh ** 2])
    for q in (np.cos(np.pi / 8), np.cos(3 * np.pi / 8)):  # low-pass, 4th order
        den = np.polymul(den, quad(wl, q))
    return signal.lti(num, den)


def make(path):
    t = np.arange(int(4 * FS)) / FS
    x = np.full(t.size, 9.81)
    for t0, a in ((0.5, 30.0), (1.7, 45.0), (2.9, 20.0)):
        m = (t >= t0) & (t < t0 + 0.05)
        x[m] += a * np.sin(np.pi * (t[m] - t0) / 0.05)
    with open(path, "w") as f:
        f.write("# source: tests/shock_ref.py: three half-sine bumps of 50 ms on 1 g\n")
        f.write("# sample_rate_hz: %g\nseat\n" % FS)
        for v in x:
            f.write("%.17g\n" % v)


def dz(path):
    x = np.array([float(l) for l in open(path) if l.strip() and not l[0] in "#s"])
    x = np.concatenate([x - x.mean(), np.zeros(x.size)])
    t = np.arange(x.size) / FS
    _, y, _ = signal.lsim(system(), x, t)
    y = y[: x.size // 2]
    pos = np.concatenate([[False], y > 0, [False]])
    starts = np.nonzero(~pos[:-1] & pos[1:])[0]
    ends = np.nonzero(pos[:-1] & ~pos[1:])[0]
    peaks = np.array([y[a:b].max() for a, b in zip(starts, ends)])
    print("%.12g %d" % (1.07 * np.sum(peaks ** 6) ** (1 / 6), peaks.size))


if __name__ == "__main__":
    {"make": make, "dz": dz}[sys.argv[1]](sys.argv[2])
