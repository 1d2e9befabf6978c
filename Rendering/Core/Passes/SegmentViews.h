/**
 * What the segment synthesis and the confidence pass share: the stored views' segments on the
 * GPU (uploaded once per view version, a small cache across the nearest-view changes of a
 * camera set), their camera uniforms, the march settings, and the key of the views and the view
 * camera. See ProxySegmentSynthesis_fs.glsl.
 */
#ifndef ProxyImages_SegmentViews_h
#define ProxyImages_SegmentViews_h

#include <vector>

namespace proxyimages
{
namespace gl
{
class Program;
}
namespace render
{
struct FrameContext;

/// At most this many views are merged at once (one sampler each).
constexpr int MaxSegmentViews = 4;

/// The key of the inputs: the chosen views (their versions, in order), the view camera, the
/// viewport, the clipping range and the steps.
std::vector<double> SegmentViewsKey(const FrameContext& ctx);
/// Uploads the chosen views' segments when stale, binds them from texture unit 0, and sets the
/// per-view and march uniforms of `prog` (in use afterwards).
void BindSegmentViews(FrameContext& ctx, gl::Program& prog);
/// The view box of the march (the bounds projected), into ctx.SegmentRect's format.
void SegmentViewBox(const FrameContext& ctx, int rect[4]);
} // namespace render
} // namespace proxyimages

#endif
