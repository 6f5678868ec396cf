// Per-node strain: mean |l − l0| / l0 over the node's beams (.x, drawn on the paper) and the max (.y, reduced to the
// live figures' max strain). Its own pass, run once per step(n) and
// only while strain is shown, because nothing in the dynamics needs it.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D uPos;
uniform sampler2D uAdjacency;
uniform sampler2D uBeamEntries;
uniform int uCount;

out vec4 outStrain;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int w = textureSize(uPos, 0).x;
  if (t.y * w + t.x >= uCount) { outStrain = vec4(0.0); return; }
  vec3 x = texelFetch(uPos, t, 0).xyz;
  vec4 adj = texelFetch(uAdjacency, t, 0);
  int start = int(adj.x);
  int end = int(adj.y);
  float sum = 0.0;
  float most = 0.0;
  int bw = textureSize(uBeamEntries, 0).x;
  for (int e = start; e < end; e++) {
    vec4 b = texelFetch(uBeamEntries, ivec2(e % bw, e / bw), 0); // entry: other node's texel xy, rest length
    float l = length(texelFetch(uPos, ivec2(b.xy), 0).xyz - x);
    float s = abs(l - b.z) / b.z;
    sum += s;
    most = max(most, s);
  }
  outStrain = vec4(end > start ? sum / float(end - start) : 0.0, most, 0.0, 1.0);
}
