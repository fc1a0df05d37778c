// CVODE (Adams with fixed-point iteration, or BDF with a dense Newton solve) continued across
// co-simulation steps with a stop time at every step end: the held inputs jump at step
// boundaries, and the stop time keeps CVODE from integrating across them.
#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "engine/network/sundials_common.h"

namespace sp::network {
namespace {

class CvodeIntegrator : public Integrator {
 public:
  ~CvodeIntegrator() override {
    if (mem_) CVodeFree(&mem_);
    if (ls_) SUNLinSolFree(ls_);
    if (A_) SUNMatDestroy(A_);
    if (nls_) SUNNonlinSolFree(nls_);
  }

  bool init(const spec::Integrator& c, const OdeProblem& p, std::string* error) {
    bdf_ = c.method == spec::Integrator::Method::CvodeBdf;
    if (!w_.init(p.n, error)) return false;
    N_VConst(0.0, w_.y);
    mem_ = CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, w_.ctx);
    auto check = [&](int flag, const char* what) {
      if (flag >= 0) return true;
      *error = std::string(what) + " failed: " + w_.last_error;
      return false;
    };
    if (!mem_) return check(-1, "CVodeCreate");
    if (!check(CVodeSetErrHandlerFn(mem_, sundials::store_error, &w_), "CVodeSetErrHandlerFn")) return false;
    if (!check(CVodeInit(mem_, sundials::rhs_all, 0.0, w_.y), "CVodeInit")) return false;
    if (!check(CVodeSStolerances(mem_, c.rtol, c.atol), "CVodeSStolerances")) return false;
    if (!check(CVodeSetUserData(mem_, p.sim), "CVodeSetUserData")) return false;
    if (!check(CVodeSetMaxNumSteps(mem_, 200000), "CVodeSetMaxNumSteps")) return false;
    if (c.fixed_step > 0 && !check(CVodeSetMaxStep(mem_, c.fixed_step), "CVodeSetMaxStep")) return false;
    if (bdf_) {
      A_ = SUNDenseMatrix(p.n, p.n, w_.ctx);
      ls_ = SUNLinSol_Dense(w_.y, A_, w_.ctx);
      if (!A_ || !ls_) return check(-1, "SUNLinSol_Dense");
      if (!check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver")) return false;
      if (p.jacobian && !check(CVodeSetJacFn(mem_, sundials::jacobian_all), "CVodeSetJacFn")) return false;
    } else {
      nls_ = SUNNonlinSol_FixedPoint(w_.y, 0, w_.ctx);
      if (!nls_) return check(-1, "SUNNonlinSol_FixedPoint");
      if (!check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver")) return false;
    }
    return true;
  }

  void reset(double t, const double* y) override {
    std::copy(y, y + N_VGetLength_Serial(w_.y), w_.data());
    CVodeReInit(mem_, t, w_.y);
  }

  int advance(double t, double dt, double* y, std::string* message) override {
    double tout = t + dt, tret = t;
    CVodeSetStopTime(mem_, tout);
    int flag = CVode(mem_, tout, w_.y, &tret, CV_NORMAL);
    if (flag < 0) {
      *message = w_.last_error;
      return flag;
    }
    std::copy(w_.data(), w_.data() + N_VGetLength_Serial(w_.y), y);
    return 0;
  }

  std::string name() const override { return bdf_ ? "cvode_bdf" : "cvode_adams"; }

 private:
  sundials::Workspace w_;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  bool bdf_ = false;
};

}  // namespace

std::unique_ptr<Integrator> make_cvode(const spec::Integrator& c, const OdeProblem& p,
                                       std::string* error) {
  auto it = std::make_unique<CvodeIntegrator>();
  if (!it->init(c, p, error)) return nullptr;
  return it;
}

}  // namespace sp::network
