/**
 * What a frame of the pass graph is drawn from, besides the proxies: the view (camera, viewport,
 * lights, target framebuffer) and the display settings. Plain values: the ParaView mapper fills
 * them from vtkRenderer / the display properties, the headless renderer from its command line.
 */
#ifndef ProxyImages_FrameInputs_h
#define ProxyImages_FrameInputs_h

#include "ProxyCamera.h"
#include "ProxySet.h"

#include <glm/glm.hpp>

#include <vector>

namespace proxyimages
{
namespace render
{
struct Light
{
  glm::dvec3 Direction{ 0.0, 0.0, 1.0 }; ///< world direction towards the light (unit)
  double Intensity = 1.0;                ///< intensity times the mean of its colour
};

struct FrameView
{
  /// The view camera; Camera.Width x Camera.Height is the viewport's size.
  CameraSpec Camera;
  double Near = 0.01, Far = 1000.0; ///< clipping range (distances along the view direction)
  int ViewportX = 0, ViewportY = 0; ///< the viewport's origin in the target framebuffer
  /// The framebuffer the composite draws into (0: the default one) and a scissor box in it that
  /// the composite stays within (ParaView's tile), when HasScissor.
  unsigned int TargetFramebuffer = 0;
  bool HasScissor = false;
  int Scissor[4] = { 0, 0, 0, 0 };
  /// The lights (at most 8 are used); none: a headlight.
  std::vector<Light> Lights;
};

enum class Coloring : int
{
  Layers = 0,
  Reference = 1
};

enum class OutputMode : int
{
  Color = 0,
  EncodedDepth = 1
};

enum class AOMethod : int
{
  Anisotropic = 0,
  UnsharpMask = 1
};

struct FrameSettings
{
  Coloring Colors = Coloring::Layers;
  bool Relighting = false;
  /// Whether relighting also modulates the Reference colouring (off: the stored volume
  /// rendering is shown as it was rendered, and relighting lights the depth layers only).
  bool RelightReference = false;
  double Ambient = 0.0, Diffuse = 1.0, Specular = 0.0, SpecularPower = 100.0;
  bool AmbientOcclusion = false;
  AOMethod AO = AOMethod::Anisotropic;
  double AORadius = 4.0, AOStrength = 0.8;
  bool Enhancement = false;
  double EnhancementStrength = 0.5, EnhancementContrast = 1.0, EnhancementRadius = 4.0;
  double SilhouetteThreshold = 8.0;
  /// An approximation, off (0) by default: the layer meshes merge cells of up to
  /// 2^MeshMergeLevels x 2^MeshMergeLevels blocks whose points lie within this many pixel
  /// footprints of the cell's two triangles (BuildLayerSurface's mergeTolerance and
  /// mergeLevels), crack-free; pixels no longer identical (Documentation/performance.md
  /// measures the error and the time).
  double MeshMergeTolerance = 0.0;
  /// The largest merged cell, 2^MeshMergeLevels blocks a side (1: 2x2 blocks; 1..12).
  int MeshMergeLevels = 1;
  bool VolumeSynthesis = true;
  int VolumeSteps = 96;
  OutputMode Output = OutputMode::Color;
  double DepthEncodingRange[2] = { 0.0, 1.0 };
  /// Colour and opacity of each depth layer (resolved by the client).
  float LayerColors[MaxLayers][3] = { { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 } };
  float LayerOpacities[MaxLayers] = { 1, 1, 1, 1 };

  /// Colour prediction: the display's opacity map sampled over ProxySet::OpacityRange with as
  /// many entries as ProxySet::GenerationOpacity (empty: no map), and a key that changes
  /// whenever the map does (the table is compared with the generating map only then).
  bool ColorPrediction = true;
  std::vector<float> OpacityTable;
  double OpacityTableKey = -1.0;

  /// Segment synthesis (proxies with depth segments, Reference colouring): steps of the view
  /// ray's march over the volume bounds' diagonal; and for a camera set, at most this many
  /// nearest views, a further one joining while its share of the angular weights is at least
  /// MergeMinShare (ViewSelection.h).
  int SegmentSteps = 64;
  /// The march at 1 / SegmentReduction of the view's resolution each way (1: every pixel), its
  /// image upsampled bilinearly (the march's cost falls with the square).
  int SegmentReduction = 1;
  int MaxMergedViews = 4;
  double MergeMinShare = 0.1;
  /// Draws the confidence map (views that saw the pixel, angle to the nearest stored ray,
  /// depth spread, unseen fraction) over the view: proxies with depth segments only.
  bool ShowConfidence = false;

  /// Tests: read back every float target that ran this frame and count non-finite values; and
  /// compare the prediction with the C++ path (FrameStats).
  bool CheckTargets = false;
  /// Profiling: time each pass between glFinish calls.
  bool TimePasses = false;
};
} // namespace render
} // namespace proxyimages

#endif
