/* output.c: write-to-temporary-then-rename outputs (see output.h). */
#include "file.h"

#include <errno.h>
#include <signal.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"

int wc_file_read(const char *path, size_t max_bytes, char **buf, size_t *len)
{
    wc_pos_t pos = {path, 0, 0};
    struct stat st;
    size_t n = 0;
    int fd = open(path, O_RDONLY);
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
    if ((unsigned long long) st.st_size > max_bytes) {
        close(fd);
        return wc_error_at(WC_EINPUT, &pos, "larger than %zu bytes", max_bytes);
    }
    char *b = malloc((size_t) st.st_size + 1);
    if (!b) {
        close(fd);
        return wc_error(WC_EFAIL, "out of memory");
    }
    while (n < (size_t) st.st_size) {
        ssize_t r = read(fd, b + n, (size_t) st.st_size - n);
        if (r < 0 && errno == EINTR)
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
    return WC_OK;
}

/* The temporary file being written, removed if SIGINT, SIGTERM or SIGHUP
 * ends the process (Ctrl-C, scancel, parallel --halt): a killed run leaves
 * neither a partial target nor a stray temporary file.  SIGKILL cannot be
 * caught; its temporary file is named TARGET.tmp.XXXXXX. */
static char *volatile pending_tmp;

static void on_signal(int sig)
{
    char *t = pending_tmp;
    if (t)
        unlink(t);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void watch(char *tmp)
{
    static int installed;
    pending_tmp = tmp;
    if (!installed) {
        const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
            sigaction(sigs[i], &sa, NULL);
        installed = 1;
    }
}

int wc_output_open(wc_output_t *out, const char *path)
{
    int fd;
    out->fp = stdout;
    out->path = out->tmp = NULL;
    if (!path || strcmp(path, "-") == 0)
        return WC_OK;
    out->path = strdup(path);
    out->tmp = malloc(strlen(path) + 16);
    if (!out->path || !out->tmp) {
        free(out->path);
        free(out->tmp);
        out->path = out->tmp = NULL;
        out->fp = NULL;
        return wc_error(WC_EFAIL, "out of memory");
    }
    sprintf(out->tmp, "%s.tmp.XXXXXX", path);
    fd = mkstemp(out->tmp);
    if (fd < 0 || !(out->fp = fdopen(fd, "w"))) {
        int e = errno;
        if (fd >= 0) {
            close(fd);
            unlink(out->tmp);
        }
        free(out->path);
        free(out->tmp);
        out->path = out->tmp = NULL;
        out->fp = NULL;
        return wc_error(WC_EFAIL, "%s: cannot create output: %s", path,
                        strerror(e));
    }
    watch(out->tmp);
    return WC_OK;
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
    if (ok && (fflush(out->fp) != 0 || ferror(out->fp) ||
               fsync(fileno(out->fp)) != 0))
        status = wc_error(WC_EFAIL, "%s: write failed: %s", out->path,
                          strerror(errno));
    if (fclose(out->fp) != 0 && ok && !status)
        status = wc_error(WC_EFAIL, "%s: write failed: %s", out->path,
                          strerror(errno));
    if (ok && !status && rename(out->tmp, out->path) != 0)
        status = wc_error(WC_EFAIL, "%s: cannot rename output: %s", out->path,
                          strerror(errno));
    if (!ok || status)
        unlink(out->tmp);
    pending_tmp = NULL;
    free(out->path);
    free(out->tmp);
    out->fp = NULL;
    out->path = out->tmp = NULL;
    return status;
}

int wc_output_end(wc_output_t *out, int status, int commit)
{
    if (!out->fp)
        return status;
    int st = wc_output_close(out, commit);
    return status ? status : st;
}
