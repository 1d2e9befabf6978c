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


def _views():
    """The project's image helpers (Python/proxyimages_views.py): OpenImageIO file I/O and metrics."""
    source = os.environ.get("PROXYIMAGES_SOURCE",
                            os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    path = os.path.join(source, "Python")
    if path not in sys.path:
        sys.path.insert(0, path)
    import proxyimages_views
    return proxyimages_views


def psnr(a, b, peak=255.0):
    """PSNR in dB of two images on a 0..peak scale, by OpenImageIO's ImageBufAlgo.compare."""
    a = np.asarray(a, np.float64) / peak
    b = np.asarray(b, np.float64) / peak
    if np.array_equal(a, b):
        return float("inf")
    return _views().compare_images(a, b)["psnr"]


def save_png(path, rgb255):
    """Saves an (H, W, 3) array of 8-bit levels, row 0 at the bottom, as a PNG (OpenImageIO)."""
    _views().write_png(path, np.clip(np.asarray(rgb255, np.float64), 0, 255) / 255.0)


def check(condition, message):
    """Raises AssertionError with `message` when `condition` is false; prints it otherwise."""
    if not condition:
        raise AssertionError(message)
    print("ok:", message)
    sys.stdout.flush()
