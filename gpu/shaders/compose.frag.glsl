// The last pass with secondary rays (docs/secondary_rays.md "Combination"): local Blinn-Phong
// with the shadow flags, plus the reflected and refracted colours weighted by Schlick's Fresnel
// term. Which inputs exist: HF_HAS_SHADOW, HF_HAS_REFLECT, HF_HAS_REFRACT (a colour whose pass
// is absent, depth 0, is the local colour). Output (RGBA32F, 16 bytes per pixel): o_color.
#include "common.glsl"
#include "shading.glsl"

uniform sampler2D u_hitTex;      // first_hit o_hit
uniform sampler2D u_normalTex;   // first_hit o_normal
uniform sampler2D u_shadowTex;   // shadow o_shadow
uniform sampler2D u_reflectTex;  // reflection o_reflect
uniform sampler2D u_refractTex;  // refraction o_refract
uniform float u_reflectivity, u_transparency, u_ior;

layout(location = 0) out vec4 o_color;

void main() {
  ivec2 g = ivec2(gl_FragCoord.xy);
  vec3 d = primaryDirection(pixelCoord());
  vec4 hit = texelFetch(u_hitTex, g, 0);
  if (hit.w < 0.0) {
    o_color = vec4(backgroundColor(d), 1.0);
    return;
  }
  vec3 n = texelFetch(u_normalTex, g, 0).xyz;
  vec3 base = u_matColor;
#if HF_S_DIM >= 3
  float s[HF_S_DIM];
  hf_attrs(hit.xyz, s);
  base = clampColor(vec3(s[0], s[1], s[2]));
#endif
  int mask = 0;
#if defined(HF_HAS_SHADOW)
  mask = int(texelFetch(u_shadowTex, g, 0).x);
#endif
  vec3 local = shadeBlinnPhong(hit.xyz, n, d, base, mask);
  vec3 reflected = local, refracted = local;
#if defined(HF_HAS_REFLECT)
  reflected = texelFetch(u_reflectTex, g, 0).rgb;
#endif
#if defined(HF_HAS_REFRACT)
  refracted = texelFetch(u_refractTex, g, 0).rgb;
#endif
  vec3 nf = dot(n, d) < 0.0 ? n : -n;
  float f0 = (u_ior - 1.0) / (u_ior + 1.0);
  f0 *= f0;
  float c = clamp(-dot(d, nf), 0.0, 1.0);
  float fresnel = f0 + (1.0 - f0) * pow(1.0 - c, 5.0);
  float kr = u_reflectivity + u_transparency * fresnel;
  float kt = u_transparency * (1.0 - fresnel);
  float kl = max(0.0, 1.0 - u_reflectivity - u_transparency);
  o_color = vec4(clampColor(kl * local + kr * reflected + kt * refracted), 1.0);
}
