// The two-factor observation model y = g(phi, w) = sum_j w_j f_j(phi) (paper Eq. 2, 22):
// the interface shared by the pattern generator, the estimators and the learner.
// Implementations: the learned GP model (exact and fast table paths, controllers/pattern)
// and small analytic models used by tests.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace sp::pattern {

class ObservationModel {
 public:
  virtual ~ObservationModel() = default;
  /// D: number of observed channels (joints).
  virtual int channels() const = 0;
  /// J: number of styles (bases).
  virtual int styles() const = 0;
  /// Bases at phase phi [rad, any real]: F (D x J) with F(:, j) = f_j(phi); if dF is not
  /// null, dF (D x J) = d f_j / d phi. Must not allocate when F and dF are pre-sized.
  virtual void bases(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const = 0;
  /// Channel names (joint columns the model was learned on), size D.
  virtual const std::vector<std::string>& channel_names() const = 0;
  /// Mean style of the training set (the estimator's prior and pull target), size J.
  virtual Eigen::VectorXd mean_style() const = 0;
  /// Style of every training sequence (S x J), for the docs and tests.
  virtual Eigen::MatrixXd training_styles() const { return {}; }

  /// y = F(phi) w.
  Eigen::VectorXd eval(double phi, const Eigen::VectorXd& w) const {
    Eigen::MatrixXd F(channels(), styles());
    bases(phi, F, nullptr);
    return F * w;
  }
};

}  // namespace sp::pattern

// The learned model, its file and the learner (declared here too, so that users of the
// interface find load_model / learn from this one header). learned_model.h includes this
// header for the base class only and so skips these.
#ifndef SP_PATTERN_BASE_ONLY
#include "controllers/pattern/learn.h"
#include "controllers/pattern/model_file.h"
#endif
