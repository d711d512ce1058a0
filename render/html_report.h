// report.html: the comparison's markdown report as one self-contained page, with the
// figures embedded as base64 PNGs (no external files, so it can be mailed as is).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mixsim::render {

struct Figure {
  std::string caption;
  std::string png;  // the file's bytes
};

// Converts the subset of markdown ComparisonMarkdown writes (headings, paragraphs,
// pipe tables, `code`) and appends the figures.
std::string HtmlReport(const std::string& markdown, const std::vector<Figure>& figures);

std::string Base64(const std::string& bytes);

}  // namespace mixsim::render
