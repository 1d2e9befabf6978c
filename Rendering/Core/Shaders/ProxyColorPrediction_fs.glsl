//PROXY::System::Dec
//=========================================================================
// Colour prediction (paper section 6.3) in proxy space: the volume rendering under the display's
// opacity map, predicted from the stored attenuation and the cluster colour model. The GLSL twin
// of ColorModel::Predict (Model/Core; Documentation/colour-model.md), one proxy pixel a fragment:
//   a' = propagation(a)  (PROXY_METHOD 0 linear, 1 layered ascending, 2 mixed; per-interval
//                         ratios uExtinction s_k, uOpacityRatio r_k from the two opacity maps)
//   k  = nearest centroid of a' (full scan, ties to the lower index, as the exact CPU search)
//   c  = c_k + J_k (a' - a_k), clamped to [0, 1] (non-finite -> 0); alpha = min(1, sum a').
// Distances and the linear model are accumulated in 4 lanes (vec4) and the lanes summed as
// (x + y) + (z + w), the order of the CPU's SSE loops. The mapper specialises the shader with
// PROXY_L (intervals), PROXY_Q = ceil(L / 4), PROXY_K (clusters) and PROXY_METHOD.
//=========================================================================
//PROXY::Output::Dec

in vec2 texCoord;

uniform sampler3D uAttenuation; // W x H x Q, texel (i, j, q) = a_{4q..4q+3} (zero padded)
uniform sampler2D uModel;       // (4Q + 1) x K: a_k (Q texels), J_k rows R, G, B (Q each), c_k
uniform vec4 uExtinction[PROXY_Q];
uniform vec4 uOpacityRatio[PROXY_Q];
uniform float uMaxTau;          // optical depth cap, -ln(1e-6)

// log(1 + x) and exp(x) - 1 without cancellation (Kahan's tricks; GLSL has neither).
float log1pSafe(float x)
{
  float u = 1.0 + x;
  return u == 1.0 ? x : log(u) * (x / (u - 1.0));
}

float expm1Safe(float x)
{
  float u = exp(x);
  if (u == 1.0)
  {
    return x;
  }
  float um1 = u - 1.0;
  if (um1 == -1.0)
  {
    return -1.0;
  }
  return um1 * (x / log(u));
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(textureSize(uAttenuation, 0).xy));
  vec4 a[PROXY_Q];
  float A0 = 0.0;
  float S = 0.0;
  for (int q = 0; q < PROXY_Q; ++q)
  {
    a[q] = max(texelFetch(uAttenuation, ivec3(p, q), 0), vec4(0.0));
    for (int j = 0; j < 4; ++j)
    {
      A0 += a[q][j];
      S += uExtinction[q][j] * a[q][j];
    }
  }
  if (!(A0 > 0.0))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  vec4 ap[PROXY_Q];
#if PROXY_METHOD == 2
  // Mixed: tau' = tau S / A, a'_k = s_k a_k (1 - exp(-tau')) / S.
  float tau = min(uMaxTau, -log1pSafe(-min(A0, 1.0)));
  float f = S > 0.0 ? -expm1Safe(-tau * S / A0) / S : 0.0;
  for (int q = 0; q < PROXY_Q; ++q)
  {
    ap[q] = uExtinction[q] * a[q] * f;
  }
#elif PROXY_METHOD == 0
  // Linear: a'_k = r_k a_k, rescaled to sum to at most 1.
  float sum = 0.0;
  for (int q = 0; q < PROXY_Q; ++q)
  {
    ap[q] = a[q] * uOpacityRatio[q];
    sum += dot(ap[q], vec4(1.0));
  }
  if (sum > 1.0)
  {
    for (int q = 0; q < PROXY_Q; ++q)
    {
      ap[q] *= 1.0 / sum;
    }
  }
#else
  // Layered, ascending interval order: b_k = a_k / T_k, b'_k = 1 - (1 - b_k)^s_k, a'_k = b'_k T'_k.
  float T = 1.0;
  float Tn = 1.0;
  for (int q = 0; q < PROXY_Q; ++q)
  {
    for (int j = 0; j < 4; ++j)
    {
      float ak = a[q][j];
      float b = T > 1e-12 ? ak / T : 1.0;
      b = min(1.0, b);
      T = max(0.0, T - ak);
      float s = uExtinction[q][j];
      float bn = 0.0;
      if (ak > 0.0 && s > 0.0)
      {
        bn = b >= 1.0 ? 1.0 : -expm1Safe(s * log1pSafe(-b));
      }
      ap[q][j] = bn * Tn;
      Tn *= 1.0 - bn;
    }
  }
#endif
  float A = 0.0;
  for (int q = 0; q < PROXY_Q; ++q)
  {
    for (int j = 0; j < 4; ++j)
    {
      A += ap[q][j];
    }
  }
  if (!(A > 1e-6))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  // Nearest centroid (eq. 10), full scan.
  int best = 0;
  float bestD = 3.4e38;
  for (int k = 0; k < PROXY_K; ++k)
  {
    vec4 acc = vec4(0.0);
    for (int q = 0; q < PROXY_Q; ++q)
    {
      vec4 e = ap[q] - texelFetch(uModel, ivec2(q, k), 0);
      acc += e * e;
    }
    float d2 = (acc.x + acc.y) + (acc.z + acc.w);
    if (d2 < bestD)
    {
      bestD = d2;
      best = k;
    }
  }
  // c = c_k + J_k (a' - a_k).
  vec4 r0 = vec4(0.0);
  vec4 r1 = vec4(0.0);
  vec4 r2 = vec4(0.0);
  for (int q = 0; q < PROXY_Q; ++q)
  {
    vec4 e = ap[q] - texelFetch(uModel, ivec2(q, best), 0);
    r0 += texelFetch(uModel, ivec2(PROXY_Q + q, best), 0) * e;
    r1 += texelFetch(uModel, ivec2(2 * PROXY_Q + q, best), 0) * e;
    r2 += texelFetch(uModel, ivec2(3 * PROXY_Q + q, best), 0) * e;
  }
  vec3 c0 = texelFetch(uModel, ivec2(4 * PROXY_Q, best), 0).rgb;
  vec3 c = c0 + vec3((r0.x + r0.y) + (r0.z + r0.w), (r1.x + r1.y) + (r1.z + r1.w),
                  (r2.x + r2.y) + (r2.z + r2.w));
  for (int i = 0; i < 3; ++i)
  {
    bool finite = !(isnan(c[i]) || isinf(c[i]));
    c[i] = finite ? clamp(c[i], 0.0, 1.0) : 0.0;
  }
  gl_FragData[0] = vec4(c, min(1.0, A));
}
