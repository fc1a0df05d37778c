// Shared SUNDIALS plumbing of the CVODE and ARKODE wrappers: the context and vector owned
// by one integrator, and C callbacks that forward to NetworkSim (never throwing).
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_matrix.h>

#include <string>

#include "engine/network/integrator.h"

namespace sp::network::sundials {

/// One SUNContext and the state vector of one integrator.
struct Workspace {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  std::string last_error;   ///< filled by the error handler instead of printing to stderr
  bool init(int n, std::string* error);
  ~Workspace();
  double* data() const { return N_VGetArrayPointer(y); }
};

/// f(t, y) of the whole network; user_data is the NetworkSim.
int rhs_all(double t, N_Vector y, N_Vector ydot, void* user_data);
/// The non-stiff (explicit) and stiff (implicit) parts for ImEx.
int rhs_nonstiff(double t, N_Vector y, N_Vector ydot, void* user_data);
int rhs_stiff(double t, N_Vector y, N_Vector ydot, void* user_data);
/// Dense Jacobian of the whole network (for CVODE BDF and ARKODE implicit/ImEx).
int jacobian_all(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* user_data, N_Vector,
                 N_Vector, N_Vector);
/// Dense Jacobian of the stiff part only.
int jacobian_stiff(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* user_data, N_Vector,
                   N_Vector, N_Vector);
/// Error handler storing SUNDIALS' message in the Workspace given as eh_data.
void store_error(int code, const char* module, const char* function, char* msg, void* eh_data);

}  // namespace sp::network::sundials
