#include "commands.h"
#include "options.h"

#include <graspkit/app/batch.h>
#include <graspkit/common/error.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <thread>

#include <unistd.h>

namespace graspkit::cli {
namespace {

namespace fs = std::filesystem;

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
  add_environment_options(command, plan.environment);
  add_description_options(command, plan.descriptions);
  add_search_options(command, plan.search, "grasps per mesh (as for plan, or handover with --robots)");
  add_physics_options(command, plan.physics, true);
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
  hand_over_each(job, o.robots, o.bases,
                 command.count("--count") ? std::optional<int>(job.plan.search.count) : std::nullopt);
}

}  // namespace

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
