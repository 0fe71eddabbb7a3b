#!/usr/bin/python3
"""K-method (V-g) reference for the 2-DOF typical section.

Written from docs/theory.md ("Flutter determinant and K-method"):

  mu^2 sigma^2 r2 X^2 - [mu sigma^2 (mu r2 + m_a) + mu r2 (mu + l_h)] X
      + (mu + l_h)(mu r2 + m_a) - (mu x + l_a)(mu x + m_h) = 0,
  X = (w_alpha/w)^2 (1 + i g),  x = e - a.
  For Re X > 0:  Omega = 1/sqrt(Re X), g = Im X / Re X, V = Omega / k.

Sweep k from 1 down to 0.001 (4000 log-spaced points plus the V-g table points),
follow the two roots by continuity (pair assignment minimising the summed |dX|),
branch 0 = lower Omega at k = 1, branch 1 = higher.  Every sign change of
g - g_s on a branch (both ends with Re X > 0) is refined with mpmath.findroot
(anderson on the bracket) on f(k) = Im X - g_s Re X  (same sign as g - g_s when
Re X > 0, and smooth, so no pole at Re X = 0).

Outputs tests/data/kmethod.txt and tests/data/kmethod_roots.txt.
Run:  /usr/bin/python3 tests/ref/kmethod_ref.py      (from the repo root or anywhere)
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
SCRIPT = 'tests/ref/kmethod_ref.py'

NGRID = 4000
K_MAX = mp.mpf(1)
K_MIN = mp.mpf('0.001')
TABLE_K = [mp.mpf(1), mp.mpf('0.5'), mp.mpf('0.3'), mp.mpf('0.1'), mp.mpf('0.01')]
GS_LIST = ['0', '0.002', '0.03']

# case id: (a, e, mu, r2, sigma, note)
CASES = [
    ('exercise', '-0.2', '-0.1', '20', '0.24', '0.4', "the text's exercise"),
    ('qchord_heavy', '-0.5', '-0.3', '50', '0.25', '0.2', 'quarter-chord pivot, heavy, low sigma'),
    ('aft_ea_mu100', '0.2', '0.25', '100', '0.1', '0.6', 'pivot aft, x = 0.05, mu = 100'),
    ('midchord_x25', '0', '0.25', '10', '0.3', '0.5', 'mid-chord pivot, x = 0.25, mu = 10'),
    ('sigma12', '-0.1', '0.05', '30', '0.2', '1.2', 'sigma = 1.2 (plunge above pitch)'),
    ('x40_mu40', '0.1', '0.5', '40', '0.25', '0.4', 'x = 0.4, mu = 40'),
    ('hump_mu10', '0.2', '0.4', '10', '0.15', '1.1', 'hump mode: onset then offset (g_s = 0, 0.002)'),
    ('hump_mu5', '0.1', '0.3', '5', '0.3', '1.15', 'hump mode: onset then offset (g_s = 0, 0.002)'),
    ('light_rexneg', '-0.5', '-0.1', '5', '0.3', '0.5',
     'mu = 5, x = 0.4; branch 0 has Re X <= 0 for k below ~0.053 (no Omega there)'),
    ('noflutter_cg_fwd', '-0.3', '-0.4', '10', '0.25', '0.6', 'x = -0.1 (c.g. ahead of e.a.): g < 0 on both branches'),
]


def kgrid():
    ks = [K_MAX * (K_MIN / K_MAX) ** (mp.mpf(j) / (NGRID - 1)) for j in range(NGRID)]
    ks[0] = K_MAX
    ks[-1] = K_MIN
    for kt in TABLE_K:
        if min(abs(kk - kt) for kk in ks) < mp.mpf('1e-20'):
            # replace the nearby grid point by the exact table value
            j = min(range(len(ks)), key=lambda i: abs(ks[i] - kt))
            ks[j] = kt
        else:
            ks.append(kt)
    ks.sort(reverse=True)
    return ks


def roots_X(k, Ck, a, e, mu, r2, s):
    """Both roots X of the K-method quadratic at k (C(k) = Ck)."""
    x = e - a
    lh, la, mh, ma = theo.coeffs(k, a, Ck)
    A = mu**2 * s**2 * r2
    B = -(mu * s**2 * (mu * r2 + ma) + mu * r2 * (mu + lh))
    Cc = (mu + lh) * (mu * r2 + ma) - (mu * x + la) * (mu * x + mh)
    d = mp.sqrt(B * B - 4 * A * Cc)
    # numerically stable pair
    q = -(B + d) / 2 if abs(B + d) >= abs(B - d) else -(B - d) / 2
    return q / A, Cc / q


def track(ks, Cs, par):
    """Return list of [X_branch0, X_branch1] along ks (by continuity)."""
    out = []
    prev = None
    worst = 0
    for k, Ck in zip(ks, Cs):
        r1, r2_ = roots_X(k, Ck, *par)
        if prev is None:
            cur = [r1, r2_]
        else:
            d_same = abs(r1 - prev[0]) + abs(r2_ - prev[1])
            d_swap = abs(r2_ - prev[0]) + abs(r1 - prev[1])
            cur = [r1, r2_] if d_same <= d_swap else [r2_, r1]
            worst = max(worst, min(d_same, d_swap) / max(d_same, d_swap))
        out.append(cur)
        prev = cur
    # branch 0 = lower Omega at k = k_max  <=>  larger Re X there
    if out[0][0].real < out[0][1].real:
        out = [[p[1], p[0]] for p in out]
    return out, worst


def branch_root(k, Cfun, par, Xguess):
    r1, r2_ = roots_X(k, Cfun(k), *par)
    d1, d2 = abs(r1 - Xguess), abs(r2_ - Xguess)
    if d1 <= d2:
        return r1, d1 / d2
    return r2_, d2 / d1


def crossings(ks, track_X, Cfun, par, gs):
    res = []
    for b in range(2):
        for j in range(len(ks) - 1):
            Xa, Xb = track_X[j][b], track_X[j + 1][b]
            if not (Xa.real > 0 and Xb.real > 0):
                continue
            fa = Xa.imag - gs * Xa.real
            fb = Xb.imag - gs * Xb.real
            if fa == 0 or fa * fb >= 0:
                if fa == 0:
                    raise RuntimeError('grid point exactly on a crossing')
                continue
            ka, kb = ks[j], ks[j + 1]
            ratios = []

            def f(k):
                t = (k - ka) / (kb - ka)
                X, r = branch_root(k, Cfun, par, Xa + t * (Xb - Xa))
                ratios.append(r)
                return X.imag - gs * X.real

            kr = mp.findroot(f, (ka, kb), solver='anderson')
            kr = mp.re(kr)
            assert kb <= kr <= ka, 'root left its bracket'
            t = (kr - ka) / (kb - ka)
            X, r = branch_root(kr, Cfun, par, Xa + t * (Xb - Xa))
            assert max(ratios + [r]) < 0.2, 'branch identification ambiguous'
            assert X.real > 0
            resid = abs(X.imag - gs * X.real)
            assert resid < mp.mpf(10)**-25, resid
            Om = 1 / mp.sqrt(X.real)
            typ = 'onset' if fa < 0 else 'offset'  # k decreasing: f from - to + is onset
            res.append(dict(branch=b, type=typ, V=Om / kr, Om=Om, k=kr, g=X.imag / X.real))
    res.sort(key=lambda d: d['V'])
    return res


def main():
    ks = kgrid()
    Cgrid = {name: [f(k) for k in ks] for name, f in theo.C_MODELS.items()}
    rows = []
    checks = []
    roots_rows = []
    for cid, a, e, mu, r2, s, note in CASES:
        par = tuple(mp.mpf(v) for v in (a, e, mu, r2, s))
        assert par[3] > (par[1] - par[0])**2
        for model in ('exact', 'approx'):
            tX, worst = track(ks, Cgrid[model], par)
            assert worst < 0.2, (cid, model, worst)
            for gs_txt in GS_LIST:
                gs = mp.mpf(gs_txt)
                cr = crossings(ks, tX, theo.C_MODELS[model], par, gs)
                if not cr:
                    rows.append([cid, a, e, mu, r2, s, model, gs_txt, '-1', 'none', 'nan', 'nan', 'nan'])
                for c in cr:
                    rows.append([cid, a, e, mu, r2, s, model, gs_txt, str(c['branch']), c['type'],
                                 fmt(c['V']), fmt(c['Om']), fmt(c['k'])])
                    print('%-18s %-6s gs=%-5s branch %d %-6s V=%s Omega=%s k=%s'
                          % (cid, model, mp.nstr(gs, 3), c['branch'], c['type'],
                             mp.nstr(c['V'], 12), mp.nstr(c['Om'], 12), mp.nstr(c['k'], 12)))
                if cid == 'exercise' and gs == 0:
                    checks.append((model, cr))
            if cid == 'exercise' and model == 'exact':
                for kt in TABLE_K:
                    j = ks.index(kt)
                    X0, X1 = tX[j]
                    row = [mp.nstr(kt, 6)]
                    for X in (X0, X1):
                        row += [fmt(X.real), fmt(X.imag)]
                    for X in (X0, X1):
                        Om = 1 / mp.sqrt(X.real)
                        row += [fmt(Om), fmt(X.imag / X.real), fmt(Om / kt)]
                    roots_rows.append(row)

    # ---- the exercise answers must be reproduced ----
    known = {'approx': ('2.170212', '0.644332', '0.296898'),
             'exact': ('2.183915', '0.648984', '0.297165')}
    for model, cr in checks:
        assert len(cr) == 1 and cr[0]['type'] == 'onset', cr
        V, Om, k = (mp.mpf(v) for v in known[model])
        c = cr[0]
        assert abs(c['V'] - V) < 6e-7 and abs(c['Om'] - Om) < 6e-7 and abs(c['k'] - k) < 6e-7, (model, c)
        print('CHECK exercise %-6s: V=%s Omega=%s k=%s  reproduces %s/%s/%s  OK'
              % (model, mp.nstr(c['V'], 10), mp.nstr(c['Om'], 10), mp.nstr(c['k'], 10), *known[model]))

    hdr = theo.header_common(SCRIPT) + [
        '# K-method (V-g) flutter and g = g_s crossings of the 2-DOF typical section.',
        '# Quadratic in X = (w_alpha/w)^2 (1 + i g):',
        '#   mu^2 s^2 r2 X^2 - [mu s^2 (mu r2 + m_a) + mu r2 (mu + l_h)] X + (mu + l_h)(mu r2 + m_a) - (mu x + l_a)(mu x + m_h) = 0',
        '#   x = e - a; for Re X > 0: Omega = 1/sqrt(Re X), g = Im X/Re X, V = Omega/k.',
        '# Sweep: k from 1 down to 0.001, %d log-spaced points (+ 0.5, 0.3 inserted); roots followed by' % NGRID,
        '#   continuity (pair assignment minimising |dX0|+|dX1|); branch 0 = lower Omega at k = 1, branch 1 = higher.',
        '# Crossings: every sign change of g - g_s on a branch between grid points where both have Re X > 0,',
        '#   refined with mpmath findroot (anderson, bracketed) on Im X - g_s Re X; |residual| < 1e-25.',
        '#   onset  = g - g_s goes from < 0 to > 0 as k decreases (speed rises);  offset = the reverse.',
        '#   g_s = 0, 0.002 and 0.03 for every case, both C models.\n'
        '#   Rows are sorted by V within (case, C, g_s). If a (case, C, g_s) has no crossing in k in [0.001, 1]',
        '#   one row is written with branch = -1, type = none and V = Omega = k = nan.',
        '# Exercise check (g_s = 0): approx V = 2.170212, Omega = 0.644332, k = 0.296898;',
        '#   exact V = 2.183915, Omega = 0.648984, k = 0.297165  -- reproduced (asserted by the script).',
        '# Cases:',
    ] + ['#   %-17s a=%-5s e=%-5s mu=%-4s r2=%-5s sigma=%-5s  %s' % c for c in CASES] + [
        '# Columns:',
        '#   1 case  2 a  3 e  4 mu  5 r2  6 sigma  7 C (exact|approx)  8 g_s  9 branch (0|1|-1)',
        '#   10 type (onset|offset|none)  11 V = U/(b w_alpha)  12 Omega = w/w_alpha  13 k = b w/U',
    ]
    with open(os.path.join(DATA, 'kmethod.txt'), 'w') as fh:
        fh.write('\n'.join(hdr) + '\n')
        for r in rows:
            fh.write(' '.join(r) + '\n')

    hdr2 = theo.header_common(SCRIPT) + [
        "# K-method roots X = (w_alpha/w)^2 (1 + i g) for the text's exercise",
        '#   a = -0.2, e = -0.1, mu = 20, r2 = 0.24, sigma = 0.4, exact C(k).',
        '# Branch labels as in kmethod.txt (continuity from k = 1; branch 0 = lower Omega at k = 1).',
        '# Columns:',
        '#   1 k  2 Re X0  3 Im X0  4 Re X1  5 Im X1  (X0 = branch 0, X1 = branch 1)',
        '#   6 Omega0  7 g0  8 V0  9 Omega1  10 g1  11 V1   (Omega = 1/sqrt(Re X), g = Im X/Re X, V = Omega/k)',
    ]
    with open(os.path.join(DATA, 'kmethod_roots.txt'), 'w') as fh:
        fh.write('\n'.join(hdr2) + '\n')
        for r in roots_rows:
            fh.write(' '.join(r) + '\n')
    print('wrote tests/data/kmethod.txt (%d rows), tests/data/kmethod_roots.txt' % len(rows))


if __name__ == '__main__':
    main()
