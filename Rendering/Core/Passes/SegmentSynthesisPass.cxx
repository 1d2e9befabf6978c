#include "SegmentSynthesisPass.h"

#include "FrameContext.h"
#include "SegmentViews.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{
namespace render
{
bool SegmentSynthesisPass::Wanted(const FrameContext& ctx) const
{
  return ctx.MergeSegments;
}

std::vector<double> SegmentSynthesisPass::Key(const FrameContext& ctx) const
{
  return SegmentViewsKey(ctx);
}

bool SegmentSynthesisPass::Run(FrameContext& ctx)
{
  const ShaderConstants constants = { { "PROXY_CAMERAS", 1 }, { "uPModel", 0 },
    { "uVModel", static_cast<int>(ctx.View.Camera.Model) }, { "PROXY_CONFIDENCE", 0 },
    { "PROXY_VIEWS", std::max(1, std::min<int>(MaxSegmentViews, static_cast<int>(ctx.SegmentViews.size()))) } };
  gl::Program* prog =
    ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxySegmentSynthesis_fs.glsl", constants);
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  SegmentViewBox(ctx, this->Rect);
  const int f = std::max(1, ctx.Settings.SegmentReduction);
  if (f == 1)
  {
    ctx.BindTargets({ &r.Ensure(r.MergedColor, ctx.VW, ctx.VH) }, false, false);
    this->March(ctx, *prog, ctx.VW, ctx.VH, 0);
    r.FBO.Detach();
    return true;
  }
  // Reduced: the march at (w, h), then upsampled bilinearly into the view's MergedColor
  // (ProxySegmentUpsample_fs.glsl). An image at most one 64-pixel tile wide (llvmpipe's unit of
  // work per thread) is folded into (2 w) x ceil(h / 2), so two threads march it.
  const int w = (ctx.VW + f - 1) / f, h = (ctx.VH + f - 1) / f;
  const int fold = w <= 64 && h >= 2 ? (h + 1) / 2 : 0;
  const int tw = fold ? 2 * w : w, th = fold ? fold : h;
  if (r.MergedReduced && (r.MergedReduced.Width() != tw || r.MergedReduced.Height() != th))
  {
    r.MergedReduced.Reset();
  }
  if (!r.MergedReduced)
  {
    r.MergedReduced.Allocate2D(tw, th, nullptr, false);
  }
  gl::Program* up = ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxySegmentUpsample_fs.glsl", {});
  if (!up)
  {
    return false;
  }
  ctx.BindTargets({ &r.MergedReduced }, false, false);
  this->March(ctx, *prog, w, h, fold);
  ctx.BindTargets({ &r.Ensure(r.MergedColor, ctx.VW, ctx.VH) }, false, false);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  up->Use();
  r.MergedReduced.Bind(0);
  up->Set("uReduced", 0);
  const float size[2] = { float(w), float(h) };
  up->Set2("uReducedSize", size);
  up->Set("uFoldRows", fold);
  // Only the bounds' view box (the clear left the rest empty, as the full march does).
  const int* b = this->Rect;
  glEnable(GL_SCISSOR_TEST);
  glScissor(b[0], b[1], std::max(0, b[2] - b[0]), std::max(0, b[3] - b[1]));
  ctx.DrawQuad();
  glDisable(GL_SCISSOR_TEST);
  r.FBO.Detach();
  return true;
}

void SegmentSynthesisPass::March(FrameContext& ctx, gl::Program& prog, int w, int h, int fold) const
{
  const int tw = fold ? 2 * w : w, th = fold ? fold : h;
  glViewport(0, 0, tw, th);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  BindSegmentViews(ctx, prog);
  const float march[2] = { float(w), float(h) };
  prog.Set2("uMarchSize", march);
  prog.Set("uFoldRows", fold);
  if (fold)
  {
    ctx.DrawQuad(); // both halves (rays outside the bounds end at once)
    return;
  }
  // Only the bounds' view box is marched (nothing outside it has matter), in this target's
  // pixels (the box scaled to w x h, rounded outwards).
  const int* b = this->Rect;
  const double sx = double(w) / std::max(1, ctx.VW), sy = double(h) / std::max(1, ctx.VH);
  const int x0 = static_cast<int>(std::floor(b[0] * sx)), y0 = static_cast<int>(std::floor(b[1] * sy));
  const int x1 = static_cast<int>(std::ceil(b[2] * sx)), y1 = static_cast<int>(std::ceil(b[3] * sy));
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
  ctx.DrawQuad();
  glDisable(GL_SCISSOR_TEST);
}

void SegmentSynthesisPass::Publish(FrameContext& ctx) const
{
  std::copy(this->Rect, this->Rect + 4, ctx.SegmentRect);
}
} // namespace render
} // namespace proxyimages
