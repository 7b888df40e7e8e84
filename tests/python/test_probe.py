"""illum.probe gives what the viewer's probe shows (the core's Picker, lightTerms and
pointTerms): checked against SPEC's formulas computed here by hand at closed-form points, and
against the rendered pixels."""
import math

import numpy as np
import pytest

import illum
from conftest import scene_path

# 801 x 601: the centre of pixel (400, 300) is the centre of the picture, on the view axis.
W, H, X, Y = 801, 601, 400, 300


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def close(a, b, tol=2e-6):
    np.testing.assert_allclose(np.asarray(a, float), np.asarray(b, float), rtol=0, atol=tol)


def test_light_and_eye_along_the_normal():
    # scenes/sphere.json: eye and light at (5,5,5), the unit sphere; the centre ray meets it at
    # P = (1,1,1)/√3, where N = w = w_r = −u (model.md §1, §2).
    p = illum.probe(scene_path("sphere.json"), X, Y, W, H)
    n = unit((1, 1, 1))
    close(p.P, n)
    for v in (p.N, p.w, p.w_r, p.minus_u):
        close(v, n)
    # ① ambi·Col^Ω, ② diff·(N·w)·Col^Ω, ③ spec·shine·(−u·w_r)^(1/(1−shine))·Col^L
    close(p.ambient, (0.1, 0, 0))
    close(p.diffuse, (0.5, 0, 0))
    close(p.specular, (0.4, 0.4, 0.4))
    close(p.color, (1.0, 0.4, 0.4))
    assert p.rgb == (255, 102, 102)
    assert p.object == 0 and p.object_name == "sphere"
    close(p.t, np.linalg.norm(np.array([5, 5, 5]) - n), 1e-5)


def oblique_scene(model):
    return illum.Scene(camera=illum.Camera((0, 0, 5)), lights=[illum.Light((5, 0, 5))],
                       model=model, objects=[illum.Sphere(material=illum.Material(
                           (0.9, 0.6, 0.3), 0.1, 0.5, 0.5, 0.8))])


def test_an_oblique_light_course_model():
    # Eye above the sphere, light at (5,0,5): at P = (0,0,1), N = −u = (0,0,1),
    # w = (5,0,4)/√41, w_r = 2(N·w)N − w = (−5,0,4)/√41.
    p = illum.probe(oblique_scene("course"), X, Y, W, H)
    col = np.array([0.9, 0.6, 0.3])
    N, w = np.array([0, 0, 1.0]), unit((5, 0, 4))
    wr = 2 * np.dot(N, w) * N - w
    close(p.P, (0, 0, 1))
    close(p.N, N)
    close(p.minus_u, (0, 0, 1))
    close(p.w, w)
    close(p.w_r, wr)
    close(p.w_r, np.array([-5, 0, 4]) / math.sqrt(41))
    close(p.ambient, 0.1 * col)
    close(p.diffuse, 0.5 * np.dot(N, w) * col)
    close(p.specular, 0.5 * 0.8 * np.dot(N, wr) ** (1 / (1 - 0.8)) * np.ones(3))
    assert len(p.lights) == 1 and p.lights[0].lit
    close(p.lights[0].diffuse, p.diffuse)


def test_an_oblique_light_opengl_model():
    # model.md §3: C = 0.2·ambi·col + La·ambi·col + (N·L)·Ld·diff·col
    #                 + (N·H)^(128·shine)·Ls·spec·col, H = normalize(L + V), V the infinite
    # viewer (the camera's backward axis, here (0,0,1)).
    p = illum.probe(oblique_scene("opengl"), X, Y, W, H)
    col = np.array([0.9, 0.6, 0.3])
    N, w, V = np.array([0, 0, 1.0]), unit((5, 0, 4)), np.array([0, 0, 1.0])
    Hv = unit(w + V)
    close(p.lights[0].v, V)
    close(p.ambient, 0.2 * 0.1 * col + 0.1 * col)
    close(p.diffuse, np.dot(N, w) * 0.5 * col)
    close(p.specular, np.dot(N, Hv) ** (128 * 0.8) * 0.5 * col, 1e-5)
    # The model's override gives the same terms as the scene's own model.
    q = illum.probe(oblique_scene("course"), X, Y, W, H, model="opengl")
    close(q.color, p.color, 0)


def test_components_mask_the_terms():
    p = illum.probe(scene_path("sphere.json"), X, Y, W, H, components="specular")
    close(p.ambient, 0)
    close(p.diffuse, 0)
    close(p.specular, (0.4, 0.4, 0.4))


def test_nothing_under_the_pixel():
    assert illum.probe(scene_path("sphere.json"), 0, 0, W, H) is None


@pytest.mark.parametrize("model", illum.MODELS)
@pytest.mark.parametrize("name", ["two-lights.json", "primitives.json"])
def test_the_probe_is_the_rendered_pixel(name, model):
    w, h = 120, 90
    scene = illum.Scene(scene_path(name))
    lin = illum.render(scene, w, h, model=model, linear=True)
    img = illum.render(scene, w, h, model=model)
    hits = off = 0
    for y in range(0, h, 3):
        for x in range(0, w, 3):
            p = illum.probe(scene, x, y, w, h, model=model)
            if p is None:
                continue
            hits += 1
            # pointTerms' sum is shadePoint's colour up to the order of float additions.
            close(p.color, lin[y, x], 1e-5)
            d = np.abs(np.array(p.rgb, int) - img[y, x].astype(int)).max()
            assert d <= 1
            off += d > 0
    assert hits > 50 and off <= hits // 100
