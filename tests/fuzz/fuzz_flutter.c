/* libFuzzer harness over every public function of flutter.h.

   Build (mk/reliability.mk, target fuzz):
     clang -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined tests/fuzz/fuzz_flutter.c
   or, without libFuzzer, a replay driver for a corpus (any C99 compiler):
     cc -std=c99 -DFZ_STANDALONE tests/fuzz/fuzz_flutter.c -lm
     ./a.out [-soft | -dump] FILE_OR_DIR...   (or -random N SEED: N random inputs)
   -soft reports every finding and goes on; -dump also prints each input in hex.

   One input = one call. The first byte picks the function; the rest decode
   into its arguments: doubles biased toward special values (NaN, +-inf,
   +-0, subnormals, +-1e308, +-1e-308, DBL_MAX, ...) but mostly in each
   field's ordinary range, ints for the option fields (valid, 0 = default, or
   out of range), option structs (NULL, zeroed, or every field random),
   aerodynamic callbacks that answer correctly, fail, or return NaN / inf /
   huge values from their N-th call on, small polynomials, matrices, tables,
   speed and altitude lists, and modal systems of 1 to FLUTTER_MAX_MODES modes.

   After the call it aborts (a finding) on:
     - a status outside the documented set, or one the function cannot have
       (ECALLBACK without a callback, ERANGE without a table, ESIZE without a
       buffer, ...);
     - FLUTTER_OK with a non-finite output field, an output field left
       unwritten, or an int field out of its documented set;
     - a write outside a documented output size: every output buffer sits
       between guard bytes that must survive;
     - an output written on a status other than OK where the function does
       not document a partial result (the manual: "results ... are written
       only on FLUTTER_OK");
     - a callback called with k <= 0 (section) or k < 0 (modal), or NaN;
     - more than FZ_EVAL_CEILING aerodynamic evaluations in one call (counted
       by FLUTTER_AERO_HOOK): unbounded work.
   Decoded sweep sizes and iteration caps are limited (FZ_KCAP ...) so one
   input runs in milliseconds; out-of-range values are still decoded, and
   must be refused (FLUTTER_EINVAL) before any work. */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Known findings, reported and not yet fixed, can be tolerated one by one
   while the others stay fatal: -DFZ_TOLERATE=MASK with bit i for K<i>
   (tests/fuzz/README.md lists them). 0, the default, tolerates none. */
#ifndef FZ_TOLERATE
#define FZ_TOLERATE 0
#endif
#define FZ_KNOWN(i) ((FZ_TOLERATE >> (i)) & 1)

/* Every aerodynamic evaluation: k must be a number >= 0, and the count of
   one call must stay below a ceiling far above any documented bound. */
static unsigned long fz_evals;
static void fz_hook(double k);
#define FLUTTER_AERO_HOOK(k) fz_hook(k)
#define FLUTTER_IMPLEMENTATION
#include "../../flutter.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FZ_EVAL_CEILING 3000000UL
#define FZ_KCAP 400        /* k_points */
#define FZ_VCAP 120        /* v_points */
#define FZ_ITCAP 120       /* max_iter */

/* ------------------------------------------------------------------------ */
/* Findings                                                                 */
/* ------------------------------------------------------------------------ */

static const char *fz_fn = "?";
static int fz_soft;          /* standalone -soft: print and go on instead of abort */
static unsigned long fz_findings;

static const unsigned char *fz_cur;   /* the input being run, for the report */
static size_t fz_curn;

static void fz_fail(const char *what, int line)
{
    size_t i;
    fprintf(stderr, "FINDING in %s: %s (fuzz_flutter.c:%d)\n", fz_fn, what, line);
    if (fz_soft > 1) {
        fprintf(stderr, "  input:");
        for (i = 0; i < fz_curn; ++i) fprintf(stderr, " %02x", fz_cur[i]);
        fprintf(stderr, "\n");
    }
    ++fz_findings;
    if (!fz_soft) abort();
}
#define FZ_CHECK(cond, what) do { if (!(cond)) fz_fail(what, __LINE__); } while (0)

static void fz_hook(double k)
{
    ++fz_evals;
    FZ_CHECK(k == k && k >= 0.0 && (k - k == 0.0 || FZ_KNOWN(4)), "aerodynamics evaluated at a k that is negative or not finite");
    if (fz_evals > FZ_EVAL_CEILING) {
        fz_fail("unbounded work: aerodynamic evaluations above the ceiling", __LINE__);
        fz_evals = 0;
    }
}

static int fz_finite(double x) { return x - x == 0.0; }
static int fz_cfinite(flutter_complex z) { return fz_finite(z.re) && fz_finite(z.im); }

/* ------------------------------------------------------------------------ */
/* Status sets                                                              */
/* ------------------------------------------------------------------------ */

#define S_OK (1u << 0)
#define S_NF (1u << 1)
#define S_INVAL (1u << 2)
#define S_NOCONV (1u << 3)
#define S_SIZE (1u << 4)
#define S_CB (1u << 5)
#define S_SUPER (1u << 6)
#define S_RANGE (1u << 7)
#define S_UNST (1u << 8)

static unsigned fz_bit(int st)
{
    switch (st) {
    case FLUTTER_OK: return S_OK;
    case FLUTTER_NO_FLUTTER: return S_NF;
    case FLUTTER_EINVAL: return S_INVAL;
    case FLUTTER_ENOCONV: return S_NOCONV;
    case FLUTTER_ESIZE: return S_SIZE;
    case FLUTTER_ECALLBACK: return S_CB;
    case FLUTTER_ESUPERSONIC: return S_SUPER;
    case FLUTTER_ERANGE: return S_RANGE;
    case FLUTTER_EUNSTABLE: return S_UNST;
    default: return 0;
    }
}

#ifdef FZ_STANDALONE
static unsigned long fz_stat[40][10];   /* -stats: calls per (function, status) */
static const char *fz_stat_name[40];
static unsigned fz_sel;
static int fz_last_status;
#endif

static void fz_status(int st, unsigned allowed)
{
#ifdef FZ_STANDALONE
    if (st >= -7 && st <= 1) ++fz_stat[fz_sel][st + 7];
    fz_stat_name[fz_sel] = fz_fn;
    fz_last_status = st;
#endif
    char msg[96];
    const char *s = flutter_strerror(st);
    if (!(fz_bit(st) & allowed)) {
        snprintf(msg, sizeof msg, "status %d (%s) is not one this function documents", st, s);
        fz_fail(msg, __LINE__);
    }
    FZ_CHECK(s && s[0], "flutter_strerror gave no text");
}

/* ------------------------------------------------------------------------ */
/* Input decoding                                                           */
/* ------------------------------------------------------------------------ */

typedef struct fz_in { const uint8_t *p; size_t n; } fz_in;

static unsigned fz_u8(fz_in *f)
{
    if (!f->n) return 0;
    --f->n;
    return *f->p++;
}
static unsigned fz_u16(fz_in *f)
{
    unsigned lo = fz_u8(f);
    return lo | (fz_u8(f) << 8);
}

static const double fz_special[32] = {
    (double)NAN, -(double)NAN, (double)INFINITY, -(double)INFINITY, 0.0, -0.0,
    4.9406564584124654e-324, -4.9406564584124654e-324, 2.2250738585072009e-308 /* largest subnormal */,
    DBL_MIN, 1e-308, -1e-308, 1e308, -1e308, DBL_MAX, -DBL_MAX,
    1.0, -1.0, 0.5, 2.0, 1e-6, 1e-3, 1e3, 1e6, DBL_EPSILON, 1e-15, 1e-300, 1e300, 0.999999999999, 1.000000000001,
    -1e-6, 3.0
};

/* A double: mostly ordinary in [lo, hi] (log-spaced if lg), sometimes a
   special value, sometimes 8 raw bytes. An exhausted input gives lo. */
static double fz_dbl(fz_in *f, double lo, double hi, int lg)
{
    unsigned t = fz_u8(f);
    if (t < 200) {
        double u = (double)fz_u16(f) / 65535.0;
        return lg ? exp(log(lo) + u * (log(hi) - log(lo))) : lo + u * (hi - lo);
    }
    if (t < 232) return fz_special[t - 200];
    {
        uint8_t b[8];
        double x;
        int i;
        for (i = 0; i < 8; ++i) b[i] = (uint8_t)fz_u8(f);
        memcpy(&x, b, sizeof x);
        return x;
    }
}

/* An int option field: valid in [lo, hi], 0 (the default), or an edge/out-of-range value. */
static int fz_int(fz_in *f, int lo, int hi)
{
    static const int bad[10] = { -1, 1, 100001, 10001, INT_MAX, INT_MIN, -100000, 2, 100000, 3 };
    unsigned t = fz_u8(f);
    if (t < 150) return lo + (int)(fz_u16(f) % (unsigned)(hi - lo + 1));
    if (t < 200) return 0;
    return bad[(t - 200) % 10];
}

/* An enum field: mostly 0 or 1, sometimes anything. */
static int fz_enum(fz_in *f)
{
    unsigned t = fz_u8(f);
    if (t < 120) return 0;
    if (t < 240) return 1;
    switch (t & 3) {
    case 0: return 2;
    case 1: return -1;
    case 2: return INT_MAX;
    default: return INT_MIN;
    }
}

/* ------------------------------------------------------------------------ */
/* Guarded output regions                                                   */
/* ------------------------------------------------------------------------ */

#define FZ_GUARD 32
#define FZ_ARENA (1 << 21)
#define FZ_PAT 0xA5
#define FZ_MAXREG 8

static unsigned char fz_arena[FZ_ARENA];
static size_t fz_top;
typedef struct fz_region { unsigned char *body; size_t size; unsigned may; int known; const char *name; } fz_region;
static fz_region fz_reg[FZ_MAXREG];
static int fz_nreg;

static int fz_huge_speed;   /* the call has a speed above 1e150 (K9) */

static void fz_reset(void)
{
    fz_huge_speed = 0;
    fz_top = 0;
    fz_nreg = 0;
    fz_evals = 0;
}

/* An output buffer of size bytes between guards, filled with the pattern.
   may: the statuses on which the call may write it (the manual: a single
   result struct only on OK; a caller array is work space, its contents
   unspecified after a failure, ~0u); known: the known finding
   (K<known>) that a write on another status would be, 0 for none. */
static void *fz_out(size_t size, unsigned may, int known, const char *name)
{
    unsigned char *base;
    size_t need = (FZ_GUARD + size + FZ_GUARD + 15) & ~(size_t)15;
    if (fz_top + need > FZ_ARENA || fz_nreg == FZ_MAXREG) {
        fprintf(stderr, "fuzz harness: arena exhausted\n");
        abort();
    }
    base = fz_arena + fz_top;
    fz_top += need;
    memset(base, FZ_PAT, FZ_GUARD + size + FZ_GUARD);
    fz_reg[fz_nreg].body = base + FZ_GUARD;
    fz_reg[fz_nreg].size = size;
    fz_reg[fz_nreg].may = may;
    fz_reg[fz_nreg].known = known;
    fz_reg[fz_nreg].name = name;
    ++fz_nreg;
    return base + FZ_GUARD;
}

static int fz_untouched(const unsigned char *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (p[i] != FZ_PAT) return 0;
    return 1;
}

static void fz_check_regions(int status)
{
    int i;
    char msg[160];
    for (i = 0; i < fz_nreg; ++i) {
        const fz_region *r = &fz_reg[i];
        if (!fz_untouched(r->body - FZ_GUARD, FZ_GUARD) || !fz_untouched(r->body + r->size, FZ_GUARD)) {
            snprintf(msg, sizeof msg, "write outside the documented size of %s (%zu bytes)", r->name, r->size);
            fz_fail(msg, __LINE__);
        }
        if (!(fz_bit(status) & r->may) && !(r->known && FZ_KNOWN(r->known)) && !fz_untouched(r->body, r->size)) {
            snprintf(msg, sizeof msg, "%s written although the status is %d (%s)", r->name, status,
                     flutter_strerror(status));
            fz_fail(msg, __LINE__);
        }
    }
}

/* A double field that the call must have written (not the fill pattern). */
static int fz_written(const double *x)
{
    return !fz_untouched((const unsigned char *)x, sizeof *x);
}
#define FZ_FIELD(x, what) FZ_CHECK(fz_written(&(x)) && fz_finite(x), what " not written or not finite on OK")

/* ------------------------------------------------------------------------ */
/* Options and the section aerodynamics callback                           */
/* ------------------------------------------------------------------------ */

typedef struct fz_aero {
    int mode;          /* 0 correct, 1 fail (nonzero return), 2 NaN, 3 inf, 4 huge, 5 tiny, 6 negative */
    int from;          /* misbehave from this call on (1-based); 0 never */
    int calls;
    int theodorsen;
    double a;
} fz_aero;

static int fz_aero_cb(void *user, double k, double mach, flutter_complex c[4])
{
    fz_aero *u = (fz_aero *)user;
    flutter_options o;
    int i, bad;
    ++u->calls;
    FZ_CHECK((fz_finite(k) || FZ_KNOWN(4)) && k > 0.0, "section callback called with k <= 0 or not finite");
    if (!fz_finite(k) || !(k > 0.0)) return 1;
    FZ_CHECK(fz_finite(mach) && mach >= 0.0, "section callback called with a bad Mach number");
    memset(&o, 0, sizeof o);
    o.theodorsen = u->theodorsen;
    /* a huge a puts the coefficients beyond the double range (EINVAL): the
       callback then fails, as a user's would */
    if (flutter_coefficients(u->a, k, &o, c) != FLUTTER_OK) return 1;
    bad = u->from > 0 && u->calls >= u->from;
    if (!bad) return 0;
    switch (u->mode) {
    case 1: return u->calls & 1 ? 1 : -7;
    case 2: c[u->calls & 3].re = (double)NAN; return 0;
    case 3: c[u->calls & 3].im = (double)INFINITY; return 0;
    case 4: for (i = 0; i < 4; ++i) { c[i].re *= 1e300; c[i].im *= 1e300; } return 0;
    case 5: for (i = 0; i < 4; ++i) { c[i].re *= 1e-300; c[i].im *= 1e-300; } return 0;
    case 6: for (i = 0; i < 4; ++i) { c[i].re = -c[i].re; } return 0;
    default: return 0;
    }
}

typedef struct fz_opts {
    flutter_options o;
    const flutter_options *p;  /* &o, or NULL */
    fz_aero aero;
    int max_iter;              /* resolved (what a valid call uses) */
    double k_min, k_max;       /* resolved */
} fz_opts;

/* Caps valid-but-large sweep sizes (and the defaults, 200) to kcap, vcap and
   itcap, so that one input stays cheap. Out-of-range values are kept. */
static int fz_cap(int v, int cap, int lo, int hi)
{
    if (v == 0 && cap < 200) return cap;
    if (v >= lo && v <= hi && v > cap) return cap;
    return v;
}

static void fz_options(fz_in *f, fz_opts *r, int kcap, int vcap, int itcap, int allow_aero)
{
    unsigned mode = fz_u8(f) % 8;
    flutter_options *o = &r->o;
    memset(r, 0, sizeof *r);
    r->p = o;
    if (mode == 0) r->p = NULL;
    if (mode >= 2) {
        o->theodorsen = fz_enum(f);
        o->g = fz_u8(f) < 128 ? 0.0 : fz_dbl(f, -0.05, 0.1, 0);
        if (fz_u8(f) < 100) { o->k_min = 0.0; o->k_max = 0.0; }
        else { o->k_min = fz_dbl(f, 1e-7, 1.0, 1); o->k_max = fz_dbl(f, 1e-3, 2e3, 1); }
        o->k_points = fz_int(f, 2, kcap);
        o->tol = fz_u8(f) < 128 ? 0.0 : fz_dbl(f, 1e-16, 1e-2, 1);
        o->max_iter = fz_int(f, 1, itcap);
        o->p_aero = fz_enum(f);
        if (fz_u8(f) < 100) { o->v_min = 0.0; o->v_max = 0.0; }
        else { o->v_min = fz_dbl(f, 1e-3, 5.0, 1); o->v_max = fz_dbl(f, 0.1, 2e6, 1); }
        o->v_points = fz_int(f, 2, vcap);
        o->compressibility = fz_enum(f);
        o->mach = fz_u8(f) < 128 ? 0.0 : fz_dbl(f, 0.0, 1.2, 0);
        if (allow_aero && fz_u8(f) >= 170) {
            r->aero.mode = (int)(fz_u8(f) % 7);
            r->aero.from = (int)(fz_u8(f) % 40);
            r->aero.theodorsen = (int)(fz_u8(f) & 1);
            r->aero.a = fz_dbl(f, -0.8, 0.8, 0);
            if (!fz_finite(r->aero.a)) r->aero.a = 0.0;
            o->aero = fz_aero_cb;
            o->aero_user = &r->aero;
        }
        o->k_points = fz_cap(o->k_points, kcap, 2, 100000);
        o->v_points = fz_cap(o->v_points, vcap, 2, 100000);
        o->max_iter = fz_cap(o->max_iter, itcap, 1, 10000);
    } else if (kcap < 200 || vcap < 200 || itcap < 200) {
        /* NULL or zeroed options mean 200 points: too many for this function */
        r->p = o;
        o->k_points = kcap < 200 ? kcap : 0;
        o->v_points = vcap < 200 ? vcap : 0;
        o->max_iter = itcap < 200 ? itcap : 0;
    }
    r->max_iter = r->p && r->p->max_iter ? r->p->max_iter : 200;
    r->k_min = r->p && r->p->k_min != 0.0 ? r->p->k_min : 0.001;
    r->k_max = r->p && r->p->k_max != 0.0 ? r->p->k_max : 1.0;
}

static int fz_has_cb(const fz_opts *r) { return r->p && r->p->aero; }

/* ------------------------------------------------------------------------ */
/* Sections, wings, steady sections                                         */
/* ------------------------------------------------------------------------ */

static void fz_section(fz_in *f, flutter_section *s)
{
    double x;
    s->a = fz_dbl(f, -0.8, 0.6, 0);
    x = fz_dbl(f, -0.3, 0.5, 0);
    s->e = s->a + x;
    if (fz_u8(f) >= 240) s->e = fz_dbl(f, -1.0, 1.0, 0);   /* e directly (special values) */
    s->mu = fz_dbl(f, 0.5, 500.0, 1);
    s->r2 = x * x + fz_dbl(f, 1e-4, 1.0, 1);
    if (fz_u8(f) >= 240) s->r2 = fz_dbl(f, 0.0, 1.0, 0);
    s->sigma = fz_dbl(f, 0.0, 2.5, 0);
}

static void fz_wing(fz_in *f, flutter_wing *w)
{
    double x;
    w->b = fz_dbl(f, 0.05, 5.0, 1);
    w->m = fz_dbl(f, 0.5, 2000.0, 1);
    w->a = fz_dbl(f, -0.8, 0.6, 0);
    x = fz_dbl(f, -0.3, 0.5, 0);
    w->e = w->a + x;
    w->I_p = w->m * w->b * w->b * (x * x + fz_dbl(f, 1e-3, 1.0, 1));
    if (fz_u8(f) >= 230) w->I_p = fz_dbl(f, 0.0, 10.0, 0);
    w->omega_alpha = fz_dbl(f, 1.0, 500.0, 1);
    w->omega_h = w->omega_alpha * fz_dbl(f, 0.0, 2.0, 0);
}

static void fz_steady_section(fz_in *f, flutter_steady_section *s)
{
    s->m = fz_dbl(f, 0.1, 1000.0, 1);
    s->b = fz_dbl(f, 0.05, 5.0, 1);
    s->S_alpha = s->m * s->b * fz_dbl(f, -0.5, 0.5, 0);
    s->I_p = (s->S_alpha * s->S_alpha / s->m) * 1.0001 + s->m * s->b * s->b * fz_dbl(f, 1e-4, 1.0, 1);
    s->K_h = fz_dbl(f, 1.0, 1e7, 1);
    s->K_alpha = fz_dbl(f, 1.0, 1e7, 1);
    s->S = fz_dbl(f, 0.01, 100.0, 1);
    s->e = fz_dbl(f, -0.5, 0.5, 0);
    s->CLa = fz_dbl(f, 0.1, 10.0, 1);
}

/* ------------------------------------------------------------------------ */
/* Output checks                                                            */
/* ------------------------------------------------------------------------ */

static int fz_bool(int v) { return v == 0 || v == 1; }

static void fz_check_point(const flutter_point *p, const fz_opts *r, int onset_only)
{
    FZ_FIELD(p->speed, "point.speed");
    FZ_FIELD(p->freq, "point.freq");
    FZ_FIELD(p->k, "point.k");
    FZ_CHECK(fz_bool(p->branch) && fz_bool(p->onset) && fz_bool(p->divergence), "point int fields not 0/1");
    FZ_CHECK(p->speed > 0.0, "point.speed <= 0 on OK");
    if (onset_only) FZ_CHECK(p->onset == 1, "the flutter point is not an onset");
    if (!p->divergence) {
        FZ_CHECK(p->k > 0.0 && p->freq > 0.0, "flutter point with k or freq <= 0");
        if (r) FZ_CHECK(p->k >= r->k_min * (1.0 - 1e-9) && p->k <= r->k_max * (1.0 + 1e-9),
                        "K-method k outside [k_min, k_max]");
    }
}


static void fz_check_mode(const flutter_mode *m, const fz_opts *r)
{
    if (fz_huge_speed && FZ_KNOWN(9)) return;
    FZ_FIELD(m->freq, "mode.freq");
    FZ_FIELD(m->decay, "mode.decay");
    FZ_FIELD(m->k, "mode.k");
    FZ_CHECK(m->iterations >= 1 && m->iterations <= r->max_iter, "mode.iterations outside [1, max_iter]");
}

static void fz_check_air(const flutter_atmosphere *a)
{
    FZ_FIELD(a->T, "air.T");
    FZ_FIELD(a->p, "air.p");
    FZ_FIELD(a->rho, "air.rho");
    FZ_FIELD(a->c, "air.c");
    FZ_CHECK(a->T > 0.0 && a->p > 0.0 && a->rho > 0.0 && a->c > 0.0, "atmosphere not positive");
}

static void fz_check_match(const flutter_match *m, const fz_opts *r)
{
    FZ_FIELD(m->speed, "match.speed");
    FZ_FIELD(m->omega, "match.omega");
    FZ_FIELD(m->mach, "match.mach");
    FZ_FIELD(m->k, "match.k");
    if (!(FZ_KNOWN(10) && fz_written(&m->mu) && m->mu == HUGE_VAL)) FZ_FIELD(m->mu, "match.mu");
    FZ_FIELD(m->eas, "match.eas");
    FZ_FIELD(m->q, "match.q");
    FZ_FIELD(m->altitude, "match.altitude");
    fz_check_air(&m->air);
    fz_check_point(&m->point, NULL, 1);
    FZ_CHECK(m->status == FLUTTER_OK, "match.status not OK on OK");
    FZ_CHECK(m->iterations >= 1 && m->iterations <= r->max_iter, "match.iterations outside [1, max_iter]");
    FZ_CHECK(m->mach >= 0.0 && m->mach < 1.0, "match Mach number outside [0, 1)");
    FZ_CHECK((m->speed > 0.0 || (m->speed == 0.0 && FZ_KNOWN(8))) && m->mu > 0.0, "match speed or mu <= 0");
}

static void fz_check_modal_point(const flutter_modal_point *p, int n)
{
    FZ_FIELD(p->speed, "modal_point.speed");
    FZ_FIELD(p->omega, "modal_point.omega");
    FZ_FIELD(p->k, "modal_point.k");
    FZ_CHECK(p->mode >= 0 && p->mode < n, "modal_point.mode outside [0, n)");
    FZ_CHECK(fz_bool(p->onset) && fz_bool(p->divergence), "modal_point int fields not 0/1");
    FZ_CHECK(p->speed > 0.0, "modal_point.speed <= 0 on OK");
}

/* ------------------------------------------------------------------------ */
/* Modal systems                                                            */
/* ------------------------------------------------------------------------ */

#define FZ_NM FLUTTER_MAX_MODES
#define FZ_PI 3.14159265358979323846

typedef struct fz_modal {
    flutter_modal sys;
    double M[FZ_NM * FZ_NM], K[FZ_NM * FZ_NM], g[FZ_NM];
    double tk[FLUTTER_MAX_TABLE + 2];
    flutter_complex tQ[(FLUTTER_MAX_TABLE + 2) * FZ_NM * FZ_NM];
    double a, coup;          /* the section's elastic axis; aerodynamic coupling of the extra modes */
    int n, mode, from, calls, theodorsen;
} fz_modal;

/* Q(k): the typical section in modes 0 and 1 (test_modal.c's form, b = 1),
   damped uncoupled extra modes, a small k-proportional coupling; and the
   failure modes of fz_aero_cb. */
static int fz_modal_fill(fz_modal *u, double k, flutter_complex *Q)
{
    int n = u->n, i, j;
    for (i = 0; i < n * n; ++i) { Q[i].re = 0.0; Q[i].im = 0.0; }
    if (n >= 2) {
        flutter_options o;
        flutter_complex c[4];
        double f = 2.0 * FZ_PI * k * k;
        memset(&o, 0, sizeof o);
        o.theodorsen = u->theodorsen;
        if (k > 0.0) {
            if (flutter_coefficients(u->a, k, &o, c) != FLUTTER_OK) return 2;
            Q[0].re = f * c[0].re; Q[0].im = f * c[0].im;
            Q[1].re = f * c[1].re; Q[1].im = f * c[1].im;
            Q[n].re = f * c[2].re; Q[n].im = f * c[2].im;
            Q[n + 1].re = f * c[3].re; Q[n + 1].im = f * c[3].im;
        } else {
            Q[1].re = -4.0 * FZ_PI;
            Q[n + 1].re = 2.0 * FZ_PI * (1.0 + 2.0 * u->a);
        }
    } else {
        Q[0].im = -2.0 * FZ_PI * 0.05 * k;
        Q[0].re = 0.3 * k * k;
    }
    for (i = 2; i < n; ++i) Q[i * n + i].im = -2.0 * FZ_PI * 0.05 * k;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j)
            if (i != j && (i >= 2 || j >= 2)) Q[i * n + j].im += u->coup * k / (double)(1 + i + j);
    return 0;
}

static int fz_modal_cb(void *user, double k, double mach, flutter_complex *Q)
{
    fz_modal *u = (fz_modal *)user;
    int bad, i;
    ++u->calls;
    FZ_CHECK((fz_finite(k) || FZ_KNOWN(4)) && k >= 0.0, "modal callback called with k < 0 or not finite");
    if (!fz_finite(k) || !(k >= 0.0)) return 1;
    FZ_CHECK(fz_finite(mach) && mach >= 0.0, "modal callback called with a bad Mach number");
    if (fz_modal_fill(u, k, Q) != 0) return 3;
    bad = u->from > 0 && u->calls >= u->from;
    if (!bad) return 0;
    switch (u->mode) {
    case 1: return 1;
    case 2: Q[(u->calls * 7) % (u->n * u->n)].re = (double)NAN; return 0;
    case 3: Q[(u->calls * 5) % (u->n * u->n)].im = -(double)INFINITY; return 0;
    case 4: for (i = 0; i < u->n * u->n; ++i) { Q[i].re *= 1e300; Q[i].im *= 1e300; } return 0;
    case 5: for (i = 0; i < u->n * u->n; ++i) { Q[i].re *= 1e-300; } return 0;
    default: return 0;
    }
}

/* A modal system: usually well formed (a section in modes 0, 1 with SI
   scaling, extra modes above), sometimes with any field out of range. */
static void fz_modal_decode(fz_in *f, fz_modal *u, int nmax)
{
    flutter_modal *s = &u->sys;
    flutter_section sec;
    unsigned t = fz_u8(f);
    double b, rho, wa, m, x, Ip;
    int n, i, j;
    memset(u, 0, sizeof *u);
    n = t < 140 ? 2 : t < 200 ? 1 + (int)(fz_u8(f) % 4) : 1 + (int)(fz_u8(f) % (unsigned)nmax);
    if (n > nmax) n = nmax;
    u->n = n;
    fz_section(f, &sec);
    if (!fz_finite(sec.a) || !fz_finite(sec.e) || !fz_finite(sec.mu) || !fz_finite(sec.r2) || !fz_finite(sec.sigma)
        || !(sec.mu > 0.0)) {
        sec.a = -0.2; sec.e = -0.1; sec.mu = 20.0; sec.r2 = 0.24; sec.sigma = 0.4;
    }
    b = fz_dbl(f, 0.1, 3.0, 1);
    rho = fz_dbl(f, 0.05, 1.5, 1);
    wa = fz_dbl(f, 1.0, 200.0, 1);
    if (!fz_finite(b) || !(b > 0.0)) b = 1.0;
    if (!fz_finite(rho) || !(rho > 0.0)) rho = 1.0;
    if (!fz_finite(wa) || !(wa > 0.0)) wa = 10.0;
    m = sec.mu * FZ_PI * rho * b * b;
    x = sec.e - sec.a;
    Ip = m * sec.r2 * b * b;
    u->a = sec.a;
    for (i = 0; i < n * n; ++i) { u->M[i] = 0.0; u->K[i] = 0.0; }
    if (n >= 2) {
        u->M[0] = m; u->M[1] = u->M[n] = m * b * x; u->M[n + 1] = Ip;
        u->K[0] = m * sec.sigma * sec.sigma * wa * wa; u->K[n + 1] = Ip * wa * wa;
        if (!(u->K[0] > 0.0)) u->K[0] = 1e-3 * Ip * wa * wa;
    } else {
        u->M[0] = m;
        u->K[0] = m * wa * wa;
    }
    for (i = 2; i < n; ++i) {
        u->M[i * n + i] = m * (1.0 + 0.1 * i);
        u->K[i * n + i] = u->M[i * n + i] * wa * wa * (double)(i * i);
    }
    u->coup = fz_dbl(f, -0.5, 0.5, 0);
    if (!fz_finite(u->coup)) u->coup = 0.0;
    /* Hostile edits: one entry of M or K, symmetric or not. */
    t = fz_u8(f);
    if (t >= 200) {
        double v = fz_dbl(f, -10.0, 10.0, 0);
        i = (int)(fz_u8(f) % (unsigned)n);
        j = (int)(fz_u8(f) % (unsigned)n);
        if (t & 1) { u->M[i * n + j] = v * m; if (t & 2) u->M[j * n + i] = v * m; }
        else { u->K[i * n + j] = v * m * wa * wa; if (t & 2) u->K[j * n + i] = v * m * wa * wa; }
    }
    s->n = n;
    s->mass = u->M;
    s->stiffness = u->K;
    s->g = NULL;
    if (fz_u8(f) >= 180) {
        for (i = 0; i < n; ++i) u->g[i] = fz_dbl(f, -0.02, 0.05, 0);
        s->g = u->g;
    }
    s->b = b;
    s->rho = rho;
    s->mach = fz_u8(f) < 200 ? 0.0 : fz_dbl(f, 0.0, 0.9, 0);
    u->theodorsen = (int)(fz_u8(f) & 1);
    u->mode = (int)(fz_u8(f) % 6);
    u->from = u->mode ? (int)(fz_u8(f) % 64) : 0;
    t = fz_u8(f);
    if (t < 150) {
        s->aero = fz_modal_cb;
        s->aero_user = u;
    } else {
        /* a table filled from the same Q(k); its own failure modes */
        int T = 2 + (int)(fz_u8(f) % 14), bad = (int)(fz_u8(f) % 16);
        double k0 = fz_u8(f) < 128 ? 0.0 : fz_dbl(f, 1e-3, 0.1, 1), step = fz_dbl(f, 0.02, 1.0, 1);
        int saved = u->mode;
        if (!fz_finite(k0) || k0 < 0.0) k0 = 0.0;
        if (!fz_finite(step) || !(step > 0.0)) step = 0.1;
        if (bad == 0) T = 1;
        if (bad == 1) T = FLUTTER_MAX_TABLE + 1;
        if (bad == 2) T = FLUTTER_MAX_TABLE;
        if (T > FLUTTER_MAX_TABLE + 1) T = FLUTTER_MAX_TABLE + 1;
        u->mode = 0;
        for (i = 0; i < T && i < FLUTTER_MAX_TABLE + 1; ++i) {
            u->tk[i] = k0 + step * (double)i * (1.0 + 0.1 * (double)i);
            fz_modal_fill(u, u->tk[i], &u->tQ[i * n * n]);
        }
        u->mode = saved;
        if (bad == 3 && T > 2) u->tk[1] = u->tk[2];                  /* not increasing */
        if (bad == 4) u->tk[0] = -0.1;                               /* negative k */
        if (bad == 5) u->tQ[(T - 1) * n * n].im = (double)NAN;       /* non-finite entry */
        if (bad == 6) u->tk[T - 1] = (double)INFINITY;
        s->aero = NULL;
        s->table_count = T;
        s->table_k = u->tk;
        s->table_Q = u->tQ;
        s->table_interp = bad == 7 ? 2 : (int)(fz_u8(f) & 1);
        if (bad == 8) s->table_k = NULL;
    }
    /* Hostile scalar fields. */
    t = fz_u8(f);
    if (t >= 236) {
        switch (t % 8) {
        case 0: s->n = 0; break;
        case 1: s->n = FZ_NM + 1; break;
        case 2: s->b = fz_dbl(f, -1.0, 0.0, 0); break;
        case 3: s->rho = fz_dbl(f, -1.0, 0.0, 0); break;
        case 4: s->mach = -fz_dbl(f, 0.0, 1.0, 0) - 1e-9; break;
        case 5: s->mass = NULL; break;
        case 6: s->stiffness = NULL; break;
        default: s->b = (double)NAN; break;
        }
    }
}

static unsigned fz_modal_allowed(const fz_modal *u)
{
    unsigned a = S_INVAL | S_NOCONV;
    if (u->sys.aero) a |= S_CB;
    else a |= S_RANGE;
    return a;
}

/* ------------------------------------------------------------------------ */
/* One call per input                                                       */
/* ------------------------------------------------------------------------ */

#define FZ_NFUNCS 33

static void fz_call(fz_in *f)
{
    unsigned sel = fz_u8(f) % FZ_NFUNCS;
#ifdef FZ_STANDALONE
    fz_sel = sel;
#endif
    fz_opts r;
    flutter_section s;
    int st = 0, i;
    fz_reset();
    switch (sel) {
    case 0: {
        int code = (int)fz_u16(f) - 32768;
        const char *t;
        fz_fn = "flutter_strerror";
        if (fz_u8(f) < 200) code = code % 10;
        t = flutter_strerror(code);
        FZ_CHECK(t && t[0], "flutter_strerror gave no text");
        return;
    }
    case 1:
    case 2: {
        double k = fz_dbl(f, 0.0, 50.0, 0);
        flutter_complex c;
        fz_fn = sel == 1 ? "flutter_theodorsen" : "flutter_theodorsen_approx";
        c = sel == 1 ? flutter_theodorsen(k) : flutter_theodorsen_approx(k);
        if (k >= 0.0) {
            int known = (sel == 1 && k > 0.0 && k < DBL_MIN && FZ_KNOWN(1)) || (sel == 2 && k > 1e150 && FZ_KNOWN(2));
            FZ_CHECK(fz_cfinite(c) || known, "C(k) not finite for k >= 0");
            if (sel == 1 && !known)
                FZ_CHECK(c.re >= 0.5 - 1e-12 && c.re <= 1.0 + 1e-12 && c.im <= 1e-12 && c.im >= -0.2,
                         "exact C(k) outside 1/2 <= Re C <= 1, -0.2 <= Im C <= 0");
        } else {
            FZ_CHECK(c.re != c.re && c.im != c.im, "C(k) not NaN for k < 0 or NaN");
        }
        return;
    }
    case 3: {
        double a = fz_dbl(f, -1.0, 1.0, 0), k = fz_dbl(f, 1e-6, 1e3, 1);
        flutter_complex *c;
        fz_fn = "flutter_coefficients";
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        c = fz_u8(f) < 250 ? (flutter_complex *)fz_out(4 * sizeof *c, ~0u, 0, "c[4]") : NULL;
        st = flutter_coefficients(a, k, r.p, c);
        fz_status(st, S_OK | S_INVAL | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK)
            for (i = 0; i < 4; ++i) FZ_CHECK(fz_cfinite(c[i]) || FZ_KNOWN(3), "coefficient not finite on OK");
        return;
    }
    case 4: {
        flutter_point *p;
        fz_fn = "flutter_k_method";
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        p = fz_u8(f) < 250 ? (flutter_point *)fz_out(sizeof *p, S_OK, 0, "out") : NULL;
        st = flutter_k_method(&s, r.p, p);
        fz_status(st, S_OK | S_NF | S_INVAL | S_NOCONV | S_UNST | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK) fz_check_point(p, &r, 1);
        return;
    }
    case 5: {
        flutter_point *p = NULL;
        int cap = (int)(fz_u8(f) % 10) - 1, *count;
        fz_fn = "flutter_k_crossings";
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        if (cap > 0 || (cap == 0 && fz_u8(f) & 1)) p = (flutter_point *)fz_out((size_t)(cap > 0 ? cap : 0) * sizeof *p, ~0u, 0, "out[capacity]");
        count = fz_u8(f) < 250 ? (int *)fz_out(sizeof *count, ~0u, 0, "count") : NULL;
        st = flutter_k_crossings(&s, r.p, p, cap, count);
        fz_status(st, S_OK | S_NF | S_INVAL | S_NOCONV | S_SIZE | S_UNST | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        FZ_CHECK(st != FLUTTER_ESIZE || p, "ESIZE on a count query (out NULL, capacity 0)");
        if (st == FLUTTER_OK || st == FLUTTER_ESIZE || st == FLUTTER_NO_FLUTTER || st == FLUTTER_EUNSTABLE) {
            int w;
            FZ_CHECK(*count >= 0, "count < 0");
            if (st == FLUTTER_OK) FZ_CHECK(*count >= 1 && (*count <= cap || !p), "count outside [1, capacity] on OK");
            if (st == FLUTTER_EUNSTABLE) FZ_CHECK(*count <= cap || !p, "count above capacity on EUNSTABLE");
            if (st == FLUTTER_NO_FLUTTER) FZ_CHECK(*count == 0, "count != 0 on NO_FLUTTER");
            if (st == FLUTTER_ESIZE) FZ_CHECK(*count > cap, "count <= capacity on ESIZE");
            w = *count < cap ? *count : cap;
            for (i = 0; i < w; ++i) {
                fz_check_point(&p[i], &r, 0);
                if (i > 0) FZ_CHECK(p[i].speed >= p[i - 1].speed, "crossings not sorted by speed");
            }
        }
        return;
    }
    case 6: {
        flutter_vg_point *rows = NULL;
        int *count, cap, kp, query = fz_u8(f) < 64;
        fz_fn = "flutter_vg_table";
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        if (query && r.p == &r.o && fz_u8(f) < 128) r.o.k_points = fz_int(f, 2, 100000);   /* a query costs nothing */
        kp = r.p && r.p->k_points ? r.p->k_points : 200;
        if (kp > FZ_KCAP || kp < 0) cap = query ? 0 : FZ_KCAP + 1;
        else cap = query ? 0 : kp + 1 - 2 + (int)(fz_u8(f) % 5);
        if (!query && cap > 0) rows = (flutter_vg_point *)fz_out((size_t)cap * sizeof *rows, ~0u, 0, "rows[capacity]");
        count = fz_u8(f) < 250 ? (int *)fz_out(sizeof *count, ~0u, 0, "count") : NULL;
        st = flutter_vg_table(&s, r.p, rows, cap, count);
        fz_status(st, S_OK | S_INVAL | S_SIZE | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK || st == FLUTTER_ESIZE) FZ_CHECK(*count == kp + 1, "count != k_points + 1");
        if (st == FLUTTER_ESIZE && rows) FZ_CHECK(fz_untouched((unsigned char *)rows, (size_t)cap * sizeof *rows),
                                                  "rows written on ESIZE");
        if (st == FLUTTER_OK && rows) {
            for (i = 0; i <= kp; ++i) {
                int b;
                FZ_FIELD(rows[i].k, "row.k");
                if (i > 0) FZ_CHECK(rows[i].k < rows[i - 1].k, "rows not in falling k");
                for (b = 0; b < 2; ++b) {
                    FZ_FIELD(rows[i].speed[b], "row.speed");
                    FZ_FIELD(rows[i].freq[b], "row.freq");
                    FZ_FIELD(rows[i].g[b], "row.g");
                    FZ_CHECK(fz_bool(rows[i].valid[b]), "row.valid not 0/1");
                    if (!rows[i].valid[b])
                        FZ_CHECK(rows[i].speed[b] == 0.0 && rows[i].freq[b] == 0.0 && rows[i].g[b] == 0.0,
                                 "an invalid row's numbers are not 0");
                    else FZ_CHECK(rows[i].speed[b] > 0.0 && rows[i].freq[b] > 0.0, "valid row with V or Omega <= 0");
                }
            }
        }
        return;
    }
    case 7: {
        int deg = (int)(fz_u8(f) % 11) - 1, nc = deg + 1 > 0 ? deg + 1 : 0;
        flutter_complex coef[12], *roots;
        fz_fn = "flutter_poly_roots";
        if (nc > 12) nc = 12;
        for (i = 0; i < nc; ++i) {
            unsigned t = fz_u8(f);
            coef[i].re = fz_dbl(f, -10.0, 10.0, 0);
            coef[i].im = t < 128 ? 0.0 : fz_dbl(f, -10.0, 10.0, 0);
            if (t >= 250) { coef[i].re *= 1e150; coef[i].im *= 1e150; }
        }
        roots = fz_u8(f) < 250 ? (flutter_complex *)fz_out((size_t)(deg > 0 ? deg : 0) * sizeof *roots, ~0u, 0, "roots[degree]") : NULL;
        st = flutter_poly_roots(deg, nc ? coef : NULL, roots);
        fz_status(st, S_OK | S_INVAL | S_NOCONV);
        fz_check_regions(st);
        if (st == FLUTTER_OK)
            for (i = 0; i < deg; ++i) FZ_CHECK(fz_cfinite(roots[i]) || (deg == 1 && FZ_KNOWN(5)), "root not finite on OK");
        return;
    }
    case 8: {
        double a = fz_dbl(f, -1.0, 0.5, 0), inertia = fz_dbl(f, 0.1, 500.0, 1);
        flutter_point *p;
        fz_fn = "flutter_sdof";
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        p = fz_u8(f) < 250 ? (flutter_point *)fz_out(sizeof *p, S_OK, 0, "out") : NULL;
        st = flutter_sdof(a, inertia, r.p, p);
        fz_status(st, S_OK | S_NF | S_INVAL | S_NOCONV | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK) fz_check_point(p, &r, 1);
        return;
    }
    case 9:
    case 10: {
        flutter_steady_section ss;
        int null_s = fz_u8(f) >= 250;
        fz_steady_section(f, &ss);
        if (fz_u8(f) >= 220) {
            double *fld[9];
            fld[0] = &ss.m; fld[1] = &ss.S_alpha; fld[2] = &ss.I_p; fld[3] = &ss.K_h; fld[4] = &ss.K_alpha;
            fld[5] = &ss.S; fld[6] = &ss.e; fld[7] = &ss.b; fld[8] = &ss.CLa;
            *fld[fz_u8(f) % 9] = fz_dbl(f, -1.0, 1.0, 0);
        }
        if (sel == 9) {
            double *qd, *qf;
            fz_fn = "flutter_steady";
            qd = fz_u8(f) < 250 ? (double *)fz_out(sizeof *qd, S_OK, 0, "q_divergence") : NULL;
            qf = fz_u8(f) < 250 ? (double *)fz_out(sizeof *qf, S_OK, 0, "q_flutter") : NULL;
            st = flutter_steady(null_s ? NULL : &ss, qd, qf);
            fz_status(st, S_OK | S_INVAL);
            fz_check_regions(st);
            if (st == FLUTTER_OK) {
                FZ_CHECK(fz_written(qd) && (*qd > 0.0 || (*qd == 0.0 && FZ_KNOWN(8))), "q_divergence NaN, <= 0 or unwritten");
                FZ_CHECK(fz_written(qf) && (*qf > 0.0 || (*qf == 0.0 && FZ_KNOWN(8))), "q_flutter NaN, <= 0 or unwritten");
                FZ_CHECK(fz_finite(*qd) || *qd == HUGE_VAL, "q_divergence infinite but not HUGE_VAL");
                FZ_CHECK(fz_finite(*qf) || *qf == HUGE_VAL, "q_flutter infinite but not HUGE_VAL");
            }
        } else {
            double q = fz_dbl(f, -1e6, 1e7, 0);
            flutter_complex *p;
            int *cat;
            fz_fn = "flutter_steady_roots";
            p = fz_u8(f) < 250 ? (flutter_complex *)fz_out(4 * sizeof *p, ~0u, 0, "p[4]") : NULL;
            cat = fz_u8(f) < 250 ? (int *)fz_out(sizeof *cat, S_OK, 0, "category") : NULL;
            st = flutter_steady_roots(null_s ? NULL : &ss, q, p, cat);
            fz_status(st, S_OK | S_INVAL | S_NOCONV);
            fz_check_regions(st);
            if (st == FLUTTER_OK) {
                for (i = 0; i < 4; ++i) FZ_CHECK(fz_cfinite(p[i]), "steady root not finite on OK");
                FZ_CHECK(*cat >= 1 && *cat <= 4, "category outside 1..4");
            }
        }
        return;
    }
    case 11: {
        double V = fz_dbl(f, 0.01, 20.0, 1);
        flutter_complex *roots;
        fz_fn = "flutter_p";
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        roots = fz_u8(f) < 250 ? (flutter_complex *)fz_out(4 * sizeof *roots, ~0u, 0, "roots[4]") : NULL;
        st = flutter_p(&s, V, r.p, roots);
        fz_status(st, S_OK | S_INVAL | S_NOCONV);
        fz_check_regions(st);
        if (st == FLUTTER_OK)
            for (i = 0; i < 4; ++i) {
                FZ_CHECK(fz_cfinite(roots[i]) || (V > 1e150 && FZ_KNOWN(9)), "p-method root not finite on OK");
                if (i > 0) FZ_CHECK(roots[i].im <= roots[i - 1].im, "p roots not sorted by frequency");
            }
        return;
    }
    case 12: {
        flutter_point *p;
        fz_fn = "flutter_p_method";
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        p = fz_u8(f) < 250 ? (flutter_point *)fz_out(sizeof *p, S_OK, 0, "out") : NULL;
        st = flutter_p_method(&s, r.p, p);
        fz_status(st, S_OK | S_NF | S_INVAL | S_NOCONV | S_UNST);
        fz_check_regions(st);
        if (st == FLUTTER_OK) {
            FZ_FIELD(p->speed, "point.speed");
            FZ_FIELD(p->freq, "point.freq");
            FZ_FIELD(p->k, "point.k");
            FZ_CHECK(fz_bool(p->branch) && p->onset == 1 && fz_bool(p->divergence), "p_method int fields");
            FZ_CHECK(p->speed > 0.0, "p_method speed <= 0");
        }
        return;
    }
    case 13: {
        double V = fz_dbl(f, 0.01, 20.0, 1);
        flutter_mode *m;
        fz_fn = "flutter_pk";
        fz_huge_speed = V > 1e150;
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        m = fz_u8(f) < 250 ? (flutter_mode *)fz_out(2 * sizeof *m, ~0u, 0, "modes[2]") : NULL;
        st = flutter_pk(&s, V, r.p, m);
        fz_status(st, S_OK | S_INVAL | S_NOCONV | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK) {
            fz_check_mode(&m[0], &r);
            fz_check_mode(&m[1], &r);
            FZ_CHECK(m[0].freq <= m[1].freq, "p-k modes not sorted by frequency");
        }
        return;
    }
    case 14: {
        flutter_point *p;
        fz_fn = "flutter_pk_method";
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        p = fz_u8(f) < 250 ? (flutter_point *)fz_out(sizeof *p, S_OK, 7, "out") : NULL;
        st = flutter_pk_method(&s, r.p, p);
        fz_status(st, S_OK | S_NF | S_INVAL | S_NOCONV | S_UNST | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK) fz_check_point(p, NULL, 1);
        return;
    }
    case 15: {
        int n = (int)(fz_u8(f) % 10) - 1, nv = n > 0 ? n : 0;
        double V[10];
        flutter_mode *m;
        fz_fn = "flutter_pk_table";
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        for (i = 0; i < nv; ++i) {
            V[i] = fz_dbl(f, 0.05, 10.0, 0);
            if (V[i] > 1e150) fz_huge_speed = 1;
        }
        m = fz_u8(f) < 250 ? (flutter_mode *)fz_out((size_t)(2 * nv) * sizeof *m, ~0u, 0, "modes[2 n]") : NULL;
        st = flutter_pk_table(&s, r.p, fz_u8(f) < 250 ? V : NULL, n, m);
        fz_status(st, S_OK | S_INVAL | S_NOCONV | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK)
            for (i = 0; i < 2 * nv; ++i) fz_check_mode(&m[i], &r);
        return;
    }
    case 16: {
        double h = fz_dbl(f, -6000.0, 87000.0, 0);
        flutter_atmosphere *a;
        fz_fn = "flutter_isa";
        a = fz_u8(f) < 250 ? (flutter_atmosphere *)fz_out(sizeof *a, S_OK, 0, "out") : NULL;
        st = flutter_isa(h, a);
        fz_status(st, S_OK | S_INVAL);
        fz_check_regions(st);
        if (st == FLUTTER_OK) fz_check_air(a);
        return;
    }
    case 17: {
        flutter_wing w;
        double rho = fz_dbl(f, 1e-3, 2.0, 1);
        flutter_section *o;
        fz_fn = "flutter_wing_section";
        fz_wing(f, &w);
        o = fz_u8(f) < 250 ? (flutter_section *)fz_out(sizeof *o, S_OK, 7, "s") : NULL;
        st = flutter_wing_section(fz_u8(f) < 250 ? &w : NULL, rho, o);
        fz_status(st, S_OK | S_INVAL);
        fz_check_regions(st);
        if (st == FLUTTER_OK) {
            FZ_FIELD(o->a, "s.a");
            FZ_FIELD(o->e, "s.e");
            FZ_FIELD(o->mu, "s.mu");
            FZ_FIELD(o->r2, "s.r2");
            FZ_FIELD(o->sigma, "s.sigma");
            FZ_CHECK(o->mu > 0.0 && o->sigma >= 0.0 && o->r2 > (o->e - o->a) * (o->e - o->a), "section out of range on OK");
        }
        return;
    }
    case 18:
    case 19: {
        flutter_wing w;
        double h = fz_dbl(f, -6000.0, 87000.0, 0);
        flutter_match *m;
        fz_fn = sel == 18 ? "flutter_match_point" : "flutter_sdof_match_point";
        fz_wing(f, &w);
        fz_options(f, &r, 120, FZ_VCAP, 16, 1);
        m = fz_u8(f) < 250 ? (flutter_match *)fz_out(sizeof *m, S_OK, 7, "out") : NULL;
        st = sel == 18 ? flutter_match_point(&w, h, r.p, m) : flutter_sdof_match_point(&w, h, r.p, m);
        fz_status(st, S_OK | S_NF | S_INVAL | S_NOCONV | S_SUPER | (sel == 18 ? S_UNST : 0) | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK) fz_check_match(m, &r);
        return;
    }
    case 20: {
        flutter_wing w;
        double h[4];
        int n = (int)(fz_u8(f) % 5) - 1, nh = n > 0 ? n : 0;
        flutter_match *m;
        fz_fn = "flutter_boundary";
        fz_wing(f, &w);
        fz_options(f, &r, 48, FZ_VCAP, 16, 1);
        for (i = 0; i < nh; ++i) h[i] = fz_dbl(f, -6000.0, 87000.0, 0);
        m = fz_u8(f) < 250 ? (flutter_match *)fz_out((size_t)nh * sizeof *m, ~0u, 0, "out[n]") : NULL;
        st = flutter_boundary(&w, fz_u8(f) < 250 ? h : NULL, n, r.p, m);
        fz_status(st, S_OK | S_INVAL | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK)
            for (i = 0; i < nh; ++i) {
                int rs = m[i].status;
                FZ_CHECK(rs == FLUTTER_OK || rs == FLUTTER_NO_FLUTTER || rs == FLUTTER_ENOCONV || rs == FLUTTER_ESUPERSONIC ||
                             rs == FLUTTER_EUNSTABLE, "boundary row status outside OK, NO_FLUTTER, ENOCONV, ESUPERSONIC, EUNSTABLE");
                if (rs == FLUTTER_OK) fz_check_match(&m[i], &r);
                else FZ_CHECK(m[i].altitude == h[i] && m[i].speed == 0.0 && m[i].mach == 0.0,
                              "boundary failed row without its altitude or not zeroed");
            }
        return;
    }
    case 21:
    case 22: {
        flutter_wing w;
        double target = sel == 21 ? fz_dbl(f, 10.0, 2000.0, 1) : fz_dbl(f, 0.01, 1.1, 0);
        flutter_match *m;
        fz_fn = sel == 21 ? "flutter_altitude_for_speed" : "flutter_altitude_for_mach";
        fz_wing(f, &w);
        fz_options(f, &r, 32, FZ_VCAP, 12, 1);
        m = fz_u8(f) < 250 ? (flutter_match *)fz_out(sizeof *m, S_OK, 7, "out") : NULL;
        st = sel == 21 ? flutter_altitude_for_speed(&w, target, r.p, m) : flutter_altitude_for_mach(&w, target, r.p, m);
        fz_status(st, S_OK | S_NF | S_INVAL | S_NOCONV | S_SUPER | S_UNST | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK) fz_check_match(m, &r);
        return;
    }
    case 23: {
        int n = (int)(fz_u8(f) % (FZ_NM + 3)) - 1, nn = n > 0 ? n * n : 0;
        static flutter_complex A[(FZ_NM + 1) * (FZ_NM + 1)];
        flutter_complex *lam;
        double scale = fz_u8(f) < 230 ? 1.0 : fz_dbl(f, 1e-300, 1e300, 1);
        fz_fn = "flutter_eigenvalues";
        if (n > FZ_NM + 1) n = FZ_NM + 1;
        for (i = 0; i < nn && i < (FZ_NM + 1) * (FZ_NM + 1); ++i) {
            unsigned t = fz_u8(f);
            A[i].re = t < 60 ? 0.0 : fz_dbl(f, -10.0, 10.0, 0) * scale;
            A[i].im = t < 160 ? 0.0 : fz_dbl(f, -10.0, 10.0, 0) * scale;
        }
        lam = fz_u8(f) < 250 ? (flutter_complex *)fz_out((size_t)(n > 0 ? n : 0) * sizeof *lam, ~0u, 0, "lambda[n]") : NULL;
        st = flutter_eigenvalues(n, fz_u8(f) < 250 ? A : NULL, lam);
        fz_status(st, S_OK | S_INVAL | S_NOCONV);
        fz_check_regions(st);
        if (st == FLUTTER_OK) {
            double tr_re = 0.0, tr_im = 0.0, sre = 0.0, sim = 0.0, fro = 0.0;
            for (i = 0; i < n; ++i) {
                FZ_CHECK(fz_cfinite(lam[i]), "eigenvalue not finite on OK");
                sre += lam[i].re;
                sim += lam[i].im;
                tr_re += A[i * n + i].re;
                tr_im += A[i * n + i].im;
            }
            for (i = 0; i < n * n; ++i) fro += A[i].re * A[i].re + A[i].im * A[i].im;
            fro = sqrt(fro);
            if (fz_finite(fro) && fro > 1e-150 && fro < 1e150)
                FZ_CHECK(hypot(sre - tr_re, sim - tr_im) <= 1e-8 * (double)n * fro + 1e-300,
                         "sum of eigenvalues != trace");
        }
        return;
    }
    case 31: {
        flutter_point *p;
        fz_fn = "flutter_divergence";
        fz_section(f, &s);
        fz_options(f, &r, FZ_KCAP, FZ_VCAP, FZ_ITCAP, 1);
        p = fz_u8(f) < 250 ? (flutter_point *)fz_out(sizeof *p, S_OK, 7, "out") : NULL;
        st = flutter_divergence(&s, r.p, p);
        fz_status(st, S_OK | S_NF | S_INVAL | (fz_has_cb(&r) ? S_CB : 0));
        fz_check_regions(st);
        if (st == FLUTTER_OK) {
            fz_check_point(p, NULL, 1);
            FZ_CHECK(p->divergence == 1 && p->freq == 0.0 && p->k == 0.0, "divergence point not marked as one");
        }
        return;
    }
    default:
        break;
    }
    /* The modal functions. */
    {
        static fz_modal u;
        int n, kcap, vcap, itcap;
        fz_modal_decode(f, &u, FZ_NM);
        n = u.n;
        /* a 16-mode eigenproblem costs ~100 times a 2-mode one */
        kcap = n <= 4 ? 200 : 48;
        vcap = n <= 4 ? 40 : 8;
        itcap = n <= 4 ? 60 : 12;
        switch (sel) {
        case 24: {
            double k = fz_dbl(f, 0.0, 5.0, 0);
            flutter_complex *Q;
            fz_fn = "flutter_modal_aero";
            Q = fz_u8(f) < 250 ? (flutter_complex *)fz_out((size_t)(n * n) * sizeof *Q, ~0u, 0, "Q[n n]") : NULL;
            st = flutter_modal_aero(fz_u8(f) < 250 ? &u.sys : NULL, k, Q);
            fz_status(st, S_OK | fz_modal_allowed(&u));
            fz_check_regions(st);
            if (st == FLUTTER_OK)
                for (i = 0; i < n * n; ++i) FZ_CHECK(fz_cfinite(Q[i]), "Q entry not finite on OK");
            return;
        }
        case 25:
        case 29: {
            flutter_modal_point *p;
            fz_fn = sel == 25 ? "flutter_modal_k_method" : "flutter_modal_pk_method";
            fz_options(f, &r, kcap, vcap, itcap, 0);
            p = fz_u8(f) < 250 ? (flutter_modal_point *)fz_out(sizeof *p, S_OK, 0, "out") : NULL;
            st = sel == 25 ? flutter_modal_k_method(&u.sys, r.p, p) : flutter_modal_pk_method(&u.sys, r.p, p);
            fz_status(st, S_OK | S_NF | S_UNST | fz_modal_allowed(&u));
            fz_check_regions(st);
            if (st == FLUTTER_OK) {
                fz_check_modal_point(p, n);
                FZ_CHECK(p->onset == 1, "modal flutter point is not an onset");
            }
            return;
        }
        case 26:
        case 30: {
            flutter_modal_point *p = NULL;
            int cap = (int)(fz_u8(f) % 8) - 1, *count;
            fz_fn = sel == 26 ? "flutter_modal_k_crossings" : "flutter_modal_pk_crossings";
            fz_options(f, &r, kcap, vcap, itcap, 0);
            if (cap > 0 || (cap == 0 && fz_u8(f) & 1)) p = (flutter_modal_point *)fz_out((size_t)(cap > 0 ? cap : 0) * sizeof *p, ~0u, 0, "out[capacity]");
            count = fz_u8(f) < 250 ? (int *)fz_out(sizeof *count, ~0u, 0, "count") : NULL;
            st = sel == 26 ? flutter_modal_k_crossings(&u.sys, r.p, p, cap, count)
                           : flutter_modal_pk_crossings(&u.sys, r.p, p, cap, count);
            fz_status(st, S_OK | S_NF | S_SIZE | S_UNST | fz_modal_allowed(&u));
            fz_check_regions(st);
            FZ_CHECK(st != FLUTTER_ESIZE || p, "ESIZE on a count query (out NULL, capacity 0)");
            if (st == FLUTTER_OK || st == FLUTTER_ESIZE || st == FLUTTER_NO_FLUTTER || st == FLUTTER_EUNSTABLE) {
                int w;
                if (st == FLUTTER_OK) FZ_CHECK(*count >= 1 && (*count <= cap || !p), "count outside [1, capacity] on OK");
                if (st == FLUTTER_EUNSTABLE) FZ_CHECK(*count <= cap || !p, "count above capacity on EUNSTABLE");
                if (st == FLUTTER_NO_FLUTTER) FZ_CHECK(*count == 0, "count != 0 on NO_FLUTTER");
                if (st == FLUTTER_ESIZE) FZ_CHECK(*count > cap, "count <= capacity on ESIZE");
                w = *count < cap ? *count : cap;
                for (i = 0; i < w; ++i) {
                    fz_check_modal_point(&p[i], n);
                    if (i > 0) FZ_CHECK(p[i].speed >= p[i - 1].speed, "modal crossings not sorted by speed");
                }
            }
            return;
        }
        case 27: {
            flutter_modal_vg_point *rows = NULL;
            int *count, cap, kp, query = fz_u8(f) < 64;
            fz_fn = "flutter_modal_vg_table";
            fz_options(f, &r, n <= 4 ? 120 : 24, vcap, itcap, 0);
            if (query && r.p == &r.o && fz_u8(f) < 128) r.o.k_points = fz_int(f, 2, 100000);
            kp = r.p && r.p->k_points ? r.p->k_points : 200;
            if (kp > 120 || kp < 0) cap = query ? 0 : 121;
            else cap = query ? 0 : kp + 1 - 2 + (int)(fz_u8(f) % 5);
            if (!query && cap > 0) rows = (flutter_modal_vg_point *)fz_out((size_t)cap * sizeof *rows, ~0u, 0, "rows[capacity]");
            count = fz_u8(f) < 250 ? (int *)fz_out(sizeof *count, ~0u, 0, "count") : NULL;
            st = flutter_modal_vg_table(&u.sys, r.p, rows, cap, count);
            fz_status(st, S_OK | S_SIZE | fz_modal_allowed(&u));
            fz_check_regions(st);
            if (st == FLUTTER_OK || st == FLUTTER_ESIZE) FZ_CHECK(*count == kp + 1, "count != k_points + 1");
            if (st == FLUTTER_ESIZE && rows) FZ_CHECK(fz_untouched((unsigned char *)rows, (size_t)cap * sizeof *rows),
                                                      "rows written on ESIZE");
            if (st == FLUTTER_OK && rows)
                for (i = 0; i <= kp; ++i) {
                    int b;
                    FZ_FIELD(rows[i].k, "row.k");
                    for (b = 0; b < FZ_NM; ++b) {
                        FZ_FIELD(rows[i].speed[b], "row.speed");
                        FZ_FIELD(rows[i].omega[b], "row.omega");
                        FZ_FIELD(rows[i].g[b], "row.g");
                        FZ_CHECK(fz_bool(rows[i].valid[b]), "row.valid not 0/1");
                        if (b >= n) FZ_CHECK(!rows[i].valid[b], "a row valid beyond n modes");
                    }
                }
            return;
        }
        case 28: {
            double V = fz_dbl(f, 0.01, 400.0, 1);
            flutter_mode *m;
            fz_fn = "flutter_modal_pk";
            fz_options(f, &r, kcap, vcap, itcap, 0);
            m = fz_u8(f) < 250 ? (flutter_mode *)fz_out((size_t)n * sizeof *m, ~0u, 0, "modes[n]") : NULL;
            st = flutter_modal_pk(&u.sys, V, r.p, m);
            fz_status(st, S_OK | fz_modal_allowed(&u));
            fz_check_regions(st);
            if (st == FLUTTER_OK)
                for (i = 0; i < n; ++i) {
                    fz_check_mode(&m[i], &r);
                    if (i > 0) FZ_CHECK(m[i].freq >= m[i - 1].freq, "modal p-k modes not sorted by frequency");
                }
            return;
        }
        case 32: {
            flutter_modal_point *p;
            fz_fn = "flutter_modal_divergence";
            fz_options(f, &r, kcap, vcap, itcap, 0);
            p = fz_u8(f) < 250 ? (flutter_modal_point *)fz_out(sizeof *p, S_OK, 0, "out") : NULL;
            st = flutter_modal_divergence(&u.sys, r.p, p);
            fz_status(st, S_OK | S_NF | fz_modal_allowed(&u));
            fz_check_regions(st);
            if (st == FLUTTER_OK) {
                fz_check_modal_point(p, n);
                FZ_CHECK(p->divergence == 1 && p->omega == 0.0 && p->k == 0.0, "modal divergence not marked as one");
            }
            return;
        }
        default:
            return;
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in f;
    f.p = data;
    f.n = size;
    fz_cur = data;
    fz_curn = size;
    fz_call(&f);
    return 0;
}

#ifdef FZ_STANDALONE
/* Replays files (or directories of files), or -random N SEED inputs; with
   -soft, reports every finding and goes on. Exit 1 on any finding. */
#include <dirent.h>
#include <sys/stat.h>

static unsigned long fz_runs;
static int fz_verbose;

static void fz_file(const char *path)
{
    static uint8_t buf[1 << 16];
    FILE *fp = fopen(path, "rb");
    size_t n;
    if (!fp) { fprintf(stderr, "cannot open %s\n", path); exit(2); }
    n = fread(buf, 1, sizeof buf, fp);
    fclose(fp);
    fz_fn = "?";
    fz_last_status = 99;
    LLVMFuzzerTestOneInput(buf, n);
    if (fz_verbose) printf("%-60s %-28s %d %s\n", path, fz_fn, fz_last_status, flutter_strerror(fz_last_status));
    ++fz_runs;
}

static void fz_path(const char *path)
{
    struct stat sb;
    if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode)) {
        DIR *d = opendir(path);
        struct dirent *e;
        char full[4096];
        if (!d) return;
        while ((e = readdir(d)) != NULL) {
            if (e->d_name[0] == '.') continue;
            snprintf(full, sizeof full, "%s/%s", path, e->d_name);
            fz_file(full);
        }
        closedir(d);
    } else {
        fz_file(path);
    }
}

int main(int argc, char **argv)
{
    int i, stats = 0;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "-stats") == 0) {
            stats = 1;
        } else if (strcmp(argv[i], "-v") == 0) {
            fz_verbose = 1;
        } else if (strcmp(argv[i], "-soft") == 0) {
            fz_soft = 1;
        } else if (strcmp(argv[i], "-dump") == 0) {
            fz_soft = 2;     /* -soft, and print each finding's input in hex */
        } else if (strcmp(argv[i], "-random") == 0 && i + 2 < argc) {
            unsigned long n = strtoul(argv[i + 1], NULL, 10), seed = strtoul(argv[i + 2], NULL, 10), j;
            uint8_t buf[256];
            for (j = 0; j < n; ++j) {
                size_t len = 8 + (size_t)(seed >> 33) % 240, b;
                for (b = 0; b < len; ++b) {
                    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
                    buf[b] = (uint8_t)(seed >> 56);
                }
                LLVMFuzzerTestOneInput(buf, len);
                ++fz_runs;
            }
            i += 2;
        } else {
            fz_path(argv[i]);
        }
    }
    if (stats) {
        unsigned a;
        int b;
        printf("%-28s %8s %8s %8s %8s %8s %8s %8s %8s %8s\n", "function", "EUNSTAB", "ERANGE", "ESUPER", "ECALLBK",
               "ESIZE", "ENOCONV", "EINVAL", "OK", "NOFLUT");
        for (a = 0; a < 40; ++a) {
            if (!fz_stat_name[a]) continue;
            printf("%-28s", fz_stat_name[a]);
            for (b = 0; b < 9; ++b) printf(" %8lu", fz_stat[a][b]);
            printf("\n");
        }
    }
    printf("fuzz replay: %lu inputs, %lu findings\n", fz_runs, fz_findings);
    return fz_findings ? 1 : 0;
}
#endif
