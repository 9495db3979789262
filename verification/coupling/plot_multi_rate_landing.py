#!/usr/bin/env python3
"""Chart of the multi-rate option at the flexible level (docs/verification/coupling.md,
"Multi-rate at the flexible level"): closure and force error against the long step, and the
speed-up against k, from the CSVs written by coupling_multi_rate_landing_study.

    python3 verification/coupling/plot_multi_rate_landing.py \
        docs/verification/coupling_multi_rate_footpad.csv \
        docs/verification/coupling_multi_rate_landing.csv \
        docs/verification/coupling_multi_rate_landing.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    return [r for r in csv.DictReader(open(path)) if r["blew_up"] == "0"]


def main(footpad_csv, landing_csv, png_path):
    fig, (ax_error, ax_speed) = plt.subplots(1, 2, figsize=(11, 4.2))
    cases = (("footpad on R = 45 mm spheres", rows(footpad_csv), "s"),
             ("lander on the four patches", rows(landing_csv), "o"))
    for label, r, marker in cases:
        k_gt_1 = [x for x in r if int(x["k"]) > 1]
        h = [float(x["long_step_s"]) for x in k_gt_1]
        ax_error.loglog(h, [float(x["mean_force_error"]) for x in k_gt_1], marker + "-",
                        label=f"{label}: mean |F - F(k=1)| / peak")
        ax_error.loglog([float(x["long_step_s"]) for x in r],
                        [abs(float(x["max_closure"])) for x in r], marker + "--",
                        label=f"{label}: max |coupled closure|")
        if label.startswith("lander"):
            ax_error.loglog([float(x["long_step_s"]) for x in r],
                            [abs(float(x["end_closure"])) for x in r], marker + ":",
                            label=f"{label}: |landing ledger closure| at 0.06 s")
        ax_speed.semilogx([int(x["k"]) for x in r], [float(x["speed_up"]) for x in r],
                          marker + "-", label=label)
    ax_error.set_xlabel("long step h = k dt (s)")
    ax_error.set_ylabel("relative error")
    ax_error.set_title("multi-rate at the flexible level (fixed path)")
    ax_error.grid(True, which="both", alpha=0.3)
    ax_error.legend(fontsize=7)
    ax_speed.set_xlabel("k (DEM steps per multibody / structure step)")
    ax_speed.set_ylabel("wall time (k = 1) / wall time (k)")
    ax_speed.set_title("speed-up (one core of a shared 2-core machine)")
    ax_speed.set_xticks([1, 2, 4, 8, 16])
    ax_speed.set_xticklabels(["1", "2", "4", "8", "16"])
    ax_speed.grid(True, which="both", alpha=0.3)
    ax_speed.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: plot_multi_rate_landing.py FOOTPAD_CSV LANDING_CSV PNG")
    main(sys.argv[1], sys.argv[2], sys.argv[3])
