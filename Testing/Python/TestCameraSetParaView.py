"""Camera sets of Proxy Images in ParaView (CameraSet, NumberOfViews, Overscan).

- CameraSet 'Ring' / 'Sphere' makes the filter's output a multiblock data set of NumberOfViews
  proxy image data sets (the data information says so), with CameraSet, NumberOfViews and
  Overscan as its field data and each block a complete proxy image data set (camera field data,
  every array, the widened size); 'Single' makes it an image again.
- View 0 of a Ring with Overscan 0 is the Single output at the same camera, array for array.
- SaveData('x.pxi.exr') of a set and OpenDataFile give back the same multiblock (Float: exact).
- The Proxy Image representation, chosen for a set, shows view 0 (with a warning): its frame is
  the one of the Single proxies at that camera, pixel for pixel; nothing fails.
- Python/proxyimages_views.py reads a set's views and field data; a view beyond the set is
  refused with IndexError.
- A bad NumberOfViews is refused with an error naming it and an empty output (no crash).
"""
import os
import sys

import numpy as np

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

import proxyimages_testing as pt

paraview.simple._DisableFirstRenderCameraReset()  # noqa: F405
pt.load_plugin(globals())
out = pt.output_dir()


def block_arrays(image):
    w, h, _ = image.GetDimensions()
    pd = image.GetPointData()
    return {pd.GetArray(i).GetName(): vtk_to_numpy(pd.GetArray(i)).reshape(h, w, -1).copy()
            for i in range(pd.GetNumberOfArrays())}


vol = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[32, 32, 32])
camera = dict(CameraPosition=[15.5, 15.5, 90.0], CameraFocalPoint=[15.5, 15.5, 15.5],
              CameraViewUp=[0.0, 1.0, 0.0], CameraViewAngle=35.0)
gen = ProxyImages(Input=vol, ImageSize=[48, 40], IsoValues=[0.3, 0.6], NumberOfIntervals=6, **camera)
gen.CameraSet = "Ring"
gen.NumberOfViews = 3
gen.Overscan = 0.0
gen.UpdatePipeline()
info = gen.GetDataInformation()
pt.check(info.GetDataSetTypeAsString() == "vtkMultiBlockDataSet",
         "a Ring makes a multiblock data set (%s)" % info.GetDataSetTypeAsString())
pt.check(info.GetNumberOfPoints() == 3 * 48 * 40, "3 views of 48 x 40 points")
ring = servermanager.Fetch(gen)
pt.check(ring.GetNumberOfBlocks() == 3, "3 blocks")
pt.check(pt.field_array(ring, "CameraSet") == ["Ring"] and
         int(pt.field_array(ring, "NumberOfViews")[0]) == 3 and
         float(pt.field_array(ring, "Overscan")[0]) == 0.0,
         "the set's field data: CameraSet Ring, NumberOfViews 3, Overscan 0")
for v in range(3):
    b = ring.GetBlock(v)
    pt.check(b.IsA("vtkImageData") and pt.field_array(b, "CameraModel") == ["Perspective"] and
             b.GetPointData().GetArray("Reference") is not None,
             "view %d is a complete proxy image data set" % v)
ring_arrays = [block_arrays(ring.GetBlock(v)) for v in range(3)]
pos1 = pt.field_array(ring.GetBlock(1), "CameraPosition")
back = np.array(camera["CameraPosition"]) - np.array(camera["CameraFocalPoint"])
turned = np.array([back[2] * np.sin(2 * np.pi / 3), 0.0, back[2] * np.cos(2 * np.pi / 3)])
pt.check(np.allclose(pos1 - np.array(camera["CameraFocalPoint"]), turned, atol=1e-9),
         "view 1 is the camera turned by 120 degrees about the up (%s)" % pos1)

gen.Overscan = 0.1
gen.CameraSet = "Sphere"
gen.NumberOfViews = 4
gen.UpdatePipeline()
sphere = servermanager.Fetch(gen)
dims = sphere.GetBlock(0).GetDimensions()
pt.check(sphere.GetNumberOfBlocks() == 4 and tuple(dims[:2]) == (48 + 2 * 2, 40 + 2 * 2),
         "a Sphere of 4 with Overscan 0.1: 4 views of 52 x 44 (%s)" % (dims,))
pt.check(pt.field_array(sphere, "CameraSet") == ["Sphere"], "CameraSet Sphere")

gen.CameraSet = "Single"
gen.UpdatePipeline()
pt.check(gen.GetDataInformation().GetDataSetTypeAsString() == "vtkImageData", "Single is an image again")
single_data, single_arrays = pt.fetch_arrays(gen)
same = sorted(single_arrays) == sorted(ring_arrays[0]) and all(
    np.array_equal(single_arrays[k], ring_arrays[0][k]) for k in single_arrays)
pt.check(same, "view 0 of the Ring is the Single output, array for array")

# The PNG helpers (Python/proxyimages_views.py) take a set and a view number.
V = pt._views()
pt.check(all(np.array_equal(V.proxy_arrays(ring, 2)[k], ring_arrays[2][k]) for k in ring_arrays[2]) and
         V.field_value(ring, "CameraSet") == ["Ring"] and
         np.array_equal(V.field_value(ring, "CameraPosition", 1), pos1) and len(V.views_of(ring)) == 3,
         "proxyimages_views reads a set's views and field data")
try:
    V.proxy_arrays(ring, 3)
    pt.check(False, "view 3 of 3 is refused")
except IndexError as e:
    pt.check("view 3 of a set of 3" in str(e), "view 3 of 3 is refused (%s)" % e)

# ---- Bundles -------------------------------------------------------------------------------
gen.CameraSet = "Ring"
gen.NumberOfViews = 3
gen.Overscan = 0.0
gen.UpdatePipeline()
path = os.path.join(out, "paraview_ring.pxi.exr")
if os.path.exists(path):
    os.remove(path)
SaveData(path, proxy=gen, Precision="Float", Compression="ZIP")  # noqa: F405
pt.check(os.path.exists(path), "SaveData wrote the set")
reader = OpenDataFile(path)  # noqa: F405
reader.UpdatePipeline()
back_set = servermanager.Fetch(reader)
pt.check(back_set.IsA("vtkMultiBlockDataSet") and back_set.GetNumberOfBlocks() == 3,
         "the bundle reads back as a multiblock of 3 views")
exact = all(all(np.array_equal(block_arrays(back_set.GetBlock(v))[k], ring_arrays[v][k])
                for k in ring_arrays[v]) for v in range(3))
pt.check(exact, "every view's arrays read back exactly")
pt.check(pt.field_array(back_set, "CameraSet") == ["Ring"], "the set's field data read back")

# ---- The Proxy Image representation shows view 0 ---------------------------------------------
view = CreateRenderView()  # noqa: F405
view.ViewSize = [96, 80]
view.OrientationAxesVisibility = 0
view.UseFXAA = 0
view.CameraPosition = camera["CameraPosition"]
view.CameraFocalPoint = camera["CameraFocalPoint"]
view.CameraViewUp = camera["CameraViewUp"]
view.CameraViewAngle = camera["CameraViewAngle"]
view.Background = [0, 0, 0]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
shown = Show(reader, view)  # noqa: F405
shown.SetRepresentationType("Proxy Image")
# Explicit layer colours: the display's colour map would follow each input's data range.
shown.LayerColors = [1.0, 0.5, 0.2, 0.2, 0.6, 1.0]
shown.LayerOpacities = [1.0, 1.0]
frames = {}
frames["set"] = pt.capture_view(view)
Hide(reader, view)  # noqa: F405
gen.CameraSet = "Single"
gen.UpdatePipeline()
shown_single = Show(gen, view)  # noqa: F405
shown_single.SetRepresentationType("Proxy Image")
shown_single.LayerColors = [1.0, 0.5, 0.2, 0.2, 0.6, 1.0]
shown_single.LayerOpacities = [1.0, 1.0]
frames["single"] = pt.capture_view(view)
lit = float(np.mean(frames["single"].sum(axis=2) > 0))
hits = float(np.mean(single_arrays["Depth"][:, :, 0] >= 0))
# Measured: 2.6% of the view's pixels lit, 4.5% of the proxy pixels hit the first isovalue.
pt.check(lit > 0.5 * hits > 0, "the Single proxies draw something (%.1f%% of the pixels lit, %.1f%% "
         "of the proxy pixels hit)" % (100 * lit, 100 * hits))
pt.check(np.array_equal(frames["set"], frames["single"]),
         "a set shown as Proxy Image draws view 0: the Single proxies' frame, pixel for pixel")

# ---- Bad input ---------------------------------------------------------------------------------
bad = ProxyImages(Input=vol, ImageSize=[16, 16], IsoValues=[0.3])
bad.CameraSet = "Ring"
bad.NumberOfViews = 0  # outside the XML domain, as a script may set it
messages = []
tag = bad.GetClientSideObject().AddObserver("ErrorEvent", lambda o, e: messages.append(e))
bad.UpdatePipeline()
bad_out = servermanager.Fetch(bad)
pt.check(messages and bad_out.GetNumberOfBlocks() == 0,
         "NumberOfViews 0 is refused with an error and an empty set")
print("TestCameraSetParaView: all checks passed")
sys.stdout.flush()
os._exit(0)
