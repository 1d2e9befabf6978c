"""Regression images of the Proxy Image representation (issue 3): each effect alone and all
together, at the generating view and at a view rotated by 30 degrees. Compared with the committed
baselines Testing/Data/Baseline/Representation*.png by vtkTesting (threshold 10, VTK's
default) and by PSNR: at least PSNR_FLOOR (40 dB) against the baseline, since vtkTesting's
threshold passes visible changes (it passed a rotated Reference 19.8 dB from a stale baseline).
Measured at the pass-library rewrite: 11 of 14 identical (inf dB), AO 96.0, AO Unsharp 96.0,
Enhancement 87.0 dB (last-bit rounding). PROXYIMAGES_WRITE_BASELINES=1 writes the baselines
instead: regenerate them only in a commit of their own whose message gives the old and new PSNR
and why.
"""
import os

import numpy as np

import proxyimages_testing as T
import representation_testing as R

PSNR_FLOOR = 40.0  # dB against the committed baseline
from paraview.simple import *
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
from vtkmodules.vtkTestingRendering import vtkTesting
from vtkmodules.util.numpy_support import vtk_to_numpy

R.setup(globals())

W, H = 160, 128
N = 64
BASELINES = os.path.join(T.env_path("PROXYIMAGES_SOURCE"), "Testing", "Data", "Baseline")
WRITE = os.environ.get("PROXYIMAGES_WRITE_BASELINES") == "1"
out = T.output_dir()

vol = ProxyAnalyticVolume(Shape="Nested Shells", Dimensions=[N, N, N])
centre = [(N - 1) / 2.0] * 3
pos = [centre[0] + 30.0, centre[1] + 40.0, centre[2] + 150.0]
up = [0.0, 1.0, 0.0]
gen = ProxyImages(Input=vol, CameraModel="Perspective", IsoValues=[0.5, 0.8], ImageSize=[W, H],
                  Scalars=["POINTS", "Scalars"], ScalarOpacityUnitDistance=1.0)
R.generator_camera(gen, pos, centre, up)
gen.UpdatePipeline()
view = R.make_view(W, H)
d = R.show_proxy(gen, view)
d.LayerColors = [0.95, 0.75, 0.55, 0.35, 0.55, 0.95]
d.LayerOpacities = [0.5, 1.0]
d.Ambient = 0.15
d.Diffuse = 0.85
d.Specular = 0.4
d.SpecularPower = 30.0

EFFECTS = {
    "Plain": {},
    "Lighting": {"Relighting": 1},
    "AO": {"AmbientOcclusion": 1},
    "AOUnsharp": {"AmbientOcclusion": 1, "AOMethod": "Unsharp Mask"},
    "Enhancement": {"Enhancement": 1},
    "All": {"Relighting": 1, "AmbientOcclusion": 1, "Enhancement": 1},
    "Reference": {"ProxyColoring": "Reference"},
}
OFF = {"Relighting": 0, "AmbientOcclusion": 0, "AOMethod": "Anisotropic", "Enhancement": 0,
       "ProxyColoring": "Layers"}


def read_png(path):
    """8-bit levels (H, W, 3), row 0 at the bottom, read through OpenImageIO."""
    return np.floor(T._views().read_image(path)[..., :3] * 255.0 + 0.5)


failures = []
for view_name, angle in [("Generating", 0.0), ("Rotated", 30.0)]:
    R.set_camera(view, R.rotate_about(pos, centre, up, angle), centre, up)
    for effect, settings in EFFECTS.items():
        for k, v in OFF.items():
            setattr(d, k, v)
        for k, v in settings.items():
            setattr(d, k, v)
        img = T.capture_view(view)
        name = "Representation%s%s.png" % (effect, view_name)
        baseline = os.path.join(BASELINES, name)
        T.save_png(os.path.join(out, name), img)
        if WRITE:
            T.save_png(baseline, img)
            print("wrote", baseline)
            continue
        T.check(os.path.exists(baseline), "baseline %s exists" % name)
        p = T.psnr(img, read_png(baseline))
        w2i = vtkWindowToImageFilter()
        w2i.SetInput(view.GetRenderWindow())
        w2i.ReadFrontBufferOff()
        w2i.ShouldRerenderOff()
        w2i.SetInputBufferTypeToRGB()
        w2i.Update()
        testing = vtkTesting()
        for arg in ["-V", baseline, "-T", out]:
            testing.AddArgument(arg)
        result = testing.RegressionTest(w2i, 10.0)
        print("%-36s vtkTesting %s  PSNR vs baseline %.2f dB" % (name, "passed" if result == 1 else "FAILED", p))
        if result != 1 or p < PSNR_FLOOR:
            failures.append("%s (%.2f dB)" % (name, p))
    # The effects change the picture: each differs from the plain one.
T.check(not failures, "all regression images match their baselines (failures: %s)" % failures)

# Each effect alone changes the image (the test cannot pass with an effect that does nothing).
R.set_camera(view, pos, centre, up)
for k, v in OFF.items():
    setattr(d, k, v)
plain = T.capture_view(view)
for effect in ["Lighting", "AO", "AOUnsharp", "Enhancement"]:
    for k, v in OFF.items():
        setattr(d, k, v)
    for k, v in EFFECTS[effect].items():
        setattr(d, k, v)
    img = T.capture_view(view)
    changed = (np.abs(img - plain).max(axis=2) > 2).mean()
    T.check(changed > 0.01, "%s changes %.1f%% of the pixels" % (effect, 100 * changed))
