#pragma once
// Configuration of the mindstep-scripted-decoder process (YAML section "scripted_decoder"), read
// strictly: an unknown key or a bad value is a ConfigError naming the file, the key (with the
// rule's index) and the value.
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
#include <string>

#include "common/config.h"
#include "scripted_decoder/command_script.h"

namespace mindstep::scripted_decoder {

struct ScriptedDecoderConfig {
  std::string decoder_id = "decoder";
  std::string controller_id = "controller";
  std::vector<CommandRule> rules;
  /// After the controller first reports FSM_DONE, keep publishing this long (wall clock, s)
  /// before exiting, so the controller's last ticks still see a live decoder.
  double done_grace_s = 1.0;
  /// Exit 0 after this long (wall clock, s) whatever the controller does; 0: no limit.
  double max_duration_s = 0.0;
  /// Written at exit (key: value lines); an output, so relative to the working directory.
  std::filesystem::path summary_file;
};

/// Reads and checks the "scripted_decoder" section.
ScriptedDecoderConfig read_scripted_decoder_config(common::ConfigNode& root);

}  // namespace mindstep::scripted_decoder
