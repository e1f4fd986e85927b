/* data.c: read measured transmissibility files (see data.h). */
#include "data.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "file.h"
#include "grid.h"
#include "model.h"

typedef struct {
    wc_data_t *d;
    size_t cap;
    unsigned long line;
    int header_seen, data_seen;
    int ncol;          /* columns per row, fixed by the header or first row */
    int kind_seen, source_seen, quantity_seen;
    wc_data_format_t fmt;
} parser_t;

static const char *value_name(const parser_t *P)
{
    return P->fmt == WC_DATA_PSD ? "psd" : "transmissibility";
}

/* Input error at column col of the current line. */
#define AT(P, col, ...)                                                        \
    wc_error_at(WC_EINPUT,                                                     \
                &(wc_pos_t){(P)->d->file, (P)->line, (unsigned long) (col)},   \
                __VA_ARGS__)

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    char *e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'))
        *--e = '\0';
    return s;
}

/* "# key: value" metadata; other comments are ignored. */
static int comment(parser_t *P, char *text)
{
    static const char *const keys[] = {"observable", "source", "kind",
                                       "quantity"};
    char *s = trim(text + 1);
    for (size_t k = 0; k < 4; k++) {
        size_t kl = strlen(keys[k]);
        if (strncmp(s, keys[k], kl) != 0 || s[kl] != ':')
            continue;
        char *v = trim(s + kl + 1);
        size_t col = (size_t) (v - text) + 1;
        int psd = P->fmt == WC_DATA_PSD;
        if ((k == 0 || k == 2) && psd)
            return AT(P, 1, "'# %s:' is for transmissibility data, not a PSD",
                      keys[k]);
        if (k == 3 && !psd)
            return AT(P, 1, "'# quantity:' is for PSD files, not "
                            "transmissibility data");
        if (k == 0) {
            if (P->d->observable)
                return AT(P, 1, "# observable: given twice");
            P->d->observable = strdup(v);
            P->d->observable_pos.file = P->d->file;
            P->d->observable_pos.line = P->line;
            P->d->observable_pos.col = col;
            if (!P->d->observable)
                return wc_error(WC_EFAIL, "out of memory");
        } else if (k == 1) {
            if (P->source_seen++)
                return AT(P, 1, "# source: given twice");
            P->d->source = strdup(v);
            if (!P->d->source)
                return wc_error(WC_EFAIL, "out of memory");
        } else if (k == 2) {
            if (P->kind_seen++)
                return AT(P, 1, "# kind: given twice");
            if (strcmp(v, "curve") == 0)
                P->d->kind = WC_DATA_CURVE;
            else if (strcmp(v, "peak") == 0)
                P->d->kind = WC_DATA_PEAK;
            else
                return AT(P, col, "unknown kind '%.64s' (expected curve or peak)",
                          v);
        } else {
            if (P->quantity_seen++)
                return AT(P, 1, "# quantity: given twice");
            if (strcmp(v, "displacement") == 0)
                P->d->displacement = 1;
            else if (strcmp(v, "acceleration") != 0)
                return AT(P, col, "unknown quantity '%.64s' (expected "
                                  "acceleration or displacement)",
                          v);
        }
        return WC_OK;
    }
    return WC_OK;
}

/* Splits line into at most 4 fields at ',' ';' or tab; col[] gets 1-based
 * columns. Returns the number of fields (5 means too many). */
static int split(char *line, char **field, size_t *col)
{
    int n = 0;
    char *p = line;
    for (;;) {
        if (n == 4)
            return 5;
        char *start = p;
        while (*p && *p != ',' && *p != ';' && *p != '\t')
            p++;
        char end = *p;
        *p = '\0';
        field[n] = trim(start);
        col[n] = (size_t) (field[n] - line) + 1;
        n++;
        if (!end)
            return n;
        p++;
    }
}

static int header(parser_t *P, char **field, size_t *col, int nf)
{
    const char *const names[] = {"freq_hz", value_name(P), "sd"};
    int maxc = P->fmt == WC_DATA_PSD ? 2 : 3;
    wc_pos_t pos = {P->d->file, P->line, 1};
    if (nf < 2 || nf > maxc)
        return wc_error_at(WC_EINPUT, &pos,
                           "expected header freq_hz,%s%s, got %d%s columns",
                           value_name(P), maxc == 3 ? "[,sd]" : "",
                           nf > 4 ? 4 : nf, nf > 4 ? " or more" : "");
    for (int i = 0; i < nf; i++)
        if (strcmp(field[i], names[i]) != 0) {
            pos.col = (unsigned long) col[i];
            return wc_error_at(WC_EINPUT, &pos,
                               "expected column '%s' in the header, got "
                               "'%.64s'",
                               names[i], field[i]);
        }
    P->ncol = nf;
    P->header_seen = 1;
    return WC_OK;
}

static int row(parser_t *P, char **field, size_t *col, int nf)
{
    wc_data_t *d = P->d;
    double v[3];
    if (P->ncol == 0) {
        int maxc = P->fmt == WC_DATA_PSD ? 2 : 3;
        if (nf < 2 || nf > maxc) {
            wc_pos_t pos = {d->file, P->line, 1};
            return wc_error_at(WC_EINPUT, &pos,
                               "expected %s columns (freq_hz,%s%s), got %d%s",
                               maxc == 3 ? "2 or 3" : "2", value_name(P),
                               maxc == 3 ? "[,sd]" : "", nf > 4 ? 4 : nf,
                               nf > 4 ? " or more" : "");
        }
        P->ncol = nf;
    }
    if (nf != P->ncol) {
        wc_pos_t pos = {d->file, P->line, 1};
        return wc_error_at(WC_EINPUT, &pos, "expected %d columns, got %d%s",
                           P->ncol, nf > 4 ? 4 : nf, nf > 4 ? " or more" : "");
    }
    for (int i = 0; i < nf; i++) {
        if (field[i][0] == '\0')
            return AT(P, col[i], "empty field");
        if (wc_parse_double(field[i], &v[i]))
            return AT(P, col[i], "expected a finite number, got '%.64s'",
                      field[i]);
    }
    if (!(v[0] > 0))
        return AT(P, col[0], "frequency must be > 0, got '%.64s'", field[0]);
    if (v[0] < WC_GRID_FMIN || v[0] > WC_GRID_FMAX)
        return AT(P, col[0], "frequency must be within %g..%g Hz, got '%.64s'",
                  WC_GRID_FMIN, WC_GRID_FMAX, field[0]);
    if (!(v[1] >= 0))
        return AT(P, col[1], "%s must be >= 0, got '%.64s'", value_name(P),
                  field[1]);
    if (nf == 3 && !(v[2] > 0))
        return AT(P, col[2], "sd must be > 0, got '%.64s'", field[2]);
    if (d->n >= WC_DATA_MAX_ROWS)
        return AT(P, 1, "more than %d data rows", WC_DATA_MAX_ROWS);
    if (d->n == P->cap) {
        size_t cap = P->cap ? 2 * P->cap : 64;
        double *f = realloc(d->freq_hz, cap * sizeof *f);
        if (f)
            d->freq_hz = f;
        double *t = realloc(d->value, cap * sizeof *t);
        if (t)
            d->value = t;
        double *s = realloc(d->sd, cap * sizeof *s);
        if (s)
            d->sd = s;
        unsigned long *l = realloc(d->line, cap * sizeof *l);
        if (l)
            d->line = l;
        if (!f || !t || !s || !l)
            return wc_error(WC_EFAIL, "out of memory");
        P->cap = cap;
    }
    d->freq_hz[d->n] = v[0];
    d->value[d->n] = v[1];
    d->sd[d->n] = nf == 3 ? v[2] : 1.0;
    d->line[d->n] = P->line;
    d->n++;
    P->data_seen = 1;
    return WC_OK;
}

typedef struct {
    double f;
    size_t i;
} keyed_t;

static int cmp_keyed(const void *a, const void *b)
{
    double x = ((const keyed_t *) a)->f, y = ((const keyed_t *) b)->f;
    return (x > y) - (x < y);
}

static int check_duplicates(const wc_data_t *d)
{
    keyed_t *k = malloc((d->n ? d->n : 1) * sizeof *k);
    int status = WC_OK;
    if (!k)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t i = 0; i < d->n; i++) {
        k[i].f = d->freq_hz[i];
        k[i].i = i;
    }
    qsort(k, d->n, sizeof *k, cmp_keyed);
    for (size_t i = 1; i < d->n; i++)
        if (k[i].f == k[i - 1].f) {
            size_t a = k[i].i > k[i - 1].i ? k[i].i : k[i - 1].i;
            size_t b = k[i].i > k[i - 1].i ? k[i - 1].i : k[i].i;
            wc_pos_t pos = {d->file, d->line[a], 1};
            status = wc_error_at(WC_EINPUT, &pos,
                                 "duplicate frequency %g Hz (also on line %lu)",
                                 d->freq_hz[a], d->line[b]);
            break;
        }
    free(k);
    return status;
}

int wc_data_parse(const char *name, const char *text, size_t len,
                  wc_data_t **out)
{
    return wc_data_parse_as(name, text, len, WC_DATA_TRANSMISSIBILITY, out);
}

int wc_data_parse_as(const char *name, const char *text, size_t len,
                     wc_data_format_t fmt, wc_data_t **out)
{
    parser_t P;
    char buf[WC_DATA_MAX_LINE + 2];
    int status = WC_OK;
    size_t pos = 0;
    *out = NULL;
    memset(&P, 0, sizeof P);
    P.fmt = fmt;
    P.d = calloc(1, sizeof *P.d);
    if (!P.d || !(P.d->file = strdup(name))) {
        free(P.d);
        return wc_error(WC_EFAIL, "out of memory");
    }
    if (memchr(text, '\0', len)) {
        wc_pos_t p = {P.d->file, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "binary data (NUL byte) in file");
        goto done;
    }
    while (pos < len && !status) {
        const char *nl = memchr(text + pos, '\n', len - pos);
        size_t ll = nl ? (size_t) (nl - (text + pos)) : len - pos;
        P.line++;
        if (ll > WC_DATA_MAX_LINE) {
            wc_pos_t p = {P.d->file, P.line, WC_DATA_MAX_LINE + 1};
            status = wc_error_at(WC_EINPUT, &p, "line longer than %d characters",
                                 WC_DATA_MAX_LINE);
            break;
        }
        memcpy(buf, text + pos, ll);
        buf[ll] = '\0';
        pos += ll + 1;
        char *s = trim(buf);
        if (P.line == 1 && (unsigned char) s[0] == 0xEF &&
            (unsigned char) s[1] == 0xBB && (unsigned char) s[2] == 0xBF)
            s = trim(s + 3); /* UTF-8 byte order mark, as some tools write */
        if (*s == '\0')
            continue;
        if (*s == '#') {
            status = comment(&P, s);
            continue;
        }
        char *field[4];
        size_t col[4];
        int nf = split(s, field, col);
        for (int i = 0; i < nf && i < 4; i++)
            col[i] += (size_t) (s - buf);
        double dummy;
        if (!P.header_seen && !P.data_seen &&
            wc_parse_double(field[0], &dummy) != 0 &&
            isalpha((unsigned char) field[0][0]))
            status = header(&P, field, col, nf);
        else
            status = row(&P, field, col, nf);
    }
    if (!status && P.d->n == 0) {
        wc_pos_t p = {P.d->file, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "no data rows%s",
                             P.header_seen ? " (header only)" : "");
    }
    if (!status && fmt == WC_DATA_PSD && !P.quantity_seen) {
        wc_pos_t p = {P.d->file, 0, 0};
        status = wc_error_at(WC_EINPUT, &p,
                             "a PSD file must say what it is: '# quantity: "
                             "acceleration' ((m/s^2)^2/Hz) or '# quantity: "
                             "displacement' (m^2/Hz)");
    }
    if (!status)
        status = check_duplicates(P.d);
    if (!status && P.ncol == 2) {
        free(P.d->sd);
        P.d->sd = NULL;
    }
done:
    if (status) {
        wc_data_free(P.d);
        return status;
    }
    *out = P.d;
    return WC_OK;
}

int wc_data_load(const char *path, wc_data_t **out)
{
    return wc_data_load_as(path, WC_DATA_TRANSMISSIBILITY, out);
}

int wc_data_load_as(const char *path, wc_data_format_t fmt, wc_data_t **out)
{
    char *buf;
    size_t n;
    int status = wc_file_read(path, WC_DATA_MAX_BYTES, &buf, &n);
    *out = NULL;
    if (status)
        return status;
    status = wc_data_parse_as(path, buf, n, fmt, out);
    free(buf);
    return status;
}

void wc_data_free(wc_data_t *data)
{
    if (!data)
        return;
    free(data->freq_hz);
    free(data->value);
    free(data->sd);
    free(data->line);
    free(data->observable);
    free(data->source);
    free(data->file);
    free(data);
}
