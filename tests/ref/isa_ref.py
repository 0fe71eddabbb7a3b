#!/usr/bin/python3
"""Independent reference model of the US Standard Atmosphere 1976 below 86 km.

Written from docs/theory.md ("Mach and altitude"), not from flutter.h.
mpmath at 30 significant digits.

    H   = r0 h / (r0 + h)                      geopotential from geometric altitude
    T   = T_b + L_b (H - H_b)                  in layer b
    p   = p_b exp(-g0 (H - H_b) / (R T_b))     L_b = 0
    p   = p_b (T_b / T) ** (g0 / (R L_b))      L_b != 0
    rho = p / (R T),   c = sqrt(gamma R T)

Layer-base pressures p_b are obtained by integrating up from sea level with the
same formulas (nothing is taken from a printed table).  Below 0 m the first
layer (L = -6.5 K/km) is extended downwards, as the standard's Table I does.

Usage:
    isa_ref.py                 write tests/data/isa_model.txt
    isa_ref.py --check-table   compare tests/data/isa1976.txt (printed values)
                               with the model, in units of the last printed digit
    import isa_ref; isa_ref.isa(h) -> (T, p, rho, c) as mpmath mpf
"""
import os
import sys

import mpmath as mp

mp.mp.dps = 30

R0 = mp.mpf(6356766)          # m, effective earth radius
G0 = mp.mpf('9.80665')        # m/s^2
R = mp.mpf('287.05287')       # J/(kg K)
GAMMA = mp.mpf('1.4')
T_SL = mp.mpf('288.15')       # K
P_SL = mp.mpf(101325)         # Pa

# geopotential base heights [m] and lapse rates [K/m]
H_BASE = [mp.mpf(0), mp.mpf(11000), mp.mpf(20000), mp.mpf(32000),
          mp.mpf(47000), mp.mpf(51000), mp.mpf(71000), mp.mpf(84852)]
LAPSE = [mp.mpf('-6.5') / 1000, mp.mpf(0), mp.mpf('1.0') / 1000,
         mp.mpf('2.8') / 1000, mp.mpf(0), mp.mpf('-2.8') / 1000,
         mp.mpf('-2.0') / 1000]


def _layer_step(Tb, pb, L, dH, R):
    """Temperature and pressure dH above a layer base (Tb, pb), lapse L."""
    T = Tb + L * dH
    if L == 0:
        p = pb * mp.exp(-G0 * dH / (R * Tb))
    else:
        p = pb * (Tb / T) ** (G0 / (R * L))
    return T, p


_BASES = {}


def _bases(R):
    """Layer-base temperatures and pressures, integrated up from sea level."""
    key = mp.nstr(R, 25)
    if key not in _BASES:
        Tb, pb = [T_SL], [P_SL]
        for i in range(len(LAPSE) - 1):
            T, p = _layer_step(Tb[i], pb[i], LAPSE[i],
                               H_BASE[i + 1] - H_BASE[i], R)
            Tb.append(T)
            pb.append(p)
        _BASES[key] = (Tb, pb)
    return _BASES[key]


T_BASE, P_BASE = _bases(R)

# The standard's 86 km geometric is 84.85205 km geopotential, a little above the
# rounded base 84.852 km: the last layer (-2.0 K/km) is used up to 86 km geometric.
H_TOP = R0 * 86000 / (R0 + 86000)


def geopotential(h):
    h = mp.mpf(h)
    return R0 * h / (R0 + h)


def geometric(H):
    """Inverse of geopotential(): h = r0 H / (r0 - H)."""
    H = mp.mpf(H)
    return R0 * H / (R0 - H)


def isa_geopotential(H, R=R):
    H = mp.mpf(H)
    if H > H_TOP:
        raise ValueError("above 86 km geometric")
    Tb, pb = _bases(R)
    i = 0
    while i + 1 < len(LAPSE) and H >= H_BASE[i + 1]:
        i += 1
    T, p = _layer_step(Tb[i], pb[i], LAPSE[i], H - H_BASE[i], R)
    rho = p / (R * T)
    c = mp.sqrt(GAMMA * R * T)
    return T, p, rho, c


def isa(h, R=R):
    """Geometric altitude h [m] -> (T [K], p [Pa], rho [kg/m^3], c [m/s]).

    R defaults to docs/theory.md's 287.05287; R_US76 gives the 1976 document's
    own R*/M0 (used only by check_printed_table, for comparison)."""
    return isa_geopotential(geopotential(h), R)


# The 1976 document's R*/M0 = 8314.32/28.9644 = 287.053072..., which differs from
# docs/theory.md's 287.05287 (the ISO 2533 / ICAO value, M = 28.964420) by 7e-7.
R_US76 = mp.mpf('8314.32') / mp.mpf('28.9644')


def altitudes():
    """60 geometric altitudes from -5000 to 86000 m, including the layer
    boundaries (in geometric altitude) and points 1 m either side of each."""
    hs = set()
    for h in [-5000, -2000, 0, 1000, 2000, 3000, 5000, 6000, 8000, 9000,
              10000, 12000, 15000, 20000, 25000, 30000, 35000, 40000, 45000,
              55000, 60000, 65000, 75000, 80000, 86000]:
        hs.add(mp.mpf(h))
    for Hb in H_BASE[1:]:
        hb = geometric(Hb)
        if Hb == H_BASE[-1]:
            # 84.852 km geopotential is 85999.95 m geometric; the model stops
            # at 86000 m, so only points below are added
            hs.add(hb)
            hs.add(hb - 1)
            hs.add(hb - 100)
            continue
        hs.add(hb)
        hs.add(hb - 1)
        hs.add(hb + 1)
        hs.add(hb - 10)
        hs.add(hb + 10)
    hs.add(mp.mpf(-1))
    hs.add(mp.mpf(1))
    hs = sorted(hs)
    assert len(hs) == 60, len(hs)
    return hs


def fmt(x, n=16):
    """n significant digits, exponent form, trailing zeros kept."""
    if x == 0:
        return "0.0"
    return mp.nstr(x, n, strip_zeros=False, min_fixed=1, max_fixed=0)


def _count(text):
    """Place value of the last printed digit of a number written as text."""
    mant, _, exp = text.lower().partition('e')
    dec = len(mant.split('.')[1]) if '.' in mant else 0
    return mp.mpf(10) ** (int(exp or 0) - dec)


def check_printed_table(path):
    """Compare tests/data/isa1976.txt (printed values) with this model.

    Prints, for each printed number, (model - printed) in units of its last
    printed digit ("counts"), with docs/theory.md's R and with the 1976
    document's R*/M0.  Returns the largest |counts| seen with each R."""
    worst = {'R': 0, 'R_US76': 0}
    print("%8s  %s" % ("h", "counts off (T p rho c), R=287.05287 | R=R*/M0"))
    for line in open(path):
        if line.startswith('#') or not line.strip():
            continue
        fields = line.split()
        h = mp.mpf(fields[0])
        row = []
        for name, Rv in (('R', R), ('R_US76', R_US76)):
            model = isa(h, Rv)
            offs = []
            for text, m in zip(fields[1:], model):
                if text == 'nan':
                    offs.append('   --')
                    continue
                off = (m - mp.mpf(text)) / _count(text)
                worst[name] = max(worst[name], abs(off))
                offs.append('%+5.2f' % float(off))
            row.append(' '.join(offs))
        print("%8s  %s | %s" % (fields[0], row[0], row[1]))
    print("largest |counts|: R=287.05287 %.2f, R=R*/M0 %.2f"
          % (float(worst['R']), float(worst['R_US76'])))
    return worst


def self_checks():
    """Assertions on the model itself (run before writing anything)."""
    T, p, rho, c = isa(0)
    assert T == T_SL and p == P_SL
    assert abs(rho - mp.mpf('1.22500001812428783292')) < mp.mpf('1e-20')
    assert abs(c - mp.mpf('340.29398802608899455')) < mp.mpf('1e-17')
    # layer-base temperatures (docs/theory.md lapse rates)
    for Tb, want in zip(T_BASE, ['288.15', '216.65', '216.65', '228.65',
                                 '270.65', '270.65', '214.65', '186.946']):
        assert abs(Tb - mp.mpf(want)) < mp.mpf('1e-25'), (Tb, want)
    # base pressures against the standard's Table 4 as printed (5 figures,
    # apparently truncated: 110.90 where the equations give 110.906): a
    # coarse sanity check only
    for pb, want in zip(P_BASE, ['101325', '22632', '5474.8', '868.01',
                                 '110.90', '66.938', '3.9564']):
        assert abs(pb / mp.mpf(want) - 1) < mp.mpf('1e-4'), (pb, want)
    # continuity at every boundary, approached from both sides
    for Hb in H_BASE[1:-1]:
        hb = geometric(Hb)
        lo = isa(hb - mp.mpf('1e-15'))
        hi = isa(hb + mp.mpf('1e-15'))
        for u, v in zip(lo, hi):
            assert abs(u / v - 1) < mp.mpf('1e-18')
    # geometric/geopotential round trip
    for h in (-5000, 11019, 86000):
        assert abs(geometric(geopotential(h)) - h) < mp.mpf('1e-20')


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    table = os.path.join(here, '..', 'data', 'isa1976.txt')
    self_checks()
    if len(sys.argv) > 1 and sys.argv[1] == '--check-table':
        check_printed_table(table)
        return 0
    if os.path.exists(table):
        worst = check_printed_table(table)
        # printed values vs the model, in last-digit counts (see isa1976.txt):
        # with the document's own R*/M0 only the 84 km density misprint
        # exceeds one count; with docs/theory.md's R the 71-85 km densities
        # reach 2.04 counts
        assert worst['R_US76'] <= mp.mpf('1.3'), worst
        assert worst['R'] <= mp.mpf('2.1'), worst
    hs = altitudes()
    out = os.path.join(here, '..', 'data', 'isa_model.txt')
    lines = [
        "# US Standard Atmosphere 1976 model values, 16 significant digits",
        "# source: tests/ref/isa_ref.py (mpmath, 30 digits), written from",
        "#   docs/theory.md 'Mach and altitude': H = r0 h/(r0+h),",
        "#   r0 = 6356766 m, g0 = 9.80665, R = 287.05287, gamma = 1.4,",
        "#   288.15 K, 101325 Pa, bases 0 11 20 32 47 51 71 84.852 km (geopotential),",
        "#   lapse -6.5 0 +1.0 +2.8 0 -2.8 -2.0 K/km; below 0 m the first layer",
        "#   is extended.  Layer boundaries appear at their geometric altitude",
        "#   r0 H_b/(r0 - H_b) (rounded to 16 digits; every row is evaluated at",
        "#   exactly the printed h) and 1 m and 10 m either side.  The last",
        "#   layer (-2.0 K/km) is used up to 86000 m geometric (84852.05 m",
        "#   geopotential), slightly past its nominal top 84852 m.",
        "# for a relative comparison of the C implementation at ~1e-12",
        "# columns: h_geometric_m T_K p_Pa rho_kgm3 c_ms",
    ]
    for h in hs:
        h = mp.mpf(fmt(h))   # evaluate at exactly the printed altitude
        T, p, rho, c = isa(h)
        lines.append(' '.join(fmt(v) for v in (h, T, p, rho, c)))
    with open(out, 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print("wrote %s (%d rows)" % (os.path.normpath(out), len(hs)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
