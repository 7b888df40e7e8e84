#!/usr/bin/env python3
"""Compares two 8-bit PNG pictures of the same size (no libraries beyond Python's own).

Usage: compare_png.py A.png B.png [TOLERANCE [MIN_FRACTION]]
Prints the fraction of pixels whose every channel is within TOLERANCE/255 (default 3) and the
largest difference; exits 1 when that fraction is below MIN_FRACTION (default 0.99), as the
desktop GL renderer is held to against the CPU picture.
"""
import struct
import sys
import zlib


def read_png(path):
    """(width, height, rows of RGB bytes) of a non-interlaced 8-bit RGB or RGBA PNG."""
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', path + ': not a PNG'
    pos, idat, header = 8, b'', None
    while pos < len(data):
        (length,) = struct.unpack('>I', data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            header = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert depth == 8 and colour in (2, 6) and interlace == 0, path + ': unsupported PNG'
    channels = 3 if colour == 2 else 4
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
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
        previous = line
        rows.append(bytes(v for i, v in enumerate(line) if i % channels < 3))
    return width, height, rows


def main():
    a, b = read_png(sys.argv[1]), read_png(sys.argv[2])
    tolerance = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    minimum = float(sys.argv[4]) if len(sys.argv) > 4 else 0.99
    if a[:2] != b[:2]:
        print('sizes differ: %dx%d and %dx%d' % (a[0], a[1], b[0], b[1]))
        return 1
    close = same = worst = 0
    for ra, rb in zip(a[2], b[2]):
        for x in range(a[0]):
            d = max(abs(ra[3 * x + c] - rb[3 * x + c]) for c in range(3))
            worst = max(worst, d)
            close += d <= tolerance
            same += d == 0
    n = a[0] * a[1]
    print('%.4f of pixels within %d/255, %.4f identical, largest difference %d/255'
          % (close / n, tolerance, same / n, worst))
    return 0 if close / n >= minimum else 1


if __name__ == '__main__':
    sys.exit(main())
