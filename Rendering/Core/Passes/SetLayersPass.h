/**
 * Layers colouring of a camera set (issue 11 item 3): where the nearest view has no hit for a
 * layer (what it did not see: disocclusions, what its frame cut off), the other chosen views
 * fill it. Their layer meshes (built once per view version, like the nearest view's) are drawn
 * per layer, with a depth test across those views, into SetLayerDepth (view-ray distance per
 * layer, -1 none); the composite takes a layer's depth from the nearest view where it hit and
 * from SetLayerDepth elsewhere (the nearest view that saw a pixel wins), unshaded by the proxy-
 * space effects (their lookups belong to the nearest view). Runs only for sets with Layers
 * colouring and more than one chosen view: a single view never runs it.
 */
#ifndef ProxyImages_SetLayersPass_h
#define ProxyImages_SetLayersPass_h

#include "Pass.h"

namespace proxyimages
{
namespace render
{
class SetLayersPass : public Pass
{
public:
  SetLayersPass()
    : Pass(PassSetLayers, "set layers")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "SetLayerDepth" }; }
  void Publish(FrameContext& ctx) const override;

private:
  int Rect[4] = { 0, 0, 0, 0 };
  bool Any = false;
};
} // namespace render
} // namespace proxyimages

#endif
