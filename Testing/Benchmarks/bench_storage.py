"""Storage of proxy image bundles on MNI152: bytes per proxy kind for each precision and
compression, against the volume's bytes, and the accuracy lost by Half and DWAA.

Run with pvpython (a benchmark: it prints tables, it is not pass/fail):

    xvfb-run -a pvpython Testing/Benchmarks/bench_storage.py \
        --plugin build/lib/ProxyImages/ProxyImages.so \
        --data build/data/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii --out build/benchmarks

The proxies are those of bench_generator.py (same maps, camera, 16 intervals) with two depth
layers, at 512 x 512. Bytes per part are the part's chunks (12-byte chunk headers included) read
from the file's chunk tables; "header" is the file's headers (field data, channel lists) and
chunk tables. Accuracy is measured with OpenImageIO's ImageBufAlgo.compare on the arrays read
back, against the Float bundle (which is exact): PSNR of the premultiplied RGBA reference on a
[0, 1] scale, and the largest errors of depth (in mm, the volume's units) and attenuation.
"""
import argparse
import os
import struct
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(SOURCE, "Python"))

import bench_generator as bg  # noqa: E402  (maps, camera and NIfTI plugin of the generator benchmark)
import proxyimages_views as views  # noqa: E402
from paraview.simple import LoadPlugin, OpenDataFile, SaveData  # noqa: E402
from paraview import servermanager  # noqa: E402

PRECISIONS = ["Float", "Half"]
COMPRESSIONS = ["None", "ZIP", "PIZ", "DWAA"]
KINDS = ["depth", "attenuation", "opacity", "reference"]
LINES_PER_CHUNK = {0: 1, 1: 1, 2: 1, 3: 16, 4: 32, 5: 16, 6: 32, 7: 16, 8: 32, 9: 256}


def exr_part_bytes(path):
    """{part name: bytes of its chunks} and the bytes of headers + chunk tables, parsed from the
    OpenEXR multi-part layout (magic, version, headers, chunk tables, chunks)."""
    data = open(path, "rb").read()
    pos = 8
    headers = []
    while True:  # one header per part, each a list of attributes ending with a null byte
        if data[pos] == 0:
            pos += 1
            break
        attrs = {}
        while data[pos] != 0:
            end = data.index(b"\0", pos)
            name = data[pos:end].decode()
            tend = data.index(b"\0", end + 1)
            size = struct.unpack("<i", data[tend + 1:tend + 5])[0]
            attrs[name] = data[tend + 5:tend + 5 + size]
            pos = tend + 5 + size
        pos += 1
        headers.append(attrs)
    parts = {}
    table = pos
    for h in headers:
        count = struct.unpack("<i", h["chunkCount"])[0]
        offsets = struct.unpack("<%dQ" % count, data[table:table + 8 * count])
        table += 8 * count
        total = 0
        for off in offsets:
            size = struct.unpack("<i", data[off + 8:off + 12])[0]
            total += 12 + size
        parts[h["name"][:].decode()] = total
    return parts, table


def arrays_of(path):
    reader = OpenDataFile(path)
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    from vtkmodules.util.numpy_support import vtk_to_numpy
    w, h, _ = data.GetDimensions()
    out = {}
    pd = data.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        out[a.GetName()] = vtk_to_numpy(a).reshape(h, w, -1).astype(np.float64)
    from paraview.simple import Delete
    Delete(reader)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--plugin", default=os.path.join(SOURCE, "build", "lib", "ProxyImages", "ProxyImages.so"))
    p.add_argument("--data", default=os.path.join(SOURCE, "build", "data"))
    p.add_argument("--out", default=os.path.join(SOURCE, "build", "benchmarks"))
    p.add_argument("--size", type=int, default=512)
    args = p.parse_args()
    if os.path.isdir(args.data):
        args.data = os.path.join(args.data, "mni_icbm152_t1_tal_nlin_sym_09a_converted.nii")
    os.makedirs(args.out, exist_ok=True)

    bg.load_nifti_plugin()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = OpenDataFile(args.data)
    reader.UpdatePipeline()
    array = reader.PointData.keys()[0]
    vol = reader.GetClientSideObject().GetOutputDataObject(0)
    scalars = vol.GetPointData().GetScalars()
    volume_bytes = scalars.GetNumberOfValues() * scalars.GetDataTypeSize()
    lut, pwf = bg.set_maps(array)
    gen = globals()["ProxyImages"](Input=reader)
    gen.Scalars = ["POINTS", array]
    gen.CameraModel = "Perspective"
    for k, v in bg.frame_camera(bg.head_bounds(reader)).items():
        setattr(gen, k, v)
    gen.ImageSize = [args.size, args.size]
    gen.IsoValues = [bg.ISOVALUE, 160.0]
    gen.NumberOfIntervals = bg.NUMBER_OF_INTERVALS
    gen.ScalarOpacityFunction = pwf
    gen.ColorTransferFunction = lut
    gen.ScalarOpacityUnitDistance = bg.UNIT_DISTANCE
    gen.UpdatePipeline()

    dims = vol.GetDimensions()
    print("# Proxy image bundle storage (MNI152)")
    print("volume: %s, %d x %d x %d %s = %d bytes (%.2f MiB); proxies %d x %d, 2 depth layers, %d intervals"
          % (os.path.basename(args.data), dims[0], dims[1], dims[2], scalars.GetDataTypeAsString(),
             volume_bytes, volume_bytes / 2.0 ** 20, args.size, args.size, bg.NUMBER_OF_INTERVALS))
    print()
    rows = []
    files = {}
    for prec in PRECISIONS:
        for comp in COMPRESSIONS:
            path = os.path.join(args.out, "mni152_%s_%s.pxi.exr" % (prec, comp))
            t0 = time.perf_counter()
            SaveData(path, proxy=gen, Precision=prec, Compression=comp)
            t_write = time.perf_counter() - t0
            t0 = time.perf_counter()
            arrs = arrays_of(path)
            t_read = time.perf_counter() - t0
            parts, header = exr_part_bytes(path)
            total = os.path.getsize(path)
            files[(prec, comp)] = arrs
            rows.append((prec, comp, parts, header, total, t_write, t_read))

    head = "| precision | compression | " + " | ".join(KINDS) + " | header + tables | file | file / volume | write s | read s |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for prec, comp, parts, header, total, tw, tr in rows:
        cells = ["%.1f KiB" % (parts.get(k, 0) / 1024.0) for k in KINDS]
        print("| %s | %s | %s | %.1f KiB | %.2f MiB | %.3f | %.2f | %.2f |" % (
            prec, comp, " | ".join(cells), header / 1024.0, total / 2.0 ** 20,
            total / float(volume_bytes), tw, tr))
    print()

    exact = files[("Float", "None")]
    print("Accuracy against the exact Float bundle (OpenImageIO ImageBufAlgo.compare):")
    print()
    print("| precision | compression | reference PSNR dB | reference max error | depth max error (mm) | attenuation max error | opacity max error |")
    print("|---|---|---|---|---|---|---|")
    for prec in PRECISIONS:
        for comp in COMPRESSIONS:
            a = files[(prec, comp)]
            ref = views.compare_images(exact["Reference"], a["Reference"])
            hit = exact["Depth"] >= 0
            depth_err = np.abs(exact["Depth"] - a["Depth"])[hit].max()
            att = views.compare_images(exact["Attenuation"], a["Attenuation"])
            op = views.compare_images(exact["Opacity"], a["Opacity"])
            psnr = "exact" if ref["max"] == 0 else "%.1f" % ref["psnr"]
            print("| %s | %s | %s | %.2e | %.2e | %.2e | %.2e |" % (
                prec, comp, psnr, ref["max"], depth_err, att["max"], op["max"]))
    print()
    print("Colour-model predictions from stored bundles: Testing/Benchmarks/bench_storage_prediction.py.")


if __name__ == "__main__":
    main()
