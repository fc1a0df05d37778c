#include "controllers/pattern/learned_model.h"

#include <cmath>
#include <limits>

namespace sp::pattern {

LearnedModel::LearnedModel(ModelInfo info, std::vector<GpBasis> bases,
                           Eigen::MatrixXd training_styles, int table_points) {
  auto d = std::make_shared<Data>();
  d->info = std::move(info);
  d->bases = std::move(bases);
  d->styles = std::move(training_styles);
  const int D = d->bases.empty() ? 0 : d->bases[0].channels();
  const int J = static_cast<int>(d->bases.size());
  const Data* raw = d.get();
  d->table = PhaseTable(D, J, table_points, [raw](double phi, Eigen::MatrixXd& F, Eigen::MatrixXd& dF) {
    for (size_t j = 0; j < raw->bases.size(); ++j) raw->bases[j].eval(phi, F.col(j), dF.col(j));
  });
  data_ = std::move(d);
}

int LearnedModel::channels() const { return data_ && !data_->bases.empty() ? data_->bases[0].channels() : 0; }
int LearnedModel::styles() const { return data_ ? static_cast<int>(data_->bases.size()) : 0; }

void LearnedModel::bases(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const {
  if (eval_ == Evaluation::Exact) bases_exact(phi, F, dF);
  else bases_table(phi, F, dF);
}

void LearnedModel::bases_exact(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const {
  const int D = channels(), J = styles();
  if (dF && (dF->rows() != D || dF->cols() != J)) dF->resize(D, J);
  if (!std::isfinite(phi)) {
    F.setConstant(std::numeric_limits<double>::quiet_NaN());
    if (dF) dF->setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  for (int j = 0; j < J; ++j) {
    if (dF) data_->bases[j].eval(phi, F.col(j), dF->col(j));
    else data_->bases[j].eval(phi, F.col(j));
  }
}

void LearnedModel::bases_table(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const {
  data_->table.eval(phi, F, dF);
}

const std::vector<std::string>& LearnedModel::channel_names() const { return data_->info.columns; }

Eigen::VectorXd LearnedModel::mean_style() const { return data_->styles.colwise().mean().transpose(); }

Eigen::MatrixXd LearnedModel::training_styles() const { return data_->styles; }

LearnedModel LearnedModel::with_evaluation(Evaluation e) const {
  LearnedModel m = *this;
  m.eval_ = e;
  return m;
}

const ModelInfo& LearnedModel::info() const { return data_->info; }
const std::vector<GpBasis>& LearnedModel::gp_bases() const { return data_->bases; }
int LearnedModel::table_points() const { return data_->table.points(); }

}  // namespace sp::pattern
