#!/usr/bin/env python3
"""Reads touchdown_earth_drop outputs (--csv time series, --summary key: value file) and prints
one row per run for docs/validation.md, with the leg-force peak both raw (every 4th step, as
written) and averaged over a 5 ms moving window (a load cell's finite bandwidth; the window was
fixed before any result was looked at and is not tuned), and optionally plots the time series.

    python3 validation/analyse_drop.py /tmp/val/r45_dt05 /tmp/val/r60_dt05 ... [--plot out.png]

Each argument is a run's path stem: STEM.csv and STEM.yaml must exist.

A second table gives the three readings of "the load on one leg" (docs/validation.md, "What is
measured") side by side, raw and 5 ms: the soil's force on the footpad (leg{k}_fz), the primary
strut's axial force (buffer_force{k}) and the leg's force on the cabin (cabin_fz{k}), each the
largest over the legs. Runs written before these columns existed (only buffer_force0) and rigid
runs (nan: no legs) show '-' where a reading is missing.

A third table gives the footpad's 5 ms peak outside the buffers' stop impacts: over the legs whose
buffer never reached its 200 mm stop, and over the others up to the moment theirs did (the stop
is a hard spring whose impact, not the soil, then sets the pad force; docs/validation.md,
"Session 10").
"""
import argparse
import csv
import sys

WINDOW_S = 5e-3
# The buffer's whole stroke (both stages, physics.md section 4: 200 mm in all, whatever the split)
# and how near it counts as at the stop: 0.5 mm, the hard stop's elastic entry at the stop forces
# seen (tens of kN on ~1e8 N/m), well above the strokes' round-off.
BUFFER_CAPACITY_M = 0.2
STOP_MARGIN_M = 0.5e-3


def read_summary(path):
    out = {}
    with open(path) as f:
        for line in f:
            if ':' in line:
                key, value = line.split(':', 1)
                out[key.strip()] = value.strip()
    return out


def read_series(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0].keys()}


def moving_average_peak(t, y, window):
    """Largest mean of y over any window of `window` seconds (trapezoid-free box average)."""
    best, start, acc = 0.0, 0, 0.0
    for end in range(len(t)):
        acc += y[end]
        while t[end] - t[start] > window:
            acc -= y[start]
            start += 1
        n = end - start + 1
        if t[end] - t[0] >= window:
            best = max(best, acc / n)
    return best


def leg_reading_peaks(d, prefix, suffix=''):
    """(raw peak, 5 ms peak) in N of the largest leg's column prefix + k + suffix (k = 0..3), or
    None when the run has no such column or only nan (rigid lander). A leg whose column is absent
    is skipped, so an old file with buffer_force0 alone gives leg 0's."""
    raw, smooth, found = 0.0, 0.0, False
    for k in range(4):
        y = d.get(f'{prefix}{k}{suffix}')
        if y is None or any(v != v for v in y):  # v != v: nan
            continue
        found = True
        raw = max(raw, max(y))
        smooth = max(smooth, moving_average_peak(d['time'], y, WINDOW_S))
    return (raw, smooth) if found else None


def peak_outside_stops(d):
    """(5 ms peak in N, leg) of the footpads' F_z over each leg's series up to the first sample
    at which its buffer is at the stop (stroke{k} >= capacity - margin); the whole series for a
    leg that never gets there. None without stroke columns."""
    best = None
    for k in range(4):
        stroke = d.get(f'stroke{k}')
        if stroke is None:
            return None
        end = next((i for i, x in enumerate(stroke) if x >= BUFFER_CAPACITY_M - STOP_MARGIN_M),
                   len(stroke))
        peak = moving_average_peak(d['time'][:end], d[f'leg{k}_fz'][:end], WINDOW_S)
        if best is None or peak > best[0]:
            best = (peak, k)
    return best


def readings_row(stem, d, rigid=False):
    """One row of the three-readings table (kN): footpad, primary strut, leg on cabin. `rigid`:
    the rigid lander (summary fidelity: rigid), whose buffer_force0 column is a placeholder 0."""
    cells = []
    for peaks in (leg_reading_peaks(d, 'leg', '_fz'),
                  None if rigid else leg_reading_peaks(d, 'buffer_force'),
                  None if rigid else leg_reading_peaks(d, 'cabin_fz')):
        cells.append('-' if peaks is None else f'{peaks[0] / 1e3:.1f} / {peaks[1] / 1e3:.1f}')
    return f"| {stem.split('/')[-1]} | " + ' | '.join(cells) + ' |'


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('stems', nargs='+')
    parser.add_argument('--plot')
    args = parser.parse_args()
    print('| run | soil | spheres | dt (s) | peak leg force raw / 5 ms (kN) | pad penetration mean of legs / max leg (mm) '
          '| COM descent (mm) | buffer strokes (mm) | crush / soil dissipated (kJ) | broken bonds | closure | wall (s) |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|')
    series, summaries = {}, {}
    for stem in args.stems:
        s = read_summary(stem + '.yaml')
        summaries[stem] = s
        d = read_series(stem + '.csv')
        series[stem] = d
        smooth = max(moving_average_peak(d['time'], d[f'leg{k}_fz'], WINDOW_S) for k in range(4))
        pen = [float(x) for x in s['max_pad_penetration_mm'].strip('[]').split(',')]
        strokes = [float(x) for x in s['max_buffer_stroke_mm'].strip('[]').split(',')]
        # The soil (summaries since session 5 say it; older ones are of the bonded bed).
        soil = s.get('soil', 'bonded')
        if float(s.get('rolling_friction', '0')) > 0.0:
            soil += f", mu_r {float(s['rolling_friction']):g}"
        # Clump grains (summaries since session 7): the shape; 'spheres' then counts members.
        if s.get('grain', 'sphere') != 'sphere':
            soil += f", {s['grain']} clumps (spacing {s['member_spacing']}, {s['clumps']} clumps)"
        print(f"| {stem.split('/')[-1]} | {soil} | {s['particles']} | {float(s['time_step_s']):.2e} | "
              f"{float(s['peak_leg_force_kN']):.1f} / {smooth / 1e3:.1f} | "
              f"{float(s['mean_max_pad_penetration_mm']):.1f} / {max(pen):.1f} | "
              f"{float(s['max_com_descent_mm']):.1f} | {min(strokes):.0f}-{max(strokes):.0f} | "
              f"{float(s['buffer_crush_work_J']) / 1e3:.1f} / {float(s['soil_dissipated_J']) / 1e3:.1f} | "
              f"{s['broken_bonds']} | {float(s['max_closure']):.1e} | {float(s['wall_s']):.0f} |")
    print()
    print('| run | soil on footpad raw / 5 ms (kN) | primary strut axial (buffer) raw / 5 ms (kN) '
          '| leg on cabin F_z raw / 5 ms (kN) |')
    print('|---|---|---|---|')
    for stem, d in series.items():
        print(readings_row(stem, d, rigid=summaries[stem].get('fidelity') == 'rigid'))
    print()
    print('| run | footpad 5 ms outside the stop impacts (kN) | leg | legs at the stop |')
    print('|---|---|---|---|')
    for stem, d in series.items():
        outside = peak_outside_stops(d)
        at_stop = [k for k in range(4) if max(d.get(f'stroke{k}', [0.0])) >= BUFFER_CAPACITY_M - STOP_MARGIN_M]
        cell = '- | -' if outside is None else f'{outside[0] / 1e3:.1f} | {outside[1]}'
        print(f"| {stem.split('/')[-1]} | {cell} | {', '.join(map(str, at_stop)) or 'none'} |")
    if args.plot:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
        for stem, d in series.items():
            label = stem.split('/')[-1]
            t = d['time']
            legs = [max(d[f'leg{k}_fz'][i] for k in range(4)) for i in range(len(t))]
            axes[0].plot(t, [x / 1e3 for x in legs], lw=0.8, label=label)
            pen = [sum(d[f'pen{k}'][i] for k in range(4)) / 4e-3 for i in range(len(t))]
            axes[1].plot(t, pen, lw=1.0, label=label)
            axes[2].plot(t, [x * 1e3 for x in d['com_descent']], lw=1.0, label=label)
        axes[0].axhline(80, color='k', ls='--', lw=0.8)
        axes[0].set(xlabel='t (s)', ylabel='largest leg soil force F_z (kN)', title='leg force (dashed: experiment 80 kN)')
        axes[1].axhline(90, color='k', ls='--', lw=0.8)
        axes[1].set(xlabel='t (s)', ylabel='mean footpad penetration (mm)', title='footpad penetration (dashed: 90 mm)')
        axes[2].set(xlabel='t (s)', ylabel='COM descent since first contact (mm)', title='centre-of-mass descent')
        for a in axes:
            a.grid(alpha=0.3)
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
    return 0


if __name__ == '__main__':
    sys.exit(main())
