#!/usr/bin/env python3
"""Loop-gain analysis of a two-way inertia coupling between a floating-frame structure and its
carrying body (docs/theory/coupling.md section 6, "Two-way inertia coupling: the loop analysed").

Model: a free body of mass M (its mass includes the structure's, as in the coupled loop) carrying
one elastic mode of modal mass m = mu M and frequency omega, integrated like the coupled loop: the
structure by the trapezoidal rule with the step h (Omega = omega h), its inertial load -m a_b
taken from the body's acceleration known before the step, and the body loaded back by the
relative motion's reaction -dS/dt (delivered exactly over the step: the body's velocity change is
-mu (w_{n+1} - w_n), momentum conserved). No soil: the loop body -> inertial load -> structure ->
reaction -> body alone. Prints the spectral radius of the one-step map (state d, w, a, A): above 1
the coupling runs away.

    python3 verification/coupling/inertia_coupling_loop.py

Schemes:
- "explicit, as tried": the start reaction -m a_n at the body's first kick, the structure's end
  load with that kick's acceleration, its restart with the body's mean acceleration of the last
  step (the experiment of docs/theory/coupling.md that ran away);
- "self-recoil implicit (mu_model)": the structure's step carries the recoil of a free body of
  mass ratio mu_model implicitly (effective modal mass m (1 - mu_model); for a finite-element
  structure M - M Phi M_b^-1 Phi^T M, a rank-6 change of the step matrix), and takes from the
  body only the rest of the body's mean acceleration of the last step,
  A_prev + mu_model * mean(a). mu_model = mu is the monolithic trapezoidal rule of the pair.
"""
import numpy as np


def explicit_as_tried(om, mu, x):
    d, w, _, a_prev_body = x
    a0 = -a_prev_body - om**2 * d          # restart with the body's last mean acceleration
    a_end_body = -mu * a0                   # the first kick's acceleration (start reaction / M)
    d1 = (d + w + 0.25 * (a0 - a_end_body)) / (1.0 + 0.25 * om**2)
    a1 = -a_end_body - om**2 * d1
    w1 = w + 0.5 * (a0 + a1)
    return np.array([d1, w1, a1, -mu * (w1 - w)])


def self_recoil_implicit(om, mu, mu_model, x):
    d, w, a_mean_prev, a_prev_body = x
    external = a_prev_body + mu_model * a_mean_prev  # the body's acceleration less the modelled recoil
    me = 1.0 - mu_model
    a0 = (-external - om**2 * d) / me
    d1 = (d + w + 0.25 * (a0 - external / me)) / (1.0 + 0.25 * om**2 / me)
    a1 = (-external - om**2 * d1) / me
    w1 = w + 0.5 * (a0 + a1)
    return np.array([d1, w1, 0.5 * (a0 + a1), -mu * (w1 - w)])


def spectral_radius(step):
    j = np.column_stack([step(np.eye(4)[i]) for i in range(4)])
    return max(abs(np.linalg.eigvals(j)))


def main():
    omegas = [0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0, 1000.0]
    print("explicit, as tried: spectral radius per step")
    print("  mu     " + " ".join(f"{o:>8g}" for o in omegas) + "   (Omega = omega h)")
    for mu in (0.001, 0.01, 0.05, 0.1, 0.3):
        print(f"  {mu:<6g} " + " ".join(
            f"{spectral_radius(lambda x: explicit_as_tried(o, mu, x)):8.4f}" for o in omegas))
    grid = np.logspace(-2, 5, 141)
    mus = (0.01, 0.05, 0.1, 0.3, 0.5, 0.8, 0.9, 0.95)
    print("\nself-recoil implicit: largest spectral radius over Omega in [1e-2, 1e5]")
    print("  mu_model \\ mu " + " ".join(f"{m:>7g}" for m in mus))
    for mm in (0.0, 0.05, 0.1, 0.3, 0.5, 0.8, 0.9, 0.95):
        row = [max(spectral_radius(lambda x: self_recoil_implicit(o, m, mm, x)) for o in grid)
               for m in mus]
        print(f"  {mm:<13g} " + " ".join(f"{r:7.4f}" for r in row))
    # The stability region, checked on a finer set of (mu_model, mu) than the table.
    agree = total = 0
    for mm in np.linspace(0.0, 0.95, 20):
        for m in np.linspace(0.01, 0.95, 20):
            stable = max(spectral_radius(lambda x: self_recoil_implicit(o, m, mm, x))
                         for o in grid[::4]) <= 1.0 + 1e-9
            predicted = 2.0 * mm - 1.0 <= m + 1e-12 and m <= mm + 1e-12
            agree += stable == predicted
            total += 1
    print(f"\nstable (radius <= 1 + 1e-9) where 2 mu_model - 1 <= mu <= mu_model: "
          f"{agree} of {total} (mu_model, mu) pairs agree")


if __name__ == "__main__":
    main()
