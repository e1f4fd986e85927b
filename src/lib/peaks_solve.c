/* peaks_solve.c: the refinements' solves for peaks.c: Y and its first
 * three frequency derivatives at one frequency (one factorisation of
 * Z(omega), four solves), for one system (wci_peaks_solve_at, through
 * impedance.h) or for four systems of one structure at once, one per SIMD
 * lane (wci_peaks_batch_solve: structure of arrays, GCC's and clang's
 * vector extensions).  Every lane does the scalar code's operations in its
 * order, with no contraction into FMA (C11's default -ffp-contract=off),
 * so each lane's numbers are the scalar solve's to the bit; impedance.c's
 * tests of the pivots and the growth are made per lane, and a lane that
 * fails them is left to the scalar (dense) path.  The factorisation:
 * Tinney & Walker, Proc. IEEE 55(11), 1967; its acceptance: Higham,
 * Accuracy and Stability of Numerical Algorithms, 2nd ed., 2002, sec. 9.3
 * (see impedance.c). */
#include "peaks_internal.h"

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "impedance.h"
#include "simd_internal.h"

/* ---- one system --------------------------------------------------------- */

/* out = C v (n complex, interleaved; v's stride vs): over the elimination
 * pattern (which holds every link) when sys has one, else dense. */
static void c_apply(const wc_system_t *sys, const double *v, size_t vs,
                    double *out)
{
    size_t n = sys->n, ct = sys->C->tda;
    const double *C = sys->C->data;
    const wc_elim_t *e = sys->elim;
    if (!e) {
        for (size_t i = 0; i < n; i++) {
            double ar = 0, ai = 0;
            for (size_t j = 0; j < n; j++) {
                ar += C[i * ct + j] * v[j * vs];
                ai += C[i * ct + j] * v[j * vs + 1];
            }
            out[2 * i] = ar;
            out[2 * i + 1] = ai;
        }
        return;
    }
    for (size_t i = 0; i < n; i++) {
        out[2 * i] = C[i * ct + i] * v[i * vs];
        out[2 * i + 1] = C[i * ct + i] * v[i * vs + 1];
    }
    for (size_t k = 0; k < n; k++) {
        size_t pk = e->perm[k];
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
            size_t pr = e->perm[e->rowind[t]];
            double c = C[pr * ct + pk];
            out[2 * pr] += c * v[pk * vs];
            out[2 * pr + 1] += c * v[pk * vs + 1];
            out[2 * pk] += c * v[pr * vs];
            out[2 * pk + 1] += c * v[pr * vs + 1];
        }
    }
}

/* The springpots' part of the right-hand side of derivative d (1..3):
 * with z = c (i w)^alpha, z^(n) = z alpha (alpha-1)..(alpha-n+1) / w^n, and
 * u_n = b^T Y^(n) (u_0 less the unit ground input for a springpot to
 * ground), rhs -= (z' u0) b, (2 z' u1 + z'' u0) b, (3 z' u2 + 3 z'' u1 +
 * z''' u0) b for d = 1, 2, 3. */
static void pot_rhs(const wc_peaks_workspace_t *w, const wc_system_t *sys, double omega,
                    int d)
{
    for (size_t t = 0; t < sys->npot; t++) {
        const wc_springpot_t *p = &sys->pot[t];
        double al = p->alpha;
        gsl_complex z = wc_springpot_z(p->c, al, omega);
        gsl_complex z1 = gsl_complex_mul_real(z, al / omega);
        gsl_complex z2 = gsl_complex_mul_real(z, al * (al - 1) / (omega * omega));
        gsl_complex z3 = gsl_complex_mul_real(z, al * (al - 1) * (al - 2) / (omega * omega * omega));
        const gsl_vector_complex *v[3] = {w->Y, w->dY, w->d2Y};
        gsl_complex u[3];
        for (int k = 0; k < d; k++) {
            u[k] = gsl_vector_complex_get(v[k], p->a);
            if (p->b != WC_GROUND)
                u[k] = gsl_complex_sub(u[k], gsl_vector_complex_get(v[k], p->b));
        }
        if (p->b == WC_GROUND)
            u[0] = gsl_complex_sub_real(u[0], 1.0);
        gsl_complex s;
        if (d == 1)
            s = gsl_complex_mul(z1, u[0]);
        else if (d == 2)
            s = gsl_complex_add(gsl_complex_mul_real(gsl_complex_mul(z1, u[1]), 2),
                                gsl_complex_mul(z2, u[0]));
        else
            s = gsl_complex_add(
                gsl_complex_add(gsl_complex_mul_real(gsl_complex_mul(z1, u[2]), 3),
                                gsl_complex_mul_real(gsl_complex_mul(z2, u[1]), 3)),
                gsl_complex_mul(z3, u[0]));
        gsl_complex *ra = gsl_vector_complex_ptr(w->rhs, p->a);
        *ra = gsl_complex_sub(*ra, s);
        if (p->b != WC_GROUND) {
            gsl_complex *rb = gsl_vector_complex_ptr(w->rhs, p->b);
            *rb = gsl_complex_add(*rb, s);
        }
    }
}

/* Solves Z(omega) Y = F into w->Y, and with deriv also Y', Y'' and Y'''
 * (d/d omega) into w->dY, w->d2Y, w->d3Y:
 *   Z Y' = F' - Z' Y,  Z Y'' = -2 Z' Y' - Z'' Y,  Z Y''' = -3 Z' Y'' - 3 Z'' Y',
 *   Z' = -2 omega M + i C,  Z'' = -2 M,  Z''' = 0,  F' = i cg,  F'' = 0,
 * and the springpots' terms (pot_rhs): their Z''' and F'' are not 0. */
int wci_peaks_solve_at(wc_peaks_workspace_t *w, const wc_system_t *sys, double omega,
                       int deriv)
{
    size_t n = sys->n, mt = sys->M->tda + 1;
    for (size_t i = 0; deriv && w->plan && i < w->plan->n; i++)
        if (w->plan->ok[i] && w->plan->omega[i] == omega) { /* solved already */
            gsl_vector_complex *v[4] = {w->Y, w->dY, w->d2Y, w->d3Y};
            const double *y = w->plan->y + 8 * n * i;
            for (int d = 0; d < 4; d++)
                for (size_t k = 0; k < n; k++)
                    gsl_vector_complex_set(v[d], k, gsl_complex_rect(y[2 * (d * n + k)],
                                                                     y[2 * (d * n + k) + 1]));
            w->plan->used++;
            return WC_OK;
        }
    int status = wc_impedance_factor(w->imp, sys, omega);
    if (status || (status = wc_impedance_solve(w->imp, w->imp->F, w->Y)))
        return status;
    if (!deriv)
        return WC_OK;
    const double *M = sys->M->data, *cg = sys->cg->data;
    const size_t cs = sys->cg->stride, ys = 2 * w->Y->stride, ds = 2 * w->dY->stride,
                 d2s = 2 * w->d2Y->stride;
    const double *y = w->Y->data, *dy = w->dY->data, *d2y = w->d2Y->data;
    double *r = w->rhs->data, *cv = w->cu; /* cu: 2n doubles of scratch */
    const size_t rs = 2 * w->rhs->stride;
    /* rhs = i cg - (-2 omega M Y + i C Y) */
    c_apply(sys, y, ys, cv);
    for (size_t i = 0; i < n; i++) {
        double m2 = 2 * omega * M[i * mt];
        r[i * rs] = m2 * y[i * ys] + cv[2 * i + 1];
        r[i * rs + 1] = cg[i * cs] + m2 * y[i * ys + 1] - cv[2 * i];
    }
    pot_rhs(w, sys, omega, 1);
    if ((status = wc_impedance_solve(w->imp, w->rhs, w->dY)))
        return status;
    /* rhs = -2 (-2 omega M Y' + i C Y') + 2 M Y */
    c_apply(sys, dy, ds, cv);
    for (size_t i = 0; i < n; i++) {
        double m = M[i * mt], m4 = 4 * omega * m;
        r[i * rs] = m4 * dy[i * ds] + 2 * cv[2 * i + 1] + 2 * m * y[i * ys];
        r[i * rs + 1] = m4 * dy[i * ds + 1] - 2 * cv[2 * i] + 2 * m * y[i * ys + 1];
    }
    pot_rhs(w, sys, omega, 2);
    if ((status = wc_impedance_solve(w->imp, w->rhs, w->d2Y)))
        return status;
    /* rhs = -3 (-2 omega M Y'' + i C Y'') + 6 M Y' */
    c_apply(sys, d2y, d2s, cv);
    for (size_t i = 0; i < n; i++) {
        double m = M[i * mt], m6 = 6 * omega * m;
        r[i * rs] = m6 * d2y[i * d2s] + 3 * cv[2 * i + 1] + 6 * m * dy[i * ds];
        r[i * rs + 1] = m6 * d2y[i * d2s + 1] - 3 * cv[2 * i] + 6 * m * dy[i * ds + 1];
    }
    pot_rhs(w, sys, omega, 3);
    return wc_impedance_solve(w->imp, w->rhs, w->d3Y);
}

/* ---- four systems in lanes ----------------------------------------------- */

#define NL WCI_PEAKS_LANES

struct wci_peaks_batch {
    size_t n, nnz;            /* masses; entries of L below the diagonal */
    size_t *perm, *colptr, *rowind; /* the elimination order (a copy) */
    size_t *tgt;              /* the factorisation's update targets, in its
                                 loop order (slots) */
    double *buf;              /* every array below, NL lanes per entry */
    /* slots: k < n the diagonal (elimination position k), n + t entry t of
       L (row rowind[t] of column k, colptr order) */
    double *Zr, *Zi, *Ks, *Ms, *Cs; /* Z; K, M, C at the pattern */
    double *rs, *g, *ra;      /* row scales, growth; rowabs (3 per row) */
    double *dvr, *dvi;        /* 1 / D */
    double *kg, *cg;          /* the ground's stiffness and damping */
    double *xr[4], *xi[4];    /* Y, Y', Y'', Y''' in elimination order */
    double *cvr, *cvi;        /* C v */
};

#define LD(p, i) V4_LOAD((p) + NL * (i))
/* the lanes' helpers: inlined into each build of wci_peaks_batch_solve */
#define LANE static inline __attribute__((always_inline))
#define ST(p, i, v) V4_STORE((p) + NL * (i), (v))

void wci_peaks_batch_free(wci_peaks_batch_t *b)
{
    if (!b)
        return;
    free(b->perm);
    free(b->colptr);
    free(b->rowind);
    free(b->tgt);
    free(b->buf);
    free(b);
}

int wci_peaks_batch_alloc(const wc_system_t *sys, wci_peaks_batch_t **out)
{
    const wc_elim_t *e = sys->elim;
    size_t n = sys->n;
    *out = NULL;
    if (!e || !sys->rowabs || sys->npot || n > WCI_PEAKS_BATCH_MAX)
        return WC_OK;
    size_t nnz = e->colptr[n], ntgt = 0;
    for (size_t k = 0; k < n; k++)
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++) {
            ntgt += t - e->colptr[k] + 1;
            if (t > e->colptr[k] && !(e->rowind[t] > e->rowind[t - 1]))
                return WC_OK; /* rows not ascending: not the order assumed */
        }
    wci_peaks_batch_t *b = calloc(1, sizeof *b);
    if (!b)
        return wc_error(WC_EFAIL, "out of memory");
    size_t slots = n + nnz, per = 5 * slots + 19 * n; /* 16 n, ra's 3 n */
    b->n = n;
    b->nnz = nnz;
    b->perm = wc_malloc_n(n, 1, sizeof *b->perm);
    b->colptr = wc_malloc_n(n + 1, 1, sizeof *b->colptr);
    b->rowind = wc_malloc_n(nnz + 1, 1, sizeof *b->rowind);
    b->tgt = wc_malloc_n(ntgt + 1, 1, sizeof *b->tgt);
    b->buf = wc_calloc_n(per, NL, sizeof *b->buf);
    if (!b->perm || !b->colptr || !b->rowind || !b->tgt || !b->buf) {
        wci_peaks_batch_free(b);
        return wc_error(WC_EFAIL, "out of memory");
    }
    memcpy(b->perm, e->perm, n * sizeof *b->perm);
    memcpy(b->colptr, e->colptr, (n + 1) * sizeof *b->colptr);
    memcpy(b->rowind, e->rowind, nnz * sizeof *b->rowind);
    double *p = b->buf;
    double **slot_arrays[] = {&b->Zr, &b->Zi, &b->Ks, &b->Ms, &b->Cs};
    for (size_t i = 0; i < 5; i++, p += NL * slots)
        *slot_arrays[i] = p;
    double **row_arrays[] = {&b->rs, &b->g, &b->dvr, &b->dvi, &b->kg, &b->cg,
                             &b->xr[0], &b->xi[0], &b->xr[1], &b->xi[1], &b->xr[2],
                             &b->xi[2], &b->xr[3], &b->xi[3], &b->cvr, &b->cvi};
    for (size_t i = 0; i < sizeof row_arrays / sizeof *row_arrays; i++, p += NL * n)
        *row_arrays[i] = p;
    b->ra = p;
    /* the update Q[r][q] -= l_r d l_q of column k (r = rowind[t], q =
       rowind[u], u <= t: r >= q): its slot, which the structure holds
       (the elimination's fill); else no batch */
    size_t m = 0;
    for (size_t k = 0; k < n; k++)
        for (size_t t = e->colptr[k]; t < e->colptr[k + 1]; t++)
            for (size_t u = e->colptr[k]; u <= t; u++) {
                size_t r = e->rowind[t], q = e->rowind[u], s = r, v;
                if (r != q) {
                    for (v = e->colptr[q]; v < e->colptr[q + 1] && e->rowind[v] != r; v++)
                        ;
                    if (v == e->colptr[q + 1]) {
                        wci_peaks_batch_free(b);
                        return WC_OK;
                    }
                    s = n + v;
                }
                b->tgt[m++] = s;
            }
    *out = b;
    return WC_OK;
}

/* Lane j's system into the lanes' arrays (elimination order). */
LANE void lane_gather(wci_peaks_batch_t *b, const wc_system_t *sys, size_t j)
{
    size_t n = b->n, kt = sys->K->tda, mt = sys->M->tda, ct = sys->C->tda;
    const double *K = sys->K->data, *M = sys->M->data, *C = sys->C->data;
    const size_t *perm = b->perm, *cp = b->colptr, *ri = b->rowind;
    for (size_t k = 0; k < n; k++) {
        size_t pk = perm[k];
        b->Ks[NL * k + j] = K[pk * kt + pk];
        b->Ms[NL * k + j] = M[pk * mt + pk];
        b->Cs[NL * k + j] = C[pk * ct + pk];
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            size_t pr = perm[ri[t]], s = NL * (n + t) + j;
            b->Ks[s] = K[pr * kt + pk];
            b->Ms[s] = M[pr * mt + pk];
            b->Cs[s] = C[pr * ct + pk];
        }
        const double *ra = sys->rowabs + 3 * pk;
        for (int i = 0; i < 3; i++)
            b->ra[NL * (3 * k + i) + j] = ra[i];
        b->kg[NL * k + j] = sys->kg->data[pk * sys->kg->stride];
        b->cg[NL * k + j] = sys->cg->data[pk * sys->cg->stride];
    }
}

/* x = Z^-1 x in place (v: which of Y .. Y'''), as impedance.c's
 * sparse_solve: L, D^-1, L^T. */
LANE void lane_solve(const wci_peaks_batch_t *b, int v)
{
    size_t n = b->n;
    const size_t *cp = b->colptr, *ri = b->rowind;
    double *xr = b->xr[v], *xi = b->xi[v];
    for (size_t k = 0; k < n; k++) {
        v4d zr = LD(xr, k), zi = LD(xi, k);
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            v4d lr = LD(b->Zr, n + t), li = LD(b->Zi, n + t);
            ST(xr, ri[t], LD(xr, ri[t]) - (lr * zr - li * zi));
            ST(xi, ri[t], LD(xi, ri[t]) - (lr * zi + li * zr));
        }
    }
    for (size_t k = 0; k < n; k++) {
        v4d zr = LD(xr, k), zi = LD(xi, k), dr = LD(b->dvr, k), di = LD(b->dvi, k);
        ST(xr, k, zr * dr - zi * di);
        ST(xi, k, zr * di + zi * dr);
    }
    for (size_t k = n; k-- > 0;) {
        v4d zr = LD(xr, k), zi = LD(xi, k);
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            v4d lr = LD(b->Zr, n + t), li = LD(b->Zi, n + t);
            v4d yr = LD(xr, ri[t]), yi = LD(xi, ri[t]);
            zr = zr - (lr * yr - li * yi);
            zi = zi - (lr * yi + li * yr);
        }
        ST(xr, k, zr);
        ST(xi, k, zi);
    }
}

/* C v of vector v into cv, as c_apply above. */
LANE void lane_c_apply(const wci_peaks_batch_t *b, int v)
{
    size_t n = b->n;
    const size_t *cp = b->colptr, *ri = b->rowind;
    const double *xr = b->xr[v], *xi = b->xi[v];
    for (size_t k = 0; k < n; k++) {
        ST(b->cvr, k, LD(b->Cs, k) * LD(xr, k));
        ST(b->cvi, k, LD(b->Cs, k) * LD(xi, k));
    }
    for (size_t k = 0; k < n; k++)
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            size_t r = ri[t];
            v4d c = LD(b->Cs, n + t);
            ST(b->cvr, r, LD(b->cvr, r) + c * LD(xr, k));
            ST(b->cvi, r, LD(b->cvi, r) + c * LD(xi, k));
            ST(b->cvr, k, LD(b->cvr, k) + c * LD(xr, r));
            ST(b->cvi, k, LD(b->cvi, k) + c * LD(xi, r));
        }
}

/* The right-hand side of derivative d (1..3) into vector d (wci_peaks_solve_at's,
 * without springpots). */
LANE void lane_rhs(wci_peaks_batch_t *b, int d, const double *omega)
{
    const v4d om = V4_LOAD(omega); /* (a pointer: a vector argument changes the ABI) */
    size_t n = b->n;
    const v4d two = {2, 2, 2, 2}, three = {3, 3, 3, 3}, four = {4, 4, 4, 4},
              six = {6, 6, 6, 6};
    lane_c_apply(b, d - 1);
    for (size_t k = 0; k < n; k++) {
        v4d m = LD(b->Ms, k), cr = LD(b->cvr, k), ci = LD(b->cvi, k);
        v4d y1r = LD(b->xr[d - 1], k), y1i = LD(b->xi[d - 1], k);
        if (d == 1) {
            v4d m2 = two * om * m;
            ST(b->xr[1], k, m2 * y1r + ci);
            ST(b->xi[1], k, LD(b->cg, k) + m2 * y1i - cr);
            continue;
        }
        v4d y2r = LD(b->xr[d - 2], k), y2i = LD(b->xi[d - 2], k);
        if (d == 2) {
            v4d m4 = four * om * m;
            ST(b->xr[2], k, m4 * y1r + two * ci + two * m * y2r);
            ST(b->xi[2], k, m4 * y1i - two * cr + two * m * y2i);
        } else {
            v4d m6 = six * om * m;
            ST(b->xr[3], k, m6 * y1r + three * ci + six * m * y2r);
            ST(b->xi[3], k, m6 * y1i - three * cr + six * m * y2i);
        }
    }
}

/* The sparse factorisation of Z(omega) in the lanes (impedance.c's
 * sparse_factor with a = -omega^2, b = i omega, strict); bad[j] = 1
 * where lane j fails its tests. */
LANE void lane_factor(wci_peaks_batch_t *b, const double *omega, int *bad)
{
    size_t n = b->n;
    const size_t *cp = b->colptr, *ri = b->rowind, *tg = b->tgt;
    v4d om, ar, aa, ba;
    for (int j = 0; j < NL; j++) {
        om[j] = omega[j];
        ar[j] = -omega[j] * omega[j];
        aa[j] = fabs(ar[j]);
        ba[j] = fabs(omega[j]);
    }
    const v4d zero = {0, 0, 0, 0};
    for (size_t k = 0; k < n; k++)
        ST(b->rs, k, LD(b->ra, 3 * k) + aa * LD(b->ra, 3 * k + 1) + ba * LD(b->ra, 3 * k + 2));
    for (size_t s = 0; s < n + b->nnz; s++) {
        v4d m = LD(b->Ms, s), c = LD(b->Cs, s);
        ST(b->Zr, s, LD(b->Ks, s) + ar * m + zero * c);
        ST(b->Zi, s, zero * m + om * c);
    }
    for (size_t k = 0; k < n; k++)
        ST(b->g, k, zero);
    size_t at = 0;
    for (size_t k = 0; k < n; k++) {
        v4d dr = LD(b->Zr, k), di = LD(b->Zi, k), d2 = dr * dr + di * di, dabs;
        v4d s = LD(b->rs, k), gk = LD(b->g, k);
        for (int j = 0; j < NL; j++) {
            dabs[j] = sqrt(d2[j]);
            if (!(dabs[j] > WC_IMPEDANCE_SPARSE_PIVOT * s[j]) || !isfinite(dabs[j]))
                bad[j] = 1;
        }
        gk = gk + dabs;
        ST(b->g, k, gk);
        for (int j = 0; j < NL; j++)
            if (!(gk[j] <= WC_IMPEDANCE_SPARSE_GROWTH * s[j]))
                bad[j] = 1;
        v4d ir = dr / d2, ii = -di / d2;
        ST(b->dvr, k, ir);
        ST(b->dvi, k, ii);
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            v4d lr = LD(b->Zr, n + t), li = LD(b->Zi, n + t);
            ST(b->Zr, n + t, lr * ir - li * ii);
            ST(b->Zi, n + t, lr * ii + li * ir);
        }
        for (size_t t = cp[k]; t < cp[k + 1]; t++) {
            size_t r = ri[t];
            v4d lr = LD(b->Zr, n + t), li = LD(b->Zi, n + t);
            v4d xr = lr * dr - li * di, xi = lr * di + li * dr;
            ST(b->g, r, LD(b->g, r) + (lr * lr + li * li) * dabs);
            for (size_t u = cp[k]; u <= t; u++) {
                v4d qr = LD(b->Zr, n + u), qi = LD(b->Zi, n + u);
                size_t s2 = tg[at++];
                ST(b->Zr, s2, LD(b->Zr, s2) - (xr * qr - xi * qi));
                ST(b->Zi, s2, LD(b->Zi, s2) - (xr * qi + xi * qr));
            }
        }
    }
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
/* an AVX2 build besides the baseline's, chosen at load time (no FMA: the
   same roundings, so the same numbers) */
__attribute__((target_clones("avx2", "default")))
#endif
void wci_peaks_batch_solve(wci_peaks_batch_t *b, const wc_system_t *const *sys,
                           const double *omega, size_t nl, double *const *y, int *ok)
{
    size_t n = b->n;
    double om[NL];
    int bad[NL] = {0};
    for (size_t j = 0; j < NL; j++) { /* spare lanes: lane 0 again */
        size_t from = j < nl ? j : 0;
        lane_gather(b, sys[from], j);
        om[j] = omega[from];
    }
    lane_factor(b, om, bad);
    v4d vom = LD(om, 0);
    for (size_t k = 0; k < n; k++) { /* F = kg + i omega cg */
        ST(b->xr[0], k, LD(b->kg, k));
        ST(b->xi[0], k, vom * LD(b->cg, k));
    }
    lane_solve(b, 0);
    for (int d = 1; d <= 3; d++) {
        lane_rhs(b, d, om);
        lane_solve(b, d);
    }
    for (size_t j = 0; j < nl; j++) {
        ok[j] = !bad[j];
        double *yj = y[j];
        for (int v = 0; v < 4; v++)
            for (size_t k = 0; k < n; k++) {
                size_t i = b->perm[k];
                yj[2 * (v * n + i)] = b->xr[v][NL * k + j];
                yj[2 * (v * n + i) + 1] = b->xi[v][NL * k + j];
            }
    }
}
