"""ProxyImages main job: proxies of the built-in analytic volume, written out, with PNG views.

Run through scripts/demo.sh (it installs, builds and starts pvpython under Xvfb).
"""
import os
import sys
import time

from paraview.simple import *  # noqa: F401,F403

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Python"))
import proxyimages_views as views  # noqa: E402

build = os.environ.get("PROXYIMAGES_BUILD", os.path.join(ROOT, "build"))
plugin = os.environ.get("PROXYIMAGES_PLUGIN", os.path.join(build, "lib", "ProxyImages", "ProxyImages.so"))
out_dir = os.environ.get("PROXYIMAGES_DEMO_OUT", os.path.join(build, "demo"))
os.makedirs(out_dir, exist_ok=True)

LoadPlugin(plugin, remote=False, ns=globals())

volume = ProxyAnalyticVolume(Shape="Nested Shells", Dimensions=[128, 128, 128])

# Maps that show the nested structure: a faint interior, a translucent shell, a dense core.
opacity = GetOpacityTransferFunction("Scalars")
opacity.Points = [0.0, 0.0, 0.5, 0.0,
                  0.30, 0.0, 0.5, 0.0,
                  0.40, 0.02, 0.5, 0.0,
                  0.60, 0.02, 0.5, 0.0,
                  0.75, 0.35, 0.5, 0.0,
                  0.85, 0.08, 0.5, 0.0,
                  1.0, 0.15, 0.5, 0.0]
color = GetColorTransferFunction("Scalars")
color.RGBPoints = [0.0, 0.1, 0.1, 0.3,
                   0.40, 0.30, 0.55, 0.90,
                   0.75, 0.95, 0.45, 0.15,
                   0.90, 0.95, 0.95, 0.90,
                   1.0, 1.0, 1.0, 1.0]
color.ColorSpace = "RGB"

proxies = ProxyImages(Input=volume)
proxies.CameraModel = "Perspective"
proxies.CameraPosition = [260.0, 200.0, 240.0]
proxies.CameraFocalPoint = [63.5, 63.5, 63.5]
proxies.CameraViewUp = [0.0, 0.0, 1.0]
proxies.CameraViewAngle = 30.0
proxies.ImageSize = [512, 512]
proxies.IsoValues = [0.6, 0.85]
proxies.NumberOfIntervals = 16
proxies.ScalarOpacityFunction = opacity
proxies.ColorTransferFunction = color
proxies.ScalarOpacityUnitDistance = 1.0

start = time.time()
proxies.UpdatePipeline()
seconds = time.time() - start
image = servermanager.Fetch(proxies)
arrays = views.proxy_arrays(image)

# The proxy image bundle: one multi-part OpenEXR file that opens without the volume.
bundle = os.path.join(out_dir, "nested_shells.pxi.exr")
SaveData(bundle, proxy=proxies, Precision="Float", Compression="ZIP")

written = [bundle]
depth = arrays["Depth"]
for layer, iso in enumerate(proxies.IsoValues):
    written.append(views.write_png(os.path.join(out_dir, "depth_%d.png" % layer),
                                   views.depth_view(depth[..., layer])))
written.append(views.write_png(os.path.join(out_dir, "attenuation.png"),
                               views.attenuation_panel(arrays["Attenuation"][::2, ::2])))
written.append(views.write_png(os.path.join(out_dir, "opacity.png"),
                               views.scalar_view(arrays["Opacity"][..., 0], 1.0)))
written.append(views.write_png(os.path.join(out_dir, "reference.png"),
                               views.reference_over(arrays["Reference"])))

att_sum = arrays["Attenuation"].sum(axis=2)
print("ProxyImages demo: nested-shells volume 128^3 -> proxies 512x512 in %.2f s" % seconds)
print("  max |sum(Attenuation) - Opacity| = %.2e" % abs(att_sum - arrays["Opacity"][..., 0]).max())
print("  pixels hitting isovalue %.2f: %d, %.2f: %d" % (
    proxies.IsoValues[0], (depth[..., 0] >= 0).sum(), proxies.IsoValues[1], (depth[..., 1] >= 0).sum()))
print("Wrote:")
for path in written:
    print("  " + path)
