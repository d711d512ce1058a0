#include "common/yaml_params.h"

#include <charconv>
#include <vector>

namespace mixsim {
namespace {

std::string ScalarText(const YAML::Node& n) { return n.Scalar(); }

const char* KindOf(const YAML::Node& n) {
  return n.IsSequence() ? "a list" : n.IsMap() ? "a map" : n.IsNull() ? "nothing" : "a scalar";
}

bool IsIndex(const std::string& s, size_t* out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

SourceMark MarkOf(const YAML::Node& node, const std::string& key_path, const YamlSource& src) {
  for (const std::string& o : src.overridden) {
    // A value set on the command line, or one inside a map set there.
    if (key_path == o || key_path.rfind(o + ".", 0) == 0 || key_path.rfind(o + "[", 0) == 0) {
      return SourceMark{"--set " + o, 0, 0};
    }
  }
  const YAML::Mark m = node.Mark();
  if (m.line < 0) {
    // A map --set created to hold its value: blame the --set beneath it.
    for (const std::string& o : src.overridden) {
      if (o.rfind(key_path + ".", 0) == 0 || o.rfind(key_path + "[", 0) == 0) return SourceMark{"--set " + o, 0, 0};
    }
    return SourceMark{src.file, 0, 0};
  }
  return SourceMark{src.file, m.line + 1, m.column + 1};
}

Params MapToParams(const YAML::Node& node, const std::string& key_path, const YamlSource& src) {
  Params p;
  p.key_path = key_path;
  p.mark = MarkOf(node, key_path, src);
  p.base_dir = src.base_dir;
  if (!node.IsMap()) {
    const char* got = node.IsSequence() ? "a list" : node.IsNull() ? "nothing" : "a scalar";
    throw ConfigError(p.mark, key_path, std::string("expected a map, got ") + got);
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    // Readers look a key's value up by its name: a key that is no name (`: x`, `~: x`,
    // `? [a]`) could not be found again (yaml-cpp's InvalidNode; human_model fuzz finding).
    if (!it->first.IsScalar() || it->first.Scalar().empty()) {
      throw ConfigError(MarkOf(it->first, key_path, src), key_path,
                        std::string("expected a key name, got ") + (it->first.IsScalar() ? "''" : KindOf(it->first)));
    }
    ParamEntry e;
    e.key = ScalarText(it->first);
    const std::string path = key_path.empty() ? e.key : key_path + "." + e.key;
    e.key_mark = MarkOf(it->first, path, src);
    e.mark = MarkOf(it->second, path, src);
    for (const ParamEntry& seen : p.entries) {
      if (seen.key == e.key) {
        throw ConfigError(e.key_mark, path,
                          "duplicate key; expected each key once, first given at line " +
                              std::to_string(seen.key_mark.line));
      }
    }
    const YAML::Node v = it->second;  // by value: the iterator yields a temporary pair
    if (v.IsScalar()) {
      e.kind = ParamKind::kScalar;
      e.values = {ScalarText(v)};
    } else if (v.IsNull()) {
      e.kind = ParamKind::kNull;
    } else if (v.IsMap()) {
      e.kind = ParamKind::kMap;
    } else {  // sequence
      e.kind = ParamKind::kList;
      for (const YAML::Node& item : v) {
        if (!item.IsScalar()) {
          e.kind = ParamKind::kMap;  // a list of maps: the caller reads it
          e.values.clear();
          break;
        }
        e.values.push_back(ScalarText(item));
      }
    }
    p.entries.push_back(std::move(e));
  }
  return p;
}

void ApplyOverride(YAML::Node root, const std::string& assignment, YamlSource* src) {
  const SourceMark mark{"--set " + assignment, 0, 0};
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(mark, "", "expected key.path=value, got '" + assignment + "'");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (parts.back().empty()) {
      throw ConfigError(mark, path, "expected a key path of non-empty names joined by '.', got '" + path + "'");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // The map (or list) `parts[i]` is looked up in; yaml-cpp throws on a scalar.
  const auto check_container = [&](const YAML::Node& cur, size_t i) {
    size_t index = 0;
    const bool list_index = cur.IsSequence() && IsIndex(parts[i], &index);
    if (list_index || cur.IsMap() || !cur.IsDefined() || cur.IsNull()) return;
    std::string at;
    for (size_t k = 0; k < i; ++k) at += (k ? "." : "") + parts[k];
    if (cur.IsSequence()) {
      throw ConfigError(mark, path, "expected a list index at '" + at + "', got '" + parts[i] + "'");
    }
    throw ConfigError(mark, path, "expected a map at '" + at + "' to set '" + parts[i] + "' in, got " + KindOf(cur));
  };
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(mark, path, "expected a YAML value, got '" + text + "' (" + e.msg + ")");
  }
  // yaml-cpp nodes are handles: walk with copies that refer into the same tree.
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node cur = chain.back();
    check_container(cur, i);
    size_t index = 0;
    if (cur.IsSequence() && IsIndex(parts[i], &index)) {
      if (index >= cur.size()) {
        throw ConfigError(mark, path, "expected an index below " + std::to_string(cur.size()) +
                                          ", got " + parts[i]);
      }
      chain.push_back(cur[index]);
    } else {
      if (!cur[parts[i]]) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(cur[parts[i]]);
    }
  }
  YAML::Node parent = chain.back();
  check_container(parent, parts.size() - 1);
  size_t index = 0;
  if (parent.IsSequence() && IsIndex(parts.back(), &index)) {
    if (index >= parent.size()) {
      throw ConfigError(mark, path, "expected an index below " + std::to_string(parent.size()) +
                                        ", got " + parts.back());
    }
    parent[index] = value;
  } else {
    parent[parts.back()] = value;
  }
  // Recorded as the loader spells key paths: numeric parts as [i].
  std::string spelled;
  for (const std::string& part : parts) {
    size_t i = 0;
    if (IsIndex(part, &i) && !spelled.empty()) {
      spelled += "[" + part + "]";
    } else {
      spelled += (spelled.empty() ? "" : ".") + part;
    }
  }
  src->overridden.insert(spelled);
}

YAML::Node ParseYamlDocument(const std::string& text, const std::string& display_name, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(SourceMark{display_name, e.mark.line + 1, e.mark.column + 1}, "", "malformed YAML: " + e.msg);
  }
  if (root.IsNull()) {
    throw ConfigError(SourceMark{display_name, 1, 1}, "", "expected " + what + " (a YAML map), got an empty document");
  }
  return root;
}

}  // namespace mixsim
