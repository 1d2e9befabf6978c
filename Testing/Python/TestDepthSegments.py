"""Depth-resolved proxies (issue 11 item 1): DepthSegments 'Interval Runs' and 'Equal Opacity'.

On MNI152 (semi-transparent map) and on the analytic nested shells, for both modes and
MaximumSegments S = 4 and 16, checked in numpy:
- compositing SegmentColor front to back in slot order reproduces Reference (max |diff| per
  channel within FLOAT_TOL: float32 storage of S slots plus the hidden matter below a
  transmittance of 1e-6 that segments drop);
- SegmentCount in 0..S, used slots first; unused slots are colour 0 and depth -1; near <= far,
  segments in depth order without overlap, depths inside the volume's depth range along the ray;
  colours premultiplied (rgb <= alpha <= 1);
- pixels that miss the volume have no segment (a ray that sees nothing);
- field data DepthSegments / MaximumSegments; with 'Off' no segment array nor field, and the
  other arrays equal Off's to 1e-6 (segments let a saturated ray finish its open run);
- a volume with NaN voxels and a saturating map (opacity 1): still finite, still equal to
  Reference;
- MaximumSegments out of range is refused with an error (no output).
Prints the segment-count histogram of every run.
"""
import os
import sys

import numpy as np
import paraview.simple
from paraview.simple import CreatePiecewiseFunction, GetColorTransferFunction

import proxyimages_testing as pit

check = pit.check
paraview.simple._DisableFirstRenderCameraReset()
pit.load_plugin(globals())

# Measured (this machine): max |composite - Reference| 2.75e-7 (NaN voxels, saturating map), 5e-8 to
# 8e-8 elsewhere: float32 of S slots composited, plus dropped hidden matter (< 1e-6); held to 3e-6.
FLOAT_TOL = 3e-6


def composite(color, count):
    """Front-to-back composite of the segments in slot order (float64)."""
    h, w, comps = color.shape
    S = comps // 4
    seg = color.reshape(h, w, S, 4).astype(np.float64)
    out = np.zeros((h, w, 4))
    for k in range(S):
        used = (count[..., 0] > k)[..., None]
        out += np.where(used, (1.0 - out[..., 3:4]) * seg[:, :, k, :], 0.0)
    return out


def check_segments(label, arrays, S, depth_range=None):
    color, depth, count = arrays["SegmentColor"], arrays["SegmentDepth"], arrays["SegmentCount"]
    ref = arrays["Reference"].astype(np.float64)
    h, w, _ = ref.shape
    check(color.shape == (h, w, 4 * S) and depth.shape == (h, w, 2 * S) and count.shape == (h, w, 1),
          "%s: array shapes for S = %d" % (label, S))
    for name in ("SegmentColor", "SegmentDepth", "SegmentCount"):
        check(np.all(np.isfinite(arrays[name])), "%s: %s finite" % (label, name))
    n = count[..., 0]
    check(np.all((n >= 0) & (n <= S) & (n == np.round(n))), "%s: SegmentCount in 0..%d" % (label, S))
    seg = color.reshape(h, w, S, 4)
    dep = depth.reshape(h, w, S, 2)
    slot = np.arange(S)[None, None, :]
    used = slot < n[..., None]
    check(np.all(seg[~used] == 0.0) and np.all(dep[~used] == -1.0),
          "%s: unused slots are colour 0 and depth -1" % label)
    check(np.all(seg[used][:, 3] > 0.0) and np.all(seg[used][:, 3] <= 1.0) and
          np.all(seg[used][:, :3] <= seg[used][:, 3:4] + 1e-6), "%s: used slots premultiplied, alpha in (0, 1]" % label)
    near, far = dep[..., 0], dep[..., 1]
    check(np.all(near[used] <= far[used]), "%s: near <= far" % label)
    both = used[..., 1:] & used[..., :-1]
    check(np.all(far[..., :-1][both] <= near[..., 1:][both] + 1e-3),
          "%s: segments in depth order, not overlapping" % label)
    if depth_range is not None:
        check(np.all(near[used] >= depth_range[0] - 1e-3) and np.all(far[used] <= depth_range[1] + 1e-3),
              "%s: depths inside the volume's depth range [%.1f, %.1f]" % (label, depth_range[0], depth_range[1]))
    err = float(np.max(np.abs(composite(color, count) - ref)))
    check(err <= FLOAT_TOL, "%s: compositing the segments in slot order gives Reference (max |diff| %.2e <= %g)"
          % (label, err, FLOAT_TOL))
    opaque = ref[..., 3] > 0
    check(np.all(n[~opaque] == 0), "%s: pixels that see nothing have no segment" % label)
    hist = np.bincount(n.astype(int).ravel(), minlength=S + 1)
    print("%s: segment-count histogram (0..%d): %s; mean over pixels with matter %.2f"
          % (label, S, hist.tolist(), float(n[opaque].mean()) if np.any(opaque) else 0.0))
    return err


def generate(src, maps, camera, image, mode, S, iso=(), **extra):
    gen = ProxyImages(Input=src)
    gen.ImageSize = list(image)
    gen.IsoValues = list(iso)  # depth layers keep the ray going after saturation: segments agree
    gen.NumberOfIntervals = 16
    gen.ScalarOpacityFunction, gen.ColorTransferFunction = maps
    gen.CameraPosition, gen.CameraFocalPoint, gen.CameraViewUp = camera
    gen.CameraViewAngle = 30.0
    gen.DepthSegments = mode
    gen.MaximumSegments = S
    for k, v in extra.items():
        setattr(gen, k, v)
    gen.UpdatePipeline()
    data, arrays = pit.fetch_arrays(gen)
    return gen, data, arrays


def depth_range_of(image, camera):
    b = np.array(image.GetBounds())
    corners = np.array([[b[i], b[2 + j], b[4 + k]] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    d = np.linalg.norm(corners - np.array(camera[0]), axis=1)
    return (0.0, float(d.max()))


worst = 0.0
# ---- MNI152, semi-transparent map --------------------------------------------------------------
mni = pit.read_mni152()
producer = pit.producer_for(mni, "mni152")
lo, hi = mni.GetScalarRange()
b = np.array(mni.GetBounds())
center = 0.5 * (b[0::2] + b[1::2])
diag = float(np.linalg.norm(b[1::2] - b[0::2]))
pwf = CreatePiecewiseFunction(Points=[lo, 0.0, 0.5, 0.0, 0.2 * hi, 0.0, 0.5, 0.0, 0.45 * hi, 0.25, 0.5, 0.0,
                                      0.6 * hi, 0.05, 0.5, 0.0, hi, 0.8, 0.5, 0.0])
lut = GetColorTransferFunction("SegmentsMNI")
lut.RGBPoints = [lo, 0.1, 0.1, 0.8, 0.4 * hi, 0.9, 0.5, 0.1, hi, 1.0, 1.0, 1.0]
cam = (list(center + diag * np.array([0.6, -1.0, 0.45])), list(center), [0.0, 0.0, 1.0])
gen, _, off = generate(producer, (pwf, lut), cam, (96, 80), "Off", 16, iso=[0.2 * hi, 0.55 * hi],
                      ScalarOpacityUnitDistance=8.0)
paraview.simple.Delete(gen)
for mode in ("Interval Runs", "Equal Opacity"):
    for S in (4, 16):
        gen, data, arrays = generate(producer, (pwf, lut), cam, (96, 80), mode, S, iso=[0.2 * hi, 0.55 * hi],
                                     ScalarOpacityUnitDistance=8.0)
        # Segments let a saturated ray go on to the end of its open run: Reference changes by
        # less than the 1e-6 left behind; every other array is the same.
        d = max(float(np.max(np.abs(arrays[k].astype(np.float64) - off[k]))) for k in off)
        check(sorted(off) == sorted(k for k in arrays if not k.startswith("Segment")) and d <= 1e-6,
              "MNI152 %s S=%d: the other arrays equal DepthSegments Off's (max |diff| %.1e)" % (mode, S, d))
        worst = max(worst, check_segments("MNI152 %s S=%d" % (mode, S), arrays, S, depth_range_of(mni, cam)))
        check(pit.field_array(data, "DepthSegments") == [mode] and
              int(pit.field_array(data, "MaximumSegments")[0]) == S,
              "MNI152 %s S=%d: field data DepthSegments, MaximumSegments" % (mode, S))
        paraview.simple.Delete(gen)

# ---- Analytic nested shells, and Off --------------------------------------------------------------
shells = ProxyAnalyticVolume(Shape="Nested Shells", Dimensions=[48, 44, 40])
shells.UpdatePipeline()
shells_image = paraview.simple.servermanager.Fetch(shells)
slo, shi = shells_image.GetScalarRange()
spwf = CreatePiecewiseFunction(Points=[slo, 0.02, 0.5, 0.0, 0.5 * (slo + shi), 0.5, 0.5, 0.0, shi, 0.1, 0.5, 0.0])
slut = GetColorTransferFunction("SegmentsShells")
slut.RGBPoints = [slo, 0.2, 0.3, 0.9, 0.5 * (slo + shi), 0.9, 0.9, 0.3, shi, 0.9, 0.1, 0.1]
sb = np.array(shells_image.GetBounds())
sc = 0.5 * (sb[0::2] + sb[1::2])
scam = (list(sc + np.array([60.0, -45.0, 70.0])), list(sc), [0.0, 0.0, 1.0])
for mode in ("Interval Runs", "Equal Opacity"):
    for S in (4, 16):
        gen, data, arrays = generate(shells, (spwf, slut), scam, (64, 56), mode, S,
                                     iso=[0.5 * (slo + shi)] if S == 4 else (), ScalarOpacityUnitDistance=3.0)
        worst = max(worst, check_segments("shells %s S=%d" % (mode, S), arrays, S, depth_range_of(shells_image, scam)))
        if S == 16:
            n = arrays["SegmentCount"][..., 0]
            check(n.max() >= 3, "shells %s: rays through nested shells have several segments (max %d)"
                  % (mode, n.max()))
        paraview.simple.Delete(gen)
gen, data, arrays = generate(shells, (spwf, slut), scam, (64, 56), "Off", 16)
check(not any(k.startswith("Segment") for k in arrays) and
      data.GetFieldData().GetAbstractArray("DepthSegments") is None,
      "DepthSegments Off: no segment arrays, no DepthSegments field")
paraview.simple.Delete(gen)

# ---- NaN voxels and saturated opacity ------------------------------------------------------------
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402

nan_image = vtkImageData()
nan_image.DeepCopy(shells_image)
vals = vtk_to_numpy(nan_image.GetPointData().GetScalars()).astype(np.float32).copy()
vals[::17] = np.nan
vals[5000:5400] = np.inf
arr = numpy_to_vtk(vals, deep=1)
arr.SetName("shells")
nan_image.GetPointData().SetScalars(arr)
nan_src = pit.producer_for(nan_image, "nan_shells")
opaque = CreatePiecewiseFunction(Points=[slo, 0.0, 0.5, 0.0, 0.5 * (slo + shi), 1.0, 0.5, 0.0, shi, 1.0, 0.5, 0.0])
gen, _, off = generate(nan_src, (opaque, slut), scam, (48, 40), "Off", 4, iso=[0.8 * shi],
                      ScalarOpacityUnitDistance=0.5)
paraview.simple.Delete(gen)
for mode in ("Interval Runs", "Equal Opacity"):
    gen, data, arrays = generate(nan_src, (opaque, slut), scam, (48, 40), mode, 4, iso=[0.8 * shi],
                                 ScalarOpacityUnitDistance=0.5)
    worst = max(worst, check_segments("NaN voxels, saturating %s" % mode, arrays, 4))
    d = max(float(np.max(np.abs(arrays[k].astype(np.float64) - off[k]))) for k in off)
    check(d <= 1e-6, "NaN voxels, saturating %s: the other arrays equal Off's (max |diff| %.1e)" % (mode, d))
    check(float(arrays["Reference"][..., 3].max()) > 0.999, "saturating map reaches opacity 1")
    paraview.simple.Delete(gen)

# ---- Bad input -------------------------------------------------------------------------------------
from vtkmodules.vtkCommonCore import vtkObject  # noqa: E402

bad = ProxyImages(Input=shells, ImageSize=[16, 16], IsoValues=[], DepthSegments="Interval Runs")
bad.MaximumSegments = 0  # outside the XML's range domain: the filter refuses it
prev = vtkObject.GetGlobalWarningDisplay()
vtkObject.GlobalWarningDisplayOff()
bad.UpdatePipeline()
vtkObject.SetGlobalWarningDisplay(prev)
check(paraview.simple.servermanager.Fetch(bad).GetNumberOfPoints() == 0,
      "MaximumSegments 0 is refused (empty output, error)")
paraview.simple.Delete(bad)

print("TestDepthSegments: worst |composite - Reference| %.2e" % worst)
sys.stdout.flush()
os._exit(0)
