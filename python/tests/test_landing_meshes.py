"""The lander's meshes in a landing's particle frames (docs/scene-format.md, "Meshes in frames"):
the reader gives them back (Frame.meshes, Run.meshes), the von Mises nephogram is drawn when a
mesh carries stress and not otherwise, and a real landing's frames and XDMF mesh grids agree
(with ParaView when it is installed)."""

import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np
import pytest

from touchdown import Run, RunFileError
from touchdown.landing import plot_mesh_stress
from touchdown.plot import main

from conftest import REPO, write_synthetic_run

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def dish(rings=3, sectors=12, radius=0.2):
    """A flat disc of triangles (centre + rings), vertices (V, 3) and triangles (T, 3)."""
    vertices = [[0.0, 0.0, 0.0]]
    for i in range(1, rings + 1):
        for k in range(sectors):
            a = 2 * np.pi * k / sectors
            vertices.append([radius * i / rings * np.cos(a), radius * i / rings * np.sin(a), 0.0])
    ring = lambda i, k: 1 + (i - 1) * sectors + k % sectors  # noqa: E731
    triangles = [[0, ring(1, k), ring(1, k + 1)] for k in range(sectors)]
    for i in range(1, rings):
        for k in range(sectors):
            triangles.append([ring(i, k), ring(i + 1, k), ring(i, k + 1)])
            triangles.append([ring(i, k + 1), ring(i + 1, k), ring(i + 1, k + 1)])
    return np.array(vertices), np.array(triangles, dtype=np.int64)


def add_meshes(path, frame, meshes):
    """A meshes group following the documented layout: meshes = [(name, kind, vertices, cells,
    von_mises or None)]."""
    with h5py.File(path, "a") as f:
        g = f["frames"][f"frame_{frame:06d}"].create_group("meshes")
        g.attrs["layout_version"] = np.int64(1)
        g.attrs["count"] = np.int64(len(meshes))
        g.attrs.create("names", [m[0] for m in meshes], dtype=h5py.string_dtype())
        for k, (name, kind, vertices, cells, stress) in enumerate(meshes):
            m = g.create_group(f"mesh_{k:03d}")
            m.attrs.create("name", name, dtype=h5py.string_dtype())
            m.attrs.create("kind", kind, dtype=h5py.string_dtype())
            m.attrs["mesh_id"] = np.int64(k)
            m.attrs["body"] = np.int64(3 + k)
            m.attrs["has_von_mises"] = np.int64(stress is not None)
            m["vertices"] = vertices
            m["triangles" if kind == "triangles" else "segments"] = cells
            m["mesh_id"] = np.full(len(cells), k, dtype=np.int32)
            m["body"] = np.full(len(cells), 3 + k, dtype=np.int32)
            if stress is not None:
                m["von_mises"] = stress


def stressed_run(path, frames=5):
    """A run whose frames hold a flexible dish (stress growing then falling, peak at frame 2
    near the centre), a rigid dish and two beams."""
    write_synthetic_run(path, frames=frames)
    vertices, triangles = dish()
    centres = vertices[triangles].mean(axis=1)
    r = np.linalg.norm(centres[:, :2], axis=1)
    for f in range(frames):
        amplitude = 1e8 * (1.0 - abs(f - 2) / 3.0)
        stress = amplitude * np.exp(-(r / 0.1) ** 2)
        moved = vertices + [0.0, 0.0, -0.01 * f]
        beams = (np.array([[0, 0, 1.0], [0, 0, 2.0], [1, 0, 2.0]]), np.array([[0, 1], [1, 2]]),
                 np.array([5e6, 6e6]))
        add_meshes(path, f, [("leg_0_footpad", "triangles", moved, triangles, stress),
                             ("leg_1_footpad", "triangles", moved + [1.0, 0, 0], triangles, None),
                             ("upper_leg_0_beams", "lines", *beams)])
    return vertices, triangles


def test_frames_without_meshes_have_an_empty_list(synthetic_run):
    with Run(synthetic_run) as run:
        assert run.frame(0).meshes == []
        assert run.meshes(0) == []


def test_meshes_come_back_with_their_stress_or_none(tmp_path):
    path = tmp_path / "landing.h5"
    vertices, triangles = stressed_run(path)
    with Run(path) as run:
        frame = run.frame(3)
        assert [m.name for m in frame.meshes] == ["leg_0_footpad", "leg_1_footpad",
                                                  "upper_leg_0_beams"]
        flexible, rigid, beams = frame.meshes
        np.testing.assert_array_equal(flexible.vertices, vertices + [0, 0, -0.03])
        np.testing.assert_array_equal(flexible.triangles, triangles)
        assert flexible.von_mises.shape == (len(triangles),)
        assert rigid.von_mises is None  # a rigid body: no stress, not zeros
        assert (rigid.mesh_id, rigid.body) == (1, 4)
        assert beams.kind == "lines" and beams.cells.shape == (2, 2)
        np.testing.assert_array_equal(beams.von_mises, [5e6, 6e6])
        assert beams.cell_points().shape == (2, 2, 3)
        with pytest.raises(RunFileError, match="lines, not triangles"):
            beams.triangles
        assert frame.mesh("leg_1_footpad") is rigid
        with pytest.raises(RunFileError, match="no mesh 'cabin'"):
            frame.mesh("cabin")
        assert [m.name for m in run.meshes(-1)] == [m.name for m in frame.meshes]


def test_a_meshes_group_of_another_layout_or_size_is_a_clear_error(tmp_path):
    path = tmp_path / "bad.h5"
    stressed_run(path, frames=2)
    with h5py.File(path, "a") as f:
        f["frames/frame_000000/meshes"].attrs["layout_version"] = np.int64(7)
        g = f["frames/frame_000001/meshes/mesh_000"]
        del g["von_mises"]
        g["von_mises"] = np.zeros(3)
    with Run(path) as run:
        with pytest.raises(RunFileError, match="meshes layout version 7"):
            run.frame(0)
        with pytest.raises(RunFileError, match="3 von Mises values for 60 cells"):
            run.frame(1)


def test_the_nephogram_is_drawn_for_the_stressed_footpad(tmp_path, capsys):
    path = tmp_path / "landing.h5"
    stressed_run(path)
    out = tmp_path / "plots"
    assert main([str(path), "-o", str(out)]) == 0
    png = out / "landing_von_mises.png"
    data = png.read_bytes()
    assert data.startswith(PNG_SIGNATURE) and len(data) > 10_000
    assert str(png) in capsys.readouterr().out
    with pytest.raises(RunFileError, match="no frame has von Mises stress on mesh 'leg_1_footpad'"):
        plot_mesh_stress(path, tmp_path / "x.png", [], mesh_name="leg_1_footpad")


def test_no_nephogram_without_stress(tmp_path):
    path = tmp_path / "rigid.h5"
    write_synthetic_run(path, frames=2)
    vertices, triangles = dish()
    for f in range(2):
        add_meshes(path, f, [("leg_0_footpad", "triangles", vertices, triangles, None)])
    written = []
    assert plot_mesh_stress(path, tmp_path / "x.png", written) is False
    assert written == [] and not (tmp_path / "x.png").exists()


def lander_scene():
    """The small landing scene of the C++ landing tests (verification/io/lander_scene_text.hpp)."""
    header = (REPO / "verification" / "io" / "lander_scene_text.hpp").read_text()
    return re.search(r'R"\((.*?)\)"', header, re.S).group(1)


@pytest.fixture(scope="module")
def landing_run(tmp_path_factory):
    from conftest import find_touchdown
    exe = find_touchdown()
    if exe is None:
        pytest.skip("the touchdown program is not built (build/ci, build/release or build/io)")
    folder = tmp_path_factory.mktemp("landing")
    (folder / "landing.yaml").write_text(lander_scene())
    result = subprocess.run([str(exe), "run", "landing.yaml", "--out", "out", "--threads", "1"],
                            cwd=folder, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "wall time by phase" in result.stdout
    return folder / "out"


@pytest.fixture(scope="module")
def flexible_landing_run(tmp_path_factory):
    """The same scene with the lander at the flexible level, 20 ms, a frame every 2 ms."""
    from conftest import find_touchdown
    exe = find_touchdown()
    if exe is None:
        pytest.skip("the touchdown program is not built (build/ci, build/release or build/io)")
    folder = tmp_path_factory.mktemp("flexible")
    scene = (lander_scene().replace("fidelity: rigid_with_buffers", "fidelity: flexible")
             .replace("end: 0.01", "end: 0.02").replace("frame_interval: 0.005", "frame_interval: 0.002"))
    (folder / "landing.yaml").write_text(scene)
    result = subprocess.run([str(exe), "run", "landing.yaml", "--out", "out", "--threads", "1"],
                            cwd=folder, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout + result.stderr
    return folder / "out"


def test_a_flexible_landing_writes_stress_and_its_nephogram(flexible_landing_run, tmp_path):
    with Run(flexible_landing_run / "landing.h5") as run:
        assert run.frame_count == 11
        first, last = run.meshes(0), run.meshes(-1)
    names = [m.name for m in last]
    assert names[:4] == [f"leg_{k}_footpad" for k in range(4)]
    assert "cabin_skin_shells" in names
    for m in last:
        assert m.von_mises is not None and m.von_mises.shape == (m.cell_count,)
        assert np.all(np.isfinite(m.von_mises)) and np.all(m.von_mises >= 0)
    # Undeformed at t = 0 (zero stress, written as zeros because the structure is there); the
    # pads loaded by their spheres at the end.
    assert all(float(np.max(m.von_mises)) == 0.0 for m in first)
    assert all(float(np.max(m.von_mises)) > 1e6 for m in last[:4])
    root = ET.parse(flexible_landing_run / "landing.xdmf").getroot()
    pad = next(c for c in root.findall("./Domain/Grid") if c.get("Name") == "mesh_leg_0_footpad")
    with h5py.File(flexible_landing_run / "landing.h5", "r") as f:
        for grid in pad.findall("Grid"):
            stress = next(a for a in grid.findall("Attribute") if a.get("Name") == "von_mises")
            item = stress.find("DataItem")
            dataset = item.text.strip().split(":")[1]
            assert f[dataset].shape == (int(item.get("Dimensions")),)
            assert stress.get("Center") == "Cell"
    out = tmp_path / "plots"
    assert main([str(flexible_landing_run / "landing_landing.h5"), "-o", str(out)]) == 0
    assert (out / "landing_von_mises.png").read_bytes().startswith(PNG_SIGNATURE)


def test_a_landing_writes_the_footpads_in_every_frame(landing_run):
    with Run(landing_run / "landing.h5") as run:
        frames = [run.frame(i) for i in range(run.frame_count)]
    assert len(frames) == 3  # t = 0, 5 and 10 ms
    for frame in frames:
        assert [m.name for m in frame.meshes] == [f"leg_{k}_footpad" for k in range(4)]
        for m in frame.meshes:
            assert m.von_mises is None  # rigid_with_buffers: no stress
            assert m.cells.min() >= 0 and m.cells.max() < len(m.vertices)
    # Rigid pads keep their shape: every edge length is that of the first frame (round-off).
    for k in range(4):
        a, b = frames[0].meshes[k], frames[-1].meshes[k]
        edges = lambda m: np.linalg.norm(m.vertices[m.cells[:, 0]] - m.vertices[m.cells[:, 1]], axis=1)  # noqa: E731
        np.testing.assert_allclose(edges(b), edges(a), rtol=0, atol=1e-14)
        assert b.vertices[:, 2].min() < a.vertices[:, 2].min()  # and they have moved down


def test_a_landing_writes_its_timing(landing_run):
    from touchdown.landing import Landing
    timing = Landing(landing_run / "landing_landing.h5").timing
    assert {"soil_seconds", "exchange_seconds", "structures_seconds", "multibody_seconds",
            "output_seconds", "steps"} <= set(timing)
    total = float(timing["total_seconds"])
    parts = sum(float(v) for k, v in timing.items()
                if k.endswith("_seconds") and k != "total_seconds")
    assert total > 0 and parts == pytest.approx(total, rel=1e-12)


def test_a_landing_writes_the_legs_buffer_and_cabin_forces(landing_run):
    # rigid_with_buffers: the primary struts' axial forces and the legs' forces on the cabin are
    # in the file, finite, the vector's magnitude and up component (z here) consistent to
    # round-off, and the summary's peaks (over every multibody step) at least the rows' maxima.
    from touchdown.landing import Landing
    landing = Landing(landing_run / "landing_landing.h5")
    assert landing.has_leg_readings
    buffer, cabin, up = landing.buffer_forces(), landing.cabin_forces(), landing.cabin_forces_up()
    vectors = landing.cabin_force_vectors()
    assert np.all(np.isfinite(buffer)) and np.all(np.isfinite(vectors))
    np.testing.assert_allclose(np.linalg.norm(vectors, axis=-1), cabin, rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(up, vectors[..., 2])
    peaks = landing.peak_leg_readings()
    assert np.all(peaks["buffer"] >= buffer.max(axis=1))
    assert np.all(peaks["cabin"] >= cabin.max(axis=1))
    assert np.all(up.max(axis=1) > 0.0)  # every pad meets its sphere: the legs push the cabin up


def test_xdmf_mesh_grids_point_at_datasets_of_the_right_shape(landing_run):
    root = ET.parse(landing_run / "landing.xdmf").getroot()
    collections = {c.get("Name"): c for c in root.findall("./Domain/Grid")}
    assert set(collections) == {"particles"} | {f"mesh_leg_{k}_footpad" for k in range(4)}
    with h5py.File(landing_run / "landing.h5", "r") as f:
        for k in range(4):
            grids = collections[f"mesh_leg_{k}_footpad"].findall("Grid")
            assert len(grids) == 3
            for index, grid in enumerate(grids):
                group = f[f"frames/frame_{index:06d}"]
                assert float(grid.find("Time").get("Value")) == group.attrs["time"]
                mesh = group[f"meshes/mesh_{k:03d}"]
                topology = grid.find("Topology")
                assert topology.get("TopologyType") == "Triangle"
                assert int(topology.get("NumberOfElements")) == mesh["triangles"].shape[0]
                names = [a.get("Name") for a in grid.findall("Attribute")]
                assert names == ["mesh_id", "body"]  # no von_mises on a rigid pad
                for item in grid.iter("DataItem"):
                    file_name, dataset = item.text.strip().split(":")
                    assert file_name == "landing.h5"
                    dims = tuple(int(d) for d in item.get("Dimensions").split())
                    assert f[dataset].shape == dims or f[dataset].shape == dims[:1], dataset


PARAVIEW_SCRIPT = """
import sys
from paraview.simple import OpenDataFile, servermanager
reader = OpenDataFile(sys.argv[1])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
reader.UpdatePipeline(times[-1])
data = servermanager.Fetch(reader)
blocks = []
def walk(d):
    if d.IsA("vtkDataObjectTree"):
        count = d.GetNumberOfBlocks() if hasattr(d, "GetNumberOfBlocks") else d.GetNumberOfPieces()
        for b in range(count):
            child = d.GetBlock(b) if hasattr(d, "GetBlock") else d.GetPiece(b)
            if child is not None:
                walk(child)
    else:
        blocks.append(d)
walk(data)
for d in blocks:
    cells = d.GetCellData()
    names = [cells.GetArrayName(i) for i in range(cells.GetNumberOfArrays())]
    kind = d.GetCellType(0) if d.GetNumberOfCells() else -1
    print(len(times), d.GetNumberOfPoints(), d.GetNumberOfCells(), kind, ",".join(sorted(names)) or "-")
"""


def test_paraview_shows_the_footpads_beside_the_particles(landing_run, tmp_path, pvpython):
    script = tmp_path / "open_landing.py"
    script.write_text(PARAVIEW_SCRIPT)
    result = subprocess.run([pvpython, str(script), str((landing_run / "landing.xdmf").resolve())],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    lines = [line.split() for line in result.stdout.strip().splitlines()[-5:]]
    particles, pads = lines[0], lines[1:]
    assert particles[:4] == ["3", "169", "169", "2"]  # VTK_POLY_VERTEX
    with Run(landing_run / "landing.h5") as run:
        meshes = run.meshes(-1)
    for pad, mesh in zip(pads, meshes):
        assert pad[:4] == ["3", str(len(mesh.vertices)), str(mesh.cell_count), "5"]  # VTK_TRIANGLE
        assert pad[4].split(",") == ["body", "mesh_id"]


def test_paraview_colours_the_flexible_pads_by_von_mises(flexible_landing_run, tmp_path, pvpython):
    script = tmp_path / "open_landing.py"
    script.write_text(PARAVIEW_SCRIPT)
    result = subprocess.run([pvpython, str(script),
                             str((flexible_landing_run / "landing.xdmf").resolve())],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    with Run(flexible_landing_run / "landing.h5") as run:
        meshes = run.meshes(-1)
    lines = [line.split() for line in result.stdout.strip().splitlines()[-len(meshes):]]
    for block, mesh in zip(lines, meshes):
        # VTK_TRIANGLE (5) for the shells, VTK_POLY_LINE (4, the XDMF Polyline) for the beams
        cell_type = "5" if mesh.kind == "triangles" else "4"
        assert block[:4] == ["11", str(len(mesh.vertices)), str(mesh.cell_count), cell_type]
        assert block[4].split(",") == ["body", "mesh_id", "von_mises"]
