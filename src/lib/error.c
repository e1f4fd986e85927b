/* error.c: per-thread last error message for wcfit (see error.h). */
#include "error.h"

#include <gsl/gsl_errno.h>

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
