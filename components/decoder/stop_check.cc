#include "decoder/stop_check.h"

namespace mindstep::decoder {

void StopCheck::throw_stopped(const std::string& doing) {
  throw StopRequested("stopped on request while " + doing);
}

}  // namespace mindstep::decoder
