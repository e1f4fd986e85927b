#!/bin/sh
# kerb.sh: a kerb descent of params/foam_contact.yaml (5 cm at 1 m/s, the
# caster leaving the edge and landing, the 24 in rear wheel rolling down)
# against tests/contact_ref.py: the model read on its own from its YAML
# files and integrated by scipy's solve_ivp (Radau, rtol 1e-11) with
# events over the closed-form envelopes.  Every contact change, every
# mass's displacement and every link's force at every output time.
# Skipped (77) without python3-scipy and python3-yaml, unless
# WCFIT_REQUIRE_SCIPY=1.
set -u
. "${top_srcdir:?}/tests/lib.sh"
py=/usr/bin/python3
need "python3-scipy and python3-yaml" "${WCFIT_REQUIRE_SCIPY:-0}" "$py" -c 'import scipy, yaml'
model="$top_srcdir/params/foam_contact.yaml"
"$py" "$top_srcdir/tests/contact_ref.py" run "$model" -0.05 1 0.4 -0.4048 2 0.001 "$tmp/ref.csv" "$tmp/ref_ev.csv" || bad "contact_ref.py"
expect "kerb descent" 0 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --start -0.4048 --duration 2 --events "$tmp/ev.csv"
# the same contact changes, each within 1e-6 s
[ "$(cut -d, -f2,3 "$tmp/ev.csv")" = "$(cut -d, -f2,3 "$tmp/ref_ev.csv")" ] && ok || bad "events: $(cat "$tmp/ev.csv") vs $(cat "$tmp/ref_ev.csv")"
paste -d, "$tmp/ev.csv" "$tmp/ref_ev.csv" | awk -F, 'NR > 1 { d = $1 - $4; if (d < 0) d = -d; if (d > 1e-6) { print; exit 1 } }' && ok || bad "event times"
# every output time: displacements within 1e-7 m, forces within 0.05 N (of ~1000 N)
"$py" - "$tmp/out" "$tmp/ref.csv" <<'PY' && ok || bad "rows differ from solve_ivp's"
import sys
import numpy as np
a = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
b = np.genfromtxt(sys.argv[2], delimiter=",", names=True)
assert len(a) == len(b), (len(a), len(b))
worst = {}
for name in b.dtype.names[1:]:
    d = np.abs(a[name] - b[name])
    tol = 1e-7 if name.endswith("_disp_m") else 0.05
    worst[name] = d.max()
    if d.max() > tol:
        i = int(d.argmax())
        sys.exit("%s at %g s: wcfit %.12g, solve_ivp %.12g" % (name, b["time_s"][i], a[name][i], b[name][i]))
print("kerb.sh: worst displacement %.2g m, force %.2g N" % (
    max(v for k, v in worst.items() if k.endswith("_disp_m")),
    max(v for k, v in worst.items() if k.endswith("_force_n"))), file=sys.stderr)
PY
finish
