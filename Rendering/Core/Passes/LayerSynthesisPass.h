/**
 * View synthesis from the depth layers (paper 4.3): each layer's mesh (LayerMeshes) projected
 * into the view, with its own depth test, into one channel of SynthDepth (view-ray distance, -1
 * none); the front-most surface also writes the proxy pixel it came from (SynthSource, Reference
 * colouring only) and, with a proxy-space effect on, every layer its proxy pixel index
 * (SynthIndex). Publishes the view box of the meshes (FrameContext::SynthRect).
 */
#ifndef ProxyImages_LayerSynthesisPass_h
#define ProxyImages_LayerSynthesisPass_h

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
class LayerSynthesisPass : public Pass
{
public:
  LayerSynthesisPass()
    : Pass(PassSynthesis, "layer synthesis")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override
  {
    return { "SynthDepth", "SynthSource", "SynthIndex" };
  }
  void Publish(FrameContext& ctx) const override;

private:
  void DrawLayers(FrameContext& ctx, gl::Program& prog) const;
  int Rect[4] = { 0, 0, 0, 0 };
};
} // namespace render
} // namespace proxyimages

#endif
