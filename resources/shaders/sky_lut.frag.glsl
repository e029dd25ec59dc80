// Sky pass of the LUT method: with SKY_VIEW_LUT (camera inside the atmosphere, below the switch
// altitude) the in-scattering comes from the sky-view LUT and the transmittances from the transmittance
// LUT; otherwise each pixel marches its view ray (MarchView with the transmittance and multiple-scattering
// LUTs, no light march). TERRAIN_SHAFTS: the terrain's shadow in the in-scattered light, from the
// aerial-perspective volume's shaft loss with the sky-view LUT, in the march otherwise. Then the sun disk (SUN_DISK: limb-darkened with an anti-aliased edge,
// sun_disk.glsl) and the planet's shaded ground. SKY_NO_GROUND: no ground code, for the pixels the
// renderer's regions keep away from the sphere (the sun's cone and the open sky: renderer/core/sky_regions.h).
// Linear radiance out.
out vec4 frag_color;

void main() {
  vec3 d = ViewDirection(gl_FragCoord.xy);
  vec3 oc = camera_from_center_km.xyz;
  float r0 = camera_from_center_km.w;
  float h0 = planet.w;
  float b = dot(oc, d);
  float mu = clamp(b / r0, -1.0, 1.0);
  float d_dot_s = dot(d, sun_direction.xyz);
#ifdef SKY_VIEW_LUT
  // The same ground test as MarchView's.
  float g0;
  float g1;
  bool hits_ground = b < 0.0 && SolveSphere(b, h0 * (r0 + planet.x), g0, g1);
  float t_ground = max(g0, 0.0);
  vec3 inscatter = texture(sky_view_lut, SkyViewUv(MakeSkyViewFrame(), d, hits_ground)).rgb;
  #ifdef SKY_NO_GROUND
  vec3 transmittance = TransmittanceToTopLut(h0, mu);  // drawn where no ray hits the ground
#else
  vec3 transmittance = hits_ground ? TransmittanceAlongLut(h0, r0, mu, t_ground, true) : TransmittanceToTopLut(h0, mu);
#endif
#ifdef TERRAIN_SHAFTS
  // Light shafts: the sky-view LUT holds the open sky's light; take out what the terrain's shadow removes
  // within the aerial-perspective volume's depth (its last slice along this pixel's direction).
  {
    vec3 size = vec3(textureSize(aerial_shaft_loss, 0));
    vec2 unit = gl_FragCoord.xy / viewport.xy;
    vec3 uvw = vec3(TextureCoordFromUnitRange(unit.x, size.x), TextureCoordFromUnitRange(unit.y, size.y),
                    (size.z - 0.5) / size.z);
    inscatter = max(inscatter - texture(aerial_shaft_loss, uvw).rgb, vec3(0.0));
  }
#endif
#else
  ViewMarch march = MarchView(d, kNoLimit);
  bool hits_ground = march.hits_ground;
  float t_ground = march.t_end;
  vec3 inscatter = march.inscatter;
  vec3 transmittance = march.transmittance;
#endif
#ifdef SUN_DISK
  float disk = SunDiskRadiance(d);  // out of the branches below: it takes screen-space derivatives
#endif
  vec3 radiance = inscatter * sun_irradiance.rgb;
#ifndef SKY_NO_GROUND
  if (hits_ground) {
    // The ground point on the sphere: altitude 0, normal = radial direction.
    vec3 up = normalize(oc + t_ground * d);
    float b_sun = dot(oc, sun_direction.xyz) + t_ground * d_dot_s;
    radiance += transmittance * SurfaceRadiance(ground_albedo.rgb, 0.0, planet.x, b_sun, up, up);
  }
#ifdef SUN_DISK
  else if (samples.w != 0 && disk > 0.0) {
    radiance += sun_irradiance.rgb * disk * transmittance;
  }
#endif
#else
#ifdef SUN_DISK
  if (samples.w != 0 && disk > 0.0) {
    radiance += sun_irradiance.rgb * disk * transmittance;
  }
#endif
#endif
  frag_color = SanitizedColor(radiance);
}
