/* output.h: atomic output files.  An output is written to a temporary file
 * in the target's directory and renamed over the target only on success, so
 * a failing or killed run never leaves a partial file or truncates an
 * existing one.  "-" or NULL means standard output. */
#ifndef WC_OUTPUT_H
#define WC_OUTPUT_H

#include <stdio.h>

typedef struct {
    FILE *fp;     /* where to write */
    char *path;   /* target, owned (NULL for stdout) */
    char *tmp;    /* temporary file, owned (NULL for stdout) */
} wc_output_t;

/* Opens an output for path. Returns WC_OK or WC_EFAIL (message names path). */
int wc_output_open(wc_output_t *out, const char *path);

/* Finishes the output: when ok, flushes and renames the temporary file over
 * the target; otherwise removes it.  Returns WC_OK or WC_EFAIL (write or
 * rename failed; the target is then untouched). */
int wc_output_close(wc_output_t *out, int ok);

#endif
