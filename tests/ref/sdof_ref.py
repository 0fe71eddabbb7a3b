#!/usr/bin/python3
"""Single-degree-of-freedom (pitch only) flutter reference.

Written from docs/theory.md ("Single degree of freedom"):

  mu r2 (1 - (w_alpha/w)^2) + m_a(k) = 0,   inertia = mu r2 = I_P/(pi rho b^4)
  Im m_a(k_F) = 0 gives k_F;  X = (w_alpha/w_F)^2 = 1 + Re m_a(k_F)/inertia, must be > 0;
  Omega_F = 1/sqrt(X);  V_F = Omega_F / k_F.

All roots of Im m_a(k) = 0 in k in [0.001, 1] are found: sign changes of the smooth function
k^2 Im m_a(k) on 20000 log-spaced points, refined with mpmath.findroot (anderson, bracketed).

Output: tests/data/sdof.txt.  Run: /usr/bin/python3 tests/ref/sdof_ref.py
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
SCRIPT = 'tests/ref/sdof_ref.py'

A_LIST = ['-0.55', '-0.6', '-0.7', '-0.8', '-0.9', '-1.0']
INERTIA = ['1000', '3000', '10000']
NGRID = 20000
K_MIN, K_MAX = mp.mpf('0.001'), mp.mpf(1)


def m_alpha(k, a, Cfun):
    return theo.coeffs(k, a, Cfun(k))[3]


def h(k, a, Cfun):
    return k * k * m_alpha(k, a, Cfun).imag


def main():
    ks = [K_MIN * (K_MAX / K_MIN) ** (mp.mpf(j) / (NGRID - 1)) for j in range(NGRID)]
    ks[0], ks[-1] = K_MIN, K_MAX
    lines = []
    for model in ('exact', 'approx'):
        Cfun = theo.C_MODELS[model]
        Cs = [Cfun(k) for k in ks]
        for at in A_LIST:
            a = mp.mpf(at)
            hv = [k * k * theo.coeffs(k, a, C)[3].imag for k, C in zip(ks, Cs)]
            roots = []
            for j in range(NGRID - 1):
                if hv[j] == 0:
                    raise RuntimeError('grid point on a root')
                if hv[j] * hv[j + 1] < 0:
                    kr = mp.re(mp.findroot(lambda k: h(k, a, Cfun), (ks[j], ks[j + 1]), solver='anderson'))
                    assert ks[j] <= kr <= ks[j + 1]
                    assert abs(m_alpha(kr, a, Cfun).imag) < mp.mpf(10)**-24
                    roots.append(kr)
            for It in INERTIA:
                inertia = mp.mpf(It)
                if not roots:
                    lines.append(' '.join([model, at, It, '0', '-1', 'nan', 'nan', 'nan', '0', 'nan', 'nan', '0']))
                    print('%-6s a=%-5s I=%-5s no root of Im m_a in [0.001, 1]' % (model, at, It))
                    continue
                recs = []
                for i, kr in enumerate(roots):
                    rm = m_alpha(kr, a, Cfun).real
                    X = 1 + rm / inertia
                    if X > 0:
                        Om = 1 / mp.sqrt(X)
                        recs.append([i, kr, rm, X, 1, Om, Om / kr])
                    else:
                        recs.append([i, kr, rm, X, 0, None, None])
                valid = [r for r in recs if r[4]]
                best = min(valid, key=lambda r: r[6])[0] if valid else -1
                for i, kr, rm, X, ok, Om, V in recs:
                    lines.append(' '.join([model, at, It, str(len(roots)), str(i), fmt(kr), fmt(rm), fmt(X), str(ok),
                                           fmt(Om) if ok else 'nan', fmt(V) if ok else 'nan',
                                           '1' if i == best else '0']))
                    print('%-6s a=%-5s I=%-5s root %d k_F=%s Re m_a=%s X=%s %s'
                          % (model, at, It, i, mp.nstr(kr, 12), mp.nstr(rm, 12), mp.nstr(X, 12),
                             ('Omega_F=%s V_F=%s' % (mp.nstr(Om, 12), mp.nstr(V, 12))) if ok else 'X <= 0: no flutter'))

    hdr = theo.header_common(SCRIPT) + [
        '# Single degree of freedom (pitch only) flutter:',
        '#   mu r2 (1 - (w_alpha/w)^2) + m_a(k) = 0, inertia = mu r2 = I_P/(pi rho b^4),',
        '#   m_a = 1/8 + a^2 - i(1/2 - a)/k + 2(1/2 + a)C/k^2 + 2i(1/4 - a^2)C/k.',
        '#   Im m_a(k_F) = 0 -> k_F;  X = (w_alpha/w_F)^2 = 1 + Re m_a(k_F)/inertia;',
        '#   if X > 0: Omega_F = 1/sqrt(X), V_F = Omega_F/k_F (= U/(b w_alpha)); else no flutter at that root.',
        '# Roots: all sign changes of k^2 Im m_a(k) on %d log-spaced k in [0.001, 1], refined by findroot' % NGRID,
        '#   (|Im m_a(k_F)| < 1e-24).  For these a every C model has at most one root in range; a = -0.55',
        '#   (both C) and a = -0.6 (approx C) have none in [0.001, 1] (written as one row with n_roots = 0).',
        '# Columns:',
        '#   1 C (exact|approx)  2 a  3 inertia (= mu r2)  4 n_roots (roots of Im m_a in range)  5 root index (-1: none)',
        '#   6 k_F  7 Re m_a(k_F)  8 X = (w_alpha/w_F)^2  9 valid (1 if X > 0)  10 Omega_F = w_F/w_alpha',
        '#   11 V_F = U_F/(b w_alpha)  12 lowest (1 = the valid root with the lowest V_F for this C, a, inertia)',
    ]
    with open(os.path.join(DATA, 'sdof.txt'), 'w') as fh:
        fh.write('\n'.join(hdr) + '\n')
        fh.write('\n'.join(lines) + '\n')
    print('wrote tests/data/sdof.txt')


if __name__ == '__main__':
    main()
