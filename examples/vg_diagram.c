/* V-g and V-f diagram of the text's exercise (a = -1/5, e = -1/10, mu = 20,
   r^2 = 6/25, sigma = 2/5) by the K-method: both branches of the flutter
   determinant, k falling from 1 to 0.15, the rows a student plots to get the
   textbook's V-g figure. Flutter is where a branch's g crosses 0 upward. */
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"
#include <stdio.h>

#define ROWS 37

int main(void)
{
    flutter_section s = { -0.2, -0.1, 20.0, 0.24, 0.4 };
    flutter_options o = FLUTTER_OPTIONS_INIT;
    flutter_vg_point rows[ROWS];
    flutter_point f;
    int n, j, b, st;
    /* 36 log-spaced intervals: dense enough to see the g = 0 crossing, short
       enough to read; the solver itself sweeps 200 intervals to 0.001. */
    o.k_max = 1.0;
    o.k_min = 0.15;
    o.k_points = ROWS - 1;
    st = flutter_vg_table(&s, &o, rows, ROWS, &n);
    if (st != FLUTTER_OK) {
        printf("flutter_vg_table: %s\n", flutter_strerror(st));
        return 1;
    }
    printf("K-method V-g / V-f table, exact C(k); V = U/(b w_a), Omega = w/w_a\n");
    printf("    k    | branch 0 (plunge-like)      | branch 1 (pitch-like)\n");
    printf("         |    V      Omega      g      |    V      Omega      g\n");
    for (j = 0; j < n; ++j) {
        printf(" %7.4f ", rows[j].k);
        for (b = 0; b < 2; ++b) {
            /* a branch with Re X <= 0 has no real frequency at this k */
            if (rows[j].valid[b])
                printf("| %7.4f  %7.4f  %8.4f  ", rows[j].speed[b], rows[j].freq[b], rows[j].g[b]);
            else
                printf("|   (no real frequency)       ");
        }
        printf("\n");
    }
    /* The refined crossing (Brent on g(k) = 0), with the default sweep. */
    st = flutter_k_method(&s, NULL, &f);
    if (st != FLUTTER_OK) {
        printf("flutter_k_method: %s\n", flutter_strerror(st));
        return 1;
    }
    printf("\nFlutter (g = 0 on branch %d): V_F = %.6f, Omega_F = %.6f, k_F = %.6f\n", f.branch, f.speed, f.freq,
           f.k);
    printf("Text's answer with its approximate C(k): V_F = 2.170, Omega_F = 0.6443\n");
    return 0;
}
