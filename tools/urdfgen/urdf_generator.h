#pragma once
// Generates the project's HRP-2-class URDF from its parameter file (models/hrp2/hrp2_params.yaml).
// Each link is one primitive (box, cylinder or sphere) used at once as visual, collision and mass
// shape: the link's centre of mass is the primitive's centre and its inertia the solid-primitive
// formula, so the model stays physically consistent by construction.

#include <filesystem>
#include <string>

namespace mindstep::urdfgen {

/// Reads the parameter file (strict: unknown keys, missing fields, non-positive masses, a mass
/// sum different from total_mass, unknown parents, bad limits are errors naming the file and the
/// element) and returns the URDF document. The output is deterministic (shortest round-trip
/// formatting of every number), so the committed URDF can be compared byte for byte.
std::string generate_urdf(const std::filesystem::path& params_yaml);

}  // namespace mindstep::urdfgen
