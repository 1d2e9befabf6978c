"""The GLSL colour-prediction pass of the Proxy Image representation (issue 4, paper 6.3).

Proxies with a colour model (Color Model on 3 training images, K = 24, L = 16) shown as a Proxy
Image predict the volume rendering under the display's ScalarOpacityFunction. Asserts:
- the generating map (or no opacity change): no prediction pass, no prediction shader;
- a new map: the prediction pass and the composite run once, no synthesis;
- the GLSL float target equals the C++ path (ColorModel::Predict) to 1e-3 on every value at the
  generating camera (CheckRenderTargets readback: PredictionMaxDifference, PredictionMismatches),
  no NaN/Inf in any target;
- the view shows Predict Colors' Predicted array (8-bit capture, the CPU filter on the same map);
- unchanged map: no rerun; editing the map's points: one rerun;
- at a rotated (synthesized) view with ambient occlusion: rotation reruns synthesis, not the
  prediction; a map change there reruns the prediction and the composite (and the volume
  synthesis that looks the colour up), not the layer synthesis, normals or AO;
- ColorPrediction off shows the stored Reference.
"""
import numpy as np

import colour_model_testing as cmt
import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())
ns = cmt.load_plugin()

S = 128
volume = "Asymmetric Blobs"
src, rng, cam = cmt.make_volume(volume, dims=64)


def gen(t):
    g = ns["ProxyImages"](Input=src, ImageSize=[S, S], NumberOfIntervals=16, IsoValues=[0.5],
                          ScalarOpacityFunction=cmt.opacity_function(volume, t, rng),
                          ColorTransferFunction=cmt.color_function(rng), ScalarOpacityUnitDistance=1.0,
                          **cam)
    g.UpdatePipeline()
    return g


gens = [gen(t) for t in (0.0, 0.5, 1.0)]
model = ns["ColorModel"](Input=gens, NumberOfClusters=24)
model.UpdatePipeline()

view = R.make_view(S, S)
R.set_camera(view, cam["CameraPosition"], cam["CameraFocalPoint"], cam["CameraViewUp"])
d = R.show_proxy(model, view)
d.ProxyColoring = "Reference"
genmap = cmt.opacity_function(volume, 0.0, rng)
d.ScalarOpacityFunction = genmap

COUNTERS = ["PredictionPassRuns", "SynthesisPassRuns", "NormalsPassRuns", "AmbientOcclusionPassRuns",
            "CompositePassRuns", "VolumeSynthesisPassRuns", "ShadersCompiled"]


def frame():
    d.UpdatePropertyInformation()
    before = {n: int(d.GetPropertyValue(n)) for n in COUNTERS}
    Render(view)
    d.UpdatePropertyInformation()
    return {n: int(d.GetPropertyValue(n)) - before[n] for n in COUNTERS}


def ran(delta):
    return sorted(n for n in COUNTERS if n != "ShadersCompiled" and delta[n] > 0)


Render(view)
d.SMProxy.InvokeCommand("ResetPassCounters")
delta = frame()
d.UpdatePropertyInformation()
T.check(ran(delta) == ["CompositePassRuns"] and int(d.GetPropertyValue("PredictionActive")) == 0,
        "generating map: no prediction pass (%s)" % ran(delta))
T.check(delta["ShadersCompiled"] == 0, "generating map: no shader compiled (%d)" % delta["ShadersCompiled"])
stored = T.capture_view(view)

# A new map: prediction + composite.
newmap = cmt.opacity_function(volume, 0.75, rng, key="prediction-new")
d.ScalarOpacityFunction = newmap
delta = frame()
T.check(ran(delta) == ["CompositePassRuns", "PredictionPassRuns"] and delta["PredictionPassRuns"] == 1,
        "new map: prediction and composite once (%s)" % ran(delta))
T.check(delta["ShadersCompiled"] == 1, "new map: one prediction shader compiled (%d)" % delta["ShadersCompiled"])

# GLSL float target against the C++ path, same inputs.
d.UpdatePropertyInformation()
checks = int(d.GetPropertyValue("TargetChecks"))
d.InvokeCommand("CheckRenderTargets")
delta = frame()
d.UpdatePropertyInformation()
T.check(int(d.GetPropertyValue("TargetChecks")) == checks + 1, "a fresh target check ran")
maxdiff = float(d.GetPropertyValue("PredictionMaxDifference"))
mism = int(d.GetPropertyValue("PredictionMismatches"))
print("GLSL vs C++ prediction: max |difference| %.3g, values over 1e-3: %d" % (maxdiff, mism))
T.check(0.0 <= maxdiff <= 1e-3 and mism == 0, "GLSL prediction == C++ to 1e-3 (%.3g, %d)" % (maxdiff, mism))
T.check(int(d.GetPropertyValue("NonFiniteTargetValues")) == 0, "no NaN/Inf in the targets")
T.check(delta["PredictionPassRuns"] == 0, "unchanged map: no prediction rerun")

# The view against Predict Colors (CPU filter) on the same map, 8-bit.
pc = ns["PredictColors"](Input=model, ScalarOpacityFunction=newmap)
pc.UpdatePipeline()
_, arrays = T.fetch_arrays(pc)
expected = T.quantize(arrays["Predicted"][..., :3])
img = T.capture_view(view)
err = np.abs(img - expected)
print("view vs PredictColors: max %.0f levels, mean %.4f; vs stored Reference: mean %.3f" % (
    err.max(), err.mean(), np.abs(stored - expected).mean()))
T.check(err.max() <= 1.0, "the view shows the predicted colours (max %.0f levels)" % err.max())
T.check(np.abs(img - stored).mean() > 10 * max(err.mean(), 1e-3), "the prediction differs from the stored Reference")

# Issue 12: the twins on the paper's form too (the default above is the Residual form), and on a
# new map that is all zero (Predict Colors took it for the generating map; both now give 0).
def twin_check(label):
    d.UpdatePropertyInformation()
    n0 = int(d.GetPropertyValue("TargetChecks"))
    d.InvokeCommand("CheckRenderTargets")
    frame()
    d.UpdatePropertyInformation()
    md = float(d.GetPropertyValue("PredictionMaxDifference"))
    mm = int(d.GetPropertyValue("PredictionMismatches"))
    print("%s: GLSL vs C++ max |difference| %.3g, values over 1e-3: %d" % (label, md, mm))
    T.check(int(d.GetPropertyValue("TargetChecks")) == n0 + 1 and 0.0 <= md <= 1e-3 and mm == 0,
            "%s: GLSL prediction == C++ to 1e-3 (%.3g, %d)" % (label, md, mm))


zero = cmt.opacity_function(volume, 0.0, rng, key="prediction-zero")
zero.Points = [rng[0], 0.0, 0.5, 0.0, rng[1], 0.0, 0.5, 0.0]
d.ScalarOpacityFunction = zero
frame()
twin_check("all-zero map")
pz = ns["PredictColors"](Input=model, ScalarOpacityFunction=zero)
pz.UpdatePipeline()
T.check(np.all(T.fetch_arrays(pz)[1]["Predicted"] == 0.0), "all-zero map: Predict Colors gives 0 everywhere")
T.check(float(T.capture_view(view).max()) == 0.0, "all-zero map: the view is empty")
Delete(pz)
paper = ns["ColorModel"](Input=gens, NumberOfClusters=24, ModelForm="Paper")
paper.UpdatePipeline()
Hide(model, view)
d = R.show_proxy(paper, view)
d.ProxyColoring = "Reference"
d.ScalarOpacityFunction = newmap
frame()
twin_check("paper's form")
Hide(paper, view)
d = R.show_proxy(model, view)
d.ProxyColoring = "Reference"
d.ScalarOpacityFunction = newmap
frame()

# Editing the map in place reruns; re-rendering does not.
delta = frame()
T.check(delta["PredictionPassRuns"] == 0, "unchanged map: no rerun (%s)" % ran(delta))
pts = list(newmap.Points)
pts[1] = min(1.0, pts[1] + 0.05)
newmap.Points = pts
delta = frame()
T.check(ran(delta) == ["CompositePassRuns", "PredictionPassRuns"], "edited map: prediction + composite (%s)" % ran(delta))

# Synthesized view with AO.
d.AmbientOcclusion = 1
Render(view)
cam_obj = view.GetActiveCamera()
cam_obj.Azimuth(12.0)
delta = frame()
T.check(delta["SynthesisPassRuns"] == 1 and delta["PredictionPassRuns"] == 0,
        "rotation: synthesis, no prediction rerun (%s)" % ran(delta))
pts[1] = max(0.0, pts[1] - 0.1)
newmap.Points = pts
delta = frame()
T.check(delta["PredictionPassRuns"] == 1 and delta["CompositePassRuns"] == 1 and delta["SynthesisPassRuns"] == 0
        and delta["AmbientOcclusionPassRuns"] == 0 and delta["NormalsPassRuns"] == 0,
        "map change at a synthesized view: prediction + composite, not synthesis/normals/AO (%s)" % ran(delta))
bad = R.check_targets(d, view)
T.check(bad == 0, "synthesized view: no NaN/Inf (%d)" % bad)
T.check(int(d.GetPropertyValue("PredictionActive")) == 1, "synthesized view shows the prediction")
T.check(float(T.capture_view(view).max()) > 0.0, "synthesized prediction draws")

# Off: the stored Reference, no prediction.
cam_obj.Azimuth(-12.0)
R.set_camera(view, cam["CameraPosition"], cam["CameraFocalPoint"], cam["CameraViewUp"])
d.AmbientOcclusion = 0
d.ColorPrediction = 0
Render(view)
d.UpdatePropertyInformation()
T.check(int(d.GetPropertyValue("PredictionActive")) == 0, "ColorPrediction off: no prediction")
T.check(np.abs(T.capture_view(view) - stored).max() <= 1.0, "ColorPrediction off: the stored Reference")
print("OK")
