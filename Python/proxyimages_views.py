"""PNG views of proxy image data sets (numpy + OpenImageIO), for the demo and the docs.

Every function takes numpy arrays laid out as the proxy contract says: pixel (i, j) is column i
from the left and row j from the bottom, so arrays are reshaped to (H, W, C) with row 0 at the
bottom and flipped when written.
"""
import numpy as np


def views_of(data):
    """The proxy image data sets of `data`: [data] for a vtkImageData, the blocks in order for a
    camera set (the vtkMultiBlockDataSet of Proxy Images' CameraSet Ring / Sphere)."""
    if data.IsA("vtkMultiBlockDataSet"):
        return [data.GetBlock(i) for i in range(data.GetNumberOfBlocks())]
    if not data.IsA("vtkImageData"):
        raise TypeError("not a proxy image data set or a camera set: a %s" % data.GetClassName())
    return [data]


def _view(data, view):
    views = views_of(data)
    if not 0 <= view < len(views):
        raise IndexError("view %d of a set of %d view(s)" % (view, len(views)))
    return views[view]


def proxy_arrays(image, view=0):
    """Returns {name: (H, W, C) float array} for the point arrays of a vtkImageData proxy, or of
    view `view` of a camera set."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    image = _view(image, view)
    w, h, _ = image.GetDimensions()
    pd = image.GetPointData()
    out = {}
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        out[a.GetName()] = vtk_to_numpy(a).reshape(h, w, -1).astype(np.float64)
    return out


def field_value(image, name, view=None):
    """A field-data entry as a numpy array (or a list of strings). For a camera set, `view` None
    reads the set's own field data (CameraSet, NumberOfViews, Overscan), a number that view's."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    fd = (image if view is None else _view(image, view)).GetFieldData()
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
    """Writes an (H, W, 3) float image in [0, 1] (row 0 at the bottom) as an 8-bit PNG, through
    OpenImageIO (any extension OpenImageIO knows works: .png, .tif, .exr ...)."""
    import OpenImageIO as oiio
    data = np.ascontiguousarray(to_uint8(rgb)[::-1])  # image files store the top row first
    h, w, c = data.shape
    buf = oiio.ImageBuf(oiio.ImageSpec(w, h, c, "uint8"))
    buf.set_pixels(oiio.ROI(), data)
    if not buf.write(str(path)):
        raise RuntimeError("OpenImageIO could not write %s: %s" % (path, buf.geterror()))
    return path


def read_image(path):
    """Reads an ordinary image file through OpenImageIO as float (H, W, C) in [0, 1] for 8-bit
    files, row 0 at the bottom (the proxy layout)."""
    import OpenImageIO as oiio
    buf = oiio.ImageBuf(str(path))
    pixels = buf.get_pixels(oiio.FLOAT)
    if pixels is None or buf.has_error:
        raise RuntimeError("OpenImageIO could not read %s: %s" % (path, buf.geterror()))
    return np.asarray(pixels, dtype=np.float64)[::-1].copy()


def compare_images(a, b):
    """OpenImageIO's ImageBufAlgo.compare of two (H, W, C) float arrays on a [0, 1] scale.
    Returns a dict with psnr (dB), rms, mean and max error."""
    import OpenImageIO as oiio
    bufs = []
    for x in (a, b):
        x = np.ascontiguousarray(np.asarray(x, dtype=np.float32))
        if x.ndim == 2:
            x = x[..., None]
        buf = oiio.ImageBuf(oiio.ImageSpec(x.shape[1], x.shape[0], x.shape[2], "float"))
        buf.set_pixels(oiio.ROI(), x)
        bufs.append(buf)
    r = oiio.ImageBufAlgo.compare(bufs[0], bufs[1], 1.0, 1.0)
    return {"psnr": float(r.PSNR), "rms": float(r.rms_error), "mean": float(r.meanerror),
            "max": float(r.maxerror)}


def write_figure(fig, path, dpi=100):
    """Writes a matplotlib figure as an image file through OpenImageIO (the project writes every
    ordinary image with OpenImageIO): the figure is rendered with the Agg canvas to RGBA pixels."""
    import OpenImageIO as oiio
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    fig.set_dpi(dpi)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    rgba = np.ascontiguousarray(np.asarray(canvas.buffer_rgba(), dtype=np.uint8))  # top row first
    h, w, c = rgba.shape
    buf = oiio.ImageBuf(oiio.ImageSpec(w, h, c, "uint8"))
    buf.set_pixels(oiio.ROI(), rgba)
    if not buf.write(str(path)):
        raise RuntimeError("OpenImageIO could not write %s: %s" % (path, buf.geterror()))
    return path
