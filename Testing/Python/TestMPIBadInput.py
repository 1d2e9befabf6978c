"""Bad input on one rank only (mpiexec -np 2 pvbatch). A ProgrammableSource makes each rank's
piece of a 24 x 20 x 18 volume (a sub-extent source); on rank 1 only the piece is bad:
- its array "field" is a vtkStringArray (rank 0's is float);
- its origin is NaN (NaN bounds);
- its array has 3 components.
Each case must give an error on rank 0 (where the script runs, captured with a
vtkStringOutputWindow) that names rank 1, an empty output on rank 0, and no rank may hang: the
good run after each bad one matches the first good run (every rank left the failed run at the
same point). SIGALRM ends the whole run if anything hangs.
"""
import os
import signal
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import proxyimages_testing as pt  # noqa: E402
import scaleout_cases as sc  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow  # noqa: E402
from vtkmodules.vtkParallelCore import vtkMultiProcessController  # noqa: E402

signal.alarm(300)  # a hang in a collective ends the run (default action), mpiexec stops the rest
start = time.time()
pt.load_plugin(globals())
nranks = vtkMultiProcessController.GetGlobalController().GetNumberOfProcesses()
assert nranks == 2, "run under mpiexec -np 2 (got %d ranks)" % nranks

INFO_SCRIPT = """
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
info = self.GetOutputInformation(0)
info.Set(SDDP.WHOLE_EXTENT(), 0, 23, 0, 19, 0, 17)
info.Set(vtkAlgorithm.CAN_PRODUCE_SUB_EXTENT(), 1)
"""

# No "from numpy import *" here: ParaView's numpy_interface min/max would be collective.
DATA_SCRIPT = """
import numpy as np
from vtkmodules.vtkCommonCore import vtkStringArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from vtkmodules.util.numpy_support import numpy_to_vtk
MODE = %r
c = vtkMultiProcessController.GetGlobalController()
rank = c.GetLocalProcessId() if c is not None else 0
out = self.GetOutput()
e = self.GetOutputInformation(0).Get(SDDP.UPDATE_EXTENT())
out.SetExtent(e)
out.SetSpacing(1.0, 1.0, 1.0)
k, j, i = np.meshgrid(np.arange(e[4], e[5] + 1), np.arange(e[2], e[3] + 1),
                      np.arange(e[0], e[1] + 1), indexing="ij")
v = np.sqrt((i - 11.5) ** 2 + (j - 9.5) ** 2 + (k - 8.5) ** 2).astype(np.float32).ravel()
bad = rank == 1 and MODE != "good"
if bad and MODE == "string":
    s = vtkStringArray()
    s.SetName("field")
    s.SetNumberOfValues(v.size)
    for n in range(v.size):
        s.SetValue(n, "%%.1f" %% v[n])
    out.GetPointData().AddArray(s)
elif bad and MODE == "components":
    a = numpy_to_vtk(np.repeat(v, 3).reshape(-1, 3), deep=1)
    a.SetName("field")
    out.GetPointData().SetScalars(a)
else:
    a = numpy_to_vtk(v, deep=1)
    a.SetName("field")
    out.GetPointData().SetScalars(a)
if bad and MODE == "nan":
    out.SetOrigin(float("nan"), 0.0, 0.0)
"""


def build(mode):
    src = ProgrammableSource(registrationName="pieces_" + mode, OutputDataSetType="vtkImageData")
    src.ScriptRequestInformation = INFO_SCRIPT
    src.Script = DATA_SCRIPT % mode
    gen = ProxyImages(Input=src, ImageSize=[32, 28], IsoValues=[6.0], NumberOfIntervals=4,
                      ScalarOpacityUnitDistance=4.0)
    gen.CameraPosition = [40.0, -30.0, 60.0]
    gen.CameraFocalPoint = [11.5, 9.5, 8.5]
    gen.CameraViewUp = [0.0, 1.0, 0.0]
    return src, gen


def run(mode):
    """(rank 0's proxy image, captured messages on rank 0, seconds)."""
    messages = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(messages)
    t0 = time.time()
    try:
        src, gen = build(mode)
        gen.UpdatePipeline()
        data = servermanager.Fetch(gen, 0)
    finally:
        vtkOutputWindow.SetInstance(previous)
    sc.restore_builtins()
    out = data.NewInstance()
    out.DeepCopy(data)
    Delete(gen)
    Delete(src)
    return out, messages.GetOutput(), time.time() - t0


def opacity(data):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(data.GetPointData().GetArray("Opacity")).copy()


failures = []
good, text, secs = run("good")
print("good: %d points, %.1f s; messages: %s" % (good.GetNumberOfPoints(), secs, text.strip() or "none"))
if good.GetNumberOfPoints() != 32 * 28 or "Error" in text:
    failures.append("the good distributed run failed: %s" % text)
else:
    field = good.GetFieldData().GetArray("PiecePixels")
    if field is None or field.GetNumberOfTuples() != 2 or field.GetValue(1) <= 0:
        failures.append("the good run was not distributed over both ranks")
reference = opacity(good) if good.GetNumberOfPoints() else None

CASES = (("string", ["rank 1", "'field'", "vtkStringArray"]),
         ("nan", ["rank 1", "nan"]),
         ("components", ["rank 1", "3 components"]))
for mode, words in CASES:
    print("case %s" % mode, flush=True)
    data, text, secs = run(mode)
    print("%s: %d points on rank 0, %.1f s; rank 0's messages:\n%s" % (mode, data.GetNumberOfPoints(), secs, text.strip()))
    if data.GetNumberOfPoints() != 0:
        failures.append("%s: rank 0 has an output (%d points)" % (mode, data.GetNumberOfPoints()))
    if "ERROR" not in text.upper():
        failures.append("%s: no error on rank 0" % mode)
    for w in words:
        if w.lower() not in text.lower():
            failures.append("%s: rank 0's error does not say '%s'" % (mode, w))
    # Every rank stopped at the same point: the next good run works and equals the first.
    after, text2, _ = run("good")
    if after.GetNumberOfPoints() != 32 * 28 or reference is None or \
            not np.array_equal(opacity(after), reference):
        failures.append("%s: the good run after it differs or failed: %s" % (mode, text2))

elapsed = time.time() - start
print("total %.1f s" % elapsed)
if elapsed > 120:
    failures.append("took %.0f s (expected well under the ctest timeout)" % elapsed)
if failures:
    print("\n".join(["FAILED:"] + failures))
    sys.exit(1)
print("OK")
