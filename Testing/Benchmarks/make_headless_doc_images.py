"""Pictures of Documentation/user-guide-headless.md, made with proxyimages-render itself.

Run: scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/make_headless_doc_images.py
(PROXYIMAGES_PLUGIN, PYTHONPATH=Testing/Python, PROXYIMAGES_RENDER=<build>/bin/proxyimages-render).
ParaView is used only to make the bundles (Nested Shells proxies, and a colour model fitted on two
opacity maps of one family); every picture is drawn by the headless renderer with no DISPLAY:
- headless-orbit.png: 8 frames of a turntable, relit;
- headless-prediction.png: the stored Reference, the prediction under a new map at the generating
  view, and rotated 30 degrees;
and the --bench table of a 512^2 frame is printed.
"""
import os
import subprocess
import sys

import numpy as np

import colour_model_testing as C
import proxyimages_testing as T
from paraview.simple import *

NS = C.load_plugin()
EXE = os.environ["PROXYIMAGES_RENDER"]
SOURCE = os.environ.get("PROXYIMAGES_SOURCE", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
IMAGES = os.path.join(SOURCE, "Documentation", "images")
OUT = os.path.join(T.output_dir(), "headless_doc")
os.makedirs(OUT, exist_ok=True)
N = 256


def cli(args):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = subprocess.run([EXE] + args + ["--quiet"], env=env, check=True, capture_output=True, text=True)
    return r.stdout


def read(path):
    return np.round(T._views().read_image(path)[..., :3] * 255.0)


def strip(paths, gap=4):
    imgs = [read(p) for p in paths]
    h = imgs[0].shape[0]
    row = [imgs[0]]
    for im in imgs[1:]:
        row += [np.full((h, gap, 3), 255.0), im]
    return np.concatenate(row, axis=1)


vol, rng, cam = C.make_volume("Nested Shells", 96)
# Proxies with two depth layers for the turntable.
shells = NS["ProxyImages"](Input=vol, ImageSize=[N, N], NumberOfIntervals=16, IsoValues=[0.55, 0.8],
                           ScalarOpacityFunction=C.opacity_function("Nested Shells", 0.0, rng),
                           ColorTransferFunction=C.color_function(rng), **cam)
shells.UpdatePipeline()
layers = os.path.join(OUT, "shells.pxi.exr")
SaveData(layers, proxy=shells, Precision="Half", Compression="ZIP")
cli([layers, "-o", os.path.join(OUT, "orbit.png"), "--orbit", "8", "--lighting", "--ao",
     "--layer-opacities", "0.5,1"])
frames = [os.path.join(OUT, "orbit_%03d.png" % k) for k in range(8)]
T.save_png(os.path.join(IMAGES, "headless-orbit.png"), strip(frames[:4]))
T.save_png(os.path.join(IMAGES, "headless-orbit-2.png"), strip(frames[4:]))

# A colour model fitted on two maps of the family; a new map in between is predicted.
train = [C.generate(vol, "Nested Shells", t, rng, cam, N) for t in (0.0, 1.0)]
model = NS["ColorModel"](Input=train, NumberOfClusters=24)
model.UpdatePipeline()
bundle = os.path.join(OUT, "model.pxi.exr")
SaveData(bundle, proxy=model, Precision="Float", Compression="ZIP")
points = C.opacity_points("Nested Shells", 0.5, rng[0], rng[1])
pairs = ",".join("%g,%g" % (points[i], points[i + 1]) for i in range(0, len(points), 4))
cli([bundle, "-o", os.path.join(OUT, "stored.png"), "--coloring", "reference"])
cli([bundle, "-o", os.path.join(OUT, "predicted.png"), "--opacity-points", pairs])
cli([bundle, "-o", os.path.join(OUT, "predicted-30.png"), "--opacity-points", pairs, "--azimuth", "30"])
T.save_png(os.path.join(IMAGES, "headless-prediction.png"),
           strip([os.path.join(OUT, n) for n in ("stored.png", "predicted.png", "predicted-30.png")]))
print(cli([layers, "-o", os.path.join(OUT, "bench.png"), "--size", "512x512", "--bench",
           "--lighting", "--ao", "--enhance", "--layer-opacities", "0.5,1"]))
sys.stdout.flush()
os._exit(0)
