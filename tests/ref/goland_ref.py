#!/usr/bin/python3
"""Goland wing flutter by strip theory (Theodorsen, exact C(k)) and assumed modes.

Independent reference for the n-mode modal solver of flutter.h, written from
docs/theory.md (aerodynamic coefficients, sign conventions, and the
modal form Q = 2 pi k^2 [[l_h, b l_a], [b m_h, b^2 m_a]] in coordinates (h, alpha)).

Goland wing (Goland 1945): cantilever, semi-span l = 6.096 m, chord 1.8288 m
(b = 0.9144 m), elastic axis at 33 % chord (a = -0.34), c.g. at 43 % chord
(e = -0.14, x = e - a = 0.2), m = 35.71 kg/m, I_alpha = 8.64 kg m^2/m (about the
e.a.), EI = 9.77e6 N m^2, GJ = 0.987e6 N m^2, rho = 1.225 kg/m^3.
Published flutter: U = 137.2 m/s, omega = 70.7 rad/s.

Model (y in [0, l], h down, alpha nose up, both functions of y):
  h(y,t) = sum_i phi_i(y) eta_i(t)   (i < Nb, bending shapes)
  alpha(y,t) = sum_j psi_j(y) eta_{Nb+j}(t)   (j < Nt, torsion shapes)
  eta = [bending..., torsion...].
Shape families:
  beam : phi_n = uncoupled cantilever beam modes, tip value +1
  poly : phi_n = (y/l)^(n+2), n = 0..Nb-1  (i.e. (y/l)^2, (y/l)^3, ...)
  torsion (both families): psi_j = sin((2j+1) pi y / (2 l)), j = 0..Nt-1.
Structural matrices (kinetic energy int [m h'^2 + 2 S h' a' + I a'^2]/2 dy,
S = m b x > 0, strain energy int [EI h''^2 + GJ alpha'^2]/2 dy):
  M = m Jhh + S (Jha + Jha^T) + I_alpha Jaa,    K = EI Jbb'' + GJ Jtt'
  with Jhh_ij = int phi^h_i phi^h_j dy, Jha_ij = int phi^h_i phi^a_j dy,
  Jaa_ij = int phi^a_i phi^a_j dy (phi^h / phi^a: h / alpha part of mode i).
Aerodynamics (strips, uniform along the span, no tip correction):
  generalised force = q Q(k) eta, q = rho U^2 / 2, k = b omega / U,
  Q(k) = 2 pi k^2 [l_h Jhh + b l_a Jha + b m_h Jha^T + b^2 m_a Jaa].
K-method: (M + A(k)) eta = lambda K eta, A = rho b^2 Q / (2 k^2),
  lambda = (1 + i g)/omega^2  ->  omega = 1/sqrt(Re lambda), g = Im lambda/Re lambda,
  U = b omega / k.  (From -omega^2 M eta + (1 + i g) K eta = q Q eta.)
p-k (cross-check): (s^2 M + K - q Q(k)) eta = 0, k = b Im(s)/U, iterated per mode.

Outputs tests/data/goland.txt and tests/data/goland_matrices.txt (formats in
their headers).  Run: /usr/bin/python3 tests/ref/goland_ref.py (from anywhere).
"""
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpmath as mp  # noqa: E402
import numpy as np  # noqa: E402
import scipy.special as ssp  # noqa: E402
from scipy.optimize import brentq, linear_sum_assignment  # noqa: E402
import theo  # noqa: E402
from theo import fmt  # noqa: E402

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, '..', 'data')
SCRIPT = 'tests/ref/goland_ref.py'

# ---------------------------------------------------------------- data
L_SPAN = mp.mpf('6.096')
CHORD = mp.mpf('1.8288')
B = CHORD / 2                     # 0.9144
A_EA = 2 * mp.mpf('0.33') - 1     # -0.34
E_CG = 2 * mp.mpf('0.43') - 1     # -0.14
X_CG = E_CG - A_EA                # 0.2
MASS = mp.mpf('35.71')
I_ALPHA = mp.mpf('8.64')
S_ALPHA = MASS * B * X_CG
EI = mp.mpf('9.77e6')
GJ = mp.mpf('0.987e6')
RHO = mp.mpf('1.225')

NGL = 32                          # Gauss-Legendre points on [0, l]
CONFIGS = [(1, 1), (2, 1), (2, 2), (3, 2), (3, 3), (4, 4), (5, 5)]
FAMILIES = ['beam', 'poly']
MAT_K = ['0.1', '0.3', '0.5']

# K sweep (float): log-spaced k from K_HI down to K_LO
K_HI, K_LO, NK = 60.0, 0.02, 6000
# p-k sweep (float): U from U_LO to U_HI
U_LO, U_HI, DU = 10.0, 300.0, 2.0


# ---------------------------------------------------------------- quadrature
def gauss_legendre(n):
    """n-point Gauss-Legendre nodes/weights on [-1, 1] (Newton on P_n, mpmath)."""
    xs, ws = [], []
    for i in range(1, n + 1):
        x = mp.cos(mp.pi * (i - mp.mpf(1) / 4) / (n + mp.mpf(1) / 2))
        for _ in range(100):
            p0, p1 = mp.mpf(1), x
            for kk in range(2, n + 1):
                p0, p1 = p1, ((2 * kk - 1) * x * p1 - (kk - 1) * p0) / kk
            dp = n * (x * p1 - p0) / (x * x - 1)
            dx = p1 / dp
            x -= dx
            if abs(dx) < mp.mpf(10) ** (-mp.mp.dps + 2):
                break
        p0, p1 = mp.mpf(1), x
        for kk in range(2, n + 1):
            p0, p1 = p1, ((2 * kk - 1) * x * p1 - (kk - 1) * p0) / kk
        dp = n * (x * p1 - p0) / (x * x - 1)
        xs.append(x)
        ws.append(2 / ((1 - x * x) * dp * dp))
    order = sorted(range(n), key=lambda i: xs[i])
    return [xs[i] for i in order], [ws[i] for i in order]


GL_T, GL_W = gauss_legendre(NGL)
assert abs(mp.fsum(GL_W) - 2) < mp.mpf('1e-27')
# nodes/weights mapped to [0, l]
GL_Y = [L_SPAN * (1 + t) / 2 for t in GL_T]
GL_WY = [L_SPAN * w / 2 for w in GL_W]


def gl_int(f):
    return mp.fsum(w * f(y) for y, w in zip(GL_Y, GL_WY))


# ---------------------------------------------------------------- shapes
def beam_roots(n):
    """First n roots of 1 + cos(x) cosh(x) = 0."""
    out = []
    for j in range(n):
        x0 = (2 * j + 1) * mp.pi / 2 if j else mp.mpf('1.875')
        out.append(mp.findroot(lambda x: 1 + mp.cos(x) * mp.cosh(x), x0))
    return out


BETA_L = beam_roots(5)


def beam_shape(n):
    """Cantilever beam mode n (0-based), tip value 1: returns (phi, phi'')."""
    bl = BETA_L[n]
    be = bl / L_SPAN
    sig = (mp.cosh(bl) + mp.cos(bl)) / (mp.sinh(bl) + mp.sin(bl))

    def raw(y):
        z = be * y
        return mp.cosh(z) - mp.cos(z) - sig * (mp.sinh(z) - mp.sin(z))

    def raw2(y):
        z = be * y
        return be**2 * (mp.cosh(z) + mp.cos(z) - sig * (mp.sinh(z) + mp.sin(z)))

    tip = raw(L_SPAN)
    return (lambda y: raw(y) / tip), (lambda y: raw2(y) / tip), sig, tip


def poly_shape(n):
    p = n + 2
    return (lambda y: (y / L_SPAN) ** p), (lambda y: p * (p - 1) * (y / L_SPAN) ** (p - 2) / L_SPAN**2)


def tors_shape(j):
    c = (2 * j + 1) * mp.pi / (2 * L_SPAN)
    return (lambda y: mp.sin(c * y)), (lambda y: c * mp.cos(c * y))


def shape_integrals(family, nb, nt, integ=gl_int):
    """Jhh (nb x nb), Jha (nb x nt), Jaa (nt x nt), Jbb2 = int phi'' phi'', Jtt1 = int psi' psi'."""
    if family == 'beam':
        bs = [beam_shape(i)[:2] for i in range(nb)]
    else:
        bs = [poly_shape(i) for i in range(nb)]
    ts = [tors_shape(j) for j in range(nt)]
    Jhh = mp.matrix(nb, nb)
    Jbb2 = mp.matrix(nb, nb)
    Jha = mp.matrix(nb, nt)
    Jaa = mp.matrix(nt, nt)
    Jtt1 = mp.matrix(nt, nt)
    for i in range(nb):
        for j in range(nb):
            Jhh[i, j] = integ(lambda y: bs[i][0](y) * bs[j][0](y))
            Jbb2[i, j] = integ(lambda y: bs[i][1](y) * bs[j][1](y))
        for j in range(nt):
            Jha[i, j] = integ(lambda y: bs[i][0](y) * ts[j][0](y))
    for i in range(nt):
        for j in range(nt):
            Jaa[i, j] = integ(lambda y: ts[i][0](y) * ts[j][0](y))
            Jtt1[i, j] = integ(lambda y: ts[i][1](y) * ts[j][1](y))
    return Jhh, Jha, Jaa, Jbb2, Jtt1


class Model:
    """Modal matrices in mpmath (exact to the quadrature) and float copies."""

    def __init__(self, family, nb, nt, integ=gl_int):
        self.family, self.nb, self.nt = family, nb, nt
        n = nb + nt
        self.n = n
        Jhh, Jha, Jaa, Jbb2, Jtt1 = shape_integrals(family, nb, nt, integ)
        # full n x n "h-h", "h-a", "a-a" blocks
        self.Phh = mp.matrix(n, n)
        self.Pha = mp.matrix(n, n)   # int phi^h_i phi^a_j
        self.Paa = mp.matrix(n, n)
        M = mp.matrix(n, n)
        K = mp.matrix(n, n)
        for i in range(nb):
            for j in range(nb):
                self.Phh[i, j] = Jhh[i, j]
                K[i, j] = EI * Jbb2[i, j]
            for j in range(nt):
                self.Pha[i, nb + j] = Jha[i, j]
        for i in range(nt):
            for j in range(nt):
                self.Paa[nb + i, nb + j] = Jaa[i, j]
                K[nb + i, nb + j] = GJ * Jtt1[i, j]
        for i in range(n):
            for j in range(n):
                M[i, j] = (MASS * self.Phh[i, j] + S_ALPHA * (self.Pha[i, j] + self.Pha[j, i])
                           + I_ALPHA * self.Paa[i, j])
        self.M, self.K = M, K
        self.Kinv = mp.inverse(K)
        # float copies in the wind-off modal basis (Phi^T M Phi = I, Phi^T K Phi = diag w^2),
        # computed in mpmath: a congruence, so every eigenvalue below is unchanged, but the
        # float problems are well conditioned even for the poly shapes.
        Lc = mp.cholesky(M)
        Li = mp.inverse(Lc)
        w2, V = mp.eigsy(Li * K * Li.T)
        Phi = Li.T * V
        f = lambda X: np.array((Phi.T * X * Phi).tolist(), dtype=float)  # noqa: E731
        self.fM, self.fK = f(M), f(K)
        self.fPhh, self.fPha, self.fPaa = f(self.Phh), f(self.Pha), f(self.Paa)
        self.fKinv = np.linalg.inv(self.fK)

    # -- aerodynamics
    def Q_mp(self, k):
        k = mp.mpf(k)
        lh, la, mh, ma = theo.coeffs(k, A_EA, theo.C_exact(k))
        n = self.n
        Q = mp.matrix(n, n)
        for i in range(n):
            for j in range(n):
                Q[i, j] = 2 * mp.pi * k**2 * (lh * self.Phh[i, j] + B * la * self.Pha[i, j]
                                              + B * mh * self.Pha[j, i] + B**2 * ma * self.Paa[i, j])
        return Q

    def Q_f(self, k):
        lh, la, mh, ma = coeffs_f(k)
        b = float(B)
        return 2 * np.pi * k * k * (lh * self.fPhh + b * la * self.fPha + b * mh * self.fPha.T
                                    + b * b * ma * self.fPaa)

    # -- K-method eigenvalues lambda of (M + A) eta = lambda K eta
    def lam_f(self, k):
        A = float(RHO) * float(B) ** 2 / (2 * k * k) * self.Q_f(k)
        return np.linalg.eigvals(self.fKinv @ (self.fM + A))

    def lam_mp(self, k):
        k = mp.mpf(k)
        A = RHO * B**2 / (2 * k**2) * self.Q_mp(k)
        E = mp.eig(self.Kinv * (self.M + A), left=False, right=False)
        return E

    def windoff(self):
        E = mp.eig(self.Kinv * self.M, left=False, right=False)
        w = sorted(1 / mp.sqrt(mp.re(e)) for e in E)
        for e in E:
            assert abs(mp.im(e)) < mp.mpf('1e-25') * abs(e)
        return w


def coeffs_f(k):
    H0 = ssp.hankel2(0, k)
    H1 = ssp.hankel2(1, k)
    C = H1 / (H1 + 1j * H0)
    a = float(A_EA)
    lh = 1 - 2j * C / k
    la = -a - 1j / k - 2 * C / k**2 - 2j * (0.5 - a) * C / k
    mh = -a + 2j * (0.5 + a) * C / k
    ma = 1 / 8 + a * a - 1j * (0.5 - a) / k + 2 * (0.5 + a) * C / k**2 + 2j * (0.25 - a * a) * C / k
    return lh, la, mh, ma


# ---------------------------------------------------------------- K-method
def track(model, ks):
    """Eigenvalues lambda along ks (decreasing), columns = branches by continuity."""
    out = np.empty((len(ks), model.n), dtype=complex)
    lam0 = model.lam_f(ks[0])
    # branch order at k_max: increasing omega = decreasing Re lambda
    out[0] = lam0[np.argsort(-lam0.real)]
    for s in range(1, len(ks)):
        lam = model.lam_f(ks[s])
        pred = out[s - 1] if s < 2 else 2 * out[s - 1] - out[s - 2]
        scale = np.abs(out[s - 1])[:, None]
        cost = np.abs(pred[:, None] - lam[None, :]) / scale
        r, c = linear_sum_assignment(cost)
        out[s, r] = lam[c]
        if cost[r, c].max() > 0.05:
            raise RuntimeError('tracking jump at k=%g (%s %s)' % (ks[s], model.family, model.n))
    return out


def refine_crossing(model, k_a, k_b, lam_a, lam_b):
    """Root of Im lambda(k) = 0 on one branch between k_a > k_b (mpmath)."""
    def pick(k):
        k = mp.mpf(k)
        t = (float(k) - k_a) / (k_b - k_a)
        est = complex(lam_a + t * (lam_b - lam_a))
        E = model.lam_mp(k)
        best = min(E, key=lambda e: abs(complex(e) - est))
        return best

    f = lambda k: mp.im(pick(k))  # noqa: E731
    # bracketed float pre-solve then mpmath polish
    kf = brentq(lambda k: float(f(k)), k_b, k_a, xtol=1e-15, rtol=1e-15)
    kr = mp.findroot(f, (mp.mpf(kf) * (1 - mp.mpf('1e-9')), mp.mpf(kf) * (1 + mp.mpf('1e-9'))),
                     solver='anderson', tol=mp.mpf('1e-50'))
    lam = pick(kr)
    assert abs(mp.im(lam)) < mp.mpf('1e-24') * abs(lam), (kr, lam)
    w = 1 / mp.sqrt(mp.re(lam))
    return kr, w, B * w / kr


def kmethod(model):
    ks = np.geomspace(K_HI, K_LO, NK)
    lam = track(model, ks)
    crossings = []
    for br in range(model.n):
        col = lam[:, br]
        for s in range(len(ks) - 1):
            a, b = col[s], col[s + 1]
            if a.real <= 0 or b.real <= 0:
                continue
            if (a.imag < 0) != (b.imag < 0) and a.imag != 0:
                kind = 'onset' if a.imag < 0 else 'offset'
                kr, w, U = refine_crossing(model, ks[s], ks[s + 1], a, b)
                crossings.append((U, w, kr, br, kind))
    crossings.sort(key=lambda c: c[0])
    return crossings


# ---------------------------------------------------------------- p-k
def pk_roots(model, U, s_prev):
    """Converged p-k roots s (rad/s) at speed U, each mode started from s_prev."""
    n = model.n
    q = 0.5 * float(RHO) * U * U
    Minv = np.linalg.inv(model.fM)
    out = []
    for s0 in s_prev:
        s = s0
        for it in range(200):
            k = float(B) * s.imag / U
            Km = model.fK - q * model.Q_f(k)
            Asys = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ Km, np.zeros((n, n))]])
            E = np.linalg.eigvals(Asys)
            E = E[E.imag > 0]
            snew = E[np.argmin(np.abs(E - s))]
            if abs(snew - s) < 1e-13 * abs(snew):
                s = snew
                break
            s = snew
        else:
            raise RuntimeError('p-k not converged at U=%g' % U)
        out.append(s)
    return np.array(out)


def pk_flutter(model):
    """Lowest U where Re s of a mode crosses 0 from below (p-k)."""
    w0 = np.sqrt(np.sort(np.linalg.eigvals(model.fKinv @ model.fM).real)[::-1] ** -1.0)
    s = 1j * w0 - 1e-3
    Us = np.arange(U_LO, U_HI + DU / 2, DU)
    prev = pk_roots(model, Us[0], s)
    for U0, U1 in zip(Us[:-1], Us[1:]):
        cur = pk_roots(model, U1, prev)
        for m in range(model.n):
            if prev[m].real < 0 <= cur[m].real:
                def f(U, m=m, st=prev[m]):
                    return pk_roots(model, U, [st])[0].real
                Uf = brentq(f, U0, U1, xtol=1e-13, rtol=1e-15)
                sf = pk_roots(model, Uf, [prev[m]])[0]
                return Uf, sf.imag, m
        prev = cur
    return None


# ---------------------------------------------------------------- checks
def check_quadrature(family, nb, nt):
    """Largest relative difference GL-32 vs adaptive mp.quad over all shape integrals."""
    ga = shape_integrals(family, nb, nt, gl_int)
    ex = shape_integrals(family, nb, nt, lambda f: mp.quad(f, [0, L_SPAN / 2, L_SPAN]))
    worst = mp.mpf(0)
    for G, X in zip(ga, ex):
        sc = max(abs(v) for v in X)
        for g, x in zip(G, X):
            worst = max(worst, abs(g - x) / sc)
    return worst


def main():
    lines = theo.header_common(SCRIPT)
    rows = []
    crossings_all = []
    freqs_all = []
    quad_err = {f: check_quadrature(f, 5, 5) for f in FAMILIES}
    print('GL-32 vs mp.quad, 5+5 modes, max rel diff:', {f: mp.nstr(v, 3) for f, v in quad_err.items()})
    pk_diff = mp.mpf(0)
    results = {}
    for fam in FAMILIES:
        for nb, nt in CONFIGS:
            model = Model(fam, nb, nt)
            w = model.windoff()
            cr = kmethod(model)
            onsets = [c for c in cr if c[4] == 'onset']
            Uf, wf, kf, br, _ = onsets[0]
            pk = pk_flutter(model)
            assert pk is not None
            dU = abs(mp.mpf(pk[0]) - Uf) / Uf
            dw = abs(mp.mpf(pk[1]) - wf) / wf
            pk_diff = max(pk_diff, dU, dw)
            print('%s %d %d  U=%s w=%s k=%s br=%d  pk U=%.10f w=%.10f  wind-off %s' % (
                fam, nb, nt, mp.nstr(Uf, 12), mp.nstr(wf, 12), mp.nstr(kf, 12), br,
                pk[0], pk[1], [mp.nstr(x, 8) for x in w[:3]]))
            results[(fam, nb, nt)] = (Uf, wf, kf)
            rows.append((fam, nb, nt, Uf, wf, kf, br, w))
            for c in cr:
                crossings_all.append((fam, nb, nt) + c)
            for j, x in enumerate(w):
                freqs_all.append((fam, nb, nt, j, x))
    print('p-k vs K-method max rel diff:', mp.nstr(pk_diff, 3))
    assert pk_diff < mp.mpf('1e-11'), pk_diff
    # converged model must be within 2 % of Goland's published 137.2 m/s, 70.7 rad/s
    Uc, wc, _ = results[('beam', 5, 5)]
    assert abs(Uc / mp.mpf('137.2') - 1) < mp.mpf('0.02'), Uc
    assert abs(wc / mp.mpf('70.7') - 1) < mp.mpf('0.02'), wc
    for fam in FAMILIES:
        assert quad_err[fam] < mp.mpf('1e-20'), quad_err

    write_goland(lines, rows, crossings_all, freqs_all, quad_err, pk_diff)
    write_matrices()


def geometry_header():
    return [
        '# Goland wing (Goland 1945), cantilever, strip theory, uniform along the span:',
        '#   l = 6.096 m, b = 0.9144 m, a = -0.34 (e.a. 33 % chord), e = -0.14 (c.g. 43 % chord), x = e - a = 0.2,',
        '#   m = 35.71 kg/m, S_alpha = m b x = %s kg, I_alpha = 8.64 kg m (about e.a., per metre),' % fmt(S_ALPHA),
        '#   EI = 9.77e6 N m^2, GJ = 0.987e6 N m^2, rho = 1.225 kg/m^3.',
        '#   Published (Goland 1945; Goland & Luke 1948): U_F = 137.2 m/s, omega_F = 70.7 rad/s.',
        '#   Uncoupled (S_alpha = 0) exact cantilever frequencies: bending (beta l)_n^2 sqrt(EI/(m l^4)) = '
        + ', '.join(fmt(x**2 * mp.sqrt(EI / (MASS * L_SPAN**4)), 8) for x in BETA_L[:2]) + ' rad/s,',
        '#   torsion (2j+1) pi/(2 l) sqrt(GJ/I_alpha) = ' + ', '.join(fmt((2 * j + 1) * mp.pi / (2 * L_SPAN)
                                                                      * mp.sqrt(GJ / I_ALPHA), 8) for j in range(2))
        + ' rad/s; the "mode" rows are the coupled ones (S_alpha couples them through M).',
        '# Coordinates: y in [0, l] from the root; h(y) down, alpha(y) nose up about the e.a.',
        '#   h = sum_{i<Nb} phi_i(y) eta_i,  alpha = sum_{j<Nt} psi_j(y) eta_{Nb+j};  eta = [bending..., torsion...].',
        '# Shapes (0-based n, j; every shape has value +1 or (-1)^j at the tip, dimensionless; eta_b in m, eta_t in rad):',
        '#   beam: phi_n(y) = [cosh(z) - cos(z) - s_n (sinh(z) - sin(z))] / T_n,  z = beta_n y,  beta_n = (beta l)_n / l,',
        '#         (beta l)_n = roots of 1 + cos x cosh x = 0: ' + ', '.join(fmt(x, 20) for x in BETA_L) + ',',
        '#         s_n = (cosh(beta l) + cos(beta l)) / (sinh(beta l) + sin(beta l)),  T_n = the bracket at y = l (so phi_n(l) = 1);',
        '#         phi_n\'\' = beta_n^2 [cosh(z) + cos(z) - s_n (sinh(z) + sin(z))] / T_n.',
        '#         (Beware cancellation in double for large beta l: cosh z - s sinh z = e^-z + (1 - s) sinh z.)',
        '#   poly: phi_n(y) = (y/l)^(n+2)   (n = 0: (y/l)^2; n = 1: (y/l)^3; ...)',
        '#   torsion: psi_j(y) = sin((2j+1) pi y/(2 l)),  psi_j\' = (2j+1) pi/(2 l) cos((2j+1) pi y/(2 l)).',
        '# Matrices (SI): Jhh_ij = int_0^l phi^h_i phi^h_j dy, Jha_ij = int phi^h_i phi^a_j dy, Jaa_ij = int phi^a_i phi^a_j dy,',
        '#   where phi^h_i / phi^a_i are the h / alpha parts of mode i (phi_i, 0 for a bending mode; 0, psi_j for a torsion mode).',
        '#   M = m Jhh + S_alpha (Jha + Jha^T) + I_alpha Jaa    [kinetic energy int (m h_t^2 + 2 S_alpha h_t alpha_t + I_alpha alpha_t^2)/2 dy]',
        '#   K = EI int phi_i\'\' phi_j\'\' dy (bending block) + GJ int psi_i\' psi_j\' dy (torsion block), no bending-torsion coupling',
        '#   Q(k) = 2 pi k^2 [l_h Jhh + b l_alpha Jha + b m_h Jha^T + b^2 m_alpha Jaa]  (complex, not symmetric),',
        '#     l_h, l_alpha, m_h, m_alpha of docs/theory.md at a = -0.34, exact C(k); generalised aero force = q Q(k) eta,',
        '#     q = rho U^2/2, k = b omega/U (virtual work: Q_ij = int [phi^h_i, phi^a_i] . section force of mode j dy).',
        '# Quadrature: %d-point Gauss-Legendre on [0, l] (y = l (1 + t)/2, w = l w_t/2), nodes by Newton on P_%d in mpmath.' % (NGL, NGL),
        '#   For poly shapes it is exact; for beam/torsion it agrees with adaptive mpmath quad to a relative',
        '#   %s (beam) / %s (poly) over all integrals of the 5+5 mode model, so these are the exact integrals.' % (
            mp.nstr(QUAD_ERR_CACHE.get('beam', mp.mpf(0)), 2), mp.nstr(QUAD_ERR_CACHE.get('poly', mp.mpf(0)), 2)),
    ]


QUAD_ERR_CACHE = {}
DREC_ERR = [0.0]


def write_goland(lines, rows, crossings, freqs, quad_err, pk_diff):
    QUAD_ERR_CACHE.update(quad_err)
    L = list(lines)
    L.append('# Goland wing flutter, assumed modes + Theodorsen strip theory, K-method (V-g), with p-k cross-check.')
    L += geometry_header()
    L += [
        '# K-method: (M + A(k)) eta = lambda K eta, A(k) = rho b^2 Q(k)/(2 k^2) = pi rho b^2 int [[l_h, b l_a], [b m_h, b^2 m_a]] ...,',
        '#   lambda = (1 + i g)/omega^2: omega = 1/sqrt(Re lambda), g = Im lambda/Re lambda, U = b omega/k.',
        '#   From -omega^2 M eta + (1 + i g) K eta = q Q(k) eta (structural damping g on every mode).',
        '# Sweep: k from %g down to %g, %d log-spaced points (numpy, in the wind-off modal basis); branches followed by continuity' % (K_HI, K_LO, NK),
        '#   (assignment on |lambda - linear prediction| / |lambda_prev|); branch index = rank of omega at k = %g' % K_HI,
        '#   (0 = lowest).  Each sign change of Im lambda with Re lambda > 0 is refined in mpmath (dps 30, mp.eig on',
        '#   K^-1 (M + A), original shape basis) with findroot; |Im lambda| < 1e-24 |lambda| at the root.',
        '#   onset = g goes from < 0 to > 0 as k decreases (speed rises); offset = the reverse.',
        '# Flutter = the onset with the lowest U.  p-k cross-check (numpy): (s^2 M + K - q Q(k)) eta = 0, k = b Im(s)/U,',
        '#   iterated per mode to |ds| < 1e-13 |s|, U swept %g..%g m/s by %g, Re s = 0 crossing by brentq;' % (U_LO, U_HI, DU),
        '#   its U_F and omega_F agree with the K-method to < 1e-11 relative in every row (asserted).',
        '# Asserted: beam 5+5 within 2 % of 137.2 m/s and 70.7 rad/s.',
        '#',
        '# Line types (whitespace separated, first token = type):',
        '#   flutter shapes Nb Nt U_F[m/s] omega_F[rad/s] k_F branch',
        '#   crossing shapes Nb Nt U[m/s] omega[rad/s] k branch onset|offset   (every g = 0 crossing in the k range, sorted by U)',
        '#   mode shapes Nb Nt j omega_j[rad/s]   (wind-off natural frequencies, eig of K^-1 M, ascending, j 0-based)',
        '#   shapes = beam | poly.  Numbers: 20 significant digits.',
    ]
    for fam, nb, nt, U, w, k, br, _ in rows:
        L.append('flutter %s %d %d %s %s %s %d' % (fam, nb, nt, fmt(U), fmt(w), fmt(k), br))
    for fam, nb, nt, U, w, k, br, kind in crossings:
        L.append('crossing %s %d %d %s %s %s %d %s' % (fam, nb, nt, fmt(U), fmt(w), fmt(k), br, kind))
    for fam, nb, nt, j, w in freqs:
        L.append('mode %s %d %d %d %s' % (fam, nb, nt, j, fmt(w)))
    with open(os.path.join(DATA, 'goland.txt'), 'w') as fh:
        fh.write('\n'.join(L) + '\n')


def double_recipe(family, k):
    """The 2-mode recipe of the header in plain double precision (numpy leggauss, scipy hankel2):
    what a C implementation does.  Returns M, K, Q(k) as numpy arrays."""
    l, b, m, S, I = float(L_SPAN), float(B), float(MASS), float(S_ALPHA), float(I_ALPHA)
    t, w = np.polynomial.legendre.leggauss(NGL)
    y, w = l * (1 + t) / 2, l * w / 2
    if family == 'beam':
        bl = float(BETA_L[0])
        be = bl / l
        sg = (np.cosh(bl) + np.cos(bl)) / (np.sinh(bl) + np.sin(bl))
        tip = np.cosh(bl) - np.cos(bl) - sg * (np.sinh(bl) - np.sin(bl))
        ph = (np.cosh(be * y) - np.cos(be * y) - sg * (np.sinh(be * y) - np.sin(be * y))) / tip
        ph2 = be**2 * (np.cosh(be * y) + np.cos(be * y) - sg * (np.sinh(be * y) + np.sin(be * y))) / tip
    else:
        ph, ph2 = (y / l) ** 2, 2 / l**2 + 0 * y
    c = np.pi / (2 * l)
    ps, ps1 = np.sin(c * y), c * np.cos(c * y)
    Jhh, Jha, Jaa = w @ (ph * ph), w @ (ph * ps), w @ (ps * ps)
    M = np.array([[m * Jhh, S * Jha], [S * Jha, I * Jaa]])
    K = np.diag([float(EI) * (w @ (ph2 * ph2)), float(GJ) * (w @ (ps1 * ps1))])
    lh, la, mh, ma = coeffs_f(k)
    Q = 2 * np.pi * k * k * np.array([[lh * Jhh, b * la * Jha], [b * mh * Jha, b * b * ma * Jaa]])
    return M, K, Q


def write_matrices():
    L = theo.header_common(SCRIPT)
    L.append('# Goland wing, 2-mode model (1 bending + 1 torsion), generalised matrices for the strip-theory example.')
    L += geometry_header()
    L += [
        '# eta = [eta_0 (bending, tip deflection, m), eta_1 (torsion, tip twist, rad)].',
        '# Both shape families: beam (phi_0 = 1st cantilever beam mode, tip 1) and poly (phi_0 = (y/l)^2);',
        '#   psi_0 = sin(pi y/(2 l)) in both.',
        '# Line format: shapes name k i j re im    (i, j 0-based row/column; k = 0 and im = 0 for real matrices)',
        '#   name = Jhh | Jha | Jaa (shape integrals, m; the 2x2 blocks in eta coordinates, zero where a mode has no h/alpha part),',
        '#          M (kg), K (N/m for eta_b, N m/rad for eta_t, mixed units off-diagonal), Q (aero, complex; m for 00),',
        '#          A = rho b^2 Q/(2 k^2) (the added-mass-like K-method matrix, kg).',
        '#   Q and A at k = ' + ', '.join(MAT_K) + '.',
        '#   name = lam: K-method eigenvalues of (M + A) eta = lam K eta (s^2) at the same k, i = index sorted by',
        '#   decreasing Re lam (i = 0: bending-like), j = 0.',
        '#   Numbers: 20 significant digits.  (The K-method flutter point of this model is the',
        '#   "flutter beam 1 1" / "flutter poly 1 1" row of tests/data/goland.txt.)',
    ]
    body = []
    for fam in FAMILIES:
        model = Model(fam, 1, 1)
        for name, X in (('Jhh', model.Phh), ('Jha', model.Pha), ('Jaa', model.Paa), ('M', model.M), ('K', model.K)):
            for i in range(2):
                for j in range(2):
                    body.append('%s %s 0 %d %d %s 0' % (fam, name, i, j, fmt(X[i, j])))
        for ks in MAT_K:
            k = mp.mpf(ks)
            Q = model.Q_mp(k)
            A = RHO * B**2 / (2 * k**2) * Q
            dM, dK, dQ = double_recipe(fam, float(ks))
            for X, D in ((model.M, dM), (model.K, dK), (Q, dQ)):
                sc = max(abs(complex(v)) for v in X)
                err = max(abs(complex(X[i, j]) - D[i, j]) for i in range(2) for j in range(2)) / sc
                assert err < 1e-13, (fam, ks, err)
                DREC_ERR[0] = max(DREC_ERR[0], err)
            for name, X in (('Q', Q), ('A', A)):
                for i in range(2):
                    for j in range(2):
                        body.append('%s %s %s %d %d %s %s' % (fam, name, ks, i, j, fmt(mp.re(X[i, j])), fmt(mp.im(X[i, j]))))
            E = sorted(model.lam_mp(k), key=lambda e: -mp.re(e))
            for i, e in enumerate(E):
                body.append('%s lam %s %d 0 %s %s' % (fam, ks, i, fmt(mp.re(e)), fmt(mp.im(e))))
    L.append('# Check (asserted): the recipe above in plain double (numpy leggauss 32 points, scipy hankel2)')
    L.append('#   reproduces M, K and Q of both families to < 1e-13 relative (largest entry as scale).')
    L += body
    with open(os.path.join(DATA, 'goland_matrices.txt'), 'w') as fh:
        fh.write('\n'.join(L) + '\n')


if __name__ == '__main__':
    main()
