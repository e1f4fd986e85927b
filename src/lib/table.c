/* table.c: the reader of tabular files (see table.h). */
#include "table.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "file.h"
#include "model.h"

typedef struct {
    const wc_table_spec_t *spec;
    wc_table_t *t;
    size_t cap;
    unsigned long line;
    int data_seen;
    size_t nfield;                   /* fields per row (0: not yet known) */
    size_t map[WC_TABLE_MAX_FIELDS]; /* field i is the spec's column map[i]
                                        (SKIP: not read) */
    const char *const *names;        /* wc_table_parse_named's, or NULL */
    int mixed;                       /* this line has ',' beside ';' or tab */
} parser_t;

#define SKIP ((size_t) -1)

/* Input error at column col of the current line. */
#define AT(P, col, ...)                                                        \
    wc_error_at(WC_EINPUT,                                                     \
                &(wc_pos_t){(P)->t->file, (P)->line, (unsigned long) (col)},   \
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

/* The columns' names, "a,b[,c]", for messages. */
static void names(const wc_table_spec_t *sp, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t j = 0; j < sp->ncol && n < size; j++)
        n += (size_t) snprintf(buf + n, size - n, "%s%s%s", j == sp->nrequired ? "[" : "",
                               j ? "," : "", sp->col[j].name);
    if (sp->ncol > sp->nrequired && n < size)
        snprintf(buf + n, size - n, "]");
}

/* "2 or 3", "2": how many columns a row may have. */
static void counts(const wc_table_spec_t *sp, char *buf, size_t size)
{
    if (sp->ncol == sp->nrequired)
        snprintf(buf, size, "%zu", sp->ncol);
    else if (sp->ncol == sp->nrequired + 1)
        snprintf(buf, size, "%zu or %zu", sp->nrequired, sp->ncol);
    else
        snprintf(buf, size, "%zu to %zu", sp->nrequired, sp->ncol);
}

/* "# key: value" metadata; other comments are ignored. */
static int comment(parser_t *P, char *text)
{
    const wc_table_spec_t *sp = P->spec;
    char *s = trim(text + 1);
    for (size_t k = 0; sp->foreign && sp->foreign[k]; k++) {
        size_t kl = strlen(sp->foreign[k]);
        if (strncmp(s, sp->foreign[k], kl) == 0 && s[kl] == ':')
            return AT(P, 1, "'# %s:' is %s", sp->foreign[k], sp->foreign_note);
    }
    for (size_t k = 0; sp->keys && sp->keys[k] && k < WC_TABLE_MAX_KEYS; k++) {
        size_t kl = strlen(sp->keys[k]);
        if (strncmp(s, sp->keys[k], kl) != 0 || s[kl] != ':')
            continue;
        char *v = trim(s + kl + 1);
        if (P->t->meta[k])
            return AT(P, 1, "# %s: given twice", sp->keys[k]);
        if (!(P->t->meta[k] = strdup(v)))
            return wc_error(WC_EFAIL, "out of memory");
        P->t->meta_pos[k].file = P->t->file;
        P->t->meta_pos[k].line = P->line;
        P->t->meta_pos[k].col = (unsigned long) (v - text) + 1;
        return WC_OK;
    }
    return WC_OK;
}

/* Splits line into at most WC_TABLE_MAX_FIELDS fields at ',' ';' or tab
 * outside double quotes (a quoted field, as R's write.csv writes headers,
 * is unquoted in place: "" is a quote); col[] gets 1-based columns.  Returns
 * the number of fields (WC_TABLE_MAX_FIELDS + 1: too many); *trail is 1
 * when the line ends with a separator (its last field empty). */
static int split(char *line, char **field, size_t *col, int *trail)
{
    int n = 0;
    char *p = line;
    *trail = 0;
    for (;;) {
        if (n == WC_TABLE_MAX_FIELDS)
            return n + 1;
        char *start = p;
        while (*p == ' ')
            p++;
        if (*p == '"') { /* quoted: copied over itself without its quotes */
            char *out = p, *q = p + 1;
            for (; *q && !(*q == '"' && q[1] != '"'); q++) {
                if (*q == '"')
                    q++;
                *out++ = *q;
            }
            if (*q == '"')
                q++;
            char *rest = out;
            while (*q && *q != ',' && *q != ';' && *q != '\t')
                *rest++ = *q++; /* anything after the closing quote, kept */
            p = q;
            char end = *p;
            *rest = '\0';
            field[n] = trim(start);
            col[n] = (size_t) (start - line) + 1;
            n++;
            if (!end)
                return n;
            p++;
            if (!*p)
                *trail = 1;
            continue;
        }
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
        if (!*p)
            *trail = 1;
    }
}

/* "3" or "4 or more" (split's count) */
#define SHOWN(nf) ((nf) > WC_TABLE_MAX_FIELDS ? WC_TABLE_MAX_FIELDS + 1 : (nf)), \
                  ((nf) > WC_TABLE_MAX_FIELDS ? " or more" : "")

/* Field f names spec column j: its name or one of its '|'-separated
   aliases (any case), or, given names[j], exactly that. */
static int names_column(const parser_t *P, const char *f, size_t j)
{
    const wc_table_column_t *c = &P->spec->col[j];
    if (P->names && P->names[j])
        return strcmp(f, P->names[j]) == 0;
    if (strcmp(f, c->name) == 0)
        return 1;
    for (const char *a = c->alias; a && *a;) {
        size_t n = strcspn(a, "|");
        if (n == strlen(f) && strncasecmp(f, a, n) == 0)
            return 1;
        a += n + (a[n] == '|');
    }
    return 0;
}

/* " (decimal commas? ...)" after a message about a line that has ',' beside
   ';' or tab */
#define MIXED(P) ((P)->mixed ? ": ',' beside ';' or tab (decimal commas? wcfit reads '.' as " \
                               "the decimal point and ',' as a field separator)" : "")

static int header(parser_t *P, char **field, size_t *col, int nf)
{
    const wc_table_spec_t *sp = P->spec;
    char all[160];
    names(sp, all, sizeof all);
    if (nf > WC_TABLE_MAX_FIELDS || nf < (int) sp->nrequired ||
        (!P->names && nf > (int) sp->ncol))
        return AT(P, 1, "expected header %s, got %d%s columns", all, SHOWN(nf));
    size_t last = 0;
    for (int i = 0; i < nf; i++) {
        size_t j = 0;
        while (j < sp->ncol && !names_column(P, field[i], j))
            j++;
        if (j == sp->ncol && P->names) { /* a column not asked for */
            P->map[i] = SKIP;
            continue;
        }
        if (j == sp->ncol) /* the name this place has in the spec's order */
            return AT(P, col[i], "expected column '%s' in the header, got '%.64s'",
                      sp->col[i].name, field[i]);
        if (P->t->has[j])
            return strcmp(field[i], sp->col[j].name) == 0
                       ? AT(P, col[i], "column '%s' named twice in the header", field[i])
                       : AT(P, col[i], "column '%s' named twice in the header (as '%.64s')",
                            sp->col[j].name, field[i]);
        P->t->has[j] = 1;
        P->map[i] = j;
        last = j + 1 > last ? j + 1 : last;
    }
    /* the required columns and every one asked for by name are there */
    for (size_t j = 0; j < sp->ncol; j++) {
        int asked = P->names && P->names[j];
        if (P->t->has[j] || !(asked || j < sp->nrequired))
            continue;
        return asked ? AT(P, 1, "the header has no column '%.64s' (the %s column asked for)",
                          P->names[j], sp->col[j].label)
                     : AT(P, 1, "the header has no column '%s' (expected %s)",
                          sp->col[j].name, all);
    }
    P->nfield = (size_t) nf;
    P->t->ncol = last;
    P->t->header = 1;
    return WC_OK;
}

static int row(parser_t *P, char **field, size_t *col, int nf)
{
    const wc_table_spec_t *sp = P->spec;
    wc_table_t *t = P->t;
    double v[WC_TABLE_MAX_COLS];
    if (P->nfield == 0 && P->names)
        return AT(P, 1, "no header: the columns asked for are named in a header line");
    if (P->nfield == 0) { /* no header: the spec's first nf columns */
        if (nf < (int) sp->nrequired || nf > (int) sp->ncol) {
            char all[160], cnt[32];
            names(sp, all, sizeof all);
            counts(sp, cnt, sizeof cnt);
            return AT(P, 1, "expected %s columns (%s), got %d%s%s", cnt, all, SHOWN(nf),
                      MIXED(P));
        }
        P->nfield = t->ncol = (size_t) nf;
        for (size_t j = 0; j < t->ncol; j++)
            P->map[j] = j, t->has[j] = 1;
    }
    if (nf != (int) P->nfield)
        return AT(P, 1, "expected %zu columns, got %d%s%s", P->nfield, SHOWN(nf), MIXED(P));
    if (P->mixed)
        return AT(P, 1, "%s", MIXED(P) + 2);
    for (size_t j = 0; j < t->ncol; j++)
        v[j] = NAN;
    for (int i = 0; i < nf; i++) {
        size_t j = P->map[i];
        if (j == SKIP)
            continue;
        const wc_table_column_t *c = &sp->col[j];
        if (field[i][0] == '\0')
            return AT(P, col[i], "empty field");
        if (wc_parse_double(field[i], &v[j]))
            return AT(P, col[i], "expected a finite number, got '%.64s'", field[i]);
        if (c->sign == WC_TABLE_POSITIVE && !(v[j] > 0))
            return AT(P, col[i], "%s must be > 0, got '%.64s'", c->label, field[i]);
        if (c->sign == WC_TABLE_NONNEG && !(v[j] >= 0))
            return AT(P, col[i], "%s must be >= 0, got '%.64s'", c->label, field[i]);
        if (c->lo != c->hi && (v[j] < c->lo || v[j] > c->hi))
            return AT(P, col[i], "%s must be within %g..%g%s, got '%.64s'", c->label,
                      c->lo, c->hi, c->unit, field[i]);
    }
    if (sp->order == WC_TABLE_INCREASING && t->n > 0 &&
        !(v[0] > t->v[(t->n - 1) * t->ncol]))
        return AT(P, col[0], "%s must increase", sp->order_label);
    if (t->n >= WC_TABLE_MAX_ROWS)
        return AT(P, 1, "more than %d data rows", WC_TABLE_MAX_ROWS);
    if (t->n == P->cap) {
        size_t cap = P->cap ? 2 * P->cap : 64;
        double *nv = wc_realloc_n(t->v, cap, t->ncol, sizeof *nv);
        if (nv)
            t->v = nv;
        unsigned long *nl = wc_realloc_n(t->line, cap, 1, sizeof *nl);
        if (nl)
            t->line = nl;
        if (!nv || !nl)
            return wc_error(WC_EFAIL, "out of memory");
        P->cap = cap;
    }
    memcpy(t->v + t->n * t->ncol, v, t->ncol * sizeof *v);
    t->line[t->n++] = P->line;
    P->data_seen = 1;
    return WC_OK;
}

typedef struct {
    double x;
    size_t i;
} keyed_t;

static int cmp_keyed(const void *a, const void *b)
{
    double x = ((const keyed_t *) a)->x, y = ((const keyed_t *) b)->x;
    return (x > y) - (x < y);
}

/* The first column's values distinct: the later of two equal ones is
 * the error. */
static int check_distinct(const wc_table_spec_t *sp, const wc_table_t *t)
{
    keyed_t *k = wc_malloc_n(t->n, 1, sizeof *k);
    int status = WC_OK;
    if (!k)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t i = 0; i < t->n; i++) {
        k[i].x = t->v[i * t->ncol];
        k[i].i = i;
    }
    qsort(k, t->n, sizeof *k, cmp_keyed);
    for (size_t i = 1; i < t->n; i++)
        if (k[i].x == k[i - 1].x) {
            size_t a = k[i].i > k[i - 1].i ? k[i].i : k[i - 1].i;
            size_t b = k[i].i > k[i - 1].i ? k[i - 1].i : k[i].i;
            wc_pos_t pos = {t->file, t->line[a], 1};
            status = wc_error_at(WC_EINPUT, &pos, "duplicate %s %g%s (also on line %lu)",
                                 sp->col[0].label, k[i].x, sp->col[0].unit, t->line[b]);
            break;
        }
    free(k);
    return status;
}

int wc_table_parse(const char *name, const char *text, size_t len,
                   const wc_table_spec_t *spec, wc_table_t *t)
{
    return wc_table_parse_named(name, text, len, spec, NULL, t);
}

/* A WebPlotDigitizer "Export all" title: a non-numeric first field and an
   empty one ("Dataset 1,").  Returns 1 (skip it), 0 (not a title) or an
   error for several data sets. */
static int title(parser_t *P, char **field, size_t *col, int nf, int *status)
{
    int empty = 0, named = 0;
    for (int i = 0; i < nf && i < WC_TABLE_MAX_FIELDS; i++) {
        field[i][0] ? named++ : empty++;
        if ((i % 2 == 0) != (field[i][0] != '\0'))
            return 0; /* a title is "name,,name,": a header ending in ',' is not one */
    }
    if (!empty || !isalpha((unsigned char) field[0][0]))
        return 0;
    if (named > 1)
        *status = AT(P, col[0], "%d data sets ('%.64s', ...), as WebPlotDigitizer's "
                     "\"Export all\" writes them: export one data set per file", named,
                     field[0]);
    return 1;
}

int wc_table_parse_named(const char *name, const char *text, size_t len,
                         const wc_table_spec_t *spec, const char *const *names,
                         wc_table_t *t)
{
    parser_t P;
    char buf[WC_TABLE_MAX_LINE + 2];
    int status = WC_OK;
    size_t pos = 0;
    memset(t, 0, sizeof *t);
    memset(&P, 0, sizeof P);
    P.spec = spec;
    P.t = t;
    P.names = names;
    int titled = 0;
    if (!(t->file = strdup(name)))
        return wc_error(WC_EFAIL, "out of memory");
    if (memchr(text, '\0', len)) {
        wc_pos_t p = {t->file, 0, 0};
        return wc_error_at(WC_EINPUT, &p, "binary data (NUL byte) in file");
    }
    while (pos < len && !status) {
        const char *nl = memchr(text + pos, '\n', len - pos);
        size_t ll = nl ? (size_t) (nl - (text + pos)) : len - pos;
        P.line++;
        if (ll > WC_TABLE_MAX_LINE) {
            wc_pos_t p = {t->file, P.line, WC_TABLE_MAX_LINE + 1};
            return wc_error_at(WC_EINPUT, &p, "line longer than %d characters",
                               WC_TABLE_MAX_LINE);
        }
        memcpy(buf, text + pos, ll);
        buf[ll] = '\0';
        pos += ll + 1;
        char *s = trim(buf);
        if (P.line == 1 && (unsigned char) s[0] == 0xEF && (unsigned char) s[1] == 0xBB &&
            (unsigned char) s[2] == 0xBF)
            s = trim(s + 3); /* UTF-8 byte order mark, as some tools write */
        if (*s == '\0')
            continue;
        if (*s == '#') {
            status = comment(&P, s);
            continue;
        }
        P.mixed = strchr(s, ',') && (strchr(s, ';') || strchr(s, '\t'));
        char *field[WC_TABLE_MAX_FIELDS];
        size_t col[WC_TABLE_MAX_FIELDS];
        int trail;
        int nf = split(s, field, col, &trail);
        for (int i = 0; i < nf && i < WC_TABLE_MAX_FIELDS; i++)
            col[i] += (size_t) (s - buf);
        double dummy;
        int words = !t->header && !P.data_seen && wc_parse_double(field[0], &dummy) != 0 &&
                    isalpha((unsigned char) field[0][0]);
        if (words && !titled && (titled = 1, title(&P, field, col, nf, &status)))
            continue;
        titled = 1;
        if (trail && nf > 1 && nf <= WC_TABLE_MAX_FIELDS)
            nf--; /* a separator ending every line (some spreadsheets write one) */
        P.mixed = P.mixed && !words; /* a header's names may hold commas' neighbours */
        if (words)
            status = header(&P, field, col, nf);
        else
            status = row(&P, field, col, nf);
    }
    if (status)
        return status;
    wc_pos_t p = {t->file, 0, 0};
    if (t->n == 0)
        return wc_error_at(WC_EINPUT, &p, "no data rows%s", t->header ? " (header only)" : "");
    if (t->n < spec->min_rows)
        return wc_error_at(WC_EINPUT, &p, "%s needs at least %zu rows, got %zu", spec->what,
                           spec->min_rows, t->n);
    if (spec->order == WC_TABLE_DISTINCT)
        return check_distinct(spec, t);
    return WC_OK;
}

int wc_table_load(const char *path, const wc_table_spec_t *spec, wc_table_t *t)
{
    char *buf;
    size_t n;
    memset(t, 0, sizeof *t);
    int status = wc_file_read(path, WC_TABLE_MAX_BYTES, &buf, &n);
    if (status)
        return status;
    status = wc_table_parse(path, buf, n, spec, t);
    free(buf);
    return status;
}

void wc_table_clear(wc_table_t *t)
{
    if (!t)
        return;
    free(t->v);
    free(t->line);
    for (size_t k = 0; k < WC_TABLE_MAX_KEYS; k++)
        free(t->meta[k]);
    free(t->file);
    memset(t, 0, sizeof *t);
}
