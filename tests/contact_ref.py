#!/usr/bin/python3
"""contact_ref.py: an independent kerb descent for tests/contact.sh and
scripts/bench: the model read from its YAML files (python3-yaml), its
unilateral tyres integrated by scipy.integrate.solve_ivp (Radau) with
events, one contact state after another, over the closed-form envelope of
a wheel of radius R off a kerb of height H < 0 at x = 0:
    centre - R = sqrt(R^2 - x^2) - R  for 0 < x < sqrt(R^2 - (R + H)^2),
                 H after, 0 before.
Usage: contact_ref.py run MODEL H V L START T DT OUT_ROWS OUT_EVENTS
       contact_ref.py time MODEL H V L START T DT [METHOD RTOL ATOL]
           (prints the solve's seconds and the number of events; default
           Radau, 1e-8, 1e-11: the peer of scripts/bench, within about 1e-8
           m of the run mode's 1e-11)
"""
import math
import os
import sys
import time

import numpy as np
import yaml
from scipy.integrate import solve_ivp

G = 9.80665


def load(path, seen=None):
    """masses [(name, m)], links [dict] of path and its includes, in order."""
    with open(path) as f:
        doc = yaml.safe_load(f) or {}
    masses, links, obs = [], [], {}
    inc = doc.get("include", [])
    for p in [inc] if isinstance(inc, str) else inc:
        m, l, o = load(os.path.join(os.path.dirname(path), p))
        masses += m
        links += l
        obs.update(o)
    masses += [(d["name"], float(d["m"])) for d in doc.get("masses", [])]
    links += doc.get("links", [])
    obs.update(doc.get("observables", {}) or {})
    return masses, links, obs


class Model:
    def __init__(self, path):
        masses, links, _ = load(path)
        self.names = [m[0] for m in masses]
        idx = {n: i for i, n in enumerate(self.names)}
        n = self.n = len(masses)
        self.m = np.array([m[1] for m in masses])
        self.links = []
        for d in links:
            a, b = d["between"]
            if a == "ground":
                a, b = b, a
            if d.get("model", "kelvin") != "kelvin" or "stop" in d:
                raise SystemExit("contact_ref.py: kelvin links without stops only")
            self.links.append(dict(name=d["name"], a=idx[a], b=None if b == "ground" else idx[b],
                                   k=float(d.get("k", 0)), c=float(d.get("c", 0)),
                                   uni=d.get("contact") == "unilateral",
                                   R=float(d.get("radius", 0)), rear=d.get("input") == "rear"))
        # static equilibrium under gravity, every contact closed
        K = self.matrix("k", None)
        ys = np.linalg.solve(K, -G * self.m)
        for l in self.links:
            e = ys[l["a"]] - (ys[l["b"]] if l["b"] is not None else 0)
            on_a = -l["k"] * e
            l["sigma"] = 1.0 if on_a >= 0 else -1.0
            l["P"] = abs(on_a)

    def matrix(self, key, active):
        n = self.n
        A = np.zeros((n, n))
        for j, l in enumerate(self.links):
            if active is not None and l["uni"] and not active[j]:
                continue
            v, a, b = l[key], l["a"], l["b"]
            A[a, a] += v
            if b is not None:
                A[b, b] += v
                A[a, b] -= v
                A[b, a] -= v
        return A


def wheel(H, R, x):
    """the envelope of a wheel of radius R off a kerb H < 0 at 0, and d/dx."""
    if x <= 0:
        return 0.0, 0.0
    if R <= 0:
        return H, 0.0
    xs = math.sqrt(R * R - (R + H) ** 2)
    if x < xs:
        s = math.sqrt(R * R - x * x)
        return s - R, -x / s
    return H, 0.0


def run(md, H, V, L, start, T, dt, rtol=1e-11, atol=1e-14, method="Radau"):
    n = md.n
    ground = [j for j, l in enumerate(md.links) if l["b"] is None]

    def inputs(t):
        u, ud = {}, {}
        for j in ground:
            l = md.links[j]
            x = start + V * t - (L if l["rear"] else 0)
            h, s = wheel(H, l["R"], x)
            u[j], ud[j] = h, s * V
        return u, ud

    def forces(t, z, active):
        y, v = z[:n], z[n:]
        u, ud = inputs(t)
        F = np.zeros(n)
        Fl = []
        for j, l in enumerate(md.links):
            a, b = l["a"], l["b"]
            yb = u[j] if b is None else y[b]
            vb = ud[j] if b is None else v[b]
            d, dd = y[a] - yb, v[a] - vb
            f = l["P"] + l["sigma"] * (-l["k"] * d - l["c"] * dd)  # compressive
            spring = l["P"] + l["sigma"] * (-l["k"] * d)
            if l["uni"] and not active[j]:
                f_used = 0.0
            else:
                f_used = f
            Fl.append((f_used, spring, f))
            F[a] += l["sigma"] * (f_used - l["P"])
            if b is not None:
                F[b] -= l["sigma"] * (f_used - l["P"])
        return F, Fl

    def rhs(t, z, active):
        F, _ = forces(t, z, active)
        return np.concatenate([z[n:], F / md.m])

    uni = [j for j, l in enumerate(md.links) if l["uni"]]
    active = {j: True for j in range(len(md.links))}
    # kinks of the inputs: the edge and the envelope's end, per wheel
    kinks = set()
    for j in ground:
        l = md.links[j]
        x0 = start - (L if l["rear"] else 0)
        for xk in (0.0, math.sqrt(max(l["R"] ** 2 - (l["R"] + H) ** 2, 0)) if l["R"] > 0 else 0.0):
            tk = (xk - x0) / V
            if 0 < tk < T:
                kinks.add(tk)
    stops = sorted(kinks) + [T]
    times = np.arange(0, round(T / dt) + 1) * dt
    z = np.zeros(2 * n)
    t = 0.0
    rows, events = [], []
    rows.append((0.0, z[:n].copy(), [f[0] for f in forces(0.0, z, active)[1]]))
    out_i = 1
    while t < T - 1e-12:
        tend = min(s for s in stops if s > t + 1e-12)

        def mk(j):
            def ev(tt, zz, act):
                _, Fl = forces(tt, zz, active)
                f_used, spring, f = Fl[j]
                return min(spring, f) if not active[j] else f
            ev.terminal = True
            ev.direction = -1 if active[j] else 1
            return ev
        evs = [mk(j) for j in uni]
        sol = solve_ivp(rhs, (t, tend), z, method=method, events=evs, args=(active,),
                        rtol=rtol, atol=atol, dense_output=True)
        tstop = sol.t[-1]
        while out_i < len(times) and times[out_i] <= tstop + 1e-12:
            zz = sol.sol(min(times[out_i], tstop))
            _, Fl = forces(times[out_i], zz, active)
            rows.append((times[out_i], zz[:n].copy(), [f[0] for f in Fl]))
            out_i += 1
        if sol.status == 1:  # an event
            hit = [(sol.t_events[i][0], uni[i]) for i in range(len(uni)) if len(sol.t_events[i])]
            te0, j = min(hit)
            z = sol.y_events[uni.index(j)][0].copy()
            active[j] = not active[j]
            events.append((te0, md.links[j]["name"], "touch-down" if active[j] else "lift-off"))
            t = te0
        else:
            z = sol.y[:, -1].copy()
            t = tend
    return rows, events


def main():
    mode, path = sys.argv[1], sys.argv[2]
    H, V, L, start, T, dt = map(float, sys.argv[3:9])
    md = Model(path)
    opts = {}
    if mode == "time":
        a = sys.argv[9:12]
        opts = dict(method=a[0] if a else "Radau", rtol=float(a[1]) if len(a) > 1 else 1e-8,
                    atol=float(a[2]) if len(a) > 2 else 1e-11)
    t0 = time.perf_counter()
    rows, events = run(md, H, V, L, start, T, dt, **opts)
    t1 = time.perf_counter()
    if mode == "time":
        print("%.4f %d" % (t1 - t0, len(events)))
        return
    with open(sys.argv[9], "w") as f:
        f.write("time_s," + ",".join("%s_disp_m" % m for m in md.names) + "," +
                ",".join("%s_force_n" % l["name"] for l in md.links) + "\n")
        for tt, y, fl in rows:
            f.write("%.12g," % tt + ",".join("%.15g" % v for v in y) + "," +
                    ",".join("%.15g" % v for v in fl) + "\n")
    with open(sys.argv[10], "w") as f:
        f.write("time_s,link,event\n")
        for e in events:
            f.write("%.15g,%s,%s\n" % e)


if __name__ == "__main__":
    main()
