#include "sim/sweep/paper_data.h"

#include <fstream>
#include <sstream>

#include "sim/base/csv.h"

namespace loopscope {

const PaperRow* PaperData::find(int vehicles, int obstacles, Pattern pattern) const {
  for (const PaperRow& r : table1) {
    if (r.vehicles == vehicles && r.obstacles == obstacles && r.pattern == pattern) return &r;
  }
  return nullptr;
}

namespace {

Status check_header(const CsvTable& t, const std::string& name,
                    const std::vector<std::string>& expected) {
  if (t.header != expected) {
    std::string want;
    for (const std::string& c : expected) want += (want.empty() ? "" : ",") + c;
    return Status::Corrupt(name + ": the header must be " + want);
  }
  return Status::Ok();
}

Status read_values(const std::vector<std::string>& f, size_t first, const std::string& name,
                   int line, PaperValues* v) {
  if (Status s = csv_double(f[first], name, line, "travel_s", &v->travel_s); !s.ok()) return s;
  if (Status s = csv_double(f[first + 1], name, line, "wait_s", &v->wait_s); !s.ok()) return s;
  return csv_double(f[first + 2], name, line, "recalculations", &v->recalculations);
}

Status read_config(const std::string& field, const std::string& name, int line, int* id) {
  int64_t v = 0;
  if (Status s = csv_int(field, name, line, "config", &v); !s.ok()) return s;
  if (v < 1 || v > 6) {
    return Status::Corrupt(name + ":" + std::to_string(line) + ": field 'config': " + field +
                           " is not 1..6");
  }
  *id = static_cast<int>(v);
  return Status::Ok();
}

Status read_file(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ": cannot open the paper's table");
  std::ostringstream s;
  s << in.rdbuf();
  *text = s.str();
  return Status::Ok();
}

}  // namespace

Status parse_paper_table1(std::string_view text, const std::string& name, PaperData* out) {
  CsvTable t;
  if (Status s = parse_csv(text, name, &t, /*comments=*/true); !s.ok()) return s;
  if (Status s = check_header(
          t, name,
          {"vehicles", "obstacles", "pattern", "config", "travel_s", "wait_s", "recalculations"});
      !s.ok()) {
    return s;
  }
  std::vector<PaperRow> rows;
  std::vector<std::array<bool, 6>> seen;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& f = t.rows[i];
    const int line = t.row_lines[i];
    int64_t vehicles = 0, obstacles = 0;
    Pattern pattern;
    int id = 0;
    if (Status s = csv_int(f[0], name, line, "vehicles", &vehicles); !s.ok()) return s;
    if (Status s = csv_int(f[1], name, line, "obstacles", &obstacles); !s.ok()) return s;
    if (!parse_pattern(f[2], &pattern)) {
      return Status::Corrupt(name + ":" + std::to_string(line) + ": field 'pattern': '" + f[2] +
                             "' is not left-right, random or od");
    }
    if (Status s = read_config(f[3], name, line, &id); !s.ok()) return s;
    size_t r = 0;
    while (r < rows.size() && !(rows[r].vehicles == vehicles && rows[r].obstacles == obstacles &&
                                rows[r].pattern == pattern)) {
      ++r;
    }
    if (r == rows.size()) {
      rows.push_back({static_cast<int>(vehicles), static_cast<int>(obstacles), pattern, {}});
      seen.push_back({});
    }
    if (seen[r][static_cast<size_t>(id - 1)]) {
      return Status::Corrupt(name + ":" + std::to_string(line) + ": field 'config': config " +
                             f[3] + " of this row is listed twice");
    }
    seen[r][static_cast<size_t>(id - 1)] = true;
    if (Status s = read_values(f, 4, name, line, &rows[r].configs[static_cast<size_t>(id - 1)]);
        !s.ok()) {
      return s;
    }
  }
  for (size_t r = 0; r < rows.size(); ++r) {
    for (int id = 1; id <= 6; ++id) {
      if (!seen[r][static_cast<size_t>(id - 1)]) {
        return Status::Corrupt(name + ": row " + std::to_string(rows[r].vehicles) + "," +
                               std::to_string(rows[r].obstacles) + "," +
                               pattern_name(rows[r].pattern) + " lacks config " +
                               std::to_string(id));
      }
    }
  }
  out->table1 = std::move(rows);
  return Status::Ok();
}

Status parse_paper_table2(std::string_view text, const std::string& name, PaperData* out) {
  CsvTable t;
  if (Status s = parse_csv(text, name, &t, /*comments=*/true); !s.ok()) return s;
  if (Status s = check_header(t, name, {"config", "travel_s", "wait_s", "recalculations"});
      !s.ok()) {
    return s;
  }
  std::array<PaperValues, 6> values{};
  std::array<bool, 6> seen{};
  for (size_t i = 0; i < t.rows.size(); ++i) {
    int id = 0;
    if (Status s = read_config(t.rows[i][0], name, t.row_lines[i], &id); !s.ok()) return s;
    if (seen[static_cast<size_t>(id - 1)]) {
      return Status::Corrupt(name + ":" + std::to_string(t.row_lines[i]) +
                             ": field 'config': listed twice");
    }
    seen[static_cast<size_t>(id - 1)] = true;
    if (Status s =
            read_values(t.rows[i], 1, name, t.row_lines[i], &values[static_cast<size_t>(id - 1)]);
        !s.ok()) {
      return s;
    }
  }
  for (int id = 1; id <= 6; ++id) {
    if (!seen[static_cast<size_t>(id - 1)]) {
      return Status::Corrupt(name + ": lacks config " + std::to_string(id));
    }
  }
  out->table2 = values;
  return Status::Ok();
}

Status load_paper_data(const std::string& dir, PaperData* out) {
  PaperData data;
  std::string text;
  const std::string t1 = dir + "/table1.csv", t2 = dir + "/table2.csv";
  if (Status s = read_file(t1, &text); !s.ok()) return s;
  if (Status s = parse_paper_table1(text, t1, &data); !s.ok()) return s;
  if (Status s = read_file(t2, &text); !s.ok()) return s;
  if (Status s = parse_paper_table2(text, t2, &data); !s.ok()) return s;
  *out = std::move(data);
  return Status::Ok();
}

}  // namespace loopscope
