"""The landing file of a run with a lander (format "touchdown-landing", docs/landing.md#output) and
its plots in the style of Ji & Liang (2021): Fig. 12 (per-leg and total impact force against
time), the energy ledger E0..E4 and the soil's share E4/E0 (the paper's Section 5.3), the
kinematics (impact depth, footpad penetration, cabin velocity, buffer strokes), and, when the run
file's frames carry a flexible footpad's von Mises stress, the footpad's stress nephogram at
several instants (the paper's Fig. 13).

    from touchdown.landing import Landing
    landing = Landing("runs/lunar_quick/lunar_quick_landing.h5")
    landing.series["leg0_force"], landing.ledger["E4_over_E0"], landing.strut_forces()
    landing.buffer_forces(), landing.cabin_forces_up(), landing.peak_leg_readings()
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Union

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .reader import Mesh, Run, RunFileError  # noqa: E402

PathLike = Union[str, Path]
LEGS = 4


def _text(value) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)


def is_landing_file(path: PathLike) -> bool:
    """True when `path` is an HDF5 file of format touchdown-landing."""
    try:
        with h5py.File(path, "r") as f:
            return _text(f.attrs.get("format", "")) == "touchdown-landing"
    except (OSError, ValueError):
        return False


@dataclass
class Landing:
    """Everything a landing file holds, read at once."""

    path: Path
    metadata: Dict[str, str] = field(default_factory=dict)
    series: Dict[str, np.ndarray] = field(default_factory=dict)
    units: Dict[str, str] = field(default_factory=dict)
    lander: Dict[str, float] = field(default_factory=dict)
    summary: Dict[str, float] = field(default_factory=dict)
    ledger: Dict[str, float] = field(default_factory=dict)
    ledger_final: Dict[str, float] = field(default_factory=dict)
    timing: Dict[str, float] = field(default_factory=dict)  # wall time by phase, s ({} if absent)

    def __init__(self, path: PathLike):
        self.path = Path(path)
        try:
            f = h5py.File(self.path, "r")
        except (OSError, ValueError) as error:
            raise RunFileError(f"{self.path}: not a readable HDF5 file ({error})") from None
        with f:
            if _text(f.attrs.get("format", "")) != "touchdown-landing":
                raise RunFileError(f"{self.path}: not a touchdown landing file")
            self.metadata = {k: _text(v) for k, v in f["metadata"].attrs.items()}
            g = f["time_series"]
            columns = [_text(c) for c in g.attrs["columns"]]
            self.series = {c: np.asarray(g[c][:], dtype=float) for c in columns}
            self.units = {c: _text(g[c].attrs.get("unit", "")) for c in columns}

            def group(name: str) -> Dict[str, float]:
                if name not in f:
                    return {}
                return {k: float(v) for k, v in f[name].attrs.items()
                        if np.isscalar(v) and not isinstance(v, (bytes, str))}

            self.lander = group("lander")
            self.summary = group("summary")
            self.ledger = group("ledger")
            self.ledger_final = group("ledger_final")
            self.timing = group("timing")
            if "ledger" in f:
                self.metadata["ledger_instant"] = _text(f["ledger"].attrs.get(
                    "instant", self.metadata.get("ledger_instant", "")))

    @property
    def status(self) -> str:
        return self.metadata.get("status", "")

    def leg_forces(self) -> np.ndarray:
        """(4, rows) magnitudes of the soil force on each footpad, N."""
        return np.array([self.series[f"leg{k}_force"] for k in range(LEGS)])

    @property
    def has_struts(self) -> bool:
        """True when the file has the struts' columns (strut{k}_force, total_strut_force,
        strut_contacts; files written before them, same format version, lack them)."""
        return all(f"strut{k}_force" in self.series for k in range(LEGS))

    def strut_forces(self) -> np.ndarray:
        """(4, rows) magnitudes of the soil force on each leg's struts (capsule chains; not in
        leg_forces()), N; zeros for a file without the struts' columns."""
        rows = self.series["time"].size
        return np.array([self.series.get(f"strut{k}_force", np.zeros(rows)) for k in range(LEGS)])

    def peak_strut_forces(self) -> np.ndarray:
        """(4,) largest strut force per leg over the run: /summary's peak_strut{k}_force (every
        multibody step), else the series' maximum (its rows only), else zeros."""
        out = np.zeros(LEGS)
        forces = self.strut_forces()
        for k in range(LEGS):
            key = f"peak_strut{k}_force"
            if key in self.summary:
                out[k] = self.summary[key]
            elif forces.shape[1] > 0:
                out[k] = float(forces[k].max())
        return out

    @property
    def has_leg_readings(self) -> bool:
        """True when the file has the legs' other two readings (buffer{k}_force, cabin{k}_force,
        cabin{k}_force_up, cabin{k}_force_x/_y/_z; files written before them, same format version,
        lack them, and so do the rigid lander's: it has no legs)."""
        if not all(f"buffer{k}_force" in self.series and f"cabin{k}_force" in self.series
                   for k in range(LEGS)):
            return False
        return bool(np.any(np.isfinite(self.buffer_forces())))

    def _per_leg(self, pattern: str) -> np.ndarray:
        rows = self.series["time"].size
        return np.array([self.series.get(pattern.format(k), np.full(rows, np.nan))
                         for k in range(LEGS)])

    def buffer_forces(self) -> np.ndarray:
        """(4, rows) the primary struts' axial forces (the buffers', compression positive), N;
        NaN at the rigid level and for a file without the columns."""
        return self._per_leg("buffer{}_force")

    def cabin_forces(self) -> np.ndarray:
        """(4, rows) magnitudes of each leg's force on the cabin (hinge + secondary struts), N;
        NaN at the rigid level and for a file without the columns."""
        return self._per_leg("cabin{}_force")

    def cabin_forces_up(self) -> np.ndarray:
        """(4, rows) each leg's force on the cabin along -gravity (positive: holding it up), N."""
        return self._per_leg("cabin{}_force_up")

    def cabin_force_vectors(self) -> np.ndarray:
        """(4, rows, 3) each leg's force on the cabin, world components, N."""
        return np.stack([self._per_leg("cabin{}_force_" + axis) for axis in "xyz"], axis=-1)

    def peak_leg_readings(self) -> Dict[str, np.ndarray]:
        """{"buffer", "cabin"}: (4,) peaks per leg over the run from /summary's
        peak_buffer{k}_force and peak_cabin{k}_force (every multibody step), else the series'
        maxima (its rows only); NaN where they do not apply."""
        out = {}
        for name, series in (("buffer", self.buffer_forces()), ("cabin", self.cabin_forces())):
            peaks = np.full(LEGS, np.nan)
            for k in range(LEGS):
                key = f"peak_{name}{k}_force"
                if key in self.summary:
                    peaks[k] = self.summary[key]
                elif series.shape[1] > 0 and np.any(np.isfinite(series[k])):
                    peaks[k] = float(np.nanmax(series[k]))
            out[name] = peaks
        return out


def _save(figure, path: Path, written: List[Path]) -> None:
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    written.append(path)


def _title(landing: Landing) -> str:
    mode = landing.metadata.get("landing_mode", "")
    return (f"{Path(landing.metadata.get('scene_file', '')).name}: "
            f"{landing.metadata.get('fidelity', '')}{', mode ' + mode if mode else ''} "
            f"({landing.status})")


def plot_forces(landing: Landing, path: Path, written: List[Path]) -> None:
    """Fig. 12 style: impact force of each leg and the total against time, kN; with the legs'
    readings in the file (not at the rigid level), a third panel of each leg's push on the cabin
    and its buffer's axial force."""
    t = landing.series["time"]
    readings = landing.has_leg_readings
    if readings:
        figure, (legs, total, loads) = plt.subplots(3, 1, figsize=(8, 10), sharex=True)
    else:
        figure, (legs, total) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for k, force in enumerate(landing.leg_forces()):
        legs.plot(t, 1e-3 * force, label=f"leg {k + 1}")
    struts = landing.strut_forces()
    for k, force in enumerate(struts):
        if np.any(force > 0.0):  # the struts that touched the soil (not in the leg forces)
            legs.plot(t, 1e-3 * force, linestyle="--", color=f"C{k}", label=f"leg {k + 1} struts")
    legs.set_ylabel("leg impact force (kN)")
    legs.legend(loc="best", fontsize="small")
    legs.grid(True, alpha=0.3)
    legs.set_title(_title(landing))
    total.plot(t, 1e-3 * landing.series["total_force"], color="black", label="total")
    if not readings:
        total.set_xlabel("time (s)")
    total.set_ylabel("total impact force (kN)")
    total.grid(True, alpha=0.3)
    peak = landing.summary.get("peak_total_force")
    if peak:
        total.axhline(1e-3 * peak, color="grey", linestyle=":",
                      label=f"peak {1e-3 * peak:.1f} kN")
    total.legend(loc="best", fontsize="small")
    if readings:
        # The legs' two other readings (docs/theory/lander.md, "Leg loads"): the leg's push on
        # the cabin along -gravity (solid) and the primary strut's axial force (dashed).
        for k, force in enumerate(landing.cabin_forces_up()):
            loads.plot(t, 1e-3 * force, color=f"C{k}", label=f"leg {k + 1} on cabin (up)")
        for k, force in enumerate(landing.buffer_forces()):
            loads.plot(t, 1e-3 * force, color=f"C{k}", linestyle="--",
                       label=f"leg {k + 1} buffer (axial)")
        loads.set_xlabel("time (s)")
        loads.set_ylabel("leg load (kN)")
        loads.legend(loc="best", fontsize="small", ncol=2)
        loads.grid(True, alpha=0.3)
    _save(figure, path, written)


def plot_kinematics(landing: Landing, path: Path, written: List[Path]) -> None:
    """Impact depth, footpad penetration, cabin velocity and buffer strokes against time."""
    s = landing.series
    t = s["time"]
    figure, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    axes[0].plot(t, 1e3 * s["impact_depth"], color="black", label="impact depth (centre of mass)")
    for k in range(LEGS):
        axes[0].plot(t, 1e3 * s[f"footpad{k}_penetration"], linestyle="--",
                     label=f"footpad {k + 1} penetration")
    axes[0].set_ylabel("depth (mm)")
    axes[0].legend(loc="best", fontsize="small")
    axes[0].set_title(_title(landing))
    axes[1].plot(t, s["cabin_vz"], label="cabin v_z")
    axes[1].set_ylabel("cabin velocity (m/s)")
    axes[1].legend(loc="best", fontsize="small")
    for k in range(LEGS):
        axes[2].plot(t, 1e3 * s[f"buffer{k}_stroke"], label=f"buffer {k + 1}")
    axes[2].set_ylabel("buffer stroke (mm)")
    axes[2].set_xlabel("time (s)")
    axes[2].legend(loc="best", fontsize="small")
    for a in axes:
        a.grid(True, alpha=0.3)
    _save(figure, path, written)


LEDGER_TERMS = [("E0", "E0 lander before landing"), ("E1", "E1 strain"),
                ("E2", "E2 lander mechanical"), ("E3", "E3 buffers"), ("E4", "E4 soil share"),
                ("E4_measured", "E4 measured on the soil side")]


def plot_ledger(landing: Landing, path: Path, written: List[Path]) -> None:
    """The energy ledger of the paper's Section 5.3: at its instant (bars) and its terms against time
    (curves)."""
    s = landing.series
    t = s["time"]
    figure, (bars, curves) = plt.subplots(2, 1, figsize=(8, 8))
    for ledger, offset, what in [(landing.ledger, -0.2,
                                  f"at {landing.metadata.get('ledger_instant', '')}"),
                                 (landing.ledger_final, 0.2, "at the end")]:
        if not ledger:
            continue
        values = [ledger.get(key, 0.0) for key, _ in LEDGER_TERMS]
        x = np.arange(len(values)) + offset
        bars.bar(x, values, width=0.4,
                 label=f"{what}, t = {ledger.get('time', 0.0):.3f} s: "
                       f"E4/E0 = {ledger.get('E4_over_E0', 0.0):.3f}, "
                       f"closure {ledger.get('closure_error', 0.0):.1e}")
    bars.set_xticks(np.arange(len(LEDGER_TERMS)))
    bars.set_xticklabels(["E0", "E1", "E2", "E3", "E4", "E4 (soil side)"])
    bars.set_ylabel("energy (J)")
    bars.axhline(0.0, color="black", linewidth=0.8)
    bars.legend(loc="best", fontsize="small")
    bars.set_title(_title(landing))
    for key, label in [("E1_strain", "E1 strain"), ("E2_lander_mechanical", "E2 lander mechanical"),
                       ("E3_buffers", "E3 buffers"), ("E4_soil", "E4 soil share"),
                       ("E4_soil_measured", "E4 measured (soil side)"),
                       ("soil_mechanical_energy", "soil mechanical (change)"),
                       ("soil_dissipated", "soil dissipated")]:
        style = ":" if key in ("E4_soil_measured",) else "-"
        curves.plot(t, s[key], linestyle=style, label=label)
    curves.set_xlabel("time (s)")
    curves.set_ylabel("energy (J)")
    curves.grid(True, alpha=0.3)
    curves.legend(loc="best", fontsize="small")
    _save(figure, path, written)


def stressed_meshes(run: Run) -> Dict[str, List[tuple]]:
    """Mesh name -> [(frame index, time, peak von Mises in Pa)] over the frames whose mesh of
    that name carries stress (triangle meshes only)."""
    out: Dict[str, List[tuple]] = {}
    times = run.frame_times()
    for index in range(run.frame_count):
        for m in run.meshes(index):
            if m.kind == "triangles" and m.von_mises is not None and m.cell_count > 0:
                out.setdefault(m.name, []).append((index, float(times[index]),
                                                   float(np.max(m.von_mises))))
    return out


def _snapshot_frames(history: List[tuple], panels: int) -> List[tuple]:
    """`panels` frames spread over the stressed history, always including the peak's."""
    peak = max(range(len(history)), key=lambda k: history[k][2])
    chosen = {int(round(x)) for x in np.linspace(0, len(history) - 1, panels)}
    if peak not in chosen:
        chosen.remove(min(chosen, key=lambda k: abs(k - peak)))
        chosen.add(peak)
    return [history[k] for k in sorted(chosen)]


def plot_mesh_stress(run_file: PathLike, path: Path, written: List[Path],
                     mesh_name: Optional[str] = None, panels: int = 4) -> bool:
    """Fig. 13 style: von Mises stress (MPa) of one footpad's triangles at `panels` instants,
    projected on the x-y plane (the bed plane of a level landing), on one colour scale. Without
    `mesh_name` the mesh with the largest stress of the run is drawn. Returns False (and writes nothing) when no
    frame carries stress (a rigid lander)."""
    with Run(run_file) as run:
        stressed = stressed_meshes(run)
        if not stressed:
            return False
        if mesh_name is None:
            mesh_name = max(stressed, key=lambda n: max(p for _, _, p in stressed[n]))
        if mesh_name not in stressed:
            raise RunFileError(f"{run_file}: no frame has von Mises stress on mesh {mesh_name!r} "
                               f"(meshes with stress: {sorted(stressed)})")
        # From the first frame with any stress on (an unloaded mesh before contact shows nothing).
        history = [h for h in stressed[mesh_name] if h[2] > 0.0] or stressed[mesh_name]
        chosen = _snapshot_frames(history, min(panels, len(history)))
        snapshots = [(time, run.meshes(index)) for index, time, _ in chosen]
    meshes: List[tuple] = []
    for time, frame_meshes in snapshots:
        meshes.append((time, next(m for m in frame_meshes if m.name == mesh_name)))
    top = max(float(np.max(m.von_mises)) for _, m in meshes)
    norm = matplotlib.colors.Normalize(vmin=0.0, vmax=1e-6 * top if top > 0 else 1.0)
    figure, axes = plt.subplots(1, len(meshes), figsize=(3.6 * len(meshes) + 1.2, 3.8),
                                squeeze=False)
    image = None
    for axis, (time, m) in zip(axes[0], meshes):
        image = axis.tripcolor(m.vertices[:, 0], m.vertices[:, 1], m.cells,
                               facecolors=1e-6 * m.von_mises, cmap="jet", norm=norm,
                               edgecolors="none")
        axis.set_aspect("equal")
        axis.set_title(f"t = {time:.4f} s\nmax {1e-6 * float(np.max(m.von_mises)):.2f} MPa",
                       fontsize="small")
        axis.set_xlabel("x (m)")
    axes[0][0].set_ylabel("y (m)")
    figure.suptitle(f"von Mises stress of {mesh_name} (projected on the x-y plane)", fontsize="medium")
    figure.colorbar(image, ax=list(axes[0]), label="von Mises stress (MPa)", shrink=0.85)
    figure.savefig(path, dpi=120)
    plt.close(figure)
    written.append(path)
    return True


def plot_landing(landing_file: PathLike, out_dir: Path) -> List[Path]:
    """Writes landing_forces.png, landing_kinematics.png and landing_ledger.png of a landing file,
    and landing_von_mises.png when the run file beside it (metadata particle_file) has frames
    with von Mises stress on a mesh; returns the paths."""
    landing = Landing(landing_file)
    if landing.series["time"].size == 0:
        raise RunFileError(f"{landing_file}: the landing time series is empty")
    out_dir.mkdir(parents=True, exist_ok=True)
    written: List[Path] = []
    plot_forces(landing, out_dir / "landing_forces.png", written)
    plot_kinematics(landing, out_dir / "landing_kinematics.png", written)
    plot_ledger(landing, out_dir / "landing_ledger.png", written)
    particle_file = landing.metadata.get("particle_file", "")
    run_file = Path(landing_file).with_name(particle_file) if particle_file else None
    if run_file is not None and run_file.is_file():
        plot_mesh_stress(run_file, out_dir / "landing_von_mises.png", written)
    return written
