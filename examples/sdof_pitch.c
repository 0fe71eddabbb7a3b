/* One-degree-of-freedom pitch flutter: mu r^2 (1 - (w_a/w)^2) + m_alpha(k) = 0.
   The pitch damping Im m_alpha changes sign only when the elastic axis is
   ahead of the quarter chord (a < -1/2), at small k, so V_F is large, and it
   falls as the axis moves forward and as the inertia mu r^2 grows. */
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"
#include <stdio.h>

int main(void)
{
    const double a[] = { -0.4, -0.5, -0.6, -0.7, -0.8, -0.9, -1.0 };
    const double inertia[] = { 1000.0, 3000.0, 10000.0 };
    flutter_options o = FLUTTER_OPTIONS_INIT;
    int i, j, m, st;
    for (m = 0; m < 2; ++m) {
        o.theodorsen = m == 0 ? FLUTTER_THEODORSEN_EXACT : FLUTTER_THEODORSEN_APPROX;
        printf("%s C(k); k searched in [0.001, 1]\n", m == 0 ? "Exact" : "Approximate");
        printf("   a    mu r^2 |    k_F      Omega_F     V_F = U/(b w_a)\n");
        for (i = 0; i < (int)(sizeof a / sizeof a[0]); ++i)
            for (j = 0; j < 3; ++j) {
                flutter_point f;
                st = flutter_sdof(a[i], inertia[j], &o, &f);
                printf(" %5.2f %7.0f  | ", a[i], inertia[j]);
                if (st == FLUTTER_OK)
                    printf("%8.5f   %8.5f   %10.4f\n", f.k, f.freq, f.speed);
                else if (st == FLUTTER_NO_FLUTTER)
                    /* no sign change of Im m_alpha, or one where (w_a/w)^2 <= 0 */
                    printf("no flutter\n");
                else
                    printf("%s\n", flutter_strerror(st));
            }
        printf("\n");
    }
    return 0;
}
