/**
 * What the passes of one frame share: the inputs (proxies, view, settings), what the frame
 * decided from them (identity, colouring, which effects), the GL resources that outlive the
 * frame (targets, uploaded proxies, meshes), and what earlier passes of the frame left for the
 * later ones (boxes, the Reference source). Owned by ProxyRenderer; passes get a reference.
 */
#ifndef ProxyImages_FrameContext_h
#define ProxyImages_FrameContext_h

#include "AttenuationPropagation.h"
#include "FrameInputs.h"
#include "GLObjects.h"
#include "ProxyCamera.h"
#include "ProxyRenderer.h"
#include "ProxySet.h"
#include "ShaderLibrary.h"

#include <glm/glm.hpp>

#include <vector>

namespace proxyimages
{
namespace render
{
class PassGraph;

/// A layer mesh on the GPU (see LayerSurface), built once per proxy set and threshold.
struct MeshBuffers
{
  double Version = -1.0;
  double Threshold = 0.0, Tolerance = 0.0;
  int Levels = 1;
  gl::Buffer Positions, Indices;
  int Count = 0;
  glm::dvec3 Lo{ 0.0 }, Hi{ -1.0 };
  /// The front mesh only: the layer whose mesh it is exactly (FrontSourceLayer), -1 none.
  int SameAs = -1;
};

/// The volume synthesis shell's columns and back face on the GPU (see ShellColumns).
struct ShellBuffers
{
  double Version = -1.0, Threshold = 0.0, Thickness = 0.0, Tolerance = 0.0;
  int Layer = -1, Levels = 1;
  gl::Buffer Columns, ColumnIndices, BackPositions;
  int ColumnCount = 0;
  glm::dvec3 Lo{ 0.0 }, Hi{ -1.0 };
};

/// One stored view's depth segments on the GPU (segment synthesis), per ProxySet::Version:
/// Colors W x H x S (slot k's RGBA at depth k), Depths W x H x ceil(S/2) (near, far of slots
/// 2m and 2m+1), Info W x H (count, first near, last far, transmittance after the last).
struct SegmentTextures
{
  double Version = -1.0;
  long long LastUse = -1;
  gl::Texture Segments; ///< SegmentSlots.h's texel runs: Texels() x Width x Height
};

/// The layer meshes of another view of a camera set (SetLayersPass), per view version.
struct SetViewMeshes
{
  double Version = -1.0, Threshold = 0.0;
  long long LastUse = -1;
  MeshBuffers Layers[MaxLayers];
};

/// GL objects that outlive a frame.
struct FrameResources
{
  gl::Framebuffer FBO;
  gl::VertexArray QuadVAO, MeshVAO;
  // The proxies as uploaded (per ProxySet::Version).
  double UploadedVersion = -1.0;
  gl::Texture ProxyDepth, ProxyReference;
  // View-sized targets (dropped when the view size changes).
  int ViewW = 0, ViewH = 0;
  gl::Texture SynthDepth, SynthSource, SynthIndex, Diffuse, Specular, VolumeColor;
  gl::DepthBuffer ViewDepth;
  bool LightingCleared = false;
  // Proxy-sized targets (dropped with new proxies).
  gl::Texture Normals[MaxLayers], AO, Enhance;
  gl::Texture PredAttenuation, PredModel, Predicted;
  MeshBuffers Meshes[MaxLayers + 1];
  ShellBuffers Shell;
  // Segment synthesis: the views' segments (a cache of the last views used, by version) and
  // its view-sized targets (dropped with the view targets).
  std::vector<SegmentTextures> SegmentViews;
  long long FrameNumber = 0;
  gl::Texture MergedColor, Confidence;
  gl::Texture MergedReduced; // the march at SegmentReduction, before its upsampling
  // The chosen views' occupancy grid (empty-space skipping), per views and bounds.
  gl::Texture Occupancy;
  std::vector<double> OccupancyKey;
  // Layers colouring of a set: the other views' meshes and their layer depths (view-sized).
  std::vector<SetViewMeshes> SetMeshes;
  gl::Texture SetLayerDepth;

  void ReleaseViewTargets();
  void ReleaseProxyTargets();
  /// The target `t` of the view's size (or the proxies' when `proxySized`), made on first use.
  gl::Texture& Ensure(gl::Texture& t, int w, int h);
};

/// Colour prediction's CPU state: the display's map compared with the generating map, and its
/// propagation, redone only when the map (its key) or the proxies change.
struct PredictionState
{
  double MapKey[2] = { -1.0, -1.0 };
  bool MapDiffers = false;
  std::vector<float> Table;
  AttenuationPropagation Propagation;
};

struct FrameContext
{
  FrameContext(const ProxySet& p, const FrameView& v, const FrameSettings& s, FrameStats& st,
    FrameResources& r, ShaderLibrary& sh, const PassGraph& g)
    : Proxies(p)
    , View(v)
    , Settings(s)
    , Stats(st)
    , ProxyCam(p.Camera)
    , ViewCam(v.Camera)
    , Resources(r)
    , Shaders(sh)
    , Graph(g)
  {
  }
  const ProxySet& Proxies;
  const FrameView& View;
  const FrameSettings& Settings;
  FrameStats& Stats;
  const ProxyCamera ProxyCam, ViewCam;
  FrameResources& Resources;
  ShaderLibrary& Shaders;
  const PassGraph& Graph;

  // Decided before the passes run.
  int VW = 0, VH = 0;
  bool Identity = false;  ///< the view is the generating camera (never for volume distortion)
  bool Layers = false;    ///< the proxies have depth layers
  bool Reference = false; ///< Reference colouring
  bool Synthesize = false;
  bool WantIndex = false; ///< synthesis carries the proxy pixel per layer (proxy-space effects)
  bool WantVolume = false;
  bool Lit = false;       ///< relighting applies (Relighting, and RelightReference with Reference)
  bool Predict = false; ///< the display's opacity map differs and there is a model
  /// Segment synthesis: the views whose segments draw the Reference colouring (nearest first;
  /// the proxies themselves for one view with segments; empty: none), their angles (degrees).
  std::vector<const ProxySet*> SegmentViews;
  std::vector<double> SegmentAngles;
  /// A camera set's other chosen views (after the nearest), whose layers fill what the nearest
  /// view did not see (Layers colouring; SetLayersPass).
  std::vector<const ProxySet*> OtherViews;
  bool MergeSegments = false; ///< the segment synthesis draws this frame's Reference colouring
  bool ShowConfidence = false; ///< the confidence map is drawn over the view
  /// The world box the segment synthesis marches (the chosen views' volume bounds).
  double MarchBounds[6] = { 0, 0, 0, 0, 0, 0 };
  const PredictionState* Prediction = nullptr;

  // Left by earlier passes.
  bool Predicted = false;
  int SynthRect[4] = { 0, 0, 0, 0 };  ///< view box of the synthesis meshes
  int VolumeRect[4] = { 0, 0, 0, 0 }; ///< ... and of the volume synthesis shell
  int SegmentRect[4] = { 0, 0, 0, 0 }; ///< view box of the segment synthesis (the bounds)
  std::vector<float> LightDirections, LightIntensities; ///< at most 8; none: a headlight
  /// The host's scissor box when its scissor test was on as the frame began (ParaView's tile).
  bool HostScissor = false;
  int HostScissorBox[4] = { 0, 0, 0, 0 };

  /// The Reference the later passes take (the prediction when it ran) and its version.
  const gl::Texture& ReferenceTexture() const
  {
    return this->Predicted ? this->Resources.Predicted : this->Resources.ProxyReference;
  }
  double ReferenceVersion() const;
  /// The depth layers as seen from the view: the proxies' own at the generating camera, the
  /// synthesis output otherwise.
  const gl::Texture& Geometry() const
  {
    return this->Identity ? this->Resources.ProxyDepth : this->Resources.SynthDepth;
  }
  bool HaveGeometry() const { return this->Layers && static_cast<bool>(this->Geometry()); }
  double GeometryVersion() const;
  bool HaveIndex() const
  {
    return this->Identity || (this->WantIndex && static_cast<bool>(this->Resources.SynthIndex));
  }

  /// Binds the pass FBO with `colors` (null: no target) at the view's (or proxies') size with
  /// the plain state every pass starts from (no blending, no scissor, all channels).
  void BindTargets(std::initializer_list<const gl::Texture*> colors, bool depth, bool proxySized);
  /// Sets the camera uniforms of `which` ('P' proxy, 'V' view).
  static void SetCamera(gl::Program& p, char which, const ProxyCamera& cam);
  /// Draws the full-screen quad with `p` in use.
  void DrawQuad();
};
} // namespace render
} // namespace proxyimages

#endif
