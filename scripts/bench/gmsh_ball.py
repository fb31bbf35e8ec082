#!/usr/bin/env python3
"""Mesh the unit ball with gmsh at target sizes a, for the side-by-side mesher comparison.

usage: gmsh_ball.py OUT_DIR A [A ...]

For each a: an OpenCASCADE sphere of radius 1, MeshSizeMin = MeshSizeMax = a, gmsh's default
3-D Delaunay algorithm with its default optimisation (Mesh.Optimize = 1), first order. Writes
OUT_DIR/gmsh_ball_a<a>.msh (MSH 4.1 ASCII, read back by elastocap_mesh::TetMesh::read_msh, so
both meshes get the same quality measures) and prints JSON: [{a, seconds, nodes, tets, path}].
Time is gmsh.model.mesh.generate(3) only (wall clock, one run). Installed by `cargo xtask bench
mesh --python` into target/bench-venv with `pip install gmsh`.
"""
import json
import os
import sys
import time

import gmsh


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    results = []
    gmsh.initialize(["-noenv"])
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    for a in map(float, sys.argv[2:]):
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
    print(json.dumps(results))


if __name__ == "__main__":
    main()
