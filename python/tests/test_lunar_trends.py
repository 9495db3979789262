"""validation/lunar_trends.py: the criteria that decide whether a paper's claim is reproduced, and
the handling of runs that stopped early or ran on a second bed."""
import csv
import importlib.util
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "validation" / "lunar_trends.py"
spec = importlib.util.spec_from_file_location("lunar_trends", SCRIPT)
trends = importlib.util.module_from_spec(spec)
spec.loader.exec_module(trends)


def test_monotone_needs_every_step():
    assert trends.monotone([(1, 1.0), (2, 2.0), (3, 3.0)], 1)
    assert not trends.monotone([(1, 1.0), (2, 2.0), (3, 1.9)], 1)
    assert trends.monotone([(1, 3.0), (2, 2.0), (3, 1.0)], -1)
    assert not trends.monotone([(1, 1.0), (2, 2.0)], 1)  # two points are no trend


def test_about_linear_separates_a_line_from_a_square():
    speeds = [2, 3, 4, 5, 6]
    assert trends.about_linear([(v, 3.0 * v + 1.0) for v in speeds])
    # a quantity going as v^2 over 2-6 m/s: last/first slope 11/5 = 2.2 > 2
    assert not trends.about_linear([(v, float(v * v)) for v in speeds])


def test_saturates_and_inner_minimum():
    assert trends.saturates([(600, 10.0), (800, 14.0), (1000, 15.0)])
    assert not trends.saturates([(600, 10.0), (800, 14.0), (1000, 18.0)])
    assert trends.inner_minimum([(2, 0.4), (3, 0.3), (4, 0.35)])
    assert not trends.inner_minimum([(2, 0.4), (3, 0.35), (4, 0.3)])


def write_ledger(path: Path, force: float, depth: float, ratio: float, end_time: float) -> None:
    rows = [("summary", f"peak_leg{k}_force", force / 4) for k in range(4)] + [
        ("summary", "peak_total_force", force), ("summary", "max_impact_depth", depth),
        ("summary", "wall_seconds", 1.0), ("ledger", "E0", 8000.0), ("ledger", "E4", 8000.0 * ratio),
        ("ledger", "E4_over_E0", ratio), ("ledger", "closure_error", 1e-5),
        ("ledger_final", "E4_over_E0", 1.1), ("ledger_final", "closure_error", 1e-5),
        ("ledger_final", "time", end_time)]
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["group", "quantity", "value", "unit"])
        for group, quantity, value in rows:
            writer.writerow([group, quantity, value, ""])


@pytest.fixture
def speed_study(tmp_path):
    for v in (2, 3, 4, 5, 6):
        write_ledger(tmp_path / f"trend_V_40_v{v}_ledger.csv", 10e3 * v, 0.05 * v, 0.3, 0.8)
        write_ledger(tmp_path / f"trend_V_40_v{v}_seed2_ledger.csv", 10e3 * v, 0.05 * v, 0.3, 0.8)
    return tmp_path


def test_a_stopped_run_is_listed_but_not_in_a_claim(speed_study):
    write_ledger(speed_study / "trend_V_40_v6_ledger.csv", 1e3, 0.01, 0.3, 0.07)  # stopped at 0.07 s
    runs, others = trends.load(speed_study, 0.8)
    assert not runs["V_40_v6"]["complete"]
    assert [x for x, _ in trends.series(runs, "V", "4-0", "depth_mm")] == [2, 3, 4, 5]
    verdict = {text: ok for text, ok, _ in trends.paper_claims(runs)}
    assert verdict["Fig. 15: the impact depth rises with the landing speed (4-0)"]


def test_second_bed_runs_are_kept_apart(speed_study):
    runs, others = trends.load(speed_study, 0.8)
    assert set(runs) == {f"V_40_v{v}" for v in (2, 3, 4, 5, 6)}
    assert set(others) == {f"V_40_v{v}_seed2" for v in (2, 3, 4, 5, 6)}


def test_a_falling_depth_is_reported_as_not_reproduced(tmp_path):
    for v, depth in ((2, 0.3), (3, 0.25), (4, 0.2)):
        write_ledger(tmp_path / f"trend_V_40_v{v}_ledger.csv", 10e3 * v, depth, 0.3, 0.8)
    runs, _ = trends.load(tmp_path, 0.8)
    verdict = {text: ok for text, ok, _ in trends.paper_claims(runs)}
    assert verdict["Fig. 15: the impact depth rises with the landing speed (4-0)"] is False


def test_the_mean_of_the_beds_averages_and_drops_a_case_stopped_on_any_bed(tmp_path):
    for v in (2, 3, 4):
        write_ledger(tmp_path / f"trend_V_40_v{v}_ledger.csv", 10e3 * v, 0.1 * v, 0.3, 0.8)
        write_ledger(tmp_path / f"trend_V_40_v{v}_seed2_ledger.csv", 10e3 * v, 0.1 * v + 0.02, 0.3,
                     0.07 if v == 4 else 0.8)
    runs, others = trends.load(tmp_path, 0.8)
    beds = {"2": {name.rsplit("_seed", 1)[0]: r for name, r in others.items()}}
    mean = trends.mean_over_beds(runs, beds)
    assert set(mean) == {"V_40_v2", "V_40_v3"}  # v = 4 stopped on the second bed
    assert mean["V_40_v2"]["depth_mm"] == pytest.approx(210.0)
    assert mean["V_40_v2"]["value"] == 2.0
