#include "decoder/decoder_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mindstep::decoder {

double DecoderModel::logit(const Eigen::MatrixXd& c) const {
  if (kind == ModelKind::kCspLda) {
    const Eigen::VectorXd v = (csp_filters * c * csp_filters.transpose()).diagonal();
    return lda_weights.dot(v.array().max(1e-300).log().matrix()) + b;
  }
  if (c.rows() != w.rows() || c.cols() != w.cols()) {
    throw std::invalid_argument("DecoderModel::logit: C is " + std::to_string(c.rows()) + "x" +
                                std::to_string(c.cols()) + ", W is " + std::to_string(w.rows()) +
                                "x" + std::to_string(w.cols()));
  }
  return w.cwiseProduct(c).sum() / feature_scale + b;
}

void DecoderModel::validate() const {
  const auto n = static_cast<Eigen::Index>(channels.size());
  if (n == 0) throw std::invalid_argument("model.channels is empty");
  std::set<std::string> seen;
  for (const auto& c : channels) {
    if (!seen.insert(c).second)
      throw std::invalid_argument("model.channels: duplicate '" + c + "'");
  }
  if (kind == ModelKind::kCspLda) {
    if (csp_filters.cols() != n || csp_filters.rows() == 0 ||
        lda_weights.size() != csp_filters.rows()) {
      throw std::invalid_argument("model.csp: filters are " + std::to_string(csp_filters.rows()) +
                                  "x" + std::to_string(csp_filters.cols()) + ", weights " +
                                  std::to_string(lda_weights.size()) + ", channels " +
                                  std::to_string(n));
    }
    if (!csp_filters.allFinite() || !lda_weights.allFinite() || !std::isfinite(b)) {
      throw std::invalid_argument("model.csp/b not finite");
    }
  } else if (w.rows() != n || w.cols() != n) {
    throw std::invalid_argument("model.w is " + std::to_string(w.rows()) + "x" +
                                std::to_string(w.cols()) + " but model.channels has " +
                                std::to_string(n) + " entries");
  }
  if (!w.allFinite() || !std::isfinite(b)) throw std::invalid_argument("model.w/b not finite");
  if (!w.isApprox(w.transpose(), 1e-9) && w.norm() > 0) {
    throw std::invalid_argument("model.w is not symmetric");
  }
  if (!(covariance_window >= 1)) {
    throw std::invalid_argument("model.covariance_window must be >= 1, got " +
                                std::to_string(covariance_window));
  }
  if (!(feature_scale > 0) || !std::isfinite(feature_scale)) {
    throw std::invalid_argument("model.feature_scale must be positive, got " +
                                std::to_string(feature_scale));
  }
  decoder::validate(preprocessing);
}

namespace {

void emit_model(YAML::Emitter& out, const DecoderModel& m) {
  const auto& p = m.preprocessing;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "mindstep-decoder-model-1";
  out << YAML::Key << "kind" << YAML::Value
      << (m.kind == ModelKind::kCspLda ? "csp-lda" : "covariance-logit");
  out << YAML::Key << "method" << YAML::Value << m.method;
  out << YAML::Key << "calibration_cv_auc" << YAML::Value << m.calibration_cv_auc;
  out << YAML::Key << "channels" << YAML::Value << YAML::Flow << m.channels;
  out << YAML::Key << "preprocessing" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "band" << YAML::Value << YAML::BeginMap << YAML::Key << "low_hz"
      << YAML::Value << p.band.low_hz << YAML::Key << "high_hz" << YAML::Value << p.band.high_hz
      << YAML::Key << "order" << YAML::Value << p.band.order << YAML::EndMap;
  out << YAML::Key << "output_rate_hz" << YAML::Value << p.output_rate_hz;
  out << YAML::Key << "resampler" << YAML::Value << YAML::BeginMap << YAML::Key
      << "passband_fraction" << YAML::Value << p.resampler.passband_fraction << YAML::Key
      << "attenuation_db" << YAML::Value << p.resampler.attenuation_db << YAML::EndMap;
  out << YAML::Key << "spatial" << YAML::Value << YAML::BeginMap << YAML::Key << "laplacian"
      << YAML::Value << p.spatial.laplacian << YAML::Key << "neighbours" << YAML::Value
      << p.spatial.neighbours << YAML::Key << "max_angle_rad" << YAML::Value
      << p.spatial.max_angle_rad << YAML::Key << "common_average" << YAML::Value
      << p.spatial.common_average << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::Key << "covariance_window" << YAML::Value << m.covariance_window;
  out << YAML::Key << "feature_scale" << YAML::Value << m.feature_scale;
  out << YAML::Key << "b" << YAML::Value << m.b;
  const auto rows = [&out](const Eigen::MatrixXd& a) {
    out << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      out << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index j = 0; j < a.cols(); ++j) out << a(i, j);
      out << YAML::EndSeq;
    }
    out << YAML::EndSeq;
  };
  if (m.kind == ModelKind::kCspLda) {
    out << YAML::Key << "csp" << YAML::Value << YAML::BeginMap << YAML::Key << "filters"
        << YAML::Value;
    rows(m.csp_filters);
    out << YAML::Key << "lda_weights" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < m.lda_weights.size(); ++i) out << m.lda_weights(i);
    out << YAML::EndSeq << YAML::EndMap;
  } else {
    out << YAML::Key << "w" << YAML::Value;
    rows(m.w);
  }
  const auto& t = m.training;
  out << YAML::Key << "training" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "date" << YAML::Value << t.date;
  out << YAML::Key << "source_files" << YAML::Value << t.source_files;
  out << YAML::Key << "lambda" << YAML::Value << t.lambda;
  out << YAML::Key << "n_samples" << YAML::Value << t.n_samples;
  out << YAML::Key << "n_plus_trials" << YAML::Value << t.n_plus_trials;
  out << YAML::Key << "n_minus_trials" << YAML::Value << t.n_minus_trials;
  out << YAML::Key << "training_accuracy" << YAML::Value << t.training_accuracy;
  out << YAML::Key << "iterations" << YAML::Value << t.iterations;
  out << YAML::Key << "rank" << YAML::Value << t.rank;
  out << YAML::Key << "rest_logit_median" << YAML::Value << t.rest_logit_median;
  out << YAML::Key << "rest_outputs" << YAML::Value << t.rest_outputs;
  out << YAML::EndMap;
  out << YAML::EndMap;
}

// Strict reader: every key of a map must be consumed, and every access names its path.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw std::runtime_error("decoder model " + source_ + ": " + path + ": " + what);
  }

  YAML::Node map(const YAML::Node& node, const std::string& path, const std::set<std::string>& keys,
                 const std::set<std::string>& optional = {}) const {
    if (!node || !node.IsMap()) fail(path, "expected a map");
    for (const auto& kv : node) {
      const auto key = kv.first.as<std::string>();
      if (!keys.count(key) && !optional.count(key)) {
        std::string allowed;
        for (const auto& k : keys) allowed += " " + k;
        for (const auto& k : optional) allowed += " " + k;
        fail(path + "." + key, "unknown key (expected one of:" + allowed + ")");
      }
    }
    for (const auto& k : keys) {
      if (!node[k]) fail(path + "." + k, "missing");
    }
    return node;
  }

  template <class T>
  T get(const YAML::Node& node, const std::string& path) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(path, "cannot read '" + YAML::Dump(node) + "' as the expected type");
    }
  }

 private:
  std::string source_;
};

// A rows x cols matrix written as one flow sequence per row.
Eigen::MatrixXd read_rows(const Reader& r, const YAML::Node& node, const std::string& path,
                          Eigen::Index rows, Eigen::Index cols) {
  if (!node.IsSequence() || static_cast<Eigen::Index>(node.size()) != rows) {
    r.fail(path,
           "expected " + std::to_string(rows) + " rows, got " +
               (node.IsSequence() ? std::to_string(node.size()) : std::string("no sequence")));
  }
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const auto row = r.get<std::vector<double>>(node[static_cast<std::size_t>(i)], p);
    if (static_cast<Eigen::Index>(row.size()) != cols) {
      r.fail(p, "expected " + std::to_string(cols) + " values, got " + std::to_string(row.size()));
    }
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = row[static_cast<std::size_t>(j)];
  }
  return m;
}

}  // namespace

std::string to_yaml(const DecoderModel& model) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  emit_model(out, model);
  return std::string(out.c_str()) + "\n";
}

DecoderModel model_from_yaml(const std::string& text, const std::string& source) {
  Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    r.fail("(document)", std::string("not valid YAML: ") + e.what());
  }
  // kind, method and calibration_cv_auc are optional so that models written before the
  // selectable decoders still load (as covariance-logit models of the paper's trainer).
  DecoderModel m;
  const std::string kind =
      root.IsMap() && root["kind"] ? r.get<std::string>(root["kind"], "kind") : "covariance-logit";
  if (kind != "covariance-logit" && kind != "csp-lda") {
    r.fail("kind", "expected covariance-logit or csp-lda, got '" + kind + "'");
  }
  m.kind = kind == "csp-lda" ? ModelKind::kCspLda : ModelKind::kCovarianceLogit;
  r.map(root, "(root)",
        {"format", "channels", "preprocessing", "covariance_window", "feature_scale", "b",
         m.kind == ModelKind::kCspLda ? "csp" : "w", "training"},
        {"kind", "method", "calibration_cv_auc"});
  if (r.get<std::string>(root["format"], "format") != "mindstep-decoder-model-1") {
    r.fail("format", "expected 'mindstep-decoder-model-1'");
  }
  if (root["method"]) m.method = r.get<std::string>(root["method"], "method");
  if (root["calibration_cv_auc"]) {
    m.calibration_cv_auc = r.get<double>(root["calibration_cv_auc"], "calibration_cv_auc");
  }
  m.channels = r.get<std::vector<std::string>>(root["channels"], "channels");
  const auto pre = r.map(root["preprocessing"], "preprocessing",
                         {"band", "output_rate_hz", "resampler", "spatial"});
  const auto band = r.map(pre["band"], "preprocessing.band", {"low_hz", "high_hz", "order"});
  m.preprocessing.band.low_hz = r.get<double>(band["low_hz"], "preprocessing.band.low_hz");
  m.preprocessing.band.high_hz = r.get<double>(band["high_hz"], "preprocessing.band.high_hz");
  m.preprocessing.band.order = r.get<int>(band["order"], "preprocessing.band.order");
  m.preprocessing.output_rate_hz =
      r.get<double>(pre["output_rate_hz"], "preprocessing.output_rate_hz");
  const auto res =
      r.map(pre["resampler"], "preprocessing.resampler", {"passband_fraction", "attenuation_db"});
  m.preprocessing.resampler.passband_fraction =
      r.get<double>(res["passband_fraction"], "preprocessing.resampler.passband_fraction");
  m.preprocessing.resampler.attenuation_db =
      r.get<double>(res["attenuation_db"], "preprocessing.resampler.attenuation_db");
  const auto sp = r.map(pre["spatial"], "preprocessing.spatial",
                        {"laplacian", "neighbours", "max_angle_rad", "common_average"});
  m.preprocessing.spatial.laplacian =
      r.get<bool>(sp["laplacian"], "preprocessing.spatial.laplacian");
  m.preprocessing.spatial.neighbours =
      r.get<std::size_t>(sp["neighbours"], "preprocessing.spatial.neighbours");
  m.preprocessing.spatial.max_angle_rad =
      r.get<double>(sp["max_angle_rad"], "preprocessing.spatial.max_angle_rad");
  m.preprocessing.spatial.common_average =
      r.get<bool>(sp["common_average"], "preprocessing.spatial.common_average");
  m.covariance_window = r.get<double>(root["covariance_window"], "covariance_window");
  m.feature_scale = r.get<double>(root["feature_scale"], "feature_scale");
  m.b = r.get<double>(root["b"], "b");

  const auto n = static_cast<Eigen::Index>(m.channels.size());
  if (m.kind == ModelKind::kCspLda) {
    const auto csp = r.map(root["csp"], "csp", {"filters", "lda_weights"});
    const auto w = r.get<std::vector<double>>(csp["lda_weights"], "csp.lda_weights");
    m.lda_weights =
        Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
    m.csp_filters = read_rows(r, csp["filters"], "csp.filters", m.lda_weights.size(), n);
  } else {
    m.w = read_rows(r, root["w"], "w", n, n);
  }
  const auto tr = r.map(root["training"], "training",
                        {"date", "source_files", "lambda", "n_samples", "n_plus_trials",
                         "n_minus_trials", "training_accuracy", "iterations", "rank"},
                        {"rest_logit_median", "rest_outputs"});
  m.training.date = r.get<std::string>(tr["date"], "training.date");
  m.training.source_files =
      r.get<std::vector<std::string>>(tr["source_files"], "training.source_files");
  m.training.lambda = r.get<double>(tr["lambda"], "training.lambda");
  m.training.n_samples = r.get<std::size_t>(tr["n_samples"], "training.n_samples");
  m.training.n_plus_trials = r.get<std::size_t>(tr["n_plus_trials"], "training.n_plus_trials");
  m.training.n_minus_trials = r.get<std::size_t>(tr["n_minus_trials"], "training.n_minus_trials");
  m.training.training_accuracy =
      r.get<double>(tr["training_accuracy"], "training.training_accuracy");
  m.training.iterations = r.get<std::size_t>(tr["iterations"], "training.iterations");
  m.training.rank = r.get<std::size_t>(tr["rank"], "training.rank");
  // Models written before rest centring have neither key.
  if (tr["rest_logit_median"]) {
    m.training.rest_logit_median =
        r.get<double>(tr["rest_logit_median"], "training.rest_logit_median");
  }
  if (tr["rest_outputs"]) {
    m.training.rest_outputs = r.get<std::size_t>(tr["rest_outputs"], "training.rest_outputs");
  }
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("decoder model " + source + ": " + e.what());
  }
  return m;
}

void save_model(const DecoderModel& model, const std::filesystem::path& file) {
  model.validate();
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write decoder model file " + file.string());
  out << to_yaml(model);
  if (!out) throw std::runtime_error("error writing decoder model file " + file.string());
}

DecoderModel load_model(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open decoder model file " + file.string());
  std::stringstream text;
  text << in.rdbuf();
  return model_from_yaml(text.str(), file.string());
}

}  // namespace mindstep::decoder
