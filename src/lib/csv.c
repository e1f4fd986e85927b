/* csv.c: CSV (RFC 4180 quoting) and fixed-width table rows. */
#include "csv.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

int wc_format_parse(const char *name, wc_format_t *format)
{
    if (strcmp(name, "csv") == 0)
        *format = WC_FORMAT_CSV;
    else if (strcmp(name, "table") == 0)
        *format = WC_FORMAT_TABLE;
    else if (strcmp(name, "json") == 0)
        *format = WC_FORMAT_JSON;
    else
        return -1;
    return 0;
}

static int col_width(const wc_csv_t *w)
{
    return w->col < 64 ? w->width[w->col] : 12;
}

static void sep(wc_csv_t *w)
{
    if (w->col > 0)
        fputs(w->format == WC_FORMAT_CSV ? "," : "  ", w->fp);
}

void wc_csv_field(FILE *fp, const char *text)
{
    if (strpbrk(text, ",\"\n\r")) {
        fputc('"', fp);
        for (const char *p = text; *p; p++) {
            if (*p == '"')
                fputc('"', fp);
            fputc(*p, fp);
        }
        fputc('"', fp);
    } else {
        fputs(text, fp);
    }
}

void wc_comment_text(FILE *fp, const char *s)
{
    for (const unsigned char *p = (const unsigned char *) s; *p; p++)
        if (*p < 0x20 || *p == 0x7F)
            fprintf(fp, "\\x%02X", *p);
        else
            fputc(*p, fp);
}

static void cell(wc_csv_t *w, const char *text, int right)
{
    sep(w);
    if (w->format == WC_FORMAT_CSV) {
        wc_csv_field(w->fp, text);
    } else {
        fprintf(w->fp, right ? "%*s" : "%-*s", col_width(w), text);
    }
    w->col++;
}

void wc_csv_begin(wc_csv_t *w, FILE *fp, wc_format_t format, size_t ncol,
                  const char *const *headers)
{
    wc_csv_begin_wide(w, fp, format, ncol, headers, NULL);
}

void wc_csv_begin_wide(wc_csv_t *w, FILE *fp, wc_format_t format, size_t ncol,
                       const char *const *headers, const size_t *min_width)
{
    w->fp = fp;
    w->format = format;
    w->ncol = ncol;
    w->col = 0;
    w->headers = headers;
    w->row = 0;
    w->nonfinite = 0;
    for (size_t i = 0; i < ncol && i < 64; i++) {
        size_t len = strlen(headers[i]);
        if (min_width && min_width[i] > len)
            len = min_width[i];
        w->width[i] = len > 12 ? (int) len : 12;
    }
    for (size_t i = 0; i < ncol; i++)
        cell(w, headers[i], i > 0);
    wc_csv_end_row(w);
}

/* 10^k for k = 0..27, exact in a long double's 64-bit significand (5^27 <
 * 2^63). */
static long double pow10l_exact(int k)
{
    static const long double t[28] = {
        1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
        1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
        1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};
    return t[k];
}

/* The P <= 15 significant digits of a > 0 (P-digit integer *N, decimal
 * exponent *eo; e: an estimate, at most one too small) in double
 * arithmetic where that is certain: y = a 10^s with s = P - 1 - e in
 * [0, 22] (10^s exact) is one rounding of the exact product (an error of
 * at most y 2^-53; y - floor(y) is exact), so round(y) is the digits
 * unless y's fraction is within twice that of a half.  Returns 0 where it
 * cannot tell (the caller's long double path decides). */
static int digits_double(double a, int prec, int e, unsigned long long *N, int *eo)
{
    static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    if (prec > 15)
        return 0;
    for (int tries = 0; tries < 2; tries++) {
        int s = prec - 1 - e;
        if (s < 0 || s > 22)
            return 0;
        double y = a * p10[s];
        if (y < p10[prec - 1]) {
            e--;
            continue;
        }
        if (y >= p10[prec]) {
            e++;
            continue;
        }
        double fl = floor(y), f = y - fl;
        if (fabs(f - 0.5) <= y * 0x1p-52)
            return 0;
        *N = (unsigned long long) fl + (f > 0.5);
        if ((double) *N >= p10[prec]) { /* 99..9.6 rounds up a digit */
            *N /= 10;
            e++;
        }
        *eo = e;
        return 1;
    }
    return 0;
}

/* The n decimal digits of N (with leading zeros) into d[n]: two at a time
 * from a table, on 32-bit chunks of eight (short dependency chains where
 * one digit per division makes a long one). */
static void put_digits(char *d, int n, unsigned long long N)
{
    static const char pair[201] = "00010203040506070809101112131415161718192021222324"
                                  "25262728293031323334353637383940414243444546474849"
                                  "50515253545556575859606162636465666768697071727374"
                                  "75767778798081828384858687888990919293949596979899";
    while (n > 0) {
        int k = n < 8 ? n : 8;
        unsigned r = (unsigned) (N % 100000000u);
        N /= 100000000u;
        for (; k >= 2; k -= 2, n -= 2, r /= 100) {
            d[n - 2] = pair[2 * (r % 100)];
            d[n - 1] = pair[2 * (r % 100) + 1];
        }
        if (k)
            d[--n] = (char) ('0' + r % 10);
    }
}

const char *wc_format_g(char buf[32], double v, int prec)
{
    /* |v| 10^s = y in [10^(P-1), 10^P) by one exact power and one rounding
       (relative error at most 2^-64 where long double has 64 bits), so
       round(y) is the P digits unless y is within that error of a half
       (a tie, or too close to tell): then snprintf, as everywhere else */
    if (LDBL_MANT_DIG < 64 || prec < 1 || prec > 17 || !isfinite(v) || v == 0)
        goto slow;
    double a = fabs(v);
    int e2;
    frexp(a, &e2); /* a = f 2^e2, 1/2 <= f < 1: log10 a in [(e2 - 1) lg 2, e2 lg 2) */
    int e = (int) floor((e2 - 1) * 0.30102999566398120); /* the decimal exponent, or one below */
    unsigned long long N = 0;
    for (int tries = digits_double(a, prec, e, &N, &e) ? 3 : 0; tries < 3; tries++) {
        int s = prec - 1 - e;
        if (s > 27 || s < -27)
            goto slow;
        long double y = s >= 0 ? (long double) a * pow10l_exact(s) : (long double) a / pow10l_exact(-s);
        long double lo = pow10l_exact(prec - 1), hi = pow10l_exact(prec);
        if (y < lo) {
            e--;
            continue;
        }
        if (y >= hi) {
            e++;
            continue;
        }
        long double f = y - floorl(y), tol = y * 0x1p-60L;
        if (fabsl(f - 0.5L) <= tol)
            goto slow;
        N = (unsigned long long) (floorl(y) + (f > 0.5L));
        if ((long double) N >= hi) { /* 99..9.6 rounds up a digit */
            N /= 10;
            e++;
        }
        break;
    }
    if (!N)
        goto slow;
    char d[20];
    int nd = prec;
    put_digits(d, prec, N);
    while (nd > 1 && d[nd - 1] == '0') /* %g drops trailing zeros */
        nd--;
    char *p = buf;
    if (v < 0)
        *p++ = '-';
    if (e < -4 || e >= prec) { /* d.ddde+XX */
        *p++ = d[0];
        if (nd > 1) {
            *p++ = '.';
            for (int i = 1; i < nd; i++)
                *p++ = d[i];
        }
        int x = e < 0 ? -e : e; /* at most 3 digits, at least 2 */
        *p++ = 'e';
        *p++ = e < 0 ? '-' : '+';
        if (x >= 100)
            *p++ = (char) ('0' + x / 100);
        *p++ = (char) ('0' + x / 10 % 10);
        *p++ = (char) ('0' + x % 10);
        *p = 0;
        return buf;
    }
    if (e >= 0) { /* ddd.ddd */
        for (int i = 0; i <= e; i++)
            *p++ = i < nd ? d[i] : '0';
        if (nd > e + 1) {
            *p++ = '.';
            for (int i = e + 1; i < nd; i++)
                *p++ = d[i];
        }
    } else { /* 0.000ddd */
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -e - 1; i++)
            *p++ = '0';
        for (int i = 0; i < nd; i++)
            *p++ = d[i];
    }
    *p = 0;
    return buf;
slow:
    snprintf(buf, 32, "%.*g", prec, v);
    return buf;
}

void wc_csv_num(wc_csv_t *w, double v)
{
    char buf[64];
    if (!isfinite(v) && !w->nonfinite) {
        w->nonfinite = 1;
        w->bad_row = w->row;
        w->bad_col = w->col;
    }
    wc_format_g(buf, v, w->format == WC_FORMAT_CSV ? 12 : 6);
    cell(w, buf, 1);
}

void wc_csv_int(wc_csv_t *w, long v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", v);
    cell(w, buf, 1);
}

void wc_csv_str(wc_csv_t *w, const char *s)
{
    cell(w, s, w->col > 0);
}

void wc_csv_end_row(wc_csv_t *w)
{
    fputc('\n', w->fp);
    w->col = 0;
    w->row++;
}

int wc_csv_status(const wc_csv_t *w)
{
    if (!w->nonfinite)
        return WC_OK;
    return wc_error(WC_EFAIL, "non-finite result: %s in row %zu is not a number "
                    "(overflow: are the inputs within reason?)",
                    w->bad_col < w->ncol ? w->headers[w->bad_col] : "a value",
                    w->bad_row);
}

const char *wc_shortest(char buf[32], double v)
{
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    /* a whole number no longer in plain digits: "60", not "6e+01" */
    char plain[32];
    if (strchr(buf, 'e') && fabs(v) < 1e15 && v == floor(v) &&
        snprintf(plain, sizeof plain, "%.0f", v) <= (int) strlen(buf))
        strcpy(buf, plain);
    return buf;
}
