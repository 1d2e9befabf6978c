"""Benchmark of the headless renderer (issue 13): the same passes, proxies, view and size drawn
by a ParaView render view (Proxy Image display) and by proxyimages-render on its own EGL
context, in one run on one machine; and the headless turntable's frames per second.

Run: scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/bench_headless.py \
       [sizes...]  (environment as for the tests: PROXYIMAGES_PLUGIN, PROXYIMAGES_DATA,
       PYTHONPATH=Testing/Python, PROXYIMAGES_RENDER=<build>/bin/proxyimages-render)
MNI152 proxies (two isovalues, Reference, the representation benchmark's maps) are written as a
bundle; every timed frame turns the camera by 1 degree (synthesis and every pass that is on rerun),
in ParaView with R.median_frame_ms (WaitForCompletion) and in the CLI with --bench (glFinish). The
orbit writes 36 PNGs. Each case alternates the two clients PROXYIMAGES_BENCH_REPEATS (3) times and
takes each side's median. Prints tables, not pass/fail.
"""
import os
import re
import subprocess
import sys
import time

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())
SIZES = [int(s) for s in sys.argv[1:]] or [512, 1024]
FRAMES = 10
REPEATS = int(os.environ.get("PROXYIMAGES_BENCH_REPEATS", "3"))  # PV and EGL alternate
EXE = os.environ["PROXYIMAGES_RENDER"]
OUT = os.path.join(T.output_dir(), "bench_headless")
os.makedirs(OUT, exist_ok=True)

image = T.read_mni152()
mni = T.producer_for(image, "MNI152")
centre, pos, up, size = R.mni152_face_camera(mni)
lut = GetColorTransferFunction("BenchHeadless")
lut.RGBPoints = [0.0, 0.9, 0.7, 0.5, 255.0, 1.0, 1.0, 1.0]
pwf = GetOpacityTransferFunction("BenchHeadless")
pwf.Points = [0.0, 0.0, 0.5, 0.0, 59.0, 0.0, 0.5, 0.0, 70.0, 0.3, 0.5, 0.0, 255.0, 0.6, 0.5, 0.0]
COLORS = [0.9, 0.75, 0.6, 1.0, 1.0, 1.0]
OPACITIES = [0.5, 1.0]
# (name, display properties, CLI options): the same settings on both sides.
CASES = [
    ("layers", {"Relighting": 0}, []),
    ("layers, every effect", {"Relighting": 1, "AmbientOcclusion": 1, "Enhancement": 1},
     ["--lighting", "--ao", "--enhance"]),
    ("reference + volume synthesis, every effect",
     {"ProxyColoring": "Reference", "Relighting": 1, "RelightReference": 1, "AmbientOcclusion": 1,
      "Enhancement": 1}, ["--coloring", "reference", "--lighting", "--ao", "--enhance"]),
]
OFF = {"Relighting": 0, "RelightReference": 0, "AmbientOcclusion": 0, "Enhancement": 0,
       "ProxyColoring": "Layers", "VolumeSynthesis": 1}


def bundle_of(n):
    gen = ProxyImages(Input=mni, CameraModel="Perspective", IsoValues=[60.0, 90.0], ImageSize=[n, n],
                      ColorTransferFunction=lut, ScalarOpacityFunction=pwf,
                      Scalars=["POINTS", mni.PointData.keys()[0]], ScalarOpacityUnitDistance=1.0)
    R.generator_camera(gen, pos, centre, up)
    gen.UpdatePipeline()
    path = os.path.join(OUT, "mni152_%d.pxi.exr" % n)
    SaveData(path, proxy=gen, Precision="Float", Compression="ZIP")
    return gen, path


def cli(args):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    return subprocess.run([EXE] + args, env=env, check=True, capture_output=True, text=True)


def cli_frame_ms(path, n, options):
    out = cli([path, "-o", os.path.join(OUT, "bench.png"), "--size", "%dx%d" % (n, n), "--bench",
               "--bench-frames", str(FRAMES), "--bench-step", "1", "--quiet",
               "--layer-colors", ",".join(map(str, COLORS)),
               "--layer-opacities", ",".join(map(str, OPACITIES))] + options).stdout
    return float(re.search(r"^frame\s+\d+\s+([0-9.]+)", out, re.M).group(1))


def paraview_frame_ms(gen, n, props):
    view = R.make_view(n, n)
    d = R.show_proxy(gen, view)
    d.LayerColors = COLORS
    d.LayerOpacities = OPACITIES
    for k, v in list(OFF.items()) + list(props.items()):
        setattr(d, k, v)
    R.set_camera(view, pos, centre, up)
    ms = R.median_frame_ms(view, FRAMES, lambda i: R.set_camera(
        view, R.rotate_about(pos, centre, up, i + 1), centre, up))
    Delete(d)
    Delete(view)
    return ms


def orbit_fps(path, n, frames=36):
    t0 = time.perf_counter()
    cli([path, "-o", os.path.join(OUT, "orbit_%d.png" % n), "--orbit", str(frames), "--quiet",
         "--lighting", "--ao", "--enhance"])
    return frames / (time.perf_counter() - t0)


print("The same frames in a ParaView view and in proxyimages-render (EGL), MNI152, camera turning 1 deg a frame")
print("%-6s %-44s %12s %12s %10s" % ("size", "passes", "ParaView ms", "EGL ms", "EGL/PV"))
for n in SIZES:
    gen, path = bundle_of(n)
    for name, props, options in CASES:
        # Alternated REPEATS times, each side's median of those medians: the machine's load moves
        # both alike.
        pvs, egls = [], []
        for _ in range(REPEATS):
            pvs.append(paraview_frame_ms(gen, n, props))
            egls.append(cli_frame_ms(path, n, options))
        pv, egl = sorted(pvs)[len(pvs) // 2], sorted(egls)[len(egls) // 2]
        print("%-6s %-44s %12.1f %12.1f %9.2fx" % ("%d^2" % n, name, pv, egl, egl / pv))
        sys.stdout.flush()
    Delete(gen)
print("\nHeadless turntable (36 frames, every effect, PNG written per frame, process start included)")
print("%-6s %10s" % ("size", "frames/s"))
for n in SIZES:
    print("%-6s %10.2f" % ("%d^2" % n, orbit_fps(os.path.join(OUT, "mni152_%d.pxi.exr" % n), n)))
sys.stdout.flush()
os._exit(0)
