#include "vtkProxyImageMapper.h"

#include "vtkCamera.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkProxyImageCompositingDepth.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtk_glew.h"

#include "ProxyFieldData.h"
#include "ProxyGeometry.h"
#include "ProxyRenderer.h"
#include "ProxySetImport.h"
#include "VtkFrameView.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

// The mapper's pass indices are the pass library's.
static_assert(vtkProxyImageMapper::SynthesisPass == proxyimages::render::PassSynthesis &&
    vtkProxyImageMapper::NormalsPass == proxyimages::render::PassNormals &&
    vtkProxyImageMapper::AmbientOcclusionPass == proxyimages::render::PassAmbientOcclusion &&
    vtkProxyImageMapper::LightingPass == proxyimages::render::PassLighting &&
    vtkProxyImageMapper::EnhancementPass == proxyimages::render::PassEnhancement &&
    vtkProxyImageMapper::CompositePass == proxyimages::render::PassComposite &&
    vtkProxyImageMapper::VolumeSynthesisPass == proxyimages::render::PassVolumeSynthesis &&
    vtkProxyImageMapper::PredictionPass == proxyimages::render::PassPrediction &&
    vtkProxyImageMapper::SegmentSynthesisPass == proxyimages::render::PassSegmentSynthesis &&
    vtkProxyImageMapper::ConfidencePass == proxyimages::render::PassConfidence &&
    vtkProxyImageMapper::SetLayersPass == proxyimages::render::PassSetLayers &&
    vtkProxyImageMapper::NumberOfPasses == proxyimages::render::NumberOfPasses,
  "vtkProxyImageMapper::Pass must match proxyimages::render::PassId");

namespace render = proxyimages::render;
using proxyimages::CameraModelType;
using proxyimages::CameraSpec;
using proxyimages::ProxyCamera;

// The adapter's state: the proxies as the pass library sees them, the library's renderer, and
// what the display keeps between frames (layer appearance, the sampled opacity map, the
// radiality for the rotation warning).
class vtkProxyImageMapper::vtkInternals
{
public:
  render::ProxyRenderer Renderer;
  render::ProxySet Set;
  // A camera set (vtkMultiBlockDataSet input) instead of Set; Current is the proxy image the
  // per-proxy state (radiality, layer colours, opacity map) is read from: Set, or the set's
  // view nearest to the last frame's camera.
  render::ProxyViewSet Views;
  bool IsSet = false;
  const render::ProxySet* Current = &Set;
  vtkDataObject* Uploaded = nullptr;
  vtkMTimeType UploadedMTime = 0;
  bool Valid = false;
  // What the radiality histogram and the warning angle were made for: proxy version,
  // silhouette threshold, rotation error threshold (-1: not yet).
  double RadialityKey[3] = { -1.0, -1.0, -1.0 };
  std::vector<double> LayerColors;
  std::vector<double> LayerOpacities;
  vtkSmartPointer<vtkPiecewiseFunction> OpacityFunction; // the display's opacity map
  // The display's map as last sampled (key: proxy version and the function's MTime).
  double OpacityKey[2] = { -1.0, -1.0 };
  std::vector<float> OpacityTable;
  int Runs[render::NumberOfPasses] = {};
  std::string LastError;
  // Depth for IceT's Z-buffer compositing of server ranks (the composite writes colour only).
  vtkNew<vtkProxyImageCompositingDepth> CompositingDepth;

  /// Reads the input into Set when it changed; false when it is not proxies.
  bool Upload(vtkProxyImageMapper* self, vtkDataObject* input);
  /// The view as the pass library takes it: camera, clipping range, viewport, lights, target.
  static bool MakeView(vtkRenderer* ren, render::FrameView& view);
  /// The display's opacity map sampled like the generator's table (only when it changed).
  void SampleOpacity(render::FrameSettings& s);
};

bool vtkProxyImageMapper::vtkInternals::Upload(vtkProxyImageMapper* self, vtkDataObject* input)
{
  if (input == this->Uploaded && input->GetMTime() == this->UploadedMTime)
  {
    return this->Valid;
  }
  this->Uploaded = input;
  this->UploadedMTime = input->GetMTime();
  this->Set.Version += 1.0;
  std::string error, warning;
  this->IsSet = vtkMultiBlockDataSet::SafeDownCast(input) != nullptr;
  this->Current = &this->Set;
  if (this->IsSet)
  {
    this->Valid = render::ImportProxyViewSet(input, this->Set.Version, this->Views, error, warning);
    this->Current = this->Valid ? &this->Views.Views.front() : &this->Set;
  }
  else
  {
    this->Views = render::ProxyViewSet();
    this->Valid = vtkImageData::SafeDownCast(input) &&
      render::ImportProxySet(vtkImageData::SafeDownCast(input), this->Set, error, warning);
    error = error.empty() ? "input is not a proxy image data set" : error;
  }
  if (!this->Valid)
  {
    vtkErrorWithObjectMacro(self, << error);
  }
  else if (!warning.empty())
  {
    vtkWarningWithObjectMacro(self, << warning);
  }
  return this->Valid;
}

bool vtkProxyImageMapper::vtkInternals::MakeView(vtkRenderer* ren, render::FrameView& view)
{
  int vw, vh;
  ren->GetTiledSizeAndOrigin(&vw, &vh, &view.ViewportX, &view.ViewportY);
  if (vw < 2 || vh < 2)
  {
    return false;
  }
  render::CameraFromVTK(ren->GetActiveCamera(), vw, vh, view);
  // ParaView's lights as the view uses them: the light kit (key, fill, back and head lights,
  // camera lights) and the headlight.
  render::LightsFromVTK(ren, view.Lights);
  // The composite draws into ParaView's framebuffer, within its tile's scissor box.
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  GLint fb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fb);
  view.TargetFramebuffer = static_cast<unsigned int>(fb);
  view.HasScissor = ostate->GetEnumState(GL_SCISSOR_TEST);
  if (view.HasScissor)
  {
    ostate->vtkglGetIntegerv(GL_SCISSOR_BOX, view.Scissor);
  }
  return true;
}

void vtkProxyImageMapper::vtkInternals::SampleOpacity(render::FrameSettings& s)
{
  vtkPiecewiseFunction* f = this->OpacityFunction;
  if (!this->Current->HasModel || !f || f->GetSize() <= 0 || this->Current->GenerationOpacity.empty())
  {
    return;
  }
  const double key[2] = { this->Current->Version, static_cast<double>(f->GetMTime()) };
  if (key[0] != this->OpacityKey[0] || key[1] != this->OpacityKey[1])
  {
    this->OpacityKey[0] = key[0];
    this->OpacityKey[1] = key[1];
    this->OpacityTable.resize(this->Current->GenerationOpacity.size());
    f->GetTable(this->Current->OpacityRange[0], this->Current->OpacityRange[1],
      static_cast<int>(this->OpacityTable.size()), this->OpacityTable.data());
  }
  s.OpacityTable = this->OpacityTable;
  s.OpacityTableKey = key[1];
}

vtkStandardNewMacro(vtkProxyImageMapper);

vtkProxyImageMapper::vtkProxyImageMapper()
  : Internals(new vtkInternals)
{
}

vtkProxyImageMapper::~vtkProxyImageMapper()
{
  // GL objects left (no ReleaseGraphicsResources with the context current) are abandoned, not
  // deleted: their context is gone or not current.
  this->Internals->Renderer.Abandon();
}

int vtkProxyImageMapper::FillInputPortInformation(int, vtkInformation* info)
{
  // A proxy image data set or a camera set of them (checked by the import).
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

bool vtkProxyImageMapper::DisplayMapsApply()
{
  const auto& in = *this->Internals;
  return this->ScalarVisibility && this->LookupTable && this->ArrayName && *this->ArrayName &&
    !in.Current->ScalarArrayName.empty() && in.Current->ScalarArrayName == this->ArrayName;
}

void vtkProxyImageMapper::ResolveLayerAppearance(float colors[][3], float* opacities)
{
  const auto& in = *this->Internals;
  // The display's maps apply when it is coloured by the proxies' array in volume scalar units
  // (named after the volume's array, so its maps are the volume display's): the colour map at
  // each isovalue, and its opacity map there when the map's opacity mapping is on (as a surface
  // display of that array would show it).
  const bool displayMaps = this->DisplayMapsApply();
  auto* dctf = vtkDiscretizableColorTransferFunction::SafeDownCast(this->LookupTable);
  vtkPiecewiseFunction* displayOpacity =
    displayMaps && dctf && dctf->GetEnableOpacityMapping() ? dctf->GetScalarOpacityFunction() : nullptr;
  for (int l = 0; l < render::MaxLayers; ++l)
  {
    double c[3] = { 1.0, 1.0, 1.0 };
    const bool hasIso = l < static_cast<int>(in.Current->IsoValues.size());
    const auto& lc = in.LayerColors;
    if (static_cast<int>(lc.size()) >= 3 * (l + 1) && lc[3 * l] >= 0.0)
    {
      std::copy(lc.begin() + 3 * l, lc.begin() + 3 * l + 3, c);
    }
    else if (displayMaps && hasIso)
    {
      this->LookupTable->GetColor(in.Current->IsoValues[l], c);
    }
    else if (in.Current->GenerationColors.size() >= 3 * 256 && hasIso)
    {
      const double span = in.Current->GenerationRange[1] - in.Current->GenerationRange[0];
      const double x = span > 0.0 ? (in.Current->IsoValues[l] - in.Current->GenerationRange[0]) / span : 0.0;
      const int idx = std::min(255, std::max(0, static_cast<int>(std::lround(x * 255.0))));
      std::copy(in.Current->GenerationColors.begin() + 3 * idx, in.Current->GenerationColors.begin() + 3 * idx + 3, c);
    }
    const auto& lo = in.LayerOpacities;
    double a = in.Current->NumLayers > 1 ? 0.5 : 1.0;
    if (static_cast<int>(lo.size()) > l && lo[l] >= 0.0)
    {
      a = std::min(1.0, lo[l]);
    }
    else if (displayOpacity && hasIso)
    {
      a = std::min(1.0, std::max(0.0, displayOpacity->GetValue(in.Current->IsoValues[l])));
    }
    for (int k = 0; k < 3; ++k)
    {
      colors[l][k] = static_cast<float>(std::min(1.0, std::max(0.0, c[k])));
    }
    opacities[l] = static_cast<float>(a);
  }
}

void vtkProxyImageMapper::SetScalarOpacityFunction(vtkPiecewiseFunction* f)
{
  if (this->Internals->OpacityFunction != f)
  {
    this->Internals->OpacityFunction = f;
    this->Modified();
  }
}

void vtkProxyImageMapper::SetNumberOfLayerColors(int n)
{
  this->Internals->LayerColors.assign(3 * std::max(n, 0), -1.0);
  this->Modified();
}

void vtkProxyImageMapper::SetLayerColor(int i, double r, double g, double b)
{
  auto& c = this->Internals->LayerColors;
  if (i < 0)
  {
    return;
  }
  if (static_cast<int>(c.size()) < 3 * (i + 1))
  {
    c.resize(3 * (i + 1), -1.0);
  }
  c[3 * i] = r;
  c[3 * i + 1] = g;
  c[3 * i + 2] = b;
  this->Modified();
}

void vtkProxyImageMapper::SetNumberOfLayerOpacities(int n)
{
  this->Internals->LayerOpacities.assign(std::max(n, 0), -1.0);
  this->Modified();
}

void vtkProxyImageMapper::SetLayerOpacity(int i, double a)
{
  auto& o = this->Internals->LayerOpacities;
  if (i < 0)
  {
    return;
  }
  if (static_cast<int>(o.size()) < i + 1)
  {
    o.resize(i + 1, -1.0);
  }
  o[i] = a;
  this->Modified();
}

int vtkProxyImageMapper::GetPassRuns(int pass) const
{
  return this->Internals->Renderer.PassRuns(pass);
}

int vtkProxyImageMapper::GetPassesRun() const
{
  int n = 0;
  for (int p = 0; p < NumberOfPasses; ++p)
  {
    n += this->Internals->Renderer.PassRuns(p);
  }
  return n;
}

void vtkProxyImageMapper::ResetCounters()
{
  this->Internals->Renderer.ResetCounters();
  this->ShadersCompiled = 0;
}

double* vtkProxyImageMapper::GetBounds()
{
  vtkDataObject* object = this->GetInputDataObject(0, 0);
  vtkImageData* input = vtkImageData::SafeDownCast(object);
  if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(object))
  {
    // A camera set: its first view's bounds (all views share the volume's).
    input = blocks->GetNumberOfBlocks() > 0 ? vtkImageData::SafeDownCast(blocks->GetBlock(0)) : nullptr;
  }
  double b[6];
  std::string error;
  if (input && proxyimages::fielddata::ReadVolumeBounds(input->GetFieldData(), b, error))
  {
    std::copy(b, b + 6, this->Bounds);
  }
  else
  {
    vtkMath::UninitializeBounds(this->Bounds);
  }
  return this->Bounds;
}

void vtkProxyImageMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  if (auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(win))
  {
    renWin->MakeCurrent();
    this->Internals->Renderer.ReleaseGraphics();
    this->Internals->CompositingDepth->ReleaseGraphicsResources(win);
  }
  this->Modified();
}

void vtkProxyImageMapper::UpdateRotationWarning(
  const ProxyCamera& viewCam, int viewWidth, bool merged)
{
  auto& in = *this->Internals;
  const ProxyCamera proxyCam(in.Current->Camera);
  // The histogram per proxy set and silhouette threshold (the threshold decides which depth
  // steps are silhouettes), the warning angle per histogram and error threshold.
  if (in.RadialityKey[0] != in.Current->Version || in.RadialityKey[1] != this->SilhouetteThreshold)
  {
    in.RadialityKey[0] = in.Current->Version;
    in.RadialityKey[1] = this->SilhouetteThreshold;
    in.RadialityKey[2] = -1.0;
    this->RadialityAngles = render::RadialityAngles(*in.Current, proxyCam, this->SilhouetteThreshold);
    std::fill(this->RadialityHistogram, this->RadialityHistogram + 18, 0.0);
    for (double a : this->RadialityAngles)
    {
      this->RadialityHistogram[std::min(17, static_cast<int>(a / 5.0))] +=
        1.0 / static_cast<double>(this->RadialityAngles.size());
    }
  }
  if (in.RadialityKey[2] != this->RotationErrorThreshold)
  {
    in.RadialityKey[2] = this->RotationErrorThreshold;
    this->WarningAngle = 180.0;
    for (int a = 1; a <= 180; ++a)
    {
      if (this->GetPredictedRotationError(a) > this->RotationErrorThreshold)
      {
        this->WarningAngle = a;
        break;
      }
    }
  }
  this->ViewRotation = vtkMath::DegreesFromRadians(
    std::acos(std::max(-1.0, std::min(1.0, glm::dot(viewCam.Forward(), proxyCam.Forward())))));
  const int warn = !merged && this->ViewRotation > this->WarningAngle ? 1 : 0;
  if (warn && !this->RotationWarningShown)
  {
    vtkWarningMacro(<< "the view is rotated " << static_cast<int>(this->ViewRotation)
                    << " degrees from the generating camera; the radiality of these proxies "
                       "predicts a large error past "
                    << this->WarningAngle << " degrees");
  }
  this->RotationWarningShown = warn;
  if (this->WarningActor)
  {
    char text[256];
    snprintf(text, sizeof(text),
      "Proxy Image: rotated %.0f deg\n"
      "large error past %.0f deg (%.0f%% of pixels)",
      this->ViewRotation, this->WarningAngle,
      100.0 * this->GetPredictedRotationError(this->ViewRotation));
    // The actor stays visible (the renderer picks its visible props before this mapper runs,
    // and the text actor lays out after it): no warning is an empty text. Its size follows the
    // view's width, so that the longer line (about 45 characters) fits small views too.
    this->WarningActor->SetInput(warn ? text : "");
    this->WarningActor->GetTextProperty()->SetFontSize(std::max(8, std::min(14, viewWidth / 26)));
  }
}

void vtkProxyImageMapper::MakeSettings(render::FrameSettings& s, bool interactive)
{
  s.Colors = this->Coloring == ColorByReference ? render::Coloring::Reference
                                                : render::Coloring::Layers;
  s.Relighting = this->Relighting;
  s.RelightReference = this->RelightReference;
  s.Ambient = this->Ambient;
  s.Diffuse = this->Diffuse;
  s.Specular = this->Specular;
  s.SpecularPower = this->SpecularPower;
  s.AmbientOcclusion = this->AmbientOcclusion;
  s.AO = static_cast<render::AOMethod>(this->AOMethod);
  s.AORadius = this->AORadius;
  s.AOStrength = this->AOStrength;
  s.Enhancement = this->Enhancement;
  s.EnhancementStrength = this->EnhancementStrength;
  s.EnhancementContrast = this->EnhancementContrast;
  s.EnhancementRadius = this->EnhancementRadius;
  s.SilhouetteThreshold = this->SilhouetteThreshold;
  s.VolumeSynthesis = this->VolumeSynthesis;
  s.VolumeSteps = this->VolumeSteps;
  s.MeshMergeTolerance = this->MeshMergeTolerance;
  s.MeshMergeLevels = this->MeshMergeLevels;
  s.Output = static_cast<render::OutputMode>(this->Output);
  s.DepthEncodingRange[0] = this->DepthEncodingRange[0];
  s.DepthEncodingRange[1] = this->DepthEncodingRange[1];
  s.ColorPrediction = this->ColorPrediction;
  s.CheckTargets = this->CheckTargets;
  s.TimePasses = this->TimePasses;
  s.ShowConfidence = this->ShowConfidence;
  s.SegmentSteps = interactive ? this->InteractiveSegmentSteps : this->SegmentSteps;
  s.SegmentReduction = interactive ? this->InteractiveSegmentReduction : this->SegmentReduction;
  this->LastSegmentSteps = s.SegmentSteps;
  this->LastSegmentReduction = s.SegmentReduction;
  s.MaxMergedViews = this->MaxMergedViews;
  this->ResolveLayerAppearance(s.LayerColors, s.LayerOpacities);
  this->Internals->SampleOpacity(s);
}

void vtkProxyImageMapper::Render(vtkRenderer* ren, vtkActor* actor)
{
  auto& in = *this->Internals;
  this->LastFramePasses = 0;
  this->LastFrameSynthesized = 0;
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  if (!input || !vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) ||
    !in.Upload(this, input))
  {
    return;
  }
  render::FrameView view;
  if (!vtkInternals::MakeView(ren, view))
  {
    return;
  }
  render::FrameSettings settings;
  // An interactive render (the camera moving) asks for more than one frame a second.
  this->MakeSettings(settings, ren->GetRenderWindow()->GetDesiredUpdateRate() > 1.0);
  render::FrameStats stats;
  const int compiledBefore = in.Renderer.ShadersCompiled();
  const bool drawn = in.IsSet ? in.Renderer.Render(in.Views, view, settings, stats)
                              : in.Renderer.Render(in.Set, view, settings, stats);
  if (in.IsSet && !stats.ChosenViews.empty())
  {
    in.Current = &in.Views.Views[stats.ChosenViews.front()];
  }
  if (drawn && vtkProxyImageCompositingDepth::Needed(ren))
  {
    // Server ranks composited by depth: without depth IceT drops every proxy pixel.
    in.CompositingDepth->Write(
      ren, vtkProxyImageCompositingDepth::NearestDepth(ren, actor ? actor->GetBounds() : this->GetBounds()));
  }
  // The rotation warning for the proxies drawn (a set's nearest view): after the frame, which
  // chose that view (the text actor draws after this mapper). Merged segments are not the layer
  // synthesis whose error the radiality predicts: no warning then.
  this->UpdateRotationWarning(ProxyCamera(view.Camera), view.Camera.Width, stats.MergedSegments);
  this->LastNumberOfChosenViews = static_cast<int>(stats.ChosenViews.size());
  this->LastNearestView = stats.ChosenViews.empty() ? -1 : stats.ChosenViews.front();
  if (!drawn && in.Renderer.Error() != in.LastError)
  {
    vtkErrorMacro(<< "Proxy Image: " << in.Renderer.Error());
  }
  in.LastError = in.Renderer.Error();
  const std::string warning = in.Renderer.TakeWarning();
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  this->ShadersCompiled += in.Renderer.ShadersCompiled() - compiledBefore;
  this->LastFramePasses = stats.PassesRun;
  this->LastFrameSynthesized = stats.Synthesized ? 1 : 0;
  this->PredictionActive = stats.PredictionActive ? 1 : 0;
  std::copy(stats.PassTimes, stats.PassTimes + NumberOfPasses, this->PassTimes);
  if (this->CheckTargets)
  {
    // One-shot: the next frame is checked only when asked again.
    this->CheckTargets = false;
    this->NonFiniteTargetValues = stats.NonFiniteTargetValues;
    this->TargetChecks += stats.NonFiniteTargetValues >= 0 ? 1 : 0;
    if (stats.PredictionMaxDifference >= 0.0)
    {
      this->PredictionMaxDifference = stats.PredictionMaxDifference;
      this->PredictionMismatches = stats.PredictionMismatches;
    }
  }
}

double vtkProxyImageMapper::GetPredictedRotationError(double degrees) const
{
  return render::PredictedRotationError(this->RadialityAngles, degrees);
}

void vtkProxyImageMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Coloring: " << this->Coloring << "\n";
  os << indent << "Relighting: " << this->Relighting << "\n";
  os << indent << "AmbientOcclusion: " << this->AmbientOcclusion << " (method " << this->AOMethod
     << ", radius " << this->AORadius << ", strength " << this->AOStrength << ")\n";
  os << indent << "Enhancement: " << this->Enhancement << " (lambda " << this->EnhancementStrength
     << ", gamma " << this->EnhancementContrast << ")\n";
  os << indent << "MeshMergeTolerance: " << this->MeshMergeTolerance << " (levels "
     << this->MeshMergeLevels << ")\n";
  os << indent << "ShowConfidence: " << this->ShowConfidence << "\n";
  os << indent << "SegmentSteps: " << this->SegmentSteps << "\n";
  os << indent << "SegmentReduction: " << this->SegmentReduction << "\n";
  os << indent << "InteractiveSegmentSteps: " << this->InteractiveSegmentSteps << "\n";
  os << indent << "InteractiveSegmentReduction: " << this->InteractiveSegmentReduction << "\n";
  os << indent << "MaxMergedViews: " << this->MaxMergedViews << "\n";
  os << indent << "PassesRun: " << this->GetPassesRun() << "\n";
  os << indent << "ShadersCompiled: " << this->ShadersCompiled << "\n";
}
