/* sweepfile.c: parse and compare sweep files (see sweepfile.h). */
#include "sweepfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "model.h"

unsigned long long wc_sweepfile_count(unsigned long long p, unsigned long i,
                                      unsigned long n)
{
    return p > i ? (p - i - 1) / n + 1 : 0;
}

void wc_sweepfile_clear(wc_sweepfile_t *f)
{
    for (size_t r = 0; f->rows && r < f->nrows; r++)
        free(f->rows[r]);
    free(f->rows);
    free(f->identity);
    free(f->header);
    memset(f, 0, sizeof *f);
}

void wc_sweepfile_write_shard(FILE *fp, unsigned long i, unsigned long n,
                              unsigned long long points)
{
    fprintf(fp, "# shard: %lu/%lu (%llu points)\n", i, n,
            wc_sweepfile_count(points, i, n));
}

static int bad(const char *name, unsigned long line, const char *what)
{
    wc_pos_t pos = {name, line, 0};
    if (line)
        return wc_error(WC_EINPUT, "%s:%lu: %s", name, line, what);
    return wc_error_at(WC_EINPUT, &pos, "%s", what);
}

static int parse_ull(const char *s, char **end, unsigned long long *v)
{
    if (*s < '0' || *s > '9')
        return -1;
    errno = 0;
    *v = strtoull(s, end, 10);
    return errno ? -1 : 0;
}

/* The header the identity's "# axes:" and "# series:" lines call for:
   point, each axis's path, then each series's _peak, _freq_hz and
   _phase_deg, then f1_hz (malloc'd; NULL: out of memory or no such lines). */
static char *expected_header(const char *identity)
{
    const char *ax = strstr(identity, "\n# axes:"), *se = strstr(identity, "\n# series:");
    char *out;
    size_t len;
    FILE *fp;
    if (!ax || !se || !(fp = open_memstream(&out, &len)))
        return NULL;
    fputs("point", fp);
    for (const char *t = ax + 8; *t && *t != '\n';) {
        while (*t == ' ')
            t++;
        size_t l = strcspn(t, " \n");
        const char *eq = memchr(t, '=', l);
        if (l)
            fprintf(fp, ",%.*s", (int) (eq ? (size_t) (eq - t) : l), t);
        t += l;
    }
    for (const char *t = se + 10; *t && *t != '\n';) {
        while (*t == ' ')
            t++;
        size_t l = strcspn(t, " \n");
        if (l)
            fprintf(fp, ",%.*s_peak,%.*s_freq_hz,%.*s_phase_deg", (int) l, t, (int) l, t,
                    (int) l, t);
        t += l;
    }
    fputs(",f1_hz", fp);
    /* ride, then surface columns: the "# ride: ...; columns: A B ..." and
       "# surface: ...; columns: ..." lines name them */
    static const char *const kinds[] = {"\n# ride:", "\n# surface:"};
    for (int q = 0; q < 2; q++) {
        const char *ri = strstr(identity, kinds[q]), *nl = ri ? strchr(ri + 1, '\n') : NULL;
        const char *co = ri ? strstr(ri, "; columns: ") : NULL;
        if (co && (!nl || co < nl))
            for (const char *t = co + 11; *t && *t != '\n';) {
                while (*t == ' ')
                    t++;
                size_t l = strcspn(t, " \n");
                if (l)
                    fprintf(fp, ",%.*s", (int) l, t);
                t += l;
            }
    }
    if (fclose(fp) != 0)
        return NULL;
    return out;
}

/* Checks a row: ncol fields, its index first, numbers after. */
static int check_row(const char *name, unsigned long line, const char *row,
                     size_t ncol, unsigned long long want)
{
    char msg[160], *end;
    unsigned long long p;
    if (parse_ull(row, &end, &p) || *end != ',') {
        snprintf(msg, sizeof msg, "expected a point index");
        return bad(name, line, msg);
    }
    if (p != want) {
        snprintf(msg, sizeof msg, "point %llu where point %llu belongs", p, want);
        return bad(name, line, msg);
    }
    size_t nf = 1;
    const char *s = end + 1;
    for (;;) {
        const char *comma = strchr(s, ',');
        size_t fl = comma ? (size_t) (comma - s) : strlen(s);
        char field[64];
        double v;
        nf++;
        if (fl == 0 || fl >= sizeof field) {
            snprintf(msg, sizeof msg, "field %zu is %s", nf,
                     fl ? "too long" : "empty");
            return bad(name, line, msg);
        }
        memcpy(field, s, fl);
        field[fl] = '\0';
        if (wc_parse_double(field, &v)) {
            snprintf(msg, sizeof msg, "field %zu '%.32s' is not a finite number",
                     nf, field);
            return bad(name, line, msg);
        }
        if (!comma)
            break;
        s = comma + 1;
    }
    if (nf != ncol) {
        snprintf(msg, sizeof msg, "%zu fields where the header has %zu", nf, ncol);
        return bad(name, line, msg);
    }
    return WC_OK;
}

int wc_sweepfile_parse(const char *name, const char *text, size_t len,
                       wc_sweepfile_t *f)
{
    size_t pos = 0, cap = 0, idlen = 0, ncol = 0;
    unsigned long line = 0;
    int status = WC_OK, phase = 0, have_points = 0; /* 0 identity, 1 header, 2 rows */
    memset(f, 0, sizeof *f);
    f->name = name;
    if (memchr(text, '\0', len))
        return bad(name, 0, "binary data (NUL byte) in file");
    f->identity = malloc(len + 2); /* a last line without its newline gets one */
    if (!f->identity)
        return wc_error(WC_EFAIL, "out of memory");
    f->identity[0] = '\0';
    while (pos < len && !status) {
        const char *nl = memchr(text + pos, '\n', len - pos);
        size_t ll = nl ? (size_t) (nl - (text + pos)) : len - pos;
        const char *s = text + pos;
        line++;
        pos += ll + 1;
        if (nl && ll > 0 && s[ll - 1] == '\r') /* CRLF, as an editor may save it */
            ll--;
        if (line == 1 && (ll != 13 || strncmp(s, "# wcfit sweep", 13) != 0)) {
            status = bad(name, 1, "not a wcfit sweep file (no '# wcfit sweep' "
                                  "line: a file of another program, or of a "
                                  "wcfit before 0.1.0?)");
            break;
        }
        if (phase == 0) {
            if (ll < 2 || s[0] != '#') {
                status = bad(name, line, "expected '# shard: I/N (M points)' "
                                         "before the header");
                break;
            }
            if (ll > 9 && strncmp(s, "# shard: ", 9) == 0) {
                char buf[128], *end;
                unsigned long long i, n, m;
                snprintf(buf, sizeof buf, "%.*s", (int) (ll - 9 < 100 ? ll - 9 : 100), s + 9);
                if (parse_ull(buf, &end, &i) || *end != '/' ||
                    parse_ull(end + 1, &end, &n) || strncmp(end, " (", 2) != 0 ||
                    parse_ull(end + 2, &end, &m) || strcmp(end, " points)") != 0 ||
                    n < 1 || i >= n) {
                    status = bad(name, line, "bad shard line (expected '# shard: "
                                             "I/N (M points)')");
                    break;
                }
                if (!have_points) {
                    status = bad(name, line, "no '# points:' line before the "
                                             "shard line");
                    break;
                }
                f->shard_i = (unsigned long) i;
                f->shard_n = (unsigned long) n;
                f->mine = m;
                if (m != wc_sweepfile_count(f->points, f->shard_i, f->shard_n)) {
                    status = bad(name, line, "shard point count does not match "
                                             "'# points:'");
                    break;
                }
                phase = 1;
                continue;
            }
            if (ll > 10 && strncmp(s, "# points: ", 10) == 0) {
                char buf[32], *end;
                snprintf(buf, sizeof buf, "%.*s", (int) (ll - 10 < 31 ? ll - 10 : 31), s + 10);
                if (parse_ull(buf, &end, &f->points) || *end) {
                    status = bad(name, line, "bad '# points:' line");
                    break;
                }
                have_points = 1;
            }
            memcpy(f->identity + idlen, s, ll);
            idlen += ll;
            f->identity[idlen++] = '\n';
            f->identity[idlen] = '\0';
            continue;
        }
        if (phase == 1) {
            if (ll < 6 || strncmp(s, "point,", 6) != 0 || !nl) {
                status = bad(name, line, "expected the header 'point,...'");
                break;
            }
            if (!(f->header = strndup(s, ll))) {
                status = wc_error(WC_EFAIL, "out of memory");
                break;
            }
            /* the columns are the identity's: a header edited or swapped
               against it would label one column's numbers with another's
               name */
            char *want = expected_header(f->identity);
            if (!want || strcmp(want, f->header) != 0) {
                char msg[400];
                snprintf(msg, sizeof msg, "the header does not match the '# axes:' and "
                         "'# series:' lines (expected '%.300s')", want ? want : "point,...");
                free(want);
                status = bad(name, line, msg);
                break;
            }
            free(want);
            ncol = 1;
            for (size_t k = 0; k < ll; k++)
                ncol += s[k] == ',';
            phase = 2;
            continue;
        }
        if (!nl) { /* the last row was cut short */
            snprintf(f->why, sizeof f->why, "line %lu is cut short", line);
            break;
        }
        if (f->nrows == f->mine) {
            status = bad(name, line, "more rows than the shard's points");
            break;
        }
        unsigned long long want = f->shard_i + (unsigned long long) f->nrows * f->shard_n;
        char *row = strndup(s, ll);
        if (!row) {
            status = wc_error(WC_EFAIL, "out of memory");
            break;
        }
        if ((status = check_row(name, line, row, ncol, want))) {
            free(row);
            break;
        }
        if (f->nrows == cap) {
            cap = cap ? 2 * cap : 256;
            char **r = wc_realloc_n(f->rows, cap, 1, sizeof *r);
            if (!r) {
                free(row);
                status = wc_error(WC_EFAIL, "out of memory");
                break;
            }
            f->rows = r;
        }
        f->rows[f->nrows++] = row;
    }
    if (!status && phase < 2)
        status = bad(name, line, phase == 0 ? "no '# shard:' line"
                                            : "no header line");
    if (status) {
        wc_sweepfile_clear(f);
        return status;
    }
    f->complete = f->nrows == f->mine && !f->why[0];
    if (!f->complete && !f->why[0])
        snprintf(f->why, sizeof f->why, "%zu of its %llu rows", f->nrows, f->mine);
    return WC_OK;
}

int wc_sweepfile_same(const char *fa, const char *a, const char *fb,
                      const char *b)
{
    while (*a || *b) {
        const char *ea = strchr(a, '\n'), *eb = strchr(b, '\n');
        size_t la = ea ? (size_t) (ea - a) : strlen(a);
        size_t lb = eb ? (size_t) (eb - b) : strlen(b);
        if (la != lb || memcmp(a, b, la) != 0) {
            if (!la)
                return wc_error(WC_EINPUT, "%s is another sweep than %s: it has "
                                "'%.*s' where %s has nothing",
                                fb, fa, (int) (lb > 300 ? 300 : lb), b, fa);
            if (!lb)
                return wc_error(WC_EINPUT, "%s is another sweep than %s: %s has "
                                "'%.*s' where %s has nothing",
                                fb, fa, fa, (int) (la > 300 ? 300 : la), a, fb);
            return wc_error(WC_EINPUT, "%s is another sweep than %s: '%.*s' "
                            "differs from '%.*s'",
                            fb, fa, (int) (lb > 300 ? 300 : lb), b,
                            (int) (la > 300 ? 300 : la), a);
        }
        a += la + (ea ? 1 : 0);
        b += lb + (eb ? 1 : 0);
    }
    return WC_OK;
}
