/* cmd_sweep.c: "wcfit sweep" (parameter studies, sharded) and "wcfit
 * merge" (joins shard files into the unsharded output, byte for byte). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "spec.h"
#include "commands.h"
#include "csv.h"
#include "error.h"
#include "file.h"
#include "grid.h"
#include "model.h"
#include "peaks.h"
#include "sha256.h"
#include "sweep.h"
#include "progress.h"
#include "sweepfile.h"
#include "surface.h"
#include "table.h"

/* Series: --observable NAME (an observable or a mass), else every
 * observable of the model. */
int wc_cli_sweep_series(const wc_cli_t *cli, const wc_model_t *m,
                        size_t *series, size_t *ns)
{
    if (cli->observable) {
        series[0] = wc_series_find(m, cli->observable);
        if (series[0] == WC_NONE)
            return wc_error(WC_EINPUT,
                            "--observable: unknown observable or mass '%.64s'",
                            cli->observable);
        *ns = 1;
        return WC_OK;
    }
    if (wc_model_n_observables(m) == 0)
        return wc_error(WC_EINPUT, "the model defines no observable: name one "
                        "with --observable (an observable or a mass)");
    if (wc_model_n_observables(m) > WC_SWEEP_MAX_SERIES)
        return wc_error(WC_EINPUT, "the model has %zu observables, more than the %d a "
                        "sweep takes: choose one with --observable", wc_model_n_observables(m),
                        WC_SWEEP_MAX_SERIES);
    *ns = wc_model_n_observables(m);
    for (size_t i = 0; i < *ns; i++)
        series[i] = wc_model_n_masses(m) + i;
    return WC_OK;
}

/* The design the options ask for: its kind, its count (samples, base
 * samples, trajectories; 0 for the grid) and its name in the identity. */
static wc_sample_t sweep_design(const wc_cli_t *cli, size_t *n, const char **name)
{
    const struct {
        size_t n;
        wc_sample_t kind;
        const char *name;
    } d[] = {{cli->lhs, WC_SAMPLE_LHS, "lhs"},
             {cli->random, WC_SAMPLE_RANDOM, "random"},
             {cli->sobol, WC_SAMPLE_SOBOL, "sobol"},
             {cli->morris, WC_SAMPLE_MORRIS, "morris"}};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        if (d[i].n) {
            *n = d[i].n;
            *name = d[i].name;
            return d[i].kind;
        }
    *n = 0;
    *name = "grid";
    return WC_SAMPLE_GRID;
}

/* The identity lines of this sweep (see sweepfile.h) in a new *out. */
static int sweep_identity(const wc_cli_t *cli, wc_model_t *model,
                          const wc_sweep_axis_t *axes, size_t naxes,
                          const size_t *series, size_t ns,
                          unsigned long long points, const char *ride, const char *surface,
                          char **out)
{
    char *mtext = NULL, *id = NULL, hex[65];
    size_t mlen = 0, ilen = 0;
    FILE *fp = open_memstream(&mtext, &mlen);
    int status = WC_OK;
    *out = NULL;
    if (!fp)
        return wc_error(WC_EFAIL, "out of memory");
    status = wc_model_write(model, fp, NULL);
    if (fclose(fp) != 0 && !status)
        status = wc_error(WC_EFAIL, "out of memory");
    if (status) {
        free(mtext);
        return status;
    }
    wc_sha256_buffer(mtext, mlen, hex);
    free(mtext);
    if (!(fp = open_memstream(&id, &ilen)))
        return wc_error(WC_EFAIL, "out of memory");
    size_t dn;
    const char *dname;
    int sampling = sweep_design(cli, &dn, &dname) != WC_SAMPLE_GRID;
    fprintf(fp, "# wcfit sweep\n# version: %s\n# model: sha256:%s\n# axes:",
            wc_version(), hex);
    char b1[32], b2[32], b3[32];
    for (size_t a = 0; a < naxes; a++) {
        fprintf(fp, " %s=%s:%s", axes[a].path, wc_shortest(b1, axes[a].lo),
                wc_shortest(b2, axes[a].hi));
        if (!sampling)
            fprintf(fp, ":%zu", axes[a].n);
        if (axes[a].logscale)
            fputs(":log", fp);
    }
    /* the model's own value of each axis (after --set): the nominal point
       scripts/plot marks on a map */
    fputs("\n# nominal:", fp);
    for (size_t a = 0; a < naxes && !status; a++) {
        double *v;
        if (!(status = wc_model_param(model, axes[a].path, &v)))
            fprintf(fp, " %s=%s", axes[a].path, wc_shortest(b1, *v));
    }
    if (sampling)
        fprintf(fp, "\n# design: %s %zu seed %lu", dname, dn, cli->seed);
    else
        fputs("\n# design: grid", fp);
    fprintf(fp, "\n# grid: %s:%s:%s Hz\n# series:", wc_shortest(b1, cli->fmin),
            wc_shortest(b2, cli->fmax), wc_shortest(b3, cli->have_df ? cli->df : 0.05));
    for (size_t k = 0; k < ns; k++)
        fprintf(fp, " %s", wc_series_name(model, series[k]));
    /* the fast and direct paths agree to about 1e-11, not always to the
       last printed digit: shards of one sweep use one of them */
    fprintf(fp, "\n# method: %s\n# peak: %s\n", cli->sweep_direct ? "direct" : "fast",
            cli->peak_grid ? "grid" : "refined");
    if (ride) /* the ride columns' input: only sweeps that have them say so */
        fprintf(fp, "# ride: %s\n", ride);
    if (surface)
        fprintf(fp, "# surface: %s\n", surface);
    fprintf(fp, "# points: %llu\n", points);
    if (fclose(fp) != 0 && !status)
        status = wc_error(WC_EFAIL, "out of memory");
    if (status) {
        free(id);
        return status;
    }
    *out = id;
    return WC_OK;
}

/* The ride columns' input as the identity says it, into buf: the road or
 * the PSD file's sha256, the weighting, SEAT's masses, wheelbase, speed,
 * exposure and band. */
static int ride_text(const wc_cli_t *cli, const wc_model_t *m, const wc_ride_input_t *in,
                     char *buf, size_t n)
{
    const wc_weighting_t *w = in->weighting;
    size_t seat = in->seat, frame = in->frame;
    double duration = in->duration;
    char input[200], b1[32], b2[32], b3[32];
    if (cli->psd) {
        char *bytes = NULL, hex[65];
        size_t len = 0;
        int status = wc_file_read(cli->psd, WC_TABLE_MAX_BYTES, &bytes, &len);
        if (status)
            return status;
        wc_sha256_buffer(bytes, len, hex);
        free(bytes);
        snprintf(input, sizeof input, "psd sha256:%s", hex);
    } else {
        snprintf(input, sizeof input, "road %c speed %s", cli->road, wc_shortest(b1, cli->speed));
    }
    int len = snprintf(buf, n, "%s wheelbase %s weighting %s seat %s frame %s duration %s s "
                       "band 0.5:80 Hz; columns: seat_percent", input,
                       wc_shortest(b2, cli->wheelbase), w ? w->name : "none", wc_model_mass(m, seat)->name,
                       frame == WC_GROUND ? "ground" : wc_model_mass(m, frame)->name,
                       wc_shortest(b3, duration));
    for (size_t i = 0; i < wc_model_n_masses(m) && len > 0 && (size_t) len < n; i++)
        len += snprintf(buf + len, n - (size_t) len, " %s_wrms_ms2", wc_model_mass(m, i)->name);
    if (!(len > 0 && (size_t) len < n))
        return wc_error(WC_EINPUT, "sweep: the ride columns' names are too long");
    return WC_OK;
}

/* The surface columns (--surface): what to run and which passage values,
 * and their identity text into buf. */
typedef struct {
    wc_surface_t *surface;
    wc_sweep_surface_t in;
    const char *names[16 + WC_MODEL_MAX_MASSES];
    char *store;           /* the per-mass names */
} surf_cols_t;

static void surf_cols_clear(surf_cols_t *sc)
{
    wc_surface_free(sc->surface);
    free(sc->store);
    memset(sc, 0, sizeof *sc);
}

static int surf_cols(const wc_cli_t *cli, const wc_model_t *m, surf_cols_t *sc, char *buf,
                     size_t n)
{
    int status;
    memset(sc, 0, sizeof *sc);
    if (wc_model_n_observables(m) == 0)
        return wc_error(WC_EINPUT, "sweep: --surface reports the seat: the first observable's "
                        "numerator, and %s has no observable", cli->pos[0]);
    int ground = 0, seat_link = 0;
    const wc_observable_t *ob = wc_model_observable(m, 0);
    for (size_t j = 0; j < wc_model_n_links(m); j++) {
        const wc_link_t *l = wc_model_link(m, j);
        ground |= l->unilateral && l->b == WC_GROUND;
        seat_link |= ob->den != WC_GROUND && ((l->a == ob->num && l->b == ob->den) ||
                                              (l->b == ob->num && l->a == ob->den));
    }
    if ((status = wc_cli_surface(cli, m, "sweep", &sc->surface, &sc->in)))
        return status;
    sc->in.names = sc->names;
    const wc_weighting_t *w = sc->in.weighting;
    static const char *const seat[] = {"seat_peak_acc_ms2", "seat_wrms_ms2", "seat_vdv_ms175",
                                       "seat_dz_ms2"};
    size_t k = 0, nm = wc_model_n_masses(m);
    for (size_t q = 0; q < 4; q++)
        sc->names[k++] = seat[q];
    if (seat_link)
        sc->names[k++] = "seat_force_peak_n";
    sc->names[k++] = "lift_offs";
    sc->names[k++] = "stop_closes";
    if (ground)
        sc->names[k++] = "airborne_s";
    if (!(sc->store = malloc(nm * 96)))
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t i = 0; i < nm; i++) { /* a mass called seat: the seat's already */
        snprintf(sc->store + 96 * i, 96, "%.64s_peak_acc_ms2", wc_model_mass(m, i)->name);
        if (strcmp(sc->store + 96 * i, seat[0]) != 0)
            sc->names[k++] = sc->store + 96 * i;
    }
    sc->in.nnames = k;
    /* the identity: the surface (a profile by its bytes' sha256) and the run */
    char what[200], b1[32], b2[32], b3[32], b4[32], b5[32];
    if (strncmp(cli->surface, "file:", 5) == 0) {
        char *bytes = NULL, hex[65];
        size_t len = 0;
        if ((status = wc_file_read(cli->surface + 5, WC_TABLE_MAX_BYTES, &bytes, &len)))
            return status;
        wc_sha256_buffer(bytes, len, hex);
        free(bytes);
        snprintf(what, sizeof what, "file sha256:%s", hex);
    } else {
        snprintf(what, sizeof what, "%.150s", cli->surface);
    }
    int len = snprintf(buf, n, "%s speed %s wheelbase %s start %s duration %s dt %s "
                       "weighting %s; columns:", what, wc_shortest(b1, cli->speed),
                       wc_shortest(b2, cli->wheelbase),
                       cli->have_start ? wc_shortest(b3, cli->start) : "default",
                       cli->duration > 0 ? wc_shortest(b4, cli->duration) : "default",
                       wc_shortest(b5, sc->in.dt), w ? w->name : "none");
    for (size_t q = 0; q < k && len > 0 && (size_t) len < n; q++)
        len += snprintf(buf + len, n - (size_t) len, " %s", sc->names[q]);
    if (!(len > 0 && (size_t) len < n))
        return wc_error(WC_EINPUT, "sweep: the surface columns' names are too long");
    return WC_OK;
}

/* --resume: *done = 1 when -o FILE already is this shard of this sweep,
 * complete.  A file of another sweep (or not a sweep file) is an input
 * error unless --fresh; an incomplete shard of this sweep is redone. */
static int resume_check(const wc_cli_t *cli, const char *identity, int *done)
{
    char *buf = NULL;
    size_t len = 0;
    wc_sweepfile_t f;
    int status;
    *done = 0;
    if (access(cli->output, F_OK) != 0)
        return WC_OK;
    if ((status = wc_file_read_previous(cli->output, (size_t) 1 << 34, &buf, &len)))
        return status;
    status = wc_sweepfile_parse(cli->output, buf, len, &f);
    free(buf);
    if (!status && (status = wc_sweepfile_same("this one", identity,
                                               cli->output, f.identity)) == 0 &&
        (f.shard_i != cli->shard_i || f.shard_n != cli->shard_n))
        status = wc_error(WC_EINPUT, "%s is shard %lu/%lu, not %zu/%zu",
                          cli->output, f.shard_i, f.shard_n, cli->shard_i,
                          cli->shard_n);
    if (status) {
        wc_sweepfile_clear(&f);
        if (cli->fresh)
            return WC_OK;
        char msg[1100];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        return wc_error(status, "--resume: %s (--fresh replaces it)", msg);
    }
    *done = f.complete;
    wc_sweepfile_clear(&f);
    return WC_OK;
}

/* ",%.12g" of v at p (by wc_format_g: the same characters, faster; at
 * most 32 characters); returns the end. */
static char *put_cell(char *p, double v)
{
    char b[32];
    size_t len = strlen(wc_format_g(b, v, 12));
    *p++ = ',';
    memcpy(p, b, len);
    return p + len;
}

int wc_cmd_sweep(wc_cli_t *cli)
{
    wc_model_t *model = NULL;
    wc_sweep_t *sw = NULL;
    wc_sweep_axis_t axes[WC_SWEEP_MAX_AXES];
    wc_grid_t grid = {0, NULL};
    double *out = NULL;
    char *identity = NULL, ride_id[8192] = "", *line = NULL;
    size_t series[WC_SWEEP_MAX_SERIES], ns = 0, naxes = 0;
    wc_ride_input_t rin = {{0, NULL, NULL, 0, 0, NULL, NULL}, NULL, 0, 0, 0, 0, 0};
    double *rout = NULL, *sout = NULL;
    surf_cols_t sc;
    char *surf_id = NULL;
    memset(&sc, 0, sizeof sc);
    wc_output_t o = WC_OUTPUT_INIT;
    int failed = 0;
    int status = WC_OK;
    if (cli->npos != 1) {
        status = wc_error(WC_EINPUT, "sweep: expected one MODEL file, got %zu "
                          "arguments (see wcfit sweep --help)",
                          cli->npos);
        goto cleanup;
    }
    if (cli->format_given && cli->out_format != WC_FORMAT_CSV &&
        (cli->resume || cli->shard_n > 1 || cli->identity)) {
        status = wc_error(WC_EINPUT, "--format %s: shards, resumable sweeps and identities "
                          "are CSV (--format csv)",
                          cli->out_format == WC_FORMAT_JSON ? "json" : "table");
        goto cleanup;
    }
    if (cli->nvary == 0 || cli->nvary > WC_SWEEP_MAX_AXES) {
        status = wc_error(WC_EINPUT, "sweep: give 1 to %d --vary PATH=LO:HI:N[:log]",
                          WC_SWEEP_MAX_AXES);
        goto cleanup;
    }
    if ((status = wc_cli_model(cli, &model)) ||
        (status = wc_cli_sweep_series(cli, model, series, &ns)))
        goto cleanup;
    /* ride columns: seat_percent and every mass's weighted r.m.s. on
       ISO 2631-1's band (--fmin/--fmax set the peaks' grid) */
    int ride = cli->road || cli->psd, surf = cli->surface != NULL;
    if (cli->freq_list || cli->input || (cli->dt > 0 && !surf) || cli->summary || cli->events) {
        status = wc_error(WC_EINPUT, "sweep: --freq, --input, --summary and --events are not "
                          "sweep options, nor --dt without --surface (ride columns take "
                          "--road or --psd, --weighting, --wheelbase, --duration)");
        goto cleanup;
    }
    if (!ride && !surf && (cli->weighting || cli->wheelbase > 0 || cli->duration > 0 ||
                           cli->speed > 0 || cli->have_start)) {
        status = wc_error(WC_EINPUT, "sweep: --weighting, --wheelbase, --duration, --start and "
                          "--speed are for ride or surface columns: give --road A..H --speed "
                          "V, --psd FILE or --surface SPEC --speed V");
        goto cleanup;
    }
    if (surf) {
        if (!(surf_id = malloc(8192))) {
            status = wc_error(WC_EFAIL, "out of memory");
            goto cleanup;
        }
        if ((status = surf_cols(cli, model, &sc, surf_id, 8192)))
            goto cleanup;
    }
    if (ride && ((status = wc_cli_ride_input(cli, model, "sweep", 0.5, 80, 4000, &rin)) ||
                 (status = ride_text(cli, model, &rin, ride_id, sizeof ride_id))))
        goto cleanup;
    size_t dn;
    const char *dname;
    wc_sample_t design = sweep_design(cli, &dn, &dname);
    int sampling = design != WC_SAMPLE_GRID;
    for (; naxes < cli->nvary; naxes++)
        if ((status = wc_cli_axis(model, cli->vary[naxes], !sampling,
                                          &axes[naxes])))
            goto cleanup;
    if ((status = wc_cli_grid(cli, &grid, 0.05)))
        goto cleanup;
    double want = design == WC_SAMPLE_SOBOL    ? (double) dn * (double) (naxes + 2)
                  : design == WC_SAMPLE_MORRIS ? (double) dn * (double) (naxes + 1)
                  : sampling                   ? (double) dn
                                               : 1;
    for (size_t a = 0; a < naxes && !sampling; a++)
        want *= (double) axes[a].n;
    size_t limit = cli->max_points ? cli->max_points : WC_SWEEP_DEFAULT_POINTS;
    if (want > (double) limit) {
        status = wc_error(WC_EINPUT, "sweep of %.6g points is over the limit of "
                          "%zu (raise it with --max-points, up to %lu)",
                          want, limit, WC_SWEEP_MAX_POINTS);
        goto cleanup;
    }
    if ((status = sweep_identity(cli, model, axes, naxes, series, ns,
                                 (unsigned long long) want, ride ? ride_id : NULL, surf_id, &identity)))
        goto cleanup;
    if (cli->identity) { /* what --resume and merge compare, nothing run */
        fputs(identity, stdout);
        goto cleanup;
    }
    if (cli->resume && !cli->output) {
        status = wc_error(WC_EINPUT, "--resume needs -o FILE");
        goto cleanup;
    }
    if (cli->resume) {
        int complete;
        if ((status = resume_check(cli, identity, &complete)) || complete)
            goto cleanup;
    }
    status = wc_sweep_alloc(model, axes, naxes, design, dn, cli->seed, series, ns, &grid, &sw);
    naxes = 0; /* the sweep owns the axes now */
    if (status)
        goto cleanup;
    wc_sweep_set_peak_grid(sw, cli->peak_grid);
    size_t np = wc_sweep_npoints(sw), nv = wc_sweep_nvalues(sw);
    size_t mine = np > cli->shard_i ? (np - cli->shard_i - 1) / cli->shard_n + 1 : 0;
    out = wc_malloc_n(mine, nv, sizeof *out);
    if (!out) {
        status = wc_error(WC_EFAIL, "out of memory for %zu points", mine);
        goto cleanup;
    }
    /* the output is checked and created before the sweep runs */
    if ((status = wc_output_open(&o, cli->output)))
        goto cleanup;
    size_t done = 0;
    /* the sweep's watcher polls every 0.1 s: only when the line is drawn */
    wc_progress_start(cli, "sweep", mine);
    status = wc_sweep_run(sw, cli->sweep_direct ? WC_SWEEP_DIRECT : WC_SWEEP_FAST,
                          cli->threads, cli->shard_i, cli->shard_n, out, &done, NULL,
                          wc_progress_drawing() ? wc_progress_set : NULL);
    wc_progress_stop();
    failed = status;
    char partial[4096] = "";
    if (failed && done == 0)
        goto cleanup;
    if (failed) { /* keep what was computed: the points before the failure */
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        if (cli->output) { /* FILE stays as it was; FILE.partial gets them */
            wc_output_close(&o, 0);
            snprintf(partial, sizeof partial, "%s.partial", cli->output);
            int st = wc_output_open(&o, partial);
            if (st) {
                status = st;
                goto cleanup;
            }
        }
        wc_error(failed, "%s; the %zu points before it are in %s", msg, done,
                 cli->output ? partial : "the output");
        mine = done;
    }
    size_t nr = ride ? 1 + wc_model_n_masses(model) : 0;
    if (ride && mine > 0) { /* the ride columns of the points computed */
        if (!(rout = wc_malloc_n(mine, nr, sizeof *rout))) {
            status = wc_error(WC_EFAIL, "out of memory for %zu points", mine);
            goto cleanup;
        }
        wc_progress_start(cli, "sweep: ride columns", mine);
        int st = wc_sweep_ride(sw, &rin, cli->shard_i, cli->shard_n, mine, cli->threads,
                               wc_progress_drawing() ? wc_progress_set : NULL, rout, nr);
        wc_progress_stop();
        if (st) {
            status = st;
            goto cleanup;
        }
    }
    size_t nsc = sc.in.nnames;
    if (surf && mine > 0) { /* the surface columns of the points computed */
        if (!(sout = wc_malloc_n(mine, nsc, sizeof *sout))) {
            status = wc_error(WC_EFAIL, "out of memory for %zu points", mine);
            goto cleanup;
        }
        wc_progress_start(cli, "sweep: surface columns", mine);
        int st = wc_sweep_surface(sw, &sc.in, cli->shard_i, cli->shard_n, mine, cli->threads,
                                  wc_progress_drawing() ? wc_progress_set : NULL, sout, nsc);
        wc_progress_stop();
        if (st) {
            status = st;
            goto cleanup;
        }
    }
    for (size_t k = 0; k < mine * nsc; k++)
        if (!isfinite(sout[k])) {
            status = wc_error(WC_EFAIL, "sweep point %zu: %s is not defined",
                              cli->shard_i + (k / nsc) * cli->shard_n, sc.names[k % nsc]);
            goto cleanup;
        }
    for (size_t k = 0; k < mine * nv; k++) /* every number, before printing */
        if (!isfinite(out[k])) {
            status = wc_error(WC_EFAIL, "sweep point %zu: a non-finite result",
                              cli->shard_i + (k / nv) * cli->shard_n);
            goto cleanup;
        }
    for (size_t k = 0; k < mine * nr; k++)
        if (!isfinite(rout[k])) {
            status = wc_error(WC_EFAIL, "sweep point %zu: a non-finite ride quantity",
                              cli->shard_i + (k / nr) * cli->shard_n);
            goto cleanup;
        }
    /* identity, shard, header */
    fputs(identity, o.fp);
    wc_sweepfile_write_shard(o.fp, (unsigned long) cli->shard_i,
                             (unsigned long) cli->shard_n, (unsigned long long) np);
    fputs("point", o.fp);
    for (size_t a = 0; a < cli->nvary; a++) {
        const char *eq = strchr(cli->vary[a], '=');
        fprintf(o.fp, ",%.*s", (int) (eq - cli->vary[a]), cli->vary[a]);
    }
    for (size_t s = 0; s < ns; s++) {
        const char *name = wc_series_name(model, series[s]);
        fprintf(o.fp, ",%s_peak,%s_freq_hz,%s_phase_deg", name, name, name);
    }
    fputs(",f1_hz", o.fp);
    if (ride) {
        fputs(",seat_percent", o.fp);
        for (size_t i = 0; i < wc_model_n_masses(model); i++)
            fprintf(o.fp, ",%s_wrms_ms2", wc_model_mass(model, i)->name);
    }
    for (size_t q = 0; q < nsc; q++)
        fprintf(o.fp, ",%s", sc.names[q]);
    fputc('\n', o.fp);
    /* each row built in line and written at once */
    line = malloc(33 * (2 + cli->nvary + nv + nr + nsc));
    if (!line) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (size_t k = 0; k < mine; k++) {
        size_t p = cli->shard_i + k * cli->shard_n;
        char *e = line + snprintf(line, 33, "%zu", p);
        for (size_t a = 0; a < cli->nvary; a++)
            e = put_cell(e, wc_sweep_value(sw, p, a));
        for (size_t v = 0; v < nv; v++)
            e = put_cell(e, out[k * nv + v]);
        for (size_t v = 0; v < nr; v++)
            e = put_cell(e, rout[k * nr + v]);
        for (size_t v = 0; v < nsc; v++)
            e = put_cell(e, sout[k * nsc + v]);
        *e++ = '\n';
        fwrite(line, 1, (size_t) (e - line), o.fp);
    }
cleanup:
    /* a failed sweep still commits the rows it kept (to FILE.partial) */
    status = wc_output_end(&o, status, status == WC_OK || failed);
    for (size_t a = 0; a < naxes; a++)
        free(axes[a].path);
    free(out);
    free(rout);
    free(sout);
    free(surf_id);
    surf_cols_clear(&sc);
    free(line);
    free(identity);
    wc_ride_input_clear(&rin);
    wc_grid_clear(&grid);
    wc_sweep_free(sw);
    wc_model_free(model);
    return status;
}

/* ---- merge -------------------------------------------------------------- */

int wc_cmd_merge(wc_cli_t *cli)
{
    wc_sweepfile_t *f = NULL, **by = NULL;
    size_t nf = 0;
    wc_output_t o = WC_OUTPUT_INIT;
    int status = WC_OK;
    if (cli->npos < 1) {
        status = wc_error(WC_EINPUT, "merge: expected shard files (see wcfit "
                          "merge --help)");
        goto cleanup;
    }
    f = calloc(cli->npos, sizeof *f);
    if (!f) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (; nf < cli->npos; nf++) {
        char *buf = NULL;
        size_t len;
        const char *name = cli->pos[nf];
        if ((status = wc_file_read(name, (size_t) 1 << 34, &buf, &len)))
            goto cleanup;
        status = wc_sweepfile_parse(name, buf, len, &f[nf]);
        free(buf);
        if (status)
            goto cleanup;
        const wc_sweepfile_t *a = &f[0], *b = &f[nf];
        if (!b->complete) {
            status = wc_error(WC_EINPUT, "%s: shard %lu/%lu is incomplete (%s)",
                              name, b->shard_i, b->shard_n, b->why);
            nf++;
            goto cleanup;
        }
        if (nf == 0)
            continue;
        if ((status = wc_sweepfile_same(a->name, a->identity, name, b->identity))) {
            nf++;
            goto cleanup;
        }
        if (b->shard_n != a->shard_n) {
            status = wc_error(WC_EINPUT, "%s is shard %lu/%lu, %s is %lu/%lu: "
                              "shards of one split are merged",
                              name, b->shard_i, b->shard_n, a->name, a->shard_i,
                              a->shard_n);
            nf++;
            goto cleanup;
        }
        if (strcmp(a->header, b->header) != 0) {
            status = wc_error(WC_EINPUT, "%s: header differs from %s's", name,
                              a->name);
            nf++;
            goto cleanup;
        }
    }
    unsigned long n = f[0].shard_n;
    by = calloc(n, sizeof *by);
    if (!by) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto cleanup;
    }
    for (size_t k = 0; k < nf; k++) {
        unsigned long i = f[k].shard_i;
        if (by[i]) {
            status = wc_error(WC_EINPUT, "%s and %s are both shard %lu/%lu",
                              by[i]->name, f[k].name, i, n);
            goto cleanup;
        }
        by[i] = &f[k];
    }
    for (unsigned long i = 0; i < n; i++)
        if (!by[i]) {
            status = wc_error(WC_EINPUT, "shard %lu/%lu is missing", i, n);
            goto cleanup;
        }
    if ((status = wc_output_open(&o, cli->output)))
        goto cleanup;
    fputs(f[0].identity, o.fp);
    wc_sweepfile_write_shard(o.fp, 0, 1, f[0].points);
    fprintf(o.fp, "%s\n", f[0].header);
    for (unsigned long long p = 0; p < f[0].points; p++)
        fprintf(o.fp, "%s\n", by[p % n]->rows[p / n]);
cleanup:
    status = wc_output_end(&o, status, status == WC_OK);
    for (size_t k = 0; f && k < nf; k++)
        wc_sweepfile_clear(&f[k]);
    free(f);
    free(by);
    return status;
}
