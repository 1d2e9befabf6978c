#include "PieceComposition.h"

#include "ProxyCompositing.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace proxyimages
{

bool CellBox::IsEmpty() const
{
  return this->Hi[0] <= this->Lo[0] || this->Hi[1] <= this->Lo[1] || this->Hi[2] <= this->Lo[2];
}

long long CellBox::Volume() const
{
  if (this->IsEmpty())
  {
    return 0;
  }
  return static_cast<long long>(this->Hi[0] - this->Lo[0]) * (this->Hi[1] - this->Lo[1]) *
    (this->Hi[2] - this->Lo[2]);
}

bool CellBox::Overlaps(const CellBox& o) const
{
  if (this->IsEmpty() || o.IsEmpty())
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (std::min(this->Hi[a], o.Hi[a]) <= std::max(this->Lo[a], o.Lo[a]))
    {
      return false;
    }
  }
  return true;
}

bool CellBox::Contains(const CellBox& o) const
{
  if (o.IsEmpty())
  {
    return true;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (o.Lo[a] < this->Lo[a] || o.Hi[a] > this->Hi[a])
    {
      return false;
    }
  }
  return true;
}

CellBox CellBox::FromPointExtent(const int e[6])
{
  CellBox b;
  for (int a = 0; a < 3; ++a)
  {
    b.Lo[a] = e[2 * a];
    b.Hi[a] = e[2 * a + 1];
  }
  return b;
}

namespace
{
bool IsPartition(const std::vector<CellBox>& boxes, const CellBox& whole)
{
  long long sum = 0;
  for (std::size_t r = 0; r < boxes.size(); ++r)
  {
    if (!whole.Contains(boxes[r]))
    {
      return false;
    }
    for (std::size_t q = 0; q < r; ++q)
    {
      if (boxes[r].Overlaps(boxes[q]))
      {
        return false;
      }
    }
    sum += boxes[r].Volume();
  }
  return sum == whole.Volume();
}
}

bool ResolveOwnership(const std::vector<CellBox>& nonGhost, const std::vector<CellBox>& full,
  const CellBox& whole, std::vector<CellBox>& owned, std::string* why)
{
  if (whole.IsEmpty() || nonGhost.size() != full.size())
  {
    if (why)
    {
      *why = "the whole volume has no cells";
    }
    return false;
  }
  if (IsPartition(nonGhost, whole))
  {
    owned = nonGhost;
    return true;
  }
  owned.assign(full.size(), CellBox());
  for (std::size_t r = 0; r < full.size(); ++r)
  {
    if (full[r].IsEmpty() || !whole.Contains(full[r]))
    {
      continue;
    }
    bool free = true;
    for (std::size_t q = 0; q < r && free; ++q)
    {
      free = !full[r].Overlaps(owned[q]);
    }
    if (free)
    {
      owned[r] = full[r];
    }
  }
  if (IsPartition(owned, whole))
  {
    return true;
  }
  if (why)
  {
    std::ostringstream s;
    s << "the pieces do not split the whole volume into disjoint parts (" << full.size()
      << " pieces; neither their non-ghost cells nor their whole extents partition the "
      << whole.Volume() << " cells)";
    *why = s.str();
  }
  owned.clear();
  return false;
}

double EffectiveSampleDistance(double requested, const double spacing[3])
{
  if (requested > 0.0)
  {
    return requested;
  }
  return 0.5 * std::min(std::fabs(spacing[0]), std::min(std::fabs(spacing[1]), std::fabs(spacing[2])));
}

int GhostLevelsForSampling(double sampleDistance, double minSpacing)
{
  if (!(sampleDistance > 0.0) || !(minSpacing > 0.0))
  {
    return 1;
  }
  const double r = sampleDistance / minSpacing;
  if (!(r < 1e6))
  {
    return 1000000;
  }
  return std::max(1, static_cast<int>(std::ceil(r - 1e-9)));
}

bool HasGhostLayers(const CellBox& owned, const CellBox& full, const CellBox& whole, int ghost)
{
  if (owned.IsEmpty())
  {
    return true;
  }
  for (int a = 0; a < 3; ++a)
  {
    const int lo = std::max(owned.Lo[a] - ghost, whole.Lo[a]);
    const int hi = std::min(owned.Hi[a] + ghost, whole.Hi[a]);
    if (full.Lo[a] > lo || full.Hi[a] < hi)
    {
      return false;
    }
  }
  return true;
}

bool OwnedInterval(const glm::dvec3& o, const glm::dvec3& d, const CellBox& box,
  const CellBox& whole, double& own0, double& own1)
{
  if (box.IsEmpty())
  {
    return false;
  }
  const double inf = std::numeric_limits<double>::infinity();
  double lo = -inf, hi = inf;
  for (int a = 0; a < 3; ++a)
  {
    const double bl = box.Lo[a] <= whole.Lo[a] ? -inf : static_cast<double>(box.Lo[a] - whole.Lo[a]);
    const double bh = box.Hi[a] >= whole.Hi[a] ? inf : static_cast<double>(box.Hi[a] - whole.Lo[a]);
    if (std::fabs(d[a]) < 1e-15)
    {
      // Parallel to the faces (same threshold as RayIntegrator::IntersectGrid): half open.
      if (!(o[a] >= bl && o[a] < bh))
      {
        return false;
      }
      continue;
    }
    double ta = (bl - o[a]) / d[a];
    double tb = (bh - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    lo = std::max(lo, ta);
    hi = std::min(hi, tb);
  }
  if (!(hi > lo))
  {
    return false;
  }
  own0 = lo;
  own1 = hi;
  return true;
}

namespace
{
constexpr std::int32_t Magic = 0x50495032; // "PIP2"
static_assert(sizeof(BoundaryRecord) == 32, "BoundaryRecord is 32 bytes on the wire");

template <typename T>
void Append(std::vector<char>& bytes, const T* v, std::size_t n)
{
  const std::size_t at = bytes.size();
  bytes.resize(at + n * sizeof(T));
  if (n)
  {
    std::memcpy(bytes.data() + at, v, n * sizeof(T));
  }
}
}

void PartialProxyImage::Serialize(const ProxyLayout& layout, std::vector<char>& bytes) const
{
  bytes.clear();
  const std::int32_t header[4] = { Magic, static_cast<std::int32_t>(this->Pixels.size()),
    layout.Components(), static_cast<std::int32_t>(this->Boundaries.size()) };
  bytes.reserve(sizeof(header) + this->Pixels.size() * (4 + 8) + this->Values.size() * 4 +
    this->Boundaries.size() * sizeof(BoundaryRecord));
  Append(bytes, header, 4);
  Append(bytes, this->Pixels.data(), this->Pixels.size());
  Append(bytes, this->Entry.data(), this->Entry.size());
  Append(bytes, this->Values.data(), this->Values.size());
  Append(bytes, this->Boundaries.data(), this->Boundaries.size());
  if (layout.Segments.Enabled())
  {
    Append(bytes, this->SegmentCounts.data(), this->SegmentCounts.size());
    Append(bytes, this->SegmentRuns.data(), this->SegmentRuns.size());
  }
}

bool PartialProxyImage::Deserialize(const ProxyLayout& layout, const char* bytes, std::size_t n,
  std::size_t numberOfPixels, std::string* why)
{
  auto fail = [&](const char* reason) {
    if (why)
    {
      *why = reason;
    }
    this->Pixels.clear();
    this->Entry.clear();
    this->Values.clear();
    this->Boundaries.clear();
    this->SegmentCounts.clear();
    this->SegmentRuns.clear();
    return false;
  };
  std::int32_t header[4];
  if (!bytes || n < sizeof(header))
  {
    return fail("partial proxy image too short");
  }
  std::memcpy(header, bytes, sizeof(header));
  if (header[0] != Magic)
  {
    return fail("partial proxy image has a bad header");
  }
  if (header[2] != layout.Components())
  {
    return fail("partial proxy image has another number of components");
  }
  const std::size_t count = header[1] < 0 ? 0 : static_cast<std::size_t>(header[1]);
  const std::size_t comps = static_cast<std::size_t>(header[2]);
  const std::size_t records = header[3] < 0 ? 0 : static_cast<std::size_t>(header[3]);
  const bool segments = layout.Segments.Enabled();
  const std::size_t fixedSize = sizeof(header) +
    count * (sizeof(std::int32_t) + sizeof(double) + comps * sizeof(float)) +
    records * sizeof(BoundaryRecord) + (segments ? count * sizeof(std::int32_t) : 0);
  if (header[1] < 0 || count > numberOfPixels || header[3] < 0 || records > count ||
    (segments ? n < fixedSize : n != fixedSize))
  {
    return fail("partial proxy image has a wrong size");
  }
  const char* p = bytes + sizeof(header);
  this->Pixels.resize(count);
  this->Entry.resize(count);
  this->Values.resize(count * comps);
  if (count)
  {
    std::memcpy(this->Pixels.data(), p, count * sizeof(std::int32_t));
    p += count * sizeof(std::int32_t);
    std::memcpy(this->Entry.data(), p, count * sizeof(double));
    p += count * sizeof(double);
    std::memcpy(this->Values.data(), p, count * comps * sizeof(float));
    p += count * comps * sizeof(float);
  }
  this->Boundaries.resize(records);
  if (records)
  {
    std::memcpy(this->Boundaries.data(), p, records * sizeof(BoundaryRecord));
    p += records * sizeof(BoundaryRecord);
  }
  this->SegmentCounts.clear();
  this->SegmentRuns.clear();
  if (segments)
  {
    this->SegmentCounts.resize(count);
    if (count)
    {
      std::memcpy(this->SegmentCounts.data(), p, count * sizeof(std::int32_t));
      p += count * sizeof(std::int32_t);
    }
    std::size_t runs = 0;
    for (std::int32_t c : this->SegmentCounts)
    {
      if (c < 0)
      {
        return fail("partial proxy image has a negative run count");
      }
      runs += static_cast<std::size_t>(c);
    }
    if (n - fixedSize != runs * sizeof(DepthSegment))
    {
      return fail("partial proxy image has a wrong size");
    }
    this->SegmentRuns.resize(runs);
    if (runs)
    {
      std::memcpy(this->SegmentRuns.data(), p, runs * sizeof(DepthSegment));
    }
  }
  for (std::size_t b = 0; b < records; ++b)
  {
    const BoundaryRecord& r = this->Boundaries[b];
    if (r.Index < 0 || static_cast<std::size_t>(r.Index) >= count ||
      (b > 0 && r.Index <= this->Boundaries[b - 1].Index) ||
      (r.Flags & ~(BoundaryRecord::First | BoundaryRecord::Last)) != 0)
    {
      return fail("partial proxy image has a malformed boundary record");
    }
  }
  for (std::int32_t id : this->Pixels)
  {
    if (id < 0 || static_cast<std::size_t>(id) >= numberOfPixels)
    {
      return fail("partial proxy image has a pixel id out of range");
    }
  }
  return true;
}

namespace
{
void Unpack(const ProxyLayout& layout, const float* v, PixelProxy& px)
{
  px.Reset(layout.Intervals, layout.IsoValues);
  for (int l = 0; l < layout.IsoValues; ++l)
  {
    px.Depth[l] = *v++;
  }
  if (layout.Distortion)
  {
    for (int l = 0; l < layout.IsoValues; ++l)
    {
      px.Distortion[l] = *v++;
    }
  }
  for (int k = 0; k < layout.Intervals; ++k)
  {
    px.Attenuation[k] = *v++;
  }
  if (layout.Opacity)
  {
    px.Opacity = *v++;
  }
  else
  {
    // Without an opacity array the over operator still needs the front's transmittance: the
    // attenuation sums to the opacity.
    double a = 0.0;
    for (double x : px.Attenuation)
    {
      a += x;
    }
    px.Opacity = a;
  }
  if (layout.Reference)
  {
    for (int c = 0; c < 4; ++c)
    {
      px.Reference[c] = *v++;
    }
  }
}
}

void ComposePartialImages(const std::vector<PartialProxyImage>& pieces, const ProxyLayout& layout,
  std::size_t numberOfPixels, const ProxyImageBuffers& out, std::size_t* multiPiece,
  std::size_t* reordered, const std::vector<double>* isoValues,
  std::vector<BoundaryCrossing>* crossings)
{
  if (crossings)
  {
    crossings->clear();
  }
  const bool boundaries = crossings && isoValues &&
    static_cast<int>(isoValues->size()) == layout.IsoValues && layout.IsoValues > 0;
  std::size_t nMulti = 0, nReordered = 0;
  // Counting sort of the contributions by pixel.
  std::vector<std::size_t> start(numberOfPixels + 1, 0);
  for (const auto& piece : pieces)
  {
    for (std::int32_t id : piece.Pixels)
    {
      ++start[static_cast<std::size_t>(id) + 1];
    }
  }
  for (std::size_t p = 0; p < numberOfPixels; ++p)
  {
    start[p + 1] += start[p];
  }
  struct Contribution
  {
    double Entry;
    std::size_t Piece;
    std::size_t Index;
    const BoundaryRecord* Record;
  };
  std::vector<Contribution> list(start[numberOfPixels]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t r = 0; r < pieces.size(); ++r)
    {
      const auto& piece = pieces[r];
      std::size_t b = 0;
      for (std::size_t i = 0; i < piece.Pixels.size(); ++i)
      {
        const BoundaryRecord* record = nullptr;
        if (boundaries && b < piece.Boundaries.size() &&
          piece.Boundaries[b].Index == static_cast<std::int32_t>(i))
        {
          record = &piece.Boundaries[b++];
        }
        list[fill[piece.Pixels[i]]++] = Contribution{ piece.Entry[i], r, i, record };
      }
    }
  }
  const int comps = layout.Components();
  const int nIso = layout.IsoValues;
  const int L = layout.Intervals;
  // Depth segments: where each listed pixel's runs start in its piece's SegmentRuns.
  const bool segments = layout.Segments.Enabled();
  std::vector<std::vector<std::size_t>> runStart(segments ? pieces.size() : 0);
  for (std::size_t r = 0; r < runStart.size(); ++r)
  {
    const auto& counts = pieces[r].SegmentCounts;
    runStart[r].assign(counts.size() + 1, 0);
    for (std::size_t i = 0; i < counts.size(); ++i)
    {
      runStart[r][i + 1] = runStart[r][i] + static_cast<std::size_t>(counts[i]);
    }
  }
  std::vector<DepthSegment> runs;
  PixelProxy acc, px;
  for (std::size_t p = 0; p < numberOfPixels; ++p)
  {
    auto b = list.begin() + static_cast<std::ptrdiff_t>(start[p]);
    auto e = list.begin() + static_cast<std::ptrdiff_t>(start[p + 1]);
    std::sort(b, e, [](const Contribution& x, const Contribution& y) {
      return x.Entry < y.Entry || (x.Entry == y.Entry && x.Piece < y.Piece);
    });
    if (e - b > 1)
    {
      ++nMulti;
      for (auto it = b + 1; it != e; ++it)
      {
        if (it->Piece < (it - 1)->Piece)
        {
          ++nReordered;
          break;
        }
      }
    }
    acc.Reset(L, nIso);
    runs.clear();
    bool pending = false; // a piece in front left the test from its last finite sample
    double lastT = 0.0;
    float lastV = 0.0f;
    for (auto it = b; it != e; ++it)
    {
      const BoundaryRecord* rec = it->Record;
      if (rec && (rec->Flags & BoundaryRecord::First) && pending)
      {
        // The serial ray's test between the last finite sample before the non-finite run and
        // the first after it (RayIntegrator::Integrate, findCrossings).
        for (int l = 0; l < nIso; ++l)
        {
          if (acc.Depth[l] >= 0.0)
          {
            continue;
          }
          const double iso = (*isoValues)[l];
          const double fa = static_cast<double>(lastV) - iso;
          const double fb = static_cast<double>(rec->FirstV) - iso;
          if ((fa < 0.0) != (fb < 0.0))
          {
            crossings->push_back(
              BoundaryCrossing{ static_cast<std::int32_t>(p), l, lastT, fa, rec->FirstT, fb });
            acc.Depth[l] = lastT; // holds the layer (every later crossing lies behind it)
            acc.Distortion[l] = -1.0;
          }
        }
        pending = false;
      }
      Unpack(layout, pieces[it->Piece].Values.data() + it->Index * comps, px);
      CompositeBehind(acc, px);
      if (segments && it->Index < pieces[it->Piece].SegmentCounts.size())
      {
        const std::size_t r0 = runStart[it->Piece][it->Index];
        const std::size_t r1 = runStart[it->Piece][it->Index + 1];
        AppendRuns(runs, pieces[it->Piece].SegmentRuns.data() + r0, r1 - r0, layout.Segments);
      }
      if (rec && (rec->Flags & BoundaryRecord::Last))
      {
        pending = true;
        lastT = rec->LastT;
        lastV = rec->LastV;
      }
    }
    for (int l = 0; l < nIso; ++l)
    {
      if (out.Depth)
      {
        out.Depth[p * nIso + l] = static_cast<float>(acc.Depth[l]);
      }
      if (out.Distortion)
      {
        out.Distortion[p * nIso + l] =
          acc.Depth[l] >= 0.0 && layout.Distortion ? static_cast<float>(acc.Distortion[l]) : -1.0f;
      }
    }
    if (out.Attenuation)
    {
      for (int k = 0; k < L; ++k)
      {
        out.Attenuation[p * L + k] = static_cast<float>(acc.Attenuation[k]);
      }
    }
    if (out.Opacity)
    {
      out.Opacity[p] = static_cast<float>(acc.Opacity);
    }
    if (out.Reference)
    {
      for (int c = 0; c < 4; ++c)
      {
        out.Reference[p * 4 + c] = static_cast<float>(std::min(1.0, std::max(0.0, acc.Reference[c])));
      }
    }
    if (segments)
    {
      ReduceRuns(runs, layout.Segments);
      const std::size_t S = static_cast<std::size_t>(layout.Segments.MaximumSegments);
      WriteSegmentSlots(runs, layout.Segments.MaximumSegments,
        out.SegmentColor ? out.SegmentColor + p * 4 * S : nullptr,
        out.SegmentDepth ? out.SegmentDepth + p * 2 * S : nullptr,
        out.SegmentCount ? out.SegmentCount + p : nullptr);
    }
  }
  if (multiPiece)
  {
    *multiPiece = nMulti;
  }
  if (reordered)
  {
    *reordered = nReordered;
  }
}

} // namespace proxyimages
