"""Plots of a run's time histories.

    python -m touchdown.plot RUN.h5 -o DIR

writes DIR/energies.png (energies, dissipated work and the balance error), DIR/contacts.png
(contact counts and the largest overlap) and DIR/probe_NAME.png for every probe, and prints the
paths it wrote. Given a landing file (RUN_landing.h5, format touchdown-landing), or a run file with
one beside it, it also writes landing_forces.png (per-leg and total impact force, the paper's
Fig. 12), landing_kinematics.png and landing_ledger.png (the energy ledger of Section 5.3), and
landing_von_mises.png when the run file's frames carry a flexible footpad's von Mises stress (the
footpad's stress nephogram at several instants, the paper's Fig. 13); see touchdown.landing.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Dict, List, Optional, Sequence

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .landing import is_landing_file, plot_landing, plot_mesh_stress  # noqa: E402
from .reader import Run, RunFileError  # noqa: E402

DISSIPATION = [
    "normal_damping_work",
    "tangential_damping_work",
    "friction_work",
    "rolling_friction_work",
    "bond_breakage_work",
    "boundary_damping_work",
]
ELASTIC = ["normal_elastic_energy", "tangential_elastic_energy", "bond_elastic_energy",
           "rolling_elastic_energy"]
# Contact energy that appears when a bond breaks at an overlap: it enters the dissipated sum with a
# minus sign, as in EnergyReport::dissipated() (docs/theory/bonds.md, "Energy").
APPEARED = ["bond_break_contact_energy"]


def _sum(h: Dict[str, np.ndarray], names: List[str]) -> np.ndarray:
    """Sum of the columns that the file has (older files lack the bond and boundary terms)."""
    total = np.zeros_like(h["time"])
    for name in names:
        if name in h:
            total = total + h[name]
    return total


def _save(figure, path: Path, written: List[Path]) -> None:
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    written.append(path)


def plot_energies(h: Dict[str, np.ndarray], title: str, path: Path, written: List[Path]) -> None:
    t = h["time"]
    kinetic = h["translational_kinetic_energy"] + h["rotational_kinetic_energy"]
    potential = h["gravitational_potential_energy"] - h["gravitational_potential_energy"][0]
    elastic = _sum(h, ELASTIC)
    dissipated = _sum(h, DISSIPATION) - _sum(h, APPEARED)
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True,
                                         gridspec_kw={"height_ratios": [3, 1]})
    top.plot(t, kinetic, label="kinetic (translational + rotational)")
    top.plot(t, potential, label="gravitational potential - V(0)")
    top.plot(t, elastic, label="elastic (contact springs and bonds)")
    top.plot(t, dissipated, label="dissipated (damping, friction, breakage, boundaries)")
    if np.any(h["work_by_moving_walls"] != 0):
        top.plot(t, h["work_by_moving_walls"], label="work by moving walls")
    top.set_ylabel("energy [J]")
    top.set_title(title)
    top.legend(loc="best", fontsize="small")
    top.grid(True, alpha=0.3)
    bottom.plot(t, h["energy_balance_error"], color="black")
    bottom.set_ylabel("balance error [J]")
    bottom.set_xlabel("time [s]")
    bottom.grid(True, alpha=0.3)
    _save(figure, path, written)


def plot_contacts(h: Dict[str, np.ndarray], title: str, path: Path, written: List[Path]) -> None:
    t = h["time"]
    figure, left = plt.subplots(figsize=(8, 4.5))
    left.plot(t, h["particle_contacts"], label="particle-particle contacts")
    left.plot(t, h["wall_contacts"], label="particle-wall contacts")
    left.set_xlabel("time [s]")
    left.set_ylabel("contacts")
    left.grid(True, alpha=0.3)
    right = left.twinx()
    right.plot(t, h["max_overlap_fraction"], color="tab:red", linestyle="--",
               label="largest overlap / radius")
    right.set_ylabel("largest overlap / radius", color="tab:red")
    lines = left.get_legend_handles_labels()
    more = right.get_legend_handles_labels()
    left.legend(lines[0] + more[0], lines[1] + more[1], loc="best", fontsize="small")
    left.set_title(title)
    _save(figure, path, written)


def plot_probe(h: Dict[str, np.ndarray], units: Dict[str, str], name: str, title: str,
               path: Path, written: List[Path]) -> None:
    t = h["time"]
    figure, axes = plt.subplots(figsize=(8, 4.5))
    for axis in "xyz":
        axes.plot(t, h[f"{name}_{axis}"], label=f"{name}_{axis}")
    axes.set_xlabel("time [s]")
    axes.set_ylabel(f"{name} [{units.get(name + '_x', '')}]")
    axes.set_title(f"{title}: probe {name}")
    axes.legend(loc="best", fontsize="small")
    axes.grid(True, alpha=0.3)
    _save(figure, path, written)


def plot_run(run_file: Path, out_dir: Path) -> List[Path]:
    """Writes every plot of `run_file` into `out_dir`; returns the paths written."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written: List[Path] = []
    with Run(run_file) as run:
        h = run.history
        units = run.history_units
        probes = run.probe_names()
        meta = run.metadata
    if h["time"].size == 0:
        raise RunFileError(f"{run_file}: the time history is empty")
    title = f"{Path(meta.scene_file).name} ({meta.status})"
    plot_energies(h, title, out_dir / "energies.png", written)
    plot_contacts(h, title, out_dir / "contacts.png", written)
    for name in probes:
        plot_probe(h, units, name, title, out_dir / f"probe_{name}.png", written)
    return written


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m touchdown.plot",
                                     description="Plot the time histories of a touchdown run.")
    parser.add_argument("run_file", type=Path, help="the run's HDF5 file (RUN.h5)")
    parser.add_argument("-o", "--out", type=Path, default=None,
                        help="folder for the PNGs (default: RUN_plots beside the run file)")
    args = parser.parse_args(argv)
    out_dir = args.out or args.run_file.with_name(args.run_file.stem + "_plots")
    try:
        if is_landing_file(args.run_file):
            written = plot_landing(args.run_file, out_dir)
        else:
            written = plot_run(args.run_file, out_dir)
            beside = args.run_file.with_name(args.run_file.stem + "_landing.h5")
            if beside.is_file():
                written += plot_landing(beside, out_dir)
            else:
                plot_mesh_stress(args.run_file, out_dir / "landing_von_mises.png", written)
    except RunFileError as error:
        print(f"touchdown.plot: {error}", file=sys.stderr)
        return 2
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
