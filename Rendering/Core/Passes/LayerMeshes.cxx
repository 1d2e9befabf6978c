#include "LayerMeshes.h"

#include "ProxyGeometry.h"

namespace proxyimages
{
namespace render
{
MeshBuffers& EnsureMesh(FrameContext& ctx, int layer)
{
  MeshBuffers& mesh = ctx.Resources.Meshes[layer];
  const double threshold = ctx.Settings.SilhouetteThreshold;
  const double tolerance = ctx.Settings.MeshMergeTolerance;
  const int levels = MergeLevels(ctx.Settings);
  if (mesh.Version == ctx.Proxies.Version && mesh.Threshold == threshold &&
    mesh.Tolerance == tolerance && mesh.Levels == levels && mesh.Positions &&
    mesh.Indices)
  {
    return mesh;
  }
  // Distortion proxies fill their depth jumps (BuildLayerSurface): no effect on other models.
  LayerSurface surface =
    BuildLayerSurface(ctx.Proxies, ctx.ProxyCam, layer, threshold, tolerance, levels, true);
  mesh.Count = static_cast<int>(surface.Indices.size());
  mesh.Lo = surface.Lo;
  mesh.Hi = surface.Hi;
  if (surface.Indices.empty())
  {
    surface.Indices.push_back(0); // a buffer must not be empty; Count stays 0
  }
  ctx.Resources.MeshVAO.Bind();
  mesh.Positions.Upload(GL_ARRAY_BUFFER, surface.Xyz);
  mesh.Indices.Upload(GL_ELEMENT_ARRAY_BUFFER, surface.Indices);
  mesh.Version = ctx.Proxies.Version;
  mesh.Threshold = threshold;
  mesh.Tolerance = tolerance;
  mesh.Levels = levels;
  mesh.SameAs = layer == FrontLayer ? FrontSourceLayer(ctx.Proxies) : -1;
  return mesh;
}

int MergeLevels(const FrameSettings& s)
{
  return s.MeshMergeTolerance > 0.0 ? s.MeshMergeLevels : 1;
}

GLint BindPoints(gl::Program& prog, const char* name, const gl::Buffer& buffer, int components)
{
  const GLint loc = prog.Attribute(name);
  buffer.Bind();
  if (loc >= 0)
  {
    glEnableVertexAttribArray(static_cast<GLuint>(loc));
    glVertexAttribPointer(static_cast<GLuint>(loc), components, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  return loc;
}

void DrawMesh(FrameContext& ctx, gl::Program& prog, int layer)
{
  MeshBuffers& mesh = EnsureMesh(ctx, layer);
  if (mesh.Count == 0)
  {
    return;
  }
  ctx.Resources.MeshVAO.Bind();
  const GLint loc = BindPoints(prog, "aWorld", mesh.Positions, 3);
  mesh.Indices.Bind();
  glDrawElements(GL_TRIANGLES, mesh.Count, GL_UNSIGNED_INT, nullptr);
  if (loc >= 0)
  {
    glDisableVertexAttribArray(static_cast<GLuint>(loc));
  }
}
} // namespace render
} // namespace proxyimages
