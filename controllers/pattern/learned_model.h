// The learned observation model y = sum_j w_j f_j(phi): J Gaussian-process bases (the exact
// path) and a periodic Hermite table of them (the fast path), with the metadata a model file
// carries. Copies are cheap (the data is shared and immutable).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controllers/pattern/gp_basis.h"
#define SP_PATTERN_BASE_ONLY
#include "controllers/pattern/observation_model.h"
#undef SP_PATTERN_BASE_ONLY
#include "controllers/pattern/phase_table.h"

namespace sp::pattern {

/// Which path bases() takes.
enum class Evaluation {
  Exact,   ///< the GP posterior mean, O(C D J) per call
  Table,   ///< the Hermite table, O(D J) per call (default)
};

/// What a model file says about the model besides its arrays.
struct ModelInfo {
  std::vector<std::string> columns;  ///< channel names, size D
  std::string units = "rad";         ///< of y (always SI)
  int samples = 0;                   ///< C, aligned phases per cycle
  bool mean_removed = false;         ///< the SVD is of the raw cycles (see style_svd.h)
  std::string phase_origin;          ///< "event:<column>" or "cross-correlation"
  Eigen::VectorXd singular_values;   ///< all of them
  Eigen::VectorXd energy;            ///< share of sum sigma^2 per component
  double energy_kept = 0.0;          ///< share kept by the J bases
  std::vector<double> log_ml;        ///< log marginal likelihood per basis
  std::string provenance_json;       ///< training provenance (sources, periods, options), JSON
};

/// The learned two-factor model.
class LearnedModel : public ObservationModel {
 public:
  LearnedModel() = default;
  /// Takes the fitted bases (all on the same C phases, D channels) and the S x J training
  /// styles; builds a table of `table_points` phases.
  LearnedModel(ModelInfo info, std::vector<GpBasis> bases, Eigen::MatrixXd training_styles,
               int table_points = 1024);

  int channels() const override;
  int styles() const override;
  /// F (and dF) by the path chosen with with_evaluation (Table unless changed).
  void bases(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const override;
  const std::vector<std::string>& channel_names() const override;
  Eigen::VectorXd mean_style() const override;
  Eigen::MatrixXd training_styles() const override;

  /// The exact GP path, whatever the chosen evaluation.
  void bases_exact(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const;
  /// The table path, whatever the chosen evaluation.
  void bases_table(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const;
  /// A copy that evaluates by `e` (shares the data).
  LearnedModel with_evaluation(Evaluation e) const;
  Evaluation evaluation() const { return eval_; }
  /// Metadata, bases and table, for files, reports and tests.
  const ModelInfo& info() const;
  const std::vector<GpBasis>& gp_bases() const;
  int table_points() const;
  /// True once constructed with bases.
  bool valid() const { return data_ != nullptr; }

 private:
  struct Data {
    ModelInfo info;
    std::vector<GpBasis> bases;
    Eigen::MatrixXd styles;  // S x J
    PhaseTable table;
  };
  std::shared_ptr<const Data> data_;
  Evaluation eval_ = Evaluation::Table;
};

}  // namespace sp::pattern
