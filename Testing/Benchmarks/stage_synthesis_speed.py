"""Report stage "synthesis speed" (issue 11 item 6): the Proxy Image representation's frame with
every effect (Reference colouring, relighting, AO, enhancement, volume synthesis), the camera
turning, per pass and in total, beside ParaView's volume rendering of the same view in the same
run (bench_generator.time_volume_rendering), at 384^2 and 512^2 (quick: cfg["view_size"]), one
and two depth layers, perspective and volume distortion proxies, for the exact layer meshes and
the merged ones (MeshMergeTolerance / MeshMergeLevels, an approximation), with the PSNR of the
picture at 0, 15 and 30 degrees against the exact meshes' picture (every effect on) and, with
the effects off (they change the colours), against the truth (the perspective generator's
Reference at the turned camera).

Registered in accuracy_vs_time.EXTRA_STAGES (run(scenes, cfg, rows, out, log) -> markdown). Its
rows: stage "synthesis speed", variant "<camera> L<layers> <mesh>", frame_ms the median turning
frame, psnr_db against the truth, psnr_vs_paraview_db against ParaView's volume rendering of the
same view. Standalone (same arguments as accuracy_vs_time.py, e.g. --sizes 384,512):

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering \\
        Testing/Benchmarks/stage_synthesis_speed.py --plugin build/lib/ProxyImages/ProxyImages.so
"""
import os
import sys

import numpy as np

# The merged-mesh settings measured beside the exact mesh: (label, tolerance, levels).
MESHES = [("exact", 0.0, 1), ("merge 1/3", 1.0, 3), ("merge 2/3", 2.0, 3)]
CAMERAS = [("perspective", "Perspective"), ("distortion", "Volume Distortion")]
ANGLES = [0.0, 15.0, 30.0]
# The synthesis passes in PassTimes order (the renderer's stable pass indices).
PASS_NAMES = ["synthesis", "normals", "AO", "lighting", "enhancement", "composite",
              "volume synthesis", "prediction"]


def helpers():
    """accuracy_vs_time's helpers: the running main module, or imported when standalone."""
    main = sys.modules.get("__main__")
    if main is not None and hasattr(main, "point") and hasattr(main, "make_gen"):
        return main
    import accuracy_vs_time
    return accuracy_vs_time


def second_isovalue(scene):
    """A second, inner isovalue: MNI152's 160 (inside the white matter), else 30% of the way from
    the first isovalue to the top of the range."""
    if scene.name == "MNI152":
        return 160.0
    lo, hi = scene.image.GetPointData().GetScalars().GetRange()
    return scene.iso[0] + 0.3 * (hi - scene.iso[0])


def pass_times(H, view, d, scene, frames):
    """Median milliseconds per pass over `frames` turning frames with TimePasses on."""
    d.TimePasses = 1
    step = H.turning(view, scene)
    per = []
    for i in range(-1, frames):
        step(i)
        H.Render(view)
        d.UpdatePropertyInformation()
        if i >= 0:
            per.append(list(d.GetPropertyValue("PassTimes")))
    d.TimePasses = 0
    return np.median(np.asarray(per, np.float64), axis=0)


def capture_at(H, view, scene, angle):
    R = H.R
    R.set_camera(view, R.rotate_about(scene.pos, scene.fp, scene.up, angle), scene.fp, scene.up,
                 scene.angle)
    return H.T.capture_view(view) / 255.0


def truths(H, scene, size):
    """The perspective generator's Reference at each turned camera, (H, W, 3) in [0, 1]."""
    out = {}
    for angle in ANGLES:
        gen = H.make_gen(scene, size, pos=H.R.rotate_about(scene.pos, scene.fp, scene.up, angle))
        _, arrays = H.T.fetch_arrays(gen)
        out[angle] = arrays["Reference"][..., :3]
        H.Delete(gen)
    return out


def set_effects(d, on):
    """Relighting (of the Reference colouring too, as --lighting), AO and enhancement."""
    for name in ("Relighting", "RelightReference", "AmbientOcclusion", "Enhancement"):
        setattr(d, name, 1 if on else 0)


def measure_config(H, scene, cfg, size, camera, iso, truth, vr_image, log):
    """One proxy set (camera model, isovalues): every mesh setting's times and PSNRs."""
    gen = H.make_gen(scene, size, iso=iso)
    gen.CameraModel = camera
    gen.UpdatePipeline()
    view, d = H.proxy_view(scene, gen, size)
    d.VolumeSynthesis = 1
    results = []
    exact = {}
    for label, tol, levels in MESHES:
        d.MeshMergeTolerance = tol
        d.MeshMergeLevels = levels
        set_effects(d, True)
        frame = H.R.median_frame_ms(view, cfg["frames"], H.turning(view, scene))
        passes = pass_times(H, view, d, scene, cfg["frames"])
        shots = {a: capture_at(H, view, scene, a) for a in ANGLES}
        # Accuracy against the truth: the Reference colouring alone (the effects change it).
        set_effects(d, False)
        plain = {a: capture_at(H, view, scene, a) for a in ANGLES}
        if label == "exact":
            exact = shots
        vs_exact = {a: H.T.psnr(H.T.quantize(shots[a]), H.T.quantize(exact[a])) for a in ANGLES}
        vs_truth = {a: H.colour_metrics(plain[a], truth[a])[0] for a in ANGLES}
        vs_pv = H.T.psnr(H.T.quantize(plain[0.0]), vr_image)
        results.append(dict(mesh=label, frame=frame, passes=passes, vs_exact=vs_exact,
                            vs_truth=vs_truth, vs_pv=vs_pv))
        log("    %-17s %-9s frame %6.1f ms (synthesis %5.1f)  vs exact %s  vs truth %s" % (
            camera, label, frame, passes[0],
            " / ".join("%.1f" % min(v, 99.0) for v in vs_exact.values()),
            " / ".join("%.1f" % v for v in vs_truth.values())))
    H.Delete(d)
    H.Delete(view)
    H.Delete(gen)
    return results


def run(scenes, cfg, rows, out, log):
    H = helpers()
    scene = scenes.get("MNI152") or next(iter(scenes.values()))
    quick = cfg["view_size"] < 128
    sizes = [cfg["view_size"]] if quick else [384, 512]
    lines = []
    for size in sizes:
        keep = {}
        vr_s, _, drawn, _ = H.BG.time_volume_rendering(scene.src, scene.cam, size, cfg["vr_frames"],
                                                       scene.lut, scene.pwf, scene.array, keep=keep)
        vr_ms = 1e3 * vr_s
        vr_image = keep["image"].astype(np.float64)
        log("  %s %d: ParaView VR %.1f ms (%d frames drawn)" % (scene.name, size, vr_ms, drawn))
        truth = truths(H, scene, size)
        for cam_label, camera in CAMERAS:
            for layers in (1, 2):
                iso = list(scene.iso) + ([second_isovalue(scene)] if layers == 2 else [])
                for r in measure_config(H, scene, cfg, size, camera, iso, truth, vr_image, log):
                    variant = "%s L%d %s" % (cam_label, layers, r["mesh"])
                    for angle in ANGLES:
                        rows.append(H.point(
                            scene, "synthesis speed", size, angle_deg=angle, synthesis="volumetric",
                            effects="all", variant=variant, frame_ms=r["frame"],
                            psnr_db=r["vs_truth"][angle], psnr_vs_paraview_db=r["vs_pv"],
                            accuracy_of="shown Reference colouring (effects off) vs generator at the "
                                        "rotated camera; vs ParaView VR at 0 deg; frame with every effect"))
                    lines.append((size, vr_ms, cam_label, layers, r))
    return report(scene, lines)


def report(scene, lines):
    md = ["## Synthesis speed (issue 11 item 6)", "",
          "%s, Reference colouring with relighting, AO, enhancement and volume synthesis, the "
          "camera turning 1 degree a frame (median frame, `R.median_frame_ms`); per pass: median "
          "`PassTimes` (glFinish between passes) over the same frames; ParaView's volume rendering "
          "of the same view and size in the same run. PSNR (dB) of the picture at 0 / 15 / 30 "
          "degrees against the exact meshes' picture (every effect on) and, effects off (they "
          "change the colours), of the Reference colouring against the truth (the perspective "
          "generator's Reference at the turned camera). Meshes: exact, or merged with "
          "MeshMergeTolerance / MeshMergeLevels (tolerance in pixel footprints / levels)." % scene.name,
          "",
          "| size | proxies | layers | mesh | synthesis ms | volume synth. ms | lighting ms | "
          "composite ms | frame ms | ParaView VR ms | VR / frame | vs exact dB | vs truth dB |",
          "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---|"]
    for size, vr_ms, cam, layers, r in lines:
        p = r["passes"]
        md.append("| %d² | %s | %d | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f | %.1fx | %s | %s |" % (
            size, cam, layers, r["mesh"], p[0], p[6], p[3], p[5], r["frame"], vr_ms,
            vr_ms / max(r["frame"], 1e-9),
            " / ".join("inf" if v == float("inf") else "%.1f" % v for v in r["vs_exact"].values()),
            " / ".join("%.1f" % v for v in r["vs_truth"].values())))
    md.append("")
    return "\n".join(md)


if __name__ == "__main__":
    helpers().run_standalone(run)
