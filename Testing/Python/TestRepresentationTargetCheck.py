"""The render-target check cannot read a stale value (issue 14, item 1).

A NaN is planted in the proxies' Reference. At the generating camera no float target reads it
(the composite shows the Reference directly), so the first check must report 0. Rotated by 30
degrees with Reference colouring, the volume synthesis carries the Reference into its VolumeColor
target, so a later check must report non-finite values. The check is a command
(CheckRenderTargets, InvokeCommand) and every check done bumps TargetChecks, so a test can tell a
fresh result from an old one.
"""
import os
import sys

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())
W, H = 128, 112
N = 48
centre = [(N - 1) / 2.0] * 3
pos = [centre[0], centre[1], centre[2] + 140.0]
up = [0.0, 1.0, 0.0]
view = R.make_view(W, H)

blobs = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[N, N, N])
gen = ProxyImages(Input=blobs, CameraModel="Perspective", IsoValues=[0.35], ImageSize=[W, H])
R.generator_camera(gen, pos, centre, up)
poisoned = ProgrammableFilter(Input=gen)
poisoned.Script = """
import numpy
from vtkmodules.util import numpy_support
out = self.GetOutputDataObject(0)
out.DeepCopy(self.GetInputDataObject(0, 0))
ref = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("Reference"))
ref[:, 3] = numpy.nan  # every pixel's alpha
"""
poisoned.CopyArrays = 0
d = R.show_proxy(poisoned, view)
d.ProxyColoring = "Reference"


def check_targets():
    """One checked frame (asserts it ran exactly one fresh check): (non-finite values, checks)."""
    bad = R.check_targets(d, view)
    return bad, int(d.GetPropertyValue("TargetChecks"))


R.set_camera(view, pos, centre, up)
bad, n0 = check_targets()
print("generating camera: %d non-finite target values (check %d)" % (bad, n0))
T.check(bad == 0, "at the generating camera no float target reads the Reference (%d)" % bad)

R.set_camera(view, R.rotate_about(pos, centre, up, 30.0), centre, up)
Render(view)  # an unchecked frame in between
bad, n1 = check_targets()
print("30 degrees: %d non-finite target values (check %d)" % (bad, n1))
T.check(bad > 0, "rotated, the planted NaN reaches a float target and is reported (%d)" % bad)

# Back at the generating camera: the count is fresh again, not the rotated one.
R.set_camera(view, pos, centre, up)
bad, n2 = check_targets()
T.check(bad == 0 and n2 == n1 + 1, "back at the generating camera: %d, check %d" % (bad, n2))
print("target check passed")
sys.stdout.flush()
os._exit(0)
