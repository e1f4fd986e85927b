/* error.c: per-thread last error message for wcfit (see error.h). */
#include "error.h"

#include <gsl/gsl_errno.h>

#include <stdio.h>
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
