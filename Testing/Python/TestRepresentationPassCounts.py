"""Exact pass counts of the Proxy Image pass graph, scene by scene (issue 14, item 5).

For perspective, orthographic and volume-distortion proxies, each with the effects off and on
(relighting, AO, enhancement), and for the Reference colouring (volume synthesis) and colour
prediction, every frame's counter increments of all eight passes are asserted exactly, together
with LastFramePasses (bit i: pass i ran this frame):
- the first frame at the generating camera, a turned view, a re-render with nothing changed;
- an AOMethod switch; a view resize; a new proxy set upstream;
- a colour-map edit; an opacity-map edit without a colour model and with one;
- merged meshes (MeshMergeTolerance, MeshMergeLevels): synthesis and what reads it rerun, the
  levels key nothing while the tolerance is 0, and tolerance 0 again gives the exact pixels.
"""
import os
import sys

import numpy as np

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())
W, H = 96, 80
N = 40
centre = [(N - 1) / 2.0] * 3
pos = [centre[0], centre[1], centre[2] + 120.0]
up = [0.0, 1.0, 0.0]
ALL = R.PASS_COUNTERS
BIT = {n: 1 << i for i, n in enumerate(ALL)}
SHORT = {"SynthesisPassRuns": "synthesis", "NormalsPassRuns": "normals",
         "AmbientOcclusionPassRuns": "ao", "LightingPassRuns": "lighting",
         "EnhancementPassRuns": "enhancement", "CompositePassRuns": "composite",
         "VolumeSynthesisPassRuns": "volume", "PredictionPassRuns": "prediction"}
LONG = {v: k for k, v in SHORT.items()}
# Merged meshes (tolerance 1, 3 levels) against the exact ones, 20 degrees turned: measured
# 39.4 dB (distortion, effects off) to 47.9 dB; floor = the lowest minus 3 dB.
MERGE_FLOOR_DB = 36.0
vol = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[N, N, N])


def expect(d, view, label, passes):
    """Renders one frame; asserts that exactly `passes` (short names) ran, once each."""
    before = R.counters(d)
    Render(view)
    after = R.counters(d)
    delta = {n: after[n] - before[n] for n in ALL}
    want = {n: (1 if SHORT[n] in passes else 0) for n in ALL}
    bits = sum(BIT[LONG[p]] for p in passes)
    got = [SHORT[n] for n in ALL if delta[n]]
    T.check(delta == want and after["LastFramePasses"] == bits,
            "%s: ran %s (LastFramePasses %d), expected exactly %s (%d)"
            % (label, got, after["LastFramePasses"], sorted(passes), bits))


def scene(model, effects):
    tag = "%s, effects %s" % (model, "on" if effects else "off")
    gen = ProxyImages(Input=vol, CameraModel=model, IsoValues=[0.3, 0.6], ImageSize=[W, H],
                      DistortionStrength=0.5)
    R.generator_camera(gen, pos, centre, up)
    gen.CameraParallelScale = N / 2.0
    gen.UpdatePipeline()
    view = R.make_view(W, H)
    R.set_camera(view, pos, centre, up, parallel=(model == "Orthographic"), scale=N / 2.0)
    d = R.show_proxy(gen, view)
    d.Relighting = 1 if effects else 0
    d.AmbientOcclusion = 1 if effects else 0
    d.Enhancement = 1 if effects else 0
    fx = {"normals", "ao", "lighting", "enhancement"} if effects else set()
    identity = model != "Volume Distortion"
    # The first frame at the generating camera: the proxies as they are (a volume distortion
    # camera is always undistorted: synthesis runs), and every proxy-space effect once.
    expect(d, view, tag + ", first frame", fx | {"composite"} | (set() if identity else {"synthesis"}))
    expect(d, view, tag + ", re-render", {"composite"})
    R.set_camera(view, R.rotate_about(pos, centre, up, 20.0), centre, up,
                 parallel=(model == "Orthographic"), scale=N / 2.0)
    moved = {"synthesis", "composite"} | ({"lighting"} if effects else set())
    expect(d, view, tag + ", turned 20 deg", moved)
    expect(d, view, tag + ", turned, re-render", {"composite"})
    # Merged meshes (an approximation): synthesis and its readers rerun; back to exact pixels.
    exact = T.capture_view(view)
    d.MeshMergeLevels = 3
    expect(d, view, tag + ", merge levels without a tolerance", {"composite"})
    d.MeshMergeTolerance = 1.0
    expect(d, view, tag + ", merged meshes", moved)
    merged = T.capture_view(view)
    p = T.psnr(merged, exact)
    print("%s: merged meshes (tolerance 1, 3 levels) %.2f dB from the exact meshes" % (tag, p))
    T.check(MERGE_FLOOR_DB <= p < float("inf"),
            "%s: merged meshes %.2f dB from the exact ones (floor %.1f dB, and not identical)"
            % (tag, p, MERGE_FLOOR_DB))
    d.MeshMergeTolerance = 0.0
    expect(d, view, tag + ", exact meshes again", moved)
    T.check(np.array_equal(T.capture_view(view), exact), tag + ": tolerance 0 is not the exact picture")
    d.MeshMergeLevels = 1
    expect(d, view, tag + ", merge levels back, no tolerance", {"composite"})
    if effects:
        d.AOMethod = "Unsharp Mask"
        expect(d, view, tag + ", AOMethod switch", {"ao", "composite"})
    # A resize drops the view-sized targets: synthesis (and lighting) again, not the proxy space.
    view.ViewSize = [W + 16, H + 8]
    expect(d, view, tag + ", view resized", moved)
    # A colour-map edit (the display colours the layers by the proxies' array): composite only.
    lut = GetColorTransferFunction(d.ColorArrayName[1])
    lut.RGBPoints = [0.0, 0.2, 0.3, 0.9, 1.0, 0.9, 0.4, 0.1]
    expect(d, view, tag + ", colour-map edit", {"composite"})
    # An opacity-map edit with no colour model: nothing to predict, composite only.
    pwf = GetOpacityTransferFunction(d.ColorArrayName[1])
    pwf.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 0.7, 0.5, 0.0]
    expect(d, view, tag + ", opacity-map edit, no model", {"composite"})
    # A new proxy set upstream: everything that depends on the proxies reruns.
    gen.IsoValues = [0.35, 0.6]
    expect(d, view, tag + ", new proxies", moved | fx)
    Delete(d)
    Delete(view)
    Delete(gen)


for model in ["Perspective", "Orthographic", "Volume Distortion"]:
    for effects in [False, True]:
        scene(model, effects)

# Reference colouring (volume synthesis) and colour prediction with a colour model.
import colour_model_testing as C  # noqa: E402

src, rng, cam = C.make_volume("Nested Shells", 48)
train = [C.generate(src, "Nested Shells", t, rng, cam, 96, intervals=8) for t in (0.0, 1.0)]
model = C.load_plugin()["ColorModel"](Input=train, NumberOfClusters=4)
model.UpdatePipeline()
view = R.make_view(96, 96)
d = R.show_proxy(model, view)
d.Relighting = 0
d.ProxyColoring = "Reference"
cpos, cfp, cup = cam["CameraPosition"], cam["CameraFocalPoint"], cam["CameraViewUp"]
R.set_camera(view, cpos, cfp, cup)
# The generating map: the Reference as stored, no prediction.
newmap = C.opacity_function("Nested Shells", 0.0, rng, key="passcounts")
d.ScalarOpacityFunction = newmap
expect(d, view, "model, Reference, generating map and camera", {"composite"})
newmap.Points = C.opacity_points("Nested Shells", 0.5, rng[0], rng[1])
expect(d, view, "model, opacity-map edit", {"prediction", "composite"})
expect(d, view, "model, re-render", {"composite"})
R.set_camera(view, R.rotate_about(cpos, cfp, cup, 15.0), cfp, cup)
expect(d, view, "model, turned 15 deg", {"synthesis", "volume", "composite"})
newmap.Points = C.opacity_points("Nested Shells", 0.3, rng[0], rng[1])
# Volume synthesis reads the predicted Reference: it reruns with the prediction, synthesis not.
expect(d, view, "model, turned, opacity-map edit", {"prediction", "volume", "composite"})
d.VolumeSynthesis = 0
expect(d, view, "model, volume synthesis off", {"composite"})
d.ProxyColoring = "Layers"
# Layers colouring: no prediction, no volume synthesis; synthesis reruns (it carries the
# Reference source pixel only for the Reference colouring).
expect(d, view, "model, Layers colouring", {"synthesis", "composite"})
print("pass counts passed")
sys.stdout.flush()
os._exit(0)
