/* Property tests (issue 7: "Property tests", "Robust branch following").

   Every number checked here comes from outside the solver under test: an
   identity of the equations (docs/theory.md), a closed form, a second solver
   of the library (a consistency property), or the independent mpmath
   reference tests/ref/props_ref.py -> tests/data/props.txt.

   The random sections: TP_N = 200 draws of a fixed-seed xorshift64 (written
   here, so the run is the same everywhere), uniform in
       a in [-0.5, 0.3], e in [-0.3, 0.3], mu in [5, 100], r2 in [0.1, 0.5],
       sigma in [0.2, 1.5],
   redrawn until r2 - x^2 > 1e-3 r2, x = x_alpha = e - a (docs/theory.md: the
   centre of mass aft of the elastic axis; r2 > x^2 is the positive definite
   mass matrix; the margin keeps the draws away from the singular limit the
   library refuses). About 30 % of the draws have the centre of mass ahead
   of, or barely behind, the elastic axis and no flutter in the range: those
   are skipped where a property needs a flutter point, and each property
   requires that most draws (>= 120 of 200) give one.

   1. K-method and p-k method (tp_k_vs_pk). At a p-k flutter point p = ik
      and the p-k determinant is the K-method's (docs/theory.md, p-k method),
      so for every draw the lowest K-method onset with V inside the p-k
      speed range is the p-k flutter point: V, Omega, k to 1e-10 relative,
      and where the K-method has none the p-k method finds none. Ranges
      k in [0.001, 20], V in [0.05, 100] (so neither method's range cuts off
      what the other finds); g = 0 and 0.02; exact and approximate C(k).
      Tolerance: both refine a root to the default tol = 1e-12 relative in k
      (Brent on g(k), or on the decay in V), so the two points differ by at
      most ~2e-12 in k, and V = Omega/k moves by |dlnV/dlnk| = O(1) times
      that; 1e-10 leaves a factor 50. Measured: at most 1.3e-12.
   2. V-g table brackets the refined point (tp_vg_bracket). For every draw
      with an onset: exactly one pair of consecutive rows of its branch has
      g - o->g going from < 0 to >= 0 with k_{j-1} >= k_F >= k_j. Linear
      interpolation on g - o->g in ln k (the grid is uniform in ln k) has
      the error of a secant step, |g''| h^2 / (8 |g'|) at most (h the step
      in ln k); with g' and g'' from the table's own first and second
      differences around the pair, the bound is |D2 g| h / (8 |D g|). The
      check allows 3 times it (measured at most 1.5 times at k_points = 200
      and 1.0 at 1000: the bound is asymptotically sharp). V at the
      interpolated point: |D2 V| / 8 + |D V / h| times the k bound, 3 times
      (measured 2.0). V itself need not lie between the two rows' speeds:
      near coalescence V(k) has a minimum inside the step (7 of the draws).
   3. Scaling (tp_scaling). A dimensional wing built from a section at the
      ISA density (m = mu pi rho b^2, I_p = r2 m b^2, omega_h = sigma
      omega_alpha) comes back from flutter_wing_section as the same section
      (1e-14), and its incompressible match point is the nondimensional
      K-method point scaled: U = V b omega_alpha, omega = Omega omega_alpha,
      k, mu, M = U/c, q = rho U^2/2, EAS = U sqrt(rho/1.225) (1e-10: the
      mu the match point forms differs from the section's by rounding, and
      the Brent end point may move by tol). Scaling b by lambda_b (m by
      lambda_b^2, I_p by lambda_b^4: mu and r2 fixed) and omega_h,
      omega_alpha by lambda_w leaves the nondimensional point unchanged and
      scales U by lambda_b lambda_w, omega by lambda_w, q by (lambda_b
      lambda_w)^2. flutter_boundary rows equal the single match points, and
      under Prandtl-Glauert the converged match point is a fixed point:
      M = U/c and the K-method at that M gives U again (1e-9). The inverse
      problem (flutter_altitude_for_speed at the TAS of a known altitude)
      returns that altitude (to 1e-3 m).
   4. Continuity in mu (tp_continuity). For every draw with a flutter point:
      d ln V / d ln mu by central differences with steps 1e-6 and 1e-4 agree
      to 1e-5 (the solver's tol = 1e-12 in k puts noise of ~1e-12/1e-6 =
      1e-6 on the first, truncation is O(1e-8) on the second), and it is
      bounded (|d| <= 10; the draws give -2.1 to 1.1): no jump under a
      1e-6 change. Along paths mu = 5 ... 100 (61 log-spaced points: the
      exercise and every 5th draw) where the point exists throughout, each
      step's change of ln V agrees with the trapezoid rule on the
      derivatives at its ends to 0.04 per unit of ln mu; a step that misses
      is split in 8, at most twice (tp_step_err): a smooth V gains a factor
      64 per split, a jump J keeps J / step. Most steps give below 0.008;
      two paths start near a mu below which the section stops fluttering
      (V -> infinity as mu falls to 4.6), where the first steps need a
      split; after splitting the worst is 0.022.
   5. x = 0 (tp_decoupling). With the centre of mass on the elastic axis the
      mass matrix mu [[1, x], [x, r2]] is diagonal, so in vacuo (no
      aerodynamic terms: an aerodynamics callback returning zero) the
      frequencies are exactly sigma and 1 and g = 0: the V-g table's rows
      at every k, flutter_pk at every speed, and neither method flutters.
      With x != 0 the in-vacuo frequencies are the coupled ones,
      (r2 - x^2) W^2 - r2 (1 + sigma^2) W + sigma^2 r2 = 0, W = Omega^2.
      The aerodynamic coupling does not vanish at x = 0 (l_alpha, m_h carry
      a and C), so x = 0 does not stop flutter (coal_s098_x0 in props.txt
      flutters). In still air (V -> 0 with Theodorsen's aerodynamics) the
      apparent mass stays: det(K - W (M + A_inf)) = 0 with
      A_inf = [[1, -a], [-a, 1/8 + a^2]]; at x = 0 the modes remain coupled
      through -a unless a = 0 too, where W = mu sigma^2/(mu + 1) and
      mu r2/(mu r2 + 1/8) exactly. flutter_pk and flutter_p approach this
      closed form as V^2 (the damping terms, O(V), shift a conservative
      system's frequencies only to second order) and the decay vanishes
      as V.
   6. Sweep density (tp_density). k_points = 50, 200, 1000: the same status,
      the same crossings (count) and the same flutter point to 1e-10 (as in
      1: every bracket is refined to tol). v_points = 50, 200, 1000 for the
      p-k method likewise.
   7. Branch following (tp_branches).
      a. tests/data/props.txt (mpmath, 6000-point continuity, 30 digits):
         hump modes with g_s just below the peak, so that onset and offset
         are 4, 2.5 or 1.5 grid steps apart (one case 1.5 steps of a
         2000-point grid: 0.5 % apart in k), one with g_s just above the
         peak (no crossing), and nearly coalescing frequencies (sigma 0.97
         to 1, x 0 to 0.005, mu = 400: the roots X within 0.9 to 2.2 % of each
         other).
         Every crossing: count, branch, onset/offset, V, Omega, k to 1e-10.
         Since the crossings of each hump case are more than a grid step
         apart, the grid brackets both, and the documented sweep ("the
         crossings it finds are those of the whole grid") must find them.
      b. The documented sweep property itself, on the random draws: the
         crossings flutter_k_crossings reports are the sign changes of the
         full V-g table on the same grid, and a grid 8 times finer finds
         each of them again: at g = 0, 0.01, 0.03. V to 1e-8: a crossing
         where g barely leaves g_s is ill-conditioned (an offset at V = 229
         with k = 0.0048 scatters by 2e-10 in V from grid to grid).
      c. The same with g_s just below (1e-6, 1e-4, 1e-3, 1e-2 relative) each
         local maximum of g that the table shows on a branch: two close
         crossings the full grid brackets by construction.

   Two library bugs these tests found, both fixed in flutter.h 0.6.0 (the
   checks stay, as regression tests):
   A. The K-method's coarse sweep (every 16th grid point, bisected where
      flt_k_doubtful fires) missed a hump whose peak lay between coarse
      points when g_s was close below the peak, although the full grid
      brackets both crossings: props.txt's humphi_d4 and humphi_d2.5
      (a = -0.452, e = -0.231, mu = 28, r2 = 0.345, sigma = 0.732, peak of
      branch 1 g = 1.30374 at k = 0.04916) gave NO_FLUTTER at k_points =
      200, and in 7c 7 of 248 near-peak cases with the crossings more than
      a grid step apart and 55 of 324 with them closer were missed: the
      parabola through the coarse points put the peak at 1.2894, below g_s.
      Now an extremum whose parabolic estimate lies within its curvature
      times h^2 of g_s is subdivided.
   B. flutter_pk_method returned ENOCONV for draw 92 with the approximate
      C(k) (no flutter: the K-method and the exact-C(k) p-k agree): mode 0
      turns aperiodic near V = 4.75, where its fixed point k = 0 repels
      (Im p(k) > k for all small k), and the iteration crept along the
      k = 1e-6 floor of flt_aero_k2. Now a root real to 1e-3 at that floor
      is taken as aperiodic (Im p = 0).

   Runtime: about 0.2 s in the plain -O2 build (1 s under the sanitizers). */

#include <stdarg.h>

#define TP_N 200      /* random sections */
#define TP_CAP 32     /* crossings buffer */

/* ------------------------------------------------------------------------ */
/* Helpers                                                                  */
/* ------------------------------------------------------------------------ */

/* One check with a printf-style description (printed on failure, or with -v). */
static int tp_report(int ok, int line, const char *fmt, ...)
{
    char buf[768];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    return test_report(ok, __FILE__, line, buf);
}

static double tp_rel(double got, double want) { return fabs(got - want) / fabs(want); }

/* Static divergence, incompressible (C(0) = 1 for both C models):
   V_D = sqrt(mu r2 / (1 + 2a)), none (HUGE_VAL) for 1 + 2a <= 0. */
static double tp_vd(const flutter_section *s)
{
    return 1.0 + 2.0 * s->a > 0.0 ? sqrt(s->mu * s->r2 / (1.0 + 2.0 * s->a)) : HUGE_VAL;
}

/* A p-k result that is divergence: at the closed-form V_D, before every K onset at or below vf. */
static int tp_pk_divergence_ok(const flutter_section *s, const flutter_point *pk, double vf)
{
    double vd = tp_vd(s);
    return pk->divergence == 1 && pk->onset == 1 && pk->freq == 0.0 && vd < HUGE_VAL
           && tp_rel(pk->speed, vd) <= 1e-12 && pk->speed <= vf * (1.0 + 1e-12);
}

/* xorshift64 (Marsaglia 2003), 53-bit uniform doubles in [0, 1). */
typedef struct tp_rng { unsigned long long s; } tp_rng;

static double tp_uniform(tp_rng *r, double lo, double hi)
{
    r->s ^= r->s << 13;
    r->s ^= r->s >> 7;
    r->s ^= r->s << 17;
    return lo + (hi - lo) * ((double)(r->s >> 11) * (1.0 / 9007199254740992.0));
}

static flutter_section tp_sec[TP_N];

static void tp_make_draws(void)
{
    tp_rng r;
    int i;
    r.s = 0x9E3779B97F4A7C15ULL;
    for (i = 0; i < TP_N; ++i) {
        flutter_section s;
        do {
            s.a = tp_uniform(&r, -0.5, 0.3);
            s.e = tp_uniform(&r, -0.3, 0.3);
            s.mu = tp_uniform(&r, 5.0, 100.0);
            s.r2 = tp_uniform(&r, 0.1, 0.5);
            s.sigma = tp_uniform(&r, 0.2, 1.5);
        } while (!(s.r2 - (s.e - s.a) * (s.e - s.a) > 1e-3 * s.r2));
        tp_sec[i] = s;
    }
}

#define TP_SEC_FMT "a=%.17g e=%.17g mu=%.17g r2=%.17g sigma=%.17g"
#define TP_SEC_ARGS(s) (s).a, (s).e, (s).mu, (s).r2, (s).sigma

static void tp_options(flutter_options *o)
{
    memset(o, 0, sizeof *o);
}

/* The lowest-speed onset of a crossings list with V in [vlo, vhi], or -1. */
static int tp_lowest_onset(const flutter_point *p, int n, double vlo, double vhi)
{
    int j;
    for (j = 0; j < n && j < TP_CAP; ++j)
        if (p[j].onset && p[j].speed >= vlo && p[j].speed <= vhi) return j;
    return -1;
}

/* Sign changes of g - gs on both branches of a V-g table (rows with a real
   frequency at both ends). */
static int tp_table_crossings(const flutter_vg_point *rows, int n, double gs)
{
    int j, b, c = 0;
    for (b = 0; b < 2; ++b)
        for (j = 1; j < n; ++j)
            if (rows[j - 1].valid[b] && rows[j].valid[b] && (rows[j - 1].g[b] - gs < 0.0) != (rows[j].g[b] - gs < 0.0))
                ++c;
    return c;
}

/* ------------------------------------------------------------------------ */
/* 1. K-method = p-k method                                                 */
/* ------------------------------------------------------------------------ */

static void tp_k_vs_pk(void)
{
    static const double gs[2] = { 0.0, 0.02 };
    int model, ig, i;
    for (model = 0; model < 2; ++model)
        for (ig = 0; ig < 2; ++ig) {
            flutter_options o;
            int flutters = 0, none = 0, skipped = 0;
            double worst = 0.0;
            if (model == FLUTTER_THEODORSEN_APPROX && ig == 1) continue;
            tp_options(&o);
            o.theodorsen = model;
            o.g = gs[ig];
            o.k_max = 20.0;
            o.k_points = 400;
            o.v_max = 100.0;
            o.v_points = 400;
            for (i = 0; i < TP_N; ++i) {
                const flutter_section *s = &tp_sec[i];
                flutter_point pts[TP_CAP], pk;
                int n = 0, sk, sp, b;
                sk = flutter_k_crossings(s, &o, pts, TP_CAP, &n);
                sp = flutter_pk_method(s, &o, &pk);
                if (sk != FLUTTER_OK && sk != FLUTTER_NO_FLUTTER) {
                    ++skipped;   /* EUNSTABLE: the onset lies above k_max */
                    continue;
                }
                b = sk == FLUTTER_OK ? tp_lowest_onset(pts, n, 0.05, o.v_max) : -1;
                if (b < 0) {
                    if (sp == FLUTTER_OK && pk.divergence) {
                        tp_report(tp_pk_divergence_ok(s, &pk, HUGE_VAL) && pk.speed <= o.v_max, __LINE__,
                                  "draw %d C=%d g=%g: K-method no onset, p-k divergence V %.17g, V_D %.17g  " TP_SEC_FMT,
                                  i, model, o.g, pk.speed, tp_vd(s), TP_SEC_ARGS(*s));
                        ++none;
                        continue;
                    }
                    tp_report(sp == FLUTTER_NO_FLUTTER, __LINE__,
                              "draw %d C=%d g=%g: K-method no onset in V range, p-k status %d V %.17g%s  " TP_SEC_FMT,
                              i, model, o.g, sp, sp == FLUTTER_OK ? pk.speed : 0.0,
                              sp == FLUTTER_ENOCONV ? " [bug B of the file header]" : "",
                              TP_SEC_ARGS(*s));
                    ++none;
                    continue;
                }
                ++flutters;
                if (sp == FLUTTER_OK && pk.divergence) {
                    /* the p-k method reports the first instability: divergence before the onset */
                    tp_report(tp_pk_divergence_ok(s, &pk, pts[b].speed), __LINE__,
                              "draw %d C=%d g=%g: p-k divergence V %.17g, V_D %.17g, K-method onset %.17g  " TP_SEC_FMT,
                              i, model, o.g, pk.speed, tp_vd(s), pts[b].speed, TP_SEC_ARGS(*s));
                    continue;
                }
                if (!tp_report(sp == FLUTTER_OK, __LINE__,
                               "draw %d C=%d g=%g: K-method onset V=%.17g, p-k status %d  " TP_SEC_FMT, i, model, o.g,
                               pts[b].speed, sp, TP_SEC_ARGS(*s)))
                    continue;
                {
                    double dv = tp_rel(pk.speed, pts[b].speed), dw = tp_rel(pk.freq, pts[b].freq),
                           dk = tp_rel(pk.k, pts[b].k), d = dv > dw ? dv : dw;
                    if (dk > d) d = dk;
                    if (d > worst) worst = d;
                    tp_report(d <= 1e-10 && pk.onset == 1 && pk.divergence == 0, __LINE__,
                              "draw %d C=%d g=%g: p-k V %.17g Omega %.17g k %.17g, K-method %.17g %.17g %.17g (max rel "
                              "diff %.3g, tol 1e-10)  " TP_SEC_FMT,
                              i, model, o.g, pk.speed, pk.freq, pk.k, pts[b].speed, pts[b].freq, pts[b].k, d,
                              TP_SEC_ARGS(*s));
                }
            }
            tp_report(flutters >= 120 && skipped <= 10, __LINE__,
                      "k vs p-k C=%d g=%g: %d draws flutter, %d none, %d skipped (worst rel diff %.3g)", model, o.g,
                      flutters, none, skipped, worst);
            if (T.verbose)
                printf("     k vs p-k C=%d g=%g: %d flutter, %d none, %d skipped, worst rel diff %.3g\n", model, o.g,
                       flutters, none, skipped, worst);
        }
}

/* ------------------------------------------------------------------------ */
/* 2. The V-g table brackets the refined point                              */
/* ------------------------------------------------------------------------ */

static flutter_vg_point tp_rows[8 * 1000 + 1];

static void tp_vg_bracket(void)
{
    static const int kp[2] = { 200, 1000 };
    static const double gs[2] = { 0.0, 0.02 };
    int ik, ig, i;
    for (ik = 0; ik < 2; ++ik)
        for (ig = 0; ig < 2; ++ig) {
            flutter_options o;
            int flutters = 0;
            double worst_k = 0.0, worst_v = 0.0;
            tp_options(&o);
            o.k_points = kp[ik];
            o.g = gs[ig];
            for (i = 0; i < TP_N; ++i) {
                const flutter_section *s = &tp_sec[i];
                flutter_point f;
                int n = 0, j, hits = 0, b;
                if (flutter_k_method(s, &o, &f) != FLUTTER_OK) continue;
                ++flutters;
                if (!CHECK_STATUS(flutter_vg_table(s, &o, tp_rows, 8 * 1000 + 1, &n), FLUTTER_OK)) continue;
                b = f.branch;
                for (j = 1; j < n; ++j) {
                    const flutter_vg_point *r0 = &tp_rows[j - 1], *r1 = &tp_rows[j];
                    double f0, f1, h, d2g = 0.0, d2v = 0.0, t, u, bound_u, bound_v, err_u, vi, err_v;
                    if (!r0->valid[b] || !r1->valid[b]) continue;
                    f0 = r0->g[b] - o.g;
                    f1 = r1->g[b] - o.g;
                    if (!(f0 < 0.0 && f1 >= 0.0 && r0->k >= f.k && r1->k <= f.k)) continue;
                    ++hits;
                    h = log(r0->k / r1->k);
                    if (j >= 2 && tp_rows[j - 2].valid[b]) {
                        d2g = fabs(tp_rows[j - 2].g[b] - 2.0 * r0->g[b] + r1->g[b]);
                        d2v = fabs(tp_rows[j - 2].speed[b] - 2.0 * r0->speed[b] + r1->speed[b]);
                    }
                    if (j + 1 < n && tp_rows[j + 1].valid[b]) {
                        double a2 = fabs(r0->g[b] - 2.0 * r1->g[b] + tp_rows[j + 1].g[b]);
                        double v2 = fabs(r0->speed[b] - 2.0 * r1->speed[b] + tp_rows[j + 1].speed[b]);
                        if (a2 > d2g) d2g = a2;
                        if (v2 > d2v) d2v = v2;
                    }
                    t = f0 / (f0 - f1);
                    u = log(r0->k) + t * (log(r1->k) - log(r0->k));
                    err_u = fabs(u - log(f.k));
                    bound_u = d2g * h / (8.0 * fabs(f1 - f0));
                    vi = r0->speed[b] + t * (r1->speed[b] - r0->speed[b]);
                    err_v = fabs(vi - f.speed);
                    bound_v = d2v / 8.0 + fabs(r1->speed[b] - r0->speed[b]) / h * bound_u;
                    if (bound_u > 0.0 && err_u / bound_u > worst_k) worst_k = err_u / bound_u;
                    if (bound_v > 0.0 && err_v / bound_v > worst_v) worst_v = err_v / bound_v;
                    tp_report(err_u <= 3.0 * bound_u + 1e-12, __LINE__,
                              "draw %d k_points %d g=%g: interpolated ln k off by %.3g, bound 3 x %.3g  " TP_SEC_FMT, i,
                              o.k_points, o.g, err_u, bound_u, TP_SEC_ARGS(*s));
                    tp_report(err_v <= 3.0 * bound_v + 1e-12 * f.speed, __LINE__,
                              "draw %d k_points %d g=%g: interpolated V %.17g vs %.17g, off by %.3g, bound 3 x %.3g  "
                              TP_SEC_FMT, i, o.k_points, o.g, vi, f.speed, err_v, bound_v, TP_SEC_ARGS(*s));
                }
                tp_report(hits == 1, __LINE__,
                          "draw %d k_points %d g=%g: %d row pairs of branch %d bracket k_F = %.17g (want 1)  "
                          TP_SEC_FMT,
                          i, o.k_points, o.g, hits, b, f.k, TP_SEC_ARGS(*s));
            }
            tp_report(flutters >= 120, __LINE__, "V-g bracket k_points %d g=%g: %d draws flutter", o.k_points, o.g,
                      flutters);
            if (T.verbose)
                printf("     V-g bracket k_points %d g=%g: %d flutter, worst err/bound k %.3g V %.3g\n", o.k_points,
                       o.g, flutters, worst_k, worst_v);
        }
}

/* ------------------------------------------------------------------------ */
/* 3. Dimensional and nondimensional paths; scaling                         */
/* ------------------------------------------------------------------------ */

/* The wing of section s with semichord b, pitch frequency wa, at density rho. */
static flutter_wing tp_wing(const flutter_section *s, double b, double wa, double rho)
{
    flutter_wing w;
    w.b = b;
    w.m = s->mu * 3.14159265358979323846 * rho * b * b;
    w.I_p = s->r2 * w.m * b * b;
    w.a = s->a;
    w.e = s->e;
    w.omega_alpha = wa;
    w.omega_h = s->sigma * wa;
    return w;
}

static void tp_check_match(const char *what, int line, const flutter_match *m, const flutter_point *p,
                           const flutter_wing *w, const flutter_atmosphere *air, double mu)
{
    double U = p->speed * w->b * w->omega_alpha;
    tp_report(tp_rel(m->speed, U) <= 1e-10, line, "%s: U %.17g, V b w_alpha %.17g", what, m->speed, U);
    tp_report(tp_rel(m->omega, p->freq * w->omega_alpha) <= 1e-10, line, "%s: omega %.17g, Omega w_alpha %.17g",
              what, m->omega, p->freq * w->omega_alpha);
    tp_report(tp_rel(m->k, p->k) <= 1e-10, line, "%s: k %.17g vs %.17g", what, m->k, p->k);
    tp_report(tp_rel(m->mu, mu) <= 1e-14, line, "%s: mu %.17g vs %.17g", what, m->mu, mu);
    tp_report(tp_rel(m->mach, m->speed / air->c) <= 1e-14, line, "%s: M %.17g, U/c %.17g", what, m->mach,
              m->speed / air->c);
    tp_report(tp_rel(m->q, 0.5 * air->rho * m->speed * m->speed) <= 1e-14, line, "%s: q %.17g", what, m->q);
    tp_report(tp_rel(m->eas, m->speed * sqrt(air->rho / 1.225)) <= 1e-14, line, "%s: EAS %.17g", what, m->eas);
    tp_report(m->air.rho == air->rho && m->air.c == air->c && m->air.T == air->T && m->air.p == air->p, line,
              "%s: the atmosphere is flutter_isa's", what);
}

static void tp_scaling(void)
{
    static const double alts[4] = { 0.0, 3000.0, 6000.0, 11000.0 };
    /* b w_alpha = 5 m/s times 1, 0.925, 0.87: U = V b w_alpha stays subsonic for V <= 50 */
    static const double lb[3] = { 1.0, 0.37, 2.9 }, lw[3] = { 1.0, 2.5, 0.3 };
    int i, ia, is, done = 0;
    /* every 10th flutter draw, the four altitudes, three scalings */
    for (i = 0; i < TP_N; i += 10) {
        const flutter_section *s = &tp_sec[i];
        flutter_point f0;
        if (flutter_k_method(s, NULL, &f0) != FLUTTER_OK || f0.speed > 50.0) continue;
        ++done;
        for (ia = 0; ia < 4; ++ia) {
            flutter_atmosphere air;
            flutter_match m0, rows[1];
            int have_m0 = 0;
            memset(&m0, 0, sizeof m0);
            if (!CHECK_STATUS(flutter_isa(alts[ia], &air), FLUTTER_OK)) continue;
            for (is = 0; is < 3; ++is) {
                double b = 0.5 * lb[is], wa = 10.0 * lw[is];
                flutter_wing w = tp_wing(s, b, wa, air.rho);
                flutter_section back;
                flutter_point f;
                flutter_match m;
                char what[160];
                snprintf(what, sizeof what, "draw %d h=%g b=%g w_alpha=%g", i, alts[ia], b, wa);
                if (!CHECK_STATUS(flutter_wing_section(&w, air.rho, &back), FLUTTER_OK)) continue;
                tp_report(back.a == s->a && back.e == s->e && tp_rel(back.mu, s->mu) <= 1e-14
                              && tp_rel(back.r2, s->r2) <= 1e-14 && tp_rel(back.sigma, s->sigma) <= 1e-14,
                          __LINE__, "%s: wing -> section gives mu %.17g r2 %.17g sigma %.17g, want %.17g %.17g %.17g",
                          what, back.mu, back.r2, back.sigma, s->mu, s->r2, s->sigma);
                if (!CHECK_STATUS(flutter_k_method(&back, NULL, &f), FLUTTER_OK)) continue;
                /* the nondimensional answer does not see b, w_alpha, rho beyond mu */
                tp_report(tp_rel(f.speed, f0.speed) <= 1e-10 && tp_rel(f.freq, f0.freq) <= 1e-10
                              && tp_rel(f.k, f0.k) <= 1e-10 && f.branch == f0.branch,
                          __LINE__, "%s: nondimensional V %.17g vs %.17g", what, f.speed, f0.speed);
                if (!CHECK_STATUS(flutter_match_point(&w, alts[ia], NULL, &m), FLUTTER_OK)) continue;
                CHECK(m.iterations == 1 && m.status == FLUTTER_OK && m.altitude == alts[ia]);
                tp_check_match(what, __LINE__, &m, &f0, &w, &air, s->mu);
                if (is == 0) {
                    m0 = m;
                    have_m0 = 1;
                    /* flutter_boundary's row is the match point */
                    if (CHECK_STATUS(flutter_boundary(&w, &alts[ia], 1, NULL, rows), FLUTTER_OK))
                        tp_report(rows[0].status == FLUTTER_OK && rows[0].speed == m.speed && rows[0].omega == m.omega
                                      && rows[0].k == m.k,
                                  __LINE__, "%s: boundary row U %.17g vs %.17g", what, rows[0].speed, m.speed);
                } else if (have_m0) {
                    double l = lb[is] * lw[is];
                    tp_report(tp_rel(m.speed, l * m0.speed) <= 1e-10 && tp_rel(m.omega, lw[is] * m0.omega) <= 1e-10
                                  && tp_rel(m.k, m0.k) <= 1e-10 && tp_rel(m.q, l * l * m0.q) <= 1e-10
                                  && tp_rel(m.mach, l * m0.mach) <= 1e-10,
                              __LINE__, "%s: scaled U %.17g, want %.17g; omega %.17g, want %.17g", what, m.speed,
                              l * m0.speed, m.omega, lw[is] * m0.omega);
                }
            }
        }
    }
    CHECK(done >= 12);
    /* A boundary over the altitudes at once: each row as its own match
       point (one wing, so mu grows with altitude as 1/rho). */
    {
        const flutter_section *s = &tp_sec[0];
        flutter_atmosphere air0;
        flutter_match rows[4];
        flutter_wing w;
        flutter_point f0;
        for (i = 0; i < TP_N; ++i)   /* the first draw that flutters, subsonic on this wing */
            if (flutter_k_method(&tp_sec[i], NULL, &f0) == FLUTTER_OK && f0.speed < 30.0) break;
        if (!CHECK(i < TP_N)) return;
        s = &tp_sec[i];
        flutter_isa(0.0, &air0);
        w = tp_wing(s, 0.5, 10.0, air0.rho);
        if (CHECK_STATUS(flutter_boundary(&w, alts, 4, NULL, rows), FLUTTER_OK))
            for (ia = 0; ia < 4; ++ia) {
                flutter_atmosphere air;
                flutter_section sh;
                flutter_point f;
                char what[96];
                snprintf(what, sizeof what, "boundary row %d (h = %g)", ia, alts[ia]);
                flutter_isa(alts[ia], &air);
                sh = *s;
                sh.mu = w.m / (3.14159265358979323846 * air.rho * w.b * w.b);
                if (!CHECK(rows[ia].status == FLUTTER_OK)) continue;
                if (!CHECK_STATUS(flutter_k_method(&sh, NULL, &f), FLUTTER_OK)) continue;
                tp_check_match(what, __LINE__, &rows[ia], &f, &w, &air, sh.mu);
            }
    }
    /* Prandtl-Glauert: the converged match point is a fixed point of
       M -> U_F(M)/c, and the inverse problem returns the altitude. */
    {
        flutter_section ex = { -0.2, -0.1, 20.0, 0.24, 0.4 };
        flutter_atmosphere air;
        flutter_options o;
        flutter_match m, inv;
        flutter_section sh;
        flutter_point f;
        flutter_wing w;
        flutter_isa(0.0, &air);
        w = tp_wing(&ex, 1.0, 59.0, air.rho);
        tp_options(&o);
        o.compressibility = FLUTTER_PRANDTL_GLAUERT;
        flutter_isa(5000.0, &air);
        if (CHECK_STATUS(flutter_match_point(&w, 5000.0, &o, &m), FLUTTER_OK)) {
            CHECK(m.iterations > 1 && m.mach > 0.2 && m.mach < 1.0);
            CHECK_REL(m.mach, m.speed / air.c, 1e-12);
            if (CHECK_STATUS(flutter_wing_section(&w, air.rho, &sh), FLUTTER_OK)) {
                o.mach = m.mach;
                if (CHECK_STATUS(flutter_k_method(&sh, &o, &f), FLUTTER_OK)) {
                    CHECK_REL(f.speed * w.b * w.omega_alpha, m.speed, 1e-9);
                    CHECK_REL(f.freq * w.omega_alpha, m.omega, 1e-9);
                }
                o.mach = 0.0;
            }
            if (CHECK_STATUS(flutter_altitude_for_speed(&w, m.speed, &o, &inv), FLUTTER_OK)) {
                CHECK_ABS(inv.altitude, 5000.0, 1e-3);
                CHECK_REL(inv.speed, m.speed, 1e-9);
            }
        }
    }
}

/* ------------------------------------------------------------------------ */
/* 4. Continuity in mu                                                      */
/* ------------------------------------------------------------------------ */

/* ln V at mu and d ln V / d ln mu by central differences of relative step h. */
static int tp_lnv(flutter_section s, double mu, double h, double *lnv, double *d, int *branch)
{
    flutter_point f, fp, fm;
    s.mu = mu;
    if (flutter_k_method(&s, NULL, &f) != FLUTTER_OK) return 0;
    s.mu = mu * (1.0 + h);
    if (flutter_k_method(&s, NULL, &fp) != FLUTTER_OK) return 0;
    s.mu = mu * (1.0 - h);
    if (flutter_k_method(&s, NULL, &fm) != FLUTTER_OK) return 0;
    *lnv = log(f.speed);
    *d = (log(fp.speed) - log(fm.speed)) / (log1p(h) - log1p(-h));
    if (branch) *branch = (f.branch == fp.branch && f.branch == fm.branch) ? f.branch : -1;
    return 1;
}

/* The change of ln V over a step [l0, l1] of ln mu against the trapezoid
   rule on the end derivatives, per unit ln mu. Where it exceeds the
   tolerance the step is split in 8 (at most twice): for a smooth V the
   error per unit falls as the square of the step (64 times per split); a
   jump J gives J / step, which grows. The worst error of the finest level
   reached; HUGE_VAL if the flutter point is lost inside the step. */
static double tp_step_err(flutter_section s, double l0, double v0, double d0, double l1, double v1, double d1,
                          int depth)
{
    double dl = l1 - l0, e = fabs((v1 - v0) - 0.5 * (d0 + d1) * dl) / dl, worst = 0.0, lp = l0, vp = v0, dp = d0;
    int j;
    if (e <= 0.04 || depth == 0) return e;
    for (j = 1; j <= 8; ++j) {
        double l = l0 + dl * (double)j / 8.0, v = v1, d = d1;
        if (j < 8 && !tp_lnv(s, exp(l), 1e-6, &v, &d, NULL)) return HUGE_VAL;
        e = tp_step_err(s, lp, vp, dp, l, v, d, depth - 1);
        if (e > worst) worst = e;
        lp = l;
        vp = v;
        dp = d;
    }
    return worst;
}

static void tp_continuity(void)
{
    int i, points = 0, paths = 0, steps = 0;
    double worst_d = 0.0, worst_t = 0.0;
    for (i = 0; i < TP_N; ++i) {
        double v6 = 0.0, d6 = 0.0, v4 = 0.0, d4 = 0.0;
        int b;
        if (!tp_lnv(tp_sec[i], tp_sec[i].mu, 1e-6, &v6, &d6, &b)) continue;
        ++points;
        if (!tp_report(tp_lnv(tp_sec[i], tp_sec[i].mu, 1e-4, &v4, &d4, NULL), __LINE__,
                       "draw %d: flutter point lost within mu (1 +- 1e-4)", i))
            continue;
        if (fabs(d6 - d4) > worst_d) worst_d = fabs(d6 - d4);
        tp_report(b >= 0 && fabs(d6) <= 10.0 && fabs(d6 - d4) <= 1e-5 * (1.0 + fabs(d4)), __LINE__,
                  "draw %d: d ln V / d ln mu = %.17g (h = 1e-6), %.17g (h = 1e-4), branch %d  " TP_SEC_FMT, i, d6, d4,
                  b,
                  TP_SEC_ARGS(tp_sec[i]));
    }
    tp_report(points >= 120, __LINE__, "continuity: %d draws flutter", points);
    /* Paths mu = 5 ... 100: the exercise, then every 5th draw. */
    for (i = -1; i < TP_N; i += 5) {
        flutter_section s = { -0.2, -0.1, 20.0, 0.24, 0.4 };
        double v0 = 0.0, d0 = 0.0, lmu[61], lv[61], dv[61], dl = log(20.0) / 60.0;
        int j, br[61], ok = 1;
        if (i >= 0) s = tp_sec[i];
        for (j = 0; j <= 60 && ok; ++j) {
            lmu[j] = log(5.0) + dl * (double)j;
            ok = tp_lnv(s, exp(lmu[j]), 1e-6, &lv[j], &dv[j], &br[j]);
        }
        if (!ok) {
            if (i < 0) CHECK(!"the exercise flutters for every mu in [5, 100]");
            continue;
        }
        ++paths;
        for (j = 1; j <= 60; ++j) {
            double e;
            if (br[j] < 0 || br[j] != br[j - 1]) continue;   /* the lowest onset changed branch */
            v0 = lv[j - 1];
            d0 = dv[j - 1];
            e = tp_step_err(s, lmu[j - 1], v0, d0, lmu[j], lv[j], dv[j], 2);
            if (e > worst_t) worst_t = e;
            ++steps;
            tp_report(e <= 0.04, __LINE__,
                      "path %d, mu %.6g -> %.6g: ln V changes by %.6g, trapezoid of d ln V/d ln mu gives %.6g "
                      "(err %.3g "
                      "per unit ln mu after splitting, tol 0.04)  " TP_SEC_FMT,
                      i, exp(lmu[j - 1]), exp(lmu[j]), lv[j] - v0, 0.5 * (d0 + dv[j]) * dl, e, TP_SEC_ARGS(s));
        }
    }
    tp_report(paths >= 10 && steps >= 500, __LINE__, "continuity: %d complete paths, %d steps", paths, steps);
    if (T.verbose)
        printf("     continuity: %d points, worst |d(1e-6) - d(1e-4)| %.3g; %d paths, worst trapezoid err %.3g\n",
               points, worst_d, paths, worst_t);
}

/* ------------------------------------------------------------------------ */
/* 5. x = 0: the mass coupling vanishes, the aerodynamic one does not       */
/* ------------------------------------------------------------------------ */

static int tp_zero_aero(void *user, double k, double mach, flutter_complex c[4])
{
    int i;
    (void)user;
    (void)k;
    (void)mach;
    for (i = 0; i < 4; ++i) c[i].re = c[i].im = 0.0;
    return 0;
}

/* The roots W1 <= W2 of A W^2 - B W + C = 0 (real, positive). */
static void tp_quadratic(double A, double B, double C, double W[2])
{
    double d = sqrt(B * B - 4.0 * A * C), q = 0.5 * (B + d);
    W[0] = C / q;
    W[1] = q / A;
    if (W[0] > W[1]) {
        double t = W[0];
        W[0] = W[1];
        W[1] = t;
    }
}

static void tp_decoupling(void)
{
    static flutter_vg_point rows[201];
    int i, cases = 0;
    /* In vacuo: every 10th draw as is (x != 0) and with e = a (x = 0). */
    for (i = 0; i < TP_N; i += 10) {
        int xz;
        for (xz = 0; xz < 2; ++xz) {
            flutter_section s = tp_sec[i];
            flutter_options o;
            flutter_point f;
            flutter_mode m[2];
            double W[2], Om[2], x, worst = 0.0;
            int n = 0, j, b;
            static const double speeds[4] = { 0.05, 0.5, 2.0, 20.0 };
            if (xz) s.e = s.a;
            x = s.e - s.a;
            tp_quadratic(s.r2 - x * x, s.r2 * (1.0 + s.sigma * s.sigma), s.sigma * s.sigma * s.r2, W);
            Om[0] = sqrt(W[0]);
            Om[1] = sqrt(W[1]);
            if (xz) {
                /* the closed form is sigma and 1 (its square root of the discriminant
                   r2 |1 - sigma^2| loses digits as sigma -> 1); test against them exactly */
                CHECK_REL(Om[0], s.sigma < 1.0 ? s.sigma : 1.0, 1e-12);
                CHECK_REL(Om[1], s.sigma < 1.0 ? 1.0 : s.sigma, 1e-12);
                Om[0] = s.sigma < 1.0 ? s.sigma : 1.0;
                Om[1] = s.sigma < 1.0 ? 1.0 : s.sigma;
            }
            tp_options(&o);
            o.aero = tp_zero_aero;
            if (!CHECK_STATUS(flutter_vg_table(&s, &o, rows, 201, &n), FLUTTER_OK)) continue;
            for (j = 0; j < n; ++j)
                for (b = 0; b < 2; ++b) {
                    double e = rows[j].valid[b] ? tp_rel(rows[j].freq[b], Om[b]) + fabs(rows[j].g[b]) : 1.0;
                    if (e > worst) worst = e;
                }
            tp_report(worst <= 1e-14, __LINE__, "draw %d x=%g in vacuo V-g: Omega off %.3g from %.17g, %.17g", i, x,
                      worst, Om[0], Om[1]);
            for (j = 0; j < 4; ++j)
                if (CHECK_STATUS(flutter_pk(&s, speeds[j], &o, m), FLUTTER_OK))
                    tp_report(tp_rel(m[0].freq, Om[0]) <= 1e-14 && tp_rel(m[1].freq, Om[1]) <= 1e-14
                                  && fabs(m[0].decay) <= 1e-14 && fabs(m[1].decay) <= 1e-14,
                              __LINE__,
                              "draw %d x=%g in vacuo p-k V=%g: Omega %.17g %.17g decay %.3g %.3g, want %.17g %.17g",
                              i, x, speeds[j], m[0].freq, m[1].freq, m[0].decay, m[1].decay, Om[0], Om[1]);
            CHECK_STATUS(flutter_k_method(&s, &o, &f), FLUTTER_NO_FLUTTER);
            CHECK_STATUS(flutter_pk_method(&s, &o, &f), FLUTTER_NO_FLUTTER);
            ++cases;
        }
    }
    CHECK(cases == 40);
    /* Still air, V -> 0: the apparent-mass limit. */
    for (i = 0; i < TP_N; i += 20) {
        int kind;
        for (kind = 0; kind < 3; ++kind) {
            flutter_section s = tp_sec[i];
            double W[2], Om[2], x, ma, err[2][2] = { { 0, 0 }, { 0, 0 } }, dec[2] = { 0, 0 }, errp = 0.0;
            int iv;
            if (kind == 1) s.e = s.a;                 /* x = 0, coupled by -a */
            if (kind == 2) s.a = s.e = 0.0;           /* x = 0, a = 0: decoupled */
            x = s.e - s.a;
            ma = 0.125 + s.a * s.a;
            tp_quadratic((s.mu + 1.0) * (s.mu * s.r2 + ma) - (s.mu * x - s.a) * (s.mu * x - s.a),
                         s.mu * s.sigma * s.sigma * (s.mu * s.r2 + ma) + s.mu * s.r2 * (s.mu + 1.0),
                         s.mu * s.mu * s.sigma * s.sigma * s.r2, W);
            Om[0] = sqrt(W[0]);
            Om[1] = sqrt(W[1]);
            if (kind == 2) {
                double wh = sqrt(s.mu * s.sigma * s.sigma / (s.mu + 1.0));
                double wa = sqrt(s.mu * s.r2 / (s.mu * s.r2 + 0.125));
                CHECK_REL(Om[0], wh < wa ? wh : wa, 1e-14);
                CHECK_REL(Om[1], wh < wa ? wa : wh, 1e-14);
            }
            for (iv = 0; iv < 2; ++iv) {
                double V = iv ? 1e-4 : 1e-3;
                flutter_mode m[2];
                flutter_complex r[4];
                int b;
                if (!CHECK_STATUS(flutter_pk(&s, V, NULL, m), FLUTTER_OK)) continue;
                for (b = 0; b < 2; ++b) err[iv][b] = tp_rel(m[b].freq, Om[b]);
                dec[iv] = fabs(m[0].decay) > fabs(m[1].decay) ? fabs(m[0].decay) : fabs(m[1].decay);
                /* the p-method (quasi-steady, C = 1) has the same apparent mass */
                if (iv == 1 && CHECK_STATUS(flutter_p(&s, V, NULL, r), FLUTTER_OK)) {
                    /* sorted by frequency, highest first: r[0], r[1] with Im > 0 */
                    errp = tp_rel(r[0].im, Om[1]);
                    if (tp_rel(r[1].im, Om[0]) > errp) errp = tp_rel(r[1].im, Om[0]);
                }
            }
            tp_report(err[1][0] <= 1e-8 && err[1][1] <= 1e-8 && errp <= 1e-8, __LINE__,
                      "draw %d kind %d: V = 1e-4 p-k Omega off %.3g %.3g, p-method %.3g from the apparent-mass limit "
                      "%.17g %.17g",
                      i, kind, err[1][0], err[1][1], errp, Om[0], Om[1]);
            /* second order in V: ten times slower, about a hundred times closer */
            tp_report((err[0][0] <= 1e-13 || err[1][0] <= err[0][0] / 30.0)
                          && (err[0][1] <= 1e-13 || err[1][1] <= err[0][1] / 30.0),
                      __LINE__, "draw %d kind %d: frequency error %.3g %.3g at V = 1e-3, %.3g %.3g at 1e-4", i, kind,
                      err[0][0], err[0][1], err[1][0], err[1][1]);
            tp_report(dec[0] > 0.0 && dec[1] / dec[0] > 0.05 && dec[1] / dec[0] < 0.2, __LINE__,
                      "draw %d kind %d: decay %.3g at V = 1e-3, %.3g at 1e-4 (first order)", i, kind, dec[0], dec[1]);
        }
    }
}

/* ------------------------------------------------------------------------ */
/* 6. Sweep density                                                         */
/* ------------------------------------------------------------------------ */

static void tp_density(void)
{
    static const int pts[3] = { 50, 200, 1000 };
    int i, same = 0, pk_same = 0;
    for (i = 0; i < TP_N; ++i) {
        const flutter_section *s = &tp_sec[i];
        flutter_point f[3], c[TP_CAP];
        int st[3], n[3], d, pst[3];
        for (d = 0; d < 3; ++d) {
            flutter_options o;
            tp_options(&o);
            o.k_points = pts[d];
            st[d] = flutter_k_method(s, &o, &f[d]);
            n[d] = -1;
            flutter_k_crossings(s, &o, c, TP_CAP, &n[d]);
        }
        for (d = 0; d < 3; d += 2) {
            tp_report(st[d] == st[1] && n[d] == n[1], __LINE__,
                      "draw %d: k_points %d status %d, %d crossings; k_points 200 status %d, %d crossings  " TP_SEC_FMT,
                      i, pts[d], st[d], n[d], st[1], n[1], TP_SEC_ARGS(*s));
            if (st[d] == FLUTTER_OK && st[1] == FLUTTER_OK)
                tp_report(tp_rel(f[d].speed, f[1].speed) <= 1e-10 && tp_rel(f[d].freq, f[1].freq) <= 1e-10
                              && tp_rel(f[d].k, f[1].k) <= 1e-10 && f[d].branch == f[1].branch,
                          __LINE__, "draw %d: k_points %d V %.17g, k_points 200 V %.17g", i, pts[d], f[d].speed,
                          f[1].speed);
        }
        same += st[1] == FLUTTER_OK;
        /* the p-k method over v_points (ranges as in property 1) */
        {
            flutter_point p[3];
            for (d = 0; d < 3; ++d) {
                flutter_options o;
                tp_options(&o);
                o.k_max = 20.0;
                o.v_max = 100.0;
                o.v_points = pts[d];
                pst[d] = flutter_pk_method(s, &o, &p[d]);
            }
            for (d = 0; d < 3; d += 2) {
                tp_report(pst[d] == pst[1], __LINE__, "draw %d: v_points %d p-k status %d, v_points 200 %d", i, pts[d],
                          pst[d], pst[1]);
                if (pst[d] == FLUTTER_OK && pst[1] == FLUTTER_OK)
                    tp_report(tp_rel(p[d].speed, p[1].speed) <= 1e-10 && p[d].divergence == p[1].divergence
                                  && (p[d].divergence || tp_rel(p[d].k, p[1].k) <= 1e-10), __LINE__,
                              "draw %d: v_points %d V %.17g, v_points 200 V %.17g", i, pts[d], p[d].speed, p[1].speed);
            }
            pk_same += pst[1] == FLUTTER_OK;
        }
    }
    tp_report(same >= 120 && pk_same >= 120, __LINE__, "density: %d K-method and %d p-k flutter points", same,
              pk_same);
}

/* ------------------------------------------------------------------------ */
/* 7. Branch following                                                      */
/* ------------------------------------------------------------------------ */

typedef struct tp_ref_row {
    char name[64], type[16];
    double a, e, mu, r2, sigma, kmin, kmax, gs, V, Om, k;
    int kpoints, branch;
} tp_ref_row;

static int tp_ref_read(tp_ref_row *rows, int max)
{
    FILE *f = fopen("tests/data/props.txt", "r");
    char line[1024];
    int n = 0;
    if (!f) {
        CHECK(!"tests/data/props.txt can be opened (run from the repository root)");
        return 0;
    }
    while (n < max && fgets(line, sizeof line, f)) {
        tp_ref_row *r = &rows[n];
        char V[64], Om[64], k[64];
        if (line[0] == '#' || line[0] == '\n') continue;
        if (sscanf(line, "%63s %lf %lf %lf %lf %lf %lf %lf %d %lf %d %15s %63s %63s %63s", r->name, &r->a, &r->e,
                   &r->mu, &r->r2, &r->sigma, &r->kmin, &r->kmax, &r->kpoints, &r->gs, &r->branch, r->type, V, Om, k)
            != 15)
            continue;
        r->V = strtod(V, NULL);
        r->Om = strtod(Om, NULL);
        r->k = strtod(k, NULL);
        ++n;
    }
    fclose(f);
    return n;
}

static void tp_branches_reference(void)
{
    static tp_ref_row rows[64];
    int n = tp_ref_read(rows, 64), i = 0, groups = 0;
    CHECK(n >= 16);
    while (i < n) {
        flutter_section s;
        flutter_options o;
        flutter_point pts[TP_CAP], f;
        int j = i, m, count = 0, st, want, first_onset = -1;
        const char *bug;
        while (j < n && strcmp(rows[j].name, rows[i].name) == 0) ++j;
        want = strcmp(rows[i].type, "none") == 0 ? 0 : j - i;
        s.a = rows[i].a;
        s.e = rows[i].e;
        s.mu = rows[i].mu;
        s.r2 = rows[i].r2;
        s.sigma = rows[i].sigma;
        tp_options(&o);
        o.k_min = rows[i].kmin;
        o.k_max = rows[i].kmax;
        o.k_points = rows[i].kpoints;
        o.g = rows[i].gs;
        st = flutter_k_crossings(&s, &o, pts, TP_CAP, &count);
        /* humphi_*: bug A of the file header */
        bug = strncmp(rows[i].name, "humphi", 6) == 0 ? " [bug A of the file header]" : "";
        tp_report((want ? st == FLUTTER_OK : st == FLUTTER_NO_FLUTTER) && count == want, __LINE__,
                  "props.txt %s (k_points %d, g = %.12g): status %d, %d crossings; reference %d (every one more than a "
                  "grid step from the next, so the grid brackets it)%s",
                  rows[i].name, o.k_points, o.g, st, count, want, bug);
        for (m = 0; m < want && m < count; ++m) {
            const tp_ref_row *r = &rows[i + m];
            int onset = strcmp(r->type, "onset") == 0;
            tp_report(pts[m].branch == r->branch && pts[m].onset == onset && tp_rel(pts[m].speed, r->V) <= 1e-10
                          && tp_rel(pts[m].freq, r->Om) <= 1e-10 && tp_rel(pts[m].k, r->k) <= 1e-10,
                      __LINE__,
                      "props.txt %s crossing %d: branch %d onset %d V %.17g Omega %.17g k %.17g; reference %d %d %.17g "
                      "%.17g %.17g",
                      r->name, m, pts[m].branch, pts[m].onset, pts[m].speed, pts[m].freq, pts[m].k, r->branch, onset,
                      r->V, r->Om, r->k);
            if (onset && first_onset < 0) first_onset = i + m;
        }
        if (want == 0) {
            CHECK_STATUS(flutter_k_method(&s, &o, &f), FLUTTER_NO_FLUTTER);
        } else if (first_onset < 0) {
            for (m = 0; m < want; ++m)
                if (strcmp(rows[i + m].type, "onset") == 0) { first_onset = i + m; break; }
        }
        if (want > 0 && first_onset >= 0) {
            st = flutter_k_method(&s, &o, &f);
            tp_report(st == FLUTTER_OK && tp_rel(f.speed, rows[first_onset].V) <= 1e-10, __LINE__,
                      "props.txt %s: flutter_k_method status %d V %.17g, reference onset %.17g%s", rows[i].name, st,
                      st == FLUTTER_OK ? f.speed : 0.0, rows[first_onset].V, bug);
        }
        ++groups;
        i = j;
    }
    CHECK(groups >= 12);
}

/* The solver's crossings against the full table on the same grid and a
   grid 8 times finer, at ordinary damping values. */
static void tp_branches_grid(void)
{
    static const double gs[3] = { 0.0, 0.01, 0.03 };
    int i, ig, cases = 0;
    for (i = 0; i < TP_N; ++i)
        for (ig = 0; ig < 3; ++ig) {
            const flutter_section *s = &tp_sec[i];
            flutter_options o;
            flutter_point p[TP_CAP], q[TP_CAP];
            int n = 0, nf = 0, nt, rows_n = 0, st, stf, a, b;
            tp_options(&o);
            o.g = gs[ig];
            st = flutter_k_crossings(s, &o, p, TP_CAP, &n);
            if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) continue;   /* EUNSTABLE: skip */
            if (!CHECK_STATUS(flutter_vg_table(s, &o, tp_rows, 8 * 1000 + 1, &rows_n), FLUTTER_OK)) continue;
            nt = tp_table_crossings(tp_rows, rows_n, o.g);
            ++cases;
            tp_report(n == nt, __LINE__, "draw %d g=%g: %d crossings, the full table has %d sign changes  " TP_SEC_FMT,
                      i, o.g, n, nt, TP_SEC_ARGS(*s));
            o.k_points = 8 * 200;
            stf = flutter_k_crossings(s, &o, q, TP_CAP, &nf);
            tp_report(stf == st && nf >= n, __LINE__,
                      "draw %d g=%g: 8x finer grid status %d, %d crossings; 200: %d, %d",
                      i, o.g, stf, nf, st, n);
            for (a = 0; a < n && a < TP_CAP; ++a) {
                double best = HUGE_VAL;
                for (b = 0; b < nf && b < TP_CAP; ++b)
                    if (q[b].onset == p[a].onset && tp_rel(q[b].speed, p[a].speed) < best)
                        best = tp_rel(q[b].speed, p[a].speed);
                /* 1e-8: a crossing where g barely leaves g_s (an offset far out, V ~ 200) is
                   ill-conditioned; such roots scatter by 2e-10 in V between grids */
                tp_report(best <= 1e-8, __LINE__,
                          "draw %d g=%g: crossing V %.17g not on the 8x finer grid (nearest %.3g)",
                          i, o.g, p[a].speed, best);
            }
        }
    CHECK(cases >= 550);
}

/* g_s just below each local maximum of g in the table: two close crossings
   that the grid brackets by construction. Split by how many rows of the
   branch lie above g_s around the maximum: one (the crossings are within
   two grid steps, possibly closer than one, straddling a grid point) or two
   and more (more than a grid step apart, as the reference's hump cases).
   Before the fix of bug A (the file's header) some of both were missed;
   the first misses of each are printed. */
static void tp_branches_near_peak(void)
{
    static const double below[4] = { 1e-6, 1e-4, 1e-3, 1e-2 };
    int cases[2] = { 0, 0 }, missed[2] = { 0, 0 }, il, wide;
    for (il = 0; il < 4; ++il) {
        int i;
        for (i = 0; i < TP_N; ++i) {
            const flutter_section *s = &tp_sec[i];
            flutter_options o;
            int rows_n = 0, j, b;
            tp_options(&o);
            if (flutter_vg_table(s, &o, tp_rows, 8 * 1000 + 1, &rows_n) != FLUTTER_OK) continue;
            for (b = 0; b < 2; ++b)
                for (j = 1; j + 1 < rows_n; ++j) {
                    const flutter_vg_point *r = &tp_rows[j];
                    flutter_point p[TP_CAP];
                    int n = 0, nt, st, above = 1, jj;
                    if (!(tp_rows[j - 1].valid[b] && r->valid[b] && tp_rows[j + 1].valid[b]
                          && r->g[b] > tp_rows[j - 1].g[b] && r->g[b] >= tp_rows[j + 1].g[b]))
                        continue;
                    o.g = r->g[b] - below[il] * fabs(r->g[b]);
                    st = flutter_k_crossings(s, &o, p, TP_CAP, &n);
                    if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) continue;
                    nt = tp_table_crossings(tp_rows, rows_n, o.g);
                    for (jj = j - 1; jj >= 0 && tp_rows[jj].valid[b] && tp_rows[jj].g[b] > o.g; --jj) ++above;
                    for (jj = j + 1; jj < rows_n && tp_rows[jj].valid[b] && tp_rows[jj].g[b] > o.g; ++jj) ++above;
                    wide = above >= 2;
                    ++cases[wide];
                    if (n != nt && ++missed[wide] <= 3) {
                        flutter_point q[TP_CAP];
                        int nf = 0;
                        o.k_points = 400;
                        flutter_k_crossings(s, &o, q, TP_CAP, &nf);
                        o.k_points = 0;
                        printf("     near-peak miss: " TP_SEC_FMT " g=%.17g k_points=200: %d crossings "
                               "(status %d), the table has %d (branch %d: %d rows above g, peak g=%.17g at row %d, "
                               "k=%.17g); k_points=400 finds %d\n",
                               TP_SEC_ARGS(*s), o.g, n, st, nt, b, above, r->g[b], j, r->k, nf);
                    }
                }
        }
    }
    for (wide = 1; wide >= 0; --wide)
        tp_report(missed[wide] == 0 && cases[wide] >= 100, __LINE__,
                  "g_s 1e-6 ... 1e-2 below a hump's peak, %s: the sweep's crossings "
                  "differ "
                  "from the full grid's in %d of %d cases",
                  wide ? "two or more rows above g_s (crossings > 1 grid step apart)"
                       : "one row above g_s (crossings < 2 grid steps apart)",
                  missed[wide], cases[wide]);
}

static void tp_branches(void)
{
    tp_branches_reference();
    tp_branches_grid();
    tp_branches_near_peak();
}

static void test_props(void)
{
    tp_make_draws();
    tp_k_vs_pk();
    tp_vg_bracket();
    tp_scaling();
    tp_continuity();
    tp_decoupling();
    tp_density();
    tp_branches();
}
