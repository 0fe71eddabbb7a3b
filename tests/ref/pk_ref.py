#!/usr/bin/python3
"""p-k method reference, text's exercise section, exact and approximate C(k).

Written from docs/theory.md ("p-k method"):

  det[ p^2 M + K/V^2 - k^2 A(k) ] = 0,   M = mu [[1, x], [x, r2]],  K = mu diag(sigma^2, r2),
  A = [[l_h, l_a], [m_h, m_a]] at k = Im p;  quadratic in P = p^2 with complex coefficients.
  For a mode: p = sqrt(P) with Im p > 0, k <- Im p, iterate to consistency.
  Omega = V Im p,  Gamma = V Re p (Gamma/w_alpha; negative = stable).

Each mode starts from its structural (in vacuo) frequency Omega_i, the roots of
  det(K - Omega^2 M) = 0:  (r2 - x^2) Omega^4 - r2 (1 + sigma^2) Omega^2 + sigma^2 r2 = 0,
with k0 = Omega_i / V; at every iteration the root nearest the previous p of that mode is
kept (first iteration: Im p nearest k0).  The fixed point is iterated until |dk| < 1e-27 and then
polished with a 2-D mpmath.findroot on (Re p, Im p) so that the determinant vanishes with
k = Im p exactly.  Flutter: sign change of Gamma of a mode in a V scan (0.5..3, step 0.02),
refined by findroot (anderson) in V; compared with the K-method g = 0 speed.

Output: tests/data/pk.txt.  Run: /usr/bin/python3 tests/ref/pk_ref.py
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
SCRIPT = 'tests/ref/pk_ref.py'

a, e, mu, r2, sg = (mp.mpf(v) for v in ('-0.2', '-0.1', '20', '0.24', '0.4'))
x = e - a
V_TABLE = ['0.5', '1.0', '1.5', '2.0', '2.18', '2.5']
KMETHOD_VF = {'exact': mp.mpf('2.1839149592743581974'), 'approx': mp.mpf('2.1702124235634904859')}


def structural_freqs():
    A = r2 - x**2
    B = -r2 * (1 + sg**2)
    Cc = sg**2 * r2
    d = mp.sqrt(B * B - 4 * A * Cc)
    w2 = sorted([(-B - d) / (2 * A), (-B + d) / (2 * A)])
    return [mp.sqrt(w) for w in w2]


def det_coeffs(V, k, Cfun):
    """(c0, c1, c2) of det[P M + K/V^2 - k^2 A(k)] as a polynomial in P = p^2."""
    lh, la, mh, ma = theo.coeffs(k, a, Cfun(k))
    k2 = k * k
    E11 = (mu * sg**2 / V**2 - k2 * lh, mu)
    E12 = (-k2 * la, mu * x)
    E21 = (-k2 * mh, mu * x)
    E22 = (mu * r2 / V**2 - k2 * ma, mu * r2)
    c0 = E11[0] * E22[0] - E12[0] * E21[0]
    c1 = E11[0] * E22[1] + E11[1] * E22[0] - E12[0] * E21[1] - E12[1] * E21[0]
    c2 = E11[1] * E22[1] - E12[1] * E21[1]
    return c0, c1, c2


def p_roots(V, k, Cfun):
    c0, c1, c2 = det_coeffs(V, k, Cfun)
    d = mp.sqrt(c1 * c1 - 4 * c2 * c0)
    out = []
    for P in ((-c1 + d) / (2 * c2), (-c1 - d) / (2 * c2)):
        p = mp.sqrt(P)
        if p.imag < 0:
            p = -p
        out.append(p)
    return out


def pk_mode(V, Om_struct, Cfun):
    V = mp.mpf(V)
    k = Om_struct / V
    p_prev = None
    for it in range(2000):
        ps = p_roots(V, k, Cfun)
        if p_prev is None:
            p = min(ps, key=lambda q: abs(q.imag - k))
        else:
            p = min(ps, key=lambda q: abs(q - p_prev))
        knew = p.imag
        assert knew > 0
        if abs(knew - k) < mp.mpf(10)**-27:
            k = knew
            p_prev = p
            break
        k = knew
        p_prev = p
    else:
        raise RuntimeError('p-k iteration did not converge at V=%s' % V)

    def F(g, kap):
        P = mp.mpc(g, kap)**2
        c0, c1, c2 = det_coeffs(V, kap, Cfun)
        d = c0 + c1 * P + c2 * P * P
        return [d.real, d.imag]
    g, kap = mp.findroot(F, (p_prev.real, p_prev.imag))
    p = mp.mpc(mp.re(g), mp.re(kap))
    assert abs(p - p_prev) < mp.mpf(10)**-20
    c0, c1, c2 = det_coeffs(V, p.imag, Cfun)
    P = p * p
    scale = abs(c0) + abs(c1 * P) + abs(c2 * P * P)
    assert abs(c0 + c1 * P + c2 * P * P) < mp.mpf(10)**-26 * scale
    return p, it


def pk_both(V, Cfun):
    Oms = structural_freqs()
    res = [pk_mode(V, Om, Cfun)[0] for Om in Oms]
    assert abs(res[0] - res[1]) > mp.mpf(10)**-6, 'modes converged to the same root'
    return res  # index = structural start (0 = lower structural frequency)


def main():
    Oms = structural_freqs()
    print('structural frequencies Omega_i =', [mp.nstr(w, 15) for w in Oms])
    lines = []
    for model in ('exact', 'approx'):
        Cfun = theo.C_MODELS[model]
        for Vt in V_TABLE:
            V = mp.mpf(Vt)
            ps = pk_both(V, Cfun)
            order = sorted(range(2), key=lambda i: ps[i].imag)
            for rank, i in enumerate(order):
                p = ps[i]
                lines.append(' '.join(['mode', model, Vt, str(rank), str(i),
                                       fmt(V * p.imag), fmt(V * p.real), fmt(p.imag)]))
                print('%-6s V=%-5s mode %d (start %d) Omega=%s Gamma=%s k=%s'
                      % (model, Vt, rank, i, mp.nstr(V * p.imag, 15), mp.nstr(V * p.real, 15), mp.nstr(p.imag, 15)))
        # flutter: scan Gamma of each structural mode
        found = []
        Vs = [mp.mpf('0.5') + mp.mpf('0.02') * j for j in range(126)]
        prevG = None
        for V in Vs:
            ps = pk_both(V, Cfun)
            G = [V * p.real for p in ps]
            if prevG is not None:
                for i in range(2):
                    if prevG[i] < 0 <= G[i] or prevG[i] > 0 >= G[i]:
                        found.append((i, V - mp.mpf('0.02'), V, 'onset' if prevG[i] < 0 else 'offset'))
            prevG = G
        assert found, 'no p-k flutter found'
        for i, V0, V1, typ in found:
            Vf = mp.findroot(lambda V: pk_mode(V, Oms[i], Cfun)[0].real, (V0, V1), solver='anderson')
            p = pk_mode(Vf, Oms[i], Cfun)[0]
            ps = pk_both(Vf, Cfun)
            rank = sorted(range(2), key=lambda j: ps[j].imag).index(i)
            lines.append(' '.join(['flutter', model, str(rank), str(i), typ, fmt(Vf), fmt(Vf * p.imag), fmt(p.imag)]))
            print('%-6s flutter (%s) mode %d (start %d): V=%s Omega=%s k=%s'
                  % (model, typ, rank, i, mp.nstr(Vf, 20), mp.nstr(Vf * p.imag, 20), mp.nstr(p.imag, 20)))
        first = min(found, key=lambda t: t[1])
        Vf = mp.findroot(lambda V: pk_mode(V, Oms[first[0]], Cfun)[0].real, (first[1], first[2]), solver='anderson')
        dv = abs(Vf - KMETHOD_VF[model])
        assert dv < mp.mpf(10)**-18, dv
        print('CHECK %-6s p-k flutter V = %s equals K-method g=0 V = %s (|diff| = %s)  OK'
              % (model, mp.nstr(Vf, 20), mp.nstr(KMETHOD_VF[model], 20), mp.nstr(dv, 3)))

    hdr = theo.header_common(SCRIPT) + [
        "# p-k method for the text's exercise: a = -0.2, e = -0.1 (x = 0.1), mu = 20, r2 = 0.24, sigma = 0.4.",
        '# det[ p^2 M + K/V^2 - k^2 A(k) ] = 0, M = mu [[1, x], [x, r2]], K = mu diag(sigma^2, r2),',
        '#   A = [[l_h, l_a], [m_h, m_a]] evaluated at k = Im p (p = s b/U); quadratic in p^2.',
        '# Per mode: start at k0 = Omega_i/V, Omega_i the in-vacuo frequencies (det(K - Omega^2 M) = 0):',
        '#   Omega_0 = %s, Omega_1 = %s;' % (fmt(Oms[0]), fmt(Oms[1])),
        '#   keep p = sqrt(P) with Im p > 0 nearest the previous p of the mode, k <- Im p, until |dk| < 1e-27,',
        '#   then polished (2-D findroot) so that det = 0 with k = Im p.',
        '# Omega = V Im p (w/w_alpha), Gamma = V Re p (decay rate / w_alpha, negative = stable), k = Im p.',
        '# Flutter: sign change of Gamma in a scan V = 0.5..3 (step 0.02), refined by findroot in V.',
        '#   Check: p-k flutter speed equals the K-method g = 0 speed (tests/data/kmethod.txt) to < 1e-18:',
        '#   exact 2.1839149592743581974, approx 2.1702124235634904859 (asserted by the script).',
        '# Row formats (first word = row kind):',
        '#   mode <C> V rank start Omega Gamma k',
        '#       rank  = 0 for the lower-frequency mode at this V, 1 for the higher (modes sorted by Omega);',
        '#       start = index of the structural frequency the iteration started from (0 lower, 1 higher).',
        '#   flutter <C> rank start type V_F Omega_F k_F   (type onset: Gamma goes - to + as V rises)',
        '#   <C> is exact or approx (Theodorsen function).',
    ]
    with open(os.path.join(DATA, 'pk.txt'), 'w') as fh:
        fh.write('\n'.join(hdr) + '\n')
        fh.write('\n'.join(lines) + '\n')
    print('wrote tests/data/pk.txt')


if __name__ == '__main__':
    main()
