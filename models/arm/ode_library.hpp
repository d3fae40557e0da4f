#pragma once
// Process-wide initialisation of the Open Dynamics Engine, reference counted.
//
// ODE wants dInitODE2() once before any world exists and dCloseODE() once after the last one is
// gone. Every object that owns ODE handles holds an OdeLibrary: the first one alive initialises
// the library, the last one destroyed closes it, so tests and runs can build and drop arms in any
// order. The counter behind it is the only global state in bcisim_arm (DESIGN.md: no globals, no
// singletons; this one is forced by ODE's own global state). A mutex makes it safe to build arms
// on several threads; one arm must still be stepped by one thread at a time.
//
// Each construction also calls dAllocateODEDataForThread(dAllocateMaskAll) for the calling
// thread (cheap when already done). Build an arm on the thread that steps it.
#include <stdexcept>
#include <string>

namespace bcisim::arm {

// What ODE reports through its error and debug handlers: an internal assertion (a body's
// quaternion that cannot be normalised, say, once a step has driven it to NaN) or a misuse of its
// API. ODE's own handlers print the message and call abort(), which no trial could survive, so
// the first OdeLibrary installs handlers that throw this instead (found by fuzz_urdf_loader,
// issue 17). An ODE call that threw leaves its world unusable: the caller discards it.
class OdeError : public std::runtime_error {
 public:
  explicit OdeError(const std::string& what) : std::runtime_error(what) {}
};

class OdeLibrary {
 public:
  OdeLibrary();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&);
  OdeLibrary& operator=(const OdeLibrary&) = default;   // both sides already hold a reference

  // False when dInitODE2 or dAllocateODEDataForThread failed; no ODE call may then be made.
  bool ok() const { return ok_; }

 private:
  bool ok_ = false;
};

}  // namespace bcisim::arm
