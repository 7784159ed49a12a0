// mindstep_urdfgen: writes the HRP-2-class URDF from its parameter file.
//   mindstep_urdfgen --params models/hrp2/hrp2_params.yaml --output models/hrp2/hrp2.urdf

#include <CLI/CLI.hpp>
#include <exception>
#include <fstream>
#include <iostream>

#include "urdfgen/urdf_generator.h"

int main(int argc, char** argv) {
  CLI::App app{"Generate the HRP-2-class URDF from its parameter file"};
  std::string params;
  std::string output;
  app.add_option("--params", params, "parameter file (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--output", output, "URDF file to write")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string urdf = mindstep::urdfgen::generate_urdf(params);
    std::ofstream out(output, std::ios::binary | std::ios::trunc);
    if (!out) {
      std::cerr << "mindstep_urdfgen: " << output << ": cannot open for writing\n";
      return 1;
    }
    out << urdf;
    out.close();
    if (!out) {
      std::cerr << "mindstep_urdfgen: " << output << ": write failed\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "mindstep_urdfgen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
