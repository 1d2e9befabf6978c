"""Bad input to the Proxy Image representation. Each case asserts the message it gives in
ParaView's output window (captured with a vtkStringOutputWindow), that nothing wrong is drawn and,
where the display draws, that every float render target is finite (one fresh CheckRenderTargets
readback: TargetChecks up by one, NonFiniteTargetValues 0):
- a data set that is not proxies (a Wavelet volume): refused by name, nothing drawn;
- proxies with no Depth (no isovalue): a message that there is no depth layer; nothing drawn
  with Layers colouring;
- proxies without VolumeBounds: a message naming VolumeBounds; still drawn, the same pixels as
  with it;
- a colour model fitted on other intervals: colour prediction is off with a message saying so;
  the stored Reference is drawn;
- bundles saved with format version 0 and a future version 3 (2 is a camera set's): the
  reader's message; nothing drawn.
The display input itself is not changed by any of this (the arrays are compared before/after).
"""
import os

import numpy as np

import proxyimages_testing as T
import representation_testing as R
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkImageData

R.setup(globals())
W, H = 96, 80
N = 40
centre = [(N - 1) / 2.0] * 3
pos = [centre[0] + 30.0, centre[1] - 20.0, centre[2] + 110.0]
up = [0.0, 1.0, 0.0]
view = R.make_view(W, H)

sphere = ProxyAnalyticVolume(Shape="Sphere Distance", Dimensions=[N, N, N])
gen = ProxyImages(Input=sphere, CameraModel="Perspective", IsoValues=[12.0], ImageSize=[W, H],
                  NumberOfIntervals=8)
R.generator_camera(gen, pos, centre, up)
gen.UpdatePipeline()
good = vtkImageData()
good.DeepCopy(servermanager.Fetch(gen))


def copy_of(image, drop_fields=(), drop_points=(), edit=None):
    out = vtkImageData()
    out.DeepCopy(image)
    for name in drop_fields:
        out.GetFieldData().RemoveArray(name)
    for name in drop_points:
        out.GetPointData().RemoveArray(name)
    if edit:
        edit(out)
    return out


def snapshot(image):
    if image is None:
        return None
    pd = image.GetPointData()
    from vtkmodules.util.numpy_support import vtk_to_numpy
    arrays = {pd.GetArray(i).GetName(): vtk_to_numpy(pd.GetArray(i)).copy() for i in range(pd.GetNumberOfArrays())}
    return (image.GetNumberOfPoints(), image.GetFieldData().GetNumberOfArrays(), arrays)


def same(a, b):
    return a[0] == b[0] and a[1] == b[1] and sorted(a[2]) == sorted(b[2]) and \
        all(np.array_equal(a[2][k], b[2][k]) for k in a[2])


def show_case(name, source, words, drawn, image=None, coloring="Layers"):
    """Shows `source` as Proxy Image, renders with a target check; returns the captured view."""
    messages = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(messages)
    try:
        before_input = snapshot(image)
        d = R.show_proxy(source, view)
        d.ProxyColoring = coloring
        d.Relighting = 1
        d.AmbientOcclusion = 1
        d.Enhancement = 1
        R.set_camera(view, pos, centre, up)
        Render(view)
        d.UpdatePropertyInformation()
        checks = int(d.GetPropertyValue("TargetChecks"))
        d.InvokeCommand("CheckRenderTargets")
        img = T.capture_view(view)
        d.UpdatePropertyInformation()
        after = int(d.GetPropertyValue("TargetChecks"))
        nonfinite = int(d.GetPropertyValue("NonFiniteTargetValues"))
        # A rotated view too, where the display draws.
        R.set_camera(view, R.rotate_about(pos, centre, up, 35.0), centre, up)
        d.InvokeCommand("CheckRenderTargets")
        rotated = T.capture_view(view)
        d.UpdatePropertyInformation()
        after_rot = int(d.GetPropertyValue("TargetChecks"))
        nonfinite_rot = int(d.GetPropertyValue("NonFiniteTargetValues"))
    finally:
        vtkOutputWindow.SetInstance(previous)
    text = messages.GetOutput()
    print("%s: captured messages:\n%s" % (name, text.strip()))
    for w in words:
        T.check(w in text, "%s: the message names the problem ('%s')" % (name, w))
    lit = int((img.max(axis=2) > 0).sum())
    if drawn:
        T.check(after == checks + 1 and after_rot == after + 1,
                "%s: the render-target check ran once per frame (%d -> %d -> %d)" % (name, checks, after, after_rot))
        T.check(nonfinite == 0 and nonfinite_rot == 0,
                "%s: every float render target is finite (%d, rotated %d non-finite)" % (name, nonfinite, nonfinite_rot))
        T.check(lit > 100, "%s: the proxies are drawn (%d lit pixels)" % (name, lit))
    else:
        # Nothing is drawn: no target exists to check, so the check cannot run (TargetChecks
        # stays), and the view stays background.
        T.check(after == checks and after_rot == checks,
                "%s: nothing rendered, no target check (%d -> %d -> %d)" % (name, checks, after, after_rot))
        T.check(lit == 0 and int((rotated.max(axis=2) > 0).sum()) == 0,
                "%s: nothing is drawn (%d lit pixels, rotated %d)" % (name, lit, int((rotated.max(axis=2) > 0).sum())))
    T.check(np.all(np.isfinite(img)) and np.all(np.isfinite(rotated)), "%s: the images are finite" % name)
    if image is not None:
        T.check(same(before_input, snapshot(image)), "%s: the input is untouched" % name)
    Hide(source, view)
    Delete(d)
    return img


# ---- the reference: good proxies ----
ref_img = show_case("good proxies", T.producer_for(good, "good"), [], True, image=good)

# ---- a data set that is not proxies ----
wavelet = Wavelet()
show_case("Wavelet (not proxies)", wavelet, ["not a proxy image data set"], False)

# ---- proxies with no Depth ----
gen_nodepth = ProxyImages(Input=sphere, CameraModel="Perspective", IsoValues=[], ImageSize=[W, H],
                          NumberOfIntervals=8)
R.generator_camera(gen_nodepth, pos, centre, up)
gen_nodepth.UpdatePipeline()
nodepth = vtkImageData()
nodepth.DeepCopy(servermanager.Fetch(gen_nodepth))
T.check(nodepth.GetPointData().GetArray("Depth") is None and nodepth.GetNumberOfPoints() == W * H,
        "the no-isovalue proxies have no Depth")
show_case("no Depth", T.producer_for(nodepth, "nodepth"), ["no Depth"], False, image=nodepth)
# The same with Depth removed from full proxies.
stripped = copy_of(good, drop_points=["Depth"])
show_case("Depth removed", T.producer_for(stripped, "stripped"), ["no Depth"], False, image=stripped)

# ---- proxies without VolumeBounds ----
nobounds = copy_of(good, drop_fields=["VolumeBounds"])
img = show_case("no VolumeBounds", T.producer_for(nobounds, "nobounds"), ["VolumeBounds"], True, image=nobounds)
diff = float(np.abs(img - ref_img).max())
T.check(diff <= 1.0, "no VolumeBounds: the same pixels as with them (max difference %.1f)" % diff)

# ---- a colour model fitted on other intervals ----
model = ColorModel(Input=gen, NumberOfClusters=4)
model.UpdatePipeline()
modelled = vtkImageData()
modelled.DeepCopy(servermanager.Fetch(model))
T.check(modelled.GetFieldData().GetArray("ColorModelIntervalEdges") is not None, "the model is attached")


def shift_edges(img):
    e = img.GetFieldData().GetArray("ColorModelIntervalEdges")
    for i in range(e.GetNumberOfTuples()):
        e.SetComponent(i, 0, e.GetComponent(i, 0) * 0.5 + 1.0)


other = copy_of(modelled, edit=shift_edges)
show_case("colour model on other intervals", T.producer_for(other, "other_intervals"),
          ["Colour prediction is off", "other intervals"], True, image=other, coloring="Reference")

# ---- bundles of an older (0) and a future (2) format version ----
out = T.output_dir()
bundle = os.path.join(out, "repr_bad_version.pxi.exr")
SaveData(bundle, proxy=gen)
raw = open(bundle, "rb").read()
tag = b"pxi.version\x00int\x00\x04\x00\x00\x00"
T.check(raw.count(tag + b"\x01\x00\x00\x00") >= 4, "the bundle carries pxi.version 1 in every part")
for version, words in ((0, ["invalid format version 0"]), (3, ["format version 3", "newer than this reader"])):
    path = os.path.join(out, "repr_version%d.pxi.exr" % version)
    with open(path, "wb") as f:
        f.write(raw.replace(tag + b"\x01\x00\x00\x00", tag + bytes([version, 0, 0, 0])))
    messages = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(messages)
    try:
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
    finally:
        vtkOutputWindow.SetInstance(previous)
    text = messages.GetOutput()
    for w in words:
        T.check(w in text, "bundle version %d: the reader's message says so ('%s')" % (version, w))
    show_case("bundle version %d" % version, reader, [], False)
    Delete(reader)

print("representation bad input checks passed")
