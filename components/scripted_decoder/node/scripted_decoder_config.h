#pragma once
// Configuration of the mindstep-scripted-decoder process (YAML section "scripted_decoder"), read
// strictly: an unknown key or a bad value is a ConfigError naming the file, the key (with the
// rule's index) and the value. The fields are declared once, in the Serialize functions below.
//
//   scripted_decoder:
//     decoder_id: decoder          # key of the DecoderOutput samples
//     controller_id: controller    # whose ControllerStatus drives the rules
//     rules:
//       - {on: stall, command: +1, count: 32}   # after each new stall report: 32 "up", 1 per tick
//       - {on: move, command: -1, count: 4}     # at the start of each "Move contact link"
//       - {at_s: 5.0, command: +1, count: 8}    # once, from robot time 5 s on
//     done_grace_s: 1.0            # after FSM_DONE: keep publishing this long, then exit 0
//     max_duration_s: 0            # wall clock, s; 0: no limit
//     summary_file: ""             # written at exit: ticks, commands sent, bursts

#include <filesystem>
#include <optional>
#include <string>

#include "common/config.h"
#include "common/config_archive.h"
#include "scripted_decoder/command_script.h"

namespace mindstep::scripted_decoder {

inline const common::Choices<Trigger> kEventTriggers{
    {{"stall", Trigger::kOnStall}, {"move", Trigger::kOnMove}}};

/// One rule as written: exactly one of `on` (an event) and `at_s` (a robot time).
struct RuleSpec {
  std::optional<Trigger> on;
  std::optional<double> at_s;
  int command = 0;
  int count = 1;

  template <class Archive>
  void Serialize(Archive* a) {
    using common::Range;
    a->Visit(MINDSTEP_NVP(on), "event that fires the rule (or at_s)", kEventTriggers);
    a->Visit(MINDSTEP_NVP(at_s), "robot time that fires the rule once, s (or on)",
             Range::at_least(0).expect("a robot time >= 0 s"));
    a->Visit(MINDSTEP_NVP(command), "c_t queued: -1, 0 (a pause) or +1", common::Required{},
             Range::between(-1, 1).expect("-1, 0 or +1"));
    a->Visit(MINDSTEP_NVP(count), "commands queued, one per tick", common::Required{},
             Range::at_least(1));
  }
};

struct ScriptedDecoderConfig {
  std::string decoder_id = "decoder";
  std::string controller_id = "controller";
  std::vector<CommandRule> rules;
  /// The rules as written (what rules is made from; the dump shows these).
  std::vector<RuleSpec> rule_specs;
  /// After the controller first reports FSM_DONE, keep publishing this long (wall clock, s)
  /// before exiting, so the controller's last ticks still see a live decoder.
  double done_grace_s = 1.0;
  /// Exit 0 after this long (wall clock, s) whatever the controller does; 0: no limit.
  double max_duration_s = 0.0;
  /// Written at exit (key: value lines); an output, so relative to the working directory.
  std::filesystem::path summary_file;

  template <class Archive>
  void Serialize(Archive* a) {
    using common::Range;
    a->Visit(MINDSTEP_NVP(decoder_id), "key of the DecoderOutput samples");
    a->Visit(MINDSTEP_NVP(controller_id), "whose ControllerStatus drives the rules");
    a->Visit("rules", &rule_specs, "command rules");
    a->Visit(MINDSTEP_NVP(done_grace_s), "after FSM_DONE keep publishing this long, s (wall clock)",
             Range::at_least(0));
    a->Visit(MINDSTEP_NVP(max_duration_s), "exit 0 after this long, s (wall clock); 0: no limit",
             Range::at_least(0).expect(">= 0 (0: no limit)"));
    a->Visit(MINDSTEP_NVP(summary_file), "written at exit (working directory); empty: none");
  }
};

/// Reads and checks the "scripted_decoder" section.
ScriptedDecoderConfig read_scripted_decoder_config(common::ConfigNode& root);

/// Every key of the `scripted_decoder:` section with its default and doc string (for --help).
std::string scripted_decoder_config_keys();

/// The effective `scripted_decoder:` section as YAML, `{scripted_decoder: {...}}`.
YAML::Node dump_scripted_decoder_config(const ScriptedDecoderConfig& config);

}  // namespace mindstep::scripted_decoder
