#!/usr/bin/env python3
"""High-precision oracle values for the numerically hard cases of physics.md section 5.

Every input is an f64 (a Python float), converted exactly to an mpmath number, and each law is
evaluated in its plain textbook form at 150 significant digits, where cancellation does not
matter. The Rust test `tests/hard_cases.rs` evaluates the crate's f64 forms at the same inputs
and compares with the tolerance given per case.

Run:  python3 tools/oracles/forces_hard_cases.py > tests/data/forces_hard_cases.csv
Needs: mpmath (pip install mpmath).
"""
import sys
from mpmath import mp, mpf, sqrt, log, pi, sin, cos, asin, acos, findroot, cbrt

mp.dps = 150


def m(x):
    return mpf(float(x))


def theta_rad(deg):
    return m(deg) * pi / 180


# --- energy route (seed Eq. 4-1, 4-19, 4-20) ---------------------------------------------------
def energy_route_sp(R, V, deg, g, H):
    R, V, g, H, t = m(R), m(V), m(g), m(H), theta_rad(deg)
    d = -H + sqrt(H * H + V / (pi * R))
    a = sqrt(2 * d / R)
    first = 4 * pi * g * R * cos(t) / (1 + H / d) if d > 0 else (4 * pi * g * R * cos(t) if H == 0 else 0)
    return first + 2 * pi * g * R * sin(a) * sin(t + a)


def energy_route_ss(R1, R2, V, deg, g, H):
    R1, R2, V, g, H, t = m(R1), m(R2), m(V), m(g), m(H), theta_rad(deg)
    if R2 == mp.inf:
        Rs = 2 * R1
    else:
        Rs = 2 * R1 * R2 / (R1 + R2)
    small = min(R1, R2)
    d = (H / 2) * (-1 + sqrt(1 + 2 * V / (pi * Rs * H * H))) if H > 0 else sqrt(V / (2 * pi * Rs))
    a = sqrt(2 * d / Rs)
    a1 = a * Rs / small
    first = 2 * pi * Rs * g * cos(t) / (1 + H / (2 * d))
    return first + 2 * pi * g * small * sin(a1) * sin(t + a1)


# --- full Hamaker forms (Table 3-1, Eq. 3-3) ----------------------------------------------------
def vdw_ss_w(A, R1, R2, H):
    A, R1, R2, H = m(A), m(R1), m(R2), m(H)
    r = R1 + R2 + H
    p = r * r - (R1 + R2) ** 2
    q = r * r - (R1 - R2) ** 2
    return -(A / 6) * (2 * R1 * R2 / p + 2 * R1 * R2 / q + log(p / q))


def vdw_ss_f(A, R1, R2, H):
    A, R1, R2, H = m(A), m(R1), m(R2), m(H)
    r = R1 + R2 + H
    p = r * r - (R1 + R2) ** 2
    q = r * r - (R1 - R2) ** 2
    return (A / 6) * 64 * R1 ** 3 * R2 ** 3 * r / (p * p * q * q)


def vdw_sp_w(A, R, H):
    A, R, H = m(A), m(R), m(H)
    return -(A / 6) * (R / H + R / (H + 2 * R) + log(H / (H + 2 * R)))


def vdw_sp_f(A, R, H):
    A, R, H = m(A), m(R), m(H)
    return 2 * A * R ** 3 / (3 * H * H * (H + 2 * R) ** 2)


# --- Kelvin meniscus, caps, jump-in -------------------------------------------------------------
def kelvin_sp(R, g, deg, r, H):
    R, g, r, H, t = m(R), m(g), m(r), m(H), theta_rad(deg)
    f = 4 * pi * g * R * cos(t) * (1 - H / (2 * r * cos(t)))
    return f if f > 0 else mpf(0)


def cap_volume(h, deg):
    h, t = m(h), theta_rad(deg)
    return pi * h ** 3 / 3 * (2 + cos(t)) / (1 - cos(t))


def jump_in_deg(V, Hc):
    V, Hc = m(V), m(Hc)
    Q = 12 * V / (pi * Hc ** 3)
    return acos((Q - 2) / (Q + 1)) * 180 / pi


# --- pressure difference (Eq. 3-7 ... 3-21), sphere-plate with theta_s = theta_p ----------------
def pressure_force(R, g, t, cs, x, Hb):
    a = asin(x)
    return g * R * (2 * pi * x * x * (cos(t + a) + cs) / (2 * Hb + x * x) - pi * x * (1 - 2 * sin(t + a)))


def laplace_cv_sp(R, V, deg, g, H):
    R, V, g, H, t = m(R), m(V), m(g), m(H), theta_rad(deg)
    v = V / (pi * R ** 3)
    Hb = H / R
    x = sqrt(2 * (-Hb + sqrt(Hb * Hb + v)))
    return pressure_force(R, g, t, cos(t), x, Hb)


def laplace_cr_sp(R, V, deg, g, H):
    R, V, g, H, t = m(R), m(V), m(g), m(H), theta_rad(deg)
    v = V / (pi * R ** 3)
    x0 = (4 * v) ** (mpf(1) / 4)
    r = sqrt(v) / (cos(t) + cos(t + asin(x0)))
    Hb = H / R
    gfun = lambda x: x * x - 2 * (r * (cos(t) + cos(t + asin(x))) - Hb)
    # bisection to 60 digits (robust near the end of the branch)
    lo, hi = mpf(0), mpf(1)
    for _ in range(400):
        mid = (lo + hi) / 2
        if gfun(mid) < 0:
            lo = mid
        else:
            hi = mid
    x = (lo + hi) / 2
    return pressure_force(R, g, t, cos(t), x, Hb)


def laplace_cr_rupture(R, V, deg):
    R, V, t = m(R), m(V), theta_rad(deg)
    v = V / (pi * R ** 3)
    x0 = (4 * v) ** (mpf(1) / 4)
    r = sqrt(v) / (cos(t) + cos(t + asin(x0)))
    return r * 2 * cos(t) * R


CASES = []


def case(name, law, args, value, tol, why):
    CASES.append((name, law, args, value, tol, why))


R, g = 25e-6, 0.03
# 1. immersion-height cancellation, H = 0, H^2 underflow
case("ep_sp_cancel", "energy_route_sp", [R, 1e-36, 10.0, g, 1e-6], energy_route_sp(R, 1e-36, 10.0, g, 1e-6), 1e-12,
     "V/(pi R) = 1.3e-32 << H^2 = 1e-12: -H + sqrt(H^2 + c) cancels completely in f64")
case("ep_ss_cancel", "energy_route_ss", [R, R, 1e-36, 10.0, g, 1e-6], energy_route_ss(R, R, 1e-36, 10.0, g, 1e-6), 1e-12,
     "sphere-sphere twin (H/2)(-1 + sqrt(1 + 2V/(pi R H^2))) cancels")
case("ep_sp_h0", "energy_route_sp", [R, 1e-18, 10.0, g, 0.0], energy_route_sp(R, 1e-18, 10.0, g, 0.0), 1e-13,
     "H = 0 exactly: H/d = 0/d, no 0*inf")
case("ep_ss_h0", "energy_route_ss", [R, R, 1e-18, 10.0, g, 0.0], energy_route_ss(R, R, 1e-18, 10.0, g, 0.0), 1e-13,
     "H = 0 exactly in the sphere-sphere form")
case("ep_ss_h_underflow", "energy_route_ss", [R, R, 1e-18, 10.0, g, 1e-170], energy_route_ss(R, R, 1e-18, 10.0, g, 1e-170), 1e-13,
     "H^2 underflows to 0: the textbook form gives 0*inf = NaN")
# 2. V -> 0 and theta -> 90 deg, theta > 90 deg
case("ep_ss_tiny_volume", "energy_route_ss", [R, R, 1e-40, 30.0, g, 0.0], energy_route_ss(R, R, 1e-40, 30.0, g, 0.0), 1e-13,
     "V/R^3 = 6e-27: alpha ~ 1e-7, the Derjaguin limit 2 pi R* gamma cos(theta)")
case("ep_ss_near_90", "energy_route_ss", [R, R, 1e-18, 89.9999999, g, 0.0], energy_route_ss(R, R, 1e-18, 89.9999999, g, 0.0), 1e-12,
     "theta = 89.9999999 deg: cos(theta) from sin(90 - theta); the naive cos loses 9 digits")
case("ep_ss_above_90", "energy_route_ss", [R, R, 1e-18, 100.0, g, 0.0], energy_route_ss(R, R, 1e-18, 100.0, g, 0.0), 1e-13,
     "theta = 100 deg: repulsive (negative) force")
case("kelvin_near_90", "kelvin_sp", [10e-6, 0.0728, 89.9999, 1e-9, 1e-16], kelvin_sp(10e-6, 0.0728, 89.9999, 1e-9, 1e-16), 1e-10,
     "Eq. 3-6 at theta -> 90 deg: written without dividing by cos(theta)")
# 3. extreme radius ratios and the plane as R2 = inf
case("ep_ss_ratio_1e-3", "energy_route_ss", [1e-7, 1e-4, 1e-24, 20.0, g, 1e-9], energy_route_ss(1e-7, 1e-4, 1e-24, 20.0, g, 1e-9), 1e-12,
     "R1/R2 = 1e-3: a fine on a coarse particle")
case("ep_ss_ratio_1e-9", "energy_route_ss", [1e-9, 1.0, 1e-30, 20.0, g, 1e-10], energy_route_ss(1e-9, 1.0, 1e-30, 20.0, g, 1e-10), 1e-12,
     "R1/R2 = 1e-9")
case("ep_ss_plane", "energy_route_ss", [R, float("inf"), 1e-18, 20.0, g, 1e-8], energy_route_sp(R, 1e-18, 20.0, g, 1e-8), 1e-13,
     "R2 = inf is the sphere-plane law exactly")
# 4. full Hamaker forms
for H in [1e-15, 1e-12, 4e-10]:
    case(f"vdw_ss_f_contact_{H:g}", "vdw_ss_full_f", [1e-19, 5e-6, 5e-6, H], vdw_ss_f(1e-19, 5e-6, 5e-6, H), 1e-13,
         "H << R: r^2 - (R1+R2)^2 cancels in centre-distance form")
    case(f"vdw_ss_w_contact_{H:g}", "vdw_ss_full_w", [1e-19, 5e-6, 5e-6, H], vdw_ss_w(1e-19, 5e-6, 5e-6, H), 1e-13,
         "H << R energy")
for H in [5e-3, 5e-2, 5.0, 5e3]:
    case(f"vdw_ss_w_far_{H:g}", "vdw_ss_full_w", [1e-19, 5e-6, 5e-6, H], vdw_ss_w(1e-19, 5e-6, 5e-6, H), 1e-12,
         "H >> R: the three energy terms cancel to O((R/H)^6); wrong sign by H ~ 1000 R in f64")
    case(f"vdw_ss_f_far_{H:g}", "vdw_ss_full_f", [1e-19, 5e-6, 5e-6, H], vdw_ss_f(1e-19, 5e-6, 5e-6, H), 1e-12,
         "H >> R force, closed form")
    case(f"vdw_sp_w_far_{H:g}", "vdw_sp_full_w", [1e-19, 5e-6, H], vdw_sp_w(1e-19, 5e-6, H), 1e-12,
         "sphere-plane energy at H >> R: series in x = R/(H+R)")
case("vdw_ss_w_unequal_far", "vdw_ss_full_w", [1e-19, 1e-7, 1e-4, 1e-2], vdw_ss_w(1e-19, 1e-7, 1e-4, 1e-2), 1e-12,
     "unequal radii, far field")
case("vdw_ss_w_unequal_mid", "vdw_ss_full_w", [1e-19, 1e-7, 1e-4, 2e-7], vdw_ss_w(1e-19, 1e-7, 1e-4, 2e-7), 1e-12,
     "unequal radii, H ~ R1, across the series switch")
for H in [1e-6, 3e-6, 1e-5]:
    case(f"vdw_sp_w_switch_{H:g}", "vdw_sp_full_w", [1e-19, 1e-6, H], vdw_sp_w(1e-19, 1e-6, H), 1e-13,
         "sphere-plane energy near the series switch H = 3R")
    case(f"vdw_sp_f_{H:g}", "vdw_sp_full_f", [1e-19, 1e-6, H], vdw_sp_f(1e-19, 1e-6, H), 1e-13, "sphere-plane force")
# 5. caps and contact angles at theta -> 0
case("cap_small_theta", "cap_volume", [10e-9, 1e-6], cap_volume(10e-9, 1e-6), 1e-12,
     "theta = 1e-6 deg: 1 - cos(theta) = 1.5e-16 is 0 in the naive form; 2 sin^2(theta/2) keeps it")
case("cap_3p7", "cap_volume", [10e-9, 3.7], cap_volume(10e-9, 3.7), 1e-13, "the seed's oil on glass")
case("jump_in_small_theta", "jump_in_deg", [1e-18, 1e-9], jump_in_deg(1e-18, 1e-9), 1e-9,
     "large Q: acos((Q-2)/(Q+1)) loses half the digits; 2 asin(sqrt(3/(2(Q+1)))) does not")
# 6. pressure-difference sphere-plate, both boundary conditions
case("laplace_cv_h0", "laplace_cv_sp", [R, 1e-18, 10.0, g, 0.0], laplace_cv_sp(R, 1e-18, 10.0, g, 0.0), 1e-13,
     "constant volume at contact")
case("laplace_cv_far", "laplace_cv_sp", [R, 1e-24, 10.0, g, 1e-6], laplace_cv_sp(R, 1e-24, 10.0, g, 1e-6), 1e-12,
     "constant volume, x^2 = 2v/(H + sqrt(H^2 + v)) with v << H^2")
case("laplace_cr_mid", "laplace_cr_sp", [R, 1e-22, 10.0, g, 0.5e-9], laplace_cr_sp(R, 1e-22, 10.0, g, 0.5e-9), 1e-11,
     "constant radius: implicit x(H) by a bracketed root")
hr = laplace_cr_rupture(R, 1e-22, 10.0)
for frac in ["0.999", "0.999999"]:
    H = float(hr * mpf(frac))
    case(f"laplace_cr_end_{frac}", "laplace_cr_sp", [R, 1e-22, 10.0, g, H], laplace_cr_sp(R, 1e-22, 10.0, g, H), 1e-7,
         f"constant radius at {frac} of the end of its branch (x -> 0)")
H = float(hr * mpf("1.000001"))
case("laplace_cr_beyond", "laplace_cr_sp", [R, 1e-22, 10.0, g, H], mpf(0), 0.0,
     "constant radius just beyond the end of its branch: no root, ruptured, exactly 0")

# 7. derived oracles of physics.md, to 1e-9 and better
def vdw_ratio_equal(A, Rr, H):
    A, Rr, H = m(A), m(Rr), m(H)
    return vdw_ss_f(A, Rr, Rr, H) / (A * Rr / (12 * H * H))


for H in [0.4e-9, 4e-9, 40e-9, 400e-9]:
    case(f"vdw_ratio_5um_{H:g}", "vdw_ratio_equal", [1e-19, 5e-6, H], vdw_ratio_equal(1e-19, 5e-6, H), 1e-11,
         "physics.md 1.1: equal 5 um spheres, full/Derjaguin force ratio")

K_B, H_P = mpf("1.380649e-23"), mpf("6.62607015e-34")


def tabor_winterton(e1, n1, e3, n3, e2, n2, T, nu):
    e1, n1, e3, n3, e2, n2, T, nu = map(m, (e1, n1, e3, n3, e2, n2, T, nu))
    t1 = mpf(3) / 4 * K_B * T * (e1 - e3) / (e1 + e3) * (e2 - e3) / (e2 + e3)
    s1, s2 = sqrt(n1 ** 2 + n3 ** 2), sqrt(n2 ** 2 + n3 ** 2)
    t2 = 3 * H_P * nu / (8 * sqrt(2)) * (n1 ** 2 - n3 ** 2) * (n2 ** 2 - n3 ** 2) / (s1 * s2 * (s1 + s2))
    return t1 + t2


for name, args in [("water", [80.0, 1.333, 1.0, 1.0, 80.0, 1.333, 293.0, 3.0e15]),
                   ("fused_quartz", [3.8, 1.448, 1.0, 1.0, 3.8, 1.448, 293.0, 3.2e15]),
                   ("quartz", [4.5, 1.544, 1.0, 1.0, 4.5, 1.544, 293.0, 3.2e15]),
                   ("fused_quartz_water", [3.8, 1.448, 80.0, 1.333, 3.8, 1.448, 293.0, 3.2e15])]:
    case(f"hamaker_{name}", "tabor_winterton", args, tabor_winterton(*args), 1e-12,
         "physics.md 1.3: Tabor-Winterton Hamaker constant")


def roughness_k(Rr, rms, lam, h0):
    Rr, rms, lam, h0 = map(m, (Rr, rms, lam, h0))
    return 1 / (1 / (1 + 58 * Rr * rms / lam ** 2) + 1 / (1 + mpf("1.82") * rms / h0) ** 2)


for args in [[25e-6, 0.5e-9, 1e-9, 0.3e-9], [25e-6, 0.5e-9, 100e-9, 0.3e-9], [1e-6, 2e-9, 50e-9, 0.4e-9]]:
    case(f"roughness_k_{args[2]:g}_{args[0]:g}", "roughness_k", args, roughness_k(*args), 1e-13,
         "physics.md 1.4: Rabinovich roughness factor K")


def kelvin_radius(gam, vm, T, rh):
    gam, vm, T, rh = map(m, (gam, vm, T, rh))
    return gam * vm / (mpf("8.314462618") * T * log(rh))


for rh in [0.3, 0.5, 0.7, 0.9, 0.999999]:
    case(f"kelvin_radius_{rh:g}", "kelvin_radius", [0.0728, 0.018015 / 998.2, 293.15, rh],
         kelvin_radius(0.0728, 0.018015 / 998.2, 293.15, rh), 1e-13, "physics.md 2.1: Kelvin radius of water")

w = sys.stdout
w.write("# generated by tools/oracles/forces_hard_cases.py (mpmath, 150 digits); do not edit\n")
w.write("case,law,args,expected,rel_tol,why\n")
for name, law, args, value, tol, why in CASES:
    a = " ".join(repr(float(x)) for x in args)
    w.write(f"{name},{law},{a},{mp.nstr(value, 25)},{tol!r},\"{why}\"\n")
