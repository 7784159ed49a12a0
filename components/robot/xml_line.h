#pragma once
// Where an element sits in a URDF's XML, for the messages of the robot library's XML checks.

#include <string>

namespace tinyxml2 {
class XMLElement;
}  // namespace tinyxml2

namespace mindstep::robot {

/// "line <n>": the element's line in its document.
std::string line_of(const tinyxml2::XMLElement* e);

}  // namespace mindstep::robot
