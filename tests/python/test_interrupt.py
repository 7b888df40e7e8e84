"""Ctrl-C stops a render as it stops `illum render`: within a fraction of a second, raising
KeyboardInterrupt (or whatever the SIGINT handler raises), returning no picture; and the GIL
is free while the renderer works."""
import _thread
import os
import signal
import threading
import time

import numpy as np
import pytest

import illum
from conftest import scene_path

# A render that takes a minute or more: glass and mirrors, 16 samples a pixel (a tile of 16x16
# pixels, what each thread finishes before it stops, takes tens of milliseconds).
LONG = dict(width=1200, height=900, spp=16)


def interrupted(after, send, call):
    """Runs call() with `send` fired from a timer thread `after` seconds in; returns the
    exception raised and the seconds from the signal to it."""
    sent = []

    def fire():
        sent.append(time.monotonic())
        send()

    timer = threading.Timer(after, fire)
    timer.start()
    try:
        call()
    except BaseException as e:  # noqa: B902 (KeyboardInterrupt is what is tested)
        return e, time.monotonic() - sent[0]
    finally:
        timer.cancel()
    raise AssertionError("the call returned: it was not interrupted")


def main_sigint():
    signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)


@pytest.mark.parametrize("send", [_thread.interrupt_main, main_sigint],
                         ids=["interrupt_main", "pthread_kill"])
def test_ctrl_c_stops_a_render(send):
    scene = illum.Scene(scene_path("mirrors.json"))
    e, delay = interrupted(0.3, send, lambda: illum.render(scene, **LONG))
    assert isinstance(e, KeyboardInterrupt)
    assert delay < 1.0, "stopped %.2f s after the signal" % delay
    # Nothing is left in a bad state: the next render is whole and right.
    assert np.array_equal(illum.render(scene, 40, 30), illum.render(scene, 40, 30))


def test_figure_and_decompose_stop_too():
    # 8192 x 6144: about 8 s here (the figure's spheres alone are fast to trace); the signal
    # comes once its 600 MB picture is allocated and the tiles are being traced.
    e, delay = interrupted(2.0, _thread.interrupt_main,
                           lambda: illum.figure("shine", 8192, 6144))
    assert isinstance(e, KeyboardInterrupt) and delay < 1.0
    scene = illum.Scene(scene_path("mirrors.json"))
    e, delay = interrupted(0.2, _thread.interrupt_main,
                           lambda: illum.decompose(scene, 1200, 900, spp=16))
    assert isinstance(e, KeyboardInterrupt) and delay < 1.0


def test_the_sigint_handlers_exception_is_raised():
    class Stop(Exception):
        pass

    def handler(signum, frame):
        raise Stop("stopped by the handler")

    old = signal.signal(signal.SIGINT, handler)
    try:
        e, delay = interrupted(0.2, main_sigint,
                               lambda: illum.render(scene_path("mirrors.json"), **LONG))
    finally:
        signal.signal(signal.SIGINT, old)
    assert isinstance(e, Stop) and delay < 1.0


def test_a_handler_that_does_not_raise_lets_the_render_finish():
    calls = []
    old = signal.signal(signal.SIGINT, lambda s, f: calls.append(s))
    try:
        timer = threading.Timer(0.05, main_sigint)
        timer.start()
        img = illum.render(scene_path("mirrors.json"), 200, 150, spp=16)
        timer.join()
    finally:
        signal.signal(signal.SIGINT, old)
    assert calls == [signal.SIGINT]
    assert img.shape == (150, 200, 3)


def test_the_gil_is_released_while_rendering():
    box = [0]
    running = threading.Event()
    stop = threading.Event()

    def count():
        running.set()
        while not stop.is_set():
            box[0] += 1

    scene = illum.Scene(scene_path("mirrors.json"))
    t = threading.Thread(target=count)
    t.start()
    running.wait()
    before, started = box[0], time.monotonic()
    img = illum.render(scene, 320, 240, spp=16)
    counted, during = box[0] - before, time.monotonic() - started
    stop.set()
    t.join()
    assert img.shape == (240, 320, 3)
    # The counting thread ran while the renderer worked: with the GIL held it would have
    # counted nothing between `before` and the render's end (C++ never gives the GIL up).
    assert counted > 100000, "the thread counted %d in the %.2f s of the render" % (counted, during)


def test_renders_on_threads_at_once():
    scene = illum.Scene(scene_path("two-lights.json"))
    expected = illum.render(scene, 120, 90)
    out = [None] * 4

    def work(i):
        out[i] = illum.render(scene, 120, 90)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for img in out:
        assert np.array_equal(img, expected)


def test_jupyters_interrupt_stops_a_render_in_the_kernel():
    # The notebook's interrupt button: jupyter_client sends SIGINT to the kernel (ipykernel's
    # interrupt_mode "signal"), whose main thread is in illum.render.
    jupyter_client = pytest.importorskip("jupyter_client")
    pytest.importorskip("ipykernel")
    os.environ["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"  # the kernel's debugger notes
    km, kc = jupyter_client.manager.start_new_kernel(kernel_name="python3")
    try:
        kc.execute_interactive("import illum", timeout=120)
        path = scene_path("mirrors.json")
        msg_id = kc.execute("illum.render(%r, %d, %d, spp=%d)" % (
            path, LONG["width"], LONG["height"], LONG["spp"]))
        while True:  # the kernel is busy once it says so on iopub
            msg = kc.get_iopub_msg(timeout=60)
            if (msg["parent_header"].get("msg_id") == msg_id and msg["msg_type"] == "status"
                    and msg["content"]["execution_state"] == "busy"):
                break
        time.sleep(1.0)  # well into the render
        sent = time.monotonic()
        km.interrupt_kernel()
        while True:
            reply = kc.get_shell_msg(timeout=60)
            if reply["parent_header"].get("msg_id") == msg_id:
                break
        delay = time.monotonic() - sent
        assert reply["content"]["status"] == "error"
        assert reply["content"]["ename"] == "KeyboardInterrupt"
        assert delay < 2.0, "the kernel answered %.2f s after the interrupt" % delay
        # The kernel goes on: the next render is whole. (Right after an error ipykernel aborts
        # the requests that reach it for a moment: those are sent again.)
        for _ in range(50):
            reply = kc.execute_interactive("shape = illum.render(%r, 40, 30).shape" % path,
                                           user_expressions={"s": "shape"}, timeout=120,
                                           output_hook=lambda m: None)
            if reply["content"]["status"] != "aborted":
                break
            time.sleep(0.1)
        assert reply["content"]["status"] == "ok", reply["content"]
        assert reply["content"]["user_expressions"]["s"]["data"]["text/plain"] == "(30, 40, 3)"
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


def _child_render(path):
    return illum.render(path, 64, 48).tobytes()


def test_forked_children_render_too():
    # multiprocessing forks: the child has none of the parent's render threads and starts its
    # own (a fork handler resets the module's list of idle ones).
    import multiprocessing
    path = scene_path("sphere.json")
    expected = illum.render(path, 64, 48).tobytes()  # the parent's render threads exist now
    with multiprocessing.get_context("fork").Pool(2) as pool:
        got = pool.map_async(_child_render, [path] * 4).get(timeout=120)
    assert got == [expected] * 4
