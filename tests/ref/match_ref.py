#!/usr/bin/python3
"""Reference match points (flutter speed at the Mach number it flies) for a
dimensional typical section, by the K-method with the exact Theodorsen
function and an optional Prandtl-Glauert factor.  Written from
docs/theory.md, independently of flutter.h.  mpmath, 30 digits.

Dimensional section (flutter_wing): semichord b [m], mass m [kg/m], I_p
[kg m^2/m, about the elastic axis], a and e [semichords aft of mid-chord],
omega_h and omega_alpha [rad/s].  Nondimensional: mu = m/(pi rho b^2),
x = e - a, r2 = I_p/(m b^2), sigma = omega_h/omega_alpha.

K-method (docs/theory.md): at each k the flutter determinant is a complex
quadratic in X = (omega_alpha/omega)^2 (1 + i g); for the roots with
Re X > 0, Omega = 1/sqrt(Re X), g = Im X/Re X, V = Omega/k.  k is swept
from 1 down to 0.001 on a logarithmic grid, the two roots are followed by
continuity (pairing that minimises the total jump), and flutter is where g
of a branch crosses 0 from below as k decreases (speed rises); the crossing
is refined with a bracketing root finder and the lowest-speed crossing is
taken.  Prandtl-Glauert: every circulatory term (every term carrying C) is
divided by beta = sqrt(1 - M^2), i.e. C is replaced by C/beta.

Match point at altitude h: M_0 = 0; solve the K-method at M_n, U_F = V_F b
omega_alpha, M_{n+1} = U_F/c(h); stop when |M_{n+1} - M_n| <= 1e-13.  The
iteration count reported is the number of K-method solves to reach that
stop (the solve at M = 0 counts as the first).  The values reported are
those of the fixed point itself, iterated on to |dM| <= 1e-26, so they are
the converged match point to all 16 printed digits; a C implementation that
stops at 1e-13 should agree to about 1e-12 relative.

Usage:  match_ref.py      writes tests/data/match.txt and prints a summary
"""
import os
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import isa_ref  # noqa: E402  (independent ISA model, same directory)

mp.mp.dps = 30

K_MAX = mp.mpf(1)
K_MIN = mp.mpf('0.001')
N_GRID = 600               # log-spaced k values from 1 to 0.001
MACH_TOL_REPORT = mp.mpf('1e-13')
MACH_TOL_FULL = mp.mpf('1e-26')
RHO_SL = mp.mpf('1.225')   # EAS reference density, kg/m^3

# ---------------------------------------------------------------- aerodynamics

_C_CACHE = {}


def theodorsen(k):
    """Exact C(k) = H1(2)/(H1(2) + i H0(2)), H_n(2) = J_n - i Y_n."""
    key = mp.nstr(k, 28)
    if key not in _C_CACHE:
        h1 = mp.besselj(1, k) - 1j * mp.bessely(1, k)
        h0 = mp.besselj(0, k) - 1j * mp.bessely(0, k)
        _C_CACHE[key] = h1 / (h1 + 1j * h0)
    return _C_CACHE[key]


def coefficients(k, a, beta):
    """l_h, l_alpha, m_h, m_alpha of docs/theory.md, circulatory terms / beta."""
    C = theodorsen(k) / beta
    j = mp.mpc(0, 1)
    lh = 1 - 2 * j * C / k
    la = -a - j / k - 2 * C / k**2 - 2 * j * (mp.mpf(1) / 2 - a) * C / k
    mh = -a + 2 * j * (mp.mpf(1) / 2 + a) * C / k
    ma = (mp.mpf(1) / 8 + a * a - j * (mp.mpf(1) / 2 - a) / k
          + 2 * (mp.mpf(1) / 2 + a) * C / k**2
          + 2 * j * (mp.mpf(1) / 4 - a * a) * C / k)
    return lh, la, mh, ma


def roots_X(k, a, x, mu, r2, sigma, beta):
    """The two roots X of the flutter determinant at reduced frequency k."""
    lh, la, mh, ma = coefficients(k, a, beta)
    A = mu * mu * sigma * sigma * r2
    B = -(mu * sigma * sigma * (mu * r2 + ma) + mu * r2 * (mu + lh))
    Cc = (mu + lh) * (mu * r2 + ma) - (mu * x + la) * (mu * x + mh)
    d = mp.sqrt(B * B - 4 * A * Cc)
    # numerically stable pair
    q = -(B + d) / 2 if mp.re(mp.conj(B) * d) >= 0 else -(B - d) / 2
    return q / A, Cc / q


def kgrid():
    r = mp.log(K_MIN / K_MAX) / (N_GRID - 1)
    return [K_MAX * mp.exp(r * i) for i in range(N_GRID)]


_GRID = None


def kmethod(a, x, mu, r2, sigma, mach=0):
    """Lowest-speed flutter point: returns (V_F, Omega_F, k_F).

    V = U/(b omega_alpha), Omega = omega/omega_alpha."""
    global _GRID
    if _GRID is None:
        _GRID = kgrid()
    beta = mp.sqrt(1 - mp.mpf(mach) ** 2)
    args = (a, x, mu, r2, sigma, beta)
    # follow both roots by continuity
    prev = roots_X(_GRID[0], *args)
    branches = [[prev[0]], [prev[1]]]
    for k in _GRID[1:]:
        z1, z2 = roots_X(k, *args)
        p0, p1 = branches[0][-1], branches[1][-1]
        if abs(z1 - p0) + abs(z2 - p1) <= abs(z1 - p1) + abs(z2 - p0):
            branches[0].append(z1)
            branches[1].append(z2)
        else:
            branches[0].append(z2)
            branches[1].append(z1)
    best = None
    for br in branches:
        for i in range(len(_GRID) - 1):
            X0, X1 = br[i], br[i + 1]
            if mp.re(X0) <= 0 or mp.re(X1) <= 0:
                continue
            g0 = mp.im(X0) / mp.re(X0)
            g1 = mp.im(X1) / mp.re(X1)
            if not (g0 < 0 and g1 >= 0):
                continue          # need g rising through 0 as k decreases
            kf, Xf = _refine(_GRID[i], _GRID[i + 1], X0, X1, args)
            Om = 1 / mp.sqrt(mp.re(Xf))
            V = Om / kf
            if best is None or V < best[0]:
                best = (V, Om, kf)
    if best is None:
        raise RuntimeError("no flutter crossing for k in [0.001, 1]")
    return best


def _refine(ka, kb, Xa, Xb, args):
    """g(k) = 0 between grid points ka > kb on the branch through Xa, Xb.

    The branch value at k is the root nearest the linear prediction from the
    bracket ends; Illinois (regula falsi) iteration until |g| < 1e-28."""
    def pick(k):
        t = (k - ka) / (kb - ka)
        guess = Xa + (Xb - Xa) * t
        z1, z2 = roots_X(k, *args)
        return z1 if abs(z1 - guess) <= abs(z2 - guess) else z2

    def g(k):
        X = pick(k)
        return mp.im(X) / mp.re(X)

    # Illinois (modified regula falsi) on the bracket [kb, ka]
    lo, hi = kb, ka
    glo, ghi = g(lo), g(hi)
    if glo == 0:
        return lo, pick(lo)
    if ghi == 0:
        return hi, pick(hi)
    assert (glo > 0) != (ghi > 0)
    side = 0
    eps = mp.mpf(10) ** (-mp.mp.dps + 2)
    for _ in range(400):
        kf = (lo * ghi - hi * glo) / (ghi - glo)
        gf = g(kf)
        if gf == 0 or hi - lo <= eps * hi:
            break
        if (gf > 0) == (ghi > 0):
            hi, ghi = kf, gf
            if side == +1:
                glo /= 2
            side = +1
        else:
            lo, glo = kf, gf
            if side == -1:
                ghi /= 2
            side = -1
        if min(abs(kf - lo), abs(kf - hi)) <= eps * kf and abs(gf) < eps:
            break
    else:
        raise RuntimeError("g(k) = 0 refinement did not converge")
    if not (kb <= kf <= ka) or abs(gf) > mp.mpf(10) ** (-mp.mp.dps + 5):
        raise RuntimeError("g(k) = 0 refinement failed near k = %s" % mp.nstr(ka, 8))
    return kf, pick(kf)


# ---------------------------------------------------------------- dimensional

class Wing:
    def __init__(self, name, b, m, Ip, a, e, omega_h, omega_alpha):
        self.name = name
        self.b = mp.mpf(b)
        self.m = mp.mpf(m)
        self.Ip = mp.mpf(Ip)
        self.a = mp.mpf(a)
        self.e = mp.mpf(e)
        self.omega_h = mp.mpf(omega_h)
        self.omega_alpha = mp.mpf(omega_alpha)
        self.x = self.e - self.a
        self.r2 = self.Ip / (self.m * self.b ** 2)
        self.sigma = self.omega_h / self.omega_alpha

    def mu(self, rho):
        return self.m / (mp.pi * rho * self.b ** 2)

    def flutter(self, rho, mach):
        return kmethod(self.a, self.x, self.mu(rho), self.r2, self.sigma, mach)


def match_point(wing, h, pg=True):
    """Match point at geometric altitude h.  Returns a dict.

    Plain fixed-point iteration M <- U_F(M)/c until |dM| <= 1e-13 (this gives
    the iteration count); then the fixed point of F(M) = U_F(M)/c - M is
    polished by the secant method to |dM| <= 1e-26 (values reported)."""
    T, p, rho, c = isa_ref.isa(h)
    mu = wing.mu(rho)

    def mach_of(M):
        V, Om, k = wing.flutter(rho, M if pg else 0)
        return V * wing.b * wing.omega_alpha / c

    M = mp.mpf(0)
    n = 0
    steps = []
    hist = [M]
    while True:
        M_new = mach_of(M)
        n += 1
        steps.append(abs(M_new - M))
        M = M_new
        hist.append(M)
        if not pg or steps[-1] <= MACH_TOL_REPORT:
            break
        if n > 1000:
            raise RuntimeError("Mach iteration did not converge")
        if M >= 1:
            raise RuntimeError("Mach iteration reached M >= 1")
    iters = n
    if pg:
        # secant on F(M) = mach_of(M) - M from the last two iterates
        m0, m1 = hist[-2], hist[-1]
        f0 = m1 - m0                     # F(m0) = mach_of(m0) - m0
        f1 = mach_of(m1) - m1
        for _ in range(50):
            if f1 == f0:
                break
            m2 = m1 - f1 * (m1 - m0) / (f1 - f0)
            m0, f0 = m1, f1
            m1 = m2
            f1 = mach_of(m1) - m1
            if abs(m1 - m0) <= MACH_TOL_FULL and abs(f1) <= MACH_TOL_FULL:
                break
        else:
            raise RuntimeError("secant polish did not converge")
        M = m1
    V, Om, k = wing.flutter(rho, M if pg else 0)
    U = V * wing.b * wing.omega_alpha
    if not pg:
        M = U / c
    omega = Om * wing.omega_alpha
    return dict(h=mp.mpf(h), U=U, omega=omega, M=M, k=k, mu=mu,
                EAS=U * mp.sqrt(rho / RHO_SL), q=rho * U * U / 2,
                iters=iters, rho=rho, c=c, V=V, Om=Om, steps=steps,
                resid=abs(M - U / c))


def altitude_for_speed(wing, U_target, h_lo, h_hi):
    """Geometric altitude where the pg match-point TAS equals U_target.

    mp.findroot (secant) on f(h) = U_F(h) - U_target from h_lo, h_hi, U_F(h)
    the converged match point.  findroot raises the working precision while
    it iterates; f is evaluated at 30 digits regardless (mp.workdps), so the
    K-method runs exactly as everywhere else.  Stops when the secant step is
    below 1e-19 |h| (~5e-16 m).  Returns (h, f(h))."""
    def f(h):
        with mp.workdps(30):
            return match_point(wing, +h)['U'] - U_target
    h = mp.findroot(f, (mp.mpf(h_lo), mp.mpf(h_hi)), solver='secant',
                    tol=mp.mpf('1e-19'), maxsteps=40)
    h = +h                      # back to 30 digits
    return h, f(h)


# ---------------------------------------------------------------- the cases

# Wing A: the text's exercise proportions (a = -1/5, e = -1/10, r2 = 6/25,
# sigma = 2/5) made dimensional: b = 1 m, m = 77 kg/m (mu = 20.008 at sea
# level; the exercise has mu = 20), I_p = r2 m b^2 = 18.48 kg m^2/m,
# omega_h = sigma omega_alpha.  omega_alpha = 59 rad/s puts the match point at
# M = 0.36 (sea level) to 0.69 (12 km).
WING_A = Wing('A', b=1, m=77, Ip='18.48', a='-0.2', e='-0.1',
              omega_h='23.6', omega_alpha=59)
# Wing B: a second section with round numbers (x = 0.15, r2 = 0.25,
# sigma = 0.4, mu = 20.79 at sea level); M = 0.375 to 0.70.
WING_B = Wing('B', b=1, m=80, Ip=20, a='-0.4', e='-0.25',
              omega_h=20, omega_alpha=50)

ALTITUDES = [0, 3000, 6000, 9000, 12000]


def fmt(v, n=16):
    if isinstance(v, int):
        return str(v)
    return mp.nstr(v, n, strip_zeros=False, min_fixed=-4, max_fixed=6)


def self_checks():
    """The text's exercise (mu = 20, exact C): V_F = 2.18391, Omega_F = 0.64898."""
    V, Om, k = kmethod(mp.mpf('-0.2'), mp.mpf('0.1'), mp.mpf(20),
                       mp.mpf('0.24'), mp.mpf('0.4'))
    assert abs(V - mp.mpf('2.18391495927435819740')) < mp.mpf('1e-18'), V
    assert abs(Om - mp.mpf('0.64898353680564927321')) < mp.mpf('1e-18'), Om
    assert abs(k - mp.mpf('0.29716520510546105161')) < mp.mpf('1e-18'), k
    # beta = 1 at M = 0 and PG lowers the flutter speed
    V7, _, _ = kmethod(mp.mpf('-0.2'), mp.mpf('0.1'), mp.mpf(20),
                       mp.mpf('0.24'), mp.mpf('0.4'), mp.mpf('0.7'))
    assert V7 < V


def main():
    self_checks()
    here = os.path.dirname(os.path.abspath(__file__))
    out = os.path.join(here, '..', 'data', 'match.txt')
    rows = []
    summary = []
    margins = []

    def add(kind, wing, pg, r):
        if pg:
            assert r['resid'] < mp.mpf('1e-25'), r['resid']   # M = U/c
            assert r['iters'] > 3
        else:
            assert r['iters'] == 1 and r['resid'] < mp.mpf('1e-28')
        rows.append(' '.join([kind, wing.name, 'pg' if pg else 'nopg',
                              fmt(r['h']), fmt(r['U']), fmt(r['omega']),
                              fmt(r['M']), fmt(r['k']), fmt(r['mu']),
                              fmt(r['EAS']), fmt(r['q']), str(r['iters'])]))
        last = r['steps'][-1] if pg else mp.mpf(0)
        prev = r['steps'][-2] if pg and len(r['steps']) >= 2 else mp.mpf(0)
        margins.append("%s %s %s h=%s: %s, %s" % (
            kind, wing.name, 'pg' if pg else 'nopg', mp.nstr(r['h'], 10),
            mp.nstr(last, 3) if pg else '-', mp.nstr(prev, 3) if pg else '-'))
        summary.append("%-7s %s %-4s h=%-9s U=%-10s M=%-8s k=%-8s iters=%-3s "
                       "|dM| at stop %s (previous %s), |M-U/c| %s"
                       % (kind, wing.name, 'pg' if pg else 'nopg',
                          mp.nstr(r['h'], 8), mp.nstr(r['U'], 8),
                          mp.nstr(r['M'], 6), mp.nstr(r['k'], 6), r['iters'],
                          mp.nstr(last, 3), mp.nstr(prev, 3),
                          mp.nstr(r['resid'], 3)))
        print(summary[-1], flush=True)

    inverse_notes = []
    for wing in (WING_A, WING_B):
        at = {}
        for h in ALTITUDES:
            r = match_point(wing, h)
            at[h] = r
            add('match', wing, True, r)
        r = match_point(wing, 6000, pg=False)
        add('match', wing, False, r)
        # inverse 1: the TAS of the 5000 m match point -> altitude (round trip)
        r5 = match_point(wing, 5000)
        add('match', wing, True, r5)
        hx, _ = altitude_for_speed(wing, r5['U'], 4900, 5100)
        ri = match_point(wing, hx)
        add('inverse', wing, True, ri)
        assert abs(hx - 5000) < mp.mpf('1e-12'), hx
        inverse_notes.append("wing %s: U_F(5000 m) = %s m/s -> h = %s m "
                             "(findroot; |h - 5000| = %s)"
                             % (wing.name, mp.nstr(r5['U'], 20), mp.nstr(hx, 20),
                                mp.nstr(abs(hx - 5000), 3)))
        # inverse 2: a round TAS between the 3000 m and 6000 m match points
        Uround = mp.mpf(int(mp.floor((at[3000]['U'] + at[6000]['U']) / 2)))
        h0 = 3000 + 3000 * (Uround - at[3000]['U']) / (at[6000]['U'] - at[3000]['U'])
        hy, _ = altitude_for_speed(wing, Uround, h0 - 50, h0 + 50)
        ry = match_point(wing, hy)
        add('inverse', wing, True, ry)
        assert abs(ry['U'] - Uround) < mp.mpf('1e-12'), ry['U']
        inverse_notes.append("wing %s: U = %s m/s (given) -> h = %s m "
                             "(findroot; U_F(h) - U = %s)"
                             % (wing.name, mp.nstr(Uround, 20), mp.nstr(hy, 20),
                                mp.nstr(ry['U'] - Uround, 3)))

    hdr = [
        "# Match points: K-method flutter speed flown at its own Mach number",
        "# source: tests/ref/match_ref.py (mpmath, 30 digits), from docs/theory.md:",
        "#   K-method with exact Theodorsen C(k) = H1/(H1 + i H0), H_n = J_n - i Y_n;",
        "#   k swept 1 -> 0.001 (%d log-spaced points), branches followed by continuity," % N_GRID,
        "#   lowest-speed crossing of g = 0 rising with speed, refined to full precision;",
        "#   Prandtl-Glauert (pg): every term carrying C divided by beta = sqrt(1 - M^2);",
        "#   atmosphere tests/ref/isa_ref.py (US 1976 as in docs/theory.md, R = 287.05287).",
        "# Match point: M_0 = 0, U_F = V_F b omega_alpha at M_n, M_{n+1} = U_F/c(h), stop",
        "#   when |M_{n+1} - M_n| <= 1e-13; 'iterations' = number of K-method solves to",
        "#   that stop, the solve at M = 0 included.  Values are the fixed point itself",
        "#   (iterated on to |dM| <= 1e-26; M = U/c holds to < 1e-26 on every pg row).",
        "# nopg: no compressibility correction, one K-method solve, M = U/c; iterations 1.",
        "# kind 'inverse': U is GIVEN and h is the computed answer, the altitude where the",
        "#   pg match-point TAS equals U (mp.findroot, secant, on U_F(h) - U; ~5e-16 m).",
        "#   The first inverse row per wing gives U = U_F(5000 m) (round trip: h = 5000),",
        "#   the second a round U.",
        "# wings (flutter_wing; b [m], m [kg/m], I_p [kg m^2/m about the elastic axis],",
        "#   a, e [semichords aft of mid-chord], omega_h, omega_alpha [rad/s]):",
    ]
    for w in (WING_A, WING_B):
        hdr.append("# wing %s b=%s m=%s I_p=%s a=%s e=%s omega_h=%s omega_alpha=%s"
                   % (w.name, fmt(w.b), fmt(w.m), fmt(w.Ip), fmt(w.a), fmt(w.e),
                      fmt(w.omega_h), fmt(w.omega_alpha)))
        hdr.append("#   (x = %s, r2 = %s, sigma = %s)"
                   % (mp.nstr(w.x, 16), mp.nstr(w.r2, 16), mp.nstr(w.sigma, 16)))
    hdr.append("#   wing A has the text's exercise proportions (a = -1/5, e = -1/10, r2 = 6/25,")
    hdr.append("#   sigma = 2/5; mu = 20.008 at sea level, the exercise's mu = 20).")
    for s in inverse_notes:
        hdr.append("# inverse, " + s)
    hdr.append("# stop margins, row by row (|dM| of the stopping step, and of the step before;")
    hdr.append("#   the stop is the first |dM| <= 1e-13):")
    for i, s in enumerate(margins):
        hdr.append("#   row %2d: %s" % (i + 1, s))
    hdr.append("# EAS = U sqrt(rho/1.225); q = rho U^2/2; mu = m/(pi rho b^2) at h.")
    hdr.append("# columns: kind wing pg h_m U_ms omega_F_rads Mach k mu EAS_ms q_Pa iterations")
    with open(out, 'w') as f:
        f.write('\n'.join(hdr + rows) + '\n')
    print("wrote", os.path.normpath(out))
    for s in inverse_notes:
        print(s)


if __name__ == '__main__':
    sys.exit(main())
