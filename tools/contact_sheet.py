#!/usr/bin/python3
"""Contact sheet of a suite's tasks: one row per task (sorted by id), three columns: the `full`
view, the `no-robot` view and the `full` view with the marker, each the task's first camera after
reset(seed), rendered by `bench render`. With --steps, each view has one column per number of
expert steps run before rendering (`bench render --expert-steps`).

    /usr/bin/python3 tools/contact_sheet.py [--suite metaworld] [--size 160] [--seed 0]
        [--steps 0,14,28] [--bench build/bench/bench] --out docs/metaworld_contact_sheet.png

Standard library only (PNG read and written with zlib); the images are laid out on a white
background with a 4 px gap.
"""

import argparse
import os
import struct
import subprocess
import sys
import tempfile
import zlib


def read_png(path):
    """(width, height, rows of RGB bytes) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s: not a PNG file" % path)
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or color not in (2, 6) or interlace:
                raise ValueError("%s: only 8-bit RGB/RGBA non-interlaced PNGs are read" % path)
            channels = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        rows.append(bytes(line) if channels == 3 else bytes(v for j, v in enumerate(line) if j % 4 != 3))
    return width, height, rows


def write_png(path, width, height, rows):
    """Writes 8-bit RGB rows (bytes of 3 * width each) as a PNG."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + r for r in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--suite", default="metaworld")
    parser.add_argument("--size", type=int, default=160)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--steps", default="0", help="comma-separated expert steps before rendering, one column each")
    parser.add_argument("--bench", default=os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                                        "build", "bench", "bench"))
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    if not os.path.exists(args.bench):
        sys.exit("contact_sheet: no bench executable at %s (build it, or pass --bench)" % args.bench)
    listing = subprocess.run([args.bench, "tasks"], check=True, capture_output=True, text=True).stdout
    tasks = sorted(w.split()[0] for w in listing.splitlines() if w.split() and w.split()[0].startswith(args.suite + "/"))
    if not tasks:
        sys.exit("contact_sheet: no tasks of suite '%s'" % args.suite)
    try:
        steps = [int(v) for v in args.steps.split(",")]
    except ValueError:
        sys.exit("contact_sheet: --steps must be comma-separated integers, got '%s'" % args.steps)
    if any(v < 0 for v in steps):
        sys.exit("contact_sheet: --steps must not be negative, got '%s'" % args.steps)
    columns = [(view, mark, n) for view, mark in (("full", False), ("no-robot", False), ("full", True)) for n in steps]
    gap, size = 4, args.size
    width = len(columns) * size + (len(columns) + 1) * gap
    height = len(tasks) * size + (len(tasks) + 1) * gap
    sheet = [bytearray(b"\xff" * (3 * width)) for _ in range(height)]
    with tempfile.TemporaryDirectory() as tmp:
        for r, task in enumerate(tasks):
            for c, (view, mark, n) in enumerate(columns):
                out = os.path.join(tmp, "%d_%d" % (r, c))
                cmd = [args.bench, "render", "--task", task, "--view", view, "--size", str(size), "--seed",
                       str(args.seed), "--expert-steps", str(n), "--out", out] + (["--mark"] if mark else [])
                subprocess.run(cmd, check=True, capture_output=True)
                files = sorted(f for f in os.listdir(out) if f.endswith(".png"))
                if not files:
                    sys.exit("contact_sheet: bench render wrote no image for %s" % task)
                w, h, rows = read_png(os.path.join(out, files[0]))
                x0, y0 = gap + c * (size + gap), gap + r * (size + gap)
                for y in range(min(h, size)):
                    sheet[y0 + y][3 * x0:3 * (x0 + min(w, size))] = rows[y][:3 * min(w, size)]
    write_png(args.out, width, height, [bytes(r) for r in sheet])
    print("%s: %d tasks x (full, no-robot, full + marker) x expert steps %s, %d px each: %s" % (
        args.out, len(tasks), args.steps, size, ", ".join(tasks)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
