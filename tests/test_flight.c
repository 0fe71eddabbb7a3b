/* Flight conditions: the atmosphere against the 1976 standard's printed table
   and an mpmath model, Prandtl-Glauert and the aerodynamics callback, the
   dimensional section and the Mach match point (tests/ref/match_ref.py). */

/* The unit in the last printed digit of a number written as text. */
static double flight_count(const char *tok)
{
    const char *p = tok, *e = strpbrk(tok, "eE");
    int after = 0, seen_point = 0, exp10 = e ? atoi(e + 1) : 0;
    for (; *p && p != e; ++p) {
        if (*p == '.') seen_point = 1;
        else if (seen_point && *p >= '0' && *p <= '9') ++after;
    }
    return pow(10.0, (double)(exp10 - after));
}

static void test_isa_printed(void)
{
    FILE *f = fopen("tests/data/isa1976.txt", "r");
    char line[512];
    int rows = 0;
    if (!f) { CHECK(!"tests/data/isa1976.txt missing"); return; }
    while (fgets(line, sizeof line, f)) {
        char tok[5][64];
        flutter_atmosphere at;
        double h, want[4], got[4];
        int c;
        if (line[0] == '#' || sscanf(line, "%63s %63s %63s %63s %63s", tok[0], tok[1], tok[2], tok[3], tok[4]) != 5)
            continue;
        h = atof(tok[0]);
        CHECK_STATUS(flutter_isa(h, &at), FLUTTER_OK);
        got[0] = at.T; got[1] = at.p; got[2] = at.rho; got[3] = at.c;
        for (c = 0; c < 4; ++c) {
            char what[256];
            double count;
            want[c] = strtod(tok[c + 1], NULL);
            if (want[c] != want[c]) continue;            /* not printed (nan) */
            count = flight_count(tok[c + 1]);
            /* The table's own rounding is off by up to 1.3 counts in places
               (tests/data/isa1976.txt), and docs/theory.md's R = 287.05287 puts the
               upper-layer densities up to 2 counts from the printed ones. */
            snprintf(what, sizeof what, "ISA %s m column %d: got %.9g printed %s (%.2f counts)", tok[0], c + 1,
                     got[c], tok[c + 1], fabs(got[c] - want[c]) / count);
            test_report(fabs(got[c] - want[c]) <= 2.1 * count, __FILE__, __LINE__, what);
        }
        ++rows;
    }
    fclose(f);
    CHECK(rows >= 12);
}

static void test_isa_model(void)
{
    double tab[200 * 5];
    int n = test_read_table("tests/data/isa_model.txt", 5, tab, 200), i;
    flutter_atmosphere at;
    CHECK(n >= 50);
    for (i = 0; i < n; ++i) {
        CHECK_STATUS(flutter_isa(tab[5 * i], &at), FLUTTER_OK);
        CHECK_REL(at.T, tab[5 * i + 1], 1e-12);
        CHECK_REL(at.p, tab[5 * i + 2], 1e-11);
        CHECK_REL(at.rho, tab[5 * i + 3], 1e-11);
        CHECK_REL(at.c, tab[5 * i + 4], 1e-12);
    }
    CHECK_STATUS(flutter_isa(-5000.1, &at), FLUTTER_EINVAL);
    CHECK_STATUS(flutter_isa(86000.1, &at), FLUTTER_EINVAL);
    CHECK_STATUS(flutter_isa((double)NAN, &at), FLUTTER_EINVAL);
    CHECK_STATUS(flutter_isa(HUGE_VAL, &at), FLUTTER_EINVAL);
    CHECK_STATUS(flutter_isa(0.0, NULL), FLUTTER_EINVAL);
}

/* The text's C(k) approximation written out here from docs/theory.md, as a user
   callback: the K-method through the callback must land on the mpmath
   reference for the approximate C(k) (tests/data/kmethod.txt). */
static int flight_approx_cb(void *user, double k, double mach, flutter_complex c[4])
{
    double a = *(const double *)user, den_r = 0.01365 - k * k, den_i = 0.3455 * k;
    double num_r = 0.01365 - 0.5 * k * k, num_i = 0.2808 * k, d = den_r * den_r + den_i * den_i;
    double Cr = (num_r * den_r + num_i * den_i) / d, Ci = (num_i * den_r - num_r * den_i) / d;
    (void)mach;
    /* l_h = 1 - 2iC/k; l_a = -a - i/k - 2C/k^2 - 2i(1/2-a)C/k; m_h = -a + 2i(1/2+a)C/k;
       m_a = 1/8 + a^2 - i(1/2-a)/k + 2(1/2+a)C/k^2 + 2i(1/4-a^2)C/k */
    c[0].re = 1.0 + 2.0 * Ci / k;                         c[0].im = -2.0 * Cr / k;
    c[1].re = -a - 2.0 * Cr / (k * k) + 2.0 * (0.5 - a) * Ci / k;
    c[1].im = -1.0 / k - 2.0 * Ci / (k * k) - 2.0 * (0.5 - a) * Cr / k;
    c[2].re = -a - 2.0 * (0.5 + a) * Ci / k;              c[2].im = 2.0 * (0.5 + a) * Cr / k;
    c[3].re = 0.125 + a * a + 2.0 * (0.5 + a) * Cr / (k * k) - 2.0 * (0.25 - a * a) * Ci / k;
    c[3].im = -(0.5 - a) / k + 2.0 * (0.5 + a) * Ci / (k * k) + 2.0 * (0.25 - a * a) * Cr / k;
    return 0;
}

static int flight_fail_cb(void *user, double k, double mach, flutter_complex c[4])
{
    (void)user; (void)mach; (void)c;
    return k < 0.5 ? 1 : flight_approx_cb(user, k, mach, c);
}

static int flight_nan_cb(void *user, double k, double mach, flutter_complex c[4])
{
    int st = flight_approx_cb(user, k, mach, c);
    if (k < 0.3) c[2].im = (double)NAN;
    return st;
}

static void test_callback(void)
{
    const flutter_section ex = { -0.2, -0.1, 20.0, 0.24, 0.4 };
    double a = -0.2;
    flutter_options o;
    flutter_point f;
    flutter_mode m[2];
    memset(&o, 0, sizeof o);
    o.aero = flight_approx_cb;
    o.aero_user = &a;
    CHECK_STATUS(flutter_k_method(&ex, &o, &f), FLUTTER_OK);
    CHECK_REL(f.speed, 2.1702124235634904859, 1e-10);
    CHECK_REL(f.freq, 0.64433160815783310730, 1e-10);
    CHECK_STATUS(flutter_pk_method(&ex, &o, &f), FLUTTER_OK);
    CHECK_REL(f.speed, 2.1702124235634904859, 1e-9);
    CHECK_STATUS(flutter_pk(&ex, 1.0, &o, m), FLUTTER_OK);
    o.aero = flight_fail_cb;
    CHECK_STATUS(flutter_k_method(&ex, &o, &f), FLUTTER_ECALLBACK);
    CHECK_STATUS(flutter_pk(&ex, 1.0, &o, m), FLUTTER_ECALLBACK);
    CHECK_STATUS(flutter_sdof(-0.8, 3000.0, &o, &f), FLUTTER_ECALLBACK);
    o.aero = flight_nan_cb;
    CHECK_STATUS(flutter_k_method(&ex, &o, &f), FLUTTER_ECALLBACK);
    CHECK_STATUS(flutter_pk_method(&ex, &o, &f), FLUTTER_ECALLBACK);
    CHECK(strstr(flutter_strerror(FLUTTER_ECALLBACK), "callback") != NULL);
}

static void test_mach_options(void)
{
    const flutter_section ex = { -0.2, -0.1, 20.0, 0.24, 0.4 };
    flutter_options o;
    flutter_point f0, f1;
    memset(&o, 0, sizeof o);
    o.mach = -0.1;
    CHECK_STATUS(flutter_k_method(&ex, &o, &f0), FLUTTER_EINVAL);
    o.mach = (double)NAN;
    CHECK_STATUS(flutter_k_method(&ex, &o, &f0), FLUTTER_EINVAL);
    o.mach = 1.0; o.compressibility = FLUTTER_PRANDTL_GLAUERT;
    CHECK_STATUS(flutter_k_method(&ex, &o, &f0), FLUTTER_EINVAL);
    o.mach = 1.5; o.compressibility = FLUTTER_INCOMPRESSIBLE;   /* Mach unused: accepted */
    CHECK_STATUS(flutter_k_method(&ex, &o, &f0), FLUTTER_OK);
    o.compressibility = 2; o.mach = 0.0;
    CHECK_STATUS(flutter_k_method(&ex, &o, &f0), FLUTTER_EINVAL);
    /* M = 0 with Prandtl-Glauert is incompressible, exactly. */
    memset(&o, 0, sizeof o);
    CHECK_STATUS(flutter_k_method(&ex, &o, &f0), FLUTTER_OK);
    o.compressibility = FLUTTER_PRANDTL_GLAUERT;
    CHECK_STATUS(flutter_k_method(&ex, &o, &f1), FLUTTER_OK);
    CHECK(f0.speed == f1.speed);
}

static void test_flight(void)
{
    test_isa_printed();
    test_isa_model();
    test_callback();
    test_mach_options();
}
