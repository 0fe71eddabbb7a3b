#!/usr/bin/python3
"""References for the p-k engine of 0.8.1: the section's p-k roots with their
derivatives, and flutter points of sections whose p-k sweep does not end at
the K-method's onset on its first arrival.

Written from docs/theory.md (sections 6, 10 and 11) only:

  det[ p^2 M + (1 + i g) K/V^2 - k^2 A(k) ] = 0,  M = mu [[1, x], [x, r2]],
  K = mu diag(sigma^2, r2), A = [[l_h, l_a], [m_h, m_a]] at k, Prandtl-Glauert
  dividing every circulatory (C) term by beta = sqrt(1 - M^2); a quadratic in
  P = p^2, whose two roots p = sqrt(P) are taken with Im p >= 0.

Part 1 ("root" rows): at fixed (V, k) both roots p, and their derivatives
dp/dk (V fixed), dp/dV (k fixed) and d2p/dk2, by mpmath's numerical
differentiation (mp.diff, dps 30) of the root followed by continuity from the
base point (the root nearest the unperturbed one). The derivatives are good
to far more digits than the test asks (1e-9).

Part 2 ("flutter" rows): the K-method's lowest-speed onset of g = g_s with
speed in [v_min, v_max], which theory section 10 says is the p-k flutter
point (at p = ik the p-k determinant is the K-method's with g = g_s): k from
k_max = 1 down to k_min = 0.001 on 3000 log-spaced points, both roots X of
the flutter determinant followed by continuity, every sign change of
g - g_s (g = Im X / Re X, V = 1/(k sqrt(Re X)), Re X > 0) refined by
findroot; an onset is g rising through g_s as k falls. The static
divergence speed V_D (the k -> 0 limit, theory section 11) is given too; in
these sections it lies above the flutter speed or outside the range, so the
p-k method's answer is the flutter onset.

Output: tests/data/pk_engine.txt.  Run: /usr/bin/python3 tests/ref/pk_engine_ref.py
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
SCRIPT = 'tests/ref/pk_engine_ref.py'
I = mp.mpc(0, 1)


def section(a, e, mu, r2, sg):
    a, e, mu, r2, sg = (mp.mpf(v) for v in (a, e, mu, r2, sg))
    return dict(a=a, x=e - a, mu=mu, r2=r2, s2=sg * sg)


def coeffs(par, k, model, mach):
    """l_h, l_a, m_h, m_a at k with C over beta (Prandtl-Glauert)."""
    beta = mp.sqrt(1 - mp.mpf(mach) ** 2)
    C = theo.C_MODELS[model](k) / beta
    return theo.coeffs(k, par['a'], C)


def pk_roots(par, V, k, g, model, mach):
    """Both roots p (Im p >= 0) of det[P M + (1 + i g) K/V^2 - k^2 A(k)] = 0."""
    lh, la, mh, ma = coeffs(par, k, model, mach)
    mu, x, r2, s2 = par['mu'], par['x'], par['r2'], par['s2']
    k2, G = k * k, 1 + I * g
    # E = P M + Kc, Kc = (1 + i g) K/V^2 - k^2 A
    K11, K12, K21, K22 = G * mu * s2 / V**2 - k2 * lh, -k2 * la, -k2 * mh, G * mu * r2 / V**2 - k2 * ma
    M11, M12, M21, M22 = mu, mu * x, mu * x, mu * r2
    c2 = M11 * M22 - M12 * M21
    c1 = M11 * K22 + K11 * M22 - M12 * K21 - K12 * M21
    c0 = K11 * K22 - K12 * K21
    d = mp.sqrt(c1 * c1 - 4 * c2 * c0)
    out = []
    for P in ((-c1 + d) / (2 * c2), (-c1 - d) / (2 * c2)):
        p = mp.sqrt(P)
        if mp.im(p) < 0:
            p = -p
        out.append(p)
    return out


def follow(par, V, k, g, model, mach, p0):
    """The root nearest p0 at (V, k)."""
    r = pk_roots(par, V, k, g, model, mach)
    return min(r, key=lambda p: abs(p - p0))


def flutter_X(par, k, g, model, mach):
    """Both roots Z = (1 + i g) / (k V)^2 of det[Z K - (M + A(k))] = 0 at k: the p-k
    determinant at p = ik divided by -k^2 (theory sections 6 and 10)."""
    lh, la, mh, ma = coeffs(par, k, model, mach)
    mu, x, r2, s2 = par['mu'], par['x'], par['r2'], par['s2']
    # det[Z K - (M + A)] = 0 with K = mu diag(s2, r2), M + A entries:
    A11, A12, A21, A22 = mu + lh, mu * x + la, mu * x + mh, mu * r2 + ma
    c2 = mu * s2 * mu * r2
    c1 = -(mu * s2 * A22 + mu * r2 * A11)
    c0 = A11 * A22 - A12 * A21
    d = mp.sqrt(c1 * c1 - 4 * c2 * c0)
    return [(-c1 + d) / (2 * c2), (-c1 - d) / (2 * c2)]


def gV(Z, k):
    """g and V of a root Z = (1 + i g) / (k V)^2 (Re Z > 0)."""
    g = mp.im(Z) / mp.re(Z)
    V = 1 / (k * mp.sqrt(mp.re(Z)))
    return g, V


def lowest_onset(par, gs, model, mach, vmin, vmax, kmax=1, npts=3000):
    kmax = mp.mpf(kmax)
    dec = mp.log10(kmax / mp.mpf('0.001'))
    ks = [kmax * mp.mpf(10) ** (-dec * mp.mpf(j) / (npts - 1)) for j in range(npts)]   # k_max .. 0.001
    prev = flutter_X(par, ks[0], gs, model, mach)
    best = None
    for j in range(1, npts):
        cur = flutter_X(par, ks[j], gs, model, mach)
        # continuity: pair each previous root with the nearer new one
        if abs(cur[0] - prev[0]) + abs(cur[1] - prev[1]) > abs(cur[1] - prev[0]) + abs(cur[0] - prev[1]):
            cur = [cur[1], cur[0]]
        for b in range(2):
            Z0, Z1 = prev[b], cur[b]
            if mp.re(Z0) <= 0 or mp.re(Z1) <= 0:
                continue
            f0 = mp.im(Z0) / mp.re(Z0) - gs
            f1 = mp.im(Z1) / mp.re(Z1) - gs
            if (f0 < 0) == (f1 < 0):
                continue

            def fk(k, b=b, Zr=Z1):
                Zs = flutter_X(par, k, gs, model, mach)
                Z = min(Zs, key=lambda z: abs(z - Zr))
                return mp.im(Z) / mp.re(Z) - gs
            kr = mp.findroot(fk, (ks[j - 1], ks[j]), solver='anderson')
            Zs = flutter_X(par, kr, gs, model, mach)
            Z = min(Zs, key=lambda z: abs(z - Z1))
            g, V = gV(Z, kr)
            onset = f1 > f0   # g rises as k falls
            if onset and vmin <= V <= vmax and (best is None or V < best[0]):
                best = (V, kr, V * kr)
        prev = cur
    return best


def divergence(par, model, mach):
    """V_D: det[K/V^2 - lim k^2 A] = 0; with Theodorsen's limits l_a k^2 -> -2 C(0),
    m_a k^2 -> (1 + 2a) C(0), C(0) = 1/beta, the others -> 0."""
    beta = mp.sqrt(1 - mp.mpf(mach) ** 2)
    mu, r2, s2, a = par['mu'], par['r2'], par['s2'], par['a']
    B3 = (1 + 2 * a) / beta
    # (mu s2 w)(mu r2 w - B3) - 0 = 0  ->  w = B3 / (mu r2) (the plunge factor has no aero)
    if B3 <= 0:
        return None
    return 1 / mp.sqrt(B3 / (mu * r2))


ROOT_CASES = [
    # section, V, k, g, model, mach
    (('-0.2', '-0.1', '20', '0.24', '0.4'), '1.7', '0.35', '0', 'exact', '0'),
    (('-0.2', '-0.1', '20', '0.24', '0.4'), '1.7', '0.35', '0.03', 'exact', '0.5'),
    (('-0.2', '-0.1', '20', '0.24', '0.4'), '1.7', '0.35', '0.03', 'approx', '0.5'),
    (('-0.2', '-0.1', '20', '0.24', '0.4'), '0.05', '12', '0', 'exact', '0'),
    (('-0.2', '-0.1', '20', '0.24', '0.4'), '2.5', '0.05', '0', 'exact', '0'),
    (('0.055', '0.529', '28.9', '0.4846', '0.3479'), '2.6', '0.28', '0.0042', 'exact', '0'),
    (('-0.32', '0.148', '47.1', '0.578', '0.695'), '0.9', '1.3', '0', 'approx', '0.44'),
]

# (name, section, g_s, model, mach (Prandtl-Glauert when > 0), v_max, v_points[, k_max, k_points])
FLUTTER_CASES = [
    ('s3554', ('0.055028402805328391', '0.52892142534255981', '28.889652967453003', '0.4846006464234256',
               '0.34785180091857909'), '0.0042134839296340942', 'exact', '0', '10', '200'),
    ('s8550', ('0.15281506776809695', '0.57388963699340823', '21.671751022338867', '0.38452537239997825',
               '0.33391790390014647'), '0.023259204626083375', 'exact', '0', '10', '200'),
    ('s16593', ('-0.049166297912597634', '0.30762734413146975', '33.061280727386475', '0.23639007618727417',
                '0.81792063713073726'), '0', 'exact', '0', '10', '200'),
    ('s1122', ('0.1953646779060364', '0.47075942754745481', '32.138851165771484', '0.29681564058947119',
               '0.27562643289566036'), '0', 'exact', '0', '4.0998573303222656', '20'),
    ('s699', ('0.10541852712631228', '0.3614978671073914', '53.278407335281372', '0.32070062509976427',
              '0.24498445987701414'), '0', 'exact', '0.28121442198753355', '20.996453285217285', '20'),
    # the K-method's own (pruned) solve does not converge here, its crossing list does
    ('s7941', ('-0.6320158004760742', '-0.49822831153869623', '109.96170234680176', '0.44660308694714562',
               '1.9919432878494263'), '0', 'exact', '0', '29.863531947135925', '180', '5.7056186199188232', '70'),
]

# Sections whose first instability is static divergence, reached after a mode
# has become aperiodic (k -> 0): (name, section, model)
DIVERGENCE_CASES = [
    ('d28730', ('0.082070565223693825', '0.24645612239837644', '43.542366147041321', '0.44328787973343653',
                '1.6120822906494141'), 'approx'),
]


def main():
    rows = []
    for sec, Vs, ks, gstr, model, mach in ROOT_CASES:
        par = section(*sec)
        V, k, g = mp.mpf(Vs), mp.mpf(ks), mp.mpf(gstr)
        for p0 in pk_roots(par, V, k, g, model, mach):
            dk = mp.diff(lambda kk: follow(par, V, kk, g, model, mach, p0), k)
            dV = mp.diff(lambda vv: follow(par, vv, k, g, model, mach, p0), V)
            dkk = mp.diff(lambda kk: follow(par, V, kk, g, model, mach, p0), k, 2)
            rows.append('root %s %s %s %s %s %s %s %s %s %s  %s %s  %s %s  %s %s  %s %s' % (
                model, mach, sec[0], sec[1], sec[2], sec[3], sec[4], Vs, ks, gstr, fmt(mp.re(p0)), fmt(mp.im(p0)),
                fmt(mp.re(dk)), fmt(mp.im(dk)), fmt(mp.re(dV)), fmt(mp.im(dV)), fmt(mp.re(dkk)), fmt(mp.im(dkk))))
    flut = []
    for case in FLUTTER_CASES:
        name, sec, gs, model, mach, vmax, vpts = case[:7]
        kmax, kpts = case[7:] if len(case) > 7 else ('1', '200')
        par = section(*sec)
        gs = mp.mpf(gs)
        best = lowest_onset(par, gs, model, mach, mp.mpf('0.05'), mp.mpf(vmax), kmax)
        assert best is not None, name
        VD = divergence(par, model, mach)
        assert VD is None or VD > best[0] or VD > mp.mpf(vmax), name
        flut.append('flutter %s %s %s %s %s %s %s %s %s %s %s %s %s %s  %s %s %s' % (
            name, model, mach, sec[0], sec[1], sec[2], sec[3], sec[4], gs, vmax, vpts, kmax, kpts,
            fmt(VD) if VD is not None else 'none', fmt(best[0]), fmt(best[2]), fmt(best[1])))
    for name, sec, model in DIVERGENCE_CASES:
        par = section(*sec)
        VD = divergence(par, model, 0)
        best = lowest_onset(par, mp.mpf(0), model, 0, mp.mpf('0.05'), mp.mpf(10))
        assert VD is not None and (best is None or best[0] > VD), name
        flut.append('divergence %s %s %s %s %s %s %s  %s' % (name, model, sec[0], sec[1], sec[2], sec[3], sec[4],
                                                           fmt(VD)))
    with open(os.path.join(DATA, 'pk_engine.txt'), 'w') as f:
        f.write('# generated by %s (python3 + mpmath %s, mp.dps = 30)\n' % (SCRIPT, mp.__version__))
        f.write('# equations and notation: docs/theory.md (sections 6, 10, 11)\n')
        f.write('# Theodorsen C(k): exact = H1/(H1 + i H0) (mpmath besselj/bessely); approx = the text\'s\n')
        f.write('#   rational form; Prandtl-Glauert: C over sqrt(1 - M^2) where M (mach) > 0.\n')
        f.write('# root <C> <mach> a e mu r2 sigma V k g  Re p Im p  Re dp/dk Im dp/dk  Re dp/dV Im dp/dV\n')
        f.write('#   Re d2p/dk2 Im d2p/dk2: both roots p (Im p >= 0) of det[p^2 M + (1 + i g) K/V^2 - k^2 A(k)]\n')
        f.write('#   at (V, k), and their derivatives (mp.diff of the root followed by continuity).\n')
        f.write('# flutter <name> <C> <mach> a e mu r2 sigma g_s v_max v_points k_max k_points  V_D  V_F Omega_F\n')
        f.write('#   k_F: the K-method\'s lowest onset of g = g_s with V in [0.05, v_max] (k from k_max to 0.001, 3000 log\n')
        f.write('#   points, branches by continuity, findroot), the p-k flutter point; V_D the divergence\n')
        f.write('#   speed (above V_F or v_max here). Sections whose p-k sweep in 0.8.1 does not confirm\n')
        f.write('#   the K onset on its first arrival and goes on over the crossing list (s7941: the K-method\'s\n')
        f.write('#   own solve fails there, its crossing list does not).\n')
        f.write('# divergence <name> <C> a e mu r2 sigma  V_D: default options; no K onset below V_D in [0.05, 10],\n')
        f.write('#   so the p-k method\'s first instability is divergence at V_D (a mode becomes aperiodic first).\n')
        for r in rows + flut:
            f.write(r + '\n')
    print('wrote tests/data/pk_engine.txt: %d root rows, %d flutter rows' % (len(rows), len(flut)))


if __name__ == '__main__':
    main()
