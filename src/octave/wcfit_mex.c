/* wcfit_mex.c: the MEX gateway of wcfit for Octave and MATLAB: one model's
 * peaks, FRF and modes from the library's plain-array calls (calc.h), so
 * the numbers are the library's, as the command line prints them.  The
 * .m files beside it (wcfit_peaks, wcfit_frf, wcfit_modes) are its faces:
 *
 *   wcfit_mex('peaks', MODEL, FMIN, FMAX, DF, SETS)      struct array
 *   wcfit_mex('frf', MODEL, FREQ_HZ, SERIES, SETS)       complex column
 *   wcfit_mex('modes', MODEL, SETS)                      [freq_hz, shapes]
 *   wcfit_mex('damped', MODEL, SETS)                     struct array
 *
 * SETS: a cell {PATH, VALUE, PATH, VALUE, ...} applied as --set does.
 * Written to the MEX API with separate real and imaginary parts (Octave's
 * mkoctfile --mex; MATLAB's mex -R2017b). */
#include "mex.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "wcfit.h"

static void fail(const char *what)
{
    mexErrMsgIdAndTxt("wcfit:error", "wcfit: %s: %s", what, wc_error_message());
}

/* A string argument into a new buffer (mxFree it). */
static char *str_arg(const mxArray *a, const char *what)
{
    if (!mxIsChar(a))
        mexErrMsgIdAndTxt("wcfit:input", "wcfit: %s must be a string", what);
    return mxArrayToString(a);
}

static double num_arg(const mxArray *a, const char *what)
{
    if (!mxIsDouble(a) || mxIsComplex(a) || mxGetNumberOfElements(a) != 1)
        mexErrMsgIdAndTxt("wcfit:input", "wcfit: %s must be a real number", what);
    return mxGetScalar(a);
}

/* The model file, with the cell {PATH, VALUE, ...} applied (sets may be
 * NULL or empty). */
static wc_model_t *open_model(const mxArray *file, const mxArray *sets)
{
    char *path = str_arg(file, "the model");
    wc_model_t *m = NULL;
    int status = wc_model_load(path, &m);
    mxFree(path);
    if (status)
        fail("loading the model");
    if (sets && !mxIsEmpty(sets)) {
        size_t n = mxGetNumberOfElements(sets);
        if (!mxIsCell(sets) || n % 2)
            mexErrMsgIdAndTxt("wcfit:input", "wcfit: the settings must be a cell {PATH, "
                                             "VALUE, ...}");
        for (size_t i = 0; i < n && !status; i += 2) {
            char *p = str_arg(mxGetCell(sets, i), "a setting's path");
            double v = num_arg(mxGetCell(sets, i + 1), "a setting's value");
            status = wc_model_set(m, p, v);
            mxFree(p);
        }
        if (status || (status = wc_model_check(m))) {
            char msg[1024];
            snprintf(msg, sizeof msg, "%s", wc_error_message());
            wc_model_free(m);
            mexErrMsgIdAndTxt("wcfit:input", "wcfit: %s", msg);
        }
    }
    return m;
}

static void peaks(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    (void) nlhs;
    if (nrhs < 5)
        mexErrMsgIdAndTxt("wcfit:input", "wcfit: peaks needs MODEL, FMIN, FMAX, DF");
    double fmin = num_arg(prhs[2], "fmin"), fmax = num_arg(prhs[3], "fmax"),
           df = num_arg(prhs[4], "df");
    wc_model_t *m = open_model(prhs[1], nrhs > 5 ? prhs[5] : NULL);
    size_t ns = wc_series_count(m);
    double *v = mxMalloc(3 * ns * sizeof *v);
    if (wc_calc_peaks(m, fmin, fmax, df, v, v + ns, v + 2 * ns)) {
        wc_model_free(m);
        fail("peaks");
    }
    static const char *fields[] = {"name", "peak", "freq_hz", "phase_deg"};
    plhs[0] = mxCreateStructMatrix(ns, 1, 4, fields);
    for (size_t s = 0; s < ns; s++) {
        mxSetField(plhs[0], s, "name", mxCreateString(wc_series_name(m, s)));
        for (int k = 0; k < 3; k++)
            mxSetField(plhs[0], s, fields[k + 1], mxCreateDoubleScalar(v[k * ns + s]));
    }
    mxFree(v);
    wc_model_free(m);
}

static void frf(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    (void) nlhs;
    if (nrhs < 4)
        mexErrMsgIdAndTxt("wcfit:input", "wcfit: frf needs MODEL, FREQ_HZ, SERIES");
    if (!mxIsDouble(prhs[2]) || mxIsComplex(prhs[2]))
        mexErrMsgIdAndTxt("wcfit:input", "wcfit: the frequencies must be real numbers");
    size_t n = mxGetNumberOfElements(prhs[2]);
    char *name = str_arg(prhs[3], "the series");
    wc_model_t *m = open_model(prhs[1], nrhs > 4 ? prhs[4] : NULL);
    size_t s = wc_series_find(m, name);
    if (s == WC_NONE) {
        char msg[256];
        snprintf(msg, sizeof msg, "no series '%.64s' in the model", name);
        mxFree(name);
        wc_model_free(m);
        mexErrMsgIdAndTxt("wcfit:input", "wcfit: %s", msg);
    }
    mxFree(name);
    plhs[0] = mxCreateDoubleMatrix(n, 1, mxCOMPLEX);
    if (wc_calc_frf(m, s, NULL, mxGetPr(prhs[2]), n, mxGetPr(plhs[0]), mxGetPi(plhs[0]))) {
        wc_model_free(m);
        fail("frf");
    }
    wc_model_free(m);
}

static void modes(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    wc_model_t *m = open_model(prhs[1], nrhs > 2 ? prhs[2] : NULL);
    size_t cap = wc_series_count(m), nm = 0; /* the masses and more */
    double *f = mxMalloc(cap * sizeof *f), *U = mxMalloc(cap * cap * sizeof *U);
    if (wc_calc_modes(m, cap, f, U, &nm)) {
        wc_model_free(m);
        fail("modes");
    }
    plhs[0] = mxCreateDoubleMatrix(nm, 1, mxREAL);
    memcpy(mxGetPr(plhs[0]), f, nm * sizeof *f);
    if (nlhs > 1) { /* shapes(i, j): mass i in mode j (column-major) */
        plhs[1] = mxCreateDoubleMatrix(nm, nm, mxREAL);
        double *o = mxGetPr(plhs[1]);
        for (size_t j = 0; j < nm; j++)
            for (size_t i = 0; i < nm; i++)
                o[j * nm + i] = U[i * cap + j];
    }
    mxFree(f);
    mxFree(U);
    wc_model_free(m);
}

static void damped(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    (void) nlhs;
    wc_model_t *m = open_model(prhs[1], nrhs > 2 ? prhs[2] : NULL);
    size_t cap = 2 * wc_series_count(m), count = 0;
    double *v = mxMalloc(3 * cap * sizeof *v);
    int status = wc_calc_damped(m, cap, v, v + cap, v + 2 * cap, &count);
    if (status == WC_EINPUT && count > cap) { /* it says how many there are */
        cap = count;
        v = mxRealloc(v, 3 * cap * sizeof *v);
        status = wc_calc_damped(m, cap, v, v + cap, v + 2 * cap, &count);
    }
    if (status) {
        wc_model_free(m);
        fail("damped modes");
    }
    static const char *fields[] = {"natural_hz", "damping_ratio", "damped_hz"};
    plhs[0] = mxCreateStructMatrix(count, 1, 3, fields);
    for (size_t j = 0; j < count; j++)
        for (int k = 0; k < 3; k++)
            mxSetField(plhs[0], j, fields[k], mxCreateDoubleScalar(v[k * cap + j]));
    mxFree(v);
    wc_model_free(m);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    static int ready;
    if (!ready) {
        wc_init();
        ready = 1;
    }
    if (nrhs < 2)
        mexErrMsgIdAndTxt("wcfit:input", "wcfit: usage: wcfit_mex(WHAT, MODEL, ...)");
    char *what = str_arg(prhs[0], "what");
    void (*fn)(int, mxArray *[], int, const mxArray *[]) =
        !strcmp(what, "peaks") ? peaks : !strcmp(what, "frf") ? frf
        : !strcmp(what, "modes") ? modes : !strcmp(what, "damped") ? damped : NULL;
    mxFree(what);
    if (!fn)
        mexErrMsgIdAndTxt("wcfit:input", "wcfit: unknown computation (peaks, frf, modes, "
                                         "damped)");
    fn(nlhs, plhs, nrhs, prhs);
}
