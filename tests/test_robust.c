/* No wrong answer (issue 17): the hard cases of tests/data/robust.txt
   (tests/ref/robust_ref.py, mpmath, 30 digits), each against the reference:

   pkjump   a p-k mode whose fixed point merges with another and vanishes
            near V = 9.55, the iteration then finding an aperiodic root that
            is already unstable. The first instability is the static
            divergence V_D = sqrt(mu r2 / (1 + 2a)) = 1.41142 (the real
            static stiffness: structural damping (1 + i g) K is a model of
            harmonic motion and has no part at zero frequency); the K-method
            has no crossing at all. flutter_pk_method must say divergence at
            V_D, never a point whose root is not neutral.
   pktable  flutter_pk_table with 200 and 11 uniform speeds on sections
            where the old table put both modes on one root: every row equal
            to the reference's modes (followed by continuity on a fine speed
            grid) and to flutter_pk up to mode order.
   hump     a hump whose onset and offset lie 2.6 % apart in k, inside one
            interval of the default grid: both found.
   humppop  36 sections with hump modes tuned to 1e-2 ... 1e-7 of the peak
            (94 of the 216 pairs inside one default grid interval): every
            crossing, with its branch and onset flag, by the section and by
            the section written in modal form; the p-k method's first
            instability (divergence or the lowest onset).
   coalpop  24 sections whose roots come within 0.2 to 0.8 % of each other:
            every crossing with the branch label continuity gives.
   pkhump   26 sections without divergence (1 + 2a <= 0) whose first
            instability is a hump whose onset and offset lie inside one cell
            of the p-k method's default speed grid (0.018 to 0.89 of a cell
            apart): the p-k method must report the onset, and so must the
            modal p-k method on the section in modal form, its speed grid
            set to the same speeds. */

#define TR_MAXROW 256

typedef struct tr_cross {
    int branch, onset;
    double V, Om, k;
} tr_cross;

typedef struct tr_case {
    char name[16];
    int model;                 /* FLUTTER_THEODORSEN_* */
    flutter_section s;
    double gs;
    int n;
    tr_cross x[12];
} tr_case;

static FILE *tr_open(void)
{
    FILE *f = fopen("tests/data/robust.txt", "r");
    if (!f) CHECK(!"tests/data/robust.txt can be opened (run from the repository root)");
    return f;
}

static int tr_model(const char *c) { return strcmp(c, "approx") == 0 ? FLUTTER_THEODORSEN_APPROX : FLUTTER_THEODORSEN_EXACT; }

/* The crossings of a K solve against a case: count, then each in speed order. */
static void tr_check_k(const char *what0, int st, int count, const flutter_point *pts, const tr_case *c, double rel)
{
    char what[256];
    int i;
    snprintf(what, sizeof what, "%s %s: status %d, %d crossings; reference %d", what0, c->name, st, count, c->n);
    test_report((c->n ? st == FLUTTER_OK : st == FLUTTER_NO_FLUTTER) && count == c->n, __FILE__, __LINE__, what);
    for (i = 0; i < count && i < c->n; ++i) {
        const tr_cross *r = &c->x[i];
        snprintf(what, sizeof what,
                 "%s %s crossing %d: branch %d onset %d V %.17g Omega %.17g k %.17g; reference %d %d %.17g %.17g %.17g",
                 what0, c->name, i, pts[i].branch, pts[i].onset, pts[i].speed, pts[i].freq, pts[i].k, r->branch,
                 r->onset, r->V, r->Om, r->k);
        test_report(pts[i].branch == r->branch && pts[i].onset == r->onset && !pts[i].divergence
                        && fabs(pts[i].speed - r->V) <= rel * r->V && fabs(pts[i].freq - r->Om) <= rel * r->Om
                        && fabs(pts[i].k - r->k) <= rel * r->k,
                    __FILE__, __LINE__, what);
    }
}

static void tr_check_modal_k(const tr_case *c, double rel)
{
    static tm_sec_model sm;
    flutter_modal_point mp[12];
    flutter_point pts[12];
    flutter_options o;
    int st, count = 0, i;
    memset(&o, 0, sizeof o);
    o.theodorsen = c->model;
    o.g = c->gs;   /* on both modes, as the section's (1 + i g) K */
    /* b = 1 m, rho = 1, w_alpha = 1 rad/s: U = V, omega = Omega */
    tm_sec_build(&sm, &c->s, c->model, 1.0, 1.0, 1.0);
    st = flutter_modal_k_crossings(&sm.sys, &o, mp, 12, &count);
    for (i = 0; i < count && i < 12; ++i) {
        pts[i].speed = mp[i].speed;
        pts[i].freq = mp[i].omega;
        pts[i].k = mp[i].k;
        pts[i].branch = mp[i].mode;
        pts[i].onset = mp[i].onset;
        pts[i].divergence = mp[i].divergence;
    }
    tr_check_k("modal K", st, count, pts, c, rel);
}

/* The p-k method's first instability against the K crossings of a case:
   the static divergence where it comes first, else the lowest onset. */
static void tr_check_pk_first(const tr_case *c)
{
    flutter_options o;
    flutter_point p;
    double vd = 1.0 + 2.0 * c->s.a > 0.0 ? sqrt(c->s.mu * c->s.r2 / (1.0 + 2.0 * c->s.a)) : HUGE_VAL, vf = HUGE_VAL;
    int st, i;
    char what[256];
    for (i = 0; i < c->n; ++i)
        if (c->x[i].onset && c->x[i].V < vf) vf = c->x[i].V;
    memset(&o, 0, sizeof o);
    o.theodorsen = c->model;
    o.g = c->gs;
    st = flutter_pk_method(&c->s, &o, &p);
    if (vd < vf && vd <= 10.0) {
        snprintf(what, sizeof what, "p-k %.15s: status %d divergence %d V %.17g, V_D %.17g (before the onset %.17g)",
                 c->name, st, st == FLUTTER_OK ? p.divergence : -1, st == FLUTTER_OK ? p.speed : 0.0, vd, vf);
        test_report(st == FLUTTER_OK && p.divergence == 1 && fabs(p.speed - vd) <= 1e-12 * vd, __FILE__, __LINE__,
                    what);
    } else if (vf <= 10.0) {
        static tm_sec_model sm;
        flutter_modal_point mp;
        flutter_options om;
        snprintf(what, sizeof what, "p-k %.15s: status %d V %.17g divergence %d, K-method lowest onset %.17g", c->name, st,
                 st == FLUTTER_OK ? p.speed : 0.0, st == FLUTTER_OK ? p.divergence : -1, vf);
        test_report(st == FLUTTER_OK && !p.divergence && fabs(p.speed - vf) <= 1e-9 * vf, __FILE__, __LINE__, what);
        tm_sec_build(&sm, &c->s, c->model, 1.0, 1.0, 1.0);
        om = o;
        om.v_min = 0.05 / tm_omega1(&c->s);
        om.v_max = 10.0 / tm_omega1(&c->s);
        st = flutter_modal_pk_method(&sm.sys, &om, &mp);
        snprintf(what, sizeof what, "modal p-k %.15s: status %d U %.17g, K-method lowest onset %.17g", c->name, st,
                 st == FLUTTER_OK ? mp.speed : 0.0, vf);
        test_report(st == FLUTTER_OK && !mp.divergence && fabs(mp.speed - vf) <= 1e-9 * vf, __FILE__, __LINE__, what);
    }
}

/* Reads the crossing rows of one kind (hump, humppop, coalpop) into cases. */
static int tr_read_cases(const char *kind, tr_case *cases, int max)
{
    FILE *f = tr_open();
    char line[1024], k[16], name[16], cm[16];
    int nc = 0;
    if (!f) return 0;
    while (fgets(line, sizeof line, f)) {
        tr_case *c;
        tr_cross x;
        int n = 0, i = 0, got = 0;
        double a = 0, e = 0, mu = 0, r2 = 0, sg = 0, gs = 0, kp, gp, sep;
        int pb, d, uns, iv;
        if (line[0] == '#' || sscanf(line, "%15s %15s", k, name) != 2 || strcmp(k, kind) != 0) continue;
        if (strcmp(kind, "hump") == 0) {
            got = sscanf(line, "%*s %15s %15s %lf %d %d %lf %lf %lf %d", name, cm, &gs, &x.branch, &x.onset, &x.V, &x.Om,
                         &x.k, &iv);
            if (got != 9) { CHECK(!"robust.txt: a hump row parses"); continue; }
            a = 0.142480810633012; e = 0.579051135613019; mu = 10.06701717497027;
            r2 = 0.45305125557413883; sg = 0.8247439719506319;
            n = 2;
        } else if (strcmp(kind, "humppop") == 0) {
            got = sscanf(line, "%*s %15s %15s %lf %lf %lf %lf %lf %d %lf %lf %d %lf %d %d %d %d %d %lf %lf %lf %d", name,
                         cm, &a, &e, &mu, &r2, &sg, &pb, &kp, &gp, &d, &gs, &uns, &n, &i, &x.branch, &x.onset, &x.V,
                         &x.Om, &x.k, &iv);
            if (got != 21) { CHECK(!"robust.txt: a humppop row parses"); continue; }
        } else if (strcmp(kind, "pkhump") == 0) {
            got = sscanf(line, "%*s %15s %15s %lf %lf %lf %lf %lf %lf %d %d %d %d %lf %lf %lf %d", name, cm, &a, &e, &mu,
                         &r2, &sg, &gs, &n, &i, &x.branch, &x.onset, &x.V, &x.Om, &x.k, &iv);
            if (got != 16) { CHECK(!"robust.txt: a pkhump row parses"); continue; }
        } else {
            strcpy(cm, "exact");
            got = sscanf(line, "%*s %15s %lf %lf %lf %lf %lf %lf %d %d %d %d %d %lf %lf %lf %lf", name, &a, &e, &mu, &r2,
                         &sg, &sep, &uns, &n, &i, &x.branch, &x.onset, &x.V, &x.Om, &x.k, &sep);
            if (got != 16) { CHECK(!"robust.txt: a coalpop row parses"); continue; }
            gs = 0.0;
        }
        if (nc == 0 || strcmp(cases[nc - 1].name, name) != 0 || cases[nc - 1].gs != gs) {
            if (nc == max) break;
            c = &cases[nc++];
            strcpy(c->name, name);
            c->model = tr_model(cm);
            c->s.a = a; c->s.e = e; c->s.mu = mu; c->s.r2 = r2; c->s.sigma = sg;
            c->gs = gs;
            c->n = 0;
        }
        c = &cases[nc - 1];
        if (c->n < 12) c->x[c->n++] = x;
        (void)n; (void)i;
    }
    fclose(f);
    return nc;
}

static void tr_k_cases(const char *kind, int with_pk, int with_modal)
{
    static tr_case cases[TR_MAXROW];
    int nc = tr_read_cases(kind, cases, TR_MAXROW), i;
    char what[64];
    snprintf(what, sizeof what, "robust.txt has %s cases", kind);
    test_report(nc > 0, __FILE__, __LINE__, what);
    for (i = 0; i < nc; ++i) {
        flutter_options o;
        flutter_point pts[16];
        int count = 0, st;
        memset(&o, 0, sizeof o);
        o.theodorsen = cases[i].model;
        o.g = cases[i].gs;
        st = flutter_k_crossings(&cases[i].s, &o, pts, 16, &count);
        tr_check_k("K", st, count, pts, &cases[i], 1e-10);
        if (with_modal) tr_check_modal_k(&cases[i], 1e-9);
        if (with_pk) tr_check_pk_first(&cases[i]);
    }
}

/* pkjump: divergence first, at the reference V_D; no K crossing. */
static void tr_pkjump(void)
{
    const flutter_section s = { -0.43644777640966542, -0.55642394668345085, 2.5370872148681225,
                                0.099801044094324942, 0.93118606309984953 };
    FILE *f = tr_open();
    char line[512];
    double vd = 0.0;
    flutter_options o;
    flutter_point p, pts[4];
    int st, count = -1;
    if (!f) return;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "pkdiv pkjump ", 13) == 0) sscanf(line + 13, "%lf", &vd);
    fclose(f);
    CHECK(vd > 0.0);
    memset(&o, 0, sizeof o);
    o.g = 0.042405444332949876;
    st = flutter_pk_method(&s, &o, &p);
    CHECK_STATUS(st, FLUTTER_OK);
    if (st == FLUTTER_OK) {
        CHECK(p.divergence == 1 && p.onset == 1 && p.freq == 0.0);
        CHECK_REL(p.speed, vd, 1e-12);
    }
    CHECK_STATUS(flutter_divergence(&s, &o, &p), FLUTTER_OK);
    CHECK_REL(p.speed, vd, 1e-12);
    /* the reference finds no crossing of g = g_s for k in [0.001, 1] */
    CHECK_STATUS(flutter_k_crossings(&s, &o, pts, 4, &count), FLUTTER_NO_FLUTTER);
    CHECK(count == 0);
    /* every v_points gives the same answer (the old search settled on a jump
       that moved with it) */
    o.v_points = 1000;
    st = flutter_pk_method(&s, &o, &p);
    CHECK(st == FLUTTER_OK && p.divergence == 1 && fabs(p.speed - vd) <= 1e-12 * vd);
}

/* pktable: each row against the reference's modes and against flutter_pk. */
static void tr_pktable(void)
{
    static double V[200], ref[200][2][3];
    static int have[200][2];
    static flutter_mode modes[400];
    static const char *names[2] = { "pk2a", "pk2b" };
    static const flutter_section secs[2] = {
        { 0.29276799758077365, 0.7682117262049275, 6.6566348721269168, 0.26857029250255726, 0.57059431695064955 },
        { -0.24775232674539954, 0.18795659331454706, 2.3556448839906965, 0.85432522214199258, 1.1064362627536664 } };
    static const double gs[2] = { 0.023144608703699401, 0.030396457008611863 };
    int c;
    for (c = 0; c < 2; ++c) {
        FILE *f = tr_open();
        char line[512], what[256];
        flutter_options o;
        int n = 0, j, m, st, rows = 0, bad_ref = 0, bad_pk = 0;
        if (!f) return;
        memset(have, 0, sizeof have);
        while (fgets(line, sizeof line, f)) {
            char k[16], name[16], cm[16];
            double g, v, Om, Ga, kk;
            int nn, jj, mode, flag, rank, nrank, nfix;
            if (sscanf(line, "%15s %15s %15s %lf %d %d %lf %d %d %d %d %d %lf %lf %lf", k, name, cm, &g, &nn, &jj, &v,
                       &mode, &flag, &rank, &nrank, &nfix, &Om, &Ga, &kk) != 15)
                continue;
            if (strcmp(k, "pktable") != 0 || strcmp(name, names[c]) != 0 || flag) continue;
            n = nn;
            V[jj] = v;
            ref[jj][mode][0] = Om; ref[jj][mode][1] = Ga; ref[jj][mode][2] = kk;
            have[jj][mode] = 1;
            ++rows;
        }
        fclose(f);
        snprintf(what, sizeof what, "robust.txt %s: %d speeds, %d mode rows", names[c], n, rows);
        test_report(n >= 11 && rows == 2 * n, __FILE__, __LINE__, what);
        if (n < 2) continue;
        memset(&o, 0, sizeof o);
        o.g = gs[c];
        st = flutter_pk_table(&secs[c], &o, V, n, modes);
        snprintf(what, sizeof what, "%s: flutter_pk_table status %d", names[c], st);
        test_report(st == FLUTTER_OK, __FILE__, __LINE__, what);
        if (st != FLUTTER_OK) continue;
        for (j = 0; j < n; ++j) {
            flutter_mode q[2];
            for (m = 0; m < 2; ++m) {
                const flutter_mode *t = &modes[2 * j + m];
                if (!have[j][m]) continue;
                if (!(fabs(t->freq - ref[j][m][0]) <= 1e-9 * fabs(ref[j][m][0])
                      && fabs(t->decay - ref[j][m][1]) <= 1e-9 * (fabs(ref[j][m][1]) + fabs(ref[j][m][0]))
                      && fabs(t->k - ref[j][m][2]) <= 1e-9 * ref[j][m][2])) {
                    if (++bad_ref <= 3) {
                        snprintf(what, sizeof what,
                                 "%s V %.6g mode %d: table (%.10f, %.10f), reference (%.10f, %.10f)", names[c], V[j], m,
                                 t->freq, t->decay, ref[j][m][0], ref[j][m][1]);
                        test_report(0, __FILE__, __LINE__, what);
                    }
                }
            }
            /* flutter_pk at that speed, up to mode order */
            if (flutter_pk(&secs[c], V[j], &o, q) == FLUTTER_OK) {
                const flutter_mode *t = &modes[2 * j];
                double d0 = fabs(t[0].freq - q[0].freq) + fabs(t[0].decay - q[0].decay) + fabs(t[1].freq - q[1].freq)
                            + fabs(t[1].decay - q[1].decay);
                double d1 = fabs(t[0].freq - q[1].freq) + fabs(t[0].decay - q[1].decay) + fabs(t[1].freq - q[0].freq)
                            + fabs(t[1].decay - q[0].decay);
                if (!((d0 < d1 ? d0 : d1) <= 1e-9 * (q[0].freq + q[1].freq))) ++bad_pk;
            } else {
                ++bad_pk;
            }
        }
        snprintf(what, sizeof what, "%s: rows off the reference %d, rows unlike flutter_pk %d (of %d)", names[c], bad_ref,
                 bad_pk, n);
        test_report(bad_ref == 0 && bad_pk == 0, __FILE__, __LINE__, what);
        /* the collapse of issue 17 at V = 1.0 (2a) and 2.04 (2b): two distinct modes */
        for (j = 0; j < n; ++j)
            if (fabs(modes[2 * j].freq - modes[2 * j + 1].freq) + fabs(modes[2 * j].decay - modes[2 * j + 1].decay)
                <= 1e-6 * modes[2 * j].freq) {
                snprintf(what, sizeof what, "%s V %.6g: both modes on one root", names[c], V[j]);
                test_report(0, __FILE__, __LINE__, what);
            }
    }
}

static void tr_divergence(void);

static void test_robust(void)
{
    tr_divergence();
    tr_pkjump();
    tr_pktable();
    tr_k_cases("hump", 1, 1);
    tr_k_cases("humppop", 1, 1);
    tr_k_cases("coalpop", 1, 1);
    tr_k_cases("pkhump", 1, 1);
}

/* Static divergence against its closed form (docs/theory.md, section 11):
   V_D = sqrt(mu r2 beta / (1 + 2a)), beta = sqrt(1 - M^2) under
   Prandtl-Glauert, whatever C model and structural damping; none for
   1 + 2a <= 0. User aerodynamics (the library's own coefficients through
   the callback) are extrapolated to k = 0. The modal form of a section
   (b = 2 m, rho = 1.2, w_alpha = 30 rad/s) gives U_D = V_D b w_alpha, from
   the callback at k = 0 (tm_sec_Q has Q(0) in closed form) or from a table
   whose first k is 0; a table without k = 0 is ERANGE. */
static int tr_coef_cb(void *user, double k, double mach, flutter_complex c[4])
{
    const double *a = (const double *)user;
    flutter_options o;
    (void)mach;
    memset(&o, 0, sizeof o);
    return flutter_coefficients(*a, k, &o, c) != FLUTTER_OK;
}

static void tr_divergence(void)
{
    static const flutter_section secs[4] = { { -0.2, -0.1, 20.0, 0.24, 0.4 }, { 0.2, 0.4, 10.0, 0.15, 1.1 },
                                             { -0.4, -0.3, 50.0, 0.3, 0.0 }, { 0.0, 0.25, 10.0, 0.3, 0.5 } };
    static tm_sec_model sm;
    int i, model;
    char what[160];
    for (i = 0; i < 4; ++i)
        for (model = 0; model < 2; ++model) {
            const flutter_section *s = &secs[i];
            double vd = sqrt(s->mu * s->r2 / (1.0 + 2.0 * s->a));
            flutter_options o;
            flutter_point p;
            int st;
            memset(&o, 0, sizeof o);
            o.theodorsen = model;
            st = flutter_divergence(s, &o, &p);
            if (s->sigma == 0.0) {
                /* no plunge stiffness: the static determinant vanishes identically */
                snprintf(what, sizeof what, "divergence section %d, sigma = 0: status %d", i, st);
                test_report(st == FLUTTER_NO_FLUTTER, __FILE__, __LINE__, what);
                continue;
            }
            snprintf(what, sizeof what, "divergence section %d C %d: V_D", i, model);
            test_report(st == FLUTTER_OK && p.divergence == 1 && p.onset == 1 && p.freq == 0.0 && p.k == 0.0,
                        __FILE__, __LINE__, what);
            if (st == FLUTTER_OK) test_close(p.speed, vd, 1e-14, __FILE__, __LINE__, what);
            o.compressibility = FLUTTER_PRANDTL_GLAUERT;
            o.mach = 0.6;
            o.g = 0.05;
            st = flutter_divergence(s, &o, &p);
            snprintf(what, sizeof what, "divergence section %d C %d, M = 0.6, g = 0.05: V_D sqrt(beta)", i, model);
            test_report(st == FLUTTER_OK, __FILE__, __LINE__, what);
            if (st == FLUTTER_OK) test_close(p.speed, vd * sqrt(0.8), 1e-14, __FILE__, __LINE__, what);
            if (model == 0) {
                double a = s->a;
                memset(&o, 0, sizeof o);
                o.aero = tr_coef_cb;
                o.aero_user = &a;
                st = flutter_divergence(s, &o, &p);
                snprintf(what, sizeof what, "divergence section %d through the callback (k -> 0 extrapolated)", i);
                test_report(st == FLUTTER_OK, __FILE__, __LINE__, what);
                if (st == FLUTTER_OK) test_close(p.speed, vd, 1e-9, __FILE__, __LINE__, what);
            }
            if (model == 0) {
                static double tk[6];
                static flutter_complex tq[6 * 4];
                flutter_modal_point mp;
                int j;
                tm_sec_build(&sm, s, FLUTTER_THEODORSEN_EXACT, 2.0, 1.2, 30.0);
                st = flutter_modal_divergence(&sm.sys, NULL, &mp);
                snprintf(what, sizeof what, "modal divergence of section %d (callback at k = 0)", i);
                test_report(st == FLUTTER_OK && mp.divergence == 1 && mp.omega == 0.0, __FILE__, __LINE__, what);
                if (st == FLUTTER_OK) test_close(mp.speed, vd * 2.0 * 30.0, 1e-12, __FILE__, __LINE__, what);
                for (j = 0; j < 6; ++j) {
                    tk[j] = 0.2 * (double)j;
                    tm_sec_Q(&sm, tk[j], 0.0, &tq[4 * j]);
                }
                sm.sys.aero = NULL;
                sm.sys.table_count = 6;
                sm.sys.table_k = tk;
                sm.sys.table_Q = tq;
                sm.sys.table_interp = FLUTTER_INTERP_LINEAR;
                st = flutter_modal_divergence(&sm.sys, NULL, &mp);
                snprintf(what, sizeof what, "modal divergence of section %d (table from k = 0)", i);
                test_report(st == FLUTTER_OK, __FILE__, __LINE__, what);
                if (st == FLUTTER_OK) test_close(mp.speed, vd * 2.0 * 30.0, 1e-12, __FILE__, __LINE__, what);
                sm.sys.table_k = tk + 1;
                sm.sys.table_Q = tq + 4;
                sm.sys.table_count = 5;
                CHECK_STATUS(flutter_modal_divergence(&sm.sys, NULL, &mp), FLUTTER_ERANGE);
            }
        }
    {
        /* elastic axis ahead of the quarter chord: no divergence */
        const flutter_section s = { -0.6, -0.4, 20.0, 0.3, 0.5 };
        flutter_point p;
        CHECK_STATUS(flutter_divergence(&s, NULL, &p), FLUTTER_NO_FLUTTER);
        CHECK_STATUS(flutter_divergence(&s, NULL, NULL), FLUTTER_EINVAL);
        CHECK_STATUS(flutter_divergence(NULL, NULL, &p), FLUTTER_EINVAL);
    }
}
