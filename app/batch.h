// Planning a whole data set (SPEC §11): a manifest of meshes, shards of it for many processes or machines,
// one result file per mesh written atomically, a status line per mesh, resumable. `graspkit batch` and the
// Python package's Dask runner do the same per-mesh work through batch_item().
#pragma once

#include "jobs.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace graspkit::app {

struct ManifestEntry {
  std::string mesh;  // as the manifest writes it
  std::string path;  // resolved against the manifest's folder
  std::string units = "m";
};

/// The manifest's entries: one mesh a line (relative to the manifest's folder), an optional second column
/// with its units (m, cm, mm); blank lines and lines starting with # are not entries. Throws Error naming the
/// file.
std::vector<ManifestEntry> read_manifest(const std::string& manifest);

struct BatchJob {
  PlanJob plan;          // everything but the mesh, for `plan`
  HandoverJob handover;  // for `handover` (when `robots` is set)
  bool handovers = false;
  std::string output;  // the folder
};

/// Makes `job` hand each mesh over between `robots` ("A[:HAND],B[:HAND]"; at `bases` when given) with its
/// plan's inputs, as `batch --robots` does: a hand-over tests its pair (--physics filter reports), and each
/// robot plans `count` grasps (none: the hand-over's own default).
void hand_over_each(BatchJob& job, const std::string& robots, const std::string& bases,
                    std::optional<int> count);

/// Plans entry `index` into `<output>/<index>.json` (the command's JSON plus `mesh` and `units`; written to a
/// temporary name and renamed), unless that file exists. Returns its status line: {index, mesh, status (ok,
/// error, skipped), error, time_ms}. Never throws for a bad mesh: that is an error line.
json batch_item(const BatchJob& job, const ManifestEntry& entry, std::size_t index);

/// Appends one status line (one write, so that lines of processes sharing a file do not interleave).
void append_status(const std::string& file, const json& line);

/// `status-<i>-of-<n>.jsonl` in `output`.
std::string status_file(const std::string& output, std::size_t shard, std::size_t shards);

}  // namespace graspkit::app
