// A plan's grasps in the ACRONYM layout: the datasets and their shapes read back with HDF5 itself, and a file
// that is not a plan an error naming it.
#include <graspkit/app/export.h>
#include <graspkit/common/error.h>

#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <hdf5.h>

#include <fstream>
#include <vector>

namespace graspkit::testing {
namespace {

std::vector<hsize_t> shape_of(hid_t file, const char* name) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(set, 0) << name;
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> dims(std::size_t(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

std::vector<double> values_of(hid_t file, const char* name, std::size_t n) {
  std::vector<double> out(n, -1);
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(set, 0) << name;
  if (set < 0) return out;
  EXPECT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << name;
  H5Dclose(set);
  return out;
}

TEST(Export, TheAcronymLayout) {
  const std::string dir = temp_dir("app-export");
  const char* pose = "[[1, 0, 0, 0.1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]";
  std::ofstream(dir + "/plan.json") << "{\"mesh\": \"can.obj\", \"units\": \"mm\", \"grasps\": ["
                                    << "{\"hand_pose\": " << pose
                                    << ", \"quality\": 0.2, \"joints\": {\"a\": 0.5, \"b\": 1}, "
                                    << "\"physics\": {\"held\": true}}, {\"hand_pose\": " << pose
                                    << ", \"quality\": 0.1, \"joints\": {\"a\": 0.25, \"b\": 2}, "
                                    << "\"physics\": {\"held\": false}}]}";
  app::export_h5(dir + "/plan.json", dir + "/plan.h5");
  const hid_t file = H5Fopen((dir + "/plan.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(shape_of(file, "grasps/transforms"), (std::vector<hsize_t>{2, 4, 4}));
  EXPECT_EQ(shape_of(file, "grasps/qualities/epsilon"), (std::vector<hsize_t>{2}));
  EXPECT_EQ(shape_of(file, "grasps/qualities/physics_held"), (std::vector<hsize_t>{2}));
  EXPECT_EQ(shape_of(file, "grasps/joints"), (std::vector<hsize_t>{2, 2}));
  EXPECT_EQ(values_of(file, "object/scale", 1), std::vector<double>{0.001});
  EXPECT_EQ(values_of(file, "grasps/qualities/epsilon", 2), (std::vector<double>{0.2, 0.1}));
  EXPECT_EQ(values_of(file, "grasps/qualities/physics_held", 2), (std::vector<double>{1, 0}));
  EXPECT_EQ(values_of(file, "grasps/joints", 4), (std::vector<double>{0.5, 1, 0.25, 2}));
  EXPECT_EQ(values_of(file, "grasps/transforms", 32)[3], 0.1);  // two 4x4 poses, row-major
  H5Fclose(file);

  std::ofstream(dir + "/not_a_plan.json") << "{\"grasps\": 3}";
  EXPECT_THROW(app::export_h5(dir + "/not_a_plan.json", dir + "/x.h5"), Error);
  EXPECT_THROW(app::export_h5(dir + "/nowhere.json", dir + "/x.h5"), Error);
}

}  // namespace
}  // namespace graspkit::testing
