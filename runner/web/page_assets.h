#pragma once
// The participant's page, built into the program (runner/web/page/, embedded at build
// time by cmake/embed_page.cmake): the only static files `facestudy serve` serves.

#include <string_view>
#include <vector>

namespace facestudy::web {

struct PageAsset {
  std::string_view url;           // "/" or "/static/<name>"
  std::string_view content_type;  // with charset for text
  std::string_view body;
};

const std::vector<PageAsset>& PageAssets();

}  // namespace facestudy::web
