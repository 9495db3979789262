"""The landing file reader and its plots (`python -m touchdown.plot RUN_landing.h5`), on a
synthetic landing file written with h5py following the documented layout (docs/landing.md)."""

from pathlib import Path

import h5py
import numpy as np
import pytest

from touchdown.landing import Landing, is_landing_file, plot_landing
from touchdown.plot import main
from touchdown.reader import RunFileError

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def landing_columns(struts: bool = True, readings: bool = True):
    c = [("time", "s"), ("step", "1")]
    c += [(f"leg{k}_force", "N") for k in range(4)] + [(f"leg{k}_force_up", "N") for k in range(4)]
    c += [("total_force", "N"), ("total_force_up", "N"), ("cabin_vx", "m/s"), ("cabin_vy", "m/s"),
          ("cabin_vz", "m/s"), ("centre_of_mass_height", "m"), ("impact_depth", "m")]
    c += [(f"footpad{k}_penetration", "m") for k in range(4)]
    c += [(f"buffer{k}_stroke", "m") for k in range(4)]
    c += [(f"buffer{k}_crush_work", "J") for k in range(4)]
    c += [(n, "J") for n in ["lander_kinetic_energy", "lander_potential_energy", "E1_strain",
                             "E2_lander_mechanical", "E3_buffers", "E4_soil", "E4_soil_measured",
                             "soil_mechanical_energy", "soil_kinetic_energy", "soil_dissipated"]]
    c += [("ledger_closure_error", "1"), ("coupled_closure_error", "1"), ("mesh_contacts", "1")]
    if struts:
        c += [(f"strut{k}_force", "N") for k in range(4)]
        c += [("total_strut_force", "N"), ("strut_contacts", "1")]
    if struts and readings:
        c += [(f"buffer{k}_force", "N") for k in range(4)]
        c += [(f"cabin{k}_force", "N") for k in range(4)]
        c += [(f"cabin{k}_force_up", "N") for k in range(4)]
        c += [(f"cabin{k}_force_{axis}", "N") for axis in "xyz" for k in range(4)]
    return c


def write_landing(path: Path, rows: int = 50, struts: bool = True, readings: bool = True,
                  rigid: bool = False) -> None:
    """A half-sine impact of 10 ms per leg (leg k peaking at 10 (k + 1) kN) and a ledger; with
    `struts`, leg 1's struts touch (a 2 kN half-sine over 5-15 ms) and the summary has the peaks
    per leg (without: a file written before the struts' columns); with `readings`, the legs'
    buffer force (the pad force capped at the honeycomb's 15 kN) and force on the cabin (0.8 of
    the pad force, up, with a lateral 0.1) and their peaks; `rigid`: a rigid lander's file, which
    has no such columns or peaks (it has no legs), with the metadata's fidelity "rigid"."""
    if rigid:
        readings = False
    columns = landing_columns(struts, readings)
    t = np.linspace(0.0, 0.02, rows)
    pulse = np.where(t < 0.01, np.sin(np.pi * t / 0.01), 0.0)
    values = {name: np.zeros(rows) for name, _ in columns}
    values["time"] = t
    values["step"] = np.arange(rows, dtype=float)
    for k in range(4):
        values[f"leg{k}_force"] = 1e4 * (k + 1) * pulse
        values[f"leg{k}_force_up"] = values[f"leg{k}_force"]
    values["total_force"] = sum(values[f"leg{k}_force"] for k in range(4))
    values["E4_soil"] = 1000.0 * t / 0.02
    values["E4_soil_measured"] = values["E4_soil"]
    if struts:
        strut = np.where((t > 0.005) & (t < 0.015), np.sin(np.pi * (t - 0.005) / 0.01), 0.0)
        values["strut1_force"] = 2e3 * strut
        values["total_strut_force"] = values["strut1_force"]
        values["strut_contacts"] = np.where(strut > 0.0, 3.0, 0.0)
    has_readings = struts and readings
    if has_readings:
        for k in range(4):
            pad = values[f"leg{k}_force"]
            values[f"buffer{k}_force"] = np.minimum(pad, 1.5e4)
            values[f"cabin{k}_force_x"] = 0.1 * pad
            values[f"cabin{k}_force_y"] = np.zeros(rows)
            values[f"cabin{k}_force_z"] = 0.8 * pad
            values[f"cabin{k}_force_up"] = values[f"cabin{k}_force_z"]
            values[f"cabin{k}_force"] = np.hypot(0.1 * pad, 0.8 * pad)
    string = h5py.string_dtype()
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "touchdown-landing"
        f.attrs["format_version"] = np.int64(1)
        m = f.create_group("metadata")
        for key, value in [("scene_file", "scenes/synthetic.yaml"),
                           ("fidelity", "rigid" if rigid else "rigid_with_buffers"),
                           ("landing_mode", "4-0"), ("status", "completed")]:
            m.attrs.create(key, value, dtype=string)
        g = f.create_group("time_series")
        g.attrs.create("columns", [n for n, _ in columns], dtype=string)
        for name, unit in columns:
            d = g.create_dataset(name, data=values[name], maxshape=(None,), chunks=True)
            d.attrs.create("unit", unit, dtype=string)
        s = f.create_group("summary")
        s.attrs["peak_total_force"] = float(values["total_force"].max()) if rows else 0.0
        if struts and rows:
            for k in range(4):
                s.attrs[f"peak_strut{k}_force"] = float(values[f"strut{k}_force"].max())
            s.attrs["peak_total_strut_force"] = float(values["total_strut_force"].max())
            s.attrs["max_strut_contacts"] = float(values["strut_contacts"].max())
        if has_readings and rows:
            for k in range(4):
                for name in ("buffer", "cabin"):
                    s.attrs[f"peak_{name}{k}_force"] = float(values[f"{name}{k}_force"].max())
        ledger = f.create_group("ledger")
        for key, value in [("time", 0.005), ("E0", 1000.0), ("E1", 0.0), ("E2", 600.0),
                           ("E3", 0.0), ("E4", 400.0), ("E4_over_E0", 0.4), ("E4_measured", 400.0),
                           ("closure_error", 0.0)]:
            ledger.attrs[key] = value
        ledger.attrs.create("instant", "max_total_force", dtype=string)


@pytest.fixture
def landing_file(tmp_path):
    path = tmp_path / "drop_landing.h5"
    write_landing(path)
    return path


def test_landing_reader_gives_series_summary_and_ledger(landing_file):
    assert is_landing_file(landing_file)
    landing = Landing(landing_file)
    assert landing.status == "completed"
    assert landing.leg_forces().shape == (4, 50)
    assert landing.units["leg0_force"] == "N"
    assert landing.ledger["E4_over_E0"] == pytest.approx(0.4)
    assert landing.metadata["ledger_instant"] == "max_total_force"
    assert landing.summary["peak_total_force"] == pytest.approx(landing.series["total_force"].max())
    assert landing.ledger_final == {}


def test_landing_reader_gives_the_strut_forces_per_leg(landing_file):
    landing = Landing(landing_file)
    assert landing.has_struts
    forces = landing.strut_forces()
    assert forces.shape == (4, 50)
    assert landing.units["strut1_force"] == "N"
    assert landing.units["total_strut_force"] == "N"
    assert landing.units["strut_contacts"] == "1"
    # Only leg 1's struts touch; the summary's peaks per leg are the file's.
    assert np.all(forces[[0, 2, 3]] == 0.0)
    assert forces[1].max() > 1e3
    assert landing.peak_strut_forces() == pytest.approx([0.0, forces[1].max(), 0.0, 0.0])
    assert landing.summary["peak_total_strut_force"] == pytest.approx(forces[1].max())
    assert landing.summary["max_strut_contacts"] == 3.0


def test_a_landing_file_without_strut_columns_still_reads_and_plots(tmp_path):
    # Files written before the struts' columns (the same format version 1): the reader finds
    # columns by name, so nothing breaks; the strut forces read as zeros.
    path = tmp_path / "old_landing.h5"
    write_landing(path, struts=False)
    landing = Landing(path)
    assert not landing.has_struts
    assert "strut0_force" not in landing.series
    assert landing.strut_forces().shape == (4, 50)
    assert np.all(landing.strut_forces() == 0.0)
    assert np.all(landing.peak_strut_forces() == 0.0)
    assert main([str(path), "-o", str(tmp_path / "plots")]) == 0


def test_plot_of_a_landing_file_writes_force_kinematics_and_ledger(landing_file, tmp_path, capsys):
    out = tmp_path / "plots"
    assert main([str(landing_file), "-o", str(out)]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == ["landing_forces.png", "landing_kinematics.png", "landing_ledger.png"]
    for path in out.iterdir():
        data = path.read_bytes()
        assert data.startswith(PNG_SIGNATURE)
        assert len(data) > 10_000  # a real figure
    assert len(capsys.readouterr().out.split()) == 3


def test_plot_of_a_run_file_adds_the_landing_beside_it(synthetic_run, tmp_path):
    landing = synthetic_run.with_name(synthetic_run.stem + "_landing.h5")
    write_landing(landing)
    out = tmp_path / "both"
    assert main([str(synthetic_run), "-o", str(out)]) == 0
    names = {p.name for p in out.iterdir()}
    assert {"energies.png", "landing_forces.png", "landing_ledger.png"} <= names


def test_a_run_file_is_not_a_landing_file(synthetic_run, tmp_path):
    assert not is_landing_file(synthetic_run)
    with pytest.raises(RunFileError, match="not a touchdown landing file"):
        Landing(synthetic_run)
    with pytest.raises(RunFileError, match="empty"):
        empty = tmp_path / "empty_landing.h5"
        write_landing(empty, rows=0)
        plot_landing(empty, tmp_path / "x")


def png_height(path: Path) -> int:
    """Height in pixels from the PNG's IHDR chunk (bytes 20-24, big-endian)."""
    return int.from_bytes(path.read_bytes()[20:24], "big")


def test_landing_reader_gives_the_legs_buffer_and_cabin_forces(landing_file):
    landing = Landing(landing_file)
    assert landing.has_leg_readings
    buffer, cabin, up = landing.buffer_forces(), landing.cabin_forces(), landing.cabin_forces_up()
    assert buffer.shape == cabin.shape == up.shape == (4, 50)
    assert landing.cabin_force_vectors().shape == (4, 50, 3)
    assert landing.units["buffer2_force"] == "N" and landing.units["cabin3_force_up"] == "N"
    # Leg k's pad peaks at 10 (k + 1) kN: the buffer caps at 15 kN from leg 1 on.
    assert buffer.max(axis=1) == pytest.approx([1e4, 1.5e4, 1.5e4, 1.5e4], rel=1e-2)
    assert np.linalg.norm(landing.cabin_force_vectors(), axis=-1) == pytest.approx(cabin)
    peaks = landing.peak_leg_readings()
    assert peaks["buffer"] == pytest.approx(buffer.max(axis=1))
    assert peaks["cabin"] == pytest.approx(cabin.max(axis=1))


def test_a_rigid_landing_has_no_leg_readings_and_the_two_panel_plot(tmp_path):
    # The rigid lander is one body: no buffers, no hinge; its file has no such columns, and the
    # API answers NaN for them.
    path = tmp_path / "rigid_landing.h5"
    write_landing(path, rigid=True)
    landing = Landing(path)
    assert "buffer0_force" not in landing.series
    assert not landing.has_leg_readings
    assert np.all(np.isnan(landing.buffer_forces())) and np.all(np.isnan(landing.cabin_forces()))
    assert np.all(np.isnan(landing.peak_leg_readings()["cabin"]))
    out_rigid, out_legs = tmp_path / "rigid", tmp_path / "legs"
    assert main([str(path), "-o", str(out_rigid)]) == 0
    legs = tmp_path / "legs_landing.h5"
    write_landing(legs)
    assert main([str(legs), "-o", str(out_legs)]) == 0
    # The forces figure gains the legs' panel only where they apply (7 in against 10 in tall).
    assert png_height(out_rigid / "landing_forces.png") < png_height(out_legs / "landing_forces.png")


def test_a_landing_file_without_leg_readings_still_reads_and_plots(tmp_path):
    # Files written before the legs' readings (the same format version 1).
    path = tmp_path / "older_landing.h5"
    write_landing(path, readings=False)
    landing = Landing(path)
    assert landing.has_struts and not landing.has_leg_readings
    assert landing.buffer_forces().shape == (4, 50)
    assert np.all(np.isnan(landing.buffer_forces()))
    assert np.all(np.isnan(landing.peak_leg_readings()["buffer"]))
    assert main([str(path), "-o", str(tmp_path / "plots")]) == 0
