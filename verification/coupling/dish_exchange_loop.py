#!/usr/bin/env python3
"""One sphere on one dish mode through the multi-rate soil-structure exchange as the long step
made it before the dishes stepped at the DEM step (docs/theory/coupling.md section 7, "The second
loop at k = 4 found by measurement"): a record that a single contact does not show the loop.

Model (linear, about an equilibrium): a dish mode of modal mass m_d and frequency f_d (the
structure, trapezoidal rule at the long step h = k dt) pressed on one sphere of mass m_p (velocity
Verlet at the DEM step dt, on a bed spring k_g) through the linearised normal Hertz contact, spring
S_n and damper gamma_n. The exchange as in CoupledSimulation::long_step(): restart under the last
DEM step's force F_0 plus the carried correction c; the trial step with F_0 + c at both ends and
the contact's slope K_c = S_n + 2/h gamma_n about u_n + h v_n; the soil's k DEM steps along the
linear path from u_n to the trial (the chord's velocity, the trial's at the last DEM step); the end
load 2/k sum - F_0 (- c for k > 1); the final implicit step about the trial; c = -K_c (u - u_trial).
Prints the largest spectral radius of the one-long-step map over a grid of (m_d, f_d, k_g), for
k = 1..4, with the slope as the code has it and scaled (a wrong slope).

    python3 verification/coupling/dish_exchange_loop.py
"""
import numpy as np

DT = 5.8725e-5                 # s, the quick scene's DEM step
SPHERE_MASS = 0.52             # kg, R = 45 mm at 1370 kg/m^3
CONTACT_STIFFNESS = 7e5        # N/m, S_n of a ~500 N Hertz contact of such a sphere on steel
BETA = np.log(0.1) / np.sqrt(np.log(0.1) ** 2 + np.pi ** 2)  # restitution 0.1
CONTACT_DAMPING = 2 * np.sqrt(5 / 6) * abs(BETA) * np.sqrt(CONTACT_STIFFNESS * SPHERE_MASS)


def long_step_map(md, kd, kg, k, slope_scale=1.0):
    h, s_n, g, mp = k * DT, CONTACT_STIFFNESS, CONTACT_DAMPING, SPHERE_MASS
    kc = slope_scale * (s_n + 2.0 / h * g)
    keff = kd + 4.0 / h ** 2 * md

    def step(x):
        u, v, _, c, f0, zp, vp, ap = x
        a = (f0 + c - kd * u) / md                       # restart
        hist = md * (4 / h ** 2 * (u + h * v) + a)
        ut = (f0 + c + hist + kc * (u + h * v)) / (keff + kc)   # trial
        vt = v + 0.5 * h * (4 / h ** 2 * (ut - u - h * v))
        total = 0.5 * f0
        f = f0
        for j in range(1, k + 1):                      # the soil's DEM steps
            vph = vp + 0.5 * DT * ap
            zp = zp + DT * vph
            xd, vd = (u + j / k * (ut - u), (ut - u) / h) if j < k else (ut, vt)
            f = s_n * (zp - xd) + g * (vph - vd)        # on the dish; the sphere gets -f
            ap = (-kg * zp - f) / mp
            vp = vph + 0.5 * DT * ap
            total += (1.0 if j < k else 0.5) * f
        fend = 2.0 / k * total - f0 - (c if k > 1 else 0.0)
        u1 = (fend + hist + kc * ut) / (keff + kc)     # final step, implicit about the trial
        a1 = 4 / h ** 2 * (u1 - u - h * v) - a
        return np.array([u1, v + 0.5 * h * (a + a1), a1, -kc * (u1 - ut), f, zp, vp, ap])

    return step


def spectral_radius(step):
    j = np.column_stack([step(e) for e in np.eye(8)])
    return max(abs(np.linalg.eigvals(j)))


def main():
    grid = [(md, fd, kg) for md in (2.5e-3, 1e-2, 3e-2, 1e-1, 0.3)
            for fd in (100.0, 300.0, 1000.0, 3000.0, 1e4) for kg in (0.0, 7e5, 3e6, 1e7)]
    print(f"gamma_n = {CONTACT_DAMPING:.1f} N s/m; largest spectral radius over {len(grid)} "
          "(m_d, f_d, k_g)")
    print("slope scale    k = 1     k = 2     k = 3     k = 4")
    for scale in (0.25, 0.5, 1.0, 2.0, 4.0):
        row = [max(spectral_radius(long_step_map(md, md * (2 * np.pi * fd) ** 2, kg, k, scale))
                   for md, fd, kg in grid) for k in (1, 2, 3, 4)]
        print(f"  {scale:<10g}" + " ".join(f"{r:9.6f}" for r in row))


if __name__ == "__main__":
    main()
