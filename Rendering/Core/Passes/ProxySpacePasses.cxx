#include "ProxySpacePasses.h"

#include "FrameContext.h"
#include "PassGraph.h"

#include <algorithm>

namespace proxyimages
{
namespace render
{
void BindProxySpace(FrameContext& ctx, gl::Program& prog, bool normals)
{
  const int layers = ctx.Proxies.NumLayers;
  prog.Use();
  ctx.Resources.ProxyDepth.Bind(0);
  prog.Set("uDepth", 0);
  prog.Set("uNumLayers", layers);
  FrameContext::SetCamera(prog, 'P', ctx.ProxyCam);
  for (int l = 0; normals && l < MaxLayers; ++l)
  {
    const int src = std::min(l, layers - 1);
    if (l < layers)
    {
      ctx.Resources.Normals[l].Bind(1 + l);
    }
    const std::string name = "uNormals" + std::to_string(l);
    prog.Set(name.c_str(), 1 + src);
  }
}

bool NormalsPass::Wanted(const FrameContext& ctx) const
{
  return (ctx.Lit || ctx.Settings.AmbientOcclusion) && ctx.HaveGeometry();
}

std::vector<double> NormalsPass::Key(const FrameContext& ctx) const
{
  return { ctx.Proxies.Version };
}

bool NormalsPass::Run(FrameContext& ctx)
{
  gl::Program* prog = ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxyNormals_fs.glsl", {});
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  for (int l = 0; l < ctx.Proxies.NumLayers; ++l)
  {
    ctx.BindTargets(
      { &r.Ensure(r.Normals[l], ctx.Proxies.Width, ctx.Proxies.Height) }, false, true);
    BindProxySpace(ctx, *prog, false);
    prog->Set("uLayer", l);
    ctx.DrawQuad();
  }
  r.FBO.Detach();
  return true;
}

bool AmbientOcclusionPass::Wanted(const FrameContext& ctx) const
{
  return ctx.Settings.AmbientOcclusion && ctx.HaveGeometry() && ctx.Graph.Valid(PassNormals);
}

std::vector<double> AmbientOcclusionPass::Key(const FrameContext& ctx) const
{
  const FrameSettings& s = ctx.Settings;
  return { ctx.Graph.Version(PassNormals), ctx.Proxies.Version, double(s.AO), s.AORadius,
    s.AOStrength };
}

bool AmbientOcclusionPass::Run(FrameContext& ctx)
{
  gl::Program* prog = ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxyAmbientOcclusion_fs.glsl", {});
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  const FrameSettings& s = ctx.Settings;
  ctx.BindTargets({ &r.Ensure(r.AO, ctx.Proxies.Width, ctx.Proxies.Height) }, false, true);
  BindProxySpace(ctx, *prog, true);
  prog->Set("uMethod", static_cast<int>(s.AO));
  prog->Set("uRadius", static_cast<float>(std::max(s.AORadius, 1e-6)));
  prog->Set("uStrength", static_cast<float>(s.AOStrength));
  ctx.DrawQuad();
  r.FBO.Detach();
  return true;
}

bool EnhancementPass::Wanted(const FrameContext& ctx) const
{
  return ctx.Settings.Enhancement && ctx.HaveGeometry();
}

std::vector<double> EnhancementPass::Key(const FrameContext& ctx) const
{
  return { ctx.Proxies.Version, ctx.Settings.EnhancementContrast, ctx.Settings.EnhancementRadius };
}

bool EnhancementPass::Run(FrameContext& ctx)
{
  gl::Program* prog = ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxyEnhancement_fs.glsl", {});
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  const FrameSettings& s = ctx.Settings;
  ctx.BindTargets({ &r.Ensure(r.Enhance, ctx.Proxies.Width, ctx.Proxies.Height) }, false, true);
  BindProxySpace(ctx, *prog, false);
  prog->Set("uRadius", static_cast<float>(std::max(s.EnhancementRadius, 1e-6)));
  prog->Set("uContrast", static_cast<float>(std::max(s.EnhancementContrast, 1e-3)));
  ctx.DrawQuad();
  r.FBO.Detach();
  return true;
}
} // namespace render
} // namespace proxyimages
