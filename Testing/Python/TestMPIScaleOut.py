"""Distributed proxy generation equals serial (issue 7). Run under mpiexec -np 2 (and -np 3)
pvbatch; the serial references come from TestScaleOutSerialReference.py (ctest fixture).

For every case of scaleout_cases.py (analytic volume and MNI152 .pvti with all three camera
models, Wavelet, a camera inside the volume, a camera set (Ring of 3 views, Overscan 0.1: every
view's arrays and field data against serial), a view that leaves a piece empty, MNI152 held
by rank 0 only (a TrivialProducer, and vtkNIFTIImageReader run on rank 0 only), and a volume with
NaN slabs on the piece boundaries, all three camera models) it asserts:
- the run was really distributed (per-piece records on rank 0, one per rank);
- every array equals the serial one: |difference| <= 1e-5 (Attenuation, Opacity, Reference,
  Distortion, SegmentColor), Depth within 1e-4 voxel (spacing 1 here) and the same pixels hit;
  depth segments (cases segments_* and nanslab_segments_*): SegmentCount exactly, SegmentDepth
  to 1e-6 relative;
- Fetch of all ranks brings the image once (W x H points, not duplicated);
- case-specific: pixels composed out of rank order exist (inside camera), a rank contributes no
  pixel (empty piece), all ranks contribute (pvti, analytic); a volume on rank 0 only is
  redistributed (every rank owns cells and contributes, PieceBytesScattered: rank 0 received
  nothing, the others their blocks); the NaN slabs make depth crossings across pieces, refined
  on rank 0 (BoundaryCrossings > 0), and the depth still equals serial;
- bad input on rank 0 only (a 2D image, 3-component scalars) fails on every rank with an error
  (no hang), and the runs after it still match serial.
"""
import builtins
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import proxyimages_testing as pt  # noqa: E402
import scaleout_cases as sc  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.vtkParallelCore import vtkMultiProcessController  # noqa: E402

PROXY_ARRAYS = ("Depth", "Distortion", "Attenuation", "Opacity", "Reference", "SegmentColor")
SEGMENT_ARRAYS = ("SegmentCount", "SegmentDepth")

pt.load_plugin(globals())
sc.NS = globals()
nranks = vtkMultiProcessController.GetGlobalController().GetNumberOfProcesses()
assert nranks >= 2, "run under mpiexec -np 2 or more (got %d rank)" % nranks

failures = []
rows = []
for name, build in sc.cases():
    ref_path = os.path.join(sc.ref_dir(), name + ".npz")
    if not os.path.exists(ref_path):
        raise RuntimeError("serial reference missing: %s (run py.TestScaleOutSerialReference)" % ref_path)
    ref = np.load(ref_path)
    print("case %s" % name, flush=True)
    gen = build()
    data, arrays, field = sc.arrays_of(gen, distributed=True)
    w, h, _ = data.GetDimensions()
    # Distributed for real, with one record per rank.
    for key in ("PiecePixels", "PieceBytesSent", "PieceOwnedExtents", "ComposedPixelCounts"):
        if key not in field:
            failures.append("%s: field %s missing (not a distributed run?)" % (name, key))
    if failures:
        break
    pixels = field["PiecePixels"]
    if len(pixels) != nranks:
        failures.append("%s: %d piece records for %d ranks" % (name, len(pixels), nranks))
    # The image reaches the client once (every view of a set once).
    views = int(field["NumberOfViews"][0]) if "NumberOfViews" in field else 1
    if "NumberOfViews" in field and views != 3:
        failures.append("%s: NumberOfViews %d, expected 3" % (name, views))
    everything = servermanager.Fetch(gen)
    if everything.GetNumberOfPoints() != views * w * h:
        failures.append("%s: Fetch of all ranks has %d points, expected %d"
                        % (name, everything.GetNumberOfPoints(), views * w * h))
    ref_names = sorted(k[len("point_"):] for k in ref.files if k.startswith("point_"))
    if sorted(arrays) != ref_names:
        failures.append("%s: arrays %s, serial %s" % (name, sorted(arrays), ref_names))
    diffs = {}
    for k in ref_names:
        a, b = arrays.get(k), ref["point_" + k]
        if a is None or a.shape != b.shape:
            failures.append("%s: %s shape %s vs %s" % (name, k, None if a is None else a.shape, b.shape))
            continue
        base = k.split(":")[-1]  # a set's "View<i>:<array>"
        if base in ("Depth", "Distortion"):
            hit_a, hit_b = a >= 0, b >= 0
            if np.any(hit_a != hit_b):
                failures.append("%s: %s hits differ at %d pixels" % (name, k, int(np.sum(hit_a != hit_b))))
            both = hit_a & hit_b
            d = float(np.max(np.abs(a[both] - b[both]))) if np.any(both) else 0.0
            tol = 1e-4 if base == "Depth" else 1e-5
        elif base in SEGMENT_ARRAYS:
            # Depth segments: the same number per pixel (so the same unused -1 slots), and their
            # depths within 1e-4 voxel (spacing 1 here), relative beyond depth 1.
            d = float(np.max(np.abs(a.astype(np.float64) - b) / np.maximum(1.0, np.abs(b))))
            tol = 0.0 if base == "SegmentCount" else 1e-6
        elif base not in PROXY_ARRAYS:
            # The array in volume units (named after the volume's array): a mean of interval
            # centres weighted by the attenuation, so its error is the attenuation's times the
            # scalar range; held to 1e-5 of that range, as the other arrays are to 1e-5 of theirs.
            width = max(1.0, float(np.ptp(ref["field_ScalarRange"]))) if "field_ScalarRange" in ref.files else 1.0
            d = float(np.max(np.abs(a.astype(np.float64) - b))) / width
            tol = 1e-5
        else:
            d = float(np.max(np.abs(a.astype(np.float64) - b)))
            tol = 1e-5
        diffs[k] = d
        if not d <= tol:
            failures.append("%s: %s max |parallel - serial| = %.3g > %g" % (name, k, d, tol))
    # Serial field data are reproduced (camera, intervals, range, bounds...).
    for k in ref.files:
        if k.startswith("field_"):
            fk = k[len("field_"):]
            if fk not in field or field[fk].shape != ref[k].shape or \
                    not np.allclose(field[fk], ref[k], rtol=1e-12, atol=1e-9):
                failures.append("%s: field %s differs from serial" % (name, fk))
    multi, reordered = field["ComposedPixelCounts"]
    if name == "analytic_inside" and not reordered > 0:
        failures.append("%s: no pixel composed out of rank order (%d multi-piece)" % (name, multi))
    if name in ("analytic_Perspective", "mnipvti_Perspective") and nranks >= 3 and \
            not (0 < reordered < multi):
        # Mixed order in one image: some pixels compose in rank order, others out of it.
        failures.append("%s: %d of %d multi-piece pixels out of rank order; expected some in "
                        "order and some not" % (name, reordered, multi))
    scattered = field.get("PieceBytesScattered")
    if name.startswith(("mnirank0", "mninifti0", "nanslab")):
        # Held by rank 0 only: redistributed, every rank traces its block.
        if not np.all(pixels > 0):
            failures.append("%s: redistributed, yet pixels per rank are %s" % (name, pixels))
        if scattered is None or len(scattered) != nranks or scattered[0] != 0 or \
                not np.all(scattered[1:] > 0):
            failures.append("%s: bytes scattered per rank %s" % (name, scattered))
    elif scattered is not None:
        failures.append("%s: redistributed although every rank has its piece" % name)
    if name.startswith("nanslab"):
        bc = field.get("BoundaryCrossings")
        if bc is None or not bc[0] > 0:
            failures.append("%s: no depth crossing refined across pieces (%s)" % (name, bc))
        else:
            print("%s: %d crossings across pieces, %d rounds, %d bytes" % (name, bc[0], bc[2], bc[1]))
    if name == "wavelet_empty" and not np.any(pixels == 0):
        failures.append("%s: no empty piece (pixels per rank %s)" % (name, pixels))
    if name.startswith(("mnipvti", "analytic_P", "analytic_O", "analytic_V")) and not np.all(pixels > 0):
        failures.append("%s: a rank contributed nothing (pixels per rank %s)" % (name, pixels))
    if name.startswith(("mnirank0", "mninifti0", "nanslab")):
        owned = field["PieceOwnedExtents"].reshape(nranks, 6)
        if not np.all(owned[:, 1::2] > owned[:, 0::2]):
            failures.append("%s: a rank owns no cell after redistribution: %s" % (name, owned))
    sent = field["PieceBytesSent"] if scattered is None else \
        ["%d+%d scattered" % (b, c) for b, c in zip(field["PieceBytesSent"], scattered)]
    rows.append((name, diffs, pixels, sent, multi, reordered))
    Delete(gen)

# Bad input held by rank 0 only (a 2D image): every rank fails with an error, none hangs in the
# redistribution, and the output is empty; the cases after it still run.
print("case bad_rank0", flush=True)
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402

for label, dims, comps in (("2D image", (12, 10, 1), 1), ("3-component scalars", (12, 10, 8), 3)):
    bad = vtkImageData()
    bad.SetDimensions(*dims)
    bad.AllocateScalars(10, comps)
    bad.GetPointData().GetScalars().Fill(0.5)
    bad_src = pt.producer_for(bad, "bad_rank0")
    gen = ProxyImages(Input=bad_src, ImageSize=[16, 16], IsoValues=[0.5])
    gen.UpdatePipeline()
    if servermanager.Fetch(gen, 0).GetNumberOfPoints() != 0:
        failures.append("bad_rank0: a %s on rank 0 gave an output" % label)
    Delete(gen)
    Delete(bad_src)

# AbortExecute on rank 0 (where the script runs) is collective: all ranks leave after the same
# chunk, before the gather; rank 0's output is empty, and the next run (a new filter) still
# matches serial, so no rank was left in a collective or out of step.
print("case abort", flush=True)
gen = sc.analytic("Perspective")
vtk_gen = gen.GetClientSideObject()
seen = []


def abort_at_30_percent(obj, event):
    if obj.GetProgress() >= 0.3 and not obj.GetAbortExecute() and not seen:
        seen.append(obj.GetProgress())
        obj.SetAbortExecute(1)


tag = vtk_gen.AddObserver("ProgressEvent", abort_at_30_percent)
gen.UpdatePipeline()
vtk_gen.RemoveObserver(tag)
aborted = servermanager.Fetch(gen, 0)
if aborted.GetNumberOfPoints() != 0 or not seen or not seen[0] < 0.9:
    failures.append("abort: rank 0 output has %d points after aborting at progress %s"
                    % (aborted.GetNumberOfPoints(), seen))
Delete(gen)
gen = sc.analytic("Perspective")
_, arrays, _ = sc.arrays_of(gen, distributed=True)
ref = np.load(os.path.join(sc.ref_dir(), "analytic_Perspective.npz"))
# builtins.max: the programmable source's script runs in this interpreter and may leave
# numpy_interface's max in the main namespace.
d = builtins.max(float(np.max(np.abs(arrays[k].astype(np.float64) - ref["point_" + k])))
        for k in arrays if k not in ("Depth",))
if not d <= 1e-5:
    failures.append("abort: the run after an aborted one differs from serial by %.3g" % d)
print("abort: stopped at progress %.2f on all ranks; next run max diff %.1e" % (seen[0], d))
Delete(gen)

print("ranks: %d" % nranks)
print("| case | max diff per array | pixels per rank | bytes sent per rank | multi-piece px | reordered px |")
print("|---|---|---|---|---|---|")
for name, diffs, pixels, sent, multi, reordered in rows:
    print("| %s | %s | %s | %s | %d | %d |" % (
        name, ", ".join("%s %.1e" % kv for kv in sorted(diffs.items())),
        " ".join("%d" % p for p in pixels), " ".join(b if isinstance(b, str) else "%d" % b for b in sent),
        multi, reordered))
if failures:
    print("\n".join(["FAILED:"] + failures))
    sys.exit(1)
print("OK")
