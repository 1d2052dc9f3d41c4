// One triangle covering the viewport, without attributes (a core profile still needs a bound
// VAO). Every pass draws it; the fragment shader does the work per pixel.
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
