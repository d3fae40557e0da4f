#include "models/plant/root_locus_csv.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>

namespace bcisim::plant {

namespace {

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// JSON has no NaN/inf; non-finite values become null.
std::string json_number(double v) { return std::isfinite(v) ? number(v) : "null"; }

std::string json_complex_list(const std::vector<std::complex<double>>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) out += ", ";
    // Appended piecewise: "[" + std::string&& trips a GCC 12 -Wrestrict false positive.
    out += '[';
    out += json_number(v[i].real());
    out += ", ";
    out += json_number(v[i].imag());
    out += ']';
  }
  return out + "]";
}

}  // namespace

void write_root_locus_csv(std::ostream& out, const std::vector<RootLocusPoint>& locus) {
  out << "gain,branch,real,imag\n";
  for (const auto& point : locus) {
    for (std::size_t b = 0; b < point.poles.size(); ++b) {
      out << number(point.gain) << ',' << b << ',' << number(point.poles[b].real()) << ','
          << number(point.poles[b].imag()) << '\n';
    }
  }
}

void write_root_locus_features_json(std::ostream& out, const TransferFunction& open_loop,
                                    const StabilityMargin& margin, const std::optional<LoopDescription>& loop) {
  out << "{\n"
      << "  \"format\": \"bcisim-root-locus-features/1\",\n"
      << "  \"open_loop_poles\": " << json_complex_list(open_loop.poles()) << ",\n"
      << "  \"open_loop_zeros\": " << json_complex_list(open_loop.zeros()) << ",\n"
      << "  \"margin\": {\n"
      << "    \"ok\": " << (margin.ok ? "true" : "false") << ",\n"
      << "    \"gain\": " << json_number(margin.gain) << ",\n"
      << "    \"crossing_frequency_rad_s\": " << json_number(margin.crossing_frequency_rad_s)
      << ",\n"
      << "    \"poles_at_margin\": " << json_complex_list(margin.poles_at_margin) << ",\n"
      << "    \"error\": " << json_string(margin.error) << "\n"
      << "  }";
  if (loop) {
    out << ",\n  \"loop\": {\"lambda_per_s\": " << json_number(loop->lambda_per_s) << ", \"delta_t_s\": " << json_number(loop->delta_t_s)
        << ", \"coefficients\": " << json_string(loop->coefficients) << "}";
  }
  out << "\n}\n";
}

std::string root_locus_features_path(const std::string& csv_path) {
  const std::string ext = ".csv";
  std::string stem = csv_path;
  if (stem.size() >= ext.size() && stem.compare(stem.size() - ext.size(), ext.size(), ext) == 0)
    stem.resize(stem.size() - ext.size());
  return stem + ".features.json";
}

std::optional<std::string> write_root_locus_files(const std::string& csv_path,
                                                  const TransferFunction& open_loop,
                                                  const std::vector<RootLocusPoint>& locus,
                                                  const StabilityMargin& margin,
                                                  const std::optional<LoopDescription>& loop) {
  {
    std::ofstream csv(csv_path);
    if (!csv) return "cannot open " + csv_path + " for writing";
    write_root_locus_csv(csv, locus);
    if (!csv) return "write failed: " + csv_path;
  }
  const std::string json_path = root_locus_features_path(csv_path);
  std::ofstream json(json_path);
  if (!json) return "cannot open " + json_path + " for writing";
  write_root_locus_features_json(json, open_loop, margin, loop);
  if (!json) return "write failed: " + json_path;
  return std::nullopt;
}

}  // namespace bcisim::plant
