"""validation/analyse_drop.py: the 5 ms moving-average peak against closed forms, and the three
readings of the load on one leg (footpad, primary strut, leg on cabin) from new, old and rigid
time series."""

import math
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / 'validation'))
import analyse_drop  # noqa: E402

DT = 2.0 ** -13  # s (122 us), binary-exact sample times: a 5 ms window holds 41 samples


def series(values):
    return [i * DT for i in range(len(values))]


def test_box_pulse_longer_than_the_window_keeps_its_height():
    y = [0.0] * 100 + [7.0] * 200 + [0.0] * 100  # 24 ms at 7 N
    assert analyse_drop.moving_average_peak(series(y), y, 5e-3) == pytest.approx(7.0)


def test_short_spike_is_averaged_over_the_window():
    # 8 samples (1 ms) at 50 N on zero: a window of 5 ms spans 40 intervals (40 DT = 4.88 ms,
    # 41 DT > 5 ms), 41 samples, of which 8 are the spike's: 50 * 8 / 41.
    y = [0.0] * 200 + [50.0] * 8 + [0.0] * 200
    assert analyse_drop.moving_average_peak(series(y), y, 5e-3) == pytest.approx(50.0 * 8 / 41)


def run(columns, n=400):
    """A run: the time column and the given ones."""
    d = {'time': [i * DT for i in range(n)]}
    d.update(columns)
    return d


def pulse(height, start=100, length=200, n=400):
    """A box of `length` samples (24 ms, longer than the window): its 5 ms peak is its height."""
    return [height if start <= i < start + length else 0.0 for i in range(n)]


def test_three_readings_of_a_new_run():
    cols = {}
    for k in range(4):
        cols[f'leg{k}_fz'] = pulse(1e4 * (k + 1))
        cols[f'buffer_force{k}'] = pulse(5e3 * (k + 1))
        cols[f'cabin_fz{k}'] = pulse(2e3 * (k + 1))
    d = run(cols)
    assert analyse_drop.leg_reading_peaks(d, 'leg', '_fz') == pytest.approx((4e4, 4e4))
    assert analyse_drop.leg_reading_peaks(d, 'buffer_force') == pytest.approx((2e4, 2e4))
    assert analyse_drop.leg_reading_peaks(d, 'cabin_fz') == pytest.approx((8e3, 8e3))
    assert analyse_drop.readings_row('/tmp/x/r1', d) == '| r1 | 40.0 / 40.0 | 20.0 / 20.0 | 8.0 / 8.0 |'


def test_old_run_has_leg_zeros_buffer_and_no_cabin_force():
    cols = {f'leg{k}_fz': pulse(1e4) for k in range(4)}
    cols['buffer_force0'] = pulse(3e3)
    d = run(cols)
    assert analyse_drop.leg_reading_peaks(d, 'buffer_force') == pytest.approx((3e3, 3e3))
    assert analyse_drop.leg_reading_peaks(d, 'cabin_fz') is None
    assert analyse_drop.readings_row('r0', d) == '| r0 | 10.0 / 10.0 | 3.0 / 3.0 | - |'


def test_rigid_run_has_no_leg_reading_columns_and_shows_none():
    cols = {f'leg{k}_fz': pulse(1e4) for k in range(4)}
    cols['buffer_force0'] = [0.0] * 400  # the old column stays 0 at the rigid level
    d = run(cols)  # no buffer_force1..3, cabin_fz, cabin_f columns: the rigid lander has no legs
    assert analyse_drop.leg_reading_peaks(d, 'cabin_fz') is None
    # nan columns (files of the driver's first version) read the same
    for k in range(4):
        cols[f'cabin_fz{k}'] = [math.nan] * 400
    assert analyse_drop.leg_reading_peaks(run(cols), 'cabin_fz') is None
    assert analyse_drop.readings_row('rigid', d, rigid=True) == '| rigid | 10.0 / 10.0 | - | - |'


def test_peak_outside_stops_cuts_each_leg_at_its_stop():
    # Leg 0 reaches the 200 mm stop at sample 200 and then carries the stop's 50 kN spike; the
    # others never get there and peak at 10 kN. The spike is left out, leg 0's 20 kN before it is
    # kept, and a run without stroke columns gives None.
    n = 400
    cols = {f'leg{k}_fz': pulse(1e4) for k in range(4)}
    cols['leg0_fz'] = [2e4] * 200 + [5e4] * 200
    for k in range(4):
        cols[f'stroke{k}'] = [0.1] * n
    cols['stroke0'] = [0.1] * 200 + [0.2] * 200
    assert analyse_drop.peak_outside_stops(run(cols)) == pytest.approx((2e4, 0))
    cols['stroke0'] = [0.1] * n  # no stop: the spike counts
    assert analyse_drop.peak_outside_stops(run(cols)) == pytest.approx((5e4, 0))
    del cols['stroke1']
    assert analyse_drop.peak_outside_stops(run(cols)) is None
