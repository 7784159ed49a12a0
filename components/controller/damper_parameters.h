#pragma once
// The parameters every velocity damper of the whole-body QP shares (paper §5, after Faverjon and
// Tournassoud 1987): influence distance d_i, safety distance d_s, gain ξ and the clip on the
// acceleration a row may demand.

namespace mindstep::controller {

/// Throws std::invalid_argument "<config>.<field> = <value>: expected ..." unless
/// 0 ≤ d_s < d_i, ξ > 0 and max_acceleration > 0, all finite.
void validate_damper_parameters(const char* config, double influence_distance,
                                double safety_distance, double gain, double max_acceleration);

}  // namespace mindstep::controller
