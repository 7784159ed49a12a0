#include "decoder/node/decoder_run_summary.h"

#include <fstream>
#include <stdexcept>

namespace mindstep::decoder {

namespace {
void emit_calibration(YAML::Emitter& y, const CalibrationOutcome& c, std::uint64_t samples) {
  y << YAML::Key << "calibration" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "eeg_samples" << YAML::Value << samples;
  y << YAML::Key << "method" << YAML::Value << c.method;
  y << YAML::Key << "chosen" << YAML::Value << c.chosen;
  y << YAML::Key << "description" << YAML::Value << c.description;
  y << YAML::Key << "cross_validated" << YAML::Value << c.cross_validated;
  y << YAML::Key << "cv_auc" << YAML::Value << c.cv_auc;
  y << YAML::Key << "cv_accuracy" << YAML::Value << c.cv_accuracy;
  y << YAML::Key << "training_accuracy" << YAML::Value << c.training_accuracy;
  y << YAML::Key << "training_s" << YAML::Value << c.training_s;
  y << YAML::EndMap;
}

void emit_timing(YAML::Emitter& y, const DecoderTiming& t) {
  y << YAML::Key << "timing" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "input_samples" << YAML::Value << t.samples;
  y << YAML::Key << "buffering_us_per_sample" << YAML::Value << t.mean_buffering_us();
  y << YAML::Key << "steps_no_command" << YAML::Value << t.steps_no_command;
  y << YAML::Key << "classification_us_no_command" << YAML::Value
    << t.mean_classify_no_command_us();
  y << YAML::Key << "steps_command" << YAML::Value << t.steps_command;
  y << YAML::Key << "classification_us_command" << YAML::Value << t.mean_classify_command_us();
  y << YAML::EndMap;
}
}  // namespace

std::string summary_yaml(const DecoderRunSummary& s, const YAML::Node& config) {
  YAML::Emitter y;
  y.SetDoublePrecision(6);  // measurements: six significant digits, not the last bit
  y << YAML::BeginMap << YAML::Key << "decoder_run" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "clock" << YAML::Value << s.clock;
  y << YAML::Key << "mode" << YAML::Value << s.mode;
  y << YAML::Key << "outputs" << YAML::Value << s.outputs;
  y << YAML::Key << "commands_plus" << YAML::Value << s.commands_plus;
  y << YAML::Key << "commands_minus" << YAML::Value << s.commands_minus;
  y << YAML::Key << "outputs_not_ok" << YAML::Value << s.not_ok;
  y << YAML::Key << "outputs_no_input" << YAML::Value << s.no_input;
  y << YAML::Key << "outputs_write_failed" << YAML::Value << s.write_failed;
  y << YAML::Key << "rejected_chunks" << YAML::Value << s.rejected_chunks;
  if (!s.calibration.method.empty()) emit_calibration(y, s.calibration, s.calibration_samples);
  emit_timing(y, s.timing);
  y << YAML::EndMap;
  if (config && !config.IsNull()) y << YAML::Key << "config" << YAML::Value << config;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

void write_summary(const std::filesystem::path& file, const DecoderRunSummary& summary,
                   const YAML::Node& config) {
  const std::string text = summary_yaml(summary, config);
  std::ofstream f(file);
  f << text;
  f.close();
  if (!f) throw std::runtime_error(file.string() + ": cannot write the decoder run summary");
}

}  // namespace mindstep::decoder
