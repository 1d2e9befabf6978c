/**
 * Colour prediction (paper 6.3), proxy space: the volume rendering under the display's new
 * opacity map from the stored Attenuation, the propagation ratios (FrameContext::Prediction) and
 * the colour model (ProxySet::Model), the GLSL twin of ColorModel::Predict. Its target
 * (Predicted) replaces the stored Reference for the later passes (FrameContext::Predicted).
 */
#ifndef ProxyImages_PredictionPass_h
#define ProxyImages_PredictionPass_h

#include "Pass.h"

namespace proxyimages
{
namespace render
{
class PredictionPass : public Pass
{
public:
  PredictionPass()
    : Pass(PassPrediction, "colour prediction")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "Predicted" }; }
  void Publish(FrameContext& ctx) const override;

private:
  /// The attenuation (W x H x Q, four intervals a texel) and model ((4Q + 1) x K) textures.
  static void UploadModel(FrameContext& ctx);
};
} // namespace render
} // namespace proxyimages

#endif
