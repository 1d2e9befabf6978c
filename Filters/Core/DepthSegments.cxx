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
  if (this->Done || !(alpha > 0.0))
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

/// Interval Runs: merges the cheapest adjacent pair until `S` remain (see the header).
void MergeCheapestPairs(std::vector<DepthSegment>& runs, std::size_t S)
{
  std::vector<double> front(runs.size());
  double T = 1.0;
  for (std::size_t k = 0; k < runs.size(); ++k)
  {
    front[k] = T;
    T *= 1.0 - runs[k].Color[3];
  }
  auto cost = [&](std::size_t i) {
    const double a = 1.0 - (1.0 - runs[i].Color[3]) * (1.0 - runs[i + 1].Color[3]);
    return front[i] * a * (runs[i + 1].Far - runs[i].Near);
  };
  std::vector<double> costs(runs.size() - 1);
  for (std::size_t i = 0; i + 1 < runs.size(); ++i)
  {
    costs[i] = cost(i);
  }
  while (runs.size() > S)
  {
    const std::size_t i = static_cast<std::size_t>(
      std::min_element(costs.begin(), costs.end()) - costs.begin()); // the front one on ties
    MergeBehind(runs[i], runs[i + 1]);
    runs.erase(runs.begin() + static_cast<std::ptrdiff_t>(i + 1));
    front.erase(front.begin() + static_cast<std::ptrdiff_t>(i + 1));
    costs.erase(costs.begin() + static_cast<std::ptrdiff_t>(i));
    if (i > 0)
    {
      costs[i - 1] = cost(i - 1);
    }
    if (i + 1 < runs.size())
    {
      costs[i] = cost(i);
    }
  }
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
  std::vector<DepthSegment> out;
  out.reserve(S);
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
  runs.swap(out);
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
