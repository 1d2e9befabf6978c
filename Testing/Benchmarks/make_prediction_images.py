"""Pictures of the Proxy Image colour prediction for Documentation/user-guide-representation.md.

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering \
        Testing/Benchmarks/make_prediction_images.py --plugin build/lib/ProxyImages/ProxyImages.so \
        --data build/data --doc Documentation

MNI152 at 256x256, L = 16, colour model K = 24 on 3 training images (maps t = 0, 0.5, 1 of the
family in Testing/Python/colour_model_testing.py). Writes images/representation-prediction.png:
top row at the generating camera, bottom row rotated by 20 degrees; columns: the stored Reference
(generating map t = 0), the Proxy Image display with the new map t = 0.75 (GLSL prediction), and
the generator's Reference made with the true new map (top only; bottom: ParaView's volume
rendering of the same rotated view with the new map).
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Python"))

p = argparse.ArgumentParser()
p.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN"))
p.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA"))
p.add_argument("--doc", default="Documentation")
p.add_argument("--size", type=int, default=256)
args = p.parse_args()
if args.plugin:
    os.environ["PROXYIMAGES_PLUGIN"] = args.plugin
if args.data:
    os.environ["PROXYIMAGES_DATA"] = args.data

import numpy as np  # noqa: E402
import colour_model_testing as cmt  # noqa: E402
import proxyimages_testing as T  # noqa: E402
import representation_testing as R  # noqa: E402
import paraview.simple as pvs  # noqa: E402

ns = cmt.load_plugin()
pvs._DisableFirstRenderCameraReset()
S = args.size
volume = "MNI152"
src, rng, cam = cmt.make_volume(volume)
gens = {t: cmt.generate(src, volume, t, rng, cam, S) for t in (0.0, 0.5, 0.75, 1.0)}
model = ns["ColorModel"](Input=[gens[t] for t in (0.0, 0.5, 1.0)], NumberOfClusters=24)
model.UpdatePipeline()
view = R.make_view(S, S)
R.set_camera(view, cam["CameraPosition"], cam["CameraFocalPoint"], cam["CameraViewUp"])
d = R.show_proxy(model, view)
d.ProxyColoring = "Reference"
d.ScalarOpacityFunction = cmt.opacity_function(volume, 0.0, rng)
stored = T.capture_view(view)
newmap = cmt.opacity_function(volume, 0.75, rng)
d.ScalarOpacityFunction = newmap
pred = T.capture_view(view)
truth = T.quantize(cmt.reference(gens[0.75])[..., :3])
camera = view.GetActiveCamera()
d.ScalarOpacityFunction = cmt.opacity_function(volume, 0.0, rng)
camera.Azimuth(20.0)
stored_r = T.capture_view(view)
d.ScalarOpacityFunction = newmap
pred_r = T.capture_view(view)
pvs.Hide(model, view)
vd = pvs.Show(src, view)
pvs.ColorBy(vd, ("POINTS", src.PointData.keys()[0]))
vd.SetRepresentationType("Volume")
vd.LookupTable = cmt.color_function(rng)
vd.ScalarOpacityFunction = newmap
vd.ScalarOpacityUnitDistance = 1.0
vd.Shade = 0
vr_r = T.capture_view(view)
print("PSNR prediction vs generator Reference (new map, generating view): %.2f dB" % T.psnr(pred, truth))
top = np.concatenate([stored, pred, truth], axis=1)
bottom = np.concatenate([stored_r, pred_r, vr_r], axis=1)
img = np.concatenate([bottom, top], axis=0)[::-1] / 255.0  # row 0 at the bottom -> top
sys.path.insert(0, os.path.join(HERE, "..", "..", "Python"))
import proxyimages_views as views  # noqa: E402  (OpenImageIO image files)
out = os.path.join(args.doc, "images", "representation-prediction.png")
views.write_png(out, np.clip(img, 0.0, 1.0)[::-1, :, :3])  # write_png takes row 0 at the bottom
print("wrote", out)
