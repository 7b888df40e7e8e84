#!/usr/bin/env python3
"""Compares two 8-bit PNG pictures of the same size (no libraries beyond Python's own).

Usage: compare_png.py A.png B.png [TOLERANCE [MIN_FRACTION]]
Prints the fraction of pixels whose every channel is within TOLERANCE/255 (default 3) and the
largest difference; exits 1 when that fraction is below MIN_FRACTION (default 0.99), as the
desktop GL renderer is held to against the CPU picture.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'cli'))
import png  # noqa: E402  (tests/cli/png.py: the shell tests' PNG reader)


def main():
    a, b = png.read(sys.argv[1]), png.read(sys.argv[2])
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
