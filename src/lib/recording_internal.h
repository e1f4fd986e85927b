/* recording_internal.h: what recording.c and recording_csv.c share. */
#ifndef WC_RECORDING_INTERNAL_H
#define WC_RECORDING_INTERNAL_H

#include <stddef.h>

#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "recording.h"

#define WCI_MAX_COLS (WC_REC_MAX_CHANNELS + 1)
#define FIELD_TEXT 256 /* a header field's longest text */

/* A CSV text read line by line. */
typedef struct {
    const char *name;
    const char *text;
    size_t len, pos;
    unsigned long line;
} cursor_t;

/* A line split into fields. */
typedef struct {
    char txt[WCI_MAX_COLS + 1][FIELD_TEXT]; /* a line's fields */
    unsigned long col[WCI_MAX_COLS + 1];    /* their columns */
} fields_t;

/* Where the header is. */
typedef struct {
    unsigned long line;      /* of the header (0: none) */
    const char *s;           /* its text */
    size_t ll;
    const char *us;          /* a row of units under it, or NULL */
    size_t ul;
    size_t preamble;         /* lines of preamble before it */
} header_t;

/* s (NUL-terminated) as a double, as strtod gives it (*end past what was
   read): decimal numbers of up to 19 digits whose value is m 10^e with m <
   2^53 and |e| <= 22 by Clinger's fast path (m and 10^|e| are exact
   doubles, so one product or quotient is correctly rounded: W. D. Clinger,
   "How to read floating point numbers accurately", PLDI 1990); the rest by
   strtod. */
static inline double wci_read_double(const char *s, char **end)
{
    static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char *p = s;
    int neg = 0, nd = 0, frac = 0, any = 0;
    unsigned long long m = 0;
    if (*p == '-' || *p == '+')
        neg = *p++ == '-';
    for (; *p >= '0' && *p <= '9'; p++, any = 1)
        if (m || *p != '0') {
            if (++nd > 19)
                goto slow;
            m = m * 10 + (unsigned) (*p - '0');
        }
    if (*p == '.')
        for (p++; *p >= '0' && *p <= '9'; p++, any = 1) {
            frac++;
            if (m || *p != '0') {
                if (++nd > 19)
                    goto slow;
                m = m * 10 + (unsigned) (*p - '0');
            }
        }
    if (!any)
        goto slow;
    int e = 0;
    if (*p == 'e' || *p == 'E') {
        const char *q = p + 1;
        int eneg = 0, ed = 0;
        if (*q == '-' || *q == '+')
            eneg = *q++ == '-';
        for (; *q >= '0' && *q <= '9'; q++)
            if (++ed > 4)
                goto slow;
            else
                e = e * 10 + (*q - '0');
        if (!ed)
            goto slow;
        e = eneg ? -e : e;
        p = q;
    }
    e -= frac;
    if (m > (1ULL << 53) || e > 22 || e < -22)
        goto slow;
    double v = e >= 0 ? (double) m * p10[e] : (double) m / p10[-e];
    *end = (char *) p;
    return neg ? -v : v;
slow:
    return strtod(s, end);
}


/* The hot helpers of the row loop, inline: a separator; the next line
   (without its '\n' and a '\r' before it; 0 at the end); a blank line. */
static inline int wci_is_sep(char ch)
{
    return ch == ',' || ch == ';' || ch == '\t';
}

static inline int wci_next_line(cursor_t *c, const char **s, size_t *ll)
{
    if (c->pos >= c->len)
        return 0;
    const char *p = c->text + c->pos, *nl = memchr(p, '\n', c->len - c->pos);
    size_t n = nl ? (size_t) (nl - p) : c->len - c->pos;
    c->pos += n + 1;
    c->line++;
    if (n && p[n - 1] == '\r')
        n--;
    *s = p;
    *ll = n;
    return 1;
}

static inline int wci_blank(const char *s, size_t ll)
{
    for (size_t i = 0; i < ll; i++)
        if (s[i] != ' ' && s[i] != '\t' && s[i] != '\r' && s[i] != '\v' && s[i] != '\f')
            return 0;
    return 1;
}
/* The length of the field at s[0..ll): to the next separator outside quotes. */
size_t wci_field_len(const char *s, size_t ll);
/* A field's text, unquoted and trimmed, into buf[size]; 0 if it does not fit. */
int wci_field_text(const char *f, size_t fl, char *buf, size_t size);
/* s[0..ll) into at most max fields (txt, col); max + 1 when there are more. */
size_t wci_split(const char *s, size_t ll, char (*txt)[FIELD_TEXT], unsigned long *col,
                 size_t max);
int wci_is_number(const char *t);
/* A header field's name and units: "Seat Z (m/s^2)": the units (NULL: none). */
char *wci_cut_units(char *name);
/* A units row's cell: "(g)", "[m/s^2]" or "g" as the units (its brackets
   cut, in place), or NULL for an empty cell or "-". */
char *wci_unit_cell(char *cell);
/* Whether a column's name and units say it is the time; its factor to s. */
int wci_time_name(const char *name, const char *units, double *scale);
/* s, ms, us: the factor to seconds; 0 if not one. */
double wci_time_scale(const char *u);
/* Units as units_table spells them (lower case, no blanks, ...). */
void wci_norm_units(const char *u, char *out, size_t size);
/* Finds the header of c's text, reading metadata on the way (recording.h). */
int wci_rec_find_header(cursor_t *c, fields_t *w, const wc_rec_opts_t *o, wc_recording_t *r,
                        double *rate, wc_pos_t *rate_pos, char *file_units, size_t fu_size,
                        wc_pos_t *fu_pos, header_t *h);

/* "# key: value" at line of file name: sample_rate_hz into *rate (and
   where, *rate_pos), units into units[size] (checked against what it
   holds; *units_pos where), source into *source (replaced). */
int wci_rec_meta(const char *name, unsigned long line, const char *s, size_t ll, double *rate,
                wc_pos_t *rate_pos, char *units, size_t size, wc_pos_t *units_pos,
                char **source);

/* Refuses units b (said at bpos) that are not known or mean other than a
   ("" none). */
int wci_rec_units_agree(const char *a, const char *b, const wc_pos_t *bpos);

/* Whether units a and b are both known and one quantity and scale. */
int wci_units_same(const char *a, const char *b);

/* What a file with NUL bytes in it is, as a message. */
const char *wci_rec_binary_kind(const char *text, size_t len);

/* Clipping: runs of equal samples at a channel's extreme, into r->clipped. */
void wci_rec_count_clipping(wc_recording_t *r);

/* "m/s^2" or "m" when every channel of r is in it, else "mixed". */
const char *wci_rec_common_units(const wc_recording_t *r);

/* The time column t[n] (lines tline, printed with at most tdec decimals,
   -1 with exponents; tscale its factor to s) against the rate *rate (0:
   none, then set from the column; said at rate_pos). */
int wci_rec_check_times(const char *name, const double *t, const unsigned long *tline,
                       size_t n, int tdec, double tscale, double *rate, const wc_pos_t *rate_pos);

#endif
