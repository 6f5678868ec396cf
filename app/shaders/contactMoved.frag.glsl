// Contact's list check (app/gpgpu/GpuContact.ts), one texel per node: how far the node has moved from where the
// pair list was built, and minus the smallest pair distance it has (so a max pyramid gives both; 0 beyond uCount).
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uPos;
uniform sampler2D uBuild;   // positions the active list was built from
uniform sampler2D uContact; // contactGather.frag.glsl: w the node's smallest pair distance
uniform int uCount;

out vec4 outMoved;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  if (t.y * textureSize(uPos, 0).x + t.x >= uCount) {
    outMoved = vec4(0.0, -1e30, 0.0, 0.0);
    return;
  }
  float moved = length(texelFetch(uPos, t, 0).xyz - texelFetch(uBuild, t, 0).xyz);
  outMoved = vec4(moved, -texelFetch(uContact, t, 0).w, 0.0, 0.0);
}
