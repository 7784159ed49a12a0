// Rendering cost of the stair scene with the half-sitting robot (real model and scene files).
// Run from the repository root, or set MINDSTEP_SOURCE_DIR to it.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "render/robot_state_io.h"
#include "render/scene_renderer.h"

namespace {

std::filesystem::path source_dir() {
  const char* env = std::getenv("MINDSTEP_SOURCE_DIR");
  return env ? std::filesystem::path(env) : std::filesystem::current_path();
}

struct Fixture {
  mindstep::robot::RobotModel robot =
      mindstep::robot::load_robot(source_dir() / "models/hrp2/robot.yaml");
  mindstep::robot::Scene scene =
      mindstep::robot::load_scene(source_dir() / "models/scenes/stair.yaml", robot);
  mindstep::render::SceneRenderer renderer{robot, scene};
  mindstep::render::RobotState state = mindstep::render::initial_state(scene, renderer.tree());
};

void BM_RobotMesh(benchmark::State& bench) {
  Fixture f;
  mindstep::render::TriangleMesh mesh;
  for (auto _ : bench) {
    f.renderer.robot_mesh(f.state.base_pose, f.state.q, mesh);
    benchmark::DoNotOptimize(mesh.size());
  }
}
BENCHMARK(BM_RobotMesh)->Unit(benchmark::kMicrosecond);

// Arg: supersampling factor of an 800 x 600 frame.
void BM_RenderFrame(benchmark::State& bench) {
  Fixture f;
  mindstep::render::RenderOptions options;
  options.supersample = static_cast<int>(bench.range(0));
  options.camera = f.renderer.default_camera(f.state.base_pose, f.state.q, 800, 600, 40.0);
  for (auto _ : bench) {
    const mindstep::render::Image image = f.renderer.render(f.state.base_pose, f.state.q, options);
    benchmark::DoNotOptimize(image.data().data());
  }
}
BENCHMARK(BM_RenderFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
