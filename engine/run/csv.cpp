#include "engine/run/csv.hpp"

#include <stdexcept>

namespace bcisim::run {

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += "\"\"";
    else out.push_back(c);
  }
  return out + "\"";
}

std::size_t CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return npos;
}

CsvTable parse_csv(std::string_view text, const std::string& where) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::size_t> record_lines;  // 1-based line where each record starts
  std::vector<std::string> record;
  std::string field;
  bool in_quotes = false, field_was_quoted = false, record_open = false;
  int line = 1, record_line = 1;
  auto end_field = [&] {
    record.push_back(std::move(field));
    field.clear();
    field_was_quoted = false;
  };
  auto end_record = [&] {
    end_field();
    records.push_back(std::move(record));
    record_lines.push_back(static_cast<std::size_t>(record_line));
    record.clear();
    record_open = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (!record_open) {
      record_open = true;
      record_line = line;
    }
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field.push_back('"');
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (c == '\n') ++line;
        field.push_back(c);
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty() || field_was_quoted)
        throw std::runtime_error(where + ":" + std::to_string(line) + ": a quote inside an unquoted field");
      in_quotes = true;
      field_was_quoted = true;
    } else if (c == ',') {
      end_field();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      // the \n ends the record
    } else if (c == '\n') {
      end_record();
      ++line;
    } else {
      if (field_was_quoted) throw std::runtime_error(where + ":" + std::to_string(line) + ": text after a closing quote");
      field.push_back(c);
    }
  }
  if (in_quotes) throw std::runtime_error(where + ":" + std::to_string(record_line) + ": a quoted field is not closed");
  if (record_open) end_record();
  if (records.empty()) throw std::runtime_error(where + ": no header row");
  CsvTable table;
  table.header = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.header.size()) {
      throw std::runtime_error(where + ":" + std::to_string(record_lines[r]) + ": " + std::to_string(records[r].size()) +
                               " fields, the header has " + std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(records[r]));
  }
  return table;
}

}  // namespace bcisim::run
