/* Theodorsen's function against the mpmath reference (tests/ref/theodorsen_ref.py),
   the aerodynamic coefficients against their definitions in docs/theory.md. */

#define THEO_MAX_ROWS 8000

static void test_theodorsen_table(const char *path, flutter_complex (*fn)(double), double tol)
{
    static double tab[THEO_MAX_ROWS * 3];
    int n = test_read_table(path, 3, tab, THEO_MAX_ROWS), i, bad = 0;
    double worst = 0.0, worst_k = 0.0;
    char what[256];
    if (n < 0) return;
    for (i = 0; i < n; ++i) {
        double k = tab[3 * i], re = tab[3 * i + 1], im = tab[3 * i + 2];
        flutter_complex c = fn(k);
        double err = hypot(c.re - re, c.im - im) / hypot(re, im);
        if (!(err <= tol)) ++bad;
        if (!(err <= worst)) { worst = err; worst_k = k; }
    }
    snprintf(what, sizeof what, "%s: %d points, worst relative error %.3g at k = %.17g (tol %.0e)",
             path, n, worst, worst_k, tol);
    test_report(n > 100 || strstr(path, "approx") != NULL, __FILE__, __LINE__, "reference table is not empty");
    test_report(bad == 0, __FILE__, __LINE__, what);
    if (T.verbose) printf("     %s\n", what);
}

static void test_theodorsen(void)
{
    flutter_complex c;
    test_theodorsen_table("tests/data/theodorsen.txt", flutter_theodorsen, 1e-13);
    test_theodorsen_table("tests/data/theodorsen_approx.txt", flutter_theodorsen_approx, 1e-14);

    /* Limits and bad input, as documented. */
    c = flutter_theodorsen(0.0);
    CHECK(c.re == 1.0 && c.im == 0.0);
    c = flutter_theodorsen(HUGE_VAL);
    CHECK(c.re == 0.5 && c.im == 0.0);
    c = flutter_theodorsen(-1e-3);
    CHECK(isnan(c.re) && isnan(c.im));
    c = flutter_theodorsen((double)NAN);
    CHECK(isnan(c.re) && isnan(c.im));
    c = flutter_theodorsen_approx(0.0);
    CHECK(c.re == 1.0 && c.im == 0.0);
    c = flutter_theodorsen_approx(-2.0);
    CHECK(isnan(c.re) && isnan(c.im));

    /* Coefficients: definitions of docs/theory.md at one k, with C from the reference
       table's value C(0.1) = 0.83192410496527613... - 0.17230222873419501... i. */
    {
        flutter_complex co[4];
        double k = 0.1, a = -0.2, Cr = 0.83192410496527613, Ci = -0.17230222873419501;
        /* l_h = 1 - 2iC/k */
        double lh_r = 1.0 + 2.0 * Ci / k, lh_i = -2.0 * Cr / k;
        /* l_alpha = -a - i/k - 2C/k^2 - 2i(1/2 - a)C/k */
        double la_r = -a - 2.0 * Cr / (k * k) + 2.0 * (0.5 - a) * Ci / k;
        double la_i = -1.0 / k - 2.0 * Ci / (k * k) - 2.0 * (0.5 - a) * Cr / k;
        /* m_h = -a + 2i(1/2 + a)C/k */
        double mh_r = -a - 2.0 * (0.5 + a) * Ci / k, mh_i = 2.0 * (0.5 + a) * Cr / k;
        /* m_alpha = 1/8 + a^2 - i(1/2 - a)/k + 2(1/2 + a)C/k^2 + 2i(1/4 - a^2)C/k */
        double ma_r = 0.125 + a * a + 2.0 * (0.5 + a) * Cr / (k * k) - 2.0 * (0.25 - a * a) * Ci / k;
        double ma_i = -(0.5 - a) / k + 2.0 * (0.5 + a) * Ci / (k * k) + 2.0 * (0.25 - a * a) * Cr / k;
        CHECK_STATUS(flutter_coefficients(a, k, NULL, co), FLUTTER_OK);
        CHECK_REL(co[0].re, lh_r, 1e-14); CHECK_REL(co[0].im, lh_i, 1e-14);
        CHECK_REL(co[1].re, la_r, 1e-14); CHECK_REL(co[1].im, la_i, 1e-14);
        CHECK_REL(co[2].re, mh_r, 1e-14); CHECK_REL(co[2].im, mh_i, 1e-14);
        CHECK_REL(co[3].re, ma_r, 1e-14); CHECK_REL(co[3].im, ma_i, 1e-14);
        CHECK_STATUS(flutter_coefficients(a, 0.0, NULL, co), FLUTTER_EINVAL);
        CHECK_STATUS(flutter_coefficients(a, -1.0, NULL, co), FLUTTER_EINVAL);
        CHECK_STATUS(flutter_coefficients((double)NAN, 0.1, NULL, co), FLUTTER_EINVAL);
        CHECK_STATUS(flutter_coefficients(a, 0.1, NULL, NULL), FLUTTER_EINVAL);
    }
}
