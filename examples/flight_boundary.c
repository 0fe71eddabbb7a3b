/* The flutter boundary of a dimensional wing section (the text's steps 1, 2,
   7, 8 and 9): at each altitude, the K-method flown at its own Mach number
   (Prandtl-Glauert), then the altitude at which a given airspeed flutters.
   The section has the text's exercise proportions on a 2 m chord. */
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"
#include <stdio.h>

int main(void)
{
    /* b, m, I_p, a, e, omega_h, omega_alpha (SI, per unit span) */
    const flutter_wing w = { 1.0, 77.0, 18.48, -0.2, -0.1, 23.6, 59.0 };
    static const double alt[7] = { 0.0, 2000.0, 4000.0, 6000.0, 8000.0, 10000.0, 12000.0 };
    flutter_match m[7], inv;
    flutter_options o = FLUTTER_OPTIONS_INIT;
    int i, st;
    o.compressibility = FLUTTER_PRANDTL_GLAUERT;
    st = flutter_boundary(&w, alt, 7, &o, m);
    if (st != FLUTTER_OK) {
        printf("flutter_boundary: %s\n", flutter_strerror(st));
        return 1;
    }
    printf("altitude m   TAS m/s   EAS m/s   Mach     w_F rad/s   k_F      mu     Mach iterations\n");
    for (i = 0; i < 7; ++i) {
        if (m[i].status != FLUTTER_OK) {
            printf("%8.0f     no flutter in the k range\n", alt[i]);
            continue;
        }
        printf("%8.0f   %8.2f  %8.2f   %.4f   %8.3f   %.4f  %6.2f   %d\n", m[i].altitude, m[i].speed, m[i].eas,
               m[i].mach, m[i].omega, m[i].k, m[i].mu, m[i].iterations);
    }
    /* A designer's question: up to which altitude is 150 m/s TAS flutter-free? */
    st = flutter_altitude_for_speed(&w, 150.0, &o, &inv);
    if (st == FLUTTER_OK)
        printf("\nAt 150 m/s TAS the section flutters at %.1f m and below (Mach %.4f there).\n", inv.altitude,
               inv.mach);
    else
        printf("\n150 m/s: %s\n", flutter_strerror(st));
    return 0;
}
