#include "SetLayersPass.h"

#include "FrameContext.h"
#include "LayerMeshes.h"
#include "PassGraph.h"
#include "ProxyGeometry.h"

#include <algorithm>
#include <climits>

namespace proxyimages
{
namespace render
{
namespace
{
// The meshes of one other view, uploaded when stale (a small cache by view version).
SetViewMeshes& EnsureViewMeshes(FrameContext& ctx, const ProxySet& p)
{
  auto& cache = ctx.Resources.SetMeshes;
  const double threshold = ctx.Settings.SilhouetteThreshold;
  for (SetViewMeshes& m : cache)
  {
    if (m.Version == p.Version && m.Threshold == threshold)
    {
      m.LastUse = ctx.Resources.FrameNumber;
      return m;
    }
  }
  SetViewMeshes* slot = nullptr;
  if (cache.size() < 8)
  {
    cache.emplace_back();
    slot = &cache.back();
  }
  else
  {
    slot = &*std::min_element(cache.begin(), cache.end(),
      [](const SetViewMeshes& a, const SetViewMeshes& b) { return a.LastUse < b.LastUse; });
  }
  SetViewMeshes& m = *slot;
  const ProxyCamera cam(p.Camera);
  ctx.Resources.MeshVAO.Bind();
  for (int l = 0; l < p.NumLayers; ++l)
  {
    LayerSurface surface = BuildLayerSurface(p, cam, l, threshold, 0.0);
    MeshBuffers& mesh = m.Layers[l];
    mesh.Count = static_cast<int>(surface.Indices.size());
    mesh.Lo = surface.Lo;
    mesh.Hi = surface.Hi;
    if (surface.Indices.empty())
    {
      surface.Indices.push_back(0);
    }
    mesh.Positions.Upload(GL_ARRAY_BUFFER, surface.Xyz);
    mesh.Indices.Upload(GL_ELEMENT_ARRAY_BUFFER, surface.Indices);
  }
  m.Version = p.Version;
  m.Threshold = threshold;
  m.LastUse = ctx.Resources.FrameNumber;
  return m;
}
} // namespace

bool SetLayersPass::Wanted(const FrameContext& ctx) const
{
  return ctx.Synthesize && ctx.Layers && !ctx.Reference && !ctx.OtherViews.empty() &&
    ctx.Graph.Valid(PassSynthesis);
}

std::vector<double> SetLayersPass::Key(const FrameContext& ctx) const
{
  const CameraSpec& v = ctx.View.Camera;
  std::vector<double> key = { double(v.Model), v.Position.x, v.Position.y, v.Position.z,
    v.FocalPoint.x, v.FocalPoint.y, v.FocalPoint.z, v.ViewUp.x, v.ViewUp.y, v.ViewUp.z,
    v.ViewAngle, v.ParallelScale, double(ctx.VW), double(ctx.VH), ctx.View.Near, ctx.View.Far,
    ctx.Settings.SilhouetteThreshold, double(ctx.Proxies.NumLayers) };
  for (const ProxySet* p : ctx.OtherViews)
  {
    key.push_back(p->Version);
  }
  return key;
}

bool SetLayersPass::Run(FrameContext& ctx)
{
  FrameResources& r = ctx.Resources;
  // Meshes first (uploads bind buffers), then the draws.
  std::vector<SetViewMeshes*> meshes;
  for (const ProxySet* p : ctx.OtherViews)
  {
    meshes.push_back(&EnsureViewMeshes(ctx, *p));
  }
  for (size_t i = 0; i < meshes.size(); ++i)
  {
    meshes[i] = &EnsureViewMeshes(ctx, *ctx.OtherViews[i]); // the cache may have moved
  }
  ctx.BindTargets({ &r.Ensure(r.SetLayerDepth, ctx.VW, ctx.VH) }, true, false);
  glClearColor(-1.0f, -1.0f, -1.0f, -1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  int rect[4] = { INT_MAX, INT_MAX, INT_MIN, INT_MIN };
  bool any = false;
  for (int l = 0; l < ctx.Proxies.NumLayers; ++l)
  {
    glColorMask(l == 0, l == 1, l == 2, l == 3);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    for (size_t i = 0; i < meshes.size(); ++i)
    {
      const ProxySet& p = *ctx.OtherViews[i];
      const MeshBuffers& mesh = meshes[i]->Layers[l];
      if (l >= p.NumLayers || mesh.Count == 0)
      {
        continue;
      }
      const ShaderConstants constants = { { "PROXY_CAMERAS", 1 },
        { "uPModel", static_cast<int>(p.Camera.Model) },
        { "uVModel", static_cast<int>(ctx.View.Camera.Model) } };
      gl::Program* prog = ctx.Shaders.Get(
        "ProxySynthesisLayers_vs.glsl", "ProxySynthesisLayers_fs.glsl", constants);
      if (!prog)
      {
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_DEPTH_TEST);
        r.FBO.Detach();
        return false;
      }
      prog->Use();
      prog->Set("uNear", static_cast<float>(ctx.View.Near));
      prog->Set("uFar", static_cast<float>(ctx.View.Far));
      const float size[2] = { float(ctx.VW), float(ctx.VH) };
      prog->Set2("uViewSize", size);
      const float proxySize[2] = { float(p.Width), float(p.Height) };
      prog->Set2("uProxySize", proxySize);
      prog->Set("uLayer", l);
      FrameContext::SetCamera(*prog, 'P', ProxyCamera(p.Camera));
      FrameContext::SetCamera(*prog, 'V', ctx.ViewCam);
      r.MeshVAO.Bind();
      const GLint loc = BindPoints(*prog, "aWorld", mesh.Positions, 3);
      mesh.Indices.Bind();
      glDrawElements(GL_TRIANGLES, mesh.Count, GL_UNSIGNED_INT, nullptr);
      if (loc >= 0)
      {
        glDisableVertexAttribArray(static_cast<GLuint>(loc));
      }
      any = GrowViewBox(ctx.ViewCam, mesh.Lo, mesh.Hi, rect) || any;
    }
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  r.FBO.Detach();
  this->Any = any;
  for (int k = 0; k < 4; ++k)
  {
    this->Rect[k] = any ? rect[k] : 0;
  }
  return true;
}

void SetLayersPass::Publish(FrameContext& ctx) const
{
  if (!this->Any)
  {
    return;
  }
  // The composite's box covers the other views' meshes too.
  int* s = ctx.SynthRect;
  const bool none = s[2] <= s[0] || s[3] <= s[1];
  s[0] = none ? this->Rect[0] : std::min(s[0], this->Rect[0]);
  s[1] = none ? this->Rect[1] : std::min(s[1], this->Rect[1]);
  s[2] = none ? this->Rect[2] : std::max(s[2], this->Rect[2]);
  s[3] = none ? this->Rect[3] : std::max(s[3], this->Rect[3]);
}
} // namespace render
} // namespace proxyimages
