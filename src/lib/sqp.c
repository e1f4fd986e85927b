/* sqp.c: a small dense S-l1-QP for smooth designs (see sqp_internal.h for
 * the method and its references).  Everything is on the stack: n and m are
 * at most 16, the subproblem at most 48 rows. */
#include "sqp_internal.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define N WCI_SQP_MAX_N
#define M WCI_SQP_MAX_M
#define R (M + 2 * N) /* the subproblem's rows: constraints, then the box */

#define RHO0 1.0         /* the first penalty (f is scaled to about 1 by the caller) */
#define RHO_MAX 1e10
#define ARMIJO 1e-4
#define GS_SWEEPS 5000   /* projected Gauss-Seidel sweeps at most */

/* Cholesky factor L (lower, row-major) of the n x n SPD matrix A; 0, or -1
 * where A is not positive definite. */
static int chol(size_t n, const double *A, double *L)
{
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j <= i; j++) {
            double s = A[i * n + j];
            for (size_t k = 0; k < j; k++)
                s -= L[i * n + k] * L[j * n + k];
            if (i == j) {
                if (!(s > 1e-300))
                    return -1;
                L[i * n + i] = sqrt(s);
            } else
                L[i * n + j] = s / L[j * n + j];
        }
    return 0;
}

/* x <- A^-1 x from chol's L. */
static void chol_solve(size_t n, const double *L, double *x)
{
    for (size_t i = 0; i < n; i++) {
        for (size_t k = 0; k < i; k++)
            x[i] -= L[i * n + k] * x[k];
        x[i] /= L[i * n + i];
    }
    for (size_t i = n; i-- > 0;) {
        for (size_t k = i + 1; k < n; k++)
            x[i] -= L[k * n + i] * x[k];
        x[i] /= L[i * n + i];
    }
}

/* t kept in [0, 1]. */
static double clamp01(double t)
{
    return t < 0 ? 0 : t > 1 ? 1 : t;
}

/* Summed violation of c[m] <= 0 (NaN counts as infinite). */
static double violation(size_t m, const double *c)
{
    double v = 0;
    for (size_t k = 0; k < m; k++)
        v += c[k] > 0 ? c[k] : isnan(c[k]) ? INFINITY : 0;
    return v;
}

/* a_i . y for the subproblem's row i: J_i . y for a constraint, +-y_j for
 * the box. */
static double row_dot(size_t n, size_t m, const double *J, size_t i, const double *y)
{
    if (i >= m)
        return i < m + n ? y[i - m] : -y[i - m - n];
    double s = 0;
    for (size_t j = 0; j < n; j++)
        s += J[i * n + j] * y[j];
    return s;
}

/* The subproblem at t: d[n] minimising g.d + d.B.d/2 + rho sum_k max(0,
 * c_k + J_k d) with t + d in the box; lam[m] the constraints' multipliers.
 * Returns 0, or -1 where B is not positive definite. */
static int subproblem(size_t n, size_t m, const double *B, const double *g, const double *J,
                      const double *c, const double *t, double rho, double *d, double *lam)
{
    double L[N * N], W[R * N], H[R * R], q[R], up[R], x[R], v[N];
    size_t r = m + 2 * n;
    if (chol(n, B, L))
        return -1;
    /* row i: a_i d <= b_i; W_i = B^-1 a_i */
    for (size_t i = 0; i < r; i++) {
        double *w = W + i * n, b;
        memset(w, 0, n * sizeof *w);
        if (i < m) {
            memcpy(w, J + i * n, n * sizeof *w);
            b = -c[i];
            up[i] = rho;
        } else if (i < m + n) {
            w[i - m] = 1;
            b = 1 - t[i - m];
            up[i] = INFINITY;
        } else {
            w[i - m - n] = -1;
            b = t[i - m - n];
            up[i] = INFINITY;
        }
        q[i] = b;
        chol_solve(n, L, w);
    }
    memcpy(v, g, n * sizeof *v);
    chol_solve(n, L, v);
    /* the dual: min lam.H.lam/2 + q.lam, 0 <= lam <= up, H = A B^-1 A^T,
       q = A B^-1 g + b */
    for (size_t i = 0; i < r; i++) {
        q[i] += row_dot(n, m, J, i, v);
        for (size_t k = 0; k < r; k++)
            H[i * r + k] = row_dot(n, m, J, i, W + k * n);
    }
    memset(x, 0, r * sizeof *x);
    for (int sweep = 0; sweep < GS_SWEEPS; sweep++) {
        double change = 0, size = 0;
        for (size_t i = 0; i < r; i++) {
            double gi = q[i];
            for (size_t k = 0; k < r; k++)
                gi += H[i * r + k] * x[k];
            double hii = H[i * r + i], nx;
            if (hii > 0)
                nx = x[i] - gi / hii;
            else /* a constant row: at its bound */
                nx = gi < 0 ? up[i] : 0;
            nx = nx < 0 ? 0 : nx > up[i] ? up[i] : nx;
            if (!isfinite(nx))
                nx = x[i];
            change = fmax(change, fabs(nx - x[i]));
            x[i] = nx;
            size = fmax(size, nx);
        }
        if (change <= 1e-15 * (1 + size))
            break;
    }
    /* exact on the free multipliers (strictly inside their bounds): solve
       H_FF x_F = -(q_F + H_FU x_U), kept when it stays inside */
    size_t F[R], nf = 0;
    unsigned char in_f[R];
    for (size_t i = 0; i < r; i++)
        if ((in_f[i] = x[i] > 0 && x[i] < up[i]))
            F[nf++] = i;
    if (nf > 0 && nf <= N) {
        double HF[N * N], LF[N * N], xf[N];
        for (size_t a = 0; a < nf; a++) {
            double s = q[F[a]];
            for (size_t k = 0; k < r; k++)
                if (!in_f[k])
                    s += H[F[a] * r + k] * x[k];
            xf[a] = -s;
            for (size_t b = 0; b < nf; b++)
                HF[a * nf + b] = H[F[a] * r + F[b]];
        }
        int inside = chol(nf, HF, LF) == 0;
        if (inside)
            chol_solve(nf, LF, xf);
        for (size_t a = 0; inside && a < nf; a++)
            inside = xf[a] >= 0 && xf[a] <= up[F[a]] && isfinite(xf[a]);
        for (size_t a = 0; inside && a < nf; a++)
            x[F[a]] = xf[a];
    }
    /* d = -B^-1 (g + A^T lam) = -(v + sum_i lam_i W_i), kept in the box */
    for (size_t j = 0; j < n; j++) {
        double s = v[j];
        for (size_t i = 0; i < r; i++)
            s += x[i] * W[i * n + j];
        d[j] = t[j] - s < 0 ? -t[j] : t[j] - s > 1 ? 1 - t[j] : -s; /* t + d in the box */
    }
    memcpy(lam, x, m * sizeof *lam);
    return 0;
}

/* sum_k max(0, c_k + J_k d): the linearised constraints' violation. */
static double linear_violation(size_t n, size_t m, const double *c, const double *J,
                               const double *d)
{
    double lv = 0;
    for (size_t k = 0; k < m; k++) {
        double ck = c[k];
        for (size_t j = 0; j < n; j++)
            ck += J[k * n + j] * d[j];
        lv += ck > 0 ? ck : 0;
    }
    return lv;
}

typedef struct {
    double t[N], f, c[M], g[N], J[M * N];
} point_t;

static int evaluate(wci_sqp_fn fn, void *data, point_t *p, int grad, size_t *calls)
{
    ++*calls;
    int st = fn(data, p->t, &p->f, p->c, grad ? p->g : NULL, grad ? p->J : NULL);
    if (!st && !isfinite(p->f))
        st = -1;
    return st;
}

/* The Lagrangian's gradient at p with multipliers lam. */
static void lagrangian_grad(size_t n, size_t m, const point_t *p, const double *lam, double *gl)
{
    for (size_t j = 0; j < n; j++) {
        gl[j] = p->g[j];
        for (size_t k = 0; k < m; k++)
            gl[j] += lam[k] * p->J[k * n + j];
    }
}

/* Powell's damped BFGS update of B with step s and gradient change y. */
static void bfgs(size_t n, double *B, const double *s, double *y, int first)
{
    double Bs[N], sBs = 0, sy = 0, yy = 0;
    for (size_t j = 0; j < n; j++) {
        sy += s[j] * y[j];
        yy += y[j] * y[j];
    }
    if (first && sy > 0) { /* Shanno and Phua's scaling of the first B = I */
        for (size_t j = 0; j < n * n; j++)
            B[j] *= yy / sy;
    }
    for (size_t i = 0; i < n; i++) {
        Bs[i] = 0;
        for (size_t j = 0; j < n; j++)
            Bs[i] += B[i * n + j] * s[j];
        sBs += s[i] * Bs[i];
    }
    if (!(sBs > 0))
        return;
    if (sy < 0.2 * sBs) {
        double th = 0.8 * sBs / (sBs - sy);
        sy = 0;
        for (size_t j = 0; j < n; j++) {
            y[j] = th * y[j] + (1 - th) * Bs[j];
            sy += s[j] * y[j];
        }
    }
    if (!(sy > 0))
        return;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            B[i * n + j] += y[i] * y[j] / sy - Bs[i] * Bs[j] / sBs;
}

int wci_sqp_minimize(wci_sqp_fn fn, void *data, const wci_sqp_opts_t *o, double *t,
                     size_t *calls)
{
    size_t n = o->n, m = o->m;
    point_t P, T, S;
    double B[N * N], d[N], d2[N], lam[M], lam2[M], cs[M], rho = RHO0;
    int st, first = 1, stall = 0;
    for (size_t j = 0; j < n; j++)
        P.t[j] = clamp01(t[j]);
    if ((st = evaluate(fn, data, &P, 1, calls)))
        return st;
    memset(B, 0, sizeof B);
    for (size_t j = 0; j < n; j++)
        B[j * n + j] = 1;
    memset(lam, 0, sizeof lam);
    for (size_t iter = 0; iter < o->max_iter; iter++) {
        /* the step, with the penalty raised while the linearised
           constraints cannot be met within it */
        double lv = 0, dprev[N], lamprev[M], lvprev = INFINITY;
        for (int tries = 0;; tries++) {
            if (subproblem(n, m, B, P.g, P.J, P.c, P.t, rho, d, lam)) {
                memset(B, 0, sizeof B); /* B lost definiteness: start it again */
                for (size_t j = 0; j < n; j++)
                    B[j * n + j] = 1;
                if (tries > 0 || subproblem(n, m, B, P.g, P.J, P.c, P.t, rho, d, lam))
                    goto done;
            }
            lv = linear_violation(n, m, P.c, P.J, d);
            /* a higher penalty only while it buys feasibility of the
               linearised constraints (it cannot where the box forbids it) */
            if (tries > 0 && !(lv < 0.9 * lvprev)) {
                rho /= 10;
                memcpy(d, dprev, n * sizeof *d);
                memcpy(lam, lamprev, m * sizeof *lam);
                lv = lvprev;
                break;
            }
            if (!(lv > 1e-12 * (1 + violation(m, P.c))) || rho >= RHO_MAX)
                break;
            memcpy(dprev, d, n * sizeof *d);
            memcpy(lamprev, lam, m * sizeof *lam);
            lvprev = lv;
            rho *= 10;
        }
        for (size_t k = 0; k < m; k++) /* an exact penalty: above the multipliers */
            if (rho < 2 * lam[k])
                rho = 2 * lam[k];
        double dn = 0, gd = 0, dBd = 0;
        for (size_t j = 0; j < n; j++) {
            dn = fmax(dn, fabs(d[j]));
            gd += P.g[j] * d[j];
            for (size_t k = 0; k < n; k++)
                dBd += d[j] * B[j * n + k] * d[k];
        }
        double v0 = violation(m, P.c), phi0 = P.f + rho * v0, dv = v0 - lv;
        if (fabs(dv) <= 1e-14 * (1 + v0))
            dv = 0; /* rounding, which a large penalty must not amplify */
        double pred = -(gd + dBd / 2) + rho * dv;
        /* a short step, or a decrease at the rounding of the merit */
        if (dn < o->xtol || !(pred > 4 * DBL_EPSILON * (1 + fabs(phi0))))
            break;
        /* backtracking on the merit, after a second-order correction of a
           rejected full step */
        int accepted = 0, soc = 0;
        double alpha = 1, phi_new = phi0;
        for (int ls = 0; ls < 40 && !accepted; ls++) {
            for (size_t j = 0; j < n; j++)
                T.t[j] = clamp01(P.t[j] + alpha * d[j]);
            st = evaluate(fn, data, &T, o->cheap_gradient, calls);
            double phi = st ? INFINITY : T.f + rho * violation(m, T.c);
            if (phi <= phi0 - ARMIJO * alpha * pred) {
                accepted = 1;
                phi_new = phi;
                break;
            }
            if (alpha == 1 && !st && m > 0 && !soc) {
                soc = 1;
                for (size_t k = 0; k < m; k++) {
                    cs[k] = T.c[k];
                    for (size_t j = 0; j < n; j++)
                        cs[k] -= P.J[k * n + j] * d[j];
                }
                if (!subproblem(n, m, B, P.g, P.J, cs, P.t, rho, d2, lam2)) {
                    for (size_t j = 0; j < n; j++)
                        S.t[j] = clamp01(P.t[j] + d2[j]);
                    if (!evaluate(fn, data, &S, o->cheap_gradient, calls) &&
                        S.f + rho * violation(m, S.c) <= phi0 - ARMIJO * pred) {
                        phi_new = S.f + rho * violation(m, S.c);
                        T = S;
                        accepted = 1;
                        break;
                    }
                }
            }
            alpha /= 2;
        }
        if (!accepted || (!o->cheap_gradient && evaluate(fn, data, &T, 1, calls)))
            break;
        double s[N], y[N], gl0[N], gl1[N];
        lagrangian_grad(n, m, &P, lam, gl0);
        lagrangian_grad(n, m, &T, lam, gl1);
        for (size_t j = 0; j < n; j++) {
            s[j] = T.t[j] - P.t[j];
            y[j] = gl1[j] - gl0[j];
        }
        bfgs(n, B, s, y, first);
        first = 0;
        P = T;
        /* three steps in a row that move the merit by its rounding only:
           as far as it goes */
        stall = phi0 - phi_new <= 4 * DBL_EPSILON * fabs(phi0) ? stall + 1 : 0;
        if (stall >= 3)
            break;
    }
done:
    memcpy(t, P.t, n * sizeof *t);
    return 0;
}
