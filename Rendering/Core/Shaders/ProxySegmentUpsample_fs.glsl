//PROXY::System::Dec
//=========================================================================
// Segment synthesis at a reduced resolution (SegmentReduction f > 1): the march's image
// (premultiplied RGBA, w x h = the view's size / f rounded up) upsampled to the view bilinearly.
// Reduced pixel i was marched along the view's ray at (i + 1/2) VW / w, which is where this
// texture coordinate samples it, so the quad's own coordinate needs no scaling.
//=========================================================================
//PROXY::Output::Dec

in vec2 texCoord;
uniform sampler2D uReduced;

void main()
{
  gl_FragData[0] = texture(uReduced, texCoord);
}
