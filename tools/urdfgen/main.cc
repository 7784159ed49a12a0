// mindstep_urdfgen: writes the HRP-2-class URDF from its parameter file.
//   mindstep_urdfgen --params models/hrp2/hrp2_params.yaml --output models/hrp2/hrp2.urdf

#include <CLI/CLI.hpp>
#include <exception>
#include <fstream>
#include <iostream>

#include "common/exit_code.h"
#include "urdfgen/urdf_generator.h"

int main(int argc, char** argv) {
  CLI::App app{"Generate the HRP-2-class URDF from its parameter file"};
  std::string params;
  std::string output;
  app.add_option("--params", params, "parameter file (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--output", output, "URDF file to write")->required();
  namespace common = mindstep::common;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return common::usage_exit_code(app.exit(e));
  }
  std::string urdf;
  try {
    urdf = mindstep::urdfgen::generate_urdf(params);
  } catch (const std::exception& e) {
    // The parameter file is the only input: whatever it lacks or gets wrong is bad input.
    std::cerr << "mindstep_urdfgen: " << e.what() << "\n";
    return common::kExitBadInput;
  }
  std::ofstream out(output, std::ios::binary | std::ios::trunc);
  if (!out) {
    std::cerr << "mindstep_urdfgen: " << output << ": cannot open for writing\n";
    return common::kExitRuntime;
  }
  out << urdf;
  out.close();
  if (!out) {
    std::cerr << "mindstep_urdfgen: " << output << ": write failed\n";
    return common::kExitRuntime;
  }
  return common::kExitOk;
}
