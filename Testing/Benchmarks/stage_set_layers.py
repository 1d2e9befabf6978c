"""Report stage 'set layers' (issue 11 item 3): the Layers colouring of a camera set.

The closed form of py.TestRepresentationSetLayers (Testing/Python/set_layers_fixtures.py): the
occluding scene stored from cameras A (-180 deg) and B (-60 deg), drawn in Layers colouring (one
opaque layer: the front-most matter) at C (-130 deg, nearer to A). Per variant (A alone; the set
of A and B, where the nearest view that saw a pixel wins with depth tests across views, another
view's surface in front by more than the tolerance winning) and image size:
- the error: the median front-depth error on the pixels where the ball is in front of a surface
  A saw (A could not see it, B did), the mean front-depth error over every pixel hit, the depth
  correlation with the exact front depth, and the PSNR against the layers of proxies stored at C;
- the frame time (median, the camera turning 0.25 deg a frame, llvmpipe) and the bytes (float32
  Depth arrays of the views drawn from).
Rows go to points.csv with stage 'set layers', `variant` naming the views and the rule.

    scripts/xvfb-exec.sh pvpython --force-offscreen-rendering Testing/Benchmarks/stage_set_layers.py \\
        --plugin build/lib/ProxyImages/ProxyImages.so [--quick]
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("PROXYIMAGES_SOURCE") or os.path.abspath(os.path.join(HERE, "..", ".."))
for p in (HERE, os.path.join(SOURCE, "Testing", "Python")):
    if p not in sys.path:
        sys.path.insert(0, p)

import accuracy_report as AR  # noqa: E402

STAGE = "set layers"
DATASET = "Shells, slab, hidden ball (closed form)"
QUICK = dict(sizes=[96], frames=3)
FULL = dict(sizes=[96, 192, 384], frames=5)
DEPTH_LO, DEPTH_HI = 10.0, 120.0


def row(size, **kw):
    return AR.point_row(**dict(dict(dataset=DATASET, stage=STAGE, image_size=size, synthesis="layers",
                                    accuracy_of="front depth, layers at C"), **kw))


def measure(size, frames, log):
    """Rows and table lines of one image size (H = 5/6 W as in the test)."""
    from paraview.simple import Delete, Hide

    import proxyimages_testing as T
    import representation_testing as R
    import segment_fixtures as F
    import set_layers_fixtures as S

    w, h = size, size * 5 // 6
    a, b, c = S.cam_at(S.A_DEG, w, h), S.cam_at(S.B_DEG, w, h), S.cam_at(S.C_DEG, w, h)
    mask, exact = S.ball_mask(a, b, c)
    view = R.make_view(w, h)
    shown = []

    def draw(data, name):
        for p in shown:
            Hide(p, view)
        p = T.producer_for(data, name)
        shown.append(p)
        d = R.show_proxy(p, view)
        d.ProxyColoring = "Layers"
        d.Relighting = 0
        d.LayerOpacities = [1.0]
        d.RotationErrorThreshold = 1.0
        R.set_camera(view, c.pos, c.fp, S.UP, angle=S.ANGLE)
        return d, T.capture_view(view)

    _, own = draw(F.proxy_image(S.SCENE, c), "C itself")
    rows, lines = [], []
    for variant, views in [("nearest view alone (A)", [a]),
                           ("set of 2 (A nearest, B): nearest view wins, depth-tested", [a, b])]:
        images = [F.proxy_image(S.SCENE, v) for v in views]
        data = images[0] if len(images) == 1 else F.camera_set(images)
        d, img = draw(data, variant)
        depth = R.capture_depth(view, d, DEPTH_LO, DEPTH_HI)

        def step(i):
            deg = S.C_DEG + 0.25 * (i + 1)
            pos = F.rotate_about(S.POS0, S.FP, S.UP, deg)
            R.set_camera(view, pos, c.fp, S.UP, angle=S.ANGLE)

        ms = R.median_frame_ms(view, frames, step)
        err = np.abs(depth - exact)
        ball = np.where(np.isfinite(err[mask]), err[mask], np.inf)
        hit = np.isfinite(exact) & np.isfinite(depth)
        corr = float(np.corrcoef(depth[hit], exact[hit])[0, 1]) if hit.sum() > 2 else 0.0
        p = min(T.psnr(img, own), AR.PSNR_CAP)
        nbytes = float(sum(4 * im.GetNumberOfPoints() for im in images))  # float32 Depth
        rows.append(row(size, variant=variant, frame_ms=ms, proxy_bytes=nbytes, psnr_db=p,
                        depth_corr=corr, angle_deg=abs(S.C_DEG - S.A_DEG)))
        lines.append("| %dx%d | %s | %d | %.3f | %.3f | %.4f | %.2f | %.1f | %.3f |" % (
            w, h, variant, int(mask.sum()), float(np.median(ball)), float(err[hit].mean()),
            corr, p, ms, nbytes / 2 ** 20))
        log("  set layers %dx%d %s: ball median %.3f, mean %.3f, PSNR %.2f dB, %.1f ms"
            % (w, h, variant, float(np.median(ball)), float(err[hit].mean()), p, ms))
    for p in shown:
        Delete(p)
    Delete(view)
    return rows, lines


def run(scenes, cfg, rows, out, log):
    quick = cfg.get("view_size", 64) <= 64
    c = QUICK if quick else FULL
    lines = [
        "## Layers colouring of a camera set (closed form)",
        "",
        "The occluding scene stored from A (-180 deg) and B (-60 deg), drawn in Layers colouring (one "
        "opaque layer) at C (-130 deg, nearer to A). Ball pixels: where the ball is in front of a "
        "surface A saw, unseen by A and seen by B (exact visibility tests). The set's rule: the "
        "nearest view wins a layer unless another chosen view's surface lies in front of its hit by "
        "more than two pixel footprints plus the layer's depth slope (capped at eight footprints). "
        "Frame time: Mesa llvmpipe (CPU), median of %d frames turning 0.25 deg a frame; bytes: the "
        "float32 Depth of the views drawn from." % c["frames"],
        "",
        "| size | variant | ball pixels | ball: median depth error | mean depth error (hits) | "
        "depth correlation | PSNR vs C's layers dB | frame ms | MiB |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for size in c["sizes"]:
        new_rows, new_lines = measure(size, c["frames"], log)
        rows.extend(new_rows)
        lines.extend(new_lines)
    lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plugin", default=os.environ.get("PROXYIMAGES_PLUGIN", ""))
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    if args.plugin:
        os.environ["PROXYIMAGES_PLUGIN"] = args.plugin
    import representation_testing as R
    R.setup(globals())
    print(run({}, {"view_size": 64 if args.quick else 256}, [], "", print))
    sys.stdout.flush()
    os._exit(0)
