// Controller parameters built by hand, as the world loader would hand them to a plugin:
// a scalar's value at column 20 and its key at column 5 of `line` of w.yaml, the map at 3:3.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/params.h"

namespace mixsim::test_support {

inline ParamEntry ScalarParam(const std::string& key, const std::string& value, int line) {
  ParamEntry e;
  e.key = key;
  e.values = {value};
  e.mark = SourceMark{"w.yaml", line, 20};
  e.key_mark = SourceMark{"w.yaml", line, 5};
  return e;
}

inline Params ParamsOf(std::vector<ParamEntry> entries) {
  Params p;
  p.key_path = "controller.params";
  p.mark = SourceMark{"w.yaml", 3, 3};
  p.entries = std::move(entries);
  return p;
}

}  // namespace mixsim::test_support
