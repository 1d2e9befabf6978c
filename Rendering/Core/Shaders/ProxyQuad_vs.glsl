//PROXY::System::Dec
//=========================================================================
// The full-screen quad of the screen-space passes: four vertices (a triangle strip from
// gl_VertexID, no vertex buffer) covering the viewport, texCoord 0..1 over it.
//=========================================================================

out vec2 texCoord;

void main()
{
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  texCoord = corner;
  gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
