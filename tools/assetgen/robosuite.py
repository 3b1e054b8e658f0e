"""The RoboSuite-style task objects (tools/make_assets.py collects them by `robosuite_objects()`).

Made here from primitives with the sizes of robosuite v1.4.1 (docs/assets.md);
nothing is copied from the original's files.
"""

from assetgen.geometry import num
from assetgen.objects import make_table
from assetgen.urdf import Link, Robot, box

CUBE_RED = (0.90, 0.10, 0.10, 1.0)  # red lift cube


def make_cube():
    half = 0.021
    density = 500.0
    mass = (2 * half) ** 3 * density
    robot = Robot("cube", """\
RoboSuite-style lift cube: floating, edge 0.042 m (half size 0.021), density 500 kg/m^3
(mass %s kg), red.
Frame: at the cube's centre, axes along its edges.""" % num(mass))
    red = robot.material("cube_red", CUBE_RED)
    robot.link(Link("cube", mass, [box((2 * half,) * 3, mat=red)], [box((2 * half,) * 3)]))
    return robot



def robosuite_objects():
    """{relative path under assets/: Robot} of every RoboSuite-style task object made here."""
    return {
        "objects/table_robosuite.urdf": make_table("table_robosuite", (0.8, 0.8), 0.05, -0.8, 0.05, """\
RoboSuite-style table (static).
Frame: origin at the centre of the top surface, z up. Top 0.8 (x) x 0.8 (y) x 0.05; four legs
  0.05 x 0.05 down to z -0.8 (the floor)."""),
        "objects/cube.urdf": make_cube(),
    }
