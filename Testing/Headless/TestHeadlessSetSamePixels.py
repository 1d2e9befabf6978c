"""A camera set in both clients (issue 11 item 3): the same set bundle (format 2, a Ring of 4
views with two depth layers and depth segments: MakeHeadlessBundles' set.pxi.exr), camera and
settings drawn by a ParaView render view (Proxy Image display of the reader's multiblock) and by
proxyimages-render (its own EGL context, DISPLAY removed) must agree to a floor, in Layers
colouring (the set-layers pass) and in Reference colouring (the segment synthesis, with
--segment-steps, --segment-reduction, --max-merged-views and --show-confidence against SegmentSteps,
SegmentReduction, MaxMergedViews and ShowConfidence), at a stored camera, halfway between two views and between them. The views
the CLI chose (--print-view's "views:" line) are those the display reports (LastNearestView,
LastNumberOfChosenViews), and each setting changes the picture.
"""
import os
import re
import subprocess
import sys

import numpy as np

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

exe, bundles = sys.argv[1], sys.argv[2]
R.setup(globals())
W, H = 128, 104
COLORS = [1.0, 0.8, 0.6, 0.5, 0.7, 1.0]
OPACITIES = [0.6, 1.0]
# Floor as headless.SamePixelsAsParaView: measured identical (inf dB, llvmpipe, 2026-12-17).
FLOOR_DB = 50.0
BASE = {"ProxyColoring": "Layers", "Relighting": 0, "SegmentSteps": 256, "SegmentReduction": 1, "MaxMergedViews": 4,
        "ShowConfidence": 0, "RotationErrorThreshold": 1.0}  # no rotation warning text in the picture
# (name, display properties, CLI options)
CASES = [
    ("layers", {}, []),
    ("reference segments", {"ProxyColoring": "Reference", "SegmentSteps": 64},
     ["--coloring", "reference", "--segment-steps", "64"]),
    ("reference reduced", {"ProxyColoring": "Reference", "SegmentSteps": 32, "SegmentReduction": 2},
     ["--coloring", "reference", "--segment-steps", "32", "--segment-reduction", "2"]),
    ("reference one view", {"ProxyColoring": "Reference", "SegmentSteps": 64, "MaxMergedViews": 1},
     ["--coloring", "reference", "--segment-steps", "64", "--max-merged-views", "1"]),
    ("reference confidence", {"ProxyColoring": "Reference", "SegmentSteps": 64, "ShowConfidence": 1},
     ["--coloring", "reference", "--segment-steps", "64", "--show-confidence"]),
]


def field(img, name):
    a = img.GetFieldData().GetAbstractArray(name)
    if a.IsA("vtkStringArray"):
        return a.GetValue(0)
    return [a.GetComponent(i // a.GetNumberOfComponents(), i % a.GetNumberOfComponents())
            for i in range(a.GetNumberOfValues())]


def cli_image(bundle, az, extra, name):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    out = os.path.join(bundles, "set_same_%s.png" % name)
    args = [exe, bundle, "-o", out, "--size", "%dx%d" % (W, H), "--azimuth", str(az), "--quiet",
            "--print-view", "--layer-colors", ",".join(map(str, COLORS)),
            "--layer-opacities", ",".join(map(str, OPACITIES))] + extra
    run = subprocess.run(args, env=env, check=True, stdout=subprocess.PIPE, universal_newlines=True)
    m = re.search(r"^views: chosen ([0-9 ]+) of ([0-9]+)$", run.stdout, re.M)
    T.check(m is not None, "%s: --print-view names the chosen views (%r)" % (name, run.stdout[-300:]))
    chosen = [int(v) for v in m.group(1).split()]
    return np.round(T._views().read_image(out)[..., :3] * 255.0), chosen


bundle = os.path.join(bundles, "set.pxi.exr")
reader = OpenDataFile(bundle)
reader.UpdatePipeline()
data = servermanager.Fetch(reader)
T.check(data.IsA("vtkMultiBlockDataSet") and data.GetNumberOfBlocks() == 4,
        "the set bundle reads back as a multiblock of 4 views")
first = data.GetBlock(0)
view = R.make_view(W, H)
d = R.show_proxy(reader, view)
d.LayerColors = COLORS
d.LayerOpacities = OPACITIES
Render(view)  # the first render resets the camera: set it after
worst = float("inf")
pictures = {}
for az in (0.0, 45.0, 30.0):
    for name, props, cli in CASES:
        for k, v in dict(BASE, **props).items():
            setattr(d, k, v)
        view.CameraPosition = field(first, "CameraPosition")
        view.CameraFocalPoint = field(first, "CameraFocalPoint")
        view.CameraViewUp = field(first, "CameraViewUp")
        view.CameraViewAngle = field(first, "CameraViewAngle")[0]
        view.CameraParallelProjection = 0
        view.GetActiveCamera().Azimuth(az)
        view.GetActiveCamera().OrthogonalizeViewUp()
        Render(view)
        pv = T.capture_view(view)
        d.UpdatePropertyInformation()
        nearest = int(d.GetPropertyValue("LastNearestView"))
        count = int(d.GetPropertyValue("LastNumberOfChosenViews"))
        label = "%s az %g" % (name, az)
        hl, chosen = cli_image(bundle, az, cli, label.replace(" ", "_"))
        T.check(chosen[0] == nearest and len(chosen) == count,
                "%s: the CLI chose the display's views (CLI %s; display nearest %d of %d)"
                % (label, chosen, nearest, count))
        p = T.psnr(pv, hl)
        T.save_png(os.path.join(bundles, "set_same_pv_%s.png" % label.replace(" ", "_")), pv)
        lit = int((pv.max(axis=2) > 0).sum())
        print("%-40s %7.2f dB  (%d lit pixels, views %s)" % (label, p, lit, chosen))
        T.check(lit > 500, "%s: the view draws something (%d pixels)" % (label, lit))
        T.check(p >= FLOOR_DB, "%s: ParaView and proxyimages-render agree, %.2f dB >= %.0f"
                % (label, p, FLOOR_DB))
        worst = min(worst, p)
        pictures[label] = (pv, chosen)
# Each setting changes the picture (agreeing is not agreeing on one image), and the views
# chosen follow the camera: one at a stored camera, two halfway.
for az in (45.0, 30.0):
    a = pictures["reference segments az %g" % az][0]
    for other in ("layers", "reference confidence"):
        b = pictures["%s az %g" % (other, az)][0]
        T.check(np.abs(a - b).max() > 0, "%s differs from reference segments at %g" % (other, az))
T.check(len(pictures["reference segments az 0"][1]) == 1, "at a stored camera one view is drawn")
T.check(len(pictures["reference segments az 45"][1]) == 2, "halfway between two views both are")
T.check(len(pictures["reference one view az 45"][1]) == 1 and
        np.abs(pictures["reference one view az 45"][0] - pictures["reference segments az 45"][0]).max() > 0,
        "--max-merged-views 1 draws one view, another picture")
print("worst agreement over every case: %.2f dB" % worst)
sys.stdout.flush()
os._exit(0)
