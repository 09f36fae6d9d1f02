#include "nn/training_monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nn/function.h"
#include "util/error.h"

namespace grasptune {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A view of f restricted to a few parameters, so that the run-time gradient
// check stays affordable for large networks (the autoassociative net has
// ~10^6 weights); the indices are spread evenly over the whole vector.
class SubsetFunction : public DifferentiableFunction {
 public:
  SubsetFunction(const DifferentiableFunction& f, const Eigen::VectorXd& w, std::vector<int> idx)
      : f_(f), w_(w), idx_(std::move(idx)) {}
  int num_parameters() const override { return int(idx_.size()); }
  double Evaluate(const Eigen::VectorXd& v) const override { return f_.Evaluate(Expand(v)); }
  double EvaluateWithGradient(const Eigen::VectorXd& v, Eigen::VectorXd* g) const override {
    Eigen::VectorXd full;
    double e = f_.EvaluateWithGradient(Expand(v), &full);
    g->resize(v.size());
    for (size_t i = 0; i < idx_.size(); ++i) (*g)[i] = full[idx_[i]];
    return e;
  }
  Eigen::VectorXd Start() const {
    Eigen::VectorXd v(idx_.size());
    for (size_t i = 0; i < idx_.size(); ++i) v[i] = w_[idx_[i]];
    return v;
  }

 private:
  Eigen::VectorXd Expand(const Eigen::VectorXd& v) const {
    Eigen::VectorXd full = w_;
    for (size_t i = 0; i < idx_.size(); ++i) full[idx_[i]] = v[i];
    return full;
  }
  const DifferentiableFunction& f_;
  const Eigen::VectorXd& w_;
  std::vector<int> idx_;
};

void RunGradientCheck(const DifferentiableFunction& f, const Eigen::VectorXd& w) {
  constexpr int kMaxChecked = 400;
  const int n = int(w.size());
  std::vector<int> idx;
  const int count = std::min(n, kMaxChecked);
  for (int i = 0; i < count; ++i) idx.push_back(int((long long)i * n / count));
  SubsetFunction sub(f, w, idx);
  GradientCheckResult r = CheckGradient(sub, sub.Start());
  if (!r.ok)
    Fail("gradient check failed: relative error {:.3g} at parameter {} (absolute {:.3g})",
         r.max_rel_error, r.worst_index >= 0 ? idx[r.worst_index] : -1, r.max_abs_error);
}

}  // namespace

TrainingMonitor::TrainingMonitor(std::string optimizer, const DifferentiableFunction& f,
                                 const DifferentiableFunction* validation,
                                 const OptimizerOptions& options, const Eigen::VectorXd& w0)
    : f_(f), validation_(validation), options_(options) {
  std::string why;
  if (!options.IsValid(&why)) Fail("invalid optimizer options: {}", why);
  if (w0.size() != f.num_parameters())
    Fail("optimizer start point has {} parameters, the function has {}", w0.size(), f.num_parameters());
  if (options.check_gradient) RunGradientCheck(f, w0);
  summary_.optimizer = std::move(optimizer);
  summary_.seed = options.seed;
  summary_.initial_loss = f.Evaluate(w0);
  summary_.best_validation_loss = kNaN;
  if (validation_) {
    summary_.best_validation_loss = validation_->Evaluate(w0);
    best_w_ = w0;
  }
  recent_losses_.push_back(summary_.initial_loss);
}

bool TrainingMonitor::Record(int iteration, double loss, double grad_max_norm,
                             const Eigen::VectorXd& w, bool moved) {
  summary_.iterations = iteration;
  IterationRecord rec;
  rec.iteration = iteration;
  rec.loss = loss;
  rec.validation_loss = kNaN;
  rec.seconds = clock_.Seconds();
  bool go_on = true;
  if (!std::isfinite(loss)) {
    summary_.termination = Termination::kNumericalFailure;
    go_on = false;
  }
  if (go_on && moved && validation_ && iteration % options_.validation_every == 0) {
    rec.validation_loss = validation_->Evaluate(w);
    // Ties do not count as improvement, so a flat validation loss still ends.
    if (rec.validation_loss < summary_.best_validation_loss ||
        !std::isfinite(summary_.best_validation_loss)) {
      summary_.best_validation_loss = rec.validation_loss;
      summary_.best_iteration = iteration;
      best_w_ = w;
      since_best_ = 0;
    } else {
      since_best_ += options_.validation_every;
      if (options_.patience > 0 && since_best_ >= options_.patience) {
        summary_.termination = Termination::kEarlyStopping;
        go_on = false;
      }
    }
  }
  summary_.history.push_back(rec);
  if (!go_on) return false;
  if (moved && grad_max_norm <= options_.gradient_tolerance) {
    summary_.termination = Termination::kGradientTolerance;
    return false;
  }
  if (moved) recent_losses_.push_back(loss);
  if (recent_losses_.size() > 11) recent_losses_.pop_front();
  if (moved && recent_losses_.size() == 11) {
    const double change = std::abs(recent_losses_.front() - loss);
    if (change <= options_.function_tolerance * std::max(std::abs(loss), 1e-300)) {
      summary_.termination = Termination::kFunctionTolerance;
      return false;
    }
  }
  if (options_.callback && !options_.callback(rec)) {
    summary_.termination = Termination::kUserRequested;
    return false;
  }
  if (iteration >= options_.max_iterations) {
    summary_.termination = Termination::kMaxIterations;
    return false;
  }
  return true;
}

void TrainingMonitor::NumericalFailure(int iteration) {
  summary_.iterations = iteration;
  summary_.termination = Termination::kNumericalFailure;
}

TrainingSummary TrainingMonitor::Finish(Eigen::VectorXd& w) {
  if (validation_ && best_w_.size() == w.size()) w = best_w_;
  summary_.final_loss = f_.Evaluate(w);
  summary_.seconds = clock_.Seconds();
  return summary_;
}

}  // namespace grasptune
