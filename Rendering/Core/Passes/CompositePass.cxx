#include "CompositePass.h"

#include "FrameContext.h"
#include "PassGraph.h"

#include <algorithm>

namespace proxyimages
{
namespace render
{
bool CompositePass::Wanted(const FrameContext& ctx) const
{
  return ctx.Identity || (ctx.Synthesize && ctx.Graph.Valid(PassSynthesis)) ||
    (ctx.MergeSegments && ctx.Graph.Valid(PassSegmentSynthesis));
}

CompositePass::Features CompositePass::FeaturesOf(const FrameContext& ctx)
{
  const FrameSettings& s = ctx.Settings;
  // Stale synthesis targets are no geometry (a merged frame may skip the layers' synthesis).
  const bool geometry = ctx.HaveGeometry() && (ctx.Identity || ctx.Synthesize);
  const bool index = ctx.HaveIndex();
  Features f;
  f.Lighting = ctx.Lit && geometry && index && ctx.Graph.Valid(PassLighting);
  f.AO = s.AmbientOcclusion && geometry && index && ctx.Graph.Valid(PassAmbientOcclusion);
  f.Enhance = s.Enhancement && geometry && index && ctx.Graph.Valid(PassEnhancement);
  f.Volume = ctx.WantVolume && ctx.Graph.Valid(PassVolumeSynthesis);
  f.Layers = geometry ? ctx.Proxies.NumLayers : 0;
  f.Merged = ctx.MergeSegments && ctx.Graph.Valid(PassSegmentSynthesis);
  f.Confidence = ctx.ShowConfidence && ctx.Graph.Valid(PassConfidence);
  f.SetLayers = f.Layers > 0 && !ctx.Identity && !ctx.Reference && !ctx.OtherViews.empty() &&
    ctx.Graph.Valid(PassSetLayers);
  return f;
}

void CompositePass::SetState(FrameContext& ctx, const Features& f)
{
  const FrameView& v = ctx.View;
  glBindFramebuffer(GL_FRAMEBUFFER, v.TargetFramebuffer);
  glViewport(v.ViewportX, v.ViewportY, ctx.VW, ctx.VH);
  glDisable(GL_SCISSOR_TEST);
  if ((ctx.Synthesize || f.Merged) && !f.Confidence && ctx.Settings.Output == OutputMode::Color)
  {
    // Nothing outside the synthesis box (with volume synthesis: the box of its shell): the
    // composite adds nothing there, so it is scissored to the box (within the host's scissor
    // box when there is one).
    int r[4];
    std::copy(f.Volume ? ctx.VolumeRect : ctx.SynthRect, (f.Volume ? ctx.VolumeRect : ctx.SynthRect) + 4, r);
    if (f.Merged)
    {
      const int* m = ctx.SegmentRect;
      const bool none = !ctx.Synthesize || r[2] <= r[0] || r[3] <= r[1];
      r[0] = none ? m[0] : std::min(r[0], m[0]);
      r[1] = none ? m[1] : std::min(r[1], m[1]);
      r[2] = none ? m[2] : std::max(r[2], m[2]);
      r[3] = none ? m[3] : std::max(r[3], m[3]);
    }
    int x0 = v.ViewportX + r[0], y0 = v.ViewportY + r[1];
    int x1 = v.ViewportX + r[2], y1 = v.ViewportY + r[3];
    if (ctx.HostScissor)
    {
      const int* b = ctx.HostScissorBox;
      x0 = std::max(x0, b[0]);
      y0 = std::max(y0, b[1]);
      x1 = std::min(x1, b[0] + b[2]);
      y1 = std::min(y1, b[1] + b[3]);
    }
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
  }
  else if (ctx.HostScissor)
  {
    const int* b = ctx.HostScissorBox;
    glEnable(GL_SCISSOR_TEST);
    glScissor(b[0], b[1], b[2], b[3]);
  }
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (ctx.Settings.Output == OutputMode::EncodedDepth)
  {
    glDisable(GL_BLEND);
  }
  else
  {
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
}

// A pixel's footprint at view-ray distance t is a t + b (the larger of the view's and the
// nearest proxy camera's: perspective a = 1 / pixels per plane unit, orthographic b = 1 / pixels
// per world unit); `constant` picks b. The proxy's footprint is taken at the same distance
// (the views of a set turn about the same focal point).
float CompositePass::SetFootprint(const FrameContext& ctx, bool constant)
{
  double a = 0.0, b = 0.0;
  for (const ProxyCamera* cam : { &ctx.ViewCam, &ctx.ProxyCam })
  {
    const bool ortho = cam->Spec().Model == CameraModelType::Orthographic;
    const double f = 1.0 / std::max(cam->PixelsPerPlaneUnit(), 1e-12);
    (ortho ? b : a) = std::max(ortho ? b : a, f);
  }
  return static_cast<float>(constant ? b : a);
}

void CompositePass::SetUniforms(FrameContext& ctx, gl::Program& prog, const Features& f)
{
  const FrameSettings& s = ctx.Settings;
  FrameResources& r = ctx.Resources;
  prog.Use();
  int unit = 0;
  auto bind = [&](const char* name, const gl::Texture* t) {
    if (t && *t)
    {
      t->Bind(unit);
      prog.Set(name, unit++);
    }
  };
  const bool reference = ctx.Reference;
  // Without geometry (segments only) uDepth is any view-sized texture (no layer is read).
  bind("uDepth", f.Layers > 0 || ctx.Identity ? &ctx.Geometry() : &r.MergedColor);
  bind("uSource", ctx.Identity || !reference || f.Merged ? nullptr : &r.SynthSource);
  bind("uIndex", ctx.Identity || !ctx.HaveIndex() ? nullptr : &r.SynthIndex);
  bind("uReference", &ctx.ReferenceTexture());
  bind("uDiffuse", f.Lighting ? &r.Diffuse : nullptr);
  bind("uSpecular", f.Lighting ? &r.Specular : nullptr);
  bind("uAO", f.AO ? &r.AO : nullptr);
  bind("uEnhance", f.Enhance ? &r.Enhance : nullptr);
  bind("uVolume", f.Volume ? &r.VolumeColor : nullptr);
  bind("uMerged", f.Merged ? &r.MergedColor : nullptr);
  bind("uConfidence", f.Confidence ? &r.Confidence : nullptr);
  bind("uSetLayers", f.SetLayers ? &r.SetLayerDepth : nullptr);
  prog.Set("uSetLayersOn", f.SetLayers ? 1 : 0);
  if (f.SetLayers)
  {
    const float fp[2] = { SetFootprint(ctx, false), SetFootprint(ctx, true) };
    prog.Set2("uFootprint", fp);
  }
  prog.Set("uVolumeOn", f.Volume ? 1 : 0);
  prog.Set("uMergedOn", f.Merged ? 1 : 0);
  prog.Set("uConfidenceOn", f.Confidence ? 1 : 0);
  const float psize[2] = { float(ctx.Proxies.Width), float(ctx.Proxies.Height) };
  prog.Set2("uProxySize", psize);
  prog.Set("uIdentity", ctx.Identity ? 1 : 0);
  prog.Set("uNumLayers", f.Layers);
  prog.Set("uColoring", reference ? 1 : 0);
  prog.Set("uOutput", static_cast<int>(s.Output));
  const float dr[2] = { float(s.DepthEncodingRange[0]), float(s.DepthEncodingRange[1]) };
  prog.Set2("uDepthRange", dr);
  prog.Set("uLighting", f.Lighting ? 1 : 0);
  prog.Set("uAOOn", f.AO ? 1 : 0);
  prog.Set("uEnhanceOn", f.Enhance ? 1 : 0);
  prog.Set("uAmbient", static_cast<float>(s.Ambient));
  prog.Set("uDiffuseK", static_cast<float>(s.Diffuse));
  prog.Set("uSpecularK", static_cast<float>(s.Specular));
  prog.Set("uEnhanceStrength", static_cast<float>(s.EnhancementStrength));
  prog.Set3v("uLayerColor", MaxLayers, &s.LayerColors[0][0]);
  prog.Set1v("uLayerOpacity", MaxLayers, s.LayerOpacities);
}

bool CompositePass::Run(FrameContext& ctx)
{
  const Features f = FeaturesOf(ctx);
  const ShaderConstants constants = { { "uIdentity", ctx.Identity ? 1 : 0 },
    { "uNumLayers", f.Layers }, { "uColoring", ctx.Reference ? 1 : 0 },
    { "uOutput", static_cast<int>(ctx.Settings.Output) }, { "uLighting", f.Lighting ? 1 : 0 },
    { "uAOOn", f.AO ? 1 : 0 }, { "uEnhanceOn", f.Enhance ? 1 : 0 },
    { "uVolumeOn", f.Volume ? 1 : 0 }, { "uMergedOn", f.Merged ? 1 : 0 },
    { "uConfidenceOn", f.Confidence ? 1 : 0 }, { "uSetLayersOn", f.SetLayers ? 1 : 0 } };
  gl::Program* prog = ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxyComposite_fs.glsl", constants);
  if (!prog)
  {
    return false;
  }
  SetState(ctx, f);
  SetUniforms(ctx, *prog, f);
  ctx.DrawQuad();
  return true;
}
} // namespace render
} // namespace proxyimages
