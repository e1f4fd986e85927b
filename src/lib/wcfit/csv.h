/* csv.h: row writer for CSV and aligned text tables.
 *
 * CSV numbers use %.12g (12 significant digits); tables use %.6g in columns
 * at least as wide as their headers.  Strings in CSV are quoted when they
 * contain a comma, quote or newline.
 *
 * Threads: a wc_csv_t is one thread's; wc_format_g and the parsers are
 * pure. */
#ifndef WC_CSV_H
#define WC_CSV_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { WC_FORMAT_CSV, WC_FORMAT_TABLE, WC_FORMAT_JSON } wc_format_t;

typedef struct {
    FILE *fp;
    wc_format_t format;
    size_t ncol;
    size_t col;       /* next column in the current row */
    int width[64];    /* table column widths (first 64 columns) */
    const char *const *headers; /* column names (borrowed) */
    size_t row;       /* rows written after the header */
    int nonfinite;    /* a NaN or infinity was written ... */
    size_t bad_row, bad_col; /* ... first at this row and column */
} wc_csv_t;

/* Parses "csv", "table" or "json". Returns 0, or -1 if name is none of
 * them. (The row writer itself writes CSV and tables only.) */
int wc_format_parse(const char *name, wc_format_t *format);

/* Starts a table on fp with ncol columns and writes the header row. */
void wc_csv_begin(wc_csv_t *w, FILE *fp, wc_format_t format, size_t ncol,
                  const char *const *headers);

/* As wc_csv_begin, with table columns at least min_width[i] characters
 * wide (for the longest value to come; NULL: the headers' widths). */
void wc_csv_begin_wide(wc_csv_t *w, FILE *fp, wc_format_t format, size_t ncol,
                       const char *const *headers, const size_t *min_width);

/* Writes one cell of the current row. */
void wc_csv_num(wc_csv_t *w, double v);

/* The shortest decimal that reads back as v exactly ("6.94", not
 * "6.9400000000000004"; at most 17 digits; a whole number in plain digits
 * when that is no longer: "60", "53640", "1e+06"), written into buf;
 * returns buf. */
const char *wc_shortest(char buf[32], double v);

/* snprintf(buf, 32, "%.*g", prec, v), the same characters, several times
 * faster (prec 1..17): the digits from one long double product where it is
 * certain of their rounding, else from snprintf.  Returns buf. */
const char *wc_format_g(char buf[32], double v, int prec);

/* wc_shortest(v) in a buffer of the enclosing block (a compound literal),
 * for a message's arguments: "got %s", WC_G(v). */
#define WC_G(v) wc_shortest((char[32]){0}, (v))
void wc_csv_int(wc_csv_t *w, long v);
void wc_csv_str(wc_csv_t *w, const char *s);

/* Ends the current row. */
void wc_csv_end_row(wc_csv_t *w);

/* WC_OK, or WC_EFAIL ("non-finite result: COLUMN is nan in row N") when a
 * NaN or an infinity went through wc_csv_num: every command checks the
 * numbers it prints (an intended infinity is written with wc_csv_str). */
int wc_csv_status(const wc_csv_t *w);

/* s as one CSV field (RFC 4180: in double quotes, a quote doubled, when it
 * holds a comma, quote, CR or LF), to fp. */
void wc_csv_field(FILE *fp, const char *s);

/* s in a '#' comment line: a CR, LF or other control character written as
 * \xHH, so that the comment stays one line (a file name may hold them). */
void wc_comment_text(FILE *fp, const char *s);

#ifdef __cplusplus
}
#endif

#endif
