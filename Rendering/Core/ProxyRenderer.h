/**
 * The pass library's front door: draws proxies into the bound OpenGL 3.3 core context through
 * the pass graph. No VTK: the ParaView mapper (vtkProxyImageMapper) and the headless renderer
 * (proxyimages-render, EGL) are thin clients of this class, so both draw the same pixels.
 *
 * The context must be current for every call, including the destructor (or call
 * ReleaseGraphics() first while it is). The caller's GL state is restored after Render(), except
 * what the composite draws into the target framebuffer.
 */
#ifndef ProxyImages_ProxyRenderer_h
#define ProxyImages_ProxyRenderer_h

#include "FrameInputs.h"
#include "ProxySet.h"

#include <memory>
#include <string>
#include <vector>

namespace proxyimages
{
namespace render
{
/// The passes. The value is the pass's stable index (counters, times, LastFramePasses bits);
/// new passes are added at the end. The run order is prediction, layer synthesis, volume
/// synthesis, set layers, segment synthesis, confidence, normals, ambient occlusion, lighting, enhancement,
/// composite.
enum PassId : int
{
  PassSynthesis = 0,
  PassNormals,
  PassAmbientOcclusion,
  PassLighting,
  PassEnhancement,
  PassComposite,
  PassVolumeSynthesis,
  PassPrediction,
  PassSegmentSynthesis,
  PassConfidence,
  PassSetLayers,
  NumberOfPasses
};

/// What one frame did (for tests, profiling and the rotation warning).
struct FrameStats
{
  int PassesRun = 0;         ///< bit i set: pass i ran this frame
  bool Synthesized = false;  ///< the view was synthesized (else the proxies shown as they are)
  bool Identity = false;     ///< the view is the generating camera
  bool PredictionActive = false;
  /// The views of a camera set this frame drew from (indices, nearest first; one entry for a
  /// single proxy image) and whether the frame shows their merged segments (segment synthesis,
  /// run this frame or kept from an earlier one).
  std::vector<int> ChosenViews;
  bool MergedSegments = false;
  double PassTimes[NumberOfPasses] = {}; ///< ms, with FrameSettings::TimePasses
  /// With FrameSettings::CheckTargets: non-finite values in the targets that ran (-1: no
  /// check); the prediction against ColorModel::Predict (max difference, values over 1e-3;
  /// -1 when the frame did not predict).
  int NonFiniteTargetValues = -1;
  double PredictionMaxDifference = -1.0;
  int PredictionMismatches = -1;
};

class ProxyRenderer
{
public:
  ProxyRenderer();
  ~ProxyRenderer();
  ProxyRenderer(const ProxyRenderer&) = delete;
  ProxyRenderer& operator=(const ProxyRenderer&) = delete;

  /// Draws one frame. Returns false (and sets Error()) when nothing could be drawn: no GL
  /// 3.3 context, a shader that failed to compile, a view under 2x2 pixels.
  bool Render(const ProxySet& proxies, const FrameView& view, const FrameSettings& settings,
    FrameStats& stats);
  /// Draws one frame of a camera set: the nearest views (ViewSelection.h) are chosen for the
  /// view camera; with depth segments and Reference colouring their segments are merged by the
  /// segment synthesis, otherwise (and for everything else: layers, effects) the nearest view
  /// draws as a single proxy image would. False with Error() as above, and for a set whose
  /// views do not all have segments or all lack them, or that has no view.
  bool Render(const ProxyViewSet& set, const FrameView& view, const FrameSettings& settings,
    FrameStats& stats);
  const std::string& Error() const;
  /// A one-time warning to show the user (empty when none), e.g. a rotated view of proxies
  /// without depth layers. Cleared by the call.
  std::string TakeWarning();

  /// Frees every GL object (the context must be current). The next frame rebuilds what it needs.
  void ReleaseGraphics();
  /// Forgets every GL object without deleting it (its context is gone or not current); the
  /// next frame rebuilds what it needs.
  void Abandon();

  ///@{
  /// Counters since the last ResetCounters(): runs per pass, shader programs compiled.
  int PassRuns(int pass) const;
  int ShadersCompiled() const;
  void ResetCounters();
  static const char* PassName(int pass);
  /// Tests: draw with `text` instead of the shader file `file` (e.g. one that does not compile:
  /// its pass must not count as run); empty text restores the file.
  void OverrideShader(const std::string& file, const std::string& text);
  ///@}

private:
  class Internals;
  std::unique_ptr<Internals> Impl;
};
} // namespace render
} // namespace proxyimages

#endif
