/* Tabulated aerodynamics through the callback: the four coefficients l_h,
   l_alpha, m_h, m_alpha given at a few reduced frequencies (here computed once
   from Theodorsen, as wind-tunnel or CFD data would be given), interpolated
   linearly in k, drive the K-method and the p-k method in place of the
   built-in C(k). The flutter speed from the table is compared with the exact one. */
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"
#include <stdio.h>

#define NK 13

typedef struct coeff_table {
    double k[NK];
    flutter_complex c[NK][4];
} coeff_table;

/* flutter_aero_fn: linear interpolation in k; outside the table is a failure
   (the solver then returns FLUTTER_ECALLBACK rather than extrapolating). */
static int table_aero(void *user, double k, double mach, flutter_complex c[4])
{
    const coeff_table *t = (const coeff_table *)user;
    int i = 0, j;
    double u;
    (void)mach;   /* one Mach number in this table */
    if (k < t->k[0] || k > t->k[NK - 1]) return 1;
    while (i < NK - 2 && k > t->k[i + 1]) ++i;
    u = (k - t->k[i]) / (t->k[i + 1] - t->k[i]);
    for (j = 0; j < 4; ++j) {
        c[j].re = (1.0 - u) * t->c[i][j].re + u * t->c[i + 1][j].re;
        c[j].im = (1.0 - u) * t->c[i][j].im + u * t->c[i + 1][j].im;
    }
    return 0;
}

int main(void)
{
    const flutter_section s = { -0.2, -0.1, 20.0, 0.24, 0.4 };
    static const double ks[NK] = { 0.1, 0.15, 0.2, 0.24, 0.27, 0.29, 0.31, 0.34, 0.4, 0.5, 0.7, 1.0, 1.5 };
    coeff_table t;
    flutter_options o = FLUTTER_OPTIONS_INIT;
    flutter_point exact, kt, pkt;
    int i;
    for (i = 0; i < NK; ++i) {
        t.k[i] = ks[i];
        if (flutter_coefficients(s.a, ks[i], NULL, t.c[i]) != FLUTTER_OK) return 1;
    }
    if (flutter_k_method(&s, NULL, &exact) != FLUTTER_OK) return 1;
    o.aero = table_aero;
    o.aero_user = &t;
    o.k_min = 0.1;   /* the table's range */
    o.v_min = 1.2;   /* p-k: k = Omega/V stays inside the table from V = 1.2 */
    o.v_max = 5.0;
    if ((i = flutter_k_method(&s, &o, &kt)) != FLUTTER_OK || (i = flutter_pk_method(&s, &o, &pkt)) != FLUTTER_OK) {
        printf("%s\n", flutter_strerror(i));
        return 1;
    }
    printf("                        V_F          w_F/w_a      k_F\n");
    printf("exact C(k)              %.6f     %.6f     %.6f\n", exact.speed, exact.freq, exact.k);
    printf("table, K-method         %.6f     %.6f     %.6f\n", kt.speed, kt.freq, kt.k);
    printf("table, p-k method       %.6f     %.6f     %.6f\n", pkt.speed, pkt.freq, pkt.k);
    printf("table error in V_F: %.2e (linear interpolation between %d points)\n",
           (kt.speed - exact.speed) / exact.speed, NK);
    return 0;
}
