/* flutter - the command-line tool of flutter.h.

       flutter METHOD [options]        METHOD: k, pk, p, sdof, steady, match
       flutter --help

   Runs the library's solvers on a typical section given as options or as a
   case file of "key = value" lines, prints a summary, and on request writes
   the table as CSV or JSON and the V-g / V-f diagrams and the root locus as
   self-contained SVG (tools/plot.c). Every number is checked before the
   library sees it; library statuses become one-line messages.

   Exit codes: 0 success, 1 no flutter found, 2 usage or input error,
   3 solver error. */
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"

#define EXIT_FLUTTER_OK 0
#define EXIT_NO_FLUTTER 1
#define EXIT_USAGE 2
#define EXIT_SOLVER 3

#define CLI_PI 3.14159265358979323846
#define CLI_RHO0 1.225   /* EAS reference density, kg/m^3, as the library */
#define MAX_LIST 1000
#define CLI_NAN ((double)NAN)

#if defined(__GNUC__) || defined(__clang__)
#define CLI_NORETURN __attribute__((noreturn))
#define CLI_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define CLI_NORETURN
#define CLI_PRINTF(a, b)
#endif

/* ------------------------------------------------------------------------ */
/* Options                                                                  */
/* ------------------------------------------------------------------------ */

enum { M_K = 1, M_PK = 2, M_P = 4, M_SDOF = 8, M_STEADY = 16, M_MATCH = 32 };
#define M_SEC (M_K | M_PK | M_P | M_SDOF | M_MATCH)
#define M_ALL (M_SEC | M_STEADY)

static const char *const METHOD_NAMES[6] = { "k", "pk", "p", "sdof", "steady", "match" };

enum { K_NUM, K_INT, K_CHOICE, K_STR, K_FLAG, K_LIST };

enum opt_id {
    O_A, O_E, O_MU, O_R2, O_SIGMA, O_INERTIA,
    O_B, O_M, O_IP, O_OMEGA_H, O_OMEGA_ALPHA, O_ALTITUDE,
    O_S_ALPHA, O_KH, O_KALPHA, O_S, O_CLA, O_Q, O_Q_MAX, O_Q_POINTS,
    O_THEODORSEN, O_G, O_K_MIN, O_K_MAX, O_K_POINTS, O_V_MIN, O_V_MAX, O_V_POINTS,
    O_TOL, O_MAX_ITER, O_MACH, O_COMPRESSIBILITY, O_P_AERO, O_SPEED,
    O_DOF, O_ALTITUDES, O_TAS, O_TARGET_MACH,
    O_CSV, O_JSON, O_SVG, O_LOCUS, O_CASE, O_HELP, O_VERSION,
    O_COUNT
};

typedef struct opt_def {
    const char *name;   /* without the dashes; also the case-file key */
    int kind;
    int methods;        /* M_* bits of the methods that use it */
    double lo, hi;      /* K_NUM, K_INT, K_LIST: accepted range */
    int lo_open, hi_open;
    const char *const *choices;
    const char *arg;    /* placeholder in --help */
    const char *help;
} opt_def;

static const char *const CH_THEODORSEN[] = { "exact", "approx", NULL };
static const char *const CH_COMPRESS[] = { "none", "pg", NULL };
static const char *const CH_PAERO[] = { "quasi-steady", "steady", NULL };

static const opt_def OPTS[O_COUNT] = {
    /* nondimensional section */
    { "a", K_NUM, M_SEC, -1, 1, 0, 0, NULL, "A", "elastic axis, semichords aft of mid-chord (-0.5: quarter chord)" },
    { "e", K_NUM, M_SEC | M_STEADY, -1, 1, 0, 0, NULL, "E",
      "centre of mass, semichords aft of mid-chord; steady: aerodynamic centre forward of the elastic axis, fraction of chord" },
    { "mu", K_NUM, M_SEC, 0, 1e6, 1, 0, NULL, "MU", "mass ratio m/(pi rho b^2)" },
    { "r2", K_NUM, M_SEC, 0, 100, 1, 0, NULL, "R2", "squared radius of gyration I_P/(m b^2); must exceed (e - a)^2" },
    { "sigma", K_NUM, M_SEC, 0, 100, 0, 0, NULL, "S", "plunge-to-pitch frequency ratio w_h/w_alpha" },
    { "inertia", K_NUM, M_SDOF, 0, 1e12, 1, 0, NULL, "I", "sdof: mu r2 = I_P/(pi rho b^4) (or give --mu and --r2)" },
    /* dimensional section */
    { "b", K_NUM, M_SEC | M_STEADY, 0, 1000, 1, 0, NULL, "M", "semichord, m" },
    { "m", K_NUM, M_SEC | M_STEADY, 0, 1e9, 1, 0, NULL, "KG", "mass per span, kg/m" },
    { "Ip", K_NUM, M_SEC | M_STEADY, 0, 1e9, 1, 0, NULL, "KGM2", "moment of inertia about the elastic axis, kg m^2/m" },
    { "omega-h", K_NUM, M_SEC, 0, 1e6, 0, 0, NULL, "RAD/S", "uncoupled plunge frequency, rad/s" },
    { "omega-alpha", K_NUM, M_SEC, 0, 1e6, 1, 0, NULL, "RAD/S", "uncoupled pitch frequency, rad/s" },
    { "altitude", K_NUM, M_SEC | M_STEADY, -5000, 86000, 0, 0, NULL, "M",
      "geometric altitude, m, US Standard Atmosphere 1976 (default 0)" },
    /* steady binary section */
    { "S-alpha", K_NUM, M_STEADY, -1e9, 1e9, 0, 0, NULL, "KGM", "static moment m b x about the elastic axis; m Ip > S_alpha^2" },
    { "Kh", K_NUM, M_STEADY, 0, 1e15, 1, 0, NULL, "N/M", "plunge stiffness" },
    { "Kalpha", K_NUM, M_STEADY, 0, 1e15, 1, 0, NULL, "NM", "pitch stiffness" },
    { "S", K_NUM, M_STEADY, 0, 1e6, 1, 0, NULL, "M2", "reference area" },
    { "CLa", K_NUM, M_STEADY, 0, 100, 1, 0, NULL, "PER_RAD", "lift-curve slope, per radian (default 2 pi)" },
    { "q", K_NUM, M_STEADY, 0, 1e12, 0, 0, NULL, "PA", "dynamic pressure at which to give the four roots and the category" },
    { "q-max", K_NUM, M_STEADY, 0, 1e12, 1, 0, NULL, "PA", "top of the table's q sweep (default 1.5 max(q_D, q_F))" },
    { "q-points", K_INT, M_STEADY, 2, 100000, 0, 0, NULL, "N", "intervals of the q sweep (default 200)" },
    /* aerodynamics and solver */
    { "theodorsen", K_CHOICE, M_K | M_PK | M_SDOF | M_MATCH, 0, 0, 0, 0, CH_THEODORSEN, "MODEL",
      "C(k) model: exact (Bessel functions) or approx (the text's rational fit); default exact" },
    { "g", K_NUM, M_K | M_PK | M_MATCH, -1, 1, 0, 0, NULL, "G",
      "structural damping available (default 0); p-k: as (1 + i g) K" },
    { "k-min", K_NUM, M_K | M_SDOF | M_MATCH, 1e-6, 1e3, 0, 1, NULL, "K", "lowest reduced frequency of the sweep (default 0.001)" },
    { "k-max", K_NUM, M_K | M_SDOF | M_MATCH, 1e-6, 1e3, 1, 0, NULL, "K", "highest reduced frequency of the sweep (default 1)" },
    { "k-points", K_INT, M_K | M_SDOF | M_MATCH, 2, 100000, 0, 0, NULL, "N", "k sweep intervals, log-spaced (default 200)" },
    { "v-min", K_NUM, M_K | M_PK | M_P, 0, 1e6, 1, 1, NULL, "V",
      "lowest speed of the sweep (default 0.05); k: of the plot; m/s for a dimensional section" },
    { "v-max", K_NUM, M_K | M_PK | M_P, 0, 1e6, 1, 0, NULL, "V",
      "highest speed searched (default 10); tables and plots stop at 2 V_F unless given" },
    { "v-points", K_INT, M_PK | M_P, 2, 100000, 0, 0, NULL, "N", "speed sweep intervals (default 200)" },
    { "tol", K_NUM, M_SEC, 1e-15, 1e-3, 0, 0, NULL, "TOL", "relative tolerance of refined roots (default 1e-12)" },
    { "max-iter", K_INT, M_SEC, 1, 10000, 0, 0, NULL, "N", "cap on every iteration (default 200)" },
    { "mach", K_NUM, M_K | M_PK | M_P | M_SDOF, 0, 5, 0, 0, NULL, "M", "free-stream Mach number of the aerodynamics (default 0)" },
    { "compressibility", K_CHOICE, M_SEC, 0, 0, 0, 0, CH_COMPRESS, "MODEL",
      "none, or pg: circulatory terms divided by sqrt(1 - M^2) (Prandtl-Glauert); default none" },
    { "p-aero", K_CHOICE, M_P, 0, 0, 0, 0, CH_PAERO, "MODEL",
      "p-method aerodynamics: quasi-steady (C = 1) or steady (lift 2 pi alpha only); default quasi-steady" },
    { "speed", K_NUM, M_PK | M_P, 0, 1e6, 1, 0, NULL, "V", "also give the modes (pk) or roots (p) at this speed" },
    /* match point */
    { "dof", K_INT, M_MATCH, 1, 2, 0, 0, NULL, "N", "2: two-DOF K-method (default), 1: pitch only" },
    { "altitudes", K_LIST, M_MATCH, -5000, 86000, 0, 0, NULL, "H1,H2,..",
      "flutter boundary: the match point at each altitude, m" },
    { "tas", K_NUM, M_MATCH, 0, 1e5, 1, 0, NULL, "M/S", "the altitude at which the match point's TAS is this, m/s" },
    { "target-mach", K_NUM, M_MATCH, 0, 1, 1, 1, NULL, "M", "the altitude at which the match point's Mach number is this" },
    /* output */
    { "csv", K_STR, M_ALL, 0, 0, 0, 0, NULL, "FILE", "write the whole table as CSV (- for stdout)" },
    { "json", K_FLAG, M_ALL, 0, 0, 0, 0, NULL, NULL, "print the results and the table as JSON instead of the summary" },
    { "svg", K_STR, M_K | M_PK | M_P | M_MATCH, 0, 0, 0, 0, NULL, "FILE", "write the V-g and V-f diagrams as SVG" },
    { "locus", K_STR, M_PK | M_P, 0, 0, 0, 0, NULL, "FILE", "write the root locus as SVG" },
    { "case", K_STR, M_ALL, 0, 0, 0, 0, NULL, "FILE", "read key = value lines (the long options without --)" },
    { "help", K_FLAG, M_ALL, 0, 0, 0, 0, NULL, NULL, "this text" },
    { "version", K_FLAG, M_ALL, 0, 0, 0, 0, NULL, NULL, "print the version" },
};

typedef struct cli {
    int method;                 /* one M_* bit */
    const char *mname;
    int set[O_COUNT];
    double num[O_COUNT];        /* numbers, integers, choice indices */
    char text[O_COUNT][512];    /* every value as given */
    char origin[O_COUNT][320];  /* "--mu" or "case.txt:4: mu", for messages */
    double list[MAX_LIST];
    int nlist;
} cli;

static void die(int code, const char *fmt, ...) CLI_NORETURN CLI_PRINTF(2, 3);

static void die(int code, const char *fmt, ...)
{
    va_list ap;
    fputs("flutter: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(code);
}

/* A library status that is not OK or NO_FLUTTER: input the library refused
   (2) or a solver failure (3), with flutter_strerror's text. */
static void die_status(const char *fn, int st) CLI_NORETURN;

static void die_status(const char *fn, int st)
{
    if (st == FLUTTER_EINVAL) die(EXIT_USAGE, "%s rejected the input: %s", fn, flutter_strerror(st));
#ifdef FLUTTER_EUNSTABLE
    if (st == FLUTTER_EUNSTABLE)
        die(EXIT_SOLVER, "%s failed: %s (status %d); the onset lies outside the range: raise --k-max or lower --v-min",
            fn, flutter_strerror(st), st);
#endif
    die(EXIT_SOLVER, "%s failed: %s (status %d)", fn, flutter_strerror(st), st);
}

/* Copies s into buf[n], cut short if need be. */
static void copy_str(char *buf, size_t n, const char *prefix, const char *s)
{
    size_t lp = strlen(prefix), ls = strlen(s);
    if (n == 0) return;
    if (lp > n - 1) lp = n - 1;
    memcpy(buf, prefix, lp);
    if (ls > n - 1 - lp) ls = n - 1 - lp;
    memcpy(buf + lp, s, ls);
    buf[lp + ls] = 0;
}

/* %g without the "e+0" clutter: 1e6, 1e-15. */
static void fmt_g(char *buf, size_t n, double v)
{
    char t[40], *e;
    snprintf(t, sizeof t, "%g", v);
    e = strchr(t, 'e');
    if (e) {
        char mant[40], *m = t, *d = mant;
        int ex = atoi(e + 1);
        while (m < e) *d++ = *m++;
        *d = 0;
        snprintf(t, sizeof t, "e%d", ex);
        copy_str(buf, n, mant, t);
    } else {
        copy_str(buf, n, "", t);
    }
}

/* "0 < mu <= 1e6", "exact or approx". */
static void range_text(int id, char *buf, size_t n)
{
    const opt_def *d = &OPTS[id];
    char lo[32], hi[32];
    if (d->kind == K_CHOICE) {
        int i;
        size_t used = 0;
        buf[0] = 0;
        for (i = 0; d->choices[i]; ++i) {
            int w = snprintf(buf + used, n - used, "%s%s", i == 0 ? "" : d->choices[i + 1] ? ", " : " or ",
                             d->choices[i]);
            if (w < 0 || (size_t)w >= n - used) break;
            used += (size_t)w;
        }
        return;
    }
    if (d->kind == K_STR) { snprintf(buf, n, "a file name"); return; }
    if (d->kind == K_FLAG) { snprintf(buf, n, "no value"); return; }
    fmt_g(lo, sizeof lo, d->lo);
    fmt_g(hi, sizeof hi, d->hi);
    if (d->kind == K_INT) snprintf(buf, n, "an integer, %s <= %s <= %s", lo, d->name, hi);
    else if (d->kind == K_LIST) snprintf(buf, n, "comma-separated numbers, each %s <= h <= %s", lo, hi);
    else snprintf(buf, n, "%s %s %s %s %s", lo, d->lo_open ? "<" : "<=", d->name, d->hi_open ? "<" : "<=", hi);
}

static void methods_text(int mask, char *buf, size_t n)
{
    int i;
    size_t used = 0;
    buf[0] = 0;
    for (i = 0; i < 6; ++i)
        if (mask & (1 << i)) {
            int w = snprintf(buf + used, n - used, "%s%s", used ? ", " : "", METHOD_NAMES[i]);
            if (w < 0 || (size_t)w >= n - used) break;
            used += (size_t)w;
        }
}

/* Lower case, '_' as '-': option names and keys compare this way. */
static void norm_name(const char *s, size_t len, char *out, size_t n)
{
    size_t i;
    for (i = 0; i < len && i + 1 < n && s[i]; ++i) {
        char ch = s[i];
        if (ch >= 'A' && ch <= 'Z') ch = (char)(ch - 'A' + 'a');
        if (ch == '_') ch = '-';
        out[i] = ch;
    }
    out[i] = 0;
}

static int find_option(const char *name, size_t len)
{
    char a[64], b[64];
    int i;
    if (len >= sizeof a) return -1;
    norm_name(name, len, a, sizeof a);
    for (i = 0; i < O_COUNT; ++i) {
        norm_name(OPTS[i].name, strlen(OPTS[i].name), b, sizeof b);
        if (strcmp(a, b) == 0) return i;
    }
    return -1;
}

/* Choice words compare without case, '-' or '_'. */
static void norm_word(const char *s, char *out, size_t n)
{
    size_t j = 0;
    for (; *s && j + 1 < n; ++s) {
        char ch = *s;
        if (ch == '-' || ch == '_' || ch == ' ') continue;
        if (ch >= 'A' && ch <= 'Z') ch = (char)(ch - 'A' + 'a');
        out[j++] = ch;
    }
    out[j] = 0;
}

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    if (end == s) return 0;
    while (*end == ' ' || *end == '\t') ++end;
    if (*end) return 0;
    return 1;
}

static int in_range(const opt_def *d, double v)
{
    if (d->lo_open ? !(v > d->lo) : !(v >= d->lo)) return 0;
    if (d->hi_open ? !(v < d->hi) : !(v <= d->hi)) return 0;
    return 1;
}

/* Checks and stores one value. from_case: a case-file line, where a key
   that the method does not use is skipped rather than refused. */
static void set_option(cli *c, int id, const char *val, const char *origin, int from_case)
{
    const opt_def *d = &OPTS[id];
    char rt[200];
    range_text(id, rt, sizeof rt);
    if (!(d->methods & c->method)) {
        char mt[80];
        if (from_case) return;
        methods_text(d->methods, mt, sizeof mt);
        die(EXIT_USAGE, "%s does not apply to METHOD %s (it is used by: %s)", origin, c->mname, mt);
    }
    if (strlen(val) >= sizeof c->text[id]) die(EXIT_USAGE, "%s: value too long", origin);
    switch (d->kind) {
    case K_NUM: {
        double v;
        if (!parse_double(val, &v)) die(EXIT_USAGE, "%s = '%s': not a number (accepted: %s)", origin, val, rt);
        if (!(v - v == 0.0) || errno == ERANGE)
            die(EXIT_USAGE, "%s = %s: must be a finite number (accepted: %s)", origin, val, rt);
        if (!in_range(d, v)) die(EXIT_USAGE, "%s = %s: out of range (accepted: %s)", origin, val, rt);
        c->num[id] = v;
        break;
    }
    case K_INT: {
        char *end;
        long v;
        errno = 0;
        v = strtol(val, &end, 10);
        if (end == val || *end) die(EXIT_USAGE, "%s = '%s': not an integer (accepted: %s)", origin, val, rt);
        if (errno == ERANGE || !in_range(d, (double)v))
            die(EXIT_USAGE, "%s = %s: out of range (accepted: %s)", origin, val, rt);
        c->num[id] = (double)v;
        break;
    }
    case K_CHOICE: {
        char w[64], ch[64];
        int i, found = -1;
        norm_word(val, w, sizeof w);
        for (i = 0; d->choices[i]; ++i) {
            norm_word(d->choices[i], ch, sizeof ch);
            if (strcmp(w, ch) == 0) found = i;
        }
        if (id == O_THEODORSEN && strcmp(w, "approximate") == 0) found = 1;
        if (id == O_COMPRESSIBILITY && strcmp(w, "prandtlglauert") == 0) found = 1;
        if (id == O_COMPRESSIBILITY && strcmp(w, "incompressible") == 0) found = 0;
        if (found < 0) die(EXIT_USAGE, "%s = '%s': unknown choice (accepted: %s)", origin, val, rt);
        c->num[id] = (double)found;
        break;
    }
    case K_STR:
        if (!val[0]) die(EXIT_USAGE, "%s: empty file name", origin);
        break;
    case K_FLAG: {
        char w[16];
        if (!from_case) { c->num[id] = 1.0; break; }
        norm_word(val, w, sizeof w);
        if (!strcmp(w, "yes") || !strcmp(w, "true") || !strcmp(w, "on") || !strcmp(w, "1")) c->num[id] = 1.0;
        else if (!strcmp(w, "no") || !strcmp(w, "false") || !strcmp(w, "off") || !strcmp(w, "0")) c->num[id] = 0.0;
        else die(EXIT_USAGE, "%s = '%s': not a yes/no value (accepted: yes, no, true, false, 1, 0)", origin, val);
        break;
    }
    case K_LIST: {
        const char *p = val;
        c->nlist = 0;
        for (;;) {
            char item[64];
            const char *q = strchr(p, ',');
            size_t len = q ? (size_t)(q - p) : strlen(p);
            double v;
            if (len >= sizeof item) die(EXIT_USAGE, "%s: item too long", origin);
            memcpy(item, p, len);
            item[len] = 0;
            if (!parse_double(item, &v) || !(v - v == 0.0))
                die(EXIT_USAGE, "%s = %s: '%s' is not a number (accepted: %s)", origin, val, item, rt);
            if (!in_range(d, v)) die(EXIT_USAGE, "%s = %s: %s is out of range (accepted: %s)", origin, val, item, rt);
            if (c->nlist >= MAX_LIST) die(EXIT_USAGE, "%s: more than %d values", origin, MAX_LIST);
            c->list[c->nlist++] = v;
            if (!q) break;
            p = q + 1;
        }
        break;
    }
    }
    c->set[id] = d->kind == K_FLAG ? c->num[id] != 0.0 : 1;
    snprintf(c->text[id], sizeof c->text[id], "%s", val);
    snprintf(c->origin[id], sizeof c->origin[id], "%s", origin);
}

static void print_help(FILE *f);

static char *trim(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') ++s;
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\n')) *--e = 0;
    return s;
}

static void load_case(cli *c, const char *path)
{
    FILE *f = fopen(path, "r");
    char line[1024];
    int lineno = 0;
    if (!f) die(EXIT_USAGE, "--case: cannot open '%s': %s", path, strerror(errno));
    while (fgets(line, sizeof line, f)) {
        char *hash, *eq, *key, *val, origin[320];
        int id;
        ++lineno;
        if (!strchr(line, '\n') && !feof(f)) die(EXIT_USAGE, "%s:%d: line too long", path, lineno);
        hash = strchr(line, '#');
        if (hash) *hash = 0;
        key = trim(line);
        if (!*key) continue;
        eq = strchr(key, '=');
        if (!eq) die(EXIT_USAGE, "%s:%d: expected 'key = value', got '%s'", path, lineno, key);
        *eq = 0;
        val = trim(eq + 1);
        key = trim(key);
        if (strlen(val) >= 2 && val[0] == '"' && val[strlen(val) - 1] == '"') {
            val[strlen(val) - 1] = 0;
            ++val;
        }
        id = find_option(key, strlen(key));
        if (id < 0 || id == O_CASE || id == O_HELP || id == O_VERSION)
            die(EXIT_USAGE, "%s:%d: unknown key '%s' (keys are the long options without the dashes; see flutter --help)",
                path, lineno, key);
        if (!*val) die(EXIT_USAGE, "%s:%d: key '%s' has no value", path, lineno, key);
        snprintf(origin, sizeof origin, "%s:%d: %s", path, lineno, OPTS[id].name);
        set_option(c, id, val, origin, 1);
    }
    if (ferror(f)) die(EXIT_USAGE, "--case: error reading '%s'", path);
    fclose(f);
}

/* Two passes over argv: the first finds --help, --version and --case (so the
   case file is read first and the command line overrides it), the second
   sets everything else. */
static void parse_args(cli *c, int argc, char **argv, int pass)
{
    int i;
    for (i = 2; i < argc; ++i) {
        const char *arg = argv[i], *eq, *val = NULL;
        char origin[320];
        size_t len;
        int id;
        if (strcmp(arg, "-h") == 0) {
            if (pass == 0) { print_help(stdout); exit(0); }
            continue;
        }
        if (arg[0] != '-' || arg[1] != '-' || !arg[2])
            die(EXIT_USAGE, "unexpected argument '%s' (options are --name VALUE; see flutter --help)", arg);
        eq = strchr(arg + 2, '=');
        len = eq ? (size_t)(eq - arg - 2) : strlen(arg + 2);
        id = find_option(arg + 2, len);
        if (id < 0) die(EXIT_USAGE, "unknown option '%.*s' (see flutter --help)", (int)(len + 2), arg);
        snprintf(origin, sizeof origin, "--%s", OPTS[id].name);
        if (OPTS[id].kind == K_FLAG) {
            if (eq) die(EXIT_USAGE, "%s takes no value", origin);
            val = "";
        } else if (eq) {
            val = eq + 1;
        } else {
            char rt[200];
            range_text(id, rt, sizeof rt);
            if (i + 1 >= argc) die(EXIT_USAGE, "%s needs a value (%s)", origin, rt);
            val = argv[++i];
            if (val[0] == '-' && val[1] == '-')
                die(EXIT_USAGE, "%s needs a value (%s), got the option '%s'", origin, rt, val);
        }
        if (pass == 0) {
            if (id == O_HELP) { print_help(stdout); exit(0); }
            if (id == O_VERSION) { printf("flutter %s (flutter.h %s)\n", FLUTTER_VERSION_STRING, FLUTTER_VERSION_STRING); exit(0); }
            if (id == O_CASE) {
                if (c->set[O_CASE]) die(EXIT_USAGE, "--case given twice");
                c->set[O_CASE] = 1;
                snprintf(c->text[O_CASE], sizeof c->text[O_CASE], "%s", val);
                load_case(c, val);
            }
        } else if (id != O_CASE && id != O_HELP && id != O_VERSION) {
            set_option(c, id, val, origin, 0);
        }
    }
}

/* ------------------------------------------------------------------------ */
/* Help                                                                     */
/* ------------------------------------------------------------------------ */

static const char *const HELP_HEAD[] = {
    "flutter - aeroelastic flutter of the typical section (flutter.h " FLUTTER_VERSION_STRING ")",
    "",
    "Usage: flutter METHOD [options]",
    "       flutter METHOD --case FILE [options]      (options override the file)",
    "",
    "Methods:",
    "  k       K-method (V-g): flutter_k_method, every crossing of g = --g (flutter_k_crossings),",
    "          the V-g/V-f table (flutter_vg_table); --svg draws the V-g and V-f diagrams.",
    "  pk      p-k method: flutter_pk_method, the modes over the speed sweep (flutter_pk_table),",
    "          --speed V for flutter_pk at one speed; --svg V-g/V-f (decay, frequency), --locus.",
    "  p       p-method, aerodynamics polynomial in p (--p-aero quasi-steady|steady): flutter_p_method,",
    "          the four roots over the sweep (flutter_p), --speed V; --svg, --locus.",
    "  sdof    single degree of freedom, pitch only (flutter_sdof): --a and --inertia (= mu r2),",
    "          or --a --mu --r2, or a dimensional section at --altitude.",
    "  steady  the text's steady binary section (flutter_steady, flutter_steady_roots): divergence",
    "          and coalescence-flutter dynamic pressures; --q Q for the roots and stability category.",
    "  match   the Mach-consistent match point of a dimensional section at --altitude",
    "          (flutter_match_point, or flutter_sdof_match_point with --dof 1); --altitudes for the",
    "          flutter boundary (flutter_boundary); --tas U or --target-mach M for the altitude at",
    "          which the match point has that speed or Mach number (flutter_altitude_for_speed/mach).",
    "",
    "The section, either nondimensional: --a --e --mu --r2 --sigma (results in V = U/(b w_alpha),",
    "w/w_alpha), or dimensional, SI: --b --m --Ip --a --e --omega-h --omega-alpha [--altitude]",
    "(converted with flutter_isa and flutter_wing_section; results also as TAS, EAS, Mach, rad/s).",
    "With a dimensional section, --v-min, --v-max and --speed are true airspeeds in m/s.",
    "",
    "Options (every value is checked; the accepted range is in brackets):",
    NULL
};

static const char *const HELP_TAIL[] = {
    "",
    "Case file: one 'key = value' per line, the keys being the long options without the dashes",
    "(case and '_' for '-' do not matter); '#' starts a comment. Keys the METHOD does not use are",
    "skipped, so one file serves every method; an unknown key or a bad value names the file and line.",
    "",
    "    # the text's exercise",
    "    a = -0.2       # elastic axis",
    "    e = -0.1",
    "    mu = 20",
    "    r2 = 0.24",
    "    sigma = 0.4",
    "",
    "Output: a summary on stdout (flutter speed, frequency, reduced frequency and mode; TAS, EAS,",
    "Mach and altitude for a dimensional section). --json prints a JSON object instead (results",
    "and the table; null where a branch has no real frequency); --csv FILE writes the table.",
    "SVG files are self-contained: two stacked panels (damping and frequency against speed), one",
    "curve per branch or mode, the flutter point marked and labelled; the locus plots Im s against",
    "Re s with the speed marked along each mode.",
    "",
    "Exit status: 0 flutter (or divergence) found, 1 no flutter found in the range searched,",
    "2 usage or input error (bad option, value or case-file line), 3 solver error.",
    "",
    "Examples:",
    "  flutter k --a -0.2 --e -0.1 --mu 20 --r2 0.24 --sigma 0.4 --theodorsen approx --svg vg.svg",
    "  flutter pk --case exercise.case --locus locus.svg --csv pk.csv",
    "  flutter p --case exercise.case --p-aero steady",
    "  flutter sdof --a -0.8 --inertia 1000",
    "  flutter steady --m 10 --S-alpha 0.5 --Ip 0.3 --Kh 5000 --Kalpha 2000 --S 1 --e 0.1 --b 0.5 --q 1000",
    "  flutter match --b 1 --m 77 --Ip 18.48 --a -0.2 --e -0.1 --omega-h 23.6 --omega-alpha 59 \\",
    "                --altitude 3000 --compressibility pg --svg match_vg.svg",
    NULL
};

/* "  --name ARG   text" with the text wrapped at 100 columns under itself. */
static void print_wrapped(FILE *f, const char *left, const char *text)
{
    const int width = 100 - 27;
    const char *p = text;
    int first = 1;
    while (*p) {
        int n = (int)strlen(p), cut = n;
        if (n > width) {
            cut = width;
            while (cut > 0 && p[cut] != ' ') --cut;
            if (cut == 0) cut = width;
        }
        fprintf(f, "  %-24s %.*s\n", first ? left : "", cut, p);
        p += cut;
        while (*p == ' ') ++p;
        first = 0;
    }
}

static void print_help(FILE *f)
{
    static const struct { int first; const char *title; } groups[] = {
        { O_A, "Nondimensional section (--a and --e serve the dimensional one too):" }, { O_B, "Dimensional section (SI, per unit span):" },
        { O_S_ALPHA, "Steady binary section (flutter steady; also --m --Ip --e --b; any consistent units):" },
        { O_THEODORSEN, "Aerodynamics, ranges and solver:" }, { O_DOF, "Match point (flutter match):" },
        { O_CSV, "Output and other:" }
    };
    int i, gi = 0;
    for (i = 0; HELP_HEAD[i]; ++i) fprintf(f, "%s\n", HELP_HEAD[i]);
    for (i = 0; i < O_COUNT; ++i) {
        char left[64], rt[200], mt[80];
        const opt_def *d = &OPTS[i];
        if (gi < (int)(sizeof groups / sizeof groups[0]) && groups[gi].first == i) {
            fprintf(f, "\n %s\n", groups[gi].title);
            ++gi;
        }
        snprintf(left, sizeof left, "--%s%s%s", d->name, d->arg ? " " : "", d->arg ? d->arg : "");
        range_text(i, rt, sizeof rt);
        methods_text(d->methods, mt, sizeof mt);
        print_wrapped(f, left, d->help);
        if (d->kind == K_NUM || d->kind == K_INT || d->kind == K_LIST || d->kind == K_CHOICE) {
            if (d->methods != M_ALL && d->methods != M_SEC) fprintf(f, "  %-24s [%s]  (%s)\n", "", rt, mt);
            else fprintf(f, "  %-24s [%s]\n", "", rt);
        } else if (d->methods != M_ALL) {
            fprintf(f, "  %-24s (%s)\n", "", mt);
        }
    }
    for (i = 0; HELP_TAIL[i]; ++i) fprintf(f, "%s\n", HELP_TAIL[i]);
}

/* ------------------------------------------------------------------------ */
/* The section and the options                                              */
/* ------------------------------------------------------------------------ */

typedef struct section {
    int dim;                   /* 1: dimensional (SI) */
    flutter_section s;         /* the nondimensional section the solvers see */
    flutter_wing w;
    double altitude;
    flutter_atmosphere air;
    double inertia;            /* sdof: mu r2 = I_P/(pi rho b^4) */
    double vref, wref;         /* b w_alpha (m/s per unit V) and w_alpha; 1 and 1 nondimensional */
} section;

static double opt_num(const cli *c, int id, double dflt) { return c->set[id] ? c->num[id] : dflt; }

static void need(const cli *c, int id, const char *what)
{
    if (!c->set[id]) die(EXIT_USAGE, "missing --%s: %s", OPTS[id].name, what);
}

/* kind: 2 two-DOF, 1 pitch only, 3 dimensional two-DOF or pitch only (match). */
static void resolve_section(const cli *c, section *sec, int kind, int dof)
{
    static const int ND[] = { O_MU, O_R2, O_SIGMA, O_INERTIA };
    static const int DM[] = { O_B, O_M, O_IP, O_OMEGA_H, O_OMEGA_ALPHA, O_ALTITUDE };
    const char *ndtxt = "the nondimensional section needs --a --e --mu --r2 --sigma";
    const char *dmtxt = "the dimensional section needs --b --m --Ip --a --e --omega-h --omega-alpha (and --altitude, default 0)";
    int nd = -1, dm = -1, i;
    memset(sec, 0, sizeof *sec);
    for (i = 0; i < 4; ++i) if (c->set[ND[i]] && nd < 0) nd = ND[i];
    for (i = 0; i < 6; ++i) if (c->set[DM[i]] && dm < 0) dm = DM[i];
    if (nd >= 0 && dm >= 0)
        die(EXIT_USAGE, "%s belongs to the nondimensional section and %s to the dimensional one: give one of them",
            c->origin[nd], c->origin[dm]);
    if (kind == 3 && dm < 0)
        die(EXIT_USAGE, "%s: the match point needs a dimensional section (--b --m --Ip --a --e --omega-h --omega-alpha --altitude)%s",
            c->mname, nd >= 0 ? ", not the nondimensional one" : "");
    if (nd < 0 && dm < 0 && !c->set[O_A])
        die(EXIT_USAGE, "missing the section: give --a --e --mu --r2 --sigma (nondimensional), or --b --m --Ip --a --e "
                        "--omega-h --omega-alpha (SI), or --case FILE (see flutter --help)");
    sec->wref = sec->vref = 1.0;
    if (dm < 0) {
        /* nondimensional */
        need(c, O_A, kind == 1 ? "the pitch-only section needs --a and --inertia (or --mu and --r2)" : ndtxt);
        sec->s.a = c->num[O_A];
        if (kind == 1) {
            if (c->set[O_INERTIA] && (c->set[O_MU] || c->set[O_R2]))
                die(EXIT_USAGE, "%s and %s both set the pitch inertia: give --inertia or --mu and --r2",
                    c->origin[O_INERTIA], c->origin[c->set[O_MU] ? O_MU : O_R2]);
            if (c->set[O_INERTIA]) {
                sec->inertia = c->num[O_INERTIA];
            } else {
                need(c, O_MU, "the pitch-only section needs --a and --inertia (or --mu and --r2)");
                need(c, O_R2, "the pitch-only section needs --a and --inertia (or --mu and --r2)");
                sec->inertia = c->num[O_MU] * c->num[O_R2];
            }
            sec->s.e = opt_num(c, O_E, sec->s.a);
            sec->s.mu = opt_num(c, O_MU, 1.0);
            sec->s.r2 = opt_num(c, O_R2, 1.0);
            sec->s.sigma = opt_num(c, O_SIGMA, 0.0);
            return;
        }
        if (c->set[O_INERTIA]) die(EXIT_USAGE, "%s applies to the pitch-only section (sdof) only", c->origin[O_INERTIA]);
        need(c, O_E, ndtxt);
        need(c, O_MU, ndtxt);
        need(c, O_R2, ndtxt);
        need(c, O_SIGMA, ndtxt);
        sec->s.e = c->num[O_E];
        sec->s.mu = c->num[O_MU];
        sec->s.r2 = c->num[O_R2];
        sec->s.sigma = c->num[O_SIGMA];
        {
            double x = sec->s.e - sec->s.a;
            if (!(sec->s.r2 > x * x))
                die(EXIT_USAGE, "%s = %s: r2 must exceed x^2 = (e - a)^2 = %g, or the mass matrix is not positive definite",
                    c->origin[O_R2], c->text[O_R2], x * x);
        }
        return;
    }
    /* dimensional */
    sec->dim = 1;
    if (c->set[O_INERTIA]) die(EXIT_USAGE, "%s is nondimensional; with a dimensional section the inertia is I_p/(pi rho b^4)",
                               c->origin[O_INERTIA]);
    need(c, O_B, dmtxt);
    need(c, O_M, dmtxt);
    need(c, O_IP, dmtxt);
    need(c, O_A, dmtxt);
    if (dof == 2) {
        need(c, O_E, dmtxt);
        need(c, O_OMEGA_H, dmtxt);
    }
    need(c, O_OMEGA_ALPHA, dmtxt);
    sec->w.b = c->num[O_B];
    sec->w.m = c->num[O_M];
    sec->w.I_p = c->num[O_IP];
    sec->w.a = c->num[O_A];
    sec->w.e = opt_num(c, O_E, sec->w.a);
    sec->w.omega_h = opt_num(c, O_OMEGA_H, 0.0);
    sec->w.omega_alpha = c->num[O_OMEGA_ALPHA];
    sec->altitude = opt_num(c, O_ALTITUDE, 0.0);
    if (dof == 2) {
        double x = sec->w.e - sec->w.a, r2 = sec->w.I_p / (sec->w.m * sec->w.b * sec->w.b);
        if (!(r2 > x * x))
            die(EXIT_USAGE, "%s = %s: I_p/(m b^2) = %g must exceed x^2 = (e - a)^2 = %g (the mass matrix is not positive definite)",
                c->origin[O_IP], c->text[O_IP], r2, x * x);
    }
    {
        int st = flutter_isa(sec->altitude, &sec->air);
        if (st != FLUTTER_OK) die_status("flutter_isa", st);
    }
    if (dof == 2) {
        int st = flutter_wing_section(&sec->w, sec->air.rho, &sec->s);
        if (st != FLUTTER_OK) die_status("flutter_wing_section", st);
    } else {
        sec->s.a = sec->w.a;
        sec->s.e = sec->w.e;
        sec->s.mu = sec->w.m / (CLI_PI * sec->air.rho * sec->w.b * sec->w.b);
        sec->s.r2 = sec->w.I_p / (sec->w.m * sec->w.b * sec->w.b);
        sec->s.sigma = sec->w.omega_h / sec->w.omega_alpha;
    }
    sec->inertia = sec->w.I_p / (CLI_PI * sec->air.rho * pow(sec->w.b, 4.0));
    sec->vref = sec->w.b * sec->w.omega_alpha;
    sec->wref = sec->w.omega_alpha;
}

static void build_options(const cli *c, const section *sec, flutter_options *o)
{
    flutter_complex co[4];
    int st;
    memset(o, 0, sizeof *o);
    o->theodorsen = (int)opt_num(c, O_THEODORSEN, 0.0);
    o->g = opt_num(c, O_G, 0.0);
    o->k_min = opt_num(c, O_K_MIN, 0.001);
    o->k_max = opt_num(c, O_K_MAX, 1.0);
    o->k_points = (int)opt_num(c, O_K_POINTS, 200.0);
    o->tol = opt_num(c, O_TOL, 1e-12);
    o->max_iter = (int)opt_num(c, O_MAX_ITER, 200.0);
    o->p_aero = (int)opt_num(c, O_P_AERO, 0.0);
    o->v_min = c->set[O_V_MIN] ? c->num[O_V_MIN] / sec->vref : 0.05;
    o->v_max = c->set[O_V_MAX] ? c->num[O_V_MAX] / sec->vref : 10.0;
    o->v_points = (int)opt_num(c, O_V_POINTS, 200.0);
    o->compressibility = (int)opt_num(c, O_COMPRESSIBILITY, 0.0);
    o->mach = opt_num(c, O_MACH, 0.0);
    if (!(o->k_min < o->k_max))
        die(EXIT_USAGE, "%s = %g must be below %s = %g", c->set[O_K_MIN] ? c->origin[O_K_MIN] : "k-min (default)", o->k_min,
            c->set[O_K_MAX] ? c->origin[O_K_MAX] : "k-max (default)", o->k_max);
    if (!(o->v_min < o->v_max))
        die(EXIT_USAGE, "%s = %g must be below %s = %g", c->set[O_V_MIN] ? c->origin[O_V_MIN] : "v-min (default)",
            c->set[O_V_MIN] ? c->num[O_V_MIN] : o->v_min * sec->vref, c->set[O_V_MAX] ? c->origin[O_V_MAX] : "v-max (default)",
            c->set[O_V_MAX] ? c->num[O_V_MAX] : o->v_max * sec->vref);
    if (o->v_max > 1e6 || o->v_min > 1e6)
        die(EXIT_USAGE, "%s: the speed range is above V = 1e6 b w_alpha", c->origin[c->set[O_V_MAX] ? O_V_MAX : O_V_MIN]);
    if (o->compressibility == FLUTTER_PRANDTL_GLAUERT && !(o->mach < 1.0))
        die(EXIT_USAGE, "%s = %s: Prandtl-Glauert (--compressibility pg) needs mach < 1", c->origin[O_MACH], c->text[O_MACH]);
    st = flutter_coefficients(0.0, 0.5, o, co);   /* the library's own check of the options */
    if (st != FLUTTER_OK) die_status("flutter_coefficients (options check)", st);
}

/* ------------------------------------------------------------------------ */
/* Tables, CSV and JSON                                                     */
/* ------------------------------------------------------------------------ */

#define MAX_COLS 24

typedef struct table {
    int ncol, nrow;
    const char *cols[MAX_COLS];
    double *v;    /* nrow x ncol, NaN where there is no value */
} table;

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) die(EXIT_SOLVER, "out of memory");
    return p;
}

static void table_init(table *t, int nrow)
{
    size_t i, n;
    t->nrow = nrow;
    n = (size_t)nrow * (size_t)t->ncol;
    t->v = (double *)xmalloc(n * sizeof(double));
    for (i = 0; i < n; ++i) t->v[i] = CLI_NAN;
}

static void table_add_col(table *t, const char *name)
{
    if (t->ncol < MAX_COLS) t->cols[t->ncol++] = name;
}

#define TV(t, r, col) ((t)->v[(size_t)(r) * (size_t)(t)->ncol + (size_t)(col)])

static int finite_d(double v) { return v - v == 0.0; }

static FILE *open_out(const char *path, const char *origin)
{
    FILE *f;
    if (strcmp(path, "-") == 0) return stdout;
    f = fopen(path, "w");
    if (!f) die(EXIT_USAGE, "%s: cannot write '%s': %s", origin, path, strerror(errno));
    return f;
}

static void close_out(FILE *f, const char *path, const char *origin)
{
    if (f == stdout) {
        if (fflush(f) != 0 || ferror(f)) die(EXIT_USAGE, "%s: error writing standard output", origin);
        return;
    }
    if (ferror(f) | fclose(f)) die(EXIT_USAGE, "%s: error writing '%s'", origin, path);
}

/* The shortest of %.15g, %.16g, %.17g that reads back as the same double. */
static void fmt_exact(char *buf, size_t n, double v)
{
    int prec;
    for (prec = 15; prec < 17; ++prec) {
        snprintf(buf, n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) return;
    }
    snprintf(buf, n, "%.17g", v);
}

static void write_csv(const cli *c, const table *t)
{
    FILE *f = open_out(c->text[O_CSV], c->origin[O_CSV]);
    int r, k;
    for (k = 0; k < t->ncol; ++k) fprintf(f, "%s%s", k ? "," : "", t->cols[k]);
    fputc('\n', f);
    for (r = 0; r < t->nrow; ++r) {
        for (k = 0; k < t->ncol; ++k) {
            double v = TV(t, r, k);
            if (k) fputc(',', f);
            if (finite_d(v)) {
                char b[40];
                fmt_exact(b, sizeof b, v);
                fputs(b, f);
            }
        }
        fputc('\n', f);
    }
    close_out(f, c->text[O_CSV], c->origin[O_CSV]);
}

/* A small streaming JSON writer with indentation. */
typedef struct jw {
    FILE *f;
    int depth, after_key;
    int first[32], inl[32];
} jw;

static void jw_prefix(jw *w)
{
    int i;
    if (w->after_key) { w->after_key = 0; return; }
    if (w->depth == 0) return;
    if (!w->first[w->depth]) fputc(',', w->f);
    if (w->inl[w->depth]) {
        if (!w->first[w->depth]) fputc(' ', w->f);
    } else {
        fputc('\n', w->f);
        for (i = 0; i < w->depth; ++i) fputs("  ", w->f);
    }
    w->first[w->depth] = 0;
}

static void jw_open(jw *w, char ch, int inl)
{
    jw_prefix(w);
    fputc(ch, w->f);
    ++w->depth;
    w->first[w->depth] = 1;
    w->inl[w->depth] = inl || w->inl[w->depth - 1];
}

static void jw_close(jw *w, char ch)
{
    int empty = w->first[w->depth], il = w->inl[w->depth], i;
    --w->depth;
    if (!empty && !il) {
        fputc('\n', w->f);
        for (i = 0; i < w->depth; ++i) fputs("  ", w->f);
    }
    fputc(ch, w->f);
}

static void jw_raw_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\') fprintf(f, "\\%c", ch);
        else if (ch == '\n') fputs("\\n", f);
        else if (ch < 0x20) fprintf(f, "\\u%04x", ch);
        else fputc(ch, f);
    }
    fputc('"', f);
}

static void jw_key(jw *w, const char *k)
{
    jw_prefix(w);
    jw_raw_str(w->f, k);
    fputs(": ", w->f);
    w->after_key = 1;
}

static void jw_num(jw *w, double v)
{
    jw_prefix(w);
    if (finite_d(v)) {
        char b[40];
        fmt_exact(b, sizeof b, v);
        fputs(b, w->f);
    } else {
        fputs("null", w->f);
    }
}

static void jw_str(jw *w, const char *s) { jw_prefix(w); jw_raw_str(w->f, s); }
static void jw_bool(jw *w, int b) { jw_prefix(w); fputs(b ? "true" : "false", w->f); }
static void jw_null(jw *w) { jw_prefix(w); fputs("null", w->f); }
static void jw_kn(jw *w, const char *k, double v) { jw_key(w, k); jw_num(w, v); }
static void jw_ki(jw *w, const char *k, int v) { jw_key(w, k); jw_prefix(w); fprintf(w->f, "%d", v); }
static void jw_ks(jw *w, const char *k, const char *s) { jw_key(w, k); jw_str(w, s); }
static void jw_kb(jw *w, const char *k, int b) { jw_key(w, k); jw_bool(w, b); }

static void jw_table(jw *w, const table *t)
{
    int r, k;
    jw_key(w, "columns");
    jw_open(w, '[', 1);
    for (k = 0; k < t->ncol; ++k) jw_str(w, t->cols[k]);
    jw_close(w, ']');
    jw_key(w, "table");
    jw_open(w, '[', 0);
    for (r = 0; r < t->nrow; ++r) {
        jw_open(w, '{', 1);
        for (k = 0; k < t->ncol; ++k) jw_kn(w, t->cols[k], TV(t, r, k));
        jw_close(w, '}');
    }
    jw_close(w, ']');
}

static const char *theo_name(const flutter_options *o) { return o->theodorsen ? "approx" : "exact"; }
static const char *comp_name(const flutter_options *o) { return o->compressibility ? "pg" : "none"; }

static void jw_head(jw *w, const cli *c, const char *description)
{
    w->f = stdout;
    w->depth = 0;
    w->after_key = 0;
    w->first[0] = 1;
    w->inl[0] = 0;
    jw_open(w, '{', 0);
    jw_ks(w, "tool", "flutter");
    jw_ks(w, "version", FLUTTER_VERSION_STRING);
    jw_ks(w, "method", c->mname);
    jw_ks(w, "description", description);
    if (c->set[O_CASE]) jw_ks(w, "case", c->text[O_CASE]);
}

static void jw_section(jw *w, const section *sec, int kind)
{
    jw_key(w, "section");
    jw_open(w, '{', 0);
    jw_ks(w, "kind", sec->dim ? "dimensional" : "nondimensional");
    if (sec->dim) {
        jw_key(w, "wing");
        jw_open(w, '{', 1);
        jw_kn(w, "b", sec->w.b);
        jw_kn(w, "m", sec->w.m);
        jw_kn(w, "Ip", sec->w.I_p);
        jw_kn(w, "a", sec->w.a);
        jw_kn(w, "e", sec->w.e);
        jw_kn(w, "omega_h", sec->w.omega_h);
        jw_kn(w, "omega_alpha", sec->w.omega_alpha);
        jw_close(w, '}');
        jw_kn(w, "altitude_m", sec->altitude);
        jw_key(w, "atmosphere");
        jw_open(w, '{', 1);
        jw_kn(w, "T_K", sec->air.T);
        jw_kn(w, "p_Pa", sec->air.p);
        jw_kn(w, "rho_kgm3", sec->air.rho);
        jw_kn(w, "c_ms", sec->air.c);
        jw_close(w, '}');
    }
    jw_kn(w, "a", sec->s.a);
    if (kind == 2) {
        jw_kn(w, "e", sec->s.e);
        jw_kn(w, "mu", sec->s.mu);
        jw_kn(w, "r2", sec->s.r2);
        jw_kn(w, "sigma", sec->s.sigma);
        jw_kn(w, "x", sec->s.e - sec->s.a);
    } else {
        jw_kn(w, "inertia", sec->inertia);
    }
    jw_close(w, '}');
}

static void jw_options(jw *w, const flutter_options *o, int method)
{
    jw_key(w, "options");
    jw_open(w, '{', 0);
    if (method != M_P) jw_ks(w, "theodorsen", theo_name(o));
    else jw_ks(w, "p_aero", o->p_aero ? "steady" : "quasi-steady");
    if (method == M_K || method == M_MATCH) jw_kn(w, "g", o->g);
    if (method == M_K || method == M_SDOF || method == M_MATCH) {
        jw_kn(w, "k_min", o->k_min);
        jw_kn(w, "k_max", o->k_max);
        jw_ki(w, "k_points", o->k_points);
    }
    if (method == M_PK || method == M_P) {
        jw_kn(w, "v_min", o->v_min);
        jw_kn(w, "v_max", o->v_max);
        jw_ki(w, "v_points", o->v_points);
    }
    jw_kn(w, "tol", o->tol);
    jw_ki(w, "max_iter", o->max_iter);
    jw_ks(w, "compressibility", comp_name(o));
    if (method != M_MATCH) jw_kn(w, "mach", o->mach);
    jw_close(w, '}');
}

/* The dimensional numbers of a nondimensional speed and frequency. */
typedef struct dimpt { double tas, eas, mach, omega, hz, q; } dimpt;

static dimpt to_dim(const section *sec, double V, double Om)
{
    dimpt d;
    d.tas = V * sec->vref;
    d.eas = d.tas * sqrt(sec->air.rho / CLI_RHO0);
    d.mach = d.tas / sec->air.c;
    d.omega = Om * sec->wref;
    d.hz = d.omega / (2.0 * CLI_PI);
    d.q = 0.5 * sec->air.rho * d.tas * d.tas;
    return d;
}

static void jw_point(jw *w, const char *key, const section *sec, const flutter_point *p, const char *mode_key)
{
    jw_key(w, key);
    jw_open(w, '{', 0);
    jw_ks(w, "type", p->divergence ? "divergence" : "flutter");
    jw_kn(w, "speed", p->speed);
    jw_kn(w, "freq", p->freq);
    jw_kn(w, "k", p->k);
    jw_ki(w, mode_key, p->branch);
    jw_kb(w, "onset", p->onset);
    if (sec && sec->dim) {
        dimpt d = to_dim(sec, p->speed, p->freq);
        jw_kn(w, "tas_ms", d.tas);
        jw_kn(w, "eas_ms", d.eas);
        jw_kn(w, "mach", d.mach);
        jw_kn(w, "altitude_m", sec->altitude);
        jw_kn(w, "omega_rads", d.omega);
        jw_kn(w, "freq_hz", d.hz);
        jw_kn(w, "q_Pa", d.q);
    }
    jw_close(w, '}');
}

static void jw_files(jw *w, const cli *c)
{
    jw_key(w, "files");
    jw_open(w, '{', 1);
    if (c->set[O_CSV]) jw_ks(w, "csv", c->text[O_CSV]);
    if (c->set[O_SVG]) jw_ks(w, "svg", c->text[O_SVG]);
    if (c->set[O_LOCUS]) jw_ks(w, "locus", c->text[O_LOCUS]);
    jw_close(w, '}');
}

static void jw_end(jw *w, int code)
{
    jw_ki(w, "exit_code", code);
    jw_close(w, '}');
    fputc('\n', w->f);
}

/* ------------------------------------------------------------------------ */
/* Summary printing                                                         */
/* ------------------------------------------------------------------------ */

static int summary_on(const cli *c)
{
    return !c->set[O_JSON] && !(c->set[O_CSV] && strcmp(c->text[O_CSV], "-") == 0);
}

static void print_section(const section *sec, int kind)
{
    if (sec->dim) {
        printf("wing      b = %g m, m = %g kg/m, I_p = %g kg m^2/m, a = %g, e = %g, omega_h = %g rad/s, "
               "omega_alpha = %g rad/s\n", sec->w.b, sec->w.m, sec->w.I_p, sec->w.a, sec->w.e, sec->w.omega_h,
               sec->w.omega_alpha);
        printf("air       altitude %g m, ISA 1976: T = %.2f K, p = %.1f Pa, rho = %.5g kg/m^3, c = %.2f m/s\n",
               sec->altitude, sec->air.T, sec->air.p, sec->air.rho, sec->air.c);
        if (kind == 2)
            printf("section   a = %g, e = %g, mu = %.6g, r2 = %.6g, sigma = %.6g (x = e - a = %g)\n", sec->s.a,
                   sec->s.e, sec->s.mu, sec->s.r2, sec->s.sigma, sec->s.e - sec->s.a);
        else
            printf("section   a = %g, inertia mu r2 = I_p/(pi rho b^4) = %.6g\n", sec->s.a, sec->inertia);
    } else if (kind == 2) {
        printf("section   a = %g, e = %g, mu = %g, r2 = %g, sigma = %g (x = e - a = %g)\n", sec->s.a, sec->s.e,
               sec->s.mu, sec->s.r2, sec->s.sigma, sec->s.e - sec->s.a);
    } else {
        printf("section   a = %g, inertia mu r2 = %g\n", sec->s.a, sec->inertia);
    }
}

static void print_dim(const section *sec, double V, double Om, int divergence)
{
    dimpt d = to_dim(sec, V, Om);
    printf("  %-9s = %-14.6g true airspeed, m/s\n", "TAS", d.tas);
    printf("  %-9s = %-14.6g equivalent airspeed, m/s (TAS sqrt(rho/rho_0))\n", "EAS", d.eas);
    printf("  %-9s = %-14.6g TAS / speed of sound\n", "Mach", d.mach);
    printf("  %-9s = %-14g geometric altitude, m\n", "altitude", sec->altitude);
    if (!divergence) {
        printf("  %-9s = %-14.6g flutter frequency, rad/s\n", "omega_F", d.omega);
        printf("  %-9s = %-14.6g flutter frequency, Hz\n", "f_F", d.hz);
    }
    printf("  %-9s = %-14.6g dynamic pressure, Pa\n", "q", d.q);
}

static void print_point(const section *sec, const flutter_point *p, const char *mode_text)
{
    if (p->divergence) {
        printf("Divergence (static, zero frequency):\n");
        printf("  %-9s = %-14.6f divergence speed U_D/(b w_alpha)\n", "V_D", p->speed);
    } else {
        printf("Flutter:\n");
        printf("  %-9s = %-14.6f flutter speed U_F/(b w_alpha)\n", "V_F", p->speed);
        printf("  %-9s = %-14.6f flutter frequency w_F/w_alpha\n", "w_F/w_a", p->freq);
        printf("  %-9s = %-14.6f reduced frequency b w_F/U_F\n", "k_F", p->k);
        printf("  %-9s = %-14d %s\n", "mode", p->branch, mode_text);
    }
    if (sec->dim) print_dim(sec, p->speed, p->freq, p->divergence);
}

/* Which instability comes first: the static divergence (flutter_divergence)
   against the flutter point f (NULL: none found). The K-method cannot see
   divergence, so its summary says so here; a p-k summary whose answer is
   the divergence has printed it already and does not call this. */
static void print_first_instability(const section *sec, const flutter_options *o, const flutter_point *f)
{
    flutter_point d;
    if (flutter_divergence(&sec->s, o, &d) != FLUTTER_OK) {
        if (f) printf("First instability: flutter (the section does not diverge)\n");
        return;
    }
    if (!f || d.speed < f->speed) {
        printf("First instability: DIVERGENCE at V_D = %.6f (static, flutter_divergence)%s\n", d.speed,
               f ? ", before the flutter speed above" : "");
        if (sec->dim) printf("  %-9s = %-14.6g divergence speed, m/s\n", "U_D", d.speed * sec->vref);
    } else {
        printf("First instability: flutter; static divergence follows at V_D = %.6f\n", d.speed);
    }
}

static void say_wrote(const cli *c, int id, const char *what)
{
    if (c->set[id] && summary_on(c) && strcmp(c->text[id], "-") != 0) printf("wrote %s (%s)\n", c->text[id], what);
}

/* ------------------------------------------------------------------------ */
/* Plots                                                                    */
/* ------------------------------------------------------------------------ */

static const char *const COLORS[4] = { "#1f5fa8", "#d1352b", "#2a9d4b", "#8e44ad" };

/* A number for SVG text, with a real minus sign. */
static void unum(char *buf, size_t n, double v, const char *fmt)
{
    char t[48];
    snprintf(t, sizeof t, fmt, v);
    if (t[0] == '-') copy_str(buf, n, "\xe2\x88\x92", t + 1);
    else copy_str(buf, n, "", t);
}

static void subtitle_section(char *buf, size_t n, const section *sec, const char *model)
{
    char a[24], e[24];
    unum(a, sizeof a, sec->s.a, "%g");
    unum(e, sizeof e, sec->s.e, "%g");
    if (sec->dim)
        snprintf(buf, n, "%s\nb = %g m, a = %s, e = %s, \xcf\x89_\xce\xb1 = %g rad/s;  at %g m: \xce\xbc = %.4g, "
                 "r\xc2\xb2 = %.4g, \xcf\x83 = %.4g", model, sec->w.b, a, e, sec->w.omega_alpha, sec->altitude,
                 sec->s.mu, sec->s.r2, sec->s.sigma);
    else
        snprintf(buf, n, "%s;  a = %s, e = %s, \xce\xbc = %g, r\xc2\xb2 = %g, \xcf\x83 = %g", model, a, e, sec->s.mu,
                 sec->s.r2, sec->s.sigma);
}

static void mark_label(char *buf, size_t n, const section *sec, double V, double Om, int divergence)
{
    if (divergence) {
        if (sec->dim) snprintf(buf, n, "V_D = %.1f m/s", V * sec->vref);
        else snprintf(buf, n, "V_D = %.3f", V);
    } else if (sec->dim) {
        snprintf(buf, n, "V_F = %.1f m/s, \xcf\x89_F = %.2f rad/s", V * sec->vref, Om * sec->wref);
    } else {
        snprintf(buf, n, "V_F = %.3f, \xcf\x89_F/\xcf\x89_\xce\xb1 = %.3f", V, Om);
    }
}

static void axis_labels(plot_figure *fig, const section *sec, int match)
{
    (void)match;
    if (sec->dim) snprintf(fig->xlabel, sizeof fig->xlabel, "TAS (m/s)");
    else snprintf(fig->xlabel, sizeof fig->xlabel, "V = U/(b \xcf\x89_\xce\xb1)");
    snprintf(fig->p[1].ylabel, sizeof fig->p[1].ylabel, "%s",
             sec->dim ? "\xcf\x89 (rad/s)" : "\xcf\x89/\xcf\x89_\xce\xb1");
}

static void write_svg_file(const cli *c, int id, const plot_figure *fig)
{
    FILE *f = open_out(c->text[id], c->origin[id]);
    if (plot_write_svg(f, fig) != 0) die(EXIT_USAGE, "%s: error writing '%s'", c->origin[id], c->text[id]);
    close_out(f, c->text[id], c->origin[id]);
}

/* The V-g / V-f diagram of the K-method from its table. */
static void plot_k(const cli *c, const section *sec, const flutter_options *o, const flutter_vg_point *rows, int n,
                   const flutter_point *fp, const flutter_point *cr, int nc, int match)
{
    plot_figure *fig = (plot_figure *)xmalloc(sizeof *fig);
    double *buf = (double *)xmalloc(6 * (size_t)n * sizeof(double)), xmax;
    int b, j;
    char gs[32], model[160];
    static char lab[2][64];
    memset(fig, 0, sizeof *fig);
    for (b = 0; b < 2; ++b) {
        double *x = buf + (size_t)(3 * b) * (size_t)n, *g = x + n, *w = g + n;
        for (j = 0; j < n; ++j) {
            int ok = rows[j].valid[b];
            x[j] = ok ? rows[j].speed[b] * sec->vref : CLI_NAN;
            g[j] = ok ? rows[j].g[b] : CLI_NAN;
            w[j] = ok ? rows[j].freq[b] * sec->wref : CLI_NAN;
        }
        snprintf(lab[b], sizeof lab[b], "branch %d%s", b, fp && fp->branch == b ? " (flutters)" : "");
        fig->p[0].s[b].x = x;
        fig->p[0].s[b].y = g;
        fig->p[0].s[b].n = n;
        fig->p[0].s[b].color = COLORS[b];
        fig->p[0].s[b].label = lab[b];
        fig->p[1].s[b] = fig->p[0].s[b];
        fig->p[1].s[b].y = w;
        fig->p[1].s[b].label = NULL;
    }
    fig->p[0].ns = fig->p[1].ns = 2;
    fig->np = 2;
    snprintf(fig->title, sizeof fig->title, "V-g and V-f diagrams: %s", match ? "match point, K-method" : "K-method");
    snprintf(model, sizeof model, "%s C(k)%s%s", o->theodorsen ? "approximate" : "exact",
             o->compressibility ? ", Prandtl-Glauert" : "", "");
    if (match) {
        size_t l = strlen(model);
        snprintf(model + l, sizeof model - l, ", matched Mach number %.4f", o->mach);
    }
    subtitle_section(fig->subtitle, sizeof fig->subtitle, sec, model);
    axis_labels(fig, sec, match);
    snprintf(fig->p[0].ylabel, sizeof fig->p[0].ylabel, "g (damping required)");
    fig->p[0].has_hline = 1;
    fig->p[0].hline = o->g;
    unum(gs, sizeof gs, o->g, "%g");
    snprintf(fig->p[0].hline_label, sizeof fig->p[0].hline_label, "g = %s (available)", gs);
    fig->xauto = 0;
    fig->xmin = c->set[O_V_MIN] ? c->num[O_V_MIN] : 0.0;
    if (c->set[O_V_MAX]) {
        xmax = c->num[O_V_MAX];
    } else if (fp) {
        /* twice the flutter speed, stretched to show the other crossings up to 5 V_F */
        double last = 0.0;
        for (j = 0; j < nc; ++j) if (cr[j].speed > last && cr[j].speed < 5.0 * fp->speed) last = cr[j].speed;
        xmax = (1.2 * last > 2.0 * fp->speed ? 1.2 * last : 2.0 * fp->speed) * sec->vref;
    } else {
        xmax = 0.0;
        for (b = 0; b < 2; ++b) if (rows[0].valid[b] && rows[0].speed[b] > xmax) xmax = rows[0].speed[b];
        xmax = xmax > 0.0 ? 5.0 * xmax * sec->vref : 10.0 * sec->vref;
    }
    fig->xmax = xmax;
    if (fp) {
        fig->p[0].has_mark = fig->p[1].has_mark = 1;
        fig->p[0].mx = fig->p[1].mx = fp->speed * sec->vref;
        fig->p[0].my = o->g;
        fig->p[1].my = fp->freq * sec->wref;
        fig->mark_vline = 1;
        mark_label(fig->mark_label, sizeof fig->mark_label, sec, fp->speed, fp->freq, 0);
    }
    /* the other crossings of g = o->g: open dots, labelled */
    for (j = 0; j < nc && fig->p[0].nann < PLOT_MAX_ANN; ++j) {
        plot_panel *p = &fig->p[0];
        if (fp && fabs(cr[j].speed - fp->speed) <= 1e-6 * fp->speed && cr[j].branch == fp->branch) continue;
        p->ax[p->nann] = cr[j].speed * sec->vref;
        p->ay[p->nann] = o->g;
        p->acolor[p->nann] = COLORS[cr[j].branch & 1];
        if (sec->dim) snprintf(p->at[p->nann], sizeof p->at[p->nann], "%s %.1f m/s", cr[j].onset ? "onset" : "offset",
                               cr[j].speed * sec->vref);
        else snprintf(p->at[p->nann], sizeof p->at[p->nann], "%s V = %.3f", cr[j].onset ? "onset" : "offset", cr[j].speed);
        ++p->nann;
    }
    write_svg_file(c, O_SVG, fig);
    free(buf);
    free(fig);
}

/* Speed annotations along locus curves: about five round speeds. */
static void locus_ann(plot_panel *p, const section *sec, const double *speeds, int n, const double *xs,
                      const double *ys, const char *color, int label)
{
    double lo = speeds[0], hi = speeds[n - 1], step, t, raw;
    if (n < 2) return;
    raw = (hi - lo) * sec->vref / 4.0;
    step = pow(10.0, floor(log10(raw)));
    raw /= step;
    step *= raw < 1.5 ? 1.0 : raw < 3.0 ? 2.0 : raw < 7.0 ? 5.0 : 10.0;
    for (t = ceil(lo * sec->vref / step) * step; t <= hi * sec->vref * (1.0 + 1e-12); t += step) {
        int j, best = 0;
        for (j = 1; j < n; ++j)
            if (fabs(speeds[j] * sec->vref - t) < fabs(speeds[best] * sec->vref - t)) best = j;
        if (p->nann >= PLOT_MAX_ANN || !finite_d(xs[best]) || !finite_d(ys[best])) continue;
        if (fabs(speeds[best] * sec->vref - t) > 0.51 * (speeds[1] - speeds[0]) * sec->vref) continue;
        p->ax[p->nann] = xs[best];
        p->ay[p->nann] = ys[best];
        p->acolor[p->nann] = color;
        if (label) {
            if (sec->dim) snprintf(p->at[p->nann], sizeof p->at[p->nann], "%g m/s", t);
            else snprintf(p->at[p->nann], sizeof p->at[p->nann], "V = %g", t);
        } else {
            p->at[p->nann][0] = 0;
        }
        ++p->nann;
    }
}

/* V-g / V-f (decay and frequency against speed) and the locus, for p-k
   (nm = 2 modes) and p (nm = 4 tracked roots; conjugates share a colour). */
static void plot_modes(const cli *c, const section *sec, const char *method, const char *model, const double *speeds,
                       int n, int nm, const double *re, const double *im, const flutter_point *fp, const char *const *labels)
{
    plot_figure *fig = (plot_figure *)xmalloc(sizeof *fig);
    double *x = (double *)xmalloc((size_t)n * sizeof(double));
    double *buf = (double *)xmalloc(3 * (size_t)n * (size_t)nm * sizeof(double));
    int i, j;
    for (j = 0; j < n; ++j) x[j] = speeds[j] * sec->vref;
    for (i = 0; i < nm; ++i) {
        double *dr = buf + (size_t)(3 * i) * (size_t)n, *fr = dr + n, *fpos = fr + n;
        for (j = 0; j < n; ++j) {
            dr[j] = re[(size_t)j * (size_t)nm + (size_t)i] * sec->wref;
            fr[j] = im[(size_t)j * (size_t)nm + (size_t)i] * sec->wref;
            /* V-g/V-f: only the roots in the upper half plane */
            fpos[j] = fr[j] >= -1e-12 * (1.0 + fabs(fr[j])) ? fr[j] : CLI_NAN;
        }
    }
    if (c->set[O_SVG]) {
        memset(fig, 0, sizeof *fig);
        fig->np = 2;
        for (i = 0; i < nm; ++i) {
            double *dr = buf + (size_t)(3 * i) * (size_t)n, *fpos = dr + 2 * n;
            plot_series *s0 = &fig->p[0].s[fig->p[0].ns++], *s1 = &fig->p[1].s[fig->p[1].ns++];
            double *dmask = (double *)xmalloc((size_t)n * sizeof(double));
            for (j = 0; j < n; ++j) dmask[j] = finite_d(fpos[j]) ? dr[j] : CLI_NAN;
            s0->x = x;
            s0->y = dmask;
            s0->n = n;
            s0->color = COLORS[nm == 2 ? i : (i == 0 || i == 3) ? 1 : 0];
            s0->label = labels[i];
            *s1 = *s0;
            s1->y = fpos;
            s1->label = NULL;
        }
        snprintf(fig->title, sizeof fig->title, "V-g and V-f diagrams: %s", method);
        subtitle_section(fig->subtitle, sizeof fig->subtitle, sec, model);
        axis_labels(fig, sec, 0);
        snprintf(fig->p[0].ylabel, sizeof fig->p[0].ylabel, "%s",
                 sec->dim ? "decay rate Re s (1/s)" : "decay rate \xce\x93/\xcf\x89_\xce\xb1");
        fig->p[0].has_hline = 1;
        fig->p[0].hline = 0.0;
        snprintf(fig->p[0].hline_label, sizeof fig->p[0].hline_label, "neutral (unstable above)");
        fig->xauto = 0;
        fig->xmin = 0.0;
        fig->xmax = x[n - 1];
        if (fp) {
            fig->p[0].has_mark = fig->p[1].has_mark = 1;
            fig->p[0].mx = fig->p[1].mx = fp->speed * sec->vref;
            fig->p[0].my = 0.0;
            fig->p[1].my = fp->freq * sec->wref;
            fig->mark_vline = 1;
            mark_label(fig->mark_label, sizeof fig->mark_label, sec, fp->speed, fp->freq, fp->divergence);
        }
        write_svg_file(c, O_SVG, fig);
        for (i = 0; i < nm; ++i) free((void *)fig->p[0].s[i].y);
    }
    if (c->set[O_LOCUS]) {
        plot_panel *p;
        memset(fig, 0, sizeof *fig);
        fig->np = 1;
        p = &fig->p[0];
        for (i = 0; i < nm; ++i) {
            double *dr = buf + (size_t)(3 * i) * (size_t)n, *fr = dr + n;
            plot_series *s = &p->s[p->ns++];
            s->x = dr;
            s->y = fr;
            s->n = n;
            s->color = COLORS[nm == 2 ? i : (i == 0 || i == 3) ? 1 : 0];
            s->label = labels[i];
            s->arrow = 1;
            locus_ann(p, sec, speeds, n, dr, fr, s->color, nm == 2 || i < 2);
        }
        snprintf(fig->title, sizeof fig->title, "Root locus: %s, %s from %.3g to %.3g%s", method,
                 sec->dim ? "TAS rising" : "V rising", speeds[0] * sec->vref, speeds[n - 1] * sec->vref,
                 sec->dim ? " m/s" : "");
        fig->panel_h = 430.0;
        subtitle_section(fig->subtitle, sizeof fig->subtitle, sec, model);
        snprintf(fig->xlabel, sizeof fig->xlabel, "%s",
                 sec->dim ? "Re s (1/s), decay rate" : "Re s/\xcf\x89_\xce\xb1 = \xce\x93/\xcf\x89_\xce\xb1, decay rate");
        snprintf(p->ylabel, sizeof p->ylabel, "%s", sec->dim ? "Im s (rad/s)" : "Im s/\xcf\x89_\xce\xb1 = \xcf\x89/\xcf\x89_\xce\xb1");
        p->has_vline = 1;
        p->vline = 0.0;
        snprintf(p->vline_label, sizeof p->vline_label, "unstable \xe2\x86\x92");
        snprintf(p->vline_left, sizeof p->vline_left, "\xe2\x86\x90 stable");
        fig->xauto = 1;
        if (fp) {
            p->has_mark = 1;
            p->mx = 0.0;
            p->my = fp->freq * sec->wref;
            mark_label(fig->mark_label, sizeof fig->mark_label, sec, fp->speed, fp->freq, fp->divergence);
        }
        write_svg_file(c, O_LOCUS, fig);
    }
    free(buf);
    free(x);
    free(fig);
}

/* ------------------------------------------------------------------------ */
/* Methods                                                                  */
/* ------------------------------------------------------------------------ */

static void check_outputs(const cli *c)
{
    if (c->set[O_JSON] && c->set[O_CSV] && strcmp(c->text[O_CSV], "-") == 0)
        die(EXIT_USAGE, "--csv - and --json both want stdout; give --csv a file name");
}

static int run_k(const cli *c)
{
    section sec;
    flutter_options o;
    flutter_point f, *cr = NULL;
    flutter_vg_point *rows;
    int st, nc = 0, nrows = 0, have, j, b, code;
    table t;
    resolve_section(c, &sec, 2, 2);
    build_options(c, &sec, &o);
    st = flutter_k_method(&sec.s, &o, &f);
    if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_k_method", st);
    have = st == FLUTTER_OK;
    cr = (flutter_point *)xmalloc(64 * sizeof *cr);
    st = flutter_k_crossings(&sec.s, &o, cr, 64, &nc);
    if (st == FLUTTER_ESIZE) {
        free(cr);
        cr = (flutter_point *)xmalloc((size_t)nc * sizeof *cr);
        st = flutter_k_crossings(&sec.s, &o, cr, nc, &nc);
    }
    if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_k_crossings", st);
    st = flutter_vg_table(&sec.s, &o, NULL, 0, &nrows);
    if (st != FLUTTER_OK) die_status("flutter_vg_table", st);
    rows = (flutter_vg_point *)xmalloc((size_t)nrows * sizeof *rows);
    st = flutter_vg_table(&sec.s, &o, rows, nrows, &nrows);
    if (st != FLUTTER_OK) die_status("flutter_vg_table", st);

    memset(&t, 0, sizeof t);
    table_add_col(&t, "k");
    table_add_col(&t, "V0"); table_add_col(&t, "Omega0"); table_add_col(&t, "g0");
    table_add_col(&t, "V1"); table_add_col(&t, "Omega1"); table_add_col(&t, "g1");
    if (sec.dim) {
        table_add_col(&t, "TAS0_ms"); table_add_col(&t, "omega0_rads");
        table_add_col(&t, "TAS1_ms"); table_add_col(&t, "omega1_rads");
    }
    table_init(&t, nrows);
    for (j = 0; j < nrows; ++j) {
        TV(&t, j, 0) = rows[j].k;
        for (b = 0; b < 2; ++b) {
            if (!rows[j].valid[b]) continue;
            TV(&t, j, 1 + 3 * b) = rows[j].speed[b];
            TV(&t, j, 2 + 3 * b) = rows[j].freq[b];
            TV(&t, j, 3 + 3 * b) = rows[j].g[b];
            if (sec.dim) {
                TV(&t, j, 7 + 2 * b) = rows[j].speed[b] * sec.vref;
                TV(&t, j, 8 + 2 * b) = rows[j].freq[b] * sec.wref;
            }
        }
    }
    code = have ? EXIT_FLUTTER_OK : EXIT_NO_FLUTTER;
    if (c->set[O_CSV]) write_csv(c, &t);
    if (c->set[O_SVG]) plot_k(c, &sec, &o, rows, nrows, have ? &f : NULL, cr, nc, 0);

    if (c->set[O_JSON]) {
        jw w;
        jw_head(&w, c, "K-method (V-g)");
        jw_ks(&w, "status", have ? "flutter" : "no flutter");
        jw_section(&w, &sec, 2);
        jw_options(&w, &o, M_K);
        if (have) jw_point(&w, "flutter", &sec, &f, "branch");
        else { jw_key(&w, "flutter"); jw_null(&w); }
        jw_key(&w, "crossings");
        jw_open(&w, '[', 0);
        for (j = 0; j < nc; ++j) {
            jw_open(&w, '{', 1);
            jw_kn(&w, "speed", cr[j].speed);
            jw_kn(&w, "freq", cr[j].freq);
            jw_kn(&w, "k", cr[j].k);
            jw_ki(&w, "branch", cr[j].branch);
            jw_kb(&w, "onset", cr[j].onset);
            if (sec.dim) jw_kn(&w, "tas_ms", cr[j].speed * sec.vref);
            jw_close(&w, '}');
        }
        jw_close(&w, ']');
        jw_files(&w, c);
        jw_table(&w, &t);
        jw_end(&w, code);
    } else if (summary_on(c)) {
        printf("K-method (V-g), %s Theodorsen C(k), structural damping g = %g%s\n", o.theodorsen ? "approximate" : "exact",
               o.g, o.compressibility ? ", Prandtl-Glauert" : "");
        print_section(&sec, 2);
        if (o.compressibility || o.mach > 0.0) printf("Mach      %g (aerodynamics), compressibility %s\n", o.mach, comp_name(&o));
        printf("sweep     k from %g down to %g, %d intervals\n", o.k_max, o.k_min, o.k_points);
        if (have) {
            char mt[96];
            snprintf(mt, sizeof mt, "branch %d, the %s-frequency branch at k = %g", f.branch, f.branch ? "higher" : "lower",
                     o.k_max);
            print_point(&sec, &f, mt);
            if (sec.dim && !o.compressibility)
                printf("  (the aerodynamics are incompressible; flutter match gives the Mach-consistent point)\n");
        } else {
            printf("No flutter: no branch's g rises through g = %g for k in [%g, %g]\n", o.g, o.k_min, o.k_max);
        }
        print_first_instability(&sec, &o, have ? &f : NULL);
        if (nc > 0) {
            printf("Crossings of g = %g (%d):\n", o.g, nc);
            for (j = 0; j < nc; ++j) {
                printf("  V = %.6f  w/w_a = %.6f  k = %.6f  branch %d  %s", cr[j].speed, cr[j].freq, cr[j].k, cr[j].branch,
                       cr[j].onset ? "onset" : "offset");
                if (sec.dim) printf("  TAS = %.6g m/s", cr[j].speed * sec.vref);
                printf("\n");
            }
        }
        say_wrote(c, O_CSV, "V-g table");
        say_wrote(c, O_SVG, "V-g and V-f diagrams");
    }
    free(t.v);
    free(rows);
    free(cr);
    return code;
}

/* Wind-off coupled frequencies Omega_0 <= Omega_1 of the section. */
static void windoff(const flutter_section *s, double om[2])
{
    double x = s->e - s->a, s2 = s->sigma * s->sigma;
    double qa = s->r2 - x * x, qb = -(s2 * s->r2 + s->r2), qc = s2 * s->r2;
    double d = sqrt(qb * qb - 4.0 * qa * qc), w1 = (-qb - d) / (2.0 * qa), w2 = (-qb + d) / (2.0 * qa);
    om[0] = sqrt(w1 > 0.0 ? w1 : 0.0);
    om[1] = sqrt(w2 > 0.0 ? w2 : 0.0);
}

/* The speeds of a p or p-k table: v_min to the given v_max, or to 2 V_F. */
static double *sweep_speeds(const cli *c, const flutter_options *o, const flutter_point *fp, int have, int *n)
{
    double vmax = o->v_max, *v;
    int j;
    if (!c->set[O_V_MAX] && have && 2.0 * fp->speed < vmax) vmax = 2.0 * fp->speed;
    if (!(vmax > o->v_min)) vmax = o->v_min * 2.0;
    *n = o->v_points + 1;
    v = (double *)xmalloc((size_t)*n * sizeof(double));
    for (j = 0; j < *n; ++j) v[j] = o->v_min + (vmax - o->v_min) * (double)j / (double)o->v_points;
    return v;
}

static int run_pk(const cli *c)
{
    section sec;
    flutter_options o;
    flutter_point f;
    flutter_mode *modes, at[2];
    double *speeds, *re, *im, om[2];
    int st, have, n, ngot, j, i, code, have_at = 0;
    table t;
    char lab0[96], lab1[96];
    const char *labels[2];
    resolve_section(c, &sec, 2, 2);
    build_options(c, &sec, &o);
    st = flutter_pk_method(&sec.s, &o, &f);
    if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_pk_method", st);
    have = st == FLUTTER_OK;
    if (c->set[O_SPEED]) {
        st = flutter_pk(&sec.s, c->num[O_SPEED] / sec.vref, &o, at);
        if (st != FLUTTER_OK) die_status("flutter_pk", st);
        have_at = 1;
    }
    speeds = sweep_speeds(c, &o, &f, have, &n);
    modes = (flutter_mode *)xmalloc(2 * (size_t)n * sizeof *modes);
    st = flutter_pk_table(&sec.s, &o, speeds, n, modes);
    ngot = n;
    if (st != FLUTTER_OK) {
        /* keep the longest prefix of the sweep the iteration converges on */
        int lo = 0, hi = n;
        if (st == FLUTTER_EINVAL) die_status("flutter_pk_table", st);
        while (hi - lo > 1) {
            int mid = (lo + hi) / 2;
            if (flutter_pk_table(&sec.s, &o, speeds, mid, modes) == FLUTTER_OK) lo = mid;
            else hi = mid;
        }
        if (lo < 2) die_status("flutter_pk_table", st);
        ngot = lo;
        st = flutter_pk_table(&sec.s, &o, speeds, ngot, modes);
        if (st != FLUTTER_OK) die_status("flutter_pk_table", st);
    }
    memset(&t, 0, sizeof t);
    table_add_col(&t, "V");
    table_add_col(&t, "Omega0"); table_add_col(&t, "decay0"); table_add_col(&t, "k0"); table_add_col(&t, "iterations0");
    table_add_col(&t, "Omega1"); table_add_col(&t, "decay1"); table_add_col(&t, "k1"); table_add_col(&t, "iterations1");
    if (sec.dim) {
        table_add_col(&t, "TAS_ms");
        table_add_col(&t, "omega0_rads"); table_add_col(&t, "decay0_per_s");
        table_add_col(&t, "omega1_rads"); table_add_col(&t, "decay1_per_s");
    }
    table_init(&t, ngot);
    re = (double *)xmalloc(2 * (size_t)ngot * sizeof(double));
    im = (double *)xmalloc(2 * (size_t)ngot * sizeof(double));
    for (j = 0; j < ngot; ++j) {
        TV(&t, j, 0) = speeds[j];
        for (i = 0; i < 2; ++i) {
            const flutter_mode *m = &modes[2 * j + i];
            TV(&t, j, 1 + 4 * i) = m->freq;
            TV(&t, j, 2 + 4 * i) = m->decay;
            TV(&t, j, 3 + 4 * i) = m->k;
            TV(&t, j, 4 + 4 * i) = m->iterations;
            if (sec.dim) {
                TV(&t, j, 10 + 2 * i) = m->freq * sec.wref;
                TV(&t, j, 11 + 2 * i) = m->decay * sec.wref;
            }
            re[2 * j + i] = m->decay;
            im[2 * j + i] = m->freq;
        }
        if (sec.dim) TV(&t, j, 9) = speeds[j] * sec.vref;
    }
    windoff(&sec.s, om);
    snprintf(lab0, sizeof lab0, "mode 0 (wind-off \xce\xa9 = %.3f)%s", om[0], have && f.branch == 0 ? ", flutters" : "");
    snprintf(lab1, sizeof lab1, "mode 1 (wind-off \xce\xa9 = %.3f)%s", om[1], have && f.branch == 1 ? ", flutters" : "");
    labels[0] = lab0;
    labels[1] = lab1;
    code = have ? EXIT_FLUTTER_OK : EXIT_NO_FLUTTER;
    if (c->set[O_CSV]) write_csv(c, &t);
    if (c->set[O_SVG] || c->set[O_LOCUS]) {
        char model[96];
        snprintf(model, sizeof model, "%s C(k)%s", o.theodorsen ? "approximate" : "exact",
                 o.compressibility ? ", Prandtl-Glauert" : "");
        plot_modes(c, &sec, "p-k method", model, speeds, ngot, 2, re, im, have ? &f : NULL, labels);
    }
    if (c->set[O_JSON]) {
        jw w;
        jw_head(&w, c, "p-k method");
        jw_ks(&w, "status", have ? "flutter" : "no flutter");
        jw_section(&w, &sec, 2);
        jw_options(&w, &o, M_PK);
        if (have) jw_point(&w, "flutter", &sec, &f, "mode");
        else { jw_key(&w, "flutter"); jw_null(&w); }
        jw_key(&w, "windoff_freq");
        jw_open(&w, '[', 1);
        jw_num(&w, om[0]);
        jw_num(&w, om[1]);
        jw_close(&w, ']');
        if (have_at) {
            jw_key(&w, "modes_at_speed");
            jw_open(&w, '{', 0);
            jw_kn(&w, "speed", c->num[O_SPEED] / sec.vref);
            jw_key(&w, "modes");
            jw_open(&w, '[', 0);
            for (i = 0; i < 2; ++i) {
                jw_open(&w, '{', 1);
                jw_kn(&w, "freq", at[i].freq);
                jw_kn(&w, "decay", at[i].decay);
                jw_kn(&w, "k", at[i].k);
                jw_ki(&w, "iterations", at[i].iterations);
                jw_close(&w, '}');
            }
            jw_close(&w, ']');
            jw_close(&w, '}');
        }
        jw_files(&w, c);
        jw_table(&w, &t);
        jw_end(&w, code);
    } else if (summary_on(c)) {
        printf("p-k method (A(ik) at k = Im p), %s Theodorsen C(k)%s\n", o.theodorsen ? "approximate" : "exact",
               o.compressibility ? ", Prandtl-Glauert" : "");
        print_section(&sec, 2);
        printf("sweep     V from %g to %g, %d intervals; wind-off frequencies Omega = %.6f, %.6f\n", o.v_min, o.v_max,
               o.v_points, om[0], om[1]);
        if (have) {
            char mt[96];
            snprintf(mt, sizeof mt, "mode %d, the one from the %s wind-off frequency %.6f", f.branch,
                     f.branch ? "higher" : "lower", om[f.branch]);
            print_point(&sec, &f, mt);
        } else {
            printf("No flutter: no mode's decay rate turns positive for V in [%g, %g]\n", o.v_min, o.v_max);
        }
        if (!(have && f.divergence)) print_first_instability(&sec, &o, have ? &f : NULL);
        if (have_at) {
            printf("Modes at V = %g (flutter_pk, sorted by frequency):\n", c->num[O_SPEED] / sec.vref);
            for (i = 0; i < 2; ++i)
                printf("  mode %d: w/w_a = %.6f  decay G/w_a = %.6f  k = %.6f  (%d iterations)\n", i, at[i].freq,
                       at[i].decay, at[i].k, at[i].iterations);
        }
        if (ngot < n) printf("note: the p-k iteration stops converging beyond V = %g; the table ends there\n", speeds[ngot - 1]);
        say_wrote(c, O_CSV, "p-k table");
        say_wrote(c, O_SVG, "V-g and V-f diagrams");
        say_wrote(c, O_LOCUS, "root locus");
    }
    free(t.v);
    free(re);
    free(im);
    free(modes);
    free(speeds);
    return code;
}

/* Orders cur[] to follow prev[] (the permutation with the least total move). */
static void track4(const flutter_complex prev[4], flutter_complex cur[4])
{
    static const int P[24][4] = {
        {0,1,2,3},{0,1,3,2},{0,2,1,3},{0,2,3,1},{0,3,1,2},{0,3,2,1},{1,0,2,3},{1,0,3,2},{1,2,0,3},{1,2,3,0},
        {1,3,0,2},{1,3,2,0},{2,0,1,3},{2,0,3,1},{2,1,0,3},{2,1,3,0},{2,3,0,1},{2,3,1,0},{3,0,1,2},{3,0,2,1},
        {3,1,0,2},{3,1,2,0},{3,2,0,1},{3,2,1,0}
    };
    flutter_complex tmp[4];
    double best = HUGE_VAL;
    int k, i, bi = 0;
    for (k = 0; k < 24; ++k) {
        double d = 0.0;
        for (i = 0; i < 4; ++i) d += hypot(cur[P[k][i]].re - prev[i].re, cur[P[k][i]].im - prev[i].im);
        if (d < best) { best = d; bi = k; }
    }
    for (i = 0; i < 4; ++i) tmp[i] = cur[P[bi][i]];
    memcpy(cur, tmp, sizeof tmp);
}

static int run_p(const cli *c)
{
    section sec;
    flutter_options o;
    flutter_point f;
    flutter_complex at[4], *roots;
    double *speeds, *re, *im;
    int st, have, n, j, i, code, have_at = 0;
    table t;
    static const char *const colnames[8] = { "re_s1", "im_s1", "re_s2", "im_s2", "re_s3", "im_s3", "re_s4", "im_s4" };
    const char *labels[4] = { "higher-frequency pair", "lower-frequency pair", NULL, NULL };
    resolve_section(c, &sec, 2, 2);
    build_options(c, &sec, &o);
    st = flutter_p_method(&sec.s, &o, &f);
    if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_p_method", st);
    have = st == FLUTTER_OK;
    if (c->set[O_SPEED]) {
        st = flutter_p(&sec.s, c->num[O_SPEED] / sec.vref, &o, at);
        if (st != FLUTTER_OK) die_status("flutter_p", st);
        have_at = 1;
    }
    if (have && !f.divergence) labels[f.branch ? 0 : 1] = f.branch ? "higher-frequency pair (flutters)" : "lower-frequency pair (flutters)";
    speeds = sweep_speeds(c, &o, &f, have, &n);
    roots = (flutter_complex *)xmalloc(4 * (size_t)n * sizeof *roots);
    for (j = 0; j < n; ++j) {
        st = flutter_p(&sec.s, speeds[j], &o, roots + 4 * j);
        if (st != FLUTTER_OK) die_status("flutter_p", st);
    }
    memset(&t, 0, sizeof t);
    table_add_col(&t, "V");
    for (i = 0; i < 8; ++i) table_add_col(&t, colnames[i]);
    if (sec.dim) table_add_col(&t, "TAS_ms");
    table_init(&t, n);
    re = (double *)xmalloc(4 * (size_t)n * sizeof(double));
    im = (double *)xmalloc(4 * (size_t)n * sizeof(double));
    for (j = 0; j < n; ++j) {
        flutter_complex tr[4];
        TV(&t, j, 0) = speeds[j];
        for (i = 0; i < 4; ++i) {
            TV(&t, j, 1 + 2 * i) = roots[4 * j + i].re;
            TV(&t, j, 2 + 2 * i) = roots[4 * j + i].im;
            tr[i] = roots[4 * j + i];
        }
        if (sec.dim) TV(&t, j, 9) = speeds[j] * sec.vref;
        if (j > 0) {
            flutter_complex prev[4];
            for (i = 0; i < 4; ++i) { prev[i].re = re[4 * (j - 1) + i]; prev[i].im = im[4 * (j - 1) + i]; }
            track4(prev, tr);
        }
        for (i = 0; i < 4; ++i) { re[4 * j + i] = tr[i].re; im[4 * j + i] = tr[i].im; }
    }
    code = have ? EXIT_FLUTTER_OK : EXIT_NO_FLUTTER;
    if (c->set[O_CSV]) write_csv(c, &t);
    if (c->set[O_SVG] || c->set[O_LOCUS])
        plot_modes(c, &sec, "p-method", o.p_aero ? "steady aerodynamics" : "quasi-steady aerodynamics (C = 1)", speeds, n, 4,
                   re, im, have ? &f : NULL, labels);
    if (c->set[O_JSON]) {
        jw w;
        jw_head(&w, c, "p-method (aerodynamics polynomial in p)");
        jw_ks(&w, "status", have ? (f.divergence ? "divergence" : "flutter") : "no flutter");
        jw_section(&w, &sec, 2);
        jw_options(&w, &o, M_P);
        if (have) jw_point(&w, "flutter", &sec, &f, "branch");
        else { jw_key(&w, "flutter"); jw_null(&w); }
        if (have_at) {
            jw_key(&w, "roots_at_speed");
            jw_open(&w, '{', 0);
            jw_kn(&w, "speed", c->num[O_SPEED] / sec.vref);
            jw_key(&w, "roots");
            jw_open(&w, '[', 0);
            for (i = 0; i < 4; ++i) {
                jw_open(&w, '{', 1);
                jw_kn(&w, "re", at[i].re);
                jw_kn(&w, "im", at[i].im);
                jw_close(&w, '}');
            }
            jw_close(&w, ']');
            jw_close(&w, '}');
        }
        jw_files(&w, c);
        jw_table(&w, &t);
        jw_end(&w, code);
    } else if (summary_on(c)) {
        printf("p-method, %s aerodynamics%s (roots s/w_alpha = p V)\n", o.p_aero ? "steady (lift 2 pi alpha only)" : "quasi-steady (C = 1)",
               o.compressibility ? ", Prandtl-Glauert" : "");
        print_section(&sec, 2);
        printf("sweep     V from %g to %g, %d intervals (the first instability is reported)\n", o.v_min, o.v_max, o.v_points);
        if (have) {
            char mt[96];
            snprintf(mt, sizeof mt, "branch %d, the %s-frequency pair", f.branch, f.branch ? "higher" : "lower");
            print_point(&sec, &f, mt);
        } else {
            printf("No flutter: every root stays stable for V in [%g, %g]\n", o.v_min, o.v_max);
        }
        if (have_at) {
            printf("Roots at V = %g (flutter_p, s/w_alpha, by frequency):\n", c->num[O_SPEED] / sec.vref);
            for (i = 0; i < 4; ++i) printf("  s%d = %+.8f %+.8f i\n", i + 1, at[i].re, at[i].im);
        }
        say_wrote(c, O_CSV, "p-method roots");
        say_wrote(c, O_SVG, "V-g and V-f diagrams");
        say_wrote(c, O_LOCUS, "root locus");
    }
    free(t.v);
    free(re);
    free(im);
    free(roots);
    free(speeds);
    return code;
}

static int run_sdof(const cli *c)
{
    section sec;
    flutter_options o;
    flutter_point f;
    int st, have, j, code;
    table t;
    resolve_section(c, &sec, 1, 1);
    build_options(c, &sec, &o);
    st = flutter_sdof(sec.s.a, sec.inertia, &o, &f);
    if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_sdof", st);
    have = st == FLUTTER_OK;
    memset(&t, 0, sizeof t);
    table_add_col(&t, "k");
    table_add_col(&t, "re_malpha");
    table_add_col(&t, "im_malpha");
    table_add_col(&t, "X");
    table_add_col(&t, "Omega");
    table_add_col(&t, "V");
    table_init(&t, o.k_points + 1);
    for (j = 0; j <= o.k_points; ++j) {
        double k = j == 0 ? o.k_max : j == o.k_points ? o.k_min
                 : exp(log(o.k_max) + (log(o.k_min) - log(o.k_max)) * (double)j / (double)o.k_points), X;
        flutter_complex co[4];
        st = flutter_coefficients(sec.s.a, k, &o, co);
        if (st != FLUTTER_OK) die_status("flutter_coefficients", st);
        X = 1.0 + co[3].re / sec.inertia;
        TV(&t, j, 0) = k;
        TV(&t, j, 1) = co[3].re;
        TV(&t, j, 2) = co[3].im;
        TV(&t, j, 3) = X;
        if (X > 0.0) {
            TV(&t, j, 4) = 1.0 / sqrt(X);
            TV(&t, j, 5) = 1.0 / sqrt(X) / k;
        }
    }
    code = have ? EXIT_FLUTTER_OK : EXIT_NO_FLUTTER;
    if (c->set[O_CSV]) write_csv(c, &t);
    if (c->set[O_JSON]) {
        jw w;
        jw_head(&w, c, "single degree of freedom, pitch only");
        jw_ks(&w, "status", have ? "flutter" : "no flutter");
        jw_section(&w, &sec, 1);
        jw_options(&w, &o, M_SDOF);
        if (have) jw_point(&w, "flutter", &sec, &f, "branch");
        else { jw_key(&w, "flutter"); jw_null(&w); }
        jw_files(&w, c);
        jw_table(&w, &t);
        jw_end(&w, code);
    } else if (summary_on(c)) {
        printf("Single degree of freedom (pitch only), %s Theodorsen C(k)\n", o.theodorsen ? "approximate" : "exact");
        print_section(&sec, 1);
        printf("sweep     k from %g down to %g, %d intervals: roots of Im m_alpha(k)\n", o.k_max, o.k_min, o.k_points);
        if (have) print_point(&sec, &f, "pitch, the only degree of freedom");
        else printf("No flutter: no root of Im m_alpha(k) with (w_alpha/w)^2 > 0 for k in [%g, %g]%s\n", o.k_min, o.k_max,
                    sec.s.a < -0.5 ? "" : " (pitch flutter needs a < -1/2)");
        say_wrote(c, O_CSV, "Im m_alpha scan");
    }
    free(t.v);
    return code;
}

static const char *category_name(int cat)
{
    switch (cat) {
    case FLUTTER_CATEGORY_NEUTRAL: return "I, neutral (harmonic)";
    case FLUTTER_CATEGORY_FLUTTER: return "II, flutter (one oscillation diverging)";
    case FLUTTER_CATEGORY_DIVERGENCE: return "III, divergence (aperiodic, two diverging)";
    case FLUTTER_CATEGORY_DIVERGENCE_HARMONIC: return "IV, divergence (one aperiodic, one harmonic)";
    default: return "unknown";
    }
}

static int run_steady(const cli *c)
{
    flutter_steady_section s;
    flutter_atmosphere air;
    flutter_complex p[4];
    double qD, qF, qmax;
    int st, cat = 0, j, i, code, have_air = 0;
    table t;
    const char *need_txt = "the steady section needs --m --S-alpha --Ip --Kh --Kalpha --S --e --b (and --CLa, default 2 pi)";
    static const char *const colnames[8] = { "re_p1", "im_p1", "re_p2", "im_p2", "re_p3", "im_p3", "re_p4", "im_p4" };
    need(c, O_M, need_txt);
    need(c, O_S_ALPHA, need_txt);
    need(c, O_IP, need_txt);
    need(c, O_KH, need_txt);
    need(c, O_KALPHA, need_txt);
    need(c, O_S, need_txt);
    need(c, O_E, need_txt);
    need(c, O_B, need_txt);
    s.m = c->num[O_M];
    s.S_alpha = c->num[O_S_ALPHA];
    s.I_p = c->num[O_IP];
    s.K_h = c->num[O_KH];
    s.K_alpha = c->num[O_KALPHA];
    s.S = c->num[O_S];
    s.e = c->num[O_E];
    s.b = c->num[O_B];
    s.CLa = opt_num(c, O_CLA, 2.0 * CLI_PI);
    if (!(s.m * s.I_p - s.S_alpha * s.S_alpha > 0.0))
        die(EXIT_USAGE, "%s = %s: S_alpha^2 must be below m I_p = %g (the mass matrix is not positive definite)",
            c->origin[O_S_ALPHA], c->text[O_S_ALPHA], s.m * s.I_p);
    if (c->set[O_ALTITUDE]) {
        st = flutter_isa(c->num[O_ALTITUDE], &air);
        if (st != FLUTTER_OK) die_status("flutter_isa", st);
        have_air = 1;
    }
    st = flutter_steady(&s, &qD, &qF);
    if (st != FLUTTER_OK) die_status("flutter_steady", st);
    if (c->set[O_Q]) {
        st = flutter_steady_roots(&s, c->num[O_Q], p, &cat);
        if (st != FLUTTER_OK) die_status("flutter_steady_roots", st);
    }
    qmax = 0.0;
    if (finite_d(qD) && qD > qmax) qmax = qD;
    if (finite_d(qF) && qF > qmax) qmax = qF;
    qmax = c->set[O_Q_MAX] ? c->num[O_Q_MAX] : qmax > 0.0 ? 1.5 * qmax : 10.0 * s.K_alpha / (s.S * s.b * s.CLa);
    memset(&t, 0, sizeof t);
    table_add_col(&t, "q");
    table_add_col(&t, "category");
    for (i = 0; i < 8; ++i) table_add_col(&t, colnames[i]);
    {
        int nq = (int)opt_num(c, O_Q_POINTS, 200.0);
        table_init(&t, nq + 1);
        for (j = 0; j <= nq; ++j) {
            double q = qmax * (double)j / (double)nq;
            flutter_complex r[4];
            int ct;
            st = flutter_steady_roots(&s, q, r, &ct);
            if (st != FLUTTER_OK) die_status("flutter_steady_roots", st);
            TV(&t, j, 0) = q;
            TV(&t, j, 1) = ct;
            for (i = 0; i < 4; ++i) {
                TV(&t, j, 2 + 2 * i) = r[i].re;
                TV(&t, j, 3 + 2 * i) = r[i].im;
            }
        }
    }
    code = (finite_d(qD) || finite_d(qF)) ? EXIT_FLUTTER_OK : EXIT_NO_FLUTTER;
    if (c->set[O_CSV]) write_csv(c, &t);
    if (c->set[O_JSON]) {
        jw w;
        jw_head(&w, c, "steady binary section");
        jw_ks(&w, "status", finite_d(qF) ? "flutter" : finite_d(qD) ? "divergence" : "no flutter");
        jw_key(&w, "section");
        jw_open(&w, '{', 1);
        jw_kn(&w, "m", s.m);
        jw_kn(&w, "S_alpha", s.S_alpha);
        jw_kn(&w, "Ip", s.I_p);
        jw_kn(&w, "Kh", s.K_h);
        jw_kn(&w, "Kalpha", s.K_alpha);
        jw_kn(&w, "S", s.S);
        jw_kn(&w, "e", s.e);
        jw_kn(&w, "b", s.b);
        jw_kn(&w, "CLa", s.CLa);
        jw_close(&w, '}');
        jw_kn(&w, "q_divergence", qD);
        jw_kn(&w, "q_flutter", qF);
        if (have_air) {
            jw_kn(&w, "altitude_m", c->num[O_ALTITUDE]);
            jw_kn(&w, "rho_kgm3", air.rho);
            jw_kn(&w, "U_divergence_ms", finite_d(qD) ? sqrt(2.0 * qD / air.rho) : CLI_NAN);
            jw_kn(&w, "U_flutter_ms", finite_d(qF) ? sqrt(2.0 * qF / air.rho) : CLI_NAN);
        }
        if (c->set[O_Q]) {
            jw_key(&w, "at_q");
            jw_open(&w, '{', 0);
            jw_kn(&w, "q", c->num[O_Q]);
            jw_ki(&w, "category", cat);
            jw_ks(&w, "category_name", category_name(cat));
            jw_key(&w, "roots");
            jw_open(&w, '[', 0);
            for (i = 0; i < 4; ++i) {
                jw_open(&w, '{', 1);
                jw_kn(&w, "re", p[i].re);
                jw_kn(&w, "im", p[i].im);
                jw_close(&w, '}');
            }
            jw_close(&w, ']');
            jw_close(&w, '}');
        }
        jw_files(&w, c);
        jw_table(&w, &t);
        jw_end(&w, code);
    } else if (summary_on(c)) {
        printf("Steady binary section (lift q S CLa alpha at the aerodynamic centre)\n");
        printf("section   m = %g, S_alpha = %g, I_p = %g, K_h = %g, K_alpha = %g, S = %g, e = %g, b = %g, CLa = %g\n", s.m,
               s.S_alpha, s.I_p, s.K_h, s.K_alpha, s.S, s.e, s.b, s.CLa);
        if (finite_d(qD)) printf("  %-9s = %-14.10g divergence dynamic pressure (a0 = 0)\n", "q_D", qD);
        else printf("  %-9s = %-14s no divergence (e <= 0: a0 > 0 for every q)\n", "q_D", "none");
        if (finite_d(qF)) printf("  %-9s = %-14.10g coalescence flutter dynamic pressure (a2^2 = 4 a4 a0, a2 > 0)\n", "q_F", qF);
        else printf("  %-9s = %-14s no coalescence flutter\n", "q_F", "none");
        if (finite_d(qD) || finite_d(qF))
            printf("  %-9s = %-14s the lower of the two comes first\n", "first",
                   finite_d(qF) && (!finite_d(qD) || qF < qD) ? "flutter" : "divergence");
        else
            printf("No flutter and no divergence for q > 0\n");
        if (have_air) {
            printf("air       altitude %g m, rho = %.5g kg/m^3\n", c->num[O_ALTITUDE], air.rho);
            if (finite_d(qD)) printf("  %-9s = %-14.6g divergence speed, m/s\n", "U_D", sqrt(2.0 * qD / air.rho));
            if (finite_d(qF)) printf("  %-9s = %-14.6g flutter speed, m/s\n", "U_F", sqrt(2.0 * qF / air.rho));
        }
        if (c->set[O_Q]) {
            printf("At q = %g: category %s\n", c->num[O_Q], category_name(cat));
            printf("  %-9s = %d\n", "category", cat);
            for (i = 0; i < 4; ++i) {
                /* parts below 1e-12 |p| are rounding noise: shown as 0 (the JSON keeps them) */
                double mag = hypot(p[i].re, p[i].im), r = fabs(p[i].re) < 1e-12 * mag ? 0.0 : p[i].re;
                double m = fabs(p[i].im) < 1e-12 * mag ? 0.0 : p[i].im;
                printf("  p%d = %+.8g %+.8g i\n", i + 1, r, m);
            }
        }
        say_wrote(c, O_CSV, "roots against q");
    }
    free(t.v);
    return code;
}

static void jw_match(jw *w, const flutter_match *m)
{
    jw_open(w, '{', 0);
    /* each row its own status: the library's code and text where a row
       failed for another reason than "no flutter" (e.g. supersonic) */
    jw_ks(w, "status", m->status == FLUTTER_OK ? "flutter" : m->status == FLUTTER_NO_FLUTTER ? "no flutter" : "failed");
    if (m->status != FLUTTER_OK && m->status != FLUTTER_NO_FLUTTER) {
        jw_kn(w, "status_code", (double)m->status);
        jw_ks(w, "error", flutter_strerror(m->status));
    }
    jw_kn(w, "altitude_m", m->altitude);
    if (m->status == FLUTTER_OK) {
        jw_kn(w, "tas_ms", m->speed);
        jw_kn(w, "eas_ms", m->eas);
        jw_kn(w, "mach", m->mach);
        jw_kn(w, "omega_rads", m->omega);
        jw_kn(w, "freq_hz", m->omega / (2.0 * CLI_PI));
        jw_kn(w, "k", m->k);
        jw_kn(w, "mu", m->mu);
        jw_kn(w, "q_Pa", m->q);
        jw_ki(w, "iterations", m->iterations);
        jw_kn(w, "speed", m->point.speed);
        jw_kn(w, "freq", m->point.freq);
        jw_ki(w, "branch", m->point.branch);
        jw_key(w, "atmosphere");
        jw_open(w, '{', 1);
        jw_kn(w, "T_K", m->air.T);
        jw_kn(w, "p_Pa", m->air.p);
        jw_kn(w, "rho_kgm3", m->air.rho);
        jw_kn(w, "c_ms", m->air.c);
        jw_close(w, '}');
    }
    jw_close(w, '}');
}

static void print_match(const flutter_match *m, int dof)
{
    printf("Flutter (match point):\n");
    printf("  %-9s = %-14.7g true airspeed U_F, m/s\n", "TAS", m->speed);
    printf("  %-9s = %-14.7g equivalent airspeed, m/s\n", "EAS", m->eas);
    printf("  %-9s = %-14.7g flutter Mach number U_F/c (converged)\n", "Mach", m->mach);
    printf("  %-9s = %-14.7g geometric altitude, m\n", "altitude", m->altitude);
    printf("  %-9s = %-14.7g flutter frequency, rad/s\n", "omega_F", m->omega);
    printf("  %-9s = %-14.7g flutter frequency, Hz\n", "f_F", m->omega / (2.0 * CLI_PI));
    printf("  %-9s = %-14.7g reduced frequency b omega_F/U_F\n", "k_F", m->k);
    printf("  %-9s = %-14.7g U_F/(b w_alpha)\n", "V_F", m->point.speed);
    printf("  %-9s = %-14.7g w_F/w_alpha\n", "w_F/w_a", m->point.freq);
    if (dof == 2) printf("  %-9s = %-14d the %s-frequency branch at k_max\n", "mode", m->point.branch, m->point.branch ? "higher" : "lower");
    printf("  %-9s = %-14.7g mass ratio at the altitude\n", "mu", m->mu);
    printf("  %-9s = %-14.7g dynamic pressure, Pa\n", "q", m->q);
    printf("  %-9s = %-14d Mach iterations\n", "iterations", m->iterations);
    printf("  air: T = %.2f K, p = %.1f Pa, rho = %.5g kg/m^3, c = %.2f m/s\n", m->air.T, m->air.p, m->air.rho, m->air.c);
}

static int run_match(const cli *c)
{
    section sec;
    flutter_options o;
    flutter_match one, *out = NULL;
    int dof = (int)opt_num(c, O_DOF, 2.0), st, n = 1, i, code, any = 0, mode = 0;
    table t;
    if (c->set[O_ALTITUDES] + c->set[O_TAS] + c->set[O_TARGET_MACH] + c->set[O_ALTITUDE] > 1) {
        static const int ids[4] = { O_ALTITUDE, O_ALTITUDES, O_TAS, O_TARGET_MACH };
        int a = -1, b = -1;
        for (i = 0; i < 4; ++i) if (c->set[ids[i]]) { if (a < 0) a = ids[i]; else if (b < 0) b = ids[i]; }
        die(EXIT_USAGE, "%s and %s: give one of --altitude, --altitudes, --tas, --target-mach", c->origin[a], c->origin[b]);
    }
    if (dof == 1 && (c->set[O_TAS] || c->set[O_TARGET_MACH]))
        die(EXIT_USAGE, "%s needs --dof 2 (the inverse altitude solvers are two-DOF)", c->origin[c->set[O_TAS] ? O_TAS : O_TARGET_MACH]);
    if (dof == 1 && c->set[O_SVG]) die(EXIT_USAGE, "%s: the V-g diagram needs --dof 2", c->origin[O_SVG]);
    resolve_section(c, &sec, 3, dof);
    build_options(c, &sec, &o);
    if (c->set[O_ALTITUDES]) {
        mode = 1;
        n = c->nlist;
        out = (flutter_match *)xmalloc((size_t)n * sizeof *out);
        if (dof == 2) {
            st = flutter_boundary(&sec.w, c->list, n, &o, out);
            if (st != FLUTTER_OK) die_status("flutter_boundary", st);
        } else {
            for (i = 0; i < n; ++i) {
                st = flutter_sdof_match_point(&sec.w, c->list[i], &o, &out[i]);
                if (st == FLUTTER_NO_FLUTTER) { out[i].status = st; out[i].altitude = c->list[i]; continue; }
                if (st != FLUTTER_OK) die_status("flutter_sdof_match_point", st);
            }
        }
    } else {
        out = &one;
        if (c->set[O_TAS]) {
            mode = 2;
            st = flutter_altitude_for_speed(&sec.w, c->num[O_TAS], &o, &one);
            if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_altitude_for_speed", st);
        } else if (c->set[O_TARGET_MACH]) {
            mode = 3;
            st = flutter_altitude_for_mach(&sec.w, c->num[O_TARGET_MACH], &o, &one);
            if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_altitude_for_mach", st);
        } else if (dof == 2) {
            st = flutter_match_point(&sec.w, sec.altitude, &o, &one);
            if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_match_point", st);
        } else {
            st = flutter_sdof_match_point(&sec.w, sec.altitude, &o, &one);
            if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER) die_status("flutter_sdof_match_point", st);
        }
        if (st == FLUTTER_NO_FLUTTER) {
            one.status = st;
            one.altitude = mode >= 2 ? CLI_NAN : sec.altitude;
        }
    }
    for (i = 0; i < n; ++i) if (out[i].status == FLUTTER_OK) any = 1;
    code = any ? EXIT_FLUTTER_OK : EXIT_NO_FLUTTER;
    /* a boundary row that failed (not "no flutter") makes the exit status a
       solver error, whatever the other rows found */
    for (i = 0; i < n && mode == 1; ++i)
        if (out[i].status != FLUTTER_OK && out[i].status != FLUTTER_NO_FLUTTER) code = EXIT_SOLVER;

    memset(&t, 0, sizeof t);
    table_add_col(&t, "altitude_m"); table_add_col(&t, "status"); table_add_col(&t, "TAS_ms"); table_add_col(&t, "EAS_ms");
    table_add_col(&t, "Mach"); table_add_col(&t, "omega_rads"); table_add_col(&t, "freq_Hz"); table_add_col(&t, "k");
    table_add_col(&t, "mu"); table_add_col(&t, "q_Pa"); table_add_col(&t, "iterations"); table_add_col(&t, "V");
    table_add_col(&t, "Omega"); table_add_col(&t, "rho_kgm3"); table_add_col(&t, "c_ms");
    table_init(&t, n);
    for (i = 0; i < n; ++i) {
        const flutter_match *m = &out[i];
        TV(&t, i, 0) = m->altitude;
        TV(&t, i, 1) = m->status;
        if (m->status != FLUTTER_OK) continue;
        TV(&t, i, 2) = m->speed; TV(&t, i, 3) = m->eas; TV(&t, i, 4) = m->mach; TV(&t, i, 5) = m->omega;
        TV(&t, i, 6) = m->omega / (2.0 * CLI_PI); TV(&t, i, 7) = m->k; TV(&t, i, 8) = m->mu; TV(&t, i, 9) = m->q;
        TV(&t, i, 10) = m->iterations; TV(&t, i, 11) = m->point.speed; TV(&t, i, 12) = m->point.freq;
        TV(&t, i, 13) = m->air.rho; TV(&t, i, 14) = m->air.c;
    }
    if (c->set[O_CSV]) write_csv(c, &t);
    if (c->set[O_SVG]) {
        /* the V-g diagram at the (first) altitude and the converged Mach number */
        const flutter_match *m = &out[0];
        double alt = mode == 1 ? c->list[0] : mode >= 2 ? (m->status == FLUTTER_OK ? m->altitude : 0.0) : sec.altitude;
        flutter_options om = o;
        flutter_vg_point *rows;
        int nrows;
        sec.altitude = alt;
        st = flutter_isa(alt, &sec.air);
        if (st != FLUTTER_OK) die_status("flutter_isa", st);
        st = flutter_wing_section(&sec.w, sec.air.rho, &sec.s);
        if (st != FLUTTER_OK) die_status("flutter_wing_section", st);
        if (m->status == FLUTTER_OK) om.mach = m->mach;
        if (om.compressibility == FLUTTER_PRANDTL_GLAUERT && !(om.mach < 1.0)) om.mach = 0.0;
        st = flutter_vg_table(&sec.s, &om, NULL, 0, &nrows);
        if (st != FLUTTER_OK) die_status("flutter_vg_table", st);
        rows = (flutter_vg_point *)xmalloc((size_t)nrows * sizeof *rows);
        st = flutter_vg_table(&sec.s, &om, rows, nrows, &nrows);
        if (st != FLUTTER_OK) die_status("flutter_vg_table", st);
        {
            flutter_point cr[64];
            int nc = 0;
            st = flutter_k_crossings(&sec.s, &om, cr, 64, &nc);
            if (st != FLUTTER_OK && st != FLUTTER_NO_FLUTTER && st != FLUTTER_ESIZE) die_status("flutter_k_crossings", st);
            if (nc > 64) nc = 64;
            plot_k(c, &sec, &om, rows, nrows, m->status == FLUTTER_OK ? &m->point : NULL, cr, nc, 1);
        }
        free(rows);
    }
    if (c->set[O_JSON]) {
        jw w;
        jw_head(&w, c, dof == 2 ? "match point (Mach-consistent K-method)" : "match point (pitch only)");
        jw_ks(&w, "status", any ? "flutter" : "no flutter");
        jw_section(&w, &sec, dof == 2 ? 2 : 1);
        jw_options(&w, &o, M_MATCH);
        jw_ki(&w, "dof", dof);
        if (mode == 2) jw_kn(&w, "target_tas_ms", c->num[O_TAS]);
        if (mode == 3) jw_kn(&w, "target_mach", c->num[O_TARGET_MACH]);
        if (mode == 1) {
            jw_key(&w, "boundary");
            jw_open(&w, '[', 0);
            for (i = 0; i < n; ++i) jw_match(&w, &out[i]);
            jw_close(&w, ']');
        } else {
            jw_key(&w, "match");
            jw_match(&w, &one);
        }
        jw_files(&w, c);
        jw_table(&w, &t);
        jw_end(&w, code);
    } else if (summary_on(c)) {
        printf("Match point: %s, %s Theodorsen C(k), compressibility %s, g = %g\n",
               dof == 2 ? "two-DOF K-method at the Mach number it flies" : "pitch only (sdof) at its own Mach number",
               o.theodorsen ? "approximate" : "exact", comp_name(&o), o.g);
        printf("wing      b = %g m, m = %g kg/m, I_p = %g kg m^2/m, a = %g, e = %g, omega_h = %g rad/s, omega_alpha = %g rad/s\n",
               sec.w.b, sec.w.m, sec.w.I_p, sec.w.a, sec.w.e, sec.w.omega_h, sec.w.omega_alpha);
        if (mode == 1) {
            printf("Flutter boundary (%d altitudes):\n", n);
            printf("  %10s %12s %12s %9s %12s %9s %9s %5s\n", "altitude_m", "TAS_m/s", "EAS_m/s", "Mach", "omega_rad/s",
                   "k_F", "mu", "iter");
            for (i = 0; i < n; ++i) {
                const flutter_match *m = &out[i];
                if (m->status == FLUTTER_OK)
                    printf("  %10g %12.6g %12.6g %9.5f %12.6g %9.6f %9.5g %5d\n", m->altitude, m->speed, m->eas, m->mach,
                           m->omega, m->k, m->mu, m->iterations);
                else if (m->status == FLUTTER_NO_FLUTTER)
                    printf("  %10g  no flutter in the range searched\n", m->altitude);
                else
                    printf("  %10g  failed: %s (status %d)\n", m->altitude, flutter_strerror(m->status), m->status);
            }
        } else if (one.status == FLUTTER_OK) {
            if (mode == 2) printf("Altitude where the match point's TAS is %g m/s (flutter_altitude_for_speed):\n", c->num[O_TAS]);
            if (mode == 3) printf("Altitude where the match point's Mach number is %g (flutter_altitude_for_mach):\n",
                                  c->num[O_TARGET_MACH]);
            print_match(&one, dof);
        } else if (mode >= 2) {
            printf("No flutter: no altitude in [-5000, 86000] m gives a match point with that %s\n", mode == 2 ? "TAS" : "Mach number");
        } else {
            printf("No flutter at %g m: no branch's g rises through g = %g for k in [%g, %g]\n", sec.altitude, o.g, o.k_min, o.k_max);
        }
        say_wrote(c, O_CSV, mode == 1 ? "flutter boundary" : "match point");
        say_wrote(c, O_SVG, "V-g and V-f diagrams at the match point");
    }
    free(t.v);
    if (out != &one) free(out);
    return code;
}

int main(int argc, char **argv)
{
    static cli c;
    int i;
    if (argc < 2) die(EXIT_USAGE, "missing METHOD (one of k, pk, p, sdof, steady, match); see flutter --help");
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        print_help(stdout);
        return 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("flutter %s (flutter.h %s)\n", FLUTTER_VERSION_STRING, FLUTTER_VERSION_STRING);
        return 0;
    }
    for (i = 0; i < 6; ++i)
        if (strcmp(argv[1], METHOD_NAMES[i]) == 0) {
            c.method = 1 << i;
            c.mname = METHOD_NAMES[i];
        }
    if (!c.method) {
        if (argv[1][0] == '-')
            die(EXIT_USAGE, "the first argument must be the METHOD (one of k, pk, p, sdof, steady, match), got '%s'; "
                            "see flutter --help", argv[1]);
        die(EXIT_USAGE, "unknown METHOD '%s' (one of k, pk, p, sdof, steady, match); see flutter --help", argv[1]);
    }
    parse_args(&c, argc, argv, 0);
    parse_args(&c, argc, argv, 1);
    check_outputs(&c);
    {
        int code;
        switch (c.method) {
        case M_K: code = run_k(&c); break;
        case M_PK: code = run_pk(&c); break;
        case M_P: code = run_p(&c); break;
        case M_SDOF: code = run_sdof(&c); break;
        case M_STEADY: code = run_steady(&c); break;
        default: code = run_match(&c); break;
        }
        /* the summary, --json or --csv - on a full disk or a closed pipe
           is an error, not a success with nothing written */
        if (fflush(stdout) != 0 || ferror(stdout)) {
            fprintf(stderr, "flutter: error writing standard output\n");
            return EXIT_USAGE;
        }
        return code;
    }
}
