// io::Hdf5ResultsImage: the bytes are an HDF5 file holding summary.json's text and each results
// table as a [rows x columns] dataset of its doubles (full precision: not the CSV's rounded
// text) with its header cells as the `columns` attribute.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io_test_util.hpp"
#include "scole/io/csv.hpp"
#include "scole/io/hdf5_results.hpp"

namespace scole::io {
namespace {

class io_Hdf5 : public test::ScratchDir {};

TEST_F(io_Hdf5, TablesAndSummaryReadBack) {
  ASSERT_TRUE(Hdf5Available());
  const std::string summary = "{\n  \"energy\": {\"final\": 0.25}\n}\n";
  // 1/3 and pi print as 0.333333 and 3.14159 in a "%.6g" column: HDF5 must hold the doubles.
  Table t;
  t.name = "history";
  t.Add("time", "s", "%.6g").values = {0, 0.01};
  t.Add("a, b", "", "%.6g").values = {1.0 / 3, -2};
  Column& c = t.Add("c", "");
  c.values = {std::nan(""), 3.14159265358979323846};
  c.blank_nan = true;
  EXPECT_EQ(CsvText(t), "time [s],\"a, b\",c\n0,0.333333,\n0.01,-2,3.1415927\n");  // RFC 4180: "a, b" one cell
  const std::string image = Hdf5ResultsImage(summary, {t});
  ASSERT_GT(image.size(), 8u);
  EXPECT_EQ(image.substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8));  // the HDF5 signature
  const std::string path = (dir_ / "results.h5").string();
  std::ofstream(path, std::ios::binary) << image;

  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t set = H5Dopen2(file, "/history", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  ASSERT_EQ(H5Sget_simple_extent_ndims(space), 2);
  H5Sget_simple_extent_dims(space, dims, nullptr);
  EXPECT_EQ(dims[0], 2u);
  EXPECT_EQ(dims[1], 3u);
  std::vector<double> v(6);
  ASSERT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  EXPECT_EQ(v[0], 0);
  EXPECT_EQ(v[1], 1.0 / 3);  // bit for bit
  EXPECT_TRUE(std::isnan(v[2]));  // an empty cell
  EXPECT_EQ(v[3], 0.01);
  EXPECT_EQ(v[4], -2);
  EXPECT_EQ(v[5], 3.14159265358979323846);

  const hid_t attr = H5Aopen(set, "columns", H5P_DEFAULT);
  ASSERT_GE(attr, 0);
  const hid_t type = H5Aget_type(attr);
  std::vector<char*> names(3);
  ASSERT_GE(H5Aread(attr, type, names.data()), 0);
  EXPECT_STREQ(names[0], "time [s]");
  EXPECT_STREQ(names[1], "a, b");
  EXPECT_STREQ(names[2], "c");
  const hid_t aspace = H5Aget_space(attr);
  H5Dvlen_reclaim(type, aspace, H5P_DEFAULT, names.data());
  H5Sclose(aspace);
  H5Tclose(type);
  H5Aclose(attr);
  H5Sclose(space);
  H5Dclose(set);

  const hid_t s = H5Dopen2(file, "/summary.json", H5P_DEFAULT);
  ASSERT_GE(s, 0);
  const hid_t stype = H5Dget_type(s);
  std::string text(H5Tget_size(stype), '\0');
  ASSERT_GE(H5Dread(s, stype, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), 0);
  EXPECT_EQ(text, summary);
  H5Tclose(stype);
  H5Dclose(s);
  H5Fclose(file);
}

}  // namespace
}  // namespace scole::io
