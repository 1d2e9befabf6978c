/**
 * The composite (every frame): the layers (LayerColors, LayerOpacities) or the Reference
 * carried to the view by synthesis, shaded by the effects that ran, blended (premultiplied,
 * ONE / ONE_MINUS_SRC_ALPHA) into the client's framebuffer at its viewport; scissored to the
 * synthesis (or volume, or segment synthesis) box; the confidence map over the view when shown. OutputMode::EncodedDepth writes the front depth instead (tests).
 * Specialised per feature set: only the effects that are on are compiled in.
 */
#ifndef ProxyImages_CompositePass_h
#define ProxyImages_CompositePass_h

#include "Pass.h"

namespace proxyimages
{
namespace gl
{
class Program;
}
}

namespace proxyimages
{
namespace render
{
class CompositePass : public Pass
{
public:
  CompositePass()
    : Pass(PassComposite, "composite")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext&) const override { return {}; }
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "the client's framebuffer" }; }
  bool EveryFrame() const override { return true; }

private:
  /// Which effects the frame composites (each also needs its pass to be valid).
  struct Features
  {
    bool Lighting, AO, Enhance, Volume;
    int Layers;
    bool Merged, Confidence; ///< segment synthesis colour; the confidence map drawn over it
    bool SetLayers;          ///< a set's other views win layers the nearest one missed or hid
  };
  /// The set layers' pixel footprint a t + b at view-ray distance t: a, or b with `constant`.
  static float SetFootprint(const FrameContext& ctx, bool constant);
  static Features FeaturesOf(const FrameContext& ctx);
  static void SetState(FrameContext& ctx, const Features& f);
  static void SetUniforms(FrameContext& ctx, gl::Program& prog, const Features& f);
};
} // namespace render
} // namespace proxyimages

#endif
