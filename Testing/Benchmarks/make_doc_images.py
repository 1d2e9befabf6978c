"""Makes the pictures of the user guide (Documentation/user-guide-generator.md): one of each proxy
kind of the MNI152 T1 template, 256 x 256 PNGs in Documentation/images/.

    xvfb-run -a -s "-screen 0 1280x1024x24" pvpython --force-offscreen-rendering \
        Testing/Benchmarks/make_doc_images.py --plugin build/lib/ProxyImages/ProxyImages.so \
        --data build/data/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii [--out Documentation/images]

Same volume, maps, isovalue and perspective camera as bench_generator.py. Writes
  generator-depth.png        Depth of isovalue 100 (the brain surface): near white, far dark grey
                             (1st to 99th percentile of the hits),
                             misses black
  generator-distortion.png   Distortion (pixels) of the same isovalue, volume distortion camera
                             with DistortionStrength 0.5; misses black
  generator-attenuation.png  2 x 2 panel: four of the 16 Attenuation intervals, each scaled to its
                             own maximum
  generator-opacity.png      Opacity, 0 black to 1 white
  generator-reference.png    Reference (premultiplied RGBA) composited over black
  generator-reference-distortion.png  Reference of the volume distortion camera, for comparison
Needs numpy and matplotlib in pvpython (Debian's python3-matplotlib); no other dependency.
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)

import bench_generator as bench  # noqa: E402  (maps, camera, NIfTI plugin lookup)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "Python"))
import proxyimages_views as views  # noqa: E402  (OpenImageIO image files)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import LoadPlugin, OpenDataFile  # noqa: E402
import paraview.simple as pvs  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

SIZE = 256


def array(data, name):
    a = data.GetPointData().GetArray(name)
    if a is None:
        raise RuntimeError("output has no %s array" % name)
    n = a.GetNumberOfComponents()
    v = vtk_to_numpy(a).reshape(SIZE, SIZE, n) if n > 1 else vtk_to_numpy(a).reshape(SIZE, SIZE)
    return v[::-1]  # row 0 of a proxy image is the bottom row; PNG rows go top down


def save(path, rgb):
    # rgb rows here go top down (see `arr`); views.write_png takes the proxy layout (row 0 at the
    # bottom), so flip back. Written through OpenImageIO.
    views.write_png(path, np.clip(rgb, 0.0, 1.0)[::-1, :, :3])
    print("wrote %s (%d bytes)" % (path, os.path.getsize(path)))


def depth_ramp(depth):
    """Near hits white, far hits dark grey, misses black."""
    hit = depth >= 0
    out = np.zeros(depth.shape + (3,))
    if hit.any():
        lo, hi = np.percentile(depth[hit], [1, 99])  # stretch over the bulk of the hits
        g = 1.0 - 0.8 * np.clip((depth - lo) / max(hi - lo, 1e-12), 0.0, 1.0)
        out[hit] = g[hit][:, None]
    return out


def colormap(values, valid, name="viridis"):
    out = np.zeros(values.shape + (3,))
    if valid.any():
        lo, hi = values[valid].min(), values[valid].max()
        x = (values - lo) / max(hi - lo, 1e-12)
        out[valid] = plt.get_cmap(name)(x[valid])[:, :3]
    return out, (float(values[valid].min()), float(values[valid].max())) if valid.any() else (0, 0)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--plugin", default=os.environ.get(
        "PROXYIMAGES_PLUGIN", os.path.join(SOURCE, "build", "lib", "ProxyImages", "ProxyImages.so")))
    p.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA", ""))
    p.add_argument("--out", default=os.path.join(SOURCE, "Documentation", "images"))
    args = p.parse_args()
    if not args.data:
        args.data = os.path.join(os.path.dirname(args.plugin), "..", "..", "data")
    if os.path.isdir(args.data):
        args.data = os.path.join(args.data, "mni_icbm152_t1_tal_nlin_sym_09a_converted.nii")
    os.makedirs(args.out, exist_ok=True)

    bench.load_nifti_plugin()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = OpenDataFile(os.path.abspath(args.data))
    reader.UpdatePipeline()
    name = reader.PointData.keys()[0]
    lut, pwf = bench.set_maps(name)
    cam = bench.frame_camera(bench.head_bounds(reader))

    gen = globals()["ProxyImages"](Input=reader)
    gen.Scalars = ["POINTS", name]
    for k, v in cam.items():
        setattr(gen, k, v)
    gen.ImageSize = [SIZE, SIZE]
    gen.IsoValues = [bench.ISOVALUE]
    gen.NumberOfIntervals = bench.NUMBER_OF_INTERVALS
    gen.ScalarOpacityFunction = pwf
    gen.ColorTransferFunction = lut
    gen.ScalarOpacityUnitDistance = bench.UNIT_DISTANCE

    gen.CameraModel = "Perspective"
    gen.UpdatePipeline()
    out = servermanager.Fetch(gen)
    depth = array(out, "Depth")
    save(os.path.join(args.out, "generator-depth.png"), depth_ramp(depth))
    print("  depth: %.1f%% hits, %.1f .. %.1f mm" % (100 * (depth >= 0).mean(), depth[depth >= 0].min(),
                                                   depth.max()))
    opacity = array(out, "Opacity")
    save(os.path.join(args.out, "generator-opacity.png"), np.repeat(opacity[..., None], 3, axis=2))
    ref = array(out, "Reference")
    save(os.path.join(args.out, "generator-reference.png"), ref[..., :3])  # premultiplied: over black
    att = array(out, "Attenuation")
    edges = vtk_to_numpy(out.GetFieldData().GetArray("IntervalEdges"))
    totals = att.reshape(-1, att.shape[2]).sum(axis=0)
    picks = sorted(np.argsort(totals)[-4:])  # the four intervals that hold most attenuation
    half = SIZE // 2
    panel = np.zeros((SIZE, SIZE, 3))
    for n, k in enumerate(picks):
        a = att[..., k]
        small = a[::2, ::2] / max(a.max(), 1e-12)
        r, c = divmod(n, 2)
        panel[r * half:(r + 1) * half, c * half:(c + 1) * half] = plt.get_cmap("magma")(small)[..., :3]
        print("  attenuation interval %d [%.0f, %.0f): max %.3f, image mean %.4f" % (
            k, edges[k], edges[k + 1], a.max(), a.mean()))
    save(os.path.join(args.out, "generator-attenuation.png"), panel)
    print("  opacity: mean %.3f, max %.3f; sum of attenuation - opacity: %.2e" % (
        opacity.mean(), opacity.max(), np.abs(att.sum(axis=2) - opacity).max()))

    gen.CameraModel = "Volume Distortion"
    gen.DistortionStrength = 0.5
    gen.UpdatePipeline()
    out = servermanager.Fetch(gen)
    dist = array(out, "Distortion")
    img, rng = colormap(dist, dist >= 0)
    save(os.path.join(args.out, "generator-distortion.png"), img)
    print("  distortion: %.1f .. %.1f pixels" % rng)
    save(os.path.join(args.out, "generator-reference-distortion.png"), array(out, "Reference")[..., :3])


if __name__ == "__main__":
    main()
