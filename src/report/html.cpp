#include "report/html.h"

#include <fmt/format.h>

#include "core/markup.h"

namespace pneuma::report {

std::string escape(const std::string& text) { return escape_markup(text); }

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) | static_cast<unsigned char>(bytes[i + 2]);
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += '=';
  }
  return out;
}

std::string inline_png(const std::string& png, const std::string& alt, int width_px) {
  const std::string width = width_px > 0 ? fmt::format(" width=\"{}\"", width_px) : "";
  return fmt::format("<img src=\"data:image/png;base64,{}\" alt=\"{}\"{}>", base64(png), escape(alt), width);
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows, const std::vector<std::string>& classes) {
  std::string t = "<table>\n<thead><tr>";
  for (const auto& h : header) t += "<th>" + h + "</th>";
  t += "</tr></thead>\n<tbody>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string cls = r < classes.size() && !classes[r].empty() ? " class=\"" + classes[r] + "\"" : "";
    t += "<tr" + cls + ">";
    for (const auto& c : rows[r]) t += "<td>" + c + "</td>";
    t += "</tr>\n";
  }
  return t + "</tbody>\n</table>\n";
}

std::string page(const std::string& title, const std::string& body) {
  return fmt::format(R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{0}</title>
<style>
body {{ font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 1100px; color: #222; line-height: 1.45; padding: 0 1em; }}
h1 {{ font-size: 1.6em; border-bottom: 2px solid #1f77b4; padding-bottom: .2em; }}
h2 {{ font-size: 1.25em; margin-top: 2em; color: #1f4e79; }}
table {{ border-collapse: collapse; margin: .8em 0; font-size: .92em; }}
th, td {{ border: 1px solid #ccc; padding: .3em .6em; text-align: left; vertical-align: top; }}
th {{ background: #eef3f8; }}
span.within {{ color: #1a7f37; font-weight: bold; }}
span.outside {{ color: #c62828; font-weight: bold; }}
.note {{ color: #555; font-size: .9em; }}
.figures {{ display: flex; flex-wrap: wrap; gap: 1em; }}
.figures figure {{ margin: 0; }}
figcaption {{ font-size: .85em; color: #555; }}
img {{ max-width: 100%; border: 1px solid #ddd; }}
code {{ background: #f4f4f4; padding: 0 .2em; }}
</style>
</head>
<body>
{1}
</body>
</html>
)",
                     escape(title), body);
}

}  // namespace pneuma::report
