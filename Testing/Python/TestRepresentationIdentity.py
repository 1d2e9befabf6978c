"""Proxy Image representation at the generating camera (issue 3, accuracy and bounds).

At the generating camera the representation must show the proxies as they are: the Reference
colouring reproduces the generator's Reference and the Layers colouring the layer composite,
both at PSNR >= 45 dB, for perspective and orthographic proxies. Volume distortion proxies show
the undistorted pinhole view: their synthesized depth is compared with a perspective generator
run at the same camera. The representation's bounds are the volume's (Reset Camera centres it).
"""
import numpy as np

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())

W, H = 200, 160
N = 64
vol = ProxyAnalyticVolume(Shape="Nested Shells", Dimensions=[N, N, N])
centre = [(N - 1) / 2.0] * 3
pos = [centre[0] + 20.0, centre[1] + 30.0, centre[2] + 170.0]
up = [0.0, 1.0, 0.0]
colors = [[0.9, 0.6, 0.3], [0.2, 0.5, 0.9]]
opacities = [0.6, 1.0]

view = R.make_view(W, H)

for model in ["Perspective", "Orthographic"]:
    gen = ProxyImages(Input=vol, CameraModel=model, IsoValues=[0.5, 0.8], ImageSize=[W, H])
    R.generator_camera(gen, pos, centre, up)
    gen.CameraParallelScale = 40.0
    gen.UpdatePipeline()
    data, arrays = T.fetch_arrays(gen)
    d = R.show_proxy(gen, view)
    d.Relighting = 0  # unlit: the layer composite itself
    R.set_camera(view, pos, centre, up, parallel=(model == "Orthographic"), scale=40.0)

    d.ProxyColoring = "Reference"
    img = T.capture_view(view)
    expected = T.quantize(arrays["Reference"][..., :3])  # premultiplied over black
    p = T.psnr(img, expected)
    print("%s Reference at the generating camera: PSNR %.2f dB" % (model, p))
    T.check(p >= 45.0, "%s: Reference colouring reproduces Reference (%.2f dB >= 45)" % (model, p))
    c = R.counters(d)
    T.check(c["SynthesisPassRuns"] == 0, "%s: no view synthesis at the generating camera" % model)

    d.ProxyColoring = "Layers"
    d.LayerColors = sum(colors, [])
    d.LayerOpacities = opacities
    img = T.capture_view(view)
    expected = T.quantize(R.layer_composite(arrays["Depth"], colors, opacities))
    p = T.psnr(img, expected)
    print("%s Layers at the generating camera: PSNR %.2f dB" % (model, p))
    T.check(p >= 45.0, "%s: Layers colouring reproduces the layer composite (%.2f dB >= 45)" % (model, p))
    # Something is drawn at all (the test could not pass on an empty view).
    cover = (img.max(axis=2) > 0).mean()
    T.check(cover > 0.1, "%s: the proxies cover %.1f%% of the view" % (model, 100 * cover))
    Hide(gen, view)
    Delete(gen)

# Volume distortion proxies at their generating camera: the undistorted pinhole view.
gen_vd = ProxyImages(Input=vol, CameraModel="Volume Distortion", DistortionStrength=0.3,
                     IsoValues=[0.5], ImageSize=[W, H])
R.generator_camera(gen_vd, pos, centre, up)
gen_p = ProxyImages(Input=vol, CameraModel="Perspective", IsoValues=[0.5], ImageSize=[W, H])
R.generator_camera(gen_p, pos, centre, up)
_, a_vd = T.fetch_arrays(gen_vd)
_, a_p = T.fetch_arrays(gen_p)
d = R.show_proxy(gen_vd, view)
d.Relighting = 0  # unlit: the layer composite itself
R.set_camera(view, pos, centre, up)
dist = float(np.linalg.norm(np.subtract(pos, centre)))
lo, hi = dist - N, dist + N
synth = R.capture_depth(view, d, lo, hi)
truth = R.front_depth(a_p["Depth"])
raw = R.front_depth(a_vd["Depth"])
r, n = R.correlation(synth, truth)
r_raw, _ = R.correlation(raw, truth)
err = np.nanmedian(np.abs(synth - truth))
print("Volume Distortion at its camera: depth correlation with the pinhole generator %.5f over "
      "%d pixels (distorted image as it is: %.5f), median |error| %.4f" % (r, n, r_raw, err))
c = R.counters(d)
T.check(c["SynthesisPassRuns"] >= 1, "volume distortion proxies are always undistorted (synthesis ran)")
T.check(r >= 0.999, "undistorted depth matches the pinhole view (r = %.5f >= 0.999)" % r)
T.check(r > r_raw, "undistortion beats showing the distorted depth as it is (%.5f > %.5f)" % (r, r_raw))
T.check(err < 0.25, "median depth error of the undistorted view %.4f < 0.25 voxel" % err)
cover_s = np.isfinite(synth).sum()
cover_t = np.isfinite(truth).sum()
T.check(abs(cover_s - cover_t) < 0.03 * cover_t,
        "undistorted coverage %d close to the pinhole coverage %d" % (cover_s, cover_t))

# Bounds: the volume's, so Reset Camera centres the volume.
view.ResetCamera()
fp = np.array(view.CameraFocalPoint)
T.check(np.allclose(fp, centre, atol=1e-6),
        "Reset Camera centres the volume bounds (focal point %s)" % fp)
near, far = view.GetActiveCamera().GetClippingRange()
dcam = np.linalg.norm(np.array(view.CameraPosition) - fp)
T.check(near <= dcam - 0.5 * np.sqrt(3) * (N - 1) + 1e-3 and far >= dcam + 0.5 * np.sqrt(3) * (N - 1) - 1e-3,
        "clipping range [%.2f, %.2f] encloses the volume" % (near, far))
