#!/usr/bin/env python3
"""Writes the example textures of scenes/textures/: a brick wall's colour, its height map
and the tangent-space normal map derived from that height (RGB = (n + 1) / 2), 256x256.
Standard library only."""
import math
import os
import struct
import zlib

W = H = 256
here = os.path.dirname(os.path.abspath(__file__))


def write_png(name, pixel):
    rows = b''.join(b'\x00' + bytes(c for x in range(W) for c in pixel(x, y)) for y in range(H))
    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data))
    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', W, H, 8, 2, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(rows, 9)) + chunk(b'IEND', b'')
    open(os.path.join(here, name), 'wb').write(png)


def mortar(x, y):
    """Distance-like height: 1 on a brick, falling to 0 in the mortar (4 rows of 2 bricks)."""
    row = y // 64
    xo = (x + (64 if row % 2 else 0)) % 128
    yo = y % 64
    d = min(xo, 127 - xo, yo, 63 - yo)
    return min(1.0, d / 6.0)


def height(x, y):
    return mortar(x % W, y % H)


def colour(x, y):
    h = height(x, y)
    row, col = y // 64, ((x + (64 if (y // 64) % 2 else 0)) // 128)
    tint = 0.85 + 0.15 * math.sin(row * 3.1 + col * 1.7)
    brick = (0.62 * tint, 0.24 * tint, 0.16 * tint)
    grey = (0.75, 0.73, 0.70)
    return tuple(int(255 * (h * b + (1 - h) * g) + 0.5) for b, g in zip(brick, grey))


def normal(x, y):
    s = 4.0  # steepness of the height field
    dx = (height(x + 1, y) - height(x - 1, y)) * 0.5 * s
    dy = (height(x, y - 1) - height(x, y + 1)) * 0.5 * s  # image rows go down, v goes up
    n = (-dx, -dy, 1.0)
    l = math.sqrt(sum(c * c for c in n))
    return tuple(int(255 * (c / l * 0.5 + 0.5) + 0.5) for c in n)


write_png('bricks.png', colour)
write_png('bricks-height.png', lambda x, y: (int(255 * height(x, y) + 0.5),) * 3)
write_png('bricks-normal.png', normal)
write_png('flat-normal.png', lambda x, y: (128, 128, 255))
