# bcisim_kernel: time, event queue and simulator, random streams, event log. Depends on nothing.
bcisim_library(bcisim_kernel
  time.cpp
  simulator.cpp
  random.cpp
  json_text.cpp
  event_log.cpp)
