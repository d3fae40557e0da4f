#pragma once
// RAII owners for the SUNDIALS C handles used by DcMotor (DESIGN.md, "Style": RAII around every
// C handle). Each handle is a std::unique_ptr with a deleter that calls the matching SUNDIALS
// destroy function, so a half-built solver (allocation failure midway) still frees what it got.
//
// Destruction order matters: CVODE memory refers to the linear solver, matrix and vectors, and
// everything refers to the SUNContext. Holders must declare the context first and the CVODE
// memory last (members are destroyed in reverse declaration order).
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <memory>
#include <type_traits>

namespace bcisim::plant {

struct SunContextDeleter {
  void operator()(std::remove_pointer_t<SUNContext> * ctx) const {
    SUNContext c = ctx;
    SUNContext_Free(&c);
  }
};
struct NVectorDeleter {
  void operator()(std::remove_pointer_t<N_Vector> * v) const { N_VDestroy(v); }
};
struct SunMatrixDeleter {
  void operator()(std::remove_pointer_t<SUNMatrix> * m) const { SUNMatDestroy(m); }
};
struct SunLinearSolverDeleter {
  void operator()(std::remove_pointer_t<SUNLinearSolver> * ls) const { SUNLinSolFree(ls); }
};
struct CvodeMemoryDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using SunContextHandle = std::unique_ptr<std::remove_pointer_t<SUNContext>, SunContextDeleter>;
using NVectorHandle = std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter>;
using SunMatrixHandle = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, SunMatrixDeleter>;
using SunLinearSolverHandle =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SunLinearSolverDeleter>;
using CvodeMemoryHandle = std::unique_ptr<void, CvodeMemoryDeleter>;

}  // namespace bcisim::plant
