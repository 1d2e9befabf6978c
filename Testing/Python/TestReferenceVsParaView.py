"""Independent reference (DESIGN.md section 5, tier 4): the generator's Reference proxy against
ParaView's own volume rendering (Representation 'Volume', GPU ray caster, here on Mesa llvmpipe) of
the same volume, camera and maps, with shading off and a black background.

Cases: the MNI152 T1 template with a perspective and an orthographic camera, and an analytic
volume (two smooth Gaussian blobs with a ripple, anisotropic spacing and a non-zero origin) with a
perspective camera. Maps are semi-transparent so that inner structure shows (the test checks that
most of the volume's pixels are neither clear nor opaque). Requirement: PSNR >= 40 dB (8-bit RGB).

What limits the agreement (measured on llvmpipe; the test prints the numbers each run):
- ParaView 5.11 renders image data through vtkMultiBlockVolumeMapper -> vtkSmartVolumeMapper ->
  vtkOpenGLGPUVolumeRayCastMapper with a step of half the smallest spacing and ray jittering on
  (vtkMultiBlockVolumeMapper turns UseJittering on). A plain vtkOpenGLGPUVolumeRayCastMapper at
  that step reproduces ParaView's image (about 61 dB on MNI152, 72 dB on the blobs), and ParaView
  is within about 62 dB of the same mapper at 1/8 voxel: its sampling error is small here.
- The generator is converged too (default step vs 1/8 voxel: about 65 dB on MNI152).
- The residual on MNI152 (about 49 dB perspective, 53 dB orthographic, both generator darker by
  about 0.2-0.6 levels on average) is a bias of the GPU path on 8-bit data: it samples the uint8
  volume from an 8-bit texture and reads values about half a level high. Evidence: with both
  sides at 1/8 voxel, generator vs GPU is ~49 dB on the uint8 volume, ~55 dB when the generator is
  given (volume + 0.5), and ~61 dB when both are given the same volume as float. With a constant
  opacity map the two agree on path length to 0.05%. The generator integrates the trilinear field
  of the stored values, which is the right integral; it does not imitate the texture offset.
- On the float analytic volume the agreement is at the 8-bit floor (about 62 dB, max 1 level).
So 40 dB holds with margin; the fine-sampled float comparison (>= 50 dB) pins the integral.
"""
import os

import numpy as np
from paraview import servermanager
from paraview.simple import (CreateRenderView, Delete, GetColorTransferFunction,
                             GetOpacityTransferFunction, Hide, Render, Show)
import paraview.simple

import proxyimages_testing as pit

check = pit.check
paraview.simple._DisableFirstRenderCameraReset()
pit.load_plugin(globals())
OUT = os.path.join(pit.output_dir(), "reference_vs_paraview")
os.makedirs(OUT, exist_ok=True)

W, H = 256, 256
MIN_PSNR = 40.0


def analytic_volume():
    """Two smooth blobs and a gentle ripple on an anisotropic grid with a non-zero origin."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData

    dims = (72, 60, 48)
    spacing = (0.8, 1.0, 1.25)
    origin = (-20.0, 5.0, 3.0)
    x = origin[0] + spacing[0] * np.arange(dims[0])
    y = origin[1] + spacing[1] * np.arange(dims[1])
    z = origin[2] + spacing[2] * np.arange(dims[2])
    Z, Y, X = np.meshgrid(z, y, x, indexing="ij")  # x fastest in memory
    c = [origin[a] + 0.5 * spacing[a] * (dims[a] - 1) for a in range(3)]
    r1 = ((X - c[0] + 7) / 14.0) ** 2 + ((Y - c[1]) / 16.0) ** 2 + ((Z - c[2]) / 18.0) ** 2
    r2 = ((X - c[0] - 10) / 8.0) ** 2 + ((Y - c[1] - 8) / 9.0) ** 2 + ((Z - c[2] + 6) / 10.0) ** 2
    f = 200.0 * np.exp(-r1) + 150.0 * np.exp(-r2) + 20.0 * np.sin(0.35 * X) * np.cos(0.3 * Y)
    img = vtkImageData()
    img.SetDimensions(dims)
    img.SetSpacing(spacing)
    img.SetOrigin(origin)
    arr = numpy_to_vtk(f.astype(np.float32).ravel(), deep=1)
    arr.SetName("blobs")
    img.GetPointData().SetScalars(arr)
    return img


def set_maps(display, array, lo, hi):
    """Semi-transparent maps that show inner structure; returns (lut, pwf)."""
    lut = GetColorTransferFunction(array)
    pwf = GetOpacityTransferFunction(array)
    lut.ColorSpace = "RGB"
    s = lambda t: lo + t * (hi - lo)
    lut.RGBPoints = [s(0.0), 0.1, 0.1, 0.8, s(0.35), 0.2, 0.8, 0.6, s(0.55), 0.95, 0.55, 0.1,
                     s(1.0), 1.0, 1.0, 1.0]
    pwf.Points = [s(0.0), 0.0, 0.5, 0.0, s(0.2), 0.0, 0.5, 0.0, s(0.45), 0.25, 0.5, 0.0,
                  s(0.6), 0.05, 0.5, 0.0, s(1.0), 0.8, 0.5, 0.0]
    return lut, pwf


def vtk_gpu_render(image, lut, pwf, unit, camera, ds, parallel_scale=None):
    """A plain vtkOpenGLGPUVolumeRayCastMapper rendering with a fixed sample distance and no
    jittering: ParaView's ray caster with its sampling under our control."""
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (object factories)
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkVolume,
                                             vtkVolumeProperty, vtkWindowToImageFilter)
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

    rw = vtkRenderWindow()
    rw.SetOffScreenRendering(1)
    rw.SetMultiSamples(0)
    rw.SetSize(W, H)
    ren = vtkRenderer()
    ren.SetBackground(0, 0, 0)
    rw.AddRenderer(ren)
    mapper = vtkOpenGLGPUVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetLockSampleDistanceToInputSpacing(0)
    mapper.SetSampleDistance(ds)
    mapper.SetUseJittering(0)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(pwf.GetClientSideObject())
    prop.SetColor(lut.GetClientSideObject())
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    prop.SetScalarOpacityUnitDistance(unit)
    vol = vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(prop)
    ren.AddVolume(vol)
    cam = ren.GetActiveCamera()
    cam.SetPosition(camera[0])
    cam.SetFocalPoint(camera[1])
    cam.SetViewUp(camera[2])
    cam.SetViewAngle(camera[3])
    if parallel_scale is not None:
        cam.ParallelProjectionOn()
        cam.SetParallelScale(parallel_scale)
    ren.ResetCameraClippingRange()
    rw.Render()
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(rw)
    w2i.ReadFrontBufferOff()
    w2i.SetInputBufferTypeToRGB()
    w2i.Update()
    out = vtk_to_numpy(w2i.GetOutput().GetPointData().GetScalars()).reshape(H, W, 3).astype(float)
    rw.Finalize()
    return out


def error_report(name, ours, pv, opacity):
    """Prints PSNR, max error, bias and where the error energy sits; saves the three images."""
    diff = ours - pv
    sq = (diff ** 2).sum(axis=2)
    total = sq.sum() + 1e-30
    value = pv.max(axis=2)
    gy, gx = np.gradient(value)
    grad = np.hypot(gx, gy)
    background = (value == 0) & (ours.max(axis=2) == 0)
    covered = ~background
    edge = covered & (grad >= np.percentile(grad[covered], 90))
    dense = covered & ~edge & (opacity > 0.9)
    p = pit.psnr(ours, pv)
    print("[%s] PSNR %.2f dB, max |error| %d levels, mean signed error (ours - ParaView) per channel %s"
          % (name, p, np.abs(diff).max(), np.round(diff.reshape(-1, 3).mean(axis=0), 3)))
    print("[%s] pixels: %.1f%% covered; |error| histogram (levels 0,1,2,3,4+): %s"
          % (name, 100 * covered.mean(),
             [int(v) for v in np.bincount(np.minimum(np.abs(diff).max(axis=2).astype(int), 4).ravel(),
                                          minlength=5)]))
    print("[%s] error energy: %.1f%% on the steepest 10%% of image gradients (%.1f%% of covered "
          "pixels), %.1f%% in opaque (>0.9) interior, %.1f%% elsewhere inside, %.1f%% in background"
          % (name, 100 * sq[edge].sum() / total, 100 * edge.sum() / max(covered.sum(), 1),
             100 * sq[dense].sum() / total, 100 * sq[covered & ~edge & ~dense].sum() / total,
             100 * sq[background].sum() / total))
    pit.save_png(os.path.join(OUT, name + "_paraview.png"), pv)
    pit.save_png(os.path.join(OUT, name + "_reference.png"), ours)
    pit.save_png(os.path.join(OUT, name + "_diff_x16.png"), np.abs(diff) * 16)
    return p


def float_copy(image, shift=0.0):
    from vtkmodules.vtkImagingCore import vtkImageShiftScale

    f = vtkImageShiftScale()
    f.SetInputData(image)
    f.SetShift(shift)
    f.SetOutputScalarTypeToFloat()
    f.Update()
    return f.GetOutput()


def generator_image(gen, producer, ds):
    gen.Input = producer
    gen.SampleDistance = ds
    _, arrays = pit.fetch_arrays(gen)
    return pit.quantize(arrays["Reference"][..., :3])


def sampling_study(name, image, producer, gen, lut, pwf, unit, view, p_main, parallel_scale):
    """Where the residual comes from: ParaView's own sampling, 8-bit textures, or the integral."""
    fine = 0.125 * min(abs(s) for s in image.GetSpacing())
    half = 4.0 * fine
    cam = (list(view.CameraPosition), list(view.CameraFocalPoint), list(view.CameraViewUp),
           view.CameraViewAngle)
    pv = pit.capture_view(view)
    ours = generator_image(gen, producer, 0.0)
    vtk_half = vtk_gpu_render(image, lut, pwf, unit, cam, half, parallel_scale)
    vtk_fine = vtk_gpu_render(image, lut, pwf, unit, cam, fine, parallel_scale)
    ours_fine = generator_image(gen, producer, fine)
    print("[%s] sampling study (PSNR, dB; 'VTK' is a plain vtkOpenGLGPUVolumeRayCastMapper, no jitter):" % name)
    print("  VTK at half spacing vs ParaView (half spacing, jittered):     %.2f" % pit.psnr(vtk_half, pv))
    print("  ParaView vs VTK at 1/8 spacing:                               %.2f" % pit.psnr(pv, vtk_fine))
    print("  generator (default step) vs generator at 1/8 spacing:         %.2f" % pit.psnr(ours, ours_fine))
    print("  generator at 1/8 vs VTK at 1/8 spacing:                       %.2f" % pit.psnr(ours_fine, vtk_fine))
    keep = [producer]
    if image.GetPointData().GetScalars().GetDataType() != 10:  # not float: textures of 8/16 bits
        # The GPU path samples an integer texture; the same volume as float removes that step.
        as_float = float_copy(image)
        fprod = pit.producer_for(as_float, name + "_float")
        keep.append(fprod)
        vtk_fine_f = vtk_gpu_render(as_float, lut, pwf, unit, cam, fine, parallel_scale)
        ours_fine_f = generator_image(gen, fprod, fine)
        shifted = pit.producer_for(float_copy(image, 0.5), name + "_shifted")
        keep.append(shifted)
        ours_fine_shift = generator_image(gen, shifted, fine)
        print("  generator at 1/8 on (volume + 0.5) vs VTK at 1/8 on the %s volume: %.2f"
              % (image.GetPointData().GetScalars().GetDataTypeAsString(), pit.psnr(ours_fine_shift, vtk_fine)))
        print("  same volume as float: generator at 1/8 vs VTK at 1/8:        %.2f"
              % pit.psnr(ours_fine_f, vtk_fine_f))
        vtk_fine, ours_fine = vtk_fine_f, ours_fine_f
    p_fine = pit.psnr(ours_fine, vtk_fine)
    pit.save_png(os.path.join(OUT, name + "_vtkgpu_fine.png"), vtk_fine)
    pit.save_png(os.path.join(OUT, name + "_reference_fine.png"), ours_fine)
    gen.Input = keep[0]
    gen.SampleDistance = 0.0
    for extra in keep[1:]:
        Delete(extra)
    # The two ray casters compute the same integral: sampled finely, on a float texture, they
    # agree far better than either agrees with ParaView's coarser, jittered image.
    check(p_fine >= 50.0, "[%s] fine-sampled generator vs fine-sampled VTK GPU mapper (float "
          "volume): %.2f dB >= 50 dB" % (name, p_fine))
    check(p_fine >= p_main - 0.5, "[%s] the agreement does not drop when both sample finely "
          "(%.2f vs %.2f dB; equal only at the 8-bit floor)" % (name, p_fine, p_main))


def compare(name, image, unit, camera_offset, parallel=False, convergence=False):
    producer = pit.producer_for(image, name)
    array = image.GetPointData().GetScalars().GetName()
    lo, hi = image.GetScalarRange()
    b = image.GetBounds()
    center = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    diag = np.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)

    view = CreateRenderView()
    view.ViewSize = [W, H]
    view.OrientationAxesVisibility = 0
    if "UseColorPaletteForBackground" in view.ListProperties():
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0
    view.EnableRenderOnInteraction = 0
    display = Show(producer, view)
    display.SetRepresentationType("Volume")
    display.VolumeRenderingMode = "GPU Based"
    display.Shade = 0
    display.ScalarOpacityUnitDistance = unit
    lut, pwf = set_maps(display, array, lo, hi)
    display.ColorArrayName = ["POINTS", array]

    position = [center[i] + camera_offset[i] * diag for i in range(3)]
    view_up = [0.0, 0.0, 1.0]
    view.CameraPosition = position
    view.CameraFocalPoint = center
    view.CameraViewUp = view_up
    view.CameraViewAngle = 30.0
    parallel_scale = 0.45 * diag
    view.CameraParallelProjection = 1 if parallel else 0
    view.CameraParallelScale = parallel_scale
    pv = pit.capture_view(view)

    gen = ProxyImages(Input=producer)
    gen.CameraModel = "Orthographic" if parallel else "Perspective"
    gen.CameraPosition = view.CameraPosition
    gen.CameraFocalPoint = view.CameraFocalPoint
    gen.CameraViewUp = view.CameraViewUp
    gen.CameraViewAngle = view.CameraViewAngle
    gen.CameraParallelScale = view.CameraParallelScale
    gen.ImageSize = [W, H]
    gen.ScalarOpacityFunction = pwf
    gen.ColorTransferFunction = lut
    gen.ScalarOpacityUnitDistance = display.ScalarOpacityUnitDistance
    gen.NumberOfIntervals = 4
    _, arrays = pit.fetch_arrays(gen)
    ref = arrays["Reference"]
    opacity = arrays["Opacity"][..., 0]
    check(np.allclose(ref[..., 3], opacity, atol=1e-5), "[%s] Reference alpha equals Opacity" % name)
    # Premultiplied RGBA over black: the composite is the colour itself.
    ours = pit.quantize(ref[..., :3])

    covered = opacity > 1e-3
    check(covered.mean() > 0.1, "[%s] the volume covers %.0f%% of the image" % (name, 100 * covered.mean()))
    translucent = ((opacity > 0.1) & (opacity < 0.9)).sum() / max(covered.sum(), 1)
    check(translucent > 0.2, "[%s] the maps are semi-transparent: %.0f%% of covered pixels have "
          "opacity in (0.1, 0.9)" % (name, 100 * translucent))
    check((pv.max(axis=2) > 0).mean() > 0.1, "[%s] ParaView's image is not blank" % name)

    p = error_report(name, ours, pv, opacity)
    check(p >= MIN_PSNR, "[%s] Reference vs ParaView: PSNR %.2f dB >= %.0f dB" % (name, p, MIN_PSNR))

    if convergence:
        sampling_study(name, image, producer, gen, lut, pwf, unit, view, p,
                       parallel_scale if parallel else None)

    Delete(gen)
    Hide(producer, view)
    Delete(view)
    Delete(producer)
    return p


results = {}
mni = pit.read_mni152()
results["mni_perspective"] = compare("mni_perspective", mni, 12.0, [0.55, -0.95, 0.4], convergence=True)
results["mni_orthographic"] = compare("mni_orthographic", mni, 12.0, [0.0, -1.6, 0.0], parallel=True)
results["blobs_perspective"] = compare("blobs_perspective", analytic_volume(), 3.0, [-0.9, -1.1, 0.6],
                                       convergence=True)
print("summary:", ", ".join("%s %.2f dB" % kv for kv in results.items()))
print("images in", OUT)
