//PROXY::System::Dec
//=========================================================================
// Volumetric view synthesis (paper 4.3.1), the back face of the shell, fragment stage: a
// fragment is the hit of its view ray where it lies inside the volume bounds and is nearer than
// the front face that the layer synthesis left there (SynthSource.z); the depth test keeps the
// nearest of it and the columns. It takes the Reference colour at its proxy pixel.
//=========================================================================
//PROXY::Common::Dec
//PROXY::Output::Dec

uniform sampler2D uSource;    // layer synthesis: xy proxy pixel, z view ray distance, w > 0 hit
uniform sampler2D uReference; // proxy Reference (premultiplied RGBA, linear filtering)
uniform vec2 uProxySize;
uniform vec3 uBoundsMin; // the volume bounds, a little enlarged (float rounding)
uniform vec3 uBoundsMax;

in vec3 vWorld;
in vec2 vSource;

void main()
{
  if (any(lessThan(vWorld, uBoundsMin)) || any(greaterThan(vWorld, uBoundsMax)))
  {
    discard;
  }
  vec3 v = vWorld - uVPos;
  float tv = uVModel == PROXY_CAMERA_ORTHOGRAPHIC ? dot(v, uVFwd) : length(v);
  vec4 front = texelFetch(uSource, ivec2(gl_FragCoord.xy), 0);
  if (front.w > 0.0 && front.z <= tv)
  {
    discard;
  }
  gl_FragData[0] = texture(uReference, vSource / uProxySize);
}
