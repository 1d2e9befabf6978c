/**
 * Volume synthesis of the Reference colouring (paper 4.3.1): the first point, on each view ray
 * inside the volume bounds, of the front-most stored surface thickened along the proxy rays
 * (what a ray march against the proxies' front surface finds). That region is a closed shell,
 * found by rasterization: its front face is the front layer mesh the layer synthesis drew
 * (SynthSource), its edge the columns of the pixels whose square that mesh leaves uncovered
 * (intersected exactly in the fragment stage), its back face the mesh pushed back, drawn only
 * when a ray can meet it first (ProxyGeometry). Writes VolumeColor (alpha -1: none) within the
 * shell's view box, which it publishes (FrameContext::VolumeRect).
 */
#ifndef ProxyImages_VolumeSynthesisPass_h
#define ProxyImages_VolumeSynthesisPass_h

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
struct ShellBuffers;

class VolumeSynthesisPass : public Pass
{
public:
  VolumeSynthesisPass()
    : Pass(PassVolumeSynthesis, "volume synthesis")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "VolumeColor" }; }
  void Publish(FrameContext& ctx) const override;

private:
  /// The columns (and, when `wantBack`, the back face) of the shell, rebuilt when stale.
  void EnsureShell(FrameContext& ctx, int front, double thickness, bool wantBack) const;
  void SetUniforms(FrameContext& ctx, gl::Program& prog, double thickness) const;
  int Rect[4] = { 0, 0, 0, 0 };
};
} // namespace render
} // namespace proxyimages

#endif
