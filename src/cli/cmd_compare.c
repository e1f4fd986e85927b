/* cmd_compare.c: "wcfit compare": several models side by side: the peak of
 * one observable per model with its differences against the first, and
 * (--frf FILE) the observable's transmissibility of every model on one
 * grid, its columns prefixed by the model's label. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assemble.h"
#include "cli.h"
#include "commands.h"
#include "csv.h"
#include "error.h"
#include "file.h"
#include "frf.h"
#include "grid.h"
#include "model.h"
#include "peaks.h"
#include "series.h"

#define MAX_MODELS 32

/* The label of model k: its file's name without directory and .yaml,
 * with "#k" added when an earlier model has the same name. */
static void model_label(char *const *pos, size_t k, char *buf, size_t size)
{
    const char *b = strrchr(pos[k], '/');
    b = b ? b + 1 : pos[k];
    size_t n = strlen(b);
    if (n > 5 && strcmp(b + n - 5, ".yaml") == 0)
        n -= 5;
    snprintf(buf, size, "%.*s", (int) n, b);
    for (size_t j = 0; j < k; j++) {
        char other[256];
        model_label(pos, j, other, sizeof other);
        if (strcmp(other, buf) == 0) {
            snprintf(buf + strlen(buf), size - strlen(buf), "#%zu", k + 1);
            break;
        }
    }
}

/* Model k with the --set assignments for it: "PATH=VALUE" for every model,
 * "K:PATH=VALUE" for model K (1-based) only. */
static int load_model(const wc_cli_t *cli, size_t k, wc_model_t **out)
{
    char *mine[256];
    size_t n = 0;
    int status;
    *out = NULL;
    for (size_t i = 0; i < cli->nsets && n < 256; i++) {
        const char *a = cli->sets[i], *colon = strchr(a, ':'), *eq = strchr(a, '=');
        if (colon && eq && colon < eq && colon > a && strspn(a, "0123456789") == (size_t) (colon - a)) {
            unsigned long which = strtoul(a, NULL, 10);
            if (which < 1 || which >= cli->npos + 1)
                return wc_error(WC_EINPUT, "--set %.100s: there is no model %lu", a, which);
            if (which == k + 1)
                mine[n++] = (char *) colon + 1;
        } else {
            mine[n++] = (char *) a;
        }
    }
    char path[4096];
    if ((status = wc_model_load(wc_cli_model_path(cli->pos[k], path, sizeof path), out)))
        return status;
    if ((status = wc_model_assign_all(*out, mine, n))) {
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        wc_model_free(*out);
        *out = NULL;
        return wc_error(status, "--set %s (model %zu, %s)", msg, k + 1, cli->pos[k]);
    }
    return wc_cli_drive(cli, cli->pos[k], out);
}

int wc_cmd_compare(wc_cli_t *cli)
{
    size_t nm = cli->npos, series[MAX_MODELS];
    wc_model_t *m[MAX_MODELS] = {NULL};
    wc_system_t *sys[MAX_MODELS] = {NULL};
    wc_frf_t *frf[MAX_MODELS] = {NULL};
    wc_peak_t pk[MAX_MODELS];
    char label[MAX_MODELS][256];
    wc_grid_t grid = {0, NULL};
    gsl_vector_complex *Y[MAX_MODELS] = {NULL};
    wc_output_t o = WC_OUTPUT_INIT, fo = WC_OUTPUT_INIT;
    wc_peak_t *all = NULL;
    char **hdr = NULL;
    size_t nh = 0;
    int status = WC_OK;
    if (nm < 2 || nm > MAX_MODELS) {
        status = wc_error(WC_EINPUT, "compare: give 2 to %d MODEL files, got %zu", MAX_MODELS,
                          nm);
        goto cleanup;
    }
    for (size_t k = 0; k < nm; k++) {
        model_label(cli->pos, k, label[k], sizeof label[k]);
        if ((status = load_model(cli, k, &m[k])) || (status = wc_system_alloc(m[k], &sys[k])) ||
            (status = wc_frf_alloc(cli->method, sys[k], &frf[k])))
            goto cleanup;
        if (!(Y[k] = gsl_vector_complex_alloc(wc_model_n_dof(m[k])))) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        /* the observable: --observable, else the first model's first one */
        const char *want = cli->observable ? cli->observable
                           : wc_model_n_observables(m[0]) ? wc_model_observable(m[0], 0)->name
                                         : NULL;
        if (!want) {
            status = wc_error(WC_EINPUT, "%s defines no observable: name a mass or an "
                              "observable with --observable", cli->pos[0]);
            goto cleanup;
        }
        if ((series[k] = wc_series_find(m[k], want)) == WC_NONE) {
            status = wc_error(WC_EINPUT, "%s has no mass or observable '%.64s'", cli->pos[k],
                              want);
            goto cleanup;
        }
    }
    if ((status = wc_cli_grid(cli, &grid, 0.01)))
        goto cleanup;
    if (grid.n < 3) {
        status = wc_error(WC_EINPUT, "peak search needs at least 3 frequencies; widen "
                          "--fmin/--fmax or lower --df");
        goto cleanup;
    }
    if ((status = wc_output_open(&o, cli->output)) ||
        (cli->frf_out && (status = wc_output_open(&fo, cli->frf_out))))
        goto cleanup;
    /* the peaks: every series found, this one kept */
    for (size_t k = 0; k < nm; k++) {
        free(all);
        if (!(all = wc_malloc_n(wc_series_count(m[k]), 1, sizeof *all))) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        if ((status = wc_peaks_find(frf[k], m[k], &grid, all)))
            goto cleanup;
        pk[k] = all[series[k]];
    }
    const char *name = wc_series_name(m[0], series[0]);
    static const char *const ph[] = {"model", "peak", "freq_hz", "peak_change_pct",
                                     "freq_change_hz"};
    size_t widths[5] = {0, 0, 0, 0, 0};
    for (size_t k = 0; k < nm; k++)
        widths[0] = strlen(label[k]) > widths[0] ? strlen(label[k]) : widths[0];
    if (cli->format == WC_FORMAT_TABLE)
        fprintf(o.fp, "wcfit compare: peak of %s over %g..%g Hz; changes against %s\n", name,
                grid.f[0], grid.f[grid.n - 1], label[0]);
    wc_csv_t w;
    wc_csv_begin_wide(&w, o.fp, cli->format, 5, ph, widths);
    for (size_t k = 0; k < nm; k++) {
        wc_csv_str(&w, label[k]);
        if (pk[k].undamped) {
            wc_csv_str(&w, "inf");
            wc_csv_num(&w, pk[k].freq_hz);
            wc_csv_str(&w, "");
        } else {
            wc_csv_num(&w, pk[k].peak);
            wc_csv_num(&w, pk[k].freq_hz);
            if (pk[0].undamped)
                wc_csv_str(&w, "");
            else
                wc_csv_num(&w, 100 * (pk[k].peak / pk[0].peak - 1));
        }
        wc_csv_num(&w, pk[k].freq_hz - pk[0].freq_hz);
        wc_csv_end_row(&w);
    }
    if ((status = wc_csv_status(&w)))
        goto cleanup;
    if (cli->frf_out) { /* --frf FILE: every model's transmissibility, one grid */
        nh = 1 + 2 * nm;
        if (!(hdr = calloc(nh, sizeof *hdr)) || !(hdr[0] = strdup("freq_hz"))) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        for (size_t k = 0; k < nm; k++)
            for (int c = 0; c < 2; c++) {
                size_t len = strlen(label[k]) + strlen(name) + 16;
                if (!(hdr[1 + 2 * k + c] = malloc(len))) {
                    status = wc_error(WC_EFAIL, "out of memory");
                    goto cleanup;
                }
                snprintf(hdr[1 + 2 * k + c], len, "%s:%s_%s", label[k], name,
                         c ? "phase_deg" : "mag");
            }
        wc_csv_t fw;
        wc_csv_begin(&fw, fo.fp, WC_FORMAT_CSV, nh, (const char *const *) hdr);
        for (size_t i = 0; i < grid.n && !status; i++) {
            wc_csv_num(&fw, grid.f[i]);
            for (size_t k = 0; k < nm && !status; k++) {
                if ((status = wc_frf_eval(frf[k], grid.f[i], Y[k])))
                    break;
                double phase, mag = wc_series_value(m[k], series[k], Y[k], &phase);
                wc_csv_num(&fw, mag);
                wc_csv_num(&fw, phase);
            }
            wc_csv_end_row(&fw);
        }
        if (!status)
            status = wc_csv_status(&fw);
    }
cleanup:
    status = wc_output_end(&fo, status, status == WC_OK);
    status = wc_output_end(&o, status, status == WC_OK);
    for (size_t i = 0; hdr && i < nh; i++)
        free(hdr[i]);
    free(hdr);
    free(all);
    for (size_t k = 0; k < MAX_MODELS; k++) {
        gsl_vector_complex_free(Y[k]);
        wc_frf_free(frf[k]);
        wc_system_free(sys[k]);
        wc_model_free(m[k]);
    }
    wc_grid_clear(&grid);
    return status;
}
