#include "eeg/number_text.h"

#include <sstream>

namespace mindstep::eeg {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace mindstep::eeg
