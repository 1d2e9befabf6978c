"""The Proxy Image pass graph simulates only what the scene calls for (issue 3, DESIGN section 4).

Asserts, through the representation's information-only counters:
- nothing on: only the composite runs and only its shader is compiled;
- AO off means no AO pass (and no AO shader compiled);
- unchanged camera: no view synthesis;
- a rotation reruns synthesis and every pass on, once;
- SpecularPower change: lighting + composite only (not AO, normals or synthesis);
- AORadius change: AO + composite only;
- EnhancementStrength change: composite only; EnhancementContrast: enhancement + composite;
- re-rendering with nothing changed: at most the composite.
"""
import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())

W, H = 160, 128
N = 48
vol = ProxyAnalyticVolume(Shape="Asymmetric Blobs", Dimensions=[N, N, N])
centre = [(N - 1) / 2.0] * 3
pos = [centre[0], centre[1], centre[2] + 140.0]
up = [0.0, 1.0, 0.0]
gen = ProxyImages(Input=vol, CameraModel="Perspective", IsoValues=[0.3, 0.6], ImageSize=[W, H])
R.generator_camera(gen, pos, centre, up)
gen.UpdatePipeline()

view = R.make_view(W, H)
d = R.show_proxy(gen, view)
R.set_camera(view, pos, centre, up)


def frame():
    """Renders one frame; returns the counter increments of that frame."""
    before = R.counters(d)
    Render(view)
    after = R.counters(d)
    delta = {k: after[k] - before[k] for k in after if k != "LastFramePasses"}
    delta["LastFramePasses"] = after["LastFramePasses"]
    return delta


def ran(delta):
    return [n for n in R.PASS_COUNTERS if delta[n] > 0]


Render(view)
d.SMProxy.InvokeCommand("ResetPassCounters")  # the command property resets the counters
c = R.counters(d)
T.check(c["PassesRun"] == 0 and c["ShadersCompiled"] == 0, "counters reset: %s" % c)

# Nothing on, camera unchanged: only the composite runs.
delta = frame()
T.check(ran(delta) == ["CompositePassRuns"], "nothing on: only the composite runs (%s)" % ran(delta))

# Relighting on, AO off: normals + lighting + composite; no AO pass and no AO shader.
d.SMProxy.InvokeCommand("ResetPassCounters")
d.Relighting = 1
d.Specular = 0.4
delta = frame()
T.check(ran(delta) == ["NormalsPassRuns", "LightingPassRuns", "CompositePassRuns"],
        "relighting on: normals, lighting, composite (%s)" % ran(delta))
T.check(delta["AmbientOcclusionPassRuns"] == 0, "AO off: no AO pass")
T.check(delta["ShadersCompiled"] == 2, "AO off: only the normals and lighting shaders were compiled "
        "(%d)" % delta["ShadersCompiled"])
T.check(delta["SynthesisPassRuns"] == 0, "unchanged camera: no view synthesis")

# AO on: the AO pass runs, normals are reused (their inputs did not change).
d.AmbientOcclusion = 1
delta = frame()
T.check(ran(delta) == ["AmbientOcclusionPassRuns", "CompositePassRuns"],
        "AO on: AO and composite only, normals reused (%s)" % ran(delta))
T.check(delta["ShadersCompiled"] == 1, "AO on: one more shader compiled")

d.Enhancement = 1
delta = frame()
T.check(ran(delta) == ["EnhancementPassRuns", "CompositePassRuns"],
        "enhancement on: enhancement and composite (%s)" % ran(delta))

# Nothing changed: at most the composite.
for i in range(3):
    delta = frame()
    T.check(ran(delta) == ["CompositePassRuns"] and delta["PassesRun"] <= 1,
            "re-render %d with nothing changed: composite only (%s)" % (i, ran(delta)))

# SpecularPower: lighting + composite, not AO, normals or synthesis.
d.SpecularPower = 20.0
delta = frame()
T.check(ran(delta) == ["LightingPassRuns", "CompositePassRuns"],
        "SpecularPower change: lighting and composite only (%s)" % ran(delta))

d.AORadius = 6.0
delta = frame()
T.check(ran(delta) == ["AmbientOcclusionPassRuns", "CompositePassRuns"],
        "AORadius change: AO and composite only (%s)" % ran(delta))

d.EnhancementStrength = 0.8
delta = frame()
T.check(ran(delta) == ["CompositePassRuns"], "EnhancementStrength change: composite only (%s)" % ran(delta))
d.EnhancementContrast = 2.0
delta = frame()
T.check(ran(delta) == ["EnhancementPassRuns", "CompositePassRuns"],
        "EnhancementContrast change: enhancement and composite (%s)" % ran(delta))

# Rotation: synthesis and every pass on run once; no new shader beyond the synthesis one.
R.set_camera(view, R.rotate_about(pos, centre, up, 20.0), centre, up)
delta = frame()
T.check(ran(delta) == R.PASS_COUNTERS, "rotation: every pass runs (%s)" % ran(delta))
T.check(all(delta[n] == 1 for n in R.PASS_COUNTERS), "rotation: each pass runs once")
T.check(delta["ShadersCompiled"] == 1, "rotation: only the synthesis shader is new")
delta = frame()
T.check(ran(delta) == ["CompositePassRuns"], "rotated view unchanged: composite only (%s)" % ran(delta))

# Turning AO off: the AO pass stops running.
d.AmbientOcclusion = 0
delta = frame()
T.check(delta["AmbientOcclusionPassRuns"] == 0 and ran(delta) == ["CompositePassRuns"],
        "AO off again: no AO pass (%s)" % ran(delta))
