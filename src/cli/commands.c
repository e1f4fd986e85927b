/* commands.c: modes, frf and peaks: argument handling and reports.  The
 * computing is done by the modules; this file only wires and prints. */
#include "commands.h"

#include <gsl/gsl_complex_math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assemble.h"
#include "cli.h"
#include "csv.h"
#include "error.h"
#include "frf.h"
#include "grid.h"
#include "modes.h"
#include "file.h"
#include "peaks.h"

/* Everything a model command needs: its options (borrowed), model,
 * system, output. */
typedef struct {
    const wc_cli_t *cli;
    wc_model_t *model;
    wc_system_t *sys;
    wc_output_t out;
} session_t;

/* Loads the model of a one-model command and opens its output. */
static int session_open(session_t *s, const char *cmd, const wc_cli_t *cli)
{
    int status;
    memset(s, 0, sizeof *s);
    s->cli = cli;
    if (cli->npos != 1)
        return wc_error(WC_EINPUT, "%s: expected one MODEL file, got %zu "
                        "arguments (see wcfit %s --help)",
                        cmd, cli->npos, cmd);
    if ((status = wc_cli_model(cli, &s->model)) ||
        (status = wc_system_alloc(s->model, &s->sys)))
        return status;
    if ((status = wc_output_open(&s->out, cli->output)))
        return status;
    return WC_OK;
}

static int session_close(session_t *s, int status)
{
    status = wc_output_end(&s->out, status, status == WC_OK);
    wc_system_free(s->sys);
    wc_model_free(s->model);
    return status;
}

int wc_cmd_modes(wc_cli_t *cli)
{
    session_t s;
    wc_modes_t *modes = NULL;
    wc_damped_mode_t *dm = NULL;
    const char **hdr = NULL;
    int status = session_open(&s, "modes", cli);
    if (status)
        goto cleanup;
    size_t n = s.sys->n;
    FILE *fp = s.out.fp;
    int table = s.cli->format == WC_FORMAT_TABLE;
    if ((status = wc_modes_alloc(n, &modes)))
        goto cleanup;
    if (!s.cli->damped || table) {
        wc_csv_t w;
        if ((status = wc_modes_undamped(modes, s.sys)))
            goto cleanup;
        n = modes->nm; /* the masses (branch nodes are condensed out) */
        hdr = wc_malloc_n((n + 2), 1, sizeof *hdr);
        if (!hdr) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        hdr[0] = "mode";
        hdr[1] = "freq_hz";
        for (size_t i = 0; i < n; i++)
            hdr[i + 2] = wc_model_mass(s.model, i)->name;
        if (table)
            fputs("# undamped modes: natural frequency (Hz) and "
                  "mass-normalised shape (kg^-1/2)\n",
                  fp);
        wc_csv_begin(&w, fp, s.cli->format, n + 2, hdr);
        for (size_t j = 0; j < n; j++) {
            wc_csv_int(&w, (long) j + 1);
            wc_csv_num(&w, gsl_vector_get(modes->freq_hz, j));
            for (size_t i = 0; i < n; i++)
                wc_csv_num(&w, gsl_matrix_get(modes->U, i, j));
            wc_csv_end_row(&w);
        }
        if ((status = wc_csv_status(&w)))
            goto cleanup;
    }
    if (table && !s.cli->damped && s.sys->npot) {
        /* asked for (--damped) it is an error that says why */
        fputs("\n# damped modes: none (a fractional link, c (i w)^alpha, has no finite "
              "state; the undamped modes above are the relaxed model's)\n", fp);
    } else if (table && !s.cli->damped && n > WC_MODES_TABLE_DAMPED_MAX) {
        /* the 2n state matrix's eigenproblem costs about 170 s at n = 1000:
           asked for, not implied */
        fprintf(fp, "\n# damped modes: not computed for %zu masses (more than %d); "
                "--damped computes them\n", n, WC_MODES_TABLE_DAMPED_MAX);
    } else if (s.cli->damped || table) {
        static const char *const dh[] = {"mode",      "kind",
                                         "natural_hz", "damping_ratio",
                                         "damped_hz", "real_per_s",
                                         "imag_per_s"};
        wc_csv_t w;
        size_t count;
        if ((status = wc_modes_damped(modes, s.sys)))
            goto cleanup;
        dm = wc_malloc_n(2, s.sys->n, sizeof *dm);
        if (!dm) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        wc_modes_damped_summary(modes, dm, &count);
        if (table)
            fputs("\n# damped modes (state space): under = complex pair, "
                  "over = real pole\n",
                  fp);
        wc_csv_begin(&w, fp, s.cli->format, 7, dh);
        for (size_t j = 0; j < count; j++) {
            wc_csv_int(&w, (long) j + 1);
            wc_csv_str(&w, dm[j].underdamped ? "under" : "over");
            wc_csv_num(&w, dm[j].natural_hz);
            wc_csv_num(&w, dm[j].zeta);
            wc_csv_num(&w, dm[j].damped_hz);
            wc_csv_num(&w, dm[j].re);
            wc_csv_num(&w, dm[j].im);
            wc_csv_end_row(&w);
        }
        if ((status = wc_csv_status(&w)))
            goto cleanup;
    }
cleanup:
    free(hdr);
    free(dm);
    wc_modes_free(modes);
    return session_close(&s, status);
}

/* Column names "<name>_mag", "<name>_phase_deg" per series, after freq_hz. */
/* The series --select names (NAME,NAME,...: masses or observables), else
 * all, into a new *out[*n]. */
static int select_series(const wc_cli_t *cli, const wc_model_t *model, size_t **out, size_t *n)
{
    size_t ns = wc_series_count(model), k = 0;
    size_t *sel = wc_malloc_n(ns, 1, sizeof *sel);
    *out = NULL;
    *n = 0;
    if (!sel)
        return wc_error(WC_EFAIL, "out of memory");
    if (!cli->select) {
        for (size_t s = 0; s < ns; s++)
            sel[s] = s;
        *out = sel;
        *n = ns;
        return WC_OK;
    }
    char *text = strdup(cli->select), *save = NULL;
    if (!text) {
        free(sel);
        return wc_error(WC_EFAIL, "out of memory");
    }
    int status = WC_OK;
    for (char *t = strtok_r(text, ",", &save); t && !status; t = strtok_r(NULL, ",", &save)) {
        size_t s = wc_series_find(model, t);
        if (s == WC_NONE) {
            char known[512] = "";
            for (size_t j = 0; j < ns && strlen(known) < sizeof known - 40; j++)
                snprintf(known + strlen(known), sizeof known - strlen(known), "%s%s",
                         j ? ", " : "", wc_series_name(model, j));
            status = wc_error(WC_EINPUT, "--select: no mass or observable '%.64s' (the model "
                              "has %s)", t, known);
            break;
        }
        for (size_t j = 0; j < k && !status; j++)
            if (sel[j] == s)
                status = wc_error(WC_EINPUT, "--select: %s named twice", t);
        if (!status && k < ns)
            sel[k++] = s;
    }
    free(text);
    if (!status && k == 0)
        status = wc_error(WC_EINPUT, "--select: name at least one mass or observable");
    if (status) {
        free(sel);
        return status;
    }
    *out = sel;
    *n = k;
    return WC_OK;
}

static int series_headers(const wc_model_t *model, const size_t *sel, size_t ns, char ***out,
                          size_t *ncol)
{
    size_t nc = 1 + 2 * ns;
    char **h = calloc(nc, sizeof *h);
    if (!h)
        return wc_error(WC_EFAIL, "out of memory");
    h[0] = strdup("freq_hz");
    for (size_t s = 0; s < ns; s++) {
        const char *name = wc_series_name(model, sel[s]);
        size_t len = strlen(name) + 16;
        h[1 + 2 * s] = malloc(len);
        h[2 + 2 * s] = malloc(len);
        if (h[1 + 2 * s])
            snprintf(h[1 + 2 * s], len, "%s_mag", name);
        if (h[2 + 2 * s])
            snprintf(h[2 + 2 * s], len, "%s_phase_deg", name);
    }
    for (size_t i = 0; i < nc; i++)
        if (!h[i]) {
            for (size_t j = 0; j < nc; j++)
                free(h[j]);
            free(h);
            return wc_error(WC_EFAIL, "out of memory");
        }
    *out = h;
    *ncol = nc;
    return WC_OK;
}

/* The evaluator --method names; a failure says which method it was. */
static int frf_open(const wc_cli_t *cli, const wc_system_t *sys, wc_frf_t **frf)
{
    int status = wc_frf_alloc(cli->method, sys, frf);
    if (status) {
        char where[64];
        snprintf(where, sizeof where, "--method %s", cli->method->name);
        return wc_error_prefix(status, where);
    }
    return WC_OK;
}

int wc_cmd_frf(wc_cli_t *cli)
{
    session_t s;
    wc_grid_t grid = {0, NULL};
    wc_frf_t *frf = NULL;
    gsl_vector_complex *Y = NULL;
    char **hdr = NULL;
    size_t ncol = 0, *sel = NULL, ns = 0;
    int status = session_open(&s, "frf", cli);
    if (status)
        goto cleanup;
    if ((status = wc_cli_grid(s.cli, &grid, 0.01)) ||
        (status = frf_open(s.cli, s.sys, &frf)) ||
        (status = select_series(s.cli, s.model, &sel, &ns)) ||
        (status = series_headers(s.model, sel, ns, &hdr, &ncol)))
        goto cleanup;
    if (s.cli->apparent_mass) { /* four columns more */
        static const char *const fh[] = {"apparent_mass_kg", "apparent_mass_phase_deg",
                                         "impedance_nsm", "impedance_phase_deg"};
        char **h = realloc(hdr, (ncol + 4) * sizeof *h);
        if (!h) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        hdr = h;
        for (int k = 0; k < 4; k++)
            if (!(hdr[ncol++] = strdup(fh[k]))) {
                status = wc_error(WC_EFAIL, "out of memory");
                goto cleanup;
            }
    }
    Y = gsl_vector_complex_alloc(s.sys->n);
    if (!Y) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    wc_csv_t w;
    wc_csv_begin(&w, s.out.fp, s.cli->format, ncol, (const char *const *) hdr);
    for (size_t k = 0; k < grid.n; k++) {
        if ((status = wc_frf_eval(frf, grid.f[k], Y)))
            goto cleanup;
        wc_csv_num(&w, grid.f[k]);
        for (size_t j = 0; j < ns; j++) {
            double ph, mag = wc_series_value(s.model, sel[j], Y, &ph);
            wc_csv_num(&w, mag);
            wc_csv_num(&w, ph);
        }
        if (s.cli->apparent_mass) { /* M = sum m_i Y_i, Z = i w M */
            gsl_complex am = wc_series_complex(s.model, WC_SERIES_APPARENT_MASS, Y);
            double w_ = 2 * M_PI * grid.f[k];
            gsl_complex z = gsl_complex_mul_imag(am, w_);
            wc_csv_num(&w, gsl_complex_abs(am));
            wc_csv_num(&w, wc_phase_deg(am));
            wc_csv_num(&w, gsl_complex_abs(z));
            wc_csv_num(&w, wc_phase_deg(z));
        }
        wc_csv_end_row(&w);
    }
    status = wc_csv_status(&w);
cleanup:
    for (size_t i = 0; hdr && i < ncol; i++)
        free(hdr[i]);
    free(hdr);
    free(sel);
    gsl_vector_complex_free(Y);
    wc_frf_free(frf);
    wc_grid_clear(&grid);
    return session_close(&s, status);
}

int wc_cmd_peaks(wc_cli_t *cli)
{
    static const char *const hdr[] = {"name", "peak", "freq_hz", "phase_deg",
                                      "edge"};
    session_t s;
    wc_grid_t grid = {0, NULL};
    wc_frf_t *frf = NULL;
    wc_peak_t *pk = NULL;
    size_t *sel = NULL, nsel = 0;
    int status = session_open(&s, "peaks", cli);
    if (status)
        goto cleanup;
    size_t ns = wc_series_count(s.model);
    if ((status = wc_cli_grid(s.cli, &grid, 0.01)) ||
        (status = frf_open(s.cli, s.sys, &frf)))
        goto cleanup;
    if (grid.n < 3) {
        status = wc_error(WC_EINPUT, "peak search needs at least 3 "
                          "frequencies; widen --fmin/--fmax or lower --df");
        goto cleanup;
    }
    pk = wc_malloc_n(ns, 1, sizeof *pk);
    if (!pk) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    if ((status = wc_peaks_find(frf, s.model, &grid, pk)))
        goto cleanup;
    size_t hit;
    double first;
    if ((status = wc_peaks_undamped(s.model, s.sys, grid.f[0], grid.f[grid.n - 1],
                                    pk, &hit, &first)))
        goto cleanup;
    /* where the table says: the search's refined frequency where it found
       the series unbounded first */
    size_t unb = 0;
    for (size_t j = 0; j < ns; j++)
        if (pk[j].undamped && (unb++ == 0 || pk[j].freq_hz < first))
            first = pk[j].freq_hz;
    if (hit) /* a finding, not a failure: said, and printed as inf */
        fprintf(stderr, "wcfit: warning: %zu undamped resonance%s in range (the "
                "first at %.10g Hz): |T| is infinite there\n",
                hit, hit > 1 ? "s" : "", first);
    if (!hit && unb) /* found by the search (a ratio whose denominator vanishes) */
        fprintf(stderr, "wcfit: warning: %zu series unbounded (the first at %.10g "
                "Hz): |T| is beyond %g there, an undamped resonance or, for a ratio, "
                "an undamped zero of its denominator's response\n",
                unb, first, WC_PEAKS_UNBOUNDED);
    if ((status = select_series(s.cli, s.model, &sel, &nsel)))
        goto cleanup;
    size_t widths[5] = {0, 0, 0, 0, 0}; /* the name column fits the names */
    for (size_t i = 0; i < nsel; i++) {
        size_t len = strlen(wc_series_name(s.model, sel[i]));
        widths[0] = len > widths[0] ? len : widths[0];
    }
    wc_csv_t w;
    wc_csv_begin_wide(&w, s.out.fp, s.cli->format, 5, hdr, widths);
    for (size_t i = 0; i < nsel; i++) {
        size_t j = sel[i];
        wc_csv_str(&w, wc_series_name(s.model, j));
        if (pk[j].undamped)
            wc_csv_str(&w, "inf");
        else
            wc_csv_num(&w, pk[j].peak);
        wc_csv_num(&w, pk[j].freq_hz);
        if (pk[j].undamped)
            wc_csv_str(&w, "");
        else
            wc_csv_num(&w, pk[j].phase_deg);
        wc_csv_int(&w, pk[j].edge);
        wc_csv_end_row(&w);
    }
    status = wc_csv_status(&w);
cleanup:
    free(pk);
    free(sel);
    wc_frf_free(frf);
    wc_grid_clear(&grid);
    return session_close(&s, status);
}
