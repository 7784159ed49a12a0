#include "decoder/trainer.h"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "decoder/logistic_output.h"
#include "decoder/symmetric_features.h"
#include "eeg/montage.h"

namespace mindstep::decoder {
namespace {

// Prox of tau |W|_* over symmetric W: soft-threshold the eigenvalues. Returns |W+|_*.
double prox_nuclear(Eigen::VectorXd& v, std::size_t n, double tau,
                    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eig) {
  if (tau <= 0) {
    eig.compute(from_svec(v, n), Eigen::EigenvaluesOnly);
    return eig.eigenvalues().cwiseAbs().sum();
  }
  eig.compute(from_svec(v, n));
  Eigen::VectorXd s = eig.eigenvalues();
  double nuclear = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double a = std::abs(s(i)) - tau;
    s(i) = a > 0 ? std::copysign(a, s(i)) : 0.0;
    nuclear += std::abs(s(i));
  }
  const auto& u = eig.eigenvectors();
  const Eigen::MatrixXd w = u * s.asDiagonal() * u.transpose();
  svec_lower(w, v.data());
  return nuclear;
}

double loss(const Eigen::VectorXd& a, const Eigen::VectorXd& k, const Eigen::VectorXd& wt) {
  double f = 0;
  for (Eigen::Index t = 0; t < a.size(); ++t) f += wt(t) * log1p_exp_neg(k(t) * a(t));
  return f;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Checks the inputs of eq. 4 (sizes, labels in {-1, +1}, positive weights, lambda, scale).
void check_solver_inputs(const Eigen::Ref<const Eigen::MatrixXd>& features,
                         const Eigen::VectorXd& labels, const Eigen::VectorXd& weights,
                         std::size_t n, double lambda, double feature_scale) {
  const Eigen::Index m = features.rows();
  const auto d = static_cast<Eigen::Index>(svec_size(n));
  if (features.cols() != d) {
    throw std::invalid_argument("solver: features have " + std::to_string(features.cols()) +
                                " columns, svec of " + std::to_string(n) + " channels needs " +
                                std::to_string(d));
  }
  if (labels.size() != m || weights.size() != m) {
    throw std::invalid_argument("solver: " + std::to_string(m) + " feature rows but " +
                                std::to_string(labels.size()) + " labels and " +
                                std::to_string(weights.size()) + " weights");
  }
  if (m == 0) throw std::invalid_argument("solver: no samples");
  for (Eigen::Index t = 0; t < m; ++t) {
    if (labels(t) != 1.0 && labels(t) != -1.0) {
      throw std::invalid_argument("solver: label " + std::to_string(t) + " is " +
                                  std::to_string(labels(t)) + ", expected +1 or -1");
    }
    if (!(weights(t) > 0)) throw std::invalid_argument("solver: weights must be > 0");
  }
  if (!(lambda >= 0)) throw std::invalid_argument("solver: lambda must be >= 0");
  if (!(feature_scale > 0)) throw std::invalid_argument("solver: feature_scale must be > 0");
}

// Lipschitz constant of the smooth part: 1/4 of the largest eigenvalue of A^T diag(w) A with
// A = [F / s, 1], by power iteration (a slight underestimate is fixed by backtracking).
double lipschitz_constant(const Eigen::Ref<const Eigen::MatrixXd>& features,
                          const Eigen::VectorXd& weights, double inv_s, const StopCheck& stop) {
  const Eigen::Index m = features.rows();
  const Eigen::Index d = features.cols();
  double lip = 1.0;
  Eigen::VectorXd v = Eigen::VectorXd::Constant(d + 1, 1.0 / std::sqrt(static_cast<double>(d + 1)));
  Eigen::VectorXd av(m), u(d + 1);
  for (int it = 0; it < 30; ++it) {
    stop.poll("estimating the step size of eq. 4");
    av.noalias() = features * v.head(d) * inv_s;
    av.array() += v(d);
    av.array() *= weights.array();
    u.head(d).noalias() = features.transpose() * av * inv_s;
    u(d) = av.sum();
    lip = u.norm();
    if (!(lip > 0)) break;
    v = u / lip;
  }
  return std::max(0.25 * lip, 1e-12);
}

// The starting bias: the class prior b = log(n+/n-) (0 when a class has no weight).
double prior_bias(const Eigen::VectorXd& labels, const Eigen::VectorXd& weights) {
  const double wp = (labels.array() > 0).select(weights, 0.0).sum();
  const double wm = weights.sum() - wp;
  return wp > 0 && wm > 0 ? std::log(wp / wm) : 0.0;
}

// The state of the accelerated proximal-gradient (FISTA) loop of eq. 4: the iterate x = (xw, xb),
// the extrapolated point y and the candidate step n, each with its activations a = F w / s + b,
// the momentum t and the Lipschitz estimate the step and the stationarity measure divide by.
class SpectralLogisticSolver {
 public:
  SpectralLogisticSolver(const Eigen::Ref<const Eigen::MatrixXd>& features,
                         const Eigen::VectorXd& labels, const Eigen::VectorXd& weights,
                         std::size_t n, double lambda, double inv_s, double lip, double bias,
                         const Eigen::VectorXd& w0)
      : features_(features),
        labels_(labels),
        weights_(weights),
        n_(n),
        lambda_(lambda),
        inv_s_(inv_s),
        lip_(lip),
        eig_(static_cast<Eigen::Index>(n)),
        xw_(w0),
        yw_(xw_),
        nw_(features.cols()),
        gw_(features.cols()),
        sw_(features.cols()),
        xb_(bias),
        yb_(bias),
        ax_((features * w0).array() * inv_s + bias),
        ay_(ax_),
        an_(features.rows()),
        g_(features.rows()),
        gx_(features.rows()),
        objective_x_(loss(ax_, labels, weights)) {
    if (w0.squaredNorm() > 0) {
      sw_ = w0;
      objective_x_ += lambda * prox_nuclear(sw_, n, 0.0, eig_);
    }
  }

  double objective() const { return objective_x_; }
  const Eigen::VectorXd& w() const { return xw_; }
  double b() const { return xb_; }

  // Stationarity: the gradient mapping L |x - prox(x - grad f(x) / L)| at the iterate x.
  double stationarity() {
    const Eigen::Index m = features_.rows();
    for (Eigen::Index i = 0; i < m; ++i) {
      gx_(i) = -weights_(i) * labels_(i) * probability_plus(-labels_(i) * ax_(i));
    }
    sw_.noalias() = features_.transpose() * gx_ * inv_s_;
    const double gbx = gx_.sum();
    sw_ = xw_ - sw_ / lip_;
    prox_nuclear(sw_, n_, lambda_ / lip_, eig_);
    const double db = gbx / lip_;
    return lip_ * std::sqrt((sw_ - xw_).squaredNorm() + db * db);
  }

  // The proximal step from y into n, backtracking on the Lipschitz estimate until the smooth
  // part's quadratic model bounds the loss; returns the objective at n.
  double proximal_step() {
    // Gradient of the smooth part at y.
    const Eigen::Index m = features_.rows();
    double fy = 0;
    for (Eigen::Index i = 0; i < m; ++i) {
      const double z = labels_(i) * ay_(i);
      fy += weights_(i) * log1p_exp_neg(z);
      g_(i) = -weights_(i) * labels_(i) * probability_plus(-z);
    }
    gw_.noalias() = features_.transpose() * g_ * inv_s_;
    const double gb = g_.sum();
    double fn = 0, nuclear = 0;
    for (int bt = 0; bt < 60; ++bt) {
      nw_ = yw_ - gw_ / lip_;
      nb_ = yb_ - gb / lip_;
      nuclear = prox_nuclear(nw_, n_, lambda_ / lip_, eig_);
      an_.noalias() = features_ * nw_ * inv_s_;
      an_.array() += nb_;
      fn = loss(an_, labels_, weights_);
      const double dw2 = (nw_ - yw_).squaredNorm() + (nb_ - yb_) * (nb_ - yb_);
      const double model = fy + gw_.dot(nw_ - yw_) + gb * (nb_ - yb_) + 0.5 * lip_ * dw2;
      if (fn <= model + 1e-12 * std::abs(fy)) break;
      lip_ *= 2.0;
    }
    return fn + lambda_ * nuclear;
  }

  // Momentum overshoot (the step from a point with momentum raised J): restarts from x without
  // momentum (keeps J monotone) and returns true; false when the step is to be accepted.
  bool restart_on_overshoot(double objective_n) {
    if (!(objective_n > objective_x_ && t_ > 1.0)) return false;
    t_ = 1.0;
    yw_ = xw_;
    yb_ = xb_;
    ay_ = ax_;
    return true;
  }

  // Moves x to n and y past it by the momentum; returns whether the step was within `tolerance`
  // of the new iterate's size.
  bool accept(double objective_n, double tolerance) {
    const double change = std::sqrt((nw_ - xw_).squaredNorm() + (nb_ - xb_) * (nb_ - xb_));
    const double size = std::sqrt(nw_.squaredNorm() + nb_ * nb_);
    const double t_next = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * t_ * t_));
    const double beta = (t_ - 1.0) / t_next;
    yw_ = nw_ + beta * (nw_ - xw_);
    yb_ = nb_ + beta * (nb_ - xb_);
    ay_ = an_ + beta * (an_ - ax_);
    xw_.swap(nw_);
    xb_ = nb_;
    ax_.swap(an_);
    objective_x_ = objective_n;
    t_ = t_next;
    lip_ *= 0.95;  // let the step grow again where the curvature is lower
    return change <= tolerance * std::max(size, 1e-12);
  }

 private:
  const Eigen::Ref<const Eigen::MatrixXd>& features_;
  const Eigen::VectorXd& labels_;
  const Eigen::VectorXd& weights_;
  const std::size_t n_;
  const double lambda_, inv_s_;
  double lip_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_;
  Eigen::VectorXd xw_, yw_, nw_, gw_, sw_;
  double xb_, yb_, nb_ = 0;
  Eigen::VectorXd ax_, ay_, an_, g_, gx_;
  double objective_x_;
  double t_ = 1.0;
};

}  // namespace

SolverResult solve_spectral_logistic(const Eigen::Ref<const Eigen::MatrixXd>& features,
                                     const Eigen::VectorXd& labels, const Eigen::VectorXd& weights,
                                     std::size_t n, double lambda, double feature_scale,
                                     const SolverConfig& config, const StopCheck& stop,
                                     const SolverResult* warm_start) {
  check_solver_inputs(features, labels, weights, n, lambda, feature_scale);
  Eigen::VectorXd w0 = Eigen::VectorXd::Zero(features.cols());
  double b0 = prior_bias(labels, weights);
  if (warm_start && static_cast<std::size_t>(warm_start->w.rows()) == n) {
    w0 = svec(warm_start->w);
    b0 = warm_start->b;
  }
  const double inv_s = 1.0 / feature_scale;
  const double lip = lipschitz_constant(features, weights, inv_s, stop);
  // Start from the class prior (b = log(n+/n-), W = 0) unless warm-started.
  SpectralLogisticSolver solver(features, labels, weights, n, lambda, inv_s, lip, b0, w0);
  SolverResult result;
  const double residual0 = std::max(solver.stationarity(), 1e-300);
  std::size_t it = 0;
  for (; it < config.max_iterations; ++it) {
    stop.poll("solving eq. 4");
    const double objective_n = solver.proximal_step();
    if (solver.restart_on_overshoot(objective_n)) continue;
    if (solver.accept(objective_n, config.tolerance)) {
      result.converged = true;
      ++it;
      break;
    }
    // The stationarity measure, relative to its value at the start (x = 0, b = prior); unlike
    // the step length it keeps shrinking when the objective sits at its rounding floor in a flat
    // valley.
    if (it % 10 == 9 && solver.stationarity() <= config.optimality_tolerance * residual0) {
      result.converged = true;
      ++it;
      break;
    }
  }
  result.w = from_svec(solver.w(), n);
  result.b = solver.b();
  result.iterations = it;
  result.objective = solver.objective();
  return result;
}

void validate(const TrainerConfig& c) {
  validate(c.preprocessing);
  if (!(c.lambda >= 0) || !std::isfinite(c.lambda)) {
    throw std::invalid_argument("trainer.lambda must be >= 0, got " + std::to_string(c.lambda));
  }
  if (!(c.dataset.covariance_window >= 1)) {
    throw std::invalid_argument("trainer.dataset.covariance_window must be >= 1, got " +
                                std::to_string(c.dataset.covariance_window));
  }
  if (c.dataset.sample_stride == 0) {
    throw std::invalid_argument("trainer.dataset.sample_stride must be > 0");
  }
  if (c.solver.max_iterations == 0 || !(c.solver.tolerance > 0)) {
    throw std::invalid_argument("trainer.solver: max_iterations and tolerance must be > 0");
  }
}

double feature_scale_of(const Eigen::Ref<const Eigen::MatrixXd>& samples, std::size_t n) {
  if (samples.rows() == 0) throw std::invalid_argument("feature scale: no samples");
  double trace = 0;
  Eigen::Index k = 0;
  for (std::size_t j = 0; j < n; ++j) {  // diagonal entries of a column-wise lower-triangle svec
    trace += samples.col(k).sum();
    k += static_cast<Eigen::Index>(n - j);
  }
  const double scale = trace / static_cast<double>(samples.rows()) / static_cast<double>(n);
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw std::invalid_argument("feature scale: mean channel variance is " + std::to_string(scale) +
                                " (flat or non-finite signal?)");
  }
  return scale;
}

DecoderModel train_on_dataset(const CovarianceDataset& ds, const std::vector<std::size_t>& trials,
                              const TrainerConfig& config) {
  validate(config);
  std::vector<char> use(ds.trials.size(), trials.empty() ? 1 : 0);
  for (const std::size_t t : trials) {
    if (t >= ds.trials.size()) {
      throw std::invalid_argument("train: trial index " + std::to_string(t) + " out of " +
                                  std::to_string(ds.trials.size()));
    }
    use[t] = 1;
  }
  std::vector<Eigen::Index> rows;
  for (std::size_t r = 0; r < ds.sample_trial.size(); ++r) {
    if (use[ds.sample_trial[r]]) rows.push_back(static_cast<Eigen::Index>(r));
  }
  const Eigen::MatrixXd x = ds.samples(rows, Eigen::all);
  const Eigen::VectorXd k = ds.sample_label(rows);
  std::size_t n_plus = 0, n_minus = 0;
  for (std::size_t i = 0; i < ds.trials.size(); ++i) {
    if (!use[i]) continue;
    (ds.trials[i].trial.label > 0 ? n_plus : n_minus) += 1;
  }
  if (n_plus == 0 || n_minus == 0) {
    throw std::invalid_argument("train: need trials of both classes, got " +
                                std::to_string(n_plus) + " of k=+1 and " + std::to_string(n_minus) +
                                " of k=-1");
  }
  const std::size_t n = ds.n_channels();
  const double scale = feature_scale_of(x, n);
  const Eigen::VectorXd weights = Eigen::VectorXd::Constant(
      x.rows(), static_cast<double>(ds.config.sample_stride) / ds.config.covariance_window);
  const SolverResult sol =
      solve_spectral_logistic(x, k, weights, n, config.lambda, scale, config.solver, config.stop);

  DecoderModel model;
  model.channels = ds.channels;
  model.preprocessing = config.preprocessing;
  model.covariance_window = ds.config.covariance_window;
  model.feature_scale = scale;
  model.w = sol.w;
  model.b = sol.b;
  const Eigen::VectorXd a = (x * svec(sol.w)).array() / scale + sol.b;
  std::size_t correct = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) correct += (a(i) > 0) == (k(i) > 0) ? 1 : 0;
  auto& meta = model.training;
  meta.date = utc_now();
  meta.lambda = config.lambda;
  meta.n_samples = static_cast<std::size_t>(x.rows());
  meta.n_plus_trials = n_plus;
  meta.n_minus_trials = n_minus;
  meta.training_accuracy = static_cast<double>(correct) / static_cast<double>(a.size());
  meta.iterations = sol.iterations;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sol.w, Eigen::EigenvaluesOnly);
  const double top = eig.eigenvalues().cwiseAbs().maxCoeff();
  meta.rank = 0;
  for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
    meta.rank += std::abs(eig.eigenvalues()(i)) > 1e-9 * std::max(top, 1e-300) ? 1 : 0;
  }
  return model;
}

std::vector<std::string> training_channels(const std::vector<eeg::Recording>& calibration,
                                           const TrainerConfig& config) {
  if (!config.channels.empty()) {
    std::vector<std::string> c;
    for (const auto& l : config.channels) c.push_back(eeg::canonical_label(l));
    return c;
  }
  if (calibration.empty()) throw std::invalid_argument("train: no calibration recordings");
  std::vector<std::string> c;
  for (const auto& l : calibration.front().labels) {
    std::string canon = eeg::canonical_label(l);
    if (eeg::position_10_10(canon)) c.push_back(std::move(canon));
  }
  if (c.empty()) {
    throw std::invalid_argument("train: recording '" + calibration.front().source +
                                "' has no 10-10 EEG channel");
  }
  return c;
}

CalibrationData prepare_calibration(const std::vector<eeg::Recording>& calibration,
                                    const TrainerConfig& config) {
  validate(config);
  const auto channels = training_channels(calibration, config);
  std::vector<PreprocessedSignal> signals;
  std::vector<CalibrationTrial> trials;
  for (std::size_t i = 0; i < calibration.size(); ++i) {
    signals.push_back(
        preprocess_recording(config.preprocessing, channels, calibration[i], config.stop));
    auto t = calibration_trials(calibration[i], config.labels, i);
    trials.insert(trials.end(), t.begin(), t.end());
  }
  CovarianceDataset ds = build_dataset(signals, trials, channels, config.dataset, config.stop);
  return {std::move(signals), std::move(ds)};
}

DecoderModel train(const std::vector<eeg::Recording>& calibration, const TrainerConfig& config) {
  const CalibrationData data = prepare_calibration(calibration, config);
  DecoderModel model = train_on_dataset(data.dataset, {}, config);
  for (const auto& r : calibration) model.training.source_files.push_back(r.source);
  return model;
}

}  // namespace mindstep::decoder
