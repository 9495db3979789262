#!/usr/bin/env python3
"""The ablation table of docs/validation.md "Session 8: what the TJ-1-angle row owes to each change".

    python3 validation_data/earth_drop_session8/ablation/table.py STEM [STEM ...]

Each STEM.yaml (touchdown_earth_drop --summary) must exist; STEM.csv (--csv) is used for the 5 ms
leg force (validation/analyse_drop.py's window and function) and the rebound (the largest upward
cabin speed after the deepest COM descent). The summary yamls are kept in this folder; the CSVs
(0.5 MB each) are not, so without them only the raw columns are printed.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'validation'))
from analyse_drop import WINDOW_S, moving_average_peak, read_series, read_summary  # noqa: E402


def vec(s, key):
    return [float(x) for x in s[key].strip('[]').split(',')]


def main():
    print('| row | 5 ms / raw leg force (kN) | penetration mean / deepest (mm) | COM descent (mm) '
          '| strokes (mm) | rebound: max / final cabin v_z (m/s) | crush / soil (kJ) | max overlap / r '
          '| closure | steps, wall (s) | stopped |')
    print('|---|---|---|---|---|---|---|---|---|---|---|')
    for stem in sys.argv[1:]:
        s = read_summary(stem + '.yaml')
        smooth, rebound = float('nan'), float('nan')
        if os.path.exists(stem + '.csv'):
            d = read_series(stem + '.csv')
            smooth = max(moving_average_peak(d['time'], d[f'leg{k}_fz'], WINDOW_S) for k in range(4)) / 1e3
            i0 = max(range(len(d['time'])), key=lambda i: d['com_descent'][i])
            rebound = max(d['cabin_vz'][i0:])
        pen = vec(s, 'max_pad_penetration_mm')
        strokes = vec(s, 'max_buffer_stroke_mm')
        print(f"| {os.path.basename(stem)} | {smooth:.1f} / {float(s['peak_leg_force_kN']):.1f} | "
              f"{float(s['mean_max_pad_penetration_mm']):.1f} / {max(pen):.1f} | "
              f"{float(s['max_com_descent_mm']):.1f} | {min(strokes):.0f}-{max(strokes):.0f} | "
              f"{rebound:+.2f} / {float(s['final_cabin_vz']):+.2f} | "
              f"{float(s['buffer_crush_work_J']) / 1e3:.1f} / {float(s['soil_dissipated_J']) / 1e3:.1f} | "
              f"{float(s['max_particle_overlap_ratio_sampled']):.2f} | {float(s['max_closure']):.1e} | "
              f"{s['steps']}, {float(s['wall_s']):.0f} | {s.get('stopped', '?')} |")
    return 0


if __name__ == '__main__':
    sys.exit(main())
