"""Post-processing of touchdown runs: read a run's HDF5 file into numpy arrays and plot it.

    from touchdown import Run
    with Run("runs/demo_drop/demo_drop.h5") as run:
        history = run.history            # dict: column name -> numpy array
        last = run.frame(-1)             # Frame with numpy arrays (positions, velocities, ...)
        bonds = last.bonds               # Bonds of a bonded run (pairs, forces, stresses) or None
        meshes = last.meshes             # a landing's lander meshes (vertices, triangles, von Mises)

Command line: ``python -m touchdown.plot RUN.h5 -o DIR`` writes PNGs of the time histories.
The file layout is documented in docs/scene-format.md ("Output files").
"""

from .reader import Bonds, Clumps, Frame, Mesh, Run, RunFileError, read_frame, read_history, read_metadata

__all__ = ["Bonds", "Clumps", "Frame", "Mesh", "Run", "RunFileError", "read_frame", "read_history", "read_metadata"]
__version__ = "0.1.0"
