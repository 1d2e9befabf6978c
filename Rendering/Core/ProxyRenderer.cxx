#include "ProxyRenderer.h"

#include "FrameContext.h"
#include "GLStateGuard.h"
#include "PassGraph.h"
#include "ViewSelection.h"
#include "Passes/CompositePass.h"
#include "Passes/ConfidencePass.h"
#include "Passes/SegmentSynthesisPass.h"
#include "Passes/SetLayersPass.h"
#include "Passes/LayerSynthesisPass.h"
#include "Passes/LightingPass.h"
#include "Passes/PredictionPass.h"
#include "Passes/ProxySpacePasses.h"
#include "Passes/SegmentViews.h"
#include "Passes/VolumeSynthesisPass.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{
namespace render
{
namespace
{
bool SameCamera(const ProxyCamera& a, const ProxyCamera& b)
{
  const CameraSpec& s = a.Spec();
  const CameraSpec& t = b.Spec();
  if (s.Model != t.Model || s.Width != t.Width || s.Height != t.Height)
  {
    return false;
  }
  const double dist = glm::length(s.FocalPoint - s.Position);
  const double eps = 1e-6;
  if (glm::length(s.Position - t.Position) > eps * dist ||
    glm::length(a.Forward() - b.Forward()) > eps || glm::length(a.Up() - b.Up()) > eps)
  {
    return false;
  }
  if (s.Model == CameraModelType::Orthographic)
  {
    return std::abs(s.ParallelScale - t.ParallelScale) <= eps * s.ParallelScale;
  }
  return std::abs(s.ViewAngle - t.ViewAngle) <= eps * s.ViewAngle;
}

int CountNonFinite(const gl::Texture& t)
{
  if (!t)
  {
    return 0;
  }
  int bad = 0;
  for (float v : t.Read())
  {
    bad += std::isfinite(v) ? 0 : 1;
  }
  return bad;
}
} // namespace

class ProxyRenderer::Internals
{
public:
  Internals()
  {
    // The run order.
    this->Graph.Add(std::make_unique<PredictionPass>());
    this->Graph.Add(std::make_unique<LayerSynthesisPass>());
    this->Graph.Add(std::make_unique<SetLayersPass>());
    this->Graph.Add(std::make_unique<VolumeSynthesisPass>());
    this->Graph.Add(std::make_unique<SegmentSynthesisPass>());
    this->Graph.Add(std::make_unique<ConfidencePass>());
    this->Graph.Add(std::make_unique<NormalsPass>());
    this->Graph.Add(std::make_unique<AmbientOcclusionPass>());
    this->Graph.Add(std::make_unique<LightingPass>());
    this->Graph.Add(std::make_unique<EnhancementPass>());
    this->Graph.Add(std::make_unique<CompositePass>());
  }

  void Upload(const ProxySet& p);
  void Decide(FrameContext& ctx) const;
  bool RenderFrame(const ProxySet& proxies, const std::vector<const ProxySet*>& segmentViews,
    const FrameView& view, const FrameSettings& settings, FrameStats& stats,
    const std::vector<const ProxySet*>& otherViews = {});
  bool UpdatePrediction(FrameContext& ctx);
  void CheckTargets(FrameContext& ctx) const;

  PassGraph Graph;
  FrameResources Resources;
  ShaderLibrary Shaders;
  PredictionState Prediction;
  std::string Error, Warning;
  bool WarnedNoSynthesis = false;
};

void ProxyRenderer::Internals::Upload(const ProxySet& p)
{
  FrameResources& r = this->Resources;
  if (r.UploadedVersion == p.Version && r.ProxyDepth)
  {
    return;
  }
  r.UploadedVersion = p.Version;
  r.ReleaseProxyTargets();
  r.ProxyDepth.Allocate2D(p.Width, p.Height, p.Depth.data(), false);
  // Proxies without a Reference get a transparent one (uploaded once, not twice).
  const size_t n = 4 * static_cast<size_t>(p.Width) * p.Height;
  const bool stored = p.HasReference && p.Reference.size() >= n;
  const std::vector<float> zero(stored ? 0 : n, 0.0f);
  r.ProxyReference.Allocate2D(p.Width, p.Height, stored ? p.Reference.data() : zero.data(), true);
  this->Prediction = PredictionState();
}

void ProxyRenderer::Internals::Decide(FrameContext& ctx) const
{
  const ProxySet& p = ctx.Proxies;
  const FrameSettings& s = ctx.Settings;
  ctx.Identity =
    p.Camera.Model != CameraModelType::VolumeDistortion && SameCamera(ctx.ProxyCam, ctx.ViewCam);
  ctx.Layers = p.NumLayers > 0;
  // Proxies without depth layers have nothing to colour by layers: they show their Reference.
  ctx.Reference = (s.Colors == Coloring::Reference || p.NumLayers == 0) && p.HasReference;
  ctx.Synthesize = !ctx.Identity && ctx.Layers;
  ctx.Lit = s.Relighting && (!ctx.Reference || s.RelightReference);
  ctx.WantIndex = ctx.Layers && (ctx.Lit || s.AmbientOcclusion || s.Enhancement);
  // Segment synthesis: Reference colouring of a turned view from segments (it replaces the
  // volume synthesis, which would draw the same colour from the front surface).
  ctx.MergeSegments = !ctx.Identity && !ctx.SegmentViews.empty() &&
    (s.Colors == Coloring::Reference || p.NumLayers == 0) && p.HasBounds &&
    s.Output == OutputMode::Color;
  ctx.ShowConfidence = s.ShowConfidence && !ctx.SegmentViews.empty() && p.HasBounds &&
    s.Output == OutputMode::Color;
  if (ctx.MergeSegments || ctx.ShowConfidence)
  {
    // The march box: the union of the chosen views' volume bounds.
    std::copy(p.VolumeBounds, p.VolumeBounds + 6, ctx.MarchBounds);
    for (const ProxySet* v : ctx.SegmentViews)
    {
      for (int k = 0; k < 3 && v->HasBounds; ++k)
      {
        ctx.MarchBounds[2 * k] = std::min(ctx.MarchBounds[2 * k], v->VolumeBounds[2 * k]);
        ctx.MarchBounds[2 * k + 1] = std::max(ctx.MarchBounds[2 * k + 1], v->VolumeBounds[2 * k + 1]);
      }
    }
  }
  ctx.Reference = ctx.Reference || ctx.MergeSegments;
  // The layers' synthesis is then needed only for the effects that shade the front surface.
  ctx.Synthesize = ctx.Synthesize && (!ctx.MergeSegments || ctx.WantIndex || ctx.Lit);
  ctx.WantVolume = ctx.Synthesize && ctx.Reference && s.VolumeSynthesis && p.HasBounds &&
    !ctx.MergeSegments;
  // The view's lights (at most 8); none: a headlight.
  for (const Light& l : ctx.View.Lights)
  {
    if (ctx.LightIntensities.size() >= 8)
    {
      break;
    }
    ctx.LightDirections.insert(ctx.LightDirections.end(),
      { float(l.Direction.x), float(l.Direction.y), float(l.Direction.z) });
    ctx.LightIntensities.push_back(static_cast<float>(l.Intensity));
  }
  if (ctx.LightIntensities.empty())
  {
    const glm::dvec3 d = -ctx.ViewCam.Forward();
    ctx.LightDirections = { float(d.x), float(d.y), float(d.z) };
    ctx.LightIntensities = { 1.0f };
  }
}

// The display's map compared with the generating one and its propagation: only when the map
// or the proxies change. Returns whether the frame predicts.
bool ProxyRenderer::Internals::UpdatePrediction(FrameContext& ctx)
{
  const ProxySet& p = ctx.Proxies;
  const FrameSettings& s = ctx.Settings;
  PredictionState& st = this->Prediction;
  ctx.Prediction = &st;
  // Merged segments are not the stored Reference the colour model predicts: no prediction.
  if (!ctx.Reference || ctx.MergeSegments || !s.ColorPrediction || !p.HasModel ||
    s.OpacityTable.empty())
  {
    return false;
  }
  if (st.MapKey[0] == p.Version && st.MapKey[1] == s.OpacityTableKey)
  {
    return st.MapDiffers;
  }
  st.MapKey[0] = p.Version;
  st.MapKey[1] = s.OpacityTableKey;
  st.Table = s.OpacityTable;
  st.MapDiffers = st.Table.size() == p.GenerationOpacity.size();
  bool differs = false;
  for (size_t i = 0; st.MapDiffers && i < st.Table.size() && !differs; ++i)
  {
    differs = std::abs(st.Table[i] - p.GenerationOpacity[i]) > 1e-6f;
  }
  st.MapDiffers = st.MapDiffers && differs;
  if (st.MapDiffers)
  {
    st.Propagation.SetMethod(static_cast<PropagationMethod>(p.PropagationMethod));
    std::string error;
    if (!st.Propagation.SetMaps(
          p.Edges, p.OpacityRange[0], p.OpacityRange[1], p.GenerationOpacity, st.Table, &error))
    {
      this->Error = "colour prediction: " + error;
      st.MapDiffers = false;
    }
  }
  return st.MapDiffers;
}

void ProxyRenderer::Internals::CheckTargets(FrameContext& ctx) const
{
  const FrameResources& r = this->Resources;
  const FrameSettings& s = ctx.Settings;
  FrameStats& stats = ctx.Stats;
  int bad = 0;
  if (ctx.Synthesize)
  {
    bad += CountNonFinite(r.SynthDepth);
    bad += ctx.Reference ? CountNonFinite(r.SynthSource) : 0;
    bad += ctx.WantIndex ? CountNonFinite(r.SynthIndex) : 0;
  }
  const bool normals = (ctx.Lit || s.AmbientOcclusion) && ctx.HaveGeometry();
  for (int l = 0; normals && l < ctx.Proxies.NumLayers; ++l)
  {
    bad += CountNonFinite(r.Normals[l]);
  }
  bad += s.AmbientOcclusion && ctx.HaveGeometry() ? CountNonFinite(r.AO) : 0;
  bad += ctx.Lit && ctx.HaveGeometry() ? CountNonFinite(r.Diffuse) + CountNonFinite(r.Specular) : 0;
  bad += s.Enhancement && ctx.HaveGeometry() ? CountNonFinite(r.Enhance) : 0;
  bad += ctx.WantVolume ? CountNonFinite(r.VolumeColor) : 0;
  bad += ctx.MergeSegments ? CountNonFinite(r.MergedColor) : 0;
  bad += ctx.ShowConfidence ? CountNonFinite(r.Confidence) : 0;
  bad += ctx.Graph.Valid(PassSetLayers) && ctx.Synthesize && !ctx.Reference && !ctx.OtherViews.empty()
    ? CountNonFinite(r.SetLayerDepth)
    : 0;
  bad += ctx.Predicted ? CountNonFinite(r.Predicted) : 0;
  stats.NonFiniteTargetValues = bad;
  if (!ctx.Predicted)
  {
    return;
  }
  // The prediction target against the C++ path on the same inputs.
  const size_t n = static_cast<size_t>(ctx.Proxies.Width) * ctx.Proxies.Height;
  std::vector<float> gpu = r.Predicted.Read(), cpu(4 * n);
  ctx.Proxies.Model.Predict(
    ctx.Proxies.Attenuation.data(), n, &ctx.Prediction->Propagation, cpu.data(), nullptr);
  double worst = 0.0;
  int over = 0;
  for (size_t i = 0; i < 4 * n; ++i)
  {
    const double d = std::isfinite(gpu[i]) ? std::abs(double(gpu[i]) - cpu[i]) : 1e30;
    worst = std::max(worst, d);
    over += d > 1e-3 ? 1 : 0;
  }
  stats.PredictionMaxDifference = worst;
  stats.PredictionMismatches = over;
}

ProxyRenderer::ProxyRenderer()
  : Impl(new Internals)
{
}

ProxyRenderer::~ProxyRenderer() = default;

const std::string& ProxyRenderer::Error() const
{
  return this->Impl->Error;
}

std::string ProxyRenderer::TakeWarning()
{
  std::string w;
  std::swap(w, this->Impl->Warning);
  return w;
}

bool ProxyRenderer::Render(
  const ProxySet& proxies, const FrameView& view, const FrameSettings& settings, FrameStats& stats)
{
  std::vector<const ProxySet*> segmentViews;
  if (proxies.HasSegments && proxies.Camera.Model != CameraModelType::VolumeDistortion)
  {
    segmentViews.push_back(&proxies);
  }
  const bool ok = this->Impl->RenderFrame(proxies, segmentViews, view, settings, stats);
  stats.ChosenViews = { 0 };
  return ok;
}

bool ProxyRenderer::Render(
  const ProxyViewSet& set, const FrameView& view, const FrameSettings& settings, FrameStats& stats)
{
  Internals& in = *this->Impl;
  stats = FrameStats();
  in.Error.clear();
  std::vector<CameraSpec> cameras;
  int withSegments = 0;
  for (const ProxySet& p : set.Views)
  {
    cameras.push_back(p.Camera);
    withSegments += p.HasSegments ? 1 : 0;
  }
  if (set.Views.empty())
  {
    in.Error = "the camera set has no view";
    return false;
  }
  if (withSegments != 0 && withSegments != static_cast<int>(set.Views.size()))
  {
    in.Error = "the views of a camera set must all have depth segments or all lack them (" +
      std::to_string(withSegments) + " of " + std::to_string(set.Views.size()) + " have them)";
    return false;
  }
  const ProxySet& first = set.Views.front();
  const glm::dvec3 pivot = first.HasBounds
    ? glm::dvec3(0.5 * (first.VolumeBounds[0] + first.VolumeBounds[1]),
        0.5 * (first.VolumeBounds[2] + first.VolumeBounds[3]),
        0.5 * (first.VolumeBounds[4] + first.VolumeBounds[5]))
    : first.Camera.FocalPoint;
  ViewSelectionRule rule;
  rule.MaxViews = std::min(settings.MaxMergedViews, MaxSegmentViews);
  rule.MinShare = settings.MergeMinShare;
  ViewChoice choice = ChooseViews(cameras, view.Camera, pivot, rule);
  if (choice.Views.empty())
  {
    choice.Views = { 0 }; // only distortion views: the first draws as a single proxy image
  }
  std::vector<const ProxySet*> segmentViews, otherViews;
  for (size_t k = 0; k < choice.Views.size(); ++k)
  {
    const ProxySet& p = set.Views[choice.Views[k]];
    if (p.HasSegments)
    {
      segmentViews.push_back(&p);
    }
    if (k > 0 && p.NumLayers > 0)
    {
      otherViews.push_back(&p);
    }
  }
  const bool ok =
    in.RenderFrame(set.Views[choice.Views[0]], segmentViews, view, settings, stats, otherViews);
  stats.ChosenViews = choice.Views;
  return ok;
}

bool ProxyRenderer::Internals::RenderFrame(const ProxySet& proxies,
  const std::vector<const ProxySet*>& segmentViews, const FrameView& view,
  const FrameSettings& settings, FrameStats& stats, const std::vector<const ProxySet*>& otherViews)
{
  Internals& in = *this;
  stats = FrameStats();
  in.Error.clear();
  if (!gl::HaveGL33())
  {
    in.Error = "an OpenGL 3.3 (or newer) desktop context must be current";
    return false;
  }
  const int vw = view.Camera.Width, vh = view.Camera.Height;
  if (vw < 2 || vh < 2 || proxies.Width < 2 || proxies.Height < 2 ||
    proxies.Depth.size() < 4 * static_cast<size_t>(proxies.Width) * proxies.Height)
  {
    in.Error = "nothing to draw (a view or proxy image under 2x2 pixels, or no depth array)";
    return false;
  }
  FrameContext ctx(proxies, view, settings, stats, in.Resources, in.Shaders, in.Graph);
  ctx.SegmentViews = segmentViews;
  ctx.OtherViews = otherViews;
  ++in.Resources.FrameNumber;
  ctx.VW = vw;
  ctx.VH = vh;
  ctx.HostScissor = view.HasScissor;
  std::copy(view.Scissor, view.Scissor + 4, ctx.HostScissorBox);
  gl::StateGuard guard;
  in.Upload(proxies);
  if (vw != in.Resources.ViewW || vh != in.Resources.ViewH)
  {
    in.Resources.ReleaseViewTargets();
    in.Resources.ViewW = vw;
    in.Resources.ViewH = vh;
    for (int p : { PassSynthesis, PassLighting, PassVolumeSynthesis, PassComposite,
           PassSegmentSynthesis, PassConfidence, PassSetLayers })
    {
      in.Graph.Get(p)->Valid = false;
    }
  }
  in.Decide(ctx);
  if (!ctx.Identity && !ctx.Layers && !ctx.MergeSegments && !in.WarnedNoSynthesis)
  {
    in.WarnedNoSynthesis = true;
    in.Warning = "the view differs from the generating camera, but the proxies have no depth "
                 "layer to synthesize it from (add IsoValues); nothing is drawn";
  }
  ctx.Predict = in.UpdatePrediction(ctx);
  stats.Identity = ctx.Identity;
  std::string error;
  const bool ok = in.Graph.Run(ctx, error);
  if (!ok)
  {
    in.Error = error;
  }
  stats.Synthesized = (stats.PassesRun >> PassSynthesis) & 1;
  stats.PredictionActive = ctx.Predicted;
  stats.MergedSegments = ctx.MergeSegments && in.Graph.Valid(PassSegmentSynthesis);
  if (settings.CheckTargets)
  {
    in.CheckTargets(ctx);
  }
  return ok;
}

void ProxyRenderer::ReleaseGraphics()
{
  Internals& in = *this->Impl;
  in.Resources = FrameResources();
  in.Shaders.Release();
  in.Graph.InvalidateAll();
  in.Prediction = PredictionState();
}

void ProxyRenderer::Abandon()
{
  gl::ScopedAbandon abandon;
  this->ReleaseGraphics();
}

int ProxyRenderer::PassRuns(int pass) const
{
  const Pass* p = this->Impl->Graph.Get(pass);
  return p ? p->Runs : 0;
}

int ProxyRenderer::ShadersCompiled() const
{
  return this->Impl->Shaders.Compiled();
}

void ProxyRenderer::ResetCounters()
{
  this->Impl->Graph.ResetCounters();
  this->Impl->Shaders.ResetCounters();
}

void ProxyRenderer::OverrideShader(const std::string& file, const std::string& text)
{
  this->Impl->Shaders.OverrideText(file, text);
}

const char* ProxyRenderer::PassName(int pass)
{
  static const char* names[NumberOfPasses] = { "layer synthesis", "normals", "ambient occlusion",
    "lighting", "enhancement", "composite", "volume synthesis", "colour prediction",
    "segment synthesis", "confidence", "set layers" };
  return pass >= 0 && pass < NumberOfPasses ? names[pass] : "";
}
} // namespace render
} // namespace proxyimages
