"""A tiny PNG reader (8-bit RGB or RGBA, any filter) for the shell tests: read(path) -> (w, h,
rows), each row a bytearray of R,G,B values (alpha dropped). No third-party modules."""
import struct
import zlib


def read(path):
    d = open(path, 'rb').read()
    if d[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError(path + ': not a PNG')
    pos, w, h, idat, ch = 8, 0, 0, b'', 3
    while pos < len(d):
        n, = struct.unpack('>I', d[pos:pos + 4])
        kind, body = d[pos + 4:pos + 8], d[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h = struct.unpack('>II', body[:8])
            if body[8] != 8 or body[9] not in (2, 6) or body[12] != 0:
                raise ValueError(path + ': not 8-bit RGB or RGBA, non-interlaced')
            ch = 3 if body[9] == 2 else 4
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    raw, rows, prev, i = zlib.decompress(idat), [], bytearray(w * ch), 0
    for _ in range(h):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + w * ch])
        i += 1 + w * ch
        for x in range(w * ch):
            a = line[x - ch] if x >= ch else 0
            b = prev[x]
            c = prev[x - ch] if x >= ch else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line if ch == 3 else bytearray(v for k, v in enumerate(line) if k % 4 < 3))
        prev = line
    return w, h, rows


def pixel(img, x, y):
    return tuple(img[2][y][3 * x:3 * x + 3])


def read_ppm(path):
    """A binary PPM (P6, maxval 255, no comments) as read() gives a PNG: (w, h, rows)."""
    d = open(path, 'rb').read()
    magic, w, h, maxval, pix = d.split(None, 4)
    if magic != b'P6' or maxval != b'255':
        raise ValueError(path + ': not an 8-bit binary PPM')
    w, h = int(w), int(h)
    return w, h, [bytearray(pix[y * w * 3:(y + 1) * w * 3]) for y in range(h)]


def compare(a, b, tol=3):
    """Two images of the same size: (fraction of pixels equal, fraction whose largest channel
    difference is at most tol, the largest difference)."""
    w, h = a[0], a[1]
    equal = near = worst = 0
    for y in range(h):
        ra, rb = a[2][y], b[2][y]
        for x in range(3 * w, 0, -3):
            d = max(abs(ra[x - 3] - rb[x - 3]), abs(ra[x - 2] - rb[x - 2]), abs(ra[x - 1] - rb[x - 1]))
            equal += d == 0
            near += d <= tol
            worst = max(worst, d)
    n = w * h
    return equal / n, near / n, worst
