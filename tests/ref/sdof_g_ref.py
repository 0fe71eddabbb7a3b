#!/usr/bin/python3
"""One-DOF pitch flutter with structural damping: reference.

Written from docs/theory.md ("Single degree of freedom") with the
pitch stiffness K_alpha (1 + i g), as the K-method's available damping:

  inertia (1 - X (1 + i g)) + m_a(k) = 0,   X = (w_alpha/w)^2, inertia = mu r2
  real part:       X = 1 + Re m_a(k)/inertia
  imaginary part:  Im m_a(k) = g inertia X = g (inertia + Re m_a(k))

so k_F are the zeros of Im m_a(k) - g (inertia + Re m_a(k)); each with X > 0
is a flutter point Omega_F = 1/sqrt(X), V_F = Omega_F/k_F, and the answer is
the lowest V_F. Zeros: sign changes of k^2 [Im m_a - g (inertia + Re m_a)] on
4000 log-spaced k in [0.001, 1], refined by mpmath.findroot (anderson,
bracketed). Exact C(k) only (the g = 0 cases, both C, are in sdof_ref.py).

Output: tests/data/sdof_g.txt.  Run: /usr/bin/python3 tests/ref/sdof_g_ref.py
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
SCRIPT = 'tests/ref/sdof_g_ref.py'

CASES = [  # a, inertia, g
    ('-0.7', '1000', '0.002'), ('-0.7', '1000', '-0.002'), ('-0.7', '3000', '0.005'),
    ('-0.8', '1000', '0.01'), ('-0.8', '10000', '0.001'), ('-0.9', '3000', '0.02'),
    ('-1.0', '1000', '0.03'), ('-0.6', '1000', '-0.01'),
]
NGRID = 4000
K_MIN, K_MAX = mp.mpf('0.001'), mp.mpf(1)


def f(k, a, inertia, g):
    m = theo.coeffs(k, a, theo.C_exact(k))[3]
    return k * k * (m.imag - g * (inertia + m.real))


def main():
    ks = [K_MIN * (K_MAX / K_MIN) ** (mp.mpf(j) / (NGRID - 1)) for j in range(NGRID)]
    ks[0], ks[-1] = K_MIN, K_MAX
    Cs = [theo.C_exact(k) for k in ks]
    lines = []
    for at, It, gt in CASES:
        a, inertia, g = mp.mpf(at), mp.mpf(It), mp.mpf(gt)
        fv = []
        for k, C in zip(ks, Cs):
            m = theo.coeffs(k, a, C)[3]
            fv.append(k * k * (m.imag - g * (inertia + m.real)))
        best = None
        for j in range(NGRID - 1):
            if fv[j] * fv[j + 1] < 0:
                kr = mp.re(mp.findroot(lambda k: f(k, a, inertia, g), (ks[j], ks[j + 1]), solver='anderson'))
                assert ks[j] <= kr <= ks[j + 1]
                m = theo.coeffs(kr, a, theo.C_exact(kr))[3]
                X = 1 + m.real / inertia
                if X > 0:
                    Om = 1 / mp.sqrt(X)
                    V = Om / kr
                    if best is None or V < best[2]:
                        best = (kr, Om, V)
        if best is None:
            lines.append(' '.join([at, It, gt, '0', 'nan', 'nan', 'nan']))
            print('a=%s I=%s g=%s: no flutter in [0.001, 1]' % (at, It, gt))
        else:
            kr, Om, V = best
            lines.append(' '.join([at, It, gt, '1', fmt(kr), fmt(Om), fmt(V)]))
            print('a=%s I=%s g=%s: k_F=%s Omega_F=%s V_F=%s' % (at, It, gt, mp.nstr(kr, 12), mp.nstr(Om, 12),
                                                             mp.nstr(V, 12)))
    hdr = theo.header_common(SCRIPT) + [
        '# One-DOF pitch flutter with structural damping g (stiffness K_alpha (1 + i g)):',
        '#   k_F: Im m_a(k) = g (inertia + Re m_a(k)); X = 1 + Re m_a(k_F)/inertia > 0;',
        '#   Omega_F = 1/sqrt(X), V_F = Omega_F/k_F; the lowest V_F over the roots in [0.001, 1].',
        '# Columns: 1 a  2 inertia  3 g  4 found (0: no flutter in range)  5 k_F  6 Omega_F  7 V_F',
    ]
    with open(os.path.join(DATA, 'sdof_g.txt'), 'w') as fh:
        fh.write('\n'.join(hdr) + '\n')
        fh.write('\n'.join(lines) + '\n')
    print('wrote tests/data/sdof_g.txt')


if __name__ == '__main__':
    main()
