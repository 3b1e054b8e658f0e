"""The URDF model of the asset generator: geometry elements (box, cylinder, sphere, mesh), links
with their inertia, joints, and the robot (one URDF file) that writes itself as XML.

Every link gets an <inertial> with positive mass and a diagonal inertia (origin xyz only); mesh
file names are relative to the URDF (../meshes/...), never package://.
"""

from assetgen.geometry import PI, Pose, add, num, rpy_matrix, scale, sub, vec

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


def tiny_link(name):
    """A frame-only link (tcp, right_hand, panda_link8): tiny mass, no geometry."""
    return Link(name, 0.001, com=(0.0, 0.0, 0.0), inertia=(1e-7, 1e-7, 1e-7))



def static_box_link(robot, name, boxes, mass):
    """A link from a list of (geom, material) boxes, every box both visual and collision."""
    visuals = [box(g.dims, g.xyz, g.rpy, mat=mat) for g, mat in boxes]
    collisions = [box(g.dims, g.xyz, g.rpy) for g, mat in boxes]
    robot.link(Link(name, mass, visuals, collisions))

