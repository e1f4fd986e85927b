"""wcfit: lumped-parameter wheelchair-occupant vibration models from Python.

A thin layer over the C library libwcfit (its plain-array calls, calc.h):
the numbers are the library's, the same as the wcfit command line prints.
The library is found from $WCFIT_LIB (a path to libwcfit.so), else by the
system's linker search (an installed libwcfit.so.0).  Library calls release
the GIL, so threads run them in parallel.

    import wcfit
    m = wcfit.Model("params/foam.yaml")
    m.set("cushion.k", 1.2e5)
    pk = m.peaks()                      # numpy structured array, one row per series
    T = m.frf([1.0, 2.0, 3.0], "seat_transmissibility")   # complex numpy array
"""

import ctypes
import ctypes.util
import os

import numpy as np

__all__ = ["Model", "WcfitError", "library_path", "__version__"]

WC_OK, WC_EFAIL, WC_EINPUT = 0, 1, 2


class WcfitError(Exception):
    """A library error: .status is WC_EINPUT (2, bad input) or WC_EFAIL
    (1, numerical failure); the message is the library's."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status


def _load():
    path = os.environ.get("WCFIT_LIB") or ctypes.util.find_library("wcfit") or "libwcfit.so.0"
    try:
        lib = ctypes.CDLL(path)
    except OSError as e:
        raise ImportError(
            "wcfit: cannot load the C library (%s): install wcfit (make install) or set "
            "WCFIT_LIB to the path of libwcfit.so" % e) from None
    return path, lib


library_path, _lib = _load()

_vp, _sz, _d, _dp = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_double, ctypes.POINTER(ctypes.c_double)
for name, res, args in [
    ("wc_init", ctypes.c_int, []),
    ("wc_error_message", ctypes.c_char_p, []),
    ("wc_error_clear", None, []),
    ("wc_version", ctypes.c_char_p, []),
    ("wc_model_load", ctypes.c_int, [ctypes.c_char_p, ctypes.POINTER(_vp)]),
    ("wc_model_load_string", ctypes.c_int, [ctypes.c_char_p, ctypes.c_char_p, _sz,
                                            ctypes.POINTER(_vp)]),
    ("wc_model_copy", ctypes.c_int, [_vp, ctypes.POINTER(_vp)]),
    ("wc_model_free", None, [_vp]),
    ("wc_model_get", ctypes.c_int, [_vp, ctypes.c_char_p, _dp]),
    ("wc_model_set", ctypes.c_int, [_vp, ctypes.c_char_p, _d]),
    ("wc_model_check", ctypes.c_int, [_vp]),
    ("wc_series_count", _sz, [_vp]),
    ("wc_series_name", ctypes.c_char_p, [_vp, _sz]),
    ("wc_series_find", _sz, [_vp, ctypes.c_char_p]),
    ("wc_calc_frf", ctypes.c_int, [_vp, _sz, ctypes.c_char_p, _dp, _sz, _dp, _dp]),
    ("wc_calc_peaks", ctypes.c_int, [_vp, _d, _d, _d, _dp, _dp, _dp]),
    ("wc_calc_modes", ctypes.c_int, [_vp, _sz, _dp, _dp, ctypes.POINTER(_sz)]),
    ("wc_calc_damped", ctypes.c_int, [_vp, _sz, _dp, _dp, _dp, ctypes.POINTER(_sz)]),
]:
    f = getattr(_lib, name)
    f.restype = res
    f.argtypes = args
_lib.wc_init()
__version__ = _lib.wc_version().decode()


def _check(status):
    if status != WC_OK:
        msg = _lib.wc_error_message().decode("utf-8", "replace")
        _lib.wc_error_clear()
        raise WcfitError(status, msg)


def _ptr(a):
    return a.ctypes.data_as(_dp)


class Model:
    """A model loaded from a YAML file (or text: Model.from_yaml).  Values
    are read and changed by path, as --set names them: MASS.m, LINK.k,
    LINK.c, ground.amplitude, GROUP.body_mass, GROUP.scale_tissue."""

    def __init__(self, path=None, _handle=None):
        self._h = _vp()
        if _handle is not None:
            self._h = _handle
        else:
            _check(_lib.wc_model_load(os.fsencode(path), ctypes.byref(self._h)))

    @classmethod
    def from_yaml(cls, text, name="<string>"):
        """A model from YAML text (name: where messages say it is)."""
        b = text.encode()
        h = _vp()
        _check(_lib.wc_model_load_string(name.encode(), b, len(b), ctypes.byref(h)))
        return cls(_handle=h)

    def copy(self):
        """An independent copy (to change in another thread, say)."""
        h = _vp()
        _check(_lib.wc_model_copy(self._h, ctypes.byref(h)))
        return Model(_handle=h)

    def close(self):
        if self._h:
            _lib.wc_model_free(self._h)
            self._h = _vp()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def get(self, path):
        """The value at path (SI units)."""
        v = _d()
        _check(_lib.wc_model_get(self._h, path.encode(), ctypes.byref(v)))
        return v.value

    def set(self, path, value):
        """Sets path to value (checked as --set checks it)."""
        _check(_lib.wc_model_set(self._h, path.encode(), float(value)))
        _check(_lib.wc_model_check(self._h))

    @property
    def series(self):
        """The series' names: every mass (over the ground input), then
        every observable."""
        n = _lib.wc_series_count(self._h)
        return [_lib.wc_series_name(self._h, i).decode() for i in range(n)]

    def _series_index(self, name):
        i = _lib.wc_series_find(self._h, name.encode())
        if i >= _lib.wc_series_count(self._h):  # WC_NONE
            raise WcfitError(WC_EINPUT, "no series '%s' (the model has %s)"
                             % (name, ", ".join(self.series)))
        return i

    def frf(self, freq_hz, series=None, method="direct"):
        """T of a series (a name; None: every series) at the frequencies
        freq_hz (Hz): a complex array of len(freq_hz), or with series None
        a dict of them by name.  |T| and np.angle(T, deg=True) are the
        magnitude and phase wcfit frf prints."""
        f = np.ascontiguousarray(np.atleast_1d(np.asarray(freq_hz, dtype=float)))
        if series is None:
            return {s: self.frf(f, s, method) for s in self.series}
        re, im = np.empty(f.size), np.empty(f.size)
        _check(_lib.wc_calc_frf(self._h, self._series_index(series), method.encode(),
                                _ptr(f), f.size, _ptr(re), _ptr(im)))
        return re + 1j * im

    def peaks(self, fmin=0.5, fmax=15.0, df=0.01):
        """The peak of |T| of every series over fmin..fmax Hz (a grid of step
        df, refined as wcfit peaks refines it): a structured array with
        fields name, peak, freq_hz, phase_deg (peak inf and phase nan where
        an undamped resonance makes the series unbounded)."""
        names = self.series
        n = len(names)
        pk, f, ph = np.empty(n), np.empty(n), np.empty(n)
        _check(_lib.wc_calc_peaks(self._h, fmin, fmax, df, _ptr(pk), _ptr(f), _ptr(ph)))
        out = np.empty(n, dtype=[("name", "U64"), ("peak", float), ("freq_hz", float),
                                 ("phase_deg", float)])
        out["name"], out["peak"], out["freq_hz"], out["phase_deg"] = names, pk, f, ph
        return out

    def modes(self):
        """The undamped modes: (freq_hz, shapes), natural frequencies in Hz
        ascending and the mass-normalised shapes (kg^-1/2), shapes[i, j]
        mass i's in mode j."""
        cap = _lib.wc_series_count(self._h)  # at least the masses
        f, U, nm = np.empty(cap), np.empty((cap, cap)), _sz()
        _check(_lib.wc_calc_modes(self._h, cap, _ptr(f), _ptr(U), ctypes.byref(nm)))
        k = nm.value
        return f[:k].copy(), U[:k, :k].copy()

    def damped_modes(self):
        """The damped (state-space) modes in order of natural frequency, a
        conjugate pair once: a structured array with fields natural_hz,
        damping_ratio, damped_hz (0 and ratio 1 for a real pole)."""
        cap, n = 2 * max(_lib.wc_series_count(self._h), 1), _sz()
        while True:  # the library says how many there are when cap is short
            a, b, c = np.empty(cap), np.empty(cap), np.empty(cap)
            status = _lib.wc_calc_damped(self._h, cap, _ptr(a), _ptr(b), _ptr(c),
                                         ctypes.byref(n))
            if status == WC_EINPUT and n.value > cap:
                _lib.wc_error_clear()
                cap = n.value
                continue
            _check(status)
            break
        k = n.value
        out = np.empty(k, dtype=[("natural_hz", float), ("damping_ratio", float),
                                 ("damped_hz", float)])
        out["natural_hz"], out["damping_ratio"], out["damped_hz"] = a[:k], b[:k], c[:k]
        return out
