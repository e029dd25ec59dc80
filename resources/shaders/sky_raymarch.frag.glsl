// Sky pass: single scattering by raymarching each pixel's view ray (MarchView of
// atmosphere_common.glsl), the sun disk, and the planet's shaded ground where the ray hits the
// sphere; linear radiance out. Pixels the terrain covers are masked off by the stencil. SUN_DISK: the
// disk's code (sun_disk.glsl: limb-darkened, anti-aliased edge; left out when it is off or the planet hides it).
// SKY_NO_GROUND: no ground code, for the pixels the renderer's regions keep away from the sphere (the sun's
// cone and the open sky: renderer/core/sky_regions.h).
out vec4 frag_color;

void main() {
  vec3 d = ViewDirection(gl_FragCoord.xy);
  float d_dot_s = dot(d, sun_direction.xyz);
  ViewMarch march = MarchView(d, kNoLimit);
#ifdef SUN_DISK
  float disk = SunDiskRadiance(d);  // out of the branches below: it takes screen-space derivatives
#endif
  vec3 radiance = march.inscatter * sun_irradiance.rgb;
#ifndef SKY_NO_GROUND
  if (march.hits_ground) {
    // The ground point on the sphere: altitude 0, normal = radial direction.
    vec3 point = camera_from_center_km.xyz + march.t_end * d;
    vec3 up = normalize(point);
    float b_sun = dot(camera_from_center_km.xyz, sun_direction.xyz) + march.t_end * d_dot_s;
    radiance += march.transmittance * SurfaceRadiance(ground_albedo.rgb, 0.0, planet.x, b_sun, up, up);
  }
#ifdef SUN_DISK
  else if (samples.w != 0 && disk > 0.0) {
    radiance += sun_irradiance.rgb * disk * march.transmittance;
  }
#endif
#else
#ifdef SUN_DISK
  if (samples.w != 0 && disk > 0.0) {
    radiance += sun_irradiance.rgb * disk * march.transmittance;
  }
#endif
#endif
  frag_color = SanitizedColor(radiance);
}
