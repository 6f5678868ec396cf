// Contact, pass 2 of 2 (app/gpgpu/GpuContact.ts): one texel per node, the sum of the forces of the listed pairs it
// belongs to (its CSR list of (pair, role) entries, as beams and creases are gathered in node.frag.glsl), and the
// smallest distance among those pairs (w; 1e30 when none), from which the node pass bounds the node's step.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uForce0;  // contactPair.frag.glsl's four outputs, one per role
uniform sampler2D uForce1;
uniform sampler2D uForce2;
uniform sampler2D uForce3;
uniform sampler2D uRange;   // per node: entry start, end
uniform sampler2D uEntries; // pair index, role
uniform int uCount;         // nodes
uniform int uDrawn;         // pairs the pair pass drew (a prefix); a node's entries ascend by pair, so it stops there

out vec4 outContact;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int node = t.y * textureSize(uRange, 0).x + t.x;
  vec3 f = vec3(0.0);
  float gap = 1e30;
  if (node < uCount) {
    vec4 r = texelFetch(uRange, t, 0);
    int ew = textureSize(uEntries, 0).x;
    int pw = textureSize(uForce0, 0).x;
    for (int e = int(r.x); e < int(r.y); e++) {
      vec4 en = texelFetch(uEntries, ivec2(e % ew, e / ew), 0);
      int k = int(en.x);
      if (k >= uDrawn) break;
      ivec2 pt = ivec2(k % pw, k / pw);
      int role = int(en.y);
      vec4 f0 = texelFetch(uForce0, pt, 0);
      gap = min(gap, f0.w);
      if (role == 0) f += f0.xyz;
      else if (role == 1) f += texelFetch(uForce1, pt, 0).xyz;
      else if (role == 2) f += texelFetch(uForce2, pt, 0).xyz;
      else f += texelFetch(uForce3, pt, 0).xyz;
    }
  }
  outContact = vec4(f, gap);
}
