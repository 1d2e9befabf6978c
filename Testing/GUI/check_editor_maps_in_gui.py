"""Run inside the ParaView GUI (paraview --script=... --exit, plugin from PV_PLUGIN_PATH): the
colour/opacity editor's maps reach the Proxy Image display (issues 3 and 4). A volume shown as a
Volume display, proxies of it with a colour model shown as Proxy Image in the GUI's own render
view: the display is coloured by the volume's array and reads the LUT's ScalarOpacityFunction
(the function pqColorOpacityEditorWidget edits); editing that function's points makes the view
predict, restoring them shows the stored Reference. Prints GUI-MAPS-OK on success."""
from paraview.simple import *  # noqa: F401,F403


def screenshot(view):
    """The view as File > Save Screenshot writes it (SaveScreenshot), read back as image data."""
    import os
    import tempfile
    from vtkmodules.vtkIOImage import vtkPNGReader
    path = os.path.join(tempfile.mkdtemp(), "view.png")
    SaveScreenshot(path, view, ImageResolution=[320, 240], OverrideColorPalette="BlackBackground")
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def same(*proxies):
    ids = {p.SMProxy.GetGlobalIDAsString() if p is not None else None for p in proxies}
    return len(ids) == 1 and None not in ids


def prediction_active(display):
    display.UpdatePropertyInformation()
    return int(display.GetPropertyValue("PredictionActive"))


problems = []
view = GetActiveViewOrCreate("RenderView")
volume = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[40, 40, 40])
volume.UpdatePipeline()
name = volume.PointData.keys()[0]
vd = Show(volume, view)
vd.SetRepresentationType("Volume")
lut = GetColorTransferFunction(name)
pwf = GetOpacityTransferFunction(name)
rng = volume.PointData[name].GetRange()
lo, hi = rng


def ramp(start):
    return [lo, 0.0, 0.5, 0.0, lo + start * (hi - lo), 0.0, 0.5, 0.0, hi, 0.8, 0.5, 0.0]


cam = dict(CameraPosition=[19.5 + 60.0, 19.5 - 90.0, 19.5 + 50.0], CameraFocalPoint=[19.5] * 3,
           CameraViewUp=[0.0, 0.0, 1.0], CameraViewAngle=30.0)
gens = []
for start in (0.2, 0.4, 0.6):
    f = CreatePiecewiseFunction()
    f.Points = ramp(start)
    g = ProxyImages(Input=volume, ImageSize=[64, 64], NumberOfIntervals=16, IsoValues=[0.5],
                    ScalarOpacityFunction=f, ColorTransferFunction=lut, **cam)
    g.UpdatePipeline()
    gens.append(g)
model = ColorModel(Input=gens, NumberOfClusters=8)
model.UpdatePipeline()
Hide(volume, view)
d = Show(model, view)
d.SetRepresentationType("Proxy Image")
d.ProxyColoring = "Reference"
Render(view)  # the first render resets the camera: set it after
view.CameraPosition = cam["CameraPosition"]
view.CameraFocalPoint = cam["CameraFocalPoint"]
view.CameraViewUp = cam["CameraViewUp"]
if d.ColorArrayName[1] != name:
    problems.append("coloured by %s, not %s" % (list(d.ColorArrayName), name))
if not same(d.LookupTable, lut, vd.LookupTable):
    problems.append("the display does not share the volume's colour map")
if not same(d.ScalarOpacityFunction, lut.ScalarOpacityFunction, pwf):
    problems.append("the display does not read the editor's opacity map")
def pixels():
    """The GUI view's image (H, W, 3), rendered as ParaView captures a screenshot."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    Render(view)
    img = screenshot(view)
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars())
    return a.reshape(h, w, a.shape[1])[..., :3].astype(float)


d.Visibility = 0  # the view without the proxies
background = pixels()
d.Visibility = 1
pwf.Points = ramp(0.2)
stored = pixels()
if prediction_active(d) != 0:
    problems.append("the generating map predicts")
drawn = int((abs(stored - background).max(axis=2) > 8).sum())
print("GUI: view %s, background levels %g..%g, with the proxies %g..%g" % (
    stored.shape, background.min(), background.max(), stored.min(), stored.max()))
print("GUI: %d pixels of the view drawn by the Proxy Image display" % drawn)
if drawn < 200:
    problems.append("the Proxy Image display draws %d pixels in the GUI's view" % drawn)
pwf.Points = ramp(0.5)  # what the editor does when a point is dragged
predicted = pixels()
if prediction_active(d) != 1:
    problems.append("an edited map does not predict")
changed = int((abs(predicted - stored).max(axis=2) > 8).sum())
print("GUI: %d pixels changed by the prediction" % changed)
if changed < 50:
    problems.append("the prediction changes only %d pixels of the GUI's view" % changed)
pwf.Points = ramp(0.2)
Render(view)
if prediction_active(d) != 0:
    problems.append("the restored map still predicts")
print("GUI-MAPS-OK" if not problems else "GUI-MAPS-BAD %s" % problems)
import sys  # noqa: E402
sys.stdout.flush()
