/**
 * @class   vtkProxyImageMapper
 * @brief   Draws a proxy image data set through a small graph of GLSL passes.
 *
 * A thin adapter: the view (camera, clipping range, lights, ParaView's framebuffer and tile),
 * the display's properties and maps go in, and the pass library (Rendering/Core,
 * proxyimages::render::ProxyRenderer, shared with the headless proxyimages-render) runs the
 * graph. This class holds no pass logic.
 *
 * The input is a proxy image data set (Documentation/architecture.md). Each frame runs only the
 * passes that the display calls for, each pass keyed on the inputs it depends on:
 *
 * - view synthesis (layers): when the view camera is not the generating camera (or the proxies
 *   come from the volume distortion camera, which is always undistorted), each depth layer is
 *   undistorted (paper eq. 3) and reprojected (eq. 4) as a mesh: world points and the kept
 *   (non-silhouette, all-hit) triangles are built on the CPU once per proxy set, the vertex
 *   shader projects them; lighting and composite are scissored to the meshes' view box;
 * - normals from depth: when relighting or ambient occlusion is on (proxy space, once per
 *   proxy set);
 * - ambient occlusion: when AmbientOcclusion is on (anisotropic eq. 5 or Unsharp Mask; proxy
 *   space, once per proxy set and AO setting);
 * - lighting: when Relighting is on (Blinn-Phong with the view's lights: light kit or
 *   headlight; view space, on the proxy-space normals);
 * - enhancement: when Enhancement is on (eq. 11; proxy space);
 * - colour prediction (paper 6.3): with Reference colouring, a colour model in the field data
 *   (Color Model filter) and a ScalarOpacityFunction that differs from the generating map
 *   (GenerationOpacityTable), the Reference is replaced by the prediction of the volume
 *   rendering under the new map (proxy space, ProxyColorPrediction_fs.glsl);
 * - composite: always, into the view.
 *
 * Synthesis carries each view pixel's proxy pixel per layer, through which the composite and
 * lighting look up the proxy-space results, so a camera move reruns only synthesis, lighting
 * and composite. A pass that is off is not compiled, allocated or run; a pass reruns only when
 * its key changes. Synthesis, lighting and composite are compiled per feature set and camera
 * models (constants instead of uniform switches: llvmpipe runs both sides of uniform branches). GetPassRuns() and GetShadersCompiled() count what happened, for tests.
 * Up to four depth layers (the first four isovalues) are used.
 */
#ifndef vtkProxyImageMapper_h
#define vtkProxyImageMapper_h

#include "vtkMapper.h"
#include "vtkProxyImagesRepresentationsModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkPiecewiseFunction;
class vtkTextActor;
namespace proxyimages
{
class ProxyCamera;
namespace render
{
struct FrameSettings;
}
}

class VTKPROXYIMAGESREPRESENTATIONS_EXPORT vtkProxyImageMapper : public vtkMapper
{
public:
  static vtkProxyImageMapper* New();
  vtkTypeMacro(vtkProxyImageMapper, vtkMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The passes of the graph. The value is the pass's stable index (counters, PassTimes, the
  /// bits of LastFramePasses); new passes are added at the end. They run in the order
  /// synthesis, volume synthesis, normals, ambient occlusion, lighting, enhancement, composite.
  enum Pass
  {
    SynthesisPass = 0,
    NormalsPass,
    AmbientOcclusionPass,
    LightingPass,
    EnhancementPass,
    CompositePass,
    VolumeSynthesisPass,
    PredictionPass,
    SegmentSynthesisPass,
    ConfidencePass,
    SetLayersPass,
    NumberOfPasses
  };

  enum ColoringMode
  {
    ColorByLayers = 0,
    ColorByReference = 1
  };

  enum OutputMode
  {
    OutputColor = 0,
    OutputEncodedDepth = 1
  };

  enum AOMethodType
  {
    AOAnisotropic = 0,
    AOUnsharpMask = 1
  };

  void Render(vtkRenderer* ren, vtkActor* act) override;
  /// The mapper composites its own layers and draws in the opaque pass, whatever the display's
  /// colour map (vtkMapper would call it translucent when the map's opacity mapping is on).
  bool HasTranslucentPolygonalGeometry() override { return false; }
  void ReleaseGraphicsResources(vtkWindow* win) override;

  /// The bounds of the volume the proxies were made from (field data VolumeBounds).
  double* GetBounds() override;
  using vtkMapper::GetBounds;

  ///@{
  /// What colours the proxies: the depth layers (LayerColors, LayerOpacities) or the stored
  /// Reference volume rendering.
  vtkSetClampMacro(Coloring, int, ColorByLayers, ColorByReference);
  vtkGetMacro(Coloring, int);
  ///@}

  ///@{
  /// Colour (RGB) and opacity of each depth layer. Missing entries default to the display's
  /// maps when it colours by the proxies' array in volume scalar units (ScalarVisibility on,
  /// the colour array named as field data ScalarArrayName, a LookupTable set): the colour map at
  /// the layer's isovalue, and, where the map's opacity mapping is on
  /// (vtkDiscretizableColorTransferFunction::EnableOpacityMapping), its opacity map there.
  /// Otherwise the generating colour map at the isovalue (GenerationColorTable) and an opacity
  /// of 1 for a single layer, 0.5 for several.
  void SetNumberOfLayerColors(int n);
  void SetLayerColor(int i, double r, double g, double b);
  void SetNumberOfLayerOpacities(int n);
  void SetLayerOpacity(int i, double a);
  /// Whether the display's LookupTable and colour array are the volume's maps (see above).
  bool DisplayMapsApply();
  ///@}

  ///@{
  /// Relighting from depth normals with the view's lights (light kit or headlight), Blinn-Phong.
  vtkSetMacro(Relighting, bool);
  vtkGetMacro(Relighting, bool);
  /// Whether relighting also modulates the Reference colouring (default off: the stored
  /// volume rendering shows as rendered; relighting, on by default, lights the layers).
  vtkSetMacro(RelightReference, bool);
  vtkGetMacro(RelightReference, bool);
  vtkSetMacro(Ambient, double);
  vtkSetMacro(Diffuse, double);
  vtkSetMacro(Specular, double);
  vtkSetMacro(SpecularPower, double);
  ///@}

  ///@{
  /// Proxy ambient occlusion.
  vtkSetMacro(AmbientOcclusion, bool);
  vtkGetMacro(AmbientOcclusion, bool);
  vtkSetClampMacro(AOMethod, int, AOAnisotropic, AOUnsharpMask);
  vtkSetMacro(AORadius, double);
  vtkSetMacro(AOStrength, double);
  ///@}

  ///@{
  /// Depth-aware enhancement (eq. 11): lambda, gamma and the kernel radius (world units).
  vtkSetMacro(Enhancement, bool);
  vtkSetMacro(EnhancementStrength, double);
  vtkSetMacro(EnhancementContrast, double);
  vtkSetMacro(EnhancementRadius, double);
  ///@}

  ///@{
  /// Volumetric synthesis of the Reference colouring (paper 4.3.1): on (default), each view ray
  /// of a rotated view coloured by Reference takes the colour of the first point where it lies
  /// behind the proxies' front surface by at most a thickness (what a ray march against that
  /// surface finds, found here by rasterizing that thickened surface: the front layer mesh,
  /// columns where the mesh leaves a pixel's square uncovered, and its back face); off, the
  /// Reference colour is carried by the front depth layer mesh alone (holes at disocclusions).
  /// VolumeSteps sets the thickness: three steps of a VolumeSteps-step march across the volume
  /// bounds' diagonal (3 diagonal / VolumeSteps).
  vtkSetMacro(VolumeSynthesis, bool);
  vtkGetMacro(VolumeSynthesis, bool);
  vtkSetClampMacro(VolumeSteps, int, 8, 1024);
  ///@}

  ///@{
  /// Radiality (paper Fig. 6 b-d), computed from the front depth layer when the proxies are
  /// uploaded. Per pixel the angle between the surface normal (from the depth gradient) and
  /// the proxy ray: 0 where the surface faces the camera, 90 at grazing surfaces and at depth
  /// discontinuities (silhouettes). GetRadialityHistogram(): 18 bins of 5 degrees, fractions of
  /// the pixels with a hit. A rotation by alpha turns the surfaces steeper than 90 - alpha away
  /// from (or into) view, so GetPredictedRotationError(alpha) is the fraction of pixels with an
  /// angle above 90 - alpha, and GetWarningAngle() the smallest rotation (whole degrees) whose
  /// predicted error exceeds RotationErrorThreshold (default 0.2); 180 when none does.
  const double* GetRadialityHistogram() const { return this->RadialityHistogram; }
  double GetPredictedRotationError(double degrees) const;
  double GetWarningAngle() const { return this->WarningAngle; }
  vtkSetClampMacro(RotationErrorThreshold, double, 0.0, 1.0);
  /// The angle (degrees) between the view direction and the generating camera's, last frame.
  double GetViewRotation() const { return this->ViewRotation; }
  /// 1 when the last frame was rotated past the warning angle (the warning was shown).
  int GetRotationWarningShown() const { return this->RotationWarningShown; }
  /// The text actor that shows the warning in the view (set by the representation).
  void SetWarningActor(vtkTextActor* actor) { this->WarningActor = actor; }
  ///@}

  ///@{
  /// Tests: RequestTargetCheck() makes the next frame read back every float render target that
  /// ran (synthesis, normals, AO, lighting, enhancement, volume synthesis, prediction) and count
  /// the values that are NaN or infinite: GetNonFiniteTargetValues() (-1 before any check).
  /// Every check done bumps GetTargetChecks(), so a caller can tell a fresh count from an old one.
  void RequestTargetCheck() { this->CheckTargets = true; }
  int GetNonFiniteTargetValues() const { return this->NonFiniteTargetValues; }
  int GetTargetChecks() const { return this->TargetChecks; }
  ///@}
  ///@{
  /// Largest depth slope (depth change per pixel footprint) that the synthesis mesh bridges;
  /// steeper steps are treated as silhouettes and left open.
  vtkSetMacro(SilhouetteThreshold, double);
  ///@}

  ///@{
  /// An approximation, off (0) by default: the synthesis meshes merge cells of up to
  /// 2^MeshMergeLevels x 2^MeshMergeLevels proxy pixels whose points lie within
  /// MeshMergeTolerance pixel footprints of the cell's two triangles (crack-free; fewer
  /// triangles where the surface is smooth; Documentation/performance.md measures the error).
  vtkSetClampMacro(MeshMergeTolerance, double, 0.0, 1e30);
  vtkSetClampMacro(MeshMergeLevels, int, 1, 12);
  ///@}

  ///@{
  /// Output: colour, or the front depth encoded in 24 bits over DepthEncodingRange (tests).
  vtkSetClampMacro(Output, int, OutputColor, OutputEncodedDepth);
  vtkSetVector2Macro(DepthEncodingRange, double);
  ///@}

  ///@{
  /// Colour prediction (paper 6.3): the opacity map of the display (ParaView's
  /// ScalarOpacityFunction, sampled over GenerationTableRange like the generator's tables).
  /// When it differs from the generating map and the proxies carry a colour model, the
  /// Reference colouring shows the predicted volume rendering (ColorPrediction on, default).
  /// With CheckTargets, the next predicting frame also reads the prediction target back and
  /// compares it with the C++ path (ColorModel::Predict on the same inputs):
  /// GetPredictionMaxDifference() (-1 before any check) and GetPredictionMismatches() (values
  /// more than 1e-3 apart). GetPredictionActive(): 1 when the last frame showed a prediction.
  void SetScalarOpacityFunction(vtkPiecewiseFunction* f);
  vtkSetMacro(ColorPrediction, bool);
  vtkGetMacro(ColorPrediction, bool);
  double GetPredictionMaxDifference() const { return this->PredictionMaxDifference; }
  int GetPredictionMismatches() const { return this->PredictionMismatches; }
  int GetPredictionActive() const { return this->PredictionActive; }
  ///@}

  ///@{
  /// Counters since the last ResetCounters().
  int GetPassRuns(int pass) const;
  int GetPassesRun() const;
  int GetShadersCompiled() const { return this->ShadersCompiled; }
  /// Passes run in the last frame (bit i set for Pass i).
  int GetLastFramePasses() const { return this->LastFramePasses; }
  /// Whether the last frame synthesized the view (1) or showed the proxies as they are (0).
  int GetLastFrameSynthesized() const { return this->LastFrameSynthesized; }
  void ResetCounters();
  ///@}

  ///@{
  /// Profiling: with TimePasses on, each pass that runs is timed between two glFinish calls
  /// and GetPassTimes() gives the last frame's milliseconds per pass (0 for a pass that did not
  /// run). Off by default: the glFinish calls serialise the frame.
  /// Camera sets and depth segments (issue 11): the confidence map over the view, the segment
  /// synthesis's march steps and its resolution reduction (1: every pixel; f: 1/f of the view's
  /// resolution each way, upsampled), at most how many nearest views are merged (1..4).
  vtkSetMacro(ShowConfidence, bool);
  vtkGetMacro(ShowConfidence, bool);
  vtkSetClampMacro(SegmentSteps, int, 8, 4096);
  vtkSetClampMacro(SegmentReduction, int, 1, 8);
  /// The same two while the camera moves: a render whose window asks for more than one frame a
  /// second (ParaView's interactive renders ask for 5, its still renders for 0.002; VTK's
  /// interactor for 15) uses these, and the still render after it the two above.
  vtkSetClampMacro(InteractiveSegmentSteps, int, 8, 4096);
  vtkSetClampMacro(InteractiveSegmentReduction, int, 1, 8);
  int GetLastSegmentSteps() const { return this->LastSegmentSteps; }
  int GetLastSegmentReduction() const { return this->LastSegmentReduction; }
  vtkSetClampMacro(MaxMergedViews, int, 1, 4);
  int GetLastNumberOfChosenViews() const { return this->LastNumberOfChosenViews; }
  int GetLastNearestView() const { return this->LastNearestView; }

  vtkSetMacro(TimePasses, bool);
  vtkGetMacro(TimePasses, bool);
  const double* GetPassTimes() const { return this->PassTimes; }
  ///@}

protected:
  vtkProxyImageMapper();
  ~vtkProxyImageMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// The colour and opacity of each depth layer for this frame (LayerColors, display maps,
  /// generating map; see SetLayerColor).
  void ResolveLayerAppearance(float colors[][3], float* opacities);
  /// The pass library's settings from the display's properties (and its maps).
  void MakeSettings(proxyimages::render::FrameSettings& settings, bool interactive);
  /// The radiality histogram, warning angle and the warning text for this view.
  void UpdateRotationWarning(
    const proxyimages::ProxyCamera& viewCamera, int viewWidth, bool merged);

  int Coloring = ColorByLayers;
  bool Relighting = true;
  bool RelightReference = false;
  double Ambient = 0.0;
  double Diffuse = 1.0;
  double Specular = 0.0;
  double SpecularPower = 100.0;
  bool AmbientOcclusion = false;
  int AOMethod = AOAnisotropic;
  double AORadius = 4.0;
  double AOStrength = 0.8;
  bool Enhancement = false;
  double EnhancementStrength = 0.5;
  double EnhancementContrast = 1.0;
  double EnhancementRadius = 4.0;
  double SilhouetteThreshold = 8.0;
  double MeshMergeTolerance = 0.0;
  int MeshMergeLevels = 1;
  bool VolumeSynthesis = true;
  double RadialityHistogram[18] = {};
  std::vector<double> RadialityAngles; // sorted per-pixel angles (degrees)
  double WarningAngle = 180.0;
  double RotationErrorThreshold = 0.2;
  double ViewRotation = 0.0;
  int RotationWarningShown = 0;
  vtkTextActor* WarningActor = nullptr;
  bool CheckTargets = false;
  int NonFiniteTargetValues = -1;
  int TargetChecks = 0;
  int VolumeSteps = 96;
  int Output = OutputColor;
  double DepthEncodingRange[2] = { 0.0, 1.0 };

  bool ColorPrediction = true;
  double PredictionMaxDifference = -1.0;
  int PredictionMismatches = -1;
  int PredictionActive = 0;

  int ShadersCompiled = 0;
  bool TimePasses = false;
  bool ShowConfidence = false;
  int SegmentSteps = 64;
  int SegmentReduction = 1;
  int InteractiveSegmentSteps = 16;
  int InteractiveSegmentReduction = 4;
  int LastSegmentSteps = 0;
  int LastSegmentReduction = 0;
  int MaxMergedViews = 4;
  int LastNumberOfChosenViews = 0;
  int LastNearestView = -1;
  double PassTimes[NumberOfPasses] = {};
  int LastFramePasses = 0;
  int LastFrameSynthesized = 0;

private:
  vtkProxyImageMapper(const vtkProxyImageMapper&) = delete;
  void operator=(const vtkProxyImageMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
