// mindstep-render: headless PNG rendering of the robot in its scene, from the model and scene
// files.
//   mindstep-render --robot models/hrp2/robot.yaml --scene models/scenes/stair.yaml --out frame.png
//                   [--posture half_sitting | --state state.yaml] [--width 800 --height 600]
//                   [--eye x,y,z --target x,y,z] [--marker x,y,z]... [--line x,y,z,x,y,z]...
//   mindstep-render --robot ... --scene ... --run run.csv --out-dir frames [--every 10]
//     writes frames/frame_0000.png, frame_0001.png, ... for every N-th row of the run.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/png_io.h"
#include "render/robot_state_io.h"
#include "render/scene_renderer.h"

namespace {

using mindstep::render::RobotState;

std::vector<double> parse_numbers(const std::string& option, const std::string& text,
                                  std::size_t count) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string field;
  while (std::getline(in, field, ',')) {
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0' || !std::isfinite(v)) {
      throw std::invalid_argument(option + " '" + text + "': '" + field + "' is not a number");
    }
    values.push_back(v);
  }
  if (values.size() != count) {
    throw std::invalid_argument(option + " '" + text + "': expected " + std::to_string(count) +
                                " comma-separated numbers, got " + std::to_string(values.size()));
  }
  return values;
}

Eigen::Vector3d parse_vector3(const std::string& option, const std::string& text) {
  const std::vector<double> v = parse_numbers(option, text, 3);
  return {v[0], v[1], v[2]};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render the robot in its scene to PNG (headless software rasterizer)"};
  std::string robot_file, scene_file, out_file, posture, state_file, run_file, out_dir, eye, target;
  std::vector<std::string> markers, lines;
  int width = 800, height = 600, every = 1, supersample = 2;
  double fov = 40.0, marker_radius = 0.03;
  bool no_grid = false;
  app.add_option("--robot", robot_file, "robot manifest (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--scene", scene_file, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_file, "PNG to write (single-frame mode)");
  auto* posture_opt = app.add_option(
      "--posture", posture, "named posture: half_sitting or zero (base pose from the scene)");
  app.add_option("--state", state_file, "state file (YAML: base_pose, posture, joints)")
      ->check(CLI::ExistingFile)
      ->excludes(posture_opt);
  auto* run_opt =
      app.add_option("--run", run_file, "recorded run (CSV: t, base xyz, quaternion wxyz, joints)")
          ->check(CLI::ExistingFile);
  app.add_option("--out-dir", out_dir, "directory for frame_NNNN.png (frames mode)")
      ->needs(run_opt);
  app.add_option("--every", every, "frames mode: render every N-th row")
      ->check(CLI::PositiveNumber);
  app.add_option("--width", width, "image width, pixels")->check(CLI::Range(1, 16384));
  app.add_option("--height", height, "image height, pixels")->check(CLI::Range(1, 16384));
  app.add_option("--fov", fov, "vertical field of view, degrees")->check(CLI::Range(1.0, 170.0));
  app.add_option("--eye", eye, "camera position x,y,z (m, world); default frames robot and scene");
  app.add_option("--target", target, "point at the image centre x,y,z (m, world)");
  app.add_option("--marker", markers, "sphere marker at x,y,z (m, world); repeatable");
  app.add_option("--marker-radius", marker_radius, "marker sphere radius, m")
      ->check(CLI::PositiveNumber);
  app.add_option("--line", lines, "line marker x1,y1,z1,x2,y2,z2 (m, world); repeatable");
  app.add_option("--supersample", supersample, "anti-aliasing factor 1..4")
      ->check(CLI::Range(1, 4));
  app.add_flag("--no-grid", no_grid, "do not draw the ground grid");
  CLI11_PARSE(app, argc, argv);

  try {
    if (run_file.empty() == out_file.empty()) {
      throw std::invalid_argument("give either --out (one frame) or --run with --out-dir (frames)");
    }
    if (!run_file.empty() && out_dir.empty()) throw std::invalid_argument("--run needs --out-dir");
    const mindstep::robot::RobotModel robot = mindstep::robot::load_robot(robot_file);
    const mindstep::robot::Scene scene = mindstep::robot::load_scene(scene_file, robot);
    const mindstep::render::SceneRenderer renderer(robot, scene);
    if (renderer.skipped_mesh_shapes() > 0) {
      std::cerr << "mindstep-render: warning: " << renderer.skipped_mesh_shapes()
                << " mesh collision shapes are not drawn (no mesh loader)\n";
    }

    std::vector<RobotState> states;
    if (!run_file.empty()) {
      states = mindstep::render::load_run_csv(run_file, robot);
    } else {
      RobotState state = mindstep::render::initial_state(scene, renderer.tree());
      if (!posture.empty())
        state.q = mindstep::render::named_posture(posture, robot, renderer.tree());
      if (!state_file.empty())
        state = mindstep::render::load_state_yaml(state_file, robot, renderer.tree(), state);
      states.push_back(state);
    }

    mindstep::render::RenderOptions options;
    options.width = width;
    options.height = height;
    options.fov_y_deg = fov;
    options.supersample = supersample;
    options.grid.enabled = !no_grid;
    for (const std::string& m : markers) {
      options.spheres.push_back({parse_vector3("--marker", m), marker_radius, {0.9, 0.1, 0.1}});
    }
    for (const std::string& l : lines) {
      const std::vector<double> v = parse_numbers("--line", l, 6);
      mindstep::render::LineMarker line;
      line.a = {v[0], v[1], v[2]};
      line.b = {v[3], v[4], v[5]};
      options.lines.push_back(line);
    }
    // One camera for all frames (framed on the first), so a sequence does not jitter.
    mindstep::render::CameraConfig camera =
        renderer.default_camera(states.front().base_pose, states.front().q, width, height, fov);
    if (!eye.empty()) camera.eye = parse_vector3("--eye", eye);
    if (!target.empty()) camera.target = parse_vector3("--target", target);
    if (!eye.empty() || !target.empty()) {
      camera.near = std::max(1e-3, 0.01 * (camera.target - camera.eye).norm());
    }
    options.camera = camera;

    if (run_file.empty()) {
      mindstep::render::write_png(
          out_file, renderer.render(states.front().base_pose, states.front().q, options));
      return 0;
    }
    std::filesystem::create_directories(out_dir);
    int frame = 0;
    for (std::size_t row = 0; row < states.size(); row += static_cast<std::size_t>(every)) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", frame++);
      mindstep::render::write_png(std::filesystem::path(out_dir) / name,
                                  renderer.render(states[row].base_pose, states[row].q, options));
    }
    std::cout << "mindstep-render: wrote " << frame << " frames to " << out_dir << "\n";
  } catch (const std::exception& e) {
    std::cerr << "mindstep-render: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
