/**
 * The proxies as the pass library sees them: plain arrays on the CPU, no VTK. The ParaView mapper
 * and the headless renderer both fill one from a proxy image data set
 * (Rendering/ProxySetImport.h) and hand it to a ProxyRenderer.
 */
#ifndef ProxyImages_ProxySet_h
#define ProxyImages_ProxySet_h

#include "ColorModel.h"
#include "ProxyCamera.h"

#include <string>
#include <vector>

namespace proxyimages
{
namespace render
{
/// Up to four depth layers (the first four isovalues) are drawn.
constexpr int MaxLayers = 4;

struct ProxySet
{
  /// Bumped by the owner whenever any array below changes: every pass keyed on the proxies
  /// reruns. Two sets with the same Version are taken to be the same.
  double Version = 0.0;

  CameraSpec Camera; ///< the generating camera (Camera.Width x Camera.Height pixels)
  int Width = 0, Height = 0;

  int NumLayers = 0;             ///< depth layers used (0..MaxLayers)
  std::vector<float> Depth;      ///< 4 per pixel (RGBA order = layers), -1 no hit or no layer
  bool HasDistortion = false;    ///< volume distortion camera with Distortion stored
  std::vector<float> Distortion; ///< 4 per pixel (0 where none)
  bool HasReference = false;
  std::vector<float> Reference; ///< 4 per pixel, premultiplied linear RGBA

  bool HasBounds = false;
  double VolumeBounds[6] = { 0, 0, 0, 0, 0, 0 };
  std::vector<double> IsoValues;
  std::vector<double> GenerationColors; ///< 256 x 3 over GenerationRange (may be empty)
  double GenerationRange[2] = { 0.0, 1.0 };
  std::string ScalarArrayName;

  /// The colour model (paper 6.3) when the proxies carry one that fits their intervals.
  bool HasModel = false;
  ColorModel Model;
  std::vector<float> GenerationOpacity; ///< GenerationOpacityTable (256)
  double OpacityRange[2] = { 0.0, 1.0 };  ///< GenerationTableRange
  std::vector<double> Edges;              ///< IntervalEdges (L + 1)
  int PropagationMethod = 2;              ///< ColorModelPropagation
  std::vector<float> Attenuation;         ///< n x L

  /// Depth segments (DepthSegments != Off): up to NumSegments per pixel, front to back.
  /// SegmentColor 4 per slot (premultiplied RGBA of the segment composited alone), SegmentDepth
  /// 2 per slot (near, far ray distance as Depth measures it, -1 unused), SegmentCount 1 per
  /// pixel. Read only by the segment synthesis pass (Passes/SegmentSynthesisPass).
  bool HasSegments = false;
  int NumSegments = 0; ///< MaximumSegments (slots per pixel)
  std::vector<float> SegmentColor, SegmentDepth, SegmentCount;
  double SampleDistance = 0.0; ///< the generator's sample length (0: unknown)
};

/// A camera set (CameraSet != Single): the views' proxies, each complete, in block order.
/// Views[i].Version must be unique among the views and bumped when view i changes.
struct ProxyViewSet
{
  std::vector<ProxySet> Views;
  std::string CameraSet; ///< Ring, Sphere, ... (empty: unknown)
};

/// The colour and opacity of each layer when nothing else says: the generating colour map at the
/// layer's isovalue (white without one), opacity 1 for one layer, 0.5 for several.
void DefaultLayerAppearance(const ProxySet& set, int layer, float rgb[3], float& opacity);
} // namespace render
} // namespace proxyimages

#endif
