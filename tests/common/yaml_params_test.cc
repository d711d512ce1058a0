#include "common/yaml_params.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "tests/testing/error_of.h"

namespace mixsim {
namespace {

using test_support::ErrorOf;

TEST(MapToParams, FlattensOneLevelWithOneBasedMarks) {
  const YAML::Node root = YAML::Load("a: 1\nb: [2, 3]\nc: {d: 4}\ne:\nf: [{g: 1}]\n");
  const YamlSource src{"w.yaml", "/base", {}};
  const Params p = MapToParams(root, "top", src);
  EXPECT_EQ(p.key_path, "top");
  EXPECT_EQ(p.base_dir, "/base");
  ASSERT_EQ(p.entries.size(), 5u);
  EXPECT_EQ(p.entries[0].kind, ParamKind::kScalar);
  EXPECT_EQ(p.entries[0].values, std::vector<std::string>{"1"});
  EXPECT_EQ(p.entries[0].key_mark.line, 1);
  EXPECT_EQ(p.entries[0].key_mark.col, 1);
  EXPECT_EQ(p.entries[0].mark.col, 4);
  EXPECT_EQ(p.entries[1].kind, ParamKind::kList);
  EXPECT_EQ(p.entries[1].values, (std::vector<std::string>{"2", "3"}));
  EXPECT_EQ(p.entries[2].kind, ParamKind::kMap);
  EXPECT_EQ(p.entries[3].kind, ParamKind::kNull);
  EXPECT_EQ(p.entries[4].kind, ParamKind::kMap);  // a list of maps: the caller reads it
}

TEST(MapToParams, ExactErrors) {
  const YamlSource src{"w.yaml", ".", {}};
  EXPECT_EQ(ErrorOf([&] { MapToParams(YAML::Load("a: 1\nb: 2\na: 3\n"), "top", src); }),
            "w.yaml:3:1: top.a: duplicate key; expected each key once, first given at line 1");
  EXPECT_EQ(ErrorOf([&] { MapToParams(YAML::Load("[1, 2]"), "top", src); }),
            "w.yaml:1:1: top: expected a map, got a list");
  // Keys that are no name (a null, an empty string, a list): the human_model fuzzer's
  // `profiles: {: {...}}` escaped as YAML::InvalidNode from a lookup by name.
  EXPECT_EQ(ErrorOf([&] { MapToParams(YAML::Load("a: 1\n: {b: 2}\n"), "profiles", src); }),
            "w.yaml:2:1: profiles: expected a key name, got nothing");
  EXPECT_EQ(ErrorOf([&] { MapToParams(YAML::Load("a: 1\n~: 2\n"), "top", src); }),
            "w.yaml:2:1: top: expected a key name, got nothing");
  EXPECT_EQ(ErrorOf([&] { MapToParams(YAML::Load("\"\": 2\n"), "top", src); }),
            "w.yaml:1:1: top: expected a key name, got ''");
  EXPECT_EQ(ErrorOf([&] { MapToParams(YAML::Load("? [a]\n: 2\n"), "", src); }),
            "w.yaml:1:3: expected a key name, got a list");
}

TEST(ApplyOverride, SetsNestedValuesAndIndexesSequences) {
  YAML::Node root = YAML::Load("platoon:\n  avs: [{p0_m: 0}, {p0_m: -12}]\ndt_s: 0.1\n");
  YamlSource src{"w.yaml", ".", {}};
  ApplyOverride(root, "platoon.avs.1.p0_m=-20", &src);
  ApplyOverride(root, "controller.params.q=[1, 2]", &src);
  EXPECT_EQ(root["platoon"]["avs"][1]["p0_m"].as<double>(), -20.0);
  EXPECT_EQ(root["controller"]["params"]["q"].size(), 2u);
  EXPECT_EQ(src.overridden.count("platoon.avs[1].p0_m"), 1u);
  EXPECT_EQ(src.overridden.count("controller.params.q"), 1u);
  // A value from --set is reported at the --set, not in the file.
  const SourceMark m = MarkOf(root["dt_s"], "controller.params.q[0]", src);
  EXPECT_EQ(m.file, "--set controller.params.q");
  EXPECT_EQ(m.line, 0);
}

TEST(ApplyOverride, ExactErrors) {
  YAML::Node root = YAML::Load("avs: [{p0_m: 0}]\n");
  YamlSource src{"w.yaml", ".", {}};
  EXPECT_EQ(ErrorOf([&] { ApplyOverride(root, "dt_s", &src); }),
            "--set dt_s: expected key.path=value, got 'dt_s'");
  EXPECT_EQ(ErrorOf([&] { ApplyOverride(root, "=1", &src); }),
            "--set =1: expected key.path=value, got '=1'");
  EXPECT_EQ(ErrorOf([&] { ApplyOverride(root, "avs.3.p0_m=1", &src); }),
            "--set avs.3.p0_m=1: avs.3.p0_m: expected an index below 1, got 3");
}

}  // namespace
}  // namespace mixsim
