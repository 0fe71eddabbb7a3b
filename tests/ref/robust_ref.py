#!/usr/bin/python3
"""Hard cases for the K-method and p-k solvers: an independent mpmath reference.

Written from the equations of flutter.h's manual (UNITS AND SIGN CONVENTIONS)
only, never from the library's code.  Nondimensional typical section a, e, mu,
r2, sigma, x = e - a, reduced speed V = U/(b w_alpha), Omega = w/w_alpha,
k = b w/U.

K-method (V-g): the quadratic in X = (w_alpha/w)^2 (1 + i g)
  mu^2 s^2 r2 X^2 - [mu s^2 (mu r2 + m_a) + mu r2 (mu + l_h)] X
      + (mu + l_h)(mu r2 + m_a) - (mu x + l_a)(mu x + m_h) = 0,   s = sigma,
  Omega = 1/sqrt(Re X), g = Im X/Re X, V = Omega/k (Re X > 0).  Branch 0 is the
  lower Omega at k_max = 1, both branches then followed by continuity as k
  falls to k_min = 0.001.  A crossing is a zero of Im X - g_s Re X; onset = g - g_s
  goes from < 0 to > 0 as k decreases.

p-k: det[p^2 M + K (1 + i g_s)/V^2 - k^2 A(k)] = 0 with k = Im p,
  M = mu [[1, x], [x, r2]], K = mu diag(sigma^2, r2), A = [[l_h, l_a], [m_h, m_a]];
  a quadratic in P = p^2.  Omega = V Im p, Gamma = V Re p (s/w_alpha = p V).
  A p-k fixed point is a root p (Im p > 0) of the determinant evaluated at k = Im p.
  lim_{k->0} -k^2 A(k) = [[0, 2], [0, -(1 + 2a)]] (C(0) = 1), so the p = 0
  condition det[K/V^2 - lim k^2 A] = 0 gives the static divergence
  V_D = sqrt(mu r2/(1 + 2a)).

Method: every sweep is tracked in plain double (numpy, scipy.special.hankel2)
on a fine grid, and every reported number is refined in mpmath (mp.dps = 30,
theo.C_exact / theo.C_approx, kmethod_ref.branch_root) with findroot; the
residuals are asserted small.  Cross-checks by import: the p-k determinant
against pk_ref.det_coeffs, and the approx-C hump case against
kmethod_ref.track / crossings on their own mpmath grid.  The pkhump cases
are also checked against this file's p-k fixed points.  The header of
tests/data/robust.txt describes the cases, the findings and every row kind.

Output: tests/data/robust.txt.   Run: /usr/bin/python3 tests/ref/robust_ref.py
"""
import math
import os
import sys
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
from scipy.special import hankel2  # noqa: E402
from scipy.optimize import brentq, minimize_scalar  # noqa: E402
import mpmath as mp  # noqa: E402
import theo  # noqa: E402
from theo import fmt  # noqa: E402
from kmethod_ref import branch_root, track, crossings  # noqa: E402
import pk_ref  # noqa: E402

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, '..', 'data')
SCRIPT = 'tests/ref/robust_ref.py'
EQREF = "the equations of flutter.h's manual (UNITS AND SIGN CONVENTIONS)"

K_MIN, K_MAX = 0.001, 1.0
LIB_KPOINTS = 200          # the library's default k grid (intervals)
EPS = mp.mpf(10) ** -25


def D(s):
    """Input text -> the double nearest it, as an exact mpf (what a C test reads)."""
    return mp.mpf(float(s))


def f17(x):
    """A double printed so that strtod gives it back exactly."""
    return repr(float(x))


# ----------------------------------------------------------------------------
# plain-double pieces (tracking only)
# ----------------------------------------------------------------------------
def C_dbl(model, k):
    k = np.asarray(k, dtype=float)
    if model == 'exact':
        if np.any(k <= 0):
            kk = np.where(k > 0, k, 1.0)
            return np.where(k > 0, C_dbl(model, kk), 1.0 + 0j)
        H0, H1 = hankel2(0, k), hankel2(1, k)
        return H1 / (H1 + 1j * H0)
    return (0.01365 + 0.2808j * k - k**2 / 2) / (0.01365 + 0.3455j * k - k**2)


def coeffs_dbl(k, a, C):
    lh = 1 - 2j * C / k
    la = -a - 1j / k - 2 * C / k**2 - 2j * (0.5 - a) * C / k
    mh = -a + 2j * (0.5 + a) * C / k
    ma = 1 / 8 + a**2 - 1j * (0.5 - a) / k + 2 * (0.5 + a) * C / k**2 + 2j * (0.25 - a**2) * C / k
    return lh, la, mh, ma


def kroots_dbl(ks, Cs, par):
    a, e, mu, r2, s = par
    x = e - a
    lh, la, mh, ma = coeffs_dbl(ks, a, Cs)
    A = mu**2 * s**2 * r2
    B = -(mu * s**2 * (mu * r2 + ma) + mu * r2 * (mu + lh))
    Cc = (mu + lh) * (mu * r2 + ma) - (mu * x + la) * (mu * x + mh)
    d = np.sqrt(B * B - 4 * A * Cc)
    q = np.where(np.abs(B + d) >= np.abs(B - d), -(B + d) / 2, -(B - d) / 2)
    return np.stack([q / A, Cc / q], axis=-1)


def track_dbl(ks, Cs, par, predict=False):
    """Both roots along ks by continuity.  predict=False: the pairing minimising
    |dX0| + |dX1| from the previous point (kmethod_ref.track's rule); predict=True:
    the same against a linear prediction from the two previous points.
    Returns (X[j, branch], worst ratio min/max of the two pairing costs)."""
    R = kroots_dbl(ks, Cs, par)
    out = np.empty_like(R)
    out[0] = R[0]
    worst = 0.0
    for j in range(1, len(ks)):
        r = R[j]
        p = out[j - 1] if (not predict or j < 2) else 2 * out[j - 1] - out[j - 2]
        ds = abs(r[0] - p[0]) + abs(r[1] - p[1])
        dw = abs(r[1] - p[0]) + abs(r[0] - p[1])
        out[j] = r if ds <= dw else r[::-1]
        worst = max(worst, min(ds, dw) / max(ds, dw))
    if out[0, 0].real < out[0, 1].real:
        out = out[:, ::-1].copy()
    return out, worst


def kgrid_dbl(n):
    ks = np.exp(np.linspace(math.log(K_MAX), math.log(K_MIN), n))
    ks[0], ks[-1] = K_MAX, K_MIN
    return ks


def k2A_dbl(k, a, C):
    """k^2 (l_h, l_a, m_h, m_a), finite at k = 0."""
    return (k * k - 2j * C * k,
            -a * k * k - 1j * k - 2 * C - 2j * (0.5 - a) * C * k,
            -a * k * k + 2j * (0.5 + a) * C * k,
            (1 / 8 + a * a) * k * k - 1j * (0.5 - a) * k + 2 * (0.5 + a) * C + 2j * (0.25 - a * a) * C * k)


def pk_c_dbl(V, k, model, par, gs):
    a, e, mu, r2, s = par
    x = e - a
    L = k2A_dbl(k, a, C_dbl(model, k))
    e11 = mu * s * s * (1 + 1j * gs) / V**2 - L[0]
    e22 = mu * r2 * (1 + 1j * gs) / V**2 - L[3]
    c0 = e11 * e22 - L[1] * L[2]
    c1 = e11 * mu * r2 + mu * e22 - (-L[1]) * mu * x - mu * x * (-L[2])
    c2 = mu * mu * (r2 - x * x)
    return c0, c1, c2


def pk_roots_dbl(V, k, model, par, gs):
    """The two roots p (Im p >= 0) at k, sorted by Im p (vectorised in k)."""
    c0, c1, c2 = pk_c_dbl(V, k, model, par, gs)
    d = np.sqrt(c1 * c1 - 4 * c2 * c0)
    P = np.stack([(-c1 + d) / (2 * c2), (-c1 - d) / (2 * c2)], axis=-1)
    p = np.sqrt(P)
    p = np.where(p.imag < 0, -p, p)
    idx = np.argsort(p.imag, axis=-1)
    return np.take_along_axis(p, idx, axis=-1)


def pk_det_dbl(p, V, model, par, gs):
    c0, c1, c2 = pk_c_dbl(V, p.imag, model, par, gs)
    P = p * p
    return c0 + c1 * P + c2 * P * P


def pk_newton_dbl(p, V, model, par, gs, maxit=40, want_jac=False):
    """Newton on (Re p, Im p) for det = 0 at k = Im p (central differences, the
    five points in one vectorised call).  None if it fails."""
    jd = 0.0
    for _ in range(maxit):
        if not p.imag > 0:
            return (None, 0.0) if want_jac else None
        h = 1e-7 * abs(p)
        f = pk_det_dbl(np.array([p, p + h, p - h, p + 1j * h, p - 1j * h]), V, model, par, gs)
        fr = (f[1] - f[2]) / (2 * h)
        fi = (f[3] - f[4]) / (2 * h)
        jd = fr.real * fi.imag - fi.real * fr.imag
        if jd == 0 or not np.isfinite(jd):
            return (None, 0.0) if want_jac else None
        # solve [[fr.re, fi.re], [fr.im, fi.im]] d = -f
        d0 = (-f[0].real * fi.imag + fi.real * f[0].imag) / jd
        d1 = (-fr.real * f[0].imag + fr.imag * f[0].real) / jd
        p = p + complex(d0, d1)
        if abs(complex(d0, d1)) < 1e-14 * abs(p):
            return (p, jd) if want_jac else p
    return (None, 0.0) if want_jac else None


PK_KSCAN = np.exp(np.linspace(math.log(1e-13), math.log(1e4), 5000))


def pk_all_fixed_points(V, model, par, gs, kscan=PK_KSCAN):
    """Every p-k fixed point at speed V found from scratch: zeros of
    h_r(k) = Im p_r(k) - k, r = rank of the root by Im p (0 lower), on a log scan
    of k in [1e-13, 1e4], each bracket refined by brentq.  [(rank, p)]."""
    P = pk_roots_dbl(V, kscan, model, par, gs)
    out = []
    for r in range(2):
        h = P[:, r].imag - kscan
        for j in np.nonzero(h[:-1] * h[1:] < 0)[0]:
            def fun(t, r=r):
                k = math.exp(t)
                return pk_roots_dbl(V, np.array([k]), model, par, gs)[0, r].imag - k
            t = brentq(fun, math.log(kscan[j]), math.log(kscan[j + 1]), xtol=1e-15, rtol=1e-15)
            k = math.exp(t)
            out.append((r, pk_roots_dbl(V, np.array([k]), model, par, gs)[0, r]))
    return out


# ----------------------------------------------------------------------------
# mpmath pieces (every reported number)
# ----------------------------------------------------------------------------
def k2A_mp(k, a, C):
    k = mp.mpf(k)
    I = mp.mpc(0, 1)
    return (k * k - 2 * I * C * k,
            -a * k * k - I * k - 2 * C - 2 * I * (mp.mpf(1) / 2 - a) * C * k,
            -a * k * k + 2 * I * (mp.mpf(1) / 2 + a) * C * k,
            (mp.mpf(1) / 8 + a * a) * k * k - I * (mp.mpf(1) / 2 - a) * k + 2 * (mp.mpf(1) / 2 + a) * C
            + 2 * I * (mp.mpf(1) / 4 - a * a) * C * k)


def pk_c_mp(V, k, Cfun, par, gs, C=None):
    a, e, mu, r2, s = par
    x = e - a
    if C is None:
        C = Cfun(k) if k > 0 else mp.mpc(1)
    L = k2A_mp(k, a, C)
    st = (1 + mp.mpc(0, gs)) / (V * V)
    e11 = mu * s * s * st - L[0]
    e22 = mu * r2 * st - L[3]
    c0 = e11 * e22 - L[1] * L[2]
    c1 = e11 * mu * r2 + mu * e22 + L[1] * mu * x + mu * x * L[2]
    c2 = mu * mu * (r2 - x * x)
    return c0, c1, c2


def pk_det_mp(p, V, Cfun, par, gs):
    c0, c1, c2 = pk_c_mp(V, mp.im(p), Cfun, par, gs)
    P = p * p
    return c0 + c1 * P + c2 * P * P, abs(c0) + abs(c1 * P) + abs(c2 * P * P)


def pk_roots_mp(V, k, Cfun, par, gs):
    c0, c1, c2 = pk_c_mp(V, k, Cfun, par, gs)
    d = mp.sqrt(c1 * c1 - 4 * c2 * c0)
    out = []
    for P in ((-c1 + d) / (2 * c2), (-c1 - d) / (2 * c2)):
        p = mp.sqrt(P)
        if mp.im(p) < 0:
            p = -p
        out.append(p)
    return sorted(out, key=lambda q: mp.im(q))


def pk_refine_mp(p0, V, Cfun, par, gs):
    """The p-k fixed point near p0 (det = 0 at k = Im p) to 30 digits."""
    def F(gam, kap):
        d, _ = pk_det_mp(mp.mpc(gam, kap), V, Cfun, par, gs)
        return [mp.re(d), mp.im(d)]
    g, kap = mp.findroot(F, (mp.mpf(p0.real), mp.mpf(p0.imag)))
    p = mp.mpc(mp.re(g), mp.re(kap))
    d, sc = pk_det_mp(p, V, Cfun, par, gs)
    assert abs(d) < EPS * sc, ('p-k residual', V, p, abs(d) / sc)
    assert abs(p - complex(p0)) < 1e-8 * abs(p), ('p-k refinement moved', V, p, p0)
    return p


def windoff(par):
    """Wind-off coupled natural frequencies, det(K - Omega^2 M) = 0."""
    a, e, mu, r2, s = par
    x = e - a
    A, B, Cc = r2 - x * x, -r2 * (1 + s * s), s * s * r2
    d = mp.sqrt(B * B - 4 * A * Cc)
    return sorted([mp.sqrt((-B - d) / (2 * A)), mp.sqrt((-B + d) / (2 * A))])


# ----------------------------------------------------------------------------
# K-method: crossings of g = g_s, complete on [k_min, k_max]
# ----------------------------------------------------------------------------
class KSweep:
    """Tracking of one section (double, n grid points) plus the interior
    extrema of g on each branch refined in mpmath.  crossings(gs) then finds
    every zero of g - g_s: g is monotone between consecutive nodes (grid points
    and refined extrema), so a zero exists in a piece iff g - g_s changes sign
    over it, even when two zeros share one grid interval."""

    def __init__(self, par_mp, model, n):
        self.par = par_mp
        self.model = model
        self.Cfun = theo.C_MODELS[model]
        pd = tuple(float(v) for v in par_mp)
        self.ks = kgrid_dbl(n)
        self.X, self.worst = track_dbl(self.ks, C_dbl(model, self.ks), pd)
        assert self.worst < 0.2, ('continuity ambiguous', self.worst)
        self.valid = self.X.real > 0
        self.ext = {0: [], 1: []}   # branch -> [(kind 'max'|'min', k_e, g_e, X_e, j)]
        for b in range(2):
            self._extrema(b)

    # g on branch b near a guess X
    def gX(self, k, Xg):
        X, ratio = branch_root(k, self.Cfun, self.par, Xg)
        assert ratio < 0.2, ('branch identification ambiguous', k, ratio)
        return X.imag / X.real, X

    def Xguess(self, b, k):
        """Branch-b X interpolated (in ln k) from the double grid."""
        ks = self.ks
        t = math.log(K_MAX / float(k)) / math.log(K_MAX / K_MIN) * (len(ks) - 1)
        j = min(max(int(t), 0), len(ks) - 2)
        w = t - j
        return complex((1 - w) * self.X[j, b] + w * self.X[j + 1, b])

    def dg(self, b, t):
        """d g / d ln k at ln k = t (4-point stencil at 45 digits)."""
        with mp.workdps(45):
            h = mp.mpf(10) ** -9
            Xg = self.Xguess(b, mp.exp(t))
            f = [self.gX(mp.exp(t + c * h), Xg)[0] for c in (-2, -1, 1, 2)]
            return (f[0] - 8 * f[1] + 8 * f[2] - f[3]) / (12 * h)

    def _extrema(self, b):
        g = np.where(self.valid[:, b], self.X[:, b].imag / self.X[:, b].real, np.nan)
        for j in range(1, len(self.ks) - 1):
            if not (self.valid[j - 1:j + 2, b].all()):
                continue
            d1, d2 = g[j] - g[j - 1], g[j + 1] - g[j]
            if d1 * d2 >= 0:
                continue
            lo, hi = mp.log(self.ks[j + 1]), mp.log(self.ks[j - 1])
            dlo, dhi = self.dg(b, lo), self.dg(b, hi)
            if dlo * dhi >= 0:       # a rounding wiggle of the double grid, not an extremum
                continue
            t = mp.findroot(lambda t: self.dg(b, t), (lo, hi), solver='illinois')
            assert lo <= t <= hi
            ke = mp.exp(t)
            ge, Xe = self.gX(ke, self.Xguess(b, ke))
            kind = 'max' if d1 > 0 else 'min'   # g rises then falls as k decreases: a hump
            self.ext[b].append((kind, ke, ge, Xe, j))

    def nodes(self, b):
        """[(k, X or None, j)] in decreasing k: grid points and refined extrema."""
        out = [(mp.mpf(float(k)), None, j) for j, k in enumerate(self.ks)]
        for kind, ke, ge, Xe, j in self.ext[b]:
            out.append((ke, Xe, -1))
        out.sort(key=lambda t: -t[0])
        return out

    def crossings(self, gs):
        gs = mp.mpf(gs)
        res = []
        for b in range(2):
            nd = self.nodes(b)
            vals = []
            for k, Xe, j in nd:
                if j >= 0:
                    X = self.X[j, b]
                    if X.real <= 0:
                        vals.append(None)
                        continue
                    f = X.imag - float(gs) * X.real
                    if abs(f) < 1e-9 * (abs(X) + 1):
                        Xm, _ = branch_root(k, self.Cfun, self.par, complex(X))
                        f = Xm.imag - gs * Xm.real
                    vals.append((f, complex(X)))
                else:
                    vals.append((Xe.imag - gs * Xe.real, complex(Xe)))
            for i in range(len(nd) - 1):
                va, vb = vals[i], vals[i + 1]
                if va is None or vb is None:
                    # next to a point without real frequency: g -> +-inf there, so a
                    # zero could hide in the gap; assert it cannot
                    v = va if va is not None else vb
                    if v is not None:
                        Xv = v[1]
                        limit_sign = 1 if Xv.imag > 0 else -1
                        assert (v[0] > 0) == (limit_sign > 0), 'crossing next to Re X = 0 not handled'
                    continue
                if va[0] == 0 or vb[0] == 0:
                    raise RuntimeError('node exactly on a crossing')
                if (va[0] > 0) == (vb[0] > 0):
                    continue
                ka, kb = nd[i][0], nd[i + 1][0]
                Xa, Xb = va[1], vb[1]
                ratios = []

                def f(k):
                    t = (k - ka) / (kb - ka)
                    X, r = branch_root(k, self.Cfun, self.par, Xa + complex(t) * (Xb - Xa))
                    ratios.append(r)
                    return X.imag - gs * X.real
                kr = mp.findroot(f, (ka, kb), solver='illinois')
                kr = mp.re(kr)
                assert kb <= kr <= ka, 'root left its bracket'
                t = (kr - ka) / (kb - ka)
                X, r = branch_root(kr, self.Cfun, self.par, Xa + complex(t) * (Xb - Xa))
                assert max(ratios + [r]) < 0.2, 'branch identification ambiguous'
                assert X.real > 0
                assert abs(X.imag - gs * X.real) < EPS * abs(X), abs(X.imag - gs * X.real)
                Om = 1 / mp.sqrt(X.real)
                res.append(dict(branch=b, onset=1 if va[0] < 0 else 0, V=Om / kr, Om=Om, k=kr, X=X))
        res.sort(key=lambda c: c['V'])
        return res

    def start_unstable(self, gs):
        X = self.X[0]
        return int(any(x.real > 0 and x.imag / x.real > float(gs) for x in X))


def lib_interval(k):
    """Index j of the library's default grid interval [k_{j+1}, k_j] holding k
    (k_j = k_max (k_min/k_max)^(j/200))."""
    t = mp.log(mp.mpf(K_MAX) / k) / mp.log(mp.mpf(K_MAX) / mp.mpf(K_MIN)) * LIB_KPOINTS
    return min(int(mp.floor(t)), LIB_KPOINTS - 1)


def rel_sep(X0, X1):
    return abs(X0 - X1) / max(abs(X0), abs(X1))


# ----------------------------------------------------------------------------
# p-k: modes followed by continuity in V, folds, per-speed fixed points
# ----------------------------------------------------------------------------
def pk_newton_W_dbl(gam, W, kap, model, par, gs, maxit=40):
    """At fixed k = kap, solve det = 0 for (Re p, 1/V^2) (a fold is a maximum of V)."""
    for _ in range(maxit):
        def G(g_, W_):
            return pk_det_dbl(np.complex128(complex(g_, kap)), 1 / math.sqrt(W_), model, par, gs)
        f = G(gam, W)
        hg, hW = 1e-7 * (abs(gam) + kap), 1e-7 * W
        fg = (G(gam + hg, W) - G(gam - hg, W)) / (2 * hg)
        fW = (G(gam, W + hW) - G(gam, W - hW)) / (2 * hW)
        J = np.array([[fg.real, fW.real], [fg.imag, fW.imag]])
        d = np.linalg.solve(J, [-f.real, -f.imag])
        gam, W = gam + d[0], W + d[1]
        if abs(d[0]) < 1e-14 * (abs(gam) + kap) and abs(d[1]) < 1e-14 * W:
            return gam, W
    raise RuntimeError('fold Newton')


def pk_jac_det_dbl(p, V, model, par, gs):
    h = 1e-7 * abs(p)
    f = pk_det_dbl(np.array([p + h, p - h, p + 1j * h, p - 1j * h]), V, model, par, gs)
    fr, fi = (f[0] - f[1]) / (2 * h), (f[2] - f[3]) / (2 * h)
    return fr.real * fi.imag - fi.real * fr.imag


def pk_fold_mp(p_last, V_last, model, par_mp, gs_mp):
    """The fold where a p-k fixed point curve turns back in V: max of V(k) along
    the curve parametrised by k = Im p (for fixed k the determinant is solved for
    Re p and W = 1/V^2); mpmath, findroot on dW/dk = 0."""
    par = tuple(float(v) for v in par_mp)
    gs = float(gs_mp)
    Cfun = theo.C_MODELS[model]
    k0 = p_last.imag
    # double scan of V(k) along the curve around the last point
    kk = k0 * np.exp(np.linspace(-0.05, 0.05, 401))
    j0 = 200
    sol = {}
    g, W = p_last.real, 1 / V_last**2
    for j in range(j0, len(kk)):
        g, W = pk_newton_W_dbl(g, W, kk[j], model, par, gs)
        sol[j] = (g, W)
    g, W = p_last.real, 1 / V_last**2
    for j in range(j0, -1, -1):
        g, W = pk_newton_W_dbl(g, W, kk[j], model, par, gs)
        sol[j] = (g, W)
    Ws = np.array([sol[j][1] for j in range(len(kk))])
    jm = int(np.argmin(Ws))            # max V = min W
    assert 0 < jm < len(kk) - 1, 'fold not bracketed'

    def solveW(kap, guess):
        def F(gam, W):
            d, _ = pk_det_mp(mp.mpc(gam, kap), 1 / mp.sqrt(W), Cfun, par_mp, gs_mp)
            return [mp.re(d), mp.im(d)]
        gam, W = mp.findroot(F, (mp.mpf(guess[0]), mp.mpf(guess[1])))
        return mp.re(gam), mp.re(W)

    guess = sol[jm]

    def dW(t):
        with mp.workdps(45):
            h = mp.mpf(10) ** -9
            Wv = [solveW(mp.exp(t + c * h), guess)[1] for c in (-2, -1, 1, 2)]
            return (Wv[0] - 8 * Wv[1] + 8 * Wv[2] - Wv[3]) / (12 * h)
    lo, hi = mp.log(kk[jm - 1]), mp.log(kk[jm + 1])
    assert dW(lo) * dW(hi) < 0
    t = mp.findroot(dW, (lo, hi), solver='illinois')
    kf = mp.exp(t)
    gam, W = solveW(kf, guess)
    Vf = 1 / mp.sqrt(W)
    p = mp.mpc(gam, kf)
    d, sc = pk_det_mp(p, Vf, Cfun, par_mp, gs_mp)
    assert abs(d) < EPS * sc
    assert Vf >= V_last - 1e-9, (Vf, V_last)
    return Vf, p


def pk_follow(par_mp, model, gs_mp, Vlist, step=1e-3):
    """Both p-k modes from Vlist[0] by continuity (double, fine V grid).
    At Vlist[0] mode i is the unique fixed point of rank i (asserted unique).
    Returns (values[mode][j] = p or None, folds {mode: (V_f, p_f)}, start points)."""
    par = tuple(float(v) for v in par_mp)
    gs = float(gs_mp)
    v0 = Vlist[0]
    fps = pk_all_fixed_points(v0, model, par, gs)
    assert sorted(r for r, _ in fps) == [0, 1], ('fixed points at v_min', fps)
    starts = [p for r, p in sorted(fps, key=lambda t: t[0])]
    assert starts[0].imag < starts[1].imag
    targets = sorted(set(list(Vlist)))
    values = {0: {}, 1: {}}
    folds = {}
    for m in range(2):
        p, jd = pk_newton_dbl(starts[m], v0, model, par, gs, want_jac=True)
        sgn = np.sign(jd)
        values[m][v0] = p
        Vc, dpdV, h = v0, 0j, step
        alive = True
        for Vn in targets[1:]:
            if not alive:
                values[m][Vn] = None
                continue
            while Vc < Vn - 1e-15:
                hh = min(h, Vn - Vc)
                pred = p + dpdV * hh
                q, jd = pk_newton_dbl(pred, Vc + hh, model, par, gs, want_jac=True)
                ok = (q is not None and abs(q - pred) < 2e-3 * abs(p) and np.sign(jd) == sgn)
                if ok:
                    dpdV = (q - p) / hh
                    p, Vc = q, Vc + hh
                    h = min(step, 2 * hh)
                else:
                    h = hh / 2
                    if h < 1e-10:
                        alive = False
                        folds[m] = (Vc, p)
                        break
            values[m][Vn] = p if alive else None
    return values, folds, starts


def pk_rank_of(p, V, Cfun, par_mp, gs_mp):
    rts = pk_roots_mp(V, mp.im(p), Cfun, par_mp, gs_mp)
    d = [abs(r - p) for r in rts]
    r = 0 if d[0] < d[1] else 1
    assert d[r] < 1e-20 * abs(p), ('fixed point not a root of rank', d)
    return r


def pk_table_case(name, par_mp, model, gs_mp, Vlist):
    Cfun = theo.C_MODELS[model]
    par = tuple(float(v) for v in par_mp)
    vals, folds, starts = pk_follow(par_mp, model, gs_mp, Vlist)
    foldrows = []
    fold_mp = {}
    for m, (Vl, pl) in folds.items():
        Vf, pf = pk_fold_mp(pl, Vl, model, par_mp, gs_mp)
        fold_mp[m] = (Vf, pf)
        foldrows.append([Vf, pf, m])
    rows = []
    nfix_all = []
    for j, V in enumerate(Vlist):
        Vm = mp.mpf(V)
        fps = pk_all_fixed_points(V, model, par, float(gs_mp))
        nfix_all.append(len(fps))
        for m in range(2):
            p = vals[m][V]
            if p is None:
                assert m in fold_mp and Vm > fold_mp[m][0]
                rows.append(dict(j=j, V=V, mode=m, flag=1, rank=-1, nrank=-1, p=None))
                continue
            pm = pk_refine_mp(p, Vm, Cfun, par_mp, gs_mp)
            r = pk_rank_of(pm, Vm, Cfun, par_mp, gs_mp)
            match = [q for rr, q in fps if abs(q - complex(pm)) < 1e-9 * abs(pm)]
            assert len(match) == 1, ('continuity value not among the per-speed fixed points', name, V, m, fps)
            nrank = sum(1 for rr, q in fps if rr == r)
            rows.append(dict(j=j, V=V, mode=m, flag=0, rank=r, nrank=nrank, p=pm))
        ps = [rw['p'] for rw in rows[-2:] if rw['p'] is not None]
        if len(ps) == 2:
            assert abs(ps[0] - ps[1]) > 1e-6, ('modes merged', name, V)
    return rows, fold_mp, starts, nfix_all


# ----------------------------------------------------------------------------
# the cases
# ----------------------------------------------------------------------------
SEC = {   # name: (a, e, mu, r2, sigma, g_s, C model)
    'pkjump': ('-0.43644777640966542', '-0.55642394668345085', '2.5370872148681225',
               '0.099801044094324942', '0.93118606309984953', '0.042405444332949876', 'exact'),
    'pk2a': ('0.29276799758077365', '0.7682117262049275', '6.6566348721269168',
             '0.26857029250255726', '0.57059431695064955', '0.023144608703699401', 'exact'),
    'pk2b': ('-0.24775232674539954', '0.18795659331454706', '2.3556448839906965',
             '0.85432522214199258', '1.1064362627536664', '0.030396457008611863', 'exact'),
    'hump3': ('0.142480810633012', '0.579051135613019', '10.06701717497027',
              '0.45305125557413883', '0.8247439719506319', '0.2544249133030184', 'approx'),
}
PKJUMP_V, PKJUMP_K = '9.3473823', '0.00097774'   # the reproducer's reported point
ISSUE_PK = {  # case: (V, [(Omega, Gamma) as the issue prints them, in its order])
    'pk2a': ('1.0', [('0.6548535', '-0.1413693'), ('0.9598478', '-0.6040854')]),
    'pk2b': ('2.04', [('1.100707', '0.082616'), ('0.816096', '-1.154707')]),
}
HUMP3_EXPECT = dict(onset_V='2.5028737749', onset_k='0.29606369', offset_V='2.5500884')
HUMP_SEED, HUMP_N = 20240611, 36
HUMP_DEXP = (2, 3, 4, 5, 6, 7)
COAL_SEED, COAL_N = 424242, 24
COAL_NGRID = 20001
PKH_SEED, PKH_BATCH, PKH_MAXBATCH = 5150423, 500, 80
PKH_QUOTA = {(d, m): (1 if d == 3 else 3) for d in (3, 4, 5, 6, 7) for m in ('exact', 'approx')}  # (d, C): cases
PKH_D = sorted(set(d for d, m in PKH_QUOTA))
PKH_SCREEN_N, PKH_NGRID = 1001, 4001
PKH_GMIN, PKH_DROP = 1e-3, 1.1e-2
PKV_MIN, PKV_MAX, PKV_N = 0.05, 10.0, 200     # the p-k default speed grid: V_j, j = 0..200
PKV_STEP = mp.mpf('0.04975')                  # (10 - 0.05)/200, the cell width


def speeds(n):
    """V_j = 0.05 + j (10 - 0.05)/(n - 1) in double, as a C test computes it."""
    return [0.05 + j * (10 - 0.05) / (n - 1) for j in range(n)]


def par_of(name):
    a, e, mu, r2, s, gs, model = SEC[name]
    return tuple(D(v) for v in (a, e, mu, r2, s)), D(gs), model


# ---------------------------------------------------------------- 1. pkjump
def do_pkjump(rows, notes):
    par, gs, model = par_of('pkjump')
    a, e, mu, r2, s = par
    Cfun = theo.C_MODELS[model]
    pd = tuple(float(v) for v in par)
    assert 1 + 2 * a > 0
    VD = mp.sqrt(mu * r2 / (1 + 2 * a))
    # lim k->0 of k^2 A(k), from the coefficients themselves at a tiny k
    kt = mp.mpf(10) ** -24
    lh, la, mh, ma = theo.coeffs(kt, a, Cfun(kt))
    lim = [kt**2 * lh, kt**2 * la, kt**2 * mh, kt**2 * ma]
    want = [0, -2, 0, 1 + 2 * a]
    assert max(abs(u - v) for u, v in zip(lim, want)) < mp.mpf(10) ** -20, lim
    # p = 0 condition det[K (1 + i g)/V^2 - lim k^2 A] = c0 at k = 0
    scale = (mu * s * s / VD**2) * (mu * r2 / VD**2)
    det0 = abs(pk_c_mp(VD, mp.mpf(0), Cfun, par, 0, C=mp.mpc(1))[0]) / scale
    detg = abs(pk_c_mp(VD, mp.mpf(0), Cfun, par, gs, C=mp.mpc(1))[0]) / scale
    assert det0 < mp.mpf(10) ** -27 and detg > mp.mpf(10) ** -3
    # g_s = 0: the small root P = p^2 of the k = 0 quadratic is real and changes sign at V_D
    Ps = []
    for f in (1 - mp.mpf(10) ** -6, 1 + mp.mpf(10) ** -6):
        c0, c1, c2 = pk_c_mp(VD * f, mp.mpf(0), Cfun, par, 0, C=mp.mpc(1))
        d = mp.sqrt(c1 * c1 - 4 * c2 * c0)
        P = min(((-c1 + d) / (2 * c2), (-c1 - d) / (2 * c2)), key=abs)
        assert abs(mp.im(P)) < mp.mpf(10) ** -25
        Ps.append(mp.re(P))
    assert Ps[0] < 0 < Ps[1], Ps
    rows.append(['pkdiv', 'pkjump', fmt(VD), fmt(det0, 3), fmt(detg, 6)])
    notes['VD'] = VD
    notes['detg'] = detg
    # g_s > 0: a real pair p = +-gamma (k = 0) exists only where both parts of c0 + c1 q + c2 q^2 vanish
    def F0(q, V):
        c0, c1, c2 = pk_c_mp(V, mp.mpf(0), Cfun, par, gs, C=mp.mpc(1))
        z = c0 + c1 * q + c2 * q * q
        return [mp.re(z), mp.im(z)]
    q, Vs = mp.findroot(F0, (mp.mpf('0.0604'), mp.mpf('2.3189')))
    q, Vs = mp.re(q), mp.re(Vs)
    assert max(abs(v) for v in F0(q, Vs)) < EPS and q > 0
    gam = mp.sqrt(q)
    notes['Vstar'], notes['Gstar'] = Vs, Vs * gam
    # the p-k fixed points from scratch on a V grid: none unstable below V*, one above
    Vgrid = list(np.linspace(0.05, 10, 200)) + [float(Vs) * (1 - 1e-4), float(Vs) * (1 + 1e-3)]
    maxre_below, minre_above = -1e300, 1e300
    first_unst = None
    for V in sorted(Vgrid):
        fps = pk_all_fixed_points(V, model, pd, float(gs))
        mr = max(p.real for _, p in fps)
        if V < float(Vs):
            maxre_below = max(maxre_below, mr)
        else:
            minre_above = min(minre_above, mr)
            if first_unst is None:
                first_unst = (V, [p for _, p in fps if p.real > 0])
    assert maxre_below < 0 < minre_above, (maxre_below, minre_above)
    # just above V*: the unstable fixed point is the aperiodic one near p = +gamma, k -> 0
    V1, pu = first_unst
    assert len(pu) == 1 and pu[0].imag < 1e-3 and abs(pu[0].real - float(gam)) < 1e-2, first_unst
    rows.append(['pkfirst', 'pkjump', '0', fmt(VD), '0', '0', '0'])
    rows.append(['pkfirst', 'pkjump', f17(gs), fmt(Vs), '0', fmt(Vs * gam), '0'])
    rows.append(['pkaper', 'pkjump', f17(gs), fmt(Vs), fmt(gam), fmt(Vs * gam), fmt(q)])
    # the reproducer's point: both roots of the determinant at (V, k)
    V, k = D(PKJUMP_V), D(PKJUMP_K)
    for i, p in enumerate(pk_roots_mp(V, k, Cfun, par, gs)):
        rows.append(['pkroot', 'pkjump', PKJUMP_V, PKJUMP_K, str(i), fmt(mp.re(p * V)), fmt(mp.im(p * V)),
                     fmt(mp.im(p) - k)])
        notes.setdefault('pkroot', []).append(p * V)
    # every p-k fixed point at V = 9.3473823 and at V = 10
    for Vt in (PKJUMP_V, '10'):
        V = D(Vt)
        fps = pk_all_fixed_points(float(V), model, pd, float(gs))
        ref = []
        for r, p in fps:
            pm = pk_refine_mp(p, V, Cfun, par, gs)
            assert pk_rank_of(pm, V, Cfun, par, gs) == r
            ref.append((r, pm))
        ref.sort(key=lambda t: mp.im(t[1]))
        for i, (r, pm) in enumerate(ref):
            rows.append(['pkfix', 'pkjump', Vt, str(len(ref)), str(i), str(r),
                         fmt(V * mp.im(pm)), fmt(V * mp.re(pm)), fmt(mp.im(pm))])
        notes.setdefault('pkfix', {})[Vt] = ref
    # K-method crossings of g = g_s on [0.001, 1]
    sw = KSweep(par, model, 20001)
    cr = sw.crossings(gs)
    n10 = sum(1 for c in cr if c['V'] <= 10)
    assert n10 == 0, cr
    rows.append(['kcount', 'pkjump', f17(gs), str(len(cr)), str(n10)])
    for c in cr:
        rows.append(['kcross', 'pkjump', f17(gs), str(c['branch']), str(c['onset']), fmt(c['V']), fmt(c['Om']),
                     fmt(c['k'])])
    gmax = []
    for b in range(2):
        X = sw.X[:, b]
        v = X.real > 0
        gmax.append((float(np.max(X.imag[v] / X.real[v])), float(sw.ks[v][np.argmax(X.imag[v] / X.real[v])]),
                     bool(v.all()), float(sw.ks[~v].max()) if (~v).any() else None))
    notes['kgmax'] = gmax
    notes['kworst'] = sw.worst


# ---------------------------------------------------------------- 3. hump (approx C)
def do_hump3(rows, notes):
    par, gs, model = par_of('hump3')
    sw = KSweep(par, model, 20001)
    cr = sw.crossings(gs)
    for c in cr:
        rows.append(['hump', 'hump3', model, f17(gs), str(c['branch']), str(c['onset']), fmt(c['V']), fmt(c['Om']),
                     fmt(c['k']), str(lib_interval(c['k']))])
    on = [c for c in cr if c['onset']]
    off = [c for c in cr if not c['onset']]
    assert len(on) == 1 and len(off) == 1, cr
    E = HUMP3_EXPECT
    assert abs(on[0]['V'] - mp.mpf(E['onset_V'])) < 6e-11, on[0]['V']
    assert abs(on[0]['k'] - mp.mpf(E['onset_k'])) < 6e-9, on[0]['k']
    assert abs(off[0]['V'] - mp.mpf(E['offset_V'])) < 6e-8, off[0]['V']
    peaks = [t for t in sw.ext[on[0]['branch']] if t[0] == 'max']
    # cross-check with kmethod_ref's own mpmath tracking and crossings (4000 points; the two
    # crossings are 15 of its grid steps apart, so its sign-change search sees both)
    ks = [mp.mpf(1) * (mp.mpf('0.001')) ** (mp.mpf(j) / 3999) for j in range(4000)]
    tX, worst = track(ks, [theo.C_approx(k) for k in ks], par)
    assert worst < 0.2
    cr2 = crossings(ks, tX, theo.C_approx, par, gs)
    assert len(cr2) == len(cr) and all(
        c1['branch'] == c2['branch'] and (c1['onset'] == 1) == (c2['type'] == 'onset')
        and abs(c1['V'] - c2['V']) < mp.mpf(10) ** -20 and abs(c1['k'] - c2['k']) < mp.mpf(10) ** -20
        for c1, c2 in zip(cr, cr2)), (cr, cr2)
    notes['hump3'] = dict(cr=cr, peaks=peaks, worst=sw.worst)


# ---------------------------------------------------------------- 4. humppop
def d2g(sw, b, t):
    with mp.workdps(45):
        h = mp.mpf(10) ** -6
        Xg = sw.Xguess(b, mp.exp(t))
        f = [sw.gX(mp.exp(t + c * h), Xg)[0] for c in (-1, 0, 1)]
        return (f[0] - 2 * f[1] + f[2]) / (h * h)


def hump_candidates(X, ks):
    """Discrete interior maxima of g that drop by > 1.1e-2 max(1, |g_p|) on both
    sides before the next maximum or the end of the range: [(branch, j)]."""
    out = []
    for b in range(2):
        g = X[:, b].imag / X[:, b].real
        mx = [j for j in range(1, len(ks) - 1) if g[j] > g[j - 1] and g[j] >= g[j + 1]]
        for i, j in enumerate(mx):
            lo = mx[i - 1] if i > 0 else 0
            hi = mx[i + 1] if i + 1 < len(mx) else len(ks) - 1
            need = 1.1e-2 * max(1.0, abs(g[j]))
            if g[j] - g[lo:j + 1].min() > need and g[j] - g[j:hi + 1].min() > need:
                out.append((b, j))
    return out


def do_humppop(rows, notes):
    rng = np.random.default_rng(HUMP_SEED)
    ks = kgrid_dbl(4001)
    Cd = {m: C_dbl(m, ks) for m in ('exact', 'approx')}
    secs = []
    tried = 0
    while len(secs) < HUMP_N:
        tried += 1
        model = 'exact' if len(secs) % 2 == 0 else 'approx'
        a = rng.uniform(-0.5, 0.4)
        x = rng.uniform(0.0, 0.6)
        mu = math.exp(rng.uniform(math.log(2), math.log(60)))
        r2u = rng.uniform(0.0, 0.6)
        s = rng.uniform(0.3, 1.5)
        txt = ['%.12g' % a, '%.12g' % (a + x), '%.12g' % mu, None, '%.12g' % s]
        xx = float(txt[1]) - float(txt[0])
        txt[3] = '%.12g' % (xx * xx + 0.05 + r2u)
        pd = tuple(float(t) for t in txt)
        assert pd[3] > (pd[1] - pd[0])**2 + 0.05 and 0 <= pd[1] - pd[0] <= 0.6 + 1e-12
        X, worst = track_dbl(ks, Cd[model], pd)
        if not (X.real > 0).all() or worst >= 0.2:
            continue
        cand = hump_candidates(X, ks)
        if not cand:
            continue
        secs.append((txt, model, cand))
    notes['hump_tried'] = tried
    stats = dict(pairs=0, same_interval=0, min_sep=1e9, unstable=0, rows=0)
    summary = []
    for isec, (txt, model, cand) in enumerate(secs):
        name = 'hp%02d' % isec
        par = tuple(D(t) for t in txt)
        sw = KSweep(par, model, 4001)
        for b, j in cand:
            mx = [t for t in sw.ext[b] if t[0] == 'max' and t[4] == j]
            assert len(mx) == 1, (name, b, j, sw.ext[b])
            _, kp, gp, Xp, _ = mx[0]
            curv = d2g(sw, b, mp.log(kp))        # d^2 g / d (ln k)^2 at the peak
            assert curv < 0
            summary.append('#   %s %-6s branch %d: k_p = %s, g_p = %s, d2g/d(ln k)^2 = %s'
                           % (name, model, b, mp.nstr(kp, 12), mp.nstr(gp, 12), mp.nstr(curv, 4)))
            for dexp in HUMP_DEXP:
                delta = mp.mpf(10) ** -dexp * max(1, abs(gp))
                gs = D(repr(float(gp - delta)))
                dd = gp - gs
                assert dd > 0
                cr = sw.crossings(gs)
                # the two crossings adjacent to the peak: an onset above k_p, an offset below
                above = [c for c in cr if c['branch'] == b and c['k'] > kp]
                below = [c for c in cr if c['branch'] == b and c['k'] < kp]
                assert above and below, (name, dexp)
                con = min(above, key=lambda c: c['k'])
                coff = max(below, key=lambda c: c['k'])
                assert con['onset'] == 1 and coff['onset'] == 0, (name, dexp)
                sep = mp.log(con['k'] / coff['k'])
                assert sep > mp.mpf(10) ** -8, (name, dexp, sep)
                if dexp >= 4:    # parabolic regime: ln-k separation 2 sqrt(2 dd/|g''|)
                    pred = 2 * mp.sqrt(2 * dd / abs(curv))
                    assert abs(sep / pred - 1) < 0.05, (name, dexp, sep, pred)
                stats['pairs'] += 1
                stats['min_sep'] = min(stats['min_sep'], float(sep))
                if lib_interval(con['k']) == lib_interval(coff['k']):
                    stats['same_interval'] += 1
                uns = sw.start_unstable(gs)
                stats['unstable'] += uns
                for i, c in enumerate(cr):
                    rows.append(['humppop', name, model] + txt + [str(b), fmt(kp), fmt(gp), str(dexp), f17(gs),
                                 str(uns), str(len(cr)), str(i), str(c['branch']), str(c['onset']),
                                 fmt(c['V']), fmt(c['Om']), fmt(c['k']), str(lib_interval(c['k']))])
                    stats['rows'] += 1
    notes['humppop'] = (stats, summary, len(secs))


# ---------------------------------------------------------------- 5. coalpop
def vtrack(R):
    """track_dbl's pairing rule, vectorised over a leading axis of cases."""
    out = R.copy()
    for j in range(1, R.shape[1]):
        p, r = out[:, j - 1], R[:, j]
        ds = np.abs(r[:, 0] - p[:, 0]) + np.abs(r[:, 1] - p[:, 1])
        dw = np.abs(r[:, 1] - p[:, 0]) + np.abs(r[:, 0] - p[:, 1])
        sw = dw < ds
        out[sw, j] = r[sw][:, ::-1]
    s0 = out[:, 0, 0].real < out[:, 0, 1].real
    out[s0] = out[s0][:, :, ::-1]
    return out


def near_sep(X, ks, halfwidth):
    """Min relative separation of the roots within halfwidth in ln k of any g = 0
    sign change (np.inf if none); the sign changes [(branch, j)]."""
    sep = np.abs(X[..., 0] - X[..., 1]) / np.maximum(np.abs(X[..., 0]), np.abs(X[..., 1]))
    hw = int(round(halfwidth / (math.log(K_MAX / K_MIN) / (len(ks) - 1))))
    best, ch = np.inf, []
    for b in range(2):
        g = X[:, b].imag
        for j in np.nonzero((g[:-1] * g[1:] < 0) & (X[:-1, b].real > 0))[0]:
            ch.append((b, int(j)))
            best = min(best, sep[max(0, j - hw):j + hw + 1].min())
    return best, ch, sep


def do_coalpop(rows, notes):
    rng = np.random.default_rng(COAL_SEED)
    kc = kgrid_dbl(1001)
    Cc = C_dbl('exact', kc)
    kf = kgrid_dbl(COAL_NGRID)
    Cf = C_dbl('exact', kf)
    k2 = kgrid_dbl(2 * COAL_NGRID - 1)
    C2 = C_dbl('exact', k2)
    sig = np.linspace(0.97, 1.03, 121)
    secs, tried = [], 0
    while len(secs) < COAL_N:
        tried += 1
        a = rng.uniform(-0.5, -0.3)
        x = rng.uniform(0.0, 0.01)
        mu = math.exp(rng.uniform(math.log(150), math.log(400)))
        r2 = rng.uniform(0.1, 0.5)
        tgt = math.exp(rng.uniform(math.log(0.0025), math.log(0.009)))
        R = kroots_dbl(kc[None, :], np.broadcast_to(Cc, (1, len(kc))), (a, a + x, mu, r2, sig[:, None]))
        Xs = vtrack(R)
        near = np.array([near_sep(Xs[i], kc, 0.5)[0] for i in range(len(sig))])
        idx = np.nonzero((near[:-1] - tgt) * (near[1:] - tgt) < 0)[0]
        if len(idx) == 0:
            continue
        i = int(idx[rng.integers(len(idx))])
        s = sig[i] + (sig[i + 1] - sig[i]) * (tgt - near[i]) / (near[i + 1] - near[i])
        txt = ['%.12g' % a, '%.12g' % (a + x), '%.12g' % mu, '%.12g' % r2, '%.9g' % s]
        pd = tuple(float(t) for t in txt)
        if not (0.97 <= pd[4] <= 1.03 and 0 <= pd[1] - pd[0] <= 0.01):
            continue
        X, worst = track_dbl(kf, Cf, pd)
        if not (X.real > 0).all() or worst >= 0.2:
            continue
        ns, ch, sep = near_sep(X, kf, 0.5)
        if not (0.002 <= ns <= 0.01):
            continue
        secs.append((txt, X, worst, ns, sep))
    notes['coal_tried'] = tried
    summary = []
    for isec, (txt, Xd, worst, ns, sepd) in enumerate(secs):
        name = 'cp%02d' % isec
        par = tuple(D(t) for t in txt)
        sw = KSweep(par, 'exact', COAL_NGRID)
        assert np.array_equal(sw.X, Xd)
        # an independent labelling: linear prediction on a grid twice as fine
        X2, worst2 = track_dbl(k2, C2, tuple(float(t) for t in txt), predict=True)
        assert worst2 < 0.2
        cr = sw.crossings(0)
        assert cr, name
        uns = sw.start_unstable(0)
        jmin = int(np.argmin(sepd))
        for i, c in enumerate(cr):
            b = c['branch']
            # the label from the second tracking at the nearest of its grid points
            j2 = int(np.argmin(np.abs(np.log(k2) - float(mp.log(c['k'])))))
            other = X2[j2, 1 - b]
            assert abs(X2[j2, b] - complex(c['X'])) < abs(other - complex(c['X'])), (name, 'labels disagree')
            Xo, r = branch_root(c['k'], sw.Cfun, par, complex(other))
            assert r < 0.2
            sc = rel_sep(c['X'], Xo)
            rows.append(['coalpop', name] + txt + [fmt(ns, 6), str(uns), str(len(cr)), str(i), str(b),
                                                   str(c['onset']), fmt(c['V']), fmt(c['Om']), fmt(c['k']),
                                                   fmt(sc, 6)])
        summary.append('#   %s  min separation near a crossing %.4f %%, overall %.4f %% at k = %.4g; '
                       'continuity worst ratio %.3f (2x grid with prediction %.3f); crossings %s'
                       % (name, 100 * ns, 100 * sepd[jmin], kf[jmin], worst, worst2,
                          ', '.join('b%d %s k=%.4g' % (c['branch'], 'on' if c['onset'] else 'off', float(c['k']))
                                    for c in cr)))
    notes['coalpop'] = (summary, len(secs))


# ---------------------------------------------------------------- 6. pkhump
def pk_cell(V):
    """floor((V - 0.05)/0.04975): the cell [V_c, V_(c+1)] of the p-k default speed grid holding V."""
    return int(mp.floor((mp.mpf(V) - mp.mpf('0.05')) / PKV_STEP))


def vtrack_worst(R):
    """vtrack, plus each case's worst pairing ratio (track_dbl's rule)."""
    out = R.copy()
    worst = np.zeros(R.shape[0])
    for j in range(1, R.shape[1]):
        p, r = out[:, j - 1], R[:, j]
        ds = np.abs(r[:, 0] - p[:, 0]) + np.abs(r[:, 1] - p[:, 1])
        dw = np.abs(r[:, 1] - p[:, 0]) + np.abs(r[:, 0] - p[:, 1])
        sw = dw < ds
        out[sw, j] = r[sw][:, ::-1]
        worst = np.maximum(worst, np.minimum(ds, dw) / np.maximum(ds, dw))
    s0 = out[:, 0, 0].real < out[:, 0, 1].real
    out[s0] = out[s0][:, :, ::-1]
    return out, worst


def gvals(X, ks):
    """g and V on a tracked grid, nan where Re X <= 0 (no real frequency)."""
    v = X.real > 0
    Re = np.where(v, X.real, 1.0)
    G = np.where(v, X.imag / Re, np.nan)
    V = np.where(v, 1 / np.sqrt(Re) / ks[:, None], np.nan)
    return G, V


def pkh_humps(G):
    """Discrete interior maxima of g on each branch that drop by > PKH_DROP max(1, |g_p|) on both
    sides before the next maximum, the end of the range or a stretch without real frequency."""
    out = []
    n = G.shape[0]
    for b in range(2):
        g = G[:, b]
        mx = [j for j in range(1, n - 1) if g[j] > g[j - 1] and g[j] >= g[j + 1]]
        for i, j in enumerate(mx):
            lo = mx[i - 1] if i > 0 else 0
            hi = mx[i + 1] if i + 1 < len(mx) else n - 1
            L, H = g[lo:j + 1], g[j:hi + 1]
            nl, nh = np.nonzero(np.isnan(L))[0], np.nonzero(np.isnan(H))[0]
            L = L[nl[-1] + 1:] if len(nl) else L
            H = H[:nh[0]] if len(nh) else H
            need = PKH_DROP * max(1.0, abs(g[j]))
            if g[j] - L.min() > need and g[j] - H.min() > need:
                out.append((b, j))
    return out


def pkh_screen(model, pd, ks, X, dlist):
    """Double-precision screen of one section tracked on ks: for each clear hump with g_p >= PKH_GMIN
    and each d in dlist, g_s = g_p (1 - 10^-d); the case is kept when both branches start stable at
    k_max, the onset/offset pair (brentq about the peak) has 0.05 < V_on < V_off < 10 in one cell of the
    p-k default speed grid, and no other crossing (grid sign change) or other maximum above g_s comes
    near or below it in speed.  [(b, j, k_p, g_p, {d: (V_on, V_off, ln k_on, ln k_off)})]"""
    G, V = gvals(X, ks)
    lks = np.log(ks)
    dlk = lks[0] - lks[1]
    valid = X.real > 0

    def Xat(lk, Xr):
        k = math.exp(lk)
        r = kroots_dbl(np.array([k]), C_dbl(model, np.array([k])), pd)[0]
        return r[int(np.argmin(np.abs(r - Xr)))]
    allmax = [(b, j) for b in range(2) for j in range(1, len(ks) - 1)
              if G[j, b] > G[j - 1, b] and G[j, b] >= G[j + 1, b]]
    out = []
    for b, j in pkh_humps(G):
        if not G[j, b] >= 0.5 * PKH_GMIN:
            continue
        Xr = X[j, b]
        o = minimize_scalar(lambda lk: -(lambda Z: Z.imag / Z.real)(Xat(lk, Xr)),
                            bracket=(lks[j + 1], lks[j], lks[j - 1]), tol=1e-12)
        lkp, gp = float(o.x), -float(o.fun)
        if not (lks[j + 1] < lkp < lks[j - 1] and gp >= PKH_GMIN):
            continue
        fits = {}
        for d in dlist:
            gs = gp * (1 - 10.0 ** -d)
            if not (G[0] < gs).all():
                continue
            # a crossing hidden next to a stretch without real frequency is not handled by KSweep
            f = np.where(valid, X.imag - gs * X.real, np.nan)
            edge = valid & ~np.vstack([valid[1:], valid[-1:]]) | valid & ~np.vstack([valid[:1], valid[:-1]])
            if ((f > 0) != (X.imag > 0))[edge].any():
                continue

            def F(lk):
                Z = Xat(lk, Xr)
                return Z.imag - gs * Z.real
            ends = []
            for sgn in (1, -1):      # onset above k_p (sgn = +1), offset below
                lo_, step = lkp, 1e-7
                while True:
                    hi_ = lo_ + sgn * step
                    if not (lks[-1] <= hi_ <= 0.0) or abs(hi_ - lkp) > 3 * dlk:
                        hi_ = None
                        break
                    if F(hi_) < 0:
                        break
                    lo_, step = hi_, 2 * step
                if hi_ is None:
                    break
                ends.append(brentq(F, min(lo_, hi_), max(lo_, hi_), xtol=1e-15, rtol=1e-15))
            if len(ends) < 2:
                continue
            Von, Voff = [1 / math.sqrt(Xat(t, Xr).real) / math.exp(t) for t in ends]
            if not (PKV_MIN < Von < Voff < PKV_MAX):
                continue
            if math.floor((Von - PKV_MIN) / float(PKV_STEP)) != math.floor((Voff - PKV_MIN) / float(PKV_STEP)):
                continue
            low = True
            for bb in range(2):
                for jj in np.nonzero(f[:-1, bb] * f[1:, bb] < 0)[0]:
                    if bb == b and abs(jj - j) <= 2:
                        continue
                    if min(V[jj, bb], V[jj + 1, bb]) <= Voff * 1.001:
                        low = False
            for b2, j2 in allmax:
                if (b2, j2) != (b, j) and G[j2, b2] > gs - 1e-2 * abs(gs) and V[j2, b2] <= Voff * 1.05:
                    low = False
            if low:
                fits[d] = (Von, Voff, ends[0], ends[1])
        if fits:
            out.append((b, j, math.exp(lkp), gp, fits))
    return out


def pkh_verify(txt, model, b, kp_d, d, fit):
    """The case in mpmath: KSweep on PKH_NGRID points, the peak refined, g_s = the double nearest
    g_p (1 - 10^-d), every crossing.  None when a condition fails, else the case."""
    par = tuple(D(t) for t in txt)
    sw = KSweep(par, model, PKH_NGRID)
    mx = [t for t in sw.ext[b] if t[0] == 'max' and abs(mp.log(t[1] / kp_d)) < 1e-6]
    if len(mx) != 1:
        return None
    _, kp, gp, Xp, _ = mx[0]
    gs = D(repr(float(gp * (1 - mp.mpf(10) ** -d))))
    dd = gp - gs
    if not (gs > 0 and dd > 0):
        return None
    cr = sw.crossings(gs)
    if len(cr) < 2:
        return None
    con, coff = cr[0], cr[1]
    if not (con['branch'] == b and con['onset'] == 1 and con['k'] > kp
            and coff['branch'] == b and coff['onset'] == 0 and coff['k'] < kp):
        return None
    # the double screen found the same pair
    if abs(con['V'] / fit[0] - 1) > 1e-9 or abs(coff['V'] / fit[1] - 1) > 1e-9:
        return None
    cell = pk_cell(con['V'])
    if not (PKV_MIN < con['V'] < PKV_MAX and pk_cell(coff['V']) == cell and 0 <= cell < PKV_N):
        return None
    # clear of both ends of the cell, on the decimal and on the double speed grid
    Vg = speeds(PKV_N + 1)
    lo_c, hi_c = mp.mpf('0.05') + cell * PKV_STEP, mp.mpf('0.05') + (cell + 1) * PKV_STEP
    if not (min(con['V'] - lo_c, con['V'] - mp.mpf(Vg[cell]), hi_c - coff['V'], mp.mpf(Vg[cell + 1]) - coff['V'])
            > 1e-9):
        return None
    if len(cr) > 2 and not cr[2]['V'] - coff['V'] > 1e-6:
        return None
    # both branches stable at k_max (mpmath roots at k = 1)
    for bb in range(2):
        X1, r = branch_root(mp.mpf(1), sw.Cfun, par, complex(sw.X[0, bb]))
        assert r < 0.2
        if not (X1.real > 0 and X1.imag / X1.real < gs):
            return None
    assert sw.start_unstable(gs) == 0
    # the pair agrees with the parabola about the peak
    curv = d2g(sw, b, mp.log(kp))
    sep = mp.log(con['k'] / coff['k'])
    pred = 2 * mp.sqrt(2 * dd / abs(curv))
    assert curv < 0 and sep > 0 and abs(sep / pred - 1) < 0.05, (txt, d, sep, pred)
    pkh_check_fine(txt, model, cr, gs)
    pkc = pkh_check_pk(par, model, gs, con, coff, Vg[cell], Vg[cell + 1])
    return dict(txt=txt, model=model, b=b, kp=kp, gp=gp, d=d, gs=gs, cr=cr, cell=cell, sep=sep, curv=curv,
                worst=sw.worst, width=(coff['V'] - con['V']) / PKV_STEP, pk=pkc)


def pkh_check_fine(txt, model, cr, gs):
    """Completeness, independently of the extrema: on a 10x finer double grid the sign changes of
    Im X - g_s Re X (Re X > 0 at both ends) are exactly the grid intervals holding an odd number of
    the crossings of that branch (a pair inside one interval cancels)."""
    pd = tuple(float(t) for t in txt)
    kf = kgrid_dbl(10 * (PKH_NGRID - 1) + 1)
    X, worst = track_dbl(kf, C_dbl(model, kf), pd)
    assert worst < 0.2
    lkf = np.log(kf)
    dl = (lkf[0] - lkf[-1]) / (len(kf) - 1)
    for b in range(2):
        f = X[:, b].imag - float(gs) * X[:, b].real
        v = X[:, b].real > 0
        seen = set(int(j) for j in np.nonzero((f[:-1] * f[1:] < 0) & v[:-1] & v[1:])[0])
        cnt = {}
        for c in cr:
            if c['branch'] == b:
                j = min(int((lkf[0] - float(mp.log(c['k']))) / dl), len(kf) - 2)
                while kf[j + 1] > c['k']:
                    j += 1
                while kf[j] < c['k']:
                    j -= 1
                cnt[j] = cnt.get(j, 0) + 1
        assert seen == set(j for j, n_ in cnt.items() if n_ % 2), (txt, b, sorted(seen), cnt)


def pkh_check_pk(par, model, gs, con, coff, Vlo, Vhi):
    """The same pair seen by the p-k determinant: at V_on and V_off, p = i k is a fixed point
    (Gamma = 0); halfway between them the hump mode's fixed point is unstable (Gamma > 0); at the two
    default-grid speeds V_cell, V_(cell+1) that bracket the pair, every fixed point (the from-scratch
    scan of pk_all_fixed_points) is stable.  Returns (Gamma halfway, largest Gamma at the two speeds)."""
    Cfun = theo.C_MODELS[model]
    pd = tuple(float(v) for v in par)
    for c in (con, coff):
        d, sc = pk_det_mp(mp.mpc(0, c['k']), c['V'], Cfun, par, gs)
        assert abs(d) < mp.mpf(10) ** -22 * sc, ('K crossing is no p-k fixed point', c['V'], abs(d) / sc)
    Vm = (con['V'] + coff['V']) / 2
    km = (con['k'] + coff['k']) / 2
    p = pk_newton_dbl(complex(0, float(km)), float(Vm), model, pd, float(gs))
    assert p is not None
    pm = pk_refine_mp(p, Vm, Cfun, par, gs)
    assert con['k'] > mp.im(pm) > coff['k'] and mp.re(pm) > 0, ('hump mode not unstable halfway', pm)
    worst = -mp.inf
    for Vg in (Vlo, Vhi):
        fps = pk_all_fixed_points(Vg, model, pd, float(gs))
        assert fps
        for r, q in fps:
            qm = pk_refine_mp(q, mp.mpf(Vg), Cfun, par, gs)
            assert mp.re(qm) < 0, ('unstable p-k fixed point at a grid speed', Vg, qm)
            worst = max(worst, mp.re(qm) * Vg)
    return Vm * mp.re(pm), worst


def do_pkhump(rows, notes):
    rng = np.random.default_rng(PKH_SEED)
    ks = kgrid_dbl(PKH_SCREEN_N)
    Cd = {m: C_dbl(m, ks) for m in ('exact', 'approx')}
    left = dict(PKH_QUOTA)
    cases, drawn, screened, rejected = [], 0, 0, 0
    for ib in range(PKH_MAXBATCH):
        if not any(left.values()):
            break
        B = PKH_BATCH
        a = rng.uniform(-0.9, -0.5, B)
        x = rng.uniform(0.0, 0.6, B)
        mu = np.exp(rng.uniform(math.log(2), math.log(60), B))
        r2u = rng.uniform(0.0, 0.6, B)
        s = rng.uniform(0.3, 1.6, B)
        txts, pds = [], []
        for i in range(B):
            t = ['%.12g' % a[i], '%.12g' % (a[i] + x[i]), '%.12g' % mu[i], None, '%.12g' % s[i]]
            xx = float(t[1]) - float(t[0])
            t[3] = '%.12g' % (xx * xx + 0.05 + r2u[i])
            pd = tuple(float(v) for v in t)
            assert -0.9 <= pd[0] <= -0.5 and 1 + 2 * pd[0] <= 0 and pd[3] > (pd[1] - pd[0])**2 + 0.05
            txts.append(t)
            pds.append(pd)
        drawn += B
        # tracking of the whole batch at once (exact C for even, approx for odd draws)
        keep = [False] * B
        for m, par0 in (('exact', 0), ('approx', 1)):
            idx = np.arange(par0, B, 2)
            P = tuple(np.array([pds[i][q] for i in idx])[:, None] for q in range(5))
            Xs, worst = vtrack_worst(kroots_dbl(ks[None, :], np.broadcast_to(Cd[m], (len(idx), len(ks))), P))
            G, V = gvals(Xs, ks)
            with np.errstate(invalid='ignore'):
                pk = ((G[:, 1:-1] > G[:, :-2]) & (G[:, 1:-1] >= G[:, 2:]) & (G[:, 1:-1] > 0.5 * PKH_GMIN)
                      & (V[:, 1:-1] < PKV_MAX)).any(axis=(1, 2))
            ok = pk & (worst < 0.2) & (Xs[:, 0].real > 0).all(axis=1)
            for n_, i in enumerate(idx):
                keep[i] = bool(ok[n_])
        for i in range(B):
            model = 'exact' if i % 2 == 0 else 'approx'
            if not keep[i] or not any(left.get((d, model)) for d in PKH_D):
                continue
            screened += 1
            X, worst = track_dbl(ks, Cd[model], pds[i])
            if worst >= 0.2:     # the batch prefilter agrees only to rounding
                continue
            done = False
            for b, j, kp_d, gp_d, fits in pkh_screen(model, pds[i], ks, X, [d for d in PKH_D if left.get((d, model))]):
                for d in sorted(fits):
                    c = pkh_verify(txts[i], model, b, kp_d, d, fits[d])
                    if c is None:
                        rejected += 1
                        continue
                    c['draw'] = drawn - B + i
                    cases.append(c)
                    left[(d, model)] -= 1
                    done = True
                    break
                if done:
                    break
    assert not any(left.values()), ('pkhump quotas not filled', left)
    summary = []
    for ic, c in enumerate(cases):
        name = 'ph%02d' % ic
        c['name'] = name
        cr = c['cr']
        for i, r in enumerate(cr):
            rows.append(['pkhump', name, c['model']] + c['txt'] + [f17(c['gs']), str(len(cr)), str(i),
                         str(r['branch']), str(r['onset']), fmt(r['V']), fmt(r['Om']), fmt(r['k']),
                         str(pk_cell(r['V']))])
        summary.append('#   %s %-6s draw %5d, d = %d, branch %d: k_p = %s, g_p = %s, g_p - g_s = %s, %d crossings;'
                       % (name, c['model'], c['draw'], c['d'], c['b'], mp.nstr(c['kp'], 10), mp.nstr(c['gp'], 10),
                          mp.nstr(c['gp'] - c['gs'], 4), len(cr)))
        summary.append('#        V_on = %s, V_off - V_on = %.4f cells (cell %d), ln k separation %.3g;'
                       ' p-k Gamma halfway %.3g, at V_cell and V_(cell+1) <= %.3g'
                       % (mp.nstr(cr[0]['V'], 10), float(c['width']), c['cell'], float(c['sep']), float(c['pk'][0]),
                          float(c['pk'][1])))
    notes['pkhump'] = dict(cases=cases, summary=summary, drawn=drawn, screened=screened, rejected=rejected)


# ---------------------------------------------------------------- 2. pktable
def do_pktables(rows, notes):
    # this file's p-k determinant against pk_ref.det_coeffs (the exercise section, g_s = 0)
    ex = tuple(mp.mpf(v) for v in ('-0.2', '-0.1', '20', '0.24', '0.4'))
    for V, k in (('2', '0.3'), ('0.7', '1.3'), ('2.18', '0.02')):
        c1 = pk_c_mp(mp.mpf(V), mp.mpf(k), theo.C_exact, ex, 0)
        c2 = pk_ref.det_coeffs(mp.mpf(V), mp.mpf(k), theo.C_exact)
        assert all(abs(u - v) < mp.mpf(10) ** -25 * (abs(v) + 1) for u, v in zip(c1, c2)), (c1, c2)
    out = {}
    for name, n in (('pk2a', 200), ('pk2b', 11), ('pkjump', 200)):
        par, gs, model = par_of(name)
        Vl = speeds(n)
        trows, folds, starts, nfix = pk_table_case(name, par, model, gs, Vl)
        for r in trows:
            p = r['p']
            V = mp.mpf(r['V'])
            vals = ['nan'] * 3 if p is None else [fmt(V * mp.im(p)), fmt(V * mp.re(p)), fmt(mp.im(p))]
            rows.append(['pktable', name, model, f17(gs), str(n), str(r['j']), f17(r['V']), str(r['mode']),
                         str(r['flag']), str(r['rank']), str(r['nrank']), str(nfix[r['j']])] + vals)
        for m, (Vf, pf) in sorted(folds.items()):
            rows.append(['pkfold', name, model, f17(gs), str(m), fmt(Vf), fmt(Vf * mp.im(pf)), fmt(Vf * mp.re(pf)),
                         fmt(mp.im(pf))])
        out[name] = dict(rows=trows, folds=folds, starts=starts, nfix=nfix, n=n, par=par, gs=gs, model=model)
    # the issue's numbers
    for name, (Vt, pairs) in ISSUE_PK.items():
        d = out[name]
        V = float(Vt)
        got = [r for r in d['rows'] if abs(r['V'] - V) < 1e-12]
        assert len(got) == 2, (name, Vt)
        order = []
        for om_t, ga_t in pairs:
            nd = max(len(om_t.split('.')[1]), len(ga_t.split('.')[1]))
            hit = [r for r in got if abs(mp.mpf(V) * mp.im(r['p']) - mp.mpf(om_t)) < 0.51 * mp.mpf(10) ** -nd
                   and abs(mp.mpf(V) * mp.re(r['p']) - mp.mpf(ga_t)) < 0.51 * mp.mpf(10) ** -nd]
            assert len(hit) == 1, (name, om_t, ga_t, got)
            order.append(hit[0]['mode'])
        d['issue_order'] = order
    notes['pk'] = out


# ----------------------------------------------------------------------------
def header(notes):
    n = notes
    H = [
        '# generated by %s (python3 + mpmath %s, mp.dps = %d; numpy %s for tracking only)'
        % (SCRIPT, mp.__version__, mp.mp.dps, np.__version__),
        '# equations and notation: %s; written from them, not from the library code.' % EQREF,
        '# Theodorsen C(k): exact = H1/(H1 + i H0), H_n = J_n - i Y_n (mpmath besselj/bessely);',
        '#   approx = (0.01365 + 0.2808 i k - k^2/2)/(0.01365 + 0.3455 i k - k^2)',
        '# Inputs: every section parameter and g_s is the double nearest its printed decimal, and the',
        '#   reference is computed for exactly that binary value (what a C test reads with strtod/sscanf).',
        '#   Numbers have 20 significant digits (fewer where marked); a p-k or K-method root is refined with',
        '#   mpmath findroot until |residual| < 1e-25 relative (asserted).',
        '#',
        '# K-METHOD. Quadratic in X = (w_alpha/w)^2 (1 + i g), x = e - a, s = sigma:',
        '#   mu^2 s^2 r2 X^2 - [mu s^2 (mu r2 + m_a) + mu r2 (mu + l_h)] X + (mu + l_h)(mu r2 + m_a) - (mu x + l_a)(mu x + m_h) = 0',
        '#   Omega = 1/sqrt(Re X), g = Im X/Re X, V = Omega/k (Re X > 0). k from k_max = 1 down to k_min = 0.001.',
        '#   Branch 0 = lower Omega at k_max, then both followed by continuity (pairing minimising |dX0| + |dX1|,',
        '#   the rule of kmethod_ref.track; its worst ratio min/max of the two pairings is asserted < 0.2).',
        '#   Crossings: zeros of Im X - g_s Re X. Tracking in double on a log grid; every interior extremum of g',
        '#   on a branch is located in mpmath (findroot on dg/d ln k), so g is monotone between consecutive nodes',
        '#   (grid points and extrema) and every zero is bracketed, even two in one grid interval; each zero is',
        '#   refined by findroot (illinois, bracketed). onset = 1: g - g_s goes from < 0 to > 0 as k decreases;',
        '#   onset = 0: the reverse (offset). Crossings are sorted by V.',
        '#   interval = j of the library\'s default grid interval [k_(j+1), k_j], k_j = (0.001)^(j/200), j = 0..199.',
        '#',
        '# P-K. det[p^2 M + K (1 + i g_s)/V^2 - k^2 A(k)] = 0, k = Im p, M = mu [[1, x], [x, r2]],',
        '#   K = mu diag(sigma^2, r2), A = [[l_h, l_a], [m_h, m_a]]; quadratic in P = p^2, p = sqrt(P) with Im p > 0.',
        '#   A fixed point: det = 0 with k = Im p exactly. Omega = V Im p, Gamma = V Re p (s/w_alpha = p V).',
        '#   rank of a fixed point = 0 if it is the root of lower Im p of the quadratic at its own k, else 1.',
        '#   Per-speed check: all fixed points at a speed are found from scratch as the zeros of Im p_r(k) - k',
        '#   (r = 0, 1) on a log scan of k in [1e-13, 1e4] (5000 points, brentq), independent of any continuity.',
        '#',
    ]
    # --- pkjump
    VD, Vs, Gs = n['VD'], n['Vstar'], n['Gstar']
    a, e, mu, r2, s, gs, model = SEC['pkjump']
    H += [
        '# 1. PKJUMP  a = %s, e = %s, mu = %s, r2 = %s, sigma = %s, g_s = %s, exact C.' % (a, e, mu, r2, s, gs),
        '#   (x = e - a = -0.12: centre of mass ahead of the elastic axis.)',
        '#   Static divergence V_D = sqrt(mu r2/(1 + 2a)) = %s. lim_{k->0} k^2 A(k) = [[0, -2], [0, 1 + 2a]]' % fmt(VD),
        '#   (checked on the coefficients at k = 1e-24), so the p = 0 condition is det[K/V^2 + [[0, 2], [0, -(1 + 2a)]]] = 0:',
        '#   it holds at V_D to rounding with g_s = 0, and the real root P = p^2 of the k = 0 quadratic changes',
        '#   sign there (asserted at V_D (1 -+ 1e-6)). With the given g_s the stiffness is complex, the same',
        '#   determinant at V_D is %s (relative) and no real root passes through p = 0.' % mp.nstr(n['detg'], 6),
        '#   With g_s a real pair p = +-gamma (k = 0) exists only where c0 + c1 q + c2 q^2 = 0 (both parts) for real',
        '#   q = p^2 at k = 0: V* = %s, gamma* = %s; above V* the pair moves to k > 0, and the' % (fmt(Vs), fmt(Gs / Vs)),
        '#   + one is an unstable aperiodic fixed point (Gamma = %s at V*, a jump from no root at all).' % mp.nstr(Gs, 12),
        '#   The from-scratch fixed-point scan on 200 speeds in [0.05, 10] (plus V* (1 - 1e-4), V* (1 + 1e-3)) finds',
        '#   every fixed point stable below V* and an unstable one at every speed above (asserted).',
        '#   So the first instability of this p-k model is V* = %s (aperiodic, Gamma jumps to +%s);' % (mp.nstr(Vs, 12), mp.nstr(Gs, 6)),
        '#   with g_s = 0 it would be the divergence V_D = %s. No K-method crossing of g = g_s exists for k in' % mp.nstr(VD, 12),
        '#   [0.001, 1] at any speed (kcount row); max g: branch 0 %.5g (at k = %.3g), branch 1 %.5g (Re X <= 0 for'
        % (n['kgmax'][0][0], n['kgmax'][0][1], n['kgmax'][1][0]),
        '#   k < %.5g: no real frequency there). 20001-point K grid, worst continuity ratio %.2g.'
        % (n['kgmax'][1][3], n['kworst']),
        '#   The reproducer\'s point V = %s, k = %s is within %s in k of the unstable aperiodic fixed point'
        % (PKJUMP_V, PKJUMP_K, mp.nstr(abs(mp.im(n['pkroot'][0]) / D(PKJUMP_V) - D(PKJUMP_K)), 3)),
        '#   (pkroot rows; decay +0.946 is that root, not a neutral one). At that speed the oscillatory mode it',
        '#   left still exists (pkfix rows: Omega %s, Gamma %s, k %s); that mode merges with a second'
        % tuple(mp.nstr(v, 4) for v in (D(PKJUMP_V) * mp.im(n['pkfix'][PKJUMP_V][2][1]),
                                        D(PKJUMP_V) * mp.re(n['pkfix'][PKJUMP_V][2][1]),
                                        mp.im(n['pkfix'][PKJUMP_V][2][1]))),
        '#   stable fixed point and stops existing at the fold V_f (pkfold row); at V = 10 only two fixed points remain.',
        '#',
    ]
    # --- pktables
    pk = n['pk']
    H += ['# 2. PKTABLE  p-k modes followed by continuity in V; speeds V_j = 0.05 + j (10 - 0.05)/(n - 1), j = 0..n-1,',
          '#   computed in double exactly so (column 7 prints the double). Mode i at V_0 = 0.05 is the fixed point of',
          '#   rank i there (each rank has exactly one fixed point at V_0, asserted, so starting at the wind-off',
          '#   frequency and iterating reaches it however the iteration selects roots once it converges; mode 0 is',
          '#   the lower frequency at v_min). It is then followed in double on a grid of step 1e-3 (halved down to',
          '#   1e-10 where the Newton step is not accepted; the sign of the 2x2 Jacobian must not change, so a mode',
          '#   never jumps to the other half of a fold); each table value is refined in mpmath and asserted to be',
          '#   one of the per-speed fixed points found from scratch. A mode whose fixed point merges with another',
          '#   (a fold: V(k) along the curve has a maximum, located by findroot on dW/dk, W = 1/V^2) does not exist',
          '#   beyond it: flag = 1, rank = nrank = -1, Omega = Gamma = k = nan.']
    for name in ('pk2a', 'pk2b', 'pkjump'):
        d = pk[name]
        a, e, mu, r2, s, gs, model = SEC[name]
        wo = windoff(d['par'])
        H.append('#   %-6s a = %s, e = %s, mu = %s, r2 = %s, sigma = %s, g_s = %s, exact C, n = %d speeds.'
                 % (name, a, e, mu, r2, s, gs, d['n']))
        st = d['starts']
        H.append('#          wind-off frequencies %s, %s; modes at V_0: Omega = %s, %s; fixed points per speed: %s to %s'
                 % (mp.nstr(wo[0], 8), mp.nstr(wo[1], 8), '%.7g' % (0.05 * st[0].imag), '%.7g' % (0.05 * st[1].imag),
                    min(d['nfix']), max(d['nfix'])))
        swaps = [r for r in d['rows'] if r['flag'] == 0 and r['rank'] != r['mode']]
        if swaps:
            H.append('#          mode and frequency rank differ from V = %s on (rows with rank != mode).'
                     % ('%.6g' % min(r['V'] for r in swaps)))
        amb = [r for r in d['rows'] if r['nrank'] > 1]
        if amb:
            H.append('#          nrank > 1 from V = %.6g: the per-speed fixed point of that rank is not unique there.'
                     % min(r['V'] for r in amb))
        for m, (Vf, pf) in d['folds'].items():
            H.append('#          FOLD: mode %d stops existing at V_f = %s (Omega %s, Gamma %s, k %s); flag = 1 beyond.'
                     % (m, mp.nstr(Vf, 15), mp.nstr(Vf * mp.im(pf), 8), mp.nstr(Vf * mp.re(pf), 8), mp.nstr(mp.im(pf), 8)))
        if not d['folds']:
            H.append('#          no fold: both modes exist over the whole range.')
        if name in ISSUE_PK:
            Vt, pairs = ISSUE_PK[name]
            H.append('#          issue check at V = %s: %s reproduced (to the printed digits); the issue lists them as modes %s in'
                     ' this file\'s labels.' % (Vt, ', '.join('(%s, %s)' % t for t in pairs),
                                                ', '.join(str(o) for o in d['issue_order'])))
    H.append('#')
    # --- hump3
    h3 = n['hump3']
    a, e, mu, r2, s, gs, model = SEC['hump3']
    pk3 = h3['peaks'][0]
    H += ['# 3. HUMP  a = %s, e = %s, mu = %s, r2 = %s, sigma = %s, g_s = %s, approx C; 20001-point grid.'
          % (a, e, mu, r2, s, gs),
          '#   peak of branch 1: k_p = %s, g_p = %s (g_p - g_s = %s). Expected onset V = %s, k = %s and offset'
          % (mp.nstr(pk3[1], 15), mp.nstr(pk3[2], 15), mp.nstr(pk3[2] - D(gs), 6), HUMP3_EXPECT['onset_V'],
             HUMP3_EXPECT['onset_k']),
          '#   V = %s: reproduced (asserted). Both lie in interval %d of the default grid. The same two crossings'
          % (HUMP3_EXPECT['offset_V'], lib_interval(h3['cr'][0]['k'])),
          '#   come out of kmethod_ref.track/crossings (mpmath, 4000 points) to < 1e-20 (asserted).',
          '#']
    # --- humppop
    stats, summary, nsec = n['humppop']
    H += ['# 4. HUMPPOP  %d sections (numpy default_rng(%d); %d drawn): a U[-0.5, 0.4], x = e - a U[0, 0.6],'
          % (nsec, HUMP_SEED, n['hump_tried']),
          '#   mu log-uniform [2, 60], r2 = x^2 + 0.05 + U[0, 0.6], sigma U[0.3, 1.5], each rounded to 12 digits (as printed);',
          '#   C exact for even, approx for odd section numbers. Kept: Re X > 0 on both branches over all of',
          '#   [0.001, 1] (no gaps without real frequency) and at least one interior maximum of g on a branch that',
          '#   drops by more than 1.1e-2 max(1, |g_p|) on both sides (so even the widest pair is a pair).',
          '#   For every such peak (k_p, g_p; findroot on dg/d ln k, 4001-point tracking grid) and d = 2..7:',
          '#   g_s = the double nearest g_p - 10^-d max(1, |g_p|); every crossing of g = g_s (both branches).',
          '#   Asserted: an onset just above k_p and an offset just below it, ln(k_on/k_off) > 1e-8, and for d >= 4',
          '#   within 5 %% of the parabola\'s 2 sqrt(2 (g_p - g_s)/|d2g/d(ln k)^2|). %d pairs; the closest are %.3g apart'
          % (stats['pairs'], stats['min_sep']),
          '#   in ln k; %d pairs have onset and offset in one interval of the library\'s default 200-interval grid;'
          % stats['same_interval'],
          '#   %d (section, g_s) start unstable at k_max (unstable_at_kmax = 1: the library reports EUNSTABLE).'
          % stats['unstable'],
          '#   Peaks:'] + summary + ['#']
    # --- coalpop
    csum, ncs = n['coalpop']
    H += ['# 5. COALPOP  %d sections (numpy default_rng(%d); %d drawn), exact C, g_s = 0: a U[-0.5, -0.3],'
          % (ncs, COAL_SEED, n['coal_tried']),
          '#   x U[0, 0.01], mu log-uniform [150, 400], r2 U[0.1, 0.5]; sigma in [0.97, 1.03] is then chosen (a scan',
          '#   of 121 values on a 1001-point grid, interpolated, 9 digits) so that the closest approach of the two',
          '#   roots within 0.5 in ln k of a crossing, min |X0 - X1|/max(|X0|, |X1|), is a target drawn log-uniform',
          '#   in [0.25 %, 0.9 %]; kept if on the 20001-point grid it lies in [0.2 %, 1 %] and Re X > 0 throughout.',
          '#   (In an exploratory scan, not repeated here, no sigma in [0.97, 1.03] gave roots within 1.1 % near a',
          '#   crossing for a > -0.3 or mu < 150. At a crossing the other root is damped, so the roots stay some',
          '#   3 to 8 % apart there (sep_at_crossing); the close approach lies before the crossing in the sweep,',
          '#   at higher k, and the branch that flutters changes with sigma around it.)',
          '#   Tracking on %d points (worst ratio asserted < 0.2); the label of every crossing is confirmed by an' % COAL_NGRID,
          '#   independent tracking (linear prediction, %d points).' % (2 * COAL_NGRID - 1)] + csum + ['#']
    # --- pkhump
    ph = n['pkhump']
    H += ['# 6. PKHUMP  %d cases (numpy default_rng(%d); %d sections drawn in batches of %d, %d screened in double,'
          % (len(ph['cases']), PKH_SEED, ph['drawn'], PKH_BATCH, ph['screened']),
          '#   %d (section, d) candidates of the screen rejected by the mpmath check). Hump modes with the elastic axis at'
          % ph['rejected'],
          '#   or ahead of the quarter chord (1 + 2a <= 0: no static divergence) whose onset and offset both lie in one cell',
          '#   of the p-k default speed grid V_j = 0.05 + j (10 - 0.05)/200, j = 0..200 (cell width 0.04975).',
          '#   Draws: a U[-0.9, -0.5], x = e - a U[0, 0.6], mu log-uniform [2, 60], r2 = x^2 + 0.05 + U[0, 0.6],',
          '#   sigma U[0.3, 1.6], each rounded to 12 digits (as printed); C exact for even, approx for odd draws.',
          '#   A hump: a discrete maximum of g on a branch (%d-point screen) that drops by more than %g max(1, |g_p|)'
          % (PKH_SCREEN_N, PKH_DROP),
          '#   on both sides (before the next maximum, the end of the range or a stretch with Re X <= 0), g_p >= %g.'
          % PKH_GMIN,
          '#   Tuning: g_s = the double nearest g_p (1 - 10^-d), so (g_p - g_s)/g_p = 10^-d and 0 < g_s < g_p; k_p, g_p',
          '#   from the mpmath sweep (%d points, findroot on dg/d ln k). Every crossing for k in [0.001, 1] as in' % PKH_NGRID,
          '#   HUMPPOP. Kept, checked in mpmath: the lowest-speed crossing of all branches is the hump onset and the',
          '#   second is its offset (so the onset is the first instability, V_on < V_off); 0.05 < V_on < 10; both in',
          '#   one cell, more than 1e-9 from either end of it (decimal and double grid); a third crossing, if any, more',
          '#   than 1e-6 above the offset; both branches stable at k_max (Re X > 0 and g < g_s at k = 1); the ln k',
          '#   separation within 5 % of the parabola\'s 2 sqrt(2 (g_p - g_s)/|d2g/d(ln k)^2|).',
          '#   Also asserted for every case: (1) completeness without the extrema: on a %d-point double grid the sign'
          % (10 * (PKH_NGRID - 1) + 1),
          '#   changes of Im X - g_s Re X are exactly the intervals holding an odd number of the listed crossings;',
          '#   (2) the p-k view: at V_on and V_off, p = i k is a root of the p-k determinant (|det| < 1e-22 relative);',
          '#   halfway between them the hump mode\'s p-k fixed point (mpmath) has Gamma > 0; at the two grid speeds',
          '#   V_cell and V_(cell+1) (doubles) every p-k fixed point (pk_all_fixed_points, refined in mpmath) has',
          '#   Gamma < 0. So the p-k damping is negative at every default-grid speed near the hump, and the',
          '#   instability lives only between two grid speeds.',
          '#   Quotas (cases per C model): %s;' % ', '.join('d = %d: %d' % (d, PKH_QUOTA[(d, 'exact')]) for d in PKH_D),
          '#   the search stops when all are filled, and each section gives at most one case (the smallest d with',
          '#   an open quota that fits).',
          '#   d = 3 is rare: the pair is about V 2 sqrt(2 (g_p - g_s)/|g\'\'|) wide in speed (|dV/d ln k| is about V),',
          '#   so with |g\'\'| ~ 0.2 to 3 and V ~ 3 to 10 it fits one cell only for g_p - g_s below about 1e-5, and',
          '#   10^-3 g_p needs a sharp hump with g_p below about 1e-2: the d = 3 cases are draws %s of the %d.'
          % (' and '.join(str(c['draw']) for c in ph['cases'] if c['d'] == 3), ph['drawn']),
          '#   Cases:'] + ph['summary'] + ['#']
    H += [
        '# ROW KINDS (whitespace separated; token 1 = kind, token 2 = case; nan where stated):',
        '#   pkdiv    case V_D det0 detg       det0/detg = |det[K (1 + i g)/V_D^2 + lim]| / (mu^2 s^2 r2/V_D^4), g = 0 / g_s',
        '#   pkfirst  case g_s V Omega Gamma k  first instability of the p-k model in [0.05, 10] for that g_s',
        '#                                      (Omega = k = 0: aperiodic; Gamma = decay on arrival: 0 continuous, > 0 a jump)',
        '#   pkaper   case g_s V* gamma* Gamma* q*   the real pair p = +-gamma* (k = 0) appears at V*; Gamma* = V* gamma*,',
        '#                                      q* = gamma*^2',
        '#   pkroot   case V k i Gamma Omega dk    root i (sorted by Im p) of the p-k determinant at the given V and k:',
        '#                                      s/w_alpha = p V = Gamma + i Omega; dk = Im p - k',
        '#   pkfix    case V n i rank Omega Gamma k   all n fixed points at V, i by increasing k',
        '#   kcount   case g_s n_all n_V<=10      number of K-method crossings for k in [0.001, 1] (all, and with V <= 10)',
        '#   kcross   case g_s branch onset V Omega k   (none for pkjump)',
        '#   pktable  case C g_s n j V mode flag rank nrank nfix Omega Gamma k',
        '#              flag 0 = exists, 1 = past its fold (then rank = nrank = -1 and nan values); rank as above;',
        '#              nrank = number of fixed points of that rank at V; nfix = all fixed points at V (both ranks)',
        '#   pkfold   case C g_s mode V_f Omega Gamma k',
        '#   hump     case C g_s branch onset V Omega k interval',
        '#   humppop  sec C a e mu r2 sigma peak_branch k_p g_p d g_s unstable_at_kmax n i branch onset V Omega k interval',
        '#              (one row per crossing i = 0..n-1 of that (section, peak, d), sorted by V)',
        '#   coalpop  sec a e mu r2 sigma minsep_near unstable_at_kmax n i branch onset V Omega k sep_at_crossing',
        '#              (minsep_near and sep_at_crossing: relative root separation, 6 digits)',
        '#   pkhump   case C a e mu r2 sigma g_s n i branch onset V Omega k cell',
        '#              (one row per crossing i = 0..n-1 of the case, sorted by V; cell = floor((V - 0.05)/0.04975),',
        '#              the cell [V_cell, V_(cell+1)] of the p-k default speed grid; rows i = 0, 1: the hump onset, offset)',
    ]
    return H


def main():
    t0 = time.time()
    rows, notes, tm = [], {}, []
    for part in (do_pkjump, do_pktables, do_hump3, do_humppop, do_coalpop, do_pkhump):
        t = time.time()
        part(rows, notes)
        tm.append(time.time() - t)
        print('%-12s %6.1f s' % (part.__name__, tm[-1]), flush=True)
    assert all(len(r) >= 3 for r in rows)
    for r in rows:
        for tok in r:
            assert ' ' not in tok and tok != ''
    timing = (time.time() - t0,) + tuple(tm)
    hdr = header(notes)
    # header must not cite files outside the repository
    assert not any('/work' in h or 'EQUATIONS' in h for h in hdr)
    with open(os.path.join(DATA, 'robust.txt'), 'w') as fh:
        fh.write('\n'.join(hdr) + '\n')
        for r in rows:
            fh.write(' '.join(r) + '\n')
    print('wrote tests/data/robust.txt (%d rows) in %.0f s' % (len(rows), timing[0]))


if __name__ == '__main__':
    main()
