#pragma once
// The CSV dialect of the sweep's files: comma-separated, one header line, "\n" line ends,
// no quoting (no field the project writes holds a comma, quote or line break; the writer
// asserts so). Numbers are locale-independent: doubles in shortest round-trip form
// (std::to_chars), so reading a file back gives bit-identical values and writing them again
// gives the same bytes. An undefined value (NaN) is an empty field.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/number_text.h"
#include "sim/base/status.h"

namespace loopscope {

// Builds one line of fields.
class CsvLine {
 public:
  CsvLine& add(std::string_view text);
  CsvLine& add(double value) { return add(std::string_view(shortest_number(value))); }
  CsvLine& add(int value) { return add(static_cast<int64_t>(value)); }
  CsvLine& add(int64_t value);
  CsvLine& add(uint64_t value);
  // The line with its "\n".
  std::string str() const { return text_ + "\n"; }

 private:
  std::string text_;
  bool first_ = true;
};

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_lines;  // the 1-based line number of each row in the file
};

// Parses `text` (the contents of file `name`, named in messages). Every row must have as many
// fields as the header. Errors read "name:line: ...". With `comments`, lines that start with
// '#' are skipped (the hand-typed files in assets/ carry their sources that way).
Status parse_csv(std::string_view text, const std::string& name, CsvTable* out,
                 bool comments = false);

// Splits one line (without its line end) at commas.
std::vector<std::string_view> split_csv_line(std::string_view line);

// Field readers: on failure the message reads "name:line: field 'column': <why>".
Status csv_int(std::string_view field, const std::string& name, int line, std::string_view column,
               int64_t* out);
Status csv_uint(std::string_view field, const std::string& name, int line, std::string_view column,
                uint64_t* out);
// Empty reads as NaN.
Status csv_double(std::string_view field, const std::string& name, int line,
                  std::string_view column, double* out);

}  // namespace loopscope
