//PROXY::System::Dec
//=========================================================================
// Segment synthesis: the view's volume rendering rebuilt from the depth segments of up to four
// stored views (one proxy image, or the nearest views of a camera set), merged per sample.
//
// Each view's segments define, along its own rays, a piecewise-constant medium: segment k of a
// pixel spans [near, far] with optical depth tau = -ln(1 - a_k) spread evenly over
// it, and emission rgb_k / a_k (the segment's premultiplied colour composited alone). The view
// ray is marched through the volume bounds in uSteps steps over the bounds' diagonal; at each
// sample x every view that has x in its frame gives its extinction and emission at x (bilinear
// over the four source pixels about x's projection, each at x's distance along its ray), with
// the weight
//   w_v = (T_v(x) + 1e-4) (1 - 0.95 D_v(x)) / (angle_v^2 + a0^2)
// where T_v(x) is the view's transmittance from its eye to x (what it saw of x), D_v(x) how much
// those four pixels disagree about matter at x (a silhouette of that view), and angle_v the
// angle between the view ray and the source ray through x. The views' extinctions are averaged
// with these weights (their optical depths averaged, so matter seen by two views is not counted
// twice; for two equal weights this is the 1 - (1 - a)^(1/2) split of each view's runs), the
// emission is extinction-weighted, and the samples are composited front to back. Samples in the
// cells of a conservative occupancy grid of the views' segments (SegmentOccupancy.h) that hold
// no segment are skipped.
//
// PROXY_CONFIDENCE 0 writes the premultiplied RGBA (gl_FragData[0]);
// PROXY_CONFIDENCE 1 writes the confidence map instead (gl_FragData[0]):
//   x: the views that saw the ray's matter squarely (with a transmittance over 0.1 from their eye,
//      each counted 1 - D_v: a view at its own silhouette there counts less; the opacity-
//      weighted mean count; for a ray that meets no matter, the mean over its samples),
//   y: the angle (degrees) to the nearest stored ray through that matter (weighted as x),
//   z: the spread (standard deviation) of the matter's depth along the view ray,
//   w: the part of what the view ray sees (weighted by its own transmittance) that no stored view
//      saw: 1 - the best view's transmittance to the point, 1 outside every frame (-1: the ray
//      misses the bounds).
//=========================================================================
//PROXY::Output::Dec
//PROXY::Common::Dec

in vec2 texCoord;

// The most views merged (1..4): the synthesis compiles one variant per number of chosen views
// (on a CPU rasterizer a view that is not used still costs its code); the confidence pass
// leaves it at 4. uNumViews says how many are used.
#ifndef PROXY_VIEWS
#define PROXY_VIEWS 4
#endif
#ifndef PROXY_CONFIDENCE
#define PROXY_CONFIDENCE 0
#endif

uniform vec2 uViewSize;
uniform vec3 uBoundsMin;
uniform vec3 uBoundsMax;
uniform float uNear;
uniform float uFar;
uniform int uSteps;
uniform float uFloorAngle; // a0, radians
uniform int uNumViews;     // 1..4

// The stored views: camera, size, slot layers (before the far-end layers).
uniform int uSModel[4];
uniform vec3 uSPos[4];
uniform vec3 uSRight[4];
uniform vec3 uSUp[4];
uniform vec3 uSFwd[4];
uniform float uSScale[4];
uniform vec2 uSPole[4];
uniform vec2 uSSize[4];
uniform int uSSlots[4];

// Per view (SegmentSlots.h), one texel run per pixel (texelFetch(uSeg, ivec3(texel, x, y))):
// texel 0 (count, first near, last far, transmittance behind every slot); texels 1 .. G the
// slots' far ends, four a texel (G = ceil(uSSlots / 4)); texel 1 + G + k slot k's (near, far of
// slot k - 1, transmittance in front of it, extinction); texel 1 + G + uSSlots + k its emission.
uniform sampler3D uSeg0;
uniform sampler3D uSeg1;
uniform sampler3D uSeg2;
uniform sampler3D uSeg3;
// Empty-space skipping: 1 in the cells of the bounds where some chosen view's segment may lie.
uniform sampler3D uOccupancy;

struct ViewSample
{
  float Sigma;  // extinction per unit length
  vec3 Emit;    // emission colour
  float Weight; // w_v (0: the view did not have x in its frame)
  float Angle;  // radians
  float Vis;    // T_v(x): the view's transmittance from its eye to x
  float Square; // 1 - D_v(x): 1 where the view's four pixels agree about matter at x
};

// What a view's four corner pixels looked up last, kept across the march's steps: the medium of
// pixel Ip is one closed form over a depth range, so a step whose depth stays in that range (and
// whose corner is the same pixel) fetches nothing. The march is monotone in each source view's
// depth for views within 90 degrees, so a corner is looked up again only where its pixel's ray
// enters another segment or gap, or the corner moves to another pixel.
struct ViewCache
{
  ivec2 Ip[4];
  vec4 Range[4]; // (from, to, near, sigma): at d in [from, to], T = T0 exp(-sigma (d - near))
  vec4 Emit[4];  // (emission rgb, T0)
};

ViewCache emptyCache()
{
  ViewCache c;
  for (int k = 0; k < 4; ++k)
  {
    c.Ip[k] = ivec2(-1);
    c.Range[k] = vec4(1.0, 0.0, 0.0, 0.0);
    c.Emit[k] = vec4(0.0);
  }
  return c;
}

// The medium of source pixel ip of view v about ray distance d, as the range of d it holds over
// (see ViewCache). A binary search over the far ends of the pixel's slots, four a texel.
void lookupPixel(sampler3D segs, int v, ivec2 ip, float d,
  out vec4 range, out vec4 emit)
{
  const float big = 3.0e38;
  vec4 pix = texelFetch(segs, ivec3(0, ip), 0);
  int count = int(pix.x + 0.5);
  if (count == 0 || d < pix.y)
  {
    // In front of the first segment (or none): seen, empty.
    range = vec4(-big, count == 0 ? big : pix.y, 0.0, 0.0);
    emit = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  if (d > pix.z)
  {
    range = vec4(pix.z, big, 0.0, 0.0); // behind the last: seen through all of them
    emit = vec4(0.0, 0.0, 0.0, pix.w);
    return;
  }
  int s = uSSlots[v];
  int groups = (s + 3) / 4;
  int lo = 0, hi = (count + 3) / 4 - 1;
  for (int i = 0; i < 5 && lo < hi; ++i)
  {
    int mid = (lo + hi) / 2;
    if (texelFetch(segs, ivec3(1 + mid, ip), 0).w >= d)
    {
      hi = mid;
    }
    else
    {
      lo = mid + 1;
    }
  }
  vec4 fars = texelFetch(segs, ivec3(1 + lo, ip), 0);
  int j = (fars.x < d ? 1 : 0) + (fars.y < d ? 1 : 0) + (fars.z < d ? 1 : 0);
  int k = 4 * lo + j;
  vec4 slot = texelFetch(segs, ivec3(1 + groups + k, ip), 0);
  if (d >= slot.x)
  {
    range = vec4(slot.x, fars[j], slot.x, slot.w); // in slot k
    emit = vec4(texelFetch(segs, ivec3(1 + groups + s + k, ip), 0).rgb, slot.z);
  }
  else
  {
    range = vec4(slot.y, slot.x, 0.0, 0.0); // in the gap before slot k
    emit = vec4(0.0, 0.0, 0.0, slot.z);
  }
}

// View v's medium at x, for the view ray direction `dir`: bilinear over the four source pixels
// about x's projection (each looked up at x's distance along its ray, through the cache).
// Where those pixels disagree (some in matter, some empty: x is within a pixel of a silhouette
// of this view, whose rays may graze the surface there for a long way), the view's weight falls
// to a twentieth, so a view that sees the point squarely decides.
ViewSample sampleView(sampler3D segs, int v, vec3 x, vec3 dir,
  inout ViewCache cache)
{
  ViewSample s = ViewSample(0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
  vec3 rel = x - uSPos[v];
  float z = dot(rel, uSFwd[v]);
  vec2 lateral = vec2(dot(rel, uSRight[v]), dot(rel, uSUp[v]));
  vec2 px;
  float d;
  vec3 sdir;
  if (uSModel[v] == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    px = lateral * uSScale[v] + uSPole[v];
    d = z;
    sdir = uSFwd[v];
  }
  else
  {
    if (z <= 0.0)
    {
      return s;
    }
    px = lateral / z * uSScale[v] + uSPole[v];
    d = length(rel);
    sdir = rel / max(d, 1e-30);
  }
  if (px.x < 0.0 || px.y < 0.0 || px.x >= uSSize[v].x || px.y >= uSSize[v].y)
  {
    return s;
  }
  // The four pixel centres about px (clamped to the image) and the bilinear weights.
  vec2 g = px - 0.5;
  vec2 f = fract(g);
  ivec2 base = ivec2(floor(g));
  ivec2 hiPix = ivec2(uSSize[v]) - 1;
  float w[4] = float[4]((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
  float lo = 1e30, hi = 0.0, vis = 0.0;
  vec3 we = vec3(0.0);
  // The corners whose cached medium does not hold at d are looked up again, one at a time: a
  // loop that ends when no pixel has any left costs one lookup where the others need none (a
  // CPU rasterizer runs both sides of a branch, but leaves a loop when every pixel is done).
  ivec2 ips[4];
  int stale = 0;
  for (int k = 0; k < 4; ++k)
  {
    ips[k] = clamp(base + ivec2(k & 1, k >> 1), ivec2(0), hiPix);
    bool holds = ips[k] == cache.Ip[k] && d >= cache.Range[k].x && d <= cache.Range[k].y;
    stale |= holds ? 0 : (1 << k);
  }
  for (int i = 0; i < 4 && stale != 0; ++i)
  {
    int k = (stale & 1) != 0 ? 0 : ((stale & 2) != 0 ? 1 : ((stale & 4) != 0 ? 2 : 3));
    stale &= stale - 1;
    // Constant indices only (an index that differs between pixels is slow on a CPU).
    ivec2 ip = ips[0];
    for (int j = 1; j < 4; ++j)
    {
      ip = k == j ? ips[j] : ip;
    }
    vec4 range, emit;
    lookupPixel(segs, v, ip, d, range, emit);
    for (int j = 0; j < 4; ++j)
    {
      cache.Ip[j] = k == j ? ip : cache.Ip[j];
      cache.Range[j] = k == j ? range : cache.Range[j];
      cache.Emit[j] = k == j ? emit : cache.Emit[j];
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    float sig = cache.Range[k].w;
    float vi = cache.Emit[k].w * exp(-sig * (d - cache.Range[k].z));
    lo = min(lo, sig);
    hi = max(hi, sig);
    s.Sigma += w[k] * sig;
    we += w[k] * sig * cache.Emit[k].rgb;
    vis += w[k] * vi;
  }
  s.Emit = s.Sigma > 0.0 ? we / s.Sigma : vec3(0.0);
  s.Vis = vis;
  float disagreement = hi > 0.0 ? (hi - lo) / hi : 0.0;
  s.Square = 1.0 - disagreement;
  float cosang = clamp(dot(sdir, dir), -1.0, 1.0);
  s.Angle = acos(cosang);
  s.Weight = (vis + 1e-4) * (1.0 - 0.95 * disagreement) /
    (s.Angle * s.Angle + uFloorAngle * uFloorAngle);
  return s;
}

// The view ray's [t0, t1] inside the bounds (and the clipping range); false when it misses.
bool clipRay(vec3 o, vec3 dir, out float t0, out float t1)
{
  vec3 inv = 1.0 / dir;
  vec3 ta = (uBoundsMin - o) * inv, tb = (uBoundsMax - o) * inv;
  vec3 lo = min(ta, tb), hi = max(ta, tb);
  t0 = max(max(lo.x, lo.y), max(lo.z, 0.0));
  t1 = min(min(hi.x, hi.y), hi.z);
  if (uVModel != PROXY_CAMERA_ORTHOGRAPHIC)
  {
    // The clipping range is along the view direction.
    float c = max(dot(dir, uVFwd), 1e-6);
    t0 = max(t0, uNear / c);
    t1 = min(t1, uFar / c);
  }
  return t1 > t0;
}

void main()
{
  vec2 px = texCoord * uViewSize;
  vec3 o, dir;
  viewRay(px, o, dir);
  float t0, t1;
  if (!clipRay(o, dir, t0, t1))
  {
    gl_FragData[0] = PROXY_CONFIDENCE == 1 ? vec4(0.0, 0.0, 0.0, -1.0) : vec4(0.0);
    return;
  }
  float h = length(uBoundsMax - uBoundsMin) / float(uSteps);
  int n = int(ceil((t1 - t0) / h));
  float transmit = 1.0;
  vec3 rgb = vec3(0.0);
  // Confidence moments (opacity-weighted).
  float wSum = 0.0, wViews = 0.0, wAngle = 0.0, wT = 0.0, wT2 = 0.0;
  // ... and over the seen samples (rays through empty space have no opacity to weigh by).
  float sViews = 0.0, sAngle = 0.0;
  // What the view sees (its own transmittance) of points no stored view saw well: 1 - the best
  // view's transmittance to the point (0 outside every frame).
  float unseenSum = 0.0, visibleSum = 0.0;
  int unseen = 0;
  // The occupancy cell of a point (nearest texel, as texture() with nearest filtering).
  ivec3 cellMax = textureSize(uOccupancy, 0) - 1;
  vec3 cellScale = vec3(textureSize(uOccupancy, 0)) / (uBoundsMax - uBoundsMin);
  float cellMin = 1.0 / max(max(cellScale.x, cellScale.y), cellScale.z);
  ViewCache cache0 = emptyCache(), cache1 = emptyCache(), cache2 = emptyCache(),
            cache3 = emptyCache();
  for (int i = 0; i < n; ++i)
  {
    float ta = t0 + float(i) * h;
    float len = min(h, t1 - ta);
    float t = ta + 0.5 * len;
    vec3 x = o + t * dir;
#if PROXY_CONFIDENCE == 0
    // No view has matter in this cell: nothing to sample (the confidence map samples it all).
    vec4 cell = texelFetch(uOccupancy, clamp(ivec3(floor((x - uBoundsMin) * cellScale)), ivec3(0), cellMax), 0);
    if (cell.r < 0.5)
    {
      // ... nor in any cell within (distance - 1) cells of this one: the samples that close
      // are skipped too (a loop that ends sooner is what saves time on a CPU rasterizer).
      i += max(0, int(0.999 * (cell.g - 1.0) * cellMin / h));
      continue;
    }
#endif
    ViewSample s[4];
    for (int v = 0; v < 4; ++v)
    {
      s[v] = ViewSample(0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    }
    s[0] = sampleView(uSeg0, 0, x, dir, cache0);
#if PROXY_VIEWS > 1
    if (uNumViews > 1)
    {
      s[1] = sampleView(uSeg1, 1, x, dir, cache1);
    }
#endif
#if PROXY_VIEWS > 2
    if (uNumViews > 2)
    {
      s[2] = sampleView(uSeg2, 2, x, dir, cache2);
    }
#endif
#if PROXY_VIEWS > 3
    if (uNumViews > 3)
    {
      s[3] = sampleView(uSeg3, 3, x, dir, cache3);
    }
#endif
    float w = 0.0, ws = 0.0, seen = 0.0, nearest = 10.0, best = 0.0;
    vec3 we = vec3(0.0);
    for (int v = 0; v < 4; ++v)
    {
      w += s[v].Weight;
      ws += s[v].Weight * s[v].Sigma;
      we += s[v].Weight * s[v].Sigma * s[v].Emit;
      if (s[v].Weight > 0.0)
      {
        seen += s[v].Vis > 0.1 ? s[v].Square : 0.0;
        nearest = min(nearest, s[v].Angle);
        best = max(best, s[v].Vis);
      }
    }
    unseenSum += transmit * (1.0 - best);
    visibleSum += transmit;
    if (w <= 0.0)
    {
      ++unseen;
      continue;
    }
    sViews += seen;
    sAngle += nearest;
    float sigma = ws / w;
    float alpha = 1.0 - exp(-sigma * len);
    vec3 emit = ws > 0.0 ? we / ws : vec3(0.0);
    float contrib = transmit * alpha;
    rgb += contrib * emit;
    wSum += contrib;
    wViews += contrib * seen;
    wAngle += contrib * nearest;
    wT += contrib * t;
    wT2 += contrib * t * t;
    transmit *= 1.0 - alpha;
    if (transmit < 1e-5 && PROXY_CONFIDENCE == 0)
    {
      break;
    }
  }
#if PROXY_CONFIDENCE == 1
  int seenSamples = n - unseen;
  bool matter = wSum > 1e-4;
  float views = matter ? wViews / wSum : (seenSamples > 0 ? sViews / float(seenSamples) : 0.0);
  float angle = degrees(matter ? wAngle / wSum : (seenSamples > 0 ? sAngle / float(seenSamples) : 0.0));
  float meanT = wSum > 0.0 ? wT / wSum : 0.0;
  float spread = wSum > 0.0 ? sqrt(max(wT2 / wSum - meanT * meanT, 0.0)) : 0.0;
  gl_FragData[0] = vec4(views, angle, spread, visibleSum > 0.0 ? unseenSum / visibleSum : 0.0);
#else
  gl_FragData[0] = vec4(rgb, 1.0 - transmit);
#endif
}
