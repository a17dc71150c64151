#!/usr/bin/env python3
"""Write the synthetic SLAM maps of docs/maps in ROS map_server format.

Two maps as a SLAM run writes them (0.05 m cells; 254 free, 0 occupied,
205 unknown, the ROS map_saver values), with what real ones have: unknown
space outside the walls, walls of uneven thickness, stray free pixels in
the unknown, sensor speckle and furniture:

* slam-arena.pgm + .yaml: an octagonal arena 4.5 m across with nine
  pillars in a 3 x 3 grid (a public robot world's layout), three stray
  free pixels outside it; PGM, as ROS 1 map_saver writes it.
* slam-office.png + .yaml: six rooms off a corridor, doors 0.9 m wide,
  walls 0.1 m thick with a one-pixel gap, a closed closet (its own free
  component), furniture, stray pixels; PNG, as Nav2's map_saver writes it
  with `--fmt png`.

Standard library only; deterministic (a fixed seed). Run from anywhere:
`python3 docs/maps/make_slam_maps.py`.
"""

import math
import os
import random
import struct
import zlib

FREE, OCC, UNKNOWN = 254, 0, 205
RES = 0.05
HERE = os.path.dirname(os.path.abspath(__file__))


def yaml(name, image, origin):
    with open(os.path.join(HERE, name), "w") as f:
        f.write(f"image: {image}\n")
        f.write(f"resolution: {RES:.6f}\n")
        f.write(f"origin: [{origin[0]:.6f}, {origin[1]:.6f}, 0.000000]\n")
        f.write("negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")


def write_pgm(name, img):
    h, w = len(img), len(img[0])
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(f"P5\n# CREATOR: make_slam_maps.py {RES:.3f} m/pix\n{w} {h}\n255\n".encode())
        f.write(bytes(v for row in img for v in row))


def write_png(name, img):
    h, w = len(img), len(img[0])
    raw = b"".join(b"\x00" + bytes(row) for row in img)

    def chunk(kind, data):
        c = struct.pack(">I", len(data)) + kind + data
        return c + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(png)


def speckle(img, rng, n, value, where):
    h, w = len(img), len(img[0])
    done = 0
    while done < n:
        r, c = rng.randrange(h), rng.randrange(w)
        if where(img[r][c]):
            img[r][c] = value
            done += 1


def arena():
    rng = random.Random(26)
    n = 100  # 5 m of image, the arena 4.5 m across
    img = [[UNKNOWN] * n for _ in range(n)]
    cx = cy = (n - 1) / 2
    R = 45.0  # pixels: the octagon's inner radius
    for r in range(n):
        for c in range(n):
            x, y = c - cx, r - cy
            # the octagon: |x|, |y| and |x| + |y| (scaled) bounded
            d = max(abs(x), abs(y), (abs(x) + abs(y)) / math.sqrt(2))
            if d <= R - 2:
                img[r][c] = FREE
            elif d <= R + rng.choice([0, 0.5, 1]):
                img[r][c] = OCC
    # nine pillars of radius 0.15 m, 1.1 m apart
    for i in (-1, 0, 1):
        for j in (-1, 0, 1):
            px, py = cx + i * 22, cy + j * 22
            for r in range(n):
                for c in range(n):
                    if (c - px) ** 2 + (r - py) ** 2 <= 3.2**2:
                        img[r][c] = OCC
    # three stray free pixels in the unknown outside, sensor speckle inside
    for r, c in [(2, 3), (5, 95), (96, 50)]:
        img[r][c] = FREE
    speckle(img, rng, 12, UNKNOWN, lambda v: v == FREE)
    write_pgm("slam-arena.pgm", img)
    yaml("slam-arena.yaml", "slam-arena.pgm", (-2.5, -2.5))


def office():
    rng = random.Random(27)
    w, h = 260, 180  # 13 m x 9 m
    img = [[UNKNOWN] * w for _ in range(h)]

    def rect(r0, r1, c0, c1, v):
        for r in range(max(r0, 0), min(r1, h)):
            for c in range(max(c0, 0), min(c1, w)):
                img[r][c] = v

    # the building: outer walls 2-3 px, free inside
    rect(8, 172, 8, 252, OCC)
    rect(10, 170, 10, 250, FREE)
    # a corridor along the middle (rows 80-112, 1.6 m), rooms above and below
    for c0 in (90, 170):  # room walls across, 2 px
        rect(10, 80, c0, c0 + 2, OCC)
        rect(112, 170, c0, c0 + 2, OCC)
    rect(78, 80, 10, 250, OCC)  # the corridor's walls, 2 px
    rect(112, 114, 10, 250, OCC)
    # doors 0.9 m (18 px) from the rooms into the corridor
    for c0 in (30, 120, 200):
        rect(78, 80, c0, c0 + 18, FREE)
    for c0 in (40, 200):
        rect(112, 114, c0, c0 + 18, FREE)
    # a one-pixel gap in the wall of the upper middle room: free space is
    # connected through it, any inflation closes it
    rect(112, 114, 130, 131, FREE)
    # a closet with no door: a closed room, its own component of free space
    rect(148, 170, 10, 40, OCC)
    rect(150, 170, 10, 38, FREE)
    # furniture: tables and a cupboard
    rect(20, 40, 20, 60, OCC)
    rect(130, 150, 190, 230, OCC)
    rect(150, 168, 100, 104, OCC)
    # sensor speckle in free space, stray free pixels in the unknown
    speckle(img, rng, 40, UNKNOWN, lambda v: v == FREE)
    speckle(img, rng, 10, OCC, lambda v: v == FREE)
    for r, c in [(2, 2), (3, 100), (176, 255), (100, 3)]:
        img[r][c] = FREE
    write_png("slam-office.png", img)
    yaml("slam-office.yaml", "slam-office.png", (-1.0, -3.25))


if __name__ == "__main__":
    arena()
    office()
