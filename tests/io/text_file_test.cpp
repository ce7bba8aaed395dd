#include "gantry/io/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gantry/core/error.hpp"

namespace gantry {
namespace {

namespace fs = std::filesystem;

std::string message_of(const std::string& path, size_t max_bytes) {
  try {
    read_text_file(path, "URDF", max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TextFile, ReadsAFileWholeAndNamesItsKindInErrors) {
  const fs::path dir = fs::temp_directory_path() / "gantry_text_file_test";
  fs::create_directories(dir);
  const fs::path small = dir / "small.urdf";
  std::ofstream(small) << "<robot/>\n";
  EXPECT_EQ(read_text_file(small.string(), "URDF", 100), "<robot/>\n");
  EXPECT_EQ(message_of(small.string(), 4),
            small.string() + ": error: 9 bytes, expected a URDF of at most 0 MiB (4 bytes)");
  const fs::path empty = dir / "empty.urdf";
  std::ofstream(empty) << " \n";
  EXPECT_EQ(message_of(empty.string(), 100), empty.string() + ":1:1: error: the file is empty, expected a URDF");
  EXPECT_EQ(message_of(dir.string(), 100), dir.string() + ": error: is a directory, expected a URDF file");
  EXPECT_EQ(message_of((dir / "none.urdf").string(), 100),
            (dir / "none.urdf").string() + ": error: cannot open the file, expected a readable URDF file");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gantry
