"""Report stage "distortion" (issue 11, item 5): volume distortion proxies at their own camera
and turned, against perspective proxies, over ALL pixels.

For each scene (MNI152 with isovalues 100 and 160; the analytic volume with two isovalues at a
quarter and a half of its range) and each proxy kind (perspective; volume distortion with k =
0.3, 1, 2), the proxies are made at the scene's camera and shown at 0, 15 and 30 degrees turned
about the view up, in the Layers colouring (unlit, layer opacities 0.6 and 1). The truth is the
layer composite of perspective proxies generated at that camera (the pinhole layers). Per point:
PSNR over all pixels, coverage (pixels both images hit over pixels either hits), the fraction of
the pinhole view's pixels that the shown image misses, generation time, median frame time while
turning, and proxy bytes (float32 arrays as generated: Depth, Distortion). In full mode the
same again with the representation's SilhouetteThreshold at 32 instead of 8 (variant "... thr=32";
distortion proxies draw the triangles it drops at depth jumps in layer synthesis anyway, so for
them it changes only the gap closing's moves). Measured (MNI152 256^2, 2026-12-17 16:42 UTC,
load average 1.9 on 2 cores): own camera 35.50 / 36.24 / 35.68 dB at k = 0.3 / 1 / 2, turned
15 deg 26.47 / 28.05 / 29.44 dB, 30 deg 20.60 / 21.61 / 22.51 dB (before the line-fit outline
smoothing, the outline triangles and the grazing rims' outline move: 34.86 / 35.75 / 35.32,
26.00 / 27.61 / 29.03 and 20.35 / 21.36 / 22.23 dB; before the distortion footprint, the drawn
jump triangles and the extended, smoothed outline: 33.21 / 32.80 / 31.70 dB at the own camera). The stage takes about 20 s.

Rows: stage "distortion", synthesis "layers", variant "perspective" or "k=<k>"; depth_corr is
the coverage here (documented in accuracy_of). Standalone:

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/stage_distortion.py \\
        --plugin build/lib/ProxyImages/ProxyImages.so --data build/data [--quick] [--size 256]
"""
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("PROXYIMAGES_SOURCE") or os.path.abspath(os.path.join(HERE, "..", ".."))
for _p in (HERE, os.path.join(SOURCE, "Testing", "Python"), os.path.join(SOURCE, "Python")):
    if _p not in sys.path:
        sys.path.insert(0, _p)

KS = [0.3, 1.0, 2.0]
ANGLES = [0.0, 15.0, 30.0]
COLORS = [[0.9, 0.6, 0.3], [0.2, 0.5, 0.9]]
OPACITIES = [0.6, 1.0]
MNI_ISO = [100.0, 160.0]  # the brain's outer surface and the white matter
NA = -1.0
PSNR_CAP = 99.0


def _isovalues(scene):
    if scene.name == "MNI152":
        return list(MNI_ISO)
    lo, hi = scene.image.GetPointData().GetScalars().GetRange()
    return [lo + 0.25 * (hi - lo), lo + 0.5 * (hi - lo)]


def _row(scene, size, **kw):
    import accuracy_report as AR

    r = dict(dataset=scene.name, stage="distortion", image_size=size, intervals=0, spacing="Uniform",
             clusters=0, training_images=0, angle_deg=0.0, synthesis="layers", precision="Float",
             compression="None", effects="none", variant="", generation_s=0.0, fit_s=0.0,
             frame_ms=0.0, io_s=0.0, proxy_bytes=0.0, psnr_db=0.0, ssd=0.0, depth_corr=NA,
             psnr_vs_paraview_db=NA,
             accuracy_of="Layers colouring (unlit, opacities 0.6/1, two isovalues) vs the pinhole "
                         "layers at that camera, all pixels; depth_corr column: coverage")
    r.update(kw)
    for k in AR.NUMERIC_COLUMNS:
        r[k] = float(r[k])
        if not math.isfinite(r[k]):
            raise ValueError("distortion stage %s: %s is %r" % (scene.name, k, r[k]))
    return r


def _coverage(shown, truth):
    hs, ht = shown.max(axis=2) > 0, truth.max(axis=2) > 0
    union = (hs | ht).sum()
    return ((hs & ht).sum() / union if union else 1.0), (ht & ~hs).sum() / max(ht.sum(), 1)


def _generator(ns, scene, model, size, iso, k=0.0, pos=None):
    g = ns["ProxyImages"](Input=scene.src)
    g.Scalars = ["POINTS", scene.array]
    g.CameraModel = model
    for key, v in scene.cam.items():
        setattr(g, key, v)
    if pos is not None:
        g.CameraPosition = list(pos)
    g.ImageSize = [size, size]
    g.IsoValues = iso
    g.GenerateAttenuation = 0
    g.GenerateReference = 0
    g.DistortionStrength = k
    return g


def run(scenes, cfg, rows, out, log):
    import colour_model_testing as CM
    import proxyimages_testing as T
    import representation_testing as R
    from paraview.simple import Delete, Hide

    ns = CM.load_plugin()  # the plugin's proxies (loaded once, shared with the caller)
    size = min(256, int(cfg["view_size"]))
    frames = int(cfg["frames"])
    lines = []
    for name, scene in scenes.items():
        iso = _isovalues(scene)
        view = R.make_view(size, size)
        truths = {}
        for angle in ANGLES:
            rpos = R.rotate_about(scene.pos, scene.fp, scene.up, angle)
            tg = _generator(ns, scene, "Perspective", size, iso, pos=rpos)
            _, ta = T.fetch_arrays(tg)
            truths[angle] = T.quantize(R.layer_composite(ta["Depth"], COLORS, OPACITIES)).astype(np.float64)
            Delete(tg)
        table = {}
        kinds = [("perspective", "Perspective", 0.0, None)] + \
            [("k=%g" % k, "Volume Distortion", k, None) for k in KS]
        if size >= 128:  # the representation's SilhouetteThreshold (default 8) raised to 32
            kinds += [("perspective thr=32", "Perspective", 0.0, 32.0)] + \
                [("k=%g thr=32" % k, "Volume Distortion", k, 32.0) for k in KS]
        for variant, model, k, threshold in kinds:
            g = _generator(ns, scene, model, size, iso, k)
            t0 = time.perf_counter()
            g.UpdatePipeline()
            gen_s = time.perf_counter() - t0
            _, arrays = T.fetch_arrays(g)
            nbytes = float(sum(a.astype(np.float32).nbytes for a in arrays.values()))
            d = R.show_proxy(g, view)
            d.Relighting = 0
            d.ProxyColoring = "Layers"
            d.LayerColors = sum(COLORS, [])
            d.LayerOpacities = OPACITIES
            if threshold is not None:
                d.SilhouetteThreshold = threshold
            for angle in ANGLES:
                rpos = R.rotate_about(scene.pos, scene.fp, scene.up, angle)
                R.set_camera(view, rpos, scene.fp, scene.up, scene.angle)
                shown = T.capture_view(view).astype(np.float64)
                truth = truths[angle]
                p = min(T.psnr(shown, truth), PSNR_CAP)
                cov, missed = _coverage(shown, truth)
                ssd = float(np.sum(((shown - truth) / 255.0) ** 2))

                def step(i, a=angle):
                    R.set_camera(view, R.rotate_about(scene.pos, scene.fp, scene.up, a + 0.5 * (i + 2)),
                                 scene.fp, scene.up, scene.angle)
                fm = R.median_frame_ms(view, frames, step)
                rows.append(_row(scene, size, angle_deg=angle, variant=variant, generation_s=gen_s,
                                 frame_ms=fm, proxy_bytes=nbytes, psnr_db=p, ssd=ssd, depth_corr=cov))
                table[(variant, angle)] = (p, cov, missed, gen_s, fm, nbytes)
                log("  %s distortion %-11s %2d deg: PSNR %.2f dB  coverage %.4f  missed %.2f%%  gen %.2f s"
                    "  frame %.1f ms  %.2f MiB" % (name, variant, angle, p, cov, 100 * missed, gen_s, fm,
                                                   nbytes / 2 ** 20))
            Hide(g, view)
            Delete(d)
            Delete(g)
        Delete(view)
        lines.append("### %s (%d x %d, isovalues %s)\n" % (name, size, size, ", ".join("%g" % v for v in iso)))
        lines.append("| proxies | angle | PSNR (dB) | coverage | pinhole pixels missed | generation (s) "
                     "| frame (ms) | bytes (MiB) |")
        lines.append("|---|---:|---:|---:|---:|---:|---:|---:|")
        for (variant, angle), (p, cov, missed, gen_s, fm, nb) in table.items():
            lines.append("| %s | %g | %.2f | %.4f | %.2f%% | %.2f | %.1f | %.2f |"
                         % (variant, angle, p, cov, 100 * missed, gen_s, fm, nb / 2 ** 20))
        lines.append("")
    head = ("## Volume distortion proxies at their own camera and turned\n\n"
            "Layers colouring (unlit, layer opacities 0.6 and 1, two isovalues) of perspective and "
            "volume distortion proxies made at the scene's camera, shown at 0, 15 and 30 degrees turned "
            "about the view up, against the layer composite of perspective proxies generated at that "
            "camera (the pinhole layers), over all pixels. Coverage: pixels both hit over pixels either "
            "hits. At 0 degrees perspective proxies are shown exactly (no synthesis). Bytes: the float32 "
            "arrays generated (Depth; Distortion for the distortion camera). `thr=32`: the "
            "representation's SilhouetteThreshold raised from its default 8 to 32 (full mode only; "
            "for perspective proxies fewer triangles dropped at depth jumps; distortion proxies "
            "draw their dropped jump triangles in layer synthesis anyway, so for them it only "
            "changes which vertices the gap closing moves). Distortion meshes: silhouette "
            "footprint by the distortion rays' own spacing, jump triangles drawn after the kept "
            "ones, outline vertices moved along the surface's chord extended to the missing ray and "
            "smoothed along the outline (a local line fit), outline triangles over the other "
            "diagonal of blocks with three hits, grazing rim vertices moved like the outline "
            "(Rendering/Core/ProxyGeometry, user-guide-representation.md).\n")
    return head + "\n" + "\n".join(lines)


def main():
    import argparse

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN", ""))
    p.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA", ""))
    p.add_argument("--quick", action="store_true")
    p.add_argument("--size", type=int, default=256)
    p.add_argument("--datasets", default="MNI152")
    a = p.parse_args()
    os.environ["PROXYIMAGES_PLUGIN"] = os.path.abspath(a.plugin)
    if a.data:
        os.environ["PROXYIMAGES_DATA"] = os.path.abspath(a.data)
    import proxyimages_testing as T
    import representation_testing as R
    import bench_generator as BG

    R.setup(globals())

    class Scene:
        pass

    scenes = {}
    for name in a.datasets.split(","):
        s = Scene()
        s.name = name
        if name == "MNI152":
            s.image = T.read_mni152()
            s.src = T.producer_for(s.image, "MNI152")
            s.cam = BG.frame_camera(BG.head_bounds(s.src))
        else:
            import colour_model_testing as CM
            src, _, s.cam = CM.make_volume(name, 32 if a.quick else 96)
            s.src = src
            s.image = src.GetClientSideObject().GetOutputDataObject(0)
        s.array = s.image.GetPointData().GetScalars().GetName()
        s.pos, s.fp, s.up = s.cam["CameraPosition"], s.cam["CameraFocalPoint"], s.cam["CameraViewUp"]
        s.angle = s.cam["CameraViewAngle"]
        scenes[name] = s
    cfg = dict(view_size=64 if a.quick else a.size, frames=3)
    rows = []
    md = run(scenes, cfg, rows, "", lambda *x: (print(*x), sys.stdout.flush()))
    print(md)
    sys.stdout.flush()
    os._exit(0)


if __name__ == "__main__":
    main()
