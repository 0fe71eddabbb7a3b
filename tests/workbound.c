/* Work bounds: every solver, over a deterministic set of hostile inputs,
   stays within the number of aerodynamic evaluations the manual promises
   (or, where it promises none, the bound its code implies, derived below).

   FLUTTER_AERO_HOOK(k) records every evaluation (one C(k), one section
   callback or one Q(k)) with its k. A call's count E is checked against a
   bound B computed from the call's inputs and from what it returned; the
   program prints, per function, the calls made, the worst E and the worst
   E/B, and exits 1 if any E > B.

   Notation: N = k_points, I = max_iter, P = v_points, n = modes, C = the
   crossings the call refined (from the matching *_crossings call, which
   runs the identical sweep), G = the k_points grid k_j.

   Bounds (from flutter.h):
     flutter_coefficients          1.
     flutter_k_method, _crossings  (N + 1) + W (2 (I + 1) + 62) 2 (the
                                   manual), W the intervals the sweep
                                   tries, W <= 2 (G - 1) (an interval whose
                                   sign change is a branch swap is split,
                                   at one new grid point): per interval and
                                   branch a sign change refined by Brent (at
                                   most I evaluations, then one at its root)
                                   or a hidden pair of crossings (a golden-
                                   section extremum search of at most 62,
                                   then two Brent refinements). The sweep
                                   evaluates each grid point at most once
                                   ("no point is evaluated twice"): checked
                                   separately, as "grid repeats".
     flutter_vg_table              exactly N + 1.
     flutter_sdof                  (N + 1) + (I + 1) S, S = sign changes of
                                   k [Im m_alpha - g (inertia + Re m_alpha)]
                                   on G (Brent, then one
                                   evaluation at its root).
     flutter_p, flutter_p_method   0 (polynomial aerodynamics, no C(k)).
     flutter_pk                    3 I (each mode iterates at most I times,
                                   one evaluation per iteration; a mode
                                   that met the other's root once more).
     flutter_pk_table              3 I + (n - 1) 520 (4 I) for n speeds: each
                                   step walked in sub-steps halved down to
                                   1/256 and doubled back (520 trials at
                                   most), a trial two modes and at most two
                                   re-solves of a shared root.
     flutter_pk_method             I (2 + 4 A) + 2 (I + 3 + I (I + 1)):
                                   the two modes at v_min, then four per
                                   attempted step, A <= 3 P + 9 attempts (a
                                   rejected step shrinks to at most 0.7 of
                                   itself, 1..32 grid steps, an accepted one
                                   at most doubles it and advances at least
                                   one grid step: at most 1.94 P + 8
                                   rejections; one more where the K onset is
                                   not confirmed on arrival);
                                   at the bracketing step, per mode, the
                                   K-method refinement (2 roots + Brent + 1)
                                   and, if that misses, Brent on V whose
                                   every step (and the final one) is a p-k
                                   iteration of at most I evaluations;
                                   with Theodorsen's aerodynamics, a K-method
                                   solve first (its bound), a second for the
                                   landmarks where its onset is not
                                   confirmed, and at most 8 landmark trials
                                   of 4 I.
     flutter_match_point,          at most I inner solves (K-method or
     flutter_sdof_match_point      one-DOF), each starting with the one
                                   evaluation at exactly k_max: the stream
                                   is split there and each solve checked
                                   as above, with C <= 2 (G - 1) (K) or
                                   S <= G - 1 (one-DOF).
     flutter_boundary              n altitudes, I solves each.
     flutter_altitude_for_*        (92 scan points + I Brent steps + 1)
                                   match points of at most I solves each.
     flutter_modal_aero            1.
     flutter_modal_k_method,       (N + 1) + W n (2 (I + 1) + 62), W <= N
       _k_crossings                accepted intervals, as the section's.
     flutter_modal_vg_table        exactly N + 1.
     flutter_modal_pk              2 n I (a mode that met another's root
                                   once more).
     flutter_modal_pk_method,      3 + n (I + 1) + A (n^2 I + n) + C (I + 3 +
       _pk_crossings               (I + 1) I): the divergence (three Q), the
                                   modes and their shapes at v_min, then A <=
                                   2 P + 4 attempted steps of n modes, each
                                   with at most n (n - 1) re-solves of a
                                   shared root, and a shape per mode; per
                                   crossing the K refinement (2 + I + 1) and,
                                   if that misses, Brent on U whose every
                                   step is a p-k iteration of at most I.

   Build and run from the repository root (mk/reliability.mk, workbound):
     cc -std=c99 -O2 tests/workbound.c -o build/rel/workbound -lm && build/rel/workbound */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WB_MAXREC (1u << 22)
static double *wb_k;            /* the k of every evaluation of the current call */
static unsigned long wb_n;      /* evaluations of the current call */
static int wb_quiet;            /* inside our own callbacks: not the call's work */
static void wb_hook(double k)
{
    if (wb_quiet) return;
    if (wb_n < WB_MAXREC) wb_k[wb_n] = k;
    ++wb_n;
}
#define FLUTTER_AERO_HOOK(k) wb_hook(k)
#define FLUTTER_IMPLEMENTATION
#include "../flutter.h"

/* ------------------------------------------------------------------------ */
/* Tally                                                                    */
/* ------------------------------------------------------------------------ */

typedef struct wb_stat {
    const char *name;
    unsigned long calls, worst_e, worst_b, fails, repeats;
    double worst_ratio;
    int status_seen[10];
} wb_stat;

enum {
    F_COEF, F_K, F_KC, F_VG, F_SDOF, F_P, F_PM, F_PK, F_PKT, F_PKM, F_MATCH, F_SMATCH, F_BOUND, F_ALTV,
    F_ALTM, F_MAERO, F_MK, F_MKC, F_MVG, F_MPK, F_MPKM, F_MPKC, F_COUNT
};
static wb_stat W[F_COUNT] = {
    { "flutter_coefficients", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_k_method", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_k_crossings", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_vg_table", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_sdof", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_p", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_p_method", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_pk", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_pk_table", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_pk_method", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_match_point", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_sdof_match_point", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_boundary", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_altitude_for_speed", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_altitude_for_mach", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_modal_aero", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_modal_k_method", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_modal_k_crossings", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_modal_vg_table", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_modal_pk", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_modal_pk_method", 0, 0, 0, 0, 0, 0.0, { 0 } },
    { "flutter_modal_pk_crossings", 0, 0, 0, 0, 0, 0.0, { 0 } },
};
static int wb_failures;
static char wb_case[256];   /* the current input, for the failure report */

static void wb_start(void) { wb_n = 0; }

/* E = wb_n against B; exact: E must equal B. */
static void wb_check(int f, int status, double B, int exact)
{
    wb_stat *s = &W[f];
    double ratio = B > 0.0 ? (double)wb_n / B : (wb_n ? HUGE_VAL : 0.0);
    ++s->calls;
    if (status >= -7 && status <= 1) s->status_seen[status + 7]++;
    if (ratio > s->worst_ratio || (s->calls == 1)) {
        s->worst_ratio = ratio;
        s->worst_e = wb_n;
        s->worst_b = (unsigned long)B;
    }
    if ((double)wb_n > B || (exact && status == FLUTTER_OK && (double)wb_n != B)) {
        ++s->fails;
        ++wb_failures;
        if (s->fails <= 5)
            printf("FAIL %s: %lu evaluations, bound %.0f%s (status %d) at %s\n", s->name, wb_n, B,
                   exact ? " exactly" : "", status, wb_case);
    }
}

/* ------------------------------------------------------------------------ */
/* The k grid, rebuilt exactly as the library builds it                     */
/* ------------------------------------------------------------------------ */

typedef struct wb_opts { int N, I, P; double kmin, kmax, vmin, vmax; } wb_opts;

static void wb_resolve(const flutter_options *o, wb_opts *r)
{
    r->N = o && o->k_points ? o->k_points : 200;
    r->I = o && o->max_iter ? o->max_iter : 200;
    r->P = o && o->v_points ? o->v_points : 200;
    r->kmin = o && o->k_min != 0.0 ? o->k_min : 0.001;
    r->kmax = o && o->k_max != 0.0 ? o->k_max : 1.0;
    r->vmin = o && o->v_min != 0.0 ? o->v_min : 0.05;
    r->vmax = o && o->v_max != 0.0 ? o->v_max : 10.0;
}

static double *wb_grid;
static int wb_grid_n = -1;
static double wb_grid_kmin, wb_grid_kmax;

static void wb_make_grid(const wb_opts *r)
{
    double lmax, step;
    int j;
    if (wb_grid_n == r->N && wb_grid_kmin == r->kmin && wb_grid_kmax == r->kmax) return;
    wb_grid = (double *)realloc(wb_grid, (size_t)(r->N + 1) * sizeof *wb_grid);
    if (!wb_grid) { printf("FAIL out of memory\n"); exit(1); }
    lmax = log(r->kmax);
    step = (log(r->kmin) - lmax) / (double)r->N;
    for (j = 0; j <= r->N; ++j)
        wb_grid[j] = j == 0 ? r->kmax : j == r->N ? r->kmin : exp(lmax + step * (double)j);
    wb_grid_n = r->N;
    wb_grid_kmin = r->kmin;
    wb_grid_kmax = r->kmax;
}

/* Index of k in the (falling) grid, or -1. */
static int wb_grid_index(double k)
{
    int lo = 0, hi = wb_grid_n;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        if (wb_grid[mid] == k) return mid;
        if (wb_grid[mid] > k) lo = mid + 1;
        else hi = mid - 1;
    }
    return -1;
}

/* Grid evaluations in wb_k[from, to): their count, and whether any grid
   point was evaluated twice. */
static unsigned char *wb_seen;
static unsigned long wb_grid_evals(unsigned long from, unsigned long to, int *repeat)
{
    unsigned long i, g = 0;
    wb_seen = (unsigned char *)realloc(wb_seen, (size_t)wb_grid_n + 1);
    if (!wb_seen) { printf("FAIL out of memory\n"); exit(1); }
    memset(wb_seen, 0, (size_t)wb_grid_n + 1);
    *repeat = 0;
    for (i = from; i < to && i < WB_MAXREC; ++i) {
        int j = wb_grid_index(wb_k[i]);
        if (j < 0) continue;
        if (wb_seen[j]) *repeat = 1;
        wb_seen[j] = 1;
        ++g;
    }
    return g;
}

/* The K-method's evaluations beyond its grid points, per accepted interval:
   for each of its two branches a sign change refined by Brent (I, then one
   at its root) or a hidden pair (an extremum search of at most 62
   evaluations, then two Brent refinements). */
#define WB_K_PER_INTERVAL(I) (2.0 * (2.0 * ((double)(I) + 1.0) + 62.0))

/* The stream of a composite call split into its inner solves, each of which
   starts with the evaluation at exactly k_max; each solve must keep to the
   K-method (or one-DOF) sweep bound with C <= 2 (G - 1) (or S <= G - 1).
   Returns the number of solves, or -1 (and reports) on a violation. */
static long wb_segments(int f, int sdof, const wb_opts *r)
{
    unsigned long i, start = 0, n = wb_n < WB_MAXREC ? wb_n : WB_MAXREC;
    long solves = 0;
    int bad = 0;
    wb_make_grid(r);
    for (i = 0; i <= n; ++i) {
        if (i == n || (i > 0 && wb_k[i] == r->kmax)) {
            int rep;
            unsigned long g = wb_grid_evals(start, i, &rep), e = i - start;
            double per = sdof ? (double)r->I + 1.0 : WB_K_PER_INTERVAL(r->I);
            double B = (double)(r->N + 1) + per * (g > 0 ? 2.0 * (double)(g - 1) : 0.0);
            if (e && (g > (unsigned long)r->N + 1 || (double)e > B)) bad = 1;
            if (rep) ++W[f].repeats;
            if (e) ++solves;
            start = i;
        }
    }
    if (bad) {
        ++W[f].fails;
        ++wb_failures;
        if (W[f].fails <= 5) printf("FAIL %s: an inner solve exceeds its sweep bound at %s\n", W[f].name, wb_case);
        return -1;
    }
    return solves;
}

/* A composite call's total: solves inner solves, each within the sweep
   bound with C <= 2 N (K-method) or S <= N (one-DOF). */
static double wb_solves_bound(int solves, const wb_opts *r, int sdof)
{
    double per = sdof ? (double)r->I + 1.0 : WB_K_PER_INTERVAL(r->I);
    return (double)solves * ((double)(r->N + 1) + per * 2.0 * (double)r->N);
}

/* ------------------------------------------------------------------------ */
/* Inputs                                                                   */
/* ------------------------------------------------------------------------ */

#define WB_NSEC 14
static const flutter_section SEC[WB_NSEC] = {
    { -0.2, -0.1, 20.0, 0.24, 0.4 },          /* the text's exercise */
    { 0.2, 0.4, 10.0, 0.15, 1.1 },            /* hump_mu10 */
    { 0.1, 0.3, 5.0, 0.3, 1.15 },             /* hump_mu5 */
    { -0.4, -0.2, 3.0, 0.25, 0.2 },           /* low mu */
    { -0.3, 0.0, 2000.0, 0.3, 0.5 },          /* huge mu */
    { -0.2, -0.1, 20.0, 0.01 + 1e-12, 0.4 },  /* mass matrix nearly singular */
    { -0.2, -0.1, 20.0, 0.24, 0.0 },          /* sigma = 0 */
    { -0.2, -0.2, 20.0, 0.24, 0.6 },          /* x = 0: decoupled */
    { -0.2, -0.1, 20.0, 0.24, 0.9899 },       /* sigma near the coupled pitch frequency */
    { -0.8, -0.7, 50.0, 0.4, 0.3 },           /* elastic axis far forward */
    { 0.5, 0.9, 15.0, 0.5, 0.8 },             /* elastic axis aft */
    { -0.2, -0.1, 0.5, 0.24, 1.9 },           /* tiny mass ratio, high sigma */
    { -0.2, -0.1, 20.0, 0.24, 1e-9 },         /* almost no plunge stiffness */
    { 0.0, 0.45, 8.0, 0.21, 1.0 },            /* sigma = 1 */
};

/* A section callback: Theodorsen through the library (not counted: the
   library's own hook already counted this evaluation), failing or NaN from
   a given call on. */
typedef struct wb_cb { double a; int fail_at, nan_at, calls; } wb_cb;
static int wb_aero(void *user, double k, double mach, flutter_complex c[4])
{
    wb_cb *u = (wb_cb *)user;
    flutter_options o;
    int st;
    (void)mach;
    ++u->calls;
    if (u->fail_at && u->calls >= u->fail_at) return 1;
    memset(&o, 0, sizeof o);
    wb_quiet = 1;
    st = flutter_coefficients(u->a, k, &o, c);
    wb_quiet = 0;
    if (st != FLUTTER_OK) return 1;
    if (u->nan_at && u->calls >= u->nan_at) c[2].im = (double)NAN;
    return 0;
}

#define WB_NOPT 22
static wb_cb wb_cbdata;
static void wb_option(int i, flutter_options *o, double a)
{
    memset(o, 0, sizeof *o);
    switch (i) {
    case 0: break;                                          /* defaults */
    case 1: o->max_iter = 1; break;
    case 2: o->max_iter = 2; o->k_points = 17; break;
    case 3: o->max_iter = 3; o->tol = 1e-15; break;
    case 4: o->tol = 1e-15; o->k_points = 1000; o->v_points = 400; break;
    case 5: o->tol = 1e-3; o->k_points = 2; o->v_points = 2; break;
    case 6: o->k_points = 3; o->v_points = 3; o->max_iter = 5; break;
    case 7: o->k_min = 1e-6; o->k_max = 1e3; o->k_points = 500; break;
    case 8: o->k_min = 0.29; o->k_max = 0.31; o->k_points = 50; break;
    case 9: o->g = 0.002; break;
    case 10: o->g = 0.05; o->max_iter = 7; break;
    case 11: o->g = -0.01; o->k_points = 64; break;
    case 12: o->theodorsen = FLUTTER_THEODORSEN_APPROX; o->v_min = 0.5; o->v_max = 40.0; o->v_points = 300; break;
    case 13: o->compressibility = FLUTTER_PRANDTL_GLAUERT; o->mach = 0.5; break;
    case 14: o->compressibility = FLUTTER_PRANDTL_GLAUERT; o->mach = 0.95; o->max_iter = 4; break;
    case 15: o->v_min = 1e-3; o->v_max = 1e3; o->v_points = 100; break;
    case 16: o->v_min = 2.0; o->v_max = 2.5; o->v_points = 2; o->max_iter = 2; break;
    case 17: o->k_points = 100; o->v_points = 50; o->max_iter = 20; o->tol = 1e-6; break;
    case 18: wb_cbdata.a = a; wb_cbdata.fail_at = 0; wb_cbdata.nan_at = 0; wb_cbdata.calls = 0;
        o->aero = wb_aero; o->aero_user = &wb_cbdata; break;
    case 19: wb_cbdata.a = a; wb_cbdata.fail_at = 37; wb_cbdata.nan_at = 0; wb_cbdata.calls = 0;
        o->aero = wb_aero; o->aero_user = &wb_cbdata; break;
    case 20: wb_cbdata.a = a; wb_cbdata.fail_at = 0; wb_cbdata.nan_at = 120; wb_cbdata.calls = 0;
        o->aero = wb_aero; o->aero_user = &wb_cbdata; break;
    default: o->k_points = 100000; o->max_iter = 10000; o->v_points = 5; break;   /* the largest grid */
    }
}
static void wb_reset_cb(void) { wb_cbdata.calls = 0; }

/* ------------------------------------------------------------------------ */
/* The section solvers                                                      */
/* ------------------------------------------------------------------------ */

static flutter_point wb_pts[64];

/* Crossings of the K-method sweep (-1 if the call fails). */
static int wb_crossings(const flutter_section *s, const flutter_options *o)
{
    int count = 0, st;
    unsigned long save = wb_n;
    wb_quiet = 1;
    wb_reset_cb();
    st = flutter_k_crossings(s, o, wb_pts, 64, &count);
    wb_quiet = 0;
    wb_n = save;
    return (st == FLUTTER_OK || st == FLUTTER_NO_FLUTTER || st == FLUTTER_ESIZE) ? count : -1;
}

static void wb_kmethod(int f, const flutter_section *s, const flutter_options *o)
{
    wb_opts r;
    int C, st, rep;
    unsigned long g;
    double B;
    flutter_point p;
    wb_resolve(o, &r);
    C = wb_crossings(s, o);
    wb_reset_cb();
    wb_start();
    if (f == F_K) st = flutter_k_method(s, o, &p);
    else {
        int count;
        st = flutter_k_crossings(s, o, wb_pts, 64, &count);
    }
    wb_make_grid(&r);
    g = wb_grid_evals(0, wb_n, &rep);
    if (rep) {
        ++W[f].repeats;
        ++wb_failures;
        printf("FAIL %s: a grid point evaluated twice at %s\n", W[f].name, wb_case);
    }
    /* R, the sign changes refined: the crossings reported plus the branch
       swaps the root check rejected, which the caller cannot see; two per
       interval walked at most */
    (void)C;
    C = g > 0 ? (int)(2 * (g - 1)) : 0;   /* intervals tried: accepted, or refined and then split */
    B = (double)(r.N + 1) + WB_K_PER_INTERVAL(r.I) * (double)C;
    wb_check(f, st, B, 0);
}

static void wb_sections(void)
{
    int i, j;
    static flutter_vg_point rows[100001];
    for (i = 0; i < WB_NSEC; ++i)
        for (j = 0; j < WB_NOPT; ++j) {
            const flutter_section *s = &SEC[i];
            flutter_options o;
            wb_opts r;
            int st, count, n;
            wb_option(j, &o, s->a);
            wb_resolve(&o, &r);
            snprintf(wb_case, sizeof wb_case, "section %d, options %d", i, j);
            /* coefficients */
            {
                flutter_complex c[4];
                wb_reset_cb();
                wb_start();
                st = flutter_coefficients(s->a, 0.3, &o, c);
                wb_check(F_COEF, st, 1.0, 1);
            }
            if (j != WB_NOPT - 1 || i < 2) {      /* the 1e5 grid on two sections only */
                wb_kmethod(F_K, s, &o);
                wb_kmethod(F_KC, s, &o);
                wb_reset_cb();
                wb_start();
                st = flutter_vg_table(s, &o, rows, 100001, &count);
                wb_check(F_VG, st, (double)(r.N + 1), 1);
            }
            /* one-DOF: the section's inertia mu r2, and a sdof-prone one */
            for (n = 0; n < 2; ++n) {
                double a = n ? -0.8 : s->a, inertia = n ? 3000.0 : s->mu * s->r2;
                flutter_options os = o;
                flutter_point p;
                int S = 0, jj;
                double fprev = 0.0;
                if (n) { os.k_min = 1e-4; os.k_max = 0.2; if (os.k_points == 100000) os.k_points = 2000; }
                wb_resolve(&os, &r);
                wb_make_grid(&r);
                /* sign changes of k [Im m_alpha - g (inertia + Re m_alpha)] on
                   the grid (outside the count) */
                wb_quiet = 1;
                for (jj = 0; jj <= r.N; ++jj) {
                    flutter_complex c[4];
                    double fk;
                    flutter_options oc = os;
                    wb_cbdata.calls = 0;
                    oc.aero = NULL;      /* the callback's own coefficients equal these */
                    if (flutter_coefficients(a, wb_grid[jj], &oc, c) != FLUTTER_OK) break;
                    fk = wb_grid[jj] * (c[3].im - os.g * (inertia + c[3].re));
                    if (jj > 0 && (fk < 0.0) != (fprev < 0.0)) ++S;
                    fprev = fk;
                }
                wb_quiet = 0;
                wb_reset_cb();
                wb_start();
                st = flutter_sdof(a, inertia, &os, &p);
                wb_check(F_SDOF, st, (double)(r.N + 1) + ((double)r.I + 1.0) * (double)S, 0);
            }
            wb_resolve(&o, &r);
            if (j == WB_NOPT - 1) continue;
            /* p-method: polynomial, no evaluations */
            {
                flutter_complex roots[4];
                flutter_point p;
                wb_start();
                st = flutter_p(s, 2.0, &o, roots);
                wb_check(F_P, st, 0.0, 0);
                wb_start();
                st = flutter_p_method(s, &o, &p);
                wb_check(F_PM, st, 0.0, 0);
            }
            /* p-k */
            {
                static const double V[6] = { 0.05, 0.5, 1.0, 2.0, 2.2, 8.0 };
                flutter_mode modes[12];
                flutter_point p;
                double I = (double)r.I, A = 3.0 * (double)r.P + 9.0;
                for (n = 0; n < 6; ++n) {
                    wb_reset_cb();
                    wb_start();
                    st = flutter_pk(s, V[n], &o, modes);
                    wb_check(F_PK, st, 3.0 * I, 0);
                }
                wb_reset_cb();
                wb_start();
                st = flutter_pk_table(s, &o, V, 6, modes);
                wb_check(F_PKT, st, 3.0 * I + 5.0 * 520.0 * 4.0 * I, 0);
                wb_reset_cb();
                wb_start();
                st = flutter_pk_method(s, &o, &p);
                wb_check(F_PKM, st,
                         I * (2.0 + 4.0 * A) + 2.0 * (I + 3.0 + I * (I + 1.0)) + 8.0 * 4.0 * I
                             + 2.0 * ((double)(r.N + 1) + WB_K_PER_INTERVAL(r.I) * 2.0 * (double)r.N), 0);
            }
        }
}

/* ------------------------------------------------------------------------ */
/* Flight conditions                                                        */
/* ------------------------------------------------------------------------ */

static void wb_flight(void)
{
    int i, j;
    for (i = 0; i < WB_NSEC; ++i)
        for (j = 0; j < WB_NOPT - 1; j += (i < 3 ? 1 : 3)) {
            const flutter_section *s = &SEC[i];
            flutter_options o;
            flutter_wing w;
            flutter_match m, mb[3];
            wb_opts r;
            long solves;
            int st;
            static const double alt[3] = { 0.0, 6000.0, 12000.0 };
            double rho = 1.225, b = 0.5, wa = 50.0;
            if (j == 7) continue;     /* k up to 1e3: not a flight case, and slow through 92 altitudes */
            wb_option(j, &o, s->a);
            wb_resolve(&o, &r);
            snprintf(wb_case, sizeof wb_case, "wing from section %d, options %d", i, j);
            w.b = b;
            w.m = s->mu * 3.14159265358979323846 * rho * b * b;
            w.I_p = w.m * s->r2 * b * b;
            w.a = s->a;
            w.e = s->e;
            w.omega_alpha = wa;
            w.omega_h = s->sigma * wa;
            wb_reset_cb();
            wb_start();
            st = flutter_match_point(&w, 3000.0, &o, &m);
            solves = wb_segments(F_MATCH, 0, &r);
            wb_check(F_MATCH, st, wb_solves_bound(r.I, &r, 0), 0);
            if (solves > r.I) {
                ++wb_failures;
                printf("FAIL flutter_match_point: %ld solves, max_iter %d, at %s\n", solves, r.I, wb_case);
            }
            {
                flutter_wing ws = w;
                flutter_options os = o;
                ws.a = -0.8; ws.e = -0.7;
                ws.I_p = 3000.0 * 3.14159265358979323846 * 0.909 * b * b * b * b;
                ws.omega_alpha = 10.0;
                os.k_min = 1e-4; os.k_max = 0.2;
                wb_resolve(&os, &r);
                wb_reset_cb();
                wb_start();
                st = flutter_sdof_match_point(&ws, 3000.0, &os, &m);
                solves = wb_segments(F_SMATCH, 1, &r);
                wb_check(F_SMATCH, st, wb_solves_bound(r.I, &r, 1), 0);
                if (solves > r.I) {
                    ++wb_failures;
                    printf("FAIL flutter_sdof_match_point: %ld solves, max_iter %d, at %s\n", solves, r.I, wb_case);
                }
                wb_resolve(&o, &r);
            }
            wb_reset_cb();
            wb_start();
            st = flutter_boundary(&w, alt, 3, &o, mb);
            solves = wb_segments(F_BOUND, 0, &r);
            wb_check(F_BOUND, st, wb_solves_bound(3 * r.I, &r, 0), 0);
            if (solves > 3L * r.I) {
                ++wb_failures;
                printf("FAIL flutter_boundary: %ld solves, bound %d, at %s\n", solves, 3 * r.I, wb_case);
            }
            if (i < 2 && (j == 0 || j == 2 || j == 9 || j == 13 || j == 19)) {
                double target = 2.0 * b * wa;   /* V = 2 b w_alpha: some altitude gives it */
                wb_reset_cb();
                wb_start();
                st = flutter_altitude_for_speed(&w, target, &o, &m);
                solves = wb_segments(F_ALTV, 0, &r);
                wb_check(F_ALTV, st, wb_solves_bound((92 + r.I + 1) * r.I, &r, 0), 0);
                if (solves > (92L + r.I + 1L) * r.I) {
                    ++wb_failures;
                    printf("FAIL flutter_altitude_for_speed: %ld solves at %s\n", solves, wb_case);
                }
                wb_reset_cb();
                wb_start();
                st = flutter_altitude_for_mach(&w, 0.3, &o, &m);
                solves = wb_segments(F_ALTM, 0, &r);
                wb_check(F_ALTM, st, wb_solves_bound((92 + r.I + 1) * r.I, &r, 0), 0);
                if (solves > (92L + r.I + 1L) * r.I) {
                    ++wb_failures;
                    printf("FAIL flutter_altitude_for_mach: %ld solves at %s\n", solves, wb_case);
                }
            }
        }
}

/* ------------------------------------------------------------------------ */
/* Modal systems                                                            */
/* ------------------------------------------------------------------------ */

#define WB_PI 3.14159265358979323846
typedef struct wb_modal {
    int n, fail_at, nan_at, calls;
    double a, zeta;
    double M[256], K[256];
    flutter_modal sys;
} wb_modal;

static int wb_modal_Q(void *user, double k, double mach, flutter_complex *Q)
{
    wb_modal *u = (wb_modal *)user;
    flutter_options o;
    flutter_complex c[4];
    double f = 2.0 * WB_PI * k * k;
    int n = u->n, i, st;
    (void)mach;
    ++u->calls;
    if (u->fail_at && u->calls >= u->fail_at) return 1;
    for (i = 0; i < n * n; ++i) { Q[i].re = 0.0; Q[i].im = 0.0; }
    memset(&o, 0, sizeof o);
    if (k > 0.0) {
        wb_quiet = 1;
        st = flutter_coefficients(u->a, k, &o, c);
        wb_quiet = 0;
        if (st != FLUTTER_OK) return 1;
        Q[0].re = f * c[0].re; Q[0].im = f * c[0].im;
        Q[1].re = f * c[1].re; Q[1].im = f * c[1].im;
        Q[n].re = f * c[2].re; Q[n].im = f * c[2].im;
        Q[n + 1].re = f * c[3].re; Q[n + 1].im = f * c[3].im;
    } else {
        Q[1].re = -4.0 * WB_PI;
        Q[n + 1].re = 2.0 * WB_PI * (1.0 + 2.0 * u->a);
    }
    for (i = 2; i < n; ++i) Q[i * n + i].im = -2.0 * WB_PI * u->zeta * k;
    if (u->nan_at && u->calls >= u->nan_at) Q[n * n - 1].re = (double)NAN;
    return 0;
}

static void wb_modal_build(wb_modal *u, const flutter_section *s, int n)
{
    double m = s->mu * WB_PI, x = s->e - s->a, Ip = m * s->r2;
    int i;
    memset(u, 0, sizeof *u);
    u->n = n;
    u->a = s->a;
    u->zeta = 0.05;
    u->M[0] = m; u->M[1] = u->M[n] = m * x; u->M[n + 1] = Ip;
    u->K[0] = m * s->sigma * s->sigma; u->K[n + 1] = Ip;
    if (!(u->K[0] > 0.0)) u->K[0] = 1e-6 * Ip;
    for (i = 2; i < n; ++i) {
        u->M[i * n + i] = m * (1.0 + 0.1 * i);
        u->K[i * n + i] = u->M[i * n + i] * (double)(i * i);
    }
    u->sys.n = n;
    u->sys.mass = u->M;
    u->sys.stiffness = u->K;
    u->sys.b = 1.0;
    u->sys.rho = 1.0;
    u->sys.aero = wb_modal_Q;
    u->sys.aero_user = u;
}

static int wb_modal_crossings(wb_modal *u, const flutter_options *o, int pk)
{
    static flutter_modal_point pts[64];
    int count = 0, st;
    unsigned long save = wb_n;
    wb_quiet = 1;
    u->calls = 0;
    st = pk ? flutter_modal_pk_crossings(&u->sys, o, pts, 64, &count) : flutter_modal_k_crossings(&u->sys, o, pts, 64, &count);
    wb_quiet = 0;
    wb_n = save;
    return (st == FLUTTER_OK || st == FLUTTER_NO_FLUTTER || st == FLUTTER_ESIZE) ? count : -1;
}

static flutter_modal_point *wb_modal_pts(void)
{
    static flutter_modal_point pts[64];
    return pts;
}

static void wb_modals(void)
{
    static wb_modal u;
    static flutter_modal_vg_point rows[1001];
    int i, j, nm;
    for (nm = 0; nm < 3; ++nm) {
        int n = nm == 0 ? 1 : nm == 1 ? 2 : 16;
        for (i = 0; i < WB_NSEC; i += (n == 16 ? 4 : 1))
            for (j = 0; j < 18; j += (n == 16 ? 3 : 1)) {
                flutter_options o;
                wb_opts r;
                flutter_modal_point p;
                flutter_mode modes[16];
                flutter_complex Q[256];
                int st, C, count, f;
                double I, P;
                if (n == 1 && i > 0) break;
                wb_modal_build(&u, &SEC[i], n == 1 ? 2 : n);
                if (n == 1) { u.n = 1; u.sys.n = 1; u.M[0] = 1.0; u.K[0] = 1.0; u.M[1] = u.K[1] = 0.0; }
                wb_option(j, &o, SEC[i].a);
                if (o.v_min == 0.0 || j == 12 || j == 15) { o.v_min = 1.0; o.v_max = 12.0; }
                if (o.k_points > 1000) o.k_points = 1000;
                if (o.v_points > 100 && n == 16) o.v_points = 100;
                if (j == 1 || j == 2 || j == 3) u.fail_at = 0;
                if (j == 5) u.fail_at = 60;
                if (j == 6) u.nan_at = 30;
                wb_resolve(&o, &r);
                I = (double)r.I;
                P = (double)r.P;
                snprintf(wb_case, sizeof wb_case, "modal n = %d from section %d, options %d", n, i, j);
                u.calls = 0;
                wb_start();
                st = flutter_modal_aero(&u.sys, 0.3, Q);
                wb_check(F_MAERO, st, 1.0, 1);
                for (f = 0; f < 2; ++f) {
                    /* the sign changes refined, crossings or rejected swaps:
                       every interval, every mode at most */
                    C = r.N * n;
                    u.calls = 0;
                    wb_start();
                    st = f ? flutter_modal_k_crossings(&u.sys, &o, wb_modal_pts(), 64, &count) : flutter_modal_k_method(&u.sys, &o, &p);
                    wb_check(f ? F_MKC : F_MK, st, (double)(r.N + 1) + (2.0 * (I + 1.0) + 62.0) * (double)C, 0);
                }
                u.calls = 0;
                wb_start();
                st = flutter_modal_vg_table(&u.sys, &o, rows, 1001, &count);
                wb_check(F_MVG, st, (double)(r.N + 1), 1);
                u.calls = 0;
                wb_start();
                st = flutter_modal_pk(&u.sys, 1.5, &o, modes);
                wb_check(F_MPK, st, (double)n * 2.0 * I, 0);
                for (f = 0; f < 2; ++f) {
                    C = wb_modal_crossings(&u, &o, 1);
                    if (C < 0) C = (int)(P + 1.0) * n;   /* a failed sweep: at most one crossing per mode per step */
                    u.calls = 0;
                    wb_start();
                    st = f ? flutter_modal_pk_crossings(&u.sys, &o, wb_modal_pts(), 64, &count) : flutter_modal_pk_method(&u.sys, &o, &p);
                    wb_check(f ? F_MPKC : F_MPKM, st,
                             3.0 + (double)n * (I + 1.0) + (2.0 * P + 4.0) * ((double)(n * n) * I + (double)n)
                                 + (double)C * (I + 3.0 + (I + 1.0) * I), 0);
                }
            }
    }
}

int main(void)
{
    int f, b;
    static const char *sn[9] = { "EUNSTABLE", "ERANGE", "ESUPERSONIC", "ECALLBACK", "ESIZE", "ENOCONV", "EINVAL", "OK",
                                 "NO_FLUTTER" };
    wb_k = (double *)malloc(WB_MAXREC * sizeof *wb_k);
    if (!wb_k) { printf("FAIL out of memory\n"); return 1; }
    wb_sections();
    wb_flight();
    wb_modals();
    printf("%-28s %6s %10s %12s %9s  %s\n", "function", "calls", "worst E", "its bound", "E/bound", "statuses seen");
    for (f = 0; f < F_COUNT; ++f) {
        const wb_stat *s = &W[f];
        printf("%-28s %6lu %10lu %12lu %9.4f ", s->name, s->calls, s->worst_e, s->worst_b, s->worst_ratio);
        for (b = 0; b < 9; ++b)
            if (s->status_seen[b]) printf(" %s:%d", sn[b], s->status_seen[b]);
        if (s->repeats) printf("  (grid repeats: %lu)", s->repeats);
        printf("\n");
    }
    {
        int bad = 0;
        for (f = 0; f < F_COUNT; ++f) bad += W[f].fails > 0 || W[f].repeats > 0;
        if (wb_failures && !bad) bad = 1;
        printf("workbound: %d passed, %d failed\n", F_COUNT - bad, bad);
    }
    free(wb_k);
    free(wb_grid);
    free(wb_seen);
    return wb_failures ? 1 : 0;
}
