"""Accuracy against time (issue 6): one run that measures the whole trade-off and writes the report.

Run through scripts/bench.sh (builds, fetches MNI152, runs this under pvpython in Xvfb), or:

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/accuracy_vs_time.py \
        --plugin build/lib/ProxyImages/ProxyImages.so --data build/data [--quick] [--out DIR]

For MNI152 and an analytic volume it sweeps, recording per point generation time, fit time, frame
time, proxy bytes and accuracy against ground truth (see accuracy_report.POINT_COLUMNS):

- generation: image size x intervals L x uniform / equal-count spacing; also the Reference against
  ParaView's own volume rendering of the same view and size;
- rotation: 0..60 degrees, layer-based against volumetric synthesis (ground truth: the generator at
  the rotated camera);
- storage: Float / Half / DWAA bundles written and read back;
- effects: relighting, ambient occlusion, enhancement on and off;
- colour model: clusters K x training images (skipped, with a note, where the ColorModel and
  PredictColors proxies are not in the plugin);
- cost scaling: the volume resampled 1x, 2x, 4x per axis, proxy frame against ParaView frame.

Quick mode (CI): tiny sizes and few points. Full mode: the issue's sweep. The tables go to --out
(CSV + meta.json), the report (markdown + plots) to --doc / --images (full mode default:
Documentation/accuracy-vs-time.md, Documentation/images/, tables copied to
Documentation/accuracy-vs-time/ for `scripts/bench.sh --recommend`).
"""
import argparse
import json
import math
import os
import shutil
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("PROXYIMAGES_SOURCE") or os.path.abspath(os.path.join(HERE, "..", ".."))
for p in (HERE, os.path.join(SOURCE, "Testing", "Python"), os.path.join(SOURCE, "Python")):
    if p not in sys.path:
        sys.path.insert(0, p)

import accuracy_report as AR  # noqa: E402

QUICK = dict(
    datasets=["Asymmetric Blobs", "MNI152"], analytic_dims=32,
    sizes=[48, 64], intervals=[4, 16], spacings=["Uniform", "Equal Count"], gen_runs=1,
    view_size=64, angles=[0, 15, 30], frames=3, vr_frames=2,
    storage=[("Float", "None"), ("Half", "ZIP"), ("Half", "DWAA")],
    effects=["plain", "all"],
    cm_size=48, clusters=[1, 8], training=[1, 2],
    scaling_dataset="Asymmetric Blobs", scaling_base=24, scaling_factors=[1, 2, 4], scaling_size=64,
)
FULL = dict(
    datasets=["Asymmetric Blobs", "MNI152"], analytic_dims=96,
    sizes=[256, 512, 1024], intervals=[4, 8, 16, 32], spacings=["Uniform", "Equal Count"], gen_runs=1,
    view_size=512, angles=[0, 15, 30, 45, 60], frames=3, vr_frames=3,
    storage=[("Float", "None"), ("Float", "ZIP"), ("Half", "ZIP"), ("Half", "DWAA"), ("Float", "DWAA")],
    effects=["plain", "lighting", "AO", "enhancement", "all"],
    cm_size=256, clusters=[1, 8, 24, 48], training=[1, 2, 3, 4],
    scaling_dataset="MNI152", scaling_base=None, scaling_factors=[1, 2, 4], scaling_size=256,
)
EFFECTS = {"plain": {}, "lighting": {"Relighting": 1}, "AO": {"AmbientOcclusion": 1},
           "enhancement": {"Enhancement": 1},
           "all": {"Relighting": 1, "AmbientOcclusion": 1, "Enhancement": 1}}
EFFECTS_OFF = {"Relighting": 0, "AmbientOcclusion": 0, "Enhancement": 0}
TRAINING_T = [0.0, 1.0, 0.25, 0.75]  # opacity-map family parameters of the training proxies
TARGET_T = 0.5  # the held-out map the colour model predicts
NA = -1.0  # "not applicable" in numeric columns (CSV cells hold no NaN)
# Further report stages, each a module in Testing/Benchmarks with
#   run(scenes, cfg, rows, out, log) -> markdown text of its own report section
# (rows: points.csv rows it adds, with the `variant` column naming its setting; `cfg` is QUICK or
# FULL, `scenes` the datasets made above). A stage that raises is reported and fails the run.
EXTRA_STAGES = ["stage_sampling", "stage_intervals", "stage_colour_model_variants", "stage_segments",
                "stage_camera_sets", "stage_turned_views", "stage_distortion", "stage_synthesis_speed",
                "stage_set_layers", "stage_set_speed"]


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN", ""))
    p.add_argument("--data", default=os.environ.get("PROXYIMAGES_DATA", ""))
    p.add_argument("--quick", action="store_true", help="tiny sizes, few points (CI smoke test)")
    p.add_argument("--out", default="", help="tables (default <build>/benchmarks/accuracy-vs-time)")
    p.add_argument("--doc", default="", help="markdown report")
    p.add_argument("--images", default="", help="plot directory")
    p.add_argument("--sizes", default="", help="override the image sizes, e.g. 256,512")
    p.add_argument("--datasets", default="", help="override, e.g. 'MNI152'")
    p.add_argument("--scaling-factors", default="", help="override, e.g. 1,2")
    p.add_argument("--check", action="store_true", help="check the report is well formed at the end")
    a = p.parse_args()
    if not a.plugin:
        raise SystemExit("--plugin (or PROXYIMAGES_PLUGIN) is required")
    a.plugin = os.path.abspath(a.plugin)
    build = os.path.abspath(os.path.join(os.path.dirname(a.plugin), "..", ".."))
    if not a.data:
        a.data = os.path.join(build, "data")
    if a.data.endswith(".nii"):
        a.data = os.path.dirname(a.data)
    os.environ["PROXYIMAGES_PLUGIN"] = a.plugin
    os.environ["PROXYIMAGES_DATA"] = os.path.abspath(a.data)
    os.environ.setdefault("PROXYIMAGES_SOURCE", SOURCE)
    a.cfg = dict(QUICK if a.quick else FULL)
    if a.sizes:
        a.cfg["sizes"] = [int(s) for s in a.sizes.split(",")]
    if a.datasets:
        a.cfg["datasets"] = [s.strip() for s in a.datasets.split(",")]
    if a.scaling_factors:
        a.cfg["scaling_factors"] = [int(s) for s in a.scaling_factors.split(",")]
    a.out = os.path.abspath(a.out or os.path.join(build, "benchmarks", "accuracy-vs-time"))
    if a.quick:
        a.doc = a.doc or os.path.join(a.out, "accuracy-vs-time.md")
        a.images = a.images or os.path.join(a.out, "images")
    else:
        a.doc = a.doc or os.path.join(SOURCE, "Documentation", "accuracy-vs-time.md")
        a.images = a.images or os.path.join(SOURCE, "Documentation", "images")
    return a


ARGS = parse_args()

import proxyimages_testing as T  # noqa: E402
import representation_testing as R  # noqa: E402
import colour_model_testing as CM  # noqa: E402
import bench_generator as BG  # noqa: E402
import proxyimages_views as V  # noqa: E402
from paraview.simple import Delete, OpenDataFile, Render, SaveData  # noqa: E402

R.setup(globals())
NS = CM.load_plugin()  # the plugin's proxies for the helpers that take them from there


def log(*a):
    print(*a)
    sys.stdout.flush()


# ---------------------------------------------------------------------------------------------
# Scenes: a volume, its maps, one isovalue and a camera

class Scene:
    pass


def lut_colors(lut, values):
    """The colour transfer function (RGB space, as set here) at `values`: (N, 3)."""
    pts = np.asarray(lut.RGBPoints, np.float64).reshape(-1, 4)
    return np.stack([np.interp(values, pts[:, 0], pts[:, c]) for c in (1, 2, 3)], axis=1)


def run_standalone(run):
    """A report stage run by itself (its module's __main__): its section for the command line's
    datasets, printed, then the process ends (os._exit: ParaView 5.11 fails at interpreter exit
    after rendering)."""
    scenes = {n: make_scene(n, ARGS.cfg["analytic_dims"]) for n in ARGS.cfg["datasets"]}
    print(run(scenes, ARGS.cfg, [], ARGS.out, log))
    sys.stdout.flush()
    os._exit(0)


def make_scene(name, dims):
    s = Scene()
    s.name = name
    if name == "MNI152":
        s.image = T.read_mni152()
        s.src = T.producer_for(s.image, "MNI152")
        s.array = s.image.GetPointData().GetScalars().GetName()
        s.lut, s.pwf = BG.set_maps("AccMNI")
        s.iso = [BG.ISOVALUE]
        cam = BG.frame_camera(BG.head_bounds(s.src))
    else:
        src, rng, cam = CM.make_volume(name, dims)
        s.src = src
        s.image = src.GetClientSideObject().GetOutputDataObject(0)
        s.array = s.image.GetPointData().GetScalars().GetName()
        s.lut = CM.color_function(rng, key="acc-lut-" + name)
        s.pwf = CM.opacity_function(name, 0.5, rng, key="acc-pwf-" + name)
        s.iso = [rng[0] + 0.25 * (rng[1] - rng[0])]
    s.cam = cam
    s.unit = BG.UNIT_DISTANCE
    s.pos, s.fp, s.up = cam["CameraPosition"], cam["CameraFocalPoint"], cam["CameraViewUp"]
    s.angle = cam["CameraViewAngle"]
    b = s.image.GetBounds()
    s.extent = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    sc = s.image.GetPointData().GetScalars()
    s.volume_bytes = sc.GetNumberOfValues() * sc.GetDataTypeSize()
    s.dims = "x".join(str(d) for d in s.image.GetDimensions())
    s.vtype = sc.GetDataTypeAsString()
    return s


def make_gen(scene, size, L=16, spacing="Uniform", pos=None, src=None, iso=None):
    gen = NS["ProxyImages"](Input=src or scene.src)
    gen.Scalars = ["POINTS", scene.array]
    gen.CameraModel = "Perspective"
    for k, v in scene.cam.items():
        setattr(gen, k, v)
    if pos is not None:
        gen.CameraPosition = list(pos)
    gen.ImageSize = [size, size]
    gen.IsoValues = scene.iso if iso is None else iso
    gen.NumberOfIntervals = L
    gen.IntervalSpacing = spacing
    gen.ScalarOpacityFunction = scene.pwf
    gen.ColorTransferFunction = scene.lut
    gen.ScalarOpacityUnitDistance = scene.unit
    return gen


def proxy_bytes(arrays):
    return float(sum(a.astype(np.float32).nbytes for a in arrays.values()))


def turning(view, scene, base_angle=0.0):
    """A camera step: 1 degree more each frame (view synthesis reruns every frame)."""
    def step(i):
        R.set_camera(view, R.rotate_about(scene.pos, scene.fp, scene.up, base_angle + 0.5 * (i + 2)),
                     scene.fp, scene.up, scene.angle)
    return step


def proxy_view(scene, gen, size):
    view = R.make_view(size, size)
    d = R.show_proxy(gen, view)
    d.ProxyColoring = "Reference"
    R.set_camera(view, scene.pos, scene.fp, scene.up, scene.angle)
    return view, d


def colour_metrics(shown01, truth01):
    """PSNR (OpenImageIO, 8-bit levels of both) and SSD (float, [0,1]) of two RGB images."""
    d = np.asarray(shown01, np.float64)[..., :3] - np.asarray(truth01, np.float64)[..., :3]
    ssd = float(np.sum(d * d))
    p = T.psnr(T.quantize(shown01[..., :3]), T.quantize(truth01[..., :3]))
    return min(p, AR.PSNR_CAP), ssd


def point(scene, stage, size, **kw):
    r = dict(dataset=scene.name, stage=stage, image_size=size, intervals=16, spacing="Uniform",
             clusters=0, training_images=0, angle_deg=0.0, synthesis="none", precision="Float",
             compression="None", effects="none", variant="", generation_s=0.0, fit_s=0.0, frame_ms=0.0, io_s=0.0,
             proxy_bytes=0.0, psnr_db=0.0, ssd=0.0, depth_corr=NA, psnr_vs_paraview_db=NA,
             accuracy_of="")
    r.update(kw)
    for k in AR.NUMERIC_COLUMNS:
        r[k] = float(r[k])
        if not math.isfinite(r[k]):
            raise ValueError("%s %s: %s is %r" % (scene.name, stage, k, r[k]))
    return r


# ---------------------------------------------------------------------------------------------
# Stages

def stage_generation(scene, cfg, rows):
    for size in cfg["sizes"]:
        keep = {}
        vr_s, _, drawn, lit = BG.time_volume_rendering(scene.src, scene.cam, size, cfg["vr_frames"],
                                                       scene.lut, scene.pwf, scene.array, keep=keep)
        pv = keep["image"].astype(np.float64)
        log("  %s %d: ParaView VR %.1f ms (%d frames drawn, %.0f%% lit)" % (scene.name, size, 1e3 * vr_s,
                                                                           drawn, 100 * lit))
        view = R.make_view(size, size)
        fm = None
        for L in cfg["intervals"]:
            for spacing in cfg["spacings"]:
                gen = make_gen(scene, size, L, spacing)
                gen_s, _ = BG.time_generation(gen, cfg["gen_runs"])
                data, arrays = T.fetch_arrays(gen)
                ref = arrays["Reference"]
                edges = T.field_array(data, "IntervalEdges")
                colours = lut_colors(scene.lut, 0.5 * (edges[:-1] + edges[1:]))  # (L, 3)
                approx = arrays["Attenuation"] @ colours
                p, ssd = colour_metrics(approx, ref)
                p_pv = min(T.psnr(T.quantize(ref[..., :3]), pv), AR.PSNR_CAP)
                # The display reads Depth and Reference only, so L and the spacing cannot change
                # its frame time: measured for every point at the smallest size, once per size above.
                if fm is None or size == cfg["sizes"][0]:
                    d = R.show_proxy(gen, view)
                    d.ProxyColoring = "Reference"
                    R.set_camera(view, scene.pos, scene.fp, scene.up, scene.angle)
                    fm = R.median_frame_ms(view, cfg["frames"], turning(view, scene))
                    Delete(d)
                rows.append(point(scene, "generation", size, intervals=L, spacing=spacing,
                                  generation_s=gen_s, frame_ms=fm, proxy_bytes=proxy_bytes(arrays),
                                  psnr_db=p, ssd=ssd, depth_corr=1.0, psnr_vs_paraview_db=p_pv,
                                  accuracy_of="per-interval colour from Attenuation vs generator Reference"))
                log("  %s %4d L=%-2d %-11s gen %.3f s  frame %.1f ms  interval-colour %.1f dB  Reference vs "
                    "ParaView %.1f dB" % (scene.name, size, L, spacing, gen_s, fm, p, p_pv))
                Delete(gen)
        Delete(view)


def stage_rotation(scene, cfg, rows):
    size = cfg["view_size"]
    gen = make_gen(scene, size)
    gen_s, _ = BG.time_generation(gen, 1)
    _, arrays = T.fetch_arrays(gen)
    nbytes = proxy_bytes(arrays)
    view, d = proxy_view(scene, gen, size)
    dist = float(np.linalg.norm(np.subtract(scene.pos, scene.fp)))
    lo, hi = dist - scene.extent, dist + scene.extent
    for angle in cfg["angles"]:
        rpos = R.rotate_about(scene.pos, scene.fp, scene.up, angle)
        truth_gen = make_gen(scene, size, pos=rpos)
        _, truth = T.fetch_arrays(truth_gen)
        Delete(truth_gen)
        tdepth = R.front_depth(truth["Depth"])
        for synth, flag in [("layers", 0), ("volumetric", 1)]:
            d.VolumeSynthesis = flag
            R.set_camera(view, rpos, scene.fp, scene.up, scene.angle)
            depth = R.capture_depth(view, d, lo, hi)
            R.set_camera(view, rpos, scene.fp, scene.up, scene.angle)
            shown = T.capture_view(view) / 255.0
            p, ssd = colour_metrics(shown, truth["Reference"])
            corr, n = R.correlation(depth, tdepth)
            if not math.isfinite(corr):
                corr = 0.0
            fm = R.median_frame_ms(view, cfg["frames"], turning(view, scene, angle))
            rows.append(point(scene, "rotation", size, angle_deg=angle, synthesis=synth,
                              generation_s=gen_s, frame_ms=fm, proxy_bytes=nbytes, psnr_db=p, ssd=ssd,
                              depth_corr=corr,
                              accuracy_of="shown Reference colouring vs generator at the rotated camera"))
            log("  %s rotation %2d deg %-10s frame %.1f ms  PSNR %.1f dB  depth corr %.4f (%d px)"
                % (scene.name, angle, synth, fm, p, corr, n))
    d.VolumeSynthesis = 1
    Delete(d)
    Delete(view)
    Delete(gen)


def stage_storage(scene, cfg, rows, storage_rows, out):
    size = cfg["view_size"]
    L = 16
    gen = make_gen(scene, size, L)
    gen_s, _ = BG.time_generation(gen, 1)
    _, exact = T.fetch_arrays(gen)
    edepth = R.front_depth(exact["Depth"])
    for prec, comp in cfg["storage"]:
        path = os.path.join(out, "bundles", "%s_%s_%s.pxi.exr" % (scene.name.replace(" ", "_"), prec, comp))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        t0 = time.perf_counter()
        SaveData(path, proxy=gen, Precision=prec, Compression=comp)
        t1 = time.perf_counter()
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
        _, back = T.fetch_arrays(reader)
        io_s = time.perf_counter() - t0
        cmp = V.compare_images(exact["Reference"], back["Reference"])
        p = AR.PSNR_CAP if cmp["max"] == 0 else min(cmp["psnr"], AR.PSNR_CAP)
        corr, _ = R.correlation(R.front_depth(back["Depth"]), edepth)
        view, d = proxy_view(scene, reader, size)
        fm = R.median_frame_ms(view, cfg["frames"], turning(view, scene))
        Delete(d)
        Delete(view)
        Delete(reader)
        nbytes = float(os.path.getsize(path))
        rows.append(point(scene, "storage", size, intervals=L, precision=prec, compression=comp,
                          generation_s=gen_s, frame_ms=fm, io_s=io_s, proxy_bytes=nbytes, psnr_db=p,
                          depth_corr=corr if math.isfinite(corr) else 0.0,
                          ssd=float(np.sum((exact["Reference"][..., :3] - back["Reference"][..., :3]) ** 2)),
                          accuracy_of="Reference read back vs exact in-memory Reference"))
        storage_rows.append(dict(dataset=scene.name, volume_dims=scene.dims, volume_type=scene.vtype,
                                 volume_bytes=float(scene.volume_bytes), image_size=size, intervals=L,
                                 layers=len(scene.iso), precision=prec, compression=comp,
                                 proxy_bytes=nbytes, proxy_over_volume=nbytes / scene.volume_bytes,
                                 psnr_db=p))
        log("  %s storage %-5s %-4s %.2f MiB (volume %.2f MiB)  write %.2f s, write+read %.2f s  PSNR %.1f dB"
            % (scene.name, prec, comp, nbytes / 2 ** 20, scene.volume_bytes / 2 ** 20, t1 - t0, io_s, p))
        os.remove(path)
    Delete(gen)


def stage_effects(scene, cfg, rows):
    size = cfg["view_size"]
    gen = make_gen(scene, size)
    gen_s, _ = BG.time_generation(gen, 1)
    _, arrays = T.fetch_arrays(gen)
    view, d = proxy_view(scene, gen, size)
    d.Specular = 0.3
    for name in cfg["effects"]:
        for k, v in list(EFFECTS_OFF.items()) + list(EFFECTS[name].items()):
            setattr(d, k, v)
        R.set_camera(view, scene.pos, scene.fp, scene.up, scene.angle)
        shown = T.capture_view(view) / 255.0
        p, ssd = colour_metrics(shown, arrays["Reference"])
        fm = R.median_frame_ms(view, cfg["frames"], turning(view, scene))
        rows.append(point(scene, "effects", size, effects=name, generation_s=gen_s, frame_ms=fm,
                          proxy_bytes=proxy_bytes(arrays), psnr_db=p, ssd=ssd,
                          accuracy_of="shown image with the effect vs the unshaded Reference"))
        log("  %s effects %-12s frame %.1f ms  vs unshaded %.1f dB" % (scene.name, name, fm, p))
    Delete(d)
    Delete(view)
    Delete(gen)


def colour_model_available():
    return "ColorModel" in NS and "PredictColors" in NS


def stage_colour_model(scene, cfg, rows):
    if os.environ.get("PROXYIMAGES_BENCH_FAIL_STAGE") == "colour model":
        raise RuntimeError("forced failure (PROXYIMAGES_BENCH_FAIL_STAGE, a test of the smoke test)")
    size, L = cfg["cm_size"], 16
    src, rng, cam = CM.make_volume(scene.name, cfg["analytic_dims"])
    gens, gen_times, nbytes = [], [], []
    for t in TRAINING_T[:max(cfg["training"])]:
        t0 = time.perf_counter()
        g = CM.generate(src, scene.name, t, rng, cam, size, intervals=L)
        gen_times.append(time.perf_counter() - t0)
        gens.append(g)
        nbytes.append(proxy_bytes(T.fetch_arrays(g)[1]))
    truth_gen = CM.generate(src, scene.name, TARGET_T, rng, cam, size, intervals=L)
    truth = CM.reference(truth_gen)
    # The display frame at this size (the first training proxies, Reference colouring, turning).
    cam_scene = Scene()
    cam_scene.pos, cam_scene.fp, cam_scene.up = cam["CameraPosition"], cam["CameraFocalPoint"], cam["CameraViewUp"]
    cam_scene.angle = cam["CameraViewAngle"]
    view, d = proxy_view(cam_scene, gens[0], size)
    display_ms = R.median_frame_ms(view, cfg["frames"], turning(view, cam_scene))
    Delete(d)
    Delete(view)
    for n in cfg["training"]:
        for K in cfg["clusters"]:
            model = NS["ColorModel"](Input=gens[:n], NumberOfClusters=K)
            t0 = time.perf_counter()
            model.UpdatePipeline()
            fit_s = time.perf_counter() - t0
            pred, core_s, wall_s, clamped = CM.predict(model, scene.name, TARGET_T, rng)
            ssd, _ = CM.metrics(pred, truth)
            p, _ = colour_metrics(np.clip(pred[..., :3], 0, 1), truth)
            Delete(model)
            rows.append(point(scene, "colour model", size, intervals=L, clusters=K, training_images=n,
                              generation_s=sum(gen_times[:n]), fit_s=fit_s,
                              frame_ms=1e3 * core_s + display_ms,
                              proxy_bytes=sum(nbytes[:n]), psnr_db=p, ssd=ssd,
                              accuracy_of="PredictColors at a held-out map vs generator Reference with it"))
            log("  %s colour model K=%-2d T=%d  fit %.2f s  predict %.1f ms (+ frame %.1f ms)  PSNR %.1f dB"
                "  SSD %.4g  clamped %.3f" % (scene.name, K, n, fit_s, 1e3 * core_s, display_ms, p, ssd, clamped))
    for g in gens + [truth_gen]:
        Delete(g)
    if scene.name != "MNI152":
        Delete(src)


def stage_scaling(scene, cfg, rows):
    from vtkmodules.vtkImagingCore import vtkImageResample
    size = cfg["scaling_size"]
    base = scene.image
    if cfg.get("scaling_base"):  # a smaller analytic base volume for the quick mode
        src, _, _ = CM.make_volume(scene.name, cfg["scaling_base"])
        base = src.GetClientSideObject().GetOutputDataObject(0)
    for f in cfg["scaling_factors"]:
        if f == 1:
            img = base
        else:
            rs = vtkImageResample()
            rs.SetInputData(base)
            for axis in range(3):
                rs.SetAxisMagnificationFactor(axis, float(f))
            rs.Update()
            img = rs.GetOutput()
            img.GetPointData().GetScalars().SetName(scene.array)  # the resampler renames it
        prod = T.producer_for(img, "%s-x%d" % (scene.name, f))
        vr_s, _, drawn, lit = BG.time_volume_rendering(prod, scene.cam, size, cfg["vr_frames"], scene.lut,
                                                       scene.pwf, scene.array)
        gen = make_gen(scene, size, src=prod)
        gen_s, _ = BG.time_generation(gen, 1)
        _, arrays = T.fetch_arrays(gen)
        view, d = proxy_view(scene, gen, size)
        fm = R.median_frame_ms(view, cfg["frames"], turning(view, scene))
        Delete(d)
        Delete(view)
        Delete(gen)
        sc = img.GetPointData().GetScalars()
        rows.append(dict(dataset=scene.name, factor=float(f),
                         dims="x".join(str(x) for x in img.GetDimensions()),
                         voxels=float(img.GetNumberOfPoints()),
                         volume_bytes=float(sc.GetNumberOfValues() * sc.GetDataTypeSize()),
                         image_size=size, generation_s=gen_s, proxy_frame_ms=fm,
                         paraview_frame_ms=1e3 * vr_s, proxy_bytes=proxy_bytes(arrays)))
        log("  %s scaling %dx (%s): generation %.2f s  proxy frame %.1f ms  ParaView frame %.1f ms "
            "(%d drawn, %.0f%% lit)" % (scene.name, f, rows[-1]["dims"], gen_s, fm, 1e3 * vr_s, drawn, 100 * lit))
        Delete(prod)
        del img


# ---------------------------------------------------------------------------------------------

def main():
    a = ARGS
    cfg = a.cfg
    t_start = time.perf_counter()
    load_start = "%.2f, %.2f, %.2f" % os.getloadavg()
    info = BG.machine_info()
    os.makedirs(a.out, exist_ok=True)
    log("# Accuracy against time (%s mode)" % ("quick" if a.quick else "full"))
    log("machine: %d cores, %s; SMP %s; date %s; commit %s; load average %s" % (
        info["nproc"], info["cpu"], info["smp"], info["date"], info["commit"], load_start))
    rows, storage_rows, scaling_rows = [], [], []
    notes = []
    scenes = {}
    for name in cfg["datasets"]:
        if name == "MNI152" and not os.path.exists(os.path.join(os.environ["PROXYIMAGES_DATA"], T.MNI152_FILE)):
            if a.check:  # the smoke test must not pass without the real data
                raise SystemExit("accuracy_vs_time: MNI152 missing: %s not found in %s (scripts/fetch-data.sh)"
                                 % (T.MNI152_FILE, os.environ["PROXYIMAGES_DATA"]))
            notes.append("MNI152 skipped: %s not found (scripts/fetch-data.sh)" % T.MNI152_FILE)
            continue
        scenes[name] = make_scene(name, cfg["analytic_dims"])
    cm_note = ""
    failed = []  # stages that raised: the run still writes its report, then exits non-zero
    for name, scene in scenes.items():
        log("\n## %s (%s %s, %.2f MiB)" % (name, scene.dims, scene.vtype, scene.volume_bytes / 2 ** 20))
        for stage in ("generation", "rotation", "storage", "effects"):
            t0 = time.perf_counter()
            if stage == "storage":
                stage_storage(scene, cfg, rows, storage_rows, a.out)
            else:
                globals()["stage_" + stage](scene, cfg, rows)
            log("  [%s: %.0f s]" % (stage, time.perf_counter() - t0))
    # The colour-model stage last: it needs the ColorModel / PredictColors proxies (issue 4).
    if colour_model_available():
        for name, scene in scenes.items():
            t0 = time.perf_counter()
            try:
                stage_colour_model(scene, cfg, rows)
            except Exception as e:  # report, do not lose the rest of the run, but fail at the end
                cm_note = cm_note + "colour-model stage failed on %s: %s. " % (name, e)
                log("  colour model failed on %s: %s" % (name, e))
                failed.append("colour model on %s: %s" % (name, e))
            log("  [colour model %s: %.0f s]" % (name, time.perf_counter() - t0))
    else:
        cm_note = ("colour-model stage skipped: the plugin has no ColorModel / PredictColors proxies "
                   "(issue 4 not built in)")
        log(cm_note)
        failed.append(cm_note)
    if cm_note:
        notes.append(cm_note)
    extra_sections = []
    for module_name in EXTRA_STAGES:
        t0 = time.perf_counter()
        log("\n## stage %s" % module_name)
        try:
            module = __import__(module_name)
            extra_sections.append(module.run(scenes, cfg, rows, a.out, log))
        except Exception as e:  # report, keep the rest of the run, fail at the end
            log("  stage %s failed: %s" % (module_name, e))
            failed.append("%s: %s" % (module_name, e))
        log("  [%s: %.0f s]" % (module_name, time.perf_counter() - t0))
    if cfg["scaling_dataset"] in scenes:
        t0 = time.perf_counter()
        log("\n## cost scaling (%s)" % cfg["scaling_dataset"])
        stage_scaling(scenes[cfg["scaling_dataset"]], cfg, scaling_rows)
        log("  [scaling: %.0f s]" % (time.perf_counter() - t0))

    AR.write_csv(os.path.join(a.out, "points.csv"), AR.POINT_COLUMNS, rows)
    AR.write_csv(os.path.join(a.out, "scaling.csv"), AR.SCALING_COLUMNS, scaling_rows)
    AR.write_csv(os.path.join(a.out, "storage.csv"), AR.STORAGE_COLUMNS, storage_rows)
    tables_where = a.out
    if not a.quick:
        tables = os.path.join(SOURCE, "Documentation", "accuracy-vs-time")
        os.makedirs(tables, exist_ok=True)
        for n in ("points.csv", "scaling.csv", "storage.csv"):
            shutil.copy(os.path.join(a.out, n), os.path.join(tables, n))
        tables_where = "`Documentation/accuracy-vs-time/` (copied from the run's output directory)"
    detail = ("datasets %s; sizes %s; L %s; %s; rotation at %d px, angles %s; colour model at %d px, K %s, "
              "training images %s; scaling %s at %d px" % (
                  ", ".join(scenes), cfg["sizes"], cfg["intervals"], " / ".join(cfg["spacings"]),
                  cfg["view_size"], cfg["angles"], cfg["cm_size"], cfg["clusters"], cfg["training"],
                  cfg["scaling_factors"], cfg["scaling_size"]))
    method = (
        "- Volumes: the MNI152 2009a T1 template (197 x 233 x 189 uint8, the generator benchmark's "
        "maps and perspective view, isovalue %g) and the analytic `Asymmetric Blobs` (%d^3 float, the "
        "colour-model tests' semi-transparent map family at t = 0.5, isovalue at a quarter of the range). "
        "Perspective cameras, `ScalarOpacityUnitDistance` 1, default sample distance (half a voxel).\n"
        "- Ground truth: the generator itself run at the true camera and maps (its Reference is ParaView's "
        "volume rendering integral; issue 2 measured it against ParaView at >= 40 dB). The generation "
        "stage also compares the Reference with ParaView's own volume rendering of the same view and "
        "size (`psnr_vs_paraview_db`).\n"
        "- PSNR: OpenImageIO's `ImageBufAlgo.compare` on 8-bit RGB levels of both images (capped at %g dB "
        "where identical). SSD: sum over pixels of squared RGB differences, colours in [0, 1]. Depth "
        "correlation: Pearson over the pixels both front depths hit (-1 where a point has no depth).\n"
        "- Generation time: median wall time of `UpdatePipeline()` forced to re-execute "
        "(bench_generator.time_generation), %d run(s). Frame time: median wall time of `Render()` of "
        "the Proxy Image representation (Reference colouring, its default volumetric synthesis unless "
        "the rotation sweep says layers) with the camera turning by 1 degree per frame, %d frames after "
        "two warm-up frames, `WaitForCompletion()`; in the generation sweep measured for every point at "
        "the smallest size and once per larger size (the display reads only Depth and Reference, so L "
        "and the spacing do not change it). ParaView frame: "
        "bench_generator.time_volume_rendering (shading off, median of %d frames after warm-up). "
        "Proxy bytes: float32 arrays in memory (generation, rotation, effects, colour model: all "
        "training proxies), or the bundle's file size (storage).\n"
        "- Mesa llvmpipe under Xvfb (no GPU): every frame time here is CPU rendering." % (
            BG.ISOVALUE, cfg["analytic_dims"], AR.PSNR_CAP, cfg["gen_runs"], cfg["frames"], cfg["vr_frames"]))
    meta = dict(machine="%d cores, %s; generator SMP %s" % (info["nproc"], info["cpu"], info["smp"]),
                date=info["date"], commit=info["commit"],
                load_average=dict(start=load_start, end="%.2f, %.2f, %.2f" % os.getloadavg()),
                mode="quick" if a.quick else "full", mode_detail=detail, method=method, notes=notes,
                colour_model_note=cm_note, extra_sections=extra_sections, wall_s=time.perf_counter() - t_start, tables_where=tables_where)
    with open(os.path.join(a.out, "meta.json"), "w") as f:
        json.dump(meta, f, indent=1)
    if not a.quick:
        shutil.copy(os.path.join(a.out, "meta.json"), os.path.join(SOURCE, "Documentation", "accuracy-vs-time"))
    AR.write_markdown(a.out, a.doc, a.images)
    log("\nwrote %s, plots in %s, tables in %s (%.0f s)" % (a.doc, a.images, a.out, meta["wall_s"]))
    log("")
    AR.print_recommendation(AR.read_csv(os.path.join(a.out, "points.csv")), 35.0, 30.0)
    AR.print_set_recommendation(AR.read_csv(os.path.join(a.out, "points.csv")), 30.0)
    if failed:
        raise SystemExit("accuracy_vs_time: %d stage(s) failed: %s" % (len(failed), "; ".join(failed)))
    if a.check:
        AR.check_report(a.out, a.doc, a.images)


if __name__ == "__main__":
    main()
