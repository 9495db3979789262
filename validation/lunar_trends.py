#!/usr/bin/env python3
"""The paper's lunar parameter studies (Ji & Liang 2021, Sec. 5), from validation/lunar_trends.sh.

Reads the runs' ledger files (trend_<case>_ledger.csv: the summary and the energy ledger that
`touchdown run` writes), prints one table per study, checks each of the paper's qualitative claims
(physics.md section 1) with the criterion written beside it, and draws the charts in the style of
the paper's Figs. 14-19 and 23-26.

    python3 validation/lunar_trends.py DIR [--plot trends.png] [--markdown table.md] [--end 0.8]

A run that stopped before --end (the overlap guard, say) is listed but left out of the claims. The
cases on a second bed (suffix _seedN) are compared with the same case on the first bed (the
scatter between beds) and left out of the claims too.

The claims are qualitative, so the criteria are too:
- "rises" / "decreases": every step of the series goes that way (no tolerance: a series of five
  runs either is monotone or is not; a step smaller than the scatter between beds would show as a
  failure here and is read in the report, not hidden);
- "about linear": the last step's slope within a factor 2 of the first step's (a line has 1; a
  quantity going as the square of its parameter over 2-6 m/s has 2.2, so this separates the two);
- "saturates": the last step's slope under half the first step's;
- "first decreases, then increases": the smallest value of the series is at an inner point.
"""
from __future__ import annotations

import argparse
import csv
import re
import sys
from pathlib import Path

MODES = ("4-0", "2-2", "1-2-1")
TAG = {"40": "4-0", "22": "2-2", "121": "1-2-1"}


def read_ledger(path: Path) -> dict:
    values = {}
    with path.open(newline="") as f:
        for row in csv.DictReader(f):
            try:
                values[(row["group"], row["quantity"])] = float(row["value"])
            except ValueError:
                values[(row["group"], row["quantity"])] = row["value"]
    return values


def quantities(v: dict, end: float) -> dict:
    legs = [v[("summary", f"peak_leg{k}_force")] for k in range(4)]
    return {
        "peak_total_kN": v[("summary", "peak_total_force")] / 1e3,
        "peak_leg_kN": max(legs) / 1e3,
        "leg_max_index": legs.index(max(legs)),
        "depth_mm": v[("summary", "max_impact_depth")] * 1e3,
        "E0_J": v[("ledger", "E0")],
        "E4_J": v[("ledger", "E4")],
        "E4_over_E0": v[("ledger", "E4_over_E0")],
        "E4_final_over_E0": v[("ledger_final", "E4_over_E0")],
        "closure": max(abs(v[("ledger", "closure_error")]), abs(v[("ledger_final", "closure_error")])),
        "wall_s": v[("summary", "wall_seconds")],
        "complete": v[("ledger_final", "time")] >= end - 1e-3,
        "stopped_at": v[("ledger_final", "time")],
    }


def load(directory: Path, end: float) -> tuple:
    """(runs on the first bed, runs on other beds), by case name."""
    runs, others = {}, {}
    for path in sorted(directory.glob("trend_*_ledger.csv")):
        name = path.name[len("trend_"):-len("_ledger.csv")]
        match = re.fullmatch(r"([VMSF])_(40|22|121)_([vmsf])([0-9.]+)(_seed[0-9]+)?", name)
        if not match:
            continue
        study, mode, _, value, seed = match.groups()
        target = others if seed else runs
        target[name] = dict(study=study, mode=TAG[mode], value=float(value),
                            **quantities(read_ledger(path), end))
    return runs, others


def series(runs: dict, study: str, mode: str, key: str, base: dict | None = None) -> list:
    """(parameter, quantity) of one study and mode, sorted; `base` adds the 4 m/s run of study V."""
    points = [(r["value"], r[key]) for r in runs.values()
              if r["study"] == study and r["mode"] == mode and r["complete"]]
    if base is not None:
        points += base.get(mode, [])
    return sorted(set(points))


def monotone(points: list, sign: int) -> bool:
    return len(points) >= 3 and all(sign * (b[1] - a[1]) > 0 for a, b in zip(points, points[1:]))


def step_slopes(points: list) -> tuple:
    first = (points[1][1] - points[0][1]) / (points[1][0] - points[0][0])
    last = (points[-1][1] - points[-2][1]) / (points[-1][0] - points[-2][0])
    return first, last


def slope_ratio(points: list) -> float:
    """The last step's slope over the first's (inf where the first step is flat)."""
    first, last = step_slopes(points)
    return last / first if first != 0 else float("inf")


def about_linear(points: list) -> bool:
    return monotone(points, 1) and 0.5 <= slope_ratio(points) <= 2.0


def saturates(points: list) -> bool:
    first, last = step_slopes(points)
    return first > 0 and last < 0.5 * first


def inner_minimum(points: list) -> bool:
    values = [p[1] for p in points]
    i = values.index(min(values))
    return 0 < i < len(values) - 1


def _mark(ok) -> str:
    return "-" if ok is None else ("yes" if ok else "**no**")


def fmt_series(points: list, unit: str = "") -> str:
    return ", ".join(f"{x:g}: {y:.3g}{unit}" for x, y in points)


def base_case(runs: dict, key: str, value: float) -> dict:
    """The base case of the mass, slope and friction studies: the 4 m/s run of the speed study."""
    return {mode: [(value, runs[f"V_{k}_v4"][key])] for k, mode in TAG.items()
            if f"V_{k}_v4" in runs and runs[f"V_{k}_v4"]["complete"]}


def mean_over_beds(runs: dict, other_beds: dict) -> dict:
    """The cases run to the end on every bed, each quantity averaged over the beds."""
    mean = {}
    for case, first in runs.items():
        same = [first] + [bed[case] for bed in other_beds.values() if case in bed]
        if len(same) < 1 + len(other_beds) or not all(r["complete"] for r in same):
            continue
        averaged = dict(first)
        for key, value in first.items():
            if isinstance(value, float) and key != "value":
                averaged[key] = sum(r[key] for r in same) / len(same)
        mean[case] = averaged
    return mean


def paper_claims(runs: dict) -> list:
    """(claim, holds, evidence) for the paper's claims that this bed's runs can test."""
    def base_of(key: str, value: float) -> dict:
        return base_case(runs, key, value)

    claims = []

    def claim(text: str, ok: bool, evidence: str) -> None:
        claims.append((text, ok, evidence))

    v_force = series(runs, "V", "4-0", "peak_total_kN")
    v_depth = series(runs, "V", "4-0", "depth_mm")
    v_e4 = series(runs, "V", "4-0", "E4_J")
    if len(v_force) >= 3:
        first, last = step_slopes(v_force)
        claim("Fig. 14: the peak impact force rises with the landing speed, slowly at low speed, "
              "about linearly at high speed (4-0)", monotone(v_force, 1) and last >= first,
              fmt_series(v_force, " kN") + f"; slopes first {first:.3g}, last {last:.3g} kN/(m/s)")
        claim("Fig. 15: the impact depth rises with the landing speed (4-0)", monotone(v_depth, 1),
              fmt_series(v_depth, " mm"))
        claim("Fig. 16: the soil's absorbed energy rises about linearly with the speed (4-0)",
              about_linear(v_e4), fmt_series(v_e4, " J") + f"; last/first slope {slope_ratio(v_e4):.2f}")
    m_force = series(runs, "M", "4-0", "peak_total_kN", base_of("peak_total_kN", 1000))
    m_depth = series(runs, "M", "4-0", "depth_mm", base_of("depth_mm", 1000))
    m_e4 = series(runs, "M", "4-0", "E4_J", base_of("E4_J", 1000))
    if len(m_force) >= 3:
        claim("Fig. 17: the peak force rises with the lander mass, then levels off",
              monotone(m_force, 1) and saturates(m_force),
              fmt_series(m_force, " kN") + f"; last/first slope {slope_ratio(m_force):.2f}")
        claim("Fig. 18: the impact depth rises about linearly with the mass", about_linear(m_depth),
              fmt_series(m_depth, " mm") + f"; last/first slope {slope_ratio(m_depth):.2f}")
        claim("Fig. 19: the soil's absorbed energy rises about linearly with the mass", about_linear(m_e4),
              fmt_series(m_e4, " J") + f"; last/first slope {slope_ratio(m_e4):.2f}")
    s_force = {m: series(runs, "S", m, "peak_total_kN", base_of("peak_total_kN", 5)) for m in ("2-2", "1-2-1")}
    s_depth = {m: series(runs, "S", m, "depth_mm", base_of("depth_mm", 5)) for m in ("2-2", "1-2-1")}
    if all(len(s) >= 3 for s in s_force.values()):
        steep = [(x, y) for (x, y) in s_force["2-2"] if x >= 7.5]
        other = dict(s_force["1-2-1"])
        claim("Fig. 23: beyond 7.5 deg the 2-2 peak force is (slightly) above the 1-2-1's",
              all(y > other.get(x, float("inf")) for x, y in steep),
              "2-2: " + fmt_series(s_force["2-2"], " kN") + "; 1-2-1: " + fmt_series(s_force["1-2-1"], " kN"))
        claim("Fig. 24: the impact depth grows (slowly) with the slope angle, in both modes",
              monotone(s_depth["2-2"], 1) and monotone(s_depth["1-2-1"], 1),
              "2-2: " + fmt_series(s_depth["2-2"], " mm") + "; 1-2-1: " + fmt_series(s_depth["1-2-1"], " mm"))
        deeper = all(b[1] > a[1] for a, b in zip(s_depth["2-2"], s_depth["1-2-1"]))
        claim("Fig. 24 and the conclusions: the 1-2-1 mode goes deeper than 2-2 (Sec. 5.3 says the "
              "opposite)", deeper, "at every slope: " + ("yes" if deeper else "no"))
    f_ratio = {m: series(runs, "F", m, "E4_over_E0", base_of("E4_over_E0", 0.44)) for m in MODES}
    if all(len(s) >= 3 for s in f_ratio.values()):
        claim("Fig. 25: E4/E0 decreases as the soil friction rises, in every mode",
              all(monotone(s, -1) for s in f_ratio.values()),
              "; ".join(f"{m}: " + fmt_series(s) for m, s in f_ratio.items()))
        order = all(dict(f_ratio["4-0"])[x] < dict(f_ratio["1-2-1"])[x] < dict(f_ratio["2-2"])[x]
                    for x, _ in f_ratio["4-0"] if x in dict(f_ratio["1-2-1"]) and x in dict(f_ratio["2-2"]))
        claim("Fig. 25: E4/E0 ordered 4-0 < 1-2-1 < 2-2 at every friction", order, "")
    v_ratio = {m: series(runs, "V", m, "E4_over_E0") for m in MODES}
    if all(len(s) >= 3 for s in v_ratio.values()):
        claim("Fig. 26: E4/E0 first decreases, then increases with the landing speed",
              all(inner_minimum(s) for s in v_ratio.values()),
              "; ".join(f"{m}: " + fmt_series(s) for m, s in v_ratio.items()))
        order = all(dict(v_ratio["4-0"])[x] < dict(v_ratio["1-2-1"])[x] < dict(v_ratio["2-2"])[x]
                    for x, _ in v_ratio["4-0"] if x in dict(v_ratio["1-2-1"]) and x in dict(v_ratio["2-2"]))
        claim("Fig. 26: E4/E0 ordered 4-0 < 1-2-1 < 2-2 at every speed", order, "")
        base = {m: dict(series(runs, "V", m, "peak_total_kN")).get(4.0) for m in MODES}
        if all(b is not None for b in base.values()):
            claim("Fig. 22(d): the summed peak force is largest in 4-0 (4 m/s, 5 deg)",
                  base["4-0"] > max(base["2-2"], base["1-2-1"]),
                  ", ".join(f"{m}: {b:.1f} kN" for m, b in base.items()))

    return claims


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("directory", type=Path)
    parser.add_argument("--plot", type=Path)
    parser.add_argument("--markdown", type=Path)
    parser.add_argument("--end", type=float, default=0.8, help="the runs' end time, s")
    args = parser.parse_args()
    runs, others = load(args.directory, args.end)
    if not runs:
        print(f"lunar_trends.py: no trend_*_ledger.csv in {args.directory}", file=sys.stderr)
        return 2

    lines = ["| case | mode | parameter | peak total (kN) | peak leg (kN, leg) | COM depth (mm) | E4 (J) | E4/E0 | E4/E0 end | closure | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    every = {**runs, **others}
    for name in sorted(every, key=lambda n: (every[n]["study"], every[n]["mode"], every[n]["value"], n)):
        r = every[name]
        stopped = "" if r["complete"] else f" (**stopped at {r['stopped_at']:.4f} s**)"
        lines.append(f"| {name}{stopped} | {r['mode']} | {r['value']:g} | {r['peak_total_kN']:.1f} | "
                     f"{r['peak_leg_kN']:.1f} ({r['leg_max_index']}) | {r['depth_mm']:.1f} | {r['E4_J']:.0f} | "
                     f"{r['E4_over_E0']:.3f} | {r['E4_final_over_E0']:.3f} | {r['closure']:.1e} | {r['wall_s']:.1f} |")
    if others:
        lines += ["", "| case on another bed | peak total (kN) | COM depth (mm) | E4/E0 | against the first bed |",
                  "|---|---|---|---|---|"]
        for name in sorted(others):
            r = others[name]
            first = runs.get(name.rsplit("_seed", 1)[0])
            against = "-" if first is None else (
                f"{100 * (r['peak_total_kN'] / first['peak_total_kN'] - 1):+.1f} % force, "
                f"{100 * (r['depth_mm'] / first['depth_mm'] - 1):+.1f} % depth, "
                f"{r['E4_over_E0'] - first['E4_over_E0']:+.3f} E4/E0")
            lines.append(f"| {name} | {r['peak_total_kN']:.1f} | {r['depth_mm']:.1f} | {r['E4_over_E0']:.3f} | {against} |")

    claims = paper_claims(runs)
    other_beds = {}
    for name, r in others.items():
        case, seed = name.rsplit("_seed", 1)
        other_beds.setdefault(seed, {})[case] = r
    verdicts = {f"bed seed {seed}": {text: ok for text, ok, _ in paper_claims(bed)}
                for seed, bed in sorted(other_beds.items())}
    if other_beds:
        verdicts["mean of the beds"] = {text: ok for text, ok, _ in paper_claims(mean_over_beds(runs, other_beds))}

    heads = "".join(f" {label} |" for label in verdicts)
    lines += ["", f"| the paper's claim | first bed |{heads} evidence (first bed) |",
              "|---" * (3 + len(verdicts)) + "|"]
    for text, ok, evidence in claims:
        marks = "".join(f" {_mark(verdicts[seed].get(text))} |" for seed in verdicts)
        lines.append(f"| {text} | {_mark(ok)} |{marks} {evidence} |")
    report = "\n".join(lines)
    print(report)
    if args.markdown:
        args.markdown.write_text(report + "\n")

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        panels = [
            ("Fig. 14", "V", "peak_total_kN", "landing speed (m/s)", "peak total force (kN)", None),
            ("Fig. 15", "V", "depth_mm", "landing speed (m/s)", "COM depth (mm)", None),
            ("Fig. 16", "V", "E4_J", "landing speed (m/s)", "E4 (J)", None),
            ("Fig. 26", "V", "E4_over_E0", "landing speed (m/s)", "E4/E0", None),
            ("Fig. 17", "M", "peak_total_kN", "lander mass (kg)", "peak total force (kN)", 1000),
            ("Fig. 18", "M", "depth_mm", "lander mass (kg)", "COM depth (mm)", 1000),
            ("Fig. 19", "M", "E4_J", "lander mass (kg)", "E4 (J)", 1000),
            ("Fig. 23", "S", "peak_total_kN", "slope (deg)", "peak total force (kN)", 5),
            ("Fig. 24", "S", "depth_mm", "slope (deg)", "COM depth (mm)", 5),
            ("Fig. 25", "F", "E4_over_E0", "soil friction", "E4/E0", 0.44),
        ]
        figure, axes = plt.subplots(2, 5, figsize=(20, 7.5))
        for axis, (title, study, key, xlabel, ylabel, base_value) in zip(axes.flat, panels):
            for mode, marker, colour in zip(MODES, "os^", ("C0", "C1", "C2")):
                base = base_case(runs, key, base_value) if base_value is not None else None
                points = series(runs, study, mode, key, base)
                if len(points) >= 2 and (study != "M" or mode == "4-0"):
                    axis.plot([p[0] for p in points], [p[1] for p in points], marker=marker, color=colour,
                              label=mode)
            axis.set_title(f"{title} (the paper's)")
            axis.set_xlabel(xlabel)
            axis.set_ylabel(ylabel)
            axis.grid(alpha=0.3)
            axis.legend(fontsize=8)
        figure.suptitle("Lunar parameter studies, Eq. 6 bed, soil calibrated on TJ-1 (mu_r 0.5), buffered lander")
        figure.tight_layout()
        figure.savefig(args.plot, dpi=110)
        print(f"chart: {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
