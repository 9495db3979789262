"""Clumps in run frames (docs/scene-format.md, "Clumps in frames"): read back by touchdown.Run."""

from __future__ import annotations

import subprocess

import h5py
import numpy as np
import pytest

from touchdown import Run, RunFileError


def test_frames_without_clumps_have_none(synthetic_run):
    with Run(synthetic_run) as run:
        assert run.frame(-1).clumps is None


CLUMP_SCENE = """schema_version: 1
materials:
  grain: {youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2500, restitution: 0.5, friction: 0.5}
planes:
  - {name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain}
particles:
  - list:
      - {position: [0.05, 0.0, 0.01], radius: 0.004, material: grain}
clumps:
  templates:
    dimer:
      members:
        - {offset: [-0.5, 0, 0], radius: 1.0}
        - {offset: [0.5, 0, 0], radius: 1.0}
    trimer:
      members:
        - {offset: [-0.6, 0, 0], radius: 1.0}
        - {offset: [0.5, 0.1, 0], radius: 0.8}
        - {offset: [0.1, 0.7, 0.2], radius: 0.6}
  bodies:
    - {template: trimer, material: grain, scale: 0.004, position: [0, 0, 0.012],
       orientation: [0.9, 0.2, 0.3, 0.1], angular_velocity: [20, -35, 50]}
    - {template: dimer, material: grain, scale: 0.003, position: [0.02, 0, 0.01],
       velocity: [-0.2, 0, 0]}
gravity: [0, 0, -9.81]
time: {end: 0.02, step_fraction_of_rayleigh: 0.2}
output: {frame_interval: 0.01}
"""


@pytest.fixture
def clump_run(tmp_path, touchdown_executable):
    (tmp_path / "clumps.yaml").write_text(CLUMP_SCENE)
    result = subprocess.run([str(touchdown_executable), "run", "clumps.yaml", "--out", "out"],
                            cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    return tmp_path / "out" / "clumps.h5"


def test_a_clump_run_records_its_clumps_in_every_frame(clump_run):
    with Run(clump_run) as run:
        frames = [run.frame(i) for i in range(run.frame_count)]
    assert len(frames) == 3
    for frame in frames:
        c = frame.clumps
        assert c.count == 2
        assert c.template_names == ["dimer", "trimer"]
        assert c.integration_columns == 400
        np.testing.assert_array_equal(c.member_clump, [-1, 0, 0, 0, 1, 1])
        np.testing.assert_array_equal(c.members(1), [4, 5])
        # Members are where the pose puts them: the member radii are scale * template radii.
        offsets, radii = c.template_members[int(c.template[0])]
        np.testing.assert_array_equal(frame.radius[c.members(0)], 0.004 * radii)
        assert c.centre_of_mass is not None and c.angular_momentum.shape == (2, 3)
        np.testing.assert_allclose(np.linalg.norm(c.body_orientation, axis=1), 1.0, rtol=1e-14)
    # The trimer spins: its angular momentum is not zero in the first frame.
    assert np.linalg.norm(frames[0].clumps.angular_momentum[0]) > 0.0


def test_a_clumps_group_with_missing_rows_is_a_clear_error(clump_run, tmp_path):
    broken = tmp_path / "broken.h5"
    broken.write_bytes(clump_run.read_bytes())
    with h5py.File(broken, "r+") as f:
        g = f["frames/frame_000000/clumps"]
        del g["member_clump"]
        g["member_clump"] = np.zeros(2, dtype=np.int32)
    with Run(broken) as run, pytest.raises(RunFileError, match="clumps/member_clump has shape"):
        run.frame(0)


PARAVIEW_SCRIPT = """
import sys
from paraview.simple import OpenDataFile, servermanager
reader = OpenDataFile(sys.argv[1])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
reader.UpdatePipeline(times[-1])
data = servermanager.Fetch(reader)
while data.IsA("vtkDataObjectTree"):
    data = data.GetBlock(0) if hasattr(data, "GetBlock") else data.GetPiece(0)
clump = data.GetPointData().GetArray("clump")
print(len(times), data.GetNumberOfPoints(),
      ",".join(str(int(clump.GetValue(i))) for i in range(clump.GetNumberOfTuples())))
"""


def test_paraview_colours_members_by_clump(clump_run, tmp_path, pvpython):
    script = tmp_path / "open_clumps.py"
    script.write_text(PARAVIEW_SCRIPT)
    xdmf = clump_run.with_suffix(".xdmf")
    result = subprocess.run([pvpython, str(script), str(xdmf.resolve())],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    times, points, clumps = result.stdout.strip().splitlines()[-1].split()
    assert (times, points) == ("3", "6")
    assert clumps == "-1,0,0,0,1,1"
