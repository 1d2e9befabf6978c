"""Segment synthesis and camera sets in the Proxy Image representation (issue 11 items 3-4).

Closed forms (segment_fixtures.py): a semi-transparent spherical shell and a slab cut by a box,
whose volume rendering at any camera is exact. Proxies with depth segments at stored cameras are
drawn at turned cameras and compared with that truth (PSNR over the 8-bit view):
- one view with segments, 15 deg away; two views 30 deg apart, merged halfway (15 deg); a ring
  of 12 at 15 and 7.5 deg; the pair and the ring again with 16 march steps (the steps integrate
  exactly, so few steps stay close to 256); each against a floor (the measured value minus a
  margin);
- at a stored camera of a set the view is the stored one (no merge), the same pixels as the
  single proxy image;
pass counters:
- a single proxy image without segments never runs the segment synthesis or confidence passes;
- a set re-merges only when the camera moves (a re-render runs neither), and a move that keeps
  the nearest views reruns it once; the confidence pass runs only while ShowConfidence is on;
hard cases (every float render target finite through CheckRenderTargets):
- views that all see nothing (an empty scene): nothing drawn;
- a view inside the volume (the camera in the shell's hollow);
- orthographic proxies and view;
- 90 and 180 deg from the only view;
- two identical views: the same image as one;
- a set mixing views with and without segments, and a set with a block that is not proxies:
  refused with a message naming it, nothing drawn;
Layers colouring of a set: the other view fills what the nearest one missed (PSNR against the
layers drawn at the turned camera), and the set-layers pass runs for sets only.
"""
import os

import numpy as np

import proxyimages_testing as T
import representation_testing as R
import segment_fixtures as F
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

R.setup(globals())
W, H = 80, 64
SCENE = F.default_scene()
FP = np.array([-2.0, 0.0, 0.0])
UP = np.array([0.0, 1.0, 0.0])
POS0 = FP + np.array([8.0, 10.0, 55.0])
ANGLE = 30.0
view = R.make_view(W, H)
producers = []


def cam_at(degrees, pos=POS0):
    return F.Camera(F.rotate_about(pos, FP, UP, degrees), FP, UP, ANGLE, W, H)


def producer(data, name):
    p = T.producer_for(data, name)
    producers.append(p)
    return p


def show(data, name):
    """A display of `data` (proxies or a camera set) as Proxy Image, Reference colouring."""
    for p in producers:
        Hide(p, view)
    d = R.show_proxy(producer(data, name), view)
    d.ProxyColoring = "Reference"
    d.Relighting = 0
    return d


def render_at(d, cam):
    R.set_camera(view, cam.pos, cam.fp, UP, angle=ANGLE)
    return T.capture_view(view)


def truth_at(cam):
    return T.quantize(F.truth(SCENE, cam)[..., :3])


def counters(d):
    d.UpdatePropertyInformation()
    names = ["SegmentSynthesisPassRuns", "ConfidencePassRuns", "CompositePassRuns",
             "LastNumberOfChosenViews", "LastNearestView", "NonFiniteTargetValues"]
    return {n: int(d.GetPropertyValue(n)) for n in names}


def finite_frame(d, label):
    nonfinite = R.check_targets(d, view)
    T.check(nonfinite == 0, "%s: every float render target is finite (%d non-finite)" % (label, nonfinite))


def ring(n, slots=8, offset=0.0):
    return F.camera_set([F.proxy_image(SCENE, cam_at(offset + 360.0 * k / n), slots) for k in range(n)])


results = {}

# --- one view with segments, turned 15 deg ---------------------------------------------------
single = show(F.proxy_image(SCENE, cam_at(0.0)), "single")
at0 = render_at(single, cam_at(0.0))
results["single, at its camera"] = T.psnr(at0, truth_at(cam_at(0.0)))
c0 = counters(single)
img = render_at(single, cam_at(15.0))
results["single, 15 deg"] = T.psnr(img, truth_at(cam_at(15.0)))
c1 = counters(single)
T.check(c1["SegmentSynthesisPassRuns"] == c0["SegmentSynthesisPassRuns"] + 1,
        "one view with segments, turned: the segment synthesis ran once (%s -> %s)" % (c0, c1))
finite_frame(single, "single, 15 deg")

# --- two views 30 deg apart, merged halfway --------------------------------------------------
pair = F.camera_set([F.proxy_image(SCENE, cam_at(0.0)), F.proxy_image(SCENE, cam_at(30.0))])
d2 = show(pair, "pair")
img2 = render_at(d2, cam_at(15.0))
results["two views 30 deg apart, halfway"] = T.psnr(img2, truth_at(cam_at(15.0)))
c = counters(d2)
T.check(c["LastNumberOfChosenViews"] == 2, "halfway between two views both are merged (%s)" % c)
finite_frame(d2, "pair, 15 deg")
T.save_png(os.path.join(T.output_dir(), "segment_pair_15.png"), img2)
T.save_png(os.path.join(T.output_dir(), "segment_truth_15.png"), truth_at(cam_at(15.0)))

# Pass counters: a re-render runs neither pass; a small move keeps the views and re-merges once;
# the confidence pass only while shown.
before = counters(d2)
Render(view)
after = counters(d2)
T.check(after["SegmentSynthesisPassRuns"] == before["SegmentSynthesisPassRuns"] and
        after["ConfidencePassRuns"] == before["ConfidencePassRuns"] and
        after["CompositePassRuns"] == before["CompositePassRuns"] + 1,
        "a re-render of a set does not re-merge (%s -> %s)" % (before, after))
render_at(d2, cam_at(14.0))
moved = counters(d2)
T.check(moved["SegmentSynthesisPassRuns"] == after["SegmentSynthesisPassRuns"] + 1 and
        moved["ConfidencePassRuns"] == after["ConfidencePassRuns"],
        "a camera move re-merges once, no confidence map while hidden (%s -> %s)" % (after, moved))
d2.ShowConfidence = 1
conf_img = render_at(d2, cam_at(14.0))
shown = counters(d2)
T.check(shown["ConfidencePassRuns"] == moved["ConfidencePassRuns"] + 1 and
        shown["SegmentSynthesisPassRuns"] == moved["SegmentSynthesisPassRuns"],
        "ShowConfidence computes the map once, without re-merging (%s -> %s)" % (moved, shown))
finite_frame(d2, "pair, confidence shown")
T.check(np.abs(conf_img - img2).max() > 20, "the confidence overlay changes the view")
d2.ShowConfidence = 0
render_at(d2, cam_at(14.0))
hidden = counters(d2)
T.check(hidden["ConfidencePassRuns"] == shown["ConfidencePassRuns"],
        "a hidden confidence map is not computed (%s -> %s)" % (shown, hidden))

# At a stored camera of the set: that view alone (no merge), the stored image.
at_view = render_at(d2, cam_at(30.0))
c = counters(d2)
T.check(c["LastNumberOfChosenViews"] == 1 and c["LastNearestView"] == 1,
        "at a stored camera only that view is drawn (%s)" % c)
results["two views, at the second"] = T.psnr(at_view, truth_at(cam_at(30.0)))

# --- rings ------------------------------------------------------------------------------------
d12 = show(ring(12), "ring12")
for a in (15.0, 7.5, 105.0):
    results["ring of 12, %.1f deg" % a] = T.psnr(render_at(d12, cam_at(a)), truth_at(cam_at(a)))
finite_frame(d12, "ring of 12")
d6 = show(ring(6), "ring6")
results["ring of 6, 30 deg"] = T.psnr(render_at(d6, cam_at(30.0)), truth_at(cam_at(30.0)))
# Few march steps: each step integrates what the source rays hold between its ends exactly, so
# 16 steps lose under 1 dB against 256 (the former point samples lost 9-10 dB here: 32.88 and
# 32.44 dB).
d2few = show(pair, "pair16")
d2few.SegmentSteps = 16
results["two views halfway, 16 steps"] = T.psnr(render_at(d2few, cam_at(15.0)), truth_at(cam_at(15.0)))
finite_frame(d2few, "pair, 16 steps")
# Half resolution (SegmentReduction 2): one march per 2 x 2 pixels, upsampled inside the same
# pass (one segment synthesis run a frame, as at full resolution).
d2half = show(pair, "pair_half")
d2half.SegmentReduction = 2
before = counters(d2half)
results["two views halfway, half resolution"] = T.psnr(render_at(d2half, cam_at(15.0)), truth_at(cam_at(15.0)))
after = counters(d2half)
T.check(after["SegmentSynthesisPassRuns"] == before["SegmentSynthesisPassRuns"] + 1,
        "half resolution: the segment synthesis ran once (%s -> %s)" % (before, after))
finite_frame(d2half, "pair, half resolution")
# The largest reduction on this small view (10 x 8 rays for 80 x 64 pixels, the size not a
# multiple of it): finite, and still the head where the full march has it.
d2half.SegmentReduction = 8
coarse = render_at(d2half, cam_at(15.0))
finite_frame(d2half, "pair, reduction 8")
d2half.SegmentReduction = 1
full = render_at(d2half, cam_at(15.0))
lit_full, lit_coarse = full.max(axis=2) > 8, coarse.max(axis=2) > 8
overlap = (lit_full & lit_coarse).sum() / max(1, lit_full.sum())
T.check(overlap > 0.9, "reduction 8 lights %.3f of the full march's pixels (> 0.9)" % overlap)  # measured 1.000
# While the camera moves (ParaView's interactive render, the window asking for 5 frames a
# second) the march takes InteractiveSegmentSteps / InteractiveSegmentReduction (16 / 4 by
# default); the still render after it the display's own (64 / 1): each re-merges once.
dmove = show(pair, "pair_moving")


def march_settings(d):
    d.UpdatePropertyInformation()
    return (int(d.GetPropertyValue("LastSegmentSteps")), int(d.GetPropertyValue("LastSegmentReduction")),
            int(d.GetPropertyValue("SegmentSynthesisPassRuns")))


still_img = render_at(dmove, cam_at(15.0))
still_settings = march_settings(dmove)
view.SMProxy.InteractiveRender()
moving_settings = march_settings(dmove)
Render(view)
after_settings = march_settings(dmove)
T.check(still_settings[:2] == (64, 1) and moving_settings[:2] == (16, 4) and after_settings[:2] == (64, 1),
        "interactive renders march with 16 steps at reduction 4, still ones with 64 at 1 (%s, %s, %s)"
        % (still_settings, moving_settings, after_settings))
T.check(moving_settings[2] == still_settings[2] + 1 and after_settings[2] == moving_settings[2] + 1,
        "each switch re-merges once (%s, %s, %s)" % (still_settings, moving_settings, after_settings))
finite_frame(dmove, "pair, after an interactive render")
d12few = show(ring(12), "ring12_16")
d12few.SegmentSteps = 16
results["ring of 12, 7.5 deg, 16 steps"] = T.psnr(render_at(d12few, cam_at(7.5)), truth_at(cam_at(7.5)))
finite_frame(d12few, "ring of 12, 16 steps")

# --- Layers colouring of a set: the other views fill what the nearest view missed --------------
def layers_image(data, name, cam, counters_out=None):
    d = show(data, name)
    d.ProxyColoring = "Layers"
    d.LayerOpacities = [1.0]
    img = render_at(d, cam)
    if counters_out is not None:
        d.UpdatePropertyInformation()
        counters_out.append(int(d.GetPropertyValue("SetLayersPassRuns")))
    return img


turned = cam_at(40.0)
runs = []
layers_truth = layers_image(F.proxy_image(SCENE, turned), "layers truth", turned)
layers_one = layers_image(F.proxy_image(SCENE, cam_at(0.0)), "layers one", turned, runs)
layers_set = layers_image(F.camera_set([F.proxy_image(SCENE, cam_at(0.0)),
                                        F.proxy_image(SCENE, cam_at(60.0))]), "layers set", turned, runs)
results["layers, one view, 40 deg"] = T.psnr(layers_one, layers_truth)
results["layers, two views 60 deg apart, 40 deg"] = T.psnr(layers_set, layers_truth)
T.check(runs == [0, 1], "the set-layers pass runs for a set only, once (%s)" % runs)
T.check(results["layers, two views 60 deg apart, 40 deg"] > results["layers, one view, 40 deg"] + 1.0,
        "the other view fills what the nearest one missed: %.2f dB against %.2f dB"
        % (results["layers, two views 60 deg apart, 40 deg"], results["layers, one view, 40 deg"]))

# --- hard cases -------------------------------------------------------------------------------
# Two identical views: the same image as one.
same2 = show(F.camera_set([F.proxy_image(SCENE, cam_at(0.0))] * 2), "identical")
twin = render_at(same2, cam_at(15.0))
T.check(np.abs(twin - img).max() <= 1.0,
        "two identical views draw what one does (max difference %.0f levels)" % np.abs(twin - img).max())
finite_frame(same2, "identical views")
# 90 and 180 deg from the only view: finite; what it saw is still placed (the shell is round).
single = show(F.proxy_image(SCENE, cam_at(0.0)), "single again")
for a in (90.0, 180.0):
    hard = render_at(single, cam_at(a))
    results["single, %d deg" % a] = T.psnr(hard, truth_at(cam_at(a)))
    finite_frame(single, "single, %d deg" % a)
# Views that all see nothing: an empty scene's proxies.
empty_scene = [F.Shell([100.0, 0.0, 0.0], 1.0, 2.0, 0.1, [1, 1, 1])]
empty_cam = F.Camera(POS0, FP, UP, ANGLE, W, H)
blank = F.proxy_image(empty_scene, empty_cam)
blank.GetFieldData().GetArray("VolumeBounds").SetValue(0, -10.0)  # bounds in view, no matter
de = show(F.camera_set([blank, F.proxy_image(empty_scene, F.Camera(F.rotate_about(POS0, FP, UP, 30.0), FP, UP, ANGLE, W, H))]), "empty")
nothing = render_at(de, cam_at(15.0))
T.check(nothing.max() == 0.0, "views that saw nothing draw nothing (max %.0f)" % nothing.max())
finite_frame(de, "views that saw nothing")
# A view inside the volume: the camera in the shell's hollow, looking out.
inside = F.Camera([0.0, 0.0, 1.0], [0.0, 0.0, -10.0], UP, 60.0, W, H)
din = show(F.proxy_image(SCENE, inside), "inside")
R.set_camera(view, [0.5, 0.0, 1.0], [0.5, 0.0, -10.0], UP, angle=60.0)
inner = T.capture_view(view)
inside_turned = F.Camera([0.5, 0.0, 1.0], [0.5, 0.0, -10.0], UP, 60.0, W, H)
results["inside the shell, moved 0.5"] = T.psnr(inner, T.quantize(F.truth(SCENE, inside_turned)[..., :3]))
finite_frame(din, "a view inside the volume")
# Orthographic proxies and view: the segment synthesis projects with the stored view's model.
def ortho_at(degrees):
    return F.Camera(F.rotate_about(POS0, FP, UP, degrees), FP, UP, ANGLE, W, H,
                    model="Orthographic", scale=12.0)


dor = show(F.proxy_image(SCENE, ortho_at(0.0)), "ortho")
oc = ortho_at(15.0)
R.set_camera(view, oc.pos, oc.fp, UP, parallel=True, scale=12.0)
ortho_img = T.capture_view(view)
results["orthographic, 15 deg"] = T.psnr(ortho_img, T.quantize(F.truth(SCENE, oc)[..., :3]))
finite_frame(dor, "orthographic, 15 deg")
R.set_camera(view, oc.pos, oc.fp, UP)  # back to perspective for the cases below

# A set mixing views with and without segments: refused, by name.
messages = vtkStringOutputWindow()
previous = vtkOutputWindow.GetInstance()
vtkOutputWindow.SetInstance(messages)
try:
    dm = show(F.camera_set([F.proxy_image(SCENE, cam_at(0.0)),
                            F.proxy_image(SCENE, cam_at(30.0), with_segments=False)]), "mixed")
    mixed = render_at(dm, cam_at(15.0))
finally:
    vtkOutputWindow.SetInstance(previous)
text = messages.GetOutput()
T.check("all have depth segments or all lack them" in text,
        "a set mixing views with and without segments is refused by name: %s" % text.strip()[:300])
T.check(mixed.max() == 0.0, "the refused set draws nothing")
# A set with a block that is not proxies (an image without camera field data): refused by name.
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
stray = vtkImageData()
stray.SetDimensions(W, H, 1)
messages = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(messages)
try:
    ds = show(F.camera_set([F.proxy_image(SCENE, cam_at(0.0)), stray]), "stray")
    strayed = render_at(ds, cam_at(15.0))
finally:
    vtkOutputWindow.SetInstance(previous)
text = messages.GetOutput()
T.check("view 1" in text and "not a proxy image data set" in text,
        "a set with a block that is not proxies is refused by name: %s" % text.strip()[:300])
T.check(strayed.max() == 0.0, "the refused set draws nothing")

for k, v in results.items():
    print("PSNR %-36s %6.2f dB" % (k, v))

# Floors: measured (llvmpipe under Xvfb, 80x64, the default SegmentSteps 64 with the exact step
# integration, 2026-12-17) minus about 2 dB; the measured values in the comments (the former
# point samples at 256 steps gave 40.00 / 42.15 / 42.15 / 42.23 / 43.11 / 41.03 / 41.93 / 33.43 /
# 27.50 / 39.82 for the turned rows).
FLOORS = {
    "single, at its camera": 60.0,            # inf: the stored Reference, no synthesis
    "single, 15 deg": 38.0,                   # 40.05
    "two views 30 deg apart, halfway": 39.8,  # 41.82
    "two views, at the second": 60.0,         # inf: that view alone
    "ring of 12, 15.0 deg": 39.8,             # 41.82
    "ring of 12, 7.5 deg": 39.8,              # 41.86
    "ring of 12, 105.0 deg": 40.8,            # 42.85
    "ring of 6, 30 deg": 38.5,                # 40.58
    "two views halfway, 16 steps": 39.0,      # 41.28 (point samples: 32.88)
    "ring of 12, 7.5 deg, 16 steps": 39.0,    # 41.55 (point samples: 32.44)
    "two views halfway, half resolution": 32.0,  # 34.31 (80x64: the blurred outline is much of it)
    "single, 90 deg": 39.5,                   # 41.59
    "single, 180 deg": 31.0,                  # 33.32
    "inside the shell, moved 0.5": 25.0,      # 27.53
    "orthographic, 15 deg": 38.0,             # 40.04
    "layers, two views 60 deg apart, 40 deg": 20.0,  # 22.32 (one view: 9.84)
}
for k, floor in FLOORS.items():
    T.check(results[k] >= floor, "%s: %.2f dB >= %.1f dB" % (k, results[k], floor))
T.check(results["two views 30 deg apart, halfway"] > results["single, 15 deg"],
        "merging two views beats one view at 15 deg (%.2f vs %.2f dB)"
        % (results["two views 30 deg apart, halfway"], results["single, 15 deg"]))
print("TestRepresentationSegmentSynthesis: OK")
os._exit(0)
