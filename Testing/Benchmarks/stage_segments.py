"""Report stage "segments" (issue 11 item 1): depth-resolved proxies, DepthSegments x
MaximumSegments, at the generator's own camera.

For every scene and image size: the generator with DepthSegments Off, and 'Interval Runs' and
'Equal Opacity' with MaximumSegments 4, 8, 16, 32. Per point:
- generation time against Off: every setting warmed up, then timed once per round, 5 rounds (1 in
  quick mode), the median per setting (rounds, so that the machine's load drifts alike for all);
- bytes per view: the bundle (*.pxi.exr) at Float/None and at Half/ZIP, against the volume's bytes;
- reconstruction error at the own camera: the segments composited front to back in slot order
  against the generator's Reference (max |diff| in memory; PSNR after the Half/ZIP round trip);
- the segment-count histogram (mean, share of pixels at S).
Rows: stage "segments", variant "<mode> S=<S>", precision/compression of the bundle.

Standalone: pvpython stage_segments.py --plugin ... --data ... [--quick] [--sizes 256,384]
(it then runs through accuracy_vs_time's scenes).
"""
import os
import time

import numpy as np

MODES = ("Interval Runs", "Equal Opacity")
MAXIMA = (4, 8, 16, 32)
STORAGE = (("Float", "None"), ("Half", "ZIP"))


def composite(color, count):
    h, w, comps = color.shape
    S = comps // 4
    seg = color.reshape(h, w, S, 4).astype(np.float64)
    out = np.zeros((h, w, 4))
    for k in range(S):
        used = (count[..., 0] > k)[..., None]
        out += np.where(used, (1.0 - out[..., 3:4]) * seg[:, :, k, :], 0.0)
    return out


def _sizes(scene, cfg):
    if cfg.get("segment_sizes"):
        return cfg["segment_sizes"]
    quick = cfg["sizes"][0] < 128
    if quick:
        return [cfg["sizes"][0]]
    return [256, 384] if scene.name == "MNI152" else [256]


def _bundle(A, gen, scene, out, tag, prec, comp):
    from paraview.simple import Delete, OpenDataFile, SaveData
    path = os.path.join(out, "bundles", "segments_%s_%s_%s_%s.pxi.exr"
                        % (scene.name.replace(" ", "_"), tag, prec, comp))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    SaveData(path, proxy=gen, Precision=prec, Compression=comp)
    nbytes = float(os.path.getsize(path))
    reader = OpenDataFile(path)
    reader.UpdatePipeline()
    _, back = A.T.fetch_arrays(reader)
    Delete(reader)
    os.remove(path)
    return nbytes, back


def _host():
    """accuracy_vs_time's module: __main__ when it runs this stage, else imported."""
    import sys
    m = sys.modules.get("__main__")
    if m is not None and hasattr(m, "make_gen") and hasattr(m, "point"):
        return m
    import accuracy_vs_time
    return accuracy_vs_time


def run(scenes, cfg, rows, out, log):
    A = _host()
    from paraview.simple import Delete

    table = []
    # Generation time: the median of 5 rounds (1 in quick mode), so that Off and segments compare.
    runs = 1 if cfg["sizes"][0] < 128 else max(5, cfg["gen_runs"])
    for name, scene in scenes.items():
        for size in _sizes(scene, cfg):
            settings = [("Off", 16)] + [(m, S) for m in MODES for S in MAXIMA]
            gens = []
            for mode, S in settings:
                gen = A.make_gen(scene, size)
                gen.DepthSegments = mode
                gen.MaximumSegments = S
                gen.UpdatePipeline()  # warm-up
                gens.append(gen)
            # Timing in rounds over all settings (one run of each per round), so that the load of
            # the machine drifts alike for all of them; the median per setting.
            times = [[] for _ in gens]
            for _ in range(runs):
                for i, gen in enumerate(gens):
                    times[i].append(A.BG.time_generation(gen, 1)[0])
            medians = [float(np.median(t)) for t in times]
            base_s = medians[0]
            for (mode, S), gen, gen_s in zip(settings, gens, medians):
                _, arrays = A.T.fetch_arrays(gen)
                ref = arrays["Reference"].astype(np.float64)
                variant = "Off" if mode == "Off" else "%s S=%d" % (mode, S)
                if mode == "Off":
                    err, hist, mean, full = 0.0, [], 0.0, 0.0
                else:
                    count = arrays["SegmentCount"]
                    err = float(np.max(np.abs(composite(arrays["SegmentColor"], count) - ref)))
                    n = count[..., 0].astype(int)
                    seen = ref[..., 3] > 0
                    hist = np.bincount(n.ravel(), minlength=S + 1).tolist()
                    mean = float(n[seen].mean()) if np.any(seen) else 0.0
                    full = float(np.mean(n[seen] == S)) if np.any(seen) else 0.0
                for prec, comp in STORAGE:
                    nbytes, back = _bundle(A, gen, scene, out, variant.replace(" ", "").replace("=", ""),
                                           prec, comp)
                    if mode == "Off":
                        shown = back["Reference"]
                        what = "Reference read back vs in-memory Reference"
                    else:
                        shown = composite(back["SegmentColor"], back["SegmentCount"])
                        what = "segments composited in slot order (read back) vs in-memory Reference"
                    p, ssd = A.colour_metrics(np.clip(shown, 0, 1), ref)
                    rows.append(A.point(scene, "segments", size, precision=prec, compression=comp,
                                        variant=variant, generation_s=gen_s, proxy_bytes=nbytes,
                                        psnr_db=p, ssd=ssd, accuracy_of=what))
                    table.append((name, size, variant, gen_s, gen_s / base_s, prec, comp, nbytes,
                                  nbytes / scene.volume_bytes, err, p, mean, full))
                    log("  %s %d %-20s gen %.3f s (x%.2f of Off)  %s/%s %.2f MiB = %.3f x volume  "
                        "max|composite-Ref| %.1e  PSNR %.1f dB  mean count %.2f, %.0f%% at S"
                        % (name, size, variant, gen_s, gen_s / base_s, prec, comp, nbytes / 2 ** 20,
                           nbytes / scene.volume_bytes, err, p, mean, 100 * full))
                if hist:
                    log("  %s %d %s: segment-count histogram 0..%d: %s" % (name, size, variant, S, hist))
            for gen in gens:
                Delete(gen)
    lines = ["## Depth segments (DepthSegments x MaximumSegments)", "",
             "At the generator's own camera. Generation time: median of rounds (each setting once per round), against "
             "DepthSegments Off in the same run. Bytes: the bundle file (Float/None and Half/ZIP) "
             "against the volume's bytes. Error: the segments composited front to back in slot "
             "order against the generator's Reference (max |diff| in memory; PSNR of the bundle read "
             "back). Mean count over pixels with matter; share of those pixels that use all S slots.",
             "",
             "| dataset | size | setting | gen s | x Off | storage | MiB | x volume | max err (memory) "
             "| PSNR read back dB | mean count | at S |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for (name, size, variant, gen_s, ratio, prec, comp, nbytes, over, err, p, mean, full) in table:
        lines.append("| %s | %d | %s | %.3f | %.2f | %s/%s | %.2f | %.3f | %.1e | %.1f | %.2f | %.0f%% |"
                     % (name, size, variant, gen_s, ratio, prec, comp, nbytes / 2 ** 20, over, err, p,
                        mean, 100 * full))
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    # Standalone: accuracy_vs_time parses the arguments and loads the plugin on import.
    import sys
    A = _host()
    if A.ARGS.sizes:  # standalone --sizes: these sizes for every scene
        A.ARGS.cfg["segment_sizes"] = A.ARGS.cfg["sizes"]
    scenes = {n: A.make_scene(n, A.ARGS.cfg["analytic_dims"]) for n in A.ARGS.cfg["datasets"]}
    rows = []
    t0 = time.perf_counter()
    text = run(scenes, A.ARGS.cfg, rows, A.ARGS.out, A.log)
    os.makedirs(A.ARGS.out, exist_ok=True)
    with open(os.path.join(A.ARGS.out, "stage_segments.md"), "w") as f:
        f.write(text)
    A.log(text)
    A.log("[segments: %.0f s]" % (time.perf_counter() - t0))
    sys.stdout.flush()
    os._exit(0)
