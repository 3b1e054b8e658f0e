"""The robots: the two-finger gripper, the Sawyer-like and the Panda-like arms (URDFs, their link
shell meshes) and the robot description files that envs/robots/robot_description.h reads.

The kinematic parameters (joint origins, axes, limits, efforts, masses, centres of mass) are the
published facts of the Rethink Sawyer and the Franka Emika Panda (docs/assets.md).
"""

from assetgen.geometry import HALF_PI, PI, Mesh, Pose, add, norm, num, scale, sub, z_to
from assetgen.urdf import Joint, Link, Robot, box, composite_inertia, cyl, mesh, sphere, tiny_link

# Colors (rgba): arms grey/white with dark joints, the gripper blue with black pads.
SAWYER_SHELL = (0.70, 0.71, 0.74, 1.0)
PANDA_SHELL = (0.92, 0.92, 0.93, 1.0)
JOINT_DARK = (0.16, 0.16, 0.18, 1.0)
GRIPPER_BLUE = (0.10, 0.22, 0.62, 1.0)
PAD_BLACK = (0.04, 0.04, 0.05, 1.0)


# ------------------------------------------------------------------------------------------
# Gripper (shared by both arms and by gripper.urdf)

FINGER_Z = 0.0584      # finger joint origins above the palm frame (Panda hand)
TCP_Z = 0.1034         # tool centre point between the pads (Panda hand)
FINGER_TRAVEL = 0.04   # m per finger
FINGER_LEN = 0.056
FINGER_WIDTH = 0.02    # along the palm's x
FINGER_THICK = 0.014   # finger body, along y
PAD_THICK = 0.004
PAD_Z0 = 0.030         # pad from this height (finger frame) to the fingertip
PALM_HALF = (0.025, 0.075, 0.0242)
PALM_Z = 0.0342        # palm box centre (palm spans z 0.01 .. 0.0584)


def gripper_meshes():
    palm = Mesh("gripper_palm")
    palm.rounded_box(PALM_HALF, 0.01)
    finger = Mesh("gripper_finger")
    finger.rounded_box((FINGER_WIDTH / 2, FINGER_THICK / 2, FINGER_LEN / 2), 0.003)
    return palm, finger


def add_gripper(robot, parent, xyz, rpy, meshes, mount_joint="gripper_mount_joint"):
    """Adds gripper_base (fixed to `parent` unless parent is None), the fingers and the tcp."""
    palm_mesh, finger_mesh = meshes
    blue = robot.material("gripper_blue", GRIPPER_BLUE)
    black = robot.material("pad_black", PAD_BLACK)
    palm_box = box((2 * PALM_HALF[0], 2 * PALM_HALF[1], 2 * PALM_HALF[2]), (0, 0, PALM_Z))
    flange = cyl(0.035, 0.01, (0, 0, 0.005))
    robot.link(Link(
        "gripper_base", 0.73,
        visuals=[cyl(0.035, 0.01, (0, 0, 0.005), mat=blue), mesh(palm_mesh, (0, 0, PALM_Z), mat=blue)],
        collisions=[palm_box, flange]))
    if parent is not None:
        robot.joint(Joint(mount_joint, "fixed", parent, "gripper_base", xyz, rpy))
    for side, sign in (("left", 1.0), ("right", -1.0)):
        body_y = sign * (PAD_THICK + FINGER_THICK / 2)
        pad_len = FINGER_LEN - PAD_Z0
        body = box((FINGER_WIDTH, FINGER_THICK, FINGER_LEN), (0, body_y, FINGER_LEN / 2))
        pad = box((FINGER_WIDTH, PAD_THICK, pad_len), (0, sign * PAD_THICK / 2, PAD_Z0 + pad_len / 2))
        robot.link(Link(
            side + "_finger", 0.02,
            visuals=[mesh(finger_mesh, body.xyz, mat=blue),
                     box(pad.dims, pad.xyz, mat=black)],
            collisions=[body, pad]))
        robot.joint(Joint(side + "_finger_joint", "prismatic", "gripper_base", side + "_finger",
                          (0, 0, FINGER_Z), (0, 0, 0), axis=(0, sign, 0), lower=0.0, upper=FINGER_TRAVEL,
                          effort=70.0, velocity=0.2))
    robot.link(tiny_link("tcp"))
    robot.joint(Joint("tcp_joint", "fixed", "gripper_base", "tcp", (0, 0, TCP_Z)))


GRIPPER_FRAMES = """\
Gripper (two-finger parallel gripper, Panda-hand-like):
  gripper_base: palm frame at the mounting flange; z = approach direction (out of the palm
    towards the fingertips), fingers move along y.
  left_finger_joint (prismatic, axis +y) and right_finger_joint (prismatic, axis -y): origins at
    z 0.0584; range 0 .. 0.04 m per finger, 0 = closed (pads touching at y = 0),
    0.04 = fully open (8 cm between the pads); effort 70 N.
  Pads: flat boxes 0.02 (x) x 0.004 (y) x 0.026 (z), inner faces at y = +/- q, z 0.0884 .. 0.1144.
  tcp: fixed at z 0.1034 (between the pads), same orientation as gripper_base, no geometry."""


# ------------------------------------------------------------------------------------------
# Arm link shells: capsule chains in the link frame, dark joint housings, primitive collisions


def shell_link(robot, name, mass, segments, housings, shell_mat, com=None, inertia=None, extra_visuals=(),
               extra_collisions=(), segs_per_capsule=12):
    """segments: [(a, b, radius)] in the link frame; housings: [(z_offset, radius, length)]
    cylinders along the link's z axis (its joint axis). Collision: a cylinder per segment plus
    spheres at the segment ends; housings collide as cylinders."""
    m = Mesh(name if name.startswith(robot.name) else robot.name + "_" + name)
    for a, b, r in segments:
        m.capsule(a, b, r, segments=segs_per_capsule)
    dark = robot.material("joint_dark", JOINT_DARK)
    visuals = [mesh(m, mat=shell_mat)] if segments else []
    visuals += list(extra_visuals)
    collisions = list(extra_collisions)
    mass_parts = []
    for z, r, ln in housings:
        visuals.append(cyl(r, ln, (0, 0, z), mat=dark))
        collisions.append(cyl(r, ln, (0, 0, z)))
    ends = []
    for a, b, r in segments:
        d = sub(b, a)
        ln = norm(d)
        mid = scale(add(a, b), 0.5)
        c = cyl(r, ln, mid, z_to(d))
        collisions.append(c)
        mass_parts.append(c)
        for p in (a, b):
            if all(norm(sub(p, q)) > 1e-9 for q in ends):
                ends.append(p)
                collisions.append(sphere(r, p))
    if inertia is None:
        parts = mass_parts or [g for g in collisions if g.kind != "mesh"]
        _, inertia = composite_inertia(parts, mass)
        if com is not None:
            # moments about the given com: shift from the geometric centre (parallel axis)
            gc, _ = composite_inertia(parts, mass)
            d = sub(gc, com)
            inertia = (inertia[0] + mass * (d[1] ** 2 + d[2] ** 2), inertia[1] + mass * (d[0] ** 2 + d[2] ** 2),
                       inertia[2] + mass * (d[0] ** 2 + d[1] ** 2))
    link = Link(name, mass, visuals, collisions, com=com, inertia=inertia, mass_parts=mass_parts or None)
    robot.link(link)
    return m


# ------------------------------------------------------------------------------------------
# Sawyer

# Rethink Sawyer (sawyer_description): joint origins in the parent link frame, limits, efforts,
# velocities, and the published link masses, centres of mass and inertia diagonals.
SAWYER_JOINTS = [
    # name, parent, child, xyz, rpy, lower, upper, effort, velocity
    ("right_j0", "base", "right_l0", (0, 0, 0.08), (0, 0, 0), -3.0503, 3.0503, 80.0, 1.74),
    ("right_j1", "right_l0", "right_l1", (0.081, 0.05, 0.237), (-HALF_PI, HALF_PI, 0), -3.8095, 2.2736, 80.0, 1.328),
    ("right_j2", "right_l1", "right_l2", (0, -0.14, 0.1425), (HALF_PI, 0, 0), -3.0426, 3.0426, 40.0, 1.957),
    ("right_j3", "right_l2", "right_l3", (0, -0.042, 0.26), (-HALF_PI, 0, 0), -3.0439, 3.0439, 40.0, 1.957),
    ("right_j4", "right_l3", "right_l4", (0, -0.125, -0.1265), (HALF_PI, 0, 0), -2.9761, 2.9761, 9.0, 3.485),
    ("right_j5", "right_l4", "right_l5", (0, 0.031, 0.275), (-HALF_PI, 0, 0), -2.9761, 2.9761, 9.0, 3.485),
    ("right_j6", "right_l5", "right_l6", (0, -0.11, 0.1053), (-HALF_PI, -0.17453, PI), -4.7124, 4.7124, 9.0, 4.545),
]
SAWYER_HAND = ((0, 0, 0.0245), (0, 0, HALF_PI))  # right_l6 -> right_hand (fixed)
SAWYER_INERTIAL = {
    # link: mass, com, (ixx, iyy, izz)
    "base": (2.0687, (-0.0006241, -0.0000280, 0.065404), (0.0067599, 0.0067877, 0.0074031)),
    "right_l0": (5.3213, (0.024366, 0.010969, 0.14363), (0.053314, 0.057902, 0.023659)),
    "right_l1": (4.505, (-0.0030849, -0.026811, 0.092521), (0.022398, 0.014613, 0.017295)),
    "right_l2": (1.745, (-0.00016044, -0.014967, 0.13582), (0.025506, 0.0253, 0.0034179)),
    "right_l3": (2.5097, (-0.0048135, -0.0281, -0.084154), (0.01016, 0.0065685, 0.0069078)),
    "right_l4": (1.1136, (-0.0018844, 0.0069001, 0.1341), (0.013557, 0.013555, 0.0013658)),
    "right_l5": (1.5625, (0.0061133, -0.023697, 0.076416), (0.0047328, 0.0029676, 0.0031762)),
    "right_l6": (0.3292, (-0.0000081, 0.0085838, -0.0049566), (0.00031105, 0.00021549, 0.00035976)),
}
# Shell radius of each link and its joint housing (z offset, radius, length) along the joint axis.
SAWYER_SHELLS = {
    "right_l0": (0.075, [(0.02, 0.085, 0.04)]),
    "right_l1": (0.065, [(0.0, 0.072, 0.12)]),
    "right_l2": (0.060, [(0.0, 0.066, 0.06)]),
    "right_l3": (0.055, [(0.0, 0.062, 0.10)]),
    "right_l4": (0.050, [(0.0, 0.056, 0.05)]),
    "right_l5": (0.045, [(0.0, 0.052, 0.09)]),
    "right_l6": (0.040, [(-0.005, 0.045, 0.04)]),
}

SAWYER_COMMENT = """\
Sawyer-like 7-DoF arm with the project's two-finger gripper.
Frames:
  base: the arm's mounting face (bottom of the base), z up; fixed to the world by the scene
    (no pedestal in this file). At zero joint positions the arm points along +x.
  right_j0 .. right_j6: revolute joints between right_l0 .. right_l6, each about its link's
    z axis, with Rethink Sawyer's published joint origins, limits and efforts.
  right_hand: fixed 0.0245 along right_l6 z (rotated pi/2 about z, as on the Sawyer).
  gripper_base: fixed to right_hand (identity); then the fingers and tcp as below.
At zero joint positions the tcp is at %(tcp)s in the base frame.
Total mass %(mass)s kg.
""" + GRIPPER_FRAMES


def make_sawyer(gmeshes):
    robot = Robot("sawyer", "")
    shell = robot.material("sawyer_shell", SAWYER_SHELL)
    robot.material("joint_dark", JOINT_DARK)
    meshes = []
    base_mesh = Mesh("sawyer_base")
    base_mesh.lathe([(0.0, 0.0), (0.11, 0.0), (0.11, 0.05), (0.098, 0.072), (0.08, 0.08), (0.0, 0.08)], 24)
    meshes.append(("sawyer/base.obj", base_mesh))
    m, com, diag = SAWYER_INERTIAL["base"]
    robot.link(Link("base", m, visuals=[mesh(base_mesh, mat=shell)], collisions=[cyl(0.11, 0.08, (0, 0, 0.04))],
                    com=com, inertia=diag))
    offsets = {j[1]: j[3] for j in SAWYER_JOINTS[1:]}
    offsets["right_l6"] = SAWYER_HAND[0]
    for name, parent, child, xyz, rpy, lo, hi, effort, vel in SAWYER_JOINTS:
        m, com, diag = SAWYER_INERTIAL[child]
        radius, housings = SAWYER_SHELLS[child]
        o = offsets[child]
        # The shell runs along the link's own joint axis (z) first, then across to the next joint.
        corner = (0.0, 0.0, o[2])
        segs = []
        if abs(o[2]) > 1e-9:
            segs.append(((0.0, 0.0, 0.0), corner, radius))
        if norm(sub(o, corner)) > 1e-9:
            segs.append((corner, o, radius))
        shell_mesh = shell_link(robot, child, m, segs, housings, shell, com=com, inertia=diag)
        meshes.append(("sawyer/%s.obj" % child.replace("right_", ""), shell_mesh))
        robot.joint(Joint(name, "revolute", parent, child, xyz, rpy, axis=(0, 0, 1), lower=lo, upper=hi,
                          effort=effort, velocity=vel, damping=0.1))
    robot.link(tiny_link("right_hand"))
    robot.joint(Joint("right_hand_joint", "fixed", "right_l6", "right_hand", *SAWYER_HAND))
    add_gripper(robot, "right_hand", (0, 0, 0), (0, 0, 0), gmeshes)
    return robot, meshes


# ------------------------------------------------------------------------------------------
# Panda

# Franka Emika Panda (franka_description): joint origins, limits, efforts, velocities.
PANDA_JOINTS = [
    ("panda_joint1", "panda_link0", "panda_link1", (0, 0, 0.333), (0, 0, 0), -2.8973, 2.8973, 87.0, 2.175),
    ("panda_joint2", "panda_link1", "panda_link2", (0, 0, 0), (-HALF_PI, 0, 0), -1.7628, 1.7628, 87.0, 2.175),
    ("panda_joint3", "panda_link2", "panda_link3", (0, -0.316, 0), (HALF_PI, 0, 0), -2.8973, 2.8973, 87.0, 2.175),
    ("panda_joint4", "panda_link3", "panda_link4", (0.0825, 0, 0), (HALF_PI, 0, 0), -3.0718, -0.0698, 87.0, 2.175),
    ("panda_joint5", "panda_link4", "panda_link5", (-0.0825, 0.384, 0), (-HALF_PI, 0, 0), -2.8973, 2.8973, 12.0, 2.61),
    ("panda_joint6", "panda_link5", "panda_link6", (0, 0, 0), (HALF_PI, 0, 0), -0.0175, 3.7525, 12.0, 2.61),
    ("panda_joint7", "panda_link6", "panda_link7", (0.088, 0, 0), (HALF_PI, 0, 0), -2.8973, 2.8973, 12.0, 2.61),
]
PANDA_FLANGE = (0, 0, 0.107)       # panda_link7 -> panda_link8 (fixed)
PANDA_HAND_RPY = (0, 0, -PI / 4)   # panda_link8 -> gripper_base (fixed)
# Published (identified) masses and centres of mass of the Panda's links (Gaz et al. 2019, as
# used by franka_description). Inertia diagonals are computed from the shell geometry.
PANDA_INERTIAL = {
    "panda_link0": (0.629769, (-0.041018, -0.00014, 0.049974)),
    "panda_link1": (4.970684, (0.003875, 0.002081, -0.04762)),
    "panda_link2": (0.646926, (-0.003141, -0.02872, 0.003495)),
    "panda_link3": (3.228604, (0.027518, 0.039252, -0.066502)),
    "panda_link4": (3.587895, (-0.05317, 0.104419, 0.027454)),
    "panda_link5": (1.225946, (-0.011953, 0.041065, -0.038437)),
    "panda_link6": (1.666555, (0.060149, -0.014117, -0.010517)),
    "panda_link7": (0.735522, (0.010517, -0.004252, 0.061597)),
}

PANDA_COMMENT = """\
Panda-like 7-DoF arm with the project's two-finger gripper.
Frames:
  panda_link0: base frame at the floor mount, z up; fixed to the world by the scene.
    At zero joint positions the arm stands straight up; the flange points down at x 0.088.
  panda_joint1 .. panda_joint7: revolute joints between panda_link1 .. panda_link7 with Franka's
    published joint origins, limits and efforts.
  panda_link8: flange, fixed 0.107 along panda_link7 z.
  gripper_base: fixed to panda_link8 rotated -pi/4 about z; then the fingers and tcp as below.
At zero joint positions the tcp is at %(tcp)s in the base frame.
Total mass %(mass)s kg.
""" + GRIPPER_FRAMES


def make_panda(gmeshes):
    robot = Robot("panda", "")
    shell = robot.material("panda_shell", PANDA_SHELL)
    robot.material("joint_dark", JOINT_DARK)
    # Zero-configuration world poses of the joint frames, to author the shells in world
    # coordinates (the arm stands upright) and convert them into each link frame.
    world = {"panda_link0": Pose()}
    for name, parent, child, xyz, rpy, *_ in PANDA_JOINTS:
        world[child] = world[parent] * Pose(xyz, rpy)

    def local(link, p):
        return world[link].inverse().apply(p)

    # (link, [(a_world, b_world, radius)], [(z_offset, radius, length)] housings)
    design = {
        "panda_link0": ([((0, 0, 0.06), (0, 0, 0.15), 0.066)], []),
        "panda_link1": ([((0, 0, 0.15), (0, 0, 0.333), 0.062)], [(-0.17, 0.072, 0.045)]),
        "panda_link2": ([((0, 0, 0.333), (0, 0, 0.50), 0.06)], [(0.0, 0.068, 0.13)]),
        "panda_link3": ([((0, 0, 0.50), (0, 0, 0.649), 0.057), ((0, 0, 0.649), (0.0825, 0, 0.649), 0.055)],
                        [(-0.138, 0.066, 0.035)]),
        "panda_link4": ([((0.0825, 0, 0.649), (0.0, 0, 0.76), 0.055)], [(0.0, 0.063, 0.125)]),
        "panda_link5": ([((0, 0, 0.76), (0, 0, 1.033), 0.052)], [(-0.26, 0.06, 0.035)]),
        "panda_link6": ([((0, 0, 1.033), (0.088, 0, 1.033), 0.047)], [(0.0, 0.056, 0.11)]),
        "panda_link7": ([((0.088, 0, 1.033), (0.088, 0, 0.935), 0.042)], [(0.0, 0.049, 0.05)]),
    }
    meshes = []
    for link in ["panda_link0"] + [j[2] for j in PANDA_JOINTS]:
        mass, com = PANDA_INERTIAL[link]
        segs_world, housings = design[link]
        segs = [(local(link, a), local(link, b), r) for a, b, r in segs_world]
        extra_v, extra_c = [], []
        if link == "panda_link0":
            base_mesh = Mesh("panda_base")
            base_mesh.rounded_box((0.12, 0.095, 0.03), 0.025)
            meshes.append(("panda/base.obj", base_mesh))
            extra_v.append(mesh(base_mesh, (-0.03, 0, 0.03), mat=shell))
            extra_c.append(box((0.24, 0.19, 0.06), (-0.03, 0, 0.03)))
        m = shell_link(robot, link, mass, segs, housings, shell, com=com, extra_visuals=extra_v,
                       extra_collisions=extra_c)
        meshes.append(("panda/%s.obj" % link.replace("panda_", ""), m))
    for name, parent, child, xyz, rpy, lo, hi, effort, vel in PANDA_JOINTS:
        robot.joint(Joint(name, "revolute", parent, child, xyz, rpy, axis=(0, 0, 1), lower=lo, upper=hi,
                          effort=effort, velocity=vel, damping=0.1))
    robot.link(tiny_link("panda_link8"))
    robot.joint(Joint("panda_joint8", "fixed", "panda_link7", "panda_link8", PANDA_FLANGE))
    add_gripper(robot, "panda_link8", (0, 0, 0), PANDA_HAND_RPY, gmeshes)
    return robot, meshes


def make_gripper(gmeshes):
    robot = Robot("gripper", "")
    add_gripper(robot, None, None, None, gmeshes)
    return robot


GRIPPER_COMMENT = """\
The project's two-finger gripper alone (root gripper_base, meant to float), identical to the
gripper on sawyer.urdf and panda.urdf.
Total mass %(mass)s kg.
""" + GRIPPER_FRAMES


# ------------------------------------------------------------------------------------------
# Robot descriptions: what envs/robots/robot.h needs beyond the URDF (docs/robots.md)


def robot_description(robot, urdf_name, title):
    """The description file of an arm carrying add_gripper's hand: its URDF, the grasp frame and the
    hand (root link and one entry per finger servo, with the finger joint's open and closed values
    read from the URDF joint)."""
    lines = [
        "# %s: the robot description read by envs/robots/robot_description.h (format: docs/robots.md)." % title,
        "# Generated by tools/make_assets.py.",
        "urdf: %s" % urdf_name,
        "grasp_frame: tcp",
        "hand:",
        "  root: gripper_base",
        "  fingers:",
    ]
    for side in ("left", "right"):
        j = next(j for j in robot.joints if j.child == side + "_finger")
        lines.append("    - {link: %s, open: %s, closed: %s}" % (j.child, num(j.upper), num(j.lower)))
    return "\n".join(lines) + "\n"



def robot_tcp(robot):
    p = robot.zero_poses()["tcp"]
    return p


def robot_assets():
    """The robots' files: ({relative path: Robot} of the URDFs, [(mesh path under meshes/, Mesh)],
    {relative path: text} of the description files, {name: tcp Pose at zero joints})."""
    gmeshes = gripper_meshes()
    mesh_files = [("gripper/palm.obj", gmeshes[0]), ("gripper/finger.obj", gmeshes[1])]
    sawyer, sawyer_meshes = make_sawyer(gmeshes)
    panda, panda_meshes = make_panda(gmeshes)
    gripper = make_gripper(gmeshes)
    mesh_files += sawyer_meshes + panda_meshes

    def tcp_text(robot):
        p = robot.zero_poses()["tcp"]
        return "(%s)" % ", ".join(num(c, 4) for c in p.t)

    sawyer.comment = SAWYER_COMMENT % {"tcp": tcp_text(sawyer), "mass": num(sawyer.total_mass(), 3)}
    panda.comment = PANDA_COMMENT % {"tcp": tcp_text(panda), "mass": num(panda.total_mass(), 3)}
    gripper.comment = GRIPPER_COMMENT % {"mass": num(gripper.total_mass(), 3)}
    urdfs = {"robots/sawyer.urdf": sawyer, "robots/panda.urdf": panda, "robots/gripper.urdf": gripper}
    descriptions = {
        "robots/sawyer.yaml": robot_description(sawyer, "sawyer.urdf", "Sawyer-like arm with the two-finger gripper"),
        "robots/panda.yaml": robot_description(panda, "panda.urdf", "Panda-like arm with the two-finger gripper"),
    }
    return urdfs, mesh_files, descriptions, {"sawyer": robot_tcp(sawyer), "panda": robot_tcp(panda)}
