/* The text's exercise: a = -1/5, e = -1/10, mu = 20, r^2 = 6/25, sigma = 2/5.
   Flutter speed and frequency by the K-method with both C(k) models. */
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"
#include <stdio.h>

int main(void)
{
    flutter_section s = { -0.2, -0.1, 20.0, 0.24, 0.4 };
    flutter_options o = FLUTTER_OPTIONS_INIT;
    flutter_point f;
    int model, st;
    const char *name[2] = { "exact C(k)      ", "approximate C(k)" };
    printf("Typical section: a = -1/5, e = -1/10, mu = 20, r^2 = 6/25, sigma = 2/5\n");
    printf("K-method, g = 0                V_F/(b w_a)   w_F/w_a     k_F\n");
    for (model = 0; model < 2; ++model) {
        o.theodorsen = model == 0 ? FLUTTER_THEODORSEN_EXACT : FLUTTER_THEODORSEN_APPROX;
        st = flutter_k_method(&s, &o, &f);
        if (st != FLUTTER_OK) {
            printf("%s  %s\n", name[model], flutter_strerror(st));
            return 1;
        }
        printf("%s              %.6f      %.6f    %.6f\n", name[model], f.speed, f.freq, f.k);
    }
    printf("The text's answer (approximate C(k)): V_F = 2.170 b w_a, w_F = 0.6443 w_a\n");
    return 0;
}
