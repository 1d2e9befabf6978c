/**
 * The layer meshes on the GPU (FrameResources::Meshes), shared by the layer and volume
 * synthesis passes: built from the CPU geometry (ProxyGeometry) once per proxy set and
 * silhouette threshold, drawn with a program whose `aWorld` attribute takes their points.
 */
#ifndef ProxyImages_LayerMeshes_h
#define ProxyImages_LayerMeshes_h

#include "FrameContext.h"

namespace proxyimages
{
namespace render
{
/// The mesh of `layer` (0..MaxLayers-1 or FrontLayer), uploaded when stale.
MeshBuffers& EnsureMesh(FrameContext& ctx, int layer);
/// The merge levels the meshes use: MeshMergeLevels while MeshMergeTolerance is above 0, else 1
/// (no merging: the levels change nothing, so they key nothing).
int MergeLevels(const FrameSettings& s);
/// Draws it with `prog` in use (nothing when it has no triangle).
void DrawMesh(FrameContext& ctx, gl::Program& prog, int layer);
/// Points `prog`'s attribute `name` at `buffer` (4 or 3 floats a vertex) in the mesh vertex
/// array (bound); returns the location (-1: the program does not read it).
GLint BindPoints(gl::Program& prog, const char* name, const gl::Buffer& buffer, int components);
} // namespace render
} // namespace proxyimages

#endif
