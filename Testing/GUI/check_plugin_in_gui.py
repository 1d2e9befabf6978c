"""Run inside the ParaView GUI (paraview --script=... --exit) with PV_PLUGIN_PATH pointing at the
plugin: the plugin auto-loads like Tools > Manage Plugins would load it, the Proxy Images filter
and the analytic source exist, and they produce proxies. Prints GUI-PLUGIN-OK on success."""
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
from paraview import servermanager

pxm = servermanager.ProxyManager()
missing = [name for group, name in [("filters", "ProxyImages"), ("sources", "ProxyAnalyticVolume")]
           if pxm.GetPrototypeProxy(group, name) is None]
if missing:
    print("GUI-PLUGIN-MISSING", missing)
else:
    volume = ProxyAnalyticVolume(Dimensions=[24, 24, 24])
    proxies = ProxyImages(Input=volume, ImageSize=[40, 30], IsoValues=[0.5])
    proxies.UpdatePipeline()
    info = proxies.GetDataInformation()
    # Drawn in the GUI's own render view as a Proxy Image display: lit pixels where the proxies
    # are, the background elsewhere.
    from vtkmodules.util.numpy_support import vtk_to_numpy
    view = GetActiveViewOrCreate("RenderView")
    d = Show(proxies, view)
    d.SetRepresentationType("Proxy Image")
    view.CameraPosition = [11.5, 11.5, 11.5 + 80.0]
    view.CameraFocalPoint = [11.5, 11.5, 11.5]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    Render(view)
    img = screenshot(view)  # as ParaView captures a screenshot of the GUI's view
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars())
    px = a.reshape(h, w, a.shape[1])[..., :3].astype(float)
    corner = px[2, 2]
    drawn = int((abs(px - corner).max(axis=2) > 8).sum())
    centre = px[h // 2, w // 2]
    ok = info.GetNumberOfPoints() == 40 * 30 and "Reference" in proxies.PointData.keys()
    ok = ok and drawn > 100 and abs(centre - corner).max() > 8
    print("GUI-PLUGIN-OK" if ok else "GUI-PLUGIN-BAD-OUTPUT", info.GetNumberOfPoints(),
          proxies.PointData.keys(), "drawn pixels", drawn, "centre", list(centre), "corner", list(corner))
