// The integrator of the network's one state vector: CVODE (Adams, BDF), ARKODE (explicit,
// implicit, ImEx; fixed or adaptive step) or a hand-written RK4, behind one interface.
// Each instance owns its SUNDIALS context and memory; history is kept between steps
// (no re-initialisation per co-simulation step) and restarted only by reset().
#pragma once

#include <memory>
#include <string>

#include "dsl/spec/network.h"

namespace sp::network {

class NetworkSim;

/// The system an integrator solves: callbacks into the simulation, never throwing.
struct OdeProblem {
  int n = 0;
  NetworkSim* sim = nullptr;
  bool jacobian = false;   ///< an analytic Jacobian is available (implicit methods)
  bool has_stiff = false;  ///< some blocks go to the implicit part of ImEx
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Restarts the integrator at (t, y), dropping its history.
  virtual void reset(double t, const double* y) = 0;
  /// Advances from t to t + dt, writing the new state into y. Returns 0 or the solver's
  /// (negative) error code; `message` then says what failed.
  virtual int advance(double t, double dt, double* y, std::string* message) = 0;
  /// Method name for reports.
  virtual std::string name() const = 0;
  /// Whether the method keeps history (multistep, step-size control) that a jump of the
  /// held inputs invalidates: such methods restart at every step whose inputs changed.
  virtual bool restarts_on_input_jump() const { return true; }
};

/// Builds the integrator the scene chose; null with *error set when SUNDIALS refuses.
std::unique_ptr<Integrator> make_integrator(const spec::Integrator& config, const OdeProblem& p,
                                            std::string* error);

// The implementations (one file each).
std::unique_ptr<Integrator> make_cvode(const spec::Integrator&, const OdeProblem&, std::string*);
std::unique_ptr<Integrator> make_arkode(const spec::Integrator&, const OdeProblem&, std::string*);
std::unique_ptr<Integrator> make_rk4(const spec::Integrator&, const OdeProblem&, std::string*);

}  // namespace sp::network
