// mindstep-planner: the multi-contact planner process (paper §3). Online, it answers each
// PlanRequest with a ContactPlan (reliable, transient-local: a controller started later still
// gets it) and writes the plan to planner.output_file. Offline, `mindstep-planner plan --scene
// S.yaml -o plan.yaml` plans the scene's own goal without DDS, so users and tests plan headless.
// Exit codes: those of runtime::run_component; `plan` also returns 1 when the goal was not
// reached (the best partial plan is written all the same).

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>

#include "common/clock.h"
#include "mindstep/msg/ContactPlanPubSubTypes.h"
#include "plan/contact_plan.h"
#include "planner/contact_planner.h"
#include "planner/node/plan_message.h"
#include "planner/node/planner_node_config.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/reader.h"
#include "runtime/shutdown.h"
#include "runtime/writer.h"

using namespace mindstep;

namespace {

void write_plan(const plans::ContactPlan& plan, const std::filesystem::path& file,
                const std::string& scene_file) {
  plans::save_contact_plan(plan, file,
                           "Planned by mindstep-planner for scene '" + plan.scene + "' (" +
                               scene_file + "); format: models/plans/README.md.\n" + plan.report);
}

int plan_offline(const planner::PlannerNodeConfig& cfg, const std::filesystem::path& scene_file,
                 const std::filesystem::path& output, const std::string& plan_id) {
  const auto model = robot::load_robot(cfg.robot);
  const auto scene = robot::load_scene(scene_file, model);
  if (scene.goal_contacts.empty()) {
    throw common::ConfigError(scene_file.string() + ": the scene names no goal (key 'goal')");
  }
  const planner::ContactPlanner planner(model, scene, cfg.search);
  const planner::PlanningResult r = planner.plan(plan_id.empty() ? scene.name : plan_id);
  plans::validate_contact_plan(r.plan, model, scene, "planned '" + r.plan.plan_id + "'");
  write_plan(r.plan, output, scene_file.string());
  std::printf("%s: %s\n", output.c_str(), r.plan.report.c_str());
  for (std::size_t i = 0; i < r.plan.states.size(); ++i) {
    const auto& s = r.plan.states[i];
    std::printf("  %zu %-7s %-10s com [%.3f %.3f %.3f]\n", i, plans::transition_name(s.transition),
                s.moved_surface.c_str(), s.com.x(), s.com.y(), s.com.z());
  }
  return r.plan.complete ? 0 : 1;
}

/// One scene loaded per name, kept with its planner (the posture generator builds its kinematic
/// tree and FCL geometry once).
struct SceneEntry {
  robot::Scene scene;
  std::unique_ptr<planner::ContactPlanner> planner;
};

int run_online(runtime::ComponentContext& ctx, const planner::PlannerNodeConfig& cfg) {
  const auto model = robot::load_robot(cfg.robot);
  std::map<std::string, std::unique_ptr<SceneEntry>> scenes;

  runtime::Participant participant(ctx.dds, "planner");
  runtime::HeartbeatPublisher heartbeat(participant, "planner", ctx.health);
  runtime::Writer<msg::ContactPlanPubSubType> plan_writer(participant,
                                                          runtime::topics::kContactPlan);
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<msg::PlanRequest> pending;
  runtime::Reader<msg::PlanRequestPubSubType> request_reader(
      participant, runtime::topics::kPlanRequest,
      {[&](const msg::PlanRequest& r, const auto&) {
         std::lock_guard lock(mutex);
         pending.push_back(r);
         cv.notify_all();
       },
       {},
       {}});
  ctx.health.set_state(runtime::ComponentState::Running);
  spdlog::info("planner ready: robot {}, scenes from {}", model.name, cfg.scenes_dir.string());

  while (!runtime::Shutdown::requested()) {
    msg::PlanRequest request;
    {
      std::unique_lock lock(mutex);
      cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return !pending.empty(); });
      if (pending.empty()) continue;
      request = pending.front();
      pending.pop_front();
    }
    ctx.health.add_in();
    const std::string id = request.request_id().to_string();
    const std::string scene_name = request.scene().to_string();
    plans::ContactPlan plan;
    plan.plan_id = id;
    plan.robot = model.name;
    plan.scene = scene_name;
    plan.joint_names = model.actuated_joints;
    try {
      auto& entry = scenes[scene_name];
      if (!entry) {
        // Scene names are plain file stems: no path may escape the scenes folder.
        if (scene_name.empty() || scene_name.find_first_of("/\\") != std::string::npos ||
            scene_name.front() == '.') {
          throw std::invalid_argument("scene '" + scene_name + "' is not a scene name");
        }
        const auto file = cfg.scenes_dir / (scene_name + ".yaml");
        if (!std::filesystem::exists(file)) {
          throw std::invalid_argument("unknown scene '" + scene_name + "' (no " + file.string() +
                                      ")");
        }
        auto e = std::make_unique<SceneEntry>();
        e->scene = robot::load_scene(file, model);
        e->planner = std::make_unique<planner::ContactPlanner>(model, e->scene, cfg.search);
        entry = std::move(e);
      }
      const planner::ContactPlanner& p = *entry->planner;
      planner::ContactState initial = p.scene_initial_state();
      planner::Posture posture = p.scene_posture();
      if (!request.use_scene_initial_state()) {
        initial = planner::state_from_message(request.initial_contacts());
        // Start the posture generator from the scene's posture; the first state is solved.
      }
      const planner::ContactState goal = request.goal_contacts().empty()
                                             ? p.scene_goal()
                                             : planner::state_from_message(request.goal_contacts());
      spdlog::info("request '{}': scene {}, {} goal contacts", id, scene_name,
                   goal.contacts.size());
      plan = p.plan(initial, posture, goal, id).plan;
    } catch (const std::exception& e) {
      // An invalid request gets an empty, incomplete plan whose report says why.
      plan.states.clear();
      plan.complete = false;
      plan.report = std::string("invalid request: ") + e.what();
      spdlog::error("request '{}': {}", id, plan.report);
    }
    spdlog::info("plan '{}': {}", id, plan.report);
    // The file first: whoever receives the plan may look for it.
    if (!cfg.output_file.empty() && !plan.states.empty()) {
      write_plan(plan, cfg.output_file, scene_name);
    }
    msg::ContactPlan m = planner::to_message(plan, common::wall_time_ns());
    if (!plan_writer.write(m)) {
      spdlog::error("plan '{}': the writer refused the sample", id);
    } else {
      ctx.health.add_out();
      plan_writer.wait_for_acknowledgments(cfg.ack_timeout_s);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  struct Offline {
    std::string scene;
    std::string output;
    std::string plan_id;
    CLI::App* plan = nullptr;
  };
  auto off = std::make_shared<Offline>();
  runtime::ComponentMain main{
      "planner",
      "Multi-contact planner (paper section 3): answers PlanRequest with ContactPlan; "
      "'plan' plans a scene's goal offline",
      [off](CLI::App& app) {
        off->plan =
            app.add_subcommand("plan", "plan the scene's goal without DDS and write the plan");
        off->plan->fallthrough();
        off->plan->add_option("--scene", off->scene, "scene file (with a goal)")
            ->required()
            ->check(CLI::ExistingFile);
        off->plan->add_option("-o,--output", off->output, "plan file to write")->required();
        off->plan->add_option("--plan-id", off->plan_id,
                              "plan identifier (default: the scene name)");
      },
      [off](runtime::ComponentContext& ctx) {
        const auto cfg = planner::read_planner_node_config(ctx.config);
        ctx.config.finish();
        if (*off->plan) return plan_offline(cfg, off->scene, off->output, off->plan_id);
        return run_online(ctx, cfg);
      }};
  main.config_keys = planner::planner_node_config_keys;
  main.effective_config = [](common::ConfigNode& root) {
    return planner::dump_planner_node_config(planner::read_planner_node_config(root));
  };
  return runtime::run_component(main, argc, argv);
}
