// The CLI end to end: the SPEC §7 keys, and bad input answered by one line on stderr and a status of 1-3.
#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <graspkit/io/mesh_writer.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace graspkit::testing {
namespace {

struct CliRun {
  int status = -1;
  std::string out, err;
};

CliRun run_cli(const std::string& args) {
  const std::string dir = temp_dir("cli-run");
  const std::string command = std::string(GRASPKIT_CLI) + " " + args + " >" + dir + "/out 2>" + dir + "/err";
  const int raw = std::system(command.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  r.out = slurp(dir + "/out");
  r.err = slurp(dir + "/err");
  return r;
}

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run_cli("--version").status, 0);
  for (const char* command : {"", "inspect ", "repair ", "split ", "decompose ", "quality ", "plan ",
                              "handover ", "hand ", "batch ", "export "}) {
    const CliRun r = run_cli(std::string(command) + "--help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << command;
  }
}

TEST(Cli, InspectJsonHasTheSpecKeys) {
  const CliRun r = run_cli("inspect " + data_path("tri_evo_bowl.obj") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"triangles", "vertices", "closed", "manifold", "outward", "volume", "area", "center_of_mass",
        "inertia", "principal_moments", "principal_axes", "bbox", "components", "genus"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["triangles"], 7910);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_EQ(j["inertia"].size(), 3u);
  EXPECT_EQ(j["principal_axes"][2].size(), 3u);
  EXPECT_GT(j["volume"].get<double>(), 0);
}

TEST(Cli, InspectUnitsScaleTheFigures) {
  const std::string path = temp_dir("cli-units") + "/box_mm.off";
  io::write_mesh(path, box(10, 20, 30));  // millimetres
  const auto j = nlohmann::json::parse(run_cli("inspect " + path + " --units mm --json").out);
  EXPECT_NEAR(j["volume"].get<double>(), 6e-6, 1e-20);
  EXPECT_NEAR(j["bbox"]["max"][2].get<double>(), 0.03, 1e-17);
}

TEST(Cli, RepairWritesAClosedOutwardMeshAndReportsChanges) {
  const std::string out = temp_dir("cli-repair") + "/mustard.ply";
  const CliRun r = run_cli("repair " + data_path("ycb_006_mustard_bottle.obj") + " -o " + out + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["changed"]["collapsed_faces_removed"], 2);
  EXPECT_TRUE(j["mesh"]["closed"].get<bool>());
  EXPECT_TRUE(j["mesh"]["manifold"].get<bool>());
  EXPECT_TRUE(j["mesh"]["outward"].get<bool>());
  const auto back = nlohmann::json::parse(run_cli("inspect " + out + " --json").out);
  EXPECT_EQ(back["volume"], j["mesh"]["volume"]);
}

TEST(Cli, OverlappingSolidsSplitAndResolveIntoTheirUnion) {
  // A cube and a bar through its side, never united (SPEC §13).
  const std::string dir = temp_dir("cli-overlap");
  io::write_mesh(dir + "/two.off",
                 testing::merged(testing::unit_cube(),
                                 testing::translated(testing::box(1, 1, 0.5), Vec3(0.5, 0.25, 0.25))));
  const CliRun cut =
      run_cli("split " + dir + "/two.off --plane 0.75,0.5,0.5,1,0.2,0.1 -o " + dir + "/cut --json");
  ASSERT_EQ(cut.status, 0) << cut.err;
  const auto parts = nlohmann::json::parse(cut.out);
  double sum = 0;
  for (const auto& part : parts["parts"]) {
    EXPECT_TRUE(part["closed"].get<bool>());
    sum += part["volume"].get<double>();
  }
  EXPECT_NEAR(sum, 1.5, 1e-14);
  const CliRun r =
      run_cli("repair " + dir + "/two.off --resolve-self-intersections -o " + dir + "/union.off --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["changed"]["self_intersecting_pairs_resolved"].get<int>(), 0);
  EXPECT_EQ(j["mesh"]["self_intersections"], 0);
  EXPECT_TRUE(j["mesh"]["outward"].get<bool>());
  EXPECT_NEAR(j["mesh"]["volume"].get<double>(), 1.5 - 0.5 * 0.75 * 0.5, 1e-14);
}

TEST(Cli, SplitWritesClosedPartsWhoseVolumesAddUp) {
  const std::string dir = temp_dir("cli-split");
  io::write_mesh(dir + "/glass.off", glass(32, 20));
  const CliRun r = run_cli("split " + dir + "/glass.off --plane 0,0,0.06,0,0,1 -o " + dir + "/cut --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["parts"].size(), 2u);
  double sum = 0;
  for (const auto& part : j["parts"]) {
    EXPECT_TRUE(part["closed"].get<bool>());
    EXPECT_TRUE(part["manifold"].get<bool>());
    EXPECT_TRUE(std::ifstream(part["file"].get<std::string>()).good());
    sum += part["volume"].get<double>();
  }
  EXPECT_NEAR(sum, j["input_volume"].get<double>(), 1e-12 * j["input_volume"].get<double>());
  EXPECT_GE(j["time_ms"].get<double>(), 0.0);
  const CliRun axis = run_cli("split " + dir + "/glass.off --axis 0 -o " + dir + "/axis --json");
  ASSERT_EQ(axis.status, 0) << axis.err;
  EXPECT_EQ(nlohmann::json::parse(axis.out)["parts"].size(), 2u);
  EXPECT_NE(run_cli("split " + dir + "/glass.off -o " + dir + "/none").status,
            0);  // neither --axis nor --plane
  EXPECT_NE(run_cli("split " + dir + "/glass.off --axis 0 --plane 0,0,0,0,0,1 -o " + dir + "/both").status,
            0);
}

TEST(Cli, SplitOfAFlawedScanRepairsItFirst) {
  // The mug's coincident vertices leave collapsed triangles and zero-volume fins: repaired, the parts are
  // manifold.
  const std::string dir = temp_dir("cli-split-scan");
  const CliRun r = run_cli("split " + data_path("ycb_025_mug.obj") + " --axis 1 -o " + dir + "/mug --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["repaired"]["collapsed_faces_removed"], 6);
  EXPECT_EQ(j["repaired"]["duplicate_faces_removed"], 6);
  double sum = 0;
  for (const auto& part : j["parts"]) {
    EXPECT_TRUE(part["closed"].get<bool>());
    EXPECT_TRUE(part["manifold"].get<bool>());
    sum += part["volume"].get<double>();
  }
  EXPECT_NEAR(sum, j["input_volume"].get<double>(), 1e-12 * j["input_volume"].get<double>());
}

TEST(Cli, DecomposeListsTheLeaves) {
  const std::string dir = temp_dir("cli-decompose");
  const CliRun r = run_cli("decompose " + data_path("tri_evo_bowl.obj") + " --depth 2 -o " + dir + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["components"].size(), 4u);
  for (const auto& c : j["components"]) {
    EXPECT_TRUE(c["closed"].get<bool>());
    EXPECT_EQ(c["path"].get<std::string>().size(), 5u);
  }
}

TEST(Cli, ConvexPartsAreTheSameForAnyThreadCount) {
  const std::string dir = temp_dir("cli-convex");
  io::write_mesh(dir + "/glass.off", glass(24, 6));
  std::array<nlohmann::json, 2> answers;
  std::array<std::string, 2> first_part;
  for (int threads : {1, 2}) {
    const std::string out = dir + "/t" + std::to_string(threads);
    const CliRun r = run_cli("decompose " + dir + "/glass.off --convex --max-parts 6 --threads " +
                             std::to_string(threads) + " -o " + out + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    answers[threads - 1] = nlohmann::json::parse(r.out);
    std::ifstream f(out + "/part0.off");
    first_part[threads - 1] = std::string(std::istreambuf_iterator<char>(f), {});
  }
  EXPECT_LE(answers[0]["parts"].get<int>(), 6);
  EXPECT_EQ(answers[0]["parts"], answers[1]["parts"]);
  EXPECT_EQ(answers[0]["max_concavity"], answers[1]["max_concavity"]);
  EXPECT_FALSE(first_part[0].empty());
  EXPECT_EQ(first_part[0], first_part[1]);
  for (const auto& file : answers[0]["files"]) EXPECT_TRUE(file["closed"].get<bool>());
}

TEST(Cli, QualityOfOneGraspAndOfABatch) {
  const std::string dir = temp_dir("cli-quality");
  const std::string flat =
      R"({"contacts": [{"position": [0.05, 0, 0], "normal": [1, 0, 0]}, {"position": [-0.05, 0, 0], "normal": [-1, 0, 0]}],)"
      R"( "mu": 1.0, "cone_edges": 8, "center": [0, 0, 0], "torque_scale": 0.05})";
  const std::string three =
      R"({"contacts": [{"position": [1, 0, 0], "normal": [1, 0, 0]}, {"position": [-0.5, 0.866, 0], "normal": [-0.5, 0.866, 0]},)"
      R"( {"position": [-0.5, -0.866, 0], "normal": [-0.5, -0.866, 0]}]})";
  std::ofstream(dir + "/one.json") << flat;
  std::ofstream(dir + "/batch.json") << "[" << flat << "," << three << "]";
  const CliRun one = run_cli("quality " + dir + "/one.json --json");
  ASSERT_EQ(one.status, 0) << one.err;
  const auto j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["status"], "degenerate");
  EXPECT_FALSE(j["force_closure"].get<bool>());
  for (const char* key : {"epsilon", "volume", "time_us"}) EXPECT_TRUE(j.contains(key)) << key;
  const auto batch = nlohmann::json::parse(run_cli("quality " + dir + "/batch.json --json").out);
  ASSERT_EQ(batch.size(), 2u);
  EXPECT_EQ(batch[1]["status"], "ok");
  EXPECT_GT(batch[1]["epsilon"].get<double>(), 0.0);
  // Shapes and values alike: exit 2 and one line naming the file and the grasp.
  const std::string contacts = R"("contacts": [{"position": [1, 0, 0], "normal": [1, 0, 0]}])";
  for (const std::string& bad :
       {std::string(R"({"contacts": [{"position": [0, 0]}]})"), "{" + contacts + R"(, "cone_edges": 8.5})",
        "{" + contacts + R"(, "mu": -1})", "{" + contacts + R"(, "torque_scale": 0})",
        "{" + contacts + R"(, "mu": "high"})",
        std::string(R"({"contacts": [{"position": [1, 0, 0], "normal": [0, 0, 0]}]})")}) {
    std::ofstream(dir + "/bad.json") << bad;
    const CliRun r = run_cli("quality " + dir + "/bad.json");
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("bad.json: grasp 0: "), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(Cli, PlanReportsRankedForceClosureGraspsAndWritesTheScene) {
  // The raw mustard scan (a fin and two collapsed triangles: repaired first) with the gripper.
  const std::string dir = temp_dir("cli-plan");
  const CliRun r = run_cli("plan " + data_path("ycb_006_mustard_bottle.obj") +
                           " --hand gripper3 --count 3 --seed 2 --scene " + dir + "/scene.obj --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["grasps"].size(), 3u);
  EXPECT_GT(j["candidates"].get<int>(), 100);
  EXPECT_GT(j["time_ms"].get<double>(), 0);
  double previous = 1e9;
  for (const auto& g : j["grasps"]) {
    EXPECT_TRUE(g["force_closure"].get<bool>());
    EXPECT_LE(g["quality"].get<double>(), previous);
    previous = g["quality"].get<double>();
    EXPECT_EQ(g["hand_pose"].size(), 4u);
    EXPECT_EQ(g["contacts"].size(), 3u);
    for (const auto& c : g["contacts"]) EXPECT_TRUE(c.contains("finger"));
  }
  std::ifstream scene(dir + "/scene.obj");
  const std::string text((std::istreambuf_iterator<char>(scene)), {});
  EXPECT_NE(text.find("o object"), std::string::npos);
  EXPECT_NE(text.find("o grasp2_finger_a"), std::string::npos);
  const CliRun bad = run_cli("plan " + data_path("ycb_006_mustard_bottle.obj") + " --hand no_such_hand");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no_such_hand"), std::string::npos);
}

TEST(Cli, HandDescribesAUrdfHandAndPlanReportsItsSoftPadContacts) {
  const std::string urdf = data_path("urdf/jaw_gripper.urdf");
  const CliRun r = run_cli("hand " + urdf + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto h = nlohmann::json::parse(r.out);
  EXPECT_EQ(h["palm"], "palm");
  EXPECT_TRUE(h["sidecar"].is_null());
  ASSERT_EQ(h["fingers"].size(), 1u);
  EXPECT_EQ(h["fingers"][0]["joint"], "left_slide");
  EXPECT_EQ(h["fingers"][0]["closing"], -1);
  bool mimic = false;
  for (const auto& j : h["joints"])
    if (j["name"] == "right_slide")
      mimic = j["mimic"]["joint"] == "left_slide" && j["mimic"]["multiplier"] == 1.0;
  EXPECT_TRUE(mimic);

  const std::string dir = temp_dir("cli-urdf");
  io::write_mesh(dir + "/box.off",
                 testing::translated(testing::box(0.04, 0.05, 0.12), Vec3(-0.02, -0.025, 0)));
  const CliRun plan = run_cli("plan " + dir + "/box.off --hand " + urdf + " --count 2 --threads 1 --scene " +
                              dir + "/scene.obj --json");
  ASSERT_EQ(plan.status, 0) << plan.err;
  const auto j = nlohmann::json::parse(plan.out);
  ASSERT_FALSE(j["grasps"].empty());
  for (const auto& g : j["grasps"]) {
    EXPECT_FALSE(g["joints"].contains("tcp_joint"));  // fixed joints are not configuration
    EXPECT_EQ(g["joints"]["left_slide"], g["joints"]["right_slide"]);
    for (const auto& c : g["contacts"]) {
      EXPECT_EQ(c["model"], "soft");
      EXPECT_EQ(c["torsion"], 0.005);
    }
  }
  std::ifstream scene(dir + "/scene.obj");
  const std::string text((std::istreambuf_iterator<char>(scene)), {});
  EXPECT_NE(text.find("o grasp0_right_jaw"), std::string::npos);
  const CliRun hard = run_cli("plan " + dir + "/box.off --hand " + urdf + " --count 1 --contact hard --json");
  ASSERT_EQ(hard.status, 0) << hard.err;
  const auto hard_plan =
      nlohmann::json::parse(hard.out);  // kept: a loop over a temporary's member would dangle
  for (const auto& g : hard_plan["grasps"])
    for (const auto& c : g["contacts"]) EXPECT_EQ(c["model"], "hard");
  std::ofstream(dir + "/broken.urdf")
      << "<robot name='x'><link name='a'/><joint name='j' type='fixed'><parent link='a'/></joint></robot>";
  const CliRun bad = run_cli("hand " + dir + "/broken.urdf");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("broken.urdf"), std::string::npos) << bad.err;
}

TEST(Cli, PlanWritesASelfContainedPageAndBatchAndExportRun) {
  const std::string dir = temp_dir("cli-page");
  const CliRun r = run_cli("plan " + data_path("ycb_006_mustard_bottle.obj") +
                           " --hand barrett --count 2 --scene " + dir + "/plan.html --json");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream page(dir + "/plan.html");
  const std::string html((std::istreambuf_iterator<char>(page)), {});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("id=\"graspkit-scene\""), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  // The scene's JSON: two grasps with the answer's epsilons, each link's shape once.
  const std::size_t begin = html.find('>', html.find("id=\"graspkit-scene\"")) + 1;
  const auto scene = nlohmann::json::parse(html.substr(begin, html.find("</script>", begin) - begin));
  const auto plan = nlohmann::json::parse(r.out);
  ASSERT_EQ(scene["grasps"].size(), 2u);
  EXPECT_EQ(scene["grasps"][1]["epsilon"], plan["grasps"][1]["quality"]);
  EXPECT_LT(scene["shapes"].size(), scene["groups"].size());

  std::ofstream(dir + "/manifest.txt") << data_path("ycb_006_mustard_bottle.obj") << "\nnowhere.obj mm\n";
  const CliRun batch = run_cli("batch " + dir + "/manifest.txt -o " + dir + "/out --hand barrett --count 2");
  EXPECT_EQ(batch.status, 1) << batch.err;  // the second line is an error, the first is planned
  const auto result = nlohmann::json::parse(std::ifstream(dir + "/out/0.json"));
  EXPECT_EQ(result["grasps"], plan["grasps"]);
  std::ifstream status(dir + "/out/status-0-of-1.jsonl");
  std::string first, second;
  std::getline(status, first);
  std::getline(status, second);
  EXPECT_EQ(nlohmann::json::parse(first)["status"], "ok");
  EXPECT_EQ(nlohmann::json::parse(second)["status"], "error");
  EXPECT_EQ(run_cli("export " + dir + "/out/0.json --h5 " + dir + "/0.h5").status, 0);
  EXPECT_EQ(run_cli("export " + dir + "/manifest.txt --h5 " + dir + "/bad.h5").status, 2);
  EXPECT_EQ(run_cli("batch " + dir + "/manifest.txt -o " + dir + "/out --shard 1/1").status, 2);
}

// An object in millimetres on a table in metres (--units is the object's, --env-units the table's, metres by
// default): every hand vertex of the scene stays above the table top, and the scene is in metres.
TEST(Cli, PlanInMillimetresOnATableInMetres) {
  const std::string dir = temp_dir("cli-plan-mm");
  geometry::TriangleMesh bottle = testing::cylinder(30, 160, 32);  // mm, standing on z = 0
  io::write_mesh(dir + "/bottle_mm.off", bottle);
  io::write_mesh(dir + "/table.off",
                 testing::translated(testing::box(0.8, 0.8, 0.02), Vec3(-0.4, -0.4, -0.02)));
  const CliRun r = run_cli("plan " + dir + "/bottle_mm.off --units mm --hand barrett --env " + dir +
                           "/table.off --count 2 --scene " + dir + "/scene.obj --json");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_FALSE(nlohmann::json::parse(r.out)["grasps"].empty());
  // The scene's vertices come first, then each group's faces.
  std::ifstream scene(dir + "/scene.obj");
  std::string line, group;
  std::vector<double> heights;
  double lowest_hand = 1e9, highest_object = -1e9;
  while (std::getline(scene, line)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "v") {
      double x, y, z;
      in >> x >> y >> z;
      heights.push_back(z);
    } else if (tag == "o") {
      in >> group;
    } else if (tag == "f") {
      for (std::string corner; in >> corner;) {
        const double z = heights.at(std::stoul(corner) - 1);
        if (group.rfind("grasp", 0) == 0) lowest_hand = std::min(lowest_hand, z);
        if (group == "object") highest_object = std::max(highest_object, z);
      }
    }
  }
  EXPECT_NEAR(highest_object, 0.16, 1e-9) << "the object in metres";
  EXPECT_GE(lowest_hand, -1e-6) << "a hand below the table top";
  EXPECT_LT(lowest_hand, 0.16);
}

// A mesh inside out (every triangle wound the wrong way, as some exporters write them) is turned outward
// first and said so, not refused and not planned on the inside.
TEST(Cli, PlanTurnsAnInsideOutMeshOutwardFirst) {
  const std::string dir = temp_dir("cli-plan-inside-out");
  io::write_mesh(dir + "/inside_out.off", testing::inverted(testing::cylinder(0.03, 0.16, 32)));
  const CliRun r = run_cli("plan " + dir + "/inside_out.off --hand barrett --count 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["repaired"]["reoriented"], true);
  ASSERT_FALSE(j["grasps"].empty());
  EXPECT_TRUE(j["grasps"][0]["force_closure"].get<bool>());
}

// A robot carries the hand: each grasp has its arm's joints in chain order from the base, within the limits,
// the base where it was asked to stand, and the hand rigidly on the flange (the same mount in every grasp).
TEST(Cli, PlanWithARobotReportsItsArm) {
  const std::string dir = temp_dir("cli-plan-robot");
  io::write_mesh(dir + "/bottle.off", testing::cylinder(0.03, 0.16, 32));
  const CliRun r = run_cli("plan " + dir + "/bottle.off --robot ur5e --base -0.45,0,0,0 --count 3 --scene " +
                           dir + "/scene.obj --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(r.out);  // keys as the CLI wrote them
  ASSERT_FALSE(j["grasps"].empty());
  Eigen::Matrix4d first_mount = Eigen::Matrix4d::Zero();
  for (const auto& g : j["grasps"]) {
    const auto& robot = g["robot"];
    EXPECT_EQ(robot["name"], "ur5e");
    const std::vector<std::string> order = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                            "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
    std::vector<std::string> names;
    for (const auto& [name, value] : robot["arm_joints"].items()) names.push_back(name);
    EXPECT_EQ(names, order) << "in chain order";
    EXPECT_NEAR(robot["base_pose"][0][3].get<double>(), -0.45, 1e-15);
    const auto matrix = [](const nlohmann::ordered_json& rows) {
      Eigen::Matrix4d m;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) m(a, b) = rows[a][b].get<double>();
      return m;
    };
    const Eigen::Matrix4d mount = matrix(robot["flange_pose"]).inverse() * matrix(g["hand_pose"]);
    if (first_mount.isZero()) first_mount = mount;
    EXPECT_LE((mount - first_mount).cwiseAbs().maxCoeff(), 1e-9);
  }
  std::ifstream scene(dir + "/scene.obj");
  const std::string text((std::istreambuf_iterator<char>(scene)), {});
  EXPECT_NE(text.find("o grasp0_upper_arm_link"), std::string::npos);
  EXPECT_NE(text.find("o grasp0_palm"), std::string::npos);
}

// SPEC §10: both grasps, each on its own component (given by its cut planes), the pair's clearance and ε, the
// times, and a scene with groups robot0_ and robot1_.
TEST(Cli, HandoverAnswersWithTwoGraspsOnTwoComponents) {
  const std::string dir = temp_dir("cli-handover");
  io::write_mesh(dir + "/bar.off", testing::translated(testing::cylinder(0.03, 0.4, 48), Vec3(0, 0, 0.1)));
  const CliRun r = run_cli("handover " + dir + "/bar.off --robots ur5e,panda:barrett --scene " + dir +
                           "/scene.obj --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["status"], "ok");
  ASSERT_EQ(j["grasps"].size(), 2u);
  EXPECT_NE(j["grasps"][0]["component"], j["grasps"][1]["component"]);
  EXPECT_EQ(j["grasps"][0]["robot"]["name"], "ur5e");
  EXPECT_EQ(j["grasps"][1]["robot"]["name"], "panda");
  EXPECT_EQ(j["grasps"][1]["robot"]["arm_joints"].size(), 7u);
  for (const auto& g : j["grasps"]) {
    const auto& planes = j["components"][g["component"].get<int>()]["planes"];
    ASSERT_FALSE(planes.empty());
    for (const auto& c : g["contacts"])
      for (const auto& plane : planes) {
        double side = 0;
        for (int k = 0; k < 3; ++k)
          side += (c["position"][k].get<double>() - plane["point"][k].get<double>()) *
                  plane["normal"][k].get<double>();
        EXPECT_LE(side, 1e-12);
      }
  }
  EXPECT_GE(j["pair"]["clearance"].get<double>(), 0.01);
  EXPECT_GT(j["pair"]["epsilon_both"].get<double>(), 0);
  EXPECT_GE(j["time_ms"].get<double>(), j["time_cut_ms"].get<double>() + j["time_grasp_ms"].get<double>());
  std::ifstream scene(dir + "/scene.obj");
  const std::string text((std::istreambuf_iterator<char>(scene)), {});
  for (const char* group :
       {"o object", "o robot0_palm", "o robot1_palm", "o robot0_forearm_link", "o robot1_panda_link4"})
    EXPECT_NE(text.find(group), std::string::npos) << group;
  const CliRun unreachable =
      run_cli("handover " + dir + "/bar.off --robots ur5e,ur5e --bases \"0,0,5,0;5,5,5,0\" --json");
  ASSERT_EQ(unreachable.status, 0) << unreachable.err;
  EXPECT_EQ(nlohmann::json::parse(unreachable.out)["status"], "no_pair");
}

TEST(Cli, BadRobotsAreOneLineAndStatusTwo) {
  const std::string dir = temp_dir("cli-bad-robot");
  io::write_mesh(dir + "/bar.off", testing::cylinder(0.03, 0.4, 16));
  std::ofstream(dir + "/robot.json")
      << R"({"name": "r", "links": [{"name": "base"}], "joints": [], "flange": {"name": "tip"},
    "default_hand": "barrett", "rest": []})";
  for (const std::string& args :
       {"plan " + dir + "/bar.off --robot " + dir + "/robot.json",
        "plan " + dir + "/bar.off --robot no_such_robot", "handover " + dir + "/bar.off --robots ur5e",
        "handover " + dir + "/bar.off --robots ur5e,ur5e --bases 1,2,3"}) {
    const CliRun r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(Cli, OpenTriangleIsInspectedWithoutVolume) {
  const std::string path = temp_dir("cli-open") + "/one.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const CliRun r = run_cli("inspect " + path + " --json");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["closed"].get<bool>());
  EXPECT_TRUE(j["volume"].is_null());
}

TEST(Cli, BadInputIsOneLineOnStderrAndStatusOneToThree) {
  const std::string dir = temp_dir("cli-bad");
  std::ofstream(dir + "/empty.obj");
  std::ofstream(dir + "/nan.obj") << "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir + "/garbage.stl") << std::string(1000, '\x7f');
  for (const std::string name : {"empty.obj", "nan.obj", "garbage.stl", "does_not_exist.obj"}) {
    const CliRun r = run_cli("inspect " + dir + "/" + name + " --json");
    EXPECT_GE(r.status, 1) << name;
    EXPECT_LE(r.status, 3) << name;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(Cli, AMeshTheGeometryRefusesIsNamedInTheMessage) {
  // Two triangles that share an edge the same way round: read, then refused by the cut (which knows meshes,
  // not files); the one line names the file.
  const std::string dir = temp_dir("cli-refused-mesh");
  std::ofstream(dir + "/flipped.off") << "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 0 1 3\n";
  const CliRun r = run_cli("split " + dir + "/flipped.off --axis 0 -o " + dir + "/parts --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("graspkit: error: " + dir + "/flipped.off: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Cli, UsageErrorsExitNonZero) {
  EXPECT_NE(run_cli("").status, 0);
  EXPECT_NE(run_cli("inspect").status, 0);
  EXPECT_NE(run_cli("inspect x.obj --units furlong").status, 0);
  EXPECT_NE(run_cli("frobnicate").status, 0);
}

}  // namespace
}  // namespace graspkit::testing
