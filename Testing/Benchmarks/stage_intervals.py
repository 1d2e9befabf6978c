"""Report stage `intervals` (issue 12): adaptive interval spacing against uniform intervals.

For each volume of the report (MNI152 and the analytic Asymmetric Blobs, their semi-transparent
maps and quickly changing colour maps, see accuracy_vs_time.make_scene) and each L it measures:

- the colour rebuilt from the attenuation proxies with interval-centre colours (sum over intervals
  of the stored Attenuation times the colour map at the interval's centre) against the generator's
  Reference (PSNR, SSD), with the generation time and the proxy bytes, for IntervalSpacing
  Uniform / Equal Count / Equal Attenuation (and Equal Attenuation with a UniformIntervalShare);
- the hidden-range case: proxies made with the scene's map, then a later map that shows a range
  the generating map hides (or nearly hides). Its attenuation is propagated from the stored one
  (the plugin's Mixed propagation, AttenuationPropagation.h, done here in numpy) and rebuilt with
  interval-centre colours, against the generator's Reference under the later map.

Rows go to points.csv with stage "intervals" (recommendable: a setting at the proxies' camera; the
frame time is the generation stage's at the same size, which the spacing cannot change) and
"intervals hidden range" (a prediction for another map, not recommended); `variant` holds the
share and exponent beside the `spacing` column. Called by accuracy_vs_time.py (EXTRA_STAGES) as run(scenes, cfg, rows, out, log);
standalone (same arguments as accuracy_vs_time.py, plus --size N and --intervals 4,8):

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/stage_intervals.py \\
        --plugin build/lib/ProxyImages/ProxyImages.so --data build/data [--quick] [--out DIR]
"""
import math
import os
import sys
import time

import numpy as np

# (spacing, UniformIntervalShare, AttenuationExponent); the generator's defaults are 0.2 and 0.25.
DEFAULT_EA = ("Equal Attenuation", 0.2, 0.25)
DEFAULT_EC = ("Equal Count", 0.2, 0.25)
FULL_SETTINGS = [("Uniform", 0.0, 0.25), ("Equal Count", 0.0, 0.25), DEFAULT_EC,
                 ("Equal Attenuation", 0.0, 1.0), ("Equal Attenuation", 0.0, 1.0 / 3.0),
                 ("Equal Attenuation", 0.0, 0.25), DEFAULT_EA]
QUICK_SETTINGS = [("Uniform", 0.0, 0.25), DEFAULT_EC, DEFAULT_EA]
HIDDEN_SETTINGS = [("Uniform", 0.0, 0.25), DEFAULT_EC, ("Equal Attenuation", 0.0, 0.25), DEFAULT_EA,
                   ("Equal Attenuation", 0.4, 0.25)]
QUICK = dict(size=48, intervals=[4, 8], settings=QUICK_SETTINGS, hidden=QUICK_SETTINGS, hidden_L=8)
FULL = dict(size=256, intervals=[4, 8, 16, 32], settings=FULL_SETTINGS, hidden=HIDDEN_SETTINGS, hidden_L=8)


def variant_of(spacing, share, exponent):
    """The row's `variant`: the setting beside the spacing (which has its own column)."""
    full = label(spacing, share, exponent)
    return full[len(spacing) + 2:] if full.startswith(spacing + ", ") else "equal widths"


def label(spacing, share, exponent):
    if spacing == "Uniform":
        return spacing
    if spacing == "Equal Count":
        return "%s, share %.2f" % (spacing, share)
    return "%s, share %.2f, exponent %.2f" % (spacing, share, exponent)
ACCURACY_OF = "per-interval colour from Attenuation vs generator Reference"
HIDDEN_OF = "per-interval colour from Attenuation propagated to a later map vs generator Reference"


def _modules():
    import accuracy_report as AR
    import bench_generator as BG
    import colour_model_testing as CM
    import proxyimages_testing as T
    return AR, BG, CM, T


def lut_colors(lut, values):
    """The colour map (RGB space) at `values`: (N, 3)."""
    pts = np.asarray(lut.RGBPoints, np.float64).reshape(-1, 4)
    return np.stack([np.interp(values, pts[:, 0], pts[:, c]) for c in (1, 2, 3)], axis=1)


def pwf_table(points, lo, hi, n=1024):
    """Opacity per unit distance of a piecewise function (linear segments, midpoint 0.5,
    sharpness 0 as every map here has) at n values over [lo, hi]."""
    pts = np.asarray(points, np.float64).reshape(-1, 4)
    x = np.linspace(lo, hi, n)
    return x, np.clip(np.interp(x, pts[:, 0], pts[:, 1]), 0.0, 1.0)


def make_gen(scene, size, L, spacing, share=0.2, pwf=None, exponent=0.25):
    _, _, CM, _ = _modules()
    gen = CM.load_plugin()["ProxyImages"](Input=scene.src)
    gen.Scalars = ["POINTS", scene.array]
    gen.CameraModel = "Perspective"
    for k, v in scene.cam.items():
        setattr(gen, k, v)
    gen.ImageSize = [size, size]
    gen.IsoValues = scene.iso  # the generation stage's proxies: comparable bytes and times
    gen.NumberOfIntervals = L
    gen.IntervalSpacing = spacing
    gen.UniformIntervalShare = share
    gen.AttenuationExponent = exponent
    gen.ScalarOpacityFunction = pwf or scene.pwf
    gen.ColorTransferFunction = scene.lut
    gen.ScalarOpacityUnitDistance = scene.unit
    return gen


def rebuild(attenuation, edges, lut):
    """Sum over intervals of attenuation times the colour map at the interval's centre."""
    colours = lut_colors(lut, 0.5 * (edges[:-1] + edges[1:]))
    return attenuation @ colours


def colour_metrics(shown01, truth01):
    AR, _, _, T = _modules()
    d = np.asarray(shown01, np.float64)[..., :3] - np.asarray(truth01, np.float64)[..., :3]
    p = T.psnr(T.quantize(shown01[..., :3]), T.quantize(truth01[..., :3]))
    return min(p, AR.PSNR_CAP), float(np.sum(d * d))


def propagate_mixed(att, edges, old_points, new_points, lo, hi):
    """The plugin's Mixed propagation (Model/Core/AttenuationPropagation.h) of (H, W, L)
    attenuation from the generating map to a new one; intervals the old map leaves transparent
    stay 0 (unknown)."""
    L = len(edges) - 1
    s = np.zeros(L)
    for k in range(L):
        x, o_old = pwf_table(old_points, edges[k], edges[k + 1], 64)
        _, o_new = pwf_table(new_points, edges[k], edges[k + 1], 64)
        sig_old = -np.log(np.maximum(1.0 - o_old, 1e-12)).mean()
        sig_new = -np.log(np.maximum(1.0 - o_new, 1e-12)).mean()
        s[k] = sig_new / sig_old if sig_old > 0 else 0.0
    a = att.astype(np.float64)
    A = np.clip(a.sum(axis=-1, keepdims=True), 0.0, 1.0 - 1e-6)
    tau = np.minimum(-np.log1p(-A), 13.815510557964274)
    with np.errstate(invalid="ignore", divide="ignore"):
        tau_k = np.where(A > 0, tau * a / np.maximum(A, 1e-30), 0.0) * s
        tau_new = tau_k.sum(axis=-1, keepdims=True)
        out = np.where(tau_new > 0, tau_k / np.maximum(tau_new, 1e-30) * (1.0 - np.exp(-tau_new)), 0.0)
    return out


def hidden_map_points(scene):
    """A later map that shows a range the scene's map hides (MNI152: values 40..90, which the
    generating map leaves exactly transparent; blobs: the middle of the range, x in 0.4..0.6,
    where the generating map has only its floor 0.002), added to the scene's map."""
    pts = np.asarray(scene.pwf.Points, np.float64).reshape(-1, 4)
    lo, hi = float(pts[0, 0]), float(pts[-1, 0])
    x = np.linspace(lo, hi, 129)
    base = np.interp(x, pts[:, 0], pts[:, 1])
    if scene.name == "MNI152":
        c, w, peak = 65.0, 18.0, 0.02
    else:
        c, w, peak = lo + 0.5 * (hi - lo), 0.07 * (hi - lo), 0.05
    y = np.clip(base + peak * np.exp(-((x - c) / w) ** 2), 0.0, 1.0)
    out = []
    for xi, yi in zip(x, y):
        out += [float(xi), float(yi), 0.5, 0.0]
    return out, (c - 1.5 * w, c + 1.5 * w)


def measure(scene, size, L, spacing, share, runs=1, exponent=0.25):
    AR, BG, CM, T = _modules()
    from paraview.simple import Delete
    gen = make_gen(scene, size, L, spacing, share, exponent=exponent)
    gen_s, _ = BG.time_generation(gen, runs)
    data, arrays = T.fetch_arrays(gen)
    edges = T.field_array(data, "IntervalEdges")
    p, ssd = colour_metrics(rebuild(arrays["Attenuation"], edges, scene.lut), arrays["Reference"])
    nbytes = float(sum(a.astype(np.float32).nbytes for a in arrays.values()))
    Delete(gen)
    return dict(psnr=p, ssd=ssd, gen_s=gen_s, bytes=nbytes, edges=edges, attenuation=arrays["Attenuation"])


def row(scene, size, L, spacing, variant, m, accuracy_of=ACCURACY_OF, stage="intervals", frame_ms=0.0):
    AR, _, _, _ = _modules()
    r = dict(dataset=scene.name, stage=stage, image_size=size, intervals=L, spacing=spacing,
             clusters=0, training_images=0, angle_deg=0.0, synthesis="none", precision="Float",
             compression="None", effects="none", variant=variant, generation_s=m["gen_s"], fit_s=0.0,
             frame_ms=frame_ms, io_s=0.0, proxy_bytes=m["bytes"], psnr_db=m["psnr"], ssd=m["ssd"],
             depth_corr=-1.0, psnr_vs_paraview_db=-1.0, accuracy_of=accuracy_of)
    for k in AR.NUMERIC_COLUMNS:
        r[k] = float(r[k])
        if not math.isfinite(r[k]):
            raise ValueError("%s intervals: %s is %r" % (scene.name, k, r[k]))
    return r


def hidden_range(scene, size, L, settings, log):
    """Proxies of the scene's map, propagated to the hidden-range map, for each setting."""
    _, _, CM, T = _modules()
    from paraview.simple import CreatePiecewiseFunction, Delete
    new_points, shown = hidden_map_points(scene)
    later = CreatePiecewiseFunction()
    later.Points = new_points
    truth_gen = make_gen(scene, size, L, "Uniform", 0.0, pwf=later)
    _, truth = T.fetch_arrays(truth_gen)
    Delete(truth_gen)
    lo, hi = float(new_points[0]), float(new_points[-4])
    old_points = list(scene.pwf.Points)
    results = []
    for spacing, share, exponent in settings:
        m = measure(scene, size, L, spacing, share, exponent=exponent)
        a_new = propagate_mixed(m["attenuation"], m["edges"], old_points, new_points, lo, hi)
        m["psnr"], m["ssd"] = colour_metrics(rebuild(a_new, m["edges"], scene.lut), truth["Reference"])
        if spacing == "Uniform":
            # Baseline: the generating map's own rebuild, nothing propagated (what the later map
            # adds is simply missing).
            m["unpropagated"] = colour_metrics(rebuild(m["attenuation"], m["edges"], scene.lut),
                                               truth["Reference"])[0]
        inside = int(np.sum((m["edges"] > shown[0]) & (m["edges"] < shown[1])))
        m["inner_edges"] = inside
        results.append((spacing, share, exponent, m))
        log("  %s hidden range [%.3g, %.3g] L=%d %-45s: %d edge(s) inside, propagated rebuild %.1f dB"
            % (scene.name, shown[0], shown[1], L, label(spacing, share, exponent), inside, m["psnr"]))
    Delete(later)
    return shown, results


def frame_time(rows, dataset, size):
    """The proxy frame time the generation stage measured for this dataset and size (the display
    reads Depth and Reference only, so the spacing cannot change it); 0 where that stage did not
    run at this size (standalone runs, which write no table)."""
    fms = sorted(r["frame_ms"] for r in rows
                 if r["stage"] == "generation" and r["dataset"] == dataset and r["image_size"] == size)
    return fms[len(fms) // 2] if fms else 0.0


def run(scenes, cfg, rows, out, log):
    quick = cfg.get("sizes", [256])[0] < 128
    c = dict(QUICK if quick else FULL)
    c.update(cfg.get("intervals_stage", {}))
    size = c["size"]
    md = ["## Adaptive intervals (Uniform, Equal Count, Equal Attenuation)\n",
          "The colour rebuilt from the attenuation proxies with interval-centre colours (sum over "
          "intervals of the stored `Attenuation` times the colour map at the interval's centre) "
          "against the generator's Reference, at %d px, the report's semi-transparent maps and "
          "quickly changing colour maps. Generation time: one timed run after a warm-up (machine "
          "shared: compare within a table). Bytes: all proxy arrays (float32; Depth, Attenuation, "
          "Opacity, Reference, as in the generation stage). Share: "
          "`UniformIntervalShare`; exponent: `AttenuationExponent` (the defaults are share 0.20, "
          "exponent 0.25).\n" % size]
    settings = c["settings"]
    for name, scene in scenes.items():
        table = []
        uniform = {}
        fm = frame_time(rows, name, size)
        for L in c["intervals"]:
            for spacing, share, exponent in settings:
                m = measure(scene, size, L, spacing, share, exponent=exponent)
                variant = label(spacing, share, exponent)
                rows.append(row(scene, size, L, spacing, variant_of(spacing, share, exponent), m, frame_ms=fm))
                if spacing == "Uniform":
                    uniform[L] = m["psnr"]
                table.append([name, str(L), variant, "%.1f" % m["psnr"], "%+.1f" % (m["psnr"] - uniform[L]),
                              "%.3f" % m["gen_s"], "%.2f" % (m["bytes"] / 2 ** 20)])
                log("  %s %d L=%-2d %-45s rebuild %.1f dB (%+.1f vs uniform)  gen %.3f s" % (
                    name, size, L, variant, m["psnr"], m["psnr"] - uniform[L], m["gen_s"]))
        md.append("\n%s:\n\n| dataset | L | spacing | rebuild PSNR dB | vs uniform dB | generation s | MiB |\n"
                  "|---|---:|---|---:|---:|---:|---:|\n" % name)
        md.append("".join("| " + " | ".join(r) + " |\n" for r in table))
    md.append("\n### Hidden range: a later map shows what the generating map hides\n\n"
              "Proxies made with the scene's map at L = %d; a later map adds opacity over a range "
              "the generating map hides (MNI152: values 40..90, exactly transparent there; blobs: "
              "the middle of the range, where the generating map has only its floor 0.002). The "
              "stored attenuation is propagated to the later map (Mixed propagation) and rebuilt "
              "with interval-centre colours, against the generator's Reference under the later "
              "map. 'edges inside': interval edges inside the shown range. 'not propagated': the "
              "uniform proxies' own rebuild against the later map's Reference (the shown range "
              "simply missing), the floor any propagation should beat.\n\n"
              "| dataset | shown range | spacing | edges inside | propagated rebuild PSNR dB |\n"
              "|---|---|---|---:|---:|\n" % c["hidden_L"])
    for name, scene in scenes.items():
        shown, results = hidden_range(scene, size, c["hidden_L"], c["hidden"], log)
        for spacing, share, exponent, m in results:
            variant = "hidden range, %s" % label(spacing, share, exponent)
            rows.append(row(scene, size, c["hidden_L"], spacing,
                            "hidden range, " + variant_of(spacing, share, exponent), m, HIDDEN_OF,
                            stage="intervals hidden range"))
            if "unpropagated" in m:
                md.append("| %s | %.3g..%.3g | not propagated (uniform) | | %.1f |\n" % (
                    name, shown[0], shown[1], m["unpropagated"]))
            md.append("| %s | %.3g..%.3g | %s | %d | %.1f |\n" % (
                name, shown[0], shown[1], variant[len("hidden range, "):], m["inner_edges"], m["psnr"]))
    return "".join(md)


if __name__ == "__main__":
    extra = {}
    argv = []
    it = iter(sys.argv[1:])
    for a in it:
        if a in ("--intervals", "--size"):
            v = next(it)
            extra[a[2:]] = [int(x) for x in v.split(",")] if a == "--intervals" else int(v)
        else:
            argv.append(a)
    sys.argv = [sys.argv[0]] + argv
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import accuracy_vs_time as AV  # parses the common arguments, loads the plugin
    cfg = dict(AV.ARGS.cfg)
    cfg["intervals_stage"] = extra
    scenes = {n: AV.make_scene(n, cfg["analytic_dims"]) for n in cfg["datasets"]}
    rows = []
    t0 = time.perf_counter()
    text = run(scenes, cfg, rows, AV.ARGS.out, AV.log)
    print(text)
    print("[intervals: %.0f s]" % (time.perf_counter() - t0))
    sys.stdout.flush()
    os._exit(0)
