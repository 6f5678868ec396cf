// Crease state reset (load/reset: from the rest angles; health restore: from the snapshot): the fold angle in
// attachment 0's w, the forces zero. Writes all four attachments of the crease target, since ANGLE/SwiftShader
// drops a draw that leaves one unwritten. The forces need no restoring: the crease pass rewrites them before
// the node pass reads them.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uSrc0; // .w: fold angle

layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;
layout(location = 2) out vec4 out2;
layout(location = 3) out vec4 out3;

void main() {
  out0 = vec4(0.0, 0.0, 0.0, texelFetch(uSrc0, ivec2(gl_FragCoord.xy), 0).w);
  out1 = vec4(0.0);
  out2 = vec4(0.0);
  out3 = vec4(0.0);
}
