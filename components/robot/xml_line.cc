#include "robot/xml_line.h"

#include <tinyxml2.h>

namespace mindstep::robot {

std::string line_of(const tinyxml2::XMLElement* e) {
  return "line " + std::to_string(e->GetLineNum());
}

}  // namespace mindstep::robot
