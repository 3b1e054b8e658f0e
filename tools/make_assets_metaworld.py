"""The Meta-World-style task objects, for tools/make_assets.py (which calls `metaworld_objects()`).

Every object is made here from primitives (boxes, cylinders, spheres) with the sizes, joints and
ranges of Meta-World v2 that docs/metaworld.md lists beside ours. Nothing is copied from the
original's files. Frames follow docs/assets.md: origin on the object's bottom, z up, the side the
robot works on towards -y.
"""

import make_assets as ma
from make_assets import Geom, Joint, Link, Robot, box, cyl, sphere, num, vec, HALF_PI

BUTTON_BOX = (0.95, 0.62, 0.12, 1.0)     # orange housing
BUTTON_CAP = (0.85, 0.15, 0.55, 1.0)     # magenta cap
WINDOW_FRAME = (0.93, 0.93, 0.90, 1.0)   # off-white frame
WINDOW_SASH = (0.20, 0.62, 0.85, 1.0)    # blue sliding sash
WINDOW_PANE = (0.62, 0.80, 0.86, 1.0)    # pale blue fixed pane
SAFE_GREY = (0.36, 0.38, 0.42, 1.0)      # dark grey safe
DOOR_RED = (0.80, 0.22, 0.18, 1.0)       # red door


def make_button_box():
    """Top-down button box: Meta-World's buttonbox turned so that the button points up."""
    robot = Robot("button_box", "")
    housing_mat = robot.material("button_box", BUTTON_BOX)
    cap_mat = robot.material("button_cap", BUTTON_CAP)
    half_x, half_y, height = 0.12, 0.12, 0.204
    ma.static_box_link(robot, "button_box", [(box((2 * half_x, 2 * half_y, height), (0, 0, height / 2)),
                                              housing_mat)], 11.2)
    cap_r, cap_half, cap_z = 0.043, 0.011, 0.297
    rod_r, rod_bottom = 0.021, height
    rod_len = cap_z - cap_half - rod_bottom
    cap = cyl(cap_r, 2 * cap_half, (0, 0, cap_z))
    rod = cyl(rod_r, rod_len, (0, 0, rod_bottom + rod_len / 2))
    robot.link(Link("button", 0.01, [cyl(cap_r, 2 * cap_half, cap.xyz, mat=cap_mat),
                                     cyl(rod_r, rod_len, rod.xyz, mat=cap_mat)], [cap, rod]))
    robot.joint(Joint("button_joint", "prismatic", "button_box", "button", (0, 0, 0), (0, 0, 0), axis=(0, 0, 1),
                      lower=-0.06, upper=0.0, effort=100.0, velocity=1.0, damping=1.0, friction=0.5))
    robot.comment = """\
Meta-World-style top-down button box (button-press-topdown).
Frame: origin at the bottom centre of the housing, z up. Housing %s x %s x %s (x, y, z), 11.2 kg.
Links: button_box (root, fixed); button on prismatic button_joint, axis +z, range -0.06 .. 0
  (0 = up, -0.06 = pressed to its end), damping 1 N s/m, friction 0.5 N; 0.01 kg. Cap: cylinder
  radius %s, %s high, centred at z %s at q = 0, so its top is at z %s + q; rod radius %s
  from the housing top (z %s) to the cap.""" % (
        num(2 * half_x), num(2 * half_y), num(height), num(cap_r), num(2 * cap_half), num(cap_z),
        num(cap_z + cap_half), num(rod_r), num(height))
    return robot


def make_window():
    """Horizontally sliding window: a frame with a fixed pane on the right and a sash that slides
    along x in front of it."""
    robot = Robot("window", "")
    frame_mat = robot.material("window_frame", WINDOW_FRAME)
    sash_mat = robot.material("window_sash", WINDOW_SASH)
    pane_mat = robot.material("window_pane", WINDOW_PANE)
    yellow = robot.material("handle_yellow", ma.HANDLE_YELLOW)
    centre_z = 0.2          # Meta-World's window body height: the sash and pane centre
    post = 0.02
    frame = [
        (box((0.5, 0.08, 0.01), (0, 0.005, 0.005)), frame_mat),                        # base plate
        (box((post, 0.035, 0.38), (-0.23 + post / 2, 0.008, 0.01 + 0.19)), frame_mat),  # left post
        (box((post, 0.035, 0.38), (0.23 - post / 2, 0.008, 0.01 + 0.19)), frame_mat),   # right post
        (box((0.46, 0.035, post), (0, 0.008, 0.39 - post / 2)), frame_mat),            # top rail
        (box((0.46, 0.035, post), (0, 0.008, 0.01 + post / 2)), frame_mat),            # bottom rail
        (box((0.2, 0.01, 0.3), (0.1, 0.013, centre_z)), pane_mat),                     # fixed pane
    ]
    ma.static_box_link(robot, "window_frame", frame, 3.95)
    sash = box((0.2, 0.01, 0.3), (-0.1, 0, 0))
    robot.link(Link("sash", 0.64, [box(sash.dims, sash.xyz, mat=sash_mat)], [sash]))
    robot.joint(Joint("window_slide", "prismatic", "window_frame", "sash", (0, 0, centre_z), (0, 0, 0),
                      axis=(1, 0, 0), lower=0.0, upper=0.2, effort=100.0, velocity=1.0, damping=2.0, friction=1.0))
    handle_xyz = (-0.014, -0.095, 0)
    ma.handle_bar(robot, "window_handle", 0.09, 0.008, 0.09, "z", yellow, 0.02)
    robot.joint(Joint("window_handle_joint", "fixed", "sash", "window_handle", handle_xyz))
    robot.comment = """\
Meta-World-style horizontally sliding window (window-close).
Frame: origin at the bottom centre of the frame's base plate, z up, the sash in front (-y) of the
  fixed pane. Frame 0.46 (x) wide, 0.38 tall on a 0.5 wide base plate, 3.95 kg; fixed pane 0.2 x
  0.3 at (0.1, 0.013, %s) (x 0 .. 0.2).
Links: window_frame (root, fixed); sash (0.64 kg) on prismatic window_slide at (0, 0, %s), axis
  +x, range 0 .. 0.2 (0 = closed: the sash covers x -0.2 .. 0; 0.2 = open: it lies in front of
  the fixed pane), damping 2 N s/m, friction 1 N; window_handle fixed to the sash: a vertical bar
  (radius 0.008, 0.09 long) at %s in the sash frame on standoffs 0.09 deep.""" % (
        num(centre_z), num(centre_z), vec(handle_xyz))
    return robot


def along_x(radius, half, xyz, mat=None):
    """A cylinder of `radius` and half length `half` along x at `xyz`."""
    return cyl(radius, 2 * half, xyz, (0, HALF_PI, 0), mat=mat)


def along_y(radius, half, xyz, mat=None):
    """A cylinder of `radius` and half length `half` along y at `xyz`."""
    return cyl(radius, 2 * half, xyz, (HALF_PI, 0, 0), mat=mat)


def make_door():
    """A safe with a hinged door and a pull handle (Meta-World's door for door-open)."""
    robot = Robot("door", "")
    safe_mat = robot.material("safe_grey", SAFE_GREY)
    door_mat = robot.material("door_red", DOOR_RED)
    yellow = robot.material("handle_yellow", ma.HANDLE_YELLOW)
    height = 0.30
    ma.static_box_link(robot, "safe", [(box((0.44, 0.2, height), (0, 0.01, height / 2)), safe_mat)], 10.2)
    hinge = (-0.185, -0.1, height / 2)   # door_link of the original, with the safe's centre at z 0.15
    panel = box((0.36, 0.02, 0.246), (0.185, 0, 0))
    post = along_y(0.013, 0.047, (0.325, -0.065, 0))
    bar = along_x(0.019, 0.075, (0.381, -0.12, 0))
    grip = along_x(0.023, 0.054, (0.395, -0.12, 0))
    parts = [panel, post, bar, grip]
    visuals = [box(panel.dims, panel.xyz, mat=door_mat)] + [
        Geom("cylinder", g.dims, g.xyz, g.rpy, yellow) for g in parts[1:]]
    robot.link(Link("door", 2.23, visuals, parts))
    robot.joint(Joint("door_joint", "revolute", "safe", "door", hinge, (0, 0, 0), axis=(0, 0, 1),
                      lower=-2.0, upper=0.0, effort=50.0, velocity=3.0, damping=2.0, friction=0.5))
    robot.comment = """\
Meta-World-style safe with a hinged door (door-open).
Frame: origin at the bottom centre of the safe, z up, the door in front (-y). Safe 0.44 (x) x
  0.2 (y, y -0.09 .. 0.11) x 0.30, 10.2 kg.
Links: safe (root, fixed); door (2.23 kg) on revolute door_joint, hinge at %s on the left of the
  front face, axis +z, range -2 .. 0 (0 = closed, negative = opening towards the robot), damping
  2 N m s/rad, friction 0.5 N m. In the door frame (the hinge): panel 0.36 x 0.02 x 0.246 centred at
  (0.185, 0, 0); handle post (radius 0.013) along y at x 0.325 from the panel to a bar along x at
  y -0.12: radius 0.019 over x 0.306 .. 0.456 and a grip of radius 0.023 over x 0.341 .. 0.449.
  Meta-World's observed handle point is (0.376, -0.107, 0) in the door frame.""" % vec(hinge)
    return robot


def metaworld_objects():
    """{relative path under assets/: Robot} of every Meta-World-style task object made here."""
    return {
        "objects/button_box.urdf": make_button_box(),
        "objects/window.urdf": make_window(),
        "objects/door.urdf": make_door(),
    }
