"""View synthesis under rotation (issue 3, paper Fig. 6a).

Proxies made at one camera are shown by the Proxy Image representation at cameras rotated by
0, 15, 30, 45 and 60 degrees about the view up through the focal point. The synthesized front
depth (Encoded Depth output) is compared with the generator's Depth run at the rotated camera
(ground truth): Pearson correlation over the pixels both hit, the coverage ratio, and for the
Reference colouring the PSNR against the generator's Reference at the rotated camera. Done for a
sphere, an asymmetric analytic volume and MNI152. Floors are asserted at 15 and 30 degrees
(measured values, with margin, in Documentation/user-guide-representation.md). Hard cases:
90 and 180 degrees degrade gracefully (a finite, partly covered image, no failure).
"""
import os

import numpy as np

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())

W, H = 192, 160
ANGLES = [0, 15, 30, 45, 60]
# Floors: the values measured at the pass-library rewrite (llvmpipe, deterministic) minus a
# stated margin, so that a real loss fails. Depth correlation: MNI152 0.9935 (15 deg) and 0.9864
# (30 deg), sphere and blobs 1.0000; margin 0.004. MNI152 Reference PSNR with volume synthesis
# (paper 4.3.1): 22.43 and 18.97 dB; gain over the layer-mesh colouring +4.13 and +3.37 dB;
# margin 0.5 dB.
FLOORS = {15: 0.9895, 30: 0.9824}
PSNR_FLOORS = {15: 21.9, 30: 18.4}
PSNR_GAINS = {15: 3.6, 30: 2.8}


def scene_sphere():
    n = 64
    vol = ProxyAnalyticVolume(Shape="Sphere Distance", Dimensions=[n, n, n])
    c = [(n - 1) / 2.0] * 3
    # Opaque inside the sphere of radius 20 (distance below 20), clear outside.
    return "sphere", vol, [20.0], c, [c[0], c[1], c[2] + 160.0], n, [0.0, 0.3, 19.0, 0.3, 20.5, 0.0, 60.0, 0.0]


def scene_blobs():
    n = 64
    vol = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[n, n, n])
    c = [(n - 1) / 2.0] * 3
    return "blobs", vol, [0.35], c, [c[0], c[1], c[2] + 160.0], n, [0.0, 0.0, 0.34, 0.0, 0.4, 0.5, 1.0, 0.8]


def scene_mni():
    reader = T.producer_for(T.read_mni152(), "MNI152")
    c, pos, _, size = R.mni152_face_camera(reader)
    return "MNI152", reader, [60.0], c, pos, size, [0.0, 0.0, 59.0, 0.0, 70.0, 0.6, 255.0, 0.9]


def run(scene):
    name, vol, iso, centre, pos, size, opacity = scene
    up = [0.0, 0.0, 1.0] if name == "MNI152" else [0.0, 1.0, 0.0]
    # Explicit maps, the same objects for the proxies and the ground truth.
    lut = GetColorTransferFunction("RotationTest" + name)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [opacity[0], 0.9, 0.7, 0.5, opacity[-2], 0.3, 0.5, 0.9]
    pwf = GetOpacityTransferFunction("RotationTest" + name)
    pwf.Points = sum([[opacity[i], opacity[i + 1], 0.5, 0.0] for i in range(0, len(opacity), 2)], [])
    # Scalars and ScalarOpacityUnitDistance set explicitly too: their defaults are not the same
    # for every new generator (reported in the issue note).
    scalars = ["POINTS", vol.PointData.keys()[0]]
    gen = ProxyImages(Input=vol, CameraModel="Perspective", IsoValues=iso, ImageSize=[W, H],
                      ColorTransferFunction=lut, ScalarOpacityFunction=pwf, Scalars=scalars,
                      ScalarOpacityUnitDistance=1.0)
    R.generator_camera(gen, pos, centre, up)
    gen.UpdatePipeline()
    view = R.make_view(W, H)
    d = R.show_proxy(gen, view)
    # No rotation warning text in the measured images (TestRepresentationRadiality tests it).
    d.RotationErrorThreshold = 1.0
    truth_gen = ProxyImages(Input=vol, CameraModel="Perspective", IsoValues=iso, ImageSize=[W, H],
                            ColorTransferFunction=lut, ScalarOpacityFunction=pwf, Scalars=scalars,
                            ScalarOpacityUnitDistance=1.0)
    dist = float(np.linalg.norm(np.subtract(pos, centre)))
    lo, hi = dist - size, dist + size
    rows = []
    for angle in ANGLES + [90, 180]:
        rpos = R.rotate_about(pos, centre, up, angle)
        R.set_camera(view, rpos, centre, up)
        synth = R.capture_depth(view, d, lo, hi)
        d.ProxyColoring = "Reference"
        color = T.capture_view(view)
        d.VolumeSynthesis = 0
        mesh_color = T.capture_view(view)
        d.VolumeSynthesis = 1
        d.ProxyColoring = "Layers"
        R.generator_camera(truth_gen, rpos, centre, up)
        _, truth_arrays = T.fetch_arrays(truth_gen)
        truth = R.front_depth(truth_arrays["Depth"])
        r, n = R.correlation(synth, truth)
        cover = np.isfinite(synth).sum() / max(1, np.isfinite(truth).sum())
        p = T.psnr(color, T.quantize(truth_arrays["Reference"][..., :3]))
        pm = T.psnr(mesh_color, T.quantize(truth_arrays["Reference"][..., :3]))
        rows.append((angle, r, cover, p, pm))
        print("%-7s %4d deg  depth correlation %.4f (%d px)  coverage %.3f  Reference PSNR %.2f dB"
              " (volume synthesis), %.2f dB (layer mesh)" % (name, angle, r, n, cover, p, pm))
        T.check(np.all(np.isfinite(mesh_color)), "%s %d deg: the mesh image is finite" % (name, angle))
        if name == "MNI152" and angle in PSNR_FLOORS:
            T.check(p >= PSNR_FLOORS[angle], "MNI152 %d deg: volume synthesis Reference PSNR %.2f >= %.1f dB"
                    % (angle, p, PSNR_FLOORS[angle]))
            T.check(p >= pm + PSNR_GAINS[angle], "MNI152 %d deg: volume synthesis gains %.2f dB >= %.1f over the mesh"
                    % (angle, p - pm, PSNR_GAINS[angle]))
        T.check(np.all(np.isfinite(color)) and color.min() >= 0 and color.max() <= 255,
                "%s %d deg: the image is finite" % (name, angle))
        if angle == 0:
            T.check(r > 0.99999 and abs(cover - 1.0) < 1e-9,
                    "%s: at 0 deg the depth is the generator's (r = %.6f)" % (name, r))
            T.check(p >= 45.0, "%s: at 0 deg the Reference is the generator's (%.2f dB)" % (name, p))
        if angle in FLOORS:
            T.check(r >= FLOORS[angle], "%s %d deg: depth correlation %.4f >= %.2f"
                    % (name, angle, r, FLOORS[angle]))
            T.check(cover > 0.65, "%s %d deg: synthesized coverage %.3f > 0.65" % (name, angle, cover))
        if angle == 90:
            T.check(np.isfinite(synth).sum() > 0, "%s 90 deg: still shows something" % name)
    Delete(truth_gen)
    Delete(d)
    Delete(gen)
    Delete(view)
    return rows


results = {}
for make in [scene_sphere, scene_blobs, scene_mni]:
    scene = make()
    results[scene[0]] = run(scene)

print("\nDepth correlation with the generator at the rotated camera (paper Fig. 6a):")
print("%-8s" % "angle" + "".join("%10s" % k for k in results))
for i, a in enumerate(ANGLES + [90, 180]):
    print("%-8d" % a + "".join("%10.4f" % results[k][i][1] for k in results))
print("\nReference PSNR (dB) at the rotated camera, volume synthesis / layer mesh:")
print("%-8s" % "angle" + "".join("%18s" % k for k in results))
for i, a in enumerate(ANGLES + [90, 180]):
    print("%-8d" % a + "".join("%9.2f /%7.2f" % (results[k][i][3], results[k][i][4]) for k in results))
