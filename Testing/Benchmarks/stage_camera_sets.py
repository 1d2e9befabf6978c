"""Report stage "camera sets" (issue 11 item 2): proxy sets of several cameras on MNI152.

For a Ring (and a Sphere) of N views (full: 1, 2, 4, 6, 12, 26; quick: 1, 2, 4) about the scene's
camera, at the report's view size (384 at most) with Overscan 0.1, it measures:
- the generation time of the whole set (one run after a warm-up) and per view;
- the bytes of the set's bundle and per view, at Float/None and at Half/ZIP, against the volume's
  bytes, with the write + read time;
- the error of Half/ZIP: the PSNR of every view's Reference read back against the exact one (the
  worst view), the Float bundles being exact (checked);
- the cost of Overscan: a Ring of 6 with Overscan 0 beside 0.1.
Rows go to points.csv with stage "camera_sets" and the setting in `variant` ("Ring 6 views,
Overscan 0.1"); PSNR of turned views synthesized from sets is the merged synthesis' (the
representation's) to add.

Run as a stage of Testing/Benchmarks/accuracy_vs_time.py (EXTRA_STAGES), or on its own:

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/stage_camera_sets.py \
        --plugin build/lib/ProxyImages/ProxyImages.so --data build/data [--quick] [--out DIR] \
        [--set-size N]
"""
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))

FULL_SETS = [("Ring", 1), ("Ring", 2), ("Ring", 4), ("Ring", 6), ("Ring", 12), ("Ring", 26),
             ("Sphere", 6), ("Sphere", 26)]
QUICK_SETS = [("Ring", 1), ("Ring", 2), ("Ring", 4), ("Sphere", 4)]
OVERSCAN = 0.1
STORAGE = [("Float", "None"), ("Half", "ZIP")]


def _host():
    """accuracy_vs_time (the running report, or imported for a run of this module alone)."""
    main = sys.modules.get("__main__")
    if main is not None and hasattr(main, "point") and hasattr(main, "make_gen"):
        return main
    if HERE not in sys.path:
        sys.path.insert(0, HERE)
    import accuracy_vs_time
    return accuracy_vs_time


def _set_arrays(data):
    """[{name: (H, W, C)}] per view of a fetched set."""
    V = _host().V
    return [V.proxy_arrays(data, v) for v in range(len(V.views_of(data)))]


def _measure_set(host, scene, size, kind, n, overscan, out, log):
    from paraview import servermanager
    from paraview.simple import Delete, OpenDataFile, SaveData

    gen = host.make_gen(scene, size, 16)
    gen.CameraSet = kind
    gen.NumberOfViews = n
    gen.Overscan = overscan
    gen_s, _ = host.BG.time_generation(gen, 1)
    exact = _set_arrays(servermanager.Fetch(gen))
    pixels = sum(a["Opacity"].shape[0] * a["Opacity"].shape[1] for a in exact)
    rows = []
    variant = "%s %d views, Overscan %g" % (kind, n, overscan)
    for prec, comp in STORAGE:
        path = os.path.join(out, "bundles", "camera_set_%s_%d_%s_%s.pxi.exr" % (kind, n, prec, comp))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        t0 = time.perf_counter()
        SaveData(path, proxy=gen, Precision=prec, Compression=comp)
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
        back = _set_arrays(servermanager.Fetch(reader))
        io_s = time.perf_counter() - t0
        nbytes = float(os.path.getsize(path))
        if len(back) != n:
            raise RuntimeError("%s: the bundle read back %d views" % (variant, len(back)))
        worst, ssd = host.AR.PSNR_CAP, 0.0
        for a, b in zip(exact, back):
            if prec == "Float" and not all(np.array_equal(a[k], b[k]) for k in a):
                raise RuntimeError("%s: a Float bundle did not read back exactly" % variant)
            d = a["Reference"][..., :3].astype(np.float64) - b["Reference"][..., :3]
            ssd += float(np.sum(d * d))
            cmp = host.V.compare_images(a["Reference"], b["Reference"])
            p = host.AR.PSNR_CAP if cmp["max"] == 0 else min(cmp["psnr"], host.AR.PSNR_CAP)
            worst = min(worst, p)
        Delete(reader)
        os.remove(path)
        rows.append(host.point(scene, "camera_sets", size, intervals=16, precision=prec,
                               compression=comp, variant=variant, generation_s=gen_s, io_s=io_s,
                               proxy_bytes=nbytes, psnr_db=worst, ssd=ssd,
                               accuracy_of="Reference of every view read back vs exact (worst view)"))
        log("  %s %s/%s: generation %.2f s (%.2f s/view), %d px, bundle %.2f MiB (%.2f MiB/view, "
            "%.3fx the volume), write+read %.2f s, worst view %.1f dB"
            % (variant, prec, comp, gen_s, gen_s / n, pixels, nbytes / 2 ** 20, nbytes / n / 2 ** 20,
               nbytes / scene.volume_bytes, io_s, worst))
    Delete(gen)
    return rows, pixels


def run(scenes, cfg, rows, out, log):
    host = _host()
    scene = scenes.get("MNI152") or next(iter(scenes.values()))
    quick = bool(getattr(host, "ARGS", None) and host.ARGS.quick)
    # The size (384) at most: a Float/None set of 26 views at 512^2 (563^2 with the
    # overscan) is 0.8 GB. PROXYIMAGES_SET_SIZE (or --set-size on its own) overrides.
    size = int(os.environ.get("PROXYIMAGES_SET_SIZE") or min(cfg["view_size"], 384))
    sets = QUICK_SETS if quick else FULL_SETS
    table = []
    for kind, n in sets:
        mine, pixels = _measure_set(host, scene, size, kind, n, OVERSCAN, out, log)
        rows.extend(mine)
        table.append((kind, n, OVERSCAN, pixels, mine))
    # The cost of the overscan itself.
    mine, pixels = _measure_set(host, scene, size, "Ring", 6 if not quick else 2, 0.0, out, log)
    rows.extend(mine)
    table.append(("Ring", 6 if not quick else 2, 0.0, pixels, mine))
    vb = float(scene.volume_bytes)
    lines = [
        "## Camera sets (%s, %s %s, %.2f MiB)" % (scene.name, scene.dims, scene.vtype, vb / 2 ** 20),
        "",
        "Proxy sets of several cameras (the generator's CameraSet): generation time and bundle bytes "
        "per view and per set at %d x %d (every view widened by its Overscan), 16 intervals, one "
        "isovalue, Reference and Attenuation. Bytes are the .pxi.exr bundle of the whole set; the "
        "volume's bytes are its scalar array. Float bundles read back exactly (checked); the Half "
        "column's PSNR is the worst view's Reference read back against the exact one. One generation "
        "run after a warm-up (a loaded machine shares its cores)." % (size, size),
        "",
        "| set | views | Overscan | pixels per view | generation s | s per view | "
        "Float/None MiB per view | Float/None MiB per set | set / volume | "
        "Half/ZIP MiB per view | Half/ZIP MiB per set | set / volume | Half/ZIP PSNR dB (worst view) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for kind, n, over, pixels, mine in table:
        fl, hz = mine[0], mine[1]
        lines.append("| %s | %d | %g | %d | %.2f | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.1f |" % (
            kind, n, over, pixels // n, fl["generation_s"], fl["generation_s"] / n,
            fl["proxy_bytes"] / n / 2 ** 20, fl["proxy_bytes"] / 2 ** 20, fl["proxy_bytes"] / vb,
            hz["proxy_bytes"] / n / 2 ** 20, hz["proxy_bytes"] / 2 ** 20, hz["proxy_bytes"] / vb,
            hz["psnr_db"]))
    lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    # On its own: the report's scenes (MNI152 only), this stage, its section printed.
    if "--set-size" in sys.argv:
        i = sys.argv.index("--set-size")
        os.environ["PROXYIMAGES_SET_SIZE"] = sys.argv[i + 1]
        del sys.argv[i:i + 2]
    if "--datasets" not in sys.argv:
        sys.argv += ["--datasets", "MNI152"]
    host = _host()
    a = host.ARGS
    os.makedirs(a.out, exist_ok=True)
    scenes = {name: host.make_scene(name, a.cfg["analytic_dims"]) for name in a.cfg["datasets"]}
    got = []
    section = run(scenes, a.cfg, got, a.out, host.log)
    print(section)
    sys.stdout.flush()
    os._exit(0)
