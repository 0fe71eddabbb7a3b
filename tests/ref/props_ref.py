#!/usr/bin/python3
"""Reference crossings for the branch-following tests of tests/test_props.c.

Written from docs/theory.md ("Flutter determinant and K-method"),
with the K-method pieces of kmethod_ref.py (track, branch_root, crossings: the
quadratic in X = (w_alpha/w)^2 (1 + i g), branches followed by continuity,
every g = g_s sign change refined by findroot on Im X - g_s Re X).

Three families of hard cases for a solver that follows branches on a grid:

  hump   A hump mode (g of one branch rises, peaks and falls back as k falls)
         with the available damping g_s just below the peak, so that the onset
         and the offset are close together.  The peak (k_p, g_p) is located by
         golden-section search on the branch; g_s is then g(k_p e^(d/2))
         rounded to 12 significant digits, which puts the two crossings about
         d apart in ln k.  d is chosen in units of the library's grid step
         h = ln(k_max/k_min)/k_points: 4 h, 2.5 h and 1.5 h of the default
         grid (k_points = 200), and 1.5 h of a 2000-point grid (crossings
         0.5 % apart in k).  humphi_* is a hump of a branch far past flutter
         (g_p = 1.30 near k = 0.049) whose peak lies between the library's
         coarse sweep points.  With d > h at least one grid point lies between
         the two crossings, so the full grid brackets both.  One row puts g_s
         a relative 1e-6 above the peak: no crossing at all.
  coal   Nearly coalescing frequencies: sigma close to 1, the centre of mass
         0 to 0.005 semichords behind the elastic axis, mu = 400.  The two
         roots X come within 0.9 to 2.2 % of each other (relative to |X|)
         near the flutter point, and which branch flutters changes between
         neighbouring cases.  x = 0 (no mass coupling) still flutters here:
         the aerodynamic coupling remains.
  (The K-method grid is 6000 log-spaced points from k_max to k_min; the
   continuity assignment is asserted unambiguous (kmethod_ref.track's worst
   ratio < 0.2) and every crossing is refined to |residual| < 1e-25.)

Output: tests/data/props.txt.  Run: /usr/bin/python3 tests/ref/props_ref.py  (~30 s)
"""
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpmath as mp  # noqa: E402
import theo  # noqa: E402
from theo import fmt  # noqa: E402
from kmethod_ref import track, branch_root, crossings  # noqa: E402

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, '..', 'data')
SCRIPT = 'tests/ref/props_ref.py'
NGRID = 6000

# (name, a, e, mu, r2, sigma, k_min, k_max, k_points, kind, param, note)
#   kind 'hump':  param = (branch, d in grid steps h of k_points); g_s below the peak
#   kind 'above': param = branch; g_s = g_peak (1 + 1e-6)
#   kind 'gs':    param = g_s (text)
H10 = ('0.2', '0.4', '10', '0.15', '1.1')     # kmethod.txt's hump_mu10
H5 = ('0.1', '0.3', '5', '0.3', '1.15')       # kmethod.txt's hump_mu5
HHI = ('-0.452', '-0.231', '28', '0.345', '0.732')   # branch 1 far past flutter: g peaks at 1.3
CASES = [
    ('hump10_d4', *H10, '0.001', '1', 200, 'hump', (1, 4.0), 'crossings 4 grid steps apart'),
    ('hump10_d1.5', *H10, '0.001', '1', 200, 'hump', (1, 1.5), 'crossings 1.5 grid steps apart'),
    ('hump10_fine', *H10, '0.001', '1', 2000, 'hump', (1, 1.5), '2000-point grid, crossings 0.5 % apart in k'),
    ('hump10_above', *H10, '0.001', '1', 200, 'above', 1, 'g_s 1e-6 above the peak: none'),
    ('hump5_d2.5', *H5, '0.001', '1', 200, 'hump', (1, 2.5), 'crossings 2.5 grid steps apart'),
    ('humphi_d4', *HHI, '0.001', '1', 200, 'hump', (1, 4.0), 'a hump with g_p = 1.3 near k = 0.049, 4 steps'),
    ('humphi_d2.5', *HHI, '0.001', '1', 200, 'hump', (1, 2.5), 'the same, 2.5 grid steps apart'),
    ('coal_s098_x005', '-0.4', '-0.395', '400', '0.25', '0.98', '0.001', '1', 200, 'gs', '0',
     'roots 1.1 % apart at k = 0.46; branch 1 flutters'),
    ('coal_s097_x005', '-0.4', '-0.395', '400', '0.25', '0.97', '0.001', '1', 200, 'gs', '0',
     'roots 1.6 % apart at k = 0.35; branch 0 flutters'),
    ('coal_s099_x002', '-0.4', '-0.398', '400', '0.25', '0.99', '0.001', '1', 200, 'gs', '0',
     'roots 0.9 % apart at k = 0.67'),
    ('coal_s098_x0', '-0.4', '-0.4', '400', '0.25', '0.98', '0.001', '1', 200, 'gs', '0',
     'x = 0: flutter through the aerodynamic coupling alone'),
    ('coal_s1_x005', '-0.4', '-0.395', '400', '0.25', '1', '0.001', '2', 200, 'gs', '0',
     'sigma = 1, k_max = 2 (the onset is near k = 1.05)'),
]


def kgrid(kmin, kmax):
    ks = [kmax * (kmin / kmax) ** (mp.mpf(j) / (NGRID - 1)) for j in range(NGRID)]
    ks[0] = kmax
    ks[-1] = kmin
    return ks


def g_on_branch(k, par, Xguess):
    X, ratio = branch_root(k, theo.C_exact, par, Xguess)
    assert ratio < 0.2
    return X.imag / X.real, X


def hump_peak(ks, tX, par, b):
    """(k_p, g_p): the maximum of g on branch b, golden section in ln k."""
    gs = [X[b].imag / X[b].real if X[b].real > 0 else -mp.inf for X in tX]
    i = max(range(1, len(ks) - 1), key=lambda j: gs[j])
    Xg = tX[i][b]
    lo, hi = mp.log(ks[i + 1]), mp.log(ks[i - 1])
    r = (mp.sqrt(5) - 1) / 2
    c, d = hi - r * (hi - lo), lo + r * (hi - lo)
    fc, fd = g_on_branch(mp.exp(c), par, Xg)[0], g_on_branch(mp.exp(d), par, Xg)[0]
    while hi - lo > mp.mpf(10)**-13:
        if fc > fd:
            hi, d, fd = d, c, fc
            c = hi - r * (hi - lo)
            fc = g_on_branch(mp.exp(c), par, Xg)[0]
        else:
            lo, c, fc = c, d, fd
            d = lo + r * (hi - lo)
            fd = g_on_branch(mp.exp(d), par, Xg)[0]
    kp = mp.exp((lo + hi) / 2)
    gp = g_on_branch(kp, par, Xg)[0]
    return kp, gp, Xg


def round_sig(x, n):
    return mp.mpf(mp.nstr(x, n, strip_zeros=False))


def main():
    rows = []
    notes = []
    grids = {}
    for name, a, e, mu, r2, s, kmin_t, kmax_t, kpts, kind, param, note in CASES:
        par = tuple(mp.mpf(v) for v in (a, e, mu, r2, s))
        assert par[3] > (par[1] - par[0])**2
        kmin, kmax = mp.mpf(kmin_t), mp.mpf(kmax_t)
        if (kmin_t, kmax_t) not in grids:
            ks = kgrid(kmin, kmax)
            grids[(kmin_t, kmax_t)] = (ks, [theo.C_exact(k) for k in ks])
        ks, Cs = grids[(kmin_t, kmax_t)]
        tX, worst = track(ks, Cs, par)
        assert worst < 0.2, (name, worst)
        sep = min(abs(X[0] - X[1]) / max(abs(X[0]), abs(X[1])) for X in tX)
        jsep = min(range(len(ks)), key=lambda j: abs(tX[j][0] - tX[j][1]) / max(abs(tX[j][0]), abs(tX[j][1])))
        h = mp.log(kmax / kmin) / kpts
        extra = ''
        if kind in ('hump', 'above'):
            b = param[0] if kind == 'hump' else param
            kp, gp, Xg = hump_peak(ks, tX, par, b)
            if kind == 'hump':
                d = param[1] * h
                gs = round_sig(g_on_branch(kp * mp.exp(d / 2), par, Xg)[0], 12)
            else:
                gs = round_sig(gp * (1 + mp.mpf('1e-6')), 12)
                assert gs > gp
            gs_txt = mp.nstr(gs, 12, strip_zeros=False)
            extra = 'peak of branch %d: k_p = %s, g_p = %s' % (b, mp.nstr(kp, 15), mp.nstr(gp, 15))
        else:
            gs_txt = param
            gs = mp.mpf(gs_txt)
        # the search must not start unstable (the library would say EUNSTABLE)
        for X in tX[0]:
            assert X.real > 0 and X.imag / X.real < gs, (name, 'unstable at k_max')
        cr = crossings(ks, tX, theo.C_exact, par, gs)
        if kind == 'hump':
            assert len(cr) == 2 and {c['type'] for c in cr} == {'onset', 'offset'}, (name, cr)
            assert all(c['branch'] == param[0] for c in cr)
            dsep = abs(mp.log(cr[0]['k'] / cr[1]['k']))
            assert dsep > h, (name, 'crossings closer than a grid step')
            extra += '; crossings %s grid steps apart in ln k' % mp.nstr(dsep / h, 4)
        if kind == 'above':
            assert not [c for c in cr if c['branch'] == param], (name, cr)
        base = [name, a, e, mu, r2, s, kmin_t, kmax_t, str(kpts), gs_txt]
        if not cr:
            rows.append(base + ['-1', 'none', 'nan', 'nan', 'nan'])
        for c in cr:
            rows.append(base + [str(c['branch']), c['type'], fmt(c['V']), fmt(c['Om']), fmt(c['k'])])
            print('%-16s g_s=%-14s branch %d %-6s V=%s Omega=%s k=%s'
                  % (name, gs_txt, c['branch'], c['type'], mp.nstr(c['V'], 14), mp.nstr(c['Om'], 14),
                     mp.nstr(c['k'], 14)))
        if not cr:
            print('%-16s g_s=%-14s none' % (name, gs_txt))
        notes.append('#   %-15s %s; roots closest (%s of |X|) at k = %s; continuity worst ratio %s%s'
                     % (name, note, mp.nstr(sep, 3), mp.nstr(ks[jsep], 4), mp.nstr(worst, 2),
                        ('; ' + extra) if extra else ''))

    hdr = theo.header_common(SCRIPT) + [
        '# Branch-following cases of the K-method (exact C only): hump modes with g_s just below the',
        '# peak (two close crossings), g_s just above it (none), and nearly coalescing frequencies.',
        '# Quadratic in X = (w_alpha/w)^2 (1 + i g):',
        '#   mu^2 s^2 r2 X^2 - [mu s^2 (mu r2 + m_a) + mu r2 (mu + l_h)] X + (mu + l_h)(mu r2 + m_a) - (mu x + l_a)(mu x + m_h) = 0',
        '#   x = e - a; for Re X > 0: Omega = 1/sqrt(Re X), g = Im X/Re X, V = Omega/k.',
        '# Sweep: k from k_max down to k_min, %d log-spaced points; roots followed by continuity' % NGRID,
        '#   (kmethod_ref.track); branch 0 = lower Omega at k_max, branch 1 = higher.',
        '# Crossings: every sign change of g - g_s on a branch, refined with mpmath findroot; |residual| < 1e-25.',
        '#   onset = g - g_s goes from < 0 to > 0 as k decreases; offset = the reverse. Sorted by V.',
        '# Hump g_s: g on the branch at k_p exp(d/2), rounded to 12 digits (d = the wanted separation in',
        '#   ln k, in grid steps h = ln(k_max/k_min)/k_points of the library grid named in column 9).',
        '# Cases:',
    ] + notes + [
        '# Columns:',
        '#   1 case  2 a  3 e  4 mu  5 r2  6 sigma  7 k_min  8 k_max  9 k_points (library grid the case is',
        '#   aimed at)  10 g_s  11 branch (0|1|-1)  12 type (onset|offset|none)  13 V  14 Omega  15 k',
    ]
    with open(os.path.join(DATA, 'props.txt'), 'w') as fh:
        fh.write('\n'.join(hdr) + '\n')
        for r in rows:
            fh.write(' '.join(r) + '\n')
    print('wrote tests/data/props.txt (%d rows)' % len(rows))


if __name__ == '__main__':
    main()
