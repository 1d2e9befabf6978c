"""Report stage (issue 12): colour-model variants, and where the prediction error comes from.

Setup (the issue's): each volume at cm_size^2 (256 full, 48 quick), L = 16 uniform intervals,
colour_model_testing.FAST_COLOR_POINTS (a colour map whose colour changes quickly with the
scalar), three training maps of the volume's family t = 0, 0.5, 1 (the first generates the
proxies), K = 24; unseen maps t = 0.75 (inside the training span) and t = 1.25 (outside: the inner
bump 1.25x, the outer one gone).

For each map it measures (PSNR against the generator's Reference made with that map):
- the physics baseline, the interval-colour rebuild sum_k a_k B_k (B_k: the colour map at the
  interval's centre), from the TRUE attenuation of the map and from the PROPAGATED one;
- each variant of Color Model (paper; residual; residual shrunk; residual shrunk with validated
  K), from the true attenuation (the colour model's error alone) and the propagated one (both);
- per-interval colour proxies: the attenuation-weighted mean colour of each interval, measured
  (no generator option makes them) from L extra generator runs with the colour map masked to one
  interval; prediction sum_k a'_k c_k(pixel) from the propagated and the true attenuation.
The propagation's own error is the rebuild from the propagated against the one from the true
attenuation. K sweeps (paper and shrunk) give the held-out PSNR as K grows.

Rows (stage "colour model", `variant` naming the model and the map; only unseen maps, so
`scripts/bench.sh --recommend` picks a model by its prediction of a map it was not trained on):
fit_s is the fit, frame_ms the prediction (Predict Colors' PredictionSeconds) plus the Proxy Image
display's frame, proxy_bytes the proxies' float arrays plus the model (or plus the 3L per-pixel
colours). Standalone: pvpython stage_colour_model_variants.py --plugin ... [--quick] [--out DIR].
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

TRAIN_T = [0.0, 0.5, 1.0]
MAPS = [("training", 0.0), ("training", 1.0), ("inside", 0.75), ("outside", 1.25)]
L = 16
K_MAIN = 24
VARIANTS = [  # name, Color Model properties
    ("paper", dict(ModelForm=0)),
    ("residual", dict(ModelForm=1, Shrinkage=0.0)),
    ("residual shrunk 0.2", dict(ModelForm=1, Shrinkage=0.2)),
]
VALIDATED = ("residual shrunk 0.2, validated K <= 48", dict(ModelForm=1, Shrinkage=0.2, ValidateClusters=1))


def _psnr(pred, ref):
    d = np.clip(np.asarray(pred, np.float64)[..., :3], 0, 1) - np.asarray(ref, np.float64)[..., :3]
    mse = float(np.mean(d * d))
    return (99.0 if mse == 0 else min(99.0, 10 * math.log10(1.0 / mse))), float(np.sum(d * d))


def _opacity_table(CM, volume, t, rng, n=256):
    pts = np.asarray(CM.opacity_points(volume, t, rng[0], rng[1]), np.float64).reshape(-1, 4)
    return np.interp(np.linspace(rng[0], rng[1], n), pts[:, 0], pts[:, 1])


def _masked_lut(CM, rng, edges, k, key):
    """The fast colour map inside interval k, black outside (for the per-interval colours)."""
    import paraview.simple as pvs
    cp = np.asarray(CM.FAST_COLOR_POINTS, np.float64).reshape(-1, 4)
    x0, x1 = [(e - rng[0]) / (rng[1] - rng[0]) for e in (edges[k], edges[k + 1])]
    eps = 1e-4
    xs = [x for x in cp[:, 0] if x0 < x < x1]
    pts = []
    if x0 > eps:
        pts += [0.0, 0, 0, 0, x0 - eps, 0, 0, 0]
    for x in [x0] + xs + [x1]:
        pts += [x] + [float(np.interp(x, cp[:, 0], cp[:, c])) for c in (1, 2, 3)]
    if x1 < 1 - eps:
        pts += [x1 + eps, 0, 0, 0, 1.0, 0, 0, 0]
    return CM.color_function(rng, key=key, points=pts)


def _display_ms(R, gen, cam, size, frames):
    view = R.make_view(size, size)
    d = R.show_proxy(gen, view)
    d.ProxyColoring = "Reference"
    pos, fp, up, ang = cam["CameraPosition"], cam["CameraFocalPoint"], cam["CameraViewUp"], cam["CameraViewAngle"]
    R.set_camera(view, pos, fp, up, ang)

    def step(i):
        R.set_camera(view, R.rotate_about(pos, fp, up, 0.5 * (i + 2)), fp, up, ang)
    ms = R.median_frame_ms(view, frames, step)
    import paraview.simple as pvs
    pvs.Delete(d)
    pvs.Delete(view)
    return ms


class Volume:
    """The training proxies, the unseen maps' truth proxies, and their arrays, for one volume."""

    def __init__(self, name, cfg, log):
        import colour_model_testing as CM
        import proxyimages_testing as T
        self.name, self.CM, self.T = name, CM, T
        self.size = cfg["cm_size"]
        self.src, self.rng, self.cam = CM.make_volume(name, cfg["analytic_dims"])
        self.lut = CM.color_function(self.rng, key="variants-lut-" + name, points=CM.FAST_COLOR_POINTS)
        self.gens, self.data, self.arrays, self.gen_s = {}, {}, {}, {}
        for t in sorted(set(TRAIN_T + [m[1] for m in MAPS])):
            t0 = time.perf_counter()
            g = CM.generate(self.src, name, t, self.rng, self.cam, self.size, intervals=L, lut=self.lut)
            self.gen_s[t] = time.perf_counter() - t0
            self.gens[t] = g
            self.data[t], self.arrays[t] = T.fetch_arrays(g)
        self.B = CM.centre_colours(self.data[0.0])
        self.nbytes = sum(a.astype(np.float32).nbytes for a in self.arrays[0.0].values())
        log("  %s: proxies for t = %s (%.1f s)" % (name, sorted(self.gens), sum(self.gen_s.values())))

    def table(self, t):
        return self.T.field_array(self.data[t], "GenerationOpacityTable")

    def propagated(self, t):
        return self.CM.propagated_attenuation(self.data[0.0], self.arrays[0.0], self.table(t))

    def truth(self, t):
        return self.arrays[t]["Reference"]

    def interval_colours(self, log):
        """Per-pixel, per-interval mean colour under the generating map (H, W, L, 3)."""
        import paraview.simple as pvs
        edges = self.T.field_array(self.data[0.0], "IntervalEdges")
        a0 = self.arrays[0.0]["Attenuation"]
        out = np.zeros(a0.shape + (3,))
        t0 = time.perf_counter()
        for k in range(L):
            lut = _masked_lut(self.CM, self.rng, edges, k, "variants-mask-%s-%d" % (self.name, k))
            g = self.CM.generate(self.src, self.name, 0.0, self.rng, self.cam, self.size, intervals=L, lut=lut)
            ref = self.T.fetch_arrays(g)[1]["Reference"][..., :3]
            pvs.Delete(g)
            ak = a0[..., k:k + 1]
            out[..., k, :] = np.where(ak > 1e-6, ref / np.maximum(ak, 1e-6), self.B[k])
        log("  %s: per-interval colours from %d masked runs (%.1f s)" % (self.name, L, time.perf_counter() - t0))
        return np.clip(out, 0.0, 1.0)

    def delete(self):
        import paraview.simple as pvs
        for g in self.gens.values():
            pvs.Delete(g)
        if self.name != "MNI152":
            pvs.Delete(self.src)


def _predict(ns, CM, model, vol, t, true_attenuation):
    """(Predicted RGBA, prediction seconds): from the propagated or the true attenuation of map t."""
    import paraview.simple as pvs
    import proxyimages_testing as T
    src = CM.with_model(model, vol.gens[t], "variants-true") if true_attenuation else model
    p = ns["PredictColors"](Input=src, ScalarOpacityFunction=CM.opacity_function(
        vol.name, t, vol.rng, key="variants-pred-%s-%g" % (vol.name, t)))
    p.UpdatePipeline()
    data, arrays = T.fetch_arrays(p)
    sec = data.GetFieldData().GetArray("PredictionSeconds").GetValue(0)
    pvs.Delete(p)
    if true_attenuation:
        pvs.Delete(src)
    return arrays["Predicted"], sec


def _fit(ns, vol, K, props):
    import paraview.simple as pvs
    import proxyimages_testing as T
    model = ns["ColorModel"](Input=[vol.gens[t] for t in TRAIN_T], NumberOfClusters=K)
    for k, v in props.items():
        setattr(model, k, v)
    model.UpdatePipeline()
    data = T.fetch_arrays(model)[0]
    fd = data.GetFieldData()
    fit_s = fd.GetArray("ColorModelFitSeconds").GetValue(0)
    kept = int(fd.GetArray("ColorModelShape").GetValue(1))
    model_bytes = 4.0 * fd.GetArray("ColorModel").GetNumberOfValues()
    return model, fit_s, kept, model_bytes


def _row(name, size, **kw):
    import accuracy_report as AR
    r = dict(dataset=name, stage="colour model", image_size=size, intervals=L, spacing="Uniform",
             clusters=0, training_images=len(TRAIN_T), angle_deg=0.0, synthesis="none", precision="Float",
             compression="None", effects="none", variant="", generation_s=0.0, fit_s=0.0, frame_ms=0.0,
             io_s=0.0, proxy_bytes=0.0, psnr_db=0.0, ssd=0.0, depth_corr=-1.0, psnr_vs_paraview_db=-1.0,
             accuracy_of="Predicted at an unseen map vs the generator's Reference with it (float RGB PSNR)")
    r.update(kw)
    for k in AR.NUMERIC_COLUMNS:
        r[k] = float(r[k])
        if not math.isfinite(r[k]):
            raise ValueError("%s: %s is %r" % (name, k, r[k]))
    return r


def measure_volume(ns, vol, cfg, rows, log):
    """Every measurement of one volume; returns the tables' lines."""
    import paraview.simple as pvs
    import representation_testing as R
    quick = cfg["sizes"][0] < 128
    ks = [1, 8] if quick else [1, 8, 24, 48]
    k_main = 8 if quick else K_MAIN
    display_ms = _display_ms(R, vol.gens[0.0], vol.cam, vol.size, cfg["frames"])
    gen_s = sum(vol.gen_s[t] for t in TRAIN_T)
    decomposition, variants, sweep = [], [], []
    # Physics baselines and the propagation alone.
    for kind, t in MAPS:
        ref = vol.truth(t)
        true_rebuild = vol.arrays[t]["Attenuation"] @ vol.B
        prop_rebuild = vol.propagated(t) @ vol.B
        decomposition.append(dict(map="%s t=%g" % (kind, t), rebuild_true=_psnr(true_rebuild, ref)[0],
                                  rebuild_prop=_psnr(prop_rebuild, ref)[0],
                                  propagation=_psnr(prop_rebuild, true_rebuild)[0]))
    # Model variants at K_MAIN (and the validated K).
    for vname, props in VARIANTS + [(VALIDATED[0].replace("48", str(max(ks))), VALIDATED[1])]:
        validated = props.get("ValidateClusters", 0)
        model, fit_s, kept, mbytes = _fit(ns, vol, max(ks) if validated else k_main, props)
        entry = dict(variant=vname, K=kept, fit_s=fit_s, bytes=vol.nbytes + mbytes)
        for i, (kind, t) in enumerate(MAPS):
            ref = vol.truth(t)
            pred_p, sec = _predict(ns, vol.CM, model, vol, t, False)
            pred_t, _ = _predict(ns, vol.CM, model, vol, t, True)
            p_prop, ssd = _psnr(pred_p, ref)
            p_true = _psnr(pred_t, ref)[0]
            entry[(kind, t)] = (p_true, p_prop, sec)
            if kind != "training":
                rows.append(_row(vol.name, vol.size, clusters=kept, variant="%s; %s map t=%g" % (vname, kind, t),
                                 generation_s=gen_s, fit_s=fit_s, frame_ms=1e3 * sec + display_ms,
                                 proxy_bytes=entry["bytes"], psnr_db=p_prop, ssd=ssd))
        variants.append(entry)
        log("  %s %-40s K=%-2d fit %.2f s  %s" % (vol.name, vname, kept, fit_s, "  ".join(
            "%s t=%g %.1f/%.1f" % (kind, t, entry[(kind, t)][0], entry[(kind, t)][1]) for kind, t in MAPS)))
        pvs.Delete(model)
    # K sweeps: held-out (inside, outside) PSNR as K grows.
    for vname, props in VARIANTS[:1] + VARIANTS[2:]:
        for K in ks:
            model, fit_s, kept, _ = _fit(ns, vol, K, props)
            res = [_psnr(_predict(ns, vol.CM, model, vol, t, False)[0], vol.truth(t))[0]
                   for kind, t in MAPS if kind != "training"]
            sweep.append(dict(variant=vname, K=K, kept=kept, fit_s=fit_s, inside=res[0], outside=res[1]))
            pvs.Delete(model)
    # Per-interval colour proxies (measured, not a generator option).
    colours = vol.interval_colours(log)
    entry = dict(variant="per-interval colour proxies (3L floats a pixel more, no model)", K=0, fit_s=0.0,
                 bytes=vol.nbytes + 4.0 * 3 * L * vol.size * vol.size)
    for kind, t in MAPS:
        ref = vol.truth(t)
        p_true = _psnr(np.einsum("hwl,hwlc->hwc", vol.arrays[t]["Attenuation"], colours), ref)[0]
        p_prop, ssd = _psnr(np.einsum("hwl,hwlc->hwc", vol.propagated(t), colours), ref)
        entry[(kind, t)] = (p_true, p_prop, 0.0)
        if kind != "training":
            rows.append(_row(vol.name, vol.size, variant="per-interval colour proxies; %s map t=%g" % (kind, t),
                             generation_s=gen_s, frame_ms=display_ms, proxy_bytes=entry["bytes"],
                             psnr_db=p_prop, ssd=ssd,
                             accuracy_of="sum_k a'_k c_k(pixel) at an unseen map vs the generator's Reference (float RGB PSNR)"))
    variants.append(entry)
    return decomposition, variants, sweep, display_ms


def section(results, cfg):
    out = ["## Colour-model variants and the prediction's error (issue 12)", "",
           "Setup: %d^2, L = %d uniform, the fast colour map (colour_model_testing.FAST_COLOR_POINTS), "
           "training maps t = %s of each volume's family, unseen t = 0.75 (inside) and 1.25 (outside); "
           "PSNR (float RGB, peak 1, all pixels) against the generator's Reference with that map. "
           "`true` = from the map's true attenuation (the colour model's error alone), `prop` = from "
           "the attenuation propagated from t = 0 (what prediction does: both errors)." % (
               cfg["cm_size"], L, ", ".join("%g" % t for t in TRAIN_T)), ""]
    for name, (dec, variants, sweep, display_ms) in results.items():
        out += ["### %s" % name, "", "| map | rebuild, true a (dB) | rebuild, propagated a (dB) | propagation alone "
                "(rebuild prop. vs true, dB) |", "|---|---|---|---|"]
        for d in dec:
            out.append("| %s | %.1f | %.1f | %.1f |" % (d["map"], d["rebuild_true"], d["rebuild_prop"], d["propagation"]))
        out += ["", "| variant | K | fit (s) | bytes (MiB) | " + " | ".join(
            "%s t=%g true / prop (dB)" % m for m in MAPS) + " | predict (ms) |", "|---|---|---|---|" + "---|" * len(MAPS) + "---|"]
        for v in variants:
            out.append("| %s | %d | %.3f | %.2f | %s | %.1f |" % (
                v["variant"], v["K"], v["fit_s"], v["bytes"] / 2 ** 20,
                " | ".join("%.1f / %.1f" % v[m][:2] for m in MAPS), 1e3 * v[MAPS[2]][2]))
        out += ["", "| model | K | kept | fit (s) | inside t=0.75 (dB) | outside t=1.25 (dB) |", "|---|---|---|---|---|---|"]
        for s in sweep:
            out.append("| %s | %d | %d | %.3f | %.1f | %.1f |" % (s["variant"], s["K"], s["kept"], s["fit_s"],
                                                               s["inside"], s["outside"]))
        out += ["", "Display frame of the proxies (Reference colouring, turning): %.1f ms." % display_ms, ""]
    return "\n".join(out)


def run(scenes, cfg, rows, out, log):
    import colour_model_testing as CM
    ns = CM.load_plugin()
    results = {}
    for name in scenes:
        vol = Volume(name, cfg, log)
        try:
            results[name] = measure_volume(ns, vol, cfg, rows, log)
        finally:
            vol.delete()
    return section(results, cfg)


if __name__ == "__main__":
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN", ""))
    ap.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA", ""))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--size", type=int, default=0)
    ap.add_argument("--datasets", default="MNI152,Asymmetric Blobs")
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    os.environ["PROXYIMAGES_PLUGIN"] = os.path.abspath(a.plugin)
    if a.data:
        os.environ["PROXYIMAGES_DATA"] = os.path.abspath(a.data)
    import representation_testing as R
    R.setup({"__doc__": "standalone"})
    cfg = dict(cm_size=48, analytic_dims=32, sizes=[48], frames=3) if a.quick else \
        dict(cm_size=256, analytic_dims=96, sizes=[256], frames=3)
    if a.size:
        cfg["cm_size"] = a.size
    rows = []
    text = run([s.strip() for s in a.datasets.split(",")], cfg, rows, a.out, print)
    print(text)
    if a.out:
        os.makedirs(a.out, exist_ok=True)
        with open(os.path.join(a.out, "colour_model_variants.md"), "w") as f:
            f.write(text + "\n")
        import accuracy_report as AR
        AR.write_csv(os.path.join(a.out, "colour_model_variants.csv"), AR.POINT_COLUMNS, rows)
    sys.stdout.flush()
    os._exit(0)
