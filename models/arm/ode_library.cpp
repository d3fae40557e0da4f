#include "models/arm/ode_library.hpp"

#include <ode/error.h>
#include <ode/odeinit.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace bcisim::arm {

namespace {

struct LibraryState {
  std::mutex mutex;
  long users = 0;
  bool initialised = false;
};

// Function-local static: constructed on first use, thread-safe since C++11.
LibraryState& library_state() {
  static LibraryState state;
  return state;
}

// ODE's error and debug handlers (dError, dDebug) must not return (ODE aborts if they do); this
// one throws, so the ODE call fails where it was made. ODE is C++ inside, compiled with
// exceptions, so the exception unwinds through its frames to our caller.
[[noreturn]] void throw_ode_error(int number, const char* format, va_list arguments) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, arguments);
  throw OdeError("ODE error " + std::to_string(number) + ": " + text);
}

bool acquire() {
  LibraryState& s = library_state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.users == 0) {
    s.initialised = dInitODE2(0) != 0;
    dSetErrorHandler(&throw_ode_error);
    dSetDebugHandler(&throw_ode_error);
  }
  ++s.users;
  return s.initialised && dAllocateODEDataForThread(dAllocateMaskAll) != 0;
}

void release() {
  LibraryState& s = library_state();
  std::lock_guard<std::mutex> lock(s.mutex);
  --s.users;
  if (s.users == 0 && s.initialised) {
    dCloseODE();
    s.initialised = false;
  }
}

}  // namespace

OdeLibrary::OdeLibrary() : ok_(acquire()) {}
OdeLibrary::OdeLibrary(const OdeLibrary&) : ok_(acquire()) {}
OdeLibrary::~OdeLibrary() { release(); }

}  // namespace bcisim::arm
