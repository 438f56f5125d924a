// A batch's per-mesh work: the manifest's entries (units, comments, paths resolved against it), the status
// file's name, one result file written and then skipped, a bad mesh an error line, status lines appended.
#include <graspkit/app/batch.h>
#include <graspkit/io/mesh_writer.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace graspkit::testing {
namespace {

namespace fs = std::filesystem;

TEST(Batch, ManifestItemsAndStatus) {
  const std::string dir = temp_dir("app-batch");
  io::write_mesh(dir + "/can.off", cylinder(0.03, 0.12, 24));
  std::ofstream(dir + "/list.txt") << "# meshes\n\ncan.off\n  missing.obj  mm \n" << dir << "/can.off cm\n";
  const std::vector<app::ManifestEntry> entries = app::read_manifest(dir + "/list.txt");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].mesh, "can.off");
  EXPECT_EQ(entries[0].path, (fs::path(dir) / "can.off").string());
  EXPECT_EQ(entries[0].units, "m");
  EXPECT_EQ(entries[1].mesh, "missing.obj");
  EXPECT_EQ(entries[1].units, "mm");
  EXPECT_EQ(entries[2].path, dir + "/can.off");
  EXPECT_EQ(app::status_file("out", 1, 4), (fs::path("out") / "status-1-of-4.jsonl").string());

  app::BatchJob job;
  job.output = dir + "/out";
  fs::create_directories(job.output);
  job.plan.search.count = 2;
  job.plan.search.threads = 1;
  const app::json first = app::batch_item(job, entries[0], 0);
  EXPECT_EQ(first["status"], "ok") << first.dump();
  std::ifstream in(job.output + "/0.json");
  const app::json result = app::json::parse(in);
  EXPECT_EQ(result["mesh"], "can.off");
  EXPECT_EQ(result["units"], "m");
  EXPECT_FALSE(result["grasps"].empty());
  EXPECT_EQ(app::batch_item(job, entries[0], 0)["status"], "skipped");
  const app::json bad = app::batch_item(job, entries[1], 1);
  EXPECT_EQ(bad["status"], "error");
  EXPECT_NE(bad["error"].get<std::string>().find("missing.obj"), std::string::npos);
  EXPECT_FALSE(fs::exists(job.output + "/1.json"));

  const std::string status = app::status_file(job.output, 0, 1);
  app::append_status(status, first);
  app::append_status(status, bad);
  std::ifstream lines(status);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) EXPECT_EQ(app::json::parse(line)["index"], n++);
  EXPECT_EQ(n, 2);
}

}  // namespace
}  // namespace graspkit::testing
