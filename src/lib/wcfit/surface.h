/* surface.h: a surface driven over (a kerb, slats, a threshold, a measured
 * profile) as a height over distance, and the path of a wheel's centre
 * over it.
 *
 * A surface is piecewise linear through its vertices (x_i, h_i), x in
 * metres along the path (non-decreasing; two vertices at one x make a
 * vertical face), h in metres (up positive), level at h_0 before its first
 * vertex and at h_last after its last.  A wheel of radius R > 0 (a rigid
 * rim) cannot follow a face or a gap: its centre is at
 *   c(x) = max over u in [x - R, x + R] of h(u) + sqrt(R^2 - (x - u)^2),
 * and wc_surface_wheel gives c(x) - R (the height a point follower would
 * see; over a gap of width w < 2R the wheel dips R - sqrt(R^2 - w^2 / 4)).
 * R = 0 is a point follower: h itself (right-continuous at a face).
 *
 * Threads: a surface is only read once made. */
#ifndef WC_SURFACE_H
#define WC_SURFACE_H

#include <stddef.h>

#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WC_SURFACE_MAX_HEIGHT 1.0     /* m: |h| at most (a kerb is < 0.3 m) */
#define WC_SURFACE_MAX_POINTS 10000000 /* vertices at most */
#define WC_SURFACE_MAX_RADIUS 1.0     /* m: a wheel's radius at most */

/* The Access Board's engineered runways (U.S. Access Board / HERL 2014):
 * 16 ft of 3/4 in poplar slats; the gaps' depth is taken as the slats'
 * thickness. */
#define WC_SLATS_LENGTH 4.8768 /* m: 16 ft */
#define WC_SLATS_DEPTH 0.01905 /* m: 3/4 in */

typedef struct wc_surface wc_surface_t;

/* A surface through n >= 1 vertices x[i], h[i] (copied): x non-decreasing
 * (at most two vertices at one x), every value finite, |h| at most
 * WC_SURFACE_MAX_HEIGHT.  Returns WC_OK, WC_EINPUT or WC_EFAIL; *out is
 * NULL on failure. */
int wc_surface_alloc(const double *x, const double *h, size_t n, wc_surface_t **out);

/* The surfaces a SPEC names (all lengths in m, features from x = 0):
 *   kerb:HEIGHT                a step at 0 (HEIGHT < 0: a descent, > 0: an
 *                              ascent);
 *   threshold:HEIGHT:WIDTH     a raised strip over [0, WIDTH];
 *   slats:GAP:PITCH[:LENGTH[:DEPTH]]  a runway of LENGTH (default 16 ft) from
 *                              0 with a gap of GAP (DEPTH deep, default 3/4
 *                              in) every PITCH, the first at PITCH - GAP;
 *   drum:CIRCUMFERENCE:SLAT_WIDTH[:TURNS[:HEIGHT]]  a drum's surface unrolled:
 *                              two slats of HEIGHT (default 12.7 mm) and
 *                              SLAT_WIDTH per turn, half a turn apart, for
 *                              TURNS turns (default 10);
 *   file:CSV                   a measured profile, columns x_m,height_m.
 * Returns WC_OK, WC_EINPUT (a message naming the part at fault) or
 * WC_EFAIL; *out is NULL on failure. */
int wc_surface_parse(const char *spec, wc_surface_t **out);

/* The profile in the CSV file path (x_m,height_m; '#' comments). */
int wc_surface_load(const char *path, wc_surface_t **out);

/* Frees a surface; NULL: no-op. */
void wc_surface_free(wc_surface_t *s);

/* Height h(x), m (right-continuous at a face). */
double wc_surface_height(const wc_surface_t *s, double x);

/* The path of a wheel of radius r (m, 0 <= r <= WC_SURFACE_MAX_RADIUS) at
 * x: its centre's height less r, m (r = 0: h(x)). */
double wc_surface_wheel(const wc_surface_t *s, double r, double x);

/* That path's slope d/dx at x (its right derivative where it has a
 * corner; a face, vertical, is left to its value's jump), and (height not
 * NULL) its value, wc_surface_wheel's, from the same evaluation. */
double wc_surface_wheel_slope(const wc_surface_t *s, double r, double x, double *height);

/* The first and last vertex's x, m: the surface is level outside. */
void wc_surface_extent(const wc_surface_t *s, double *x0, double *x1);

/* The vertices: n, and x[i], h[i] (read only, valid while s is). */
size_t wc_surface_points(const wc_surface_t *s, const double **x, const double **h);

#ifdef __cplusplus
}
#endif

#endif
