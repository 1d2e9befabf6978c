"""Analytic proxies with depth segments, and their exact volume rendering (issue 11 items 3-4).

Until the generator makes DepthSegments, the segment synthesis is tested on media whose ray
integrals have closed forms: disjoint pieces of constant extinction and colour (a semi-
transparent spherical shell, a slab cut by a box). Along a ray each piece is met in at most two
intervals [t0, t1]; an interval is one segment (TEAM.md's arrays: SegmentColor the premultiplied
RGBA of the segment composited alone, a = 1 - exp(-sigma (t1 - t0)), rgb = colour * a;
SegmentDepth near/far ray distances; SegmentCount), and the front-to-back composite of the
segments is the exact volume rendering (Reference) at any camera. `camera_set` puts proxies of
several cameras in a vtkMultiBlockDataSet as the generator's CameraSet output will be (blocks
"View i", field data CameraSet / NumberOfViews / Overscan).

Cameras follow ProxyCamera: pixel (i, j) has its centre at (i + 0.5, j + 0.5), row 0 at the
bottom, pole at the image centre, PixelsPerPlaneUnit = H / (2 tan(angle / 2)), right =
normalize(forward x up), up = right x forward; perspective rays start at the eye.
"""
import math

import numpy as np


class Shell:
    """Centre c, radii r_in < r_out, extinction sigma (per world unit), colour rgb."""

    def __init__(self, c, r_in, r_out, sigma, rgb):
        self.c, self.r_in, self.r_out = np.asarray(c, np.float64), float(r_in), float(r_out)
        self.sigma, self.rgb = float(sigma), np.asarray(rgb, np.float64)

    def intervals(self, o, d):
        """Per ray (o, d: (n, 3), d unit): up to two intervals as (n, 2, 2) [t0, t1], NaN none."""
        out = np.full((len(o), 2, 2), np.nan)
        oc = o - self.c
        b = np.einsum("ij,ij->i", oc, d)
        cc = np.einsum("ij,ij->i", oc, oc)
        def roots(r):
            disc = b * b - (cc - r * r)
            s = np.sqrt(np.maximum(disc, 0.0))
            return disc > 0.0, -b - s, -b + s
        hit_o, a0, a1 = roots(self.r_out)
        hit_i, b0, b1 = roots(self.r_in)
        a0 = np.maximum(a0, 0.0)
        one = hit_o & ~hit_i
        two = hit_o & hit_i
        out[one, 0, 0], out[one, 0, 1] = a0[one], a1[one]
        out[two, 0, 0], out[two, 0, 1] = a0[two], np.maximum(b0[two], 0.0)
        out[two, 1, 0], out[two, 1, 1] = np.maximum(b1[two], 0.0), a1[two]
        out[~(a1 > a0)] = np.nan
        return out


class Slab:
    """The box [lo, hi] cut by the slab d0 <= n.x <= d1: extinction sigma, colour rgb."""

    def __init__(self, lo, hi, n, d0, d1, sigma, rgb):
        self.lo, self.hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
        self.n = np.asarray(n, np.float64) / np.linalg.norm(n)
        self.d0, self.d1 = float(d0), float(d1)
        self.sigma, self.rgb = float(sigma), np.asarray(rgb, np.float64)

    def intervals(self, o, d):
        out = np.full((len(o), 2, 2), np.nan)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / d
            ta, tb = (self.lo - o) * inv, (self.hi - o) * inv
            t0 = np.nanmax(np.minimum(ta, tb), axis=1)
            t1 = np.nanmin(np.maximum(ta, tb), axis=1)
            dn = d @ self.n
            on = o @ self.n
            sa, sb = (self.d0 - on) / dn, (self.d1 - on) / dn
            parallel = np.abs(dn) < 1e-12
            inside = (on >= self.d0) & (on <= self.d1)
            s0 = np.where(parallel, np.where(inside, -np.inf, np.inf), np.minimum(sa, sb))
            s1 = np.where(parallel, np.where(inside, np.inf, -np.inf), np.maximum(sa, sb))
        t0 = np.maximum(np.maximum(t0, s0), 0.0)
        t1 = np.minimum(t1, s1)
        ok = t1 > t0
        out[ok, 0, 0], out[ok, 0, 1] = t0[ok], t1[ok]
        return out


class Camera:
    def __init__(self, pos, fp, up, angle, w, h, model="Perspective", scale=1.0):
        self.pos, self.fp = np.asarray(pos, np.float64), np.asarray(fp, np.float64)
        self.f = (self.fp - self.pos) / np.linalg.norm(self.fp - self.pos)
        r = np.cross(self.f, np.asarray(up, np.float64))
        self.r = r / np.linalg.norm(r)
        self.u = np.cross(self.r, self.f)
        self.angle, self.w, self.h, self.model, self.scale = angle, w, h, model, scale
        if model == "Orthographic":
            self.ppu = h / (2.0 * scale)
        else:
            self.ppu = h / (2.0 * math.tan(math.radians(angle) / 2.0))

    def rays(self):
        """(origins, unit directions), (h * w, 3) each, row-major from the bottom row."""
        j, i = np.mgrid[0:self.h, 0:self.w]
        qx = (i.ravel() + 0.5 - 0.5 * self.w) / self.ppu
        qy = (j.ravel() + 0.5 - 0.5 * self.h) / self.ppu
        if self.model == "Orthographic":
            o = self.pos + qx[:, None] * self.r + qy[:, None] * self.u
            d = np.tile(self.f, (len(qx), 1))
        else:
            d = self.f + qx[:, None] * self.r + qy[:, None] * self.u
            d /= np.linalg.norm(d, axis=1)[:, None]
            o = np.tile(self.pos, (len(qx), 1))
        return o, d


def rotate_about(pos, fp, up, degrees):
    pos, fp, up = (np.asarray(v, np.float64) for v in (pos, fp, up))
    k = up / np.linalg.norm(up)
    v = pos - fp
    a = math.radians(degrees)
    return fp + v * math.cos(a) + np.cross(k, v) * math.sin(a) + k * np.dot(k, v) * (1 - math.cos(a))


def segments(scene, cam, slots=8):
    """Per pixel of `cam`: the sorted segments (n, S, 4) colours, (n, S, 2) depths, (n,) counts."""
    o, d = cam.rays()
    n = len(o)
    rows = []
    for piece in scene:
        iv = piece.intervals(o, d)
        for k in range(iv.shape[1]):
            t0, t1 = iv[:, k, 0], iv[:, k, 1]
            a = 1.0 - np.exp(-piece.sigma * np.nan_to_num(t1 - t0))
            rows.append((t0, t1, a, piece.rgb))
    t0s = np.stack([r[0] for r in rows], 1)
    order = np.argsort(np.where(np.isnan(t0s), np.inf, t0s), axis=1)
    colors = np.zeros((n, slots, 4))
    depths = np.full((n, slots, 2), -1.0)
    counts = np.zeros(n)
    for rank in range(min(slots, len(rows))):
        idx = order[:, rank]
        for r_i, (t0, t1, a, rgb) in enumerate(rows):
            m = (idx == r_i) & ~np.isnan(t0)
            colors[m, rank, :3] = rgb * a[m, None]
            colors[m, rank, 3] = a[m]
            depths[m, rank, 0], depths[m, rank, 1] = t0[m], t1[m]
            counts[m] += 1
    return colors, depths, counts


def reference(colors, counts):
    """Front-to-back composite of the segments: the exact volume rendering (n, 4)."""
    out = np.zeros((len(colors), 4))
    transmit = np.ones(len(colors))
    for k in range(colors.shape[1]):
        used = k < counts
        c = np.where(used[:, None], colors[:, k], 0.0)
        out += transmit[:, None] * c
        transmit *= 1.0 - c[:, 3]
    return out


def bounds_of(scene):
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for p in scene:
        if isinstance(p, Shell):
            lo, hi = np.minimum(lo, p.c - p.r_out), np.maximum(hi, p.c + p.r_out)
        else:
            lo, hi = np.minimum(lo, p.lo), np.maximum(hi, p.hi)
    return [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]]


def truth(scene, cam):
    """The exact volume rendering at `cam`, (h, w, 4) premultiplied."""
    colors, _, counts = segments(scene, cam, slots=4 * len(scene))
    return reference(colors, counts).reshape(cam.h, cam.w, 4)


def proxy_image(scene, cam, slots=8, with_segments=True):
    """A proxy image data set of `scene` at `cam`: Depth (the first segment's near), Reference,
    the segment arrays (when `with_segments`), camera and VolumeBounds field data."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkStringArray
    from vtkmodules.vtkCommonDataModel import vtkImageData

    colors, depths, counts = segments(scene, cam, slots)
    img = vtkImageData()
    img.SetDimensions(cam.w, cam.h, 1)
    def add(name, a, comps):
        v = numpy_to_vtk(np.ascontiguousarray(a.reshape(-1, comps), dtype=np.float32), deep=1)
        v.SetName(name)
        img.GetPointData().AddArray(v)
    add("Depth", np.where(counts > 0, depths[:, 0, 0], -1.0), 1)
    add("Reference", reference(colors, counts), 4)
    if with_segments:
        add("SegmentColor", colors, 4 * slots)
        add("SegmentDepth", depths, 2 * slots)
        add("SegmentCount", counts, 1)
    fd = img.GetFieldData()
    model = vtkStringArray()
    model.SetName("CameraModel")
    model.InsertNextValue(cam.model)
    fd.AddArray(model)
    def put(name, values):
        a = vtkDoubleArray()
        a.SetName(name)
        for x in values:
            a.InsertNextValue(float(x))
        fd.AddArray(a)
    put("CameraPosition", cam.pos)
    put("CameraFocalPoint", cam.fp)
    put("CameraViewUp", cam.u)
    put("CameraViewAngle", [cam.angle])
    put("CameraParallelScale", [cam.scale])
    put("VolumeBounds", bounds_of(scene))
    return img


def camera_set(images, name="Ring"):
    """A vtkMultiBlockDataSet of the proxy images, blocks "View i", as TEAM.md decided."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkStringArray
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet

    mb = vtkMultiBlockDataSet()
    mb.SetNumberOfBlocks(len(images))
    for i, img in enumerate(images):
        mb.SetBlock(i, img)
        mb.GetMetaData(i).Set(vtkMultiBlockDataSet.NAME(), "View %d" % i)
    fd = mb.GetFieldData()
    s = vtkStringArray()
    s.SetName("CameraSet")
    s.InsertNextValue(name)
    fd.AddArray(s)
    n = vtkIntArray()
    n.SetName("NumberOfViews")
    n.InsertNextValue(len(images))
    fd.AddArray(n)
    o = vtkDoubleArray()
    o.SetName("Overscan")
    o.InsertNextValue(0.0)
    fd.AddArray(o)
    return mb


def default_scene():
    """A semi-transparent spherical shell about the origin and a slab beside it, cut by a box."""
    return [Shell([0.0, 0.0, 0.0], 6.0, 9.0, 0.12, [0.9, 0.5, 0.2]),
            Slab([-14.0, -8.0, -8.0], [-10.5, 8.0, 8.0], [1.0, 0.3, 0.0], -14.0, -10.0, 0.25,
                 [0.2, 0.6, 0.9])]


def occluding_scene():
    """Harder for a single view: a denser shell with a dense ball in its hollow, an opaque slab,
    and a ball hidden behind the slab from the base camera (it comes into view as it turns)."""
    return [Shell([0.0, 0.0, 0.0], 6.0, 9.0, 0.35, [0.9, 0.5, 0.2]),
            Shell([2.0, 1.0, -2.0], 1e-3, 2.5, 1.5, [0.9, 0.9, 0.8]),
            Slab([-14.0, -8.0, -8.0], [-10.5, 8.0, 8.0], [1.0, 0.3, 0.0], -14.0, -10.0, 0.6,
                 [0.2, 0.6, 0.9]),
            Shell([-12.0, 0.0, -12.0], 1e-3, 2.5, 0.8, [0.3, 0.9, 0.3])]
