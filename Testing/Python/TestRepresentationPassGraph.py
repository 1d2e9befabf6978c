"""The Proxy Image pass graph simulates only what the scene calls for (issue 3, DESIGN section 4).

Asserts, through the representation's information-only counters:
- first look: a new display is relit by default (normals, lighting, composite);
- nothing on: only the composite runs and only its shader is compiled;
- AO off means no AO pass (and no AO shader compiled);
- unchanged camera: no view synthesis;
- a rotation reruns synthesis, lighting and the composite, once each; normals, AO and enhancement
  are computed in proxy space (they do not depend on the view) and do not rerun;
- changing the light (the light kit's key light, or the light kit off: a headlight) changes the
  image and reruns lighting + composite only (not AO, normals or synthesis);
- SpecularPower change: lighting + composite only (not AO, normals or synthesis);
- AORadius change: AO + composite only;
- EnhancementStrength change: composite only; EnhancementContrast: enhancement + composite;
- re-rendering with nothing changed: at most the composite;
- volume synthesis (Reference colouring): runs once with each synthesis run it reads, and on a
  VolumeSteps change (with the composite only); not on a re-render, not with VolumeSynthesis off,
  not with the Layers colouring.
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


# First look: a new display is relit with the view's light kit (Relighting on by default), so
# its first frame runs normals, lighting and the composite, and nothing else.
delta = frame()
T.check(ran(delta) == ["NormalsPassRuns", "LightingPassRuns", "CompositePassRuns"],
        "first frame with the defaults: normals, lighting, composite (%s)" % ran(delta))
T.check(int(d.GetPropertyValue("Relighting")) == 1, "Relighting is on by default")
# The composite, lighting and synthesis shaders are specialised per feature set (compile-time
# constants, llvmpipe runs both sides of a uniform branch): normals + lighting + the composite
# variant of the lit set, and no AO shader.
T.check(delta["ShadersCompiled"] == 3, "first frame: the normals, lighting and lit composite "
        "shaders were compiled, no AO shader (%d)" % delta["ShadersCompiled"])

d.Relighting = 0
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
# Those programs are cached from the first frame: none is compiled again.
T.check(delta["ShadersCompiled"] == 0, "relighting on again: the cached programs are reused (%d)"
        % delta["ShadersCompiled"])
T.check(delta["SynthesisPassRuns"] == 0, "unchanged camera: no view synthesis")

# AO on: the AO pass runs, normals are reused (their inputs did not change).
d.AmbientOcclusion = 1
delta = frame()
T.check(ran(delta) == ["AmbientOcclusionPassRuns", "CompositePassRuns"],
        "AO on: AO and composite only, normals reused (%s)" % ran(delta))
T.check(delta["ShadersCompiled"] == 2, "AO on: the AO shader and a composite variant compiled")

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

# Rotation: synthesis, lighting and composite run once; normals, AO and enhancement live in proxy
# space (computed once per proxy set and setting) and are looked up through the proxy pixel that
# synthesis carries, so they do not rerun. No new shader beyond the synthesis one.
R.set_camera(view, R.rotate_about(pos, centre, up, 20.0), centre, up)
delta = frame()
T.check(ran(delta) == ["SynthesisPassRuns", "LightingPassRuns", "CompositePassRuns"],
        "rotation: synthesis, lighting and composite run (%s)" % ran(delta))
T.check(all(delta[n] == 1 for n in ran(delta)), "rotation: each pass runs once")
# New: the synthesis shader, and the synthesized-view variants of lighting and composite.
T.check(delta["ShadersCompiled"] == 3, "rotation: only the synthesis shader (and the view "
        "variants of lighting and composite) is new (%d)" % delta["ShadersCompiled"])
delta = frame()
T.check(ran(delta) == ["CompositePassRuns"], "rotated view unchanged: composite only (%s)" % ran(delta))

# The light: ParaView's light kit key light moved, then the headlight instead of the kit. The
# image changes, lighting + composite rerun, AO, normals and synthesis do not.
import numpy as np  # noqa: E402


def grab():
    """The view's colour (renders: with nothing changed, the composite only)."""
    return T.capture_view(view)


before_light = grab()
frame()
view.KeyLightElevation = -30.0
view.KeyLightAzimuth = 40.0
delta = frame()
T.check(ran(delta) == ["LightingPassRuns", "CompositePassRuns"],
        "key light moved: lighting and composite only (%s)" % ran(delta))
after_light = grab()
diff = np.abs(after_light - before_light).mean()
T.check(diff > 0.5, "key light moved: the image changes (mean |diff| %.2f)" % diff)
view.UseLight = 0  # the light kit off: a headlight (ParaView 5.11 has no LightSwitch)
delta = frame()
T.check(ran(delta) == ["LightingPassRuns", "CompositePassRuns"],
        "headlight instead of the light kit: lighting and composite only (%s)" % ran(delta))
head = grab()
diff = np.abs(head - after_light).mean()
T.check(diff > 0.5, "headlight: the image changes (mean |diff| %.2f)" % diff)
delta = frame()
T.check(ran(delta) == ["CompositePassRuns"], "lights unchanged: composite only (%s)" % ran(delta))

# Turning AO off: the AO pass stops running.
d.AmbientOcclusion = 0
delta = frame()
T.check(delta["AmbientOcclusionPassRuns"] == 0 and ran(delta) == ["CompositePassRuns"],
        "AO off again: no AO pass (%s)" % ran(delta))

# Volume synthesis (Reference colouring, rotated view): its pass runs with the synthesis it reads
# and only then; not with the Layers colouring, not with VolumeSynthesis off, not on a re-render.
def volume_runs():
    d.UpdatePropertyInformation()
    return int(d.GetPropertyValue("VolumeSynthesisPassRuns"))


d.ProxyColoring = "Reference"
v0 = volume_runs()
delta = frame()
T.check(volume_runs() - v0 == 1 and delta["SynthesisPassRuns"] == 1,
        "Reference colouring: synthesis (now carrying the Reference) and volume synthesis once (%s)"
        % ran(delta))
v0 = volume_runs()
delta = frame()
T.check(volume_runs() == v0 and ran(delta) == ["CompositePassRuns"],
        "Reference, nothing changed: no volume synthesis (%s)" % ran(delta))
R.set_camera(view, R.rotate_about(pos, centre, up, 25.0), centre, up)
v0 = volume_runs()
delta = frame()
T.check(volume_runs() - v0 == 1 and delta["SynthesisPassRuns"] == 1,
        "Reference, rotation: synthesis and volume synthesis once each (%s)" % ran(delta))
d.VolumeSteps = 64  # the thickness: volume synthesis and composite only
v0 = volume_runs()
delta = frame()
T.check(volume_runs() - v0 == 1 and ran(delta) == ["CompositePassRuns", "VolumeSynthesisPassRuns"],
        "VolumeSteps change: volume synthesis and composite only (%s)" % ran(delta))
d.VolumeSynthesis = 0
v0 = volume_runs()
delta = frame()
T.check(volume_runs() == v0, "VolumeSynthesis off: no volume synthesis pass")
d.VolumeSynthesis = 1
d.ProxyColoring = "Layers"
R.set_camera(view, R.rotate_about(pos, centre, up, 30.0), centre, up)
v0 = volume_runs()
delta = frame()
T.check(volume_runs() == v0, "Layers colouring: no volume synthesis pass (%s)" % ran(delta))
