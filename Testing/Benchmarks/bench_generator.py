"""Benchmark of the Proxy Images generator against ParaView's own volume rendering.

Run with pvpython under Xvfb (scripts/benchmark.sh does this):

    xvfb-run -a -s "-screen 0 1280x1024x24" pvpython --force-offscreen-rendering \
        Testing/Benchmarks/bench_generator.py --plugin build/lib/ProxyImages/ProxyImages.so \
        --data build/data/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii --out build/benchmarks

For the MNI152 T1 template at 256, 512 and 1024 pixels (square) and a perspective view that frames
the head, it times the generation of every proxy together (one isovalue, 16 intervals, reference)
and of each proxy alone (depth only, attenuation only, reference only): the median wall time of a
few runs of UpdatePipeline, each forced to re-execute. In the same run, with the same volume,
camera, maps and image size, it times one frame of ParaView's volume rendering
(SetRepresentationType('Volume'), shading off): the median of several StillRender calls after a
warm-up, each after a tiny camera nudge so that a frame is really drawn (counted with the
renderer's EndEvent, and the image checked for content). It prints a markdown table and writes it,
as CSV and markdown, to the output directory, with the machine, date and git commit.

Environment: PROXYIMAGES_PLUGIN, PROXYIMAGES_DATA (the .nii file), PROXYIMAGES_BENCH_OUT,
PROXYIMAGES_BENCH_SIZES (e.g. "256,512"), PROXYIMAGES_BENCH_RUNS, stand in for the options.
"""

import argparse
import csv
import datetime
import glob
import os
import platform
import statistics
import subprocess
import sys
import time

from paraview.simple import (
    ColorBy,
    CreateView,
    Delete,
    GetColorTransferFunction,
    GetOpacityTransferFunction,
    LoadPlugin,
    OpenDataFile,
    Render,
    Show,
)
import paraview.simple as pvs

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))

# Semi-transparent map that shows the inner structure of the (skull-stripped) T1 template, values
# 0..255: background and CSF transparent, grey matter (about 130..170) faint, white matter (about
# 200..255) denser, so the white-matter core shows through the cortex. Opacity per unit distance (1 mm).
OPACITY_POINTS = [0.0, 0.0, 0.5, 0.0,
                  90.0, 0.0, 0.5, 0.0,
                  130.0, 0.004, 0.5, 0.0,
                  170.0, 0.008, 0.5, 0.0,
                  200.0, 0.04, 0.5, 0.0,
                  255.0, 0.12, 0.5, 0.0]
COLOR_POINTS = [0.0, 0.0, 0.0, 0.0,
                90.0, 0.55, 0.15, 0.10,
                150.0, 0.95, 0.55, 0.30,
                200.0, 0.85, 0.85, 0.75,
                255.0, 0.70, 0.85, 1.00]
ISOVALUE = 100.0  # the brain's outer surface (the template is skull-stripped)
UNIT_DISTANCE = 1.0
NUMBER_OF_INTERVALS = 16

CONFIGS = [
    ("all", dict(GenerateDepth=1, GenerateAttenuation=1, GenerateReference=1)),
    ("depth only", dict(GenerateDepth=1, GenerateAttenuation=0, GenerateReference=0)),
    ("attenuation only", dict(GenerateDepth=0, GenerateAttenuation=1, GenerateReference=0)),
    ("reference only", dict(GenerateDepth=0, GenerateAttenuation=0, GenerateReference=1)),
]


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN",
                                                      os.path.join(SOURCE, "build", "lib", "ProxyImages", "ProxyImages.so")))
    p.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA", ""),
                   help="the MNI152 .nii file or the directory holding it")
    p.add_argument("--out", default=os.environ.get("PROXYIMAGES_BENCH_OUT", ""))
    p.add_argument("--sizes", default=os.environ.get("PROXYIMAGES_BENCH_SIZES", "256,512,1024"))
    p.add_argument("--runs", type=int, default=int(os.environ.get("PROXYIMAGES_BENCH_RUNS", "5")),
                   help="generation runs per cell below 1024 pixels (fewer above)")
    p.add_argument("--frames", type=int, default=9, help="timed volume-rendered frames per size")
    args = p.parse_args()
    if not args.data:
        args.data = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(args.plugin))), "..", "data")
    if os.path.isdir(args.data):
        args.data = os.path.join(args.data, "mni_icbm152_t1_tal_nlin_sym_09a_converted.nii")
    args.data = os.path.abspath(args.data)
    if not args.out:
        build = os.path.abspath(os.path.join(os.path.dirname(args.plugin), "..", ".."))
        args.out = os.path.join(build, "benchmarks")
    args.sizes = [int(s) for s in args.sizes.split(",") if s.strip()]
    return args


def machine_info():
    info = {"nproc": os.cpu_count(), "cpu": platform.processor() or "unknown"}
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    info["cpu"] = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    info["date"] = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")
    try:
        commit = subprocess.run(["git", "-C", SOURCE, "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", SOURCE, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        info["commit"] = commit + ("+dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        info["commit"] = "unknown"
    try:
        from vtkmodules.vtkCommonCore import vtkSMPTools
        default = vtkSMPTools.GetBackend()
        # The generator's traversal switches VTK's Sequential default to STDThread unless
        # VTK_SMP_BACKEND_IN_USE is set (vtkProxyImageGenerator.cxx, TraversalBackend).
        used = default
        if default == "Sequential" and not os.environ.get("VTK_SMP_BACKEND_IN_USE"):
            if vtkSMPTools.SetBackend("STDThread"):
                used = "STDThread"
        threads = vtkSMPTools.GetEstimatedNumberOfThreads()
        vtkSMPTools.SetBackend(default)
        info["smp"] = "%s, %d threads (VTK default %s)" % (used, threads, default)
    except Exception:  # pragma: no cover
        info["smp"] = "unknown"
    info["smp_env"] = os.environ.get("VTK_SMP_BACKEND_IN_USE", "(unset)")
    return info


def load_nifti_plugin():
    candidates = glob.glob("/usr/lib/*/paraview-5.11/plugins/AnalyzeNIfTIReaderWriter/AnalyzeNIfTIReaderWriter.so")
    try:
        out = subprocess.run(["dpkg", "-L", "paraview"], capture_output=True, text=True).stdout
        candidates += [l for l in out.splitlines() if l.endswith("AnalyzeNIfTIReaderWriter.so")]
    except OSError:
        pass
    for c in candidates:
        if os.path.exists(c):
            LoadPlugin(c, remote=False, ns=globals())
            return c
    raise SystemExit("AnalyzeNIfTIReaderWriter.so not found (dpkg -L paraview)")


def set_maps(name):
    lut = GetColorTransferFunction(name)
    lut.RGBPoints = COLOR_POINTS
    lut.ColorSpace = "RGB"
    pwf = GetOpacityTransferFunction(name)
    pwf.Points = OPACITY_POINTS
    return lut, pwf


def head_bounds(reader, threshold=35.0):
    """World bounds of the voxels above `threshold` (the head inside the 197 x 233 x 189 grid)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    img = reader.GetClientSideObject().GetOutputDataObject(0)
    nx, ny, nz = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(nz, ny, nx)
    idx = np.argwhere(a > threshold)
    lo, hi = idx.min(axis=0)[::-1], idx.max(axis=0)[::-1]
    o, sp = img.GetOrigin(), img.GetSpacing()
    b = []
    for ax in range(3):
        b += sorted([o[ax] + sp[ax] * lo[ax], o[ax] + sp[ax] * hi[ax]])
    return b


def frame_camera(bounds):
    """A perspective three-quarter view from the front-left, slightly above, that frames the head."""
    import math
    c = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])]
    radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
    angle = 30.0
    dist = radius / math.sin(math.radians(angle / 2)) * 0.8
    # MNI: +x right, +y anterior, +z superior. Look from anterior-left-above.
    d = [-0.55, 0.75, 0.35]
    n = math.sqrt(sum(v * v for v in d))
    pos = [c[a] + dist * d[a] / n for a in range(3)]
    return dict(CameraPosition=pos, CameraFocalPoint=c, CameraViewUp=[0.0, 0.0, 1.0],
                CameraViewAngle=angle)


def time_generation(gen, runs):
    obj = gen.GetClientSideObject()
    times = []
    gen.UpdatePipeline()  # warm-up (also checks it runs)
    for _ in range(runs):
        stamp = obj.GetOutputDataObject(0).GetMTime()
        obj.Modified()  # the VTK filter must re-execute ...
        gen.MarkModified(gen)  # ... and the proxy must not skip the update
        t = time.perf_counter()
        gen.UpdatePipeline()
        times.append(time.perf_counter() - t)
        if obj.GetOutputDataObject(0).GetMTime() == stamp:
            raise RuntimeError("the generator did not re-execute; timing would be meaningless")
    return statistics.median(times), times


def time_volume_rendering(reader, cam, size, frames, lut, pwf, array, keep=None):
    """Median frame time of ParaView's volume rendering (see the module docstring). If `keep` is a
    dict, keep["image"] gets the checked capture: (size, size, 3) uint8, row 0 at the bottom."""
    from vtkmodules.vtkCommonCore import vtkCommand
    view = CreateView("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    view.Background = [0.0, 0.0, 0.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    disp = Show(reader, view)
    ColorBy(disp, ("POINTS", array))
    disp.SetRepresentationType("Volume")
    disp.LookupTable = lut
    disp.ScalarOpacityFunction = pwf
    disp.ScalarOpacityUnitDistance = UNIT_DISTANCE
    disp.Shade = 0
    view.CameraPosition = cam["CameraPosition"]
    view.CameraFocalPoint = cam["CameraFocalPoint"]
    view.CameraViewUp = cam["CameraViewUp"]
    view.CameraViewAngle = cam["CameraViewAngle"]
    view.CameraParallelProjection = 0
    Render(view)
    renderer = view.GetRenderer()
    window = view.GetRenderWindow()
    count = [0]
    tag = renderer.AddObserver(vtkCommand.EndEvent, lambda *a: count.__setitem__(0, count[0] + 1))
    camera = view.GetActiveCamera()
    for _ in range(2):  # warm-up: shader compilation, texture upload
        camera.Azimuth(1e-4)
        Render(view)
        camera.Azimuth(-1e-4)
        Render(view)
    window.WaitForCompletion()
    # A frame must show the head: count lit pixels of a capture.
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(window)
    w2i.ReadFrontBufferOff()
    w2i.Update()
    from vtkmodules.util.numpy_support import vtk_to_numpy
    img = vtk_to_numpy(w2i.GetOutput().GetPointData().GetScalars())
    lit = float((img[:, :3].max(axis=1) > 8).mean())
    if keep is not None:
        keep["image"] = img[:, :3].reshape(size, size, 3).copy()
    times = []
    before = count[0]
    for i in range(frames):
        camera.Azimuth(1e-4 if i % 2 == 0 else -1e-4)
        t = time.perf_counter()
        Render(view)
        window.WaitForCompletion()
        times.append(time.perf_counter() - t)
    drawn = count[0] - before
    renderer.RemoveObserver(tag)
    Delete(disp)
    Delete(view)
    return statistics.median(times), times, drawn, lit


def main():
    args = parse_args()
    info = machine_info()
    if not os.path.exists(args.data):
        raise SystemExit("MNI152 not found at %s (run scripts/fetch-data.sh)" % args.data)
    load_nifti_plugin()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    pvs._DisableFirstRenderCameraReset()
    reader = OpenDataFile(args.data)
    reader.UpdatePipeline()
    array = reader.PointData.keys()[0]
    bounds = head_bounds(reader)
    lut, pwf = set_maps(array)
    cam = frame_camera(bounds)
    print("# Proxy Images generator benchmark")
    print("machine: %d cores, %s; SMP %s, VTK_SMP_BACKEND_IN_USE=%s" % (info["nproc"], info["cpu"], info["smp"], info["smp_env"]))
    print("date: %s; commit: %s" % (info["date"], info["commit"]))
    print("volume: %s %s, isovalue %g, %d intervals, unit distance %g" % (
        os.path.basename(args.data), reader.GetDataInformation().GetExtent(), ISOVALUE,
        NUMBER_OF_INTERVALS, UNIT_DISTANCE))
    sys.stdout.flush()

    gen = globals()["ProxyImages"](Input=reader)
    gen.Scalars = ["POINTS", array]
    gen.CameraModel = "Perspective"
    for k, v in cam.items():
        setattr(gen, k, v)
    gen.IsoValues = [ISOVALUE]
    gen.NumberOfIntervals = NUMBER_OF_INTERVALS
    gen.ScalarOpacityFunction = pwf
    gen.ColorTransferFunction = lut
    gen.ScalarOpacityUnitDistance = UNIT_DISTANCE

    rows = []
    for size in args.sizes:
        runs = args.runs if size < 1024 else max(1, (args.runs + 1) // 2 - 1)
        vr, vr_times, drawn, lit = time_volume_rendering(reader, cam, size, args.frames, lut, pwf, array)
        if drawn < args.frames or lit < 0.05:
            print("WARNING: %d of %d frames drawn, %.1f%% lit pixels at %d" % (drawn, args.frames, 100 * lit, size))
        gen.ImageSize = [size, size]
        for name, flags in CONFIGS:
            for k, v in flags.items():
                setattr(gen, k, v)
            med, times = time_generation(gen, runs)
            row = dict(size=size, proxies=name, runs=runs, generation_s=med,
                       generation_min_s=min(times), vr_frame_s=vr, vr_frames=drawn,
                       ratio=med / vr, lit=lit)
            rows.append(row)
            print("  %4d  %-17s gen %8.3f s (min %.3f, %d runs)   VR frame %.4f s   ratio %6.2f" % (
                size, name, med, min(times), runs, vr, med / vr))
            sys.stdout.flush()

    header = "| size | proxies | generation (s) | ParaView VR frame (s) | generation / VR frame |\n" \
             "|---:|---|---:|---:|---:|\n"
    body = "".join("| %d x %d | %s | %.3f | %.4f | %.2f |\n" % (
        r["size"], r["size"], r["proxies"], r["generation_s"], r["vr_frame_s"], r["ratio"]) for r in rows)
    target = [r for r in rows if r["size"] == 512 and r["proxies"] == "all"]
    verdict = ""
    if target:
        r = target[0]
        verdict = "\nTarget (all proxies at 512 x 512 <= 3 x one VR frame): %s, ratio %.2f.\n" % (
            "met" if r["ratio"] <= 3.0 else "missed", r["ratio"])
    meta = ("Machine: %d cores, %s; generator SMP backend %s, VTK_SMP_BACKEND_IN_USE=%s. Date: %s. Commit: %s.\n"
            "MNI152 2009a T1 (197 x 233 x 189, uint8), perspective view framing the head, one isovalue "
            "(%g), %d uniform intervals, default sample distance (0.5 voxel). Generation: median wall "
            "time of UpdatePipeline; VR: median of %d StillRender frames (shading off, llvmpipe).\n" % (
                info["nproc"], info["cpu"], info["smp"], info["smp_env"], info["date"], info["commit"],
                ISOVALUE, NUMBER_OF_INTERVALS, args.frames))
    md = "## Proxy Images generator vs ParaView volume rendering\n\n" + meta + "\n" + header + body + verdict
    print()
    print(md)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "bench_generator.md"), "w") as f:
        f.write(md)
    with open(os.path.join(args.out, "bench_generator.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["size", "proxies", "runs", "generation_s", "generation_min_s", "vr_frame_s",
                    "vr_frames_drawn", "ratio", "nproc", "cpu", "smp", "date", "commit"])
        for r in rows:
            w.writerow([r["size"], r["proxies"], r["runs"], "%.5f" % r["generation_s"],
                        "%.5f" % r["generation_min_s"], "%.5f" % r["vr_frame_s"], r["vr_frames"],
                        "%.3f" % r["ratio"], info["nproc"], info["cpu"], info["smp"], info["date"],
                        info["commit"]])
    print("wrote %s/bench_generator.{md,csv}" % args.out)


if __name__ == "__main__":
    main()
