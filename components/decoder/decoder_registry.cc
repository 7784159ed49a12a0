#include "decoder/decoder_registry.h"

#include <stdexcept>

#include "decoder/csp_lda.h"
#include "decoder/mdm.h"
#include "decoder/model_selection.h"
#include "decoder/spectral_lr.h"
#include "decoder/tangent_space_lr.h"

namespace mindstep::decoder {
namespace {

std::unique_ptr<TrialClassifier> spectral(SpectralFeatures f) {
  SpectralLrConfig c;
  c.features = f;
  return std::make_unique<SpectralLr>(c);
}

}  // namespace

const std::vector<std::string>& decoder_names() {
  static const std::vector<std::string> names = {"paper-literal", "paper-trace", "paper-whitened",
                                                 "paper-tangent", "ts-lr",       "csp-lda",
                                                 "mdm",           "selected",    "selected-online"};
  return names;
}

std::vector<std::shared_ptr<const TrialClassifier>> selection_candidates() {
  // MDM is left out: it lost to TS+LR on every one of S001-S006 and costs as much.
  return {std::make_shared<TangentSpaceLr>(), std::make_shared<CspLda>(),
          std::shared_ptr<const TrialClassifier>(spectral(SpectralFeatures::kTangent))};
}

std::vector<std::shared_ptr<const TrialClassifier>> online_selection_candidates() {
  return {std::make_shared<CspLda>(),
          std::shared_ptr<const TrialClassifier>(spectral(SpectralFeatures::kWhitened))};
}

std::unique_ptr<TrialClassifier> make_trial_classifier(const std::string& name) {
  if (name == "paper-literal") return spectral(SpectralFeatures::kLiteral);
  if (name == "paper-trace") return spectral(SpectralFeatures::kTrace);
  if (name == "paper-whitened") return spectral(SpectralFeatures::kWhitened);
  if (name == "paper-tangent") return spectral(SpectralFeatures::kTangent);
  if (name == "ts-lr") return std::make_unique<TangentSpaceLr>();
  if (name == "csp-lda") return std::make_unique<CspLda>();
  if (name == "mdm") return std::make_unique<Mdm>();
  if (name == "selected") return std::make_unique<SelectedClassifier>(selection_candidates());
  if (name == "selected-online") {
    return std::make_unique<SelectedClassifier>(online_selection_candidates(), 5, 11,
                                                "selected-online");
  }
  std::string known;
  for (const auto& n : decoder_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown decoder '" + name + "' (known: " + known + ")");
}

}  // namespace mindstep::decoder
