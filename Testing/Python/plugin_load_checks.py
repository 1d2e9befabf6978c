"""Checks shared by TestPluginLoads.py (pvpython) and TestBatchPluginLoads.py (pvbatch): the plugin
loads, the Proxy Images filter exists with the documented pvpython API, sits in the "Proxy Images"
menu category, and runs on ParaView's Wavelet source giving the contract's arrays and field data."""
import numpy as np

import proxyimages_testing as pit

PROPERTY_NAMES = [
    "Input", "Scalars", "CameraModel", "CameraPosition", "CameraFocalPoint", "CameraViewUp",
    "CameraViewAngle", "CameraParallelScale", "DistortionStrength", "ImageSize", "IsoValues",
    "NumberOfIntervals", "IntervalRange", "IntervalSpacing", "UniformIntervalShare",
    "AttenuationExponent", "ScalarOpacityFunction",
    "ColorTransferFunction", "ScalarOpacityUnitDistance", "SampleDistance", "GenerateDepth",
    "GenerateAttenuation", "GenerateReference", "AttenuationBinning",
]
FIELD_NAMES = [
    "CameraModel", "CameraPosition", "CameraFocalPoint", "CameraViewUp", "CameraViewAngle",
    "CameraParallelScale", "DistortionStrength", "IntervalEdges", "IsoValues", "ScalarRange",
    "ScalarOpacityUnitDistance", "SampleDistance", "VolumeBounds", "AttenuationBinning",
]


def menu_categories(prototype):
    """The ShowInMenu categories of a proxy definition's hints."""
    hints = prototype.GetHints()
    if hints is None:
        return []
    cats = []
    for i in range(hints.GetNumberOfNestedElements()):
        e = hints.GetNestedElement(i)
        if e.GetName() == "ShowInMenu":
            cats.append(e.GetAttribute("category"))
    return cats


def run(ns):
    from paraview import servermanager
    from paraview.simple import Wavelet

    pit.load_plugin(ns)
    check = pit.check
    check("ProxyImages" in ns, "the plugin defines ProxyImages() in paraview.simple")

    pxm = servermanager.ProxyManager()
    proto = pxm.GetPrototypeProxy("filters", "ProxyImages")
    check(proto is not None, "the 'filters' group has a ProxyImages prototype")
    check(proto.GetXMLLabel() == "Proxy Images", "its label is 'Proxy Images' (got %r)" % proto.GetXMLLabel())
    cats = menu_categories(proto)
    check("Proxy Images" in cats, "ShowInMenu category is 'Proxy Images' (got %r)" % cats)

    ProxyImages = ns["ProxyImages"]
    wavelet = Wavelet(WholeExtent=[-12, 12, -10, 10, -8, 8])
    wavelet.UpdatePipeline()  # array-list domains pick their default from the input's information
    gen = ProxyImages(Input=wavelet)
    names = gen.ListProperties()
    missing = [p for p in PROPERTY_NAMES if p not in names]
    check(not missing, "every documented property exists (missing: %s)" % missing)
    cam_models = gen.GetProperty("CameraModel").Available
    check(cam_models == ["Perspective", "Orthographic", "Volume Distortion"],
          "CameraModel offers Perspective, Orthographic, Volume Distortion (got %r)" % cam_models)
    spacing = gen.GetProperty("IntervalSpacing").Available
    check(spacing == ["Uniform", "Equal Count", "Equal Attenuation"],
          "IntervalSpacing offers Uniform, Equal Count, Equal Attenuation (got %r)" % spacing)
    check(abs(gen.UniformIntervalShare - 0.2) < 1e-12 and abs(gen.AttenuationExponent - 0.25) < 1e-12,
          "UniformIntervalShare and AttenuationExponent default to 0.2 and 0.25 (got %r, %r)"
          % (gen.UniformIntervalShare, gen.AttenuationExponent))
    binning = gen.GetProperty("AttenuationBinning").Available
    check(binning == ["Pre-Integrated", "Per Sample"],
          "AttenuationBinning offers Pre-Integrated, Per Sample (got %r)" % binning)
    check(list(gen.ImageSize) == [512, 512], "ImageSize defaults to 512 512")
    check(gen.NumberOfIntervals == 16, "NumberOfIntervals defaults to 16")
    check(gen.Scalars[1] == "RTData", "Scalars defaults to the active scalars RTData (got %r)" % (gen.Scalars,))

    gen.ImageSize = [64, 48]
    gen.NumberOfIntervals = 8
    gen.IsoValues = [100.0, 150.0]
    for model in ["Perspective", "Orthographic", "Volume Distortion"]:
        gen.CameraModel = model
        data, arrays = pit.fetch_arrays(gen)
        dims = data.GetDimensions()
        check(dims == (64, 48, 1), "%s: output is 64x48x1 (got %s)" % (model, dims))
        expected = {"Depth": 2, "Attenuation": 8, "Opacity": 1, "Reference": 4}
        if model == "Volume Distortion":
            expected["Distortion"] = 2
        for name, comps in expected.items():
            check(name in arrays and arrays[name].shape[2] == comps,
                  "%s: array %s with %d components" % (model, name, comps))
        check(("Distortion" in arrays) == (model == "Volume Distortion"),
              "%s: Distortion only for the volume distortion camera" % model)
        for name, a in arrays.items():
            check(np.all(np.isfinite(a)), "%s: %s is finite" % (model, name))
        op = arrays["Opacity"][..., 0]
        check(op.max() > 0.05, "%s: the wavelet is visible (max opacity %.3f)" % (model, op.max()))
        hit = (arrays["Depth"] >= 0).mean()
        check(hit > 0.05, "%s: some rays cross the isovalues (%.1f%%)" % (model, 100 * hit))
        att_sum = arrays["Attenuation"].sum(axis=2)
        check(np.abs(att_sum - op).max() <= 1e-5, "%s: attenuation sums to opacity" % model)
        for f in FIELD_NAMES:
            pit.field_array(data, f)
        check(pit.field_array(data, "CameraModel") == [model], "%s: field data complete, CameraModel recorded" % model)
        edges = pit.field_array(data, "IntervalEdges")
        check(len(edges) == 9 and np.all(np.diff(edges) > 0), "%s: 9 increasing interval edges" % model)
        check(np.allclose(pit.field_array(data, "IsoValues"), [100, 150]), "%s: IsoValues in field data" % model)
    print("plugin checks passed")
