"""Benchmark of the colour model (paper Fig. 12-13 style): accuracy against time.

Run with pvpython under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24" pvpython --force-offscreen-rendering \
        Testing/Benchmarks/bench_color_model.py --plugin build/lib/ProxyImages/ProxyImages.so \
        --data build/data --out build/benchmarks [--size 512] [--doc Documentation]

For Nested Shells, Asymmetric Blobs (96^3) and MNI152, proxies (L = 16) are made at --size with
five maps of a family that progressively reveals inner structures (t = 0, 0.25, 0.5, 0.75, 1;
Testing/Python/colour_model_testing.py). Models are fitted on 1 ({0}), 2 ({0, 1}) and 3
({0, 0.5, 1}) training images with K = 1, 8, 24, 48, and predict the unseen maps t = 0.25 and
0.75 (mixed propagation, propagated training). The table gives SSD and PSNR against the
generator's Reference made with the true maps (mean over the two unseen maps), fit time and
prediction time per frame (the prediction proper, and the whole PredictColors update). In the
same run: the paper's linear propagation at K = 24 / 3 images, the pruned against the full-scan
nearest-centroid search, and ParaView's own volume-rendered frame of MNI152 at the same view and
size (the speed target is prediction <= 1/20 of it). Writes markdown and CSV to --out and the
plot of error against time to --doc/colour-model-accuracy.png.
"""
import argparse
import csv
import math
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Python"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Python"))

import paraview.simple as pvs  # noqa: E402


def parse_args():
    p = argparse.ArgumentParser()
    p.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN"))
    p.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA"))
    p.add_argument("--out", default=os.environ.get("PROXYIMAGES_BENCH_OUT", "benchmarks"))
    p.add_argument("--doc", default=None)
    p.add_argument("--size", type=int, default=512)
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--speed", action="store_true",
                   help="speed only: MNI152, K = 24 and 48 on 3 training images, prediction "
                        "(best of --repeats) against ParaView's volume-rendered frame, same run")
    p.add_argument("--repeats", type=int, default=7)
    return p.parse_args()


def speed(args, ns):
    """Prediction alone (K = 24 / 48, L = 16) against ParaView's volume-rendered frame of the same
    view in one run, and the K = 24 / 48 fit on 3 training images."""
    import colour_model_testing as cmt
    volume = "MNI152"
    src, rng, cam = cmt.make_volume(volume)
    gens = {t: cmt.generate(src, volume, t, rng, cam, args.size) for t in (0.0, 0.5, 1.0)}
    out = {}
    newmap = cmt.opacity_function(volume, 0.75, rng)
    vr = volume_frame_time(src, cam, args.size, volume, rng, args.frames)
    for K in (24, 48):
        model = ns["ColorModel"](Input=[gens[t] for t in (0.0, 0.5, 1.0)], NumberOfClusters=K)
        t0 = time.perf_counter()
        model.UpdatePipeline()
        fit_wall = time.perf_counter() - t0
        p = ns["PredictColors"](Input=model, ScalarOpacityFunction=newmap)
        times = []
        for i in range(args.repeats):
            p.PrunedSearch = i % 2  # toggles force a re-execution; only pruned runs count
            p.UpdatePipeline()
            if i % 2 == 1:
                times.append(field(p, "PredictionSeconds"))
        p.PrunedSearch = 0
        p.UpdatePipeline()
        scan = field(p, "PredictionSeconds")
        out[K] = dict(fit=field(model, "ColorModelFitSeconds"), fit_wall=fit_wall,
                      predict=min(times), predict_median=statistics.median(times), scan=scan)
        pvs.Delete(p)
        pvs.Delete(model)
    vr2 = volume_frame_time(src, cam, args.size, volume, rng, args.frames)
    vr = min(vr, vr2)
    lines = ["| K | fit, 3 x %d^2 (s) | predict pruned, best (ms) | median (ms) | full scan (ms) | "
             "volume frame (ms) | ratio |" % args.size, "|---|---|---|---|---|---|---|"]
    for K, r in out.items():
        lines.append("| %d | %.3f | %.1f | %.1f | %.1f | %.1f | 1/%.0f |" % (
            K, r["fit"], 1e3 * r["predict"], 1e3 * r["predict_median"], 1e3 * r["scan"], 1e3 * vr,
            vr / r["predict"]))
    text = "\n".join(lines)
    print(text, flush=True)
    with open(os.path.join(args.out, "color_model_speed.md"), "w") as f:
        f.write(text + "\n")


def volume_frame_time(src, cam, size, volume, rng, frames):
    import colour_model_testing as cmt
    view = pvs.CreateView("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    view.Background = [0.0, 0.0, 0.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    disp = pvs.Show(src, view)
    name = src.PointData.keys()[0]
    pvs.ColorBy(disp, ("POINTS", name))
    disp.SetRepresentationType("Volume")
    disp.LookupTable = cmt.color_function(rng)
    disp.ScalarOpacityFunction = cmt.opacity_function(volume, 0.5, rng)
    disp.ScalarOpacityUnitDistance = 1.0
    disp.Shade = 0
    for k, v in cam.items():
        setattr(view, k, v)
    pvs.Render(view)
    camera = view.GetActiveCamera()
    for _ in range(2):
        camera.Azimuth(1e-4)
        pvs.Render(view)
    times = []
    for i in range(frames):
        camera.Azimuth(1e-4 if i % 2 == 0 else -1e-4)
        t = time.perf_counter()
        pvs.Render(view)
        view.GetRenderWindow().WaitForCompletion()
        times.append(time.perf_counter() - t)
    pvs.Delete(disp)
    pvs.Delete(view)
    return statistics.median(times)


def field(proxy, name):
    """A field-data value of a proxy's output (builtin session: no fetch needed)."""
    return proxy.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray(name).GetValue(0)


def main():
    args = parse_args()
    if args.plugin:
        os.environ["PROXYIMAGES_PLUGIN"] = args.plugin
    if args.data:
        os.environ["PROXYIMAGES_DATA"] = args.data
    import colour_model_testing as cmt
    ns = cmt.load_plugin()
    ColorModel = ns["ColorModel"]
    pvs._DisableFirstRenderCameraReset()
    os.makedirs(args.out, exist_ok=True)
    if args.speed:
        speed(args, ns)
        return
    rows, extra = [], []
    sets = {1: [0.0], 2: [0.0, 1.0], 3: [0.0, 0.5, 1.0]}
    unseen = [0.25, 0.75]
    for volume in cmt.VOLUMES:
        src, rng, cam = cmt.make_volume(volume)
        gens = {t: cmt.generate(src, volume, t, rng, cam, args.size) for t in (0.0, 0.25, 0.5, 0.75, 1.0)}
        refs = {t: cmt.reference(gens[t]) for t in unseen}
        for n, ts in sets.items():
            for K in (1, 8, 24, 48):
                model = ColorModel(Input=[gens[t] for t in ts], NumberOfClusters=K)
                t0 = time.perf_counter()
                model.UpdatePipeline()
                fit_wall = time.perf_counter() - t0
                fit_core = field(model, "ColorModelFitSeconds")
                ssds, psnrs, cores, walls, clamps = [], [], [], [], []
                for t in unseen:
                    pred, core, wall, clamped = cmt.predict(model, volume, t, rng)
                    ssd, psnr = cmt.metrics(pred, refs[t])
                    ssds.append(ssd); psnrs.append(psnr); cores.append(core); walls.append(wall); clamps.append(clamped)
                row = dict(volume=volume, images=n, K=K, ssd=statistics.mean(ssds), psnr=statistics.mean(psnrs),
                           fit_s=fit_core, fit_wall_s=fit_wall, predict_ms=1e3 * statistics.mean(cores),
                           predict_wall_ms=1e3 * statistics.mean(walls), clamped=statistics.mean(clamps))
                print("%(volume)s n=%(images)d K=%(K)d: PSNR %(psnr).2f dB SSD %(ssd).2f fit %(fit_s).3f s "
                      "predict %(predict_ms).1f ms (%(predict_wall_ms).1f ms update) clamped %(clamped).4f" % row, flush=True)
                rows.append(row)
                if n == 3 and K in (24, 48):
                    # paper's linear propagation; full-scan search
                    lin = [cmt.metrics(cmt.predict(model, volume, t, rng, propagation=0)[0], refs[t])[1] for t in unseen]
                    p = ns["PredictColors"](Input=model, ScalarOpacityFunction=cmt.opacity_function(volume, 0.75, rng), PrunedSearch=0)
                    p.UpdatePipeline()
                    scan_ms = 1e3 * field(p, "PredictionSeconds")
                    pvs.Delete(p)
                    p = ns["PredictColors"](Input=model, ScalarOpacityFunction=cmt.opacity_function(volume, 0.75, rng))
                    p.UpdatePipeline()
                    extra.append(dict(volume=volume, K=K, linear_psnr=statistics.mean(lin), mixed_psnr=row["psnr"],
                                      pruned_ms=1e3 * field(p, "PredictionSeconds"), scan_ms=scan_ms,
                                      evals=field(p, "PredictionEvaluationsPerPixel")))
                    pvs.Delete(p)
                pvs.Delete(model)
        if volume == "MNI152":
            vr = volume_frame_time(src, cam, args.size, volume, rng, args.frames)
        for g in gens.values():
            pvs.Delete(g)
    lines = ["| volume | training images | K | SSD | PSNR (dB) | fit (s) | predict (ms/frame) | PredictColors update (ms) | clamped |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %(volume)s | %(images)d | %(K)d | %(ssd).3f | %(psnr).2f | %(fit_s).3f | %(predict_ms).1f | %(predict_wall_ms).1f | %(clamped).4f |" % r)
    lines += ["", "| volume | K | PSNR linear (paper) | PSNR mixed | predict pruned (ms) | predict full scan (ms) | distances per pixel |",
              "|---|---|---|---|---|---|---|"]
    for e in extra:
        lines.append("| %(volume)s | %(K)d | %(linear_psnr).2f | %(mixed_psnr).2f | %(pruned_ms).1f | %(scan_ms).1f | %(evals).1f |" % e)
    p24 = [r for r in rows if r["volume"] == "MNI152" and r["K"] == 24 and r["images"] == 3][0]
    lines += ["", "ParaView volume-rendered frame, MNI152, %dx%d, same view: %.1f ms; prediction (K=24, L=16): %.1f ms "
              "= 1/%.0f of it (target <= 1/20)." % (args.size, args.size, 1e3 * vr, p24["predict_ms"], 1e3 * vr / p24["predict_ms"])]
    text = "\n".join(lines)
    print(text)
    with open(os.path.join(args.out, "color_model.md"), "w") as f:
        f.write(text + "\n")
    with open(os.path.join(args.out, "color_model.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    if args.doc:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        markers = {1: "o", 2: "s", 3: "^"}
        for vi, volume in enumerate(cmt.VOLUMES):
            for n in sets:
                rs = [r for r in rows if r["volume"] == volume and r["images"] == n]
                lab = "%s, %d img" % (volume, n)
                axes[0].plot([r["fit_s"] for r in rs], [r["psnr"] for r in rs], marker=markers[n], color="C%d" % vi, label=lab)
                axes[1].plot([r["predict_ms"] for r in rs], [r["psnr"] for r in rs], marker=markers[n], color="C%d" % vi)
                for r in rs:
                    axes[0].annotate("K=%d" % r["K"], (r["fit_s"], r["psnr"]), fontsize=6)
        axes[0].set_xlabel("fit time (s)")
        axes[1].set_xlabel("prediction time per frame (ms)")
        for a in axes:
            a.set_ylabel("PSNR vs Reference (dB), unseen maps")
            a.grid(alpha=0.3)
        axes[0].legend(fontsize=6)
        fig.suptitle("Colour model: error against time (%dx%d, L=16)" % (args.size, args.size))
        fig.tight_layout()
        import proxyimages_views as views
        views.write_figure(fig, os.path.join(args.doc, "colour-model-accuracy.png"), dpi=110)


if __name__ == "__main__":
    main()
