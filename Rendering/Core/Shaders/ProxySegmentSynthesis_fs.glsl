//PROXY::System::Dec
//=========================================================================
// Segment synthesis: the view's volume rendering rebuilt from the depth segments of up to four
// stored views (one proxy image, or the nearest views of a camera set), merged per sample.
//
// Each view's segments define, along its own rays, a piecewise-constant medium: segment k of a
// pixel spans [near, far] with optical depth tau = -ln(1 - a_k) spread evenly over
// it, and emission rgb_k / a_k (the segment's premultiplied colour composited alone). The view
// ray is marched through the volume bounds in uSteps steps over the bounds' diagonal. Each step
// [xa, xb] is integrated exactly along the source rays: every view that has the step's middle xm
// in its frame gives what its rays hold between xa's and xb's distances (bilinear over the four
// source pixels about xm's projection): the optical depth and composited colour from its eye to
// each end are closed forms of the pixel's slots (SegmentSlots.h), so their differences count
// every slot the step crosses, however long the step (at a stored camera the march reproduces
// the stored composite for any number of steps). The source depth range is stretched to the
// step's length (the view ray crosses the source rays obliquely); a view within 6 degrees of
// square to the view ray gives its extinction at the step's far end instead. Each view has the
// weight
//   w_v = (T_v(x) + 1e-4) (1 - 0.95 D_v(x)) / (angle_v^2 + a0^2)
// where T_v(x) is the view's transmittance from its eye to the step (the mean of its ends: what
// it saw of it), D_v(x) how much those four pixels disagree about matter in the step (a
// silhouette of that view), and angle_v the angle between the view ray and the source ray
// through xm. The views' optical depths are averaged with these weights (so matter seen by two
// views is not counted twice; for two equal weights this is the 1 - (1 - a)^(1/2) split of each
// view's runs), the emission is optical-depth-weighted, and the steps are composited front to
// back. Steps whose every point lies in cells of a conservative occupancy grid of the views'
// segments (SegmentOccupancy.h) that hold no segment are skipped.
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
// The march's own pixels (the view's, or fewer with SegmentReduction): pixel q of the target is
// the view's ray at (q + 1/2) uViewSize / uMarchSize. A reduced image one 64-pixel tile wide is
// folded (uFoldRows > 0): its rows from uFoldRows on sit to the right of the first ones, so a
// CPU rasterizer, which shares tiles among its threads, marches it on two.
uniform vec2 uMarchSize;
uniform int uFoldRows;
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
  float Tau;    // optical depth of the march step (along the view ray)
  vec3 Emit;    // emission colour of the matter in the step
  float Weight; // w_v (0: the view did not have the step in its frame)
  float Angle;  // radians
  float Vis;    // T_v(x): the view's transmittance from its eye to the step
  float Square; // 1 - D_v(x): 1 where the view's four pixels agree about matter in the step
};

// What a view's four corner pixels looked up last, kept across the march's steps: the medium of
// pixel Ip is one closed form over a depth range, so a depth in that range (at the same corner
// pixel) fetches nothing. The march is monotone in each source view's depth for views within 90
// degrees, so a corner is looked up again only where its pixel's ray enters another segment or
// gap, or the corner moves to another pixel.
struct ViewCache
{
  ivec2 Ip[4];
  vec4 Range[4];  // (from, to, near, sigma): at d in [from, to], T = T0 exp(-sigma (d - near))
  vec4 Emit[4];   // (emission rgb, T0)
  vec4 Prefix[4]; // (colour composited from the eye to near, optical depth from the eye to near)
  // What the corners held at the far end of the view's last step (cornerPrefix at LastD): the
  // next step starts there when it follows on (no skip), so its near end costs nothing.
  vec4 Last[4];
  vec4 LastVis;
  float LastD;
  bool LastValid;
};

ViewCache emptyCache()
{
  ViewCache c;
  for (int k = 0; k < 4; ++k)
  {
    c.Ip[k] = ivec2(-1);
    c.Range[k] = vec4(1.0, 0.0, 0.0, 0.0);
    c.Emit[k] = vec4(0.0);
    c.Prefix[k] = vec4(0.0);
    c.Last[k] = vec4(0.0);
  }
  c.LastVis = vec4(0.0);
  c.LastD = 0.0;
  c.LastValid = false;
  return c;
}

// The medium of source pixel ip of view v about ray distance d, as the range of d it holds over
// (see ViewCache). A binary search over the far ends of the pixel's slots, four a texel.
void lookupPixel(sampler3D segs, int v, ivec2 ip, float d,
  out vec4 range, out vec4 emit, out vec4 prefix)
{
  const float big = 3.0e38;
  vec4 pix = texelFetch(segs, ivec3(0, ip), 0);
  int count = int(pix.x + 0.5);
  int s = uSSlots[v];
  int groups = (s + 3) / 4;
  if (count == 0 || d < pix.y)
  {
    // In front of the first segment (or none): seen, empty.
    range = vec4(-big, count == 0 ? big : pix.y, 0.0, 0.0);
    emit = vec4(0.0, 0.0, 0.0, 1.0);
    prefix = vec4(0.0);
    return;
  }
  if (d > pix.z)
  {
    range = vec4(pix.z, big, 0.0, 0.0); // behind the last: seen through all of them
    prefix = texelFetch(segs, ivec3(1 + groups + 3 * s, ip), 0);
    emit = vec4(0.0, 0.0, 0.0, exp(-prefix.w));
    return;
  }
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
  prefix = texelFetch(segs, ivec3(1 + groups + 2 * s + k, ip), 0);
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

// Makes every corner's cached medium hold at d: the corners whose medium does not are looked up
// again, one at a time (a loop that ends when no pixel has any left costs one lookup where the
// others need none: a CPU rasterizer runs both sides of a branch, but leaves a loop when every
// pixel is done).
void refreshCorners(sampler3D segs, int v, ivec2 ips[4], float d, inout ViewCache cache)
{
  int stale = 0;
  for (int k = 0; k < 4; ++k)
  {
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
    vec4 range, emit, prefix;
    lookupPixel(segs, v, ip, d, range, emit, prefix);
    for (int j = 0; j < 4; ++j)
    {
      cache.Ip[j] = k == j ? ip : cache.Ip[j];
      cache.Range[j] = k == j ? range : cache.Range[j];
      cache.Emit[j] = k == j ? emit : cache.Emit[j];
      cache.Prefix[j] = k == j ? prefix : cache.Prefix[j];
    }
  }
}

// What corner k's ray holds from the eye to d (d in its cached range): optical depth (.w) and
// premultiplied colour composited front to back (.rgb); its transmittance T = exp(-.w).
vec4 cornerPrefix(ViewCache cache, int k, float d, out float vis)
{
  float inside = cache.Range[k].w * max(d - cache.Range[k].z, 0.0);
  vis = cache.Emit[k].w * exp(-inside);
  return vec4(cache.Prefix[k].rgb + (cache.Emit[k].w - vis) * cache.Emit[k].rgb,
    cache.Prefix[k].w + inside);
}

// View v's medium over the march step from xa to xb (xm its middle), for the view ray direction
// `dir`: what the four source pixels about xm's projection hold between xa's and xb's distances
// along their rays, exactly (the differences of what they hold from the eye, so a step of any
// length counts every slot it crosses), bilinear over the four. The source depth range is
// stretched to the step's length (the view ray crosses the source rays obliquely).
// Where those pixels disagree (some with matter in the step, some without: within a pixel of a
// silhouette of this view, whose rays may graze the surface there for a long way), the view's
// weight falls to a twentieth, so a view that sees the step squarely decides.
ViewSample stepView(sampler3D segs, int v, vec3 xa, vec3 xb, vec3 xm, vec3 dir, bool follows,
  inout ViewCache cache)
{
  ViewSample s = ViewSample(0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
  bool chained = follows && cache.LastValid;
  cache.LastValid = false;
  vec3 rel = xm - uSPos[v];
  float z = dot(rel, uSFwd[v]);
  vec2 lateral = vec2(dot(rel, uSRight[v]), dot(rel, uSUp[v]));
  vec2 px;
  float da, db;
  vec3 sdir;
  if (uSModel[v] == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    px = lateral * uSScale[v] + uSPole[v];
    da = dot(xa - uSPos[v], uSFwd[v]);
    db = dot(xb - uSPos[v], uSFwd[v]);
    sdir = uSFwd[v];
  }
  else
  {
    if (z <= 0.0)
    {
      return s;
    }
    px = lateral / z * uSScale[v] + uSPole[v];
    da = length(xa - uSPos[v]);
    db = length(xb - uSPos[v]);
    sdir = rel / max(length(rel), 1e-30);
  }
  if (px.x < 0.0 || px.y < 0.0 || px.x >= uSSize[v].x || px.y >= uSSize[v].y)
  {
    return s;
  }
  float dlo = min(da, db), dhi = max(da, db);
  // The four pixel centres about px (clamped to the image) and the bilinear weights.
  vec2 g = px - 0.5;
  vec2 f = fract(g);
  ivec2 base = ivec2(floor(g));
  ivec2 hiPix = ivec2(uSSize[v]) - 1;
  float w[4] = float[4]((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
  ivec2 ips[4];
  for (int k = 0; k < 4; ++k)
  {
    ips[k] = clamp(base + ivec2(k & 1, k >> 1), ivec2(0), hiPix);
  }
  // The near end: where this step follows on from the view's last one (the same corner pixels,
  // the march going away from the view), what they held at the last far end; else looked up.
  chained = chained && da <= db;
  dlo = chained ? cache.LastD : dlo;
  vec4 front[4];
  float frontVis[4];
  bvec4 reuse = bvec4(chained && ips[0] == cache.Ip[0], chained && ips[1] == cache.Ip[1],
    chained && ips[2] == cache.Ip[2], chained && ips[3] == cache.Ip[3]);
  if (!all(reuse))
  {
    refreshCorners(segs, v, ips, dlo, cache); // a corner that reuses its value holds dlo already
  }
  for (int k = 0; k < 4; ++k)
  {
    float fv;
    vec4 fp = cornerPrefix(cache, k, dlo, fv);
    front[k] = reuse[k] ? cache.Last[k] : fp;
    frontVis[k] = reuse[k] ? cache.LastVis[k] : fv;
  }
  refreshCorners(segs, v, ips, dhi, cache);
  float lo = 1e30, hi = 0.0, vis = 0.0, tau = 0.0, dt = 0.0;
  vec3 dc = vec3(0.0), emax = vec3(0.0);
  float sigma = 0.0;
  vec3 sigmaEmit = vec3(0.0);
  for (int k = 0; k < 4; ++k)
  {
    float backVis;
    vec4 back = cornerPrefix(cache, k, dhi, backVis);
    cache.Last[k] = back;
    cache.LastVis[k] = backVis;
    float dtau = max(back.w - front[k].w, 0.0);
    lo = min(lo, dtau);
    hi = max(hi, dtau);
    tau += w[k] * dtau;
    dt += w[k] * max(frontVis[k] - backVis, 0.0);
    dc += w[k] * (back.rgb - front[k].rgb);
    vis += w[k] * 0.5 * (frontVis[k] + backVis);
    emax = max(emax, cache.Emit[k].rgb);
    sigma += w[k] * cache.Range[k].w;
    sigmaEmit += w[k] * cache.Range[k].w * cache.Emit[k].rgb;
  }
  // The step's colour: what it adds to the composite over what it takes away (exact), or where
  // that is too small to divide by (or the view grazes the step), the emission of the slots at
  // its far end, weighted by their extinction.
  vec3 farEmit = sigma > 0.0 ? sigmaEmit / sigma : vec3(0.0);
  s.Emit = dt > 1e-6 ? max(dc, vec3(0.0)) / dt : farEmit;
  s.Emit = min(s.Emit, vec3(max(1.0, max(emax.r, max(emax.g, emax.b)))));
  cache.LastD = dhi;
  cache.LastValid = true;
  // The source depth range is stretched to the step's length (the view ray crosses the source
  // rays obliquely). For a view within 6 degrees of square to the view ray that range is too
  // short to divide by: there the extinction at the far end stands for the step (a sample).
  float len = length(xb - xa);
  bool grazing = dhi - dlo < 0.1 * len;
  s.Tau = grazing ? sigma * len : tau * len / max(dhi - dlo, 1e-30);
  s.Emit = grazing ? farEmit : s.Emit;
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
  ivec2 q = ivec2(gl_FragCoord.xy);
  int w = int(uMarchSize.x);
  q = uFoldRows > 0 && q.x >= w ? ivec2(q.x - w, q.y + uFoldRows) : q;
  if (q.y >= int(uMarchSize.y))
  {
    gl_FragData[0] = vec4(0.0); // the fold's spare row
    return;
  }
  vec2 px = (vec2(q) + 0.5) * uViewSize / uMarchSize;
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
  bool follows = false; // the last step was integrated (not skipped)
  ViewCache cache0 = emptyCache(), cache1 = emptyCache(), cache2 = emptyCache(),
            cache3 = emptyCache();
  for (int i = 0; i < n; ++i)
  {
    float ta = t0 + float(i) * h;
    float len = min(h, t1 - ta);
    float t = ta + 0.5 * len;
    vec3 x = o + t * dir;
    vec3 xa = o + ta * dir, xb = o + (ta + len) * dir;
#if PROXY_CONFIDENCE == 0
    // No view has matter within half a step of the step's middle: nothing to integrate (the
    // confidence map integrates it all).
    vec4 cell = texelFetch(uOccupancy, clamp(ivec3(floor((x - uBoundsMin) * cellScale)), ivec3(0), cellMax), 0);
    float free = (cell.g - 1.0) * cellMin;
    if (cell.r < 0.5 && free >= 0.5 * len)
    {
      // ... nor the steps further on that lie within that distance: skipped too (a loop that
      // ends sooner is what saves time on a CPU rasterizer).
      i += max(0, int(0.999 * (free - 0.5 * len) / h));
      follows = false;
      continue;
    }
#endif
    ViewSample s[4];
    for (int v = 0; v < 4; ++v)
    {
      s[v] = ViewSample(0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    }
    bool stepFollows = follows;
    follows = true;
    s[0] = stepView(uSeg0, 0, xa, xb, x, dir, stepFollows, cache0);
#if PROXY_VIEWS > 1
    if (uNumViews > 1)
    {
      s[1] = stepView(uSeg1, 1, xa, xb, x, dir, stepFollows, cache1);
    }
#endif
#if PROXY_VIEWS > 2
    if (uNumViews > 2)
    {
      s[2] = stepView(uSeg2, 2, xa, xb, x, dir, stepFollows, cache2);
    }
#endif
#if PROXY_VIEWS > 3
    if (uNumViews > 3)
    {
      s[3] = stepView(uSeg3, 3, xa, xb, x, dir, stepFollows, cache3);
    }
#endif
    float w = 0.0, ws = 0.0, seen = 0.0, nearest = 10.0, best = 0.0;
    vec3 we = vec3(0.0);
    for (int v = 0; v < 4; ++v)
    {
      w += s[v].Weight;
      ws += s[v].Weight * s[v].Tau;
      we += s[v].Weight * s[v].Tau * s[v].Emit;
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
    float alpha = 1.0 - exp(-ws / w);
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
