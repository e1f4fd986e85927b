/* file.c: whole-file input and safe outputs (see file.h): temporary file
 * then rename(2) for regular targets, direct writes for devices and FIFOs,
 * and a table of the files read and written so that no output replaces an
 * input. */
#include "file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"

/* ---- the files this process has read and is writing -------------------- */

typedef struct {
    wc_file_id_t id;   /* of the file, or of its directory when absent */
    char *name;        /* as given; for an absent output, the base name too */
    char *base;        /* absent output: its base name (else NULL) */
    int used;
} entry_t;

/* The table is the process's (an output must not replace what any thread
 * read), so every access holds table_lock. */
static entry_t *inputs, *outputs;
static size_t n_inputs, n_outputs, cap_inputs, cap_outputs;
static pthread_mutex_t table_lock = PTHREAD_MUTEX_INITIALIZER;

static void lock(void)
{
    pthread_mutex_lock(&table_lock);
}

static void unlock(void)
{
    pthread_mutex_unlock(&table_lock);
}

static wc_file_id_t id_of(const struct stat *st)
{
    wc_file_id_t id = {(unsigned long long) st->st_dev,
                       (unsigned long long) st->st_ino};
    return id;
}

static int same_id(wc_file_id_t a, wc_file_id_t b)
{
    return a.dev == b.dev && a.ino == b.ino;
}

/* Adds an entry to *tab; returns its index or -1 (no memory). */
static int add_entry(entry_t **tab, size_t *n, size_t *cap, wc_file_id_t id,
                     const char *name, const char *base)
{
    size_t i;
    for (i = 0; i < *n; i++)
        if (!(*tab)[i].used)
            break;
    if (i == *n) {
        if (*n == *cap) {
            size_t nc = *cap ? 2 * *cap : 16;
            entry_t *t = wc_realloc_n(*tab, nc, 1, sizeof *t);
            if (!t)
                return -1;
            *tab = t;
            *cap = nc;
        }
        (*n)++;
    }
    entry_t *e = &(*tab)[i];
    e->id = id;
    e->name = strdup(name);
    e->base = base ? strdup(base) : NULL;
    e->used = 1;
    if (!e->name || (base && !e->base)) {
        free(e->name);
        free(e->base);
        e->used = 0;
        return -1;
    }
    return (int) i;
}

static void drop_output(int slot)
{
    lock();
    if (slot < 0 || (size_t) slot >= n_outputs) {
        unlock();
        return;
    }
    free(outputs[slot].name);
    free(outputs[slot].base);
    outputs[slot].name = outputs[slot].base = NULL;
    outputs[slot].used = 0;
    unlock();
}

void wc_file_forget(void)
{
    lock();
    for (size_t i = 0; i < n_inputs; i++)
        free(inputs[i].name), free(inputs[i].base);
    for (size_t i = 0; i < n_outputs; i++)
        free(outputs[i].name), free(outputs[i].base);
    free(inputs);
    free(outputs);
    inputs = outputs = NULL;
    n_inputs = n_outputs = cap_inputs = cap_outputs = 0;
    unlock();
}

/* ---- input --------------------------------------------------------------- */

int wc_file_read(const char *path, size_t max_bytes, char **buf, size_t *len)
{
    return wc_file_read_id(path, max_bytes, buf, len, NULL);
}

static int read_file(const char *path, size_t max_bytes, char **buf,
                     size_t *len, wc_file_id_t *id, int track);

int wc_file_read_id(const char *path, size_t max_bytes, char **buf,
                    size_t *len, wc_file_id_t *id)
{
    return read_file(path, max_bytes, buf, len, id, 1);
}

int wc_file_read_previous(const char *path, size_t max_bytes, char **buf,
                          size_t *len)
{
    return read_file(path, max_bytes, buf, len, NULL, 0);
}

/* Checks the input st against the outputs and its size, and records it
 * (track; once), holding table_lock. */
static int note_input_locked(const struct stat *st, const char *path, int track,
                             size_t max_bytes, const wc_pos_t *pos)
{
    for (size_t i = 0; i < n_outputs; i++)
        if (outputs[i].used && !outputs[i].base && same_id(outputs[i].id, id_of(st)))
            return wc_error_at(WC_EINPUT, pos, "is also the output %s", outputs[i].name);
    if ((unsigned long long) st->st_size > max_bytes)
        return wc_error_at(WC_EINPUT, pos, "larger than %zu bytes", max_bytes);
    int known = !track; /* a file read again is remembered once */
    for (size_t i = 0; i < n_inputs && !known; i++)
        known = inputs[i].used && same_id(inputs[i].id, id_of(st));
    if (!known && add_entry(&inputs, &n_inputs, &cap_inputs, id_of(st), path, NULL) < 0)
        return wc_error(WC_EFAIL, "out of memory");
    return WC_OK;
}

static int note_input(const struct stat *st, const char *path, int track, size_t max_bytes,
                      const wc_pos_t *pos)
{
    lock();
    int status = note_input_locked(st, path, track, max_bytes, pos);
    unlock();
    return status;
}

static int read_file(const char *path, size_t max_bytes, char **buf,
                     size_t *len, wc_file_id_t *id, int track)
{
    wc_pos_t pos = {path, 0, 0};
    struct stat st;
    size_t n = 0;
    /* O_NONBLOCK: opening a FIFO must not wait for a writer */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY);
    *buf = NULL;
    *len = 0;
    if (fd < 0)
        return wc_error_at(WC_EINPUT, &pos, "cannot open: %s", strerror(errno));
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        int dir = S_ISDIR(st.st_mode);
        close(fd);
        return wc_error_at(WC_EINPUT, &pos, "%s",
                           dir ? "is a directory" : "not a regular file");
    }
    int status = note_input(&st, path, track, max_bytes, &pos);
    char *b = status ? NULL : malloc((size_t) st.st_size + 1);
    if (status || !b) {
        close(fd);
        return status ? status : wc_error(WC_EFAIL, "out of memory");
    }
    while (n < (size_t) st.st_size) {
        ssize_t r = read(fd, b + n, (size_t) st.st_size - n);
        if (r < 0 && (errno == EINTR || errno == EAGAIN))
            continue;
        if (r < 0) {
            int e = errno;
            free(b);
            close(fd);
            return wc_error_at(WC_EINPUT, &pos, "cannot read: %s", strerror(e));
        }
        if (r == 0)
            break; /* the file shrank while being read */
        n += (size_t) r;
    }
    close(fd);
    b[n] = '\0';
    *buf = b;
    *len = n;
    if (id)
        *id = id_of(&st);
    return WC_OK;
}

/* ---- output -------------------------------------------------------------- */

/* The temporary files being written, for wc_output_abandon: a host's
 * signal handler removes them, so that a killed run leaves neither a
 * partial target nor a stray temporary file, whatever number of outputs it
 * had open (a fit's report, --write-model and --band; SIGKILL cannot be
 * caught; its temporary files are named TARGET.tmp.XXXXXX).  The library
 * installs no handler itself. */
#define MAX_PENDING 16
static char *volatile pending_tmp[MAX_PENDING];

void wc_output_abandon(void)
{
    for (size_t i = 0; i < MAX_PENDING; i++) {
        char *t = pending_tmp[i];
        if (t)
            unlink(t);
    }
}

static void watch(char *tmp)
{
    lock();
    for (size_t i = 0; i < MAX_PENDING; i++)
        if (!pending_tmp[i]) {
            pending_tmp[i] = tmp;
            break;
        }
    unlock();
}

static void unwatch(const char *tmp)
{
    lock();
    for (size_t i = 0; i < MAX_PENDING; i++)
        if (pending_tmp[i] == tmp)
            pending_tmp[i] = NULL;
    unlock();
}

char *wc_file_join(const char *path, const char *rel)
{
    const char *slash = strrchr(path, '/');
    size_t dl = (rel[0] == '/' || !slash) ? 0 : (size_t) (slash - path) + 1;
    char *out = malloc(dl + strlen(rel) + 1);
    if (out) {
        memcpy(out, path, dl);
        strcpy(out + dl, rel);
    }
    return out;
}

/* Follows the symbolic links of a path whose final target does not exist
 * (a dangling link, or no file at all), giving the name to create. */
static char *final_name(const char *path)
{
    char *cur = strdup(path);
    for (int hops = 0; cur && hops < 40; hops++) {
        struct stat st;
        char link[PATH_MAX];
        if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode))
            return cur;
        ssize_t r = readlink(cur, link, sizeof link - 1);
        if (r < 0)
            return cur;
        link[r] = '\0';
        char *next = wc_file_join(cur, link);
        free(cur);
        cur = next;
    }
    return cur;
}

/* Identity of the directory holding name, and name's last component. */
static int dir_id(const char *name, wc_file_id_t *id, const char **base)
{
    const char *slash = strrchr(name, '/');
    struct stat st;
    int r;
    *base = slash ? slash + 1 : name;
    if (!slash) {
        r = stat(".", &st);
    } else if (slash == name) {
        r = stat("/", &st);
    } else {
        char *d = strndup(name, (size_t) (slash - name));
        if (!d)
            return -1;
        r = stat(d, &st);
        free(d);
    }
    if (r != 0)
        return -1;
    *id = id_of(&st);
    return 0;
}

/* A path the user got wrong (no such directory, no permission) is an input
 * error; anything else (no space, I/O) a failure. */
static int create_status(int e)
{
    return (e == ENOENT || e == ENOTDIR || e == EACCES || e == EISDIR ||
            e == EROFS || e == ENAMETOOLONG || e == ELOOP)
               ? WC_EINPUT
               : WC_EFAIL;
}

/* Gives the new stream out->fp a WC_OUTPUT_BUFFER-byte buffer (glibc
 * ignores setvbuf's size without one); without memory, stdio's own. */
static void set_buffer(wc_output_t *out)
{
    out->buf = malloc(WC_OUTPUT_BUFFER);
    if (out->buf && setvbuf(out->fp, out->buf, _IOFBF, WC_OUTPUT_BUFFER) != 0) {
        free(out->buf);
        out->buf = NULL;
    }
}

static void output_reset(wc_output_t *out)
{
    free(out->path);
    free(out->target);
    free(out->tmp);
    free(out->buf);
    out->path = out->target = out->tmp = out->buf = NULL;
    out->fp = NULL;
    drop_output(out->slot);
    out->slot = -1;
}

/* Checks the target against the inputs and the open outputs and records
 * it. exists: st describes the target; else it is new in its directory. */
static int claim_locked(wc_output_t *out, int exists, const struct stat *st);

static int claim(wc_output_t *out, int exists, const struct stat *st)
{
    lock();
    int status = claim_locked(out, exists, st);
    unlock();
    return status;
}

static int claim_locked(wc_output_t *out, int exists, const struct stat *st)
{
    wc_file_id_t id;
    const char *base = NULL;
    if (exists) {
        id = id_of(st);
        for (size_t i = 0; i < n_inputs; i++)
            if (inputs[i].used && same_id(inputs[i].id, id))
                return wc_error(WC_EINPUT,
                                "%s: output would overwrite the input %s",
                                out->path, inputs[i].name);
    } else if (dir_id(out->target, &id, &base) != 0) {
        return wc_error(create_status(errno), "%s: cannot create output: %s",
                        out->path, strerror(errno));
    }
    for (size_t i = 0; i < n_outputs; i++) {
        const entry_t *e = &outputs[i];
        if (e->used && same_id(e->id, id) && !e->base == !base &&
            (!base || strcmp(e->base, base) == 0))
            return wc_error(WC_EINPUT, "%s: already an output (as %s)",
                            out->path, e->name);
    }
    out->slot = add_entry(&outputs, &n_outputs, &cap_outputs, id, out->path, base);
    if (out->slot < 0)
        return wc_error(WC_EFAIL, "out of memory");
    return WC_OK;
}

int wc_output_open(wc_output_t *out, const char *path)
{
    struct stat st;
    int status, fd = -1, exists;
    memset(out, 0, sizeof *out);
    out->slot = -1;
    out->fp = stdout;
    if (!path || strcmp(path, "-") == 0)
        return WC_OK;
    out->fp = NULL;
    exists = stat(path, &st) == 0;
    int direct = (exists && !S_ISREG(st.st_mode)) ||
                 strncmp(path, "/dev/", 5) == 0 || strncmp(path, "/proc/", 6) == 0;
    if (exists && S_ISDIR(st.st_mode))
        return wc_error(WC_EINPUT, "%s: is a directory", path);
    if (!(out->path = strdup(path)))
        return wc_error(WC_EFAIL, "out of memory");
    if (direct || exists)
        out->target = direct ? strdup(path) : realpath(path, NULL);
    else
        out->target = final_name(path);
    if (!out->target) {
        status = wc_error(create_status(errno), "%s: cannot create output: %s", path,
                          strerror(errno));
        goto fail;
    }
    if ((status = claim(out, exists, &st)))
        goto fail;
    if (exists && access(out->target, W_OK) != 0) { /* read-only: not ours */
        status = wc_error(WC_EINPUT, "%s: cannot write: %s", path, strerror(errno));
        goto fail;
    }
    if (direct) {
        fd = open(out->target, O_WRONLY | O_NOCTTY | (exists ? 0 : O_CREAT),
                  0666);
        if (fd < 0 || !(out->fp = fdopen(fd, "w"))) {
            status = wc_error(create_status(errno),
                              "%s: cannot open output: %s", path,
                              strerror(errno));
            if (fd >= 0)
                close(fd);
            goto fail;
        }
        set_buffer(out);
        return WC_OK;
    }
    out->tmp = malloc(strlen(out->target) + 16);
    if (!out->tmp) {
        status = wc_error(WC_EFAIL, "out of memory");
        goto fail;
    }
    sprintf(out->tmp, "%s.tmp.XXXXXX", out->target);
    mode_t mode;
    if (exists) {
        mode = st.st_mode & 07777; /* a replaced file keeps its mode */
    } else {
        mode_t mask = umask(0);
        umask(mask);
        mode = 0666 & ~mask;
    }
    fd = mkstemp(out->tmp);
    if (fd < 0 || fchmod(fd, mode) != 0 || !(out->fp = fdopen(fd, "w"))) {
        int e = errno;
        if (fd >= 0) {
            close(fd);
            unlink(out->tmp);
        }
        status = wc_error(create_status(e), "%s: cannot create output: %s",
                          path, strerror(e));
        goto fail;
    }
    watch(out->tmp);
    set_buffer(out);
    return WC_OK;
fail:
    output_reset(out);
    return status;
}

int wc_output_close(wc_output_t *out, int ok)
{
    int status = WC_OK;
    if (!out->path) {
        if (fflush(stdout) != 0 || ferror(stdout))
            status = wc_error(WC_EFAIL, "write error on standard output: %s",
                              strerror(errno));
        out->fp = NULL;
        return status;
    }
    if (!out->tmp) { /* written directly */
        if (fflush(out->fp) != 0 || ferror(out->fp))
            status = wc_error(WC_EFAIL, "%s: write failed: %s", out->path,
                              strerror(errno));
        if (fclose(out->fp) != 0 && !status)
            status = wc_error(WC_EFAIL, "%s: write failed: %s", out->path,
                              strerror(errno));
        out->fp = NULL;
        output_reset(out);
        return status;
    }
    if (ok && (fflush(out->fp) != 0 || ferror(out->fp) ||
               fsync(fileno(out->fp)) != 0))
        status = wc_error(WC_EFAIL, "%s: write failed: %s", out->path,
                          strerror(errno));
    if (fclose(out->fp) != 0 && ok && !status)
        status = wc_error(WC_EFAIL, "%s: write failed: %s", out->path,
                          strerror(errno));
    if (ok && !status && rename(out->tmp, out->target) != 0)
        status = wc_error(WC_EFAIL, "%s: cannot rename output: %s", out->path,
                          strerror(errno));
    if (!ok || status)
        unlink(out->tmp);
    unwatch(out->tmp);
    out->fp = NULL;
    output_reset(out);
    return status;
}

int wc_output_end(wc_output_t *out, int status, int commit)
{
    if (!out->fp)
        return status;
    int st = wc_output_close(out, commit);
    return status ? status : st;
}
