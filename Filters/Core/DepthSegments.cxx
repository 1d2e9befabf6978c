#include "DepthSegments.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{

void SegmentAccumulator::Configure(const SegmentSettings& settings)
{
  this->Settings = settings;
  const double ds = settings.SampleDistance > 0.0 ? settings.SampleDistance : 1.0;
  this->Tolerance = 1e-6 * ds;
  this->BlockLength = SegmentSettings::SamplesPerBlock * ds;
  this->Reset();
}

void SegmentAccumulator::Reset()
{
  this->List.clear();
  this->ClosedTransmittance = 1.0;
  this->Done = false;
}

void SegmentAccumulator::Add(
  double alpha, const double rgb[3], double tNear, double tFar, int interval)
{
  if (this->Done || !(alpha > SegmentSettings::NegligibleAlpha))
  {
    return;
  }
  const std::int64_t key = this->Settings.Mode == DepthSegmentMode::EqualOpacity
    ? static_cast<std::int64_t>(std::floor(0.5 * (tNear + tFar) / this->BlockLength))
    : static_cast<std::int64_t>(interval);
  if (!this->List.empty())
  {
    DepthSegment& last = this->List.back();
    if (last.Key == key && tNear <= last.Far + this->Tolerance)
    {
      const double t = 1.0 - last.Color[3];
      last.Color[0] += t * rgb[0];
      last.Color[1] += t * rgb[1];
      last.Color[2] += t * rgb[2];
      last.Color[3] += t * alpha;
      last.Far = std::max(last.Far, tFar);
      return;
    }
    // A new run: the one before it is closed; matter behind a transmittance below Termination
    // is dropped (ReduceRuns applies the same rule to a distributed ray's joined list).
    this->ClosedTransmittance *= 1.0 - last.Color[3];
    if (this->ClosedTransmittance < this->Settings.Termination)
    {
      this->Done = true;
      return;
    }
  }
  DepthSegment s;
  s.Color[0] = rgb[0];
  s.Color[1] = rgb[1];
  s.Color[2] = rgb[2];
  s.Color[3] = alpha;
  s.Near = tNear;
  s.Far = tFar;
  s.Key = key;
  this->List.push_back(s);
}

void MergeBehind(DepthSegment& front, const DepthSegment& back)
{
  const double t = 1.0 - front.Color[3];
  for (int c = 0; c < 4; ++c)
  {
    front.Color[c] += t * back.Color[c];
  }
  front.Near = std::min(front.Near, back.Near);
  front.Far = std::max(front.Far, back.Far);
}

void AppendRuns(std::vector<DepthSegment>& runs, const DepthSegment* back, std::size_t n,
  const SegmentSettings& settings)
{
  if (n == 0)
  {
    return;
  }
  std::size_t first = 0;
  const double tolerance =
    1e-6 * (settings.SampleDistance > 0.0 ? settings.SampleDistance : 1.0);
  if (!runs.empty() && runs.back().Key == back[0].Key &&
    back[0].Near <= runs.back().Far + tolerance)
  {
    // A run that straddles the boundary between the pieces: one run, as in the serial ray.
    MergeBehind(runs.back(), back[0]);
    first = 1;
  }
  runs.insert(runs.end(), back + first, back + n);
}

namespace
{
/// Keeps the runs whose front transmittance is at least `termination` (a prefix).
void DropHidden(std::vector<DepthSegment>& runs, double termination)
{
  double T = 1.0;
  std::size_t keep = 0;
  for (; keep < runs.size(); ++keep)
  {
    if (T < termination)
    {
      break;
    }
    T *= 1.0 - runs[keep].Color[3];
  }
  runs.resize(keep);
}

/// Interval Runs: merges the cheapest adjacent pair until `S` remain (see the header). A heap of
/// pairs keyed (cost, index of the pair's front run), stale entries skipped: O(n log n), and the
/// same merges as scanning for the smallest cost, front pair first on ties (a merged pair keeps
/// its front run's index and transmittance in front).
void MergeCheapestPairs(std::vector<DepthSegment>& runs, std::size_t S)
{
  const std::size_t n = runs.size();
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  struct Pair
  {
    double Cost;
    std::size_t Front;
    unsigned Version;
  };
  // Scratch kept per thread: one reduction per pixel, no allocation once they are grown.
  thread_local std::vector<double> front;
  thread_local std::vector<std::size_t> prev, next;
  thread_local std::vector<unsigned> version;
  thread_local std::vector<char> alive;
  thread_local std::vector<Pair> heap;
  front.resize(n);
  prev.resize(n);
  next.resize(n);
  version.assign(n, 0);
  alive.assign(n, 1);
  heap.clear();
  double T = 1.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    front[k] = T;
    T *= 1.0 - runs[k].Color[3];
    prev[k] = k == 0 ? none : k - 1;
    next[k] = k + 1 < n ? k + 1 : none;
  }
  auto later = [](const Pair& a, const Pair& b) {
    return a.Cost > b.Cost || (a.Cost == b.Cost && a.Front > b.Front);
  };
  auto push = [&](std::size_t i) {
    const std::size_t j = next[i];
    const double a = 1.0 - (1.0 - runs[i].Color[3]) * (1.0 - runs[j].Color[3]);
    heap.push_back(Pair{ front[i] * a * (runs[j].Far - runs[i].Near), i, version[i] });
    std::push_heap(heap.begin(), heap.end(), later);
  };
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    push(i);
  }
  std::size_t count = n;
  while (count > S && !heap.empty())
  {
    std::pop_heap(heap.begin(), heap.end(), later);
    const Pair top = heap.back();
    heap.pop_back();
    const std::size_t i = top.Front;
    if (!alive[i] || top.Version != version[i] || next[i] == none)
    {
      continue; // stale: one of its runs was merged since
    }
    const std::size_t j = next[i];
    MergeBehind(runs[i], runs[j]);
    alive[j] = 0;
    next[i] = next[j];
    if (next[j] != none)
    {
      prev[next[j]] = i;
    }
    --count;
    ++version[i];
    if (next[i] != none)
    {
      push(i);
    }
    if (prev[i] != none)
    {
      ++version[prev[i]];
      push(prev[i]);
    }
  }
  std::size_t out = 0;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (alive[k])
    {
      runs[out++] = runs[k];
    }
  }
  runs.resize(out);
}

/// Equal Opacity: groups the runs into at most `S` segments of about equal opacity.
void GroupEqualOpacity(std::vector<DepthSegment>& runs, std::size_t S)
{
  double total = 1.0;
  for (const DepthSegment& r : runs)
  {
    total *= 1.0 - r.Color[3];
  }
  const double O = 1.0 - total;
  thread_local std::vector<DepthSegment> out;
  out.clear();
  long long group = -1;
  double T = 1.0;
  for (const DepthSegment& r : runs)
  {
    long long g = 0;
    if (O > 0.0)
    {
      const double share = static_cast<double>(S) * (1.0 - T) / O;
      g = std::min(static_cast<long long>(S) - 1, static_cast<long long>(std::floor(share)));
    }
    if (g != group)
    {
      out.push_back(r);
      group = g;
    }
    else
    {
      MergeBehind(out.back(), r);
    }
    T *= 1.0 - r.Color[3];
  }
  runs.assign(out.begin(), out.end());
}
}

void ReduceRuns(std::vector<DepthSegment>& runs, const SegmentSettings& settings)
{
  DropHidden(runs, settings.Termination);
  const std::size_t S = static_cast<std::size_t>(std::max(1, settings.MaximumSegments));
  if (runs.size() <= S)
  {
    return;
  }
  if (settings.Mode == DepthSegmentMode::EqualOpacity)
  {
    GroupEqualOpacity(runs, S);
  }
  else
  {
    MergeCheapestPairs(runs, S);
  }
}

void CompositeSegments(const DepthSegment* segments, std::size_t n, double rgba[4])
{
  std::fill(rgba, rgba + 4, 0.0);
  for (std::size_t k = 0; k < n; ++k)
  {
    const double t = 1.0 - rgba[3];
    for (int c = 0; c < 4; ++c)
    {
      rgba[c] += t * segments[k].Color[c];
    }
  }
}

void WriteSegmentSlots(const std::vector<DepthSegment>& segments, int S, float* color,
  float* depth, float* count)
{
  const int n = std::min(S, static_cast<int>(segments.size()));
  for (int k = 0; k < S; ++k)
  {
    const bool used = k < n;
    for (int c = 0; color && c < 4; ++c)
    {
      color[4 * k + c] =
        used ? static_cast<float>(std::min(1.0, std::max(0.0, segments[k].Color[c]))) : 0.0f;
    }
    if (depth)
    {
      depth[2 * k] = used ? static_cast<float>(segments[k].Near) : -1.0f;
      depth[2 * k + 1] = used ? static_cast<float>(segments[k].Far) : -1.0f;
    }
  }
  if (count)
  {
    *count = static_cast<float>(n);
  }
}

} // namespace proxyimages
