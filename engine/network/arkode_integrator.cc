// ARKODE: explicit Runge-Kutta (ERKStep), diagonally implicit or ImEx (ARKStep), with a
// fixed or adaptive step. The default (explicit, fixed step equal to the co-simulation
// step) takes exactly one classical RK4 step per co-simulation step in ARK_ONE_STEP mode:
// no re-initialisation, no interpolation, no step-size control overhead.
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>

#include "engine/network/sundials_common.h"

namespace sp::network {
namespace {

using Method = spec::Integrator::Method;

// The classical fourth-order Runge-Kutta tableau (no embedding: fixed steps only).
ARKodeButcherTable classical_rk4() {
  double c[4] = {0.0, 0.5, 0.5, 1.0};
  double A[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1.0, 0};
  double b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
  return ARKodeButcherTable_Create(4, 4, 0, c, A, b, nullptr);
}

class ArkodeIntegrator : public Integrator {
 public:
  ~ArkodeIntegrator() override {
    if (mem_) (erk_ ? ERKStepFree : ARKStepFree)(&mem_);
    if (ls_) SUNLinSolFree(ls_);
    if (A_) SUNMatDestroy(A_);
  }

  bool init(const spec::Integrator& c, const OdeProblem& p, std::string* error) {
    method_ = c.method;
    erk_ = c.method == Method::ArkodeErk;
    fixed_ = c.fixed_step;
    adaptive_ = c.adaptive;
    if (!w_.init(p.n, error)) return false;
    N_VConst(0.0, w_.y);
    auto check = [&](int flag, const char* what) {
      if (flag >= 0) return true;
      *error = std::string(what) + " failed: " + w_.last_error;
      return false;
    };
    if (erk_) {
      mem_ = ERKStepCreate(sundials::rhs_all, 0.0, w_.y, w_.ctx);
      if (!mem_) return check(-1, "ERKStepCreate");
      ERKStepSetErrHandlerFn(mem_, sundials::store_error, &w_);
      if (!check(ERKStepSetUserData(mem_, p.sim), "ERKStepSetUserData")) return false;
      if (!check(ERKStepSetMaxNumSteps(mem_, 200000), "ERKStepSetMaxNumSteps")) return false;
      if (!adaptive_) {
        ARKodeButcherTable B = classical_rk4();
        int flag = ERKStepSetTable(mem_, B);
        ARKodeButcherTable_Free(B);
        if (!check(flag, "ERKStepSetTable")) return false;
      } else if (!check(ERKStepSStolerances(mem_, c.rtol, c.atol), "ERKStepSStolerances")) {
        return false;
      }
      return true;
    }
    bool imex = c.method == Method::ArkodeImex;
    if (imex && !p.has_stiff) {
      *error = "arkode_imex needs a stiff part (a custom or plugin oscillator); use arkode_erk";
      return false;
    }
    mem_ = imex ? ARKStepCreate(sundials::rhs_nonstiff, sundials::rhs_stiff, 0.0, w_.y, w_.ctx)
                : ARKStepCreate(nullptr, sundials::rhs_all, 0.0, w_.y, w_.ctx);
    if (!mem_) return check(-1, "ARKStepCreate");
    ARKStepSetErrHandlerFn(mem_, sundials::store_error, &w_);
    if (!check(ARKStepSetUserData(mem_, p.sim), "ARKStepSetUserData")) return false;
    if (!check(ARKStepSetMaxNumSteps(mem_, 200000), "ARKStepSetMaxNumSteps")) return false;
    if (!check(ARKStepSStolerances(mem_, c.rtol, c.atol), "ARKStepSStolerances")) return false;
    A_ = SUNDenseMatrix(p.n, p.n, w_.ctx);
    ls_ = SUNLinSol_Dense(w_.y, A_, w_.ctx);
    if (!A_ || !ls_) return check(-1, "SUNLinSol_Dense");
    if (!check(ARKStepSetLinearSolver(mem_, ls_, A_), "ARKStepSetLinearSolver")) return false;
    if (p.jacobian && !check(ARKStepSetJacFn(mem_, imex ? sundials::jacobian_stiff : sundials::jacobian_all),
                             "ARKStepSetJacFn"))
      return false;
    if (!adaptive_ && fixed_ > 0 && !check(ARKStepSetFixedStep(mem_, fixed_), "ARKStepSetFixedStep"))
      return false;
    return true;
  }

  void reset(double t, const double* y) override {
    std::copy(y, y + N_VGetLength_Serial(w_.y), w_.data());
    (erk_ ? ERKStepReset : ARKStepReset)(mem_, t, w_.y);
  }

  int advance(double t, double dt, double* y, std::string* message) override {
    double tout = t + dt, tret = t;
    int flag;
    if (erk_ && !adaptive_) {
      double h = fixed_ > 0 ? fixed_ : dt;
      if (h != h_set_) {
        ERKStepSetFixedStep(mem_, h);
        h_set_ = h;
      }
      if (h == dt) {
        // Measured with SUNDIALS 6.4: without a reset ERKStep evaluates only 3 right-hand
        // sides per step after the first with this (non-FSAL) tableau and differs from
        // classical RK4 (170x its error on dw/dt = -20 w); a reset costs about 0.5 us and
        // makes every step exactly classical RK4 from (t, y).
        std::copy(y, y + N_VGetLength_Serial(w_.y), w_.data());
        ERKStepReset(mem_, t, w_.y);
        flag = ERKStepEvolve(mem_, tout, w_.y, &tret, ARK_ONE_STEP);
      } else {
        ERKStepSetStopTime(mem_, tout);
        flag = ERKStepEvolve(mem_, tout, w_.y, &tret, ARK_NORMAL);
      }
    } else if (erk_) {
      ERKStepSetStopTime(mem_, tout);
      flag = ERKStepEvolve(mem_, tout, w_.y, &tret, ARK_NORMAL);
    } else {
      ARKStepSetStopTime(mem_, tout);
      flag = ARKStepEvolve(mem_, tout, w_.y, &tret, ARK_NORMAL);
    }
    if (flag < 0) {
      *message = w_.last_error;
      return flag;
    }
    std::copy(w_.data(), w_.data() + N_VGetLength_Serial(w_.y), y);
    return 0;
  }

  // ARKODE reuses a right-hand side from the previous step as the next first stage. After a
  // jump of the held inputs that value is stale, so adaptive methods restart there; the
  // fixed-step RK4 path resets before every step (see advance()).
  bool restarts_on_input_jump() const override { return !(erk_ && !adaptive_); }
  std::string name() const override {
    return method_ == Method::ArkodeErk ? "arkode_erk" : method_ == Method::ArkodeDirk ? "arkode_dirk" : "arkode_imex";
  }

 private:
  sundials::Workspace w_;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  Method method_ = Method::ArkodeErk;
  bool erk_ = true, adaptive_ = false;
  double fixed_ = 0.0, h_set_ = 0.0;
};

}  // namespace

std::unique_ptr<Integrator> make_arkode(const spec::Integrator& c, const OdeProblem& p,
                                        std::string* error) {
  auto it = std::make_unique<ArkodeIntegrator>();
  if (!it->init(c, p, error)) return nullptr;
  return it;
}

}  // namespace sp::network
