"""Where the colour prediction's error comes from (issue 12), on the Asymmetric Blobs.

Proxies at 96x96, L = 16 uniform, the fast colour map (colour_model_testing.FAST_COLOR_POINTS),
training maps t = 0, 0.5, 1 of the family, Color Model K = 24. For a training map (t = 1), an
unseen map inside the training span (t = 0.75) and one outside it (t = 1.25), against the
generator's Reference made with that map:
- the physics baseline, the interval-colour rebuild sum_k a_k B_k (B_k: colour map at the
  interval's centre), from the map's true attenuation and from the propagated one; the
  propagation alone is the second against the first;
- the colour model from the true attenuation (Predict Colors on the map's own proxies carrying
  the model: its error alone) and from the propagated one (both errors).
Asserted (floors = measured minus a stated margin, below): the default model (Residual, shrunk)
is never worse than the physics baseline from the same attenuation, on every map; it meets its
floors; held-out PSNR does not fall by more than 0.5 dB from K = 1 to K = 48; the paper's form is
still available (ModelForm = Paper) and differs.
"""
import os

import numpy as np

import colour_model_testing as cmt
import proxyimages_testing as pit
import paraview.simple as pvs

ns = cmt.load_plugin()
VOLUME = "Asymmetric Blobs"
SIZE = 96
TRAIN = (0.0, 0.5, 1.0)
MAPS = {"training": 1.0, "inside": 0.75, "outside": 1.25}
# Measured at 96x96: residual shrunk K = 24 from the propagated attenuation training / inside /
# outside = 54.55 / 56.02 / 53.84 dB; from the true attenuation 54.31 / 54.14 / 54.16 dB (the
# rebuild: 45.5 dB on all three; the paper's form 55.0 / 43.5 / 52.4 propagated). Margin 1.5 dB.
FLOOR_PROP = {"training": 53.0, "inside": 54.5, "outside": 52.3}
FLOOR_TRUE = {"training": 52.8, "inside": 52.6, "outside": 52.6}


def psnr(pred, ref):
    d = np.clip(np.asarray(pred, np.float64)[..., :3], 0, 1) - np.asarray(ref, np.float64)[..., :3]
    return 10 * np.log10(1.0 / np.mean(d * d))


def predict(src, t, key):
    p = ns["PredictColors"](Input=src, ScalarOpacityFunction=cmt.opacity_function(VOLUME, t, rng, key=key))
    p.UpdatePipeline()
    out = pit.fetch_arrays(p)[1]["Predicted"]
    pvs.Delete(p)
    pit.check(np.all(np.isfinite(out)), "t=%g: Predicted is finite" % t)
    return out


src, rng, cam = cmt.make_volume(VOLUME, 64)
lut = cmt.color_function(rng, key="decomp-lut", points=cmt.FAST_COLOR_POINTS)
gens = {t: cmt.generate(src, VOLUME, t, rng, cam, SIZE, lut=lut) for t in sorted(set(TRAIN) | set(MAPS.values()))}
fetched = {t: pit.fetch_arrays(g) for t, g in gens.items()}
B = cmt.centre_colours(fetched[0.0][0])


def fit(K, **props):
    m = ns["ColorModel"](Input=[gens[t] for t in TRAIN], NumberOfClusters=K, **props)
    m.UpdatePipeline()
    return m


def decompose(model, label):
    res = {}
    for name, t in MAPS.items():
        ref = fetched[t][1]["Reference"]
        via = cmt.with_model(model, gens[t], "decomp-true-%s-%s" % (label, name))
        p_true = psnr(predict(via, t, "decomp-%s-true-%s" % (label, name)), ref)
        pvs.Delete(via)
        p_prop = psnr(predict(model, t, "decomp-%s-prop-%s" % (label, name)), ref)
        res[name] = (p_true, p_prop)
    return res


baseline = {}
for name, t in MAPS.items():
    data, arrays = fetched[t]
    ref = arrays["Reference"]
    true_rebuild = arrays["Attenuation"] @ B
    prop_rebuild = cmt.propagated_attenuation(fetched[0.0][0], fetched[0.0][1],
                                              pit.field_array(data, "GenerationOpacityTable")) @ B
    baseline[name] = (psnr(true_rebuild, ref), psnr(prop_rebuild, ref), psnr(prop_rebuild, true_rebuild))
    print("%-8s t=%-4g rebuild true %.2f dB, propagated %.2f dB; propagation alone %.2f dB"
          % (name, t, *baseline[name]))

default = fit(24)
dd = pit.fetch_arrays(default)[0]
pit.check(int(pit.field_array(dd, "ColorModelForm")[0]) == 1, "the default model form is Residual")
pit.check(abs(float(pit.field_array(dd, "ColorModelShrinkage")[0]) - 0.2) < 1e-12, "default Shrinkage 0.2")
paper = fit(24, ModelForm="Paper")
pd_ = pit.fetch_arrays(paper)[0]
pit.check(int(pit.field_array(pd_, "ColorModelForm")[0]) == 0, "ModelForm Paper recorded")
pit.check(not np.array_equal(pit.field_array(pd_, "ColorModel"), pit.field_array(dd, "ColorModel")),
          "the paper's model differs from the residual one")
res = decompose(default, "residual")
res_paper = decompose(paper, "paper")
for name in MAPS:
    print("%-8s residual shrunk K=24: true %.2f / propagated %.2f dB; paper: true %.2f / propagated %.2f dB"
          % (name, res[name][0], res[name][1], res_paper[name][0], res_paper[name][1]))
    pit.check(res[name][0] >= baseline[name][0], "%s: model from the true attenuation (%.2f) >= rebuild (%.2f)"
              % (name, res[name][0], baseline[name][0]))
    pit.check(res[name][1] >= baseline[name][1], "%s: model from the propagated attenuation (%.2f) >= rebuild "
              "(%.2f)" % (name, res[name][1], baseline[name][1]))
    pit.check(res[name][0] >= FLOOR_TRUE[name], "%s: true-attenuation PSNR %.2f >= floor %.1f"
              % (name, res[name][0], FLOOR_TRUE[name]))
    pit.check(res[name][1] >= FLOOR_PROP[name], "%s: propagated PSNR %.2f >= floor %.1f"
              % (name, res[name][1], FLOOR_PROP[name]))

# The paper's form extrapolates badly inside the span (measured 43.5 against 56.0 dB).
pit.check(res["inside"][1] > res_paper["inside"][1], "inside: residual shrunk (%.2f) beats the paper's form (%.2f)"
          % (res["inside"][1], res_paper["inside"][1]))

# Held-out PSNR as K grows (inside and outside maps).
held = {}
for K in (1, 48):
    m = default if K == 24 else fit(K)
    held[K] = [psnr(predict(m, MAPS[n], "decomp-k%d-%s" % (K, n)), fetched[MAPS[n]][1]["Reference"])
               for n in ("inside", "outside")]
    pvs.Delete(m)
print("held-out (inside, outside): K=1 %.2f / %.2f, K=48 %.2f / %.2f dB" % (*held[1], *held[48]))
for i, n in enumerate(("inside", "outside")):
    pit.check(held[48][i] >= held[1][i] - 0.5, "%s: K=48 (%.2f) within 0.5 dB of K=1 (%.2f) or above"
              % (n, held[48][i], held[1][i]))

for p in [default, paper] + list(gens.values()):
    pvs.Delete(p)
print("TestColorModelDecomposition: all checks passed")
