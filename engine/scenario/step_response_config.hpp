#pragma once
// The plant_step experiment: the motor at rest, a voltage step, the speed response.

#include "engine/scenario/schema.hpp"

namespace bcisim::scenario {

struct StepResponseConfig {
  double voltage = 1.0;       // V
  double duration = 3.0;      // s
  double start_time = 0.1;    // s
  double trace_every = 0.01;  // s
  bool trace = false;

  bool operator==(const StepResponseConfig&) const = default;
};

template <class V>
void visit_fields(V& v, StepResponseConfig& c) {
  v.number("voltage", c.voltage,
           {.unit = "V", .min = -1000, .max = 1000, .doc = "Amplitude of the armature voltage step"});
  v.number("duration", c.duration,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 3600,
            .doc = "Simulated time of the run"});
  v.number("start_time", c.start_time,
           {.unit = "s", .min = 0, .max = 3600,
            .doc = "Time at which the voltage steps on; the motor is at rest before"});
  v.number("trace_every", c.trace_every,
           {.unit = "s", .min = 0, .min_exclusive = true, .max = 10,
            .doc = "Sampling interval of the optional trace"});
  v.boolean("trace", c.trace, {.doc = "Write trace.csv (time, voltage, current, speed)"});
}

}  // namespace bcisim::scenario
