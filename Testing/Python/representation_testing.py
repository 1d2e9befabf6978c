"""Helpers of the Proxy Image representation tests (Testing/Python/TestRepresentation*.py)."""
import math

import numpy as np

import proxyimages_testing as T

# Counter properties of the representation, in the order of the stable pass indices (see
# vtkProxyImageMapper::Pass and proxyimages::render::PassId): bit i of LastFramePasses is pass i.
PASS_COUNTERS = ["SynthesisPassRuns", "NormalsPassRuns", "AmbientOcclusionPassRuns",
                 "LightingPassRuns", "EnhancementPassRuns", "CompositePassRuns",
                 "VolumeSynthesisPassRuns", "PredictionPassRuns"]


def setup(ns):
    """Loads the plugin into `ns` and keeps paraview.simple from resetting exact cameras."""
    import paraview.simple

    paraview.simple._DisableFirstRenderCameraReset()
    T.load_plugin(ns)


def make_view(w, h):
    """A render view of exactly w x h pixels, black background, no FXAA (FXAA smears edges and
    would make every pixel comparison meaningless), no orientation axes."""
    from paraview.simple import CreateRenderView

    view = CreateRenderView()
    view.ViewSize = [w, h]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0
    return view


def set_camera(view, pos, fp, up, angle=30.0, parallel=False, scale=1.0):
    view.CameraPosition = list(pos)
    view.CameraFocalPoint = list(fp)
    view.CameraViewUp = list(up)
    view.CameraViewAngle = angle
    view.CameraParallelProjection = 1 if parallel else 0
    view.CameraParallelScale = scale


def generator_camera(gen, pos, fp, up, angle=30.0):
    gen.CameraPosition = list(pos)
    gen.CameraFocalPoint = list(fp)
    gen.CameraViewUp = list(up)
    gen.CameraViewAngle = angle


def mni152_face_camera(source):
    """The MNI152 view of the representation tests and benchmarks, from a pipeline source's
    bounds: (centre, camera position, view up, largest extent). Looking at the face (anterior,
    +y) from 2.6 extents away, head up (+z)."""
    b = source.GetDataInformation().GetBounds()
    centre = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    return centre, [centre[0], centre[1] + 2.6 * size, centre[2]], [0.0, 0.0, 1.0], size


def rotate_about(pos, fp, up, degrees):
    """Camera position rotated by `degrees` about the axis `up` through the focal point."""
    pos, fp, up = (np.asarray(v, np.float64) for v in (pos, fp, up))
    k = up / np.linalg.norm(up)
    v = pos - fp
    a = math.radians(degrees)
    rot = v * math.cos(a) + np.cross(k, v) * math.sin(a) + k * np.dot(k, v) * (1 - math.cos(a))
    return list(fp + rot)


def show_proxy(proxies, view):
    from paraview.simple import Show

    d = Show(proxies, view)
    d.SetRepresentationType("Proxy Image")
    return d


def check_targets(display, view):
    """One checked frame (the CheckRenderTargets command): the NaN/Inf count of its float render
    targets, asserting that exactly one fresh check ran (TargetChecks), never a stale count."""
    from paraview.simple import Render

    display.UpdatePropertyInformation()
    before = int(display.GetPropertyValue("TargetChecks"))
    display.InvokeCommand("CheckRenderTargets")
    Render(view)
    display.UpdatePropertyInformation()
    after = int(display.GetPropertyValue("TargetChecks"))
    if after != before + 1:
        raise AssertionError("the render-target check did not run once (%d -> %d)" % (before, after))
    return int(display.GetPropertyValue("NonFiniteTargetValues"))


def counters(display):
    """The pass counters as a dict (after UpdatePropertyInformation)."""
    display.UpdatePropertyInformation()
    names = PASS_COUNTERS + ["PassesRun", "ShadersCompiled", "LastFramePasses"]
    return {n: int(display.GetPropertyValue(n)) for n in names}


def capture_depth(view, display, lo, hi):
    """Front-most synthesized depth of the view, decoded from the Encoded Depth output:
    (H, W) float array, NaN where nothing was hit."""
    display.ProxyOutput = "Encoded Depth"
    display.DepthEncodingRange = [lo, hi]
    rgb = T.capture_view(view)
    display.ProxyOutput = "Color"
    code = rgb[..., 0] * 65536.0 + rgb[..., 1] * 256.0 + rgb[..., 2]
    depth = lo + (code - 1.0) / 16777214.0 * (hi - lo)
    depth[code == 0] = np.nan
    return depth


def front_depth(depth_array):
    """Front-most hit over the layers of a proxy Depth array (H, W, L); NaN where none."""
    d = np.where(depth_array >= 0, depth_array, np.inf).min(axis=2)
    d[~np.isfinite(d)] = np.nan
    return d


def correlation(a, b):
    """Pearson correlation over the pixels where both have a value, and that pixel count."""
    m = np.isfinite(a) & np.isfinite(b)
    if m.sum() < 3:
        return float("nan"), int(m.sum())
    return float(np.corrcoef(a[m], b[m])[0, 1]), int(m.sum())


def layer_composite(depth, colors, opacities):
    """numpy reference of the Layers colouring without shading: layers sorted per pixel by
    depth, composited front to back; returns premultiplied RGB (H, W, 3) in [0, 1]."""
    h, w, n = depth.shape
    out = np.zeros((h, w, 3))
    transmit = np.ones((h, w))
    d = np.where(depth >= 0, depth, np.inf)
    order = np.argsort(d, axis=2)
    for rank in range(n):
        idx = order[..., rank]
        dv = np.take_along_axis(d, idx[..., None], axis=2)[..., 0]
        hit = np.isfinite(dv)
        a = np.asarray(opacities)[idx] * hit
        c = np.asarray(colors)[idx]
        out += (transmit * a)[..., None] * c
        transmit *= 1.0 - a
    return out


def median_frame_ms(view, frames, step, warmup=2):
    """Median wall time in ms of a frame of `view` (benchmarks): `warmup` untimed frames after
    step(-1) (shaders, textures), then `frames` frames each after step(i), every one waited for
    (WaitForCompletion). The median, not the mean: single frames on a shared machine stall."""
    import time
    from paraview.simple import Render
    for _ in range(warmup):
        step(-1)
        Render(view)
    times = []
    for i in range(frames):
        step(i)
        t0 = time.perf_counter()
        Render(view)
        view.GetRenderWindow().WaitForCompletion()
        times.append(time.perf_counter() - t0)
    return 1e3 * float(np.median(times))
