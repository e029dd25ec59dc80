# sky::renderer — the passes (terrain, sky raymarch with the shaded ground, tone map) and their timers. core + gl
# only: no presets, files, UI or GLFW.
add_library(sky_renderer
  expected_radiance.cpp
  render_size.cpp
  sampler_binding.cpp
  silhouette_band.cpp
  sky_params.cpp
  sky_renderer.cpp
  terrain_mesh_buffers.cpp
)
add_library(sky::renderer ALIAS sky_renderer)
target_include_directories(sky_renderer PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_renderer PUBLIC sky::core sky::gl)
