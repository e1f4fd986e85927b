/* error.h: wcfit status codes and the last error message.
 *
 * Every library function returns an int status.  A failing function records
 * a message with wc_error() (or wc_error_at() when an input position is
 * known) and returns the status, which the caller propagates unchanged.  The
 * message is kept per thread, so worker threads do not clobber each other.
 * Status values are the process exit codes of the wcfit command.
 *
 * Lifecycles: what wc_X_alloc makes, wc_X_free frees (NULL is a no-op); a
 * struct the caller owns (on its stack: a grid, a result) is emptied by
 * wc_X_clear, which frees what it holds and leaves it zeroed (NULL and a
 * zeroed struct are no-ops).
 *
 * Threads: wc_init once, before any thread starts; the messages are each
 * thread's own; the rest is pure. */
#ifndef WC_ERROR_H
#define WC_ERROR_H

#include <stddef.h>

#include <stdarg.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
    WC_OK = 0,      /* success */
    WC_EFAIL = 1,   /* numerical failure, out of memory, I/O error */
    WC_EINPUT = 2   /* bad usage or bad input file */
};

/* A position in an input file: 1-based line and column; file is borrowed. */
typedef struct {
    const char *file;   /* file name as given by the user (not owned) */
    unsigned long line; /* 1-based line, 0 if unknown */
    unsigned long col;  /* 1-based column, 0 if unknown */
} wc_pos_t;

/* Call once before any other wc_ function: turns off GSL's default error
 * handler (which aborts the process), since every GSL status is checked
 * and returned as a wc_ status instead.  A host that installs its own GSL
 * handler afterwards gets its calls too.  Returns WC_OK. */
int wc_init(void);

/* The library's version, "MAJOR.MINOR.PATCH" (the package's: `wcfit
 * --version` says the same).  Static; any thread. */
const char *wc_version(void);

/* Records "fmt ..." as the current message and returns status. */
int wc_error(int status, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Records "FILE:LINE:COL: fmt ..." (or "FILE: ..." when pos->line is 0) and
 * returns status. */
int wc_error_at(int status, const wc_pos_t *pos, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Prefixes the current message with "prefix: " (for context such as
 * "--set cushion.k=x"). Returns status. */
int wc_error_prefix(int status, const char *prefix);

/* The current thread's last message ("" if none); valid until the next
 * wc_error* call on this thread. */
const char *wc_error_message(void);

/* Clears the current thread's message. */
void wc_error_clear(void);

/* Arrays of count1 x count2 elements of size bytes: malloc, calloc
 * (zeroed) and realloc with every product checked.  NULL when a product
 * overflows size_t or memory is short (the caller's "out of memory"); a
 * count of 0 still allocates (one element), so NULL always means failure.
 * realloc leaves p untouched on failure. */
void *wc_malloc_n(size_t count1, size_t count2, size_t size);
void *wc_calloc_n(size_t count1, size_t count2, size_t size);
void *wc_realloc_n(void *p, size_t count1, size_t count2, size_t size);

/* a * b into *out; 1 when the product overflows size_t (*out is then
 * SIZE_MAX), else 0. */
int wc_size_mul(size_t a, size_t b, size_t *out);

/* The seeds of wcfit's generators (Mersenne Twister, whose seeds are 32
 * bits and whose seed 0 is its default 4357): 1 to WC_SEED_MAX, so that
 * distinct seeds give distinct streams. */
#define WC_SEED_MAX 4294967295UL

/* WC_OK when seed is 1 .. WC_SEED_MAX, else WC_EINPUT saying so. */
int wc_seed_check(unsigned long seed);

/* A count (a seed, replicates, points) that a binding has as a double: v
 * must be a whole number from lo to hi; into *out.  Returns WC_OK or
 * WC_EINPUT ("WHAT must be a whole number from LO to HI, got V"), so that
 * -1 or NaN is refused as such, not wrapped into a huge size. */
int wc_count_check(double v, double lo, double hi, const char *what, size_t *out);

/* "; did you mean A, B or C?" into out (len bytes): the (at most three)
 * of cand[n] nearest to word, nearest first, within max(2, a third of its
 * length) edits (Damerau's distance: insertions, deletions, substitutions,
 * swaps of neighbours); "" when none is that near. */
void wc_did_you_mean(const char *word, const char *const *cand, size_t n, char *out,
                     size_t len);

#ifdef __cplusplus
}
#endif

#endif
