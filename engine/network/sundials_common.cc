#include "engine/network/sundials_common.h"

#include <sunmatrix/sunmatrix_dense.h>

#include "engine/network/network.h"

namespace sp::network::sundials {

bool Workspace::init(int n, std::string* error) {
  if (SUNContext_Create(nullptr, &ctx) != 0) {
    *error = "SUNContext_Create failed";
    return false;
  }
  y = N_VNew_Serial(n, ctx);
  if (!y) {
    *error = "N_VNew_Serial failed";
    return false;
  }
  return true;
}

Workspace::~Workspace() {
  if (y) N_VDestroy(y);
  if (ctx) SUNContext_Free(&ctx);
}

static NetworkSim* sim_of(void* p) { return static_cast<NetworkSim*>(p); }

int rhs_all(double t, N_Vector y, N_Vector ydot, void* user_data) {
  return sim_of(user_data)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

int rhs_nonstiff(double t, N_Vector y, N_Vector ydot, void* user_data) {
  return sim_of(user_data)->rhs_part(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), false);
}

int rhs_stiff(double t, N_Vector y, N_Vector ydot, void* user_data) {
  return sim_of(user_data)->rhs_part(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), true);
}

static int dense_jacobian(double t, N_Vector y, SUNMatrix J, void* user_data, bool stiff_only) {
  if (SUNMatGetID(J) != SUNMATRIX_DENSE) return -1;
  SUNMatZero(J);
  return sim_of(user_data)->jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J), stiff_only);
}

int jacobian_all(double t, N_Vector y, N_Vector, SUNMatrix J, void* user_data, N_Vector, N_Vector,
                 N_Vector) {
  return dense_jacobian(t, y, J, user_data, false);
}

int jacobian_stiff(double t, N_Vector y, N_Vector, SUNMatrix J, void* user_data, N_Vector,
                   N_Vector, N_Vector) {
  return dense_jacobian(t, y, J, user_data, true);
}

void store_error(int code, const char* module, const char* function, char* msg, void* eh_data) {
  auto* w = static_cast<Workspace*>(eh_data);
  w->last_error = std::string(module ? module : "") + "/" + (function ? function : "") + ": " +
                  (msg ? msg : "") + " (code " + std::to_string(code) + ")";
}

}  // namespace sp::network::sundials
