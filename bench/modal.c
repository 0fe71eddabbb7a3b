/* modal.c - the modal solvers on the Goland wing, n = 2 to 16, side by side
   with the numpy/scipy modal p-k peer (make bench; make modal-bench).

   ./build/modal [--quick] [--peer DIR] [--python PATH]
       for n = 2, 4, 6, 10, 16 (n/2 bending + n - n/2 torsion shapes,
       bench/goland16_model.h, sea level, default options):
       flutter_modal_k_method and flutter_modal_pk_method, the median time
       per call (and the range) over REPS batches, the Q(k) evaluations of
       one solve, U_F and its error against the mpmath reference
       (tests/data/goland.txt, n <= 10); then, when DIR/numpy_modal_pk.py
       runs, the peer's plain (2n x 2n state matrix) and --reduced (n x n
       and a square root, as flutter.h does) variants for the same n, their
       median time per solve, the ratio peer / flutter_modal_pk_method, and
       both U_F with their relative difference. --quick: n = 2 and 4, no peer.
       Exit status 1 if any U_F disagrees (C against the reference or the
       peer, modal K against modal p-k) by more than AGREE relative.
   ./build/modal count k|pk|none N [SOLVES]
       the n = N system built, then SOLVES solves (default 1) and nothing
       else: bench/modal_callgrind.sh counts instructions with it.

   Counting Q(k) once per evaluation. The Goland callback (goland_qfn)
   calls flutter_coefficients for l_h, l_alpha, m_h, m_alpha, and that
   fires FLUTTER_AERO_HOOK too, so the hook counts every modal Q(k) twice.
   Here the system's callback is
   a wrapper that increments its own counter and then calls goland_qfn: the
   "Q evals" column counts calls of the user's Q(k), one per evaluation,
   whatever the library does with its hook. The "hook" column is the
   FLUTTER_AERO_HOOK count of the same solve, for comparison (twice "Q
   evals" with this callback).

   Timing: one untimed solve (which also counts), the batch doubled until
   it takes BATCH_S, then REPS batches timed by CLOCK_MONOTONIC; median,
   fastest and slowest per call. The peer times its own solves
   (time.perf_counter; interpreter start, imports and its model build
   excluded; one warm-up solve), median of 5 (3 at n = 16). The two run one
   after the other for each n, so load changes hit both. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static long modal_hook;   /* FLUTTER_AERO_HOOK firings; the library has no counter */
#define FLUTTER_AERO_HOOK(k) (++modal_hook)
#define FLUTTER_IMPLEMENTATION
#include "../flutter.h"
#include "goland16_model.h"

#define REPS 9
#define BATCH_S 0.02
#define AGREE 1e-8      /* relative U_F agreement demanded (every solver's tol is 1e-12 in k) */
#define NCASE 5
static const int NS[NCASE] = { 2, 4, 6, 10, 16 };

typedef struct counted_q { goland_model *g; long calls; } counted_q;

/* The system's callback: count, then the model's own Q(k). */
static int counted_qfn(void *user, double k, double mach, flutter_complex *Q)
{
    counted_q *c = (counted_q *)user;
    ++c->calls;
    return goland_qfn(c->g, k, mach, Q);
}

typedef struct sys { goland_model g; counted_q cq; flutter_modal m; } sys;

static int build(sys *s, int n)
{
    if (goland_init(&s->g, n / 2, n - n / 2, 1.225) != 0) return -1;
    s->m = goland_system(&s->g);
    s->cq.g = &s->g;
    s->cq.calls = 0;
    s->m.aero = counted_qfn;
    s->m.aero_user = &s->cq;
    return 0;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int solve(sys *s, int pk, flutter_modal_point *p)
{
    return pk ? flutter_modal_pk_method(&s->m, NULL, p) : flutter_modal_k_method(&s->m, NULL, p);
}

typedef struct timing {
    double median, lo, hi;
    long qevals, hook;
    int status;
    flutter_modal_point p;
} timing;

static timing time_solver(sys *s, int pk)
{
    timing r;
    double t[REPS], t0;
    long batch = 1, i;
    int k;
    s->cq.calls = 0;
    modal_hook = 0;
    r.status = solve(s, pk, &r.p);
    r.qevals = s->cq.calls;
    r.hook = modal_hook;
    for (;;) {
        flutter_modal_point p;
        t0 = now();
        for (i = 0; i < batch; ++i) solve(s, pk, &p);
        if (now() - t0 >= BATCH_S || batch >= (1L << 20)) break;
        batch *= 2;
    }
    for (k = 0; k < REPS; ++k) {
        flutter_modal_point p;
        t0 = now();
        for (i = 0; i < batch; ++i) solve(s, pk, &p);
        t[k] = (now() - t0) / (double)batch;
    }
    qsort(t, REPS, sizeof t[0], cmp_double);
    r.median = t[REPS / 2];
    r.lo = t[0];
    r.hi = t[REPS - 1];
    return r;
}

/* "77.7 us" into buf */
static const char *fmt_time(char *buf, size_t n, double s)
{
    if (s < 1e-3) snprintf(buf, n, "%.1f us", s * 1e6);
    else if (s < 1.0) snprintf(buf, n, "%.2f ms", s * 1e3);
    else snprintf(buf, n, "%.3f s", s);
    return buf;
}

/* The mpmath U_F of the (nb, nt) beam model, tests/data/goland.txt; 0 if none. */
static double reference_speed(int nb, int nt)
{
    FILE *f = fopen("tests/data/goland.txt", "r");
    char line[512];
    double U = 0.0;
    if (!f) return 0.0;
    while (fgets(line, sizeof line, f)) {
        int b, t;
        double u;
        if (sscanf(line, "flutter beam %d %d %lf", &b, &t, &u) == 3 && b == nb && t == nt) {
            U = u;
            break;
        }
    }
    fclose(f);
    return U;
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

/* One run of the peer; 0 on success. */
typedef struct peer_result { double U, w, k, median, min; long iters; } peer_result;
static int run_peer(const char *python, const char *dir, int n, int reduced, peer_result *r)
{
    char cmd[2048];
    FILE *p;
    int got, m;
    snprintf(cmd, sizeof cmd, "'%s' '%s/numpy_modal_pk.py' %d %d%s 2>/dev/null", python, dir, n, n >= 16 ? 3 : 5,
             reduced ? " --reduced" : "");
    fflush(stdout);
    p = popen(cmd, "r");
    if (!p) return -1;
    got = fscanf(p, "%d %lf %lf %lf %lf %lf %ld", &m, &r->U, &r->w, &r->k, &r->median, &r->min, &r->iters);
    if (pclose(p) != 0 || got != 7 || m != n) return -1;
    return 0;
}

/* The machine's load, for reading the timings (Linux /proc/loadavg). */
static void load_average(const char *when)
{
    FILE *f = fopen("/proc/loadavg", "r");
    double l1, l5;
    if (f && fscanf(f, "%lf %lf", &l1, &l5) == 2) printf("Load average %s: %.2f (1 min), %.2f (5 min).\n", when, l1, l5);
    if (f) fclose(f);
}

static int count_mode(int argc, char **argv)
{
    static sys s;
    int n, solves, i, pk;
    flutter_modal_point p;
    long evals = 0;
    if (argc < 4) return 2;
    n = atoi(argv[3]);
    solves = argc > 4 ? atoi(argv[4]) : 1;
    if (strcmp(argv[2], "none") != 0 && strcmp(argv[2], "k") != 0 && strcmp(argv[2], "pk") != 0) return 2;
    if (build(&s, n) != 0 || solves < 1) return 2;
    pk = strcmp(argv[2], "pk") == 0;
    if (strcmp(argv[2], "none") != 0)
        for (i = 0; i < solves; ++i) {
            if (solve(&s, pk, &p) != FLUTTER_OK) return 1;
        }
    evals = s.cq.calls;
    printf("qevals %ld\n", solves > 0 ? evals / solves : 0);
    return 0;
}

int main(int argc, char **argv)
{
    static sys s;
    const char *peer_dir = 0, *python = "/usr/bin/python3";
    char path[2048], b1[32], b2[32], b3[32];
    int quick = 0, a, c, bad = 0, have_peer = 0;
    (void)goland_windoff;   /* the model header's, unused here */
    if (argc > 1 && strcmp(argv[1], "count") == 0) return count_mode(argc, argv);
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "--quick") == 0) quick = 1;
        else if (strcmp(argv[a], "--peer") == 0 && a + 1 < argc) peer_dir = argv[++a];
        else if (strcmp(argv[a], "--python") == 0 && a + 1 < argc) python = argv[++a];
        else {
            printf("usage: %s [--quick] [--peer DIR] [--python PATH]\n       %s count k|pk|none N [SOLVES]\n", argv[0],
                   argv[0]);
            return 2;
        }
    }
    if (peer_dir && !quick) {
        snprintf(path, sizeof path, "%s/numpy_modal_pk.py", peer_dir);
        have_peer = access(path, R_OK) == 0 && access(python, X_OK) == 0;
    }

    printf("flutter.h %s modal solvers, Goland wing (n/2 bending + n - n/2 torsion shapes, strip theory, exact C(k),\n"
           "sea level), default options. C: median of %d batches per row (fastest .. slowest). Q evals: calls of\n"
           "the Q(k) callback in one solve (counted in the callback; hook: FLUTTER_AERO_HOOK firings, which count\n"
           "the callback's own flutter_coefficients as well). U_F against mpmath (tests/data/goland.txt, n <= 10).\n",
           FLUTTER_VERSION_STRING, REPS);
    if (have_peer)
        printf("Peer: %s/numpy_modal_pk.py N REPS [--reduced] (median of 5 solves, 3 at n = 16); its Q evals\n"
               "column: mode iterations (one Q(k) per mode and k); x: peer time / flutter_modal_pk_method time;\n"
               "dU: |U_F(peer) - U_F(C p-k)| / U_F(C p-k).\n", peer_dir);
    else if (quick)
        printf("Peer: not run (--quick).\n");
    else if (!peer_dir)
        printf("Peer: not run (no --peer DIR given).\n");
    else
        printf("Peer: not run: %s/numpy_modal_pk.py or %s not found (set PEER_DIR to the peer's directory).\n",
               peer_dir, python);
    load_average("at the start");
    printf("\n  %2s  %-27s %9s  %-21s %7s %6s  %-15s %s\n", "n", "solver", "median", "(range)", "Q evals", "hook",
           "U_F [m/s]", "rel err / agreement");

    for (c = 0; c < (quick ? 2 : NCASE); ++c) {
        int n = NS[c], pk;
        double ref, Upk = 0.0, Uk = 0.0;
        if (build(&s, n) != 0) {
            printf("  %2d  cannot build the model\n", n);
            bad = 1;
            continue;
        }
        ref = reference_speed(n / 2, n - n / 2);
        for (pk = 0; pk < 2; ++pk) {
            timing r = time_solver(&s, pk);
            char range[48], err[64];
            snprintf(range, sizeof range, "(%s .. %s)", fmt_time(b1, sizeof b1, r.lo), fmt_time(b2, sizeof b2, r.hi));
            if (r.status != FLUTTER_OK) {
                printf("  %2d  %-27s %9s  %-21s status %d\n", n, pk ? "flutter_modal_pk_method" : "flutter_modal_k_method",
                       fmt_time(b3, sizeof b3, r.median), range, r.status);
                bad = 1;
                continue;
            }
            if (ref > 0.0) {
                double e = rel(r.p.speed, ref);
                snprintf(err, sizeof err, "%.1e vs mpmath%s", e, e > AGREE ? "  DISAGREE" : "");
                if (e > AGREE) bad = 1;
            } else {
                snprintf(err, sizeof err, "(no mpmath row at n = %d)", n);
            }
            printf("  %2d  %-27s %9s  %-21s %7ld %6ld  %.10f  %s\n", n,
                   pk ? "flutter_modal_pk_method" : "flutter_modal_k_method", fmt_time(b3, sizeof b3, r.median), range,
                   r.qevals, r.hook, r.p.speed, err);
            if (pk) {
                Upk = r.p.speed;
                if (Uk > 0.0 && rel(Upk, Uk) > AGREE) {
                    printf("      modal K and modal p-k DISAGREE: %.3e relative\n", rel(Upk, Uk));
                    bad = 1;
                }
                if (have_peer) {
                    int red;
                    for (red = 0; red < 2; ++red) {
                        peer_result pr;
                        const char *name = red ? "numpy peer, --reduced" : "numpy peer, 2n state";
                        if (run_peer(python, peer_dir, n, red, &pr) != 0) {
                            printf("      %-27s failed (needs numpy and scipy)\n", name);
                            continue;
                        }
                        snprintf(range, sizeof range, "(min %s)", fmt_time(b1, sizeof b1, pr.min));
                        printf("      %-27s %9s  %-21s %7ld %6s  %.10f  %.1fx C p-k, dU %.1e%s\n", name,
                               fmt_time(b3, sizeof b3, pr.median), range, pr.iters, "", pr.U, pr.median / r.median,
                               rel(pr.U, Upk), rel(pr.U, Upk) > AGREE ? "  DISAGREE" : "");
                        if (rel(pr.U, Upk) > AGREE) bad = 1;
                    }
                }
            } else {
                Uk = r.p.speed;
            }
        }
    }
    printf("\n");
    load_average("at the end");
    if (bad) printf("\nmodal: some U_F disagree or a solve failed (see DISAGREE / status above)\n");
    return bad;
}
