//VTK::System::Dec
//=========================================================================
// Volumetric view synthesis of the Reference colouring (paper section 4.3.1): virtual ray
// marching. Each view pixel marches its own ray through the volume bounds; every sample is
// projected into the proxy camera's pinhole image, where the pinhole map holds, per pinhole
// pixel, the front-most surface seen by the proxies (ray distance) and the proxy pixel that saw
// it. For the volume distortion camera that map is the stored depth undistorted by the stored
// Distortion (eq. 3), made once per proxy set by the layer mesh pass; for the pinhole cameras it
// is the stored depth itself. The first sample that lies behind the stored surface is the hit
// (the region behind the front surface counts as filled, as in relief mapping); a bisection
// refines it and the hit takes the Reference colour of the proxy pixel that saw that surface.
// Unlike the layer mesh it leaves no hole at disocclusions: a ray that passes a silhouette meets
// the surface behind it, or the side of the foreground, and takes its colour.
// Output: premultiplied RGBA, and (output 1) the view ray distance of the hit in x, 1 in w.
//=========================================================================
//PROXY::Common::Dec
//VTK::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uPinhole;   // proxy size: xy proxy pixel (continuous), z distance, w > 0 hit
uniform sampler2D uReference; // proxy Reference (premultiplied RGBA, linear filtering)
uniform vec2 uProxySize;
uniform vec2 uViewSize;
uniform vec3 uBoundsMin;
uniform vec3 uBoundsMax;
uniform int uSteps;

// 1 when x lies behind the stored surface, 0 in front of it, -1 where the proxies know nothing
// (outside the proxy image or no hit there). `src` is the proxy pixel of the surface there.
uniform float uThickness; // how far behind the stored surface a sample still hits it

// 1 when x lies behind the stored surface by at most uThickness, 2 when deeper, 0 in front.
int behind(vec3 x, out vec2 src)
{
  float dist;
  vec2 q = proxyProjectPinhole(x, dist);
  src = vec2(0.0);
  if (dist < 0.0 || q.x < 0.0 || q.y < 0.0 || q.x >= uProxySize.x || q.y >= uProxySize.y)
  {
    return -1;
  }
  vec4 m = texelFetch(uPinhole, ivec2(q), 0);
  if (!(m.w > 0.0))
  {
    return -1;
  }
  src = m.xy;
  return dist < m.z ? 0 : (dist - m.z <= uThickness ? 1 : 2);
}

void main()
{
  vec2 px = texCoord * uViewSize;
  vec3 o, dir;
  viewRay(floor(px) + vec2(0.5), o, dir);
  // Ray / bounds slab test.
  vec3 inv = 1.0 / dir;
  vec3 t0 = (uBoundsMin - o) * inv;
  vec3 t1 = (uBoundsMax - o) * inv;
  vec3 tlo = min(t0, t1);
  vec3 thi = max(t0, t1);
  float ta = max(max(tlo.x, tlo.y), max(tlo.z, 0.0));
  float tb = min(thi.x, min(thi.y, thi.z));
  gl_FragData[0] = vec4(0.0);
  gl_FragData[1] = vec4(-1.0, 0.0, 0.0, 0.0);
  if (!(tb > ta))
  {
    return;
  }
  float dt = (tb - ta) / float(uSteps);
  float prev = ta;
  vec2 src;
  for (int i = 0; i <= uSteps; ++i)
  {
    float t = ta + float(i) * dt;
    if (behind(o + t * dir, src) != 1)
    {
      prev = t;
      continue;
    }
    // Refine between the last sample in front (or unknown) and this one.
    float lo = prev;
    float hi = t;
    vec2 s;
    for (int k = 0; k < 6; ++k)
    {
      float mid = 0.5 * (lo + hi);
      if (behind(o + mid * dir, s) >= 1) // behind, at any depth: the crossing is before mid
      {
        hi = mid;
        src = s;
      }
      else
      {
        lo = mid;
      }
    }
    gl_FragData[0] = texture(uReference, src / uProxySize);
    gl_FragData[1] = vec4(hi, 0.0, 0.0, 1.0);
    return;
  }
}
