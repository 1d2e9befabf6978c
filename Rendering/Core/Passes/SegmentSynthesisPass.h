/**
 * Segment synthesis (issue 11 item 3): the Reference colouring of a turned view rebuilt from the
 * depth segments of the stored views, merged per sample before compositing: one proxy image
 * with segments, or the nearest views of a camera set (ViewSelection.h). The view ray is marched
 * through the volume bounds; each view's segments give a piecewise-constant medium along its
 * rays, and the views' optical depths are averaged with weights of what each view saw of the
 * point and how close its ray is (ProxySegmentSynthesis_fs.glsl). Writes MergedColor
 * (premultiplied RGBA) over the view; publishes the view box of the bounds (SegmentRect). With
 * SegmentReduction f > 1 the march runs at 1/f of the view's resolution each way (MergedReduced)
 * and is upsampled bilinearly into MergedColor (ProxySegmentUpsample_fs.glsl), in the same pass.
 * Runs only when the frame merges segments (FrameContext::MergeSegments): proxies without
 * segments never run it.
 */
#ifndef ProxyImages_SegmentSynthesisPass_h
#define ProxyImages_SegmentSynthesisPass_h

#include "Pass.h"

namespace proxyimages
{
namespace gl
{
class Program;
}
namespace render
{
class SegmentSynthesisPass : public Pass
{
public:
  SegmentSynthesisPass()
    : Pass(PassSegmentSynthesis, "segment synthesis")
  {
  }
  bool Wanted(const FrameContext& ctx) const override;
  std::vector<double> Key(const FrameContext& ctx) const override;
  bool Run(FrameContext& ctx) override;
  std::vector<std::string> Targets() const override { return { "MergedColor" }; }
  void Publish(FrameContext& ctx) const override;

private:
  /// The march over w x h pixels covering the view, into the bound target (cleared here):
  /// folded at row `fold` when fold > 0 (ProxySegmentSynthesis_fs.glsl).
  void March(FrameContext& ctx, gl::Program& prog, int w, int h, int fold) const;
  int Rect[4] = { 0, 0, 0, 0 };
};
} // namespace render
} // namespace proxyimages

#endif
