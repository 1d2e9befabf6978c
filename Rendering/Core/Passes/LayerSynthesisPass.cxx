#include "LayerSynthesisPass.h"

#include "FrameContext.h"
#include "LayerMeshes.h"
#include "ProxyGeometry.h"

#include <climits>

namespace proxyimages
{
namespace render
{
bool LayerSynthesisPass::Wanted(const FrameContext& ctx) const
{
  return ctx.Synthesize;
}

std::vector<double> LayerSynthesisPass::Key(const FrameContext& ctx) const
{
  const CameraSpec& v = ctx.View.Camera;
  return { ctx.Proxies.Version, double(v.Model), v.Position.x, v.Position.y, v.Position.z,
    v.FocalPoint.x, v.FocalPoint.y, v.FocalPoint.z, v.ViewUp.x, v.ViewUp.y, v.ViewUp.z,
    v.ViewAngle, v.ParallelScale, double(ctx.VW), double(ctx.VH), ctx.View.Near, ctx.View.Far,
    ctx.Settings.SilhouetteThreshold, ctx.Settings.MeshMergeTolerance, double(MergeLevels(ctx.Settings)), ctx.Reference ? 1.0 : 0.0, ctx.WantIndex ? 1.0 : 0.0 };
}

void LayerSynthesisPass::DrawLayers(FrameContext& ctx, gl::Program& prog) const
{
  const int layers = ctx.Proxies.NumLayers;
  const GLenum indexBuf = ctx.WantIndex ? GL_COLOR_ATTACHMENT2 : GL_NONE;
  if (layers == 1)
  {
    // One layer is also the front-most surface: one draw writes both targets.
    const GLenum bufs[3] = { GL_COLOR_ATTACHMENT0,
      ctx.Reference ? static_cast<GLenum>(GL_COLOR_ATTACHMENT1) : GL_NONE, indexBuf };
    glDrawBuffers(3, bufs);
    prog.Set("uLayer", 0);
    DrawMesh(ctx, prog, 0);
  }
  // When one layer is the front-most surface at every pixel (nested isosurfaces: the outer one
  // is hit first), the front mesh is that layer's mesh, the same points and triangles: its draw
  // also writes the source (target 1, all channels), the same fragments winning the same depth
  // test, and the front mesh is not drawn again.
  const int frontIn = (ctx.Reference && layers > 1) ? EnsureMesh(ctx, FrontLayer).SameAs : -1;
  // Otherwise one draw per layer into its own channel of targets 0 and 2, each with its own
  // depth test, and one for the front-most surface.
  for (int l = 0; layers > 1 && l < layers; ++l)
  {
    const GLenum bufs[3] = { GL_COLOR_ATTACHMENT0,
      l == frontIn ? static_cast<GLenum>(GL_COLOR_ATTACHMENT1) : GL_NONE, indexBuf };
    glDrawBuffers(3, bufs);
    glColorMask(l == 0, l == 1, l == 2, l == 3);
    if (l == frontIn)
    {
      glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    glClear(GL_DEPTH_BUFFER_BIT);
    prog.Set("uLayer", l);
    DrawMesh(ctx, prog, l);
  }
  if (ctx.Reference && layers > 1 && frontIn < 0)
  {
    // The front-most surface carries the proxy pixel it came from (target 1).
    const GLenum bufs[3] = { GL_NONE, GL_COLOR_ATTACHMENT1, GL_NONE };
    glDrawBuffers(3, bufs);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    prog.Set("uLayer", FrontLayer);
    DrawMesh(ctx, prog, FrontLayer);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

bool LayerSynthesisPass::Run(FrameContext& ctx)
{
  const ShaderConstants constants = { { "PROXY_CAMERAS", 1 },
    { "uPModel", static_cast<int>(ctx.Proxies.Camera.Model) },
    { "uVModel", static_cast<int>(ctx.View.Camera.Model) } };
  gl::Program* prog = ctx.Shaders.Get(
    "ProxySynthesisLayers_vs.glsl", "ProxySynthesisLayers_fs.glsl", constants);
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  const int vw = ctx.VW, vh = ctx.VH;
  gl::Texture* depth = &r.Ensure(r.SynthDepth, vw, vh);
  gl::Texture* source = ctx.Reference ? &r.Ensure(r.SynthSource, vw, vh) : nullptr;
  gl::Texture* index = ctx.WantIndex ? &r.Ensure(r.SynthIndex, vw, vh) : nullptr;
  ctx.BindTargets({ depth, source, index }, true, false);
  glClearColor(-1.0f, -1.0f, -1.0f, -1.0f);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  prog->Use();
  prog->Set("uNear", static_cast<float>(ctx.View.Near));
  prog->Set("uFar", static_cast<float>(ctx.View.Far));
  const float size[2] = { float(vw), float(vh) };
  prog->Set2("uViewSize", size);
  const float proxySize[2] = { float(ctx.Proxies.Width), float(ctx.Proxies.Height) };
  prog->Set2("uProxySize", proxySize);
  FrameContext::SetCamera(*prog, 'P', ctx.ProxyCam);
  FrameContext::SetCamera(*prog, 'V', ctx.ViewCam);
  this->DrawLayers(ctx, *prog);
  glDisable(GL_DEPTH_TEST);
  // The view box of the meshes drawn.
  int rect[4] = { INT_MAX, INT_MAX, INT_MIN, INT_MIN };
  bool any = false;
  const int layers = ctx.Proxies.NumLayers;
  for (int l = 0; l <= FrontLayer; ++l)
  {
    const MeshBuffers& mesh = r.Meshes[l];
    const bool drawn = layers == 1 ? l == 0 : (l < layers || l == FrontLayer);
    if (drawn && mesh.Version == ctx.Proxies.Version && mesh.Count > 0)
    {
      any = GrowViewBox(ctx.ViewCam, mesh.Lo, mesh.Hi, rect) || any;
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    this->Rect[k] = any ? rect[k] : 0;
  }
  r.FBO.Detach();
  return true;
}

void LayerSynthesisPass::Publish(FrameContext& ctx) const
{
  std::copy(this->Rect, this->Rect + 4, ctx.SynthRect);
}
} // namespace render
} // namespace proxyimages
