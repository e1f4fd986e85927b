/* error.c: per-thread last error message for wcfit (see error.h). */
#include "error.h"

#include <gsl/gsl_errno.h>

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WC_ERRMSG_MAX 1024

static _Thread_local char errmsg[WC_ERRMSG_MAX];

int wc_error(int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(errmsg, sizeof errmsg, fmt, ap);
    va_end(ap);
    return status;
}

int wc_error_at(int status, const wc_pos_t *pos, const char *fmt, ...)
{
    int len = 0;
    va_list ap;
    if (pos && pos->file && pos->line > 0)
        len = snprintf(errmsg, sizeof errmsg, "%s:%lu:%lu: ", pos->file,
                       pos->line, pos->col);
    else if (pos && pos->file)
        len = snprintf(errmsg, sizeof errmsg, "%s: ", pos->file);
    if (len < 0 || (size_t) len >= sizeof errmsg)
        len = 0;
    va_start(ap, fmt);
    vsnprintf(errmsg + len, sizeof errmsg - (size_t) len, fmt, ap);
    va_end(ap);
    return status;
}

int wc_error_prefix(int status, const char *prefix)
{
    char tmp[WC_ERRMSG_MAX];
    int pl = (int) strnlen(prefix, WC_ERRMSG_MAX / 2);
    memcpy(tmp, errmsg, sizeof tmp);
    snprintf(errmsg, sizeof errmsg, "%.*s: %.*s", pl, prefix,
             WC_ERRMSG_MAX / 2 - 3, tmp);
    return status;
}

const char *wc_error_message(void)
{
    return errmsg;
}

void wc_error_clear(void)
{
    errmsg[0] = '\0';
}

int wc_init(void)
{
    gsl_set_error_handler_off();
    return WC_OK;
}

#ifndef PACKAGE_VERSION
#define PACKAGE_VERSION "unknown" /* a build without configure's */
#endif

const char *wc_version(void)
{
    return PACKAGE_VERSION;
}

int wc_size_mul(size_t a, size_t b, size_t *out)
{
    if (__builtin_mul_overflow(a, b, out)) {
        *out = (size_t) -1;
        return 1;
    }
    return 0;
}

/* count1 * count2 * size, at least size; 0 when it overflows. */
static size_t array_bytes(size_t count1, size_t count2, size_t size)
{
    size_t n, bytes;
    if (wc_size_mul(count1, count2, &n) || wc_size_mul(n ? n : 1, size ? size : 1, &bytes) ||
        bytes > (size_t) PTRDIFF_MAX)
        return 0;
    return bytes;
}

void *wc_malloc_n(size_t count1, size_t count2, size_t size)
{
    size_t bytes = array_bytes(count1, count2, size);
    return bytes ? malloc(bytes) : NULL;
}

void *wc_calloc_n(size_t count1, size_t count2, size_t size)
{
    size_t bytes = array_bytes(count1, count2, size);
    return bytes ? calloc(1, bytes) : NULL;
}

void *wc_realloc_n(void *p, size_t count1, size_t count2, size_t size)
{
    size_t bytes = array_bytes(count1, count2, size);
    return bytes ? realloc(p, bytes) : NULL;
}

/* Edit distance of a and b (insertions, deletions, substitutions and
 * swaps of neighbours: Damerau, CACM 7(3), 1964), for paths of up to 95
 * characters; larger otherwise. */
static size_t edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 95 || lb > 95)
        return (size_t) -1;
    size_t d[97][97];
    for (size_t i = 0; i <= la; i++)
        d[i][0] = i;
    for (size_t j = 0; j <= lb; j++)
        d[0][j] = j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            size_t c = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            if (d[i - 1][j] + 1 < c)
                c = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < c)
                c = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < c)
                c = d[i - 2][j - 2] + 1;
            d[i][j] = c;
        }
    return d[la][lb];
}


int wc_seed_check(unsigned long seed)
{
    if (seed >= 1 && seed <= WC_SEED_MAX)
        return WC_OK;
    return wc_error(WC_EINPUT, "a seed must be an integer from 1 to %lu (the generator takes 32 "
                    "bits, and 0 is its default seed 4357), got %lu", WC_SEED_MAX, seed);
}

int wc_count_check(double v, double lo, double hi, const char *what, size_t *out)
{
    *out = 0;
    if (!(v >= lo && v <= hi && v == floor(v)))
        return wc_error(WC_EINPUT, "%s must be a whole number from %.0f to %.0f, got %.6g", what,
                        lo, hi, v);
    *out = (size_t) v;
    return WC_OK;
}

void wc_did_you_mean(const char *word, const char *const *cand, size_t n, char *out,
                     size_t len)
{
    const char *best[3] = {NULL, NULL, NULL};
    size_t dist[3] = {(size_t) -1, (size_t) -1, (size_t) -1};
    size_t limit = strlen(word) / 3 > 2 ? strlen(word) / 3 : 2;
    if (len)
        out[0] = '\0';
    for (size_t t = 0; t < n; t++) {
        size_t d = edit_distance(word, cand[t]);
        if (d > limit)
            continue;
        for (int k = 0; k < 3; k++) /* keep the three nearest, in order */
            if (d < dist[k]) {
                for (int m = 2; m > k; m--) {
                    dist[m] = dist[m - 1];
                    best[m] = best[m - 1];
                }
                dist[k] = d;
                best[k] = cand[t];
                break;
            }
    }
    if (!best[0] || len == 0)
        return;
    int many = best[1] ? (best[2] ? 3 : 2) : 1;
    size_t k = (size_t) snprintf(out, len, "; did you mean %s", best[0]);
    for (int j = 1; j < many && k < len; j++)
        k += (size_t) snprintf(out + k, len - k, "%s%s", j + 1 == many ? " or " : ", ",
                               best[j]);
    if (k < len)
        snprintf(out + k, len - k, "?");
}
