/**
 * The confidence map (issue 11 item 4), computed only when it is shown (ShowConfidence): per
 * view pixel, over the matter its ray meets, the mean number of stored views that saw it, the
 * mean angle to the nearest stored ray through it (degrees), the spread of its depth along the
 * view ray, and the part of what the view ray sees that no stored view saw (outside their
 * frames, or hidden from them behind matter) (Confidence, RGBA; w -1 where the ray misses the
 * bounds). The same march and weights as the
 * segment synthesis (ProxySegmentSynthesis_fs.glsl with PROXY_CONFIDENCE 1), which uses these
 * quantities as its per-sample weights without writing the map. The composite draws it over
 * the view.
 */
#ifndef ProxyImages_ConfidencePass_h
#define ProxyImages_ConfidencePass_h

#include "Pass.h"

namespace proxyimages
{
namespace render
{
class ConfidencePass : public Pass
{
public:
  ConfidencePass()
    : Pass(PassConfidence, "confidence")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "Confidence" }; }
};
} // namespace render
} // namespace proxyimages

#endif
