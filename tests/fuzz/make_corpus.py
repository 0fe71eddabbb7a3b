#!/usr/bin/env python3
"""Writes the seed corpus of tests/fuzz/fuzz_flutter.c into tests/fuzz/corpus/.

Plain python3, no dependencies, deterministic: the same files every run.
Each seed is one call, encoded exactly as the harness decodes it (the first
byte picks the function, then its arguments in the harness's order), so the
fuzzer starts from meaningful calls (the text's exercise, a hump mode, the
match point at 5 km, the Goland-like section in modal form, ...) and from a
few hostile ones, and mutates from there.

    python3 tests/fuzz/make_corpus.py [OUTDIR]
"""
import os
import base64
import struct
import sys

# --- the harness's encodings -------------------------------------------------

SPECIAL = {  # fz_special[] index
    'nan': 0, '-nan': 1, 'inf': 2, '-inf': 3, '0': 4, '-0': 5, 'sub': 6, '-sub': 7,
    'maxsub': 8, 'dblmin': 9, '1e-308': 10, '-1e-308': 11, '1e308': 12, '-1e308': 13,
    'dblmax': 14, '-dblmax': 15,
}


def u8(v):
    return bytes([v & 0xFF])


def dbl(x):
    """An exact double: tag 240 (raw), then 8 bytes little endian."""
    return u8(240) + struct.pack('<d', float(x))


def special(name):
    return u8(200 + SPECIAL[name])


def ival(v, lo):
    """A valid int option in [lo, ...]: tag 0, then v - lo as u16."""
    return u8(0) + struct.pack('<H', v - lo)


def idefault():
    return u8(150)


def ibad(i):
    """The i-th edge value: -1, 1, 100001, 10001, INT_MAX, INT_MIN, -100000, 2, 100000, 3."""
    return u8(200 + i)


def enum(v):
    return u8({0: 0, 1: 120}[v]) if v in (0, 1) else u8(240)


def opts(theodorsen=0, g=None, k=None, k_points=None, tol=None, max_iter=None, p_aero=0, v=None,
         v_points=None, compressibility=0, mach=None, aero=None, allow_aero=True, null=False, zeroed=False):
    """flutter_options: None means the default (0) of that field."""
    if null:
        return u8(0)
    if zeroed:
        return u8(1)
    b = u8(2) + enum(theodorsen)
    b += u8(0) if g is None else u8(200) + dbl(g)
    b += u8(0) if k is None else u8(200) + dbl(k[0]) + dbl(k[1])
    b += idefault() if k_points is None else (k_points if isinstance(k_points, bytes) else ival(k_points, 2))
    b += u8(0) if tol is None else u8(200) + dbl(tol)
    b += idefault() if max_iter is None else (max_iter if isinstance(max_iter, bytes) else ival(max_iter, 1))
    b += enum(p_aero)
    b += u8(0) if v is None else u8(200) + dbl(v[0]) + dbl(v[1])
    b += idefault() if v_points is None else (v_points if isinstance(v_points, bytes) else ival(v_points, 2))
    b += enum(compressibility)
    b += u8(0) if mach is None else u8(200) + dbl(mach)
    if allow_aero:
        if aero is None:
            b += u8(0)
        else:  # (mode, from, theodorsen, a): the callback misbehaves from call `from` on
            mode, frm, th, a = aero
            b += u8(200) + u8(mode) + u8(frm) + u8(th) + dbl(a)
    return b


def section(a, e, mu, r2, sigma):
    """fz_section: a, x, e-override, mu, r2 extra, r2-override, sigma (exact through the overrides)."""
    return dbl(a) + dbl(e - a) + u8(240) + dbl(e) + dbl(mu) + dbl(0.5) + u8(240) + dbl(r2) + dbl(sigma)


def wing(b, m, a, e, r2, omega_alpha, sigma):
    """fz_wing: b, m, a, x, r2 extra, I_p override, omega_alpha, omega_h / omega_alpha."""
    x = e - a
    return (dbl(b) + dbl(m) + dbl(a) + dbl(x) + dbl(r2 - x * x) + u8(0) + dbl(omega_alpha) + dbl(sigma))


def steady_section(m, b, xs, rg, K_h, K_alpha, S, e, CLa, edit=None):
    s = dbl(m) + dbl(b) + dbl(xs) + dbl(rg) + dbl(K_h) + dbl(K_alpha) + dbl(S) + dbl(e) + dbl(CLa)
    if edit is None:
        return s + u8(0)
    field, value = edit
    return s + u8(230) + u8(field) + value


OUT = u8(0)     # "write the output buffer" (any byte < 250); u8(255) passes NULL

EXERCISE = section(-0.2, -0.1, 20.0, 0.24, 0.4)
HUMP = section(0.2, 0.4, 10.0, 0.15, 1.1)
SDOFLIKE = section(-0.6, -0.5, 50.0, 0.3, 0.0)
WING = wing(0.5, 50.0, -0.2, -0.1, 0.24, 50.0, 0.4)


def modal(n=2, sec=EXERCISE, b=1.0, rho=1.0, wa=1.0, coup=0.0, g=None, mach=None, theo=0, mode=0, frm=0,
          table=None, hostile=None):
    """fz_modal_decode. table: None (callback) or (T, bad, k0, step, interp)."""
    if n == 2:
        s = u8(0)
    elif n <= 4:
        s = u8(140) + u8(n - 1)
    else:
        s = u8(200) + u8(n - 1)
    s += sec + dbl(b) + dbl(rho) + dbl(wa) + dbl(coup)
    s += u8(0)  # no hostile M/K edit
    if g is None:
        s += u8(0)
    else:
        s += u8(180) + b''.join(dbl(x) for x in g)
    s += u8(0) if mach is None else u8(200) + dbl(mach)
    s += u8(theo) + u8(mode)
    if mode:
        s += u8(frm)
    if table is None:
        s += u8(0)
    else:
        T, bad, k0, step, interp = table
        s += u8(150) + u8(T - 2) + u8(bad) + (u8(0) if k0 == 0.0 else u8(128) + dbl(k0)) + dbl(step)
        if bad != 7:
            s += u8(interp)
    s += u8(0) if hostile is None else u8(240 + hostile)
    return s


def seeds():
    S = {}
    S['strerror_all'] = u8(0) + struct.pack('<H', 32768 - 7) + u8(0)
    S['strerror_unknown'] = u8(0) + struct.pack('<H', 32768 + 1234) + u8(255)
    S['theodorsen_0.3'] = u8(1) + dbl(0.3)
    S['theodorsen_series_edge'] = u8(1) + dbl(6.0)
    S['theodorsen_hankel_edge'] = u8(1) + dbl(20.0)
    S['theodorsen_subnormal'] = u8(1) + special('sub')
    S['theodorsen_approx_huge'] = u8(2) + dbl(1e200)
    S['coefficients'] = u8(3) + dbl(-0.2) + dbl(0.5) + opts() + OUT
    S['coefficients_pg_callback'] = u8(3) + dbl(-0.2) + dbl(0.5) + opts(compressibility=1, mach=0.5,
                                                                          aero=(0, 0, 0, -0.2)) + OUT
    S['k_method_exercise'] = u8(4) + EXERCISE + opts(null=True) + OUT
    S['k_method_approx_g'] = u8(4) + EXERCISE + opts(theodorsen=1, g=0.03, k_points=100) + OUT
    S['k_method_callback_fails'] = u8(4) + EXERCISE + opts(aero=(1, 9, 0, -0.2)) + OUT
    S['k_method_callback_nan'] = u8(4) + EXERCISE + opts(aero=(2, 30, 1, -0.2)) + OUT
    S['k_method_unstable_start'] = u8(4) + EXERCISE + opts(k=(0.001, 0.2)) + OUT
    S['k_method_bad_kpoints'] = u8(4) + EXERCISE + opts(k_points=ibad(2)) + OUT
    S['k_crossings_hump'] = u8(5) + u8(5) + HUMP + opts(g=0.002) + OUT
    S['k_crossings_query'] = u8(5) + u8(1) + HUMP + opts(zeroed=True) + u8(0) + OUT
    S['k_crossings_esize'] = u8(5) + u8(2) + HUMP + opts(g=0.002) + OUT
    S['vg_table'] = u8(6) + u8(100) + EXERCISE + opts(k_points=60) + u8(2) + OUT
    S['vg_table_query_max'] = u8(6) + u8(0) + EXERCISE + opts() + u8(0) + ibad(8) + OUT
    S['vg_table_esize'] = u8(6) + u8(100) + EXERCISE + opts(k_points=40) + u8(0) + OUT
    quartic = u8(5) + b''.join(u8(0) + dbl(c) for c in (1.0, -10.0, 35.0, -50.0, 24.0))
    S['poly_quartic'] = u8(7) + quartic + OUT
    S['poly_double_root'] = u8(7) + u8(3) + b''.join(u8(0) + dbl(c) for c in (1.0, -2.0, 1.0)) + OUT
    S['poly_degree8_complex'] = u8(7) + u8(9) + b''.join(u8(200) + dbl(c) + dbl(0.5 * c - 1.0)
                                                         for c in (1.0, 0.5, -2.0, 3.0, 0.1, -1.0, 2.0, 0.0, 4.0)) + OUT
    S['poly_tiny_leading'] = u8(7) + u8(2) + u8(0) + special('dblmin') + u8(0) + dbl(-5.0) + OUT
    S['sdof'] = u8(8) + dbl(-0.8) + dbl(3000.0) + opts(k=(1e-4, 0.2)) + OUT
    S['sdof_callback_fails'] = u8(8) + dbl(-0.8) + dbl(3000.0) + opts(k=(1e-4, 0.2), aero=(1, 50, 0, -0.8)) + OUT
    ss = steady_section(10.0, 0.5, 0.1, 0.3, 1e4, 2e3, 1.0, 0.1, 6.28)
    S['steady'] = u8(9) + u8(0) + ss + OUT + OUT
    S['steady_roots'] = u8(10) + u8(0) + ss + dbl(500.0) + OUT + OUT
    S['steady_bad_field'] = u8(9) + u8(0) + steady_section(10.0, 0.5, 0.1, 0.3, 1e4, 2e3, 1.0, 0.1, 6.28,
                                                             edit=(2, dbl(-1.0))) + OUT + OUT
    S['p_roots'] = u8(11) + dbl(2.0) + EXERCISE + opts() + OUT
    S['p_method_steady'] = u8(12) + EXERCISE + opts(p_aero=1) + OUT
    S['p_method_quasi'] = u8(12) + EXERCISE + opts() + OUT
    S['pk'] = u8(13) + dbl(2.0) + EXERCISE + opts() + OUT
    S['pk_huge_speed'] = u8(13) + special('1e308') + EXERCISE + opts() + OUT
    S['pk_method'] = u8(14) + EXERCISE + opts(v_points=100) + OUT
    S['pk_method_callback'] = u8(14) + EXERCISE + opts(aero=(0, 0, 0, -0.2), v_points=60) + OUT
    S['pk_method_hump'] = u8(14) + HUMP + opts(g=0.002, v=(0.5, 6.0), v_points=80) + OUT
    S['pk_table'] = u8(15) + u8(5) + EXERCISE + opts() + b''.join(dbl(v) for v in (0.5, 1.0, 1.5, 2.0)) + OUT + OUT
    S['isa'] = u8(16) + dbl(11000.0) + OUT
    S['isa_edges'] = u8(16) + dbl(86000.0) + OUT
    S['wing_section'] = u8(17) + dbl(1.225) + WING + OUT + OUT
    S['match_point'] = u8(18) + dbl(5000.0) + WING + opts(compressibility=1, k_points=100) + OUT
    S['sdof_match_point'] = u8(19) + dbl(3000.0) + wing(0.5, 50.0, -0.8, -0.7, 42.8, 10.0, 0.0) + \
        opts(k=(1e-4, 0.2), k_points=100) + OUT
    S['boundary'] = u8(20) + u8(4) + WING + opts(compressibility=1, k_points=48, max_iter=16) + \
        dbl(0.0) + dbl(5000.0) + dbl(10000.0) + OUT + OUT
    S['altitude_for_speed'] = u8(21) + dbl(110.0) + WING + opts(k_points=32) + OUT
    S['altitude_for_mach'] = u8(22) + dbl(0.35) + WING + opts(compressibility=1, k_points=32, max_iter=12) + OUT
    S['eigenvalues_3'] = u8(23) + u8(4) + u8(0) + b''.join(u8(200) + dbl(x) + dbl(0.1 * x)
                                                           for x in (4, 1, 0, 1, 3, 1, 0, 1, 2)) + OUT + OUT
    S['eigenvalues_16'] = u8(23) + u8(17) + u8(0) + b''.join(u8(100) + dbl(((7 * i) % 11) - 5.0)
                                                             for i in range(256)) + OUT + OUT
    S['modal_aero'] = u8(24) + modal() + dbl(0.3) + OUT + OUT
    S['modal_aero_table_spline'] = u8(24) + modal(table=(12, 15, 0.0, 0.1, 1)) + dbl(0.55) + OUT + OUT
    S['modal_k_method'] = u8(25) + modal() + opts(allow_aero=False) + OUT
    S['modal_k_method_16'] = u8(25) + modal(n=16, coup=0.05) + opts(k_points=48, max_iter=12, allow_aero=False) + OUT
    S['modal_k_method_table'] = u8(25) + modal(table=(14, 15, 0.0, 0.08, 0)) + opts(allow_aero=False) + OUT
    S['modal_k_method_damped'] = u8(25) + modal(g=(0.01, 0.02)) + opts(g=0.01, allow_aero=False) + OUT
    S['modal_k_crossings_hump'] = u8(26) + modal(sec=HUMP) + u8(5) + opts(g=0.002, allow_aero=False) + OUT
    S['modal_vg_table'] = u8(27) + modal(n=3, coup=0.1) + u8(100) + opts(k_points=60, allow_aero=False) + u8(2) + OUT
    S['modal_pk'] = u8(28) + modal() + dbl(1.0) + opts(allow_aero=False) + OUT
    S['modal_pk_5'] = u8(28) + modal(n=5, coup=0.1) + dbl(1.5) + opts(max_iter=12, v_points=8, allow_aero=False) + OUT
    S['modal_pk_method'] = u8(29) + modal() + opts(v=(1.0, 10.0), v_points=40, allow_aero=False) + OUT
    S['modal_pk_method_callback_fails'] = u8(29) + modal(mode=1, frm=40) + \
        opts(v=(1.0, 10.0), v_points=40, allow_aero=False) + OUT
    S['modal_pk_crossings'] = u8(30) + modal(sec=HUMP) + u8(4) + opts(g=0.002, v=(1.0, 20.0), v_points=40,
                                                                       allow_aero=False) + OUT
    S['modal_bad_n'] = u8(25) + modal(hostile=1) + opts(allow_aero=False) + OUT
    # fuzz finding of 0.7.0: a modal system whose root distances overflow to
    # infinity left the many-root assignment with an unset index (fixed)
    S['regress_assign_overflow'] = base64.b64decode('GcgP8JqZmZmZmcm/8JqZmZmZmbk/8PCamZmZmZm5v/AAAAA/8PC4HoXrUbjOP/CamZmZmWGZ2T/wAAAAAAAA8D/wAAAAAAAA8D/wAAAAAAAA8D/wmpmZmZmZqT8AAAAAAAAAAgAAAAAuAAAACwAABPAimZmZmVG4zj/wmj8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA8AAAAAAAAgAAAMIAlgAAlgCWAAAAIpmZmQ==')
    S['divergence'] = u8(31) + HUMP + opts() + OUT
    S['divergence_callback'] = u8(31) + HUMP + opts(aero=(0, 0, 0, 0.2)) + OUT
    S['modal_divergence'] = u8(32) + modal(sec=HUMP) + opts(allow_aero=False) + OUT
    S['modal_divergence_table'] = u8(32) + modal(table=(12, 15, 0.0, 0.1, 1)) + opts(allow_aero=False) + OUT
    return S


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), 'corpus')
    os.makedirs(out, exist_ok=True)
    S = seeds()
    for name in sorted(S):
        with open(os.path.join(out, 'seed_' + name), 'wb') as f:
            f.write(S[name])
    print('%d seeds in %s' % (len(S), out))


if __name__ == '__main__':
    main()
