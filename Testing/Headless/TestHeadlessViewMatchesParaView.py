"""proxyimages-render sets up the view exactly as a ParaView 5.11 render view does.

For each camera model (the bundles of headless.MakeBundles) and several camera moves, the CLI
(run with DISPLAY removed, so without any X server) prints its view (--print-view); the same
bundle shown as a Proxy Image in a render view, with the camera set to the generating one and
moved by the same vtkCamera calls, gives ParaView's camera, clipping range (ResetCameraClipping-
Range over the representation's VolumeBounds) and lights (its light kit, or none with
UseLight = 0, when the pass library uses a headlight). They must agree to 1e-7 (relative).
"""
import math
import os
import subprocess
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

exe, bundles = sys.argv[1], sys.argv[2]
LoadPlugin(os.environ["PROXYIMAGES_PLUGIN"], remote=False, ns=globals())


def cli_view(bundle, extra):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    out = subprocess.run([exe, bundle, "-o", os.path.join(bundles, "match.png"), "--print-view",
                          "--quiet"] + extra, env=env, check=True, capture_output=True, text=True)
    words = out.stdout.split("\n")[0].split()
    get = lambda key: words[words.index(key) + 1]
    vec = lambda key: [float(x) for x in get(key).split(",")]
    n = int(get("lights"))
    lights = [w.split("@") for w in words[words.index("lights") + 2:]][:n]
    return {"parallel": get("projection") == "parallel", "position": vec("position"),
            "focal": vec("focal-point"), "up": vec("view-up"),
            "angle": float(get("view-angle")), "scale": float(get("parallel-scale")),
            "clipping": vec("clipping"),
            "lights": [([float(x) for x in d.split(",")], float(i)) for d, i in lights]}


def field(img, name):
    a = img.GetFieldData().GetAbstractArray(name)
    if a.IsA("vtkStringArray"):
        return a.GetValue(0)
    return [a.GetComponent(i // a.GetNumberOfComponents(), i % a.GetNumberOfComponents())
            for i in range(a.GetNumberOfValues())]


def paraview_view(bundle, az, el, zoom, headlight, size):
    reader = OpenDataFile(bundle)
    reader.UpdatePipeline()
    img = servermanager.Fetch(reader)
    view = CreateView("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    d = Show(reader, view)
    d.SetRepresentationType("Proxy Image")
    Render(view)  # simple.Render resets the camera on the first render: set it after
    view.CameraPosition = field(img, "CameraPosition")
    view.CameraFocalPoint = field(img, "CameraFocalPoint")
    view.CameraViewUp = field(img, "CameraViewUp")
    view.CameraViewAngle = field(img, "CameraViewAngle")[0]
    view.CameraParallelScale = field(img, "CameraParallelScale")[0]
    view.CameraParallelProjection = 1 if field(img, "CameraModel") == "Orthographic" else 0
    view.UseLight = 0 if headlight else 1
    cam = view.GetActiveCamera()
    cam.Azimuth(az)
    cam.Elevation(el)
    cam.OrthogonalizeViewUp()
    cam.Zoom(zoom)
    Render(view)
    ren = view.GetRenderer()
    cam = ren.GetActiveCamera()
    lights = []
    coll = ren.GetLights()
    coll.InitTraversal()
    for _ in range(coll.GetNumberOfItems()):
        light = coll.GetNextItem()
        if not light.GetSwitch():
            continue
        p, f, c = light.GetTransformedPosition(), light.GetTransformedFocalPoint(), light.GetDiffuseColor()
        dv = [p[k] - f[k] for k in range(3)]
        n = math.sqrt(sum(x * x for x in dv))
        lights.append(([x / n for x in dv], light.GetIntensity() * sum(c) / 3.0))
    if not lights:  # the pass library's rule: no light on, a headlight
        dv = [cam.GetPosition()[k] - cam.GetFocalPoint()[k] for k in range(3)]
        n = math.sqrt(sum(x * x for x in dv))
        lights = [([x / n for x in dv], 1.0)]
    result = {"parallel": bool(cam.GetParallelProjection()), "position": list(cam.GetPosition()),
              "focal": list(cam.GetFocalPoint()), "up": list(cam.GetViewUp()),
              "angle": cam.GetViewAngle(), "scale": cam.GetParallelScale(),
              "clipping": list(cam.GetClippingRange()), "lights": lights}
    Delete(d)
    Delete(view)
    Delete(reader)
    return result


def close(a, b, what, failures):
    a, b = (a if isinstance(a, list) else [a]), (b if isinstance(b, list) else [b])
    scale = max([1.0] + [abs(x) for x in b])
    if len(a) != len(b) or any(abs(x - y) > 1e-7 * scale for x, y in zip(a, b)):
        failures.append("%s: CLI %s, ParaView %s" % (what, a, b))


failures = []
cases = 0
for model in ("perspective", "orthographic", "distortion"):
    bundle = os.path.join(bundles, model + ".pxi.exr")
    for az, el, zoom, headlight, size in ((0, 0, 1, False, [48, 40]), (30, 0, 1, False, [48, 40]),
                                          (90, 10, 2, False, [64, 32]), (-45, -20, 0.7, True, [48, 40])):
        extra = ["--azimuth", str(az), "--elevation", str(el), "--zoom", str(zoom),
                 "--size", "%dx%d" % tuple(size)] + (["--lights", "headlight"] if headlight else [])
        c = cli_view(bundle, extra)
        p = paraview_view(bundle, az, el, zoom, headlight, size)
        what = "%s az %g el %g zoom %g%s" % (model, az, el, zoom, " headlight" if headlight else "")
        if c["parallel"] != p["parallel"]:
            failures.append("%s: projection differs" % what)
        for key in ("position", "focal", "up", "angle", "scale", "clipping"):
            close(c[key], p[key], what + " " + key, failures)
        if len(c["lights"]) != len(p["lights"]):
            failures.append("%s: %d lights, ParaView %d" % (what, len(c["lights"]), len(p["lights"])))
        else:
            for i, (cl, pl) in enumerate(zip(c["lights"], p["lights"])):
                close(cl[0] + [cl[1]], pl[0] + [pl[1]], "%s light %d" % (what, i), failures)
        cases += 1
        print("%-45s clipping %s lights %d" % (what, c["clipping"], len(c["lights"])))

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("TestHeadlessViewMatchesParaView: %d views agree with ParaView's render view" % cases)
