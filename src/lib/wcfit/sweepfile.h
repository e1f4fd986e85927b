/* sweepfile.h: the file format of sweep outputs and shards, and its checks.
 *
 * A sweep file starts with identity comment lines, then its shard line,
 * the CSV header and the rows:
 *   # wcfit sweep
 *   # version: 0.1.0
 *   # model: sha256:<64 hex digits of the resolved model, after includes
 *   #        and --set, as wc_model_write writes it>
 *   # axes: PATH=LO:HI[:N][:log] ...
 *   # nominal: PATH=VALUE ...   (the model's value of each axis)
 *   # design: grid | lhs N seed S | random N seed S | sobol N seed S |
 *   #         morris N seed S
 *   # grid: FMIN:FMAX:DF Hz
 *   # series: NAME ...
 *   # method: fast | direct
 *   # peak: refined | grid
 *   # ride: INPUT ...; columns: seat_percent M_wrms_ms2 ...   (a sweep with
 *   #        ride columns only: their input and names, after f1_hz)
 *   # points: P
 *   # shard: I/N (M points)
 *   point,...
 * Every line before "# shard:" is the identity: two files belong to the
 * same sweep exactly when their identities are equal.  Shard I/N holds the
 * points p = I + kN < P in order; a file is complete when it has all M of
 * them, each whole.
 *
 * Threads: a wc_sweepfile_t is one thread's; reading one reads only
 * its file. */
#ifndef WC_SWEEPFILE_H
#define WC_SWEEPFILE_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    const char *name;        /* file name (borrowed) */
    char *identity;          /* identity lines, each ending in '\n' (owned) */
    unsigned long shard_i, shard_n;
    unsigned long long points; /* P: points of the whole sweep */
    unsigned long long mine;   /* M: points of this shard */
    char *header;            /* CSV header line, owned */
    char **rows;             /* nrows whole rows (owned, without '\n') */
    size_t nrows;
    int complete;            /* all M rows present and whole */
    char why[256];           /* when not complete: what is missing */
} wc_sweepfile_t;

/* Points of shard i of n in a sweep of p points. */
unsigned long long wc_sweepfile_count(unsigned long long p, unsigned long i,
                                      unsigned long n);

/* Parses the sweep file text (len bytes) called name into f.  A file whose
 * rows stop early or whose last row is cut short parses with complete = 0;
 * anything else malformed is WC_EINPUT ("NAME:LINE: ...").  Free with
 * wc_sweepfile_clear. */
int wc_sweepfile_parse(const char *name, const char *text, size_t len,
                       wc_sweepfile_t *f);

void wc_sweepfile_clear(wc_sweepfile_t *f);

/* Compares identities a (of file fa) and b (of fb).  Returns WC_OK when
 * equal, else WC_EINPUT with a message naming the first line that
 * differs. */
int wc_sweepfile_same(const char *fa, const char *a, const char *fb,
                      const char *b);

/* Writes the shard line. */
void wc_sweepfile_write_shard(FILE *fp, unsigned long i, unsigned long n,
                              unsigned long long points);

#ifdef __cplusplus
}
#endif

#endif
