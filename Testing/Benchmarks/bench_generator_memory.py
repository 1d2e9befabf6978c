"""Peak memory of proxy generation, and a bit-for-bit comparison of two builds' proxies.

Run with pvpython (no display needed):

    pvpython Testing/Benchmarks/bench_generator_memory.py --plugin build/lib/ProxyImages/ProxyImages.so \
        --data build/data/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii \
        [--baseline-libs DIR_WITH_AN_OLDER_BUILDS_lib/ProxyImages] [--out build/benchmarks]

Every measurement runs in a fresh pvpython process (the parent only starts them and prints the
tables). The child reads MNI152 (197x233x189 uint8), resamples it with vtkImageResample (trilinear)
by 3 per axis (589x697x565 uint8, 221 MiB), hands it to Proxy Images through a TrivialProducer,
resets the kernel's peak-RSS counter (`echo 5 > /proc/self/clear_refs`, so VmHWM restarts at the
current RSS), runs the generator once (512 x 512, one isovalue, 16 intervals, reference; the
maps of bench_generator.py) and reads VmHWM: the peak growth during generation is VmHWM minus the
RSS just before it. The target is a peak growth of at most 10% over the proxies' bytes, i.e. a
peak during generation of at most (volume + proxies) * 1.1 over the RSS before the volume was
made.

With --baseline-libs (a copy of another build's lib/ProxyImages; it is put first on
LD_LIBRARY_PATH, which the plugin's RUNPATH yields to) the same is measured for that build, and
both builds' proxies are compared bit for bit (MD5 of every point array) on the 3x volume and on
small cases: MNI152 at 1x as uint8, int16, float32 and float64, float32 with NaN and Inf voxels,
Equal Count intervals, and the volume distortion camera.
"""

import argparse
import hashlib
import json
import os
import resource
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))

MIB = 1024.0 * 1024.0

# (name, magnification, scalar type, extra generator settings, image size)
CASES = {
    "mni152-x3": (3, "uint8", {}, 512),
    "mni152-uint8": (1, "uint8", {}, 256),
    "mni152-int16": (1, "int16", {}, 256),
    "mni152-float32": (1, "float32", {}, 256),
    "mni152-float64": (1, "float64", {}, 256),
    "mni152-float32-nonfinite": (1, "float32-nonfinite", {}, 256),
    "mni152-equal-count": (1, "uint8", {"IntervalSpacing": "Equal Count"}, 256),
    "mni152-distortion": (1, "uint8", {"CameraModel": "Volume Distortion", "IsoValues": [60.0, 100.0]}, 256),
}


def status_kib(field):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    raise RuntimeError("no %s in /proc/self/status" % field)


def child(args):
    """One case in this (fresh) process; prints one JSON line."""
    import numpy as np
    from paraview.simple import LoadPlugin, TrivialProducer
    import paraview.simple as pvs
    from vtkmodules.vtkIOImage import vtkNIFTIImageReader
    from vtkmodules.vtkImagingCore import vtkImageResample, vtkImageCast
    from vtkmodules.util.numpy_support import vtk_to_numpy

    sys.path.insert(0, HERE)
    import bench_generator as BG

    magnification, scalar_type, extra, size = CASES[args.child]
    ns = globals()  # LoadPlugin fills it (an empty dict would be taken as no namespace)
    LoadPlugin(args.plugin, remote=False, ns=ns)
    rss_before_volume = status_kib("VmRSS")
    reader = vtkNIFTIImageReader()
    reader.SetFileName(args.data)
    reader.Update()
    image = reader.GetOutput()
    if magnification != 1:
        rs = vtkImageResample()
        rs.SetInputData(image)
        for axis in range(3):
            rs.SetAxisMagnificationFactor(axis, float(magnification))
        rs.Update()
        image = rs.GetOutput()
        del rs
    if scalar_type != "uint8":
        cast = vtkImageCast()
        cast.SetInputData(image)
        cast.SetOutputScalarType({"int16": 4, "float32": 10, "float32-nonfinite": 10, "float64": 11}[scalar_type])
        cast.Update()
        image = cast.GetOutput()
        del cast
        if scalar_type == "float32-nonfinite":
            v = vtk_to_numpy(image.GetPointData().GetScalars())
            v[::997] = np.nan
            v[500::1499] = np.inf
    del reader
    image.GetPointData().GetScalars().SetName("Scalars")
    scalars = image.GetPointData().GetScalars()
    volume_bytes = scalars.GetNumberOfValues() * scalars.GetDataTypeSize()
    producer = TrivialProducer(registrationName="volume")
    producer.GetClientSideObject().SetOutput(image)
    producer.UpdatePipeline()
    lut, pwf = BG.set_maps("Scalars")
    gen = ns["ProxyImages"](Input=producer)
    gen.Scalars = ["POINTS", "Scalars"]
    gen.CameraModel = "Perspective"
    for k, v in BG.frame_camera(image.GetBounds()).items():
        setattr(gen, k, v)
    gen.IsoValues = [BG.ISOVALUE]
    gen.NumberOfIntervals = BG.NUMBER_OF_INTERVALS
    gen.ScalarOpacityFunction = pwf
    gen.ColorTransferFunction = lut
    gen.ScalarOpacityUnitDistance = BG.UNIT_DISTANCE
    gen.ImageSize = [size, size]
    for k, v in extra.items():
        setattr(gen, k, v)
    # Peak RSS from here on: VmHWM restarts at the current RSS.
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")
    rss_before = status_kib("VmRSS")
    start, cpu = time.perf_counter(), resource.getrusage(resource.RUSAGE_SELF)
    gen.UpdatePipeline()
    seconds = time.perf_counter() - start
    cpu_end = resource.getrusage(resource.RUSAGE_SELF)
    cpu_seconds = (cpu_end.ru_utime - cpu.ru_utime) + (cpu_end.ru_stime - cpu.ru_stime)
    peak = status_kib("VmHWM")
    out = gen.GetClientSideObject().GetOutputDataObject(0)
    pd = out.GetPointData()
    hashes, proxy_bytes = {}, 0
    for i in range(pd.GetNumberOfArrays()):
        a = vtk_to_numpy(pd.GetArray(i))
        hashes[pd.GetArray(i).GetName()] = hashlib.md5(a.tobytes()).hexdigest()
        proxy_bytes += a.nbytes
    print("RESULT " + json.dumps(dict(
        case=args.child, dims="x".join(str(d) for d in image.GetDimensions()),
        volume_bytes=volume_bytes, proxy_bytes=proxy_bytes,
        rss_before_volume_kib=rss_before_volume, rss_before_kib=rss_before, peak_kib=peak,
        generation_s=seconds, generation_cpu_s=cpu_seconds,
        hashes=hashes)))
    sys.stdout.flush()


def run_child(args, case, libs):
    env = dict(os.environ)
    if libs:
        env["LD_LIBRARY_PATH"] = libs + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    # The baseline build's own plugin library when it has one (its wrappers match its filters).
    plugin = os.path.join(libs, "ProxyImages.so") if libs and os.path.exists(
        os.path.join(libs, "ProxyImages.so")) else args.plugin
    cmd = [args.pvpython or shutil.which("pvpython") or sys.executable, os.path.abspath(__file__), "--child", case,
           "--plugin", plugin, "--data", args.data]
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    for line in p.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:])
    raise RuntimeError("case %s failed (rc %d):\n%s\n%s" % (case, p.returncode, p.stdout[-3000:], p.stderr[-3000:]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN",
                                                       os.path.join(SOURCE, "build/lib/ProxyImages/ProxyImages.so")))
    ap.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA_FILE", os.path.join(
        SOURCE, "build/data/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii")))
    ap.add_argument("--baseline-libs", default=None)
    ap.add_argument("--pvpython", default=None, help="interpreter for the children (default: this one)")
    ap.add_argument("--cases", default=",".join(CASES), help="comma-separated subset of the cases")
    ap.add_argument("--out", default=None)
    ap.add_argument("--child", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        child(args)
        os._exit(0)
    builds = [("this build", None)]
    if args.baseline_libs:
        builds.insert(0, ("baseline", os.path.abspath(args.baseline_libs)))
    cases = [c for c in args.cases.split(",") if c]
    results = {}
    for label, libs in builds:
        for case in cases:
            results[(label, case)] = run_child(args, case, libs)
    lines = ["| build | volume | volume MiB | proxies MiB | RSS before generation MiB | peak growth "
             "during generation MiB | growth / proxies | peak over RSS before the volume / "
             "(volume + proxies) | generation s (wall) | generation s (CPU, all threads) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for label, _ in builds:
        r = results.get((label, "mni152-x3"))
        if not r:
            continue
        growth = (r["peak_kib"] - r["rss_before_kib"]) / 1024.0
        total = (r["peak_kib"] - r["rss_before_volume_kib"]) / 1024.0
        vol, prox = r["volume_bytes"] / MIB, r["proxy_bytes"] / MIB
        lines.append("| %s | %s uint8 | %.0f | %.0f | %.0f | %.0f | %.2f | %.2f | %.2f | %.2f |" % (
            label, r["dims"], vol, prox, r["rss_before_kib"] / 1024.0, growth, growth / prox,
            total / (vol + prox), r["generation_s"], r["generation_cpu_s"]))
    table = "\n".join(lines)
    print(table)
    identical = True
    if args.baseline_libs:
        print("\n| case | arrays | bit for bit |\n|---|---|---|")
        for case in cases:
            a, b = results[("baseline", case)]["hashes"], results[("this build", case)]["hashes"]
            same = a == b
            identical = identical and same
            print("| %s | %s | %s |" % (case, ", ".join(sorted(b)), "identical" if same else "DIFFERENT"))
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "generator_memory.json"), "w") as f:
            json.dump({"%s|%s" % k: v for k, v in results.items()}, f, indent=1)
        with open(os.path.join(args.out, "generator_memory.md"), "w") as f:
            f.write(table + "\n")
    sys.stdout.flush()
    os._exit(0 if identical else 1)


if __name__ == "__main__":
    main()
