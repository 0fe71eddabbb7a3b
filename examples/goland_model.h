/* goland_model.h - the Goland wing (Goland 1945) as an n-mode modal system
   for flutter.h, shared by examples/goland.c and tests/test_goland.c so the
   model is written once. Include it after flutter.h (with or without
   FLUTTER_IMPLEMENTATION); everything here is static.

   A uniform cantilever wing, strip theory: each spanwise strip is a typical
   section with Theodorsen's aerodynamics, and the deflections are sums of
   assumed shapes,
       h(y) = sum_i phi_i(y) eta_i          (bending, tip value 1)
       alpha(y) = sum_j psi_j(y) eta_nb+j   (torsion),
   phi_i the uncoupled cantilever beam modes, psi_j = sin((2j+1) pi y/(2l)).
   The generalized matrices are integrals over the span (32-point
   Gauss-Legendre, exact to rounding for these smooth shapes):
       M = m Jhh + S_alpha (Jha + Jha^T) + I_alpha Jaa
       K = EI int phi_i'' phi_j'' dy (bending) + GJ int psi_i' psi_j' dy (torsion)
       Q(k) = 2 pi k^2 [l_h Jhh + b l_alpha Jha + b m_h Jha^T + b^2 m_alpha Jaa]
   with Jhh, Jha, Jaa the integrals of the products of the h and alpha parts
   of the shapes (tests/ref/README.md; tests/ref/goland_ref.py is the mpmath
   reference of exactly this model). Q depends on k only through the four
   section coefficients, so the J's are computed once and the callback is a
   few multiply-adds. */
#ifndef GOLAND_MODEL_H
#define GOLAND_MODEL_H
#include <math.h>
#include <stddef.h>
#include "../flutter.h"

/* The wing, SI. Chordwise positions are fractions of the chord from the
   leading edge; the section solvers want semichords aft of mid-chord. */
#define GOLAND_SPAN  6.096      /* semi-span l, m */
#define GOLAND_CHORD 1.8288     /* m */
#define GOLAND_B     (0.5 * GOLAND_CHORD)
#define GOLAND_A     (2.0 * 0.33 - 1.0)   /* elastic axis at 33 % chord: a = -0.34 */
#define GOLAND_X     (2.0 * (0.43 - 0.33)) /* c.g. at 43 %, x = e - a = 0.2 semichords aft */
#define GOLAND_MASS  35.71      /* kg/m */
#define GOLAND_IA    8.64       /* kg m^2/m about the elastic axis */
#define GOLAND_EI    9.77e6     /* N m^2 */
#define GOLAND_GJ    0.987e6    /* N m^2 */
#define GOLAND_PI    3.14159265358979323846

/* the most bending and torsion shapes (a program may raise them before the
   include: bench/goland16_model.h, for n = 16) */
#ifndef GOLAND_MAXB
#define GOLAND_MAXB 5
#endif
#ifndef GOLAND_MAXT
#define GOLAND_MAXT 5
#endif
#define GOLAND_MAXN (GOLAND_MAXB + GOLAND_MAXT)
#define GOLAND_NQ   32          /* Gauss-Legendre points on the span */

typedef struct goland_model {
    int nb, nt, n;              /* bending shapes, torsion shapes, n = nb + nt */
    double rho;                 /* air density, kg/m^3 */
    double M[GOLAND_MAXN * GOLAND_MAXN], K[GOLAND_MAXN * GOLAND_MAXN];
    double Jhh[GOLAND_MAXN * GOLAND_MAXN], Jha[GOLAND_MAXN * GOLAND_MAXN], Jaa[GOLAND_MAXN * GOLAND_MAXN];
} goland_model;

/* Gauss-Legendre nodes and weights on [0, l]: the roots of P_32 by Newton
   from Tricomi's estimate cos(pi (i + 3/4)/(N + 1/2)), w = 2/((1-t^2) P'^2). */
static void goland_gauss(double *y, double *w)
{
    int i, j, it;
    for (i = 0; i < GOLAND_NQ / 2; ++i) {
        double t = cos(GOLAND_PI * (i + 0.75) / (GOLAND_NQ + 0.5)), p0 = 1.0, p1 = t, dp = 1.0;
        for (it = 0; it < 100; ++it) {
            double dt;
            p0 = 1.0;
            p1 = t;
            for (j = 2; j <= GOLAND_NQ; ++j) {
                double p2 = ((2.0 * j - 1.0) * t * p1 - (j - 1.0) * p0) / j;
                p0 = p1;
                p1 = p2;
            }
            dp = GOLAND_NQ * (t * p1 - p0) / (t * t - 1.0);
            dt = p1 / dp;
            t -= dt;
            if (fabs(dt) <= 1e-15) break;   /* quadratic: the next step is below rounding */
        }
        y[i] = 0.5 * GOLAND_SPAN * (1.0 - t);
        y[GOLAND_NQ - 1 - i] = 0.5 * GOLAND_SPAN * (1.0 + t);
        w[i] = w[GOLAND_NQ - 1 - i] = GOLAND_SPAN / ((1.0 - t * t) * dp * dp);
    }
}

/* n-th root (0-based) of the cantilever frequency equation 1 + cos x cosh x = 0,
   written as cos x + 1/cosh x = 0 so that Newton sees O(1) numbers; the root
   lies just past (2n + 1) pi/2. */
static double goland_beam_root(int n)
{
    double x = (n + 0.5) * GOLAND_PI;
    int it;
    for (it = 0; it < 50; ++it) {
        double c = cosh(x), dx = (cos(x) + 1.0 / c) / (-sin(x) - sinh(x) / (c * c));
        x -= dx;
        if (fabs(dx) <= 1e-15 * x) break;
    }
    return x;
}

/* The cantilever beam shape n, tip value 1, and its second derivative (1/m^2)
   at y. The textbook form cosh z - cos z - s (sinh z - sin z) cancels to
   nothing for large beta l (s -> 1, cosh z ~ sinh z ~ e^z/2), so it is written
   cosh z - s sinh z = e^-z + (1 - s) sinh z with 1 - s computed directly. */
static void goland_beam_shape(int n, double y, double *phi, double *phi2)
{
    double bl = goland_beam_root(n), beta = bl / GOLAND_SPAN, z = beta * y;
    double den = sinh(bl) + sin(bl);
    double s = (cosh(bl) + cos(bl)) / den, one_s = (sin(bl) - cos(bl) - exp(-bl)) / den;
    double tip = exp(-bl) + one_s * sinh(bl) - cos(bl) + s * sin(bl);
    *phi = (exp(-z) + one_s * sinh(z) - cos(z) + s * sin(z)) / tip;
    *phi2 = beta * beta * (exp(-z) + one_s * sinh(z) + cos(z) - s * sin(z)) / tip;
}

/* Builds M, K and the J's for nb bending and nt torsion shapes at density rho.
   Returns 0, or -1 for a size out of range. */
static int goland_init(goland_model *g, int nb, int nt, double rho)
{
    double y[GOLAND_NQ], w[GOLAND_NQ];
    double h[GOLAND_MAXN][GOLAND_NQ], al[GOLAND_MAXN][GOLAND_NQ];   /* h and alpha parts of each shape */
    double d2h[GOLAND_MAXN][GOLAND_NQ], dal[GOLAND_MAXN][GOLAND_NQ]; /* h'' and alpha' */
    double S_alpha = GOLAND_MASS * GOLAND_B * GOLAND_X;
    int n = nb + nt, i, j, q;
    if (nb < 0 || nt < 0 || n < 1 || nb > GOLAND_MAXB || nt > GOLAND_MAXT) return -1;
    g->nb = nb;
    g->nt = nt;
    g->n = n;
    g->rho = rho;
    goland_gauss(y, w);
    for (i = 0; i < n; ++i)
        for (q = 0; q < GOLAND_NQ; ++q) {
            h[i][q] = al[i][q] = d2h[i][q] = dal[i][q] = 0.0;
            if (i < nb) {
                goland_beam_shape(i, y[q], &h[i][q], &d2h[i][q]);
            } else {
                double c = (2 * (i - nb) + 1) * GOLAND_PI / (2.0 * GOLAND_SPAN);
                al[i][q] = sin(c * y[q]);
                dal[i][q] = c * cos(c * y[q]);
            }
        }
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            double hh = 0.0, ha = 0.0, aa = 0.0, kb = 0.0, kt = 0.0;
            for (q = 0; q < GOLAND_NQ; ++q) {
                hh += w[q] * h[i][q] * h[j][q];
                ha += w[q] * h[i][q] * al[j][q];
                aa += w[q] * al[i][q] * al[j][q];
                kb += w[q] * d2h[i][q] * d2h[j][q];
                kt += w[q] * dal[i][q] * dal[j][q];
            }
            g->Jhh[i * n + j] = hh;
            g->Jha[i * n + j] = ha;
            g->Jaa[i * n + j] = aa;
            g->K[i * n + j] = GOLAND_EI * kb + GOLAND_GJ * kt;
        }
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j)
            g->M[i * n + j] = GOLAND_MASS * g->Jhh[i * n + j] + S_alpha * (g->Jha[i * n + j] + g->Jha[j * n + i])
                              + GOLAND_IA * g->Jaa[i * n + j];
    return 0;
}

/* The flutter_qfn callback: Q(k) from the section coefficients at the exact
   C(k). The Mach number is unused (incompressible strip theory). */
static int goland_qfn(void *user, double k, double mach, flutter_complex *Q)
{
    const goland_model *g = (const goland_model *)user;
    flutter_complex c[4];   /* l_h, l_alpha, m_h, m_alpha */
    double f = 2.0 * GOLAND_PI * k * k, b = GOLAND_B;
    int n = g->n, i, j;
    (void)mach;
    if (flutter_coefficients(GOLAND_A, k, NULL, c) != FLUTTER_OK) return 1;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            double hh = g->Jhh[i * n + j], ha = b * g->Jha[i * n + j], ah = b * g->Jha[j * n + i];
            double aa = b * b * g->Jaa[i * n + j];
            Q[i * n + j].re = f * (c[0].re * hh + c[1].re * ha + c[2].re * ah + c[3].re * aa);
            Q[i * n + j].im = f * (c[0].im * hh + c[1].im * ha + c[2].im * ah + c[3].im * aa);
        }
    return 0;
}

/* The flutter.h view of the model (it points into g, which must outlive it). */
static flutter_modal goland_system(goland_model *g)
{
    flutter_modal m = { 0, 0, 0, 0, 0.0, 0.0, 0.0, 0, 0, 0, 0, 0, 0 };
    m.n = g->n;
    m.mass = g->M;
    m.stiffness = g->K;
    m.b = GOLAND_B;
    m.rho = g->rho;
    m.aero = goland_qfn;
    m.aero_user = g;
    return m;
}

/* Wind-off natural frequencies (rad/s, ascending): eigenvalues of M^-1 K,
   M^-1 K by Gauss-Jordan elimination with partial pivoting. Returns a
   flutter.h status. */
static int goland_windoff(const goland_model *g, double *omega)
{
    double A[GOLAND_MAXN * 2 * GOLAND_MAXN];   /* [M | K] reduced to [I | M^-1 K] */
    flutter_complex C[GOLAND_MAXN * GOLAND_MAXN], lam[GOLAND_MAXN];
    int n = g->n, w2 = 2 * g->n, i, j, r, st;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            A[i * w2 + j] = g->M[i * n + j];
            A[i * w2 + n + j] = g->K[i * n + j];
        }
    for (j = 0; j < n; ++j) {
        int p = j;
        for (i = j + 1; i < n; ++i)
            if (fabs(A[i * w2 + j]) > fabs(A[p * w2 + j])) p = i;
        for (r = 0; r < w2; ++r) {
            double t = A[j * w2 + r];
            A[j * w2 + r] = A[p * w2 + r];
            A[p * w2 + r] = t;
        }
        for (i = 0; i < n; ++i) {
            double f = A[i * w2 + j] / A[j * w2 + j];
            if (i == j) continue;
            for (r = j; r < w2; ++r) A[i * w2 + r] -= f * A[j * w2 + r];
        }
    }
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            C[i * n + j].re = A[i * w2 + n + j] / A[i * w2 + i];
            C[i * n + j].im = 0.0;
        }
    if ((st = flutter_eigenvalues(n, C, lam)) != FLUTTER_OK) return st;
    for (i = 0; i < n; ++i) {
        double t = sqrt(lam[i].re > 0.0 ? lam[i].re : 0.0);
        for (j = i; j > 0 && omega[j - 1] > t; --j) omega[j] = omega[j - 1];
        omega[j] = t;
    }
    return FLUTTER_OK;
}

#endif /* GOLAND_MODEL_H */
