"""Shared helpers of the colour-model tests and benchmark (Testing/Python/TestColorModel*.py,
Testing/Benchmarks/bench_color_model.py): the three volumes, opacity-map families that
progressively reveal inner structures, generation, training, prediction and error metrics.

Every map of a family is  o(x) = floor + (1 - t) * outer bump + t * inner bump  over the
normalised scalar x in [0, 1], so t = 0 shows the outer structure and t = 1 the inner one. The
floor (a small opacity everywhere) keeps every interval visible in the generating map: an
interval that is transparent when the proxies are made carries no information
(Documentation/colour-model.md).
"""
import math
import time

import numpy as np

# name: (shape or None for MNI152, outer x, inner x, bump width, peak opacity per unit, floor)
VOLUMES = {
    "Nested Shells": ("Nested Shells", 0.90, 0.75, 0.06, 0.25, 0.004),
    "Asymmetric Blobs": ("Asymmetric Blobs", 0.25, 0.75, 0.10, 0.10, 0.002),
    "MNI152": (None, 0.35, 0.62, 0.08, 0.06, 0.0015),
}

COLOR_POINTS = [0.0, 0.23, 0.30, 0.75,
                0.25, 0.25, 0.70, 0.80,
                0.50, 0.85, 0.85, 0.35,
                0.75, 0.95, 0.45, 0.15,
                1.00, 0.70, 0.02, 0.15]

# A colour map whose colour changes quickly with the scalar (11 control points, hue changes at
# every tenth of the range, not aligned with the interval edges): the interval-colour rebuild
# and the colour model are tested against it (issue 12).
FAST_COLOR_POINTS = [0.00, 0.10, 0.10, 0.50, 0.10, 0.90, 0.20, 0.20, 0.20, 0.95, 0.85, 0.20,
                     0.30, 0.20, 0.75, 0.30, 0.40, 0.15, 0.35, 0.95, 0.50, 0.85, 0.30, 0.85,
                     0.60, 1.00, 0.60, 0.10, 0.70, 0.10, 0.80, 0.80, 0.80, 0.95, 0.20, 0.35,
                     0.90, 0.60, 0.95, 0.30, 1.00, 0.95, 0.95, 0.95]


def opacity_points(volume, t, lo, hi, n=33):
    """Control points (x, y, 0.5, 0) of the family's map at t over the scalar range [lo, hi].
    t outside [0, 1] extrapolates the family (t > 1: the inner bump denser, the outer one gone);
    the opacity stays within [floor, 1]."""
    _, xo, xi, w, peak, floor = VOLUMES[volume]
    pts = []
    for i in range(n):
        x = i / (n - 1.0)
        y = floor + peak * ((1.0 - t) * math.exp(-((x - xo) / w) ** 2) + t * math.exp(-((x - xi) / w) ** 2))
        pts += [lo + (hi - lo) * x, min(1.0, max(floor, y)), 0.5, 0.0]
    return pts


def make_volume(name, dims=96):
    """(source proxy, scalar range, camera dict) of a benchmark volume."""
    import paraview.simple as pvs
    import proxyimages_testing as pit
    shape = VOLUMES[name][0]
    if shape is None:
        img = pit.read_mni152()
        src = pit.producer_for(img, "mni152")
        rng = img.GetPointData().GetScalars().GetRange()
        b = img.GetBounds()
    else:
        src = load_plugin()['ProxyAnalyticVolume'](Shape=shape, Dimensions=[dims, dims, dims])
        src.UpdatePipeline()
        info = src.GetDataInformation()
        b = info.GetBounds()
        rng = src.PointData[0].GetRange()
    c = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    r = 0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    d = [0.45, -0.8, 0.4]
    nd = math.sqrt(sum(v * v for v in d))
    dist = r / math.sin(math.radians(15.0)) * 0.9
    cam = dict(CameraPosition=[c[a] + dist * d[a] / nd for a in range(3)], CameraFocalPoint=c,
               CameraViewUp=[0.0, 0.0, 1.0], CameraViewAngle=30.0)
    return src, (float(rng[0]), float(rng[1])), cam


_maps = {}
NS = {"__doc__": "plugin namespace"}  # not empty: LoadPlugin treats an empty dict as "none"


def load_plugin():
    """Loads the plugin; its filters (ProxyImages, ColorModel, ...) land in NS and are returned."""
    import proxyimages_testing as pit
    if "ProxyImages" not in NS:
        pit.load_plugin(NS)
    return NS


def opacity_function(volume, t, rng, key=None):
    """A piecewise function proxy holding the family's map at t."""
    import paraview.simple as pvs
    from paraview import servermanager
    k = key or ("%s-%g" % (volume, t))
    if k not in _maps:
        f = pvs.CreatePiecewiseFunction()
        _maps[k] = f
    f = _maps[k]
    f.Points = opacity_points(volume, t, rng[0], rng[1])
    return f


def color_function(rng, key="cm-lut", points=None):
    """A colour transfer function of `points` (x in [0, 1], r, g, b; default COLOR_POINTS) over rng."""
    import paraview.simple as pvs
    if key not in _maps:
        _maps[key] = pvs.GetColorTransferFunction(key)
    lut = _maps[key]
    cp = COLOR_POINTS if points is None else points
    pts = []
    for i in range(0, len(cp), 4):
        pts += [rng[0] + (rng[1] - rng[0]) * cp[i]] + list(cp[i + 1:i + 4])
    lut.RGBPoints = pts
    lut.ColorSpace = "RGB"
    return lut


def generate(src, volume, t, rng, cam, size, intervals=16, unit=1.0, lut=None):
    """Proxies of `volume` with the family's map at t (colour: `lut`, default color_function)."""
    import paraview.simple as pvs
    g = load_plugin()['ProxyImages'](Input=src, ImageSize=[size, size], NumberOfIntervals=intervals,
                        IsoValues=[], ScalarOpacityFunction=opacity_function(volume, t, rng),
                        ColorTransferFunction=lut or color_function(rng), ScalarOpacityUnitDistance=unit,
                        **cam)
    g.UpdatePipeline()
    return g


def reference(proxy):
    import proxyimages_testing as pit
    _, arrays = pit.fetch_arrays(proxy)
    return arrays["Reference"]


def metrics(pred, ref):
    """SSD (sum of squared RGB differences, colours in [0,1]) and PSNR (peak 1) over all pixels."""
    d = np.asarray(pred, np.float64)[..., :3] - np.asarray(ref, np.float64)[..., :3]
    import proxyimages_testing as pit
    ssd = float(np.sum(d * d))
    return ssd, pit.psnr(np.asarray(pred, np.float64)[..., :3], np.asarray(ref, np.float64)[..., :3], peak=1.0)


def predict(model, volume, t, rng, propagation=2):
    import paraview.simple as pvs
    import proxyimages_testing as pit
    p = load_plugin()['PredictColors'](Input=model, ScalarOpacityFunction=opacity_function(volume, t, rng, key="pred-%s-%g" % (volume, t)),
                          Propagation=propagation)
    t0 = time.perf_counter()
    p.UpdatePipeline()
    wall = time.perf_counter() - t0
    data, arrays = pit.fetch_arrays(p)
    fd = data.GetFieldData()
    core = fd.GetArray("PredictionSeconds").GetValue(0)
    clamped = fd.GetArray("PredictionClampedFraction").GetValue(0)
    pvs.Delete(p)
    return arrays["Predicted"], core, wall, clamped


# ---------------------------------------------------------------------------------------------
# Error decomposition helpers (issue 12): the physics baseline and the true-attenuation path

def centre_colours(data):
    """(L, 3): the generating colour map (GenerationColorTable) at each interval's centre, with
    the linear interpolation of the generator's tables (what Color Model's residual form uses)."""
    import proxyimages_testing as pit
    edges = pit.field_array(data, "IntervalEdges")
    lo, hi = pit.field_array(data, "GenerationTableRange")[:2]
    table = pit.field_array(data, "GenerationColorTable").reshape(-1, 3)
    x = (0.5 * (edges[:-1] + edges[1:]) - lo) / (hi - lo) * (len(table) - 1)
    return np.stack([np.interp(x, np.arange(len(table)), table[:, c]) for c in range(3)], axis=1)


def extinction_ratios(edges, lo, hi, old, new, samples=64):
    """s_k = mean sigma_new / mean sigma_old over each interval (AttenuationPropagation::SetMaps)."""
    def lerp(t, s):
        return np.interp((s - lo) / (hi - lo) * (len(t) - 1), np.arange(len(t)), t)
    ratios = np.zeros(len(edges) - 1)
    for k in range(len(edges) - 1):
        s = edges[k] + (edges[k + 1] - edges[k]) * (np.arange(samples) + 0.5) / samples
        so = -np.log1p(-np.clip(lerp(old, s), 0.0, 1.0 - 1e-7)).sum()
        sn = -np.log1p(-np.clip(lerp(new, s), 0.0, 1.0 - 1e-7)).sum()
        ratios[k] = sn / so if so > 0 else 0.0
    return ratios


def propagate_mixed(att, ratios):
    """The mixed propagation (the default) of attenuation (..., L) with extinction ratios s_k."""
    a = np.maximum(np.asarray(att, np.float64), 0.0)
    A = a.sum(-1, keepdims=True)
    S = (a * ratios).sum(-1, keepdims=True)
    tau = np.minimum(13.815510557964274, -np.log1p(-np.minimum(A, 1.0)))
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(S > 0, -np.expm1(-tau * S / np.where(A > 0, A, 1.0)) / np.where(S > 0, S, 1.0), 0.0)
    return a * ratios * f


def propagated_attenuation(proxies_data, proxies_arrays, new_table):
    """The generating proxies' Attenuation propagated (mixed) to an opacity table of the same range."""
    import proxyimages_testing as pit
    edges = pit.field_array(proxies_data, "IntervalEdges")
    lo, hi = pit.field_array(proxies_data, "GenerationTableRange")[:2]
    old = pit.field_array(proxies_data, "GenerationOpacityTable")
    return propagate_mixed(proxies_arrays["Attenuation"], extinction_ratios(edges, lo, hi, old, new_table))


def with_model(model_proxy, proxies_proxy, name="with-model"):
    """A producer of `proxies_proxy`'s data carrying `model_proxy`'s colour model: Predict Colors
    on it with the proxies' own map predicts from their TRUE attenuation (no propagation)."""
    from paraview import servermanager
    import proxyimages_testing as pit
    from vtkmodules.vtkCommonDataModel import vtkImageData
    m = servermanager.Fetch(model_proxy)
    p = servermanager.Fetch(proxies_proxy)
    img = vtkImageData()
    img.ShallowCopy(p)
    fd = img.GetFieldData()
    mfd = m.GetFieldData()
    for i in range(mfd.GetNumberOfArrays()):
        a = mfd.GetAbstractArray(i)
        if a.GetName().startswith("ColorModel"):
            fd.RemoveArray(a.GetName())
            fd.AddArray(a)
    return pit.producer_for(img, name)
