"""The same pixels in both clients (issue 13, item 4).

The same bundle, camera and effects drawn by a ParaView render view (Proxy Image display) and by
proxyimages-render (its own EGL context, DISPLAY removed) must agree to at least 50 dB, for each
colouring and each effect, for the three camera models, at the generating camera and turned.
Both clients run the same pass library, so what is compared is the adapters: camera, clipping
range, lights, settings and the target framebuffer.
"""
import math
import os
import subprocess
import sys

import numpy as np

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

exe, bundles = sys.argv[1], sys.argv[2]
R.setup(globals())
W, H = 160, 128
FLOOR_DB = 50.0
COLORS = [1.0, 0.8, 0.6, 0.5, 0.7, 1.0]
OPACITIES = [0.6, 1.0]
# A new opacity map for the prediction case (model.pxi.exr: Nested Shells, scalars 0..1).
MAP = [0.0, 0.0, 0.55, 0.0, 0.6, 0.4, 0.7, 0.0, 0.8, 0.0, 0.85, 0.8, 0.9, 0.0, 1.0, 0.0]

# (name, display properties, CLI options)
LAYER_CASES = [
    ("layers plain", {"Relighting": 0}, []),
    ("layers lighting", {"Relighting": 1, "Specular": 0.4}, ["--lighting", "--specular", "0.4"]),
    ("layers AO", {"Relighting": 0, "AmbientOcclusion": 1}, ["--ao"]),
    ("layers AO unsharp", {"Relighting": 0, "AmbientOcclusion": 1, "AOMethod": "Unsharp Mask"},
     ["--ao", "--ao-method", "unsharp"]),
    ("layers enhancement", {"Relighting": 0, "Enhancement": 1}, ["--enhance"]),
    ("layers all", {"Relighting": 1, "AmbientOcclusion": 1, "Enhancement": 1},
     ["--lighting", "--ao", "--enhance"]),
]
REFERENCE_CASES = [
    ("reference", {"ProxyColoring": "Reference", "Relighting": 0}, ["--coloring", "reference"]),
    ("reference no volume synthesis", {"ProxyColoring": "Reference", "Relighting": 0, "VolumeSynthesis": 0},
     ["--coloring", "reference", "--volume-synthesis", "off"]),
    ("reference all", {"ProxyColoring": "Reference", "Relighting": 1, "RelightReference": 1,
                       "AmbientOcclusion": 1, "Enhancement": 1},
     ["--coloring", "reference", "--lighting", "--ao", "--enhance"]),
]
BASE = {"AmbientOcclusion": 0, "AOMethod": "Anisotropic", "Enhancement": 0, "Specular": 0.0,
        "VolumeSynthesis": 1, "RelightReference": 0, "ProxyColoring": "Layers"}


def field(img, name):
    a = img.GetFieldData().GetAbstractArray(name)
    if a.IsA("vtkStringArray"):
        return a.GetValue(0)
    return [a.GetComponent(i // a.GetNumberOfComponents(), i % a.GetNumberOfComponents())
            for i in range(a.GetNumberOfValues())]


def cli_image(bundle, az, el, extra, name):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    out = os.path.join(bundles, "same_%s.png" % name)
    args = [exe, bundle, "-o", out, "--size", "%dx%d" % (W, H), "--azimuth", str(az),
            "--elevation", str(el), "--quiet", "--layer-colors", ",".join(map(str, COLORS)),
            "--layer-opacities", ",".join(map(str, OPACITIES))] + extra
    subprocess.run(args, env=env, check=True)
    # 8-bit levels, row 0 at the bottom (read_image flips the PNG's top-first rows).
    return np.round(T._views().read_image(out)[..., :3] * 255.0)


def paraview_display(reader, view, img, az, el):
    view.CameraPosition = field(img, "CameraPosition")
    view.CameraFocalPoint = field(img, "CameraFocalPoint")
    view.CameraViewUp = field(img, "CameraViewUp")
    view.CameraViewAngle = field(img, "CameraViewAngle")[0]
    view.CameraParallelScale = field(img, "CameraParallelScale")[0]
    view.CameraParallelProjection = 1 if field(img, "CameraModel") == "Orthographic" else 0
    cam = view.GetActiveCamera()
    cam.Azimuth(az)
    cam.Elevation(el)
    cam.OrthogonalizeViewUp()


def compare(bundle, cases, az, el, extra_display=None, extra_cli=None, tag=""):
    reader = OpenDataFile(bundle)
    reader.UpdatePipeline()
    img = servermanager.Fetch(reader)
    view = R.make_view(W, H)
    d = R.show_proxy(reader, view)
    d.LayerColors = COLORS
    d.LayerOpacities = OPACITIES
    for k, v in (extra_display or {}).items():
        setattr(d, k, v)
    Render(view)  # the first render resets the camera: set it after
    paraview_display(reader, view, img, az, el)
    worst = float("inf")
    first = None
    for name, props, cli in cases:
        for k, v in dict(BASE, **props).items():
            setattr(d, k, v)
        Render(view)
        pv = T.capture_view(view)
        label = "%s %s az %g el %g" % (os.path.basename(bundle), name, az, el)
        hl = cli_image(bundle, az, el, cli + (extra_cli or []), label.replace(" ", "_"))
        p = T.psnr(pv, hl)
        lit = int((pv.max(axis=2) > 0).sum())
        print("%-62s %7.2f dB  (%d lit pixels)" % (label + tag, p, lit))
        T.check(lit > 100, "%s: the view draws something (%d pixels)" % (label, lit))
        T.check(p >= FLOOR_DB, "%s: ParaView and proxyimages-render agree, %.2f dB >= %.0f"
                % (label, p, FLOOR_DB))
        if name.startswith("prediction"):
            d.UpdatePropertyInformation()
            T.check(int(d.GetPropertyValue("PredictionActive")) == 1, "%s: the view shows a prediction" % label)
        if first is None:
            first = (name, pv)
        elif props.get("ProxyColoring", "Layers") == "Layers" or "all" in name:
            # Each effect changes the picture, so agreeing is not agreeing on a plain image.
            moved = float(np.abs(pv - first[1]).max())
            T.check(moved > 0.0, "%s differs from %s (max %g levels)" % (label, first[0], moved))
        worst = min(worst, p)
    Delete(d)
    Delete(reader)
    Delete(view)
    return worst


worst = float("inf")
for model in ["perspective", "orthographic", "distortion"]:
    bundle = os.path.join(bundles, model + ".pxi.exr")
    for az, el in [(0, 0), (25, 10)]:
        worst = min(worst, compare(bundle, LAYER_CASES + REFERENCE_CASES, az, el))

# Colour prediction under a new opacity map: the display's opacity map against --opacity-points.
bundle = os.path.join(bundles, "model.pxi.exr")
reader = OpenDataFile(bundle)
reader.UpdatePipeline()
pts = []
for i in range(0, len(MAP), 2):
    pts += [MAP[i], MAP[i + 1], 0.5, 0.0]
otf = CreatePiecewiseFunction(Points=pts)
cases = [("prediction", {"ProxyColoring": "Reference", "Relighting": 0},
          ["--opacity-points", ",".join(map(str, MAP))]),
         ("prediction all", {"ProxyColoring": "Reference", "Relighting": 1, "RelightReference": 1,
                             "AmbientOcclusion": 1, "Enhancement": 1},
          ["--opacity-points", ",".join(map(str, MAP)), "--lighting", "--ao", "--enhance"])]
for az, el in [(0, 0), (25, 10)]:
    worst = min(worst, compare(bundle, cases, az, el, extra_display={"ScalarOpacityFunction": otf}))
print("worst agreement over every case: %.2f dB" % worst)
sys.stdout.flush()
os._exit(0)
