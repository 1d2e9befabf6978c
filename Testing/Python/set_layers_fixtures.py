"""The closed form of the Layers colouring of a camera set (py.TestRepresentationSetLayers and
the report stage Testing/Benchmarks/stage_set_layers.py): the occluding scene of
segment_fixtures.py stored from cameras A and B and seen from C, nearer to A; exact visibility
tests say where the ball is in front of a surface A saw while A could not see it and B could.
"""
import numpy as np

import segment_fixtures as F

SCENE = F.occluding_scene()
FP = np.array([-2.0, 0.0, 0.0])
UP = np.array([0.0, 1.0, 0.0])
POS0 = FP + np.array([8.0, 10.0, 55.0])
ANGLE = 30.0
A_DEG, B_DEG, C_DEG = -180.0, -60.0, -130.0


def cam_at(degrees, w, h, pos=POS0):
    return F.Camera(F.rotate_about(pos, FP, UP, degrees), FP, UP, ANGLE, w, h)


def first_hits(scene, o, d):
    """Per ray: the index of the first piece hit (-1 none) and its distance (inf none)."""
    t = np.stack([np.nan_to_num(p.intervals(o, d)[:, 0, 0], nan=np.inf) for p in scene], 1)
    return np.where(np.isfinite(t.min(1)), np.argmin(t, 1), -1), t.min(1)


def seen_by(cam, x):
    """Whether `cam` sees the points x first (x its first hit along the ray to x)."""
    d = x - cam.pos
    dist = np.linalg.norm(d, axis=1)
    _, t = first_hits(SCENE, np.tile(cam.pos, (len(x), 1)), d / dist[:, None])
    return np.abs(t - dist) < 1e-3 * dist


def surface_behind(cam, o, d, t_hit):
    """Whether `cam`'s front surface crosses the rays o + t d somewhere behind t_hit (sampled
    every 0.25 over 40 units; a surface point is within 0.3 of the camera's first hit)."""
    out = np.zeros(len(o), bool)
    for s in np.arange(0.3, 40.0, 0.25):
        y = o + (t_hit + s)[:, None] * d
        dy = y - cam.pos
        dist = np.linalg.norm(dy, axis=1)
        _, t = first_hits(SCENE, np.tile(cam.pos, (len(y), 1)), dy / dist[:, None])
        out |= np.abs(t - dist) < 0.3
    return out


def ball_mask(a, b, c):
    """C's pixels (H, W) whose front matter is the ball beside the slab, unseen by A, seen by B,
    with a surface A saw behind it on C's ray; and C's exact front depth (NaN none)."""
    o, d = c.rays()
    k, t = first_hits(SCENE, o, d)
    x = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    m = (k == 3) & ~seen_by(a, x) & seen_by(b, x)
    idx = np.flatnonzero(m)
    m[idx] = surface_behind(a, o[idx], d[idx], t[idx])
    return m.reshape(c.h, c.w), np.where(np.isfinite(t), t, np.nan).reshape(c.h, c.w)


def layered_proxies(cam, layers=1, scene=SCENE):
    """Proxies of `scene` at `cam` whose Depth has `layers` components: the nears of the first
    `layers` segments of non-zero length (segment_fixtures' Depth is the first segment's near,
    which is 0 for an eye inside the shell's hollow: a zero-length interval behind the eye)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk

    img = F.proxy_image(scene, cam)
    _, depths, counts = F.segments(scene, cam)
    slots = depths.shape[1]
    real = (np.arange(slots)[None, :] < counts[:, None]) & (depths[:, :, 1] > depths[:, :, 0])
    depth = np.full((len(counts), layers), -1.0)
    for n in range(len(counts)):
        near = depths[n, real[n], 0]
        depth[n, :min(layers, len(near))] = near[:layers]
    v = numpy_to_vtk(np.ascontiguousarray(depth, dtype=np.float32), deep=1)
    v.SetName("Depth")
    img.GetPointData().RemoveArray("Depth")
    img.GetPointData().AddArray(v)
    return img
