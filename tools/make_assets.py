#!/usr/bin/python3
"""Generates every file under assets/: the robots' and objects' URDFs and the OBJ meshes they use.

Run from anywhere:   /usr/bin/python3 tools/make_assets.py [--check]

Standard library only. The output is deterministic (fixed number formatting, fixed order, no
time stamps): running it twice gives identical files, and `--check` exits non-zero when a file
under assets/ differs from what the generator would write (for CI and tests).

Everything here is authored by the project: primitive boxes, cylinders and spheres, and meshes
built by the functions below (capsule chains for link shells, rounded boxes, surfaces of
revolution). The robots' kinematic parameters (joint origins, axes, limits, efforts, masses,
centres of mass) are the published facts of the Rethink Sawyer and the Franka Emika Panda; see
docs/assets.md for the list and the sources.

Conventions (other code relies on them):
  * URDF rpy is roll about x, then pitch about y, then yaw about z, all about fixed axes:
    R = Rz(yaw) * Ry(pitch) * Rx(roll).
  * Mesh file names are relative to the URDF (../meshes/...), never package://.
  * Every link has an <inertial> with positive mass and a diagonal inertia (origin xyz only).
"""

import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ASSETS = os.path.join(ROOT, "assets")

PI = math.pi
HALF_PI = PI / 2

# ------------------------------------------------------------------------------------------
# Small linear algebra (3-vectors as tuples, 3x3 matrices as tuples of rows)


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return scale(a, 1.0 / n)


def mat_mul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def mat_vec(m, v):
    return tuple(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] for i in range(3))


def transpose(m):
    return tuple(tuple(m[j][i] for j in range(3)) for i in range(3))


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return ((1, 0, 0), (0, c, -s), (0, s, c))


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return ((c, 0, s), (0, 1, 0), (-s, 0, c))


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return ((c, -s, 0), (s, c, 0), (0, 0, 1))


def rpy_matrix(rpy):
    return mat_mul(rot_z(rpy[2]), mat_mul(rot_y(rpy[1]), rot_x(rpy[0])))


def matrix_rpy(m):
    """Inverse of rpy_matrix (pitch in [-pi/2, pi/2])."""
    pitch = math.asin(max(-1.0, min(1.0, -m[2][0])))
    if abs(m[2][0]) < 1 - 1e-9:
        roll = math.atan2(m[2][1], m[2][2])
        yaw = math.atan2(m[1][0], m[0][0])
    else:  # gimbal lock: put everything in yaw
        roll = 0.0
        yaw = math.atan2(-m[0][1], m[1][1])
    return (roll, pitch, yaw)


def z_to(direction):
    """rpy of a frame whose z axis points along `direction` (for cylinders along a segment)."""
    w = unit(direction)
    helper = (1.0, 0.0, 0.0) if abs(w[0]) < 0.9 else (0.0, 1.0, 0.0)
    u = unit(cross(helper, w))
    v = cross(w, u)
    m = ((u[0], v[0], w[0]), (u[1], v[1], w[1]), (u[2], v[2], w[2]))
    return matrix_rpy(m)


class Pose:
    """Rigid transform: p_parent = R * p_child + t."""

    def __init__(self, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0), rot=None):
        self.t = tuple(float(c) for c in xyz)
        self.R = rot if rot is not None else rpy_matrix(rpy)

    def __mul__(self, other):
        return Pose(add(mat_vec(self.R, other.t), self.t), rot=mat_mul(self.R, other.R))

    def apply(self, p):
        return add(mat_vec(self.R, p), self.t)

    def inverse(self):
        rt = transpose(self.R)
        return Pose(scale(mat_vec(rt, self.t), -1.0), rot=rt)


# ------------------------------------------------------------------------------------------
# Number formatting: fixed precision, no "-0", trailing zeros stripped


def num(x, digits=6):
    s = "%.*f" % (digits, x)
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    if s in ("-0", ""):
        s = "0"
    return s


def vec(v, digits=6):
    return " ".join(num(c, digits) for c in v)


# ------------------------------------------------------------------------------------------
# Meshes


class Mesh:
    """Triangle mesh with one normal per vertex; triangles are wound counter-clockwise seen from
    outside (checked against the vertex normals as they are added)."""

    def __init__(self, name):
        self.name = name
        self.v = []
        self.n = []
        self.f = []

    def vertex(self, p, normal):
        self.v.append(tuple(p))
        self.n.append(unit(normal))
        return len(self.v) - 1

    def tri(self, a, b, c):
        pa, pb, pc = self.v[a], self.v[b], self.v[c]
        g = cross(sub(pb, pa), sub(pc, pa))
        if norm(g) < 1e-14:
            return  # degenerate
        avg = add(add(self.n[a], self.n[b]), self.n[c])
        if dot(g, avg) < 0:
            b, c = c, b
        self.f.append((a, b, c))

    def quad(self, a, b, c, d):
        self.tri(a, b, c)
        self.tri(a, c, d)

    def grid(self, rows, closed_columns=True):
        """Connects rows of vertex indices (all rows equally long) into a band of quads."""
        for r in range(len(rows) - 1):
            top, bottom = rows[r], rows[r + 1]
            cols = len(top) if closed_columns else len(top) - 1
            for i in range(cols):
                j = (i + 1) % len(top)
                self.quad(top[i], bottom[i], bottom[j], top[j])

    def capsule(self, a, b, r, segments=12, rings=3):
        """Closed capsule from point a to point b (radius r): 4 * rings * segments triangles."""
        w = unit(sub(b, a))
        helper = (1.0, 0.0, 0.0) if abs(w[0]) < 0.9 else (0.0, 1.0, 0.0)
        u = unit(cross(helper, w))
        v = cross(w, u)
        rows = []
        pole_b = self.vertex(add(b, scale(w, r)), w)
        lat = []
        for j in range(1, rings + 1):  # hemisphere around b, pole to equator
            lat.append((b, HALF_PI * j / rings))
        for j in range(0, rings):  # hemisphere around a, equator towards the pole
            lat.append((a, HALF_PI + HALF_PI * j / rings))
        for center, theta in lat:
            row = []
            for i in range(segments):
                phi = 2 * PI * i / segments
                d = add(scale(add(scale(u, math.cos(phi)), scale(v, math.sin(phi))), math.sin(theta)),
                        scale(w, math.cos(theta)))
                row.append(self.vertex(add(center, scale(d, r)), d))
            rows.append(row)
        pole_a = self.vertex(sub(a, scale(w, r)), scale(w, -1.0))
        for i in range(segments):
            j = (i + 1) % segments
            self.tri(pole_b, rows[0][i], rows[0][j])
            self.tri(pole_a, rows[-1][j], rows[-1][i])
        self.grid(rows)

    def rounded_box(self, half, r, center=(0.0, 0.0, 0.0), per_quadrant=2, rings=2):
        """Box of half extents `half` with edges and corners rounded by radius r."""
        inner = (half[0] - r, half[1] - r, half[2] - r)
        assert min(inner) >= 0
        signs = ((1, 1), (-1, 1), (-1, -1), (1, -1))
        columns = []  # (phi, sx, sy)
        for q, (sx, sy) in enumerate(signs):
            for k in range(per_quadrant + 1):
                columns.append((HALF_PI * (q + k / per_quadrant), sx, sy))
        rows_spec = [(HALF_PI * j / rings, 1) for j in range(rings + 1)]
        rows_spec += [(HALF_PI + HALF_PI * j / rings, -1) for j in range(rings + 1)]
        rows = []
        for theta, sz in rows_spec:
            row = []
            for phi, sx, sy in columns:
                d = (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))
                if abs(d[0]) < 1e-12:
                    d = (0.0, d[1], d[2])
                if abs(d[1]) < 1e-12:
                    d = (d[0], 0.0, d[2])
                p = (center[0] + sx * inner[0] + r * d[0], center[1] + sy * inner[1] + r * d[1],
                     center[2] + sz * inner[2] + r * d[2])
                row.append(self.vertex(p, d))
            rows.append(row)
        self.grid(rows)
        # flat top and bottom faces between the four quadrant corners
        top = [rows[0][q * (per_quadrant + 1)] for q in range(4)]
        bottom = [rows[-1][q * (per_quadrant + 1)] for q in range(4)]
        self.quad(*top)
        self.quad(*bottom)

    def lathe(self, profile, segments=24):
        """Surface of revolution about z of a profile [(radius, z), ...] from bottom to top.
        Each profile segment gets its own ring of vertices (sharp creases between segments)."""
        for (r0, z0), (r1, z1) in zip(profile[:-1], profile[1:]):
            dr, dz = r1 - r0, z1 - z0
            ln = math.hypot(dr, dz)
            nr, nz = dz / ln, -dr / ln  # outward normal in the (r, z) plane
            ring0, ring1 = [], []
            for i in range(segments):
                phi = 2 * PI * i / segments
                c, s = math.cos(phi), math.sin(phi)
                normal = (nr * c, nr * s, nz)
                ring0.append(self.vertex((r0 * c, r0 * s, z0), normal))
                ring1.append(self.vertex((r1 * c, r1 * s, z1), normal))
            self.grid([ring1, ring0])

    def triangle_count(self):
        return len(self.f)

    def signed_volume(self):
        vol = 0.0
        for a, b, c in self.f:
            vol += dot(self.v[a], cross(self.v[b], self.v[c])) / 6.0
        return vol

    def obj_text(self):
        lines = ["# Generated by tools/make_assets.py; do not edit by hand.",
                 "# %s: %d vertices, %d triangles, meters." % (self.name, len(self.v), len(self.f)),
                 "o %s" % self.name]
        for p in self.v:
            lines.append("v %s" % vec(p, 5))
        for n in self.n:
            lines.append("vn %s" % vec(n, 4))
        for a, b, c in self.f:
            lines.append("f %d//%d %d//%d %d//%d" % (a + 1, a + 1, b + 1, b + 1, c + 1, c + 1))
        return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------------------
# URDF model


class Geom:
    def __init__(self, kind, dims, xyz=(0, 0, 0), rpy=(0, 0, 0), mat=None, mesh=None):
        self.kind = kind  # box, cylinder, sphere, mesh
        self.dims = dims  # box: (x, y, z); cylinder: (radius, length); sphere: (radius,)
        self.xyz = xyz
        self.rpy = rpy
        self.mat = mat
        self.mesh = mesh  # Mesh object (kind == mesh) ...
        self.filename = None  # ... and its file name relative to the URDF, set on writing

    def xml(self, tag, indent):
        pad = " " * indent
        out = [pad + "<%s>" % tag,
               pad + '  <origin xyz="%s" rpy="%s"/>' % (vec(self.xyz), vec(self.rpy))]
        if self.kind == "box":
            g = '<box size="%s"/>' % vec(self.dims)
        elif self.kind == "cylinder":
            g = '<cylinder radius="%s" length="%s"/>' % (num(self.dims[0]), num(self.dims[1]))
        elif self.kind == "sphere":
            g = '<sphere radius="%s"/>' % num(self.dims[0])
        else:
            g = '<mesh filename="%s"/>' % self.filename
        out.append(pad + "  <geometry>" + g + "</geometry>")
        if tag == "visual" and self.mat:
            out.append(pad + '  <material name="%s"/>' % self.mat)
        out.append(pad + "</%s>" % tag)
        return out

    def volume(self):
        if self.kind == "box":
            return self.dims[0] * self.dims[1] * self.dims[2]
        if self.kind == "cylinder":
            return PI * self.dims[0] ** 2 * self.dims[1]
        if self.kind == "sphere":
            return 4.0 / 3.0 * PI * self.dims[0] ** 3
        return 0.0

    def local_inertia(self, m):
        """Principal moments of a solid element of mass m about its own centre, own axes."""
        if self.kind == "box":
            x, y, z = self.dims
            return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)
        if self.kind == "cylinder":
            r, h = self.dims
            a = m * (3 * r * r + h * h) / 12
            return (a, a, m * r * r / 2)
        if self.kind == "sphere":
            a = 0.4 * m * self.dims[0] ** 2
            return (a, a, a)
        raise ValueError("no inertia for meshes")


def box(size, xyz=(0, 0, 0), rpy=(0, 0, 0), mat=None):
    return Geom("box", tuple(size), xyz, rpy, mat)


def cyl(radius, length, xyz=(0, 0, 0), rpy=(0, 0, 0), mat=None):
    return Geom("cylinder", (radius, length), xyz, rpy, mat)


def sphere(radius, xyz=(0, 0, 0), mat=None):
    return Geom("sphere", (radius,), xyz, (0, 0, 0), mat)


def mesh(m, xyz=(0, 0, 0), rpy=(0, 0, 0), mat=None):
    return Geom("mesh", None, xyz, rpy, mat, mesh=m)


def composite_inertia(parts, mass):
    """Mass `mass` spread over primitive `parts` by volume: (com, diagonal inertia about the com
    along the link axes; products of inertia dropped)."""
    vols = [p.volume() for p in parts]
    total = sum(vols)
    com = (0.0, 0.0, 0.0)
    for p, v in zip(parts, vols):
        com = add(com, scale(p.xyz, mass * v / total))
    com = scale(com, 1.0 / mass)
    inertia = [0.0, 0.0, 0.0]
    for p, v in zip(parts, vols):
        m = mass * v / total
        r = rpy_matrix(p.rpy)
        local = p.local_inertia(m)
        # rotate the local diagonal tensor into link axes, keep the diagonal
        for i in range(3):
            inertia[i] += sum(r[i][k] ** 2 * local[k] for k in range(3))
        d = sub(p.xyz, com)
        inertia[0] += m * (d[1] ** 2 + d[2] ** 2)
        inertia[1] += m * (d[0] ** 2 + d[2] ** 2)
        inertia[2] += m * (d[0] ** 2 + d[1] ** 2)
    return com, tuple(inertia)


class Link:
    def __init__(self, name, mass, visuals=(), collisions=(), com=None, inertia=None, mass_parts=None):
        self.name = name
        self.mass = mass
        self.visuals = list(visuals)
        self.collisions = list(collisions)
        if com is None or inertia is None:
            parts = mass_parts if mass_parts is not None else [g for g in self.collisions if g.kind != "mesh"]
            c, i = composite_inertia(parts, mass)
            com = c if com is None else com
            inertia = i if inertia is None else inertia
        self.com = com
        self.inertia = inertia


class Joint:
    def __init__(self, name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, lower=None,
                 upper=None, effort=None, velocity=None, damping=None, friction=None):
        self.name, self.kind, self.parent, self.child = name, kind, parent, child
        self.xyz, self.rpy, self.axis = xyz, rpy, axis
        self.lower, self.upper, self.effort, self.velocity = lower, upper, effort, velocity
        self.damping, self.friction = damping, friction

    def pose(self):
        return Pose(self.xyz, self.rpy)


class Robot:
    def __init__(self, name, comment):
        self.name = name
        self.comment = comment
        self.materials = []  # (name, rgba), in order of first use
        self.links = []
        self.joints = []

    def material(self, name, rgba):
        for n, c in self.materials:
            if n == name:
                assert c == rgba, name
                return name
        self.materials.append((name, rgba))
        return name

    def link(self, link):
        self.links.append(link)
        return link

    def joint(self, joint):
        self.joints.append(joint)
        return joint

    def find_link(self, name):
        for l in self.links:
            if l.name == name:
                return l
        raise KeyError(name)

    def zero_poses(self):
        """Pose of every link frame in the root frame with all joints at zero."""
        poses = {self.links[0].name: Pose()}
        pending = list(self.joints)
        while pending:
            rest = []
            for j in pending:
                if j.parent in poses:
                    poses[j.child] = poses[j.parent] * j.pose()
                else:
                    rest.append(j)
            assert len(rest) < len(pending), "joint tree is not connected"
            pending = rest
        return poses

    def total_mass(self):
        return sum(l.mass for l in self.links)

    def xml(self, mesh_names):
        out = ['<?xml version="1.0"?>', "<!-- Generated by tools/make_assets.py; do not edit by hand. -->"]
        out.append("<!--")
        for line in self.comment.strip("\n").split("\n"):
            out.append(("  " + line).rstrip())
        out.append("-->")
        out.append('<robot name="%s">' % self.name)
        for name, rgba in self.materials:
            out.append('  <material name="%s"><color rgba="%s"/></material>' % (name, vec(rgba, 3)))
        for l in self.links:
            out.append('  <link name="%s">' % l.name)
            out.append("    <inertial>")
            out.append('      <origin xyz="%s" rpy="0 0 0"/>' % vec(l.com))
            out.append('      <mass value="%s"/>' % num(l.mass))
            out.append('      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>' %
                       (num(l.inertia[0], 9), num(l.inertia[1], 9), num(l.inertia[2], 9)))
            out.append("    </inertial>")
            for g in l.visuals:
                if g.kind == "mesh":
                    g.filename = mesh_names[id(g.mesh)]
                out += g.xml("visual", 4)
            for g in l.collisions:
                if g.kind == "mesh":
                    g.filename = mesh_names[id(g.mesh)]
                out += g.xml("collision", 4)
            out.append("  </link>")
        for j in self.joints:
            out.append('  <joint name="%s" type="%s">' % (j.name, j.kind))
            out.append('    <parent link="%s"/>' % j.parent)
            out.append('    <child link="%s"/>' % j.child)
            out.append('    <origin xyz="%s" rpy="%s"/>' % (vec(j.xyz), vec(j.rpy)))
            if j.kind != "fixed":
                out.append('    <axis xyz="%s"/>' % vec(j.axis))
                out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>' %
                           (num(j.lower), num(j.upper), num(j.effort), num(j.velocity)))
                if j.damping is not None or j.friction is not None:
                    out.append('    <dynamics damping="%s" friction="%s"/>' %
                               (num(j.damping or 0), num(j.friction or 0)))
            out.append("  </joint>")
        out.append("</robot>")
        return "\n".join(out) + "\n"


# ------------------------------------------------------------------------------------------
# Colors (rgba). Robot arms grey/white with dark joints, the gripper blue with black pads,
# objects bright and distinct, furniture in muted wood and cream tones.

SAWYER_SHELL = (0.70, 0.71, 0.74, 1.0)
PANDA_SHELL = (0.92, 0.92, 0.93, 1.0)
JOINT_DARK = (0.16, 0.16, 0.18, 1.0)
GRIPPER_BLUE = (0.10, 0.22, 0.62, 1.0)
PAD_BLACK = (0.04, 0.04, 0.05, 1.0)
WOOD = (0.55, 0.38, 0.22, 1.0)
WOOD_DARK = (0.40, 0.27, 0.15, 1.0)
CUBE_RED = (0.90, 0.10, 0.10, 1.0)
DRAWER_GREEN = (0.16, 0.55, 0.32, 1.0)
DRAWER_LIGHT = (0.45, 0.78, 0.45, 1.0)
HANDLE_YELLOW = (0.98, 0.80, 0.10, 1.0)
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


def tiny_link(name):
    """A frame-only link (tcp, right_hand, panda_link8): tiny mass, no geometry."""
    return Link(name, 0.001, com=(0.0, 0.0, 0.0), inertia=(1e-7, 1e-7, 1e-7))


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
# Objects


def static_box_link(robot, name, boxes, mass):
    """A link from a list of (geom, material) boxes, every box both visual and collision."""
    visuals = [box(g.dims, g.xyz, g.rpy, mat=mat) for g, mat in boxes]
    collisions = [box(g.dims, g.xyz, g.rpy) for g, mat in boxes]
    robot.link(Link(name, mass, visuals, collisions))


def make_table(name, top, thickness, leg_bottom, leg, comment):
    robot = Robot(name, comment)
    wood = robot.material("wood", WOOD)
    dark = robot.material("wood_dark", WOOD_DARK)
    parts = [(box((top[0], top[1], thickness), (0, 0, -thickness / 2)), wood)]
    leg_len = -leg_bottom - thickness
    for sx in (-1, 1):
        for sy in (-1, 1):
            parts.append((box((leg, leg, leg_len), (sx * (top[0] / 2 - leg), sy * (top[1] / 2 - leg),
                                                    -thickness - leg_len / 2)), dark))
    static_box_link(robot, "table", parts, 20.0)
    return robot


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


def handle_bar(robot, name, length, radius, standoff, axis, mat, mass):
    """A handle link: a bar (cylinder) of `length` along `axis` ('x' or 'z') at the link origin, on
    two standoffs reaching `standoff` m towards +y (towards the door or drawer front)."""
    if axis == "x":
        rpy = (0, HALF_PI, 0)
        ends = [(-(length / 2 - 0.006), 0, 0), ((length / 2 - 0.006), 0, 0)]
        bar_box = (length, 2 * radius, 2 * radius)
    else:
        rpy = (0, 0, 0)
        ends = [(0, 0, -(length / 2 - 0.006)), (0, 0, (length / 2 - 0.006))]
        bar_box = (2 * radius, 2 * radius, length)
    visuals = [cyl(radius, length, (0, 0, 0), rpy, mat=mat)]
    collisions = [box(bar_box, (0, 0, 0))]
    for e in ends:
        p = (e[0], standoff / 2, e[2])
        visuals.append(box((0.012, standoff, 0.012), p, mat=mat))
        collisions.append(box((0.012, standoff, 0.012), p))
    robot.link(Link(name, mass, visuals, collisions))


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


# ------------------------------------------------------------------------------------------
# Writing


def build():
    """Returns {relative path: file text} for every file under assets/, plus a summary."""
    files = {}
    summary = {}
    gmeshes = gripper_meshes()
    mesh_files = [("gripper/palm.obj", gmeshes[0]), ("gripper/finger.obj", gmeshes[1])]

    sawyer, sawyer_meshes = make_sawyer(gmeshes)
    panda, panda_meshes = make_panda(gmeshes)
    gripper = make_gripper(gmeshes)
    kettle, kettle_mesh = make_kettle()
    mesh_files += sawyer_meshes + panda_meshes + [("objects/kettle_body.obj", kettle_mesh)]

    for rel, m in mesh_files:
        files["meshes/" + rel] = m.obj_text()
        assert m.signed_volume() > 0, rel

    def tcp_text(robot):
        p = robot.zero_poses()["tcp"]
        return "(%s)" % ", ".join(num(c, 4) for c in p.t)

    sawyer.comment = SAWYER_COMMENT % {"tcp": tcp_text(sawyer), "mass": num(sawyer.total_mass(), 3)}
    panda.comment = PANDA_COMMENT % {"tcp": tcp_text(panda), "mass": num(panda.total_mass(), 3)}
    gripper.comment = GRIPPER_COMMENT % {"mass": num(gripper.total_mass(), 3)}

    urdfs = {
        "robots/sawyer.urdf": sawyer,
        "robots/panda.urdf": panda,
        "robots/gripper.urdf": gripper,
        "objects/table_metaworld.urdf": make_table("table_metaworld", (1.0, 0.8), 0.04, -0.75, 0.05, """\
Meta-World-style table (static).
Frame: origin at the centre of the top surface, z up. Top 1.0 (x) x 0.8 (y) x 0.04; four legs
  0.05 x 0.05 down to z -0.75 (the floor)."""),
        "objects/table_robosuite.urdf": make_table("table_robosuite", (0.8, 0.8), 0.05, -0.8, 0.05, """\
RoboSuite-style table (static).
Frame: origin at the centre of the top surface, z up. Top 0.8 (x) x 0.8 (y) x 0.05; four legs
  0.05 x 0.05 down to z -0.8 (the floor)."""),
        "objects/cube.urdf": make_cube(),
        "objects/drawer.urdf": make_drawer(),
        "objects/kitchen_counter.urdf": make_counter(),
        "objects/kitchen_burners.urdf": make_burners(),
        "objects/kitchen_light.urdf": make_light(),
        "objects/kitchen_slide_cabinet.urdf": make_slide_cabinet(),
        "objects/kitchen_hinge_cabinet.urdf": make_hinge_cabinet(),
        "objects/kitchen_microwave.urdf": make_microwave(),
        "objects/kitchen_kettle.urdf": kettle,
    }
    from make_assets_metaworld import metaworld_objects  # the Meta-World-style task objects
    urdfs.update(metaworld_objects())
    names = {}
    for rel, m in mesh_files:
        names[id(m)] = "../meshes/" + rel
    for rel, robot in urdfs.items():
        files[rel] = robot.xml(names)
        tris = 0
        for l in robot.links:
            for g in l.visuals:
                if g.kind == "mesh":
                    tris += g.mesh.triangle_count()
        summary[rel] = (robot.total_mass(), sum(1 for j in robot.joints if j.kind != "fixed"), tris)
    files["robots/sawyer.yaml"] = robot_description(sawyer, "sawyer.urdf", "Sawyer-like arm with the two-finger gripper")
    files["robots/panda.yaml"] = robot_description(panda, "panda.urdf", "Panda-like arm with the two-finger gripper")
    summary["_tcp"] = {"sawyer": robot_tcp(sawyer), "panda": robot_tcp(panda)}
    return files, summary


def robot_tcp(robot):
    p = robot.zero_poses()["tcp"]
    return p


def main(argv):
    check = "--check" in argv
    files, summary = build()
    stale = []
    for rel in sorted(files):
        path = os.path.join(ASSETS, rel)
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
    for d, _, fs in os.walk(ASSETS):
        for fn in fs:
            rel = os.path.relpath(os.path.join(d, fn), ASSETS).replace(os.sep, "/")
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
