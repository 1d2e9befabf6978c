"""PNG views of proxy image data sets (numpy + VTK's PNG writer), for the demo and the docs.

Every function takes numpy arrays laid out as the proxy contract says: pixel (i, j) is column i
from the left and row j from the bottom, so arrays are reshaped to (H, W, C) with row 0 at the
bottom and flipped when written.
"""
import numpy as np


def proxy_arrays(image):
    """Returns {name: (H, W, C) float array} for the point arrays of a vtkImageData proxy."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    w, h, _ = image.GetDimensions()
    pd = image.GetPointData()
    out = {}
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        out[a.GetName()] = vtk_to_numpy(a).reshape(h, w, -1).astype(np.float64)
    return out


def field_value(image, name):
    """A field-data entry as a numpy array (or a list of strings)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    fd = image.GetFieldData()
    arr = fd.GetAbstractArray(name)
    if arr is None:
        raise KeyError(name)
    if arr.IsA("vtkStringArray"):
        return [arr.GetValue(i) for i in range(arr.GetNumberOfValues())]
    return vtk_to_numpy(arr).copy()


def to_uint8(rgb):
    return (np.clip(rgb, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def depth_view(depth):
    """Grey ramp, near = white, far = dark grey, misses (-1) black. depth: (H, W)."""
    hit = depth >= 0
    img = np.zeros(depth.shape + (3,))
    if hit.any():
        lo, hi = depth[hit].min(), depth[hit].max()
        g = 1.0 - 0.8 * (depth - lo) / max(hi - lo, 1e-12)
        img[hit] = g[hit][:, None]
    return img


def scalar_view(values, vmax=None):
    """Values >= 0 as a grey ramp (negative = no data, black)."""
    v = np.where(values >= 0, values, 0.0)
    vmax = vmax if vmax is not None else max(float(v.max()), 1e-12)
    return np.repeat((v / vmax)[..., None], 3, axis=2)


def reference_over(reference, background=(0.0, 0.0, 0.0)):
    """Premultiplied RGBA composited over a background colour."""
    rgb = reference[..., :3]
    a = reference[..., 3:4]
    return rgb + (1.0 - a) * np.asarray(background)[None, None, :]


def attenuation_panel(attenuation, columns=4, gap=2):
    """All L intervals as a grid of grey images, each scaled to the largest attenuation."""
    h, w, L = attenuation.shape
    rows = (L + columns - 1) // columns
    vmax = max(float(attenuation.max()), 1e-12)
    panel = np.full((rows * h + (rows - 1) * gap, columns * w + (columns - 1) * gap, 3), 0.25)
    for k in range(L):
        r, c = k // columns, k % columns
        # Row 0 of the panel is its top; images are bottom-up, so place rows from the top.
        y0 = (rows - 1 - r) * (h + gap)
        x0 = c * (w + gap)
        panel[y0:y0 + h, x0:x0 + w] = np.repeat((attenuation[..., k] / vmax)[..., None], 3, axis=2)
    return panel


def write_png(path, rgb):
    """Writes an (H, W, 3) float image in [0, 1] (row 0 at the bottom) as PNG."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk
    data = to_uint8(rgb)
    h, w, _ = data.shape
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    arr = numpy_to_vtk(data.reshape(-1, 3), deep=True)
    arr.SetName("PNG")
    img.GetPointData().SetScalars(arr)
    writer = vtkPNGWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(img)
    writer.Write()
    return path
