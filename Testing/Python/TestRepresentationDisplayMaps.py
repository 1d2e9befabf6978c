"""The proxies share the volume display's colour and opacity maps (issues 3 and 4).

The generator gives the proxies an array in the volume's scalar units, named after the volume's
array and made their active scalars, so ParaView colours a new display of them by that name and
the display gets the volume's colour map and opacity map: the ones the colour/opacity editor
edits (it edits the LookupTable's ScalarOpacityFunction). Asserts:
- the array: named after the volume's array, field data ScalarArrayName, the active scalars;
  per pixel the attenuation-weighted mean of the interval centres (checked against numpy from
  Attenuation and IntervalEdges), the low end of ScalarRange where nothing was seen, the
  front-most layer's isovalue for depth-only proxies; a name clash gets " (volume)";
- a Proxy Image display of them (the volume shown first, as the GUI shows an opened file):
  coloured by that array, its LookupTable, ScalarOpacityFunction and the LUT's
  ScalarOpacityFunction are the volume display's (one object each), the LUT keeps the volume's
  range;
- LayerColors default to the display's colour map at the isovalue (8-bit capture), follow an
  edit of the map with only the composite rerun, and the opacity map at the isovalue when the
  map's opacity mapping is on; explicit LayerColors win; Solid Color falls back to the generating
  map (GenerationColorTable);
- colour prediction from the map the editor edits: with a colour model shown this way, editing
  the points of the LUT's own opacity function (what the editor does) runs the prediction and
  the view shows Predict Colors' result under that map; setting it back to the generating map
  shows the stored Reference again.
"""
import numpy as np

import colour_model_testing as cmt
import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())
ns = cmt.load_plugin()


def same(*proxies):
    """Whether the server-manager proxies are one and the same object."""
    ids = {p.SMProxy.GetGlobalIDAsString() if p is not None else None for p in proxies}
    return len(ids) == 1 and None not in ids

S = 96

# ---- the array in volume units --------------------------------------------------------------
vol = ProxyAnalyticVolume(Shape="Nested Shells", Dimensions=[48, 48, 48])
vol.UpdatePipeline()
name = vol.PointData.keys()[0]
vrange = vol.PointData[name].GetRange()
centre = [23.5, 23.5, 23.5]
pos = [centre[0] + 20.0, centre[1] + 30.0, centre[2] + 110.0]
up = [0.0, 1.0, 0.0]
gen = ProxyImages(Input=vol, ImageSize=[S, S], IsoValues=[0.5], NumberOfIntervals=8,
                  ScalarOpacityUnitDistance=1.0)
R.generator_camera(gen, pos, centre, up)
gen.UpdatePipeline()
data, arrays = T.fetch_arrays(gen)
T.check(name in arrays, "the proxies carry an array named after the volume's (%s)" % name)
T.check(data.GetPointData().GetScalars().GetName() == name, "it is the active scalars")
T.check(T.field_array(data, "ScalarArrayName") == [name], "field data ScalarArrayName names it")
srange = T.field_array(data, "ScalarRange")
edges = T.field_array(data, "IntervalEdges")
att = arrays["Attenuation"].astype(np.float64)
centres = 0.5 * (edges[:-1] + edges[1:])
total = att.sum(axis=2)
seen = total >= 1e-7
expected = np.where(seen, (att * centres).sum(axis=2) / np.maximum(total, 1e-30), srange[0])
err = np.abs(arrays[name][..., 0] - expected).max()
print("volume-unit array vs numpy: max |difference| %.3g; range %s, volume %s, %d of %d pixels see the volume"
      % (err, (float(arrays[name].min()), float(arrays[name].max())), vrange, seen.sum(), seen.size))
T.check(err <= 1e-5 * max(1.0, abs(srange[1])), "attenuation-weighted mean of the interval centres (%.3g)" % err)
T.check(0 < seen.sum() < seen.size, "the view has background and volume pixels")
T.check(np.all(arrays[name][~seen] == np.float32(srange[0])), "background: the low end of ScalarRange")
T.check(arrays[name].min() >= srange[0] and arrays[name].max() <= srange[1], "values inside ScalarRange")

depth_only = ProxyImages(Input=vol, ImageSize=[S, S], IsoValues=[0.8, 0.5], GenerateAttenuation=0,
                         GenerateReference=0)
R.generator_camera(depth_only, pos, centre, up)
depth_only.UpdatePipeline()
_, da = T.fetch_arrays(depth_only)
dep = da["Depth"]
front = np.where(dep < 0, np.inf, dep).argmin(axis=2)
hit = (dep >= 0).any(axis=2)
iso = np.array([0.8, 0.5])
exp_iso = np.where(hit, iso[front], srange[0])
T.check(np.abs(da[name][..., 0] - exp_iso).max() == 0.0 and hit.any(),
        "depth-only proxies: the front-most layer's isovalue")

clash = ProgrammableFilter(Input=vol)
# DeepCopy: a shallow copy would rename the volume's own array.
clash.Script = "self.GetOutput().DeepCopy(self.GetInput()); self.GetOutput().GetPointData().GetScalars().SetName('Depth')"
clash.UpdatePipeline()
gclash = ProxyImages(Input=clash, ImageSize=[24, 24], IsoValues=[0.5])
gclash.UpdatePipeline()
keys = gclash.PointData.keys()
T.check("Depth (volume)" in keys and keys.count("Depth") == 1,
        "a volume array named like a proxy array gets ' (volume)': %s" % keys)

# ---- a display of them shares the volume display's maps -----------------------------------
view = R.make_view(S, S)
R.set_camera(view, pos, centre, up)
vd = Show(vol, view)
vd.SetRepresentationType("Volume")  # the GUI's Volume display of the file: coloured by its scalars
vd.Visibility = 0
d = R.show_proxy(gen, view)
d.Relighting = 0  # unlit: a pixel shows its layer's colour itself
lut = GetColorTransferFunction(name)
pwf = GetOpacityTransferFunction(name)
T.check(d.ColorArrayName[1] == name, "the display is coloured by %s (%s)" % (name, list(d.ColorArrayName)))
T.check(same(d.LookupTable, lut, vd.LookupTable), "display and volume share the colour map")
T.check(same(d.ScalarOpacityFunction, pwf, vd.ScalarOpacityFunction, lut.ScalarOpacityFunction),
        "display, volume and the editor's LUT share the opacity map")
lr = lut.RGBPoints[0], lut.RGBPoints[-4]
T.check(abs(lr[0] - vrange[0]) < 1e-9 and abs(lr[1] - vrange[1]) < 1e-9,
        "the map keeps the volume's range %s (%s)" % (vrange, lr))

d.ProxyColoring = "Layers"
hitmask = (arrays["Depth"][..., 0] >= 0)
inner = hitmask.copy()
for a in (0, 1):
    for s in (-1, 1):
        inner &= np.roll(hitmask, s, axis=a)


def layer_colour():
    img = T.capture_view(view)
    return img[inner].mean(axis=0), img[inner].std(axis=0).max()


def lut_at(value):
    rgb = [0.0, 0.0, 0.0]
    lut.GetClientSideObject().GetColor(value, rgb)
    return T.quantize(np.array(rgb))


got, spread = layer_colour()
want = lut_at(0.5)
print("layer colour %s, the display's map at 0.5 %s" % (got, want))
T.check(np.abs(got - want).max() <= 1.0 and spread <= 1.0, "LayerColors default: the display's map at the isovalue")

lut.RGBPoints = [vrange[0], 0.1, 0.9, 0.2, vrange[1], 0.1, 0.9, 0.2]
Render(view)
d.SMProxy.InvokeCommand("ResetPassCounters")
got, _ = layer_colour()
c = R.counters(d)
T.check(np.abs(got - T.quantize(np.array([0.1, 0.9, 0.2]))).max() <= 1.0,
        "an edit of the display's map recolours the layer (%s)" % got)
lut.RGBPoints = [vrange[0], 0.9, 0.1, 0.1, vrange[1], 0.2, 0.2, 0.9]
d.SMProxy.InvokeCommand("ResetPassCounters")
got, _ = layer_colour()
c = R.counters(d)
ran = [n for n in R.PASS_COUNTERS if c[n] > 0]
T.check(np.abs(got - lut_at(0.5)).max() <= 1.0 and ran == ["CompositePassRuns"] and c["ShadersCompiled"] == 0,
        "a colour map edit reruns the composite only (%s)" % ran)

pwf.Points = [vrange[0], 0.0, 0.5, 0.0, 0.45, 0.0, 0.5, 0.0, 0.5, 0.4, 0.5, 0.0, vrange[1], 0.4, 0.5, 0.0]
opaque, _ = layer_colour()
lut.EnableOpacityMapping = 1
faded, _ = layer_colour()
a = pwf.GetClientSideObject().GetValue(0.5)
print("opacity mapping on: layer %s, opaque %s, map opacity at 0.5 %.3f" % (faded, opaque, a))
T.check(np.abs(faded - T.quantize(lut_at(0.5) / 255.0 * a)).max() <= 1.0,
        "opacity mapping on: the layer takes the opacity map at the isovalue (%.2f)" % a)
lut.EnableOpacityMapping = 0

d.LayerColors = [1.0, 1.0, 0.0]
got, _ = layer_colour()
T.check(np.abs(got - [255.0, 255.0, 0.0]).max() <= 1.0, "explicit LayerColors win")
d.LayerColors = []

ColorBy(d, None)
got, _ = layer_colour()
gct = T.field_array(data, "GenerationColorTable").reshape(-1, 3)
gtr = T.field_array(data, "GenerationTableRange")
idx = int(round((0.5 - gtr[0]) / (gtr[1] - gtr[0]) * 255))
T.check(np.abs(got - T.quantize(gct[idx])).max() <= 1.0, "Solid Color: the generating map at the isovalue")
Hide(gen, view)
Delete(view)
del view

# ---- colour prediction from the map the editor edits (issue 4) --------------------------------
volume = "Asymmetric Blobs"
src, rng, cam = cmt.make_volume(volume, dims=64)
src.UpdatePipeline()
bname = src.PointData.keys()[0]
blut = GetColorTransferFunction(bname)
bpwf = GetOpacityTransferFunction(bname)
blut.RGBPoints = cmt.color_function(rng).RGBPoints
blut.ColorSpace = "RGB"
gens = []
for t in (0.0, 0.5, 1.0):
    bpwf.Points = cmt.opacity_points(volume, t, rng[0], rng[1])
    g = ns["ProxyImages"](Input=src, ImageSize=[S, S], NumberOfIntervals=16, IsoValues=[0.5],
                          ScalarOpacityFunction=cmt.opacity_function(volume, t, rng),
                          ColorTransferFunction=blut, ScalarOpacityUnitDistance=1.0, **cam)
    g.UpdatePipeline()
    gens.append(g)
model = ns["ColorModel"](Input=gens, NumberOfClusters=24)
model.UpdatePipeline()
view = R.make_view(S, S)
R.set_camera(view, cam["CameraPosition"], cam["CameraFocalPoint"], cam["CameraViewUp"])
bvd = Show(src, view)
bvd.SetRepresentationType("Volume")
bvd.Visibility = 0
d = R.show_proxy(model, view)
d.ProxyColoring = "Reference"
T.check(same(d.ScalarOpacityFunction, bpwf, blut.ScalarOpacityFunction),
        "the model's display reads the opacity map the editor edits")
bpwf.Points = cmt.opacity_points(volume, 0.0, rng[0], rng[1])  # the first training map
Render(view)
d.UpdatePropertyInformation()
T.check(int(d.GetPropertyValue("PredictionActive")) == 0, "the generating map: the stored Reference")
stored = T.capture_view(view)
d.SMProxy.InvokeCommand("ResetPassCounters")
bpwf.Points = cmt.opacity_points(volume, 0.75, rng[0], rng[1])  # an edit in the editor
img = T.capture_view(view)
d.UpdatePropertyInformation()
runs = int(d.GetPropertyValue("PredictionPassRuns"))
pc = ns["PredictColors"](Input=model, ScalarOpacityFunction=bpwf)
pc.UpdatePipeline()
_, parr = T.fetch_arrays(pc)
expected = T.quantize(parr["Predicted"][..., :3])
err = np.abs(img - expected)
print("editor edit: prediction runs %d; view vs Predict Colors max %.0f levels; vs stored mean %.2f"
      % (runs, err.max(), np.abs(img - stored).mean()))
T.check(runs == 1 and int(d.GetPropertyValue("PredictionActive")) == 1, "the edit runs the prediction once")
T.check(err.max() <= 1.0, "the view shows the prediction under the edited map")
T.check(np.abs(img - stored).mean() > 1.0, "the prediction differs from the stored Reference")
bpwf.Points = cmt.opacity_points(volume, 0.0, rng[0], rng[1])
back = T.capture_view(view)
d.UpdatePropertyInformation()
T.check(int(d.GetPropertyValue("PredictionActive")) == 0 and np.abs(back - stored).max() <= 1.0,
        "back to the generating map: the stored Reference")
print("OK")
