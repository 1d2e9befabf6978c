"""All three camera models on the real MNI152 T1 template (197x233x189 uint8) with two isovalues and
L = 16 intervals: the contract's invariants hold on every output (DESIGN.md section 3), and Equal
Count intervals hold about equal numbers of voxels.

Invariants checked per camera: no NaN/Inf; Attenuation, Opacity and Reference in [0, 1]; the
Attenuation components sum to Opacity within 1e-5; Reference alpha equals Opacity and its colour is
premultiplied (rgb <= alpha); Depth is -1 (no hit) or a distance inside the volume's depth range;
the opacity map is zero below the first isovalue, so a ray with any opacity must have crossed it
(Depth -1 only where opacity ~ 0); Distortion (volume distortion camera only) is -1 exactly where
Depth is -1 and >= 0 elsewhere; pixels that miss the volume are empty; the field data is complete.
"""
import numpy as np
from paraview.simple import CreatePiecewiseFunction, GetColorTransferFunction
import paraview.simple

import proxyimages_testing as pit

check = pit.check
paraview.simple._DisableFirstRenderCameraReset()
pit.load_plugin(globals())

mni = pit.read_mni152()
producer = pit.producer_for(mni, "mni152")
from vtkmodules.util.numpy_support import vtk_to_numpy

values = vtk_to_numpy(mni.GetPointData().GetScalars()).astype(np.float64).ravel()
lo, hi = mni.GetScalarRange()
b = np.array(mni.GetBounds())
center = 0.5 * (b[0::2] + b[1::2])
diag = float(np.linalg.norm(b[1::2] - b[0::2]))
corners = np.array([[b[i], b[2 + j], b[4 + k]] for i in (0, 1) for j in (0, 1) for k in (0, 1)])

ISO = [0.2 * hi, 0.55 * hi]
L = 16
W, H = 160, 128

pwf = CreatePiecewiseFunction()
# Zero below the first isovalue, semi-transparent above it.
pwf.Points = [lo, 0.0, 0.5, 0.0, ISO[0], 0.0, 0.5, 0.0, 0.45 * hi, 0.25, 0.5, 0.0,
              0.6 * hi, 0.05, 0.5, 0.0, hi, 0.8, 0.5, 0.0]
lut = GetColorTransferFunction("MNIProxies")
lut.RGBPoints = [lo, 0.1, 0.1, 0.8, 0.4 * hi, 0.9, 0.5, 0.1, hi, 1.0, 1.0, 1.0]

gen = ProxyImages(Input=producer)
gen.ImageSize = [W, H]
gen.IsoValues = ISO
gen.NumberOfIntervals = L
gen.ScalarOpacityFunction = pwf
gen.ColorTransferFunction = lut
gen.ScalarOpacityUnitDistance = 8.0
eye = center + diag * np.array([0.6, -1.0, 0.45])
gen.CameraPosition = list(eye)
gen.CameraFocalPoint = list(center)
gen.CameraViewUp = [0.0, 0.0, 1.0]
gen.CameraViewAngle = 30.0
gen.CameraParallelScale = 0.42 * diag
gen.DistortionStrength = 0.8

forward = (center - eye) / np.linalg.norm(center - eye)
for model in ["Perspective", "Orthographic", "Volume Distortion"]:
    gen.CameraModel = model
    data, a = pit.fetch_arrays(gen)
    tag = "[%s]" % model
    check(data.GetDimensions() == (W, H, 1), "%s output is %dx%dx1" % (tag, W, H))
    expected = {"Depth": 2, "Attenuation": L, "Opacity": 1, "Reference": 4,
                mni.GetPointData().GetScalars().GetName(): 1}  # the array in volume units
    if model == "Volume Distortion":
        expected["Distortion"] = 2
    check(sorted(a) == sorted(expected), "%s arrays %s (got %s)" % (tag, sorted(expected), sorted(a)))
    for name, comps in expected.items():
        check(a[name].shape[2] == comps, "%s %s has %d components" % (tag, name, comps))
        check(bool(np.all(np.isfinite(a[name]))), "%s %s has no NaN/Inf" % (tag, name))
    att, op, ref, depth = a["Attenuation"], a["Opacity"][..., 0], a["Reference"], a["Depth"]
    for name, arr in (("Attenuation", att), ("Opacity", op), ("Reference", ref)):
        check(arr.min() >= 0.0 and arr.max() <= 1.0,
              "%s %s in [0, 1] (range %.3g..%.3g)" % (tag, name, arr.min(), arr.max()))
    err = np.abs(att.sum(axis=2) - op).max()
    check(err <= 1e-5, "%s Attenuation sums to Opacity (max error %.2e)" % (tag, err))
    check(np.abs(ref[..., 3] - op).max() <= 1e-5, "%s Reference alpha equals Opacity" % tag)
    check(bool(np.all(ref[..., :3] <= ref[..., 3:4] + 1e-6)), "%s Reference is premultiplied (rgb <= alpha)" % tag)
    covered = op > 1e-3
    check(0.1 < covered.mean() < 0.95, "%s the head covers %.0f%% of the image" % (tag, 100 * covered.mean()))
    check(att[covered].sum(axis=0).astype(bool).sum() >= 4,
          "%s several intervals carry attenuation" % tag)

    # Depth: -1 or a distance along the ray inside the volume's depth range.
    neg = depth < 0
    check(bool(np.all(depth[neg] == -1.0)), "%s the only negative depth is -1" % tag)
    hit = depth[~neg]
    if model == "Perspective":
        far = np.linalg.norm(corners - eye, axis=1).max()
        near = 0.0
    else:  # distance from the camera plane (or the pixel's point on it)
        proj = (corners - eye) @ forward
        near, far = 0.0, proj.max() + 0.5 * diag
    check(hit.size > 0 and hit.min() >= near and hit.max() <= far + 1e-6,
          "%s depths lie in [%.1f, %.1f] (got %.1f..%.1f)" % (tag, near, far, hit.min(), hit.max()))
    # Pre-integrated segments also end at voxel planes, so a ray grazing values above the first
    # isovalue between two samples gets a little opacity where the depth test (on the samples)
    # finds no crossing: measured 2 pixels of 20480, opacity at most 4.4e-4 (perspective).
    check(bool(np.all(depth[..., 0][op > 2e-3] >= 0.0)),
          "%s Depth is -1 only where the opacity is ~0 (the map is zero below the first isovalue)" % tag)
    check((depth[..., 1] >= 0).sum() <= (depth[..., 0] >= 0).sum(),
          "%s the inner isovalue is hit by no more rays than the outer one" % tag)
    frac = [(depth[..., l] >= 0).mean() for l in range(2)]
    check(min(frac) > 0.02, "%s both isovalues are hit (%.0f%%, %.0f%%)" % (tag, 100 * frac[0], 100 * frac[1]))

    # Pixels whose rays miss the volume are empty.
    corner = (0, 0)
    check(op[corner] == 0 and np.all(ref[corner] == 0) and np.all(depth[corner] == -1),
          "%s a corner pixel that misses the volume is empty" % tag)
    empty = ~covered & (depth[..., 0] < 0)
    check(np.abs(ref[empty]).max() <= 1e-3, "%s no colour where nothing is seen" % tag)

    if model == "Volume Distortion":
        dist = a["Distortion"]
        check(bool(np.all((dist == -1) == (depth == -1))), "%s Distortion is -1 exactly where Depth is -1" % tag)
        check(bool(np.all(dist[depth >= 0] >= 0)), "%s Distortion >= 0 at hits" % tag)
        check(dist[depth >= 0].max() > 0.5, "%s the distortion camera displaces hits (max %.2f px)"
              % (tag, dist[depth >= 0].max()))

    edges = pit.field_array(data, "IntervalEdges")
    check(len(edges) == L + 1 and np.all(np.diff(edges) > 0), "%s %d increasing interval edges" % (tag, L + 1))
    check(pit.field_array(data, "CameraModel") == [model], "%s CameraModel recorded" % tag)
    check(np.allclose(pit.field_array(data, "IsoValues"), ISO), "%s IsoValues recorded" % tag)
    check(np.allclose(pit.field_array(data, "VolumeBounds"), b), "%s VolumeBounds recorded" % tag)
    check(np.allclose(pit.field_array(data, "ScalarRange"), [lo, hi]), "%s ScalarRange recorded" % tag)


# ---- Equal Count intervals ---------------------------------------------------------------------
def counts_per_interval(edges, v):
    """Voxels per interval, with the generator's rule: [e_k, e_k+1), the last closed."""
    idx = np.searchsorted(edges, v, side="right") - 1
    return np.bincount(np.clip(idx, 0, len(edges) - 2), minlength=len(edges) - 1)


gen.CameraModel = "Orthographic"
gen.ImageSize = [8, 8]
gen.IntervalSpacing = "Equal Count"
gen.UniformIntervalShare = 0.0  # pure Equal Count: quantiles of the voxels the map makes visible
# The map is zero up to ISO[0] and positive above it: the visible voxels are those above ISO[0].
# A voxel of value exactly ISO[0] is ambiguous (the generator judges visibility at the centre of
# the histogram bin, 1/16384 of the range, holding the value): its tie is allowed at every edge.
ambiguous = int((values == ISO[0]).sum())
for irange in ([0.0, 0.0], [10.0, hi]):
    gen.IntervalRange = irange
    data, _ = pit.fetch_arrays(gen)
    edges = pit.field_array(data, "IntervalEdges")
    r = (lo, hi) if irange[1] <= irange[0] else tuple(irange)
    inside = values[(values >= r[0]) & (values <= r[1]) & (values > ISO[0])]
    n = inside.size
    # Voxels of one value cannot be split, so an edge may miss its quantile by the tie AT that
    # quantile (the voxels of the value there), not by the largest tie anywhere: over the full
    # range the zero background (6.8 M voxels) would excuse every edge.
    values_u, tie_counts = np.unique(inside, return_counts=True)
    ordered = np.sort(inside)
    cumulative = np.array([(inside < e).sum() for e in edges[1:-1]])
    targets = n * np.arange(1, L) / L

    def tie_at(v):
        k = np.searchsorted(values_u, v)
        return tie_counts[k] if k < len(values_u) and values_u[k] == v else 0

    allowed = np.array([max(tie_at(ordered[min(n - 1, int(t))]), tie_at(e)) + 0.01 * n / L + ambiguous
                        for t, e in zip(targets, edges[1:-1])])
    excess = np.abs(cumulative - targets) - allowed
    k_worst = int(np.argmax(excess))
    print("Equal Count over %s: edges %s" % (r, np.round(edges, 2)))
    check(excess.max() <= 0.0,
          "Equal Count over [%.0f, %.0f]: each edge is within the tie at its quantile (worst edge %d: "
          "off by %d voxels, allowed %d; %d per interval)"
          % (r[0], r[1], k_worst + 1, abs(cumulative[k_worst] - targets[k_worst]), allowed[k_worst], n // L))
    # Not vacuous: every edge whose quantile lies past the largest tie (the background, over the
    # full range) is held to less than half an interval.
    big = values_u[np.argmax(tie_counts)]
    past = int(((targets < (inside < big).sum()) | (targets > (inside <= big).sum())).sum())
    held = int((allowed < 0.5 * n / L).sum())
    check(held >= past and past >= 3,
          "Equal Count over [%.0f, %.0f]: %d edges held to less than half an interval, of the %d "
          "whose quantile is outside the largest tie" % (r[0], r[1], held, past))
    if irange[1] > irange[0]:
        counts = counts_per_interval(edges, inside)
        uniform = counts_per_interval(np.linspace(r[0], r[1], L + 1), inside)
        spread, spread_u = counts.std() / counts.mean(), uniform.std() / uniform.mean()
        print("voxels per interval, Equal Count:", counts.tolist())
        print("voxels per interval, Uniform:    ", uniform.tolist())
        check(spread < 0.25, "Equal Count gives roughly equal voxel counts (relative spread %.3f)" % spread)
        check(spread < 0.5 * spread_u, "Equal Count is far more even than Uniform (%.3f vs %.3f)"
              % (spread, spread_u))
print("MNI152 proxy checks passed")
