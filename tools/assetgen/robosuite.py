"""The RoboSuite-style task objects (tools/make_assets.py collects them by `robosuite_objects()`).

Made here from primitives with the sizes, joints and ranges of robosuite v1.4.1 that
docs/robosuite.md lists beside ours; nothing is copied from the original's files. The door's two
files share one frame, robosuite's door object root: the task places both with the same pose.
"""

from assetgen.geometry import HALF_PI, PI, num, vec
from assetgen.objects import make_table
from assetgen.urdf import Geom, Joint, Link, Robot, box, cyl, tiny_link

CUBE_RED = (0.90, 0.10, 0.10, 1.0)     # red lift cube
DOOR_FRAME = (0.55, 0.42, 0.30, 1.0)   # brown posts
DOOR_PANEL = (0.85, 0.78, 0.62, 1.0)   # light wood panel
DOOR_HANDLE = (0.80, 0.80, 0.84, 1.0)  # steel latch and handle
PEG_GREEN = (0.10, 0.70, 0.20, 1.0)    # two-arm peg
HOLE_PLATE = (0.20, 0.35, 0.80, 1.0)   # blue plate with the square hole

PEG_RADIUS = 0.0225  # robosuite draws U(0.015, 0.03) per model load; the middle of that range
PEG_LENGTH = 0.26    # robosuite's CylinderObject half length 0.13
BIN_SOURCE = (0.78, 0.64, 0.45, 1.0)   # light wood source bin
BIN_TARGET = (0.42, 0.28, 0.17, 1.0)   # dark wood target bin
BIN_LEG = (0.70, 0.70, 0.72, 1.0)      # steel legs
CAN_RED = (0.80, 0.08, 0.10, 1.0)      # red can
NUT_BRASS = (0.85, 0.68, 0.18, 1.0)    # square nut
PEG_SQUARE = (0.30, 0.30, 0.34, 1.0)   # dark steel square peg
PEG_ROUND = (0.62, 0.62, 0.66, 1.0)    # light steel round peg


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




def along_y(radius, half, xyz, mat=None):
    return cyl(radius, 2 * half, xyz, (HALF_PI, 0, 0), mat=mat)


def make_door_frame():
    """The door's fixed frame: two posts (robosuite's door_lock.xml frame body)."""
    robot = Robot("door_frame", "")
    mat = robot.material("door_frame", DOOR_FRAME)
    # robosuite: frame body at root (0, 0.22, 0), yaw -90 deg; posts r 0.03, half length 0.3 at
    # frame x 0.045 and 0.555, i.e. root y 0.175 (latch side) and -0.335 (hinge side). The latch
    # side post stands 6 mm further out, at y 0.181: at 0.175 the closed latch's tip would rest
    # 2 mm inside it (MuJoCo's soft contacts allow that; Bullet pushes the door past closed).
    posts = [cyl(0.03, 0.6, (0, 0.181, 0)), cyl(0.03, 0.6, (0, -0.335, 0))]
    robot.link(Link("door_frame", 7.854, [cyl(g.dims[0], g.dims[1], g.xyz, mat=mat) for g in posts], posts))
    robot.comment = """\
RoboSuite-style door frame (static), robosuite's door_lock.xml frame body.
Frame: robosuite's door object root (the door's centre height, z up; the door in the root's y-z
  plane, its handle side towards root -x). Posts: cylinders radius 0.03, 0.6 high, centred at
  y 0.181 (latch side; robosuite 0.175) and y -0.335 (hinge side). 7.854 kg. objects/door_robosuite.urdf shares
  this frame."""
    return robot


def make_door():
    """The door panel on its hinge and the latch with its handle (robosuite's door_lock.xml)."""
    robot = Robot("door_robosuite", "")
    panel_mat = robot.material("door_panel", DOOR_PANEL)
    steel = robot.material("door_handle", DOOR_HANDLE)
    robot.link(tiny_link("door_root"))
    # Door link frame = robosuite's door body frame turned to the hinge: x along the panel away from
    # the hinge is -x, the panel normal towards the handle side is -y (root -x), z up.
    panel = box((0.44, 0.04, 0.58), (-0.255, 0, 0))
    robot.link(Link("door", 2.43455, [box(panel.dims, panel.xyz, mat=panel_mat)], [panel]))
    robot.joint(Joint("door_hinge", "revolute", "door_root", "door", (0, -0.335, 0), (0, 0, -HALF_PI),
                      axis=(0, 0, 1), lower=0.0, upper=0.4, effort=100.0, velocity=3.0, damping=0.1))
    base = along_y(0.025, 0.09375, (0, -0.03125, 0))   # (0, 0.0625, 0) .. (0, -0.125, 0)
    handle = box((0.15, 0.03, 0.04), (0.075, -0.10, 0))
    latch = box((0.05, 0.025, 0.0625), (-0.03125, 0.05, 0))
    tip = cyl(0.025, 0.025, (-0.0625, 0.05, 0))
    parts = [base, handle, latch, tip]
    visuals = [Geom(g.kind, g.dims, g.xyz, g.rpy, steel) for g in parts]
    robot.link(Link("latch", 0.1, visuals, parts))
    robot.joint(Joint("latch_joint", "revolute", "door", "latch", (-0.43, 0, -0.025), (0, 0, 0),
                      axis=(0, 1, 0), lower=-1.57, upper=1.57, effort=10.0, velocity=5.0, damping=0.01,
                      friction=0.1))
    robot.link(tiny_link("handle"))
    robot.joint(Joint("handle_joint", "fixed", "latch", "handle", (0.125, -0.10, 0)))
    robot.comment = """\
RoboSuite-style door with a latch (robosuite's door_lock.xml door and latch bodies).
Frame: robosuite's door object root, shared with objects/door_frame.urdf.
Links: door_root (fixed, no geometry); door (2.43455 kg) on revolute door_hinge at (0, -0.335, 0),
  axis +z, range 0 .. 0.4 rad (0 closed; positive swings the free end towards root -x, the
  handle side), damping 0.1 N m s/rad, no friction. In the door frame (x along the panel away
  from the hinge is -x, y the panel normal with the handle at -y, z up): panel 0.44 x 0.04 x 0.58
  centred at (-0.255, 0, 0). latch (0.1 kg) on revolute latch_joint at (-0.43, 0, -0.025), axis +y,
  range +-1.57, friction 0.1 N m: handle base cylinder radius 0.025 along y from y 0.0625 to
  -0.125; lever 0.15 x 0.03 x 0.04 centred at (0.075, -0.10, 0) (towards the hinge); latch box
  0.05 x 0.025 x 0.0625 at (-0.03125, 0.05, 0) and tip cylinder radius 0.025 at (-0.0625, 0.05, 0)
  behind the panel, which hit the latch-side post unless the handle is turned; handle (fixed,
  no geometry) at (0.125, -0.10, 0), robosuite's handle site."""
    return robot


def make_peg():
    """robosuite's two-arm peg: a cylinder, density 1000, welded into a hand by the task."""
    mass = PEG_LENGTH * PI * PEG_RADIUS ** 2 * 1000.0
    robot = Robot("peg", """\
RoboSuite-style two-arm peg (welded into the peg arm's hand by the task): a cylinder of radius
%s and length %s, density 1000 kg/m^3 (mass %s kg), green.
Frame: at the peg's centre, z along its axis (robosuite's peg body frame).""" % (
        num(PEG_RADIUS), num(PEG_LENGTH), num(mass)))
    green = robot.material("peg_green", PEG_GREEN)
    robot.link(Link("peg", mass, [cyl(PEG_RADIUS, PEG_LENGTH, mat=green)], [cyl(PEG_RADIUS, PEG_LENGTH)]))
    return robot


def make_hole_plate():
    """robosuite's PlateWithHoleObject: four boxes 0.02 thick around a 0.10 x 0.10 square hole in a
    0.34 x 0.34 plate, density 100; welded into the hole arm's hand by the task. At MuJoCo's default
    density 1000 it would weigh 2.1 kg, which the Panda's wrist servos (12 N m) cannot hold level
    0.3 m out; 100 is the density of robosuite's other XML objects (nut, can)."""
    robot = Robot("hole_plate", "")
    mat = robot.material("hole_plate", HOLE_PLATE)
    # robosuite's boxes, half (0.06, 0.17, 0.01) at x 0 and 0.22 and half (0.05, 0.06, 0.01) at
    # (0.11, +-0.11), here about the hole's centre (robosuite local x 0.11).
    parts = [box((0.12, 0.34, 0.02), (-0.11, 0, 0)), box((0.12, 0.34, 0.02), (0.11, 0, 0)),
             box((0.10, 0.12, 0.02), (0, 0.11, 0)), box((0.10, 0.12, 0.02), (0, -0.11, 0))]
    mass = sum(p.volume() for p in parts) * 100.0
    robot.link(Link("hole_plate", mass, [box(p.dims, p.xyz, mat=mat) for p in parts], parts))
    robot.comment = """\
RoboSuite-style plate with a square hole (robosuite's plate-with-hole.xml; welded into the hole
arm's hand by the task): 0.34 x 0.34 x 0.02 with a 0.10 x 0.10 hole in its middle, four boxes,
density 100 kg/m^3 (mass %s kg), blue.
Frame: at the hole's centre, z the plate's normal (the hole's axis), x and y in the plate
  (robosuite's plate frame shifted by -0.11 along its x).""" % num(mass)
    return robot


BIN1 = (0.1, -0.25, 0.8)  # robosuite's bin1_pos (source) and bin2_pos (target), world
BIN2 = (0.1, 0.28, 0.8)


def bin_parts(centre, mat, leg_mat, dividers):
    """One of robosuite's bins (bins_arena.xml) at `centre` (its floor's centre): floor 0.4 x 0.5 x
    0.04, walls 0.02 thick from the floor's centre up 0.1, legs radius 0.01 down to the floor; with
    `dividers`, the walls across the middle along x and along y that make four compartments."""
    x, y, z = centre
    boxes = [((0.4, 0.5, 0.04), (0, 0, 0)),
             ((0.42, 0.02, 0.1), (0, 0.25, 0.05)), ((0.42, 0.02, 0.1), (0, -0.25, 0.05)),
             ((0.02, 0.5, 0.1), (0.2, 0, 0.05)), ((0.02, 0.5, 0.1), (-0.2, 0, 0.05))]
    if dividers:
        boxes += [((0.4, 0.02, 0.1), (0, 0, 0.05)), ((0.02, 0.5, 0.1), (0, 0, 0.05))]
    parts = [(box(d, (x + p[0], y + p[1], z + p[2])), mat) for d, p in boxes]
    legs = [(cyl(0.01, z - 0.02, (x + sx * 0.15, y + sy * 0.2, (z - 0.02) / 2)), leg_mat)
            for sx in (-1, 1) for sy in (-1, 1)]
    return parts + legs


def make_bins():
    """robosuite's BinsArena bins: the source bin and the target bin with its four compartments."""
    robot = Robot("bins_robosuite", "")
    source = robot.material("bin_source", BIN_SOURCE)
    target = robot.material("bin_target", BIN_TARGET)
    leg = robot.material("bin_leg", BIN_LEG)
    parts = bin_parts(BIN1, source, leg, False) + bin_parts(BIN2, target, leg, True)
    visuals = [Geom(g.kind, g.dims, g.xyz, g.rpy, mat) for g, mat in parts]
    collisions = [Geom(g.kind, g.dims, g.xyz, g.rpy) for g, _ in parts]
    robot.link(Link("bins", 20.0, visuals, collisions))
    robot.comment = """\
RoboSuite-style bins (static), robosuite's bins_arena.xml: the pick-place source and target bins.
Frame: the world frame (the arena's origin on the floor, z up).
Each bin: floor box 0.4 (x) x 0.5 (y) x 0.04 centred at the bin's position (top at z + 0.02);
  walls 0.02 thick, 0.1 high from the floor's centre height: 0.42 long at y +-0.25, 0.5 long at
  x +-0.2; four legs radius 0.01 at (+-0.15, +-0.2) from the floor's underside down to z 0.
Source bin (light wood) at (%s); target bin (dark wood) at (%s) with two dividers of the same
  height across its middle (0.4 along x at y 0, 0.5 along y at x 0): four compartments.
20 kg (static).""" % (vec(BIN1), vec(BIN2))
    return robot


def make_can():
    radius, height, density = 0.025, 0.08, 100.0
    mass = PI * radius ** 2 * height * density
    robot = Robot("can", """\
RoboSuite-style can (robosuite's CanObject, its mesh's extent): floating cylinder radius 0.025,
0.08 high, density 100 kg/m^3 (mass %s kg), red.
Frame: at the cylinder's centre, z along its axis.""" % num(mass))
    red = robot.material("can_red", CAN_RED)
    robot.link(Link("can", mass, [cyl(radius, height, mat=red)], [cyl(radius, height)]))
    return robot


PEGS_TABLE_TOP = 0.82   # robosuite's PegsArena table offset (v1.4.1 hard-codes it)
PEG1 = (0.23, 0.1, 0.85)    # robosuite's pegs_arena.xml peg1 (square) and peg2 (round), world
PEG2 = (0.23, -0.1, 0.85)


def make_pegs_table():
    """robosuite's PegsArena: the 0.8 x 0.8 table with its top at z 0.82 and the two fixed pegs."""
    robot = make_table("table_robosuite_pegs", (0.8, 0.8), 0.05, -PEGS_TABLE_TOP, 0.05, "")
    square = robot.material("peg_square", PEG_SQUARE)
    round_ = robot.material("peg_round", PEG_ROUND)
    link = robot.links[0]
    # pegs_arena.xml: peg1 box half (0.016, 0.016, 0.1), peg2 cylinder radius 0.02, half length 0.1,
    # both centred at z 0.85 (from 0.75, inside the table, to 0.95); here in the table top's frame.
    pegs = [(box((0.032, 0.032, 0.2), (PEG1[0], PEG1[1], PEG1[2] - PEGS_TABLE_TOP)), square),
            (cyl(0.02, 0.2, (PEG2[0], PEG2[1], PEG2[2] - PEGS_TABLE_TOP)), round_)]
    link.visuals += [Geom(g.kind, g.dims, g.xyz, g.rpy, mat) for g, mat in pegs]
    link.collisions += [Geom(g.kind, g.dims, g.xyz, g.rpy) for g, _ in pegs]
    robot.comment = """\
RoboSuite-style pegs arena (static), robosuite's pegs_arena.xml on its TableArena.
Frame: origin at the centre of the table's top surface (world (0, 0, %s)), z up. Top 0.8 (x) x
  0.8 (y) x 0.05; four legs 0.05 x 0.05 down to z -%s (the floor).
Pegs (fixed, 0.2 high, centred 0.03 above the top: from 0.07 inside the table to 0.13 above it):
  square peg 0.032 x 0.032 at (%s, %s) (dark steel); round peg radius 0.02 at (%s, %s)
  (light steel).""" % (num(PEGS_TABLE_TOP), num(PEGS_TABLE_TOP), num(PEG1[0]), num(PEG1[1]), num(PEG2[0]),
                        num(PEG2[1]))
    return robot


def make_square_nut():
    """robosuite's square nut (square-nut.xml): four bars around a 0.0455 m square opening and a
    handle along +x, all 0.02 thick, density 100."""
    robot = Robot("square_nut", "")
    mat = robot.material("nut_brass", NUT_BRASS)
    # robosuite's boxes (half sizes): bars half (0.0105, 0.04375) at x +-0.03325, bars half
    # (0.03125, 0.0105) at y +-0.03325, handle half (0.02525, 0.015875) at x 0.054; half z 0.01.
    parts = [box((0.021, 0.0875, 0.02), (0.03325, 0, 0)), box((0.021, 0.0875, 0.02), (-0.03325, 0, 0)),
             box((0.0625, 0.021, 0.02), (0, 0.03325, 0)), box((0.0625, 0.021, 0.02), (0, -0.03325, 0)),
             box((0.0505, 0.03175, 0.02), (0.054, 0, 0))]
    # MuJoCo gives each geom its density's mass, so the handle's overlap with the bar counts twice
    # there too.
    mass = sum(p.volume() for p in parts) * 100.0
    robot.link(Link("square_nut", mass, [box(p.dims, p.xyz, mat=mat) for p in parts], parts))
    robot.comment = """\
RoboSuite-style square nut (robosuite's square-nut.xml): floating, four bars 0.021 wide around a
0.0455 x 0.0455 square opening (outer 0.0875 x 0.0875) and a handle 0.0505 x 0.03175 centred
0.054 out along +x, all 0.02 thick; density 100 kg/m^3 (mass %s kg), brass.
Frame: robosuite's nut body: at the opening's centre, mid-thickness, the handle along +x, z up.""" % num(mass)
    return robot


def robosuite_objects():
    """{relative path under assets/: Robot} of every RoboSuite-style task object made here."""
    return {
        "objects/table_robosuite.urdf": make_table("table_robosuite", (0.8, 0.8), 0.05, -0.8, 0.05, """\
RoboSuite-style table (static).
Frame: origin at the centre of the top surface, z up. Top 0.8 (x) x 0.8 (y) x 0.05; four legs
  0.05 x 0.05 down to z -0.8 (the floor)."""),
        "objects/table_robosuite_door.urdf": make_table("table_robosuite_door", (0.8, 0.3), 0.05, -0.8, 0.05, """\
RoboSuite-style table of the door task (static), robosuite's door.py table_full_size.
Frame: origin at the centre of the top surface, z up. Top 0.8 (x) x 0.3 (y) x 0.05; four legs
  0.05 x 0.05 down to z -0.8 (the floor)."""),
        "objects/cube.urdf": make_cube(),
        "objects/door_frame.urdf": make_door_frame(),
        "objects/door_robosuite.urdf": make_door(),
        "objects/peg.urdf": make_peg(),
        "objects/hole_plate.urdf": make_hole_plate(),
        "objects/bins_robosuite.urdf": make_bins(),
        "objects/can.urdf": make_can(),
        "objects/table_robosuite_pegs.urdf": make_pegs_table(),
        "objects/square_nut.urdf": make_square_nut(),
    }
