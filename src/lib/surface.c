/* surface.c: surfaces as heights over distance and the envelope a wheel's
 * centre follows over them (see surface.h).
 *
 * The envelope of a rigid rim of radius R over a piecewise-linear h is the
 * largest, over the pieces within [x - R, x + R], of the piece's own
 * h(u) + sqrt(R^2 - (x - u)^2): concave in u on a piece, it is largest at
 * the point where the circle touches the piece's line, u* = x + s R /
 * sqrt(1 + s^2) for slope s (there h(u*) + R / sqrt(1 + s^2)), or else at
 * the piece's nearer end. */
#include "surface.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "table.h"

struct wc_surface {
    size_t n;
    double *x, *h; /* n vertices, m */
};

static const wc_table_column_t profile_cols[] = {
    {"x_m", "x|distance_m", "distance", " m", WC_TABLE_FINITE, 0, 0},
    {"height_m", "height|h_m", "height", " m", WC_TABLE_FINITE, -WC_SURFACE_MAX_HEIGHT,
     WC_SURFACE_MAX_HEIGHT},
};
static const char *const profile_keys[] = {"source", NULL};
static const wc_table_spec_t profile_spec = {
    profile_cols, 2, 2, profile_keys, NULL, NULL, WC_TABLE_INCREASING, "distances", 2,
    "a surface profile"};

void wc_surface_free(wc_surface_t *s)
{
    if (!s)
        return;
    free(s->x);
    free(s->h);
    free(s);
}

int wc_surface_alloc(const double *x, const double *h, size_t n, wc_surface_t **out)
{
    *out = NULL;
    if (n < 1 || n > WC_SURFACE_MAX_POINTS)
        return wc_error(WC_EINPUT, "a surface needs 1 to %d vertices, got %zu",
                        WC_SURFACE_MAX_POINTS, n);
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(h[i]))
            return wc_error(WC_EINPUT, "surface vertex %zu is not finite", i + 1);
        if (fabs(h[i]) > WC_SURFACE_MAX_HEIGHT)
            return wc_error(WC_EINPUT, "surface vertex %zu: the height %g m is beyond %g m",
                            i + 1, h[i], WC_SURFACE_MAX_HEIGHT);
        if (i && x[i] < x[i - 1])
            return wc_error(WC_EINPUT, "surface vertex %zu: x %g m is before the one before "
                            "it (%g m)", i + 1, x[i], x[i - 1]);
        if (i > 1 && x[i] == x[i - 2])
            return wc_error(WC_EINPUT, "surface vertex %zu: three vertices at x = %g m",
                            i + 1, x[i]);
    }
    wc_surface_t *s = calloc(1, sizeof *s);
    if (!s)
        return wc_error(WC_EFAIL, "out of memory");
    s->x = wc_malloc_n(n, 1, sizeof *s->x);
    s->h = wc_malloc_n(n, 1, sizeof *s->h);
    if (!s->x || !s->h) {
        wc_surface_free(s);
        return wc_error(WC_EFAIL, "out of memory");
    }
    memcpy(s->x, x, n * sizeof *x);
    memcpy(s->h, h, n * sizeof *h);
    s->n = n;
    *out = s;
    return WC_OK;
}

int wc_surface_load(const char *path, wc_surface_t **out)
{
    wc_table_t t;
    *out = NULL;
    int status = wc_table_load(path, &profile_spec, &t);
    double *x = NULL, *h = NULL;
    if (!status) {
        x = wc_malloc_n(t.n, 1, sizeof *x);
        h = wc_malloc_n(t.n, 1, sizeof *h);
        if (!x || !h)
            status = wc_error(WC_EFAIL, "out of memory");
        for (size_t i = 0; !status && i < t.n; i++) {
            x[i] = wc_table_get(&t, i, 0);
            h[i] = wc_table_get(&t, i, 1);
        }
        if (!status)
            status = wc_surface_alloc(x, h, t.n, out);
    }
    free(x);
    free(h);
    wc_table_clear(&t);
    return status;
}

/* Vertices being built: at most cap. */
typedef struct {
    double *x, *h;
    size_t n, cap;
} verts_t;

static void put(verts_t *v, double x, double h)
{
    if (v->n < v->cap) {
        v->x[v->n] = x;
        v->h[v->n] = h;
    }
    v->n++;
}

/* A rectangular feature of height d (from level 0) over [x0, x1]. */
static void rect(verts_t *v, double x0, double x1, double d)
{
    put(v, x0, 0);
    put(v, x0, d);
    put(v, x1, d);
    put(v, x1, 0);
}

/* SPEC's numbers after the kind: at least nmin, at most nmax. */
static int numbers(const char *spec, const char *args, size_t nmin, size_t nmax,
                   const char *usage, double *v, size_t *nv)
{
    *nv = 0;
    const char *p = args;
    while (*p) {
        if (*p != ':')
            break;
        p++;
        char *end;
        errno = 0;
        double d = strtod(p, &end);
        if (end == p || errno || !isfinite(d) || (*end && *end != ':'))
            return wc_error(WC_EINPUT, "surface '%.64s': '%.32s' is not a number (expected %s)",
                            spec, p, usage);
        if (*nv == nmax)
            return wc_error(WC_EINPUT, "surface '%.64s': too many numbers (expected %s)", spec,
                            usage);
        v[(*nv)++] = d;
        p = end;
    }
    if (*p || *nv < nmin)
        return wc_error(WC_EINPUT, "surface '%.64s': expected %s", spec, usage);
    return WC_OK;
}

static int check_len(const char *spec, const char *what, double v, double lo, double hi)
{
    if (!(v > lo && v <= hi))
        return wc_error(WC_EINPUT, "surface '%.64s': the %s must be within (%g, %g] m, got %g",
                        spec, what, lo, hi, v);
    return WC_OK;
}

int wc_surface_parse(const char *spec, wc_surface_t **out)
{
    static const struct {
        const char *kind, *usage;
        size_t nmin, nmax;
    } kinds[] = {
        {"kerb", "kerb:HEIGHT_M", 1, 1},
        {"threshold", "threshold:HEIGHT_M:WIDTH_M", 2, 2},
        {"slats", "slats:GAP_M:PITCH_M[:LENGTH_M[:DEPTH_M]]", 2, 4},
        {"drum", "drum:CIRCUMFERENCE_M:SLAT_WIDTH_M[:TURNS[:HEIGHT_M]]", 2, 4},
    };
    *out = NULL;
    if (strncmp(spec, "file:", 5) == 0) {
        if (!spec[5])
            return wc_error(WC_EINPUT, "surface 'file:': expected file:CSV (x_m,height_m)");
        return wc_surface_load(spec + 5, out);
    }
    size_t k = 0, nk = sizeof kinds / sizeof *kinds, len = strcspn(spec, ":");
    while (k < nk && !(strlen(kinds[k].kind) == len && strncmp(spec, kinds[k].kind, len) == 0))
        k++;
    if (k == nk)
        return wc_error(WC_EINPUT, "unknown surface '%.64s' (expected kerb:, threshold:, "
                        "slats:, drum: or file:)", spec);
    double v[4];
    size_t nv;
    int status = numbers(spec, spec + len, kinds[k].nmin, kinds[k].nmax, kinds[k].usage, v,
                         &nv);
    if (status)
        return status;
    verts_t vs = {NULL, NULL, 0, 0};
    for (int pass = 0; pass < 2; pass++) { /* count, then fill */
        if (pass) {
            if (vs.n > WC_SURFACE_MAX_POINTS)
                return wc_error(WC_EINPUT, "surface '%.64s' has %zu vertices (at most %d)",
                                spec, vs.n, WC_SURFACE_MAX_POINTS);
            vs.cap = vs.n;
            vs.x = wc_malloc_n(vs.cap, 1, sizeof *vs.x);
            vs.h = wc_malloc_n(vs.cap, 1, sizeof *vs.h);
            if (!vs.x || !vs.h) {
                free(vs.x);
                free(vs.h);
                return wc_error(WC_EFAIL, "out of memory");
            }
        }
        vs.n = 0;
        switch (k) {
        case 0: /* kerb */
            if (!(fabs(v[0]) <= WC_SURFACE_MAX_HEIGHT) || v[0] == 0)
                return wc_error(WC_EINPUT, "surface '%.64s': the kerb's height must be "
                                "nonzero, within %g m", spec, WC_SURFACE_MAX_HEIGHT);
            put(&vs, 0, 0);
            put(&vs, 0, v[0]);
            break;
        case 1: /* threshold */
            if (!(fabs(v[0]) <= WC_SURFACE_MAX_HEIGHT) || v[0] == 0 ||
                (status = check_len(spec, "width", v[1], 0, 100)))
                return status ? status
                              : wc_error(WC_EINPUT, "surface '%.64s': the threshold's height "
                                         "must be nonzero, within %g m", spec,
                                         WC_SURFACE_MAX_HEIGHT);
            rect(&vs, 0, v[1], v[0]);
            break;
        case 2: { /* slats */
            double gap = v[0], pitch = v[1], length = nv > 2 ? v[2] : WC_SLATS_LENGTH;
            double depth = nv > 3 ? v[3] : WC_SLATS_DEPTH;
            if ((status = check_len(spec, "pitch", pitch, 0, 100)) ||
                (status = check_len(spec, "length", length, 0, 1e4)) ||
                (status = check_len(spec, "depth", depth, 0, WC_SURFACE_MAX_HEIGHT)))
                return status;
            if (!(gap >= 0 && gap < pitch))
                return wc_error(WC_EINPUT, "surface '%.64s': the gap must be within [0, pitch), "
                                "got %g m for a pitch of %g m", spec, gap, pitch);
            if (length / pitch > WC_SURFACE_MAX_POINTS / 4)
                return wc_error(WC_EINPUT, "surface '%.64s': too many gaps", spec);
            put(&vs, 0, 0);
            for (size_t i = 1; gap > 0 && (double) i * pitch <= length + 1e-12; i++)
                rect(&vs, (double) i * pitch - gap, (double) i * pitch, -depth);
            /* the runway's end, unless a gap ends it */
            if (!(gap > 0 && fabs(floor(length / pitch + 1e-12) * pitch - length) < 1e-12))
                put(&vs, length, 0);
            break;
        }
        default: { /* drum */
            double circ = v[0], w = v[1], turns = nv > 2 ? v[2] : 10;
            double height = nv > 3 ? v[3] : 0.0127;
            if ((status = check_len(spec, "circumference", circ, 0, 100)) ||
                (status = check_len(spec, "slat width", w, 0, circ / 2)) ||
                (status = check_len(spec, "slat height", height, 0, WC_SURFACE_MAX_HEIGHT)))
                return status;
            if (!(turns >= 1 && turns <= 1e5 && turns == floor(turns)))
                return wc_error(WC_EINPUT, "surface '%.64s': the turns must be a whole number "
                                "from 1 to 100000, got %g", spec, turns);
            for (size_t i = 0; i < 2 * (size_t) turns; i++) {
                double x0 = (double) i * circ / 2 + circ / 4 - w / 2;
                rect(&vs, x0, x0 + w, height);
            }
            break;
        }
        }
    }
    status = wc_surface_alloc(vs.x, vs.h, vs.n, out);
    free(vs.x);
    free(vs.h);
    return status;
}

/* The last vertex index i with x[i] <= x, or (size_t) -1 before the first. */
static size_t upto(const wc_surface_t *s, double x)
{
    if (x < s->x[0])
        return (size_t) -1;
    size_t lo = 0, hi = s->n; /* x[lo] <= x < x[hi] (x[n] = inf) */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (s->x[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

double wc_surface_height(const wc_surface_t *s, double x)
{
    size_t i = upto(s, x);
    if (i == (size_t) -1)
        return s->h[0];
    if (i + 1 >= s->n)
        return s->h[s->n - 1];
    double dx = s->x[i + 1] - s->x[i];
    return dx > 0 ? s->h[i] + (s->h[i + 1] - s->h[i]) * (x - s->x[i]) / dx : s->h[i + 1];
}

/* The largest h(u) + sqrt(R^2 - (x - u)^2) over u in [u0, u1] (within
 * [x - R, x + R]) on the line through (u0, h0) of slope sl, and its
 * derivative in x into *d (the line's slope where the circle touches it
 * inside, the circle's about an end). */
static double piece_top(double x, double r, double u0, double u1, double h0, double sl,
                        double *dv)
{
    double us = x + sl * r / sqrt(1 + sl * sl);
    double u = us < u0 ? u0 : us > u1 ? u1 : us;
    double d = x - u, q = r * r - d * d, sq = sqrt(q > 0 ? q : 0);
    *dv = u == us ? sl : sq > 1e-9 * r ? -d / sq : d > 0 ? -1e9 : 1e9;
    return h0 + sl * (u - u0) + sq;
}

/* The envelope less r at x, and its right derivative into *dv. */
static double wheel(const wc_surface_t *s, double r, double x, double *dv)
{
    double lo = x - r, hi = x + r, best = -INFINITY, v, d;
    size_t i = upto(s, lo);
    *dv = 0;
    if (i == (size_t) -1) { /* the level before the first vertex */
        best = piece_top(x, r, lo, s->x[0] < hi ? s->x[0] : hi, s->h[0], 0, dv);
        i = 0;
    }
    for (; i < s->n && s->x[i] <= hi; i++) {
        double u0 = s->x[i] > lo ? s->x[i] : lo;
        if (i + 1 < s->n) {
            double dx = s->x[i + 1] - s->x[i];
            if (!(dx > 0))
                continue; /* a face: its top is the next piece's start */
            double sl = (s->h[i + 1] - s->h[i]) / dx;
            double u1 = s->x[i + 1] < hi ? s->x[i + 1] : hi;
            v = piece_top(x, r, u0, u1, s->h[i] + sl * (u0 - s->x[i]), sl, &d);
        } else {
            v = piece_top(x, r, u0, hi, s->h[i], 0, &d); /* the level after */
        }
        /* where two pieces hold the rim, the one it rolls onto */
        if (v > best + 1e-15 * r || (v >= best - 1e-15 * r && d > *dv)) {
            if (v > best)
                best = v;
            *dv = d;
        }
    }
    return best - r;
}

double wc_surface_wheel(const wc_surface_t *s, double r, double x)
{
    double d;
    return r > 0 ? wheel(s, r, x, &d) : wc_surface_height(s, x);
}

double wc_surface_wheel_slope(const wc_surface_t *s, double r, double x, double *height)
{
    double d;
    if (r > 0) {
        double v = wheel(s, r, x, &d);
        if (height)
            *height = v;
        return d;
    }
    if (height)
        *height = wc_surface_height(s, x);
    size_t i = upto(s, x);
    while (i != (size_t) -1 && i + 1 < s->n && !(s->x[i + 1] > s->x[i]))
        i++; /* past a face at x */
    if (i == (size_t) -1 || i + 1 >= s->n)
        return 0;
    return (s->h[i + 1] - s->h[i]) / (s->x[i + 1] - s->x[i]);
}

void wc_surface_extent(const wc_surface_t *s, double *x0, double *x1)
{
    *x0 = s->x[0];
    *x1 = s->x[s->n - 1];
}

size_t wc_surface_points(const wc_surface_t *s, const double **x, const double **h)
{
    *x = s->x;
    *h = s->h;
    return s->n;
}
