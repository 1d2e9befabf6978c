"""Volume distortion proxies at their own camera show what the pinhole view shows (issue 11,
item 5), over ALL pixels.

The distortion camera's rays meet the pinhole rays at the depth DistortionNearDepth and bend
towards the pole beyond it. With that depth at the volume's nearest corner the rays near the
frame's edge ran inside the pinhole frame deeper down and missed its rim (the lowest part of a
head that fills the frame); the generator now puts it at the farthest corner, so nearer depths
are seen beyond the frame and nothing the pinhole frame holds is missed. The synthesis of
their layers closes the gaps that dropped (silhouette) triangles and the warp leave in the
pinhole image (ProxyGeometry's CloseDistortionGaps) and draws the triangles the silhouette
test dropped at depth jumps (BuildLayerSurface's fillJumps), so the front layer has no holes
where the inner layer would show through.

Here distortion proxies (k = 0, 0.3, 1, 2 and a very large 50) are shown at their own camera in
the Layers colouring (unlit, layer opacities 0.6 and 1, two isovalues) and compared with the
perspective proxies of the same camera shown the same way (the exact pinhole layers):
- coverage: the pixels both images hit over the pixels either image hits (the old test's depth
  correlation over the pixels both hit could not see a missing rim or holes);
- PSNR of the colour over all pixels;
- every float render target finite (CheckRenderTargets).
Scenes: the nested shells framed with a margin; the same with the volume filling the frame (the
frame cuts it); a camera inside the volume; asymmetric blobs at the edge of the frame (rays at
the frame's edge graze them); a constant volume (hard case: nothing to draw). The floors are
the measured values minus a stated margin (see FLOORS, with the values before the fixes: every
scene but the framed one failed by far before the first).
"""
import os
import sys

import numpy as np

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())

W, H = 128, 128
N = 64
C = (N - 1) / 2.0
COLORS = [[0.9, 0.6, 0.3], [0.2, 0.5, 0.9]]
OPACITIES = [0.6, 1.0]
KS = [0.0, 0.3, 1.0, 2.0, 50.0]

shells = ProxyAnalyticVolume(Shape="Nested Shells", Dimensions=[N, N, N])
blobs = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[N, N, N])


def constant_volume(value):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk

    image = vtkImageData()
    image.SetDimensions(N, N, N)
    scalars = numpy_to_vtk(np.full(N * N * N, value, dtype=np.float32), deep=1)
    scalars.SetName("constant")
    image.GetPointData().SetScalars(scalars)
    return T.producer_for(image, "constant")


constant = constant_volume(0.5)
centre = [C, C, C]
up = [0.0, 1.0, 0.0]
# name: (volume, isovalues, camera position, focal point)
SCENES = {
    "framed": (shells, [0.5, 0.8], [C + 20.0, C + 30.0, C + 170.0], centre),
    "fills the frame": (shells, [0.5, 0.8], [C + 12.0, C + 18.0, C + 80.0], centre),
    "inside": (shells, [0.5, 0.8], [C + 4.0, C + 3.0, C + 6.0], [C - 10.0, C - 5.0, C - 40.0]),
    "grazing": (blobs, [0.3, 0.6], [C + 20.0, C + 30.0, C + 120.0], [C + 22.0, C + 18.0, C]),
    # A constant volume, one isovalue at its value and one above it: no surface to draw (or
    # one everywhere); nothing may break and the two cameras must agree.
    "constant": (constant, [0.5, 0.8], [C + 20.0, C + 30.0, C + 170.0], centre),
}
EMPTY_OK = {"constant"}
# Floors: (coverage, PSNR dB, most missed fraction of the pinhole view's pixels), each the worst
# over k measured on this machine (llvmpipe) with a margin. Measured worst now (2026-12-17: the
# outline smoothed by a line fit through the neighbours, the outline triangles of blocks with
# three hits, and the outline move of grazing rim vertices) / with the mean-offset smoothing / without the outline smoothing / with the
# first gap closing only (z0 at the farthest depth, CloseDistortionGaps) / before both (the old
# near-depth framing, no gap closing):
#   framed:          coverage 0.9937 / 0.9919 / 0.9906 / 0.9909 / 0.9683,
#                    PSNR 34.86 / 34.07 / 33.18 / 33.47 / 27.50 dB,
#                    missed 0.29% / 0.52% / 0.29% / 0.39% / 3.2%
#   fills the frame: coverage 0.9986 / 0.9987 / 0.9989 / 0.9955 / 0.4504,
#                    PSNR 34.48 / 34.55 / 35.43 / 30.42 / 7.76 dB,
#                    missed 0.12% / 0.11% / 0.09% / 0.24% / 55%
#   inside:          coverage 1.0000 (all but the last: 0.0010), PSNR inf / inf / inf / 52.01 /
#                    4.81 dB, missed 0% / 0% / 0% / 0% / 99.9%
#   grazing:         coverage 0.9369 / 0.9323 / 0.9388 / 0.9128 / 0.4055,
#                    PSNR 29.92 / 29.62 / 30.11 / 28.62 / 19.39 dB,
#                    missed 4.6% / 5.1% / 4.4% / 8.0% / 59%
#   constant:        nothing hit by either camera (coverage 1, identical images)
# (The worst is k = 50 framed and grazing, k = 2 filling the frame; k = 0.3 / 1 / 2 now give
# 35.65 / 36.27 / 36.21 dB framed and 36.82 / 36.00 / 34.48 dB filling the frame, k = 0 exact
# framed and 43.54 dB filling the frame (before the grazing rim's outline move: 50.33 and 37.59
# dB; the worst values did not change with it). The outline
# smoothing gains 0.6-1.0 dB on MNI152 at 256^2, the benchmark of the target, and 1.7 dB on
# the framed shells, and costs up to 0.9 dB on the shells filling the frame and 0.2 dB on the
# grazing blobs: user-guide-representation.md.) Margins: about 0.006 coverage, 0.6 dB, missed
# about 1.5 times the measured.
FLOORS = {
    "framed": (0.988, 34.2, 0.0045),
    "fills the frame": (0.992, 33.9, 0.002),
    "inside": (0.995, 45.0, 0.005),
    "grazing": (0.930, 29.3, 0.07),
    "constant": (0.995, 45.0, 0.005),
}

view = R.make_view(W, H)


def proxies(volume, model, iso, pos, fp, k=0.0):
    g = ProxyImages(Input=volume, CameraModel=model, IsoValues=iso, ImageSize=[W, H],
                    GenerateAttenuation=0, GenerateReference=0, DistortionStrength=k)
    R.generator_camera(g, pos, fp, up)
    g.UpdatePipeline()
    return g


def layers_image(g, pos, fp):
    d = R.show_proxy(g, view)
    d.Relighting = 0
    d.ProxyColoring = "Layers"
    d.LayerColors = sum(COLORS, [])
    d.LayerOpacities = OPACITIES
    R.set_camera(view, pos, fp, up)
    img = T.capture_view(view).astype(np.float64)
    bad = R.check_targets(d, view)
    Hide(g, view)
    return img, bad


def coverage(a, b):
    """Pixels both images hit over the pixels either hits; the fraction of b's hits a misses."""
    ha, hb = a.max(axis=2) > 0, b.max(axis=2) > 0
    union = (ha | hb).sum()
    missed = int((hb & ~ha).sum())
    return (ha & hb).sum() / union if union else 1.0, int(union), missed, missed / max(hb.sum(), 1)


failures = []


def check(condition, message):
    """Records a failed check (all scenes are measured and printed before the test fails)."""
    print("ok:" if condition else "FAILED:", message)
    sys.stdout.flush()
    if not condition:
        failures.append(message)


out = T.output_dir()
for name, (volume, iso, pos, fp) in SCENES.items():
    pin = proxies(volume, "Perspective", iso, pos, fp)
    truth, _ = layers_image(pin, pos, fp)
    # The pinhole layers shown are the layer composite of the perspective proxies.
    _, a = T.fetch_arrays(pin)
    expected = T.quantize(R.layer_composite(a["Depth"], COLORS, OPACITIES)).astype(np.float64)
    check(T.psnr(truth, expected) >= 45.0, "%s: the pinhole layers are the layer composite" % name)
    if name not in EMPTY_OK:
        check((truth.max(axis=2) > 0).mean() > 0.05, "%s: the pinhole view shows something" % name)
    Delete(pin)
    worst_cover, worst_psnr, worst_missed = 1.0, float("inf"), 0.0
    for k in KS:
        g = proxies(volume, "Volume Distortion", iso, pos, fp, k)
        img, bad = layers_image(g, pos, fp)
        cov, union, missed, missed_frac = coverage(img, truth)
        p = T.psnr(img, truth)
        print("%-16s k=%5.1f: coverage %.4f of %d px (%d px the pinhole view shows are missing), "
              "PSNR %.2f dB, %d non-finite target values" % (name, k, cov, union, missed, p, bad))
        check(bad == 0, "%s k=%g: every render target finite (%d non-finite)" % (name, k, bad))
        check(np.all(np.isfinite(img)), "%s k=%g: finite image" % (name, k))
        worst_cover, worst_psnr = min(worst_cover, cov), min(worst_psnr, p)
        worst_missed = max(worst_missed, missed_frac)
        if out and name == "fills the frame" and k == 2.0:
            T.save_png(os.path.join(out, "distortion_coverage_k2.png"),
                       np.concatenate([truth, img, np.abs(img - truth)], axis=1))
        Delete(g)
    floor_cover, floor_psnr, most_missed = FLOORS[name]
    check(worst_missed <= most_missed,
          "%s: distortion proxies show what the pinhole view shows (at most %.2f%% of its pixels "
          "missing, %.2f%% <= %.2f%%)" % (name, 100 * worst_missed, 100 * worst_missed, 100 * most_missed))
    check(worst_cover >= floor_cover,
          "%s: the same pixels as the pinhole view (coverage %.4f >= %.3f)"
          % (name, worst_cover, floor_cover))
    check(worst_psnr >= floor_psnr,
          "%s: Layers at the own camera against the pinhole layers, all pixels (%.2f dB >= %.1f)"
          % (name, worst_psnr, floor_psnr))

print("%d check(s) failed" % len(failures))
sys.stdout.flush()
os._exit(1 if failures else 0)
