#include "batch.h"

#include <graspkit/common/error.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

namespace graspkit::app {
namespace {

namespace fs = std::filesystem;

bool is_units(const std::string& word) { return word == "m" || word == "cm" || word == "mm"; }

std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// Writes `text` to `path` through a temporary name in the same folder and a rename: readers see the whole
// file or none.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary =
      path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw Error(temporary.string() + ": cannot write");
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary, error);
    throw Error(path.string() + ": cannot rename into place");
  }
}

}  // namespace

std::vector<ManifestEntry> read_manifest(const std::string& manifest) {
  std::ifstream in(manifest);
  if (!in) throw Error(manifest + ": cannot open for reading");
  const fs::path dir = fs::path(manifest).parent_path();
  std::vector<ManifestEntry> entries;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;
    ManifestEntry e;
    const std::size_t space = line.find_last_of(" \t");
    if (space != std::string::npos && is_units(line.substr(space + 1))) {
      e.units = line.substr(space + 1);
      line = trimmed(line.substr(0, space));
    }
    e.mesh = line;
    e.path = fs::path(line).is_absolute() ? line : (dir / line).string();
    entries.push_back(e);
  }
  return entries;
}

std::string status_file(const std::string& output, std::size_t shard, std::size_t shards) {
  return (fs::path(output) / ("status-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".jsonl"))
      .string();
}

void append_status(const std::string& file, const json& line) {
  const std::string text = line.dump() + "\n";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(file + ": cannot open for appending");
  const ssize_t written = ::write(fd, text.data(), text.size());
  ::close(fd);
  if (written != ssize_t(text.size())) throw Error(file + ": cannot append");
}

void hand_over_each(BatchJob& job, const std::string& robots, const std::string& bases,
                    std::optional<int> count) {
  job.handovers = true;
  HandoverJob& h = job.handover;
  h.robots = robots;
  h.bases = bases;
  h.height = job.plan.height;
  h.environment = job.plan.environment;
  h.environment_meshes = job.plan.environment_meshes;
  h.descriptions = job.plan.descriptions;
  h.physics = job.plan.physics;
  if (h.physics.mode == "filter") h.physics.mode = "report";  // a hand-over tests its pair
  const int own_count = h.search.count;
  h.search = job.plan.search;
  h.search.count = count.value_or(own_count);
}

json batch_item(const BatchJob& job, const ManifestEntry& entry, std::size_t index) {
  const fs::path out = fs::path(job.output) / (std::to_string(index) + ".json");
  json line = {
      {"index", index}, {"mesh", entry.mesh}, {"status", "ok"}, {"error", nullptr}, {"time_ms", 0.0}};
  if (fs::exists(out)) {
    line["status"] = "skipped";
    return line;
  }
  const auto start = std::chrono::steady_clock::now();
  try {
    json result;
    if (job.handovers) {
      HandoverJob h = job.handover;
      h.input = {entry.path, entry.units};
      result = run_handover(h);
    } else {
      PlanJob p = job.plan;
      p.input = {entry.path, entry.units};
      result = run_plan(p);
    }
    result["mesh"] = entry.mesh;
    result["units"] = entry.units;
    write_atomically(out, result.dump(2) + "\n");
  } catch (const std::bad_alloc&) {
    line["status"] = "error", line["error"] = entry.mesh + ": out of memory";
  } catch (const std::exception& e) {  // a bad mesh is a line, and the batch goes on
    line["status"] = "error", line["error"] = e.what();
  }
  line["time_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return line;
}

}  // namespace graspkit::app
