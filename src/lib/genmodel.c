/* genmodel.c: synthetic models (genmodel.h).  Random numbers from
 * splitmix64 (Steele, Lea & Flood, OOPSLA 2014), so the models do not
 * depend on the C library's rand(). */
#include "genmodel.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "error.h"

static double uniform(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double) (z >> 11) * 0x1.0p-53;
}

static double loguniform(uint64_t *s, double lo, double hi)
{
    return lo * pow(hi / lo, uniform(s));
}

typedef struct {
    char *buf;
    size_t len, cap;
    int failed;
} text_t;

static void put(text_t *t, const char *fmt, ...)
{
    va_list ap;
    for (;;) {
        if (t->failed)
            return;
        va_start(ap, fmt);
        int k = vsnprintf(t->buf + t->len, t->cap - t->len, fmt, ap);
        va_end(ap);
        if (k >= 0 && (size_t) k < t->cap - t->len) {
            t->len += (size_t) k;
            return;
        }
        char *b = realloc(t->buf, 2 * t->cap + (size_t) (k > 0 ? k : 0) + 64);
        if (!b) {
            t->failed = 1;
            return;
        }
        t->buf = b;
        t->cap = 2 * t->cap + (size_t) (k > 0 ? k : 0) + 64;
    }
}

int wc_gen_model(wc_gen_kind_t kind, size_t n, unsigned long seed, double zeta0,
                 char **yaml)
{
    uint64_t s = seed;
    text_t t = {malloc(4096), 0, 4096, 0};
    double *m = wc_malloc_n(n, 1, sizeof *m);
    *yaml = NULL;
    if (n < 2 || n > 100000 || !(zeta0 > 0)) {
        free(t.buf);
        free(m);
        return wc_error(WC_EINPUT, "synthetic model: bad size or damping");
    }
    if (!t.buf || !m) {
        free(t.buf);
        free(m);
        return wc_error(WC_EFAIL, "out of memory");
    }
    static const char *const names[] = {"chain", "tree", "tree with loops"};
    put(&t, "description: synthetic %s of %zu masses, seed %lu, zeta %g\n",
        names[kind], n, seed, zeta0);
    put(&t, "masses:\n");
    for (size_t i = 0; i < n; i++) {
        m[i] = loguniform(&s, 1, 50);
        put(&t, "  - {name: m%zu, m: %.17g}\n", i, m[i]);
    }
    put(&t, "links:\n");
    size_t extra = kind == WC_GEN_LOOPS ? n / 10 : 0;
    for (size_t i = 0; i < n + extra; i++) {
        size_t a = i < n ? i : (size_t) (uniform(&s) * n) % n, b;
        int ground = i == 0;
        if (i == 0)
            b = 0;
        else if (i < n)
            b = kind == WC_GEN_CHAIN ? i - 1 : (size_t) (uniform(&s) * i) % i;
        else {
            b = (size_t) (uniform(&s) * n) % n;
            if (b == a)
                b = (a + 1) % n;
        }
        double k = loguniform(&s, 1e3, 1e5);
        double zeta = loguniform(&s, zeta0, 10 * zeta0);
        double c = 2 * zeta * sqrt(k * m[a]);
        if (ground)
            put(&t, "  - {name: l%zu, between: [m0, ground], k: %.17g, c: %.17g}\n",
                i, k, c);
        else
            put(&t, "  - {name: l%zu, between: [m%zu, m%zu], k: %.17g, c: %.17g}\n",
                i, a, b, k, c);
    }
    put(&t, "observables:\n  top: {num: m%zu, den: m0}\n", n - 1);
    free(m);
    if (t.failed) {
        free(t.buf);
        return wc_error(WC_EFAIL, "out of memory");
    }
    *yaml = t.buf;
    return WC_OK;
}
