/* recording_csv.c: CSV recordings as DAQs write them (see recording.h): a
 * byte-order mark, a preamble, quoted fields, headers with units or a
 * units row, time columns under their usual names and units, and every
 * channel converted to SI; numbers read by Clinger's fast path. */
#include "recording.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "file.h"
#include "model.h"
#include "recording_internal.h"
#include "sha256.h"

#define MAX_COLS WCI_MAX_COLS

/* The units of channel k: its header's (hu, NULL if none), else the
   file's (fu, "" if none), checked against each other; into the
   recording's arrays. */
static int channel_units(wc_recording_t *r, size_t ch, const char *hu, const wc_pos_t *hpos,
                         const char *fu, const wc_pos_t *fpos)
{
    wc_rec_quantity_t q;
    double sc;
    const char *si;
    const char *u = hu ? hu : fu[0] ? fu : "m/s^2";
    if (wc_units_lookup(u, &q, &sc, &si)) {
        char msg[400];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        return wc_error_at(WC_EINPUT, hu ? hpos : fpos, "channel %.64s: %s", r->name[ch], msg);
    }
    if (hu && fu[0] && !wci_units_same(hu, fu)) /* fu was checked as it came */
        return wc_error_at(WC_EINPUT, hpos, "channel %.64s is in %.32s, but %s are %.32s",
                           r->name[ch], hu, fpos->line ? "the file's units" : "the units given",
                           fu);
    r->quantity[ch] = q;
    r->scale[ch] = sc;
    return (r->given_units[ch] = strdup(u)) ? WC_OK : wc_error(WC_EFAIL, "out of memory");
}

/* The decimals of a number as printed ("0.125": 3; -1 with an exponent). */
static int decimals(const char *t)
{
    const char *dot = strchr(t, '.');
    if (strpbrk(t, "eE"))
        return -1;
    return dot ? (int) strlen(dot + 1) : 0;
}

int wc_recording_parse(const char *name, const char *text, size_t len,
                       const wc_rec_opts_t *opts, unsigned flags, wc_recording_t **out)
{
    fields_t *w = malloc(2 * sizeof *w);
    wc_recording_t *r = calloc(1, sizeof *r);
    cursor_t c = {name, text, len, 0, 0};
    const char *s;
    size_t ll, ncol = 0, tcol = (size_t) -1;
    double rate = 0, tscale = 1;
    int tdec = 0;
    wc_pos_t rate_pos = {name, 0, 0}, fu_pos = {name, 0, 0};
    char file_units[128] = "";
    double *t = NULL;
    unsigned long *tline = NULL;
    int status = WC_OK;
    header_t h;
    *out = NULL;
    if (!w || !r || !(r->file = strdup(name)))
        goto nomem;
    char (*txt)[FIELD_TEXT] = w[0].txt;
    unsigned long *col = w[0].col;
    if (opts && (opts->nnames || (opts->full_scale > 0 && opts->full_scale != 1))) {
        wc_pos_t p = {name, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "not a sound file: channel names and a full scale "
                             "are for sound files (a CSV recording names its channels in its "
                             "header and holds its values)");
        goto fail;
    }
    if (flags & WC_REC_SHA256)
        wc_sha256_buffer(text, len, r->sha256);
    if (memchr(text, '\0', len)) {
        wc_pos_t p = {name, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "%s", wci_rec_binary_kind(text, len));
        goto fail;
    }
    if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
        c.pos = 3; /* a UTF-8 byte-order mark */
    if (opts && opts->units) {
        wc_rec_quantity_t q;
        double sc;
        const char *si;
        if ((status = wc_units_lookup(opts->units, &q, &sc, &si)))
            goto fail;
        snprintf(file_units, sizeof file_units, "%s", opts->units);
    }
    if ((status = wci_rec_find_header(&c, &w[0], opts, r, &rate, &rate_pos, file_units,
                              sizeof file_units, &fu_pos, &h)))
        goto fail;
    if (!h.line) {
        wc_pos_t p = {name, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "no header line (a time column and the channels)");
        goto fail;
    }
    r->header_line = h.line;
    r->preamble = h.preamble;
    /* the header: names, one per column, with their units */
    size_t nn = wci_split(h.s, h.ll, txt, col, MAX_COLS);
    char *hunits[MAX_COLS] = {NULL}; /* point into the fields w[0], w[1] */
    if (nn > MAX_COLS) {
        wc_pos_t p = {name, h.line, col[MAX_COLS]};
        status = wc_error_at(WC_EINPUT, &p, "more than %d channels", WC_REC_MAX_CHANNELS);
        goto fail;
    }
    if (h.us) { /* a units row */
        size_t un = wci_split(h.us, h.ul, w[1].txt, w[1].col, MAX_COLS);
        for (size_t k = 0; k < nn && k < un; k++)
            hunits[k] = wci_unit_cell(w[1].txt[k]);
    }
    ncol = nn;
    double tsc = 1;
    for (size_t k = 0; k < nn; k++) {
        wc_pos_t p = {name, h.line, col[k]};
        char *u = wci_cut_units(txt[k]);
        if (u && !hunits[k])
            hunits[k] = u;
        const char *nm = txt[k];
        if (!nm[0] || wci_is_number(nm) || nm[0] == '-' || nm[0] == '.' || nm[0] == '+' ||
            isdigit((unsigned char) nm[0])) {
            status = wc_error_at(WC_EINPUT, &p, "expected a header naming the columns (a time "
                                 "column and the channels), got '%.32s'", nm);
            goto fail;
        }
        for (size_t j = 0; j < k; j++)
            if (strcmp(txt[j], nm) == 0) {
                status = wc_error_at(WC_EINPUT, &p, "column '%.64s' is named twice", nm);
                goto fail;
            }
        if (wci_time_name(nm, hunits[k], &tsc)) {
            if (tcol != (size_t) -1) {
                status = wc_error_at(WC_EINPUT, &p, "columns '%.64s' and '%.64s' both look "
                                     "like the time", txt[tcol], nm);
                goto fail;
            }
            if (!(tsc > 0)) {
                status = wc_error_at(WC_EINPUT, &p, "time column '%.64s': unknown units "
                                     "'%.32s' (s, ms or us)", nm, hunits[k]);
                goto fail;
            }
            tcol = k;
            tscale = tsc;
        }
    }
    r->nch = nn - (tcol != (size_t) -1);
    if (r->nch == 0) {
        wc_pos_t p = {name, h.line, 1};
        status = wc_error_at(WC_EINPUT, &p, "no channel columns (only the time)");
        goto fail;
    }
    if (!(r->name = calloc(r->nch, sizeof *r->name)) ||
        !(r->given_units = calloc(r->nch, sizeof *r->given_units)) ||
        !(r->quantity = calloc(r->nch, sizeof *r->quantity)) ||
        !(r->scale = calloc(r->nch, sizeof *r->scale)))
        goto nomem;
    for (size_t k = 0, ch = 0; k < nn; k++) {
        if (k == tcol)
            continue;
        wc_pos_t p = {name, h.line, col[k]};
        if (!(r->name[ch] = strdup(txt[k])))
            goto nomem;
        if ((status = channel_units(r, ch, hunits[k], &p, file_units, &fu_pos)))
            goto fail;
        ch++;
    }
    if (opts && opts->rate_hz > 0) {
        if (!isfinite(opts->rate_hz)) {
            status = wc_error(WC_EINPUT, "the rate must be a finite number of Hz");
            goto fail;
        }
        if (rate > 0 && !(fabs(rate / opts->rate_hz - 1) <= WC_REC_JITTER)) {
            status = wc_error_at(WC_EINPUT, &rate_pos, "the file's rate %.10g Hz disagrees "
                                 "with the rate given, %.10g Hz", rate, opts->rate_hz);
            goto fail;
        }
        rate = opts->rate_hz;
    }
    if (tcol == (size_t) -1 && !(rate > 0)) {
        wc_pos_t p = {name, h.line, 1};
        status = wc_error_at(WC_EINPUT, &p, "no time column (time_s, time, t, 'Time (s)', ...) "
                             "and no '# sample_rate_hz: R' line: the sample rate is unknown; "
                             "give the rate");
        goto fail;
    }
    /* the rows: at most as many as lines left */
    size_t cap = 1;
    for (size_t i = c.pos; i < len; i++)
        cap += text[i] == '\n';
    r->x = wc_malloc_n(r->nch, cap, sizeof *r->x);
    r->clipped = calloc(r->nch, sizeof *r->clipped);
    if (tcol != (size_t) -1) {
        t = wc_malloc_n(cap, 1, sizeof *t);
        tline = wc_malloc_n(cap, 1, sizeof *tline);
    }
    if (!r->x || !r->clipped || (tcol != (size_t) -1 && (!t || !tline)))
        goto nomem;
    size_t n = 0;
    while (wci_next_line(&c, &s, &ll)) {
        if (wci_blank(s, ll) || s[0] == '#')
            continue;
        size_t k = 0, i = 0;
        for (;;) {
            const char *f = s + i;
            char buf[64], *end;
            size_t fl = 0;
            while (i + fl < ll && !wci_is_sep(s[i + fl]))
                fl++;
            size_t a = 0; /* a quoted field may hold a separator */
            while (a < fl && (f[a] == ' ' || f[a] == '\t'))
                a++;
            int quoted = a < fl && f[a] == '"';
            if (quoted)
                fl = wci_field_len(f, ll - i);
            wc_pos_t p = {name, c.line, (unsigned long) i + 1};
            if (k == ncol) {
                if (i == ll && k > 0) /* a separator ending the line */
                    break;
                status = wc_error_at(WC_EINPUT, &p, "more fields than the %zu columns of the "
                                     "header", ncol);
                goto fail;
            }
            int fits;
            if (quoted) {
                fits = wci_field_text(f, fl, buf, sizeof buf);
            } else { /* the row loop's own: trimmed and copied */
                size_t b = fl;
                while (b > a && (f[b - 1] == ' ' || f[b - 1] == '\t' || f[b - 1] == '\r'))
                    b--;
                if ((fits = b - a < sizeof buf)) {
                    memcpy(buf, f + a, b - a);
                    buf[b - a] = '\0';
                }
            }
            if (!fits) {
                status = wc_error_at(WC_EINPUT, &p, "field %zu is too long", k + 1);
                goto fail;
            }
            if (!buf[0]) {
                status = wc_error_at(WC_EINPUT, &p, "field %zu is empty", k + 1);
                goto fail;
            }
            double v = wci_read_double(buf, &end);
            if (end == buf || *end) {
                status = wc_error_at(WC_EINPUT, &p, "'%.32s' is not a number", buf);
                goto fail;
            }
            if (!isfinite(v)) {
                status = wc_error_at(WC_EINPUT, &p, "'%.32s': a recording's samples must be "
                                     "finite (a dropout?)", buf);
                goto fail;
            }
            if (k == tcol) {
                t[n] = v * tscale;
                tline[n] = c.line;
                int d = decimals(buf);
                tdec = d < 0 || tdec < 0 ? -1 : d > tdec ? d : tdec;
            } else {
                size_t ch = k - (tcol != (size_t) -1 && k > tcol);
                r->x[ch * cap + n] = v;
            }
            k++;
            i += fl;
            if (i >= ll)
                break;
            i++; /* the separator */
        }
        if (k < ncol) {
            wc_pos_t p = {name, c.line, (unsigned long) ll + 1};
            status = wc_error_at(WC_EINPUT, &p, "%zu fields where the header has %zu", k, ncol);
            goto fail;
        }
        n++;
    }
    if (n < WC_REC_MIN_SAMPLES) {
        wc_pos_t p = {name, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "%zu samples: a recording needs at least %d", n,
                             WC_REC_MIN_SAMPLES);
        goto fail;
    }
    /* channel-major with stride n, in SI */
    for (size_t ch = 0; ch < r->nch; ch++) {
        if (ch)
            memmove(r->x + ch * n, r->x + ch * cap, n * sizeof *r->x);
        if (r->scale[ch] != 1)
            for (size_t i = 0; i < n; i++)
                r->x[ch * n + i] *= r->scale[ch];
    }
    r->n = n;
    if (t && (status = wci_rec_check_times(name, t, tline, n, tdec, tscale, &rate, &rate_pos)))
        goto fail;
    r->rate_hz = rate;
    if (!(r->units = strdup(wci_rec_common_units(r))))
        goto nomem;
    wci_rec_count_clipping(r);
    free(t);
    free(tline);
    free(w);
    *out = r;
    return WC_OK;
nomem:
    status = wc_error(WC_EFAIL, "out of memory");
fail:
    free(t);
    free(tline);
    free(w);
    wc_recording_free(r);
    return status;
}

/* The sample i where t[n] misses the grid t[0] + i step most, and by how
   much (*e). */
static size_t grid_miss(const double *t, size_t n, double step, double *e)
{
    size_t at = 0;
    *e = 0;
    for (size_t i = 0; i < n; i++) {
        double d = t[i] - (t[0] + (double) i * step);
        if (!(fabs(d) <= fabs(*e))) {
            *e = d;
            at = i;
        }
    }
    return at;
}

int wci_rec_check_times(const char *name, const double *t, const unsigned long *tline,
                       size_t n, int tdec, double tscale, double *rate, const wc_pos_t *rate_pos)
{
    double dt = (t[n - 1] - t[0]) / (double) (n - 1);
    if (!(dt > 0)) {
        wc_pos_t p = {name, tline[n - 1], 1};
        return wc_error_at(WC_EINPUT, &p, "the time column must increase");
    }
    /* the column against its own uniform grid (from its end points); where
       it misses it by no more than its rounding could (a time printed with
       tdec decimals is within q, half its last digit, of the truth, and so
       are the end points: 2 q), against the grid of the rate given */
    double q = tdec >= 0 ? 0.5 * pow(10, -tdec) * tscale : 0;
    double qtol = 2 * q * (1 + 1e-9) + 4e-16 * fabs(t[n - 1]);
    double given = *rate > 0 ? 1 / *rate : 0, tol = WC_REC_JITTER * dt, e_at = 0;
    size_t at = grid_miss(t, n, dt, &e_at);
    if (!(fabs(e_at) <= tol)) {
        wc_pos_t p = {name, tline[at], 1};
        int rounding = q > tol && fabs(e_at) <= qtol;
        if (rounding && given > 0) {
            at = grid_miss(t, n, given, &e_at);
            if (fabs(e_at) <= qtol)
                return WC_OK; /* the rate given, the times as rounded */
            p.line = tline[at];
            return wc_error_at(WC_EINPUT, &p, "time %.10g s is %.3g s off the uniform grid of "
                               "%.10g Hz, the rate given", t[at], e_at, *rate);
        }
        if (rounding)
            return wc_error_at(WC_EINPUT, &p, "the time column is printed with %d decimals, "
                               "too few for its %.10g Hz (a sample interval of %.3g s rounded "
                               "to %.3g s): write the times with more decimals, or give the "
                               "rate, about %.10g Hz", tdec, 1 / dt, dt, 2 * q, 1 / dt);
        return wc_error_at(WC_EINPUT, &p, "time %.10g s is %.3g s off the uniform grid of "
                           "%.10g Hz (tolerance %g of the interval): the samples are not "
                           "uniform; resample the recording first", t[at], e_at, 1 / dt,
                           WC_REC_JITTER);
    }
    if (given > 0 && !(fabs(*rate * dt - 1) <= WC_REC_JITTER))
        return wc_error_at(WC_EINPUT, rate_pos, "the rate %.10g Hz disagrees with the time "
                           "column's %.10g Hz", *rate, 1 / dt);
    if (!(given > 0))
        *rate = 1 / dt;
    return WC_OK;
}
