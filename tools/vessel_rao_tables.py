#!/usr/bin/env python3
"""Writes resources/vessels/{semisub,drillship}.csv: the built-in heave RAOs.

One-degree-of-freedom heave in long-crested deep-water waves (Journee & Massie, Offshore
Hydromechanics, TU Delft 2001, ch. 6; Faltinsen, Sea Loads on Ships and Offshore Structures,
1990, ch. 5): the Froude-Krylov force of the wave pressure at an effective depth d, on a body
with waterplane area A_w, mass M, heave added mass A and a linear damping ratio zeta:
    C = rho g A_w,  k = omega^2 / g,  B = 2 zeta sqrt(C (M + A))
    H(omega) = C exp(-k d) / (C - (M + A) omega^2 + i B omega)      (m/m)
    T_n = 2 pi sqrt((M + A) / C)
Usage: tools/vessel_rao_tables.py resources/vessels
"""
import cmath
import math
import sys

RHO, G = 1025.0, 9.81
VESSELS = {
    "semisub": dict(
        title="generic 4-column semisubmersible drilling rig, operating draft",
        dims="4 columns 12 m x 12 m (A_w = 576 m^2), displacement 39 000 m^3 (M = 4.0e7 kg), "
             "pontoon added mass A = 0.6 M, pontoon depth d = 20 m, zeta = 0.2 "
             "(linearised viscous damping of the pontoons)",
        A_w=576.0, M=4.0e7, A=2.4e7, d=20.0, zeta=0.2),
    "drillship": dict(
        title="generic drillship, 228 m x 42 m x 12 m draft, head seas",
        dims="A_w = 7500 m^2 (waterplane coefficient 0.78), displacement 97 600 m^3 "
             "(M = 1.0e8 kg), added mass A = 1.0 M, effective pressure depth d = 18 m, zeta = 0.35 "
             "(radiation damping of a ship hull in heave)",
        A_w=7500.0, M=1.0e8, A=1.0e8, d=18.0, zeta=0.35),
}
PERIODS = [3.0 + 0.5 * i for i in range(75)]  # 3 ... 40 s


def rao(v, period):
    w = 2.0 * math.pi / period
    c = RHO * G * v["A_w"]
    m = v["M"] + v["A"]
    b = 2.0 * v["zeta"] * math.sqrt(c * m)
    return c * math.exp(-w * w / G * v["d"]) / complex(c - m * w * w, b * w)


def main(out_dir):
    for name, v in VESSELS.items():
        tn = 2.0 * math.pi * math.sqrt((v["M"] + v["A"]) / (RHO * G * v["A_w"]))
        peak = max(PERIODS, key=lambda t: abs(rao(v, t)))
        lines = [
            f"# Built-in vessel '{name}': {v['title']}.",
            "# Heave RAO of the one-degree-of-freedom model of tools/vessel_rao_tables.py",
            "# (Journee & Massie, Offshore Hydromechanics, 2001, ch. 6; Faltinsen, Sea Loads, 1990,",
            "# ch. 5): H = C exp(-k d) / (C - (M + A) w^2 + i B w), C = rho g A_w, k = w^2/g,",
            "# B = 2 zeta sqrt(C (M + A)), rho = 1025 kg/m^3, g = 9.81 m/s^2.",
            f"# {v['dims']}.",
            f"# Checked figures: natural period T_n = {tn:.2f} s; |H| at T_n = {abs(rao(v, tn)):.3f};"
            f" largest |H| = {abs(rao(v, peak)):.3f} at {peak:.1f} s;",
            f"# |H(10 s)| = {abs(rao(v, 10.0)):.3f}, |H(40 s)| = {abs(rao(v, 40.0)):.3f};"
            " phase -90 deg at T_n (a lag).",
            "# A generic vessel for comparisons, not a hydrodynamic analysis of a real hull.",
            "period_s,amplitude_m_per_m,phase_deg",
        ]
        for t in PERIODS:
            h = rao(v, t)
            lines.append(f"{t:.1f},{abs(h):.6f},{math.degrees(cmath.phase(h)):.4f}")
        with open(f"{out_dir}/{name}.csv", "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
