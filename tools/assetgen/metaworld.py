"""The Meta-World-style task objects (tools/make_assets.py collects them by `metaworld_objects()`).

Every object is made here from primitives (boxes, cylinders, spheres) with the sizes, joints and
ranges of Meta-World v2 that docs/metaworld.md lists beside ours. Nothing is copied from the
original's files. Frames follow docs/assets.md: origin on the object's bottom, z up, the side the
robot works on towards -y.
"""

from assetgen.geometry import HALF_PI, add, num, rpy_matrix, scale, sub, vec
from assetgen.objects import handle_bar, make_table
from assetgen.urdf import Geom, Joint, Link, Robot, box, cyl, sphere, static_box_link

DRAWER_GREEN = (0.16, 0.55, 0.32, 1.0)   # green drawer cabinet
DRAWER_LIGHT = (0.45, 0.78, 0.45, 1.0)   # light green drawer
HANDLE_YELLOW = (0.98, 0.80, 0.10, 1.0)  # yellow handles
BUTTON_BOX = (0.95, 0.62, 0.12, 1.0)     # orange housing
BUTTON_CAP = (0.85, 0.15, 0.55, 1.0)     # magenta cap
WINDOW_FRAME = (0.93, 0.93, 0.90, 1.0)   # off-white frame
WINDOW_SASH = (0.20, 0.62, 0.85, 1.0)    # blue sliding sash
WINDOW_PANE = (0.62, 0.80, 0.86, 1.0)    # pale blue fixed pane
SAFE_GREY = (0.36, 0.38, 0.42, 1.0)      # dark grey safe
DOOR_RED = (0.80, 0.22, 0.18, 1.0)       # red door
LEVER_BASE = (0.20, 0.55, 0.60, 1.0)     # teal post and axle
LEVER_ROD = (0.20, 0.20, 0.22, 1.0)      # dark rod and hub
LEVER_BALL = (0.55, 0.85, 0.15, 1.0)     # lime ball
MACHINE_BODY = (0.25, 0.25, 0.28, 1.0)   # dark grey coffee machine
MACHINE_TRIM = (0.75, 0.75, 0.78, 1.0)   # light grey spout
MACHINE_BUTTON = (0.10, 0.70, 0.30, 1.0) # green button
MUG_WHITE = (0.96, 0.96, 0.92, 1.0)      # white mug
MUG_HANDLE = (0.20, 0.40, 0.85, 1.0)     # blue mug handle
HAMMER_HANDLE = (0.95, 0.55, 0.10, 1.0)  # orange handle
HAMMER_HEAD = (0.35, 0.35, 0.40, 1.0)    # steel-grey head
NAIL_BLOCK = (0.55, 0.65, 0.85, 1.0)     # light blue box
NAIL_STEEL = (0.82, 0.82, 0.85, 1.0)     # silver nail
BIN_START = (0.72, 0.72, 0.75, 1.0)      # light grey start bin
BIN_GOAL = (0.55, 0.75, 0.95, 1.0)       # light blue goal bin
BIN_CUBE = (0.10, 0.75, 0.20, 1.0)       # green cube


def make_drawer():
    robot = Robot("drawer", "")
    green = robot.material("drawer_green", DRAWER_GREEN)
    light = robot.material("drawer_light", DRAWER_LIGHT)
    yellow = robot.material("handle_yellow", HANDLE_YELLOW)
    W, D, H, t = 0.20, 0.20, 0.16, 0.01
    cabinet = [
        (box((W, D, t), (0, 0, t / 2)), green),                                  # bottom
        (box((W, D, t), (0, 0, H - t / 2)), green),                              # top
        (box((t, D, H - 2 * t), (-(W - t) / 2, 0, H / 2)), green),               # left side
        (box((t, D, H - 2 * t), ((W - t) / 2, 0, H / 2)), green),                # right side
        (box((W - 2 * t, t, H - 2 * t), (0, (D - t) / 2, H / 2)), green),        # back
    ]
    static_box_link(robot, "cabinet", cabinet, 3.0)
    # Drawer: front panel overlapping the cabinet front, an open-topped box behind it.
    front_y = -D / 2 - 0.006
    z0 = 0.012
    inner_w, depth, wall_h, wt = 0.17, 0.185, 0.08, 0.006
    drawer = [
        (box((0.19, 0.012, 0.14), (0, front_y, z0 + 0.07)), light),                           # front
        (box((inner_w, depth, wt), (0, -D / 2 + depth / 2, z0 + wt / 2)), light),             # bottom
        (box((wt, depth, wall_h), (-(inner_w - wt) / 2, -D / 2 + depth / 2, z0 + wall_h / 2)), light),
        (box((wt, depth, wall_h), ((inner_w - wt) / 2, -D / 2 + depth / 2, z0 + wall_h / 2)), light),
        (box((inner_w, wt, wall_h), (0, -D / 2 + depth - wt / 2, z0 + wall_h / 2)), light),  # back
    ]
    static_box_link(robot, "drawer", drawer, 0.5)
    robot.joint(Joint("drawer_joint", "prismatic", "cabinet", "drawer", (0, 0, 0), (0, 0, 0), axis=(0, -1, 0),
                      lower=0.0, upper=0.16, effort=100.0, velocity=1.0, damping=2.0, friction=1.0))
    handle_xyz = (0, front_y - 0.006 - 0.028, 0.09)
    handle_bar(robot, "drawer_handle", 0.10, 0.008, 0.028, "x", yellow, 0.05)
    robot.joint(Joint("drawer_handle_joint", "fixed", "drawer", "drawer_handle", handle_xyz))
    robot.comment = """\
Meta-World-style drawer cabinet.
Frame: origin at the bottom centre of the cabinet, z up, front face towards -y (facing the
  robot). Cabinet 0.20 (x) x 0.20 (y) x 0.16 (z): x -0.1 .. 0.1, y -0.1 .. 0.1 (front at y -0.1).
Links: cabinet (root, fixed), drawer on prismatic drawer_joint (axis 0 -1 0: q > 0 pulls the
  drawer out towards -y; q = 0 closed, q = 0.16 fully open; damping 2 N s/m, friction 1 N),
  drawer_handle fixed to the drawer front: a horizontal bar along x, 0.10 long, radius 0.008,
  on two standoffs 0.028 deep.
Handle bar centre at q = 0: %s (cabinet frame); at q it is at y %s - q.
The drawer box is open at the top: inner 0.158 (x) x 0.173 (y), walls 0.08 high.""" % (
        vec(handle_xyz), num(handle_xyz[1]))
    return robot


def make_button_box():
    """Top-down button box: Meta-World's buttonbox turned so that the button points up."""
    robot = Robot("button_box", "")
    housing_mat = robot.material("button_box", BUTTON_BOX)
    cap_mat = robot.material("button_cap", BUTTON_CAP)
    half_x, half_y, height = 0.12, 0.12, 0.204
    static_box_link(robot, "button_box", [(box((2 * half_x, 2 * half_y, height), (0, 0, height / 2)),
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
    yellow = robot.material("handle_yellow", HANDLE_YELLOW)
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
    static_box_link(robot, "window_frame", frame, 3.95)
    sash = box((0.2, 0.01, 0.3), (-0.1, 0, 0))
    robot.link(Link("sash", 0.64, [box(sash.dims, sash.xyz, mat=sash_mat)], [sash]))
    robot.joint(Joint("window_slide", "prismatic", "window_frame", "sash", (0, 0, centre_z), (0, 0, 0),
                      axis=(1, 0, 0), lower=0.0, upper=0.2, effort=100.0, velocity=1.0, damping=2.0, friction=1.0))
    handle_xyz = (-0.014, -0.095, 0)
    handle_bar(robot, "window_handle", 0.09, 0.008, 0.09, "z", yellow, 0.02)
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
    yellow = robot.material("handle_yellow", HANDLE_YELLOW)
    height = 0.30
    static_box_link(robot, "safe", [(box((0.44, 0.2, height), (0, 0.01, height / 2)), safe_mat)], 10.2)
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


def make_lever():
    """A lever on a post, turning about x (Meta-World's lever for lever-pull)."""
    robot = Robot("lever", "")
    base_mat = robot.material("lever_base", LEVER_BASE)
    rod_mat = robot.material("lever_rod", LEVER_ROD)
    ball_mat = robot.material("lever_ball", LEVER_BALL)
    axle_z = 0.25
    foot = box((0.16, 0.16, 0.02), (0, 0, 0.01))
    post = box((0.08, 0.08, axle_z - 0.02), (0, 0, 0.02 + (axle_z - 0.02) / 2))
    axle = along_x(0.083, 0.05, (0.05, 0, axle_z))
    robot.link(Link("lever_base", 5.66, [box(foot.dims, foot.xyz, mat=base_mat), box(post.dims, post.xyz, mat=base_mat),
                                         Geom("cylinder", axle.dims, axle.xyz, axle.rpy, base_mat)],
                    [foot, post, axle]))
    hub = along_x(0.038, 0.02, (0, 0, 0))
    rod = along_y(0.012, 0.1, (0, -0.091, 0))
    ball = sphere(0.03, (0, -0.2, 0))
    robot.link(Link("lever", 0.05, [Geom("cylinder", hub.dims, hub.xyz, hub.rpy, rod_mat),
                                    Geom("cylinder", rod.dims, rod.xyz, rod.rpy, rod_mat),
                                    sphere(0.03, ball.xyz, mat=ball_mat)], [hub, rod, ball]))
    pivot = (0.12, 0, axle_z)
    robot.joint(Joint("lever_joint", "revolute", "lever_base", "lever", pivot, (0, 0, 0), axis=(1, 0, 0),
                      lower=-HALF_PI, upper=HALF_PI, effort=10.0, velocity=5.0, damping=0.05, friction=0.2))
    robot.comment = """\
Meta-World-style lever (lever-pull).
Frame: origin at the bottom centre of the post, z up, the lever pointing at the robot (-y).
Links: lever_base (root, fixed, 5.66 kg): a 0.16 x 0.16 foot, a 0.08 x 0.08 post up to the axle,
  an axle cylinder (radius 0.083, 0.1 long along x) at z %s; lever (0.05 kg) on revolute
  lever_joint at %s, axis +x: a hub (radius 0.038), a rod (radius 0.012) along -y and a ball
  (radius 0.03) at (0, -0.2, 0) in the lever frame. q = 0: the lever points at the robot
  (horizontal); negative q raises the ball, positive lowers it. Range -pi/2 .. pi/2 (Meta-World's
  is 0 .. 1.57, which does not contain its own success angle; docs/metaworld.md): the stop at
  -pi/2 holds the lever vertical, ball up. Damping 0.05 N m s/rad, friction 0.2 N m.""" % (
        num(axle_z), vec(pivot))
    return robot


def make_coffee_machine():
    """A coffee machine with a spout over the mug's place and a push button (Meta-World's
    coffee machine for coffee-pull)."""
    robot = Robot("coffee_machine", "")
    body_mat = robot.material("machine_body", MACHINE_BODY)
    trim = robot.material("machine_trim", MACHINE_TRIM)
    green = robot.material("machine_button", MACHINE_BUTTON)
    W, D, H = 0.2, 0.196, 0.37
    front = -D / 2
    spout_y, spout_z = -0.141, 0.152
    spout = box((0.04, front - spout_y, 0.03), (0, (front + spout_y) / 2, spout_z + 0.015))
    parts = [
        (box((W, D, H), (0, 0, H / 2)), body_mat),                                        # main body
        (spout, trim),                                                                    # spout
    ]
    static_box_link(robot, "coffee_machine", parts, 16.9)
    button = box((0.04, 0.02, 0.04), (0, -0.01, 0))
    robot.link(Link("machine_button", 0.02, [box(button.dims, button.xyz, mat=green)], [button]))
    robot.joint(Joint("machine_button_joint", "prismatic", "coffee_machine", "machine_button", (0, front, 0.3),
                      (0, 0, 0), axis=(0, 1, 0), lower=0.0, upper=0.03, effort=10.0, velocity=1.0, damping=1.0,
                      friction=0.5))
    robot.comment = """\
Meta-World-style coffee machine (coffee-pull).
Frame: origin at the bottom centre of the machine, z up, front (-y) towards the robot. Main body
  %s (x) x %s (y) x %s (z), 16.9 kg. Spout: a block 0.04 wide, 0.03 high out of the front face
  to y %s, its underside at z %s, over the back of the mug's place (the mug stands at
  (0, -0.22, 0) in this frame).
Links: coffee_machine (root, fixed); machine_button on prismatic machine_button_joint at
  (0, %s, 0.3) on the front face, axis +y, range 0 .. 0.03 (pushed in), damping 1, friction 0.5.""" % (
        num(W), num(D), num(H), num(spout_y), num(spout_z), num(front))
    return robot


def make_mug():
    """A mug with a handle on its +x side (Meta-World's mug)."""
    robot = Robot("mug", "")
    white = robot.material("mug_white", MUG_WHITE)
    blue = robot.material("mug_handle", MUG_HANDLE)
    r, height = 0.028, 0.066
    body = cyl(r, height, (0, 0, height / 2))
    handle = along_y(0.02, 0.004, (0.034, 0, height / 2))
    # Flats where the fingers grip (front and back, +-y): a box-on-box contact has several points per
    # pad, while a box pad on a cylinder touches at one point, about which the mug would spin.
    flats = box((0.024, 2 * r, height - 0.006), (0, 0, height / 2))
    robot.link(Link("mug", 0.11, [cyl(r, height, body.xyz, mat=white),
                                  Geom("cylinder", handle.dims, handle.xyz, handle.rpy, blue)], [body, flats, handle],
                    mass_parts=[body]))
    robot.comment = """\
Meta-World-style mug (floating).
Frame: origin at the centre of the mug's bottom, z up. Body: cylinder radius %s, %s high; handle:
  a disc (radius 0.02, 0.008 thick, in the x-z plane) centred at (0.034, 0, %s), on the +x side.
  It collides as the cylinder, the disc and a box 0.024 (x) x 0.056 (y) inside the body: flats at
  y +-0.028 for the fingers, so that the pads touch a face, not a line, and the mug does not spin
  in the grip.
  Mass 0.11 kg (body 0.1, handle 0.01 in the original).""" % (num(r), num(height), num(height / 2))
    return robot


def inertia_of(parts):
    """(com, diagonal inertia about the com along the link axes) of [(primitive, mass)] parts."""
    mass = sum(m for _, m in parts)
    com = (0.0, 0.0, 0.0)
    for g, m in parts:
        com = add(com, scale(g.xyz, m / mass))
    inertia = [0.0, 0.0, 0.0]
    for g, m in parts:
        r = rpy_matrix(g.rpy)
        local = g.local_inertia(m)
        for i in range(3):
            inertia[i] += sum(r[i][k] ** 2 * local[k] for k in range(3))
        d = sub(g.xyz, com)
        inertia[0] += m * (d[1] ** 2 + d[2] ** 2)
        inertia[1] += m * (d[0] ** 2 + d[2] ** 2)
        inertia[2] += m * (d[0] ** 2 + d[1] ** 2)
    return com, tuple(inertia)


def make_hammer():
    """A hammer: a handle along x and a head across it at x 0.16 (Meta-World's hammer)."""
    robot = Robot("hammer", "")
    wood = robot.material("hammer_handle", HAMMER_HANDLE)
    steel = robot.material("hammer_head", HAMMER_HEAD)
    handle = along_x(0.02, 0.14, (0, 0, 0))
    ends = [sphere(0.02, (-0.14, 0, 0)), sphere(0.02, (0.14, 0, 0))]
    # Flats where the fingers grip (+-y): several contact points per pad, so that the hammer does
    # not spin in the grip about the pads' normal (a box pad on a cylinder touches at one point).
    flats = box((0.26, 0.04, 0.024), (0, 0, 0))
    neck = along_x(0.026, 0.025, (0.16, 0, 0))
    inner = [along_y(0.02, 0.015, (0.16, s * 0.026, 0)) for s in (-1, 1)]
    faces = [along_y(0.038, 0.016, (0.16, s * 0.056, 0)) for s in (-1, 1)]
    com, inertia = inertia_of([(handle, 0.1), (neck, 0.2)] + [(g, 0.1) for g in inner] + [(g, 0.3) for g in faces])
    visuals = [Geom("cylinder", handle.dims, handle.xyz, handle.rpy, wood)] + [
        sphere(0.02, e.xyz, mat=wood) for e in ends] + [
        Geom("cylinder", g.dims, g.xyz, g.rpy, steel) for g in [neck] + inner + faces]
    robot.link(Link("hammer", 1.1, visuals, [handle] + ends + [flats, neck] + inner + faces, com=com, inertia=inertia))
    robot.comment = """\
Meta-World-style hammer (floating, hammer).
Frame: origin at the centre of the handle, x along the handle towards the head, z up when it lies
  on its side. Handle: radius 0.02, 0.28 long with rounded ends (x -0.16 .. 0.16), 0.1 kg. Head at
  x 0.16: a neck along x (radius 0.026, 0.05 long, 0.2 kg), bars along y at y +-0.026 (radius 0.02,
  0.03 long, 0.1 kg each) and striking discs at y +-0.056 (radius 0.038, 0.032 long, 0.3 kg each):
  the striking faces at (0.16, +-0.072, 0). 1.1 kg in all, centre of mass %s. The handle
  also collides as a box 0.26 x 0.04 x 0.024 inside it (flats at y +-0.02 for the fingers).""" % vec(com)
    return robot


def make_nail_box():
    """A box with a nail sticking out of its front, to be driven in along +y (Meta-World's
    hammerblock)."""
    robot = Robot("nail_box", "")
    blue = robot.material("nail_block", NAIL_BLOCK)
    steel = robot.material("nail_steel", NAIL_STEEL)
    static_box_link(robot, "nail_box", [(box((0.2, 0.2, 0.22), (0, 0, 0.11)), blue)], 2.0)
    head = along_y(0.03, 0.009, (0, -0.005, 0))
    shaft = along_y(0.01, 0.06, (0, 0.055, 0))
    robot.link(Link("nail", 0.089, [Geom("cylinder", head.dims, head.xyz, head.rpy, steel),
                                    Geom("cylinder", shaft.dims, shaft.xyz, shaft.rpy, steel)], [head, shaft]))
    nail_xyz = (0, -0.21, 0.11)
    robot.joint(Joint("nail_joint", "prismatic", "nail_box", "nail", nail_xyz, (0, 0, 0), axis=(0, 1, 0),
                      lower=0.0, upper=0.1, effort=100.0, velocity=1.0, damping=2.0, friction=2.0))
    robot.comment = """\
Meta-World-style nail box (hammer).
Frame: origin at the bottom centre of the box, z up, front (-y) towards the robot. Box 0.2 x 0.2 x
  0.22 (front face at y -0.1), 2 kg.
Links: nail_box (root, fixed); nail (0.089 kg) on prismatic nail_joint at %s, axis +y, range 0 .. 0.1
  (0 = sticking out, 0.1 = driven in), damping 2 N s/m, friction 2 N. In the nail frame: head disc
  radius 0.03, 0.018 thick, centred at y -0.005 (front face at y -0.014); shaft radius 0.01 from the head
  to y 0.115.""" % vec(nail_xyz)
    return robot


def bin_boxes(cx, mat):
    """An open bin 0.2 x 0.2 outside (0.18 inside) centred at (cx, 0): a 0.01 floor and four walls
    0.01 thick and 0.06 high, as (box, material) pairs."""
    out, t, h = 0.2, 0.01, 0.06
    return [
        (box((out, out, t), (cx, 0, t / 2)), mat),                                   # floor
        (box((t, out, h), (cx - (out - t) / 2, 0, h / 2)), mat),                     # -x wall
        (box((t, out, h), (cx + (out - t) / 2, 0, h / 2)), mat),                     # +x wall
        (box((out - 2 * t, t, h), (cx, -(out - t) / 2, h / 2)), mat),                # front wall
        (box((out - 2 * t, t, h), (cx, (out - t) / 2, h / 2)), mat),                 # back wall
    ]


def make_bins():
    """Meta-World's two bins of bin-picking as one static body."""
    robot = Robot("bins", "")
    start = robot.material("bin_start", BIN_START)
    goal = robot.material("bin_goal", BIN_GOAL)
    static_box_link(robot, "bins", bin_boxes(-0.12, start) + bin_boxes(0.12, goal), 0.6)
    robot.comment = """\
Meta-World-style bins (bin-picking): two open bins side by side, static.
Frame: origin on the table between the bins, z up. Start bin (grey) centred at (-0.12, 0), goal
  bin (blue) at (0.12, 0); each 0.2 x 0.2 outside, 0.18 x 0.18 inside, a 0.01 floor, walls 0.01
  thick and 0.06 high. 0.3 kg each."""
    return robot


def make_bin_cube():
    """Meta-World's bin-picking cube: edge 0.04, 0.1 kg."""
    robot = Robot("bin_cube", """\
Meta-World-style cube (bin-picking): floating, edge 0.04 (half size 0.02), 0.1 kg, green.
Frame: at the cube's centre, axes along its edges.""")
    green = robot.material("bin_cube", BIN_CUBE)
    robot.link(Link("bin_cube", 0.1, [box((0.04,) * 3, mat=green)], [box((0.04,) * 3)]))
    return robot


def metaworld_objects():
    """{relative path under assets/: Robot} of every Meta-World-style task object made here."""
    return {
        "objects/table_metaworld.urdf": make_table("table_metaworld", (1.0, 0.8), 0.04, -0.75, 0.05, """\
Meta-World-style table (static).
Frame: origin at the centre of the top surface, z up. Top 1.0 (x) x 0.8 (y) x 0.04; four legs
  0.05 x 0.05 down to z -0.75 (the floor)."""),
        "objects/drawer.urdf": make_drawer(),
        "objects/button_box.urdf": make_button_box(),
        "objects/window.urdf": make_window(),
        "objects/door.urdf": make_door(),
        "objects/lever.urdf": make_lever(),
        "objects/coffee_machine.urdf": make_coffee_machine(),
        "objects/mug.urdf": make_mug(),
        "objects/hammer.urdf": make_hammer(),
        "objects/nail_box.urdf": make_nail_box(),
        "objects/bins.urdf": make_bins(),
        "objects/bin_cube.urdf": make_bin_cube(),
    }
