/* recording_header.c: where a CSV recording's header is and what it says
 * (see recording.h): lines and fields (RFC 4180 quotes), the header found
 * after '#' metadata and a preamble (or after the lines said to be
 * skipped), a row of units under it, and the names and units of its
 * columns. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "recording.h"
#include "recording_internal.h"

/* The length of the field at s[0..ll): up to the next separator outside
   double quotes. */
size_t wci_field_len(const char *s, size_t ll)
{
    size_t i = 0;
    int quoted = 0;
    for (; i < ll; i++) {
        if (s[i] == '"')
            quoted = !quoted;
        else if (!quoted && wci_is_sep(s[i]))
            break;
    }
    return i;
}

/* Field f[0..fl) without surrounding blanks and, when it is quoted, its
   quotes (a doubled quote inside is one) into buf[size]; 0 when it does
   not fit. */
int wci_field_text(const char *f, size_t fl, char *buf, size_t size)
{
    size_t a = 0, b = fl, k = 0;
    while (a < b && isspace((unsigned char) f[a]))
        a++;
    while (b > a && isspace((unsigned char) f[b - 1]))
        b--;
    if (b - a >= 2 && f[a] == '"' && f[b - 1] == '"') {
        for (size_t i = a + 1; i + 1 < b; i++) {
            if (f[i] == '"' && i + 2 < b && f[i + 1] == '"')
                i++;
            if (k + 1 >= size)
                return 0;
            buf[k++] = f[i];
        }
        /* blanks inside the quotes go too */
        while (k && isspace((unsigned char) buf[k - 1]))
            k--;
        size_t s0 = 0;
        while (s0 < k && isspace((unsigned char) buf[s0]))
            s0++;
        memmove(buf, buf + s0, k - s0);
        k -= s0;
    } else {
        if (b - a >= size)
            return 0;
        memcpy(buf, f + a, b - a);
        k = b - a;
    }
    buf[k] = '\0';
    return 1;
}

/* Splits s[0..ll) into at most max fields: their texts (field_text) into
   txt[k] (each 256 bytes) and their 1-based columns into col[k]; returns
   the number of fields, or max + 1 when there are more. */
size_t wci_split(const char *s, size_t ll, char (*txt)[FIELD_TEXT], unsigned long *col,
                    size_t max)
{
    size_t n = 0, i = 0;
    for (;;) {
        size_t fl = wci_field_len(s + i, ll - i);
        if (n == max)
            return max + 1;
        if (!wci_field_text(s + i, fl, txt[n], FIELD_TEXT))
            snprintf(txt[n], FIELD_TEXT, "%.200s", s + i); /* too long: kept as text */
        col[n++] = (unsigned long) i + 1;
        i += fl;
        if (i >= ll)
            break;
        i++;
        if (i == ll) /* a separator ending the line: no field after it */
            break;
    }
    return n;
}

int wci_is_number(const char *t)
{
    char *end;
    if (!t[0])
        return 0;
    (void) wci_read_double(t, &end);
    return end != t && *end == '\0';
}

/* A line of numbers only (a row of samples). */
static int numeric_line(const char *s, size_t ll, char (*txt)[FIELD_TEXT], unsigned long *col,
                        size_t *nf)
{
    *nf = wci_split(s, ll, txt, col, WCI_MAX_COLS);
    if (*nf > WCI_MAX_COLS)
        return 0;
    for (size_t k = 0; k < *nf; k++)
        if (!wci_is_number(txt[k]))
            return 0;
    return 1;
}


/* A header field "Seat Z (m/s^2)", "seat [g]" or "seat": its name into
   name (the field cut) and its units (NULL: none). */
char *wci_cut_units(char *name)
{
    size_t n = strlen(name);
    if (n < 3 || (name[n - 1] != ')' && name[n - 1] != ']'))
        return NULL;
    char open = name[n - 1] == ')' ? '(' : '[';
    char *o = strrchr(name, open);
    if (!o || o == name)
        return NULL;
    name[n - 1] = '\0';
    char *u = o + 1;
    *o = '\0';
    for (size_t k = strlen(name); k && isspace((unsigned char) name[k - 1]); k--)
        name[k - 1] = '\0';
    while (isspace((unsigned char) *u))
        u++;
    return name[0] ? u : NULL;
}

/* Whether name (units cut) names a time column: time, t, time_s, time_ms,
   ...; its factor to seconds into *scale (from units, else the suffix,
   else s). */
int wci_time_name(const char *name, const char *units, double *scale)
{
    char low[32];
    size_t n = strlen(name);
    if (n >= sizeof low)
        return 0;
    for (size_t i = 0; i <= n; i++)
        low[i] = (char) tolower((unsigned char) name[i]);
    double suffix = 0;
    if (strcmp(low, "time") == 0 || strcmp(low, "t") == 0)
        suffix = 1;
    else if (strcmp(low, "time_s") == 0 || strcmp(low, "t_s") == 0 ||
             strcmp(low, "time_sec") == 0)
        suffix = 1;
    else if (strcmp(low, "time_ms") == 0 || strcmp(low, "t_ms") == 0)
        suffix = 1e-3;
    else if (strcmp(low, "time_us") == 0)
        suffix = 1e-6;
    if (!suffix)
        return 0;
    *scale = units ? wci_time_scale(units) : suffix;
    return 1;
}

char *wci_unit_cell(char *cell)
{
    size_t n = strlen(cell);
    if (n >= 2 && ((cell[0] == '(' && cell[n - 1] == ')') ||
                   (cell[0] == '[' && cell[n - 1] == ']'))) {
        cell[n - 1] = '\0';
        cell++;
    }
    return cell[0] && strcmp(cell, "-") != 0 ? cell : NULL;
}

/* A row of units under the header: every field a unit or empty. */
static int units_row(char (*txt)[FIELD_TEXT], size_t nf)
{
    int any = 0;
    for (size_t k = 0; k < nf; k++) {
        char u[FIELD_TEXT];
        wc_rec_quantity_t q;
        double sc;
        const char *si;
        snprintf(u, sizeof u, "%s", txt[k]);
        const char *p = wci_unit_cell(u);
        if (!p)
            continue;
        if (wci_time_scale(p) || wc_units_lookup(p, &q, &sc, &si) == WC_OK)
            any = 1;
        else
            return 0;
    }
    wc_error_clear();
    return any;
}

/* A preamble's "Sample rate, 1000", "Sampling frequency: 1 kHz", "Units:
   g": the rate into *rate, the units into units[size]; 0 if neither. */
static int preamble_meta(const char *s, size_t ll, double *rate, char *units, size_t size)
{
    char key[64], val[128];
    size_t i = 0, k = 0;
    while (i < ll && (isspace((unsigned char) s[i]) || s[i] == '"'))
        i++;
    for (; i < ll && !wci_is_sep(s[i]) && s[i] != ':' && s[i] != '='; i++)
        if (k + 1 < sizeof key && s[i] != '"')
            key[k++] = (char) tolower((unsigned char) s[i]);
    key[k] = '\0';
    while (k && isspace((unsigned char) key[k - 1]))
        key[--k] = '\0';
    if (i >= ll)
        return 0;
    i++;
    if (!wci_field_text(s + i, wci_field_len(s + i, ll - i), val, sizeof val))
        return 0;
    static const char *const rate_keys[] = {"sample rate", "sampling rate", "sample_rate",
                                            "samplerate", "sample rate (hz)",
                                            "sampling frequency", "sample frequency",
                                            "sampling frequency (hz)", "sample_rate_hz",
                                            "fs", "rate", NULL};
    for (size_t j = 0; rate_keys[j]; j++)
        if (strcmp(key, rate_keys[j]) == 0) {
            char *end;
            double v = strtod(val, &end);
            while (isspace((unsigned char) *end))
                end++;
            char u[16];
            wci_norm_units(end, u, sizeof u);
            double f = !u[0] || strcmp(u, "hz") == 0 || strcmp(u, "s/s") == 0 ||
                               strcmp(u, "sps") == 0 ? 1
                       : strcmp(u, "khz") == 0 || strcmp(u, "ks/s") == 0 ? 1e3 : 0;
            if (end == val || !f || !(v > 0) || !isfinite(v))
                return 0;
            *rate = v * f;
            return 1;
        }
    if (strcmp(key, "units") == 0 || strcmp(key, "unit") == 0) {
        snprintf(units, size, "%s", val);
        return 2;
    }
    return 0;
}

/* A header's fields: none is empty or a number. */
static int header_like(fields_t *w, const char *s, size_t ll)
{
    size_t nf = wci_split(s, ll, w->txt, w->col, WCI_MAX_COLS);
    for (size_t k = 0; k < nf && k < WCI_MAX_COLS; k++)
        if (!w->txt[k][0] || wci_is_number(w->txt[k]))
            return 0;
    return 1;
}

/* The next line that is neither blank nor a comment, from c (which is left
   past it); 0 at the end. */
static int next_significant(cursor_t *c, const char **s, size_t *ll)
{
    while (wci_next_line(c, s, ll))
        if (!wci_blank(*s, *ll) && (*s)[0] != '#')
            return 1;
    return 0;
}

/* A preamble's lines (from first_pos up to the header): its rate and
   units count, with the '#' lines' and the caller's. */
static int read_preamble(const cursor_t *c, size_t first_pos, unsigned long first_line,
                         header_t *h, double *rate, wc_pos_t *rate_pos, char *file_units,
                         size_t fu_size, wc_pos_t *fu_pos)
{
    cursor_t pc = {c->name, c->text, c->len, first_pos, first_line};
    const char *ps;
    size_t pl;
    while (pc.line + 1 < h->line && wci_next_line(&pc, &ps, &pl)) {
        if (wci_blank(ps, pl) || ps[0] == '#')
            continue;
        h->preamble++;
        double prate = 0;
        char pu[128];
        int m = preamble_meta(ps, pl, &prate, pu, sizeof pu);
        wc_pos_t pp = {c->name, pc.line, 1};
        if (m == 1) {
            if (*rate > 0 && !(fabs(prate / *rate - 1) <= WC_REC_JITTER))
                return wc_error_at(WC_EINPUT, &pp, "the preamble's rate %.10g Hz disagrees "
                                   "with %.10g Hz", prate, *rate);
            *rate = prate;
            *rate_pos = pp;
        } else if (m == 2) {
            int st = wci_rec_units_agree(file_units, pu, &pp);
            if (st)
                return st;
            snprintf(file_units, fu_size, "%s", pu);
            *fu_pos = pp;
        }
    }
    return WC_OK;
}

/* Finds the header (see recording.h), reading '#' metadata and a
   preamble's rate and units on the way; c is left where the rows start. */
int wci_rec_find_header(cursor_t *c, fields_t *w, const wc_rec_opts_t *o, wc_recording_t *r,
                       double *rate, wc_pos_t *rate_pos, char *file_units, size_t fu_size,
                       wc_pos_t *fu_pos, header_t *h)
{
    const char *s;
    size_t ll, nf;
    struct {
        const char *s;
        size_t ll;
        unsigned long line;
    } seen[2] = {{0}}; /* the last two lines that were neither comments nor rows */
    size_t nseen = 0, first_pos, skip = o && o->have_skip ? o->skip : 0;
    unsigned long first_line;
    int status;
    memset(h, 0, sizeof *h);
    for (size_t k = 0; k < skip; k++)
        if (!wci_next_line(c, &s, &ll)) {
            wc_pos_t p = {c->name, c->line, 0};
            return wc_error_at(WC_EINPUT, &p, "the file has %lu lines, fewer than the %zu to "
                               "skip", c->line, skip);
        }
    h->preamble = skip;
    first_pos = c->pos;
    first_line = c->line;
    for (;;) {
        size_t pos0 = c->pos;
        unsigned long line0 = c->line;
        if (!wci_next_line(c, &s, &ll))
            break;
        if (wci_blank(s, ll))
            continue;
        if (s[0] == '#') {
            if ((status = wci_rec_meta(c->name, c->line, s, ll, rate, rate_pos, file_units,
                                      fu_size, fu_pos, &r->source)))
                return status;
            continue;
        }
        if (o && o->have_skip) { /* the header, as said */
            h->line = c->line;
            h->s = s;
            h->ll = ll;
            size_t hn = wci_split(s, ll, w->txt, w->col, WCI_MAX_COLS);
            cursor_t peek = *c;
            const char *s2;
            size_t l2;
            if (next_significant(&peek, &s2, &l2) && !numeric_line(s2, l2, w->txt, w->col, &nf) &&
                nf == hn && units_row(w->txt, nf)) {
                h->us = s2;
                h->ul = l2;
                *c = peek;
            }
            return WC_OK;
        }
        if (numeric_line(s, ll, w->txt, w->col, &nf)) {
            if (nseen == 0)
                break;
            size_t hi = nseen - 1;
            size_t hn = wci_split(seen[hi].s, seen[hi].ll, w->txt, w->col, WCI_MAX_COLS);
            if (hn == nf && units_row(w->txt, hn) && nseen == 2 &&
                wci_split(seen[0].s, seen[0].ll, w->txt, w->col, WCI_MAX_COLS) == nf) {
                h->us = seen[1].s;
                h->ul = seen[1].ll;
                hi = 0;
            }
            if (!header_like(w, seen[hi].s, seen[hi].ll))
                break; /* a bad row, not a header: the plain rule says what is wrong */
            h->line = seen[hi].line;
            h->s = seen[hi].s;
            h->ll = seen[hi].ll;
            c->pos = pos0; /* the rows start at this line */
            c->line = line0;
            return read_preamble(c, first_pos, first_line, h, rate, rate_pos, file_units,
                                 fu_size, fu_pos);
        }
        if (nseen == 2) {
            seen[0] = seen[1];
            nseen = 1;
        }
        seen[nseen].s = s;
        seen[nseen].ll = ll;
        seen[nseen++].line = c->line;
    }
    /* no row of numbers after a header: the first line that is neither
       blank nor a comment is the header (its rows' errors then say what is
       wrong) */
    c->pos = first_pos;
    c->line = first_line;
    if (next_significant(c, &s, &ll)) {
        h->line = c->line;
        h->s = s;
        h->ll = ll;
    }
    return WC_OK;
}

