#pragma once
// What an experiment hands back to the run driver: the files of the output directory (as bytes
// or structures) and a human-readable summary. Computed entirely from the simulation (the event
// log and the traces), with no wall-clock reading, so the same scenario and seed give the same bytes.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/kernel/event_log.hpp"

namespace bcisim::run {

struct ExperimentOutput {
  nlohmann::ordered_json metrics;        // -> metrics.json (keys in insertion order)
  kernel::EventLog events;               // -> events.jsonl
  std::string trials_csv;                // -> trials.csv
  std::optional<std::string> trace_csv;  // -> trace.csv, when the scenario asks for it
  // Further files of the experiment, (name, bytes), e.g. root_locus.csv.
  std::vector<std::pair<std::string, std::string>> extra_files;
  std::string summary;                   // printed by the CLI
};

}  // namespace bcisim::run
