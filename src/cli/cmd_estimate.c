/* cmd_estimate.c: "wcfit estimate": transmissibility with its
 * uncertainty from recordings (spectral.h): Welch spectra of an input
 * channel and response channels over one or more runs, an estimator (H1,
 * H2, Hv), the coherence and the random errors, written as a data file
 * that "wcfit fit" reads; --psd FILE writes the input's spectrum as a PSD
 * that "wcfit seat --psd" reads. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "csv.h"
#include "error.h"
#include "file.h"
#include "recording.h"
#include "spectral.h"

#define MAX_RUNS 256
#define MAX_RESPONSES 16
#define DEFAULT_RESOLUTION 0.25 /* Hz */
#define FEW_AVERAGES 8          /* fewer equivalent averages: warned */

typedef struct {
    wc_recording_t *rec[MAX_RUNS];
    size_t nrun;
    const char *resp[MAX_RESPONSES];
    char resp_buf[1024];
    size_t nresp;
    size_t chan[MAX_RUNS][MAX_RESPONSES + 1]; /* per run: input, responses */
    double fs;
    size_t nperseg, noverlap;
    const wc_window_t *win;
    const wc_detrend_t *det;
    const wc_estimator_t *est;
} est_t;

static void est_clear(est_t *E)
{
    for (size_t k = 0; k < E->nrun; k++)
        wc_recording_free(E->rec[k]);
}

/* The names of a table of choices, "a, b or c", into buf. */
#define CHOICES(table, buf)                                                              \
    do {                                                                                 \
        size_t n_ = 0, len_ = 0;                                                         \
        while ((table)[n_].name)                                                         \
            n_++;                                                                        \
        for (size_t i_ = 0; i_ < n_ && len_ < sizeof(buf); i_++)                        \
            len_ += (size_t) snprintf((buf) + len_, sizeof(buf) - len_, "%s%s",         \
                                      i_ == 0 ? "" : i_ + 1 == n_ ? " or " : ", ",       \
                                      (table)[i_].name);                                 \
    } while (0)

static int choose(est_t *E, const wc_cli_t *cli)
{
    char buf[200];
    E->win = cli->window ? wc_window_lookup(cli->window) : &wc_windows[0];
    if (!E->win) {
        CHOICES(wc_windows, buf);
        return wc_error(WC_EINPUT, "--window: unknown window '%.64s' (expected %s)",
                        cli->window, buf);
    }
    E->det = cli->detrend ? wc_detrend_lookup(cli->detrend) : &wc_detrends[1];
    if (!E->det) {
        CHOICES(wc_detrends, buf);
        return wc_error(WC_EINPUT, "--detrend: unknown detrend '%.64s' (expected %s)",
                        cli->detrend, buf);
    }
    E->est = cli->estimator ? wc_estimator_lookup(cli->estimator) : &wc_estimators[0];
    if (!E->est) {
        CHOICES(wc_estimators, buf);
        return wc_error(WC_EINPUT, "--estimator: unknown estimator '%.64s' (expected %s)",
                        cli->estimator, buf);
    }
    return WC_OK;
}

/* The channel called name in run k, or an error listing its channels. */
static int channel(const wc_recording_t *r, const char *name, const char *opt, size_t *out)
{
    *out = wc_recording_channel(r, name);
    if (*out != WC_REC_NONE)
        return WC_OK;
    char list[600];
    size_t len = 0;
    for (size_t c = 0; c < r->nch && len < sizeof list; c++)
        len += (size_t) snprintf(list + len, sizeof list - len, "%s%s", c ? ", " : "",
                                 r->name[c]);
    return wc_error(WC_EINPUT, "%s %.64s: %s has no such channel (it has: %s)", opt, name,
                    r->file, list);
}

static int load_runs(est_t *E, const wc_cli_t *cli)
{
    int status;
    if (cli->npos < 1)
        return wc_error(WC_EINPUT, "estimate: expected one or more RECORDING files");
    if (cli->npos > MAX_RUNS)
        return wc_error(WC_EINPUT, "estimate: at most %d recordings, got %zu", MAX_RUNS,
                        cli->npos);
    if (!cli->input || !cli->response)
        return wc_error(WC_EINPUT, "estimate: give --input CH (the excitation, e.g. frame) "
                        "and --response CH[,CH...] (e.g. seat)");
    if (strlen(cli->response) >= sizeof E->resp_buf)
        return wc_error(WC_EINPUT, "--response: too long");
    strcpy(E->resp_buf, cli->response);
    for (char *save = NULL, *t = strtok_r(E->resp_buf, ",", &save); t;
         t = strtok_r(NULL, ",", &save)) {
        if (E->nresp == MAX_RESPONSES)
            return wc_error(WC_EINPUT, "--response: at most %d channels", MAX_RESPONSES);
        if (strcmp(t, cli->input) == 0)
            return wc_error(WC_EINPUT, "--response %.64s: it is the --input channel", t);
        for (size_t j = 0; j < E->nresp; j++)
            if (strcmp(E->resp[j], t) == 0)
                return wc_error(WC_EINPUT, "--response: %.64s is given twice", t);
        E->resp[E->nresp++] = t;
    }
    if (E->nresp == 0)
        return wc_error(WC_EINPUT, "--response: name a channel");
    for (size_t k = 0; k < cli->npos; k++) {
        if ((status = wc_cli_recording(cli, cli->pos[k], WC_REC_SHA256, &E->rec[k])))
            return status;
        E->nrun++;
        const wc_recording_t *r = E->rec[k], *r0 = E->rec[0];
        for (size_t i = 0; i < k; i++)
            if (strcmp(E->rec[i]->sha256, r->sha256) == 0)
                return wc_error(WC_EINPUT, "%s has the same bytes as %s: one run given twice "
                                "would count twice", r->file, E->rec[i]->file);
        if (!(fabs(r->rate_hz / r0->rate_hz - 1) <= 1e-9))
            return wc_error(WC_EINPUT, "%s is sampled at %.10g Hz and %s at %.10g Hz: the runs "
                            "of one estimate share a rate (resample first)", r->file,
                            r->rate_hz, r0->file, r0->rate_hz);
        if (strcmp(r->units, r0->units) != 0)
            return wc_error(WC_EINPUT, "%s is in %s and %s in %s: the runs share their units",
                            r->file, r->units, r0->file, r0->units);
        if ((status = channel(r, cli->input, "--input", &E->chan[k][0])))
            return status;
        for (size_t j = 0; j < E->nresp; j++)
            if ((status = channel(r, E->resp[j], "--response", &E->chan[k][j + 1])))
                return status;
        for (size_t j = 0; j <= E->nresp; j++) {
            size_t c = E->chan[k][j];
            if (r->clipped[c])
                fprintf(stderr, "wcfit: warning: %s: channel %s has %zu samples in runs of %d "
                        "or more at its extreme value: clipped?\n", r->file, r->name[c],
                        r->clipped[c], WC_REC_CLIP_RUN);
        }
    }
    E->fs = E->rec[0]->rate_hz;
    return WC_OK;
}

static int segments(est_t *E, const wc_cli_t *cli)
{
    double fs = E->fs, len;
    size_t nmin = E->rec[0]->n;
    for (size_t k = 1; k < E->nrun; k++)
        nmin = E->rec[k]->n < nmin ? E->rec[k]->n : nmin;
    if (cli->segment > 0 && cli->resolution > 0)
        return wc_error(WC_EINPUT, "give --segment or --resolution, not both");
    len = cli->segment > 0 ? cli->segment
          : 1 / (cli->resolution > 0 ? cli->resolution : DEFAULT_RESOLUTION);
    double ns = floor(len * fs + 0.5);
    if (!(ns >= 4) || ns > (double) nmin) {
        const char *what = cli->segment > 0 ? "--segment" : cli->resolution > 0
                                                                ? "--resolution"
                                                                : "the default resolution";
        return wc_error(WC_EINPUT, "%s: a segment of %.6g s is %.0f samples at %.10g Hz: it "
                        "must be at least 4 and at most the shortest run's %zu (%.6g s)",
                        what, len, ns, fs, nmin, (double) nmin / fs);
    }
    E->nperseg = (size_t) ns;
    double ov = cli->have_overlap ? cli->overlap : 0.5;
    E->noverlap = (size_t) floor(ov * (double) E->nperseg + 0.5);
    if (E->noverlap >= E->nperseg)
        E->noverlap = E->nperseg - 1;
    return WC_OK;
}

/* The output file name for response j: the -o name, with {} replaced by
   the channel when there are several responses. */
static int out_name(const est_t *E, const wc_cli_t *cli, size_t j, char *buf, size_t size)
{
    if (E->nresp == 1) {
        snprintf(buf, size, "%s", cli->output ? cli->output : "-");
        return WC_OK;
    }
    const char *brace = cli->output ? strstr(cli->output, "{}") : NULL;
    if (!brace)
        return wc_error(WC_EINPUT, "several --response channels write one data file each: "
                        "give -o with {} for the channel's name (e.g. -o est_{}.csv)");
    snprintf(buf, size, "%.*s%s%s", (int) (brace - cli->output), cli->output, E->resp[j],
             brace + 2);
    return WC_OK;
}

/* "# source:" text: the runs, channels and method. */
static void source_line(FILE *fp, const est_t *E, const wc_cli_t *cli, size_t j,
                        const wc_welch_t *w)
{
    fprintf(fp, "# source: wcfit estimate of");
    for (size_t k = 0; k < E->nrun; k++)
        fprintf(fp, "%s %s (sha256:%s)", k ? "," : "", E->rec[k]->file, E->rec[k]->sha256);
    fprintf(fp, "; input %s, response %s, %s; %.10g Hz; segments of %zu samples (%.6g s, "
            "%.6g Hz bins), overlap %zu samples (%.3g), window %s, detrend %s, estimator %s; "
            "%zu segments (%.4g equivalent independent averages)\n",
            cli->input, E->resp[j], E->rec[0]->units, E->fs, E->nperseg,
            (double) E->nperseg / E->fs, E->fs / (double) E->nperseg, E->noverlap,
            (double) E->noverlap / (double) E->nperseg, E->win->name, E->det->name,
            E->est->name, wc_welch_segments(w), wc_welch_equivalent(w));
}

static int write_estimate(const est_t *E, const wc_cli_t *cli, size_t j, const wc_welch_t *w,
                          const double *pxx)
{
    size_t nb = wc_welch_bins(w);
    double *pyy = wc_malloc_n(nb, 1, sizeof *pyy), *pxy = wc_malloc_n(nb, 2, sizeof *pxy);
    char path[1200], obs[256];
    wc_output_t o = WC_OUTPUT_INIT;
    int status = pyy && pxy ? WC_OK : wc_error(WC_EFAIL, "out of memory");
    if (!status && !(status = wc_welch_spectra(w, E->fs, j + 1, pyy, pxy)))
        status = out_name(E, cli, j, path, sizeof path);
    if (!status)
        status = wc_output_open(&o, strcmp(path, "-") == 0 ? NULL : path);
    if (status)
        goto done;
    snprintf(obs, sizeof obs, "%s_transmissibility", E->resp[j]);
    FILE *fp = o.fp;
    double nd = wc_welch_equivalent(w), df = E->fs / (double) E->nperseg;
    double fmin = cli->have_fmin ? cli->fmin : df, fmax = cli->have_fmax ? cli->fmax : E->fs / 2;
    size_t kept = 0, low = 0, floored = 0, inrange = 0;
    size_t step = cli->all_bins ? 1 : E->win->spacing, k0 = 0;
    /* first the rows, to say in the header what was dropped */
    char *rows = NULL;
    size_t rlen = 0;
    FILE *rf = open_memstream(&rows, &rlen);
    if (!rf) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto done;
    }
    for (size_t k = 1; k < nb; k++) {
        double f = (double) k * df, H[2], coh, err;
        if (f < fmin * (1 - 1e-12) || f > fmax * (1 + 1e-12))
            continue;
        if (!k0)
            k0 = k;
        if ((k - k0) % step)
            continue;
        inrange++;
        wc_estimate_bin(E->est, pxx[k], pyy[k], pxy + 2 * k, nd, H, &coh, &err);
        double mag = hypot(H[0], H[1]);
        if (!(coh > cli->min_coherence) || !isfinite(err) || !isfinite(mag) || !(mag > 0)) {
            low++;
            continue;
        }
        /* no estimate is surer than its rounding */
        double sd = err * mag, psd = err * 180 / M_PI, sfloor = 4 * DBL_EPSILON;
        if (!(sd > sfloor * mag)) {
            sd = sfloor * mag;
            psd = sfloor * 180 / M_PI;
            floored++;
        }
        fprintf(rf, "%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", f, mag, sd,
                atan2(H[1], H[0]) * 180 / M_PI, psd, coh);
        kept++;
    }
    if (fclose(rf) != 0) {
        free(rows);
        status = wc_error(WC_EFAIL, "out of memory");
        goto done;
    }
    if (kept == 0) {
        free(rows);
        status = wc_error(WC_EINPUT, "%s over %s: no bin within %.6g..%.6g Hz has a coherence "
                          "above %g (%zu bins in range)", E->resp[j], cli->input, fmin, fmax,
                          cli->min_coherence, inrange);
        goto done;
    }
    fprintf(fp, "# wcfit estimate: %s over %s, %s\n", E->resp[j], cli->input, E->est->description);
    fprintf(fp, "# observable: %s\n", cli->observable ? cli->observable : obs);
    source_line(fp, E, cli, j, w);
    fprintf(fp, "# sd: the random error of |H| (Bendat & Piersol, Table 9.6: sqrt(1 - "
            "coherence) / (|coherence|^1/2 sqrt(2 n_d)) |H|), n_d = %.4g; the bias error of a "
            "resonance narrower than a few bins is not in it\n", nd);
    if (step > 1)
        fprintf(fp, "# bins: every %zu%s of the %.6g Hz bins (%s: neighbouring bins' errors "
                "are correlated by %.2f; these by under 0.05, so a fit may count them as "
                "independent); --all-bins writes every bin\n", step, step == 2 ? "nd" : "th",
                df, E->win->name, E->win->rho1);
    else if (E->win->spacing > 1)
        fprintf(fp, "# bins: every bin (--all-bins): %s's neighbouring bins' errors are "
                "correlated by %.2f, which a fit counting them as independent ignores: its "
                "standard errors are too small\n", E->win->name, E->win->rho1);
    if (low)
        fprintf(fp, "# dropped: %zu of %zu bins in %.6g..%.6g Hz with a coherence at or below "
                "%g (or none)\n", low, inrange, fmin, fmax, cli->min_coherence);
    if (floored)
        fprintf(fp, "# floored: %zu bins' sd at 4 eps |H| (coherence 1 to rounding)\n", floored);
    fprintf(fp, "freq_hz,transmissibility,sd,phase_deg,phase_sd_deg,coherence\n");
    fwrite(rows, 1, rlen, fp);
    free(rows);
    if (nd < FEW_AVERAGES)
        fprintf(stderr, "wcfit: warning: %s over %s: %.3g equivalent averages: the random "
                "errors are large and themselves uncertain (shorter segments or more runs "
                "give more)\n", E->resp[j], cli->input, nd);
done:
    status = wc_output_end(&o, status, status == WC_OK);
    free(pyy);
    free(pxy);
    return status;
}

/* Writes the input's PSD into o (opened before the estimates, so that no
   estimate may name the same file) and closes it. */
static int write_psd(const est_t *E, const wc_cli_t *cli, const wc_welch_t *w,
                     const double *pxx, wc_output_t *o_)
{
    const char *u = E->rec[0]->units, *quantity;
    if (strcmp(u, "m/s^2") == 0 || strcmp(u, "m/s2") == 0)
        quantity = "acceleration";
    else if (strcmp(u, "m") == 0)
        quantity = "displacement";
    else
        return wc_error(WC_EINPUT, "--psd: the recordings' units '%.32s' are neither m/s^2 "
                        "nor m: a PSD for wcfit seat is of one of those", u);
    wc_output_t o = *o_;
    int status = WC_OK;
    double df = E->fs / (double) E->nperseg;
    double fmin = cli->have_fmin ? cli->fmin : df, fmax = cli->have_fmax ? cli->fmax : E->fs / 2;
    fprintf(o.fp, "# wcfit estimate: the one-sided PSD of %s ((%s)^2/Hz)\n# quantity: %s\n",
            cli->input, u, quantity);
    fprintf(o.fp, "# source: Welch, %zu segments of %zu samples at %.10g Hz, window %s, "
            "detrend %s, of", wc_welch_segments(w), E->nperseg, E->fs, E->win->name,
            E->det->name);
    for (size_t k = 0; k < E->nrun; k++)
        fprintf(o.fp, "%s %s (sha256:%s)", k ? "," : "", E->rec[k]->file, E->rec[k]->sha256);
    fprintf(o.fp, "\nfreq_hz,psd\n");
    size_t rows = 0;
    for (size_t k = 1; k < wc_welch_bins(w); k++) {
        double f = (double) k * df;
        if (f < fmin * (1 - 1e-12) || f > fmax * (1 + 1e-12))
            continue;
        fprintf(o.fp, "%.12g,%.12g\n", f, pxx[k]);
        rows++;
    }
    if (rows < 2)
        status = wc_error(WC_EINPUT, "--psd: %zu bins in %.6g..%.6g Hz: a PSD needs 2", rows,
                          fmin, fmax);
    status = wc_output_end(&o, status, status == WC_OK);
    *o_ = o;
    return status;
}

int wc_cmd_estimate(wc_cli_t *cli)
{
    est_t E;
    wc_welch_t *w = NULL;
    double *pxx = NULL;
    wc_output_t po = WC_OUTPUT_INIT;
    memset(&E, 0, sizeof E);
    int status;
    if (cli->have_fmin && cli->have_fmax && !(cli->fmax > cli->fmin))
        return wc_error(WC_EINPUT, "--fmin %g must be below --fmax %g", cli->fmin, cli->fmax);
    if ((status = choose(&E, cli)) || (status = load_runs(&E, cli)) ||
        (status = segments(&E, cli)) ||
        (status = wc_welch_alloc(E.nresp + 1, E.nperseg, E.noverlap, E.win, E.det, &w)) ||
        (cli->psd && (status = wc_output_open(&po, cli->psd))))
        goto done;
    if (cli->have_fmin && !(cli->fmin <= E.fs / 2)) {
        status = wc_error(WC_EINPUT, "--fmin %g Hz is above the recordings' Nyquist frequency "
                          "%.10g Hz", cli->fmin, E.fs / 2);
        goto done;
    }
    for (size_t k = 0; k < E.nrun; k++) {
        const double *x[MAX_RESPONSES + 1];
        for (size_t j = 0; j <= E.nresp; j++)
            x[j] = E.rec[k]->x + E.chan[k][j] * E.rec[k]->n;
        wc_welch_add(w, x, E.rec[k]->n);
    }
    if (!(pxx = wc_malloc_n(wc_welch_bins(w), 1, sizeof *pxx))) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto done;
    }
    if ((status = wc_welch_spectra(w, E.fs, 0, pxx, NULL)))
        goto done;
    for (size_t j = 0; j < E.nresp && !status; j++)
        status = write_estimate(&E, cli, j, w, pxx);
    if (!status && cli->psd)
        status = write_psd(&E, cli, w, pxx, &po);
done:
    status = wc_output_end(&po, status, 0); /* still open only if not written */
    free(pxx);
    wc_welch_free(w);
    est_clear(&E);
    return status;
}
