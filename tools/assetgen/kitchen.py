"""The Franka-Kitchen-style pieces (tools/make_assets.py collects them by `kitchen_objects()`):
counters and walls, the stove with its burners and knobs, the light switch, the slide and hinge
cabinets, the microwave and the kettle, sized and placed as the original's (docs/kitchen.md).
"""

from assetgen.geometry import HALF_PI, Mesh, add, num, vec
from assetgen.urdf import Joint, Link, Robot, box, cyl, mesh, sphere, static_box_link

# Colors (rgba): cabinets cream, doors and knobs bright and distinct, handles orange.
HANDLE_ORANGE = (1.00, 0.50, 0.05, 1.0)
COUNTER_TOP = (0.62, 0.50, 0.38, 1.0)
COUNTER_BODY = (0.86, 0.82, 0.70, 1.0)
WALL = (0.90, 0.88, 0.80, 1.0)
STOVE_GREY = (0.30, 0.30, 0.33, 1.0)
BURNER_RED = (0.55, 0.12, 0.10, 1.0)
KNOB_YELLOW = (0.98, 0.85, 0.15, 1.0)
KNOB_MARK = (0.85, 0.10, 0.10, 1.0)
SWITCH_PLATE = (0.95, 0.95, 0.90, 1.0)
SWITCH_PURPLE = (0.60, 0.25, 0.80, 1.0)
CABINET_CREAM = (0.93, 0.87, 0.72, 1.0)
SLIDE_GREEN = (0.40, 0.78, 0.55, 1.0)
HINGE_CYAN = (0.35, 0.75, 0.85, 1.0)
MICRO_BODY = (0.80, 0.25, 0.30, 1.0)
MICRO_DOOR = (0.92, 0.92, 0.95, 1.0)
MICRO_GLASS = (0.12, 0.14, 0.16, 1.0)
KETTLE_ORANGE = (0.95, 0.45, 0.10, 1.0)
KETTLE_HANDLE = (0.98, 0.88, 0.35, 1.0)


# Franka Kitchen pieces. Each is authored in its own frame; envs/tasks/kitchen/kitchen_scene.cpp
# places them so that hinges, handles and knobs fall where the original scene (RoboHive v0.0.5's
# franka_kitchen.xml) has them, measured relative to the robot base (docs/kitchen.md). The
# original's dynamics are used except the knobs' and the light switch's damping (0.1 against the
# original's 2, and a knob friction of 0.15 the original lacks: docs/kitchen.md); light switch
# friction 1; slide and hinge doors and the microwave door damping 2, friction 2 (MuJoCo's frictionloss).

def kitchen_handle(robot, name, length, standoff, mat):
    """A vertical handle bar (radius 0.012, `length` long) at the link origin on two standoffs that
    reach `standoff` m towards +y (to the door's front face)."""
    r = 0.012
    visuals = [cyl(r, length, (0, 0, 0), mat=mat)]
    collisions = [box((2 * r, 2 * r, length))]
    for z in (-(length / 2 - 0.015), length / 2 - 0.015):
        p = (0, (standoff + r) / 2, z)
        visuals.append(box((0.014, standoff + r, 0.014), p, mat=mat))
        collisions.append(box((0.014, standoff + r, 0.014), p))
    robot.link(Link(name, 0.05, visuals, collisions))


def swing_door(robot, door, handle, hinge_xyz, width, height, thick, side, handle_offset, handle_len, door_mat,
               handle_mat, mass, joint, lower, upper):
    """A door on a vertical hinge at `hinge_xyz` (the door's mid-height, on its centre plane); it
    extends from the hinge towards +x (side=+1) or -x (side=-1). The handle bar's centre is at
    `handle_offset` = (along the door from the hinge, out of its front face towards -y) from the
    hinge, at mid-height. Returns the handle centre at q = 0 in the parent frame."""
    panel = box((width, thick, height), (side * width / 2, 0, 0))
    robot.link(Link(door, mass, [box(panel.dims, panel.xyz, mat=door_mat)], [panel]))
    robot.joint(Joint(joint, "revolute", robot.links[0].name, door, hinge_xyz, (0, 0, 0), axis=(0, 0, 1),
                      lower=lower, upper=upper, effort=50.0, velocity=2.0, damping=2.0, friction=2.0))
    hx, out = side * handle_offset[0], handle_offset[1]
    kitchen_handle(robot, handle, handle_len, out - thick / 2 - 0.012, handle_mat)
    robot.joint(Joint(handle + "_joint", "fixed", door, handle, (hx, -out, 0)))
    return add(hinge_xyz, (hx, -out, 0))


def shell_boxes(W, y0, y1, z0, z1, t, mat):
    """An open-fronted box shell spanning x -W/2 .. W/2, y y0 .. y1, z z0 .. z1, walls `t` thick."""
    D, H, yc, zc = y1 - y0, z1 - z0, (y0 + y1) / 2, (z0 + z1) / 2
    return [
        (box((W, D, t), (0, yc, z0 + t / 2)), mat),                          # bottom
        (box((W, D, t), (0, yc, z1 - t / 2)), mat),                          # top
        (box((t, D, H - 2 * t), (-(W - t) / 2, yc, zc)), mat),               # left
        (box((t, D, H - 2 * t), ((W - t) / 2, yc, zc)), mat),                # right
        (box((W - 2 * t, t, H - 2 * t), (0, y1 - t / 2, zc)), mat),          # back
    ]


def make_microwave():
    robot = Robot("kitchen_microwave", "")
    body_mat = robot.material("micro_body", MICRO_BODY)
    door_mat = robot.material("micro_door", MICRO_DOOR)
    glass = robot.material("micro_glass", MICRO_GLASS)
    orange = robot.material("handle_orange", HANDLE_ORANGE)
    W, y0, y1, H, t = 0.70, -0.16, 0.24, 0.38, 0.02
    hinge = (-0.345, -0.176, 0.192)
    door_w, door_t = 0.495, 0.02            # hinge x -0.345 .. 0.15; control panel 0.15 .. 0.35
    parts = shell_boxes(W, y0, y1, 0.0, H, t, body_mat)
    parts.append((box((W / 2 - 0.15 - t, t, H - 2 * t), ((0.15 + W / 2 - t) / 2, y0 + t / 2, H / 2)), body_mat))
    static_box_link(robot, "microwave", parts, 12.0)
    robot.find_link("microwave").visuals.append(box((0.10, 0.004, 0.04), (0.25, y0 - 0.002, 0.29), mat=glass))
    handle_q0 = swing_door(robot, "micro_door", "micro_handle", hinge, door_w, H - 0.02, door_t, 1, (0.475, 0.108),
                           0.22, door_mat, orange, 1.5, "micro_door_joint", -2.094, 0.0)
    robot.find_link("micro_door").visuals.append(
        box((0.34, 0.002, 0.24), (0.21, -door_t / 2 - 0.001, 0), mat=glass))
    robot.comment = """\
Franka-Kitchen-style microwave, sized and hinged as the original's (docs/kitchen.md).
Frame: origin at the centre of the shell's bottom, z up, front facing -y: shell 0.70 (x) x 0.40
  (y -0.16 .. 0.24) x 0.38 (z); a control panel fills x 0.15 .. 0.35 of the front.
Links: microwave (root, fixed), micro_door on revolute micro_door_joint (axis +z) at %s, the door's
  left edge at mid-height; range -2.094 .. 0: 0 = closed, negative = opening towards the robot
  (-y); damping 2 N m s/rad, friction 2 N m. Door 0.495 wide (x -0.345 .. 0.15), 0.02 thick.
  micro_handle: vertical bar (radius 0.012, 0.22 long) on standoffs; its centre at q = 0: %s
  (0.475 along the door from the hinge, 0.108 out of its centre plane); it turns with the door
  about the hinge axis.""" % (vec(hinge), vec(handle_q0))
    return robot


def make_hinge_cabinet():
    robot = Robot("kitchen_hinge_cabinet", "")
    cream = robot.material("cabinet_cream", CABINET_CREAM)
    door_mat = robot.material("hinge_cyan", HINGE_CYAN)
    orange = robot.material("handle_orange", HANDLE_ORANGE)
    W, t = 0.80, 0.02
    parts = shell_boxes(W, -0.30, 0.30, -0.2, 0.2, t, cream)
    parts += [(box((t, 0.58, 0.36), (0, 0.01, 0)), cream),             # middle divider
              (box((W - 2 * t, 0.58, t), (0, 0.01, 0)), cream)]        # shelf
    static_box_link(robot, "cabinet", parts, 10.0)
    door_w, door_t, door_h = 0.375, 0.02, 0.40
    left = swing_door(robot, "left_door", "left_handle", (-0.38, -0.32, 0), door_w, door_h, door_t, 1, (0.302, 0.128),
                      0.22, door_mat, orange, 1.5, "left_door_joint", -1.57, 0.0)
    right = swing_door(robot, "right_door", "right_handle", (0.38, -0.32, 0), door_w, door_h, door_t, -1,
                       (0.302, 0.128), 0.22, door_mat, orange, 1.5, "right_door_joint", 0.0, 1.57)
    robot.comment = """\
Franka-Kitchen-style hinge cabinet (wall cabinet with two doors), sized and hinged as the original's.
Frame: origin at the cabinet's centre, z up, front facing -y: shell 0.80 (x) x 0.60 (y) x 0.40 (z).
Links: cabinet (root, fixed); left_door on revolute left_door_joint (axis +z) at (-0.38, -0.32, 0),
  range -1.57 .. 0: 0 = closed, negative = open (swings towards the robot, -y); right_door on
  revolute right_door_joint (axis +z) at (0.38, -0.32, 0), range 0 .. 1.57: positive = open.
  Damping 2 N m s/rad, friction 2 N m. Doors 0.375 wide, 0.40 high, 0.02 thick.
  left_handle, right_handle: vertical bars (radius 0.012, 0.22 long) 0.302 from each hinge along the
  door and 0.128 out of its centre plane. Handle centres at q = 0: left %s, right %s.""" % (
        vec(left), vec(right))
    return robot


def make_slide_cabinet():
    robot = Robot("kitchen_slide_cabinet", "")
    cream = robot.material("cabinet_cream", CABINET_CREAM)
    door_mat = robot.material("slide_green", SLIDE_GREEN)
    orange = robot.material("handle_orange", HANDLE_ORANGE)
    W, t = 0.90, 0.02
    parts = shell_boxes(W, -0.30, 0.30, -0.2, 0.2, t, cream)
    parts.append((box((W / 2 - t, 0.015, 0.36), (W / 4 - t / 2, -0.30 + 0.0075, 0)), cream))  # fixed right panel
    static_box_link(robot, "cabinet", parts, 10.0)
    door_w, door_t = 0.45, 0.02
    door_y = -0.30 - door_t / 2 - 0.002           # in front of the shell and the fixed panel
    panel = box((door_w, door_t, 0.39), (-door_w / 2, door_y, 0))
    robot.link(Link("slide_door", 2.0, [box(panel.dims, panel.xyz, mat=door_mat)], [panel]))
    robot.joint(Joint("slide_door_joint", "prismatic", "cabinet", "slide_door", (0, 0, 0), (0, 0, 0),
                      axis=(1, 0, 0), lower=0.0, upper=0.44, effort=100.0, velocity=1.0, damping=2.0, friction=2.0))
    handle_xyz = (-0.408, -0.443, 0.0)
    kitchen_handle(robot, "slide_handle", 0.22, -handle_xyz[1] + door_y - door_t / 2 - 0.012, orange)
    robot.joint(Joint("slide_handle_joint", "fixed", "slide_door", "slide_handle", handle_xyz))
    robot.comment = """\
Franka-Kitchen-style slide cabinet (wall cabinet with a sliding door), sized as the original's.
Frame: origin at the cabinet's centre, z up, front facing -y: shell 0.90 (x) x 0.60 (y) x 0.40 (z),
  its right half closed by a fixed panel.
Links: cabinet (root, fixed), slide_door on prismatic slide_door_joint (axis +x), range 0 .. 0.44:
  0 = closed (door covers x -0.45 .. 0), 0.44 = open (door in front of the fixed panel); damping
  2 N s/m, friction 2 N.
  slide_handle: vertical bar (radius 0.012, 0.22 long) on standoffs; centre at q = 0: %s; at q it
  is at x %s + q.""" % (vec(handle_xyz), num(handle_xyz[0]))
    return robot


# name, x, z of each knob's joint on the hood's front face (stove frame). As in the original, knob1
# is the lower right one seen from the robot (larger x), knob2 lower left, knob3 upper right, knob4
# upper left.
HOOD_FRONT = -0.075
KNOBS = [("knob1", -0.033, 2.226), ("knob2", -0.156, 2.226), ("knob3", -0.033, 2.340), ("knob4", -0.156, 2.340)]


def make_burners():
    robot = Robot("kitchen_burners", "")
    grey = robot.material("stove_grey", STOVE_GREY)
    red = robot.material("burner_red", BURNER_RED)
    yellow = robot.material("knob_yellow", KNOB_YELLOW)
    mark = robot.material("knob_mark", KNOB_MARK)
    top = 1.618
    parts = [(box((1.0, 1.25, top), (0.1, -0.012, top / 2)), grey),                     # stove x -0.4 .. 0.6
             (box((1.0, 0.672, 0.24), (0.1, HOOD_FRONT + 0.336, 2.284)), grey)]          # hood z 2.164 .. 2.404
    static_box_link(robot, "stove", parts, 50.0)
    stove = robot.find_link("stove")
    for x, y in ((0.321, -0.411), (-0.125, -0.411), (0.319, 0.030), (-0.122, 0.030)):   # burners 1 .. 4
        stove.visuals.append(cyl(0.09, 0.006, (x, y, top + 0.003), mat=red))
    knob_pos = {}
    for name, x, z in KNOBS:
        # knob frame on the hood's face; its joint axis points out of the face (-y, to the robot)
        disc = cyl(0.03, 0.012, (0, -0.006, 0), (HALF_PI, 0, 0))
        fin = box((0.014, 0.035, 0.056), (0, -0.0295, 0))
        robot.link(Link(name, 0.05, [cyl(0.03, 0.012, disc.xyz, disc.rpy, mat=yellow),
                                     box(fin.dims, fin.xyz, mat=yellow),
                                     box((0.008, 0.004, 0.014), (0, -0.049, 0.019), mat=mark)],
                        [disc, fin]))
        robot.joint(Joint(name + "_joint", "revolute", "stove", name, (x, HOOD_FRONT, z), (0, 0, 0), axis=(0, -1, 0),
                          lower=-1.57, upper=0.0, effort=5.0, velocity=3.0, damping=0.1, friction=0.15))
        knob_pos[name] = (x, HOOD_FRONT, z)
    robot.comment = """\
Franka-Kitchen-style stove: the stove block with four burners and the hood above it that carries
the knobs (and, as a separate body, the light switch), sized as the original's.
Frame: the original's desk frame: origin on the floor, z up, the robot in front (-y). Stove block
  x -0.4 .. 0.6, y -0.637 .. 0.613, top at z 1.618; burners (visual only) 1 front right, 2 front
  left, 3 back right, 4 back left; hood x -0.4 .. 0.6, y -0.075 .. 0.597, z 2.164 .. 2.404.
Links: stove (root, fixed), knob1 .. knob4 on revolute knob1_joint .. knob4_joint with axis
  0 -1 0 (out of the hood's face, towards the robot). knob1 = lower right, knob2 = lower left,
  knob3 = upper right, knob4 = upper left, as seen from the robot. Joint origins:
    knob1 %s, knob2 %s, knob3 %s, knob4 %s.
  Range -1.57 .. 0: 0 = off; turning on is negative (clockwise seen from the robot), fully on at
  -1.57. Damping 0.1 N m s/rad, friction 0.15 N m. Each knob: disc radius 0.03 and a grip fin
  0.014 (x) x 0.035 (y) x 0.056 (z), red mark on the fin's top.""" % tuple(
        vec(knob_pos[n]) for n in ("knob1", "knob2", "knob3", "knob4"))
    return robot


def make_light():
    robot = Robot("kitchen_light", "")
    plate_mat = robot.material("switch_plate", SWITCH_PLATE)
    purple = robot.material("switch_purple", SWITCH_PURPLE)
    plate = box((0.12, 0.004, 0.08), (0, -0.018, 0))
    static_box_link(robot, "light_base", [(plate, plate_mat)], 0.3)
    yaw0 = 0.404          # the lever's direction at q = 0: (sin, -cos) of it = (0.393, -0.920)
    length = 0.0815
    lever = box((0.016, length - 0.03, 0.016), (0, -(0.03 + length) / 2, 0))
    tip = sphere(0.014, (0, -length, 0))
    robot.link(Link("light_switch", 0.05, [cyl(0.012, 0.03, (0, 0, 0), mat=purple),
                                           box((0.016, length, 0.016), (0, -length / 2, 0), mat=purple),
                                           sphere(tip.dims[0], tip.xyz, mat=purple)],
                    [lever, tip]))
    robot.joint(Joint("light_joint", "revolute", "light_base", "light_switch", (0, 0, 0), (0, 0, yaw0), axis=(0, 0, 1),
                      lower=-0.7, upper=0.0, effort=5.0, velocity=3.0, damping=0.1, friction=1.0))
    robot.comment = """\
Franka-Kitchen-style light switch: a lever on the hood's face, as the original's.
Frame: origin on the lever's vertical hinge axis, 0.016 behind the face it is mounted on (the plate
  at y -0.02 .. -0.016), z up, the face towards -y.
Links: light_base (root, fixed: the plate), light_switch on revolute light_joint (axis +z) at the
  origin, its frame turned %s rad about z: a lever 0.0815 long pointing along (0.393, -0.920, 0)
  at q = 0 with a ball (radius 0.014) at its tip; only its outer part (0.03 .. 0.0815 from the
  axis) collides. Range -0.7 .. 0: 0 = off, on = negative: the tip swings towards -x (the robot's
  left); at -0.7 it is at (-0.024, -0.078). Damping 0.1 N m s/rad, friction 1 N m.""" % num(yaw0)
    return robot


def make_counter():
    robot = Robot("kitchen_counter", "")
    top_mat = robot.material("counter_top", COUNTER_TOP)
    body_mat = robot.material("counter_body", COUNTER_BODY)
    wall_mat = robot.material("wall", WALL)

    def block(x0, x1, y0, y1, z0, z1, mat):
        return (box((x1 - x0, y1 - y0, z1 - z0), ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)), mat)

    parts = [
        block(-1.32, -0.40, -1.57, 0.57, 0.0, 1.56, body_mat), block(-1.32, -0.40, -1.57, 0.57, 1.56, 1.60, top_mat),
        block(0.60, 1.21, -0.66, 0.57, 0.0, 1.56, body_mat), block(0.60, 1.21, -0.66, 0.57, 1.56, 1.60, top_mat),
        block(-1.45, 1.21, 0.56, 0.72, 0.0, 3.0, wall_mat),     # back wall
        block(-1.45, -1.28, -1.57, 0.56, 0.0, 3.0, wall_mat),   # left wall
    ]
    static_box_link(robot, "counter", parts, 100.0)
    robot.comment = """\
Franka-Kitchen-style counters and walls (static), placed as the original's.
Frame: the original's desk frame: origin on the floor, z up, the robot in front (-y). Left counter
  (carries the microwave) x -1.32 .. -0.40, y -1.57 .. 0.57, top at z 1.60; sink counter
  x 0.60 .. 1.21, y -0.66 .. 0.57, top 1.60; the stove between them is kitchen_burners.urdf; back
  wall y 0.56 .. 0.72 and left wall x -1.45 .. -1.28, both up to z 3.0."""
    return robot


def make_kettle():
    robot = Robot("kitchen_kettle", "")
    orange = robot.material("kettle_orange", KETTLE_ORANGE)
    yellow = robot.material("kettle_handle", KETTLE_HANDLE)
    body_mesh = Mesh("kettle_body")
    profile = [(0.0, 0.0), (0.072, 0.0), (0.082, 0.012), (0.087, 0.035), (0.086, 0.065), (0.079, 0.095),
               (0.064, 0.118), (0.042, 0.132), (0.0, 0.136)]
    body_mesh.lathe(profile, 24)
    post_h = 0.07
    bar_z = 0.195
    visuals = [mesh(body_mesh, mat=orange),
               cyl(0.016, 0.016, (0, 0, 0.142), mat=orange),
               cyl(0.012, 0.09, (-0.105, 0, 0.085), (0, -0.75, 0), mat=orange)]   # spout
    handle = [box((0.014, 0.014, post_h), (-0.055, 0, bar_z - post_h / 2)),
              box((0.014, 0.014, post_h), (0.055, 0, bar_z - post_h / 2)),
              box((0.124, 0.016, 0.016), (0, 0, bar_z))]
    visuals += [box(g.dims, g.xyz, mat=yellow) for g in handle]
    body = cyl(0.085, 0.136, (0, 0, 0.068))
    robot.link(Link("kettle", 0.5, visuals, [body] + handle, mass_parts=[body] + handle))
    robot.comment = """\
Franka-Kitchen-style kettle (floating).
Frame: origin at the centre of the kettle's bottom, z up. Body: surface of revolution, radius
  0.087 at most, 0.136 high (collision: cylinder radius 0.085, 0.136 high); spout towards -x;
  carrying handle across the top along x: bar 0.124 x 0.016 x 0.016 centred at z 0.195 on two
  posts at x +/-0.055 (the gripper grasps the bar from above with its fingers along y).
Mass 0.5 kg."""
    return robot, body_mesh


def kitchen_objects():
    """The kitchen's files: ({relative path under assets/: Robot}, [(mesh path under meshes/, Mesh)])."""
    kettle, kettle_mesh = make_kettle()
    urdfs = {
        "objects/kitchen_counter.urdf": make_counter(),
        "objects/kitchen_burners.urdf": make_burners(),
        "objects/kitchen_light.urdf": make_light(),
        "objects/kitchen_slide_cabinet.urdf": make_slide_cabinet(),
        "objects/kitchen_hinge_cabinet.urdf": make_hinge_cabinet(),
        "objects/kitchen_microwave.urdf": make_microwave(),
        "objects/kitchen_kettle.urdf": kettle,
    }
    return urdfs, [("objects/kettle_body.obj", kettle_mesh)]
