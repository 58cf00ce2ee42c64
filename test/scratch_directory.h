/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

/** \file scratch_directory.h
 * A GoogleTest fixture for the file tests (test_point_io.cpp, test_mesh_io.cpp): each test
 * gets its own empty directory, removed afterwards. */

namespace pcl {
namespace sgc {
namespace test {

// Debian's PCL is built without AddressSanitizer: under ASan, Eigen switches to its own aligned
// allocator in our code only, so a PointCloud<PointXYZ> that PCL's VTK readers (vtk2mesh)
// allocate and our inline code frees is reported as a bad free. Those two readers are
// exercised in non-sanitized builds only.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kVtkReadersUsable = false;
#else
constexpr bool kVtkReadersUsable = true;
#endif

class ScratchDirectoryTest : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device entropy;
    dir_ = std::filesystem::temp_directory_path() /
           ("pcl_sgc_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(entropy()));
    std::filesystem::create_directories(dir_);
  }

  void
  TearDown() override
  {
    std::error_code ec;
    std::filesystem::permissions(
        dir_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(dir_, ec);
  }

  std::string
  path(const std::string& name) const
  {
    return (dir_ / name).string();
  }

  void
  writeText(const std::string& name, const std::string& content) const
  {
    std::ofstream(path(name), std::ios::binary) << content;
  }

  std::string
  fileBytes(const std::string& name) const
  {
    std::ifstream in(path(name), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  std::size_t
  entryCount() const
  {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir_),
                                                  std::filesystem::directory_iterator()));
  }

  std::filesystem::path dir_;
};

} // namespace test
} // namespace sgc
} // namespace pcl
