#pragma once
// Small pieces of a self-contained HTML page: escaping, inline images (data URIs), tables.
#include <string>
#include <vector>

namespace pneuma::report {

std::string escape(const std::string& text);
std::string base64(const std::string& bytes);
// <img> with the PNG's bytes inline, so the page opens offline and alone.
std::string inline_png(const std::string& png_bytes, const std::string& alt, int width_px = 0);
// A table; cells are HTML already (escape text first). `classes` per row, may be empty.
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::vector<std::string>& row_classes = {});
// The page around `body`, with its style sheet.
std::string page(const std::string& title, const std::string& body);

}  // namespace pneuma::report
