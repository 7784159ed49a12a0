# Headless software renderer of the robot in its scene (PNG output, no OpenGL, no display).
# Needs the robot library; skipped when it is not configured (MINDSTEP_ONLY without "robot").
if(NOT TARGET mindstep_robot)
  return()
endif()
find_package(PNG REQUIRED)

add_library(mindstep_render STATIC
  triangle_mesh.cc
  camera.cc
  image.cc
  rasterizer.cc
  png_io.cc
  scene_renderer.cc
  robot_state_io.cc)
target_include_directories(mindstep_render PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(mindstep_render PUBLIC mindstep_robot Eigen3::Eigen PRIVATE PNG::PNG mindstep_options)

add_executable(mindstep-render main.cc)
target_link_libraries(mindstep-render PRIVATE mindstep_render CLI11::CLI11 mindstep_options)

# tests/CMakeLists.txt only adds component folders, so the renderer registers its own tests.
if(MINDSTEP_BUILD_TESTS)
  set(render_tests ${PROJECT_SOURCE_DIR}/tests/render)
  mindstep_add_test(render_triangle_mesh_test SOURCES ${render_tests}/triangle_mesh_test.cc
                    LIBS mindstep_render TIMEOUT 60)
  mindstep_add_test(render_rasterizer_test SOURCES ${render_tests}/rasterizer_test.cc
                    LIBS mindstep_render TIMEOUT 60)
  mindstep_add_test(render_png_io_test SOURCES ${render_tests}/png_io_test.cc
                    LIBS mindstep_render PNG::PNG TIMEOUT 60)
  mindstep_add_test(render_scene_renderer_test SOURCES ${render_tests}/scene_renderer_test.cc
                    LIBS mindstep_render TIMEOUT 120)
  mindstep_add_test(render_robot_state_io_test SOURCES ${render_tests}/robot_state_io_test.cc
                    LIBS mindstep_render TIMEOUT 60)
endif()

mindstep_add_benchmark(render_benchmark SOURCES render_benchmark.cc LIBS mindstep_render)
