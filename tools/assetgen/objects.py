"""Object pieces shared by the suites: tables on four legs and handle bars on standoffs."""

from assetgen.geometry import HALF_PI
from assetgen.urdf import Link, Robot, box, cyl, static_box_link

# Furniture in muted wood tones (rgba).
WOOD = (0.55, 0.38, 0.22, 1.0)
WOOD_DARK = (0.40, 0.27, 0.15, 1.0)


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

