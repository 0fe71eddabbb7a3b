/* The p-k engine's inner pieces and its rare path, against
   tests/data/pk_engine.txt (tests/ref/pk_engine_ref.py, mpmath):
   - the section's p-k roots at fixed (V, k) and the derivatives the engine
     iterates and predicts with (dp/dk, dp/dV, d2p/dk2), computed by the
     library in closed form from C' and C'' and by the reference by numerical
     differentiation of the root;
   - flutter_pk_method on sections whose sweep, in 0.8.1, does not confirm
     the K-method's onset on its first arrival there and goes on over the
     crossing list and the landmarks (the path the test populations rarely
     take): the answer is still the K-method's lowest onset in the range;
     one whose K-method solve fails while its crossing list does not; and
     one whose first instability is divergence after a mode has gone
     aperiodic (the sweep ends at V_D). */

typedef struct pe_row {
    int approx;
    double mach, a, e, mu, r2, sigma, V, k, g, p[2], dk[2], dV[2], dkk[2];
} pe_row;

typedef struct pe_flutter {
    char name[32];
    int approx;
    double mach, a, e, mu, r2, sigma, g, v_max, k_max, VF, WF, kF;
    int v_points, k_points, divergence;   /* divergence: a divergence row (VF = V_D, default options) */
} pe_flutter;

static void pe_options(int approx, double g, double mach, flutter_options *o)
{
    flutter_options z = FLUTTER_OPTIONS_INIT;
    *o = z;
    o->theodorsen = approx ? FLUTTER_THEODORSEN_APPROX : FLUTTER_THEODORSEN_EXACT;
    o->g = g;
    if (mach > 0.0) {
        o->compressibility = FLUTTER_PRANDTL_GLAUERT;
        o->mach = mach;
    }
}

static int pe_read(pe_row *rows, int max, int *nrows, pe_flutter *fl, int fmax, int *nfl)
{
    FILE *f = ps_open("tests/data/pk_engine.txt");
    char line[2048];
    *nrows = *nfl = 0;
    if (!f) return 0;
    while (fgets(line, sizeof line, f)) {
        char *w[40];
        int nw;
        if (line[0] == '#') continue;
        nw = ps_words(line, w, 40);
        if (nw == 19 && strcmp(w[0], "root") == 0 && *nrows < max) {
            pe_row *r = &rows[(*nrows)++];
            r->approx = strcmp(w[1], "approx") == 0;
            r->mach = ps_num(w[2]);
            r->a = ps_num(w[3]); r->e = ps_num(w[4]); r->mu = ps_num(w[5]); r->r2 = ps_num(w[6]);
            r->sigma = ps_num(w[7]); r->V = ps_num(w[8]); r->k = ps_num(w[9]); r->g = ps_num(w[10]);
            r->p[0] = ps_num(w[11]); r->p[1] = ps_num(w[12]);
            r->dk[0] = ps_num(w[13]); r->dk[1] = ps_num(w[14]);
            r->dV[0] = ps_num(w[15]); r->dV[1] = ps_num(w[16]);
            r->dkk[0] = ps_num(w[17]); r->dkk[1] = ps_num(w[18]);
        } else if (nw == 18 && strcmp(w[0], "flutter") == 0 && *nfl < fmax) {
            pe_flutter *x = &fl[(*nfl)++];
            snprintf(x->name, sizeof x->name, "%s", w[1]);
            x->approx = strcmp(w[2], "approx") == 0;
            x->mach = ps_num(w[3]);
            x->a = ps_num(w[4]); x->e = ps_num(w[5]); x->mu = ps_num(w[6]); x->r2 = ps_num(w[7]);
            x->sigma = ps_num(w[8]); x->g = ps_num(w[9]); x->v_max = ps_num(w[10]);
            x->v_points = (int)ps_num(w[11]);
            x->k_max = ps_num(w[12]);
            x->k_points = (int)ps_num(w[13]);
            x->VF = ps_num(w[15]); x->WF = ps_num(w[16]); x->kF = ps_num(w[17]);
            x->divergence = 0;
        } else if (nw == 9 && strcmp(w[0], "divergence") == 0 && *nfl < fmax) {
            pe_flutter *x = &fl[(*nfl)++];
            snprintf(x->name, sizeof x->name, "%s", w[1]);
            x->approx = strcmp(w[2], "approx") == 0;
            x->mach = x->g = 0.0;
            x->a = ps_num(w[3]); x->e = ps_num(w[4]); x->mu = ps_num(w[5]); x->r2 = ps_num(w[6]);
            x->sigma = ps_num(w[7]);
            x->v_max = 10.0; x->v_points = 200; x->k_max = 1.0; x->k_points = 200;
            x->VF = ps_num(w[8]); x->WF = x->kF = 0.0;
            x->divergence = 1;
        }
    }
    fclose(f);
    return 1;
}

/* |got - want| <= tol (|want| + scale) for both parts of a complex value */
static int pe_close(flutter_complex got, double want_re, double want_im, double scale, double tol)
{
    return fabs(got.re - want_re) <= tol * (fabs(want_re) + scale)
        && fabs(got.im - want_im) <= tol * (fabs(want_im) + scale);
}

static void test_pk_engine_roots(const pe_row *rows, int n)
{
    int j, checked = 0;
    for (j = 0; j < n; ++j) {
        const pe_row *r = &rows[j];
        flutter_section s;
        flutter_options o;
        flt_sec c;
        flt_opts ro;
        flutter_complex z[2], d[3];
        double aux[FLTI_PKAUX], scale;
        int i, best = 0, st;
        char buf[3072];
        s.a = r->a; s.e = r->e; s.mu = r->mu; s.r2 = r->r2; s.sigma = r->sigma;
        pe_options(r->approx, r->g, r->mach, &o);
        if (!CHECK(flt_section_setup(&s, &o, &c, &ro) == FLUTTER_OK)) continue;
        if (!CHECK(flt_sec_pkroots(&c, r->V, r->k, z, aux) == FLUTTER_OK)) continue;
        for (i = 1; i < 2; ++i)
            if (hypot(z[i].re - r->p[0], z[i].im - r->p[1]) < hypot(z[best].re - r->p[0], z[best].im - r->p[1]))
                best = i;
        scale = hypot(r->p[0], r->p[1]);
        snprintf(buf, sizeof buf, "p-k root at V %g k %g g %g (%s, M %g): %.15g%+.15gi, want %.15g%+.15gi", r->V,
                 r->k, r->g, r->approx ? "approx" : "exact", r->mach, z[best].re, z[best].im, r->p[0], r->p[1]);
        test_report(pe_close(z[best], r->p[0], r->p[1], scale, 1e-12), __FILE__, __LINE__, buf);
        st = flt_sec_pkdroots(&c, aux, best, d);
        if (!CHECK(st == FLUTTER_OK)) continue;
        /* each derivative against the size of its own row (its value and
           the root over k, V or k^2); tolerances 1e-9, 1e-9, 1e-8 */
        {
            static const char *const what[3] = { "dp/dk", "dp/dV", "d2p/dk2" };
            const double *want[3] = { r->dk, r->dV, r->dkk };
            double size[3], tol[3] = { 1e-9, 1e-9, 1e-8 };
            int q;
            size[0] = 1e-3 * scale / r->k;
            size[1] = 1e-3 * scale / r->V;
            size[2] = 1e-3 * scale / (r->k * r->k);
            for (q = 0; q < 3; ++q) {
                snprintf(buf, sizeof buf, "%s at V %g k %g: %.12g%+.12gi, want %.12g%+.12gi", what[q], r->V, r->k,
                         d[q].re, d[q].im, want[q][0], want[q][1]);
                test_report(pe_close(d[q], want[q][0], want[q][1], size[q], tol[q]), __FILE__, __LINE__, buf);
            }
        }
        ++checked;
    }
    CHECK(checked >= 14);
}

static void test_pk_engine_fallback(const pe_flutter *fl, int n)
{
    int j;
    for (j = 0; j < n; ++j) {
        const pe_flutter *x = &fl[j];
        flutter_section s;
        flutter_options o;
        flutter_point p;
        int st;
        char buf[3072];
        s.a = x->a; s.e = x->e; s.mu = x->mu; s.r2 = x->r2; s.sigma = x->sigma;
        pe_options(x->approx, x->g, x->mach, &o);
        o.v_max = x->v_max;
        o.v_points = x->v_points;
        o.k_max = x->k_max;
        o.k_points = x->k_points;
        st = flutter_pk_method(&s, &o, &p);
        snprintf(buf, sizeof buf, "%s: flutter_pk_method status %d V %.15g divergence %d (want %.15g, Omega %.15g, k %.15g)",
                 x->name, st, st == FLUTTER_OK ? p.speed : 0.0, st == FLUTTER_OK ? p.divergence : -1, x->VF, x->WF,
                 x->kF);
        if (x->divergence)
            test_report(st == FLUTTER_OK && p.divergence && fabs(p.speed - x->VF) <= 1e-10 * x->VF, __FILE__,
                        __LINE__, buf);
        else
            test_report(st == FLUTTER_OK && !p.divergence && p.onset && fabs(p.speed - x->VF) <= 1e-10 * x->VF
                            && fabs(p.freq - x->WF) <= 1e-9 * x->WF && fabs(p.k - x->kF) <= 1e-9 * x->kF,
                        __FILE__, __LINE__, buf);
    }
    CHECK(n >= 7);
}

static void test_pkengine(void)
{
    static pe_row rows[32];
    static pe_flutter fl[16];
    int nrows, nfl;
    if (!CHECK(pe_read(rows, 32, &nrows, fl, 16, &nfl))) return;
    test_pk_engine_roots(rows, nrows);
    test_pk_engine_fallback(fl, nfl);
}
