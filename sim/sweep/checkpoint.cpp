#include "sim/sweep/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/base/csv.h"
#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/sweep/records.h"

namespace loopscope {

namespace {

namespace fs = std::filesystem;

constexpr auto kSyncInterval = std::chrono::seconds(1);

std::string join(const std::string& dir, const char* name) {
  return (fs::path(dir) / name).string();
}

// Appends all of `data` to the open log `fd` (write() may write less, or be interrupted by a
// signal). The checkpoint's two files are append logs, not files written whole.
Status write_all(int fd, std::string_view data, const std::string& path) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return write_error(path, errno);
    }
    data.remove_prefix(static_cast<size_t>(n));
  }
  return Status::Ok();
}

Status read_whole(const std::string& path, std::string* out) {
  return read_file(path, limits::kMaxSweepFileBytes, "a checkpoint file", out);
}

int64_t shard_slot(const ShardSpec& shard, int64_t cell) { return cell / shard.count; }

// Whether `rows` (nconf lines, each with its "\n") are exactly cell `cell`'s runs as the
// grid defines them, all fields valid.
bool valid_cell_runs(const SweepManifest& m, int64_t cell, std::string_view rows) {
  std::vector<RunRecord> records;
  if (!parse_runs_csv(runs_csv_header(m.grid) + std::string(rows), "checkpoint", m.grid, &records)
           .ok()) {
    return false;
  }
  const auto nconf = static_cast<int64_t>(m.grid.configs.size());
  if (static_cast<int64_t>(records.size()) != nconf) return false;
  const SweepCell c = sweep_cell(m.grid, cell);
  const uint64_t seed = cell_seed(m.seed, c.spec, c.trial);
  for (int64_t k = 0; k < nconf; ++k) {
    const RunRecord& r = records[static_cast<size_t>(k)];
    if (r.run != cell * nconf + k || r.cell != cell || r.vehicles != c.spec.vehicles ||
        r.obstacles != c.spec.obstacles || r.pattern != c.spec.pattern || r.trial != c.trial ||
        r.config != m.grid.configs[static_cast<size_t>(k)] || r.seed != seed) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::string checkpoint_dir(const std::string& out_dir) {
  return join(out_dir.empty() ? "." : out_dir, kCheckpointDirName);
}

Status check_checkpoint_use(const std::string& out_dir, const SweepManifest& manifest,
                            bool resume) {
  const std::string dir = checkpoint_dir(out_dir);
  std::error_code ec;
  if (!fs::exists(dir, ec)) return Status::Ok();
  if (!resume) {
    return Status::InvalidArgument(dir + " holds the finished runs of an interrupted sweep: continue it " +
                         "with --resume, or remove " + dir + " to start over");
  }
  const std::string name = join(dir, "manifest.json");
  std::string text;
  if (Status s = read_whole(name, &text); !s.ok()) {
    return Status::InvalidArgument("cannot resume: " + s.message() + " (remove " + dir + " to start over)");
  }
  SweepManifest theirs;
  if (Status s = parse_sweep_manifest(text, name, &theirs); !s.ok()) {
    return Status::InvalidArgument("cannot resume: " + s.message() + " (remove " + dir + " to start over)");
  }
  std::string what = sweep_difference(manifest, theirs);
  if (what.empty() && theirs.shard.index != manifest.shard.index) {
    what = "the shard (" + theirs.shard.str() + " vs " + manifest.shard.str() + ")";
  }
  if (!what.empty()) {
    return Status::InvalidArgument("cannot resume: " + name + ": " + what +
                         " differs from this sweep's: the checkpoint is another sweep's (give " +
                         "the same flags as the interrupted sweep, or remove " + dir +
                         " to start over)");
  }
  return Status::Ok();
}

SweepCheckpoint::SweepCheckpoint(std::string dir, const SweepManifest& manifest)
    : dir_(std::move(dir)),
      manifest_(manifest),
      cells_(static_cast<size_t>(manifest.shard.cells_in(manifest.grid.cell_count()))),
      last_sync_(std::chrono::steady_clock::now()) {}

SweepCheckpoint::~SweepCheckpoint() {
  if (runs_fd_ >= 0) ::close(runs_fd_);
  if (vehicles_fd_ >= 0) ::close(vehicles_fd_);
}

SweepCheckpoint::Cell& SweepCheckpoint::cell_slot(int64_t cell) {
  return cells_[static_cast<size_t>(shard_slot(manifest_.shard, cell))];
}
const SweepCheckpoint::Cell& SweepCheckpoint::cell_slot(int64_t cell) const {
  return cells_[static_cast<size_t>(shard_slot(manifest_.shard, cell))];
}

bool SweepCheckpoint::has_cell(int64_t cell) const {
  return manifest_.shard.contains_cell(cell) && cell < manifest_.grid.cell_count() &&
         cell_slot(cell).done;
}

int64_t SweepCheckpoint::runs_done() const {
  return cells_done_ * static_cast<int64_t>(manifest_.grid.configs.size());
}

Status SweepCheckpoint::open_files(int64_t runs_size, int64_t vehicles_size) {
  const std::string runs = join(dir_, "runs.csv"), vehicles = join(dir_, "vehicles.csv");
  runs_fd_ = ::open(runs.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (runs_fd_ < 0) return write_error(runs, errno);
  vehicles_fd_ = ::open(vehicles.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (vehicles_fd_ < 0) return write_error(vehicles, errno);
  // Cut off what follows the last whole cell (nothing, for a new checkpoint).
  if (::ftruncate(runs_fd_, runs_size) != 0) return write_error(runs, errno);
  if (::ftruncate(vehicles_fd_, vehicles_size) != 0) return write_error(vehicles, errno);
  runs_size_ = runs_size;
  vehicles_size_ = vehicles_size;
  return Status::Ok();
}

Status SweepCheckpoint::create(const std::string& out_dir, const SweepManifest& manifest,
                               std::unique_ptr<SweepCheckpoint>* out) {
  const std::string dir = checkpoint_dir(out_dir);
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (ec) return Status::IoError("cannot write " + dir + ": " + ec.message());
  if (Status s = create_directories(dir); !s.ok()) return s;
  std::unique_ptr<SweepCheckpoint> cp(new SweepCheckpoint(dir, manifest));
  if (Status s = write_file(join(dir, "manifest.json"), sweep_manifest_json(manifest)); !s.ok()) {
    return s;
  }
  if (Status s = cp->start_files(); !s.ok()) return s;
  *out = std::move(cp);
  return Status::Ok();
}

namespace {

// A cell whose runs.csv rows were found whole and valid: where they are in the text.
struct FoundCell {
  int64_t cell;
  size_t begin, end;
};

// The cells of the checkpoint's runs.csv, whole cells of valid rows up to the first that is
// not. *torn: something after them (a record cut by a kill, or not this sweep's rows).
std::vector<FoundCell> scan_runs(const std::string& text, const SweepManifest& manifest,
                                 size_t slots, bool* torn) {
  const std::string header = runs_csv_header(manifest.grid);
  const auto nconf = static_cast<int64_t>(manifest.grid.configs.size());
  std::vector<FoundCell> found;
  *torn = false;
  if (text.compare(0, header.size(), header) != 0) {
    *torn = !text.empty();
    return found;
  }
  std::vector<char> seen(slots, 0);
  size_t pos = header.size();
  while (pos < text.size()) {
    size_t end = pos;
    bool whole = true;
    for (int64_t k = 0; k < nconf && whole; ++k) {
      const size_t nl = text.find('\n', end);
      whole = nl != std::string::npos;
      if (whole) end = nl + 1;
    }
    int64_t cell = -1;
    if (whole) {
      const std::string_view rows = std::string_view(text).substr(pos, end - pos);
      const auto fields = split_csv_line(rows);
      whole = fields.size() > 1 && csv_int(fields[1], "", 0, "cell", &cell).ok() && cell >= 0 &&
              cell < manifest.grid.cell_count() && manifest.shard.contains_cell(cell) &&
              !seen[static_cast<size_t>(shard_slot(manifest.shard, cell))] &&
              valid_cell_runs(manifest, cell, rows);
    }
    if (!whole) {
      *torn = true;
      break;
    }
    seen[static_cast<size_t>(shard_slot(manifest.shard, cell))] = 1;
    found.push_back({cell, pos, end});
    pos = end;
  }
  return found;
}

// What of the checkpoint's vehicles.csv matches the found cells, in the same order.
struct VehiclesScan {
  bool header_ok = false;
  std::vector<int64_t> cell_end;  // for each kept cell, the offset just past its rows
  int64_t offset = 0;             // where the kept part ends
};

// Whether the next lines of `in` are exactly cell `cell`'s vehicle rows; *bytes counts them.
bool read_cell_vehicles(std::ifstream& in, const SweepManifest& manifest, int64_t cell,
                        size_t columns, int64_t* bytes) {
  const auto nconf = static_cast<int64_t>(manifest.grid.configs.size());
  const int vehicles = sweep_cell(manifest.grid, cell).spec.vehicles;
  std::string line;
  for (int64_t k = 0; k < nconf; ++k) {
    for (int v = 0; v < vehicles; ++v) {
      int64_t run = -1, vehicle = -1;
      if (!std::getline(in, line) || in.eof()) return false;
      const auto fields = split_csv_line(line);
      if (fields.size() != columns ||
          !csv_int(fields[kVehiclesCsvRunColumn], "", 0, "run", &run).ok() ||
          !csv_int(fields[kVehiclesCsvVehicleColumn], "", 0, "vehicle", &vehicle).ok() ||
          run != cell * nconf + k || vehicle != v) {
        return false;
      }
      *bytes += static_cast<int64_t>(line.size()) + 1;
    }
  }
  return true;
}

VehiclesScan scan_vehicles(const std::string& path, const SweepManifest& manifest,
                           const std::vector<FoundCell>& found) {
  const std::string header = vehicles_csv_header();
  VehiclesScan scan;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line) || in.eof() || line + "\n" != header) return scan;
  scan.header_ok = true;
  scan.offset = static_cast<int64_t>(header.size());
  const size_t columns = split_csv_line(header.substr(0, header.size() - 1)).size();
  for (const FoundCell& f : found) {
    int64_t bytes = 0;
    if (!read_cell_vehicles(in, manifest, f.cell, columns, &bytes)) break;
    scan.offset += bytes;
    scan.cell_end.push_back(scan.offset);
  }
  return scan;
}

}  // namespace

Status SweepCheckpoint::reopen(const std::string& out_dir, const SweepManifest& manifest,
                               std::unique_ptr<SweepCheckpoint>* out) {
  const std::string dir = checkpoint_dir(out_dir);
  const std::string runs_path = join(dir, "runs.csv"), vehicles_path = join(dir, "vehicles.csv");
  const std::string runs_header = runs_csv_header(manifest.grid);
  std::unique_ptr<SweepCheckpoint> cp(new SweepCheckpoint(dir, manifest));

  std::string text;
  if (fs::exists(runs_path)) {
    if (Status s = read_whole(runs_path, &text); !s.ok()) return s;
  }
  bool runs_torn = false;
  const std::vector<FoundCell> found = scan_runs(text, manifest, cp->cells_.size(), &runs_torn);
  const VehiclesScan vehicles = scan_vehicles(vehicles_path, manifest, found);
  const size_t kept = vehicles.cell_end.size();
  for (size_t k = 0; k < kept; ++k) {
    Cell& slot = cp->cell_slot(found[k].cell);
    slot.done = true;
    slot.runs_rows = text.substr(found[k].begin, found[k].end - found[k].begin);
    slot.vehicles_offset =
        k == 0 ? static_cast<int64_t>(vehicles_csv_header().size()) : vehicles.cell_end[k - 1];
    slot.vehicles_bytes = vehicles.cell_end[k] - slot.vehicles_offset;
    ++cp->cells_done_;
  }
  // Anything after the kept cells is cut off: a record torn by a kill, or cells whose rows
  // did not all reach the disk.
  std::error_code ec;
  const auto vehicles_size = fs::exists(vehicles_path, ec)
                                 ? static_cast<int64_t>(fs::file_size(vehicles_path, ec))
                                 : int64_t{0};
  cp->dropped_ = static_cast<int64_t>(found.size() - kept) + (runs_torn ? 1 : 0);
  if (cp->dropped_ == 0 && vehicles.header_ok && vehicles_size > vehicles.offset) cp->dropped_ = 1;

  if (!vehicles.header_ok || text.compare(0, runs_header.size(), runs_header) != 0) {
    // No usable header: start both files again (nothing was kept).
    for (Cell& c : cp->cells_) c = Cell{};
    cp->cells_done_ = 0;
    if (Status s = cp->start_files(); !s.ok()) return s;
  } else {
    const size_t runs_keep = kept > 0 ? found[kept - 1].end : runs_header.size();
    if (Status s = cp->open_files(static_cast<int64_t>(runs_keep), vehicles.offset); !s.ok()) {
      return s;
    }
  }
  *out = std::move(cp);
  return Status::Ok();
}

Status SweepCheckpoint::start_files() {
  if (Status s = open_files(0, 0); !s.ok()) return s;
  const std::string runs_header = runs_csv_header(manifest_.grid);
  const std::string vehicles_header = vehicles_csv_header();
  if (Status s = write_all(vehicles_fd_, vehicles_header, join(dir_, "vehicles.csv")); !s.ok()) {
    return s;
  }
  if (Status s = write_all(runs_fd_, runs_header, join(dir_, "runs.csv")); !s.ok()) return s;
  runs_size_ = static_cast<int64_t>(runs_header.size());
  vehicles_size_ = static_cast<int64_t>(vehicles_header.size());
  return Status::Ok();
}

Status SweepCheckpoint::append(int64_t cell, std::string_view runs_rows,
                               std::string_view vehicles_rows) {
  const std::string runs = join(dir_, "runs.csv"), vehicles = join(dir_, "vehicles.csv");
  Status s = write_all(vehicles_fd_, vehicles_rows, vehicles);
  if (s.ok()) s = write_all(runs_fd_, runs_rows, runs);
  if (!s.ok()) {
    // Leave whole cells only (best effort: reopen() cuts off a torn record anyway).
    (void)!::ftruncate(vehicles_fd_, vehicles_size_);
    (void)!::ftruncate(runs_fd_, runs_size_);
    return s;
  }
  Cell& slot = cell_slot(cell);
  slot.done = true;
  slot.runs_rows.assign(runs_rows);
  slot.vehicles_offset = vehicles_size_;
  slot.vehicles_bytes = static_cast<int64_t>(vehicles_rows.size());
  vehicles_size_ += static_cast<int64_t>(vehicles_rows.size());
  runs_size_ += static_cast<int64_t>(runs_rows.size());
  ++cells_done_;
  if (std::chrono::steady_clock::now() - last_sync_ >= kSyncInterval) return sync();
  return Status::Ok();
}

Status SweepCheckpoint::sync() {
  last_sync_ = std::chrono::steady_clock::now();
  // Vehicles first: a cell's run rows on disk then imply its vehicle rows are.
  if (vehicles_fd_ >= 0 && ::fsync(vehicles_fd_) != 0) {
    return write_error(join(dir_, "vehicles.csv"), errno);
  }
  if (runs_fd_ >= 0 && ::fsync(runs_fd_) != 0) return write_error(join(dir_, "runs.csv"), errno);
  return Status::Ok();
}

std::string SweepCheckpoint::runs_csv() const {
  std::string text = runs_csv_header(manifest_.grid);
  for (const Cell& c : cells_) text += c.runs_rows;
  return text;
}

Status SweepCheckpoint::write_vehicles_csv(OutputStream* out, const std::atomic<bool>* stop,
                                           bool* stopped) const {
  *stopped = false;
  const std::string path = join(dir_, "vehicles.csv");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::IoError("cannot read " + path + ": " + std::strerror(errno));
  out->write(vehicles_csv_header());
  std::string chunk;
  Status status;
  for (const Cell& c : cells_) {
    if (stop && stop->load(std::memory_order_relaxed)) {
      *stopped = true;
      break;
    }
    chunk.resize(static_cast<size_t>(c.vehicles_bytes));
    size_t got = 0;
    while (got < chunk.size()) {
      const ssize_t n = ::pread(fd, chunk.data() + got, chunk.size() - got,
                                static_cast<off_t>(c.vehicles_offset) + static_cast<off_t>(got));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        status = Status::IoError("cannot read " + path + ": " +
                               (n < 0 ? std::strerror(errno) : "the file is shorter than written"));
        break;
      }
      got += static_cast<size_t>(n);
    }
    if (!status.ok()) break;
    out->write(chunk);
  }
  ::close(fd);
  return status;
}

Status SweepCheckpoint::remove() {
  if (runs_fd_ >= 0) ::close(runs_fd_);
  if (vehicles_fd_ >= 0) ::close(vehicles_fd_);
  runs_fd_ = vehicles_fd_ = -1;
  std::error_code ec;
  fs::remove_all(dir_, ec);
  if (ec) return Status::IoError("cannot remove " + dir_ + ": " + ec.message());
  return Status::Ok();
}

}  // namespace loopscope
