#include "LightingPass.h"

#include "FrameContext.h"
#include "PassGraph.h"
#include "ProxySpacePasses.h"

#include <algorithm>

namespace proxyimages
{
namespace render
{
bool LightingPass::Wanted(const FrameContext& ctx) const
{
  return ctx.Lit && ctx.HaveGeometry() && ctx.HaveIndex() &&
    ctx.Graph.Valid(PassNormals);
}

std::vector<double> LightingPass::Key(const FrameContext& ctx) const
{
  std::vector<double> key = { ctx.Graph.Version(PassNormals), ctx.GeometryVersion(),
    ctx.Settings.SpecularPower };
  key.insert(key.end(), ctx.LightDirections.begin(), ctx.LightDirections.end());
  key.insert(key.end(), ctx.LightIntensities.begin(), ctx.LightIntensities.end());
  return key;
}

bool LightingPass::Run(FrameContext& ctx)
{
  const int lights = static_cast<int>(ctx.LightIntensities.size());
  const ShaderConstants constants = { { "PROXY_CAMERAS", 1 },
    { "uPModel", static_cast<int>(ctx.Proxies.Camera.Model) },
    { "uVModel", static_cast<int>(ctx.View.Camera.Model) }, { "uIdentity", ctx.Identity ? 1 : 0 },
    { "uNumLayers", ctx.Proxies.NumLayers }, { "uNumLights", lights } };
  gl::Program* prog = ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxyLighting_fs.glsl", constants);
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  if (!r.Diffuse || !r.Specular)
  {
    r.LightingCleared = false;
  }
  ctx.BindTargets(
    { &r.Ensure(r.Diffuse, ctx.VW, ctx.VH), &r.Ensure(r.Specular, ctx.VW, ctx.VH) }, false, false);
  if (!r.LightingCleared)
  {
    // Outside the synthesis box the targets are not written (and not read): zero them once.
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    r.LightingCleared = true;
  }
  if (!ctx.Identity)
  {
    const int* b = ctx.SynthRect;
    glEnable(GL_SCISSOR_TEST);
    glScissor(b[0], b[1], std::max(0, b[2] - b[0]), std::max(0, b[3] - b[1]));
  }
  // The normals at units 1..4, the view's geometry at 0 (instead of the stored depth).
  BindProxySpace(ctx, *prog, true);
  ctx.Geometry().Bind(0);
  FrameContext::SetCamera(*prog, 'V', ctx.ViewCam);
  if (!ctx.Identity)
  {
    r.SynthIndex.Bind(5);
    prog->Set("uIndex", 5);
  }
  prog->Set("uIdentity", ctx.Identity ? 1 : 0);
  prog->Set("uSpecularPower", static_cast<float>(ctx.Settings.SpecularPower));
  prog->Set("uNumLights", lights);
  prog->Set3v("uLightDir", lights, ctx.LightDirections.data());
  prog->Set1v("uLightIntensity", lights, ctx.LightIntensities.data());
  ctx.DrawQuad();
  glDisable(GL_SCISSOR_TEST);
  r.FBO.Detach();
  return true;
}
} // namespace render
} // namespace proxyimages
