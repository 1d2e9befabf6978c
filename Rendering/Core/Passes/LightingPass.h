/**
 * Relighting (view space): Blinn-Phong with the view's lights (FrameContext light directions
 * and intensities: ParaView's light kit or headlight) on the proxy-space normals, looked up
 * through SynthIndex; diffuse and specular targets, scissored to the synthesis box.
 */
#ifndef ProxyImages_LightingPass_h
#define ProxyImages_LightingPass_h

#include "Pass.h"

namespace proxyimages
{
namespace render
{
class LightingPass : public Pass
{
public:
  LightingPass()
    : Pass(PassLighting, "lighting")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "Diffuse", "Specular" }; }
};
} // namespace render
} // namespace proxyimages

#endif
