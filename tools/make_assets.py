#!/usr/bin/python3
"""Generates every file under assets/: the robots' and objects' URDFs, the robot description files
and the OBJ meshes they use.

Run from anywhere:   /usr/bin/python3 tools/make_assets.py [--check] [--quiet] [--out DIR]

Standard library only. The output is deterministic (fixed number formatting, fixed order, no
time stamps): running it twice gives identical files, and `--check` exits non-zero when a file
under assets/ differs from what the generator would write (for CI and tests). `--out DIR` writes
(or checks) DIR instead of assets/.

Everything here is authored by the project: primitive boxes, cylinders and spheres, and meshes
built from capsule chains, rounded boxes and surfaces of revolution. The robots' kinematic
parameters are the published facts of the Rethink Sawyer and the Franka Emika Panda and
robosuite's Jaco model of the Kinova 7-DoF arm; see
docs/assets.md for the list and the sources. The pieces live in tools/assetgen/ by what they make:
  geometry.py   linear algebra, poses, number formatting, triangle meshes
  urdf.py       geometry elements, links, joints, the URDF writer
  robots.py     the gripper, the Sawyer and Panda arms and their description files
  jaco.py       the Jaco-like arm with its three-finger hand and its description file
  objects.py    pieces shared by the suites (tables, handle bars)
  metaworld.py, robosuite.py, kitchen.py   each suite's task objects
"""

import os
import sys

from assetgen.geometry import vec
from assetgen.jaco import jaco_assets
from assetgen.kitchen import kitchen_objects
from assetgen.metaworld import metaworld_objects
from assetgen.robosuite import robosuite_objects
from assetgen.robots import robot_assets

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ASSETS = os.path.join(ROOT, "assets")


def build():
    """Returns {relative path: file text} for every file under assets/, plus a summary."""
    files = {}
    summary = {}
    urdfs, mesh_files, descriptions, tcps = robot_assets()
    jaco_urdfs, jaco_meshes, jaco_descriptions, jaco_tcp = jaco_assets()
    urdfs.update(jaco_urdfs)
    mesh_files += jaco_meshes
    descriptions.update(jaco_descriptions)
    tcps.update(jaco_tcp)
    kitchen_urdfs, kitchen_meshes = kitchen_objects()
    mesh_files += kitchen_meshes
    urdfs.update(metaworld_objects())
    urdfs.update(robosuite_objects())
    urdfs.update(kitchen_urdfs)

    for rel, m in mesh_files:
        files["meshes/" + rel] = m.obj_text()
        assert m.signed_volume() > 0, rel
    names = {}
    for rel, m in mesh_files:
        names[id(m)] = "../meshes/" + rel
    for rel, robot in urdfs.items():
        assert rel not in files, rel
        files[rel] = robot.xml(names)
        tris = 0
        for l in robot.links:
            for g in l.visuals:
                if g.kind == "mesh":
                    tris += g.mesh.triangle_count()
        summary[rel] = (robot.total_mass(), sum(1 for j in robot.joints if j.kind != "fixed"), tris)
    files.update(descriptions)
    summary["_tcp"] = tcps
    return files, summary


def main(argv):
    check = "--check" in argv
    out = ASSETS
    if "--out" in argv:
        i = argv.index("--out")
        if i + 1 >= len(argv):
            print("make_assets.py: --out needs a folder", file=sys.stderr)
            return 2
        out = os.path.abspath(argv[i + 1])
    files, summary = build()
    stale = []
    for rel in sorted(files):
        path = os.path.join(out, rel)
        text = files[rel]
        old = None
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                old = f.read()
        if old == text:
            continue
        stale.append(rel)
        if not check:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8", newline="\n") as f:
                f.write(text)
    # files under assets/ that the generator does not make
    extra = []
    for d, _, fs in os.walk(out):
        for fn in fs:
            rel = os.path.relpath(os.path.join(d, fn), out).replace(os.sep, "/")
            if rel not in files and fn != ".gitkeep":
                extra.append(rel)
    if "--quiet" not in argv:
        for rel in sorted(k for k in summary if not k.startswith("_")):
            mass, dof, tris = summary[rel]
            print("%-36s mass %8.4f kg  dof %d  mesh triangles %d" % (rel, mass, dof, tris))
        for name, p in sorted(summary["_tcp"].items()):
            print("%s tcp at zero configuration: (%s), z axis (%s)" % (
                name, vec(p.t, 4), vec(tuple(p.R[i][2] for i in range(3)), 4)))
        if extra:
            print("not generated (left alone):", ", ".join(sorted(extra)))
    if check:
        if stale:
            print("out of date:", ", ".join(stale))
            return 1
        return 0
    print("%d files, %d rewritten" % (len(files), len(stale)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
