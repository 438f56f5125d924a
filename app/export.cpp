#include "export.h"

#include <graspkit/common/error.h>

#include <hdf5.h>

#include <fstream>
#include <memory>
#include <vector>

namespace graspkit::app {
namespace {

// An HDF5 file being written; every call checked, the file closed on every path.
class H5Writer {
 public:
  explicit H5Writer(const std::string& path) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as values, told once, in our words
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw Error(path + ": cannot create the HDF5 file");
  }
  ~H5Writer() {
    for (auto it = groups_.rbegin(); it != groups_.rend(); ++it) H5Gclose(*it);
    if (file_ >= 0) H5Fclose(file_);
  }
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  hid_t group(const char* name) {
    const hid_t g = H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    check(g, name);
    groups_.push_back(g);
    return g;
  }
  hid_t dataset(const char* name, const std::vector<hsize_t>& shape, const std::vector<double>& values) {
    const hid_t space = H5Screate_simple(int(shape.size()), shape.data(), nullptr);
    check(space, name);
    const hid_t set =
        H5Dcreate2(file_, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Sclose(space);
    check(set, name);
    const herr_t written =
        values.empty() ? 0 : H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    if (written < 0) H5Dclose(set);
    check(written, name);
    return set;
  }
  void close_dataset(hid_t set) { H5Dclose(set); }
  void string_dataset(const char* name, const std::string& value) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.empty() ? 1 : value.size());
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t set = H5Dcreate2(file_, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t written =
        set < 0 ? -1 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.empty() ? "" : value.c_str());
    if (set >= 0) H5Dclose(set);
    H5Sclose(space);
    H5Tclose(type);
    check(written, name);
  }
  void string_attribute(hid_t object, const char* name, const std::string& value) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.empty() ? 1 : value.size());
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t written = attribute < 0 ? -1 : H5Awrite(attribute, type, value.empty() ? "" : value.c_str());
    if (attribute >= 0) H5Aclose(attribute);
    H5Sclose(space);
    H5Tclose(type);
    check(written, name);
  }

 private:
  void check(long long status, const char* what) const {
    if (status < 0) throw Error(path_ + ": cannot write " + what);
  }
  std::string path_;
  hid_t file_ = -1;
  std::vector<hid_t> groups_;
};

double units_scale(const std::string& units) { return units == "mm" ? 0.001 : units == "cm" ? 0.01 : 1.0; }

}  // namespace

void export_h5(const std::string& plan_file, const std::string& h5_file) {
  std::ifstream in(plan_file);
  if (!in) throw Error(plan_file + ": cannot open for reading");
  nlohmann::json plan;
  try {
    plan = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(plan_file + ": not JSON (" + e.what() + ")");
  }
  if (!plan.is_object() || !plan.contains("grasps") || !plan["grasps"].is_array())
    throw Error(plan_file + ": not a plan (no \"grasps\" list)");
  const nlohmann::json& grasps = plan["grasps"];
  std::vector<std::string> names;
  if (!grasps.empty() && grasps[0].contains("joints") && grasps[0]["joints"].is_object())
    for (auto it = grasps[0]["joints"].begin(); it != grasps[0]["joints"].end(); ++it)
      names.push_back(it.key());
  std::vector<double> transforms, epsilon, joints,
      held;  // held: 1 or 0 where the plan tested its grasps in physics
  try {
    for (const nlohmann::json& g : grasps) {
      const nlohmann::json& pose = g.at("hand_pose");
      if (!pose.is_array() || pose.size() != 4) throw Error("a hand_pose is not 4x4");
      for (const nlohmann::json& row : pose) {
        if (!row.is_array() || row.size() != 4) throw Error("a hand_pose is not 4x4");
        for (const nlohmann::json& x : row) transforms.push_back(x.get<double>());
      }
      epsilon.push_back(g.at("quality").get<double>());
      if (g.contains("physics")) held.push_back(g["physics"].at("held").get<bool>() ? 1.0 : 0.0);
      for (const std::string& n : names) joints.push_back(g.at("joints").at(n).get<double>());
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(plan_file + ": a grasp lacks its pose, quality or joints (" + e.what() + ")");
  } catch (const Error& e) {
    throw Error(plan_file + ": " + e.what());
  }
  const hsize_t n = grasps.size(), j = names.size();
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ",") + name;
  H5Writer h5(h5_file);
  h5.group("grasps");
  h5.group("grasps/qualities");
  h5.group("object");
  h5.close_dataset(h5.dataset("grasps/transforms", {n, 4, 4}, transforms));
  h5.close_dataset(h5.dataset("grasps/qualities/epsilon", {n}, epsilon));
  if (held.size() == n && n > 0) h5.close_dataset(h5.dataset("grasps/qualities/physics_held", {n}, held));
  const hid_t set = h5.dataset("grasps/joints", {n, j}, joints);
  try {
    h5.string_attribute(set, "names", joined);
  } catch (...) {
    h5.close_dataset(set);
    throw;
  }
  h5.close_dataset(set);
  h5.string_dataset("object/file", plan.value("mesh", std::string()));
  h5.close_dataset(h5.dataset("object/scale", {1}, {units_scale(plan.value("units", std::string("m")))}));
}

}  // namespace graspkit::app
