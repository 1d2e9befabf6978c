//PROXY::System::Dec
//=========================================================================
// Segment synthesis at a reduced resolution (SegmentReduction f > 1): the march's image
// (premultiplied RGBA, w x h = the view's size / f rounded up) upsampled to the view bilinearly.
// Reduced pixel i was marched along the view's ray at (i + 1/2) VW / w, so this pixel's place in
// it is texCoord (w, h) - 1/2. An image one 64-pixel tile wide is stored folded (uFoldRows > 0:
// its rows from uFoldRows on to the right of the first ones; ProxySegmentSynthesis_fs.glsl), so
// the four texels are fetched by hand.
//=========================================================================
//PROXY::Output::Dec

in vec2 texCoord;
uniform sampler2D uReduced;
uniform vec2 uReducedSize; // w, h (unfolded)
uniform int uFoldRows;

vec4 reducedTexel(ivec2 i)
{
  ivec2 n = ivec2(uReducedSize + 0.5);
  i = clamp(i, ivec2(0), n - 1);
  i = uFoldRows > 0 && i.y >= uFoldRows ? ivec2(i.x + n.x, i.y - uFoldRows) : i;
  return texelFetch(uReduced, i, 0);
}

void main()
{
  vec2 u = texCoord * uReducedSize - 0.5;
  ivec2 i = ivec2(floor(u));
  vec2 f = u - floor(u);
  vec4 a = mix(reducedTexel(i), reducedTexel(i + ivec2(1, 0)), f.x);
  vec4 b = mix(reducedTexel(i + ivec2(0, 1)), reducedTexel(i + ivec2(1, 1)), f.x);
  gl_FragData[0] = mix(a, b, f.y);
}
