"""Distributed proxy generation: time and bytes sent per rank (issue 7). A table, not a test.
Run as: mpiexec --oversubscribe -np N pvbatch --force-offscreen-rendering bench_mpi.py
  --plugin <ProxyImages.so> [--size 256] [--runs 3] [--volume 128]
(scripts/benchmark-mpi.sh runs it for 1, 2 and 4 ranks). With 1 rank the serial path runs.
Source: the Wavelet (a parallel source, pieces per rank) of --volume^3 points."""
import argparse
import time

from paraview import servermanager
from paraview.simple import LoadPlugin, Wavelet
from vtkmodules.vtkParallelCore import vtkMultiProcessController

ap = argparse.ArgumentParser()
ap.add_argument("--plugin", required=True)
ap.add_argument("--size", type=int, default=256)
ap.add_argument("--runs", type=int, default=3)
ap.add_argument("--volume", type=int, default=128)
a = ap.parse_args()
LoadPlugin(a.plugin, remote=False, ns=globals())
ns = globals()
n = vtkMultiProcessController.GetGlobalController().GetNumberOfProcesses()
h = a.volume // 2
src = Wavelet(WholeExtent=[-h, h - 1, -h, h - 1, -h, h - 1])
gen = ns["ProxyImages"](Input=src, ImageSize=[a.size, a.size], IsoValues=[150.0, 220.0],
                        NumberOfIntervals=16, ScalarOpacityUnitDistance=8.0)
gen.CameraPosition = [2.2 * h, -1.6 * h, 2.8 * h]
gen.CameraFocalPoint = [0.0, 0.0, 0.0]
src.UpdatePipeline()
times = []
for r in range(a.runs):
    gen.SampleDistance = 0.5 + 1e-9 * r  # a change that forces regeneration
    t = time.perf_counter()
    gen.UpdatePipeline()
    times.append(time.perf_counter() - t)
data = servermanager.Fetch(gen, 0)
fd = data.GetFieldData()
sent = fd.GetArray("PieceBytesSent")
pix = fd.GetArray("PiecePixels")
per_rank = [sent.GetValue(i) for i in range(sent.GetNumberOfTuples())] if sent else [0.0]
pixels = [pix.GetValue(i) for i in range(pix.GetNumberOfTuples())] if pix else [a.size * a.size]
vol_bytes = 4 * a.volume ** 3
print("| ranks | image | volume MB | best time s | median time s | MB sent per rank | pixels sent per rank |")
print("|---|---|---|---|---|---|---|")
print("| %d | %d^2 | %.1f | %.3f | %.3f | %s | %s |" % (
    n, a.size, vol_bytes / 1e6, min(times), sorted(times)[len(times) // 2],
    " ".join("%.2f" % (b / 1e6) for b in per_rank), " ".join("%d" % p for p in pixels)))
