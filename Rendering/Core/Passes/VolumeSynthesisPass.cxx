#include "VolumeSynthesisPass.h"

#include "FrameContext.h"
#include "LayerMeshes.h"
#include "PassGraph.h"
#include "ProxyGeometry.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{
namespace render
{
namespace
{
int FrontMesh(const FrameContext& ctx)
{
  return ctx.Proxies.NumLayers == 1 ? 0 : FrontLayer; // the mesh SynthSource came from
}
}

bool VolumeSynthesisPass::Wanted(const FrameContext& ctx) const
{
  return ctx.WantVolume && ctx.Graph.Valid(PassSynthesis);
}

std::vector<double> VolumeSynthesisPass::Key(const FrameContext& ctx) const
{
  return { ctx.Proxies.Version, ctx.Graph.Version(PassSynthesis),
    double(ctx.Settings.VolumeSteps), ctx.ReferenceVersion() };
}

void VolumeSynthesisPass::EnsureShell(
  FrameContext& ctx, int front, double thickness, bool wantBack) const
{
  ShellBuffers& shell = ctx.Resources.Shell;
  const double threshold = ctx.Settings.SilhouetteThreshold;
  const double tolerance = ctx.Settings.MeshMergeTolerance;
  const int levels = MergeLevels(ctx.Settings);
  const bool stale = shell.Version != ctx.Proxies.Version || shell.Threshold != threshold ||
    shell.Thickness != thickness || shell.Layer != front || shell.Tolerance != tolerance ||
    shell.Levels != levels;
  if (!stale && (!wantBack || shell.BackPositions))
  {
    return;
  }
  const LayerSurface surface = BuildLayerSurface(ctx.Proxies, ctx.ProxyCam, front, threshold);
  ctx.Resources.MeshVAO.Bind();
  if (stale)
  {
    ShellColumns columns = BuildShellColumns(ctx.ProxyCam, surface, ctx.Proxies.Width,
      ctx.Proxies.Height, thickness, ctx.Proxies.VolumeBounds);
    shell.ColumnCount = columns.Count;
    shell.Lo = columns.Lo;
    shell.Hi = columns.Hi;
    if (columns.Vertices.empty())
    {
      columns.Vertices.assign(4, 0.0f); // a buffer must not be empty; ColumnCount stays 0
      columns.Indices.push_back(0);
    }
    shell.Columns.Upload(GL_ARRAY_BUFFER, columns.Vertices);
    shell.ColumnIndices.Upload(GL_ELEMENT_ARRAY_BUFFER, columns.Indices);
    shell.BackPositions.Reset();
    shell.Version = ctx.Proxies.Version;
    shell.Threshold = threshold;
    shell.Thickness = thickness;
    shell.Layer = front;
    shell.Tolerance = tolerance;
    shell.Levels = levels;
  }
  if (wantBack)
  {
    // The back face is drawn with the front mesh's triangles: with merged meshes, from the
    // merged mesh's points (those on merged edges moved onto them), so it has no crack either.
    const LayerSurface merged = tolerance > 0.0
      ? BuildLayerSurface(ctx.Proxies, ctx.ProxyCam, front, threshold, tolerance, levels)
      : LayerSurface();
    shell.BackPositions.Upload(GL_ARRAY_BUFFER,
      BuildShellBack(ctx.ProxyCam, tolerance > 0.0 ? merged : surface, thickness));
  }
}

void VolumeSynthesisPass::SetUniforms(FrameContext& ctx, gl::Program& prog, double thickness) const
{
  const double* b = ctx.Proxies.VolumeBounds;
  const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
  prog.Use();
  prog.Set("uSource", 0);
  prog.Set("uReference", 1);
  const float psize[2] = { float(ctx.Proxies.Width), float(ctx.Proxies.Height) };
  const float vsize[2] = { float(ctx.VW), float(ctx.VH) };
  prog.Set2("uProxySize", psize);
  prog.Set2("uViewSize", vsize);
  prog.Set("uNear", static_cast<float>(ctx.View.Near));
  prog.Set("uFar", static_cast<float>(ctx.View.Far));
  prog.Set("uThickness", static_cast<float>(thickness));
  const float eps = static_cast<float>(1e-5 * diag);
  const float bmin[3] = { float(b[0]) - eps, float(b[2]) - eps, float(b[4]) - eps };
  const float bmax[3] = { float(b[1]) + eps, float(b[3]) + eps, float(b[5]) + eps };
  prog.Set3("uBoundsMin", bmin);
  prog.Set3("uBoundsMax", bmax);
  FrameContext::SetCamera(prog, 'P', ctx.ProxyCam);
  FrameContext::SetCamera(prog, 'V', ctx.ViewCam);
  const glm::dvec3 e = ctx.View.Camera.Position - ctx.Proxies.Camera.Position;
  const float eyeFrom[3] = { float(e.x), float(e.y), float(e.z) };
  const float eyeIn[3] = { float(glm::dot(e, ctx.ProxyCam.Right())),
    float(glm::dot(e, ctx.ProxyCam.Up())), float(glm::dot(e, ctx.ProxyCam.Forward())) };
  prog.Set3("uEyeFromProxy", eyeFrom);
  prog.Set3("uEyeInProxy", eyeIn);
}

bool VolumeSynthesisPass::Run(FrameContext& ctx)
{
  FrameResources& r = ctx.Resources;
  const int front = FrontMesh(ctx);
  const double thickness = ShellThickness(ctx.Proxies.VolumeBounds, ctx.Settings.VolumeSteps);
  const bool wantBack = BackFaceReachable(ctx.ViewCam, ctx.ProxyCam, ctx.Proxies.VolumeBounds);
  const int vm = static_cast<int>(ctx.View.Camera.Model);
  const int pm = ctx.Proxies.Camera.Model == CameraModelType::Orthographic ? 1 : 0;
  const ShaderConstants constants = { { "PROXY_CAMERAS", 1 }, { "uPModel", pm }, { "uVModel", vm } };
  EnsureShell(ctx, front, thickness, wantBack);
  const ShellBuffers& shell = r.Shell;
  const MeshBuffers& frontMesh = r.Meshes[front];
  const bool drawBack = wantBack && shell.BackPositions && frontMesh.Count > 0 &&
    frontMesh.Version == ctx.Proxies.Version;
  gl::Program* columns = shell.ColumnCount > 0
    ? ctx.Shaders.Get("ProxySynthesisVolume_vs.glsl", "ProxySynthesisVolume_fs.glsl", constants)
    : nullptr;
  gl::Program* back = drawBack ? ctx.Shaders.Get("ProxySynthesisVolumeBack_vs.glsl",
                                   "ProxySynthesisVolumeBack_fs.glsl", constants)
                               : nullptr;
  if ((shell.ColumnCount > 0 && !columns) || (drawBack && !back))
  {
    return false;
  }
  // The view box of the result: the synthesis box and the shell's world box projected.
  std::copy(ctx.SynthRect, ctx.SynthRect + 4, this->Rect);
  if (shell.ColumnCount > 0 || drawBack)
  {
    GrowViewBox(ctx.ViewCam, shell.Lo, shell.Hi, this->Rect);
  }
  // The shell's hits (alpha -1: none, the front face is the hit) within that box: the
  // composite, scissored to it, reads nothing outside.
  ctx.BindTargets({ &r.Ensure(r.VolumeColor, ctx.VW, ctx.VH) }, true, false);
  const int* vr = this->Rect;
  glEnable(GL_SCISSOR_TEST);
  glScissor(vr[0], vr[1], std::max(0, vr[2] - vr[0]), std::max(0, vr[3] - vr[1]));
  glClearColor(0.0f, 0.0f, 0.0f, -1.0f);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  if (columns || back)
  {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    r.SynthSource.Bind(0);
    ctx.ReferenceTexture().Bind(1);
    r.MeshVAO.Bind();
    if (columns)
    {
      this->SetUniforms(ctx, *columns, thickness);
      const GLint loc = BindPoints(*columns, "aColumn", shell.Columns, 4);
      shell.ColumnIndices.Bind();
      glDrawElements(GL_TRIANGLES, 6 * shell.ColumnCount, GL_UNSIGNED_INT, nullptr);
      if (loc >= 0)
      {
        glDisableVertexAttribArray(static_cast<GLuint>(loc));
      }
    }
    if (back)
    {
      this->SetUniforms(ctx, *back, thickness);
      const GLint loc = BindPoints(*back, "aWorld", shell.BackPositions, 4);
      frontMesh.Indices.Bind();
      glDrawElements(GL_TRIANGLES, frontMesh.Count, GL_UNSIGNED_INT, nullptr);
      if (loc >= 0)
      {
        glDisableVertexAttribArray(static_cast<GLuint>(loc));
      }
    }
    glDisable(GL_DEPTH_TEST);
  }
  r.FBO.Detach();
  return true;
}

void VolumeSynthesisPass::Publish(FrameContext& ctx) const
{
  std::copy(this->Rect, this->Rect + 4, ctx.VolumeRect);
}
} // namespace render
} // namespace proxyimages
