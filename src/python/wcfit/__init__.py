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
    r = m.fit("curve.csv", ci="profile")  # as wcfit fit; r.report(), r.params
    t = m.sweep([("cushion.k", 1e4, 1e6, 50, "log"), ("cushion.c", 1e2, 1e4, 50, "log")])
"""

import ctypes
import ctypes.util
import math
import os

import numpy as np

__all__ = ["Model", "FitResult", "FitParam", "WcfitError", "library_path", "__version__"]

WC_OK, WC_EFAIL, WC_EINPUT = 0, 1, 2
_WC_NONE = ctypes.c_size_t(-2).value  # model.h's WC_NONE: no index (a lookup failed)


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
    ("wc_model_drive_mass", ctypes.c_int, [_vp, ctypes.c_char_p, ctypes.POINTER(_vp)]),
    ("wc_model_free", None, [_vp]),
    ("wc_model_get", ctypes.c_int, [_vp, ctypes.c_char_p, _dp]),
    ("wc_model_set", ctypes.c_int, [_vp, ctypes.c_char_p, _d]),
    ("wc_model_check", ctypes.c_int, [_vp]),
    ("wc_model_save", ctypes.c_int, [_vp, ctypes.c_char_p, ctypes.c_char_p]),
    ("wc_series_count", _sz, [_vp]),
    ("wc_series_name", ctypes.c_char_p, [_vp, _sz]),
    ("wc_series_find", _sz, [_vp, ctypes.c_char_p]),
    ("wc_calc_frf", ctypes.c_int, [_vp, _sz, ctypes.c_char_p, _dp, _sz, _dp, _dp]),
    ("wc_calc_peaks", ctypes.c_int, [_vp, _d, _d, _d, _dp, _dp, _dp]),
    ("wc_calc_apparent_mass", ctypes.c_int, [_vp, ctypes.c_char_p, _dp, _sz, _dp, _dp]),
    ("wc_calc_modes", ctypes.c_int, [_vp, _sz, _dp, _dp, ctypes.POINTER(_sz)]),
    ("wc_calc_damped", ctypes.c_int, [_vp, _sz, _dp, _dp, _dp, ctypes.POINTER(_sz)]),
    ("wc_data_load", ctypes.c_int, [ctypes.c_char_p, ctypes.POINTER(_vp)]),
    ("wc_data_new", ctypes.c_int, [ctypes.c_char_p, _dp, _dp, _dp, _sz, ctypes.POINTER(_vp)]),
    ("wc_data_free", None, [_vp]),
    ("wc_calc_fit_alloc", ctypes.c_int, [_vp, _vp, _sz, ctypes.POINTER(_vp)]),
    ("wc_calc_fit_free", None, [_vp]),
    ("wc_calc_fit_add", ctypes.c_int, [_vp, ctypes.c_char_p, _d, _d]),
    ("wc_calc_fit_intervals", ctypes.c_int, [_vp, ctypes.c_char_p, _sz, ctypes.c_ulong]),
    ("wc_count_check", ctypes.c_int, [_d, _d, _d, ctypes.c_char_p, ctypes.POINTER(_sz)]),
    ("wc_calc_fit_run", ctypes.c_int, [_vp, _sz]),
    ("wc_calc_fit_np", _sz, [_vp]),
    ("wc_calc_fit_path", ctypes.c_char_p, [_vp, _sz]),
    ("wc_calc_fit_series", _sz, [_vp]),
    ("wc_calc_fit_stat", _d, [_vp, ctypes.c_char_p]),
    ("wc_calc_fit_param", _d, [_vp, _sz, ctypes.c_char_p]),
    ("wc_calc_fit_corr", _d, [_vp, _sz, _sz]),
    ("wc_calc_fit_curve", ctypes.c_int, [_vp, ctypes.c_int, _dp]),
    ("wc_calc_fit_model", _vp, [_vp]),
    ("wc_calc_fit_measured", _sz, [_vp, _dp, _dp, _sz]),
    ("wc_calc_sweep_alloc", ctypes.c_int, [_vp, ctypes.POINTER(_vp)]),
    ("wc_calc_sweep_free", None, [_vp]),
    ("wc_calc_sweep_axis", ctypes.c_int, [_vp, ctypes.c_char_p, _d, _d, _sz, ctypes.c_int]),
    ("wc_calc_sweep_series", ctypes.c_int, [_vp, _sz]),
    ("wc_calc_sweep_grid", ctypes.c_int, [_vp, _d, _d, _d]),
    ("wc_calc_sweep_peak_grid", None, [_vp, ctypes.c_int]),
    ("wc_calc_sweep_run", ctypes.c_int, [_vp, _sz]),
    ("wc_calc_sweep_npoints", _sz, [_vp]),
    ("wc_calc_sweep_ncolumns", _sz, [_vp]),
    ("wc_calc_sweep_column", ctypes.c_char_p, [_vp, _sz]),
    ("wc_calc_sweep_values", _dp, [_vp]),
    ("wc_calc_sweep_sample", ctypes.c_int, [_vp, ctypes.c_char_p, _sz, ctypes.c_ulong]),
    ("wc_calc_sweep_ride", ctypes.c_int, [_vp, ctypes.c_void_p]),
    ("wc_calc_sens_alloc", ctypes.c_int, [_vp, ctypes.c_char_p, _sz, ctypes.c_ulong,
                                          ctypes.POINTER(_vp)]),
    ("wc_calc_sens_free", None, [_vp]),
    ("wc_calc_sens_sweep", _vp, [_vp]),
    ("wc_calc_sens_boot", ctypes.c_int, [_vp, _sz]),
    ("wc_calc_sens_run", ctypes.c_int, [_vp, _sz]),
    ("wc_calc_sens_nquantities", _sz, [_vp]),
    ("wc_calc_sens_quantity", ctypes.c_char_p, [_vp, _sz]),
    ("wc_calc_sens_naxes", _sz, [_vp]),
    ("wc_calc_sens_parameter", ctypes.c_char_p, [_vp, _sz]),
    ("wc_calc_sens_index", _d, [_vp, _sz, _sz, ctypes.c_char_p]),
    ("wc_calc_sens_variance", _d, [_vp, _sz]),
    ("wc_calc_design_alloc", ctypes.c_int, [_vp, ctypes.c_char_p, ctypes.POINTER(_vp)]),
    ("wc_calc_design_free", None, [_vp]),
    ("wc_calc_design_param", ctypes.c_int, [_vp, ctypes.c_char_p, _d, _d, ctypes.c_int]),
    ("wc_calc_design_constraint", ctypes.c_int, [_vp, ctypes.c_char_p]),
    ("wc_calc_design_ride", ctypes.c_int, [_vp, ctypes.c_void_p]),
    ("wc_calc_design_grid", ctypes.c_int, [_vp, _d, _d, _d]),
    ("wc_calc_design_search", ctypes.c_int, [_vp, ctypes.c_char_p, _sz, ctypes.c_ulong]),
    ("wc_calc_design_run", ctypes.c_int, [_vp]),
    ("wc_calc_design_np", _sz, [_vp]),
    ("wc_calc_design_path", ctypes.c_char_p, [_vp, _sz]),
    ("wc_calc_design_value", _d, [_vp, _sz, ctypes.c_char_p]),
    ("wc_calc_design_nconstraints", _sz, [_vp]),
    ("wc_calc_design_constraint_name", ctypes.c_char_p, [_vp, _sz]),
    ("wc_calc_design_constraint_value", _d, [_vp, _sz, ctypes.c_char_p]),
    ("wc_calc_design_stat", _d, [_vp, ctypes.c_char_p]),
    ("wc_calc_design_method", ctypes.c_char_p, [_vp]),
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


def _count(v, what, lo, hi):
    """v as a count from lo to hi, checked by the library as the command line
    checks it (-1 or nan refused as such, not wrapped into a huge size)."""
    out = _sz(0)
    try:
        fv = float(v)
    except (TypeError, ValueError):
        raise WcfitError(WC_EINPUT, "%s must be a whole number, got %r" % (what, v)) from None
    _check(_lib.wc_count_check(fv, float(lo), float(hi), what.encode(), ctypes.byref(out)))
    return out.value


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

    def drive(self, mass):
        """A new model with mass's motion prescribed (wcfit --drive MASS): its
        equation goes, its links drive the rest, and every mass's series is
        over it (head over a driven seat: the seat-to-head transmissibility)."""
        h = _vp()
        _check(_lib.wc_model_drive_mass(self._h, str(mass).encode(), ctypes.byref(h)))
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

    def write(self, path, comment=None):
        """Writes the model with its current values as one self-contained
        YAML file (no includes) that Model reads back to the same values,
        headed by the comment lines, if given; atomically (a temporary file
        renamed over path).  A file this process read, the model's own
        file among them, is refused."""
        _check(_lib.wc_model_save(self._h, os.fsencode(path),
                                  comment.encode() if comment else None))

    @property
    def series(self):
        """The series' names: every mass (over the ground input), then
        every observable."""
        n = _lib.wc_series_count(self._h)
        return [_lib.wc_series_name(self._h, i).decode() for i in range(n)]

    def _series_index(self, name):
        i = _lib.wc_series_find(self._h, name.encode())
        if i == _WC_NONE:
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
        return (re + 1j * im).reshape(f.shape)  # the frequencies' shape

    def apparent_mass(self, freq_hz, method="direct"):
        """The apparent mass at the input (the driven mass of a driven
        model), kg, complex, at freq_hz: force over acceleration, sum m_i Y_i,
        as wcfit frf --apparent-mass."""
        f = np.ascontiguousarray(np.atleast_1d(np.asarray(freq_hz, dtype=float)))
        re, im = np.empty(f.size), np.empty(f.size)
        _check(_lib.wc_calc_apparent_mass(self._h, method.encode(), _ptr(f), f.size, _ptr(re),
                                          _ptr(im)))
        return (re + 1j * im).reshape(f.shape)

    def impedance(self, freq_hz, method="direct"):
        """The driving-point impedance at the input, N s/m, complex: force
        over velocity, i 2 pi f times the apparent mass."""
        f = np.atleast_1d(np.asarray(freq_hz, dtype=float))
        return 2j * np.pi * f * self.apparent_mass(f, method)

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


class FitParam:
    """One fitted parameter: value, stderr (nan without a covariance),
    start, lower and upper bounds (0 and inf: unbounded), at_bound,
    identifiable, and intervals {1: (lo, hi), 2: ..., 3: ...} at 1, 2, 3
    sigma (empty without ci; an end held at a bound is in at_limit)."""

    def __init__(self, path, get, levels):
        self.path = path
        for k in ("value", "stderr", "start", "lower", "upper"):
            setattr(self, k, get(k))
        self.at_bound = bool(get("at_bound"))
        self.identifiable = bool(get("identifiable"))
        self.intervals, self.at_limit = {}, {}
        for level in range(1, levels + 1):
            lo, hi = get("lo%d" % level), get("hi%d" % level)
            if not (math.isnan(lo) and math.isnan(hi)):
                self.intervals[level] = (lo, hi)
                self.at_limit[level] = (bool(get("at_lo%d" % level)), bool(get("at_hi%d" % level)))

    def __repr__(self):
        return "FitParam(%s = %.10g +/- %.3g)" % (self.path, self.value, self.stderr)


class FitResult:
    """What Model.fit found (the numbers wcfit fit prints): params (a dict
    of FitParam by path, in fit order), corr (correlations, numpy array in
    that order), stats (converged, iterations, nfev, n, chi2_fitted, the
    goodness of fit of |T| after the fit: epsilon, rmse, mae, r2, chi2,
    chi2_red, aic, bic, and before it as NAME_before; peak data: peak,
    peak_freq_hz, ..._before,
    peak_matched), epsilon, converged, series, ci (the intervals' method
    or None), before and after (the model's |T| at the data's frequencies;
    None for peak data), freq_hz and measured (the data), and model (the
    fitted Model, the data's context applied)."""

    _STATS = ["converged", "iterations", "nfev", "njev", "n", "chi2_fitted", "epsilon", "rmse",
              "mae", "r2", "chi2", "chi2_red", "aic", "bic", "epsilon_before", "rmse_before",
              "mae_before", "r2_before", "chi2_before", "chi2_red_before", "aic_before",
              "bic_before", "peak_freq_hz", "peak", "peak_freq_hz_before", "peak_before",
              "peak_matched"]

    def __init__(self, h, series, ci, freq_hz, measured, kind):
        np_ = _lib.wc_calc_fit_np(h)
        self.series, self.ci, self.kind = series, ci, kind
        self.freq_hz, self.measured = freq_hz, measured
        self.params = {}
        for j in range(np_):
            path = _lib.wc_calc_fit_path(h, j).decode()
            self.params[path] = FitParam(
                path, lambda k, j=j: _lib.wc_calc_fit_param(h, j, k.encode()), 3)
        self.corr = np.array([[_lib.wc_calc_fit_corr(h, i, j) for j in range(np_)]
                              for i in range(np_)]).reshape(np_, np_)
        self.stats = {}
        for k in self._STATS:
            v = _lib.wc_calc_fit_stat(h, k.encode())
            if not math.isnan(v):
                self.stats[k] = int(v) if k in ("converged", "iterations", "nfev", "njev", "n",
                                                "peak_matched") else v
        self.converged = bool(self.stats.get("converged", 0))
        self.epsilon = self.stats.get("epsilon", float("nan"))
        self.before = self.after = None
        if kind == "curve":
            n = self.stats["n"]
            self.before, self.after = np.empty(n), np.empty(n)
            _check(_lib.wc_calc_fit_curve(h, 0, _ptr(self.before)))
            _check(_lib.wc_calc_fit_curve(h, 1, _ptr(self.after)))
        c = _vp()
        _check(_lib.wc_model_copy(_lib.wc_calc_fit_model(h), ctypes.byref(c)))
        self.model = Model(_handle=c)

    def __repr__(self):
        return "FitResult(%s, epsilon %.6g, %s)" % (
            ", ".join("%s = %.6g" % (p, q.value) for p, q in self.params.items()),
            self.epsilon, "converged" if self.converged else "not converged")

    def report(self, min_correl=0.1):
        """A text report in the manner of lmfit's fit_report: statistics,
        variables with standard errors, correlations above min_correl, and
        the intervals (with ci)."""
        st, out = self.stats, []
        out.append("[[Fit Statistics]]")
        out.append("    # series           = %s" % self.series)
        for label, key in [("# function evals", "nfev"), ("# iterations", "iterations")]:
            if key in st:
                out.append("    %-18s = %d" % (label, st[key]))
        out.append("    %-18s = %s" % ("# data points", "a peak (2 numbers)" if self.kind == "peak"
                                       else st.get("n", len(self.measured))))
        out.append("    %-18s = %d" % ("# variables", len(self.params)))
        out.append("    %-18s = %s" % ("converged", "yes" if self.converged else "no"))
        for label, key in [("chi-square", "chi2"), ("reduced chi-square", "chi2_red"),
                           ("Akaike info crit", "aic"), ("Bayesian info crit", "bic"),
                           ("R-squared", "r2"), ("RMSE", "rmse"), ("epsilon (eq. 36)", "epsilon")]:
            if key in st:
                before = st.get(key + "_before")
                out.append("    %-18s = %.12g%s" % (label, st[key], "" if before is None
                                                    else "  (before: %.12g)" % before))
        if self.kind == "peak":
            out.append("    %-18s = %.12g at %.12g Hz (before: %.12g at %.12g Hz)%s" % (
                "peak", st["peak"], st["peak_freq_hz"], st["peak_before"],
                st["peak_freq_hz_before"], "" if st.get("peak_matched") else ", not reached"))
        out.append("[[Variables]]")
        for p in self.params.values():
            err = ""
            if not math.isnan(p.stderr):
                err = " +/- %.6g (%.2f%%)" % (p.stderr, 100 * abs(p.stderr / p.value))
            note = " (at a bound)" if p.at_bound else ""
            out.append("    %s:  %.12g%s (init = %.12g)%s" % (p.path, p.value, err, p.start,
                                                             note))
        pairs = [(abs(self.corr[i, j]), i, j) for i in range(len(self.params))
                 for j in range(i + 1, len(self.params)) if not math.isnan(self.corr[i, j])]
        pairs = sorted((c for c in pairs if c[0] >= min_correl), reverse=True)
        if pairs:
            names = list(self.params)
            out.append("[[Correlations]] (unreported correlations are < %.3f)" % min_correl)
            for _, i, j in pairs:
                out.append("    C(%s, %s) = %+.4f" % (names[i], names[j], self.corr[i, j]))
        if self.ci:
            out.append("[[Confidence intervals]] (%s)" % self.ci)
            out.append("    %-14s %14s %14s %14s %14s %14s %14s" % (
                "", "-3sigma", "-2sigma", "-1sigma", "+1sigma", "+2sigma", "+3sigma"))
            for p in self.params.values():
                iv = p.intervals
                cells = [iv[l][0] if l in iv else float("nan") for l in (3, 2, 1)] + \
                        [iv[l][1] if l in iv else float("nan") for l in (1, 2, 3)]
                out.append("    %-14s " % p.path + " ".join("%14.8g" % c for c in cells))
        return "\n".join(out)


def _data_handle(data):
    """A library data handle from a path, or (freq_hz, T[, sd]) arrays."""
    h = _vp()
    if isinstance(data, (str, bytes, os.PathLike)):
        _check(_lib.wc_data_load(os.fsencode(data), ctypes.byref(h)))
        return h
    cols = [np.asarray(c, dtype=float) for c in data]
    if any(c.ndim != 1 for c in cols):
        raise WcfitError(WC_EINPUT, "data: freq_hz, T and sd are one-dimensional arrays, got "
                         "shapes %s" % ", ".join(str(c.shape) for c in cols))
    cols = [np.ascontiguousarray(c) for c in cols]
    if len(cols) not in (2, 3) or any(c.size != cols[0].size for c in cols):
        raise WcfitError(WC_EINPUT, "data: expected a file or (freq_hz, T[, sd]) arrays of "
                         "one length")
    sd = _ptr(cols[2]) if len(cols) == 3 else None
    _check(_lib.wc_data_new(b"data", _ptr(cols[0]), _ptr(cols[1]), sd, cols[0].size,
                            ctypes.byref(h)))
    return h


def _fit(self, data, params=None, bounds=None, series=None, ci=None, boot=1000, seed=1,
         threads=0):
    """Fits params (paths; None: cushion.k and cushion.c) to data (a data
    file, as wcfit fit reads it, or (freq_hz, T[, sd]) arrays) as wcfit fit
    does: in log space, within bounds (a dict of path: (lo, hi); the
    command line's defaults for cushion.k and cushion.c), on series (a
    name; None: the data's '# observable:', else the model's first
    observable), from this model's values (which stay as they are: the
    result holds the fitted model).  ci: None, "covariance", "profile" or
    "bootstrap" (boot replicates from seed) for intervals at 1, 2 and 3
    sigma; threads: 0 for one per core (the same numbers on any).  Returns
    a FitResult; raises WcfitError as wcfit fit reports errors (a curve
    fit that does not converge returns converged False)."""
    d = _data_handle(data)
    h = _vp()
    try:
        s = _WC_NONE if series is None else self._series_index(series)
        _check(_lib.wc_calc_fit_alloc(self._h, d, s, ctypes.byref(h)))
        for p in params or []:
            lo, hi = (bounds or {}).get(p, (0.0, 0.0))
            _check(_lib.wc_calc_fit_add(h, p.encode(), float(lo), float(hi)))
        for p in bounds or {}:
            if p not in (params or []):
                raise WcfitError(WC_EINPUT, "bound for %s, which is not a fitted parameter "
                                 "(add it to params)" % p)
        _check(_lib.wc_calc_fit_intervals(h, ci.encode() if ci else None,
                                          _count(boot, "boot", 1, 10000000),
                                          _count(seed, "seed", 1, 4294967295)))
        _check(_lib.wc_calc_fit_run(h, threads))
        name = _lib.wc_series_name(self._h, _lib.wc_calc_fit_series(h)).decode()
        n = _lib.wc_calc_fit_measured(h, None, None, 0)
        freq, meas = np.empty(n), np.empty(n)
        _lib.wc_calc_fit_measured(h, _ptr(freq), _ptr(meas), n)
        kind = "peak" if _lib.wc_calc_fit_stat(h, b"peak_data") == 1 else "curve"
        return FitResult(h, name, ci, freq, meas, kind)
    finally:
        if h:
            _lib.wc_calc_fit_free(h)
        _lib.wc_data_free(d)


Model.fit = _fit




class _RideRequest(ctypes.Structure):
    """ride.h's wc_ride_request_t."""
    _fields_ = [("road", ctypes.c_char), ("speed", _d), ("psd", ctypes.c_char_p),
                ("weighting", ctypes.c_char_p), ("observable", ctypes.c_char_p),
                ("wheelbase", _d), ("duration", _d), ("fmin", _d), ("fmax", _d),
                ("npts", _sz)]


def _ride(road, speed, psd, weighting, observable, wheelbase, duration):
    """The ride request of the keyword arguments, or None when neither a
    road nor a PSD is given (then the others must not be)."""
    if road is None and psd is None:
        if weighting is not None or wheelbase or duration is not None or speed is not None:
            raise WcfitError(WC_EINPUT, "weighting, wheelbase, duration and speed are for ride "
                             "quantities: give road='A'..'H' with speed, or psd=FILE")
        return None
    if road is not None and (not isinstance(road, str) or len(road) != 1):
        raise WcfitError(WC_EINPUT, "road: an ISO 8608 class 'A' to 'H', not %r" % (road,))
    enc = lambda t: None if t is None else str(t).encode()
    return _RideRequest(road.encode() if road else b"\0", float(speed or 0),
                        None if psd is None else os.fsencode(psd),
                        enc(weighting), enc(observable), float(wheelbase or 0),
                        float(duration or 0), 0.0, 0.0, 0)


def _axis_range(ax):
    """(path, lo, hi) or (path, lo, hi, "log") -> path, lo, hi, logscale."""
    if len(ax) not in (3, 4) or (len(ax) == 4 and ax[3] not in ("log", "lin")):
        raise WcfitError(WC_EINPUT, "a range is (path, lo, hi) or (path, lo, hi, 'log'), not %r"
                         % (ax,))
    return ax[0].encode(), float(ax[1]), float(ax[2]), int(len(ax) == 4 and ax[3] == "log")


def _table(h):
    """A calc sweep's table as a numpy structured array."""
    n, nc = _lib.wc_calc_sweep_npoints(h), _lib.wc_calc_sweep_ncolumns(h)
    names = [_lib.wc_calc_sweep_column(h, j).decode() for j in range(nc)]
    v = np.ctypeslib.as_array(_lib.wc_calc_sweep_values(h), shape=(n, nc)).copy()
    out = np.empty(n, dtype=[(c, float) for c in names])
    for j, c in enumerate(names):
        out[c] = v[:, j]
    return out


def _sweep_setup(self, h, series, fmin, fmax, df, ride):
    for name in [series] if isinstance(series, str) else (series or []):
        _check(_lib.wc_calc_sweep_series(h, self._series_index(name)))
    _check(_lib.wc_calc_sweep_grid(h, fmin, fmax, df))
    if ride is not None:
        _check(_lib.wc_calc_sweep_ride(h, ctypes.byref(ride)))


def _sweep(self, vary, series=None, fmin=0.5, fmax=15.0, df=0.05, peak="refined", threads=0,
           design=None, seed=1, road=None, speed=None, psd=None, weighting=None,
           observable=None, wheelbase=0.0, duration=None):
    """The sweep wcfit sweep runs.  vary: a list of axes, (path, lo, hi, n)
    or (path, lo, hi, n, "log") on the axes' grid, the first varying
    slowest; with design=("lhs" | "random" | "sobol" | "morris", N) the
    points are that design's (N samples, base samples or trajectories, from
    seed) and an axis is (path, lo, hi[, "log"]).  series: a name or a list
    of them (None: every observable); the peaks over fmin..fmax Hz on a grid
    of step df, refined (peak "refined") or the raw grid maxima ("grid");
    threads 0 for one per core (the same numbers on any).  Ride columns
    (seat_percent and every mass's MASS_wrms_ms2, m/s^2) with road ("A" to
    "H") and speed (m/s), or psd (a PSD file), and weighting (default "Wk";
    "none"), observable (SEAT's seat and frame; default the first),
    wheelbase (m), duration (s).  Returns a numpy structured array, one row
    per point, with the command line's columns: the axes' paths, then
    SERIES_peak, SERIES_freq_hz, SERIES_phase_deg per series, then f1_hz
    (the lowest undamped natural frequency), then the ride columns."""
    if peak not in ("refined", "grid"):
        raise WcfitError(WC_EINPUT, "peak: expected 'refined' or 'grid', got %r" % (peak,))
    ride = _ride(road, speed, psd, weighting, observable, wheelbase, duration)
    h = _vp()
    _check(_lib.wc_calc_sweep_alloc(self._h, ctypes.byref(h)))
    try:
        if design is not None:
            if len(design) != 2:
                raise WcfitError(WC_EINPUT, "design: (name, N), not %r" % (design,))
            _check(_lib.wc_calc_sweep_sample(h, str(design[0]).encode(), int(design[1]), seed))
        for ax in vary:
            if design is not None and design[0] != "grid":
                path, lo, hi, lg = _axis_range(ax)
                _check(_lib.wc_calc_sweep_axis(h, path, lo, hi, 1, lg))
                continue
            if len(ax) not in (4, 5) or (len(ax) == 5 and ax[4] not in ("log", "lin")):
                raise WcfitError(WC_EINPUT, "an axis is (path, lo, hi, n) or (path, lo, hi, n, "
                                 "'log'), not %r" % (ax,))
            _check(_lib.wc_calc_sweep_axis(h, ax[0].encode(), float(ax[1]), float(ax[2]),
                                           int(ax[3]), len(ax) == 5 and ax[4] == "log"))
        _sweep_setup(self, h, series, fmin, fmax, df, ride)
        _lib.wc_calc_sweep_peak_grid(h, peak == "grid")
        _check(_lib.wc_calc_sweep_run(h, threads))
        return _table(h)
    finally:
        _lib.wc_calc_sweep_free(h)


Model.sweep = _sweep


class SensResult:
    """A sensitivity study's indices: table, a numpy structured array with
    a row per (quantity, parameter) and the command line's CSV columns
    (quantity, parameter, then S1, S1_lo, S1_hi, ST, ST_lo, ST_hi for Sobol,
    or mu, mu_star, sigma for Morris); quantities and parameters, the names;
    variance, each quantity's variance over the design (Sobol); runs, the
    design's points with every quantity (as Model.sweep returns them);
    method, n, seed."""

    def __init__(self, table, quantities, parameters, variance, runs, method, n, seed):
        self.table, self.quantities, self.parameters = table, quantities, parameters
        self.variance, self.runs, self.method, self.n, self.seed = variance, runs, method, n, seed

    def index(self, quantity, parameter, name):
        """One index (e.g. "ST") of quantity with respect to parameter."""
        row = self.table[(self.table["quantity"] == quantity) &
                         (self.table["parameter"] == parameter)]
        if len(row) != 1:
            raise KeyError("%s, %s: not in this study" % (quantity, parameter))
        return float(row[name][0])

    def __repr__(self):
        return "<wcfit.SensResult %s, %d quantities x %d parameters>" % (
            self.method, len(self.quantities), len(self.parameters))


def _sensitivity(self, vary, method="sobol", n=None, seed=1, boot=1000, series=None, fmin=0.5,
                 fmax=15.0, df=0.05, threads=0, road=None, speed=None, psd=None,
                 weighting=None, observable=None, wheelbase=0.0, duration=None):
    """Sobol indices (method "sobol": Saltelli's design of n base samples,
    default 1024, first order by Saltelli 2010, total by Jansen, 95 %
    intervals from boot bootstrap resamplings) or Morris screening ("morris":
    n trajectories, default 50) of every sweep quantity over the axes vary,
    each (path, lo, hi) or (path, lo, hi, "log"), as wcfit sensitivity
    computes them; series, grid, threads and the ride input as for
    Model.sweep.  A quantity constant over the design has NaN indices.
    Returns a SensResult."""
    ride = _ride(road, speed, psd, weighting, observable, wheelbase, duration)
    h = _vp()
    _check(_lib.wc_calc_sens_alloc(self._h, str(method).encode(), int(n or 0), seed,
                                   ctypes.byref(h)))
    try:
        sw = _lib.wc_calc_sens_sweep(h)
        for ax in vary:
            path, lo, hi, lg = _axis_range(ax)
            _check(_lib.wc_calc_sweep_axis(sw, path, lo, hi, 1, lg))
        _sweep_setup(self, sw, series, fmin, fmax, df, ride)
        _check(_lib.wc_calc_sens_boot(h, int(boot)))
        _check(_lib.wc_calc_sens_run(h, threads))
        nq, na = _lib.wc_calc_sens_nquantities(h), _lib.wc_calc_sens_naxes(h)
        qs = [_lib.wc_calc_sens_quantity(h, q).decode() for q in range(nq)]
        ps = [_lib.wc_calc_sens_parameter(h, a).decode() for a in range(na)]
        names = (["S1", "S1_lo", "S1_hi", "ST", "ST_lo", "ST_hi"] if method == "sobol"
                 else ["mu", "mu_star", "sigma"])
        width = max([len(t) for t in qs + ps] + [1])
        table = np.empty(nq * na, dtype=[("quantity", "U%d" % width),
                                         ("parameter", "U%d" % width)] +
                         [(k, float) for k in names])
        for q in range(nq):
            for a in range(na):
                row = table[q * na + a]
                row["quantity"], row["parameter"] = qs[q], ps[a]
                for k in names:
                    row[k] = _lib.wc_calc_sens_index(h, q, a, k.encode())
        variance = {qs[q]: _lib.wc_calc_sens_variance(h, q) for q in range(nq)}
        n_used = (_lib.wc_calc_sweep_npoints(sw) // (na + (2 if method == "sobol" else 1)))
        return SensResult(table, qs, ps, variance, _table(sw), method, n_used, seed)
    finally:
        _lib.wc_calc_sens_free(h)


Model.sensitivity = _sensitivity


class DesignResult:
    """A design's optimum: params (path -> optimum), start (path -> the
    model's value), bounds (path -> (lower, upper)), objective, constraints
    (name -> (value, bound, "<=" or ">=", active)), feasible, violation,
    evaluations, starts_run, optima, best_start, method, closed_form."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def report(self):
        """The optimum as text."""
        lines = ["wcfit design: minimize %s (%s%s)" % (
            self.minimize, self.method,
            ", derivatives in closed form" if self.closed_form else ""),
            "starts: %d run, %d distinct optima, %d evaluations; best from start %d" % (
                self.starts_run, self.optima, self.evaluations, self.best_start), "",
            "%-24s %14s %14s %14s %14s" % ("parameter", "start", "optimum", "lower", "upper")]
        for p, v in self.params.items():
            lo, hi = self.bounds[p]
            lines.append("%-24s %14.6g %14.8g %14.6g %14.6g" % (p, self.start[p], v, lo, hi))
        lines += ["", "%-32s %14.10g" % ("objective", self.objective)]
        for c, (v, b, op, act) in self.constraints.items():
            lines.append("%-32s %14.10g   %s %g%s" % (c, v, op, b, "  (active)" if act else ""))
        lines.append("feasible" if self.feasible else
                     "not feasible (violation %.3g)" % self.violation)
        return "\n".join(lines)

    def __repr__(self):
        return "<wcfit.DesignResult %s = %.6g at %s>" % (self.minimize, self.objective,
                                                         self.params)


def _design(self, params, minimize, constraints=(), method=None, starts=None, seed=1,
            fmin=0.5, fmax=15.0, df=0.05, road=None, speed=None, psd=None, weighting=None,
            observable=None, wheelbase=0.0, duration=None):
    """The parameters that minimise the objective minimize ("Q" or
    "W*Q+W*Q...", as wcfit design --minimize) within their ranges, params
    a list of (path, lo, hi) or (path, lo, hi, "log"), under constraints
    ("Q<=B" or "Q>=B" strings), as wcfit design finds them: the search by
    method ("sqp", "simplex"; None: by the quantities) from starts starts
    (None: adaptive, up to 8) of seed; the peak grid fmin..fmax Hz by df;
    the ride input as for Model.sweep (needed by ride quantities such as
    seat_wrms_ms2).  Returns a DesignResult."""
    ride = _ride(road, speed, psd, weighting, observable, wheelbase, duration)
    h = _vp()
    _check(_lib.wc_calc_design_alloc(self._h, str(minimize).encode(), ctypes.byref(h)))
    try:
        for ax in params:
            path, lo, hi, lg = _axis_range(ax)
            _check(_lib.wc_calc_design_param(h, path, lo, hi, lg))
        for c in [constraints] if isinstance(constraints, str) else constraints:
            _check(_lib.wc_calc_design_constraint(h, str(c).encode()))
        if ride is not None:
            _check(_lib.wc_calc_design_ride(h, ctypes.byref(ride)))
        _check(_lib.wc_calc_design_grid(h, fmin, fmax, df))
        _check(_lib.wc_calc_design_search(h, None if method is None else str(method).encode(),
                                          int(starts or 0), seed))
        _check(_lib.wc_calc_design_run(h))
        val = lambda j, w: _lib.wc_calc_design_value(h, j, w.encode())
        stat = lambda name: _lib.wc_calc_design_stat(h, name.encode())
        paths = [_lib.wc_calc_design_path(h, j).decode() for j in range(_lib.wc_calc_design_np(h))]
        cons = {}
        for k in range(_lib.wc_calc_design_nconstraints(h)):
            cv = lambda w: _lib.wc_calc_design_constraint_value(h, k, w.encode())
            cons[_lib.wc_calc_design_constraint_name(h, k).decode()] = (
                cv("value"), cv("bound"), "<=" if cv("upper") else ">=", bool(cv("active")))
        return DesignResult(
            minimize=str(minimize), params={p: val(j, "optimum") for j, p in enumerate(paths)},
            start={p: val(j, "start") for j, p in enumerate(paths)},
            bounds={p: (val(j, "lower"), val(j, "upper")) for j, p in enumerate(paths)},
            objective=stat("objective"), constraints=cons, feasible=bool(stat("feasible")),
            violation=stat("violation"), evaluations=int(stat("evaluations")),
            starts_run=int(stat("starts_run")), optima=int(stat("optima")),
            best_start=int(stat("best_start")), closed_form=bool(stat("closed_form")),
            method=_lib.wc_calc_design_method(h).decode())
    finally:
        _lib.wc_calc_design_free(h)


Model.design = _design


# ---- recordings -------------------------------------------------------------

class _EstimateOpts(ctypes.Structure):
    """estimate.h's wc_estimate_opts_t."""
    _fields_ = [("window", ctypes.c_char_p), ("detrend", ctypes.c_char_p),
                ("estimator", ctypes.c_char_p), ("segment_s", _d), ("resolution_hz", _d),
                ("overlap", _d), ("fmin", _d), ("fmax", _d), ("min_coherence", _d),
                ("all_bins", ctypes.c_int)]


class _EstimateInfo(ctypes.Structure):
    """estimate.h's wc_estimate_info_t (the method tables by their names)."""
    _fields_ = [("fs", _d), ("averages", _d), ("df", _d), ("nperseg", _sz), ("noverlap", _sz),
                ("segments", _sz), ("step", _sz), ("win", ctypes.POINTER(ctypes.c_char_p)),
                ("det", ctypes.POINTER(ctypes.c_char_p)),
                ("est", ctypes.POINTER(ctypes.c_char_p))]


for name, res, args in [
    ("wc_recording_open", ctypes.c_int, [ctypes.c_char_p, _vp, ctypes.c_uint,
                                         ctypes.POINTER(_vp)]),
    ("wc_recording_new", ctypes.c_int, [ctypes.c_char_p, _d, ctypes.c_char_p, _sz,
                                        ctypes.POINTER(ctypes.c_char_p), _sz, _dp,
                                        ctypes.POINTER(_vp)]),
    ("wc_recording_free", None, [_vp]),
    ("wc_estimate_make", ctypes.c_int, [ctypes.POINTER(_vp), _sz, ctypes.c_char_p,
                                        ctypes.POINTER(ctypes.c_char_p), _sz,
                                        ctypes.POINTER(_EstimateOpts), ctypes.POINTER(_vp)]),
    ("wc_estimate_free", None, [_vp]),
    ("wc_estimate_info", ctypes.POINTER(_EstimateInfo), [_vp]),
    ("wc_estimate_rows", _sz, [_vp, _sz]),
    ("wc_estimate_column", _dp, [_vp, _sz, ctypes.c_int]),
    ("wc_estimate_counts", None, [_vp, _sz, ctypes.POINTER(_sz), ctypes.POINTER(_sz),
                                  ctypes.POINTER(_sz)]),
    ("wc_estimate_psd", _sz, [_vp, ctypes.POINTER(_dp), ctypes.POINTER(_dp)]),
]:
    f = getattr(_lib, name)
    f.restype = res
    f.argtypes = args

_EST_COLUMNS = ("freq_hz", "transmissibility", "sd", "phase_deg", "phase_sd_deg", "coherence")


class Estimate:
    """Transmissibility estimated from recordings, as wcfit estimate writes
    it: responses (channel name -> a numpy structured array with the data
    file's columns freq_hz, transmissibility, sd, phase_deg, phase_sd_deg,
    coherence), counts (name -> bins in range, dropped, floored), psd (the
    input's one-sided PSD: freq_hz and psd arrays), and what the spectra
    were: fs, segments, averages (equivalent independent), nperseg,
    noverlap, df, window, detrend, estimator."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def data(self, response=None):
        """(freq_hz, T, sd) of a response (the only one by default), as
        Model.fit takes data."""
        if response is None:
            if len(self.responses) != 1:
                raise WcfitError(WC_EINPUT, "several responses: name one (%s)"
                                 % ", ".join(self.responses))
            response = next(iter(self.responses))
        t = self.responses[response]
        return t["freq_hz"].copy(), t["transmissibility"].copy(), t["sd"].copy()

    def __repr__(self):
        return "<wcfit.Estimate %s over %d segments (%.4g averages) at %.6g Hz bins>" % (
            ", ".join(self.responses), self.segments, self.averages, self.df)


class _RecOpts(ctypes.Structure):
    """wc_rec_opts_t: how a recording file is read."""
    _fields_ = [("names", ctypes.POINTER(ctypes.c_char_p)), ("nnames", _sz),
                ("full_scale", _d), ("units", ctypes.c_char_p), ("rate_hz", _d),
                ("skip", _sz), ("have_skip", ctypes.c_int)]


def _recording(run, units=None, rate=None, skip=None):
    """A recording handle from a path (read with units, rate, skip as
    wcfit's --units, --rate, --skip) or a dict {"rate_hz", "channels":
    {name: samples}, "units"}."""
    h = _vp()
    if isinstance(run, dict):
        names = list(run.get("channels", {}))
        if not names:
            raise WcfitError(WC_EINPUT, "a recording given as a dict has 'rate_hz' and "
                             "'channels' {name: samples}")
        chans = [np.asarray(run["channels"][n], dtype=float) for n in names]
        for n, c in zip(names, chans):
            if c.ndim != 1:
                raise WcfitError(WC_EINPUT, "channel %s: a channel's samples are a "
                                 "one-dimensional array, got shape %s" % (n, c.shape))
        if len({c.size for c in chans}) > 1:
            raise WcfitError(WC_EINPUT, "the channels have different lengths: %s" % ", ".join(
                "%s %d" % (n, c.size) for n, c in zip(names, chans)))
        x = np.ascontiguousarray(np.vstack(chans))
        arr = (ctypes.c_char_p * len(names))(*[str(n).encode() for n in names])
        units = run.get("units")
        _check(_lib.wc_recording_new(str(run.get("name", "<arrays>")).encode(),
                                     float(run.get("rate_hz", 0)),
                                     None if units is None else str(units).encode(), len(names),
                                     arr, x.shape[1], _ptr(x), ctypes.byref(h)))
    else:
        o = _RecOpts(None, 0, 0.0, None if units is None else str(units).encode(),
                     0.0 if rate is None else float(rate),
                     0 if skip is None else _count(skip, "skip", 0, 1e9), int(skip is not None))
        _check(_lib.wc_recording_open(os.fsencode(run), ctypes.byref(o), 1, ctypes.byref(h)))
    return h


def estimate(runs, input, response, window=None, detrend=None, estimator=None, segment=None,
             resolution=None, overlap=None, fmin=None, fmax=None, min_coherence=0.0,
             all_bins=False, units=None, rate=None, skip=None):
    """Transmissibility of each response channel over the input channel
    from one or more runs, as wcfit estimate computes it: runs a list of
    recordings, each a file (CSV or a sound file) or a dict {"rate_hz": fs,
    "channels": {name: samples}, "units": "m/s^2"}; response a channel name
    or a list; window ("hann", "hamming", "boxcar", "flattop"), detrend
    ("none", "mean", "linear"), estimator ("h1", "h2", "hv"), segment (s)
    or resolution (Hz; default 0.25 Hz), overlap (default 0.5), fmin, fmax
    (Hz), min_coherence, all_bins as its options; units, rate (Hz) and skip
    (lines before the header) read files as --units, --rate and --skip do.
    Returns an Estimate."""
    if isinstance(runs, (str, bytes, os.PathLike, dict)):
        runs = [runs]
    resp = [response] if isinstance(response, str) else list(response)
    enc = lambda t: None if t is None else str(t).encode()
    opts = _EstimateOpts(enc(window), enc(detrend), enc(estimator), float(segment or 0),
                         float(resolution or 0), 0.5 if overlap is None else float(overlap),
                         float(fmin or 0), float(fmax or 0), float(min_coherence),
                         int(bool(all_bins)))
    hs, e = [], _vp()
    try:
        for r in runs:
            hs.append(_recording(r, units, rate, skip))
        arr = (_vp * len(hs))(*hs)
        names = (ctypes.c_char_p * len(resp))(*[str(n).encode() for n in resp])
        _check(_lib.wc_estimate_make(arr, len(hs), str(input).encode(), names, len(resp),
                                     ctypes.byref(opts), ctypes.byref(e)))
        info = _lib.wc_estimate_info(e).contents
        out, counts = {}, {}
        for j, name in enumerate(resp):
            n = _lib.wc_estimate_rows(e, j)
            t = np.empty(n, dtype=[(c, float) for c in _EST_COLUMNS])
            for c, col in enumerate(_EST_COLUMNS):
                t[col] = np.ctypeslib.as_array(_lib.wc_estimate_column(e, j, c), shape=(n,))
            out[name] = t
            a, b, c = _sz(), _sz(), _sz()
            _lib.wc_estimate_counts(e, j, ctypes.byref(a), ctypes.byref(b), ctypes.byref(c))
            counts[name] = (a.value, b.value, c.value)
        pf, pp = _dp(), _dp()
        npsd = _lib.wc_estimate_psd(e, ctypes.byref(pf), ctypes.byref(pp))
        psd = {"freq_hz": np.ctypeslib.as_array(pf, shape=(npsd,)).copy() if npsd else
               np.empty(0), "psd": np.ctypeslib.as_array(pp, shape=(npsd,)).copy() if npsd else
               np.empty(0)}
        return Estimate(responses=out, counts=counts, psd=psd, fs=info.fs,
                        segments=info.segments, averages=info.averages, nperseg=info.nperseg,
                        noverlap=info.noverlap, df=info.df, window=info.win[0].decode(),
                        detrend=info.det[0].decode(), estimator=info.est[0].decode())
    finally:
        _lib.wc_estimate_free(e)
        for h in hs:
            _lib.wc_recording_free(h)
