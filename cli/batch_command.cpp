#include "batch.h"
#include "commands.h"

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

namespace graspkit::cli {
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

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  std::size_t slash = text.find('/'), used_i = 0, used_n = 0;
  long long i = -1, n = -1;
  try {
    if (slash != std::string::npos) {
      i = std::stoll(text.substr(0, slash), &used_i);
      n = std::stoll(text.substr(slash + 1), &used_n);
    }
  } catch (const std::exception&) {
    n = -1;
  }
  if (slash == std::string::npos || used_i != slash || used_n != text.size() - slash - 1 || n < 1 || i < 0 ||
      i >= n)
    throw Error("--shard \"" + text + "\": give i/N with 0 <= i < N");
  return {std::size_t(i), std::size_t(n)};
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

namespace {

struct BatchOptions {
  BatchJob job;
  std::string manifest, robots, bases, shard;
  bool json = false;
};

// What a batch plans with: the options of plan (or of handover, with --robots).
void add_job_options(CLI::App& command, BatchOptions& o) {
  PlanJob& plan = o.job.plan;
  auto* hand = command.add_option("--hand", plan.hand, "as for plan (default barrett)");
  command.add_option("--hand-scale", plan.hand_scale, "as for plan");
  auto* robot = command.add_option("--robot", plan.robot, "as for plan: every mesh planned for this robot");
  auto* robots =
      command.add_option("--robots", o.robots, "as for handover: every mesh handed over between them");
  robot->excludes(hand)->excludes(robots);
  robots->excludes(hand);
  command.add_option("--base", plan.base, "as for plan")->needs(robot);
  command.add_option("--bases", o.bases, "as for handover")->needs(robots);
  command.add_option("--height", plan.height, "as for plan and handover");
  plan.environment.add_to(command);
  plan.descriptions.add_to(command);
  plan.search.add_to(command, "grasps per mesh (as for plan, or handover with --robots)");
  plan.physics.add_to(command, true);
}

// The job once parsed: a hand-over's settings from the shared ones; threads for `shards` processes at once.
void complete_job(BatchOptions& o, const CLI::App& command, std::size_t shards) {
  BatchJob& job = o.job;
  // Two shards on two cores each take one: a process per core beats threads sharing one.
  if (job.plan.search.threads == 0 && shards > 1) {
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    job.plan.search.threads = int(std::max<std::size_t>(1, cores / std::min(shards, cores)));
  }
  if (o.robots.empty()) return;
  job.handovers = true;
  HandoverJob& h = job.handover;
  h.robots = o.robots;
  h.bases = o.bases;
  h.height = job.plan.height;
  h.environment = job.plan.environment;
  h.descriptions = job.plan.descriptions;
  h.physics = job.plan.physics;
  if (h.physics.mode == "filter") h.physics.mode = "report";  // a hand-over tests its pair
  const int count = h.search.count;
  h.search = job.plan.search;
  if (command.count("--count") == 0) h.search.count = count;  // handover's own default
}

}  // namespace

BatchJob parse_batch_job(const std::vector<std::string>& args) {
  CLI::App app{"batch"};
  BatchOptions o;
  add_job_options(app, o);
  try {
    app.parse(std::vector<std::string>(args.rbegin(), args.rend()));  // CLI11 takes them last first
  } catch (const CLI::ParseError& e) {
    throw Error(std::string("batch options: ") + e.what());
  }
  complete_job(o, app, 1);
  return o.job;
}

void add_batch_command(CLI::App& app) {
  auto options = std::make_shared<BatchOptions>();
  CLI::App* command = app.add_subcommand("batch",
                                         "plan every mesh of a manifest (a path a line, optional units), one "
                                         "DIR/<line>.json each; shardable, resumable");
  command
      ->add_option("manifest", options->manifest,
                   "text file: a mesh path a line (relative to it), optionally its units")
      ->required();
  command->add_option("-o,--output", options->job.output, "folder for <k>.json and status-<i>-of-<N>.jsonl")
      ->required();
  add_job_options(*command, *options);
  command->add_option("--shard", options->shard, "i/N: only the lines k with k mod N = i (0-based)");
  command->add_flag("--json", options->json, "print the summary as JSON");
  command->callback([options, command] {
    std::size_t shard = 0, shards = 1;
    if (!options->shard.empty()) std::tie(shard, shards) = parse_shard(options->shard);
    const std::vector<ManifestEntry> entries = read_manifest(options->manifest);
    complete_job(*options, *command, shards);
    BatchJob& job = options->job;
    std::error_code error;
    fs::create_directories(job.output, error);
    if (!fs::is_directory(job.output)) throw Error(job.output + ": cannot create the output folder");
    const std::string status = status_file(job.output, shard, shards);

    std::vector<std::size_t> mine;
    for (std::size_t k = shard; k < entries.size(); k += shards) mine.push_back(k);
    const bool terminal = ::isatty(2);
    const auto start = std::chrono::steady_clock::now();
    std::size_t done = 0, planned = 0, failed = 0, skipped = 0;
    for (std::size_t k : mine) {
      const json line = batch_item(job, entries[k], k);
      append_status(status, line);
      ++done;
      if (line["status"] == "error")
        ++failed;
      else if (line["status"] == "skipped")
        ++skipped;
      else
        ++planned;
      if (terminal) {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double rate = planned > 0 ? planned / seconds : 0;
        const double left = rate > 0 ? (mine.size() - done) / rate : 0;
        std::fprintf(stderr, "\r%zu/%zu meshes, %.2f/s, %.0f s left, %zu errors   ", done, mine.size(), rate,
                     left, failed);
      }
    }
    if (terminal) std::fprintf(stderr, "\n");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const json summary = {{"shard", shard},    {"shards", shards},   {"meshes", mine.size()},
                          {"ok", planned},     {"skipped", skipped}, {"errors", failed},
                          {"time_s", seconds}, {"status", status}};
    std::ostringstream text;
    text << "shard " << shard << "/" << shards << ": " << planned << " planned, " << skipped << " skipped, "
         << failed << " errors of " << mine.size() << " meshes in " << seconds << " s (" << status << ")\n";
    print_result(summary, options->json, text.str());
    if (failed > 0) throw ExitCode{1};  // every mesh was tried; some could not be planned
  });
}

}  // namespace graspkit::cli
