/* file.h: whole-file input and safe output files.
 *
 * Input: wc_file_read reads a regular file whole, without blocking on a
 * FIFO or device ("not a regular file"), refusing directories and files
 * over a size limit.  Every file read is remembered by device and inode.
 *
 * Output: a regular target (or a new one) is written to a temporary file
 * beside it (beside the file a symbolic link points to: the link is kept)
 * and renamed over it only on success, so a failing or killed run never
 * leaves a partial file or truncates an existing one.  A replaced file keeps
 * its permission bits; a new one gets 0666 & ~umask.  A non-regular target
 * (a device, a FIFO, anything under /dev or /proc such as /dev/stdout) is
 * written directly.  An output that is one of the inputs read so far (same
 * device and inode, whatever the name), or that another open output already
 * names, is refused before anything is written; so is an input read while
 * it is an open output.  "-" or NULL means standard output.  The table of
 * files is process state: read and open files from one thread. *
 * Threads: the table of files read and written is the process's (an
 * output must not replace what another thread read) and is locked; a
 * wc_output_t is one thread's. */
#ifndef WC_FILE_H
#define WC_FILE_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A file's identity: device and inode. */
typedef struct {
    unsigned long long dev, ino;
} wc_file_id_t;

typedef struct {
    FILE *fp;     /* where to write */
    char *path;   /* target as given, owned (NULL for stdout) */
    char *target; /* file renamed over (symbolic links followed), owned */
    char *tmp;    /* temporary file, owned (NULL when written directly) */
    int slot;     /* entry in the open-output table, or -1 */
    char *buf;    /* the stream's buffer (WC_OUTPUT_BUFFER bytes), owned */
} wc_output_t;

/* A closed output, to initialise one with. */
#define WC_OUTPUT_INIT {NULL, NULL, NULL, NULL, -1, NULL}

/* Bytes an output's stream buffers: a few large writes (a 4 KiB stdio
 * buffer makes a 300 kB sweep 75 writes, about 1 ms on ext4). */
#define WC_OUTPUT_BUFFER 65536

/* Reads the regular file path (opened read-only, never blocking) into a
 * new NUL-terminated buffer *buf of *len bytes (the caller frees it); id,
 * if not NULL, gets its identity.  Returns WC_OK, WC_EINPUT ("PATH: cannot
 * open: ...", "is a directory", "not a regular file", "larger than", "is
 * also an output") or WC_EFAIL (no memory). */
int wc_file_read_id(const char *path, size_t max_bytes, char **buf,
                    size_t *len, wc_file_id_t *id);

/* As wc_file_read, for a previous output that this process may replace
 * (a sweep shard being resumed): not remembered as an input. */
int wc_file_read_previous(const char *path, size_t max_bytes, char **buf,
                          size_t *len);

/* wc_file_read_id without the identity. */
int wc_file_read(const char *path, size_t max_bytes, char **buf, size_t *len);

/* rel relative to the directory of path (rel itself when absolute), as a
 * new string the caller frees; NULL when out of memory.  For includes and
 * symbolic links. */
char *wc_file_join(const char *path, const char *rel);

/* Forgets every file read and frees the table of them (no output may be
 * open).  For the end of a process, or between unrelated jobs of a
 * long-running host. */
void wc_file_forget(void);

/* Opens an output for path (on failure out->fp is NULL).  Returns WC_OK,
 * WC_EINPUT (path is an input or already an output: message names both)
 * or WC_EFAIL (cannot create: message names path). */
int wc_output_open(wc_output_t *out, const char *path);

/* Removes the temporary files of the outputs opened and not yet closed
 * (up to 16 at once are tracked).  Async-signal-safe: for the host's handler of SIGINT,
 * SIGTERM or SIGHUP (the library installs none; wcfit's main does). */
void wc_output_abandon(void);

/* Finishes the output: when ok, flushes and renames the temporary file over
 * the target; otherwise removes it.  Returns WC_OK or WC_EFAIL (write or
 * rename failed, e.g. ENOSPC; a replaced target is then untouched). */
int wc_output_close(wc_output_t *out, int ok);

/* Closes out if it is open (fp not NULL; a zeroed wc_output_t is not),
 * committing it when commit is set, and returns status, or the close's
 * status when status is WC_OK. For a command's clean-up. */
int wc_output_end(wc_output_t *out, int status, int commit);

#ifdef __cplusplus
}
#endif

#endif
