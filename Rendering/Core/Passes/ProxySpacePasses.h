/**
 * The passes that work on the stored depth layers in proxy space, once per proxy set and
 * setting whatever the view (later passes look their results up through SynthIndex): normals
 * from depth (one target per layer), ambient occlusion (anisotropic eq. 5 or Unsharp Mask) and
 * the depth-aware enhancement (eq. 11). Each is a full-screen quad over a proxy-sized target.
 */
#ifndef ProxyImages_ProxySpacePasses_h
#define ProxyImages_ProxySpacePasses_h

#include "Pass.h"

namespace proxyimages
{
namespace gl
{
class Program;
}
namespace render
{

/// The proxy-space inputs every such pass reads: the stored depth (unit 0), the layer count
/// and the proxy camera; with `normals`, the normals of each layer (units 1..4; a layer past
/// the last takes the last layer's).
void BindProxySpace(FrameContext& ctx, gl::Program& prog, bool normals);

class NormalsPass : public Pass
{
public:
  NormalsPass()
    : Pass(PassNormals, "normals")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "Normals[layer]" }; }
};

class AmbientOcclusionPass : public Pass
{
public:
  AmbientOcclusionPass()
    : Pass(PassAmbientOcclusion, "ambient occlusion")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "AO" }; }
};

class EnhancementPass : public Pass
{
public:
  EnhancementPass()
    : Pass(PassEnhancement, "enhancement")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "Enhance" }; }
};
} // namespace render
} // namespace proxyimages

#endif
