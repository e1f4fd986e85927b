"""The Python package against the command line: every number equals what
wcfit prints, to its last printed digit (%.12g).  Run by tests/python.sh
(make check) with $WCFIT (the command line), $WCFIT_LIB (the library) and
$WCFIT_TOP (the source tree)."""

import csv
import io
import math
import os
import subprocess
import threading

import numpy as np
import pytest

import wcfit

TOP = os.environ.get("WCFIT_TOP", os.path.join(os.path.dirname(__file__), "..", "..", ".."))
MODEL = os.path.join(TOP, "params", "foam.yaml")
WCFIT = os.environ.get("WCFIT", "wcfit")


def cli(*args):
    out = subprocess.run([WCFIT, *args, "--format", "csv"], check=True,
                         capture_output=True, text=True).stdout
    rows = [r for r in csv.reader(io.StringIO(out)) if r and not r[0].startswith("#")]
    return rows[0], rows[1:]


def g(v):
    return "%.12g" % v


def test_peaks_equal_the_command_line():
    m = wcfit.Model(MODEL)
    pk = m.peaks()
    hdr, rows = cli("peaks", MODEL)
    assert [r[0] for r in rows] == list(pk["name"])
    for r, p in zip(rows, pk):
        assert (r[1], r[2], r[3]) == (g(p["peak"]), g(p["freq_hz"]), g(p["phase_deg"]))


def test_set_and_get():
    m = wcfit.Model(MODEL)
    assert m.get("cushion.k") == 183200
    m.set("cushion.k", 1.2e5)
    assert m.get("cushion.k") == 1.2e5
    hdr, rows = cli("peaks", MODEL, "--set", "cushion.k=120000")
    pk = m.peaks()
    assert [r[1] for r in rows] == [g(v) for v in pk["peak"]]
    c = m.copy()
    c.set("cushion.k", 183200)
    assert m.get("cushion.k") == 1.2e5 and c.get("cushion.k") == 183200


def test_frf_equals_the_command_line():
    m = wcfit.Model(MODEL)
    hdr, rows = cli("frf", MODEL, "--fmin", "0.5", "--fmax", "15", "--df", "0.25")
    f = np.array([float(r[0]) for r in rows])
    T = m.frf(f)
    for name in m.series:
        mag = [r[hdr.index(name + "_mag")] for r in rows]
        ph = [r[hdr.index(name + "_phase_deg")] for r in rows]
        assert mag == [g(v) for v in np.abs(T[name])], name
        assert ph == [g(v) for v in np.angle(T[name], deg=True)], name
    # the modal method: the same to 1e-10
    Tm = m.frf(f, "seat_transmissibility", method="modal")
    assert np.max(np.abs(Tm - T["seat_transmissibility"]) / np.abs(Tm)) < 1e-10


def test_modes_equal_the_command_line():
    m = wcfit.Model(MODEL)
    f, U = m.modes()
    hdr, rows = cli("modes", MODEL)
    assert [r[1] for r in rows] == [g(v) for v in f]
    for j, r in enumerate(rows):
        assert r[2:] == [g(v) for v in U[:, j]]
    d = m.damped_modes()
    hdr, rows = cli("modes", MODEL, "--damped")
    assert [r[2] for r in rows] == [g(v) for v in d["natural_hz"]]
    assert [r[3] for r in rows] == [g(v) for v in d["damping_ratio"]]
    assert [r[4] for r in rows] == [g(v) for v in d["damped_hz"]]


def test_errors_carry_the_library_message():
    with pytest.raises(wcfit.WcfitError) as e:
        wcfit.Model(os.path.join(TOP, "no_such_model.yaml"))
    assert "no_such_model.yaml" in str(e.value) and e.value.status == 2
    with pytest.raises(wcfit.WcfitError) as e:
        wcfit.Model.from_yaml("masses: [{name: a, m: -1}]\n", name="bad.yaml")
    assert str(e.value).startswith("bad.yaml:1:")
    m = wcfit.Model(MODEL)
    with pytest.raises(wcfit.WcfitError) as e:
        m.get("cushion.q")
    assert "cushion.q" in str(e.value)
    with pytest.raises(wcfit.WcfitError):
        m.set("cushion.k", -1)
    with pytest.raises(wcfit.WcfitError):
        m.frf([1.0, 0.0], "seat")
    with pytest.raises(wcfit.WcfitError):
        m.frf([1.0], "no_such_series")


def test_undamped_is_infinite():
    m = wcfit.Model.from_yaml("masses: [{name: seat, m: 2}]\n"
                              "links: [{name: s, between: [seat, ground], k: 4000}]\n")
    pk = m.peaks()
    assert math.isinf(pk["peak"][0]) and math.isnan(pk["phase_deg"][0])
    assert abs(pk["freq_hz"][0] - math.sqrt(2000) / (2 * math.pi)) < 1e-9


def test_version_is_the_command_lines():
    out = subprocess.run([WCFIT, "--version"], check=True, capture_output=True,
                         text=True).stdout
    assert wcfit.__version__ in out


def test_threads_get_what_one_thread_gets():
    m = wcfit.Model(MODEL)
    want = m.peaks()
    got = [None] * 4

    def work(i):
        got[i] = m.peaks()

    th = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in th:
        t.start()
    for t in th:
        t.join()
    for r in got:
        assert r.tobytes() == want.tobytes()
