#!/usr/bin/env python3
"""Does a deposited bed come to rest? Reads a `touchdown run` output stem (STEM_history.csv and
STEM.h5, e.g. of scenes/tiny_bed_calibrated.yaml) and prints, against the drop driver's settle
criterion (regolith::generate_bed: kinetic energy < tolerance x M g d_max at two checks in a row),
the kinetic-energy ratio over time, the first time each tolerance is met, and the last frame's
porosity in the core of the bed (2 largest diameters in from the side walls and the floor, below
the lowest of the 9 column tops minus one diameter: a box of pure packing, by Monte Carlo points;
docs/validation.md, "Session 5").

    python3 validation/settle_check.py /tmp/tiny_mu/tiny_bed_calibrated [--gravity 9.81]
"""
import argparse
import csv
import math
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('stem')
    ap.add_argument('--gravity', type=float, default=9.81)
    ap.add_argument('--tolerances', type=float, nargs='+', default=[1e-6, 1e-5, 1e-4])
    a = ap.parse_args()
    import h5py
    with h5py.File(a.stem + '.h5') as f:
        names = sorted(f['frames'].keys())
        last = f['frames'][names[-1]]
        pos = np.array(last['position'])
        rad = np.array(last['radius'])
    rows = list(csv.DictReader(open(a.stem + '_history.csv')))
    t = np.array([float(r['time']) for r in rows])
    ke = np.array([float(r['translational_kinetic_energy']) + float(r['rotational_kinetic_energy']) for r in rows])
    # M g d_max from the spheres (density from the scene is not in the frame: take it from the
    # history's potential energy at t = 0 is not needed; the ratio uses M = sum(rho V) with the
    # density given below).
    return report(a, t, ke, pos, rad)


def report(a, t, ke, pos, rad, density=1370.0):
    volume = 4.0 / 3.0 * math.pi * rad ** 3
    mass = density * volume.sum()
    scale = mass * a.gravity * 2.0 * rad.max()
    ratio = ke / scale
    print(f'{len(rad)} spheres, M g d_max = {scale:.2f} J (density {density} kg/m^3)')
    for tol in a.tolerances:
        hit = None
        for i in range(1, len(t)):
            if ratio[i] < tol and ratio[i - 1] < tol:
                hit = t[i]
                break
        print(f'tolerance {tol:g}: ' + (f'met at t = {hit:.2f} s' if hit is not None else 'never met'))
    for tq in sorted({x for x in (1.0, 2.0, 3.0, 4.0, 5.0) if x < t[-1] - 0.05} | {t[-1]}):
        i = int(np.argmin(abs(t - tq)))
        window = ratio[max(0, i - 50):i + 1]
        print(f't = {t[i]:.2f} s: KE / (M g d_max) = {ratio[i]:.3e} (last 0.5 s: min {window.min():.2e}, max {window.max():.2e})')
    # Core porosity by Monte Carlo points in a box inside the bed.
    d = 2.0 * rad.max()
    lo = pos.min(axis=0) - rad.max()
    hi = pos.max(axis=0) + rad.max()
    xs = np.linspace(lo[0], hi[0], 4)
    ys = np.linspace(lo[1], hi[1], 4)
    tops = []
    for i in range(3):
        for j in range(3):
            m = (pos[:, 0] >= xs[i]) & (pos[:, 0] < xs[i + 1]) & (pos[:, 1] >= ys[j]) & (pos[:, 1] < ys[j + 1])
            tops.append((pos[m, 2] + rad[m]).max())
    box_lo = np.array([lo[0] + 2 * d, lo[1] + 2 * d, lo[2] + 2 * d])
    box_hi = np.array([hi[0] - 2 * d, hi[1] - 2 * d, min(tops) - d])
    rng = np.random.default_rng(1)
    pts = rng.uniform(box_lo, box_hi, size=(200000, 3))
    inside = np.zeros(len(pts), dtype=bool)
    for c, r in zip(pos, rad):
        near = np.abs(pts - c).max(axis=1) < r
        if near.any():
            idx = np.nonzero(near)[0]
            inside[idx] |= ((pts[idx] - c) ** 2).sum(axis=1) < r * r
    solid = inside.mean()
    err = math.sqrt(solid * (1 - solid) / len(pts))
    print(f'core box {box_lo.round(3)} .. {box_hi.round(3)}: porosity {1 - solid:.4f} +- {err:.4f} (200,000 points), '
          f'bed top (lowest column) {min(tops):.3f} m, highest {max(tops):.3f} m')
    return 0


if __name__ == '__main__':
    sys.exit(main())
