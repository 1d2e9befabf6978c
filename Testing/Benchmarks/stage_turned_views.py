"""Report stage 'turned views' (issue 11 items 3-4): camera sets and depth segments, turned.

For each camera set (1 view; 2 views 30 deg apart; rings of 4, 6, 12; 26 views over the sphere)
with and without depth segments, the Proxy Image representation draws the view turned about the
view-up by angles between and beyond the views; per point: PSNR against the exact rendering at
the turned camera, PSNR over the pixels the views saw (segments: from the confidence map),
depth correlation (the nearest view's layer synthesis against the true front depth), frame time
(median, the camera turning), the set's bytes (float32 in memory), and how well the confidence
map predicts the real error (Pearson correlation per angle of 1 - confidence with the per-pixel
error). Rows go to points.csv with stage 'turned views', `variant` naming the set and setting,
`synthesis` 'segments' (segment synthesis) or 'volumetric' (the nearest view, no segments).

Scenes: the closed-form occluding scene of Testing/Python/segment_fixtures.py (a shell with a
dense ball inside, an opaque slab, a ball hidden behind it from the base camera; segments and
truth exact), always; MNI152 (the report's scene) when the generator makes DepthSegments (issue 11
item 1; before that the stage says it skipped it).

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/stage_turned_views.py \\
        --plugin build/lib/ProxyImages/ProxyImages.so [--quick] [--out DIR] [--images DIR]
"""
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("PROXYIMAGES_SOURCE") or os.path.abspath(os.path.join(HERE, "..", ".."))
for p in (HERE, os.path.join(SOURCE, "Testing", "Python"), os.path.join(SOURCE, "Python")):
    if p not in sys.path:
        sys.path.insert(0, p)

import accuracy_report as AR  # noqa: E402

STAGE = AR.TURNED_STAGE
SEEN_STAGE = STAGE + ", seen pixels"  # the same points, PSNR over the pixels the views saw
NA = -1.0
SETS = [("1 view", "single"), ("2 views 30 deg apart", "pair"), ("ring of 4", 4), ("ring of 6", 6),
        ("ring of 12", 12), ("26 views (sphere)", "sphere")]
QUICK = dict(size=48, angles=[0.0, 7.5, 15.0, 30.0, 45.0], frames=2, slots=[8], steps=128,
             sets=["1 view", "2 views 30 deg apart", "ring of 6", "ring of 12"])
# The report's full run: 128 px (the merged frame costs seconds on llvmpipe at 256 px; the
# user guide has 256 px runs), every set on the closed-form scene, the sets that matter on MNI152.
FULL = dict(size=128, angles=[0.0, 7.5, 15.0, 22.5, 30.0, 45.0, 90.0], frames=2,
            slots=[16], steps=256, sets=[s for s, _ in SETS],
            generator_sets=["1 view", "2 views 30 deg apart", "ring of 6", "ring of 12"])


def set_cameras(kind, degrees_of_ring):
    """Azimuths (degrees about the view-up) and elevations of a set."""
    if kind == "single":
        return [(0.0, 0.0)]
    if kind == "pair":
        return [(0.0, 0.0), (30.0, 0.0)]
    if kind == "sphere":
        # 26 views: Fibonacci directions, the first at the base camera (elevation 0, azimuth 0).
        n, out = 26, []
        golden = math.pi * (3.0 - math.sqrt(5.0))
        for k in range(n):
            y = 1.0 - 2.0 * (k + 0.5) / n
            out.append((math.degrees(golden * k) % 360.0, math.degrees(math.asin(y))))
        return out
    return [(360.0 * k / kind, 0.0) for k in range(kind)]


def plugin_proxies():
    """The plugin's proxies (ProxyImages, ProxyAnalyticVolume...): the namespace the report's
    driver loaded them into (colour_model_testing.NS), loaded here when run on its own."""
    import colour_model_testing as CM

    return CM.load_plugin()


def pearson(a, b):
    a, b = np.asarray(a, np.float64).ravel(), np.asarray(b, np.float64).ravel()
    if a.size < 3 or a.std() == 0.0 or b.std() == 0.0:
        return 0.0
    return float(np.corrcoef(a, b)[0, 1])


def row(dataset, size, stage=STAGE, **kw):
    return AR.point_row(**dict(dict(dataset=dataset, stage=stage, image_size=size,
                                    synthesis="segments"), **kw))


class AnalyticScene:
    """The closed-form scene: proxies with exact segments, exact truth."""

    name = "Shells, slab, hidden ball (closed form)"

    def __init__(self, size):
        import segment_fixtures as F

        self.F = F
        self.scene = F.occluding_scene()
        self.fp = np.array([-2.0, 0.0, 0.0])
        self.up = np.array([0.0, 1.0, 0.0])
        self.pos = self.fp + np.array([8.0, 10.0, 55.0])
        self.angle = 30.0
        self.size = size
        b = F.bounds_of(self.scene)
        self.depth_range = (30.0, 90.0)
        self.volume_bytes = 0.0
        self.bounds = b

    def camera(self, azimuth, elevation=0.0):
        F = self.F
        pos = F.rotate_about(self.pos, self.fp, self.up, azimuth)
        if elevation:
            axis = np.cross(self.up, pos - self.fp)
            pos = F.rotate_about(pos, self.fp, axis, elevation)
            up = F.rotate_about(self.fp + self.up, self.fp, axis, elevation) - self.fp
        else:
            up = self.up
        return F.Camera(pos, self.fp, up, self.angle, self.size, self.size)

    def views(self, cams, slots, segments, kind=None):
        t0 = time.perf_counter()
        images = [self.F.proxy_image(self.scene, self.camera(a, e), slots, with_segments=segments)
                  for a, e in cams]
        data = images[0] if len(images) == 1 else self.F.camera_set(images)
        return data, images, time.perf_counter() - t0

    def truth(self, azimuth):
        cam = self.camera(azimuth)
        colors, depths, counts = self.F.segments(self.scene, cam, slots=8)
        rgba = self.F.reference(colors, counts).reshape(self.size, self.size, 4)
        front = np.where(counts > 0, depths[:, 0, 0], np.nan).reshape(self.size, self.size)
        return rgba, front


class GeneratorScene:
    """A report scene (accuracy_vs_time's Scene: MNI152) through the generator: each view's
    proxies with DepthSegments, the truth the generator's Reference at the turned camera."""

    def __init__(self, scene, size, depth_segments="Interval Runs", camera_sets=False):
        self.s = scene
        self.name = scene.name
        # Rings from the generator's CameraSet (with its Overscan), not view by view.
        self.camera_sets = camera_sets
        self.size = size
        self.mode = depth_segments
        self.fp = np.asarray(scene.fp, np.float64)
        self.up = np.asarray(scene.up, np.float64)
        self.pos = np.asarray(scene.pos, np.float64)
        self.angle = scene.angle
        dist = float(np.linalg.norm(self.pos - self.fp))
        self.depth_range = (dist - scene.extent, dist + scene.extent)

    def camera(self, azimuth, elevation=0.0):
        import segment_fixtures as F

        pos = F.rotate_about(self.pos, self.fp, self.up, azimuth)
        up = self.up
        if elevation:
            axis = np.cross(self.up, pos - self.fp)
            pos = F.rotate_about(pos, self.fp, axis, elevation)
            up = F.rotate_about(self.fp + self.up, self.fp, axis, elevation) - self.fp
        return F.Camera(pos, self.fp, up, self.angle, self.size, self.size)

    def _generator(self, cam, slots, segments):
        import paraview.simple as S
        from paraview import servermanager
        from vtkmodules.vtkCommonDataModel import vtkImageData

        sc = self.s
        gen = plugin_proxies()["ProxyImages"](Input=sc.src)
        gen.Scalars = ["POINTS", sc.array]
        gen.CameraModel = "Perspective"
        for k, v in sc.cam.items():
            setattr(gen, k, v)
        gen.CameraPosition = list(cam.pos)
        gen.CameraViewUp = list(cam.u)
        gen.ImageSize = [self.size, self.size]
        gen.IsoValues = sc.iso
        gen.ScalarOpacityFunction = sc.pwf
        gen.ColorTransferFunction = sc.lut
        gen.ScalarOpacityUnitDistance = sc.unit
        if segments:
            gen.DepthSegments = self.mode
            gen.MaximumSegments = slots
        return gen

    def _generate(self, cam, slots, segments):
        import paraview.simple as S
        from paraview import servermanager
        from vtkmodules.vtkCommonDataModel import vtkImageData

        gen = self._generator(cam, slots, segments)
        gen.UpdatePipeline()
        out = vtkImageData()
        out.DeepCopy(servermanager.Fetch(gen))
        S.Delete(gen)
        return out

    def _generate_ring(self, n, slots, segments):
        """The generator's CameraSet 'Ring' of n views about the base camera (Overscan default)."""
        import paraview.simple as S
        from paraview import servermanager
        from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet

        gen = self._generator(self.camera(0.0), slots, segments)
        gen.CameraSet = "Ring"
        gen.NumberOfViews = n
        gen.UpdatePipeline()
        out = vtkMultiBlockDataSet()
        out.DeepCopy(servermanager.Fetch(gen))
        S.Delete(gen)
        return out, [out.GetBlock(i) for i in range(out.GetNumberOfBlocks())]

    def views(self, cams, slots, segments, kind=None):
        import segment_fixtures as F

        t0 = time.perf_counter()
        if self.camera_sets and isinstance(kind, int):
            data, images = self._generate_ring(kind, slots, segments)
            return data, images, time.perf_counter() - t0
        images = [self._generate(self.camera(a, e), slots, segments) for a, e in cams]
        data = images[0] if len(images) == 1 else F.camera_set(images)
        return data, images, time.perf_counter() - t0

    def truth(self, azimuth):
        from vtkmodules.util.numpy_support import vtk_to_numpy

        img = self._generate(self.camera(azimuth), 0, False)
        n = self.size
        ref = vtk_to_numpy(img.GetPointData().GetArray("Reference")).reshape(n, n, 4)
        depth = vtk_to_numpy(img.GetPointData().GetArray("Depth")).reshape(n, n, -1)[..., 0]
        return ref.astype(np.float64), np.where(depth >= 0, depth, np.nan)


# The harder MNI152 case (issue 11's own description: a semi-transparent map, two isovalues, the
# source frame cutting the head off): the report's maps with the opacity x8, the view angle 30 ->
# 24 deg (the frame cuts the bottom of the head), isovalues 100 and 160; rings from the
# generator's CameraSet, so its Overscan (10%) brings back what the frame cut.
DENSE = dict(opacity_scale=8.0, view_angle=24.0, iso=[100.0, 160.0],
             sets=["1 view", "ring of 6", "ring of 12"], slots=[16])


def dense_variant(scene):
    """A copy of the MNI152 Scene with DENSE's map, view angle and isovalues."""
    import copy
    from paraview.simple import GetOpacityTransferFunction

    d = copy.copy(scene)
    d.name = scene.name + " (denser map, tight frame)"
    pwf = GetOpacityTransferFunction("TurnedViewsDense")
    pts = list(scene.pwf.Points)
    for i in range(1, len(pts), 4):
        pts[i] = min(1.0, pts[i] * DENSE["opacity_scale"])
    pwf.Points = pts
    d.pwf = pwf
    d.cam = dict(scene.cam, CameraViewAngle=DENSE["view_angle"])
    d.angle = DENSE["view_angle"]
    d.iso = list(DENSE["iso"])
    return d


def image_bytes(images):
    total = 0
    for img in images:
        pd = img.GetPointData()
        for i in range(pd.GetNumberOfArrays()):
            a = pd.GetArray(i)
            total += a.GetNumberOfTuples() * a.GetNumberOfComponents() * 4
    return float(total)


def decode_confidence(plain, overlaid):
    """q per pixel from the overlay (composite: 0.5 colour + 0.5 (1 - q, q, 0)); NaN where the
    overlay is absent (the ray missed the bounds)."""
    g = (2.0 * overlaid[..., 1] - plain[..., 1]) / 255.0
    r = (2.0 * overlaid[..., 0] - plain[..., 0]) / 255.0
    present = np.abs((r + g) - 1.0) < 0.05
    return np.where(present, np.clip(g, 0.0, 1.0), np.nan)


def measure_set(sc, label, kind, slots, segments, cfg, rows, log, keep_images=None):
    import proxyimages_testing as T
    import representation_testing as R
    from paraview.simple import Delete, Render

    cams = set_cameras(kind, None)
    data, images, gen_s = sc.views(cams, slots, segments, kind=kind)
    nbytes = image_bytes(images)
    src = T.producer_for(data, "turned-%s-%d-%d" % (label, slots, segments))
    view = R.make_view(sc.size, sc.size)
    d = R.show_proxy(src, view)
    d.ProxyColoring = "Reference"
    d.Relighting = 0
    d.RotationErrorThreshold = 1.0  # no rotation warning text in the captures
    if segments:
        d.SegmentSteps = cfg["steps"]
    variant = "%s, %s" % (label, ("segments S=%d" % slots) if segments else "no segments")
    corr_rows = []
    for angle in cfg["angles"]:
        cam = sc.camera(angle)
        truth, tfront = sc.truth(angle)
        tq = T.quantize(truth[..., :3])

        def place(a=angle):
            c = sc.camera(a)
            R.set_camera(view, c.pos, c.fp, c.u, angle=sc.angle)

        place()
        shown = T.capture_view(view)
        p = min(T.psnr(shown, tq), AR.PSNR_CAP)
        err = np.abs(shown - tq).max(axis=2)
        seen_psnr = NA
        conf_corr = NA
        if segments:
            d.ShowConfidence = 1
            place()
            over = T.capture_view(view)
            d.ShowConfidence = 0
            if keep_images is not None:
                keep_images[(label, "confidence", angle)] = over
            q = decode_confidence(shown, over)
            inside = np.isfinite(q)
            seen = inside & (q > 0.0)
            if seen.sum() > 16:
                mse = np.mean((shown[seen] - tq[seen]) ** 2) / 255.0 ** 2
                seen_psnr = min(10.0 * math.log10(1.0 / mse), AR.PSNR_CAP) if mse > 0 else AR.PSNR_CAP
            lit = inside & ((err > 0) | (q < 1.0))
            conf_corr = pearson(1.0 - q[lit], err[lit]) if lit.sum() > 16 else 0.0
            corr_rows.append((angle, conf_corr, int(lit.sum())))
        # Depth: the nearest view's layer synthesis (the same with and without segments).
        place()
        depth = R.capture_depth(view, d, sc.depth_range[0], sc.depth_range[1])
        d.ProxyOutput = "Color"
        dc, _ = R.correlation(depth, tfront)
        dc = dc if math.isfinite(dc) else 0.0
        place()
        step = lambda i, a=angle: (lambda c: R.set_camera(view, c.pos, c.fp, c.u, angle=sc.angle))(
            sc.camera(a + 0.25 * (i + 1)))
        fm = R.median_frame_ms(view, cfg["frames"], step)
        d.UpdatePropertyInformation()
        rows.append(row(sc.name, sc.size, angle_deg=angle, synthesis="segments" if segments else "volumetric",
                        variant=variant, generation_s=gen_s, frame_ms=fm, proxy_bytes=nbytes, psnr_db=p,
                        ssd=float(np.sum(((shown - tq) / 255.0) ** 2)), depth_corr=dc,
                        accuracy_of="turned view vs the exact rendering at the turned camera"))
        if seen_psnr >= 0:
            rows.append(row(sc.name, sc.size, stage=SEEN_STAGE, angle_deg=angle, synthesis="segments",
                            variant=variant, generation_s=gen_s, frame_ms=fm, proxy_bytes=nbytes,
                            psnr_db=seen_psnr, depth_corr=dc,
                            accuracy_of="as '%s', over the pixels the confidence map marks seen (q > 0)"
                                        % STAGE))
        log("  %-34s %5.1f deg  PSNR %5.1f dB  seen %5.1f dB  depth corr %.3f  conf corr %5.2f  %6.1f ms  %.2f MiB"
            % (variant, angle, p, seen_psnr, dc, conf_corr, fm, nbytes / 2 ** 20))
        if keep_images is not None:
            keep_images[(label, segments, angle)] = shown
            keep_images[("truth", True, angle)] = tq
    Delete(d)
    Delete(view)
    Delete(src)
    return corr_rows


def section(rows, corr, notes):
    out = ["## Turned views: camera sets and depth segments (issue 11)", ""]
    out += notes + [""]
    for ds in sorted({r["dataset"] for r in rows if r["stage"] == STAGE}):
        rs = [r for r in rows if r["stage"] == STAGE and r["dataset"] == ds]
        seen = {(r["variant"], r["angle_deg"]): r["psnr_db"] for r in rows
                if r["stage"] == SEEN_STAGE and r["dataset"] == ds}
        angles = sorted({r["angle_deg"] for r in rs})
        out.append("%s, %d px: PSNR (dB) of the turned view against the exact rendering; in brackets "
                   "over the pixels the views saw; frame ms and MiB of the set." % (ds, rs[0]["image_size"]))
        out.append("")
        out.append("| set | " + " | ".join("%g deg" % a for a in angles) + " | frame ms | MiB |")
        out.append("|---|" + "---|" * (len(angles) + 2))
        for v in sorted({r["variant"] for r in rs}, key=lambda v: min(r["proxy_bytes"] for r in rs if r["variant"] == v)):
            vr = {r["angle_deg"]: r for r in rs if r["variant"] == v}
            cells = []
            for a in angles:
                r = vr.get(a)
                if r is None:
                    cells.append("-")
                elif (v, a) in seen:
                    cells.append("%.1f (%.1f)" % (r["psnr_db"], seen[(v, a)]))
                else:
                    cells.append("%.1f" % r["psnr_db"])
            fms = sorted(r["frame_ms"] for r in vr.values())
            out.append("| %s | %s | %.1f | %.2f |" % (v, " | ".join(cells), fms[len(fms) // 2],
                                                     max(r["proxy_bytes"] for r in vr.values()) / 2 ** 20))
        out.append("")
        found = AR.recommend_set(rs, 30.0, ds)
        if found.get(ds):
            v, worst, nbytes, fm, n = found[ds][0]
            out.append("Cheapest set meeting 30 dB at every measured angle: **%s** (worst %.1f dB, %.2f MiB, "
                       "%.1f ms/frame)." % (v, worst, nbytes / 2 ** 20, fm))
        else:
            out.append("No measured set meets 30 dB at every measured angle.")
        out.append("")
    if corr:
        out.append("Confidence map against the real error: Pearson correlation of 1 - confidence with the "
                   "per-pixel error (max over RGB), over the pixels inside the bounds that are lit or "
                   "marked uncertain, per set and angle:")
        out.append("")
        out.append("| scene | set | angle | correlation | pixels |")
        out.append("|---|---|---|---|---|")
        for ds, v, a, c, n in corr:
            out.append("| %s | %s | %g | %.2f | %d |" % (ds, v, a, c, n))
        out.append("")
    return "\n".join(out)


def run(scenes, cfg, rows, out, log, images_dir=None, overrides=None):
    quick = cfg.get("view_size", 64) <= 64
    c = dict(QUICK if quick else FULL)
    c.update(overrides or {})
    notes = ["Camera sets are built as the generator's CameraSet output will be (a multiblock of proxy "
             "images, blocks 'View i'). Closed-form scene: segments and truth computed exactly "
             "(Testing/Python/segment_fixtures.py). Frame times: Mesa llvmpipe (CPU), median of %d "
             "frames turning 0.25 deg a frame, SegmentSteps %d." % (c["frames"], c["steps"])]
    new_rows, corr = [], []
    sc = AnalyticScene(c["size"])
    keep = {} if images_dir else None
    for label, kind in SETS:
        if label not in c["sets"]:
            continue
        for segments in (True, False):
            for slots in (c["slots"] if segments else [c["slots"][0]]):
                cr = measure_set(sc, label, kind, slots, segments, c, new_rows, log, keep)
                corr += [(sc.name, "%s, S=%d" % (label, slots), a, cc, n) for a, cc, n in cr]
    # MNI152 needs the generator's DepthSegments (issue 11 item 1).
    gen_has_segments = False
    try:
        import paraview.simple as S
        ns = plugin_proxies()
        probe = ns["ProxyImages"](Input=ns["ProxyAnalyticVolume"](Dimensions=[8, 8, 8]))
        gen_has_segments = hasattr(probe, "DepthSegments")
        S.Delete(probe)
    except Exception:  # noqa: BLE001
        gen_has_segments = False
    if "MNI152" in scenes and not gen_has_segments:
        notes.append("MNI152 not measured here: this build's generator has no DepthSegments (issue 11 "
                     "item 1 lands separately); the closed-form scene stands in.")
    elif "MNI152" in scenes:
        # The report's scene through the generator (each view generated at its camera).
        gs = GeneratorScene(scenes["MNI152"], c["size"])
        for label, kind in SETS:
            if label not in c.get("generator_sets", c["sets"]):
                continue
            for segments in (True, False):
                for slots in (c["slots"] if segments else [c["slots"][0]]):
                    cr = measure_set(gs, label, kind, slots, segments, c, new_rows, log)
                    corr += [(gs.name, "%s, S=%d" % (label, slots), a, cc, n) for a, cc, n in cr]
        hard = GeneratorScene(dense_variant(scenes["MNI152"]), c["size"], camera_sets=True)
        hc = dict(c, sets=DENSE["sets"], slots=DENSE["slots"])
        notes.append("%s: opacity x%g, view angle %g deg, isovalues %s; its rings come from the "
                     "generator's CameraSet (Overscan 10%%), its single view is the base camera's."
                     % (hard.name, DENSE["opacity_scale"], DENSE["view_angle"], DENSE["iso"]))
        for label, kind in SETS:
            if label not in hc["sets"]:
                continue
            for segments in (True, False):
                if not segments and label != "1 view":
                    continue
                for slots in hc["slots"]:
                    cr = measure_set(hard, label, kind, slots, segments, hc, new_rows, log)
                    corr += [(hard.name, "%s, S=%d" % (label, slots), a, cc, n) for a, cc, n in cr]
    rows += new_rows
    if keep is not None:
        save_doc_images(keep, images_dir)
    return section(new_rows, corr, notes)


def save_doc_images(keep, images_dir):
    """The same turned view (15 deg) from one view, two views, a ring of 12, and the truth."""
    import proxyimages_testing as T

    os.makedirs(images_dir, exist_ok=True)
    for key, name in [(("1 view", True, 15.0), "turned15_one_view.png"),
                      (("2 views 30 deg apart", True, 15.0), "turned15_two_views.png"),
                      (("ring of 12", True, 15.0), "turned15_ring12.png"),
                      (("1 view", False, 15.0), "turned15_one_view_no_segments.png"),
                      (("1 view", "confidence", 15.0), "turned15_one_view_confidence.png"),
                      (("1 view", "confidence", 45.0), "turned45_one_view_confidence.png"),
                      (("1 view", True, 45.0), "turned45_one_view.png"),
                      (("ring of 12", True, 45.0), "turned45_ring12.png"),
                      (("truth", True, 45.0), "turned45_truth.png"),
                      (("truth", True, 15.0), "turned15_truth.png")]:
        if key in keep:
            img = keep[key]
            big = np.repeat(np.repeat(img, max(1, 256 // img.shape[0]), 0), max(1, 256 // img.shape[1]), 1)
            T.save_png(os.path.join(images_dir, name), big)


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN", ""))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="turned-views")
    ap.add_argument("--images", default="")
    ap.add_argument("--size", type=int, default=0, help="override the image size")
    ap.add_argument("--all-sets", action="store_true", help="every set (1 to 26 views)")
    ap.add_argument("--angles", default="", help="override, e.g. 0,7.5,15,30,45,90")
    ap.add_argument("--sets", default="", help="override: set labels, ';'-separated")
    a = ap.parse_args()
    over = {}
    if a.size:
        over["size"] = a.size
    if a.all_sets:
        over["sets"] = [s for s, _ in SETS]
    if a.angles:
        over["angles"] = [float(x) for x in a.angles.split(",")]
    if a.sets:
        over["sets"] = a.sets.split(";")
    if a.plugin:
        os.environ["PROXYIMAGES_PLUGIN"] = os.path.abspath(a.plugin)
    import representation_testing as R
    R.setup(globals())
    os.makedirs(a.out, exist_ok=True)
    rows = []
    text = run({}, dict(view_size=64 if a.quick else 512), rows, a.out, print, a.images or None, over)
    AR.write_csv(os.path.join(a.out, "points.csv"), AR.POINT_COLUMNS, rows)
    with open(os.path.join(a.out, "turned-views.md"), "w") as f:
        f.write(text + "\n")
    print(text)
    AR.print_set_recommendation(rows, 30.0)
    sys.stdout.flush()
    os._exit(0)
