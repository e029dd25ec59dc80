// Sky pass: single scattering by raymarching each pixel's view ray (MarchView of
// atmosphere_common.glsl), the sun disk, and the planet's shaded ground where the ray hits the
// sphere; linear radiance out. Pixels the terrain covers are masked off by the stencil.
out vec4 frag_color;

// A view ray the march does not cut short: it ends at the top of the atmosphere or the ground.
const float kNoLimit = 3.0e38;

vec3 ViewDirection(vec2 frag) {
  if (samples.z == 1) {
    // Equirect: column i azimuth -180 + 360 (i + 0.5) / W; row j from the top elevation
    // 90 - 180 (j + 0.5) / H, i.e. -90 + 180 y / H for gl_FragCoord.y counted from the bottom.
    float azimuth = radians(-180.0 + 360.0 * frag.x / viewport.x);
    float elevation = radians(-90.0 + 180.0 * frag.y / viewport.y);
    return vec3(cos(elevation) * sin(azimuth), sin(elevation), -cos(elevation) * cos(azimuth));
  }
  vec2 ndc = 2.0 * frag / viewport.xy - 1.0;
  return normalize(camera_forward.xyz + ndc.x * camera_right.xyz + ndc.y * camera_up.xyz);
}

void main() {
  vec3 d = ViewDirection(gl_FragCoord.xy);
  float d_dot_s = dot(d, sun_direction.xyz);
  ViewMarch march = MarchView(d, kNoLimit);
  vec3 radiance = march.inscatter * sun_irradiance.rgb;
  if (march.hits_ground) {
    // The ground point on the sphere: altitude 0, normal = radial direction.
    vec3 point = camera_from_center_km.xyz + march.t_end * d;
    vec3 up = normalize(point);
    float b_sun = dot(camera_from_center_km.xyz, sun_direction.xyz) + march.t_end * d_dot_s;
    radiance += march.transmittance * SurfaceRadiance(ground_albedo.rgb, 0.0, planet.x, b_sun, up, up);
  } else if (samples.w != 0 && d_dot_s >= sun_direction.w) {
    radiance += sun_irradiance.rgb * sun_irradiance.w * march.transmittance;
  }
  frag_color = SanitizedColor(radiance);
}
