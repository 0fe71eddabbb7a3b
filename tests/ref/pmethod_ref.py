#!/usr/bin/python3
"""p-method reference (aerodynamics polynomial in p), text's exercise section.

Written from docs/theory.md ("p-method with aerodynamics polynomial in p"):

  det[ p^2 M + K/V^2 + Ahat(p) ] = 0,  M = mu [[1, x], [x, r2]],  K = mu diag(sigma^2, r2)
  Ahat11 = p^2 + 2 p C
  Ahat12 = -a p^2 + p + 2 C + 2 (1/2 - a) p C
  Ahat21 = -a p^2 - 2 (1/2 + a) p C
  Ahat22 = (1/8 + a^2) p^2 + (1/2 - a) p - 2 (1/2 + a) C - 2 (1/4 - a^2) p C
  quasi-steady: C = 1 (all terms);  steady: only Ahat12 = 2, Ahat22 = -2 (1/2 + a).

The 2x2 determinant is expanded exactly as a quartic in p (coefficient lists, mpmath),
solved with mpmath.polyroots; roots reported as s/w_alpha = p V.

Flutter: lowest V (scan 0.005 .. 6, step 0.005) where a root with Im != 0 gets Re > 0,
  refined to >= 20 digits:
    quasi-steady: 2-D findroot on Re/Im of det(i kappa; V) = 0 (p = i kappa at the crossing);
    steady: the quartic is a quadratic in P = p^2 with real coefficients c4 P^2 + c2 P + c0 and
      the crossing is the coalescence c2^2 - 4 c4 c0 = 0 (findroot in V), P = -c2/(2 c4) there.
Divergence: a real root crosses zero  <=>  constant coefficient det(p = 0; V) = 0, findroot in V;
  compared with the closed form sqrt(mu r2 / (1 + 2a)).

Output: tests/data/pmethod.txt.  Run: /usr/bin/python3 tests/ref/pmethod_ref.py
"""
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpmath as mp  # noqa: E402
import theo  # noqa: E402
from theo import fmt  # noqa: E402

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, '..', 'data')
SCRIPT = 'tests/ref/pmethod_ref.py'

SEC = dict(a=mp.mpf('-0.2'), e=mp.mpf('-0.1'), mu=mp.mpf(20), r2=mp.mpf('0.24'), sigma=mp.mpf('0.4'))
V_TABLE = ['0.5', '1.0', '1.5', '2.0', '2.5']
MODELS = ('quasisteady', 'steady')
HALF = mp.mpf(1) / 2


def padd(p, q):
    n = max(len(p), len(q))
    return [(p[i] if i < len(p) else 0) + (q[i] if i < len(q) else 0) for i in range(n)]


def pmul(p, q):
    r = [mp.mpf(0)] * (len(p) + len(q) - 1)
    for i, pi in enumerate(p):
        for j, qj in enumerate(q):
            r[i + j] += pi * qj
    return r


def ahat(model, a):
    """Ahat entries as ascending coefficient lists in p (C = 1 for quasi-steady)."""
    if model == 'quasisteady':
        C = mp.mpf(1)
        A11 = [0, 2 * C, 1]
        A12 = [2 * C, 1 + 2 * (HALF - a) * C, -a]
        A21 = [0, -2 * (HALF + a) * C, -a]
        A22 = [-2 * (HALF + a) * C, (HALF - a) - 2 * (mp.mpf(1) / 4 - a**2) * C, mp.mpf(1) / 8 + a**2]
    elif model == 'steady':
        A11 = [0, 0, 0]
        A12 = [2, 0, 0]
        A21 = [0, 0, 0]
        A22 = [-2 * (HALF + a), 0, 0]
    else:
        raise ValueError(model)
    return A11, A12, A21, A22


def detpoly(model, V, sec=SEC):
    """Ascending coefficients c0..c4 of det[p^2 M + K/V^2 + Ahat(p)]."""
    a, mu, r2, s = sec['a'], sec['mu'], sec['r2'], sec['sigma']
    x = sec['e'] - a
    V = mp.mpf(V)
    A11, A12, A21, A22 = ahat(model, a)
    E11 = padd([mu * s**2 / V**2, 0, mu], A11)
    E12 = padd([0, 0, mu * x], A12)
    E21 = padd([0, 0, mu * x], A21)
    E22 = padd([mu * r2 / V**2, 0, mu * r2], A22)
    d = padd(pmul(E11, E22), [-c for c in pmul(E12, E21)])
    return [mp.mpf(c) for c in d]


def peval(c, p):
    return sum(ci * p**i for i, ci in enumerate(c))


def roots_s(model, V):
    """4 roots s/w_alpha = p V, sorted by (Im, Re); |Im| < 1e-22 set to 0."""
    c = detpoly(model, V)
    ps = mp.polyroots(list(reversed(c)), maxsteps=400, extraprec=120)
    out = []
    for p in ps:
        s = mp.mpc(p) * mp.mpf(V)
        if abs(s.imag) < mp.mpf(10)**-22:
            s = mp.mpc(s.real, 0)
        if abs(s.real) < mp.mpf(10)**-22:
            s = mp.mpc(0, s.imag)
        out.append(s)
    out.sort(key=lambda z: (z.imag, z.real))
    return out


def divergence(model):
    Vd_closed = mp.sqrt(SEC['mu'] * SEC['r2'] / (1 + 2 * SEC['a']))
    Vd = mp.findroot(lambda V: detpoly(model, V)[0], Vd_closed * mp.mpf('1.01'))
    # a real root really crosses zero there
    for V in (Vd * mp.mpf('0.999'), Vd * mp.mpf('1.001')):
        rs = roots_s(model, V)
        assert any(z.imag == 0 for z in rs)
    return Vd, Vd_closed


def scan_flutter(model):
    V = mp.mpf('0.005')
    prev = None
    while V <= 6:
        rs = roots_s(model, V)
        unstable = [z for z in rs if z.imag != 0 and z.real > 0]
        if unstable and prev is not None:
            return prev, V
        prev = V
        V += mp.mpf('0.005')
    return None


def flutter(model):
    br = scan_flutter(model)
    assert br is not None
    V0, V1 = br
    if model == 'steady':
        def disc(V):
            c = detpoly(model, V)
            assert all(abs(c[i]) < mp.mpf(10)**-25 for i in (1, 3))
            return c[2]**2 - 4 * c[4] * c[0]
        Vf = mp.findroot(disc, (V0, V1), solver='anderson')
        c = detpoly(model, Vf)
        P = -c[2] / (2 * c[4])
        assert P < 0
        kap = mp.sqrt(-P)
    else:
        # guess kappa from the unstable root just above the bracket
        rs = roots_s(model, V1)
        z = max((z for z in rs if z.imag > 0), key=lambda z: z.real)
        kap0 = z.imag / V1

        def F(kap, V):
            d = peval(detpoly(model, V), mp.mpc(0, 1) * kap)
            return [d.real, d.imag]
        kap, Vf = mp.findroot(F, (kap0, (V0 + V1) / 2))
        kap, Vf = mp.re(kap), mp.re(Vf)
        assert V0 <= Vf <= V1 + mp.mpf('0.005')
        assert abs(peval(detpoly(model, Vf), mp.mpc(0, 1) * kap)) < mp.mpf(10)**-24
    Om = kap * Vf
    return Vf, Om, kap


def main():
    lines = []
    summary = {}
    for model in MODELS:
        for Vt in V_TABLE:
            rs = roots_s(model, mp.mpf(Vt))
            row = ['roots', model, Vt]
            for z in rs:
                row += [fmt(z.real), fmt(z.imag)]
            lines.append(' '.join(row))
        Vf, Om, kap = flutter(model)
        Vd, Vd_closed = divergence(model)
        assert abs(Vd - Vd_closed) < mp.mpf(10)**-25
        summary[model] = (Vf, Om, kap, Vd)
        lines.append(' '.join(['flutter', model, fmt(Vf), fmt(Om), fmt(kap)]))
        lines.append(' '.join(['divergence', model, fmt(Vd)]))
        print('%-12s flutter V=%s Omega=%s k=%s  divergence V=%s (closed form %s)'
              % (model, mp.nstr(Vf, 20), mp.nstr(Om, 20), mp.nstr(kap, 12), mp.nstr(Vd, 20), mp.nstr(Vd_closed, 20)))
    # the required check (docs/theory.md): steady flutter V = 1.8425, Omega = 0.5568; V_D = 2.828
    Vf, Om, kap, Vd = summary['steady']
    assert abs(Vf - mp.mpf('1.8425')) < 5e-5 and abs(Om - mp.mpf('0.5568')) < 5e-5, (Vf, Om)
    assert abs(Vd - mp.mpf('2.828')) < 5e-4
    print('CHECK steady: flutter V=%s Omega=%s (1.8425/0.5568), divergence %s (2.828)  OK'
          % (mp.nstr(Vf, 8), mp.nstr(Om, 8), mp.nstr(Vd, 8)))

    hdr = theo.header_common(SCRIPT) + [
        "# p-method with aerodynamics polynomial in p, the text's exercise section:",
        '#   a = -0.2, e = -0.1 (x = 0.1), mu = 20, r2 = 0.24, sigma = 0.4.',
        '# det[ p^2 M + K/V^2 + Ahat(p) ] = 0, M = mu [[1, x], [x, r2]], K = mu diag(sigma^2, r2), p = s b/U;',
        '#   Ahat11 = p^2 + 2pC, Ahat12 = -a p^2 + p + 2C + 2(1/2 - a)pC, Ahat21 = -a p^2 - 2(1/2 + a)pC,',
        '#   Ahat22 = (1/8 + a^2)p^2 + (1/2 - a)p - 2(1/2 + a)C - 2(1/4 - a^2)pC.',
        '#   model quasisteady: C = 1, all terms.  model steady: only Ahat12 = 2, Ahat22 = -2(1/2 + a).',
        '# Determinant expanded exactly into a quartic in p, roots by mpmath.polyroots (extraprec 120).',
        '# Flutter: lowest V where a root with nonzero imaginary part gets a positive real part',
        '#   (scan V = 0.005..6 step 0.005, then refined: quasisteady by 2-D findroot of det(i k; V) = 0,',
        '#   steady by findroot of the discriminant of c4 P^2 + c2 P + c0 (P = p^2) = coalescence).',
        '# Divergence: a real root crosses zero, i.e. det(p = 0; V) = 0; equals sqrt(mu r2/(1 + 2a)) = sqrt(8).',
        '# Check (docs/theory.md): steady flutter V = 1.8425, Omega = 0.5568 -- reproduced (asserted).',
        '# Row formats (whitespace separated; first word is the row kind):',
        '#   roots <model> V  Re(s1) Im(s1)  Re(s2) Im(s2)  Re(s3) Im(s3)  Re(s4) Im(s4)',
        '#       s = p V = s/w_alpha, the 4 roots sorted by Im ascending, then Re ascending;',
        '#       Im (Re) printed as exactly 0.0 when |Im| (|Re|) < 1e-22 (real / purely imaginary roots).',
        '# Note: the quasi-steady (C = 1) model flutters already at V = 0.9376 in its pitch mode (k = 1.0037,',
        '#   Re s only 0.0015 at V = 1); the same point is the K-method with C = 1 at g = 0 (cross-checked).',
        '#   flutter <model> V_F  Omega_F  k_F        (Omega_F = w/w_alpha = V_F k_F, k_F = Im p at the crossing)',
        '#   divergence <model> V_D',
        '#   <model> is quasisteady or steady.',
    ]
    with open(os.path.join(DATA, 'pmethod.txt'), 'w') as fh:
        fh.write('\n'.join(hdr) + '\n')
        fh.write('\n'.join(lines) + '\n')
    print('wrote tests/data/pmethod.txt')


if __name__ == '__main__':
    main()
