"""graspkit: grasp planning on triangle meshes, in Python.

Every command of the `graspkit` CLI is a function here that runs the same code and answers with the same numbers
for the same inputs and seed: dicts with the keys of the command's --json output, meshes and poses as numpy arrays
(vertices (n, 3) float64, triangles (m, 3) int64, poses (4, 4) float64). Planning releases the GIL, so threads
plan in parallel. Failures raise graspkit.Error with the library's message.

    import graspkit
    mesh = graspkit.read_mesh("bottle.obj")
    result = graspkit.plan(mesh, hand="barrett", count=5)
    best = result["grasps"][0]["hand_pose"]      # (4, 4) array

`python3 -m graspkit.dask MANIFEST -o DIR ...` runs `graspkit batch`'s per-mesh work on a Dask cluster.
"""
from ._graspkit import (Error, Mesh, append_status, batch_item, decompose, decompose_convex, export, hand, handover,
                        inspect, plan, quality, read_manifest, read_mesh, repair, split, status_file, write_mesh)

__all__ = ["Error", "Mesh", "read_mesh", "write_mesh", "inspect", "repair", "split", "decompose", "decompose_convex",
           "quality", "hand", "plan", "handover", "read_manifest", "batch_item", "append_status", "status_file",
           "export"]
