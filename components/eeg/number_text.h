#pragma once
// How the EEG library writes a number into an error message.

#include <string>

namespace mindstep::eeg {

/// `v` as an output stream writes it by default (6 significant digits: "0.25", "1e+12", "nan").
std::string number_text(double v);

}  // namespace mindstep::eeg
