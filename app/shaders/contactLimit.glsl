// Contact's step bound (app/gpgpu/GpuContact.ts), spliced into the CONTACT variants of the integrating passes.
uniform sampler2D uContact;     // contactGather.frag.glsl: contact force xyz, smallest listed pair distance w
uniform sampler2D uBuild;       // positions the active pair list was built from
uniform sampler2D uSnap;        // positions a rebuild in flight reads (= uBuild when none)
uniform float uLeash;           // radius about uBuild (contactLeash.ts, at most LEASH · skin; 0 holds every node)
uniform float uSnapLeash;       // radius about uSnap

// Largest s in [0, 1] with |r + s·d| <= R, given |r| <= R (r: the node from the centre, d: its step); 0 outside.
float ballShare(vec3 r, vec3 d, float R) {
  float rr = dot(r, r), R2 = R * R;
  if (rr >= R2) return 0.0;
  vec3 e = r + d;
  if (dot(e, e) <= R2) return 1.0;
  float dd = dot(d, d), rd = dot(r, d);
  return clamp((-rd + sqrt(max(rd * rd - dd * (rr - R2), 0.0))) / dd, 0.0, 1.0);
}

// The share of the step d that node (texel t, at x) may take: at most `room` long, and within the leash of both centres.
float contactShare(ivec2 t, vec3 x, vec3 d, float room) {
  float len = length(d);
  float s = len > room ? room / len : 1.0;
  s = min(s, ballShare(x - texelFetch(uBuild, t, 0).xyz, d, uLeash));
  return min(s, ballShare(x - texelFetch(uSnap, t, 0).xyz, d, uSnapLeash));
}
