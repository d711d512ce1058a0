// The one CSV reader (common/csv.h): parse, then read every field as text, number and
// integer, and look every header name up.
#include "common/csv.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const mixsim::CsvTable t = mixsim::CsvTable::Parse(std::string(mixsim::fuzz::AsText(data, size)), "f.csv");
    for (const std::string& name : t.header()) MIXSIM_FUZZ_EXPECT_CONFIG_ERROR(t.Find(name));
    for (std::size_t r = 0; r < t.num_rows(); ++r) {
      for (int c = 0; c < static_cast<int>(t.num_columns()); ++c) {
        t.Text(r, c);
        t.Mark(r, c);
        MIXSIM_FUZZ_EXPECT_CONFIG_ERROR(t.Number(r, c));
        MIXSIM_FUZZ_EXPECT_CONFIG_ERROR(t.Integer(r, c));
      }
    }
  } catch (const mixsim::ConfigError&) {
  }
  return 0;
}
