"""Report stage "set speed" (issue 11 item 6 and its target): the frame of a 12-view ring with
depth segments ('Interval Runs', MaximumSegments 16, two isovalues), Reference colouring with
relighting (of the Reference too), AO and enhancement, the camera turning from 7 degrees, per pass
and in total, beside ParaView's volume rendering of the same view in the same run
(bench_generator.time_volume_rendering, timed before and after the proxies' frames: the median of
the two is the ratio's base, both are printed), at 384^2 and 512^2 (quick: cfg["view_size"]), for
each speed setting (SETTINGS: SegmentSteps, the march's steps; SegmentReduction, its resolution;
and the layer meshes merged, MeshMergeTolerance 2 / MeshMergeLevels 3), with:
- the set's bytes at Float/None and Half/ZIP (its bundle written once), and its generation time;
- the PSNR of the shown Reference colouring (effects off: they change the colours) against the
  truth (the generator's Reference at the turned camera) at 0, 7.5 and 15 degrees from the ring's
  first view (15: halfway between two views).

Registered in accuracy_vs_time.EXTRA_STAGES (run(scenes, cfg, rows, out, log) -> markdown). Rows:
stage "set speed", synthesis "merged segments", variant the setting's label, frame_ms the median turning
frame with every effect, psnr_db against the truth at angle_deg, proxy_bytes the Half/ZIP set,
generation_s. Standalone (same arguments as accuracy_vs_time.py, e.g. --quick):

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering \\
        Testing/Benchmarks/stage_set_speed.py --plugin build/lib/ProxyImages/ProxyImages.so
"""
import os
import sys
import time

import numpy as np

# The speed settings measured: (label, SegmentSteps, SegmentReduction, layer meshes merged).
# SegmentSteps 64 and SegmentReduction 1 are the defaults.
SETTINGS = [("steps 256", 256, 1, False), ("steps 64", 64, 1, False), ("steps 16", 16, 1, False),
            ("steps 16, reduction 2", 16, 2, False), ("steps 16, reduction 4", 16, 4, False),
            ("steps 16, reduction 4, merged meshes", 16, 4, True),
            ("steps 16, reduction 8, merged meshes", 16, 8, True)]
# The lit frame (every effect) of each setting is compared with the first setting's at this angle.
LIT_ANGLE = 7.5
ANGLES = [0.0, 7.5, 15.0]
VIEWS = 12
SEGMENTS = 16
STORAGE = [("Float", "None"), ("Half", "ZIP")]
# PassTimes order (the renderer's stable pass indices).
PASS_NAMES = ["layer synthesis", "normals", "AO", "lighting", "enhancement", "composite",
              "volume synthesis", "prediction", "segment synthesis", "confidence", "set layers"]


def helpers():
    """accuracy_vs_time's helpers: the running main module, or imported when standalone."""
    main = sys.modules.get("__main__")
    if main is not None and hasattr(main, "point") and hasattr(main, "make_gen"):
        return main
    import accuracy_vs_time
    return accuracy_vs_time


def make_set(H, scene, size, iso, pos=None, ring=True):
    gen = H.make_gen(scene, size, iso=iso, pos=pos)
    if ring:
        gen.CameraSet = "Ring"
        gen.NumberOfViews = VIEWS
        gen.DepthSegments = "Interval Runs"
        gen.MaximumSegments = SEGMENTS
    return gen


def set_bytes(H, gen, out, size):
    """The set's bundle bytes per storage setting (written once, then removed)."""
    from paraview.simple import SaveData
    sizes = {}
    for prec, comp in STORAGE:
        path = os.path.join(out, "bundles", "set_speed_%d_%s_%s.pxi.exr" % (size, prec, comp))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        SaveData(path, proxy=gen, Precision=prec, Compression=comp)
        sizes[(prec, comp)] = float(os.path.getsize(path))
        os.remove(path)
    return sizes


def set_effects(d, on):
    for name in ("Relighting", "RelightReference", "AmbientOcclusion", "Enhancement"):
        setattr(d, name, 1 if on else 0)


def capture_at(H, view, scene, angle):
    R = H.R
    R.set_camera(view, R.rotate_about(scene.pos, scene.fp, scene.up, angle), scene.fp, scene.up,
                 scene.angle)
    return H.T.capture_view(view) / 255.0


def pass_times(H, view, d, scene, frames):
    d.TimePasses = 1
    step = H.turning(view, scene, 7.0)
    per = []
    for i in range(-1, frames):
        step(i)
        H.Render(view)
        d.UpdatePropertyInformation()
        if i >= 0:
            per.append(list(d.GetPropertyValue("PassTimes")))
    d.TimePasses = 0
    return np.median(np.asarray(per, np.float64), axis=0)


def measure_size(H, scene, cfg, size, out, log):
    import stage_synthesis_speed as SS
    iso = list(scene.iso) + [SS.second_isovalue(scene)]
    def vr_time():
        vr_s, _, drawn, _ = H.BG.time_volume_rendering(scene.src, scene.cam, size, cfg["vr_frames"],
                                                       scene.lut, scene.pwf, scene.array)
        log("  %s %d: ParaView VR %.1f ms (%d frames drawn)" % (scene.name, size, 1e3 * vr_s, drawn))
        return 1e3 * vr_s

    vr_before = vr_time()
    truth = {}
    for a in ANGLES:
        g = make_set(H, scene, size, iso, pos=H.R.rotate_about(scene.pos, scene.fp, scene.up, a),
                     ring=False)
        _, arrays = H.T.fetch_arrays(g)
        truth[a] = arrays["Reference"][..., :3]
        H.Delete(g)
    gen = make_set(H, scene, size, iso)
    t0 = time.perf_counter()
    gen.UpdatePipeline()
    gen_s = time.perf_counter() - t0
    nbytes = set_bytes(H, gen, out, size)
    view, d = H.proxy_view(scene, gen, size)
    results = []
    for label, steps, reduction, merged in SETTINGS:
        d.SegmentSteps = steps
        d.SegmentReduction = reduction
        d.MeshMergeTolerance = 2.0 if merged else 0.0
        d.MeshMergeLevels = 3 if merged else 1
        set_effects(d, True)
        frame = H.R.median_frame_ms(view, cfg["frames"], H.turning(view, scene, 7.0))
        passes = pass_times(H, view, d, scene, cfg["frames"])
        lit = capture_at(H, view, scene, LIT_ANGLE)
        lit_psnr = H.T.psnr(lit, results[0]["lit"], peak=1.0) if results else float("inf")
        set_effects(d, False)
        psnr = {a: H.colour_metrics(capture_at(H, view, scene, a), truth[a])[0] for a in ANGLES}
        results.append(dict(label=label, frame=frame, passes=passes, psnr=psnr, lit=lit,
                            lit_psnr=lit_psnr))
        log("    %s: frame %7.1f ms (segment synthesis %7.1f), VR / frame %.2fx, PSNR %s, lit %.2f" % (
            label, frame, passes[8], vr_before / max(frame, 1e-9),
            " / ".join("%.2f" % psnr[a] for a in ANGLES), lit_psnr))
    H.Delete(d)
    H.Delete(view)
    H.Delete(gen)
    vr_after = vr_time()
    return dict(size=size, vr_ms=0.5 * (vr_before + vr_after), vr_each=(vr_before, vr_after),
                gen_s=gen_s, bytes=nbytes, results=results)


def run(scenes, cfg, rows, out, log):
    H = helpers()
    scene = scenes.get("MNI152") or next(iter(scenes.values()))
    quick = cfg["view_size"] < 128
    sizes = [cfg["view_size"]] if quick else [384, 512]
    measured = []
    for size in sizes:
        m = measure_size(H, scene, cfg, size, out, log)
        measured.append(m)
        for r in m["results"]:
            for a in ANGLES:
                rows.append(H.point(
                    scene, "set speed", size, angle_deg=a, synthesis="merged segments",
                    precision="Half", compression="ZIP", effects="all",
                    variant=r["label"], frame_ms=r["frame"], psnr_db=r["psnr"][a],
                    generation_s=m["gen_s"], proxy_bytes=m["bytes"][("Half", "ZIP")],
                    accuracy_of="shown Reference colouring (effects off) of a %d-view ring with "
                                "segments vs the generator at the turned camera; frame with every "
                                "effect; VR %.1f ms" % (VIEWS, m["vr_ms"])))
    return report(scene, measured)


def report(scene, measured):
    load = os.getloadavg()[0]
    md = ["## Merged synthesis speed (issue 11 item 6: a 12-view ring)", "",
          "%s, a ring of %d views with depth segments ('Interval Runs', MaximumSegments %d, two "
          "isovalues), Reference colouring with relighting (of the Reference too), AO and "
          "enhancement, the camera turning from 7 degrees (median frame); per pass: median "
          "`PassTimes`: segment synthesis, layer synthesis, lighting, composite; ParaView's volume "
          "rendering of the same view and size in the same run, before and after the proxies' "
          "frames (the ratio uses their mean). Speed setting: SegmentSteps (the march's steps over "
          "the bounds' diagonal), SegmentReduction (one march per f x f pixels, upsampled), merged "
          "layer meshes (MeshMergeTolerance 2, MeshMergeLevels 3). PSNR (dB) of the Reference "
          "colouring (effects off) against the generator at the turned camera, at %s degrees from "
          "the first view; lit: the frame with every effect at %g degrees against the first "
          "setting's. Load average at the end: %.1f." % (
              scene.name, VIEWS, SEGMENTS, " / ".join("%g" % a for a in ANGLES), LIT_ANGLE, load), "",
          "| size | setting | segment synthesis ms | layer synthesis ms | lighting ms | composite ms "
          "| frame ms | ParaView VR ms (before / after) | VR / frame | PSNR dB | lit PSNR dB | generation s | "
          "set MiB Float | set MiB Half/ZIP | set / volume (Half/ZIP) |",
          "|---|---|---:|---:|---:|---:|---:|---|---:|---|---:|---:|---:|---:|---:|"]
    for m in measured:
        for r in m["results"]:
            md.append("| %d² | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f / %.0f | %.2fx | %s | %.2f "
                      "| %.1f | %.1f | %.1f | %.2f |" % (
                m["size"], r["label"], r["passes"][8], r["passes"][0], r["passes"][3], r["passes"][5],
                r["frame"], m["vr_each"][0], m["vr_each"][1],
                m["vr_ms"] / max(r["frame"], 1e-9), " / ".join("%.2f" % r["psnr"][a] for a in ANGLES),
                min(r["lit_psnr"], 99.0),
                m["gen_s"], m["bytes"][("Float", "None")] / 2 ** 20,
                m["bytes"][("Half", "ZIP")] / 2 ** 20,
                m["bytes"][("Half", "ZIP")] / float(scene.volume_bytes)))
    md.append("")
    return "\n".join(md)


if __name__ == "__main__":
    helpers().run_standalone(run)
