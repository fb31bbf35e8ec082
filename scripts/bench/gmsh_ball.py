#!/usr/bin/env python3
"""Mesh the unit ball with gmsh at target sizes a, for the side-by-side mesher comparison.

usage: gmsh_ball.py OUT_DIR A [A ...] [--meshio-check FILE.vtu]

For each a: an OpenCASCADE sphere of radius 1, MeshSizeMin = MeshSizeMax = a, gmsh's default
3-D Delaunay algorithm with its default optimisation (Mesh.Optimize = 1), first order. Writes
OUT_DIR/gmsh_ball_a<a>.msh (MSH 4.1 ASCII, read back by elastocap_mesh::TetMesh::read_msh, so
both meshes get the same quality measures) and prints JSON: [{a, seconds, nodes, tets, path}].
Time is gmsh.model.mesh.generate(3) only (wall clock, one run). Installed by `cargo xtask bench
mesh --python` into target/bench-venv with `pip install gmsh meshio`.

With --meshio-check FILE.vtu, also reads a VTU written by elastocap_mesh::TetMesh::write_vtu with
meshio and reports what it found, so the bench can check that meshio reads our files: the output
is then {"gmsh": [...], "meshio": {points, tetra, cell_data, point_data}}.
"""
import json
import os
import sys
import time

import gmsh


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    args = sys.argv[2:]
    vtu = None
    if "--meshio-check" in args:
        k = args.index("--meshio-check")
        vtu = args[k + 1]
        args = args[:k] + args[k + 2:]
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    results = []
    gmsh.initialize(["-noenv"])
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    for a in map(float, args):
        gmsh.clear()
        gmsh.model.add("ball")
        gmsh.model.occ.addSphere(0, 0, 0, 1.0)
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMin", a)
        gmsh.option.setNumber("Mesh.MeshSizeMax", a)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
        gmsh.option.setNumber("Mesh.ElementOrder", 1)
        gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
        gmsh.option.setNumber("Mesh.Binary", 0)
        t0 = time.perf_counter()
        gmsh.model.mesh.generate(3)
        seconds = time.perf_counter() - t0
        _, _, node_tags = gmsh.model.mesh.getElements(3)
        tets = sum(len(t) for t in node_tags) // 4
        nodes = len(gmsh.model.mesh.getNodes()[0])
        path = os.path.join(out_dir, f"gmsh_ball_a{a:g}.msh")
        gmsh.write(path)
        results.append({"a": a, "seconds": seconds, "nodes": nodes, "tets": tets, "path": path})
    gmsh.finalize()
    if vtu is None:
        print(json.dumps(results))
        return
    import meshio

    m = meshio.read(vtu)
    tetra = sum(len(c.data) for c in m.cells if c.type == "tetra")
    print(json.dumps({
        "gmsh": results,
        "meshio": {
            "points": len(m.points),
            "tetra": tetra,
            "cell_data": sorted(m.cell_data),
            "point_data": sorted(m.point_data),
        },
    }))


if __name__ == "__main__":
    main()
