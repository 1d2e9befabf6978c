"""Hard cases of the Proxy Image representation (issue 3).

Each case asserts something that could fail:
- GLSL camera maths against Filters/Core/ProxyCamera: volume distortion proxies of a sphere at
  their generating camera are undistorted (eq. 3) and reprojected (eq. 4) by the shaders; their
  synthesized depth (Encoded Depth output) is compared with the Depth of a perspective generator
  run at the same camera, which the CPU computes with ProxyCamera. Also at the pole pixel (the
  image centre, where the distortion radius is 0).
- Depth discontinuities: with relighting, AO and enhancement on, every float render target is
  finite (CheckRenderTargets reads them back), including at silhouettes.
- Rotations by 90 and 180 degrees with every effect and both colourings: no NaN/Inf in any float
  render target, not only in the 8-bit image.
- Empty layers: an isovalue outside the scalar range gives a layer with no hit; the display is
  the same as without it.
- A single-pixel object: drawn at the generating camera, finite everywhere when rotated.
- Proxies with no Distortion (perspective camera) still synthesize rotated views.
"""
import numpy as np

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())
W, H = 160, 128
N = 64
centre = [(N - 1) / 2.0] * 3
pos = [centre[0], centre[1], centre[2] + 160.0]
up = [0.0, 1.0, 0.0]
view = R.make_view(W, H)


def nonfinite(d):
    return R.check_targets(d, view)


def generator(vol, model, iso, camera_pos=pos, k=None):
    gen = ProxyImages(Input=vol, CameraModel=model, IsoValues=iso, ImageSize=[W, H])
    R.generator_camera(gen, camera_pos, centre, up)
    if k is not None:
        gen.DistortionStrength = k
    gen.UpdatePipeline()
    return gen


sphere = ProxyAnalyticVolume(Shape="Sphere Distance", Dimensions=[N, N, N])
blobs = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[N, N, N])
dist = 160.0
# Largest interior depth difference between the GLSL reprojection of volume distortion proxies
# and the CPU (ProxyCamera) perspective depth, voxels: measured (see the printout), with margin.
ERR_MAX = 0.08  # measured 0.044 (mean 0.006) on llvmpipe
lo, hi = dist - 40.0, dist + 40.0

# ---- GLSL camera maths vs ProxyCamera (CPU), and the pole pixel ----
vd = generator(sphere, "Volume Distortion", [20.0], k=0.5)
persp = generator(sphere, "Perspective", [20.0])
_, pa = T.fetch_arrays(persp)
truth = R.front_depth(pa["Depth"])
d = R.show_proxy(vd, view)
R.set_camera(view, pos, centre, up)
synth = R.capture_depth(view, d, lo, hi)
both = np.isfinite(synth) & np.isfinite(truth)
# Interior pixels: 3 pixels inside the sphere's outline, away from the rim where the mesh's
# linear triangles and the exact sphere differ by more than the camera maths could.
interior = np.isfinite(truth)
for _ in range(3):
    interior = interior & np.roll(interior, 1, 0) & np.roll(interior, -1, 0) & np.roll(interior, 1, 1) & np.roll(interior, -1, 1)
inner = interior & both
err = np.abs(synth - truth)[inner]
print("volume distortion -> pinhole: %d pixels (%d interior), interior depth error max %.5f mean %.6f (voxels)"
      % (both.sum(), inner.sum(), err.max(), err.mean()))
T.check(both.sum() > 0.9 * np.isfinite(truth).sum(), "the undistorted view covers the sphere (%d of %d)"
        % (both.sum(), np.isfinite(truth).sum()))
T.check(inner.sum() > 0.7 * both.sum() and err.max() < ERR_MAX,
        "GLSL undistort/reproject matches ProxyCamera: interior max error %.5f < %.3f voxel" % (err.max(), ERR_MAX))
pole = (H // 2, W // 2)
T.check(np.isfinite(synth[pole]) and abs(synth[pole] - truth[pole]) < 0.02,
        "pole pixel: depth %.4f vs %.4f" % (synth[pole], truth[pole]))
d.Relighting = 1
d.AmbientOcclusion = 1
d.Enhancement = 1
bad = nonfinite(d)
T.check(bad == 0, "volume distortion proxies, all effects: %d non-finite target values" % bad)
Delete(d)
Delete(vd)
Delete(persp)

# ---- silhouettes, 90 and 180 degrees, every effect, both colourings ----
gen = generator(blobs, "Perspective", [0.35, 0.6])
d = R.show_proxy(gen, view)
d.Relighting = 1
d.RelightReference = 1  # the Reference colouring is relit too
d.Specular = 0.5
d.AmbientOcclusion = 1
d.Enhancement = 1
for coloring in ["Layers", "Reference"]:
    d.ProxyColoring = coloring
    for angle in [0, 30, 90, 180]:
        R.set_camera(view, R.rotate_about(pos, centre, up, angle), centre, up)
        bad = nonfinite(d)
        img = T.capture_view(view)
        print("blobs %s %3d deg: %d non-finite target values, %d lit pixels" % (coloring, angle, bad, (img.max(axis=2) > 0).sum()))
        T.check(bad == 0, "blobs %s %d deg: float render targets are finite (%d bad)" % (coloring, angle, bad))
        T.check(np.all(np.isfinite(img)), "blobs %s %d deg: the image is finite" % (coloring, angle))
# The test would be empty if nothing was checked: the targets were read at all.
d.UpdatePropertyInformation()
T.check(int(d.GetPropertyValue("NonFiniteTargetValues")) == 0, "the target check ran")
Delete(d)
Delete(gen)

# ---- empty layers ----
one = generator(sphere, "Perspective", [20.0])
two = generator(sphere, "Perspective", [20.0, 1000.0])  # 1000 is outside the range: no hit
_, ta = T.fetch_arrays(two)
T.check(np.all(ta["Depth"][..., 1] == -1.0), "the second layer is empty")
imgs = []
for g in [one, two]:
    d = R.show_proxy(g, view)
    d.LayerColors = [0.9, 0.6, 0.3, 0.2, 0.5, 0.9]
    d.LayerOpacities = [1.0, 1.0]
    d.Relighting = 1
    R.set_camera(view, R.rotate_about(pos, centre, up, 20), centre, up)
    T.check(nonfinite(d) == 0, "empty layer: finite targets")
    imgs.append(T.capture_view(view))
    Hide(g, view)
    Delete(d)
p = T.psnr(imgs[0], imgs[1])
T.check((imgs[0].max(axis=2) > 0).sum() > 100 and p >= 45.0,
        "an empty layer changes nothing (PSNR %.1f dB between one and two isovalues)" % p)
Delete(one)
Delete(two)

# ---- a single-pixel object ----
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

img = vtkImageData()
img.SetDimensions(N, N, N)
a = np.zeros(N * N * N, np.float32)
a[(N // 2) * N * N + (N // 2) * N + N // 2] = 1.0  # one voxel
arr = numpy_to_vtk(a, deep=1)
arr.SetName("Scalars")
img.GetPointData().SetScalars(arr)
dot = T.producer_for(img, "Dot")
far = [centre[0], centre[1], centre[2] + 250.0]  # the voxel is about a pixel from here
g = generator(dot, "Perspective", [0.2], camera_pos=far)
_, da = T.fetch_arrays(g)
hits = int((da["Depth"][..., 0] >= 0).sum())
print("single-pixel object: %d pixels hit" % hits)
T.check(1 <= hits <= 4, "the object covers 1 to 4 proxy pixels (%d)" % hits)
d = R.show_proxy(g, view)
d.Relighting = 1
d.AmbientOcclusion = 1
d.Enhancement = 1
R.set_camera(view, far, centre, up)
shown = T.capture_view(view)
T.check(((shown.max(axis=2) > 0) == (da["Depth"][..., 0] >= 0)).all(),
        "at the generating camera exactly the hit pixels are drawn")
T.check(nonfinite(d) == 0, "single pixel at the generating camera: finite targets")
R.set_camera(view, R.rotate_about(far, centre, up, 30), centre, up)
T.check(nonfinite(d) == 0, "single pixel rotated: finite targets")
Delete(d)
Delete(g)

# ---- no Distortion (perspective proxies) under rotation ----
gen = generator(blobs, "Perspective", [0.35])
truth_gen = generator(blobs, "Perspective", [0.35])
d = R.show_proxy(gen, view)
for angle in [15, 30]:
    rpos = R.rotate_about(pos, centre, up, angle)
    R.set_camera(view, rpos, centre, up)
    s = R.capture_depth(view, d, lo, hi)
    R.generator_camera(truth_gen, rpos, centre, up)
    _, tr = T.fetch_arrays(truth_gen)
    r, n = R.correlation(s, R.front_depth(tr["Depth"]))
    print("perspective proxies (no Distortion) %d deg: depth correlation %.4f over %d px" % (angle, r, n))
    T.check(r > 0.99 and n > 100, "no Distortion, %d deg: synthesis works (r %.4f)" % (angle, r))
print("hard cases passed")
