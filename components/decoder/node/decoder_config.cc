#include "decoder/node/decoder_config.h"

namespace mindstep::decoder {

TrainerConfig node_trainer_defaults() {
  TrainerConfig t;
  t.labels.plus_texts = {"left", "T1"};
  t.labels.minus_texts = {"right", "T2"};
  return t;
}

void read_trainer_config(common::ConfigNode t, TrainerConfig& c) {
  common::load_fields(t, [&](auto* a) { Serialize(a, c); });
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(t.where() + e.what());
  }
}

DecoderNodeConfig read_decoder_config(common::ConfigNode& root, bool model_required) {
  DecoderNodeConfig c;
  common::ConfigNode d = root.child("decoder");
  common::load_fields(d, [&](auto* a) { c.Serialize(a); });
  if (c.model.empty() && c.mode == DecoderMode::Online && model_required) {
    throw common::ConfigError(d.where("model") + "online mode needs a trained model file");
  }
  // An input model is looked up next to the configuration file; an output model (calibration)
  // is written relative to the working directory, never into the deployment folder.
  if (c.mode == DecoderMode::Online) c.model = d.resolve_input(c.model);
  try {
    validate(c.online.hysteresis);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(d.child("hysteresis").where() + e.what());
  }
  try {
    validate(c.trainer);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(d.child("training").where() + e.what());
  }
  return c;
}

std::string decoder_config_keys() {
  return common::list_fields("decoder", [](auto* a) {
    DecoderNodeConfig c;
    c.Serialize(a);
  });
}

YAML::Node dump_decoder_config(const DecoderNodeConfig& config) {
  DecoderNodeConfig c = config;
  return common::dump_fields(
      [&](auto* a) { a->Section("decoder", "", [&](auto* s) { c.Serialize(s); }); });
}

}  // namespace mindstep::decoder
