"""The README's main job (scripts/demo.py) runs and writes what it promises: the proxy data set
and PNG views of depth, attenuation, opacity and reference, each a real non-blank image."""
import os
import runpy
import sys

out = os.path.join(os.environ["PROXYIMAGES_TEST_OUTPUT"], "demo")
os.environ["PROXYIMAGES_DEMO_OUT"] = out
source = os.environ["PROXYIMAGES_SOURCE"]
runpy.run_path(os.path.join(source, "scripts", "demo.py"), run_name="__main__")

sys.path.insert(0, os.path.join(source, "Python"))
import proxyimages_views as views  # noqa: E402  (OpenImageIO)

failures = []
for name in ["depth_0.png", "depth_1.png", "attenuation.png", "opacity.png", "reference.png"]:
    path = os.path.join(out, name)
    if not os.path.isfile(path):
        failures.append("missing " + path)
        continue
    px = views.read_image(path)
    lit = (px.reshape(-1, px.shape[2]).max(axis=1) > 10 / 255.0).mean()
    print("%s: %s, %.1f%% of pixels lit" % (name, px.shape, 100 * lit))
    if not (0.05 < lit < 0.95):
        failures.append("%s looks blank or full (%.3f lit)" % (name, lit))

# The bundle opens with the plugin's reader (the demo loaded the plugin in this process) and
# holds the same arrays and field data as the proxies the demo made.
from paraview import simple, servermanager
bundle = simple.OpenDataFile(os.path.join(out, "nested_shells.pxi.exr"))
img = servermanager.Fetch(bundle)
names = [img.GetPointData().GetArrayName(i) for i in range(img.GetPointData().GetNumberOfArrays())]
print("bundle arrays:", names, "field data:", img.GetFieldData().GetNumberOfArrays())
for required in ["Depth", "Attenuation", "Opacity", "Reference"]:
    if required not in names:
        failures.append("written bundle lacks " + required)
if img.GetFieldData().GetArray("IntervalEdges") is None:
    failures.append("written bundle lacks its field data")
if img.GetDimensions() != (512, 512, 1):
    failures.append("bundle has dimensions %s" % (img.GetDimensions(),))

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("TestDemoMainJob: passed")
