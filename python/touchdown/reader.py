"""Reader of touchdown run files (format "touchdown-run", version 1)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Union

import h5py
import numpy as np

FORMAT = "touchdown-run"
FORMAT_VERSION = 1

PathLike = Union[str, Path]


class RunFileError(Exception):
    """A file that is not a readable touchdown run file, or a frame that is not in it."""


def _text(value) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)


@dataclass
class Bonds:
    """The intact parallel bonds of one frame, ascending (i, j); arrays are indexed by bond,
    vectors are (M, 3), SI units. `broken_count` counts the bonds broken by the frame's time."""

    pairs: np.ndarray  # (M, 2) int64 particle indices i < j
    normal: np.ndarray  # unit normal i -> j (frame of the stored vectors)
    normal_force: np.ndarray  # N, > 0 in tension
    shear_force: np.ndarray  # on particle i, N
    twisting_moment: np.ndarray  # N m
    bending_moment: np.ndarray  # N m
    force_magnitude: np.ndarray  # |F_n n + F_s|, N
    moment_magnitude: np.ndarray  # |M_t n + M_b|, N m
    tensile_stress: np.ndarray  # sigma_max of paper Eq. 4, Pa
    shear_stress: np.ndarray  # tau_max of paper Eq. 5, Pa
    broken_count: int

    @property
    def intact_count(self) -> int:
        return int(self.pairs.shape[0])

    def segments(self, position: np.ndarray) -> np.ndarray:
        """(M, 2, 3) end points of each bond: the two particle centres of `position`."""
        return position[self.pairs]


@dataclass
class Mesh:
    """A surface mesh (or a structure's beams as lines) stored with a frame: a landing's lander at
    the frame's instant (docs/scene-format.md, "Meshes in frames"). `cells` are the triangles
    (T, 3) or segments (S, 2) as vertex indices; `von_mises` (Pa, one per cell) is None for a mesh
    that carries no stress (a rigid body)."""

    name: str
    kind: str  # "triangles" or "lines"
    mesh_id: int
    body: int
    vertices: np.ndarray  # (V, 3) world positions, m
    cells: np.ndarray  # (T, 3) or (S, 2) int64
    von_mises: Optional[np.ndarray] = None  # (T,) or (S,) Pa

    @property
    def triangles(self) -> np.ndarray:
        if self.kind != "triangles":
            raise RunFileError(f"mesh {self.name} is made of lines, not triangles")
        return self.cells

    @property
    def cell_count(self) -> int:
        return int(self.cells.shape[0])

    def cell_points(self) -> np.ndarray:
        """(cells, 3 or 2, 3) corner points of every cell."""
        return self.vertices[self.cells]


@dataclass
class Clumps:
    """The rigid clumps of one frame (docs/scene-format.md, "Clumps in frames"). Per template:
    `template_names` and its members (`template_members[t]`: offsets (K, 3) and radii (K,), in the
    template frame before `scale`); per clump (C): its record (template, first particle, scale,
    the template origin's position, orientation (C, 4) as w x y z, velocity, angular velocity)
    and, when the file has them, the integrator's exact state (centre of mass, body orientation,
    centre velocity, angular momentum; None otherwise); per particle `member_clump` (-1 free)."""

    integration_columns: int
    template_names: List[str]
    template_members: List[tuple]  # [(offsets (K, 3), radii (K,))] per template
    template: np.ndarray
    first_particle: np.ndarray
    scale: np.ndarray
    position: np.ndarray
    orientation: np.ndarray
    velocity: np.ndarray
    angular_velocity: np.ndarray
    member_clump: np.ndarray
    centre_of_mass: Optional[np.ndarray] = None
    body_orientation: Optional[np.ndarray] = None
    centre_velocity: Optional[np.ndarray] = None
    angular_momentum: Optional[np.ndarray] = None

    @property
    def count(self) -> int:
        return int(self.template.shape[0])

    def members(self, clump: int) -> np.ndarray:
        """Particle indices of clump `clump`'s members."""
        k = len(self.template_members[int(self.template[clump])][1])
        return np.arange(int(self.first_particle[clump]), int(self.first_particle[clump]) + k)


@dataclass
class Frame:
    """One particle frame. Arrays are indexed by particle; vectors are (N, 3), SI units."""

    index: int
    time: float
    step: int
    id: np.ndarray
    material: np.ndarray
    radius: np.ndarray
    position: np.ndarray
    velocity: Optional[np.ndarray] = None
    angular_velocity: Optional[np.ndarray] = None
    force: Optional[np.ndarray] = None
    torque: Optional[np.ndarray] = None
    bonds: Optional[Bonds] = None  # None for a run without bonds
    meshes: List[Mesh] = field(default_factory=list)  # empty for a frame without meshes
    clumps: Optional[Clumps] = None  # None for a frame without clumps (and every older file)

    def mesh(self, name: str) -> Mesh:
        for m in self.meshes:
            if m.name == name:
                return m
        raise RunFileError(f"frame {self.index} has no mesh {name!r} "
                           f"(it has {[m.name for m in self.meshes]})")

    @property
    def particle_count(self) -> int:
        return int(self.radius.shape[0])


@dataclass
class Metadata:
    status: str
    status_message: str
    touchdown_version: str
    git_revision: str
    backend: str
    precision: str
    threads: int
    scene_file: str
    scene_text: str
    time_step: float
    end_time: float
    material_names: List[str] = field(default_factory=list)
    plane_names: List[str] = field(default_factory=list)


class Run:
    """An open run file. Use as a context manager, or call close()."""

    def __init__(self, path: PathLike):
        self.path = Path(path)
        if not self.path.exists():
            raise RunFileError(f"{self.path}: no such file")
        try:
            self._file = h5py.File(self.path, "r")
        except OSError as error:
            raise RunFileError(f"{self.path}: not a readable HDF5 file ({error})") from error
        if _text(self._file.attrs.get("format", "")) != FORMAT:
            self._file.close()
            raise RunFileError(f"{self.path}: not a touchdown run file")
        version = int(self._file.attrs.get("format_version", -1))
        if version != FORMAT_VERSION:
            self._file.close()
            raise RunFileError(
                f"{self.path}: run-file format version {version}; this reader reads {FORMAT_VERSION}"
            )

    def __enter__(self) -> "Run":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        self._file.close()

    @property
    def metadata(self) -> Metadata:
        m = self._file["metadata"]
        a = m.attrs
        return Metadata(
            status=_text(a["status"]),
            status_message=_text(a["status_message"]),
            touchdown_version=_text(a["touchdown_version"]),
            git_revision=_text(a["git_revision"]),
            backend=_text(a["backend"]),
            precision=_text(a["precision"]),
            threads=int(a["threads"]),
            scene_file=_text(a["scene_file"]),
            scene_text=_text(m["scene_text"][()]),
            time_step=float(a["time_step"]),
            end_time=float(a["end_time"]),
            material_names=[_text(s) for s in m["material_names"][()]],
            plane_names=[_text(s) for s in m["plane_names"][()]],
        )

    @property
    def frame_count(self) -> int:
        """Frames completely written (a killed run keeps every frame written before it died)."""
        return int(self._file["frames"].attrs["count"])

    def frame_times(self) -> np.ndarray:
        frames = self._file["frames"]
        return np.array(
            [float(frames[f"frame_{i:06d}"].attrs["time"]) for i in range(self.frame_count)]
        )

    def frame(self, index: int = -1) -> Frame:
        """Frame `index`; negative counts from the end (-1 is the last)."""
        count = self.frame_count
        wanted = index + count if index < 0 else index
        if not 0 <= wanted < count:
            raise RunFileError(f"{self.path} has {count} frames; there is no frame {index}")
        g = self._file["frames"][f"frame_{wanted:06d}"]

        def optional(name: str) -> Optional[np.ndarray]:
            return g[name][()] if name in g else None

        return Frame(
            index=wanted,
            time=float(g.attrs["time"]),
            step=int(g.attrs["step"]),
            id=g["id"][()],
            material=g["material"][()],
            radius=g["radius"][()],
            position=g["position"][()],
            velocity=optional("velocity"),
            angular_velocity=optional("angular_velocity"),
            force=optional("force"),
            torque=optional("torque"),
            bonds=_read_bonds(g["bonds"], self.path, wanted) if "bonds" in g else None,
            meshes=_read_meshes(g["meshes"], self.path, wanted) if "meshes" in g else [],
            clumps=_read_clumps(g["clumps"], self.path, wanted, int(g["radius"].shape[0]))
            if "clumps" in g else None,
        )

    def meshes(self, index: int = -1) -> List[Mesh]:
        """The meshes of frame `index` only (without reading its particles); [] without any."""
        count = self.frame_count
        wanted = index + count if index < 0 else index
        if not 0 <= wanted < count:
            raise RunFileError(f"{self.path} has {count} frames; there is no frame {index}")
        g = self._file["frames"][f"frame_{wanted:06d}"]
        return _read_meshes(g["meshes"], self.path, wanted) if "meshes" in g else []

    @property
    def history_columns(self) -> List[str]:
        return [_text(c) for c in self._file["time_history"].attrs["columns"]]

    @property
    def history(self) -> Dict[str, np.ndarray]:
        """Time history: column name -> values (one per row), in file column order."""
        g = self._file["time_history"]
        return {name: g[name][()] for name in self.history_columns}

    @property
    def history_units(self) -> Dict[str, str]:
        g = self._file["time_history"]
        return {name: _text(g[name].attrs.get("unit", "")) for name in self.history_columns}

    def probe_names(self) -> List[str]:
        """Names of the probes: columns NAME_x, NAME_y, NAME_z after the built-in ones."""
        names = []
        for column in self.history_columns:
            if column.endswith("_x"):
                stem = column[:-2]
                if {stem + "_y", stem + "_z"} <= set(self.history_columns):
                    names.append(stem)
        return names


def _read_clumps(g, path: Path, frame: int, particles: int) -> Clumps:
    where = f"{path}: frame {frame}: clumps"
    layout = int(g.attrs["layout_version"])
    if layout != 1:
        raise RunFileError(f"{where}: layout version {layout}; this reader reads 1")
    count = int(g.attrs["count"])
    templates = int(g.attrs["template_count"])

    def rows(name: str, expected: int, width: int = 0) -> np.ndarray:
        if name not in g:
            raise RunFileError(f"{where}/{name} is missing")
        value = g[name][()]
        if value.shape[0] != expected or (width and (value.ndim != 2 or value.shape[1] != width)):
            raise RunFileError(f"{where}/{name} has shape {value.shape}, expected {expected} rows"
                               + (f" of {width}" if width else ""))
        return value

    names = [_text(s) for s in rows("template_names", templates)]
    counts = rows("template_member_count", templates)
    total = int(np.sum(counts))
    offsets = rows("template_member_offset", total, 3)
    radii = rows("template_member_radius", total)
    members, at = [], 0
    for k in counts:
        members.append((offsets[at:at + int(k)], radii[at:at + int(k)]))
        at += int(k)
    states = int(g.attrs["has_body_states"]) != 0
    return Clumps(
        integration_columns=int(g.attrs["integration_columns"]),
        template_names=names,
        template_members=members,
        template=rows("template", count),
        first_particle=rows("first_particle", count),
        scale=rows("scale", count),
        position=rows("position", count, 3),
        orientation=rows("orientation", count, 4),
        velocity=rows("velocity", count, 3),
        angular_velocity=rows("angular_velocity", count, 3),
        member_clump=rows("member_clump", particles),
        centre_of_mass=rows("centre_of_mass", count, 3) if states else None,
        body_orientation=rows("body_orientation", count, 4) if states else None,
        centre_velocity=rows("centre_velocity", count, 3) if states else None,
        angular_momentum=rows("angular_momentum", count, 3) if states else None,
    )


def _read_bonds(g, path: Path, frame: int) -> Bonds:
    intact = int(g.attrs["intact_count"])
    names = ["pairs", "normal", "normal_force", "shear_force", "twisting_moment",
             "bending_moment", "force_magnitude", "moment_magnitude", "tensile_stress",
             "shear_stress"]
    arrays = {name: g[name][()] for name in names}
    for name, value in arrays.items():
        if value.shape[0] != intact:
            raise RunFileError(f"{path}: frame {frame}: bonds/{name} has {value.shape[0]} rows "
                               f"for {intact} intact bonds")
    arrays["pairs"] = arrays["pairs"].reshape(intact, 2).astype(np.int64)
    for name in ("normal", "shear_force", "bending_moment"):
        arrays[name] = arrays[name].reshape(intact, 3)
    return Bonds(broken_count=int(g.attrs["broken_count"]), **arrays)


MESHES_LAYOUT_VERSION = 1


def _read_meshes(g, path: Path, frame: int) -> List[Mesh]:
    version = int(g.attrs.get("layout_version", -1))
    if version != MESHES_LAYOUT_VERSION:
        raise RunFileError(f"{path}: frame {frame}: meshes layout version {version}; this reader "
                           f"reads {MESHES_LAYOUT_VERSION}")
    meshes = []
    for k in range(int(g.attrs["count"])):
        name = f"mesh_{k:03d}"
        if name not in g:
            raise RunFileError(f"{path}: frame {frame}: meshes/{name} is missing")
        m = g[name]
        kind = _text(m.attrs["kind"])
        if kind not in ("triangles", "lines"):
            raise RunFileError(f"{path}: frame {frame}: meshes/{name} has kind {kind!r}")
        width = 3 if kind == "triangles" else 2
        vertices = np.asarray(m["vertices"][()], dtype=float).reshape(-1, 3)
        cells = np.asarray(m["triangles" if kind == "triangles" else "segments"][()],
                           dtype=np.int64).reshape(-1, width)
        if cells.size and (cells.min() < 0 or cells.max() >= vertices.shape[0]):
            raise RunFileError(f"{path}: frame {frame}: meshes/{name} names vertices outside its "
                               f"{vertices.shape[0]}")
        von_mises = None
        if int(m.attrs["has_von_mises"]):
            von_mises = np.asarray(m["von_mises"][()], dtype=float)
            if von_mises.shape != (cells.shape[0],):
                raise RunFileError(f"{path}: frame {frame}: meshes/{name}: {von_mises.shape[0]} "
                                   f"von Mises values for {cells.shape[0]} cells")
        meshes.append(Mesh(name=_text(m.attrs["name"]), kind=kind, mesh_id=int(m.attrs["mesh_id"]),
                           body=int(m.attrs["body"]), vertices=vertices, cells=cells,
                           von_mises=von_mises))
    return meshes


def read_history(path: PathLike) -> Dict[str, np.ndarray]:
    with Run(path) as run:
        return run.history


def read_frame(path: PathLike, index: int = -1) -> Frame:
    with Run(path) as run:
        return run.frame(index)


def read_metadata(path: PathLike) -> Metadata:
    with Run(path) as run:
        return run.metadata
