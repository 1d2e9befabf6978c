"""Cases of the scale-out tests (issue 7): the same pipelines run serially in pvpython
(TestScaleOutSerialReference.py writes their arrays to .npz) and distributed under
mpiexec pvbatch (TestMPIScaleOut.py compares). Every case builds a Proxy Images filter on a
volume source; `cases()` lists (name, builder)."""
import os

import numpy as np

import proxyimages_testing as pt

MODELS = ["Perspective", "Orthographic", "Volume Distortion"]
PVTI_NAME = "mni152_pieces.pvti"
# The namespace the plugin was loaded into (the test script sets it to its globals()).
NS = {}


def rank0_nifti_script(path):
    """The script of a ProgrammableSource that reads the NIfTI file `path` with
    vtkNIFTIImageReader on rank 0 only: a serial reader, the other ranks output nothing."""
    return ("from vtkmodules.vtkParallelCore import vtkMultiProcessController\n"
            "from vtkmodules.vtkIOImage import vtkNIFTIImageReader\n"
            "c = vtkMultiProcessController.GetGlobalController()\n"
            "if c is None or c.GetLocalProcessId() == 0:\n"
            "    r = vtkNIFTIImageReader()\n"
            "    r.SetFileName(%r)\n"
            "    r.Update()\n"
            "    self.GetOutput().ShallowCopy(r.GetOutput())\n" % path)


def ref_dir():
    d = os.path.join(pt.output_dir(), "scaleout")
    os.makedirs(d, exist_ok=True)
    return d


def write_mni_pvti():
    """MNI152 as a .pvti of 4 real pieces (slabs along z that share their boundary planes, as
    VTK's structured pieces do); returns its path. Each piece is written by vtkXMLImageDataWriter
    in "binary" mode (base64 inside each DataArray): files with an AppendedData section, raw or
    base64, cannot be read by ParaView 5.11's XML reader with the libexpat1 of current Debian
    bookworm (2.5.0-1+deb12u2: "not well-formed (invalid token)")."""
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

    try:
        from vtkmodules.vtkImagingCore import vtkExtractVOI as Extract
    except ImportError:
        from vtkmodules.vtkFiltersCore import vtkExtractVOI as Extract
    image = pt.read_mni152()
    ext = image.GetExtent()
    name = image.GetPointData().GetScalars().GetName()
    type_name = {2: "Int8", 3: "UInt8", 4: "Int16", 5: "UInt16", 6: "Int32", 7: "UInt32",
                 10: "Float32", 11: "Float64"}[image.GetPointData().GetScalars().GetDataType()]
    path = os.path.join(ref_dir(), PVTI_NAME)
    stem = os.path.splitext(PVTI_NAME)[0]
    n = 4
    cuts = [ext[4] + round((ext[5] - ext[4]) * k / n) for k in range(n + 1)]
    pieces = []
    for k in range(n):
        sub = [ext[0], ext[1], ext[2], ext[3], cuts[k], cuts[k + 1]]
        voi = Extract()
        voi.SetInputData(image)
        voi.SetVOI(*sub)
        voi.Update()
        piece_name = "%s_%d.vti" % (stem, k)
        w = vtkXMLImageDataWriter()
        w.SetInputData(voi.GetOutput())
        w.SetFileName(os.path.join(ref_dir(), piece_name))
        w.SetDataModeToBinary()  # base64 inside each DataArray: no AppendedData section
        if not w.Write():
            raise RuntimeError("could not write " + piece_name)
        pieces.append((sub, piece_name))
    o, sp = image.GetOrigin(), image.GetSpacing()
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PImageData" version="0.1" byte_order="LittleEndian" '
                'header_type="UInt32">\n')
        f.write('  <PImageData WholeExtent="%s" GhostLevel="0" Origin="%s" Spacing="%s">\n' % (
            " ".join(map(str, ext)), " ".join(map(repr, o)), " ".join(map(repr, sp))))
        f.write('    <PPointData Scalars="%s">\n      <PDataArray type="%s" Name="%s"/>\n'
                '    </PPointData>\n' % (name, type_name, name))
        for sub, piece_name in pieces:
            f.write('    <Piece Extent="%s" Source="%s"/>\n' % (" ".join(map(str, sub)), piece_name))
        f.write("  </PImageData>\n</VTKFile>\n")
    return path


def _camera(gen, model, pos, foc, up=(0, 1, 0), angle=30.0, scale=1.0):
    gen.CameraModel = model
    gen.CameraPosition = list(pos)
    gen.CameraFocalPoint = list(foc)
    gen.CameraViewUp = list(up)
    gen.CameraViewAngle = angle
    gen.CameraParallelScale = scale


def _maps(lo, hi, peak):
    from paraview.simple import CreatePiecewiseFunction, GetColorTransferFunction

    otf = CreatePiecewiseFunction(Points=[lo, 0.0, 0.5, 0.0, peak, 0.6, 0.5, 0.0, hi, 0.9, 0.5, 0.0])
    ctf = GetColorTransferFunction("ScaleOutColors")
    ctf.RGBPoints = [lo, 0.1, 0.2, 0.8, 0.5 * (lo + hi), 0.9, 0.9, 0.9, hi, 0.8, 0.1, 0.1]
    return otf, ctf


def analytic(model, camera="oblique", spacing="Equal Count"):
    ProxyAnalyticVolume, ProxyImages = NS["ProxyAnalyticVolume"], NS["ProxyImages"]

    src = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[40, 36, 46])
    src.UpdatePipelineInformation()
    otf, ctf = _maps(0.0, 1.0, 0.7)
    gen = ProxyImages(Input=src, ImageSize=[72, 60], IsoValues=[0.25, 0.55], NumberOfIntervals=8,
                      IntervalSpacing=spacing, ScalarOpacityFunction=otf,
                      ColorTransferFunction=ctf, ScalarOpacityUnitDistance=4.0)
    # Volume: x 0..39, y 0..35, z 0..45 (spacing 1, origin 0).
    if camera == "oblique":
        _camera(gen, model, (-40.0, 70.0, 95.0), (19.5, 17.5, 22.5), angle=35.0, scale=34.0)
    elif camera == "inside":
        # Inside the volume, looking across the piece boundaries with a wide angle: the pieces are
        # met in different orders in different parts of the image.
        _camera(gen, model, (24.0, 22.0, 35.0), (10.0, 8.0, 10.0), angle=110.0, scale=30.0)
    return gen


def analytic_ring(model, views=3):
    """A camera set: a Ring of `views` about the oblique camera, widened by Overscan 0.1 (a
    vtkMultiBlockDataSet of one proxy image per view; distributed like a single view, view by
    view)."""
    gen = analytic(model)
    gen.CameraSet = "Ring"
    gen.NumberOfViews = views
    gen.Overscan = 0.1
    return gen


def mni_pvti(model, spacing="Uniform"):
    from paraview.simple import XMLPartitionedImageDataReader

    ProxyImages = NS["ProxyImages"]

    path = os.path.join(ref_dir(), PVTI_NAME)
    src = XMLPartitionedImageDataReader(FileName=[path])
    otf, ctf = _maps(0.0, 100.0, 70.0)
    gen = ProxyImages(Input=src, ImageSize=[64, 72], IsoValues=[40.0, 75.0], NumberOfIntervals=12,
                      IntervalSpacing=spacing, ScalarOpacityFunction=otf, ColorTransferFunction=ctf,
                      ScalarOpacityUnitDistance=6.0)
    _camera(gen, model, (-160.0, 260.0, 150.0), (98.0, 116.0, 94.0), up=(0, 0, 1), angle=40.0,
            scale=150.0)
    return gen


def mni_rank0(model):
    """A serial source: under pvbatch the TrivialProducer holds the volume on rank 0 only."""
    ProxyImages = NS["ProxyImages"]
    src = pt.producer_for(pt.read_mni152(), "mni_rank0")
    gen = ProxyImages(Input=src, ImageSize=[48, 40], IsoValues=[60.0], NumberOfIntervals=6)
    _camera(gen, model, (300.0, 116.0, 94.0), (98.0, 116.0, 94.0), up=(0, 0, 1), angle=45.0,
            scale=120.0)
    return gen


def mni_nifti_rank0(model):
    """A serial reader: a programmable source that reads the MNI152 .nii with
    vtkNIFTIImageReader on the first process only (the others output an empty image, and no
    whole extent is announced), as a reader written for one process behaves under MPI. The
    generator redistributes the volume (Documentation/scale-out.md)."""
    from paraview.simple import ProgrammableSource

    ProxyImages = NS["ProxyImages"]
    src = ProgrammableSource(registrationName="mni_nifti_rank0", OutputDataSetType="vtkImageData")
    src.Script = rank0_nifti_script(pt.mni152_path())
    otf, ctf = _maps(0.0, 100.0, 70.0)
    gen = ProxyImages(Input=src, ImageSize=[56, 48], IsoValues=[40.0, 75.0], NumberOfIntervals=10,
                      ScalarOpacityFunction=otf, ColorTransferFunction=ctf,
                      ScalarOpacityUnitDistance=6.0)
    _camera(gen, model, (-160.0, 260.0, 150.0), (98.0, 116.0, 94.0), up=(0, 0, 1), angle=40.0,
            scale=150.0)
    return gen


NAN_DIMS = (20, 18, 48)


def nan_slab_volume():
    """A volume whose field rises along z, with NaN slabs 3 planes thick centred on every piece
    boundary of the 2- and 3-piece block splits (vtkExtentTranslator, as the generator splits a
    volume held by one rank), and isovalues that cross inside the slabs: the serial ray pairs
    the finite samples on both sides of each slab, which lie in different pieces."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkCommonExecutionModel import vtkExtentTranslator
    from vtkmodules.util.numpy_support import numpy_to_vtk

    nx, ny, nz = NAN_DIMS
    whole = [0, nx - 1, 0, ny - 1, 0, nz - 1]
    cuts = set()
    t = vtkExtentTranslator()
    for n in (2, 3):
        for piece in range(1, n):
            e = [0] * 6
            t.PieceToExtentThreadSafe(piece, n, 0, whole, e, vtkExtentTranslator.BLOCK_MODE, 0)
            cuts.add(e[4])
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    v = (k + 1.5 * np.sin(0.4 * i) * np.cos(0.3 * j) + 0.02 * k * k).astype(np.float32)
    for c in cuts:
        v[abs(k - c) <= 1] = np.nan
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    arr = numpy_to_vtk(v.ravel(), deep=1)
    arr.SetName("field")
    image.GetPointData().SetScalars(arr)
    iso = [c + 0.3 + 0.02 * c * c for c in sorted(cuts)]
    z = min(cuts) + 1.8  # near a slab's far edge: multi-step refinement
    iso.append(z + 0.02 * z * z)
    return image, iso


def nan_slab(model, spacing="Uniform"):
    ProxyImages = NS["ProxyImages"]
    image, iso = nan_slab_volume()
    src = pt.producer_for(image, "nan_slab")
    gen = ProxyImages(Input=src, ImageSize=[40, 36], IsoValues=iso, NumberOfIntervals=4,
                      IntervalSpacing=spacing, ScalarOpacityUnitDistance=20.0)
    _camera(gen, model, (40.0, -14.0, 95.0), (9.5, 8.5, 23.5), angle=40.0, scale=20.0)
    return gen


def wavelet(model, camera="oblique"):
    from paraview.simple import Wavelet

    ProxyImages = NS["ProxyImages"]

    src = Wavelet(WholeExtent=[-24, 24, -20, 20, -22, 22])
    gen = ProxyImages(Input=src, ImageSize=[64, 56], IsoValues=[150.0, 220.0],
                      NumberOfIntervals=10, ScalarOpacityUnitDistance=8.0)
    if camera == "oblique":
        _camera(gen, model, (70.0, -50.0, 90.0), (0.0, 0.0, 0.0), up=(0, 1, 0), angle=40.0,
                scale=40.0)
    elif camera == "empty":
        # Looks only at part of the x > 0 half, from above: the piece(s) at x < 0 see nothing.
        _camera(gen, model, (12.0, 3.0, 120.0), (12.0, 3.0, 21.0), angle=6.0, scale=4.0)
    return gen


def with_segments(gen, mode, maximum):
    """Depth segments on a case's generator (issue 11 item 1): the pieces send their run lists
    and rank 0 joins and reduces them per pixel (Core/DepthSegments.h)."""
    gen.DepthSegments = mode
    gen.MaximumSegments = maximum
    return gen


def cases(include_rank0=True):
    # include_rank0: volumes held by rank 0 only: MNI152 in a TrivialProducer (the other ranks'
    # producer outputs a bare vtkDataObject), MNI152 read by vtkNIFTIImageReader on rank 0 only
    # (a serial reader), and the NaN-slab volume: the generator redistributes them, one block
    # per rank with ghost layers (Documentation/scale-out.md).
    out = []
    for m in MODELS:
        out.append(("analytic_" + m, lambda m=m: analytic(m)))
        out.append(("mnipvti_" + m, lambda m=m: mni_pvti(m)))
    out.append(("analytic_inside", lambda: analytic("Perspective", "inside")))
    out.append(("analytic_ring3", lambda: analytic_ring("Perspective")))
    # Equal Attenuation: edges from the reduced histogram weighted by the maps (issue 12).
    out.append(("analytic_equalatt", lambda: analytic("Perspective", spacing="Equal Attenuation")))
    out.append(("mnipvti_equalatt", lambda: mni_pvti("Orthographic", spacing="Equal Attenuation")))
    out.append(("wavelet_oblique", lambda: wavelet("Perspective")))
    out.append(("wavelet_distortion", lambda: wavelet("Volume Distortion")))
    out.append(("wavelet_empty", lambda: wavelet("Orthographic", "empty")))
    # Depth segments: runs straddling piece boundaries join, the reduction to S is the serial one.
    out.append(("segments_analytic_runs4",
                lambda: with_segments(analytic("Perspective"), "Interval Runs", 4)))
    out.append(("segments_inside_equal8",
                lambda: with_segments(analytic("Perspective", "inside"), "Equal Opacity", 8)))
    out.append(("segments_mnipvti_runs16",
                lambda: with_segments(mni_pvti("Orthographic"), "Interval Runs", 16)))
    if include_rank0:
        for m in MODELS:
            out.append(("mnirank0_" + m, lambda m=m: mni_rank0(m)))
            out.append(("mninifti0_" + m, lambda m=m: mni_nifti_rank0(m)))
            out.append(("nanslab_" + m, lambda m=m: nan_slab(m)))
        out.append(("nanslab_equalatt", lambda: nan_slab("Perspective", "Equal Attenuation")))
        out.append(("nanslab_segments_equal4",
                    lambda: with_segments(nan_slab("Perspective"), "Equal Opacity", 4)))
    # PROXYIMAGES_SCALEOUT_CASES (a regular expression): only the cases it matches, for a focused
    # run by hand (the abort check of TestMPIScaleOut needs analytic_Perspective).
    only = os.environ.get("PROXYIMAGES_SCALEOUT_CASES")
    if only:
        import re
        out = [c for c in out if re.search(only, c[0])]
    return out


def restore_builtins():
    """A programmable source's script runs in this interpreter's __main__ with "from numpy import
    *" and "from ...numpy_interface.algorithms import *" (ParaView 5.11), which shadows max, min,
    sum, abs, all, any... there; algorithms' max/min are collective under MPI and hang a test
    script that runs on rank 0 only. Removes such shadows again."""
    import builtins
    import __main__

    ns = vars(__main__)
    for k in list(ns):
        v = ns[k]
        if hasattr(builtins, k) and v is not getattr(builtins, k) and \
                str(getattr(v, "__module__", "") or "").startswith(("numpy", "vtkmodules", "paraview.vtk")):
            del ns[k]


def arrays_of(gen, distributed):
    """{name: array} of the point arrays of the generator's full image (rank 0's under MPI), and
    the field data record. A camera set (a vtkMultiBlockDataSet) gives every view's arrays and
    field data as "View<i>:<name>", the set's numeric field data under its own names, view 0's
    image as `data`, and view 0's piece records (distributed) also under their plain names."""
    from paraview import servermanager

    gen.UpdatePipeline()
    data = servermanager.Fetch(gen, 0) if distributed else servermanager.Fetch(gen)
    restore_builtins()
    if not data.IsA("vtkMultiBlockDataSet"):
        return _image_arrays(data)
    out, field = {}, {}
    for v in range(data.GetNumberOfBlocks()):
        _, arrays, fields = _image_arrays(data.GetBlock(v))
        out.update({"View%d:%s" % (v, k): a for k, a in arrays.items()})
        field.update({"View%d:%s" % (v, k): a for k, a in fields.items()})
        if v == 0:
            field.update({k: a for k, a in fields.items() if k.startswith(("Piece", "Composed", "Boundary"))})
    from vtkmodules.util.numpy_support import vtk_to_numpy

    fd = data.GetFieldData()
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(i)
        if a.IsA("vtkDataArray"):
            field[a.GetName()] = vtk_to_numpy(a).copy()
    return data.GetBlock(0), out, field


def _image_arrays(data):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    w, h, _ = data.GetDimensions()
    out = {}
    pd = data.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        out[a.GetName()] = vtk_to_numpy(a).reshape(h, w, a.GetNumberOfComponents()).copy()
    fd = data.GetFieldData()
    field = {}
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(i)
        if a.IsA("vtkDataArray"):
            field[a.GetName()] = vtk_to_numpy(a).copy()
    return data, out, field
