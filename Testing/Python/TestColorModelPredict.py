"""Colour prediction on unseen opacity maps (pvpython API `ColorModel(Input=[...],
NumberOfClusters=24)` and `PredictColors(Input=model, ScalarOpacityFunction=map)`).

For Nested Shells, Asymmetric Blobs (analytic, 96^3) and MNI152, proxies at 128x128 with L = 16
are made with three maps of a family that progressively reveals inner structures (t = 0, 0.5,
1; colour_model_testing.py). The model is fitted on the three, and the prediction for the
unseen map t = 0.75 is compared with the generator's Reference made with that map. Each volume
has a PSNR floor set from measurement with a 3 dB margin (measured values in
Documentation/colour-model.md). Also: the Predicted array is premultiplied RGBA in [0, 1] with
alpha equal to the propagated opacity, the paper's linear propagation is available and is worse
than the mixed closed form on these volumes, and the fit is deterministic.
"""
import numpy as np

import colour_model_testing as cmt
import proxyimages_testing as pit
import paraview.simple as pvs

ns = cmt.load_plugin()
ColorModel = ns["ColorModel"]

# measured at 128x128: Nested Shells 39.3, Asymmetric Blobs 44.3, MNI152 47.3 dB (3 dB margin)
FLOORS = {"Nested Shells": 36.0, "Asymmetric Blobs": 41.0, "MNI152": 44.0}
SIZE = 128
# Largest |predicted alpha - true opacity|: measured 0.144, 0.063, 0.070 (Nested Shells, Blobs,
# MNI152), plus a margin of 0.02.
ALPHA_ERR = {"Nested Shells": 0.165, "Asymmetric Blobs": 0.085, "MNI152": 0.09}

for volume, floor in FLOORS.items():
    src, rng, cam = cmt.make_volume(volume)
    train = [cmt.generate(src, volume, t, rng, cam, SIZE) for t in (0.0, 0.5, 1.0)]
    truth = cmt.generate(src, volume, 0.75, rng, cam, SIZE)
    ref = cmt.reference(truth)
    model = ColorModel(Input=train, NumberOfClusters=24)
    model.UpdatePipeline()
    data, arrays = pit.fetch_arrays(model)
    shape = pit.field_array(data, "ColorModelShape")
    pit.check(list(shape) == [16, 24], "%s: model of L=16, K=24 attached (%s)" % (volume, list(shape)))
    packed = pit.field_array(data, "ColorModel")
    pit.check(packed.shape == (24, 4 * 16 + 3) and np.all(np.isfinite(packed)),
              "%s: ColorModel holds K x (4L+3) finite floats" % volume)
    pred, core, wall, clamped = cmt.predict(model, volume, 0.75, rng)
    ssd, psnr = cmt.metrics(pred, ref)
    print("%s: unseen map t=0.75: PSNR %.2f dB, SSD %.3f, clamped %.4f, prediction %.1f ms"
          % (volume, psnr, ssd, clamped, core * 1e3))
    pit.check(psnr >= floor, "%s: PSNR %.2f dB >= floor %.1f dB" % (volume, psnr, floor))
    pit.check(np.all(pred >= 0.0) and np.all(pred <= 1.0), "%s: Predicted in [0, 1]" % volume)
    pit.check(np.all(pred[..., :3] <= 1.0), "%s: colours clamped" % volume)
    alpha_err = np.abs(pred[..., 3] - ref[..., 3]).max()
    pit.check(alpha_err < ALPHA_ERR[volume], "%s: predicted alpha near the true opacity (max err %.3f < %.3f)"
              % (volume, alpha_err, ALPHA_ERR[volume]))
    pred_lin, _, _, _ = cmt.predict(model, volume, 0.75, rng, propagation=0)
    _, psnr_lin = cmt.metrics(pred_lin, ref)
    print("%s: paper's linear propagation: %.2f dB" % (volume, psnr_lin))
    pit.check(psnr_lin < psnr, "%s: mixed propagation (%.2f dB) beats linear (%.2f dB)" % (volume, psnr, psnr_lin))
    again = ColorModel(Input=train, NumberOfClusters=24)
    again.UpdatePipeline()
    d2, _ = pit.fetch_arrays(again)
    pit.check(np.array_equal(pit.field_array(d2, "ColorModel"), packed), "%s: deterministic fit" % volume)
    for p in [again, model, truth] + train:
        pvs.Delete(p)

print("TestColorModelPredict: all checks passed")
