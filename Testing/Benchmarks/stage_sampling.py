"""Report stage: the generator's ray sampling (issue 12).

Pre-integrated segments (Filters/Core/RayIntegrator.h) against the step, and the two attenuation
binnings (AttenuationBinning = Pre-Integrated / Per Sample):

- step against error and time: Nested Shells (the demo's maps and camera) and MNI152, the
  Reference at SampleDistance 1, 1/2, ... against the finest step, with generation time;
- binning: MNI152 seen orthographically along x at the default half-voxel step, and the same
  view with the camera moved back by a quarter voxel (every sample moves by half a step): the
  per-pixel L1 change of Attenuation and of Opacity (means over the pixels); and on every volume
  the colour rebuilt from attenuation (sum over intervals of Attenuation x the colour map at the
  interval's centre) against the Reference, with generation time and bytes.

Run by accuracy_vs_time.py (EXTRA_STAGES) or standalone:

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/stage_sampling.py \
        --plugin build/lib/ProxyImages/ProxyImages.so --data build/data [--quick]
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

BINNINGS = ["Pre-Integrated", "Per Sample"]
# The demo's maps (scripts/demo.py), over the analytic volume's range [0, 0.9].
DEMO_OPACITY = [0.0, 0.0, 0.5, 0.0, 0.30, 0.0, 0.5, 0.0, 0.40, 0.02, 0.5, 0.0, 0.60, 0.02, 0.5, 0.0,
                0.75, 0.35, 0.5, 0.0, 0.85, 0.08, 0.5, 0.0, 1.0, 0.15, 0.5, 0.0]
DEMO_COLOR = [0.0, 0.1, 0.1, 0.3, 0.40, 0.30, 0.55, 0.90, 0.75, 0.95, 0.45, 0.15,
              0.90, 0.95, 0.95, 0.90, 1.0, 1.0, 1.0, 1.0]

QUICK = dict(size=48, shells_dims=32, steps=[1.0, 0.5, 0.25], finest=1.0 / 8, mni_steps=[1.0, 0.5],
             mni_finest=0.25, shift_size=48)
FULL = dict(size=256, shells_dims=128, steps=[1.0, 0.5, 0.25, 0.125, 1.0 / 16, 1.0 / 32],
            finest=1.0 / 64, mni_steps=[1.0, 0.5, 0.25, 0.125], mni_finest=1.0 / 16, shift_size=256)


def _psnr(a, b):
    mse = float(np.mean((np.asarray(a, np.float64) - np.asarray(b, np.float64)) ** 2))
    return 200.0 if mse == 0.0 else 10.0 * math.log10(1.0 / mse)


def _row(dataset, size, variant, **kw):
    import accuracy_report as AR
    r = dict(dataset=dataset, stage="sampling", image_size=size, intervals=16, spacing="Uniform",
             clusters=0, training_images=0, angle_deg=0.0, synthesis="none", precision="Float",
             compression="None", effects="none", variant=variant, generation_s=0.0, fit_s=0.0,
             frame_ms=0.0, io_s=0.0, proxy_bytes=0.0, psnr_db=0.0, ssd=0.0, depth_corr=-1.0,
             psnr_vs_paraview_db=-1.0, accuracy_of="")
    r.update(kw)
    for k in AR.NUMERIC_COLUMNS:
        r[k] = float(r[k])
        if not math.isfinite(r[k]):
            raise ValueError("%s sampling %s: %s is %r" % (dataset, variant, k, r[k]))
    return r


def _generate(ns, src, props):
    """(arrays, field data, seconds) of one generation."""
    import proxyimages_testing as T
    from paraview.simple import Delete
    g = ns["ProxyImages"](Input=src, **props)
    t0 = time.perf_counter()
    g.UpdatePipeline()
    seconds = time.perf_counter() - t0
    data, arrays = T.fetch_arrays(g)
    fields = {}
    fd = data.GetFieldData()
    for name in ("IntervalEdges", "GenerationColorTable", "GenerationTableRange", "AttenuationBinning"):
        a = fd.GetAbstractArray(name)
        if a is None:
            continue
        if a.IsA("vtkStringArray"):
            fields[name] = a.GetValue(0)
        else:
            from vtkmodules.util.numpy_support import vtk_to_numpy
            fields[name] = vtk_to_numpy(a).copy()
    Delete(g)
    return arrays, fields, seconds


def rebuild(arrays, fields):
    """Sum over intervals of Attenuation x the generating colour map at the interval's centre."""
    edges = np.asarray(fields["IntervalEdges"], np.float64)
    table = np.asarray(fields["GenerationColorTable"], np.float64).reshape(-1, 3)
    lo, hi = fields["GenerationTableRange"]
    xs = np.linspace(lo, hi, len(table))
    centres = 0.5 * (edges[:-1] + edges[1:])
    colours = np.stack([np.interp(centres, xs, table[:, c]) for c in range(3)], axis=1)
    return np.tensordot(arrays["Attenuation"].astype(np.float64), colours, axes=([2], [0]))


def _bytes(arrays):
    return float(sum(a.nbytes for a in arrays.values()))


def step_sweep(ns, name, src, props, steps, finest, size, rows, log):
    """Reference and Attenuation at each step against the finest; rows and a markdown table."""
    best, fields, t_best = _generate(ns, src, dict(props, SampleDistance=finest))
    lines = ["| step (voxels) | generation s | Reference PSNR vs step %g (dB) | Attenuation RMS vs step %g |"
             % (finest, finest), "|---|---|---|---|"]
    for ds in steps:
        arrays, _, secs = _generate(ns, src, dict(props, SampleDistance=ds))
        p = _psnr(arrays["Reference"][..., :3], best["Reference"][..., :3])
        att = float(np.sqrt(np.mean((arrays["Attenuation"].astype(np.float64) - best["Attenuation"]) ** 2)))
        log("  %s step %g: %.3f s, Reference %.2f dB from step %g, Attenuation RMS %.2e"
            % (name, ds, secs, p, finest, att))
        rows.append(_row(name, size, "step=%g" % ds, generation_s=secs, proxy_bytes=_bytes(arrays),
                         psnr_db=p, accuracy_of="Reference vs step %g" % finest))
        lines.append("| %g | %.3f | %.2f | %.2e |" % (ds, secs, p, att))
    lines.append("| %g (finest) | %.3f | - | - |" % (finest, t_best))
    return "\n".join(lines)


def shift_test(ns, src, bounds, rng, size, rows, log, unit=1.0):
    """MNI152 along x, camera moved back by a quarter voxel: attenuation change per binning."""
    import colour_model_testing as CM
    c = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])]
    base = dict(CameraModel="Orthographic", CameraFocalPoint=c, CameraViewUp=[0.0, 0.0, 1.0],
                CameraParallelScale=0.55 * max(bounds[3] - bounds[2], bounds[5] - bounds[4]),
                ImageSize=[size, size], IsoValues=[], NumberOfIntervals=16, IntervalRange=[0.0, 255.0],
                ScalarOpacityFunction=CM.opacity_function("MNI152", 0.5, rng, key="sampling-mni"),
                ColorTransferFunction=CM.color_function(rng, key="sampling-lut"),
                ScalarOpacityUnitDistance=unit, SampleDistance=0.0)
    x0 = bounds[0] - 50.0
    lines = ["| binning | Attenuation L1 under the shift (all pixels) | over the head's pixels (their mean opacity) "
             "| Opacity L1 | rebuild PSNR (dB) | generation s | bytes |",
             "|---|---|---|---|---|---|---|"]
    out = {}
    for binning in BINNINGS:
        props = dict(base, AttenuationBinning=binning) if binning else dict(base)  # None: the build's own
        a, fa, sa = _generate(ns, src, dict(props, CameraPosition=[x0, c[1], c[2]]))
        b, _, sb = _generate(ns, src, dict(props, CameraPosition=[x0 - 0.25, c[1], c[2]]))
        per_pixel = np.abs(a["Attenuation"].astype(np.float64) - b["Attenuation"]).sum(axis=2)
        l1 = float(np.mean(per_pixel))
        ol1 = float(np.mean(np.abs(a["Opacity"].astype(np.float64) - b["Opacity"])))
        hit = a["Opacity"][..., 0] > 0.05  # the head's pixels
        l1_hit = float(np.mean(per_pixel[hit])) if hit.any() else 0.0
        op_hit = float(np.mean(a["Opacity"][..., 0][hit])) if hit.any() else 0.0
        reb = _psnr(rebuild(a, fa), a["Reference"][..., :3])
        secs = 0.5 * (sa + sb)
        log("  MNI152 shift, %s: Attenuation L1 %.3e (%.3e over the head's pixels, their mean opacity %.3f), "
            "Opacity L1 %.2e, rebuild %.2f dB, %.3f s" % (binning, l1, l1_hit, op_hit, ol1, reb, secs))
        rows.append(_row("MNI152", size, "binning=%s shift-L1 unit=%g" % (binning, unit), generation_s=secs,
                         proxy_bytes=_bytes(a), psnr_db=reb, ssd=l1,
                         accuracy_of="rebuild vs Reference; ssd column: Attenuation L1 under the half-step shift"))
        lines.append("| %s | %.2e | %.2e (%.2f) | %.2e | %.2f | %.3f | %d |"
                     % (binning, l1, l1_hit, op_hit, ol1, reb, secs, _bytes(a)))
        out[binning] = l1
    return "\n".join(lines), out


def rebuild_table(ns, volumes, size, rows, log):
    lines = ["| volume | binning | rebuild PSNR (dB) | generation s | bytes |", "|---|---|---|---|---|"]
    for name, src, props in volumes:
        for binning in BINNINGS:
            a, f, secs = _generate(ns, src, dict(props, AttenuationBinning=binning))
            reb = _psnr(rebuild(a, f), a["Reference"][..., :3])
            log("  %s rebuild, %s: %.2f dB, %.3f s" % (name, binning, reb, secs))
            rows.append(_row(name, size, "binning=%s" % binning, generation_s=secs, proxy_bytes=_bytes(a),
                             psnr_db=reb, accuracy_of="rebuild vs Reference"))
            lines.append("| %s | %s | %.2f | %.3f | %d |" % (name, binning, reb, secs, _bytes(a)))
    return "\n".join(lines)


def run(scenes, cfg, rows, out, log):
    import colour_model_testing as CM
    import proxyimages_testing as T
    quick = cfg.get("analytic_dims", 96) <= 32
    c = QUICK if quick else FULL
    ns = CM.load_plugin()
    size = c["size"]
    parts = ["## Sampling: pre-integrated segments and attenuation binning",
             "",
             "Generated on this machine (%d cores, load average %.2f at the start of the stage)."
             % (os.cpu_count() or 1, os.getloadavg()[0]),
             ""]
    # Nested Shells with the demo's maps and camera direction.
    from paraview.simple import CreatePiecewiseFunction, GetColorTransferFunction
    src, rng, cam = CM.make_volume("Nested Shells", c["shells_dims"])
    pwf = CreatePiecewiseFunction()
    pwf.Points = DEMO_OPACITY
    lut = GetColorTransferFunction("sampling-demo")
    lut.RGBPoints = DEMO_COLOR
    lut.ColorSpace = "RGB"
    n = c["shells_dims"] - 1.0
    shells = dict(CameraModel="Perspective", CameraPosition=[260.0 * n / 127, 200.0 * n / 127, 240.0 * n / 127],
                  CameraFocalPoint=[0.5 * n] * 3, CameraViewUp=[0.0, 0.0, 1.0], CameraViewAngle=30.0,
                  ImageSize=[size, size], IsoValues=[], NumberOfIntervals=16, ScalarOpacityFunction=pwf,
                  ColorTransferFunction=lut, ScalarOpacityUnitDistance=1.0)
    parts += ["### Step against error and time: Nested Shells %d^3, the demo's maps, %d^2" % (c["shells_dims"], size), "",
              step_sweep(ns, "Nested Shells", src, shells, c["steps"], c["finest"], size, rows, log), ""]
    volumes = [("Nested Shells", src, dict(shells, SampleDistance=0.0))]
    data = os.environ.get("PROXYIMAGES_DATA", "")
    if os.path.exists(os.path.join(data, T.MNI152_FILE)):
        scene = scenes.get("MNI152")
        if scene is not None:
            msrc, image = scene.src, scene.image
        else:
            image = T.read_mni152()
            msrc = T.producer_for(image, "sampling-mni152")
        mrng = image.GetPointData().GetScalars().GetRange()
        mcam = dict(CameraModel="Perspective", ImageSize=[size, size], IsoValues=[], NumberOfIntervals=16,
                    IntervalRange=[0.0, 255.0],
                    ScalarOpacityFunction=CM.opacity_function("MNI152", 0.5, mrng, key="sampling-mni"),
                    ColorTransferFunction=CM.color_function(mrng, key="sampling-lut"),
                    ScalarOpacityUnitDistance=1.0)
        b = image.GetBounds()
        centre = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
        radius = 0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
        dist = radius / math.sin(math.radians(15.0)) * 0.9
        d = np.array([0.45, -0.8, 0.4]) / np.linalg.norm([0.45, -0.8, 0.4])
        mcam.update(CameraPosition=list(np.array(centre) + dist * d), CameraFocalPoint=centre,
                    CameraViewUp=[0.0, 0.0, 1.0], CameraViewAngle=30.0)
        parts += ["### Step against error and time: MNI152 (uint8), %d^2" % size, "",
                  step_sweep(ns, "MNI152", msrc, mcam, c["mni_steps"], c["mni_finest"], size, rows, log), ""]
        for unit in (1.0, 0.1):  # the family's map, and 10x its optical depth (the head ~0.97 opaque)
            table, _ = shift_test(ns, msrc, b, mrng, c["shift_size"], rows, log, unit=unit)
            parts += ["### Attenuation under a half-step shift of the samples: MNI152, orthographic along x, %d^2, "
                      "default step, L = 16 over 0-255, ScalarOpacityUnitDistance %g" % (c["shift_size"], unit),
                      "", table, ""]
        volumes.append(("MNI152", msrc, dict(mcam, SampleDistance=0.0)))
    else:
        parts += ["MNI152 not found in %s: its rows are skipped." % data, ""]
    parts += ["### Colour rebuilt from attenuation (interval centres) against the Reference, default step", "",
              rebuild_table(ns, volumes, size, rows, log), ""]
    return "\n".join(parts)


def _main():
    import argparse
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN", ""))
    p.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA", ""))
    p.add_argument("--quick", action="store_true")
    p.add_argument("--doc", default="", help="write the markdown section here")
    a = p.parse_args()
    os.environ["PROXYIMAGES_PLUGIN"] = os.path.abspath(a.plugin)
    if a.data:
        os.environ["PROXYIMAGES_DATA"] = os.path.abspath(a.data)
    rows = []
    text = run({}, {"analytic_dims": 32 if a.quick else 96}, rows, "", lambda *m: print(*m, flush=True))
    print(text)
    if a.doc:
        with open(a.doc, "w") as f:
            f.write(text + "\n")
    sys.stdout.flush()
    os._exit(0)


if __name__ == "__main__":
    _main()
