"""Shared helpers of the ProxyImages pvpython tests.

Environment (set by ctest, see Testing/Python/CMakeLists.txt): PROXYIMAGES_PLUGIN (the plugin .so),
PROXYIMAGES_DATA (data directory with the MNI152 volume), PROXYIMAGES_TEST_OUTPUT (scratch directory),
PROXYIMAGES_SOURCE (source tree).
"""
import os
import sys

import numpy as np

MNI152_FILE = "mni_icbm152_t1_tal_nlin_sym_09a_converted.nii"


def env_path(name, default=None):
    value = os.environ.get(name, default)
    if value is None:
        raise RuntimeError("environment variable %s is not set (run the test through ctest)" % name)
    return value


def output_dir():
    """Scratch directory of the tests (created if missing)."""
    d = env_path("PROXYIMAGES_TEST_OUTPUT", os.path.join(os.getcwd(), "proxyimages-test-output"))
    os.makedirs(d, exist_ok=True)
    return d


def load_plugin(ns):
    """Loads the ProxyImages plugin into the namespace `ns` (pass globals())."""
    from paraview.simple import LoadPlugin

    path = env_path("PROXYIMAGES_PLUGIN")
    if not os.path.exists(path):
        raise RuntimeError("plugin not found: %s" % path)
    LoadPlugin(path, remote=False, ns=ns)


def mni152_path():
    path = os.path.join(env_path("PROXYIMAGES_DATA"), MNI152_FILE)
    if not os.path.exists(path):
        raise RuntimeError("MNI152 volume missing: %s (run scripts/fetch-data.sh <build>)" % path)
    return path


def read_mni152():
    """The MNI152 T1 template as a vtkImageData (197x233x189 uint8, spacing 1)."""
    from vtkmodules.vtkIOImage import vtkNIFTIImageReader

    reader = vtkNIFTIImageReader()
    reader.SetFileName(mni152_path())
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0:
        raise RuntimeError("could not read %s" % mni152_path())
    return image


def producer_for(image, name):
    """A pipeline source (TrivialProducer) that outputs `image`."""
    from paraview.simple import TrivialProducer

    tp = TrivialProducer(registrationName=name)
    tp.GetClientSideObject().SetOutput(image)
    tp.UpdatePipeline()
    return tp


def fetch_arrays(proxy):
    """Fetches the output of `proxy`; returns (vtkImageData, {name: numpy array (H, W, comps)})."""
    from paraview import servermanager
    from vtkmodules.util.numpy_support import vtk_to_numpy

    data = servermanager.Fetch(proxy)
    w, h, _ = data.GetDimensions()
    pd = data.GetPointData()
    arrays = {}
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        arrays[a.GetName()] = vtk_to_numpy(a).reshape(h, w, a.GetNumberOfComponents()).copy()
    return data, arrays


def field_array(data, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    a = data.GetFieldData().GetAbstractArray(name)
    if a is None:
        raise AssertionError("field data array %s missing" % name)
    if a.IsA("vtkStringArray"):
        return [a.GetValue(i) for i in range(a.GetNumberOfValues())]
    return vtk_to_numpy(a).copy()


def capture_view(view):
    """The view's colour buffer as float RGB (H, W, 3) in [0, 255], row 0 at the bottom (as the
    proxy images)."""
    from paraview.simple import Render
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    Render(view)
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(view.GetRenderWindow())
    w2i.ReadFrontBufferOff()
    w2i.SetInputBufferTypeToRGB()
    w2i.ShouldRerenderOff()
    w2i.Update()
    img = w2i.GetOutput()
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, 3).astype(np.float64)


def quantize(rgb01):
    """Float [0,1] colour to 8-bit levels (as float), rounding as OpenGL does."""
    return np.clip(np.floor(np.asarray(rgb01, dtype=np.float64) * 255.0 + 0.5), 0.0, 255.0)


def psnr(a, b, peak=255.0):
    mse = np.mean((np.asarray(a, np.float64) - np.asarray(b, np.float64)) ** 2)
    if mse == 0:
        return float("inf")
    return 10.0 * np.log10(peak * peak / mse)


def save_png(path, rgb255):
    """Saves an (H, W, 3) array of 8-bit levels, row 0 at the bottom, as a PNG."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter

    a = np.ascontiguousarray(np.clip(rgb255, 0, 255).astype(np.uint8))
    h, w = a.shape[:2]
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    arr = numpy_to_vtk(a.reshape(h * w, -1), deep=1)
    arr.SetName("rgb")
    img.GetPointData().SetScalars(arr)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(img)
    writer.Write()


def check(condition, message):
    """Raises AssertionError with `message` when `condition` is false; prints it otherwise."""
    if not condition:
        raise AssertionError(message)
    print("ok:", message)
    sys.stdout.flush()
