#include "common/text_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/testing/error_of.h"

namespace mixsim {
namespace {

using test_support::ErrorOf;

TEST(ReadTextFile, ReturnsTheBytesOrNamesTheFile) {
  const std::string path = ::testing::TempDir() + "/text_file_test.txt";
  std::ofstream(path, std::ios::binary) << "a\r\nb";
  EXPECT_EQ(ReadTextFile(path, "cannot open the model file"), "a\r\nb");
  std::filesystem::remove(path);
  EXPECT_EQ(ErrorOf([] { ReadTextFile("/nonexistent/m.yaml", "cannot open the model file"); }),
            "/nonexistent/m.yaml: cannot open the model file");
}

}  // namespace
}  // namespace mixsim
