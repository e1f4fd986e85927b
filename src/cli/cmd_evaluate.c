/* cmd_evaluate.c: "wcfit evaluate": ISO 2631-1 values of recorded
 * accelerations (exposure.h): per channel, per axis with their vector sum
 * and the daily exposure A(8), or SEAT from a seat and a floor channel,
 * each run of the recordings on its own and, for SEAT, over the runs. */
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "csv.h"
#include "error.h"
#include "exposure.h"
#include "file.h"
#include "recording.h"
#include "ride.h"
#include "shock.h"

#define MAX_RUNS 256
#define MAX_CH 16
#define TAU 1.0 /* s: ISO 2631-1's running r.m.s. */
#define WC_AW_ERROR_WARN 0.01 /* a_w's error from the digital filter: warned above */

typedef struct {
    const char *label;             /* channel, or "x" etc. for an axis */
    const char *chan;              /* the recording's channel */
    const wc_weighting_t *w;
    double k;                      /* multiplying factor (axes) */
} item_t;

typedef struct {
    FILE *fp;
    int table;
} out_t;

/* A CSV row run,what,q,v (nothing for a table); a file or channel name
   may hold a comma. */
static void row_text(const out_t *o, const char *run, const char *what, const char *q,
                     const char *v)
{
    if (o->table)
        return;
    wc_csv_field(o->fp, run);
    fputc(',', o->fp);
    wc_csv_field(o->fp, what);
    fprintf(o->fp, ",%s,", q);
    wc_csv_field(o->fp, v);
    fputc('\n', o->fp);
}

static void row(const out_t *o, const char *run, const char *what, const char *q, double v)
{
    char buf[32];
    if (!isfinite(v)) /* an undefined value (MTVV of a short record) is left out */
        return;
    snprintf(buf, sizeof buf, "%.12g", v);
    row_text(o, run, what, q, buf);
}

/* The ISO 2631-1 band the weighting's deviation is reported over. */
static void band(const wc_weighting_t *w, double fs, double *lo, double *hi)
{
    *lo = w ? 1.25 * w->f1 : 0.5;
    *hi = w ? 0.8 * w->f2 : 80;
    if (*hi > 0.4 * fs)
        *hi = 0.4 * fs;
}

/* Weights channel c of r (its offset, the mean, removed into *offset)
   into a new array and computes its values. */
static int evaluate(const wc_recording_t *r, size_t c, const wc_weighting_t *w,
                    wc_exposure_t *e, double *offset, double *dev, double *dev_hz,
                    double *aw_err, int *offset_sig)
{
    wc_wfilter_t f;
    int status = wc_wfilter_init(&f, w, r->rate_hz);
    if (status) {
        char msg[400];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        return wc_error(status, "%s, channel %s: %s", r->file, r->name[c], msg);
    }
    double *aw = wc_malloc_n(r->n, 1, sizeof *aw), lo, hi;
    if (!aw)
        return wc_error(WC_EFAIL, "out of memory");
    double sd;
    *offset = wc_exposure_weigh(&f, r->x + c * r->n, r->n, aw, &sd);
    *offset_sig = fabs(*offset) > 0.01 * sd; /* more than noise's mean */
    wc_exposure_compute(aw, r->n, r->rate_hz, TAU, e);
    band(w, r->rate_hz, &lo, &hi);
    *dev = hi > lo ? wc_wfilter_deviation(&f, lo, hi, dev_hz) : 0;
    /* a_w's own error, where this signal has its energy */
    *aw_err = wc_wfilter_aw_error(&f, r->x + c * r->n, r->n);
    free(aw);
    return WC_OK;
}

static void print_values(const out_t *o, const char *run, const item_t *it,
                         const wc_exposure_t *e, double offset, double dev, double dev_hz,
                         double aw_err)
{
    if (o->table) {
        if (isnan(e->mtvv))
            fprintf(o->fp, "%-12s %-5s %10.5g %10.5g %7.3f %10s %10s %10.5g %8s %8.3f\n",
                    it->label, it->w ? it->w->name : "none", e->rms, e->peak, e->crest,
                    "undefined", "undefined", e->vdv, "-", e->vdv_ratio);
        else
            fprintf(o->fp, "%-12s %-5s %10.5g %10.5g %7.3f %10.5g %10.5g %10.5g %8.3f %8.3f\n",
                    it->label, it->w ? it->w->name : "none", e->rms, e->peak, e->crest,
                    e->mtvv, e->mtvv_exp, e->vdv, e->mtvv_ratio, e->vdv_ratio);
        return;
    }
    const struct {
        const char *q;
        double v;
    } q[] = {{"duration_s", e->duration_s}, {"aw_ms2", e->rms}, {"peak_ms2", e->peak},
             {"crest", e->crest}, {"mtvv_ms2", e->mtvv}, {"mtvv_exp_ms2", e->mtvv_exp},
             {"vdv_ms175", e->vdv}, {"mtvv_ratio", e->mtvv_ratio},
             {"vdv_ratio", e->vdv_ratio}, {"offset_ms2", offset}, {"weighting_deviation", dev},
             {"weighting_deviation_at_hz", dev_hz}, {"aw_weighting_error", aw_err}};
    for (size_t i = 0; i < sizeof q / sizeof q[0]; i++)
        row(o, run, it->label, q[i].q, q[i].v);
}

static void advice(const out_t *o, const char *label, const wc_exposure_t *e)
{
    if (isnan(e->mtvv))
        fprintf(o->table ? o->fp : stderr, "%s%s: MTVV undefined: the recording (%.3g s) is "
                "shorter than ISO 2631-1's 1 s running r.m.s. window\n",
                o->table ? "  " : "wcfit: warning: ", label, e->duration_s);
    if (!o->table)
        return;
    if (e->mtvv_ratio > 1.5 || e->vdv_ratio > 1.75)
        fprintf(o->fp, "  %s: MTVV/a_w %.3g %s 1.5, VDV/(a_w T^1/4) %.3g %s 1.75: the basic "
                "method may underestimate shocks; report MTVV and VDV too (ISO 2631-1 sec. "
                "6.3.3)\n", label, e->mtvv_ratio, e->mtvv_ratio > 1.5 ? ">" : "<=",
                e->vdv_ratio, e->vdv_ratio > 1.75 ? ">" : "<=");
    if (e->crest > 9)
        fprintf(o->fp, "  %s: crest factor %.3g above 9: the basic method is not enough "
                "(ISO 2631-1 sec. 6.2.1)\n", label, e->crest);
}

/* ISO 2631-1:1997 Annex B's health guidance caution zone (informative)
   for a daily exposure: by the r.m.s. method a8 (a_w sqrt(T / 8 h), the
   largest of the axes with their factors) against 0.45 .. 0.90 m/s^2, by
   the VDV method the daily VDV (the measured one scaled by (t_d/t_m)^1/4,
   the largest of the axes with their factors) against 8.5 .. 17 m/s^1.75;
   never the EU directive's action and limit values, which it prints
   apart. */
#define B_RMS_LO 0.45
#define B_RMS_HI 0.90
#define B_VDV_LO 8.5
#define B_VDV_HI 17.0
static const char *zone(double v, double lo, double hi)
{
    return v < lo ? "below" : v <= hi ? "in" : "above";
}

static void caution_zone(const out_t *o, const char *run, const char *label, double a8,
                         double vdv, double tm_s, double hours)
{
    double dvdv = vdv * pow(3600 * hours / tm_s, 0.25);
    row(o, run, label, "daily_vdv_ms175", dvdv);
    row_text(o, run, label, "caution_zone_rms", zone(a8, B_RMS_LO, B_RMS_HI));
    row_text(o, run, label, "caution_zone_vdv", zone(dvdv, B_VDV_LO, B_VDV_HI));
    if (o->table)
        fprintf(o->fp, "%s: ISO 2631-1 Annex B health guidance caution zone (informative, for "
                "%.3g h a day): r.m.s. method %.4g m/s^2 against %g..%g: %s the zone; VDV "
                "method, daily VDV %.4g m/s^1.75 against %g..%g: %s the zone\n", label, hours,
                a8, B_RMS_LO, B_RMS_HI, zone(a8, B_RMS_LO, B_RMS_HI), dvdv, B_VDV_LO, B_VDV_HI,
                zone(dvdv, B_VDV_LO, B_VDV_HI));
}

/* Annex C's constants for --sex. */
static const wc_shock_annex_t *annex_of(const wc_cli_t *cli)
{
    return wc_shock_annex(strcmp(cli->sex, "female") == 0 ? WC_SHOCK_FEMALE : WC_SHOCK_MALE);
}

/* ISO 2631-5:2018 for channel c of r (--shocks), whose mean is m: the
   spinal response's dose Dz, the daily dose Dzd (the record a day's
   exposure unless --daily-hours says how long), and with --sex Annex C's
   Sd, with --start-age, --years and --days-per-year (ages checked before
   the work) its R and risk. */
static void annex_c(const wc_cli_t *cli, const out_t *o, const char *run, const char *label,
                    double dzd);

static int shocks(const wc_cli_t *cli, const out_t *o, const wc_recording_t *r, size_t c,
                  const char *label, double m, double td_given, double *dz_out)
{
    double *az = wc_malloc_n(r->n, 1, sizeof *az), top, peak = 0;
    size_t np;
    if (!az)
        return wc_error(WC_EFAIL, "out of memory");
    int status = wc_shock_response(r->x + c * r->n, r->n, r->rate_hz, az);
    if (status) {
        free(az);
        return status;
    }
    double dz = wc_shock_dose(az, r->n, &np, &top);
    free(az);
    const double *x = r->x + c * r->n;
    for (size_t i = 0; i < r->n; i++)
        peak = fmax(peak, fabs(x[i] - m));
    double tm = (double) r->n / r->rate_hz, td = td_given > 0 ? td_given : tm;
    double dzd = dz * pow(td / tm, 1.0 / 6);
    *dz_out = dz;
    row(o, r->file, label, "dz_ms2", dz);
    row(o, r->file, label, "shock_peaks", (double) np);
    row(o, r->file, label, "shock_response_peak_ms2", top);
    row(o, r->file, label, "dzd_ms2", dzd);
    if (o->table)
        fprintf(o->fp, "%s: ISO 2631-5 dose Dz %.4g m/s^2 over %zu response peaks (largest "
                "%.4g m/s^2); daily Dzd %.4g m/s^2 for %.4g h a day\n", label, dz, np, top,
                dzd, td / 3600);
    if (peak > WC_SHOCK_SCOPE)
        fprintf(o->table ? o->fp : stderr, "%s%s: a peak of %.4g m/s^2 is beyond ISO 2631-5's "
                "scope (%g m/s^2, 14 g): its dose is an extrapolation\n",
                o->table ? "  " : "wcfit: warning: ", label, peak, WC_SHOCK_SCOPE);
    annex_c(cli, o, r->file, label, dzd);
    return WC_OK;
}

/* Annex C of a daily dose dzd: Sd, and with --years R and the risk. */
static void annex_c(const wc_cli_t *cli, const out_t *o, const char *run, const char *label,
                    double dzd)
{
    if (!cli->sex)
        return;
    const wc_shock_annex_t *a = annex_of(cli);
    double sd = a->mz * dzd;
    row(o, run, label, "sd_mpa", sd);
    if (o->table)
        fprintf(o->fp, "%s: Annex C (%s): daily compressive stress Sd %.4g MPa", label, cli->sex,
                sd);
    if (cli->years) {
        double R = wc_shock_r(a, sd, cli->days_per_year, cli->start_age, cli->years);
        double P = wc_shock_risk(a, R);
        row(o, run, label, "r_factor", R);
        row(o, run, label, "risk", P);
        if (o->table)
            fprintf(o->fp, "; R %.4g, probability of an adverse health effect %.3g (%zu years "
                    "from age %g, %g days a year; strength data of able-bodied and cadaveric "
                    "spines: a wheelchair user's may be weaker)", R, P, cli->years,
                    cli->start_age, cli->days_per_year);
    }
    if (o->table)
        fputc('\n', o->fp);
}

/* --condition-hours H1,H2,...: one per recording, into td (s); their sum at
 * most a day. */
static int condition_hours(const wc_cli_t *cli, size_t nrun, double *td)
{
    const char *p = cli->condition_hours;
    double sum = 0;
    for (size_t k = 0; k < nrun; k++) {
        char *end;
        double h = strtod(p, &end);
        if (end == p || !(h > 0) || !isfinite(h) || (*end && *end != ','))
            return wc_error(WC_EINPUT, "--condition-hours: expected a time > 0 h for each of "
                            "the %zu recordings, got '%.64s'", nrun, cli->condition_hours);
        td[k] = 3600 * h;
        sum += h;
        p = *end ? end + 1 : end;
        if (!*end && k + 1 < nrun)
            return wc_error(WC_EINPUT, "--condition-hours: %zu times for %zu recordings (one "
                            "each)", k + 1, nrun);
    }
    if (*p)
        return wc_error(WC_EINPUT, "--condition-hours: more times than the %zu recordings", nrun);
    if (sum > 24)
        return wc_error(WC_EINPUT, "--condition-hours: %g h is more than a day", sum);
    return WC_OK;
}

/* Items of --channel, --axis or --seat/--floor. */
static int items(const wc_cli_t *cli, item_t *it, size_t *n, char *buf, size_t bufsize,
                 int *mode)
{
    int status;
    const wc_weighting_t *given = NULL;
    int nmodes = !!cli->channel + !!cli->naxes + !!(cli->seat_ch || cli->floor_ch);
    *n = 0;
    if (nmodes != 1)
        return wc_error(WC_EINPUT, "evaluate: give one of --channel CH[,CH...], --axis "
                        "x|y|z=CH (repeatable) or --seat CH --floor CH");
    if (cli->weighting && (status = wc_weighting_pick(cli->weighting, &given)))
        return status;
    if (cli->seat_ch || cli->floor_ch) {
        *mode = 2;
        if (!cli->seat_ch || !cli->floor_ch)
            return wc_error(WC_EINPUT, "SEAT needs --seat CH and --floor CH");
        const wc_weighting_t *w = cli->weighting ? given : wc_weighting_lookup("Wk");
        it[0] = (item_t){"seat", cli->seat_ch, w, 1};
        it[1] = (item_t){"floor", cli->floor_ch, w, 1};
        *n = 2;
        return WC_OK;
    }
    if (cli->channel) {
        *mode = 0;
        if (strlen(cli->channel) >= bufsize)
            return wc_error(WC_EINPUT, "--channel: too long");
        strcpy(buf, cli->channel);
        const wc_weighting_t *w = cli->weighting ? given : wc_weighting_lookup("Wk");
        for (char *save = NULL, *t = strtok_r(buf, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
            if (*n == MAX_CH)
                return wc_error(WC_EINPUT, "--channel: at most %d", MAX_CH);
            it[(*n)++] = (item_t){t, t, w, 1};
        }
        if (*n == 0)
            return wc_error(WC_EINPUT, "--channel: name a channel");
        return WC_OK;
    }
    *mode = 1;
    int health = !cli->purpose || strcmp(cli->purpose, "health") == 0;
    for (size_t a = 0; a < cli->naxes; a++) {
        const char *s = cli->axes[a];
        if (!(s[0] == 'x' || s[0] == 'y' || s[0] == 'z') || s[1] != '=' || !s[2])
            return wc_error(WC_EINPUT, "--axis %.64s: expected x=CH, y=CH or z=CH", s);
        for (size_t b = 0; b < *n; b++)
            if (it[b].label[0] == s[0])
                return wc_error(WC_EINPUT, "--axis %c is given twice", s[0]);
        /* ISO 2631-1 Table 1, seat surface: Wd for x and y, Wk for z; the
           factors of sec. 7.2.3 (health) and 8.2.3 (comfort, seated) */
        const wc_weighting_t *w = cli->weighting ? given
                                  : wc_weighting_lookup(s[0] == 'z' ? "Wk" : "Wd");
        double k = s[0] == 'z' ? 1 : health ? 1.4 : 1;
        it[(*n)++] = (item_t){s[0] == 'x' ? "x" : s[0] == 'y' ? "y" : "z", s + 2, w, k};
    }
    return WC_OK;
}

int wc_cmd_evaluate(wc_cli_t *cli)
{
    wc_recording_t *rec[MAX_RUNS] = {NULL};
    size_t nrun = 0, nit = 0;
    item_t it[MAX_CH];
    char buf[1024];
    int mode = 0, status;
    wc_output_t o = WC_OUTPUT_INIT;
    double seat[MAX_RUNS];
    if (cli->npos < 1 || cli->npos > MAX_RUNS)
        return wc_error(WC_EINPUT, "evaluate: expected 1 to %d RECORDING files, got %zu",
                        MAX_RUNS, cli->npos);
    if ((status = items(cli, it, &nit, buf, sizeof buf, &mode)))
        return status;
    if (cli->daily_hours > 0 && mode == 2)
        return wc_error(WC_EINPUT, "--daily-hours: A(8) is of --axis (or --channel) values, "
                        "not of SEAT");
    if (cli->purpose && mode != 1)
        return wc_error(WC_EINPUT, "--purpose sets the axes' multiplying factors: give --axis");
    if (cli->shocks && mode == 2)
        return wc_error(WC_EINPUT, "--shocks: ISO 2631-5's dose is of a seat's vertical "
                        "acceleration: give --channel CH or --axis z=CH, not SEAT");
    if (!cli->shocks && (cli->sex || cli->years || cli->start_age > 0 || cli->days_per_year > 0))
        return wc_error(WC_EINPUT, "--sex, --start-age, --years and --days-per-year are for "
                        "ISO 2631-5's Annex C: give --shocks");
    if ((cli->years || cli->start_age > 0 || cli->days_per_year > 0) &&
        !(cli->sex && cli->years && cli->start_age > 0 && cli->days_per_year > 0))
        return wc_error(WC_EINPUT, "Annex C's risk needs all of --sex, --start-age, --years "
                        "and --days-per-year");
    if (cli->years && isnan(wc_shock_r(annex_of(cli), 1, cli->days_per_year, cli->start_age,
                                       cli->years)))
        return wc_error(WC_EINPUT, "--start-age %s --years %zu: Annex C's strength model does "
                        "not reach those ages", WC_G(cli->start_age), cli->years);
    if (cli->condition_hours && !cli->shocks)
        return wc_error(WC_EINPUT, "--condition-hours is ISO 2631-5's daily dose of several "
                        "conditions: give --shocks");
    if (cli->condition_hours && cli->daily_hours > 0)
        return wc_error(WC_EINPUT, "--condition-hours (a time per recording) or --daily-hours "
                        "(one for all), not both");
    static double tdc[MAX_RUNS], tms[MAX_RUNS], dzs[MAX_RUNS][MAX_CH];
    if (cli->condition_hours && cli->npos <= MAX_RUNS &&
        (status = condition_hours(cli, cli->npos, tdc)))
        return status;
    for (; nrun < cli->npos; nrun++)
        if ((status = wc_cli_recording(cli, cli->pos[nrun], 0, &rec[nrun])))
            goto done;
    /* every channel in every run, before anything is written: there, an
       acceleration, not constant */
    size_t ch[MAX_RUNS][MAX_CH];
    for (size_t k = 0; k < nrun; k++)
        for (size_t i = 0; i < nit; i++) {
            const wc_recording_t *r = rec[k];
            if ((ch[k][i] = wc_recording_channel(r, it[i].chan)) == WC_REC_NONE) {
                char list[512];
                status = wc_error(WC_EINPUT, "%s has no channel '%.64s' (its channels: %s)",
                                  r->file, it[i].chan,
                                  wc_recording_channel_list(r, list, sizeof list));
                goto done;
            }
            if (r->quantity[ch[k][i]] != WC_REC_ACCELERATION) {
                status = wc_error(WC_EINPUT, "%s: channel %s is a displacement (%s): ISO "
                                  "2631-1 weighs accelerations", r->file, it[i].chan,
                                  r->given_units[ch[k][i]]);
                goto done;
            }
            if ((status = wc_recording_check_live(r, ch[k][i])))
                goto done;
        }
    if ((status = wc_output_open(&o, cli->output)))
        goto done;
    out_t out = {o.fp, cli->format != WC_FORMAT_CSV};
    if (!out.table)
        fprintf(o.fp, "run,channel,quantity,value\n");
    for (size_t k = 0; k < nrun && !status; k++) {
        const wc_recording_t *r = rec[k];
        wc_exposure_t e[MAX_CH];
        double dev[MAX_CH], dev_hz[MAX_CH], off[MAX_CH], awe[MAX_CH];
        int offsig[MAX_CH];
        for (size_t i = 0; i < nit && !status; i++)
            status = evaluate(r, ch[k][i], it[i].w, &e[i], &off[i], &dev[i], &dev_hz[i],
                              &awe[i], &offsig[i]);
        if (status)
            break;
        if (out.table) {
            fprintf(o.fp, "%swcfit evaluate: %s (%.10g Hz, %.6g s, m/s^2%s%s)\n",
                    k ? "\n" : "", r->file, r->rate_hz, e[0].duration_s,
                    r->scale[ch[k][0]] != 1 ? " converted from " : "",
                    r->scale[ch[k][0]] != 1 ? r->given_units[ch[k][0]] : "");
            fprintf(o.fp, "%-12s %-5s %10s %10s %7s %10s %10s %10s %8s %8s\n", "channel",
                    "w", "a_w", "peak", "crest", "MTVV", "MTVV_exp", "VDV", "MTVV/aw",
                    "VDV/awT4");
        }
        for (size_t i = 0; i < nit; i++)
            print_values(&out, r->file, &it[i], &e[i], off[i], dev[i], dev_hz[i], awe[i]);
        for (size_t i = 0; i < nit; i++)
            advice(&out, it[i].label, &e[i]);
        for (size_t i = 0; out.table && i < nit; i++)
            if (offsig[i]) /* not a mean of noise */
                fprintf(o.fp, "  %s: offset %.5g m/s^2 (the mean: gravity or a sensor's bias) "
                        "removed before weighting\n", it[i].label, off[i]);
        for (size_t i = 0; i < nit; i++) /* a_w's error where the signal has its energy */
            if (it[i].w && (fabs(awe[i]) > WC_AW_ERROR_WARN || (isnan(awe[i]) && dev[i] > 0.02)))
                fprintf(out.table ? o.fp : stderr, "%s%s: the digital %s makes a_w %.2g %% off "
                        "ISO 2631-1 Annex A's for this signal at this rate (the filter is "
                        "%.2g %% off at %.3g Hz; record faster for less)\n",
                        out.table ? "  " : "wcfit: warning: ", it[i].label, it[i].w->name,
                        100 * (isnan(awe[i]) ? dev[i] : awe[i]), 100 * dev[i], dev_hz[i]);
        for (size_t i = 0; cli->shocks && i < nit && !status; i++)
            if (mode == 0 || it[i].label[0] == 'z')
                status = shocks(cli, &out, r, ch[k][i], it[i].label, off[i],
                                cli->condition_hours ? tdc[k] : 3600 * cli->daily_hours,
                                &dzs[k][i]);
        tms[k] = (double) r->n / r->rate_hz;
        if (status)
            break;
        if (mode == 1) { /* the vector sum, ISO 2631-1 eq. 11 */
            double av = 0, vdv4 = 0, awx = NAN, awy = NAN, awz = NAN;
            for (size_t i = 0; i < nit; i++) {
                av += gsl_pow_2(it[i].k * e[i].rms);
                vdv4 += gsl_pow_2(gsl_pow_2(it[i].k * e[i].vdv));
                double *slot = it[i].label[0] == 'x' ? &awx : it[i].label[0] == 'y' ? &awy : &awz;
                *slot = e[i].rms;
            }
            av = sqrt(av);
            double vdv = pow(vdv4, 0.25);
            row(&out, r->file, "vector", "av_ms2", av);
            row(&out, r->file, "vector", "vdv_ms175", vdv);
            if (out.table)
                fprintf(o.fp, "vector sum (%s factors): a_v %.5g m/s^2, VDV %.5g m/s^1.75; "
                        "comfort (ISO 2631-1 Annex C): %s\n",
                        !cli->purpose || strcmp(cli->purpose, "health") == 0 ? "health"
                                                                             : "comfort",
                        av, vdv, wc_exposure_comfort(av));
            if (cli->daily_hours > 0) {
                double a8 = wc_exposure_a8(awx, awy, awz, cli->daily_hours);
                row(&out, r->file, "daily", "a8_ms2", a8);
                if (out.table)
                    fprintf(o.fp, "A(8) for %.3g h a day: %.4g m/s^2 (EU 2002/44/EC: the "
                            "largest of 1.4 a_wx, 1.4 a_wy, a_wz): %s the action value %g "
                            "and %s the limit value %g m/s^2\n", cli->daily_hours, a8,
                            a8 > WC_EU_ACTION ? "above" : "below", WC_EU_ACTION,
                            a8 > WC_EU_LIMIT ? "above" : "below", WC_EU_LIMIT);
                double kv = 0; /* the largest axis's VDV with its factor */
                for (size_t i = 0; i < nit; i++)
                    kv = fmax(kv, it[i].k * e[i].vdv);
                caution_zone(&out, r->file, "daily", a8, kv, e[0].duration_s, cli->daily_hours);
            }
        } else if (mode == 0 && cli->daily_hours > 0) {
            for (size_t i = 0; i < nit; i++) { /* a single channel is the z axis */
                double a8 = wc_exposure_a8(NAN, NAN, e[i].rms, cli->daily_hours);
                row(&out, r->file, it[i].label, "a8_ms2", a8);
                if (out.table)
                    fprintf(o.fp, "%s: A(8) for %.3g h a day as the z axis: %.4g m/s^2, %s "
                            "the action value %g, %s the limit value %g m/s^2\n", it[i].label,
                            cli->daily_hours, a8, a8 > WC_EU_ACTION ? "above" : "below",
                            WC_EU_ACTION, a8 > WC_EU_LIMIT ? "above" : "below", WC_EU_LIMIT);
                caution_zone(&out, r->file, it[i].label, a8, e[i].vdv, e[i].duration_s,
                             cli->daily_hours);
            }
        } else if (mode == 0) {
            for (size_t i = 0; out.table && i < nit; i++)
                fprintf(o.fp, "%s: comfort (ISO 2631-1 Annex C): %s\n", it[i].label,
                        wc_exposure_comfort(e[i].rms));
        }
        if (mode == 2) {
            if (!(e[1].rms > 0)) {
                status = wc_error(WC_EINPUT, "%s: the floor channel %s is still (a_w 0): no "
                                  "SEAT", r->file, it[1].chan);
                break;
            }
            seat[k] = 100 * e[0].rms / e[1].rms;
            row(&out, r->file, "seat", "seat_percent", seat[k]);
            if (out.table)
                fprintf(o.fp, "SEAT %.4g %% (a_w of %s over %s, %s)\n", seat[k], it[0].chan,
                        it[1].chan, it[0].w ? it[0].w->name : "unweighted");
        }
    }
    if (!status && mode == 2 && nrun > 1) { /* the spread over the runs */
        double m = 0, s = 0, lo = seat[0], hi = seat[0];
        for (size_t k = 0; k < nrun; k++) {
            m += seat[k] / (double) nrun;
            lo = fmin(lo, seat[k]);
            hi = fmax(hi, seat[k]);
        }
        for (size_t k = 0; k < nrun; k++)
            s += gsl_pow_2(seat[k] - m) / (double) (nrun - 1);
        s = sqrt(s);
        row(&out, "all", "seat", "seat_percent_mean", m);
        row(&out, "all", "seat", "seat_percent_sd", s);
        row(&out, "all", "seat", "seat_percent_min", lo);
        row(&out, "all", "seat", "seat_percent_max", hi);
        /* ISO 10326-1: each run's SEAT within 5 % of the runs' mean */
        double dev = fmax(hi / m - 1, 1 - lo / m);
        row(&out, "all", "seat", "seat_percent_deviation", 100 * dev);
        row_text(&out, "all", "seat", "seat_runs_agree", dev <= 0.05 ? "yes" : "no");
        if (out.table)
            fprintf(o.fp, "\nSEAT over %zu runs: mean %.4g %%, sd %.3g %%, %.4g to %.4g %%; "
                    "each run within %.3g %% of the mean (ISO 10326-1 asks for 5 %%%s)\n",
                    nrun, m, s, lo, hi, 100 * dev, nrun < 3 ? ", over at least 3 runs" : "");
        if (dev > 0.05 || nrun < 3)
            fprintf(out.table ? o.fp : stderr, "%s%s\n", out.table ? "  " : "wcfit: warning: ",
                    dev > 0.05 ? "the runs' SEAT differ by more than ISO 10326-1's 5 % of their "
                                 "mean: repeat them, or find why they differ"
                               : "ISO 10326-1 asks for at least 3 runs");
    }
    for (size_t i = 0; !status && cli->condition_hours && i < nit; i++) { /* Formula (5) */
        if (!(mode == 0 || it[i].label[0] == 'z'))
            continue;
        double dz[MAX_RUNS];
        for (size_t k = 0; k < nrun; k++)
            dz[k] = dzs[k][i];
        double dzd = wc_shock_daily(dz, tms, tdc, nrun);
        row(&out, "all", it[i].label, "dzd_ms2", dzd);
        if (out.table)
            fprintf(o.fp, "\n%s: ISO 2631-5 daily dose of the %zu conditions (Formula 5, %s h a "
                    "day): Dzd %.4g m/s^2\n", it[i].label, nrun, cli->condition_hours, dzd);
        annex_c(cli, &out, "all", it[i].label, dzd);
    }
done:
    status = wc_output_end(&o, status, status == WC_OK);
    for (size_t k = 0; k < nrun; k++)
        wc_recording_free(rec[k]);
    return status;
}
