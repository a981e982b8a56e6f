// vbeltcore — RAII owners of the SUNDIALS 6 objects used by the dynamics and
// flag checking by name (private). Every object is freed in its destructor,
// the context last (members are destroyed in reverse order of declaration).
#pragma once

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "vbelt/core/error.hpp"

namespace vbelt::dynamics::detail {

struct ContextDeleter {
  void operator()(SUNContext* c) const {
    if (c && *c) SUNContext_Free(c);
    delete c;
  }
};
struct VectorDeleter {
  void operator()(_generic_N_Vector* v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(_generic_SUNMatrix* m) const { SUNMatDestroy(m); }
};
struct SolverDeleter {
  void operator()(_generic_SUNLinearSolver* s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const {
    if (mem) CVodeFree(&mem);
  }
};

using ContextPtr = std::unique_ptr<SUNContext, ContextDeleter>;
using VectorPtr = std::unique_ptr<_generic_N_Vector, VectorDeleter>;
using MatrixPtr = std::unique_ptr<_generic_SUNMatrix, MatrixDeleter>;
using SolverPtr = std::unique_ptr<_generic_SUNLinearSolver, SolverDeleter>;
using CvodePtr = std::unique_ptr<void, CvodeDeleter>;

inline ContextPtr make_context() {
  ContextPtr ctx(new SUNContext(nullptr));
  if (SUNContext_Create(nullptr, ctx.get()) != 0 || !*ctx)
    throw SolverError("SUNContext_Create failed", 0.0, "out of memory?");
  return ctx;
}

/// Name of a CVODE flag (CVodeGetReturnFlagName mallocs its result).
inline std::string cvode_flag_name(int flag) {
  char* s = CVodeGetReturnFlagName(flag);
  std::string name = s ? s : "unknown flag";
  std::free(s);
  return name;
}

/// Throw SolverError naming the call and the flag unless flag >= 0.
inline void check_cvode(int flag, const char* call, double t, const std::string& hint = "") {
  if (flag >= 0) return;
  throw SolverError(std::string(call) + " failed with " + cvode_flag_name(flag) + " (" + std::to_string(flag) +
                        ") at t = " + std::to_string(t) + " s",
                    t, hint);
}

}  // namespace vbelt::dynamics::detail
