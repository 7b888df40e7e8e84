"""The Python side of the module's overhead benchmark (bench/python/run.sh): the pictures of
render_timer.cpp through the module, illum.figure("shine") or illum.render(scene), timed one
by one after a warm-up, in one process. Prints one line per picture: its wall-clock
seconds, and the CPU seconds of the process (all threads) it took.
Usage: render_timer.py figure|render SCENE|- WIDTH HEIGHT REPEATS"""
import sys
import time

import illum

mode, scene, width, height, repeats = sys.argv[1], sys.argv[2], *map(int, sys.argv[3:6])
if mode == "figure":
    def picture():
        return illum.figure("shine", width, height)
else:
    scene = illum.Scene(scene)

    def picture():
        return illum.render(scene, width, height)

picture()  # warm-up, as render_timer.cpp
for _ in range(repeats):
    t0, c0 = time.perf_counter(), time.process_time()
    img = picture()
    cpu = time.process_time() - c0
    print("%.6f %.6f" % (time.perf_counter() - t0, cpu), flush=True)
    assert img.shape == (height, width, 3)
