/* flutter.h - v0.8.1 - aeroelastic flutter analysis in one C header.
   No allocation, no global state, no dependency beyond libm. C89 or later,
   C++98 or later (tested: C89, C99, C11 under gcc and clang, tcc; C++98,
   C++11, C++17 under g++ and clang++).

   A typical-section wing (plunge h, pitch alpha about an elastic axis) in an
   airstream: the speed and frequency at which it flutters, and how its modes
   damp and couple on the way. K-method (V-g), p-method, p-k method, one-DOF
   pitch flutter, the steady binary section, n modes in modal form, standard
   atmosphere and the Mach match point.

   ===========================================================================
   QUICK START
   ===========================================================================
   In exactly one C or C++ file:

       #define FLUTTER_IMPLEMENTATION
       #include "flutter.h"

   Everywhere else include "flutter.h" for the declarations only. Then:

       flutter_section s = { -0.2, -0.1, 20.0, 0.24, 0.4 };   (a, e, mu, r2, sigma)
       flutter_point f;
       if (flutter_k_method(&s, NULL, &f) == FLUTTER_OK)
           printf("V_F = %.6f b w_alpha, w_F = %.6f w_alpha, k_F = %.6f\n",
                  f.speed, f.freq, f.k);          (2.183915, 0.648984, 0.297165)

   Link with -lm.

   ===========================================================================
   CONFIGURATION MACROS
   ===========================================================================
   Set globally (before every #include of the header, e.g. with -D):
     FLUTTER_STATIC     every function gets internal linkage (static), for
                        one-file programs or to keep the symbols private; the
                        implementation must then be in every file that calls it.
     FLUTTER_DEF        the linkage of every public function; default extern,
                        or static under FLUTTER_STATIC.
     FLUTTER_MAX_MODES  largest n of a modal system (default 16). It sizes
                        flutter_modal_vg_point, so every file must agree. The
                        modal solvers keep at most two n x n complex matrices
                        sized by it on the stack at once (16 KB at 16), so
                        their stack grows as its square; the engines' small
                        per-root buffers grow with it linearly. Measured high-
                        water marks (bench/stack.c, gcc -O2, x86-64 and
                        AArch64 within 4 % of each other), at the default 16:
                        section K-method 3.7 KB, p-k 6.9 KB, other section
                        solvers under 4.8 KB; modal K 14.8 KB, modal p-k 19.5
                        KB; at FLUTTER_MAX_MODES 2: section K 3.5 KB, p-k 4.9
                        KB, modal K 3.8 KB, modal p-k 4.4 KB. n = 16 modal K and p-k each
                        run in a thread whose whole stack is 20 KB and 24 KB.
                        To lower it, set FLUTTER_MAX_MODES to the largest n
                        you solve (2 for the section alone; the flap section's
                        three roots fit whatever its value); the README has
                        the table of every function. Sizing a small RAM: the
                        stack a call needs is about 4 KB for the section
                        K-method and 7 KB for its p-k on Cortex-M (measured
                        by make targets), plus 32 n^2 bytes for the two n x n
                        matrices of a modal solve; a 16 KB Cortex-M0 runs the
                        section solvers with FLUTTER_MAX_MODES 2, the n = 16
                        modal solvers need 15 to 19 KB.
     FLUTTER_MAX_TABLE  most reduced frequencies in a tabulated Q(k) (default 64).
   Set only in the file that defines FLUTTER_IMPLEMENTATION:
     FLUTTER_SQRT, FLUTTER_EXP, FLUTTER_LOG, FLUTTER_FABS, FLUTTER_POW,
     FLUTTER_SIN, FLUTTER_COS
                        the math functions, each a function-like macro taking
                        and returning double; default the <math.h> ones.
                        With all seven and FLUTTER_ASSERT given, <math.h>
                        and <assert.h> are not included (see FREESTANDING).
     FLUTTER_ASSERT(c)  internal consistency checks; default assert() from
                        <assert.h>. Define it empty to compile them out. Bad
                        input never reaches an assert: it is FLUTTER_EINVAL.
     FLUTTER_AERO_HOOK(k)  a statement run at every aerodynamic evaluation
                        (one C(k) or callback call) at reduced frequency k;
                        default empty. Benchmarks and work-bound tests count
                        evaluations with it; the library keeps no counter.

   FREESTANDING (no libc: bare metal, wasm32)
     Define all seven math macros and FLUTTER_ASSERT in the implementation
     file; the header then includes only <float.h>. The link must supply
     the functions your macros name (e.g. sqrt exp log fabs pow sin cos, or
     your own), and memcpy and memset, which compilers emit for struct
     copies and zeroing loops (gcc may also merge sin and cos into sincos;
     -fno-builtin-sincos stops it). No other symbol is needed; the library
     allocates nothing and keeps no state. A build line:
       clang --target=wasm32 -O2 -ffreestanding -nostdlib -c app.c
     with app.c defining, before the include,
       #define FLUTTER_SQRT(x) __builtin_sqrt(x)   (and the other six)
       #define FLUTTER_ASSERT(c) ((void)0)

   ===========================================================================
   UNITS AND SIGN CONVENTIONS (the notation of docs/theory.md)
   ===========================================================================
   The typical section: plunge h (positive down) and pitch alpha (positive
   nose up) about the elastic axis P. Lengths are in semichords b.
     a      elastic axis, semichords aft of mid-chord (a = -1/2: quarter chord)
     e      centre of mass, semichords aft of mid-chord
     x      = e - a, centre of mass aft of the elastic axis
     mu     = m / (pi rho b^2), mass ratio
     r2     = I_P / (m b^2), squared radius of gyration about P; r2 > x^2
     sigma  = w_h / w_alpha, plunge-to-pitch frequency ratio
   Results of the section solvers are nondimensional:
     speed  V = U / (b w_alpha)        freq  Omega = w / w_alpha
     k      = b w / U = Omega / V      g     damping needed for harmonic motion,
                                              X = (w_alpha/w)^2 (1 + i g)
     decay  Gamma / w_alpha = V Re(p), p = s b / U; negative is stable
   Aerodynamic force L = pi rho b^3 w^2 [l_h h/b + l_alpha alpha] acts along h
   (down), the moment M_P = pi rho b^4 w^2 [m_h h/b + m_alpha alpha] nose up:
     l_h = 1 - 2iC/k                      m_h = -a + 2i(1/2 + a)C/k
     l_alpha = -a - i/k - 2C/k^2 - 2i(1/2 - a)C/k
     m_alpha = 1/8 + a^2 - i(1/2 - a)/k + 2(1/2 + a)C/k^2 + 2i(1/4 - a^2)C/k
   Every term with C is circulatory (Prandtl-Glauert scales those only).
   Dimensional results (match point, modal systems) are SI: m, kg, s, rad/s, Pa.

   Branches and modes. The K-method's branch 0 is the one lower in frequency at
   k_max (the low-speed end of its sweep), branch 1 the other; the p-k method's
   mode 0 is the one lower in frequency at v_min; both are then followed by
   continuity, so a label names a curve, not a frequency rank, and labels
   are not comparable across methods: the K-method's branch and the p-k
   method's mode of one flutter point may differ. A flutter
   onset is where the damping g (K-method) or decay (p-k) rises through the
   available damping as k falls or speed rises; the offset is the reverse
   (a "hump" mode has both).

   ===========================================================================
   OPTIONS (flutter_options; zeroed, FLUTTER_OPTIONS_INIT or NULL means every default)
   ===========================================================================
     theodorsen       FLUTTER_THEODORSEN_EXACT (0) or _APPROX (the text's rational C(k))
     g                available structural damping, finite (default 0)
     k_min, k_max     reduced frequencies searched, 1e-6 <= k_min < k_max <= 1e3
                      (default 0.001 and 1.0, the text's range)
     k_points         sweep intervals, log-spaced, 2 to 100000 (default 200)
     tol              relative tolerance of every refined root, 1e-15 to 1e-3
                      (default 1e-12)
     max_iter         cap on every iteration (Brent, p-k, Mach), 1 to 10000 (default 200)
     p_aero           p-method aerodynamics: FLUTTER_P_QUASI_STEADY (0: C = 1, with
                      apparent mass and damping), FLUTTER_P_STEADY (lift 2 pi alpha at
                      the quarter chord only) or FLUTTER_P_JONES (the text's rational
                      C(p), two aerodynamic lag states); the state-space models too
     v_min, v_max     speed range of the p and p-k sweeps, 1e-6 <= v_min < v_max <= 1e6
                      (default 0.05 and 10); in units of b w_alpha for the section,
                      of b w_1 (lowest wind-off natural frequency) for modal systems
     v_points         speed sweep intervals, uniform, 2 to 100000 (default 200)
     compressibility  FLUTTER_INCOMPRESSIBLE (0) or FLUTTER_PRANDTL_GLAUERT
     mach             Mach number >= 0, < 1 with Prandtl-Glauert (default 0)
     aero, aero_user  user aerodynamics: a flutter_aero_fn giving l_h, l_alpha,
                      m_h, m_alpha at (k, M); replaces Theodorsen (and the two
                      fields above) in the K, p-k and one-DOF solvers
   Any other value is FLUTTER_EINVAL. Every solver checks every field, and
   reads only those its method uses:
     K-method, V-g table, crossings, flutter_sdof, flutter_coefficients:
         theodorsen g k_min k_max k_points tol max_iter compressibility mach aero
     flutter_pk, flutter_pk_table:
         theodorsen g tol max_iter compressibility mach aero
     flutter_pk_method: the same and v_min v_max v_points
     flutter_divergence: theodorsen compressibility mach aero
     flutter_p, flutter_p_roots, flutter_p_method, and the state-space
     functions (structural damping has no place in a real polynomial, so g
     is not read): p_aero compressibility mach, and v_min v_max v_points tol
     max_iter for the method
     match point, boundary, altitude: as the K-method (or flutter_sdof);
         mach is the iteration's own
     modal K-method, V-g table, crossings: g k_min k_max k_points tol max_iter
     modal p-k: g tol max_iter, and v_min v_max v_points for the sweeps
         (the modal system carries its own Q(k) or callback, and its Mach)

   Prandtl-Glauert divides every circulatory term by beta = sqrt(1 - M^2). It
   is a subsonic correction of the lift slope, not compressible unsteady
   aerodynamics: the apparent-mass terms and the wake's lag (C(k)) keep their
   incompressible form, and nothing near M = 1 is trustworthy (transonic
   flutter needs other aerodynamics; pass them through the aero callback).

   ===========================================================================
   STATUS CODES
   ===========================================================================
   Every solver returns a status; results go through pointers and are written
   only on FLUTTER_OK (and where a function documents a partial result).
     FLUTTER_OK           0   success
     FLUTTER_NO_FLUTTER   1   no instability in the range searched
     FLUTTER_EINVAL      -1   bad input: a NULL pointer, a NaN or infinite field,
                              a value out of its documented range
     FLUTTER_ENOCONV     -2   an iteration reached its cap without converging, or
                              a p-k mode could not be followed (flutter_pk_method)
     FLUTTER_ESIZE       -3   a caller buffer is too small; *count holds the size needed
     FLUTTER_ECALLBACK   -4   a user callback failed or returned a non-finite value
     FLUTTER_ESUPERSONIC -5   the flutter Mach number reached 1 in a match point
     FLUTTER_ERANGE      -6   a reduced frequency outside a tabulated Q(k)
     FLUTTER_ESINGULAR   -8   a derivative does not exist there (a tangency of g with
                              the available damping, or the two roots meeting)
     FLUTTER_EUNSTABLE   -7   a flutter search found the system unstable already at
                              the low-speed end of its range (k_max, v_min): the
                              onset lies outside it, and "no flutter" would be false
   flutter_strerror(status) gives a one-line text for each.

     int flutter_default_options(flutter_options *o)
         Writes every option's default (the value a zero field stands for:
         k_min 0.001, k_max 1, k_points 200, tol 1e-12, max_iter 200, v_min
         0.05, v_max 10, v_points 200, the rest 0 or NULL), so a program can
         show or start from them without retyping them. EINVAL if o is NULL.

   ===========================================================================
   FUNCTIONS
   ===========================================================================
   Errors common to the section solvers (FLUTTER_EINVAL): a NULL pointer; a
   field NaN or infinite; mu <= 0; sigma < 0; r2 - x^2 <= 1e-10 r2 (mass matrix not
   positive definite); options out of range. With o->aero set, a failing
   callback is FLUTTER_ECALLBACK. Every sweep and iteration is capped, so a
   call does bounded work: the K-method evaluates C(k) at most k_points + 1
   times for the sweep (no grid point twice) and, per interval it tries and
   per branch, at most 2 (max_iter + 1) + 62 more (a refinement, or a hidden
   pair: an extremum search of at most 62 evaluations and two refinements);
   it tries at most 2 k_points intervals. Usually about k_points / 32 for
   the sweep and three per crossing: the exercise takes 10 evaluations. The
   README's "Guarantees" lists the bound of every solver; tests/workbound.c
   checks them.

   Aerodynamics
     flutter_complex flutter_theodorsen(double k)
         Exact C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n, from Bessel
         functions written here: power series below k = 6; from 6 to 20
         Chebyshev series (coefficients by mpmath, tools/gen_hankel_cheb.py)
         of Hankel's P_n, Q_n, the amplitudes of H_n = sqrt(2/(pi k))
         e^{-i chi_n} (P_n - i Q_n); Hankel's asymptotic expansion of P_n, Q_n
         beyond (the phase cancels from C). C(0) = 1,
         C(+inf) = 1/2; k < 0 or NaN gives NaN in both parts. Relative error
         below 1e-14 on [1e-6, 1e3] against mpmath (tests/data/theodorsen.txt).
     flutter_complex flutter_theodorsen_approx(double k)
         The text's (0.01365 + 0.2808 i k - k^2/2) / (0.01365 + 0.3455 i k - k^2);
         same conventions at 0, +inf, negative and NaN.
     int flutter_coefficients(double a, double k, const flutter_options *o, flutter_complex c[4])
         l_h, l_alpha, m_h, m_alpha at k > 0 through the same path the solvers
         use (model, Prandtl-Glauert, callback). EINVAL: c NULL, a or k not
         finite, k <= 0, bad options, or a coefficient beyond the double
         range (the 1/k^2 and a^2 terms: k below about 1e-150, |a| above
         about 1e150); ECALLBACK from the callback. c is work space on error.

   K-method (the flutter determinant, V-g)
     int flutter_k_method(const flutter_section *s, const flutter_options *o, flutter_point *out)
         Sweeps k from k_max down to k_min, solves the complex quadratic in X
         for both branches, follows them by continuity (prediction, not
         sorting), finds where g crosses o->g, and refines each crossing to
         o->tol in k. The lowest-speed onset. OK, NO_FLUTTER, EINVAL, ENOCONV,
         EUNSTABLE (a branch needs more than o->g already at k_max). The
         K-method cannot see static divergence (zero frequency): see
         flutter_divergence and flutter_pk_method.
         How (the one K engine every K-method uses): every 32nd point of the
         k_points grid (every 16th without derivatives), with Theodorsen's
         aerodynamics dX/dk as well (from
         dC/dk = i C^2 (1 + R^2 - R/k), R = H0/H1); branches predicted by a
         cubic Hermite in X through the last two points; an interval
         bisected, down to one grid step, where the prediction (and a cubic
         Hermite in Y itself, which a branch nearing divergence keeps nearly
         constant) misses by 0.3 of the distance to the other root, where
         the roots are within 5 %
         (near-coalescence: walked on the grid with polynomial prediction),
         where a root loses its real frequency, or where the Hermite
         interpolant of g has an extremum that comes back toward o->g. An
         extremum that may hide a pair of crossings inside an interval is
         located (golden section) and both crossings refined. A crossing is
         refined by Newton's method with dg/dk inside its bracket (Brent's
         method without derivatives, e.g. user aerodynamics), along the
         branch's Hermite reference, and kept only if g = o->g there; a sign
         change that is a branch swap bisects its interval. flutter_k_method
         (not the crossings call) refines no offset and no onset that cannot
         be the lowest (an onset whose bracket is not already faster than
         the best found is refined to 1e-8 first), leaves alone a branch
         whose speed stays above 1.12 times the best onset across an
         interval (by the Hermite interpolant of Re Y = 1/V^2) or above
         twice it at both ends, and doubles the stride (to 64 points) while
         every branch is so. Brent stops once an interpolation step of a
         superlinear run falls below the tolerance. Property tests check the crossings against the full
         table, a grid 8 times finer and mpmath references (hump modes tuned
         to 1e-7 of their peak, near-coalescence to 0.2 %).
     int flutter_k_crossings(const flutter_section *s, const flutter_options *o,
                             flutter_point *out, int capacity, int *count)
         Every crossing, onsets and offsets, sorted by speed. OK (count >= 1),
         NO_FLUTTER (count 0), ESIZE (*count needed; out holds the capacity
         lowest-speed crossings), EUNSTABLE (already unstable at k_max: out
         holds the crossings found, *count of them, but the first onset lies
         outside the range), EINVAL, ENOCONV, ECALLBACK. out NULL with
         capacity 0 asks the count: the status the search would give and
         *count = crossings, never ESIZE.
     int flutter_vg_table(const flutter_section *s, const flutter_options *o,
                          flutter_vg_point *rows, int capacity, int *count)
         The sweep: k_points + 1 rows, k falling, V, Omega and g of both
         branches. rows NULL with capacity 0: OK with *count = rows needed.
         ESIZE if capacity is too small (*count = needed, nothing written).

   One degree of freedom (pitch only)
     int flutter_sdof(double a, double inertia, const flutter_options *o, flutter_point *out)
         inertia = I_P / (pi rho b^4) = mu r2. k_F from Im m_alpha(k) = 0 (sign
         changes over the k sweep, Brent), (w_alpha/w_F)^2 = 1 + Re m_alpha/inertia
         must be positive, V_F = Omega_F / k_F; the lowest such V_F. With
         structural damping o->g (stiffness K_alpha (1 + i g)) the condition
         is Im m_alpha = g (inertia + Re m_alpha). Reads theodorsen, g,
         k_min, k_max, k_points, tol, max_iter, compressibility, mach, aero.
         NO_FLUTTER where there is none (with g = 0 always for a >= -1/2); EINVAL for
         inertia <= 0 or non-finite input; ENOCONV (Brent's cap); ECALLBACK.
         Lives at k << 0.1: mind k_min.

   Steady binary section (dimensional, any consistent units)
     int flutter_steady(const flutter_steady_section *s, double *q_divergence, double *q_flutter)
         a4 p^4 + a2 p^2 + a0 = 0 with a2, a0 linear in q: divergence where
         a0 = 0, coalescence flutter at the smallest q > 0 with
         a2^2 - 4 a4 a0 = 0 and a2 > 0; HUGE_VAL where it never happens.
         EINVAL: NULL, non-finite, m, I_p, K_h, K_alpha, S, b, CLa <= 0,
         m I_p <= S_alpha^2, or values whose products leave the double range.
     int flutter_steady_roots(const flutter_steady_section *s, double q, flutter_complex p[4], int *category)
         The four roots (through flutter_poly_roots) and the text's table:
         a0 < 0 -> FLUTTER_CATEGORY_DIVERGENCE_HARMONIC (IV); else
         a2^2 - 4 a4 a0 < 0 -> _FLUTTER (II); else a2 < 0 -> _DIVERGENCE (III);
         else _NEUTRAL (I).

   Polynomial roots
     int flutter_poly_roots(int degree, const flutter_complex *coef, flutter_complex *roots)
         Degree 1 to 8, complex coefficients highest power first; roots in no
         particular order. Aberth-Ehrlich iteration from a circle of Fujiwara's
         radius, each root frozen once its backward error is at rounding level,
         then one Newton polish. Measured against Durand-Kerner with the same
         start, stopping test and polish (bench/poly_accuracy.c): the same
         accuracy on clustered, double, triple and quadruple roots (the
         conditioning sets it, and the Newton polish gains 2 to 10 times on
         clusters), with 35 to 45 % fewer sweeps for Aberth (cubic against
         quadratic convergence) at a similar time per solve. Aberth is kept
         for the fewer sweeps and its steadier convergence on clusters; a
         companion-matrix QR is no more accurate at degree <= 8 and needs an
         n^2 workspace. A root of multiplicity m is accurate to about
         eps^(1/m), as for any method in double precision.
         EINVAL: NULL, degree out of range, zero leading coefficient, a
         non-finite coefficient, or a coefficient ratio c_i/c_0 beyond the
         double range. ENOCONV after 500 sweeps. Coefficients spanning many
         decades (roots from 1e-100 to 1e100) converge slowly or not at all:
         scale the variable first. roots is work space on error.

   p-method (aerodynamics polynomial in p)
     int flutter_p(const flutter_section *s, double speed, const flutter_options *o, flutter_complex roots[4])
         Roots of det[p^2 M + K/V^2 + Ahat(p)] = 0 (a real quartic; C = 1/beta),
         as s / w_alpha = p V, sorted by frequency, highest first. EINVAL for
         speed outside [1e-6, 1e6] (the range v_min, v_max accept), and with
         p_aero FLUTTER_P_JONES (six roots: flutter_p_roots); ENOCONV if the
         quartic's roots do not converge.
     int flutter_p_roots(const flutter_section *s, double speed, const flutter_options *o,
                         flutter_complex *roots, int capacity, int *count)
         Every root, *count = 4 or, with FLUTTER_P_JONES, 6: the text's
         rational C(p) = (0.01365 + 0.2808 p + p^2/2) / (0.01365 + 0.3455 p
         + p^2) (R.T. Jones; C(ik) is flutter_theodorsen_approx) continued to
         the Laplace variable p = s b/U. The circulatory part of Ahat is rank
         one, so D(p) det[...] is a real sextic: h, alpha and two aerodynamic
         lag roots (real, negative). True eigenvalues at every speed, not only
         at flutter. Same order and units as flutter_p. roots NULL with
         capacity 0: OK with *count; ESIZE (*count needed) if capacity is
         smaller; EINVAL, ENOCONV.
     int flutter_state_space(const flutter_section *s, double speed, const flutter_options *o,
                             double *A, int capacity, int *n)
         The real state matrix, row-major n x n (*n = 4, or 6 with
         FLUTTER_P_JONES), time in units of 1/w_alpha, so its eigenvalues are
         the roots of flutter_p_roots (s/w_alpha). States x = (h/b, alpha,
         h'/b, alpha', z_0, z_1), ' = d/d(w_alpha t): with u = (h/b, alpha),
           (M + Anc2) u'' + V Anc1 u' + K u + c Cq = 0,
           q = 2 V^2 alpha + V (2 h'/b + (1 - 2a) alpha')   (2 V^2 x the
               three-quarter-chord angle; 2 V^2 alpha for steady aerodynamics),
           c = (1, -(1/2 + a)), Anc2 = [[1, -a], [-a, 1/8 + a^2]],
           Anc1 = [[0, 1], [0, 1/2 - a]] (both zero for steady aerodynamics),
           Cq = C q for constant C (1/beta), and with Jones's lags
           Cq = C (q/2 + z_0 + z_1), z_j' = rho_j V q - b_j V z_j,
         b = (0.0455, 0.3) and rho = (0.0074999018, 0.1005500982), the
         exact partial fractions of the rational form (the Wagner function's
         0.165 b_0 = 0.0075075 and 0.335 b_1 = 0.1005 round them). Structural damping g is not modelled (it is
         hysteretic, for harmonic motion only). A NULL with capacity 0: OK
         with *n; ESIZE if capacity < n^2; EINVAL.
     int flutter_gust_state_space(const flutter_section *s, double speed, const flutter_options *o,
                                  double *A, double *B, double *C, double *D, int capacity, int *n)
         The same model with an input and outputs, for controller design:
         x' = A x + B w, y = C x + D w, w = w_g/U the angle of a vertical
         gust (upward positive), y = (c_l, c_m): the lift coefficient (up,
         over q 2b) and the moment coefficient about the elastic axis (nose
         up, over q (2b)^2). With FLUTTER_P_JONES the gust lift builds up by
         Kussner's function in Jones-type form, psi(s) = 1 - 0.5 e^{-0.13 s}
         - 0.5 e^{-s} (s = U t/b), through two more lag states y_0, y_1
         (*n = 8: q gains 2 V^2 w through 0.065/(p + 0.13) + 0.5/(p + 1)); for
         constant C the gust angle acts at once (*n = 4). A holds n^2, B n,
         C 2 n (row-major, c_l first), D 2 entries. Statuses as
         flutter_state_space; EINVAL if B, C or D is NULL.
     int flutter_aero_state_space(double a, double speed, const flutter_options *o, double *A,
                                  double *B, double *C, double *D, int capacity, int *n)
         The aerodynamics alone, for a prescribed motion: states the two
         Jones lags (*n = 2; 0 for constant C), inputs the six values (h/b,
         alpha, h'/b, alpha', h''/b, alpha''), outputs (c_l, c_m) as above.
         A is n x n, B n x 6, C 2 x n, D 2 x 6, row-major. A step of alpha
         (input column 1) gives c_l = 2 pi phi(s), the indicial function of
         the rational form, within 1.2e-4 of Wagner's 1 - 0.165 e^{-0.0455 s}
         - 0.335 e^{-0.3 s}; a heavy section's lift after a step gust traces
         Kussner's psi. A NULL with capacity 0 and n = 0 models need only C,
         D; EINVAL, ESIZE as above.
     int flutter_time_response(int n, const double *A, const double *B, const double *x0,
                               double input, double dt, int steps, double *x, int capacity, int *count)
         x' = A x + B input (B may be NULL) from x(0) = x0 with the input held
         constant, at t = 0, dt, ..., steps dt into x ((steps + 1) rows of n,
         *count = (steps + 1) n): the exact discretisation x(t + dt) = Phi
         x(t) + Gamma input, [Phi Gamma] from the matrix exponential of
         [[A, B], [0, 0]] dt (scaling and squaring, Taylor to 20 terms), so a
         free response grows or decays exactly as e^{Re(lambda) t}. n from 1
         to 8; x NULL with capacity 0 asks *count; ESIZE; EINVAL (non-finite
         input, dt <= 0, steps outside 0..1e7); ERANGE if the state overflows.
     int flutter_p_method(const flutter_section *s, const flutter_options *o, flutter_point *out)
         The lowest speed in [v_min, v_max] where a root enters Re > 0, from
         stability margins that are smooth in V: c0 (a real root through zero:
         divergence, out->divergence = 1, freq = 0) and the Hurwitz determinant
         c3 c2 c1 - c4 c1^2 - c3^2 c0 (a pair through the imaginary axis:
         flutter, freq from w^2 = c1/c3); with steady aerodynamics, whose
         quartic is even and neutral below flutter, the discriminant in p^2
         (coalescence). Refined by Brent to o->tol. NO_FLUTTER if stable in
         the whole range; EUNSTABLE if already unstable at v_min; ENOCONV
         (Brent's cap, or a critical pair that met off the imaginary axis at
         a nearly singular quartic); EINVAL. With
         sigma = 0 the rigid-plunge root p = 0 is deflated first. With
         FLUTTER_P_JONES: the sextic's constant term and its Hurwitz
         determinant Delta_5 (zero where a pair of roots sums to zero: from a
         stable start, a pair on the imaginary axis), the stability at v_min
         taken from its roots, and the pair at the refined speed checked
         neutral (|Re p| <= 1e-6 |p|, else ENOCONV). There p = ik exactly, so
         the flutter point is the K-method's with the approximate C(k): the
         exercise V_F = 2.1702124, Omega_F = 0.6443316.

   p-k method (the text's form: complex A(ik) at k = Im p)
     int flutter_pk(const flutter_section *s, double speed, const flutter_options *o, flutter_mode modes[2])
         det[p^2 M + (1 + i g) K/V^2 - k^2 A(k)] = 0, a quadratic in p^2; each
         mode starts at its wind-off frequency and takes the root of its rank
         by frequency until k = Im p agrees to o->tol (Halley's iteration on
         k with Theodorsen's aerodynamics, whose dp/dk and d2p/dk2 come from
         C' and C''; a secant with a user's callback; ENOCONV after max_iter
         root evaluations: half for those steps, the rest for a bracketed
         zero of Im p(k) - k where they stall). A root
         still real to 1e-3 at the aerodynamics' floor (k = 1e-6) is taken as
         aperiodic, Im p = 0. If both ranks meet on one fixed point, the
         second takes the other. Sorted by frequency. EINVAL for speed
         outside [1e-6, 1e6]; ECALLBACK.
     int flutter_pk_method(const flutter_section *s, const flutter_options *o, flutter_point *out)
         The first instability: the static divergence speed (as
         flutter_divergence) where it lies in [v_min, v_max] before every
         flutter onset (out->divergence = 1, freq = k = 0), else the lowest
         flutter onset of the speed sweep (which stops at the divergence
         speed: nothing past it can be the first instability). The sweep
         (the one p-k engine of the section and modal p-k) walks the
         v_points grid from v_min; a
         step is doubtful where a mode's root misses its prediction by 0.3
         of the distance to the nearest other mode, two modes take one root,
         or a decay may cross zero and come back inside it, and a doubtful
         step is shrunk (down to one grid step). Each mode starts from its
         predicted root and is iterated to 1e-6 in k (to o->tol where its
         decay is near zero or two modes are near one root). With
         Theodorsen's aerodynamics the modes' slopes ds/du come with their
         roots: the prediction is the cubic Hermite through the last two
         speeds, and each step is sized by the last one's miss (aimed at 0.1
         of the separation, at most doubled, at most 32 grid steps); with a
         callback the prediction is the line through the last two, and steps
         of 16 grid points halve and double. Every p-k neutral point p = ik
         is a K-method crossing, so with Theodorsen's aerodynamics the
         K-method's lowest onset is found first (one K solve, as
         flutter_k_method) and the sweep walks to it: where the mode it
         followed arrives there (to 1e-6), stable before, and no other mode
         changed sign in the step, that crossing is the answer, and no hump
         in the K range can lie below it. Otherwise (not confirmed, below
         v_min, or the K solve starts unstable or fails) the sweep goes on over the
         K-method's crossing list and gives every hump narrower than 32
         speed steps a look at its middle speed. Where a decay crosses zero
         the point p = ik is refined as the K-method crossing it is (Newton
         on k along that K branch), or by Brent on V, and kept only if the
         decay is zero there. A mode stable at both ends of a step that may
         come back toward zero inside it (the Hermite of its decays with
         slopes; without them the decay within its own change of zero, or,
         for modal p-k, whose K solve would cost as much as its sweep and
         is not made, the parabola through the last three decays near zero)
         has its K branch searched for a hump inside the step (the K engine's
         hidden-pair search), except where the first K solve covered its k. A
         mode whose fixed point
         merges with another and vanishes, the iteration then taking a root
         already unstable, jumps across zero without a root, and such a jump
         is never reported as flutter. Statuses: OK; NO_FLUTTER; EUNSTABLE if
         a mode grows already at v_min or V_D < v_min; ENOCONV if a mode is
         lost that way (or two modes stay on one root at one grid step)
         before any instability: use flutter_k_crossings or flutter_p_method
         there; ECALLBACK, EINVAL. Structural damping o->g enters as
         (1 + i g) K, so an onset equals the K-method's to the tolerance.
     int flutter_pk_table(const flutter_section *s, const flutter_options *o, const double *speeds,
                          int n, flutter_mode *modes)
         V-Omega-Gamma for n speeds into modes[2 j + i]: the first row as
         flutter_pk, then modes followed from speed to speed by continuity of
         the eigenvalue (not sorted), never two on one root; a step in which
         a mode moves by 0.3 of the distance to the other, or both meet, is
         halved internally (down to 1/256 of it), so speeds far apart are
         followed, not guessed. EINVAL (n < 1, NULL, a speed outside [1e-6,
         1e6]), ENOCONV (any speed, or two modes still on one root at the
         finest step), ECALLBACK; modes is work space on error.
     int flutter_pk_table_converged(const flutter_section *s, const flutter_options *o,
                                    const double *speeds, int n, flutter_mode *modes, int *converged)
         flutter_pk_table that also says how far it got: *converged is the
         number of leading rows written and valid (n on success; on ENOCONV
         or ECALLBACK the rows before the failing speed, whose status it
         returns). EINVAL as flutter_pk_table, and for converged NULL.
     int flutter_natural_frequencies(const flutter_section *s, double omega[2])
         The wind-off coupled natural frequencies Omega_1 <= Omega_2 (over
         w_alpha) of the section's mass and stiffness matrices, the roots of
         (r2 - x^2) W^2 - r2 (1 + sigma^2) W + sigma^2 r2 = 0, W = Omega^2.
         EINVAL for a section the solvers reject.
     int flutter_divergence(const flutter_section *s, const flutter_options *o, flutter_point *out)
         Static divergence: det[K/V^2 - B(0)] = 0, B(0) = lim k^2 A(k) (with
         Theodorsen: l_alpha k^2 -> -2 C(0), m_alpha k^2 -> (1 + 2a) C(0),
         C(0) = 1, divided by beta under Prandtl-Glauert), so V_D =
         sqrt(mu r2 beta / (1 + 2a)); user aerodynamics are extrapolated to
         k = 0 from k = 2.5e-7, 5e-7, 1e-6 (assuming the k ln k behaviour of
         Theodorsen's C). out->speed = V_D, divergence = 1, freq = k = 0.
         NO_FLUTTER where the section never diverges (elastic axis at or
         ahead of the aerodynamic centre, 1 + 2a <= 0). Structural damping is
         not read: (1 + i g) K models harmonic motion, and the static
         stiffness is K. Reads theodorsen compressibility mach aero.
         EINVAL, ECALLBACK.

   Design derivatives
     int flutter_k_sensitivity(const flutter_section *s, const flutter_options *o, flutter_point *p,
                               flutter_sensitivity *d)
         The K-method flutter point (as flutter_k_method, into *p) and the
         derivatives of V_F and Omega_F with each of a, e, mu, r2, sigma (the
         other four fields fixed: x = e - a moves with both) and with the
         available damping g (d->speed_g, freq_g): at the crossing the branch
         root X(k, theta) of A2 X^2 + A1 X + A0 = 0 and F = Im X - g Re X = 0
         define k(theta), so X_theta = -P_theta/P_X, dk/dtheta = -F_theta/F_k
         and dX/dtheta = X_theta + X_k dk/dtheta (X_k from dC/dk), then Omega =
         (Re X)^-1/2 and V = Omega/k: one evaluation of C(k) after the solve,
         against 13 solves (the point and two per parameter) for central
         differences. Exact or approximate C(k),
         Prandtl-Glauert. The flutter_k_method statuses; ESINGULAR where the
         derivative does not exist (|k F_k| <= 1e-9 |X|: g touches the
         available damping, a hump whose onset and offset merge; or the two
         roots meet); EINVAL with o->aero (the derivative with a needs the
         coefficients' form).
     int flutter_modal_sensitivity(const flutter_modal *m, const flutter_options *o, flutter_modal_point *p,
                                   double *d_mass, double *d_stiffness, double *d_rho)
         The modal K-method flutter point (as flutter_modal_k_method, into
         *p) and dU_F/dM_ij, dU_F/dK_ij (n x n row-major, each entry alone: a
         symmetric change of an off-diagonal pair is the sum of its two
         entries) and dU_F/drho, each output optional (NULL). At the crossing
         the eigenvalue lambda of (A - lambda Kc) eta = 0, A = M + rho b^2
         Q(k)/(2 k^2), is real, 1/w^2; with its left and right null vectors
         psi, eta, lambda_theta = psi^T (A_theta - lambda Kc_theta) eta /
         (psi^T Kc eta), dk/dtheta = -Im lambda_theta / Im lambda_k, w = (Re
         lambda)^-1/2, U = w b / k. Q'(k) by a central difference (step 1e-6
         k; the user's Q has no derivative), so the derivatives hold to about
         1e-8 relative. Frequencies are not returned: dw follows from the
         same lambda_theta as -w^3 Re(dlambda)/2 if needed. The
         flutter_modal_k_method statuses; ESINGULAR (a tangency).

   The control surface (flutter_flap_section: h, alpha, flap beta)
     Structural mass mu [[1, x, x_b], [x, r2, r2_b + (c - a) x_b], [x_b, r2_b
     + (c - a) x_b, r2_b]], stiffness mu diag(sigma^2, r2, r2_b sigma_b^2)
     (x = e - a, x_b = x_beta, r2_b = r2_beta, sigma_b = sigma_beta); beta
     and the hinge moment positive trailing edge down. Errors (EINVAL): a
     field non-finite; mu <= 0, sigma < 0, sigma_beta < 0, r2_beta <= 0, c
     outside (-1, 1); a mass matrix not positive definite (r2 - x^2 or its
     determinant <= 1e-10 of its scale); o->aero set (a callback gives the
     two-DOF block only); options as for the section.
     int flutter_flap_coefficients(double a, double c, double k, const flutter_options *o,
                                   flutter_complex coef[9])
         [l_h, l_alpha, l_beta, m_h, m_alpha, m_beta, n_h, n_alpha, n_beta]:
         force along h, moment about the elastic axis and hinge moment of
         harmonic motion, L = pi rho b^3 w^2 [l_h h/b + l_alpha alpha +
         l_beta beta], moments with pi rho b^4 w^2, from Theodorsen's
         T-functions T1 ... T14 of c (NACA Report 496; T9 = [(1 - c^2)^(3/2)/3
         + a T4]/2) with exact or approximate C(k) (over beta under
         Prandtl-Glauert, circulatory terms only). Each is P0 + P1 i/k + P2/k^2
         + Q1 iC/k + Q2 C/k^2: l_beta = -T1/pi + i T4/(pi k) - 2 T10 C/(pi k^2)
         - i T11 C/(pi k); m_beta = -(T7 + (c - a) T1)/pi - i (T1 - T8 - (c -
         a) T4 + T11/2)/(pi k) - (T4 + T10)/(pi k^2) + (1 + 2a) T10 C/(pi k^2)
         + i (a + 1/2) T11 C/(pi k); n_h = -T1/pi - i T12 C/(pi k); n_alpha =
         2 T13/pi + i (2 T9 + T1 - T4 (a - 1/2))/(pi k) - T12 C/(pi k^2) - i (1/2
         - a) T12 C/(pi k); n_beta = -T3/pi^2 + i T4 T11/(2 pi^2 k) - (T5 - T4
         T10)/(pi^2 k^2) - T10 T12 C/(pi^2 k^2) - i T11 T12 C/(2 pi^2 k). The (h,
         alpha) block is flutter_coefficients'. The steady lift due to the
         flap: dC_L/dbeta = 2 T10 = 2 (arccos c + sqrt(1 - c^2)). EINVAL (k <= 0,
         c outside (-1, 1), a callback).
     int flutter_flap_k_method(const flutter_flap_section *s, const flutter_options *o, flutter_point *out)
     int flutter_flap_k_crossings(..., flutter_point *out, int capacity, int *count)
     int flutter_flap_vg_table(..., flutter_flap_vg_point *rows, int capacity, int *count)
         det[M + A(k) - X K] = 0, a cubic in X = (w_alpha/w)^2 (1 + i g) with
         the available damping g on all three DOF, its roots and dX/dk from
         dC/dk: the section's K engine with three branches (branch 0..2 by
         frequency at k_max, then continuity; hump and near-coalescence
         tests, every onset and offset). Conventions, statuses and bounds as
         the section's (EUNSTABLE when a branch is unstable at k_max).
     int flutter_flap_pk(const flutter_flap_section *s, double speed, const flutter_options *o, flutter_mode modes[3])
     int flutter_flap_pk_method(const flutter_flap_section *s, const flutter_options *o, flutter_point *out)
         p-k: det[p^2 M + (1 + i g) K/V^2 - k^2 A(k)] = 0, a cubic in p^2, by
         the section's p-k engine (modes from the wind-off frequencies of K,
         M); the method returns the first instability, the flap section's
         divergence where it comes first. Statuses as flutter_pk_method.
     int flutter_flap_pk_table(const flutter_flap_section *s, const flutter_options *o, const double *speeds,
                               int n, flutter_mode *modes, int *converged)
         The three modes at n speeds into modes[3 j + i], followed as
         flutter_pk_table follows the section's (steps halved internally
         where modes are hard to follow); *converged the leading rows written.
     int flutter_flap_natural_frequencies(const flutter_flap_section *s, double omega[3])
         The wind-off frequencies (over w_alpha) from det(K - W M) = 0, rising;
         a free flap (sigma_beta = 0) has one at 0. EINVAL as the flap solvers.
     int flutter_flap_divergence(const flutter_flap_section *s, const flutter_options *o, flutter_point *out)
         Static divergence with all three DOF free: the smallest V^2 > 0 of
         det[K - V^2 B(0)] = 0, B(0) = P2 + Q2 C(0) (steady aerodynamics).
         NO_FLUTTER where there is none.
     int flutter_flap_reversal(const flutter_flap_section *s, const flutter_options *o, double *speed)
         Control reversal: the flap held at beta, h and alpha free, the speed
         where the steady lift due to beta vanishes (the pitch the flap's
         moment induces cancels its lift): V_R^2 = -B_hb mu r2 / (B_ha B_ab -
         B_hb B_aa); with Theodorsen's steady terms V_R^2 = mu r2 T10/(T4 +
         T10), independent of the elastic axis. NO_FLUTTER where none.

   Flight conditions
     int flutter_isa(double altitude_m, flutter_atmosphere *out)
         US Standard Atmosphere 1976, geometric altitude -5 km to 86 km
         (docs/theory.md's constants). EINVAL outside or NaN.
     int flutter_wing_section(const flutter_wing *w, double rho, flutter_section *s)
         The nondimensional section of a dimensional wing at density rho:
         mu = m/(pi rho b^2), r2 = I_p/(m b^2), sigma = omega_h/omega_alpha.
     int flutter_match_point(const flutter_wing *w, double altitude_m, const flutter_options *o,
                             flutter_match *out)
         The text's steps 1, 2, 7, 8: from M = 0, the K-method at the altitude's
         density, M = U_F/c, again at that M, until the flutter Mach number
         agrees with the assumed one to 1e-12 (the Mach number reaches the
         aerodynamics through o->compressibility or o->aero; without either,
         one solve is the answer: iterations = 1). The text's plain step is
         taken until the match is bracketed, then Illinois regula falsi on
         the bracket (the plain step converges only linearly, at rate 0.5 to
         0.9 at altitude); a solve already unstable at k_max counts as above
         the match. EAS uses rho_0 = 1.225 kg/m^3. ENOCONV after o->max_iter
         solves or if the bracket closes on a jump of M_F, ESUPERSONIC if the
         flutter Mach number reaches 1, EUNSTABLE if the first solve (or the
         bracket's only end) is unstable at k_max (raise k_max), NO_FLUTTER,
         ECALLBACK, EINVAL (wing fields non-finite or b, m, I_p, omega_alpha
         <= 0, omega_h < 0; bad altitude or options). *out only on OK.
     int flutter_sdof_match_point(const flutter_wing *w, double altitude_m, const flutter_options *o,
                                  flutter_match *out)
         The same iteration for one-DOF pitch flutter (uses b, I_p, a, omega_alpha),
         with the same statuses.
     int flutter_boundary(const flutter_wing *w, const double *altitudes_m, int n,
                          const flutter_options *o, flutter_match *out)
         Step 9: the match point at each of n altitudes into out[0..n-1].
         Every row carries its own status: OK, or the match point's failure
         at that altitude (NO_FLUTTER, ENOCONV, ESUPERSONIC, EUNSTABLE), the
         row then zero but for .altitude and .status, so one bad altitude
         does not hide the rest. Returns OK once every row is filled, EINVAL
         (bad input, nothing meaningful written) or ECALLBACK (the user's
         aerodynamics failed; rows before it are filled).
     int flutter_altitude_for_speed(const flutter_wing *w, double tas, const flutter_options *o,
                                    flutter_match *out)
     int flutter_altitude_for_mach(const flutter_wing *w, double mach, const flutter_options *o,
                                   flutter_match *out)
         The altitude at which the match-point TAS (or Mach number) equals the
         given one: a 1 km scan of -5..86 km and Brent on the first bracket;
         out->altitude is the answer. NO_FLUTTER if no altitude gives it
         (altitudes whose match point fails are skipped by the scan); the
         match point's errors (ENOCONV, ECALLBACK, EINVAL) otherwise.

   n modes in modal form: [s^2 M + Kc - q Q(k)] eta = 0, q = rho U^2/2, k = b w/U,
   Kc = diag(1 + i g_i) K with g_i = m->g[i] + o->g the available damping.
     int flutter_eigenvalues(int n, const flutter_complex *A, flutter_complex *lambda)
         Eigenvalues of a general complex n x n matrix (row-major), n <= FLUTTER_MAX_MODES:
         balancing (permutations that isolate eigenvalues, then scaling by
         powers of 2: Parlett-Reinsch, as EISPACK's cbal), Householder to
         Hessenberg, single-shift QR with Wilkinson shifts; in no particular
         order.
         EINVAL, ENOCONV after 30 n sweeps.
     int flutter_modal_aero(const flutter_modal *m, double k, flutter_complex *Q)
         Q(k) as the solvers see it (callback, or the table interpolated
         linearly or by a natural cubic spline per entry). ERANGE outside the
         table, ECALLBACK.
     int flutter_modal_k_method(const flutter_modal *m, const flutter_options *o, flutter_modal_point *out)
     int flutter_modal_k_crossings(..., flutter_modal_point *out, int capacity, int *count)
     int flutter_modal_vg_table(..., flutter_modal_vg_point *rows, int capacity, int *count)
         K-method: [M + rho b^2 Q(k)/(2k^2)] eta = lambda Kc eta, lambda = (1 + i g)/w^2,
         the eigenvalues 1/lambda of A^{-1} Kc (A = M + rho b^2 Q/(2k^2), LU
         per k) at each k. The section's K engine: the same adaptive sweep,
         continuity, bisection and hidden-pair search, without derivatives
         (a 3-point prediction, and an interval bisected where g comes within
         its own change of 0), every crossing refined by Brent and checked.
         The method (not the crossings call) leaves branches alone whose
         speed at both ends of an interval is above twice the best onset, or
         above 1.12 times it at both ends and at the vertex of the parabola
         through the last three points, and then doubles the stride.
         Conventions as for the section.
     int flutter_modal_pk(const flutter_modal *m, double speed, const flutter_options *o, flutter_mode *modes)
         The n modes at one speed (m/s): freq in rad/s, decay = Re s in 1/s,
         sorted by frequency.
     int flutter_modal_pk_method(const flutter_modal *m, const flutter_options *o, flutter_modal_point *out)
     int flutter_modal_pk_crossings(..., flutter_modal_point *out, int capacity, int *count)
         p-k sweep over U = V b w_1, V in [v_min, v_max], by the section's p-k
         engine (adaptive steps, the bracketed fallback, the aperiodic
         shortcut, onsets refined as K crossings and checked, jumps never
         reported): each mode iterated to k = b Im(s)/U, its root found by
         Rayleigh quotient iteration on the pencil (q Q - Kc, M) from its last
         shape (n^3/3 a step where QR of the whole problem costs about
         10 n^3; QR only at v_min and where that iteration fails), followed
         by eigenvalue continuity and checked by the MAC of its shape against
         the previous speed's (shapes kept in single precision). The method
         returns the first instability: the divergence speed (as
         flutter_modal_divergence, Q(0) extrapolated from small k with a
         callback) where it lies in the range before every onset, else the
         lowest onset; the crossings call lists the modes' decay sign
         changes (not the divergence), and ENOCONV, with the crossings found
         before, where a mode was lost. EUNSTABLE if a mode is unstable at
         the low-speed end. With a tabulated Q, every k the iteration visits must lie in
         the table: at v_min, k = b w / U is large, so raise v_min (or
         tabulate to high k) or expect ERANGE.
     int flutter_modal_divergence(const flutter_modal *m, const flutter_options *o, flutter_modal_point *out)
         Static divergence: K eta = q Re Q(0) eta, the smallest q > 0 of a
         real eigenvalue, U_D = sqrt(2 q / rho) (out->speed; omega = k = 0,
         divergence = 1). Q(0): the table's point at k = 0 (ERANGE if its
         first k is not 0), or the callback at k = 0; where the callback
         fails there, extrapolated from k = 2.5e-7, 5e-7, 1e-6 as for the
         section. Kc's damping is not read. NO_FLUTTER where it never
         diverges; EINVAL, ERANGE, ECALLBACK.
     int flutter_modal_rfa(const flutter_modal *m, const double *lags, int nlag, const flutter_options *o,
                           double *coef, int capacity, int *count, double *fit_error)
         Roger's rational function approximation of the generalized
         aerodynamic matrix in the Laplace variable p = s b/U,
           Q(p) ~ A0 + A1 p + A2 p^2 + sum_j A_{2+j} p / (p + beta_j),
         real n x n matrices fitted entry by entry by least squares to Q(ik)
         at the table's points inside [k_min, k_max] (a callback: 40 points
         log-spaced over it; columns scaled, normal equations by Cholesky),
         the caller's reduced lags beta_j (nlag 0 to 8, each in (0, 1e3],
         distinct). coef: A0, A1, A2, A3, ... one after the other (*count =
         (3 + nlag) n^2 doubles); coef NULL asks *count. *fit_error (may be
         NULL): the largest entry error over the samples over the largest
         entry of Q there. A section written in modal form with the
         approximate C(k) is represented exactly with lags 0.0455 and 0.3
         (error 1e-15). EINVAL (too few samples for the lags, a singular
         fit), ESIZE, ERANGE, ECALLBACK.
     int flutter_modal_state_space(const flutter_modal *m, const double *lags, int nlag,
                                   const double *coef, double speed, double *A, int capacity, int *n)
         The real state matrix of [s^2 M + K - q Q(s b/U)] eta = 0 with
         Roger's Q (coef from flutter_modal_rfa) at airspeed U (m/s), time
         in seconds, *n = 2 n + n nlag states (eta, eta', x_1, ..., x_nlag),
         x_j = s/(s + beta_j U/b) eta:
           (M - rho b^2/2 A2) eta'' = rho U b/2 A1 eta' - (K - q A0) eta
                                      + q sum_j A_{2+j} x_j,
           x_j' = eta' - (beta_j U/b) x_j,  q = rho U^2/2.
         Its eigenvalues are s in rad/s (Re s in 1/s). Structural damping g
         is not modelled (hysteretic, for harmonic motion only). A NULL with
         capacity 0 asks *n; ESIZE; EINVAL (coef NULL or non-finite, M -
         rho b^2 A2/2 singular).
     int flutter_modal_p_method(const flutter_modal *m, const double *lags, int nlag,
                                const flutter_options *o, flutter_modal_point *out)
         Flutter from the true eigenvalues of that state space: the fit as
         flutter_modal_rfa over the options' k range, then the speed sweep of
         modal p-k (U = V b w_1, V in [v_min, v_max], v_points steps), every
         root followed by continuity; where the largest real part (over w_1)
         crosses zero it is refined by Brent to o->tol, and the critical root
         there is checked neutral (|Re s| <= 1e-6 (|s| + w_1), else ENOCONV).
         out->mode: the root's rank by frequency at v_min (-1 if it was real
         there, an aerodynamic lag); divergence = 1 for a real root. The
         section in modal form with the approximate C(k) and lags 0.0455, 0.3
         gives the K-method's approximate flutter point to 1e-9; with the
         exact C(k) and 1, 2, 3, 4 lags ({0.2}, {0.1, 0.4}, {0.05, 0.15, 0.5},
         {0.03, 0.1, 0.3, 0.9}) within 0.62 %, 0.059 %, 0.25 %, 0.0047 % of the
         exact flutter speed (not monotone: the fit minimises Q's error, not
         V_F's); the Goland wing (n = 4, lags 0.1, 0.5) within 0.3 % of its
         p-k flutter speed. The states n (2 + nlag) must not exceed
         FLUTTER_MAX_MODES (EINVAL; raise it). NO_FLUTTER, EUNSTABLE (unstable
         at v_min), ENOCONV, ERANGE, ECALLBACK, EINVAL.
     Modal errors (EINVAL): n outside 1..FLUTTER_MAX_MODES; mass or stiffness
     NULL, non-finite, not symmetric or not positive definite; b, rho <= 0;
     mach < 0; g non-finite; without a callback, a table with fewer than 2 or
     more than FLUTTER_MAX_TABLE points, k outside [0, 1e6] or not
     increasing (each by more than 1e-12 relative), a non-finite entry, or a
     bad table_interp; an interpolated Q beyond the double range.

   ===========================================================================
   THREAD SAFETY
   ===========================================================================
   No global or static writable data (only const tables): every function is
   reentrant and may run in any number of threads at once. Callbacks are
   called on the caller's thread, with the caller's user pointer.

   ===========================================================================
   VERSION HISTORY
   ===========================================================================
   0.8.1 (2026-12-17)  p-k engine: the section's modes by Halley's
                       iteration on k (dp/dk and d2p/dk2 from C' and C''),
                       predicted across speed steps by the cubic Hermite of
                       their roots and slopes ds/du, steps sized by the
                       prediction's miss; the sweep walks to the K-method's
                       lowest onset and confirms it instead of bracketing and
                       refining it (its crossing list and hump looks only
                       where that fails). The exercise's p-k method in 10
                       root evaluations and 48 k instructions (was 120 and
                       174 k). Answers unchanged to the references.
   0.8.0 (2026-12-17)  Laplace-domain models: FLUTTER_P_JONES (the text's
                       rational C(p), a sextic), flutter_p_roots, state-space
                       models of the section (with gust input and lift and
                       moment outputs, and the lag block alone), the exact
                       time response; Roger's approximation for modal
                       systems, their state space and p-method. The
                       three-DOF flap section (Theodorsen's T-functions): K,
                       p-k, divergence, control reversal. Design
                       derivatives of the flutter point (section and modal,
                       implicit differentiation; FLUTTER_ESINGULAR).
                       flutter_default_options, flutter_natural_frequencies,
                       flutter_pk_table_converged. Freestanding builds
                       (<math.h> only without the math overrides). K engine:
                       the exercise in 10 evaluations (21 k instructions),
                       modal K n = 10 in 6.4 M.
   0.7.0 (2026-12-16)  One K engine and one p-k engine serve the section
                       and modal methods. K: dC/dk, Hermite prediction and
                       Newton refinement (the exercise in 17 evaluations),
                       hidden pairs of crossings inside one interval found,
                       near-coalescence walked on the grid. p-k: jumps never
                       reported as flutter, static divergence reported where
                       it comes first (flutter_divergence,
                       flutter_modal_divergence), tables refined internally
                       so modes never share a root. Modal p-k by Rayleigh
                       quotient iteration on the tracked root (n = 10 Goland:
                       23 M instructions, was 374 M), modal K 11 M (was 38 M);
                       n = 16 solves in a 24 KB thread stack. The header
                       compiles as C89 (a portable NaN) and with tcc.
   0.6.0 (2026-12-15)  Reliability: numbers that would leave the double range
                       are EINVAL (speeds and v_min in [1e-6, 1e6], r2 - x^2 >
                       1e-10 r2, coefficient and polynomial overflow); single
                       results written only on OK, caller arrays work space;
                       eigenvalues balanced first; p-k evaluations within
                       max_iter; crossings report EUNSTABLE; match point by
                       regula falsi once bracketed; flutter_boundary rows carry
                       their own status; flutter_sdof reads o->g; C(k) on
                       [6, 20] by Chebyshev series (4x faster); hump modes
                       between coarse sweep points found; aperiodic p-k roots
                       at the aerodynamics' floor. Fuzzed, property tests,
                       work bounds, threads and the build matrix in CI.
   0.5.1 (2026-12-14)  Command-line tool with V-g/V-f SVG plots, install,
                       pkg-config and CMake packages.
   0.5.0 (2026-12-13)  n modes in modal form: eigenvalues, Q(k) tables, modal
                       K and p-k methods.
   0.4.0 (2026-12-13)  Atmosphere, Prandtl-Glauert, aerodynamics callback,
                       dimensional wing, match point, flutter boundary.
   0.3.0 (2026-12-13)  One-DOF pitch, steady binary section, polynomial roots,
                       p-method, p-k method.
   0.2.0 (2026-12-13)  K-method onset defined by k falling (as docs/theory.md).
   0.1.0 (2026-12-13)  Theodorsen's function, coefficients, two-DOF K-method,
                       V-g table, every crossing.

   LICENSE: MIT or public domain, your choice; see the end of the file.
*/
#ifndef FLUTTER_H
#define FLUTTER_H

#define FLUTTER_VERSION_MAJOR 0
#define FLUTTER_VERSION_MINOR 8
#define FLUTTER_VERSION_PATCH 1
#define FLUTTER_VERSION_STRING "0.8.1"

#ifndef FLUTTER_DEF
#ifdef FLUTTER_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define FLUTTER_DEF static __attribute__((unused))
#else
#define FLUTTER_DEF static
#endif
#else
#define FLUTTER_DEF extern
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. */
#define FLUTTER_OK          0
#define FLUTTER_NO_FLUTTER  1
#define FLUTTER_EINVAL     (-1)
#define FLUTTER_ENOCONV    (-2)
#define FLUTTER_ESIZE      (-3)
#define FLUTTER_ECALLBACK  (-4)
#define FLUTTER_ESUPERSONIC (-5)
#define FLUTTER_ERANGE     (-6)
#define FLUTTER_EUNSTABLE  (-7)
#define FLUTTER_ESINGULAR  (-8)

/* Compile-time sizes of the modal solvers (set globally, before every include). */
#ifndef FLUTTER_MAX_MODES
#define FLUTTER_MAX_MODES 16   /* largest n of a modal system; stack use grows as n^2 */
#endif
#ifndef FLUTTER_MAX_TABLE
#define FLUTTER_MAX_TABLE 64   /* most reduced frequencies in a tabulated Q(k) */
#endif
#if FLUTTER_MAX_MODES < 1 || FLUTTER_MAX_TABLE < 2
#error "flutter.h: FLUTTER_MAX_MODES must be at least 1 and FLUTTER_MAX_TABLE at least 2"
#endif

/* flutter_modal.table_interp */
#define FLUTTER_INTERP_LINEAR 0
#define FLUTTER_INTERP_SPLINE 1   /* natural cubic spline through the table, per entry */

/* flutter_options.compressibility */
#define FLUTTER_INCOMPRESSIBLE  0
#define FLUTTER_PRANDTL_GLAUERT 1   /* circulatory terms divided by sqrt(1 - M^2) */

/* flutter_options.theodorsen */
#define FLUTTER_THEODORSEN_EXACT  0
#define FLUTTER_THEODORSEN_APPROX 1

/* flutter_options.p_aero: the aerodynamics of the p-method */
#define FLUTTER_P_QUASI_STEADY 0   /* C = 1, apparent mass and damping kept */
#define FLUTTER_P_STEADY       1   /* lift 2 pi alpha at the quarter chord only */
#define FLUTTER_P_JONES        2   /* the text's rational C(p): two aerodynamic lag states */

/* flutter_steady_roots: the text's stability table */
#define FLUTTER_CATEGORY_NEUTRAL             1  /* I: harmonic, neutral */
#define FLUTTER_CATEGORY_FLUTTER             2  /* II: oscillatory, one pair diverging */
#define FLUTTER_CATEGORY_DIVERGENCE          3  /* III: aperiodic, two diverging */
#define FLUTTER_CATEGORY_DIVERGENCE_HARMONIC 4  /* IV: one aperiodic pair, one harmonic */

typedef struct flutter_complex { double re, im; } flutter_complex;

/* The nondimensional typical section (see UNITS AND SIGN CONVENTIONS). */
typedef struct flutter_section {
    double a;      /* elastic axis aft of mid-chord, semichords */
    double e;      /* centre of mass aft of mid-chord, semichords */
    double mu;     /* mass ratio m/(pi rho b^2), > 0 */
    double r2;     /* squared radius of gyration about P, > (e - a)^2 */
    double sigma;  /* w_h / w_alpha, >= 0 */
} flutter_section;

/* The three-degree-of-freedom section with a trailing-edge flap (plunge h,
   pitch alpha, flap rotation beta about the hinge, trailing edge down). */
typedef struct flutter_flap_section {
    double a, e, mu, r2, sigma;   /* as flutter_section, for the whole section with its flap */
    double c;          /* hinge aft of mid-chord, semichords, -1 < c < 1 */
    double x_beta;     /* S_beta/(m b): the flap's static moment about the hinge (> 0: c.g. aft) */
    double r2_beta;    /* I_beta/(m b^2): the flap's inertia about the hinge, > 0 */
    double sigma_beta; /* w_beta/w_alpha, w_beta^2 = K_beta/I_beta, >= 0 */
} flutter_flap_section;

/* Derivatives of a flutter point: speed.a is dV_F/da, freq.mu is dOmega_F/dmu,
   each with the other fields of flutter_section fixed; _g for the available damping. */
typedef struct flutter_sensitivity {
    flutter_section speed, freq;
    double speed_g, freq_g;
} flutter_sensitivity;

/* One row of the flap section's V-g sweep: three branches. */
typedef struct flutter_flap_vg_point {
    double k;
    double speed[3];
    double freq[3];
    double g[3];
    int valid[3];
} flutter_flap_vg_point;

/* User aerodynamics: fills c[0..3] = l_h, l_alpha, m_h, m_alpha at reduced
   frequency k > 0 and Mach number mach (the harmonic coefficients of the
   conventions above); returns 0 on success, anything else on failure. */
typedef int (*flutter_aero_fn)(void *user, double k, double mach, flutter_complex c[4]);

/* Solver options. A zeroed struct, or a NULL pointer, means every default. */
typedef struct flutter_options {
    int theodorsen;   /* C(k) model: FLUTTER_THEODORSEN_EXACT or _APPROX. default: 0, exact */
    double g;         /* structural damping available, finite. default: 0 */
    double k_min;     /* lowest reduced frequency searched, > 0. default: 0.001 */
    double k_max;     /* highest reduced frequency searched, > k_min. default: 1.0 */
    int k_points;     /* sweep intervals between k_max and k_min, 2 to 100000. default: 200 */
    double tol;       /* relative tolerance of refined roots, 1e-15 to 1e-3. default: 1e-12 */
    int max_iter;     /* cap on every refinement iteration, 1 to 10000. default: 200 */
    int p_aero;       /* p-method aerodynamics: FLUTTER_P_QUASI_STEADY, _STEADY or _JONES. default: 0, quasi-steady */
    double v_min;     /* lowest speed V of the p and p-k sweeps, > 0. default: 0.05 */
    double v_max;     /* highest speed V of the p and p-k sweeps, > v_min. default: 10 */
    int v_points;     /* speed sweep intervals, 2 to 100000. default: 200 */
    int compressibility; /* FLUTTER_INCOMPRESSIBLE or FLUTTER_PRANDTL_GLAUERT. default: 0, incompressible */
    double mach;      /* free-stream Mach number, >= 0 (< 1 with Prandtl-Glauert). default: 0 */
    flutter_aero_fn aero; /* user aerodynamics l_h, l_alpha, m_h, m_alpha(k, M), replacing
                             Theodorsen in the K, p-k and one-DOF solvers. default: NULL */
    void *aero_user;  /* passed to aero unchanged. default: NULL */
} flutter_options;

/* Every default, as an initializer that compiles warning-free in C89 to C11
   and C++98 to C++20 (where "= {0}" draws -Wmissing-field-initializers from
   g++ -Wextra): flutter_options o = FLUTTER_OPTIONS_INIT; */
#define FLUTTER_OPTIONS_INIT { 0, 0.0, 0.0, 0.0, 0, 0.0, 0, 0, 0.0, 0.0, 0, 0, 0.0, 0, 0 }

/* A flutter (or divergence) point. */
typedef struct flutter_point {
    double speed;     /* U_F / (b w_alpha) */
    double freq;      /* w_F / w_alpha; 0 for divergence */
    double k;         /* reduced frequency b w_F / U_F */
    int branch;       /* 0: the branch lower in frequency at k_max, 1: the other */
    int onset;        /* 1: damping rises through g with speed (flutter begins),
                         0: it falls back through g (flutter ends, a hump's offset) */
    int divergence;   /* 1: static divergence (freq = 0), 0: flutter */
} flutter_point;

/* One row of the V-g sweep. A branch whose root has Re X <= 0 (no real
   frequency) at this k is marked invalid and its numbers are 0. */
typedef struct flutter_vg_point {
    double k;          /* reduced frequency of the row */
    double speed[2];   /* V of branch 0 and 1 */
    double freq[2];    /* Omega of branch 0 and 1 */
    double g[2];       /* damping needed for harmonic motion */
    int valid[2];      /* 1 where the branch has Re X > 0 */
} flutter_vg_point;

/* One aeroelastic mode of the p-k method at one speed. */
typedef struct flutter_mode {
    double freq;    /* w / w_alpha = V Im p */
    double decay;   /* Re(s) / w_alpha = V Re p; negative is stable */
    double k;       /* converged reduced frequency Im p */
    int iterations; /* p-k iterations this mode took */
} flutter_mode;

/* The text's steady binary section, dimensional (any consistent units). */
typedef struct flutter_steady_section {
    double m;        /* mass per span */
    double S_alpha;  /* static moment about the elastic axis, m b x */
    double I_p;      /* moment of inertia about the elastic axis */
    double K_h;      /* plunge stiffness */
    double K_alpha;  /* pitch stiffness */
    double S;        /* reference area */
    double e;        /* aerodynamic centre forward of the elastic axis, fraction of the chord */
    double b;        /* semichord */
    double CLa;      /* lift-curve slope, per radian */
} flutter_steady_section;

/* US Standard Atmosphere 1976 at one altitude (SI). */
typedef struct flutter_atmosphere {
    double T;    /* temperature, K */
    double p;    /* pressure, Pa */
    double rho;  /* density, kg/m^3 */
    double c;    /* speed of sound, m/s */
} flutter_atmosphere;

/* A dimensional typical section, SI per unit span. */
typedef struct flutter_wing {
    double b;            /* semichord, m */
    double m;            /* mass, kg/m */
    double I_p;          /* moment of inertia about the elastic axis, kg m^2/m */
    double a;            /* elastic axis aft of mid-chord, semichords */
    double e;            /* centre of mass aft of mid-chord, semichords */
    double omega_h;      /* uncoupled plunge frequency, rad/s */
    double omega_alpha;  /* uncoupled pitch frequency, rad/s */
} flutter_wing;

/* A Mach-consistent flutter point at one altitude. */
typedef struct flutter_match {
    double speed;      /* true airspeed U_F, m/s */
    double omega;      /* flutter frequency, rad/s */
    double mach;       /* U_F / c, converged */
    double k;          /* reduced frequency b omega / U_F */
    double mu;         /* mass ratio at the altitude */
    int iterations;    /* Mach iterations taken */
    double eas;        /* equivalent airspeed U_F sqrt(rho/rho_0), m/s */
    double q;          /* dynamic pressure rho U_F^2 / 2, Pa */
    double altitude;   /* geometric altitude, m */
    flutter_atmosphere air; /* the atmosphere there */
    flutter_point point;    /* the nondimensional point of the last solve */
    int status;        /* FLUTTER_OK or FLUTTER_NO_FLUTTER (flutter_boundary) */
} flutter_match;

/* Generalized aerodynamic matrix: fills Q (n x n, row-major) such that the
   generalized aerodynamic forces are q Q(k) eta, q = rho U^2 / 2, k = b w / U;
   returns 0 on success. */
typedef int (*flutter_qfn)(void *user, double k, double mach, flutter_complex *Q);

/* An n-mode system in modal form (SI). */
typedef struct flutter_modal {
    int n;                     /* number of modes, 1 to FLUTTER_MAX_MODES */
    const double *mass;        /* n x n generalized mass, row-major, symmetric positive definite */
    const double *stiffness;   /* n x n generalized stiffness, row-major, symmetric positive definite */
    const double *g;           /* available structural damping per mode, or NULL for none */
    double b;                  /* reference semichord, m */
    double rho;                /* air density, kg/m^3 */
    double mach;               /* Mach number passed to the aerodynamics */
    flutter_qfn aero;          /* Q(k, M) by callback; or NULL to use the table below */
    void *aero_user;           /* passed to aero unchanged */
    int table_count;           /* tabulated reduced frequencies, 2 to FLUTTER_MAX_TABLE */
    const double *table_k;     /* table_count increasing k (k = 0 allowed) */
    const flutter_complex *table_Q; /* table_count n x n row-major blocks, Q at each table_k */
    int table_interp;          /* FLUTTER_INTERP_LINEAR or FLUTTER_INTERP_SPLINE */
} flutter_modal;

/* A flutter crossing of a modal system. */
typedef struct flutter_modal_point {
    double speed;   /* true airspeed U_F, m/s */
    double omega;   /* flutter frequency, rad/s */
    double k;       /* reduced frequency b omega / U */
    int mode;       /* mode index: frequency order at the sweep's start (K: at k_max;
                       p-k: wind-off, at v_min), then followed by continuity */
    int onset;      /* 1 onset (damping rises through the available), 0 offset */
    int divergence; /* 1 if the root is aperiodic (omega = 0) */
} flutter_modal_point;

/* One row of the modal V-g sweep (k falling). */
typedef struct flutter_modal_vg_point {
    double k;
    double speed[FLUTTER_MAX_MODES];   /* m/s */
    double omega[FLUTTER_MAX_MODES];   /* rad/s */
    double g[FLUTTER_MAX_MODES];       /* damping needed beyond the available */
    int valid[FLUTTER_MAX_MODES];
} flutter_modal_vg_point;

/* Every function below returns a status (FLUTTER_OK, ...) unless it says
   otherwise; the manual at the top gives each one's errors. */

/* One-line text of a status code. */
FLUTTER_DEF const char *flutter_strerror(int status);
/* Every option's default value written out (what a zero field stands for). */
FLUTTER_DEF int flutter_default_options(flutter_options *o);

/* Aerodynamics */
/* Theodorsen's C(k) = H1/(H1 + i H0), to 1e-14 on [1e-6, 1e3]. */
FLUTTER_DEF flutter_complex flutter_theodorsen(double k);
/* The text's rational approximation of C(k) (R.T. Jones). */
FLUTTER_DEF flutter_complex flutter_theodorsen_approx(double k);
/* l_h, l_alpha, m_h, m_alpha at k through the solvers' own path. */
FLUTTER_DEF int flutter_coefficients(double a, double k, const flutter_options *o,
                                     flutter_complex c[4]);

/* The two-DOF section: K-method (V-g) */
/* The lowest-speed flutter onset of the k sweep. */
FLUTTER_DEF int flutter_k_method(const flutter_section *s, const flutter_options *o,
                                 flutter_point *out);
/* Every crossing of g = o->g, onsets and offsets, sorted by speed. */
FLUTTER_DEF int flutter_k_crossings(const flutter_section *s, const flutter_options *o,
                                    flutter_point *out, int capacity, int *count);
/* The V-g / V-f table: k_points + 1 rows of both branches. */
FLUTTER_DEF int flutter_vg_table(const flutter_section *s, const flutter_options *o,
                                 flutter_vg_point *rows, int capacity, int *count);

/* Roots of a complex polynomial of degree 1 to 8 (Aberth-Ehrlich). */
FLUTTER_DEF int flutter_poly_roots(int degree, const flutter_complex *coef, flutter_complex *roots);

/* One-DOF pitch flutter of a section of pitch inertia mu r2. */
FLUTTER_DEF int flutter_sdof(double a, double inertia, const flutter_options *o, flutter_point *out);

/* The steady binary section: divergence and coalescence dynamic pressures. */
FLUTTER_DEF int flutter_steady(const flutter_steady_section *s, double *q_divergence, double *q_flutter);
/* Its four roots at q and the text's stability category. */
FLUTTER_DEF int flutter_steady_roots(const flutter_steady_section *s, double q, flutter_complex p[4],
                                     int *category);

/* p-method (quasi-steady or steady aerodynamics): the four roots at one speed. */
FLUTTER_DEF int flutter_p(const flutter_section *s, double speed, const flutter_options *o,
                          flutter_complex roots[4]);
/* The lowest speed where a p-method root enters Re > 0 (flutter or divergence). */
FLUTTER_DEF int flutter_p_method(const flutter_section *s, const flutter_options *o, flutter_point *out);
/* Every root of the p-method determinant (4, or 6 with FLUTTER_P_JONES) at one speed. */
FLUTTER_DEF int flutter_p_roots(const flutter_section *s, double speed, const flutter_options *o,
                                flutter_complex *roots, int capacity, int *count);
/* The real state matrix (n = 4, or 6 with FLUTTER_P_JONES) at one speed, time in 1/w_alpha. */
FLUTTER_DEF int flutter_state_space(const flutter_section *s, double speed, const flutter_options *o, double *A,
                                    int capacity, int *n);
/* The same with a gust input (Kussner) and the lift and moment coefficients as outputs. */
FLUTTER_DEF int flutter_gust_state_space(const flutter_section *s, double speed, const flutter_options *o,
                                         double *A, double *B, double *C, double *D, int capacity, int *n);
/* The aerodynamic block alone: lag states, inputs u, u', u'', outputs c_l, c_m. */
FLUTTER_DEF int flutter_aero_state_space(double a, double speed, const flutter_options *o, double *A, double *B,
                                         double *C, double *D, int capacity, int *n);
/* x' = A x + B input from x0, exactly discretised (matrix exponential), steps of dt. */
FLUTTER_DEF int flutter_time_response(int n, const double *A, const double *B, const double *x0, double input,
                                      double dt, int steps, double *x, int capacity, int *count);

/* p-k method: both modes at one speed. */
FLUTTER_DEF int flutter_pk(const flutter_section *s, double speed, const flutter_options *o,
                           flutter_mode modes[2]);
/* The first instability of the p-k sweep: flutter onset, or divergence first. */
FLUTTER_DEF int flutter_pk_method(const flutter_section *s, const flutter_options *o, flutter_point *out);
/* Both modes at n speeds, followed by continuity. */
FLUTTER_DEF int flutter_pk_table(const flutter_section *s, const flutter_options *o, const double *speeds,
                                 int n, flutter_mode *modes);
/* The same, reporting how many leading rows converged before a failure. */
FLUTTER_DEF int flutter_pk_table_converged(const flutter_section *s, const flutter_options *o,
                                           const double *speeds, int n, flutter_mode *modes, int *converged);
/* Static divergence speed V_D of the section. */
FLUTTER_DEF int flutter_divergence(const flutter_section *s, const flutter_options *o, flutter_point *out);
/* Wind-off coupled natural frequencies Omega_1 <= Omega_2 of the section. */
FLUTTER_DEF int flutter_natural_frequencies(const flutter_section *s, double omega[2]);

/* Roger's rational approximation of Q: A0, A1, A2 and one real matrix per lag. */
FLUTTER_DEF int flutter_modal_rfa(const flutter_modal *m, const double *lags, int nlag, const flutter_options *o,
                                  double *coef, int capacity, int *count, double *fit_error);
/* The modal state matrix (2n + n nlag states) of Roger's model at airspeed U. */
FLUTTER_DEF int flutter_modal_state_space(const flutter_modal *m, const double *lags, int nlag, const double *coef,
                                          double speed, double *A, int capacity, int *n);
/* Flutter from the true eigenvalues of Roger's state space over the speed sweep. */
FLUTTER_DEF int flutter_modal_p_method(const flutter_modal *m, const double *lags, int nlag, const flutter_options *o,
                                       flutter_modal_point *out);

/* Design derivatives */
/* The K-method flutter point and its derivatives with every parameter (implicit differentiation). */
FLUTTER_DEF int flutter_k_sensitivity(const flutter_section *s, const flutter_options *o, flutter_point *p,
                                      flutter_sensitivity *d);

/* The modal K-method flutter point and dU_F/dM_ij, dU_F/dK_ij, dU_F/drho. */
FLUTTER_DEF int flutter_modal_sensitivity(const flutter_modal *m, const flutter_options *o, flutter_modal_point *p,
                                          double *d_mass, double *d_stiffness, double *d_rho);

/* The control surface: the three-degree-of-freedom flap section */
/* The nine harmonic coefficients [l_h l_a l_b; m_h m_a m_b; n_h n_a n_b] from Theodorsen's T-functions. */
FLUTTER_DEF int flutter_flap_coefficients(double a, double c, double k, const flutter_options *o,
                                          flutter_complex coef[9]);
/* K-method of the flap section: the lowest-speed onset. */
FLUTTER_DEF int flutter_flap_k_method(const flutter_flap_section *s, const flutter_options *o, flutter_point *out);
/* Every crossing of the flap section's three branches, sorted by speed. */
FLUTTER_DEF int flutter_flap_k_crossings(const flutter_flap_section *s, const flutter_options *o,
                                         flutter_point *out, int capacity, int *count);
/* The flap section's V-g sweep, three branches. */
FLUTTER_DEF int flutter_flap_vg_table(const flutter_flap_section *s, const flutter_options *o,
                                      flutter_flap_vg_point *rows, int capacity, int *count);
/* p-k method of the flap section: the three modes at one speed. */
FLUTTER_DEF int flutter_flap_pk(const flutter_flap_section *s, double speed, const flutter_options *o,
                                flutter_mode modes[3]);
/* p-k method of the flap section: the first instability. */
FLUTTER_DEF int flutter_flap_pk_method(const flutter_flap_section *s, const flutter_options *o, flutter_point *out);
/* The flap section's three modes at n speeds, followed by continuity; *converged rows written. */
FLUTTER_DEF int flutter_flap_pk_table(const flutter_flap_section *s, const flutter_options *o, const double *speeds,
                                      int n, flutter_mode *modes, int *converged);
/* Wind-off natural frequencies Omega_1 <= Omega_2 <= Omega_3 of the flap section. */
FLUTTER_DEF int flutter_flap_natural_frequencies(const flutter_flap_section *s, double omega[3]);
/* Static divergence of the flap section (steady aerodynamics, all three DOF free). */
FLUTTER_DEF int flutter_flap_divergence(const flutter_flap_section *s, const flutter_options *o, flutter_point *out);
/* Control reversal: the speed where a flap deflection stops producing lift. */
FLUTTER_DEF int flutter_flap_reversal(const flutter_flap_section *s, const flutter_options *o, double *speed);

/* Flight conditions */
/* US Standard Atmosphere 1976 at a geometric altitude. */
FLUTTER_DEF int flutter_isa(double altitude_m, flutter_atmosphere *out);
/* The nondimensional section of a dimensional wing at density rho. */
FLUTTER_DEF int flutter_wing_section(const flutter_wing *w, double rho, flutter_section *s);
/* The Mach-consistent K-method flutter point at one altitude. */
FLUTTER_DEF int flutter_match_point(const flutter_wing *w, double altitude_m, const flutter_options *o,
                                    flutter_match *out);
/* The same for one-DOF pitch flutter. */
FLUTTER_DEF int flutter_sdof_match_point(const flutter_wing *w, double altitude_m, const flutter_options *o,
                                         flutter_match *out);
/* Match points at n altitudes, each row with its own status. */
FLUTTER_DEF int flutter_boundary(const flutter_wing *w, const double *altitudes_m, int n,
                                 const flutter_options *o, flutter_match *out);
/* The altitude whose match-point true airspeed is tas. */
FLUTTER_DEF int flutter_altitude_for_speed(const flutter_wing *w, double tas, const flutter_options *o,
                                           flutter_match *out);
/* The altitude whose match-point Mach number is mach. */
FLUTTER_DEF int flutter_altitude_for_mach(const flutter_wing *w, double mach, const flutter_options *o,
                                          flutter_match *out);

/* n modes in modal form */
/* Eigenvalues of a complex n x n matrix (balanced Hessenberg QR). */
FLUTTER_DEF int flutter_eigenvalues(int n, const flutter_complex *A, flutter_complex *lambda);
/* Q(k) as the modal solvers see it (callback or interpolated table). */
FLUTTER_DEF int flutter_modal_aero(const flutter_modal *m, double k, flutter_complex *Q);
/* The lowest-speed flutter onset of the modal k sweep. */
FLUTTER_DEF int flutter_modal_k_method(const flutter_modal *m, const flutter_options *o,
                                       flutter_modal_point *out);
/* Every modal crossing of g = 0, sorted by speed. */
FLUTTER_DEF int flutter_modal_k_crossings(const flutter_modal *m, const flutter_options *o,
                                          flutter_modal_point *out, int capacity, int *count);
/* The modal V-g table: k_points + 1 rows of every mode. */
FLUTTER_DEF int flutter_modal_vg_table(const flutter_modal *m, const flutter_options *o,
                                       flutter_modal_vg_point *rows, int capacity, int *count);
/* Every mode at one speed (m/s) by p-k. */
FLUTTER_DEF int flutter_modal_pk(const flutter_modal *m, double speed, const flutter_options *o,
                                 flutter_mode *modes);
/* The first instability of the modal p-k sweep: flutter onset, or divergence first. */
FLUTTER_DEF int flutter_modal_pk_method(const flutter_modal *m, const flutter_options *o,
                                        flutter_modal_point *out);
/* Every decay sign change of the modal p-k sweep's modes, sorted by speed. */
FLUTTER_DEF int flutter_modal_pk_crossings(const flutter_modal *m, const flutter_options *o,
                                           flutter_modal_point *out, int capacity, int *count);
/* Static divergence speed of a modal system, from Q at k = 0. */
FLUTTER_DEF int flutter_modal_divergence(const flutter_modal *m, const flutter_options *o,
                                         flutter_modal_point *out);

#ifdef __cplusplus
}
#endif
#endif /* FLUTTER_H */

/* ======================================================================== */
/*                              IMPLEMENTATION                              */
/* ======================================================================== */
#ifdef FLUTTER_IMPLEMENTATION
#ifndef FLUTTER_IMPLEMENTATION_INCLUDED
#define FLUTTER_IMPLEMENTATION_INCLUDED

/* <math.h> only where a math function is not overridden: with every one
   of them given (and FLUTTER_ASSERT), the implementation needs no header a
   freestanding C implementation lacks (<float.h> is one it has). */
#if !defined(FLUTTER_SQRT) || !defined(FLUTTER_EXP) || !defined(FLUTTER_LOG) || !defined(FLUTTER_FABS) \
    || !defined(FLUTTER_POW) || !defined(FLUTTER_SIN) || !defined(FLUTTER_COS)
#include <math.h>
#endif
#include <float.h>
/* +infinity (HUGE_VAL is infinity on every IEEE 754 target; without
   <math.h>, DBL_MAX doubled overflows to it at compile time) */
#ifdef HUGE_VAL
#define FLTI_HUGE HUGE_VAL
#else
#define FLTI_HUGE (DBL_MAX * 2.0)
#endif

/* Every input check rests on NaN and infinity behaving as IEEE 754 says
   (x - x == 0 only for finite x). -ffinite-math-only (part of -ffast-math)
   lets the compiler assume there are none and delete the checks, so a NaN
   would come back as an answer: refuse it. -ffast-math -fno-finite-math-only
   is accepted; it changes results in the last digits only. */
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "flutter.h: compile the implementation without -ffinite-math-only (-ffast-math): its NaN/Inf checks need IEEE semantics; add -fno-finite-math-only"
#endif

#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic push
/* Exact floating-point comparisons below are deliberate: zero means
   "default" in the options, exact zeros are tested before a division, and
   iterations stop when an update changes nothing. */
#pragma GCC diagnostic ignored "-Wfloat-equal"
#endif

#ifndef FLUTTER_SQRT
#define FLUTTER_SQRT(x) sqrt(x)
#endif
#ifndef FLUTTER_EXP
#define FLUTTER_EXP(x) exp(x)
#endif
#ifndef FLUTTER_LOG
#define FLUTTER_LOG(x) log(x)
#endif
#ifndef FLUTTER_FABS
#define FLUTTER_FABS(x) fabs(x)
#endif
#ifndef FLUTTER_POW
#define FLUTTER_POW(x, y) pow(x, y)
#endif
#ifndef FLUTTER_SIN
#define FLUTTER_SIN(x) sin(x)
#endif
#ifndef FLUTTER_COS
#define FLUTTER_COS(x) cos(x)
#endif
#ifndef FLUTTER_ASSERT
#include <assert.h>
#define FLUTTER_ASSERT(c) assert(c)
#endif
#ifndef FLUTTER_AERO_HOOK
#define FLUTTER_AERO_HOOK(k) ((void)0)
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define FLTI_PI 3.14159265358979323846
/* The floor of the reduced frequencies the aerodynamics take (k_min's lower
   bound; the p-k iteration freezes k^2 A below it) and the speed range
   every speed argument and v_min, v_max must lie in. */
#define FLTI_K_FLOOR 1e-6
#define FLTI_V_LO 1e-6
#define FLTI_V_HI 1e6
#define FLTI_EULER_GAMMA 0.57721566490153286061
/* roots an engine holds: the modal n, and at least the flap section's 3 */
#define FLTI_NMAX (FLUTTER_MAX_MODES > 3 ? FLUTTER_MAX_MODES : 3)
/* Keeps a function with a large frame out of its callers' frames. */
#if defined(__GNUC__) || defined(__clang__)
#define FLTI_NOINLINE __attribute__((noinline))
#else
#define FLTI_NOINLINE
#endif

/* ------------------------------------------------------------------------ */
/* Complex helpers                                                          */
/* ------------------------------------------------------------------------ */

static flutter_complex flt_c(double re, double im)
{
    flutter_complex z;
    z.re = re;
    z.im = im;
    return z;
}
static flutter_complex flt_add(flutter_complex a, flutter_complex b) { return flt_c(a.re + b.re, a.im + b.im); }
static flutter_complex flt_sub(flutter_complex a, flutter_complex b) { return flt_c(a.re - b.re, a.im - b.im); }
static flutter_complex flt_mul(flutter_complex a, flutter_complex b)
{
    return flt_c(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}
static flutter_complex flt_scale(flutter_complex a, double s) { return flt_c(a.re * s, a.im * s); }
static double flt_abs(flutter_complex a)
{
    double x = FLUTTER_FABS(a.re), y = FLUTTER_FABS(a.im), t;
    if (x + y > 1e-140 && x + y < 1e140) return FLUTTER_SQRT(a.re * a.re + a.im * a.im);
    if (x < y) { t = x; x = y; y = t; }
    if (x == 0.0) return 0.0;
    t = y / x;
    return x * FLUTTER_SQRT(1.0 + t * t);
}
static double flt_abs2(flutter_complex z) { return z.re * z.re + z.im * z.im; }
/* a conj(b) / |b|^2 where |b|^2 cannot overflow or underflow (one
   division), Smith's method otherwise. */
static flutter_complex flt_div(flutter_complex a, flutter_complex b)
{
    double r, d, m = FLUTTER_FABS(b.re) + FLUTTER_FABS(b.im);
    if (m > 1e-140 && m < 1e140) {
        d = 1.0 / (b.re * b.re + b.im * b.im);
        return flt_c((a.re * b.re + a.im * b.im) * d, (a.im * b.re - a.re * b.im) * d);
    }
    if (FLUTTER_FABS(b.re) >= FLUTTER_FABS(b.im)) {
        r = b.im / b.re;
        d = b.re + b.im * r;
        return flt_c((a.re + a.im * r) / d, (a.im - a.re * r) / d);
    }
    r = b.re / b.im;
    d = b.re * r + b.im;
    return flt_c((a.re * r + a.im) / d, (a.im * r - a.re) / d);
}
/* Principal square root, Re >= 0, without cancellation. */
static flutter_complex flt_sqrt(flutter_complex z)
{
    double m, t;
    if (z.re == 0.0 && z.im == 0.0) return flt_c(0.0, 0.0);
    m = flt_abs(z);
    if (z.re >= 0.0) {
        t = FLUTTER_SQRT(0.5 * (m + z.re));
        return flt_c(t, 0.5 * z.im / t);
    }
    t = FLUTTER_SQRT(0.5 * (m - z.re));
    return flt_c(0.5 * FLUTTER_FABS(z.im) / t, z.im < 0.0 ? -t : t);
}
static int flt_finite(double x) { return x - x == 0.0; }
/* A quiet NaN: NAN where <math.h> has it (C99), else infinity minus
   infinity, computed at run time. */
static double flt_nan(void)
{
#ifdef NAN
    return (double)NAN;
#else
    volatile double inf = FLTI_HUGE;
    return inf - inf;
#endif
}
static int flt_cfinite(flutter_complex z) { return flt_finite(z.re) && flt_finite(z.im); }
static int flt_cfinite_all(const flutter_complex *z, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!flt_cfinite(z[i])) return 0;
    return 1;
}
static int flt_speed_ok(double V) { return V >= FLTI_V_LO && V <= FLTI_V_HI; }

/* Both roots of A2 z^2 + A1 z + A0 = 0 (A2 != 0), by the cancellation-free
   pair q = -(A1 + s sqrt(D))/2, z1 = q/A2, z2 = A0/q. */
static void flt_quadratic(flutter_complex A2, flutter_complex A1, flutter_complex A0,
                          flutter_complex z[2])
{
    flutter_complex d = flt_sqrt(flt_sub(flt_mul(A1, A1), flt_scale(flt_mul(A2, A0), 4.0)));
    flutter_complex q;
    if (A1.re * d.re + A1.im * d.im < 0.0) d = flt_scale(d, -1.0);
    q = flt_scale(flt_add(A1, d), -0.5);
    z[0] = A2.im == 0.0 ? flt_scale(q, 1.0 / A2.re) : flt_div(q, A2);
    z[1] = (q.re == 0.0 && q.im == 0.0) ? flt_c(0.0, 0.0) : flt_div(A0, q);
}

/* ------------------------------------------------------------------------ */
/* Status text                                                              */
/* ------------------------------------------------------------------------ */

FLUTTER_DEF const char *flutter_strerror(int status)
{
    switch (status) {
    case FLUTTER_OK: return "success";
    case FLUTTER_NO_FLUTTER: return "no flutter in the range searched";
    case FLUTTER_EINVAL: return "invalid argument: a NULL pointer, a non-finite value or a value out of range";
    case FLUTTER_ENOCONV: return "iteration did not converge within its cap";
    case FLUTTER_ESIZE: return "buffer too small: *count holds the size needed";
    case FLUTTER_ECALLBACK: return "the aerodynamics callback failed or returned a non-finite coefficient";
    case FLUTTER_ESUPERSONIC: return "flutter Mach number at or above 1: outside subsonic (Prandtl-Glauert) aerodynamics";
    case FLUTTER_ERANGE: return "reduced frequency outside the aerodynamic table's range";
    case FLUTTER_EUNSTABLE: return "already unstable at the low-speed end of the range (raise k_max or lower v_min)";
    case FLUTTER_ESINGULAR: return "no derivative there: the crossing is a tangency or a double root";
    default: return "unknown status";
    }
}

/* ------------------------------------------------------------------------ */
/* Options and the aerodynamic coefficients                                 */
/* ------------------------------------------------------------------------ */

/* Options with every default filled in and every field checked. */
typedef struct flt_opts {
    int theodorsen, k_points, max_iter, p_aero, v_points, compressibility;
    double g, k_min, k_max, tol, v_min, v_max, mach;
    double inv_beta;          /* 1/sqrt(1 - M^2) with Prandtl-Glauert, else 1 */
    double log_k_max, log_k_step;  /* the log-spaced k grid */
    flutter_aero_fn aero;
    void *aero_user;
} flt_opts;

static void flt_options_zero(flutter_options *z)
{
    z->theodorsen = 0; z->g = 0.0; z->k_min = 0.0; z->k_max = 0.0;
    z->k_points = 0; z->tol = 0.0; z->max_iter = 0;
    z->p_aero = 0; z->v_min = 0.0; z->v_max = 0.0; z->v_points = 0;
    z->compressibility = 0; z->mach = 0.0; z->aero = 0; z->aero_user = 0;
}

static int flt_resolve_options(const flutter_options *o, flt_opts *r)
{
    flutter_options z;
    if (!o) {
        flt_options_zero(&z);
        o = &z;
    }
    if (o->theodorsen != FLUTTER_THEODORSEN_EXACT && o->theodorsen != FLUTTER_THEODORSEN_APPROX)
        return FLUTTER_EINVAL;
    if (!flt_finite(o->g) || !flt_finite(o->k_min) || !flt_finite(o->k_max) || !flt_finite(o->tol))
        return FLUTTER_EINVAL;
    r->theodorsen = o->theodorsen;
    r->g = o->g;
    r->k_min = o->k_min == 0.0 ? 0.001 : o->k_min;
    r->k_max = o->k_max == 0.0 ? 1.0 : o->k_max;
    if (!(r->k_min >= FLTI_K_FLOOR) || !(r->k_max <= 1e3) || !(r->k_min < r->k_max)) return FLUTTER_EINVAL;
    r->k_points = o->k_points == 0 ? 200 : o->k_points;
    if (r->k_points < 2 || r->k_points > 100000) return FLUTTER_EINVAL;
    r->log_k_max = FLUTTER_LOG(r->k_max);
    r->log_k_step = (FLUTTER_LOG(r->k_min) - r->log_k_max) / (double)r->k_points;
    r->tol = o->tol == 0.0 ? 1e-12 : o->tol;
    if (!(r->tol >= 1e-15) || !(r->tol <= 1e-3)) return FLUTTER_EINVAL;
    r->max_iter = o->max_iter == 0 ? 200 : o->max_iter;
    if (r->max_iter < 1 || r->max_iter > 10000) return FLUTTER_EINVAL;
    if (o->p_aero != FLUTTER_P_QUASI_STEADY && o->p_aero != FLUTTER_P_STEADY && o->p_aero != FLUTTER_P_JONES)
        return FLUTTER_EINVAL;
    r->p_aero = o->p_aero;
    if (!flt_finite(o->v_min) || !flt_finite(o->v_max)) return FLUTTER_EINVAL;
    r->v_min = o->v_min == 0.0 ? 0.05 : o->v_min;
    r->v_max = o->v_max == 0.0 ? 10.0 : o->v_max;
    if (!flt_speed_ok(r->v_min) || !flt_speed_ok(r->v_max) || !(r->v_min < r->v_max)) return FLUTTER_EINVAL;
    r->v_points = o->v_points == 0 ? 200 : o->v_points;
    if (r->v_points < 2 || r->v_points > 100000) return FLUTTER_EINVAL;
    if (o->compressibility != FLUTTER_INCOMPRESSIBLE && o->compressibility != FLUTTER_PRANDTL_GLAUERT)
        return FLUTTER_EINVAL;
    r->compressibility = o->compressibility;
    if (!flt_finite(o->mach) || !(o->mach >= 0.0)) return FLUTTER_EINVAL;
    if (o->compressibility == FLUTTER_PRANDTL_GLAUERT && !(o->mach < 1.0)) return FLUTTER_EINVAL;
    r->mach = o->mach;
    r->inv_beta = o->compressibility == FLUTTER_PRANDTL_GLAUERT ? 1.0 / FLUTTER_SQRT(1.0 - o->mach * o->mach)
                                                               : 1.0;
    r->aero = o->aero;
    r->aero_user = o->aero_user;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_default_options(flutter_options *o)
{
    flt_opts r;
    if (!o) return FLUTTER_EINVAL;
    flt_options_zero(o);
    /* the defaults live in flt_resolve_options alone */
    if (flt_resolve_options(o, &r) != FLUTTER_OK) return FLUTTER_EINVAL;
    o->k_min = r.k_min; o->k_max = r.k_max; o->k_points = r.k_points;
    o->tol = r.tol; o->max_iter = r.max_iter;
    o->v_min = r.v_min; o->v_max = r.v_max; o->v_points = r.v_points;
    return FLUTTER_OK;
}

/* ------------------------------------------------------------------------ */
/* Complex dense linear algebra, n <= FLUTTER_MAX_MODES, on the stack       */
/* ------------------------------------------------------------------------ */

static double flt_abs1(flutter_complex z) { return FLUTTER_FABS(z.re) + FLUTTER_FABS(z.im); }
static flutter_complex flt_conj(flutter_complex z) { return flt_c(z.re, -z.im); }

/* LU factorisation with partial pivoting, in place. 0 if exactly singular. */
static int flt_lu(int n, flutter_complex *A, int *piv)
{
    int i, j, k;
    for (k = 0; k < n; ++k) {
        int p = k;
        double best = flt_abs1(A[k * n + k]);
        for (i = k + 1; i < n; ++i)
            if (flt_abs1(A[i * n + k]) > best) { best = flt_abs1(A[i * n + k]); p = i; }
        piv[k] = p;
        if (best == 0.0) return 0;
        if (p != k)
            for (j = 0; j < n; ++j) {
                flutter_complex t = A[k * n + j];
                A[k * n + j] = A[p * n + j];
                A[p * n + j] = t;
            }
        for (i = k + 1; i < n; ++i) {
            flutter_complex l = flt_div(A[i * n + k], A[k * n + k]);
            A[i * n + k] = l;
            for (j = k + 1; j < n; ++j) A[i * n + j] = flt_sub(A[i * n + j], flt_mul(l, A[k * n + j]));
        }
    }
    return 1;
}

static void flt_lu_solve(int n, const flutter_complex *LU, const int *piv, flutter_complex *x)
{
    int i, j;
    for (i = 0; i < n; ++i)
        if (piv[i] != i) {
            flutter_complex t = x[i];
            x[i] = x[piv[i]];
            x[piv[i]] = t;
        }
    for (i = 1; i < n; ++i)
        for (j = 0; j < i; ++j) x[i] = flt_sub(x[i], flt_mul(LU[i * n + j], x[j]));
    for (i = n - 1; i >= 0; --i) {
        for (j = i + 1; j < n; ++j) x[i] = flt_sub(x[i], flt_mul(LU[i * n + j], x[j]));
        x[i] = flt_div(x[i], LU[i * n + i]);
    }
}

/* X = LU^{-1} B, column by column, in place in B. */
static void flt_lu_solve_matrix(int n, const flutter_complex *LU, const int *piv, flutter_complex *B)
{
    flutter_complex col[FLTI_NMAX];
    int i, j;
    for (j = 0; j < n; ++j) {
        for (i = 0; i < n; ++i) col[i] = B[i * n + j];
        flt_lu_solve(n, LU, piv, col);
        for (i = 0; i < n; ++i) B[i * n + j] = col[i];
    }
}

/* Cholesky test: 1 if the real n x n matrix is symmetric positive definite. */
static int flt_spd(int n, const double *A)
{
    double L[FLTI_NMAX * FLTI_NMAX], scale = 0.0;
    int i, j, k;
    for (i = 0; i < n * n; ++i) {
        if (!flt_finite(A[i])) return 0;
        if (FLUTTER_FABS(A[i]) > scale) scale = FLUTTER_FABS(A[i]);
    }
    for (i = 0; i < n; ++i)
        for (j = 0; j < i; ++j)
            if (FLUTTER_FABS(A[i * n + j] - A[j * n + i]) > 1e-12 * scale) return 0;
    for (j = 0; j < n; ++j) {
        double d = A[j * n + j];
        for (k = 0; k < j; ++k) d -= L[j * n + k] * L[j * n + k];
        if (!(d > 1e-14 * scale)) return 0;
        L[j * n + j] = FLUTTER_SQRT(d);
        for (i = j + 1; i < n; ++i) {
            double t = A[i * n + j];
            for (k = 0; k < j; ++k) t -= L[i * n + k] * L[j * n + k];
            L[i * n + j] = t / L[j * n + j];
        }
    }
    return 1;
}

/* Balancing (Parlett and Reinsch 1969, as EISPACK's cbal), a similarity
   that leaves the eigenvalues alone. First permutations: a row (column)
   whose off-diagonal entries in the active block are all zero isolates its
   diagonal entry as an eigenvalue, and is moved to the bottom (top), until
   none is left; a permuted triangular matrix comes out triangular. Then on
   the remaining block D^-1 A D, D diagonal powers of 2 (exact in binary
   floating point), until each row and column have comparable norms. QR's
   backward error is eps times the norm, so a badly scaled A (entries 1e138
   beside 1e-160) has its eigenvalues found to the balanced norm, not the
   raw one. At most 64 scaling sweeps; D kept within 2^+-500 a step. */
static void flt_swap_rc(int n, flutter_complex *A, int i, int j)
{
    int k;
    if (i == j) return;
    for (k = 0; k < n; ++k) {
        flutter_complex t = A[i * n + k];
        A[i * n + k] = A[j * n + k];
        A[j * n + k] = t;
    }
    for (k = 0; k < n; ++k) {
        flutter_complex t = A[k * n + i];
        A[k * n + i] = A[k * n + j];
        A[k * n + j] = t;
    }
}

static void flt_balance(int n, flutter_complex *A)
{
    int i, j, sweep, done = 0, lo = 0, hi = n - 1, found = 1;
    while (found && hi > 0) {   /* rows with nothing off the diagonal: down */
        found = 0;
        for (j = hi; j >= 0 && !found; --j) {
            for (i = 0; i <= hi; ++i)
                if (i != j && (A[j * n + i].re != 0.0 || A[j * n + i].im != 0.0)) break;
            if (i > hi) {
                flt_swap_rc(n, A, j, hi);
                --hi;
                found = 1;
            }
        }
    }
    found = 1;
    while (found && lo < hi) {  /* columns with nothing off the diagonal: left */
        found = 0;
        for (j = lo; j <= hi && !found; ++j) {
            for (i = lo; i <= hi; ++i)
                if (i != j && (A[i * n + j].re != 0.0 || A[i * n + j].im != 0.0)) break;
            if (i > hi) {
                flt_swap_rc(n, A, j, lo);
                ++lo;
                found = 1;
            }
        }
    }
    for (sweep = 0; sweep < 64 && !done; ++sweep) {
        done = 1;
        for (i = lo; i <= hi; ++i) {
            double c = 0.0, r = 0.0, f = 1.0, g, t;
            for (j = lo; j <= hi; ++j) {
                if (j == i) continue;
                c += flt_abs1(A[j * n + i]);
                r += flt_abs1(A[i * n + j]);
            }
            if (c == 0.0 || r == 0.0) continue;
            t = c + r;
            g = r / 2.0;
            while (c < g && f < 1e150) { f *= 2.0; c *= 4.0; }
            g = r * 2.0;
            while (c >= g && f > 1e-150) { f /= 2.0; c /= 4.0; }
            if ((c + r) / f < 0.95 * t) {
                done = 0;
                for (j = 0; j < n; ++j) {
                    A[i * n + j] = flt_scale(A[i * n + j], 1.0 / f);
                    A[j * n + i] = flt_scale(A[j * n + i], f);
                }
            }
        }
    }
}

/* Eigenvalues of a general complex matrix: balancing, Householder reduction
   to upper Hessenberg form, then single-shift QR with Wilkinson shifts,
   deflation on negligible subdiagonals, and an exceptional shift after 10
   and 20 sweeps without one. At most 30 n sweeps in all. */
static int flt_eig(int n, flutter_complex *H, flutter_complex *lambda)
{
    int i, j, k, hi, it = 0, total = 0;
    double norm = 0.0;
    FLUTTER_ASSERT(n >= 1 && n <= FLTI_NMAX);
    for (i = 0; i < n * n; ++i)
        if (!flt_cfinite(H[i])) return FLUTTER_EINVAL;
    flt_balance(n, H);
    for (i = 0; i < n * n; ++i)
        if (flt_abs1(H[i]) > norm) norm = flt_abs1(H[i]);
    for (k = 0; k + 2 < n; ++k) {
        flutter_complex v[FLTI_NMAX], alpha;
        double xn = 0.0, vn = 0.0, x0, sc = 0.0;
        int len = n - k - 1;
        /* the reflector depends only on the column's direction: scaled by
           its largest entry, its norm can neither underflow (entries near
           1e-160 have subnormal squares) nor overflow */
        for (i = 0; i < len; ++i) {
            double m = flt_abs1(H[(k + 1 + i) * n + k]);
            if (m > sc) sc = m;
        }
        if (sc == 0.0) continue;
        for (i = 0; i < len; ++i) {
            v[i] = flt_c(H[(k + 1 + i) * n + k].re / sc, H[(k + 1 + i) * n + k].im / sc);
            xn += v[i].re * v[i].re + v[i].im * v[i].im;
        }
        xn = FLUTTER_SQRT(xn);
        x0 = flt_abs(v[0]);
        alpha = x0 == 0.0 ? flt_c(-xn, 0.0) : flt_scale(v[0], -xn / x0);
        v[0] = flt_sub(v[0], alpha);
        for (i = 0; i < len; ++i) vn += v[i].re * v[i].re + v[i].im * v[i].im;
        if (vn == 0.0) continue;
        vn = 1.0 / FLUTTER_SQRT(vn);
        for (i = 0; i < len; ++i) v[i] = flt_scale(v[i], vn);
        /* H = (I - 2 v v^H) H (I - 2 v v^H) on rows and columns k+1.. */
        for (j = 0; j < n; ++j) {
            flutter_complex t = flt_c(0.0, 0.0);
            for (i = 0; i < len; ++i) t = flt_add(t, flt_mul(flt_conj(v[i]), H[(k + 1 + i) * n + j]));
            t = flt_scale(t, 2.0);
            for (i = 0; i < len; ++i) H[(k + 1 + i) * n + j] = flt_sub(H[(k + 1 + i) * n + j], flt_mul(v[i], t));
        }
        for (j = 0; j < n; ++j) {
            flutter_complex t = flt_c(0.0, 0.0);
            for (i = 0; i < len; ++i) t = flt_add(t, flt_mul(H[j * n + k + 1 + i], v[i]));
            t = flt_scale(t, 2.0);
            for (i = 0; i < len; ++i)
                H[j * n + k + 1 + i] = flt_sub(H[j * n + k + 1 + i], flt_mul(t, flt_conj(v[i])));
        }
        for (i = 2; i <= len; ++i) H[(k + i) * n + k] = flt_c(0.0, 0.0);
    }
    hi = n - 1;
    while (hi >= 0) {
        int l;
        flutter_complex mu, cs[FLTI_NMAX];
        double cc[FLTI_NMAX];
        if (hi == 0) { lambda[0] = H[0]; break; }
        for (l = hi; l > 0; --l) {
            double s = flt_abs1(H[l * n + l]) + flt_abs1(H[(l - 1) * n + l - 1]);
            if (s == 0.0) s = norm;
            if (flt_abs1(H[l * n + l - 1]) <= DBL_EPSILON * s) { H[l * n + l - 1] = flt_c(0.0, 0.0); break; }
        }
        if (l == hi) { lambda[hi] = H[hi * n + hi]; --hi; it = 0; continue; }
        if (++total > 30 * n) return FLUTTER_ENOCONV;
        ++it;
        if (it == 10 || it == 20) {
            mu = flt_add(H[hi * n + hi], flt_c(0.75 * flt_abs1(H[hi * n + hi - 1]), 0.0));
        } else {
            /* Wilkinson: the eigenvalue of the trailing 2 x 2 nearer its corner */
            flutter_complex a = H[(hi - 1) * n + hi - 1], b = H[(hi - 1) * n + hi];
            flutter_complex c = H[hi * n + hi - 1], d = H[hi * n + hi];
            flutter_complex h = flt_scale(flt_sub(a, d), 0.5);
            flutter_complex disc = flt_sqrt(flt_add(flt_mul(h, h), flt_mul(b, c)));
            flutter_complex m1 = flt_add(flt_scale(flt_add(a, d), 0.5), disc);
            flutter_complex m2 = flt_sub(flt_scale(flt_add(a, d), 0.5), disc);
            mu = flt_abs1(flt_sub(m1, d)) <= flt_abs1(flt_sub(m2, d)) ? m1 : m2;
        }
        for (i = l; i <= hi; ++i) H[i * n + i] = flt_sub(H[i * n + i], mu);
        for (k = l; k < hi; ++k) {
            flutter_complex x = H[k * n + k], y = H[(k + 1) * n + k], s;
            /* |(x, y)| by the scaled modulus, so that tiny entries keep the
               rotation unitary */
            double ax = flt_abs(x), r = flt_abs(flt_c(ax, flt_abs(y))), c;
            if (r == 0.0) { c = 1.0; s = flt_c(0.0, 0.0); }
            else if (ax == 0.0) { c = 0.0; s = flt_c(y.re / r, -y.im / r); }
            else {
                /* divisions, not reciprocals: 1/r overflows for subnormal r */
                flutter_complex ph = flt_c(x.re / ax, x.im / ax), yr = flt_c(y.re / r, -y.im / r);
                c = ax / r;
                s = flt_mul(ph, yr);
            }
            cc[k] = c;
            cs[k] = s;
            for (j = k; j <= hi; ++j) {
                flutter_complex u = H[k * n + j], w = H[(k + 1) * n + j];
                H[k * n + j] = flt_add(flt_scale(u, c), flt_mul(s, w));
                H[(k + 1) * n + j] = flt_sub(flt_scale(w, c), flt_mul(flt_conj(s), u));
            }
        }
        for (k = l; k < hi; ++k) {
            int top = k + 2 < hi ? k + 2 : hi;
            for (i = l; i <= top; ++i) {
                flutter_complex u = H[i * n + k], w = H[i * n + k + 1];
                H[i * n + k] = flt_add(flt_scale(u, cc[k]), flt_mul(w, flt_conj(cs[k])));
                H[i * n + k + 1] = flt_sub(flt_scale(w, cc[k]), flt_mul(u, cs[k]));
            }
        }
        for (i = l; i <= hi; ++i) H[i * n + i] = flt_add(H[i * n + i], mu);
    }
    for (i = 0; i < n; ++i)
        if (!flt_cfinite(lambda[i])) return FLUTTER_ENOCONV;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_eigenvalues(int n, const flutter_complex *A, flutter_complex *lambda)
{
    flutter_complex H[FLTI_NMAX * FLTI_NMAX];
    int i;
    if (!A || !lambda || n < 1 || n > FLUTTER_MAX_MODES) return FLUTTER_EINVAL;
    for (i = 0; i < n * n; ++i) H[i] = A[i];
    return flt_eig(n, H, lambda);
}

/* A null vector of the nearly singular B = A - lambda I (destroyed) by two
   steps of inverse iteration; zero pivots are nudged. */
static void flt_nullvec(int n, flutter_complex *B, flutter_complex *v)
{
    int piv[FLTI_NMAX], i, j, k, step;
    double norm = 0.0;
    for (i = 0; i < n * n; ++i)
        if (flt_abs1(B[i]) > norm) norm = flt_abs1(B[i]);
    if (norm == 0.0) norm = 1.0;
    /* LU with pivoting; a zero pivot becomes eps * norm */
    for (k = 0; k < n; ++k) {
        int p = k;
        double best = flt_abs1(B[k * n + k]);
        for (i = k + 1; i < n; ++i)
            if (flt_abs1(B[i * n + k]) > best) { best = flt_abs1(B[i * n + k]); p = i; }
        piv[k] = p;
        if (p != k)
            for (j = 0; j < n; ++j) {
                flutter_complex t = B[k * n + j];
                B[k * n + j] = B[p * n + j];
                B[p * n + j] = t;
            }
        if (flt_abs1(B[k * n + k]) < DBL_EPSILON * norm) B[k * n + k] = flt_c(DBL_EPSILON * norm, 0.0);
        for (i = k + 1; i < n; ++i) {
            flutter_complex l = flt_div(B[i * n + k], B[k * n + k]);
            B[i * n + k] = l;
            for (j = k + 1; j < n; ++j) B[i * n + j] = flt_sub(B[i * n + j], flt_mul(l, B[k * n + j]));
        }
    }
    for (i = 0; i < n; ++i) v[i] = flt_c(1.0, 0.1 * (double)i);
    for (step = 0; step < 2; ++step) {
        double s = 0.0;
        flt_lu_solve(n, B, piv, v);
        for (i = 0; i < n; ++i) s += v[i].re * v[i].re + v[i].im * v[i].im;
        s = s > 0.0 && flt_finite(s) ? 1.0 / FLUTTER_SQRT(s) : 1.0;
        for (i = 0; i < n; ++i) v[i] = flt_scale(v[i], s);
    }
}

/* ------------------------------------------------------------------------ */
/* Shared numerics: Brent, the grids, the crossing collector                */
/* ------------------------------------------------------------------------ */

/* Brent's bracketed root finder (Brent 1973, "zeroin") on f(x) = 0 with
   f(a), f(b) of opposite signs; relative tolerance tol in x. */
typedef int (*flt_fn)(void *user, double x, double *fx);

static int flt_brent(flt_fn f, void *user, double a, double b, double fa, double fb,
                     double tol, int max_iter, double *root)
{
    double c = a, fc = fa, d = b - a, e = d;
    int it, st;
    for (it = 0; it < max_iter; ++it) {
        double tol1, m, p, q, rr, s;
        if ((fb > 0.0) == (fc > 0.0)) { c = a; fc = fa; d = b - a; e = d; }
        if (FLUTTER_FABS(fc) < FLUTTER_FABS(fb)) {
            a = b; b = c; c = a;
            fa = fb; fb = fc; fc = fa;
        }
        tol1 = 2.0 * DBL_EPSILON * FLUTTER_FABS(b) + 0.5 * tol * FLUTTER_FABS(b);
        m = 0.5 * (c - b);
        if (FLUTTER_FABS(m) <= tol1 || fb == 0.0) { *root = b; return FLUTTER_OK; }
        if (FLUTTER_FABS(e) >= tol1 && FLUTTER_FABS(fa) > FLUTTER_FABS(fb)) {
            s = fb / fa;
            if (a == c) {             /* secant: the text's interpolation on g */
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {                  /* inverse quadratic */
                q = fa / fc;
                rr = fb / fc;
                p = s * (2.0 * m * q * (q - rr) - (b - a) * (rr - 1.0));
                q = (q - 1.0) * (rr - 1.0) * (s - 1.0);
            }
            if (p > 0.0) q = -q; else p = -p;
            if (2.0 * p < 3.0 * m * q - FLUTTER_FABS(tol1 * q) && p < FLUTTER_FABS(0.5 * e * q)) {
                e = d;
                d = p / q;
                /* converging superlinearly (the step before was under 1e-3
                   of b, this one is under tol1): b, already evaluated, is
                   within the tolerance; the usual tol1 step that would close
                   the bracket buys nothing */
                if (FLUTTER_FABS(d) <= tol1 && FLUTTER_FABS(e) <= 1e-3 * FLUTTER_FABS(b)) {
                    *root = b;
                    return FLUTTER_OK;
                }
            } else {
                d = m; e = m;
            }
        } else {
            d = m; e = m;
        }
        a = b; fa = fb;
        b += FLUTTER_FABS(d) > tol1 ? d : (m > 0.0 ? tol1 : -tol1);
        st = f(user, b, &fb);
        if (st != FLUTTER_OK) return st;
    }
    return FLUTTER_ENOCONV;
}

/* Brent converges to a sign change whether it is a root or a jump: where
   two branches swap inside a bracket, g jumps across o->g without crossing
   it. A root has |f| at rounding level; a jump keeps it of the order of
   the bracket's end values. */
static int flt_is_root(double f, double f0, double f1)
{
    double m = FLUTTER_FABS(f0) > FLUTTER_FABS(f1) ? FLUTTER_FABS(f0) : FLUTTER_FABS(f1);
    return FLUTTER_FABS(f) <= 1e-6 * m + 1e-14;
}

/* The log-spaced k grid of the K-method (j = 0 at k_max) and the uniform
   speed grid of the p and p-k methods. */
static double flt_sweep_k(const flt_opts *r, int j)
{
    if (j == 0) return r->k_max;
    if (j == r->k_points) return r->k_min;
    return FLUTTER_EXP(r->log_k_max + r->log_k_step * (double)j);
}

static double flt_sweep_v(const flt_opts *r, int j)
{
    return r->v_min + (r->v_max - r->v_min) * (double)j / (double)r->v_points;
}

/* The k -> 0 limit of aerodynamics that behave as Theodorsen's, f(k) =
   f0 + a k ln k + b k + O(k^2 ln^2 k), from f at h, 2h, 4h (h = 2.5e-7:
   relative error about 1e-11): f0 = f(h) - u ln h - v with
   u = [(f4 - f2) - 2 (f2 - f1)] / (2 ln 2) = a h, v = (f2 - f1) - u (ln h + 2 ln 2) = b h. */
#define FLTI_K_EXTRAP 2.5e-7

static flutter_complex flt_extrap0(flutter_complex f1, flutter_complex f2, flutter_complex f4)
{
    const double ln2 = 0.69314718055994530942, L = -15.201804919084164;   /* ln 2.5e-7 */
    flutter_complex u = flt_scale(flt_sub(flt_sub(f4, f2), flt_scale(flt_sub(f2, f1), 2.0)), 0.5 / ln2);
    flutter_complex v = flt_sub(flt_sub(f2, f1), flt_scale(u, L + 2.0 * ln2));
    return flt_sub(flt_sub(f1, flt_scale(u, L)), v);
}

#define FLTI_COARSE 16  /* the solvers' first pass takes every 16th grid point */

/* A crossing as an engine finds it, in its model's units (section: V, Omega;
   modal: U, omega), before it becomes a public point. */
typedef struct flt_cross {
    double speed, freq, k;
    int branch, onset, divergence;
} flt_cross;

/* The crossing collector of every solver: the caller's buffer (section or
   modal points, or none), kept sorted by speed and holding the capacity
   lowest-speed crossings; the count of all; the lowest-speed onset. */
typedef struct flt_sink {
    flutter_point *pts;
    flutter_modal_point *mpts;
    int cap, count;
    int want_all;         /* every crossing (a crossings call), not only the lowest-speed onset */
    int have_best;
    int unstable_start;   /* a branch needs more than the available damping at the start */
    flt_cross best;
} flt_sink;

static void flt_sink_init(flt_sink *w)
{
    w->pts = 0;
    w->mpts = 0;
    w->cap = w->count = w->want_all = w->have_best = w->unstable_start = 0;
    w->best.speed = w->best.freq = w->best.k = 0.0;
    w->best.branch = w->best.onset = w->best.divergence = 0;
}

static void flt_point_from(const flt_cross *x, flutter_point *p)
{
    p->speed = x->speed;
    p->freq = x->freq;
    p->k = x->k;
    p->branch = x->branch;
    p->onset = x->onset;
    p->divergence = x->divergence;
}

static void flt_modal_point_from(const flt_cross *x, flutter_modal_point *p)
{
    p->speed = x->speed;
    p->omega = x->freq;
    p->k = x->k;
    p->mode = x->branch;
    p->onset = x->onset;
    p->divergence = x->divergence;
}

static double flt_sink_speed(const flt_sink *w, int i) { return w->pts ? w->pts[i].speed : w->mpts[i].speed; }

static void flt_record(flt_sink *w, const flt_cross *x)
{
    int i, n;
    if (x->onset && (!w->have_best || x->speed < w->best.speed)) {
        w->best = *x;
        w->have_best = 1;
    }
    if ((w->pts || w->mpts) && w->cap > 0) {
        n = w->count < w->cap ? w->count : w->cap;
        if (n == w->cap && !(x->speed < flt_sink_speed(w, n - 1))) { w->count++; return; }
        if (n == w->cap) --n;
        for (i = n; i > 0 && flt_sink_speed(w, i - 1) > x->speed; --i) {
            if (w->pts) w->pts[i] = w->pts[i - 1];
            else w->mpts[i] = w->mpts[i - 1];
        }
        if (w->pts) flt_point_from(x, &w->pts[i]);
        else flt_modal_point_from(x, &w->mpts[i]);
    }
    w->count++;
}

/* The status of a crossings call: the count always; ESIZE only for a real
   buffer that is too small (NULL with capacity 0 asks the count); then
   EUNSTABLE if the search started unstable (the list is still there, but
   its first onset is not the flutter speed), else OK or NO_FLUTTER. */
static int flt_crossings_status(const flt_sink *w, int capacity, int have_buffer, int *count)
{
    *count = w->count;
    if (have_buffer && w->count > capacity) return FLUTTER_ESIZE;
    if (w->unstable_start) return FLUTTER_EUNSTABLE;
    return w->count > 0 ? FLUTTER_OK : FLUTTER_NO_FLUTTER;
}

/* A solver's status from its sink: EUNSTABLE if it started unstable, else
   OK with the lowest-speed onset, or NO_FLUTTER. */
static int flt_method_status(const flt_sink *w)
{
    if (w->unstable_start) return FLUTTER_EUNSTABLE;
    return w->have_best ? FLUTTER_OK : FLUTTER_NO_FLUTTER;
}

/* A crossings call's sink on the caller's buffer (one of pts, mpts), after
   the argument checks every crossings call makes. */
static int flt_sink_list(flt_sink *w, flutter_point *pts, flutter_modal_point *mpts, int capacity, const int *count)
{
    if (!count || capacity < 0 || (!pts && !mpts && capacity > 0)) return FLUTTER_EINVAL;
    flt_sink_init(w);
    w->pts = pts;
    w->mpts = mpts;
    w->cap = capacity;
    w->want_all = 1;
    return FLUTTER_OK;
}

/* Orders the n roots z (and their derivatives dz, if not NULL) to follow
   the predictions p: for two roots the pairing of least total squared
   distance, for more the closest pair first. With p NULL (a sweep's start)
   the order is by Re z falling, roots without a real frequency (Re z <= 0)
   last: the lowest frequency first. */
static int flt_z_valid(flutter_complex z) { return flt_cfinite(z) && z.re > 0.0; }

/* flt_assign for more than two roots (not inlined: its work arrays stay
   off the two-root solvers' stack). */
FLTI_NOINLINE static void flt_assign_n(int n, const flutter_complex *p, flutter_complex *z, flutter_complex *dz)
{
    flutter_complex oz[FLTI_NMAX], od[FLTI_NMAX];
    int used_p[FLTI_NMAX], used_z[FLTI_NMAX], step, i, j, src[FLTI_NMAX];
    if (!p) {
        for (i = 0; i < n; ++i) src[i] = i;
        for (i = 1; i < n; ++i) {
            int t = src[i];
            for (j = i; j > 0; --j) {
                flutter_complex a = z[src[j - 1]], b = z[t];
                int before = flt_z_valid(b) && (!flt_z_valid(a) || b.re > a.re);
                if (!before) break;
                src[j] = src[j - 1];
            }
            src[j] = t;
        }
    } else {
        for (i = 0; i < n; ++i) {
            used_p[i] = used_z[i] = 0;
            src[i] = i;
        }
        for (step = 0; step < n; ++step) {
            int bi = -1, bj = -1;
            double best = FLTI_HUGE;
            for (i = 0; i < n; ++i) {
                if (used_p[i]) continue;
                for (j = 0; j < n; ++j) {
                    double d;
                    if (used_z[j]) continue;
                    d = flt_abs2(flt_sub(p[i], z[j]));
                    /* the first free pair stands in for distances that
                       overflow to infinity (a hostile system) */
                    if (bi < 0 || !(d >= best)) { best = d; bi = i; bj = j; }
                }
            }
            if (bi < 0 || bj < 0) break;   /* cannot happen: step < n leaves a free pair */
            used_p[bi] = used_z[bj] = 1;
            src[bi] = bj;
        }
    }
    for (i = 0; i < n; ++i) {
        oz[i] = z[src[i]];
        if (dz) od[i] = dz[src[i]];
    }
    for (i = 0; i < n; ++i) {
        z[i] = oz[i];
        if (dz) dz[i] = od[i];
    }
}

static void flt_assign(int n, const flutter_complex *p, flutter_complex *z, flutter_complex *dz)
{
    FLUTTER_ASSERT(n >= 1 && n <= FLTI_NMAX);
    if (n == 1) return;
    if (n == 2) {
        /* the common case in place */
        int sw = p ? flt_abs2(flt_sub(z[0], p[0])) + flt_abs2(flt_sub(z[1], p[1]))
                         > flt_abs2(flt_sub(z[1], p[0])) + flt_abs2(flt_sub(z[0], p[1]))
                   : flt_z_valid(z[1]) && (!flt_z_valid(z[0]) || z[1].re > z[0].re);
        if (sw) {
            flutter_complex t = z[0];
            z[0] = z[1];
            z[1] = t;
            if (dz) { t = dz[0]; dz[0] = dz[1]; dz[1] = t; }
        }
        return;
    }
    flt_assign_n(n, p, z, dz);
}

/* ------------------------------------------------------------------------ */
/* The K-method engine                                                      */
/* ------------------------------------------------------------------------ */
/* Every K-method (section, modal, flap) is a model that gives, at reduced
   frequency k, its n roots Y = (1 + i g) / speed^2 in its own speed unit
   (the section's Y = k^2 X, a modal system's k^2 lambda / b^2), and if it
   can their derivatives dY/dk. One sweep walks the log k grid from k_max,
   follows the branches by continuity, bisects intervals in doubt, finds
   where g = Im Y / Re Y crosses the available damping (and hidden pairs of
   crossings around an extremum of g), refines each by Brent on the branch
   and records it by speed. */
typedef int (*flt_kroots_fn)(const void *model, double k, flutter_complex *Y, flutter_complex *dY);
typedef void (*flt_krow_fn)(void *user, int j, double k, const flutter_complex *Y);

typedef struct flt_kmodel {
    const void *model;
    flt_kroots_fn roots;
    int n;
    int deriv;        /* roots also gives dY/dk */
    double g;         /* the damping whose crossings are sought */
    double fscale;    /* freq = speed k fscale */
} flt_kmodel;

/* Sweep points live in slots of a workspace the caller sizes for its n:
   three of history, eight pending far ends, one for refinements. */
#define FLTI_KSLOTS 12
#define FLTI_KTMP (FLTI_KSLOTS - 1)

typedef struct flt_keng {
    const flt_kmodel *m;
    const flt_opts *r;
    flt_sink *w;
    flutter_complex *ws;   /* FLTI_KSLOTS * stride */
    int stride;            /* n, or 2 n with derivatives */
    double k[FLTI_KSLOTS];
    int j[FLTI_KSLOTS];
    int hump_c, hump_t;            /* the interval (grid indices) whose tests hump[], beyond[] hold */
    unsigned char hump[FLTI_NMAX]; /* 0 no, 1 yes, 2 not computed */
    unsigned char beyond[FLTI_NMAX];
} flt_keng;

static flutter_complex *flt_kY(const flt_keng *e, int s) { return e->ws + s * e->stride; }
static flutter_complex *flt_kdY(const flt_keng *e, int s) { return e->m->deriv ? e->ws + s * e->stride + e->m->n : 0; }

static int flt_keval(flt_keng *e, int s, int j)
{
    e->j[s] = j;
    e->k[s] = flt_sweep_k(e->r, j);
    return e->m->roots(e->m->model, e->k[s], flt_kY(e, s), flt_kdY(e, s));
}

/* g - (available damping) of a root, 0 where it has no real frequency */
static double flt_kf(const flt_keng *e, flutter_complex Y)
{
    return flt_z_valid(Y) ? Y.im / Y.re - e->m->g : 0.0;
}

/* dg/dk of a root Y with its derivative dY, g = Im Y / Re Y */
static double flt_gdk(flutter_complex Y, flutter_complex dY)
{
    return (dY.im * Y.re - Y.im * dY.re) / (Y.re * Y.re);
}

/* d(g)/dj along the grid index j (k = k_max e^(j log_k_step)) */
static double flt_kdf(const flt_keng *e, double k, flutter_complex Y, flutter_complex dY)
{
    return flt_gdk(Y, dY) * k * e->r->log_k_step;
}

/* A root in X = Y / k^2, nearly constant along a branch of nearly constant
   frequency, and its derivative times s (s: dk per unit of the variable
   that interpolates): dX = (dY/dk - 2 Y/k) s / k^2. */
static void flt_kx(flutter_complex Y, flutter_complex dY, double k, double s, flutter_complex *X, flutter_complex *dX)
{
    double ik2 = 1.0 / (k * k);
    *X = flt_scale(Y, ik2);
    *dX = flt_scale(flt_sub(dY, flt_scale(Y, 2.0 / k)), s * ik2);
}

/* The cubic Hermite interpolant through (0, X0, dX0) and (1, X1, dX1) at t
   (beyond 1 it extrapolates). */
static flutter_complex flt_hermite(double t, flutter_complex X0, flutter_complex dX0, flutter_complex X1,
                                   flutter_complex dX1)
{
    double h00 = (2.0 * t - 3.0) * t * t + 1.0, h10 = ((t - 2.0) * t + 1.0) * t;
    double h01 = (3.0 - 2.0 * t) * t * t, h11 = (t - 1.0) * t * t;
    return flt_add(flt_add(flt_scale(X0, h00), flt_scale(dX0, h10)), flt_add(flt_scale(X1, h01), flt_scale(dX1, h11)));
}

/* The root of one branch inside a bracket: the one nearest the straight
   line between the bracket's ends, so that a refinement stays on it. */
typedef struct flt_kbr {
    flt_keng *e;
    double k0, k1, kY;
    flutter_complex Y0, Y1, Y, dY;   /* ends, and the last root picked (at kY) with its dY/dk */
    flutter_complex X0, X1, dX0, dX1; /* with derivatives: the ends in X = Y / k^2 */
    int hermite;
} flt_kbr;

/* A bracket on one branch between (k0, Y0, dY0) and (k1, Y1, dY1); with
   derivatives the reference is the cubic Hermite interpolant in X = Y/k^2
   (which follows a branch through near-coalescence, where the straight
   line would cross to the other root), else the straight line in Y. */
static void flt_kbr_init(flt_kbr *b, flt_keng *e, double k0, flutter_complex Y0, flutter_complex dY0, double k1,
                         flutter_complex Y1, flutter_complex dY1)
{
    b->e = e;
    b->k0 = k0; b->k1 = k1;
    b->Y0 = Y0; b->Y1 = Y1;
    b->Y = Y1; b->dY = dY1; b->kY = k1;
    b->hermite = e->m->deriv;
    if (b->hermite) {
        flt_kx(Y0, dY0, k0, k1 - k0, &b->X0, &b->dX0);
        flt_kx(Y1, dY1, k1, k1 - k0, &b->X1, &b->dX1);
    }
}

static int flt_kbr_root(flt_kbr *b, double k)
{
    flt_keng *e = b->e;
    flutter_complex *Y = flt_kY(e, FLTI_KTMP), ref;
    double t = (k - b->k0) / (b->k1 - b->k0), best = FLTI_HUGE;
    int i, st = e->m->roots(e->m->model, k, Y, flt_kdY(e, FLTI_KTMP));
    if (st != FLUTTER_OK) return st;
    if (b->hermite) {
        ref = flt_scale(flt_hermite(t, b->X0, b->dX0, b->X1, b->dX1), k * k);
    } else {
        ref = flt_add(b->Y0, flt_scale(flt_sub(b->Y1, b->Y0), t));
    }
    for (i = 0; i < e->m->n; ++i) {
        double d = flt_abs2(flt_sub(Y[i], ref));
        if (i == 0 || !(d >= best)) {   /* the first root where every distance overflows */
            best = d;
            b->Y = Y[i];
            b->dY = e->m->deriv ? flt_kdY(e, FLTI_KTMP)[i] : flt_c(0.0, 0.0);
        }
    }
    b->kY = k;
    return FLUTTER_OK;
}

static int flt_kbr_f(void *user, double k, double *fx)
{
    flt_kbr *b = (flt_kbr *)user;
    int st = flt_kbr_root(b, k);
    if (st != FLUTTER_OK) return st;
    if (!flt_z_valid(b->Y)) return FLUTTER_ENOCONV;
    *fx = flt_kf(b->e, b->Y);
    return FLUTTER_OK;
}


/* The sign change of f on [a, b] by Newton's method with dY/dk, kept inside
   the shrinking bracket (a step that leaves it bisects), from the root of
   the cubic Hermite interpolant of the ends (their f and df/dk): two or
   three evaluations where Brent takes eight. Stops when the Newton step is
   below tol relative: the last point is then within it of the root. */
static int flt_knewton(flt_kbr *br, double a, double fa, double da, double b, double fb, double db, double tol,
                       int max_iter, double *root)
{
    double h = b - a, x, lo = a, hi = b, flo = fa, prev = 0.0;
    int it, st;
    {
        /* Hermite cubic on s in [0, 1]: p(s) = fa + s (h da + s (c2 + s c3)) */
        double c1 = h * da, c2 = 3.0 * (fb - fa) - 2.0 * h * da - h * db, c3 = 2.0 * (fa - fb) + h * da + h * db;
        double s = fa / (fa - fb);
        for (it = 0; it < 8; ++it) {
            double ps = fa + s * (c1 + s * (c2 + s * c3)), dps = c1 + s * (2.0 * c2 + 3.0 * s * c3), sn;
            if (dps == 0.0) break;
            sn = s - ps / dps;
            if (!(sn > 0.0 && sn < 1.0)) break;
            s = sn;
        }
        x = a + s * h;
    }
    for (it = 0; it < max_iter; ++it) {
        double f, d, xn, step;
        int newton;
        if ((st = flt_kbr_f(br, x, &f)) != FLUTTER_OK) return st;
        if (f == 0.0) { *root = x; return FLUTTER_OK; }
        if ((f < 0.0) == (flo < 0.0)) { lo = x; flo = f; } else hi = x;
        d = flt_gdk(br->Y, br->dY);
        xn = d != 0.0 && flt_finite(d) ? x - f / d : 0.5 * (lo + hi);
        newton = (xn - lo) * (xn - hi) < 0.0;
        if (!newton) xn = 0.5 * (lo + hi);
        step = FLUTTER_FABS(xn - x);
        if (step <= 0.5 * tol * FLUTTER_FABS(x) + 2.0 * DBL_EPSILON * FLUTTER_FABS(x)) {
            *root = x;
            return FLUTTER_OK;
        }
        if (newton && prev > 0.0 && step < 1e-3 * FLUTTER_FABS(x)
            && step * step * step / (prev * prev) <= 0.25 * tol * FLUTTER_FABS(x)) {
            /* quadratic convergence: the step after this one would be
               (step / prev)^2 step, below the tolerance, so take the
               Newton point with its root Y + dY step (error O(step^2)) */
            br->Y = flt_add(br->Y, flt_scale(br->dY, xn - x));
            br->kY = xn;
            *root = xn;
            return FLUTTER_OK;
        }
        prev = newton ? step : 0.0;
        x = xn;
    }
    return FLUTTER_ENOCONV;
}


/* Refines the sign change of branch b's f between (k0, Y0, f0) on the high-k
   side and (k1, Y1, f1), records it if it is a root (not a branch swap). */
/* The sign change of f on one branch between (a, Ya, dYa, fa) and (b, Yb,
   dYb, fb), refined to tol: Newton with dY/dk, Brent without; br->Y is the
   branch's root at *kr. *kind: 0 a root; 1 a sign change that is no root
   (a branch swap); 2 a root without a real frequency. Every K refinement
   (the sweep's, the p-k onset's, a hump's two crossings) is this one. */
static int flt_kbracket(flt_keng *e, flt_kbr *br, double a, flutter_complex Ya, flutter_complex dYa, double fa,
                        double b, flutter_complex Yb, flutter_complex dYb, double fb, double tol, double *kr, int *kind)
{
    int st;
    flt_kbr_init(br, e, a, Ya, dYa, b, Yb, dYb);
    if (e->m->deriv)
        st = flt_knewton(br, a, fa, flt_gdk(Ya, dYa), b, fb, flt_gdk(Yb, dYb), tol, e->r->max_iter, kr);
    else
        st = flt_brent(flt_kbr_f, br, a, b, fa, fb, tol, e->r->max_iter, kr);
    if (st != FLUTTER_OK) return st;
    /* Brent's last evaluation is usually at kr; otherwise evaluate there */
    if (*kr != br->kY && (st = flt_kbr_root(br, *kr)) != FLUTTER_OK) return st;
    *kind = !flt_z_valid(br->Y) ? 2 : flt_is_root(flt_kf(e, br->Y), fa, fb) ? 0 : 1;
    return FLUTTER_OK;
}

#define FLTI_KFOUND 8
typedef struct flt_kfound {
    flt_keng *e;
    flt_cross x[FLTI_KFOUND];   /* held until the interval is known not to split */
    int n, swap, flushed;
} flt_kfound;

/* Holds a crossing of the interval; past FLTI_KFOUND they are recorded at
   once (and the interval can no longer be split). */
static void flt_kfound_add(flt_kfound *f, const flt_cross *x)
{
    int i;
    if (f->n == FLTI_KFOUND) {
        for (i = 0; i < f->n; ++i) flt_record(f->e->w, &f->x[i]);
        f->n = 0;
        f->flushed = 1;
    }
    f->x[f->n++] = *x;
}

static int flt_krefine(flt_keng *e, flt_kfound *out, int b, double k0, flutter_complex Y0, flutter_complex dY0,
                       double f0, double k1, flutter_complex Y1, flutter_complex dY1, double f1)
{
    flt_kbr br;
    flt_cross x;
    double kr, tol = e->r->tol;
    int st, pass, only_best = !e->w->want_all;
    /* A solver that wants only the lowest-speed onset refines no offset,
       and an onset after the first only to 1e-8 until it proves lower. */
    if (only_best && !(f1 > f0)) return FLUTTER_OK;
    if (only_best && e->w->have_best && tol < 1e-8) {
        /* both ends already faster than 0.999 of the best: it will prove
           lower, so refine it once, to the full tolerance */
        double lim = 1.002 / (e->w->best.speed * e->w->best.speed);
        if (!(Y0.re > lim && Y1.re > lim)) tol = 1e-8;
    }
    for (pass = 0; pass < 2; ++pass) {
        int kind;
        if ((st = flt_kbracket(e, &br, k0, Y0, dY0, f0, k1, Y1, dY1, f1, tol, &kr, &kind)) != FLUTTER_OK) return st;
        if (kind == 2) return FLUTTER_ENOCONV;
        if (kind == 1) {   /* a branch swap */
            out->swap = 1;
            return FLUTTER_OK;
        }
        if (tol == e->r->tol) break;
        if (1.0 / FLUTTER_SQRT(br.Y.re) > e->w->best.speed * (1.0 + 1e-6)) return FLUTTER_OK;
        tol = e->r->tol;
    }
    x.k = kr;
    x.speed = 1.0 / FLUTTER_SQRT(br.Y.re);
    x.freq = x.speed * kr * e->m->fscale;
    x.branch = b;
    /* Onset: g rises as k falls. Not "as the speed rises": speed = freq/k
       can turn back along a branch (the p-k method confirms the onset). */
    x.onset = f1 > f0;
    x.divergence = 0;
    flt_kfound_add(out, &x);
    return FLUTTER_OK;
}

/* A hidden pair: the extremum of f toward zero on one branch between
   (k0, Y0, dY0, f0) and (k1, Y1, dY1), f of one sign at both ends, by
   golden-section search along the branch (to 1e-10 relative in k, at most
   60 steps). *cross: it lies across zero, and (kx, fx, Yx, dYx) splits the
   hump into two sign changes, which the caller refines. The K sweep's
   intervals and the p-k sweep's steps both use it. */
static int flt_kextremum(flt_keng *e, double k0, flutter_complex Y0, flutter_complex dY0, double f0, double k1,
                         flutter_complex Yb, flutter_complex dYb, double *kx, double *fx, flutter_complex *Yx,
                         flutter_complex *dYx, int *cross)
{
    const double gr = 0.38196601125010515;
    double a = k0, b = k1, x1 = a + gr * (b - a), x2 = b - gr * (b - a), f1, f2, s = f0 < 0.0 ? 1.0 : -1.0;
    flutter_complex Y1, Y2, D1, D2;
    flt_kbr bracket, *br = &bracket;
    int it, st;
    *cross = 0;
    flt_kbr_init(br, e, k0, Y0, dY0, k1, Yb, dYb);
    if ((st = flt_kbr_f(br, x1, &f1)) != FLUTTER_OK) return st;
    Y1 = br->Y; D1 = br->dY;
    if ((st = flt_kbr_f(br, x2, &f2)) != FLUTTER_OK) return st;
    Y2 = br->Y; D2 = br->dY;
    for (it = 0; it < 60 && FLUTTER_FABS(b - a) > 1e-10 * FLUTTER_FABS(a); ++it) {
        if (s * f1 >= s * f2) {
            b = x2; x2 = x1; f2 = f1; Y2 = Y1; D2 = D1;
            x1 = a + gr * (b - a);
            if ((st = flt_kbr_f(br, x1, &f1)) != FLUTTER_OK) return st;
            Y1 = br->Y; D1 = br->dY;
        } else {
            a = x1; x1 = x2; f1 = f2; Y1 = Y2; D1 = D2;
            x2 = b - gr * (b - a);
            if ((st = flt_kbr_f(br, x2, &f2)) != FLUTTER_OK) return st;
            Y2 = br->Y; D2 = br->dY;
        }
    }
    if (s * f1 >= s * f2) { *kx = x1; *fx = f1; *Yx = Y1; *dYx = D1; }
    else { *kx = x2; *fx = f2; *Yx = Y2; *dYx = D2; }
    *cross = (*fx < 0.0) != (f0 < 0.0);
    return FLUTTER_OK;
}

/* The parabola through (x0, f0), (x1, f1), (x2, f2), x0 < x1 < x2: 1 if its
   vertex lies inside (x1, x2), with the value *fv there and the x^2
   coefficient *curv. The three-point test for an extremum inside the last
   step where no derivatives are at hand (K sweep, p-k sweep). */
static int flt_parabola_vertex(double x0, double f0, double x1, double f1, double x2, double f2, double *fv,
                               double *curv)
{
    double d1 = (f1 - f0) / (x1 - x0), d2 = (f2 - f1) / (x2 - x1), c = (d2 - d1) / (x2 - x0), xv;
    *curv = c;
    if (c == 0.0) return 0;
    xv = 0.5 * (x1 + x2) - 0.5 * d2 / c;
    if (!(xv > x1 && xv < x2)) return 0;
    *fv = f1 + (xv - x1) * (d2 + c * (xv - x2));
    return 1;
}

/* The interior critical points on (0, 1) of the cubic Hermite interpolant
   through (0, f0) and (1, f1) with slopes d0, d1 (times the interval); its
   coefficients f0 + t (d0 + t (a2 + t a3)) in *a2, *a3. */
static int flt_hermite_crit(double f0, double d0, double f1, double d1, double *a2, double *a3, double ss[2])
{
    double qa, qb, qc = d0, c[2];
    int i, nc = 0, ns = 0;
    *a2 = 3.0 * (f1 - f0) - 2.0 * d0 - d1;
    *a3 = 2.0 * (f0 - f1) + d0 + d1;
    qa = 3.0 * *a3;
    qb = 2.0 * *a2;
    if (qa == 0.0) {
        if (qb != 0.0) c[nc++] = -qc / qb;
    } else {
        double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
            double q = -0.5 * (qb + (qb >= 0.0 ? 1.0 : -1.0) * FLUTTER_SQRT(disc));
            c[nc++] = q / qa;
            if (q != 0.0) c[nc++] = qc / q;
        }
    }
    for (i = 0; i < nc; ++i)
        if (c[i] > 0.0 && c[i] < 1.0) ss[ns++] = c[i];
    return ns;
}

/* On [0, 1] with f0, f1 of one sign and slopes d0, d1 (times the interval):
   does the cubic Hermite interpolant have an interior extremum toward zero
   (a minimum of a positive f, a maximum of a negative one) no farther from
   it than the farther end? That includes a dip after a peak, where f
   leaves zero at the start and comes back inside. single: only the shape
   of one extremum (f heading for zero at the start, away at the end), the
   cheap gate of the p-k step's hump search. */
static int flt_hermite_toward(double f0, double d0, double f1, double d1, int single)
{
    double sg = f0 < 0.0 ? 1.0 : -1.0, far = FLUTTER_FABS(f0) > FLUTTER_FABS(f1) ? FLUTTER_FABS(f0) : FLUTTER_FABS(f1);
    double a2, a3, ss[2];
    int i, ns;
    if (single && (!(sg * d0 > 0.0) || !(sg * d1 < 0.0))) return 0;
    ns = flt_hermite_crit(f0, d0, f1, d1, &a2, &a3, ss);
    for (i = 0; i < ns; ++i) {
        double t = ss[i], hv = f0 + t * (d0 + t * (a2 + t * a3)), curv = 2.0 * a2 + 6.0 * a3 * t;
        if (sg * curv < 0.0 && sg * hv > -far) return 1;
    }
    return 0;
}

/* The largest value on [0, 1] of that interpolant. */
static double flt_hermite_max(double f0, double d0, double f1, double d1)
{
    double a2, a3, ss[2], mx = f0 > f1 ? f0 : f1;
    int i, ns = flt_hermite_crit(f0, d0, f1, d1, &a2, &a3, ss);
    for (i = 0; i < ns; ++i) {
        double t = ss[i], hv = f0 + t * (d0 + t * (a2 + t * a3));
        if (hv > mx) mx = hv;
    }
    return mx;
}

/* Does branch b's f, of one sign at both ends of [c, t], come back toward
   zero inside (an extremum that may cross it)? With derivatives: the cubic
   Hermite interpolant has an interior extremum no farther from zero than
   the farther end. Without: the parabola through p, c, t has its vertex
   inside, across zero or within its curvature times the step squared
   (a parabola through points h apart misplaces a narrow extremum, a hump
   mode's peak, by about that much). */
static int flt_khump_eval(const flt_keng *e, int b, int sp, int sc, int stt)
{
    flutter_complex Yc = flt_kY(e, sc)[b], Yt = flt_kY(e, stt)[b];
    double fc = flt_kf(e, Yc), ft = flt_kf(e, Yt), jc = (double)e->j[sc], jt = (double)e->j[stt];
    if (e->m->deriv) {
        double h = jt - jc;
        return flt_hermite_toward(fc, flt_kdf(e, e->k[sc], Yc, flt_kdY(e, sc)[b]) * h, ft,
                                  flt_kdf(e, e->k[stt], Yt, flt_kdY(e, stt)[b]) * h, 0);
    }
    if (sp < 0 || !flt_z_valid(flt_kY(e, sp)[b])) return 0;
    {
        double fv, curv, h = jt - jc;
        if (!flt_parabola_vertex((double)e->j[sp], flt_kf(e, flt_kY(e, sp)[b]), jc, fc, jt, ft, &fv, &curv)) return 0;
        return (fv < 0.0) != (fc < 0.0) || FLUTTER_FABS(fv) < FLUTTER_FABS(curv) * h * h;
    }
}

/* A solver that wants only the lowest-speed onset (no crossing list) need
   not look at branch b in [c, t] where its speed stays above the best onset
   found: Re Y = 1/speed^2 below (2 best)^-2 at both ends (speed = freq / k
   changes by the factor of k across the interval and the frequency
   slowly), or below 0.8 / best^2 (speed above 1.12 best) throughout by
   the cubic Hermite interpolant of Re Y with derivatives, else at both ends
   and at the vertex of the parabola through p, c and t. No crossing of that
   branch inside can be the answer. */
static int flt_kbeyond_eval(const flt_keng *e, int b, int sp, int sc, int stt)
{
    flutter_complex Yc = flt_kY(e, sc)[b], Yt = flt_kY(e, stt)[b];
    double lim, h, fv, curv;
    if (e->w->want_all || !e->w->have_best) return 0;
    lim = 1.0 / (e->w->best.speed * e->w->best.speed);
    if (Yc.re < 0.25 * lim && Yt.re < 0.25 * lim) return 1;
    if (e->m->deriv) {
        h = (double)(e->j[stt] - e->j[sc]) * e->r->log_k_step;
        return flt_hermite_max(Yc.re, flt_kdY(e, sc)[b].re * e->k[sc] * h, Yt.re,
                               flt_kdY(e, stt)[b].re * e->k[stt] * h) < 0.8 * lim;
    }
    if (sp < 0 || !(Yc.re < 0.8 * lim && Yt.re < 0.8 * lim)) return 0;
    return !flt_parabola_vertex((double)e->j[sp], flt_kY(e, sp)[b].re, (double)e->j[sc], Yc.re, (double)e->j[stt],
                                Yt.re, &fv, &curv)
           || fv < 0.8 * lim;
}

/* flt_khump_eval and flt_kbeyond_eval, once per branch and interval (the
   doubt test, the interval's refinement and the stride all ask). */
static void flt_kivl(flt_keng *e, int sc, int stt)
{
    int i;
    if (e->hump_c != e->j[sc] || e->hump_t != e->j[stt]) {
        e->hump_c = e->j[sc];
        e->hump_t = e->j[stt];
        for (i = 0; i < e->m->n; ++i) e->hump[i] = e->beyond[i] = 2;
    }
}

static int flt_khump(flt_keng *e, int b, int sp, int sc, int stt)
{
    flt_kivl(e, sc, stt);
    if (e->hump[b] == 2) e->hump[b] = (unsigned char)flt_khump_eval(e, b, sp, sc, stt);
    return e->hump[b];
}

/* A new interval [c, t]: its caches reset, and every branch's beyond test
   taken once (as the best onset stood when the interval was first seen). */
static void flt_knew_interval(flt_keng *e, int sp, int sc, int stt)
{
    int b;
    flt_kivl(e, sc, stt);
    for (b = 0; b < e->m->n; ++b) e->beyond[b] = (unsigned char)flt_kbeyond_eval(e, b, sp, sc, stt);
}

/* Branch b's cubic Hermite extrapolation in Y itself through sp and sc to
   stt: a branch nearing static divergence (frequency to 0, Y to 1/V_D^2)
   keeps Y nearly constant where X = Y / k^2 grows like 1/k^2. */
static flutter_complex flt_kpred_y(const flt_keng *e, int sp, int sc, int stt, int b)
{
    double h = (double)(e->j[sc] - e->j[sp]), u = (double)(e->j[stt] - e->j[sp]) / h, L = e->r->log_k_step;
    return flt_hermite(u, flt_kY(e, sp)[b], flt_scale(flt_kdY(e, sp)[b], h * e->k[sp] * L), flt_kY(e, sc)[b],
                       flt_scale(flt_kdY(e, sc)[b], h * e->k[sc] * L));
}

/* May the interval [c, t] hide something a finer grid would see? The
   branch assignment is doubtful where the prediction (in X, or with try_y
   also in Y) misses by 0.3 of the distance to the nearest other root
   (below 1/2 it cannot swap them); a
   crossing may hide where g comes within its own change of the available
   damping, or where g has an extremum that comes back toward it; a root
   may lose its real frequency. */
static int flt_kdoubtful(flt_keng *e, int sp, int sc, int stt, const flutter_complex *pred, int try_y)
{
    const flutter_complex *Yc = flt_kY(e, sc), *Yt = flt_kY(e, stt);
    int n = e->m->n, b, i;
    for (b = 0; b < n; ++b) {
        double sep = FLTI_HUGE, fc, ft, df;
        int vc = flt_z_valid(Yc[b]), vt = flt_z_valid(Yt[b]);
        for (i = 0; i < n; ++i) {
            double d;
            if (i == b) continue;
            d = flt_abs2(flt_sub(Yc[b], Yc[i]));
            if (d < sep) sep = d;
            d = flt_abs2(flt_sub(Yt[b], Yt[i]));
            if (d < sep) sep = d;
        }
        if (e->beyond[b]) continue;
        {
            double m = flt_abs2(flt_sub(Yt[b], pred[b])), my;
            if (m > 0.09 * sep && try_y && (my = flt_abs2(flt_sub(Yt[b], flt_kpred_y(e, sp, sc, stt, b)))) < m)
                m = my;
            if (m > 0.09 * sep) return 1;
        }
        /* near-coalescence (roots within 5 %): a branch point lies close to
           the real axis and no interpolant follows the branches across a
           coarse step; walk it on the grid */
        if (sep < 0.0025 * (flt_abs2(Yc[b]) + flt_abs2(Yt[b]))) return 1;
        if (vc != vt) return 1;
        if (!vc) continue;
        fc = flt_kf(e, Yc[b]);
        ft = flt_kf(e, Yt[b]);
        if ((fc < 0.0) != (ft < 0.0)) continue;   /* bracketed: Brent takes it */
        /* without derivatives: g within its own change of the available
           damping may hide a pair; with them the Hermite test says so */
        df = FLUTTER_FABS(ft - fc);
        if (!e->m->deriv && (FLUTTER_FABS(fc) < df || FLUTTER_FABS(ft) < df)) return 1;
        if (flt_khump(e, b, sp, sc, stt)) return 1;
    }
    return 0;
}

/* Every crossing between two accepted sweep points: sign changes refined
   (Newton with derivatives, else Brent); a hidden pair around an extremum
   located and both refined. A sign change that is a branch swap, not a
   root, in an interval longer than one grid step returns FLTI_SPLIT and
   records nothing: the sweep bisects it. */
#define FLTI_SPLIT 100

static int flt_kinterval(flt_keng *e, int sp, int sc, int stt, int may_split)
{
    flt_kfound fd;
    int b, st, i;
    fd.e = e;
    fd.n = fd.swap = fd.flushed = 0;
    for (b = 0; b < e->m->n; ++b) {
        flutter_complex Yc = flt_kY(e, sc)[b], Yt = flt_kY(e, stt)[b];
        flutter_complex z = flt_c(0.0, 0.0), dYc, dYt;
        double fc, ft;
        if (!flt_z_valid(Yc) || !flt_z_valid(Yt) || e->beyond[b]) continue;
        fc = flt_kf(e, Yc);
        ft = flt_kf(e, Yt);
        dYc = e->m->deriv ? flt_kdY(e, sc)[b] : z;
        dYt = e->m->deriv ? flt_kdY(e, stt)[b] : z;
        if ((fc < 0.0) != (ft < 0.0)) {
            if ((st = flt_krefine(e, &fd, b, e->k[sc], Yc, dYc, fc, e->k[stt], Yt, dYt, ft)) != FLUTTER_OK)
                return st;
        } else if (flt_khump(e, b, sp, sc, stt)) {
            flutter_complex Yx, dYx;
            double kx, fx;
            int cross;
            st = flt_kextremum(e, e->k[sc], Yc, dYc, fc, e->k[stt], Yt, dYt, &kx, &fx, &Yx, &dYx, &cross);
            if (st != FLUTTER_OK) return st;
            if (!cross) continue;
            if ((st = flt_krefine(e, &fd, b, e->k[sc], Yc, dYc, fc, kx, Yx, dYx, fx)) != FLUTTER_OK) return st;
            if ((st = flt_krefine(e, &fd, b, kx, Yx, dYx, fx, e->k[stt], Yt, dYt, ft)) != FLUTTER_OK) return st;
        }
    }
    if (fd.swap && may_split && !fd.flushed && e->j[stt] - e->j[sc] > 1) return FLTI_SPLIT;
    for (i = 0; i < fd.n; ++i) flt_record(e->w, &fd.x[i]);
    return FLUTTER_OK;
}

/* Tables: every grid point in order, branches by linear prediction in
   log k; row(user, j, k, Y) writes each. */
static int flt_ksweep_table(flt_keng *e, flt_krow_fn row, void *user)
{
    int n = e->m->n, j, i, st, s0 = 0, s1 = 1, s2 = 2;
    flutter_complex pred[FLTI_NMAX];
    for (j = 0; j <= e->r->k_points; ++j) {
        flutter_complex *Y = flt_kY(e, s2);
        if ((st = flt_keval(e, s2, j)) != FLUTTER_OK) return st;
        if (j == 0) {
            flt_assign(n, 0, Y, flt_kdY(e, s2));
        } else {
            const flutter_complex *c = flt_kY(e, s1), *p = flt_kY(e, s0);
            for (i = 0; i < n; ++i) pred[i] = j >= 2 ? flt_sub(flt_scale(c[i], 2.0), p[i]) : c[i];
            flt_assign(n, pred, Y, flt_kdY(e, s2));
        }
        row(user, j, e->k[s2], Y);
        i = s0; s0 = s1; s1 = s2; s2 = i;
    }
    return FLUTTER_OK;
}

/* Two roots within 5 % of each other: near-coalescence, where a branch
   point lies close to the real k axis. The derivatives there are large and
   a Hermite extrapolation overshoots; polynomial extrapolation through the
   last points, on the grid steps flt_kdoubtful then takes, follows the
   branches. */
static int flt_kclose(int n, const flutter_complex *Y)
{
    int i, q;
    for (i = 0; i < n; ++i)
        for (q = i + 1; q < n; ++q)
            if (flt_abs2(flt_sub(Y[i], Y[q])) < 0.0025 * (flt_abs2(Y[i]) + flt_abs2(Y[q]))) return 1;
    return 0;
}

/* Solvers: every FLTI_COARSE-th grid point (every 2 FLTI_COARSE-th with
   derivatives, whose Hermite prediction reaches that far), an interval bisected (down to
   one grid step) while flt_kdoubtful; pending far ends wait in slots, so
   no grid point is evaluated twice. The crossings found are those of the
   whole grid, and the hidden pairs inside its intervals. */
static int flt_ksweep(flt_keng *e)
{
    flutter_complex pred[FLTI_NMAX];
    int pend[8], hist[3], n_hist = 1, top = 0, n = e->m->n, N = e->r->k_points, b, st, i;
    int base = e->m->deriv ? 2 * FLTI_COARSE : FLTI_COARSE, stride = base;
    int free_slots[FLTI_KSLOTS - 1], n_free = 0;
    for (i = FLTI_KSLOTS - 2; i >= 1; --i) free_slots[n_free++] = i;
    hist[0] = 0;
    if ((st = flt_keval(e, 0, 0)) != FLUTTER_OK) return st;
    flt_assign(n, 0, flt_kY(e, 0), flt_kdY(e, 0));
    for (b = 0; b < n; ++b)
        if (flt_kf(e, flt_kY(e, 0)[b]) > 0.0) e->w->unstable_start = 1;
    while (e->j[hist[(n_hist - 1) % 3]] < N) {
        int sc = hist[(n_hist - 1) % 3], sp = n_hist >= 2 ? hist[(n_hist - 2) % 3] : -1, t;
        const flutter_complex *Yc = flt_kY(e, sc);
        int have_y = 0;
        if (top > 0) {
            t = pend[--top];
        } else {
            int jt = e->j[sc] + stride < N ? e->j[sc] + stride : N;
            FLUTTER_ASSERT(n_free > 0);
            t = free_slots[--n_free];
            if ((st = flt_keval(e, t, jt)) != FLUTTER_OK) return st;
        }
        if (n_hist >= 2 && e->m->deriv && !flt_kclose(n, Yc)) {
            /* cubic Hermite extrapolation through the last two points and
               their derivatives (in j: dY/dj = dY/dk k log_k_step) */
            double h = (double)(e->j[sc] - e->j[sp]), u = (double)(e->j[t] - e->j[sp]) / h;
            double kp = e->k[sp], kc = e->k[sc], kt = e->k[t], L = e->r->log_k_step;
            for (b = 0; b < n; ++b) {
                flutter_complex Xp, dXp, Xc, dXc;
                flt_kx(flt_kY(e, sp)[b], flt_kdY(e, sp)[b], kp, h * kp * L, &Xp, &dXp);
                flt_kx(Yc[b], flt_kdY(e, sc)[b], kc, h * kc * L, &Xc, &dXc);
                pred[b] = flt_scale(flt_hermite(u, Xp, dXp, Xc, dXc), kt * kt);
            }
            have_y = 1;
        } else if (n_hist >= 3) {
            /* quadratic (Lagrange) extrapolation through the last three points */
            int sq = hist[(n_hist - 3) % 3];
            double x0 = (double)e->j[sq], x1 = (double)e->j[sp], x2 = (double)e->j[sc], x = (double)e->j[t];
            double l0 = (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2));
            double l1 = (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2));
            double l2 = (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
            for (b = 0; b < n; ++b)
                pred[b] = flt_add(flt_add(flt_scale(flt_kY(e, sq)[b], l0), flt_scale(flt_kY(e, sp)[b], l1)),
                                  flt_scale(Yc[b], l2));
        } else if (n_hist == 2) {
            double u = (double)(e->j[t] - e->j[sc]) / (double)(e->j[sc] - e->j[sp]);
            for (b = 0; b < n; ++b) pred[b] = flt_add(Yc[b], flt_scale(flt_sub(Yc[b], flt_kY(e, sp)[b]), u));
        } else if (e->m->deriv) {
            /* first order in X = Y / k^2 */
            double kc = e->k[sc], kt = e->k[t];
            for (b = 0; b < n; ++b) {
                flutter_complex X, dX;
                flt_kx(Yc[b], flt_kdY(e, sc)[b], kc, kt - kc, &X, &dX);
                pred[b] = flt_scale(flt_add(X, dX), kt * kt);
            }
        } else {
            /* constant X = Y / k^2: a mode of constant frequency */
            double q = e->k[t] / e->k[sc];
            for (b = 0; b < n; ++b) pred[b] = flt_scale(Yc[b], q * q);
        }
        flt_assign(n, pred, flt_kY(e, t), flt_kdY(e, t));
        flt_knew_interval(e, sp, sc, t);
        if (e->j[t] - e->j[sc] > 1 && top < 6 && n_free > 0 && flt_kdoubtful(e, sp, sc, t, pred, have_y)) {
            int m = free_slots[--n_free];
            pend[top++] = t;
            if ((st = flt_keval(e, m, (e->j[sc] + e->j[t]) / 2)) != FLUTTER_OK) return st;
            pend[top++] = m;
            continue;
        }
        st = flt_kinterval(e, sp, sc, t, top < 6 && n_free > 0);
        if (st == FLTI_SPLIT) {
            int m = free_slots[--n_free];
            pend[top++] = t;
            if ((st = flt_keval(e, m, (e->j[sc] + e->j[t]) / 2)) != FLUTTER_OK) return st;
            pend[top++] = m;
            continue;
        }
        if (st != FLUTTER_OK) return st;
        /* every branch beyond the best onset: the next stride may be twice
           as long (a lower onset would have to come back below 1.12 best
           speed within it); else back to the first */
        for (b = 0; b < n && e->beyond[b]; ++b) {}
        stride = b < n ? base : (2 * stride < 2 * base ? 2 * stride : 2 * base);
        /* the history ring: the oldest point's slot is freed */
        if (n_hist >= 3) free_slots[n_free++] = hist[n_hist % 3];
        hist[n_hist % 3] = t;
        ++n_hist;
    }
    return FLUTTER_OK;
}

/* Runs the solver sweep of a model into w (the workspace holds
   FLTI_KSLOTS * n roots, twice that with derivatives). */
static int flt_k_solve(const flt_kmodel *m, const flt_opts *r, flt_sink *w, flutter_complex *ws)
{
    flt_keng e;
    e.m = m;
    e.r = r;
    e.w = w;
    e.ws = ws;
    e.stride = m->deriv ? 2 * m->n : m->n;
    e.hump_c = e.hump_t = -1;
    return flt_ksweep(&e);
}

static int flt_k_table(const flt_kmodel *m, const flt_opts *r, flutter_complex *ws, flt_krow_fn row, void *user)
{
    flt_keng e;
    flt_sink w;
    flt_sink_init(&w);
    e.m = m;
    e.r = r;
    e.w = &w;
    e.ws = ws;
    e.stride = m->deriv ? 2 * m->n : m->n;
    e.hump_c = e.hump_t = -1;
    return flt_ksweep_table(&e, row, user);
}

/* A V-g table call: *count rows (k_points + 1), the count alone without
   rows, ESIZE for too few; every grid point in order (no derivatives),
   row(user, ...) writing each. */
static int flt_vg_run(flt_kmodel *km, const flt_opts *r, flutter_complex *ws, flt_krow_fn row, void *user,
                      int have_rows, int capacity, int *count)
{
    *count = r->k_points + 1;
    if (!have_rows) return FLUTTER_OK;
    if (capacity < r->k_points + 1) return FLUTTER_ESIZE;
    km->deriv = 0;
    return flt_k_table(km, r, ws, row, user);
}

/* ------------------------------------------------------------------------ */
/* The p-k engine                                                           */
/* ------------------------------------------------------------------------ */
/* Every p-k method is a model that gives, at a speed u in its own unit and
   a reduced frequency k, the n roots p = s b / U (Im p >= 0) of its
   determinant with the aerodynamics frozen at k (and, for MAC tracking, the
   eigenvector of one root; where the model has them, the taken root's
   derivatives). A mode is a fixed point k = Im p. One mode iteration
   (Halley's step on k with derivatives, a secant without; the aperiodic-
   root shortcut at the aerodynamics' floor; a bracketed fallback) and one
   speed sweep (steps sized by the prediction's miss, modes followed by
   continuity of s = u p, never two on one root, MAC where the model has
   vectors, the K-method's onset as the target where K branches are cheap,
   every decay sign change refined and checked) serve every model. */
typedef int (*flt_pkroots_fn)(const void *model, double u, double k, flutter_complex *p, double *aux);
typedef int (*flt_pkdroots_fn)(const void *model, const double *aux, int i, flutter_complex *d);
#define FLTI_PKAUX 32   /* doubles a model keeps from its roots for their derivatives */
typedef int (*flt_pkvec_fn)(const void *model, double u, double k, flutter_complex p, flutter_complex *v);
typedef int (*flt_pknear_fn)(const void *model, double u, double k, flutter_complex *p, flutter_complex *v);

/* Mode shapes kept for the MAC check: single precision is plenty for a
   correlation and halves the two n x n sets the sweep holds. */
typedef struct flt_fvec { float re, im; } flt_fvec;

typedef struct flt_pkmodel {
    const void *model;
    flt_pkroots_fn roots;   /* all n roots at (u, k); with aux (not NULL) what droots needs */
    flt_pkdroots_fn droots; /* NULL, or root i's dp/dk at fixed u, dp/du at fixed k and d2p/dk2
                               into d[0..2] from the aux of its roots call (ENOCONV: none there) */
    flt_pkvec_fn vec;       /* NULL: continuity of the roots alone */
    flt_pknear_fn near;     /* the one root nearest *p and its shape from the start shape v (inverse
                               iteration), or NULL; ENOCONV sends the caller to roots */
    int n;
    double uref;            /* the sweep's speed unit: u = V uref */
    double kfloor;          /* the aerodynamics' lowest k */
    const double *wn;       /* wind-off natural frequencies, rising, as k u: p = i wn / u */
    const flt_kmodel *km;   /* the same system as a K-method model: an onset is its crossing */
    double fscale;          /* freq = u Im p fscale, decay = u Re p fscale */
} flt_pkmodel;

/* The root to take among n: the rank-th by Im p (rank >= 0), or the one
   nearest cur that no other mode holds (within 1e-6 of a root in avoid). */
static int flt_pk_pick(int n, const flutter_complex *p, int rank, flutter_complex cur,
                       const flutter_complex *avoid, int navoid)
{
    int i, q, pick = -1;
    if (rank >= 0) {
        int used[FLTI_NMAX], t;
        for (i = 0; i < n; ++i) used[i] = 0;
        for (t = 0; t <= rank && t < n; ++t) {
            int bi = -1;
            for (i = 0; i < n; ++i)
                if (!used[i] && (bi < 0 || p[i].im < p[bi].im)) bi = i;
            if (bi < 0) break;
            used[bi] = 1;
            pick = bi;
        }
        return pick;
    }
    {
        double best = FLTI_HUGE;
        for (i = 0; i < n; ++i) {
            double d = flt_abs2(flt_sub(p[i], cur));
            for (q = 0; q < navoid; ++q)
                if (flt_abs(flt_sub(p[i], avoid[q])) <= 1e-6 * flt_abs(avoid[q])) break;
            if (q < navoid) continue;
            if (!(d >= best)) { best = d; pick = i; }
        }
    }
    return pick;
}

typedef struct flt_pkctx {
    const flt_pkmodel *m;
    double u;
    int rank, navoid, evals;
    const flutter_complex *avoid;
    flutter_complex guess, p, dp, dpu, dpp;   /* dp/dk, dp/du and d2p/dk2 of p, where have_dp */
    int have_dp;
    flutter_complex *vec;   /* the mode's shape, or NULL */
    int vec_ok;             /* vec belongs to p */
} flt_pkctx;

/* The mode's root at k (stored in c->p): by the model's targeted inverse
   iteration where the mode has a shape to start from, else from all n roots. */
static int flt_pk_at(flt_pkctx *c, double k, flutter_complex cur)
{
    flutter_complex roots[FLTI_NMAX], d[3];
    double kq = k < c->m->kfloor ? c->m->kfloor : k, aux[FLTI_PKAUX];
    int st, i, want_dp = c->m->droots && k >= c->m->kfloor;
    c->have_dp = 0;
    if (c->vec && c->m->near && c->rank < 0 && c->navoid == 0) {
        flutter_complex pn = cur;
        st = c->m->near(c->m->model, c->u, kq, &pn, c->vec);
        ++c->evals;
        if (st == FLUTTER_OK && flt_cfinite(pn)) {
            c->p = pn;
            c->vec_ok = 1;
            return FLUTTER_OK;
        }
        if (st != FLUTTER_ENOCONV) return st;
    }
    c->vec_ok = 0;
    st = c->m->roots(c->m->model, c->u, kq, roots, want_dp ? aux : 0);
    ++c->evals;
    if (st != FLUTTER_OK) return st;
    i = flt_pk_pick(c->m->n, roots, c->rank, cur, c->avoid, c->navoid);
    if (i < 0) return FLUTTER_ENOCONV;
    c->p = roots[i];
    if (want_dp && c->m->droots(c->m->model, aux, i, d) == FLUTTER_OK) {
        c->dp = d[0];
        c->dpu = d[1];
        c->dpp = d[2];
        c->have_dp = 1;
    }
    return flt_cfinite(c->p) ? FLUTTER_OK : FLUTTER_ENOCONV;
}

/* h(k) = Im p(k) - k, the root nearest a fixed guess: what the fallback brackets */
static int flt_pk_h(void *user, double k, double *fx)
{
    flt_pkctx *c = (flt_pkctx *)user;
    int st = flt_pk_at(c, k, c->guess);
    if (st != FLUTTER_OK) return st;
    *fx = c->p.im - k;
    return FLUTTER_OK;
}

/* The p-k iteration's next k for the fixed point k = F(k), F(k) = kn:
   with F'(k) (fd, a model with dp/dk) Newton's step on h(k) = F(k) - k,
   and with F''(k) too (fdd) Halley's, dh = dk / (1 + dk h'' / (2 h')),
   cubic; without, a secant step on h once two iterates exist (the plain
   step converges linearly, 10 to 20 steps to 1e-12, and crawls where F'
   is near 1; the secant takes 4 to 6, Newton 2 to 3, Halley 1 to 2); the
   plain step where either would leave the neighbourhood. *to_floor:
   Newton's or the secant's step puts the fixed point at or below twice
   the aerodynamics' floor, where an aperiodic root's k = 0 lies. *est:
   the error of Halley's step, about the square of its second-order term
   over the step, (dh - dk)^2 / dk, times 10 for the unknown third
   derivative (FLTI_HUGE where no Halley step was taken). */
static double flt_pk_next_k(int it, double k, double kn, const double *fd, const double *fdd, double kfloor,
                            double *kprev, double *hprev, int *to_floor, double *est)
{
    double hk = kn - k, knext = kn, ks = 0.0;
    int have = 0;
    *to_floor = 0;
    *est = FLTI_HUGE;
    if (fd) {
        if (*fd != 1.0) { ks = k - hk / (*fd - 1.0); have = 1; }
    } else if (it > 1 && hk != *hprev) {
        ks = k - hk * (k - *kprev) / (hk - *hprev);
        have = 1;
    }
    if (have) {
        *to_floor = ks <= 2.0 * kfloor;
        if (ks > 0.0 && FLUTTER_FABS(ks - kn) <= 0.5 * (FLUTTER_FABS(k) + FLUTTER_FABS(kn))) {
            double dk = ks - k, hh;
            knext = ks;
            if (fd && fdd && dk != 0.0) {
                hh = 1.0 + 0.5 * dk * *fdd / (*fd - 1.0);
                if (hh >= 0.5 && hh <= 2.0 && k + dk / hh > 0.0) {
                    double dh = dk / hh;
                    *est = 10.0 * (dh - dk) * (dh - dk) / FLUTTER_FABS(dk);
                    knext = k + dh;
                }
            }
        }
    }
    *kprev = k;
    *hprev = hk;
    return knext;
}

/* One mode iterated to k = Im p from the guess p0: the root of the given
   rank, or (rank < 0) the root nearest the last iterate that no mode in
   avoid holds. At most max_iter root evaluations: half for Halley's or
   secant steps, the rest for a bracketed zero of Im p(k) - k where they
   stall. */
static int flt_pk_shape(flt_pkctx *c, double k, flutter_complex p)
{
    if (!c->vec || c->vec_ok || !c->m->vec) return FLUTTER_OK;
    return c->m->vec(c->m->model, c->u, k < c->m->kfloor ? c->m->kfloor : k, p, c->vec);
}

/* ds/du of the mode (s = u p) along its fixed point k = Im p, from the last
   evaluation's partials: dk/du = Im p_u / (1 - Im p_k), dp/du = p_u + p_k
   dk/du; NaN without them (the sweep then extrapolates without slopes). */
static void flt_pk_slope(const flt_pkctx *c, flutter_complex p, flutter_complex *dsdu)
{
    double den = 1.0 - c->dp.im;
    if (!dsdu) return;
    *dsdu = flt_c(flt_nan(), 0.0);
    if (c->have_dp && den != 0.0) {
        flutter_complex dpdu = flt_add(c->dpu, flt_scale(c->dp, c->dpu.im / den));
        *dsdu = flt_add(p, flt_scale(dpdu, c->u));
    }
}

/* A mode's fixed point: p, its slope ds/du (flt_pk_slope), the root
   evaluations it took, and whether it meets the options' tolerance (exact)
   as well as the tolerance it was asked for. */
typedef struct flt_pkres {
    flutter_complex p, dsdu;
    int iterations, exact;
} flt_pkres;

static int flt_pk_done(flt_pkctx *c, flt_pkres *res, flutter_complex p, int it, double k, int exact)
{
    res->p = p;
    res->iterations = it;
    res->exact = exact;
    flt_pk_slope(c, p, &res->dsdu);
    return flt_pk_shape(c, k, p);
}

static int flt_pk_mode(const flt_pkmodel *m, const flt_opts *r, double tol, double u, int rank, flutter_complex p0,
                       const flutter_complex *avoid, int navoid, flutter_complex *vec, flt_pkres *res)
{
    flt_pkctx c;
    flutter_complex cur = p0;
    double k = p0.im > 0.0 ? p0.im : 0.0, kprev = 0.0, hprev = 0.0;
    int it, st, cap = r->max_iter / 2 > 0 ? r->max_iter / 2 : 1;
    c.m = m; c.u = u; c.rank = rank; c.avoid = avoid; c.navoid = navoid; c.evals = 0; c.guess = p0;
    c.vec = vec; c.vec_ok = 0; c.dp = c.dpu = c.dpp = flt_c(0.0, 0.0); c.have_dp = 0;
    for (it = 1; it <= cap; ++it) {
        double kn, fd, fdd, knext, est;
        int to_floor;
        if ((st = flt_pk_at(&c, k, cur)) != FLUTTER_OK) return st;
        kn = c.p.im;
        cur = c.p;
        if (FLUTTER_FABS(kn - k) <= tol * FLUTTER_FABS(kn) || kn == k || (k <= m->kfloor && kn <= m->kfloor)) {
            int floor = k <= m->kfloor && kn <= m->kfloor;
            return flt_pk_done(&c, res, floor ? flt_c(cur.re, 0.0) : cur, it, k,
                               floor || FLUTTER_FABS(kn - k) <= r->tol * FLUTTER_FABS(kn));
        }
        fd = c.dp.im;
        fdd = c.dpp.im;
        knext = flt_pk_next_k(it, k, kn, c.have_dp ? &fd : 0, c.have_dp ? &fdd : 0, m->kfloor, &kprev, &hprev,
                              &to_floor, &est);
        if (navoid == 0 && est <= tol * knext) {
            /* Halley's step within the tolerance: the root's second-order
               value at knext is the answer, without evaluating there (not
               while avoiding other modes' roots, which are told apart
               only where they were evaluated) */
            double dh = knext - k;
            c.dp = flt_add(c.dp, flt_scale(c.dpp, dh));   /* the slope at knext */
            return flt_pk_done(&c, res, flt_add(cur, flt_scale(flt_add(c.dp, flt_scale(c.dpp, -0.5 * dh)), dh)),
                               it, knext, est <= r->tol * knext);
        }
        k = knext;
        if (to_floor && kn <= 1e-2 * flt_abs(cur) && it < r->max_iter) {
            /* A nearly real root heading for k = 0, an aperiodic root's
               fixed point, which may repel (Im p(k) > k for every small k):
               the iterates would creep away from it. A root still real to
               1e-3 at the floor is aperiodic to the model's resolution:
               take it, with Im p = 0. (Looked at once the step puts the
               fixed point there and the root is real to 1e-2.) */
            if ((st = flt_pk_at(&c, m->kfloor, cur)) != FLUTTER_OK) return st;
            if (FLUTTER_FABS(c.p.im) <= 1e-3 * flt_abs(c.p))
                return flt_pk_done(&c, res, flt_c(c.p.re, 0.0), it + 1, m->kfloor, 1);
        }
    }
    {
        /* Where F(k) = Im p(k) has slope near or above 1 the iteration
           crawls or runs away; bracket a zero of h = F(k) - k on a
           geometric grid around the start (k0 10^(j/6 - 3), j = 0..24: six
           points a decade from 1e-3 k0 to 10 k0), the sign change nearest
           the start (j = 18), and take Brent's root: with the rest of
           max_iter after the grid and the final evaluation, so the cap holds. */
        enum { NGRID = 25, JSTART = 18 };
        double k0 = p0.im > 0.0 ? p0.im : 1e-3, kl = 0.0, hl = 0.0, ka = 0.0, kb = 0.0, ha = 0.0, hb = 0.0, kr;
        int j, best = NGRID, brent_cap = r->max_iter - cap - (NGRID + 1), used = c.evals;
        if (brent_cap < 1) return FLUTTER_ENOCONV;
        c.rank = rank >= 0 ? rank : -1;
        c.vec = 0;   /* from a fixed guess, not a shape: all roots */
        for (j = 0; j < NGRID; ++j) {
            double kk = k0 * FLUTTER_POW(10.0, -3.0 + (double)j / 6.0), hk;
            if ((st = flt_pk_h(&c, kk, &hk)) != FLUTTER_OK) return st;
            if (j > 0 && (hk < 0.0) != (hl < 0.0)) {
                int d = j - JSTART >= 0 ? j - JSTART : JSTART - j;   /* |ln(kk/k0)| in sixths of a decade */
                if (d < best) { best = d; ka = kl; kb = kk; ha = hl; hb = hk; }
            }
            kl = kk;
            hl = hk;
        }
        if (best == NGRID) return FLUTTER_ENOCONV;
        st = flt_brent(flt_pk_h, &c, ka, kb, ha, hb, tol, brent_cap, &kr);
        if (st != FLUTTER_OK) return st;
        if ((st = flt_pk_h(&c, kr, &hl)) != FLUTTER_OK) return st;
        c.vec = vec;
        c.vec_ok = 0;
        return flt_pk_done(&c, res, c.p, cap + c.evals - used, kr, tol <= r->tol);
    }
}

/* A mode at a sweep point: to loose in k, then to the tolerance where its
   decay is within 10 loose (at least 1e-5) of zero relative to |p|, so
   that its sign is known. */
static int flt_pk_mode_signed(const flt_pkmodel *m, const flt_opts *r, double loose, double u, int rank,
                              flutter_complex p0, flutter_complex *vec, flt_pkres *res)
{
    double zero = loose > 1e-6 ? 100.0 * loose * loose : 1e-10;
    int st = flt_pk_mode(m, r, loose, u, rank, p0, 0, 0, vec, res);
    if (st == FLUTTER_OK && !res->exact && res->p.re * res->p.re <= zero * flt_abs2(res->p))
        st = flt_pk_mode(m, r, r->tol, u, rank, res->p, 0, 0, vec, res);
    return st;
}

/* The squared distance from z[i] to the nearest other of n roots. */
static double flt_pk_sep2(int n, const flutter_complex *z, int i)
{
    double sep = FLTI_HUGE;
    int q;
    for (q = 0; q < n; ++q) {
        double d = q == i ? FLTI_HUGE : flt_abs2(flt_sub(z[i], z[q]));
        if (d < sep) sep = d;
    }
    return sep;
}

/* Two modes on one root (s within 1e-7 relative). */
static int flt_pk_same(flutter_complex a, flutter_complex b)
{
    return flt_abs(flt_sub(a, b)) <= 1e-7 * (flt_abs(a) + flt_abs(b));
}

/* Every mode at one speed u, as flutter_pk and flutter_modal_pk give them:
   each from its wind-off frequency, the root of its rank; a mode whose rank
   met an earlier mode's fixed point takes another, so no two share a root.
   modes[i]: freq = u Im p fscale, decay = u Re p fscale, k = Im p, sorted
   by frequency. */
static int flt_pk_at_speed(const flt_pkmodel *m, const flt_opts *r, double u, flutter_mode *modes)
{
    flutter_complex p[FLTI_NMAX];
    flt_pkres x;
    int n = m->n, st, i, j, it;
    for (i = 0; i < n; ++i) {
        flutter_complex p0 = flt_c(0.0, m->wn[i] / u);
        if ((st = flt_pk_mode(m, r, r->tol, u, i, p0, 0, 0, 0, &x)) != FLUTTER_OK) return st;
        p[i] = x.p;
        for (j = 0; j < i; ++j)
            if (flt_pk_same(p[i], p[j])) break;
        if (j < i && (st = flt_pk_mode(m, r, r->tol, u, -1, p0, p, i, 0, &x)) != FLUTTER_OK) return st;
        p[i] = x.p;
        it = x.iterations;
        modes[i].freq = u * p[i].im * m->fscale;
        modes[i].decay = u * p[i].re * m->fscale;
        modes[i].k = p[i].im;
        modes[i].iterations = it;
    }
    for (i = 1; i < n; ++i) {
        flutter_mode t = modes[i];
        for (j = i; j > 0 && modes[j - 1].freq > t.freq; --j) modes[j] = modes[j - 1];
        modes[j] = t;
    }
    return FLUTTER_OK;
}

/* Every mode at speed u from its guess g[i] (as s = u p) and, with shapes,
   its shape vc[i] at the last speed (into vt[i]): the mode that came from
   farther gives a shared root up and takes the nearest other. z[i] = u p on
   return; *shared if two modes still hold one root. Each mode to loose in
   k (the tolerance for a table row, 1e-6 for a sweep point, 1e-4 where a
   sweep ends) but to the tolerance where its decay is within 10 loose of zero (relative to |p|) or
   two modes are within 10 loose (at least 1e-4) of one root. */
static void flt_fvec_get(int n, const flt_fvec *f, flutter_complex *v)
{
    int i;
    for (i = 0; i < n; ++i) v[i] = flt_c((double)f[i].re, (double)f[i].im);
}

static void flt_fvec_put(int n, const flutter_complex *v, flt_fvec *f)
{
    int i;
    for (i = 0; i < n; ++i) {
        f[i].re = (float)v[i].re;
        f[i].im = (float)v[i].im;
    }
}

static int flt_pk_trial(const flt_pkmodel *m, const flt_opts *r, double u, const flutter_complex *g, double loose,
                        const flt_fvec *vc, flt_fvec *vt, flutter_complex *z, flutter_complex *dz, int *it,
                        int *shared)
{
    flutter_complex others[FLTI_NMAX], v[FLTI_NMAX], *pv = vc ? v : 0, dzs[FLTI_NMAX];
    flt_pkres x;
    double near = loose > 1e-5 ? 10.0 * loose : 1e-4;
    int n = m->n, i, q, st, pass, exact[FLTI_NMAX];
    if (loose < r->tol) loose = r->tol;
    *shared = 0;
    for (i = 0; i < n; ++i) {
        if (vc) flt_fvec_get(n, &vc[i * n], v);
        if ((st = flt_pk_mode_signed(m, r, loose, u, -1, flt_scale(g[i], 1.0 / u), pv, &x)) != FLUTTER_OK) return st;
        z[i] = flt_scale(x.p, u);
        dzs[i] = x.dsdu;
        it[i] = x.iterations;
        exact[i] = x.exact;
        if (vc) flt_fvec_put(n, v, &vt[i * n]);
    }
    for (i = 0; i < n; ++i) {
        int close = 0;
        if (exact[i]) continue;
        for (q = 0; q < n && !close; ++q)
            close = q != i && flt_abs(flt_sub(z[i], z[q])) <= near * (flt_abs(z[i]) + flt_abs(z[q]));
        if (!close) continue;
        if (vc) flt_fvec_get(n, &vt[i * n], v);
        st = flt_pk_mode(m, r, r->tol, u, -1, flt_scale(z[i], 1.0 / u), 0, 0, pv, &x);
        if (st != FLUTTER_OK) return st;
        z[i] = flt_scale(x.p, u);
        dzs[i] = x.dsdu;
        it[i] = x.iterations;
        exact[i] = 1;
        if (vc) flt_fvec_put(n, v, &vt[i * n]);
    }
    for (pass = 0; pass < 2; ++pass) {
        int again = 0;
        for (i = 0; i < n; ++i)
            for (q = i + 1; q < n; ++q) {
                int lose, e, no = 0;
                if (!flt_pk_same(z[i], z[q])) continue;
                lose = flt_abs(flt_sub(g[i], z[i])) >= flt_abs(flt_sub(g[q], z[q])) ? i : q;
                for (e = 0; e < n; ++e)
                    if (e != lose) others[no++] = flt_scale(z[e], 1.0 / u);
                st = flt_pk_mode(m, r, r->tol, u, -1, flt_scale(g[lose], 1.0 / u), others, no, pv, &x);
                if (st == FLUTTER_ENOCONV) { *shared = 1; continue; }
                if (st != FLUTTER_OK) return st;
                z[lose] = flt_scale(x.p, u);
                dzs[lose] = x.dsdu;
                it[lose] = x.iterations;
                if (vc) flt_fvec_put(n, v, &vt[lose * n]);
                again = 1;
            }
        if (!again) break;
    }
    for (i = 0; i < n; ++i)
        for (q = i + 1; q < n; ++q)
            if (flt_pk_same(z[i], z[q])) *shared = 1;
    if (dz)
        for (i = 0; i < n; ++i) dz[i] = dzs[i];
    return FLUTTER_OK;
}

/* Is the speed step from c to t doubtful? Two modes on one root; a mode
   whose new root misses its prediction by 0.3 of the distance to the
   nearest other mode; a decay that may cross zero and come back inside the
   step: the parabola through the last three points peaks across zero in
   it or, with two points only, the decay rises to within its own change
   of zero. (zp NULL at the start.) */
static int flt_pk_doubtful(int n, const flutter_complex *zp, double up, const flutter_complex *zc, double uc,
                           const flutter_complex *zt, double ut, const flutter_complex *pred, int shared,
                           double *worst)
{
    int i, doubt = shared;
    *worst = 0.0;
    for (i = 0; i < n; ++i) {
        double sep = flt_pk_sep2(n, zc, i), dc = zc[i].re, dt = zt[i].re, miss, s1 = flt_pk_sep2(n, zt, i);
        if (s1 < sep) sep = s1;
        miss = flt_abs2(flt_sub(zt[i], pred[i]));
        if (miss > *worst * sep) *worst = sep > 0.0 ? miss / sep : FLTI_HUGE;
        if (miss > 0.09 * sep) doubt = 1;
        if ((dc < 0.0) != (dt < 0.0)) continue;         /* bracketed */
        if (!zp) {
            if (dt > dc && FLUTTER_FABS(dt) < dt - dc) doubt = 1;
        } else {
            double fv, curv;
            if (flt_parabola_vertex(up, zp[i].re, uc, dc, ut, dt, &fv, &curv) && (fv < 0.0) != (dc < 0.0)) doubt = 1;
        }
    }
    return doubt;
}

/* The next speed step, in grid steps, from a step of span grid steps
   whose prediction (of order 4, the Hermite, or 2, the tangent; 0 the
   line) missed by sqrt(worst) of the separation, the miss growing as the
   span^order: a step grown for a miss of 0.1 (a third of the doubt's
   bound), at most twofold up to 2 FLTI_COARSE; one shrunk (doubtful) for
   0.15, to between 0.2 and 0.7 of the span. The line's steps halve and
   double. */
static int flt_pk_next_step(int order, double worst, double span, int step, int doubtful)
{
    double f;
    int next;
    if (order == 0 || (doubtful && !(worst > 0.09))) {
        if (doubtful) return step / 2 > 1 ? step / 2 : 1;
        return 2 * step < FLTI_COARSE ? 2 * step : FLTI_COARSE;
    }
    f = worst > 0.0 ? FLUTTER_SQRT(FLUTTER_SQRT((doubtful ? 0.0225 : 0.01) / worst)) : 4.0;   /* (aim / miss)^(1/2) */
    if (order == 4) f = FLUTTER_SQRT(f);
    if (doubtful) f = f < 0.2 ? 0.2 : f > 0.7 ? 0.7 : f;
    else f = f < 0.5 ? 0.5 : f > 2.0 ? 2.0 : f;
    next = (int)(span * f);
    return next < 1 ? 1 : next > 2 * FLTI_COARSE ? 2 * FLTI_COARSE : next;
}

/* Modal assurance criterion |u^H v|^2 / (|u|^2 |v|^2) of two kept shapes. */
static double flt_fmac(int n, const flt_fvec *u, const flt_fvec *v)
{
    double dr = 0.0, di = 0.0, uu = 0.0, vv = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        double ur = (double)u[i].re, ui = (double)u[i].im, vr = (double)v[i].re, vi = (double)v[i].im;
        dr += ur * vr + ui * vi;
        di += ur * vi - ui * vr;
        uu += ur * ur + ui * ui;
        vv += vr * vr + vi * vi;
    }
    return uu > 0.0 && vv > 0.0 ? (dr * dr + di * di) / (uu * vv) : 0.0;
}

/* The MAC check: relabel where another mode's new shape correlates clearly
   better with this mode's last shape. vc, vt: n shapes of n entries. */
static void flt_pk_mac(int n, const flt_fvec *vc, flutter_complex *zt, flutter_complex *dzt, flt_fvec *vt)
{
    int i, q, e;
    for (i = 0; i < n; ++i) {
        double self = flt_fmac(n, &vc[i * n], &vt[i * n]);
        for (q = i + 1; q < n; ++q) {
            double cross1 = flt_fmac(n, &vc[i * n], &vt[q * n]);
            double cross2 = flt_fmac(n, &vc[q * n], &vt[i * n]);
            double other = flt_fmac(n, &vc[q * n], &vt[q * n]);
            if (cross1 + cross2 > self + other + 0.5) {
                flutter_complex t = zt[i];
                zt[i] = zt[q];
                zt[q] = t;
                t = dzt[i];
                dzt[i] = dzt[q];
                dzt[q] = t;
                for (e = 0; e < n; ++e) {
                    flt_fvec tv = vt[i * n + e];
                    vt[i * n + e] = vt[q * n + e];
                    vt[q * n + e] = tv;
                }
                self = flt_fmac(n, &vc[i * n], &vt[i * n]);
            }
        }
    }
}

/* Decay of one mode along a speed bracket, started from the straight line
   between the ends' roots (as s = u p). */
typedef struct flt_pkbr {
    const flt_pkmodel *m;
    const flt_opts *r;
    double u0, u1;
    flutter_complex z0, z1, p;
} flt_pkbr;

static int flt_pkbr_decay(void *user, double u, double *fx)
{
    flt_pkbr *b = (flt_pkbr *)user;
    double t = (u - b->u0) / (b->u1 - b->u0);
    flutter_complex zg = flt_add(b->z0, flt_scale(flt_sub(b->z1, b->z0), t));
    flt_pkres x;
    int st = flt_pk_mode(b->m, b->r, b->r->tol, u, -1, flt_scale(zg, 1.0 / u), 0, 0, 0, &x);
    if (st != FLUTTER_OK) return st;
    b->p = x.p;
    *fx = u * b->p.re;
    return FLUTTER_OK;
}

/* At the p-k flutter point p = ik, which is the K-method's crossing of the
   available damping. Once the speed sweep brackets a mode between (uc, kc)
   and (ut, kt), the K branch whose speed at each end is nearest the sweep's
   finds what the step holds with one root per step instead of a p-k
   iteration per step: where g crosses the available damping on it (the
   decay changed sign), that crossing (*nx = 1); with hidden set, where it
   does not but an extremum of g crosses (a hump inside the step), both
   crossings in speed order, the first an onset (*nx = 2). A point counts
   only if it is a root whose speed lies in the step; *nx = 0 otherwise, and
   the caller refines on the speed. */
static int flt_pk_kcross(flt_keng *e, flt_kbr *br, double a, flutter_complex Ya, flutter_complex dYa, double fa,
                         double b, flutter_complex Yb, flutter_complex dYb, double fb, double lo, double hi,
                         double fscale, flt_cross *x, int *ok)
{
    double kr, V;
    int st, kind;
    *ok = 0;
    if ((st = flt_kbracket(e, br, a, Ya, dYa, fa, b, Yb, dYb, fb, e->r->tol, &kr, &kind)) != FLUTTER_OK) return st;
    if (kind != 0) return FLUTTER_OK;
    V = 1.0 / FLUTTER_SQRT(br->Y.re);
    if (!(V >= lo * (1.0 - 1e-9)) || !(V <= hi * (1.0 + 1e-9))) return FLUTTER_OK;
    x->speed = V;
    x->k = kr;
    x->freq = V * kr * fscale;
    x->divergence = 0;
    *ok = 1;
    return FLUTTER_OK;
}

FLTI_NOINLINE static int flt_pk_kstep(const flt_pkmodel *m, const flt_opts *r, double uc, double kc, double ut,
                                      double kt, int hidden, flt_cross x[2], int *nx)
{
    const flt_kmodel *km = m->km;
    flutter_complex Y0[FLTI_NMAX], Y1[FLTI_NMAX], dY0[FLTI_NMAX], dY1[FLTI_NMAX], ws[2 * FLTI_NMAX], Yx, dYx;
    flt_keng e;
    flt_sink w;
    flt_kbr br;
    double f0, f1, fx, kx, lo = uc < ut ? uc : ut, hi = uc < ut ? ut : uc, best0 = FLTI_HUGE, best1 = FLTI_HUGE;
    int st, i, i0 = -1, i1 = -1, ok;
    *nx = 0;
    if (!km || !(kc > 0.0) || !(kt > 0.0) || kc == kt) return FLUTTER_OK;
    if ((st = km->roots(km->model, kc, Y0, km->deriv ? dY0 : 0)) != FLUTTER_OK) return st;
    if ((st = km->roots(km->model, kt, Y1, km->deriv ? dY1 : 0)) != FLUTTER_OK) return st;
    for (i = 0; i < km->n; ++i) {
        double d0 = FLUTTER_FABS(Y0[i].re - 1.0 / (uc * uc)), d1 = FLUTTER_FABS(Y1[i].re - 1.0 / (ut * ut));
        if (flt_z_valid(Y0[i]) && d0 < best0) { best0 = d0; i0 = i; }
        if (flt_z_valid(Y1[i]) && d1 < best1) { best1 = d1; i1 = i; }
    }
    if (i0 < 0 || i1 < 0) return FLUTTER_OK;
    /* an engine whose every slot is the one buffer ws (stride 0): roots at
       ws, derivatives at ws + n */
    flt_sink_init(&w);
    e.m = km; e.r = r; e.w = &w; e.ws = ws; e.stride = 0;
    e.hump_c = e.hump_t = -1;
    f0 = flt_kf(&e, Y0[i0]);
    f1 = flt_kf(&e, Y1[i1]);
    if (!km->deriv) dY0[i0] = dY1[i1] = flt_c(0.0, 0.0);   /* unread without derivatives */
    if ((f0 < 0.0) != (f1 < 0.0)) {
        if (hidden) return FLUTTER_OK;   /* a sign change: not hidden */
        st = flt_pk_kcross(&e, &br, kc, Y0[i0], dY0[i0], f0, kt, Y1[i1], dY1[i1], f1, lo, hi, m->fscale, &x[0], &ok);
        if (st == FLUTTER_OK && ok) *nx = 1;
        return st;
    }
    if (!hidden) return FLUTTER_OK;
    if (km->deriv && !flt_hermite_toward(f0, flt_gdk(Y0[i0], dY0[i0]) * (kt - kc), f1,
                                         flt_gdk(Y1[i1], dY1[i1]) * (kt - kc), 1))
        return FLUTTER_OK;
    st = flt_kextremum(&e, kc, Y0[i0], dY0[i0], f0, kt, Y1[i1], dY1[i1], &kx, &fx, &Yx, &dYx, &ok);
    if (st != FLUTTER_OK || !ok) return st;
    st = flt_pk_kcross(&e, &br, kc, Y0[i0], dY0[i0], f0, kx, Yx, dYx, fx, lo, hi, m->fscale, &x[0], &ok);
    if (st != FLUTTER_OK || !ok) return st;
    st = flt_pk_kcross(&e, &br, kx, Yx, dYx, fx, kt, Y1[i1], dY1[i1], f1, lo, hi, m->fscale, &x[1], &ok);
    if (st != FLUTTER_OK || !ok) return st;
    if (x[1].speed < x[0].speed) {
        flt_cross t = x[0];
        x[0] = x[1];
        x[1] = t;
    }
    x[0].onset = 1;
    x[1].onset = 0;
    *nx = 2;
    return FLUTTER_OK;
}

/* When to look for a hump inside a speed step whose decays dc, dt (< 0)
   keep their sign: with the decays' slopes sc, st (a model with
   derivatives; NaN without) where their cubic Hermite comes back toward
   zero inside (the K engine's test); with a cheap K branch but no slopes
   where the decay comes within its own change of zero; else only where the
   parabola through the last three decays (dp at up; dp > 0 without one)
   peaks inside the step across zero or within its curvature times the
   step squared of it, each look costing an eigenvalue solve or more. */
static int flt_pk_near_zero(const flt_pkmodel *m, double dp, double up, double dc, double uc, double dt, double ut,
                            double sc, double st)
{
    double curv, fv, h = ut - uc;
    if (!m->km) return 0;
    if (flt_finite(sc) && flt_finite(st)) return flt_hermite_toward(dc, sc * h, dt, st * h, 0);
    if (m->km->deriv) return FLUTTER_FABS(dc) < FLUTTER_FABS(dt - dc) || FLUTTER_FABS(dt) < FLUTTER_FABS(dt - dc);
    if (dp > 0.0 || !flt_parabola_vertex(up, dp, uc, dc, ut, dt, &fv, &curv) || !(curv < 0.0)) return 0;
    return fv >= 0.0 || FLUTTER_FABS(fv) < FLUTTER_FABS(curv) * h * h;
}

/* Landmarks for the p-k sweep where its K branches are cheap (a model with
   derivatives, two roots: the section): the K-method's crossings over the
   options' k range, and for every hump narrower than one coarse speed step
   (an onset and the next crossing of its branch, an offset, closer than
   FLTI_COARSE grid steps) the speed midway between them, where the mode is
   unstable however narrow the hump: the sweep looks there. */
#define FLTI_PK_MARKS 8

FLTI_NOINLINE static int flt_pk_marks(const flt_pkmodel *m, const flt_opts *r, double *marks, int *nmarks)
{
    flutter_complex ws[FLTI_KSLOTS * 4];
    flutter_point pts[2 * FLTI_PK_MARKS];
    flt_sink w;
    double wide = (r->v_max - r->v_min) / (double)r->v_points * (double)(m->droots ? 2 * FLTI_COARSE : FLTI_COARSE)
                  * m->uref;
    int st, i, q;
    *nmarks = 0;
    if (!m->km || !m->km->deriv || m->km->n > 2) return FLUTTER_OK;
    flt_sink_init(&w);
    w.pts = pts;
    w.cap = 2 * FLTI_PK_MARKS;
    w.want_all = 1;
    if ((st = flt_k_solve(m->km, r, &w, ws)) != FLUTTER_OK) return st;
    for (i = 0; i < w.count && i < w.cap; ++i) {
        if (!pts[i].onset) continue;
        for (q = i + 1; q < w.count && q < w.cap; ++q)
            if (pts[q].branch == pts[i].branch) break;
        if (q < w.count && q < w.cap && !pts[q].onset && pts[q].speed - pts[i].speed < wide
            && *nmarks < FLTI_PK_MARKS)
            marks[(*nmarks)++] = 0.5 * (pts[i].speed + pts[q].speed);
    }
    return FLUTTER_OK;
}

/* The K-method's lowest onset as the p-k sweep's target, where its K
   branches are cheap (as flt_pk_marks). Every p-k neutral point p = ik in
   the options' k range is a K crossing, so no hump lies below the lowest K
   onset: the sweep walks to it and checks that a mode it followed arrives
   there, instead of bracketing and refining the onset itself. *use:
   FLTI_PKT_AT (*x the target, above u0 and within v_max), FLTI_PKT_NONE (no
   K onset up to v_max: nothing to look for), FLTI_PKT_MARKS (below u0, an
   unstable start, a K solve that did not converge, or no cheap K branches
   with hump marks wanted: the landmarks instead; flt_pk_marks decides). */
enum { FLTI_PKT_NONE, FLTI_PKT_AT, FLTI_PKT_MARKS };

FLTI_NOINLINE static int flt_pk_target(const flt_pkmodel *m, const flt_opts *r, double u0, flt_cross *x, int *use)
{
    flutter_complex ws[FLTI_KSLOTS * 4];
    flt_sink w;
    int st;
    *use = FLTI_PKT_MARKS;
    if (!m->km || !m->km->deriv || m->km->n > 2) return FLUTTER_OK;
    flt_sink_init(&w);
    /* a K solve that fails (its pruned search can meet a refinement the
       crossing list does not) leaves the decision to the landmarks' solve */
    if ((st = flt_k_solve(m->km, r, &w, ws)) != FLUTTER_OK) return st == FLUTTER_ENOCONV ? FLUTTER_OK : st;
    if (w.unstable_start) return FLUTTER_OK;
    if (!w.have_best || w.best.speed > r->v_max * m->uref) {
        *use = FLTI_PKT_NONE;
        return FLUTTER_OK;
    }
    if (!(w.best.speed > u0 * (1.0 + 1e-9))) return FLUTTER_OK;
    *x = w.best;
    *use = FLTI_PKT_AT;
    return FLUTTER_OK;
}

/* The modes' roots (as s = u p) at ut predicted from the last accepted
   speeds: the cubic Hermite through (up, zp, dzp) and (uc, zc, dzc) where
   both have slopes ds/du (a model with derivatives), the tangent at uc
   where only it has, else the line through the two (zc alone at the
   start, have_p 0). Near flutter the modes curve: the Hermite's miss is
   about half the line's, so about half as many steps are halved. */
static int flt_pk_predict(int n, int have_p, double up, const flutter_complex *zp, const flutter_complex *dzp,
                          double uc, const flutter_complex *zc, const flutter_complex *dzc, double ut,
                          flutter_complex *pred)
{
    int i, herm = 1, tangent = 1;
    for (i = 0; i < n; ++i) {
        int sc = flt_cfinite(dzc[i]), sp = have_p && flt_cfinite(dzp[i]);
        herm = herm && sc && sp;
        tangent = tangent && sc;
        if (sc && sp) {
            double h = uc - up, t = (ut - up) / h, t2 = t * t, t3 = t2 * t;
            pred[i] = flt_add(flt_add(flt_scale(zp[i], 2.0 * t3 - 3.0 * t2 + 1.0),
                                      flt_scale(dzp[i], h * (t3 - 2.0 * t2 + t))),
                              flt_add(flt_scale(zc[i], 3.0 * t2 - 2.0 * t3), flt_scale(dzc[i], h * (t3 - t2))));
        } else if (sc) {
            pred[i] = flt_add(zc[i], flt_scale(dzc[i], ut - uc));
        } else {
            pred[i] = have_p ? flt_add(zc[i], flt_scale(flt_sub(zc[i], zp[i]), (ut - uc) / (uc - up))) : zc[i];
        }
    }
    return herm ? 4 : tangent ? 2 : 0;   /* the order of the prediction */
}

/* The speed sweep of every p-k method: the v_points grid walked
   FLTI_COARSE steps at a time; a doubtful step is halved (down to one grid
   step) and the step grows back after each accepted one. Each step starts
   the modes from their extrapolated roots. Every decay sign change is
   refined (as the K-method crossing it is, or by Brent on the speed) and
   counts only if the decay is zero there: a mode that jumps across zero
   (its fixed point merged with another and vanished, and the iteration
   took a root already unstable) is not a flutter point; *lost is the speed
   of the first such jump or of two modes left on one root (FLTI_HUGE if
   none), where the sweep stops. The method (want_all 0) stops at the first
   onset, and at the first speed at or past u_stop (the divergence speed;
   FLTI_HUGE for none); vc, vt hold n x n shapes for the MAC check when the
   model has them. */
static int flt_pk_sweep(const flt_pkmodel *m, const flt_opts *r, flt_sink *w, int want_all, flt_fvec *vc,
                        flt_fvec *vt, double u_stop, double *lost)
{
    flutter_complex zc[FLTI_NMAX], zt[FLTI_NMAX], zp[FLTI_NMAX], pred[FLTI_NMAX], g[FLTI_NMAX], p, sT;
    flutter_complex dzc[FLTI_NMAX], dzt[FLTI_NMAX], dzp[FLTI_NMAX];
    flt_pkres x0;
    double loose = r->tol < 1e-6 ? 1e-6 : r->tol;
    double uc = r->v_min * m->uref, up = 0.0, marks[FLTI_PK_MARKS];
    int n = m->n, i, st, it[FLTI_NMAX], jc = 0, jp = -1, step = FLTI_COARSE, shared, nmarks = 0, im = 0;
    int use = FLTI_PKT_MARKS, iT = -1, order = 0;
    double worst = 0.0, dv = (r->v_max - r->v_min) / (double)r->v_points * m->uref;
    flt_cross xT;
    *lost = FLTI_HUGE;
    if (!m->vec) vc = vt = 0;
    for (i = 0; i < n; ++i) {
        /* to 1e-6 as a sweep point, to the tolerance where the decay is near
           zero; v, the shape, is written before it is read (rank >= 0) */
        flutter_complex v[FLTI_NMAX] = { { 0.0, 0.0 } };
        if ((st = flt_pk_mode_signed(m, r, loose, uc, i, flt_c(0.0, m->wn[i] / uc), vc ? v : 0, &x0)) != FLUTTER_OK)
            return st;
        if (vc) flt_fvec_put(n, v, &vc[i * n]);
        p = x0.p;
        it[i] = x0.iterations;
        dzc[i] = x0.dsdu;
        zc[i] = flt_scale(p, uc);
        if (zc[i].re > 0.0) w->unstable_start = 1;
    }
    if (w->unstable_start && !want_all) return FLUTTER_OK;
    if (!want_all) {
        if ((st = flt_pk_target(m, r, uc, &xT, &use)) != FLUTTER_OK) return st;
        if (use == FLTI_PKT_MARKS && (st = flt_pk_marks(m, r, marks, &nmarks)) != FLUTTER_OK) return st;
    }
    sT = use == FLTI_PKT_AT ? flt_c(0.0, xT.speed * xT.k) : flt_c(0.0, 0.0);
    while (jc < r->v_points && !(uc >= u_stop)) {
        int jt = jc + step < r->v_points ? jc + step : r->v_points, at_t = 0;
        double ut = flt_sweep_v(r, jt) * m->uref;
        if (use == FLTI_PKT_AT && ut >= xT.speed) {
            /* the step reaches the K onset: its root there is known, so a
               step that cannot follow the mode to it is halved unsolved */
            double sep, miss;
            ut = xT.speed;
            at_t = 1;
            order = flt_pk_predict(n, jp >= 0, up, zp, dzp, uc, zc, dzc, ut, pred);
            iT = 0;
            for (i = 1; i < n; ++i)
                if (flt_abs2(flt_sub(pred[i], sT)) < flt_abs2(flt_sub(pred[iT], sT))) iT = i;
            /* the separation as the doubt test will see it: the modes now,
               and the target beside the others' predictions */
            for (i = 0; i < n; ++i) g[i] = pred[i];
            g[iT] = sT;
            sep = flt_pk_sep2(n, g, iT);
            for (i = 0; i < n; ++i) {
                double d = flt_pk_sep2(n, zc, i);
                if (d < sep) sep = d;
            }
            miss = flt_abs2(flt_sub(sT, pred[iT]));
            if (jt - jc > 1 && miss > 0.09 * sep) {
                step = flt_pk_next_step(order, miss / sep, (ut - uc) / dv, jt - jc, 1);
                continue;
            }
        }
        while (im < nmarks && marks[im] <= uc) ++im;
        if (im < nmarks && marks[im] < ut) {
            /* a narrow hump inside this step: the modes at its middle */
            double L = marks[im++];
            flt_pk_predict(n, jp >= 0, up, zp, dzp, uc, zc, dzc, L, pred);
            for (i = 0; i < n; ++i) g[i] = pred[i].im < 0.0 ? zc[i] : pred[i];
            if ((st = flt_pk_trial(m, r, L, g, loose, 0, 0, zt, 0, it, &shared)) != FLUTTER_OK) return st;
            for (i = 0; i < n && !shared; ++i) {
                flt_cross xm[2];
                int found;
                if (!(zc[i].re < 0.0 && zt[i].re >= 0.0)) continue;
                if ((st = flt_pk_kstep(m, r, uc, zc[i].im / uc, L, zt[i].im / L, 0, xm, &found)) != FLUTTER_OK)
                    return st;
                if (!found) continue;
                xm[0].branch = i;
                xm[0].onset = 1;
                flt_record(w, &xm[0]);
            }
            if (w->have_best) return FLUTTER_OK;
        }
        order = flt_pk_predict(n, jp >= 0, up, zp, dzp, uc, zc, dzc, ut, pred);
        /* start from the extrapolated root: two or three iterations fewer */
        for (i = 0; i < n; ++i) g[i] = pred[i].im < 0.0 ? zc[i] : pred[i];
        if (at_t) g[iT] = sT;
        /* where the sweep ends only signs and continuity are wanted: 1e-4 */
        st = flt_pk_trial(m, r, ut, g, at_t && loose < 1e-4 ? 1e-4 : loose, vc, vt, zt, dzt, it, &shared);
        if (st != FLUTTER_OK) return st;
        if (vc && !shared) flt_pk_mac(n, vc, zt, dzt, vt);
        if (flt_pk_doubtful(n, jp >= 0 ? zp : 0, up, zc, uc, zt, ut, pred, shared, &worst) && jt - jc > 1) {
            step = flt_pk_next_step(order, worst, (ut - uc) / dv, jt - jc, 1);
            continue;
        }
        if (at_t) {
            /* confirmed: the mode followed to the K onset is there, stable
               before it, and no other mode changed sign in the step */
            int ok = !shared && zc[iT].re < 0.0 && flt_abs(flt_sub(zt[iT], sT)) <= 1e-6 * flt_abs(sT);
            for (i = 0; i < n && ok; ++i)
                if (i != iT && (zc[i].re < 0.0) != (zt[i].re < 0.0)) ok = 0;
            if (ok) {
                xT.branch = iT;
                xT.onset = 1;
                xT.divergence = 0;
                flt_record(w, &xT);
                return FLUTTER_OK;
            }
            /* not this sweep's onset: on along the grid, with the landmarks */
            use = FLTI_PKT_MARKS;
            if ((st = flt_pk_marks(m, r, marks, &nmarks)) != FLUTTER_OK) return st;
            continue;
        }
        if (shared) {
            *lost = ut;
            return FLUTTER_OK;
        }
        for (i = 0; i < n; ++i) {
            flt_cross x, xh[2];
            int onset = zc[i].re < 0.0 && zt[i].re >= 0.0, found, nh, q;
            double dc = zc[i].re, dt = zt[i].re;
            double kc = zc[i].im / uc, kt = zt[i].im / ut;
            /* the K solve found no onset below the target: no hump with k in its range */
            int covered = use != FLTI_PKT_MARKS && kc >= r->k_min && kc <= r->k_max && kt >= r->k_min && kt <= r->k_max;
            if ((dc < 0.0) == (dt < 0.0) && dc < 0.0 && !covered
                && flt_pk_near_zero(m, jp >= 0 ? zp[i].re : 1.0, up, dc, uc, dt, ut, dzc[i].re, dzt[i].re)) {
                /* stable at both ends, near zero: a hump inside the step? */
                st = flt_pk_kstep(m, r, uc, zc[i].im / uc, ut, zt[i].im / ut, 1, xh, &nh);
                if (st != FLUTTER_OK) return st;
                for (q = 0; q < nh; ++q) {
                    if (!xh[q].onset && !want_all) continue;
                    xh[q].branch = i;
                    flt_record(w, &xh[q]);
                }
                continue;
            }
            if (!onset && !(want_all && zc[i].re >= 0.0 && zt[i].re < 0.0)) continue;
            if ((st = flt_pk_kstep(m, r, uc, zc[i].im / uc, ut, zt[i].im / ut, 0, xh, &found)) != FLUTTER_OK)
                return st;
            x = xh[0];
            if (!found) {
                flt_pkbr b;
                double ur, dr;
                b.m = m; b.r = r; b.u0 = uc; b.u1 = ut; b.z0 = zc[i]; b.z1 = zt[i];
                st = flt_brent(flt_pkbr_decay, &b, uc, ut, zc[i].re, zt[i].re, r->tol, r->max_iter, &ur);
                if (st != FLUTTER_OK) return st;
                if ((st = flt_pkbr_decay(&b, ur, &dr)) != FLUTTER_OK) return st;
                if (!flt_is_root(dr, zc[i].re, zt[i].re)) {
                    /* a jump, not a root: the mode is lost here */
                    if (ur < *lost) *lost = ur;
                    continue;
                }
                x.speed = ur;
                x.k = b.p.im;
                x.freq = ur * b.p.im * m->fscale;
                x.divergence = b.p.im == 0.0;
            }
            x.branch = i;
            x.onset = onset;
            if (*lost < FLTI_HUGE && !(x.speed < *lost)) continue;
            flt_record(w, &x);
        }
        if (*lost < FLTI_HUGE || (!want_all && w->have_best)) return FLUTTER_OK;
        for (i = 0; i < n; ++i) {
            zp[i] = zc[i];
            zc[i] = zt[i];
            dzp[i] = dzc[i];
            dzc[i] = dzt[i];
        }
        if (vc) {
            flt_fvec *t = vc;
            vc = vt;
            vt = t;
        }
        up = uc;
        uc = ut;
        jp = jc;
        jc = jt;
        /* the next prediction is the Hermite's wherever this one had slopes */
        step = flt_pk_next_step(order ? 4 : 0, worst, (double)(jc - jp), order ? jc - jp : step, 0);
    }
    return FLUTTER_OK;
}

/* The modes at a user's next speed u1 from their roots z0 at u0 (as s = u p):
   walked in steps, a step in which a mode moves by 0.3 of the distance to
   its nearest neighbour, or two modes meet on one root, halved (down to
   2^-8 of the whole), a step accepted doubled again; two modes still on one
   root at the smallest step is ENOCONV. At most 2 * 256 + 8 trials. A table
   so is never guessed across speeds too far apart. */
#define FLTI_FOLLOW_DEPTH 8

static int flt_pk_follow(const flt_pkmodel *m, const flt_opts *r, double u0, const flutter_complex *z0, double u1,
                         flutter_complex *z1, int *it)
{
    flutter_complex zc[FLTI_NMAX];
    double uc = u0, span = u1 - u0, h = span, hmin = span / (double)(1 << FLTI_FOLLOW_DEPTH);
    int shared, st, i, n = m->n, trials = 0;
    for (i = 0; i < n; ++i) zc[i] = z0[i];
    while (uc != u1) {
        double ut = FLUTTER_FABS(u1 - uc) <= FLUTTER_FABS(h) * (1.0 + 1e-12) ? u1 : uc + h;
        int doubt;
        if (++trials > 2 * (1 << FLTI_FOLLOW_DEPTH) + 8) return FLUTTER_ENOCONV;
        if ((st = flt_pk_trial(m, r, ut, zc, r->tol, 0, 0, z1, 0, it, &shared)) != FLUTTER_OK) return st;
        doubt = shared;
        for (i = 0; i < n && !doubt; ++i) {
            double sep = flt_pk_sep2(n, zc, i), s1 = flt_pk_sep2(n, z1, i);
            if (s1 < sep) sep = s1;
            if (flt_abs2(flt_sub(z1[i], zc[i])) > 0.09 * sep) doubt = 1;
        }
        if (doubt && FLUTTER_FABS(h) > FLUTTER_FABS(hmin) * (1.0 + 1e-12)) {
            h *= 0.5;
            continue;
        }
        if (shared) return FLUTTER_ENOCONV;
        uc = ut;
        for (i = 0; i < n; ++i) zc[i] = z1[i];
        h = FLUTTER_FABS(2.0 * h) < FLUTTER_FABS(span) ? 2.0 * h : span;
    }
    return FLUTTER_OK;
}
/* ------------------------------------------------------------------------ */
/* Aerodynamics: Bessel functions and Theodorsen's function                 */
/* ------------------------------------------------------------------------ */

/* J0, J1, Y0, Y1 at 0 < x < 6 by their power series, returned through pointers. */
static void flt_bessel_series(double x, double *j0, double *j1, double *y0, double *y1)
{
    /* Ascending series in t = x^2/4; below x = 6 the terms' magnitudes sum to
       at most I0(6) ~ 67, so cancellation costs under two digits. The
       factors come from tables (a division per term was half the cost):
       A = 1/m^2, B = 1/(m (m+1)), H the harmonic numbers. */
    static const double A[32] = {
        0.0, 1.0 / 1, 1.0 / 4, 1.0 / 9, 1.0 / 16, 1.0 / 25, 1.0 / 36, 1.0 / 49, 1.0 / 64, 1.0 / 81,
        1.0 / 100, 1.0 / 121, 1.0 / 144, 1.0 / 169, 1.0 / 196, 1.0 / 225, 1.0 / 256, 1.0 / 289,
        1.0 / 324, 1.0 / 361, 1.0 / 400, 1.0 / 441, 1.0 / 484, 1.0 / 529, 1.0 / 576, 1.0 / 625,
        1.0 / 676, 1.0 / 729, 1.0 / 784, 1.0 / 841, 1.0 / 900, 1.0 / 961 };
    static const double B[32] = {
        0.0, 1.0 / 2, 1.0 / 6, 1.0 / 12, 1.0 / 20, 1.0 / 30, 1.0 / 42, 1.0 / 56, 1.0 / 72,
        1.0 / 90, 1.0 / 110, 1.0 / 132, 1.0 / 156, 1.0 / 182, 1.0 / 210, 1.0 / 240, 1.0 / 272,
        1.0 / 306, 1.0 / 342, 1.0 / 380, 1.0 / 420, 1.0 / 462, 1.0 / 506, 1.0 / 552, 1.0 / 600,
        1.0 / 650, 1.0 / 702, 1.0 / 756, 1.0 / 812, 1.0 / 870, 1.0 / 930, 1.0 / 992 };
    static const double H[32] = {   /* H_m, correctly rounded */
        0.0, 1.0, 1.5, 1.8333333333333333, 2.0833333333333335, 2.283333333333333, 2.45,
        2.592857142857143, 2.717857142857143, 2.828968253968254, 2.9289682539682538,
        3.019877344877345, 3.103210678210678, 3.180133755133755, 3.2515623265623264,
        3.3182289932289932, 3.3807289932289932, 3.4395525226407577, 3.4951080781963135,
        3.547739657143682, 3.597739657143682, 3.6453587047627294, 3.690813250217275,
        3.73429151108684, 3.7759581777535067, 3.8159581777535068, 3.8544197162150455,
        3.8914567532520823, 3.927171038966368, 3.961653797587058, 3.994987130920391,
        4.02724519543652 };
    double t = 0.25 * x * x, nt = -t, lg = FLUTTER_LOG(0.5 * x) + FLTI_EULER_GAMMA;
    double a = 1.0;          /* (-t)^m / (m!)^2 */
    double b = 1.0;          /* (-t)^m / (m! (m+1)!) */
    double sj0 = 1.0, sj1 = 1.0, sy0 = 0.0;
    double sy1 = 1.0;        /* sum (H_m + H_{m+1}) b; the m = 0 term is 1 */
    int m;
    for (m = 1; m < 31; m += 2) {
        /* two terms a pass, one test: b = a/(m+1) and its weight is below
           2 H_m + 2, so the test on a covers both */
        a *= nt * A[m];
        b *= nt * B[m];
        sj0 += a;
        sj1 += b;
        sy0 += H[m] * a;
        sy1 += (H[m] + H[m + 1]) * b;
        a *= nt * A[m + 1];
        b *= nt * B[m + 1];
        sj0 += a;
        sj1 += b;
        sy0 += H[m + 1] * a;
        sy1 += (H[m + 1] + H[m + 2]) * b;
        if (FLUTTER_FABS(a) * (H[m + 1] + 2.0) < 1e-17 * (FLUTTER_FABS(sj0) + FLUTTER_FABS(sy0))) break;
    }
    *j0 = sj0;
    *j1 = 0.5 * x * sj1;
    /* Y0 = (2/pi)(ln(x/2) + gamma) J0 - (2/pi) sum H_m (-t)^m/(m!)^2 */
    *y0 = (2.0 / FLTI_PI) * (lg * sj0 - sy0);
    /* Y1 = (2/pi)(ln(x/2) + gamma) J1 - 2/(pi x) - (x/(2 pi)) sum (H_m + H_{m+1}) (-t)^m/(m!(m+1)!) */
    *y1 = (2.0 / FLTI_PI) * lg * (*j1) - 2.0 / (FLTI_PI * x) - (0.5 * x / FLTI_PI) * sy1;
}

/* Hankel's P_n, Q_n (defined below) on 6 <= x <= 20 as Chebyshev series in
   t = (2/x - (1/6 + 1/20)) / (1/6 - 1/20): the 15 coefficients of each were
   computed with mpmath by tools/gen_hankel_cheb.py, and every dropped one is
   below 1e-18. This replaces Miller's backward recurrence there, whose ~40
   serial steps cost three times as much. */
static const double flt_hankel_cheb_c[4][15] = {
    { /* P0 */
      9.9908178421422391e-1, -8.5245409991438784e-4, -1.075686296236281e-4,
      1.8353292984959371e-6, 7.0281915434302773e-8, -6.2390533275823335e-9,
      1.2438154175220004e-10, 1.6104045764314313e-11, -1.9006994002959063e-12,
      7.9503906552722823e-14, 5.0628645562906236e-15, -1.235529275873187e-15,
      1.121245512863796e-16, -3.0795737308799393e-18, -7.7955996933333544e-19 },
    { /* Q0 */
      -1.3415673028797442e-2, -7.1415778823554608e-3, 3.5893814921019098e-5,
      2.6094326266807742e-6, -1.0497653341482342e-7, -9.7488798158343581e-10,
      3.5337324355496631e-10, -1.9602491292363633e-11, -1.8696996715261452e-13,
      1.352095033796482e-13, -1.289948883106482e-14, 4.1385073502058027e-16,
      6.4414682638837625e-17, -1.3096628972120751e-17, 1.2339227861615784e-18 },
    { /* P1 */
      1.001540234195342, 1.4341496230105407e-3, 1.8368782162141188e-4,
      -2.4110970630308478e-6, -9.7877139865093114e-8, 7.6640080652056327e-9,
      -1.3018054360977292e-10, -1.9824585420048025e-11, 2.1767347077349025e-12,
      -8.4054021075405995e-14, -6.2436943287268246e-15, 1.3916970290767764e-15,
      -1.2119858082065277e-16, 2.8670368972879926e-18, 8.974717769498674e-19 },
    { /* Q1 */
      4.044732530135589e-2, 2.166299290796118e-2, -5.1010709219775405e-5,
      -3.816080839321516e-6, 1.321006776015417e-7, 1.5613846869802249e-9,
      -4.2978549998423726e-10, 2.2129428721028743e-11, 3.0541981345595825e-13,
      -1.5700372090077689e-13, 1.4256268657859601e-14, -4.0858838684516684e-16,
      -7.565543079993018e-17, 1.4490272225232737e-17, -1.317041126581609e-18 },
};

static void flt_hankel_cheb(double x, double pq[4])
{
    const double t = (2.0 / x - (1.0 / 6.0 + 1.0 / 20.0)) / (1.0 / 6.0 - 1.0 / 20.0), t2 = 2.0 * t;
    const double (*c)[15] = flt_hankel_cheb_c;
    /* Clenshaw, the four series side by side in scalars (registers); c - b2
       does not wait for b1, so a step costs one multiply-add of latency */
    double a1 = 0.0, a2 = 0.0, b1 = 0.0, b2 = 0.0, d1 = 0.0, d2 = 0.0, e1 = 0.0, e2 = 0.0, y;
    int i;
    for (i = 14; i >= 1; --i) {
        y = (c[0][i] - a2) + t2 * a1; a2 = a1; a1 = y;
        y = (c[1][i] - b2) + t2 * b1; b2 = b1; b1 = y;
        y = (c[2][i] - d2) + t2 * d1; d2 = d1; d1 = y;
        y = (c[3][i] - e2) + t2 * e1; e2 = e1; e1 = y;
    }
    pq[0] = (c[0][0] - a2) + t * a1;
    pq[1] = (c[1][0] - b2) + t * b1;
    pq[2] = (c[2][0] - d2) + t * d1;
    pq[3] = (c[3][0] - e2) + t * e1;
}

/* Hankel's expansion H_n^(2)(x) = sqrt(2/(pi x)) e^{-i chi_n} (P_n - i Q_n),
   chi_n = x - (n/2 + 1/4) pi, for n = 0, 1 at x >= 20, where the smallest
   term is below 1e-17. Returns P_0, Q_0, P_1, Q_1. */
static void flt_hankel_pq(double x, double *p0, double *q0, double *p1, double *q1)
{
    double t0 = 1.0, t1 = 1.0, s8x = 1.0 / (8.0 * x);
    double sp0 = 1.0, sq0 = 0.0, sp1 = 1.0, sq1 = 0.0;
    int j;
    /* term_j(n) = prod_{i=1..j} (4n^2 - (2i-1)^2) / (i 8x); P takes the even j
       with sign (-1)^{j/2}, Q the odd j with sign (-1)^{(j-1)/2}. */
    for (j = 1; j <= 40; ++j) {
        double o = (double)(2 * j - 1);
        t0 *= (0.0 - o * o) * s8x / (double)j;
        t1 *= (4.0 - o * o) * s8x / (double)j;
        if (j & 1) {
            double sg = ((j - 1) / 2 & 1) ? -1.0 : 1.0;
            sq0 += sg * t0;
            sq1 += sg * t1;
        } else {
            double sg = (j / 2 & 1) ? -1.0 : 1.0;
            sp0 += sg * t0;
            sp1 += sg * t1;
        }
        if (FLUTTER_FABS(t0) < 1e-18 && FLUTTER_FABS(t1) < 1e-18) break;
    }
    *p0 = sp0; *q0 = sq0; *p1 = sp1; *q1 = sq1;
}

FLUTTER_DEF flutter_complex flutter_theodorsen(double k)
{
    double j0, j1, y0, y1;
    if (!(k >= 0.0)) return flt_c(flt_nan(), flt_nan());
    /* C = 1 - (pi/2) k + i k (ln(k/2) + gamma) + O(k^2 ln^2 k): below 1e-18
       both corrections are under 1e-16 of |C| = 1, and the series' Y terms
       would overflow for subnormal k */
    if (k < 1e-18) return flt_c(1.0, 0.0);
    if (!flt_finite(k)) return flt_c(0.5, 0.0);
    if (k >= 6.0) {
        /* With H1 = i E s (P1 - i Q1) and H0 = E s (P0 - i Q0) the common phase
           E = e^{-i chi_0} and amplitude s cancel from C. */
        double pq[4];
        if (k < 20.0) flt_hankel_cheb(k, pq);
        else flt_hankel_pq(k, &pq[0], &pq[1], &pq[2], &pq[3]);
        return flt_div(flt_c(pq[2], -pq[3]), flt_c(pq[2] + pq[0], -(pq[3] + pq[1])));
    }
    flt_bessel_series(k, &j0, &j1, &y0, &y1);
    /* C = (J1 - i Y1) / ((J1 + Y0) + i (J0 - Y1)) */
    return flt_div(flt_c(j1, -y1), flt_c(j1 + y0, j0 - y1));
}

FLUTTER_DEF flutter_complex flutter_theodorsen_approx(double k)
{
    if (!(k >= 0.0)) return flt_c(flt_nan(), flt_nan());
    if (!flt_finite(k)) return flt_c(0.5, 0.0);
    if (k > 1e100) {   /* k^2 would overflow: divide through by it */
        double u = 1.0 / k;
        return flt_div(flt_c(0.01365 * u * u - 0.5, 0.2808 * u), flt_c(0.01365 * u * u - 1.0, 0.3455 * u));
    }
    return flt_div(flt_c(0.01365 - 0.5 * k * k, 0.2808 * k), flt_c(0.01365 - k * k, 0.3455 * k));
}

static flutter_complex flt_theodorsen_model(const flt_opts *r, double k)
{
    return r->theodorsen == FLUTTER_THEODORSEN_APPROX ? flutter_theodorsen_approx(k)
                                                      : flutter_theodorsen(k);
}

/* l_h, l_alpha, m_h, m_alpha at k > 0 from C(k); every term with C is circulatory. */
static void flt_coefficients_from_c(double a, double k, flutter_complex C, flutter_complex c[4])
{
    double ik = 1.0 / k, ik2 = ik * ik;
    flutter_complex iC = flt_c(-C.im, C.re);   /* i C */
    c[0] = flt_c(1.0 - 2.0 * ik * iC.re, -2.0 * ik * iC.im);
    c[1] = flt_c(-a - 2.0 * ik2 * C.re - 2.0 * (0.5 - a) * ik * iC.re,
                 -ik - 2.0 * ik2 * C.im - 2.0 * (0.5 - a) * ik * iC.im);
    c[2] = flt_c(-a + 2.0 * (0.5 + a) * ik * iC.re, 2.0 * (0.5 + a) * ik * iC.im);
    c[3] = flt_c(0.125 + a * a + 2.0 * (0.5 + a) * ik2 * C.re + 2.0 * (0.25 - a * a) * ik * iC.re,
                 -(0.5 - a) * ik + 2.0 * (0.5 + a) * ik2 * C.im + 2.0 * (0.25 - a * a) * ik * iC.im);
}

/* The one path from (k, options) to the four coefficients, for every
   harmonic solver: the user's callback, or Theodorsen with the circulatory
   part (C) scaled by 1/beta under Prandtl-Glauert. */
static int flt_aero(const flt_opts *r, double a, double k, flutter_complex c[4])
{
    /* an iterate that overflowed or went to NaN never reaches the model */
    if (!(k > 0.0) || !flt_finite(k)) return FLUTTER_ENOCONV;
    FLUTTER_AERO_HOOK(k);
    if (r->aero)
        return r->aero(r->aero_user, k, r->mach, c) != 0 || !flt_cfinite_all(c, 4) ? FLUTTER_ECALLBACK : FLUTTER_OK;
    flt_coefficients_from_c(a, k, flt_scale(flt_theodorsen_model(r, k), r->inv_beta), c);
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_coefficients(double a, double k, const flutter_options *o, flutter_complex c[4])
{
    flt_opts r;
    int st;
    if (!c || !flt_finite(a) || !flt_finite(k) || !(k > 0.0)) return FLUTTER_EINVAL;
    st = flt_resolve_options(o, &r);
    if (st != FLUTTER_OK) return st;
    if ((st = flt_aero(&r, a, k, c)) != FLUTTER_OK) return st;
    /* 1/k^2 and a^2 terms: a tiny k or a huge a leaves the double range */
    return flt_cfinite_all(c, 4) ? FLUTTER_OK : FLUTTER_EINVAL;
}


/* dC/dk. Exact: with R = H0/H1 = -i (1/C - 1), H0' = -H1 and
   H1' = H0 - H1/k give C' = i C^2 (1 + R^2 - R/k), from C alone. The
   approximation: the quotient rule on its two quadratics in ik. */
static flutter_complex flt_theodorsen_dk(const flt_opts *r, double k, flutter_complex C)
{
    if (r->theodorsen == FLUTTER_THEODORSEN_APPROX) {
        flutter_complex N = flt_c(0.01365 - 0.5 * k * k, 0.2808 * k), D = flt_c(0.01365 - k * k, 0.3455 * k);
        flutter_complex Np = flt_c(-k, 0.2808), Dp = flt_c(-2.0 * k, 0.3455);
        return flt_div(flt_sub(flt_mul(Np, D), flt_mul(N, Dp)), flt_mul(D, D));
    } else {
        flutter_complex iC = flt_div(flt_c(1.0, 0.0), C), R = flt_c(iC.im, -(iC.re - 1.0));
        flutter_complex t = flt_add(flt_c(1.0, 0.0), flt_sub(flt_mul(R, R), flt_scale(R, 1.0 / k)));
        flutter_complex c2 = flt_mul(C, C), v = flt_mul(c2, t);
        return flt_c(-v.im, v.re);
    }
}

/* dC/dk and d2C/dk2 (*C2), for the p-k engine's Halley steps. Exact:
   with R = H0/H1, R' = -1 - R^2 + R/k, so C = 1 / (1 + i R) gives C' =
   -i C^2 R' and C'' = -i (2 C C' R' + C^2 R''), R'' = -2 R R' + R'/k -
   R/k^2. The approximation N/D: C'' = (N'' D - N D'') / D^2 - 2 D' C' / D.
   C' is written here again rather than taken from flt_theodorsen_dk:
   sharing it (through a helper or a NULL C2) cost the K engine's hot path
   8 to 19 instructions a call, at a target it meets by 82. */
static flutter_complex flt_theodorsen_d2(const flt_opts *r, double k, flutter_complex C, flutter_complex *C2)
{
    if (r->theodorsen == FLUTTER_THEODORSEN_APPROX) {
        flutter_complex N = flt_c(0.01365 - 0.5 * k * k, 0.2808 * k), D = flt_c(0.01365 - k * k, 0.3455 * k);
        flutter_complex Dp = flt_c(-2.0 * k, 0.3455), iD = flt_div(flt_c(1.0, 0.0), D);
        flutter_complex C1 = flt_mul(flt_sub(flt_mul(flt_c(-k, 0.2808), D), flt_mul(N, Dp)), flt_mul(iD, iD));
        *C2 = flt_sub(flt_mul(flt_add(flt_scale(D, -1.0), flt_scale(N, 2.0)), flt_mul(iD, iD)),
                      flt_scale(flt_mul(flt_mul(Dp, C1), iD), 2.0));
        return C1;
    } else {
        flutter_complex iC = flt_div(flt_c(1.0, 0.0), C), R = flt_c(iC.im, -(iC.re - 1.0));
        flutter_complex Rp = flt_sub(flt_scale(R, 1.0 / k), flt_add(flt_c(1.0, 0.0), flt_mul(R, R)));
        flutter_complex Rpp = flt_sub(flt_scale(flt_sub(Rp, flt_scale(R, 1.0 / k)), 1.0 / k), flt_scale(flt_mul(R, Rp), 2.0));
        flutter_complex c2 = flt_mul(C, C), C1 = flt_mul(c2, Rp), t;
        C1 = flt_c(C1.im, -C1.re);   /* -i C^2 R' */
        t = flt_add(flt_scale(flt_mul(flt_mul(C, C1), Rp), 2.0), flt_mul(c2, Rpp));
        *C2 = flt_c(t.im, -t.re);
        return C1;
    }
}

/* ------------------------------------------------------------------------ */
/* Two-DOF typical section                                                  */
/* ------------------------------------------------------------------------ */

typedef struct flt_sec {
    double a, mu, x, r2, s2;   /* s2 = sigma^2 */
    const flt_opts *r;         /* the options its models read */
    /* the K-method determinant's constants (flt_sec_kroots) */
    double p0, q0, b0, ta, qa, qb, ba, A2;
} flt_sec;

static int flt_check_section(const flutter_section *s, flt_sec *c)
{
    if (!s) return FLUTTER_EINVAL;
    if (!flt_finite(s->a) || !flt_finite(s->e) || !flt_finite(s->mu) || !flt_finite(s->r2)
        || !flt_finite(s->sigma))
        return FLUTTER_EINVAL;
    c->a = s->a;
    c->mu = s->mu;
    c->x = s->e - s->a;
    c->r2 = s->r2;
    c->s2 = s->sigma * s->sigma;
    c->r = 0;
    c->p0 = s->mu + 1.0;
    c->q0 = s->mu * s->r2 + 0.125 + s->a * s->a;
    c->b0 = s->mu * c->x - s->a;
    c->ta = 1.0 + 2.0 * s->a;
    c->qa = 0.5 - s->a;
    c->qb = 0.5 - 2.0 * s->a * s->a;
    c->ba = 1.0 - 2.0 * s->a;
    c->A2 = s->mu * s->mu * c->s2 * s->r2;
    /* r2 - x^2 is the mass matrix's determinant over mu^2: numerically zero
       relative to r2, every solver would divide by rounding noise */
    if (!(s->mu > 0.0) || !(s->sigma >= 0.0) || !(s->r2 - c->x * c->x > 1e-10 * s->r2)) return FLUTTER_EINVAL;
    if (!flt_finite(c->s2) || !flt_finite(c->mu * c->mu * c->s2 * c->r2)) return FLUTTER_EINVAL;
    return FLUTTER_OK;
}

/* The section and the options, checked. */
static int flt_section_setup(const flutter_section *s, const flutter_options *o, flt_sec *c, flt_opts *r)
{
    int st = flt_check_section(s, c);
    if (st != FLUTTER_OK) return st;
    if ((st = flt_resolve_options(o, r)) != FLUTTER_OK) return st;
    c->r = r;
    return FLUTTER_OK;
}

/* The section's K-method model: both roots of the flutter determinant at
   reduced frequency k, as Y = k^2 X = (1 + i g) / V^2 (Y varies slowly
   where X grows like 1/k^2; g, the validity Re > 0 and the assignment are
   unchanged by the real factor), and dY/dk with Theodorsen's aerodynamics.
   With u = C/k (C over beta under Prandtl-Glauert), v = u/k and w = 1/k
   the determinant's entries are affine in u, v, w:
     P = mu + l_h      = mu + 1 - 2 i u
     Q = mu r2 + m_a   = mu r2 + 1/8 + a^2 - (1/2 - a) i w + (1 + 2a) v + (1/2 - 2a^2) i u
     B = mu x + l_a    = mu x - a - i w - 2 v - (1 - 2a) i u
     D = mu x + m_h    = mu x - a + (1 + 2a) i u
   and A2 X^2 + A1 X + A0 = 0 with A2 = mu^2 sigma^2 r2, A1 = -mu (sigma^2 Q
   + r2 P), A0 = P Q - B D; differentiated, X' = -(A1' X + A0') / (2 A2 X
   + A1). With sigma = 0 the quadratic degenerates; the lost root is
   returned as 0 (no real frequency). A user callback goes through its four
   coefficients, without derivatives. */
static int flt_sec_kroots(const void *model, double k, flutter_complex *Y, flutter_complex *dY)
{
    const flt_sec *s = (const flt_sec *)model;
    const flt_opts *r = s->r;
    flutter_complex P, Q, B, D, A1, A0, X[2], C, u, v;
    double w, A2 = s->A2, k2 = k * k;
    int i;
    if (r->aero) {
        flutter_complex c[4];
        int st = flt_aero(r, s->a, k, c);
        if (st != FLUTTER_OK) return st;
        P = flt_c(s->mu + c[0].re, c[0].im);
        Q = flt_c(s->mu * s->r2 + c[3].re, c[3].im);
        B = flt_c(s->mu * s->x + c[1].re, c[1].im);
        D = flt_c(s->mu * s->x + c[2].re, c[2].im);
        dY = 0;
        w = 0.0;
        u = v = C = flt_c(0.0, 0.0);
    } else {
        if (!(k > 0.0) || !flt_finite(k)) return FLUTTER_ENOCONV;
        FLUTTER_AERO_HOOK(k);
        C = flt_theodorsen_model(r, k);
        w = 1.0 / k;
        u = flt_scale(C, r->inv_beta * w);
        v = flt_scale(u, w);
        P = flt_c(s->p0 + 2.0 * u.im, -2.0 * u.re);
        Q = flt_c(s->q0 + s->ta * v.re - s->qb * u.im, -s->qa * w + s->ta * v.im + s->qb * u.re);
        B = flt_c(s->b0 - 2.0 * v.re + s->ba * u.im, -w - 2.0 * v.im - s->ba * u.re);
        D = flt_c(s->b0 - s->ta * u.im, s->ta * u.re);
    }
    A1 = flt_scale(flt_add(flt_scale(Q, s->s2), flt_scale(P, s->r2)), -s->mu);
    A0 = flt_sub(flt_mul(P, Q), flt_mul(B, D));
    if (A2 == 0.0) {
        X[0] = flt_scale(flt_div(A0, A1), -1.0);
        X[1] = flt_c(0.0, 0.0);
    } else {
        flt_quadratic(flt_c(A2, 0.0), A1, A0, X);
    }
    if (dY) {
        /* u' = (C' / beta - u) / k, v' = (u' - v) / k, w' = -w^2 */
        flutter_complex du = flt_scale(flt_sub(flt_scale(flt_theodorsen_dk(r, k, C), r->inv_beta), u), w);
        flutter_complex dv = flt_scale(flt_sub(du, v), w), dP, dQ, dB, dD, dA1, dA0;
        double w2 = w * w;
        dP = flt_c(2.0 * du.im, -2.0 * du.re);
        dQ = flt_c(s->ta * dv.re - s->qb * du.im, s->qa * w2 + s->ta * dv.im + s->qb * du.re);
        dB = flt_c(-2.0 * dv.re + s->ba * du.im, w2 - 2.0 * dv.im - s->ba * du.re);
        dD = flt_c(-s->ta * du.im, s->ta * du.re);
        dA1 = flt_scale(flt_add(flt_scale(dQ, s->s2), flt_scale(dP, s->r2)), -s->mu);
        dA0 = flt_sub(flt_add(flt_mul(dP, Q), flt_mul(P, dQ)), flt_add(flt_mul(dB, D), flt_mul(B, dD)));
        for (i = 0; i < 2; ++i) {
            flutter_complex den = flt_add(flt_scale(X[i], 2.0 * A2), A1), Xp;
            if (A2 == 0.0 && i == 1) { dY[1] = flt_c(0.0, 0.0); continue; }
            Xp = flt_div(flt_add(flt_mul(dA1, X[i]), dA0), den);
            dY[i] = flt_sub(flt_scale(X[i], 2.0 * k), flt_scale(Xp, k2));
            if (!flt_cfinite(dY[i])) dY[i] = flt_c(0.0, 0.0);
        }
    }
    Y[0] = flt_scale(X[0], k2);
    Y[1] = flt_scale(X[1], k2);
    return FLUTTER_OK;
}

static void flt_sec_kmodel(const flt_sec *c, flt_kmodel *km)
{
    km->model = c;
    km->roots = flt_sec_kroots;
    km->n = 2;
    km->deriv = c->r->aero == 0;
    km->g = c->r->g;
    km->fscale = 1.0;
}

/* A K solve of the section into w. */
/* A K solve of a checked section into w (its own frame: the workspace is
   gone when a caller goes on to use the point). */
FLTI_NOINLINE static int flt_sec_k_run(const flt_sec *c, const flt_opts *r, flt_sink *w)
{
    flt_kmodel km;
    flutter_complex ws[FLTI_KSLOTS * 4];
    flt_sec_kmodel(c, &km);
    return flt_k_solve(&km, r, w, ws);
}

static int flt_sec_k_solve(const void *sect, const flutter_options *o, flt_sink *w)
{
    flt_sec c;
    flt_opts r;
    int st = flt_section_setup((const flutter_section *)sect, o, &c, &r);
    if (st != FLUTTER_OK) return st;
    return flt_sec_k_run(&c, &r, w);
}

/* The public K-method and crossings calls of a section-like model (the
   section, the flap section): its set-up and K solve into a sink. */
typedef int (*flt_ksolve_fn)(const void *sect, const flutter_options *o, flt_sink *w);

static int flt_k_method_of(flt_ksolve_fn solve, const void *sect, const flutter_options *o, flutter_point *out)
{
    flt_sink w;
    int st;
    if (!out) return FLUTTER_EINVAL;
    flt_sink_init(&w);
    if ((st = solve(sect, o, &w)) != FLUTTER_OK) return st;
    if ((st = flt_method_status(&w)) == FLUTTER_OK) flt_point_from(&w.best, out);
    return st;
}

static int flt_k_crossings_of(flt_ksolve_fn solve, const void *sect, const flutter_options *o, flutter_point *out,
                              int capacity, int *count)
{
    flt_sink w;
    int st;
    if ((st = flt_sink_list(&w, out, 0, capacity, count)) != FLUTTER_OK) return st;
    if ((st = solve(sect, o, &w)) != FLUTTER_OK) return st;
    return flt_crossings_status(&w, capacity, out != 0, count);
}

FLUTTER_DEF int flutter_k_method(const flutter_section *s, const flutter_options *o, flutter_point *out)
{
    return flt_k_method_of(flt_sec_k_solve, s, o, out);
}

FLUTTER_DEF int flutter_k_crossings(const flutter_section *s, const flutter_options *o,
                                    flutter_point *out, int capacity, int *count)
{
    return flt_k_crossings_of(flt_sec_k_solve, s, o, out, capacity, count);
}

/* One V-g row of n branches from the sweep's roots Y = (1 + i g)/V^2. */
static void flt_vg_fill(int n, double k, const flutter_complex *Y, double *speed, double *freq, double *g, int *valid)
{
    int b;
    for (b = 0; b < n; ++b) {
        valid[b] = flt_z_valid(Y[b]);
        if (valid[b]) {
            speed[b] = 1.0 / FLUTTER_SQRT(Y[b].re);
            freq[b] = speed[b] * k;
            g[b] = Y[b].im / Y[b].re;
        } else {
            freq[b] = speed[b] = g[b] = 0.0;
        }
    }
}

static void flt_sec_row(void *user, int j, double k, const flutter_complex *Y)
{
    flutter_vg_point *row = (flutter_vg_point *)user + j;
    row->k = k;
    flt_vg_fill(2, k, Y, row->speed, row->freq, row->g, row->valid);
}

FLUTTER_DEF int flutter_vg_table(const flutter_section *s, const flutter_options *o,
                                 flutter_vg_point *rows, int capacity, int *count)
{
    flt_sec c;
    flt_opts r;
    flt_kmodel km;
    flutter_complex ws[FLTI_KSLOTS * 4];
    int st;
    if (!count || capacity < 0 || (!rows && capacity > 0)) return FLUTTER_EINVAL;
    if ((st = flt_section_setup(s, o, &c, &r)) != FLUTTER_OK) return st;
    flt_sec_kmodel(&c, &km);
    return flt_vg_run(&km, &r, ws, flt_sec_row, rows, rows != 0, capacity, count);
}

/* ------------------------------------------------------------------------ */
/* Polynomial roots                                                         */
/* ------------------------------------------------------------------------ */

/* p(z) and p'(z) by Horner, with the running bound sum |c_i| |z|^i for the
   backward-error test. */
static void flt_horner(int n, const flutter_complex *c, flutter_complex z, flutter_complex *p,
                       flutter_complex *dp, double *bound)
{
    flutter_complex v = c[0], d = flt_c(0.0, 0.0);
    double az = flt_abs(z), b = flt_abs(c[0]);
    int i;
    for (i = 1; i <= n; ++i) {
        d = flt_add(flt_mul(d, z), v);
        v = flt_add(flt_mul(v, z), c[i]);
        b = b * az + flt_abs(c[i]);
    }
    *p = v;
    *dp = d;
    *bound = b;
}

FLUTTER_DEF int flutter_poly_roots(int degree, const flutter_complex *coef, flutter_complex *roots)
{
    /* Aberth-Ehrlich simultaneous iteration (Gauss-Seidel updates), each root
       frozen once its backward error reaches rounding level, then one Newton
       polish. See the manual for why Aberth and not a companion matrix. */
    flutter_complex c[9];
    int done[8], i, j, it, n = degree;
    double rad = 0.0;
    if (!coef || !roots || n < 1 || n > 8) return FLUTTER_EINVAL;
    for (i = 0; i <= n; ++i)
        if (!flt_cfinite(coef[i])) return FLUTTER_EINVAL;
    if (coef[0].re == 0.0 && coef[0].im == 0.0) return FLUTTER_EINVAL;
    for (i = 0; i <= n; ++i) {
        c[i] = flt_div(coef[i], coef[0]);
        /* a ratio beyond the double range puts roots beyond it too */
        if (!flt_cfinite(c[i])) return FLUTTER_EINVAL;
    }
    if (n == 1) {
        roots[0] = flt_scale(c[1], -1.0);
        return FLUTTER_OK;
    }
    /* Starting circle: Fujiwara's bound 2 max |c_i|^(1/i) on the root moduli,
       halved; the angles are offset so no start sits on a symmetry axis. */
    for (i = 1; i <= n; ++i) {
        double t = FLUTTER_POW(flt_abs(c[i]), 1.0 / (double)i);
        if (t > rad) rad = t;
    }
    if (rad == 0.0) {
        for (i = 0; i < n; ++i) roots[i] = flt_c(0.0, 0.0);
        return FLUTTER_OK;
    }
    for (i = 0; i < n; ++i) {
        double th = 2.0 * FLTI_PI * (double)i / (double)n + 0.4;
        roots[i] = flt_c(rad * FLUTTER_COS(th), rad * FLUTTER_SIN(th));
        done[i] = 0;
    }
    for (it = 0; it < 500; ++it) {
        int active = 0;
        for (i = 0; i < n; ++i) {
            flutter_complex p, dp, ratio, sum = flt_c(0.0, 0.0), w;
            double bound;
            if (done[i]) continue;
            flt_horner(n, c, roots[i], &p, &dp, &bound);
            if (flt_abs(p) <= 4.0 * DBL_EPSILON * bound) { done[i] = 1; continue; }
            ++active;
            for (j = 0; j < n; ++j) {
                flutter_complex d;
                if (j == i) continue;
                d = flt_sub(roots[i], roots[j]);
                if (d.re == 0.0 && d.im == 0.0) d = flt_c(DBL_EPSILON * (1.0 + flt_abs(roots[i])), 0.0);
                sum = flt_add(sum, flt_div(flt_c(1.0, 0.0), d));
            }
            if (dp.re == 0.0 && dp.im == 0.0) {
                w = flt_c(DBL_EPSILON * (1.0 + flt_abs(roots[i])), 0.0);
            } else {
                ratio = flt_div(p, dp);
                w = flt_div(ratio, flt_sub(flt_c(1.0, 0.0), flt_mul(ratio, sum)));
            }
            roots[i] = flt_sub(roots[i], w);
            if (!flt_cfinite(roots[i])) return FLUTTER_ENOCONV;
            if (flt_abs(w) <= 2.0 * DBL_EPSILON * flt_abs(roots[i])) done[i] = 1;
        }
        if (!active) break;
    }
    for (i = 0; i < n; ++i)
        if (!done[i]) return FLUTTER_ENOCONV;
    /* One Newton step on each root, kept only where it lowers |p|. */
    for (i = 0; i < n; ++i) {
        flutter_complex p, dp, z, p2, dp2;
        double bound, bound2;
        flt_horner(n, c, roots[i], &p, &dp, &bound);
        if ((dp.re == 0.0 && dp.im == 0.0) || (p.re == 0.0 && p.im == 0.0)) continue;
        z = flt_sub(roots[i], flt_div(p, dp));
        flt_horner(n, c, z, &p2, &dp2, &bound2);
        if (flt_abs(p2) < flt_abs(p)) roots[i] = z;
        if (!flt_cfinite(roots[i])) return FLUTTER_ENOCONV;
    }
    return FLUTTER_OK;
}

/* Roots of a real polynomial, coefficients highest first. */
static int flt_real_poly_roots(int n, const double *c, flutter_complex *roots)
{
    flutter_complex cc[9];
    int i;
    FLUTTER_ASSERT(n >= 1 && n <= 8);
    for (i = 0; i < 9; ++i) cc[i] = flt_c(i <= n ? c[i] : 0.0, 0.0);
    return flutter_poly_roots(n, cc, roots);
}

/* ------------------------------------------------------------------------ */
/* Single degree of freedom: pitch only                                     */
/* ------------------------------------------------------------------------ */

/* With stiffness K_alpha (1 + i g): inertia (1 - X (1 + i g)) + m_alpha = 0,
   X = (w_alpha/w)^2. The real part gives X = 1 + Re m_alpha / inertia, the
   imaginary part Im m_alpha = g inertia X = g (inertia + Re m_alpha). The
   zeros of k [Im m_alpha - g (inertia + Re m_alpha)] (the factor k keeps it
   O(1/k), not O(1/k^2)) are the pitch-flutter reduced frequencies. */
typedef struct flt_sdof_ctx { const flt_opts *r; double a, inertia; } flt_sdof_ctx;

static int flt_sdof_f(void *user, double k, double *fx)
{
    flt_sdof_ctx *c = (flt_sdof_ctx *)user;
    flutter_complex co[4];
    int st = flt_aero(c->r, c->a, k, co);
    if (st != FLUTTER_OK) return st;
    *fx = k * (co[3].im - c->r->g * (c->inertia + co[3].re));
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_sdof(double a, double inertia, const flutter_options *o, flutter_point *out)
{
    flt_opts r;
    flt_sdof_ctx c;
    double kprev = 0.0, fprev = 0.0;
    int j, st, have = 0;
    flutter_point best;
    if (!out || !flt_finite(a) || !flt_finite(inertia) || !(inertia > 0.0)) return FLUTTER_EINVAL;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    c.r = &r;
    c.a = a;
    c.inertia = inertia;
    best.speed = best.freq = best.k = 0.0;
    for (j = 0; j <= r.k_points; ++j) {
        double k = flt_sweep_k(&r, j), f;
        if ((st = flt_sdof_f(&c, k, &f)) != FLUTTER_OK) return st;
        if (j > 0 && (f < 0.0) != (fprev < 0.0)) {
            flutter_complex co[4];
            double kr, x;
            st = flt_brent(flt_sdof_f, &c, kprev, k, fprev, f, r.tol, r.max_iter, &kr);
            if (st != FLUTTER_OK) return st;
            if ((st = flt_aero(&r, a, kr, co)) != FLUTTER_OK) return st;
            x = 1.0 + co[3].re / inertia;      /* (w_alpha/w_F)^2 */
            if (x > 0.0 && flt_finite(x)) {
                double om = 1.0 / FLUTTER_SQRT(x);
                if (!have || om / kr < best.speed) {
                    best.k = kr;
                    best.freq = om;
                    best.speed = om / kr;
                    have = 1;
                }
            }
        }
        kprev = k;
        fprev = f;
    }
    if (!have) return FLUTTER_NO_FLUTTER;
    best.branch = 0;
    best.onset = 1;
    best.divergence = 0;
    *out = best;
    return FLUTTER_OK;
}

/* ------------------------------------------------------------------------ */
/* Steady binary section (dimensional)                                      */
/* ------------------------------------------------------------------------ */

/* a4 p^4 + a2 p^2 + a0 with a2 = A2 - B2 q and a0 = A0 - B0 q. */
typedef struct flt_steady { double a4, A2, B2, A0, B0; } flt_steady;

static int flt_steady_check(const flutter_steady_section *s, flt_steady *c)
{
    if (!s) return FLUTTER_EINVAL;
    if (!flt_finite(s->m) || !flt_finite(s->S_alpha) || !flt_finite(s->I_p) || !flt_finite(s->K_h)
        || !flt_finite(s->K_alpha) || !flt_finite(s->S) || !flt_finite(s->e) || !flt_finite(s->b)
        || !flt_finite(s->CLa))
        return FLUTTER_EINVAL;
    if (!(s->m > 0.0) || !(s->I_p > 0.0) || !(s->K_h > 0.0) || !(s->K_alpha > 0.0) || !(s->S > 0.0)
        || !(s->b > 0.0) || !(s->CLa > 0.0))
        return FLUTTER_EINVAL;
    c->a4 = s->m * s->I_p - s->S_alpha * s->S_alpha;
    if (!(c->a4 > 0.0)) return FLUTTER_EINVAL;    /* mass matrix not positive definite */
    c->A2 = s->m * s->K_alpha + s->I_p * s->K_h;
    c->B2 = (2.0 * s->m * s->e * s->b + s->S_alpha) * s->S * s->CLa;
    c->A0 = s->K_h * s->K_alpha;
    c->B0 = s->K_h * 2.0 * s->S * s->e * s->b * s->CLa;
    if (!flt_finite(c->a4) || !flt_finite(c->A2) || !flt_finite(c->B2) || !flt_finite(c->A0)
        || !flt_finite(c->B0))
        return FLUTTER_EINVAL;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_steady(const flutter_steady_section *s, double *q_divergence, double *q_flutter)
{
    flt_steady c;
    double qa, qb, qc, qd, qf = FLTI_HUGE, roots[2];
    int st, nr = 0, i;
    if (!q_divergence || !q_flutter) return FLUTTER_EINVAL;
    if ((st = flt_steady_check(s, &c)) != FLUTTER_OK) return st;
    qd = c.B0 > 0.0 ? c.A0 / c.B0 : FLTI_HUGE;
    /* a2^2 - 4 a4 a0 = 0 as a quadratic in q: qa q^2 + qb q + qc. */
    qa = c.B2 * c.B2;
    qb = -2.0 * c.A2 * c.B2 + 4.0 * c.a4 * c.B0;
    qc = c.A2 * c.A2 - 4.0 * c.a4 * c.A0;
    /* dimensional inputs whose products leave the double range */
    if (!flt_finite(qa) || !flt_finite(qb) || !flt_finite(qc) || !(qd > 0.0)) return FLUTTER_EINVAL;
    if (qa == 0.0) {
        if (qb != 0.0) roots[nr++] = -qc / qb;
    } else {
        double d = qb * qb - 4.0 * qa * qc;
        if (d >= 0.0) {
            double t = -0.5 * (qb + (qb >= 0.0 ? FLUTTER_SQRT(d) : -FLUTTER_SQRT(d)));
            roots[nr++] = t / qa;
            if (t != 0.0) roots[nr++] = qc / t;
        }
    }
    for (i = 0; i < nr; ++i)
        if (roots[i] > 0.0 && c.A2 - c.B2 * roots[i] > 0.0 && roots[i] < qf) qf = roots[i];
    *q_divergence = qd;
    *q_flutter = qf;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_steady_roots(const flutter_steady_section *s, double q, flutter_complex p[4],
                                     int *category)
{
    flt_steady c;
    double a2, a0, disc, co[5];
    int st;
    if (!p || !category || !flt_finite(q)) return FLUTTER_EINVAL;
    if ((st = flt_steady_check(s, &c)) != FLUTTER_OK) return st;
    a2 = c.A2 - c.B2 * q;
    a0 = c.A0 - c.B0 * q;
    disc = a2 * a2 - 4.0 * c.a4 * a0;
    co[0] = c.a4; co[1] = 0.0; co[2] = a2; co[3] = 0.0; co[4] = a0;
    if ((st = flt_real_poly_roots(4, co, p)) != FLUTTER_OK) return st;
    if (a0 < 0.0) *category = FLUTTER_CATEGORY_DIVERGENCE_HARMONIC;
    else if (disc < 0.0) *category = FLUTTER_CATEGORY_FLUTTER;
    else if (a2 < 0.0) *category = FLUTTER_CATEGORY_DIVERGENCE;
    else *category = FLUTTER_CATEGORY_NEUTRAL;
    return FLUTTER_OK;
}

/* ------------------------------------------------------------------------ */
/* p-method: aerodynamics polynomial in p                                   */
/* ------------------------------------------------------------------------ */

/* The p-method's aerodynamics in the Laplace variable p = s b/U: with
   u = (h/b, alpha), Ahat(p) = Anc(p) + C(p) c w(p)^T, the circulatory part
   rank one: c = (1, -(1/2 + a)) (lift at the quarter chord: force along h,
   moment about P), w(p) = (2 p, 2 + (1 - 2a) p) (twice the downwash angle
   at the three-quarter chord), Anc the apparent mass and pitch-rate terms,
       Anc = p^2 [[1, -a], [-a, 1/8 + a^2]] + p [[0, 1], [0, 1/2 - a]].
   Steady aerodynamics keep only C c (0, 2)^T. det(B + C c w^T) = det B +
   C w^T adj(B) c for B = p^2 M + K/V^2 + Anc, so with C = N/D rational
   D det B + N w^T adj(B) c is a polynomial: the quartic for constant C, a
   sextic with Jones's C(p) = N(p)/D(p). */
static const double flt_jones_N[3] = { 0.01365, 0.2808, 0.5 };    /* ascending in p */
static const double flt_jones_D[3] = { 0.01365, 0.3455, 1.0 };    /* = (p + 0.0455)(p + 0.3) */
static const double flt_jones_b[2] = { 0.0455, 0.3 };

/* C(p) = 1/2 + rho_0/(p + b_0) + rho_1/(p + b_1): the partial fractions of
   the text's rational form exactly (the Wagner form's 0.165 b_0 and 0.335 b_1
   round them). */
static void flt_jones_rho(double rho[2])
{
    double r0 = flt_jones_N[0] - 0.5 * flt_jones_D[0], r1 = flt_jones_N[1] - 0.5 * flt_jones_D[1];
    double b0 = flt_jones_b[0], b1 = flt_jones_b[1];
    rho[0] = (r0 - r1 * b0) / (b1 - b0);
    rho[1] = (r0 - r1 * b1) / (b0 - b1);
}

/* ascending polynomials: r = p q (degrees dp, dq) */
static void flt_pmul(const double *p, int dp, const double *q, int dq, double *r)
{
    int i, j;
    for (i = 0; i <= dp + dq; ++i) r[i] = 0.0;
    for (i = 0; i <= dp; ++i)
        for (j = 0; j <= dq; ++j) r[i + j] += p[i] * q[j];
}

/* The p-method polynomial, highest power first, of degree 4 (quasi-steady,
   steady) or 6 (Jones); C is the circulatory factor 1/beta. */
static int flt_p_poly(const flt_sec *s, int p_aero, double C, double V, double c[7])
{
    double a = s->a, iv2 = 1.0 / (V * V), B11[3], B12[3], B21[3], B22[3], w1[2], w2[2], c2 = -(0.5 + a);
    double t1[4], t2[4], t3[3], T[4], dB[5], t4[5], P[7], q[3];
    int i, deg;
    int nc = p_aero != FLUTTER_P_STEADY;   /* the non-circulatory terms */
    B11[0] = s->mu * s->s2 * iv2; B11[1] = 0.0;                 B11[2] = s->mu + (nc ? 1.0 : 0.0);
    B12[0] = 0.0;                 B12[1] = nc ? 1.0 : 0.0;      B12[2] = s->mu * s->x - (nc ? a : 0.0);
    B21[0] = 0.0;                 B21[1] = 0.0;                 B21[2] = s->mu * s->x - (nc ? a : 0.0);
    B22[0] = s->mu * s->r2 * iv2; B22[1] = nc ? 0.5 - a : 0.0;  B22[2] = s->mu * s->r2 + (nc ? 0.125 + a * a : 0.0);
    w1[0] = 0.0; w1[1] = nc ? 2.0 : 0.0;
    w2[0] = 2.0; w2[1] = nc ? 1.0 - 2.0 * a : 0.0;
    /* det B */
    flt_pmul(B11, 2, B22, 2, dB);
    flt_pmul(B12, 2, B21, 2, t4);
    for (i = 0; i <= 4; ++i) dB[i] -= t4[i];
    /* T = w1 (B22 - c2 B12) + w2 (c2 B11 - B21) = w^T adj(B) c */
    for (i = 0; i <= 2; ++i) {
        q[i] = B22[i] - c2 * B12[i];
        t3[i] = c2 * B11[i] - B21[i];
    }
    flt_pmul(w1, 1, q, 2, t1);
    flt_pmul(w2, 1, t3, 2, t2);
    for (i = 0; i <= 3; ++i) T[i] = C * (t1[i] + t2[i]);
    if (p_aero == FLUTTER_P_JONES) {
        double dd[7], nt[6];
        flt_pmul(flt_jones_D, 2, dB, 4, dd);
        flt_pmul(flt_jones_N, 2, T, 3, nt);
        for (i = 0; i <= 6; ++i) P[i] = dd[i] + (i <= 5 ? nt[i] : 0.0);
        deg = 6;
    } else {
        for (i = 0; i <= 4; ++i) P[i] = dB[i] + (i <= 3 ? T[i] : 0.0);
        deg = 4;
    }
    for (i = 0; i <= deg; ++i) c[i] = P[deg - i];
    return deg;
}

/* The leading (n-1) x (n-1) Hurwitz determinant of c[0] p^n + ... + c[n]
   (n <= 6), zero where a pair of roots sums to zero: a stable polynomial's
   first zero of it as V changes is a pair through the imaginary axis.
   Gaussian elimination with partial pivoting on the Hurwitz matrix
   H_ij = c[2 j - i + 1] (0-based, c outside 0..n zero). */
static double flt_hurwitz(int n, const double *c)
{
    double H[25], det = 1.0;
    int m = n - 1, i, j, r, q;
    for (i = 0; i < m; ++i)
        for (j = 0; j < m; ++j) {
            int idx = 2 * j - i + 1;
            H[i * m + j] = idx >= 0 && idx <= n ? c[idx] : 0.0;
        }
    for (q = 0; q < m; ++q) {
        int piv = q;
        for (r = q + 1; r < m; ++r)
            if (FLUTTER_FABS(H[r * m + q]) > FLUTTER_FABS(H[piv * m + q])) piv = r;
        if (H[piv * m + q] == 0.0) return 0.0;
        if (piv != q) {
            for (j = 0; j < m; ++j) {
                double t = H[q * m + j];
                H[q * m + j] = H[piv * m + j];
                H[piv * m + j] = t;
            }
            det = -det;
        }
        det *= H[q * m + q];
        for (r = q + 1; r < m; ++r) {
            double f = H[r * m + q] / H[q * m + q];
            for (j = q; j < m; ++j) H[r * m + j] -= f * H[q * m + j];
        }
    }
    return det;
}

/* The real quartic det[p^2 M + K/V^2 + Ahat(p)] (C = 1 or steady), highest
   first; C is the circulatory factor, 1/beta under Prandtl-Glauert. */
static void flt_p_quartic(const flt_sec *s, int p_aero, double C, double V, double c[5])
{
    double c7[7];
    int i;
    (void)flt_p_poly(s, p_aero, C, V, c7);
    for (i = 0; i < 5; ++i) c[i] = c7[i];
}

/* Sorts by frequency, highest first; ties by decay. */
static void flt_sort_roots(flutter_complex *z, int n)
{
    int i, j;
    for (i = 1; i < n; ++i) {
        flutter_complex t = z[i];
        for (j = i; j > 0 && (z[j - 1].im < t.im || (z[j - 1].im == t.im && z[j - 1].re < t.re)); --j)
            z[j] = z[j - 1];
        z[j] = t;
    }
}

FLUTTER_DEF int flutter_p(const flutter_section *s, double speed, const flutter_options *o,
                          flutter_complex roots[4])
{
    flt_sec c;
    flt_opts r;
    double co[5];
    int st, i;
    if (!roots || !flt_speed_ok(speed)) return FLUTTER_EINVAL;
    if ((st = flt_check_section(s, &c)) != FLUTTER_OK) return st;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    if (r.p_aero == FLUTTER_P_JONES) return FLUTTER_EINVAL;   /* six roots: flutter_p_roots */
    flt_p_quartic(&c, r.p_aero, r.inv_beta, speed, co);
    if (!(co[0] > 0.0) || !flt_finite(co[4])) return FLUTTER_EINVAL;
    if ((st = flt_real_poly_roots(4, co, roots)) != FLUTTER_OK) return st;
    for (i = 0; i < 4; ++i) roots[i] = flt_scale(roots[i], speed);
    flt_sort_roots(roots, 4);
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_p_roots(const flutter_section *s, double speed, const flutter_options *o,
                                flutter_complex *roots, int capacity, int *count)
{
    flt_sec c;
    flt_opts r;
    double co[7];
    int st, i, deg;
    if (!count) return FLUTTER_EINVAL;
    *count = 0;
    if (!flt_speed_ok(speed) || capacity < 0 || (capacity > 0 && !roots)) return FLUTTER_EINVAL;
    if ((st = flt_check_section(s, &c)) != FLUTTER_OK) return st;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    deg = flt_p_poly(&c, r.p_aero, r.inv_beta, speed, co);
    *count = deg;
    if (!roots) return FLUTTER_OK;   /* the count asked */
    if (capacity < deg) return FLUTTER_ESIZE;
    if (!(co[0] > 0.0) || !flt_finite(co[deg])) return FLUTTER_EINVAL;
    if ((st = flt_real_poly_roots(deg, co, roots)) != FLUTTER_OK) return st;
    for (i = 0; i < deg; ++i) roots[i] = flt_scale(roots[i], speed);
    flt_sort_roots(roots, deg);
    return FLUTTER_OK;
}

/* Stability margins of the p-method quartic, positive while stable:
   divergence c0/c4 (a real root through zero) and flutter, the Hurwitz
   determinant c3 c2 c1 - c4 c1^2 - c3^2 c0 (a pair through the imaginary
   axis) or, for steady aerodynamics, whose quartic is even and neutral
   below flutter, the discriminant c2^2 - 4 c4 c0 in p^2 (coalescence). */
typedef struct flt_pctx { const flt_sec *s; int p_aero, which; double C; } flt_pctx;

static double flt_p_margin(const flt_sec *s, int p_aero, double C, int which, double V)
{
    double c[5], c4, c3, c2, c1, c0;
    if (p_aero == FLUTTER_P_JONES) {
        /* the sextic (deflated by the rigid-plunge root p = 0 when sigma =
           0), normalised: its constant term, and its Hurwitz determinant */
        double c7[7];
        int i, n = flt_p_poly(s, p_aero, C, V, c7);
        if (s->s2 == 0.0) --n;
        for (i = n; i >= 0; --i) c7[i] /= c7[0];
        return which == 0 ? c7[n] : flt_hurwitz(n, c7);
    }
    flt_p_quartic(s, p_aero, C, V, c);
    c4 = 1.0; c3 = c[1] / c[0]; c2 = c[2] / c[0]; c1 = c[3] / c[0]; c0 = c[4] / c[0];
    if (s->s2 == 0.0) {
        /* sigma = 0: rigid plunge, p = 0 is a root at every speed (c0 = 0).
           The margins are those of the deflated cubic p^3 + c3 p^2 + c2 p + c1
           (or, steady, of p^2 + c2); its flutter frequency is again c1/c3. */
        if (p_aero == FLUTTER_P_STEADY) return which == 0 ? c2 : 1.0;
        return which == 0 ? c1 : c3 * c2 - c1;
    }
    if (which == 0) return c0;
    if (p_aero == FLUTTER_P_STEADY) return c2 > 0.0 ? c2 * c2 - 4.0 * c4 * c0 : -c2 * c2 - 1.0;
    return c3 * c2 * c1 - c4 * c1 * c1 - c3 * c3 * c0;
}

static int flt_p_margin_fn(void *user, double V, double *fx)
{
    flt_pctx *p = (flt_pctx *)user;
    *fx = flt_p_margin(p->s, p->p_aero, p->C, p->which, V);
    return flt_finite(*fx) ? FLUTTER_OK : FLUTTER_EINVAL;
}

/* The finite-state flutter point at the speed V where the sextic's
   Hurwitz determinant vanishes: the pair there, checked neutral (|Re p|
   within 1e-6 of |p|: a pair that met off the axis is ENOCONV), and the
   branch by the other oscillatory pair's frequency (the lag roots are real). */
static int flt_p_jones_point(const flt_sec *c, double C, double V, flutter_point *out)
{
    flutter_complex z[6];
    double c7[7], best = FLTI_HUGE, other = 0.0;
    int i, st, pick = -1;
    flt_p_poly(c, FLUTTER_P_JONES, C, V, c7);
    if ((st = flt_real_poly_roots(6, c7, z)) != FLUTTER_OK) return st;
    for (i = 0; i < 6; ++i) {
        double rel;
        if (!(z[i].im > 0.0)) continue;
        rel = FLUTTER_FABS(z[i].re) / flt_abs(z[i]);
        if (rel < best) { best = rel; pick = i; }
    }
    if (pick < 0 || !(best <= 1e-6)) return FLUTTER_ENOCONV;
    for (i = 0; i < 6; ++i)
        if (i != pick && z[i].im > 1e-9 * flt_abs(z[pick])) other = z[i].im;
    out->speed = V;
    out->onset = 1;
    out->k = z[pick].im;
    out->freq = z[pick].im * V;
    out->branch = other > z[pick].im ? 0 : 1;
    out->divergence = 0;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_p_method(const flutter_section *s, const flutter_options *o, flutter_point *out)
{
    flt_sec c;
    flt_opts r;
    flt_pctx pc;
    double prev[2] = { 0.0, 0.0 }, Vprev = 0.0, co[5];
    int st, j, w;
    if (!out) return FLUTTER_EINVAL;
    if ((st = flt_check_section(s, &c)) != FLUTTER_OK) return st;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    flt_p_quartic(&c, r.p_aero, r.inv_beta, 1.0, co);
    if (!(co[0] > 0.0)) return FLUTTER_EINVAL;
    pc.s = &c;
    pc.p_aero = r.p_aero;
    pc.C = r.inv_beta;
    for (j = 0; j <= r.v_points; ++j) {
        double V = flt_sweep_v(&r, j), m[2], best = FLTI_HUGE;
        int crossed = -1;
        m[0] = flt_p_margin(&c, r.p_aero, r.inv_beta, 0, V);
        m[1] = flt_p_margin(&c, r.p_aero, r.inv_beta, 1, V);
        if (!flt_finite(m[0]) || !flt_finite(m[1])) return FLUTTER_EINVAL;
        if (j == 0 && (m[0] <= 0.0 || m[1] <= 0.0)) crossed = -2;   /* unstable at v_min */
        if (j == 0 && r.p_aero == FLUTTER_P_JONES && crossed != -2) {
            /* positive margins do not make a sextic stable (its other
               Hurwitz minors): the roots say */
            flutter_complex z[6];
            double c7[7];
            int i;
            flt_p_poly(&c, r.p_aero, r.inv_beta, V, c7);
            if ((st = flt_real_poly_roots(6, c7, z)) != FLUTTER_OK) return st;
            for (i = 0; i < 6; ++i)
                if (z[i].re >= 0.0 && !(c.s2 == 0.0 && flt_abs(z[i]) <= 1e-9)) crossed = -2;
        }
        if (j > 0) {
            for (w = 0; w < 2; ++w) {
                double Vr;
                if (!(prev[w] > 0.0 && m[w] <= 0.0)) continue;
                pc.which = w;
                st = flt_brent(flt_p_margin_fn, &pc, Vprev, V, prev[w], m[w], r.tol, r.max_iter, &Vr);
                if (st != FLUTTER_OK) return st;
                if (Vr < best) { best = Vr; crossed = w; }
            }
        }
        if (crossed == -2) return FLUTTER_EUNSTABLE;
        if (crossed >= 0) {
            double cc[5], wbar;
            if (crossed == 0) {
                out->speed = best;
                out->onset = 1;
                out->branch = 0;
                out->freq = out->k = 0.0;
                out->divergence = 1;
                return FLUTTER_OK;
            }
            if (r.p_aero == FLUTTER_P_JONES) return flt_p_jones_point(&c, r.inv_beta, best, out);
            flt_p_quartic(&c, r.p_aero, r.inv_beta, best, cc);
            /* the critical pair p = i wbar: wbar^2 = c1/c3, or -c2/(2 c4) when even */
            wbar = r.p_aero == FLUTTER_P_STEADY ? FLUTTER_SQRT(cc[2] / (2.0 * cc[0]))
                                                : FLUTTER_SQRT(cc[3] / cc[1]);
            /* a pair that met off the imaginary axis (rounding at a nearly
               singular quartic) has no frequency to report */
            if (!flt_finite(wbar) || !(wbar > 0.0)) return FLUTTER_ENOCONV;
            out->speed = best;
            out->onset = 1;
            out->branch = 0;
            out->k = wbar;
            out->freq = wbar * best;
            out->divergence = 0;
            if (r.p_aero != FLUTTER_P_STEADY) {
                /* branch: is the critical pair the lower-frequency one? */
                flutter_complex z[4];
                if (flt_real_poly_roots(4, cc, z) == FLUTTER_OK) {
                    double other = 0.0;
                    int i;
                    for (i = 0; i < 4; ++i)
                        if (z[i].im > 0.0 && FLUTTER_FABS(z[i].im - wbar) > 1e-6 * wbar) other = z[i].im;
                    out->branch = other > wbar ? 0 : 1;
                }
            }
            return FLUTTER_OK;
        }
        prev[0] = m[0];
        prev[1] = m[1];
        Vprev = V;
    }
    return FLUTTER_NO_FLUTTER;
}

/* ------------------------------------------------------------------------ */
/* State-space models of the section and their time response               */
/* ------------------------------------------------------------------------ */

#define FLTI_SS_MAX 8   /* states: h/b, alpha, their rates, two lags, two gust lags */

/* Kussner's function in Jones-type form, psi(s) = 1 - 0.5 e^{-0.13 s} -
   0.5 e^{-s}: its transfer function 0.065/(p + 0.13) + 0.5/(p + 1). */
static const double flt_kussner_b[2] = { 0.13, 1.0 };
static const double flt_kussner_rho[2] = { 0.065, 0.5 };

/* The section's real state-space model at speed V, time in units of
   1/w_alpha (so the eigenvalues are s/w_alpha = p V). With u = (h/b,
   alpha) and ' = d/d(w_alpha t), p = lambda / V turns det[p^2 M + K/V^2 +
   Ahat(p)] into (M + Anc2) u'' + V Anc1 u' + K u + c Cq = 0, where
   q = 2 V^2 alpha + V (2 h'/b + (1 - 2a) alpha') is twice V^2 the
   three-quarter-chord angle (q = 2 V^2 alpha for steady aerodynamics) and
   Cq the circulatory factor applied to it: C q (C = 1/beta) for constant C,
   C (q/2 + z_0 + z_1) with Jones's lags z_j' = rho_j V q - b_j V z_j.
   gust: an input w = w_g/U (the gust angle, upward) adding 2 V^2 w to q
   through Kussner's lags y_j' = rho_j V 2 V^2 w - b_j V y_j (with Jones;
   directly for the constant-C models), and the outputs c_l (lift, up, over
   q 2b) and c_m (moment about the elastic axis, nose up, over q (2b)^2):
   c_l = -pi F_h / V^2, c_m = pi F_alpha / (2 V^2), F = -(Anc2 u'' + V Anc1
   u' + c Cq). A is n x n row-major, B n x 1, Cm 2 x n, Dm 2 x 1. */
static int flt_ss_build(const flt_sec *c, const flt_opts *r, double V, int gust, double *A, double *B, double *Cm,
                        double *Dm)
{
    int jones = r->p_aero == FLUTTER_P_JONES, nc = r->p_aero != FLUTTER_P_STEADY;
    int n = jones ? (gust ? 8 : 6) : 4, i, j;
    double a = c->a, C = r->inv_beta, c2 = -(0.5 + a), rho[2];
    double Ma[4], G[4], det, Da[4], K[4], w0[2], w1[2], au[2], av[2], az = jones ? C : 0.0, ag;
    double R[2][FLTI_SS_MAX], Bu[2];   /* u'' = R x + Bu w */
    flt_jones_rho(rho);
    Ma[0] = c->mu + (nc ? 1.0 : 0.0);          Ma[1] = c->mu * c->x - (nc ? a : 0.0);
    Ma[2] = Ma[1];                              Ma[3] = c->mu * c->r2 + (nc ? 0.125 + a * a : 0.0);
    det = Ma[0] * Ma[3] - Ma[1] * Ma[2];
    if (!(det > 0.0)) return FLUTTER_EINVAL;
    G[0] = Ma[3] / det; G[1] = -Ma[1] / det; G[2] = -Ma[2] / det; G[3] = Ma[0] / det;
    Da[0] = 0.0; Da[1] = nc ? V : 0.0; Da[2] = 0.0; Da[3] = nc ? V * (0.5 - a) : 0.0;
    K[0] = c->mu * c->s2; K[1] = 0.0; K[2] = 0.0; K[3] = c->mu * c->r2;
    w0[0] = 0.0; w0[1] = 2.0;
    w1[0] = nc ? 2.0 : 0.0; w1[1] = nc ? 1.0 - 2.0 * a : 0.0;
    /* Cq = au.u + av.u' + az (z_0 + z_1) + ag (gust) */
    for (i = 0; i < 2; ++i) {
        au[i] = (jones ? 0.5 : 1.0) * C * V * V * w0[i];
        av[i] = (jones ? 0.5 : 1.0) * C * V * w1[i];
    }
    ag = jones ? 0.0 : C * 2.0 * V * V;   /* constant C: the gust angle acts at once */
    for (i = 0; i < n * n; ++i) A[i] = 0.0;
    A[0 * n + 2] = 1.0;
    A[1 * n + 3] = 1.0;
    for (i = 0; i < 2; ++i) {
        /* u''_i = -sum_m G_im [K u + Da u' + c_m Cq]_m */
        double ci[2];
        ci[0] = G[i * 2 + 0] * 1.0 + G[i * 2 + 1] * c2;   /* (G c)_i */
        ci[1] = 0.0;
        for (j = 0; j < 2; ++j) {
            R[i][j] = -(G[i * 2 + 0] * K[0 * 2 + j] + G[i * 2 + 1] * K[1 * 2 + j]) - ci[0] * au[j];
            R[i][2 + j] = -(G[i * 2 + 0] * Da[0 * 2 + j] + G[i * 2 + 1] * Da[1 * 2 + j]) - ci[0] * av[j];
        }
        for (j = 4; j < n; ++j) R[i][j] = -ci[0] * az;
        Bu[i] = -ci[0] * ag;
        for (j = 0; j < n; ++j) A[(2 + i) * n + j] = R[i][j];
    }
    if (jones) {
        for (i = 0; i < 2; ++i) {
            double *row = &A[(4 + i) * n];
            for (j = 0; j < 2; ++j) {
                row[j] = rho[i] * V * V * V * w0[j];
                row[2 + j] = rho[i] * V * V * w1[j];
            }
            row[4 + i] = -flt_jones_b[i] * V;
        }
        if (gust)
            for (i = 0; i < 2; ++i) A[(6 + i) * n + 6 + i] = -flt_kussner_b[i] * V;
    }
    if (!gust) return FLUTTER_OK;
    for (i = 0; i < n; ++i) B[i] = 0.0;
    B[2] = Bu[0];
    B[3] = Bu[1];
    if (jones)
        for (i = 0; i < 2; ++i) B[6 + i] = flt_kussner_rho[i] * V * 2.0 * V * V;
    /* outputs: F = -(Anc2 u'' + V Anc1 u' + c Cq); the gust lags enter Cq
       (with C) and u'' */
    {
        double An2[4], Cq[FLTI_SS_MAX], F[2][FLTI_SS_MAX], Fd[2];
        An2[0] = nc ? 1.0 : 0.0; An2[1] = nc ? -a : 0.0; An2[2] = An2[1]; An2[3] = nc ? 0.125 + a * a : 0.0;
        for (j = 0; j < n; ++j) Cq[j] = 0.0;
        for (j = 0; j < 2; ++j) {
            Cq[j] = au[j];
            Cq[2 + j] = av[j];
        }
        if (jones) {
            Cq[4] = Cq[5] = az;
            Cq[6] = Cq[7] = C;   /* the gust lags (gust is set here) */
            /* the gust lags also drive u'' */
            for (i = 0; i < 2; ++i) {
                double gc = G[i * 2 + 0] * 1.0 + G[i * 2 + 1] * c2;
                A[(2 + i) * n + 6] = A[(2 + i) * n + 7] = -gc * C;
                R[i][6] = R[i][7] = -gc * C;
            }
        }
        for (i = 0; i < 2; ++i) {
            double cc = i == 0 ? 1.0 : c2;
            for (j = 0; j < n; ++j) {
                double v = An2[i * 2 + 0] * R[0][j] + An2[i * 2 + 1] * R[1][j] + cc * Cq[j];
                if (j == 2 || j == 3) v += Da[i * 2 + (j - 2)];
                F[i][j] = -v;
            }
            Fd[i] = -(An2[i * 2 + 0] * Bu[0] + An2[i * 2 + 1] * Bu[1] + cc * ag);
        }
        for (j = 0; j < n; ++j) {
            Cm[j] = -FLTI_PI * F[0][j] / (V * V);
            Cm[n + j] = FLTI_PI * F[1][j] / (2.0 * V * V);
        }
        Dm[0] = -FLTI_PI * Fd[0] / (V * V);
        Dm[1] = FLTI_PI * Fd[1] / (2.0 * V * V);
    }
    return FLUTTER_OK;
}

static int flt_ss_common(const flutter_section *s, double speed, const flutter_options *o, int gust, double *A,
                         double *B, double *C, double *D, int capacity, int *n)
{
    flt_sec c;
    flt_opts r;
    double tA[FLTI_SS_MAX * FLTI_SS_MAX], tB[FLTI_SS_MAX], tC[2 * FLTI_SS_MAX], tD[2] = { 0.0, 0.0 };
    int st, nn, i;
    if (!n) return FLUTTER_EINVAL;
    *n = 0;
    if (!flt_speed_ok(speed) || capacity < 0 || (capacity > 0 && !A)) return FLUTTER_EINVAL;
    if ((st = flt_check_section(s, &c)) != FLUTTER_OK) return st;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    nn = r.p_aero == FLUTTER_P_JONES ? (gust ? 8 : 6) : 4;
    *n = nn;
    if (!A && capacity == 0) return FLUTTER_OK;
    if (capacity < nn * nn) return FLUTTER_ESIZE;
    if (gust && (!B || !C || !D)) return FLUTTER_EINVAL;
    if ((st = flt_ss_build(&c, &r, speed, gust, tA, tB, tC, tD)) != FLUTTER_OK) return st;
    for (i = 0; i < nn * nn; ++i) A[i] = tA[i];
    if (gust) {
        for (i = 0; i < nn; ++i) {
            B[i] = tB[i];
            C[i] = tC[i];
            C[nn + i] = tC[nn + i];
        }
        D[0] = tD[0];
        D[1] = tD[1];
    }
    for (i = 0; i < nn * nn; ++i)
        if (!flt_finite(A[i])) return FLUTTER_EINVAL;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_state_space(const flutter_section *s, double speed, const flutter_options *o, double *A,
                                    int capacity, int *n)
{
    return flt_ss_common(s, speed, o, 0, A, 0, 0, 0, capacity, n);
}

FLUTTER_DEF int flutter_gust_state_space(const flutter_section *s, double speed, const flutter_options *o,
                                         double *A, double *B, double *C, double *D, int capacity, int *n)
{
    return flt_ss_common(s, speed, o, 1, A, B, C, D, capacity, n);
}

FLUTTER_DEF int flutter_aero_state_space(double a, double speed, const flutter_options *o, double *A, double *B,
                                         double *C, double *D, int capacity, int *n)
{
    /* The aerodynamics alone: inputs (h/b, alpha, h'/b, alpha', h''/b,
       alpha''), outputs (c_l, c_m) as in flt_ss_build, states Jones's two
       lags (none for constant C). */
    flt_opts r;
    double Cf, c2 = -(0.5 + a), rho[2], w0[2], w1[2], An1[4], An2[4], V = speed;
    int st, nn, nc, jones, i, j;
    if (!n) return FLUTTER_EINVAL;
    *n = 0;
    if (!flt_finite(a) || !flt_speed_ok(speed) || capacity < 0 || (capacity > 0 && !A)) return FLUTTER_EINVAL;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    jones = r.p_aero == FLUTTER_P_JONES;
    nc = r.p_aero != FLUTTER_P_STEADY;
    nn = jones ? 2 : 0;
    *n = nn;
    if (!A && capacity == 0 && (nn > 0 || !D)) return FLUTTER_OK;
    if (capacity < nn * nn) return FLUTTER_ESIZE;
    if (!D || !C || (nn > 0 && !B)) return FLUTTER_EINVAL;
    Cf = r.inv_beta;
    flt_jones_rho(rho);
    w0[0] = 0.0; w0[1] = 2.0;
    w1[0] = nc ? 2.0 : 0.0; w1[1] = nc ? 1.0 - 2.0 * a : 0.0;
    An2[0] = nc ? 1.0 : 0.0; An2[1] = nc ? -a : 0.0; An2[2] = An2[1]; An2[3] = nc ? 0.125 + a * a : 0.0;
    An1[0] = 0.0; An1[1] = nc ? 1.0 : 0.0; An1[2] = 0.0; An1[3] = nc ? 0.5 - a : 0.0;
    for (i = 0; i < nn; ++i) {
        for (j = 0; j < nn; ++j) A[i * nn + j] = i == j ? -flt_jones_b[i] * V : 0.0;
        for (j = 0; j < 2; ++j) {
            B[i * 6 + j] = rho[i] * V * V * V * w0[j];
            B[i * 6 + 2 + j] = rho[i] * V * V * w1[j];
            B[i * 6 + 4 + j] = 0.0;
        }
    }
    for (i = 0; i < 2; ++i) {
        /* F_i = -(Anc2 u'' + V Anc1 u' + c_i Cq); c_l = -pi F_h / V^2, c_m = pi F_alpha / (2 V^2) */
        double ci = i == 0 ? 1.0 : c2, sc = i == 0 ? FLTI_PI / (V * V) : -FLTI_PI / (2.0 * V * V);
        double f = jones ? 0.5 : 1.0;
        for (j = 0; j < 2; ++j) {
            D[i * 6 + j] = sc * ci * Cf * f * V * V * w0[j];
            D[i * 6 + 2 + j] = sc * (V * An1[i * 2 + j] + ci * Cf * f * V * w1[j]);
            D[i * 6 + 4 + j] = sc * An2[i * 2 + j];
        }
        for (j = 0; j < nn; ++j) C[i * nn + j] = sc * ci * Cf;
    }
    return FLUTTER_OK;
}

/* e^M for a real m x m matrix (m <= FLTI_SS_MAX + 1): scaled by 2^-q to a
   norm below 1/2, Taylor to 20 terms (truncation below 1e-25 of the
   scaled norm), squared q times. */
static void flt_expm(int m, const double *M, double *E)
{
    double S[(FLTI_SS_MAX + 1) * (FLTI_SS_MAX + 1)] = { 0.0 }, T[(FLTI_SS_MAX + 1) * (FLTI_SS_MAX + 1)] = { 0.0 };
    double W[(FLTI_SS_MAX + 1) * (FLTI_SS_MAX + 1)], nrm = 0.0, f = 1.0;
    int i, j, l, q = 0, t;
    for (i = 0; i < m; ++i) {
        double rs = 0.0;
        for (j = 0; j < m; ++j) rs += FLUTTER_FABS(M[i * m + j]);
        if (rs > nrm) nrm = rs;
    }
    while (nrm * f > 0.5 && q < 1100) { f *= 0.5; ++q; }
    for (i = 0; i < m * m; ++i) {
        S[i] = M[i] * f;
        E[i] = (i % (m + 1) == 0) ? 1.0 : 0.0;
        T[i] = E[i];
    }
    for (t = 1; t <= 20; ++t) {
        /* T <- T S / t, E += T */
        for (i = 0; i < m; ++i)
            for (j = 0; j < m; ++j) {
                double v = 0.0;
                for (l = 0; l < m; ++l) v += T[i * m + l] * S[l * m + j];
                W[i * m + j] = v / (double)t;
            }
        for (i = 0; i < m * m; ++i) {
            T[i] = W[i];
            E[i] += W[i];
        }
    }
    for (; q > 0; --q) {
        for (i = 0; i < m; ++i)
            for (j = 0; j < m; ++j) {
                double v = 0.0;
                for (l = 0; l < m; ++l) v += E[i * m + l] * E[l * m + j];
                W[i * m + j] = v;
            }
        for (i = 0; i < m * m; ++i) E[i] = W[i];
    }
}

FLUTTER_DEF int flutter_time_response(int n, const double *A, const double *B, const double *x0, double input,
                                      double dt, int steps, double *x, int capacity, int *count)
{
    double Maug[(FLTI_SS_MAX + 1) * (FLTI_SS_MAX + 1)], E[(FLTI_SS_MAX + 1) * (FLTI_SS_MAX + 1)];
    int m = n + 1, i, j, t;
    if (!count) return FLUTTER_EINVAL;
    *count = 0;
    if (n < 1 || n > FLTI_SS_MAX || !A || !x0 || steps < 0 || steps > 10000000 || !flt_finite(dt) || !(dt > 0.0)
        || !flt_finite(input) || capacity < 0 || (capacity > 0 && !x))
        return FLUTTER_EINVAL;
    for (i = 0; i < n * n; ++i)
        if (!flt_finite(A[i])) return FLUTTER_EINVAL;
    for (i = 0; i < n; ++i)
        if (!flt_finite(x0[i]) || (B && !flt_finite(B[i]))) return FLUTTER_EINVAL;
    *count = (steps + 1) * n;
    if (!x && capacity == 0) return FLUTTER_OK;
    if (capacity < *count) return FLUTTER_ESIZE;
    /* exact for a constant input: e^{[A B; 0 0] dt} = [Phi Gamma; 0 1] */
    for (i = 0; i < m * m; ++i) Maug[i] = 0.0;
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) Maug[i * m + j] = A[i * n + j] * dt;
        Maug[i * m + n] = B ? B[i] * dt : 0.0;
    }
    flt_expm(m, Maug, E);
    for (i = 0; i < n; ++i) x[i] = x0[i];
    for (t = 1; t <= steps; ++t) {
        const double *xp = &x[(t - 1) * n];
        double *xn = &x[t * n];
        for (i = 0; i < n; ++i) {
            double v = E[i * m + n] * input;
            for (j = 0; j < n; ++j) v += E[i * m + j] * xp[j];
            xn[i] = v;
        }
        for (i = 0; i < n; ++i)
            if (!flt_finite(xn[i])) return FLUTTER_ERANGE;
    }
    return FLUTTER_OK;
}

/* ------------------------------------------------------------------------ */
/* p-k method and divergence of the section                                 */
/* ------------------------------------------------------------------------ */

/* B(k) = k^2 A(k), finite as k -> 0 where the p-k iteration of an
   aperiodic root ends. */
static int flt_aero_k2(const flt_opts *r, double a, double k, flutter_complex B[4])
{
    int i, st;
    if (k < FLTI_K_FLOOR) {
        /* k^2 A(k) at the floor of the accepted k range; exact for C(k) = 1 + O(k ln k) */
        k = FLTI_K_FLOOR;
    }
    if ((st = flt_aero(r, a, k, B)) != FLUTTER_OK) return st;
    for (i = 0; i < 4; ++i) B[i] = flt_scale(B[i], k * k);
    return FLUTTER_OK;
}

/* The section's p-k model: both roots p (Im p >= 0) of
   det[p^2 M + (1 + i g) K / V^2 - B(k)] = 0, B = k^2 A(k) (finite as
   k -> 0), a quadratic in P = p^2: A2 P^2 + A1 P + A0 = 0 with
     d1 = mu sigma^2 (1 + i g) / V^2 - B_hh,   d2 = mu r2 (1 + i g) / V^2 - B_aa,
     A2 = mu^2 (r2 - x^2),   A1 = mu d2 + mu r2 d1 + mu x (B_ha + B_ah),
     A0 = d1 d2 - B_ha B_ah.
   Structural damping o->g as (1 + i g) K, so that at p = ik this is the
   K-method's determinant with available damping g. With Theodorsen's
   aerodynamics every entry of B is affine in C, q = C k and k:
     B_hh = k^2 - 2 i q,            B_ha = -a k^2 - i k - 2 C - 2 (1/2 - a) i q,
     B_ah = -a k^2 + 2 (1/2 + a) i q,
     B_aa = (1/8 + a^2) k^2 - (1/2 - a) i k + 2 (1/2 + a) C + 2 (1/4 - a^2) i q,
   and with dz (above the floor) dz[3 i] = dp/dk at fixed V from C' =
   dC/dk, dz[3 i + 1] = dp/dV at fixed k (only K / V^2 depends on V), and
   dz[3 i + 2] = d2p/dk2 from C'': with D = 2 A2 P + A1 (-d and +d at the
   two roots, d = sqrt(A1^2 - 4 A2 A0)), P' = -(A1' P + A0') / D and
   P'' = -(2 A2 P'^2 + 2 A1' P' + A1'' P + A0'') / D, then p' = P' / (2 p)
   and p'' = (P'' - 2 p'^2) / (2 p). Written out in real arithmetic: this
   is the inner loop of every section p-k solve. */
/* What the section's p-k roots keep for their derivatives (aux). */
enum { FLTI_SA_OK, FLTI_SA_K, FLTI_SA_V, FLTI_SA_C, FLTI_SA_B = FLTI_SA_C + 2, FLTI_SA_D1 = FLTI_SA_B + 8,
       FLTI_SA_D2 = FLTI_SA_D1 + 2, FLTI_SA_DISC = FLTI_SA_D2 + 2, FLTI_SA_P = FLTI_SA_DISC + 2,
       FLTI_SA_Z = FLTI_SA_P + 4, FLTI_SA_END = FLTI_SA_Z + 4 };

typedef char flt_sec_aux_fits[FLTI_SA_END <= FLTI_PKAUX ? 1 : -1];

static flutter_complex flt_aux_c(const double *aux, int at) { return flt_c(aux[at], aux[at + 1]); }
static void flt_aux_put(double *aux, int at, flutter_complex z) { aux[at] = z.re; aux[at + 1] = z.im; }

static int flt_sec_pkroots(const void *model, double V, double k, flutter_complex *z, double *aux)
{
    const flt_sec *s = (const flt_sec *)model;
    const flt_opts *r = s->r;
    double mu = s->mu, g = r->g, mur2 = mu * s->r2, mx = mu * s->x, A2 = mu * mu * (s->r2 - s->x * s->x);
    double iv2 = 1.0 / (V * V), ms = mu * s->s2 * iv2, mr = mur2 * iv2;
    double a = s->a, hm = 0.5 - a, hp = 0.5 + a, qq = 0.25 - a * a, e0 = 0.125 + a * a;
    double b0r, b0i, b1r, b1i, b2r, b2i, b3r, b3i, d1r, d1i, d2r, d2i, A1r, A1i, A0r, A0i, qr, qi;
    flutter_complex d, P[2], C0 = flt_c(0.0, 0.0);
    int i, theo = !r->aero && k >= FLTI_K_FLOOR && flt_finite(k);
    if (theo) {
        double k2 = k * k, Cr, Ci, ckr, cki;
        FLUTTER_AERO_HOOK(k);
        C0 = flt_theodorsen_model(r, k);
        Cr = C0.re * r->inv_beta;
        Ci = C0.im * r->inv_beta;
        ckr = Cr * k;
        cki = Ci * k;   /* i q = (-cki, ckr) */
        b0r = k2 + 2.0 * cki;
        b0i = -2.0 * ckr;
        b1r = -a * k2 - 2.0 * Cr + 2.0 * hm * cki;
        b1i = -k - 2.0 * Ci - 2.0 * hm * ckr;
        b2r = -a * k2 - 2.0 * hp * cki;
        b2i = 2.0 * hp * ckr;
        b3r = e0 * k2 + 2.0 * hp * Cr - 2.0 * qq * cki;
        b3i = -hm * k + 2.0 * hp * Ci + 2.0 * qq * ckr;
    } else {
        flutter_complex B[4];
        int st = flt_aero_k2(r, s->a, k, B);
        if (st != FLUTTER_OK) return st;
        b0r = B[0].re; b0i = B[0].im; b1r = B[1].re; b1i = B[1].im;
        b2r = B[2].re; b2i = B[2].im; b3r = B[3].re; b3i = B[3].im;
    }
    d1r = ms - b0r;
    d1i = g * ms - b0i;
    d2r = mr - b3r;
    d2i = g * mr - b3i;
    A1r = mu * d2r + mur2 * d1r + mx * (b1r + b2r);
    A1i = mu * d2i + mur2 * d1i + mx * (b1i + b2i);
    A0r = d1r * d2r - d1i * d2i - (b1r * b2r - b1i * b2i);
    A0i = d1r * d2i + d1i * d2r - (b1r * b2i + b1i * b2r);
    /* the roots as flt_quadratic takes them (no cancellation) */
    d = flt_sqrt(flt_c(A1r * A1r - A1i * A1i - 4.0 * A2 * A0r, 2.0 * A1r * A1i - 4.0 * A2 * A0i));
    if (A1r * d.re + A1i * d.im < 0.0) d = flt_c(-d.re, -d.im);
    qr = -0.5 * (A1r + d.re);
    qi = -0.5 * (A1i + d.im);
    P[0] = flt_c(qr / A2, qi / A2);
    P[1] = (qr == 0.0 && qi == 0.0) ? flt_c(0.0, 0.0) : flt_div(flt_c(A0r, A0i), flt_c(qr, qi));
    for (i = 0; i < 2; ++i) {
        z[i] = flt_sqrt(P[i]);
        if (z[i].im < 0.0) z[i] = flt_c(-z[i].re, -z[i].im);
        if (!flt_cfinite(z[i])) return FLUTTER_ENOCONV;
    }
    if (aux) {
        aux[FLTI_SA_OK] = theo;
        aux[FLTI_SA_K] = k;
        aux[FLTI_SA_V] = V;
        flt_aux_put(aux, FLTI_SA_C, C0);
        flt_aux_put(aux, FLTI_SA_B, flt_c(b0r, b0i));
        flt_aux_put(aux, FLTI_SA_B + 2, flt_c(b1r, b1i));
        flt_aux_put(aux, FLTI_SA_B + 4, flt_c(b2r, b2i));
        flt_aux_put(aux, FLTI_SA_B + 6, flt_c(b3r, b3i));
        flt_aux_put(aux, FLTI_SA_D1, flt_c(d1r, d1i));
        flt_aux_put(aux, FLTI_SA_D2, flt_c(d2r, d2i));
        flt_aux_put(aux, FLTI_SA_DISC, d);
        flt_aux_put(aux, FLTI_SA_P, P[0]);
        flt_aux_put(aux, FLTI_SA_P + 2, P[1]);
        flt_aux_put(aux, FLTI_SA_Z, z[0]);
        flt_aux_put(aux, FLTI_SA_Z + 2, z[1]);
    }
    return FLUTTER_OK;
}

/* Root i's dp/dk, dp/dV and d2p/dk2 (dz[0..2]) from what its roots call
   kept (Theodorsen's aerodynamics above the floor; ENOCONV otherwise). */
static int flt_sec_pkdroots(const void *model, const double *aux, int i, flutter_complex *dz)
{
    const flt_sec *s = (const flt_sec *)model;
    const flt_opts *r = s->r;
    double mu = s->mu, g = r->g, mur2 = mu * s->r2, mx = mu * s->x, A2 = mu * mu * (s->r2 - s->x * s->x);
    double k = aux[FLTI_SA_K], V = aux[FLTI_SA_V], iv2 = 1.0 / (V * V), ms = mu * s->s2 * iv2, mr = mur2 * iv2;
    double a = s->a, hm = 0.5 - a, hp = 0.5 + a, qq = 0.25 - a * a, e0 = 0.125 + a * a, ib = r->inv_beta;
    flutter_complex C0 = flt_aux_c(aux, FLTI_SA_C), Cpp, Cp, b1, b2, D1, D2, d, P, z;
    flutter_complex E0, E1, E2, E3, F0, F1, F2, F3, kA1, kA0, kkA1, kkA0, vA1, vA0, f, half, pk, Pk, X;
    double cpr, cpi, cppr, cppi, qdr, qdi, qer, qei, dv, vs;
    if (aux[FLTI_SA_OK] == 0.0) return FLUTTER_ENOCONV;
    Cp = flt_theodorsen_d2(r, k, C0, &Cpp);
    cpr = Cp.re * ib; cpi = Cp.im * ib; cppr = Cpp.re * ib; cppi = Cpp.im * ib;
    qdr = C0.re * ib + k * cpr;   /* q' = C + k C', i q' = (-qdi, qdr) */
    qdi = C0.im * ib + k * cpi;
    qer = 2.0 * cpr + k * cppr;   /* q'' = 2 C' + k C'' */
    qei = 2.0 * cpi + k * cppi;
    E0 = flt_c(2.0 * k + 2.0 * qdi, -2.0 * qdr);                                   /* B' */
    E1 = flt_c(-2.0 * a * k - 2.0 * cpr + 2.0 * hm * qdi, -1.0 - 2.0 * cpi - 2.0 * hm * qdr);
    E2 = flt_c(-2.0 * a * k - 2.0 * hp * qdi, 2.0 * hp * qdr);
    E3 = flt_c(2.0 * e0 * k + 2.0 * hp * cpr - 2.0 * qq * qdi, -hm + 2.0 * hp * cpi + 2.0 * qq * qdr);
    F0 = flt_c(2.0 + 2.0 * qei, -2.0 * qer);                                       /* B'' */
    F1 = flt_c(-2.0 * a - 2.0 * cppr + 2.0 * hm * qei, -2.0 * cppi - 2.0 * hm * qer);
    F2 = flt_c(-2.0 * a - 2.0 * hp * qei, 2.0 * hp * qer);
    F3 = flt_c(2.0 * e0 + 2.0 * hp * cppr - 2.0 * qq * qei, 2.0 * hp * cppi + 2.0 * qq * qer);
    b1 = flt_aux_c(aux, FLTI_SA_B + 2);
    b2 = flt_aux_c(aux, FLTI_SA_B + 4);
    D1 = flt_aux_c(aux, FLTI_SA_D1);
    D2 = flt_aux_c(aux, FLTI_SA_D2);
    /* d1' = -B_hh', d2' = -B_aa' (and the same for the second derivatives) */
    kA1 = flt_sub(flt_scale(flt_add(E1, E2), mx), flt_add(flt_scale(E3, mu), flt_scale(E0, mur2)));
    kA0 = flt_scale(flt_add(flt_add(flt_mul(E0, D2), flt_mul(D1, E3)), flt_add(flt_mul(E1, b2), flt_mul(b1, E2))), -1.0);
    kkA1 = flt_sub(flt_scale(flt_add(F1, F2), mx), flt_add(flt_scale(F3, mu), flt_scale(F0, mur2)));
    kkA0 = flt_sub(flt_sub(flt_scale(flt_mul(E0, E3), 2.0), flt_add(flt_mul(F0, D2), flt_mul(D1, F3))),
                   flt_add(flt_add(flt_mul(F1, b2), flt_mul(b1, F2)), flt_scale(flt_mul(E1, E2), 2.0)));
    /* in V: d1 and d2 scale with 1/V^2, A1_V = vs (1 + i g), A0_V = (1 + i g) x */
    dv = -2.0 / V;
    vs = dv * (mu * mr + mur2 * ms);
    vA1 = flt_c(vs, g * vs);
    vA0 = flt_mul(flt_c(1.0, g), flt_add(flt_scale(D2, dv * ms), flt_scale(D1, dv * mr)));
    d = flt_aux_c(aux, FLTI_SA_DISC);
    P = flt_aux_c(aux, FLTI_SA_P + 2 * i);
    z = flt_aux_c(aux, FLTI_SA_Z + 2 * i);
    /* D = 2 A2 P + A1 is -d at root 0, +d at root 1; f = -1 / (2 p D) */
    f = flt_div(flt_c(i == 0 ? 0.5 : -0.5, 0.0), flt_mul(z, d));
    half = flt_mul(i == 0 ? d : flt_c(-d.re, -d.im), f);   /* 1 / (2 p) = -D f */
    pk = flt_mul(flt_add(flt_mul(kA1, P), kA0), f);
    dz[0] = pk;
    dz[1] = flt_mul(flt_add(flt_mul(vA1, P), vA0), f);
    Pk = flt_scale(flt_mul(z, pk), 2.0);
    X = flt_add(flt_add(flt_scale(flt_mul(Pk, Pk), 2.0 * A2), flt_scale(flt_mul(kA1, Pk), 2.0)),
                flt_add(flt_mul(kkA1, P), kkA0));
    /* P'' = -X / D = 2 p f X, p'' = (P'' - 2 p'^2) / (2 p) */
    dz[2] = flt_mul(flt_sub(flt_scale(flt_mul(X, flt_mul(z, f)), 2.0), flt_scale(flt_mul(pk, pk), 2.0)), half);
    return flt_cfinite(dz[0]) && flt_cfinite(dz[1]) && flt_cfinite(dz[2]) ? FLUTTER_OK : FLUTTER_ENOCONV;
}

/* Wind-off coupled natural frequencies Omega_1 <= Omega_2 of M, K. */
static void flt_natural_freqs(const flt_sec *s, double om[2])
{
    /* det(diag(s2, r2) - W [[1, x], [x, r2]]) = 0, W = Omega^2:
       (r2 - x^2) W^2 - (s2 r2 + r2) W + s2 r2 = 0 */
    double qa = s->r2 - s->x * s->x, qb = -(s->s2 * s->r2 + s->r2), qc = s->s2 * s->r2;
    double d = FLUTTER_SQRT(qb * qb - 4.0 * qa * qc), t = -0.5 * (qb - d);
    double w1 = qc / t, w2 = t / qa;
    om[0] = FLUTTER_SQRT(w1 < w2 ? w1 : w2);
    om[1] = FLUTTER_SQRT(w1 < w2 ? w2 : w1);
}

typedef struct flt_sec_models {
    flt_sec c;
    flt_opts r;
    flt_kmodel km;
    flt_pkmodel pm;
    double om[2];
} flt_sec_models;

/* The p-k model of a section-like system (speeds in b w_alpha, no mode
   shapes): the two-DOF section and the flap section. */
static void flt_pkmodel_section(flt_pkmodel *pm, const void *model, flt_pkroots_fn roots, flt_pkdroots_fn droots,
                                int n, const double *wn, const flt_kmodel *km)
{
    pm->model = model;
    pm->roots = roots;
    pm->droots = droots;
    pm->vec = 0;
    pm->near = 0;
    pm->n = n;
    pm->uref = 1.0;
    pm->kfloor = FLTI_K_FLOOR;
    pm->wn = wn;
    pm->km = km;
    pm->fscale = 1.0;
}

static int flt_sec_pk_setup(const flutter_section *s, const flutter_options *o, flt_sec_models *x)
{
    int st = flt_section_setup(s, o, &x->c, &x->r);
    if (st != FLUTTER_OK) return st;
    flt_natural_freqs(&x->c, x->om);
    flt_sec_kmodel(&x->c, &x->km);
    flt_pkmodel_section(&x->pm, &x->c, flt_sec_pkroots, x->r.aero == 0 ? flt_sec_pkdroots : 0, 2, x->om, &x->km);
    return FLUTTER_OK;
}

static void flt_mode_out(double V, flutter_complex p, int it, flutter_mode *m)
{
    m->freq = V * p.im;
    m->decay = V * p.re;
    m->k = p.im;
    m->iterations = it;
}

FLUTTER_DEF int flutter_pk(const flutter_section *s, double speed, const flutter_options *o,
                           flutter_mode modes[2])
{
    flt_sec_models x;
    int st;
    if (!modes || !flt_speed_ok(speed)) return FLUTTER_EINVAL;
    if ((st = flt_sec_pk_setup(s, o, &x)) != FLUTTER_OK) return st;
    return flt_pk_at_speed(&x.pm, &x.r, speed, modes);
}

/* Static divergence: det[K / V^2 - B(0)] = 0 with B(0) = lim k^2 A(k), a
   quadratic in w = 1/V^2, (mu s2 w - B0)(mu r2 w - B3) - B1 B2 = 0; the
   largest positive root is the lowest divergence speed. Theodorsen's
   limits are exact (l_alpha k^2 -> -2 C(0), m_alpha k^2 -> (1 + 2a) C(0),
   C(0) = 1/beta, the rest -> 0); user aerodynamics are extrapolated to
   k = 0 from three small k (flt_extrap0). Structural damping, which has no meaning at zero
   frequency, is not read. *V = FLTI_HUGE where the section never diverges. */
static int flt_sec_divergence(const flt_sec *s, const flt_opts *r, double *V)
{
    double B0, B1, B2, B3, qa, qb, qc, w = -1.0;
    *V = FLTI_HUGE;
    if (r->aero) {
        flutter_complex B[3][4];
        int st, q, i;
        for (q = 0; q < 3; ++q) {
            double k = FLTI_K_EXTRAP * (double)(1 << q);
            if ((st = flt_aero(r, s->a, k, B[q])) != FLUTTER_OK) return st;
            for (i = 0; i < 4; ++i) B[q][i] = flt_scale(B[q][i], k * k);
        }
        for (i = 0; i < 4; ++i) B[0][i] = flt_extrap0(B[0][i], B[1][i], B[2][i]);
        B0 = B[0][0].re; B1 = B[0][1].re; B2 = B[0][2].re; B3 = B[0][3].re;
    } else {
        B0 = 0.0; B1 = -2.0 * r->inv_beta; B2 = 0.0; B3 = (1.0 + 2.0 * s->a) * r->inv_beta;
    }
    qa = s->mu * s->mu * s->s2 * s->r2;
    qb = -(s->mu * s->s2 * B3 + s->mu * s->r2 * B0);
    qc = B0 * B3 - B1 * B2;
    if (qa == 0.0) {
        if (qb != 0.0) w = -qc / qb;
    } else {
        double d = qb * qb - 4.0 * qa * qc;
        if (d >= 0.0) {
            double q = -0.5 * (qb + (qb >= 0.0 ? 1.0 : -1.0) * FLUTTER_SQRT(d)), w1 = q / qa, w2 = q != 0.0 ? qc / q : 0.0;
            w = w1 > w2 ? w1 : w2;
        }
    }
    if (w > 0.0 && flt_finite(w)) *V = 1.0 / FLUTTER_SQRT(w);
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_divergence(const flutter_section *s, const flutter_options *o, flutter_point *out)
{
    flt_sec c;
    flt_opts r;
    double V;
    int st;
    if (!out) return FLUTTER_EINVAL;
    if ((st = flt_section_setup(s, o, &c, &r)) != FLUTTER_OK) return st;
    if ((st = flt_sec_divergence(&c, &r, &V)) != FLUTTER_OK) return st;
    if (!(V < FLTI_HUGE)) return FLUTTER_NO_FLUTTER;
    out->speed = V;
    out->freq = 0.0;
    out->k = 0.0;
    out->branch = 0;
    out->onset = 1;
    out->divergence = 1;
    return FLUTTER_OK;
}

/* The first instability of a p-k sweep: its first onset, or the static
   divergence where that comes first; a mode lost before either is ENOCONV. */
static int flt_pk_first(const flt_sink *w, double lost, double vd, double v_lo, double v_hi, flt_cross *best)
{
    double vf = w->have_best ? w->best.speed : FLTI_HUGE;
    if (vd < v_lo) return FLUTTER_EUNSTABLE;
    if (vd <= v_hi && vd <= vf && vd <= lost) {
        best->speed = vd;
        best->freq = best->k = 0.0;
        best->branch = 0;
        best->onset = 1;
        best->divergence = 1;
        return FLUTTER_OK;
    }
    if (w->unstable_start) return FLUTTER_EUNSTABLE;
    if (lost < vf) return FLUTTER_ENOCONV;
    if (!w->have_best) return FLUTTER_NO_FLUTTER;
    *best = w->best;
    return FLUTTER_OK;
}

/* The first instability of a section-like p-k model whose divergence
   speed is vd: the sweep, then flt_pk_first. */
static int flt_pk_method_run(const flt_pkmodel *pm, const flt_opts *r, double vd, flutter_point *out)
{
    flt_sink w;
    flt_cross best;
    double lost;
    int st;
    flt_sink_init(&w);
    /* nothing past the divergence speed can be the first instability */
    if ((st = flt_pk_sweep(pm, r, &w, 0, 0, 0, vd * pm->uref, &lost)) != FLUTTER_OK) return st;
    if ((st = flt_pk_first(&w, lost, vd, r->v_min, r->v_max, &best)) != FLUTTER_OK) return st;
    flt_point_from(&best, out);
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_pk_method(const flutter_section *s, const flutter_options *o, flutter_point *out)
{
    flt_sec_models x;
    double vd;
    int st;
    if (!out) return FLUTTER_EINVAL;
    if ((st = flt_sec_pk_setup(s, o, &x)) != FLUTTER_OK) return st;
    if ((st = flt_sec_divergence(&x.c, &x.r, &vd)) != FLUTTER_OK) return st;
    return flt_pk_method_run(&x.pm, &x.r, vd, out);
}

FLUTTER_DEF int flutter_pk_table(const flutter_section *s, const flutter_options *o, const double *speeds,
                                 int n, flutter_mode *modes)
{
    int converged;
    return flutter_pk_table_converged(s, o, speeds, n, modes, &converged);
}

/* A p-k table of any model: the first row by rank from the wind-off
   frequencies, then every mode followed from speed to speed
   (flt_pk_follow); *converged counts the rows written. */
static int flt_pk_table(const flt_pkmodel *m, const flt_opts *r, const double *speeds, int n, flutter_mode *modes,
                        int *converged)
{
    flutter_complex prev[FLTI_NMAX], cur[FLTI_NMAX];
    flutter_mode m0[FLTI_NMAX];
    int st, i, j, it[FLTI_NMAX], nm = m->n;
    for (j = 0; j < n; ++j)
        if (!flt_speed_ok(speeds[j])) return FLUTTER_EINVAL;
    for (j = 0; j < n; ++j) {
        if (j == 0) {
            if ((st = flt_pk_at_speed(m, r, speeds[0], m0)) != FLUTTER_OK) return st;
            for (i = 0; i < nm; ++i) {
                cur[i] = flt_c(m0[i].decay, m0[i].freq);
                it[i] = m0[i].iterations;
            }
        } else if ((st = flt_pk_follow(m, r, speeds[j - 1], prev, speeds[j], cur, it)) != FLUTTER_OK) {
            return st;
        }
        for (i = 0; i < nm; ++i)
            flt_mode_out(speeds[j], flt_scale(cur[i], 1.0 / speeds[j]), it[i], &modes[nm * j + i]);
        for (i = 0; i < nm; ++i) prev[i] = cur[i];
        *converged = j + 1;
    }
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_pk_table_converged(const flutter_section *s, const flutter_options *o,
                                           const double *speeds, int n, flutter_mode *modes, int *converged)
{
    flt_sec_models x;
    int st;
    if (converged) *converged = 0;
    if (!speeds || !modes || !converged || n < 1) return FLUTTER_EINVAL;
    if ((st = flt_sec_pk_setup(s, o, &x)) != FLUTTER_OK) return st;
    return flt_pk_table(&x.pm, &x.r, speeds, n, modes, converged);
}

FLUTTER_DEF int flutter_natural_frequencies(const flutter_section *s, double omega[2])
{
    flt_sec c;
    int st;
    if (!omega) return FLUTTER_EINVAL;
    if ((st = flt_check_section(s, &c)) != FLUTTER_OK) return st;
    flt_natural_freqs(&c, omega);
    return FLUTTER_OK;
}

/* ------------------------------------------------------------------------ */
/* Design derivatives of the K-method flutter point                         */
/* ------------------------------------------------------------------------ */

/* At the crossing the branch root X(k, theta) of P = A2 X^2 + A1 X + A0 = 0
   and F = Im X - g Re X = 0 define k(theta): X_theta = -P_theta / P_X,
   dk/dtheta = -F_theta / F_k, dX/dtheta = X_theta + X_k dk/dtheta, and
   Omega = (Re X)^-1/2, V = Omega / k follow. Parameters in the order of
   flutter_section's fields (a, e, mu, r2, sigma), then g. */
static int flt_sec_sensitivity(const flt_sec *s, double k, double V, double d_speed[6], double d_freq[6])
{
    const flt_opts *r = s->r;
    flutter_complex C, u, v, P, Q, B, D, A1, A0, X[2], x, PX, Xk, du, dv, dP, dQ, dB, dD, dA1, dA0;
    flutter_complex Pt[5], Qt[5], Bt[5], Dt[5], A2t[5], iu;
    double w = 1.0 / k, w2 = w * w, A2 = s->A2, mu = s->mu, a = s->a, reX, Fk, Om, want, g = r->g;
    int i, pick;
    FLUTTER_AERO_HOOK(k);
    C = flt_theodorsen_model(r, k);
    u = flt_scale(C, r->inv_beta * w);
    v = flt_scale(u, w);
    P = flt_c(s->p0 + 2.0 * u.im, -2.0 * u.re);
    Q = flt_c(s->q0 + s->ta * v.re - s->qb * u.im, -s->qa * w + s->ta * v.im + s->qb * u.re);
    B = flt_c(s->b0 - 2.0 * v.re + s->ba * u.im, -w - 2.0 * v.im - s->ba * u.re);
    D = flt_c(s->b0 - s->ta * u.im, s->ta * u.re);
    A1 = flt_scale(flt_add(flt_scale(Q, s->s2), flt_scale(P, s->r2)), -mu);
    A0 = flt_sub(flt_mul(P, Q), flt_mul(B, D));
    if (A2 == 0.0) {
        X[0] = flt_scale(flt_div(A0, A1), -1.0);
        X[1] = flt_c(0.0, 0.0);
    } else {
        flt_quadratic(flt_c(A2, 0.0), A1, A0, X);
    }
    /* the crossing's root: Re X = 1/(V k)^2 */
    want = 1.0 / (V * k * V * k);
    pick = FLUTTER_FABS(X[0].re - want) <= FLUTTER_FABS(X[1].re - want) ? 0 : 1;
    x = X[pick];
    reX = x.re;
    if (!(reX > 0.0) || !(FLUTTER_FABS(reX - want) <= 1e-6 * want)) return FLUTTER_ENOCONV;
    PX = flt_add(flt_scale(x, 2.0 * A2), A1);
    /* a double root of the quadratic (the branches meet): no derivative */
    if (!(flt_abs(PX) > 1e-9 * (flt_abs(A1) + FLUTTER_FABS(A2) * flt_abs(x)))) return FLUTTER_ESINGULAR;
    /* X_k from dC/dk (as flt_sec_kroots) */
    du = flt_scale(flt_sub(flt_scale(flt_theodorsen_dk(r, k, C), r->inv_beta), u), w);
    dv = flt_scale(flt_sub(du, v), w);
    dP = flt_c(2.0 * du.im, -2.0 * du.re);
    dQ = flt_c(s->ta * dv.re - s->qb * du.im, s->qa * w2 + s->ta * dv.im + s->qb * du.re);
    dB = flt_c(-2.0 * dv.re + s->ba * du.im, w2 - 2.0 * dv.im - s->ba * du.re);
    dD = flt_c(-s->ta * du.im, s->ta * du.re);
    dA1 = flt_scale(flt_add(flt_scale(dQ, s->s2), flt_scale(dP, s->r2)), -mu);
    dA0 = flt_sub(flt_add(flt_mul(dP, Q), flt_mul(P, dQ)), flt_add(flt_mul(dB, D), flt_mul(B, dD)));
    Xk = flt_scale(flt_div(flt_add(flt_mul(dA1, x), dA0), PX), -1.0);
    Fk = Xk.im - g * Xk.re;
    /* a tangency: g touches the available damping without crossing it */
    if (!(FLUTTER_FABS(Fk) * k > 1e-9 * flt_abs(x))) return FLUTTER_ESINGULAR;
    /* the partial derivatives of P, Q, B, D and A2 for a, e, mu, r2, sigma */
    iu = flt_c(-u.im, u.re);
    for (i = 0; i < 5; ++i) Pt[i] = Qt[i] = Bt[i] = Dt[i] = A2t[i] = flt_c(0.0, 0.0);
    /* a: x = e - a and the coefficients: dl_a/da = dm_h/da = -1 + 2 i u,
       dm_a/da = 2a + i/k + 2 v - 4 a i u */
    Qt[0] = flt_add(flt_c(2.0 * a + 2.0 * v.re, w + 2.0 * v.im), flt_scale(iu, -4.0 * a));
    Bt[0] = flt_add(flt_c(-mu - 1.0, 0.0), flt_scale(iu, 2.0));
    Dt[0] = Bt[0];
    /* e */
    Bt[1] = Dt[1] = flt_c(mu, 0.0);
    /* mu: P = mu + l_h, Q = mu r2 + m_a, B = D - stuff = mu x + ... */
    Pt[2] = flt_c(1.0, 0.0);
    Qt[2] = flt_c(s->r2, 0.0);
    Bt[2] = Dt[2] = flt_c(s->x, 0.0);
    A2t[2] = flt_c(2.0 * mu * s->s2 * s->r2, 0.0);
    /* r2 */
    Qt[3] = flt_c(mu, 0.0);
    A2t[3] = flt_c(mu * mu * s->s2, 0.0);
    /* sigma (A1 and A2 through sigma^2) */
    A2t[4] = flt_c(2.0 * mu * mu * FLUTTER_SQRT(s->s2) * s->r2, 0.0);
    Om = 1.0 / FLUTTER_SQRT(reX);
    for (i = 0; i < 6; ++i) {
        flutter_complex A1t, A0t, Xt, dX;
        double Ft, dk, dOm;
        if (i < 5) {
            A1t = flt_scale(flt_add(flt_scale(Qt[i], s->s2), flt_scale(Pt[i], s->r2)), -mu);
            if (i == 2) A1t = flt_add(A1t, flt_scale(flt_add(flt_scale(Q, s->s2), flt_scale(P, s->r2)), -1.0));
            if (i == 3) A1t = flt_add(A1t, flt_scale(P, -mu));
            if (i == 4) A1t = flt_add(A1t, flt_scale(Q, -mu * 2.0 * FLUTTER_SQRT(s->s2)));
            A0t = flt_sub(flt_add(flt_mul(Pt[i], Q), flt_mul(P, Qt[i])), flt_add(flt_mul(Bt[i], D), flt_mul(B, Dt[i])));
            Xt = flt_scale(flt_div(flt_add(flt_add(flt_mul(A2t[i], flt_mul(x, x)), flt_mul(A1t, x)), A0t), PX), -1.0);
            Ft = Xt.im - g * Xt.re;
        } else {
            Xt = flt_c(0.0, 0.0);   /* g enters F only */
            Ft = -reX;
        }
        dk = -Ft / Fk;
        dX = flt_add(Xt, flt_scale(Xk, dk));
        dOm = -0.5 * Om * dX.re / reX;
        d_freq[i] = dOm;
        d_speed[i] = dOm / k - Om / (k * k) * dk;
        if (!flt_finite(d_freq[i]) || !flt_finite(d_speed[i])) return FLUTTER_ESINGULAR;
    }
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_k_sensitivity(const flutter_section *s, const flutter_options *o, flutter_point *p,
                                      flutter_sensitivity *d)
{
    flt_sec c;
    flt_opts r;
    flt_sink w;
    double ds[6], dw[6];
    int st;
    if (!p || !d) return FLUTTER_EINVAL;
    if ((st = flt_section_setup(s, o, &c, &r)) != FLUTTER_OK) return st;
    if (r.aero) return FLUTTER_EINVAL;   /* the a-derivative needs the coefficients' form */
    flt_sink_init(&w);
    if ((st = flt_sec_k_run(&c, &r, &w)) != FLUTTER_OK) return st;
    if ((st = flt_method_status(&w)) != FLUTTER_OK) return st;
    flt_point_from(&w.best, p);
    if ((st = flt_sec_sensitivity(&c, p->k, p->speed, ds, dw)) != FLUTTER_OK) return st;
    d->speed.a = ds[0]; d->speed.e = ds[1]; d->speed.mu = ds[2]; d->speed.r2 = ds[3]; d->speed.sigma = ds[4];
    d->freq.a = dw[0]; d->freq.e = dw[1]; d->freq.mu = dw[2]; d->freq.r2 = dw[3]; d->freq.sigma = dw[4];
    d->speed_g = ds[5];
    d->freq_g = dw[5];
    return FLUTTER_OK;
}

/* ------------------------------------------------------------------------ */
/* The control surface: three degrees of freedom with Theodorsen's flap    */
/* ------------------------------------------------------------------------ */

/* arccos c for -1 < c < 1 from the header's own functions (acos is not
   among the math overrides): Newton on cos x = c from pi/2 - c. */
static double flt_acos(double c)
{
    double x = FLTI_PI / 2.0 - c;
    int i;
    for (i = 0; i < 60; ++i) {
        double d = -FLUTTER_SIN(x), dx;
        if (d == 0.0) break;
        dx = (FLUTTER_COS(x) - c) / d;
        x -= dx;
        if (FLUTTER_FABS(dx) <= 1e-16 * (1.0 + FLUTTER_FABS(x))) break;
    }
    return x;
}

/* Theodorsen's T-functions of the hinge c (NACA Report 496), T[1..14]. */
static void flt_flap_T(double c, double a, double T[15])
{
    double s1 = FLUTTER_SQRT(1.0 - c * c), ac = flt_acos(c), c2 = c * c;
    T[0] = 0.0;
    T[1] = -s1 * (2.0 + c2) / 3.0 + c * ac;
    T[2] = c * (1.0 - c2) - s1 * (1.0 + c2) * ac + c * ac * ac;
    T[3] = -(0.125 + c2) * ac * ac + 0.25 * c * s1 * ac * (7.0 + 2.0 * c2) - 0.125 * (1.0 - c2) * (5.0 * c2 + 4.0);
    T[4] = -ac + c * s1;
    T[5] = -(1.0 - c2) - ac * ac + 2.0 * c * s1 * ac;
    T[6] = T[2];
    T[7] = -(0.125 + c2) * ac + 0.125 * c * s1 * (7.0 + 2.0 * c2);
    T[8] = -s1 * (2.0 * c2 + 1.0) / 3.0 + c * ac;
    T[9] = 0.5 * ((1.0 - c2) * s1 / 3.0 + a * T[4]);
    T[10] = s1 + ac;
    T[11] = ac * (1.0 - 2.0 * c) + s1 * (2.0 - c);
    T[12] = s1 * (2.0 + c) - ac * (2.0 * c + 1.0);
    T[13] = 0.5 * (-T[7] - (c - a) * T[1]);
    T[14] = 1.0 / 16.0 + 0.5 * a * c;
}

/* Each coefficient as P0 + P1 i/k + P2/k^2 + Q1 i C/k + Q2 C/k^2 (C over
   beta under Prandtl-Glauert), row-major [l_h l_a l_b; m_h m_a m_b; n_h
   n_a n_b]: Theodorsen's force (along h), moment (about the elastic axis)
   and hinge moment for harmonic motion over pi rho b^3 w^2 (force) and
   pi rho b^4 w^2 (moments). The (h, alpha) block is flt_coefficients_from_c's. */
typedef struct flt_flap_aero { double P0[9], P1[9], P2[9], Q1[9], Q2[9]; } flt_flap_aero;

static void flt_flap_aero_init(double a, double c, flt_flap_aero *f)
{
    double T[15], pi = FLTI_PI, pi2 = FLTI_PI * FLTI_PI;
    int i;
    flt_flap_T(c, a, T);
    for (i = 0; i < 9; ++i) f->P0[i] = f->P1[i] = f->P2[i] = f->Q1[i] = f->Q2[i] = 0.0;
    /* l_h, l_alpha, l_beta */
    f->P0[0] = 1.0;                      f->Q1[0] = -2.0;
    f->P0[1] = -a; f->P1[1] = -1.0;      f->Q1[1] = -(1.0 - 2.0 * a); f->Q2[1] = -2.0;
    f->P0[2] = -T[1] / pi; f->P1[2] = T[4] / pi; f->Q1[2] = -T[11] / pi; f->Q2[2] = -2.0 * T[10] / pi;
    /* m_h, m_alpha, m_beta */
    f->P0[3] = -a;                       f->Q1[3] = 1.0 + 2.0 * a;
    f->P0[4] = 0.125 + a * a; f->P1[4] = -(0.5 - a); f->Q1[4] = 2.0 * (0.25 - a * a); f->Q2[4] = 1.0 + 2.0 * a;
    f->P0[5] = -(T[7] + (c - a) * T[1]) / pi;
    f->P1[5] = -(T[1] - T[8] - (c - a) * T[4] + 0.5 * T[11]) / pi;
    f->P2[5] = -(T[4] + T[10]) / pi;
    f->Q1[5] = (a + 0.5) * T[11] / pi;
    f->Q2[5] = 2.0 * (a + 0.5) * T[10] / pi;
    /* n_h, n_alpha, n_beta */
    f->P0[6] = -T[1] / pi;               f->Q1[6] = -T[12] / pi;
    f->P0[7] = 2.0 * T[13] / pi;
    f->P1[7] = (2.0 * T[9] + T[1] - T[4] * (a - 0.5)) / pi;
    f->Q1[7] = -(0.5 - a) * T[12] / pi;
    f->Q2[7] = -T[12] / pi;
    f->P0[8] = -T[3] / pi2;
    f->P1[8] = T[4] * T[11] / (2.0 * pi2);
    f->P2[8] = -(T[5] - T[4] * T[10]) / pi2;
    f->Q1[8] = -T[11] * T[12] / (2.0 * pi2);
    f->Q2[8] = -T[10] * T[12] / pi2;
}

/* The nine coefficients at k, and with dA non-NULL their k-derivatives
   (Cp = dC/dk; C and Cp both over beta). */
static void flt_flap_eval(const flt_flap_aero *f, double k, flutter_complex C, flutter_complex Cp, flutter_complex *A,
                          flutter_complex *dA)
{
    double w = 1.0 / k, w2 = w * w;
    flutter_complex iC = flt_c(-C.im, C.re), iCp = flt_c(-Cp.im, Cp.re);
    int i;
    for (i = 0; i < 9; ++i) {
        A[i] = flt_c(f->P0[i] + f->P2[i] * w2 + f->Q1[i] * iC.re * w + f->Q2[i] * C.re * w2,
                     f->P1[i] * w + f->Q1[i] * iC.im * w + f->Q2[i] * C.im * w2);
        if (dA) {
            /* d/dk: P1 i (-1/k^2) + P2 (-2/k^3) + Q1 i (C'/k - C/k^2) + Q2 (C'/k^2 - 2 C/k^3) */
            dA[i] = flt_c(-2.0 * f->P2[i] * w2 * w + f->Q1[i] * (iCp.re * w - iC.re * w2)
                              + f->Q2[i] * (Cp.re * w2 - 2.0 * C.re * w2 * w),
                          -f->P1[i] * w2 + f->Q1[i] * (iCp.im * w - iC.im * w2)
                              + f->Q2[i] * (Cp.im * w2 - 2.0 * C.im * w2 * w));
        }
    }
}

FLUTTER_DEF int flutter_flap_coefficients(double a, double c, double k, const flutter_options *o,
                                          flutter_complex coef[9])
{
    flt_opts r;
    flt_flap_aero f;
    int st, i;
    if (!coef || !flt_finite(a) || !flt_finite(c) || !(c > -1.0 && c < 1.0) || !flt_finite(k) || !(k > 0.0))
        return FLUTTER_EINVAL;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    if (r.aero) return FLUTTER_EINVAL;   /* a callback gives the two-DOF block only */
    flt_flap_aero_init(a, c, &f);
    flt_flap_eval(&f, k, flt_scale(flt_theodorsen_model(&r, k), r.inv_beta), flt_c(0.0, 0.0), coef, 0);
    for (i = 0; i < 9; ++i)
        if (!flt_cfinite(coef[i])) return FLUTTER_EINVAL;
    return FLUTTER_OK;
}

/* A checked flap section: M, K (K diagonal), the aerodynamic tables. */
typedef struct flt_flap {
    double M[9], K[3];
    const flt_opts *r;
    flt_flap_aero f;
} flt_flap;

static int flt_flap_setup(const flutter_flap_section *s, const flutter_options *o, flt_flap *c, flt_opts *r)
{
    double x, rb, cx, det;
    int st, i;
    if (!s) return FLUTTER_EINVAL;
    if (!flt_finite(s->a) || !flt_finite(s->e) || !flt_finite(s->mu) || !flt_finite(s->r2) || !flt_finite(s->sigma)
        || !flt_finite(s->c) || !flt_finite(s->x_beta) || !flt_finite(s->r2_beta) || !flt_finite(s->sigma_beta))
        return FLUTTER_EINVAL;
    if (!(s->mu > 0.0) || !(s->sigma >= 0.0) || !(s->sigma_beta >= 0.0) || !(s->r2_beta > 0.0)
        || !(s->c > -1.0 && s->c < 1.0))
        return FLUTTER_EINVAL;
    if ((st = flt_resolve_options(o, r)) != FLUTTER_OK) return st;
    if (r->aero) return FLUTTER_EINVAL;
    x = s->e - s->a;
    rb = s->r2_beta;
    cx = rb + (s->c - s->a) * s->x_beta;
    c->M[0] = s->mu;             c->M[1] = s->mu * x;     c->M[2] = s->mu * s->x_beta;
    c->M[3] = s->mu * x;         c->M[4] = s->mu * s->r2; c->M[5] = s->mu * cx;
    c->M[6] = s->mu * s->x_beta; c->M[7] = s->mu * cx;    c->M[8] = s->mu * rb;
    c->K[0] = s->mu * s->sigma * s->sigma;
    c->K[1] = s->mu * s->r2;
    c->K[2] = s->mu * rb * s->sigma_beta * s->sigma_beta;
    for (i = 0; i < 3; ++i)
        if (!flt_finite(c->K[i])) return FLUTTER_EINVAL;
    /* the mass matrix positive definite: leading minors, relative to their scale */
    det = c->M[0] * (c->M[4] * c->M[8] - c->M[5] * c->M[7]) - c->M[1] * (c->M[3] * c->M[8] - c->M[5] * c->M[6])
        + c->M[2] * (c->M[3] * c->M[7] - c->M[4] * c->M[6]);
    if (!(s->r2 - x * x > 1e-10 * s->r2) || !(det > 1e-10 * c->M[0] * c->M[4] * c->M[8])) return FLUTTER_EINVAL;
    c->r = r;
    flt_flap_aero_init(s->a, s->c, &c->f);
    return FLUTTER_OK;
}

/* 3 x 3 determinant and adjugate */
static flutter_complex flt_det3(const flutter_complex *A)
{
    return flt_add(flt_sub(flt_mul(A[0], flt_sub(flt_mul(A[4], A[8]), flt_mul(A[5], A[7]))),
                           flt_mul(A[1], flt_sub(flt_mul(A[3], A[8]), flt_mul(A[5], A[6])))),
                   flt_mul(A[2], flt_sub(flt_mul(A[3], A[7]), flt_mul(A[4], A[6]))));
}

static void flt_adj3(const flutter_complex *A, flutter_complex *J)
{
    J[0] = flt_sub(flt_mul(A[4], A[8]), flt_mul(A[5], A[7]));
    J[1] = flt_sub(flt_mul(A[2], A[7]), flt_mul(A[1], A[8]));
    J[2] = flt_sub(flt_mul(A[1], A[5]), flt_mul(A[2], A[4]));
    J[3] = flt_sub(flt_mul(A[5], A[6]), flt_mul(A[3], A[8]));
    J[4] = flt_sub(flt_mul(A[0], A[8]), flt_mul(A[2], A[6]));
    J[5] = flt_sub(flt_mul(A[2], A[3]), flt_mul(A[0], A[5]));
    J[6] = flt_sub(flt_mul(A[3], A[7]), flt_mul(A[4], A[6]));
    J[7] = flt_sub(flt_mul(A[1], A[6]), flt_mul(A[0], A[7]));
    J[8] = flt_sub(flt_mul(A[0], A[4]), flt_mul(A[1], A[3]));
}

/* det(E + t M) as a cubic in t, highest first: det M, tr(E adj M),
   tr(adj(E) M), det E */
static void flt_det3_pencil(const flutter_complex *E, const flutter_complex *M, flutter_complex c[4])
{
    flutter_complex J[9];
    int i, j;
    c[0] = flt_det3(M);
    flt_adj3(M, J);
    c[1] = flt_c(0.0, 0.0);
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) c[1] = flt_add(c[1], flt_mul(E[i * 3 + j], J[j * 3 + i]));
    flt_adj3(E, J);
    c[2] = flt_c(0.0, 0.0);
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) c[2] = flt_add(c[2], flt_mul(J[i * 3 + j], M[j * 3 + i]));
    c[3] = flt_det3(E);
}

/* d/dk of the principal 2 x 2 minor of N that leaves out row and column i,
   given N' = dN */
static flutter_complex flt_minor_d(const flutter_complex *N, const flutter_complex *dN, int i)
{
    int p = i == 0 ? 1 : 0, q = i == 2 ? 1 : 2;
    return flt_sub(flt_add(flt_mul(dN[p * 3 + p], N[q * 3 + q]), flt_mul(N[p * 3 + p], dN[q * 3 + q])),
                   flt_add(flt_mul(dN[p * 3 + q], N[q * 3 + p]), flt_mul(N[p * 3 + q], dN[q * 3 + p])));
}

/* The roots of c[0] z^deg + ... + c[deg] (highest first), leading
   coefficients negligible against the others dropped: those roots are 0
   (no real frequency). */
static int flt_cpoly_roots(int deg, const flutter_complex *c, flutter_complex *z)
{
    double big = 0.0;
    int i, lead = 0;
    for (i = 0; i <= deg; ++i)
        if (flt_abs(c[i]) > big) big = flt_abs(c[i]);
    while (lead < deg && !(flt_abs(c[lead]) > 1e-14 * big)) ++lead;
    for (i = 0; i < deg; ++i) z[i] = flt_c(0.0, 0.0);
    if (lead == deg) return FLUTTER_OK;
    return flutter_poly_roots(deg - lead, c + lead, z);
}

/* The flap section's K-method model: the three roots of det[M + A(k) - X
   K] = 0 as Y = k^2 X (the pencil det(N + X (-K)), N = M + A), and dY/dk
   from X' = -P_k(X) / P_X(X): with K diagonal, P_k's coefficients are
   tr(adj(-K) N'), sum_i -K_i d(minor_ii)/dk and tr(adj(N) N'). */
static int flt_flap_kroots(const void *model, double k, flutter_complex *Y, flutter_complex *dY)
{
    const flt_flap *s = (const flt_flap *)model;
    const flt_opts *r = s->r;
    flutter_complex N[9], dN[9], Kn[9], J[9], c[4], X[3], C;
    int i, j, st;
    if (!(k > 0.0) || !flt_finite(k)) return FLUTTER_ENOCONV;
    FLUTTER_AERO_HOOK(k);
    C = flt_theodorsen_model(r, k);
    flt_flap_eval(&s->f, k, flt_scale(C, r->inv_beta), dY ? flt_scale(flt_theodorsen_dk(r, k, C), r->inv_beta) : C,
                  N, dY ? dN : 0);
    for (i = 0; i < 9; ++i) {
        N[i] = flt_add(N[i], flt_c(s->M[i], 0.0));
        Kn[i] = flt_c((i % 4 == 0) ? -s->K[i / 4] : 0.0, 0.0);
    }
    flt_det3_pencil(N, Kn, c);
    if ((st = flt_cpoly_roots(3, c, X)) != FLUTTER_OK) return st;
    if (dY) {
        flutter_complex pk[3];
        /* P_k = pk[0] X^2 + pk[1] X + pk[2] */
        flt_adj3(Kn, J);
        pk[0] = flt_c(0.0, 0.0);
        for (i = 0; i < 3; ++i)
            for (j = 0; j < 3; ++j) pk[0] = flt_add(pk[0], flt_mul(dN[i * 3 + j], J[j * 3 + i]));
        pk[1] = flt_c(0.0, 0.0);
        for (i = 0; i < 3; ++i) pk[1] = flt_add(pk[1], flt_scale(flt_minor_d(N, dN, i), -s->K[i]));
        flt_adj3(N, J);
        pk[2] = flt_c(0.0, 0.0);
        for (i = 0; i < 3; ++i)
            for (j = 0; j < 3; ++j) pk[2] = flt_add(pk[2], flt_mul(J[i * 3 + j], dN[j * 3 + i]));
        for (i = 0; i < 3; ++i) {
            flutter_complex x = X[i], x2 = flt_mul(x, x);
            flutter_complex Pk = flt_add(flt_add(flt_mul(pk[0], x2), flt_mul(pk[1], x)), pk[2]);
            flutter_complex PX = flt_add(flt_add(flt_scale(flt_mul(c[0], x2), 3.0), flt_scale(flt_mul(c[1], x), 2.0)), c[2]);
            flutter_complex Xp = (PX.re == 0.0 && PX.im == 0.0) ? flt_c(0.0, 0.0) : flt_scale(flt_div(Pk, PX), -1.0);
            dY[i] = flt_add(flt_scale(x, 2.0 * k), flt_scale(Xp, k * k));
            if (!flt_cfinite(dY[i])) dY[i] = flt_c(0.0, 0.0);
        }
    }
    for (i = 0; i < 3; ++i) Y[i] = flt_scale(X[i], k * k);
    return FLUTTER_OK;
}

static void flt_flap_kmodel(const flt_flap *c, flt_kmodel *km)
{
    km->model = c;
    km->roots = flt_flap_kroots;
    km->n = 3;
    km->deriv = 1;
    km->g = c->r->g;
    km->fscale = 1.0;
}

static int flt_flap_k_solve(const void *sect, const flutter_options *o, flt_sink *w)
{
    flt_flap c;
    flt_opts r;
    flt_kmodel km;
    flutter_complex ws[FLTI_KSLOTS * 6];
    int st = flt_flap_setup((const flutter_flap_section *)sect, o, &c, &r);
    if (st != FLUTTER_OK) return st;
    flt_flap_kmodel(&c, &km);
    return flt_k_solve(&km, &r, w, ws);
}

FLUTTER_DEF int flutter_flap_k_method(const flutter_flap_section *s, const flutter_options *o, flutter_point *out)
{
    return flt_k_method_of(flt_flap_k_solve, s, o, out);
}

FLUTTER_DEF int flutter_flap_k_crossings(const flutter_flap_section *s, const flutter_options *o,
                                         flutter_point *out, int capacity, int *count)
{
    return flt_k_crossings_of(flt_flap_k_solve, s, o, out, capacity, count);
}

static void flt_flap_row(void *user, int j, double k, const flutter_complex *Y)
{
    flutter_flap_vg_point *row = (flutter_flap_vg_point *)user + j;
    row->k = k;
    flt_vg_fill(3, k, Y, row->speed, row->freq, row->g, row->valid);
}

FLUTTER_DEF int flutter_flap_vg_table(const flutter_flap_section *s, const flutter_options *o,
                                      flutter_flap_vg_point *rows, int capacity, int *count)
{
    flt_flap c;
    flt_opts r;
    flt_kmodel km;
    flutter_complex ws[FLTI_KSLOTS * 6];
    int st;
    if (!count || capacity < 0 || (!rows && capacity > 0)) return FLUTTER_EINVAL;
    if ((st = flt_flap_setup(s, o, &c, &r)) != FLUTTER_OK) return st;
    flt_flap_kmodel(&c, &km);
    return flt_vg_run(&km, &r, ws, flt_flap_row, rows, rows != 0, capacity, count);
}

/* The flap section's p-k model: det[P M + (1 + i g) K / V^2 - B(k)] = 0,
   B = k^2 A (finite at k -> 0), a cubic in P = p^2; the roots p with Im p >= 0. */
static int flt_flap_pkroots(const void *model, double V, double k, flutter_complex *z, double *aux)
{
    const flt_flap *s = (const flt_flap *)model;
    const flt_opts *r = s->r;
    flutter_complex A[9], E[9], Mc[9], c[4], P[3];
    double kk = k < FLTI_K_FLOOR ? FLTI_K_FLOOR : k, iv2 = 1.0 / (V * V);
    int i, st;
    (void)aux;   /* no derivatives (droots NULL) */
    FLUTTER_AERO_HOOK(kk);
    flt_flap_eval(&s->f, kk, flt_scale(flt_theodorsen_model(r, kk), r->inv_beta), flt_c(0.0, 0.0), A, 0);
    for (i = 0; i < 9; ++i) {
        double kd = (i % 4 == 0) ? s->K[i / 4] * iv2 : 0.0;
        E[i] = flt_sub(flt_c(kd, r->g * kd), flt_scale(A[i], kk * kk));
        Mc[i] = flt_c(s->M[i], 0.0);
    }
    flt_det3_pencil(E, Mc, c);
    if ((st = flutter_poly_roots(3, c, P)) != FLUTTER_OK) return st;
    for (i = 0; i < 3; ++i) {
        z[i] = flt_sqrt(P[i]);
        if (z[i].im < 0.0) z[i] = flt_scale(z[i], -1.0);
        if (!flt_cfinite(z[i])) return FLUTTER_ENOCONV;
    }
    return FLUTTER_OK;
}

/* Wind-off natural frequencies: W with det(K - W M) = 0, rising (a free
   flap, sigma_beta = 0, has W = 0). */
static int flt_flap_wn(const flt_flap *s, double om[3])
{
    flutter_complex Kc[9], Mn[9], c[4], z[3];
    int i, j, st;
    for (i = 0; i < 9; ++i) {
        Kc[i] = flt_c((i % 4 == 0) ? s->K[i / 4] : 0.0, 0.0);
        Mn[i] = flt_c(-s->M[i], 0.0);
    }
    flt_det3_pencil(Kc, Mn, c);
    if ((st = flt_cpoly_roots(3, c, z)) != FLUTTER_OK) return st;
    for (i = 0; i < 3; ++i) om[i] = z[i].re > 0.0 ? FLUTTER_SQRT(z[i].re) : 0.0;
    for (i = 1; i < 3; ++i)
        for (j = i; j > 0 && om[j - 1] > om[j]; --j) {
            double t = om[j];
            om[j] = om[j - 1];
            om[j - 1] = t;
        }
    return FLUTTER_OK;
}

typedef struct flt_flap_models {
    flt_flap c;
    flt_opts r;
    flt_kmodel km;
    flt_pkmodel pm;
    double om[3];
} flt_flap_models;

static int flt_flap_pk_setup(const flutter_flap_section *s, const flutter_options *o, flt_flap_models *x)
{
    int st = flt_flap_setup(s, o, &x->c, &x->r);
    if (st != FLUTTER_OK) return st;
    if ((st = flt_flap_wn(&x->c, x->om)) != FLUTTER_OK) return st;
    flt_flap_kmodel(&x->c, &x->km);
    flt_pkmodel_section(&x->pm, &x->c, flt_flap_pkroots, 0, 3, x->om, &x->km);
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_flap_pk(const flutter_flap_section *s, double speed, const flutter_options *o,
                                flutter_mode modes[3])
{
    flt_flap_models x;
    int st;
    if (!modes || !flt_speed_ok(speed)) return FLUTTER_EINVAL;
    if ((st = flt_flap_pk_setup(s, o, &x)) != FLUTTER_OK) return st;
    return flt_pk_at_speed(&x.pm, &x.r, speed, modes);
}

FLUTTER_DEF int flutter_flap_pk_table(const flutter_flap_section *s, const flutter_options *o, const double *speeds,
                                      int n, flutter_mode *modes, int *converged)
{
    flt_flap_models x;
    int st;
    if (converged) *converged = 0;
    if (!speeds || !modes || !converged || n < 1) return FLUTTER_EINVAL;
    if ((st = flt_flap_pk_setup(s, o, &x)) != FLUTTER_OK) return st;
    return flt_pk_table(&x.pm, &x.r, speeds, n, modes, converged);
}

FLUTTER_DEF int flutter_flap_natural_frequencies(const flutter_flap_section *s, double omega[3])
{
    flt_flap c;
    flt_opts r;
    int st;
    if (!omega) return FLUTTER_EINVAL;
    if ((st = flt_flap_setup(s, 0, &c, &r)) != FLUTTER_OK) return st;
    return flt_flap_wn(&c, omega);
}

/* Steady aerodynamics: B(0) = lim k^2 A = P2 + Q2 C(0)/beta (real, C(0) = 1). */
static void flt_flap_B0(const flt_flap *c, double B0[9])
{
    int i;
    for (i = 0; i < 9; ++i) B0[i] = c->f.P2[i] + c->f.Q2[i] * c->r->inv_beta;
}

/* Static divergence: the smallest q = V^2 > 0 with det(K - q B0) = 0 (a
   real polynomial of degree below 3: B0's plunge column is zero). */
static int flt_flap_div(const flt_flap *c, double *V)
{
    double B0[9], best = FLTI_HUGE;
    flutter_complex Bn[9], Kc[9], p[4], z[3];
    int i, st;
    *V = FLTI_HUGE;
    flt_flap_B0(c, B0);
    for (i = 0; i < 9; ++i) {
        Bn[i] = flt_c(-B0[i], 0.0);
        Kc[i] = flt_c((i % 4 == 0) ? c->K[i / 4] : 0.0, 0.0);
    }
    flt_det3_pencil(Kc, Bn, p);
    for (i = 0; i < 4; ++i) p[i].im = 0.0;
    if ((st = flt_cpoly_roots(3, p, z)) != FLUTTER_OK) return st;
    for (i = 0; i < 3; ++i)
        if (FLUTTER_FABS(z[i].im) <= 1e-9 * flt_abs(z[i]) && z[i].re > 0.0 && z[i].re < best) best = z[i].re;
    if (best < FLTI_HUGE) *V = FLUTTER_SQRT(best);
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_flap_divergence(const flutter_flap_section *s, const flutter_options *o, flutter_point *out)
{
    flt_flap c;
    flt_opts r;
    double V;
    int st;
    if (!out) return FLUTTER_EINVAL;
    if ((st = flt_flap_setup(s, o, &c, &r)) != FLUTTER_OK) return st;
    if ((st = flt_flap_div(&c, &V)) != FLUTTER_OK) return st;
    if (!(V < FLTI_HUGE)) return FLUTTER_NO_FLUTTER;
    out->speed = V;
    out->freq = out->k = 0.0;
    out->branch = 0;
    out->onset = 1;
    out->divergence = 1;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_flap_reversal(const flutter_flap_section *s, const flutter_options *o, double *speed)
{
    /* beta held, h and alpha free, steady: mu r2 alpha = V^2 (B_aa alpha +
       B_ab beta), and the force along h V^2 (B_ha alpha + B_hb beta) = 0:
       V^2 = -B_hb mu r2 / (B_ha B_ab - B_hb B_aa) */
    flt_flap c;
    flt_opts r;
    double B0[9], den, v2;
    int st;
    if (!speed) return FLUTTER_EINVAL;
    if ((st = flt_flap_setup(s, o, &c, &r)) != FLUTTER_OK) return st;
    flt_flap_B0(&c, B0);
    den = B0[1] * B0[5] - B0[2] * B0[4];
    if (den == 0.0) return FLUTTER_NO_FLUTTER;
    v2 = -B0[2] * c.K[1] / den;
    if (!(v2 > 0.0) || !flt_finite(v2)) return FLUTTER_NO_FLUTTER;
    *speed = FLUTTER_SQRT(v2);
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_flap_pk_method(const flutter_flap_section *s, const flutter_options *o, flutter_point *out)
{
    flt_flap_models x;
    double vd;
    int st;
    if (!out) return FLUTTER_EINVAL;
    if ((st = flt_flap_pk_setup(s, o, &x)) != FLUTTER_OK) return st;
    if ((st = flt_flap_div(&x.c, &vd)) != FLUTTER_OK) return st;
    return flt_pk_method_run(&x.pm, &x.r, vd, out);
}

/* ------------------------------------------------------------------------ */
/* Modal systems: checks, Q(k) by callback or table                         */
/* ------------------------------------------------------------------------ */

/* A checked modal system: the matrices stay the caller's; Kc = diag(1 +
   i g) K and any factorisation are formed where used, so a solver's frame
   holds no n x n copy it does not need. */
typedef struct flt_modal {
    const flutter_modal *m;
    const flt_opts *r;
    int n;
    double wn[FLTI_NMAX];   /* wind-off natural frequencies, rising */
} flt_modal;

static flutter_complex flt_modal_kc(const flt_modal *c, int i, int j)
{
    const flutter_modal *m = c->m;
    double gi = (m->g ? m->g[i] : 0.0) + c->r->g, kij = m->stiffness[i * c->n + j];
    return flt_c(kij, gi * kij);
}

/* The LU of M into LU, piv. */
static int flt_modal_mlu(const flt_modal *c, flutter_complex *LU, int *piv)
{
    int i;
    for (i = 0; i < c->n * c->n; ++i) LU[i] = flt_c(c->m->mass[i], 0.0);
    return flt_lu(c->n, LU, piv) ? FLUTTER_OK : FLUTTER_EINVAL;
}

/* Natural frequencies: eigenvalues of M^{-1} K, in a frame of their own. */
static int flt_modal_wn(flt_modal *c)
{
    flutter_complex A[FLTI_NMAX * FLTI_NMAX], LU[FLTI_NMAX * FLTI_NMAX], lam[FLTI_NMAX];
    int piv[FLTI_NMAX], n = c->n, i, j, st;
    if ((st = flt_modal_mlu(c, LU, piv)) != FLUTTER_OK) return st;
    for (i = 0; i < n * n; ++i) A[i] = flt_c(c->m->stiffness[i], 0.0);
    flt_lu_solve_matrix(n, LU, piv, A);
    if ((st = flt_eig(n, A, lam)) != FLUTTER_OK) return st;
    for (i = 0; i < n; ++i) c->wn[i] = FLUTTER_SQRT(lam[i].re > 0.0 ? lam[i].re : 0.0);
    for (i = 1; i < n; ++i) {
        double t = c->wn[i];
        for (j = i; j > 0 && c->wn[j - 1] > t; --j) c->wn[j] = c->wn[j - 1];
        c->wn[j] = t;
    }
    return c->wn[0] > 0.0 ? FLUTTER_OK : FLUTTER_EINVAL;
}

static int flt_modal_check(const flutter_modal *m, const flt_opts *r, flt_modal *c)
{
    int n, i, j;
    if (!m || m->n < 1 || m->n > FLUTTER_MAX_MODES || !m->mass || !m->stiffness) return FLUTTER_EINVAL;
    n = m->n;
    if (!flt_finite(m->b) || !(m->b > 0.0) || !flt_finite(m->rho) || !(m->rho > 0.0) || !flt_finite(m->mach)
        || !(m->mach >= 0.0))
        return FLUTTER_EINVAL;
    if (!flt_spd(n, m->mass) || !flt_spd(n, m->stiffness)) return FLUTTER_EINVAL;
    if (m->g)
        for (i = 0; i < n; ++i)
            if (!flt_finite(m->g[i])) return FLUTTER_EINVAL;
    if (!m->aero) {
        if (m->table_count < 2 || m->table_count > FLUTTER_MAX_TABLE || !m->table_k || !m->table_Q) return FLUTTER_EINVAL;
        if (m->table_interp != FLUTTER_INTERP_LINEAR && m->table_interp != FLUTTER_INTERP_SPLINE) return FLUTTER_EINVAL;
        for (i = 0; i < m->table_count; ++i) {
            /* k beyond 1e6 (the solvers search k <= 1e3) would put the
               spline's 1/h^2 out of the double range */
            if (!(m->table_k[i] >= 0.0) || !(m->table_k[i] <= 1e6)) return FLUTTER_EINVAL;
            if (i > 0 && !(m->table_k[i] > m->table_k[i - 1] * (1.0 + 1e-12) + 1e-300)) return FLUTTER_EINVAL;
            for (j = 0; j < n * n; ++j)
                if (!flt_cfinite(m->table_Q[i * n * n + j])) return FLUTTER_EINVAL;
        }
    }
    c->m = m;
    c->r = r;
    c->n = n;
    return flt_modal_wn(c);
}

/* Interpolation weights on the table's knots at k: linear, or the natural
   cubic spline written as the linear map from knot values to s(k). */
static int flt_table_weights(const flutter_modal *m, double k, double *w)
{
    const double *x = m->table_k;
    int T = m->table_count, i, j, lo = 0;
    double span = x[T - 1] - x[0], h, t;
    if (!(k >= x[0] - 1e-12 * span) || !(k <= x[T - 1] + 1e-12 * span)) return FLUTTER_ERANGE;
    while (lo < T - 2 && k > x[lo + 1]) ++lo;
    h = x[lo + 1] - x[lo];
    t = (k - x[lo]) / h;
    if (t < 0.0) t = 0.0;
    if (t > 1.0) t = 1.0;
    for (j = 0; j < T; ++j) w[j] = 0.0;
    w[lo] = 1.0 - t;
    w[lo + 1] = t;
    if (m->table_interp == FLUTTER_INTERP_SPLINE && T > 2) {
        /* s = (1-t) y_lo + t y_lo+1 + C M_lo + D M_lo+1 with the second
           derivatives M = T^{-1} R y (M_0 = M_T-1 = 0); so the M-part adds
           R^T z, T z = (C e_lo + D e_lo+1) on the interior knots. */
        double diag[FLUTTER_MAX_TABLE], off[FLUTTER_MAX_TABLE], z[FLUTTER_MAX_TABLE], cp[FLUTTER_MAX_TABLE];
        double C = h * h / 6.0 * ((1.0 - t) * (1.0 - t) * (1.0 - t) - (1.0 - t)), D = h * h / 6.0 * (t * t * t - t);
        int ni = T - 2;
        for (i = 0; i < ni; ++i) {
            double h0 = x[i + 1] - x[i], h1 = x[i + 2] - x[i + 1];
            diag[i] = 2.0 * (h0 + h1);
            off[i] = h1;                 /* T[i][i+1] = T[i+1][i] */
            z[i] = 0.0;
        }
        if (lo >= 1 && lo <= T - 2) z[lo - 1] += C;
        if (lo + 1 >= 1 && lo + 1 <= T - 2) z[lo] += D;
        /* Thomas algorithm on the symmetric tridiagonal system */
        cp[0] = off[0] / diag[0];
        z[0] = z[0] / diag[0];
        for (i = 1; i < ni; ++i) {
            double den = diag[i] - off[i - 1] * cp[i - 1];
            cp[i] = off[i] / den;
            z[i] = (z[i] - off[i - 1] * z[i - 1]) / den;
        }
        for (i = ni - 2; i >= 0; --i) z[i] -= cp[i] * z[i + 1];
        /* R row j (interior knot j+1): 6/h_j at j, -6/h_j - 6/h_j+1 at j+1, 6/h_j+1 at j+2 */
        for (i = 0; i < ni; ++i) {
            double h0 = x[i + 1] - x[i], h1 = x[i + 2] - x[i + 1];
            w[i] += 6.0 / h0 * z[i];
            w[i + 1] -= (6.0 / h0 + 6.0 / h1) * z[i];
            w[i + 2] += 6.0 / h1 * z[i];
        }
    }
    return FLUTTER_OK;
}

/* Q from the table; a function of its own (not inlined) so that its spline
   work space is on the stack only while a table is interpolated, not along
   every solver's chain with a callback. */
FLTI_NOINLINE static int flt_modal_Qtable(const flutter_modal *m, double k, flutter_complex *Q)
{
    double w[FLUTTER_MAX_TABLE];
    int n = m->n, i, j, st;
    if ((st = flt_table_weights(m, k, w)) != FLUTTER_OK) return st;
    for (i = 0; i < n * n; ++i) Q[i] = flt_c(0.0, 0.0);
    for (j = 0; j < m->table_count; ++j) {
        if (w[j] == 0.0) continue;
        for (i = 0; i < n * n; ++i) Q[i] = flt_add(Q[i], flt_scale(m->table_Q[j * n * n + i], w[j]));
    }
    if (!flt_cfinite_all(Q, n * n)) return FLUTTER_EINVAL;   /* entries near DBL_MAX */
    return FLUTTER_OK;
}

static int flt_modal_Q(const flutter_modal *m, double k, flutter_complex *Q)
{
    if (!(k >= 0.0) || !flt_finite(k)) return FLUTTER_ENOCONV;
    FLUTTER_AERO_HOOK(k);
    if (m->aero)
        return m->aero(m->aero_user, k, m->mach, Q) != 0 || !flt_cfinite_all(Q, m->n * m->n) ? FLUTTER_ECALLBACK
                                                                                             : FLUTTER_OK;
    return flt_modal_Qtable(m, k, Q);
}

FLUTTER_DEF int flutter_modal_aero(const flutter_modal *m, double k, flutter_complex *Q)
{
    flt_opts r;
    flt_modal c;
    int st;
    if (!Q || !flt_finite(k) || !(k >= 0.0)) return FLUTTER_EINVAL;
    if ((st = flt_resolve_options(0, &r)) != FLUTTER_OK) return st;
    if ((st = flt_modal_check(m, &r, &c)) != FLUTTER_OK) return st;
    return flt_modal_Q(m, k, Q);
}

/* ------------------------------------------------------------------------ */
/* Modal K-method: [M + rho b^2/(2 k^2) Q(k)] eta = lambda Kc eta,           */
/* lambda = (1 + i g)/w^2                                                    */
/* ------------------------------------------------------------------------ */

/* The modal K-method model: the eigenvalues nu = 1/lambda of
   A^{-1} Kc, A = M + rho b^2 Q(k)/(2 k^2) (LU per k, so no factorisation is
   kept), as Y = k^2 lambda / b^2 = (1 + i g) / U^2. */
static int flt_modal_kroots(const void *model, double k, flutter_complex *Y, flutter_complex *dY)
{
    const flt_modal *c = (const flt_modal *)model;
    const flutter_modal *m = c->m;
    flutter_complex A[FLTI_NMAX * FLTI_NMAX], X[FLTI_NMAX * FLTI_NMAX];
    int piv[FLTI_NMAX], n = c->n, i, j, st;
    double f = m->rho * m->b * m->b / (2.0 * k * k), sc = k * k / (m->b * m->b);
    (void)dY;
    if ((st = flt_modal_Q(m, k, A)) != FLUTTER_OK) return st;
    for (i = 0; i < n * n; ++i) A[i] = flt_add(flt_c(m->mass[i], 0.0), flt_scale(A[i], f));
    if (!flt_cfinite_all(A, n * n) || !flt_lu(n, A, piv)) return FLUTTER_ENOCONV;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) X[i * n + j] = flt_modal_kc(c, i, j);
    flt_lu_solve_matrix(n, A, piv, X);
    if ((st = flt_eig(n, X, Y)) != FLUTTER_OK) return st;
    for (i = 0; i < n; ++i) {
        /* lambda = 1/nu; nu = 0 has no frequency */
        Y[i] = flt_abs2(Y[i]) > 0.0 ? flt_scale(flt_div(flt_c(1.0, 0.0), Y[i]), sc) : flt_c(0.0, 0.0);
        if (!flt_cfinite(Y[i])) Y[i] = flt_c(0.0, 0.0);
    }
    return FLUTTER_OK;
}

static void flt_modal_kmodel(const flt_modal *c, flt_kmodel *km)
{
    km->model = c;
    km->roots = flt_modal_kroots;
    km->n = c->n;
    km->deriv = 0;
    km->g = 0.0;                  /* the available damping is in Kc */
    km->fscale = 1.0 / c->m->b;   /* omega = U k / b */
}

static int flt_modal_setup(const flutter_modal *m, const flutter_options *o, flt_opts *r, flt_modal *c)
{
    int st = flt_resolve_options(o, r);
    if (st != FLUTTER_OK) return st;
    return flt_modal_check(m, r, c);
}

/* A K solve of a checked modal system into w, in its own frame. */
FLTI_NOINLINE static int flt_modal_k_run(const flt_modal *c, const flt_opts *r, flt_sink *w)
{
    flt_kmodel km;
    flutter_complex ws[FLTI_KSLOTS * FLTI_NMAX];
    flt_modal_kmodel(c, &km);
    return flt_k_solve(&km, r, w, ws);
}

static int flt_modal_k_solve(const flutter_modal *m, const flutter_options *o, flt_sink *w)
{
    flt_opts r;
    flt_modal c;
    int st = flt_modal_setup(m, o, &r, &c);
    if (st != FLUTTER_OK) return st;
    return flt_modal_k_run(&c, &r, w);
}

FLUTTER_DEF int flutter_modal_k_method(const flutter_modal *m, const flutter_options *o,
                                       flutter_modal_point *out)
{
    flt_sink w;
    int st;
    if (!out) return FLUTTER_EINVAL;
    flt_sink_init(&w);
    if ((st = flt_modal_k_solve(m, o, &w)) != FLUTTER_OK) return st;
    if ((st = flt_method_status(&w)) == FLUTTER_OK) flt_modal_point_from(&w.best, out);
    return st;
}

FLUTTER_DEF int flutter_modal_k_crossings(const flutter_modal *m, const flutter_options *o,
                                          flutter_modal_point *out, int capacity, int *count)
{
    flt_sink w;
    int st;
    if ((st = flt_sink_list(&w, 0, out, capacity, count)) != FLUTTER_OK) return st;
    if ((st = flt_modal_k_solve(m, o, &w)) != FLUTTER_OK) return st;
    return flt_crossings_status(&w, capacity, out != 0, count);
}

typedef struct flt_modal_rows {
    flutter_modal_vg_point *rows;
    int n;
    double b;
} flt_modal_rows;

static void flt_modal_row(void *user, int j, double k, const flutter_complex *Y)
{
    flt_modal_rows *t = (flt_modal_rows *)user;
    flutter_modal_vg_point *row = &t->rows[j];
    int i;
    row->k = k;
    for (i = 0; i < FLTI_NMAX; ++i) {
        row->valid[i] = i < t->n && flt_z_valid(Y[i]);
        if (row->valid[i]) {
            row->speed[i] = 1.0 / FLUTTER_SQRT(Y[i].re);
            row->omega[i] = row->speed[i] * k / t->b;
            row->g[i] = Y[i].im / Y[i].re;
        } else {
            row->omega[i] = row->speed[i] = row->g[i] = 0.0;
        }
    }
}

FLUTTER_DEF int flutter_modal_vg_table(const flutter_modal *m, const flutter_options *o,
                                       flutter_modal_vg_point *rows, int capacity, int *count)
{
    flt_opts r;
    flt_modal c;
    flt_kmodel km;
    flt_modal_rows t;
    flutter_complex ws[FLTI_KSLOTS * FLTI_NMAX];
    int st;
    if (!count || capacity < 0 || (!rows && capacity > 0)) return FLUTTER_EINVAL;
    if ((st = flt_modal_setup(m, o, &r, &c)) != FLUTTER_OK) return st;
    flt_modal_kmodel(&c, &km);
    t.rows = rows;
    t.n = c.n;
    t.b = m->b;
    return flt_vg_run(&km, &r, ws, flt_modal_row, &t, rows != 0, capacity, count);
}

/* ------------------------------------------------------------------------ */
/* Modal p-k: [s^2 M + Kc - q Q(k)] eta = 0, k = b Im(s) / U                */
/* ------------------------------------------------------------------------ */

/* A = M + rho b^2 Q(k)/(2 k^2) into Ak; with want_eig also the eigenvalue
   lambda = 1/nu of A^{-1} Kc nearest lam (X, Z: n x n work space). */
static int flt_modal_lam(const flt_modal *c, double k, flutter_complex *Ak, flutter_complex lam, int want_eig,
                         flutter_complex *out_lam, flutter_complex *X, flutter_complex *Z)
{
    const flutter_modal *m = c->m;
    flutter_complex ev[FLTI_NMAX];
    double f = m->rho * m->b * m->b / (2.0 * k * k), best = FLTI_HUGE;
    int n = c->n, i, j, st, piv[FLTI_NMAX], pick = -1;
    if ((st = flt_modal_Q(m, k, Ak)) != FLUTTER_OK) return st;
    for (i = 0; i < n * n; ++i) Ak[i] = flt_add(flt_c(m->mass[i], 0.0), flt_scale(Ak[i], f));
    if (!want_eig) return FLUTTER_OK;
    for (i = 0; i < n * n; ++i) X[i] = Ak[i];
    if (!flt_lu(n, X, piv)) return FLUTTER_ENOCONV;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) Z[i * n + j] = flt_modal_kc(c, i, j);
    flt_lu_solve_matrix(n, X, piv, Z);
    if ((st = flt_eig(n, Z, ev)) != FLUTTER_OK) return st;
    for (i = 0; i < n; ++i) {
        flutter_complex l;
        double d;
        if (!(flt_abs2(ev[i]) > 0.0)) continue;
        l = flt_div(flt_c(1.0, 0.0), ev[i]);
        d = flt_abs(flt_sub(l, lam));
        if (d < best) { best = d; pick = i; }
    }
    if (pick < 0) return FLUTTER_ENOCONV;
    *out_lam = flt_div(flt_c(1.0, 0.0), ev[pick]);
    return FLUTTER_OK;
}

/* psi^T B eta */
static flutter_complex flt_bilinear(int n, const flutter_complex *psi, const flutter_complex *B, const flutter_complex *eta)
{
    flutter_complex sum = flt_c(0.0, 0.0);
    int i, j;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) sum = flt_add(sum, flt_mul(psi[i], flt_mul(B[i * n + j], eta[j])));
    return sum;
}

/* The modal K-method's derivatives at its crossing: lambda(k, theta), the
   eigenvalue of (A - lambda Kc) eta = 0 (A = M + rho b^2 Q(k)/(2 k^2))
   with Im lambda = 0, moves by lambda_theta = psi^T (A_theta - lambda
   Kc_theta) eta / (psi^T Kc eta) (psi, eta its left and right null
   vectors); dk/dtheta = -Im lambda_theta / Im lambda_k, w = (Re lambda)^-1/2,
   U = w b/k. Q'(k) by a central difference (step 1e-6 k): the user's Q has
   no derivative.
   Run once the K solve has found the crossing (its frames are gone by
   then: three n x n buffers here). */
static int flt_modal_sens(const flt_modal *c, const flt_opts *r, const flutter_modal_point *p, double *d_mass,
                          double *d_stiffness, double *d_rho)
{
    const flutter_modal *m = c->m;
    flutter_complex A[FLTI_NMAX * FLTI_NMAX], B[FLTI_NMAX * FLTI_NMAX], T[FLTI_NMAX * FLTI_NMAX];
    flutter_complex eta[FLTI_NMAX], psi[FLTI_NMAX], lam, den, lk, t;
    double k = p->k, h, w, Fk;
    int n = c->n, i, j, st;
    /* the crossing's eigenvalue: real, 1/w^2 */
    if ((st = flt_modal_lam(c, k, A, flt_c(1.0 / (p->omega * p->omega), 0.0), 1, &lam, B, T)) != FLUTTER_OK) return st;
    if (!(lam.re > 0.0) || !(FLUTTER_FABS(lam.im) <= 1e-6 * lam.re)
        || !(FLUTTER_FABS(1.0 / FLUTTER_SQRT(lam.re) - p->omega) <= 1e-6 * p->omega))
        return FLUTTER_ENOCONV;
    /* null vectors of A - lam Kc and of its transpose */
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) B[i * n + j] = flt_sub(A[i * n + j], flt_mul(lam, flt_modal_kc(c, i, j)));
    flt_nullvec(n, B, eta);
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) B[j * n + i] = flt_sub(A[i * n + j], flt_mul(lam, flt_modal_kc(c, i, j)));
    flt_nullvec(n, B, psi);
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) B[i * n + j] = flt_modal_kc(c, i, j);
    den = flt_bilinear(n, psi, B, eta);
    if (!(flt_abs(den) > 0.0)) return FLUTTER_ESINGULAR;
    /* lambda_k by a central difference of A (Q) in k */
    h = 1e-6 * k;
    if ((st = flt_modal_lam(c, k + h, T, lam, 0, &t, 0, 0)) != FLUTTER_OK) return st;
    lk = flt_bilinear(n, psi, T, eta);
    if ((st = flt_modal_lam(c, k - h, T, lam, 0, &t, 0, 0)) != FLUTTER_OK) return st;
    lk = flt_div(flt_scale(flt_sub(lk, flt_bilinear(n, psi, T, eta)), 0.5 / h), den);
    Fk = lk.im;
    if (!(FLUTTER_FABS(Fk) * k > 1e-9 * lam.re)) return FLUTTER_ESINGULAR;
    w = 1.0 / FLUTTER_SQRT(lam.re);
    /* dU from a lambda derivative lt: dk = -Im lt / Fk, dlam = lt + lk dk */
#define FLTI_DU(lt, out)                                                                          \
    do {                                                                                          \
        double dk_ = -(lt).im / Fk, dre_ = (lt).re + lk.re * dk_, dw_ = -0.5 * w * w * w * dre_;  \
        (out) = m->b * (dw_ / k - w * dk_ / (k * k));                                             \
    } while (0)
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            flutter_complex pe = flt_div(flt_mul(psi[i], eta[j]), den), lt;
            if (d_mass) FLTI_DU(pe, d_mass[i * n + j]);
            if (d_stiffness) {
                double gi = (m->g ? m->g[i] : 0.0) + r->g;
                lt = flt_scale(flt_mul(lam, flt_mul(flt_c(1.0, gi), pe)), -1.0);
                FLTI_DU(lt, d_stiffness[i * n + j]);
            }
        }
    if (d_rho) {
        /* A_rho = (A - M) / rho */
        flutter_complex lt;
        for (i = 0; i < n * n; ++i) B[i] = flt_scale(flt_sub(A[i], flt_c(m->mass[i], 0.0)), 1.0 / m->rho);
        lt = flt_div(flt_bilinear(n, psi, B, eta), den);
        FLTI_DU(lt, *d_rho);
    }
#undef FLTI_DU
    if (d_mass)
        for (i = 0; i < n * n; ++i)
            if (!flt_finite(d_mass[i])) return FLUTTER_ESINGULAR;
    if (d_stiffness)
        for (i = 0; i < n * n; ++i)
            if (!flt_finite(d_stiffness[i])) return FLUTTER_ESINGULAR;
    if (d_rho && !flt_finite(*d_rho)) return FLUTTER_ESINGULAR;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_modal_sensitivity(const flutter_modal *m, const flutter_options *o, flutter_modal_point *p,
                                          double *d_mass, double *d_stiffness, double *d_rho)
{
    flt_opts r;
    flt_modal c;
    flt_sink w;
    int st;
    if (!p) return FLUTTER_EINVAL;
    if ((st = flt_modal_setup(m, o, &r, &c)) != FLUTTER_OK) return st;
    flt_sink_init(&w);
    if ((st = flt_modal_k_run(&c, &r, &w)) != FLUTTER_OK) return st;
    if ((st = flt_method_status(&w)) != FLUTTER_OK) return st;
    flt_modal_point_from(&w.best, p);
    return flt_modal_sens(&c, &r, p, d_mass, d_stiffness, d_rho);
}

/* D = M^{-1}(q Q(k) - Kc), whose eigenvalues are s^2 (LU holds M's factor
   on entry, is work space). */
static int flt_modal_D(const flt_modal *c, double U, double k, flutter_complex *D, flutter_complex *LU)
{
    const flutter_modal *m = c->m;
    double q = 0.5 * m->rho * U * U;
    int n = c->n, i, j, st, piv[FLTI_NMAX];
    if ((st = flt_modal_Q(m, k, D)) != FLUTTER_OK) return st;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) D[i * n + j] = flt_sub(flt_scale(D[i * n + j], q), flt_modal_kc(c, i, j));
    if ((st = flt_modal_mlu(c, LU, piv)) != FLUTTER_OK) return st;
    flt_lu_solve_matrix(n, LU, piv, D);
    return FLUTTER_OK;
}

/* The modal p-k model: all roots p = s b / U (Im s >= 0) by QR. */
static int flt_modal_pkroots(const void *model, double U, double k, flutter_complex *p, double *aux)
{
    const flt_modal *c = (const flt_modal *)model;
    flutter_complex D[FLTI_NMAX * FLTI_NMAX], LU[FLTI_NMAX * FLTI_NMAX];
    double f = c->m->b / U;
    int i, st = flt_modal_D(c, U, k, D, LU);
    (void)aux;   /* no derivatives (droots NULL) */
    if (st != FLUTTER_OK) return st;
    if ((st = flt_eig(c->n, D, p)) != FLUTTER_OK) return st;
    for (i = 0; i < c->n; ++i) {
        p[i] = flt_sqrt(p[i]);
        if (p[i].im < 0.0) p[i] = flt_scale(p[i], -1.0);
        p[i] = flt_scale(p[i], f);
    }
    return FLUTTER_OK;
}

/* The mode shape of root p at (U, k): the null vector of D - s^2 I. */
static int flt_modal_pkvec(const void *model, double U, double k, flutter_complex p, flutter_complex *v)
{
    const flt_modal *c = (const flt_modal *)model;
    flutter_complex D[FLTI_NMAX * FLTI_NMAX], LU[FLTI_NMAX * FLTI_NMAX], s = flt_scale(p, U / c->m->b), s2 = flt_mul(s, s);
    int i, st = flt_modal_D(c, U, k, D, LU);
    if (st != FLUTTER_OK) return st;
    for (i = 0; i < c->n; ++i) D[i * c->n + i] = flt_sub(D[i * c->n + i], s2);
    flt_nullvec(c->n, D, v);
    return FLUTTER_OK;
}

/* One root by Rayleigh quotient iteration on the pencil (A, M),
   A = q Q(k) - Kc, A x = s^2 M x: from the shift s^2 of the guess *p and the
   shape v, w = (A - sigma M)^{-1} M v gives s^2 = sigma + 1 / (v^H w) and the
   next v = w / |w|; converged when the update is below 1e-14. n^3/3 per
   step, where QR of the whole problem costs about 10 n^3, and it stays on
   the mode it starts from. ENOCONV (the caller then takes all roots) after
   12 steps, or where the shape turned away from the start (MAC < 0.5). */
static int flt_modal_pknear(const void *model, double U, double k, flutter_complex *p, flutter_complex *v)
{
    const flt_modal *c = (const flt_modal *)model;
    const flutter_modal *m = c->m;
    flutter_complex A[FLTI_NMAX * FLTI_NMAX], F[FLTI_NMAX * FLTI_NMAX], w[FLTI_NMAX], v0[FLTI_NMAX];
    flutter_complex s = flt_scale(*p, U / m->b), sig = flt_mul(s, s), lam = sig;
    double q = 0.5 * m->rho * U * U, nv = 0.0;
    int n = c->n, i, j, it, st, piv[FLTI_NMAX];
    if ((st = flt_modal_Q(m, k, A)) != FLUTTER_OK) return st;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) A[i * n + j] = flt_sub(flt_scale(A[i * n + j], q), flt_modal_kc(c, i, j));
    for (i = 0; i < n; ++i) nv += flt_abs2(v[i]);
    if (!(nv > 0.0) || !flt_finite(nv)) return FLUTTER_ENOCONV;
    nv = 1.0 / FLUTTER_SQRT(nv);
    for (i = 0; i < n; ++i) v0[i] = v[i] = flt_scale(v[i], nv);
    for (it = 0; it < 12; ++it) {
        flutter_complex d = flt_c(0.0, 0.0);
        double nw = 0.0;
        for (i = 0; i < n * n; ++i) F[i] = flt_sub(A[i], flt_scale(sig, m->mass[i]));
        if (!flt_lu(n, F, piv)) {
            /* sigma is an eigenvalue to the last bit */
            lam = sig;
            break;
        }
        for (i = 0; i < n; ++i) {
            flutter_complex t = flt_c(0.0, 0.0);
            for (j = 0; j < n; ++j) t = flt_add(t, flt_scale(v[j], m->mass[i * n + j]));
            w[i] = t;
        }
        flt_lu_solve(n, F, piv, w);
        for (i = 0; i < n; ++i) {
            d = flt_add(d, flt_mul(flt_conj(v[i]), w[i]));
            nw += flt_abs2(w[i]);
        }
        if (!(flt_abs2(d) > 0.0) || !flt_finite(nw) || !(nw > 0.0)) return FLUTTER_ENOCONV;
        lam = flt_add(sig, flt_div(flt_c(1.0, 0.0), d));
        nw = 1.0 / FLUTTER_SQRT(nw);
        for (i = 0; i < n; ++i) v[i] = flt_scale(w[i], nw);
        if (flt_abs(flt_sub(lam, sig)) <= 1e-14 * flt_abs(lam)) break;
        sig = lam;
    }
    if (it == 12 || !flt_cfinite(lam)) return FLUTTER_ENOCONV;
    {
        flutter_complex dd = flt_c(0.0, 0.0);
        for (i = 0; i < n; ++i) dd = flt_add(dd, flt_mul(flt_conj(v0[i]), v[i]));
        if (flt_abs2(dd) < 0.5) return FLUTTER_ENOCONV;
    }
    s = flt_sqrt(lam);
    if (s.im < 0.0) s = flt_scale(s, -1.0);
    *p = flt_scale(s, m->b / U);
    return FLUTTER_OK;
}

typedef struct flt_modal_models {
    flt_opts r;
    flt_modal c;
    flt_kmodel km;
    flt_pkmodel pm;
    double wn[FLTI_NMAX];   /* wind-off frequencies times b */
} flt_modal_models;

static int flt_modal_pk_setup(const flutter_modal *m, const flutter_options *o, flt_modal_models *x)
{
    int st = flt_modal_setup(m, o, &x->r, &x->c), i;
    if (st != FLUTTER_OK) return st;
    for (i = 0; i < x->c.n; ++i) x->wn[i] = x->c.wn[i] * m->b;
    flt_modal_kmodel(&x->c, &x->km);
    x->pm.model = &x->c;
    x->pm.roots = flt_modal_pkroots;
    x->pm.droots = 0;
    x->pm.vec = flt_modal_pkvec;
    x->pm.near = flt_modal_pknear;
    x->pm.n = x->c.n;
    x->pm.uref = m->b * x->c.wn[0];
    x->pm.kfloor = !m->aero && m->table_k[0] > FLTI_K_FLOOR ? m->table_k[0] : FLTI_K_FLOOR;
    x->pm.wn = x->wn;
    x->pm.km = &x->km;
    x->pm.fscale = 1.0 / m->b;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_modal_pk(const flutter_modal *m, double speed, const flutter_options *o,
                                 flutter_mode *modes)
{
    flt_modal_models x;
    int st;
    if (!modes || !flt_finite(speed) || !(speed > 0.0)) return FLUTTER_EINVAL;
    if ((st = flt_modal_pk_setup(m, o, &x)) != FLUTTER_OK) return st;
    return flt_pk_at_speed(&x.pm, &x.r, speed, modes);
}

/* Static divergence of a modal system: K eta = q Re Q(0) eta, the
   eigenvalues nu = 1/q of K^{-1} Re Q(0); the smallest q > 0 of a real
   eigenvalue. Q(0): a table's first point (k = 0 there, or its lowest k),
   or the callback extrapolated to k = 0 from three small k (flt_extrap0),
   unless try0 and the callback itself answers at k = 0. *U = FLTI_HUGE
   where there is none. */
static int flt_modal_div(const flt_modal *c, int try0, double *U)
{
    const flutter_modal *m = c->m;
    flutter_complex Q[FLTI_NMAX * FLTI_NMAX], K[FLTI_NMAX * FLTI_NMAX], nu[FLTI_NMAX];
    int piv[FLTI_NMAX], n = c->n, i, st;
    double best = 0.0;
    *U = FLTI_HUGE;
    if (m->aero && try0) {
        FLUTTER_AERO_HOOK(0.0);
        try0 = m->aero(m->aero_user, 0.0, m->mach, Q) == 0 && flt_cfinite_all(Q, n * n);
    }
    if (!m->aero) {
        if ((st = flt_modal_Q(m, m->table_k[0], Q)) != FLUTTER_OK) return st;
    } else if (!try0) {
        /* Q(h), Q(2h), Q(4h) in Q, K and F4, extrapolated entry by entry */
        flutter_complex F4[FLTI_NMAX * FLTI_NMAX];
        if ((st = flt_modal_Q(m, FLTI_K_EXTRAP, Q)) != FLUTTER_OK) return st;
        if ((st = flt_modal_Q(m, 2.0 * FLTI_K_EXTRAP, K)) != FLUTTER_OK) return st;
        if ((st = flt_modal_Q(m, 4.0 * FLTI_K_EXTRAP, F4)) != FLUTTER_OK) return st;
        for (i = 0; i < n * n; ++i) Q[i] = flt_extrap0(Q[i], K[i], F4[i]);
    }
    for (i = 0; i < n * n; ++i) {
        Q[i] = flt_c(Q[i].re, 0.0);
        K[i] = flt_c(m->stiffness[i], 0.0);
    }
    if (!flt_lu(n, K, piv)) return FLUTTER_EINVAL;
    flt_lu_solve_matrix(n, K, piv, Q);
    if ((st = flt_eig(n, Q, nu)) != FLUTTER_OK) return st;
    for (i = 0; i < n; ++i)
        if (nu[i].re > best && FLUTTER_FABS(nu[i].im) <= 1e-8 * nu[i].re) best = nu[i].re;
    if (best > 0.0) *U = FLUTTER_SQRT(2.0 / (best * m->rho));
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_modal_divergence(const flutter_modal *m, const flutter_options *o, flutter_modal_point *out)
{
    flt_opts r;
    flt_modal c;
    double U;
    int st;
    if (!out) return FLUTTER_EINVAL;
    if ((st = flt_modal_setup(m, o, &r, &c)) != FLUTTER_OK) return st;
    if (!m->aero && m->table_k[0] != 0.0) return FLUTTER_ERANGE;
    if ((st = flt_modal_div(&c, 1, &U)) != FLUTTER_OK) return st;
    if (!(U < FLTI_HUGE)) return FLUTTER_NO_FLUTTER;
    out->speed = U;
    out->omega = 0.0;
    out->k = 0.0;
    out->mode = 0;
    out->onset = 1;
    out->divergence = 1;
    return FLUTTER_OK;
}

static int flt_modal_pk_solve(const flutter_modal *m, const flutter_options *o, flt_sink *w, int want_all,
                              flt_modal_models *x, double *lost)
{
    flt_fvec vc[FLTI_NMAX * FLTI_NMAX], vt[FLTI_NMAX * FLTI_NMAX];
    int st = flt_modal_pk_setup(m, o, x);
    if (st != FLUTTER_OK) return st;
    return flt_pk_sweep(&x->pm, &x->r, w, want_all, vc, vt, FLTI_HUGE, lost);
}

FLUTTER_DEF int flutter_modal_pk_method(const flutter_modal *m, const flutter_options *o,
                                        flutter_modal_point *out)
{
    flt_modal_models x;
    flt_sink w;
    flt_cross best;
    double lost, ud;
    int st;
    if (!out) return FLUTTER_EINVAL;
    flt_sink_init(&w);
    if ((st = flt_modal_pk_solve(m, o, &w, 0, &x, &lost)) != FLUTTER_OK) return st;
    if ((st = flt_modal_div(&x.c, 0, &ud)) != FLUTTER_OK) return st;
    st = flt_pk_first(&w, lost, ud, x.r.v_min * x.pm.uref, x.r.v_max * x.pm.uref, &best);
    if (st != FLUTTER_OK) return st;
    flt_modal_point_from(&best, out);
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_modal_pk_crossings(const flutter_modal *m, const flutter_options *o,
                                           flutter_modal_point *out, int capacity, int *count)
{
    flt_modal_models x;
    flt_sink w;
    double lost;
    int st;
    if ((st = flt_sink_list(&w, 0, out, capacity, count)) != FLUTTER_OK) return st;
    if ((st = flt_modal_pk_solve(m, o, &w, 1, &x, &lost)) != FLUTTER_OK) return st;
    st = flt_crossings_status(&w, capacity, out != 0, count);
    return st == FLUTTER_OK && lost < FLTI_HUGE ? FLUTTER_ENOCONV : st;
}
/* ------------------------------------------------------------------------ */
/* Modal systems in the Laplace domain: Roger's approximation               */
/* ------------------------------------------------------------------------ */

#define FLTI_MAX_LAGS 8
#define FLTI_RFA_SAMPLES 40   /* callback samples, log-spaced over [k_min, k_max] */

static int flt_rfa_check(const double *lags, int nlag)
{
    int j, q;
    if (nlag < 0 || nlag > FLTI_MAX_LAGS || (nlag > 0 && !lags)) return FLUTTER_EINVAL;
    for (j = 0; j < nlag; ++j) {
        if (!flt_finite(lags[j]) || !(lags[j] > 0.0) || !(lags[j] <= 1e3)) return FLUTTER_EINVAL;
        for (q = 0; q < j; ++q)
            if (FLUTTER_FABS(lags[q] - lags[j]) <= 1e-9 * lags[j]) return FLUTTER_EINVAL;
    }
    return FLUTTER_OK;
}

/* The sample reduced frequencies of the fit: the table's points inside
   [k_min, k_max], or FLTI_RFA_SAMPLES log-spaced ones for a callback. */
static int flt_rfa_k(const flutter_modal *m, const flt_opts *r, int i, double *k)
{
    int t, c = 0;
    if (m->aero) {
        if (i >= FLTI_RFA_SAMPLES) return 0;
        *k = FLUTTER_EXP(FLUTTER_LOG(r->k_min)
                         + (FLUTTER_LOG(r->k_max) - FLUTTER_LOG(r->k_min)) * (double)i / (double)(FLTI_RFA_SAMPLES - 1));
        return 1;
    }
    for (t = 0; t < m->table_count; ++t) {
        double kt = m->table_k[t];
        if (kt < r->k_min || kt > r->k_max) continue;
        if (c++ == i) { *k = kt; return 1; }
    }
    return 0;
}

/* The real design row of the fit at k for column l: Re (first) and Im of
   the basis 1, ik, (ik)^2, ik/(ik + beta_j). */
static void flt_rfa_basis(double k, const double *lags, int nlag, double *re, double *im)
{
    int j;
    re[0] = 1.0; im[0] = 0.0;
    re[1] = 0.0; im[1] = k;
    re[2] = -k * k; im[2] = 0.0;
    for (j = 0; j < nlag; ++j) {
        double b = lags[j], d = k * k + b * b;
        re[3 + j] = k * k / d;
        im[3 + j] = k * b / d;
    }
}

/* Cholesky of the m x m Gram matrix G (lower, in place); 0 if not
   positive definite (too few samples for the lags). */
static int flt_chol(int m, double *G)
{
    int i, j, l;
    for (j = 0; j < m; ++j) {
        double d = G[j * m + j];
        for (l = 0; l < j; ++l) d -= G[j * m + l] * G[j * m + l];
        if (!(d > 1e-13 * (G[j * m + j] + 1e-300))) return 0;
        G[j * m + j] = FLUTTER_SQRT(d);
        for (i = j + 1; i < m; ++i) {
            double v = G[i * m + j];
            for (l = 0; l < j; ++l) v -= G[i * m + l] * G[j * m + l];
            G[i * m + j] = v / G[j * m + j];
        }
    }
    return 1;
}

/* Least-squares fit of every entry of Q(ik) on the basis, into coef
   ((3 + nlag) real n x n matrices: A0, A1, A2, then one per lag); the
   columns are scaled to unit norm first (the normal equations' condition
   is the square of the design's). *err: the largest entry error over the
   samples relative to the largest entry of Q there. */
static int flt_rfa_fit(const flt_modal *c, const double *lags, int nlag, double *coef, double *err)
{
    const flutter_modal *m = c->m;
    flutter_complex Q[FLTI_NMAX * FLTI_NMAX];
    double G[(3 + FLTI_MAX_LAGS) * (3 + FLTI_MAX_LAGS)], sc[3 + FLTI_MAX_LAGS], re[3 + FLTI_MAX_LAGS],
        im[3 + FLTI_MAX_LAGS], k, emax = 0.0, qmax = 0.0;
    int n = c->n, nb = 3 + nlag, nn = n * n, i, j, l, e, st, ns = 0;
    for (j = 0; j < nb; ++j) sc[j] = 0.0;
    for (i = 0; flt_rfa_k(m, c->r, i, &k); ++i) {
        flt_rfa_basis(k, lags, nlag, re, im);
        for (j = 0; j < nb; ++j) sc[j] += re[j] * re[j] + im[j] * im[j];
        ++ns;
    }
    if (2 * ns < nb) return FLUTTER_EINVAL;
    for (j = 0; j < nb; ++j) {
        if (!(sc[j] > 0.0)) return FLUTTER_EINVAL;
        sc[j] = 1.0 / FLUTTER_SQRT(sc[j]);
    }
    for (j = 0; j < nb * nb; ++j) G[j] = 0.0;
    for (j = 0; j < nb * nn; ++j) coef[j] = 0.0;
    for (i = 0; flt_rfa_k(m, c->r, i, &k); ++i) {
        if ((st = flt_modal_Q(m, k, Q)) != FLUTTER_OK) return st;
        flt_rfa_basis(k, lags, nlag, re, im);
        for (j = 0; j < nb; ++j) {
            re[j] *= sc[j];
            im[j] *= sc[j];
        }
        for (j = 0; j < nb; ++j)
            for (l = 0; l < nb; ++l) G[j * nb + l] += re[j] * re[l] + im[j] * im[l];
        for (e = 0; e < nn; ++e)
            for (j = 0; j < nb; ++j) coef[j * nn + e] += re[j] * Q[e].re + im[j] * Q[e].im;
    }
    if (!flt_chol(nb, G)) return FLUTTER_EINVAL;
    for (e = 0; e < nn; ++e) {
        double y[3 + FLTI_MAX_LAGS];
        for (j = 0; j < nb; ++j) {
            double v = coef[j * nn + e];
            for (l = 0; l < j; ++l) v -= G[j * nb + l] * y[l];
            y[j] = v / G[j * nb + j];
        }
        for (j = nb - 1; j >= 0; --j) {
            double v = y[j];
            for (l = j + 1; l < nb; ++l) v -= G[l * nb + j] * y[l];
            y[j] = v / G[j * nb + j];
        }
        for (j = 0; j < nb; ++j) coef[j * nn + e] = y[j] * sc[j];
    }
    for (i = 0; flt_rfa_k(m, c->r, i, &k); ++i) {
        if ((st = flt_modal_Q(m, k, Q)) != FLUTTER_OK) return st;
        flt_rfa_basis(k, lags, nlag, re, im);
        for (e = 0; e < nn; ++e) {
            double fr = 0.0, fi = 0.0;
            for (j = 0; j < nb; ++j) {
                fr += coef[j * nn + e] * re[j];
                fi += coef[j * nn + e] * im[j];
            }
            fr -= Q[e].re;
            fi -= Q[e].im;
            if (FLUTTER_SQRT(fr * fr + fi * fi) > emax) emax = FLUTTER_SQRT(fr * fr + fi * fi);
            if (flt_abs(Q[e]) > qmax) qmax = flt_abs(Q[e]);
        }
    }
    for (e = 0; e < nb * nn; ++e)
        if (!flt_finite(coef[e])) return FLUTTER_EINVAL;
    *err = qmax > 0.0 ? emax / qmax : emax;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_modal_rfa(const flutter_modal *m, const double *lags, int nlag, const flutter_options *o,
                                  double *coef, int capacity, int *count, double *fit_error)
{
    flt_opts r;
    flt_modal c;
    double err;
    int st;
    if (!count) return FLUTTER_EINVAL;
    *count = 0;
    if (capacity < 0 || (capacity > 0 && !coef)) return FLUTTER_EINVAL;
    if ((st = flt_rfa_check(lags, nlag)) != FLUTTER_OK) return st;
    if ((st = flt_modal_setup(m, o, &r, &c)) != FLUTTER_OK) return st;
    *count = (3 + nlag) * c.n * c.n;
    if (!coef) return FLUTTER_OK;
    if (capacity < *count) return FLUTTER_ESIZE;
    if ((st = flt_rfa_fit(&c, lags, nlag, coef, &err)) != FLUTTER_OK) return st;
    if (fit_error) *fit_error = err;
    return FLUTTER_OK;
}

/* The real state matrix of [s^2 M + K - q Q(s b/U)] eta = 0 with Roger's Q
   at airspeed U (SI, time in seconds): states (eta, eta', x_1 .. x_nlag),
   x_j = s/(s + beta_j U/b) eta, so x_j' = eta' - (beta_j U/b) x_j and
     (M - rho b^2/2 A2) eta'' = rho U b/2 A1 eta' - (K - q A0) eta + q sum A_{2+j} x_j.
   N = n (2 + nlag). Structural damping is not modelled (hysteretic, for
   harmonic motion only). */
static int flt_rfa_ss(const flt_modal *c, const double *lags, int nlag, const double *coef, double U, double *A)
{
    const flutter_modal *m = c->m;
    flutter_complex LU[FLTI_NMAX * FLTI_NMAX], R[FLTI_NMAX * FLTI_NMAX];
    double q = 0.5 * m->rho * U * U, hb = 0.5 * m->rho * m->b * m->b, ub = 0.5 * m->rho * U * m->b;
    int n = c->n, nn = n * n, N = n * (2 + nlag), piv[FLTI_NMAX], i, j, l;
    for (i = 0; i < N * N; ++i) A[i] = 0.0;
    for (i = 0; i < nn; ++i) LU[i] = flt_c(m->mass[i] - hb * coef[2 * nn + i], 0.0);
    if (!flt_lu(n, LU, piv)) return FLUTTER_EINVAL;   /* M - rho b^2 A2 / 2 singular */
    /* the blocks of eta'' = Mbar^-1 [ -Kbar eta + Dbar eta' + q sum A x ], one block column at a time */
    for (l = 0; l < 2 + nlag; ++l) {
        for (i = 0; i < n; ++i)
            for (j = 0; j < n; ++j) {
                double v;
                if (l == 0) v = -(m->stiffness[i * n + j] - q * coef[i * n + j]);
                else if (l == 1) v = ub * coef[nn + i * n + j];
                else v = q * coef[(1 + l) * nn + i * n + j];
                R[i * n + j] = flt_c(v, 0.0);
            }
        flt_lu_solve_matrix(n, LU, piv, R);
        for (i = 0; i < n; ++i)
            for (j = 0; j < n; ++j) A[(n + i) * N + l * n + j] = R[i * n + j].re;
    }
    for (i = 0; i < n; ++i) {
        A[i * N + n + i] = 1.0;
        for (l = 0; l < nlag; ++l) {
            A[((2 + l) * n + i) * N + n + i] = 1.0;
            A[((2 + l) * n + i) * N + (2 + l) * n + i] = -lags[l] * U / m->b;
        }
    }
    for (i = 0; i < N * N; ++i)
        if (!flt_finite(A[i])) return FLUTTER_EINVAL;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_modal_state_space(const flutter_modal *m, const double *lags, int nlag, const double *coef,
                                          double speed, double *A, int capacity, int *n)
{
    flt_opts r;
    flt_modal c;
    int st, N, i;
    if (!n) return FLUTTER_EINVAL;
    *n = 0;
    if (!flt_finite(speed) || !(speed > 0.0) || capacity < 0 || (capacity > 0 && !A)) return FLUTTER_EINVAL;
    if ((st = flt_rfa_check(lags, nlag)) != FLUTTER_OK) return st;
    if ((st = flt_modal_setup(m, 0, &r, &c)) != FLUTTER_OK) return st;
    N = c.n * (2 + nlag);
    *n = N;
    if (!A && capacity == 0) return FLUTTER_OK;
    if (capacity < N * N) return FLUTTER_ESIZE;
    if (!coef) return FLUTTER_EINVAL;
    for (i = 0; i < (3 + nlag) * c.n * c.n; ++i)
        if (!flt_finite(coef[i])) return FLUTTER_EINVAL;
    return flt_rfa_ss(&c, lags, nlag, coef, speed, A);
}

/* The modal p-method's eigenvalues at U (N <= FLTI_NMAX states). */
typedef struct flt_rfa_ctx {
    const flt_modal *c;
    const double *lags, *coef;
    int nlag, N;
    flutter_complex z[FLTI_NMAX];
} flt_rfa_ctx;

static int flt_rfa_roots(flt_rfa_ctx *x, double U)
{
    double A[FLTI_NMAX * FLTI_NMAX];
    flutter_complex H[FLTI_NMAX * FLTI_NMAX];
    int i, st;
    if ((st = flt_rfa_ss(x->c, x->lags, x->nlag, x->coef, U, A)) != FLUTTER_OK) return st;
    for (i = 0; i < x->N * x->N; ++i) H[i] = flt_c(A[i], 0.0);
    return flt_eig(x->N, H, x->z);
}

/* max Re s over every root, scaled by w_1: negative while stable */
static int flt_rfa_margin(void *user, double U, double *fx)
{
    flt_rfa_ctx *x = (flt_rfa_ctx *)user;
    int i, st = flt_rfa_roots(x, U);
    if (st != FLUTTER_OK) return st;
    *fx = -FLTI_HUGE;
    for (i = 0; i < x->N; ++i)
        if (x->z[i].re > *fx) *fx = x->z[i].re;
    *fx /= x->c->wn[0];
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_modal_p_method(const flutter_modal *m, const double *lags, int nlag, const flutter_options *o,
                                       flutter_modal_point *out)
{
    flt_opts r;
    flt_modal c;
    flt_rfa_ctx x;
    double coef[3 * FLTI_NMAX * FLTI_NMAX / 4 + 1], err, fprev = 0.0, Uprev = 0.0;
    flutter_complex zprev[FLTI_NMAX], zp2[FLTI_NMAX], pred[FLTI_NMAX];
    int st, j, i, rank[FLTI_NMAX], have2 = 0;
    if (!out) return FLUTTER_EINVAL;
    if ((st = flt_rfa_check(lags, nlag)) != FLUTTER_OK) return st;
    if ((st = flt_modal_setup(m, o, &r, &c)) != FLUTTER_OK) return st;
    /* states beyond FLUTTER_MAX_MODES; then (3 + nlag) n^2 <= 3/4 FLTI_NMAX^2 fits coef */
    if (c.n * (2 + nlag) > FLUTTER_MAX_MODES) return FLUTTER_EINVAL;
    if ((st = flt_rfa_fit(&c, lags, nlag, coef, &err)) != FLUTTER_OK) return st;
    x.c = &c; x.lags = lags; x.coef = coef; x.nlag = nlag; x.N = c.n * (2 + nlag);
    for (i = 0; i < x.N; ++i) zprev[i] = zp2[i] = flt_c(0.0, 0.0);
    for (j = 0; j <= r.v_points; ++j) {
        double U = flt_sweep_v(&r, j) * m->b * c.wn[0], f;
        if ((st = flt_rfa_margin(&x, U, &f)) != FLUTTER_OK) return st;
        if (j == 0) {
            if (f >= 0.0) return FLUTTER_EUNSTABLE;
            /* modes by frequency at v_min (the oscillatory roots, Im > 0);
               -1 for a root real there (an aerodynamic lag) */
            flt_assign(x.N, 0, x.z, 0);
            for (i = 0; i < x.N; ++i) {
                int q, rk = 0;
                rank[i] = -1;
                if (!(x.z[i].im > 1e-9 * flt_abs(x.z[i]))) continue;
                for (q = 0; q < x.N; ++q)
                    if (x.z[q].im > 1e-9 * flt_abs(x.z[q]) && x.z[q].im < x.z[i].im) ++rk;
                rank[i] = rk;
            }
        } else {
            for (i = 0; i < x.N; ++i)
                pred[i] = have2 ? flt_add(zprev[i], flt_sub(zprev[i], zp2[i])) : zprev[i];
            flt_assign(x.N, pred, x.z, 0);
            have2 = 1;
        }
        if (j > 0 && f >= 0.0) {
            double Ur, fr, best = -FLTI_HUGE;
            int pick = -1;
            st = flt_brent(flt_rfa_margin, &x, Uprev, U, fprev, f, r.tol, r.max_iter, &Ur);
            if (st != FLUTTER_OK) return st;
            if ((st = flt_rfa_margin(&x, Ur, &fr)) != FLUTTER_OK) return st;
            for (i = 0; i < x.N; ++i) pred[i] = zprev[i];
            flt_assign(x.N, pred, x.z, 0);
            /* the critical root of the upper half-plane (its conjugate has
               the same real part to rounding) */
            for (i = 0; i < x.N; ++i)
                if (x.z[i].im >= -1e-9 * flt_abs(x.z[i]) && x.z[i].re > best) { best = x.z[i].re; pick = i; }
            if (pick < 0) return FLUTTER_ENOCONV;
            /* neutral there: |Re s| tiny against the root (or, for a real
               root, against w_1) */
            if (!(FLUTTER_FABS(x.z[pick].re) <= 1e-6 * (flt_abs(x.z[pick]) + c.wn[0]))) return FLUTTER_ENOCONV;
            out->speed = Ur;
            out->onset = 1;
            out->divergence = !(FLUTTER_FABS(x.z[pick].im) > 1e-6 * c.wn[0]);
            out->omega = out->divergence ? 0.0 : FLUTTER_FABS(x.z[pick].im);
            out->k = out->omega * m->b / Ur;
            out->mode = rank[pick];
            return FLUTTER_OK;
        }
        for (i = 0; i < x.N; ++i) {
            zp2[i] = zprev[i];
            zprev[i] = x.z[i];
        }
        fprev = f;
        Uprev = U;
    }
    return FLUTTER_NO_FLUTTER;
}

/* ------------------------------------------------------------------------ */
/* Flight conditions: atmosphere, dimensional sections, the match point     */
/* ------------------------------------------------------------------------ */

FLUTTER_DEF int flutter_isa(double altitude_m, flutter_atmosphere *out)
{
    /* US Standard Atmosphere 1976 below 86 km: geopotential layers with
       linear temperature; base pressures follow from the hydrostatic
       equation layer by layer. */
    static const double Hb[8] = { 0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0 };
    static const double Lb[7] = { -0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002 };
    const double r0 = 6356766.0, g0 = 9.80665, R = 287.05287, gamma = 1.4;
    double H, T = 288.15, p = 101325.0;
    int i;
    if (!out || !flt_finite(altitude_m) || !(altitude_m >= -5000.0) || !(altitude_m <= 86000.0))
        return FLUTTER_EINVAL;
    H = r0 * altitude_m / (r0 + altitude_m);
    for (i = 0; i < 7; ++i) {
        double top = (i == 6 || H < Hb[i + 1]) ? H : Hb[i + 1];
        double dH = top - Hb[i], Tt = T + Lb[i] * dH;
        p = Lb[i] == 0.0 ? p * FLUTTER_EXP(-g0 * dH / (R * T)) : p * FLUTTER_POW(T / Tt, g0 / (R * Lb[i]));
        T = Tt;
        if (top == H) break;
    }
    out->T = T;
    out->p = p;
    out->rho = p / (R * T);
    out->c = FLUTTER_SQRT(gamma * R * T);
    return FLUTTER_OK;
}

static int flt_check_wing(const flutter_wing *w)
{
    if (!w) return FLUTTER_EINVAL;
    if (!flt_finite(w->b) || !flt_finite(w->m) || !flt_finite(w->I_p) || !flt_finite(w->a)
        || !flt_finite(w->e) || !flt_finite(w->omega_h) || !flt_finite(w->omega_alpha))
        return FLUTTER_EINVAL;
    if (!(w->b > 0.0) || !(w->m > 0.0) || !(w->I_p > 0.0) || !(w->omega_h >= 0.0) || !(w->omega_alpha > 0.0))
        return FLUTTER_EINVAL;
    return FLUTTER_OK;
}

FLUTTER_DEF int flutter_wing_section(const flutter_wing *w, double rho, flutter_section *s)
{
    flt_sec c;
    flutter_section t;
    int st;
    if (!s || !flt_finite(rho) || !(rho > 0.0)) return FLUTTER_EINVAL;
    if ((st = flt_check_wing(w)) != FLUTTER_OK) return st;
    t.a = w->a;
    t.e = w->e;
    t.mu = w->m / (FLTI_PI * rho * w->b * w->b);
    t.r2 = w->I_p / (w->m * w->b * w->b);
    t.sigma = w->omega_h / w->omega_alpha;
    if ((st = flt_check_section(&t, &c)) != FLUTTER_OK) return st;
    *s = t;
    return FLUTTER_OK;
}

static void flt_match_zero(flutter_match *m)
{
    m->speed = m->omega = m->mach = m->k = m->mu = m->eas = m->q = m->altitude = 0.0;
    m->iterations = 0;
    m->air.T = m->air.p = m->air.rho = m->air.c = 0.0;
    m->point.speed = m->point.freq = m->point.k = 0.0;
    m->point.branch = m->point.onset = m->point.divergence = 0;
    m->status = FLUTTER_NO_FLUTTER;
}

/* Fills the dimensional numbers of a match from a nondimensional point. */
static void flt_match_fill(const flutter_wing *w, const flutter_atmosphere *air, const flutter_point *p,
                           double mu, flutter_match *m)
{
    const double rho0 = 1.225;   /* the standard's sea-level density, as EAS is defined */
    m->point = *p;
    m->speed = p->speed * w->b * w->omega_alpha;
    m->omega = p->freq * w->omega_alpha;
    m->k = p->k;
    m->mu = mu;
    m->mach = m->speed / air->c;
    m->eas = m->speed * FLUTTER_SQRT(air->rho / rho0);
    m->q = 0.5 * air->rho * m->speed * m->speed;
    m->air = *air;
}

/* The text's steps 2, 7, 8: from M = 0, solve, take the flutter Mach number
   M_F(M), solve again at it, until the Mach number a solve gives agrees
   with the one it assumed to 1e-12. The text's plain step M <- M_F(M) is
   taken until the root of F(M) = M_F(M) - M is bracketed (under
   Prandtl-Glauert M_F falls with M, so its second step usually does it);
   then regula falsi (Illinois) on the bracket: the plain step converges
   linearly at the rate |M_F'|, 0.5 to 0.9 at high altitude, and can leave
   the bracket where a solve has no flutter in the k range. A solve found
   unstable at k_max (EUNSTABLE: its flutter speed lies below the range)
   counts as F < 0. *out is written only on success. */
static int flt_match(const flutter_wing *w, double altitude_m, const flutter_options *o, int sdof,
                     flutter_match *out)
{
    flutter_options oo;
    flutter_atmosphere air;
    flutter_section s;
    flutter_match mm;
    flt_opts r;
    double M = 0.0, lo = 0.0, Flo = 0.0, hi = 1.0, Fhi = 0.0, mu, inertia;
    int st, it, have_hi = 0, tried_top = 0, side = 0, hi_known = 0;
    int m_free;   /* nothing depends on M: one solve is the answer */
    if (!out) return FLUTTER_EINVAL;
    if ((st = flt_check_wing(w)) != FLUTTER_OK) return st;
    if ((st = flutter_isa(altitude_m, &air)) != FLUTTER_OK) return st;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    if (!sdof && (st = flutter_wing_section(w, air.rho, &s)) != FLUTTER_OK) return st;
    if (o) oo = *o;
    else flt_options_zero(&oo);
    m_free = !r.aero && r.compressibility == FLUTTER_INCOMPRESSIBLE;
    mu = w->m / (FLTI_PI * air.rho * w->b * w->b);
    inertia = w->I_p / (FLTI_PI * air.rho * w->b * w->b * w->b * w->b);
    /* a wing whose numbers leave the double range on the way */
    if (!(mu > 0.0) || !flt_finite(mu) || !(inertia > 0.0) || !flt_finite(inertia)) return FLUTTER_EINVAL;
    for (it = 1; it <= r.max_iter; ++it) {
        flutter_point p;
        double F, Mn;
        int known = 1;   /* F is a number, not just a sign */
        oo.mach = M;
        st = sdof ? flutter_sdof(w->a, inertia, &oo, &p) : flutter_k_method(&s, &oo, &p);
        if (st == FLUTTER_EUNSTABLE && it > 1) {
            F = -1.0;
            known = 0;
        } else if (st != FLUTTER_OK) {
            return st;
        } else {
            flt_match_fill(w, &air, &p, mu, &mm);
            if (!(mm.speed > 0.0) || !flt_finite(mm.q) || !(mm.omega > 0.0 || p.divergence)) return FLUTTER_EINVAL;
            F = mm.mach - M;
            if (FLUTTER_FABS(F) <= 1e-12 || m_free) {
                if (!(mm.mach < 1.0)) return FLUTTER_ESUPERSONIC;
                mm.altitude = altitude_m;
                mm.iterations = it;
                mm.status = FLUTTER_OK;
                *out = mm;
                return FLUTTER_OK;
            }
        }
        if (F > 0.0) {
            lo = M; Flo = F;
            if (side == 1) Fhi *= 0.5;    /* Illinois: the stale end weighs half */
            side = 1;
        } else {
            hi = M; Fhi = F; have_hi = 1; hi_known = known;
            if (side == -1) Flo *= 0.5;
            side = -1;
        }
        if (!have_hi) {
            Mn = mm.mach;                  /* the text's step */
            if (!(Mn < 1.0)) {
                /* past Mach 1: try just below it once; still F > 0 there means
                   the match point is supersonic */
                if (tried_top) return FLUTTER_ESUPERSONIC;
                tried_top = 1;
                Mn = 0.999;
            }
        } else if (hi - lo <= 1e-13) {
            /* the bracket has closed on no match: on one side flutter lies
               below the k range (raise k_max), or M_F jumps across M */
            return hi_known ? FLUTTER_ENOCONV : FLUTTER_EUNSTABLE;
        } else if (!hi_known || Flo == Fhi) {
            Mn = 0.5 * (lo + hi);
        } else {
            Mn = lo - Flo * (hi - lo) / (Fhi - Flo);
            if (!(Mn > lo && Mn < hi)) Mn = 0.5 * (lo + hi);
        }
        M = Mn;
    }
    return FLUTTER_ENOCONV;
}

FLUTTER_DEF int flutter_match_point(const flutter_wing *w, double altitude_m, const flutter_options *o,
                                    flutter_match *out)
{
    return flt_match(w, altitude_m, o, 0, out);
}

FLUTTER_DEF int flutter_sdof_match_point(const flutter_wing *w, double altitude_m, const flutter_options *o,
                                         flutter_match *out)
{
    return flt_match(w, altitude_m, o, 1, out);
}

FLUTTER_DEF int flutter_boundary(const flutter_wing *w, const double *altitudes_m, int n,
                                 const flutter_options *o, flutter_match *out)
{
    int i, st;
    if (!altitudes_m || !out || n < 1) return FLUTTER_EINVAL;
    for (i = 0; i < n; ++i) {
        flutter_match *m = &out[i];
        st = flt_match(w, altitudes_m[i], o, 0, m);
        if (st == FLUTTER_EINVAL || st == FLUTTER_ECALLBACK) return st;
        if (st != FLUTTER_OK) {
            /* this altitude has no answer; the row says why and holds zeros */
            flutter_match z;
            flt_match_zero(&z);
            z.altitude = altitudes_m[i];
            z.status = st;
            *m = z;
        }
    }
    return FLUTTER_OK;
}

/* The altitude where the match point's TAS (what = 0) or Mach number
   (what = 1) equals the target: a scan in 1 km steps from -5 km to 86 km,
   then Brent on the bracket, in z = altitude + 10 km so the relative
   tolerance never meets zero. */
typedef struct flt_alt_ctx {
    const flutter_wing *w;
    const flutter_options *o;
    double target;
    int what;
    flutter_match m;
} flt_alt_ctx;

static int flt_alt_f(void *user, double z, double *fx)
{
    flt_alt_ctx *c = (flt_alt_ctx *)user;
    int st = flt_match(c->w, z - 10000.0, c->o, 0, &c->m);
    if (st != FLUTTER_OK) return st == FLUTTER_NO_FLUTTER ? FLUTTER_ENOCONV : st;
    *fx = (c->what == 0 ? c->m.speed : c->m.mach) - c->target;
    return FLUTTER_OK;
}

static int flt_altitude_for(const flutter_wing *w, int what, double target, const flutter_options *o,
                            flutter_match *out)
{
    flt_alt_ctx c;
    flt_opts r;
    double zprev = 0.0, fprev = 0.0, z, f, zr;
    int st, i, have = 0;
    if (!out || !flt_finite(target) || !(target > 0.0)) return FLUTTER_EINVAL;
    if ((st = flt_check_wing(w)) != FLUTTER_OK) return st;
    if ((st = flt_resolve_options(o, &r)) != FLUTTER_OK) return st;
    c.w = w; c.o = o; c.target = target; c.what = what;
    for (i = 0; i <= 91; ++i) {
        z = 5000.0 + 1000.0 * (double)i;
        st = flt_alt_f(&c, z, &f);
        if (st == FLUTTER_ENOCONV || st == FLUTTER_ESUPERSONIC || st == FLUTTER_EUNSTABLE) { have = 0; continue; }
        if (st != FLUTTER_OK) return st;
        if (have && (f >= 0.0) != (fprev >= 0.0)) {
            st = flt_brent(flt_alt_f, &c, zprev, z, fprev, f, r.tol, r.max_iter, &zr);
            if (st != FLUTTER_OK) return st;
            if ((st = flt_alt_f(&c, zr, &f)) != FLUTTER_OK) return st;
            *out = c.m;
            return FLUTTER_OK;
        }
        zprev = z; fprev = f; have = 1;
    }
    return FLUTTER_NO_FLUTTER;
}

FLUTTER_DEF int flutter_altitude_for_speed(const flutter_wing *w, double tas, const flutter_options *o,
                                           flutter_match *out)
{
    return flt_altitude_for(w, 0, tas, o, out);
}

FLUTTER_DEF int flutter_altitude_for_mach(const flutter_wing *w, double mach, const flutter_options *o,
                                          flutter_match *out)
{
    if (!(mach < 1.0)) return FLUTTER_EINVAL;
    return flt_altitude_for(w, 1, mach, o, out);
}


#ifdef __cplusplus
}
#endif
#undef FLTI_PI
#undef FLTI_K_FLOOR
#undef FLTI_V_LO
#undef FLTI_V_HI
#undef FLTI_EULER_GAMMA
#undef FLTI_COARSE
#undef FLTI_NMAX
#undef FLTI_NOINLINE
#undef FLTI_KSLOTS
#undef FLTI_KTMP
#undef FLTI_SPLIT
#undef FLTI_KFOUND
#undef FLTI_PK_MARKS
#undef FLTI_FOLLOW_DEPTH
#undef FLTI_K_EXTRAP
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif /* FLUTTER_IMPLEMENTATION_INCLUDED */
#endif /* FLUTTER_IMPLEMENTATION */

/*
------------------------------------------------------------------------------
This software is available under 2 licenses -- choose whichever you prefer.
------------------------------------------------------------------------------
ALTERNATIVE A - MIT License
Copyright (c) 2026 the flutter.h authors
Permission is hereby granted, free of charge, to any person obtaining a copy of
this software and associated documentation files (the "Software"), to deal in
the Software without restriction, including without limitation the rights to
use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies
of the Software, and to permit persons to whom the Software is furnished to do
so, subject to the following conditions:
The above copyright notice and this permission notice shall be included in all
copies or substantial portions of the Software.
THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.
------------------------------------------------------------------------------
ALTERNATIVE B - Public Domain (www.unlicense.org)
This is free and unencumbered software released into the public domain.
Anyone is free to copy, modify, publish, use, compile, sell, or distribute this
software, either in source code form or as a compiled binary, for any purpose,
commercial or non-commercial, and by any means.
In jurisdictions that recognize copyright laws, the author or authors of this
software dedicate any and all copyright interest in the software to the public
domain. We make this dedication in perpetuity for the benefit of our heirs and
successors. We intend this dedication to be an overt act of relinquishment in
perpetuity of all present and future rights to this software under copyright
law.
THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN
ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION
WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
------------------------------------------------------------------------------
*/
