"""Geometry for the asset generator: small linear algebra on tuples, rigid poses, fixed number
formatting and triangle meshes (capsule chains, rounded boxes, surfaces of revolution).

Conventions: 3-vectors are tuples, 3x3 matrices tuples of rows; rpy is roll about x, then pitch
about y, then yaw about z, all about fixed axes: R = Rz(yaw) * Ry(pitch) * Rx(roll).
"""

import math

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
