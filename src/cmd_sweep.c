/* cmd_sweep.c: "wcfit sweep" (parameter studies, sharded) and "wcfit
 * merge" (joins shard files into the unsharded output, byte for byte). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "csv.h"
#include "error.h"
#include "file.h"
#include "grid.h"
#include "model.h"
#include "peaks.h"
#include "sweep.h"

static void progress_bar(size_t done, size_t total)
{
    int width = 40, fill = total ? (int) (width * done / total) : width;
    fprintf(stderr, "\rsweep [%.*s%*s] %3d%% %zu/%zu points", fill,
            "########################################", width - fill, "",
            total ? (int) (100 * done / total) : 100, done, total);
    if (done >= total)
        fputc('\n', stderr);
    fflush(stderr);
}

/* Series: --observable NAME (an observable or a mass), else every
 * observable of the model. */
static int sweep_series(const wc_cli_t *cli, const wc_model_t *m,
                        size_t *series, size_t *ns)
{
    if (cli->observable) {
        series[0] = wc_model_find_series(m, cli->observable);
        if (series[0] == WC_NONE)
            return wc_error(WC_EINPUT,
                            "--observable: unknown observable or mass '%.64s'",
                            cli->observable);
        *ns = 1;
        return WC_OK;
    }
    if (m->n_obs == 0)
        return wc_error(WC_EINPUT, "the model defines no observable: name one "
                        "with --observable (an observable or a mass)");
    *ns = m->n_obs < 64 ? m->n_obs : 64;
    for (size_t i = 0; i < *ns; i++)
        series[i] = m->n_mass + i;
    return WC_OK;
}

int wc_cmd_sweep(int argc, char **argv)
{
    wc_cli_t cli;
    wc_model_t *model = NULL;
    wc_sweep_t *sw = NULL;
    wc_sweep_axis_t axes[WC_SWEEP_MAX_AXES];
    wc_grid_t grid = {0, NULL};
    double *out = NULL;
    size_t series[64], ns = 0, naxes = 0;
    wc_output_t o = {NULL, NULL, NULL, NULL, -1};
    int failed = 0;
    int status = wc_cli_parse(&cli, argc, argv,
                              WC_OPT_SET | WC_OPT_FORMAT | WC_OPT_OUTPUT |
                                  WC_OPT_RANGE | WC_OPT_METHOD | WC_OPT_SWEEP,
                              WC_FORMAT_CSV);
    if (status)
        goto cleanup;
    if (cli.help) {
        fputs(wc_cmd_usage("sweep"), stdout);
        goto cleanup;
    }
    if (cli.npos != 1) {
        status = wc_error(WC_EINPUT, "sweep: expected one MODEL file, got %zu "
                          "arguments (see wcfit sweep --help)",
                          cli.npos);
        goto cleanup;
    }
    if (cli.format != WC_FORMAT_CSV) {
        status = wc_error(WC_EINPUT, "sweep writes CSV only (--format csv)");
        goto cleanup;
    }
    if (cli.nvary == 0 || cli.nvary > WC_SWEEP_MAX_AXES) {
        status = wc_error(WC_EINPUT, "sweep: give 1 to %d --vary PATH=LO:HI:N[:log]",
                          WC_SWEEP_MAX_AXES);
        goto cleanup;
    }
    if ((status = wc_cli_model(&cli, &model)) ||
        (status = sweep_series(&cli, model, series, &ns)))
        goto cleanup;
    int sampling = cli.lhs || cli.random;
    for (; naxes < cli.nvary; naxes++)
        if ((status = wc_sweep_parse_axis(model, cli.vary[naxes], !sampling,
                                          &axes[naxes])))
            goto cleanup;
    if ((status = wc_cli_grid(&cli, &grid, 0.05)))
        goto cleanup;
    double want = sampling ? (double) (cli.lhs ? cli.lhs : cli.random) : 1;
    for (size_t a = 0; a < naxes && !sampling; a++)
        want *= (double) axes[a].n;
    size_t limit = cli.max_points ? cli.max_points : WC_SWEEP_DEFAULT_POINTS;
    if (want > (double) limit) {
        status = wc_error(WC_EINPUT, "sweep of %.0f points is over the limit of "
                          "%zu (raise it with --max-points, up to %lu)",
                          want, limit, WC_SWEEP_MAX_POINTS);
        goto cleanup;
    }
    status = wc_sweep_alloc(model, axes, naxes,
                            cli.lhs      ? WC_SAMPLE_LHS
                            : cli.random ? WC_SAMPLE_RANDOM
                                         : WC_SAMPLE_GRID,
                            cli.lhs ? cli.lhs : cli.random, cli.seed, series, ns,
                            &grid, &sw);
    naxes = 0; /* the sweep owns the axes now */
    if (status)
        goto cleanup;
    size_t np = wc_sweep_npoints(sw), nv = wc_sweep_nvalues(sw);
    size_t mine = np > cli.shard_i ? (np - cli.shard_i - 1) / cli.shard_n + 1 : 0;
    out = malloc((mine ? mine : 1) * nv * sizeof *out);
    if (!out) {
        status = wc_error(WC_EFAIL, "out of memory for %zu points", mine);
        goto cleanup;
    }
    /* the output is checked and created before the sweep runs */
    if ((status = wc_output_open(&o, cli.output)))
        goto cleanup;
    size_t done = 0;
    int bar = !cli.quiet && isatty(STDERR_FILENO);
    status = wc_sweep_run(sw, cli.sweep_direct ? WC_SWEEP_DIRECT : WC_SWEEP_FAST,
                          cli.threads, cli.shard_i, cli.shard_n, out, &done, NULL,
                          bar ? progress_bar : NULL);
    failed = status;
    char partial[4096] = "";
    if (failed && done == 0)
        goto cleanup;
    if (failed) { /* keep what was computed: the points before the failure */
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        if (cli.output) { /* FILE stays as it was; FILE.partial gets them */
            wc_output_close(&o, 0);
            snprintf(partial, sizeof partial, "%s.partial", cli.output);
            int st = wc_output_open(&o, partial);
            if (st) {
                status = st;
                goto cleanup;
            }
        }
        wc_error(failed, "%s; the %zu points before it are in %s", msg, done,
                 cli.output ? partial : "the output");
        mine = done;
    }
    /* header */
    fputs("point", o.fp);
    for (size_t a = 0; a < cli.nvary; a++) {
        const char *eq = strchr(cli.vary[a], '=');
        fprintf(o.fp, ",%.*s", (int) (eq - cli.vary[a]), cli.vary[a]);
    }
    for (size_t s = 0; s < ns; s++) {
        const char *name = wc_model_series_name(model, series[s]);
        fprintf(o.fp, ",%s_peak,%s_freq_hz,%s_phase_deg", name, name, name);
    }
    fputs(",f1_hz\n", o.fp);
    for (size_t k = 0; k < mine; k++) {
        size_t p = cli.shard_i + k * cli.shard_n;
        fprintf(o.fp, "%zu", p);
        for (size_t a = 0; a < cli.nvary; a++)
            fprintf(o.fp, ",%.12g", wc_sweep_value(sw, p, a));
        for (size_t v = 0; v < nv; v++)
            fprintf(o.fp, ",%.12g", out[k * nv + v]);
        fputc('\n', o.fp);
    }
cleanup:
    /* a failed sweep still commits the rows it kept (to FILE.partial) */
    status = wc_output_end(&o, status, status == WC_OK || failed);
    for (size_t a = 0; a < naxes; a++)
        free(axes[a].path);
    free(out);
    wc_grid_free(&grid);
    wc_sweep_free(sw);
    wc_model_free(model);
    wc_cli_free(&cli);
    return status;
}

/* ---- merge -------------------------------------------------------------- */

typedef struct {
    unsigned long long point;
    char *line;          /* without the newline, owned by the file buffer */
    const char *file;
} row_t;

static int cmp_row(const void *a, const void *b)
{
    unsigned long long x = ((const row_t *) a)->point, y = ((const row_t *) b)->point;
    return (x > y) - (x < y);
}

int wc_cmd_merge(int argc, char **argv)
{
    wc_cli_t cli;
    char **bufs = NULL, *header = NULL;
    row_t *rows = NULL;
    size_t nrows = 0, cap = 0;
    wc_output_t o = {NULL, NULL, NULL, NULL, -1};
    int status = wc_cli_parse(&cli, argc, argv, WC_OPT_OUTPUT, WC_FORMAT_CSV);
    if (status)
        goto cleanup;
    if (cli.help) {
        fputs(wc_cmd_usage("merge"), stdout);
        goto cleanup;
    }
    if (cli.npos < 1) {
        status = wc_error(WC_EINPUT, "merge: expected shard files (see wcfit "
                          "merge --help)");
        goto cleanup;
    }
    bufs = calloc(cli.npos, sizeof *bufs);
    if (!bufs) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (size_t f = 0; f < cli.npos; f++) {
        size_t len;
        const char *name = cli.pos[f];
        if ((status = wc_file_read(name, (size_t) 1 << 34, &bufs[f], &len)))
            goto cleanup;
        char *save = NULL, *line = strtok_r(bufs[f], "\n", &save);
        unsigned long lineno = 1;
        if (!line || strncmp(line, "point,", 6) != 0) {
            status = wc_error(WC_EINPUT, "%s:1: not a wcfit sweep file (its "
                              "header must start with 'point,')",
                              name);
            goto cleanup;
        }
        if (!header)
            header = line;
        else if (strcmp(header, line) != 0) {
            status = wc_error(WC_EINPUT, "%s:1: header differs from %s's",
                              name, cli.pos[0]);
            goto cleanup;
        }
        while ((line = strtok_r(NULL, "\n", &save))) {
            char *end;
            lineno++;
            unsigned long long p = strtoull(line, &end, 10);
            if (end == line || *end != ',') {
                status = wc_error(WC_EINPUT, "%s:%lu: expected a point index",
                                  name, lineno);
                goto cleanup;
            }
            if (nrows == cap) {
                cap = cap ? 2 * cap : 1024;
                row_t *r = realloc(rows, cap * sizeof *rows);
                if (!r) {
                    status = wc_error(WC_EFAIL, "out of memory");
                    goto cleanup;
                }
                rows = r;
            }
            rows[nrows].point = p;
            rows[nrows].line = line;
            rows[nrows].file = name;
            nrows++;
        }
    }
    qsort(rows, nrows, sizeof *rows, cmp_row);
    for (size_t i = 0; i < nrows; i++) {
        if (i > 0 && rows[i].point == rows[i - 1].point) {
            status = wc_error(WC_EINPUT, "point %llu is in %s and in %s",
                              rows[i].point, rows[i - 1].file, rows[i].file);
            goto cleanup;
        }
        if (rows[i].point != i) {
            status = wc_error(WC_EINPUT, "point %zu is missing (a shard not "
                              "finished?)",
                              i);
            goto cleanup;
        }
    }
    if ((status = wc_output_open(&o, cli.output)))
        goto cleanup;
    fprintf(o.fp, "%s\n", header);
    for (size_t i = 0; i < nrows; i++)
        fprintf(o.fp, "%s\n", rows[i].line);
cleanup:
    status = wc_output_end(&o, status, status == WC_OK);
    for (size_t f = 0; bufs && f < cli.npos; f++)
        free(bufs[f]);
    free(bufs);
    free(rows);
    wc_cli_free(&cli);
    return status;
}
