// Shared vertex stage of every compute pass: a clip-space triangle that covers the whole target.
precision highp float;
in vec3 position;
void main() {
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
