# sky::gl — move-only RAII wrappers of GL objects, shader program building and caching, uniform blocks, GPU
# timers, readback and the headless EGL context. GL only: libepoxy dispatches GL and EGL; no ImGui, GLFW, JSON.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)

# The .glsl files of resources/shaders, embedded so the binary runs from any directory.
file(GLOB sky_shader_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/shaders/*.glsl")
sky_embed_files(TARGET sky_shaders NAMESPACE sky::gl FUNCTION EmbeddedShaderFiles
                BASE "${PROJECT_SOURCE_DIR}/resources/shaders" FILES ${sky_shader_files})

add_library(sky_gl
  buffer.cpp
  embedded_shaders.cpp
  framebuffer.cpp
  gl.cpp
  gpu_timer.cpp
  headless_context.cpp
  program.cpp
  program_cache.cpp
  query.cpp
  readback.cpp
  texture.cpp
  vertex_array.cpp
)
add_library(sky::gl ALIAS sky_gl)
target_include_directories(sky_gl PUBLIC "${PROJECT_SOURCE_DIR}")
# EGL is linked as well as dlopened by epoxy, so it is loaded before epoxy looks for it.
target_link_libraries(sky_gl PUBLIC PkgConfig::EPOXY PRIVATE PkgConfig::EGL sky_shaders)
