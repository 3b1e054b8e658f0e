"""The Jaco-like arm: the Kinova 7-DoF arm's kinematics (robosuite's Jaco model: link offsets,
joint frames, limits, link masses, torque limits) with a three-finger hand of the project's own
design, its URDF, link shell meshes and robot description file (docs/assets.md, docs/robots.md).

The geometry (tubes, rings, palm, fingers) is the project's: capsule chains and boxes. Every
joint turns about its link's z axis, as in the original's body chain.
"""

import math

from assetgen.geometry import Mesh, Pose, matrix_rpy, num, vec
from assetgen.robots import shell_link
from assetgen.urdf import Joint, Link, Robot, box, cyl, mesh, tiny_link

# Colors (rgba): a graphite arm with silver joint rings, a blue-grey hand with black pads.
JACO_SHELL = (0.20, 0.21, 0.24, 1.0)
JACO_RING = (0.72, 0.74, 0.77, 1.0)
JACO_HAND = (0.42, 0.50, 0.62, 1.0)
JACO_PAD = (0.04, 0.04, 0.05, 1.0)


def quat_matrix(w, x, y, z):
    """Rotation matrix of a unit quaternion given as w, x, y, z (MuJoCo's order)."""
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
            (2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
            (2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)))


# robosuite's Jaco (jaco/robot.xml): each body's position and orientation (quaternion w, x, y, z)
# in its parent, the joint's range (rad), its torque limit (N m, the motor's ctrlrange) and damping
# (N m s/rad), the link's mass (kg). link_7's 1e-6 kg is raised to the 0.001 kg of the project's
# frame-only links.
JACO_JOINTS = [
    # joint, child, pos, quat, lower, upper, effort, damping, mass
    ("jaco_joint1", "jaco_link1", (0, 0, 0.15675), (0, 0, 1, 0), -6.28319, 6.28319, 30.5, 0.1, 0.7477),
    ("jaco_joint2", "jaco_link2", (0, 0.0016, -0.11875), (0, 0, -0.707107, 0.707107), 0.820305, 5.46288, 30.5,
     0.1, 0.8447),
    ("jaco_joint3", "jaco_link3", (0, -0.205, 0), (0.707107, -0.707107, 0, 0), -6.28319, 6.28319, 30.5, 0.1, 0.8447),
    ("jaco_joint4", "jaco_link4", (0, 0, -0.205), (0, 0, 0.707107, 0.707107), 0.523599, 5.75959, 30.5, 0.1, 0.6763),
    ("jaco_joint5", "jaco_link5", (0, 0.2073, -0.0114), (0, 0, -0.707107, 0.707107), -6.28319, 6.28319, 30.5, 0.1,
     0.463),
    ("jaco_joint6", "jaco_link6", (0, 0, -0.10375), (0, 0, 0.707107, 0.707107), 1.13446, 5.14872, 6.8, 0.01, 0.463),
    ("jaco_joint7", "jaco_link7", (0, 0.10375, 0), (0, 0, -0.707107, 0.707107), -6.28319, 6.28319, 6.8, 0.01, 0.001),
]
JACO_BASE_MASS = 4.0
JACO_HAND_QUAT = (0, 1, 0, 0)  # jaco_link7 -> hand (robosuite's right_hand): pi about x
JACO_HOME = (3.192, 3.680, -0.000, 1.170, 0.050, 3.760, 3.142)  # robosuite's init_qpos
JOINT_VELOCITY = 1.0  # rad/s, written into the URDF only (the RoboSuite controller does not use it)
# Tube radius (m) of each link's shell and of its joint ring.
JACO_RADII = {"jaco_link0": 0.055, "jaco_link1": 0.048, "jaco_link2": 0.046, "jaco_link3": 0.044,
              "jaco_link4": 0.04, "jaco_link5": 0.036, "jaco_link6": 0.034, "jaco_link7": 0.034}

# The hand. Frame "hand" = robosuite's right_hand: z out of the hand towards the fingertips.
HAND_MASS = 0.99          # kg, robosuite's palm
GRIP_Z = 0.1775           # the grasp frame (robosuite's grip_site) along the hand's z
KNUCKLE_Z = 0.1147        # the knuckle joints along the hand's z (robosuite's proximal joints)
# Knuckle positions (x, y) in the hand frame (robosuite's proximal joint positions): the thumb on
# the -y side closes towards +y, the index and pinky on the +y side close towards -y.
FINGERS = [("thumb", (0.002786, -0.03126)), ("index", (0.022256, 0.027073)), ("pinky", (-0.022256, 0.027073))]
FINGER_LEN = 0.078        # knuckle to fingertip
FINGER_WIDTH = {"thumb": 0.02, "index": 0.018, "pinky": 0.018}  # along the hand's x
FINGER_THICK = 0.012      # finger body, across the closing direction
PAD_THICK = 0.004
PAD_FROM = 0.035          # the pad covers the finger from here to the tip
OPEN_TILT = 0.6           # rad: at q = 0 (open) each finger leans this far out from the hand's z
CLOSED_Q = 1.2            # rad: the "closed" servo value (fingertips past each other when empty)
# Knuckle servo torques (N m): the thumb opposes two fingers, so it gets their sum.
FINGER_EFFORT = {"thumb": 4.0, "index": 2.0, "pinky": 2.0}
FINGER_MASS = 0.02

JACO_COMMENT = """\
Jaco-like 7-DoF arm (Kinova 7-DoF kinematics as in robosuite's Jaco model) with the project's
three-finger hand.
Frames:
  jaco_link0: base frame at the mount, z up; fixed to the world by the scene.
  jaco_joint1 .. jaco_joint7: revolute, each about its child link's z axis, with the original's
    body offsets and orientations, joint ranges, torque limits and damping.
  hand: fixed to jaco_link7, turned pi about x (robosuite's right_hand); z points out of the hand.
  thumb, index, pinky: one link per finger on a revolute knuckle joint (thumb_joint, index_joint,
    pinky_joint) at z %(knuckle)s of the hand; range 0 .. 1.51 rad, 0 = open (each finger leaning
    %(tilt)s rad outwards), increasing q closes it across the hand's y axis (thumb towards +y,
    index and pinky towards -y); a finger is one rigid piece, %(flen)s long, with a flat pad on
    its inner side over its last %(pad)s m; knuckle torques thumb 4, index and pinky 2 N m.
  tcp: fixed at z %(grip)s of the hand (robosuite's grip_site), the hand's orientation: z along
    the approach, y the closing direction.
At the original's start joints %(home)s the tcp is at %(tcp)s in the base frame.
Total mass %(mass)s kg."""


def _finger_tilt(side_y):
    """Sign of the rotation about the hand's x that leans a finger at knuckle y `side_y` outwards."""
    return 1.0 if side_y < 0 else -1.0


def inner_face_y(q, knuckle_y, height=GRIP_Z - KNUCKLE_Z):
    """Distance (m) from the hand's z axis to a finger's pad face at `height` above the knuckles,
    the finger at knuckle angle q: the face leans OPEN_TILT - q outwards."""
    phi = OPEN_TILT - q
    face = FINGER_THICK / 2 + PAD_THICK
    return abs(knuckle_y) + (height - face * math.sin(phi)) * math.tan(phi) - face * math.cos(phi)


def gap_table():
    """(opening, gap) pairs for the description file: opening = the sum over the three fingers of
    CLOSED_Q - q (Robot::gripperOpening), gap = the distance (m) across the hand's y between the
    thumb's pad face and the index's at the grasp frame's height, all three fingers at one q."""
    rows = []
    for i in range(13):
        q = CLOSED_Q * (12 - i) / 12
        gap = inner_face_y(q, FINGERS[0][1][1]) + inner_face_y(q, FINGERS[1][1][1])
        rows.append((3 * (CLOSED_Q - q), gap))
    return rows


def make_jaco():
    robot = Robot("jaco", "")
    shell = robot.material("jaco_shell", JACO_SHELL)
    ring = robot.material("jaco_ring", JACO_RING)
    hand_mat = robot.material("jaco_hand", JACO_HAND)
    pad_mat = robot.material("jaco_pad", JACO_PAD)
    meshes = []
    links = ["jaco_link0"] + [j[1] for j in JACO_JOINTS]
    offsets = {parent: j[2] for parent, j in zip(links, JACO_JOINTS)}
    masses = {"jaco_link0": JACO_BASE_MASS}
    masses.update({j[1]: j[8] for j in JACO_JOINTS})
    for link in links:
        r = JACO_RADII[link]
        o = offsets.get(link, (0.0, 0.0, 0.0))
        # The tube runs along the link's joint axis (z) first, then across to the next joint.
        corner = (0.0, 0.0, o[2])
        segs = []
        start = (0.0, 0.0, 0.02) if link == "jaco_link0" else (0.0, 0.0, 0.0)
        if abs(o[2] - start[2]) > 1e-9:
            segs.append((start, corner, r))
        if abs(o[0]) + abs(o[1]) > 1e-9:
            segs.append((corner, o, r))
        rings = [cyl(r + 0.004, 0.022, (0, 0, 0), mat=ring)] if link != "jaco_link0" else [
            cyl(0.07, 0.02, (0, 0, 0.01), mat=ring)]
        collide = [cyl(g.dims[0], g.dims[1], g.xyz) for g in rings]
        m = shell_link(robot, link, masses[link], segs, [], shell, extra_visuals=rings, extra_collisions=collide)
        if segs:
            meshes.append(("jaco/%s.obj" % link.replace("jaco_", ""), m))
    parent = "jaco_link0"
    for name, child, pos, quat, lo, hi, effort, damping, _ in JACO_JOINTS:
        robot.joint(Joint(name, "revolute", parent, child, pos, matrix_rpy(quat_matrix(*quat)), axis=(0, 0, 1),
                          lower=lo, upper=hi, effort=effort, velocity=JOINT_VELOCITY, damping=damping))
        parent = child
    meshes += add_hand(robot, hand_mat, pad_mat)
    return robot, meshes


def add_hand(robot, hand_mat, pad_mat):
    """The palm (link hand, fixed to jaco_link7), the three fingers on their knuckles and the tcp."""
    wrist = Mesh("jaco_wrist")
    wrist.capsule((0, 0, 0.012), (0, 0, 0.06), 0.04)
    palm = Mesh("jaco_palm")
    palm.rounded_box((0.038, 0.042, 0.026), 0.012)
    robot.link(Link(
        "hand", HAND_MASS,
        visuals=[mesh(wrist, mat=hand_mat), mesh(palm, (0, 0, 0.09), mat=hand_mat)],
        collisions=[cyl(0.04, 0.064, (0, 0, 0.032)), box((0.076, 0.084, 0.052), (0, 0, 0.09))]))
    robot.joint(Joint("hand_joint", "fixed", "jaco_link7", "hand", (0, 0, 0), matrix_rpy(quat_matrix(*JACO_HAND_QUAT))))
    finger_meshes = {}
    for name, (x, y) in FINGERS:
        w = FINGER_WIDTH[name]
        if w not in finger_meshes:
            fm = Mesh("jaco_finger_%s" % num(w * 1000))
            fm.rounded_box((w / 2, FINGER_THICK / 2, FINGER_LEN / 2), 0.004)
            finger_meshes[w] = fm
        # Finger frame: z along the finger, inner side (towards the hand's axis) on +y for the
        # thumb and on -y for the others (the knuckle frame is the hand's turned about x).
        tilt = _finger_tilt(y)
        inner = tilt  # local y of the finger's inner side
        pad_len = FINGER_LEN - PAD_FROM
        body = box((w, FINGER_THICK, FINGER_LEN), (0, 0, FINGER_LEN / 2))
        pad = box((w, PAD_THICK, pad_len), (0, inner * (FINGER_THICK + PAD_THICK) / 2, PAD_FROM + pad_len / 2))
        robot.link(Link(name, FINGER_MASS,
                        visuals=[mesh(finger_meshes[w], body.xyz, mat=hand_mat), box(pad.dims, pad.xyz, mat=pad_mat),
                                 cyl(0.008, w + 0.004, (0, 0, 0), (0, math.pi / 2, 0), mat=pad_mat)],
                        collisions=[body, pad]))
        # At q = 0 the finger leans OPEN_TILT outwards; closing turns it towards the hand's axis.
        robot.joint(Joint(name + "_joint", "revolute", "hand", name, (x, y, KNUCKLE_Z), (tilt * OPEN_TILT, 0, 0),
                          axis=(-tilt, 0, 0), lower=0.0, upper=1.51, effort=FINGER_EFFORT[name], velocity=2.0,
                          damping=0.01))
    robot.link(tiny_link("tcp"))
    robot.joint(Joint("tcp_joint", "fixed", "hand", "tcp", (0, 0, GRIP_Z)))
    return [("jaco/wrist.obj", wrist), ("jaco/palm.obj", palm)] + [
        ("jaco/finger_%s.obj" % num(w * 1000), m) for w, m in sorted(finger_meshes.items())]


def jaco_description():
    lines = [
        "# Jaco-like arm with the three-finger hand: the robot description read by"
        " envs/robots/robot_description.h (format: docs/robots.md).",
        "# Generated by tools/make_assets.py.",
        "urdf: jaco.urdf",
        "grasp_frame: tcp",
        "hand:",
        "  root: hand",
        "  fingers:",
    ]
    for name, _ in FINGERS:
        lines.append("    - {link: %s, open: 0, closed: %s}" % (name, num(CLOSED_Q)))
    lines.append("  # The gap (m) between the thumb's and the index's pads at the grasp frame for an opening")
    lines.append("  # (the sum over the fingers of closed - q, rad), all fingers at one angle.")
    lines.append("  gap:")
    for opening, gap in gap_table():
        lines.append("    - [%s, %s]" % (num(opening), num(gap)))
    return "\n".join(lines) + "\n"


def home_tcp(robot):
    """The tcp pose in the base frame at JACO_HOME."""
    joints = {j.child: j for j in robot.joints}
    chain = []
    link = "tcp"
    while link in joints:
        chain.append(joints[link])
        link = joints[link].parent
    pose = Pose()
    home = dict(zip([j[0] for j in JACO_JOINTS], JACO_HOME))
    for j in reversed(chain):
        pose = pose * j.pose()
        if j.kind == "revolute":
            pose = pose * Pose(rpy=(0, 0, home[j.name]))
    return pose


def jaco_assets():
    """({path: Robot}, [(mesh path under meshes/, Mesh)], {path: description text}, {name: tcp Pose
    at zero joints})."""
    robot, meshes = make_jaco()
    p = home_tcp(robot)
    robot.comment = JACO_COMMENT % {
        "knuckle": num(KNUCKLE_Z), "tilt": num(OPEN_TILT), "flen": num(FINGER_LEN), "pad": num(FINGER_LEN - PAD_FROM),
        "grip": num(GRIP_Z), "home": "(%s)" % ", ".join(num(c, 3) for c in JACO_HOME),
        "tcp": "(%s)" % ", ".join(num(c, 4) for c in p.t), "mass": num(robot.total_mass(), 3)}
    return {"robots/jaco.urdf": robot}, meshes, {"robots/jaco.yaml": jaco_description()}, {
        "jaco": robot.zero_poses()["tcp"]}
