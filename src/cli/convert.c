/* convert.c: a command's CSV output as a text table or as JSON (see
 * convert.h), so that every command writes every format from one writer. */
#include "convert.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

#define MAX_FIELDS 4096

typedef struct {
    char **field;
    size_t n;
} row_t;

/* Splits line (modified) into RFC 4180 fields into r (its array reused). */
static int split_csv(char *line, row_t *r, size_t *cap)
{
    char *p = line;
    r->n = 0;
    for (;;) {
        if (r->n == *cap) {
            size_t nc = *cap ? 2 * *cap : 16;
            char **nf = nc <= MAX_FIELDS ? realloc(r->field, nc * sizeof *nf) : NULL;
            if (!nf)
                return wc_error(WC_EFAIL, "out of memory (or a line of over %d fields)",
                                MAX_FIELDS);
            r->field = nf;
            *cap = nc;
        }
        char *out = p, *start = p;
        if (*p == '"') { /* quoted: "" is a quote */
            p++;
            while (*p && !(*p == '"' && p[1] != '"')) {
                if (*p == '"')
                    p++;
                *out++ = *p++;
            }
            if (*p == '"')
                p++;
        } else {
            while (*p && *p != ',')
                *out++ = *p++;
        }
        char end = *p;
        *out = '\0';
        r->field[r->n++] = start;
        if (end != ',')
            return WC_OK;
        p++;
    }
}

/* text is a number as JSON writes one ([-]digits[.digits][e[+-]digits]) */
static int json_number(const char *s)
{
    if (*s == '-')
        s++;
    if (!isdigit((unsigned char) *s))
        return 0;
    if (*s == '0' && isdigit((unsigned char) s[1]))
        return 0;
    while (isdigit((unsigned char) *s))
        s++;
    if (*s == '.') {
        if (!isdigit((unsigned char) *++s))
            return 0;
        while (isdigit((unsigned char) *s))
            s++;
    }
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-')
            s++;
        if (!isdigit((unsigned char) *s))
            return 0;
        while (isdigit((unsigned char) *s))
            s++;
    }
    return *s == '\0';
}

/* The length of the well-formed UTF-8 sequence at s (RFC 3629: no
   overlong forms, no surrogates, at most U+10FFFF), or 0. */
static size_t utf8_len(const unsigned char *s)
{
    if (s[0] < 0x80)
        return 1;
    size_t n = s[0] >= 0xC2 && s[0] <= 0xDF ? 2 : s[0] >= 0xE0 && s[0] <= 0xEF ? 3
               : s[0] >= 0xF0 && s[0] <= 0xF4 ? 4 : 0;
    for (size_t i = 1; i < n; i++)
        if ((s[i] & 0xC0) != 0x80)
            return 0;
    if ((n == 3 && s[0] == 0xE0 && s[1] < 0xA0) || (n == 3 && s[0] == 0xED && s[1] >= 0xA0) ||
        (n == 4 && s[0] == 0xF0 && s[1] < 0x90) || (n == 4 && s[0] == 0xF4 && s[1] >= 0x90))
        return 0;
    return n;
}

void wc_json_string(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (const unsigned char *p = (const unsigned char *) s; p && *p;) {
        unsigned char c = *p;
        size_t n = utf8_len(p);
        if (c == '"' || c == '\\')
            fprintf(fp, "\\%c", c);
        else if (c < 0x20 || c == 0x7F)
            fprintf(fp, "\\u%04x", c);
        else if (n == 0) /* not UTF-8 (a Latin-1 file name): the replacement character */
            fputs("\\ufffd", fp);
        else
            fwrite(p, 1, n, fp);
        p += n ? n : 1;
    }
    fputc('"', fp);
}

/* The end of the record that starts at line: its '\n' outside double
   quotes (a CSV cell may hold one), or NULL at the end of the text. */
static char *record_end(char *line)
{
    if (line[0] == '#')
        return strchr(line, '\n');
    int quoted = 0;
    for (char *p = line; *p; p++) {
        if (*p == '"')
            quoted = !quoted;
        else if (*p == '\n' && !quoted)
            return p;
    }
    return NULL;
}

/* A cell: a finite number as a number, an empty one null, else a string
   ("inf" too: JSON has no infinity). */
static void json_value(FILE *fp, const char *s)
{
    char *end;
    double v = strtod(s, &end);
    if (!*s)
        fputs("null", fp);
    else if (*end == '\0' && isfinite(v)) {
        char buf[32];
        fputs(json_number(s) ? s : wc_shortest(buf, v), fp);
    } else
        wc_json_string(fp, s);
}

/* The parts of one block: its comment lines, header and rows. */
typedef struct {
    char **comment;
    size_t ncomment;
    row_t head;
    row_t *rows;
    size_t nrows;
} block_t;

/* Comment line's text after '#' and its blanks into *text; returns the
   length of its key when it is "KEY: VALUE" (0: a note). */
static size_t comment_key(const char *line, const char **text)
{
    const char *c = line + 1;
    while (*c == ' ')
        c++;
    *text = c;
    size_t kl = strcspn(c, ": ");
    return c[kl] == ':' ? kl : 0;
}

static void write_json(FILE *fp, const block_t *b)
{
    size_t nmeta = 0, nnote = 0;
    const char *c;
    fputs("{\"meta\": {", fp);
    for (size_t i = 0; i < b->ncomment; i++) { /* "# key: value" */
        size_t kl = comment_key(b->comment[i], &c);
        if (!kl)
            continue;
        char key[128];
        snprintf(key, sizeof key, "%.*s", (int) (kl < 127 ? kl : 127), c);
        const char *v = c + kl + 1;
        while (*v == ' ')
            v++;
        fputs(nmeta++ ? ", " : "", fp);
        wc_json_string(fp, key);
        fputs(": ", fp);
        wc_json_string(fp, v);
    }
    fputs("}, \"notes\": [", fp);
    for (size_t i = 0; i < b->ncomment; i++) /* the other comments */
        if (!comment_key(b->comment[i], &c)) {
            fputs(nnote++ ? ", " : "", fp);
            wc_json_string(fp, c);
        }
    fputs("]", fp);
    const row_t *h = &b->head;
    int qv = h->n >= 2 && h->n <= 3 && strcmp(h->field[0], "quantity") == 0 &&
             strcmp(h->field[1], "value") == 0;
    if (qv) { /* a report: {quantity: value} */
        for (size_t col = 1; col < h->n; col++) {
            fprintf(fp, ", \"%s\": {", col == 1 ? "values" : h->field[col]);
            size_t k = 0;
            for (size_t r = 0; r < b->nrows; r++) {
                const row_t *row = &b->rows[r];
                if (row->n <= col || (col > 1 && !row->field[col][0]))
                    continue;
                fputs(k++ ? ", " : "", fp);
                wc_json_string(fp, row->field[0]);
                fputs(": ", fp);
                json_value(fp, row->field[col]);
            }
            fputs("}", fp);
        }
    } else {
        fputs(", \"columns\": [", fp);
        for (size_t j = 0; j < h->n; j++) {
            fputs(j ? ", " : "", fp);
            wc_json_string(fp, h->field[j]);
        }
        fputs("], \"rows\": [", fp);
        for (size_t r = 0; r < b->nrows; r++) {
            fputs(r ? ", {" : "{", fp);
            for (size_t j = 0; j < h->n && j < b->rows[r].n; j++) {
                fputs(j ? ", " : "", fp);
                wc_json_string(fp, h->field[j]);
                fputs(": ", fp);
                json_value(fp, b->rows[r].field[j]);
            }
            fputs("}", fp);
        }
        fputs("]", fp);
    }
    fputs("}\n", fp);
}

static void write_table(FILE *fp, const block_t *b)
{
    const row_t *h = &b->head;
    size_t *width = calloc(h->n ? h->n : 1, sizeof *width);
    for (size_t i = 0; i < b->ncomment; i++)
        fprintf(fp, "%s\n", b->comment[i]);
    for (size_t r = 0; width && r < b->nrows; r++)
        for (size_t j = 0; j < h->n && j < b->rows[r].n; j++) {
            char buf[32], *end;
            const char *s = b->rows[r].field[j];
            double v = strtod(s, &end);
            size_t len = *s && *end == '\0' ? strlen(wc_format_g(buf, v, 6)) : strlen(s);
            if (len > width[j])
                width[j] = len;
        }
    wc_csv_t w;
    wc_csv_begin_wide(&w, fp, WC_FORMAT_TABLE, h->n, (const char *const *) h->field, width);
    for (size_t r = 0; r < b->nrows; r++) {
        for (size_t j = 0; j < h->n; j++) {
            const char *s = j < b->rows[r].n ? b->rows[r].field[j] : "";
            char *end;
            double v = strtod(s, &end);
            if (*s && *end == '\0' && isfinite(v))
                wc_csv_num(&w, v);
            else
                wc_csv_str(&w, s);
        }
        wc_csv_end_row(&w);
    }
    free(width);
}

int wc_convert_csv(char *text, FILE *out, wc_format_t to)
{
    block_t b;
    size_t cap_rows = 0, cap_comment = 0, head_cap = 0;
    size_t *row_cap = NULL;
    int status = WC_OK, in_rows = 0;
    memset(&b, 0, sizeof b);
    char *line = text;
    for (int done = 0; !done && !status;) {
        char *nl = record_end(line);
        done = !nl;
        if (nl)
            *nl = '\0';
        size_t ll = strlen(line);
        if (ll && line[ll - 1] == '\r')
            line[--ll] = '\0';
        int blank = ll == 0, comment = line[0] == '#';
        /* a block ends at a blank or comment line after its rows, or at the end */
        if ((blank || comment) && in_rows) {
            (to == WC_FORMAT_JSON ? write_json : write_table)(out, &b);
            if (to == WC_FORMAT_TABLE && !done)
                fputc('\n', out);
            b.ncomment = b.nrows = 0;
            b.head.n = 0;
            in_rows = 0;
        }
        if (blank) {
        } else if (comment) {
            if (b.ncomment == cap_comment) {
                size_t nc = cap_comment ? 2 * cap_comment : 8;
                char **c = realloc(b.comment, nc * sizeof *c);
                if (!c) {
                    status = wc_error(WC_EFAIL, "out of memory");
                    break;
                }
                b.comment = c;
                cap_comment = nc;
            }
            b.comment[b.ncomment++] = line;
        } else if (!in_rows) {
            status = split_csv(line, &b.head, &head_cap);
            in_rows = 1;
        } else {
            if (b.nrows == cap_rows) {
                size_t nc = cap_rows ? 2 * cap_rows : 64;
                row_t *nr = realloc(b.rows, nc * sizeof *nr);
                size_t *ncap = realloc(row_cap, nc * sizeof *ncap);
                if (nr)
                    b.rows = nr;
                if (ncap)
                    row_cap = ncap;
                if (!nr || !ncap) {
                    status = wc_error(WC_EFAIL, "out of memory");
                    break;
                }
                memset(b.rows + cap_rows, 0, (nc - cap_rows) * sizeof *nr);
                memset(row_cap + cap_rows, 0, (nc - cap_rows) * sizeof *ncap);
                cap_rows = nc;
            }
            status = split_csv(line, &b.rows[b.nrows], &row_cap[b.nrows]);
            b.nrows++;
        }
        if (done && in_rows && !status) {
            (to == WC_FORMAT_JSON ? write_json : write_table)(out, &b);
            in_rows = 0;
        }
        line = nl ? nl + 1 : line;
    }
    /* comments after the last block (none are written as a table's or
       JSON's: a table keeps them) */
    if (!status && to == WC_FORMAT_TABLE)
        for (size_t i = 0; i < b.ncomment; i++)
            fprintf(out, "%s\n", b.comment[i]);
    for (size_t r = 0; r < cap_rows; r++)
        free(b.rows[r].field);
    free(b.rows);
    free(row_cap);
    free(b.head.field);
    free(b.comment);
    return status;
}
