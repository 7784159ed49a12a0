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
#include <new>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/exit_code.h"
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
      throw mindstep::common::UsageError(option + " '" + text + "': '" + field +
                                         "' is not a number");
    }
    values.push_back(v);
  }
  if (values.size() != count) {
    throw mindstep::common::UsageError(option + " '" + text + "': expected " +
                                       std::to_string(count) + " comma-separated numbers, got " +
                                       std::to_string(values.size()));
  }
  return values;
}

Eigen::Vector3d parse_vector3(const std::string& option, const std::string& text) {
  const std::vector<double> v = parse_numbers(option, text, 3);
  return {v[0], v[1], v[2]};
}

struct Args {
  std::string robot_file, scene_file, out_file, posture, state_file, run_file, out_dir, eye, target;
  std::vector<std::string> markers, lines;
  int width = 800, height = 600, every = 1, supersample = 2;
  double fov = 40.0, marker_radius = 0.03;
  bool no_grid = false;
};

void add_options(CLI::App& app, Args& a) {
  app.add_option("--robot", a.robot_file, "robot manifest (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--scene", a.scene_file, "scene file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", a.out_file, "PNG to write (single-frame mode)");
  auto* posture_opt = app.add_option(
      "--posture", a.posture, "named posture: half_sitting or zero (base pose from the scene)");
  app.add_option("--state", a.state_file, "state file (YAML: base_pose, posture, joints)")
      ->check(CLI::ExistingFile)
      ->excludes(posture_opt);
  auto* run_opt = app.add_option("--run", a.run_file,
                                 "recorded run (CSV: t, base xyz, quaternion wxyz, joints)")
                      ->check(CLI::ExistingFile);
  app.add_option("--out-dir", a.out_dir, "directory for frame_NNNN.png (frames mode)")
      ->needs(run_opt);
  app.add_option("--every", a.every, "frames mode: render every N-th row")
      ->check(CLI::PositiveNumber);
  app.add_option("--width", a.width, "image width, pixels")->check(CLI::Range(1, 16384));
  app.add_option("--height", a.height, "image height, pixels")->check(CLI::Range(1, 16384));
  app.add_option("--fov", a.fov, "vertical field of view, degrees")->check(CLI::Range(1.0, 170.0));
  app.add_option("--eye", a.eye,
                 "camera position x,y,z (m, world); default frames robot and scene");
  app.add_option("--target", a.target, "point at the image centre x,y,z (m, world)");
  app.add_option("--marker", a.markers, "sphere marker at x,y,z (m, world); repeatable");
  app.add_option("--marker-radius", a.marker_radius, "marker sphere radius, m")
      ->check(CLI::PositiveNumber);
  app.add_option("--line", a.lines, "line marker x1,y1,z1,x2,y2,z2 (m, world); repeatable");
  app.add_option("--supersample", a.supersample, "anti-aliasing factor 1..4")
      ->check(CLI::Range(1, 4));
  app.add_flag("--no-grid", a.no_grid, "do not draw the ground grid");
}

struct Request {
  mindstep::render::RenderOptions options;
  std::optional<Eigen::Vector3d> eye, target;  ///< the camera's, when given
};

// Everything read from the command line's values alone, so that a malformed one is reported as a
// command-line mistake (exit 3) before any file is read.
Request parse_request(const Args& a) {
  if (a.run_file.empty() == a.out_file.empty()) {
    throw mindstep::common::UsageError(
        "give either --out (one frame) or --run with --out-dir (frames)");
  }
  if (!a.run_file.empty() && a.out_dir.empty()) {
    throw mindstep::common::UsageError("--run needs --out-dir");
  }
  Request r;
  mindstep::render::RenderOptions& options = r.options;
  options.width = a.width;
  options.height = a.height;
  options.fov_y_deg = a.fov;
  options.supersample = a.supersample;
  options.grid.enabled = !a.no_grid;
  for (const std::string& m : a.markers) {
    options.spheres.push_back({parse_vector3("--marker", m), a.marker_radius, {0.9, 0.1, 0.1}});
  }
  for (const std::string& l : a.lines) {
    const std::vector<double> v = parse_numbers("--line", l, 6);
    mindstep::render::LineMarker line;
    line.a = {v[0], v[1], v[2]};
    line.b = {v[3], v[4], v[5]};
    options.lines.push_back(line);
  }
  if (!a.eye.empty()) r.eye = parse_vector3("--eye", a.eye);
  if (!a.target.empty()) r.target = parse_vector3("--target", a.target);
  return r;
}

std::vector<RobotState> load_states(const Args& a, const mindstep::robot::RobotModel& robot,
                                    const mindstep::robot::Scene& scene,
                                    const mindstep::render::SceneRenderer& renderer) {
  if (!a.run_file.empty()) return mindstep::render::load_run_csv(a.run_file, robot);
  RobotState state = mindstep::render::initial_state(scene, renderer.tree());
  if (!a.posture.empty())
    state.q = mindstep::render::named_posture(a.posture, robot, renderer.tree());
  if (!a.state_file.empty())
    state = mindstep::render::load_state_yaml(a.state_file, robot, renderer.tree(), state);
  return {state};
}

void render_frames(const Args& a, const mindstep::render::SceneRenderer& renderer,
                   const std::vector<RobotState>& states, Request request) {
  mindstep::render::RenderOptions& options = request.options;
  // One camera for all frames (framed on the first), so a sequence does not jitter.
  mindstep::render::CameraConfig camera =
      renderer.default_camera(states.front().base_pose, states.front().q, a.width, a.height, a.fov);
  if (request.eye) camera.eye = *request.eye;
  if (request.target) camera.target = *request.target;
  if (request.eye || request.target) {
    camera.near = std::max(1e-3, 0.01 * (camera.target - camera.eye).norm());
  }
  options.camera = camera;

  if (a.run_file.empty()) {
    mindstep::render::write_png(
        a.out_file, renderer.render(states.front().base_pose, states.front().q, options));
    return;
  }
  std::filesystem::create_directories(a.out_dir);
  int frame = 0;
  for (std::size_t row = 0; row < states.size(); row += static_cast<std::size_t>(a.every)) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", frame++);
    mindstep::render::write_png(std::filesystem::path(a.out_dir) / name,
                                renderer.render(states[row].base_pose, states[row].q, options));
  }
  std::cout << "mindstep-render: wrote " << frame << " frames to " << a.out_dir << "\n";
}

}  // namespace

// Exit codes as every mindstep program (common/exit_code.h): 3 for the command line, 2 for a
// model, scene, state or run file that cannot be used, 1 when rendering or writing fails.
int main(int argc, char** argv) {
  namespace common = mindstep::common;
  CLI::App app{"Render the robot in its scene to PNG (headless software rasterizer)"};
  Args args;
  add_options(app, args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return common::usage_exit_code(app.exit(e));
  }
  Request request;
  try {
    request = parse_request(args);
  } catch (const std::exception& e) {
    std::cerr << "mindstep-render: " << e.what() << "\n";
    return common::kExitUsage;
  }
  std::optional<mindstep::robot::RobotModel> robot;
  std::optional<mindstep::robot::Scene> scene;
  std::optional<mindstep::render::SceneRenderer> renderer;
  std::vector<RobotState> states;
  try {
    robot = mindstep::robot::load_robot(args.robot_file);
    scene = mindstep::robot::load_scene(args.scene_file, *robot);
    renderer.emplace(*robot, *scene);
    states = load_states(args, *robot, *scene, *renderer);
  } catch (const std::bad_alloc&) {
    std::cerr << "mindstep-render: out of memory while loading the inputs\n";
    return common::kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "mindstep-render: " << e.what() << "\n";
    return common::kExitBadInput;
  }
  if (renderer->skipped_mesh_shapes() > 0) {
    std::cerr << "mindstep-render: warning: " << renderer->skipped_mesh_shapes()
              << " mesh collision shapes are not drawn (no mesh loader)\n";
  }
  try {
    render_frames(args, *renderer, states, std::move(request));
  } catch (const std::exception& e) {
    std::cerr << "mindstep-render: " << e.what() << "\n";
    return common::kExitRuntime;
  }
  return common::kExitOk;
}
