/* output.c: write-to-temporary-then-rename outputs (see output.h). */
#include "output.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"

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
    return WC_OK;
}

int wc_output_close(wc_output_t *out, int ok)
{
    int status = WC_OK;
    if (!out->path) {
        if (fflush(stdout) != 0 || ferror(stdout))
            status = wc_error(WC_EFAIL, "write error on standard output: %s",
                              strerror(errno));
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
    free(out->path);
    free(out->tmp);
    out->fp = NULL;
    out->path = out->tmp = NULL;
    return status;
}
