/* The p-method with aerodynamics polynomial in p (the text's exercise):
   the four roots s/w_a against speed for steady aerodynamics (lift 2 pi
   alpha only) and quasi-steady (C = 1), then the flutter speed of each and
   the divergence speed V_D = sqrt(mu r^2/(1 + 2a)), the same for both. */
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"
#include <math.h>
#include <stdio.h>

int main(void)
{
    flutter_section s = { -0.2, -0.1, 20.0, 0.24, 0.4 };
    flutter_options o = FLUTTER_OPTIONS_INIT;
    const char *name[2] = { "quasi-steady (C = 1)", "steady" };
    double VD = sqrt(s.mu * s.r2 / (1.0 + 2.0 * s.a));
    int model, j, i, st;
    for (model = 1; model >= 0; --model) {
        flutter_point f;
        flutter_complex r[4];
        o.p_aero = model == 1 ? FLUTTER_P_STEADY : FLUTTER_P_QUASI_STEADY;
        printf("%s: roots s/w_a = Re + i Im, sorted by Im\n", name[model]);
        for (j = 1; j <= 12; ++j) {
            double V = 0.25 * j;
            if ((st = flutter_p(&s, V, &o, r)) != FLUTTER_OK) {
                printf("flutter_p: %s\n", flutter_strerror(st));
                return 1;
            }
            printf(" V = %4.2f ", V);
            /* tiny parts (1e-17 and below) are rounding: print them as 0 */
            for (i = 0; i < 4; ++i)
                printf(" %8.4f%+8.4fi", fabs(r[i].re) < 1e-12 ? 0.0 : r[i].re, fabs(r[i].im) < 1e-12 ? 0.0 : r[i].im);
            printf("\n");
        }
        st = flutter_p_method(&s, &o, &f);
        if (st == FLUTTER_OK && !f.divergence)
            printf(" flutter: V_F = %.4f, Omega_F = %.4f\n", f.speed, f.freq);
        else
            printf(" flutter_p_method: %s\n", st == FLUTTER_OK ? "divergence first" : flutter_strerror(st));
        /* flutter_p_method stops at the first instability, which here is
           flutter; at V_D one root of the quartic is 0. */
        flutter_p(&s, VD, &o, r);
        for (j = 0, i = 1; i < 4; ++i)
            if (hypot(r[i].re, r[i].im) < hypot(r[j].re, r[j].im)) j = i;
        printf(" divergence: V_D = sqrt(mu r^2/(1 + 2a)) = %.4f, smallest |s| there %.1e\n\n", VD,
               hypot(r[j].re, r[j].im));
    }
    printf("Published (steady): V_F = 1.8425, Omega_F = 0.5568; V_D = 2.828\n");
    return 0;
}
