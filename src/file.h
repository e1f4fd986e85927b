/* file.h: whole-file input and atomic output files.
 *
 * Input: wc_file_read reads a regular file whole, refusing directories and
 * files over a size limit.  Output:  An output is written to a temporary file
 * in the target's directory and renamed over the target only on success, so
 * a failing or killed run never leaves a partial file or truncates an
 * existing one.  "-" or NULL means standard output. */
#ifndef WC_FILE_H
#define WC_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    FILE *fp;     /* where to write */
    char *path;   /* target, owned (NULL for stdout) */
    char *tmp;    /* temporary file, owned (NULL for stdout) */
} wc_output_t;

/* Reads the regular file path (opened read-only) into a new NUL-terminated
 * buffer *buf of *len bytes (the caller frees it).  Returns WC_OK,
 * WC_EINPUT ("PATH: cannot open: ...", "is a directory", "larger than")
 * or WC_EFAIL (no memory). */
int wc_file_read(const char *path, size_t max_bytes, char **buf, size_t *len);

/* Opens an output for path (on failure out->fp is NULL; one at a time per process: a SIGINT, SIGTERM
 * or SIGHUP while it is open removes its temporary file before the process
 * dies). Returns WC_OK or WC_EFAIL (message names path). */
int wc_output_open(wc_output_t *out, const char *path);

/* Finishes the output: when ok, flushes and renames the temporary file over
 * the target; otherwise removes it.  Returns WC_OK or WC_EFAIL (write or
 * rename failed; the target is then untouched). */
int wc_output_close(wc_output_t *out, int ok);

/* Closes out if it is open (fp not NULL; a zeroed wc_output_t is not),
 * committing it when commit is set, and returns status, or the close's
 * status when status is WC_OK. For a command's clean-up. */
int wc_output_end(wc_output_t *out, int status, int commit);

#endif
