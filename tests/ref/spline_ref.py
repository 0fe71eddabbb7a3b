#!/usr/bin/python3
"""Tabulated Q(k) reference: the text's exercise as a two-mode modal system.

Written from docs/theory.md only. With b = 1, rho = 1, w_alpha = 1 the
section's generalized aerodynamic matrix in coordinates (h, alpha) is

    Q(k) = 2 pi k^2 [[l_h, b l_alpha], [b m_h, b^2 m_alpha]],

finite as k -> 0:  Q(0) = 2 pi [[0, -2 b], [0, b^2 (1 + 2a)]]  (C(0) = 1).
The knot values are computed with mpmath (exact Theodorsen, tests/ref/theo.py, 30
digits) at 12 reduced frequencies from 0 to 1.5 and rounded to doubles; those same
doubles are written to the file, and the interpolants are built from them:

  natural cubic spline per real/imaginary part of each entry:
      scipy.interpolate.CubicSpline(k, y, bc_type='natural')
  piecewise linear:  numpy.interp

evaluated at off-knot k (and at the knots). The exact Q (mpmath) at the same k is
written as well, for the interpolation error.

Then the K-method (V-g) flutter point of the modal system with each interpolated
Q(k):  [M + rho b^2/(2 k^2) Q(k)] eta = lambda K eta,  lambda = (1 + i g)/w^2,
M = [[m, S_a], [S_a, I_p]], K = diag(m sigma^2, I_p), m = mu pi rho b^2,
I_p = m r2 b^2, S_a = m b x. Both eigenvalues are the roots of the 2 x 2 quadratic
(numpy float64 on the interpolated Q; mpmath for the exact Q); g = Im lambda / Re lambda
of the branch that goes from g < 0 to g > 0 as k falls, the crossing refined with
scipy.optimize.brentq (xtol 1e-15); w = 1/sqrt(Re lambda), U = b w / k.

Output: tests/data/spline.txt.   Run: /usr/bin/python3 tests/ref/spline_ref.py
"""
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpmath as mp  # noqa: E402
import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy.interpolate import CubicSpline  # noqa: E402
from scipy.optimize import brentq  # noqa: E402
import theo  # noqa: E402

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'data', 'spline.txt')
SCRIPT = 'tests/ref/spline_ref.py'

A_, E_, MU, R2, SG = (mp.mpf(v) for v in ('-0.2', '-0.1', '20', '0.24', '0.4'))
B = mp.mpf(1)
RHO = mp.mpf(1)
KNOTS = ['0', '0.05', '0.1', '0.15', '0.2', '0.3', '0.4', '0.5', '0.7', '0.9', '1.2', '1.5']
EVAL = ['0.001', '0.01', '0.025', '0.07', '0.123', '0.18', '0.25', '0.29716520510546105161', '0.35',
        '0.45', '0.6', '0.8', '1.0', '1.1', '1.37', '1.49', '1.5'] + KNOTS[1:-1]
VF_EXACT = mp.mpf('2.1839149592743581974')   # tests/data/kmethod.txt, exercise exact g_s = 0


def Q_exact(k):
    """2 pi k^2 [[l_h, b l_a], [b m_h, b^2 m_a]] (row-major list of 4 mpc)."""
    k = mp.mpf(k)
    if k == 0:
        return [mp.mpc(0), -4 * mp.pi * B, mp.mpc(0), 2 * mp.pi * B**2 * (1 + 2 * A_)]
    lh, la, mh, ma = theo.coeffs(k, A_, theo.C_exact(k))
    f = 2 * mp.pi * k**2
    return [f * lh, f * B * la, f * B * mh, f * B**2 * ma]


def structure():
    m = MU * mp.pi * RHO * B**2
    x = E_ - A_
    Ip = m * R2 * B**2
    Sa = m * B * x
    M = [[m, Sa], [Sa, Ip]]
    K = [[m * SG**2, 0], [0, Ip]]
    return M, K


def lambdas(Q, k, M, K, lib):
    """Both lambda of [M + rho b^2/(2k^2) Q] eta = lambda K eta (K diagonal here)."""
    f = RHO * B**2 / (2 * k * k)
    if lib is np:
        f = float(f)
    A = [[M[i][j] + f * Q[2 * i + j] for j in range(2)] for i in range(2)]
    # det(A - lambda K) = K00 K11 l^2 - (A00 K11 + A11 K00) l + det A
    a2 = K[0][0] * K[1][1]
    a1 = -(A[0][0] * K[1][1] + A[1][1] * K[0][0])
    a0 = A[0][0] * A[1][1] - A[0][1] * A[1][0]
    sq = (lib.sqrt if lib is mp else np.lib.scimath.sqrt)(a1 * a1 - 4 * a2 * a0)
    q = -(a1 + sq) / 2 if abs(a1 + sq) >= abs(a1 - sq) else -(a1 - sq) / 2
    return [q / a2, a0 / q]


def flutter(Qfun, lib):
    M, K = structure()
    if lib is np:
        M = [[float(v) for v in r] for r in M]
        K = [[float(v) for v in r] for r in K]
    ks = np.exp(np.linspace(np.log(1.0), np.log(0.05), 400))
    prev = None
    tracks = []
    for k in ks:
        kk = mp.mpf(k) if lib is mp else k
        lam = lambdas(Qfun(kk), kk, M, K, lib)
        if prev is None:
            cur = sorted(lam, key=lambda z: -complex(z).real)   # lowest frequency first
        else:
            same = abs(lam[0] - prev[0]) + abs(lam[1] - prev[1])
            swap = abs(lam[1] - prev[0]) + abs(lam[0] - prev[1])
            cur = lam if same <= swap else [lam[1], lam[0]]
        tracks.append(cur)
        prev = cur
    for j in range(len(ks) - 1):
        for b in range(2):
            g0 = complex(tracks[j][b]).imag / complex(tracks[j][b]).real
            g1 = complex(tracks[j + 1][b]).imag / complex(tracks[j + 1][b]).real
            if g0 < 0 <= g1:
                ref = [tracks[j][b], tracks[j + 1][b]]

                def branch(k):
                    kk = mp.mpf(k) if lib is mp else k
                    lam = lambdas(Qfun(kk), kk, M, K, lib)
                    t = (k - ks[j]) / (ks[j + 1] - ks[j])
                    want = ref[0] + t * (ref[1] - ref[0])
                    return min(lam, key=lambda z: abs(z - want))

                def g(k):
                    z = complex(branch(k))
                    return z.imag / z.real

                kf = brentq(g, ks[j + 1], ks[j], xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)
                z = complex(branch(kf))
                w = 1.0 / np.sqrt(z.real)
                return b, float(B) * w / kf, w, kf
    raise RuntimeError('no flutter')


def main():
    kn = np.array([float(mp.mpf(k)) for k in KNOTS])
    Qk = [[complex(v) for v in Q_exact(mp.mpf(float(k)))] for k in kn]   # rounded to doubles
    Y = np.array(Qk)                                                      # (12, 4) complex
    splines = [(CubicSpline(kn, Y[:, e].real, bc_type='natural'), CubicSpline(kn, Y[:, e].imag, bc_type='natural'))
               for e in range(4)]

    def Q_spline(k):
        k = float(k)
        return [complex(float(sr(k)), float(si(k))) for sr, si in splines]

    def Q_linear(k):
        k = float(k)
        return [complex(np.interp(k, kn, Y[:, e].real), np.interp(k, kn, Y[:, e].imag)) for e in range(4)]

    ke = sorted(set(float(mp.mpf(k)) for k in EVAL))
    rows = []
    for k, q in zip(kn, Qk):
        rows.append((0, k, q))
    worst_s = worst_l = 0.0
    for k in ke:
        qs, ql = Q_spline(k), Q_linear(k)
        qx = [complex(v) for v in Q_exact(mp.mpf(k))]
        rows.append((1, k, qs))
        rows.append((2, k, ql))
        rows.append((3, k, qx))
        worst_s = max(worst_s, max(abs(a - b) for a, b in zip(qs, qx)))
        worst_l = max(worst_l, max(abs(a - b) for a, b in zip(ql, qx)))
    # knots are reproduced exactly by both interpolants (sanity)
    for k, q in zip(kn, Qk):
        assert max(abs(a - b) for a, b in zip(Q_spline(k), q)) < 1e-14
        assert max(abs(a - b) for a, b in zip(Q_linear(k), q)) == 0.0

    # flutter: exact Q (mpmath) must reproduce the K-method reference; then the two tables
    bx, Vx, wx, kx = flutter(Q_exact, mp)
    assert abs(Vx - float(VF_EXACT)) < 1e-12, (Vx, VF_EXACT)
    bs, Vs, ws, ks_ = flutter(Q_spline, np)
    bl, Vl, wl, kl = flutter(Q_linear, np)
    print('max |Q_spline - Q| = %.3g, max |Q_linear - Q| = %.3g' % (worst_s, worst_l))
    print('flutter exact  Q: branch %d U = %.15f w = %.15f k = %.15f' % (bx, Vx, wx, kx))
    print('flutter spline Q: branch %d U = %.15f w = %.15f k = %.15f  (dU/U = %.3g)' % (bs, Vs, ws, ks_, Vs / Vx - 1))
    print('flutter linear Q: branch %d U = %.15f w = %.15f k = %.15f  (dU/U = %.3g)' % (bl, Vl, wl, kl, Vl / Vx - 1))

    hdr = [
        '# generated by %s (python3 + mpmath %s + numpy %s + scipy %s)' % (SCRIPT, mp.__version__, np.__version__,
                                                                        scipy.__version__),
        '# equations and notation: docs/theory.md',
        "# The text's exercise (a = -0.2, e = -0.1, mu = 20, r2 = 0.24, sigma = 0.4) as a two-mode modal system",
        '#   with b = 1, rho = 1, w_alpha = 1:  Q(k) = 2 pi k^2 [[l_h, b l_a], [b m_h, b^2 m_a]] (exact C(k), mpmath),',
        '#   Q(0) = 2 pi [[0, -2 b], [0, b^2 (1 + 2 a)]] (the k -> 0 limit).',
        '# Knots k = %s; knot values rounded to doubles (printed with repr: exact).' % ', '.join(KNOTS),
        '# kind 1: scipy CubicSpline(bc_type="natural") per real/imag part of each entry, through the kind-0 rows;',
        '# kind 2: numpy.interp (piecewise linear); kind 3: exact Q (mpmath) at the same k.',
        '# max |Q_spline - Q| = %.3g, max |Q_linear - Q| = %.3g over the kind-1/2 points' % (worst_s, worst_l),
        '# K-method flutter ([M + rho b^2/(2k^2) Q] eta = lambda K eta, g = Im/Re lambda crossing 0 rising as',
        '#   k falls, scipy brentq; U = b w / k):  kind 4 rows, k column = 0 exact Q, 1 spline, 2 linear;',
        '#   columns 3.. = U_F, w_F, k_F, branch (0 = lower frequency at k = 1), then zeros.',
        '#   exact Q reproduces tests/data/kmethod.txt (exercise, exact, g_s = 0) V = %s (asserted).' % mp.nstr(
            VF_EXACT, 20),
        '# Columns: 1 kind (0 knot, 1 spline, 2 linear, 3 exact, 4 flutter)  2 k',
        '#   3..10 Re Q00 Im Q00 Re Q01 Im Q01 Re Q10 Im Q10 Re Q11 Im Q11  (row-major)',
    ]
    with open(OUT, 'w') as fh:
        fh.write('\n'.join(hdr) + '\n')
        for kind, k, q in rows:
            fh.write('%d %r %s\n' % (kind, float(k), ' '.join('%r %r' % (v.real, v.imag) for v in q)))
        for which, (b, U, w, k) in enumerate(((bx, Vx, wx, kx), (bs, Vs, ws, ks_), (bl, Vl, wl, kl))):
            fh.write('4 %d %r %r %r %d 0 0 0 0\n' % (which, float(U), float(w), float(k), b))
    print('wrote tests/data/spline.txt (%d rows)' % (len(rows) + 3))


if __name__ == '__main__':
    main()
