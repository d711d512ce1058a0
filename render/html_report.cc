#include "render/html_report.h"

#include <sstream>

namespace mixsim::render {
namespace {

std::string Escape(const std::string& s) {
  std::string o;
  bool code = false;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '`': o += code ? "</code>" : "<code>"; code = !code; break;
      default: o += c;
    }
  }
  if (code) o += "</code>";
  return o;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = line.find('|') + 1;
  for (size_t bar; (bar = line.find('|', start)) != std::string::npos; start = bar + 1) {
    std::string c = line.substr(start, bar - start);
    const size_t a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    cells.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
  }
  return cells;
}

}  // namespace

std::string Base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    const size_t n = in.size() - i;
    const unsigned v = static_cast<unsigned char>(in[i]) << 16 |
                       (n > 1 ? static_cast<unsigned char>(in[i + 1]) << 8 : 0) |
                       (n > 2 ? static_cast<unsigned char>(in[i + 2]) : 0);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += n > 1 ? k[v >> 6 & 63] : '=';
    out += n > 2 ? k[v & 63] : '=';
  }
  return out;
}

std::string HtmlReport(const std::string& markdown, const std::vector<Figure>& figures) {
  std::ostringstream o;
  std::istringstream in(markdown);
  std::string title = "mixsim report";
  std::ostringstream body;
  bool in_table = false, header_row = false;
  for (std::string l; std::getline(in, l);) {
    const bool row = !l.empty() && l[0] == '|';
    if (in_table && !row) {
      body << "</tbody></table>\n";
      in_table = false;
    }
    if (row) {
      if (!in_table) {
        body << "<table><thead>";
        in_table = header_row = true;
      }
      if (l.find("---") != std::string::npos && l.find_first_not_of("|-: ") == std::string::npos) {
        body << "</thead><tbody>\n";
        header_row = false;
        continue;
      }
      body << "<tr>";
      for (const std::string& c : Cells(l)) body << (header_row ? "<th>" : "<td>") << Escape(c) << (header_row ? "</th>" : "</td>");
      body << "</tr>\n";
    } else if (l.rfind("## ", 0) == 0) {
      body << "<h2>" << Escape(l.substr(3)) << "</h2>\n";
    } else if (l.rfind("# ", 0) == 0) {
      title = l.substr(2);
      body << "<h1>" << Escape(title) << "</h1>\n";
    } else if (!l.empty()) {
      body << "<p>" << Escape(l) << "</p>\n";
    }
  }
  if (in_table) body << "</tbody></table>\n";
  if (!figures.empty()) body << "<h2>Figures</h2>\n";
  for (const Figure& f : figures) {
    body << "<figure><img alt=\"" << Escape(f.caption) << "\" src=\"data:image/png;base64," << Base64(f.png)
         << "\"><figcaption>" << Escape(f.caption) << "</figcaption></figure>\n";
  }
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << Escape(title) << "</title>\n"
    << "<style>body{font-family:'DejaVu Sans',sans-serif;max-width:1060px;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:1em 0}th,td{border:1px solid #bbb;padding:4px 10px}"
       "td{text-align:right}td:first-child{text-align:left}th{background:#eef}"
       "img{max-width:100%}figure{margin:1.5em 0}figcaption{color:#555}</style>\n</head><body>\n"
    << body.str() << "</body></html>\n";
  return o.str();
}

}  // namespace mixsim::render
