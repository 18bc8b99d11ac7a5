#include "sim/base/csv.h"

#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace loopscope {

CsvLine& CsvLine::add(std::string_view text) {
  // The dialect has no quoting; a field with a separator would shift every later column.
  assert(text.find_first_of(",\"\n\r") == std::string_view::npos &&
         "the project's CSV fields never hold separators");
  if (!first_) text_ += ',';
  text_ += text;
  first_ = false;
  return *this;
}

CsvLine& CsvLine::add(int64_t value) {
  std::array<char, 24> buf;
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return add(std::string_view(buf.data(), static_cast<size_t>(result.ptr - buf.data())));
}

CsvLine& CsvLine::add(uint64_t value) {
  std::array<char, 24> buf;
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return add(std::string_view(buf.data(), static_cast<size_t>(result.ptr - buf.data())));
}

std::vector<std::string_view> split_csv_line(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

Status parse_csv(std::string_view text, const std::string& name, CsvTable* out, bool comments) {
  CsvTable table;
  int line_no = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (comments && !line.empty() && line.front() == '#') continue;
    if (line.find('"') != std::string_view::npos) {
      return Status::Corrupt(name + ":" + std::to_string(line_no) +
                           ": quoted fields are not part of this CSV dialect");
    }
    std::vector<std::string> fields;
    for (std::string_view f : split_csv_line(line)) fields.emplace_back(f);
    if (table.header.empty()) {
      table.header = std::move(fields);
      continue;
    }
    if (line.empty()) {
      return Status::Corrupt(name + ":" + std::to_string(line_no) + ": empty line");
    }
    if (fields.size() != table.header.size()) {
      return Status::Corrupt(name + ":" + std::to_string(line_no) + ": " +
                           std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(fields));
    table.row_lines.push_back(line_no);
  }
  if (table.header.empty()) return Status::Corrupt(name + ": empty file (no header line)");
  *out = std::move(table);
  return Status::Ok();
}

namespace {
Status field_error(const std::string& name, int line, std::string_view column,
                   std::string_view field, const char* why) {
  return Status::Corrupt(name + ":" + std::to_string(line) + ": field '" + std::string(column) +
                       "': '" + std::string(field) + "' " + why);
}
}  // namespace

Status csv_int(std::string_view field, const std::string& name, int line, std::string_view column,
               int64_t* out) {
  int64_t v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size()) {
    return field_error(name, line, column, field, "is not an integer");
  }
  *out = v;
  return Status::Ok();
}

Status csv_uint(std::string_view field, const std::string& name, int line, std::string_view column,
                uint64_t* out) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size()) {
    return field_error(name, line, column, field, "is not an unsigned integer");
  }
  *out = v;
  return Status::Ok();
}

Status csv_double(std::string_view field, const std::string& name, int line,
                  std::string_view column, double* out) {
  if (field.empty()) {
    *out = std::nan("");
    return Status::Ok();
  }
  if (field == "inf" || field == "-inf") {
    *out = field == "inf" ? INFINITY : -INFINITY;
    return Status::Ok();
  }
  double v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size()) {
    return field_error(name, line, column, field, "is not a number");
  }
  *out = v;
  return Status::Ok();
}

}  // namespace loopscope
