#!/usr/bin/python3
"""ratio_peaks.py: random lightly damped models and the independent peaks of
their ratio observables, for tests/ratio.sh.

  ratio_peaks.py make SEED DIR      writes DIR/mK.yaml (K = 0..) and
                                    DIR/mK.ref: per ratio series its largest
                                    |T| over [fmin, fmax] ('inf' where it is
                                    unbounded) and where
Each model: 5-20 masses on a random tree from the ground, a few extra links
(loops), stiffnesses log-uniform 1e3-1e6 N/m, masses 1-50 kg, damping ratios
log-uniform 1e-5-1e-2 per link, some links (leaves' among them) undamped.
The reference is independent of wcfit: the zeros of the denominator's
response are the finite eigenvalues of the Rosenbrock pencil of the
first-order model (scipy.linalg.eig on (A, B) of size 2n + 1), the |T| at
each zero's damped frequency is maximised by golden sections from the best
of 400 points over a few widths around it, and a log grid
of 20000 points covers the rest.
"""
import sys, os
import numpy as np
import scipy.linalg as sl

FMIN, FMAX = 0.5, 15.0


def make(rng):
    n = int(rng.integers(5, 21))
    m = rng.uniform(1, 50, n)
    links = []
    for i in range(n):  # a tree: each mass to ground or an earlier mass
        j = -1 if i == 0 or rng.random() < 0.15 else int(rng.integers(0, i))
        links.append((i, j))
    for _ in range(int(rng.integers(0, 3))):  # loops
        a, b = rng.choice(n, 2, replace=False)
        links.append((int(a), int(b)))
    K = np.zeros((n, n)); C = np.zeros((n, n)); kg = np.zeros(n); cg = np.zeros(n)
    out = []
    for t, (a, b) in enumerate(links):
        k = 10 ** rng.uniform(3, 6)
        mm = m[a] if b < 0 else min(m[a], m[b])
        zeta = 0.0 if rng.random() < 0.3 else 10 ** rng.uniform(-5, -2)
        c = float('%.6g' % (2 * zeta * np.sqrt(k * mm)))
        k = float('%.6g' % k)
        out.append((t, a, b, k, c))
        K[a, a] += k; C[a, a] += c
        if b < 0:
            kg[a] += k; cg[a] += c
        else:
            K[b, b] += k; C[b, b] += c
            K[a, b] -= k; K[b, a] -= k; C[a, b] -= c; C[b, a] -= c
    m = np.array([float('%.6g' % x) for x in m])
    obs = []
    for _ in range(int(rng.integers(3, 7))):
        a, b = rng.choice(n, 2, replace=False)
        obs.append((int(a), int(b)))
    return m, out, obs, K, C, kg, cg


def yaml(m, links, obs):
    s = ['masses:']
    s += ['  - {name: m%d, m: %r}' % (i, float(x)) for i, x in enumerate(m)]
    s.append('links:')
    for t, a, b, k, c in links:
        s.append('  - {name: l%d, between: [m%d, %s], k: %r, c: %r}' %
                 (t, a, 'ground' if b < 0 else 'm%d' % b, k, c))
    s.append('observables:')
    s += ['  r%d: {num: m%d, den: m%d}' % (j, a, b) for j, (a, b) in enumerate(obs)]
    return '\n'.join(s) + '\n'


def T(w, M, C, K, kg, cg, a, b):
    """|Y_a / Y_b| at w (rad/s; a scalar or an array)"""
    w = np.asarray(w, dtype=float)
    ws = w.reshape(-1, 1, 1)
    Z = K - ws * ws * M + 1j * ws * C
    F = (kg + 1j * ws[:, :, 0] * cg)[:, :, None]
    Y = np.linalg.solve(Z, F)[:, :, 0]
    r = np.abs(Y[:, a] / Y[:, b])
    return r.reshape(w.shape) if w.ndim else float(r[0])


def zeros(M, C, K, kg, cg, d):
    """finite zeros of Y_d: Rosenbrock [[Z(s), -F(s)], [e_d^T, 0]] in first
    order form x = [Y; s Y; u], size 2n + 1"""
    n = len(kg)
    N = 2 * n + 1
    A = np.zeros((N, N)); B = np.zeros((N, N))
    A[:n, n:2 * n] = np.eye(n); B[:n, :n] = np.eye(n)
    # M s^2 Y + C s Y + K Y - (kg + s cg) u = 0: rows n..2n-1
    A[n:2 * n, :n] = -K; A[n:2 * n, n:2 * n] = -C; A[n:2 * n, 2 * n] = kg
    B[n:2 * n, n:2 * n] = M; B[n:2 * n, 2 * n] = -cg
    A[2 * n, d] = 1.0  # Y_d = 0
    lam = sl.eig(A, B, right=False, homogeneous_eigvals=True)
    al, be = lam
    ok = np.abs(be) > 1e-12 * np.abs(al)
    return al[ok] / be[ok]


def golden(fun, lo, hi):
    """the maximum of a unimodal fun on [lo, hi] by golden sections to
    rounding (Kiefer 1953), and its value"""
    r = (np.sqrt(5) - 1) / 2
    x1, x2 = hi - r * (hi - lo), lo + r * (hi - lo)
    f1, f2 = fun(x1), fun(x2)
    while hi - lo > 4e-16 * hi:
        if f1 > f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - r * (hi - lo); f1 = fun(x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + r * (hi - lo); f2 = fun(x2)
    return (x1, f1) if f1 > f2 else (x2, f2)


def reference(M, C, K, kg, cg, a, b):
    wlo, whi = 2 * np.pi * FMIN, 2 * np.pi * FMAX
    f = np.geomspace(FMIN, FMAX, 20000)
    v0 = T(2 * np.pi * f, M, C, K, kg, cg, a, b)
    best = max(v0); bf = f[int(np.argmax(v0))]
    for s in zeros(M, C, K, kg, cg, b):
        wz = abs(s.imag)
        if not (wlo < wz < whi):
            continue
        zeta = -s.real / abs(s)
        if abs(zeta) < 1e-12:  # undamped: |T| unbounded unless num vanishes too
            Yv = T(wz, M, C, K, kg, cg, a, b)
            if Yv > 1e9:
                return float('inf'), wz / (2 * np.pi)
        h = max(abs(zeta), 1e-9) * wz * 20
        lo, hi = max(wlo, wz - h), min(whi, wz + h)
        ws = np.linspace(lo, hi, 401)
        vs = T(ws, M, C, K, kg, cg, a, b)
        i = int(np.argmax(vs))
        x, v = golden(lambda w: T(w, M, C, K, kg, cg, a, b), ws[max(i - 1, 0)],
                      ws[min(i + 1, 400)])
        if v > best:
            best, bf = v, x / (2 * np.pi)
    i = int(np.argmax(v0))
    if 0 < i < len(f) - 1:
        x, v = golden(lambda w: T(w, M, C, K, kg, cg, a, b), 2 * np.pi * f[i - 1],
                      2 * np.pi * f[i + 1])
        if v > best:
            best, bf = v, x / (2 * np.pi)
    return best, bf


def main():
    seed, d = int(sys.argv[2]), sys.argv[3]
    rng = np.random.default_rng(seed)
    k = 0
    while k < (int(sys.argv[4]) if len(sys.argv) > 4 else 20):
        m, links, obs, K, C, kg, cg = make(rng)
        M = np.diag(m)
        try:
            ref = [reference(M, C, K, kg, cg, a, b) for a, b in obs]
        except np.linalg.LinAlgError:
            continue  # a zero on an undamped mode: Z singular there
        with open(os.path.join(d, 'm%d.yaml' % k), 'w') as fp:
            fp.write(yaml(m, links, obs))
        with open(os.path.join(d, 'm%d.ref' % k), 'w') as fp:
            for j, (p, f) in enumerate(ref):
                fp.write('r%d %r %r\n' % (j, p, f))
        k += 1


if __name__ == '__main__':
    main()
