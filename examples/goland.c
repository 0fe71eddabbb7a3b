/* The Goland wing: a cantilever wing by strip theory with Theodorsen's
   aerodynamics and assumed bending and torsion modes (the model is in
   examples/goland_model.h). Semi-span 6.096 m, chord 1.8288 m, elastic axis
   at 33 % chord, centre of mass at 43 %, 35.71 kg/m, 8.64 kg m^2/m about the
   elastic axis, EI = 9.77e6 N m^2, GJ = 0.987e6 N m^2, sea level.

   The flutter point as the number of assumed modes grows, by the K-method
   (V-g) and by the p-k method, against Goland's published 137.2 m/s and
   70.7 rad/s. Both methods solve the same equation at the flutter point
   (s = i omega, g = 0), so they must agree to the solver tolerance; the
   convergence with modes shows how much the one-bending, one-torsion model
   (the typical section, in effect) already captures. */
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"
#include "goland_model.h"
#include <stdio.h>

#define U_GOLAND 137.2   /* m/s, Goland 1945 */
#define W_GOLAND 70.7    /* rad/s */
#define NCASE 6

static double pct(double got, double want) { return 100.0 * (got - want) / want; }

int main(void)
{
    static const int cases[NCASE][2] = { { 1, 1 }, { 2, 1 }, { 2, 2 }, { 3, 3 }, { 4, 4 }, { 5, 5 } };
    flutter_atmosphere air;
    flutter_modal_point kf[NCASE], pf[NCASE];
    flutter_options o = FLUTTER_OPTIONS_INIT;
    int c, i, st;

    if (flutter_isa(0.0, &air) != FLUTTER_OK) return 1;
    /* K-method: the default k range 0.001..1 holds k_F ~ 0.47. p-k: the
       default sweep U = V b w_1, V = 0.05..10, is 2..440 m/s for this wing
       (b w_1 ~ 44 m/s), past the flutter speed. */
    printf("Goland wing, strip theory, exact C(k), rho = %.4f kg/m^3 (ISA sea level)\n\n", air.rho);

    printf("Wind-off natural frequencies, rad/s (coupled by S_alpha through M)\n");
    printf(" (Nb,Nt)      1         2         3         4         5         6\n");
    for (c = 0; c < NCASE; ++c) {
        goland_model g;     /* M, K and the span integrals; m below points into it */
        flutter_modal m;
        double w[GOLAND_MAXN];
        if (goland_init(&g, cases[c][0], cases[c][1], air.rho) != 0) return 1;
        m = goland_system(&g);
        if ((st = goland_windoff(&g, w)) != FLUTTER_OK) {
            printf("wind-off frequencies: %s\n", flutter_strerror(st));
            return 1;
        }
        printf(" (%d,%d) ", cases[c][0], cases[c][1]);
        for (i = 0; i < g.n && i < 6; ++i) printf(" %9.3f", w[i]);
        printf("\n");
        if ((st = flutter_modal_k_method(&m, &o, &kf[c])) != FLUTTER_OK) {
            printf("flutter_modal_k_method (%d,%d): %s\n", cases[c][0], cases[c][1], flutter_strerror(st));
            return 1;
        }
        if ((st = flutter_modal_pk_method(&m, &o, &pf[c])) != FLUTTER_OK) {
            printf("flutter_modal_pk_method (%d,%d): %s\n", cases[c][0], cases[c][1], flutter_strerror(st));
            return 1;
        }
    }
    printf(" (uncoupled cantilever: bending 49.490, torsion 87.092 rad/s)\n\n");

    printf("Flutter onset (lowest speed); mode = wind-off frequency order, followed by continuity\n");
    printf(" (Nb,Nt) method  mode   U_F m/s   w_F rad/s    k_F       dU %%    dw %%   (vs Goland 137.2, 70.7)\n");
    for (c = 0; c < NCASE; ++c) {
        const flutter_modal_point *p[2];
        static const char *name[2] = { "K  ", "p-k" };
        p[0] = &kf[c];
        p[1] = &pf[c];
        for (i = 0; i < 2; ++i)
            printf(" (%d,%d)   %s    %2d   %9.4f  %9.4f  %9.6f  %+6.2f  %+6.2f\n", cases[c][0], cases[c][1],
                   name[i], p[i]->mode, p[i]->speed, p[i]->omega, p[i]->k, pct(p[i]->speed, U_GOLAND),
                   pct(p[i]->omega, W_GOLAND));
    }
    /* Goland solved the same strip-theory problem his own way and gave 4
       digits; the assumed-mode model converges to within about 1 % of him. */
    {
        double du = 0.0, dw = 0.0;
        for (c = 0; c < NCASE; ++c) {
            du = fmax(du, fabs(pf[c].speed / kf[c].speed - 1.0));
            dw = fmax(dw, fabs(pf[c].omega / kf[c].omega - 1.0));
        }
        printf("\nK-method vs p-k, largest relative difference: U %.1e, w %.1e\n", du, dw);
    }
    return 0;
}
